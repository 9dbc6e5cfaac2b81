//! The energy account (docs/interface.md "Force-causal axes and energy"): in the ground frame the
//! work of the drives equals the change of kinetic + strain + potential energy plus the energy
//! the Rayleigh damping dissipated, for every axis alone and together, in profile and
//! acceleration-input modes, with heavy damping, and through the FMU at a master's 1 ms step.
//! The tolerance is 1e-4 of the work the drives moved (the integral of |power|).

mod common;

use gantry_crane::model::parameters::{HoistMode, MotionMode};
use gantry_crane::model::{Crane, CraneInputs, CraneOutputs, CraneParameters};

use common::{vr, LoadCrane, OK};

/// Drive work, energy change plus dissipation, and the work moved, as the outputs report them.
#[derive(Debug, Default)]
struct Balance {
    work: f64,
    change_plus_dissipated: f64,
    moved: f64,
    dissipated: f64,
    /// The largest residual at any communication point, as a fraction of the work moved.
    worst: f64,
}

fn total_energy(o: &CraneOutputs) -> f64 {
    o.energy_kinetic + o.energy_strain + o.energy_potential
}

fn work(o: &CraneOutputs) -> f64 {
    o.trolley_work + o.gantry_work + o.hoist_work
}

fn power(o: &CraneOutputs) -> f64 {
    o.trolley_power.abs() + o.gantry_power.abs() + o.hoist_power.abs()
}

impl Balance {
    fn error(&self) -> f64 {
        (self.work - self.change_plus_dissipated).abs() / self.moved
    }
}

/// Runs `p` for `duration` at communication step `h`, the inputs at each step from `input(t)`,
/// and checks the balance at every communication point against the work the whole move
/// moved; returns it at the end.
fn run(p: &CraneParameters, duration: f64, h: f64, input: impl Fn(f64) -> CraneInputs) -> Balance {
    let mut crane = Crane::new(p).unwrap();
    let o0 = *crane.outputs();
    assert_eq!(work(&o0), 0.0);
    assert_eq!(o0.energy_potential, 0.0);
    let e0 = total_energy(&o0);
    let mut balance = Balance::default();
    let mut worst = (0.0, 0.0);
    let steps = (duration / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        crane.set_inputs(input(t)).unwrap();
        let before = power(crane.outputs());
        crane.do_step_from(t, h).unwrap();
        let o = *crane.outputs();
        balance.moved += 0.5 * h * (before + power(&o));
        balance.work = work(&o);
        balance.dissipated = o.energy_dissipated;
        balance.change_plus_dissipated = total_energy(&o) - e0 + o.energy_dissipated;
        let residual = (balance.work - balance.change_plus_dissipated).abs();
        if residual > worst.1 {
            worst = (t + h, residual);
        }
    }
    assert!(
        worst.1 < 1e-4 * balance.moved,
        "at t = {:.3} s the balance is off by {:.3e} J, {:.2e} of the {:.1} J moved",
        worst.0,
        worst.1,
        worst.1 / balance.moved,
        balance.moved
    );
    println!(
        "W = {:.4} J, dE + D = {:.4} J, D = {:.4} J, moved {:.1} J: error {:.2e}",
        balance.work,
        balance.change_plus_dissipated,
        balance.dissipated,
        balance.moved,
        balance.error()
    );
    balance.worst = worst.1 / balance.moved;
    balance
}

fn still(p: &mut CraneParameters) {
    p.trolley.mode = MotionMode::None;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
}

fn no_input(_: f64) -> CraneInputs {
    CraneInputs::default()
}

#[test]
fn the_trolley_drives_work_is_the_energy_it_gives_plus_the_damping_s() {
    let mut p = CraneParameters::default();
    still(&mut p);
    p.trolley.mode = MotionMode::Trapezoid;
    let b = run(&p, 20.0, 0.01, no_input);
    assert!(b.moved > 1000.0 && b.dissipated > 0.0, "{b:?}");
}

#[test]
fn the_gantry_drives_work_moves_the_whole_portal_with_trolley_and_payload() {
    let mut p = CraneParameters::default();
    still(&mut p);
    p.gantry.mode = MotionMode::Trapezoid;
    let b = run(&p, 20.0, 0.01, no_input);
    assert!(b.moved > 1000.0, "{b:?}");
}

