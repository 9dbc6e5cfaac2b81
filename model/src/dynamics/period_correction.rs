//! The period correction of the resolved low modes (docs/model.md, "Period of the resolved
//! modes"). Generalized-α lengthens a mode's period by c (ω h)², c = 1/12 + (3/8) (γ − 1/2)²
//! (0.48 % for the planar sway at the default 10 ms): a lightly damped sway drifts out of phase
//! by a few percent of its amplitude within seconds. Integrating the mode with its modal mass
//! lowered to μ = (1 + c (ω h)²)⁻² raises its frequency by what the step takes off, so that
//! the discrete period is the true one to O((ω h)⁴) (2.8e-5 at ω h = 0.24).
//!
//! Only the inertia of the step's equation changes, `M' = M − Σ ε_i (M φ_i)(M φ_i)^T` with
//! ε_i = 1 − μ_i over the few lowest M-orthonormal modes φ_i: statics, damping (C = α_M M +
//! β_K K), the support rows, gravity and the point's inertia keep M. It is a rank-r update of
//! the step matrix, solved by Woodbury beside its banded factor: with W = A⁻¹ U (U = M Φ) and
//! S = E⁻¹ − U^T W, `A'⁻¹ b = A⁻¹ b + W S⁻¹ U^T A⁻¹ b`, 2 r n operations a solve. Because ε
//! scales with the mode's static stiffness ω_i² h², the same ε corrects the mode when the
//! trolley's or payload's mass rides on it.

use nalgebra::{SMatrix, SVector};

use super::generalized_alpha::GeneralizedAlphaParameters;
use super::modal::Modes;
use crate::structure::assembly::StructuralMatrices;

/// Modes with ω h above this at a grid step are left alone in it. Up to it the corrected
/// mass takes the period error down at least tenfold at the default ρ∞ = 0.9 (the
/// amplification matrix: 2.1e-2 → 5.2e-4 at ω h = 0.5, 7.9e-2 → 7.4e-3 at 1; 2.8e-1 → 8.1e-2
/// at 2, where the series that gives μ no longer holds), and at least sixfold at every ρ∞
/// (ρ∞ = 0: 6.7 times at ω h = 0.75).
pub const CORRECTED_OMEGA_H: f64 = 1.0;

/// At most this many modes are corrected: the sways and first bendings that stay in phase for
/// seconds; higher ones are damped before their phase matters.
pub const CORRECTED_MODES: usize = 6;

/// The corrected modes: their ω² and M φ, and the method's period-error coefficient c.
#[derive(Clone, Debug, Default)]
pub struct PeriodCorrection {
    eigenvalues: Vec<f64>,
    /// M φ_i, one free-DOF vector per mode.
    mass_shapes: Vec<Vec<f64>>,
    /// The same by DOF, the modes side by side (zero beyond the corrected ones): a solve's
    /// projections and update each take one pass over the DOFs.
    mass_rows: Vec<Modal>,
    coefficient: f64,
}

impl PeriodCorrection {
    /// No correction (the plain generalized-α step).
    pub fn none() -> Self {
        Self::default()
    }

    /// The correction of the lowest [`CORRECTED_MODES`] of `modes` (lowest first,
    /// M-orthonormal). Each grid step corrects those it resolves (ω h ≤ [`CORRECTED_OMEGA_H`]):
    /// a master's steps shorter than `solver.dt` resolve, and correct, more of them.
    pub fn new(
        matrices: &StructuralMatrices,
        modes: &Modes,
        method: &GeneralizedAlphaParameters,
    ) -> Self {
        let kept = 0..modes.len().min(CORRECTED_MODES);
        let mass_shapes: Vec<Vec<f64>> = kept
            .clone()
            .map(|i| {
                let phi = without_round_off(&modes.shapes[i]);
                let mut u = vec![0.0; matrices.dim()];
                matrices.pattern.mul_vec(&matrices.mass, &phi, &mut u);
                u
            })
            .collect();
        let mass_rows = by_dof(&mass_shapes, matrices.dim());
        Self {
            eigenvalues: modes.eigenvalues[kept].to_vec(),
            mass_shapes,
            mass_rows,
            coefficient: period_error_coefficient(method),
        }
    }

    /// Number of corrected modes.
    pub fn len(&self) -> usize {
        self.eigenvalues.len()
    }

    /// True when no mode is corrected.
    pub fn is_empty(&self) -> bool {
        self.eigenvalues.is_empty()
    }

    /// Empty Woodbury terms sized for this correction (allocated once, not per step).
    pub(super) fn empty_update(&self) -> LowRankUpdate {
        let n = self.mass_shapes.first().map_or(0, Vec::len);
        LowRankUpdate {
            columns: vec![0.0; self.len() * n],
            influence: vec![Modal::zeros(); n],
            inverse: Inverse::zeros(),
        }
    }

