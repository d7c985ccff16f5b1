//! `ButtocksPressure`: the finite-element buttocks on a cushion
//! (`crate::pressure::seated`) as a co-simulation unit. Initialization
//! settles the occupant and samples its response to the seat frame's
//! vertical acceleration and to a pelvis tilt change
//! (`crate::pressure::seated::response`); a step reads the sampled response
//! at the current inputs.

use super::table::{enumeration, output, parameter};
use crate::fmi2::model::{
    Access, Causality, DefaultExperiment, EnumerationType, FmuModel, InputRates, ModelError, ModelInfo, Variability, Variable,
};
use crate::pressure::buttocks::{ButtocksGeometry, ButtocksParameters};
use crate::pressure::mesh::ElementKind;
use crate::pressure::seated::response::{PressureOutputs, ResponseRange, SeatResponse};
use crate::pressure::seated::{Cushion, Foam, Seat, SeatedCase, Wings, SETTLE_SOLVER};
use crate::pressure::solver::SolverOptions;
use std::path::Path;
use std::sync::{Arc, OnceLock};

const SENSORS: usize = 16;
const VR_ACC_Z: u32 = 100;
const VR_TILT: u32 = 101;
/// Value reference of `pressure.map[1,1]`; row r, column c (1-based) at
/// `VR_MAP + 16 (r − 1) + (c − 1)`.
const VR_MAP: u32 = 1000;
/// Largest `input.acc_z_range` (m/s²): 0.82 g, short of the lift-off the
/// quasi-static load factor `1 + a/g` would reach at −1 g.
pub const MAX_ACC_Z_RANGE: f64 = 8.0;

#[derive(Clone, Debug)]
pub struct ButtocksPressure {
    cushion_material: i32,
    cushion_m: [f64; 3],
    /// Wing height and width.
    wings_m: [f64; 2],
    cushion_stiffness_factor: f64,
    friction: f64,
    tissue_stiffness_factor: f64,
    skin_modulus_pa: f64,
    occupant_mass_kg: f64,
    anthropometry_m: [f64; 4],
    pelvis_tilt_rad: f64,
    element_size_m: f64,
    cushion_element_size_m: f64,
    acc_z_range_m_per_s2: f64,
    acc_z_samples: i32,
    tilt_range_rad: f64,
    solver_force_tolerance: f64,
    solver_displacement_tolerance: f64,
    solver_max_iterations: i32,
    seat_acc_z: f64,
    tilt_change_rad: f64,
    /// Sampled at initialization (shared by copies of the instance state).
    response: Option<Arc<SeatResponse>>,
    outputs: PressureOutputs,
}

/// Start values of the four anthropometric parameters: the geometry's
/// defaults ([`ButtocksParameters::DEFAULT`]), in parameter order.
const ANTHROPOMETRY: [f64; 4] = {
    let p = ButtocksParameters::DEFAULT;
    [p.tuberosity_spacing, p.hip_breadth, p.thigh_thickness, p.tissue_under_tuberosities]
};

const MATERIAL_RIGID: i32 = 1;
const MATERIAL_THESIS_SOFT: i32 = 2;
/// `seat.cushion.material` of the flexible PU seat foam.
pub const MATERIAL_SEAT_FOAM: i32 = 3;

static CUSHION_MATERIAL: EnumerationType = EnumerationType {
    name: "CushionMaterial",
    description: "What the occupant sits on",
    items: &[
        (MATERIAL_RIGID, "rigid", "Rigid flat surface (the thesis's E = 2 GPa cushion)"),
        (MATERIAL_THESIS_SOFT, "thesis_soft", "Flat foam block, the thesis's soft cushion E = 0.2 MPa (one-term Ogden-Storakers, alpha = 2)"),
        (MATERIAL_SEAT_FOAM, "seat_foam", "Flat foam block of a flexible PU seat foam with a buckling plateau (one-term Ogden-Storakers, alpha = 20)"),
    ],
};

