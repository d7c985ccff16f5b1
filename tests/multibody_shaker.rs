//! The multibody occupant on the thesis's shaker through the packaged FMU:
//! the targets it meets today are held here; `seatcomfort shaker` prints all.

#[allow(dead_code)]
mod common;

use seatcomfort::analysis::validation::{checks, shake_multibody, SEATS};

/// Targets of the issue list the model meets; the others are reported by the
/// shaker command and in the model documentation.
const MET: [&str; 6] = [
    "seat-to-pelvis: one peak in 6.5-9 Hz",
    "L3-L4 peak compression within 25 % of 581 N",
    "seat-to-pelvis: peak in 3-4 Hz",
    "seat-to-head: peak in 3-4 Hz",
    "L3-L4 peak compression within 25 % of 852 N",
    "L3-L4 peak shear within a factor 2 of 147 N (posterior)",
];

#[test]
fn the_multibody_occupant_meets_the_thesis_targets_it_is_held_to() {
    let fmu = common::vibration_fmu();
    let rigid = shake_multibody(&fmu, &SEATS[0], &[]).expect("rigid seat sweep");
    let car = shake_multibody(&fmu, &SEATS[1], &[]).expect("car seat sweep");
    let all = checks(&rigid, &car);
    for c in &all {
        println!("{:>9} {:<62} {:<44} {}", c.seat, c.target, c.model, c.met);
    }
    for target in MET {
        let c = all.iter().find(|c| c.target == target).unwrap_or_else(|| panic!("no check {target}"));
        assert!(c.met, "{} seat: {target}: {}", c.seat, c.model);
    }
}

/// Every occurrence's first number after `"key":` in the targets file.
fn numbers(json: &str, key: &str) -> Vec<f64> {
    json.match_indices(&format!("\"{key}\":"))
        .map(|(i, m)| {
            let rest = json[i + m.len()..].trim_start().trim_start_matches('[');
            rest.split([',', '}', ']']).next().unwrap().trim().parse().unwrap_or_else(|e| panic!("{key}: {e}"))
        })
        .collect()
}

#[test]
fn seat_targets_are_the_thesis_targets() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/reference/thesis-targets.json");
    let json = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(numbers(&json, "compression_N")[..2], [SEATS[0].l3l4_compression_n, SEATS[1].l3l4_compression_n]);
    assert_eq!(numbers(&json, "shear_N")[..2], [SEATS[0].l3l4_shear_n, SEATS[1].l3l4_shear_n]);
    let madymo: Vec<f64> = SEATS.iter().flat_map(|s| s.madymo_frequency_score).collect();
    assert_eq!(numbers(&json, "freq")[..6], madymo[..]);
    assert_eq!(numbers(&json, "two_75kg_volunteers")[0], SEATS[0].volunteer_peak_hz[0]);
}
