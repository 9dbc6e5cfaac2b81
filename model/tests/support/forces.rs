//! The outputs the force tests compare with the reference histories, by reference column.

use gantry_crane_model::CraneOutputs;

/// Reads one output of a step.
pub type Pick = fn(&CraneOutputs) -> f64;

/// The force outputs (those that contain accelerations) and the mid-span moment, by
/// reference column.
pub const FORCES: [(&str, Pick); 7] = [
    ("tension", |o| o.cable_tension),
    ("fZ", |o| o.contact_fz),
    ("RX", |o| o.base_rx),
    ("RZ", |o| o.base_rz),
    ("Mv_C", |o| o.midspan_moment),
    ("driveT", |o| o.drive_trolley_force),
    ("driveG", |o| o.drive_gantry_force),
];