macro_rules! int_parameter {
    ($vr:expr, $name:expr, [$min:expr, $max:expr], $start:expr, $field:ident, $description:expr, $source:expr) => {
        Variable {
            name: $name,
            value_reference: $vr,
            description: $description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            access: Access::Integer { get: |m| m.$field, set: Some(|m, v| m.$field = v), min: Some($min), max: Some($max), start: Some($start) },
            source: $source,
            depends_on: None,
        }
    };
}

/// Getter of map cell `I` (row-major from the posterior-left corner).
fn map_cell<const I: usize>(m: &ButtocksPressure) -> f64 {
    m.outputs.map[I]
}

macro_rules! map_row {
    ($r:literal) => {
        [
            map_cell::<{ $r * 16 }>, map_cell::<{ $r * 16 + 1 }>, map_cell::<{ $r * 16 + 2 }>, map_cell::<{ $r * 16 + 3 }>,
            map_cell::<{ $r * 16 + 4 }>, map_cell::<{ $r * 16 + 5 }>, map_cell::<{ $r * 16 + 6 }>, map_cell::<{ $r * 16 + 7 }>,
            map_cell::<{ $r * 16 + 8 }>, map_cell::<{ $r * 16 + 9 }>, map_cell::<{ $r * 16 + 10 }>, map_cell::<{ $r * 16 + 11 }>,
            map_cell::<{ $r * 16 + 12 }>, map_cell::<{ $r * 16 + 13 }>, map_cell::<{ $r * 16 + 14 }>, map_cell::<{ $r * 16 + 15 }>,
        ]
    };
}

type Getter = fn(&ButtocksPressure) -> f64;
const MAP_GETTERS: [[Getter; SENSORS]; SENSORS] = [
    map_row!(0), map_row!(1), map_row!(2), map_row!(3), map_row!(4), map_row!(5), map_row!(6), map_row!(7),
    map_row!(8), map_row!(9), map_row!(10), map_row!(11), map_row!(12), map_row!(13), map_row!(14), map_row!(15),
];

