//! Quasi-static implicit Newton–Raphson solver with adaptive load stepping.
//!
//! All loads and prescribed displacements of a [`Model`] scale with a load
//! factor `λ` that goes from 0 to 1 in increments `Δλ`; a continuation
//! ([`NewtonSolver::continue_from`]) goes from an equilibrium at one
//! [`LoadState`] to another (loads beyond or below the full load, the
//! prescribed motions held or moved), `λ` then being the fraction of that
//! path. Each increment:
//!
//! 1. predictor: one Newton step from the last equilibrium with the
//!    prescribed-displacement increment entering the right-hand side as
//!    `−K_fp Δu_p` (instead of jumping the constrained nodes, which could
//!    invert the elements next to them);
//! 2. Newton iterations with a sparse direct solve (`L D Lᵀ`-preconditioned
//!    GMRES, LU fallback; the factor couples only the contact pairs within
//!    `FACTOR_REACH` at the increment's start)
//!    and a backtracking line search on the residual norm, first along the
//!    step with the sliding nodes' friction reversals held back
//!    ([`ContactInterface::limit_slip_reversal`]);
//! 3. convergence when both the free-DOF residual and the iterate
//!    correction are small relative to the force level and to the
//!    increment's displacement;
//! 4. augmented Lagrangian passes of the contact interfaces until their gap
//!    tolerance holds, each pass's gaps checked once the residual is within
//!    `AUGMENTATION_TOLERANCE`, then the contact history is committed.
//!
//! A slave node sliding onto another master triangle is paired with it at
//! the commit, so every increment is solved on the pairing of its start;
//! the full load is solved again until the pairing holds, so that the
//! final forces and the reported contact state are one pairing's.
//!
//! A failed increment (element inversion, non-finite values, singular
//! tangent, divergence, too many iterations) is retried with `Δλ` cut back;
//! easy increments grow `Δλ`. Below the minimum increment the equilibrium
//! path is taken to jump there (a limit point: the load has no equilibrium
//! near the last one, as when skin slides down into a very soft cushion at
//! low friction), and a stabilized walk crosses the jump
//! ([`stabilized`]); only when that fails too does the solve stop, with a
//! [`SolveError`] naming the last failure. It never panics on a bad state.

mod linear;
mod stabilized;
#[cfg(test)]
mod tests;

pub use linear::Factorization;

use super::assembly::{AssemblyError, Constraints, Model, SparseMatrix, Tangent};
use super::contact::ContactInterface;
use linear::LinearSolver;
use stabilized::Stabilization;
use std::fmt;

/// Residual relative to the force scale that counts as round-off.
const ROUND_OFF: f64 = 1e-12;

/// Halvings of a search that may end without a point (the step with the
/// friction reversals held back, where the Newton step is searched next).
/// On the 20 mm soft-cushion settle, 2 gave 43 Newton iterations, 6 gave 46
/// and 1 gave 50.
const DECREASE_HALVINGS: usize = 2;

/// Relative force residual at which the contact gaps are checked for an
/// augmentation. It leaves an error in the gaps of about
/// `1e-4 × 500 N / (10⁸ Pa/m × 1 cm²) = 5 µm`, 1 % of the seated model's
/// gap tolerance.
const AUGMENTATION_TOLERANCE: f64 = 1e-4;

/// Reach of the factored contact couplings (m): each increment factors the
/// tangent's pattern with only the slaves closer than this to their master
/// at its start; the couplings of a slave that closes a wider gap during
/// the increment are left to GMRES. `bench-fe --size 10`: factorizations of
/// 0.58 instead of 0.80 s, 52.7 s instead of 63.8 / 63.5 s (a reach of
/// 10 mm: 55.6 s; of 2 mm: 75 s, GMRES taking 851 iterations instead of 358).
const FACTOR_REACH: f64 = 0.005;

/// A converged increment: the displacement, Newton iterations and
/// augmentation passes.
type Converged = (Vec<f64>, usize, usize);

/// Solves of the full load on a new contact pairing, at most.
const REPAIR_PASSES: usize = 4;

