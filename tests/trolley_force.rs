//! The force-driven trolley (`trolley.mode = 4`, issue 15): the trolley moves under the drive
//! force `trolley.forceIn`, the cable's pull and its own and its drive's inertia
//! (`trolley.driveMass`). Checked against the two-body pendulum (trolley free on the beam,
//! payload on its cable), Newton's law for a trolley alone, the conservation of the centre of
//! mass when no force drives, the end stops, and the acceleration mode both ways round.

mod common;

use common::{model_run as run, upward_crossings, vr, LoadCrane, ERROR, OK, WARNING};
use gantry_crane::model::parameters::{MotionMode, PayloadModel};
use gantry_crane::model::{Crane, CraneInputs, CraneOutputs, CraneParameters};

/// Trolley mode 4 from s0 = 6 m on a frame `stiffening` times the default stiffness, gantry
/// and hoist still, internal step `dt`.
fn force_driven(stiffening: f64, dt: f64) -> CraneParameters {
    let mut p = CraneParameters::default();
    p.portal.material.youngs_modulus *= stiffening;
    p.trolley.mode = MotionMode::Force;
    p.trolley.start = 6.0;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
    p.solver.dt = dt;
    p
}

fn pushed(force: f64) -> CraneInputs {
    CraneInputs {
        trolley_force: force,
        ..CraneInputs::default()
    }
}

#[test]
fn a_trolley_alone_accelerates_as_newton_says_at_a_masters_one_and_ten_millisecond_steps() {
    // No payload, a rigid frame: s_dd = F / (m_T + m_d), and drive.trolleyForce is F. The
    // force's onset also pushes the beam along its axis, whose modes no internal step resolves:
    // s_dd at the step ends rings with the beam's acceleration at the contact (damped by
    // rho_inf per internal step), and the speed along the beam keeps 6e-4 of its change from
    // that onset (measured; the acceleration-driven modes see the same ringing in their force).
    for h in [0.001f64, 0.01] {
        let mut p = force_driven(1e6, 0.001);
        p.payload.mass = 0.0;
        p.trolley.start = 1.0;
        p.trolley_drive_mass = 30.0;
        let (force, mass) = (20.0, p.trolley_mass + 30.0);
        let n = (2.0 / h).round() as usize;
        let out = run(&p, h, n, |_| pushed(force));
        let a = force / mass;
        let mut worst: f64 = 0.0;
        for (k, o) in out.iter().enumerate().skip(1) {
            let t = k as f64 * h;
            worst = worst.max((o.trolley_s - (1.0 + 0.5 * a * t * t)).abs() / (0.5 * a * t * t));
            worst = worst.max((o.trolley_v - a * t).abs() / (a * t));
        }
        println!("h = {h}: worst relative error of s and s_d {worst:.2e} (s_dd = {a} m/s^2)");
        assert!(worst < 1e-3, "{worst}");
    }
}

/// Period of the two-body swing: trolley (and its drive) free on a rigid beam, payload on a
/// cable of length `r` with the linear equations, a small initial angle.
fn two_body_period(drive_mass: f64) -> (f64, f64, CraneParameters) {
    let mut p = force_driven(1e6, 0.001);
    p.payload.model = PayloadModel::Linear;
    let out = swing_freely(&p, drive_mass, 2000);
    let h = 0.01;
    let theta: Vec<f64> = out.iter().map(|o| o.payload_theta_x).collect();
    let c = upward_crossings(&theta, h);
    let measured = (c[c.len() - 1] - c[0]) / (c.len() - 1) as f64;
    // Small oscillations about the vertical: omega^2 = (g / r) (1 + m_P / (m_T + m_d)).
    let carried = p.trolley_mass + drive_mass;
    let omega2 = p.gravity / p.hoist.length0 * (1.0 + p.payload.mass / carried);
    let expected = 2.0 * std::f64::consts::PI / omega2.sqrt();
    println!("m_d = {drive_mass} kg: period {measured:.6} s, two-body {expected:.6} s");
    (measured, expected, p)
}

/// `n` steps of 10 ms of `p` with drive inertia `drive_mass`, no force, from a 0.02 rad swing.
fn swing_freely(p: &CraneParameters, drive_mass: f64, n: usize) -> Vec<CraneOutputs> {
    let mut p = *p;
    p.payload.initial_angle = [0.02, 0.0];
    p.trolley_drive_mass = drive_mass;
    run(&p, 0.01, n, |_| pushed(0.0))
}

/// The largest distance the X centre of mass of trolley, drive and payload moves.
fn centre_of_mass_drift(p: &CraneParameters, drive_mass: f64, out: &[CraneOutputs]) -> f64 {
    let carried = p.trolley_mass + drive_mass;
    let centre = |o: &CraneOutputs| carried * o.trolley_s + p.payload.mass * o.payload_x;
    out.iter()
        .map(|o| (centre(o) - centre(&out[0])).abs())
        .fold(0.0, f64::max)
        / (carried + p.payload.mass)
}

