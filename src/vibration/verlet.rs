//! The integrator of the vibrating occupant: Störmer–Verlet (drift half a
//! step, one evaluation, kick, drift half a step) with the damping forces at
//! the step's mean velocity.
//!
//! Left explicit, the damping would see the velocity of the step's start: for
//! a 600 N·s/m spinal damper that acts as about −0.1 kg of mass per joint, a
//! first-order error, and the heavily damped spinal modes would limit the
//! step. Taken at the mean velocity (the trapezoidal rule on the
//! velocity-dependent forces) the method is second order and stable up to
//! `h ω = 2` for the fastest undamped mode, whatever the damping. The kick
//! then solves `(M + h/2 C) Δv = h F`, with the damping matrix `C` of the
//! state the integrator was built for (the settled occupant): vibration moves
//! the joints' axes by small angles, and what `C` misses of the present state
//! stays explicit.

use super::linear::{central_differences, POSITION_STEP, VELOCITY_STEP};
use super::multibody::{ContactMemory, FloorInput, Hysteresis, Loads, System};
use nalgebra::{DMatrix, Schur};
use std::sync::Arc;

/// The method is stable to `h ω = 2`; it is run at 1.44/ω for the fastest
/// frequency of the settled occupant, 28 % below, a margin for contacts that
/// stiffen as they compress further, that touch after settling or unload
/// along their steeper unloading curves, and for joints that turn. An
/// occupant sliding off the car seat into the gap before its backrest
/// (`a_seat_that_no_longer_holds_the_occupant_is_reported`) went unstable
/// in its last 25 ms at 0.9 of 1.8/ω and is stable at 0.8.
const STABLE_H_OMEGA: f64 = 1.44;

/// QR iterations allowed for the eigenvalues of the stiffness (a few per
/// eigenvalue converge; the limit turns a pathological matrix into an error, not a hang).
const SCHUR_ITERATIONS: usize = 100_000;

/// Step sizes this close (relative) share a factor: importers pass
/// communication steps as differences of times, which vary in the last
/// digits, and so does the shortened last internal step of each. A factor
/// costs about 60 µs, as much as fifteen steps.
const SAME_STEP: f64 = 1e-9;

/// The settled occupant's damping: the matrix `C` (symmetric) beside the
/// masses `M`, with an order of the velocities that keeps the factors of
/// `M + h/2 C` as sparse as the joints and contacts that couple the bodies.
#[derive(Debug)]
struct Damping {
    mass: Vec<f64>,
    matrix: DMatrix<f64>,
    order: Vec<usize>,
}

/// `L Lᵀ = M + h/2 C`, `L` in `Damping::order`, as its two substitutions.
#[derive(Debug)]
struct KickFactor {
    h: f64,
    /// Per velocity: `1/L_ii` of its row `i`, and where it lives in the
    /// grouped buffers of `forward` and `backward`.
    inverse_diagonal: Vec<f64>,
    forward_place: Vec<usize>,
    backward_place: Vec<usize>,
    /// `D⁻¹ L`, and `D⁻¹ Lᵀ` with rows and columns reversed (so that both
    /// are lower triangles, solved forward), `D` the diagonal of `L`.
    forward: Substitution,
    backward: Substitution,
}

/// Forward substitution `x_i −= Σ_{j<i} A_ij x_j` for a lower triangle `A`
/// (its diagonal left out), the rows in groups of three.
///
/// The three rows of a body's velocities usually couple to the same earlier
/// velocities (the bodies its joints and contacts tie it to): a group loads
/// each such velocity once for its three rows, and its rows' three sums run
/// side by side. Groups of fewer rows leave places in the buffer unused,
/// which no row reads.
#[derive(Debug)]
struct Substitution {
    /// Where row `i` lives in the grouped buffer (group `g` at `3g..3g+3`).
    place: Vec<usize>,
    /// Per group, where its columns start in `columns` and `values`.
    group_start: Vec<usize>,
    /// Places of the earlier unknowns a group couples to, and per column
    /// the group's three entries (zero for a row it lacks).
    columns: Vec<u32>,
    values: Vec<[f64; GROUP]>,
    /// Per group, its entries among its own rows: `A_10, A_20, A_21`.
    within: Vec<[f64; 3]>,
}