fn fixed_variables() -> Vec<Variable<ButtocksPressure>> {
    vec![
        enumeration!(1, "seat.cushion.material", CUSHION_MATERIAL, MATERIAL_THESIS_SOFT, cushion_material,
            "Cushion under the occupant", "thesis 5.3.2 (rigid and soft cushions); seat foam: Hyperfoam::seat_foam_default"),
        parameter!(2, "seat.cushion.width", Fixed, "m", [0.3, 0.8], 0.48, cushion_m[0],
            "Cushion width (lateral)", "thesis 6.3 reference seat (480 mm)"),
        parameter!(3, "seat.cushion.depth", Fixed, "m", [0.3, 0.8], 0.55, cushion_m[1],
            "Cushion depth (fore-aft) from its rear edge 240 mm behind the ischial tuberosities", "thesis 6.3 reference seat (550 mm)"),
        parameter!(4, "seat.cushion.thickness", Fixed, "m", [0.02, 0.2], 0.06, cushion_m[2],
            "Cushion thickness (bottom held on a rigid support)", "thesis 6.3 reference seat (60 mm)"),
        parameter!(23, "seat.cushion.wing_height", Fixed, "m", [0.0, 0.1], 0.0, wings_m[0],
            "Rise of the cushion's side wings above the pan, at the cushion's sides (0: flat; not for the rigid surface)",
            "thesis 2.2 and 6.3 (cushion wings)"),
        parameter!(24, "seat.cushion.wing_width", Fixed, "m", [0.0, 0.2], 0.0, wings_m[1],
            "Lateral extent of each wing, over which the top rises smoothly from the pan; under half the cushion width",
            "thesis 2.2 and 6.3 (cushion wings)"),
        parameter!(5, "seat.cushion.stiffness_factor", Fixed, "1", [0.1, 10.0], 1.0, cushion_stiffness_factor,
            "Factor on the foam's moduli", "thesis 6.3 (x2 and x0.5, Table 6.3)"),
        parameter!(6, "seat.friction", Fixed, "1", [0.0, 1.0], 0.3, friction,
            "Coulomb friction coefficient between skin and seat", "thesis 6.3 reference seat (0.3)"),
        parameter!(7, "occupant.tissue.stiffness_factor", Fixed, "1", [0.05, 20.0], 1.0, tissue_stiffness_factor,
            "Factor on the soft tissue's Mooney-Rivlin coefficients A1 = 1.65 kPa, A2 = 3.35 kPa (nu = 0.49 kept)", "thesis 5.2.3; x0.1 and x10 in 5.5"),
        parameter!(8, "occupant.skin.modulus", Fixed, "Pa", [1.0e4, 1.0e7], 0.15e6, skin_modulus_pa,
            "Young's modulus of the skin membrane (2 mm, nu = 0.46)", "thesis 5.2.3"),
        parameter!(9, "occupant.mass", Fixed, "kg", [40.0, 150.0], 75.0, occupant_mass_kg,
            "Body mass; 67.8 % of it loads the pelvis, 6.1 % each knee", "thesis 5.4 volunteer; fractions Winter (2009) Table 4.1"),
        parameter!(10, "occupant.tuberosity_spacing", Fixed, "m", [0.08, 0.16], ANTHROPOMETRY[0], anthropometry_m[0],
            "Distance between the ischial tuberosity centres", "seated-pressure and pelvimetry studies, 100-130 mm"),
        parameter!(11, "occupant.hip_breadth", Fixed, "m", [0.28, 0.48], ANTHROPOMETRY[1], anthropometry_m[1],
            "Seated hip breadth", "Pheasant, Bodyspace (1996) Table 10.1, 50th percentile male"),
        parameter!(12, "occupant.thigh_thickness", Fixed, "m", [0.11, 0.22], ANTHROPOMETRY[2], anthropometry_m[2],
            "Thigh thickness (thigh clearance)", "Pheasant (1996), 50th percentile male"),
        parameter!(13, "occupant.tissue_under_tuberosities", Fixed, "m", [0.015, 0.06], ANTHROPOMETRY[3], anthropometry_m[3],
            "Unloaded soft tissue between the ischial tuberosities and the skin", "PIPER adult comfort model (Liu et al. 2023), 38.8 mm before loading"),
        parameter!(14, "occupant.pelvis.tilt", Fixed, "rad", [-0.2, 0.2], 0.0, pelvis_tilt_rad,
            "Settled backward pelvis rotation (backward positive)", "thesis 5.6.3 (0 and 5 deg)"),
        parameter!(15, "mesh.element_size", Fixed, "m", [0.01, 0.05], 0.025, element_size_m,
            "Element size of the buttocks mesh (TET4); initialization time grows steeply below 25 mm", "thesis 5.2 uses 10 mm; 25 mm default for a 1-minute initialization"),
        parameter!(16, "mesh.cushion_element_size", Fixed, "m", [0.01, 0.05], 0.02, cushion_element_size_m,
            "Largest cell edge of the cushion mesh", "thesis 5.3.2 (20 mm)"),
        parameter!(17, "input.acc_z_range", Fixed, "m/s2", [0.0, MAX_ACC_Z_RANGE], 4.0, acc_z_range_m_per_s2,
            "Largest seat acceleration magnitude the response is sampled for; seat.acc_z must stay within it", "thesis 3.2 shaker signal, 0.4 g peak"),
        int_parameter!(18, "input.acc_z_samples", [1, 10], 1, acc_z_samples,
            "Sampled accelerations on each side of rest (linear interpolation between them)", "interpolation error measured by `seatcomfort pressure-response`"),
        parameter!(19, "input.tilt_range", Fixed, "rad", [0.0, 0.1], 0.035, tilt_range_rad,
            "Largest pelvis.tilt_change the response is sampled for (0: the tilt input must stay 0)", "2 deg; thesis 5.6.3 compares 0 and 5 deg"),
        parameter!(20, "solver.force_tolerance", Fixed, "1", [1.0e-12, 1.0e-4], SETTLE_SOLVER.force_tolerance, solver_force_tolerance,
            "Newton convergence: out-of-balance force below this fraction of the largest force (internal or applied)", "numerical"),
        parameter!(21, "solver.displacement_tolerance", Fixed, "1", [1.0e-12, 1.0e-4], SETTLE_SOLVER.displacement_tolerance, solver_displacement_tolerance,
            "Newton convergence: last correction below this fraction of the load increment's displacement", "numerical"),
        int_parameter!(22, "solver.max_iterations", [5, 200], SETTLE_SOLVER.max_iterations as i32, solver_max_iterations,
            "Newton iterations per load increment before the increment is halved and tried again", "numerical"),
        Variable {
            name: "seat.acc_z",
            value_reference: VR_ACC_Z,
            description: "Vertical acceleration of the seat frame (up positive); the weights act as under g + seat.acc_z",
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            access: Access::Real { get: |m| m.seat_acc_z, set: Some(|m, v| m.seat_acc_z = v), unit: "m/s2", display_unit: None, min: Some(-8.0), max: Some(8.0), start: Some(0.0) },
            source: "",
            depends_on: None,
        },
        Variable {
            name: "pelvis.tilt_change",
            value_reference: VR_TILT,
            description: "Backward pelvis rotation added to occupant.pelvis.tilt (backward positive)",
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            access: Access::Real { get: |m| m.tilt_change_rad, set: Some(|m, v| m.tilt_change_rad = v), unit: "rad", display_unit: None, min: Some(-0.1), max: Some(0.1), start: Some(0.0) },
            source: "",
            depends_on: None,
        },
        output!(200, "pressure.max", "Pa", |m| m.outputs.max_pressure, depends None,
            "Largest sensor pressure of the 16 x 16 mat (26.875 mm sensors), the resolution the thesis compared"),
        output!(201, "pressure.mean", "Pa", |m| m.outputs.mean_pressure, depends None, "Seat force over contact area"),
        output!(202, "contact.area", "m2", |m| m.outputs.contact_area, depends None, "Skin area in contact with the seat"),
        output!(203, "pressure.spd", "1", |m| m.outputs.spd_percent / 100.0, depends None,
            "Seat pressure distribution SPD of the 16 x 16 mat (thesis Eq. 6.1; display in %)"),
        output!(204, "shear.max", "Pa", |m| m.outputs.max_shear, depends None, "Largest forward (anterior) interface shear stress on the skin"),
        output!(205, "shear.min", "Pa", |m| m.outputs.min_shear, depends None, "Largest backward interface shear stress on the skin (negative)"),
        output!(206, "tissue.von_mises.tuberosities", "Pa", |m| m.outputs.von_mises_under_tuberosities, depends None,
            "Peak von Mises stress of the soft tissue under the ischial tuberosities"),
        output!(207, "tissue.von_mises.coccyx", "Pa", |m| m.outputs.von_mises_near_coccyx, depends None,
            "Peak von Mises stress of the soft tissue near the coccyx"),
        output!(208, "seat.force_z", "N", |m| m.outputs.seat_force, depends None, "Vertical force of the seat on the occupant (up positive)"),
        output!(209, "pressure.centre_x", "m", |m| m.outputs.centre_of_pressure[0], depends None, "Centre of pressure, lateral (x, left negative)"),
        output!(210, "pressure.centre_y", "m", |m| m.outputs.centre_of_pressure[1], depends None,
            "Centre of pressure, fore-aft (y forward) from the ischial tuberosities"),
        output!(211, "pressure.peak_nodal", "Pa", |m| m.outputs.peak_nodal_pressure, depends None,
            "Largest nodal contact pressure on the skin (mesh resolution: grows as the mesh is refined)"),
    ]
}

