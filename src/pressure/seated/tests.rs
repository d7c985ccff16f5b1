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
        "{label}: {} nodes, {} elements, {} steps; max p {:.1} kPa at ({:.0}, {:.0}, {:.0}) mm, \
         mean p {:.1} kPa, area {:.0} cm², force {:.1} N, von Mises under IT {:.1} kPa, pelvis {:.1} mm",
        r.nodes,
        r.elements,
        r.load_steps,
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

/// Total weight the seat must carry: tissue + upper body + lower legs.
fn expected_load(model: &Model) -> f64 {
    let gravity: f64 = model
        .external_force()
        .unwrap()
        .iter()
        .skip(2)
        .step_by(3)
        .sum();
    let bodies: f64 = model
        .rigid
        .bodies
        .iter()
        .flat_map(|b| &b.loads)
        .map(|l| l.force.z)
        .sum();
    -(gravity + bodies)
}

#[test]
fn buttocks_on_rigid_plane() {
    let c = case(Seat::RigidPlane, 0.025);
    let (model, _) = c.build();
    let load = expected_load(&model);
    let r = c.solve().unwrap();
    report("rigid plane 25 mm", &r);
    assert!(
        (r.contact_force.z - load).abs() < 1e-3 * load,
        "{} vs {load}",
        r.contact_force.z
    );
}
