//! Operating events of a crane's day (docs/operating-events.md): the emergency stop (every axis
//! in profile or acceleration mode brakes at its `*.brakeDecel` to rest and holds) and the
//! hoist's limit switches (`hoist.minLength`, `hoist.maxLength`) in every hoist mode; at
//! communication steps from 0.1 ms to 0.1 s and uneven, through the FMU, and with FMU states
//! saved mid-event.

mod common;

use common::*;
use gantry_crane::model::parameters::{HoistMode, MotionMode};
use gantry_crane::model::{Crane, CraneInputs, CraneOutputs, CraneParameters};
use proptest::prelude::*;

/// Position, speed of the trolley, the gantry and the hoist.
fn axes(o: &CraneOutputs) -> [(f64, f64); 3] {
    [
        (o.trolley_s, o.trolley_v),
        (o.gantry_y, o.gantry_v),
        (o.hoist_length, o.hoist_rate),
    ]
}

fn decelerations(p: &CraneParameters) -> [f64; 3] {
    [
        p.trolley.brake_deceleration,
        p.gantry.brake_deceleration,
        p.hoist.brake_deceleration,
    ]
}

/// Steps `crane` from its time by the steps `steps`, with the emergency stop `stop(t)` at each
/// communication point t; the outputs after each step with their time.
fn step_model(
    crane: &mut Crane,
    steps: impl IntoIterator<Item = f64>,
    stop: impl Fn(f64) -> bool,
) -> Vec<(f64, CraneOutputs)> {
    steps
        .into_iter()
        .map(|h| {
            let t = crane.time();
            let inputs = CraneInputs {
                emergency_stop: stop(t),
                ..crane.inputs()
            };
            crane.set_inputs(inputs).unwrap();
            crane.do_step_from(t, h).unwrap();
            (crane.time(), *crane.outputs())
        })
        .collect()
}

/// The default move with an emergency stop from the first communication point at or after
/// `t_stop` to `t_release`, stepped by `steps`; checks that each axis brakes at its
/// deceleration from the kinematics it had then (the speed falling linearly, to rest where
/// v^2 / (2 a) further on, at v / a later) and stays there, also after the release; returns
/// the time the last axis came to rest after the stop.
fn check_default_move_stops(steps: &[f64], t_stop: f64, t_release: f64) -> f64 {
    let p = CraneParameters::default();
    let a = decelerations(&p);
    let mut crane = Crane::new(&p).unwrap();
    let mut t = 0.0;
    let mut k = 0;
    while t < t_stop - 1e-12 {
        step_model(&mut crane, [steps[k % steps.len()]], |_| false);
        t = crane.time();
        k += 1;
    }
    let (t_e, at_stop) = (crane.time(), axes(crane.outputs()));
    let rest_times = (0..3).map(|i| t_e + at_stop[i].1.abs() / a[i]);
    let last_rest = rest_times.clone().fold(t_e, f64::max);
    let rest: Vec<f64> = (0..3)
        .map(|i| at_stop[i].0 + at_stop[i].1 * at_stop[i].1.abs() / (2.0 * a[i]))
        .collect();
    let remaining = steps.iter().cycle().skip(k).copied();
    let end = t_release + 2.0;
    let mut history = Vec::new();
    for h in remaining {
        history.extend(step_model(&mut crane, [h], |t| t < t_release - 1e-12));
        if crane.time() > end {
            break;
        }
    }
    for (t, o) in &history {
        for (i, ((x, v), t_rest)) in axes(o).into_iter().zip(rest_times.clone()).enumerate() {
            let tol = 1e-9 * (1.0 + rest[i].abs());
            if *t >= t_rest {
                // (a rest a rounding error before a step's end leaves that error in its speed)
                assert!(
                    v.abs() < 1e-12,
                    "axis {i} at t = {t} s: {v}, at rest from {t_rest} s"
                );
                assert!(
                    (x - rest[i]).abs() < tol,
                    "axis {i} at {t} s: {x} m, not {}",
                    rest[i]
                );
            } else {
                let v_expected = at_stop[i].1 - at_stop[i].1.signum() * a[i] * (t - t_e);
                assert!(
                    (v - v_expected).abs() < 1e-9,
                    "axis {i} at {t} s: {v} m/s braking, not {v_expected}"
                );
            }
        }
    }
    last_rest - t_e
}

