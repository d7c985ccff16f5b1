//! Finite rotation by a total rotation vector `θ` (axis · angle), with the
//! first and second derivatives of a rotated vector `R(θ) r`, so that rigid
//! body DOFs `(t, θ)` are additive in the Newton update and their tangent is
//! exact at any angle.
//!
//! Euler–Rodrigues with `s = θ·θ`:
//! `R(θ) r = c(s) r + a(s) θ × r + b(s) (θ·r) θ`,
//! `c = cos √s`, `a = sin √s / √s`, `b = (1 − cos √s)/s`.

use nalgebra::{Matrix3, Vector3};

/// `c, a, b` and their first two derivatives with respect to `s`.
struct Coefficients {
    value: [f64; 3],
    first: [f64; 3],
    second: [f64; 3],
}

/// Below this `s` the closed forms lose digits to cancellation (the second
/// derivatives divide by `s²`); the Taylor series are used instead, with
/// enough terms for machine precision up to the limit.
const SERIES_LIMIT: f64 = 0.05;
const SERIES_TERMS: i32 = 9;

/// Taylor series of `c, a, b` in `s`: their coefficients are
/// `(−1)ⁿ/(2n + m)!` with `m = 0, 1, 2`, differentiated term by term.
fn series(s: f64) -> Coefficients {
    let mut out = Coefficients {
        value: [0.0; 3],
        first: [0.0; 3],
        second: [0.0; 3],
    };
    for (m, shift) in [0, 1, 2].into_iter().enumerate() {
        for n in 0..SERIES_TERMS {
            let factorial: f64 = (1..=2 * n + shift).map(f64::from).product();
            let k = f64::from(if n % 2 == 0 { 1 } else { -1 }) / factorial;
            let nf = f64::from(n);
            out.value[m] += k * s.powi(n);
            if n >= 1 {
                out.first[m] += nf * k * s.powi(n - 1);
            }
            if n >= 2 {
                out.second[m] += nf * (nf - 1.0) * k * s.powi(n - 2);
            }
        }
    }
    out
}

fn coefficients(s: f64) -> Coefficients {
    if s < SERIES_LIMIT {
        return series(s);
    }
    let phi = s.sqrt();
    let (c, a) = (phi.cos(), phi.sin() / phi);
    let b = (1.0 - c) / s;
    let (dc, da) = (-a / 2.0, (c - a) / (2.0 * s));
    let db = (-dc - b) / s;
    let (ddc, dda) = (-da / 2.0, (dc - 3.0 * da) / (2.0 * s));
    let ddb = (-ddc - 2.0 * db) / s;
    Coefficients {
        value: [c, a, b],
        first: [dc, da, db],
        second: [ddc, dda, ddb],
    }
}

/// Rotation matrix `R(θ)`.
pub fn rotation_matrix(theta: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::from_columns(&[0, 1, 2].map(|j| rotate(theta, &Vector3::ith(j, 1.0))))
}

/// `R(θ) r`.
pub fn rotate(theta: &Vector3<f64>, r: &Vector3<f64>) -> Vector3<f64> {
    let [c, a, b] = coefficients(theta.norm_squared()).value;
    r * c + theta.cross(r) * a + theta * (b * theta.dot(r))
}

/// Combination `k0 r + k1 θ × r + k2 (θ·r) θ` of the three Rodrigues terms.
fn terms(k: [f64; 3], theta: &Vector3<f64>, r: &Vector3<f64>) -> Vector3<f64> {
    r * k[0] + theta.cross(r) * k[1] + theta * (k[2] * theta.dot(r))
}

/// Jacobian `∂(R(θ) r)/∂θ` (column `j` = derivative by `θ_j`).
pub fn rotate_jacobian(theta: &Vector3<f64>, r: &Vector3<f64>) -> Matrix3<f64> {
    let k = coefficients(theta.norm_squared());
    let [_, a, b] = k.value;
    let d = terms(k.first, theta, r);
    let tr = theta.dot(r);
    Matrix3::from_columns(&[0, 1, 2].map(|j| {
        let e = Vector3::ith(j, 1.0);
        d * (2.0 * theta[j]) + e.cross(r) * a + (theta * r[j] + e * tr) * b
    }))
}

/// Hessians `∂²(R(θ) r)_i/∂θ∂θ` for the three components `i`.
pub fn rotate_hessians(theta: &Vector3<f64>, r: &Vector3<f64>) -> [Matrix3<f64>; 3] {
    let k = coefficients(theta.norm_squared());
    let [_, a1, b1] = k.first;
    let b = k.value[2];
    let d1 = terms(k.first, theta, r);
    let d2 = terms(k.second, theta, r);
    let tr = theta.dot(r);
    // ∂/∂θ_k of the j-th Jacobian column, as a vector over components i.
    let mixed = |j: usize, kk: usize| {
        let (ej, ek) = (Vector3::ith(j, 1.0), Vector3::ith(kk, 1.0));
        let single = |e: Vector3<f64>, rr: f64| e.cross(r) * a1 + (theta * rr + e * tr) * b1;
        let mut v = d2 * (4.0 * theta[j] * theta[kk])
            + single(ek, r[kk]) * (2.0 * theta[j])
            + single(ej, r[j]) * (2.0 * theta[kk])
            + (ej * r[kk] + ek * r[j]) * b;
        if j == kk {
            v += d1 * 2.0;
        }
        v
    };
    let mut h = [Matrix3::zeros(); 3];
    for j in 0..3 {
        for kk in 0..3 {
            let v = mixed(j, kk);
            for i in 0..3 {
                h[i][(j, kk)] = v[i];
            }
        }
    }
    h
}