/// Solver settings (load factor and tolerances are dimensionless).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverOptions {
    /// First load increment `Δλ` from the unloaded state.
    pub initial_step: f64,
    /// First increment of a continuation from a loaded equilibrium
    /// ([`NewtonSolver::continue_from`] from another state than
    /// [`LoadState::UNLOADED`]): the contacts and their friction are
    /// established there, so a whole moderate path usually converges as one
    /// increment, and one that does not is cut back like any other.
    pub continuation_step: f64,
    /// Smallest increment before giving up.
    pub min_step: f64,
    /// Largest increment.
    pub max_step: f64,
    /// Newton iterations per augmentation pass of an increment.
    pub max_iterations: usize,
    /// An increment converged in at most this many iterations grows `Δλ`.
    pub easy_iterations: usize,
    /// Growth factor of `Δλ` after an easy increment.
    pub growth: f64,
    /// Cut-back factor of `Δλ` after a failed increment.
    pub cutback: f64,
    /// `‖r_free‖ ≤ force_tolerance · max(‖f_int‖, λ‖f_ext‖)`.
    pub force_tolerance: f64,
    /// `‖δu‖ ≤ displacement_tolerance · ‖u − u_start‖` of the increment.
    pub displacement_tolerance: f64,
    /// Line-search halvings before the smallest step is taken anyway.
    pub line_search_halvings: usize,
    /// Augmented Lagrangian passes per increment.
    pub max_augmentations: usize,
    /// Load increment of a stabilized walk past a jump of the equilibrium
    /// path (see [`stabilized`]), and the increment the load stepping goes
    /// on with after it.
    pub stabilized_step: f64,
    /// Pseudo-steps of a stabilized walk at most (0: no walk, the solve
    /// stops at the minimum increment).
    pub max_stabilized_steps: usize,
    /// Threads of the element evaluations and of the sparse `L D Lᵀ`
    /// factorization (1: no thread is started). The assembled force and
    /// tangent are the same to the bit for any number; the factorization
    /// groups its sums by thread. Threads pay off in the factorization of
    /// large factors only, so smaller ones are factored on one
    /// (`linear::PARALLEL_FACTOR_ENTRIES`).
    pub threads: usize,
}

impl SolverOptions {
    pub const DEFAULT: Self = Self {
        initial_step: 0.25,
        continuation_step: 1.0,
        min_step: 1e-4,
        max_step: 1.0,
        max_iterations: 25,
        easy_iterations: 6,
        growth: 1.5,
        cutback: 0.5,
        force_tolerance: 1e-9,
        displacement_tolerance: 1e-8,
        line_search_halvings: 6,
        max_augmentations: 20,
        stabilized_step: 0.01,
        max_stabilized_steps: 100,
        threads: 1,
    };
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Factors on a model's loads (`f_ext`, rigid-body loads) and on its
/// prescribed motions (Dirichlet values, contact master travel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadState {
    pub loads: f64,
    pub prescribed: f64,
}

impl LoadState {
    pub const UNLOADED: Self = Self { loads: 0.0, prescribed: 0.0 };
    pub const FULL: Self = Self { loads: 1.0, prescribed: 1.0 };

    /// The state a fraction `s` of the way from `self` to `to`.
    fn towards(self, to: Self, s: f64) -> Self {
        Self {
            loads: self.loads + s * (to.loads - self.loads),
            prescribed: self.prescribed + s * (to.prescribed - self.prescribed),
        }
    }
}

/// Why one load increment failed.
#[derive(Clone, Debug, PartialEq)]
pub enum IncrementFailure {
    /// An element could not be evaluated (typically inverted).
    Element(AssemblyError),
    /// The residual became NaN or infinite.
    NotFinite,
    /// The linear solve failed (singular tangent).
    LinearSolve(String),
    /// The residual grew beyond `10⁶ ×` its first value.
    Diverged { residual: f64 },
    /// No convergence within the iteration limit.
    TooManyIterations { residual: f64 },
    /// The contact gap tolerance still failed after the allowed passes.
    GapTolerance,
    /// The contact pairing still changed after `REPAIR_PASSES` (4) solves of
    /// the full load.
    ContactPairing,
}

