//! Element verification: tangent and force by central differences, rigid
//! rotation, patch test, homogeneous uniaxial compression vs analytic.

use super::*;
use crate::pressure::assembly::{Model, Section};
use crate::pressure::material::{
    cauchy_stress, CompressibleMooneyRivlin, DecoupledMooneyRivlin, Hyperfoam, HyperfoamTerm,
    LinearElastic, NeoHookean, StVenantKirchhoff, SKIN_E, SKIN_NU,
};
use crate::pressure::mesh::{structured_box, ElementKind, Mesh};
use crate::pressure::solver::NewtonSolver;
use crate::pressure::test_util::{
    bisect, hyperfoam_uniaxial_exact, neo_hookean_uniaxial, random_rotation, Rng,
};
use nalgebra::Rotation3;

/// Element edge length scale (m).
const SIZE: f64 = 0.02;

fn materials() -> Vec<(&'static str, Box<dyn Material>)> {
    vec![
        (
            "thesis Mooney-Rivlin",
            Box::new(CompressibleMooneyRivlin::thesis_soft_tissue()),
        ),
        (
            "neo-Hookean",
            Box::new(NeoHookean::from_young_poisson(3.0e4, 0.45)),
        ),
        (
            "decoupled Mooney-Rivlin",
            Box::new(DecoupledMooneyRivlin::from_poisson(1.65e3, 3.35e3, 0.49)),
        ),
        (
            "St. Venant-Kirchhoff",
            Box::new(StVenantKirchhoff::new(SKIN_E, SKIN_NU)),
        ),
        (
            "linear elastic",
            Box::new(LinearElastic::new(SKIN_E, SKIN_NU)),
        ),
        ("hyperfoam", Box::new(Hyperfoam::seat_foam_default())),
        (
            "hyperfoam nu = 0.2",
            Box::new(Hyperfoam::new(vec![HyperfoamTerm {
                mu: 0.1e6,
                alpha: 20.0,
                nu: 0.2,
            }])),
        ),
    ]
}

/// A distorted TET10 with slightly curved edges (mid-edge nodes off-centre).
fn distorted_tet10(rng: &mut Rng) -> [Vector3<f64>; 10] {
    let mut x = [Vector3::zeros(); 10];
    let corners = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    for a in 0..4 {
        x[a] = (Vector3::from(corners[a]) + rng.vector(0.15)) * SIZE;
    }
    for (e, &(p, q)) in TET10_EDGES.iter().enumerate() {
        x[4 + e] = (x[p] + x[q]) * 0.5 + rng.vector(0.04 * SIZE);
    }
    x
}

/// Displacements `(F0 − I) X + noise`.
fn displacements<const N: usize>(
    x0: &[Vector3<f64>; N],
    f0: &Matrix3<f64>,
    rng: &mut Rng,
) -> [Vector3<f64>; N] {
    x0.map(|x| (f0 - Matrix3::identity()) * x + rng.vector(0.03 * SIZE))
}

fn deformation_states() -> [Matrix3<f64>; 4] {
    [
        Matrix3::identity(),
        Matrix3::new(1.1, 0.3, 0.0, -0.1, 0.95, 0.2, 0.05, 0.0, 1.05),
        Matrix3::new(1.0, 0.2, 0.0, 0.0, 0.9, 0.0, 0.0, 0.1, 0.6),
        Matrix3::new(1.1, 0.0, 0.0, 0.0, 1.1, 0.0, 0.0, 0.0, 0.6),
    ]
}

fn perturbed<const N: usize>(u: &[Vector3<f64>; N], dof: usize, h: f64) -> [Vector3<f64>; N] {
    let mut v = *u;
    v[dof / 3][dof % 3] += h;
    v
}

/// Force and tangent stiffness of `kernel` at `u`.
fn with_stiffness<const N: usize, const D: usize>(
    kernel: Kernel<N, D>,
    x0: &[Vector3<f64>; N],
    u: &[Vector3<f64>; N],
    mat: &dyn Material,
) -> Result<(SVector<f64, D>, SMatrix<f64, D, D>), ElementError> {
    let mut stiffness = SMatrix::zeros();
    let force = kernel(x0, u, mat, Some(&mut stiffness))?;
    Ok((force, stiffness))
}

