//! Forces right after corners, stops and input jumps (docs/model.md, "At a jump of the
//! forcing"): every force output at every 10 ms sample of the paper cases against a reference
//! history, pointwise as a fraction of its peak, and the high-frequency content of each whole
//! run (the root mean square of its fourth differences) against the reference's.

mod support;

use gantry_crane_model::{CraneOutputs, CraneParameters};
use proptest::prelude::*;
use support::reference::Reference;
use support::scenarios::{braking_mass, fine_reference_cases, run};

type Pick = fn(&CraneOutputs) -> f64;

/// The force outputs (those that contain accelerations) and the mid-span moment, by
/// reference column.
const FORCES: [(&str, Pick); 7] = [
    ("tension", |o| o.cable_tension),
    ("fZ", |o| o.contact_fz),
    ("RX", |o| o.base_rx),
    ("RZ", |o| o.base_rz),
    ("Mv_C", |o| o.midspan_moment),
    ("driveT", |o| o.drive_trolley_force),
    ("driveG", |o| o.drive_gantry_force),
];

/// One output of one run against its reference.
#[derive(Debug)]
struct Measured {
    case: &'static str,
    column: &'static str,
    /// Largest distance at a sample, as a fraction of the reference's peak, and where.
    pointwise: f64,
    at: f64,
    /// RMS of our fourth differences over the reference's.
    high_frequency: f64,
}

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// Root mean square of x_k - 4 x_{k+1} + 6 x_{k+2} - 4 x_{k+3} + x_{k+4}.
fn fourth_differences(x: &[f64]) -> f64 {
    let d: Vec<f64> = x
        .windows(5)
        .map(|w| w[0] - 4.0 * w[1] + 6.0 * w[2] - 4.0 * w[3] + w[4])
        .collect();
    (d.iter().map(|v| v * v).sum::<f64>() / d.len() as f64).sqrt()
}

/// Every force of case `p` at the default solver.dt and the master's 10 ms against `file`.
fn measure(case: &'static str, p: &CraneParameters, file: &str) -> Vec<Measured> {
    let reference = Reference::load(file);
    let duration = *reference.column("t").last().unwrap();
    let history = run(p, duration, 0.01);
    let t = reference.column("t");
    assert_eq!(history.len(), t.len(), "{case}");
    FORCES
        .iter()
        .filter_map(|&(column, pick)| {
            let theirs = reference.columns.get(column)?;
            let scale = peak(theirs);
            if scale < 1e-9 {
                return None;
            }
            let ours: Vec<f64> = history.iter().map(|(_, o)| pick(o)).collect();
            let (mut pointwise, mut at) = (0.0, 0.0);
            for (k, (a, b)) in ours.iter().zip(theirs).enumerate() {
                let d = (a - b).abs() / scale;
                if d > pointwise {
                    (pointwise, at) = (d, t[k]);
                }
            }
            Some(Measured {
                case,
                column,
                pointwise,
                at,
                high_frequency: fourth_differences(&ours) / fourth_differences(theirs),
            })
        })
        .collect()
}

fn all_cases() -> Vec<Measured> {
    let mut rows = measure("default", &CraneParameters::default(), "default.csv");
    rows.extend(measure("fig8", &braking_mass(500.0), "fig8_m500.csv"));
    for (file, p, _) in fine_reference_cases() {
        rows.extend(measure(file.trim_end_matches(".csv"), &p, file));
    }
    rows
}

/// The largest pointwise distance each case's forces reach, as a fraction of their peaks, at
/// about 1.3 times the measured (the figures in docs/verification.md), and the outputs that
/// the 2 % and 1.5 times are not reached for yet, each with its own figure.
const POINTWISE: [(&str, f64); 5] = [
    ("default", 4e-3),
    ("fig8", 2e-2),
    ("fig9_v3", 5e-3),
    ("fig15_v2", 1.1e-2),
    ("fig16_v3", 2.5e-3),
];

/// (case, output, pointwise, high-frequency ratio) where the targets are not met, measured:
/// - fig. 8's 900 m/s^2 pulse falls inside one 10 ms step (model/tests/reference/README.md): the
///   horizontal reaction and the drive force 40 ms after it, 31 % and 4.2 % (fall as dt^2);
///   the moment's and vertical forces' high-frequency content 1.5 to 2.0 times.
/// - fig. 9 V3 after the stop at the rail end: the drive force 4.5 % (the step response of the
///   heavily damped 130 Hz mode the 500 kg trolley excites, which generalized-alpha at
///   omega h = 8 renders as a decaying period-2 oscillation whatever its start), the base's
///   horizontal reaction 5.0 % (the 10 ms step's period error of the sway: at 5 ms 4 times less).
/// - fig. 15 V2 after the stop at 8 s: the vertical forces' and the drive force's high-frequency
///   content 1.5 to 2.1 times (a partially resolved 30-40 Hz mode, same cause).
const OPEN: [(&str, &str, f64, f64); 11] = [
    ("fig8", "RX", 0.4, 1.5),
    ("fig8", "driveT", 5.5e-2, 1.5),
    ("fig8", "Mv_C", 2e-2, 2.5),
    ("fig8", "RZ", 2e-2, 2.0),
    ("fig8", "fZ", 2e-2, 2.0),
    ("fig9_v3", "driveT", 6e-2, 1.5),
    ("fig9_v3", "RX", 6.5e-2, 1.5),
    ("fig15_v2", "tension", 1.1e-2, 2.2),
    ("fig15_v2", "fZ", 1.1e-2, 2.2),
    ("fig15_v2", "RZ", 1.1e-2, 2.7),
    ("fig15_v2", "driveT", 1.1e-2, 1.8),
];

