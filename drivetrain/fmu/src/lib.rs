//! CraneDriveTrain.fmu: its model description (`modelDescription/modelDescription.xml`, the
//! one list of its variables), the variable table the build generates from it ([`table`]),
//! the binding of every variable to the FMI-free model `crane_drive_train` ([`binding`]),
//! and the 34 FMI 2.0 Co-Simulation functions the shared `fmi2` crate generates over that
//! binding. No other FMU links this crate, so its `#[no_mangle]` symbols are never
//! duplicated.

#![deny(unsafe_op_in_unsafe_fn)]

pub mod binding;
pub mod table;

fmi2::export_fmi2!(binding::DriveTrain);

/// The guid compiled into this binary (its model description's).
pub const GUID: &str = table::INFO.guid;
