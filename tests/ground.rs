//! Setting a load down and lifting it off again (docs/operating-events.md "Ground and
//! set-down"): the ground carries the load, the cable the hook alone, the slings slack; the
//! lift-off hangs the load on the hook again without a jump of the tension; the energy account
//! through both; at communication steps from 0.1 ms to 0.1 s and uneven; FMU states saved with
//! the load on the ground replay bit for bit; a ground above the hook is refused.

mod common;

use common::LoadCrane;

use gantry_crane::model::parameters::{HoistMode, MotionMode};
use gantry_crane::model::{Crane, CraneInputs, CraneOutputs, CraneParameters};

/// The communication step of the k-th step.
type Steps = dyn Fn(usize) -> f64;
/// An edit of the parameters.
type Edit = fn(&mut CraneParameters);

const LOAD: f64 = 400.0;
const HOOK: f64 = 50.0;
const G: f64 = 9.81;

/// The trolley at rest at mid-span, 400 kg on a 50 kg hook on 5 m of cable, the ground 1 m
/// below the hanging load; solver step `dt`.
fn over_the_ground(dt: f64) -> CraneParameters {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::None;
    p.trolley.start = 6.0;
    p.gantry.mode = MotionMode::None;
    p.hoist.mode = HoistMode::Input;
    p.hoist.rate0 = 0.0;
    p.payload.mass = LOAD;
    p.hook_mass = HOOK;
    p.solver.dt = dt;
    let z0 = Crane::new(&p).unwrap().outputs().payload_z;
    p.ground.z = z0 - 1.0;
    p
}

/// The hoist's acceleration of the set-down and lift: lowering at 0.2 m/s from 0 to 1 s, on
/// for 6 s (1.2 m: 0.2 m past the ground), stopping over 1 s, at rest to 12 s, then hoisting
/// at the creep speed 0.05 m/s from 12 to 13 s on.
fn set_down_and_lift(t: f64) -> f64 {
    match t {
        t if t < 1.0 => 0.2,
        t if (6.5..7.5).contains(&t) => -0.2,
        t if (12.0..13.0).contains(&t) => -0.05,
        _ => 0.0,
    }
}

/// The run of [`set_down_and_lift`] stepped by `steps` up to `until`: the outputs after each
/// step with their time, and the crane.
fn run(
    p: &CraneParameters,
    steps: impl Fn(usize) -> f64,
    until: f64,
) -> (Crane, Vec<(f64, CraneOutputs)>) {
    let mut crane = Crane::new(p).unwrap();
    let mut out = vec![(0.0, *crane.outputs())];
    let mut k = 0;
    while crane.time() < until - 1e-9 {
        let t = crane.time();
        let h = steps(k).min(until - t);
        crane
            .set_inputs(CraneInputs {
                hoist_acceleration: set_down_and_lift(t + 1e-9),
                ..crane.inputs()
            })
            .unwrap();
        crane.do_step_from(t, h).unwrap();
        out.push((crane.time(), *crane.outputs()));
        k += 1;
    }
    (crane, out)
}

/// The worst drive work - (dE + D + released) over a run, against `scale` J.
fn account(run: &[(f64, CraneOutputs)], scale: f64) -> f64 {
    let energy = |o: &CraneOutputs| o.energy_kinetic + o.energy_strain + o.energy_potential;
    let e0 = energy(&run[0].1);
    run.iter()
        .map(|(_, o)| {
            let work = o.trolley_work + o.gantry_work + o.hoist_work + o.wind_work;
            (work - (energy(o) - e0 + o.energy_dissipated + o.energy_released)).abs()
        })
        .fold(0.0, f64::max)
        / scale
}

fn mean(run: &[(f64, CraneOutputs)], from: f64, to: f64, f: impl Fn(&CraneOutputs) -> f64) -> f64 {
    let window: Vec<f64> = run
        .iter()
        .filter(|(t, _)| (from..=to).contains(t))
        .map(|(_, o)| f(o))
        .collect();
    window.iter().sum::<f64>() / window.len() as f64
}

