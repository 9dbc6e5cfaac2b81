//! The FMU under any master's step, through the C ABI as a master calls it: fixed
//! communication steps from 0.1 ms to 1 s that do or do not divide the profiles' corner times,
//! time accumulated by the master with its rounding, the exact `t = k h` and libcosim's integer
//! nanoseconds, jittered steps, rollbacks with FMU states, and the input mode with new inputs at
//! every step. Every run must reach its end with no alarm the physics does not raise, converge
//! to the fine-step solution at second order in the internal step, and agree across masters
//! that name the same times up to rounding.

mod common;

use std::sync::OnceLock;

use common::{vr, Fmu, Instance, LoadCrane, State, OK};
use gantry_crane::fmi::{Kind, VARIABLES};

/// Outputs compared between runs: displacements, angles, moment, and every force that
/// contains accelerations.
const COMPARED: [&str; 11] = [
    "midspan.x",
    "midspan.y",
    "midspan.z",
    "midspan.moment",
    "payload.thetaX",
    "payload.thetaY",
    "cable.tension",
    "contact.fz",
    "base.Rz",
    "drive.trolleyForce",
    "drive.gantryForce",
];

/// Alarms that none of these scenarios raises physically (the cable stays taut, the trolley
/// stays inside the beam or stops exactly at its end, the coupling converges).
const ALARMS: [&str; 3] = ["flag.slackCable", "flag.notConverged", "flag.endStop"];

/// How a master names its communication points.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Clock {
    /// t += h, as Ecos and the FMI Compliance Checker do.
    Accumulated,
    /// t = k h, the step being t(k+1) - t(k), as fmpy does.
    Multiplied,
    /// t = n_k 1e-9 s with integer nanoseconds n_k = round(k h / 1 ns), as libcosim does.
    Nanoseconds,
    /// Steps of h (1 + 0.3 u), u uniform in [-1, 1] from a fixed seed, accumulated.
    Jittered(u64),
}

impl Clock {
    /// The master's k-th communication point for a nominal step h (`jitter` its running sum).
    fn point(self, k: usize, h: f64, previous: f64, rng: &mut u64) -> f64 {
        match self {
            Clock::Accumulated => previous + h,
            Clock::Multiplied => k as f64 * h,
            Clock::Nanoseconds => (k as f64 * h * 1e9).round() * 1e-9,
            Clock::Jittered(_) => {
                *rng = rng
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                let u = (*rng >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                previous + h * (1.0 + 0.3 * u)
            }
        }
    }
}

/// A scenario: parameters set by name before initialisation, the inputs at each step, its
/// length and the times at which runs are compared (away from the forcing's jumps).
struct Scenario {
    name: &'static str,
    parameters: &'static [(&'static str, f64)],
    inputs: Option<fn(f64) -> [f64; 3]>,
    stop: f64,
    checkpoints: &'static [f64],
}

const DEFAULT: Scenario = Scenario {
    name: "default",
    parameters: &[],
    inputs: None,
    stop: 12.0,
    // Corners at 2, 4, 6, 8 s; the trolley crosses nodes every 0.4 m.
    checkpoints: &[1.5, 3.3, 5.2, 7.1, 8.5, 9.9, 11.6, 12.0],
};

/// The planar frame with profile V3 (1.5 m/s^2 to 3 m/s) and the 400 kg payload.
const PLANAR_V3: Scenario = Scenario {
    name: "planar V3",
    parameters: &[
        ("options.planar", 1.0),
        ("gantry.mode", 0.0),
        ("trolley.vmax", 3.0),
        ("trolley.accel", 1.5),
        ("trolley.decel", 1.5),
    ],
    inputs: None,
    stop: 10.0,
    checkpoints: &[1.5, 3.1, 5.1, 7.5, 10.0],
};

