//! Solver verification: homogeneous large-strain compression against the
//! analytic uniaxial-stress solutions, a TET10 cantilever against beam
//! theory, self-weight of a laterally confined column, a clear error for
//! an impossible problem, and the same solution on one and two
//! factorization threads.

use super::*;
use crate::pressure::assembly::Section;
use crate::pressure::material::HyperfoamTerm;
use crate::pressure::material::{Hyperfoam, LinearElastic, Material, NeoHookean};
use crate::pressure::mesh::{structured_box, ElementKind};
use crate::pressure::test_util::{hyperfoam_uniaxial_exact, neo_hookean_uniaxial};
use nalgebra::Vector3;

/// The term of `Hyperfoam::seat_foam_default()`.
const SEAT_FOAM: HyperfoamTerm = HyperfoamTerm {
    mu: 0.1e6,
    alpha: 20.0,
    nu: 0.0,
};

/// Block `[0, a]² × [0, h]` with symmetry planes `x = 0`, `y = 0`, `z = 0`.
fn symmetric_block(
    kind: ElementKind,
    cells: [usize; 3],
    a: f64,
    h: f64,
    material: Box<dyn Material>,
    density: f64,
) -> Model {
    let mesh = structured_box(Vector3::zeros(), [a, a, h], cells, kind);
    let mut model = Model::new(mesh, vec![Section { material, density }]);
    model.prescribe("x-", 0, 0.0);
    model.prescribe("y-", 1, 0.0);
    model.prescribe("z-", 2, 0.0);
    model
}

/// Total `z` reaction on a node set.
fn reaction_z(model: &Model, solution: &Solution, set: &str) -> f64 {
    model.mesh.node_sets[set]
        .iter()
        .map(|&n| solution.reaction[3 * n + 2])
        .sum()
}

/// 50 % uniaxial compression (stretch 0.5) of a compressible neo-Hookean
/// block on a TET4 mesh: the state is homogeneous, so the FE solution must
/// match the analytic one to solver tolerance. One full increment with at
/// most 4 iterations fails, so the load stepping must cut back and regrow.
#[test]
fn large_compression_matches_analytic_neo_hookean() {
    let (e, nu, a, h, s) = (3.0e4, 0.3, 0.02, 0.02, 0.5);
    let mat = NeoHookean::from_young_poisson(e, nu);
    let (p, t) = neo_hookean_uniaxial(mat.mu, mat.lambda, s);
    let mut model = symmetric_block(ElementKind::Tet4, [2, 2, 2], a, h, Box::new(mat), 0.0);
    model.prescribe("z+", 2, (s - 1.0) * h);
    let mut solver = NewtonSolver::new(SolverOptions {
        initial_step: 1.0,
        max_iterations: 4,
        ..Default::default()
    });
    let sol = solver.solve(&model, &mut []).unwrap();
    assert!(sol.cutbacks > 0 && sol.steps.len() > 1);
    let force = reaction_z(&model, &sol, "z+");
    assert!(
        (force - p * a * a).abs() < 1e-7 * (p * a * a).abs(),
        "force {force} vs {}",
        p * a * a
    );
    let corner = model.mesh.node_sets["x+"]
        .iter()
        .copied()
        .find(|n| model.mesh.node_sets["y+"].contains(n))
        .unwrap();
    assert!((sol.u[3 * corner] - (t - 1.0) * a).abs() < 1e-9 * a);
    eprintln!(
        "neo-Hookean 50 %: P = {p:.1} Pa, t = {t:.4}, steps {:?}, cutbacks {}",
        sol.steps, sol.cutbacks
    );
}

/// 60 % compression of the seat-foam hyperfoam (ν = 0: no lateral strain)
/// on TET10 in one increment.
#[test]
fn large_compression_matches_analytic_hyperfoam() {
    let (a, h, s) = (0.02, 0.02, 0.4);
    let mut model = symmetric_block(
        ElementKind::Tet10,
        [1, 1, 2],
        a,
        h,
        Box::new(Hyperfoam::seat_foam_default()),
        0.0,
    );
    model.prescribe("z+", 2, (s - 1.0) * h);
    let mut solver = NewtonSolver::new(SolverOptions {
        initial_step: 1.0,
        ..Default::default()
    });
    let sol = solver.solve(&model, &mut []).unwrap();
    let (p, _) = hyperfoam_uniaxial_exact(&[SEAT_FOAM], s);
    let force = reaction_z(&model, &sol, "z+");
    assert!(
        (force - p * a * a).abs() < 1e-7 * (p * a * a).abs(),
        "force {force} vs {}",
        p * a * a
    );
    let lateral = model.mesh.node_sets["x+"]
        .iter()
        .map(|&n| sol.u[3 * n].abs())
        .fold(0.0, f64::max);
    assert!(lateral < 1e-10 * a);
    eprintln!(
        "hyperfoam 60 %: P = {p:.1} Pa, steps {:?}, cutbacks {}",
        sol.steps, sol.cutbacks
    );
}

