//! Against an independent implementation (model/tests/reference: monolithic Radau IIA at
//! dt = 1e-3): the default 3D scenario and the 500 kg braking mass, every output both have,
//! over the whole run, and the distance falling at second order as dt halves; with the default
//! integrator (generalized-alpha, solver.rhoInf = 0.9) and with the paper's (rhoInf = 1).
//! The reference integrates the specification's model, the element's own contact functions
//! (`options.smoothContact = false`); the default smooth axial field is held to the same
//! distances, apart from the one it moves (docs/model.md, *The contact interpolation*).

mod support;

use gantry_crane_model::CraneOutputs;
use gantry_crane_model::CraneParameters;
use support::forces::Pick;
use support::reference::Reference;
use support::scenarios::{braking_mass, run};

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

/// The distances of one output at dt = 0.01 and 0.005, and the order of their fall.
struct Agreement {
    coarse: f64,
    fine: f64,
    order: f64,
}

/// Runs `p` at dt = 0.01 and 0.005 and measures each output against the reference: the
/// distances over the whole run and their order of fall outside the windows `jumps`, right after
/// a jump of the forcing, where a dt-sized shift of the response dominates.
fn agreements(
    name: &str,
    p: &CraneParameters,
    file: &str,
    outputs: &[(&str, Pick)],
    jumps: &[(f64, f64)],
) -> Vec<Agreement> {
    let reference = Reference::load(file);
    let duration = *reference.column("t").last().unwrap();
    let coarse = run(p, duration, 0.01);
    let mut finer = *p;
    finer.solver.dt = 0.005;
    let fine = run(&finer, duration, 0.01);
    let rho = p.solver.rho_inf;
    outputs
        .iter()
        .map(|&(column, pick)| {
            let a = Agreement {
                coarse: distance(&coarse, &reference, column, pick),
                fine: distance(&fine, &reference, column, pick),
                order: (distance_outside(&coarse, &reference, column, pick, jumps)
                    / distance_outside(&fine, &reference, column, pick, jumps))
                .log2(),
            };
            println!(
                "{name} (rhoInf {rho}) {column:>8}: {:.2e} at dt = 0.01, {:.2e} at 0.005, order {:.2}",
                a.coarse, a.fine, a.order
            );
            a
        })
        .collect()
}

/// Checks each distance at dt = 0.01 against the reference README's figure and, where asked, its
/// fall at second order when dt halves.
fn check(
    name: &str,
    p: &CraneParameters,
    file: &str,
    limits: &[(&str, Pick, f64, f64, bool)],
    jumps: &[(f64, f64)],
) {
    let outputs: Vec<(&str, Pick)> = limits.iter().map(|l| (l.0, l.1)).collect();
    let measured = agreements(name, p, file, &outputs, jumps);
    for (&(column, _, figure, ours, second_order), a) in limits.iter().zip(&measured) {
        assert!(
            a.coarse < quoted(figure),
            "{name} {column}: {:.3e} (quoted {figure:.0e})",
            a.coarse
        );
        // Ours: the figure docs/verification.md gives for the default integrator or the
        // paper's, whichever is larger, and 30 % on it.
        assert!(
            a.coarse < 1.3 * ours,
            "{name} {column}: {:.3e} (measured {ours:.2e})",
            a.coarse
        );
        if second_order {
            assert!(a.order > 1.6, "{name} {column}: order {:.2}", a.order);
        }
    }
}

/// The paper's integrator, Newmark's average-acceleration rule (generalized-α with ρ∞ = 1).
fn average_acceleration(mut p: CraneParameters) -> CraneParameters {
    p.solver.rho_inf = 1.0;
    p
}

