//! The FMI boundary through the real cdylib: symbols, instantiation, the state machine,
//! variable access and every refusal with its message.

mod common;

use common::*;
use gantry_crane::fmi::{Causality, Kind, VARIABLES};
use gantry_crane::model::{Crane, CraneParameters};

#[test]
fn all_34_functions_are_exported_unprefixed() {
    let fmu = Fmu::load();
    for name in ALL_FUNCTIONS {
        let symbol = format!("{name}\0");
        let f: Result<libloading::Symbol<unsafe extern "C" fn()>, _> =
            // SAFETY: the symbol is an fmi2 function exported with exactly this C signature.
            unsafe { fmu.lib.get(symbol.as_bytes()) };
        assert!(f.is_ok(), "{name} is not exported");
    }
    assert_eq!(fmu.version(), "2.0");
    assert_eq!(fmu.types_platform(), "default");
}

#[test]
fn the_library_exports_exactly_the_34_functions() {
    // nm comes with the binutils the Rust linker needs; its absence is a failure, not a pass.
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library_path())
        .output()
        .expect("nm (binutils) is needed to list the library's exported symbols");
    assert!(out.status.success());
    let mut exported: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| {
            let mut f = l.split_whitespace();
            let (_, kind, name) = (f.next()?, f.next()?, f.next()?);
            matches!(kind, "T" | "D" | "B" | "R" | "W" | "V").then(|| name.to_string())
        })
        .collect();
    exported.sort();
    let mut expected: Vec<String> = ALL_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    expected.sort();
    assert_eq!(exported, expected);
}

#[test]
fn instantiate_refuses_a_wrong_guid_model_exchange_and_a_null_name_with_a_message() {
    let fmu = Fmu::load();
    let (inst, log) = fmu.instantiate_raw(
        Some("a"),
        1,
        Some("{00000000-0000-0000-0000-000000000000}"),
        None,
        false,
    );
    assert!(inst.is_none());
    assert!(
        log.iter().any(|m| m.status == ERROR
            && m.text.contains("fmuGUID")
            && m.category == "logStatusError"),
        "{log:?}"
    );
    let (inst, log) = fmu.instantiate_raw(Some("a"), 1, None, None, false);
    assert!(inst.is_none() && log[0].text.contains("NULL"), "{log:?}");
    let (inst, log) = fmu.instantiate_raw(Some("a"), 0, Some(gantry_crane::fmi::GUID), None, false);
    assert!(
        inst.is_none() && log[0].text.contains("Co-Simulation"),
        "{log:?}"
    );
    let (inst, log) = fmu.instantiate_raw(None, 1, Some(gantry_crane::fmi::GUID), None, false);
    assert!(
        inst.is_none() && log[0].text.contains("instanceName"),
        "{log:?}"
    );
}

#[test]
fn it_passes_the_boundary_checks_every_fmu_of_the_workspace_passes() {
    // The controller's and the drive train's tests run the same (fmi2_master::boundary_checks);
    // the crane's own tests above and below check more.
    let fmu = Fmu::load();
    boundary_checks::exports_all_34_functions(&fmu);
    boundary_checks::instantiation_refuses_a_wrong_guid_type_or_name(&fmu, gantry_crane::fmi::GUID);
    boundary_checks::calls_out_of_order_and_bad_pointers_are_refused(&fmu, "crane");
}

#[test]
fn instantiate_accepts_every_resource_location_form_and_any_name() {
    let fmu = Fmu::load();
    for uri in [
        None,
        Some(""),
        Some("file:///tmp/x%20y/resources"),
        Some("file:/tmp/x/resources/"),
        Some("file:////tmp/x/resources"),
        Some("file://localhost/tmp/x/resources"),
    ] {
        let name = "/home/ecos/models/GantryCrane.fmu %s %n ünïcode";
        let (inst, log) =
            fmu.instantiate_raw(Some(name), 1, Some(gantry_crane::fmi::GUID), uri, true);
        let inst = inst.unwrap_or_else(|| panic!("{uri:?}: {log:?}"));
        assert!(log.iter().all(|m| m.status == OK), "{uri:?}: {log:?}");
        assert_eq!(
            inst.set_real(&[vr("frame.L")], &[-1.0]),
            OK,
            "a value the XML allows is checked at exit"
        );
        assert_eq!(inst.set_real(&[vr("frame.L")], &[12.0]), OK);
        inst.initialize();
        assert_eq!(inst.do_step(0.0, 0.01), OK);
        assert_eq!(inst.set_real(&[vr("frame.L")], &[1.0]), ERROR);
        let log = inst.log.take();
        assert!(
            log.iter()
                .all(|m| m.instance == name.replace('%', "\u{FF05}")),
            "{log:?}"
        );
    }
    // A location that is not a file URI is a warning only: the model reads no resources.
    let (inst, log) = fmu.instantiate_raw(
        Some("w"),
        1,
        Some(gantry_crane::fmi::GUID),
        Some("http://x/y"),
        true,
    );
    assert!(inst.is_some());
    assert!(
        log.iter()
            .any(|m| m.status == WARNING && m.text.contains("not a file: URI")),
        "{log:?}"
    );
}

