//! Time integration of `M q_dd + C q_d + K q = f` (Rayleigh C) by the generalized-α method
//! (Chung & Hulbert 1993) in the form of Arnold & Brüls (2007): the equation of motion holds at
//! every step end, in the true accelerations, and a pseudo-acceleration `ã` carries the method's
//! numerical dissipation,
//!
//!   (1 - α_m) ã_{n+1} + α_m ã_n = (1 - α_f) q_dd_{n+1} + α_f q_dd_n,
//!   q_{n+1} = q_n + h q_d_n + h² ((1/2 - β) ã_n + β ã_{n+1}),
//!   q_d_{n+1} = q_d_n + h ((1 - γ) ã_n + γ ã_{n+1}).
//!
//! The spectral radius ρ∞ at ω h → ∞ sets α_m = (2ρ∞ - 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1),
//! γ = 1/2 - α_m + α_f, β = (γ + 1/2)²/4: second order for every ρ∞ in [0, 1], and ρ∞ = 1 is
//! Newmark's average-acceleration rule (γ = 1/2, β = 1/4, ã = q_dd). Because equilibrium holds
//! at t_{n+1}, an implicit point inertia `N M_p N^T` (trolley and payload), the point's force
//! and every output that contains accelerations stay exactly as in Newmark's method.
//!
//! The step is solved for the new accelerations (the "a-form"): `(M + h γ' C + h² β' K) q_dd =
//! f - C v̂ - K q̂` with predictors q̂, v̂. Unlike the displacement form, whose
//! `q_dd = (q - q̂) / (β h²)` cancels catastrophically, it stays well conditioned for steps of
//! any length: a sub-step of 1e-12 s is as exact as an equilibrium solve.
//!
//! A step runs in two stages so that a coupled subsystem can iterate at the point alone:
//! [`GeneralizedAlpha::prepare`] does the sparse solve (the predictor; the columns of `A^-1 N`
//! are cached); [`GeneralizedAlpha::point_response`] then gives, in 3 x 3 algebra, the point's
//! motion for any point inertia and force (Sherman–Morrison–Woodbury, in
//! [`point_coupling`](super::point_coupling)); [`GeneralizedAlpha::finish`] updates the full
//! state once. The step matrix's factors are kept per step length
//! (`step_factors.rs`).

use std::sync::Arc;

use nalgebra::{Matrix3, Vector3};

use crate::dynamics::damping::Rayleigh;
use crate::error::ModelError;
use crate::linalg::block_chain::{BlockChainLayout, BlockChainPair};
use crate::linalg::cholesky::{CholeskyFactor, SymbolicFactor};
use crate::linalg::sparse::{PairedEntry, Pattern};

pub use super::period_correction::PeriodCorrection;
use super::point_coupling::{BaseResponse, Coupling, InfluenceColumns, LowRankSolve};
pub use super::point_coupling::{PointFunctional, PointResponse, ScalarFunctional};
use super::step_factors::{StepFactors, FACTOR_CACHE};
use crate::moving_contact::point::PointShape;
use crate::structure::assembly::StructuralMatrices;

/// The method's parameters (Chung & Hulbert's α_m, α_f, γ, β); the default is Newmark's
/// average-acceleration rule (ρ∞ = 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeneralizedAlphaParameters {
    pub alpha_m: f64,
    pub alpha_f: f64,
    pub gamma: f64,
    pub beta: f64,
}

impl Default for GeneralizedAlphaParameters {
    fn default() -> Self {
        Self::generalized_alpha(1.0)
    }
}

impl GeneralizedAlphaParameters {
    /// Generalized-α with spectral radius `rho_inf` (in [0, 1]) at infinite frequency.
    pub fn generalized_alpha(rho_inf: f64) -> Self {
        let alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
        let alpha_f = rho_inf / (rho_inf + 1.0);
        let gamma = 0.5 - alpha_m + alpha_f;
        Self {
            alpha_m,
            alpha_f,
            gamma,
            beta: 0.25 * (gamma + 0.5) * (gamma + 0.5),
        }
    }

