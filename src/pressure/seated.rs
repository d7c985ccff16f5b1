//! Seated buttocks on a seat (thesis §5.2–5.4): the procedural geometry of
//! [`super::buttocks`] with rigid bones, the thesis tissue materials, the
//! upper-body weight on the pelvis, frictional contact with a rigid plane or
//! a foam cushion (flat or with side wings), load stepped with gravity;
//! seat-pressure outputs.
//!
//! Load path: the pelvis body (iliac/ischial block, sacrum and the top cut,
//! which stands for the trunk tissue above) carries the weight of head, arms
//! and trunk; each femur hangs on a spherical hip joint and carries the
//! lower leg and foot at the knee (feet unsupported, as for the thesis's
//! volunteer, §5.4). The pelvis is held upright and laterally/fore-aft in
//! place (the thesis's pelvis–upper-body joint keeps the posture); only its
//! vertical translation is free (or the backward tilt is prescribed).
//!
//! | parameter | value | source |
//! | --- | --- | --- |
//! | soft tissue | Mooney–Rivlin `A1 = 1.65 kPa`, `A2 = 3.35 kPa`, `ν = 0.49` | thesis §5.2.3 |
//! | skin | `E = 0.15 MPa`, `ν = 0.46`, `ρ = 1100 kg/m³` (St. Venant–Kirchhoff membrane) | thesis §5.2.3 |
//! | skin thickness | 2 mm | assumption: buttock epidermis + dermis ≈ 1.5–2.5 mm; the thesis's skin shells give none |
//! | tissue density | 1000 kg/m³ | water-like fat and muscle (assumption) |
//! | body mass | 75 kg | thesis volunteer, §5.4 |
//! | head, arms, trunk | 67.8 % of body mass on the pelvis | Winter (2009) Table 4.1 |
//! | lower leg + foot | 6.1 % of body mass per side, at the knee | Winter (2009) Table 4.1 |
//! | friction skin–seat | 0.3 | thesis Ch. 6 reference seat |
//! | soft cushion | 500 × 600 × 60 mm, 20 mm elements, `E = 0.2 MPa` ([`soft_cushion_foam`]), `ρ = 56.1 kg/m³` | thesis §5.3.2, §5.3.1 |
//! | cushion wings | none by default; height and width as parameters ([`Wings`]), same foam | thesis §2.2 (wing zones), §6.3.4 (the buttocks held between the wings) |
//! | cushion placement | centred laterally, rear edge 240 mm behind the tuberosities ([`CUSHION_REAR_EDGE`]) | the Chapter 5 cushion centred 60 mm ahead of them |
//! | cushion ν | 0 | not in the thesis; its MADYMO foam neglects Poisson effects (§5.3.1) |
//! | tissue variation | `A1`, `A2` × 0.1 and × 10 | thesis §5.5 |
//! | pelvis tilt | 5° backwards | thesis §5.6.3, Fig. 5.12 |
//! | contact penalty | `10⁸ Pa/m`, gap tolerance 0.5 mm | numerical: 0.6 mm penalty gap at 57 kPa |
//!
//! [`chapter5`] lists the thesis cases and numbers; `seatcomfort chapter5`
//! runs them and writes the files of [`write_case`]; [`SensorMap`] is the
//! thesis's 16 × 16 pressure mat.

pub mod chapter5;
mod output;
pub mod response;
mod sensors;
#[cfg(test)]
mod tests;

pub use output::write_case;
pub use sensors::{SensorMap, SENSORS};

use super::assembly::{MembraneLayer, Model, Section};
use super::buttocks::{ButtocksGeometry, ButtocksParameters};
use super::contact::{
    contact_area, total_force, ContactSettings, Master, NodeContact, NodeToSurface,
};
use super::element::{tet10_cauchy_stress, tet4_cauchy_stress, MembraneSection};
use super::material::{
    CompressibleMooneyRivlin, Hyperfoam, HyperfoamTerm, CUSHION_NU,
    SOFT_CUSHION_E,
};
use super::mesh::{structured_box, ElementKind, Mesh, TISSUE_REGION};
use super::rigid::{PointLoad, RigidBody, SphericalJoint};
use super::solver::{LoadState, NewtonSolver, SolveCost, SolveError, SolverOptions, StepReport};
use nalgebra::Vector3;

