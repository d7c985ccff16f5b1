//! One-sided auto and cross power spectral densities by Welch's method:
//! periodic Hann window, 50 % (or 75 %) overlap, averaged periodograms,
//! density scaling (unit²/Hz).

use rustfft::num_complex::Complex64;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// A one-sided auto power spectrum G(f) on evenly spaced frequencies.
#[derive(Clone, Debug, PartialEq)]
pub struct PowerSpectralDensity {
    /// Frequencies k·fs/L in Hz, k = 0 … L/2.
    pub frequency_hz: Vec<f64>,
    /// G(f) in (signal unit)²/Hz.
    pub density: Vec<f64>,
}

impl PowerSpectralDensity {
    /// Frequency resolution Δf in Hz.
    pub fn resolution_hz(&self) -> f64 {
        self.frequency_hz[1] - self.frequency_hz[0]
    }
}

/// How much consecutive Welch segments overlap.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Overlap {
    /// 50 %: the usual choice for stationary records.
    Half,
    /// 75 %: the squared Hann windows then sum to a constant, which cancels
    /// the first-order error the window slopes cause on non-stationary records
    /// such as a single swept sine (a response lagging the input by τ is
    /// weighted by a window shifted by τ).
    ThreeQuarters,
}

impl Overlap {
    /// Samples between the starts of consecutive segments of `length`.
    fn step(self, length: usize) -> usize {
        match self {
            Overlap::Half => length - length / 2,
            Overlap::ThreeQuarters => (length / 4).max(1),
        }
    }
}

/// One-sided auto and cross spectra of a pair of records `x`, `y`.
#[derive(Clone, Debug, PartialEq)]
pub struct CrossSpectralDensity {
    /// Frequencies k·fs/L in Hz, k = 0 … L/2.
    pub frequency_hz: Vec<f64>,
    /// G_xx(f) in (x unit)²/Hz.
    pub xx: Vec<f64>,
    /// G_yy(f) in (y unit)²/Hz.
    pub yy: Vec<f64>,
    /// G_xy(f) = 2 E[X*(f) Y(f)] / (fs Σw²), in (x unit)(y unit)/Hz.
    pub xy: Vec<Complex64>,
}

/// Welch estimate of the autospectrum of `x` sampled at `sample_rate_hz`, with
/// segments of `segment_length` samples (at least 2, at most the record
/// length) overlapping by half.
pub fn welch_psd(
    x: &[f64],
    sample_rate_hz: f64,
    segment_length: usize,
) -> Result<PowerSpectralDensity, String> {
    let segments = Segments::new(x.len(), sample_rate_hz, segment_length, Overlap::Half)?;
    let spectra = segments.spectra(x);
    let density = segments.average(|k| spectra.iter().map(|s| s[k].norm_sqr()).sum());
    Ok(PowerSpectralDensity {
        frequency_hz: segments.frequencies(),
        density,
    })
}

/// Welch estimate of the auto spectra of `x` and `y` and of their cross
/// spectrum, windowed and scaled as [`welch_psd`]; `x` and `y` are sampled
/// together and have the same length.
pub fn welch_cross_psd(
    x: &[f64],
    y: &[f64],
    sample_rate_hz: f64,
    segment_length: usize,
    overlap: Overlap,
) -> Result<CrossSpectralDensity, String> {
    if x.len() != y.len() {
        return Err(format!(
            "records of different lengths: {} and {}",
            x.len(),
            y.len()
        ));
    }
    let segments = Segments::new(x.len(), sample_rate_hz, segment_length, overlap)?;
    let (sx, sy) = (segments.spectra(x), segments.spectra(y));
    let power = |s: &[Vec<Complex64>], k: usize| s.iter().map(|s| s[k].norm_sqr()).sum();
    let xx = segments.average(|k| power(&sx, k));
    let yy = segments.average(|k| power(&sy, k));
    let xy = segments.average(|k| sx.iter().zip(&sy).map(|(a, b)| a[k].conj() * b[k]).sum());
    Ok(CrossSpectralDensity {
        frequency_hz: segments.frequencies(),
        xx,
        yy,
        xy,
    })
}

/// The Welch segmentation of a record: where segments start, the window and
/// the density scaling shared by auto and cross spectra.
struct Segments {
    sample_rate_hz: f64,
    length: usize,
    starts: Vec<usize>,
    window: Vec<f64>,
}

