//! Voigt notation for symmetric second- and fourth-order tensors.
//!
//! Component order (as in FEBio): `11, 22, 33, 12, 23, 13`.
//! Stress-like vectors hold the tensor components; strain-like vectors hold
//! engineering shear strains (`2 E12, 2 E23, 2 E13`), so that a 6×6 tangent
//! `D` maps `S_voigt = D · E_voigt`, and `D[(I, J)]` equals the tensor
//! component `D_ijkl` with `(i, j) = I`, `(k, l) = J`.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Index pairs `(i, j)` of the six Voigt components.
pub const VOIGT_PAIRS: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2)];

/// Voigt vector of a symmetric stress-like tensor (tensor components).
pub fn stress_to_voigt(a: &Matrix3<f64>) -> Vector6<f64> {
    Vector6::from_fn(|k, _| {
        let (i, j) = VOIGT_PAIRS[k];
        a[(i, j)]
    })
}

/// Voigt vector of a symmetric strain-like tensor (engineering shear).
pub fn strain_to_voigt(a: &Matrix3<f64>) -> Vector6<f64> {
    Vector6::from_fn(|k, _| {
        let (i, j) = VOIGT_PAIRS[k];
        if i == j {
            a[(i, j)]
        } else {
            2.0 * a[(i, j)]
        }
    })
}

/// Dyadic product `A ⊗ B` of two symmetric tensors: `(A ⊗ B)_ijkl = A_ij B_kl`.
pub fn dyad(a: &Matrix3<f64>, b: &Matrix3<f64>) -> Matrix6<f64> {
    stress_to_voigt(a) * stress_to_voigt(b).transpose()
}

/// Symmetrised product `(A ⊙ A)_ijkl = ½ (A_ik A_jl + A_il A_jk)` of a
/// symmetric tensor with itself; `I ⊙ I` is the symmetric fourth-order identity.
pub fn sym_product(a: &Matrix3<f64>) -> Matrix6<f64> {
    Matrix6::from_fn(|p, q| {
        let (i, j) = VOIGT_PAIRS[p];
        let (k, l) = VOIGT_PAIRS[q];
        0.5 * (a[(i, k)] * a[(j, l)] + a[(i, l)] * a[(j, k)])
    })
}

/// Isotropic linear elasticity tensor `λ I ⊗ I + 2 μ I ⊙ I` in Voigt form.
pub fn isotropic_tangent(lambda: f64, mu: f64) -> Matrix6<f64> {
    let i = Matrix3::identity();
    dyad(&i, &i) * lambda + sym_product(&i) * (2.0 * mu)
}

/// Lamé constants `(λ, μ)` from Young's modulus `E` (Pa) and Poisson ratio `ν`.
pub fn lame_from_young_poisson(e: f64, nu: f64) -> (f64, f64) {
    let lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    let mu = e / (2.0 * (1.0 + nu));
    (lambda, mu)
}

/// Eigenvalues and orthonormal eigenvectors (columns) of a symmetric 3×3
/// matrix by cyclic Jacobi rotations, accurate to round-off also for
/// (nearly) repeated eigenvalues (`nalgebra::SymmetricEigen` loses ~1e-10
/// there, nalgebra issue #1109, which pollutes spectral stress evaluations).
pub fn symmetric_eigen(a: &Matrix3<f64>) -> (Vector3<f64>, Matrix3<f64>) {
    let mut d = *a;
    let mut v = Matrix3::identity();
    for _sweep in 0..30 {
        let off = d[(0, 1)].powi(2) + d[(1, 2)].powi(2) + d[(0, 2)].powi(2);
        if off <= (1e-18 * d.norm()).powi(2) {
            break;
        }
        for (p, q) in [(0, 1), (1, 2), (0, 2)] {
            if d[(p, q)] != 0.0 {
                jacobi_rotation(&mut d, &mut v, p, q);
            }
        }
    }
    (d.diagonal(), v)
}

/// `d ← Rᵀ d R`, `v ← v R` for the rotation `R` in the `(p, q)` plane that
/// annihilates `d[(p, q)]`, updating only the entries it changes (the
/// rows and columns `p` and `q`).
fn jacobi_rotation(d: &mut Matrix3<f64>, v: &mut Matrix3<f64>, p: usize, q: usize) {
    let dpq = d[(p, q)];
    let theta = (d[(q, q)] - d[(p, p)]) / (2.0 * dpq);
    let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
    let c = 1.0 / (t * t + 1.0).sqrt();
    let s = t * c;
    d[(p, p)] -= t * dpq;
    d[(q, q)] += t * dpq;
    d[(p, q)] = 0.0;
    d[(q, p)] = 0.0;
    let r = 3 - p - q;
    let (drp, drq) = (d[(r, p)], d[(r, q)]);
    d[(r, p)] = c * drp - s * drq;
    d[(r, q)] = s * drp + c * drq;
    d[(p, r)] = d[(r, p)];
    d[(q, r)] = d[(r, q)];
    for k in 0..3 {
        let (vkp, vkq) = (v[(k, p)], v[(k, q)]);
        v[(k, p)] = c * vkp - s * vkq;
        v[(k, q)] = s * vkp + c * vkq;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_eigen_is_accurate_for_close_eigenvalues() {
        let q = nalgebra::Rotation3::from_euler_angles(0.4, -1.2, 2.0).into_inner();
        for gap in [0.3, 3e-3, 1e-7, 0.0] {
            let a =
                q * Matrix3::from_diagonal(&Vector3::new(1.25 + gap, 1.25, 0.37)) * q.transpose();
            let (ev, v) = symmetric_eigen(&a);
            let residual = v * Matrix3::from_diagonal(&ev) * v.transpose() - a;
            assert!(
                residual.norm() < 1e-15 * a.norm(),
                "gap {gap}: residual {:e}",
                residual.norm()
            );
            assert!((v.transpose() * v - Matrix3::identity()).norm() < 1e-15);
        }
    }

    #[test]
    fn isotropic_tangent_reproduces_hooke_law() {
        let (lambda, mu) = lame_from_young_poisson(1.0e3, 0.3);
        let eps = Matrix3::new(1.0, 0.2, 0.3, 0.2, -0.5, 0.1, 0.3, 0.1, 0.7) * 1e-3;
        let sigma = Matrix3::identity() * (lambda * eps.trace()) + eps * (2.0 * mu);
        let voigt = isotropic_tangent(lambda, mu) * strain_to_voigt(&eps);
        assert!((voigt - stress_to_voigt(&sigma)).norm() < 1e-12);
    }
}
