//! Vibration drives pressure, as thesis §7.6 recommends: the
//! HumanSeatVibration FMU (multibody occupant on the rigid or the standard
//! car seat) under the Chapter 4 swept sine; its seat-surface acceleration
//! drives the ButtocksPressure FMU step by step. On the car seat the sweep
//! excites the occupant's 4 Hz resonance to 1.5 g at the seat surface, past
//! the quasi-static pressure model's range (it would lift off); the rigid
//! seat's surface follows the shaker (0.4 g). The coupling is one-way (the pressure
//! model does not act back on the vibration model), so the two run in
//! cascade at the same communication points.

use super::shaker::{ShakerTest, THESIS_SAMPLE_RATE_HZ};
use super::sweep::Sweep;
use crate::importer::Fmu;
use crate::models::buttocks_pressure::MAX_ACC_Z_RANGE as MAX_SEAT_ACCELERATION;

/// The vibration FMU's output that drives the pressure FMU's `seat.acc_z`.
pub const SEAT_ACCELERATION: &str = "seat.surface.acc_z";
/// Pressure outputs recorded over time.
pub const RECORDED: [&str; 4] = ["pressure.max", "contact.area", "shear.max", "shear.min"];

/// Time series of the coupled run at the thesis's 200 Hz.
pub struct CoupledRun {
    pub time_s: Vec<f64>,
    pub sweep_frequency_hz: Vec<f64>,
    pub seat_acc_z: Vec<f64>,
    /// One column per [`RECORDED`] output.
    pub pressure: Vec<Vec<f64>>,
    /// Wall time of the pressure FMU's initialization and the median of its
    /// communication steps (set input, fmi2DoStep, get outputs) (s).
    pub initialization_s: f64,
    pub step_median_s: f64,
}

/// Runs the sweep through `vibration` on seat `seat_type` (1 rigid, 2
/// standard car seat), then `pressure` on its seat
/// acceleration; `pressure_parameters` go to the pressure FMU, whose
/// sampled acceleration range is widened to the run's largest |a| (+1 %).
pub fn run(vibration: &Fmu, pressure: &Fmu, seat_type: f64, pressure_parameters: &[(&str, f64)]) -> Result<CoupledRun, String> {
    let sweep = Sweep::thesis();
    let signal = |t| sweep.acceleration(t);
    let shaker = vibration.instantiate("coupled-vibration")?;
    shaker.initialize(0.0, &[("occupant.model", 2.0), ("seat.type", seat_type)])?;
    let record = ShakerTest::new(&signal, sweep.duration_s, &[SEAT_ACCELERATION]).run(&shaker)?;
    let seat_acc_z = record.column(SEAT_ACCELERATION)?.to_vec();
    let (k, largest) = seat_acc_z.iter().enumerate().fold((0, 0.0f64), |m, (k, a)| if a.abs() > m.1 { (k, a.abs()) } else { m });
    if largest > MAX_SEAT_ACCELERATION {
        return Err(format!(
            "the seat acceleration reaches {largest:.1} m/s2 at {:.1} Hz of the sweep: beyond the {MAX_SEAT_ACCELERATION} m/s2 \
             the quasi-static pressure model samples (the occupant would nearly lift off)",
            sweep.frequency_hz(record.time_s[k])
        ));
    }

    let start = std::time::Instant::now();
    let instance = pressure.instantiate("coupled-pressure")?;
    let mut parameters = vec![("input.acc_z_range", 1.01 * largest), ("input.acc_z_samples", 2.0), ("input.tilt_range", 0.0)];
    parameters.extend_from_slice(pressure_parameters);
    instance.initialize(0.0, &parameters)?;
    let initialization_s = start.elapsed().as_secs_f64();
    let input = pressure.value_reference("seat.acc_z")?;
    let outputs: Vec<u32> = RECORDED.iter().map(|n| pressure.value_reference(n)).collect::<Result<_, _>>()?;
    let h = 1.0 / THESIS_SAMPLE_RATE_HZ;
    let mut columns = vec![Vec::with_capacity(seat_acc_z.len()); RECORDED.len()];
    let mut step_s = Vec::with_capacity(seat_acc_z.len());
    for (k, &a) in seat_acc_z.iter().enumerate() {
        let start = std::time::Instant::now();
        instance.set_real(&[input], &[a]).map_err(|s| instance.failure("fmi2SetReal seat.acc_z", s))?;
        if k > 0 {
            instance.do_step((k - 1) as f64 * h, h).map_err(|s| instance.failure("fmi2DoStep", s))?;
        }
        let values = instance.get_real(&outputs).map_err(|s| instance.failure("fmi2GetReal", s))?;
        columns.iter_mut().zip(values).for_each(|(c, v)| c.push(v));
        step_s.push(start.elapsed().as_secs_f64());
    }
    step_s.sort_by(f64::total_cmp);
    Ok(CoupledRun {
        sweep_frequency_hz: record.time_s.iter().map(|&t| sweep.frequency_hz(t)).collect(),
        time_s: record.time_s,
        seat_acc_z,
        pressure: columns,
        initialization_s,
        step_median_s: step_s[step_s.len() / 2],
    })
}

/// Statistics of one frequency band of the sweep.
pub struct Band {
    pub f_low_hz: f64,
    pub f_high_hz: f64,
    /// Range (max − min) of each [`RECORDED`] output in the band.
    pub range: [f64; 4],
    /// R.m.s. rate of change of the maximum pressure (Pa/s), the comfort
    /// correlate thesis §1.1.1 cites.
    pub max_pressure_rate_rms: f64,
}

/// The run cut into bands of the sweep frequency between `edges_hz`.
pub fn bands(run: &CoupledRun, edges_hz: &[f64]) -> Vec<Band> {
    let dt = run.time_s[1] - run.time_s[0];
    edges_hz
        .windows(2)
        .map(|w| {
            let inside: Vec<usize> = (1..run.time_s.len())
                .filter(|&k| (w[0]..w[1]).contains(&run.sweep_frequency_hz[k]))
                .collect();
            let range = std::array::from_fn(|i| {
                let values = inside.iter().map(|&k| run.pressure[i][k]);
                let (lo, hi) = values.fold((f64::MAX, f64::MIN), |(lo, hi), v| (lo.min(v), hi.max(v)));
                if inside.is_empty() { 0.0 } else { hi - lo }
            });
            let rates = inside.iter().map(|&k| ((run.pressure[0][k] - run.pressure[0][k - 1]) / dt).powi(2));
            let max_pressure_rate_rms = (rates.sum::<f64>() / inside.len().max(1) as f64).sqrt();
            Band { f_low_hz: w[0], f_high_hz: w[1], range, max_pressure_rate_rms }
        })
        .collect()
}