/// Why the solve stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum SolveError {
    /// `Δλ` fell below the minimum at path fraction `lambda` (last converged).
    StepTooSmall {
        lambda: f64,
        last_failure: IncrementFailure,
        /// The displacement at `lambda`, so that a caller can tell what the
        /// body had reached.
        equilibrium: Vec<f64>,
    },
    /// The external load could not be assembled.
    Load(AssemblyError),
}

impl fmt::Display for IncrementFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Element(e) => write!(f, "an element could not be evaluated ({e})"),
            Self::NotFinite => write!(f, "the residual became NaN or infinite"),
            Self::LinearSolve(e) => write!(f, "the linear solve failed: {e}"),
            Self::Diverged { residual } => {
                write!(f, "Newton diverged (residual {residual:.3e} N)")
            }
            Self::TooManyIterations { residual } => write!(
                f,
                "no Newton convergence within the iteration limit (residual {residual:.3e} N)"
            ),
            Self::GapTolerance => write!(
                f,
                "the contact gap tolerance was still exceeded after the allowed augmentations"
            ),
            Self::ContactPairing => write!(
                f,
                "the contact pairing still changed after {REPAIR_PASSES} solves of the full load"
            ),
        }
    }
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::StepTooSmall { lambda, last_failure, .. } => write!(
                f,
                "no convergence beyond {lambda} of the load path: the last increment failed: {last_failure}"
            ),
            Self::Load(e) => write!(f, "external load: {e}"),
        }
    }
}

impl std::error::Error for SolveError {}

/// One converged increment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepReport {
    pub lambda: f64,
    /// Newton iterations, summed over augmentation passes.
    pub iterations: usize,
    pub augmentations: usize,
    /// Solves with an unsymmetric tangent (friction).
    pub unsymmetric_solves: usize,
    /// Solves that fell back to LU.
    pub lu_solves: usize,
    /// Pseudo-steps of the stabilized walk that reached this increment
    /// (0: plain Newton).
    pub stabilized_steps: usize,
}

/// Where a solve's time went (wall clock).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SolveCost {
    /// Residual and tangent evaluations (one per Newton iterate).
    pub evaluations: usize,
    pub evaluation_s: f64,
    /// Residual-only evaluations (line-search trials, the reaction).
    pub residual_evaluations: usize,
    pub residual_evaluation_s: f64,
    /// Numeric factorizations (`L D Lᵀ` and LU fallbacks).
    pub factorizations: usize,
    pub factorization_s: f64,
    /// GMRES iterations and the time of the preconditioned Krylov solves.
    pub krylov_iterations: usize,
    pub krylov_s: f64,
}

impl SolveCost {
    /// The cost of two solves together.
    pub fn plus(self, other: Self) -> Self {
        Self {
            evaluations: self.evaluations + other.evaluations,
            evaluation_s: self.evaluation_s + other.evaluation_s,
            residual_evaluations: self.residual_evaluations + other.residual_evaluations,
            residual_evaluation_s: self.residual_evaluation_s + other.residual_evaluation_s,
            factorizations: self.factorizations + other.factorizations,
            factorization_s: self.factorization_s + other.factorization_s,
            krylov_iterations: self.krylov_iterations + other.krylov_iterations,
            krylov_s: self.krylov_s + other.krylov_s,
        }
    }
}

/// Equilibrium at the end of the path (`λ = 1`).
#[derive(Clone, Debug)]
pub struct Solution {
    /// Nodal displacements (m), node-major, then the rigid-body DOFs
    /// (translation m, rotation vector rad; see `Model::rigid_dof`).
    pub u: Vec<f64>,
    /// `f_int + f_contact − f_ext` (N): the reaction at constrained DOFs,
    /// ≈ 0 elsewhere.
    pub reaction: Vec<f64>,
    /// Converged increments in order.
    pub steps: Vec<StepReport>,
    /// Failed (cut-back) increments.
    pub cutbacks: usize,
    pub cost: SolveCost,
}

