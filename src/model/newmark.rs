//! Newmark time integration of `M q_dd + C q_d + K q = f` (Rayleigh C) with an optional rigid
//! point inertia `N M_p N^T` that changes every step, solved by Sherman–Morrison–Woodbury over
//! the once-factorised effective stiffness (Newmark 1959; Bathe, §9.2.4).
//!
//! A step runs in two stages so that a coupled subsystem can iterate at the point alone:
//! [`Newmark::prepare`] does the four sparse solves (predictor and the three columns of
//! `K_eff^-1 N`); [`Newmark::point_response`] then gives, in 3 x 3 algebra, the point's motion for
//! any point inertia and force; [`Newmark::finish`] updates the full state once.

use std::sync::Arc;

use nalgebra::{Matrix3, Vector3};

use super::assembly::StructuralMatrices;
use super::block_chain::{BlockChainLayout, BlockChainPair};
use super::cholesky::{CholeskyFactor, SymbolicFactor, MAX_RHS};
use super::damping::Rayleigh;
use super::error::ModelError;
use super::point::PointShape;
use super::sparse::{PairedEntry, Pattern};

/// Newmark's parameters; the default is the average-acceleration rule (gamma 1/2, beta 1/4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewmarkParameters {
    pub gamma: f64,
    pub beta: f64,
}

impl Default for NewmarkParameters {
    fn default() -> Self {
        Self {
            gamma: 0.5,
            beta: 0.25,
        }
    }
}

/// Displacements, velocities and accelerations of the free DOFs (relative to the base).
#[derive(Debug, PartialEq)]
pub struct StructuralState {
    pub q: Vec<f64>,
    pub q_d: Vec<f64>,
    pub q_dd: Vec<f64>,
}

// By hand so that `clone_from` copies into the existing buffers (a per-step backup).
impl Clone for StructuralState {
    fn clone(&self) -> Self {
        Self {
            q: self.q.clone(),
            q_d: self.q_d.clone(),
            q_dd: self.q_dd.clone(),
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.q.clone_from(&source.q);
        self.q_d.clone_from(&source.q_d);
        self.q_dd.clone_from(&source.q_dd);
    }
}

impl StructuralState {
    /// The structure at rest, undeformed.
    pub fn at_rest(n: usize) -> Self {
        Self {
            q: vec![0.0; n],
            q_d: vec![0.0; n],
            q_dd: vec![0.0; n],
        }
    }

    /// Kinetic plus strain energy, 1/2 q_d^T M q_d + 1/2 q^T K q.
    pub fn mechanical_energy(&self, matrices: &StructuralMatrices) -> f64 {
        let p = &matrices.pattern;
        0.5 * p.bilinear(&matrices.mass, &self.q_d, &self.q_d)
            + 0.5 * p.bilinear(&matrices.stiffness, &self.q, &self.q)
    }
}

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
struct InfluenceColumns {
    /// Factor slot and its generation the columns belong to.
    key: Option<(usize, u64)>,
    dofs: [usize; 12],
    len: usize,
    /// Column j (for `dofs[j]`) at `j * n..(j + 1) * n`.
    columns: Vec<f64>,
}

impl InfluenceColumns {
    fn new(n: usize) -> Self {
        Self {
            key: None,
            dofs: [0; 12],
            len: 0,
            columns: vec![0.0; 12 * n],
        }
    }