/// TET10 cantilever (L = 0.1 m, 10 × 10 mm section, clamped at x = 0) under
/// a small tip load: tip deflection vs Timoshenko beam theory
/// `δ = PL³/(3EI) + PL/(κGA)`, κ = 5/6.
#[test]
fn cantilever_tip_deflection_matches_beam_theory() {
    let (l, b, e, nu, p) = (0.1, 0.01, 1.0e6, 0.3, 1e-3);
    let mesh = structured_box(Vector3::zeros(), [l, b, b], [10, 2, 2], ElementKind::Tet10);
    let mut model = Model::new(
        mesh,
        vec![Section {
            material: Box::new(LinearElastic::new(e, nu)),
            density: 0.0,
        }],
    );
    for c in 0..3 {
        model.prescribe("x-", c, 0.0);
    }
    let tip = model.mesh.node_sets["x+"].clone();
    model.nodal_forces = tip
        .iter()
        .map(|&n| (3 * n + 2, -p / tip.len() as f64))
        .collect();
    let sol = NewtonSolver::default().solve(&model, &mut []).unwrap();
    let deflection = -tip.iter().map(|&n| sol.u[3 * n + 2]).sum::<f64>() / tip.len() as f64;
    let inertia = b.powi(4) / 12.0;
    let g = e / (2.0 * (1.0 + nu));
    let theory = p * l.powi(3) / (3.0 * e * inertia) + p * l / (5.0 / 6.0 * g * b * b);
    eprintln!("cantilever: FE {deflection:.4e} m, Timoshenko {theory:.4e} m");
    assert!((deflection / theory - 1.0).abs() < 0.03);
}

/// Column of height H on a fixed base with frictionless side walls under its
/// own weight: total base reaction = weight, and the top settles by
/// `ρ g H² / (2 M)` with the constrained modulus `M = λ + 2μ` (strain ≈ 1 %).
#[test]
fn self_weight_reaction_equals_weight_and_settlement_matches() {
    let (a, h, rho, e, nu) = (0.02, 0.1, 1000.0, 1.0e5, 0.3);
    let mut model = symmetric_block(
        ElementKind::Tet10,
        [1, 1, 6],
        a,
        h,
        Box::new(NeoHookean::from_young_poisson(e, nu)),
        rho,
    );
    model.prescribe("x+", 0, 0.0);
    model.prescribe("y+", 1, 0.0);
    model.gravity = Vector3::new(0.0, 0.0, -9.81);
    let sol = NewtonSolver::default().solve(&model, &mut []).unwrap();
    let weight = rho * 9.81 * a * a * h;
    let base = reaction_z(&model, &sol, "z-");
    assert!(
        (base - weight).abs() < 1e-8 * weight,
        "base reaction {base} vs weight {weight}"
    );
    let (lam, mu) = crate::pressure::tensor::lame_from_young_poisson(e, nu);
    let settlement = rho * 9.81 * h * h / (2.0 * (lam + 2.0 * mu));
    let top = -model.mesh.node_sets["z+"]
        .iter()
        .map(|&n| sol.u[3 * n + 2])
        .sum::<f64>()
        / model.mesh.node_sets["z+"].len() as f64;
    eprintln!("self weight: settlement FE {top:.4e} m, small-strain {settlement:.4e} m");
    assert!((top / settlement - 1.0).abs() < 0.01);
}

/// One TET4 cell of 10 mm of a soft neo-Hookean solid on symmetry planes.
fn one_cell_block() -> Model {
    let material = Box::new(NeoHookean::from_young_poisson(1e4, 0.3));
    symmetric_block(ElementKind::Tet4, [1, 1, 1], 0.01, 0.01, material, 0.0)
}