#[test]
fn a_null_callbacks_pointer_and_null_components_are_tolerated() {
    let fmu = Fmu::load();
    let c = fmu.instantiate_without_callbacks();
    assert!(!c.is_null());
    assert_eq!(fmu.enter_raw(c), OK);
    assert_eq!(
        fmu.do_step_raw(c, 0.0, 0.01),
        ERROR,
        "refused without a logger to tell"
    );
    fmu.free_raw(c);
    fmu.free_raw(std::ptr::null_mut());
    assert_eq!(fmu.do_step_raw(std::ptr::null_mut(), 0.0, 0.01), ERROR);
    assert_eq!(fmu.enter_raw(std::ptr::null_mut()), ERROR);
}

#[test]
fn a_run_through_the_c_abi_equals_the_in_process_model_bit_for_bit() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("run");
    inst.initialize();
    let mut crane = Crane::new(&CraneParameters::default()).unwrap();
    assert_eq!(output_bits(&inst), model_output_bits(&crane), "at t = 0");
    let h = 0.01;
    for (k, outputs) in run(&inst, 0.0, h, 200).into_iter().enumerate() {
        crane.do_step(h).unwrap();
        assert_eq!(outputs, model_output_bits(&crane), "after step {}", k + 1);
    }
    let (s, t) = inst.real_status(2);
    assert_eq!((s, t.to_bits()), (OK, crane.time().to_bits()));
}

#[test]
fn parameters_read_back_the_model_defaults_and_calculated_values_match_in_init_mode() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("init");
    assert_eq!(inst.setup(0.0, Some(30.0)), OK);
    assert_eq!(inst.enter(), OK);
    let crane = Crane::new(&CraneParameters::default()).unwrap();
    let c = crane.calculated();
    let (s, values) = inst.get_real(&[
        vr("frame.f1"),
        vr("frame.f2"),
        vr("damping.alphaM"),
        vr("damping.betaK"),
        vr("static.midspanZ"),
    ]);
    assert_eq!(s, OK);
    let expected = [c.f1, c.f2, c.alpha_m, c.beta_k, c.static_midspan_z];
    assert_eq!(
        values.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        expected.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    let (s, n) = inst.get_integer(&[vr("frame.nDof"), vr("frame.nTop"), vr("trolley.mode")]);
    assert_eq!((s, n), (OK, vec![c.n_dof as i32, 30, 1]));
    assert_eq!(
        output_bits(&inst),
        model_output_bits(&crane),
        "outputs in initialization mode"
    );
    for ty in [Kind::Real, Kind::Integer, Kind::Boolean] {
        let all = vrs(ty, None);
        let s = match ty {
            Kind::Real => inst.get_real(&all).0,
            Kind::Integer => inst.get_integer(&all).0,
            Kind::Boolean => inst.get_boolean(&all).0,
        };
        assert_eq!(
            s, OK,
            "libcosim reads every {ty:?} variable in initialization mode"
        );
    }
    assert_eq!(inst.exit(), OK);
}