/// The 256 sensor outputs `pressure.map[r,c]`, rows from the back.
fn map_variables() -> impl Iterator<Item = Variable<ButtocksPressure>> {
    (0..SENSORS * SENSORS).map(|i| {
        let (row, column) = (i / SENSORS, i % SENSORS);
        let name: &'static str = Box::leak(format!("pressure.map[{},{}]", row + 1, column + 1).into_boxed_str());
        let description: &'static str = Box::leak(
            format!(
                "Pressure-mat sensor row {} (from the back), column {} (from the left): 26.875 mm square, 140 mm behind the tuberosities at row 1",
                row + 1,
                column + 1
            )
            .into_boxed_str(),
        );
        Variable {
            name,
            description,
            ..output!(VR_MAP + i as u32, "", "Pa", MAP_GETTERS[row][column], depends None, "")
        }
    })
}

static INFO: ModelInfo = ModelInfo {
    model_identifier: "ButtocksPressure",
    model_name: "ButtocksPressure",
    guid: "{5b0c7a3e-2f41-4d8a-9c6e-7e1f0a9d4b52}",
    description: "Finite-element buttocks (rigid bones, Mooney-Rivlin soft tissue, skin) on a foam cushion: seat pressure, \
        contact area, interface shear, internal stress and the 16 x 16 pressure map, following the seat frame's vertical \
        acceleration and the pelvis tilt",
    version: env!("CARGO_PKG_VERSION"),
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 1.0e-2 },
    documentation_html: include_str!("buttocks_pressure.html"),
};

