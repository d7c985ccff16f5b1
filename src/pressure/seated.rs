//! Seated buttocks on a seat (thesis §5.2–5.4): the procedural geometry of
//! [`super::buttocks`] with rigid bones, the thesis tissue materials, the
//! upper-body weight on the pelvis, frictional contact with a rigid plane or
//! a foam cushion block, load stepped with gravity; seat-pressure outputs.
//!
//! Load path: the pelvis body (iliac/ischial block, sacrum and the top cut,
//! which stands for the trunk tissue above) carries the weight of head, arms
//! and trunk; each femur hangs on a spherical hip joint and carries the
//! lower leg and foot at the knee (feet unsupported, as for the thesis's
//! volunteer, §5.4). The pelvis is held upright and laterally/fore-aft in
//! place (the thesis's pelvis–upper-body joint keeps the posture); only its
//! vertical translation is free.

#[cfg(test)]
mod tests;

use super::assembly::{Model, Section};
use super::buttocks::ButtocksGeometry;
use super::contact::{
    contact_area, total_force, ContactSettings, Master, NodeContact, NodeToSurface,
};
use super::element::tet4_cauchy_stress;
use super::material::{CompressibleMooneyRivlin, Hyperfoam, StVenantKirchhoff};
use super::mesh::{structured_box, ElementKind, Mesh, TISSUE_REGION};
use super::rigid::{PointLoad, RigidBody, SphericalJoint};
use super::solver::{NewtonSolver, SolveError, SolverOptions};
use nalgebra::Vector3;

const GRAVITY: f64 = 9.81;
/// Head, arms and trunk: 67.8 % of body mass (Winter, *Biomechanics and
/// Motor Control of Human Movement*, 4th ed. 2009, Table 4.1).
const HAT_MASS_FRACTION: f64 = 0.678;
/// Leg (shank) 4.65 % plus foot 1.45 % of body mass per side (Winter 2009).
const LOWER_LEG_MASS_FRACTION: f64 = 0.0465 + 0.0145;
/// Soft-tissue density (kg/m³), water-like lumped fat and muscle.
const TISSUE_DENSITY: f64 = 1000.0;
/// Skin: linear elastic `E = 0.15 MPa`, `ν = 0.46`, `ρ = 1100 kg/m³`
/// (thesis §5.2.3), here as St. Venant–Kirchhoff for large rotations.
const SKIN: (f64, f64, f64) = (0.15e6, 0.46, 1100.0);
/// Friction skin–seat (brief; the contact module's default).
const FRICTION: f64 = 0.3;

/// The seat under the buttocks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Seat {
    /// Rigid horizontal plane `z = 0`.
    RigidPlane,
    /// Flat block of [`Hyperfoam::seat_foam_default`] with its top at `z = 0`,
    /// bottom fixed: `size` (m) and `cells` of the structured TET4 mesh.
    FoamCushion { size: [f64; 3], cells: [usize; 3] },
}

impl Seat {
    /// The thesis's parameter-study cushion (§5.3.2, Fig. 5.7 "soft
    /// surface"): 500 × 600 mm, 60 mm thick, three layers of 20 mm elements,
    /// here of [`Hyperfoam::seat_foam_default`] (`E0 = 0.2 MPa`, the
    /// §5.3.2 soft-cushion stiffness).
    pub fn parameter_study_cushion() -> Self {
        Seat::FoamCushion {
            size: [0.5, 0.6, 0.06],
            cells: [25, 30, 3],
        }
    }
}

/// A seated load case.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatedCase {
    pub geometry: ButtocksGeometry,
    /// Element size of the buttocks voxel mesh (m).
    pub element_size: f64,
    /// Body mass (kg): the thesis's volunteer, 75 kg (§5.4).
    pub body_mass: f64,
    pub seat: Seat,
}

/// Seat-pressure results at full load.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatedResult {
    pub max_pressure: f64,
    /// Contact force over contact area (Pa).
    pub mean_pressure: f64,
    pub contact_area: f64,
    /// Total force the seat exerts on the body (N).
    pub contact_force: Vector3<f64>,
    /// Where the largest pressure acts (reference position, m).
    pub max_pressure_at: Vector3<f64>,
    /// Largest element von Mises stress of the soft tissue within 40 mm
    /// (horizontally) of a tuberosity and below its lowest point (Pa).
    pub peak_von_mises_under_tuberosities: f64,
    /// Vertical pelvis displacement (m, negative = down).
    pub pelvis_settlement: f64,
    pub nodes: usize,
    pub elements: usize,
    pub load_steps: usize,
    /// Newton iterations and augmented Lagrangian passes, summed over steps.
    pub iterations: usize,
    pub augmentations: usize,
}

