//! Resonances and anti-resonances of a sampled curve such as |H(f)|: the
//! largest peak in a band and all local extrema above a prominence, each
//! refined by a parabola through the extreme sample and its two neighbours.

/// Whether an extremum is a peak or a valley.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Maximum,
    Minimum,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremum {
    pub kind: Kind,
    /// Interpolated abscissa and value.
    pub frequency_hz: f64,
    pub value: f64,
    /// The sample the extremum was found at.
    pub index: usize,
    /// Height above (maximum) or depth below (minimum) the higher of the two
    /// bases on either side, as in topography.
    pub prominence: f64,
}

/// The largest value of `y(f)` with `f` in `band`, interpolated; `None` if no
/// sample lies in the band.
pub fn largest_peak(f: &[f64], y: &[f64], band: (f64, f64)) -> Option<Extremum> {
    let inside = in_band(f, band);
    let k = inside.clone().max_by(|a, b| y[*a].total_cmp(&y[*b]))?;
    let (frequency_hz, value) = refine(f, y, k);
    let prominence = prominence(y, inside, k, 1.0);
    Some(Extremum { kind: Kind::Maximum, frequency_hz, value, index: k, prominence })
}

/// Every local maximum and minimum of `y(f)` inside `band` whose prominence is
/// at least `min_prominence`, in order of frequency.
pub fn extrema(f: &[f64], y: &[f64], band: (f64, f64), min_prominence: f64) -> Vec<Extremum> {
    let inside = in_band(f, band);
    let interior = inside.start + 1..inside.end.saturating_sub(1);
    let mut found = Vec::new();
    for k in interior {
        let kind = if y[k] > y[k - 1] && y[k] >= y[k + 1] {
            Kind::Maximum
        } else if y[k] < y[k - 1] && y[k] <= y[k + 1] {
            Kind::Minimum
        } else {
            continue;
        };
        let sign = if kind == Kind::Maximum { 1.0 } else { -1.0 };
        let prominence = prominence(y, inside.clone(), k, sign);
        if prominence >= min_prominence {
            let (frequency_hz, value) = refine(f, y, k);
            found.push(Extremum { kind, frequency_hz, value, index: k, prominence });
        }
    }
    found
}

/// Indices of the samples with `f` in the closed `band` (`f` ascending).
fn in_band(f: &[f64], band: (f64, f64)) -> std::ops::Range<usize> {
    let start = f.partition_point(|v| *v < band.0);
    let end = f.partition_point(|v| *v <= band.1);
    start..end.max(start)
}

/// Prominence of the extremum at `k` of `sign · y` within `range`: walk each way
/// until the curve passes the extremum or the range ends; the base on that side
/// is the lowest point on the way.
fn prominence(y: &[f64], range: std::ops::Range<usize>, k: usize, sign: f64) -> f64 {
    let height = |i: usize| sign * y[i];
    let base = |side: &mut dyn Iterator<Item = usize>| {
        side.take_while(|i| height(*i) <= height(k)).map(height).fold(height(k), f64::min)
    };
    let left = base(&mut (range.start..k).rev());
    let right = base(&mut (k + 1..range.end));
    height(k) - left.max(right)
}

/// Vertex of the parabola through samples `k − 1, k, k + 1` (any spacing);
/// the sample itself at the ends of the data or on a flat top.
fn refine(f: &[f64], y: &[f64], k: usize) -> (f64, f64) {
    if k == 0 || k + 1 >= y.len() {
        return (f[k], y[k]);
    }
    // Abscissae relative to sample k.
    let (x0, x2) = (f[k - 1] - f[k], f[k + 1] - f[k]);
    let (y0, y1, y2) = (y[k - 1], y[k], y[k + 1]);
    // y = a x² + b x + y1 through the three points.
    let d0 = (y0 - y1) / x0;
    let d2 = (y2 - y1) / x2;
    let a = (d2 - d0) / (x2 - x0);
    let b = d0 - a * x0;
    if a == 0.0 {
        return (f[k], y[k]);
    }
    let x = (-b / (2.0 * a)).clamp(x0, x2);
    (f[k] + x, y1 + b * x + a * x * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(step: f64, n: usize) -> Vec<f64> {
        (0..n).map(|k| k as f64 * step).collect()
    }

    #[test]
    fn parabolic_interpolation_is_exact_for_a_parabola_between_bins() {
        let f = grid(0.25, 60);
        let y: Vec<f64> = f.iter().map(|f| 3.0 - 0.8 * (f - 6.37) * (f - 6.37)).collect();
        let peak = largest_peak(&f, &y, (2.0, 11.0)).unwrap();
        assert!((peak.frequency_hz - 6.37).abs() < 1e-12 && (peak.value - 3.0).abs() < 1e-12, "{peak:?}");
    }

    #[test]
    fn resonance_of_a_sampled_transmissibility_within_a_tenth_of_a_bin() {
        // Base-excitation transmissibility of a 1-dof oscillator, ζ = 0.1 at 6.5 Hz;
        // the exact peak from a 10 µHz grid.
        let h = |f: f64| {
            let r = f / 6.5;
            let num = 1.0 + (0.2 * r).powi(2);
            (num / ((1.0 - r * r).powi(2) + (0.2 * r).powi(2))).sqrt()
        };
        let fine = grid(1e-5, 1_500_000);
        let exact = largest_peak(&fine, &fine.iter().map(|f| h(*f)).collect::<Vec<_>>(), (2.0, 11.0)).unwrap();
        let coarse = grid(0.1, 150);
        let peak = largest_peak(&coarse, &coarse.iter().map(|f| h(*f)).collect::<Vec<_>>(), (2.0, 11.0)).unwrap();
        assert!((peak.frequency_hz - exact.frequency_hz).abs() < 0.01, "{} vs {}", peak.frequency_hz, exact.frequency_hz);
        assert!((peak.value / exact.value - 1.0).abs() < 0.005, "{} vs {}", peak.value, exact.value);
    }

    #[test]
    fn extrema_above_the_prominence_threshold_in_the_band() {
        // Two resonances at 4 and 9 Hz with an anti-resonance between, plus a ripple of 0.01.
        let f = grid(0.05, 400);
        let bump = |f: f64, c: f64, h: f64| h / (1.0 + ((f - c) / 0.5).powi(2));
        let y: Vec<f64> = f.iter().map(|f| 1.0 + bump(*f, 4.0, 2.0) + bump(*f, 9.0, 1.0) + 0.01 * (f * 40.0).sin()).collect();
        let found = extrema(&f, &y, (2.0, 11.0), 0.2);
        let kinds: Vec<Kind> = found.iter().map(|e| e.kind).collect();
        assert_eq!(kinds, [Kind::Maximum, Kind::Minimum, Kind::Maximum], "{found:?}");
        assert!((found[0].frequency_hz - 4.0).abs() < 0.05 && (found[2].frequency_hz - 9.0).abs() < 0.05, "{found:?}");
        assert!(found[1].frequency_hz > 5.0 && found[1].frequency_hz < 8.5);
        // The lower peak's prominence is its height above the valley between them.
        assert!((found[2].prominence - (found[2].value - found[1].value)).abs() < 0.02, "{found:?}");
        // With a tiny threshold the ripple's extrema appear too.
        assert!(extrema(&f, &y, (2.0, 11.0), 1e-4).len() > 10);
        assert!(largest_peak(&f, &y, (30.0, 40.0)).is_none());
    }
}
