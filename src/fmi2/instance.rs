//! One FMU instance: the FMI 2.0 Co-Simulation state machine, checked access
//! to the variable table, the communication step loop and the FMU state.
//!
//! Every operation either succeeds or leaves the instance exactly as it was.

use super::model::{Access, Causality, FmuModel, InputRates, ModelError, Variability, Variable};
use super::state;
use super::types::Status;
use std::path::PathBuf;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl Mode {
    fn code(self) -> f64 {
        self as u8 as f64
    }

    fn from_code(code: f64) -> Option<Mode> {
        use Mode::*;
        [Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error, Fatal]
            .into_iter()
            .find(|m| m.code() == code)
    }
}

/// A refused or failed call: the status to return and the message to log.
#[derive(Debug)]
pub struct Failure {
    pub status: Status,
    pub message: String,
}

pub type Outcome<T = ()> = Result<T, Failure>;

pub fn error<T>(message: impl Into<String>) -> Outcome<T> {
    Err(Failure { status: Status::Error, message: message.into() })
}

/// The functions whose allowed modes are checked, with the modes that allow them
/// (FMI 2.0 standard, Co-Simulation state machine, section 4.2.4).
pub fn allowed(function: &str, mode: Mode) -> bool {
    use Mode::*;
    let any_live = !matches!(mode, Fatal);
    match function {
        "fmi2SetDebugLogging" | "fmi2Reset" | "fmi2GetFMUstate" | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate" | "fmi2SerializedFMUstateSize" | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => any_live,
        // Refused with their own reason in any mode.
        "fmi2CancelStep" | "fmi2EnterEventMode" | "fmi2NewDiscreteStates" | "fmi2EnterContinuousTimeMode"
        | "fmi2CompletedIntegratorStep" | "fmi2SetTime" | "fmi2SetContinuousStates" | "fmi2GetDerivatives"
        | "fmi2GetEventIndicators" | "fmi2GetContinuousStates" | "fmi2GetNominalsOfContinuousStates" => any_live,
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => mode == Instantiated,
        "fmi2ExitInitializationMode" => mode == InitializationMode,
        "fmi2Terminate" => matches!(mode, StepComplete | StepFailed),
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => {
            matches!(mode, InitializationMode | StepComplete | StepFailed | Terminated | Error)
        }
        "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString"
        | "fmi2SetRealInputDerivatives" => {
            matches!(mode, Instantiated | InitializationMode | StepComplete)
        }
        "fmi2GetRealOutputDerivatives" | "fmi2GetDirectionalDerivative" => {
            matches!(mode, InitializationMode | StepComplete | StepFailed | Terminated | Error)
        }
        "fmi2DoStep" => mode == StepComplete,
        "fmi2GetStatus" | "fmi2GetRealStatus" | "fmi2GetIntegerStatus" | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => matches!(mode, StepComplete | StepFailed | Terminated),
        _ => false,
    }
}

/// A saved FMU state: the serialized bytes, checked again when applied.
pub struct Snapshot {
    tag: u64,
    pub bytes: Vec<u8>,
}

const SNAPSHOT_TAG: u64 = 0x5343_464d_5553_5431; // "SCFMUST1"

impl Snapshot {
    pub fn new(bytes: Vec<u8>) -> Snapshot {
        Snapshot { tag: SNAPSHOT_TAG, bytes }
    }

    pub fn is_ours(&self) -> bool {
        self.tag == SNAPSHOT_TAG
    }
}

/// The value a set call would write, before it is checked.
#[derive(Clone, Copy, Debug)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// The model-independent view of an instance that the C ABI drives.
pub trait Slave: Send {
    fn guid(&self) -> &'static str;
    fn mode(&self) -> Mode;
    fn set_mode(&mut self, mode: Mode);
    fn time(&self) -> f64;
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Outcome;
    fn enter_initialization_mode(&mut self) -> Outcome;
    fn exit_initialization_mode(&mut self) -> Outcome;
    fn terminate(&mut self) -> Outcome;
    fn reset(&mut self) -> Outcome;
    fn get(&mut self, vrs: &[u32], kind: &str) -> Outcome<Vec<Value>>;
    fn set(&mut self, vrs: &[u32], values: &[Value]) -> Outcome;
    fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Outcome;
    fn do_step(&mut self, communication_point: f64, step_size: f64) -> Outcome;
    fn save(&self) -> Snapshot;
    fn restore(&mut self, snapshot: &Snapshot) -> Outcome;
    fn check_snapshot(&self, bytes: &[u8]) -> Outcome;
}

