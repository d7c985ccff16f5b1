//! A stabilized walk across a jump of the equilibrium path.
//!
//! Where the load increments fall below the minimum, the equilibrium next
//! to the last one is gone (a limit point, as when an arch snaps through),
//! or the tangent has a direction of almost no stiffness along which every
//! Newton step overshoots: skin sliding down into a very soft cushion at
//! low friction creeps that way. The walk goes on as a proximal-point
//! iteration. Pseudo-step `k` solves the increment with springs
//! `c (u − u_{k−1})` added on the free DOFs, a well-conditioned problem
//! whose solution moves part of the way, and commits the contacts (the
//! friction slips along the walk as along a load path). Once the springs'
//! force has died away below [`REST`] of the force scale, the increment is
//! solved again without them: the walk ends at an equilibrium of the model
//! itself, the springs gone.
//!
//! `c` starts at [`SPRING_FRACTION`] of the median node stiffness (the
//! tangent's diagonal) at the walk's start. Like a Levenberg–Marquardt
//! damping it halves after a pseudo-step that converged easily and grows
//! fourfold after one that failed. [`FAILED_PSEUDO_STEPS`] failures in a
//! row, [`UNSTABILIZED_ATTEMPTS`] solves without the springs that failed, or
//! the options' pseudo-steps spent end the walk: the solve then stops as
//! it would have without it.

use super::{evaluate, Converged, NewtonSolver, Work};
use crate::pressure::assembly::{Constraints, Model, SparseMatrix};

/// First spring stiffness as a fraction of the median node stiffness. The
/// seat foam at stiffness 0.25 with friction 0.15 (25 mm; median node
/// stiffness 4.0 kN/m), whose increments fall below the minimum at 59 % of
/// the weights, settled the same (pelvis 50.9 mm, sensor peak 14.79 kPa)
/// with fixed fractions 0.005, 0.01, 0.02 and 0.05, after 13, 24, 45 and
/// 109 pseudo-steps; with the halving, 0.01 takes 10.
const SPRING_FRACTION: f64 = 0.01;

/// Failed pseudo-steps in a row (each with springs four times as stiff as
/// the last) that end the walk.
const FAILED_PSEUDO_STEPS: usize = 3;

/// Solves without the springs, at most: each is tried once the springs'
/// force falls below the rest force, which a failed one lowers tenfold.
const UNSTABILIZED_ATTEMPTS: usize = 3;

/// Force of the springs, relative to the force scale, below which the
/// increment is tried without them.
const REST: f64 = 1e-5;

/// The springs of one pseudo-step: `(dof, diagonal position, stiffness)` and the
/// place they pull towards.
pub(super) struct Stabilization {
    springs: Vec<(usize, usize, f64)>,
    anchor: Vec<f64>,
}

impl Stabilization {
    /// Unit springs towards `anchor` on the free DOFs of `model`: 1 on each
    /// node's and each rigid body's translations, `r²` on a body's
    /// rotations, `r` the RMS distance of its nodes from its centre (the
    /// spring of one of its nodes, turned with it).
    fn new(
        model: &Model,
        constraints: &Constraints,
        tangent: &SparseMatrix,
        anchor: &[f64],
    ) -> Self {
        let nodes = (0..3 * model.mesh.nodes.len()).map(|d| (d, 1.0));
        let bodies = model.rigid.bodies.iter().enumerate().flat_map(|(b, body)| {
            let r2 = body
                .nodes
                .iter()
                .map(|&a| (model.mesh.nodes[a] - body.centre).norm_squared())
                .sum::<f64>()
                / body.nodes.len().max(1) as f64;
            (0..6).map(move |k| (model.rigid_dof(b, k), if k < 3 { 1.0 } else { r2 }))
        });
        let springs = nodes
            .chain(bodies)
            .filter(|&(d, _)| !constraints.is_fixed(d))
            .filter_map(|(d, c)| tangent.position(d, d).map(|p| (d, p, c)))
            .collect();
        Self {
            springs,
            anchor: anchor.to_vec(),
        }
    }

