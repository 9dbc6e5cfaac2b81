//! The physics of the crane, free of FMI: plain structs, SI units, `Result` errors.
//!
//! The folders are the groups of the model, each a module:
//! - [`structure`]: the portal frame as finite elements (sections, elements, the frame's mesh,
//!   the assembled matrices, the deformed shape for viewers);
//! - [`linalg`]: the sparse pattern, the Cholesky factor, the block chains of the frame's planes;
//! - [`dynamics`]: modes, Rayleigh damping, the generalized-α integrator, statics;
//! - [`moving_contact`]: the point on the beam line, the contact point, the contact load;
//! - [`drives`]: the axes' motion, the plan of a communication step, the end buffers;
//! - [`loads`]: the payload, the hook, the ground, the wind;
//! - the coupled crane at the top: [`parameters`], [`crane`] (with its internal step's stages),
//!   [`outputs`], [`state`], the [`energy`] account, the [`error`]s.

#![forbid(unsafe_code)]

/// The FMU's variables as the model sees them: `names::`, `start::`, `min::` and `max::`,
/// generated from `modelDescription/modelDescription.xml` (the one list of the variables), so
/// the model spells no name, default or range of its own.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/constants.rs"));
}
pub use variables::names;

pub mod drives;
pub mod dynamics;
pub mod linalg;
pub mod loads;
pub mod moving_contact;
pub mod structure;

pub mod crane;
pub mod energy;
pub mod error;
mod initial_state;
pub mod outputs;
pub mod parameters;
pub mod state;
mod state_bytes;

pub use crane::Crane;
pub use error::ModelError;
pub use outputs::{
    CalculatedParameters, CraneInputs, CraneOutputs, EventLevel, MechanicalEnergy, ModelEvent,
};
pub use parameters::CraneParameters;
pub use state::CraneState;
