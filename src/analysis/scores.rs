//! Objective validation scores of thesis §7.3 (after the ADVISER tool), in
//! percent and clamped to [0, 100]:
//!
//! * frequency score `(1 − |f_test − f_model| / evaluation domain) · 100 %`, the
//!   evaluation domain being the width of the analysed band: the linear domain
//!   2–11 Hz of the vibration experiments (9 Hz);
//! * amplitude score `(1 − |A_test − A_model| / |A_test|) · 100 %` at the overall extremum;
//! * corridor score: the thesis prints `(1 − inside/outside) · 100 %`, which
//!   falls as more points fall inside and is negative once more than half do,
//!   so it is garbled; we use the fraction of model points inside the
//!   experimental mean ± standard deviation corridor, `inside / all · 100 %`;
//! * value score `(1 − |V_test − V_model| / V_test) · 100 %` for seat pressure
//!   numbers; the thesis prints no absolute value, which would reward
//!   over-prediction with more than 100 %.
//!
//! A total is the mean of its parts: Table 7.1's per-curve totals are the mean
//! of amplitude, frequency and corridor scores, a seat's total the mean of its
//! curves, the overall score the mean of the seats (checked in the tests).

use super::peaks::largest_peak;

/// Thesis Ch. 3/4: the band in which the occupant behaved linearly and the
/// transmissibilities were evaluated (targets JSON `linear_domain_hz`).
pub const LINEAR_DOMAIN_HZ: (f64, f64) = (2.0, 11.0);

fn percent(fraction_lost: f64) -> f64 {
    (100.0 * (1.0 - fraction_lost)).clamp(0.0, 100.0)
}

pub fn frequency_score(f_test_hz: f64, f_model_hz: f64, evaluation_domain_hz: f64) -> f64 {
    percent((f_test_hz - f_model_hz).abs() / evaluation_domain_hz)
}

pub fn amplitude_score(a_test: f64, a_model: f64) -> f64 {
    percent((a_test - a_model).abs() / a_test.abs())
}

pub fn value_score(v_test: f64, v_model: f64) -> f64 {
    percent((v_test - v_model).abs() / v_test)
}

/// Percentage of `model` points with `lower ≤ model ≤ upper`, point by point.
pub fn corridor_score(model: &[f64], lower: &[f64], upper: &[f64]) -> f64 {
    assert!(model.len() == lower.len() && model.len() == upper.len(), "corridor and model differ in length");
    if model.is_empty() {
        return 0.0;
    }
    let inside = model.iter().zip(lower.iter().zip(upper)).filter(|(m, (lo, hi))| (**lo..=**hi).contains(*m)).count();
    100.0 * inside as f64 / model.len() as f64
}

/// Mean of a set of scores (0 for none).
pub fn total_score(scores: &[f64]) -> f64 {
    if scores.is_empty() {
        0.0
    } else {
        scores.iter().sum::<f64>() / scores.len() as f64
    }
}

/// An experimental curve: mean and standard deviation over the volunteers.
#[derive(Clone, Debug, PartialEq)]
pub struct Corridor {
    /// Ascending.
    pub frequency_hz: Vec<f64>,
    pub mean: Vec<f64>,
    pub std: Vec<f64>,
}

impl Corridor {
    /// `(mean − std, mean + std)` at `f_hz`, linearly interpolated; `None` outside the curve.
    pub fn bounds(&self, f_hz: f64) -> Option<(f64, f64)> {
        let f = &self.frequency_hz;
        let upper = f.partition_point(|v| *v < f_hz);
        if upper == f.len() || (upper == 0 && f_hz < f[0]) {
            return None;
        }
        let lower = upper.saturating_sub(1);
        let w = if upper == lower { 0.0 } else { (f_hz - f[lower]) / (f[upper] - f[lower]) };
        let at = |v: &[f64]| v[lower] + w * (v[upper] - v[lower]);
        let (mean, std) = (at(&self.mean), at(&self.std));
        Some((mean - std, mean + std))
    }
}

/// The three §7.3.1 scores of one transmissibility.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransmissibilityScores {
    pub amplitude: f64,
    pub frequency: f64,
    pub corridor: f64,
}

impl TransmissibilityScores {
    pub fn total(&self) -> f64 {
        total_score(&[self.amplitude, self.frequency, self.corridor])
    }
}

