//! Sparse direct solve of the Newton system with faer: Cholesky (LLᵀ) for a
//! symmetric positive definite tangent, LU when the tangent is unsymmetric
//! (sliding friction) or not positive definite (instability, contact
//! release). Symbolic factorizations depend only on the pattern, so each is
//! computed once and reused by every iteration and load step.

use crate::pressure::assembly::SparseMatrix;
use faer::sparse::linalg::solvers::{Cholesky, Lu, SpSolver, SymbolicCholesky, SymbolicLu};
use faer::Side;

/// Which factorization a solve used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Factorization {
    Cholesky,
    Lu,
}

#[derive(Default)]
pub struct LinearSolver {
    cholesky: Option<SymbolicCholesky<usize>>,
    lu: Option<SymbolicLu<usize>>,
}

impl LinearSolver {
    /// Solves `k x = b` in place of `b`; `symmetric` says whether Cholesky
    /// may be tried. A non-finite result is an error.
    pub fn solve(
        &mut self,
        k: &SparseMatrix,
        symmetric: bool,
        b: &mut [f64],
    ) -> Result<Factorization, String> {
        let used = if symmetric && self.try_cholesky(k, b)? {
            Factorization::Cholesky
        } else {
            self.solve_lu(k, b)?;
            Factorization::Lu
        };
        if b.iter().all(|v| v.is_finite()) {
            Ok(used)
        } else {
            Err(format!(
                "{used:?} solve gave a non-finite increment (singular tangent)"
            ))
        }
    }

    /// `Ok(false)` (and `b` untouched) when the matrix is not positive definite.
    fn try_cholesky(&mut self, k: &SparseMatrix, b: &mut [f64]) -> Result<bool, String> {
        if self.cholesky.is_none() {
            let symbolic = SymbolicCholesky::try_new(k.symbolic(), Side::Lower)
                .map_err(|e| format!("symbolic Cholesky: {e:?}"))?;
            self.cholesky = Some(symbolic);
        }
        let symbolic = self.cholesky.clone().expect("set above");
        match Cholesky::try_new_with_symbolic(symbolic, k.as_faer(), Side::Lower) {
            Ok(llt) => {
                llt.solve_in_place(faer::col::from_slice_mut(b));
                Ok(true)
            }
            Err(faer::sparse::linalg::CholeskyError::NotPositiveDefinite) => Ok(false),
            Err(e) => Err(format!("Cholesky: {e:?}")),
        }
    }

    fn solve_lu(&mut self, k: &SparseMatrix, b: &mut [f64]) -> Result<(), String> {
        if self.lu.is_none() {
            let symbolic =
                SymbolicLu::try_new(k.symbolic()).map_err(|e| format!("symbolic LU: {e:?}"))?;
            self.lu = Some(symbolic);
        }
        let symbolic = self.lu.clone().expect("set above");
        // faer 0.19's sparse LU panics on an exactly zero pivot (lu.rs,
        // `panic!()`); a singular tangent must become an error instead.
        let factor = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            Lu::try_new_with_symbolic(symbolic, k.as_faer())
        }));
        match factor {
            Ok(Ok(lu)) => {
                lu.solve_in_place(faer::col::from_slice_mut(b));
                Ok(())
            }
            Ok(Err(e)) => Err(format!("LU: {e:?}")),
            Err(_) => Err("LU: zero pivot (singular tangent)".to_owned()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 6 × 6 system over two nodes, `a(p, q)` dense.
    fn matrix(a: impl Fn(usize, usize) -> f64) -> SparseMatrix {
        let mut k = SparseMatrix::with_node_groups(2, [&[0usize, 1][..]]);
        k.add_node_block(&[0, 1], a);
        k
    }

    fn residual(k: &SparseMatrix, x: &[f64], b: &[f64]) -> f64 {
        let mut kx = vec![0.0; 6];
        k.mul_vec(x, &mut kx);
        kx.iter()
            .zip(b)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max)
    }

    /// SPD → Cholesky; symmetric indefinite → LU fallback; unsymmetric →
    /// LU; singular → error, never a NaN increment.
    #[test]
    fn cholesky_with_lu_fallback() {
        let b: Vec<f64> = (0..6).map(|i| 1.0 + i as f64).collect();
        let coupling = |p: usize, q: usize| 0.1 / (1.0 + p as f64 + q as f64);
        let cases: [(f64, bool, Factorization); 3] = [
            (4.0, true, Factorization::Cholesky),
            (-4.0, true, Factorization::Lu),
            (4.0, false, Factorization::Lu),
        ];
        for (diag3, symmetric, expected) in cases {
            let skew = if symmetric { 0.0 } else { 0.3 };
            let k = matrix(|p, q| {
                let d = if p == q {
                    if p == 3 {
                        diag3
                    } else {
                        2.0 + p as f64
                    }
                } else {
                    0.0
                };
                d + coupling(p, q) + if p < q { skew } else { 0.0 }
            });
            let mut x = b.clone();
            let used = LinearSolver::default()
                .solve(&k, symmetric, &mut x)
                .unwrap();
            assert_eq!(used, expected);
            assert!(residual(&k, &x, &b) < 1e-12);
        }
        let singular = matrix(|p, q| if p == q && p != 2 { 1.0 } else { 0.0 });
        let mut x = b.clone();
        assert!(LinearSolver::default()
            .solve(&singular, true, &mut x)
            .is_err());
    }
}
