//! The work the solver does along the default 30 s run at 10 ms, which docs/performance.md
//! quotes: internal steps, coupling iterations, re-equilibrations, factorisations of K_eff.
//! They are the cost model's counts, so a change that leaves the results but slows the
//! coupling's convergence (a stricter stopping test, a worse predictor) shows here first.

use gantry_crane_model::dynamics::settling::Settling;
use gantry_crane_model::parameters::{HoistMode, MotionMode};
use gantry_crane_model::{Crane, CraneOutputs, CraneParameters};

#[test]
fn the_default_run_takes_3000_steps_plus_its_cuts_and_about_four_iterations_each() {
    let mut crane = Crane::new(&CraneParameters::default()).unwrap();
    for k in 0..3000 {
        crane.do_step_from(k as f64 * 0.01, 0.01).unwrap();
    }
    let s = crane.statistics();
    let per_step = s.coupling_iterations as f64 / s.internal_steps as f64;
    println!("{s:?}: {per_step:.3} coupling iterations per internal step");
    // The cuts: the trolley crosses the 29 interior nodes of the top beam once, the two
    // profiles have three corners each and the hoist's two; a cut within the merge distance
    // of a step end is no cut. The settling windows (docs/model.md): the profiles' corners
    // fall at six times (0, 2, 4, 6, 8 and 12 s), and each divides the 15 grid steps that
    // start in the 0.15 s after it, the first into ten parts, the others into five:
    // 6 x (9 + 14 x 4) = 390 more (a window whose corner lies a rounding after a grid point
    // takes one step more). Measured 3402 (3008 without the windows).
    let settling = Settling::new(crane.damping(), 0.01);
    let per_window: u64 = (0..)
        .map(|k| settling.parts(k) as u64)
        .take_while(|&parts| parts > 1)
        .map(|parts| parts - 1)
        .sum();
    assert_eq!(per_window, 9 + 14 * 4);
    let windows = 6 * per_window;
    assert!(
        (3000 + windows..=3000 + windows + 6 * 5 + 29 + 8).contains(&s.internal_steps),
        "{}",
        s.internal_steps
    );
    // The coupling iteration converges linearly to solver.tolerance = 1e-10 of the contact
    // acceleration: measured 3.25 per step; 10 % more is a slower fixed point, not noise
    // (the counts are deterministic).
    assert!(per_step > 2.0 && per_step < 3.6, "{per_step}");
    // Measured 37 re-equilibrations (one per jump of the forcing) and 25 factorisations (one
    // per distinct internal step length: 15 without the windows' 1 and 2 ms steps and the
    // lengths their cuts give); each bounded by the cuts that cause them.
    assert!(s.equilibrations <= 40, "{}", s.equilibrations);
    assert!(s.factorisations <= 30, "{}", s.factorisations);
    assert!(!crane.outputs().flag_not_converged);
    // Four passes of the resolved-mode balance per restart (the first equilibration is M's at
    // t = 0): the profiles' corners and the crossings are no small drive jumps. Measured 141
    // over 36 restarts.
    let restarts = s.equilibrations - 1;
    assert!(
        s.restart_passes * 10 >= 38 * restarts && s.restart_passes <= 4 * restarts,
        "{s:?}"
    );
}

/// The input-mode scenario of tests/communication_steps.rs: all three drives on held samples
/// of smooth signals, a new one every 10 ms communication step, 6 s, at solver.dt = `dt`.
fn held_smooth_inputs(dt: f64) -> (Vec<CraneOutputs>, Crane) {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::Input;
    p.gantry.mode = MotionMode::Input;
    p.hoist.mode = HoistMode::Input;
    p.trolley.start = 6.0;
    p.solver.dt = dt;
    let mut crane = Crane::new(&p).unwrap();
    let mut outputs = Vec::new();
    for k in 0..600 {
        let t = k as f64 * 0.01;
        let mut inputs = crane.inputs();
        inputs.trolley_acceleration = 0.8 * (1.3 * t).sin() + 0.3 * (5.1 * t).sin();
        inputs.gantry_acceleration = 0.2 * (0.9 * t).sin();
        inputs.hoist_acceleration = 0.05 * (2.0 * t).sin();
        crane.set_inputs(inputs).unwrap();
        crane.do_step_from(t, 0.01).unwrap();
        outputs.push(*crane.outputs());
    }
    (outputs, crane)
}

#[test]
fn held_samples_of_smooth_inputs_restart_in_one_pass_and_stay_close() {
    // Every communication step is a jump, and each moves the contact point's acceleration by
    // 0.2-0.3 % of g: one pass each (docs/model.md, "A small jump of the drives takes one
    // pass"), a quarter of the four passes' solves.
    let (coarse, crane) = held_smooth_inputs(0.01);
    let s = crane.statistics();
    println!("{s:?}");
    let restarts = s.equilibrations - 1;
    assert!(restarts >= 590, "{s:?}");
    assert!(s.restart_passes * 10 <= 11 * restarts, "{s:?}");
    // Against the same held inputs at solver.dt = 0.25 ms, as a fraction of each peak:
    // measured 1.36e-5, 5.09e-5, 1.50e-5, 2.63e-5, 2.56e-5, 1.77e-5, 2.82e-5 (four passes:
    // 1.00e-5, 5.05e-5, 1.08e-5, 1.64e-5, 1.60e-5, 1.10e-5, 1.71e-5), held to 1.3 times.
    type Pick = fn(&CraneOutputs) -> f64;
    let outputs: [(&str, Pick, f64); 7] = [
        ("zC", |o| o.midspan_z, 1.8e-5),
        ("xC", |o| o.midspan_x, 6.6e-5),
        ("Mv", |o| o.midspan_moment, 2.0e-5),
        ("tension", |o| o.cable_tension, 3.4e-5),
        ("fZ", |o| o.contact_fz, 3.3e-5),
        ("RZ", |o| o.base_rz, 2.3e-5),
        ("driveT", |o| o.drive_trolley_force, 3.7e-5),
    ];
    let (fine, _) = held_smooth_inputs(0.01 / 40.0);
    for (name, pick, limit) in outputs {
        let peak = fine.iter().map(|o| pick(o).abs()).fold(0.0, f64::max);
        let distance = fine
            .iter()
            .zip(&coarse)
            .map(|(a, b)| (pick(a) - pick(b)).abs())
            .fold(0.0, f64::max)
            / peak;
        println!("{name:>8}: {distance:.2e} of the peak");
        assert!(distance < limit, "{name}: {distance:e}");
    }
}
