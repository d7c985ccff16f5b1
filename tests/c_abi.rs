//! The FMU driven through its C ABI only: call sequences, bad arguments and
//! values, FMU state, reset and threads (instance churn: c_abi_memory.rs).

mod common;

use common::{bits, run_sine, vibration_fmu, vr};
use seatcomfort::fmi2::types::{CallbackFunctions, Status, FMI2_CO_SIMULATION, FMI2_MODEL_EXCHANGE};
use seatcomfort::importer::{message_logger, Instance};
use std::ffi::{c_void, CString};
use std::ptr::{null, null_mut};

fn initialized<'a>(fmu: &'a seatcomfort::importer::Fmu) -> Instance<'a> {
    let instance = fmu.instantiate("test").unwrap();
    instance.initialize(0.0, &[]).unwrap();
    instance
}

fn last_error(instance: &Instance) -> String {
    let messages = instance.take_messages();
    messages.iter().rev().find(|m| m.0 >= Status::Error).map(|m| m.2.clone()).unwrap_or_default()
}

#[test]
fn zero_input_stays_at_rest_with_the_weight_on_the_seat() {
    let fmu = vibration_fmu();
    let instance = initialized(&fmu);
    let out = [vr(&fmu, "pelvis.acc_z"), vr(&fmu, "pelvis.rel_disp_z"), vr(&fmu, "seat.force_z")];
    for k in 0..2000 {
        instance.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let values = instance.get_real(&out).unwrap();
    assert_eq!(&values[..2], &[0.0, 0.0]);
    assert_eq!(values[2], 75.0 * 9.81);
}

#[test]
fn calls_in_the_wrong_mode_are_refused_and_name_function_and_mode() {
    let fmu = vibration_fmu();
    let instance = fmu.instantiate("sequence").unwrap();
    let acc = vr(&fmu, "pelvis.acc_z");
    assert_eq!(instance.do_step(0.0, 1e-3), Err(Status::Error));
    assert!(last_error(&instance).contains("fmi2DoStep is not allowed in mode Instantiated"));
    assert_eq!(instance.get_real(&[acc]), Err(Status::Error));
    assert_eq!(instance.exit_initialization_mode(), Err(Status::Error));
    assert!(last_error(&instance).contains("fmi2ExitInitializationMode"));
    assert_eq!(instance.terminate(), Err(Status::Error));
    // The refusals changed nothing: the normal sequence still works.
    instance.initialize(0.0, &[]).unwrap();
    assert_eq!(instance.setup_experiment(0.0, None), Err(Status::Error));
    assert_eq!(instance.enter_initialization_mode(), Err(Status::Error));
    instance.do_step(0.0, 1e-3).unwrap();
    instance.terminate().unwrap();
    assert_eq!(instance.do_step(1e-3, 1e-3), Err(Status::Error));
    assert!(last_error(&instance).contains("mode Terminated"));
    assert!(instance.get_real(&[acc]).is_ok(), "outputs stay readable after fmi2Terminate");
}

#[test]
fn bad_values_are_refused_with_name_value_and_range_and_change_nothing() {
    let fmu = vibration_fmu();
    let instance = fmu.instantiate("values").unwrap();
    instance.setup_experiment(0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    let k = vr(&fmu, "occupant.buttocks.stiffness");
    let m = vr(&fmu, "occupant.pelvis.mass");
    let factor = vr(&fmu, "occupant.trunk.damping_factor");
    let cases: [(u32, f64, &[&str]); 6] = [
        (k, -5.0, &["occupant.buttocks.stiffness", "-5", "[1, 100000000]"]),
        (factor, 30.0, &["occupant.trunk.damping_factor = 30 is outside its range [0.1, 10]"]),
        (m, 0.0, &["occupant.pelvis.mass", "= 0", "[1, 300]"]),
        (k, f64::NAN, &["occupant.buttocks.stiffness", "NaN", "not a finite number"]),
        (k, f64::INFINITY, &["occupant.buttocks.stiffness", "inf"]),
        (vr(&fmu, "pelvis.acc_z"), 1.0, &["cannot set pelvis.acc_z", "output"]),
    ];
    for (vr, value, expected) in cases {
        assert_eq!(instance.set_real(&[vr], &[value]), Err(Status::Error), "{value} accepted");
        let message = last_error(&instance);
        for part in expected {
            assert!(message.contains(part), "message {message:?} lacks {part:?}");
        }
    }
    assert_eq!(instance.set_real(&[9999], &[1.0]), Err(Status::Error));
    assert!(last_error(&instance).contains("unknown value reference 9999"));
    // Atomic: a good value in the same call as a bad one is not applied either.
    assert_eq!(instance.set_real(&[m, k], &[80.0, -1.0]), Err(Status::Error));
    assert_eq!(instance.get_real(&[m, k]).unwrap(), vec![75.0, 1.0e4]);
    // Wrong types and enumeration items.
    let seat = vr(&fmu, "seat.type");
    assert_eq!(instance.set_integer(&[seat], &[7]), Err(Status::Error));
    assert!(last_error(&instance).contains("not an item of SeatType"));
    assert_eq!(instance.set_integer(&[k], &[7]), Err(Status::Error));
    assert!(last_error(&instance).contains("type Real"));
    assert_eq!(instance.set_boolean(&[m], &[1]), Err(Status::Error));
    instance.exit_initialization_mode().unwrap();
    // After initialization: fixed parameters are locked, tunable ones are not.
    assert_eq!(instance.set_real(&[m], &[80.0]), Err(Status::Error));
    assert!(last_error(&instance).contains("fixed parameter"));
    instance.set_real(&[k], &[2.0e4]).unwrap();
    assert_eq!(instance.get_real(&[k]).unwrap(), vec![2.0e4]);
}

#[test]
fn null_and_invalid_arguments_are_refused_without_a_crash() {
    let fmu = vibration_fmu();
    let f = &fmu.functions;
    let guid = CString::new(fmu.guid.clone()).unwrap();
    let name = CString::new("nulls").unwrap();
    let empty = CString::new("").unwrap();
    let wrong_guid = CString::new("{not-our-guid}").unwrap();
    let messages: Box<std::sync::Mutex<Vec<seatcomfort::importer::Message>>> = Box::default();
    let callbacks = CallbackFunctions {
        logger: Some(message_logger()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: &*messages as *const _ as *mut c_void,
    };
    let no_logger = CallbackFunctions { logger: None, ..callbacks };
    let no_logger = &no_logger as *const CallbackFunctions;
    unsafe {
        assert!((f.instantiate)(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), null(), 0, 0).is_null());
        assert!((f.instantiate)(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), no_logger, 0, 0).is_null());
        for (n, t, g) in [
            (null(), FMI2_CO_SIMULATION, guid.as_ptr()),
            (empty.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr()),
            (name.as_ptr(), FMI2_MODEL_EXCHANGE, guid.as_ptr()),
            (name.as_ptr(), FMI2_CO_SIMULATION, wrong_guid.as_ptr()),
            (name.as_ptr(), FMI2_CO_SIMULATION, null()),
        ] {
            assert!((f.instantiate)(n, t, g, null(), &callbacks, 0, 0).is_null());
        }
        let log: Vec<String> = messages.lock().unwrap().iter().map(|m| m.2.clone()).collect();
        assert_eq!(log.len(), 5, "{log:?}");
        assert!(log[0].contains("instanceName is NULL or empty"));
        assert!(log[2].contains("Co-Simulation"));
        assert!(log[3].contains("{not-our-guid} is not an FMU of this binary"));
        // A NULL component is refused by every function.
        assert_eq!((f.do_step)(null_mut(), 0.0, 1e-3, 0), Status::Error as i32);
        assert_eq!((f.get_real)(null_mut(), null(), 0, null_mut()), Status::Error as i32);
        assert_eq!((f.reset)(null_mut()), Status::Error as i32);
        (f.free_instance)(null_mut());
    }
    let instance = initialized(&fmu);
    let c = instance.component;
    unsafe {
        assert_eq!((f.get_real)(c, null(), 2, null_mut()), Status::Error as i32);
        assert!(last_error(&instance).contains("vr[] is NULL but 2 values were announced"));
        let vrs = [vr(&fmu, "pelvis.acc_z")];
        assert_eq!((f.get_real)(c, vrs.as_ptr(), 1, null_mut()), Status::Error as i32);
        assert_eq!((f.set_real)(c, vrs.as_ptr(), 1, null()), Status::Error as i32);
        assert_eq!((f.get_real)(c, null(), 0, null_mut()), Status::Ok as i32, "nvr = 0 needs no arrays");
        assert_eq!((f.get_fmu_state)(c, null_mut()), Status::Error as i32);
        assert_eq!((f.set_fmu_state)(c, null_mut()), Status::Error as i32);
        let mut size = 0usize;
        assert_eq!((f.serialized_fmu_state_size)(c, null_mut(), &mut size), Status::Error as i32);
        assert_eq!((f.deserialize_fmu_state)(c, null(), 10, null_mut()), Status::Error as i32);
    }
    instance.do_step(0.0, 1e-3).unwrap();
}

#[test]
fn communication_points_and_step_sizes_are_checked() {
    let fmu = vibration_fmu();
    let instance = fmu.instantiate("steps").unwrap();
    instance.setup_experiment(0.0, Some(1.0)).unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert_eq!(instance.do_step(0.0, h), Err(Status::Error), "step {h} accepted");
    }
    assert_eq!(instance.do_step(0.5, 1e-3), Err(Status::Error));
    assert!(last_error(&instance).contains("does not match the instance time 0"));
    assert_eq!(instance.do_step(0.0, 1.5), Err(Status::Error));
    assert!(last_error(&instance).contains("stopTime"));
    // Steps that are no multiple of the internal step land on the communication point.
    let mut t = 0.0;
    for k in 1..=400 {
        instance.do_step(t, 0.0025).unwrap();
        t = k as f64 * 0.0025;
    }
    let mut time = 0.0;
    unsafe { (fmu.functions.get_real_status)(instance.component, 2, &mut time) };
    assert_eq!(time, 1.0);
}

