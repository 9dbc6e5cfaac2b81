//! Operating events of a crane's day (docs/operating-events.md): the emergency stop (every axis
//! in profile or acceleration mode brakes at its `*.brakeDecel` to rest and holds) and the
//! hoist's limit switches (`hoist.minLength`, `hoist.maxLength`) in every hoist mode; at
//! communication steps from 0.1 ms to 0.1 s and uneven, through the FMU, and with FMU states
//! saved mid-event.

#[path = "support/buffer_case.rs"]
mod buffer_case;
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

/// Saves `crane`'s state as bytes, steps on `n` times by 10 ms, restores the state from the
/// bytes and steps again: the same outputs, bit for bit.
fn replays_from_its_bytes(crane: &mut Crane, n: usize) {
    let bytes = crane.save_state().to_bytes();
    let go_on = |crane: &mut Crane| {
        (0..n)
            .map(|_| {
                crane.do_step_from(crane.time(), 0.01).unwrap();
                common::model_output_bits(crane)
            })
            .collect::<Vec<_>>()
    };
    let first = go_on(crane);
    let state = gantry_crane::model::CraneState::from_bytes(&bytes).unwrap();
    crane.restore_state(&state).unwrap();
    assert_eq!(go_on(crane), first);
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

/// Building a crane from the defaults changed by `edit` is an error naming `name`.
/// The force-driven hoist pulled with 80 % of the load's weight from 5 m with its rope-limit
/// buffers (`stiffness` N/m over 0.2 m before hoist.maxLength = 6 m), stepped by `dt` for 8 s
/// from rest: the outputs after each step.
fn into_the_rope_buffer(stiffness: f64, dt: f64) -> Vec<CraneOutputs> {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::None;
    p.gantry.mode = MotionMode::None;
    p.hoist.mode = HoistMode::Force;
    p.hoist.drive_mass = 100.0;
    p.hoist.max_length = 6.0;
    p.buffers.hoist_stroke = 0.2;
    p.buffers.hoist_stiffness = stiffness;
    p.solver.dt = dt;
    let mut crane = Crane::new(&p).unwrap();
    crane
        .set_inputs(CraneInputs {
            hoist_force: 0.8 * p.payload.mass * p.gravity,
            ..crane.inputs()
        })
        .unwrap();
    let mut out = vec![*crane.outputs()];
    for k in 0..(8.0 / dt).round() as usize {
        crane.do_step_from(k as f64 * dt, dt).unwrap();
        out.push(*crane.outputs());
    }
    out
}

#[test]
fn a_force_driven_hoist_pays_out_into_its_rope_buffer_and_comes_to_rest_on_it() {
    // 400 kg on a 100 kg drum sinking at 0.2 g m_L / (m_L + m_d) reaches the buffer's face
    // 0.8 m down at v = sqrt(2 a 0.8) = 1.57 m/s; the spring of 2e5 N/m and its damper stop
    // the rope short of the hard end, throw it back slower than it came, and it comes to rest
    // where the spring carries the net 0.2 m g.
    let (m, m_d, g, k) = (400.0, 100.0, 9.81, 2e5);
    for dt in [1e-2, 1e-3] {
        let out = into_the_rope_buffer(k, dt);
        let deepest = out.iter().map(|o| o.hoist_length).fold(f64::MIN, f64::max);
        let last = out.last().unwrap();
        let contact = out
            .iter()
            .position(|o| o.hoist_buffer_force != 0.0)
            .unwrap();
        let impact = out[..contact]
            .iter()
            .map(|o| o.hoist_rate)
            .fold(0.0, f64::max);
        let rebound = -out[contact..]
            .iter()
            .map(|o| o.hoist_rate)
            .fold(0.0, f64::min);
        let energy = |o: &CraneOutputs| o.energy_kinetic + o.energy_strain + o.energy_potential;
        let work = |o: &CraneOutputs| o.trolley_work + o.gantry_work + o.hoist_work;
        let moved = out.iter().map(|o| o.hoist_work.abs()).fold(0.0, f64::max);
        let account = out
            .iter()
            .map(|o| (work(o) - (energy(o) - energy(&out[0]) + o.energy_dissipated)).abs())
            .fold(0.0, f64::max)
            / moved;
        let rest = 0.2 * m * g / k;
        println!(
            "rope buffer at {dt} s: impact {impact:.4} m/s, rebound {rebound:.4} m/s, deepest \
             {:.4} m into it, at rest {:.5} m (0.2 m g / k = {rest:.5}), account {account:.2e}",
            deepest - 5.8,
            last.hoist_length - 5.8,
        );
        // Undamped, 1/2 k d^2 = the fall's energy + the net force's work over d.
        let a = 0.2 * m * g / (m + m_d);
        let fall = 0.5 * (m + m_d) * 2.0 * a * 0.8;
        let undamped = (0.2 * m * g + ((0.2 * m * g).powi(2) + 2.0 * k * fall).sqrt()) / k;
        assert!(deepest - 5.8 < undamped && deepest < 6.0, "{deepest}");
        // (the last sample before the contact: up to a step before the face)
        assert!(
            (impact - (2.0 * a * 0.8).sqrt()).abs() < a * dt + 1e-3,
            "{impact}"
        );
        assert!(rebound < impact, "{rebound} vs {impact}");
        assert!(!last.flag_max_length);
        assert!(
            (last.hoist_length - 5.8 - rest).abs() < 1e-3 * rest,
            "{}",
            last.hoist_length
        );
        assert!((last.hoist_buffer_force + 0.2 * m * g).abs() < 1e-3 * m * g);
        // (measured 2.5e-4 at 10 ms, 1.5e-5 at 1 ms, 1.6e-6 at 0.1 ms)
        assert!(account < 1e-3, "{dt}: {account}");
    }
}

fn refused(edit: &dyn Fn(&mut CraneParameters), name: &str) {
    let mut p = CraneParameters::default();
    edit(&mut p);
    let e = Crane::new(&p)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.contains(name), "{name}: {e:?}");
}

