//! Calibration of the multibody occupant against the Chapter 3–4 targets, as
//! the thesis tuned its muscle stiffness to the volunteers (§4.2.3): a
//! seeded random search over factors on the soft-tissue, muscle and spinal
//! constants, each set run through the packaged FMU on both seats and scored
//! by the targets it meets ([`validation::checks`]) and its §7.3 frequency
//! scores, each of which should beat (or tie) the thesis's MADYMO model's.
//! A set must also keep the thesis's Table 6.2 finding that an undamped soft
//! suspension (k = 10⁴ N/m) lowers a_w below the rigidly mounted seat's:
//! too little trunk damping lets that variant's 1.6 Hz resonance throw the
//! occupant about. Half the samples explore the ranges (log-uniform), half
//! perturb the two best sets found so far; a search around a given set only
//! perturbs.
//!
//! The factors are the FMU's `occupant.*_factor` parameters, relative to the
//! constants in the model's parameter table, so a search from the current
//! constants can be rerun and its result read as corrections to them.

use super::parallel;
use super::validation::{self, SEATS, TABLE_6_2};
use crate::importer::Fmu;
use crate::random::Rng;

/// The searched FMU parameters and their ranges.
pub const FACTORS: [(&str, (f64, f64)); 13] = [
    ("occupant.buttocks.stiffness_factor", (0.5, 2.0)),
    ("occupant.buttocks.depth_scale_factor", (0.6, 1.6)),
    ("occupant.buttocks.damping_factor", (0.3, 3.0)),
    ("occupant.back.stiffness_factor", (0.5, 2.0)),
    ("occupant.muscle.lumbar_factor", (0.3, 2.0)),
    ("occupant.muscle.thoracic_factor", (0.3, 2.0)),
    ("occupant.muscle.neck_factor", (0.5, 6.0)),
    ("occupant.spine.bending_factor", (0.5, 2.0)),
    ("occupant.spine.rotational_damping_factor", (0.5, 2.0)),
    ("occupant.trunk.damping_factor", (0.1, 2.0)),
    ("occupant.muscle.trunk_factor", (0.2, 3.0)),
    ("occupant.hands.lap_stiffness_factor", (0.1, 3.0)),
    ("occupant.spine.shear_factor", (0.2, 2.0)),
];

/// Spread (natural log) of a perturbation around a good set.
const PERTURBATION: f64 = 0.15;

/// One evaluated parameter set.
#[derive(Clone, Debug)]
pub struct Candidate {
    pub factors: [f64; FACTORS.len()],
    /// Targets of [`validation::checks`] met, of all.
    pub met: usize,
    pub targets: usize,
    /// §7.3 frequency scores, rigid seat then car seat (pelvis, T1, head), %.
    pub scores: [f64; 6],
    /// a_w (pelvis, m/s²) of Table 6.2's reference and undamped 10⁴ N/m suspension.
    pub suspension_a_w: [f64; 2],
}

impl Candidate {
    /// Whether the soft suspension lowers a_w, as in thesis Table 6.2.
    pub fn keeps_suspension_trend(&self) -> bool {
        self.suspension_a_w[1] < self.suspension_a_w[0]
    }

    /// How many of the six §7.3 scores beat or tie the MADYMO model's, at
    /// the thesis's precision (whole per cent).
    pub fn scores_beating_madymo(&self) -> usize {
        let madymo = SEATS.iter().flat_map(|s| s.madymo_frequency_score);
        self.scores.iter().zip(madymo).filter(|(ours, theirs)| ours.round() >= *theirs).count()
    }

    /// Targets met and MADYMO scores beaten count alike (the issue asks for
    /// both); the mean score (below 1) breaks ties; a set that breaks the
    /// suspension trend ranks below every one that keeps it.
    pub fn objective(&self) -> f64 {
        let penalty = if self.keeps_suspension_trend() { 0.0 } else { (self.targets + self.scores.len()) as f64 + 1.0 };
        (self.met + self.scores_beating_madymo()) as f64 + self.scores.iter().sum::<f64>() / 600.0 - penalty
    }
}

/// The shaker runs on both seats and the a_w of the two suspension variants
/// for `factors`, each run in its own FMU instance, two at a time.
pub fn evaluate(fmu: &Fmu, factors: [f64; FACTORS.len()]) -> Result<Candidate, String> {
    let parameters: Vec<(&str, f64)> = FACTORS.iter().zip(factors).map(|((name, _), f)| (*name, f)).collect();
    let jobs = parallel::default_jobs();
    let shake = |i: usize| validation::shake_multibody(fmu, &SEATS[i], &parameters).map_err(|e| format!("{} seat sweep: {e}", SEATS[i].name));
    let mut shaken = parallel::map(SEATS.len(), jobs, shake).into_iter();
    let (rigid, car) = (shaken.next().expect("rigid seat")?, shaken.next().expect("car seat")?);
    let checks = validation::checks(&rigid, &car);
    let [a, b, c] = rigid.frequency_scores(&SEATS[0]);
    let [d, e, f] = car.frequency_scores(&SEATS[1]);
    let a_w = |name: &str| -> Result<f64, String> {
        let variant = TABLE_6_2.iter().find(|v| v.name == name).ok_or_else(|| format!("no Table 6.2 variant {name}"))?;
        Ok(validation::comfort_of_variant_with(fmu, variant, &parameters).map_err(|e| format!("Table 6.2 {name}: {e}"))?[0])
    };
    let suspension = ["Reference", "Suspensionk10-"];
    let suspension_a_w = parallel::map(suspension.len(), jobs, |i| a_w(suspension[i])).into_iter().collect::<Result<Vec<_>, _>>()?;
    Ok(Candidate {
        factors,
        met: checks.iter().filter(|c| c.met).count(),
        targets: checks.len(),
        scores: [a, b, c, d, e, f],
        suspension_a_w: [suspension_a_w[0], suspension_a_w[1]],
    })
}

/// `samples` sets from `seed`, `around` first (`None`: the current
/// constants, all factors 1, and the ranges explored too); `report` sees each
/// evaluated set (a set whose run fails is reported and skipped). Returns the
/// sets, best first.
pub fn search(fmu: &Fmu, samples: usize, seed: u64, around: Option<[f64; FACTORS.len()]>, mut report: impl FnMut(usize, &Result<Candidate, String>)) -> Vec<Candidate> {
    let mut rng = Rng::new(seed);
    let mut found: Vec<Candidate> = Vec::new();
    let start = around.unwrap_or([1.0; FACTORS.len()]);
    let explored = if around.is_some() { 0 } else { samples / 2 };
    for k in 0..samples {
        let factors = if k == 0 {
            start
        } else if k < explored || (found.is_empty() && around.is_none()) {
            FACTORS.map(|(_, (lo, hi))| (lo.ln() + 0.5 * (rng.uniform() + 1.0) * (hi / lo).ln()).exp())
        } else {
            // The two best sets so far, or the start while none ran.
            let base = found.get((k % 2).min(found.len().saturating_sub(1))).map_or(start, |c| c.factors);
            std::array::from_fn(|i| {
                let (lo, hi) = FACTORS[i].1;
                (base[i] * (PERTURBATION * rng.uniform() * 3f64.sqrt()).exp()).clamp(lo, hi)
            })
        };
        let result = evaluate(fmu, factors);
        report(k, &result);
        if let Ok(candidate) = result {
            found.push(candidate);
            found.sort_by(|a, b| b.objective().total_cmp(&a.objective()));
        }
    }
    found
}
