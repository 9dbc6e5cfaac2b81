//! The coupled crane model: moving-mass statics and dynamics, stability with heavy masses,
//! planar decoupling, and exact state snapshots (issue 3 checks 4, 5, 7, 8).

mod support;

use gantry_crane_model::parameters::{DriveProfile, MotionMode};
use gantry_crane_model::structure::section::{Material, Section};
use gantry_crane_model::structure::structures::{straight_beam, BeamSupports};
use gantry_crane_model::{Crane, CraneParameters, CraneState};
use support::scenarios::{braking_mass, planar_without_gantry, run};

#[test]
fn at_rest_the_supports_carry_trolley_and_payload_weight_exactly() {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::None;
    p.trolley.start = 4.4;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
    let mut crane = Crane::new(&p).unwrap();
    let weight = (p.trolley_mass + p.payload.mass) * p.gravity;
    for _ in 0..50 {
        let o = crane.outputs();
        assert!(
            (o.base_rz - weight).abs() < 1e-9 * weight,
            "R_z = {}",
            o.base_rz
        );
        assert!(o.base_rx.abs() < 1e-9 * weight && o.base_ry.abs() < 1e-9 * weight);
        assert!((o.cable_tension - p.payload.mass * p.gravity).abs() < 1e-9 * weight);
        crane.do_step(0.01).unwrap();
    }
}

#[test]
fn a_slow_trolley_follows_the_static_influence_line() {
    // V = 0.2 m/s, accel 0.05 m/s^2, no payload: quasi-static, so z_C(s) is the influence line.
    let mut p = planar_without_gantry();
    p.payload.mass = 0.0;
    p.trolley_mass = 500.0;
    p.trolley = DriveProfile {
        max_speed: 0.2,
        acceleration: 0.05,
        deceleration: 0.05,
        ..p.trolley
    };
    let history = run(&p, 64.0, 0.1);
    let influence = |s: f64| {
        let mut q = p;
        q.trolley.mode = MotionMode::None;
        q.trolley.start = s;
        Crane::new(&q).unwrap().outputs().midspan_z
    };
    let peak = influence(6.0).abs();
    let mut worst: f64 = 0.0;
    for (_, o) in history.iter().step_by(20) {
        worst = worst.max((o.midspan_z - influence(o.trolley_s)).abs());
    }
    println!(
        "largest departure from the influence line: {:.3e} of the peak",
        worst / peak
    );
    // Measured 5.6e-5 of the peak (what the slow move's inertia leaves): held to 2e-4.
    assert!(worst < 2e-4 * peak);
}

#[test]
fn after_the_braking_mass_stops_z_c_settles_to_the_static_deflection() {
    // Paper fig. 8 (500 kg at 9 m/s, braking to rest at L/2): 10 s after the stop z_C is the
    // static mid-span deflection: measured within 1.6e-5 (what the damping leaves of the
    // vibration after 10 s), held to 5e-5.
    let p = braking_mass(500.0);
    let mut crane = Crane::new(&p).unwrap();
    let target = crane.calculated().static_midspan_z;
    let steps = (11.0_f64 / 0.01).round() as usize;
    for _ in 0..steps {
        crane.do_step(0.01).unwrap();
    }
    let z = crane.outputs().midspan_z;
    println!("z_C after 11 s: {z:.6e}, static {target:.6e}");
    assert!(((z - target) / target).abs() < 5e-5, "{z} vs {target}");
}

