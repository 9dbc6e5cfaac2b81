//! Sparse Cholesky factorisation of a symmetric positive definite matrix on a [`Pattern`]:
//! the fill-reducing ordering and symbolic analysis are done once, numeric refactorisation and
//! solves run in preallocated memory (no allocation in the time-step loop).

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, LltRef, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::{Conj, MatMut, Par, Side};

use crate::error::ModelError;
use crate::linalg::block_chain::{BlockChainFactor, BlockChainLayout};
use crate::linalg::sparse::Pattern;

/// Most right-hand sides solved at once without reallocating the workspace.
pub const MAX_RHS: usize = 4;

/// Column widths of the padded simplicial solve; a factor with a wider column (much fill)
/// is solved by faer's general path.
const PADDED_WIDTHS: [usize; 3] = [4, 8, 16];

/// The analysis of a pattern, shared by all numeric factors on it: the block chain of a
/// planar frame numbered along its members when the pattern is one, else faer's sparse
/// analysis.
#[derive(Debug)]
pub struct SymbolicFactor {
    analysis: Analysis,
}

#[derive(Debug)]
enum Analysis {
    Chain(BlockChainLayout),
    Sparse {
        symbolic: SymbolicCholesky<usize>,
        /// Workspace big enough for a numeric factorisation or a solve with `MAX_RHS` columns.
        workspace: StackReq,
    },
}

impl SymbolicFactor {
    /// Analyses the pattern whose rows are the free DOFs `dofs` (global numbers, node · 6 +
    /// direction; empty if unknown): a block chain if it is one, else AMD ordering and faer's
    /// symbolic factorisation.
    pub fn analyse(pattern: &Pattern, dofs: &[usize]) -> Result<Self, ModelError> {
        if let Some(layout) = BlockChainLayout::detect(pattern, dofs) {
            return Ok(Self {
                analysis: Analysis::Chain(layout),
            });
        }
        Self::analyse_sparse(pattern)
    }

    /// Always faer's general sparse analysis (AMD ordering).
    pub fn analyse_sparse(pattern: &Pattern) -> Result<Self, ModelError> {
        let symbolic = factorize_symbolic_cholesky(
            pattern.symbolic(),
            Side::Lower,
            SymmetricOrdering::Amd,
            Default::default(),
        )
        .map_err(|e| ModelError::Singular(format!("symbolic Cholesky failed: {e:?}")))?;
        let workspace = StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(MAX_RHS, Par::Seq),
        ]);
        Ok(Self {
            analysis: Analysis::Sparse {
                symbolic,
                workspace,
            },
        })
    }

    /// The block chain the factorisation runs over, if the pattern is one.
    pub fn block_chain(&self) -> Option<&BlockChainLayout> {
        match &self.analysis {
            Analysis::Chain(layout) => Some(layout),
            Analysis::Sparse { .. } => None,
        }
    }
}

/// A numeric factor L L^T of one matrix, with its own workspace.
#[derive(Debug)]
pub struct CholeskyFactor {
    numeric: Numeric,
}

#[derive(Debug)]
enum Numeric {
    Chain(BlockChainFactor),
    Sparse(SparseFactor),
}

impl CholeskyFactor {
    /// Allocates an (unfactorised) factor for the given analysis.
    pub fn new(symbolic: &SymbolicFactor) -> Self {
        let numeric = match &symbolic.analysis {
            Analysis::Chain(layout) => Numeric::Chain(BlockChainFactor::new(layout)),
            Analysis::Sparse {
                symbolic,
                workspace,
            } => Numeric::Sparse(SparseFactor::new(symbolic, *workspace)),
        };
        Self { numeric }
    }

    /// Factorises the matrix with `values` on `pattern` in place; fails if it is not positive definite.
    pub fn factorize(
        &mut self,
        symbolic: &SymbolicFactor,
        pattern: &Pattern,
        values: &[f64],
    ) -> Result<(), ModelError> {
        match (&mut self.numeric, &symbolic.analysis) {
            (Numeric::Chain(f), Analysis::Chain(layout)) => f.factorize(layout, values),
            (Numeric::Sparse(f), Analysis::Sparse { symbolic, .. }) => {
                f.factorize(symbolic, pattern, values)
            }
            _ => unreachable!("a factor is made for its own analysis"),
        }
    }