/// Pressing a block to −150 % of its height cannot succeed: the solver
/// reports the failure (inverted elements) instead of panicking.
#[test]
fn impossible_compression_is_an_error_not_a_panic() {
    let mut model = one_cell_block();
    model.prescribe("z+", 2, -0.015);
    let err = NewtonSolver::new(SolverOptions {
        min_step: 1e-3,
        ..Default::default()
    })
    .solve(&model, &mut [])
    .unwrap_err();
    match &err {
        SolveError::StepTooSmall {
            lambda,
            last_failure,
            equilibrium,
        } => {
            assert!(*lambda < 1.0 / 1.5 + 1e-9, "lambda {lambda}");
            // The last equilibrium holds the top where the path left it.
            for &n in &model.mesh.node_sets["z+"] {
                assert!((equilibrium[3 * n + 2] + lambda * 0.015).abs() < 1e-12);
            }
            assert!(
                matches!(
                    last_failure,
                    IncrementFailure::Element(_)
                        | IncrementFailure::TooManyIterations { .. }
                        | IncrementFailure::Diverged { .. }
                ),
                "{last_failure:?}"
            );
        }
        other => panic!("unexpected {other:?}"),
    }
    eprintln!("{err}");
}

/// Benchmark (run with `--ignored --nocapture`): a 0.4 × 0.4 × 0.1 m seat
/// foam cushion block of ≈ 10 k TET10 nodes, base fixed, compressed 30 mm
/// by a rigid plane moving down onto its top (frictional contact). Prints
/// DOFs, tangent nonzeros, increments, iterations and wall time.
#[test]
#[ignore = "benchmark: ~10 k-node cushion solve"]
fn cushion_block_benchmark() {
    use crate::pressure::contact::{ContactSettings, Master, NodeToSurface};
    let (size, thickness, travel) = (0.4, 0.1, 0.03);
    let mesh = structured_box(
        Vector3::zeros(),
        [size, size, thickness],
        [16, 16, 4],
        ElementKind::Tet10,
    );
    let mut model = Model::new(
        mesh,
        vec![Section {
            material: Box::new(Hyperfoam::seat_foam_default()),
            density: 30.0,
        }],
    );
    for c in 0..3 {
        model.prescribe("z-", c, 0.0);
    }
    model.gravity = Vector3::new(0.0, 0.0, -9.81);
    let plane = Master::RigidPlane {
        point: Vector3::new(0.0, 0.0, thickness),
        normal: -Vector3::z(),
        travel: Vector3::new(0.0, 0.0, -travel),
    };
    let e0 = 2.0 * SEAT_FOAM.mu; // small-strain modulus E0 = 2μ(1 + ν)
    let h = thickness / 8.0; // node spacing through the thickness
    let mut contact = NodeToSurface::new(
        &model.mesh,
        &model.mesh.face_sets["z+"],
        plane,
        ContactSettings::new(10.0 * e0 / h, 1e-5),
    );
    let start = std::time::Instant::now();
    let mut solver = NewtonSolver::default();
    let sol = solver.solve(&model, &mut [&mut contact]).unwrap();
    let elapsed = start.elapsed().as_secs_f64();
    let results = contact.results(&model.mesh.nodes, &sol.u, 1.0);
    let force = -crate::pressure::contact::total_force(&results)[2]; // plate pushes down
    let iterations: usize = sol.steps.iter().map(|s| s.iterations).sum();
    eprintln!(
        "cushion: {} nodes, {} DOF, {} TET10, tangent nnz {}, {} increments ({} cut back), {iterations} Newton iterations, {:.2} s total, {:.3} s per iteration; plate force {force:.1} N ({:.1} kPa mean)",
        model.mesh.nodes.len(), model.dof_count(), model.mesh.element_count(), model.tangent(&[]).nnz(), sol.steps.len(), sol.cutbacks, elapsed, elapsed / iterations as f64, force / (size * size) * 1e-3
    );
    eprintln!("{:?}", sol.steps);
    // ν = 0 foam under a frictional plate: uniaxial strain = uniaxial stress.
    let (analytic, _) = hyperfoam_uniaxial_exact(&[SEAT_FOAM], 1.0 - travel / thickness);
    assert!((-force / (size * size) / analytic - 1.0).abs() < 0.01);
}

/// A node outside every element (as Gmsh may write) is held, not a
/// singular tangent.
#[test]
fn orphan_nodes_are_held() {
    let mut model = one_cell_block();
    model.mesh.nodes.push(Vector3::new(1.0, 1.0, 1.0));
    model.prescribe("z+", 2, -1e-3);
    assert_eq!(model.orphan_nodes(), vec![8]);
    let sol = NewtonSolver::default().solve(&model, &mut []).unwrap();
    assert_eq!(&sol.u[24..], &[0.0; 3]);
}

