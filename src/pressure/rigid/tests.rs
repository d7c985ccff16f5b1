//! Rigid-body tests: rotation derivatives and the condensed tangent against
//! central differences, a block loaded through a rigid top plate (exact
//! reactions), a prescribed finite tilt, and a pendulum on a spherical joint
//! against its closed-form angle.

use super::rotation::{rotate, rotate_hessians, rotate_jacobian, rotation_matrix};
use super::*;
use crate::pressure::assembly::tests::two_layer_block;
use crate::pressure::assembly::{Model, Section, Tangent};
use crate::pressure::material::NeoHookean;
use crate::pressure::mesh::{structured_box, ElementKind};
use crate::pressure::solver::NewtonSolver;
use crate::pressure::test_util::Rng;
use nalgebra::Rotation3;

/// Rotation vectors in the series branch, near its limit and far beyond.
const THETAS: [[f64; 3]; 4] = [
    [1e-9, -2e-9, 0.0],
    [0.1, -0.15, 0.08],
    [0.13, 0.15, -0.1],
    [1.2, -2.0, 0.7],
];

#[test]
fn rotation_matches_nalgebra_and_its_derivatives_match_differences() {
    let r = Vector3::new(0.3, -0.2, 0.5);
    let h = 1e-6;
    for t in THETAS {
        let theta = Vector3::from(t);
        let exact = Rotation3::new(theta).into_inner();
        assert!((rotation_matrix(&theta) - exact).norm() < 1e-14);
        let jac = rotate_jacobian(&theta, &r);
        let hess = rotate_hessians(&theta, &r);
        for j in 0..3 {
            let dj = Vector3::ith(j, h);
            let fd = (rotate(&(theta + dj), &r) - rotate(&(theta - dj), &r)) / (2.0 * h);
            assert!((jac.column(j) - fd).norm() < 1e-9, "θ {t:?} column {j}");
            let fd2 = (rotate_jacobian(&(theta + dj), &r) - rotate_jacobian(&(theta - dj), &r))
                / (2.0 * h);
            for i in 0..3 {
                for k in 0..3 {
                    // ∂/∂θ_j of J_ik = H_i(k, j)
                    assert!(
                        (hess[i][(k, j)] - fd2[(i, k)]).abs() < 1e-8,
                        "θ {t:?} H{i}({k},{j})"
                    );
                }
            }
        }
    }
}

/// Residual and tangent the solver sees: element forces minus gravity,
/// slaves condensed onto their bodies.
fn condensed(model: &Model, u: &[f64], tangent: Option<&mut Tangent>) -> Vec<f64> {
    let mut r = vec![0.0; model.dof_count()];
    let mut tangent = tangent;
    model
        .internal_force(u, &mut r, tangent.as_deref_mut())
        .unwrap();
    let f_ext = model.external_force().unwrap();
    r.iter_mut().zip(&f_ext).for_each(|(a, b)| *a -= b);
    let tangent = tangent.map(|k| &mut **k);
    model
        .rigid
        .condense(&model.mesh.nodes, u, 1.0, &mut r, tangent);
    r
}

/// Two-layer block, top face on body 0, bottom face on body 1, the bodies
/// joined at a point beside the block, an off-centre load on body 0.
fn two_body_block() -> Model {
    let mut model = two_layer_block(ElementKind::Tet4);
    model.gravity = Vector3::new(0.0, 0.0, -9.81);
    let top = model.mesh.node_sets["z+"].clone();
    let bottom = model.mesh.node_sets["z-"].clone();
    let mut plate = RigidBody::new("plate", Vector3::new(0.02, 0.015, 0.04), top);
    plate.loads.push(PointLoad {
        point: Vector3::new(0.03, 0.0, 0.05),
        force: Vector3::new(3.0, -2.0, -40.0),
    });
    model.rigid.bodies.push(plate);
    let base = RigidBody::new("base", Vector3::new(0.02, 0.015, 0.0), bottom);
    model.rigid.bodies.push(base);
    model.rigid.joints.push(SphericalJoint {
        bodies: [0, 1],
        point: Vector3::new(0.06, 0.0, 0.02),
        stiffness: 1e4,
    });
    model
}

