//! The seated occupant linearized about its settled state: natural frequencies,
//! damping ratios and which body regions move in each mode, and
//! transmissibilities straight from the equations of motion, without a
//! time-domain sweep.
//!
//! It is the small-amplitude limit: the contacts stick and the foam moves on
//! its unloading curve (`small_amplitude`). The thesis's 0.4 g sweep slides
//! and runs through the foam's curves, so it can resonate lower (on the car
//! seat at 3.5 Hz, where this linearization finds 4.35 Hz).

use super::multibody::{FloorInput, Hysteresis};
use super::occupant::body_region;
use super::planar::Vec2;
use super::simulation::SeatedVibration;
use nalgebra::{Complex, DMatrix, DVector};
use std::ops::Range;

/// Perturbations of the central differences: positions and angles, velocities.
pub(crate) const POSITION_STEP: f64 = 1e-7;
pub(crate) const VELOCITY_STEP: f64 = 1e-5;

/// The settled occupant as small vibrations find it after their first cycle:
/// each contact that slid into place holds its friction force and then sticks
/// (friction no longer limits it), and each loaded contact moves on its
/// unloading curve, below a deepest penetration just past the present one.
fn small_amplitude(settled: &SeatedVibration) -> SeatedVibration {
    let mut sim = settled.clone();
    let system = &sim.occupant.system;
    let (mut dy, mut loads) = (vec![0.0; sim.y.len()], system.new_loads());
    system.derivative(&sim.y, &FloorInput::default(), Hysteresis::Active(&sim.memory), &mut dy, &mut loads);
    system.remember(&loads, &mut sim.memory);
    for (d_max, &[d, ..]) in sim.memory.d_max.iter_mut().zip(&loads.contact) {
        if d > 0.0 {
            *d_max = d + UNLOADING_MARGIN_M;
        }
    }
    for surface in &mut std::sync::Arc::make_mut(&mut sim.occupant).system.surfaces {
        surface.friction = UNLIMITED_FRICTION;
    }
    sim
}
/// A friction coefficient no contact force reaches.
const UNLIMITED_FRICTION: f64 = 1e9;
/// Far beyond `POSITION_STEP`, far below any motion of interest.
const UNLOADING_MARGIN_M: f64 = 1e-6;

/// Central differences of `f` at `x` in the components `columns` of `x`, each
/// perturbed by `dx(j)`: column `k` of the result is `∂f/∂x_{columns.start + k}`.
pub(crate) fn central_differences(x: &[f64], columns: Range<usize>, dx: impl Fn(usize) -> f64, mut f: impl FnMut(&[f64]) -> Vec<f64>) -> DMatrix<f64> {
    let derivatives: Vec<Vec<f64>> = columns
        .map(|j| {
            let h = dx(j);
            let (mut plus, mut minus) = (x.to_vec(), x.to_vec());
            plus[j] += h;
            minus[j] -= h;
            let (up, down) = (f(&plus), f(&minus));
            up.iter().zip(&down).map(|(u, d)| (u - d) / (2.0 * h)).collect()
        })
        .collect();
    DMatrix::from_fn(derivatives.first().map_or(0, Vec::len), derivatives.len(), |i, k| derivatives[k][i])
}

/// `ẋ = A x + b a_z` for the bodies' positions and velocities `x` (floor
/// axes), driven by the floor's vertical acceleration `a_z`.
pub struct Linearized {
    a: DMatrix<f64>,
    b: DVector<f64>,
    n_dof: usize,
    settled: SeatedVibration,
}

/// A natural mode: frequency, damping ratio and each body region's share of
/// the mode's kinetic energy (largest first).
#[derive(Clone, Debug)]
pub struct Mode {
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    pub energy_shares: Vec<(String, f64)>,
}

