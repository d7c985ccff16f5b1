//! The pressure mat of the thesis's volunteer experiments (§5.3.1): 16 × 16
//! sensors of 26.875 mm (a 430 mm square), here centred laterally and
//! reaching from behind the buttocks to the thigh cut. A sensor reads the
//! normal force of the contact nodes over it divided by its area, as a
//! pressure-mat cell averages over its surface.

use super::super::contact::NodeContact;
use crate::comfort::seat_pressure_distribution_percent;
use nalgebra::Vector3;
use std::fmt::Write;

/// Sensors per side and sensor pitch (m), thesis §5.3.1.
pub const SENSORS: usize = 16;
pub const SENSOR_PITCH: f64 = 0.026_875;
/// Posterior edge of the mat (m): 140 mm behind the tuberosities, behind
/// the buttock lobes.
const MAT_BACK_Y: f64 = -0.14;

/// Sensor pressures (Pa), row-major from the posterior-left corner:
/// `pressure[row * SENSORS + column]`, row along `y`, column along `x`.
#[derive(Clone, Debug, PartialEq)]
pub struct SensorMap {
    /// Lower-left (posterior, left) corner of the mat (m).
    pub origin: [f64; 2],
    pub pressure: Vec<f64>,
}

impl SensorMap {
    /// Lower-left corner of the thesis mat as placed here (m).
    pub const THESIS_ORIGIN: [f64; 2] = [-0.5 * SENSORS as f64 * SENSOR_PITCH, MAT_BACK_Y];

    /// The thesis mat with these readings (Pa, `pressure[row * 16 + column]`),
    /// e.g. the `pressure.map` outputs of the ButtocksPressure FMU.
    pub fn thesis_readings(pressure: Vec<f64>) -> Self {
        Self { origin: Self::THESIS_ORIGIN, pressure }
    }

    /// The mat read from the deformed contact nodes: each node's normal
    /// force (`pressure × area`) goes to the sensor under its current position.
    /// `x0` are the reference node positions (m), `u` the displacements.
    pub fn thesis_mat(x0: &[Vector3<f64>], u: &[f64], contact: &[NodeContact]) -> Self {
        let origin = Self::THESIS_ORIGIN;
        let mut force = vec![0.0; SENSORS * SENSORS];
        for c in contact.iter().filter(|c| c.pressure > 0.0) {
            let x = x0[c.node] + Vector3::from_column_slice(&u[3 * c.node..3 * c.node + 3]);
            let cell = |v: f64, o: f64| ((v - o) / SENSOR_PITCH).floor();
            let (col, row) = (cell(x.x, origin[0]), cell(x.y, origin[1]));
            if (0.0..SENSORS as f64).contains(&col) && (0.0..SENSORS as f64).contains(&row) {
                force[row as usize * SENSORS + col as usize] += c.pressure * c.area;
            }
        }
        let area = SENSOR_PITCH * SENSOR_PITCH;
        Self {
            origin,
            pressure: force.iter().map(|f| f / area).collect(),
        }
    }

    /// Centre of sensor `(row, column)` (m).
    pub fn centre(&self, row: usize, column: usize) -> [f64; 2] {
        [
            self.origin[0] + (column as f64 + 0.5) * SENSOR_PITCH,
            self.origin[1] + (row as f64 + 0.5) * SENSOR_PITCH,
        ]
    }

    /// Largest sensor pressure (Pa).
    pub fn max_pressure(&self) -> f64 {
        self.pressure.iter().copied().fold(0.0, f64::max)
    }

    /// SPD% of the mat ([`seat_pressure_distribution_percent`], thesis
    /// Eq. 6.1); 0 for an unloaded mat.
    pub fn spd_percent(&self) -> f64 {
        seat_pressure_distribution_percent(&self.pressure).unwrap_or(0.0)
    }

