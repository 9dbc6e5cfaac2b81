//! CraneDriveTrain's cdylib loaded as a master loads it (dlopen, the fmi2 names, through the
//! workspace's one loader, fmi2-master) and driven through its C ABI: every function exported,
//! every refusal an fmi2Error with a logged reason, and a closed loop on a rigid mass.

use crane_drive_train_fmu::table::VARIABLES;
use crane_drive_train_fmu::GUID;
use fmi2_master::{beside_this_test, value_reference, Fmu, Vr, ERROR, OK};

/// The cdylib `cargo test` built beside this test binary.
fn load() -> Fmu {
    Fmu::load_from(&beside_this_test("libcrane_drive_train_fmu.so"), GUID)
}

fn vr(name: &str) -> Vr {
    value_reference(&VARIABLES, name)
}

fmi2_master::boundary_tests!(load, GUID, "drivetrain");

#[test]
fn bad_values_are_refused_naming_the_variable_and_range() {
    let fmu = load();
    let inst = fmu.instantiate("drivetrain");
    let cases: [(&str, f64, &str); 6] = [
        (
            "trolley.rotorInertia",
            -1.0,
            "trolley.rotorInertia = -1 is outside its range [0, 10000]",
        ),
        (
            "gantry.gearInertia",
            -0.001,
            "gantry.gearInertia = -0.001 is outside its range [0, 10000]",
        ),
        (
            "gantry.gearRatio",
            0.0,
            "gantry.gearRatio = 0 is outside its range [0.001, 100000]",
        ),
        (
            "hoist.efficiencyMotoring",
            0.0,
            "hoist.efficiencyMotoring = 0 is outside its range [0.01, 1]",
        ),
        (
            "trolley.efficiencyRegenerating",
            1.5,
            "trolley.efficiencyRegenerating = 1.5 is outside its range [0.01, 1]",
        ),
        (
            "trolley.torqueDemand",
            f64::NAN,
            "trolley.torqueDemand = NaN is not a finite number",
        ),
    ];
    let ratio = vr("trolley.gearRatio");
    for (name, value, message) in cases {
        // All or nothing: the good value set with the bad one is not kept.
        assert_eq!(inst.set_real(&[ratio, vr(name)], &[9.0, value]), ERROR);
        inst.expect_error(&[message]);
    }
    assert_eq!(inst.set_real(&[vr("hoist.brake")], &[2.0]), ERROR);
    inst.expect_error(&["hoist.brake = 2 is outside its range [0, 1]"]);
    inst.enter_initialization();
    assert_eq!(inst.get_real(&[ratio]), (OK, vec![7.5]));
    assert_eq!(inst.set_real(&[vr("trolley.reflectedMass")], &[1.0]), ERROR);
    inst.expect_error(&[
        "trolley.reflectedMass has causality calculatedParameter: it cannot be set",
    ]);
    assert_eq!(inst.set_real(&[vr("trolley.force")], &[1.0]), ERROR);
    inst.expect_error(&["trolley.force has causality output: it cannot be set"]);
    // A cross-parameter rule: refused at fmi2ExitInitializationMode, naming the range.
    assert_eq!(inst.set_real(&[vr("trolley.peakTorque")], &[3.0]), OK);
    assert_eq!(inst.exit(), ERROR);
    inst.expect_error(&[
        "trolley.peakTorque = 3 is below trolley.ratedTorque = 4",
        "trolley.peakTorque in [4, 1000000]",
    ]);
    assert_eq!(inst.set_real(&[vr("trolley.peakTorque")], &[8.0]), OK);
    assert_eq!(inst.exit(), OK);
    assert_eq!(inst.set_real(&[ratio], &[9.0]), ERROR);
    inst.expect_error(&["trolley.gearRatio is a fixed parameter"]);
}

