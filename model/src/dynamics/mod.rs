//! The frame's dynamics: its modes, Rayleigh damping fitted to them, the generalized-alpha integrator with its step factors and the contact point's low-rank coupling, statics.

pub mod damping;
pub mod modal;
pub mod newmark;
pub mod statics;