    /// (1 - α_f) / (1 - α_m): how much of the step's new acceleration enters ã_{n+1}.
    fn weight(&self) -> f64 {
        (1.0 - self.alpha_f) / (1.0 - self.alpha_m)
    }

    /// The coefficients of a step of length h.
    fn step(&self, h: f64) -> StepCoefficients {
        let r = self.weight();
        let inv = 1.0 / (1.0 - self.alpha_m);
        StepCoefficients {
            h,
            displacement: h * h * self.beta * r,
            velocity: h * self.gamma * r,
            new_acceleration: r,
            old_acceleration: self.alpha_f * inv,
            old_pseudo: self.alpha_m * inv,
            beta: self.beta,
            gamma: self.gamma,
        }
    }
}

/// One step's coefficients: q_{n+1} = q̂ + `displacement` q_dd_{n+1},
/// q_d_{n+1} = v̂ + `velocity` q_dd_{n+1},
/// ã_{n+1} = `new_acceleration` q_dd_{n+1} + `old_acceleration` q_dd_n - `old_pseudo` ã_n.
#[derive(Clone, Copy, Debug, PartialEq)]
struct StepCoefficients {
    h: f64,
    displacement: f64,
    velocity: f64,
    new_acceleration: f64,
    old_acceleration: f64,
    old_pseudo: f64,
    beta: f64,
    gamma: f64,
}

/// Displacements, velocities and accelerations of the free DOFs (relative to the base), and
/// the integrator's pseudo-acceleration ã (equal to q_dd for the average-acceleration rule).
#[derive(Debug, PartialEq)]
pub struct StructuralState {
    pub q: Vec<f64>,
    pub q_d: Vec<f64>,
    pub q_dd: Vec<f64>,
    pub pseudo_acceleration: Vec<f64>,
}

// By hand so that `clone_from` copies into the existing buffers (a per-step backup).
impl Clone for StructuralState {
    fn clone(&self) -> Self {
        Self {
            q: self.q.clone(),
            q_d: self.q_d.clone(),
            q_dd: self.q_dd.clone(),
            pseudo_acceleration: self.pseudo_acceleration.clone(),
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.q.clone_from(&source.q);
        self.q_d.clone_from(&source.q_d);
        self.q_dd.clone_from(&source.q_dd);
        self.pseudo_acceleration
            .clone_from(&source.pseudo_acceleration);
    }
}

impl StructuralState {
    /// Sets the accelerations to zero and moves ã by the same (ã − q̈ is kept): the state a
    /// restart from rest starts from (at t = 0 both become zero).
    pub fn release_accelerations(&mut self) {
        for (a, pseudo) in self.q_dd.iter_mut().zip(&mut self.pseudo_acceleration) {
            *pseudo -= *a;
            *a = 0.0;
        }
    }

    /// Sets ã to q̈, as the method starts at t = 0: at a change of the step length. ã − q̈ is
    /// the method's shift (α_m − α_f) h q⃛ + O(h²) of the last step length plus what the
    /// unresolved modes left in it; dropping it is an error of order h in ã and h² in the
    /// result, where keeping it across a tenfold change made the result first order
    /// (docs/model.md, "Settling after a planned jump").
    pub fn restart_pseudo_acceleration(&mut self) {
        self.pseudo_acceleration.clone_from(&self.q_dd);
    }

    /// The structure at rest, undeformed.
    pub fn at_rest(n: usize) -> Self {
        Self {
            q: vec![0.0; n],
            q_d: vec![0.0; n],
            q_dd: vec![0.0; n],
            pseudo_acceleration: vec![0.0; n],
        }
    }