    /// Solves A X = B in place for the columns of `rhs` (column-major, `n` rows each,
    /// at most `MAX_RHS` columns).
    pub fn solve_in_place(&mut self, symbolic: &SymbolicFactor, rhs: &mut [f64]) {
        match (&mut self.numeric, &symbolic.analysis) {
            (Numeric::Chain(f), Analysis::Chain(layout)) => {
                let n = layout.dim();
                for b in rhs.chunks_exact_mut(n) {
                    f.solve_in_place(layout, b);
                }
            }
            (Numeric::Sparse(f), Analysis::Sparse { symbolic, .. }) => {
                f.solve_in_place(symbolic, rhs)
            }
            _ => unreachable!("a factor is made for its own analysis"),
        }
    }
}

/// faer's numeric factor of a general sparse pattern, with the solve's own layout of a
/// simplicial L.
struct SparseFactor {
    values: Vec<f64>,
    buffer: MemBuffer,
    /// Permuted right-hand side of the simplicial solve.
    permuted: Vec<f64>,
    /// 1 / L_jj of a simplicial factor: a solve multiplies instead of dividing, which takes a
    /// division's latency off the chain that runs through every column.
    inverse_diagonal: Vec<f64>,
    /// The entries of a simplicial L below its diagonal, each beside its row, in columns padded
    /// to one width with zeros aimed at a sink row n: the solve's loops then run without
    /// per-column bounds (the frame's columns hold 1 to 4 such entries).
    below_diagonal: Vec<BelowDiagonal>,
    /// Entries per padded column.
    width: usize,
}

/// The padded column width for a simplicial L with these column pointers (0: too wide, solve
/// by faer's general path).
fn padded_width(col_ptr: &[usize]) -> usize {
    let widest = col_ptr
        .windows(2)
        .map(|r| r[1] - r[0] - 1)
        .max()
        .unwrap_or(0);
    PADDED_WIDTHS
        .into_iter()
        .find(|&w| w >= widest)
        .unwrap_or(0)
}

/// An entry L_ij, i > j, of a simplicial factor.
#[derive(Clone, Copy, Debug, Default)]
struct BelowDiagonal {
    value: f64,
    row: usize,
}

impl std::fmt::Debug for SparseFactor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SparseFactor")
            .field("factor_len", &self.values.len())
            .finish_non_exhaustive()
    }
}

impl SparseFactor {
    fn new(symbolic: &SymbolicCholesky<usize>, workspace: StackReq) -> Self {
        let n = symbolic.nrows();
        let width = match symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(l) => padded_width(l.col_ptr()),
            SymbolicCholeskyRaw::Supernodal(_) => 0,
        };
        Self {
            values: vec![0.0; symbolic.len_val()],
            buffer: MemBuffer::new(workspace),
            permuted: vec![0.0; n + 1],
            inverse_diagonal: vec![0.0; n],
            below_diagonal: vec![BelowDiagonal::default(); n * width],
            width,
        }
    }

    fn factorize(
        &mut self,
        symbolic: &SymbolicCholesky<usize>,
        pattern: &Pattern,
        values: &[f64],
    ) -> Result<(), ModelError> {
        let stack = MemStack::new(&mut self.buffer);
        symbolic
            .factorize_numeric_llt(
                &mut self.values,
                pattern.view(values),
                Side::Lower,
                Default::default(),
                Par::Seq,
                stack,
                Default::default(),
            )
            .map_err(|_| {
                ModelError::Singular(
                    "the matrix is not positive definite (a mechanism, or a missing support)"
                        .into(),
                )
            })?;
        if let SymbolicCholeskyRaw::Simplicial(l) = symbolic.raw() {
            self.keep_simplicial_layout(l.col_ptr(), l.row_idx());
        }
        Ok(())
    }

    fn solve_in_place(&mut self, symbolic: &SymbolicCholesky<usize>, rhs: &mut [f64]) {
        let n = symbolic.nrows();
        let ncols = rhs.len() / n;
        debug_assert!(ncols * n == rhs.len() && ncols <= MAX_RHS);
        if let (SymbolicCholeskyRaw::Simplicial(_), Some(perm), 1..) =
            (symbolic.raw(), symbolic.perm(), self.width)
        {
            let (forward, inverse) = perm.arrays();
            for b in rhs.chunks_mut(n) {
                match self.width {
                    4 => self.solve_simplicial::<4>(forward, inverse, b),
                    8 => self.solve_simplicial::<8>(forward, inverse, b),
                    _ => self.solve_simplicial::<16>(forward, inverse, b),
                }
            }
            return;
        }
        let stack = MemStack::new(&mut self.buffer);
        let rhs = MatMut::from_column_major_slice_mut(rhs, n, ncols);
        LltRef::new(symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            Par::Seq,
            stack,
        );
    }
}