/// Mid-span dynamic amplification of a mass crossing a simply supported beam at speed
/// parameter a = v / (2 f1 l), with or without the convective terms.
fn moving_mass_amplification(convective: bool) -> f64 {
    let (l, n) = (12.0, 20);
    let (frame, beam) = straight_beam(
        l,
        n,
        Material::STEEL,
        Section::IPE_300,
        BeamSupports::SimplySupported,
        true,
    )
    .unwrap();
    let (e, s, rho) = (2.06e11, Section::IPE_300, 7820.0);
    let f1 =
        std::f64::consts::PI / (2.0 * l * l) * (e * s.inertia_in_plane / (rho * s.area)).sqrt();
    let speed = 0.5 * 2.0 * f1 * l;
    let mass = 0.5 * rho * s.area * l;
    let mut p = planar_without_gantry();
    p.payload.mass = 0.0;
    p.trolley_mass = mass;
    p.damping.ratio = 0.0;
    p.options.convective_terms = convective;
    // Constant speed over the whole span, braking within the last millimetres.
    p.trolley = DriveProfile {
        mode: MotionMode::ConstantSpeedThenStop,
        start: 0.0,
        end: l,
        max_speed: speed,
        acceleration: 1.0,
        deceleration: speed * speed / 0.002,
        start_time: 0.0,
        ..p.trolley
    };
    let crossing = (l - 0.001) / speed;
    p.solver.dt = crossing / 2000.0;
    let mut crane = Crane::on_frame(&p, &frame, &beam).unwrap();
    let w_static = mass * p.gravity * l.powi(3) / (48.0 * e * s.inertia_in_plane);
    let mut peak: f64 = 0.0;
    for _ in 0..2000 {
        crane.do_step(p.solver.dt).unwrap();
        peak = peak.max(-crane.outputs().midspan_z);
    }
    peak / w_static
}

/// The same crossing by an independent method: the beam's first `modes` sine modes (a
/// Galerkin solution of the Euler-Bernoulli beam under a moving mass), integrated by RK4. With the
/// convective terms, the mass's vertical acceleration is the total derivative of w(vt, t):
/// w_tt + 2 v w_xt + v^2 w_xx; without, w_tt only. Returns the mid-span peak over the static
/// deflection of the mass at mid-span, as `moving_mass_amplification`. The beam is weightless
/// (mass without weight), as the FE beam of `straight_beam` is loaded by the moving mass alone.
fn modal_moving_mass_amplification(convective: bool, modes: usize) -> f64 {
    use std::f64::consts::PI;
    let (l, e, s, rho, g) = (12.0, 2.06e11, Section::IPE_300, 7820.0, 9.81);
    let (ei, rho_a) = (e * s.inertia_in_plane, rho * s.area);
    let f1 = PI / (2.0 * l * l) * (ei / rho_a).sqrt();
    let (v, mass) = (0.5 * 2.0 * f1 * l, 0.5 * rho_a * l);
    let m0 = rho_a * l / 2.0;
    let k = |n: usize| (n + 1) as f64 * PI / l;
    let omega2: Vec<f64> = (0..modes).map(|n| ei / rho_a * k(n).powi(4)).collect();
    let mut q = vec![0.0; modes];
    let mut qd = vec![0.0; modes];
    let crossing = (l - 0.001) / v;
    let steps = 40_000;
    let dt = crossing / steps as f64;
    let midspan = |q: &[f64]| {
        (0..modes)
            .map(|n| q[n] * (k(n) * l / 2.0).sin())
            .sum::<f64>()
    };
    // q'' at time t from (q, q'): (M0 I + m phi phi^T) q'' = f, by Sherman-Morrison.
    let accel = |t: f64, q: &[f64], qd: &[f64]| -> Vec<f64> {
        let x = v * t;
        let phi: Vec<f64> = (0..modes).map(|n| (k(n) * x).sin()).collect();
        let convected = if convective {
            (0..modes)
                .map(|n| {
                    2.0 * v * k(n) * (k(n) * x).cos() * qd[n] - v * v * k(n).powi(2) * phi[n] * q[n]
                })
                .sum::<f64>()
        } else {
            0.0
        };
        let f: Vec<f64> = (0..modes)
            .map(|n| mass * phi[n] * (g - convected) - m0 * omega2[n] * q[n])
            .collect();
        let pf: f64 = phi.iter().zip(&f).map(|(p, f)| p * f).sum();
        let pp: f64 = phi.iter().map(|p| p * p).sum();
        let c = mass * pf / (m0 + mass * pp);
        (0..modes).map(|n| (f[n] - c * phi[n]) / m0).collect()
    };
    let mut peak = midspan(&q);
    for step in 0..steps {
        let t = step as f64 * dt;
        let axpy = |a: &[f64], b: &[f64], h: f64| -> Vec<f64> {
            a.iter().zip(b).map(|(a, b)| a + h * b).collect()
        };
        let k1 = (qd.clone(), accel(t, &q, &qd));
        let (q2, qd2) = (axpy(&q, &k1.0, dt / 2.0), axpy(&qd, &k1.1, dt / 2.0));
        let k2 = (qd2.clone(), accel(t + dt / 2.0, &q2, &qd2));
        let (q3, qd3) = (axpy(&q, &k2.0, dt / 2.0), axpy(&qd, &k2.1, dt / 2.0));
        let k3 = (qd3.clone(), accel(t + dt / 2.0, &q3, &qd3));
        let (q4, qd4) = (axpy(&q, &k3.0, dt), axpy(&qd, &k3.1, dt));
        let k4 = (qd4.clone(), accel(t + dt, &q4, &qd4));
        for n in 0..modes {
            q[n] += dt / 6.0 * (k1.0[n] + 2.0 * k2.0[n] + 2.0 * k3.0[n] + k4.0[n]);
            qd[n] += dt / 6.0 * (k1.1[n] + 2.0 * k2.1[n] + 2.0 * k3.1[n] + k4.1[n]);
        }
        peak = peak.max(midspan(&q));
    }
    peak / (mass * g * l.powi(3) / (48.0 * ei))
}

