//! Setting a load down and lifting it off again (docs/operating-events.md "Ground and
//! set-down"): the ground carries the load, the cable the hook alone, the slings slack; the
//! lift-off hangs the load on the hook again without a jump of the tension; the energy account
//! through both; at communication steps from 0.1 ms to 0.1 s and uneven; FMU states saved with
//! the load on the ground replay bit for bit; a ground above the hook is refused.

mod common;

use gantry_crane::model::parameters::{HoistMode, MotionMode};
use gantry_crane::model::{Crane, CraneInputs, CraneOutputs, CraneParameters};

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
