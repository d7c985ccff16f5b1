//! Sparse tangent matrix: a CSC pattern built once from node couplings
//! (elements, contact pairs), values overwritten in place every Newton
//! iteration, so the pattern and the symbolic factorization are reused.

use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};

/// Square matrix over `3 × nodes` DOFs (node-major), full (unsymmetric)
/// storage of a structurally symmetric pattern; row indices sorted per column.
#[derive(Clone, Debug)]
pub struct SparseMatrix {
    symbolic: SymbolicSparseColMat<usize>,
    values: Vec<f64>,
}

impl SparseMatrix {
    /// Pattern in which every pair of nodes of a group is coupled (all 3 × 3
    /// DOF blocks), plus every node's own block.
    pub fn with_node_groups<'a>(
        nodes: usize,
        groups: impl IntoIterator<Item = &'a [usize]>,
    ) -> Self {
        let mut neighbours: Vec<Vec<usize>> = (0..nodes).map(|n| vec![n]).collect();
        for group in groups {
            for &a in group {
                neighbours[a].extend_from_slice(group);
            }
        }
        let ndof = 3 * nodes;
        let mut col_ptrs = Vec::with_capacity(ndof + 1);
        let mut row_indices = Vec::new();
        col_ptrs.push(0);
        for list in &mut neighbours {
            list.sort_unstable();
            list.dedup();
            for _component in 0..3 {
                row_indices.extend(list.iter().flat_map(|&n| [3 * n, 3 * n + 1, 3 * n + 2]));
                col_ptrs.push(row_indices.len());
            }
        }
        let values = vec![0.0; row_indices.len()];
        let symbolic = SymbolicSparseColMat::new_checked(ndof, ndof, col_ptrs, None, row_indices);
        Self { symbolic, values }
    }

    /// The pattern of the rows and columns `keep` selects, renumbered in
    /// their order, and for each of its stored entries the storage index of
    /// that entry here (for [`Self::gather_values`]).
    pub fn principal_submatrix(&self, keep: &[bool]) -> (SparseMatrix, Vec<usize>) {
        let mut renumbered = vec![usize::MAX; self.dim()];
        let kept: Vec<usize> = (0..self.dim()).filter(|&d| keep[d]).collect();
        kept.iter()
            .enumerate()
            .for_each(|(new, &old)| renumbered[old] = new);
        let (mut col_ptrs, mut row_indices, mut positions) = (vec![0], Vec::new(), Vec::new());
        for &col in &kept {
            for p in self.symbolic.col_range(col) {
                let row = self.symbolic.row_indices()[p];
                if keep[row] {
                    row_indices.push(renumbered[row]);
                    positions.push(p);
                }
            }
            col_ptrs.push(row_indices.len());
        }
        let n = kept.len();
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptrs, None, row_indices);
        let values = vec![0.0; positions.len()];
        (Self { symbolic, values }, positions)
    }

    /// The storage index in `of` of each entry stored here, where this
    /// pattern is a part of `of`'s over the same DOFs; `None` if it is not.
    pub fn positions_in(&self, of: &SparseMatrix) -> Option<Vec<usize>> {
        let rows = self.symbolic.row_indices();
        (0..self.dim())
            .flat_map(|col| self.symbolic.col_range(col).map(move |p| (rows[p], col)))
            .map(|(row, col)| of.position(row, col))
            .collect()
    }

    /// Whether `other` stores the same entries.
    pub fn same_pattern(&self, other: &SparseMatrix) -> bool {
        let (a, b) = (&self.symbolic, &other.symbolic);
        a.col_ptrs() == b.col_ptrs() && a.row_indices() == b.row_indices()
    }

    /// Takes the values of the matrix `from` this one is a submatrix of, at
    /// the storage `positions` [`Self::principal_submatrix`] gave.
    pub fn gather_values(&mut self, from: &SparseMatrix, positions: &[usize]) {
        self.values
            .iter_mut()
            .zip(positions)
            .for_each(|(v, &p)| *v = from.values[p]);
    }

    /// Number of rows (= columns).
    pub fn dim(&self) -> usize {
        self.symbolic.nrows()
    }

    /// Stored entries.
    pub fn nnz(&self) -> usize {
        self.values.len()
    }

    pub fn fill_zero(&mut self) {
        self.values.fill(0.0);
    }

    /// Storage index of entry `(row, col)`, if in the pattern.
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        let range = self.symbolic.col_range(col);
        let rows = &self.symbolic.row_indices()[range.clone()];
        rows.binary_search(&row).ok().map(|k| range.start + k)
    }

    /// Stored entries of column `col`.
    pub fn column_length(&self, col: usize) -> usize {
        self.symbolic.col_range(col).len()
    }

    /// Entry `(row, col)` (0 outside the pattern).
    pub fn get(&self, row: usize, col: usize) -> f64 {
        self.position(row, col).map_or(0.0, |p| self.values[p])
    }

    /// Adds `value` to the entry stored at `position` (from [`Self::position`]).
    pub fn add_at(&mut self, position: usize, value: f64) {
        self.values[position] += value;
    }

    /// Storage index of the `3 × 3` block of each node pair of `nodes`
    /// (its `(0, 0)` entry), column node outer, row node inner.
    ///
    /// # Panics
    /// If a node pair is not coupled in the pattern.
    pub fn block_starts<'a>(&'a self, nodes: &'a [usize]) -> impl Iterator<Item = usize> + 'a {
        nodes.iter().flat_map(move |&nb| {
            nodes.iter().map(move |&na| {
                self.position(3 * na, 3 * nb)
                    .expect("node pair outside the sparsity pattern")
            })
        })
    }

    /// Adds the dense block `entry(p, q)` over the node-major DOFs of `nodes`
    /// (`p`, `q` local DOF indices).
    ///
    /// # Panics
    /// If a node pair is not coupled in the pattern.
    pub fn add_node_block(&mut self, nodes: &[usize], entry: impl Fn(usize, usize) -> f64) {
        let starts: Vec<usize> = self.block_starts(nodes).collect();
        self.add_node_block_at(nodes, starts.into_iter(), entry);
    }

    /// [`Self::add_node_block`] with the blocks' storage indices given, as
    /// [`Self::block_starts`] lists them.
    pub fn add_node_block_at(
        &mut self,
        nodes: &[usize],
        mut starts: impl Iterator<Item = usize>,
        entry: impl Fn(usize, usize) -> f64,
    ) {
        let col_ptrs = self.symbolic.col_ptrs();
        for (b, &nb) in nodes.iter().enumerate() {
            // A node's three columns share one pattern, and its three DOFs
            // are consecutive rows.
            let column_length = col_ptrs[3 * nb + 1] - col_ptrs[3 * nb];
            for a in 0..nodes.len() {
                let first = starts.next().expect("a storage index per node pair");
                for j in 0..3 {
                    for i in 0..3 {
                        self.values[first + j * column_length + i] += entry(3 * a + i, 3 * b + j);
                    }
                }
            }
        }
    }

    /// `y = A x`.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        y.fill(0.0);
        for (col, &xc) in x.iter().enumerate() {
            for p in self.symbolic.col_range(col) {
                y[self.symbolic.row_indices()[p]] += self.values[p] * xc;
            }
        }
    }

    /// Applies `f(row, col, &mut value)` to every stored entry.
    pub fn for_each_mut(&mut self, mut f: impl FnMut(usize, usize, &mut f64)) {
        for col in 0..self.dim() {
            for p in self.symbolic.col_range(col) {
                f(self.symbolic.row_indices()[p], col, &mut self.values[p]);
            }
        }
    }

    /// Stored values, column by column.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Takes the values of a matrix of the same pattern.
    ///
    /// # Panics
    /// If the number of stored entries differs.
    pub fn copy_values_from(&mut self, other: &SparseMatrix) {
        self.values.copy_from_slice(&other.values);
    }

    pub fn symbolic(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.symbolic.as_ref()
    }

    pub fn as_faer(&self) -> SparseColMatRef<'_, usize, f64> {
        SparseColMatRef::new(self.symbolic.as_ref(), self.values.as_slice())
    }
}