#[test]
fn bad_limits_and_brake_decelerations_are_errors_naming_the_variable() {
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

/// The trolley in force mode without a payload, pushed from `s0` with `push` N for `t_push`
/// and then coasting, its end buffers `stiffness` N/m over 0.1 m with damping ratio `zeta`, on
/// the default frame with its Young's modulus times `stiffer`, stepped by `steps` (cycled) for
/// `duration`: the outputs after each step with their time.
fn coasting_into_the_buffer(
    (stiffness, zeta, stiffer): (f64, f64, f64),
    (s0, push, t_push): (f64, f64, f64),
    steps: &[f64],
    duration: f64,
) -> (CraneParameters, Vec<(f64, CraneOutputs)>) {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::Force;
    p.trolley.start = s0;
    p.trolley_mass = 200.0;
    p.payload.mass = 0.0;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
    p.portal.material.youngs_modulus *= stiffer;
    p.buffers.trolley_stiffness = stiffness;
    p.buffers.trolley_stroke = 0.1;
    p.buffers.damping_ratio = zeta;
    let mut crane = Crane::new(&p).unwrap();
    let mut out = vec![(0.0, *crane.outputs())];
    for h in steps.iter().cycle() {
        let t = crane.time();
        if t >= duration - 1e-9 {
            break;
        }
        let force = if t < t_push - 1e-9 { push } else { 0.0 };
        crane
            .set_inputs(CraneInputs {
                trolley_force: force,
                ..crane.inputs()
            })
            .unwrap();
        crane.do_step_from(t, *h).unwrap();
        out.push((crane.time(), *crane.outputs()));
    }
    (p, out)
}

/// What a run into the buffer at the upper end measured.
#[derive(Debug)]
struct Impact {
    /// The speeds just before the buffer and just after leaving it \[m/s\].
    impact: f64,
    rebound: f64,
    /// The deepest compression \[m\].
    deepest: f64,
    /// The worst W - (ΔE + D) at any communication point over the energy moved: the
    /// trapezoids of |drive power| and of |buffer power| (what went into the buffer and came
    /// out of it).
    account: f64,
}

fn impact(run: &[(f64, CraneOutputs)], face: f64) -> Impact {
    let first = run.iter().position(|(_, o)| o.trolley_s > face).unwrap();
    let left = first
        + run[first..]
            .iter()
            .position(|(_, o)| o.trolley_s < face)
            .unwrap();
    let energy = |o: &CraneOutputs| o.energy_kinetic + o.energy_strain + o.energy_potential;
    let power =
        |o: &CraneOutputs| o.trolley_power.abs() + (o.trolley_buffer_force * o.trolley_v).abs();
    let e0 = energy(&run[0].1);
    let moved: f64 = run
        .windows(2)
        .map(|w| 0.5 * (w[1].0 - w[0].0) * (power(&w[0].1) + power(&w[1].1)))
        .sum();
    let worst = run
        .iter()
        .map(|(_, o)| (o.trolley_work - (energy(o) - e0 + o.energy_dissipated)).abs())
        .fold(0.0, f64::max);
    Impact {
        impact: run[first - 1].1.trolley_v,
        rebound: run[left].1.trolley_v,
        deepest: run
            .iter()
            .map(|(_, o)| o.trolley_s)
            .fold(f64::MIN, f64::max)
            - face,
        account: worst / moved,
    }
}

#[test]
fn a_buffer_impact_at_0_75_m_s_rebounds_slower_stays_in_the_stroke_and_keeps_the_account() {
    // 200 kg pushed with 150 N for 1 s reaches 0.75 m/s (a little less: the frame sways
    // back) and coasts from s = 10.5 m into the buffer at 11.9 m (k = 50 kN/m, zeta = 0.3).
    // The frame's in-plane sway (3.9 Hz) takes part of the impact, so the rebound is slower
    // than a rigid trolley's on a rigid frame (the next test): 0.46 of the impact speed.
    for steps in [
        vec![0.01],
        vec![1e-3],
        vec![1e-4],
        vec![0.1],
        vec![0.013, 0.004, 0.021, 0.0007, 0.01],
    ] {
        let (p, run) = coasting_into_the_buffer((5e4, 0.3, 1.0), (10.5, 150.0, 1.0), &steps, 4.5);
        let face = p.portal.span - 0.1;
        let m = impact(&run, face);
        println!("steps {steps:?}: {m:?}");
        assert!((m.impact - 0.75).abs() < 0.01, "{m:?}");
        assert!(m.rebound < 0.0 && -m.rebound <= m.impact, "{m:?}");
        assert!(m.deepest > 0.0 && m.deepest < 0.1, "{m:?}");
        assert!(m.account < 1e-3, "{m:?}");
        // The buffer's force is its law at every sample: spring and compression-only damper.
        let c = 2.0 * 0.3 * (5e4f64 * 200.0).sqrt();
        for (_, o) in &run {
            let depth = o.trolley_s - face;
            if depth > 0.0 {
                let law = -(5e4 * depth + c * o.trolley_v.max(0.0));
                assert!((o.trolley_buffer_force - law).abs() < 1e-9 * law.abs());
            } else {
                assert!(o.trolley_buffer_force <= 0.0);
            }
        }
    }
}

#[test]
fn on_a_stiff_frame_the_rebound_is_a_rigid_trolleys_on_the_buffer_law() {
    // The frame 1000 times stiffer, so that it takes no part: a mass m on the spring k with
    // the damper acting only while compressed leaves at e = exp(-zeta / sqrt(1 - zeta^2)
    // atan(sqrt(1 - zeta^2) / zeta)) of its impact speed (0.6715 at zeta = 0.3, 1 undamped)
    // after compressing to e v / omega, omega = sqrt(k / m).
    let (k, m) = (5e4, 200.0f64);
    let omega = (k / m).sqrt();
    for (zeta, tolerance) in [(0.3, 0.02), (0.0, 5e-3)] {
        let root = (1.0f64 - zeta * zeta).sqrt();
        let e = if zeta > 0.0 {
            (-zeta / root * (root / zeta).atan()).exp()
        } else {
            1.0
        };
        for steps in [vec![0.01], vec![1e-3]] {
            let (p, run) =
                coasting_into_the_buffer((k, zeta, 1e3), (10.5, 150.0, 1.0), &steps, 3.0);
            let r = impact(&run, p.portal.span - 0.1);
            println!(
                "zeta {zeta} steps {steps:?}: {r:?}, e {:.4} (rigid {e:.4})",
                -r.rebound / r.impact
            );
            assert!(
                (-r.rebound / r.impact - e).abs() < tolerance,
                "{r:?} vs {e}"
            );
            let deepest = e * r.impact / omega;
            assert!(
                (r.deepest - deepest).abs() < tolerance * deepest,
                "{r:?} vs {deepest}"
            );
            assert!(r.account < 1e-4, "{r:?}");
        }
    }
}

/// The run of issue 23 (200 kg trolley, 400 kg payload, 300 sin(0.6 t) + 80 sin(2.3 t) N
/// from s = 6 m, 20 s at the master's 10 ms), with buffers of 200 kN/m over 0.15 m at the
/// internal step `dt`: the steps spent in a buffer, the deepest compression and the worst
/// account residual over the energy moved (drive and buffer powers).
fn pushed_about_the_beam(dt: f64) -> (usize, f64, f64) {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::Force;
    p.trolley.start = 6.0;
    p.trolley_mass = 200.0;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
    p.buffers.trolley_stiffness = 2e5;
    p.buffers.trolley_stroke = 0.15;
    p.solver.dt = dt;
    let mut crane = Crane::new(&p).unwrap();
    let energy = |o: &CraneOutputs| o.energy_kinetic + o.energy_strain + o.energy_potential;
    let power =
        |o: &CraneOutputs| o.trolley_power.abs() + (o.trolley_buffer_force * o.trolley_v).abs();
    let e0 = energy(crane.outputs());
    let mut before = power(crane.outputs());
    let (mut worst, mut moved, mut in_buffer, mut deepest) = (0.0f64, 0.0f64, 0, 0.0f64);
    for k in 0..2000 {
        let t = k as f64 * 0.01;
        let force = 300.0 * (0.6 * t).sin() + 80.0 * (2.3 * t).sin();
        crane
            .set_inputs(CraneInputs {
                trolley_force: force,
                ..crane.inputs()
            })
            .unwrap();
        crane.do_step_from(t, 0.01).unwrap();
        let o = crane.outputs();
        moved += 0.5 * 0.01 * (before + power(o));
        before = power(o);
        worst = worst.max((o.trolley_work - (energy(o) - e0 + o.energy_dissipated)).abs());
        in_buffer += usize::from(o.trolley_buffer_force != 0.0);
        deepest = deepest
            .max(o.trolley_s - (p.portal.span - 0.15))
            .max(0.15 - o.trolley_s);
        assert!(
            o.trolley_s > 0.0 && o.trolley_s < p.portal.span,
            "{t}: {}",
            o.trolley_s
        );
    }
    (in_buffer, deepest, worst / moved)
}

#[test]
fn a_force_driven_trolley_pushed_about_the_beam_keeps_its_account_through_the_buffers() {
    // It reaches the end at about 1.6 m/s, twice, and comes back; without buffers the rigid
    // end stop took the trolley's energy out of the account. Measured: 1.1e-3 of the energy
    // moved at 10 ms (the swinging payload and the frame's sway through the impacts, second
    // order in the step), 2e-5 at 1 ms.
    let (in_buffer, deepest, account) = pushed_about_the_beam(0.01);
    println!("10 ms: {in_buffer} steps in a buffer, deepest {deepest:.4} m, account {account:.2e}");
    assert!(in_buffer > 10 && deepest < 0.15);
    assert!(account < 1.5e-3, "{account}");
    let (_, _, fine) = pushed_about_the_beam(1e-3);
    println!("1 ms: account {fine:.2e}");
    assert!(fine < 1e-4, "{fine}");
}

#[test]
fn a_profile_into_the_buffer_moves_as_before_and_its_drive_pushes_against_the_buffer() {
    // The default trapezoid ends at s = 12 m, the last 0.1 m in the buffer: the motion is the
    // profile's, so the structure is as without buffers, and the drive force differs by the
    // buffer's push exactly; the energy account takes the spring and the damper.
    let without = CraneParameters::default();
    let mut with = without;
    with.buffers.trolley_stiffness = 1e4;
    let run = |p: &CraneParameters| common::model_run(p, 0.01, 1200, |_| CraneInputs::default());
    let (a, b) = (run(&without), run(&with));
    let mut touched = 0;
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.midspan_z.to_bits(), y.midspan_z.to_bits());
        assert_eq!(x.trolley_s.to_bits(), y.trolley_s.to_bits());
        let difference = y.drive_trolley_force - x.drive_trolley_force;
        assert!(
            (difference + y.trolley_buffer_force).abs() < 1e-9,
            "{difference}"
        );
        touched += usize::from(y.trolley_buffer_force != 0.0);
    }
    assert!(touched > 10);
    let o = b.last().unwrap();
    assert!((o.energy_strain - x_strain(a.last().unwrap()) - 0.5 * 1e4 * 0.01).abs() < 1e-6);
    let energy = |o: &CraneOutputs| o.energy_kinetic + o.energy_strain + o.energy_potential;
    let w = |o: &CraneOutputs| o.trolley_work + o.gantry_work + o.hoist_work;
    let residual = |r: &[CraneOutputs]| {
        let last = r.last().unwrap();
        (w(last) - (energy(last) - energy(&r[0]) + last.energy_dissipated)).abs()
    };
    assert!(
        residual(&b) < residual(&a) + 1e-3 * 0.5 * 1e4 * 0.01,
        "{} {}",
        residual(&b),
        residual(&a)
    );
}