pub const GRAVITY: f64 = 9.81;
/// Soft-tissue Poisson ratio (thesis §5.2.3).
const TISSUE_NU: f64 = 0.49;
/// Head, arms and trunk: 67.8 % of body mass (Winter, *Biomechanics and
/// Motor Control of Human Movement*, 4th ed. 2009, Table 4.1).
const HAT_MASS_FRACTION: f64 = 0.678;
/// Leg (shank) 4.65 % plus foot 1.45 % of body mass per side (Winter 2009).
const LOWER_LEG_MASS_FRACTION: f64 = 0.0465 + 0.0145;
/// Soft-tissue density (kg/m³), water-like lumped fat and muscle.
const TISSUE_DENSITY: f64 = 1000.0;
/// Skin: linear elastic `E = 0.15 MPa`, `ν = 0.46`, `ρ = 1100 kg/m³`
/// (thesis §5.2.3), here as St. Venant–Kirchhoff for large rotations, on
/// membranes over the whole skin surface like the thesis's skin shells
/// (§5.2.1), 2 mm thick (the thesis gives no thickness; epidermis and
/// dermis of the buttock are about 1.5–2.5 mm).
const SKIN: (f64, f64, f64) = (0.15e6, 0.46, 1100.0);
const SKIN_THICKNESS: f64 = 0.002;
/// Friction skin–seat (thesis Ch. 6 reference seat).
pub const FRICTION: f64 = 0.3;

/// The seat under the buttocks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Seat {
    /// Rigid horizontal plane `z = 0`.
    RigidPlane,
    /// Foam cushion with its pan's top at `z = 0`, bottom fixed.
    Cushion(Cushion),
}

/// A foam cushion block: structured TET4/TET10 mesh of cells of about
/// `element_size`, centred laterally under the pelvis, its rear edge at
/// [`CUSHION_REAR_EDGE`] so that a deeper cushion reaches further under the
/// thighs (as a seat's depth does); flat, or with side [`Wings`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cushion {
    /// Width (x), depth (y) and thickness under the pan (z) (m).
    pub size: [f64; 3],
    /// Raised sides of a contoured car-seat cushion.
    pub wings: Wings,
    /// Largest cell edge of the block's mesh (m).
    pub element_size: f64,
    pub foam: Foam,
    /// Factor on the foam's moduli (thesis §6.3: ×2 and ×0.5).
    pub stiffness_factor: f64,
}

/// Cushion foam models.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Foam {
    /// The thesis's soft linear cushion, `E = 0.2 MPa` ([`soft_cushion_foam`]).
    ThesisSoft,
    /// A flexible PU seat foam with a buckling plateau
    /// ([`Hyperfoam::seat_foam_default`]).
    SeatFoam,
}

/// The side wings (bolsters) of a car-seat cushion (thesis §2.2: the
/// cushion's wings are zones of their own; §6.3.4: a narrower cushion
/// holds the buttocks between them). Over the outer `width` of each side the
/// top rises smoothly (C¹, `3ξ² − 2ξ³`) from the pan to `height` above it,
/// along the whole depth; the foam under it is thicker by the same amount,
/// so the wings are the same foam, not a frame. A wider cushion moves the
/// wings outwards and widens the pan between them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wings {
    /// Rise of the wing's outer edge above the pan (m); 0: a flat cushion.
    pub height: f64,
    /// Lateral extent of each wing (m).
    pub width: f64,
}

impl Wings {
    pub const FLAT: Wings = Wings { height: 0.0, width: 0.0 };
}

/// Rear edge of a cushion (m, y): 300 mm behind the tuberosities' 60 mm
/// mark, where the thesis's 600 mm deep parameter-study cushion, centred
/// there, ends.
pub const CUSHION_REAR_EDGE: f64 = 0.06 - 0.3;