/// Newton–Raphson solver; keeps the symbolic factorizations between solves
/// of the same pattern.
#[derive(Default)]
pub struct NewtonSolver {
    pub options: SolverOptions,
    linear: LinearSolver,
}

/// Work buffers and problem data of one solve.
struct Work<'a, 'b> {
    model: &'a Model,
    from: LoadState,
    to: LoadState,
    contacts: &'a mut [&'b mut dyn ContactInterface],
    constraints: Constraints,
    f_ext: Vec<f64>,
    residual: Vec<f64>,
    tangent: Tangent,
    /// The tangent without its unsymmetric part (preconditioner).
    symmetric_part: SparseMatrix,
    unsymmetric_solves: usize,
    lu_solves: usize,
    /// The evaluation counts and times of the solve.
    evaluation_cost: SolveCost,
    /// Threads of the element evaluations.
    threads: usize,
    /// The last Newton step was a full one that cut the residual tenfold:
    /// the next tangent is close to the last and may use its factor.
    converging: bool,
    /// The proximal springs of a stabilized walk's pseudo-step.
    stabilization: Option<Stabilization>,
}

impl NewtonSolver {
    pub fn new(options: SolverOptions) -> Self {
        Self {
            options,
            linear: LinearSolver::default(),
        }
    }

    /// Solves `model` with the given contact interfaces from `u = 0`.
    pub fn solve(
        &mut self,
        model: &Model,
        contacts: &mut [&mut dyn ContactInterface],
    ) -> Result<Solution, SolveError> {
        let u0 = vec![0.0; model.dof_count()];
        self.continue_from(model, contacts, &u0, LoadState::UNLOADED, LoadState::FULL)
    }

    /// Goes from the equilibrium `u0` at `from` (with the contacts' committed
    /// history) to `to`.
    pub fn continue_from(
        &mut self,
        model: &Model,
        contacts: &mut [&mut dyn ContactInterface],
        u0: &[f64],
        from: LoadState,
        to: LoadState,
    ) -> Result<Solution, SolveError> {
        let couplings: Vec<Vec<usize>> = contacts.iter().flat_map(|c| c.couplings()).collect();
        let ndof = model.dof_count();
        let tangent = model.tangent(&couplings);
        let mut work = Work {
            model,
            from,
            to,
            contacts,
            constraints: Constraints::new(ndof, &fixed_dofs(model)).hold(&model.rigid.slave_dofs()),
            f_ext: model.external_force().map_err(SolveError::Load)?,
            residual: vec![0.0; ndof],
            symmetric_part: SparseMatrix::clone(&tangent),
            tangent,
            unsymmetric_solves: 0,
            lu_solves: 0,
            evaluation_cost: SolveCost::default(),
            threads: self.options.threads,
            converging: false,
            stabilization: None,
        };
        self.linear.cost = SolveCost::default();
        self.linear.threads = self.options.threads;
        let mut u = u0.to_vec();
        let first_step = if from == LoadState::UNLOADED {
            self.options.initial_step
        } else {
            self.options.continuation_step
        };
        let (mut lambda, mut step) = (0.0, first_step.min(self.options.max_step));
        let (mut steps, mut cutbacks) = (Vec::new(), 0);
        // The last increment converged on the pairing of its start; while
        // committing it pairs a loaded slave anew, the full load is solved
        // again on the new pairing (at most REPAIR_PASSES times, then the
        // solve fails rather than report another pairing's forces).
        let (mut repaired, mut repairs) = (false, 0);
        while lambda < 1.0 || (repaired && repairs < REPAIR_PASSES) {
            repairs += usize::from(lambda == 1.0);
            step = step.min(1.0 - lambda);
            let target = if 1.0 - lambda - step < 1e-12 {
                1.0
            } else {
                lambda + step
            };
            work.lu_solves = 0;
            work.unsymmetric_solves = 0;
            self.factor_pattern(&work, &u, lambda);
            let (target, (u_new, iterations, augmentations), stabilized_steps) =
                match self.increment(&mut work, &u, target) {
                    Ok(done) => (target, done, 0),
                    Err(failure) => {
                        work.contacts.iter_mut().for_each(|c| c.revert());
                        cutbacks += 1;
                        step *= self.options.cutback;
                        if step >= self.options.min_step {
                            continue;
                        }
                        let target = (lambda + self.options.stabilized_step).min(1.0);
                        match self.stabilized_walk(&mut work, &u, target) {
                            Some((done, pseudo_steps)) => {
                                step = self.options.stabilized_step;
                                (target, done, pseudo_steps)
                            }
                            None => {
                                return Err(SolveError::StepTooSmall {
                                    lambda,
                                    last_failure: failure,
                                    equilibrium: u,
                                })
                            }
                        }
                    }
                };
            u = u_new;
            lambda = target;
            let motion = work.at(lambda).prescribed;
            repaired = work
                .contacts
                .iter_mut()
                .fold(false, |any, c| c.commit(&model.mesh.nodes, &u, motion) | any);
            steps.push(StepReport {
                lambda,
                iterations,
                augmentations,
                unsymmetric_solves: work.unsymmetric_solves,
                lu_solves: work.lu_solves,
                stabilized_steps,
            });
            if iterations <= self.options.easy_iterations * (augmentations + 1) {
                step = (step * self.options.growth).min(self.options.max_step);
            }
        }
        if repaired {
            return Err(SolveError::StepTooSmall {
                lambda,
                last_failure: IncrementFailure::ContactPairing,
                equilibrium: u,
            });
        }
        let reaction = match evaluate(&mut work, &u, 1.0, false) {
            Ok(_) => work.residual.clone(),
            Err(f) => {
                return Err(SolveError::StepTooSmall {
                    lambda,
                    last_failure: f,
                    equilibrium: u,
                })
            }
        };
        let cost = work.evaluation_cost.plus(self.linear.cost);
        Ok(Solution {
            u,
            reaction,
            steps,
            cutbacks,
            cost,
        })
    }