fn x_strain(o: &CraneOutputs) -> f64 {
    o.energy_strain
}

/// The whole crane in gantry force mode (no payload, about 0.8 t) pushed with 300 N for 4 s
/// and coasting at 1.55 m/s into a buffer of 200 kN/m over 0.2 m at gantry.yMax = 5 m, at
/// the internal step `dt`: (impact and rebound speeds, the farthest position, the worst
/// account residual over the energy moved).
fn gantry_into_its_buffer(dt: f64) -> (f64, f64, f64, f64) {
    let mut p = CraneParameters::default();
    p.gantry.mode = MotionMode::Force;
    p.trolley.mode = MotionMode::None;
    p.trolley.start = 6.0;
    p.payload.mass = 0.0;
    p.hoist.rate0 = 0.0;
    p.gantry_rails = [-5.0, 5.0];
    p.gantry.end = 0.0;
    p.buffers.gantry_stiffness = 2e5;
    p.buffers.gantry_stroke = 0.2;
    p.solver.dt = dt;
    let mut crane = Crane::new(&p).unwrap();
    let energy = |o: &CraneOutputs| o.energy_kinetic + o.energy_strain + o.energy_potential;
    let power =
        |o: &CraneOutputs| o.gantry_power.abs() + (o.gantry_buffer_force * o.gantry_v).abs();
    let e0 = energy(crane.outputs());
    let mut before = power(crane.outputs());
    let (mut worst, mut moved, mut top, mut speeds) = (0.0f64, 0.0f64, f64::MIN, Vec::new());
    for k in 0..1200 {
        let t = k as f64 * 0.01;
        let force = if t < 4.0 - 1e-9 { 300.0 } else { 0.0 };
        crane
            .set_inputs(CraneInputs {
                gantry_force: force,
                ..crane.inputs()
            })
            .unwrap();
        crane.do_step_from(t, 0.01).unwrap();
        let o = crane.outputs();
        moved += 0.5 * 0.01 * (before + power(o));
        before = power(o);
        worst = worst.max((o.gantry_work - (energy(o) - e0 + o.energy_dissipated)).abs());
        top = top.max(o.gantry_y);
        speeds.push((o.gantry_y, o.gantry_v));
    }
    let face = 4.8;
    let first = speeds
        .iter()
        .position(|s| s.0 > face)
        .expect("reaches the buffer");
    let left = first
        + speeds[first..]
            .iter()
            .position(|s| s.0 < face)
            .expect("rebounds");
    (speeds[first - 1].1, speeds[left].1, top, worst / moved)
}

