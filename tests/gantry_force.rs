//! The force-driven gantry (`gantry.mode = 4`, issue 15): the whole portal with trolley and
//! payload moves along the rails under the drive force `gantry.forceIn`, against its own and
//! its drives' inertia (`gantry.driveMass`). Checked against Newton's law for the whole crane,
//! the two-body pendulum along Y, the Y centre of mass when no force drives, and the
//! acceleration mode both ways round.

mod common;

use common::{model_run as run, upward_crossings, vr, LoadCrane, ERROR, OK, WARNING};
use gantry_crane::model::parameters::{MotionMode, PayloadModel};
use gantry_crane::model::{Crane, CraneInputs, CraneOutputs, CraneParameters};

/// Gantry mode 4 on a frame `stiffening` times the default stiffness, trolley at mid-span and
/// hoist still, internal step 1 ms.
fn force_driven(stiffening: f64) -> CraneParameters {
    let mut p = CraneParameters::default();
    p.portal.material.youngs_modulus *= stiffening;
    p.gantry.mode = MotionMode::Force;
    p.trolley.mode = MotionMode::None;
    p.trolley.start = 6.0;
    p.hoist.rate0 = 0.0;
    p.solver.dt = 0.001;
    p
}

fn pushed(force: f64) -> CraneInputs {
    CraneInputs {
        gantry_force: force,
        ..CraneInputs::default()
    }
}

/// The frame's mass, sum of rho A l over its elements [kg].
fn frame_mass(p: &CraneParameters) -> f64 {
    let portal = p.portal.build().unwrap();
    portal
        .frame
        .elements
        .iter()
        .map(|e| e.element.material.density * e.element.section.area * e.element.length)
        .sum()
}

#[test]
fn the_whole_crane_accelerates_as_newton_says_at_one_and_ten_millisecond_steps() {
    // No payload, a rigid frame: a_G = F / (M_frame + m_T + m_dG). At
    // the force's onset only the base and the drives move at once (the frame's consistent
    // mass follows through its stiffness, whose modes no internal step resolves on this
    // frame): a_G rings at the step rate, damped by rho_inf, and the motion settles onto
    // Newton's within the first tenths of a second; checked from 0.5 s on.
    for h in [0.001f64, 0.01] {
        let mut p = force_driven(1e6);
        p.payload.mass = 0.0;
        p.gantry_drive_mass = 200.0;
        let mass = frame_mass(&p) + p.trolley_mass + 200.0;
        let force = 0.5 * mass;
        let n = (2.0 / h).round() as usize;
        let out = run(&p, h, n, |_| pushed(force));
        let a = force / mass;
        let mut worst: f64 = 0.0;
        for (k, o) in out.iter().enumerate().skip(1) {
            let t = k as f64 * h;
            if t < 0.5 {
                continue;
            }
            worst = worst.max((o.gantry_y - 0.5 * a * t * t).abs() / (0.5 * a * t * t));
            worst = worst.max((o.gantry_v - a * t).abs() / (a * t));
        }
        println!("h = {h}: {mass:.1} kg moved, worst relative error of y_G and v_G {worst:.2e}");
        assert!(worst < 1e-5, "{worst}");
    }
}

/// 20 s of free swing along Y from a 0.02 rad angle (10 ms steps), no drive force.
fn swing_freely(p: &CraneParameters) -> Vec<CraneOutputs> {
    let mut p = *p;
    p.payload.initial_angle = [0.0, 0.02];
    run(&p, 0.01, 2000, |_| pushed(0.0))
}

#[test]
fn a_free_gantry_and_its_payload_swing_at_the_two_body_frequency() {
    // The portal rolls back and forth under the swinging payload: omega^2 = (g / r)
    // (1 + m_P / (M_frame + m_T + m_dG)) for small swings.
    for drive_mass in [0.0, 2000.0] {
        let mut p = force_driven(1e6);
        p.payload.model = PayloadModel::Linear;
        p.gantry_drive_mass = drive_mass;
        let out = swing_freely(&p);
        let theta: Vec<f64> = out.iter().map(|o| o.payload_theta_y).collect();
        let c = upward_crossings(&theta, 0.01);
        let measured = (c[c.len() - 1] - c[0]) / (c.len() - 1) as f64;
        let carried = frame_mass(&p) + p.trolley_mass + drive_mass;
        let omega2 = p.gravity / p.hoist.length0 * (1.0 + p.payload.mass / carried);
        let expected = 2.0 * std::f64::consts::PI / omega2.sqrt();
        println!("m_dG = {drive_mass} kg: period {measured:.6} s, two-body {expected:.6} s");
        assert!(
            (measured - expected).abs() < 1e-4 * expected,
            "{measured} {expected}"
        );
    }
}