#[test]
fn with_no_drive_force_the_centre_of_mass_of_trolley_and_payload_stays_put() {
    // No horizontal force on trolley, drive and payload (a rigid beam): their centre of mass
    // keeps its X. The drift is the integration error, second order in solver.dt.
    let drift = |dt: f64| {
        let p = force_driven(1e6, dt);
        centre_of_mass_drift(&p, 90.0, &swing_freely(&p, 90.0, 500))
    };
    let (coarse, fine) = (drift(0.001), drift(0.0005));
    println!("centre of mass moved {coarse:.2e} m at dt = 1 ms, {fine:.2e} m at 0.5 ms");
    assert!(coarse < 1e-5, "{coarse}");
    assert!(coarse / fine > 3.0, "{coarse} {fine}");
}

#[test]
fn a_free_trolley_and_its_payload_swing_at_the_two_body_frequency() {
    // 10 kg of trolley under 400 kg of payload: the trolley swings along, and the period is
    // 0.70 s instead of the 4.49 s of a fixed support; 90 kg of drive inertia lengthens it.
    for drive_mass in [0.0, 90.0] {
        let (measured, expected, p) = two_body_period(drive_mass);
        assert!(
            (measured - expected).abs() < 1e-4 * expected,
            "{measured} {expected}"
        );
        let fixed = 2.0 * std::f64::consts::PI * (p.hoist.length0 / p.gravity).sqrt();
        assert!(measured < 0.5 * fixed);
    }
}

#[test]
fn a_force_runs_acceleration_drives_the_acceleration_mode_to_the_same_motion_and_force() {
    // The default flexible frame and payload, a force that pushes, then brakes: mode 3 fed
    // each step's mean acceleration of the force run follows its path, and needs the force
    // the force run was given, less what accelerates the drive's 40 kg, to do it.
    let mut p = force_driven(1.0, 0.001);
    p.trolley_drive_mass = 40.0;
    let h = 0.001;
    let n = 3000;
    let force = |k: usize| if k < 1000 { 400.0 } else { -100.0 };
    let forced = run(&p, h, n, |k| pushed(force(k)));
    let mut q = p;
    q.trolley.mode = MotionMode::Input;
    let driven = run(&q, h, n, |k| CraneInputs {
        trolley_acceleration: (forced[k + 1].trolley_v - forced[k].trolley_v) / h,
        ..CraneInputs::default()
    });
    let (mut ds, mut dx, mut df): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for k in 1..=n {
        ds = ds.max((forced[k].trolley_s - driven[k].trolley_s).abs());
        dx = dx.max((forced[k].payload_x - driven[k].payload_x).abs());
        // The mean over the step of the force mode 3 needs against the force given.
        if k > 1 && k != 1000 && k != 1001 {
            let traction =
                0.5 * (driven[k].drive_trolley_force + driven[k - 1].drive_trolley_force);
            let drive = p.trolley_drive_mass * (forced[k].trolley_v - forced[k - 1].trolley_v) / h;
            df = df.max((traction + drive - force(k - 1)).abs());
        }
    }
    let last = forced.last().unwrap();
    println!(
        "force -> acceleration: |ds| {ds:.2e} m, |dx_P| {dx:.2e} m, |dF| {df:.2e} N; \
         the trolley at s = {:.3} m, v = {:.3} m/s",
        last.trolley_s, last.trolley_v
    );
    let furthest = forced.iter().map(|o| o.trolley_s).fold(0.0, f64::max);
    assert!(furthest > 8.0, "it moved: {furthest}");
    assert!(ds < 1e-5 && dx < 1e-4, "{ds} {dx}");
    // drive.trolleyForce is the X component (docs/specification.md §8); the force mode balances along the
    // sagging beam, and the two differ by f . N'^T q, the payload's weight along the beam's
    // slope (measured 3.5 N here; work per travel is no better, ill-conditioned where the
    // trolley turns).
    assert!(df < 0.01 * 400.0, "{df}");
}

#[test]
fn pushed_into_its_end_stop_the_trolley_stays_there_until_the_force_points_back() {
    let mut p = force_driven(1e6, 0.001);
    p.payload.mass = 0.0;
    p.trolley.start = 11.0;
    let mut crane = Crane::new(&p).unwrap();
    let h = 0.01;
    // 100 N on 10 kg: 10 m/s^2 reaches frame.L = 12 m after sqrt(0.2) = 0.45 s.
    for k in 0..100 {
        crane.set_inputs(pushed(100.0)).unwrap();
        crane.do_step_from(k as f64 * h, h).unwrap();
    }
    let o = *crane.outputs();
    assert_eq!((o.trolley_s, o.trolley_v, o.trolley_a), (12.0, 0.0, 0.0));
    assert!(o.flag_end_stop);
    let said = crane.take_events();
    assert!(
        said.iter()
            .filter(|e| e.message.contains("end stop"))
            .count()
            == 1
            && said.iter().any(|e| e.message.contains("trolley.forceIn")),
        "{said:?}"
    );
    // Pulled back with 10 N: 1 m/s^2 away from the stop (the force's jump rings the beam's
    // axial modes, which leaves 5e-4 of the speed's change, as at the onset above).
    for k in 100..200 {
        crane.set_inputs(pushed(-10.0)).unwrap();
        crane.do_step_from(k as f64 * h, h).unwrap();
    }
    let o = *crane.outputs();
    assert!(!o.flag_end_stop);
    assert!((o.trolley_s - (12.0 - 0.5)).abs() < 1e-3, "{}", o.trolley_s);
}