/// Relative Frobenius error of `K` against central differences of `f`.
fn stiffness_fd_error<const N: usize, const D: usize>(
    kernel: Kernel<N, D>,
    x0: &[Vector3<f64>; N],
    u: &[Vector3<f64>; N],
    mat: &dyn Material,
) -> f64 {
    let (_, k) = with_stiffness(kernel, x0, u, mat).unwrap();
    let h = 1e-7 * SIZE;
    let mut err = 0.0;
    for dof in 0..D {
        let fp = kernel(x0, &perturbed(u, dof, h), mat, None).unwrap();
        let fm = kernel(x0, &perturbed(u, dof, -h), mat, None).unwrap();
        err += ((fp - fm) / (2.0 * h) - k.column(dof)).norm_squared();
    }
    err.sqrt() / k.norm()
}

#[test]
fn tangent_stiffness_matches_finite_differences() {
    let mut rng = Rng::new(21);
    let mut worst: f64 = 0.0;
    for (name, mat) in materials() {
        for f0 in deformation_states() {
            let x10 = distorted_tet10(&mut rng);
            let u10 = displacements(&x10, &f0, &mut rng);
            let e10 = stiffness_fd_error::<10, 30>(tet10_internal_force, &x10, &u10, mat.as_ref());
            let x4 = [x10[0], x10[1], x10[2], x10[3]];
            let u4 = [u10[0], u10[1], u10[2], u10[3]];
            let e4 = stiffness_fd_error::<4, 12>(tet4_internal_force, &x4, &u4, mat.as_ref());
            assert!(
                e10 < 1e-6 && e4 < 1e-6,
                "{name}: TET10 {e10:e}, TET4 {e4:e}"
            );
            worst = worst.max(e10).max(e4);
        }
    }
    println!("max relative error K vs df/du: {worst:.2e}");
}

/// A residual-only evaluation (a line-search trial) must give the force of
/// the evaluation with the tangent to the bit, or the solver's path would
/// depend on which of the two it asked for.
#[test]
fn force_alone_equals_force_with_stiffness() {
    let mut rng = Rng::new(22);
    for (name, mat) in materials() {
        for f0 in deformation_states() {
            let x10 = distorted_tet10(&mut rng);
            let u10 = displacements(&x10, &f0, &mut rng);
            let (x4, u4) = (
                [x10[0], x10[1], x10[2], x10[3]],
                [u10[0], u10[1], u10[2], u10[3]],
            );
            let tet10 = tet10_internal_force(&x10, &u10, mat.as_ref(), None).unwrap();
            let tet4 = tet4_internal_force(&x4, &u4, mat.as_ref(), None).unwrap();
            assert_eq!(
                tet10,
                with_stiffness(tet10_internal_force, &x10, &u10, mat.as_ref())
                    .unwrap()
                    .0,
                "{name}"
            );
            assert_eq!(
                tet4,
                with_stiffness(tet4_internal_force, &x4, &u4, mat.as_ref())
                    .unwrap()
                    .0,
                "{name}"
            );
        }
    }
}

#[test]
fn internal_force_is_energy_gradient_and_stiffness_symmetric() {
    let mut rng = Rng::new(23);
    let mut worst: f64 = 0.0;
    for (name, mat) in materials() {
        let x0 = distorted_tet10(&mut rng);
        let u = displacements(&x0, &deformation_states()[2], &mut rng);
        let (f, k) = with_stiffness(tet10_internal_force, &x0, &u, mat.as_ref()).unwrap();
        let h = 1e-7 * SIZE;
        let fd = SVector::<f64, 30>::from_fn(|dof, _| {
            let ep = tet10_strain_energy(&x0, &perturbed(&u, dof, h), mat.as_ref()).unwrap();
            let em = tet10_strain_energy(&x0, &perturbed(&u, dof, -h), mat.as_ref()).unwrap();
            (ep - em) / (2.0 * h)
        });
        let err = (fd - f).norm() / f.norm();
        assert!(err < 1e-6, "{name}: force vs dPi/du error {err:e}");
        assert!(
            (k - k.transpose()).norm() < 1e-10 * k.norm(),
            "{name}: K not symmetric"
        );
        worst = worst.max(err);
    }
    println!("max relative error f vs dPi/du: {worst:.2e}");
}

