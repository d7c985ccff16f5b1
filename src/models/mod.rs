//! One file per FMU: its variable table and the glue between physics and the FMI
//! layer. This module lists them; one binary serves all, chosen by GUID.

pub mod buttocks_pressure;
pub mod human_seat_vibration;
pub mod road;
mod table;
pub mod full_car;

use crate::fmi2::instance::{Instance, Slave};
use crate::fmi2::model::{FmuModel, ModelInfo};
use std::path::PathBuf;

/// What the exporter and the C ABI need to know of one FMU.
pub struct Registered {
    pub info: fn() -> &'static ModelInfo,
    pub model_description: fn() -> String,
    pub documentation: fn() -> String,
    instantiate: fn(Option<PathBuf>) -> Result<Box<dyn Slave>, String>,
}

fn instantiate_model<M: FmuModel>(resources: Option<PathBuf>) -> Result<Box<dyn Slave>, String> {
    Ok(Box::new(Instance::<M>::new(resources)?))
}

const fn register<M: FmuModel>() -> Registered {
    Registered {
        info: M::info,
        model_description: crate::model_description::generate::<M>,
        documentation: crate::documentation::generate::<M>,
        instantiate: instantiate_model::<M>,
    }
}

pub const ALL: &[Registered] = &[
    register::<human_seat_vibration::HumanSeatVibration>(),
    register::<full_car::FullCar>(),
    register::<road::Road>(),
    register::<buttocks_pressure::ButtocksPressure>(),
];

/// A new instance of the FMU with this GUID.
pub fn instantiate(guid: &str, resources: Option<PathBuf>) -> Result<Box<dyn Slave>, String> {
    let model = ALL.iter().find(|r| (r.info)().guid == guid).ok_or_else(|| {
        let known: Vec<String> =
            ALL.iter().map(|r| format!("{} {}", (r.info)().model_identifier, (r.info)().guid)).collect();
        format!("fmuGUID {guid} is not an FMU of this binary (it serves: {})", known.join(", "))
    })?;
    (model.instantiate)(resources)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::model::{Access, Causality, Initial, Variability, Variable};

    /// FMI 2.0 section 2.2.7: the causality/variability/initial combinations allowed.
    fn legal<M>(v: &Variable<M>) -> bool {
        use Causality::*;
        use Variability::*;
        let initial = v.effective_initial();
        match (v.causality, v.variability) {
            (Parameter, Fixed | Tunable) => initial == Some(Initial::Exact),
            (CalculatedParameter, Fixed | Tunable) => matches!(initial, Some(Initial::Calculated | Initial::Approx)),
            (Input, Discrete | Continuous) => initial.is_none(),
            (Output, Constant) | (Local, Constant) => initial == Some(Initial::Exact),
            (Output | Local, Discrete | Continuous) => initial.is_some(),
            (Local, Fixed | Tunable) => matches!(initial, Some(Initial::Calculated | Initial::Approx)),
            _ => false,
        }
    }

    fn check_model<M: FmuModel>() {
        let vars = M::variables();
        for (i, v) in vars.iter().enumerate() {
            assert!(legal(v), "{}: illegal causality/variability/initial combination", v.name);
            assert!(vars[i + 1..].iter().all(|w| w.value_reference != v.value_reference && w.name != v.name), "{} is not unique", v.name);
            let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input);
            assert_eq!(v.has_start(), needs_start, "{}: start value presence", v.name);
            assert_eq!(v.has_setter(), needs_start, "{}: only parameters and inputs are settable", v.name);
            assert!(!v.description.is_empty(), "{} has no description", v.name);
            if v.causality == Causality::Parameter {
                assert!(!v.source.is_empty(), "parameter {} has no source", v.name);
            }
            if let Access::Real { min, max, start, unit, .. } = &v.access {
                assert!(crate::model_description::units::find(unit).is_some(), "{}: unit {unit} undefined", v.name);
                if let (Some(lo), Some(hi), Some(s)) = (min, max, start) {
                    assert!(lo <= s && s <= hi, "{}: start {s} outside [{lo}, {hi}]", v.name);
                }
                if needs_start {
                    assert!(min.is_some() && max.is_some(), "{}: settable Real without a range", v.name);
                }
            }
        }
    }

    #[test]
    fn every_variable_table_is_legal_fmi_2_0() {
        check_model::<human_seat_vibration::HumanSeatVibration>();
        check_model::<full_car::FullCar>();
        check_model::<road::Road>();
        check_model::<buttocks_pressure::ButtocksPressure>();
        assert_eq!(ALL.len(), 4, "call check_model for every registered model");
    }

    #[test]
    fn start_values_are_what_a_fresh_instance_reports() {
        let mut slave = instantiate((ALL[0].info)().guid, None).unwrap();
        slave.enter_initialization_mode().unwrap();
        for v in human_seat_vibration::HumanSeatVibration::variables() {
            if let Access::Real { start: Some(s), .. } = &v.access {
                let got = slave.get(&[v.value_reference], "Real").unwrap();
                assert!(matches!(got[0], crate::fmi2::instance::Value::Real(x) if x == *s), "{}", v.name);
            }
        }
    }

    fn guid_of(id: &str) -> &'static str {
        ALL.iter().map(|r| (r.info)()).find(|i| i.model_identifier == id).expect("registered").guid
    }

    #[test]
    fn full_car_refuses_a_seat_outside_the_wheelbase_at_initialization() {
        let mut car = instantiate(guid_of("FullCar"), None).unwrap();
        car.enter_initialization_mode().unwrap();
        car.set(&[15], &[crate::fmi2::instance::Value::Real(2.0)]).unwrap();
        let failure = car.exit_initialization_mode().unwrap_err();
        assert!(failure.message.contains("seat.position_x 2 m lies outside the wheelbase"), "{}", failure.message);
    }

    /// A restored road state rebuilds the road from the restored parameters.
    #[test]
    fn road_state_restores_in_a_fresh_instance() {
        use crate::fmi2::instance::Value;
        let heights = |slave: &mut Box<dyn Slave>| -> Vec<f64> {
            slave.get(&[200, 201, 202, 203], "Real").unwrap().iter().map(|v| match v { Value::Real(x) => *x, _ => f64::NAN }).collect()
        };
        let mut road = instantiate(guid_of("Road"), None).unwrap();
        road.enter_initialization_mode().unwrap();
        road.set(&[1, 2], &[Value::Integer(4), Value::Integer(77)]).unwrap();
        road.exit_initialization_mode().unwrap();
        for k in 0..50 {
            road.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
        let snapshot = road.save();
        let expected = heights(&mut road);
        assert!(expected.iter().all(|h| h.abs() > 0.0), "the car is on the rough road: {expected:?}");
        let mut fresh = instantiate(guid_of("Road"), None).unwrap();
        fresh.restore(&snapshot).unwrap();
        assert_eq!(heights(&mut fresh), expected);
    }
}