impl Linearized {
    pub fn of(settled: &SeatedVibration) -> Linearized {
        let settled = small_amplitude(settled);
        let system = &settled.occupant.system;
        let n_dof = system.n_dof();
        let n = 2 * n_dof;
        let mut loads = system.new_loads();
        let mut derivative = |y: &[f64], floor_z: f64| {
            let mut dy = vec![0.0; y.len()];
            let input = FloorInput { acc: Vec2::new(0.0, floor_z), pitch_acc: 0.0 };
            system.derivative(y, &input, Hysteresis::Active(&settled.memory), &mut dy, &mut loads);
            dy
        };
        let step = |j| if j < n_dof { POSITION_STEP } else { VELOCITY_STEP };
        let a = central_differences(&settled.y, 0..n, step, |y| derivative(y, 0.0)[..n].to_vec());
        // The equations are linear in the floor's acceleration.
        let (at_rest, driven) = (derivative(&settled.y, 0.0), derivative(&settled.y, 1.0));
        let b = DVector::from_iterator(n, (0..n).map(|i| driven[i] - at_rest[i]));
        Linearized { a, b, n_dof, settled }
    }

    /// Eigenvalues with positive imaginary part (one per oscillating mode) and
    /// the real ones (overdamped), as `λ`.
    fn eigenvalues(&self) -> Vec<Complex<f64>> {
        self.a.complex_eigenvalues().iter().copied().filter(|l| l.im >= 0.0).collect()
    }

