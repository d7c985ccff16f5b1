//! Total-Lagrangian solid tetrahedra (TET4 and TET10).
//!
//! Given reference nodal coordinates `x0` (m) and current nodal displacements
//! `u` (m), an element returns its internal force `f = ∫ B̃ᵀ S dV0` (N) and
//! tangent stiffness `K = ∂f/∂u = ∫ (BᵀDB + G) dV0` (N/m), with `G` the
//! geometric (initial-stress) stiffness `(∇N_a · S ∇N_b) I`. DOFs are
//! node-major: `[u1x, u1y, u1z, u2x, …]`. The equilibrium residual of an
//! assembled mesh is `f_int − f_ext`.
//!
//! Materials reporting [`Kinematics::Small`] are integrated geometrically
//! linearly (`B` built with `F̃ = I`, no geometric stiffness).
//!
//! TET10 (quadratic, 4 Gauss points) is the element for the nearly
//! incompressible soft tissue (ν = 0.49), for which linear TET4 locks;
//! TET4 is provided for cushions and comparisons. A triangular membrane
//! ([`membrane_force_and_stiffness`]) carries the skin.

mod membrane;
mod shape;
#[cfg(test)]
mod tests;

pub use membrane::{membrane_force_and_stiffness, membrane_strain_energy, MembraneSection};
pub use shape::{Shape, Tet10, Tet4, TET10_EDGES};

use super::material::{Kinematics, Material};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use std::fmt;

/// Why an element could not be evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ElementError {
    /// Reference Jacobian determinant `≤ 0` at a Gauss point (bad node order
    /// or degenerate geometry).
    DegenerateReference { gauss_point: usize, det_j0: f64 },
    /// Current `det F ≤ 0` (or not finite) at a Gauss point (element turned
    /// inside out); a Newton solver should cut back its increment.
    Inverted { gauss_point: usize, det_f: f64 },
    /// `F` so distorted at a Gauss point that `det C = det² F` is lost to
    /// round-off in `C = FᵀF` (stretches of 10⁴ and more, only ever met on a
    /// diverging Newton trial), so the materials cannot use `C⁻¹`.
    Distorted { gauss_point: usize, det_f: f64 },
}

impl fmt::Display for ElementError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::DegenerateReference {
                gauss_point,
                det_j0,
            } => {
                write!(f, "degenerate reference element: det J0 = {det_j0:e} at Gauss point {gauss_point}")
            }
            Self::Inverted { gauss_point, det_f } => {
                write!(
                    f,
                    "inverted element: det F = {det_f:e} at Gauss point {gauss_point}"
                )
            }
            Self::Distorted { gauss_point, det_f } => write!(
                f,
                "element distorted beyond round-off (det F = {det_f:e}) at Gauss point {gauss_point}"
            ),
        }
    }
}

impl std::error::Error for ElementError {}

/// Signature of the TET4 and TET10 kernels: the internal force, with the
/// tangent stiffness added into the given matrix when there is one (a
/// residual-only evaluation skips the material tangent and the element
/// matrix; the force is the same to the bit).
pub type Kernel<const N: usize, const D: usize> = fn(
    &[Vector3<f64>; N],
    &[Vector3<f64>; N],
    &dyn Material,
    Option<&mut SMatrix<f64, D, D>>,
) -> Result<SVector<f64, D>, ElementError>;

/// Internal force of a TET4 element; its tangent stiffness is added into
/// `stiffness` if given.
pub fn tet4_internal_force(
    x0: &[Vector3<f64>; 4],
    u: &[Vector3<f64>; 4],
    mat: &dyn Material,
    stiffness: Option<&mut SMatrix<f64, 12, 12>>,
) -> Result<SVector<f64, 12>, ElementError> {
    internal_force::<Tet4, 4, 12>(x0, u, mat, stiffness)
}

/// Internal force of a TET10 element (C3D10 node order); its tangent
/// stiffness is added into `stiffness` if given.
pub fn tet10_internal_force(
    x0: &[Vector3<f64>; 10],
    u: &[Vector3<f64>; 10],
    mat: &dyn Material,
    stiffness: Option<&mut SMatrix<f64, 30, 30>>,
) -> Result<SVector<f64, 30>, ElementError> {
    internal_force::<Tet10, 10, 30>(x0, u, mat, stiffness)
}