#[test]
fn results_do_not_depend_on_how_the_time_is_cut_into_steps() {
    let fmu = vibration_fmu();
    let (input, acc) = (vr(&fmu, "floor.acc_z"), vr(&fmu, "pelvis.acc_z"));
    // A ramp input: with its slope given, every step partition sees the same signal.
    let run = |h: f64| {
        let instance = initialized(&fmu);
        let n = (0.2 / h).round() as usize;
        for k in 0..n {
            let t = k as f64 * h;
            instance.set_real(&[input], &[5.0 * t]).unwrap();
            instance.set_input_slopes(&[input], &[5.0]).unwrap();
            instance.do_step(t, h).unwrap();
        }
        instance.get_real(&[acc]).unwrap()[0]
    };
    let reference = run(1e-3);
    for h in [2e-3, 5e-3, 0.01, 0.02] {
        let value = run(h);
        assert!((value - reference).abs() <= 1e-9 * reference.abs(), "h = {h}: {value} vs {reference}");
    }
}

#[test]
fn fmu_state_round_trips_continue_bit_identically() {
    let fmu = vibration_fmu();
    let h = 1e-3;
    let reference = {
        let instance = initialized(&fmu);
        run_sine(&instance, 0, h, 2000)
    };
    let instance = initialized(&fmu);
    run_sine(&instance, 0, h, 1000);
    let bytes = instance.serialize_state().unwrap();
    let continued = run_sine(&instance, 1000, h, 1000);
    assert_eq!(bits(&continued), bits(&reference[1000..]));
    // Back to t = 1 in the same instance, and in a new instance.
    instance.restore_serialized_state(&bytes).unwrap();
    assert_eq!(bits(&run_sine(&instance, 1000, h, 1000)), bits(&reference[1000..]));
    let other = fmu.instantiate("other").unwrap();
    other.restore_serialized_state(&bytes).unwrap();
    assert_eq!(bits(&run_sine(&other, 1000, h, 1000)), bits(&reference[1000..]));
    // Corrupt bytes are refused and leave the instance as it was.
    let before = instance.serialize_state().unwrap();
    for i in (0..bytes.len()).step_by(7) {
        let mut corrupt = bytes.clone();
        corrupt[i] ^= 0x10;
        assert_eq!(instance.restore_serialized_state(&corrupt), Err(Status::Error), "byte {i}");
    }
    assert!(last_error(&instance).contains("FMU state"));
    assert_eq!(instance.restore_serialized_state(&bytes[..bytes.len() - 3]), Err(Status::Error));
    assert_eq!(instance.serialize_state().unwrap(), before);
}