#[test]
fn rigid_body_rotation_gives_zero_internal_force() {
    let mut rng = Rng::new(29);
    for (name, mat) in materials()
        .into_iter()
        .filter(|m| m.1.kinematics() == Kinematics::Finite)
    {
        let x0 = distorted_tet10(&mut rng);
        let q = random_rotation(&mut rng);
        let t = rng.vector(SIZE);
        let u = x0.map(|x| (q - Matrix3::identity()) * x + t);
        let (f, _) = with_stiffness(tet10_internal_force, &x0, &u, mat.as_ref()).unwrap();
        // Scale: force of a 1 % stretch of the same element.
        let stretch = Matrix3::from_diagonal(&Vector3::new(1.01, 1.0, 1.0));
        let scale = with_stiffness(
            tet10_internal_force,
            &x0,
            &x0.map(|x| (stretch - Matrix3::identity()) * x),
            mat.as_ref(),
        )
        .unwrap()
        .0
        .norm();
        assert!(
            f.norm() < 1e-10 * scale,
            "{name}: |f| = {:e} (scale {scale:e})",
            f.norm()
        );
        let x4 = [x0[0], x0[1], x0[2], x0[3]];
        let f4 = with_stiffness(
            tet4_internal_force,
            &x4,
            &[u[0], u[1], u[2], u[3]],
            mat.as_ref(),
        )
        .unwrap()
        .0;
        assert!(
            f4.norm() < 1e-10 * scale,
            "{name}: TET4 |f| = {:e}",
            f4.norm()
        );
    }
}

