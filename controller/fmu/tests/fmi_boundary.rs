//! CraneDriveController's cdylib loaded as a master loads it (dlopen, the fmi2 names, through
//! the workspace's one loader, fmi2-master) and driven through its C ABI: every function
//! exported, every refusal an fmi2Error with a logged reason, and the closed loop on a rigid
//! mass reaching its target.

use crane_drive_controller_fmu::table::VARIABLES;
use crane_drive_controller_fmu::GUID;
use fmi2_master::{beside_this_test, value_reference, Fmu, Vr, ERROR, OK};

/// The cdylib `cargo test` built beside this test binary.
fn load() -> Fmu {
    Fmu::load_from(&beside_this_test("libcrane_drive_controller_fmu.so"), GUID)
}

fn vr(name: &str) -> Vr {
    value_reference(&VARIABLES, name)
}

fmi2_master::boundary_tests!(load, GUID, "drives");

#[test]
fn bad_values_are_refused_naming_the_variable_and_nothing_changes() {
    let fmu = load();
    let inst = fmu.instantiate("drives");
    let (mass, vmax) = (vr("trolley.mass"), vr("trolley.vmax"));
    assert_eq!(inst.set_real(&[vmax, mass], &[2.0, -5.0]), ERROR);
    inst.expect_error(&["trolley.mass = -5 is outside its range [0.1, "]);
    inst.enter_initialization();
    // All or nothing: vmax kept its start value.
    assert_eq!(inst.get_real(&[vmax]), (OK, vec![1.0]));
    assert_eq!(
        inst.set_real(&[vr("trolley.vMeasured")], &[f64::NAN]),
        ERROR
    );
    inst.expect_error(&["trolley.vMeasured = NaN is not a finite number"]);
    assert_eq!(inst.set_real(&[vr("trolley.driveForce")], &[1.0]), ERROR);
    inst.expect_error(&["trolley.driveForce has causality output: it cannot be set"]);
    assert_eq!(inst.get_real(&[9999]).0, ERROR);
    inst.expect_error(&["unknown value reference 9999"]);
    assert_eq!(inst.get_integer(&[vr("g")]).0, ERROR);
    inst.expect_error(&["(g) is a Real variable, not an Integer"]);
    assert_eq!(inst.exit(), OK);
    assert_eq!(inst.set_real(&[mass], &[300.0]), ERROR);
    inst.expect_error(&["trolley.mass is a fixed parameter"]);
    assert_eq!(inst.do_step(0.5, 0.01), ERROR);
    inst.expect_error(&["currentCommunicationPoint = 0.5 s is not the FMU's time 0 s"]);
    assert_eq!(inst.do_step(0.0, -0.01), ERROR);
    assert_eq!(inst.errors().len(), 1);
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.get_real(&[mass]).0, ERROR); // instantiated: no getters
}

#[test]
fn the_closed_loop_on_a_rigid_mass_arrives_through_the_c_abi() {
    // The master's side of the loop: a rigid mass integrating the acceleration command,
    // stepped with the same 0.01 s the drive system uses.
    let fmu = load();
    let inst = fmu.instantiate("drives");
    inst.enter_initialization();
    let (s_in, v_in, cmd) = (
        vr("trolley.sMeasured"),
        vr("trolley.vMeasured"),
        vr("trolley.accelerationCmd"),
    );
    assert_eq!(inst.set_real(&[s_in], &[1.0]), OK);
    assert_eq!(inst.exit(), OK);
    let (mut s, mut v, h) = (1.0, 0.0, 0.01);
    for k in 0..2500 {
        let (_, a) = inst.get_real(&[cmd]);
        assert_eq!(inst.do_step(k as f64 * h, h), OK);
        s += v * h + 0.5 * a[0] * h * h;
        v += a[0] * h;
        assert_eq!(inst.set_real(&[s_in, v_in], &[s, v]), OK);
    }
    assert!((s - 13.0).abs() < 1e-2 && v.abs() < 1e-3, "{s} {v}");
    let (_, r) = inst.get_real(&[vr("trolley.sReference"), vr("shaper.period")]);
    assert!((r[0] - 13.0).abs() < 1e-12, "{r:?}");
    assert!((r[1] - 2.0 * std::f64::consts::PI * (5.0_f64 / 9.81).sqrt()).abs() < 1e-12);
    assert_eq!(inst.terminate(), OK);
}