/// The first time after `from` at which `f` holds.
fn first(run: &[(f64, CraneOutputs)], from: f64, f: impl Fn(&CraneOutputs) -> bool) -> f64 {
    run.iter()
        .find(|(t, o)| *t >= from && f(o))
        .map(|(t, _)| *t)
        .expect("it happens")
}

/// The largest change of the tension between consecutive outputs from `from` to `to`.
fn largest_tension_change(run: &[(f64, CraneOutputs)], from: f64, to: f64) -> f64 {
    run.windows(2)
        .filter(|w| (from..=to).contains(&w[1].0))
        .map(|w| (w[1].1.cable_tension - w[0].1.cable_tension).abs())
        .fold(0.0, f64::max)
}

#[test]
fn a_load_set_down_rests_on_the_ground_and_the_cable_carries_the_hook_alone() {
    let p = over_the_ground(1e-3);
    let (mut crane, out) = run(&p, |_| 1e-3, 24.0);
    let events: Vec<String> = crane.take_events().into_iter().map(|e| e.message).collect();
    let landed = first(&out, 0.0, |o| o.payload_ground_force > 0.0);
    let lifted = first(&out, 12.0, |o| o.payload_ground_force == 0.0);
    let ground = mean(&out, 9.0, 12.0, |o| o.payload_ground_force);
    let tension = mean(&out, 9.0, 12.0, |o| o.cable_tension);
    let depth = p.ground.z - out.iter().find(|(t, _)| *t >= 11.0).unwrap().1.payload_z;
    let hanging = mean(&out, 21.0, 24.0, |o| o.cable_tension);
    // The tension's steps through the lift-off against those of the hoisting after it.
    let through = largest_tension_change(&out, lifted - 1.0, lifted + 0.2);
    let touchdown = largest_tension_change(&out, landed - 0.01, landed + 0.05);
    let work = account(&out, LOAD * G * 1.0);
    println!(
        "touches at {landed:.3} s, lifts off by {lifted:.3} s; on the ground: N {ground:.2} N \
         (m g {:.2}), T {tension:.2} N (hook {:.2}), {:.3} mm deep (m g / k {:.3}); hanging again \
         T {hanging:.2} N; tension steps per ms: {through:.2} N through the lift-off, \
         {touchdown:.1} N at the touchdown; account {work:.2e} of m g x 1 m\n{events:?}",
        LOAD * G,
        HOOK * G,
        1e3 * depth,
        1e3 * LOAD * G / p.ground.stiffness
    );
    assert!((landed - 5.5).abs() < 0.01, "{landed}");
    assert!((ground - LOAD * G).abs() < 0.02 * LOAD * G, "{ground}");
    assert!((tension - HOOK * G).abs() < 0.02 * HOOK * G, "{tension}");
    assert!(
        (depth - LOAD * G / p.ground.stiffness).abs() < 1e-3 * depth,
        "{depth}"
    );
    let carried = (LOAD + HOOK) * G;
    assert!((hanging - carried).abs() < 0.02 * carried, "{hanging}");
    // No jump: the lift-off changes the tension by less than 1 % of the load's weight per
    // millisecond (a snatch would be the whole weight at once).
    assert!(through < 0.01 * LOAD * G, "{through}");
    assert!(
        events.iter().any(|e| e.contains("landed"))
            && events.iter().any(|e| e.contains("lifted off"))
    );
    assert!(work < 1e-4, "{work}");
}

/// The set-down and lift of [`set_down_and_lift`] at the default solver step (10 ms) stepped
/// by `steps`: the ground's force and the tension on the ground, the tension hanging again,
/// the account.
fn at_steps(steps: impl Fn(usize) -> f64) -> [f64; 4] {
    let p = over_the_ground(0.01);
    let (_, out) = run(&p, steps, 24.0);
    [
        mean(&out, 9.0, 12.0, |o| o.payload_ground_force),
        mean(&out, 9.0, 12.0, |o| o.cable_tension),
        mean(&out, 21.0, 24.0, |o| o.cable_tension),
        account(&out, LOAD * G * 1.0),
    ]
}