#[test]
fn calls_in_a_disallowed_state_are_refused_with_a_message_and_change_nothing() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("states");
    // Instantiated.
    assert_eq!(inst.do_step(0.0, 0.01), ERROR);
    inst.expect_error(&["fmi2DoStep", "not allowed", "instantiated"]);
    assert_eq!(inst.exit(), ERROR);
    inst.expect_error(&["fmi2ExitInitializationMode"]);
    assert_eq!(inst.terminate(), ERROR);
    inst.expect_error(&["fmi2Terminate"]);
    assert_eq!(inst.get_real(&[vr("midspan.z")]).0, ERROR);
    inst.expect_error(&["fmi2GetReal", "instantiated"]);
    assert_eq!(inst.status(0), ERROR);
    inst.expect_error(&["fmi2GetStatus"]);
    assert_eq!(inst.cancel_step(), ERROR);
    inst.expect_error(&["fmi2CancelStep", "synchronously"]);
    // Initialization mode.
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.setup(0.0, None), ERROR);
    inst.expect_error(&["fmi2SetupExperiment", "initialization mode"]);
    assert_eq!(inst.enter(), ERROR);
    inst.expect_error(&["fmi2EnterInitializationMode"]);
    assert_eq!(inst.do_step(0.0, 0.01), ERROR);
    inst.expect_error(&["fmi2DoStep"]);
    assert_eq!(inst.get_output_derivatives(), ERROR);
    inst.expect_error(&["fmi2GetRealOutputDerivatives"]);
    assert_eq!(inst.exit(), OK);
    // Step complete.
    assert_eq!(inst.exit(), ERROR);
    inst.expect_error(&["fmi2ExitInitializationMode", "step complete"]);
    assert_eq!(inst.do_step(0.0, 0.01), OK);
    assert_eq!(inst.cancel_step(), ERROR);
    inst.expect_error(&["fmi2CancelStep"]);
    // Terminated: reading still works, stepping does not.
    assert_eq!(inst.terminate(), OK);
    assert_eq!(inst.get_real(&[vr("midspan.z")]).0, OK);
    assert_eq!(inst.do_step(0.01, 0.01), ERROR);
    inst.expect_error(&["fmi2DoStep", "terminated"]);
    assert_eq!(inst.terminate(), ERROR);
    inst.expect_error(&["fmi2Terminate"]);
    assert_eq!(
        inst.set_real(&[vr("trolley.accelerationIn")], &[1.0]),
        ERROR
    );
    inst.expect_error(&["fmi2SetReal", "terminated"]);
    // Reset: freshly instantiated again.
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.do_step(0.0, 0.01), ERROR);
    inst.expect_error(&["instantiated"]);
    inst.initialize();
    assert_eq!(inst.do_step(0.0, 0.01), OK);
}

#[test]
fn a_parameter_set_after_initialization_is_an_error_naming_it_and_the_instance_steps_on() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("late");
    inst.initialize();
    assert_eq!(inst.set_real(&[vr("payload.mass")], &[100.0]), ERROR);
    inst.expect_error(&[
        "payload.mass",
        "fixed parameter",
        "fmi2ExitInitializationMode",
    ]);
    assert_eq!(inst.set_integer(&[vr("frame.nTop")], &[10]), ERROR);
    inst.expect_error(&["frame.nTop"]);
    assert_eq!(inst.set_boolean(&[vr("options.planar")], &[1]), ERROR);
    inst.expect_error(&["options.planar"]);
    assert_eq!(inst.get_real(&[vr("payload.mass")]), (OK, vec![400.0]));
    assert_eq!(inst.do_step(0.0, 0.01), OK);
}

#[test]
fn values_outside_the_model_description_are_refused_at_the_set_naming_the_range() {
    // The shell checks finiteness and the XML's min/max at the set, as for every FMU of the
    // workspace; the refused value changes nothing.
    let fmu = Fmu::load();
    let inst = fmu.instantiate("out of range");
    assert_eq!(inst.enter(), OK);
    let reals: [(&str, f64, &str); 4] = [
        (
            "payload.mass",
            -1.0,
            "payload.mass = -1 is outside its range [0, unbounded]",
        ),
        (
            "trolley.mass",
            f64::NAN,
            "trolley.mass = NaN is not a finite number",
        ),
        (
            "material.E",
            f64::INFINITY,
            "material.E = inf is not a finite number",
        ),
        (
            "solver.rhoInf",
            1.5,
            "solver.rhoInf = 1.5 is outside its range [0, 1]",
        ),
    ];
    for (name, bad, message) in reals {
        let before = inst.get_real(&[vr(name)]);
        assert_eq!(inst.set_real(&[vr(name)], &[bad]), ERROR, "{name}");
        inst.expect_error(&[message]);
        assert_eq!(inst.get_real(&[vr(name)]), before, "{name} unchanged");
    }
    assert_eq!(inst.set_integer(&[vr("frame.nTop")], &[0]), ERROR);
    inst.expect_error(&["frame.nTop = 0 is outside its range [1, 10000]"]);
    assert_eq!(inst.set_integer(&[vr("trolley.mode")], &[5]), ERROR);
    inst.expect_error(&["trolley.mode = 5 is outside its range [0, 4] (Trolley motion mode"]);
    assert_eq!(inst.set_integer(&[vr("frame.nLeg")], &[-3]), ERROR);
    inst.expect_error(&["frame.nLeg", "-3"]);
    // All or nothing: a good value beside a refused one is not taken either.
    assert_eq!(
        inst.set_real(&[vr("payload.mass"), vr("solver.rhoInf")], &[100.0, 2.0]),
        ERROR
    );
    inst.expect_error(&["solver.rhoInf"]);
    assert_eq!(inst.get_real(&[vr("payload.mass")]), (OK, vec![400.0]));
    assert_eq!(inst.exit(), OK);
    assert_eq!(inst.do_step(0.0, 0.01), OK);
}

