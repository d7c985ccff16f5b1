//! Verification of the materials: reference state, stress = ∂W/∂E, tangent =
//! ∂S/∂E (central differences), objectivity, isotropy, small-strain moduli.

use super::*;
use crate::pressure::tensor::{strain_to_voigt, stress_to_voigt};
use crate::pressure::test_util::{random_rotation, two_term_foam_terms, Rng};
use nalgebra::{Matrix6, Vector6};

const H: f64 = 1e-6;

fn test_foam() -> Hyperfoam {
    Hyperfoam::new(two_term_foam_terms())
}

/// Every material, with a modulus scale for absolute tolerances.
fn materials() -> Vec<(&'static str, Box<dyn Material>, f64)> {
    vec![
        (
            "thesis Mooney-Rivlin",
            Box::new(CompressibleMooneyRivlin::thesis_soft_tissue()),
            1e4,
        ),
        (
            "neo-Hookean",
            Box::new(NeoHookean::from_young_poisson(3.0e4, 0.45)),
            1e4,
        ),
        (
            "decoupled Mooney-Rivlin",
            Box::new(DecoupledMooneyRivlin::from_poisson(1.65e3, 3.35e3, 0.49)),
            1e4,
        ),
        (
            "linear elastic",
            Box::new(LinearElastic::new(SKIN_E, SKIN_NU)),
            SKIN_E,
        ),
        (
            "St. Venant-Kirchhoff",
            Box::new(StVenantKirchhoff::new(SKIN_E, SKIN_NU)),
            SKIN_E,
        ),
        (
            "hyperfoam default",
            Box::new(Hyperfoam::seat_foam_default()),
            1e5,
        ),
        ("hyperfoam two-term", Box::new(test_foam()), 1e5),
        (
            "hyperfoam alpha = 2 (thesis soft cushion)",
            Box::new(crate::pressure::seated::soft_cushion_foam()),
            1e5,
        ),
        (
            "hyperfoam alpha = 2, nu = 0.3",
            Box::new(Hyperfoam::new(vec![HyperfoamTerm { mu: 1e5, alpha: 2.0, nu: 0.3 }])),
            1e5,
        ),
    ]
}