impl SparseFactor {
    /// Copies a simplicial L into the solve's layout: reciprocal diagonal, and the entries
    /// below it beside their rows in padded columns. Allocates only on the first factorisation.
    fn keep_simplicial_layout(&mut self, col_ptr: &[usize], row_idx: &[usize]) {
        if self.width == 0 {
            return;
        }
        let n = col_ptr.len() - 1;
        let sink = BelowDiagonal { value: 0.0, row: n };
        self.below_diagonal.fill(sink);
        let padded = self.below_diagonal.chunks_exact_mut(self.width);
        for ((j, range), column) in col_ptr.windows(2).enumerate().zip(padded) {
            let (diagonal, below) = (range[0], range[0] + 1..range[1]);
            self.inverse_diagonal[j] = 1.0 / self.values[diagonal];
            let entries = row_idx[below.clone()].iter().zip(&self.values[below]);
            for (slot, (&row, &value)) in column.iter_mut().zip(entries) {
                *slot = BelowDiagonal { value, row };
            }
        }
    }

    /// P^T L^-T L^-1 P b for a simplicial factor (column-compressed L, diagonal first in each
    /// column), columns padded to `W` entries so the loops over them unroll: for the small,
    /// narrow-banded systems of a time step faer's general path costs 25 instructions per
    /// stored entry, this a few.
    fn solve_simplicial<const W: usize>(
        &mut self,
        forward: &[usize],
        inverse: &[usize],
        b: &mut [f64],
    ) {
        let x = &mut self.permuted;
        let n = x.len() - 1;
        let (padded, _) = self.below_diagonal.as_chunks::<W>();
        let columns = || self.inverse_diagonal.iter().zip(padded).enumerate();
        for (xi, &f) in x.iter_mut().zip(forward) {
            *xi = b[f];
        }
        for (j, (&inverse_diagonal, column)) in columns() {
            let xj = x[j] * inverse_diagonal;
            x[j] = xj;
            for e in column {
                x[e.row] -= e.value * xj;
            }
        }
        // The sink row took the padding's products; it must read as zero going back.
        x[n] = 0.0;
        for (j, (&inverse_diagonal, column)) in columns().rev() {
            let mut sum = x[j];
            for e in column {
                sum -= e.value * x[e.row];
            }
            x[j] = sum * inverse_diagonal;
        }
        for (bi, &i) in b.iter_mut().zip(inverse) {
            *bi = x[i];
        }
    }
}

/// A matrix factorised once and solved many times (statics, eigen iteration).
#[derive(Debug)]
pub struct FactorisedMatrix {
    symbolic: SymbolicFactor,
    factor: CholeskyFactor,
    n: usize,
}

impl FactorisedMatrix {
    /// Analyses and factorises a symmetric positive definite matrix on the free DOFs `dofs`
    /// (see [`SymbolicFactor::analyse`]).
    pub fn new(pattern: &Pattern, dofs: &[usize], values: &[f64]) -> Result<Self, ModelError> {
        let symbolic = SymbolicFactor::analyse(pattern, dofs)?;
        let mut factor = CholeskyFactor::new(&symbolic);
        factor.factorize(&symbolic, pattern, values)?;
        Ok(Self {
            symbolic,
            factor,
            n: pattern.dim(),
        })
    }

    /// Solves A x = b in place; `b` may hold several columns of length n.
    pub fn solve_in_place(&mut self, b: &mut [f64]) {
        for chunk in b.chunks_mut(self.n * MAX_RHS) {
            self.factor.solve_in_place(&self.symbolic, chunk);
        }
    }

    /// Solution of A x = b.
    pub fn solve(&mut self, b: &[f64]) -> Vec<f64> {
        let mut x = b.to_vec();
        self.solve_in_place(&mut x);
        x
    }
}
