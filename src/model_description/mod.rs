//! modelDescription.xml, generated from a model's variable table with serde and
//! quick-xml, so that the XML, the value-reference dispatch and the range checks
//! cannot disagree.

pub mod units;

use crate::fmi2::log::CATEGORIES;
use crate::fmi2::model::{Access, Causality, FmuModel, Initial, Variability, Variable};
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@guid")]
    guid: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "TypeDefinitions", skip_serializing_if = "TypeDefinitions::is_empty")]
    type_definitions: TypeDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<UnitXml>,
}

#[derive(Serialize)]
struct UnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit", skip_serializing_if = "Option::is_none")]
    base_unit: Option<BaseUnit>,
    #[serde(rename = "DisplayUnit")]
    display_units: Vec<DisplayUnit>,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
}

fn is_zero(v: &i32) -> bool {
    *v == 0
}

#[derive(Serialize)]
struct DisplayUnit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: f64,
}

#[derive(Serialize)]
struct TypeDefinitions {
    #[serde(rename = "SimpleType")]
    types: Vec<SimpleType>,
}

impl TypeDefinitions {
    fn is_empty(&self) -> bool {
        self.types.is_empty()
    }
}

#[derive(Serialize)]
struct SimpleType {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "Enumeration")]
    enumeration: EnumerationXml,
}

#[derive(Serialize)]
struct EnumerationXml {
    #[serde(rename = "Item")]
    items: Vec<Item>,
}

#[derive(Serialize)]
struct Item {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@value")]
    value: i32,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stopTime")]
    stop_time: f64,
    #[serde(rename = "@stepSize")]
    step_size: f64,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<RealXml>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<IntegerXml>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<BooleanXml>,
    #[serde(rename = "Enumeration", skip_serializing_if = "Option::is_none")]
    enumeration: Option<EnumerationRef>,
}

#[derive(Serialize)]
struct RealXml {
    #[serde(rename = "@unit")]
    unit: &'static str,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<f64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<f64>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<f64>,
}

#[derive(Serialize)]
struct IntegerXml {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize)]
struct BooleanXml {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<bool>,
}

#[derive(Serialize)]
struct EnumerationRef {
    #[serde(rename = "@declaredType")]
    declared_type: &'static str,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

pub fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

pub fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn scalar_variable<M>(v: &Variable<M>) -> ScalarVariable {
    let mut sv = ScalarVariable {
        name: v.name,
        value_reference: v.value_reference,
        description: v.description,
        causality: causality_name(v.causality),
        variability: variability_name(v.variability),
        initial: v.initial.map(initial_name),
        real: None,
        integer: None,
        boolean: None,
        enumeration: None,
    };
    match &v.access {
        Access::Real { unit, display_unit, min, max, start, .. } => {
            sv.real = Some(RealXml { unit, display_unit: *display_unit, min: *min, max: *max, start: *start })
        }
        Access::Integer { min, max, start, .. } => sv.integer = Some(IntegerXml { min: *min, max: *max, start: *start }),
        Access::Boolean { start, .. } => sv.boolean = Some(BooleanXml { start: *start }),
        Access::Enumeration { declared_type, start, .. } => {
            sv.enumeration = Some(EnumerationRef { declared_type: declared_type.name, start: *start })
        }
    }
    sv
}

fn unit_definitions<M>(vars: &[Variable<M>]) -> UnitDefinitions {
    let used: Vec<&str> = vars
        .iter()
        .filter_map(|v| match &v.access {
            Access::Real { unit, .. } => Some(*unit),
            _ => None,
        })
        .collect();
    let units = units::UNITS
        .iter()
        .filter(|u| used.contains(&u.name))
        .map(|u| UnitXml {
            name: u.name,
            base_unit: u.has_base_unit.then_some(BaseUnit { kg: u.kg, m: u.m, s: u.s, rad: u.rad }),
            display_units: u.display.iter().map(|(name, factor)| DisplayUnit { name, factor: *factor }).collect(),
        })
        .collect();
    UnitDefinitions { units }
}

fn type_definitions<M>(vars: &[Variable<M>]) -> TypeDefinitions {
    let mut types: Vec<SimpleType> = Vec::new();
    for v in vars {
        if let Access::Enumeration { declared_type: t, .. } = &v.access {
            if types.iter().all(|s| s.name != t.name) {
                let items = t.items.iter().map(|(value, name, description)| Item { name, value: *value, description }).collect();
                types.push(SimpleType { name: t.name, description: t.description, enumeration: EnumerationXml { items } });
            }
        }
    }
    TypeDefinitions { types }
}

/// 1-based indices into ModelVariables of the variables the standard lists in
/// `<ModelStructure>`: outputs (with their input dependencies) and initial unknowns.
fn model_structure<M>(vars: &[Variable<M>]) -> ModelStructure {
    let index_of = |vr: u32| vars.iter().position(|v| v.value_reference == vr).expect("dependency is in the table") + 1;
    let outputs = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| Unknown {
            index: i + 1,
            dependencies: v.depends_on.map(|deps| deps.iter().map(|vr| index_of(*vr).to_string()).collect::<Vec<_>>().join(" ")),
        })
        .collect();
    let initial_unknowns = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            v.causality == Causality::CalculatedParameter
                || (v.causality == Causality::Output && v.effective_initial() != Some(Initial::Exact))
        })
        .map(|(i, _)| Unknown { index: i + 1, dependencies: None })
        .collect();
    ModelStructure { outputs: Unknowns { unknowns: outputs }, initial_unknowns: Unknowns { unknowns: initial_unknowns } }
}

/// The modelDescription.xml of model `M`, byte for byte as it is committed
/// under `modelDescription/` and packed into the FMU.
pub fn generate<M: FmuModel>() -> String {
    let info = M::info();
    let vars = M::variables();
    let md = ModelDescription {
        fmi_version: "2.0",
        model_name: info.model_name,
        guid: info.guid,
        description: info.description,
        version: info.version,
        generation_tool: format!("seatcomfort {}", env!("CARGO_PKG_VERSION")),
        naming: "structured",
        event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            variable_step: true,
            interpolate_inputs: true,
            max_output_derivative_order: 0,
            asynchronous: false,
            once_per_process: false,
            no_memory_functions: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: false,
        },
        unit_definitions: unit_definitions(vars),
        type_definitions: type_definitions(vars),
        log_categories: LogCategories {
            categories: CATEGORIES.iter().map(|(name, description)| Category { name, description }).collect(),
        },
        default_experiment: DefaultExperiment {
            start_time: info.default_experiment.start_time,
            stop_time: info.default_experiment.stop_time,
            step_size: info.default_experiment.step_size,
        },
        model_variables: ModelVariables { variables: vars.iter().map(scalar_variable).collect() },
        model_structure: model_structure(vars),
    };
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let mut serializer = quick_xml::se::Serializer::new(&mut xml);
    serializer.indent(' ', 2);
    md.serialize(serializer).expect("model description serializes");
    xml.push('\n');
    xml
}
