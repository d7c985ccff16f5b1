//! Linear triangular membrane (the thesis's skin shells, §5.2.1, without
//! bending stiffness, which a skin a few millimetres thick on soft tissue
//! does not need): total-Lagrangian, St. Venant–Kirchhoff in plane stress.
//!
//! In-plane reference coordinates `X` (2D, an orthonormal basis of the
//! reference triangle), `F = Σ x_a ⊗ ∇N_a` (3 × 2), `E = (FᵀF − I)/2`,
//! `S = λ̂ tr(E) I + 2 μ E` with the plane-stress `λ̂ = 2λμ/(λ + 2μ)`;
//! energy `t A0 (λ̂ tr(E)²/2 + μ E:E)`, nodal force `t A0 F S ∇N_a`.

use super::ElementError;
use nalgebra::{Matrix2, Matrix3x2, SMatrix, SVector, Vector2, Vector3};

/// Skin membrane: thickness (m), Young's modulus (Pa) and Poisson's ratio.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MembraneSection {
    pub thickness: f64,
    pub young: f64,
    pub poisson: f64,
}

impl MembraneSection {
    /// Plane-stress `λ̂` and `μ` (Pa).
    fn lame(&self) -> (f64, f64) {
        let (e, nu) = (self.young, self.poisson);
        (e * nu / (1.0 - nu * nu), e / (2.0 * (1.0 + nu)))
    }
}

/// Reference area and shape-function gradients `∇N_a` in the triangle's
/// own plane.
fn reference(x0: &[Vector3<f64>; 3]) -> Result<(f64, [Vector2<f64>; 3]), ElementError> {
    let (a, b) = (x0[1] - x0[0], x0[2] - x0[0]);
    let normal = a.cross(&b);
    let area = normal.norm() / 2.0;
    if area <= 1e-14 * a.norm_squared().max(b.norm_squared()) {
        return Err(ElementError::DegenerateReference {
            gauss_point: 0,
            det_j0: 2.0 * area,
        });
    }
    let e1 = a / a.norm();
    let e2 = normal.cross(&e1) / normal.norm();
    let p = [Vector2::zeros(), Vector2::new(a.dot(&e1), 0.0), Vector2::new(b.dot(&e1), b.dot(&e2))];
    // ∇N_a = (perpendicular of the opposite edge) / (2 A0).
    let gradient = |i: usize| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let edge = p[k] - p[j];
        Vector2::new(-edge.y, edge.x) / (2.0 * area)
    };
    Ok((area, [gradient(0), gradient(1), gradient(2)]))
}

/// `F`, `E` and `S` of the current nodal positions `x`.
fn strain_and_stress(
    section: &MembraneSection,
    x: &[Vector3<f64>; 3],
    gradients: &[Vector2<f64>; 3],
) -> (Matrix3x2<f64>, Matrix2<f64>, Matrix2<f64>) {
    let f: Matrix3x2<f64> = (0..3).map(|a| x[a] * gradients[a].transpose()).sum();
    let e = (f.transpose() * f - Matrix2::identity()) / 2.0;
    let (lambda, mu) = section.lame();
    let s = Matrix2::identity() * (lambda * e.trace()) + e * (2.0 * mu);
    (f, e, s)
}

fn current(x0: &[Vector3<f64>; 3], u: &[Vector3<f64>; 3]) -> [Vector3<f64>; 3] {
    [x0[0] + u[0], x0[1] + u[1], x0[2] + u[2]]
}

/// Strain energy (J) at displacements `u`.
pub fn membrane_strain_energy(
    section: &MembraneSection,
    x0: &[Vector3<f64>; 3],
    u: &[Vector3<f64>; 3],
) -> Result<f64, ElementError> {
    let (area, gradients) = reference(x0)?;
    let (_, e, s) = strain_and_stress(section, &current(x0, u), &gradients);
    Ok(section.thickness * area * (s.component_mul(&e)).sum() / 2.0)
}

