//! Deterministic test signals and a reference linear system shared by the
//! spectral tests (SEAT%, frequency responses).

use rustfft::num_complex::Complex64;
use std::f64::consts::PI;

/// Deterministic white noise in [-1, 1) (64-bit LCG, top 53 bits).
pub fn white_noise(n: usize, seed: u64) -> Vec<f64> {
    let mut state = seed;
    (0..n)
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
        .collect()
}

/// A seat-like resonator between floor and seat: digital biquad with its response.
pub struct Transmission {
    b: [f64; 3],
    a: [f64; 3],
}

impl Transmission {
    /// Base-excited single degree of freedom, 4 Hz, ζ = 0.2, bilinear at `fs`.
    pub fn seat_resonance(fs: f64) -> Self {
        let (w, zeta, c) = (2.0 * PI * 4.0, 0.2, 2.0 * fs);
        let (n1, n0, d1, d0) = (2.0 * zeta * w, w * w, 2.0 * zeta * w, w * w);
        Transmission {
            b: [n1 * c + n0, 2.0 * n0, n0 - n1 * c],
            a: [
                c * c + d1 * c + d0,
                2.0 * d0 - 2.0 * c * c,
                c * c - d1 * c + d0,
            ],
        }
    }

    pub fn apply(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; x.len()];
        for k in 0..x.len() {
            let tap =
                |c: &[f64; 3], s: &[f64], i: usize| if k >= i { c[i] * s[k - i] } else { 0.0 };
            let forward: f64 = (0..3).map(|i| tap(&self.b, x, i)).sum();
            let feedback: f64 = (1..3).map(|i| tap(&self.a, &y, i)).sum();
            y[k] = (forward - feedback) / self.a[0];
        }
        y
    }

    pub fn response(&self, f_hz: f64, fs: f64) -> Complex64 {
        let z1 = Complex64::from_polar(1.0, -2.0 * PI * f_hz / fs);
        let poly = |c: &[f64; 3]| (z1 * c[2] + c[1]) * z1 + c[0];
        poly(&self.b) / poly(&self.a)
    }
}