#[test]
fn reset_returns_to_start_values_and_time() {
    let fmu = vibration_fmu();
    let k = vr(&fmu, "occupant.buttocks.stiffness");
    let instance = fmu.instantiate("reset").unwrap();
    instance.initialize(0.0, &[("occupant.buttocks.stiffness", 3.0e4), ("seat.type", 1.0)]).unwrap();
    let first = run_sine(&instance, 0, 1e-3, 500);
    instance.reset().unwrap();
    instance.setup_experiment(0.0, None).unwrap();
    instance.enter_initialization_mode().unwrap();
    assert_eq!(instance.get_real(&[k]).unwrap(), vec![1.0e4], "start value restored");
    instance.set_by_name("occupant.buttocks.stiffness", 3.0e4).unwrap();
    instance.set_by_name("seat.type", 1.0).unwrap();
    instance.exit_initialization_mode().unwrap();
    assert_eq!(bits(&run_sine(&instance, 0, 1e-3, 500)), bits(&first));
}

#[test]
fn instances_on_two_threads_share_nothing() {
    let fmu = vibration_fmu();
    let sequential: Vec<Vec<f64>> = [1.0, 2.0]
        .iter()
        .map(|seat| {
            let instance = fmu.instantiate("seq").unwrap();
            instance.initialize(0.0, &[("seat.type", *seat)]).unwrap();
            run_sine(&instance, 0, 1e-3, 20_000)
        })
        .collect();
    let parallel: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = [1.0, 2.0]
            .iter()
            .map(|seat| {
                let fmu = &fmu;
                s.spawn(move || {
                    let instance = fmu.instantiate("thread").unwrap();
                    instance.initialize(0.0, &[("seat.type", *seat)]).unwrap();
                    run_sine(&instance, 0, 1e-3, 20_000)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (a, b) in sequential.iter().zip(&parallel) {
        assert_eq!(bits(a), bits(b));
    }
    assert_ne!(bits(&sequential[0]), bits(&sequential[1]));
}

#[test]
fn debug_logging_follows_the_categories() {
    let fmu = vibration_fmu();
    let instance = initialized(&fmu);
    instance.do_step(0.0, 1e-3).unwrap();
    let messages = instance.take_messages();
    assert!(messages.is_empty(), "logging is off by default: {messages:?}");
    instance.set_debug_logging(true, &["logCalls"]).unwrap();
    instance.do_step(1e-3, 1e-3).unwrap();
    let messages = instance.take_messages();
    assert!(messages.iter().any(|m| m.1 == "logCalls" && m.2.contains("fmi2DoStep")), "{messages:?}");
    instance.set_debug_logging(false, &[]).unwrap();
    instance.take_messages(); // the trace of fmi2SetDebugLogging itself
    instance.do_step(2e-3, 1e-3).unwrap();
    assert!(instance.take_messages().is_empty());
    assert_eq!(instance.set_debug_logging(true, &["logNothing"]), Err(Status::Error));
    assert!(last_error(&instance).contains("unknown log category \"logNothing\""));
}

#[test]
fn two_copies_of_the_binary_in_one_process_stay_apart() {
    let (a, b) = (vibration_fmu(), vibration_fmu());
    let (ia, ib) = (initialized(&a), initialized(&b));
    let (ra, rb) = (run_sine(&ia, 0, 1e-3, 500), run_sine(&ib, 0, 1e-3, 500));
    assert_eq!(bits(&ra), bits(&rb));
}

#[test]
fn only_fmi2_symbols_are_exported() {
    let output = std::process::Command::new("nm").args(["-D", "--defined-only"]).arg(common::library()).output().expect("nm runs");
    let symbols: Vec<String> = String::from_utf8_lossy(&output.stdout).lines().filter_map(|l| l.split_whitespace().nth(2).map(String::from)).collect();
    let foreign: Vec<&String> = symbols.iter().filter(|s| !s.starts_with("fmi2")).collect();
    assert!(foreign.is_empty(), "exported non-FMI symbols: {foreign:?}");
    assert_eq!(symbols.len(), 44, "fmi2Functions.h declares 44 functions: {symbols:?}");
}

#[test]
fn unsupported_functions_answer_with_an_error_and_a_reason() {
    let fmu = vibration_fmu();
    let instance = initialized(&fmu);
    let c = instance.component;
    type Unary = unsafe extern "C" fn(*mut c_void) -> i32;
    for (name, reason) in [("fmi2EnterEventMode", "Model Exchange is not supported"), ("fmi2CancelStep", "no asynchronous step")] {
        let function: Unary = unsafe { std::mem::transmute(fmu.symbol(name).unwrap()) };
        assert_eq!(unsafe { function(c) }, Status::Error as i32);
        assert!(last_error(&instance).contains(reason), "{name}");
    }
    let vrs = [vr(&fmu, "floor.acc_z")];
    let (order, slope) = ([2], [1.0]);
    let code = unsafe { (fmu.functions.set_real_input_derivatives)(c, vrs.as_ptr(), 1, order.as_ptr(), slope.as_ptr()) };
    assert_eq!(code, Status::Error as i32);
    assert!(last_error(&instance).contains("order 2"));
    let acc = [vr(&fmu, "pelvis.acc_z")];
    assert_eq!(instance.set_input_slopes(&acc, &[1.0]), Err(Status::Error), "slope of an output");
    instance.do_step(0.0, 1e-3).unwrap();
}

/// A multibody state serialized in one instance continues bit-identically in a
/// fresh one, which settles its own occupant from the restored parameters;
/// the live comfort outputs continue with it.
#[test]
fn multibody_state_restores_in_a_fresh_instance_with_its_comfort_history() {
    let fmu = vibration_fmu();
    let outputs = [vr(&fmu, "pelvis.acc_z"), vr(&fmu, "spine.L3L4.force_z"), vr(&fmu, "comfort.a_w"), vr(&fmu, "comfort.pelvis.vdv")];
    let instance = fmu.instantiate("multibody").unwrap();
    instance.initialize(0.0, &[("occupant.model", 2.0), ("seat.type", 2.0)]).unwrap();
    let h = 5e-3;
    let input = vr(&fmu, "floor.acc_z");
    let drive = |instance: &seatcomfort::importer::Instance, k0: usize, n: usize| -> Vec<f64> {
        (k0..k0 + n)
            .flat_map(|k| {
                let t = k as f64 * h;
                instance.set_real(&[input], &[2.0 * (2.0 * std::f64::consts::PI * 3.5 * t).sin()]).unwrap();
                instance.do_step(t, h).unwrap();
                instance.get_real(&outputs).unwrap()
            })
            .collect()
    };
    drive(&instance, 0, 200);
    let bytes = instance.serialize_state().unwrap();
    let continued = drive(&instance, 200, 100);
    let other = fmu.instantiate("fresh").unwrap();
    other.restore_serialized_state(&bytes).unwrap();
    assert_eq!(bits(&drive(&other, 200, 100)), bits(&continued));
    assert!(continued[continued.len() - 2] > 0.1, "comfort.a_w has a history");
}

#[test]
fn a_discarded_multibody_step_keeps_the_state_it_started_from() {
    let fmu = vibration_fmu();
    let outputs = [vr(&fmu, "pelvis.acc_z"), vr(&fmu, "spine.L3L4.force_z"), vr(&fmu, "comfort.a_w")];
    let h = 5e-3;
    let start = |name| {
        let instance = fmu.instantiate(name).unwrap();
        instance.initialize(0.0, &[("occupant.model", 2.0), ("seat.type", 2.0)]).unwrap();
        run_sine(&instance, 0, h, 100);
        instance
    };
    let (tried, untried) = (start("tried"), start("untried"));
    let saved = tried.serialize_state().unwrap();
    // 100 g upwards for a second drives the pelvis through the cushion.
    for instance in [&tried, &untried] {
        instance.set_real(&[vr(&fmu, "floor.acc_z")], &[1000.0]).unwrap();
    }
    assert_eq!(tried.do_step(100.0 * h, 1.0), Err(Status::Discard));
    let reason = last_discard(&tried);
    assert!(reason.contains("state kept at t = 0.5") && reason.contains("fell through the seat"), "{reason}");
    let kept = untried.get_real(&outputs).unwrap();
    assert_eq!(bits(&tried.get_real(&outputs).unwrap()), bits(&kept), "outputs of the state kept, at the input set");
    // An importer goes back to the state it saved and steps on.
    tried.restore_serialized_state(&saved).unwrap();
    assert_eq!(bits(&run_sine(&tried, 100, h, 100)), bits(&run_sine(&untried, 100, h, 100)));
}

fn last_discard(instance: &Instance) -> String {
    let messages = instance.take_messages();
    messages.iter().rev().find(|m| m.0 == Status::Discard).map(|m| m.2.clone()).unwrap_or_default()
}