#[test]
fn through_the_fmu_the_drive_force_moves_the_trolley_at_a_masters_one_millisecond_step() {
    let fmu = common::Fmu::load();
    let inst = fmu.instantiate("trolley force");
    let force = vr("trolley.forceIn");
    // A drive force where the trolley takes none: kept, an fmi2Warning, said once.
    assert_eq!(inst.set_real(&[force], &[50.0]), WARNING);
    let said = inst.log.take();
    assert!(
        said.len() == 1
            && said[0]
                .text
                .contains("trolley.forceIn = 50 is ignored while trolley.mode = 1"),
        "{said:?}"
    );
    assert_eq!(inst.set_real(&[force], &[60.0]), WARNING);
    assert!(inst.log.take().is_empty(), "once per instance");
    assert_eq!(inst.set_integer(&[vr("trolley.mode")], &[5]), ERROR);
    inst.expect_error(&["trolley.mode = 5 is outside its range [0, 4]"]);
    assert_eq!(inst.set_real(&[vr("trolley.driveMass")], &[-1.0]), ERROR);
    inst.expect_error(&["trolley.driveMass = -1 is outside its range"]);
    let modes = [vr("trolley.mode"), vr("gantry.mode")];
    assert_eq!(inst.set_integer(&modes, &[4, 0]), OK);
    assert_eq!(inst.set_real(&[vr("payload.mass")], &[0.0]), OK);
    assert_eq!(inst.set_real(&[vr("trolley.driveMass")], &[10.0]), OK);
    assert_eq!(inst.set_real(&[vr("trolley.s0")], &[2.0]), OK);
    inst.initialize();
    assert_eq!(inst.set_real(&[force], &[f64::NAN]), ERROR);
    inst.expect_error(&["trolley.forceIn = NaN is not a finite number"]);
    // 40 N on 10 + 10 kg for 1 s: 2 m/s^2, 1 m.
    assert_eq!(inst.set_real(&[force], &[40.0]), OK);
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(inst.do_step(t, 0.001), OK);
        t += 0.001;
    }
    let outputs = [vr("trolley.s"), vr("trolley.v"), vr("drive.trolleyForce")];
    let (status, v) = inst.get_real(&outputs);
    assert_eq!(status, OK);
    // The flexible frame sags under the trolley: the path along the deformed beam is a few
    // parts in 1e4 off the rigid one.
    assert!(
        (v[0] - 3.0).abs() < 1e-3 && (v[1] - 2.0).abs() < 2e-3,
        "{v:?}"
    );
    assert_eq!(v[2], 40.0);
}

#[test]
fn an_acceleration_runs_drive_work_drives_the_force_mode_along_the_same_path() {
    // The reverse: the default V2 trapezoid (1 m/s^2 to 2 m/s over 12 m, payload swinging, the
    // default flexible frame) run with its acceleration prescribed; the mean force of each step
    // along the beam, its work over its travel (trolley.work / trolley.s), is given to the force
    // mode, which has no other hold on the trolley: over the 8 s move it must follow the same
    // path and swing. (drive.trolleyForce is the force's X component, docs/specification.md §8; along the
    // sagging beam the payload's weight adds f . N'^T q, about 4 N at mid-span, which an
    // open-loop force run would integrate into a drift of 0.6 m in 10 s. At rest at the end
    // the trolley is in neutral equilibrium: any error of the holding force moves it.)
    let mut p = CraneParameters::default();
    p.gantry.mode = MotionMode::None;
    p.solver.dt = 0.001;
    let (h, n) = (0.001, 8000);
    let prescribed = run(&p, h, n, |_| CraneInputs::default());
    let mut q = p;
    q.trolley.mode = MotionMode::Force;
    let traction = |k: usize| {
        let (a, b) = (&prescribed[k], &prescribed[k + 1]);
        if b.trolley_s != a.trolley_s {
            (b.trolley_work - a.trolley_work) / (b.trolley_s - a.trolley_s)
        } else {
            0.5 * (a.drive_trolley_force + b.drive_trolley_force)
        }
    };
    let forced = run(&q, h, n, |k| pushed(traction(k)));
    let (mut ds, mut dx, mut dz): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for (a, b) in prescribed.iter().zip(&forced) {
        ds = ds.max((a.trolley_s - b.trolley_s).abs());
        dx = dx.max((a.payload_x - b.payload_x).abs());
        dz = dz.max((a.midspan_z - b.midspan_z).abs());
    }
    let last = forced.last().unwrap();
    println!(
        "acceleration -> force: |ds| {ds:.2e} m, |dx_P| {dx:.2e} m, |dz_C| {dz:.2e} m; the \
         force run arrives at s = {:.6} m, v = {:.2e} m/s",
        last.trolley_s, last.trolley_v
    );
    assert!(ds < 1e-3 && dx < 1e-3 && dz < 1e-5, "{ds} {dx} {dz}");
}