#[test]
fn invalid_parameters_are_reported_at_exit_naming_the_variable_and_can_be_corrected() {
    // Values within the XML's range that the model refuses (what a range cannot say: a
    // positive length, a positive step) are refused at fmi2ExitInitializationMode.
    let fmu = Fmu::load();
    let cases: [(&str, f64); 4] = [
        ("hoist.length0", 0.0),
        ("trolley.mass", 0.0),
        ("material.E", -2e11),
        ("solver.dt", -0.01),
    ];
    for (name, bad) in cases {
        let inst = fmu.instantiate("bad");
        assert_eq!(inst.setup(0.0, None), OK);
        assert_eq!(
            inst.set_real(&[vr(name)], &[bad]),
            OK,
            "{name}: checked at exit"
        );
        assert_eq!(inst.enter(), OK);
        assert_eq!(inst.get_real(&[vr("frame.f1")]).0, ERROR, "{name}");
        inst.expect_error(&[name, "frame.f1"]);
        assert_eq!(
            inst.get_real(&[vr("midspan.z")]).0,
            ERROR,
            "{name}: again, from the cache"
        );
        inst.expect_error(&[name, "midspan.z"]);
        assert_eq!(inst.exit(), ERROR, "{name}");
        inst.expect_error(&["fmi2ExitInitializationMode", name]);
        let default = gantry_crane::fmi::VARIABLES
            .iter()
            .find(|v| v.name == name)
            .unwrap()
            .start;
        let x = default.expect("a parameter's start");
        assert_eq!(inst.set_real(&[vr(name)], &[x]), OK);
        assert_eq!(inst.exit(), OK, "{name}: corrected in initialization mode");
    }
    let inst = fmu.instantiate("too many elements in the frame");
    assert_eq!(inst.set_integer(&[vr("frame.nTop")], &[9000]), OK);
    assert_eq!(inst.set_integer(&[vr("frame.nLeg")], &[1000]), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), ERROR);
    inst.expect_error(&["frame.nTop + 2 frame.nLeg = 11000"]);
}

#[test]
fn out_of_range_mode_codes_are_refused_naming_the_variable_and_the_codes() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("modes");
    assert_eq!(inst.enter(), OK);
    for (name, code, allowed) in [
        (
            "trolley.mode",
            5,
            "[0, 4] (Trolley motion mode: 0 none, 1 trapezoid, 2 constant",
        ),
        ("gantry.mode", -1, "0 none"),
        ("payload.model", 2, "1 linear"),
        ("hoist.mode", 7, "1 input"),
    ] {
        let (_, before) = inst.get_integer(&[vr(name)]);
        assert_eq!(inst.set_integer(&[vr(name)], &[code]), ERROR);
        inst.expect_error(&[name, &code.to_string(), allowed]);
        assert_eq!(inst.get_integer(&[vr(name)]).1, before, "{name} unchanged");
    }
}

