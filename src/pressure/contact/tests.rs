//! Contact verification: gap derivatives and contact tangents against
//! central differences; a block pressed on a rigid plane; Hertz contact of a
//! paraboloid; stick and slip under Coulomb friction; two deformable blocks.

use super::gap::triangle_gap;
use super::*;
use crate::pressure::assembly::{Model, Section};
use crate::pressure::material::{LinearElastic, NeoHookean};
use crate::pressure::mesh::{structured_box, ElementKind, Mesh};
use crate::pressure::solver::{NewtonSolver, Solution, SolverOptions};
use crate::pressure::test_util::Rng;
use nalgebra::{SMatrix, SVector};

#[test]
fn triangle_gap_derivatives_match_central_differences() {
    let mut rng = Rng::new(3);
    for _ in 0..5 {
        let x: [Vector3<f64>; 4] = [
            Vector3::new(0.3, 0.4, 0.2) + rng.vector(0.1),
            Vector3::new(0.0, 0.0, 0.0) + rng.vector(0.1),
            Vector3::new(1.0, 0.0, 0.1) + rng.vector(0.1),
            Vector3::new(0.1, 1.0, -0.1) + rng.vector(0.1),
        ];
        let flat = |x: &[Vector3<f64>; 4]| SVector::<f64, 12>::from_fn(|i, _| x[i / 3][i % 3]);
        let eval = |v: &SVector<f64, 12>| {
            let p = |k: usize| Vector3::new(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
            triangle_gap(&p(0), &[p(1), p(2), p(3)]).unwrap()
        };
        let v0 = flat(&x);
        let gap = eval(&v0);
        let h = 1e-6;
        let mut hess_fd = SMatrix::<f64, 12, 12>::zeros();
        for k in 0..12 {
            let mut vp = v0;
            vp[k] += h;
            let mut vm = v0;
            vm[k] -= h;
            let (gp, gm) = (eval(&vp), eval(&vm));
            assert!(((gp.g - gm.g) / (2.0 * h) - gap.grad[k]).abs() < 1e-8);
            hess_fd.set_column(k, &((gp.grad - gm.grad) / (2.0 * h)));
        }
        assert!((hess_fd - gap.hess).norm() < 1e-7 * gap.hess.norm().max(1.0));
        assert!((gap.hess - gap.hess.transpose()).norm() < 1e-12 * gap.hess.norm().max(1.0));
        assert!((gap.xi.iter().sum::<f64>() - 1.0).abs() < 1e-14);
    }
}

/// Contact residual of an interface alone at `u`, with tangent.
fn contact_residual(
    c: &NodeToSurface,
    x0: &[Vector3<f64>],
    u: &[f64],
    tangent: Option<&mut crate::pressure::assembly::SparseMatrix>,
) -> Vec<f64> {
    let mut f = vec![0.0; u.len()];
    c.add_force_and_tangent(x0, u, 1.0, &mut f, tangent);
    f
}

/// `max |K v − (r(u + hv) − r(u − hv))/2h|` relative to `max |K v|`.
fn tangent_error(c: &NodeToSurface, x0: &[Vector3<f64>], u: &[f64], rng: &mut Rng) -> f64 {
    let mut k = crate::pressure::assembly::SparseMatrix::with_node_groups(
        x0.len(),
        c.couplings().iter().map(Vec::as_slice),
    );
    contact_residual(c, x0, u, Some(&mut k));
    let v: Vec<f64> = u.iter().map(|_| rng.uniform()).collect();
    let mut kv = vec![0.0; u.len()];
    k.mul_vec(&v, &mut kv);
    let h = 1e-9;
    let shifted = |s: f64| -> Vec<f64> {
        let us: Vec<f64> = u.iter().zip(&v).map(|(a, b)| a + s * h * b).collect();
        contact_residual(c, x0, &us, None)
    };
    let (fp, fm) = (shifted(1.0), shifted(-1.0));
    let scale = kv.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(scale > 0.0, "no active contact");
    kv.iter()
        .zip(fp.iter().zip(&fm))
        .map(|(k, (p, m))| (k - (p - m) / (2.0 * h)).abs())
        .fold(0.0, f64::max)
        / scale
}

/// A small block hovering 0.1 mm above a larger block's top face.
fn two_blocks(kind: ElementKind) -> Mesh {
    let mut mesh = structured_box(Vector3::zeros(), [0.01, 0.01, 0.01], [2, 2, 1], kind);
    let upper = structured_box(
        Vector3::new(0.002, 0.003, 0.0101),
        [0.005, 0.004, 0.005],
        [2, 1, 1],
        kind,
    );
    mesh.append(&upper, "upper/");
    mesh
}

#[test]
fn contact_tangents_match_central_differences() {
    let mut rng = Rng::new(11);
    // Deformable master, frictionless: exact tangent including the gap Hessian.
    let mesh = two_blocks(ElementKind::Tet10);
    let settings = ContactSettings {
        friction: 0.0,
        ..ContactSettings::new(1e9, 1e-6)
    };
    let surface = NodeToSurface::new(
        &mesh,
        &mesh.face_sets["upper/z-"],
        Master::surface(&mesh, &mesh.face_sets["z+"]),
        settings,
    );
    assert_eq!(surface.slave_count(), mesh.node_sets["upper/z-"].len());
    let mut u: Vec<f64> = (0..3 * mesh.nodes.len())
        .map(|_| 2e-5 * rng.uniform())
        .collect();
    for &n in &mesh.node_sets["upper/z-"] {
        u[3 * n + 2] -= 3e-4; // 0.2 mm penetration
    }
    let e = tangent_error(&surface, &mesh.nodes, &u, &mut rng);
    assert!(e < 1e-6, "surface master: {e:e}");
    // Rigid plane with friction, in stick (small slide) and slip (large slide).
    let plane = Master::RigidPlane {
        point: Vector3::new(0.0, 0.0, 0.0101),
        normal: Vector3::new(0.0, 0.0, 1.0),
        travel: Vector3::zeros(),
    };
    let rigid = NodeToSurface::new(
        &mesh,
        &mesh.face_sets["upper/z-"],
        plane,
        ContactSettings::new(1e9, 1e-6),
    );
    for (slide, sticking) in [(1e-6, true), (1e-4, false)] {
        let mut u = vec![0.0; 3 * mesh.nodes.len()];
        for &n in &mesh.node_sets["upper/z-"] {
            u[3 * n] = slide * (1.0 + 0.1 * rng.uniform());
            u[3 * n + 1] = 0.3 * slide * rng.uniform();
            u[3 * n + 2] = -2e-4 * (1.0 + 0.1 * rng.uniform());
        }
        let states = rigid.results(&mesh.nodes, &u, 1.0);
        assert!(states
            .iter()
            .all(|s| s.sticking == sticking && s.pressure > 0.0));
        let e = tangent_error(&rigid, &mesh.nodes, &u, &mut rng);
        assert!(e < 1e-6, "rigid plane, sticking {sticking}: {e:e}");
    }
}

fn neo_hookean_section(e: f64, nu: f64, density: f64) -> Section {
    Section {
        material: Box::new(NeoHookean::from_young_poisson(e, nu)),
        density,
    }
}

fn total_contact_force(results: &[NodeContact]) -> Vector3<f64> {
    results.iter().fold(Vector3::zeros(), |s, r| {
        s + (r.normal * r.pressure + r.shear) * r.area
    })
}

/// Frictionless block on a rigid plane (symmetry planes x = 0, y = 0) under
/// a uniform top pressure: contact force = load, uniform contact pressure
/// for TET4 (homogeneous state); with gravity the force also carries the
/// weight. Penetration within the stated gap tolerance. On TET10 faces the
/// nodal forces follow the quadratic face's consistent split (corners ≈ 0),
/// so nodal pressures alternate between ≈ 0 and ≈ 4/3 q; only the total is
/// checked there.
#[test]
fn block_pressed_on_rigid_plane() {
    let (a, h, q, rho, tol) = (0.02, 0.02, 5e3, 1000.0, 1e-7);
    for (kind, gravity) in [
        (ElementKind::Tet4, 0.0),
        (ElementKind::Tet4, 9.81),
        (ElementKind::Tet10, 0.0),
        (ElementKind::Tet10, 9.81),
    ] {
        let mesh = structured_box(Vector3::zeros(), [a, a, h], [3, 3, 2], kind);
        let mut model = Model::new(mesh, vec![neo_hookean_section(1e5, 0.3, rho)]);
        model.prescribe("x-", 0, 0.0);
        model.prescribe("y-", 1, 0.0);
        model.apply_traction("z+", Vector3::new(0.0, 0.0, -q));
        model.gravity = Vector3::new(0.0, 0.0, -gravity);
        let plane = Master::RigidPlane {
            point: Vector3::zeros(),
            normal: Vector3::z(),
            travel: Vector3::zeros(),
        };
        let settings = ContactSettings {
            friction: 0.0,
            ..ContactSettings::new(10.0 * 1e5 / h, tol)
        };
        let mut contact =
            NodeToSurface::new(&model.mesh, &model.mesh.face_sets["z-"], plane, settings);
        let sol = NewtonSolver::default()
            .solve(&model, &mut [&mut contact])
            .unwrap();
        let results = contact.results(&model.mesh.nodes, &sol.u, 1.0);
        let load = q * a * a + rho * gravity * a * a * h;
        let force = total_contact_force(&results);
        assert!(
            (force[2] - load).abs() < 1e-9 * load,
            "{kind:?}: contact force {force} vs load {load}"
        );
        assert!(
            results.iter().all(|r| r.gap >= -tol * (1.0 + 1e-9)),
            "penetration above tolerance"
        );
        let (pmin, pmax) = results.iter().fold((f64::MAX, 0.0f64), |(lo, hi), r| {
            (lo.min(r.pressure), hi.max(r.pressure))
        });
        let area: f64 = results
            .iter()
            .filter(|r| r.pressure > 0.0)
            .map(|r| r.area)
            .sum();
        eprintln!("{kind:?} g = {gravity}: force {:.6} N (load {load:.6}), pressure {pmin:.1}..{pmax:.1} Pa, area {area:.3e} m², steps {}, augmentations {}", force[2], sol.steps.len(), sol.steps.iter().map(|s| s.augmentations).sum::<usize>());
        if kind == ElementKind::Tet4 {
            assert!((area - a * a).abs() < 1e-12);
        }
        if kind == ElementKind::Tet4 && gravity == 0.0 {
            assert!(pmax - pmin < 1e-6 * q && (pmax - q).abs() < 1e-6 * q);
        }
    }
}
