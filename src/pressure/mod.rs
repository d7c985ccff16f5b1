//! Implicit nonlinear finite-element building blocks for the seat-pressure
//! (buttocks-on-cushion) model of Verver (2004), Chapter 5, kept as separate
//! pieces in the manner of FEBio:
//!
//! * [`material`]: hyperelastic materials (`W`, 2nd Piola–Kirchhoff `S`,
//!   consistent tangent `∂S/∂E`);
//! * [`element`]: total-Lagrangian TET4 and TET10 solid elements (internal
//!   force, material + geometric tangent stiffness, consistent nodal
//!   volumes for body forces);
//! * [`mesh`]: tetrahedral meshes with regions, node sets and face sets; a
//!   structured box mesher (Kuhn split, conforming), a voxel mesher of
//!   implicitly classified solids, a Gmsh MSH 4.1 ASCII importer and a
//!   quality report;
//! * [`assembly`]: a [`assembly::Model`] (mesh, one material section per
//!   region, gravity, nodal and traction loads, prescribed displacements)
//!   assembled into a global residual and a sparse CSC tangent whose
//!   pattern is built once and refilled in place every iteration;
//! * [`contact`]: the [`contact::ContactInterface`] the solver drives and
//!   its node-to-surface implementation (rigid plane or deformable surface
//!   master; augmented Lagrangian normal contact with a gap tolerance,
//!   regularized Coulomb friction, per-node pressure and shear);
//! * [`rigid`]: rigid bodies (bones) with six DOFs each (finite rotation
//!   vector, exact tangent) that mesh nodes follow by master–slave
//!   elimination, dead point loads, spherical joints; prescribed body DOFs
//!   via `Model::rigid_dof`;
//! * [`buttocks`]: procedural seated buttocks–thigh geometry
//!   (superellipsoid skin, pelvis with ischial tuberosities, sacrum,
//!   femora; 50th-percentile-male parameters) meshed by the voxel mesher;
//! * [`seated`]: the thesis Ch. 5 load case — bones as rigid bodies, upper
//!   body weight on the pelvis, hip joints, frictional contact with a rigid
//!   plane or the soft cushion; peak/mean pressure, contact area, AP
//!   shear, SPD% of a 16 × 16 pressure mat, tissue von Mises under the
//!   tuberosities and near the coccyx; the thesis's Chapter 5 cases
//!   ([`seated::chapter5`]) and VTU/CSV/SVG output;
//! * [`calculix`]: the cross-check against CalculiX — one shared problem
//!   (a tissue dome of decoupled Mooney–Rivlin TET10 pressed on a rigid
//!   plane) written as a ccx input deck from the same mesh, solved by both,
//!   contact force, contact nodes and displacement field compared;
//! * [`solver`]: quasi-static Newton–Raphson over a load factor with a
//!   prescribed-displacement predictor, faer sparse `L D Lᵀ` (single
//!   precision, double where that fails) of the tangent without the
//!   friction's unsymmetric couplings, on the pattern of the increment's
//!   contact pairs, preconditioning GMRES (LU as the fallback; symbolic
//!   factorizations reused), element evaluations on the solver's threads,
//!   residual line search, adaptive load stepping, a stabilized
//!   (proximal-point) walk where the equilibrium path jumps, and a
//!   [`solver::SolveError`] instead of panics.
//!
//! A solve: build a `Model`, create contact interfaces from its face sets,
//! call `NewtonSolver::solve(&model, &mut [&mut contact])`, then read
//! `Solution::u`, `Solution::reaction` and `NodeToSurface::results`.
//! On a 0.4 × 0.4 × 0.1 m TET10 foam block (9 801 nodes, 29 403 DOF) one
//! Newton iteration takes ≈ 0.48 s on one core (`cargo test --release
//! --lib cushion_block_benchmark -- --ignored --nocapture`).
//!
//! Conventions: SI units; Voigt order `11, 22, 33, 12, 23, 13` with
//! engineering shear strain (see [`tensor`]); element and global DOFs
//! node-major `[u1x, u1y, u1z, u2x, …]`.

pub mod assembly;
pub mod buttocks;
pub mod calculix;
pub mod contact;
pub mod element;
pub mod material;
pub mod mesh;
pub mod rigid;
pub mod seated;
pub mod solver;
pub mod tensor;
#[cfg(test)]
mod test_util;
