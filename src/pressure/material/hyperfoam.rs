//! Ogden–Storåkers hyperelastic foam (Abaqus/CalculiX `*HYPERFOAM`).

use super::{invariant_response, invariant_stress, InvariantDerivatives, Material};
use crate::pressure::tensor::{symmetric_eigen, VOIGT_PAIRS};
use nalgebra::{Matrix3, Matrix6, Vector3};

/// One term `(μ_i, α_i, ν_i)` of the hyperfoam energy (Abaqus data line order).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HyperfoamTerm {
    /// Modulus `μ_i` (Pa); `μ_i α_i > 0` is required.
    pub mu: f64,
    /// Stretch exponent `α_i` (-).
    pub alpha: f64,
    /// Poisson ratio `ν_i` in `[0, 0.5)`; `β_i = ν_i / (1 − 2ν_i)`.
    pub nu: f64,
}

impl HyperfoamTerm {
    fn beta(&self) -> f64 {
        self.nu / (1.0 - 2.0 * self.nu)
    }
}

/// Ogden–Storåkers foam, Abaqus `*HYPERFOAM` form:
///
/// `W = Σ_i 2μ_i/α_i² [λ1^α_i + λ2^α_i + λ3^α_i − 3 + (J^(−α_i β_i) − 1)/β_i]`
///
/// with principal stretches `λ_a` and `J = λ1 λ2 λ3` (the `β_i → 0` limit of
/// the last term is `−α_i ln J`). Small-strain moduli: `μ0 = Σ μ_i`,
/// `K0 = Σ 2μ_i (1/3 + β_i)`. With equal `ν_i`, uniaxial stress gives lateral
/// stretch `λ⊥ = λ^(−ν)` at every strain.
///
/// The stretch part is evaluated spectrally in `C = FᵀF`
/// (`S = Σ 2μ_i/α_i C^(α_i/2 − 1)`, tangent by the Daleckii–Krein formula);
/// the volumetric part is a function of `I3 = J²`.
#[derive(Clone, Debug, PartialEq)]
pub struct Hyperfoam {
    terms: Vec<HyperfoamTerm>,
}

impl Hyperfoam {
    /// Foam with the given terms.
    ///
    /// # Panics
    /// If `terms` is empty, some `μ_i α_i ≤ 0`, or some `ν_i ∉ [0, 0.5)`.
    pub fn new(terms: Vec<HyperfoamTerm>) -> Self {
        assert!(!terms.is_empty(), "hyperfoam needs at least one term");
        for t in &terms {
            assert!(
                t.mu * t.alpha > 0.0,
                "hyperfoam requires mu_i * alpha_i > 0"
            );
            assert!(
                (0.0..0.5).contains(&t.nu),
                "hyperfoam requires 0 <= nu_i < 0.5"
            );
        }
        Self { terms }
    }

    /// Labelled engineering default for a flexible PU seat foam — not a fit
    /// to measured data (no trustworthy published seat-foam hyperfoam set was
    /// found). One term, `μ = 0.1 MPa`, `α = 20`, `ν = 0`:
    /// * `E0 = 2μ(1 + ν) = 0.2 MPa`, the thesis's soft linear cushion (§5.3.2);
    /// * `ν = 0`: open-cell flexible foam shows ~zero lateral expansion in
    ///   compression (the thesis's MADYMO foam also neglects Poisson effects);
    /// * `α = 20`: in uniaxial compression the nominal stress tends to
    ///   `−(2μ/α)/λ`, so `2μ/α = 0.05 E0` puts the elastic-buckling plateau at
    ///   ~5 % of `E0`, the Gibson–Ashby (Cellular Solids, 1997) estimate for
    ///   open-cell elastomeric foams.
    pub fn seat_foam_default() -> Self {
        Self::new(vec![HyperfoamTerm {
            mu: 0.1e6,
            alpha: 20.0,
            nu: 0.0,
        }])
    }

    /// The same foam with every `μ_i` times `factor` (> 0): all stresses
    /// scale by `factor` at equal strain.
    pub fn scaled(&self, factor: f64) -> Self {
        let terms = self.terms.iter().map(|t| HyperfoamTerm { mu: t.mu * factor, ..*t }).collect();
        Self::new(terms)
    }

    /// Small-strain shear modulus `μ0 = Σ μ_i` (Pa).
    pub fn initial_shear_modulus(&self) -> f64 {
        self.terms.iter().map(|t| t.mu).sum()
    }

    /// Small-strain bulk modulus `K0 = Σ 2μ_i (1/3 + β_i)` (Pa).
    pub fn initial_bulk_modulus(&self) -> f64 {
        self.terms
            .iter()
            .map(|t| 2.0 * t.mu * (1.0 / 3.0 + t.beta()))
            .sum()
    }

    /// `g(c) = Σ μ_i/α_i c^(α_i/2 − 1)` (so that `S_stretch = 2 g(C)`) and `g'(c)`.
    fn stretch_function(&self, c: f64) -> (f64, f64) {
        self.terms.iter().fold((0.0, 0.0), |(g, dg), t| {
            let e = 0.5 * t.alpha - 1.0;
            let k = t.mu / t.alpha;
            (g + k * c.powf(e), dg + k * e * c.powf(e - 1.0))
        })
    }