#[test]
fn a_moving_mass_amplifies_as_the_modal_solution_and_more_with_convective_terms() {
    // Speed parameter 0.5, mass ratio m / (rho A l) = 0.5. The moving force gives 1.705
    // (Fryba's series; model/tests/moving_force.rs checks it); the moving mass more, the more
    // with the convective terms (the mass follows the beam's curvature at speed v).
    //
    // The modal reference: with the convective terms 48 modes agree with 96 to 1e-6. Without
    // them the series converges as 1/N (1.8805, 1.8904, 1.8954, 1.8980 at 12, 24, 48, 96
    // modes: the mass feels the beam only through w_tt, a point load's slowly converging
    // series), so its limit is extrapolated from 48 and 96 modes. Measured: the FE beam (20
    // elements) within 1.5e-5 with and 4.3e-3 without (its own 1/N error): held to 1e-4 and
    // 1e-2.
    let with = moving_mass_amplification(true);
    let without = moving_mass_amplification(false);
    let modal_with = modal_moving_mass_amplification(true, 48);
    let modal_without = 2.0 * modal_moving_mass_amplification(false, 96)
        - modal_moving_mass_amplification(false, 48);
    println!(
        "mid-span amplification: moving mass {with:.5} with convective terms (modal {modal_with:.5}), \
         {without:.5} without (modal, extrapolated {modal_without:.5}); moving force 1.705"
    );
    assert!(without > 1.705 && with > without, "{with} {without}");
    assert!(
        (with / modal_with - 1.0).abs() < 1e-4,
        "{with} vs {modal_with}"
    );
    assert!(
        (without / modal_without - 1.0).abs() < 1e-2,
        "{without} vs {modal_without}"
    );
}

