//! Runs a scenario and prints, per output, the largest difference to the reference as a
//! fraction of the reference's peak: `compare_reference [default|fig8] [dt] [rho_inf]`.
#[path = "../tests/support/reference.rs"]
mod reference;
use gantry_crane_model::parameters::MotionMode;
use gantry_crane_model::{Crane, CraneOutputs, CraneParameters};

fn main() {
    let which = std::env::args().nth(1).unwrap_or("default".into());
    let dt: f64 = std::env::args().nth(2).map_or(0.01, |s| s.parse().unwrap());
    let mut p = CraneParameters::default();
    let file = if which == "fig8" {
        p.portal.planar = true;
        p.gantry.mode = MotionMode::None;
        p.payload.mass = 0.0;
        p.trolley_mass = 500.0;
        p.trolley.mode = MotionMode::ConstantSpeedThenStop;
        p.trolley.max_speed = 9.0;
        p.trolley.end = 6.0;
        p.trolley.deceleration = 900.0;
        "fig8_m500.csv"
    } else {
        "default.csv"
    };
    p.solver.dt = dt;
    if let Some(rho) = std::env::args().nth(3) {
        p.solver.rho_inf = rho.parse().unwrap();
    }
    let r = reference::Reference::load(file);
    let t = r.column("t");
    let t0 = std::time::Instant::now();
    let mut crane = Crane::new(&p).unwrap();
    let mut rows: Vec<CraneOutputs> = vec![*crane.outputs()];
    for _ in 1..t.len() {
        crane.do_step(0.01).unwrap();
        rows.push(*crane.outputs());
    }
    println!(
        "{} steps in {:.1} ms",
        t.len() - 1,
        t0.elapsed().as_secs_f64() * 1e3
    );
    for e in crane.take_events() {
        println!("event {e:?}");
    }
    type Pick = fn(&CraneOutputs) -> f64;
    let cols: Vec<(&str, Pick)> = vec![
        ("s", |o| o.trolley_s),
        ("s_dd", |o| o.trolley_a),
        ("yG", |o| o.gantry_y),
        ("r", |o| o.hoist_length),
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
        ("Ml_C", |o| o.midspan_lateral_moment),
        ("N_C", |o| o.midspan_axial_force),
        ("sigma_C", |o| o.midspan_stress),
        ("pX", |o| o.payload_x),
        ("pY", |o| o.payload_y),
        ("pZ", |o| o.payload_z),
        ("driveT", |o| o.drive_trolley_force),
        ("driveG", |o| o.drive_gantry_force),
    ];
    for (name, f) in cols {
        let refc = r.column(name);
        let peak = refc.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let (mut worst, mut at) = (0.0f64, 0.0);
        for (i, o) in rows.iter().enumerate() {
            let d = (f(o) - refc[i]).abs();
            if d > worst {
                worst = d;
                at = t[i];
            }
        }
        println!(
            "{name:>8}: peak {peak:10.4e}  max diff {worst:10.3e}  rel {:9.2e} at t = {at:.2}",
            worst / peak
        );
    }
}