#[test]
fn an_emergency_stop_brings_every_axis_of_the_default_move_to_rest_and_holds_it() {
    // At t = 3 s the trolley cruises at 2 m/s, the gantry accelerates through 0.9 m/s and
    // the hoist hauls in at 0.05 m/s: at rest within 2 / 1, 0.9 / 0.5 and 0.05 / 1 s, the
    // stop distances 2 m, 0.81 m and 1.25 mm. The profiles stay abandoned after the release.
    let braking = check_default_move_stops(&[0.01], 3.0, 8.0);
    assert!(
        (braking - 2.0).abs() < 1e-9,
        "the trolley last, after {braking} s"
    );
}

#[test]
fn the_stop_is_the_same_at_every_communication_step_and_with_uneven_steps() {
    for steps in [
        vec![1e-4],
        vec![1e-3],
        vec![0.1],
        vec![0.013, 0.004, 0.021, 0.0007, 0.01],
    ] {
        check_default_move_stops(&steps, 1.0, 3.5);
    }
}

/// The trolley in acceleration mode under `input` [m/s^2] with an emergency stop over
/// [`on`, `off`): its speed after each 10 ms step.
fn trolley_on_its_input(input: f64, on: f64, off: f64, duration: f64) -> Vec<(f64, f64)> {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::Input;
    p.trolley.start = 1.0;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
    let mut crane = Crane::new(&p).unwrap();
    crane
        .set_inputs(CraneInputs {
            trolley_acceleration: input,
            ..crane.inputs()
        })
        .unwrap();
    let n = (duration / 0.01).round() as usize;
    step_model(&mut crane, vec![0.01; n], |t| {
        t >= on - 1e-9 && t < off - 1e-9
    })
    .into_iter()
    .map(|(t, o)| (t, o.trolley_v))
    .collect()
}

#[test]
fn an_acceleration_driven_axis_brakes_holds_while_stopped_and_follows_its_input_after() {
    // 0.5 m/s^2 for 2 s (1 m/s), braked at 1 m/s^2 to rest at 3 s, held against the input
    // until the release at 4 s, then 0.5 m/s^2 again.
    for (t, v) in trolley_on_its_input(0.5, 2.0, 4.0, 5.0) {
        let expected = if t <= 2.0 + 1e-9 {
            0.5 * t
        } else if t <= 3.0 {
            1.0 - (t - 2.0)
        } else if t <= 4.0 + 1e-9 {
            0.0
        } else {
            0.5 * (t - 4.0)
        };
        assert!(
            (v - expected).abs() < 1e-9,
            "at {t} s: {v} m/s, not {expected}"
        );
    }
}

#[test]
fn an_end_stop_reached_while_braking_stops_the_axis_there() {
    // 1.5 m/s at 1 m/s^2 needs 1.125 m; the end stop is 0.5 m away: the trolley stops there
    // (the end-stop alarm raised) instead of passing it.
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::Input;
    p.trolley.start = p.portal.span - 1.625;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
    let mut crane = Crane::new(&p).unwrap();
    crane
        .set_inputs(CraneInputs {
            trolley_acceleration: 1.5,
            ..crane.inputs()
        })
        .unwrap();
    // 1 s at 1.5 m/s^2: 0.75 m, 1.5 m/s, 0.875 m from the end; then the stop.
    let run = step_model(&mut crane, vec![0.01; 200], |t| t >= 1.0 - 1e-9);
    let (t1, at_stop) = run[99];
    assert!((t1 - 1.0).abs() < 1e-12 && (at_stop.trolley_v - 1.5).abs() < 1e-12);
    // Braking: s(t) = s1 + 1.5 tau - tau^2 / 2 reaches L at tau = 1.5 - sqrt(2.25 - 1.75).
    let tau = 1.5 - (2.25f64 - 2.0 * 0.875).sqrt();
    for (t, o) in &run[100..] {
        if *t >= 1.0 + tau {
            assert_eq!((o.trolley_s, o.trolley_v), (p.portal.span, 0.0), "at {t} s");
        } else {
            assert!(o.trolley_s < p.portal.span, "at {t} s");
        }
    }
    assert!(run[100..].iter().any(|(_, o)| o.flag_end_stop));
}