#[test]
fn the_set_down_and_lift_are_the_same_at_every_communication_step_and_with_uneven_steps() {
    let uneven = |k: usize| [0.013, 0.0021, 0.047, 0.0004, 0.031][k % 5];
    let cases: [(&str, &Steps); 5] = [
        ("0.1 ms", &|_| 1e-4),
        ("1 ms", &|_| 1e-3),
        ("10 ms", &|_| 1e-2),
        ("100 ms", &|_| 0.1),
        ("uneven", &uneven),
    ];
    let carried = (LOAD + HOOK) * G;
    for (name, steps) in cases {
        let [ground, tension, hanging, work] = at_steps(steps);
        println!(
            "{name}: N {ground:.3} N, T {tension:.3} N on the ground, {hanging:.2} N hanging \
             again, account {work:.2e}"
        );
        assert!(
            (ground - LOAD * G).abs() < 0.02 * LOAD * G,
            "{name}: {ground}"
        );
        assert!(
            (tension - HOOK * G).abs() < 0.02 * HOOK * G,
            "{name}: {tension}"
        );
        assert!(
            (hanging - carried).abs() < 0.02 * carried,
            "{name}: {hanging}"
        );
        assert!(work < 1e-3, "{name}: {work}");
    }
}

#[test]
fn a_state_saved_with_the_load_on_the_ground_or_landing_replays_bit_for_bit() {
    let p = over_the_ground(0.01);
    for t_save in [5.52, 10.0, 18.33] {
        let (mut crane, _) = run(&p, |_| 0.01, t_save);
        let bytes = crane.save_state().to_bytes();
        let go_on = |crane: &mut Crane| {
            (0..100)
                .map(|_| {
                    let t = crane.time();
                    crane
                        .set_inputs(CraneInputs {
                            hoist_acceleration: set_down_and_lift(t + 1e-9),
                            ..crane.inputs()
                        })
                        .unwrap();
                    crane.do_step_from(t, 0.01).unwrap();
                    let o = crane.outputs();
                    let mut bits = common::model_output_bits(crane);
                    bits.extend([o.payload_ground_force, o.payload_z].map(f64::to_bits));
                    bits
                })
                .collect::<Vec<_>>()
        };
        let first = go_on(&mut crane);
        let state = gantry_crane::model::CraneState::from_bytes(&bytes).unwrap();
        crane.restore_state(&state).unwrap();
        assert_eq!(go_on(&mut crane), first, "saved at {t_save} s");
    }
}

/// The hook lowered 1 m as in [`set_down_and_lift`], the load attached while `attached(t)`.
fn hook_to_the_ground(attached: impl Fn(f64) -> bool) -> Vec<(f64, CraneOutputs)> {
    let p = over_the_ground(1e-3);
    let mut crane = Crane::new(&p).unwrap();
    let mut out = Vec::new();
    while crane.time() < 24.0 - 1e-9 {
        let t = crane.time();
        crane
            .set_inputs(CraneInputs {
                hoist_acceleration: set_down_and_lift(t + 1e-9),
                payload_attached: attached(t + 1e-9),
                ..crane.inputs()
            })
            .unwrap();
        if t == 0.0 {
            // What hangs at the start is chosen by the first inputs.
            out.push((0.0, *crane.outputs()));
        }
        crane.do_step_from(t, 1e-3).unwrap();
        out.push((crane.time(), *crane.outputs()));
    }
    out
}