impl Segments {
    fn new(record: usize, sample_rate_hz: f64, length: usize, overlap: Overlap) -> Result<Segments, String> {
        if length < 2 || length > record {
            return Err(format!("segment length {length} must be in 2..={record}"));
        }
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(format!(
                "sample rate {sample_rate_hz} Hz must be finite and > 0"
            ));
        }
        Ok(Segments {
            sample_rate_hz,
            length,
            starts: (0..=record - length).step_by(overlap.step(length)).collect(),
            window: hann(length),
        })
    }

    /// The windowed FFT of every segment of `x`, bins 0 … L/2.
    fn spectra(&self, x: &[f64]) -> Vec<Vec<Complex64>> {
        let fft = FftPlanner::new().plan_fft_forward(self.length);
        self.starts
            .iter()
            .map(|&start| {
                let mut buffer: Vec<Complex64> = x[start..start + self.length]
                    .iter()
                    .zip(&self.window)
                    .map(|(v, w)| Complex64::new(v * w, 0.0))
                    .collect();
                fft.process(&mut buffer);
                buffer.truncate(self.length / 2 + 1);
                buffer
            })
            .collect()
    }

    /// One-sided density from `sum(k)`, the sum over segments of a bin's
    /// periodogram products.
    fn average<T>(&self, sum: impl Fn(usize) -> T) -> Vec<T>
    where
        T: std::ops::Mul<f64, Output = T>,
    {
        let scale = 1.0
            / (self.sample_rate_hz
                * self.window.iter().map(|w| w * w).sum::<f64>()
                * self.starts.len() as f64);
        (0..=self.length / 2)
            .map(|k| {
                let one_sided = if k == 0 || 2 * k == self.length { 1.0 } else { 2.0 };
                sum(k) * (one_sided * scale)
            })
            .collect()
    }

    fn frequencies(&self) -> Vec<f64> {
        (0..=self.length / 2)
            .map(|k| k as f64 * self.sample_rate_hz / self.length as f64)
            .collect()
    }
}

/// Periodic Hann window of length `n`.
fn hann(n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| 0.5 - 0.5 * (2.0 * PI * k as f64 / n as f64).cos())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn area_under_psd_is_mean_square_of_a_sine() {
        let fs = 256.0;
        let x: Vec<f64> = (0..8192)
            .map(|k| 3.0 * (2.0 * PI * 10.0 * k as f64 / fs).sin())
            .collect();
        let psd = welch_psd(&x, fs, 512).unwrap();
        let area: f64 = psd.density.iter().sum::<f64>() * psd.resolution_hz();
        assert!((area / 4.5 - 1.0).abs() < 1e-3, "{area}");
        let peak = psd
            .density
            .iter()
            .cloned()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap()
            .0;
        assert_eq!(psd.frequency_hz[peak], 10.0);
        assert!(welch_psd(&x, fs, 1).is_err() && welch_psd(&x[..10], fs, 11).is_err());
    }

    #[test]
    fn cross_spectrum_of_a_scaled_copy_is_the_scaled_autospectrum() {
        let fs = 100.0;
        let x: Vec<f64> = (0..4000).map(|k| (0.37 * k as f64).sin() + (1.1 * k as f64).cos()).collect();
        let y: Vec<f64> = x.iter().map(|v| -2.0 * v).collect();
        let auto = welch_psd(&x, fs, 256).unwrap();
        let cross = welch_cross_psd(&x, &y, fs, 256, Overlap::Half).unwrap();
        assert_eq!(cross.frequency_hz, auto.frequency_hz);
        for k in 0..auto.density.len() {
            assert!((cross.xx[k] - auto.density[k]).abs() <= 1e-12 * auto.density[k].max(1e-300));
            assert!((cross.yy[k] - 4.0 * auto.density[k]).abs() <= 1e-12 * cross.yy[k].max(1e-300));
            assert!((cross.xy[k] + 2.0 * auto.density[k]).norm() <= 1e-12 * cross.yy[k].max(1e-300));
        }
        assert!(welch_cross_psd(&x, &y[1..], fs, 256, Overlap::Half).is_err());
        // 75 % overlap: more segments, the same density for a stationary signal.
        let dense = welch_cross_psd(&x, &x, fs, 256, Overlap::ThreeQuarters).unwrap();
        let total = |g: &[f64]| g.iter().sum::<f64>();
        assert!((total(&dense.xx) / total(&auto.density) - 1.0).abs() < 0.01);
    }
}