#[test]
fn a_force_driven_gantry_runs_into_its_rail_end_buffer_and_back() {
    // The buffer stops the portal's base while its top sways on (0.96 Hz out of plane): the
    // crane leaves slower than it came, within the stroke. The base's short-term mass is a
    // small part of the crane's, so the damper (sized on the whole crane) makes a transient
    // the 10 ms step does not resolve: the account is off by 1.6e-2 of the energy moved at
    // solver.dt = 10 ms (undamped 5.8e-3, second order in the step from there), 1.9e-4 at
    // 1 ms. What stays as the step shrinks (0.14 J of about 900 J at 0.25 ms) is the
    // damper's force jump at contact, c v = 12 kN on the base, which the restart at a jump
    // gives only to the modes the step resolves. Gantry buffer impacts want solver.dt <= 1 ms
    // (docs/operating-events.md).
    for (dt, bound) in [(0.01, 2e-2), (1e-3, 3e-4)] {
        let (v_in, v_out, top, account) = gantry_into_its_buffer(dt);
        println!(
            "gantry at {dt} s: {v_in:.4} -> {v_out:.4} m/s, top {top:.4} m, account {account:.2e}"
        );
        assert!(v_in > 1.5 && v_out < 0.0 && -v_out < v_in);
        assert!(top < 5.0 && top > 4.8);
        assert!(account < bound, "{account}");
    }
}

#[test]
fn bad_buffers_and_rail_ends_are_errors_naming_the_variable() {
    refused(
        &|p| {
            p.buffers.trolley_stiffness = 1e5;
            p.buffers.trolley_stroke = 0.0;
        },
        "buffer.trolleyStroke",
    );
    refused(
        &|p| {
            p.buffers.gantry_stiffness = 1e5;
            p.buffers.gantry_stroke = f64::NAN;
        },
        "buffer.gantryStroke",
    );
    refused(
        &|p| p.buffers.trolley_stiffness = -1.0,
        "buffer.trolleyStiffness",
    );
    refused(&|p| p.buffers.damping_ratio = -0.1, "buffer.dampingRatio");
    refused(
        &|p| {
            p.buffers.hoist_stiffness = 1e5;
            p.buffers.hoist_stroke = 0.0;
        },
        "buffer.hoistStroke",
    );
    refused(
        &|p| p.buffers.hoist_stiffness = -1.0,
        "buffer.hoistStiffness",
    );
    refused(&|p| p.gantry_rails = [5.0, 5.0], "gantry.yMax");
    refused(&|p| p.gantry_rails = [0.0, 5.0], "gantry.y1");
    // No spring, no buffer: a stroke of 0 is fine then.
    let mut p = CraneParameters::default();
    p.buffers.trolley_stroke = 0.0;
    assert!(Crane::new(&p).is_ok());
}

#[test]
fn a_state_saved_mid_impact_replays_bit_for_bit() {
    let (p, run) = coasting_into_the_buffer((5e4, 0.3, 1.0), (10.5, 150.0, 1.0), &[0.01], 2.4);
    let (t_mid, mid) = run.last().unwrap();
    assert!(mid.trolley_buffer_force != 0.0, "in contact at {t_mid}");
    let mut crane = Crane::new(&p).unwrap();
    for (k, _) in run.iter().enumerate().skip(1) {
        let k = k - 1;
        let force = if (k as f64) * 0.01 < 1.0 - 1e-9 {
            150.0
        } else {
            0.0
        };
        crane
            .set_inputs(CraneInputs {
                trolley_force: force,
                ..crane.inputs()
            })
            .unwrap();
        crane.do_step_from(k as f64 * 0.01, 0.01).unwrap();
    }
    replays_from_its_bytes(&mut crane, 100);
}

#[test]
fn en_13001_2s_buffer_case_stops_the_trolley_and_leaves_the_payload_swinging() {
    // The trolley (10 kg and its drive's 14.1 kg) with 400 kg on 5 m of cable at 0.7 x 2 m/s
    // into a 20 kN/m buffer: the buffer stops it in about 0.1 s, far shorter than the
    // pendulum's 4.5 s, so the payload swings on as from a support stopped at once, to
    // v / sqrt(g r) = 0.20 rad. The peak buffer force lies between the spring's at the
    // deepest compression and that plus the damper's at the impact speed.
    use buffer_case::*;
    for dt in [H, 1e-3] {
        let r = run(dt);
        r.print();
        assert!((r.impact_speed - V_IMPACT).abs() < 0.05, "{r:?}");
        assert!(
            r.rebound_speed > 0.0 && r.rebound_speed < r.impact_speed,
            "{r:?}"
        );
        assert!(r.deepest > 0.0 && r.deepest < STROKE, "{r:?}");
        let p = parameters(dt);
        let c = 2.0 * DAMPING_RATIO * (STIFFNESS * (p.trolley_mass + p.trolley_drive_mass)).sqrt();
        let spring = STIFFNESS * r.deepest;
        assert!(r.peak_buffer_force >= spring * (1.0 - 1e-9), "{r:?}");
        assert!(r.peak_buffer_force <= spring + c * r.impact_speed, "{r:?}");
        let swing = r.impact_speed / (p.gravity * p.hoist.length0).sqrt();
        assert!(
            (r.max_swing_after - swing).abs() < 0.05 * swing,
            "{r:?} vs {swing}"
        );
        assert!(r.account < 1e-3, "{r:?}");
    }
}