#[test]
fn over_a_lowering_and_hoisting_cycle_the_hoist_gets_the_payloads_energy_back() {
    // Lower 1 m and hoist it back: r_dd = +-0.2 m/s^2 for 1 s each way, with rests between.
    let mut p = CraneParameters::default();
    still(&mut p);
    p.hoist.mode = HoistMode::Input;
    let cycle = |t: f64| {
        let a = match t {
            t if t < 1.0 => 0.2,
            t if t < 4.0 => 0.0,
            t if t < 5.0 => -0.2,
            t if t < 7.0 => 0.0,
            t if t < 8.0 => -0.2,
            t if t < 11.0 => 0.0,
            t if t < 12.0 => 0.2,
            _ => 0.0,
        };
        CraneInputs {
            hoist_acceleration: a,
            ..CraneInputs::default()
        }
    };
    let b = run(&p, 16.0, 0.01, cycle);
    assert!(b.moved > 3000.0, "{b:?}");
    // Back at its start length and at rest, the payload's potential (m g 1 m = 3924 J down and
    // up again) is back too: the cycle's net work is only what the frame and the swing still
    // hold plus what the damping took, never negative. Measured: 0.0018 J of the 6278 J moved
    // (2.9e-7), 0.0017 J of it dissipated; held below 1e-5 of the work moved.
    let net = b.work;
    println!(
        "hoist cycle: net work {net:.4} J of {:.1} J moved; dissipated {:.4} J",
        b.moved, b.dissipated
    );
    assert!(net > 0.0, "{b:?}");
    assert!(net < 1e-5 * b.moved, "{b:?}");
}

#[test]
fn the_default_scenario_balances_with_every_axis_moving() {
    let b = run(&CraneParameters::default(), 30.0, 0.01, no_input);
    assert!(b.moved > 3000.0, "{b:?}");
}

#[test]
fn acceleration_input_drives_balance_as_profile_drives_do() {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::Input;
    p.gantry.mode = MotionMode::Input;
    let input = |t: f64| {
        let pulse = |from: f64, a: f64| if t >= from && t < from + 2.0 { a } else { 0.0 };
        CraneInputs {
            trolley_acceleration: pulse(0.0, 0.8) + pulse(5.0, -0.8),
            gantry_acceleration: pulse(1.0, 0.3) + pulse(6.0, -0.3),
            hoist_acceleration: 0.0,
            ..CraneInputs::default()
        }
    };
    let b = run(&p, 12.0, 0.01, input);
    assert!(b.moved > 1000.0, "{b:?}");
}

#[test]
fn with_twenty_percent_damping_the_dissipated_energy_closes_the_balance() {
    let mut p = CraneParameters::default();
    p.damping.ratio = 0.2;
    let b = run(&p, 30.0, 0.01, no_input);
    // The damping's share must be far above the tolerance, or this would test nothing.
    assert!(b.dissipated > 20.0 * 1e-4 * b.moved, "{b:?}");
}

/// The largest gap, over a 6 s default run at step h, between each axis' work output and the
/// test's own trapezoid integral of its power output, relative to the work that axis moved.
fn work_against_integrated_power(h: f64) -> [f64; 3] {
    let p = CraneParameters::default();
    let mut crane = Crane::new(&p).unwrap();
    let read = |o: &CraneOutputs| {
        [
            (o.trolley_work, o.trolley_power),
            (o.gantry_work, o.gantry_power),
            (o.hoist_work, o.hoist_power),
        ]
    };
    let mut before = read(crane.outputs());
    let start = before.map(|(w, _)| w);
    let (mut integral, mut moved, mut gap) = ([0.0; 3], [0.0; 3], [0.0f64; 3]);
    let steps = (6.0 / h).round() as usize;
    for k in 0..steps {
        crane.do_step_from(k as f64 * h, h).unwrap();
        let now = read(crane.outputs());
        for axis in 0..3 {
            integral[axis] += 0.5 * h * (before[axis].1 + now[axis].1);
            moved[axis] += (now[axis].0 - before[axis].0).abs();
            gap[axis] = gap[axis].max((now[axis].0 - start[axis] - integral[axis]).abs());
        }
        before = now;
    }
    assert!(
        moved.iter().all(|&m| m > 100.0),
        "an axis did not move: {moved:?}"
    );
    [0, 1, 2].map(|axis| gap[axis] / moved[axis])
}