#[test]
fn with_no_drive_force_the_centre_of_mass_of_the_crane_stays_put() {
    let p = force_driven(1e6);
    let out = swing_freely(&p);
    let carried = frame_mass(&p) + p.trolley_mass;
    let centre = |o: &CraneOutputs| carried * o.gantry_y + p.payload.mass * o.payload_y;
    let drift = out
        .iter()
        .map(|o| (centre(o) - centre(&out[0])).abs())
        .fold(0.0, f64::max)
        / (carried + p.payload.mass);
    let swing = out.iter().map(|o| o.gantry_y.abs()).fold(0.0, f64::max);
    println!("the gantry swung {swing:.2e} m; the centre of mass moved {drift:.2e} m");
    assert!(swing > 1e-3 && drift < 1e-3 * swing, "{swing} {drift}");
}

#[test]
fn the_two_causalities_of_the_gantry_reproduce_each_other() {
    // The default flexible frame and payload, the trolley moving too: a force run that pushes
    // then brakes, its accelerations fed to mode 3 (same path, same drive force), and the
    // default Table 2 profile's drive force fed to mode 4 (same path).
    let mut p = force_driven(1.0);
    p.trolley.mode = MotionMode::Trapezoid;
    p.gantry_drive_mass = 500.0;
    let (h, n) = (0.001, 6000);
    let force = |k: usize| if k < 2000 { 3000.0 } else { -1500.0 };
    let forced = run(&p, h, n, |k| pushed(force(k)));
    let mut q = p;
    q.gantry.mode = MotionMode::Input;
    let driven = run(&q, h, n, |k| CraneInputs {
        gantry_acceleration: (forced[k + 1].gantry_v - forced[k].gantry_v) / h,
        ..CraneInputs::default()
    });
    let (mut dy, mut dz, mut df): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for k in 1..=n {
        dy = dy.max((forced[k].gantry_y - driven[k].gantry_y).abs());
        dz = dz.max((forced[k].midspan_y - driven[k].midspan_y).abs());
        if k > 1 && k != 2000 && k != 2001 {
            let needed = 0.5 * (driven[k].drive_gantry_force + driven[k - 1].drive_gantry_force);
            let drive = p.gantry_drive_mass * (forced[k].gantry_v - forced[k - 1].gantry_v) / h;
            df = df.max((needed + drive - force(k - 1)).abs());
        }
    }
    println!("force -> acceleration: |dy_G| {dy:.2e} m, |dy_C| {dz:.2e} m, |dF| {df:.2e} N");
    assert!(dy < 1e-6 && dz < 1e-6, "{dy} {dz}");
    // The step means of mode 3's force (the trapezoid of its end values): measured 2.7 N off,
    // in the steps right after the start and the 4500 N reversal (6e-4 of the jump). There the
    // force run balances the drive force against the frame's resolved modes (docs/model.md,
    // "At a jump of the forcing") and mode 3 takes the step's mean acceleration; with M's full
    // re-equilibration, which started the unresolved modes ringing in both runs alike, 0.55 N.
    assert!(df < 1e-3 * 4500.0, "{df}");

    // The reverse: Table 2's trapezoid (0.3 m/s^2 to 1.2 m/s over 9.6 m) prescribed; its work
    // per travel each step drives the force mode.
    let mut r = force_driven(1.0);
    r.gantry.mode = MotionMode::Trapezoid;
    let n = 12_000;
    let prescribed = run(&r, h, n, |_| CraneInputs::default());
    r.gantry.mode = MotionMode::Force;
    let traction = |k: usize| {
        let (a, b) = (&prescribed[k], &prescribed[k + 1]);
        if b.gantry_y != a.gantry_y {
            (b.gantry_work - a.gantry_work) / (b.gantry_y - a.gantry_y)
        } else {
            0.5 * (a.drive_gantry_force + b.drive_gantry_force)
        }
    };
    let forced = run(&r, h, n, |k| pushed(traction(k)));
    let (mut dy, mut dx): (f64, f64) = (0.0, 0.0);
    for (a, b) in prescribed.iter().zip(&forced) {
        dy = dy.max((a.gantry_y - b.gantry_y).abs());
        dx = dx.max((a.payload_y - b.payload_y).abs());
    }
    println!("acceleration -> force: |dy_G| {dy:.2e} m, |dy_P| {dx:.2e} m over the 9.6 m move");
    assert!(dy < 1e-3 && dx < 1e-3, "{dy} {dx}");
}