    /// Kinetic plus strain energy, 1/2 q_d^T M q_d + 1/2 q^T K q.
    pub fn mechanical_energy(&self, matrices: &StructuralMatrices) -> f64 {
        let p = &matrices.pattern;
        0.5 * p.bilinear(&matrices.mass, &self.q_d, &self.q_d)
            + 0.5 * p.bilinear(&matrices.stiffness, &self.q, &self.q)
    }
}

/// The cache key of M's factor among the influence columns' owners (K_eff slots are 0, 1, 2).
const MASS_FACTOR_KEY: (usize, u64) = (usize::MAX, 0);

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

/// The generalized-α integrator over a structure.
#[derive(Debug)]
pub struct GeneralizedAlpha {
    matrices: Arc<StructuralMatrices>,
    damping: Rayleigh,
    params: GeneralizedAlphaParameters,
    symbolic: SymbolicFactor,
    /// The step matrix's factors for the step lengths in use.
    factors: StepFactors,
    mass_factor: CholeskyFactor,
    /// Displacement predictor q̂, with q_{n+1} = q̂ + c_q q_dd_{n+1}.
    q_hat: Vec<f64>,
    /// Velocity predictor v̂, with q_d_{n+1} = v̂ + c_v q_dd_{n+1}.
    v_hat: Vec<f64>,
    /// -C and -K side by side: a step's right-hand side is f - C v̂ - K q̂ and the
    /// equilibrium residual at a forcing jump f - C q_d - K q, each one product.
    restoring: PairedProduct,
    b: Vec<f64>,
    solve: LowRankSolve,
    influence: InfluenceColumns,
    /// The same columns under M's factor, for the consistent accelerations at forcing jumps.
    mass_influence: InfluenceColumns,
    /// Coefficients of the prepared step (h = 0 when none is prepared).
    step: StepCoefficients,
    /// N^T q̂ of the prepared step's point.
    point_q_hat: Vector3<f64>,
    /// A load column whose amplitude is an unknown of the coupled step (the gantry's
    /// acceleration in force mode), empty without one; its responses per factor slot, and M's
    /// last.
    base_load: Vec<f64>,
    base_responses: Vec<BaseResponse>,
    /// Which response the prepared solve uses.
    active_base: Option<usize>,
    /// Whether the prepared solve is M's equilibrium (else a step's matrix: a step or a
    /// resolved equilibrium), which picks the influence columns.
    mass_solve: bool,
}

impl GeneralizedAlpha {
    /// Analyses the effective-stiffness pattern and factorises M (for consistent accelerations).
    pub fn new(
        matrices: Arc<StructuralMatrices>,
        damping: Rayleigh,
        params: GeneralizedAlphaParameters,
    ) -> Result<Self, ModelError> {
        let n = matrices.dim();
        let symbolic = SymbolicFactor::analyse(&matrices.pattern, &matrices.dofs)?;
        let mut mass_factor = CholeskyFactor::new(&symbolic);
        mass_factor.factorize(&symbolic, &matrices.pattern, &matrices.mass)?;
        let factors = StepFactors::new(&symbolic, matrices.pattern.nnz());
        let (pattern, chain) = (&matrices.pattern, symbolic.block_chain());
        let damping_values: Vec<f64> = (matrices.mass.iter().zip(&matrices.stiffness))
            .map(|(m, k)| damping.alpha_m * m + damping.beta_k * k)
            .collect();
        let minus = |v: &[f64]| v.iter().map(|x| -x).collect::<Vec<f64>>();
        let restoring = PairedProduct::new(
            pattern,
            chain,
            &minus(&damping_values),
            &minus(&matrices.stiffness),
        );
        Ok(Self {
            restoring,
            matrices,
            damping,
            params,
            symbolic,
            factors,
            mass_factor,
            q_hat: vec![0.0; n],
            v_hat: vec![0.0; n],
            b: vec![0.0; n],
            solve: LowRankSolve::new(n),
            influence: InfluenceColumns::new(n),
            mass_influence: InfluenceColumns::new(n),
            step: params.step(0.0),
            point_q_hat: Vector3::zeros(),
            base_load: Vec::new(),
            base_responses: vec![
                BaseResponse {
                    key: None,
                    response: Vec::new(),
                };
                FACTOR_CACHE + 1
            ],
            active_base: None,
            mass_solve: false,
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
        self.factors.set_nominal_step(dt);
    }

    /// Corrects the period of the resolved low modes in every step from now on
    /// ([`PeriodCorrection`]).
    pub fn set_period_correction(&mut self, correction: PeriodCorrection) {
        self.factors.set_period_correction(correction);
    }

    /// The step length whose period error the correction takes off in the steps from now on:
    /// the grid's step, of which a cut sub-step is a part.
    pub fn set_period_step(&mut self, h: f64) {
        self.factors.set_period_step(h);
    }

    /// Length of the prepared step (the nominal one when it was snapped to it).
    pub fn prepared_step(&self) -> f64 {
        self.step.h
    }

    /// Number of numeric factorisations of the step matrix so far (for benchmarks and tests).
    pub fn factorisation_count(&self) -> usize {
        self.factors.count()
    }

    /// Index of the cached factor of the step matrix `A = M + h γ' C + h² β' K` for the step
    /// with coefficients `c`, factorising it if needed.
    fn effective_factor(&mut self, c: &StepCoefficients) -> Result<usize, ModelError> {
        // C = α_M M + β_K K, so A = (1 + c_v α_M) M + (c_v β_K + c_q) K.
        let combination = (
            1.0 + c.velocity * self.damping.alpha_m,
            c.velocity * self.damping.beta_k + c.displacement,
        );
        self.factors
            .slot_for(c.h, combination, &self.matrices, &self.symbolic)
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
        let (slot, c) = self.step_factor(dt)?;
        let dt = c.h;
        // q̂ and v̂: the new state with q_dd_{n+1} = 0 (ã_{n+1} from the old accelerations alone).
        let (h, h2) = (dt, dt * dt);
        let (pq, pv) = (0.5 - c.beta, 1.0 - c.gamma);
        let predictors = self.q_hat.iter_mut().zip(self.v_hat.iter_mut());
        let state_now =
            (state.q.iter().zip(&state.q_d)).zip(state.q_dd.iter().zip(&state.pseudo_acceleration));
        for ((q_hat, v_hat), ((&q, &v), (&a, &pseudo))) in predictors.zip(state_now) {
            let pseudo_new = c.old_acceleration * a - c.old_pseudo * pseudo;
            *q_hat = q + h * v + h2 * (pq * pseudo + c.beta * pseudo_new);
            *v_hat = v + h * (pv * pseudo + c.gamma * pseudo_new);
        }
        self.solve_with_step_matrix(slot, load, point);
        self.point_q_hat = point.map_or(Vector3::zeros(), |p| p.interpolate(&self.q_hat));
        self.step = c;
        self.mass_solve = false;
        Ok(())
    }

    /// The cached factor of the step matrix for a step of length `dt` (> 0, snapped to its
    /// canonical length) and the step's coefficients.
    fn step_factor(&mut self, dt: f64) -> Result<(usize, StepCoefficients), ModelError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ModelError::parameter("time step", dt, "a finite value > 0"));
        }
        let c = self.params.step(self.factors.canonical_step(dt));
        Ok((self.effective_factor(&c)?, c))
    }