/// Threads change how the factorization groups its sums, not the
/// solution: a TET10 block under 20 % compression (about 4000 DOFs, large
/// enough for faer to split supernodes) solved with one and two threads.
#[test]
fn threads_give_the_same_solution() {
    let (a, h) = (0.02, 0.02);
    let solve = |threads: usize| {
        let mat = NeoHookean::from_young_poisson(3.0e4, 0.45);
        let mut model = symmetric_block(ElementKind::Tet10, [6, 6, 6], a, h, Box::new(mat), 0.0);
        model.prescribe("z+", 2, -0.2 * h);
        let options = SolverOptions {
            threads,
            ..Default::default()
        };
        NewtonSolver::new(options).solve(&model, &mut []).unwrap().u
    };
    let (serial, parallel) = (solve(1), solve(2));
    let difference = serial
        .iter()
        .zip(&parallel)
        .map(|(s, p)| (s - p).abs())
        .fold(0.0, f64::max);
    assert!(difference < 1e-12 * h, "{difference:e} m");
}

/// A clamped shallow arch (span 200 mm, rise 20 mm, 4 × 10 mm section,
/// neo-Hookean `E = 1 MPa`) under a uniform downward load `load_pa` on its
/// top; its crown node.
fn shallow_arch(load_pa: f64) -> (Model, usize) {
    let (span, rise, thickness, width) = (0.2, 0.02, 0.004, 0.01);
    let size = [span, width, thickness];
    let mut mesh = structured_box(Vector3::zeros(), size, [40, 1, 2], ElementKind::Tet4);
    // The box bent onto the circle through the ends and the crown.
    let radius = (span * span / 4.0 + rise * rise) / (2.0 * rise);
    let half_angle = (span / 2.0 / radius).asin();
    for p in &mut mesh.nodes {
        let (phi, r) = ((p.x / span - 0.5) * 2.0 * half_angle, radius + p.z);
        let z = r * phi.cos() - radius * half_angle.cos();
        *p = Vector3::new(span / 2.0 + r * phi.sin(), p.y, z);
    }
    let crown = (0..mesh.nodes.len())
        .max_by(|&a, &b| mesh.nodes[a].z.total_cmp(&mesh.nodes[b].z))
        .unwrap();
    let material = Box::new(NeoHookean::from_young_poisson(1.0e6, 0.3));
    let mut model = Model::new(mesh, vec![Section { material, density: 0.0 }]);
    for set in ["x-", "x+"] {
        (0..3).for_each(|i| model.prescribe(set, i, 0.0));
    }
    model.prescribe("y-", 1, 0.0);
    model.apply_traction("z+", Vector3::new(0.0, 0.0, -load_pa));
    (model, crown)
}

/// Under load control the arch snaps through at about 102 Pa: no
/// equilibrium lies near the last one, and the increments fall below the
/// minimum. The stabilized walk crosses to the inverted arch, which
/// carries the full 400 Pa, and ends at an equilibrium without its springs.
#[test]
fn a_stabilized_walk_carries_the_arch_through_its_snap() {
    let (model, crown) = shallow_arch(400.0);
    let without = SolverOptions { max_stabilized_steps: 0, ..Default::default() };
    let stopped = NewtonSolver::new(without).solve(&model, &mut []);
    let Err(SolveError::StepTooSmall { lambda, .. }) = stopped else {
        panic!("the arch passed its snap-through without a walk");
    };
    assert!((0.2..0.3).contains(&lambda), "limit at {lambda} of 400 Pa");
    let sol = NewtonSolver::new(SolverOptions::default()).solve(&model, &mut []).unwrap();
    let walked: Vec<_> = sol.steps.iter().filter(|s| s.stabilized_steps > 0).collect();
    assert_eq!(walked.len(), 1, "{:?}", sol.steps);
    assert!(walked[0].lambda > lambda);
    // Inverted: the crown, 20 mm above the chord, ends more than 20 mm below it.
    assert!(sol.u[3 * crown + 2] < -0.04, "crown moved {} m", sol.u[3 * crown + 2]);
    let constraints = Constraints::new(model.dof_count(), &fixed_dofs(&model));
    let load = 400.0 * 0.2 * 0.01;
    assert!(free_norm(&sol.reaction, &constraints) < 1e-8 * load);
    eprintln!(
        "limit at {:.1} Pa; walked {} pseudo-steps to {:.4}; crown {:.1} mm",
        400.0 * lambda,
        walked[0].stabilized_steps,
        walked[0].lambda,
        1e3 * sol.u[3 * crown + 2]
    );
}
