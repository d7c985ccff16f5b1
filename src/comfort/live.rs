//! Comfort while a simulation runs: samples arrive at the ends of internal
//! steps of any length; [`LiveComfort`] resamples them to the fixed rate its
//! [`ComfortMonitor`]'s digital weighting filters need, by linear interpolation.

use super::monitor::ComfortMonitor;
use super::state::take_finite;
use std::slice::Iter;

/// Rate of the weighting filters: their magnitude is within 0.06 % of the
/// analog weighting up to 30 Hz at 1 kHz (`cargo test --release --lib comfort`).
pub const LIVE_SAMPLE_RATE_HZ: f64 = 1000.0;

#[derive(Clone, Debug, PartialEq)]
pub struct LiveComfort {
    pub monitor: ComfortMonitor,
    /// Index of the next sample to push, at `next / rate` seconds.
    next: f64,
    /// The last `(t, seat, floor)` received.
    last: Option<(f64, f64, f64)>,
}

impl LiveComfort {
    pub fn new() -> LiveComfort {
        LiveComfort { monitor: ComfortMonitor::new(LIVE_SAMPLE_RATE_HZ).expect("valid rate"), next: 0.0, last: None }
    }

    /// The seat and floor accelerations (m/s²) at time `t` (s, increasing).
    pub fn sample(&mut self, t: f64, seat: f64, floor: f64) {
        let period = 1.0 / LIVE_SAMPLE_RATE_HZ;
        let (t0, seat0, floor0) = self.last.unwrap_or((t, seat, floor));
        while self.next * period <= t + 1e-12 {
            let tj = self.next * period;
            let w = if t > t0 { ((tj - t0) / (t - t0)).clamp(0.0, 1.0) } else { 1.0 };
            self.monitor.push(seat0 + w * (seat - seat0), floor0 + w * (floor - floor0));
            self.next += 1.0;
        }
        self.last = Some((t, seat, floor));
    }

    pub fn save_state(&self, out: &mut Vec<f64>) {
        self.monitor.save_state(out);
        let (t, seat, floor) = self.last.unwrap_or((f64::NAN, 0.0, 0.0));
        out.extend([self.next, if self.last.is_some() { 1.0 } else { 0.0 }, if self.last.is_some() { t } else { 0.0 }, seat, floor]);
    }

    /// Restores a state written by `save_state`; on error nothing changes.
    pub fn load_state(&mut self, input: &mut Iter<f64>) -> Result<(), String> {
        let mut monitor = self.monitor.clone();
        monitor.load_state(input)?;
        let v = take_finite(input, 5, "live comfort sampler")?;
        if v[0] < 0.0 || v[0].fract() != 0.0 {
            return Err(format!("live comfort sample index must be a whole number >= 0, got {}", v[0]));
        }
        *self = LiveComfort { monitor, next: v[0], last: (v[1] == 1.0).then_some((v[2], v[3], v[4])) };
        Ok(())
    }
}

impl Default for LiveComfort {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::comfort::Weighting;

    /// A sine sampled at the ends of uneven steps gives the a_w and VDV of the
    /// exact formulas (A |W(f)| / √2, A |W(f)| (3T/8)^¼).
    #[test]
    fn uneven_steps_give_the_exact_sine_metrics() {
        let (amplitude, f) = (2.0, 5.0);
        let mut live = LiveComfort::new();
        let (mut t, mut k) = (0.0, 0);
        let duration = 40.0;
        while t <= duration {
            live.sample(t, amplitude * (2.0 * std::f64::consts::PI * f * t).sin(), 1.0);
            t += [3.0e-4, 7.0e-4, 1.1e-4][k % 3];
            k += 1;
        }
        let w = Weighting::Wk.response(f).norm();
        let a_w = live.monitor.a_w_rms();
        assert!((a_w / (amplitude * w / 2f64.sqrt()) - 1.0).abs() < 5e-3, "a_w {a_w}");
        let vdv = live.monitor.vdv();
        let expected = amplitude * w * (3.0 * duration / 8.0).powf(0.25);
        assert!((vdv / expected - 1.0).abs() < 5e-3, "vdv {vdv} vs {expected}");
    }

    #[test]
    fn state_round_trips() {
        let mut live = LiveComfort::new();
        for i in 0..500 {
            live.sample(i as f64 * 7e-4, (i as f64 * 0.1).sin(), 0.5);
        }
        let mut saved = Vec::new();
        live.save_state(&mut saved);
        let mut copy = LiveComfort::new();
        copy.load_state(&mut saved.iter()).unwrap();
        assert_eq!(copy, live);
        assert!(copy.load_state(&mut saved[..saved.len() - 1].iter()).is_err());
    }
}
