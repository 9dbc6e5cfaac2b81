//! The frame's dynamics: its modes, Rayleigh damping fitted to them, the generalized-α
//! integrator (with its cache of step-matrix factors and the contact point's low-rank
//! coupling), statics.

pub mod damping;
pub mod generalized_alpha;
pub mod modal;
pub mod period_correction;
pub mod point_coupling;
pub mod settling;
pub mod statics;
mod step_factors;