pub struct Instance<M: FmuModel> {
    resources: Option<PathBuf>,
    mode: Mode,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    /// (value reference, slope, value at the last communication point)
    input_rates: Vec<(u32, f64, f64)>,
    outputs_stale: bool,
    model: M,
    /// Importers look variables up by reference at every step, dozens at a
    /// time (see `reference_index`).
    by_reference: Vec<u32>,
}

impl<M: FmuModel> Instance<M> {
    pub fn new(resources: Option<PathBuf>) -> Result<Self, String> {
        let model = fresh_model::<M>(resources.as_deref())?;
        Ok(Instance {
            resources,
            mode: Mode::Instantiated,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            input_rates: Vec::new(),
            outputs_stale: true,
            model,
            by_reference: reference_index::<M>(),
        })
    }

    fn variable(&self, vr: u32) -> Outcome<&'static Variable<M>> {
        match self.find(vr) {
            Some(v) => Ok(v),
            None => error(format!("unknown value reference {vr}")),
        }
    }

    fn find(&self, vr: u32) -> Option<&'static Variable<M>> {
        let &at = self.by_reference.get(vr as usize).filter(|&&i| i != NO_VARIABLE)?;
        Some(&M::variables()[at as usize])
    }

    fn check_settable(&self, var: &Variable<M>) -> Outcome {
        let settable = match self.mode {
            Mode::Instantiated => {
                var.variability != Variability::Constant && var.has_setter() && var.has_start()
            }
            Mode::InitializationMode => {
                var.variability != Variability::Constant
                    && var.has_setter()
                    && (var.has_start() || var.causality == Causality::Input)
            }
            _ => {
                var.causality == Causality::Input
                    || (var.causality == Causality::Parameter && var.variability == Variability::Tunable)
            }
        };
        if settable && var.has_setter() {
            return Ok(());
        }
        let why = match (var.causality, var.variability) {
            (_, Variability::Constant) => "it is a constant".to_string(),
            (Causality::Output | Causality::CalculatedParameter | Causality::Local, _) => {
                format!("it is a {:?} computed by the model", var.causality).to_lowercase()
            }
            (Causality::Parameter, Variability::Fixed) => {
                "it is a fixed parameter and the instance is past initialization".to_string()
            }
            _ => format!("it cannot be set in mode {:?}", self.mode),
        };
        error(format!("cannot set {}: {why}", var.name))
    }

    fn checked_write(&self, var: &Variable<M>, value: Value) -> Outcome<Write<M>> {
        match (&var.access, value) {
            (Access::Real { set: Some(set), min, max, unit, .. }, Value::Real(v)) => {
                check_real(var.name, v, *min, *max, unit)?;
                if let Err(why) = self.model.check_real(var.value_reference, v) {
                    return error(why);
                }
                Ok(Write::Real(*set, v))
            }
            (Access::Integer { set: Some(set), min, max, .. }, Value::Integer(v)) => {
                if min.is_some_and(|m| v < m) || max.is_some_and(|m| v > m) {
                    return error(format!(
                        "{} = {v} is outside its range [{}, {}]",
                        var.name,
                        min.map_or("-inf".into(), |m| m.to_string()),
                        max.map_or("inf".into(), |m| m.to_string())
                    ));
                }
                Ok(Write::Integer(*set, v))
            }
            (Access::Enumeration { set: Some(set), declared_type, .. }, Value::Integer(v)) => {
                if declared_type.item_name(v).is_none() {
                    let items: Vec<_> =
                        declared_type.items.iter().map(|(n, name, _)| format!("{n}={name}")).collect();
                    return error(format!(
                        "{} = {v} is not an item of {} ({})",
                        var.name,
                        declared_type.name,
                        items.join(", ")
                    ));
                }
                Ok(Write::Integer(*set, v))
            }
            (Access::Boolean { set: Some(set), .. }, Value::Boolean(v)) => Ok(Write::Boolean(*set, v)),
            _ => error(format!(
                "{} is of type {} and cannot be set with this function",
                var.name,
                var.kind_name()
            )),
        }
    }

    fn read(&self, var: &Variable<M>, kind: &str) -> Outcome<Value> {
        match (&var.access, kind) {
            (Access::Real { get, .. }, "Real") => Ok(Value::Real(get(&self.model))),
            (Access::Integer { get, .. } | Access::Enumeration { get, .. }, "Integer") => {
                Ok(Value::Integer(get(&self.model)))
            }
            (Access::Boolean { get, .. }, "Boolean") => Ok(Value::Boolean(get(&self.model))),
            _ => error(format!(
                "{} is of type {} and cannot be read with fmi2Get{kind}",
                var.name,
                var.kind_name()
            )),
        }
    }

    fn refresh_outputs(&mut self) {
        if self.outputs_stale {
            self.model.update_outputs();
            self.outputs_stale = false;
        }
    }

    fn rates(&self) -> Vec<(u32, f64)> {
        self.input_rates.iter().map(|(vr, rate, _)| (*vr, *rate)).collect()
    }

    /// Set each interpolated input to its value at `t` seconds after the communication point.
    fn apply_input_ramp(&self, model: &mut M, t: f64) {
        for (vr, rate, base) in &self.input_rates {
            if let Some(Access::Real { set: Some(set), .. }) = self.find(*vr).map(|v| &v.access) {
                set(model, base + rate * t);
            }
        }
    }

    /// The internal steps of one communication step: full steps of the model's
    /// maximum size, the last one shortened to land on the communication point.
    fn integrate(&self, model: &mut M, step_size: f64) -> Result<(), ModelError> {
        let h_max = model.max_internal_step();
        if !(h_max.is_finite() && h_max > 0.0) {
            return Err(ModelError::Error(format!("model reports an invalid internal step {h_max}")));
        }
        let n = ((step_size / h_max) * (1.0 - 1e-12)).ceil().max(1.0) as u64;
        let rates = self.rates();
        for k in 0..n {
            let t_k = k as f64 * h_max;
            let h = if k + 1 == n { step_size - t_k } else { h_max };
            self.apply_input_ramp(model, t_k);
            model.step(h, &InputRates { rates: &rates })?;
        }
        self.apply_input_ramp(model, step_size);
        Ok(())
    }

    fn state_values(&self) -> Vec<f64> {
        let mut out = vec![
            self.mode.code(),
            self.start_time,
            self.time,
            self.stop_time.map_or(0.0, |_| 1.0),
            self.stop_time.unwrap_or(0.0),
            self.input_rates.len() as f64,
        ];
        for (vr, rate, base) in &self.input_rates {
            out.extend([f64::from(*vr), *rate, *base]);
        }
        for var in M::variables().iter().filter(|v| v.has_setter()) {
            out.push(match &var.access {
                Access::Real { get, .. } => get(&self.model),
                Access::Integer { get, .. } | Access::Enumeration { get, .. } => f64::from(get(&self.model)),
                Access::Boolean { get, .. } => f64::from(u8::from(get(&self.model))),
            });
        }
        let model_start = out.len();
        out.push(0.0);
        self.model.save_state(&mut out);
        out[model_start] = (out.len() - model_start - 1) as f64;
        out
    }

    fn from_state_values(&self, values: &[f64]) -> Result<Instance<M>, String> {
        let mut it = values.iter();
        let mut next = || it.next().copied().ok_or("FMU state ends early".to_string());
        let mode = Mode::from_code(next()?).ok_or("FMU state has an invalid mode")?;
        let start_time = next()?;
        let time = next()?;
        let stop_defined = next()? != 0.0;
        let stop_value = next()?;
        let n_rates = count(next()?)?;
        let mut input_rates = Vec::with_capacity(n_rates.min(1024));
        for _ in 0..n_rates {
            let vr = next()?;
            input_rates.push((vr as u32, next()?, next()?));
        }
        let mut model = self.model.clone();
        for var in M::variables().iter().filter(|v| v.has_setter()) {
            restore_value(&mut model, var, next()?)?;
        }
        let n_model = count(next()?)?;
        let rest: Vec<f64> = (0..n_model).map(|_| next()).collect::<Result<_, _>>()?;
        if next().is_ok() {
            return Err("FMU state has values left over".into());
        }
        model.load_state(&mut rest.iter())?;
        Ok(Instance {
            resources: self.resources.clone(),
            mode,
            start_time,
            stop_time: stop_defined.then_some(stop_value),
            time,
            input_rates,
            outputs_stale: true,
            model,
            by_reference: self.by_reference.clone(),
        })
    }
}