#[test]
fn non_finite_inputs_are_refused_naming_the_input_and_leave_it_unchanged() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("inputs");
    inst.initialize();
    let input = vr("trolley.accelerationIn");
    assert_eq!(inst.set_real(&[input], &[0.5]), OK);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(inst.set_real(&[input], &[bad]), ERROR);
        inst.expect_error(&["trolley.accelerationIn", "finite"]);
    }
    // A set of several values is all or nothing.
    assert_eq!(
        inst.set_real(
            &[vr("gantry.accelerationIn"), vr("hoist.accelerationIn")],
            &[0.25, f64::NAN]
        ),
        ERROR
    );
    inst.expect_error(&["hoist.accelerationIn"]);
    assert_eq!(
        inst.get_real(&[input, vr("gantry.accelerationIn")]),
        (OK, vec![0.5, 0.0])
    );
    assert_eq!(inst.do_step(0.0, 0.01), OK);
}

#[test]
fn wrong_communication_points_and_bad_step_sizes_are_refused_and_the_instance_steps_on() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("steps");
    assert_eq!(inst.setup(0.0, Some(1.0)), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), OK);
    assert_eq!(inst.do_step(0.5, 0.01), ERROR);
    inst.expect_error(&["currentCommunicationPoint", "0.5"]);
    assert_eq!(inst.do_step(f64::NAN, 0.01), ERROR);
    inst.expect_error(&["currentCommunicationPoint"]);
    for h in [-0.01, 0.0, f64::NAN, f64::INFINITY] {
        assert_eq!(inst.do_step(0.0, h), ERROR, "h = {h}");
        inst.expect_error(&["communicationStepSize"]);
    }
    assert_eq!(inst.real_status(2), (OK, 0.0));
    // Variable steps that are not multiples of anything, and a point off in the last bits.
    let mut t = 0.0;
    for h in [0.01, 0.003, 0.1 / 3.0, 0.01] {
        assert_eq!(inst.do_step(t * (1.0 + 1e-15), h), OK);
        t += h;
    }
    assert_eq!(inst.do_step(t, 2.0), ERROR, "past the stop time");
    inst.expect_error(&["stopTime"]);
}

#[test]
fn unknown_and_mistyped_value_references_and_null_arrays_are_refused() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("vrs");
    inst.initialize();
    assert_eq!(inst.get_real(&[9999]).0, ERROR);
    inst.expect_error(&["9999", "does not exist"]);
    assert_eq!(inst.get_real(&[vr("frame.nTop")]).0, ERROR);
    inst.expect_error(&["frame.nTop", "Integer", "not a Real"]);
    assert_eq!(inst.get_boolean(&[vr("midspan.z")]).0, ERROR);
    inst.expect_error(&["midspan.z"]);
    assert_eq!(inst.set_real(&[vr("midspan.z")], &[1.0]), ERROR);
    inst.expect_error(&["midspan.z", "output"]);
    assert_eq!(inst.set_real(&[vr("frame.f1")], &[1.0]), ERROR);
    inst.expect_error(&["frame.f1", "calculatedParameter"]);
    assert_eq!(inst.get_real(&[]), (OK, vec![]));
    assert_eq!(inst.get_string(&[]), OK);
    assert_eq!(inst.get_string(&[vr("midspan.z")]), ERROR);
    inst.expect_error(&["String"]);
    assert_eq!(inst.set_string(&[1]), ERROR);
    inst.expect_error(&["String"]);
    let f: libloading::Symbol<
        unsafe extern "C" fn(*mut std::ffi::c_void, *const u32, usize, *mut f64) -> i32,
        // SAFETY: the symbol is an fmi2 function exported with exactly this C signature.
    > = unsafe { fmu.lib.get(b"fmi2GetReal\0") }.unwrap();
    assert_eq!(
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(inst.c, std::ptr::null(), 1, std::ptr::null_mut()) },
        ERROR
    );
    inst.expect_error(&["NULL"]);
}

#[test]
fn derivatives_and_unavailable_statuses_answer_as_a_synchronous_fmu_without_them() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("derivatives");
    inst.initialize();
    assert_eq!(inst.directional_derivative(), ERROR);
    inst.expect_error(&["providesDirectionalDerivative"]);
    assert_eq!(inst.set_input_derivatives(), ERROR);
    inst.expect_error(&["canInterpolateInputs"]);
    assert_eq!(inst.get_output_derivatives(), ERROR);
    inst.expect_error(&["maxOutputDerivativeOrder"]);
    assert_eq!(inst.do_step(0.0, 0.01), OK);
    assert_eq!(inst.status(0), DISCARD);
    assert_eq!(inst.string_status(1), DISCARD);
    assert_eq!(inst.integer_status(0), DISCARD);
    assert_eq!(inst.real_status(0).0, DISCARD);
    assert_eq!(inst.real_status(2), (OK, 0.01));
    assert_eq!(inst.boolean_status(3), (OK, 0));
    let log = inst.log.take();
    assert!(
        log.iter().filter(|m| m.status == DISCARD).count() >= 4,
        "every discard says why: {log:?}"
    );
}