/// Rows of a group (the substitution is written out for three).
const GROUP: usize = 3;

impl Substitution {
    /// The substitution of the lower triangle `A_ij = l[at(i, j)] / l[at(i, i)]`,
    /// `j < i`, of the square `l` (zeros are left out). Consecutive rows join
    /// a group while they couple to the same earlier rows.
    fn new(l: &DMatrix<f64>, at: impl Fn(usize, usize) -> (usize, usize)) -> Substitution {
        let n = l.nrows();
        let coupled = |i: usize, j: usize| l[at(i, j)] != 0.0;
        let same_coupling = |i: usize, r: usize| (0..r).all(|j| coupled(i, j) == coupled(r, j));
        let mut groups: Vec<std::ops::Range<usize>> = Vec::new();
        for i in 0..n {
            match groups.last_mut() {
                Some(g) if g.len() < GROUP && same_coupling(i, g.start) => g.end = i + 1,
                _ => groups.push(i..i + 1),
            }
        }
        let mut place = vec![0; n];
        for (g, rows) in groups.iter().enumerate() {
            rows.clone().enumerate().for_each(|(t, i)| place[i] = GROUP * g + t);
        }
        let mut substitution = Substitution { place, group_start: vec![0], columns: Vec::new(), values: Vec::new(), within: Vec::new() };
        for rows in &groups {
            let a = |t: usize, j: usize| match rows.start + t {
                i if i < rows.end && coupled(i, j) => l[at(i, j)] / l[at(i, i)],
                _ => 0.0,
            };
            for j in (0..rows.start).filter(|&j| rows.clone().any(|i| coupled(i, j))) {
                substitution.columns.push(substitution.place[j] as u32);
                substitution.values.push([0, 1, 2].map(|t| a(t, j)));
            }
            substitution.group_start.push(substitution.columns.len());
            let r = rows.start;
            substitution.within.push([a(1, r), a(2, r), a(2, r + 1)]);
        }
        substitution
    }

    /// Places in the grouped buffer.
    fn len(&self) -> usize {
        GROUP * self.within.len()
    }

    /// Substitute in the grouped buffer `x`.
    fn solve(&self, x: &mut [f64]) {
        for (g, within) in self.within.iter().enumerate() {
            let entries = self.group_start[g]..self.group_start[g + 1];
            let mut sum = [x[GROUP * g], x[GROUP * g + 1], x[GROUP * g + 2]];
            for (&c, v) in self.columns[entries.clone()].iter().zip(&self.values[entries]) {
                let xc = x[c as usize];
                for t in 0..GROUP {
                    sum[t] -= v[t] * xc;
                }
            }
            let x0 = sum[0];
            let x1 = sum[1] - within[0] * x0;
            let x2 = sum[2] - within[1] * x0 - within[2] * x1;
            x[GROUP * g..GROUP * g + GROUP].copy_from_slice(&[x0, x1, x2]);
        }
    }
}

/// Central differences of the accelerations of `system` at state `y` in the
/// positions (`offset` 0) or the velocities (`offset` n_dof).
fn acceleration_jacobian(system: &System, y: &[f64], memory: &ContactMemory, offset: usize, dx: f64) -> DMatrix<f64> {
    let nv = system.n_dof();
    let mut loads = system.new_loads();
    let acceleration = |y: &[f64]| {
        let mut dy = vec![0.0; y.len()];
        system.derivative(y, &FloorInput::default(), Hysteresis::Active(memory), &mut dy, &mut loads);
        dy[nv..2 * nv].to_vec()
    };
    central_differences(y, offset..offset + nv, |_| dx, acceleration)
}

