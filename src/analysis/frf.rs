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
    use std::f64::consts::PI;

    /// Deterministic uniform noise in [−1, 1) (xorshift64*), for test inputs.
    fn noise(seed: u64, n: usize) -> Vec<f64> {
        let mut state = seed;
        (0..n)
            .map(|_| {
                state ^= state >> 12;
                state ^= state << 25;
                state ^= state >> 27;
                let bits = state.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
                bits as f64 / (1u64 << 52) as f64 - 1.0
            })
            .collect()
    }

    /// A digital resonator `b(z)/a(z)`: poles at 10 Hz with ζ = 0.2 for fs = 200 Hz.
    struct Biquad {
        b: [f64; 3],
        a: [f64; 3],
    }

    impl Biquad {
        fn resonator() -> Biquad {
            let (fs, f0, zeta) = (200.0, 10.0, 0.2);
            let w = 2.0 * PI * f0 / fs;
            let r = (-zeta * w).exp();
            let a = [1.0, -2.0 * r * (w * (1.0 - zeta * zeta).sqrt()).cos(), r * r];
            // Unit gain at DC, a zero at Nyquist.
            let dc = (a[0] + a[1] + a[2]) / 4.0;
            Biquad { b: [dc, 2.0 * dc, dc], a }
        }

        fn filter(&self, x: &[f64]) -> Vec<f64> {
            let mut y = vec![0.0; x.len()];
            for n in 0..x.len() {
                let past = |v: &[f64], k: usize| if n >= k { v[n - k] } else { 0.0 };
                y[n] = self.b[0] * x[n] + self.b[1] * past(x, 1) + self.b[2] * past(x, 2) - self.a[1] * past(&y, 1) - self.a[2] * past(&y, 2);
            }
            y
        }

        fn response(&self, f_hz: f64, fs: f64) -> Complex64 {
            let z1 = Complex64::from_polar(1.0, -2.0 * PI * f_hz / fs);
            let poly = |c: &[f64; 3]| c[0] + z1 * c[1] + z1 * z1 * c[2];
            poly(&self.b) / poly(&self.a)
        }
    }

    #[test]
    fn recovers_a_known_second_order_system_with_unit_coherence() {
        let (fs, system) = (200.0, Biquad::resonator());
        // Segments far longer than the 0.08 s decay keep the part of each
        // segment's output due to earlier input (which lowers γ²) small.
        let input = noise(7, 200_000);
        let frf = estimate_frf(&input, &system.filter(&input), fs, 2048, Overlap::Half).unwrap();
        let mut checked = 0;
        for (k, f) in frf.frequency_hz.iter().enumerate().filter(|(_, f)| (0.5..=90.0).contains(*f)) {
            assert!(frf.coherence[k] > 0.99, "coherence {} at {f} Hz", frf.coherence[k]);
            let exact = system.response(*f, fs);
            assert!((frf.h[k] - exact).norm() < 0.01 * exact.norm(), "{f} Hz: {} vs {exact}", frf.h[k]);
            checked += 1;
        }
        assert!(checked > 900);
        let peak = frf.magnitude().iter().cloned().enumerate().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap().0;
        assert!((frf.frequency_hz[peak] - 9.6).abs() < 0.5, "peak at {} Hz", frf.frequency_hz[peak]);
        assert!(frf.phase_rad()[peak] < -1.0, "a resonance lags by about π/2");
    }

    #[test]
    fn independent_output_noise_lowers_the_coherence() {
        let (fs, system) = (200.0, Biquad::resonator());
        let input = noise(11, 60_000);
        let clean = system.filter(&input);
        let noisy: Vec<f64> = clean.iter().zip(noise(12, clean.len())).map(|(y, e)| y + e).collect();
        let frf = estimate_frf(&input, &noisy, fs, 1024, Overlap::Half).unwrap();
        let band: Vec<usize> = (0..frf.frequency_hz.len()).filter(|k| (1.0..=40.0).contains(&frf.frequency_hz[*k])).collect();
        let mean = band.iter().map(|k| frf.coherence[*k]).sum::<f64>() / band.len() as f64;
        assert!(mean < 0.9 && mean > 0.1, "mean coherence {mean}");
        // H₁ stays unbiased by output noise: the resonance is still found.
        let k10 = band.iter().copied().min_by(|a, b| (frf.frequency_hz[*a] - 10.0).abs().total_cmp(&(frf.frequency_hz[*b] - 10.0).abs())).unwrap();
        let exact = system.response(frf.frequency_hz[k10], fs);
        assert!((frf.h[k10] - exact).norm() < 0.1 * exact.norm());
    }
}