#[test]
fn the_powers_are_the_rate_of_the_drive_work() {
    // The work outputs are what the energy balance above closes against the crane's energy;
    // the power outputs must be their rate. The test integrates each power by the trapezoid
    // over the communication points; the model integrates it over its internal steps, split at
    // the profiles' corners, where the drive force jumps with the acceleration and so does the
    // power: a trapezoid across a jump is off by O(h), so the gap is first order in h.
    // Measured: 3.0e-5, 5.0e-5, 5.1e-6 of the work moved at 10 ms, 2.2, 2.5 and 2.5 times less
    // at 5 ms (a wrong power would leave a gap of order 1). The jumps are the full m Δa of the
    // carried masses since the restart keeps the frame's unresolved modes quasi-static
    // (docs/model.md); with M's full re-equilibration the frame took part of each jump at once,
    // and the gaps were 1.0e-5, 5.7e-6 and 3.9e-7.
    let coarse = work_against_integrated_power(0.01);
    let fine = work_against_integrated_power(0.005);
    println!(
        "work against the integrated power (trolley, gantry, hoist): {coarse:?} at 10 ms, \
         {fine:?} at 5 ms"
    );
    for axis in 0..3 {
        assert!(coarse[axis] < 1e-4, "{coarse:?}");
        let ratio = coarse[axis] / fine[axis];
        assert!((1.6..3.0).contains(&ratio), "{coarse:?} then {fine:?}");
    }
}

#[test]
fn the_trolley_power_is_along_the_deformed_beam() {
    let p = CraneParameters::default();
    let mut crane = Crane::new(&p).unwrap();
    for k in 0..600 {
        crane.do_step_from(k as f64 * 0.01, 0.01).unwrap();
        let o = crane.outputs();
        // Along the deformed beam rather than along X: they differ by the speed times the
        // contact force's part along the beam's slope (the trolley climbing the deflection),
        // and the slope of this beam stays below 5e-3.
        let along_x = o.drive_trolley_force * o.trolley_v;
        let contact = (o.contact_fx.powi(2) + o.contact_fy.powi(2) + o.contact_fz.powi(2)).sqrt();
        assert!(
            (o.trolley_power - along_x).abs() <= o.trolley_v.abs() * 5e-3 * contact,
            "t = {:.2} s: {} vs {along_x}",
            (k + 1) as f64 * 0.01,
            o.trolley_power
        );
    }
}

#[test]
fn the_account_balances_through_the_fmu_at_a_masters_one_millisecond_step() {
    let fmu = common::Fmu::load();
    let inst = fmu.instantiate("energy");
    inst.initialize();
    let names = [
        "trolley.work",
        "gantry.work",
        "hoist.work",
        "energy.kinetic",
        "energy.strain",
        "energy.potential",
        "energy.dissipated",
        "trolley.power",
        "gantry.power",
        "hoist.power",
    ];
    let refs: Vec<_> = names.iter().map(|n| vr(n)).collect();
    let read = || {
        let (status, v) = inst.get_real(&refs);
        assert_eq!(status, OK);
        v
    };
    let v0 = read();
    let e0 = v0[3] + v0[4] + v0[5];
    let (h, mut t, mut moved) = (0.001, 0.0, 0.0);
    let mut last = v0;
    for _ in 0..12_000 {
        assert_eq!(inst.do_step(t, h), OK);
        t += h;
        let v = read();
        moved += 0.5
            * h
            * (last[7..]
                .iter()
                .chain(&v[7..])
                .map(|p| p.abs())
                .sum::<f64>());
        last = v;
    }
    let work = last[0] + last[1] + last[2];
    let change_plus_dissipated = last[3] + last[4] + last[5] - e0 + last[6];
    let error = (work - change_plus_dissipated).abs() / moved;
    println!("1 ms through the FMU: W = {work:.4} J, dE + D = {change_plus_dissipated:.4} J, error {error:.2e}");
    assert!(moved > 3000.0 && error < 1e-4, "{error:.2e}");
}

