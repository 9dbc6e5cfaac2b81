//! Against an independent implementation (tests/reference: monolithic Radau IIA at
//! dt = 1e-3): the default 3D scenario and the 500 kg braking mass, every output both have,
//! over the whole run, and the distance falling at second order as dt halves.

mod support;

use gantry_crane::model::CraneOutputs;
use gantry_crane::model::CraneParameters;
use support::reference::Reference;
use support::scenarios::{braking_mass, run};

type Pick = fn(&CraneOutputs) -> f64;

/// Largest difference to the reference over the run, as a fraction of the reference's peak,
/// leaving out the samples in the windows `skip` (start, end].
fn distance_outside(
    history: &[(f64, CraneOutputs)],
    reference: &Reference,
    column: &str,
    pick: Pick,
    skip: &[(f64, f64)],
) -> f64 {
    let r = reference.column(column);
    assert_eq!(r.len(), history.len());
    let peak = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let worst = history
        .iter()
        .zip(r)
        .filter(|((t, _), _)| !skip.iter().any(|&(a, b)| *t > a && *t <= b + 1e-9))
        .map(|((_, o), v)| (pick(o) - v).abs())
        .fold(0.0, f64::max);
    worst / peak
}

fn distance(
    history: &[(f64, CraneOutputs)],
    reference: &Reference,
    column: &str,
    pick: Pick,
) -> f64 {
    distance_outside(history, reference, column, pick, &[])
}

/// The reference README's agreement at dt = 0.01, to one significant digit: a distance that
/// rounds to the quoted figure passes (4e-4 admits up to 4.5e-4).
fn quoted(figure: f64) -> f64 {
    let unit = 10f64.powf(figure.log10().floor());
    figure + 0.5 * unit
}

/// Checks the distance at dt = 0.01 against the quoted figure and, for displacements, angles
/// and moments, its fall at second order when dt halves (outside the window right after a
/// jump of the forcing, where a dt-sized shift of the response dominates).
///
/// Forces that contain accelerations (tension, contact force, reactions) are checked for the
/// distance only: after every jump of the forcing the average-acceleration rule, A-stable but
/// not L-stable, keeps the stiffly damped high modes ringing with alternating sign for a while
/// (per-step factor about -1 + 4/(2 xi w dt)), so their accelerations converge more slowly than
/// dt^2 there; the L-stable Radau reference damps them at once.
fn check(
    name: &str,
    p: &CraneParameters,
    file: &str,
    limits: &[(&str, Pick, f64, bool)],
    jumps: &[(f64, f64)],
) {
    let reference = Reference::load(file);
    let duration = *reference.column("t").last().unwrap();
    let coarse = run(p, duration, 0.01);
    let mut finer = *p;
    finer.solver.dt = 0.005;
    let fine = run(&finer, duration, 0.01);
    for &(column, pick, figure, second_order) in limits {
        let d1 = distance(&coarse, &reference, column, pick);
        let order = (distance_outside(&coarse, &reference, column, pick, jumps)
            / distance_outside(&fine, &reference, column, pick, jumps))
        .log2();
        let d2 = distance(&fine, &reference, column, pick);
        println!("{name} {column:>8}: {d1:.2e} at dt = 0.01 (quoted {figure:.0e}), {d2:.2e} at 0.005, order {order:.2}");
        assert!(d1 < quoted(figure), "{name} {column}: {d1:.3e}");
        if second_order {
            assert!(order > 1.6, "{name} {column}: order {order:.2}");
        }
    }
}

#[test]
fn default_scenario_agrees_with_the_reference() {
    let limits: [(&str, Pick, f64, bool); 9] = [
        ("zC", |o| o.midspan_z, 4e-4, true),
        ("Mv_C", |o| o.midspan_moment, 4e-4, true),
        ("xC", |o| o.midspan_x, 7e-4, true),
        ("yC", |o| o.midspan_y, 6e-4, true),
        ("thetaX", |o| o.payload_theta_x, 1e-4, true),
        ("thetaY", |o| o.payload_theta_y, 2e-4, true),
        ("tension", |o| o.cable_tension, 2e-2, false),
        ("fZ", |o| o.contact_fz, 2e-2, false),
        ("RZ", |o| o.base_rz, 2e-2, false),
    ];
    // The trolley stops and the gantry starts braking at t = 8 s.
    check(
        "default",
        &CraneParameters::default(),
        "default.csv",
        &limits,
        &[(8.0, 8.05)],
    );
}

#[test]
fn braking_500_kg_mass_agrees_with_the_reference() {
    let limits: [(&str, Pick, f64, bool); 5] = [
        ("zC", |o| o.midspan_z, 8e-3, true),
        ("Mv_C", |o| o.midspan_moment, 8e-3, true),
        ("xC", |o| o.midspan_x, 6e-2, true),
        ("fZ", |o| o.contact_fz, 2e-2, false),
        ("RZ", |o| o.base_rz, 2e-2, false),
    ];
    // The 900 m/s^2 braking pulse, t = 0.6617 to 0.6717 s.
    check(
        "fig8",
        &braking_mass(500.0),
        "fig8_m500.csv",
        &limits,
        &[(0.66, 0.75)],
    );
}

#[test]
fn drive_kinematics_and_payload_position_match_the_reference_exactly_or_closely() {
    let reference = Reference::load("default.csv");
    let history = run(&CraneParameters::default(), 30.0, 0.01);
    let exact: [(&str, Pick); 6] = [
        ("s", |o| o.trolley_s),
        ("s_dd", |o| o.trolley_a),
        ("yG", |o| o.gantry_y),
        ("aG", |o| o.gantry_a),
        ("r", |o| o.hoist_length),
        ("r_d", |o| o.hoist_rate),
    ];
    for (column, pick) in exact {
        assert!(
            distance(&history, &reference, column, pick) < 1e-12,
            "{column}"
        );
    }
    let close: [(&str, Pick, f64); 7] = [
        ("pX", |o| o.payload_x, 1e-4),
        ("pY", |o| o.payload_y, 1e-4),
        ("pZ", |o| o.payload_z, 1e-4),
        ("RX", |o| o.base_rx, 2e-3),
        ("RY", |o| o.base_ry, 2e-2),
        ("driveT", |o| o.drive_trolley_force, 3e-2),
        ("driveG", |o| o.drive_gantry_force, 2e-2),
    ];
    for (column, pick, limit) in close {
        let d = distance(&history, &reference, column, pick);
        println!("{column:>8}: {d:.2e}");
        assert!(d < limit, "{column}: {d:.3e}");
    }
}
