//! The physics of the crane, free of FMI: plain structs, SI units, `Result` errors.
//!
//! Structure (finite elements): [`section`], [`element`], [`frame`], [`assembly`],
//! [`structures`]; linear algebra: [`sparse`], [`cholesky`],
//! [`block_chain`]; dynamics: [`modal`], [`damping`],
//! [`newmark`]; the moving contact: [`point`], [`contact`]; statics: [`statics`];
//! the deformed shape for viewers: [`deformed_shape`];
//! the coupled crane: [`parameters`], [`crane`], [`outputs`].

#![forbid(unsafe_code)]

/// The FMU's variables as the model sees them: `names::`, `start::`, `min::` and `max::`,
/// generated from `modelDescription/modelDescription.xml` (the one list of the variables), so
/// the model spells no name, default or range of its own.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/constants.rs"));
}
pub use variables::names;

pub mod assembly;
pub mod block_chain;
pub mod buffer;
pub mod cholesky;
pub mod contact;
pub mod coupling;
pub mod crane;
pub mod damping;
pub mod deformed_shape;
pub mod element;
pub mod energy;
pub mod error;
pub mod frame;
mod ground;
mod hook;
mod initial_state;
pub mod modal;
pub mod motion;
pub mod newmark;
mod observe;
pub mod outputs;
pub mod parameters;
pub mod payload;
pub mod point;
pub mod section;
pub mod sparse;
pub mod state;
mod state_bytes;
pub mod statics;
pub mod step_plan;
pub mod structures;
pub mod wind;

pub use crane::Crane;
pub use error::ModelError;
pub use outputs::{
    CalculatedParameters, CraneInputs, CraneOutputs, EventLevel, MechanicalEnergy, ModelEvent,
};
pub use parameters::CraneParameters;
pub use state::CraneState;
