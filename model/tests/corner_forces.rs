//! Forces right after corners, stops and input jumps (docs/model.md, "At a jump of the
//! forcing"): every force output at every 10 ms sample of the paper cases against a reference
//! history, pointwise as a fraction of its peak, and the high-frequency content of each whole
//! run (the root mean square of its fourth differences) against the reference's.

mod support;

use gantry_crane_model::parameters::MotionMode;
use gantry_crane_model::{Crane, CraneInputs, CraneOutputs, CraneParameters};
use proptest::prelude::*;
use support::forces::{Pick, FORCES};
use support::reference::Reference;
use support::scenarios::{braking_mass, fine_reference_cases, run};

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
/// about 1.3 times the measured (the figures in docs/verification.md; fig. 8's R_X 1.36e-2
/// after the pulse, its f_Z and R_Z 1.35e-2 and 1.28e-2 as the mass enters the beam at 9 m/s).
const POINTWISE: [(&str, f64); 5] = [
    ("default", 5.7e-4),
    ("fig8", 1.8e-2),
    ("fig9_v3", 3.5e-3),
    ("fig15_v2", 1.75e-3),
    ("fig16_v3", 9.6e-4),
];

#[test]
fn every_force_of_every_paper_case_stays_close_to_the_reference_at_every_sample() {
    // Measured with the settling windows after planned jumps and the period correction of the
    // resolved modes (before the windows, with the restart alone: up to 3.0e-3 in the default
    // scenario, 31 % for fig. 8's horizontal reaction, 4.5 % for fig. 9's drive force after
    // the stop, fig. 15's high-frequency content 2.1 times the reference's; with neither, 31 %
    // for fig. 9's drive force after each corner; with the windows but no period correction,
    // the three sway outputs of `the_period_correction_keeps_the_free_sway_in_phase`).
    let rows = all_cases();
    for m in &rows {
        println!(
            "{:>9} {:>8}: {:.2e} of the peak at t = {:.2} s, high-frequency content {:.2} times",
            m.case, m.column, m.pointwise, m.at, m.high_frequency
        );
    }
    for m in &rows {
        let pointwise = POINTWISE.iter().find(|c| c.0 == m.case).unwrap().1;
        assert!(m.pointwise < pointwise, "{m:?}");
        assert!(m.high_frequency < 1.5, "{m:?}");
    }
}

#[test]
fn the_period_correction_keeps_the_free_sway_in_phase() {
    // The frame's lightly damped sway, free after fig. 8's pulse and fig. 9's stop at 6 s: the
    // plain 10 ms step resolves it (omega h = 0.15 to 0.24) but lengthens its period by
    // c (omega h)^2 (0.2-0.5 %), a phase error of 4 % of its amplitude after a few periods
    // (measured 4.2e-2, 4.1e-2 and 2.6e-2 of the peaks: fig. 8's R_X at 3.3 s, fig. 9's R_X
    // and drive force at 7.5 s). With the correction: 1.29e-2 (at 0.89 s, no longer the
    // sway's), 1.7e-3 and 2.8e-3.
    let open = [
        ("fig8", "RX", braking_mass(500.0), "fig8_m500.csv"),
        (
            "fig9_v3",
            "RX",
            support::scenarios::heavy_trolley(3),
            "fig9_v3.csv",
        ),
        (
            "fig9_v3",
            "driveT",
            support::scenarios::heavy_trolley(3),
            "fig9_v3.csv",
        ),
    ];
    for (case, column, p, file) in open {
        let mut plain = p;
        plain.solver.period_correction = false;
        let pick = |p: &CraneParameters| {
            let rows = measure(case, p, file);
            rows.into_iter().find(|m| m.column == column).unwrap()
        };
        let (with, without) = (pick(&p), pick(&plain));
        println!(
            "{case} {column}: {:.2e} at {:.2} s, without the correction {:.2e} at {:.2} s",
            with.pointwise, with.at, without.pointwise, without.at
        );
        assert!(without.pointwise > 2e-2, "{without:?}");
        assert!(with.pointwise < 2e-2, "{with:?}");
        assert!(
            with.pointwise < without.pointwise / 3.0,
            "{with:?} against {without:?}"
        );
    }
}