impl Damping {
    /// Damping of `system` at state `y`, made symmetric (the part friction
    /// and Coriolis forces add out of symmetry stays explicit).
    fn of(system: &System, y: &[f64], memory: &ContactMemory) -> Damping {
        let mass: Vec<f64> = system.bodies.iter().enumerate().filter(|(b, _)| system.dof_of(*b).is_some()).flat_map(|(_, body)| [body.mass_kg, body.mass_kg, body.inertia_kg_m2]).collect();
        // C = −M ∂a/∂v.
        let mut matrix = -acceleration_jacobian(system, y, memory, system.n_dof(), VELOCITY_STEP);
        for (i, m) in mass.iter().enumerate() {
            matrix.row_mut(i).scale_mut(*m);
        }
        let matrix = (&matrix + matrix.transpose()) * 0.5;
        let order = minimum_degree_order(&matrix);
        Damping { mass, matrix, order }
    }

    /// The factor for step `h`; `None` if `M + h/2 C` is not positive definite.
    fn factor(&self, h: f64) -> Option<KickFactor> {
        let n = self.mass.len();
        let p = &self.order;
        let w = DMatrix::from_fn(n, n, |i, j| 0.5 * h * self.matrix[(p[i], p[j])] + if i == j { self.mass[p[i]] } else { 0.0 });
        let l = w.cholesky()?.unpack();
        let (forward, backward) = (Substitution::new(&l, |i, j| (i, j)), Substitution::new(&l, |i, j| (n - 1 - j, n - 1 - i)));
        Some(KickFactor {
            h,
            inverse_diagonal: by_velocity(p, |i| 1.0 / l[(i, i)]),
            forward_place: by_velocity(p, |i| forward.place[i]),
            backward_place: by_velocity(p, |i| backward.place[n - 1 - i]),
            forward,
            backward,
        })
    }
}

/// `row(i)` for every row `i` of the factor, stored at its velocity `order[i]`.
fn by_velocity<T: Copy + Default>(order: &[usize], row: impl Fn(usize) -> T) -> Vec<T> {
    let mut values = vec![T::default(); order.len()];
    order.iter().enumerate().for_each(|(i, &v)| values[v] = row(i));
    values
}

/// Greedy minimum degree on the graph of `matrix`'s nonzeros: the next
/// velocity eliminated is the one with the fewest neighbours left, its
/// neighbours then joined (the fill its elimination makes).
fn minimum_degree_order(matrix: &DMatrix<f64>) -> Vec<usize> {
    let n = matrix.nrows();
    let mut neighbours: Vec<std::collections::BTreeSet<usize>> = (0..n).map(|i| (0..n).filter(|&j| j != i && matrix[(i, j)] != 0.0).collect()).collect();
    let mut left: Vec<usize> = (0..n).collect();
    let mut order = Vec::with_capacity(n);
    while let Some(at) = (0..left.len()).min_by_key(|&k| (neighbours[left[k]].len(), left[k])) {
        let v = left.swap_remove(at);
        let joined: Vec<usize> = neighbours[v].iter().copied().collect();
        for &a in &joined {
            neighbours[a].remove(&v);
            neighbours[a].extend(joined.iter().copied().filter(|&b| b != a));
        }
        order.push(v);
    }
    order
}

impl KickFactor {
    /// Solve `(M + h/2 C) x = b` in place (`b` by velocity), in the grouped
    /// buffers `work`.
    fn solve(&self, b: &mut [f64], work: &mut [Vec<f64>; 2]) {
        let [forward, backward] = work;
        forward.resize(self.forward.len(), 0.0);
        backward.resize(self.backward.len(), 0.0);
        for (v, x) in b.iter().enumerate() {
            forward[self.forward_place[v]] = x * self.inverse_diagonal[v];
        }
        self.forward.solve(forward);
        for v in 0..b.len() {
            backward[self.backward_place[v]] = forward[self.forward_place[v]] * self.inverse_diagonal[v];
        }
        self.backward.solve(backward);
        for (v, x) in b.iter_mut().enumerate() {
            *x = backward[self.backward_place[v]];
        }
    }
}