    /// Analyses the factor's pattern for the contact pairs within
    /// `FACTOR_REACH` at `u`, path fraction `lambda`.
    fn factor_pattern(&mut self, work: &Work<'_, '_>, u: &[f64], lambda: f64) {
        let (x0, motion) = (&work.model.mesh.nodes, work.at(lambda).prescribed);
        let contacts = work.contacts.iter();
        let pairing = contacts.flat_map(|c| c.pairing(x0, u, motion, FACTOR_REACH));
        self.linear.factor_only(work.model.pattern(&pairing.collect::<Vec<_>>()));
    }

    /// Solves one increment from equilibrium `u0` to load factor `lambda`:
    /// the converged displacement, Newton iterations and augmentation passes.
    /// The gaps are checked once the residual is within
    /// [`AUGMENTATION_TOLERANCE`]; equilibrium to the options' tolerances is
    /// sought only once they hold, and they are checked again there.
    fn increment(
        &mut self,
        work: &mut Work<'_, '_>,
        u0: &[f64],
        lambda: f64,
    ) -> Result<Converged, IncrementFailure> {
        let mut u = u0.to_vec();
        let mut iterations = 0;
        work.converging = false;
        for pass in 0..=self.options.max_augmentations {
            evaluate(work, &u, lambda, true)?;
            let budget = self.options.max_iterations;
            let used = self.newton(work, u0, &mut u, lambda, Convergence::Gaps, budget)?;
            iterations += used;
            if !work.augment(&u, lambda) {
                let equilibrium = Convergence::Equilibrium;
                iterations += self.newton(work, u0, &mut u, lambda, equilibrium, budget - used)?;
                if !work.augment(&u, lambda) {
                    return Ok((u, iterations, pass));
                }
            }
        }
        Err(IncrementFailure::GapTolerance)
    }

