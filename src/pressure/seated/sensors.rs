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
        Self {
            origin: Self::THESIS_ORIGIN,
            pressure,
        }
    }

    /// The mat read from the deformed skin: each sensor averages the contact
    /// pressure over its square, as a pressure-mat cell does. Over a skin
    /// triangle the pressure is interpolated linearly between its corners and
    /// scaled so that the triangle carries the normal force its corners carry
    /// on its behalf (a third of its reference area each, the contact's
    /// lumping); the total over the mat is thus the contact force of the
    /// nodes on it. `x0` are the reference node positions (m), `u` the
    /// displacements, `triangles` the contact side of the skin.
    pub fn thesis_mat(
        x0: &[Vector3<f64>],
        triangles: &[[usize; 3]],
        u: &[f64],
        contact: &[NodeContact],
    ) -> Self {
        let mut pressure_at = vec![0.0; x0.len()];
        contact
            .iter()
            .for_each(|c| pressure_at[c.node] = c.pressure.max(0.0));
        let origin = Self::THESIS_ORIGIN;
        let mut force = vec![0.0; SENSORS * SENSORS];
        for t in triangles
            .iter()
            .filter(|t| t.iter().any(|&n| pressure_at[n] > 0.0))
        {
            let corner = |k: usize| {
                let x = x0[t[k]] + Vector3::from_column_slice(&u[3 * t[k]..3 * t[k] + 3]);
                [x.x, x.y, pressure_at[t[k]]]
            };
            let triangle = [corner(0), corner(1), corner(2)];
            let reference_area = 0.5 * (x0[t[1]] - x0[t[0]]).cross(&(x0[t[2]] - x0[t[0]])).norm();
            let carried = reference_area * triangle.iter().map(|c| c[2]).sum::<f64>() / 3.0;
            let projected = pressure_integral(&triangle);
            if projected.abs() <= 1e-3 * carried {
                // Seen edge-on from the seat: its force goes to the sensor under its centre.
                let centre = |i: usize| triangle.iter().map(|c| c[i]).sum::<f64>() / 3.0;
                if let Some(k) = sensor_index(origin, centre(0), centre(1)) {
                    force[k] += carried;
                }
                continue;
            }
            let scale = carried / projected;
            for (k, part) in split_over_sensors(origin, &triangle) {
                force[k] += scale * part;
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

    /// Centre of the sensor with the largest pressure (m).
    pub fn max_pressure_at(&self) -> [f64; 2] {
        let k = (0..self.pressure.len())
            .max_by(|&a, &b| self.pressure[a].total_cmp(&self.pressure[b]))
            .unwrap_or(0);
        self.centre(k / SENSORS, k % SENSORS)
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

/// Sensor (row-major index) containing the point `(x, y)` (m), if on the mat.
fn sensor_index(origin: [f64; 2], x: f64, y: f64) -> Option<usize> {
    let cell = |v: f64, o: f64| ((v - o) / SENSOR_PITCH).floor();
    let (column, row) = (cell(x, origin[0]), cell(y, origin[1]));
    let on_mat = |c: f64| (0.0..SENSORS as f64).contains(&c);
    (on_mat(column) && on_mat(row)).then(|| row as usize * SENSORS + column as usize)
}

/// `∫ p dA` of the triangle `(x, y, p)` (p linear) over each sensor it
/// covers: the triangle clipped to the sensor's square.
fn split_over_sensors(origin: [f64; 2], triangle: &[[f64; 3]; 3]) -> Vec<(usize, f64)> {
    let range = |axis: usize| {
        let (lo, hi) = triangle
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| {
                (lo.min(c[axis]), hi.max(c[axis]))
            });
        let cell = |v: f64| {
            ((v - origin[axis]) / SENSOR_PITCH)
                .floor()
                .clamp(0.0, SENSORS as f64) as usize
        };
        cell(lo)..(cell(hi) + 1).min(SENSORS)
    };
    let mut parts = Vec::new();
    for row in range(1) {
        for column in range(0) {
            let x = origin[0] + column as f64 * SENSOR_PITCH;
            let y = origin[1] + row as f64 * SENSOR_PITCH;
            let mut polygon = triangle.to_vec();
            for (axis, bound, below) in [
                (0, x, false),
                (0, x + SENSOR_PITCH, true),
                (1, y, false),
                (1, y + SENSOR_PITCH, true),
            ] {
                polygon = clip(&polygon, axis, bound, below);
            }
            let part = pressure_integral(&polygon);
            if part != 0.0 {
                parts.push((row * SENSORS + column, part));
            }
        }
    }
    parts
}

/// Sutherland–Hodgman: the part of the polygon on one side of the line
/// `corner[axis] = bound`; `p` is interpolated along the cut edges.
fn clip(polygon: &[[f64; 3]], axis: usize, bound: f64, keep_below: bool) -> Vec<[f64; 3]> {
    let inside = |c: &[f64; 3]| (c[axis] <= bound) == keep_below || c[axis] == bound;
    let mut kept = Vec::with_capacity(polygon.len() + 1);
    for (i, a) in polygon.iter().enumerate() {
        let b = &polygon[(i + 1) % polygon.len()];
        if inside(a) {
            kept.push(*a);
        }
        if inside(a) != inside(b) {
            let t = (bound - a[axis]) / (b[axis] - a[axis]);
            kept.push(std::array::from_fn(|k| a[k] + t * (b[k] - a[k])));
        }
    }
    kept
}

/// Signed `∫ p dA` over a polygon of `(x, y, p)` corners with `p` linear.
fn pressure_integral(polygon: &[[f64; 3]]) -> f64 {
    let a = polygon.first().copied().unwrap_or_default();
    polygon
        .windows(2)
        .skip(1)
        .map(|w| {
            let (b, c) = (w[0], w[1]);
            let area = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
            area * (a[2] + b[2] + c[2]) / 3.0
        })
        .sum()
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

    /// A flat skin patch of 9 × 9 cells of 10 mm, two triangles each, from
    /// 5.5 sensors right of the mat's left edge and 4.25 above its back edge
    /// (so not aligned with the sensors), with the given nodal pressure and
    /// the contact's lumped areas.
    struct Patch {
        x0: Vec<Vector3<f64>>,
        triangles: Vec<[usize; 3]>,
    }

    const CELLS: usize = 9;
    const CELL: f64 = 0.01;

    impl Patch {
        fn new() -> Self {
            let [ox, oy] = SensorMap::THESIS_ORIGIN;
            let (x_start, y_start) = (ox + 5.5 * SENSOR_PITCH, oy + 4.25 * SENSOR_PITCH);
            let n = CELLS + 1;
            let x0 = (0..n * n)
                .map(|k| {
                    Vector3::new(
                        x_start + (k % n) as f64 * CELL,
                        y_start + (k / n) as f64 * CELL,
                        0.0,
                    )
                })
                .collect();
            let triangles = (0..CELLS * CELLS)
                .flat_map(|c| {
                    let k = c / CELLS * n + c % CELLS;
                    [[k, k + 1, k + n + 1], [k, k + n + 1, k + n]]
                })
                .collect();
            Self { x0, triangles }
        }

        fn contact(&self, pressure: impl Fn(&Vector3<f64>) -> f64) -> Vec<NodeContact> {
            let mut area = vec![0.0; self.x0.len()];
            for t in &self.triangles {
                let x = t.map(|n| self.x0[n]);
                t.iter()
                    .for_each(|&n| area[n] += (x[1] - x[0]).cross(&(x[2] - x[0])).norm() / 6.0);
            }
            self.x0
                .iter()
                .enumerate()
                .map(|(n, x)| loaded(n, pressure(x), area[n]))
                .collect()
        }

        fn read(&self, u: &[f64], contact: &[NodeContact]) -> SensorMap {
            SensorMap::thesis_mat(&self.x0, &self.triangles, u, contact)
        }
    }

    fn total_force(map: &SensorMap) -> f64 {
        map.pressure.iter().sum::<f64>() * SENSOR_PITCH * SENSOR_PITCH
    }

    /// Uniform pressure: a covered sensor reads it, a sensor on the edge
    /// reads it times the part covered, and the mat carries the patch's force.
    #[test]
    fn mat_averages_uniform_pressure_over_each_sensor() {
        let patch = Patch::new();
        let p = 1e4;
        let map = patch.read(&vec![0.0; 3 * patch.x0.len()], &patch.contact(|_| p));
        let at = |row: usize, column: usize| map.pressure[row * SENSORS + column];
        assert!((at(5, 6) - p).abs() < 1e-9 * p, "{}", at(5, 6));
        // Column 5 half covered, row 4 a quarter uncovered.
        assert!((at(4, 5) - 0.5 * 0.75 * p).abs() < 1e-9 * p, "{}", at(4, 5));
        assert_eq!(at(3, 6), 0.0);
        let side = CELLS as f64 * CELL;
        assert!((total_force(&map) - p * side * side).abs() < 1e-9 * p * side * side);
    }

    /// A pressure linear in `x` and `y` is read at the sensor's centre.
    #[test]
    fn mat_reads_a_linear_pressure_at_the_sensor_centre() {
        let patch = Patch::new();
        let field = |x: f64, y: f64| 2e4 + 1e5 * x - 3e4 * y;
        let map = patch.read(
            &vec![0.0; 3 * patch.x0.len()],
            &patch.contact(|x| field(x.x, x.y)),
        );
        let [x, y] = map.centre(6, 7);
        let read = map.pressure[6 * SENSORS + 7];
        assert!(
            (read - field(x, y)).abs() < 1e-9 * read,
            "{read} vs {}",
            field(x, y)
        );
    }

    /// Stretching the loaded skin 1.5 times along `x` spreads the same nodal
    /// force over 1.5 times the area; the mat still carries all of it.
    #[test]
    fn mat_conserves_the_force_of_stretched_skin() {
        let patch = Patch::new();
        let p = 1e4;
        let contact = patch.contact(|_| p);
        let x_left = patch.x0[0].x;
        let u: Vec<f64> = patch
            .x0
            .iter()
            .flat_map(|x| [0.5 * (x.x - x_left), 0.0, 0.0])
            .collect();
        let map = patch.read(&u, &contact);
        let nodal: f64 = contact.iter().map(|c| c.pressure * c.area).sum();
        assert!((total_force(&map) - nodal).abs() < 1e-9 * nodal);
        assert!((map.pressure[5 * SENSORS + 7] - p / 1.5).abs() < 1e-9 * p);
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