#[test]
fn condensed_tangent_matches_central_differences() {
    let model = two_body_block();
    let slaves = model.rigid.slave_dofs();
    let ndof = model.dof_count();
    let mut rng = Rng::new(11);
    for (plate, base) in [(THETAS[1], THETAS[2]), (THETAS[3], [1.1, -1.9, 0.75])] {
        let mut u: Vec<f64> = (0..ndof).map(|_| 3e-4 * rng.uniform()).collect();
        let mut v: Vec<f64> = (0..ndof).map(|_| rng.uniform()).collect();
        for (body, theta) in [(0, plate), (1, base)] {
            for k in 0..3 {
                u[model.rigid_dof(body, 3 + k)] = theta[k];
                v[model.rigid_dof(body, 3 + k)] *= 0.1; // rad vs the m-scale nodes
            }
        }
        slaves.iter().for_each(|&d| v[d] = 0.0);
        // Large rotations of both faces would invert the block: rotate the
        // free nodes and the base's centre with the plate too.
        let rot = rotation_matrix(&Vector3::from(plate));
        let centre = model.rigid.bodies[0].centre;
        let base_centre = model.rigid.bodies[1].centre;
        let carried = rot * (base_centre - centre) + centre - base_centre;
        (0..3).for_each(|k| u[model.rigid_dof(1, k)] += carried[k]);
        for (n, x) in model.mesh.nodes.iter().enumerate() {
            let moved = rot * (x - centre) + centre - x;
            (0..3).for_each(|i| u[3 * n + i] += moved[i]);
        }
        model.rigid.place_slaves(&model.mesh.nodes, &mut u);
        let mut k = model.tangent(&[]);
        condensed(&model, &u, Some(&mut k));
        let mut kv = vec![0.0; ndof];
        k.mul_vec(&v, &mut kv);
        let h = 1e-7;
        let shifted = |s: f64| {
            let mut us: Vec<f64> = u.iter().zip(&v).map(|(a, b)| a + s * h * b).collect();
            model.rigid.place_slaves(&model.mesh.nodes, &mut us);
            condensed(&model, &us, None)
        };
        let (rp, rm) = (shifted(1.0), shifted(-1.0));
        let scale = kv.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let mut worst = 0.0f64;
        for d in (0..ndof).filter(|d| !slaves.contains(d)) {
            worst = worst.max((kv[d] - (rp[d] - rm[d]) / (2.0 * h)).abs());
        }
        assert!(worst < 1e-6 * scale, "worst {worst:e} of {scale:e}");
    }
}

/// A TET4 block fixed at the bottom whose top face is tied to a plate: a
/// 100 N off-centre force on the plate must come out at the bottom as 100 N
/// and the moment of its lever arm, and the top face must stay plane.
#[test]
fn block_under_rigid_plate_carries_the_exact_reaction() {
    let (a, h) = (0.04, 0.02);
    let mesh = structured_box(Vector3::zeros(), [a, a, h], [3, 3, 2], ElementKind::Tet4);
    let mut model = Model::new(
        mesh,
        vec![Section {
            material: Box::new(NeoHookean::from_young_poisson(1e6, 0.3)),
            density: 0.0,
        }],
    );
    (0..3).for_each(|i| model.prescribe("z-", i, 0.0));
    let centre = Vector3::new(a / 2.0, a / 2.0, h);
    let force = Vector3::new(0.0, 0.0, -100.0);
    let point = centre + Vector3::new(0.01, 0.0, 0.0);
    let mut plate = RigidBody::new("plate", centre, model.mesh.node_sets["z+"].clone());
    plate.loads.push(PointLoad { point, force });
    model.rigid.bodies.push(plate);
    let sol = NewtonSolver::default().solve(&model, &mut []).unwrap();
    let bottom = &model.mesh.node_sets["z-"];
    let reaction: Vector3<f64> = bottom
        .iter()
        .map(|&n| Vector3::from_column_slice(&sol.reaction[3 * n..3 * n + 3]))
        .sum();
    let moment_y: f64 = bottom
        .iter()
        .map(|&n| {
            let x = model.mesh.nodes[n] - Vector3::new(a / 2.0, a / 2.0, 0.0);
            let r = Vector3::from_column_slice(&sol.reaction[3 * n..3 * n + 3]);
            x.cross(&r)[1]
        })
        .sum();
    // Equilibrium of the whole: reactions balance the load and its moment
    // about the bottom centre (taken in the deformed position of the point).
    let up = model
        .rigid
        .point_displacement(model.mesh.nodes.len(), 0, &point, &sol.u);
    let arm = point + up - Vector3::new(a / 2.0, a / 2.0, 0.0);
    assert!((reaction + force).norm() < 1e-6, "reaction {reaction}");
    assert!(
        (moment_y + arm.cross(&force)[1]).abs() < 1e-7,
        "moment {moment_y}"
    );
    let tilt = sol.u[model.rigid_dof(0, 4)];
    assert!(tilt > 1e-3, "off-centre load tilts the plate: θy = {tilt}");
    let rot = rotation_matrix(&Vector3::from_column_slice(
        &sol.u[model.rigid_dof(0, 3)..model.rigid_dof(0, 6)],
    ));
    let normal = rot * Vector3::z();
    for &n in &model.mesh.node_sets["z+"] {
        let x = model.mesh.nodes[n] + Vector3::from_column_slice(&sol.u[3 * n..3 * n + 3]);
        assert!(
            (x - (centre + sol_translation(&model, &sol.u)))
                .dot(&normal)
                .abs()
                < 1e-13
        );
    }
    eprintln!(
        "rigid plate: reaction {:.6} N, moment {moment_y:.6} N m, θy {tilt:.5}, steps {}",
        reaction.z,
        sol.steps.len()
    );
}

fn sol_translation(model: &Model, u: &[f64]) -> Vector3<f64> {
    Vector3::from_column_slice(&u[model.rigid_dof(0, 0)..model.rigid_dof(0, 3)])
}