impl ButtocksPressure {
    /// Parameters apply at initialization.
    fn sync(&mut self) {}

    fn case(&self) -> SeatedCase {
        let [tuberosity_spacing, hip_breadth, thigh_thickness, tissue_under_tuberosities] = self.anthropometry_m;
        let parameters = ButtocksParameters {
            tuberosity_spacing,
            hip_breadth,
            thigh_thickness,
            tissue_under_tuberosities,
            ..ButtocksParameters::default()
        };
        let foam = match self.cushion_material {
            MATERIAL_SEAT_FOAM => Some(Foam::SeatFoam),
            MATERIAL_THESIS_SOFT => Some(Foam::ThesisSoft),
            _ => None,
        };
        let seat = foam.map_or(Seat::RigidPlane, |foam| {
            Seat::Cushion(Cushion {
                size: self.cushion_m,
                wings: Wings { height: self.wings_m[0], width: self.wings_m[1] },
                element_size: self.cushion_element_size_m,
                foam,
                stiffness_factor: self.cushion_stiffness_factor,
            })
        });
        SeatedCase {
            geometry: ButtocksGeometry::new(parameters),
            body_mass: self.occupant_mass_kg,
            tissue_stiffness_factor: self.tissue_stiffness_factor,
            pelvis_tilt_backward_rad: self.pelvis_tilt_rad,
            friction: self.friction,
            skin_modulus: self.skin_modulus_pa,
            solver: SolverOptions {
                force_tolerance: self.solver_force_tolerance,
                displacement_tolerance: self.solver_displacement_tolerance,
                max_iterations: self.solver_max_iterations as usize,
                ..SETTLE_SOLVER
            },
            ..SeatedCase::reference(seat, self.element_size_m, ElementKind::Tet4)
        }
    }

    fn range(&self) -> ResponseRange {
        ResponseRange {
            acc_z: self.acc_z_range_m_per_s2,
            samples_per_side: self.acc_z_samples as usize,
            tilt: self.tilt_range_rad,
        }
    }

    fn check_wings(&self) -> Result<(), String> {
        let ([height, width], cushion_width) = (self.wings_m, self.cushion_m[0]);
        if height > 0.0 && !(width > 0.0 && 2.0 * width < cushion_width) {
            return Err(format!(
                "seat.cushion.wing_width = {width} m must be positive and leave a pan between the wings \
                 (under half of seat.cushion.width = {cushion_width} m) when seat.cushion.wing_height = {height} m"
            ));
        }
        Ok(())
    }