    /// The solve of a step or a resolved equilibrium with the step matrix in `slot`:
    /// b = `load` - C v̂ - K q̂ (from the predictor buffers), then A⁻¹ b and the point's
    /// influence columns under that factor.
    fn solve_with_step_matrix(&mut self, slot: usize, load: &[f64], point: Option<&PointShape>) {
        self.b.copy_from_slice(load);
        self.restoring.mul_vec_add(
            &self.matrices.pattern,
            self.symbolic.block_chain(),
            &self.v_hat,
            &self.q_hat,
            &mut self.b,
        );
        let coupling = match point {
            Some(shape) => self.coupling_for(slot, shape),
            None => Coupling::None,
        };
        self.solve.load(&mut self.b, point, coupling);
        self.factors
            .solve_in_place(slot, &self.symbolic, self.solve.rhs_mut());
        self.solve.finish_solve(&self.influence);
        let key = (slot, self.factors.generation(slot));
        self.activate_base(slot, key, point);
    }

    /// Sets the base load column g: its amplitude is then an unknown of each step, given to
    /// [`point_response_at`](Self::point_response_at), [`PointFunctional::at_base`] and
    /// [`finish_at`](Self::finish_at) (and their equilibrium forms) instead of being in the load.
    pub fn set_base_load(&mut self, load: &[f64]) {
        self.base_load = load.to_vec();
        self.base_responses.iter_mut().for_each(|r| r.key = None);
    }