    /// CSV: `row, column, x_m, y_m, pressure_pa` per sensor.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("row,column,x_m,y_m,pressure_pa\n");
        for row in 0..SENSORS {
            for column in 0..SENSORS {
                let [x, y] = self.centre(row, column);
                let p = self.pressure[row * SENSORS + column];
                writeln!(out, "{row},{column},{x},{y},{p}").expect("write to String");
            }
        }
        out
    }

    /// The map as an SVG picture like thesis Fig. 5.3: one square per sensor
    /// (anterior up, left on the left), coloured from blue (0) through green
    /// and yellow to red (`full_scale`, Pa), with a colour bar in kPa.
    pub fn to_svg(&self, title: &str, full_scale: f64) -> String {
        const CELL: usize = 24;
        let side = SENSORS * CELL;
        let (width, height) = (side + 110, side + 50);
        let mut svg = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" font-family=\"sans-serif\" font-size=\"12\">\n\
             <text x=\"4\" y=\"16\">{title}</text>\n"
        );
        for row in 0..SENSORS {
            for column in 0..SENSORS {
                let p = self.pressure[row * SENSORS + column];
                let (x, y) = (column * CELL, 30 + (SENSORS - 1 - row) * CELL);
                writeln!(
                    svg,
                    "<rect x=\"{x}\" y=\"{y}\" width=\"{CELL}\" height=\"{CELL}\" fill=\"{}\"/>",
                    colour(p / full_scale)
                )
                .expect("write to String");
            }
        }
        for k in 0..=10 {
            let level = 1.0 - k as f64 / 10.0;
            let y = 30 + k * side / 11;
            writeln!(
                svg,
                "<rect x=\"{}\" y=\"{y}\" width=\"20\" height=\"{}\" fill=\"{}\"/>\
                 <text x=\"{}\" y=\"{}\">{:.1} kPa</text>",
                side + 10,
                side / 11,
                colour(level),
                side + 34,
                y + 14,
                level * full_scale / 1e3
            )
            .expect("write to String");
        }
        svg + "</svg>\n"
    }
}

/// Blue–cyan–green–yellow–red scale for `t ∈ [0, 1]` (clamped); white at 0
/// load, as an unloaded mat cell.
fn colour(t: f64) -> String {
    if t <= 0.0 {
        return "#ffffff".into();
    }
    let t = t.min(1.0) * 4.0;
    let (r, g, b) = match t as usize {
        0 => (0.0, t, 1.0),
        1 => (0.0, 1.0, 2.0 - t),
        2 => (t - 2.0, 1.0, 0.0),
        _ => (1.0, (4.0 - t).max(0.0), 0.0),
    };
    let byte = |v: f64| (255.0 * v).round() as u8;
    format!("#{:02x}{:02x}{:02x}", byte(r), byte(g), byte(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn loaded(node: usize, pressure: f64, area: f64) -> NodeContact {
        NodeContact {
            node,
            area,
            gap: 0.0,
            pressure,
            shear: Vector3::zeros(),
            normal: Vector3::z(),
            sticking: true,
            slid: false,
        }
    }

    /// Node forces land in the sensor under the displaced node and are
    /// conserved; nodes off the mat and without pressure read nothing.
    #[test]
    fn mat_collects_node_forces_per_sensor() {
        let x0 = [
            Vector3::new(0.001, 0.001, 0.0),
            Vector3::new(0.002, 0.003, 0.0),
            Vector3::new(0.5, 0.0, 0.0),
            Vector3::new(0.004, 0.004, 0.0),
        ];
        // Node 1 moves one sensor to the left.
        let mut u = vec![0.0; 12];
        u[3] = -SENSOR_PITCH;
        let contact = [
            loaded(0, 1e4, 1e-4),
            loaded(1, 2e4, 1e-4),
            loaded(2, 5e4, 1e-4),
            loaded(3, 0.0, 1e-4),
        ];
        let map = SensorMap::thesis_mat(&x0, &u, &contact);
        let a = SENSOR_PITCH * SENSOR_PITCH;
        let row = ((0.001 - MAT_BACK_Y) / SENSOR_PITCH).floor() as usize;
        let index = |column: usize| row * SENSORS + column;
        assert!((map.pressure[index(SENSORS / 2)] - 1.0 / a).abs() < 1e-9);
        assert!((map.pressure[index(SENSORS / 2 - 1)] - 2.0 / a).abs() < 1e-9);
        let total: f64 = map.pressure.iter().sum::<f64>() * a;
        assert!((total - 3.0).abs() < 1e-12);
    }

    /// SPD% of the loaded sensors only (1 and 3 kPa: 6.25 %), 0 unloaded;
    /// one picture cell per sensor plus the colour bar, one CSV row each.
    #[test]
    fn mat_spd_picture_and_table() {
        let mut map = SensorMap {
            origin: [0.0; 2],
            pressure: vec![0.0; SENSORS * SENSORS],
        };
        assert_eq!(map.spd_percent(), 0.0);
        map.pressure[0] = 1e3;
        map.pressure[1] = 3e3;
        assert!((map.spd_percent() - 6.25).abs() < 1e-12);
        assert!(map.to_svg("t", 26.7e3).matches("<rect").count() == SENSORS * SENSORS + 11);
        assert_eq!(map.to_csv().lines().count(), SENSORS * SENSORS + 1);
    }
}