#[test]
fn a_load_picked_up_from_the_ground_is_lifted_when_the_hook_comes_up() {
    // The hook alone from the start (`payload.attached` false), at the ground at 10 s, the
    // load attached there: the ground carries it until the hook, hoisting from 12 s, is
    // back up at it; then it hangs.
    let out = hook_to_the_ground(|t| !(0.0..10.0).contains(&t));
    let before = mean(&out, 10.5, 12.0, |o| o.payload_ground_force);
    let tension = mean(&out, 10.5, 12.0, |o| o.cable_tension);
    let hanging = mean(&out, 21.0, 24.0, |o| o.cable_tension);
    let lifted = first(&out, 12.0, |o| o.payload_ground_force == 0.0);
    let work = account(&out, LOAD * G * 1.0);
    println!(
        "picked up on the ground: N {before:.2} N, T {tension:.2} N; lifted by {lifted:.3} s, \
         hanging T {hanging:.2} N; account {work:.2e}"
    );
    assert!((before - LOAD * G).abs() < 1e-6 * LOAD * G, "{before}");
    assert!((tension - HOOK * G).abs() < 0.02 * HOOK * G, "{tension}");
    let carried = (LOAD + HOOK) * G;
    assert!((hanging - carried).abs() < 0.02 * carried, "{hanging}");
    assert!(lifted > 12.0 && lifted < 24.0);
    assert!(work < 1e-4, "{work}");
}

#[test]
fn a_load_released_on_the_ground_stays_there_and_takes_its_energy_away() {
    // Set down, released at 10 s with the load on the ground: the hook goes up alone.
    let out = hook_to_the_ground(|t| t < 10.0);
    let last = &out.last().unwrap().1;
    let hook = mean(&out, 21.0, 24.0, |o| o.cable_tension);
    let work = account(&out, LOAD * G * 1.0);
    // The load took its potential energy on the ground and its spring's: m g z + 1/2 k d^2.
    let p = over_the_ground(1e-3);
    let depth = LOAD * G / p.ground.stiffness;
    let z = p.ground.z - depth;
    let taken = LOAD * G * z + 0.5 * p.ground.stiffness * depth * depth;
    println!(
        "released on the ground: hook T {hook:.2} N, released {:.3} J (m g z + 1/2 k d^2 = \
         {taken:.3} J), account {work:.2e}",
        last.energy_released
    );
    assert!((hook - HOOK * G).abs() < 0.02 * HOOK * G, "{hook}");
    assert_eq!(last.payload_ground_force, 0.0);
    assert!(
        (last.energy_released - taken).abs() < 1e-6 * LOAD * G,
        "{}",
        last.energy_released
    );
    assert!(work < 1e-4, "{work}");
}

/// The force-driven hoist pulling the rope with the hook's weight and half the load's, the
/// load sinking onto the ground 1 m below, stepped by `dt` for 6 s: when it first touches,
/// its lowest height and the account.
fn dropped_by_the_rope(dt: f64) -> (f64, f64, f64) {
    let mut p = over_the_ground(dt);
    p.hoist.mode = HoistMode::Force;
    p.hoist.drive_mass = 100.0;
    let mut crane = Crane::new(&p).unwrap();
    crane
        .set_inputs(CraneInputs {
            hoist_force: (HOOK + 0.5 * LOAD) * G,
            ..crane.inputs()
        })
        .unwrap();
    let mut out = vec![(0.0, *crane.outputs())];
    let n = (6.0 / dt).round() as usize;
    for k in 0..n {
        crane.do_step_from(k as f64 * dt, dt).unwrap();
        out.push((crane.time(), *crane.outputs()));
    }
    let touched = first(&out, 0.0, |o| o.payload_ground_force > 0.0);
    let lowest = out
        .iter()
        .map(|(_, o)| o.payload_z)
        .fold(f64::MAX, f64::min);
    (touched, lowest - p.ground.z, account(&out, LOAD * G * 1.0))
}

