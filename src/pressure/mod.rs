//! Implicit nonlinear finite-element building blocks for the seat-pressure
//! (buttocks-on-cushion) model of Verver (2004), Chapter 5.
//!
//! * [`material`]: hyperelastic materials (`W`, 2nd Piola–Kirchhoff `S`,
//!   consistent tangent `∂S/∂E`);
//! * [`element`]: total-Lagrangian TET4 and TET10 solid elements (internal
//!   force, material + geometric tangent stiffness).
//!
//! Conventions: SI units; Voigt order `11, 22, 33, 12, 23, 13` with
//! engineering shear strain (see [`tensor`]); element DOFs node-major
//! `[u1x, u1y, u1z, u2x, …]`.

pub mod assembly;
pub mod contact;
pub mod element;
pub mod material;
pub mod mesh;
pub mod solver;
pub mod tensor;
#[cfg(test)]
mod test_util;