impl Seat {
    /// The thesis's Chapter 5 parameter-study cushion (§5.3.2, Fig. 5.7
    /// "soft surface"): 500 × 600 mm, 60 mm thick, three layers of 20 mm
    /// elements, of [`soft_cushion_foam`].
    pub fn parameter_study_cushion() -> Self {
        Seat::Cushion(Cushion {
            size: [0.5, 0.6, 0.06],
            wings: Wings::FLAT,
            element_size: 0.02,
            foam: Foam::ThesisSoft,
            stiffness_factor: 1.0,
        })
    }
}

impl Cushion {
    /// Cells of the block along x, y, z.
    pub fn cells(&self) -> [usize; 3] {
        self.size
            .map(|l| ((l / self.element_size) * (1.0 - 1e-9)).ceil().max(1.0) as usize)
    }

    /// Height of the top above the pan at lateral position `x` (m).
    pub fn top_rise(&self, x: f64) -> f64 {
        let Wings { height, width } = self.wings;
        if height == 0.0 {
            return 0.0;
        }
        let xi = ((x.abs() - (0.5 * self.size[0] - width)) / width).clamp(0.0, 1.0);
        height * xi * xi * (3.0 - 2.0 * xi)
    }

    /// The cushion's mesh with its pan top at `z = top`: the block's
    /// columns stretched to the wings' profile.
    fn mesh(&self, top: f64, kind: ElementKind) -> Mesh {
        let [width, _, thickness] = self.size;
        let bottom = top - thickness;
        let origin = Vector3::new(-width / 2.0, CUSHION_REAR_EDGE, bottom);
        let mut block = structured_box(origin, self.size, self.cells(), kind);
        for node in &mut block.nodes {
            node.z = bottom + (node.z - bottom) * (1.0 + self.top_rise(node.x) / thickness);
        }
        block
    }

    fn material(&self) -> Hyperfoam {
        let base = match self.foam {
            Foam::ThesisSoft => soft_cushion_foam(),
            Foam::SeatFoam => Hyperfoam::seat_foam_default(),
        };
        base.scaled(self.stiffness_factor)
    }
}

/// The thesis's soft linear cushion (§5.3.2: `E = 0.2 MPa`) for large
/// strains: one Ogden–Storåkers term with `α = 2`, `μ = E/2`, `ν = 0`
/// ([`CUSHION_NU`]): the same small-strain modulus, uniaxial nominal stress
/// `μ (λ − 1/λ)` (45 kPa at 20 % compression where linear gives 40 kPa),
/// stiffening instead of collapsing under the tuberosities.
pub fn soft_cushion_foam() -> Hyperfoam {
    Hyperfoam::new(vec![HyperfoamTerm {
        mu: SOFT_CUSHION_E / (2.0 * (1.0 + CUSHION_NU)),
        alpha: 2.0,
        nu: CUSHION_NU,
    }])
}

/// A seated load case.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatedCase {
    pub geometry: ButtocksGeometry,
    /// Element size of the buttocks voxel mesh (m).
    pub element_size: f64,
    /// TET4, or TET10 (the voxel mesh made quadratic; cushion likewise)
    /// against the volumetric locking of TET4 in the ν = 0.49 tissue.
    pub element_kind: ElementKind,
    /// Body mass (kg): the thesis's volunteer, 75 kg (§5.4).
    pub body_mass: f64,
    pub seat: Seat,
    /// Factor on the soft-tissue Mooney–Rivlin coefficients `A1`, `A2`
    /// (same ν): the thesis's parameter study uses 0.1 and 10 (§5.5).
    pub tissue_stiffness_factor: f64,
    /// Backward pelvis rotation about the lateral axis through the pelvis
    /// body centre (rad); the thesis compares 0° and 5° (§5.6.3, Fig. 5.12).
    pub pelvis_tilt_backward_rad: f64,
    /// Coulomb friction coefficient skin–seat (thesis Ch. 6: 0.3).
    pub friction: f64,
    /// Young's modulus of the skin (Pa; thesis §5.2.3: 0.15 MPa).
    pub skin_modulus: f64,
    /// Newton settings of the settle and of the continuations from it.
    pub solver: SolverOptions,
}

/// The solved fields: model, displacements (with the rigid-body DOFs),
/// contact state of every skin slave node, and the pressure-mat reading.
pub struct SeatedFields {
    pub model: Model,
    pub u: Vec<f64>,
    pub contact: Vec<NodeContact>,
    pub sensors: SensorMap,
}