/// The crane at rest (trolley at mid-span, gantry still, 400 kg on 5 m) with a load of
/// `area` m^2 (C_d 1.2), the wind at `wind(t)` (speed, direction), an initial swing `theta0`:
/// the outputs after each 10 ms step.
fn in_the_wind(
    area: f64,
    theta0: f64,
    duration: f64,
    wind: impl Fn(f64) -> (f64, f64),
) -> (CraneParameters, Vec<CraneOutputs>) {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::None;
    p.trolley.start = 6.0;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
    p.wind.payload_area = area;
    p.payload.initial_angle = [theta0, 0.0];
    (p, blown(&p, duration, &wind))
}

/// The crane `p` stepped at 10 ms for `duration` with the wind at `wind(t)` (speed,
/// direction): the outputs at t = 0 and after each step.
fn blown(
    p: &CraneParameters,
    duration: f64,
    wind: &dyn Fn(f64) -> (f64, f64),
) -> Vec<CraneOutputs> {
    blown_at(p, duration, wind, 0.01)
}

/// [`blown`] at communication steps of `h`.
fn blown_at(
    p: &CraneParameters,
    duration: f64,
    wind: &dyn Fn(f64) -> (f64, f64),
    h: f64,
) -> Vec<CraneOutputs> {
    let mut crane = Crane::new(p).unwrap();
    let mut out = vec![*crane.outputs()];
    for k in 0..(duration / h).round() as usize {
        let t = k as f64 * h;
        let (speed, direction) = wind(t);
        crane
            .set_inputs(CraneInputs {
                wind_speed: speed,
                wind_direction: direction,
                ..crane.inputs()
            })
            .unwrap();
        crane.do_step_from(t, h).unwrap();
        out.push(*crane.outputs());
    }
    out
}

/// The worst W_drives + W_wind - (dE + D) over a run, as a share of the work moved by the
/// drives and the wind (trapezoids of their |power|, here from the work's increments).
fn wind_account(run: &[CraneOutputs]) -> f64 {
    let energy = |o: &CraneOutputs| o.energy_kinetic + o.energy_strain + o.energy_potential;
    let work = |o: &CraneOutputs| o.trolley_work + o.gantry_work + o.hoist_work + o.wind_work;
    let e0 = energy(&run[0]);
    let moved: f64 = run
        .windows(2)
        .map(|w| {
            (w[1].wind_work - w[0].wind_work).abs()
                + (work(&w[1]) - w[1].wind_work - work(&w[0]) + w[0].wind_work).abs()
        })
        .sum();
    let worst = run
        .iter()
        .map(|o| (work(o) - (energy(o) - e0 + o.energy_dissipated)).abs())
        .fold(0.0, f64::max);
    worst / moved
}

#[test]
fn a_steady_wind_holds_the_load_at_atan_of_drag_over_weight() {
    // 10 m/s on 4 m^2 at C_d 1.2: F = 0.5 1.225 1.2 4 10^2 = 294 N on 3924 N, the load at
    // rest at atan(F / m g) = 0.0748 rad downwind. The wind rises over 60 s (slow against
    // the 4.5 s swing) and holds 30 s; the mean over the last 30 s, in three directions.
    let force: f64 = 0.5 * 1.225 * 1.2 * 4.0 * 100.0;
    let expected = (force / (400.0 * 9.81)).atan();
    for direction in [0.0, std::f64::consts::FRAC_PI_2, 2.5] {
        let ramp = move |t: f64| (10.0 * (t / 60.0).min(1.0), direction);
        let (_, run) = in_the_wind(4.0, 0.0, 90.0, ramp);
        let tail = &run[6000..];
        let mean =
            |f: &dyn Fn(&CraneOutputs) -> f64| tail.iter().map(f).sum::<f64>() / tail.len() as f64;
        let (x, y) = (mean(&|o| o.payload_theta_x), mean(&|o| o.payload_theta_y));
        let angle = x.hypot(y);
        let towards = y.atan2(x);
        println!(
            "direction {direction}: {angle:.5} rad towards {towards:.4} (expected {expected:.5})"
        );
        assert!(
            (angle - expected).abs() < 3e-3 * expected,
            "{angle} vs {expected}"
        );
        let off = (towards - direction + std::f64::consts::PI)
            .rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
        assert!(off.abs() < 1e-3, "{towards} vs {direction}");
        // The crane carries the drag to the ground: the base reactions' horizontal sum.
        let rx = mean(&|o| o.base_rx);
        let ry = mean(&|o| o.base_ry);
        assert!((rx.hypot(ry) - force).abs() < 5e-3 * force, "{rx} {ry}");
        assert!(wind_account(&run) < 1e-4, "{}", wind_account(&run));
    }
}

#[test]
fn the_steady_wind_is_the_same_at_1_ms_and_at_communication_steps_of_100_ms() {
    // The steady wind's case across the beam at solver and communication steps of 1 ms, and
    // at the default solver step under communication steps of 100 ms: the same mean swing
    // (to 3e-3 of it) and the account.
    let force: f64 = 0.5 * 1.225 * 1.2 * 4.0 * 100.0;
    let expected = (force / (400.0 * 9.81)).atan();
    let ramp = |t: f64| (10.0 * (t / 60.0).min(1.0), std::f64::consts::FRAC_PI_2);
    for (dt, h) in [(1e-3, 1e-3), (0.01, 0.1)] {
        let (mut p, _) = in_the_wind(4.0, 0.0, 0.0, |_| (0.0, 0.0));
        p.solver.dt = dt;
        let run = blown_at(&p, 90.0, &ramp, h);
        let tail = &run[(60.0 / h).round() as usize..];
        let angle = tail.iter().map(|o| o.payload_theta_y).sum::<f64>() / tail.len() as f64;
        let account = wind_account(&run);
        println!("solver {dt} s, steps {h} s: {angle:.5} rad (expected {expected:.5}), account {account:.2e}");
        assert!((angle - expected).abs() < 3e-3 * expected, "{h}: {angle}");
        assert!(account < 1e-4, "{h}: {account}");
    }
}