    /// The number of modes a grid step of length `h` corrects: the lowest, up to the first
    /// with ω h > [`CORRECTED_OMEGA_H`].
    pub fn resolved_by(&self, h: f64) -> usize {
        let limit = (CORRECTED_OMEGA_H / h).powi(2);
        self.eigenvalues
            .iter()
            .take_while(|&&w2| w2 <= limit)
            .count()
    }

    /// Fills `update` with the Woodbury terms for a grid step of length `h` whose uncorrected
    /// step matrix A solves with `solve` (in place, one column). The modes `h` does not resolve
    /// get ε = 0: a zero column of W and the identity's row of S⁻¹.
    pub(super) fn refresh(
        &self,
        update: &mut LowRankUpdate,
        h: f64,
        mut solve: impl FnMut(&mut [f64]),
    ) {
        let r = self.resolved_by(h);
        let Some(n) = self.mass_shapes.first().map(Vec::len) else {
            return;
        };
        for (k, (w, u)) in update
            .columns
            .chunks_exact_mut(n)
            .zip(&self.mass_shapes)
            .enumerate()
        {
            if k < r {
                w.copy_from_slice(u);
                solve(w);
            } else {
                w.fill(0.0);
            }
        }
        // S = E⁻¹ − U^T A⁻¹ U, positive definite (u^T A⁻¹ u < 1 ≤ 1/ε for M-unit φ); the
        // unused rows and columns of the fixed-size matrix are the identity's.
        let mut s = Inverse::identity();
        for i in 0..r {
            // ε = 1 − (1 + x)⁻² written without the cancellation that made it zero (and S
            // infinite) for grid steps of nanoseconds.
            let x = self.coefficient * self.eigenvalues[i] * h * h;
            let defect = (x * (2.0 + x) / ((1.0 + x) * (1.0 + x))).max(f64::MIN_POSITIVE);
            for j in 0..r {
                let cross = 0.5
                    * (dot(&self.mass_shapes[i], &update.columns[j * n..][..n])
                        + dot(&self.mass_shapes[j], &update.columns[i * n..][..n]));
                s[(i, j)] = if i == j { 1.0 / defect - cross } else { -cross };
            }
        }
        update.inverse = s.cholesky().map_or(Inverse::zeros(), |c| c.inverse());
        for (d, row) in update.influence.iter_mut().enumerate() {
            // Every mode's entry, so that the unresolved ones' zeros replace what a longer
            // step kept here.
            for (k, w) in row.iter_mut().enumerate().take(self.len()) {
                *w = update.columns[k * n + d];
            }
        }
    }

    /// Turns `x = A⁻¹ b` into `A'⁻¹ b` with `update`'s terms, for each column of `rhs`.
    pub(super) fn apply(&self, update: &LowRankUpdate, rhs: &mut [f64]) {
        let Some(n) = self.mass_shapes.first().map(Vec::len) else {
            return;
        };
        for x in rhs.chunks_exact_mut(n) {
            let mut projected = Modal::zeros();
            for (u, &xi) in self.mass_rows.iter().zip(x.iter()) {
                projected += u * xi;
            }
            let weights = update.inverse * projected;
            for (w, xi) in update.influence.iter().zip(x.iter_mut()) {
                *xi += w.dot(&weights);
            }
        }
    }
}

type Inverse = SMatrix<f64, CORRECTED_MODES, CORRECTED_MODES>;
type Modal = SVector<f64, CORRECTED_MODES>;

/// The Woodbury terms of one factor of the step matrix: W = A⁻¹ U and S⁻¹.
#[derive(Clone, Debug, Default)]
pub(super) struct LowRankUpdate {
    /// W column by column (mode i at i n..(i + 1) n), as solved.
    columns: Vec<f64>,
    /// W by DOF, the modes side by side.
    influence: Vec<Modal>,
    inverse: Inverse,
}

/// c in the period error c (ω h)² of generalized-α with these parameters: 1/12 for the
/// average-acceleration rule, (3/8) (γ − 1/2)² more for the dissipative ones (fitted to the
/// amplification matrix's eigenvalues to 1e-5 over ρ∞ in [0, 1]; `tests`).
pub fn period_error_coefficient(method: &GeneralizedAlphaParameters) -> f64 {
    1.0 / 12.0 + 0.375 * (method.gamma - 0.5).powi(2)
}

/// Below this fraction of its largest entry a mode's entry is the subspace iteration's
/// round-off (an out-of-plane sway's in-plane entries reach 1e-13 of it).
const ROUND_OFF: f64 = 1e-10;

/// The mode with its round-off entries exactly zero: where the frame's two planes decouple
/// (through exact zeros of K and M), a correction of one plane's modes then leaves the other
/// plane's motion exactly zero, as the plain step does.
fn without_round_off(phi: &[f64]) -> Vec<f64> {
    let largest = phi.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    phi.iter()
        .map(|&v| {
            if v.abs() < ROUND_OFF * largest {
                0.0
            } else {
                v
            }
        })
        .collect()
}