#[test]
fn force_driven_axes_are_left_to_their_drive_train() {
    // In force modes the brake is the drive train's (its own emergencyStop input): the crane
    // runs on bit for bit.
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::Force;
    p.gantry.mode = MotionMode::Force;
    p.hoist.mode = HoistMode::Force;
    let pushed = |stop: bool| {
        let mut crane = Crane::new(&p).unwrap();
        crane
            .set_inputs(CraneInputs {
                trolley_force: 400.0,
                gantry_force: 900.0,
                ..crane.inputs()
            })
            .unwrap();
        step_model(&mut crane, vec![0.01; 200], |t| stop && t > 0.5)
            .into_iter()
            .map(|(_, o)| model_output_bits_of(&o))
            .collect::<Vec<_>>()
    };
    let (free, stopped) = (pushed(false), pushed(true));
    assert_eq!(free, stopped);
    // (and they move: the check above would hold for a crane at rest too)
    let mut crane = Crane::new(&p).unwrap();
    crane
        .set_inputs(CraneInputs {
            trolley_force: 400.0,
            ..crane.inputs()
        })
        .unwrap();
    let last = step_model(&mut crane, vec![0.01; 100], |_| true)
        .pop()
        .unwrap()
        .1;
    assert!(last.trolley_v > 0.1, "{}", last.trolley_v);
}

fn model_output_bits_of(o: &CraneOutputs) -> Vec<u64> {
    [
        o.trolley_s,
        o.trolley_v,
        o.gantry_y,
        o.gantry_v,
        o.hoist_length,
        o.hoist_rate,
        o.midspan_z,
    ]
    .map(f64::to_bits)
    .to_vec()
}

#[test]
fn the_energy_account_holds_through_an_emergency_stop() {
    // The braking work goes through the drive forces: W = dE + D at every communication point,
    // within the integration error the profile corners leave (1e-4 of the work moved).
    let p = CraneParameters::default();
    let mut crane = Crane::new(&p).unwrap();
    let o0 = *crane.outputs();
    let energy = |o: &CraneOutputs| o.energy_kinetic + o.energy_strain + o.energy_potential;
    let power =
        |o: &CraneOutputs| o.trolley_power.abs() + o.gantry_power.abs() + o.hoist_power.abs();
    let (mut moved, mut worst, mut before) = (0.0, 0.0f64, power(&o0));
    for (_, o) in step_model(&mut crane, vec![0.01; 800], |t| t >= 3.0 - 1e-9) {
        moved += 0.5 * 0.01 * (before + power(&o));
        before = power(&o);
        let work = o.trolley_work + o.gantry_work + o.hoist_work;
        let residual = work - (energy(&o) - energy(&o0) + o.energy_dissipated);
        worst = worst.max(residual.abs());
    }
    println!("worst residual {worst:.3e} J of {moved:.1} J moved");
    // Measured 3.9e-6 of the work moved at 10 ms.
    assert!(worst < 1e-5 * moved, "{worst} J of {moved} J");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// A stop at any communication point of the default move, with uneven steps around it.
    #[test]
    fn a_stop_anywhere_in_the_move_rests_every_axis_where_its_braking_ends(
        t_stop in 0.0..14.0f64,
        steps in proptest::collection::vec(0.002..0.05f64, 1..6),
    ) {
        // The trolley from 2 m/s at 1 m/s^2, the gantry from 1.2 m/s at 0.5 m/s^2.
        let braking = check_default_move_stops(&steps, t_stop, t_stop + 3.0);
        prop_assert!(braking <= 2.4 + 1e-9);
    }
}

/// The hoist in mode `mode` from 5 m with `hoist.maxLength` = 6 m, paying out: the cable
/// length after each 10 ms step over 4 s and the messages logged.
fn paid_out(mode: HoistMode) -> (Vec<CraneOutputs>, Vec<String>) {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::None;
    p.gantry.mode = MotionMode::None;
    p.hoist.mode = mode;
    p.hoist.rate0 = 0.5;
    p.hoist.max_length = 6.0;
    let mut crane = Crane::new(&p).unwrap();
    crane
        .set_inputs(CraneInputs {
            hoist_acceleration: 0.5,
            // 80 % of the payload's weight: it sinks at 0.2 g.
            hoist_force: 0.8 * p.payload.mass * p.gravity,
            ..crane.inputs()
        })
        .unwrap();
    let outputs = step_model(&mut crane, vec![0.01; 400], |_| false)
        .into_iter()
        .map(|(_, o)| o)
        .collect();
    let messages = crane.take_events().into_iter().map(|e| e.message).collect();
    (outputs, messages)
}

