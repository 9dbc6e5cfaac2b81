//! The force-driven hoist (`hoist.mode = 2`, issue 15): the cable length moves under the rope
//! pull `hoist.forceIn` against the payload's inertia and weight. Checked against Newton's law
//! for the payload, and against the acceleration-driven hoist both ways round (a force-mode
//! run's cable acceleration fed to the acceleration mode reproduces its motion, and an
//! acceleration-mode run's tension fed to the force mode reproduces its).

mod common;

use common::{vr, LoadCrane, ERROR, OK, WARNING};
use gantry_crane::model::parameters::{HoistMode, MotionMode, PayloadModel};
use gantry_crane::model::{Crane, CraneInputs, CraneOutputs, CraneParameters};

fn hoist_alone(mode: HoistMode) -> CraneParameters {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::None;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
    p.hoist.mode = mode;
    p
}

/// Steps `p` at `h` for `n` steps, the inputs of step k from `input(k, outputs before it)`.
fn run(
    p: &CraneParameters,
    h: f64,
    n: usize,
    mut input: impl FnMut(usize, &CraneOutputs) -> CraneInputs,
) -> Vec<CraneOutputs> {
    let mut crane = Crane::new(p).unwrap();
    let mut out = vec![*crane.outputs()];
    for k in 0..n {
        let u = input(k, crane.outputs());
        crane.set_inputs(u).unwrap();
        crane.do_step_from(k as f64 * h, h).unwrap();
        out.push(*crane.outputs());
    }
    out
}

fn rope(force: f64) -> CraneInputs {
    CraneInputs {
        hoist_force: force,
        ..CraneInputs::default()
    }
}

/// The force-driven hoist with the nonlinear payload and with its linearisation (whose
/// cable force F (theta_X, theta_Y, -1) and radial balance g + a_cZ are its own code).
fn both_payload_models() -> [CraneParameters; 2] {
    let mut linear = hoist_alone(HoistMode::Force);
    linear.payload.model = PayloadModel::Linear;
    [hoist_alone(HoistMode::Force), linear]
}

#[test]
fn held_at_its_weight_a_hanging_payload_stays_where_it_is() {
    for p in both_payload_models() {
        held_at_its_weight(&p);
    }
}

fn held_at_its_weight(p: &CraneParameters) {
    let weight = p.payload.mass * p.gravity;
    let out = run(p, 0.01, 1000, |_, _| rope(weight));
    for o in &out {
        assert!(
            (o.hoist_length - p.hoist.length0).abs() < 1e-9,
            "{}",
            o.hoist_length
        );
        assert!(
            o.hoist_rate.abs() < 1e-9 && o.hoist_acceleration.abs() < 1e-9,
            "{} {}",
            o.hoist_rate,
            o.hoist_acceleration
        );
        // The weight reaches the ground through the frame: the base reactions carry the
        // trolley and the payload (the frame's own weight is not in them).
        let carried = (p.trolley_mass + p.payload.mass) * p.gravity;
        assert!(
            (o.base_rz - carried).abs() < 1e-9 * carried,
            "R_z = {} vs {carried}",
            o.base_rz
        );
    }
}

#[test]
fn under_a_constant_rope_force_the_payload_accelerates_as_newton_says() {
    for p in both_payload_models() {
        falls_as_newton_says(&p);
    }
}

fn falls_as_newton_says(p: &CraneParameters) {
    // m_P p_dd = m_P g + F e_Z: the payload falls at a0 = g - F / m_P in the ground frame,
    // whatever the frame does under the changed load (the cable takes up its motion).
    let a0 = 0.1;
    let force = p.payload.mass * (p.gravity - a0);
    let h = 0.01;
    let out = run(p, h, 300, |_, _| rope(force));
    let z0 = out[0].payload_z;
    let mut worst: f64 = 0.0;
    for (k, o) in out.iter().enumerate() {
        let t = k as f64 * h;
        worst = worst.max((o.payload_z - (z0 - 0.5 * a0 * t * t)).abs());
    }
    let last = out.last().unwrap();
    println!(
        "3 s under F = m (g - 0.1): payload fell {:.6} m (Newton 0.45 m), worst error {worst:.2e} m; cable {:.6} m",
        z0 - last.payload_z,
        last.hoist_length
    );
    // 1e-5 m of the 0.45 m: the second-order error of the cable's trapezoidal acceleration
    // under the frame's small vibration (its load dropped by m_P a0 at t = 0).
    assert!(worst < 1e-5, "{worst}");
}