#[test]
fn the_account_balances_under_uneven_steps_with_the_masters_own_clock() {
    // Communication steps from 0.3 ms to 27 ms in a pseudo-random order, the time accumulated
    // by the master (with its rounding), over the default scenario's first 12 s.
    let mut crane = Crane::new(&CraneParameters::default()).unwrap();
    let o0 = *crane.outputs();
    let e0 = total_energy(&o0);
    let (mut t, mut seed, mut moved) = (0.0_f64, 0x2545_f491_4f6c_dd1d_u64, 0.0);
    while t < 12.0 {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
        let h = 3e-4 + (seed >> 11) as f64 / (1u64 << 53) as f64 * 0.0267;
        let before = power(crane.outputs());
        crane.do_step_from(t, h).unwrap();
        t += h;
        moved += 0.5 * h * (before + power(crane.outputs()));
    }
    let o = crane.outputs();
    let residual = (work(o) - (total_energy(o) - e0 + o.energy_dissipated)).abs();
    println!(
        "uneven steps: W = {:.4} J, error {:.2e}",
        work(o),
        residual / moved
    );
    assert!(
        moved > 3000.0 && residual < 1e-4 * moved,
        "{residual} of {moved}"
    );
}

#[test]
fn a_force_driven_hoist_balances_its_rope_work_with_the_payloads_energy() {
    // hoist.mode = 2 with the trolley moving: the rope pull swells and eases around the
    // payload's weight; the swing's centripetal pull then pays the cable out (to 16 m), the
    // payload's potential energy going to the rope. hoist.power = F (-r_d).
    let mut p = CraneParameters::default();
    p.gantry.mode = MotionMode::None;
    p.hoist.mode = HoistMode::Force;
    let weight = p.payload.mass * p.gravity;
    let rope = move |t: f64| CraneInputs {
        hoist_force: weight * (1.0 + 0.05 * (2.0 * std::f64::consts::PI * t / 4.0).sin()),
        ..CraneInputs::default()
    };
    let b = run(&p, 16.0, 0.01, rope);
    assert!(b.moved > 2000.0, "{b:?}");
}

#[test]
fn with_a_drum_the_rope_work_also_spins_the_drum() {
    // The force-driven hoist with 1500 kg of drum, gearbox and motor reflected to the rope:
    // 1/2 m_d r_d^2 is in energy.kinetic, and the pull's work balances it.
    let mut p = CraneParameters::default();
    p.gantry.mode = MotionMode::None;
    p.hoist.mode = HoistMode::Force;
    p.hoist.drive_mass = 1500.0;
    let weight = p.payload.mass * p.gravity;
    let rope = move |t: f64| CraneInputs {
        hoist_force: weight + if t < 2.0 { 600.0 } else { -200.0 },
        ..CraneInputs::default()
    };
    let b = run(&p, 8.0, 0.01, rope);
    assert!(b.moved > 2000.0, "{b:?}");
}

#[test]
fn a_force_driven_trolley_balances_its_drive_work_with_the_energy_it_gives() {
    // trolley.mode = 4 with 40 kg of drive inertia: the force pushes, then brakes; the
    // trolley swings with its payload (between 6 and 8.2 m, clear of the end stops, whose
    // impact the account does not count). trolley.power = F s_d, 1/2 m_d s_d^2 in
    // energy.kinetic.
    let mut p = CraneParameters::default();
    p.gantry.mode = MotionMode::None;
    p.trolley.mode = MotionMode::Force;
    p.trolley.start = 6.0;
    p.trolley_drive_mass = 40.0;
    p.solver.dt = 0.001;
    let push = move |t: f64| CraneInputs {
        trolley_force: if t < 1.0 { 400.0 } else { -100.0 },
        ..CraneInputs::default()
    };
    let b = run(&p, 3.0, 0.001, push);
    assert!(b.moved > 500.0, "{b:?}");
}

#[test]
fn a_force_driven_gantry_balances_its_drive_work_with_the_energy_it_gives() {
    // gantry.mode = 4 with 500 kg of drive inertia, the trolley on its V2 move: the force
    // pushes the portal, then brakes it. gantry.power = F v_G, 1/2 m_dG v_G^2 in
    // energy.kinetic.
    let mut p = CraneParameters::default();
    p.gantry.mode = MotionMode::Force;
    p.gantry_drive_mass = 500.0;
    p.solver.dt = 0.001;
    let push = move |t: f64| CraneInputs {
        gantry_force: if t < 3.0 { 2000.0 } else { -1000.0 },
        ..CraneInputs::default()
    };
    let b = run(&p, 6.0, 0.001, push);
    assert!(b.moved > 2000.0, "{b:?}");
}

