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
        let lu =
            Lu::try_new_with_symbolic(symbolic, k.as_faer()).map_err(|e| format!("LU: {e:?}"))?;
        lu.solve_in_place(faer::col::from_slice_mut(b));
        Ok(())
    }
}
