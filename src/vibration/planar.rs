//! Sagittal-plane kinematics: x forward, z up, angles about +y (right-handed,
//! so a positive angle tips a body's z axis forward: flexion, nose down).
//!
//! The helpers are `#[inline]`: the equations of motion call them in their
//! innermost loops from another module, across which the compiler would not
//! inline them on its own.

pub type Vec2 = nalgebra::Vector2<f64>;

/// Local (x, z) of a body at `angle` to the axes of the frame it lives in.
#[inline]
pub fn rotate(angle: f64, v: Vec2) -> Vec2 {
    Rotation::new(angle).apply(v)
}

/// A rotation about +y kept as its cosine and sine, so that many points can
/// be turned without evaluating trigonometric functions again.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotation {
    c: f64,
    s: f64,
}

impl Rotation {
    pub const IDENTITY: Rotation = Rotation { c: 1.0, s: 0.0 };

    #[inline]
    pub fn new(angle: f64) -> Rotation {
        let (s, c) = angle.sin_cos();
        Rotation { c, s }
    }

    #[inline]
    pub fn apply(&self, v: Vec2) -> Vec2 {
        Vec2::new(self.c * v.x + self.s * v.y, -self.s * v.x + self.c * v.y)
    }

    #[inline]
    pub fn inverse_apply(&self, v: Vec2) -> Vec2 {
        Vec2::new(self.c * v.x - self.s * v.y, self.s * v.x + self.c * v.y)
    }

    /// This rotation followed by `other` about the same axis.
    #[inline]
    pub fn then(&self, other: Rotation) -> Rotation {
        Rotation { c: self.c * other.c - self.s * other.s, s: self.s * other.c + self.c * other.s }
    }
}

/// `ω ŷ × r`: velocity of a point at `r` on a body turning at `omega`.
#[inline]
pub fn cross_y(omega: f64, r: Vec2) -> Vec2 {
    Vec2::new(omega * r.y, -omega * r.x)
}

/// y component of `r × f`: the pitch moment of `f` acting at arm `r`.
#[inline]
pub fn moment_y(r: Vec2, f: Vec2) -> f64 {
    r.y * f.x - r.x * f.y
}

/// Where a body is: its centre of mass and its angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub position: Vec2,
    pub angle: f64,
}

impl Pose {
    pub const ORIGIN: Pose = Pose { position: Vec2::new(0.0, 0.0), angle: 0.0 };

    /// The frame-axes position of a body-local point.
    #[inline]
    pub fn point(&self, local: Vec2) -> Vec2 {
        self.position + rotate(self.angle, local)
    }

    /// The body-local coordinates of a frame-axes point.
    #[inline]
    pub fn local(&self, point: Vec2) -> Vec2 {
        rotate(-self.angle, point - self.position)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_derivative_is_the_cross_product() {
        let (angle, r, h) = (0.4, Vec2::new(0.3, -0.2), 1e-7);
        let numeric = (rotate(angle + h, r) - rotate(angle - h, r)) / (2.0 * h);
        assert!((numeric - cross_y(1.0, rotate(angle, r))).norm() < 1e-9);
    }

    #[test]
    fn cached_rotations_match_the_angle_form() {
        let v = Vec2::new(0.3, -0.7);
        let (a, b) = (0.4, -1.1);
        // The rotation matrix about +y acting on (x, z), written out.
        let matrix = |t: f64| nalgebra::Matrix2::new(t.cos(), t.sin(), -t.sin(), t.cos());
        assert!((Rotation::new(a).apply(v) - matrix(a) * v).norm() < 1e-15);
        assert!((Rotation::new(a).inverse_apply(v) - matrix(-a) * v).norm() < 1e-15);
        assert!((Rotation::new(a).then(Rotation::new(b)).apply(v) - matrix(a + b) * v).norm() < 1e-15);
        assert!((rotate(a, v) - matrix(a) * v).norm() < 1e-15);
    }

    #[test]
    fn positive_angle_tips_the_z_axis_forward() {
        let up = rotate(0.1, Vec2::new(0.0, 1.0));
        assert!(up.x > 0.0 && up.y > 0.0);
        let pose = Pose { position: Vec2::new(1.0, 2.0), angle: 0.7 };
        let p = Vec2::new(0.1, 0.05);
        assert!((pose.local(pose.point(p)) - p).norm() < 1e-14);
    }

    #[test]
    fn moment_of_a_forward_force_above_the_pivot_pitches_nose_down() {
        assert!(moment_y(Vec2::new(0.0, 1.0), Vec2::new(1.0, 0.0)) > 0.0);
    }
}
