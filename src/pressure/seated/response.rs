//! The settled occupant's seat pressure as a function of the seat frame's
//! vertical acceleration and of the pelvis tilt, for a co-simulation step
//! that must cost microseconds where a solve costs seconds.
//!
//! Quasi-statically, a seat frame accelerating upwards at `a` loads the
//! seated body as gravity `g + a` would: every weight times the load factor
//! `n = 1 + a/g`. [`SeatResponse::build`] settles the occupant (`n = 1`),
//! then continues the Newton solution from that equilibrium, with its
//! contact and friction history, up to `n = 1 + a_max/g` and, from the
//! settled state again, down to `1 − a_max/g`, sampling the outputs at
//! equally spaced accelerations; a third continuation turns the pelvis
//! from its settled tilt to the edge of the tilt range. [`SeatResponse::at`]
//! interpolates linearly in the acceleration and adds the tilt change times
//! the sampled tilt slope. The error of both against direct continuations
//! is measured by `seatcomfort pressure-response` and tested.
//!
//! Each sample continues from the settled state, so the response is that of
//! an occupant who settled at rest and then feels the acceleration
//! (friction and contact history included), not of one loaded from zero.

use super::sensors::SENSORS;
use super::{SeatedCase, SeatedResult, SettleError, Settled, GRAVITY};
use crate::pressure::solver::SolveError;

/// Outputs of the pressure model at one input.
#[derive(Clone, Debug, PartialEq)]
pub struct PressureOutputs {
    /// Largest sensor reading of the mat (Pa), see [`SeatedResult::max_pressure`].
    pub max_pressure: f64,
    /// Largest nodal pressure (Pa), see [`SeatedResult::peak_nodal_pressure`].
    pub peak_nodal_pressure: f64,
    pub mean_pressure: f64,
    pub contact_area: f64,
    pub spd_percent: f64,
    /// Largest forward and backward (most negative) AP interface shear (Pa).
    pub max_shear: f64,
    pub min_shear: f64,
    pub von_mises_under_tuberosities: f64,
    pub von_mises_near_coccyx: f64,
    /// Vertical force of the seat on the body (N).
    pub seat_force: f64,
    /// Centre of pressure `(x, y)` (m).
    pub centre_of_pressure: [f64; 2],
    /// The 16 × 16 pressure mat (Pa), `map[row * 16 + column]`.
    pub map: Vec<f64>,
}

/// Scalar outputs before the map in [`PressureOutputs::to_vec`].
const SCALARS: usize = 12;

impl PressureOutputs {
    pub fn of(settled: &Settled) -> Self {
        let (r, mat): (SeatedResult, _) = settled.result_with_mat();
        Self {
            max_pressure: r.max_pressure,
            peak_nodal_pressure: r.peak_nodal_pressure,
            mean_pressure: r.mean_pressure,
            contact_area: r.contact_area,
            spd_percent: r.spd_percent,
            max_shear: r.max_shear_ap,
            min_shear: r.min_shear_ap,
            von_mises_under_tuberosities: r.peak_von_mises_under_tuberosities,
            von_mises_near_coccyx: r.peak_von_mises_near_coccyx,
            seat_force: r.contact_force.z,
            centre_of_pressure: r.centre_of_pressure,
            map: mat.pressure,
        }
    }

    /// All zero, with a mat of `cells` sensors (before any solve).
    pub fn of_zero(cells: usize) -> Self {
        Self::from_slice(&vec![0.0; SCALARS + cells])
    }

    fn to_vec(&self) -> Vec<f64> {
        let mut v = vec![
            self.max_pressure,
            self.mean_pressure,
            self.contact_area,
            self.spd_percent,
            self.max_shear,
            self.min_shear,
            self.von_mises_under_tuberosities,
            self.von_mises_near_coccyx,
            self.seat_force,
            self.centre_of_pressure[0],
            self.centre_of_pressure[1],
            self.peak_nodal_pressure,
        ];
        v.extend_from_slice(&self.map);
        v
    }

