//! The physics of the crane, free of FMI: plain structs, SI units, `Result` errors.
//!
//! Structure (finite elements): [`section`], [`element`], [`frame`], [`assembly`],
//! [`structures`]; linear algebra: [`sparse`], [`cholesky`],
//! [`block_chain`]; dynamics: [`modal`], [`damping`],
//! [`newmark`]; the moving contact: [`point`], [`contact`]; statics: [`statics`];
//! the coupled crane: [`parameters`], [`crane`], [`outputs`].

pub mod assembly;
pub mod block_chain;
pub mod cholesky;
pub mod contact;
pub mod coupling;
pub mod crane;
pub mod damping;
pub mod element;
pub mod error;
pub mod frame;
pub mod modal;
pub mod motion;
pub mod newmark;
mod observe;
pub mod outputs;
pub mod parameters;
pub mod payload;
pub mod point;
pub mod section;
pub mod snapshot;
pub mod sparse;
pub mod statics;
pub mod step_plan;
pub mod structures;

pub use crane::Crane;
pub use error::ModelError;
pub use outputs::{
    CalculatedParameters, CraneInputs, CraneOutputs, EventLevel, MechanicalEnergy, ModelEvent,
};
pub use parameters::CraneParameters;
pub use snapshot::CraneSnapshot;