#[test]
fn through_the_fmu_the_drive_force_moves_the_gantry_and_a_misplaced_one_is_warned() {
    let fmu = common::Fmu::load();
    let inst = fmu.instantiate("gantry force");
    let force = vr("gantry.forceIn");
    assert_eq!(inst.set_real(&[force], &[500.0]), WARNING);
    let said = inst.log.take();
    assert!(
        said.len() == 1
            && said[0]
                .text
                .contains("gantry.forceIn = 500 is ignored while gantry.mode = 1"),
        "{said:?}"
    );
    assert_eq!(inst.set_real(&[vr("gantry.driveMass")], &[-1.0]), ERROR);
    inst.expect_error(&["gantry.driveMass = -1 is outside its range"]);
    assert_eq!(inst.set_integer(&[vr("gantry.mode")], &[4]), OK);
    inst.initialize();
    assert_eq!(inst.set_real(&[force], &[f64::INFINITY]), ERROR);
    inst.expect_error(&["gantry.forceIn = inf is not a finite number"]);
    assert_eq!(inst.set_real(&[force], &[2000.0]), OK);
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(inst.do_step(t, 0.001), OK);
        t += 0.001;
    }
    let (status, v) = inst.get_real(&[vr("gantry.v"), vr("drive.gantryForce")]);
    assert_eq!(status, OK);
    assert!(v[0] > 0.0 && v[1] == 2000.0, "{v:?}");
}

#[test]
fn with_every_axis_force_driven_a_saved_state_replays_bit_for_bit() {
    // Trolley, gantry and hoist under their forces; the state saved mid-run (and through its
    // bytes) and restored replays the rest of the run exactly, and a force changed after the
    // restore is a jump like any other.
    let mut p = force_driven(1.0);
    p.trolley.mode = MotionMode::Force;
    p.hoist.mode = gantry_crane::model::parameters::HoistMode::Force;
    p.trolley_drive_mass = 40.0;
    p.gantry_drive_mass = 500.0;
    let weight = p.payload.mass * p.gravity;
    let input = |k: usize| CraneInputs {
        trolley_force: if k < 150 { 200.0 } else { -80.0 },
        gantry_force: 1500.0,
        hoist_force: weight + 100.0,
        ..CraneInputs::default()
    };
    let h = 0.01;
    let mut crane = Crane::new(&p).unwrap();
    let step = |crane: &mut Crane, k: usize| {
        crane.set_inputs(input(k)).unwrap();
        crane.do_step_from(k as f64 * h, h).unwrap();
        *crane.outputs()
    };
    for k in 0..100 {
        step(&mut crane, k);
    }
    let saved = crane.save_state();
    let bytes = saved.to_bytes();
    let first: Vec<CraneOutputs> = (100..300).map(|k| step(&mut crane, k)).collect();
    // Outputs are not in the bytes (they are recomputed at the restore).
    let restored = gantry_crane::model::CraneState::from_bytes(&bytes).unwrap();
    crane.restore_state(&restored).unwrap();
    let again: Vec<CraneOutputs> = (100..300).map(|k| step(&mut crane, k)).collect();
    assert!(first == again, "the replay differs");
    assert!(first.last().unwrap().gantry_v > 0.1);
}