#[test]
fn ten_times_heavier_trolley_and_payload_stay_stable_and_converge() {
    let mut p = CraneParameters::default();
    p.trolley_mass *= 10.0;
    p.payload.mass *= 10.0;
    let mut crane = Crane::new(&p).unwrap();
    let mut peak: f64 = 0.0;
    for _ in 0..6000 {
        crane.do_step(0.01).unwrap();
        let o = crane.outputs();
        assert!(
            !o.flag_not_converged,
            "coupling did not converge at t = {}",
            crane.time()
        );
        peak = peak.max(o.midspan_z.abs());
    }
    let statics = crane.calculated().static_midspan_z.abs();
    println!("10x masses, 60 s: peak |z_C| {peak:.4e} (static at mid-span {statics:.4e})");
    // The move is slow against the frame's periods: the peak is the static deflection, with no
    // dynamic amplification (measured 0.9987 of it). Held within 5 %.
    assert!(
        (peak / statics - 1.0).abs() < 0.05,
        "peak {peak} vs static {statics}"
    );
}

#[test]
fn without_gantry_motion_or_y_swing_every_y_output_is_exactly_zero() {
    // The 3D frame is symmetric about its plane: in-plane loads excite no out-of-plane DOF.
    let mut p = CraneParameters::default();
    p.gantry.mode = MotionMode::None;
    for (_, o) in run(&p, 10.0, 0.01) {
        let ys = [
            o.midspan_y,
            o.midspan_lateral_moment,
            o.payload_theta_y,
            o.payload_y,
            o.contact_fy,
            o.base_ry,
            o.drive_gantry_force,
        ];
        assert!(ys.iter().all(|&v| v == 0.0), "{ys:?}");
    }
}

#[test]
fn a_restored_snapshot_replays_bit_for_bit_also_through_bytes_and_in_another_crane() {
    let p = CraneParameters::default();
    let mut a = Crane::new(&p).unwrap();
    for _ in 0..347 {
        a.do_step(0.01).unwrap();
    }
    let snap = a.save_state();
    let bytes = snap.to_bytes();
    let mut original = Vec::new();
    for _ in 0..300 {
        a.do_step(0.01).unwrap();
        original.push(*a.outputs());
    }
    let mut b = Crane::new(&p).unwrap();
    b.restore_state(&CraneState::from_bytes(&bytes).unwrap())
        .unwrap();
    a.restore_state(&snap).unwrap();
    for o in &original {
        a.do_step(0.01).unwrap();
        b.do_step(0.01).unwrap();
        assert_eq!(a.outputs(), o);
        assert_eq!(b.outputs(), o);
    }
    // Truncated, extended or foreign blobs are errors, not crashes.
    assert!(CraneState::from_bytes(&bytes[..bytes.len() - 3]).is_err());
    let mut longer = bytes.clone();
    longer.push(0);
    assert!(CraneState::from_bytes(&longer).is_err());
    let mut other = p;
    other.payload.mass = 300.0;
    let mut c = Crane::new(&other).unwrap();
    assert!(c
        .restore_state(&CraneState::from_bytes(&bytes).unwrap())
        .is_err());
}

#[test]
fn a_step_too_coarse_for_the_swing_and_the_hoist_stop_are_logged_once() {
    // Cable hoisted in from 1.2 m at 0.1 m/s to the 0.5 m minimum: the swing period
    // 2 pi sqrt(r/g) falls from 2.2 s to 1.42 s, below 10 dt = 1.5 s for dt = 0.15 s.
    let mut p = CraneParameters::default();
    p.hoist.length0 = 1.2;
    p.hoist.rate0 = -0.1;
    p.solver.dt = 0.15;
    let mut crane = Crane::new(&p).unwrap();
    let mut events = crane.take_events();
    for _ in 0..200 {
        crane.do_step(0.15).unwrap();
        events.extend(crane.take_events());
    }
    let coarse = events
        .iter()
        .filter(|e| e.message.contains("swing period"))
        .count();
    let stopped = events
        .iter()
        .filter(|e| e.message.contains("minimum length"))
        .count();
    assert_eq!((coarse, stopped), (1, 1), "{events:#?}");
    assert!(crane.outputs().flag_min_length);
    assert_eq!(crane.outputs().hoist_length, 0.5);
}
