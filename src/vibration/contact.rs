//! Penetration contact of thesis §2.2 and §4.2.1: a contact point's pressure is a
//! function of how deep it penetrates a seat surface, with separate loading and
//! unloading curves (hysteresis), a velocity term, and regularized Coulomb
//! friction. The occupant's soft tissue and the seat's foam-and-frame act in
//! series, so both curves are combined into one pressure–penetration law.

/// A monotone piecewise-linear curve through `(x, y)` points starting at `(0, 0)`,
/// extended beyond the last point with the last segment's slope.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    points: Vec<(f64, f64)>,
}

/// A curve resampled on an even grid for constant-time evaluation in the
/// contact loop (the grid is fine enough to keep every breakpoint of the
/// tissue and seat curves within a few per cent of a segment).
#[derive(Clone, Debug, PartialEq)]
pub struct SampledCurve {
    /// Samples per metre: the lookup multiplies by it instead of dividing by the spacing.
    per_m: f64,
    y: Vec<f64>,
}

impl SampledCurve {
    const SAMPLES: usize = 1024;

    pub fn new(curve: &Curve) -> SampledCurve {
        let x_end = curve.points.last().map_or(1.0, |p| p.0);
        let dx = x_end / Self::SAMPLES as f64;
        SampledCurve { per_m: 1.0 / dx, y: (0..=Self::SAMPLES).map(|i| curve.value(i as f64 * dx)).collect() }
    }

    /// Inlined into the contact loop of the equations of motion, like `ContactLaw::pressure`.
    #[inline]
    pub fn value(&self, x: f64) -> f64 {
        let u = (x * self.per_m).max(0.0);
        let i = (u as usize).min(self.y.len() - 2);
        let w = u - i as f64;
        self.y[i] + w * (self.y[i + 1] - self.y[i])
    }
}

impl Curve {
    pub fn new(mut points: Vec<(f64, f64)>) -> Result<Curve, String> {
        if points.first() != Some(&(0.0, 0.0)) {
            points.insert(0, (0.0, 0.0));
        }
        if points.len() < 2 {
            return Err("a curve needs at least one point besides the origin".into());
        }
        for w in points.windows(2) {
            let ((x0, y0), (x1, y1)) = (w[0], w[1]);
            if !(x1 > x0 && y1 > y0 && x1.is_finite() && y1.is_finite()) {
                return Err(format!("curve points must increase strictly in both coordinates: ({x0}, {y0}) then ({x1}, {y1})"));
            }
        }
        Ok(Curve { points })
    }

    /// `y = k (e^{x/x0} − 1)` sampled at `n` points up to `x_max`: the
    /// exponential stiffening of soft tissue.
    pub fn exponential(k: f64, x0: f64, x_max: f64, n: usize) -> Curve {
        let points = (0..=n).map(|i| x_max * i as f64 / n as f64).map(|x| (x, k * ((x / x0).exp() - 1.0))).collect();
        Curve { points }
    }

    /// The curve with its abscissa stretched by `fx` and ordinate by `fy`.
    pub fn scaled(&self, fx: f64, fy: f64) -> Curve {
        Curve { points: self.points.iter().map(|&(x, y)| (x * fx, y * fy)).collect() }
    }

    fn segment(points: &[(f64, f64)], x: f64, key: impl Fn(&(f64, f64)) -> f64) -> usize {
        let i = points.partition_point(|p| key(p) <= x);
        i.clamp(1, points.len() - 1)
    }

    pub fn value(&self, x: f64) -> f64 {
        let i = Self::segment(&self.points, x, |p| p.0);
        let ((x0, y0), (x1, y1)) = (self.points[i - 1], self.points[i]);
        y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    }

    /// The `x` at which the curve reaches `y`.
    pub fn inverse(&self, y: f64) -> f64 {
        let i = Self::segment(&self.points, y, |p| p.1);
        let ((x0, y0), (x1, y1)) = (self.points[i - 1], self.points[i]);
        x0 + (x1 - x0) * (y - y0) / (y1 - y0)
    }

    /// The slope `dy/dx` where the curve reaches `y` (of the last segment beyond it).
    pub fn slope_at_ordinate(&self, y: f64) -> f64 {
        let i = Self::segment(&self.points, y, |p| p.1);
        let ((x0, y0), (x1, y1)) = (self.points[i - 1], self.points[i]);
        (y1 - y0) / (x1 - x0)
    }

    pub fn ordinates(&self) -> impl Iterator<Item = f64> + '_ {
        self.points.iter().map(|p| p.1)
    }
}

/// Pressure (Pa) against penetration (m) for loading and for unloading.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactLaw {
    pub loading: Curve,
    pub unloading: Curve,
    sampled: [SampledCurve; 2],
}

impl ContactLaw {
    pub fn new(loading: Curve, unloading: Curve) -> ContactLaw {
        let sampled = [SampledCurve::new(&loading), SampledCurve::new(&unloading)];
        ContactLaw { loading, unloading, sampled }
    }

    pub fn elastic(curve: Curve) -> ContactLaw {
        ContactLaw::new(curve.clone(), curve)
    }

    /// Two laws in series: at each pressure their penetrations add. `None` is a
    /// rigid partner that does not deflect.
    pub fn in_series(&self, other: Option<&ContactLaw>) -> ContactLaw {
        let Some(other) = other else { return self.clone() };
        let combine = |a: &Curve, b: &Curve| {
            let mut pressures: Vec<f64> = a.ordinates().chain(b.ordinates()).collect();
            pressures.sort_by(f64::total_cmp);
            pressures.dedup();
            Curve { points: pressures.into_iter().map(|p| (a.inverse(p) + b.inverse(p), p)).collect() }
        };
        ContactLaw::new(combine(&self.loading, &other.loading), combine(&self.unloading, &other.unloading))
    }

