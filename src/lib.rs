//! GantryCrane: the nonlinear vibration of a moving gantry crane (3D finite-element portal
//! frame, travelling trolley, hoisted swinging payload) as an FMI 2.0 Co-Simulation FMU.
//!
//! [`model`] holds the physics and knows nothing of FMI; [`fmi`] is the FMU around it.

#![deny(unsafe_op_in_unsafe_fn)]

pub mod fmi;
pub use gantry_crane_model as model;

// The 34 exported C functions: the shared shell over this FMU's instance, once, at the root of
// the FMU crate (in-process callers reach them as `fmi::api::*`).
fmi2::export_fmi2!(fmi::gantry_crane::GantryCrane);