/// Seat-pressure results at full load.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatedResult {
    /// Largest sensor reading of the thesis's pressure mat (Pa). The thesis
    /// read its model at the mat's resolution (§5.3.1: cushion elements of
    /// the sensor size, finer cushions resampled to it), so this is the value
    /// compared with its 57 kPa; it converges under mesh refinement.
    pub max_pressure: f64,
    /// Centre of that sensor `(x, y)` (m).
    pub max_pressure_at: [f64; 2],
    /// Largest nodal contact pressure (Pa), at the mesh's resolution. It
    /// keeps growing as the mesh is refined (`seatcomfort mesh-convergence`):
    /// the tissue under a tuberosity's narrow apex is loaded ever more
    /// locally.
    pub peak_nodal_pressure: f64,
    /// Where it acts (reference position, m).
    pub peak_nodal_pressure_at: Vector3<f64>,
    /// Contact force over contact area (Pa).
    pub mean_pressure: f64,
    pub contact_area: f64,
    /// Total force the seat exerts on the body (N).
    pub contact_force: Vector3<f64>,
    /// Centre of pressure on the seat, deformed `(x, y)` (m).
    pub centre_of_pressure: [f64; 2],
    /// Largest element von Mises stress of the soft tissue within 40 mm
    /// (horizontally) of a tuberosity and below its lowest point (Pa).
    pub peak_von_mises_under_tuberosities: f64,
    /// Largest and smallest anterior–posterior (y) interface shear stress on
    /// the body (Pa): positive forward (thesis Fig. 5.9); the thesis's
    /// "maximum shear" is the larger magnitude, [`Self::peak_shear_ap`].
    pub max_shear_ap: f64,
    pub min_shear_ap: f64,
    /// Seat pressure distribution (thesis Eq. 6.1) of the sensor map (%).
    pub spd_percent: f64,
    /// Largest element von Mises stress of the soft tissue within 40 mm
    /// (horizontally) of the lowest point of the sacrum/coccyx and below it
    /// (Pa); the natal cleft leaves no tissue right under the tip.
    pub peak_von_mises_near_coccyx: f64,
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
fn contact_settings(friction: f64) -> ContactSettings {
    ContactSettings {
        friction,
        ..ContactSettings::new(1e8, 5e-4)
    }
}

/// Newton settings of a settle: the solver's defaults with 30 iterations per
/// increment (the first increments bring the body into contact).
pub const SETTLE_SOLVER: SolverOptions = SolverOptions {
    max_iterations: 30,
    ..SolverOptions::DEFAULT
};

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

/// Height of the pan `z = top` at which the seat's top, `top + rise(x)`,
/// just touches the nodes of `faces` (m): the snapped skin touches `z = 0`
/// only where a node happens to lie on the shapes' lowest point.
fn touching_height(mesh: &Mesh, faces: &[super::mesh::Face], rise: impl Fn(f64) -> f64) -> f64 {
    faces
        .iter()
        .flat_map(|&f| mesh.face_nodes(f))
        .map(|n| mesh.nodes[n].z - rise(mesh.nodes[n].x))
        .fold(f64::INFINITY, f64::min)
}

impl SeatedResult {
    /// Largest AP shear magnitude (Pa).
    pub fn peak_shear_ap(&self) -> f64 {
        self.max_shear_ap.max(-self.min_shear_ap)
    }
}