#[test]
fn every_force_of_every_paper_case_stays_close_to_the_reference_at_every_sample() {
    // Measured with the restart at jumps (before it: up to 2.3 % in the default scenario,
    // 31 % for fig. 9's drive force after each corner, high-frequency content 1.4 to 4.8 times
    // the reference's).
    let rows = all_cases();
    for m in &rows {
        println!(
            "{:>9} {:>8}: {:.2e} of the peak at t = {:.2} s, high-frequency content {:.2} times",
            m.case, m.column, m.pointwise, m.at, m.high_frequency
        );
    }
    for m in &rows {
        let open = OPEN.iter().find(|o| o.0 == m.case && o.1 == m.column);
        let (pointwise, high_frequency) = match open {
            Some(&(_, _, p, hf)) => (p, hf),
            None => {
                let case = POINTWISE.iter().find(|c| c.0 == m.case).unwrap();
                (case.1, 1.5)
            }
        };
        assert!(m.pointwise < pointwise, "{m:?}");
        assert!(m.high_frequency < high_frequency, "{m:?}");
    }
}

/// The largest fourth difference of the drive force over the samples in `window` (a sawtooth
/// of amplitude A adds 16 A), as a fraction of the run's peak.
fn period_two_after(history: &[(f64, CraneOutputs)], window: (f64, f64)) -> f64 {
    let force: Vec<f64> = history.iter().map(|(_, o)| o.drive_trolley_force).collect();
    let scale = peak(&force);
    history
        .windows(5)
        .zip(force.windows(5))
        .filter(|(h, _)| h[0].0 >= window.0 && h[4].0 <= window.1)
        .map(|(_, x)| (x[0] - 4.0 * x[1] + 6.0 * x[2] - 4.0 * x[3] + x[4]).abs())
        .fold(0.0, f64::max)
        / scale
}

/// Fig. 9's first corner (end of the acceleration, 2 s) moved by `delay` into a step, for
/// Table 1 profile `profile` and a trolley of `mass`, run to 0.8 s after it at the master's
/// step `h` (one internal step each up to the default solver.dt, 10 ms).
fn delayed_corner(profile: usize, mass: f64, delay: f64, h: f64) -> Vec<(f64, CraneOutputs)> {
    let mut p = support::scenarios::heavy_trolley(profile);
    p.trolley_mass = mass;
    p.trolley.start_time = delay;
    run(&p, 2.8 + delay, h)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// What a corner anywhere inside a step, at the master's 1, 2.5 or 10 ms, leaves of a
    /// period-2 oscillation in the drive force, the output that rings most (fig. 9's); the
    /// figures below are for 10 ms. The restart keeps the unresolved modes
    /// quasi-static, what the step response of the partially resolved ones (omega h of 3 to 10)
    /// adds decays at about rho_inf per step. Measured over 400 cases: fourth differences up
    /// to 0.16 of the peak from 0.1 s after the corner (V3 with 500 kg: 2.7e-2 to 5.1e-2), up
    /// to 8.4e-3 from 0.3 s (V3, 500 kg: 3.5e-3 to 5.5e-3; the converged run 4e-4 to 1.3e-3).
    /// M's full re-equilibration left the sawtooth of the jump: 0.96 from 0.1 s. Without the
    /// short sub-step's treatment (docs/model.md) a corner late in a step rang most, 0.39 and
    /// 2.5e-2: the sub-step after it resolved, and released, modes the following steps cannot
    /// follow.
    #[test]
    fn a_corner_anywhere_in_a_step_leaves_a_period_two_oscillation_that_dies_out(
        profile in 1usize..=3,
        mass in 100.0f64..1000.0,
        fraction in 0.0f64..1.0,
        h in prop::sample::select(vec![0.001, 0.0025, 0.01]),
    ) {
        let delay = fraction * h;
        let history = delayed_corner(profile, mass, delay, h);
        let corner = 2.0 + delay;
        let early = period_two_after(&history, (corner + 0.1, corner + 0.6));
        let late = period_two_after(&history, (corner + 0.3, corner + 0.8));
        // At the master's 1 and 2.5 ms the steps resolve what a 10 ms step cannot: measured
        // at most 1.8e-3 and 3.1e-3 from 0.1 s, 1.8e-3 and 2.7e-3 from 0.3 s (150 cases).
        let (early_bound, late_bound) = if h < 0.005 { (8e-3, 6e-3) } else { (0.2, 1.2e-2) };
        prop_assert!(early < early_bound, "from 0.1 s after the corner: {early:.2e} (h = {h})");
        prop_assert!(late < late_bound, "from 0.3 s after the corner: {late:.2e} (h = {h})");
    }
}