/// Deformation gradients: identity, uniaxial (repeated eigenvalues), simple
/// shear, and random ones at J ≈ 1.1 and J ≈ 0.5 (compression).
fn deformations() -> Vec<Matrix3<f64>> {
    let mut rng = Rng::new(7);
    let mut random_at = |j: f64| {
        let f = Matrix3::identity() + rng.matrix(0.3);
        f * (j / f.determinant()).cbrt()
    };
    vec![
        Matrix3::identity(),
        Matrix3::from_diagonal(&Vector3::new(0.5, 1.0, 1.0)),
        Matrix3::new(1.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        random_at(1.1),
        random_at(0.5),
        random_at(0.5),
    ]
}

fn basis(k: usize) -> Matrix3<f64> {
    let mut e = Matrix3::zeros();
    e[(k / 3, k % 3)] = 1.0;
    e
}

/// Relative error of `P = F̃ S` against the central difference of `W`.
fn stress_energy_error(mat: &dyn Material, f: &Matrix3<f64>) -> f64 {
    let p = mat
        .kinematics()
        .first_piola(f, &mat.stress_and_tangent(f).0);
    let fd = Matrix3::from_fn(|i, j| {
        let df = basis(3 * i + j) * H;
        (mat.energy(&(f + df)) - mat.energy(&(f - df))) / (2.0 * H)
    });
    (fd - p).norm() / p.norm().max(1.0)
}

/// Relative error of `D : δE` against the central difference of `S` along
/// the nine directions `δF = e_i ⊗ e_j`.
fn tangent_error(mat: &dyn Material, f: &Matrix3<f64>) -> f64 {
    let (_, d) = mat.stress_and_tangent(f);
    let fb = mat.kinematics().variation_basis(f);
    let (mut err, mut norm) = (0.0, 0.0);
    for k in 0..9 {
        let df = basis(k) * H;
        let ds = mat.stress_and_tangent(&(f + df)).0 - mat.stress_and_tangent(&(f - df)).0;
        let fd = stress_to_voigt(&(ds / (2.0 * H)));
        let de = fb.transpose() * basis(k);
        let predicted = d * strain_to_voigt(&((de + de.transpose()) * 0.5));
        err += (fd - predicted).norm_squared();
        norm += predicted.norm_squared();
    }
    (err / norm).sqrt()
}

#[test]
fn reference_state_is_stress_free() {
    for (name, mat, scale) in materials() {
        let (s, _) = mat.stress_and_tangent(&Matrix3::identity());
        assert!(s.norm() < 1e-10 * scale, "{name}: |S(I)| = {:e}", s.norm());
        assert!(
            mat.energy(&Matrix3::identity()).abs() < 1e-10 * scale,
            "{name}: W(I) != 0"
        );
    }
}

#[test]
fn stress_is_energy_derivative() {
    let mut worst: f64 = 0.0;
    for (name, mat, _) in materials() {
        for f in deformations().iter().skip(1) {
            let err = stress_energy_error(mat.as_ref(), f);
            assert!(err < 1e-6, "{name}: stress vs dW/dF error {err:e}");
            worst = worst.max(err);
        }
    }
    println!("max relative error P vs dW/dF: {worst:.2e}");
}

#[test]
fn tangent_is_stress_derivative() {
    let mut worst: f64 = 0.0;
    for (name, mat, _) in materials() {
        for f in &deformations() {
            let err = tangent_error(mat.as_ref(), f);
            assert!(err < 1e-5, "{name}: tangent error {err:e} at F = {f}");
            worst = worst.max(err);
        }
    }
    println!("max relative error D vs dS/dE: {worst:.2e}");
}

/// `stress` is `stress_and_tangent`'s stress to the bit (residual-only
/// evaluations rely on it).
#[test]
fn stress_alone_equals_stress_with_tangent() {
    for (name, mat, _) in materials() {
        for f in &deformations() {
            assert_eq!(mat.stress(f), mat.stress_and_tangent(f).0, "{name}");
        }
    }
}

#[test]
fn tangent_is_symmetric() {
    for (name, mat, _) in materials() {
        for f in &deformations() {
            let (_, d) = mat.stress_and_tangent(f);
            assert!(
                (d - d.transpose()).norm() < 1e-10 * d.norm(),
                "{name}: D not symmetric"
            );
        }
    }
}

#[test]
fn finite_strain_materials_are_objective() {
    let mut rng = Rng::new(11);
    for (name, mat, _) in materials()
        .into_iter()
        .filter(|m| m.1.kinematics() == Kinematics::Finite)
    {
        for f in &deformations() {
            let q = random_rotation(&mut rng);
            let (s, d) = mat.stress_and_tangent(f);
            let (sq, dq) = mat.stress_and_tangent(&(q * f));
            assert!(
                (sq - s).norm() <= 1e-9 * s.norm().max(1.0),
                "{name}: S not objective"
            );
            assert!(
                (dq - d).norm() <= 1e-9 * d.norm(),
                "{name}: D not objective"
            );
            let (w, wq) = (mat.energy(f), mat.energy(&(q * f)));
            assert!(
                (w - wq).abs() <= 1e-9 * w.abs().max(1.0),
                "{name}: W not objective"
            );
        }
    }
}

#[test]
fn finite_strain_materials_are_isotropic() {
    let mut rng = Rng::new(13);
    for (name, mat, _) in materials()
        .into_iter()
        .filter(|m| m.1.kinematics() == Kinematics::Finite)
    {
        for f in &deformations() {
            let q = random_rotation(&mut rng);
            let s = mat.stress_and_tangent(f).0;
            let s_rot = mat.stress_and_tangent(&(f * q)).0;
            let expected = q.transpose() * s * q;
            assert!(
                (s_rot - expected).norm() <= 1e-9 * s.norm().max(1.0),
                "{name}: not isotropic"
            );
        }
    }
}

/// Small-strain tangent at `F = I` by central differences of the stress
/// (independent of the analytic tangent): `F = I + h H`, `H` symmetric.
fn small_strain_tangent(mat: &dyn Material) -> Matrix6<f64> {
    let mut d = Matrix6::zeros();
    for (col, &(k, l)) in crate::pressure::tensor::VOIGT_PAIRS.iter().enumerate() {
        let mut hm = Matrix3::zeros();
        let v = if k == l { 1.0 } else { 0.5 };
        hm[(k, l)] = v;
        hm[(l, k)] = v;
        let s_plus = mat.stress_and_tangent(&(Matrix3::identity() + hm * H)).0;
        let s_minus = mat.stress_and_tangent(&(Matrix3::identity() - hm * H)).0;
        d.set_column(col, &stress_to_voigt(&((s_plus - s_minus) / (2.0 * H))));
    }
    d
}

/// `(E, ν, G)` derived numerically from the small-strain compliance.
fn small_strain_moduli(mat: &dyn Material) -> (f64, f64, f64) {
    let d = small_strain_tangent(mat);
    let compliance = d
        .try_inverse()
        .expect("small-strain tangent must be invertible");
    let e = 1.0 / compliance[(0, 0)];
    (e, -compliance[(0, 1)] * e, d[(3, 3)])
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn thesis_mooney_rivlin_small_strain_moduli() {
    let mat = CompressibleMooneyRivlin::thesis_soft_tissue();
    let (e, nu, g) = small_strain_moduli(&mat);
    let g_expected = 2.0 * (1.65e3 + 3.35e3);
    let e_expected = 2.0 * g_expected * (1.0 + 0.49);
    println!("thesis MR: E = {e:.6} Pa, nu = {nu:.8}, G = {g:.6} Pa");
    assert!(rel(g, g_expected) < 1e-7, "G = {g}");
    assert!(rel(nu, 0.49) < 1e-7, "nu = {nu}");
    assert!(rel(e, e_expected) < 1e-7, "E = {e}");
    let [_, _, a3, a4] = mat.coefficients();
    assert!(rel(a3, 0.5 * 1.65e3 + 3.35e3) < 1e-15);
    assert!(rel(a4, 51_225.0) < 1e-12, "A4 = {a4}");
}

#[test]
fn printed_thesis_a4_gives_negative_bulk_modulus() {
    // Thesis prints A4 = [A1(5ν − 2) + A2(1 − ν − 5)] / [2(1 − 2ν)].
    let (a1, a2, nu) = (1.65e3, 3.35e3, 0.49);
    let a4_printed = (a1 * (5.0 * nu - 2.0) + a2 * (1.0 - nu - 5.0)) / (2.0 * (1.0 - 2.0 * nu));
    let mat = CompressibleMooneyRivlin::thesis_soft_tissue().with_a4(a4_printed);
    let d = small_strain_tangent(&mat);
    let bulk = (d[(0, 0)] + 2.0 * d[(0, 1)]) / 3.0;
    println!("printed A4 = {a4_printed:.1} Pa -> K = {bulk:.1} Pa");
    assert!(bulk < 0.0, "printed formula should give K < 0, got {bulk}");
}

#[test]
fn small_strain_moduli_of_other_materials() {
    let dmr = DecoupledMooneyRivlin::from_poisson(1.65e3, 3.35e3, 0.49);
    let nh = NeoHookean::from_young_poisson(3.0e4, 0.45);
    let foam = test_foam();
    let k_foam = foam.initial_bulk_modulus();
    let g_foam = foam.initial_shear_modulus();
    let nu_foam = (3.0 * k_foam - 2.0 * g_foam) / (2.0 * (3.0 * k_foam + g_foam));
    let cases: [(&str, &dyn Material, f64, f64); 4] = [
        ("decoupled MR", &dmr, 1.0e4, 0.49),
        ("neo-Hookean", &nh, 3.0e4 / 2.9, 0.45),
        ("hyperfoam", &foam, g_foam, nu_foam),
        (
            "St. Venant-Kirchhoff",
            &StVenantKirchhoff::new(SKIN_E, SKIN_NU),
            SKIN_E / 2.92,
            SKIN_NU,
        ),
    ];
    for (name, mat, g_expected, nu_expected) in cases {
        let (_, nu, g) = small_strain_moduli(mat);
        assert!(
            rel(g, g_expected) < 1e-7,
            "{name}: G = {g}, expected {g_expected}"
        );
        assert!(
            rel(nu, nu_expected) < 1e-7,
            "{name}: nu = {nu}, expected {nu_expected}"
        );
    }
    assert!((nu_foam - 0.2).abs() < 1e-12, "equal nu_i give nu = nu_i");
}

#[test]
fn hyperfoam_uniaxial_lateral_stretch_is_power_law() {
    // With equal ν_i, uniaxial stress has λ⊥ = λ^(−ν) at finite strain.
    let foam = test_foam();
    for lambda in [0.3, 0.5, 0.8, 1.4] {
        let lt = f64::powf(lambda, -0.2);
        let f = Matrix3::from_diagonal(&Vector3::new(lt, lt, lambda));
        let s = foam.stress_and_tangent(&f).0;
        assert!(
            s[(0, 0)].abs() < 1e-9 * s[(2, 2)].abs(),
            "lateral stress {}",
            s[(0, 0)]
        );
        assert!(s[(1, 1)].abs() < 1e-9 * s[(2, 2)].abs());
    }
}

#[test]
fn st_venant_kirchhoff_matches_linear_elastic_at_small_strain() {
    let (svk, lin) = (
        StVenantKirchhoff::new(SKIN_E, SKIN_NU),
        LinearElastic::new(SKIN_E, SKIN_NU),
    );
    let f = Matrix3::identity() + Rng::new(3).matrix(1e-6);
    let (s1, d1) = svk.stress_and_tangent(&f);
    let (s2, d2) = lin.stress_and_tangent(&f);
    assert!((s1 - s2).norm() < 1e-5 * s2.norm());
    assert_eq!(d1, d2);
    let strain: Vector6<f64> = strain_to_voigt(&((f + f.transpose()) * 0.5 - Matrix3::identity()));
    assert!(rel(lin.energy(&f), 0.5 * strain.dot(&(d2 * strain))) < 1e-12);
}