#[test]
fn debug_logging_switches_categories_and_errors_are_always_logged() {
    let fmu = Fmu::load();
    let (inst, _) =
        fmu.instantiate_raw(Some("quiet"), 1, Some(gantry_crane::fmi::GUID), None, false);
    let inst = inst.unwrap();
    assert_eq!(inst.set_debug_logging(true, &["logCalls"]), OK);
    inst.initialize();
    assert_eq!(inst.do_step(0.0, 0.01), OK);
    let log = inst.log.take();
    assert!(
        log.iter()
            .any(|m| m.category == "logCalls" && m.text.contains("fmi2DoStep")),
        "{log:?}"
    );
    assert_eq!(inst.set_debug_logging(false, &[]), OK);
    assert_eq!(inst.do_step(0.01, 0.01), OK);
    assert!(inst.log.take().is_empty());
    assert_eq!(inst.do_step(5.0, 0.01), ERROR);
    inst.expect_error(&["currentCommunicationPoint"]);
    assert_eq!(inst.set_debug_logging(true, &["logNonsense"]), ERROR);
    inst.expect_error(&["logNonsense", "logStatusWarning"]);
    assert_eq!(inst.set_debug_logging(true, &[]), OK);
    assert_eq!(inst.do_step(0.02, 0.01), OK);
    let log = inst.log.take();
    assert!(
        log.iter().all(|m| m.category != "logCalls"),
        "logCalls only by name: {log:?}"
    );
    assert_eq!(inst.set_debug_logging(true, &["logAll"]), OK);
    assert_eq!(inst.do_step(0.03, 0.01), OK);
    assert!(inst.log.take().iter().any(|m| m.category == "logCalls"));
    assert_eq!(
        inst.set_debug_logging(true, &["logEvents", "logStatusWarning"]),
        OK
    );
}

#[test]
fn reset_restores_defaults_and_a_rerun_is_identical() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("reset");
    inst.initialize();
    let first = run(&inst, 0.0, 0.01, 50);
    assert_eq!(inst.terminate(), OK);
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.set_real(&[vr("payload.mass")], &[10.0]), OK);
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(
        inst.get_real(&[vr("payload.mass")]),
        (OK, vec![400.0]),
        "reset restores the defaults"
    );
    assert_eq!(inst.exit(), OK);
    assert_eq!(run(&inst, 0.0, 0.01, 50), first);
}

#[test]
fn every_variable_is_readable_in_every_state_after_initialization() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("readable");
    inst.initialize();
    assert_eq!(inst.do_step(0.0, 0.01), OK);
    for v in &VARIABLES {
        let s = match v.kind {
            Kind::Real => inst.get_real(&[v.vr]).0,
            Kind::Integer => inst.get_integer(&[v.vr]).0,
            Kind::Boolean => inst.get_boolean(&[v.vr]).0,
        };
        assert_eq!(s, OK, "{}", v.name);
        if v.causality == Causality::Parameter {
            assert!(v.start.is_some());
        }
    }
}

#[test]
fn a_failed_model_step_is_an_error_with_the_reason_and_the_instance_keeps_its_last_good_state() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("too long");
    assert_eq!(inst.set_real(&[vr("solver.dt")], &[1e-6]), OK);
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), OK);
    assert_eq!(inst.do_step(0.0, 1e-4), OK);
    let before = output_bits(&inst);
    let t = inst.real_status(2).1;
    // 100 s in internal steps of 1e-6 s: beyond the model's bound on one call's work.
    assert_eq!(inst.do_step(t, 100.0), ERROR);
    inst.expect_error(&["fmi2DoStep", "internal steps", "solver.dt", "stays at t"]);
    assert_eq!(output_bits(&inst), before, "outputs of the last good state");
    assert_eq!(inst.real_status(2).1.to_bits(), t.to_bits());
    assert_eq!(
        inst.do_step(t, 1e-4),
        OK,
        "the master may retry with a smaller step"
    );
}