/// Every jump of the default scenario's forcing: start, trolley corners 2, 6, 8 s and gantry
/// corners 4, 8, 12 s, each with the 0.5 s after it: the settling window (docs/model.md, 0.15 s
/// at 10 and 5 ms) and what it leaves the regular step, the modes it stops following at 15 % of
/// their transient, which decays over the next tenths of a second. There the coarse run gains
/// most from the window, and the fall is not yet of second order (z_C at 2.3 s: 1.4e-4, 6.4e-5
/// and 2.2e-5 at dt = 10, 5 and 2.5 ms; 3.9e-4, 9.8e-5 and 2.4e-5 without windows).
const DEFAULT_JUMPS: [(f64, f64); 6] = [
    (0.0, 0.5),
    (2.0, 2.5),
    (4.0, 4.5),
    (6.0, 6.5),
    (8.0, 8.5),
    (12.0, 12.5),
];

/// The reference README's figures for the default scenario (the drive forces, which it does
/// not quote, at the tension's), and ours at dt = 0.01, the larger of ρ∞ = 0.9 and 1: with the
/// period correction of the resolved modes x_C, y_C and θ_Y are 6.7, 11.6 and 4.4 times closer
/// than before it (5.62e-4, 6.27e-4, 1.72e-4), z_C and M_v as close.
const DEFAULT_FIGURES: [(&str, Pick, f64, f64); 11] = [
    ("zC", |o| o.midspan_z, 4e-4, 1.50e-4),
    ("Mv_C", |o| o.midspan_moment, 4e-4, 1.09e-4),
    ("xC", |o| o.midspan_x, 7e-4, 8.39e-5),
    ("yC", |o| o.midspan_y, 6e-4, 5.40e-5),
    ("thetaX", |o| o.payload_theta_x, 1e-4, 2.30e-6),
    ("thetaY", |o| o.payload_theta_y, 2e-4, 3.92e-5),
    ("tension", |o| o.cable_tension, 2e-2, 1.17e-4),
    ("fZ", |o| o.contact_fz, 2e-2, 1.08e-4),
    ("RZ", |o| o.base_rz, 2e-2, 1.78e-4),
    ("driveT", |o| o.drive_trolley_force, 2e-2, 6.59e-5),
    ("driveG", |o| o.drive_gantry_force, 2e-2, 4.36e-4),
];

/// Its figures for the braking mass, and ours (f_Z and R_Z as the mass enters the beam at
/// 9 m/s, which no 10 ms step resolves; z_C 5.44e-3 before the period correction took in the
/// planar frame's 8.79 Hz bending at ω h = 0.55).
const BRAKING_FIGURES: [(&str, Pick, f64, f64); 5] = [
    ("zC", |o| o.midspan_z, 8e-3, 1.14e-3),
    ("Mv_C", |o| o.midspan_moment, 8e-3, 1.78e-3),
    ("xC", |o| o.midspan_x, 6e-2, 2.49e-3),
    ("fZ", |o| o.contact_fz, 2e-2, 1.45e-2),
    ("RZ", |o| o.base_rz, 2e-2, 1.35e-2),
];

/// Forces that contain accelerations.
fn is_force(column: &str) -> bool {
    matches!(column, "tension" | "fZ" | "RZ" | "driveT" | "driveG")
}