    /// Volumetric energy as a function of `I3 = J²` and its derivatives.
    fn volumetric(&self, i3: f64) -> InvariantDerivatives {
        let (mut w, mut w3, mut w33) = (0.0, 0.0, 0.0);
        for t in &self.terms {
            let (k, ab) = (t.mu / t.alpha, t.alpha * t.beta());
            w += 2.0 * k / t.alpha * volumetric_term(t.alpha, t.beta(), 0.5 * i3.ln());
            w3 -= k * i3.powf(-0.5 * ab - 1.0);
            w33 += k * (0.5 * ab + 1.0) * i3.powf(-0.5 * ab - 2.0);
        }
        let mut d2w = Matrix3::zeros();
        d2w[(2, 2)] = w33;
        InvariantDerivatives {
            w,
            dw: Vector3::new(0.0, 0.0, w3),
            d2w,
        }
    }

    /// `Σ μ_i` if every `α_i = 2`: `g` is then the constant `Σ μ_i / 2`, so
    /// the stretch part is `Σ μ_i (tr C − 3) / 2` with `S = Σ μ_i I` and no
    /// tangent, and needs no spectral decomposition (the thesis's soft
    /// cushion, [`crate::pressure::seated::soft_cushion_foam`]).
    fn quadratic_stretch(&self) -> Option<f64> {
        let quadratic = self.terms.iter().all(|t| t.alpha == 2.0);
        quadratic.then(|| self.initial_shear_modulus())
    }

    /// Stretch-part stress `2 g(C)`.
    fn stretch_stress_at(&self, c: &Matrix3<f64>) -> Matrix3<f64> {
        match self.quadratic_stretch() {
            Some(mu) => Matrix3::identity() * mu,
            None => {
                let (ev, q) = symmetric_eigen(c);
                self.stretch_stress(&ev, &q)
            }
        }
    }

    /// Stretch-part stress `2 g(C)` and tangent `4 ∂g/∂C` (Daleckii–Krein).
    fn stretch_response(&self, c: &Matrix3<f64>) -> (Matrix3<f64>, Matrix6<f64>) {
        if let Some(mu) = self.quadratic_stretch() {
            return (Matrix3::identity() * mu, Matrix6::zeros());
        }
        let (ev, q) = symmetric_eigen(c);
        let theta = Matrix3::from_fn(|a, b| self.divided_difference(ev[a], ev[b]));
        (
            self.stretch_stress(&ev, &q),
            spectral_tangent(&q, &theta) * 4.0,
        )
    }

    /// `2 g(C)` from the eigenvalues `ev` and eigenvectors `q` of `C`.
    fn stretch_stress(&self, ev: &Vector3<f64>, q: &Matrix3<f64>) -> Matrix3<f64> {
        let g = ev.map(|ca| self.stretch_function(ca).0);
        q * Matrix3::from_diagonal(&g) * q.transpose() * 2.0
    }

    /// `(g(x) − g(y)) / (x − y)`, or `g'` at the mean for (nearly) equal arguments.
    fn divided_difference(&self, x: f64, y: f64) -> f64 {
        if (x - y).abs() <= 1e-6 * x.abs().max(y.abs()) {
            self.stretch_function(0.5 * (x + y)).1
        } else {
            (self.stretch_function(x).0 - self.stretch_function(y).0) / (x - y)
        }
    }
}

/// `(J^(−αβ) − 1)/β`, with the limit `−α ln J` for `β = 0`.
fn volumetric_term(alpha: f64, beta: f64, ln_j: f64) -> f64 {
    if beta == 0.0 {
        -alpha * ln_j
    } else {
        (-alpha * beta * ln_j).exp_m1() / beta
    }
}

/// Voigt matrix of `T_ijkl = Σ_ab Θ_ab Q_ia Q_jb ½(Q_ka Q_lb + Q_la Q_kb)`.
fn spectral_tangent(q: &Matrix3<f64>, theta: &Matrix3<f64>) -> Matrix6<f64> {
    Matrix6::from_fn(|p, r| {
        let (i, j) = VOIGT_PAIRS[p];
        let (k, l) = VOIGT_PAIRS[r];
        let mut sum = 0.0;
        for a in 0..3 {
            for b in 0..3 {
                let sym = 0.5 * (q[(k, a)] * q[(l, b)] + q[(l, a)] * q[(k, b)]);
                sum += theta[(a, b)] * q[(i, a)] * q[(j, b)] * sym;
            }
        }
        sum
    })
}

impl Material for Hyperfoam {
    fn energy(&self, f: &Matrix3<f64>) -> f64 {
        let c = f.transpose() * f;
        let stretch = match self.quadratic_stretch() {
            Some(mu) => 0.5 * mu * (c.trace() - 3.0),
            None => {
                let ev = symmetric_eigen(&c).0;
                let term = |t: &HyperfoamTerm| {
                    let sum: f64 = ev.map(|ca| ca.powf(0.5 * t.alpha)).sum();
                    2.0 * t.mu / t.alpha.powi(2) * (sum - 3.0)
                };
                self.terms.iter().map(term).sum()
            }
        };
        stretch + self.volumetric(c.determinant()).w
    }

    fn stress_and_tangent(&self, f: &Matrix3<f64>) -> (Matrix3<f64>, Matrix6<f64>) {
        let c = f.transpose() * f;
        let (s_stretch, d_stretch) = self.stretch_response(&c);
        let (s_vol, d_vol) = invariant_response(&c, &self.volumetric(c.determinant()));
        (s_stretch + s_vol, d_stretch + d_vol)
    }

    fn stress(&self, f: &Matrix3<f64>) -> Matrix3<f64> {
        let c = f.transpose() * f;
        self.stretch_stress_at(&c) + invariant_stress(&c, &self.volumetric(c.determinant()))
    }
}