/// Per value reference, the position of its variable in `M::variables()`
/// (`NO_VARIABLE` for a reference no variable has): value references are
/// small numbers, so a table finds one in a single lookup.
fn reference_index<M: FmuModel>() -> Vec<u32> {
    let last = M::variables().iter().map(|v| v.value_reference as usize).max().map_or(0, |m| m + 1);
    let mut index = vec![NO_VARIABLE; last];
    for (i, v) in M::variables().iter().enumerate() {
        index[v.value_reference as usize] = i as u32;
    }
    index
}

const NO_VARIABLE: u32 = u32::MAX;

fn fresh_model<M: FmuModel>(resources: Option<&std::path::Path>) -> Result<M, String> {
    let mut model = M::new(resources)?;
    for var in M::variables() {
        match &var.access {
            Access::Real { set: Some(set), start: Some(v), .. } => set(&mut model, *v),
            Access::Integer { set: Some(set), start: Some(v), .. }
            | Access::Enumeration { set: Some(set), start: Some(v), .. } => set(&mut model, *v),
            Access::Boolean { set: Some(set), start: Some(v), .. } => set(&mut model, *v),
            _ => {}
        }
    }
    model.update_outputs();
    Ok(model)
}

fn count(v: f64) -> Result<usize, String> {
    if v >= 0.0 && v.fract() == 0.0 && v < 1e9 {
        Ok(v as usize)
    } else {
        Err(format!("FMU state has an invalid count {v}"))
    }
}