    /// Adds the springs' force at `u` to `residual` and their stiffness to `tangent`.
    pub(super) fn add(&self, u: &[f64], residual: &mut [f64], tangent: Option<&mut SparseMatrix>) {
        for &(d, _, c) in &self.springs {
            residual[d] += c * (u[d] - self.anchor[d]);
        }
        if let Some(tangent) = tangent {
            self.springs
                .iter()
                .for_each(|&(_, p, c)| tangent.add_at(p, c));
        }
    }

    /// The same springs `c` times as stiff, towards `anchor`.
    fn scaled(&self, c: f64, anchor: &[f64]) -> Self {
        let springs = self
            .springs
            .iter()
            .map(|&(d, p, k)| (d, p, c * k))
            .collect();
        Self {
            springs,
            anchor: anchor.to_vec(),
        }
    }

    /// Norm of the springs' force at `u`.
    fn force(&self, u: &[f64]) -> f64 {
        let squares = self
            .springs
            .iter()
            .map(|&(d, _, c)| (c * (u[d] - self.anchor[d])).powi(2));
        squares.sum::<f64>().sqrt()
    }
}

impl NewtonSolver {
    /// Walks from the equilibrium `u0` to path fraction `target`: the
    /// increment's result as [`Self::increment`] gives it, uncommitted, and
    /// the pseudo-steps taken; `None` where the walk ends short of it.
    pub(super) fn stabilized_walk(
        &mut self,
        work: &mut Work<'_, '_>,
        u0: &[f64],
        target: f64,
    ) -> Option<(Converged, usize)> {
        if self.options.max_stabilized_steps == 0 {
            return None;
        }
        let scale = evaluate(work, u0, target, true).ok()?;
        let stiffness = median_node_stiffness(work);
        let (mut fraction, mut rest, mut iterations) = (SPRING_FRACTION, REST * scale, 0);
        let (mut failures, mut attempts) = (0, 0);
        let mut u = u0.to_vec();
        // The springs' places on the pattern and their shares, found once.
        let unit = Stabilization::new(work.model, &work.constraints, &work.tangent, &u);
        for pseudo_step in 1..=self.options.max_stabilized_steps {
            let c = fraction * stiffness;
            work.stabilization = Some(unit.scaled(c, &u));
            self.factor_pattern(work, &u, target);
            let Ok((next, used, _)) = self.increment(work, &u, target) else {
                work.contacts.iter_mut().for_each(|c| c.revert());
                failures += 1;
                if failures == FAILED_PSEUDO_STEPS {
                    break;
                }
                fraction *= 4.0;
                continue;
            };
            (iterations, failures) = (iterations + used, 0);
            if used <= self.options.easy_iterations {
                fraction *= 0.5;
            }
            let force = work.stabilization.as_ref().map_or(0.0, |s| s.force(&next));
            u = next;
            let motion = work.at(target).prescribed;
            work.contacts.iter_mut().for_each(|c| {
                c.commit(&work.model.mesh.nodes, &u, motion);
            });
            if force > rest {
                continue;
            }
            work.stabilization = None;
            self.factor_pattern(work, &u, target);
            match self.increment(work, &u, target) {
                Ok((done, used, augmentations)) => {
                    return Some(((done, iterations + used, augmentations), pseudo_step))
                }
                Err(_) => {
                    work.contacts.iter_mut().for_each(|c| c.revert());
                    attempts += 1;
                    if attempts == UNSTABILIZED_ATTEMPTS {
                        break;
                    }
                    rest *= 0.1;
                }
            }
        }
        work.stabilization = None;
        None
    }
}

/// Median of the tangent's diagonal over the free node DOFs.
fn median_node_stiffness(work: &Work<'_, '_>) -> f64 {
    let tangent = &work.tangent;
    let mut diagonal: Vec<f64> = (0..3 * work.model.mesh.nodes.len())
        .filter(|&d| !work.constraints.is_fixed(d))
        .map(|d| tangent.get(d, d).abs())
        .collect();
    diagonal.sort_by(f64::total_cmp);
    diagonal.get(diagonal.len() / 2).copied().unwrap_or(0.0)
}
