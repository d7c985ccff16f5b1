//! Seat effective amplitude transmissibility SEAT% (Griffin 1990; thesis §6.2.3):
//!
//! SEAT% = [∫ G_seat(f)·W_b²(f) df / ∫ G_floor(f)·W_b²(f) df]^½ · 100 %
//!
//! with G the autospectra of the acceleration at the human–seat interface and at
//! the floor, and W_b the BS 6841 weighting (passes 5–15 Hz). 100 % means the seat
//! isolates nothing; lower is more comfortable. The time-domain form is the ratio
//! of the W_b-weighted r.m.s. values, which is the same quantity for stationary
//! signals (Parseval) and needs no spectrum, so it can run live.

use super::filter::WeightingFilter;
use super::metrics::weighted_rms;
use super::psd::welch_psd;
use super::weighting::Weighting;

/// The weighting W_i of SEAT% used by the thesis (Griffin's W_b).
pub const SEAT_WEIGHTING: Weighting = Weighting::Wb;

/// SEAT% from Welch autospectra (Hann window, 50 % overlap, `segment_length`
/// samples) of the seat and floor accelerations (m/s², same length and rate).
pub fn seat_percent_spectral(
    seat: &[f64],
    floor: &[f64],
    sample_rate_hz: f64,
    segment_length: usize,
) -> Result<f64, String> {
    check_pair(seat, floor)?;
    let g_seat = welch_psd(seat, sample_rate_hz, segment_length)?;
    let g_floor = welch_psd(floor, sample_rate_hz, segment_length)?;
    let weighted_power = |g: &[f64]| -> f64 {
        g.iter()
            .zip(&g_seat.frequency_hz)
            .map(|(density, &f)| density * SEAT_WEIGHTING.response(f).norm_sqr())
            .sum()
    };
    percent_ratio(
        weighted_power(&g_seat.density).sqrt(),
        weighted_power(&g_floor.density).sqrt(),
    )
}

/// SEAT% as 100 · a_wb,rms(seat) / a_wb,rms(floor), both filtered by the
/// time-domain W_b filter from rest over the whole record.
pub fn seat_percent_time_domain(
    seat: &[f64],
    floor: &[f64],
    sample_rate_hz: f64,
) -> Result<f64, String> {
    check_pair(seat, floor)?;
    let weighted_rms_of = |x: &[f64]| -> Result<f64, String> {
        Ok(weighted_rms(
            &WeightingFilter::new(SEAT_WEIGHTING, sample_rate_hz)?.filter_signal(x),
        ))
    };
    percent_ratio(weighted_rms_of(seat)?, weighted_rms_of(floor)?)
}

fn check_pair(seat: &[f64], floor: &[f64]) -> Result<(), String> {
    if seat.len() != floor.len() {
        return Err(format!(
            "seat ({}) and floor ({}) records differ in length",
            seat.len(),
            floor.len()
        ));
    }
    Ok(())
}

/// 100 · seat / floor, refused when the weighted floor motion is zero.
pub(crate) fn percent_ratio(seat: f64, floor: f64) -> Result<f64, String> {
    if floor.is_nan() || floor <= 0.0 {
        return Err("SEAT% undefined: weighted floor acceleration is zero".to_string());
    }
    Ok(100.0 * seat / floor)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::comfort::test_signals::{white_noise, Transmission};
    use rustfft::num_complex::Complex64;
    use std::f64::consts::PI;

    #[test]
    fn seat_equal_to_floor_gives_100_percent() {
        let floor = white_noise(20_000, 7);
        assert_eq!(
            seat_percent_spectral(&floor, &floor, 200.0, 1024).unwrap(),
            100.0
        );
        assert_eq!(
            seat_percent_time_domain(&floor, &floor, 200.0).unwrap(),
            100.0
        );
        assert!(seat_percent_time_domain(&floor, &vec![0.0; 20_000], 200.0).is_err());
        assert!(seat_percent_spectral(&floor, &floor[1..], 200.0, 1024).is_err());
    }

    /// 100·[∫|H|²|W|² df / ∫|W|² df]^½ over 0..fs/2: SEAT% for white floor noise.
    fn weighted_transmissibility(h: &Transmission, fs: f64, w: impl Fn(f64) -> Complex64) -> f64 {
        let n = 20_000;
        let (mut num, mut den) = (0.0, 0.0);
        for k in 1..n {
            let f = k as f64 * fs / 2.0 / n as f64;
            let w2 = w(f).norm_sqr();
            num += h.response(f, fs).norm_sqr() * w2;
            den += w2;
        }
        100.0 * (num / den).sqrt()
    }

    #[test]
    fn seat_percent_equals_weighted_transmissibility_of_a_known_filter() {
        let fs = 200.0;
        let seat_filter = Transmission::seat_resonance(fs);
        // White floor noise: SEAT% = [∫|H|²W_b² df / ∫W_b² df]^½ over 0..fs/2.
        let floor = white_noise(400_000, 11);
        let seat = seat_filter.apply(&floor);
        // The time-domain form sees the digital W_b, which departs from the analog
        // one near the Nyquist frequency; its expectation uses the digital response.
        let digital_wb = WeightingFilter::new(SEAT_WEIGHTING, fs).unwrap();
        let expected = weighted_transmissibility(&seat_filter, fs, |f| SEAT_WEIGHTING.response(f));
        let expected_time = weighted_transmissibility(&seat_filter, fs, |f| digital_wb.response(f));
        let spectral = seat_percent_spectral(&seat, &floor, fs, 2048).unwrap();
        let time_domain = seat_percent_time_domain(&seat, &floor, fs).unwrap();
        println!(
            "SEAT% white noise: expected {expected:.2} (digital W_b {expected_time:.2}), \
             spectral {spectral:.2}, time-domain {time_domain:.2}"
        );
        assert!((spectral / expected - 1.0).abs() < 0.01);
        assert!((time_domain / expected_time - 1.0).abs() < 0.01);
        // A sine floor input: SEAT% = |H(f)|.
        let f0 = 6.25;
        let sine: Vec<f64> = (0..80_000)
            .map(|k| (2.0 * PI * f0 * k as f64 / fs).sin())
            .collect();
        let seat_sine = seat_filter.apply(&sine);
        let transmissibility = 100.0 * seat_filter.response(f0, fs).norm();
        let spectral_sine =
            seat_percent_spectral(&seat_sine[8000..], &sine[8000..], fs, 2048).unwrap();
        assert!(
            (spectral_sine / transmissibility - 1.0).abs() < 0.005,
            "{spectral_sine} vs {transmissibility}"
        );
    }
}
