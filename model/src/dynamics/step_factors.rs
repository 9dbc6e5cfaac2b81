//! The factors of the step matrix `A = M + h γ' C + h² β' K` for the step lengths in use: the
//! nominal internal step and the sub-steps cut at jumps, each factorised once and kept while it
//! is among the most recently used, so that a run refactorises only when a new length appears.
//! Each factor carries the period correction's Woodbury terms for the grid step it belongs to
//! (`period_correction.rs`), and its solves apply them.

use crate::error::ModelError;
use crate::linalg::cholesky::{CholeskyFactor, SymbolicFactor};
use crate::structure::assembly::StructuralMatrices;

use super::period_correction::{LowRankUpdate, PeriodCorrection};

/// How many distinct step lengths keep their factor (the nominal step, the settling windows'
/// two refined ones, the cut sub-steps).
pub(super) const FACTOR_CACHE: usize = 5;

/// Relative difference within which a step length counts as the nominal one.
const NOMINAL_TOLERANCE: f64 = 1e-12;

/// A factor of the step matrix for one step length, remembered for reuse.
#[derive(Debug)]
struct CachedFactor {
    dt: f64,
    /// The step length whose period the factor corrects (0 without a correction).
    period_step: f64,
    last_used: u64,
    /// Bumped at each refactorisation, so influence columns of an old factor are not reused.
    generation: u64,
    factor: CholeskyFactor,
    /// The period correction's Woodbury terms for this factor.
    update: LowRankUpdate,
}

/// The cache of step-matrix factors, least recently used out.
#[derive(Debug)]
pub(super) struct StepFactors {
    factors: Vec<CachedFactor>,
    clock: u64,
    /// Scratch values of the step matrix on the shared pattern.
    effective: Vec<f64>,
    /// Step lengths this close (relative) to it use its factor: master step jitter.
    nominal_dt: f64,
    factorisations: usize,
    /// The resolved low modes whose period the step matrices correct.
    correction: PeriodCorrection,
    /// The step length whose period error the correction takes off: the grid's step, shared
    /// by the sub-steps it is cut into, so that M' stays one matrix through a cut step
    /// (0 without a correction).
    period_step: f64,
}

impl StepFactors {
    /// An empty cache for matrices with the symbolic factor `symbolic` and `nnz` entries.
    pub(super) fn new(symbolic: &SymbolicFactor, nnz: usize) -> Self {
        let factors = (0..FACTOR_CACHE)
            .map(|_| CachedFactor {
                dt: f64::NAN,
                period_step: f64::NAN,
                last_used: 0,
                generation: 0,
                factor: CholeskyFactor::new(symbolic),
                update: LowRankUpdate::default(),
            })
            .collect();
        Self {
            factors,
            clock: 0,
            effective: vec![0.0; nnz],
            nominal_dt: f64::NAN,
            factorisations: 0,
            correction: PeriodCorrection::none(),
            period_step: 0.0,
        }
    }

    /// Corrects the period of these modes in every step matrix factorised from now on.
    pub(super) fn set_period_correction(&mut self, correction: PeriodCorrection) {
        for f in &mut self.factors {
            f.dt = f64::NAN;
            f.update = correction.empty_update();
        }
        self.correction = correction;
        self.period_step = 0.0;
        self.set_period_step(self.nominal_dt);
    }

    /// Sets the usual internal step: steps within 1e-12 of it (relative) reuse its factor.
    pub(super) fn set_nominal_step(&mut self, dt: f64) {
        self.nominal_dt = dt;
    }

    /// The step length that is integrated for a requested one: the nominal step for lengths
    /// within 1e-12 of it, else the length rounded to 40 significant bits (a relative change of
    /// at most 2^-41). Step sizes that differ only in their last bits (fmpy's t(k+1) - t(k), a
    /// sub-step between cut points) thus share one factor instead of each costing a new one,
    /// and, as a function of the length alone, a replay from an FMU state integrates the same
    /// steps bit for bit whatever the cache held.
    pub(super) fn canonical_step(&self, dt: f64) -> f64 {
        if (dt - self.nominal_dt).abs() <= NOMINAL_TOLERANCE * self.nominal_dt {
            return self.nominal_dt;
        }
        const DROPPED_BITS: u32 = 12;
        let half = 1u64 << (DROPPED_BITS - 1);
        f64::from_bits((dt.to_bits() + half) & !((1u64 << DROPPED_BITS) - 1))
    }

    /// Sets the step length whose period error the factors from now on correct (snapped as
    /// [`canonical_step`](Self::canonical_step)); ignored without a correction.
    pub(super) fn set_period_step(&mut self, h: f64) {
        if !self.correction.is_empty() {
            self.period_step = self.canonical_step(h);
        }
    }

    /// Number of numeric factorisations so far.
    pub(super) fn count(&self) -> usize {
        self.factorisations
    }

    /// The slot of the factor for step `h` of the matrix `cm M + ck K` (`combination`),
    /// factorising it in the least recently used slot if no slot holds it.
    pub(super) fn slot_for(
        &mut self,
        h: f64,
        (cm, ck): (f64, f64),
        m: &StructuralMatrices,
        symbolic: &SymbolicFactor,
    ) -> Result<usize, ModelError> {
        self.clock += 1;
        let period_step = self.period_step;
        let held = |f: &CachedFactor| f.dt == h && f.period_step == period_step;
        if let Some(i) = self.factors.iter().position(held) {
            self.factors[i].last_used = self.clock;
            return Ok(i);
        }
        let i = (0..self.factors.len())
            .min_by_key(|&i| self.factors[i].last_used)
            .expect("cache is not empty");
        for ((e, k), mm) in self.effective.iter_mut().zip(&m.stiffness).zip(&m.mass) {
            *e = ck * k + cm * mm;
        }
        let slot = &mut self.factors[i];
        slot.dt = f64::NAN;
        slot.factor
            .factorize(symbolic, &m.pattern, &self.effective)?;
        let factor = &mut slot.factor;
        self.correction
            .refresh(&mut slot.update, period_step, |column| {
                factor.solve_in_place(symbolic, column)
            });
        slot.dt = h;
        slot.period_step = period_step;
        slot.generation += 1;
        slot.last_used = self.clock;
        self.factorisations += 1;
        Ok(i)
    }

    /// Solves the (period-corrected) step matrix in `slot` in place, for each column of `rhs`.
    pub(super) fn solve_in_place(
        &mut self,
        slot: usize,
        symbolic: &SymbolicFactor,
        rhs: &mut [f64],
    ) {
        let slot = &mut self.factors[slot];
        slot.factor.solve_in_place(symbolic, rhs);
        self.correction.apply(&slot.update, rhs);
    }

    /// How often the factor in `slot` was refactorised (the key of what was solved with it).
    pub(super) fn generation(&self, slot: usize) -> u64 {
        self.factors[slot].generation
    }
}
