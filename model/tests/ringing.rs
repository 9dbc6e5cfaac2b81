//! Forces free of numerical ringing (issue: period-2 sawtooth after forcing jumps).
//!
//! The measure is the period-2 content of an output sampled every 10 ms: the largest fourth
//! difference x_k - 4 x_{k+1} + 6 x_{k+2} - 4 x_{k+3} + x_{k+4} over a window, as a fraction of
//! the output's peak over the run. A sawtooth of amplitude A adds 16 A to it; a smooth response
//! only h^4 x''''. The windows start a while after each jump of the forcing (1 s after a
//! profile corner, 0.3 s after a node crossing) and end at the next.

mod support;

use gantry_crane_model::CraneParameters;
use support::forces::Pick;
use support::reference::Reference;
use support::scenarios::{planar_without_gantry, run, table1};

/// Forces that contain accelerations, by reference column and output.
const FORCES: [(&str, Pick); 5] = [
    ("tension", |o| o.cable_tension),
    ("fZ", |o| o.contact_fz),
    ("RZ", |o| o.base_rz),
    ("driveT", |o| o.drive_trolley_force),
    ("driveG", |o| o.drive_gantry_force),
];

/// Largest fourth difference of `x` over the samples of `t` inside `window`, relative to peak.
fn period_two_content(t: &[f64], x: &[f64], window: (f64, f64), peak: f64) -> f64 {
    let mut worst = 0.0f64;
    for k in 0..x.len().saturating_sub(4) {
        if t[k] < window.0 - 1e-9 || t[k + 4] > window.1 + 1e-9 {
            continue;
        }
        let d = x[k] - 4.0 * x[k + 1] + 6.0 * x[k + 2] - 4.0 * x[k + 3] + x[k + 4];
        worst = worst.max(d.abs());
    }
    worst / peak
}

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// The windows of the default scenario, each from a time after a jump of the forcing to the
/// next jump: 1 s after the start and the profile corners (trolley 2, 6, 8 s; gantry 4, 8,
/// 12 s), 0.3 s after the trolley crosses a node of the top beam (every 0.4 m: the convective
/// terms jump with N'', a small jump, every 0.2 s at 2 m/s; its ringing has fallen by
/// 0.9^30 = 4 % by then).
fn default_windows(t: &[f64], s: &[f64]) -> Vec<(f64, f64)> {
    let element = 12.0 / 30.0;
    let mut jumps: Vec<(f64, f64)> = [0.0, 2.0, 4.0, 6.0, 8.0, 12.0]
        .iter()
        .map(|&j| (j, 1.0))
        .collect();
    for k in 1..t.len() {
        let (a, b) = ((s[k - 1] / element).floor(), (s[k] / element).floor());
        if a != b && s[k] < 12.0 - 1e-9 {
            jumps.push((t[k - 1], 0.3));
        }
    }
    jumps.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut windows = Vec::new();
    for (i, &(j, settle)) in jumps.iter().enumerate() {
        let next = jumps.get(i + 1).map_or(30.0, |n| n.0);
        if next - (j + settle) >= 0.05 {
            windows.push((j + settle, next));
        }
    }
    windows
}

/// One force's period-2 content in one window, ours and the reference's.
struct Ringing {
    what: String,
    window: (f64, f64),
    ours: f64,
    reference: f64,
}

/// The period-2 content of each force of the default scenario, ours and the reference's, in
/// each window (`None`: the default windows).
fn default_ringing(p: &CraneParameters, windows: Option<&[(f64, f64)]>) -> Vec<Ringing> {
    let reference = Reference::load("default.csv");
    let history = run(p, 30.0, 0.01);
    let t: Vec<f64> = history.iter().map(|(t, _)| *t).collect();
    let windows = windows.map_or_else(|| default_windows(&t, reference.column("s")), <[_]>::to_vec);
    let mut rows = Vec::new();
    for (column, pick) in FORCES {
        let ours: Vec<f64> = history.iter().map(|(_, o)| pick(o)).collect();
        let theirs = reference.column(column);
        for &window in &windows {
            let a = period_two_content(&t, &ours, window, peak(&ours));
            let b = period_two_content(&t, theirs, window, peak(theirs));
            rows.push(Ringing {
                what: format!("{column} ({:.2}, {:.2})", window.0, window.1),
                window,
                ours: a,
                reference: b,
            });
        }
    }
    rows
}

#[test]
fn forces_after_each_jump_ring_no_more_than_the_reference() {
    // At most three times the L-stable reference's period-2 content (plus 1e-7 of the peak,
    // below which the reference's own sampling of its 1 ms steps shows), after each jump.
    let rows = default_ringing(&CraneParameters::default(), None);
    for r in &rows {
        println!(
            "{:>24}: {:.1e} (reference {:.1e})",
            r.what, r.ours, r.reference
        );
    }
    for r in rows {
        assert!(
            r.ours <= 3.0 * r.reference + 1e-7,
            "{}: {:.2e} against the reference's {:.2e}",
            r.what,
            r.ours,
            r.reference
        );
    }
}

