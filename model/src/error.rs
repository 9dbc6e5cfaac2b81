//! Errors of the physics library: bad parameters and numerical failures.

use thiserror::Error;

/// What can go wrong when building or running the model.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ModelError {
    /// A parameter is outside its physical or allowed range.
    #[error("{name} = {value} is invalid: expected {allowed}")]
    InvalidParameter {
        name: String,
        value: String,
        allowed: String,
    },
    /// The structure is a mechanism or otherwise singular (stiffness not positive definite).
    #[error("the structure is not stable: {0}")]
    Singular(String),
    /// An iterative method did not converge.
    #[error("{0} did not converge")]
    NotConverged(String),
    /// A step produced a value that is not a finite number; the state was left as it was.
    #[error("the step would produce a non-finite {0}; the state is left at the last good step")]
    NonFinite(String),
}

impl ModelError {
    /// Whether this is an invalid-parameter error naming the variable `name`.
    pub fn names(&self, name: &str) -> bool {
        matches!(self, ModelError::InvalidParameter { name: n, .. } if n == name)
    }

    /// An invalid-parameter error naming the variable, its value and the allowed range.
    pub fn parameter(
        name: impl Into<String>,
        value: impl std::fmt::Display,
        allowed: impl Into<String>,
    ) -> Self {
        ModelError::InvalidParameter {
            name: name.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

/// Requires a finite, strictly positive value.
pub fn check_positive(name: &str, value: f64) -> Result<(), ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ModelError::parameter(name, value, "a finite value > 0"))
    }
}

/// Requires a finite value that is zero or positive.
pub fn check_non_negative(name: &str, value: f64) -> Result<(), ModelError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ModelError::parameter(name, value, "a finite value >= 0"))
    }
}

/// Requires a finite value.
pub fn check_finite(name: &str, value: f64) -> Result<(), ModelError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ModelError::parameter(name, value, "a finite number"))
    }
}
