//! Parameter sets of docs/specification.md §9 used by several tests, and a runner that samples outputs.

#![allow(dead_code)]

use gantry_crane_model::parameters::{DriveProfile, MotionMode};
use gantry_crane_model::{Crane, CraneOutputs, CraneParameters};

/// The paper's moving-mass braking case (fig. 8): planar frame, no payload, mass `mass` at
/// 9 m/s from s = 0 braking at 900 m/s^2 (0.01 s) to rest at L/2.
pub fn braking_mass(mass: f64) -> CraneParameters {
    let mut p = planar_without_gantry();
    p.payload.mass = 0.0;
    p.trolley_mass = mass;
    p.trolley = DriveProfile {
        mode: MotionMode::ConstantSpeedThenStop,
        start: 0.0,
        end: 6.0,
        max_speed: 9.0,
        acceleration: 1.0,
        deceleration: 900.0,
        start_time: 0.0,
        ..CraneParameters::default().trolley
    };
    p
}

/// Table 1 trolley profiles V1, V2, V3 over 12 m (docs/specification.md §5).
pub fn table1(profile: usize) -> DriveProfile {
    let (accel, vmax) = [(0.5, 1.0), (1.0, 2.0), (1.5, 3.0)][profile - 1];
    DriveProfile {
        mode: MotionMode::Trapezoid,
        start: 0.0,
        end: 12.0,
        max_speed: vmax,
        acceleration: accel,
        deceleration: accel,
        start_time: 0.0,
        ..CraneParameters::default().trolley
    }
}

/// The 2D frame of the paper's sections 4.1 and 4.2: planar switch on, gantry at rest.
pub fn planar_without_gantry() -> CraneParameters {
    let mut p = CraneParameters::default();
    p.portal.planar = true;
    p.gantry.mode = MotionMode::None;
    p
}

/// Runs `duration` seconds in communication steps of `h` at the master's times t = k h,
/// returning the outputs at every communication point (t = 0 included).
pub fn run(p: &CraneParameters, duration: f64, h: f64) -> Vec<(f64, CraneOutputs)> {
    let mut crane = Crane::new(p).unwrap();
    let steps = (duration / h).round() as usize;
    let mut out = Vec::with_capacity(steps + 1);
    out.push((0.0, *crane.outputs()));
    for k in 1..=steps {
        crane.do_step_from((k - 1) as f64 * h, h).unwrap();
        out.push((k as f64 * h, *crane.outputs()));
    }
    out
}

/// Fig. 9: the 500 kg moving mass (no payload) on the planar frame, Table 1 profile `profile`.
pub fn heavy_trolley(profile: usize) -> CraneParameters {
    let mut p = planar_without_gantry();
    p.payload.mass = 0.0;
    p.trolley_mass = 500.0;
    p.trolley = table1(profile);
    p
}

/// Fig. 15: the planar frame, the 400 kg payload (nonlinear), Table 1 profile `profile`.
pub fn planar_payload(profile: usize) -> CraneParameters {
    let mut p = planar_without_gantry();
    p.trolley = table1(profile);
    p
}

/// Fig. 16: the 3D frame, Table 1 profile `profile` with Table 2's gantry (the default's), the
/// 400 kg payload (nonlinear).
pub fn spatial_payload(profile: usize) -> CraneParameters {
    CraneParameters {
        trolley: table1(profile),
        ..CraneParameters::default()
    }
}

/// The paper cases with a converged reference history in model/tests/reference (made by
/// examples/fine_reference.rs): file, parameters, duration.
pub fn fine_reference_cases() -> [(&'static str, CraneParameters, f64); 3] {
    [
        ("fig9_v3.csv", heavy_trolley(3), 10.0),
        ("fig15_v2.csv", planar_payload(2), 20.0),
        ("fig16_v3.csv", spatial_payload(3), 20.0),
    ]
}
