//! The drive train's physics: the envelope, the four quadrants, the energy balance, the I²t
//! derating, the reflected mass, the brake and the cross-parameter checks.

use super::*;
use proptest::prelude::*;

fn trolley() -> AxisParameters {
    AxisParameters::default_of(Axis::Trolley)
}

fn at(torque_demand: f64, speed: f64) -> AxisInputs {
    AxisInputs {
        torque_demand,
        speed,
        brake: 0.0,
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

#[test]
fn the_start_values_are_the_example_cranes() {
    let p = Parameters::default();
    let t = p.trolley;
    // 2 m/s (the controller's fastest trolley profile x 2) is below base speed: 150 rad/s.
    assert!((t.motor_speed(2.0) - 150.0).abs() < 1e-12 && 150.0 < t.base_speed);
    // Peak force (motoring) 540 N accelerates 10 kg + 400 kg payload + the reflected 14 kg
    // at more than 1 m/s^2.
    let peak_force = t.efficiency_motoring * t.peak_torque * t.gear_ratio / t.radius;
    assert!(
        peak_force / (410.0 + t.reflected_mass()) > 1.0,
        "{peak_force}"
    );
    // The gantry: 1.2 m/s at 150 rad/s, 0.3 m/s^2 for a 3.5 t portal + 400 kg payload at
    // peak.
    let g = p.gantry;
    assert!((g.motor_speed(1.2) - 150.0).abs() < 1e-12);
    let gantry_peak = g.efficiency_motoring * g.peak_torque * g.gear_ratio / g.radius;
    assert!(
        gantry_peak / (3900.0 + g.reflected_mass()) > 0.3,
        "{gantry_peak}"
    );
    // The hoist holds 400 kg continuously at rated torque and lifts at 0.5 m/s below base
    // speed.
    let h = p.hoist;
    let weight = 400.0 * 9.81;
    assert!(h.efficiency_motoring * h.rated_force() > weight * 1.1);
    assert!((h.motor_speed(0.5) - 150.0).abs() < 1e-12);
    let mut d = DriveTrain::new();
    d.initialize().unwrap();
    d.do_step(0.01).unwrap();
}

#[test]
fn the_envelope_is_constant_torque_then_constant_power_and_no_motoring_past_max_speed() {
    let p = trolley();
    let (base, peak) = (p.base_speed, p.peak_torque);
    for w in [0.0, 1.0, 100.0, base] {
        assert_eq!(p.torque_limit(w, 1.0, false), peak);
        assert_eq!(p.torque_limit(-w, 1.0, false), peak);
    }
    for w in [base * 1.01, 200.0, 250.0, p.max_speed] {
        let limit = p.torque_limit(w, 1.0, false);
        assert!(close(limit * w, peak * base, 1e-14), "{w}: {limit}");
        // And the same with rated torque when derated.
        let rated = p.torque_limit(w, 1.0, true);
        assert!(close(rated * w, p.rated_torque * base, 1e-14));
    }
    // Past max speed: no torque pushing further, braking torque on the power curve.
    let w = p.max_speed * 1.1;
    assert_eq!(p.torque_limit(w, 1.0, false), 0.0);
    assert_eq!(p.torque_limit(-w, -1.0, false), 0.0);
    assert!(close(
        p.torque_limit(w, -1.0, false) * w,
        peak * base,
        1e-14
    ));
    // The demand is clamped to the envelope.
    let speed = 300.0 * p.radius / p.gear_ratio; // 300 rad/s
    let op = p.operate(&at(100.0, speed), false, &BrakeState::default());
    assert!(op.limited && close(op.torque * 300.0, peak * base, 1e-12));
}

#[test]
fn four_quadrants_power_flows_the_right_way() {
    let p = trolley();
    let k = p.gear_ratio / p.radius;
    let (em, er) = (p.efficiency_motoring, p.efficiency_regenerating);
    // (demand, speed, motoring)
    for (t, v, motoring) in [
        (3.0, 1.0, true),   // forward motoring
        (-3.0, -1.0, true), // reverse motoring
        (-3.0, 1.0, false), // forward braking, regenerating
        (3.0, -1.0, false), // reverse braking, regenerating
    ] {
        let op = p.operate(&at(t, v), false, &BrakeState::default());
        assert_eq!(op.torque, t);
        assert!(op.force.signum() == t.signum(), "{t} {v}");
        assert!(close(op.motor_speed, v * k, 1e-15));
        assert!(close(op.electrical_power, t * v * k, 1e-15));
        assert!(close(op.mechanical_power, op.force * v, 1e-15));
        if motoring {
            assert!(close(op.force, em * t * k, 1e-15));
            assert!(op.electrical_power >= 0.0);
            // P_axis = η_m P_el.
            assert!(close(op.mechanical_power, em * op.electrical_power, 1e-14));
        } else {
            assert!(close(op.force, t * k / er, 1e-15));
            assert!(op.electrical_power < 0.0 && op.mechanical_power < 0.0);
            // P_el = η_r P_axis: less comes back than the crane gives.
            assert!(close(op.electrical_power, er * op.mechanical_power, 1e-14));
        }
    }
}

#[test]
fn near_standstill_the_efficiency_blends_so_the_force_is_continuous_in_the_speed() {
    let p = trolley();
    let k = p.gear_ratio / p.radius;
    let band = EFFICIENCY_BLEND * p.base_speed / k; // 0.063 m/s
    let (em, er) = (p.efficiency_motoring, p.efficiency_regenerating);
    let force = |v: f64| p.operate(&at(3.0, v), false, &BrakeState::default()).force;
    // The full efficiencies from the band's edges on, no loss at standstill.
    assert!(close(force(band), em * 3.0 * k, 1e-12));
    assert!(close(force(-band), 3.0 * k / er, 1e-12));
    assert!(close(force(0.0), 3.0 * k, 1e-15));
    assert!(close(force(0.5 * band), 0.5 * (1.0 + em) * 3.0 * k, 1e-12));
    // Continuous: across the band a small change of speed makes a small change of force.
    let steps: Vec<f64> = (-200..=200)
        .map(|i| 1.5 * band * i as f64 / 200.0)
        .collect();
    let worst = steps
        .windows(2)
        .map(|w| (force(w[1]) - force(w[0])).abs())
        .fold(0.0, f64::max);
    let jump = 3.0 * k * (1.0 / er - em);
    assert!(worst < 0.02 * jump, "{worst} of {jump}");
    // Still a loss both ways inside the band.
    for &v in &steps {
        let op = p.operate(&at(3.0, v), false, &BrakeState::default());
        assert!(op.mechanical_power <= op.electrical_power + 1e-12, "{v}");
    }
}

#[test]
fn peak_torque_lasts_tau_ln_p2_over_p2_minus_1_then_rated_then_it_recovers() {
    let mut d = DriveTrain::new();
    let p = &mut d.parameters.trolley;
    p.thermal_time_constant = 10.0;
    let (rated, peak, tau) = (p.rated_torque, p.peak_torque, p.thermal_time_constant);
    d.inputs.trolley = at(100.0, 0.0); // at standstill: the whole peak torque
    d.initialize().unwrap();
    let h = 1e-3;
    let pp = peak / rated;
    let predicted = tau * (pp * pp / (pp * pp - 1.0)).ln(); // 2.877 s
    let mut t_derated = None;
    for k in 1..=6000 {
        let before = d.axis_outputs(Axis::Trolley).motor_torque;
        d.do_step(h).unwrap();
        let now = d.axis_outputs(Axis::Trolley);
        if before == peak && now.motor_torque == rated {
            t_derated = Some(k as f64 * h);
        }
        assert!(now.torque_limited);
    }
    let t = t_derated.expect("derated");
    assert!((t - predicted).abs() <= 1.5 * h, "{t} vs {predicted}");
    // At rated torque it stays derated: θ holds at 1, no chatter.
    let o = d.axis_outputs(Axis::Trolley);
    assert_eq!(o.motor_torque, rated);
    assert!((o.thermal_state - 1.0).abs() < 1e-3, "{}", o.thermal_state);
    // Released: it cools exponentially and the peak returns below 1 - hysteresis, after
    // τ ln(1 / 0.95) = 0.513 s.
    let theta0 = o.thermal_state;
    d.inputs.trolley.torque_demand = 0.0;
    let mut t_back = None;
    for k in 1..=2000 {
        d.do_step(h).unwrap();
        let s = d.state(Axis::Trolley);
        let expected = theta0 * (-(k as f64) * h / tau).exp();
        assert!(close(s.thermal, expected, 1e-12));
        if !s.derated && t_back.is_none() {
            t_back = Some(k as f64 * h);
        }
    }
    let back = tau * (theta0 / (1.0 - THERMAL_HYSTERESIS)).ln();
    assert!(
        (t_back.unwrap() - back).abs() <= 1.5 * h,
        "{t_back:?} {back}"
    );
    d.inputs.trolley.torque_demand = 100.0;
    assert_eq!(d.axis_outputs(Axis::Trolley).motor_torque, peak);
}

#[test]
fn the_reflected_mass_stores_the_rotating_parts_kinetic_energy() {
    let p = trolley();
    // (0.002 + 0.0005) 7.5^2 / 0.1^2 = 14.0625 kg.
    assert!(close(p.reflected_mass(), 14.0625, 1e-14));
    for v in [0.3, 1.0, 2.0] {
        let w = p.motor_speed(v);
        let rotating = 0.5 * (p.rotor_inertia + p.gear_inertia) * w * w;
        assert!(close(rotating, 0.5 * p.reflected_mass() * v * v, 1e-14));
    }
    assert!(close(trolley().rated_force(), 300.0, 1e-14));
    let h = AxisParameters::default_of(Axis::Hoist);
    assert!(close(
        h.reflected_mass(),
        0.005 * 45.0 * 45.0 / 0.0225,
        1e-14
    )); // 450 kg
}

/// A mass `m` (with the reflected mass) under a constant load `-w` (the payload's weight,
/// hoisting up positive) and the hoist's force, stepped at `h` as a Jacobi master couples them:
/// the force the mass feels over a step is the drive train's output after its previous step,
/// made from the speed of the step before (two steps late). Returns (position, speed).
fn hoist_on_load(d: &mut DriveTrain, m: f64, w: f64, h: f64, steps: usize) -> (f64, f64) {
    hoist_on_load_from(d, m, w, h, steps, 0.0)
}

/// [`hoist_on_load`] from speed `v0`.
fn hoist_on_load_from(
    d: &mut DriveTrain,
    m: f64,
    w: f64,
    h: f64,
    steps: usize,
    v0: f64,
) -> (f64, f64) {
    hoist_on_load_stepped(d, m, w, std::iter::repeat_n(h, steps), v0)
}

/// [`hoist_on_load`] over the communication steps `steps`, from speed `v0`.
fn hoist_on_load_stepped(
    d: &mut DriveTrain,
    m: f64,
    w: f64,
    steps: impl Iterator<Item = f64>,
    v0: f64,
) -> (f64, f64) {
    let (mut x, mut v) = (0.0, v0);
    let mut force = d.axis_outputs(Axis::Hoist).force;
    for h in steps {
        d.inputs.hoist.speed = v;
        let a = (force - w) / m;
        x += v * h + 0.5 * a * h * h;
        v += a * h;
        d.do_step(h).unwrap();
        force = d.axis_outputs(Axis::Hoist).force;
    }
    (x, v)
}

#[test]
fn the_brake_holds_a_load_below_its_capacity_at_the_stiffness_the_step_allows() {
    let p = AxisParameters::default_of(Axis::Hoist);
    let m = 400.0 + p.reflected_mass();
    let w = 400.0 * 9.81;
    for (h, travel) in [(1e-2, 8.72e-3), (1e-3, 0.4905e-3), (1e-4, 0.4905e-3)] {
        let mut d = DriveTrain::new();
        d.inputs.hoist.brake = 1.0;
        d.inputs.hoist.torque_demand = 20.0; // ignored while braked
        d.initialize().unwrap();
        let (k, c) = p.brake_gains(h);
        // 20 s: settled, held W / k below where it gripped, and not creeping.
        let (x, v) = hoist_on_load(&mut d, m, w, h, (20.0 / h) as usize);
        assert!(close(x, -w / k, 1e-6), "h = {h}: {x} vs {}", -w / k);
        assert!((x + travel).abs() < 1e-3 * travel, "h = {h}: {x}");
        assert!(v.abs() < 1e-9, "h = {h}: creeps at {v}");
        assert!(c <= 2.0 * (k * p.reflected_mass()).sqrt() * (1.0 + 1e-12));
        let o = d.axis_outputs(Axis::Hoist);
        assert!(close(o.force, w, 1e-6) && o.motor_torque == 0.0 && !o.torque_limited);
        assert_eq!(o.electrical_power, 0.0);
        assert_eq!(d.state(Axis::Hoist).energy_drawn, 0.0);
        // What the brake took is the load's fall W x (its spring keeps ½ k x², its damper
        // the rest), up to the coupling's delay: its work counts its force on the speed it
        // was given, which the mass felt two steps later: first order in h (measured 19 %,
        // 2.6 % and 0.17 % at 10, 1 and 0.1 ms).
        let work = d.state(Axis::Hoist).work;
        let error = (work / (w * x) - 1.0).abs();
        assert!(
            work < 0.0 && error < 30.0 * h,
            "h = {h}: work {work} vs W x = {}",
            w * x
        );
    }
}

#[test]
fn the_brake_holds_through_uneven_communication_steps() {
    // Steps jittered between 2 and 18 ms, short and long in turn. A force made with the gains
    // of a short step but held over a long one would be too stiff (the brake let the load
    // fall 2.9 m so); the brake keeps the gains of the longest step so far, and holds still.
    // Its spring carries W, built up at the stiffnesses of the steps on the way: the load
    // sits at most W / k(h_max) below where the brake gripped (measured 27.8 of 28.3 mm).
    let p = AxisParameters::default_of(Axis::Hoist);
    let (m, w) = (400.0 + p.reflected_mass(), 400.0 * 9.81);
    let mut d = DriveTrain::new();
    d.inputs.hoist.brake = 1.0;
    d.initialize().unwrap();
    let jitter: Vec<f64> = (0..4000)
        .map(|k| 0.01 + 0.008 * (0.7 * k as f64).sin())
        .collect();
    let longest = jitter.iter().cloned().fold(0.0, f64::max);
    let (x, v) = hoist_on_load_stepped(&mut d, m, w, jitter.into_iter(), 0.0);
    let sag = w / p.brake_gains(longest).0;
    assert!(x < 0.0 && x >= -sag * (1.0 + 1e-9), "{x} vs {}", -sag);
    assert!(v.abs() < 1e-9, "{v}");
    assert!(close(d.axis_outputs(Axis::Hoist).force, w, 1e-6));
}

#[test]
fn a_brake_below_the_load_slides_at_its_capacity_and_releasing_lets_go() {
    let p = AxisParameters::default_of(Axis::Hoist);
    let m = 400.0 + p.reflected_mass();
    let w = 400.0 * 9.81;
    // Applied at 0.4 its capacity (3200 N) is less than the weight: the load slides down at
    // (W - 3200 N) / m against the capacity, at 1 ms and at 10 ms.
    for h in [1e-3, 1e-2] {
        let mut d = DriveTrain::new();
        d.inputs.hoist.brake = 0.4;
        d.initialize().unwrap();
        // (The spring first takes up its travel to the capacity, 3200 N / k.)
        let (_, v1) = hoist_on_load(&mut d, m, w, h, (0.5 / h) as usize);
        let (_, v2) = hoist_on_load_from(&mut d, m, w, h, (0.5 / h) as usize, v1);
        let slide = (v2 - v1) / 0.5;
        let expected = -(w - 3200.0) / m;
        assert!(
            (slide - expected).abs() < 1e-6 * expected.abs(),
            "h = {h}: {slide} vs {expected}"
        );
        assert!(close(d.axis_outputs(Axis::Hoist).force, 3200.0, 1e-12));
        // Released, the brake lets go: its spring keeps no force.
        d.inputs.hoist.brake = 0.0;
        d.do_step(h).unwrap();
        assert_eq!(d.state(Axis::Hoist).brake.spring_force, 0.0);
    }
}

#[test]
fn the_brakes_gains_are_bounded_by_its_travel_and_by_the_step() {
    let p = AxisParameters::default_of(Axis::Hoist);
    let m = p.reflected_mass();
    // Small steps: the physical travel (8000 N over 1 mm) and critical damping.
    let (k, c) = p.brake_gains(1e-4);
    assert!(close(k, 8e6, 1e-15) && close(c, 2.0 * (k * m).sqrt(), 1e-15));
    // 10 ms: what the coupling carries.
    let (k, c) = p.brake_gains(1e-2);
    assert!(close(k * 1e-4 / m, BRAKE_COUPLING_STIFFNESS, 1e-12));
    assert!(close(c * 1e-2 / m, BRAKE_COUPLING_DAMPING, 1e-12));
    // No reflected mass: the mass the brake holds against gravity instead.
    let bare = AxisParameters {
        rotor_inertia: 0.0,
        gear_inertia: 0.0,
        ..p
    };
    let (k, _) = bare.brake_gains(1e-2);
    assert!(close(
        k * 1e-4 / (8000.0 / 9.81),
        BRAKE_COUPLING_STIFFNESS,
        1e-12
    ));
}

#[test]
fn bad_cross_parameter_values_are_refused_naming_the_variable_and_range() {
    let mut d = DriveTrain::new();
    d.parameters.gantry.peak_torque = 5.0;
    let e = d.initialize().unwrap_err();
    assert!(
        e.starts_with("gantry.peakTorque = 5 is below gantry.ratedTorque = 8")
            && e.contains("gantry.peakTorque in [8, 1000000]"),
        "{e}"
    );
    let mut d = DriveTrain::new();
    d.parameters.hoist.max_speed = 100.0;
    let e = d.initialize().unwrap_err();
    assert!(
        e.starts_with("hoist.maxSpeed = 100 is below hoist.baseSpeed = 157")
            && e.contains("hoist.maxSpeed in [157, 100000]"),
        "{e}"
    );
    assert_eq!(
        DriveTrain::new().do_step(0.01).unwrap_err(),
        "the drive train is not initialized"
    );
    let mut d = DriveTrain::new();
    d.parameters.dt = 1e-6;
    d.initialize().unwrap();
    assert!(d
        .do_step(1e3)
        .unwrap_err()
        .contains("drivetrain.dt = 0.000001"));
}

#[test]
fn a_step_splits_into_internal_steps_and_integrates_held_inputs_exactly() {
    let mut d = DriveTrain::new();
    d.inputs.trolley = at(3.0, 1.0);
    d.initialize().unwrap();
    d.do_step(0.0105).unwrap(); // 11 internal steps
    let o = d.axis_outputs(Axis::Trolley);
    assert!(close(o.energy_drawn, o.electrical_power * 0.0105, 1e-13));
    assert!(close(o.work, o.mechanical_power * 0.0105, 1e-13));
    let u = (3.0_f64 / 4.0).powi(2);
    let tau = d.parameters.trolley.thermal_time_constant;
    assert!(close(
        o.thermal_state,
        u * (1.0 - (-0.0105 / tau).exp()),
        1e-12
    ));
    assert!((d.time() - 0.0105).abs() < 1e-15);
    assert_eq!(d.energy_drawn(), o.energy_drawn);
}

proptest! {
    #[test]
    fn the_torque_is_the_demand_cut_to_the_envelope(
        demand in -100.0..100.0f64,
        speed in -6.0..6.0f64,
        derated: bool,
    ) {
        let p = trolley();
        let op = p.operate(&at(demand, speed), derated, &BrakeState::default());
        let t_lim = if derated { p.rated_torque } else { p.peak_torque };
        let w = op.motor_speed.abs();
        // The envelope as the data sheet states it: constant torque to base speed, constant
        // power above, nothing that pushes further past max speed; the torque is the demand
        // where the envelope allows it and the envelope's value where it does not.
        let motoring = demand * op.motor_speed > 0.0;
        let envelope = if w > p.max_speed && motoring {
            0.0
        } else if w <= p.base_speed {
            t_lim
        } else {
            t_lim * p.base_speed / w
        };
        let expected = demand.signum() * demand.abs().min(envelope);
        prop_assert!((op.torque - expected).abs() <= 1e-12 * t_lim, "{} vs {expected}", op.torque);
        prop_assert!((op.limit - envelope).abs() <= 1e-12 * t_lim);
        prop_assert_eq!(op.limited, demand.abs() > op.limit);
        // Losses both ways: motoring P_mech = η_m P_el <= P_el, regenerating
        // P_el = η_r P_mech >= P_mech (both negative).
        prop_assert!(op.mechanical_power <= op.electrical_power + 1e-9);
    }

    #[test]
    fn over_any_cycle_the_losses_are_the_efficiency_shares(
        // Speeds outside the efficiency's blend band (0.063 m/s), where the shares are exact.
        cycle in prop::collection::vec(
            (-10.0..10.0f64, (0.07..3.0f64, any::<bool>()), 0.001..0.05f64),
            1..40,
        ),
    ) {
        let mut d = DriveTrain::new();
        d.initialize().unwrap();
        for &(demand, (speed, reverse), h) in &cycle {
            let speed = if reverse { -speed } else { speed };
            d.inputs.trolley = at(demand, speed);
            d.do_step(h).unwrap();
        }
        let p = d.parameters.trolley;
        let s = *d.state(Axis::Trolley);
        let losses = s.energy_drawn - s.energy_regenerated - s.work;
        prop_assert!(s.energy_drawn >= 0.0 && s.energy_regenerated >= 0.0);
        prop_assert!(losses >= -1e-9, "{losses}");
        // Motoring loses (1 - η_m) of the energy drawn; regenerating (1 - η_r) of the work
        // the crane gives back, W_r = E_r / η_r.
        let expected = (1.0 - p.efficiency_motoring) * s.energy_drawn
            + (1.0 / p.efficiency_regenerating - 1.0) * s.energy_regenerated;
        prop_assert!((losses - expected).abs() <= 1e-9 * (1.0 + s.energy_drawn), "{losses} {expected}");
    }
}

#[test]
fn an_emergency_stop_engages_every_brake_at_full_capacity_and_stops_the_axes() {
    // The trolley coasting at 2 m/s with 410 kg (and its reflected mass) on it, the motors
    // demanding full torque: on the stop the motors give nothing and each brake slides at its
    // capacity against the motion, 600 N on the trolley, to rest in m v / 600 N, and holds.
    let p = AxisParameters::default_of(Axis::Trolley);
    let (m, h) = (410.0 + p.reflected_mass(), 1e-3);
    let mut d = DriveTrain::new();
    d.inputs.trolley.torque_demand = p.peak_torque;
    d.inputs.hoist.torque_demand = 5.0;
    d.initialize().unwrap();
    d.inputs.emergency_stop = true;
    let (mut x, mut v) = (0.0, 2.0);
    let mut force = 0.0;
    let mut rest = None;
    for k in 0..3000 {
        d.inputs.trolley.speed = v;
        d.do_step(h).unwrap();
        let o = d.axis_outputs(Axis::Trolley);
        assert_eq!((o.motor_torque, o.electrical_power), (0.0, 0.0));
        assert!(o.force.abs() <= p.brake_force * (1.0 + 1e-12));
        let a = force / m;
        x += v * h + 0.5 * a * h * h;
        v += a * h;
        force = o.force;
        if rest.is_none() && v.abs() < 1e-3 {
            rest = Some((k + 1) as f64 * h);
        }
    }
    let t_rest = rest.expect("at rest");
    let expected = m * 2.0 / p.brake_force;
    // (the spring first takes up its travel to the capacity: a few steps)
    assert!(
        (t_rest - expected).abs() < 0.02 * expected,
        "{t_rest} vs {expected}"
    );
    // (from 2 m/s the stop distance v0 t / 2 is t in metres)
    assert!(
        v.abs() < 1e-6 && (x - expected).abs() < 0.03 * expected,
        "{x}, {v}"
    );
    // Every axis braked, whatever its brake input; released, the motors drive again.
    for axis in Axis::ALL {
        assert_eq!(d.inputs.in_effect(axis).brake, 1.0);
        assert_eq!(d.inputs.axis(axis).brake, 0.0);
    }
    d.inputs.emergency_stop = false;
    d.do_step(h).unwrap();
    assert_eq!(d.axis_outputs(Axis::Trolley).motor_torque, p.peak_torque);
}