/// Penalty and gap tolerance for the skin contact: `ε_N = 10⁸ Pa/m` makes
/// the penalty gap 0.6 mm at the thesis's 57 kPa; the augmented Lagrangian
/// passes bring it under 0.5 mm.
fn contact_settings() -> ContactSettings {
    ContactSettings {
        friction: FRICTION,
        ..ContactSettings::new(1e8, 5e-4)
    }
}

/// Initial overlap of the seat with the lowest skin nodes (m): a few nodes
/// in contact from the start give the free-floating body a vertical support
/// in the first Newton step.
const INITIAL_OVERLAP: f64 = 1e-4;

/// Skin faces that may touch the seat (all corners below `z = 120 mm`, three
/// quarters of the thigh thickness: a lower cap would bound the contact
/// area by construction);
/// the rest of the skin never reaches it and only costs contact checks.
fn seat_side_skin(mesh: &Mesh) -> Vec<super::mesh::Face> {
    let low = |f: &super::mesh::Face| mesh.face_nodes(*f).iter().all(|&n| mesh.nodes[n].z < 0.12);
    mesh.face_sets["skin"].iter().copied().filter(low).collect()
}

impl SeatedCase {
    /// The model and its contact interface.
    pub fn build(&self) -> (Model, NodeToSurface) {
        let mut mesh = self.geometry.mesh(self.element_size);
        let skin_faces = seat_side_skin(&mesh);
        let mut sections = vec![
            Section {
                material: Box::new(CompressibleMooneyRivlin::thesis_soft_tissue()),
                density: TISSUE_DENSITY,
            },
            Section {
                material: Box::new(StVenantKirchhoff::new(SKIN.0, SKIN.1)),
                density: SKIN.2,
            },
        ];
        if let Seat::FoamCushion { size, cells } = self.seat {
            let origin = Vector3::new(
                -size[0] / 2.0,
                0.06 - size[1] / 2.0,
                INITIAL_OVERLAP - size[2],
            );
            mesh.append(
                &structured_box(origin, size, cells, ElementKind::Tet4),
                "cushion/",
            );
            sections.push(Section {
                material: Box::new(Hyperfoam::seat_foam_default()),
                density: 56.1, // thesis §5.3.1 soft cushion
            });
        }
        let master = match self.seat {
            Seat::RigidPlane => Master::RigidPlane {
                point: Vector3::new(0.0, 0.0, INITIAL_OVERLAP),
                normal: Vector3::z(),
                travel: Vector3::zeros(),
            },
            Seat::FoamCushion { .. } => Master::surface(&mesh, &mesh.face_sets["cushion/z+"]),
        };
        let contact = NodeToSurface::new(&mesh, &skin_faces, master, contact_settings());
        let mut model = Model::new(mesh, sections);
        model.gravity = Vector3::new(0.0, 0.0, -GRAVITY);
        if matches!(self.seat, Seat::FoamCushion { .. }) {
            (0..3).for_each(|i| model.prescribe("cushion/z-", i, 0.0));
        }
        self.add_bones(&mut model);
        (model, contact)
    }