/// Stored strain energy `∫ W(F) dV0` (J) of a TET4 element.
pub fn tet4_strain_energy(
    x0: &[Vector3<f64>; 4],
    u: &[Vector3<f64>; 4],
    mat: &dyn Material,
) -> Result<f64, ElementError> {
    strain_energy::<Tet4, 4>(x0, u, mat)
}

/// Stored strain energy `∫ W(F) dV0` (J) of a TET10 element.
pub fn tet10_strain_energy(
    x0: &[Vector3<f64>; 10],
    u: &[Vector3<f64>; 10],
    mat: &dyn Material,
) -> Result<f64, ElementError> {
    strain_energy::<Tet10, 10>(x0, u, mat)
}

/// Cauchy stress (Pa) at the single Gauss point of a TET4 element.
pub fn tet4_cauchy_stress(
    x0: &[Vector3<f64>; 4],
    u: &[Vector3<f64>; 4],
    mat: &dyn Material,
) -> Result<[Matrix3<f64>; 1], ElementError> {
    cauchy_stresses::<Tet4, 4, 1>(x0, u, mat)
}

/// Cauchy stresses (Pa) at the four Gauss points of a TET10 element.
pub fn tet10_cauchy_stress(
    x0: &[Vector3<f64>; 10],
    u: &[Vector3<f64>; 10],
    mat: &dyn Material,
) -> Result<[Matrix3<f64>; 4], ElementError> {
    cauchy_stresses::<Tet10, 10, 4>(x0, u, mat)
}

/// Consistent nodal volumes `∫ N_a dV0` (m³) of a TET4 element: a uniform
/// body force density `b` (N/m³) gives nodal forces `b ∫ N_a dV0`.
pub fn tet4_nodal_volumes(x0: &[Vector3<f64>; 4]) -> Result<[f64; 4], ElementError> {
    nodal_volumes::<Tet4, 4>(x0)
}

/// Consistent nodal volumes `∫ N_a dV0` (m³) of a TET10 element (negative
/// at the corners of a straight-edged element: `−V/20`, mid-edge `V/5`).
pub fn tet10_nodal_volumes(x0: &[Vector3<f64>; 10]) -> Result<[f64; 10], ElementError> {
    nodal_volumes::<Tet10, 10>(x0)
}

fn nodal_volumes<S: Shape<N>, const N: usize>(
    x0: &[Vector3<f64>; N],
) -> Result<[f64; N], ElementError> {
    let zero = [Vector3::zeros(); N];
    let mut out = [0.0; N];
    for (gp, point) in S::RULE.iter().enumerate() {
        let dv = point_kinematics::<S, N>(x0, &zero, gp)?.dv;
        for (o, n) in out.iter_mut().zip(S::values(&point.xi)) {
            *o += n * dv;
        }
    }
    Ok(out)
}

/// Kinematics at one Gauss point.
struct PointKinematics<const N: usize> {
    /// Reference gradients `∇_X N_a`.
    grads: [Vector3<f64>; N],
    /// Deformation gradient `F = I + Σ u_a ⊗ ∇_X N_a`.
    f: Matrix3<f64>,
    /// Integration weight times `det J0` (reference volume share) (m³).
    dv: f64,
}

fn point_kinematics<S: Shape<N>, const N: usize>(
    x0: &[Vector3<f64>; N],
    u: &[Vector3<f64>; N],
    gauss_point: usize,
) -> Result<PointKinematics<N>, ElementError> {
    let point = &S::RULE[gauss_point];
    let dn = S::natural_gradients(&point.xi);
    let j0 = (0..N).fold(Matrix3::zeros(), |j, a| j + x0[a] * dn[a].transpose());
    let det_j0 = j0.determinant();
    let j0_inv_t = match j0.try_inverse() {
        Some(inv) if det_j0 > 0.0 => inv.transpose(),
        _ => {
            return Err(ElementError::DegenerateReference {
                gauss_point,
                det_j0,
            })
        }
    };
    let grads = dn.map(|g| j0_inv_t * g);
    let f = (0..N).fold(Matrix3::identity(), |f, a| f + u[a] * grads[a].transpose());
    let det_f = f.determinant();
    if !(det_f > 0.0) {
        return Err(ElementError::Inverted { gauss_point, det_f });
    }
    if !((f.transpose() * f).determinant() > 0.5 * det_f * det_f) {
        return Err(ElementError::Distorted { gauss_point, det_f });
    }
    Ok(PointKinematics {
        grads,
        f,
        dv: point.weight * det_j0,
    })
}