impl SeatedCase {
    /// The model and its contact interface.
    pub fn build(&self) -> (Model, NodeToSurface) {
        let mut mesh = self.geometry.mesh(self.element_size);
        if self.element_kind == ElementKind::Tet10 {
            mesh = mesh.to_tet10();
        }
        let skin_faces = seat_side_skin(&mesh);
        let rise = |x| match self.seat {
            Seat::Cushion(cushion) => cushion.top_rise(x),
            Seat::RigidPlane => 0.0,
        };
        let seat_top = touching_height(&mesh, &skin_faces, rise) + INITIAL_OVERLAP;
        let mut sections = vec![
            Section {
                material: Box::new(self.tissue()),
                density: TISSUE_DENSITY,
            },
        ];
        if let Seat::Cushion(cushion) = self.seat {
            mesh.append(&cushion.mesh(seat_top, self.element_kind), "cushion/");
            sections.push(Section {
                material: Box::new(cushion.material()),
                density: 56.1, // thesis §5.3.1 soft cushion
            });
        }
        let master = match self.seat {
            Seat::RigidPlane => Master::RigidPlane {
                point: Vector3::new(0.0, 0.0, seat_top),
                normal: Vector3::z(),
                travel: Vector3::zeros(),
            },
            Seat::Cushion(_) => Master::surface(&mesh, &mesh.face_sets["cushion/z+"]),
        };
        let contact = NodeToSurface::new(&mesh, &skin_faces, master, contact_settings(self.friction));
        let skin = MembraneLayer {
            triangles: mesh.surface_triangles(&mesh.face_sets["skin"]),
            section: MembraneSection {
                thickness: SKIN_THICKNESS,
                young: self.skin_modulus,
                poisson: SKIN.1,
            },
            density: SKIN.2,
        };
        let mut model = Model::new(mesh, sections);
        model.membranes.push(skin);
        model.gravity = Vector3::new(0.0, 0.0, -GRAVITY);
        if matches!(self.seat, Seat::Cushion(_)) {
            (0..3).for_each(|i| model.prescribe("cushion/z-", i, 0.0));
        }
        self.add_bones(&mut model);
        (model, contact)
    }

    /// The thesis's reference case (§5.4): 75 kg volunteer, thesis tissue,
    /// upright pelvis.
    pub fn reference(seat: Seat, element_size: f64, element_kind: ElementKind) -> Self {
        Self {
            geometry: ButtocksGeometry::new(ButtocksParameters::default()),
            element_size,
            element_kind,
            body_mass: 75.0,
            seat,
            tissue_stiffness_factor: 1.0,
            pelvis_tilt_backward_rad: 0.0,
            friction: FRICTION,
            skin_modulus: SKIN.0,
            solver: SETTLE_SOLVER,
        }
    }

    fn tissue(&self) -> CompressibleMooneyRivlin {
        let [a1, a2, ..] = CompressibleMooneyRivlin::thesis_soft_tissue().coefficients();
        let f = self.tissue_stiffness_factor;
        CompressibleMooneyRivlin::new(f * a1, f * a2, TISSUE_NU)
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
        // Rotation about +x moves the top backwards (y anterior, z up).
        let held = [0, 1, 3, 4, 5].map(|k| {
            let value = if k == 3 {
                self.pelvis_tilt_backward_rad
            } else {
                0.0
            };
            (model.rigid_dof(0, k), value)
        });
        model.dirichlet.extend(held);
    }

    /// Solves the case and evaluates the seat pressure.
    pub fn solve(&self) -> Result<SeatedResult, SettleError> {
        self.solve_with_fields().map(|(result, _)| result)
    }

    /// Solves the case; the results and the fields behind them.
    pub fn solve_with_fields(&self) -> Result<(SeatedResult, SeatedFields), SettleError> {
        let settled = self.settle()?;
        let result = settled.result();
        let fields = settled.into_fields();
        Ok((result, fields))
    }

    /// Lets the occupant settle under gravity (load factor 1).
    pub fn settle(&self) -> Result<Settled, SettleError> {
        let (model, mut contact) = self.build();
        let mut solver = NewtonSolver::new(self.solver);
        let sol = solver
            .solve(&model, &mut [&mut contact])
            .map_err(|solve| SettleError::new(&model, solve))?;
        Ok(Settled {
            case: self.clone(),
            model,
            contact,
            solver,
            u: sol.u,
            state: LoadState::FULL,
            steps: sol.steps,
            cost: sol.cost,
        })
    }