#[test]
fn in_still_air_the_drag_damps_the_swing_as_quadratic_damping_does() {
    // theta'' + omega^2 theta + c |theta'| theta' = 0 with c = rho C_d A r / (2 m): the
    // amplitude falls as A0 / (1 + 4 c omega A0 t / (3 pi)) (first harmonic balance).
    let (r, m, area) = (5.0, 400.0, 4.0);
    let c = 1.225 * 1.2 * area * r / (2.0 * m);
    let omega = (9.81f64 / r).sqrt();
    let a0 = 0.1;
    let (_, run) = in_the_wind(area, a0, 80.0, |_| (0.0, 0.0));
    let (_, free) = in_the_wind(0.0, a0, 80.0, |_| (0.0, 0.0));
    let amplitude = |run: &[CraneOutputs], t: f64| {
        let k = (t / 0.01) as usize;
        run[k - 250..k + 250]
            .iter()
            .map(|o| o.payload_theta_x.abs())
            .fold(0.0, f64::max)
    };
    for t in [20.0, 40.0, 75.0] {
        let expected = a0 / (1.0 + 4.0 * c * omega * a0 * t / (3.0 * std::f64::consts::PI));
        let got = amplitude(&run, t);
        println!(
            "t = {t}: {got:.5} rad, quadratic damping {expected:.5}, without drag {:.5}",
            amplitude(&free, t)
        );
        assert!(
            (got - expected).abs() < 0.02 * expected,
            "{got} vs {expected}"
        );
        assert!(amplitude(&free, t) > 0.99 * a0);
    }
    assert!(wind_account(&run) < 1e-4, "{}", wind_account(&run));
}

#[test]
fn a_gusty_wind_on_a_moving_crane_keeps_the_energy_account() {
    // The default move with 10 +- 4 m/s of wind turning slowly: drive and wind work against
    // the energy change and the dissipation at every communication point.
    let mut p = CraneParameters::default();
    p.wind.payload_area = 4.0;
    let mut crane = Crane::new(&p).unwrap();
    let mut run = vec![*crane.outputs()];
    for k in 0..3000 {
        let t = k as f64 * 0.01;
        crane
            .set_inputs(CraneInputs {
                wind_speed: 10.0 + 4.0 * (1.3 * t).sin(),
                wind_direction: 0.02 * t,
                ..crane.inputs()
            })
            .unwrap();
        crane.do_step_from(t, 0.01).unwrap();
        run.push(*crane.outputs());
    }
    let account = wind_account(&run);
    println!(
        "gusty wind: account {account:.2e}, wind work {:.1} J",
        run.last().unwrap().wind_work
    );
    assert!(account < 1e-4, "{account}");
    // A state saved in the wind replays bit for bit.
    replays_from_its_bytes(&mut crane, 50);
}

#[test]
fn bad_wind_values_are_errors_naming_the_variable() {
    refused(&|p| p.wind.payload_area = -1.0, "wind.payloadArea");
    refused(&|p| p.wind.air_density = f64::NAN, "wind.airDensity");
    let mut crane = Crane::new(&CraneParameters::default()).unwrap();
    for (speed, direction, name) in [
        (f64::NAN, 0.0, "wind.speed"),
        (1.0, f64::INFINITY, "wind.direction"),
    ] {
        let e = crane
            .set_inputs(CraneInputs {
                wind_speed: speed,
                wind_direction: direction,
                ..crane.inputs()
            })
            .unwrap_err()
            .to_string();
        assert!(e.contains(name), "{e}");
    }
    crane.do_step(0.01).unwrap();
}

/// The trolley at rest at mid-span with `load` kg on a 50 kg hook on 5 m of cable, the load
/// attached while `attached(t)`: the outputs after each 1 ms step over `duration` (the
/// girder's vertical modes resolved) and the crane. The Rayleigh damping is fitted to 3 % at
/// 3 and 10 Hz, the band of the girder's vertical mode with the load and without it (fitted
/// to the lowest two modes, the default, the 0.96 Hz sways, it would damp the girder's mode by
/// about 15 %).
fn hook_and_load(
    load: f64,
    attached: impl Fn(f64) -> bool,
    duration: f64,
) -> (Crane, Vec<CraneOutputs>) {
    hook_and_load_stepped(load, attached, duration, |_| 1e-3)
}

/// [`hook_and_load`] at communication steps `steps(k)` (the solver's step 1 ms).
fn hook_and_load_stepped(
    load: f64,
    attached: impl Fn(f64) -> bool,
    duration: f64,
    steps: impl Fn(usize) -> f64,
) -> (Crane, Vec<CraneOutputs>) {
    let mut p = CraneParameters::default();
    p.damping.by_frequency = true;
    p.damping.frequencies = [3.0, 10.0];
    p.trolley.mode = MotionMode::None;
    p.trolley.start = 6.0;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
    p.payload.mass = load;
    p.hook_mass = 50.0;
    p.solver.dt = 1e-3;
    let mut crane = Crane::new(&p).unwrap();
    let start = CraneInputs {
        payload_attached: attached(0.0),
        ..crane.inputs()
    };
    // What hangs at the start is chosen by the first inputs.
    crane.set_inputs(start).unwrap();
    let mut out = vec![*crane.outputs()];
    let mut k = 0;
    while crane.time() < duration - 1e-9 {
        let t = crane.time();
        crane
            .set_inputs(CraneInputs {
                payload_attached: attached(t),
                ..crane.inputs()
            })
            .unwrap();
        crane.do_step_from(t, steps(k).min(duration - t)).unwrap();
        out.push(*crane.outputs());
        k += 1;
    }
    (crane, out)
}

/// The static mid-span deflection with `load` kg on the 50 kg hook.
fn static_midspan(load: f64) -> f64 {
    hook_and_load(load, |_| true, 0.0).1[0].midspan_z
}

/// The worst W + W_wind - (dE + D + released) over a run, against `scale` J.
fn load_account(run: &[CraneOutputs], scale: f64) -> f64 {
    let energy = |o: &CraneOutputs| o.energy_kinetic + o.energy_strain + o.energy_potential;
    let e0 = energy(&run[0]);
    run.iter()
        .map(|o| {
            let work = o.trolley_work + o.gantry_work + o.hoist_work + o.wind_work;
            (work - (energy(o) - e0 + o.energy_dissipated + o.energy_released)).abs()
        })
        .fold(0.0, f64::max)
        / scale
}

