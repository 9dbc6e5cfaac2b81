//! Rayleigh damping C = alpha_M M + beta_K K fitted to two modes (docs/specification.md §2, the paper's
//! B.3–B.4; note its B.1 swaps the coefficients' roles).

use crate::error::ModelError;

/// Rayleigh damping coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rayleigh {
    /// Coefficient of the mass matrix alpha_M [1/s].
    pub alpha_m: f64,
    /// Coefficient of the stiffness matrix beta_K \[s\].
    pub beta_k: f64,
}

impl Rayleigh {
    /// No damping.
    pub const NONE: Rayleigh = Rayleigh {
        alpha_m: 0.0,
        beta_k: 0.0,
    };

    /// Coefficients that give damping ratio `xi_i` at angular frequency `w_i` and `xi_j` at `w_j`:
    /// alpha_M = 2 w_i w_j (xi_i w_j - xi_j w_i) / (w_j^2 - w_i^2),
    /// beta_K = 2 (xi_j w_j - xi_i w_i) / (w_j^2 - w_i^2).
    pub fn fit(w_i: f64, xi_i: f64, w_j: f64, xi_j: f64) -> Result<Self, ModelError> {
        for (name, w) in [
            ("first fitted frequency", w_i),
            ("second fitted frequency", w_j),
        ] {
            if !(w.is_finite() && w > 0.0) {
                return Err(ModelError::parameter(name, w, "a finite frequency > 0"));
            }
        }
        let denominator = w_j * w_j - w_i * w_i;
        if denominator.abs() <= 1e-12 * w_j * w_j {
            return Err(ModelError::parameter(
                "damping frequencies",
                format!("{w_i} and {w_j} rad/s"),
                "two distinct frequencies",
            ));
        }
        Ok(Self {
            alpha_m: 2.0 * w_i * w_j * (xi_i * w_j - xi_j * w_i) / denominator,
            beta_k: 2.0 * (xi_j * w_j - xi_i * w_i) / denominator,
        })
    }

    /// The same ratio `xi` at both frequencies: alpha_M = 2 xi w1 w2 / (w1 + w2),
    /// beta_K = 2 xi / (w1 + w2).
    pub fn fit_equal(w1: f64, w2: f64, xi: f64) -> Result<Self, ModelError> {
        Self::fit(w1, xi, w2, xi)
    }

    /// Damping ratio this damping gives a mode of angular frequency w: (alpha_M / w + beta_K w) / 2.
    pub fn ratio_at(&self, w: f64) -> f64 {
        0.5 * (self.alpha_m / w + self.beta_k * w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fitted_coefficients_reproduce_both_ratios() {
        let r = Rayleigh::fit(3.7, 0.02, 55.2, 0.05).unwrap();
        assert!((r.ratio_at(3.7) - 0.02).abs() < 1e-15);
        assert!((r.ratio_at(55.2) - 0.05).abs() < 1e-15);
    }

    #[test]
    fn equal_ratios_give_the_closed_form() {
        let (w1, w2, xi) = (2.0, 9.0, 0.03);
        let r = Rayleigh::fit_equal(w1, w2, xi).unwrap();
        assert!((r.alpha_m - 2.0 * xi * w1 * w2 / (w1 + w2)).abs() < 1e-15);
        assert!((r.beta_k - 2.0 * xi / (w1 + w2)).abs() < 1e-16);
    }

    #[test]
    fn coincident_frequencies_are_rejected() {
        assert!(Rayleigh::fit_equal(4.0, 4.0, 0.03).is_err());
        assert!(Rayleigh::fit_equal(0.0, 4.0, 0.03).is_err());
    }
}