fn restore_value<M>(model: &mut M, var: &Variable<M>, v: f64) -> Result<(), String> {
    let bad = || format!("FMU state holds an invalid value {v} for {}", var.name);
    match &var.access {
        Access::Real { set: Some(set), .. } if !v.is_nan() => set(model, v),
        Access::Integer { set: Some(set), .. } | Access::Enumeration { set: Some(set), .. }
            if v.fract() == 0.0 && v.abs() <= f64::from(i32::MAX) =>
        {
            set(model, v as i32)
        }
        Access::Boolean { set: Some(set), .. } if v == 0.0 || v == 1.0 => set(model, v == 1.0),
        _ => return Err(bad()),
    }
    Ok(())
}

fn check_real(name: &str, v: f64, min: Option<f64>, max: Option<f64>, unit: &str) -> Outcome {
    // Dimensionless quantities (unit "1") read better without the unit.
    let unit = if unit.is_empty() || unit == "1" { String::new() } else { format!(" {unit}") };
    let range = || {
        format!(
            "[{}, {}]{unit}",
            min.map_or("-inf".into(), |m| m.to_string()),
            max.map_or("inf".into(), |m| m.to_string())
        )
    };
    if !v.is_finite() {
        return error(format!("{name} = {v} is not a finite number (allowed: {})", range()));
    }
    if min.is_some_and(|m| v < m) || max.is_some_and(|m| v > m) {
        return error(format!("{name} = {v}{unit} is outside its range {}", range()));
    }
    Ok(())
}

enum Write<M> {
    Real(fn(&mut M, f64), f64),
    Integer(fn(&mut M, i32), i32),
    Boolean(fn(&mut M, bool), bool),
}

impl<M> Write<M> {
    fn apply(self, model: &mut M) {
        match self {
            Write::Real(set, v) => set(model, v),
            Write::Integer(set, v) => set(model, v),
            Write::Boolean(set, v) => set(model, v),
        }
    }
}

fn model_failure(e: ModelError) -> Failure {
    match e {
        ModelError::Discard(message) => Failure { status: Status::Discard, message },
        ModelError::Error(message) => Failure { status: Status::Error, message },
    }
}