    fn from_slice(v: &[f64]) -> Self {
        Self {
            max_pressure: v[0],
            mean_pressure: v[1],
            contact_area: v[2],
            spd_percent: v[3],
            max_shear: v[4],
            min_shear: v[5],
            von_mises_under_tuberosities: v[6],
            von_mises_near_coccyx: v[7],
            seat_force: v[8],
            centre_of_pressure: [v[9], v[10]],
            peak_nodal_pressure: v[11],
            map: v[SCALARS..].to_vec(),
        }
    }
}

/// Sampled response; see the module documentation.
#[derive(Clone, Debug)]
pub struct SeatResponse {
    /// Sampled seat-frame accelerations (m/s², up positive), ascending.
    pub acc_z: Vec<f64>,
    samples: Vec<Vec<f64>>,
    /// Settled backward pelvis tilt (rad) and the half-width of the tilt
    /// input's range (rad).
    pub tilt: f64,
    pub tilt_range: f64,
    /// Change of the outputs per radian of tilt at rest.
    per_tilt: Vec<f64>,
}

/// How the response is sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResponseRange {
    /// Largest seat-frame acceleration magnitude (m/s², below g).
    pub acc_z: f64,
    /// Samples on each side of rest.
    pub samples_per_side: usize,
    /// Largest tilt change from the settled tilt (rad); 0 fixes the tilt.
    pub tilt: f64,
}

impl SeatResponse {
    /// Settles `case` and samples its response over `range`.
    pub fn build(case: &SeatedCase, range: ResponseRange) -> Result<Self, SettleError> {
        let mut settled = case.settle()?;
        Ok(Self::sample(&mut settled, range)?)
    }

    /// Samples the response of `settled` (at rest) over `range`; `settled`
    /// ends at rest again.
    pub fn sample(settled: &mut Settled, range: ResponseRange) -> Result<Self, SolveError> {
        let rest = settled.save();
        let at_rest = PressureOutputs::of(settled).to_vec();
        let n = range.samples_per_side.max(1);
        let step = range.acc_z / n as f64;
        let mut branch = |sign: f64| -> Result<Vec<(f64, Vec<f64>)>, SolveError> {
            settled.restore(&rest);
            (1..=n)
                .map(|k| {
                    let acc = sign * step * k as f64;
                    settled.load_to(1.0 + acc / GRAVITY)?;
                    Ok((acc, PressureOutputs::of(settled).to_vec()))
                })
                .collect()
        };
        let (up, down) = if range.acc_z > 0.0 {
            (branch(1.0)?, branch(-1.0)?)
        } else {
            (Vec::new(), Vec::new())
        };
        let mut points: Vec<(f64, Vec<f64>)> = down.into_iter().rev().collect();
        points.push((0.0, at_rest.clone()));
        points.extend(up);
        settled.restore(&rest);
        let tilt = settled.case.pelvis_tilt_backward_rad;
        let per_tilt = if range.tilt > 0.0 {
            settled.tilt_to(tilt + range.tilt)?;
            let tilted = PressureOutputs::of(settled).to_vec();
            settled.restore(&rest);
            tilted.iter().zip(&at_rest).map(|(t, r)| (t - r) / range.tilt).collect()
        } else {
            vec![0.0; at_rest.len()]
        };
        let (acc_z, samples) = points.into_iter().unzip();
        Ok(Self {
            acc_z,
            samples,
            tilt,
            tilt_range: range.tilt,
            per_tilt,
        })
    }

