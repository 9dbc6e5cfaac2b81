//! The contact point's low-rank coupling with the frame's step: with `x0 = A^-1 b` and the
//! influence columns `Z = A^-1 N` of the point's DOFs, the solve of `(A + N W N^T) x = b + N h`
//! for any point inertia W and force h is Woodbury's 3 x 3 algebra, so that the coupling
//! iteration at the point never repeats the sparse solve. Also the point's and other
//! functionals of the step's solution as affine functions of the point force.

use nalgebra::{Matrix3, Vector3};

use crate::linalg::cholesky::MAX_RHS;
use crate::moving_contact::point::{PointShape, MAX_ENTRIES};

/// The point's motion at the end of the step for a given inertia and force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointResponse {
    /// N^T q at t_{n+1}.
    pub displacement: Vector3<f64>,
    /// N^T q_dd at t_{n+1}.
    pub acceleration: Vector3<f64>,
    /// Total force on the structure at the point, `force - M_p acceleration`.
    pub force: Vector3<f64>,
}

/// Columns of A^-1 for the DOFs a point shape touches, `g_d = A^-1 e_d`: with them a step
/// needs one sparse solve instead of four (`A^-1 N = sum_d e_d^T N g_d`).
#[derive(Clone, Debug)]
pub(super) struct InfluenceColumns {
    /// Factor slot and its generation the columns belong to.
    pub(super) key: Option<(usize, u64)>,
    pub(super) dofs: [usize; MAX_ENTRIES],
    pub(super) len: usize,
    /// Column j (for `dofs[j]`) at `j * n..(j + 1) * n`.
    pub(super) columns: Vec<f64>,
}

impl InfluenceColumns {
    pub(super) fn new(n: usize) -> Self {
        Self {
            key: None,
            dofs: [0; MAX_ENTRIES],
            len: 0,
            columns: vec![0.0; MAX_ENTRIES * n],
        }
    }

    /// True when the columns are for this factor and cover every DOF of the shape.
    pub(super) fn covers(&self, key: (usize, u64), shape: &PointShape) -> bool {
        if self.key != Some(key) {
            return false;
        }
        let cached = &self.dofs[..self.len];
        // Usually the same DOFs in the same order (the same element); else any subset.
        shape.entries().map(|(d, _)| d).eq(cached.iter().copied())
            || shape.entries().all(|(d, _)| cached.contains(&d))
    }

    /// Makes the columns those of `key`'s factor for the shape's DOFs, solving for them on a
    /// miss. Always this path (never three direct solves) so that a result depends only on its
    /// inputs, not on what was cached before: restoring a state replays bit for bit.
    pub(super) fn refresh(
        &mut self,
        key: (usize, u64),
        shape: &PointShape,
        mut solve: impl FnMut(&mut [f64]),
    ) -> Coupling {
        if self.covers(key, shape) {
            return Coupling::Cached;
        }
        let mut dofs = [0; MAX_ENTRIES];
        let mut len = 0;
        for (d, _) in shape.entries() {
            dofs[len] = d;
            len += 1;
        }
        let n = self.columns.len() / MAX_ENTRIES;
        for (j, &d) in dofs[..len].iter().enumerate() {
            let g = &mut self.columns[j * n..(j + 1) * n];
            g.iter_mut().for_each(|v| *v = 0.0);
            g[d] = 1.0;
        }
        for chunk in self.columns[..len * n].chunks_mut(MAX_RHS * n) {
            solve(chunk);
        }
        self.key = Some(key);
        self.dofs = dofs;
        self.len = len;
        Coupling::Cached
    }

    /// Position of DOF d among the columns.
    pub(super) fn index(&self, d: usize) -> usize {
        self.dofs[..self.len]
            .iter()
            .position(|&x| x == d)
            .expect("covered DOF")
    }
}

/// How the point's coupling columns `Z = A^-1 N` are available for the prepared solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Coupling {
    /// No point: x = x0.
    None,
    /// Z from the cached influence columns.
    Cached,
}

/// A point functional `L^T q` at the end of a prepared step, affine in the point force f:
/// acceleration = L^T x0 + G f, value = L^T q̂ + c_q acceleration, rate = L^T v̂ + c_v
/// acceleration (x0 the step's solution without point force, q̂ and v̂ its predictors).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointFunctional {
    pub(super) value: Vector3<f64>,
    pub(super) rate: Vector3<f64>,
    pub(super) acceleration: Vector3<f64>,
    /// G = L^T A^-1 N.
    pub(super) gain: Matrix3<f64>,
    /// L^T A^-1 g of the base load column g (zero without one).
    pub(super) base: Vector3<f64>,
    pub(super) displacement: f64,
    pub(super) velocity: f64,
}

impl PointFunctional {
    /// Value, rate and second rate of the functional at t_{n+1} for point force `force`.
    pub fn at(&self, force: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        self.at_base(force, 0.0)
    }

    /// The same with the base load column at amplitude `base` (see
    /// [`GeneralizedAlpha::set_base_load`](super::generalized_alpha::GeneralizedAlpha::set_base_load)).
    pub fn at_base(
        &self,
        force: &Vector3<f64>,
        base: f64,
    ) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let acceleration = self.acceleration + self.gain * force + base * self.base;
        (
            self.value + self.displacement * acceleration,
            self.rate + self.velocity * acceleration,
            acceleration,
        )
    }
}