    /// Makes the base response of factor `index` (a slot, or [`FACTOR_CACHE`] for M) current
    /// for `key`, solving for it on a miss, and N^T of it the solve's.
    fn activate_base(&mut self, index: usize, key: (usize, u64), point: Option<&PointShape>) {
        if self.base_load.is_empty() {
            self.active_base = None;
            self.solve.n_base = Vector3::zeros();
            return;
        }
        let cached = &mut self.base_responses[index];
        if cached.key != Some(key) {
            cached.response.clone_from(&self.base_load);
            if index == FACTOR_CACHE {
                self.mass_factor
                    .solve_in_place(&self.symbolic, &mut cached.response);
            } else {
                self.factors
                    .solve_in_place(index, &self.symbolic, &mut cached.response);
            }
            cached.key = Some(key);
        }
        self.active_base = Some(index);
        self.solve.n_base = point.map_or(Vector3::zeros(), |p| p.interpolate(&cached.response));
    }

    /// The base response in use with amplitude `base`, for the full solution.
    fn base_term(&self, base: f64) -> Option<(f64, &[f64])> {
        self.active_base
            .map(|i| (base, self.base_responses[i].response.as_slice()))
    }

    /// `m^T q_dd` at the end of the prepared step or equilibrium as an affine function of the
    /// total point force and the base amplitude ([`ScalarFunctional::at`]).
    pub fn scalar_functional(&self, m: &[f64]) -> ScalarFunctional {
        let n = self.matrices.dim();
        let dot = |a: &[f64]| a.iter().zip(m).map(|(x, y)| x * y).sum::<f64>();
        let influence = self.prepared_influence();
        let gain = match self.solve.coupling {
            Coupling::None => Vector3::zeros(),
            Coupling::Cached => self
                .solve
                .shape
                .entries()
                .map(|(d, row)| dot(&influence.columns[influence.index(d) * n..][..n]) * row)
                .sum(),
        };
        ScalarFunctional {
            value: dot(&self.solve.columns[..n]),
            base: self.base_term(1.0).map_or(0.0, |(_, w)| dot(w)),
            gain,
        }
    }

    /// Influence columns for the point's DOFs under the factor in `slot`, built on a miss.
    fn coupling_for(&mut self, slot: usize, shape: &PointShape) -> Coupling {
        let key = (slot, self.factors.generation(slot));
        let (factors, symbolic) = (&mut self.factors, &self.symbolic);
        self.influence.refresh(key, shape, |column| {
            factors.solve_in_place(slot, symbolic, column)
        })
    }

    /// Stage 2: the point's motion at t_{n+1} if it carries inertia `inertia` (M_p, symmetric
    /// positive semi-definite) and force `force` (everything but -M_p N^T q_dd). Cheap: 3 x 3 only.
    pub fn point_response(&self, inertia: &Matrix3<f64>, force: &Vector3<f64>) -> PointResponse {
        self.point_response_at(inertia, force, 0.0)
    }

    /// [`point_response`](Self::point_response) with the base load column at amplitude `base`.
    pub fn point_response_at(
        &self,
        inertia: &Matrix3<f64>,
        force: &Vector3<f64>,
        base: f64,
    ) -> PointResponse {
        let (acceleration, total_force) = self.solve.point(inertia, force, base);
        PointResponse {
            displacement: self.point_q_hat + self.step.displacement * acceleration,
            acceleration,
            force: total_force,
        }
    }