impl<M: FmuModel> Slave for Instance<M> {
    fn guid(&self) -> &'static str {
        M::info().guid
    }

    fn mode(&self) -> Mode {
        self.mode
    }

    fn set_mode(&mut self, mode: Mode) {
        self.mode = mode;
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Outcome {
        if !start_time.is_finite() {
            return error(format!("startTime = {start_time} is not a finite number"));
        }
        if let Some(stop) = stop_time.filter(|s| !(s.is_finite() && *s >= start_time)) {
            return error(format!("stopTime = {stop} is not a finite time >= startTime = {start_time}"));
        }
        self.start_time = start_time;
        self.time = start_time;
        self.stop_time = stop_time;
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Outcome {
        self.mode = Mode::InitializationMode;
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Outcome {
        let mut model = self.model.clone();
        model.initialize(self.start_time).map_err(model_failure)?;
        model.update_outputs();
        self.model = model;
        self.outputs_stale = false;
        self.mode = Mode::StepComplete;
        Ok(())
    }

    fn terminate(&mut self) -> Outcome {
        self.mode = Mode::Terminated;
        Ok(())
    }

    fn reset(&mut self) -> Outcome {
        let fresh = Instance::new(self.resources.clone()).or_else(error)?;
        *self = fresh;
        Ok(())
    }

    fn get(&mut self, vrs: &[u32], kind: &str) -> Outcome<Vec<Value>> {
        self.refresh_outputs();
        vrs.iter().map(|vr| self.read(self.variable(*vr)?, kind)).collect()
    }

    fn set(&mut self, vrs: &[u32], values: &[Value]) -> Outcome {
        let mut writes = Vec::with_capacity(vrs.len());
        for (vr, value) in vrs.iter().zip(values) {
            let var = self.variable(*vr)?;
            self.check_settable(var)?;
            writes.push((var, self.checked_write(var, *value)?));
        }
        for (var, write) in writes {
            write.apply(&mut self.model);
            if var.causality == Causality::Input {
                // A new value without a new slope holds the input constant.
                self.input_rates.retain(|(vr, _, _)| *vr != var.value_reference);
            }
        }
        self.outputs_stale = true;
        Ok(())
    }

    fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Outcome {
        let mut slopes = Vec::with_capacity(vrs.len());
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            let var = self.variable(*vr)?;
            let Access::Real { get, .. } = &var.access else {
                return error(format!("{} is not a Real variable", var.name));
            };
            if var.causality != Causality::Input || var.variability != Variability::Continuous {
                return error(format!("{} is not a continuous input", var.name));
            }
            if *order != 1 {
                return error(format!(
                    "derivative order {order} of {} is not supported (only order 1: linear interpolation)",
                    var.name
                ));
            }
            check_real(&format!("d({})/dt", var.name), *value, None, None, "")?;
            slopes.push((*vr, *value, get(&self.model)));
        }
        for (vr, rate, base) in slopes {
            self.input_rates.retain(|(v, _, _)| *v != vr);
            self.input_rates.push((vr, rate, base));
        }
        Ok(())
    }

    fn do_step(&mut self, communication_point: f64, step_size: f64) -> Outcome {
        if !(step_size.is_finite() && step_size > 0.0) {
            return error(format!("communicationStepSize = {step_size} must be a finite number > 0"));
        }
        let tolerance = 1e-9 * self.time.abs().max(step_size).max(1e-3);
        if !((communication_point - self.time).abs() <= tolerance) {
            return error(format!(
                "currentCommunicationPoint = {communication_point} does not match the instance time {}",
                self.time
            ));
        }
        let end = communication_point + step_size;
        if let Some(stop) = self.stop_time.filter(|s| end > s + tolerance) {
            return error(format!("step to t = {end} would pass the stopTime = {stop} set in fmi2SetupExperiment"));
        }
        // The model steps itself (its buffers stay warm); its clone waits in
        // its place to be the state kept if the step fails.
        let backup = self.model.clone();
        let mut model = std::mem::replace(&mut self.model, backup);
        match self.integrate(&mut model, step_size) {
            Ok(()) => {
                self.model = model;
                self.time = end;
                for entry in &mut self.input_rates {
                    entry.2 += entry.1 * step_size;
                }
                self.outputs_stale = true;
                Ok(())
            }
            Err(e) => {
                let failure = model_failure(e);
                self.mode = if failure.status == Status::Discard { Mode::StepFailed } else { Mode::Error };
                Err(Failure {
                    status: failure.status,
                    message: format!(
                        "step from t = {communication_point} by {step_size} s failed, state kept at t = {}: {}",
                        self.time, failure.message
                    ),
                })
            }
        }
    }

    fn save(&self) -> Snapshot {
        Snapshot::new(state::encode(M::info().guid, &self.state_values()))
    }

    fn restore(&mut self, snapshot: &Snapshot) -> Outcome {
        let values = state::decode(&snapshot.bytes, M::info().guid).or_else(error)?;
        *self = self.from_state_values(&values).or_else(error)?;
        Ok(())
    }

    fn check_snapshot(&self, bytes: &[u8]) -> Outcome {
        let values = state::decode(bytes, M::info().guid).or_else(error)?;
        self.from_state_values(&values).map(|_| ()).or_else(error)
    }
}