    fn evaluate(&self, model: &Model, u: &[f64], states: &[NodeContact], sensors: &SensorMap) -> SeatedResult {
        let area = contact_area(states);
        let force = total_force(states);
        let peak = states
            .iter()
            .max_by(|a, b| a.pressure.total_cmp(&b.pressure))
            .expect("contact nodes");
        let loaded = states.iter().filter(|s| s.pressure > 0.0);
        let (min_shear_ap, max_shear_ap) = loaded.fold((0.0f64, 0.0f64), |(lo, hi), s| {
            (lo.min(s.shear.y), hi.max(s.shear.y))
        });
        SeatedResult {
            max_shear_ap,
            min_shear_ap,
            spd_percent: sensors.spd_percent(),
            peak_von_mises_near_coccyx: self.von_mises_near_coccyx(model, u),
            max_pressure: sensors.max_pressure(),
            max_pressure_at: sensors.max_pressure_at(),
            peak_nodal_pressure: peak.pressure,
            peak_nodal_pressure_at: model.mesh.nodes[peak.node],
            mean_pressure: if area > 0.0 { force.z / area } else { 0.0 },
            contact_area: area,
            contact_force: force,
            centre_of_pressure: centre_of_pressure(&model.mesh.nodes, u, states),
            peak_von_mises_under_tuberosities: self.von_mises_under_tuberosities(model, u),
            pelvis_settlement: u[model.rigid_dof(0, 2)],
            nodes: model.mesh.nodes.len(),
            elements: model.mesh.element_count(),
            load_steps: 0,
            iterations: 0,
            augmentations: 0,
        }
    }

    fn von_mises_near_coccyx(&self, model: &Model, u: &[f64]) -> f64 {
        let tip = self.geometry.coccyx_tip();
        peak_tissue_von_mises(model, u, |c| {
            (c.x - tip.x).hypot(c.y - tip.y) < 0.04 && c.z < tip.z
        })
    }

    fn von_mises_under_tuberosities(&self, model: &Model, u: &[f64]) -> f64 {
        let p = &self.geometry.parameters;
        let x_it = p.tuberosity_spacing / 2.0;
        peak_tissue_von_mises(model, u, |c| {
            (c.x.abs() - x_it).hypot(c.y) < 0.04 && c.z < p.tissue_under_tuberosities
        })
    }
}

/// Why an occupant did not settle on a seat: the solver's failure and,
/// where it carried part of the weights, what the occupant reached there,
/// so that a seat too soft or too thin for the occupant shows as such.
#[derive(Clone, Debug, PartialEq)]
pub struct SettleError {
    pub solve: SolveError,
    pub reached: Option<PartlySettled>,
}

/// The last equilibrium of a settle that failed on the way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PartlySettled {
    /// Fraction of the weights carried.
    pub load_fraction: f64,
    /// Vertical displacement of the pelvis (m, negative down).
    pub pelvis_settlement: f64,
    /// Least height of the cushion's top above its support, as a fraction of
    /// the unloaded height there (`None` on the rigid plane).
    pub cushion_height_left: Option<f64>,
}

impl SettleError {
    fn new(model: &Model, solve: SolveError) -> Self {
        let reached = match &solve {
            SolveError::StepTooSmall { lambda, equilibrium, .. } if *lambda > 0.0 => {
                Some(PartlySettled {
                    load_fraction: *lambda,
                    pelvis_settlement: equilibrium[model.rigid_dof(0, 2)],
                    cushion_height_left: cushion_height_left(model, equilibrium),
                })
            }
            _ => None,
        };
        Self { solve, reached }
    }
}

impl From<SolveError> for SettleError {
    fn from(solve: SolveError) -> Self {
        Self { solve, reached: None }
    }
}

impl std::fmt::Display for SettleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.solve)?;
        let Some(reached) = self.reached else { return Ok(()) };
        write!(
            f,
            "; at {:.1} % of the weights the pelvis had sunk {:.1} mm",
            100.0 * reached.load_fraction,
            -1e3 * reached.pelvis_settlement
        )?;
        match reached.cushion_height_left {
            Some(left) => write!(
                f,
                " and the cushion was compressed to {:.0} % of its thickness at its deepest",
                100.0 * left
            ),
            None => Ok(()),
        }
    }
}

impl std::error::Error for SettleError {}