#[test]
fn a_sudden_release_leaves_the_hook_and_the_girder_springs_past_its_unloaded_position() {
    // 1000 kg hanging at mid-span from a 50 kg hook, released at 0.5 s (EN 13001-2's
    // hoist-load release, phi_3): the tension falls to the hook's weight and the girder,
    // relieved of the load, overshoots its unloaded position by nearly the static deflection
    // (1 - pi zeta = 0.91 of it at zeta = 3 %; the issue asks 0.8).
    let (loaded, unloaded) = (static_midspan(1000.0), static_midspan(0.0));
    let deflection = unloaded - loaded;
    let (_, run) = hook_and_load(1000.0, |t| t < 0.5 - 1e-9, 3.0);
    let after = &run[501..];
    let highest = after.iter().map(|o| o.midspan_z).fold(f64::MIN, f64::max);
    let overshoot = (highest - unloaded) / deflection;
    let hook_weight = 50.0 * 9.81;
    let mean_tension =
        after[1000..].iter().map(|o| o.cable_tension).sum::<f64>() / (after.len() - 1000) as f64;
    let account = load_account(&run, 0.5 * 1050.0 * 9.81 * deflection);
    println!(
        "static deflection {deflection:.4e} m, overshoot {overshoot:.3} of it, tension {mean_tension:.1} N \
         (hook {hook_weight:.1} N), released {:.1} J, account {account:.2e}",
        run.last().unwrap().energy_released
    );
    assert!(deflection > 0.0);
    assert!((0.8..=1.0).contains(&overshoot), "{overshoot}");
    assert!(
        (mean_tension - hook_weight).abs() < 0.02 * hook_weight,
        "{mean_tension}"
    );
    assert!((run[400].cable_tension - 1050.0 * 9.81).abs() < 1e-3 * 1050.0 * 9.81);
    // Against the frame's strain energy under the load: 1.4e-3 at 1 ms, 4.0e-4 at 0.5 ms
    // (the release is a step load of 9.8 kN on the girder; the error falls with the step).
    assert!(account < 2e-3, "{account}");
}

#[test]
fn the_release_is_the_same_at_communication_steps_of_10_ms_100_ms_and_uneven() {
    // The release of the 1000 kg at the first communication point at or after 0.5 s: the
    // tension falls to the hook's weight and the account holds whatever the master's step.
    let hook_weight = 50.0 * 9.81;
    let (loaded, unloaded) = (static_midspan(1000.0), static_midspan(0.0));
    let scale = 0.5 * 1050.0 * 9.81 * (unloaded - loaded);
    let uneven = |k: usize| [0.013, 0.0021, 0.047, 0.0004, 0.031][k % 5];
    let cases: [(&str, &dyn Fn(usize) -> f64); 3] = [
        ("10 ms", &|_| 0.01),
        ("100 ms", &|_| 0.1),
        ("uneven", &uneven),
    ];
    for (name, steps) in cases {
        let (_, run) = hook_and_load_stepped(1000.0, |t| t < 0.5 - 1e-9, 3.0, steps);
        let tail = &run[run.len() * 2 / 3..];
        let tension = tail.iter().map(|o| o.cable_tension).sum::<f64>() / tail.len() as f64;
        let account = load_account(&run, scale);
        println!("release at {name}: tension {tension:.1} N (hook {hook_weight:.1}), account {account:.2e}");
        assert!(
            (tension - hook_weight).abs() < 0.02 * hook_weight,
            "{name}: {tension}"
        );
        assert!(account < 2e-3, "{name}: {account}");
    }
}

#[test]
fn picking_up_a_load_at_rest_deflects_the_girder_to_twice_its_static_deflection() {
    // The hook alone from the first step, then at 1 s it takes 1000 kg at rest: a load applied
    // at once, so the girder swings down to about twice the static deflection (the dynamic
    // factor 2, less the damping) and settles at it; the account books the load's potential
    // energy coming in.
    let (loaded, unloaded) = (static_midspan(1000.0), static_midspan(0.0));
    let deflection = unloaded - loaded;
    let (mut crane, run) = hook_and_load(1000.0, |t| t >= 1.0 - 1e-9, 8.0);
    let after = &run[1001..];
    let lowest = after.iter().map(|o| o.midspan_z).fold(f64::MAX, f64::min);
    let factor = (unloaded - lowest) / deflection;
    let tail = &after[4000..];
    let mean_z = tail.iter().map(|o| o.midspan_z).sum::<f64>() / tail.len() as f64;
    let account = load_account(&run, 0.5 * 1050.0 * 9.81 * deflection);
    println!("dynamic factor {factor:.3}, settles at {:.4} of the loaded deflection, account {account:.2e}", (unloaded - mean_z) / deflection);
    assert!(factor > 1.8 && factor <= 2.0, "{factor}");
    assert!(((unloaded - mean_z) / deflection - 1.0).abs() < 0.02);
    // (a step load, measured 1.6e-4 at 1 ms: the hook alone from the start is at rest)
    assert!(account < 2e-3, "{account}");
    // A state saved with the load just caught replays bit for bit.
    replays_from_its_bytes(&mut crane, 50);
}

#[test]
fn the_first_inputs_choose_what_hangs_at_the_start_each_at_rest() {
    // payload.attached false before the first step: the hook alone, in its own static
    // equilibrium (not a load released at t = 0, which would set the girder swinging).
    let (loaded, unloaded) = (static_midspan(1000.0), static_midspan(0.0));
    let (_, run) = hook_and_load(1000.0, |_| false, 1.0);
    let moved = run
        .iter()
        .map(|o| (o.midspan_z - unloaded).abs())
        .fold(0.0, f64::max);
    println!("hook alone from the start: mid-span within {moved:.2e} m of its rest, the load deflects it {:.2e} m", unloaded - loaded);
    assert!(moved < 1e-9 * (unloaded - loaded).abs(), "{moved}");
    assert_eq!(run.last().unwrap().energy_released, 0.0);
    assert!((run.last().unwrap().cable_tension - 50.0 * 9.81).abs() < 1e-9 * 490.5);
}