/// Strain–displacement matrix `B` (6 × 3N): `δE_voigt = B δu` with
/// `δE = sym(F̃ᵀ δF)` (engineering shear, Voigt order 11, 22, 33, 12, 23, 13).
fn b_matrix<const N: usize, const D: usize>(
    grads: &[Vector3<f64>; N],
    fb: &Matrix3<f64>,
) -> SMatrix<f64, 6, D> {
    let mut b = SMatrix::<f64, 6, D>::zeros();
    for (a, g) in grads.iter().enumerate() {
        for i in 0..3 {
            let r = fb.row(i);
            let col = 3 * a + i;
            b[(0, col)] = r[0] * g[0];
            b[(1, col)] = r[1] * g[1];
            b[(2, col)] = r[2] * g[2];
            b[(3, col)] = r[0] * g[1] + r[1] * g[0];
            b[(4, col)] = r[1] * g[2] + r[2] * g[1];
            b[(5, col)] = r[0] * g[2] + r[2] * g[0];
        }
    }
    b
}

/// Geometric stiffness `G_ab = (∇N_a · S ∇N_b) I` added to `k`, scaled by `dv`.
fn add_geometric_stiffness<const N: usize, const D: usize>(
    k: &mut SMatrix<f64, D, D>,
    grads: &[Vector3<f64>; N],
    s: &Matrix3<f64>,
    dv: f64,
) {
    for a in 0..N {
        let sga = s * grads[a];
        for b in 0..N {
            let gab = sga.dot(&grads[b]) * dv;
            for i in 0..3 {
                k[(3 * a + i, 3 * b + i)] += gab;
            }
        }
    }
}

fn internal_force<S: Shape<N>, const N: usize, const D: usize>(
    x0: &[Vector3<f64>; N],
    u: &[Vector3<f64>; N],
    mat: &dyn Material,
    mut stiffness: Option<&mut SMatrix<f64, D, D>>,
) -> Result<SVector<f64, D>, ElementError> {
    const { assert!(D == 3 * N) };
    let kin = mat.kinematics();
    let mut force = SVector::<f64, D>::zeros();
    for gp in 0..S::RULE.len() {
        let pk = point_kinematics::<S, N>(x0, u, gp)?;
        let b = b_matrix::<N, D>(&pk.grads, &kin.variation_basis(&pk.f));
        let s = match stiffness.as_deref_mut() {
            Some(k) => {
                let (s, tangent) = mat.stress_and_tangent(&pk.f);
                *k += b.transpose() * (tangent * pk.dv) * b;
                if kin == Kinematics::Finite {
                    add_geometric_stiffness(k, &pk.grads, &s, pk.dv);
                }
                s
            }
            None => mat.stress(&pk.f),
        };
        force += b.transpose() * crate::pressure::tensor::stress_to_voigt(&s) * pk.dv;
    }
    Ok(force)
}

fn strain_energy<S: Shape<N>, const N: usize>(
    x0: &[Vector3<f64>; N],
    u: &[Vector3<f64>; N],
    mat: &dyn Material,
) -> Result<f64, ElementError> {
    (0..S::RULE.len()).try_fold(0.0, |sum, gp| {
        let pk = point_kinematics::<S, N>(x0, u, gp)?;
        Ok(sum + mat.energy(&pk.f) * pk.dv)
    })
}

fn cauchy_stresses<S: Shape<N>, const N: usize, const P: usize>(
    x0: &[Vector3<f64>; N],
    u: &[Vector3<f64>; N],
    mat: &dyn Material,
) -> Result<[Matrix3<f64>; P], ElementError> {
    debug_assert_eq!(P, S::RULE.len());
    let mut out = [Matrix3::zeros(); P];
    for (gp, sigma) in out.iter_mut().enumerate() {
        let f = point_kinematics::<S, N>(x0, u, gp)?.f;
        *sigma = crate::pressure::material::cauchy_stress(mat, &f);
    }
    Ok(out)
}