    /// Another point functional `shape^T q` (e.g. N' or N'' of the contact) at t_{n+1} as an
    /// affine function of the total point force of the prepared step: evaluate it with
    /// [`PointFunctional::at`] in 3 x 3 algebra, as often as a coupling iteration needs.
    pub fn functional(&self, shape: &PointShape) -> PointFunctional {
        let n = self.matrices.dim();
        let acceleration = shape.interpolate(&self.solve.columns[..n]);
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
        PointFunctional {
            value: shape.interpolate(&self.q_hat),
            rate: shape.interpolate(&self.v_hat),
            acceleration,
            gain,
            base: self
                .base_term(1.0)
                .map_or(Vector3::zeros(), |(_, w)| shape.interpolate(w)),
            displacement: self.step.displacement,
            velocity: self.step.velocity,
        }
    }

    /// Stage 3: completes the step with the total point force on the structure (from
    /// [`point_response`](Self::point_response); ignored without a point).
    pub fn finish(&mut self, state: &mut StructuralState, point_force: &Vector3<f64>) {
        self.finish_at(state, point_force, 0.0);
    }

    /// [`finish`](Self::finish) with the base load column at amplitude `base`.
    pub fn finish_at(
        &mut self,
        state: &mut StructuralState,
        point_force: &Vector3<f64>,
        base: f64,
    ) {
        let c = self.step;
        // New accelerations into b (scratch), then q, q_d and ã from them.
        let mut b = std::mem::take(&mut self.b);
        self.solve
            .solution_into(point_force, &self.influence, self.base_term(base), &mut b);
        self.b = b;
        let state_new = (state.q.iter_mut().zip(state.q_d.iter_mut())).zip(
            state
                .q_dd
                .iter_mut()
                .zip(state.pseudo_acceleration.iter_mut()),
        );
        let predicted = self.q_hat.iter().zip(&self.v_hat);
        for (((q, v), (a, pseudo)), (&a_new, (&q_hat, &v_hat))) in
            state_new.zip(self.b.iter().zip(predicted))
        {
            *q = q_hat + c.displacement * a_new;
            *v = v_hat + c.velocity * a_new;
            *pseudo = c.new_acceleration * a_new + c.old_acceleration * *a - c.old_pseudo * *pseudo;
            *a = a_new;
        }
        self.step.h = 0.0;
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
    /// The pseudo-acceleration moves by the same jump, so that a step load restarts nothing
    /// the method has damped (at t = 0, from rest, it becomes q_dd).
    pub fn equilibrate_acceleration(
        &mut self,
        state: &mut StructuralState,
        load: &[f64],
        point: Option<(&PointShape, &Matrix3<f64>, &Vector3<f64>)>,
    ) -> PointResponse {
        self.prepare_equilibrium(state, load, point.map(|p| p.0));
        let (inertia, force) = point.map_or((Matrix3::zeros(), Vector3::zeros()), |p| (*p.1, *p.2));
        let (acceleration, total_force) = self.point_balance(&inertia, &force, 0.0);
        self.finish_equilibrium(state, &total_force, 0.0);
        PointResponse {
            displacement: point.map_or(Vector3::zeros(), |p| p.0.interpolate(&state.q)),
            acceleration,
            force: total_force,
        }
    }

    /// Stage 1 of [`equilibrate_acceleration`](Self::equilibrate_acceleration): the sparse
    /// solve with M for the point's shape; then [`point_balance`](Self::point_balance) as often
    /// as a coupled unknown needs, and [`finish_equilibrium`](Self::finish_equilibrium) once.
    pub fn prepare_equilibrium(
        &mut self,
        state: &StructuralState,
        load: &[f64],
        point: Option<&PointShape>,
    ) {
        // b = load - C q_d - K q, in one product.
        self.b.copy_from_slice(load);
        self.restoring.mul_vec_add(
            &self.matrices.pattern,
            self.symbolic.block_chain(),
            &state.q_d,
            &state.q,
            &mut self.b,
        );
        // M's factor never changes: its influence columns stay valid while the point stays in
        // one element, so a forcing jump costs one solve (input mode has one every step).
        let coupling = point.map_or(Coupling::None, |shape| {
            let (factor, symbolic) = (&mut self.mass_factor, &self.symbolic);
            self.mass_influence
                .refresh(MASS_FACTOR_KEY, shape, |column| {
                    factor.solve_in_place(symbolic, column)
                })
        });
        self.solve.load(&mut self.b, point, coupling);
        self.mass_factor
            .solve_in_place(&self.symbolic, self.solve.rhs_mut());
        self.solve.finish_solve(&self.mass_influence);
        self.activate_base(FACTOR_CACHE, MASS_FACTOR_KEY, point);
        self.mass_solve = true;
    }

    /// [`prepare_equilibrium`](Self::prepare_equilibrium) for the modes a step of length `dt`
    /// resolves (docs/model.md, "At a jump of the forcing"): the accelerations move from
    /// `state.q_dd` by the solution of `A Δ = r`, with the step's matrix
    /// A = M + h γ' C + h² β' K in place of M and r the equilibrium residual. A mode of
    /// frequency ω and damping ratio ζ takes the fraction 1 / (1 + x), x = 2 ζ ω h γ' + β' ω² h²,
    /// of its jump: a resolved one nearly all, one the step cannot follow almost none, so it
    /// stays quasi-static instead of starting an oscillation that the step renders as a
    /// period-2 sawtooth. Repeating it from the new accelerations (a Richardson iteration
    /// towards M's equilibrium) leaves the fraction (x / (1 + x))^k of the jump out after k
    /// passes. In one product: A q̈ = f - C (q̇ - c_v q̈⁻) - K (q - c_q q̈⁻).
    pub fn prepare_resolved_equilibrium(
        &mut self,
        state: &StructuralState,
        load: &[f64],
        point: Option<&PointShape>,
        dt: f64,
    ) -> Result<(), ModelError> {
        let (slot, c) = self.step_factor(dt)?;
        // The shifted state into the predictor buffers (free until the next prepare).
        let shifted = self.q_hat.iter_mut().zip(self.v_hat.iter_mut());
        let now = state.q.iter().zip(&state.q_d).zip(&state.q_dd);
        for ((q_s, v_s), ((&q, &v), &a)) in shifted.zip(now) {
            *q_s = q - c.displacement * a;
            *v_s = v - c.velocity * a;
        }
        self.solve_with_step_matrix(slot, load, point);
        self.mass_solve = false;
        Ok(())
    }

    /// The influence columns of the prepared solve.
    fn prepared_influence(&self) -> &InfluenceColumns {
        if self.mass_solve {
            &self.mass_influence
        } else {
            &self.influence
        }
    }

    /// The point's acceleration N^T q_dd and the total force on the structure there for point
    /// inertia `inertia` and force `force`, with the base load column at amplitude `base`, in
    /// the prepared step or equilibrium (3 x 3 only).
    pub fn point_balance(
        &self,
        inertia: &Matrix3<f64>,
        force: &Vector3<f64>,
        base: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        self.solve.point(inertia, force, base)
    }

    /// Stage 3 of an equilibrium: the accelerations for the total point force `total_force`
    /// and the base amplitude `base`.
    pub fn finish_equilibrium(
        &mut self,
        state: &mut StructuralState,
        total_force: &Vector3<f64>,
        base: f64,
    ) {
        let mut b = std::mem::take(&mut self.b);
        self.solve.solution_into(
            total_force,
            self.prepared_influence(),
            self.base_term(base),
            &mut b,
        );
        self.b = b;
        let accelerations = state
            .q_dd
            .iter_mut()
            .zip(state.pseudo_acceleration.iter_mut());
        for ((a, pseudo), &a_new) in accelerations.zip(&self.b) {
            *pseudo += a_new - *a;
            *a = a_new;
        }
    }
}