#[test]
fn inverted_distorted_and_degenerate_elements_are_reported() {
    let x0 = distorted_tet10(&mut Rng::new(31));
    let mat = NeoHookean::from_young_poisson(3.0e4, 0.45);
    let flip = Matrix3::from_diagonal(&Vector3::new(-1.0, 1.0, 1.0));
    let u = x0.map(|x| (flip - Matrix3::identity()) * x);
    assert!(matches!(
        with_stiffness(tet10_internal_force, &x0, &u, &mat),
        Err(ElementError::Inverted { .. })
    ));
    // A diverging Newton trial's shear of 10¹³ (det F = 1): C = FᵀF loses
    // its determinant to round-off, an error rather than a material panic.
    let shear = Matrix3::new(1.0, 4e13, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    let u = x0.map(|x| (shear - Matrix3::identity()) * x);
    assert!(matches!(
        with_stiffness(tet10_internal_force, &x0, &u, &mat),
        Err(ElementError::Distorted { .. })
    ));
    assert!(matches!(
        tet10_internal_force(&x0, &u, &mat, None),
        Err(ElementError::Distorted { .. })
    ));
    let mirrored = x0.map(|x| flip * x);
    let zero = [Vector3::zeros(); 10];
    assert!(matches!(
        tet10_strain_energy(&mirrored, &zero, &mat),
        Err(ElementError::DegenerateReference { .. })
    ));
}

fn on_boundary(x: &Vector3<f64>, size: f64) -> bool {
    x.iter()
        .any(|&c| c.abs() < 1e-12 || (c - size).abs() < 1e-12)
}

/// Cube `[0, size]³` of `n³` cells with its interior corner nodes moved by a
/// smooth function of position (so TET4 and TET10 meshes are distorted
/// alike) and TET10 mid-edge nodes recentred on their straight edges.
fn distorted_cube(kind: ElementKind, n: usize, size: f64) -> Mesh {
    let mut mesh = structured_box(Vector3::zeros(), [size; 3], [n; 3], kind);
    let amplitude = 0.1 * size / n as f64;
    let shift = |x: &Vector3<f64>| {
        let s = x / size;
        Vector3::new(
            (7.1 * s[0] + 1.3 * s[1] + 0.4).sin(),
            (5.3 * s[1] + 2.9 * s[2] + 1.1).sin(),
            (6.7 * s[2] + 3.1 * s[0] + 2.3).sin(),
        ) * amplitude
    };
    let mut corners: Vec<usize> = (0..mesh.element_count())
        .flat_map(|e| mesh.element(e)[..4].to_vec())
        .collect();
    corners.sort_unstable();
    corners.dedup();
    for c in corners {
        if !on_boundary(&mesh.nodes[c], size) {
            let moved = mesh.nodes[c] + shift(&mesh.nodes[c]);
            mesh.nodes[c] = moved;
        }
    }
    if kind == ElementKind::Tet10 {
        for e in 0..mesh.element_count() {
            let conn = mesh.element(e).to_vec();
            for (k, &(p, q)) in TET10_EDGES.iter().enumerate() {
                mesh.nodes[conn[4 + k]] = (mesh.nodes[conn[p]] + mesh.nodes[conn[q]]) * 0.5;
            }
        }
    }
    mesh
}

/// Gauss-point Cauchy stresses of element `e`.
fn element_stresses(
    mesh: &Mesh,
    e: usize,
    u: &[Vector3<f64>],
    mat: &dyn Material,
) -> Vec<Matrix3<f64>> {
    let conn = mesh.element(e);
    let x: Vec<Vector3<f64>> = conn.iter().map(|&n| mesh.nodes[n]).collect();
    let ue: Vec<Vector3<f64>> = conn.iter().map(|&n| u[n]).collect();
    match mesh.kind {
        ElementKind::Tet4 => {
            tet4_cauchy_stress(&x[..].try_into().unwrap(), &ue[..].try_into().unwrap(), mat)
                .unwrap()
                .to_vec()
        }
        ElementKind::Tet10 => {
            tet10_cauchy_stress(&x[..].try_into().unwrap(), &ue[..].try_into().unwrap(), mat)
                .unwrap()
                .to_vec()
        }
    }
}

/// Patch test on a distorted mesh of the cube `[0, size]³` (boundary nodes
/// undistorted) under the affine
/// displacement `u = (F0 − I) X`. Returns the relative errors of the interior
/// nodal residual, of `Σ_a f_a ⊗ X_a = P V0`, and of the Gauss-point stresses.
fn patch_test(mesh: Mesh, size: f64, mat: Box<dyn Material>) -> (f64, f64, f64) {
    let f0 = Matrix3::new(0.8, 0.15, 0.05, 0.0, 0.9, 0.2, 0.1, 0.0, 1.1);
    let affine: Vec<Vector3<f64>> = mesh
        .nodes
        .iter()
        .map(|x| (f0 - Matrix3::identity()) * x)
        .collect();
    let u: Vec<f64> = affine.iter().flat_map(|v| [v[0], v[1], v[2]]).collect();
    let p_v0 = mat
        .kinematics()
        .first_piola(&f0, &mat.stress_and_tangent(&f0).0)
        * size.powi(3);
    let sigma = cauchy_stress(mat.as_ref(), &f0);
    let stress_error = (0..mesh.element_count())
        .flat_map(|e| element_stresses(&mesh, e, &affine, mat.as_ref()))
        .map(|s| (s - sigma).norm() / sigma.norm())
        .fold(0.0, f64::max);
    let model = Model::new(
        mesh,
        vec![Section {
            material: mat,
            density: 0.0,
        }],
    );
    let mut f = vec![0.0; u.len()];
    model.internal_force(&u, &mut f, None).unwrap();
    let nodes = &model.mesh.nodes;
    let nodal = |n: usize| Vector3::new(f[3 * n], f[3 * n + 1], f[3 * n + 2]);
    let f_max = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let interior_residual = (0..nodes.len())
        .filter(|&n| !on_boundary(&nodes[n], size))
        .map(|n| nodal(n).norm())
        .fold(0.0, f64::max)
        / f_max;
    let moment =
        (0..nodes.len()).fold(Matrix3::zeros(), |m, n| m + nodal(n) * nodes[n].transpose());
    (
        interior_residual,
        (moment - p_v0).norm() / p_v0.norm(),
        stress_error,
    )
}

#[test]
fn patch_test_reproduces_uniform_stress() {
    let size = 0.1;
    type Factory = fn() -> Box<dyn Material>;
    let cases: [(&str, Factory); 2] = [
        ("thesis MR", || {
            Box::new(CompressibleMooneyRivlin::thesis_soft_tissue())
        }),
        ("hyperfoam", || Box::new(Hyperfoam::seat_foam_default())),
    ];
    for (name, m) in cases {
        let (r10, m10, s10) = patch_test(distorted_cube(ElementKind::Tet10, 3, size), size, m());
        let (r4, m4, s4) = patch_test(distorted_cube(ElementKind::Tet4, 3, size), size, m());
        println!("patch {name}: TET10 residual {r10:.1e} moment {m10:.1e} stress {s10:.1e}; TET4 {r4:.1e} {m4:.1e} {s4:.1e}");
        for e in [r10, m10, s10, r4, m4, s4] {
            assert!(e < 1e-10, "{name}: patch test error {e:e}");
        }
    }
}

/// Uniaxial compression of the cube `[0, size]³` (2³ cells) with symmetry
/// supports, solved by the sparse Newton solver; returns the nominal axial
/// stress (top reaction / A0) and the lateral stretch.
fn uniaxial(kind: ElementKind, mat: Box<dyn Material>, size: f64, stretch: f64) -> (f64, f64) {
    let mesh = structured_box(Vector3::zeros(), [size; 3], [2; 3], kind);
    let mut model = Model::new(
        mesh,
        vec![Section {
            material: mat,
            density: 0.0,
        }],
    );
    model.prescribe("x-", 0, 0.0);
    model.prescribe("y-", 1, 0.0);
    model.prescribe("z-", 2, 0.0);
    model.prescribe("z+", 2, (stretch - 1.0) * size);
    let sol = NewtonSolver::default().solve(&model, &mut []).unwrap();
    let top: f64 = model.mesh.node_sets["z+"]
        .iter()
        .map(|&n| sol.reaction[3 * n + 2])
        .sum();
    let corner = model
        .mesh
        .nodes
        .iter()
        .position(|x| (x - Vector3::new(size, size, size)).norm() < 1e-12)
        .unwrap();
    (top / (size * size), 1.0 + sol.u[3 * corner] / size)
}

#[test]
fn uniaxial_compression_matches_analytic_neo_hookean() {
    let (size, stretch) = (0.1, 0.6);
    let mat = NeoHookean::from_young_poisson(3.0e4, 0.3);
    let (p_exact, a) = neo_hookean_uniaxial(mat.mu, mat.lambda, stretch);
    let (p10, a10) = uniaxial(ElementKind::Tet10, Box::new(mat), size, stretch);
    let (p4, a4) = uniaxial(ElementKind::Tet4, Box::new(mat), size, stretch);
    println!("uniaxial NH: P exact {p_exact:.6} Pa, TET10 {p10:.6}, TET4 {p4:.6}; lateral {a:.9} / {a10:.9} / {a4:.9}");
    for (p, lat) in [(p10, a10), (p4, a4)] {
        assert!(
            (p - p_exact).abs() < 1e-8 * p_exact.abs(),
            "P = {p}, exact {p_exact}"
        );
        assert!((lat - a).abs() < 1e-9, "lateral stretch {lat}, exact {a}");
    }
}

#[test]
fn uniaxial_compression_matches_analytic_hyperfoam() {
    let size = 0.1;
    let cases = [
        (
            vec![HyperfoamTerm {
                mu: 0.1e6,
                alpha: 20.0,
                nu: 0.0,
            }],
            0.3,
        ),
        (
            vec![HyperfoamTerm {
                mu: 0.1e6,
                alpha: 20.0,
                nu: 0.2,
            }],
            0.5,
        ),
        (crate::pressure::test_util::two_term_foam_terms(), 0.5),
    ];
    for (terms, stretch) in cases {
        let (p_exact, lat_exact) = hyperfoam_uniaxial_exact(&terms, stretch);
        let foam = Hyperfoam::new(terms);
        let (p10, a10) = uniaxial(ElementKind::Tet10, Box::new(foam), size, stretch);
        println!("uniaxial hyperfoam: P exact {p_exact:.6} Pa, TET10 {p10:.6}; lateral {lat_exact:.9} / {a10:.9}");
        assert!(
            (p10 - p_exact).abs() < 1e-8 * p_exact.abs(),
            "P = {p10}, exact {p_exact}"
        );
        assert!((a10 - lat_exact).abs() < 1e-9);
    }
}

#[test]
fn uniaxial_compression_nearly_incompressible_thesis_tissue() {
    let (size, stretch) = (0.1, 0.7);
    let mat = CompressibleMooneyRivlin::thesis_soft_tissue();
    let s11 = |a: f64| {
        mat.stress_and_tangent(&Matrix3::from_diagonal(&Vector3::new(a, a, stretch)))
            .0[(0, 0)]
    };
    let a = bisect(s11, 1.0, 1.5);
    let p_exact = stretch
        * mat
            .stress_and_tangent(&Matrix3::from_diagonal(&Vector3::new(a, a, stretch)))
            .0[(2, 2)];
    let (p10, a10) = uniaxial(ElementKind::Tet10, Box::new(mat), size, stretch);
    let j = a * a * stretch;
    println!("uniaxial thesis MR: P exact {p_exact:.6} Pa, TET10 {p10:.6}; lateral {a:.9} / {a10:.9}; J = {j:.5}");
    assert!(
        (p10 - p_exact).abs() < 1e-7 * p_exact.abs(),
        "P = {p10}, exact {p_exact}"
    );
    assert!((a10 - a).abs() < 1e-9);
    assert!((j - 1.0).abs() < 0.05, "nearly incompressible: J = {j}");
}

#[test]
fn rotated_reference_gives_rotated_stiffness() {
    // K of a rotated element equals Qᵀ-rotated K (frame indifference of the kernel).
    let mut rng = Rng::new(41);
    let x0 = distorted_tet10(&mut rng);
    let u = displacements(&x0, &deformation_states()[1], &mut rng);
    let q = Rotation3::from_euler_angles(0.3, -0.7, 1.1).into_inner();
    let mat = CompressibleMooneyRivlin::thesis_soft_tissue();
    let (f, k) = with_stiffness(tet10_internal_force, &x0, &u, &mat).unwrap();
    let (fq, kq) = with_stiffness(
        tet10_internal_force,
        &x0.map(|x| q * x),
        &u.map(|v| q * v),
        &mat,
    )
    .unwrap();
    let mut big_q = SMatrix::<f64, 30, 30>::zeros();
    for a in 0..10 {
        big_q.fixed_view_mut::<3, 3>(3 * a, 3 * a).copy_from(&q);
    }
    assert!((fq - big_q * f).norm() < 1e-10 * f.norm());
    assert!((kq - big_q * k * big_q.transpose()).norm() < 1e-10 * k.norm());
}

/// Nodal volumes sum to the element volume; a straight-edged TET10 has the
/// closed-form split `−V/20` (corners) and `V/5` (mid-edge nodes).
#[test]
fn nodal_volumes_split_the_element_volume() {
    let mut x10 = [Vector3::zeros(); 10];
    let corners = [
        Vector3::new(0.01, 0.0, 0.0),
        Vector3::new(0.05, 0.01, 0.0),
        Vector3::new(0.0, 0.04, 0.01),
        Vector3::new(0.02, 0.01, 0.03),
    ];
    x10[..4].copy_from_slice(&corners);
    for (e, &(p, q)) in TET10_EDGES.iter().enumerate() {
        x10[4 + e] = (corners[p] + corners[q]) * 0.5;
    }
    let volume = (corners[1] - corners[0])
        .cross(&(corners[2] - corners[0]))
        .dot(&(corners[3] - corners[0]))
        / 6.0;
    let v10 = tet10_nodal_volumes(&x10).unwrap();
    for (a, v) in v10.iter().enumerate() {
        let expected = if a < 4 { -volume / 20.0 } else { volume / 5.0 };
        assert!(
            (v - expected).abs() < 1e-15 * volume.abs().max(1.0),
            "node {a}: {v} vs {expected}"
        );
    }
    let v4 = tet4_nodal_volumes(&corners).unwrap();
    assert!(v4.iter().all(|v| (v - volume / 4.0).abs() < 1e-18));
}