#[test]
fn force_driven_axes_agree_across_communication_steps_from_a_tenth_of_a_millisecond_to_a_second() {
    // Constant forces on all three axes: a master stepping at 0.1 ms, 1 ms, 10 ms, 0.1 s, 1 s
    // or at jittered steps with its own clock's rounding reaches the same state at t = 2 s, to
    // the integration error of the internal steps (1 ms, or the communication step below it).
    let mut p = force_driven(1.0);
    p.trolley.mode = MotionMode::Force;
    p.hoist.mode = gantry_crane::model::parameters::HoistMode::Force;
    p.gantry_drive_mass = 500.0;
    let weight = p.payload.mass * p.gravity;
    let u = CraneInputs {
        trolley_force: 150.0,
        gantry_force: 1200.0,
        hoist_force: weight + 200.0,
        ..CraneInputs::default()
    };
    let end_state = |steps: &[f64]| {
        let mut crane = Crane::new(&p).unwrap();
        crane.set_inputs(u).unwrap();
        let mut t = 0.0;
        for &h in steps {
            crane.do_step_from(t, h).unwrap();
            t += h;
        }
        *crane.outputs()
    };
    let reference = end_state(&[0.001; 2000]);
    let mut jittered = Vec::new();
    let (mut t, mut k) = (0.0f64, 0u32);
    while t < 2.0 - 1e-12 {
        let h = (0.003 + 0.002 * ((k * 7919 % 13) as f64 / 13.0)).min(2.0 - t);
        jittered.push(h);
        t += h;
        k += 1;
    }
    for (name, steps) in [
        ("0.1 ms", vec![1e-4; 20_000]),
        ("10 ms", vec![0.01; 200]),
        ("0.1 s", vec![0.1; 20]),
        ("1 s", vec![1.0; 2]),
        ("jittered", jittered),
    ] {
        let o = end_state(&steps);
        let d = [
            (o.trolley_s - reference.trolley_s).abs(),
            (o.gantry_y - reference.gantry_y).abs(),
            (o.hoist_length - reference.hoist_length).abs(),
            (o.payload_x - reference.payload_x).abs(),
        ];
        let worst = d.iter().cloned().fold(0.0, f64::max);
        println!("{name}: worst difference from the 1 ms run {worst:.2e} m {d:?}");
        assert!(worst < 1e-4, "{name}: {d:?}");
    }
}

mod any_forces {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(12))]

        /// Whatever piecewise-constant forces a master sends the trolley and the gantry, at
        /// whatever communication steps, the drives' work is the crane's energy change plus
        /// the damping's, to 1e-4 of the work moved (clear of the end stops, whose impact the
        /// account does not book).
        #[test]
        fn the_energy_account_balances_under_any_forces_and_steps(
            pieces in proptest::collection::vec(
                (-300.0..300.0f64, -3000.0..3000.0f64, 1e-4..0.05f64, 1usize..40),
                1..12,
            ),
        ) {
            let mut p = force_driven(1.0);
            p.trolley.mode = MotionMode::Force;
            p.trolley_drive_mass = 20.0;
            p.gantry_drive_mass = 300.0;
            let mut crane = Crane::new(&p).unwrap();
            let total = |o: &CraneOutputs| {
                o.energy_kinetic + o.energy_strain + o.energy_potential + o.energy_dissipated
                    - o.trolley_work - o.gantry_work - o.hoist_work
            };
            let power = |o: &CraneOutputs| o.trolley_power.abs() + o.gantry_power.abs();
            let start = total(crane.outputs());
            let (mut t, mut moved, mut stopped) = (0.0, 0.0, false);
            for (trolley, gantry, h, n) in pieces {
                crane.set_inputs(CraneInputs {
                    trolley_force: trolley,
                    gantry_force: gantry,
                    ..CraneInputs::default()
                }).unwrap();
                for _ in 0..n {
                    let before = power(crane.outputs());
                    crane.do_step_from(t, h).unwrap();
                    t += h;
                    moved += 0.5 * h * (before + power(crane.outputs()));
                    stopped |= crane.outputs().flag_end_stop;
                }
            }
            let o = *crane.outputs();
            prop_assume!(!stopped && moved > 1.0);
            let residual = (total(&o) - start).abs();
            prop_assert!(residual < 1e-4 * moved, "{residual} J of {moved} J moved");
        }
    }
}

#[test]
fn a_planar_crane_refuses_a_force_driven_gantry() {
    let mut p = CraneParameters::default();
    p.portal.planar = true;
    p.gantry.mode = MotionMode::Force;
    let e = Crane::new(&p).unwrap_err().to_string();
    assert!(e.contains("gantry.mode"), "{e}");
}