#[test]
fn bad_hoist_values_are_refused_naming_the_variable() {
    let fmu = load();
    let inst = fmu.instantiate("drives");
    let (force_max, distance) = (vr("hoist.forceMax"), vr("hoist.distance"));
    assert_eq!(inst.set_real(&[force_max], &[0.0]), ERROR);
    inst.expect_error(&["hoist.forceMax = 0 is outside its range [0.001, "]);
    assert_eq!(inst.set_real(&[vr("hoist.vmax")], &[-1.0]), ERROR);
    inst.expect_error(&["hoist.vmax = -1 is outside its range [0.001, 100]"]);
    assert_eq!(inst.set_real(&[distance], &[1001.0]), ERROR);
    inst.expect_error(&["hoist.distance = 1001 is outside its range [-1000, 1000]"]);
    assert_eq!(inst.set_integer(&[vr("shaper.tracking")], &[2]), ERROR);
    inst.expect_error(&["shaper.tracking = 2 is outside its range [0, 1]"]);
    assert_eq!(
        inst.set_real(&[vr("hoist.aMeasured")], &[f64::INFINITY]),
        ERROR
    );
    inst.expect_error(&["hoist.aMeasured = inf is not a finite number"]);
    // A move that would take the cable below its minimum: refused when the design is made.
    assert_eq!(
        inst.set_real(&[distance, vr("hoist.length")], &[-4.0, 3.0]),
        OK
    );
    inst.enter_initialization();
    assert_eq!(inst.exit(), ERROR);
    inst.expect_error(&[
        "hoist.distance = -4 would take the cable from hoist.length = 3 m to -1 m",
        "hoist.distance in [-2.99, 1000]",
    ]);
}

#[test]
fn a_return_that_overlaps_the_move_out_is_refused_naming_it() {
    // The trolley's default move: 12 m from t = 1 s, 14 s long.
    let fmu = load();
    let inst = fmu.instantiate("drives");
    assert_eq!(inst.set_real(&[vr("trolley.tReturn")], &[-1.0]), ERROR);
    inst.expect_error(&["trolley.tReturn = -1 is outside its range [0, "]);
    assert_eq!(inst.set_real(&[vr("trolley.tReturn")], &[10.0]), OK);
    inst.enter_initialization();
    assert_eq!(inst.exit(), ERROR);
    inst.expect_error(&[
        "trolley.tReturn = 10 starts the move back before the move out ends at 15 s",
        "in [15, 1e6]",
    ]);
}

#[test]
fn the_hoist_loop_lowers_the_payload_through_the_c_abi_and_holds_its_weight() {
    // The crane's hoist with the payload hanging still: tension m_P (g - r''), r'' the
    // command held over the step.
    let fmu = load();
    let inst = fmu.instantiate("drives");
    inst.enter_initialization();
    let [r_in, v_in, a_in, f_in, cmd, force] = [
        "hoist.length",
        "hoist.vMeasured",
        "hoist.aMeasured",
        "cable.tension",
        "hoist.accelerationCmd",
        "hoist.driveForce",
    ]
    .map(vr);
    let (m_p, g) = (400.0, 9.81);
    assert_eq!(inst.set_real(&[vr("hoist.distance")], &[2.0]), OK);
    assert_eq!(inst.set_real(&[f_in], &[m_p * g]), OK);
    assert_eq!(inst.exit(), OK);
    let (mut r, mut v, h) = (5.0, 0.0, 0.01);
    for k in 0..2000 {
        let (_, a) = inst.get_real(&[cmd]);
        assert_eq!(inst.do_step(k as f64 * h, h), OK);
        r += v * h + 0.5 * a[0] * h * h;
        v += a[0] * h;
        let tension = m_p * (g - a[0]);
        assert_eq!(
            inst.set_real(&[r_in, v_in, a_in, f_in], &[r, v, a[0], tension]),
            OK
        );
    }
    assert!((r - 7.0).abs() < 1e-3 && v.abs() < 1e-3, "{r} {v}");
    let (_, f) = inst.get_real(&[force, vr("hoist.sReference")]);
    assert!((f[0] - m_p * g).abs() < 0.1, "{f:?}");
    assert!((f[1] - 7.0).abs() < 1e-12, "{f:?}");
    assert_eq!(inst.terminate(), OK);
}
