//! Lowest natural frequencies and mode shapes of `K phi = w^2 M phi` by subspace iteration
//! on the sparse Cholesky factor of K (Bathe, Finite Element Procedures, §11.6).
//!
//! Each iteration costs q sparse solves and q sparse products with M, so for the few modes
//! needed the cost grows linearly with the DOFs; the Rayleigh–Ritz problem is q x q and dense.

use faer::{Mat, Side};

use crate::error::ModelError;
use crate::linalg::cholesky::FactorisedMatrix;
use crate::structure::assembly::StructuralMatrices;

/// Converged eigenpairs, lowest first; shapes are M-orthonormal over the free DOFs.
#[derive(Clone, Debug)]
pub struct Modes {
    /// Eigenvalues w^2 [rad^2/s^2].
    pub eigenvalues: Vec<f64>,
    /// Mode shapes (free-DOF vectors), `shapes[i]` belongs to `eigenvalues[i]`.
    pub shapes: Vec<Vec<f64>>,
    /// Subspace iterations used.
    pub iterations: usize,
}

impl Modes {
    /// Angular frequency w_i [rad/s] of mode i (0-based).
    pub fn angular_frequency(&self, i: usize) -> f64 {
        self.eigenvalues[i].sqrt()
    }

    /// Natural frequency f_i \[Hz\] of mode i (0-based).
    pub fn frequency_hz(&self, i: usize) -> f64 {
        self.angular_frequency(i) / (2.0 * std::f64::consts::PI)
    }

    /// Number of modes.
    pub fn len(&self) -> usize {
        self.eigenvalues.len()
    }

    /// True when no mode was computed.
    pub fn is_empty(&self) -> bool {
        self.eigenvalues.is_empty()
    }
}

/// Residual of the inverse eigenproblem (see [`inverse_residual`]) at which modes have converged.
const TOLERANCE: f64 = 1e-11;
const MAX_ITERATIONS: usize = 200;

/// The `count` lowest eigenpairs of the free structure.
pub fn lowest_modes(matrices: &StructuralMatrices, count: usize) -> Result<Modes, ModelError> {
    let n = matrices.dim();
    if count == 0 || count > n {
        return Err(ModelError::parameter(
            "number of modes",
            count,
            format!("1 to the number of free DOFs ({n})"),
        ));
    }
    let mut stiffness =
        FactorisedMatrix::new(&matrices.pattern, &matrices.dofs, &matrices.stiffness)?;
    let q = n.min((2 * count).max(count + 8));
    let mut x = starting_subspace(n, q);
    let mut y = Mat::<f64>::zeros(n, q);
    let mut eigenvalues = vec![0.0; q];

    for iteration in 1..=MAX_ITERATIONS {
        // Y = M X, X_new = K^-1 Y.
        for j in 0..q {
            let xj = x.col(j).try_as_col_major().unwrap().as_slice();
            matrices
                .pattern
                .mul_vec(&matrices.mass, xj, column_mut(&mut y, j));
        }
        let mut x_new = y.clone();
        for j in 0..q {
            stiffness.solve_in_place(column_mut(&mut x_new, j));
        }
        let mut m_x = Mat::<f64>::zeros(n, q);
        for j in 0..q {
            let xj = x_new.col(j).try_as_col_major().unwrap().as_slice();
            matrices
                .pattern
                .mul_vec(&matrices.mass, xj, column_mut(&mut m_x, j));
        }
        let was_converged = iteration > 1
            && inverse_residual(&x, &y, &x_new, &m_x, &eigenvalues[..count]) < TOLERANCE;
        // Rayleigh–Ritz: K_r = X_new^T K X_new = X_new^T Y, M_r = X_new^T M X_new.
        let k_r = symmetrised(x_new.transpose() * &y);
        let m_r = symmetrised(x_new.transpose() * &m_x);
        let (values, ritz) = generalised_eigen(&k_r, &m_r)?;
        x = &x_new * &ritz;
        eigenvalues.copy_from_slice(&values);

        if was_converged {
            return Ok(Modes {
                eigenvalues: eigenvalues[..count].to_vec(),
                shapes: (0..count)
                    .map(|j| x.col(j).iter().copied().collect())
                    .collect(),
                iterations: iteration,
            });
        }
    }
    Err(ModelError::NotConverged(format!(
        "subspace iteration for the {count} lowest modes after {MAX_ITERATIONS} iterations"
    )))
}

/// Deterministic, well-spread starting vectors (xorshift), so results are reproducible.
fn starting_subspace(n: usize, q: usize) -> Mat<f64> {
    let mut state = 0x9E37_79B9_7F4A_7C15_u64;
    Mat::from_fn(n, q, |_, _| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    })
}

fn column_mut(m: &mut Mat<f64>, j: usize) -> &mut [f64] {
    m.col_mut(j).try_as_col_major_mut().unwrap().as_slice_mut()
}

fn symmetrised(a: Mat<f64>) -> Mat<f64> {
    let q = a.nrows();
    Mat::from_fn(q, q, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]))
}

/// Solves K_r phi = lambda M_r phi (both q x q, M_r positive definite); returns the
/// eigenvalues ascending and the M_r-orthonormal eigenvectors as columns.
fn generalised_eigen(k_r: &Mat<f64>, m_r: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>), ModelError> {
    let llt = m_r
        .llt(Side::Lower)
        .map_err(|_| ModelError::NotConverged("subspace lost rank (M_r singular)".into()))?;
    let l = llt.L().to_owned();
    // A = L^-1 K_r L^-T.
    let mut a = k_r.clone();
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(
        l.as_ref(),
        a.as_mut(),
        faer::Par::Seq,
    );
    let mut a_t = a.transpose().to_owned();
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(
        l.as_ref(),
        a_t.as_mut(),
        faer::Par::Seq,
    );
    let a = symmetrised(a_t);
    let eig = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| ModelError::NotConverged("Rayleigh–Ritz eigenproblem".into()))?;
    let values: Vec<f64> = (0..a.nrows()).map(|i| eig.S()[i]).collect();
    // phi = L^-T V.
    let mut phi = eig.U().to_owned();
    faer::linalg::triangular_solve::solve_upper_triangular_in_place(
        l.transpose(),
        phi.as_mut(),
        faer::Par::Seq,
    );
    Ok((values, phi))
}

/// Largest residual of the inverse eigenproblem over the requested Ritz pairs (x_i, lambda_i):
/// lambda_i ||K^-1 M x_i - x_i / lambda_i||_M. The operator K^-1 M is well conditioned on the
/// low modes, so this reaches round-off level, unlike the residual of K x = lambda M x.
fn inverse_residual(
    x: &Mat<f64>,
    m_x: &Mat<f64>,
    x_new: &Mat<f64>,
    m_x_new: &Mat<f64>,
    eigenvalues: &[f64],
) -> f64 {
    eigenvalues
        .iter()
        .enumerate()
        .map(|(j, &lambda)| {
            let r2: f64 = (0..x.nrows())
                .map(|i| {
                    let d = x_new[(i, j)] - x[(i, j)] / lambda;
                    let md = m_x_new[(i, j)] - m_x[(i, j)] / lambda;
                    d * md
                })
                .sum();
            lambda * r2.abs().sqrt()
        })
        .fold(0.0, f64::max)
}