    /// Pelvis (with sacrum and the top cut) and femora as rigid bodies.
    fn add_bones(&self, model: &mut Model) {
        let mesh = &model.mesh;
        let g = &self.geometry;
        // A coarse mesh may miss a small bone (no tissue cell beside it).
        let set = |name: &str| mesh.node_sets.get(name).into_iter().flatten().copied();
        // Trunk tissue above the pelvis moves with it; the thigh part of the
        // top cut (ahead of the hip joints) stays free.
        let hip_y = g.hip_centres[0].y;
        let mut pelvis_nodes: Vec<usize> = set("pelvis").chain(set("sacrum")).collect();
        pelvis_nodes.extend(set("z+").filter(|&n| mesh.nodes[n].y <= hip_y));
        pelvis_nodes.sort_unstable();
        pelvis_nodes.dedup();
        let centre = Vector3::new(0.0, 0.0, g.parameters.top);
        let mut pelvis = RigidBody::new("pelvis", centre, pelvis_nodes);
        pelvis.loads.push(PointLoad {
            point: centre,
            force: Vector3::new(0.0, 0.0, -HAT_MASS_FRACTION * self.body_mass * GRAVITY),
        });
        model.rigid.bodies.push(pelvis);
        let knee = g.parameters.thigh_length + 0.16; // buttock–knee ≈ 595 mm
        for (side, name) in ["femur_left", "femur_right"].into_iter().enumerate() {
            let hip = g.hip_centres[side];
            let pelvis_nodes = &model.rigid.bodies[0].nodes;
            let femur_nodes: Vec<usize> = set(name)
                .filter(|n| pelvis_nodes.binary_search(n).is_err())
                .collect();
            let mut femur = RigidBody::new(name, hip, femur_nodes);
            femur.loads.push(PointLoad {
                point: Vector3::new(hip.x, knee, hip.z),
                force: Vector3::new(
                    0.0,
                    0.0,
                    -LOWER_LEG_MASS_FRACTION * self.body_mass * GRAVITY,
                ),
            });
            model.rigid.bodies.push(femur);
            model.rigid.joints.push(SphericalJoint {
                bodies: [0, side + 1],
                point: hip,
                stiffness: 1e7,
            });
        }
        let held: Vec<usize> = [0, 1, 3, 4, 5]
            .iter()
            .map(|&k| model.rigid_dof(0, k))
            .collect();
        model.dirichlet.extend(held.into_iter().map(|d| (d, 0.0)));
    }

    /// Solves the case and evaluates the seat pressure.
    pub fn solve(&self) -> Result<SeatedResult, SolveError> {
        let (model, mut contact) = self.build();
        let mut solver = NewtonSolver::new(SolverOptions {
            max_iterations: 30,
            ..Default::default()
        });
        let sol = solver.solve(&model, &mut [&mut contact])?;
        let states = contact.results(&model.mesh.nodes, &sol.u, 1.0);
        let mut result = self.evaluate(&model, &sol.u, &states);
        result.load_steps = sol.steps.len();
        result.iterations = sol.steps.iter().map(|s| s.iterations).sum();
        result.augmentations = sol.steps.iter().map(|s| s.augmentations).sum();
        Ok(result)
    }

    fn evaluate(&self, model: &Model, u: &[f64], states: &[NodeContact]) -> SeatedResult {
        let area = contact_area(states);
        let force = total_force(states);
        let peak = states
            .iter()
            .max_by(|a, b| a.pressure.total_cmp(&b.pressure))
            .expect("contact nodes");
        SeatedResult {
            max_pressure: peak.pressure,
            mean_pressure: if area > 0.0 { force.z / area } else { 0.0 },
            contact_area: area,
            contact_force: force,
            max_pressure_at: model.mesh.nodes[peak.node],
            peak_von_mises_under_tuberosities: self.von_mises_under_tuberosities(model, u),
            pelvis_settlement: u[model.rigid_dof(0, 2)],
            nodes: model.mesh.nodes.len(),
            elements: model.mesh.element_count(),
            load_steps: 0,
            iterations: 0,
            augmentations: 0,
        }
    }

    fn von_mises_under_tuberosities(&self, model: &Model, u: &[f64]) -> f64 {
        let p = &self.geometry.parameters;
        let x_it = p.tuberosity_spacing / 2.0;
        let mesh = &model.mesh;
        let mut peak = 0.0f64;
        for e in 0..mesh.element_count() {
            if mesh.regions[e] != TISSUE_REGION {
                continue;
            }
            let conn: [usize; 4] = mesh.element(e).try_into().expect("TET4");
            let x0 = conn.map(|n| mesh.nodes[n]);
            let c = x0.iter().sum::<Vector3<f64>>() / 4.0;
            let near = (c.x.abs() - x_it).hypot(c.y) < 0.04 && c.z < p.tissue_under_tuberosities;
            if !near {
                continue;
            }
            let ue = conn.map(|n| Vector3::from_column_slice(&u[3 * n..3 * n + 3]));
            let material = model.sections[TISSUE_REGION].material.as_ref();
            if let Ok([sigma]) = tet4_cauchy_stress(&x0, &ue, material) {
                peak = peak.max(von_mises(&sigma));
            }
        }
        peak
    }
}

fn von_mises(s: &nalgebra::Matrix3<f64>) -> f64 {
    let dev = s - nalgebra::Matrix3::identity() * (s.trace() / 3.0);
    (1.5 * dev.component_mul(&dev).sum()).sqrt()
}