/// A plate tilted by a prescribed 0.4 rad about a skew axis: its nodes land
/// exactly on the rotated positions and the body reaction balances the base.
#[test]
fn prescribed_tilt_moves_the_nodes_exactly() {
    let (a, h) = (0.04, 0.03);
    let mesh = structured_box(Vector3::zeros(), [a, a, h], [2, 2, 3], ElementKind::Tet4);
    let mut model = Model::new(
        mesh,
        vec![Section {
            material: Box::new(NeoHookean::from_young_poisson(5e4, 0.3)),
            density: 0.0,
        }],
    );
    (0..3).for_each(|i| model.prescribe("z-", i, 0.0));
    let centre = Vector3::new(a / 2.0, a / 2.0, h);
    model.rigid.bodies.push(RigidBody::new(
        "plate",
        centre,
        model.mesh.node_sets["z+"].clone(),
    ));
    let theta = Vector3::new(0.3, 0.2, 0.1).normalize() * 0.4;
    let shift = Vector3::new(0.0, 0.0, -0.004);
    for k in 0..3 {
        let (t, r) = (model.rigid_dof(0, k), model.rigid_dof(0, 3 + k));
        model.dirichlet.extend([(t, shift[k]), (r, theta[k])]);
    }
    let sol = NewtonSolver::default().solve(&model, &mut []).unwrap();
    let rot = Rotation3::new(theta).into_inner();
    for &n in &model.mesh.node_sets["z+"] {
        let x0 = model.mesh.nodes[n];
        let expected = rot * (x0 - centre) + centre + shift - x0;
        let got = Vector3::from_column_slice(&sol.u[3 * n..3 * n + 3]);
        assert!(
            (got - expected).norm() < 1e-15,
            "node {n}: {got} vs {expected}"
        );
    }
    let base: Vector3<f64> = model.mesh.node_sets["z-"]
        .iter()
        .map(|&n| Vector3::from_column_slice(&sol.reaction[3 * n..3 * n + 3]))
        .sum();
    let body =
        Vector3::from_column_slice(&sol.reaction[model.rigid_dof(0, 0)..model.rigid_dof(0, 3)]);
    assert!(
        (base + body).norm() < 1e-8 * base.norm().max(1.0),
        "base {base} body {body}"
    );
    eprintln!("prescribed tilt: base reaction {base:.4} N, body reaction {body:.4} N");
}

/// A rigid pendulum (no mesh) hung from a fixed body by a spherical joint
/// at its rotation centre, its weight 0.3 m below, pushed sideways: the
/// finite equilibrium angle is `atan(F/W)` (dead loads), here 0.6 rad.
#[test]
fn pendulum_on_spherical_joint_reaches_the_static_angle() {
    let mesh = structured_box(
        Vector3::new(1.0, 1.0, 1.0),
        [0.01; 3],
        [1, 1, 1],
        ElementKind::Tet4,
    );
    let mut model = Model::new(
        mesh,
        vec![Section {
            material: Box::new(NeoHookean::from_young_poisson(1e5, 0.3)),
            density: 0.0,
        }],
    );
    (0..3).for_each(|i| model.prescribe("z-", i, 0.0));
    let (weight, push) = (100.0, 100.0 * 0.6f64.tan());
    let hinge = Vector3::new(0.0, 0.0, 0.3);
    let mut bob = RigidBody::new("bob", hinge, Vec::new());
    bob.loads.push(PointLoad {
        point: Vector3::zeros(),
        force: Vector3::new(push, 0.0, -weight),
    });
    model
        .rigid
        .bodies
        .push(RigidBody::new("support", hinge, Vec::new()));
    model.rigid.bodies.push(bob);
    model.rigid.joints.push(SphericalJoint {
        bodies: [0, 1],
        point: hinge,
        stiffness: 1e9,
    });
    // Support fixed; the bob may not spin about the other two axes.
    let held: Vec<_> = (0..6)
        .map(|k| model.rigid_dof(0, k))
        .chain([3, 5].map(|k| model.rigid_dof(1, k)))
        .collect();
    model.dirichlet.extend(held.into_iter().map(|d| (d, 0.0)));
    let sol = NewtonSolver::default().solve(&model, &mut []).unwrap();
    let angle = sol.u[model.rigid_dof(1, 4)];
    assert!((angle + 0.6).abs() < 1e-9, "angle {angle}"); // swings to +x: θy < 0
    let joint_gap = model
        .rigid
        .point_displacement(model.mesh.nodes.len(), 1, &hinge, &sol.u);
    let expected_gap = Vector3::new(push, 0.0, -weight) / 1e9;
    assert!(
        (joint_gap - expected_gap).norm() < 1e-12,
        "joint gap {joint_gap}"
    );
    let iterations: usize = sol.steps.iter().map(|s| s.iterations).sum();
    eprintln!(
        "pendulum: θ = {angle:.9} rad, {} steps, {iterations} iterations",
        sol.steps.len()
    );
}