    fn check_inputs(&self, acc_z: f64, tilt_change: f64) -> Result<(), String> {
        if acc_z.abs() > self.acc_z_range_m_per_s2 + 1e-12 {
            return Err(format!(
                "seat.acc_z = {acc_z} m/s2 is outside the sampled range +-{} m/s2 (raise input.acc_z_range)",
                self.acc_z_range_m_per_s2
            ));
        }
        if tilt_change.abs() > self.tilt_range_rad + 1e-12 {
            return Err(format!(
                "pelvis.tilt_change = {tilt_change} rad is outside the sampled range +-{} rad (raise input.tilt_range)",
                self.tilt_range_rad
            ));
        }
        Ok(())
    }
}

impl FmuModel for ButtocksPressure {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Vec<Variable<ButtocksPressure>>> = OnceLock::new();
        TABLE.get_or_init(|| fixed_variables().into_iter().chain(map_variables()).collect())
    }

    fn new(_resources: Option<&Path>) -> Result<Self, String> {
        Ok(ButtocksPressure {
            cushion_material: MATERIAL_THESIS_SOFT,
            cushion_m: [0.48, 0.55, 0.06],
            wings_m: [0.0, 0.0],
            cushion_stiffness_factor: 1.0,
            friction: 0.3,
            tissue_stiffness_factor: 1.0,
            skin_modulus_pa: 0.15e6,
            occupant_mass_kg: 75.0,
            anthropometry_m: ANTHROPOMETRY,
            pelvis_tilt_rad: 0.0,
            element_size_m: 0.025,
            cushion_element_size_m: 0.02,
            acc_z_range_m_per_s2: 4.0,
            acc_z_samples: 1,
            tilt_range_rad: 0.035,
            solver_force_tolerance: SETTLE_SOLVER.force_tolerance,
            solver_displacement_tolerance: SETTLE_SOLVER.displacement_tolerance,
            solver_max_iterations: SETTLE_SOLVER.max_iterations as i32,
            seat_acc_z: 0.0,
            tilt_change_rad: 0.0,
            response: None,
            outputs: PressureOutputs::of_zero(SENSORS * SENSORS),
        })
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), ModelError> {
        self.check_inputs(self.seat_acc_z, self.tilt_change_rad).map_err(ModelError::Error)?;
        self.check_wings().map_err(ModelError::Error)?;
        let response = SeatResponse::build(&self.case(), self.range())
            .map_err(|e| ModelError::Error(format!("the occupant does not settle on this seat: {e}")))?;
        self.response = Some(Arc::new(response));
        self.update_outputs();
        Ok(())
    }

    /// The outputs follow the inputs algebraically: one step per communication step.
    fn max_internal_step(&self) -> f64 {
        f64::MAX
    }

    /// Refuses a step whose inputs leave the sampled range by its end (an
    /// input slope from fmi2SetRealInputDerivatives).
    fn step(&mut self, h: f64, rates: &InputRates) -> Result<(), ModelError> {
        let at_end = |value: f64, vr| value + rates.rate(vr) * h;
        self.check_inputs(at_end(self.seat_acc_z, VR_ACC_Z), at_end(self.tilt_change_rad, VR_TILT))
            .map_err(|e| ModelError::Discard(format!("by the end of the step {e}")))
    }

    fn check_real(&self, value_reference: u32, value: f64) -> Result<(), String> {
        match value_reference {
            VR_ACC_Z => self.check_inputs(value, 0.0),
            VR_TILT => self.check_inputs(0.0, value),
            _ => Ok(()),
        }
    }

    fn update_outputs(&mut self) {
        if let Some(response) = &self.response {
            self.outputs = response.at(self.seat_acc_z, self.pelvis_tilt_rad + self.tilt_change_rad);
        }
    }

    fn save_state(&self, out: &mut Vec<f64>) {
        match &self.response {
            Some(response) => {
                out.push(1.0);
                response.save(out);
            }
            None => out.push(0.0),
        }
    }

    fn load_state(&mut self, input: &mut std::slice::Iter<f64>) -> Result<(), String> {
        self.response = match input.next() {
            Some(&0.0) => None,
            Some(&1.0) => Some(Arc::new(SeatResponse::load(input)?)),
            _ => return Err("ButtocksPressure state must say whether the response is sampled (0 or 1)".into()),
        };
        self.update_outputs();
        Ok(())
    }
}