    /// True when the columns are for this factor and cover every DOF of the shape.
    fn covers(&self, key: (usize, u64), shape: &PointShape) -> bool {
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
    fn refresh(
        &mut self,
        key: (usize, u64),
        shape: &PointShape,
        factor: &mut CholeskyFactor,
        symbolic: &SymbolicFactor,
    ) -> Coupling {
        if self.covers(key, shape) {
            return Coupling::Cached;
        }
        let mut dofs = [0; 12];
        let mut len = 0;
        for (d, _) in shape.entries() {
            dofs[len] = d;
            len += 1;
        }
        let n = self.columns.len() / 12;
        for (j, &d) in dofs[..len].iter().enumerate() {
            let g = &mut self.columns[j * n..(j + 1) * n];
            g.iter_mut().for_each(|v| *v = 0.0);
            g[d] = 1.0;
        }
        for chunk in self.columns[..len * n].chunks_mut(MAX_RHS * n) {
            factor.solve_in_place(symbolic, chunk);
        }
        self.key = Some(key);
        self.dofs = dofs;
        self.len = len;
        Coupling::Cached
    }

    /// Position of DOF d among the columns.
    fn index(&self, d: usize) -> usize {
        self.dofs[..self.len]
            .iter()
            .position(|&x| x == d)
            .expect("covered DOF")
    }
}

/// The cache key of M's factor among the influence columns' owners (K_eff slots are 0, 1, 2).
const MASS_FACTOR_KEY: (usize, u64) = (usize::MAX, 0);

/// How the point's coupling columns `Z = A^-1 N` are available for the prepared solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Coupling {
    /// No point: x = x0.
    None,
    /// Z from the cached influence columns.
    Cached,
}

/// A point functional `L^T q` at the end of a prepared step, affine in the point force f:
/// value = L^T x0 + G f, rate = c1 value - L^T V*, acceleration = c0 value - L^T A*.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointFunctional {
    value: Vector3<f64>,
    rate: Vector3<f64>,
    acceleration: Vector3<f64>,
    /// G = L^T K_eff^-1 N.
    gain: Matrix3<f64>,
    c0: f64,
    c1: f64,
}

impl PointFunctional {
    /// Value, rate and second rate of the functional at t_{n+1} for point force `force`.
    pub fn at(&self, force: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let dv = self.gain * force;
        (
            self.value + dv,
            self.rate + self.c1 * dv,
            self.acceleration + self.c0 * dv,
        )
    }
}

/// Solution of `(A + N W N^T) x = b + N h` by Woodbury, from `x0 = A^-1 b` and `Z = A^-1 N`
/// (Z from the cached influence columns of the point's DOFs).
#[derive(Clone, Debug)]
struct LowRankSolve {
    /// x0.
    columns: Vec<f64>,
    shape: PointShape,
    /// N^T x0.
    n_x0: Vector3<f64>,
    /// S = N^T Z (symmetric positive definite for SPD A).
    s: Matrix3<f64>,
    n: usize,
    coupling: Coupling,
}

impl LowRankSolve {
    fn new(n: usize) -> Self {
        Self {
            columns: vec![0.0; n],
            shape: PointShape::default(),
            n_x0: Vector3::zeros(),
            s: Matrix3::zeros(),
            n,
            coupling: Coupling::None,
        }
    }