    /// At most `max_iterations` Newton iterations at fixed `lambda` from `u`,
    /// whose residual and tangent `work` holds, until `convergence`. While
    /// the constrained DOFs have not reached their prescribed values (the
    /// predictor, or a predictor shortened by the line search), the missing
    /// part `d` enters as `r + K d` and is added to the correction.
    fn newton(
        &mut self,
        work: &mut Work<'_, '_>,
        u_start: &[f64],
        u: &mut Vec<f64>,
        lambda: f64,
        convergence: Convergence,
        max_iterations: usize,
    ) -> Result<usize, IncrementFailure> {
        let opts = self.options;
        let ndof = u.len();
        let mut delta = vec![0.0; ndof];
        let mut trial = vec![0.0; ndof];
        let mut d = vec![0.0; ndof];
        let mut limited = vec![0.0; ndof];
        let mut norm = free_norm(&work.residual, &work.constraints);
        let mut first_norm = f64::MIN_POSITIVE;
        for iteration in 0..max_iterations {
            let motion = work.at(lambda).prescribed;
            let predictor = work.constraints.remaining(motion, u, &mut d);
            if predictor {
                work.tangent.mul_vec(&d, &mut delta);
                work.residual
                    .iter_mut()
                    .zip(&delta)
                    .for_each(|(r, kd)| *r += kd);
            }
            if iteration == 0 {
                // Divergence reference: the first right-hand side.
                first_norm = free_norm(&work.residual, &work.constraints).max(first_norm);
            }
            let unsymmetric = work.split_symmetric_part(u, motion);
            delta
                .iter_mut()
                .zip(&work.residual)
                .for_each(|(x, r)| *x = -r);
            let preconditioner = unsymmetric.then_some(&work.symmetric_part);
            let used = self
                .linear
                .solve(
                    &work.tangent,
                    preconditioner,
                    work.constraints.fixed(),
                    work.converging,
                    &mut delta,
                )
                .map_err(IncrementFailure::LinearSolve)?;
            work.lu_solves += usize::from(used == Factorization::Lu);
            work.unsymmetric_solves += usize::from(unsymmetric);
            if predictor {
                delta.iter_mut().zip(&d).for_each(|(x, di)| *x += di);
            }
            // The step with the friction reversals held back is searched
            // first; where no point of it lowers the residual, the Newton
            // step is searched as it is.
            limited.copy_from_slice(&delta);
            let reversals = !predictor && work.limit_slip_reversal(u, motion, &mut limited, &mut trial);
            let limited_step = if reversals {
                let decrease = Acceptance::Decrease;
                self.line_search(work, u, &limited, &mut trial, lambda, norm, decrease)?
            } else {
                None
            };
            let acceptance = if predictor {
                Acceptance::Evaluable
            } else {
                Acceptance::DecreaseOrSmallest
            };
            let (alpha, new_norm, scale) = match limited_step {
                Some(taken) => {
                    std::mem::swap(&mut delta, &mut limited);
                    taken
                }
                None => self
                    .line_search(work, u, &delta, &mut trial, lambda, norm, acceptance)?
                    .expect("only a search for a decrease can end without a point"),
            };
            std::mem::swap(u, &mut trial);
            // A full Newton step that cut the residual tenfold: the next
            // tangent is close to this one and may use its factor.
            work.converging = alpha == 1.0 && limited_step.is_none() && new_norm < 0.1 * norm;
            norm = new_norm;
            let correction = alpha * delta.iter().map(|v| v * v).sum::<f64>().sqrt();
            let travel = u
                .iter()
                .zip(u_start)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt();
            let constrained = alpha == 1.0 || !predictor;
            // A residual at round-off is equilibrium whatever the correction
            // does (it can wander along a direction of almost no stiffness).
            let settled = match convergence {
                Convergence::Gaps => norm <= AUGMENTATION_TOLERANCE * scale,
                Convergence::Equilibrium => {
                    let small = opts.displacement_tolerance * travel.max(f64::MIN_POSITIVE);
                    norm <= opts.force_tolerance * scale
                        && (correction <= small || norm <= ROUND_OFF * scale)
                }
            };
            if constrained && settled {
                return Ok(iteration + 1);
            }
            if norm > 1e6 * first_norm {
                return Err(IncrementFailure::Diverged { residual: norm });
            }
        }
        Err(IncrementFailure::TooManyIterations { residual: norm })
    }