/// Fig. 9's V3 move in input mode: the trolley's acceleration input 1.5 m/s^2 until 2 s, 0 until
/// 3 s, -1.5 m/s^2 until 5 s (at rest at 9 m), held over each 10 ms communication step, with
/// the internal step `dt`.
fn input_v3(dt: f64, corrected: bool) -> Vec<CraneOutputs> {
    let mut p = support::scenarios::heavy_trolley(3);
    p.trolley.mode = MotionMode::Input;
    p.solver.dt = dt;
    p.solver.period_correction = corrected;
    let input = |t: f64| match t {
        t if t < 2.0 => 1.5,
        t if t < 3.0 => 0.0,
        t if t < 5.0 => -1.5,
        _ => 0.0,
    };
    let mut crane = Crane::new(&p).unwrap();
    let h = 0.01;
    let mut out = vec![*crane.outputs()];
    for k in 0..900 {
        let t = k as f64 * h;
        let inputs = CraneInputs {
            trolley_acceleration: input(t + 0.5 * h),
            ..CraneInputs::default()
        };
        crane.set_inputs(inputs).unwrap();
        crane.do_step_from(t, h).unwrap();
        out.push(*crane.outputs());
    }
    out
}

#[test]
fn input_jumps_leave_every_force_within_two_percent() {
    // The same corners as fig. 9's profile, as jumps of a master's input: they take the
    // restart alone, no settling window (docs/model.md). Against the same inputs at a 0.2 ms
    // internal step, every force at every 10 ms sample: measured 1.97e-2 (the drive force
    // 0.05 s after the start from rest with 1.5 m/s^2), 1.73e-2 (R_X after the stop at 5 s),
    // 3.3e-3 (f_Z), 1.4e-3 (R_Z), 1.1e-3 (M_v); without the period correction the sway after
    // the stop carries R_X 5.3e-2 and the drive force 3.2e-2 (at 5.0 s). A profile's corners
    // with their windows reach 1.7e-3 and 2.8e-3 there.
    let fine = input_v3(0.0002, true);
    let plain = input_v3(0.01, false);
    let corrected = input_v3(0.01, true);
    let scale = |pick: Pick| peak(&fine.iter().map(pick).collect::<Vec<_>>());
    let worst = |run: &[CraneOutputs], pick: Pick| {
        run.iter()
            .zip(&fine)
            .map(|(a, b)| (pick(a) - pick(b)).abs() / scale(pick))
            .fold(0.0, f64::max)
    };
    // Every force the case has (no payload: no tension; no gantry drive).
    for &(name, pick) in FORCES.iter().filter(|(_, pick)| scale(*pick) > 1e-9) {
        let (with, without) = (worst(&corrected, pick), worst(&plain, pick));
        println!("input-mode V3 {name}: {with:.2e} ({without:.2e} without the period correction)");
        assert!(with < 2e-2, "{name}: {with:.3e}");
    }
    let rx = FORCES.iter().find(|f| f.0 == "RX").unwrap().1;
    assert!(
        worst(&plain, rx) > 4e-2,
        "the sway's period error is what it corrects"
    );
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
    /// period-2 oscillation in the drive force, the output that rang most (fig. 9's). The
    /// settling window after the corner follows the modes the regular step cannot at a tenth
    /// of it until they have settled, and the restart at the corner keeps what the window's
    /// steps do not resolve quasi-static (docs/model.md). At 10 ms the fourth differences
    /// reach 1.3e-2 of the peak from 0.1 s after the corner (in the window's 2 ms steps still)
    /// and 2.8e-3 from 0.3 s, about what 1 and 2.5 ms steps leave (the converged run's 4e-4 to
    /// 1.3e-3 is the sway's own content); with the restart alone they reached 0.16 and 8.4e-3
    /// (400 cases), with M's full re-equilibration 0.96 from 0.1 s.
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
        // Measured over 3000 cases: at most 2.4e-3, 3.2e-3 and 1.26e-2 from 0.1 s after the
        // corner at the master's 1, 2.5 and 10 ms (the largest for V3 corners late in a step),
        // 2.1e-3, 2.9e-3 and 3.0e-3 from 0.3 s; with the period correction of the resolved
        // modes over 1500 more: 2.4e-3, 3.2e-3, 1.25e-2 and 2.0e-3, 3.0e-3, 3.0e-3.
        let (early_bound, late_bound) = if h < 0.005 { (4e-3, 3.8e-3) } else { (1.6e-2, 3.7e-3) };
        prop_assert!(early < early_bound, "from 0.1 s after the corner: {early:.2e} (h = {h})");
        prop_assert!(late < late_bound, "from 0.3 s after the corner: {late:.2e} (h = {h})");
    }
}