    /// Takes b as the right-hand side, leaving the old one in its place as scratch.
    fn load(&mut self, b: &mut Vec<f64>, shape: Option<&PointShape>, coupling: Coupling) {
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
    fn rhs_mut(&mut self) -> &mut [f64] {
        &mut self.columns
    }

    /// After the solve: N^T x0 and S = N^T Z.
    fn finish_solve(&mut self, influence: &InfluenceColumns) {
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

    /// Point value N^T x and the effective point force `h - W N^T x`.
    fn point(&self, w: &Matrix3<f64>, h: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let lhs = Matrix3::identity() + self.s * w;
        let p = lhs
            .lu()
            .solve(&(self.n_x0 + self.s * h))
            .unwrap_or(self.n_x0);
        (p, h - w * p)
    }

    /// x = x0 + Z f: the influence columns of the point's DOFs added four at a time, in the
    /// shape's order (each x_i sums its terms in the same order as one column after another).
    fn solution_into(&self, f: &Vector3<f64>, influence: &InfluenceColumns, x: &mut [f64]) {
        let n = self.n;
        x.copy_from_slice(&self.columns[..n]);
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
fn add_columns<const K: usize>(x: &mut [f64], terms: [(f64, &[f64]); K]) {
    assert!(terms.iter().all(|(_, g)| g.len() == x.len()));
    for (i, xi) in x.iter_mut().enumerate() {
        let mut sum = *xi;
        for (c, g) in &terms {
            sum += c * g[i];
        }
        *xi = sum;
    }
}

/// Two matrices on the structure's pattern side by side, for `out += A x + B y` in one pass:
/// as 3 × 3 blocks when the structure is a planar block chain, else as paired entries of the
/// sparse pattern.
#[derive(Debug)]
enum PairedProduct {
    Sparse(Vec<PairedEntry>),
    Chain(BlockChainPair),
}

impl PairedProduct {
    fn new(pattern: &Pattern, chain: Option<&BlockChainLayout>, a: &[f64], b: &[f64]) -> Self {
        match chain {
            Some(layout) => Self::Chain(BlockChainPair::new(layout, a, b)),
            None => Self::Sparse(pattern.pair(a, b)),
        }
    }

    /// out += A x + B y.
    fn mul_vec_add(
        &mut self,
        pattern: &Pattern,
        chain: Option<&BlockChainLayout>,
        x: &[f64],
        y: &[f64],
        out: &mut [f64],
    ) {
        match (self, chain) {
            (Self::Chain(pair), Some(layout)) => pair.mul_vec_add(layout, x, y, out),
            (Self::Sparse(pair), _) => pattern.mul_vec_add_pair(pair, x, y, out),
            (Self::Chain(_), None) => unreachable!("a block product has its chain"),
        }
    }
}

/// A factor of K_eff for one step length, remembered for reuse.
#[derive(Debug)]
struct CachedFactor {
    dt: f64,
    last_used: u64,
    /// Bumped at each refactorisation, so influence columns of an old factor are not reused.
    generation: u64,
    factor: CholeskyFactor,
}

/// Relative difference within which a step length counts as the nominal one.
const NOMINAL_TOLERANCE: f64 = 1e-12;

/// How many distinct step lengths keep their factor (the nominal step and the cut sub-steps).
const FACTOR_CACHE: usize = 3;

/// The Newmark integrator over a structure.
#[derive(Debug)]
pub struct Newmark {
    matrices: Arc<StructuralMatrices>,
    damping: Rayleigh,
    params: NewmarkParameters,
    symbolic: SymbolicFactor,
    factors: Vec<CachedFactor>,
    mass_factor: CholeskyFactor,
    clock: u64,
    /// Scratch values of K_eff on the shared pattern.
    effective: Vec<f64>,
    /// Newmark predictor A* = c0 q + c2 q_d + c3 q_dd, with q_dd(n+1) = c0 q(n+1) - A*.
    a_star: Vec<f64>,
    /// Velocity predictor V* = c1 q + c4 q_d + c5 q_dd, with q_d(n+1) = c1 q(n+1) - V*.
    v_star: Vec<f64>,
    /// M and C = alpha_M M + beta_K K side by side: a step's inertia and damping load is
    /// M A* + C V*, one product.
    mass_damping: PairedProduct,
    /// -K and -C: the equilibrium residual at a forcing jump is load - K q - C q_d.
    restoring: PairedProduct,
    /// Step lengths this close (relative) to it use its factor: master step jitter.
    nominal_dt: f64,
    b: Vec<f64>,
    solve: LowRankSolve,
    influence: InfluenceColumns,
    /// The same columns under M's factor, for the consistent accelerations at forcing jumps.
    mass_influence: InfluenceColumns,
    /// Step length of the prepared step (0 when none is prepared).
    dt: f64,
    factorisations: usize,
}

impl Newmark {
    /// Analyses the effective-stiffness pattern and factorises M (for consistent accelerations).
    pub fn new(
        matrices: Arc<StructuralMatrices>,
        damping: Rayleigh,
        params: NewmarkParameters,
    ) -> Result<Self, ModelError> {
        let n = matrices.dim();
        let symbolic = SymbolicFactor::analyse(&matrices.pattern, &matrices.dofs)?;
        let mut mass_factor = CholeskyFactor::new(&symbolic);
        mass_factor.factorize(&symbolic, &matrices.pattern, &matrices.mass)?;
        let factors = (0..FACTOR_CACHE)
            .map(|_| CachedFactor {
                dt: f64::NAN,
                last_used: 0,
                generation: 0,
                factor: CholeskyFactor::new(&symbolic),
            })
            .collect();
        let (pattern, chain) = (&matrices.pattern, symbolic.block_chain());
        let damping_values: Vec<f64> = (matrices.mass.iter().zip(&matrices.stiffness))
            .map(|(m, k)| damping.alpha_m * m + damping.beta_k * k)
            .collect();
        let minus = |v: &[f64]| v.iter().map(|x| -x).collect::<Vec<f64>>();
        let mass_damping = PairedProduct::new(pattern, chain, &matrices.mass, &damping_values);
        let restoring = PairedProduct::new(
            pattern,
            chain,
            &minus(&matrices.stiffness),
            &minus(&damping_values),
        );
        Ok(Self {
            effective: vec![0.0; matrices.pattern.nnz()],
            mass_damping,
            restoring,
            matrices,
            damping,
            params,
            symbolic,
            factors,
            mass_factor,
            clock: 0,
            a_star: vec![0.0; n],
            v_star: vec![0.0; n],
            b: vec![0.0; n],
            nominal_dt: f64::NAN,
            solve: LowRankSolve::new(n),
            influence: InfluenceColumns::new(n),
            mass_influence: InfluenceColumns::new(n),
            dt: 0.0,
            factorisations: 0,
        })
    }

    /// The structure this integrator advances.
    pub fn matrices(&self) -> &Arc<StructuralMatrices> {
        &self.matrices
    }

    /// Rayleigh damping in use.
    pub fn damping(&self) -> Rayleigh {
        self.damping
    }

    /// Sets the usual internal step: steps within 1e-12 of it (relative) reuse its factor.
    pub fn set_nominal_step(&mut self, dt: f64) {
        self.nominal_dt = dt;
    }

    /// Length of the prepared step (the nominal one when it was snapped to it).
    pub fn prepared_step(&self) -> f64 {
        self.dt
    }

    /// Number of numeric factorisations of K_eff so far (for benchmarks and tests).
    pub fn factorisation_count(&self) -> usize {
        self.factorisations
    }

    /// c0 = 1/(beta dt^2), the factor of the point inertia in K_eff.
    fn c0(&self, dt: f64) -> f64 {
        1.0 / (self.params.beta * dt * dt)
    }

    /// Index of the cached factor of K_eff for `dt`, factorising it if needed.
    fn effective_factor(&mut self, dt: f64) -> Result<usize, ModelError> {
        self.clock += 1;
        if let Some(i) = self.factors.iter().position(|f| f.dt == dt) {
            self.factors[i].last_used = self.clock;
            return Ok(i);
        }
        let i = (0..self.factors.len())
            .min_by_key(|&i| self.factors[i].last_used)
            .expect("cache is not empty");
        let NewmarkParameters { gamma, beta } = self.params;
        let c0 = 1.0 / (beta * dt * dt);
        let c1 = gamma / (beta * dt);
        let (ck, cm) = (
            1.0 + c1 * self.damping.beta_k,
            c0 + c1 * self.damping.alpha_m,
        );
        let m = &self.matrices;
        for ((e, k), mm) in self.effective.iter_mut().zip(&m.stiffness).zip(&m.mass) {
            *e = ck * k + cm * mm;
        }
        let slot = &mut self.factors[i];
        slot.dt = f64::NAN;
        slot.factor
            .factorize(&self.symbolic, &m.pattern, &self.effective)?;
        slot.dt = dt;
        slot.generation += 1;
        slot.last_used = self.clock;
        self.factorisations += 1;
        Ok(i)
    }

    /// Stage 1 of a step of length `dt` from `state` with external load `load` at t_{n+1}
    /// (free DOFs) and, optionally, the shape of a point carrying an implicit inertia.
    pub fn prepare(
        &mut self,
        state: &StructuralState,
        dt: f64,
        load: &[f64],
        point: Option<&PointShape>,
    ) -> Result<(), ModelError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ModelError::parameter("time step", dt, "a finite value > 0"));
        }
        // Steps that differ from the nominal one only in the last bits (a master's t(i+1) - t(i))
        // are taken as the nominal step: a relative change of at most 1e-12 in the step length.
        let dt = if (dt - self.nominal_dt).abs() <= NOMINAL_TOLERANCE * self.nominal_dt {
            self.nominal_dt
        } else {
            dt
        };
        let slot = self.effective_factor(dt)?;
        let NewmarkParameters { gamma, beta } = self.params;
        let (c0, c1) = (1.0 / (beta * dt * dt), gamma / (beta * dt));
        let (c2, c3) = (1.0 / (beta * dt), 0.5 / beta - 1.0);
        let (c4, c5) = (gamma / beta - 1.0, dt * (0.5 * gamma / beta - 1.0));
        // b = f + M A* + C V*: the load, inertia and damping parts.
        let predictors = self.a_star.iter_mut().zip(self.v_star.iter_mut());
        let state_now = state.q.iter().zip(&state.q_d).zip(&state.q_dd);
        for ((a_star, v_star), ((&q, &v), &a)) in predictors.zip(state_now) {
            *a_star = c0 * q + c2 * v + c3 * a;
            *v_star = c1 * q + c4 * v + c5 * a;
        }
        self.b.copy_from_slice(load);
        self.mass_damping.mul_vec_add(
            &self.matrices.pattern,
            self.symbolic.block_chain(),
            &self.a_star,
            &self.v_star,
            &mut self.b,
        );

        let coupling = match point {
            Some(shape) => self.coupling_for(slot, shape),
            None => Coupling::None,
        };
        self.solve.load(&mut self.b, point, coupling);
        let factor = &mut self.factors[slot].factor;
        factor.solve_in_place(&self.symbolic, self.solve.rhs_mut());
        self.solve.finish_solve(&self.influence);
        self.dt = dt;
        Ok(())
    }

    /// Influence columns for the point's DOFs under the factor in `slot`, built on a miss.
    fn coupling_for(&mut self, slot: usize, shape: &PointShape) -> Coupling {
        let key = (slot, self.factors[slot].generation);
        let factor = &mut self.factors[slot].factor;
        self.influence.refresh(key, shape, factor, &self.symbolic)
    }

    /// Stage 2: the point's motion at t_{n+1} if it carries inertia `inertia` (M_p, symmetric
    /// positive semi-definite) and force `force` (everything but -M_p N^T q_dd). Cheap: 3 x 3 only.
    pub fn point_response(&self, inertia: &Matrix3<f64>, force: &Vector3<f64>) -> PointResponse {
        let c0 = self.c0(self.dt);
        // N^T A*: the point's part of the acceleration predictor of the prepared step.
        let a_star_p = self.solve.shape.interpolate(&self.a_star);
        let w = inertia * c0;
        let h = force + inertia * a_star_p;
        let (displacement, total_force) = self.solve.point(&w, &h);
        PointResponse {
            displacement,
            acceleration: c0 * displacement - a_star_p,
            force: total_force,
        }
    }

    /// Another point functional `shape^T q` (e.g. N' or N'' of the contact) at t_{n+1} as an
    /// affine function of the total point force of the prepared step: evaluate it with
    /// [`PointFunctional::at`] in 3 x 3 algebra, as often as a coupling iteration needs.
    pub fn functional(&self, shape: &PointShape) -> PointFunctional {
        let n = self.matrices.dim();
        let value = shape.interpolate(&self.solve.columns[..n]);
        let gain = match self.solve.coupling {
            Coupling::None => Matrix3::zeros(),
            Coupling::Cached => {
                // shape^T Z = sum over the point's DOFs d of (shape^T g_d) (row of N at d)^T.
                let mut gain = Matrix3::zeros();
                for (d, row) in self.solve.shape.entries() {
                    let g = &self.influence.columns[self.influence.index(d) * n..][..n];
                    gain += shape.interpolate(g) * row.transpose();
                }
                gain
            }
        };
        let NewmarkParameters { gamma, beta } = self.params;
        let (c0, c1) = (self.c0(self.dt), gamma / (beta * self.dt));
        PointFunctional {
            value,
            rate: c1 * value - shape.interpolate(&self.v_star),
            acceleration: c0 * value - shape.interpolate(&self.a_star),
            gain,
            c0,
            c1,
        }
    }

    /// Stage 3: completes the step with the total point force on the structure (from
    /// [`point_response`](Self::point_response); ignored without a point).
    pub fn finish(&mut self, state: &mut StructuralState, point_force: &Vector3<f64>) {
        let dt = self.dt;
        let NewmarkParameters { gamma, .. } = self.params;
        let c0 = self.c0(dt);
        // New displacement into b (scratch), then a and v from the Newmark relations.
        self.solve
            .solution_into(point_force, &self.influence, &mut self.b);
        let state_new = state
            .q
            .iter_mut()
            .zip(state.q_d.iter_mut())
            .zip(state.q_dd.iter_mut());
        for (((q, v), a), (&q_new, &a_star)) in state_new.zip(self.b.iter().zip(&self.a_star)) {
            let a_new = c0 * q_new - a_star;
            *v += dt * ((1.0 - gamma) * *a + gamma * a_new);
            *a = a_new;
            *q = q_new;
        }
        self.dt = 0.0;
    }

    /// One plain step without a point inertia.
    pub fn step(
        &mut self,
        state: &mut StructuralState,
        dt: f64,
        load: &[f64],
    ) -> Result<(), ModelError> {
        self.prepare(state, dt, load, None)?;
        self.finish(state, &Vector3::zeros());
        Ok(())
    }

    /// Sets `state.q_dd` to the acceleration in equilibrium with `load`, the current q and q_d,
    /// and optionally a point of inertia `M_p` carrying `force`:
    /// `(M + N M_p N^T) q_dd = load - C q_d - K q + N force`. Returns the point's response.
    pub fn equilibrate_acceleration(
        &mut self,
        state: &mut StructuralState,
        load: &[f64],
        point: Option<(&PointShape, &Matrix3<f64>, &Vector3<f64>)>,
    ) -> PointResponse {
        // b = load - K q - C q_d, in one product.
        self.b.copy_from_slice(load);
        self.restoring.mul_vec_add(
            &self.matrices.pattern,
            self.symbolic.block_chain(),
            &state.q,
            &state.q_d,
            &mut self.b,
        );
        // M's factor never changes: its influence columns stay valid while the point stays in
        // one element, so a forcing jump costs one solve (input mode has one every step).
        let coupling = point.map_or(Coupling::None, |p| {
            self.mass_influence
                .refresh(MASS_FACTOR_KEY, p.0, &mut self.mass_factor, &self.symbolic)
        });
        self.solve.load(&mut self.b, point.map(|p| p.0), coupling);
        self.mass_factor
            .solve_in_place(&self.symbolic, self.solve.rhs_mut());
        self.solve.finish_solve(&self.mass_influence);
        let (inertia, force) = point.map_or((Matrix3::zeros(), Vector3::zeros()), |p| (*p.1, *p.2));
        let (acceleration, total_force) = self.solve.point(&inertia, &force);
        self.solve
            .solution_into(&total_force, &self.mass_influence, &mut state.q_dd);
        PointResponse {
            displacement: point.map_or(Vector3::zeros(), |p| p.0.interpolate(&state.q)),
            acceleration,
            force: total_force,
        }
    }
}