/// Least current height of the cushion's top above its support (the
/// bottom, held in place) as a fraction of the unloaded height there;
/// `None` without a cushion.
fn cushion_height_left(model: &Model, u: &[f64]) -> Option<f64> {
    let mesh = &model.mesh;
    let support = mesh.node_sets.get("cushion/z-")?;
    let bottom = support.iter().map(|&n| mesh.nodes[n].z).fold(f64::INFINITY, f64::min);
    let top = mesh.face_sets.get("cushion/z+")?;
    top.iter()
        .flat_map(|&face| mesh.face_nodes(face))
        .map(|n| {
            let height = mesh.nodes[n].z - bottom;
            (height + u[3 * n + 2]) / height
        })
        .min_by(f64::total_cmp)
}

/// An equilibrium of a [`SeatedCase`] that can be moved on: the load factor
/// raised or lowered (the seat frame accelerating vertically), the pelvis
/// tilted, starting from the contact history of the states before.
pub struct Settled {
    case: SeatedCase,
    model: Model,
    contact: NodeToSurface,
    solver: NewtonSolver,
    u: Vec<f64>,
    state: LoadState,
    /// Converged increments since the unloaded start.
    pub steps: Vec<StepReport>,
    /// What those solves cost.
    pub cost: SolveCost,
}

impl Settled {
    /// Load factor on the weights (1 = settled under gravity).
    pub fn load_factor(&self) -> f64 {
        self.state.loads
    }

    /// Moves to load factor `loads` (weights × `loads`, as when the seat
    /// frame accelerates upwards at `(loads − 1) g`). On failure the state
    /// is unchanged.
    pub fn load_to(&mut self, loads: f64) -> Result<(), SolveError> {
        let to = LoadState { loads, ..self.state };
        self.continue_to(self.state, to)
    }

    /// Moves the backward pelvis tilt to `tilt` (rad) at the current load.
    /// On failure the state is unchanged.
    pub fn tilt_to(&mut self, tilt: f64) -> Result<(), SolveError> {
        let dof = self.model.rigid_dof(0, 3);
        let entry = self
            .model
            .dirichlet
            .iter()
            .position(|&(d, _)| d == dof)
            .expect("the pelvis tilt is prescribed");
        // Every other prescribed value of the seated model is zero, so the
        // prescribed factor scales the tilt alone: value × factor is the
        // tilt, and a path of the factor at a suitable value turns the
        // pelvis from `now` to `tilt`.
        let now = self.u[dof];
        let before = self.model.dirichlet[entry].1;
        let (value, from, to) = match (now == 0.0, tilt == 0.0) {
            (_, false) => (tilt, now / tilt, 1.0),
            (false, true) => (now, 1.0, 0.0),
            (true, true) => return Ok(()),
        };
        self.model.dirichlet[entry].1 = value;
        let at = |prescribed| LoadState { prescribed, ..self.state };
        let result = self.continue_to(at(from), at(to));
        if result.is_err() {
            self.model.dirichlet[entry].1 = before;
        } else {
            self.case.pelvis_tilt_backward_rad = tilt;
        }
        result
    }

    /// The state to come back to with [`Self::restore`].
    pub fn save(&self) -> SavedState {
        SavedState {
            u: self.u.clone(),
            contact: self.contact.clone(),
            state: self.state,
            dirichlet: self.model.dirichlet.clone(),
            tilt: self.case.pelvis_tilt_backward_rad,
        }
    }

    pub fn restore(&mut self, saved: &SavedState) {
        self.u.clone_from(&saved.u);
        self.contact = saved.contact.clone();
        self.state = saved.state;
        self.model.dirichlet.clone_from(&saved.dirichlet);
        self.case.pelvis_tilt_backward_rad = saved.tilt;
    }

    fn continue_to(&mut self, from: LoadState, to: LoadState) -> Result<(), SolveError> {
        let mut contact = self.contact.clone();
        let sol = self
            .solver
            .continue_from(&self.model, &mut [&mut contact], &self.u, from, to)?;
        self.contact = contact;
        self.u = sol.u;
        self.state = to;
        self.steps.extend(sol.steps);
        self.cost = self.cost.plus(sol.cost);
        Ok(())
    }

    fn states(&self) -> Vec<NodeContact> {
        self.contact.results(&self.model.mesh.nodes, &self.u, self.state.prescribed)
    }

    /// The seat-pressure results at the current state.
    pub fn result(&self) -> SeatedResult {
        self.result_with_mat().0
    }

