//! Symmetric sparse matrices that share one sparsity pattern (stiffness, mass, and any
//! combination of them), stored column-compressed with both triangles.

use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};

/// The sparsity pattern of a square symmetric matrix (both triangles, sorted rows).
#[derive(Clone, Debug)]
pub struct Pattern {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
}

/// Entry (row, column) of two matrices on one pattern, stored with its row.
#[derive(Clone, Copy, Debug)]
pub struct PairedEntry {
    values: [f64; 2],
    row: usize,
}

impl Pattern {
    /// Pattern holding every (row, col) pair given (duplicates merged).
    pub fn from_entries(n: usize, entries: impl IntoIterator<Item = (usize, usize)>) -> Self {
        let mut columns: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (r, c) in entries {
            columns[c].push(r);
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for mut col in columns {
            col.sort_unstable();
            col.dedup();
            row_idx.extend_from_slice(&col);
            col_ptr.push(row_idx.len());
        }
        Self {
            n,
            col_ptr,
            row_idx,
        }
    }

    /// Column pointers and row indices.
    pub fn raw(&self) -> (&[usize], &[usize]) {
        (&self.col_ptr, &self.row_idx)
    }

    /// Matrix dimension.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Position of entry (row, col) in the value array, if stored.
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        let start = self.col_ptr[col];
        let rows = &self.row_idx[start..self.col_ptr[col + 1]];
        rows.binary_search(&row).ok().map(|p| start + p)
    }

    /// The faer view of the pattern.
    pub fn symbolic(&self) -> SymbolicSparseColMatRef<'_, usize> {
        SymbolicSparseColMatRef::new_checked(self.n, self.n, &self.col_ptr, None, &self.row_idx)
    }

    /// A faer matrix view of `values` laid out on this pattern.
    pub fn view<'a>(&'a self, values: &'a [f64]) -> SparseColMatRef<'a, usize, f64> {
        SparseColMatRef::new(self.symbolic(), values)
    }

    /// y = A x for the symmetric matrix with these values.
    pub fn mul_vec(&self, values: &[f64], x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        self.mul_vec_add(values, 1.0, x, y);
    }

    /// y += alpha A x.
    pub fn mul_vec_add(&self, values: &[f64], alpha: f64, x: &[f64], y: &mut [f64]) {
        debug_assert_eq!(values.len(), self.nnz());
        for (c, &xc) in x.iter().enumerate().take(self.n) {
            let ax = alpha * xc;
            if ax == 0.0 {
                continue;
            }
            let range = self.col_ptr[c]..self.col_ptr[c + 1];
            for (&r, &v) in self.row_idx[range.clone()].iter().zip(&values[range]) {
                y[r] += v * ax;
            }
        }
    }

    /// The entries of two matrices on this pattern side by side with their rows, for
    /// [`Pattern::mul_vec_add_pair`].
    pub fn pair(&self, a: &[f64], b: &[f64]) -> Vec<PairedEntry> {
        let entries = self.row_idx.iter().zip(a.iter().zip(b));
        entries
            .map(|(&row, (&a, &b))| PairedEntry {
                values: [a, b],
                row,
            })
            .collect()
    }

    /// out += A x + B y for two symmetric matrices paired on this pattern. By symmetry
    /// column c is row c, so each output entry is one gathered dot product kept in registers.
    pub fn mul_vec_add_pair(&self, pair: &[PairedEntry], x: &[f64], y: &[f64], out: &mut [f64]) {
        debug_assert!(pair.len() == self.nnz());
        for (o, range) in out.iter_mut().zip(self.col_ptr.windows(2)) {
            let mut sum = [0.0; 2];
            for e in &pair[range[0]..range[1]] {
                sum[0] += e.values[0] * x[e.row];
                sum[1] += e.values[1] * y[e.row];
            }
            *o += sum[0] + sum[1];
        }
    }

    /// x^T A y.
    pub fn bilinear(&self, values: &[f64], x: &[f64], y: &[f64]) -> f64 {
        let mut sum = 0.0;
        for (c, &yc) in y.iter().enumerate().take(self.n) {
            let range = self.col_ptr[c]..self.col_ptr[c + 1];
            let mut col = 0.0;
            for (&r, &v) in self.row_idx[range.clone()].iter().zip(&values[range]) {
                col += v * x[r];
            }
            sum += col * yc;
        }
        sum
    }

    /// v^T A v, v^T B v and q^T B q in one pass over two symmetric matrices on this pattern
    /// (the frame's kinetic energy, damping rate and strain energy from M and K), each summed
    /// in the order [`bilinear`](Self::bilinear) sums it.
    pub fn quadratic_forms(&self, a: &[f64], b: &[f64], v: &[f64], q: &[f64]) -> [f64; 3] {
        let mut sums = [0.0; 3];
        for c in 0..self.n {
            let range = self.col_ptr[c]..self.col_ptr[c + 1];
            let mut col = [0.0; 3];
            let entries = self.row_idx[range.clone()]
                .iter()
                .zip(&a[range.clone()])
                .zip(&b[range]);
            for ((&r, &x), &y) in entries {
                col[0] += x * v[r];
                col[1] += y * v[r];
                col[2] += y * q[r];
            }
            sums[0] += col[0] * v[c];
            sums[1] += col[1] * v[c];
            sums[2] += col[2] * q[c];
        }
        sums
    }
}
