//! The generic FMI 2.0 Co-Simulation shell: the bodies of the 34 C functions (`exports`)
//! over any instance that implements [`Fmu`], and the [`Fmu`] ([`Instance`]) of a model
//! described by the [`Model`] trait (the Reference-FMUs split: the model supplies its
//! variable table and get/set/initialize/step, and its snapshot if it offers FMU states).
//! Everything an FMU owes a master is in the shell, once: pointer checks, `catch_unwind`, the
//! allowed-state table ([`Function::allowed`]), the state machine, all-or-nothing calls,
//! FMU-state handles and their serialized form ([`saved`]), and a logged message for every
//! refusal. [`crate::export_fmi2!`] turns the bodies into the exported symbols of one cdylib.
//!
//! Every FMU's calls pass the same checks ([`Experiment`], [`lookup`], [`check_set`]). All
//! three FMUs of the workspace are [`Model`]s; one that declares no FMU states
//! (`canGetAndSetFMUstate="false"`) has those functions answer fmi2Error saying so.
//!
//! Pointer contract (FMI 2.0 §2.1): `c` is NULL or a value returned by fmi2Instantiate and not
//! yet freed; array arguments hold at least the number of elements their count says. NULL
//! pointers are refused with fmi2Error.

#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's, stated above.
#![allow(clippy::too_many_arguments)] // The signatures are the standard's.

#[cfg(doc)]
use crate::states::Function;
pub use crate::table::{Causality, Info, Kind, Value, Variable};

mod access;
mod exports;
mod fmu;
mod model;
pub mod saved;

pub use access::{check_set, lookup, not_settable, time_tolerance, Experiment};
pub use exports::*;
pub use fmu::{
    call_on, component, Base, Component, Failure, Fmu, FmuStates, Outcome, NO_FMU_STATE,
};
pub use model::{Event, Instance, Model};

fn error<T>(message: impl Into<String>) -> Outcome<T> {
    Err(Failure::error(message))
}