/// Column vectors (one per mode) as rows by DOF, zero-padded to [`CORRECTED_MODES`].
fn by_dof(columns: &[Vec<f64>], n: usize) -> Vec<Modal> {
    (0..n)
        .map(|d| Modal::from_fn(|k, _| columns.get(k).map_or(0.0, |c| c[d])))
        .collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix4, Vector4};

    /// The discrete angular frequency (per step) of an undamped oscillator of modal mass `mu`
    /// and ω h = `wh` under the method: the argument of the amplification matrix's oscillating
    /// eigenvalue pair, from its powers (the phase advance of a long free run).
    fn discrete_frequency(method: &GeneralizedAlphaParameters, wh: f64, mu: f64) -> f64 {
        let p = *method;
        let weight = (1.0 - p.alpha_f) / (1.0 - p.alpha_m);
        let (old_a, old_p) = (p.alpha_f / (1.0 - p.alpha_m), p.alpha_m / (1.0 - p.alpha_m));
        let (cq, cv) = (p.beta * weight, p.gamma * weight);
        let k = wh * wh;
        let mut step = Matrix4::zeros();
        for j in 0..4 {
            let mut x = Vector4::zeros();
            x[j] = 1.0;
            let (q, v, a, pseudo) = (x[0], x[1], x[2], x[3]);
            let pseudo_new = old_a * a - old_p * pseudo;
            let q_hat = q + v + (0.5 - p.beta) * pseudo + p.beta * pseudo_new;
            let v_hat = v + (1.0 - p.gamma) * pseudo + p.gamma * pseudo_new;
            let a_new = -k * q_hat / (mu + k * cq);
            let column = Vector4::new(
                q_hat + cq * a_new,
                v_hat + cv * a_new,
                a_new,
                weight * a_new + pseudo_new,
            );
            step.set_column(j, &column);
        }
        let eigen = step.complex_eigenvalues();
        eigen
            .iter()
            .filter(|l| l.im.abs() > 1e-12)
            .map(|l| l.im.atan2(l.re).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn the_coefficient_is_the_methods_period_error() {
        for rho in [1.0, 0.95, 0.9, 0.8, 0.6, 0.3, 0.0] {
            let method = GeneralizedAlphaParameters::generalized_alpha(rho);
            // e(x) = c x² + d x⁴ at x and 2x: c = (16 e(x) − e(2x)) / (12 x²).
            let error = |wh: f64| wh / discrete_frequency(&method, wh, 1.0) - 1.0;
            let x: f64 = 0.01;
            let fitted = (16.0 * error(x) - error(2.0 * x)) / (12.0 * x * x);
            let c = period_error_coefficient(&method);
            assert!(
                (fitted - c).abs() < 1e-5 * c,
                "ρ∞ = {rho}: {fitted} against {c}"
            );
        }
    }

    #[test]
    fn the_corrected_mass_leaves_a_fourth_order_period_error() {
        // Without: c (ω h)²; with: O((ω h)⁴), so halving ω h divides it by about 16.
        let method = GeneralizedAlphaParameters::generalized_alpha(0.9);
        let c = period_error_coefficient(&method);
        let corrected = |wh: f64| {
            let mu = (1.0 + c * wh * wh).powi(-2);
            (wh / discrete_frequency(&method, wh, mu) - 1.0).abs()
        };
        let plain = 0.24 / discrete_frequency(&method, 0.24, 1.0) - 1.0;
        assert!((plain - 4.84e-3).abs() < 1e-5, "{plain}");
        assert!(corrected(0.24) < 3e-5, "{}", corrected(0.24));
        let ratio = corrected(0.4) / corrected(0.2);
        assert!((14.0..18.0).contains(&ratio), "order ratio {ratio}");
    }

    #[test]
    fn up_to_the_corrected_limit_the_period_error_falls_at_least_tenfold() {
        // Why CORRECTED_OMEGA_H is 1: the planar frame's 8.79 Hz bending at 10 ms (ω h = 0.55)
        // is inside, with 2.5e-2 of its period lost without the correction. Tenfold at the
        // default ρ∞ = 0.9 (0.094 of the plain error at ω h = 1), sixfold over the whole range
        // of solver.rhoInf (ρ∞ = 0: 0.15 at ω h = 0.75; 0.6: 0.10 at 1).
        for (rho, fraction) in [
            (0.9, 0.1),
            (0.0, 0.16),
            (0.3, 0.16),
            (0.6, 0.16),
            (1.0, 0.16),
        ] {
            let method = GeneralizedAlphaParameters::generalized_alpha(rho);
            let c = period_error_coefficient(&method);
            for wh in [0.25, 0.5, 0.55, 0.75, CORRECTED_OMEGA_H] {
                let mu = (1.0 + c * wh * wh).powi(-2);
                let plain = wh / discrete_frequency(&method, wh, 1.0) - 1.0;
                let corrected = (wh / discrete_frequency(&method, wh, mu) - 1.0).abs();
                assert!(
                    corrected < fraction * plain,
                    "ρ∞ = {rho}, ω h = {wh}: {corrected} against {plain}"
                );
            }
        }
    }
}