#[test]
fn a_force_driven_hoist_sets_its_load_down_and_keeps_the_account_to_second_order() {
    // The load lands hard, at 2.7 m/s, the hook alone is pulled up to it, lifts it, it sinks
    // again, and so on: the run goes on, and its account converges at second order in the
    // step (the contact's 43 rad/s against the rope's and the drum's inertia; measured
    // 1.25e-3 at 1 ms, 1.6e-5 at 0.1 ms).
    let (touched, lowest, coarse) = dropped_by_the_rope(1e-3);
    let (_, _, fine) = dropped_by_the_rope(1e-4);
    println!("force-driven: touches at {touched:.4} s, {lowest:.4} m deepest, account {coarse:.2e} at 1 ms, {fine:.2e} at 0.1 ms");
    // The fall of 1 m at a = (m_L / 2) g / (m_L + m_h + m_d) takes sqrt(2 / a).
    let a = 0.5 * LOAD * G / (LOAD + HOOK + 100.0);
    assert!((touched - (2.0 / a).sqrt()).abs() < 0.01, "{touched}");
    // A 2.7 m/s landing on the 1e6 N/m ground sinks v sqrt(m / k) = 63 mm undamped: less.
    assert!(lowest > -0.063, "{lowest}");
    assert!(fine < 1e-4 && coarse / fine > 30.0, "{coarse} {fine}");
}

#[test]
fn a_ground_at_or_above_the_hook_is_refused_naming_it_and_the_fmu_goes_on() {
    let mut p = over_the_ground(0.01);
    p.ground.z += 1.5;
    let e = Crane::new(&p).unwrap_err().to_string();
    assert!(
        e.contains("ground.z") && e.contains("below the hook"),
        "{e}"
    );
    let edits: [(Edit, &str); 3] = [
        (|p| p.ground.stiffness = 0.0, "ground.stiffness"),
        (|p| p.ground.damping_ratio = -0.1, "ground.dampingRatio"),
        (|p| p.ground.z = f64::NAN, "ground.z"),
    ];
    for (edit, name) in edits {
        let mut p = CraneParameters::default();
        edit(&mut p);
        let e = Crane::new(&p).unwrap_err().to_string();
        assert!(e.contains(name), "{e}");
    }
    // Through the FMU: exiting initialization fails with the message; the instance, given a
    // ground below the hook, initializes and steps.
    let fmu = common::Fmu::load();
    let inst = fmu.instantiate("ground");
    inst.enter_initialization();
    assert_eq!(
        inst.set_real(&[common::vr("ground.z")], &[50.0]),
        common::OK
    );
    assert_eq!(inst.exit(), common::ERROR);
    let log = inst.log.take();
    assert!(log.iter().any(|m| m.text.contains("ground.z")), "{log:?}");
    assert_eq!(inst.set_real(&[common::vr("ground.z")], &[0.0]), common::OK);
    assert_eq!(inst.exit(), common::OK, "{:?}", inst.log.take());
    assert_eq!(inst.do_step(0.0, 0.01), common::OK);
}

#[test]
fn with_the_default_massless_hook_a_landed_load_leaves_the_cable_slack_and_is_lifted_again() {
    // hook.mass = 0 (the default): set down, the cable carries nothing (no slack alarm: it
    // does not push); lifted, the load hangs again.
    let mut p = over_the_ground(0.01);
    p.hook_mass = 0.0;
    let (mut crane, out) = run(&p, |_| 0.01, 24.0);
    let on_ground = mean(&out, 9.0, 12.0, |o| o.cable_tension);
    let ground = mean(&out, 9.0, 12.0, |o| o.payload_ground_force);
    let hanging = mean(&out, 21.0, 24.0, |o| o.cable_tension);
    let warnings: Vec<String> = crane
        .take_events()
        .into_iter()
        .map(|e| e.message)
        .filter(|m| m.contains("went slack"))
        .collect();
    println!("massless hook: T {on_ground:.3} N on the ground, N {ground:.2} N, {hanging:.2} N hanging again, {warnings:?}");
    assert_eq!(on_ground, 0.0);
    assert!((ground - LOAD * G).abs() < 1e-6 * LOAD * G, "{ground}");
    assert!((hanging - LOAD * G).abs() < 0.02 * LOAD * G, "{hanging}");
    assert!(warnings.is_empty(), "{warnings:?}");
    assert!(out.iter().all(|(_, o)| !o.flag_slack_cable));
}

