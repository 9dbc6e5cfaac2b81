//! Writes the converged reference histories of model/tests/reference (its README.md):
//! each paper case of `fine_reference_cases` run at solver.dt = 0.2 ms, sampled every 10 ms.
//!
//! `cargo run --release --example fine_reference`
#[path = "../tests/support/scenarios.rs"]
mod scenarios;

use gantry_crane_model::{Crane, CraneOutputs};
use std::fmt::Write;

type Pick = fn(&CraneOutputs) -> f64;

/// The columns, named as in the reference files of the independent implementation.
const COLUMNS: [(&str, Pick); 17] = [
    ("s", |o| o.trolley_s),
    ("yG", |o| o.gantry_y),
    ("xC", |o| o.midspan_x),
    ("yC", |o| o.midspan_y),
    ("zC", |o| o.midspan_z),
    ("thetaX", |o| o.payload_theta_x),
    ("thetaY", |o| o.payload_theta_y),
    ("tension", |o| o.cable_tension),
    ("fX", |o| o.contact_fx),
    ("fY", |o| o.contact_fy),
    ("fZ", |o| o.contact_fz),
    ("RX", |o| o.base_rx),
    ("RY", |o| o.base_ry),
    ("RZ", |o| o.base_rz),
    ("Mv_C", |o| o.midspan_moment),
    ("driveT", |o| o.drive_trolley_force),
    ("driveG", |o| o.drive_gantry_force),
];

/// The internal step of the references: a fiftieth of the default's.
const FINE_DT: f64 = 2e-4;

fn main() -> std::io::Result<()> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reference");
    for (file, mut p, duration) in scenarios::fine_reference_cases() {
        p.solver.dt = FINE_DT;
        let mut crane = Crane::new(&p).expect("a paper case");
        let mut text = String::from("t");
        for (name, _) in COLUMNS {
            write!(text, ",{name}").unwrap();
        }
        let row = |text: &mut String, t: f64, o: &CraneOutputs| {
            write!(text, "\n{t:.2}").unwrap();
            for (_, pick) in COLUMNS {
                write!(text, ",{:.9e}", pick(o)).unwrap();
            }
        };
        row(&mut text, 0.0, crane.outputs());
        let steps = (duration / 0.01_f64).round() as usize;
        for k in 1..=steps {
            crane
                .do_step_from((k - 1) as f64 * 0.01, 0.01)
                .expect("a step");
            row(&mut text, k as f64 * 0.01, crane.outputs());
        }
        text.push('\n');
        std::fs::write(dir.join(file), text)?;
        println!("{file}: {steps} samples");
    }
    Ok(())
}