#[test]
fn a_force_runs_cable_acceleration_drives_the_acceleration_mode_to_the_same_motion() {
    // Trolley moving, rope force swelling and easing: the acceleration mode, given each step's
    // change of the cable's rate over the step (the constant acceleration the force run's cable
    // had in it), moves the frame and the swing along the same path, and needs the same
    // tension as the rope gave.
    let mut p = hoist_alone(HoistMode::Force);
    p.trolley.mode = MotionMode::Trapezoid;
    let weight = p.payload.mass * p.gravity;
    let h = 0.001;
    let n = 8000;
    let force =
        |k: usize| weight * (1.0 + 0.04 * (2.0 * std::f64::consts::PI * k as f64 * h / 3.0).sin());
    let forced = run(&p, h, n, |k, _| rope(force(k)));
    p.hoist.mode = HoistMode::Input;
    let driven = run(&p, h, n, |k, _| CraneInputs {
        hoist_acceleration: (forced[k + 1].hoist_rate - forced[k].hoist_rate) / h,
        ..CraneInputs::default()
    });
    let (mut dr, mut dz, mut dt) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (a, b) in forced.iter().zip(&driven) {
        dr = dr.max((a.hoist_length - b.hoist_length).abs());
        dz = dz.max((a.midspan_z - b.midspan_z).abs());
        dt = dt.max((a.cable_tension - b.cable_tension).abs());
    }
    let swing = forced
        .iter()
        .map(|o| o.payload_theta_x.abs())
        .fold(0.0, f64::max);
    println!("force -> acceleration: |dr| {dr:.2e} m, |dz_C| {dz:.2e} m, |dF| {dt:.3} N (swing up to {swing:.3} rad)");
    assert!(swing > 0.05, "the trolley's move swings the payload");
    // The tension differs by m_P times the cable acceleration's variation within a step (the
    // acceleration mode holds it constant, its tension follows from that): below 1e-3 of it.
    assert!(
        dr < 1e-9 && dz < 1e-7 && dt < 1e-3 * weight,
        "{dr} {dz} {dt}"
    );
}

#[test]
fn an_acceleration_runs_tension_drives_the_force_mode_to_the_same_motion() {
    let mut p = hoist_alone(HoistMode::Input);
    p.trolley.mode = MotionMode::Trapezoid;
    let h = 0.001;
    let n = 8000;
    let lift = |k: usize| {
        let t = k as f64 * h;
        match t {
            t if t < 1.0 => -0.2,
            t if t < 2.0 => 0.2,
            _ => 0.0,
        }
    };
    let driven = run(&p, h, n, |k, _| CraneInputs {
        hoist_acceleration: lift(k),
        ..CraneInputs::default()
    });
    p.hoist.mode = HoistMode::Force;
    let forced = run(&p, h, n, |k, _| {
        rope(0.5 * (driven[k].cable_tension + driven[k + 1].cable_tension))
    });
    let (mut dr, mut dx) = (0.0_f64, 0.0_f64);
    for (a, b) in forced.iter().zip(&driven) {
        dr = dr.max((a.hoist_length - b.hoist_length).abs());
        dx = dx.max((a.payload_x - b.payload_x).abs());
    }
    println!("acceleration -> force: |dr| {dr:.2e} m, |dx_P| {dx:.2e} m");
    // The hoist lifted 0.2 m and the payload swung with the trolley; the force-driven run
    // follows both. Measured 1.3e-4 m and 4.3e-5 m. The force of a step, the mean of its end
    // tensions, misses the tension's jump where the acceleration jumps (t = 0, 1, 2 s and the
    // trolley's corners): the same pair of runs at solver.dt = 0.1 ms, each converged to 1e-6 m,
    // differ by 1.7e-4 m. (At 1 ms the acceleration run's tension is within 1.7e-3 of its peak
    // of the converged one, the force run's path within 8e-7 m; M's full re-equilibration at
    // the jumps gave 8.5e-3 and 1.3e-5 m, and a pair 8e-6 m apart by a cancellation.)
    let last = driven.last().unwrap();
    assert!((p.hoist.length0 - last.hoist_length - 0.2).abs() < 1e-9);
    assert!(dr < 2.5e-4 && dx < 1e-4, "{dr} {dx}");
}

#[test]
fn a_force_driven_hoist_needs_a_payload() {
    let mut p = hoist_alone(HoistMode::Force);
    p.payload.mass = 0.0;
    let e = Crane::new(&p).unwrap_err().to_string();
    assert!(
        e.contains("hoist.mode") && e.contains("payload.mass = 0"),
        "{e}"
    );
}

