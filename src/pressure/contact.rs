//! Contact interfaces: forces and tangents that the Newton solver adds to
//! the element residual, with per-step history (friction) and augmented
//! Lagrangian multiplier updates.

mod gap;
mod node_to_surface;
#[cfg(test)]
mod tests;

pub use node_to_surface::{
    contact_area, face_pressures, total_force, ContactSettings, Master, NodeContact, NodeToSurface,
};

use super::assembly::SparseMatrix;
use nalgebra::Vector3;

/// A contact interface as seen by the solver.
///
/// Forces follow the residual convention: the interface adds `∂Π_c/∂u`
/// (the negative of the contact force on the bodies) to `force`.
pub trait ContactInterface {
    /// Node groups whose DOFs the interface couples (extra sparsity pattern).
    fn couplings(&self) -> Vec<Vec<usize>>;

    /// The groups of [`Self::couplings`] that the tangent fills until the
    /// next [`Self::commit`] for the slaves closer than `within` to their
    /// master at `u`: each with the master it is paired with.
    fn pairing(&self, x0: &[Vector3<f64>], u: &[f64], lambda: f64, within: f64) -> Vec<Vec<usize>>;

    /// Adds the contact residual and, if given, its tangent at displacement
    /// `u` and load factor `lambda`; `x0` are the reference node positions.
    fn add_force_and_tangent(
        &self,
        x0: &[Vector3<f64>],
        u: &[f64],
        lambda: f64,
        force: &mut [f64],
        tangent: Option<&mut SparseMatrix>,
    );

    /// Subtracts from `tangent` the unsymmetric part of what
    /// [`Self::add_force_and_tangent`] adds at `u` (the friction of sliding
    /// nodes following their pressure, and turning with a deformable
    /// master's tangent plane), leaving a symmetric approximation
    /// for the preconditioner; `false` if there was none.
    fn remove_unsymmetric_tangent(
        &self,
        x0: &[Vector3<f64>],
        u: &[f64],
        lambda: f64,
        tangent: &mut SparseMatrix,
    ) -> bool;

    /// Changes a Newton correction `delta` from `u`, which proposes the
    /// iterate `next = u + delta`, where it would turn a sliding slave
    /// node's friction round: such a node moves instead to the centre of its
    /// stick region (see the implementation). DOFs that are `fixed` keep
    /// their correction. `true` if `delta` changed.
    fn limit_slip_reversal(
        &self,
        x0: &[Vector3<f64>],
        u: &[f64],
        next: &[f64],
        lambda: f64,
        fixed: &[bool],
        delta: &mut [f64],
    ) -> bool;

    /// Augmented Lagrangian update after a converged solve: returns `true`
    /// if the gap tolerance is violated and multipliers were updated (so the
    /// increment must be solved again).
    fn augment(&mut self, x0: &[Vector3<f64>], u: &[f64], lambda: f64) -> bool;

    /// Accepts the converged increment (multipliers, friction history) and
    /// pairs the slaves anew for the next one: returns `true` if a slave
    /// that carries force, before or after, changed its master segment (so
    /// the converged forces were those of the old pairing).
    fn commit(&mut self, x0: &[Vector3<f64>], u: &[f64], lambda: f64) -> bool;

    /// Discards multiplier updates since the last commit (failed increment).
    fn revert(&mut self);
}