#[test]
fn neither_the_default_nor_the_average_acceleration_rule_rings_after_the_stops() {
    // The measure sees what the default's dissipation still does: the restart at each jump
    // (docs/model.md) leaves the unresolved modes quasi-static, so even rhoInf = 1 (the
    // paper's rule) no longer rings from a jump's accelerations. In the cruise's node
    // crossings, 3-4 s and 5-6 s, both are within 1.14 times the reference's with the smooth
    // axial contact field (docs/model.md, "The contact interpolation"; with the element's
    // linear functions the drive force rang 8.5 and 10.4 times the reference's, the paper's
    // scheme 750 times). What a stop excites the settling window follows at 1-2 ms steps while
    // it settles, and with the paper's rule, which damps nothing, the first regular step after
    // it makes the rest quasi-static: after the trolley's stop at 8 s its forces ring 1.0-1.2
    // times the reference's until the gantry stops at 12 s (29-82 times before the windows,
    // 150-500 times with them but without that restart, 4e4 times with M's full
    // re-equilibration).
    let windows = [(3.0, 4.0), (5.0, 6.0), (9.0, 12.0)];
    let mut paper = CraneParameters::default();
    paper.solver.rho_inf = 1.0;
    let undamped = default_ringing(&paper, Some(&windows));
    let damped = default_ringing(&CraneParameters::default(), Some(&windows));
    for (paper, default) in undamped.iter().zip(&damped) {
        let (what, reference) = (&paper.what, paper.reference);
        let (a, b) = (&paper.ours, &default.ours);
        println!(
            "{what:>24}: average acceleration {a:.1e}, default {b:.1e} (reference {reference:.1e})"
        );
        // Measured at most 1.08 times the reference's (the default) and 1.14 times (the
        // paper's rule), the gantry's drive force at 5-6 s.
        assert!(
            *b <= 1.5 * reference + 1e-7,
            "{what}: {b:e} against {reference:e}"
        );
        let allowed = if paper.window == windows[2] { 2.0 } else { 1.5 };
        assert!(
            *a <= allowed * reference + 1e-7,
            "average acceleration {what}: {a:e} against {reference:e}"
        );
    }
}

/// docs/specification.md §9 fig. 9, V3: the 500 kg moving mass (no payload) on the planar frame, 1.5 m/s^2
/// to 3 m/s over 12 m; corners at 2, 4 and 6 s.
fn heavy_trolley_v3(dt: f64) -> CraneParameters {
    let mut p = planar_without_gantry();
    p.payload.mass = 0.0;
    p.trolley_mass = 500.0;
    p.trolley = table1(3);
    p.solver.dt = dt;
    p
}

#[test]
fn heavy_trolley_drive_force_peaks_within_two_percent_and_does_not_ring() {
    // What a drive engineer sizes the motor by: the peak drive force of a 500 kg trolley on
    // profile V3, at the default solver.dt, against the converged value (dt = 1 ms, where it
    // changes by less than 0.1 % on halving).
    let drive = |dt: f64| {
        let history = run(&heavy_trolley_v3(dt), 16.0, 0.01);
        let t: Vec<f64> = history.iter().map(|(t, _)| *t).collect();
        let force: Vec<f64> = history.iter().map(|(_, o)| o.drive_trolley_force).collect();
        (t, force)
    };
    let (t, coarse) = drive(0.01);
    let (_, converged) = drive(0.001);
    let (_, finer) = drive(0.0005);
    let (p_coarse, p_converged, p_finer) = (peak(&coarse), peak(&converged), peak(&finer));
    let error = (p_coarse - p_converged).abs() / p_converged;
    println!(
        "peak drive force: {p_coarse:.1} N at dt = 0.01, {p_converged:.1} N at 1 ms, {p_finer:.1} N at 0.5 ms ({:.2} % off)",
        100.0 * error
    );
    assert!((p_finer - p_converged).abs() < 1e-3 * p_converged);
    assert!(error < 0.02, "{:.2} %", 100.0 * error);
    // Period-2 content 1 s after the last corner: at most three times the converged run's.
    let window = (7.0, 16.0);
    let ours = period_two_content(&t, &coarse, window, p_coarse);
    let fine = period_two_content(&t, &converged, window, p_converged);
    println!("drive force period-2 content after 7 s: {ours:.1e} (converged run {fine:.1e})");
    assert!(ours <= 3.0 * fine + 1e-7, "{ours:e} against {fine:e}");
}
