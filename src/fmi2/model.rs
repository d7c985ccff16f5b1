//! The contract between the FMI layer and a model.
//!
//! A model is a plain Rust type with a static variable table. The table is the
//! one source of truth: it produces modelDescription.xml and the documentation,
//! dispatches value references, and holds the ranges every set is checked against.

use std::path::Path;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// How a variable's value is read and written, with its type-specific attributes.
pub enum Access<M> {
    Real {
        get: fn(&M) -> f64,
        set: Option<fn(&mut M, f64)>,
        unit: &'static str,
        display_unit: Option<&'static str>,
        min: Option<f64>,
        max: Option<f64>,
        start: Option<f64>,
    },
    Integer {
        get: fn(&M) -> i32,
        set: Option<fn(&mut M, i32)>,
        min: Option<i32>,
        max: Option<i32>,
        start: Option<i32>,
    },
    Boolean {
        get: fn(&M) -> bool,
        set: Option<fn(&mut M, bool)>,
        start: Option<bool>,
    },
    /// An integer restricted to the items of a declared enumeration type.
    Enumeration {
        get: fn(&M) -> i32,
        set: Option<fn(&mut M, i32)>,
        declared_type: &'static EnumerationType,
        start: Option<i32>,
    },
}

/// An enumeration type: `(value, name, description)` items.
pub struct EnumerationType {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [(i32, &'static str, &'static str)],
}

impl EnumerationType {
    pub fn item_name(&self, value: i32) -> Option<&'static str> {
        self.items.iter().find(|i| i.0 == value).map(|i| i.1)
    }
}

/// One row of a model's variable table.
pub struct Variable<M> {
    pub name: &'static str,
    pub value_reference: u32,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub access: Access<M>,
    /// Where the default value comes from (thesis section, paper, calibration);
    /// empty for outputs.
    pub source: &'static str,
    /// Value references of the inputs this output depends on algebraically
    /// (direct feedthrough); `None` means "depends on all inputs".
    pub depends_on: Option<&'static [u32]>,
}

impl<M> Variable<M> {
    pub fn kind_name(&self) -> &'static str {
        match self.access {
            Access::Real { .. } => "Real",
            Access::Integer { .. } => "Integer",
            Access::Boolean { .. } => "Boolean",
            Access::Enumeration { .. } => "Enumeration",
        }
    }

    pub fn has_setter(&self) -> bool {
        match &self.access {
            Access::Real { set, .. } => set.is_some(),
            Access::Integer { set, .. } => set.is_some(),
            Access::Boolean { set, .. } => set.is_some(),
            Access::Enumeration { set, .. } => set.is_some(),
        }
    }

    /// The `initial` attribute as it will appear in modelDescription.xml, with
    /// the standard's default filled in when the table leaves it out.
    pub fn effective_initial(&self) -> Option<Initial> {
        self.initial.or(match (self.causality, self.variability) {
            (_, Variability::Constant) => Some(Initial::Exact),
            (Causality::Parameter, _) => Some(Initial::Exact),
            (Causality::CalculatedParameter, _) | (Causality::Output, _) => Some(Initial::Calculated),
            (Causality::Local, _) => Some(Initial::Calculated),
            (Causality::Input, _) => None,
        })
    }

    /// Whether the variable has a start value the FMI layer applies at instantiation.
    pub fn has_start(&self) -> bool {
        match &self.access {
            Access::Real { start, .. } => start.is_some(),
            Access::Integer { start, .. } => start.is_some(),
            Access::Boolean { start, .. } => start.is_some(),
            Access::Enumeration { start, .. } => start.is_some(),
        }
    }
}

/// Static facts about a model, used for modelDescription.xml and the documentation.
pub struct ModelInfo {
    pub model_identifier: &'static str,
    pub model_name: &'static str,
    pub guid: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub default_experiment: DefaultExperiment,
    /// Longer HTML fragment for documentation/index.html: what the model is, its
    /// equations and the thesis sections it follows.
    pub documentation_html: &'static str,
}

pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// Input slopes for the current communication step (fmi2SetRealInputDerivatives),
/// so that a model can integrate a linearly interpolated input exactly.
pub struct InputRates<'a> {
    pub rates: &'a [(u32, f64)],
}

impl InputRates<'_> {
    pub fn rate(&self, value_reference: u32) -> f64 {
        self.rates
            .iter()
            .find(|(vr, _)| *vr == value_reference)
            .map_or(0.0, |(_, r)| *r)
    }
}

/// Why a model could not complete a call.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// The step could not be completed; the instance is rolled back (fmi2Discard).
    Discard(String),
    /// The call failed (fmi2Error).
    Error(String),
}

/// What a model implements to become an FMU. Everything FMI-specific (state
/// machine, checks, logging, state bytes) is done once by the FMI layer.
pub trait FmuModel: Clone + Send + 'static {
    fn info() -> &'static ModelInfo;
    fn variables() -> &'static [Variable<Self>];

    /// A model before start values are applied; `resources` is the FMU's
    /// resources directory, when the importer gave one.
    fn new(resources: Option<&Path>) -> Result<Self, String>;

    /// Called by fmi2ExitInitializationMode: check parameter combinations,
    /// settle into equilibrium, prepare the first outputs.
    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError>;

    /// The largest internal step the integrator may take with the current parameters.
    fn max_internal_step(&self) -> f64;

    /// Advance the model by `h` seconds; inputs hold their values at the start
    /// of the step and change at `rates` over it.
    fn step(&mut self, h: f64, rates: &InputRates) -> Result<(), ModelError>;

    /// A range check that depends on other values (the table's min/max are
    /// checked before): `Err(why)` refuses the write with fmi2Error; `why`
    /// names the variable, the value and what it must satisfy.
    fn check_real(&self, _value_reference: u32, _value: f64) -> Result<(), String> {
        Ok(())
    }

    /// Recompute outputs after inputs or parameters changed (lazily, before a get).
    fn update_outputs(&mut self) {}

    /// Internal state that the variable table does not hold (continuous states,
    /// filter memories), as plain numbers.
    fn save_state(&self, out: &mut Vec<f64>);
    fn load_state(&mut self, input: &mut std::slice::Iter<f64>) -> Result<(), String>;
}