    /// Outputs at seat-frame acceleration `acc_z` (m/s²) and backward pelvis
    /// tilt `tilt` (rad), both inside the sampled range (checked by
    /// [`Self::check`]; outside it the nearest edge is used).
    pub fn at(&self, acc_z: f64, tilt: f64) -> PressureOutputs {
        let last = self.acc_z.len() - 1;
        let k = self.acc_z[1..last.max(1)]
            .iter()
            .take_while(|&&a| a <= acc_z)
            .count()
            .min(last.saturating_sub(1));
        let value = if last == 0 {
            self.samples[0].clone()
        } else {
            let (a0, a1) = (self.acc_z[k], self.acc_z[k + 1]);
            let w = ((acc_z - a0) / (a1 - a0)).clamp(0.0, 1.0);
            let (v0, v1) = (&self.samples[k], &self.samples[k + 1]);
            v0.iter().zip(v1).map(|(p, q)| p + w * (q - p)).collect()
        };
        let dt = (tilt - self.tilt).clamp(-self.tilt_range, self.tilt_range);
        let v: Vec<f64> = value.iter().zip(&self.per_tilt).map(|(v, s)| v + dt * s).collect();
        PressureOutputs::from_slice(&v)
    }

    /// Appends the response as plain numbers (for an FMU state).
    pub fn save(&self, out: &mut Vec<f64>) {
        out.extend([self.acc_z.len() as f64, self.per_tilt.len() as f64, self.tilt, self.tilt_range]);
        out.extend(&self.acc_z);
        self.samples.iter().for_each(|s| out.extend(s));
        out.extend(&self.per_tilt);
    }

    /// Reads a response written by [`Self::save`].
    pub fn load(input: &mut std::slice::Iter<f64>) -> Result<Self, String> {
        let mut take = |n: usize| -> Result<Vec<f64>, String> {
            let v: Vec<f64> = input.by_ref().take(n).copied().collect();
            if v.len() == n && v.iter().all(|x| x.is_finite()) {
                Ok(v)
            } else {
                Err("the sampled seat response in the state is cut short or not finite".into())
            }
        };
        let head = take(4)?;
        let (points, width) = (head[0] as usize, head[1] as usize);
        if points == 0 || points > 1000 || width != SCALARS + SENSORS * SENSORS {
            return Err(format!("the state's seat response has {points} samples of {width} values"));
        }
        let acc_z = take(points)?;
        if acc_z.windows(2).any(|w| w[0] >= w[1]) {
            return Err("the state's sampled accelerations are not ascending".into());
        }
        let samples = (0..points).map(|_| take(width)).collect::<Result<_, _>>()?;
        Ok(Self {
            acc_z,
            samples,
            tilt: head[2],
            tilt_range: head[3],
            per_tilt: take(width)?,
        })
    }

    /// Why `acc_z` (m/s²) or `tilt` (rad) lies outside the sampled range.
    pub fn check(&self, acc_z: f64, tilt: f64) -> Result<(), String> {
        let (lo, hi) = (self.acc_z[0], self.acc_z[self.acc_z.len() - 1]);
        if !(lo - 1e-12..=hi + 1e-12).contains(&acc_z) {
            return Err(format!(
                "seat acceleration {acc_z} m/s2 is outside the sampled range [{lo}, {hi}] m/s2"
            ));
        }
        if (tilt - self.tilt).abs() > self.tilt_range + 1e-12 {
            return Err(format!(
                "pelvis tilt {tilt} rad is outside the sampled range {} +- {} rad",
                self.tilt, self.tilt_range
            ));
        }
        Ok(())
    }
}

/// Interpolated against directly solved outputs at one input.
#[derive(Clone, Debug)]
pub struct ResponseError {
    pub acc_z: f64,
    pub tilt: f64,
    pub interpolated: PressureOutputs,
    pub solved: PressureOutputs,
}

impl ResponseError {
    /// Largest difference of the mat readings over the solved mat's peak.
    pub fn map_error(&self) -> f64 {
        let peak = self.solved.map.iter().copied().fold(0.0, f64::max);
        let diff = self.interpolated.map.iter().zip(&self.solved.map);
        diff.map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / peak
    }
}