/// The figures as limits, the second order asked of displacements, angles and moments, and of
/// the forces when `forces_too`.
fn limits(
    figures: &[(&'static str, Pick, f64, f64)],
    forces_too: bool,
) -> Vec<(&'static str, Pick, f64, f64, bool)> {
    figures
        .iter()
        .map(|&(column, pick, figure, ours)| {
            let second_order = forces_too || !is_force(column);
            (column, pick, figure, ours, second_order)
        })
        .collect()
}

/// The default parameters with the specification's contact functions, the model the reference
/// integrates.
fn specification_model() -> CraneParameters {
    let mut p = CraneParameters::default();
    p.options.smooth_contact = false;
    p
}

#[test]
fn default_scenario_agrees_with_the_reference() {
    // With the default numerical dissipation (solver.rhoInf = 0.9) the forces that contain
    // accelerations converge at second order too, outside the steps right after a jump.
    let limits = limits(&DEFAULT_FIGURES, true);
    check(
        "default",
        &specification_model(),
        "default.csv",
        &limits,
        &DEFAULT_JUMPS,
    );
}

/// θ_X's distance with the smooth axial contact: the two models' difference, 6.02e-6 of its
/// peak at dt = 0.01 and at 0.005 alike (6.13e-6 with ρ∞ = 1), where the specification's
/// model is 2.30e-6 and 5.4e-7 off.
const SMOOTH_CONTACT_THETA_X: f64 = 6.13e-6;

#[test]
fn the_smooth_axial_contact_stays_as_close_to_the_reference() {
    // The default model: every figure of the specification's model within the same 30 %
    // (x_C 8.77e-5 against 8.39e-5, the drive force 6.18e-5 against 6.59e-5, the rest within
    // 1 %) but θ_X's. Distances only: against a reference of the other model the difference
    // floors the fall with dt (the model's own convergence: tests/communication_steps.rs).
    // With ρ∞ = 1 the forces the paper's integrator leaves ringing are left out, as for the
    // specification's model.
    for (rho, figures) in [(0.9, &DEFAULT_FIGURES[..]), (1.0, &DEFAULT_FIGURES[..9])] {
        let mut p = CraneParameters::default();
        p.solver.rho_inf = rho;
        let limits: Vec<_> = limits(figures, false)
            .into_iter()
            .map(|(column, pick, figure, ours, _)| match column {
                "thetaX" => (column, pick, figure, SMOOTH_CONTACT_THETA_X, false),
                _ => (column, pick, figure, ours, false),
            })
            .collect();
        check("smooth contact", &p, "default.csv", &limits, &DEFAULT_JUMPS);
    }
}

#[test]
fn default_scenario_with_the_papers_integrator_agrees_with_the_reference() {
    // Forces that contain accelerations are checked for the distance only: after every jump of
    // the forcing the average-acceleration rule, A-stable but not L-stable, keeps the stiffly
    // damped high modes ringing with alternating sign (per-step factor about
    // -1 + 4/(2 xi w dt)), so their accelerations converge more slowly than dt^2 there; the
    // L-stable Radau reference damps them at once.
    let p = average_acceleration(specification_model());
    let limits = limits(&DEFAULT_FIGURES[..9], false);
    check("default", &p, "default.csv", &limits, &DEFAULT_JUMPS);
}

/// The 900 m/s^2 braking pulse, t = 0.6567 to 0.6667 s, and the steps after it.
const BRAKING_PULSE: [(f64, f64); 1] = [(0.65, 0.75)];

/// The paper's scheme (the average-acceleration rule with M's full re-equilibration at every
/// jump, before the restart of docs/model.md kept the unresolved modes quasi-static), measured
/// on the braked mass's mid-span moment: 7.62e-3 of its peak at dt = 0.01, 2.83e-3 at 0.005.
const PAPERS_SCHEME_MOMENT: [f64; 2] = [7.62e-3, 2.83e-3];

/// Distances of the braked mass's mid-span moment to the reference at dt = 0.01, 0.005 and
/// 0.0025 (communication step 0.01), over the whole run and outside the pulse.
fn braking_moment(p: &CraneParameters) -> [(f64, f64); 3] {
    let reference = Reference::load("fig8_m500.csv");
    let duration = *reference.column("t").last().unwrap();
    let pick: Pick = |o| o.midspan_moment;
    [0.01, 0.005, 0.0025].map(|dt| {
        let mut q = *p;
        q.solver.dt = dt;
        let history = run(&q, duration, 0.01);
        (
            distance(&history, &reference, "Mv_C", pick),
            distance_outside(&history, &reference, "Mv_C", pick, &BRAKING_PULSE),
        )
    })
}

/// What both integrators must do with the moment: be at least as close as the paper's scheme at
/// dt = 0.01 and 0.005, and fall outside the pulse from 0.01 to 0.0025 at an order above 1.7, where
/// the paper's scheme fell at 1.45 from 0.005 to 0.0025: measured 1.98 and 2.02, 1.78e-3,
/// 9.1e-4 and 1.14e-4 over the run (with the period correction of the sway alone at 10 ms,
/// 5.0e-3, 9.1e-4 and 1.36e-4, order 2.56; before the period correction of the resolved modes
/// 5.0e-3, 1.3e-3 and 3.7e-4, order 1.85; before the settling windows after the pulse's corners,
/// docs/model.md, 7.3e-3, 2.7e-3 and 9.3e-4, order 1.53 from 0.005: what the pulse excites,
/// 20-150 Hz, no 10 or 5 ms step resolved, and the windows' 1-2 ms steps do).
fn check_braking_moment(name: &str, p: &CraneParameters) {
    let m = braking_moment(p);
    let order = (m[0].1 / m[2].1).log2() / 2.0;
    println!(
        "fig8 {name} Mv_C: {:.2e}, {:.2e}, {:.2e} at dt = 0.01, 0.005, 0.0025; order outside \
         the pulse {order:.2}",
        m[0].0, m[1].0, m[2].0
    );
    assert!(m[0].0 <= PAPERS_SCHEME_MOMENT[0], "{name} {m:?}");
    assert!(m[1].0 <= PAPERS_SCHEME_MOMENT[1], "{name} {m:?}");
    assert!(order > 1.7, "{name} Mv_C order {order:.2}");
    // Measured 1.14e-4 and 1.09e-4 at 0.0025 (3.7e-4 before the period correction, 9.3e-4
    // before the settling windows).
    assert!(m[2].0 < 1.5e-4, "{name} {m:?}");
}

#[test]
fn braking_500_kg_mass_with_the_papers_integrator_agrees_with_the_reference() {
    let p = average_acceleration(braking_mass(500.0));
    let mut limits = limits(&BRAKING_FIGURES, false);
    limits.retain(|l| l.0 != "Mv_C");
    check("fig8", &p, "fig8_m500.csv", &limits, &BRAKING_PULSE);
    check_braking_moment("rhoInf = 1", &p);
}

#[test]
fn braking_500_kg_mass_agrees_with_the_reference() {
    let mut limits = limits(&BRAKING_FIGURES, false);
    limits.retain(|l| l.0 != "Mv_C");
    let p = braking_mass(500.0);
    check("fig8", &p, "fig8_m500.csv", &limits, &BRAKING_PULSE);
    // The 10 ms pulse falls inside one 10 ms step and excites modes of 20-150 Hz that no such
    // step resolves; the settling windows after its corners integrate them at 1 ms steps
    // (1.78e-3 at dt = 0.01 against the paper scheme's 7.6e-3; docs/verification.md).
    check_braking_moment("default", &p);
}

#[test]
fn drive_kinematics_and_payload_position_match_the_reference_exactly_or_closely() {
    // At 1.3 times the measured: 2.85e-7, 1.63e-6, 3.96e-7 of the payload's positions' peaks,
    // 9.0e-5, 3.66e-4, 6.59e-5, 4.36e-4 of the forces' with the specification's contact
    // functions; the smooth axial field moves p_X to 9.16e-7 and p_Z to 1.14e-6 (p_Y to 1.54e-6,
    // the drive force to 6.18e-5).
    for (smooth, p_x, p_z) in [(false, 3.7e-7, 5.2e-7), (true, 1.2e-6, 1.5e-6)] {
        let mut p = CraneParameters::default();
        p.options.smooth_contact = smooth;
        payload_and_drives_match(&p, p_x, p_z);
    }
}

fn payload_and_drives_match(p: &CraneParameters, p_x: f64, p_z: f64) {
    let reference = Reference::load("default.csv");
    let history = run(p, 30.0, 0.01);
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
        ("pX", |o| o.payload_x, p_x),
        ("pY", |o| o.payload_y, 2.1e-6),
        ("pZ", |o| o.payload_z, p_z),
        ("RX", |o| o.base_rx, 1.2e-4),
        ("RY", |o| o.base_ry, 4.8e-4),
        ("driveT", |o| o.drive_trolley_force, 8.6e-5),
        ("driveG", |o| o.drive_gantry_force, 5.7e-4),
    ];
    for (column, pick, limit) in close {
        let d = distance(&history, &reference, column, pick);
        println!(
            "smooth contact {} {column:>8}: {d:.2e}",
            p.options.smooth_contact
        );
        assert!(d < limit, "{column}: {d:.3e}");
    }
}
