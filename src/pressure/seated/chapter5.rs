//! The thesis's Chapter 5 load cases (§5.4–5.6) and its numbers: the
//! reference model on the rigid surface, the soft cushion of the parameter
//! study, tissue stiffness ÷10 and ×10 on the rigid surface, and the pelvis
//! tilted 5° backwards on the rigid surface.

use super::{Seat, SeatedCase, SeatedResult};
use crate::pressure::buttocks::{ButtocksGeometry, ButtocksParameters};
use crate::pressure::mesh::ElementKind;

/// A case of the study with its label.
pub struct Chapter5Case {
    pub label: &'static str,
    pub case: SeatedCase,
}

/// The five cases at element size `size` (m), for the occupant `anatomy`.
pub fn chapter5_cases(size: f64, kind: ElementKind, anatomy: ButtocksParameters) -> Vec<Chapter5Case> {
    let occupant_on = |seat| SeatedCase { geometry: ButtocksGeometry::new(anatomy), ..SeatedCase::reference(seat, size, kind) };
    let rigid = occupant_on(Seat::RigidPlane);
    let with = |label, case| Chapter5Case { label, case };
    vec![
        with("rigid", rigid.clone()),
        with("soft_cushion", occupant_on(Seat::parameter_study_cushion())),
        with(
            "tissue_x0.1",
            SeatedCase {
                tissue_stiffness_factor: 0.1,
                ..rigid.clone()
            },
        ),
        with(
            "tissue_x10",
            SeatedCase {
                tissue_stiffness_factor: 10.0,
                ..rigid.clone()
            },
        ),
        with(
            "pelvis_tilt_5deg",
            SeatedCase {
                pelvis_tilt_backward_rad: 5f64.to_radians(),
                ..rigid
            },
        ),
    ]
}

/// A model number and the thesis's, for a report line.
pub struct Comparison {
    pub metric: &'static str,
    pub unit: &'static str,
    pub model: f64,
    /// Thesis value, or `None` where the thesis gives none.
    pub thesis: Option<&'static str>,
}

/// Thesis numbers (case, metric, value): §5.6.1–5.6.3, Figs. 5.7, 5.9, 5.10.
const THESIS: [(&str, &str, &str); 13] = [
    ("rigid", "max pressure", "57"),
    ("rigid", "max |AP shear|", "19.5"),
    ("rigid", "von Mises under tuberosities", "40-50"),
    ("rigid", "von Mises near coccyx", "105"),
    ("soft_cushion", "max pressure / rigid", "39"),
    ("soft_cushion", "mean pressure / rigid", "80"),
    ("soft_cushion", "contact area / rigid", "123"),
    ("soft_cushion", "max |AP shear|", "6.3"),
    ("tissue_x0.1", "max pressure / rigid", "160"),
    ("tissue_x0.1", "mean pressure / rigid", "98"),
    ("tissue_x0.1", "contact area / rigid", "120"),
    ("tissue_x10", "max pressure / rigid", "110"),
    ("pelvis_tilt_5deg", "max |AP shear|", "15.6"),
];

/// Metrics of `result` next to the thesis's for case `label`; ratios (%)
/// against `rigid`, the reference model on the rigid surface (§5.6.2).
pub fn compare(label: &str, result: &SeatedResult, rigid: &SeatedResult) -> Vec<Comparison> {
    let ratio = |a: f64, b: f64| 100.0 * a / b;
    let rows = [
        ("max pressure", "kPa", result.max_pressure / 1e3),
        ("max nodal pressure", "kPa", result.peak_nodal_pressure / 1e3),
        (
            "max pressure / rigid",
            "%",
            ratio(result.max_pressure, rigid.max_pressure),
        ),
        (
            "mean pressure / rigid",
            "%",
            ratio(result.mean_pressure, rigid.mean_pressure),
        ),
        (
            "contact area / rigid",
            "%",
            ratio(result.contact_area, rigid.contact_area),
        ),
        ("max |AP shear|", "kPa", result.peak_shear_ap() / 1e3),
        ("max AP shear (forward)", "kPa", result.max_shear_ap / 1e3),
        ("min AP shear", "kPa", result.min_shear_ap / 1e3),
        ("SPD", "%", result.spd_percent),
        (
            "von Mises under tuberosities",
            "kPa",
            result.peak_von_mises_under_tuberosities / 1e3,
        ),
        (
            "von Mises near coccyx",
            "kPa",
            result.peak_von_mises_near_coccyx / 1e3,
        ),
    ];
    rows.into_iter()
        .map(|(metric, unit, model)| Comparison {
            metric,
            unit,
            model,
            thesis: THESIS
                .iter()
                .find(|t| (t.0, t.1) == (label, metric))
                .map(|t| t.2),
        })
        .collect()
}
