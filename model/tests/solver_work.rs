//! The work the solver does along the default 30 s run at 10 ms, which docs/performance.md
//! quotes: internal steps, coupling iterations, re-equilibrations, factorisations of K_eff.
//! They are the cost model's counts, so a change that leaves the results but slows the
//! coupling's convergence (a stricter stopping test, a worse predictor) shows here first.

use gantry_crane_model::dynamics::settling::Settling;
use gantry_crane_model::{Crane, CraneParameters};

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
}