#[test]
fn a_constant_torque_accelerates_a_rigid_mass_with_the_reflected_mass_through_the_c_abi() {
    // The master's side: a rigid mass (the trolley's 10 kg and the 400 kg payload) with the
    // drive's reflected mass, integrating the force and feeding the speed back, at 1 ms. It
    // starts rolling at 0.1 m/s, above the efficiency's blend band near standstill, so that
    // the motoring share is exact.
    let fmu = load();
    let inst = fmu.instantiate("drivetrain");
    inst.enter_initialization();
    let [demand, speed, force, torque, p_el, drawn, regenerated, work, total] = [
        "trolley.torqueDemand",
        "trolley.speed",
        "trolley.force",
        "trolley.motorTorque",
        "trolley.electricalPower",
        "trolley.energyDrawn",
        "trolley.energyRegenerated",
        "trolley.work",
        "energy.drawn",
    ]
    .map(vr);
    let t_demand = 4.0;
    let v0 = 0.1;
    assert_eq!(inst.set_real(&[demand, speed], &[t_demand, v0]), OK);
    let (_, c) = inst.get_real(&[
        vr("trolley.reflectedMass"),
        vr("trolley.gearRatio"),
        vr("trolley.radius"),
        vr("trolley.efficiencyMotoring"),
    ]);
    let [m_refl, ratio, radius, eta] = [c[0], c[1], c[2], c[3]];
    assert!((m_refl - 14.0625).abs() < 1e-12);
    assert_eq!(inst.exit(), OK);
    let (m, h, n) = (410.0 + m_refl, 1e-3, 2000);
    let (mut v, mut e_el) = (v0, 0.0);
    for k in 0..n {
        let (_, out) = inst.get_real(&[force, torque, p_el]);
        assert!((out[2] - out[1] * v * ratio / radius).abs() < 1e-9);
        assert_eq!(inst.do_step(k as f64 * h, h), OK);
        e_el += out[2] * h;
        v += out[0] / m * h;
        assert_eq!(inst.set_real(&[speed], &[v]), OK);
    }
    let f = eta * t_demand * ratio / radius; // 270 N
    let expected = v0 + f * n as f64 * h / m; // 1.373 m/s
    assert!((v - expected).abs() < 0.01 * expected, "{v} vs {expected}");
    let (_, e) = inst.get_real(&[drawn, regenerated, work, total]);
    // The energy drawn is the integral of the electrical power, more than the work done
    // (by the motoring loss, 1 / eta), which is the mass's kinetic energy.
    assert!((e[0] - e_el).abs() < 1e-9 * e_el, "{} vs {e_el}", e[0]);
    assert_eq!(e[1], 0.0);
    assert!(e[0] > e[2] && (e[2] - eta * e[0]).abs() < 1e-9 * e[0]);
    let kinetic = 0.5 * m * (v * v - v0 * v0);
    assert!(
        (e[2] - kinetic).abs() < 1e-3 * kinetic,
        "{} vs {kinetic}",
        e[2]
    );
    assert_eq!(e[3], e[0]);
    assert_eq!(inst.terminate(), OK);
}

#[test]
fn the_hoist_lifts_then_lowers_regenerating_and_its_brake_holds() {
    // The payload on the rope: m dv/dt = F - m g (v up), with the reflected mass of the drum
    // drive. Lift at 30 N.m for 2 s, coast up to rest on a braking torque, lower, brake.
    let fmu = load();
    let inst = fmu.instantiate("drivetrain");
    inst.enter_initialization();
    let [demand, speed, brake, force] = [
        "hoist.torqueDemand",
        "hoist.speed",
        "hoist.brake",
        "hoist.force",
    ]
    .map(vr);
    assert_eq!(inst.exit(), OK);
    let (_, c) = inst.get_real(&[vr("hoist.reflectedMass")]);
    let (m_p, g, h) = (400.0, 9.81, 1e-4);
    let m = m_p + c[0];
    let mut v = 0.0;
    let mut t = 0.0;
    let mut run = |torque: f64, b: f64, steps: usize, v: &mut f64| {
        assert_eq!(inst.set_real(&[demand, brake], &[torque, b]), OK);
        for _ in 0..steps {
            let (_, f) = inst.get_real(&[force]);
            assert_eq!(inst.do_step(t, h), OK);
            t += h;
            *v += (f[0] - m_p * g) / m * h;
            assert_eq!(inst.set_real(&[speed], &[*v]), OK);
        }
    };
    run(30.0, 0.0, 20_000, &mut v); // lifting: 0.88 * 30 * 300 = 7920 N > 3924 N
    assert!(v > 0.5, "{v}");
    run(10.0, 0.0, 30_000, &mut v); // lowering on a holding torque below the weight
    assert!(v < 0.0, "{v}");
    let (_, e) = inst.get_real(&[vr("hoist.energyRegenerated"), vr("hoist.energyDrawn")]);
    assert!(e[0] > 0.0 && e[1] > e[0], "{e:?}");
    run(0.0, 1.0, 10_000, &mut v); // the brake catches and holds it: no creep
    assert!(v.abs() < 1e-9, "{v}");
    let (_, f) = inst.get_real(&[force, vr("hoist.motorTorque")]);
    assert!((f[0] - m_p * g).abs() < 1e-6 && f[1] == 0.0, "{f:?}");
    assert_eq!(inst.terminate(), OK);
}