    /// The results and the pressure-mat reading they were found from.
    pub fn result_with_mat(&self) -> (SeatedResult, SensorMap) {
        let states = self.states();
        let sensors = self.mat(&states);
        let mut result = self.case.evaluate(&self.model, &self.u, &states, &sensors);
        result.load_steps = self.steps.len();
        result.iterations = self.steps.iter().map(|s| s.iterations).sum();
        result.augmentations = self.steps.iter().map(|s| s.augmentations).sum();
        (result, sensors)
    }

    fn mat(&self, states: &[NodeContact]) -> SensorMap {
        let mesh = &self.model.mesh;
        let skin = mesh.surface_triangles(&seat_side_skin(mesh));
        SensorMap::thesis_mat(&mesh.nodes, &skin, &self.u, states)
    }

    pub fn into_fields(self) -> SeatedFields {
        let contact = self.states();
        SeatedFields {
            sensors: self.mat(&contact),
            model: self.model,
            u: self.u,
            contact,
        }
    }
}

/// An equilibrium saved by [`Settled::save`].
pub struct SavedState {
    u: Vec<f64>,
    contact: NodeToSurface,
    state: LoadState,
    dirichlet: Vec<(usize, f64)>,
    tilt: f64,
}

/// Force-weighted mean of the deformed contact-node positions `(x, y)` (m);
/// zero without contact.
fn centre_of_pressure(x0: &[Vector3<f64>], u: &[f64], states: &[NodeContact]) -> [f64; 2] {
    let (mut moment, mut force) = ([0.0; 2], 0.0);
    for c in states.iter().filter(|c| c.pressure > 0.0) {
        let f = c.pressure * c.area;
        let x = x0[c.node] + Vector3::from_column_slice(&u[3 * c.node..3 * c.node + 3]);
        moment[0] += f * x.x;
        moment[1] += f * x.y;
        force += f;
    }
    if force > 0.0 {
        moment.map(|m| m / force)
    } else {
        [0.0; 2]
    }
}

/// Largest von Mises stress (Pa) over the soft-tissue elements whose
/// reference corner centroid satisfies `select`.
fn peak_tissue_von_mises(model: &Model, u: &[f64], select: impl Fn(&Vector3<f64>) -> bool) -> f64 {
    let mesh = &model.mesh;
    (0..mesh.element_count())
        .filter(|&e| mesh.regions[e] == TISSUE_REGION && select(&corner_centroid(mesh, e)))
        .map(|e| element_von_mises(model, u, e))
        .fold(0.0, f64::max)
}

fn corner_centroid(mesh: &Mesh, e: usize) -> Vector3<f64> {
    mesh.element(e)[..4]
        .iter()
        .map(|&n| mesh.nodes[n])
        .sum::<Vector3<f64>>()
        / 4.0
}

/// Von Mises stress (Pa) of element `e` in its section's material (largest
/// Gauss point of a TET10; 0 for an inverted element).
pub fn element_von_mises(model: &Model, u: &[f64], e: usize) -> f64 {
    let mesh = &model.mesh;
    let material = model.sections[mesh.regions[e]].material.as_ref();
    let node_u = |n: usize| Vector3::from_column_slice(&u[3 * n..3 * n + 3]);
    let conn = mesh.element(e);
    let stresses = match mesh.kind {
        ElementKind::Tet4 => {
            let c: [usize; 4] = conn.try_into().expect("TET4");
            tet4_cauchy_stress(&c.map(|n| mesh.nodes[n]), &c.map(node_u), material)
                .map(|s| s.to_vec())
        }
        ElementKind::Tet10 => {
            let c: [usize; 10] = conn.try_into().expect("TET10");
            tet10_cauchy_stress(&c.map(|n| mesh.nodes[n]), &c.map(node_u), material)
                .map(|s| s.to_vec())
        }
    };
    stresses.iter().flatten().map(von_mises).fold(0.0, f64::max)
}

fn von_mises(s: &nalgebra::Matrix3<f64>) -> f64 {
    let dev = s - nalgebra::Matrix3::identity() * (s.trace() / 3.0);
    (1.5 * dev.component_mul(&dev).sum()).sqrt()
}
