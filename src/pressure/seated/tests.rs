//! Seated solves: buttocks on a rigid plane and on the thesis foam cushion,
//! compared with thesis Ch. 5 (max pressure 57 kPa on a rigid surface,
//! under the ischial tuberosities; 40–50 kPa von Mises under them).

use super::*;
use crate::pressure::buttocks::ButtocksParameters;

fn case(seat: Seat, element_size: f64) -> SeatedCase {
    SeatedCase {
        geometry: ButtocksGeometry::new(ButtocksParameters::default()),
        element_size,
        body_mass: 75.0,
        seat,
    }
}

fn report(label: &str, r: &SeatedResult) {
    eprintln!(
        "{label}: {} nodes, {} elements, {} steps, {} iterations, {} augmentations; max p {:.1} kPa at ({:.0}, {:.0}, {:.0}) mm, \
         mean p {:.1} kPa, area {:.0} cm², force {:.1} N, von Mises under IT {:.1} kPa, pelvis {:.1} mm",
        r.nodes,
        r.elements,
        r.load_steps,
        r.iterations,
        r.augmentations,
        r.max_pressure / 1e3,
        r.max_pressure_at.x * 1e3,
        r.max_pressure_at.y * 1e3,
        r.max_pressure_at.z * 1e3,
        r.mean_pressure / 1e3,
        r.contact_area * 1e4,
        r.contact_force.z,
        r.peak_von_mises_under_tuberosities / 1e3,
        r.pelvis_settlement * 1e3
    );
}

/// Total weight the seat must carry: buttocks tissue and skin (not the
/// cushion's own weight) plus the rigid-body loads.
fn expected_load(model: &Model) -> f64 {
    let body_regions = [TISSUE_REGION, crate::pressure::mesh::SKIN_REGION];
    let tissue: f64 = (0..model.mesh.element_count())
        .filter(|&e| body_regions.contains(&model.mesh.regions[e]))
        .map(|e| model.mesh.corner_volume(e) * model.sections[model.mesh.regions[e]].density)
        .sum::<f64>()
        * GRAVITY;
    let bodies: f64 = model
        .rigid
        .bodies
        .iter()
        .flat_map(|b| &b.loads)
        .map(|l| l.force.z)
        .sum();
    tissue - bodies
}

/// Solves `c`, checks that the seat carries the whole weight, reports.
fn solve_and_check(label: &str, c: &SeatedCase) -> SeatedResult {
    let (model, _) = c.build();
    let load = expected_load(&model);
    let r = c.solve().unwrap();
    report(label, &r);
    assert!(
        (r.contact_force.z - load).abs() < 1e-3 * load,
        "{} vs {load}",
        r.contact_force.z
    );
    r
}

/// Whether a point lies within 1.5 elements of a tuberosity (horizontally).
fn under_tuberosity(c: &SeatedCase, p: &Vector3<f64>) -> bool {
    let x_it = c.geometry.parameters.tuberosity_spacing / 2.0;
    (p.x.abs() - x_it).hypot(p.y) <= c.element_size * 1.5
}

/// Thesis §5.4: on a rigid surface the maximum pressure lies under the
/// ischial tuberosities (57 kPa in the thesis).
#[test]
fn buttocks_on_rigid_plane() {
    let c = case(Seat::RigidPlane, 0.025);
    let r = solve_and_check("rigid plane 25 mm", &c);
    assert!(
        under_tuberosity(&c, &r.max_pressure_at),
        "max at {}",
        r.max_pressure_at
    );
}

/// Thesis Fig. 5.7 (reference model, soft vs rigid seat): on the foam the
/// maximum pressure drops (to 39 % in the thesis) and the contact area grows
/// (to 123 %). Slow: two solves. Fails at present (25 mm): the peak drops
/// to 41 %, but the contact area stays at the flat bottom terrace of the
/// voxel skin (969 cm² on both seats), and the contact-force readout on the
/// deformable master exceeds the carried weight by 0.7 %.
#[test]
#[ignore]
fn foam_cushion_lowers_peak_pressure_and_spreads_contact() {
    let rigid = solve_and_check("rigid plane 25 mm", &case(Seat::RigidPlane, 0.025));
    let foam = solve_and_check(
        "foam cushion 25 mm",
        &case(Seat::parameter_study_cushion(), 0.025),
    );
    eprintln!(
        "foam / rigid: max p {:.0} %, mean p {:.0} %, area {:.0} %",
        100.0 * foam.max_pressure / rigid.max_pressure,
        100.0 * foam.mean_pressure / rigid.mean_pressure,
        100.0 * foam.contact_area / rigid.contact_area
    );
    assert!(foam.max_pressure < rigid.max_pressure);
    assert!(foam.contact_area > rigid.contact_area);
}

/// The thesis's 10 mm element size on the rigid plane (slow).
#[test]
#[ignore]
fn buttocks_on_rigid_plane_10_mm() {
    let c = case(Seat::RigidPlane, 0.01);
    let r = solve_and_check("rigid plane 10 mm", &c);
    assert!(
        under_tuberosity(&c, &r.max_pressure_at),
        "max at {}",
        r.max_pressure_at
    );
}