    /// Elastic pressure at penetration `d` given the deepest penetration `d_max`
    /// of the current contact: on the loading curve while it goes deeper,
    /// otherwise on the unloading curve scaled through the turning point
    /// (MADYMO's hysteresis model for seat foam, thesis §2.3.1).
    #[inline]
    pub fn pressure(&self, d: f64, d_max: f64) -> f64 {
        self.pressure_at(d, d_max, &mut TurningPoint::default())
    }

    /// `pressure`, with the unloading curve's scale through the turning point
    /// kept in `turning`: it changes only when `d_max` does, so that while a
    /// contact unloads each evaluation looks up one curve value instead of
    /// three and does not divide.
    /// Always inlined: as a call it made the contact loop spill and reload
    /// its registers around every zone.
    #[inline(always)]
    pub fn pressure_at(&self, d: f64, d_max: f64, turning: &mut TurningPoint) -> f64 {
        if d <= 0.0 {
            return 0.0;
        }
        let [loading, unloading] = &self.sampled;
        if d >= d_max {
            return loading.value(d);
        }
        if turning.d_max != d_max {
            *turning = TurningPoint { d_max, scale: loading.value(d_max) / unloading.value(d_max) };
        }
        turning.scale * unloading.value(d)
    }
}

/// The factor that takes a `ContactLaw`'s unloading curve through its loading
/// curve at the deepest penetration `d_max` it was found for (none yet: `d_max` is NaN).
#[derive(Clone, Copy, Debug)]
pub struct TurningPoint {
    d_max: f64,
    scale: f64,
}

impl Default for TurningPoint {
    fn default() -> TurningPoint {
        TurningPoint { d_max: f64::NAN, scale: 0.0 }
    }
}

/// Regularized Coulomb friction: full `μN` beyond the sliding speed `v_reg`.
pub fn friction_force(mu: f64, normal_force: f64, slip_velocity: f64, v_reg: f64) -> f64 {
    -mu * normal_force * (slip_velocity / v_reg).tanh()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law() -> ContactLaw {
        ContactLaw::new(Curve::new(vec![(0.01, 1000.0), (0.02, 3000.0)]).unwrap(), Curve::new(vec![(0.01, 400.0), (0.02, 3000.0)]).unwrap())
    }

    #[test]
    fn sampled_curves_agree_with_the_exact_ones() {
        let c = Curve::exponential(400.0, 0.004, 0.024, 48);
        let s = SampledCurve::new(&c);
        for x in [0.0, 0.0013, 0.01, 0.0239, 0.03] {
            assert!((s.value(x) - c.value(x)).abs() <= 1e-3 * c.value(x).max(1.0), "{x}: {} vs {}", s.value(x), c.value(x));
        }
    }

    #[test]
    fn curves_interpolate_extrapolate_and_invert() {
        let c = law().loading;
        assert_eq!(c.value(0.005), 500.0);
        assert!((c.value(0.03) - 5000.0).abs() < 1e-9);
        assert!((c.inverse(2000.0) - 0.015).abs() < 1e-15);
        assert_eq!((c.slope_at_ordinate(500.0), c.slope_at_ordinate(2000.0), c.slope_at_ordinate(9000.0)), (1e5, 2e5, 2e5));
        assert!(Curve::new(vec![(0.01, 5.0), (0.01, 6.0)]).is_err());
    }

    #[test]
    fn series_laws_add_penetrations_at_equal_pressure() {
        let a = law();
        let b = ContactLaw::elastic(Curve::new(vec![(0.02, 2000.0)]).unwrap());
        let s = a.in_series(Some(&b));
        for p in [300.0, 1000.0, 2500.0] {
            let d = a.loading.inverse(p) + b.loading.inverse(p);
            assert!((s.loading.value(d) - p).abs() < 1e-9, "{p}");
        }
        assert_eq!(a.in_series(None), a);
    }

    #[test]
    fn unloading_goes_below_loading_and_rejoins_at_the_turning_point() {
        let l = law();
        assert!((l.pressure(0.015, 0.015) - 2000.0).abs() < 1e-9);
        let unloading = l.pressure(0.01, 0.015);
        assert!(unloading < l.loading.value(0.01), "{unloading}");
        assert!((l.pressure(0.015 - 1e-12, 0.015) - 2000.0).abs() < 1e-6);
        assert_eq!(l.pressure(-0.001, 0.015), 0.0);
    }

    #[test]
    fn kept_turning_points_give_the_same_pressures() {
        let l = law();
        let mut turning = TurningPoint::default();
        for (d, d_max) in [(0.01, 0.015), (0.012, 0.015), (0.016, 0.016), (0.005, 0.016), (0.0, 0.016), (0.011, 0.012)] {
            assert_eq!(l.pressure_at(d, d_max, &mut turning), l.pressure(d, d_max), "{d} {d_max}");
        }
    }

    #[test]
    fn a_loading_unloading_cycle_dissipates_energy() {
        let l = law();
        let n = 1000;
        let work = |d_max_of: &dyn Fn(f64) -> f64| {
            (0..n).map(|i| 0.02 * (i as f64 + 0.5) / n as f64).map(|d| l.pressure(d, d_max_of(d)) * 0.02 / n as f64).sum::<f64>()
        };
        let loading = work(&|d| d);
        let unloading = work(&|_| 0.02);
        assert!(unloading < 0.8 * loading, "loading {loading} J/m2, unloading {unloading} J/m2");
    }
}