#[test]
fn a_constant_rate_hoist_sets_the_load_down_and_the_hook_goes_on_down() {
    // hoist.mode = 0 paying out at 0.1 m/s without end (to hoist.maxLength): the load lands
    // 1 m down and stays; the cable carries the hook from then on.
    let mut p = over_the_ground(0.01);
    p.hoist.mode = HoistMode::ConstantRate;
    p.hoist.rate0 = 0.1;
    p.hoist.max_length = 7.0;
    let mut crane = Crane::new(&p).unwrap();
    let mut out = vec![(0.0, *crane.outputs())];
    for k in 0..2000 {
        crane.do_step_from(k as f64 * 0.01, 0.01).unwrap();
        out.push((crane.time(), *crane.outputs()));
    }
    let landed = first(&out, 0.0, |o| o.payload_ground_force > 0.0);
    let ground = mean(&out, 15.0, 20.0, |o| o.payload_ground_force);
    let tension = mean(&out, 15.0, 20.0, |o| o.cable_tension);
    let work = account(&out, LOAD * G * 1.0);
    println!("constant rate: touches at {landed:.2} s, N {ground:.2} N, T {tension:.2} N, account {work:.2e}");
    assert!((landed - 10.0).abs() < 0.05, "{landed}");
    assert!((ground - LOAD * G).abs() < 0.02 * LOAD * G, "{ground}");
    assert!((tension - HOOK * G).abs() < 0.02 * HOOK * G, "{tension}");
    assert!(work < 1e-3, "{work}");
}

#[test]
fn a_model_for_inspection_reads_with_the_hook_alone_while_the_start_refuses() {
    // An FMU in initialization mode reads calculated values before a master has set
    // payload.attached (libcosim does): the inspection model builds with the hook alone, and
    // the start refuses the ground above the hook while the load is attached.
    let mut p = over_the_ground(0.01);
    p.ground.z += 1.05;
    let attached = CraneInputs::default();
    assert!(Crane::with_inputs(&p, attached).is_err());
    let inspected = Crane::for_inspection(&p, attached).unwrap();
    assert!(!inspected.inputs().payload_attached);
    let alone = CraneInputs {
        payload_attached: false,
        ..attached
    };
    let crane = Crane::with_inputs(&p, alone).unwrap();
    assert!((crane.outputs().cable_tension - HOOK * G).abs() < 1e-6 * HOOK * G);
}

#[test]
fn a_stiff_ground_sets_the_load_down_as_a_soft_one_does() {
    // Concrete under steel: 1e8 N/m at the default solver.dt = 10 ms and 1e9 N/m at 1 ms
    // (k h^2 up to 1e4 N s^2/m; beyond, some steps' coupling iterations stop unconverged and
    // say so). The secant on the ground's force keeps the coupling iteration convergent where
    // the plain one diverged (a 1e7 N/m ground at 10 ms did), and the resting load's sub-steps
    // resolve its ringing on the ground.
    for (k, dt) in [(1e8, 0.01), (1e9, 1e-3)] {
        let mut p = over_the_ground(dt);
        p.ground.stiffness = k;
        let (_, out) = run(&p, |_| 0.01, 24.0);
        let ground = mean(&out, 9.0, 12.0, |o| o.payload_ground_force);
        let tension = mean(&out, 9.0, 12.0, |o| o.cable_tension);
        let hanging = mean(&out, 21.0, 24.0, |o| o.cable_tension);
        let unconverged = out.iter().filter(|(_, o)| o.flag_not_converged).count();
        let work = account(&out, LOAD * G * 1.0);
        println!(
            "k {k:e} N/m at {dt} s: N {ground:.2} N, T {tension:.2} N, {hanging:.2} N hanging \
             again, {unconverged} unconverged, account {work:.2e}"
        );
        assert!((ground - LOAD * G).abs() < 0.02 * LOAD * G, "{ground}");
        assert!((tension - HOOK * G).abs() < 0.02 * HOOK * G, "{tension}");
        assert!((hanging - (LOAD + HOOK) * G).abs() < 0.02 * (LOAD + HOOK) * G);
        assert_eq!(unconverged, 0);
        assert!(work < 2e-3, "{work}");
    }
}
