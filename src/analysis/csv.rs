//! Comma-separated tables of recorded time series and frequency responses,
//! one header line with the column names and SI units, numbers in Rust's
//! shortest round-trip form.

use super::frf::FrequencyResponse;
use super::shaker::TimeSeries;
use std::io::{self, Write};

fn write_row(out: &mut dyn Write, cells: impl Iterator<Item = String>) -> io::Result<()> {
    writeln!(out, "{}", cells.collect::<Vec<_>>().join(","))
}

/// `time_s` and one column per recorded signal.
pub fn write_time_series(out: &mut dyn Write, series: &TimeSeries) -> io::Result<()> {
    let names: Vec<&str> = series.names.iter().map(String::as_str).collect();
    write_columns(out, series, "time_s", &names)
}

/// The time under `time_header`, then the recorded signals `names`.
pub fn write_columns(out: &mut dyn Write, series: &TimeSeries, time_header: &str, names: &[&str]) -> io::Result<()> {
    let columns = names
        .iter()
        .map(|n| series.column(n).map_err(|e| io::Error::new(io::ErrorKind::InvalidInput, e)))
        .collect::<io::Result<Vec<&[f64]>>>()?;
    write_row(out, std::iter::once(time_header.to_string()).chain(names.iter().map(|n| n.to_string())))?;
    for (k, t) in series.time_s.iter().enumerate() {
        write_row(out, std::iter::once(t.to_string()).chain(columns.iter().map(|c| c[k].to_string())))?;
    }
    Ok(())
}

/// `frequency_hz`, then magnitude, phase (rad) and coherence of each response
/// under its label; the responses must share their frequencies.
pub fn write_frequency_responses(out: &mut dyn Write, labels: &[&str], responses: &[FrequencyResponse]) -> io::Result<()> {
    let frequency_hz = responses.first().map(|r| r.frequency_hz.as_slice()).unwrap_or_default();
    if labels.len() != responses.len() || responses.iter().any(|r| r.frequency_hz != frequency_hz) {
        return Err(io::Error::new(io::ErrorKind::InvalidInput, "one label per response, all on the same frequencies"));
    }
    let header = labels.iter().flat_map(|l| [format!("{l}_magnitude"), format!("{l}_phase_rad"), format!("{l}_coherence")]);
    write_row(out, std::iter::once("frequency_hz".to_string()).chain(header))?;
    for (k, f) in frequency_hz.iter().enumerate() {
        let cells = responses.iter().flat_map(|r| [r.h[k].norm(), r.h[k].arg(), r.coherence[k]].map(|v| v.to_string()));
        write_row(out, std::iter::once(f.to_string()).chain(cells))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use rustfft::num_complex::Complex64;

    #[test]
    fn tables_have_a_header_and_one_row_per_sample() {
        let series = TimeSeries { time_s: vec![0.0, 0.005], names: vec!["floor.acc_z".into(), "pelvis.acc_z".into()], columns: vec![vec![0.0, 0.25], vec![1.5, -2.0]] };
        let mut text = Vec::new();
        write_time_series(&mut text, &series).unwrap();
        assert_eq!(String::from_utf8(text).unwrap(), "time_s,floor.acc_z,pelvis.acc_z\n0,0,1.5\n0.005,0.25,-2\n");
        let frf = FrequencyResponse { frequency_hz: vec![0.0, 1.0], h: vec![Complex64::new(1.0, 0.0), Complex64::new(0.0, 2.0)], coherence: vec![1.0, 0.5] };
        let mut text = Vec::new();
        write_frequency_responses(&mut text, &["seat_to_pelvis"], std::slice::from_ref(&frf)).unwrap();
        let text = String::from_utf8(text).unwrap();
        assert!(text.starts_with("frequency_hz,seat_to_pelvis_magnitude,seat_to_pelvis_phase_rad,seat_to_pelvis_coherence\n0,1,0,1\n1,2,1.57"), "{text}");
        assert!(write_frequency_responses(&mut Vec::new(), &["a", "b"], &[frf]).is_err());
    }
}