/// Internal force (N, node-major) and tangent stiffness (N/m) at `u`.
pub fn membrane_force_and_stiffness(
    section: &MembraneSection,
    x0: &[Vector3<f64>; 3],
    u: &[Vector3<f64>; 3],
) -> Result<(SVector<f64, 9>, SMatrix<f64, 9, 9>), ElementError> {
    let (area, gradients) = reference(x0)?;
    let (f, _, s) = strain_and_stress(section, &current(x0, u), &gradients);
    let (lambda, mu) = section.lame();
    let volume = section.thickness * area;
    let mut force = SVector::<f64, 9>::zeros();
    for a in 0..3 {
        force.fixed_rows_mut::<3>(3 * a).copy_from(&(f * s * gradients[a] * volume));
    }
    let mut stiffness = SMatrix::<f64, 9, 9>::zeros();
    for b in 0..3 {
        for k in 0..3 {
            // Variation of x_b along axis k: δF = e_k ⊗ ∇N_b.
            let mut df = Matrix3x2::zeros();
            df.set_row(k, &gradients[b].transpose());
            let h = f.transpose() * df;
            let de = (h + h.transpose()) / 2.0;
            let ds = Matrix2::identity() * (lambda * de.trace()) + de * (2.0 * mu);
            let dp = df * s + f * ds;
            for a in 0..3 {
                stiffness
                    .fixed_view_mut::<3, 1>(3 * a, 3 * b + k)
                    .copy_from(&(dp * gradients[a] * volume));
            }
        }
    }
    Ok((force, stiffness))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SKIN: MembraneSection = MembraneSection {
        thickness: 0.002,
        young: 0.15e6,
        poisson: 0.46,
    };

    fn triangle() -> [Vector3<f64>; 3] {
        [
            Vector3::new(0.01, -0.02, 0.03),
            Vector3::new(0.05, 0.0, 0.02),
            Vector3::new(0.02, 0.03, 0.05),
        ]
    }

    fn displacements(scale: f64) -> [Vector3<f64>; 3] {
        [
            Vector3::new(0.002, -0.001, 0.0005),
            Vector3::new(-0.003, 0.002, 0.001),
            Vector3::new(0.001, 0.004, -0.002),
        ]
        .map(|v| v * scale)
    }

    /// Node-major 9-vector of `u` perturbed at DOF `d` by `h`.
    fn perturbed(u: &[Vector3<f64>; 3], d: usize, h: f64) -> [Vector3<f64>; 3] {
        let mut v = *u;
        v[d / 3][d % 3] += h;
        v
    }

    #[test]
    fn force_and_tangent_match_finite_differences() {
        let (x0, u) = (triangle(), displacements(3.0));
        let (force, stiffness) = membrane_force_and_stiffness(&SKIN, &x0, &u).unwrap();
        let h = 1e-7;
        for d in 0..9 {
            let energy = |s: f64| membrane_strain_energy(&SKIN, &x0, &perturbed(&u, d, s * h)).unwrap();
            let fd_force = (energy(1.0) - energy(-1.0)) / (2.0 * h);
            assert!((fd_force - force[d]).abs() <= 1e-6 * force.amax(), "force {d}: {fd_force} vs {}", force[d]);
            let plus = membrane_force_and_stiffness(&SKIN, &x0, &perturbed(&u, d, h)).unwrap().0;
            let minus = membrane_force_and_stiffness(&SKIN, &x0, &perturbed(&u, d, -h)).unwrap().0;
            let column = (plus - minus) / (2.0 * h);
            let error = (column - stiffness.column(d)).amax();
            assert!(error <= 1e-6 * stiffness.amax(), "column {d}: {error:e}");
        }
    }

    /// A rigid rotation and translation strain nothing; an equibiaxial
    /// stretch `s` stores `t A0 (λ̂ + μ) · 2 e²` with `e = (s² − 1)/2`.
    #[test]
    fn rigid_motion_is_free_and_equibiaxial_stretch_matches_closed_form() {
        let x0 = triangle();
        let rotation = nalgebra::Rotation3::from_euler_angles(0.3, -0.5, 1.1);
        let shift = Vector3::new(0.1, -0.2, 0.05);
        let rigid = x0.map(|x| rotation * x + shift - x);
        let (force, _) = membrane_force_and_stiffness(&SKIN, &x0, &rigid).unwrap();
        assert!(force.amax() < 1e-12, "{force}");
        let stretch = 1.2;
        let centre = (x0[0] + x0[1] + x0[2]) / 3.0;
        let stretched = x0.map(|x| (x - centre) * (stretch - 1.0));
        let area = (x0[1] - x0[0]).cross(&(x0[2] - x0[0])).norm() / 2.0;
        let e = (stretch * stretch - 1.0) / 2.0;
        let (lambda, mu) = SKIN.lame();
        let expected = SKIN.thickness * area * 2.0 * (lambda + mu) * e * e;
        let energy = membrane_strain_energy(&SKIN, &x0, &stretched).unwrap();
        assert!((energy / expected - 1.0).abs() < 1e-12, "{energy} vs {expected}");
    }
}
