//! A shaker experiment through an FMU's C ABI, as thesis §3.2 ran it on
//! volunteers: a vertical acceleration drives the floor input, named outputs
//! are recorded at every communication point (200 Hz, the thesis's sample
//! rate, by default; the FMU picks its own internal steps), and frequency
//! responses are estimated for chosen (input, output) pairs.

use super::frf::{estimate_frf, FrequencyResponse, Overlap};
use crate::importer::Instance;

/// The floor (shaker platform) acceleration input of the vibration FMUs.
pub const FLOOR_ACCELERATION: &str = "floor.acc_z";
/// The acceleration between seat cushion and buttocks (the thesis's sitbar),
/// output by FMUs that model the seat.
/// Thesis §3.2: the accelerations were sampled at 200 Hz.
pub const THESIS_SAMPLE_RATE_HZ: f64 = 200.0;

/// Signals sampled at the communication points.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeSeries {
    pub time_s: Vec<f64>,
    pub names: Vec<String>,
    /// One column per name, each as long as `time_s`.
    pub columns: Vec<Vec<f64>>,
}

impl TimeSeries {
    pub fn column(&self, name: &str) -> Result<&[f64], String> {
        let i = self.names.iter().position(|n| n == name).ok_or_else(|| format!("no recorded signal {name} (have {:?})", self.names))?;
        Ok(&self.columns[i])
    }

    /// The rate of the (evenly spaced) samples.
    pub fn sample_rate_hz(&self) -> f64 {
        (self.time_s.len() - 1) as f64 / (self.time_s[self.time_s.len() - 1] - self.time_s[0])
    }
}

/// Run `steps` communication steps of `step_s` from t = 0 with the input
/// `input_vr` following `signal`: at each point its value and the chord slope
/// to the next point, so the FMU sees the piecewise-linear interpolation of
/// the samples. That hold scales the input spectrum by sinc²(f·step): a
/// response estimated from the samples reads 1 % low at 11 Hz with 5 ms
/// steps (0.04 % with 1 ms). `record(k, outputs)` gets the outputs at every
/// point `t_k = k · step_s`, k = 0 … steps, read after the input is set.
pub fn drive(
    instance: &Instance,
    input_vr: u32,
    signal: &dyn Fn(f64) -> f64,
    step_s: f64,
    steps: usize,
    output_vrs: &[u32],
    between_steps: InputBetweenSteps,
    record: &mut dyn FnMut(usize, &[f64]),
) -> Result<(), String> {
    for k in 0..=steps {
        let t = k as f64 * step_s;
        let fail = |s| instance.failure(&format!("communication point t = {t}"), s);
        let value = signal(t);
        instance.set_real(&[input_vr], &[value]).map_err(fail)?;
        record(k, &instance.get_real(output_vrs).map_err(fail)?);
        if k < steps {
            let slope = match between_steps {
                InputBetweenSteps::Linear => (signal(t + step_s) - value) / step_s,
                InputBetweenSteps::Held => 0.0,
            };
            instance.set_input_slopes(&[input_vr], &[slope]).map_err(fail)?;
            instance.do_step(t, step_s).map_err(fail)?;
        }
    }
    Ok(())
}

/// One experiment: `signal` on the `input` variable for `duration_s`, recording
/// `outputs` every `step_s`.
pub struct ShakerTest<'s> {
    pub signal: &'s dyn Fn(f64) -> f64,
    pub input: String,
    pub outputs: Vec<String>,
    pub duration_s: f64,
    pub step_s: f64,
    /// How the input runs between communication points: a straight line (value
    /// and slope, as this crate's FMUs can interpolate) or held.
    pub between_steps: InputBetweenSteps,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputBetweenSteps {
    Linear,
    Held,
}

impl<'s> ShakerTest<'s> {
    /// `signal` as floor acceleration, recorded at the thesis's 200 Hz.
    pub fn new(signal: &'s dyn Fn(f64) -> f64, duration_s: f64, outputs: &[&str]) -> ShakerTest<'s> {
        ShakerTest {
            signal,
            input: FLOOR_ACCELERATION.to_string(),
            outputs: outputs.iter().map(|s| s.to_string()).collect(),
            duration_s,
            step_s: 1.0 / THESIS_SAMPLE_RATE_HZ,
            between_steps: InputBetweenSteps::Linear,
        }
    }

    /// Drive an initialized `instance` from t = 0; the series holds the input
    /// (under its variable name) and every output.
    pub fn run(&self, instance: &Instance) -> Result<TimeSeries, String> {
        let input_vr = instance.fmu.value_reference(&self.input)?;
        let output_vrs = self.outputs.iter().map(|name| instance.fmu.value_reference(name)).collect::<Result<Vec<u32>, String>>()?;
        let steps = (self.duration_s / self.step_s).round() as usize;
        let mut columns = vec![Vec::new(); self.outputs.len() + 1];
        let mut time_s = Vec::with_capacity(steps + 1);
        drive(instance, input_vr, self.signal, self.step_s, steps, &output_vrs, self.between_steps, &mut |k, values| {
            let t = k as f64 * self.step_s;
            time_s.push(t);
            columns[0].push((self.signal)(t));
            columns[1..].iter_mut().zip(values).for_each(|(c, v)| c.push(*v));
        })?;
        let names = std::iter::once(self.input.clone()).chain(self.outputs.iter().cloned()).collect();
        Ok(TimeSeries { time_s, names, columns })
    }
}

/// H₁ and coherence of each `(input, output)` pair of recorded signals, on
/// Welch segments of `segment_length` samples.
pub fn frequency_responses(series: &TimeSeries, pairs: &[(&str, &str)], segment_length: usize, overlap: Overlap) -> Result<Vec<FrequencyResponse>, String> {
    pairs
        .iter()
        .map(|(input, output)| estimate_frf(series.column(input)?, series.column(output)?, series.sample_rate_hz(), segment_length, overlap))
        .collect()
}