#[derive(Clone, Debug)]
pub struct Verlet {
    damping: Arc<Damping>,
    /// Factors for the last two step sizes: a communication step is full
    /// steps and one shorter last step.
    factors: Vec<Arc<KickFactor>>,
    stable_step_s: f64,
    step: StepBuffers,
}

/// What one step works in and leaves for outputs of that step; refilled by
/// every step. A clone (an FMU keeps one to roll back a failed step) starts
/// without them and makes them at its first step.
#[derive(Debug, Default)]
struct StepBuffers {
    /// The state at the middle of the step (velocities of its start).
    middle: Vec<f64>,
    /// `dy/dt` at `middle`, its accelerations replaced by the step's mean
    /// acceleration `Δv/h` (what the step applied).
    mean: Vec<f64>,
    /// The kick's right-hand side and solution, and the kick factor's
    /// grouped buffers.
    kick: Vec<f64>,
    grouped: [Vec<f64>; 2],
    loads: Loads,
}

impl Clone for StepBuffers {
    fn clone(&self) -> StepBuffers {
        StepBuffers::default()
    }
}

impl StepBuffers {
    /// Buffers for `system`, made unless they are there.
    fn for_system(&mut self, system: &System) -> &mut StepBuffers {
        if self.kick.len() != system.n_dof() {
            *self = StepBuffers { middle: vec![0.0; system.n_state()], mean: vec![0.0; system.n_state()], kick: vec![0.0; system.n_dof()], grouped: Default::default(), loads: system.new_loads() };
        }
        self
    }
}

impl Verlet {
    /// An integrator with the damping and fastest frequency of `system` at
    /// state `y` and contact memory `memory`.
    pub fn new(system: &System, y: &[f64], memory: &ContactMemory) -> Result<Verlet, String> {
        // ω² is the largest |λ| of ∂a/∂q.
        let stiffness = acceleration_jacobian(system, y, memory, 0, POSITION_STEP);
        let unsolvable = || "the settled occupant's stiffness has no eigenvalues (non-finite forces near the settled state)".to_string();
        if stiffness.iter().any(|k| !k.is_finite()) {
            return Err(unsolvable());
        }
        let schur = Schur::try_new(stiffness, f64::EPSILON, SCHUR_ITERATIONS).ok_or_else(unsolvable)?;
        let fastest = schur.complex_eigenvalues().iter().map(|l| l.norm().sqrt()).fold(0.0, f64::max);
        let mut verlet = Verlet {
            damping: Arc::new(Damping::of(system, y, memory)),
            factors: Vec::new(),
            stable_step_s: STABLE_H_OMEGA / fastest,
            step: StepBuffers::default(),
        };
        // Positive definite at the stable step, so at every shorter one.
        verlet.factor_for(verlet.stable_step_s)?;
        Ok(verlet)
    }

    /// The largest step the method stays stable with at the state it was built for.
    pub fn stable_step(&self) -> f64 {
        self.stable_step_s
    }

    /// The middle of the last step and the step's mean `dy/dt` there, with its
    /// loads' kinematics: the accelerations the step applied, for outputs per step.
    pub fn middle(&self) -> (&[f64], &[f64], &Loads) {
        (&self.step.middle, &self.step.mean, &self.step.loads)
    }

    /// Where in `factors` the kick's factor for step `h` is: one of the last
    /// two, or made now (an importer that varies its communication step pays
    /// one per new size).
    fn factor_for(&mut self, h: f64) -> Result<usize, String> {
        if let Some(i) = self.factors.iter().position(|f| (f.h - h).abs() <= SAME_STEP * h) {
            return Ok(i);
        }
        let f = self.damping.factor(h).ok_or_else(|| {
            format!("the step {:.3} ms is too long for the occupant's damping (M + h/2 C is not positive definite)", 1e3 * h)
        })?;
        if self.factors.len() == 2 {
            self.factors.remove(0);
        }
        self.factors.push(Arc::new(f));
        Ok(self.factors.len() - 1)
    }