    /// Backtracking on `‖r_free‖`: halves `α` while an element fails or the
    /// point is not acceptable. Trials are residual-only (but for the full
    /// step after a fast-converging one); the accepted point is evaluated
    /// again with its tangent (the same residual), which is left in `work`.
    /// `Ok(None)`: no acceptable point ([`Acceptance::Decrease`] only).
    #[allow(clippy::too_many_arguments)]
    fn line_search(
        &self,
        work: &mut Work<'_, '_>,
        u: &[f64],
        delta: &[f64],
        trial: &mut [f64],
        lambda: f64,
        norm: f64,
        acceptance: Acceptance,
    ) -> Result<Option<(f64, f64, f64)>, IncrementFailure> {
        let mut alpha = 1.0;
        let mut last = IncrementFailure::NotFinite;
        let halvings = match acceptance {
            Acceptance::Decrease => DECREASE_HALVINGS,
            _ => self.options.line_search_halvings,
        };
        for halving in 0..=halvings {
            work.place(u, alpha, delta, trial);
            // After a fast-converging step the full Newton step is nearly
            // always taken: its tangent is evaluated with its residual.
            let likely = work.converging && acceptance != Acceptance::Decrease;
            let with_tangent = halving == 0 && likely;
            match evaluate(work, trial, lambda, with_tangent) {
                Ok(scale) => {
                    let new_norm = free_norm(&work.residual, &work.constraints);
                    let last_try = halving == halvings;
                    let accepted = match acceptance {
                        Acceptance::Evaluable => true,
                        Acceptance::Decrease => new_norm < norm,
                        Acceptance::DecreaseOrSmallest => new_norm < norm || last_try,
                    };
                    if accepted {
                        if !with_tangent {
                            evaluate(work, trial, lambda, true)?;
                        }
                        return Ok(Some((alpha, new_norm, scale)));
                    }
                }
                Err(f) => last = f,
            }
            alpha *= 0.5;
        }
        match acceptance {
            Acceptance::Decrease => Ok(None),
            _ => Err(last),
        }
    }
}

/// When a Newton pass ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Convergence {
    /// The residual within [`AUGMENTATION_TOLERANCE`]: the gaps are known
    /// well enough to decide on an augmentation.
    Gaps,
    /// The options' force and displacement tolerances.
    Equilibrium,
}

/// What a line-search point must achieve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Acceptance {
    /// Only be evaluable: a predictor's reference residual belongs to other
    /// prescribed values.
    Evaluable,
    /// A lower residual within [`DECREASE_HALVINGS`], or no point.
    Decrease,
    /// A lower residual, else the smallest step all the same.
    DecreaseOrSmallest,
}

/// Residual `r = f_int + f_c − L f_ext` (all DOFs, rigid-body slaves
/// condensed onto their bodies; `L` the load factor at path fraction
/// `lambda`) and, if asked, the tangent at `u`, into `work`; returns the
/// force scale `max(‖f_int + f_c‖, L‖f_ext‖)` with the rigid-body loads
/// counted in `f_ext`.
fn evaluate(
    work: &mut Work<'_, '_>,
    u: &[f64],
    lambda: f64,
    with_tangent: bool,
) -> Result<f64, IncrementFailure> {
    let started = std::time::Instant::now();
    let evaluated = evaluate_untimed(work, u, lambda, with_tangent);
    let seconds = started.elapsed().as_secs_f64();
    let cost = &mut work.evaluation_cost;
    if with_tangent {
        cost.evaluations += 1;
        cost.evaluation_s += seconds;
    } else {
        cost.residual_evaluations += 1;
        cost.residual_evaluation_s += seconds;
    }
    evaluated
}

