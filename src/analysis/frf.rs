//! Frequency response functions by the cross-spectral density method the thesis
//! uses (§3.2): `H₁(f) = G_io(f) / G_ii(f)` and the coherence
//! `γ²(f) = |G_io|² / (G_ii G_oo)`, from Welch averages (Hann window, 50 %
//! overlap for stationary records, 75 % for a single sweep: see [`Overlap`]).
//!
//! H₁ is unbiased by noise on the output; the coherence tells where the output
//! is linearly explained by the input (1) and where noise, non-linearity or a
//! lack of input energy spoil the estimate (towards 0).

pub use crate::comfort::psd::Overlap;
use crate::comfort::psd::welch_cross_psd;
use rustfft::num_complex::Complex64;

/// Thesis §3.2: the coherence above which the human–seat system was taken to
/// behave linearly (no value in the literature; the thesis chose 0.90).
pub const THESIS_COHERENCE_THRESHOLD: f64 = 0.90;

/// An estimated frequency response on the Welch frequencies.
#[derive(Clone, Debug, PartialEq)]
pub struct FrequencyResponse {
    pub frequency_hz: Vec<f64>,
    /// H₁ in (output unit)/(input unit).
    pub h: Vec<Complex64>,
    /// γ² in [0, 1].
    pub coherence: Vec<f64>,
}

impl FrequencyResponse {
    pub fn magnitude(&self) -> Vec<f64> {
        self.h.iter().map(|h| h.norm()).collect()
    }

    /// Phase of the output relative to the input, in (−π, π].
    pub fn phase_rad(&self) -> Vec<f64> {
        self.h.iter().map(|h| h.arg()).collect()
    }
}

/// H₁ and γ² of `output` over `input`, both sampled together at `sample_rate_hz`,
/// with Welch segments of `segment_length` samples. Bins without input power
/// get `H = 0` and `γ² = 0`.
pub fn estimate_frf(input: &[f64], output: &[f64], sample_rate_hz: f64, segment_length: usize, overlap: Overlap) -> Result<FrequencyResponse, String> {
    let g = welch_cross_psd(input, output, sample_rate_hz, segment_length, overlap)?;
    let h = g.xx.iter().zip(&g.xy).map(|(ii, io)| if *ii > 0.0 { io / ii } else { Complex64::new(0.0, 0.0) }).collect();
    let coherence = (0..g.xy.len())
        .map(|k| {
            let power = g.xx[k] * g.yy[k];
            if power > 0.0 {
                (g.xy[k].norm_sqr() / power).min(1.0)
            } else {
                0.0
            }
        })
        .collect();
    Ok(FrequencyResponse { frequency_hz: g.frequency_hz, h, coherence })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::comfort::test_signals::{white_noise, Transmission};

    #[test]
    fn recovers_a_known_second_order_system_with_unit_coherence() {
        let fs = 200.0;
        let system = Transmission::seat_resonance(fs);
        // The bias from each segment's output due to input before it (which
        // also lowers γ²) falls with the record length: 2000 s.
        let input = white_noise(400_000, 7);
        let frf = estimate_frf(&input, &system.apply(&input), fs, 2048, Overlap::Half).unwrap();
        let mut checked = 0;
        for (k, f) in frf.frequency_hz.iter().enumerate().filter(|(_, f)| (0.5..=90.0).contains(*f)) {
            assert!(frf.coherence[k] > 0.99, "coherence {} at {f} Hz", frf.coherence[k]);
            let exact = system.response(*f, fs);
            assert!((frf.h[k] - exact).norm() < 0.01 * exact.norm(), "{f} Hz: {} vs {exact}", frf.h[k]);
            checked += 1;
        }
        assert!(checked > 900);
        let (magnitude, phase) = (frf.magnitude(), frf.phase_rad());
        assert!(magnitude.iter().zip(&frf.h).all(|(m, h)| *m == h.norm()));
        assert!(phase.iter().zip(&frf.h).all(|(p, h)| *p == h.arg()));
    }

    #[test]
    fn independent_output_noise_lowers_the_coherence() {
        let fs = 200.0;
        let system = Transmission::seat_resonance(fs);
        let input = white_noise(60_000, 11);
        let noisy: Vec<f64> = system.apply(&input).iter().zip(white_noise(input.len(), 12)).map(|(y, e)| y + e).collect();
        let frf = estimate_frf(&input, &noisy, fs, 1024, Overlap::Half).unwrap();
        let band: Vec<usize> = (0..frf.frequency_hz.len()).filter(|k| (1.0..=40.0).contains(&frf.frequency_hz[*k])).collect();
        let mean = band.iter().map(|k| frf.coherence[*k]).sum::<f64>() / band.len() as f64;
        assert!(mean < 0.9 && mean > 0.1, "mean coherence {mean}");
        // H₁ stays unbiased by output noise: the resonance is still found.
        let k4 = band.iter().copied().min_by(|a, b| (frf.frequency_hz[*a] - 4.0).abs().total_cmp(&(frf.frequency_hz[*b] - 4.0).abs())).unwrap();
        let exact = system.response(frf.frequency_hz[k4], fs);
        assert!((frf.h[k4] - exact).norm() < 0.1 * exact.norm(), "{} vs {exact}", frf.h[k4]);
    }

    /// Worst relative |H| error over 2–11 Hz of the resonator driven by the
    /// reference sweep, on 20 s segments.
    fn sweep_error(overlap: Overlap) -> f64 {
        let (fs, system) = (200.0, Transmission::seat_resonance(200.0));
        let sweep = crate::analysis::Sweep::thesis();
        let input: Vec<f64> = (0..=12_000).map(|k| sweep.acceleration(k as f64 / fs)).collect();
        let frf = estimate_frf(&input, &system.apply(&input), fs, 4000, overlap).unwrap();
        let band = (0..frf.h.len()).filter(|k| (2.0..=11.0).contains(&frf.frequency_hz[*k]));
        band.map(|k| (frf.h[k].norm() / system.response(frf.frequency_hz[k], fs).norm() - 1.0).abs()).fold(0.0, f64::max)
    }

    #[test]
    fn three_quarter_overlap_cancels_the_window_slope_error_on_a_sweep() {
        let (half, three_quarters) = (sweep_error(Overlap::Half), sweep_error(Overlap::ThreeQuarters));
        // Measured: 2.0 % and 0.13 %.
        assert!(three_quarters < 0.002 && half > 5.0 * three_quarters, "50 %: {half}, 75 %: {three_quarters}");
    }
}