/// The paper's 500 kg moving mass at 9 m/s braked in 10 ms (900 m/s^2) to rest at mid-span.
const BRAKING: Scenario = Scenario {
    name: "braking 500 kg",
    parameters: &[
        ("options.planar", 1.0),
        ("gantry.mode", 0.0),
        ("payload.mass", 0.0),
        ("trolley.mass", 500.0),
        ("trolley.mode", 2.0),
        ("trolley.s1", 6.0),
        ("trolley.vmax", 9.0),
        ("trolley.decel", 900.0),
    ],
    inputs: None,
    stop: 3.0,
    checkpoints: &[0.4, 0.9, 1.6, 3.0],
};

/// Input mode: all three drives follow accelerations that change at every communication step
/// (samples of smooth signals, held over the step), the trolley swinging about mid-span.
const INPUTS: Scenario = Scenario {
    name: "input mode",
    parameters: &[
        ("trolley.mode", 3.0),
        ("gantry.mode", 3.0),
        ("hoist.mode", 1.0),
        ("trolley.s0", 6.0),
    ],
    inputs: Some(|t| {
        [
            0.8 * (1.3 * t).sin() + 0.3 * (5.1 * t).sin(),
            0.2 * (0.9 * t).sin(),
            0.05 * (2.0 * t).sin(),
        ]
    }),
    stop: 6.0,
    checkpoints: &[1.5, 3.0, 4.5, 6.0],
};

/// Sets a parameter by name with the type the model description gives it.
fn set(inst: &Instance, name: &str, value: f64) {
    let v = VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"));
    let status = match v.kind {
        Kind::Real => inst.set_real(&[v.vr], &[value]),
        Kind::Integer => inst.set_integer(&[v.vr], &[value as i32]),
        Kind::Boolean => inst.set_boolean(&[v.vr], &[value as i32]),
    };
    assert_eq!(status, OK, "{name} = {value}: {:?}", inst.log.take());
}

/// What a run recorded.
struct Run {
    /// The compared outputs at every communication point (t = 0 first).
    every_step: Vec<Vec<f64>>,
    /// The compared outputs at the scenario's checkpoints.
    at_checkpoints: Vec<Vec<f64>>,
    /// Largest |value| of each compared output over the run.
    peaks: Vec<f64>,
}

/// How a run steps: the master's clock, the nominal step, and whether it rolls back (takes an
/// FMU state, tries a step half as long, restores, then steps as planned) every 7th step.
#[derive(Clone, Copy, Debug)]
struct Stepping {
    clock: Clock,
    h: f64,
    rollbacks: bool,
}

fn fixed(h: f64) -> Stepping {
    Stepping {
        clock: Clock::Accumulated,
        h,
        rollbacks: false,
    }
}