#[test]
fn releasing_without_a_hook_is_refused_naming_it_and_the_crane_goes_on() {
    let mut crane = Crane::new(&CraneParameters::default()).unwrap();
    let e = crane
        .set_inputs(CraneInputs {
            payload_attached: false,
            ..crane.inputs()
        })
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("payload.attached") && e.contains("hook.mass"),
        "{e}"
    );
    assert!(crane.inputs().payload_attached);
    crane.do_step(0.01).unwrap();
    refused(&|p| p.hook_mass = -1.0, "hook.mass");
}

#[test]
fn through_the_fmu_a_refused_release_fails_the_step_naming_it_and_the_instance_goes_on() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("release");
    inst.initialize();
    run(&inst, 0.0, H, 10);
    assert_eq!(inst.set_boolean(&[vr("payload.attached")], &[0]), OK);
    assert_eq!(inst.do_step(0.1, H), ERROR);
    let log = inst.log.take();
    assert!(
        log.iter()
            .any(|m| m.text.contains("payload.attached") && m.text.contains("hook.mass")),
        "{log:?}"
    );
    // Still at 0.1 s, and it goes on once the input is true again.
    assert_eq!(inst.set_boolean(&[vr("payload.attached")], &[1]), OK);
    run(&inst, 0.1, H, 10);
    let (_, t) = inst.get_real(&[vr("cable.tension")]);
    assert!(
        (t[0] - 400.0 * 9.81).abs() < 0.05 * 400.0 * 9.81,
        "{}",
        t[0]
    );
}

/// The default crane at rest (the trolley at mid-span, 400 kg on 5 m, no load area) with the
/// frame's members 0.2 m wide in the wind (C_d 2), `wind(t)`, the gantry in `gantry` mode:
/// the outputs after each 10 ms step.
fn frame_in_the_wind(
    gantry: MotionMode,
    duration: f64,
    wind: impl Fn(f64) -> (f64, f64),
) -> (CraneParameters, Vec<CraneOutputs>) {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::None;
    p.trolley.start = 6.0;
    p.gantry.mode = gantry;
    p.hoist.rate0 = 0.0;
    p.wind.member_width = 0.2;
    (p, blown(&p, duration, &wind))
}

#[test]
fn a_steady_wind_on_the_frame_is_carried_to_the_base_by_its_members_normal_to_it() {
    // 10 m/s on members 0.2 m wide at C_d 2: 0.5 1.225 2 0.2 100 = 24.5 N per metre of member
    // normal to the wind. Along Y the top beam (12 m) and both columns (2 x 6 m) are normal to
    // it: 588 N; along X only the columns: 294 N (the flow along the beam's axis exerts no
    // drag). The wind rises over 20 s and holds 20 s: the base reactions' mean over the last
    // 10 s carry it, and the frame leans downwind.
    let per_metre: f64 = 0.5 * 1.225 * 2.0 * 0.2 * 100.0;
    for (direction, length) in [(std::f64::consts::FRAC_PI_2, 24.0), (0.0, 12.0)] {
        let (_, run) = frame_in_the_wind(MotionMode::None, 40.0, |t| {
            (10.0 * (t / 20.0).min(1.0), direction)
        });
        let tail = &run[3000..];
        let mean =
            |f: &dyn Fn(&CraneOutputs) -> f64| tail.iter().map(f).sum::<f64>() / tail.len() as f64;
        let (rx, ry) = (mean(&|o| o.base_rx), mean(&|o| o.base_ry));
        let expected = per_metre * length;
        println!("towards {direction}: base ({rx:.2}, {ry:.2}) N against {expected:.1} N; midspan ({:.3e}, {:.3e}) m", mean(&|o| o.midspan_x), mean(&|o| o.midspan_y));
        assert!(
            (rx.hypot(ry) - expected).abs() < 5e-3 * expected,
            "{rx} {ry} vs {expected}"
        );
        let lean = if direction == 0.0 {
            mean(&|o| o.midspan_x)
        } else {
            mean(&|o| o.midspan_y)
        };
        assert!(lean > 0.0, "{lean}");
        assert!(wind_account(&run) < 1e-4, "{}", wind_account(&run));
    }
}

#[test]
fn a_side_wind_pushes_a_free_gantry_along_its_rails() {
    // The gantry in force mode with no drive force, a 10 m/s side wind on the members:
    // F = F0 (1 - v / 10)^2 with F0 = 588 N as the crane picks up speed v, so
    // v(t) = 10 (1 - 1 / (1 + F0 t / (10 M))); F0 / M from the same crane pushed by a constant
    // 588 N drive force instead (v = F0 t / M). The frame's sway, which the drag at the
    // members' height rocks, keeps them 3 % apart at most.
    // (The base's speed swings about the crane's mean with the 0.96 Hz out-of-plane sway the
    // load at height starts: both are averaged over two sway periods before 10 s.)
    let (p, windy) = frame_in_the_wind(MotionMode::Force, 10.0, |_| {
        (10.0, std::f64::consts::FRAC_PI_2)
    });
    let mut pushed = p;
    pushed.wind.member_width = 0.0;
    let driven = common::model_run(&pushed, 0.01, 1000, |_| CraneInputs {
        gantry_force: 588.0,
        ..CraneInputs::default()
    });
    let window = 792..=1000; // 7.92 .. 10 s, two periods of 1.04 s
    let mean = |r: &[CraneOutputs]| {
        r[window.clone()].iter().map(|o| o.gantry_v).sum::<f64>() / window.clone().count() as f64
    };
    let (v_wind, v_drive) = (mean(&windy), mean(&driven));
    // The pushed crane's mean speed at the window's middle, 8.96 s, is F0 t / M.
    let expected = 10.0 * (1.0 - 1.0 / (1.0 + v_drive / 10.0));
    let account = wind_account(&windy);
    println!("mean speed 7.9..10 s: {v_wind:.4} m/s in the wind, {expected:.4} predicted, {v_drive:.4} pushed; account {account:.2e}");
    assert!(
        (v_wind - expected).abs() < 0.03 * expected,
        "{v_wind} vs {expected}"
    );
    // The drag is held over each step while the crane speeds up (the force falls by half
    // over the 10 s): first order in the step (3.6e-4 at 10 ms over the first 2 s, 3.5e-5 at
    // 1 ms).
    assert!(account < 5e-4, "{account}");
}