/// Samples `settled` over `range`, then solves directly (continuation from
/// rest) at the accelerations halfway between samples and at half the tilt
/// range, and pairs each with the interpolated outputs.
pub fn response_errors(
    settled: &mut Settled,
    range: ResponseRange,
) -> Result<(SeatResponse, Vec<ResponseError>), SolveError> {
    let response = SeatResponse::sample(settled, range)?;
    let rest = settled.save();
    let mut inputs: Vec<(f64, f64)> = response
        .acc_z
        .windows(2)
        .map(|w| (0.5 * (w[0] + w[1]), response.tilt))
        .collect();
    if range.tilt > 0.0 {
        inputs.push((0.0, response.tilt + 0.5 * range.tilt));
    }
    let mut errors = Vec::new();
    for (acc_z, tilt) in inputs {
        settled.restore(&rest);
        settled.tilt_to(tilt)?;
        settled.load_to(1.0 + acc_z / GRAVITY)?;
        errors.push(ResponseError {
            acc_z,
            tilt,
            interpolated: response.at(acc_z, tilt),
            solved: PressureOutputs::of(settled),
        });
    }
    settled.restore(&rest);
    Ok((response, errors))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pressure::mesh::ElementKind;
    use crate::pressure::seated::Seat;

    /// On the rigid plane (25 mm, fast): the seat force of the sampled
    /// states and of direct solves carries the weights × (1 + a/g), the
    /// interpolation halfway between samples matches direct solves, the tilt
    /// slope predicts a direct tilted solve, and the response survives a
    /// save/load round trip.
    #[test]
    fn sampled_response_matches_direct_solves_on_the_rigid_plane() {
        let case = SeatedCase::reference(Seat::RigidPlane, 0.025, ElementKind::Tet4);
        let mut settled = case.settle().unwrap();
        let weight = settled.result().contact_force.z;
        let range = ResponseRange { acc_z: 3.0, samples_per_side: 1, tilt: 1f64.to_radians() };
        let (response, errors) = response_errors(&mut settled, range).unwrap();
        for e in &errors {
            let (i, s) = (&e.interpolated, &e.solved);
            eprintln!(
                "a {:+.1} m/s2, tilt {:.2} deg: force {:.1}/{:.1} N, max p {:.1}/{:.1} kPa, mean p {:.2}/{:.2} kPa, area {:.1}/{:.1} cm2, map {:.1} %",
                e.acc_z, e.tilt.to_degrees(), i.seat_force, s.seat_force, i.max_pressure / 1e3, s.max_pressure / 1e3,
                i.mean_pressure / 1e3, s.mean_pressure / 1e3, i.contact_area * 1e4, s.contact_area * 1e4, 100.0 * e.map_error()
            );
            let load = weight * (1.0 + e.acc_z / GRAVITY);
            assert!((s.seat_force - load).abs() < 1e-3 * load, "equilibrium {} vs {load}", s.seat_force);
            assert!((i.seat_force - load).abs() < 1e-3 * load);
            let close = |a: f64, b: f64, tol: f64| (a - b).abs() <= tol * b.abs();
            assert!(close(i.mean_pressure, s.mean_pressure, 0.05), "mean pressure");
            assert!(close(i.contact_area, s.contact_area, 0.05), "contact area");
            assert!(close(i.max_pressure, s.max_pressure, 0.15), "max pressure");
        }
        let mut bytes = Vec::new();
        response.save(&mut bytes);
        let loaded = SeatResponse::load(&mut bytes.iter()).unwrap();
        assert_eq!(loaded.at(1.2, response.tilt), response.at(1.2, response.tilt));
        assert!(SeatResponse::load(&mut bytes[..bytes.len() - 1].iter()).is_err());
        assert!(response.check(3.5, 0.0).unwrap_err().contains("outside the sampled range"));
        assert!(response.check(0.0, 0.1).unwrap_err().contains("pelvis tilt"));
    }
}
