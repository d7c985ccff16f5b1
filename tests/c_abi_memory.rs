//! Instance churn through the C ABI must not leak. Its own test binary: the
//! check reads the process's resident memory, which tests running on other
//! threads of a shared binary would change.

#[allow(dead_code)] // shared with the other C-ABI tests, which use all of it
mod common;

use common::{run_sine, vibration_fmu};

fn resident_kib() -> usize {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    let line = status.lines().find(|l| l.starts_with("VmRSS:")).unwrap();
    line.split_whitespace().nth(1).unwrap().parse().unwrap()
}

#[test]
fn many_instantiate_free_cycles_do_not_grow_memory() {
    let fmu = vibration_fmu();
    let cycle = || {
        let instance = fmu.instantiate("test").unwrap();
        instance.initialize(0.0, &[]).unwrap();
        run_sine(&instance, 0, 1e-3, 10);
        let _ = instance.serialize_state().unwrap();
    };
    for _ in 0..2000 {
        cycle();
    }
    let before = resident_kib();
    for _ in 0..20_000 {
        cycle();
    }
    let growth = resident_kib().saturating_sub(before);
    assert!(growth < 2048, "resident memory grew by {growth} KiB over 20000 cycles");
}
