//! GantryCrane: the nonlinear vibration of a moving gantry crane (3D finite-element portal
//! frame, travelling trolley, hoisted swinging payload) as an FMI 2.0 Co-Simulation FMU.
//!
//! [`model`] holds the physics and knows nothing of FMI; [`fmi`] is the FMU around it.

pub mod fmi;
pub mod model;