#[test]
fn getters_in_initialization_mode_follow_parameter_changes() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("provisional");
    assert_eq!(inst.enter(), OK);
    let n_dof = vr("frame.nDof");
    let (_, default_dofs) = inst.get_integer(&[n_dof]);
    assert_eq!(inst.set_integer(&[vr("frame.nTop")], &[10]), OK);
    let mut params = CraneParameters::default();
    params.portal.top_elements = 10;
    let crane = Crane::new(&params).unwrap();
    assert_eq!(
        inst.get_integer(&[n_dof]),
        (OK, vec![crane.calculated().n_dof as i32])
    );
    assert_ne!(crane.calculated().n_dof as i32, default_dofs[0]);
    let (_, f1) = inst.get_real(&[vr("frame.f1")]);
    assert_eq!(f1[0].to_bits(), crane.calculated().f1.to_bits());
    assert_eq!(output_bits(&inst), model_output_bits(&crane));
    assert_eq!(inst.set_integer(&[vr("frame.nTop")], &[30]), OK);
    assert_eq!(inst.get_integer(&[n_dof]), (OK, default_dofs));
    assert_eq!(inst.exit(), OK);
}

#[test]
fn a_nonzero_start_time_shifts_the_clock_not_the_model() {
    let fmu = Fmu::load();
    let shifted = fmu.instantiate("t0 = 5");
    assert_eq!(shifted.setup(5.0, Some(6.0)), OK);
    assert_eq!(shifted.enter(), OK);
    assert_eq!(shifted.exit(), OK);
    assert_eq!(
        shifted.do_step(0.0, 0.01),
        ERROR,
        "the clock starts at startTime"
    );
    shifted.expect_error(&["currentCommunicationPoint"]);
    let plain = fmu.instantiate("t0 = 0");
    plain.initialize();
    // The FMU steps from the point it is given, its model time being point - startTime: the
    // plain instance, given those same model times, must agree bit for bit.
    let mut t = 5.0;
    for _ in 0..50 {
        assert_eq!(shifted.do_step(t, 0.01), OK);
        assert_eq!(plain.do_step(t - 5.0, 0.01), OK);
        t += 0.01;
    }
    assert_eq!(output_bits(&shifted), output_bits(&plain));
    assert!((shifted.real_status(2).1 - 5.5).abs() < 1e-12);
}

#[test]
fn model_events_reach_the_logger_once_as_warnings_or_events() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("events");
    // An internal step longer than a tenth of the swing period: a guard-rail warning.
    assert_eq!(inst.set_real(&[vr("solver.dt")], &[0.5]), OK);
    // The hoist reaches its minimum length after 1 s: a note.
    assert_eq!(
        inst.set_real(&[vr("hoist.length0"), vr("hoist.rate0")], &[1.0, -0.5]),
        OK
    );
    inst.initialize();
    let mut t = 0.0;
    for _ in 0..6 {
        assert_eq!(inst.do_step(t, 0.5), OK, "a warning does not fail the step");
        t += 0.5;
    }
    let log = inst.log.take();
    let warnings: Vec<_> = log
        .iter()
        .filter(|m| m.category == "logStatusWarning")
        .collect();
    assert!(warnings.iter().all(|m| m.status == WARNING));
    let texts: std::collections::HashSet<_> = warnings.iter().map(|m| &m.text).collect();
    assert_eq!(
        texts.len(),
        warnings.len(),
        "each once, not every step: {log:?}"
    );
    assert!(
        warnings.iter().any(|m| m.text.contains("solver.dt")),
        "{log:?}"
    );
    let events: Vec<_> = log.iter().filter(|m| m.category == "logEvents").collect();
    assert_eq!(events.len(), 1, "{log:?}");
    assert!(
        events[0].text.contains("hoist.minLength"),
        "{:?}",
        events[0]
    );

    // With logging off, neither reaches the master.
    let (quiet, _) =
        fmu.instantiate_raw(Some("quiet"), 1, Some(gantry_crane::fmi::GUID), None, false);
    let quiet = quiet.unwrap();
    assert_eq!(quiet.set_real(&[vr("solver.dt")], &[0.5]), OK);
    quiet.initialize();
    assert_eq!(quiet.do_step(0.0, 0.5), OK);
    assert!(quiet.log.take().is_empty());
}