/// Trolley (from mid-span), gantry and hoist force-driven, each with its drive's inertia.
fn every_axis_force_driven() -> CraneParameters {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::Force;
    p.trolley.start = 6.0;
    p.gantry.mode = MotionMode::Force;
    p.hoist.mode = HoistMode::Force;
    p.trolley_drive_mass = 40.0;
    p.gantry_drive_mass = 500.0;
    p.hoist.drive_mass = 300.0;
    p
}

#[test]
fn with_every_axis_force_driven_the_account_still_balances() {
    // Trolley, gantry and hoist all under their drive forces at once, each with its drive's
    // inertia: the work of the three forces is the crane's energy change plus the damping's.
    let mut p = every_axis_force_driven();
    p.solver.dt = 0.001;
    let weight = p.payload.mass * p.gravity;
    let push = move |t: f64| CraneInputs {
        trolley_force: if t < 1.0 { 300.0 } else { -100.0 },
        gantry_force: if t < 2.0 { 2000.0 } else { -1000.0 },
        hoist_force: weight + if t < 1.5 { 300.0 } else { -100.0 },
        ..CraneInputs::default()
    };
    let b = run(&p, 3.0, 0.001, push);
    assert!(b.moved > 1000.0, "{b:?}");
}

#[test]
fn smooth_zero_mean_forces_on_every_axis_balance_over_thirty_seconds() {
    // The account over a long run at the master's 10 ms and the default solver.dt: trolley,
    // gantry and hoist force-driven by smooth forces of zero mean (cosines, so that each axis
    // oscillates about a place instead of drifting), 30 s. The swinging payload's mean tension
    // exceeds its weight, so under a rope force about the weight the cable pays out (7 m): most
    // of the work moved is the hoist's. Measured: at most 1.0e-6 of the work moved at any
    // communication point (the helper asks 1e-4 at every point; issue 22 quotes an outside
    // check's 4.3e-4, by a measure it does not record).

    let mut p = every_axis_force_driven();
    p.gantry.start = 2.0;
    // The rope force about the one that holds the payload at rest.
    let held = Crane::new(&p).unwrap().outputs().cable_tension;
    let tau = std::f64::consts::TAU;
    let push = move |t: f64| CraneInputs {
        trolley_force: 300.0 * (tau * t / 7.0).cos(),
        gantry_force: 600.0 * (tau * t / 11.0).cos(),
        hoist_force: held + 300.0 * (tau * t / 5.0).cos(),
        ..CraneInputs::default()
    };
    let b = run(&p, 30.0, 0.01, push);
    println!("at worst {:.2e} of the work moved", b.worst);
    assert!(b.worst < 3e-6, "{b:?}");
}

#[test]
fn the_smooth_contact_field_balances_at_every_top_beam_element_count() {
    // The smooth axial contact field reaches into the neighbours of the trolley's element; on a
    // top beam of one element it has none and is the element's own functions (to round-off:
    // 6.5e-15 of the work moved apart). The default move at the master's 1 ms, 12 s, frame.nTop
    // from its lower limit up: measured 2.36e-8, 2.33e-8, 2.33e-8, 2.23e-8 of the work moved
    // for 1, 2, 3, 7 elements (the element's own functions 2.36e-8, 1.45e-7, 7.0e-8, 1.9e-7:
    // the axial share's kink at the crossings).
    for n in [1, 2, 3, 7] {
        let mut p = CraneParameters::default();
        p.portal.top_elements = n;
        let b = run(&p, 12.0, 0.001, no_input);
        println!(
            "frame.nTop = {n}: at worst {:.2e} of the work moved",
            b.worst
        );
        assert!(b.worst < 3.1e-8, "frame.nTop = {n}: {b:?}");
        if n == 1 {
            p.options.smooth_contact = false;
            let element = run(&p, 12.0, 0.001, no_input);
            let d = (element.work - b.work).abs() / b.moved;
            println!("one element: the two fields {d:.1e} of the work moved apart");
            assert!(d < 1e-12, "{d:e}");
        }
    }
}