/// Scores of a model's `|H|` (on `model_frequency_hz`) against an experimental
/// corridor, all over `domain`: the overall extremum is the largest peak there,
/// and the corridor counts the model points inside it.
pub fn score_transmissibility(test: &Corridor, model_frequency_hz: &[f64], model_magnitude: &[f64], domain: (f64, f64)) -> Result<TransmissibilityScores, String> {
    let no_peak = |what: &str| format!("the {what} curve has no point in {domain:?} Hz");
    let test_peak = largest_peak(&test.frequency_hz, &test.mean, domain).ok_or_else(|| no_peak("test"))?;
    let model_peak = largest_peak(model_frequency_hz, model_magnitude, domain).ok_or_else(|| no_peak("model"))?;
    let (mut model, mut lower, mut upper) = (Vec::new(), Vec::new(), Vec::new());
    for (f, m) in model_frequency_hz.iter().zip(model_magnitude).filter(|(f, _)| (domain.0..=domain.1).contains(*f)) {
        if let Some((lo, hi)) = test.bounds(*f) {
            model.push(*m);
            lower.push(lo);
            upper.push(hi);
        }
    }
    Ok(TransmissibilityScores {
        amplitude: amplitude_score(test_peak.value, model_peak.value),
        frequency: frequency_score(test_peak.frequency_hz, model_peak.frequency_hz, domain.1 - domain.0),
        corridor: corridor_score(&model, &lower, &upper),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_scores_follow_the_thesis_formulas_and_clamp_at_zero() {
        assert!((frequency_score(7.5, 8.0, 9.0) - 100.0 * (1.0 - 0.5 / 9.0)).abs() < 1e-12);
        assert_eq!(frequency_score(3.0, 14.0, 9.0), 0.0);
        assert!((amplitude_score(2.0, 2.5) - 75.0).abs() < 1e-12);
        assert!((amplitude_score(2.0, 1.5) - 75.0).abs() < 1e-12);
        assert_eq!(amplitude_score(1.5, 4.0), 0.0);
        assert!((value_score(20.0, 24.0) - 80.0).abs() < 1e-12 && (value_score(20.0, 16.0) - 80.0).abs() < 1e-12);
        assert_eq!(corridor_score(&[1.0, 2.0, 3.0, 4.0], &[0.0; 4], &[2.5; 4]), 50.0);
        assert_eq!(corridor_score(&[], &[], &[]), 0.0);
    }

    /// Table 7.1 (MADYMO occupant) and Table 7.2 (FE buttocks): the printed
    /// totals are means of their parts, to the table's rounding.
    #[test]
    fn totals_reproduce_tables_7_1_and_7_2() {
        // (ampl, freq, cor, printed total) per curve: pelvis, T1, head.
        let rigid = [[87.0, 98.0, 89.0, 92.0], [55.0, 94.0, 54.0, 67.0], [0.0, 13.0, 32.0, 15.0]];
        let standard = [[0.0, 99.0, 25.0, 42.0], [26.0, 95.0, 6.0, 42.0], [27.0, 99.0, 26.0, 51.0]];
        let mut seat_totals = Vec::new();
        for (rows, printed) in [(rigid, 58.0), (standard, 45.0)] {
            let curve_totals: Vec<f64> = rows
                .iter()
                .map(|r| {
                    let total = TransmissibilityScores { amplitude: r[0], frequency: r[1], corridor: r[2] }.total();
                    assert!((total - r[3]).abs() <= 1.0, "{r:?}: {total}");
                    total
                })
                .collect();
            seat_totals.push(total_score(&curve_totals));
            assert!((seat_totals.last().unwrap() - printed).abs() <= 1.0, "{seat_totals:?}");
        }
        assert!((total_score(&seat_totals) - 52.0).abs() <= 1.0);
        // Table 7.2: max pressure on the rigid seat is "not applicable".
        let pressure = total_score(&[total_score(&[89.0, 79.0]), total_score(&[80.0, 60.0, 85.0])]);
        assert!((pressure - 80.0).abs() <= 1.0, "{pressure}");
    }

    #[test]
    fn transmissibility_scores_of_a_shifted_scaled_curve() {
        let f: Vec<f64> = (0..=150).map(|k| k as f64 * 0.1).collect();
        let bump = |f: f64, centre: f64, height: f64| 1.0 + height / (1.0 + ((f - centre) / 1.5).powi(2));
        let test = Corridor { frequency_hz: f.clone(), mean: f.iter().map(|f| bump(*f, 6.0, 1.0)).collect(), std: vec![0.2; f.len()] };
        let model: Vec<f64> = f.iter().map(|f| bump(*f, 6.9, 1.3)).collect();
        let scores = score_transmissibility(&test, &f, &model, LINEAR_DOMAIN_HZ).unwrap();
        assert!((scores.frequency - 90.0).abs() < 0.1, "{scores:?}");
        assert!((scores.amplitude - 85.0).abs() < 0.1, "{scores:?}");
        assert!(scores.corridor > 20.0 && scores.corridor < 80.0, "{scores:?}");
        let identical = score_transmissibility(&test, &f, &test.mean, LINEAR_DOMAIN_HZ).unwrap();
        assert_eq!((identical.amplitude, identical.frequency, identical.corridor), (100.0, 100.0, 100.0));
        assert!(test.bounds(20.0).is_none() && test.bounds(-1.0).is_none());
        let (lo, hi) = test.bounds(6.05).unwrap();
        assert!((hi - lo - 0.4).abs() < 1e-12);
    }
}