/// Simulates a scenario on a fresh instance, landing exactly on each checkpoint (a master
/// shortens the step before an output point).
fn simulate(fmu: &Fmu, scenario: &Scenario, stepping: Stepping) -> Run {
    let inst = fmu.instantiate(scenario.name);
    assert_eq!(inst.setup(0.0, Some(scenario.stop)), OK);
    assert_eq!(inst.enter(), OK);
    for &(name, value) in scenario.parameters {
        set(&inst, name, value);
    }
    assert_eq!(inst.exit(), OK, "{:?}", inst.log.take());
    let compared: Vec<u32> = COMPARED.iter().map(|n| vr(n)).collect();
    let alarms: Vec<u32> = ALARMS.iter().map(|n| vr(n)).collect();
    let inputs = [
        vr("trolley.accelerationIn"),
        vr("gantry.accelerationIn"),
        vr("hoist.accelerationIn"),
    ];
    let read = |inst: &Instance| inst.get_real(&compared).1;
    let mut run = Run {
        every_step: vec![read(&inst)],
        at_checkpoints: Vec::new(),
        peaks: vec![0.0; COMPARED.len()],
    };
    let mut rng = match stepping.clock {
        Clock::Jittered(seed) => seed,
        _ => 0,
    };
    let (mut t, mut k) = (0.0f64, 0usize);
    let mut checkpoints = scenario.checkpoints.iter().copied().peekable();
    let mut state: State = std::ptr::null_mut();
    while t < scenario.stop - 1e-9 {
        let mut next = stepping.clock.point(k + 1, stepping.h, t, &mut rng);
        let checkpoint = checkpoints.peek().copied();
        if let Some(c) = checkpoint {
            if next > c - 1e-9 {
                next = c;
            }
        }
        if let Some(signal) = scenario.inputs {
            assert_eq!(inst.set_real(&inputs, &signal(t)), OK);
        }
        if stepping.rollbacks && k % 7 == 3 {
            assert_eq!(inst.get_state(&mut state), OK);
            assert_eq!(
                inst.do_step(t, 0.5 * (next - t)),
                OK,
                "{:?}",
                inst.log.take()
            );
            assert_eq!(inst.set_state(state), OK);
        }
        let status = inst.do_step(t, next - t);
        assert_eq!(
            status,
            OK,
            "{} at h = {:e} ({:?}): the step from t = {t} failed: {:?}",
            scenario.name,
            stepping.h,
            stepping.clock,
            inst.log.take()
        );
        let (_, raised) = inst.get_boolean(&alarms);
        for (name, &flag) in ALARMS.iter().zip(&raised) {
            assert_eq!(
                flag,
                0,
                "{} at h = {:e} ({:?}): {name} raised at t = {next}: {:?}",
                scenario.name,
                stepping.h,
                stepping.clock,
                inst.log.take()
            );
        }
        let values = read(&inst);
        for (peak, v) in run.peaks.iter_mut().zip(&values) {
            assert!(v.is_finite(), "{} at t = {next}: not finite", scenario.name);
            *peak = peak.max(v.abs());
        }
        if checkpoint == Some(next) {
            checkpoints.next();
            run.at_checkpoints.push(values.clone());
        }
        run.every_step.push(values);
        (t, k) = (next, k + 1);
    }
    if !state.is_null() {
        assert_eq!(inst.free_state(&mut state), OK);
    }
    assert_eq!(run.at_checkpoints.len(), scenario.checkpoints.len());
    run
}

/// Largest difference at the checkpoints, as a fraction of each output's peak over `reference`.
fn distance(run: &Run, reference: &Run) -> f64 {
    let mut worst = 0.0f64;
    for (a, b) in run.at_checkpoints.iter().zip(&reference.at_checkpoints) {
        for ((x, y), peak) in a.iter().zip(b).zip(&reference.peaks) {
            worst = worst.max((x - y).abs() / peak.max(1e-300));
        }
    }
    worst
}

/// The internal step a communication step of h gives with the default solver.dt = 0.01 s.
fn internal_step(h: f64) -> f64 {
    h / (h / 0.01 * (1.0 - 1e-12)).ceil().max(1.0)
}

