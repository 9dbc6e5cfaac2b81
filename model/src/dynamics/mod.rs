//! The frame's dynamics: its modes, Rayleigh damping fitted to them, the generalized-α
//! integrator (with its cache of step-matrix factors, the contact point's low-rank coupling
//! and the period correction of the resolved modes), the settling window after a planned
//! jump, statics.

pub mod damping;
pub mod generalized_alpha;
pub mod modal;
pub mod period_correction;
pub mod point_coupling;
pub mod settling;
pub mod statics;
mod step_factors;