#[test]
fn the_hoist_stops_paying_out_at_its_maximum_length_in_every_mode() {
    for mode in [HoistMode::ConstantRate, HoistMode::Input, HoistMode::Force] {
        let (outputs, messages) = paid_out(mode);
        let last = outputs.last().unwrap();
        assert_eq!(last.hoist_length, 6.0, "{mode:?}");
        assert_eq!(last.hoist_rate, 0.0, "{mode:?}");
        assert!(last.flag_max_length, "{mode:?}");
        // (6 m up to the rounding of the communication point that ends the profile's segment)
        assert!(
            outputs.iter().all(|o| o.hoist_length <= 6.0 + 1e-12),
            "{mode:?}"
        );
        assert!(
            last.cable_tension.is_finite() && last.cable_tension > 0.0,
            "{mode:?}"
        );
        let about: Vec<_> = messages
            .iter()
            .filter(|m| m.contains("hoist.maxLength"))
            .collect();
        assert_eq!(about.len(), 1, "{mode:?}: {messages:?}");
        // Reached when the length first reads 6 m, and flagged from then on only.
        let first = outputs.iter().position(|o| o.hoist_length >= 6.0).unwrap();
        assert!(
            outputs[..first].iter().all(|o| !o.flag_max_length),
            "{mode:?}"
        );
    }
    // Constant rate: at 0.5 m/s the metre takes 2 s.
    let (outputs, _) = paid_out(HoistMode::ConstantRate);
    assert!(outputs[198].hoist_length < 6.0 && (outputs[199].hoist_length - 6.0).abs() < 1e-12);
}

#[test]
fn bad_limits_and_brake_decelerations_are_errors_naming_the_variable() {
    let refused = |edit: &dyn Fn(&mut CraneParameters), name: &str| {
        let mut p = CraneParameters::default();
        edit(&mut p);
        let e = Crane::new(&p)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(e.contains(name), "{name}: {e:?}");
    };
    refused(&|p| p.hoist.max_length = 4.0, "hoist.maxLength");
    refused(&|p| p.hoist.max_length = f64::NAN, "hoist.maxLength");
    refused(&|p| p.hoist.max_length = f64::INFINITY, "hoist.maxLength");
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        refused(
            &|p| p.trolley.brake_deceleration = bad,
            "trolley.brakeDecel",
        );
        refused(&|p| p.gantry.brake_deceleration = bad, "gantry.brakeDecel");
        refused(&|p| p.hoist.brake_deceleration = bad, "hoist.brakeDecel");
    }
}

const H: f64 = 0.01;

fn stop_input(inst: &Instance, on: bool) {
    assert_eq!(inst.set_boolean(&[vr("emergencyStop")], &[on as i32]), OK);
}

#[test]
fn through_the_fmu_the_stop_is_a_boolean_input_and_a_state_saved_mid_stop_replays() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("estop");
    inst.initialize();
    run(&inst, 0.0, H, 300);
    stop_input(&inst, true);
    run(&inst, 3.0, H, 50);
    // Mid-braking: the trolley at 1.5 m/s.
    let (_, v) = inst.get_real(&[vr("trolley.v")]);
    assert!((v[0] - 1.5).abs() < 1e-9, "{}", v[0]);
    let mut state: State = std::ptr::null_mut();
    assert_eq!(inst.get_state(&mut state), OK);
    let (status, bytes) = inst.serialize(state);
    assert_eq!(status, OK);
    let first = run(&inst, 3.5, H, 250);
    let (_, v) = inst.get_real(&[vr("trolley.v"), vr("gantry.v"), vr("hoist.rate")]);
    assert_eq!(v, vec![0.0; 3]);
    // The input is part of the state: released before the replay, it is set again by it.
    stop_input(&inst, false);
    assert_eq!(inst.set_state(state), OK);
    let (_, on) = inst.get_boolean(&[vr("emergencyStop")]);
    assert_eq!(on, vec![1]);
    assert_eq!(run(&inst, 3.5, H, 250), first);
    // And in another instance from the serialized bytes.
    let other = fmu.instantiate("other");
    other.initialize();
    let mut restored: State = std::ptr::null_mut();
    assert_eq!(other.deserialize(&bytes, &mut restored), OK);
    assert_eq!(other.set_state(restored), OK);
    assert_eq!(run(&other, 3.5, H, 250), first);
    assert_eq!(inst.free_state(&mut { state }), OK);
    assert_eq!(other.free_state(&mut { restored }), OK);
}

#[test]
fn the_stop_refuses_a_real_and_the_instance_goes_on() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("typed");
    inst.initialize();
    assert_eq!(inst.set_real(&[vr("emergencyStop")], &[1.0]), ERROR);
    let log = inst.log.take();
    assert!(
        log.iter().any(|m| m.text.contains("emergencyStop")),
        "{log:?}"
    );
    run(&inst, 0.0, H, 10);
}