/// A scalar functional `m^T q_dd` at the end of a prepared step or equilibrium, affine in the
/// total point force and the base load's amplitude (the structure's Y momentum rate, say).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScalarFunctional {
    pub(super) value: f64,
    pub(super) base: f64,
    pub(super) gain: Vector3<f64>,
}

impl ScalarFunctional {
    /// m^T q_dd for total point force `force` and base amplitude `base`.
    pub fn at(&self, force: &Vector3<f64>, base: f64) -> f64 {
        self.value + base * self.base + self.gain.dot(force)
    }
}

/// The response `A^-1 g` to the base load column g under one factor (`key` as for the
/// influence columns), solved once per factor.
#[derive(Clone, Debug)]
pub(super) struct BaseResponse {
    pub(super) key: Option<(usize, u64)>,
    pub(super) response: Vec<f64>,
}

/// Solution of `(A + N W N^T) x = b + N h` by Woodbury, from `x0 = A^-1 b` and `Z = A^-1 N`
/// (Z from the cached influence columns of the point's DOFs).
#[derive(Clone, Debug)]
pub(super) struct LowRankSolve {
    /// x0.
    pub(super) columns: Vec<f64>,
    pub(super) shape: PointShape,
    /// N^T x0.
    pub(super) n_x0: Vector3<f64>,
    /// S = N^T Z (symmetric positive definite for SPD A).
    pub(super) s: Matrix3<f64>,
    /// N^T A^-1 g of the base load column (zero without one).
    pub(super) n_base: Vector3<f64>,
    pub(super) n: usize,
    pub(super) coupling: Coupling,
}

impl LowRankSolve {
    pub(super) fn new(n: usize) -> Self {
        Self {
            columns: vec![0.0; n],
            shape: PointShape::default(),
            n_x0: Vector3::zeros(),
            s: Matrix3::zeros(),
            n_base: Vector3::zeros(),
            n,
            coupling: Coupling::None,
        }
    }

    /// Takes b as the right-hand side, leaving the old one in its place as scratch.
    pub(super) fn load(
        &mut self,
        b: &mut Vec<f64>,
        shape: Option<&PointShape>,
        coupling: Coupling,
    ) {
        std::mem::swap(&mut self.columns, b);
        self.coupling = if shape.is_some() {
            coupling
        } else {
            Coupling::None
        };
        if let Some(shape) = shape {
            self.shape = *shape;
        }
    }

    /// Right-hand side to solve in place.
    pub(super) fn rhs_mut(&mut self) -> &mut [f64] {
        &mut self.columns
    }

    /// After the solve: N^T x0 and S = N^T Z.
    pub(super) fn finish_solve(&mut self, influence: &InfluenceColumns) {
        let n = self.n;
        self.n_x0 = self.shape.interpolate(&self.columns[..n]);
        let s = match self.coupling {
            Coupling::None => return,
            Coupling::Cached => {
                // S = sum over the point's DOFs j of (N^T g_j) n_j^T.
                let mut s = Matrix3::zeros();
                for (dj, nj) in self.shape.entries() {
                    let g = &influence.columns[influence.index(dj) * n..][..n];
                    s += self.shape.interpolate(g) * nj.transpose();
                }
                s
            }
        };
        self.s = 0.5 * (s + s.transpose());
    }

    /// Point value N^T x and the effective point force `h - W N^T x`, with the base load
    /// column at amplitude `base`.
    pub(super) fn point(
        &self,
        w: &Matrix3<f64>,
        h: &Vector3<f64>,
        base: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let lhs = Matrix3::identity() + self.s * w;
        let n_x0 = self.n_x0 + base * self.n_base;
        let p = lhs.lu().solve(&(n_x0 + self.s * h)).unwrap_or(n_x0);
        (p, h - w * p)
    }

    /// x = x0 + Z f: the influence columns of the point's DOFs added four at a time, in the
    /// shape's order (each x_i sums its terms in the same order as one column after another).
    pub(super) fn solution_into(
        &self,
        f: &Vector3<f64>,
        influence: &InfluenceColumns,
        base: Option<(f64, &[f64])>,
        x: &mut [f64],
    ) {
        let n = self.n;
        match base {
            Some((amplitude, w)) if amplitude != 0.0 => {
                for ((xi, &x0), &wi) in x.iter_mut().zip(&self.columns[..n]).zip(w) {
                    *xi = x0 + amplitude * wi;
                }
            }
            _ => x.copy_from_slice(&self.columns[..n]),
        }
        if self.coupling == Coupling::None {
            return;
        }
        let mut terms = self.shape.entries().map(|(d, row)| {
            (
                row.dot(f),
                &influence.columns[influence.index(d) * n..][..n],
            )
        });
        loop {
            match [terms.next(), terms.next(), terms.next(), terms.next()] {
                [Some(a), Some(b), Some(c), Some(d)] => add_columns(x, [a, b, c, d]),
                [Some(a), Some(b), Some(c), None] => return add_columns(x, [a, b, c]),
                [Some(a), Some(b), None, _] => return add_columns(x, [a, b]),
                [Some(a), None, ..] => return add_columns(x, [a]),
                _ => return,
            }
        }
    }
}

/// x += c_1 g_1 + ... + c_K g_K, added in that order, in one pass over x.
pub(super) fn add_columns<const K: usize>(x: &mut [f64], terms: [(f64, &[f64]); K]) {
    assert!(terms.iter().all(|(_, g)| g.len() == x.len()));
    for (i, xi) in x.iter_mut().enumerate() {
        let mut sum = *xi;
        for (c, g) in &terms {
            sum += c * g[i];
        }
        *xi = sum;
    }
}