/// The fine-step solution of a scenario (h = solver.dt/16), computed once per test binary.
fn fine(fmu: &Fmu, scenario: &Scenario, cache: &'static OnceLock<Run>) -> &'static Run {
    cache.get_or_init(|| simulate(fmu, scenario, fixed(0.01 / 16.0)))
}

/// Runs a scenario at every step of `steps` and checks each against the fine-step solution:
/// its distance must not exceed twice the 10 ms run's, scaled by the square of its internal
/// step (second order, never away from the fine solution). For the braking pulse this holds
/// since the steps inside a pulse keep the settling window's parts (docs/model.md): before, the
/// window after its first corner ended inside the pulse at steps of 0.3 to 0.8 ms, and the
/// error rose from 9.9e-6 of a peak at 1.25 ms to 5.1e-5 at 0.5 ms, above this line.
fn check_grid(scenario: &Scenario, cache: &'static OnceLock<Run>, steps: &[Stepping]) {
    let fmu = Fmu::load();
    let reference = fine(&fmu, scenario, cache);
    let fine_step = 0.01 / 16.0;
    let e10 = distance(&simulate(&fmu, scenario, fixed(0.01)), reference);
    assert!(e10 > 0.0);
    for &stepping in steps {
        let run = simulate(&fmu, scenario, stepping);
        let d = distance(&run, reference);
        let dt = internal_step(stepping.h).max(fine_step);
        let allowed = 2.0 * e10 * (dt / 0.01).powi(2) + 1e-9;
        println!(
            "{:>15} h = {:8.2e} {:>13?}{}: {d:.2e} from the fine solution (10 ms: {e10:.2e}, allowed {allowed:.2e})",
            scenario.name,
            stepping.h,
            stepping.clock,
            if stepping.rollbacks { " rollbacks" } else { "" }
        );
        assert!(
            d <= allowed,
            "{} at h = {:e}: {d:e} from the fine solution, allowed {allowed:e}",
            scenario.name,
            stepping.h
        );
    }
}

/// Communication steps users choose: 0.1 ms to 1 s, most of them not dividing 2, 4, 6, 8 s.
const MASTER_STEPS: [f64; 11] = [
    1e-4, 2.5e-4, 5e-4, 1e-3, 2e-3, 3e-3, 0.01, 0.0125, 0.037, 0.1, 1.0,
];

#[test]
fn default_scenario_runs_and_converges_at_every_master_step() {
    static FINE: OnceLock<Run> = OnceLock::new();
    let steps: Vec<Stepping> = MASTER_STEPS.iter().map(|&h| fixed(h)).collect();
    check_grid(&DEFAULT, &FINE, &steps);
}

#[test]
fn jittered_steps_and_rollbacks_run_and_converge() {
    static FINE: OnceLock<Run> = OnceLock::new();
    let steps = jittered_and_rolled_back(&[3e-4, 1e-3, 7e-3, 0.023]);
    check_grid(&DEFAULT, &FINE, &steps);
    rollbacks_leave_no_trace(&DEFAULT, steps[3]);
}

/// Each step size twice: on a jittered clock, and on the accumulated clock with rollbacks.
fn jittered_and_rolled_back(sizes: &[f64]) -> Vec<Stepping> {
    sizes
        .iter()
        .flat_map(|&h| {
            [(Clock::Jittered(7), false), (Clock::Accumulated, true)].map(|(clock, rollbacks)| {
                Stepping {
                    clock,
                    h,
                    rollbacks,
                }
            })
        })
        .collect()
}

/// A rolled-back step leaves no trace: the run with rollbacks equals the one without bit for
/// bit.
fn rollbacks_leave_no_trace(scenario: &Scenario, stepping: Stepping) {
    assert!(stepping.rollbacks);
    let fmu = Fmu::load();
    let with = simulate(&fmu, scenario, stepping);
    let without = simulate(
        &fmu,
        scenario,
        Stepping {
            rollbacks: false,
            ..stepping
        },
    );
    let bits =
        |r: &Run| -> Vec<u64> { r.every_step.iter().flatten().map(|x| x.to_bits()).collect() };
    assert_eq!(bits(&with), bits(&without), "{}", scenario.name);
}

#[test]
fn planar_v3_and_the_braked_mass_run_and_converge_at_small_steps() {
    static PLANAR: OnceLock<Run> = OnceLock::new();
    static BRAKED: OnceLock<Run> = OnceLock::new();
    let steps: Vec<Stepping> = [1e-4, 5e-4, 1e-3, 0.0125, 0.1]
        .iter()
        .map(|&h| fixed(h))
        .collect();
    check_grid(&PLANAR_V3, &PLANAR, &steps);
    check_grid(&BRAKING, &BRAKED, &steps);
}

#[test]
fn the_braking_pulse_converges_under_jittered_steps_rollbacks_and_steps_across_it() {
    // The steps inside the 10 ms pulse keep the settling window's parts up to its second
    // corner, counted in whole grid steps from each corner (docs/model.md): with jittered
    // clocks, with rollbacks, and at communication steps of 23 and 37 ms, which hold both
    // corners of the pulse, the run stays on the second-order line to the fine solution.
    static BRAKED: OnceLock<Run> = OnceLock::new();
    let steps = jittered_and_rolled_back(&[3e-4, 1e-3, 7e-3, 0.023, 0.037]);
    check_grid(&BRAKING, &BRAKED, &steps);
    // Rolled back inside the pulse's windows as anywhere.
    rollbacks_leave_no_trace(&BRAKING, steps[3]);
}

#[test]
fn input_mode_with_new_inputs_at_every_step_converges_without_spikes() {
    // The master holds each input over its step (zero-order hold), so the forcing itself
    // changes with h: the outputs approach the smooth-input solution at first order in h
    // (the hold's error), and no step, however short, may spike a force.
    let fmu = Fmu::load();
    let runs: Vec<(f64, Run)> = [1e-2, 1e-3, 1e-4]
        .iter()
        .map(|&h| (h, simulate(&fmu, &INPUTS, fixed(h))))
        .collect();
    let finest = &runs[2].1;
    let coarse = distance(&runs[0].1, finest);
    let medium = distance(&runs[1].1, finest);
    println!("input mode: {coarse:.2e} at 10 ms, {medium:.2e} at 1 ms from the 0.1 ms run");
    // First order against the 0.1 ms run: (10 - 0.1) / (1 - 0.1) = 11 (second order would give
    // 101). Measured 1.12e-2 / 1.02e-3 = 11.0; held within 8 to 14.
    let ratio = coarse / medium;
    assert!(
        (8.0..14.0).contains(&ratio),
        "{coarse:e} then {medium:e}: ratio {ratio}"
    );
    for (h, run) in &runs {
        for ((name, peak), fine_peak) in COMPARED.iter().zip(&run.peaks).zip(&finest.peaks) {
            assert!(
                *peak <= 1.02 * fine_peak + 1e-6,
                "h = {h:e}: {name} peaks at {peak:e}, the 0.1 ms run at {fine_peak:e}"
            );
        }
    }
}

#[test]
fn masters_that_name_the_same_times_up_to_rounding_agree() {
    // fmpy (t = k h), libcosim (integer nanoseconds) and Ecos or fmuCheck (t += h) name the
    // same times up to rounding. Measured: 5.5e-11 to 1.4e-10 of the peaks (default, 1 ms to
    // 0.1 s; 1.7e-10 at 0.1 ms), 8.5e-12 to 9.9e-12 (planar V3): times a rounding apart start
    // the coupling iteration a rounding apart, and it stops anywhere within solver.tolerance =
    // 1e-10 of its fixed point. Held to 4e-10, between 2 and 3 times the largest.
    let fmu = Fmu::load();
    for (scenario, h) in [
        (&DEFAULT, 1e-3),
        (&DEFAULT, 0.01),
        (&DEFAULT, 0.0125),
        (&DEFAULT, 0.1),
        (&PLANAR_V3, 5e-4),
    ] {
        let runs: Vec<Run> = [Clock::Multiplied, Clock::Accumulated, Clock::Nanoseconds]
            .iter()
            .map(|&clock| {
                let stepping = Stepping {
                    clock,
                    h,
                    rollbacks: false,
                };
                simulate(&fmu, scenario, stepping)
            })
            .collect();
        for other in &runs[1..] {
            assert_eq!(other.every_step.len(), runs[0].every_step.len());
            let mut worst = 0.0f64;
            for (a, b) in runs[0].every_step.iter().zip(&other.every_step) {
                for ((x, y), peak) in a.iter().zip(b).zip(&runs[0].peaks) {
                    worst = worst.max((x - y).abs() / peak);
                }
            }
            println!(
                "{} at h = {h:e}: masters differ by {worst:.1e} of the peaks",
                scenario.name
            );
            assert!(worst < 4e-10, "{} at h = {h:e}: {worst:e}", scenario.name);
        }
    }
}
