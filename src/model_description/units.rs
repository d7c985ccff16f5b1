//! The SI units the models use, with their SI base-unit exponents and the display
//! units people expect (kPa for pressure, deg for angles, mm for geometry).

/// Exponents of kg, m, s, rad (the only base units our models need).
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    /// Whether the exponents apply: a unit with a fractional exponent (VDV's
    /// m/s^1.75) has no FMI BaseUnit.
    pub has_base_unit: bool,
    /// `(name, factor)`: display value = factor × SI value.
    pub display: &'static [(&'static str, f64)],
}

const fn unit(name: &'static str, kg: i32, m: i32, s: i32, rad: i32, display: &'static [(&'static str, f64)]) -> Unit {
    Unit { name, kg, m, s, rad, has_base_unit: true, display }
}

const fn unit_without_base(name: &'static str) -> Unit {
    Unit { name, kg: 0, m: 0, s: 0, rad: 0, has_base_unit: false, display: &[] }
}

pub const UNITS: &[Unit] = &[
    unit("1", 0, 0, 0, 0, &[("%", 100.0)]),
    unit("s", 0, 0, 1, 0, &[("ms", 1e3)]),
    unit("Hz", 0, 0, -1, 0, &[]),
    unit("kg", 1, 0, 0, 0, &[]),
    unit("kg.m2", 1, 2, 0, 0, &[]),
    unit("m", 0, 1, 0, 0, &[("mm", 1e3)]),
    unit("m2", 0, 2, 0, 0, &[("cm2", 1e4)]),
    unit("m/s", 0, 1, -1, 0, &[]),
    unit("m/s2", 0, 1, -2, 0, &[("g", 1.0 / 9.80665)]),
    unit("rad", 0, 0, 0, 1, &[("deg", 180.0 / std::f64::consts::PI)]),
    unit("rad/s2", 0, 0, -2, 1, &[]),
    unit("N", 1, 1, -2, 0, &[("kN", 1e-3)]),
    unit("N/m", 1, 0, -2, 0, &[("kN/m", 1e-3)]),
    unit("N.s/m", 1, 0, -1, 0, &[]),
    unit("N.m", 1, 2, -2, 0, &[]),
    unit("N.m/rad", 1, 2, -2, -1, &[]),
    unit("N.m.s/rad", 1, 2, -1, -1, &[]),
    unit("Pa", 1, -1, -2, 0, &[("kPa", 1e-3), ("MPa", 1e-6)]),
    unit_without_base("m/s1.75"),
];

pub fn find(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}