fn evaluate_untimed(
    work: &mut Work<'_, '_>,
    u: &[f64],
    lambda: f64,
    with_tangent: bool,
) -> Result<f64, IncrementFailure> {
    let LoadState { loads, prescribed } = work.at(lambda);
    let tangent = with_tangent.then_some(&mut work.tangent);
    work.model
        .internal_force_on_threads(work.threads, u, &mut work.residual, tangent)
        .map_err(IncrementFailure::Element)?;
    for c in work.contacts.iter() {
        let tangent = with_tangent.then_some(&mut *work.tangent);
        c.add_force_and_tangent(
            &work.model.mesh.nodes,
            u,
            prescribed,
            &mut work.residual,
            tangent,
        );
    }
    let internal = work.residual.iter().map(|v| v * v).sum::<f64>().sqrt();
    let external = loads.abs()
        * (work.f_ext.iter().map(|v| v * v).sum::<f64>() + work.model.rigid.load_norm().powi(2))
            .sqrt();
    work.residual
        .iter_mut()
        .zip(&work.f_ext)
        .for_each(|(r, f)| *r -= loads * f);
    let tangent = with_tangent.then_some(&mut *work.tangent);
    work.model.rigid.condense(
        &work.model.mesh.nodes,
        u,
        loads,
        &mut work.residual,
        tangent,
    );
    if let Some(stabilization) = &work.stabilization {
        stabilization.add(u, &mut work.residual, with_tangent.then_some(&mut *work.tangent));
    }
    if work.residual.iter().all(|v| v.is_finite()) {
        Ok(internal.max(external))
    } else {
        Err(IncrementFailure::NotFinite)
    }
}

impl Work<'_, '_> {
    /// Load state at path fraction `lambda`.
    fn at(&self, lambda: f64) -> LoadState {
        self.from.towards(self.to, lambda)
    }

    /// `trial = u + alpha delta`, the rigid bodies' slave nodes placed.
    fn place(&self, u: &[f64], alpha: f64, delta: &[f64], trial: &mut [f64]) {
        trial
            .iter_mut()
            .zip(u.iter().zip(delta))
            .for_each(|(t, (a, b))| *t = a + alpha * b);
        self.model.rigid.place_slaves(&self.model.mesh.nodes, trial);
    }

    /// Augments every contact at `u`; `true` if a gap tolerance was
    /// exceeded (the multipliers then changed).
    fn augment(&mut self, u: &[f64], lambda: f64) -> bool {
        let motion = self.at(lambda).prescribed;
        let x0 = &self.model.mesh.nodes;
        self.contacts.iter_mut().fold(false, |any, c| c.augment(x0, u, motion) | any)
    }

    /// See [`ContactInterface::limit_slip_reversal`], with the proposed
    /// iterate placed in `trial`; `true` if `delta` changed.
    fn limit_slip_reversal(
        &self,
        u: &[f64],
        motion: f64,
        delta: &mut [f64],
        trial: &mut [f64],
    ) -> bool {
        self.place(u, 1.0, delta, trial);
        let (x0, fixed) = (&self.model.mesh.nodes, self.constraints.fixed());
        self.contacts.iter().fold(false, |any, c| {
            c.limit_slip_reversal(x0, u, trial, motion, fixed, delta) | any
        })
    }

    /// Sets `symmetric_part` to the tangent less the contacts' unsymmetric
    /// parts at `u`; `true` if the tangent is unsymmetric.
    fn split_symmetric_part(&mut self, u: &[f64], motion: f64) -> bool {
        self.symmetric_part.copy_values_from(&self.tangent);
        let x0 = &self.model.mesh.nodes;
        self.contacts.iter().fold(false, |any, c| {
            c.remove_unsymmetric_tangent(x0, u, motion, &mut self.symmetric_part) || any
        })
    }
}

/// Prescribed DOFs plus the DOFs of orphan nodes, held at zero (they would
/// make the tangent singular).
fn fixed_dofs(model: &Model) -> Vec<(usize, f64)> {
    let orphans = model.orphan_nodes().into_iter();
    let held = orphans.flat_map(|n| (0..3).map(move |i| (3 * n + i, 0.0)));
    model.dirichlet.iter().copied().chain(held).collect()
}

/// Euclidean norm of the free-DOF entries.
fn free_norm(r: &[f64], constraints: &Constraints) -> f64 {
    r.iter()
        .enumerate()
        .filter(|&(d, _)| !constraints.is_fixed(d))
        .map(|(_, v)| v * v)
        .sum::<f64>()
        .sqrt()
}