    /// The largest real part of any eigenvalue: negative when the settled
    /// state is stable.
    pub fn largest_growth_rate(&self) -> f64 {
        self.eigenvalues().iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max)
    }

    /// The oscillating modes up to `max_hz` (undamped natural frequency |λ|/2π), lowest first.
    pub fn modes(&self, max_hz: f64) -> Vec<Mode> {
        let mut modes: Vec<Mode> = self
            .eigenvalues()
            .into_iter()
            .filter(|l| l.im > 0.0 && l.norm() < 2.0 * std::f64::consts::PI * max_hz)
            .map(|l| Mode { frequency_hz: l.norm() / (2.0 * std::f64::consts::PI), damping_ratio: -l.re / l.norm(), energy_shares: self.energy_shares(l) })
            .collect();
        modes.sort_by(|p, q| p.frequency_hz.total_cmp(&q.frequency_hz));
        modes
    }

    /// Kinetic-energy shares of the body regions in the mode of eigenvalue `λ`, its
    /// shape found by inverse iteration.
    fn energy_shares(&self, lambda: Complex<f64>) -> Vec<(String, f64)> {
        let n = self.a.nrows();
        // Shifted just off λ so that the shifted matrix is not singular.
        let shift = lambda * Complex::new(1.0 + 1e-9, 1e-9);
        let lu = (self.a.map(|x| Complex::new(x, 0.0)) - DMatrix::identity(n, n) * shift).lu();
        let mut shape = DVector::from_element(n, Complex::new(1.0, 0.0));
        for _ in 0..4 {
            let Some(next) = lu.solve(&shape) else { break };
            shape = next.unscale(next.norm());
        }
        let system = &self.settled.occupant.system;
        let mut shares: Vec<(String, f64)> = Vec::new();
        for (k, body) in system.bodies.iter().enumerate() {
            let Some(i) = system.dof_of(k) else { continue };
            let v = |c: usize| shape[self.n_dof + i + c].norm_sqr();
            let energy = body.mass_kg * (v(0) + v(1)) + body.inertia_kg_m2 * v(2);
            let region = body_region(&body.name);
            match shares.iter_mut().find(|s| s.0 == region) {
                Some(share) => share.1 += energy,
                None => shares.push((region.to_string(), energy)),
            }
        }
        let total: f64 = shares.iter().map(|s| s.1).sum();
        shares.iter_mut().for_each(|s| s.1 /= total);
        shares.sort_by(|p, q| q.1.total_cmp(&p.1));
        shares
    }

    /// How the vertical position of a body-local point changes with the positions.
    fn vertical_row(&self, body: usize, site: Vec2) -> DVector<f64> {
        let system = &self.settled.occupant.system;
        let z = |y: &[f64]| system.pose(y, body).point(site).y;
        DVector::from_iterator(
            self.n_dof,
            (0..self.n_dof).map(|j| {
                let (mut plus, mut minus) = (self.settled.y.clone(), self.settled.y.clone());
                plus[j] += POSITION_STEP;
                minus[j] -= POSITION_STEP;
                (z(&plus) - z(&minus)) / (2.0 * POSITION_STEP)
            }),
        )
    }

    /// Transmissibilities from the floor's vertical acceleration to the absolute
    /// vertical accelerations of pelvis, T1 and head (the accelerometer sites,
    /// as `SeatedVibration` reports them), at each frequency.
    pub fn seat_to_pelvis_t1_head(&self, frequencies_hz: &[f64]) -> Vec<[Complex<f64>; 3]> {
        let occupant = &self.settled.occupant;
        let rows = [(occupant.pelvis, Vec2::zeros()), (occupant.t1, occupant.t1_site), (occupant.head, occupant.head_site)].map(|(body, site)| self.vertical_row(body, site));
        let n = self.a.nrows();
        let (a, b) = (self.a.map(|x| Complex::new(x, 0.0)), self.b.map(|x| Complex::new(x, 0.0)));
        frequencies_hz
            .iter()
            .map(|f| {
                let jw = Complex::new(0.0, 2.0 * std::f64::consts::PI * f);
                let x = (DMatrix::identity(n, n) * jw - &a).lu().solve(&b).unwrap_or_else(|| DVector::from_element(n, Complex::new(f64::NAN, 0.0)));
                // Relative accelerations jω·v; the floor's own acceleration is 1.
                rows.each_ref().map(|row| Complex::new(1.0, 0.0) + jw * (0..self.n_dof).map(|j| x[self.n_dof + j] * row[j]).sum::<Complex<f64>>())
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vibration::simulation::tests::settled;
    use crate::vibration::verlet::Verlet;

    #[test]
    fn the_settled_occupant_is_stable_and_follows_the_floor_at_low_frequency() {
        for name in ["rigid_seat.xml", "standard_car_seat.xml"] {
            let linear = Linearized::of(&settled(name));
            assert!(linear.largest_growth_rate() < 0.0, "{name}: growth rate {}", linear.largest_growth_rate());
            for (k, h) in linear.seat_to_pelvis_t1_head(&[0.05])[0].iter().enumerate() {
                assert!((h - Complex::new(1.0, 0.0)).norm() < 0.02, "{name}: output {k} at 0.05 Hz: {h}");
            }
        }
    }

    /// Stiff buttocks on the rigid seat sit high, the back on the backrest's top
    /// edge: the occupant held in the reference posture there rests stably.
    #[test]
    fn stiff_buttocks_on_the_rigid_seat_rest_stably() {
        use crate::vibration::occupant::{Configuration, TissueFactors};
        use crate::vibration::simulation::tests::seat;
        let config = Configuration { tissue: TissueFactors { buttocks_stiffness: 10.0, ..TissueFactors::default() }, ..Configuration::default() };
        let linear = Linearized::of(&SeatedVibration::new(&seat("rigid_seat.xml"), &config).unwrap());
        assert!(linear.largest_growth_rate() < 0.0, "growth rate {}", linear.largest_growth_rate());
    }

    /// A small sine through the time-domain model gives what the linearization says.
    #[test]
    fn a_small_sine_in_time_matches_the_linear_transmissibility() {
        for name in ["rigid_seat.xml", "standard_car_seat.xml"] {
            for f in [3.5, 7.0] {
                small_sine(name, f);
            }
        }
    }

    fn small_sine(name: &str, f: f64) {
        let mut sim = settled(name);
        let linear = Linearized::of(&sim);
        // Small enough for the linear limit: at 0.05 m/s² the contact laws'
        // nonlinearity puts the rigid seat's head 6 % off it at 7 Hz.
        let amplitude = 0.0005;
        let w = 2.0 * std::f64::consts::PI * f;
        let h = 1.0 / (f * (1.0 / (f * sim.stable_step())).ceil());
        let (settle_s, measure_s) = (8.0, 2.0);
        let mut sums = [Complex::new(0.0, 0.0); 3];
        let steps = ((settle_s + measure_s) / h).round() as usize;
        for k in 0..steps {
            let t = k as f64 * h;
            let input = FloorInput { acc: Vec2::new(0.0, amplitude * (w * t).sin()), pitch_acc: 0.0 };
            let rate = FloorInput { acc: Vec2::new(0.0, amplitude * w * (w * t).cos()), pitch_acc: 0.0 };
            sim.step(h, input, rate).unwrap();
            sim.update_outputs();
            if t + h > settle_s {
                // Fourier coefficient of each output at the drive frequency.
                let phasor = Complex::new(0.0, -w * (t + h)).exp() * (2.0 * h / measure_s / amplitude);
                let outputs = [sim.pelvis_acceleration().y, sim.t1_acceleration().y, sim.head_acceleration().y];
                for (s, y) in sums.iter_mut().zip(outputs) {
                    *s += phasor * y;
                }
            }
        }
        // The drive is a sine: its phasor is −j.
        let expected = linear.seat_to_pelvis_t1_head(&[f])[0].map(|hz| hz * Complex::new(0.0, -1.0));
        for k in 0..3 {
            assert!((sums[k] - expected[k]).norm() < 0.01 * expected[k].norm(), "{name} at {f} Hz, output {k}: time domain {}, linear {}", sums[k], expected[k]);
        }
    }

    /// Spectral radius of one integrator step at `h` about the small-amplitude
    /// settled state: central differences of the step's map in the positions
    /// and velocities.
    fn step_amplification(settled: &SeatedVibration, h: f64) -> f64 {
        let sim = small_amplitude(settled);
        let system = &sim.occupant.system;
        let (nv, n) = (system.n_dof(), 2 * system.n_dof());
        let mut verlet = Verlet::new(system, &sim.y, &sim.memory).unwrap();
        let step = |y: &[f64]| {
            let (mut y, mut memory) = (y.to_vec(), sim.memory.clone());
            verlet.step(system, &mut y, h, |_| FloorInput::default(), &mut memory).unwrap();
            y[..n].to_vec()
        };
        let map = central_differences(&sim.y, 0..n, |j| if j < nv { POSITION_STEP } else { VELOCITY_STEP }, step);
        map.complex_eigenvalues().iter().map(|l| l.norm()).fold(0.0, f64::max)
    }

    /// The time step `SeatedVibration` takes from its per-joint estimate keeps
    /// every small-amplitude mode stable.
    #[test]
    fn the_stable_step_keeps_every_mode_stable() {
        for name in ["rigid_seat.xml", "standard_car_seat.xml"] {
            let sim = settled(name);
            let h = sim.stable_step();
            let worst = step_amplification(&sim, h);
            assert!(worst <= 1.0, "{name}: spectral radius {worst} at h = {h} s");
        }
    }

    #[test]
    fn energy_shares_sum_to_one_and_the_lowest_modes_lie_in_the_sweep_band() {
        let modes = Linearized::of(&settled("rigid_seat.xml")).modes(20.0);
        assert!(modes.len() >= 5 && modes[0].frequency_hz > 0.3, "{modes:?}");
        for m in &modes {
            let total: f64 = m.energy_shares.iter().map(|s| s.1).sum();
            assert!((total - 1.0).abs() < 1e-9 && m.damping_ratio > 0.0 && m.damping_ratio < 1.0, "{m:?}");
        }
    }
}