    /// Advance `y` by `h` with the floor input `input(τ)` for `τ ∈ [0, h]`; the
    /// contact memory follows the step's middle.
    pub fn step(&mut self, system: &System, y: &mut [f64], h: f64, input: impl Fn(f64) -> FloorInput, memory: &mut ContactMemory) -> Result<(), String> {
        let factor = self.factor_for(h)?;
        let factor = &self.factors[factor];
        let (damping, step) = (&self.damping, self.step.for_system(system));
        let nv = system.n_dof();
        // Positions and the floor pitch drift; velocities wait for the kick.
        step.middle.copy_from_slice(y);
        for i in 0..nv {
            step.middle[i] += 0.5 * h * y[nv + i];
        }
        step.middle[2 * nv] += 0.5 * h * y[2 * nv + 1];
        system.derivative(&step.middle, &input(0.5 * h), Hysteresis::Active(memory), &mut step.mean, &mut step.loads);
        system.remember(&step.loads, memory);
        // (M + h/2 C) Δv = h M a.
        for (b, (m, a)) in step.kick.iter_mut().zip(damping.mass.iter().zip(&step.mean[nv..2 * nv])) {
            *b = h * m * a;
        }
        factor.solve(&mut step.kick, &mut step.grouped);
        let per_h = 1.0 / h;
        for (i, dv) in step.kick.iter().enumerate() {
            y[nv + i] += dv;
            step.mean[nv + i] = dv * per_h;
        }
        for i in 0..nv {
            y[i] = step.middle[i] + 0.5 * h * y[nv + i];
        }
        y[2 * nv + 1] += h * step.mean[2 * nv + 1];
        y[2 * nv] = step.middle[2 * nv] + 0.5 * h * y[2 * nv + 1];
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vibration::simulation::tests::settled;

    /// The sparse factor (in its elimination order) solves what a dense solve
    /// of `M + h/2 C` does, for both seats (the car seat's cushion and
    /// backrest couple many bodies through their contacts).
    #[test]
    fn the_kick_solves_the_mass_and_damping_system() {
        for name in ["rigid_seat.xml", "standard_car_seat.xml"] {
            let sim = settled(name);
            let damping = Damping::of(&sim.occupant.system, &sim.y, &sim.memory);
            let n = damping.mass.len();
            let mut sorted = damping.order.clone();
            sorted.sort_unstable();
            assert_eq!(sorted, (0..n).collect::<Vec<_>>(), "{name}: the order is a permutation");
            let h = 5e-4;
            let w = DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(&damping.mass)) + &damping.matrix * (0.5 * h);
            let b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
            let expected = w.lu().solve(&nalgebra::DVector::from_column_slice(&b)).unwrap();
            let mut x = b.clone();
            damping.factor(h).unwrap().solve(&mut x, &mut Default::default());
            for i in 0..n {
                assert!((x[i] - expected[i]).abs() <= 1e-9 * expected.amax(), "{name}: component {i}: {} against {}", x[i], expected[i]);
            }
        }
    }

    /// Step sizes that differ in their last digits, as an importer's
    /// differences of communication times do, share one factor.
    #[test]
    fn step_sizes_equal_but_for_rounding_share_a_factor() {
        let sim = settled("rigid_seat.xml");
        let (system, mut y, mut memory) = (&sim.occupant.system, sim.y.clone(), sim.memory.clone());
        let mut verlet = Verlet::new(system, &y, &memory).unwrap();
        let h = 0.5 * verlet.stable_step();
        for k in 0..20 {
            verlet.step(system, &mut y, h * (1.0 + k as f64 * 1e-14), |_| FloorInput::default(), &mut memory).unwrap();
        }
        assert_eq!(verlet.factors.len(), 2, "the stable step's factor and one for h");
    }
}