#[test]
fn through_the_fmu_the_rope_force_holds_the_payload_at_a_masters_one_millisecond_step() {
    assert_eq!(
        gantry_crane::model::variables::start::HOIST_FORCE_IN,
        400.0 * 9.81,
        "the start value holds the default payload"
    );
    let fmu = common::Fmu::load();
    let inst = fmu.instantiate("rope");
    // A rope force where the hoist takes none: kept, an fmi2Warning, said once.
    assert_eq!(inst.set_real(&[vr("hoist.forceIn")], &[1000.0]), WARNING);
    let said = inst.log.take();
    assert!(
        said.len() == 1
            && said[0].status == WARNING
            && said[0]
                .text
                .contains("hoist.forceIn = 1000 is ignored while hoist.mode = 0"),
        "{said:?}"
    );
    assert_eq!(inst.set_real(&[vr("hoist.forceIn")], &[2000.0]), WARNING);
    assert!(inst.log.take().is_empty(), "once per instance");
    assert_eq!(
        inst.set_real(&[vr("hoist.forceIn")], &[400.0 * 9.81]),
        WARNING
    );
    assert_eq!(inst.set_integer(&[vr("hoist.mode")], &[3]), ERROR);
    inst.expect_error(&["hoist.mode = 3 is outside its range [0, 2]", "2 force"]);
    let modes = [vr("trolley.mode"), vr("gantry.mode"), vr("hoist.mode")];
    assert_eq!(inst.set_integer(&modes, &[0, 0, 2]), OK);
    assert_eq!(inst.set_real(&[vr("hoist.rate0")], &[0.0]), OK);
    inst.initialize();
    let (force, length) = (vr("hoist.forceIn"), vr("hoist.length"));
    assert_eq!(inst.get_real(&[force]), (OK, vec![400.0 * 9.81]));
    assert_eq!(inst.set_real(&[force], &[f64::NAN]), ERROR);
    inst.expect_error(&["hoist.forceIn = NaN is not a finite number"]);
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(inst.do_step(t, 0.001), OK);
        t += 0.001;
    }
    let (_, r) = inst.get_real(&[length]);
    assert!((r[0] - 5.0).abs() < 1e-9, "{r:?}");
    // Pulling 10 % harder lifts it: r_dd = g - F / m_P = -0.981 m/s^2.
    assert_eq!(inst.set_real(&[force], &[1.1 * 400.0 * 9.81]), OK);
    for _ in 0..1000 {
        assert_eq!(inst.do_step(t, 0.001), OK);
        t += 0.001;
    }
    let (_, r) = inst.get_real(&[length]);
    assert!((r[0] - (5.0 - 0.5 * 0.981)).abs() < 1e-3, "{r:?}");
}

#[test]
fn the_drum_s_inertia_slows_the_hoist_as_atwood_s_machine_says() {
    // A pull of m_P g + 400 N on 400 kg of payload and 1200 kg of drum, gearbox and motor at
    // the rope: r_dd = -400 / (400 + 1200) = -0.25 m/s^2 on average; the rope tension is the
    // pull less what accelerates the drum, m_P (g + 0.25). The frame, loaded 100 N more at
    // t = 0, rings at its own frequency, and a quarter of its contact acceleration
    // (m_P / (m_P + m_d)) shows in r_dd and in the tension from step to step.
    let mut p = hoist_alone(HoistMode::Force);
    p.hoist.drive_mass = 1200.0;
    let weight = p.payload.mass * p.gravity;
    let h = 0.01;
    let out = run(&p, h, 300, |_, _| rope(weight + 400.0));
    let mut worst: f64 = 0.0;
    for (k, o) in out.iter().enumerate().skip(1) {
        let t = k as f64 * h;
        worst = worst.max((o.hoist_length - (p.hoist.length0 - 0.125 * t * t)).abs());
    }
    let mean_acceleration = (out[300].hoist_rate - out[0].hoist_rate) / 3.0;
    assert!(
        (mean_acceleration + 0.25).abs() < 1e-4,
        "{mean_acceleration}"
    );
    let mean_tension: f64 = out[1..].iter().map(|o| o.cable_tension).sum::<f64>() / 300.0;
    assert!(
        (mean_tension - p.payload.mass * (p.gravity + 0.25)).abs() < 1.0,
        "{mean_tension}"
    );
    println!(
        "Atwood: r after 3 s {:.6} m (1.125 m up), worst {worst:.2e} m",
        out[300].hoist_length
    );
    assert!(worst < 1e-5, "{worst}");
}
