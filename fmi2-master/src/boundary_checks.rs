//! Checks every FMU of the workspace passes at its C ABI, for the FMU crates' boundary tests:
//! all 34 functions exported, instantiation refusing a foreign guid, the wrong FMU type and a
//! NULL name with a logged reason, calls out of order and bad pointers refused as fmi2Error
//! with a reason, and (for an FMU without them) FMU states refused naming the capability.

use std::ffi::c_void;

use crate::{Fmu, ERROR};

/// The FMU exports every one of the 34 fmi2 functions.
pub fn exports_all_34_functions(fmu: &Fmu) {
    assert_eq!(fmu.missing_functions(), Vec::<&str>::new());
}

/// fmi2Instantiate refuses another guid, Model Exchange and a NULL instance name, each with a
/// message.
pub fn instantiation_refuses_a_wrong_guid_type_or_name(fmu: &Fmu, guid: &str) {
    let resources = Some("file:///tmp/resources");
    let (inst, log) = fmu.instantiate_raw(Some("x"), 1, Some("{0}"), resources, true);
    assert!(inst.is_none());
    assert!(log[0].text.contains("does not match this binary's guid"));
    let (inst, log) = fmu.instantiate_raw(Some("x"), 0, Some(guid), resources, true);
    assert!(inst.is_none() && log[0].text.contains("Co-Simulation"));
    let (inst, log) = fmu.instantiate_raw(None, 1, Some(guid), resources, true);
    assert!(inst.is_none() && log[0].text.contains("instanceName is NULL"));
}

/// A step before initialization, an exit without an enter, a NULL or foreign component and
/// NULL arrays are each an fmi2Error with its reason, and the instance goes on; freeing NULL
/// is harmless. `name`: the instance's name.
pub fn calls_out_of_order_and_bad_pointers_are_refused(fmu: &Fmu, name: &str) {
    let inst = fmu.instantiate(name);
    assert_eq!(inst.do_step(0.0, 0.01), ERROR);
    inst.expect_error(&["fmi2DoStep is not allowed in state instantiated"]);
    assert_eq!(inst.exit(), ERROR);
    assert_eq!(inst.errors().len(), 1);
    assert_eq!(
        fmu.call_raw("fmi2EnterInitializationMode", std::ptr::null_mut()),
        ERROR
    );
    let mut not_an_instance = [0u64; 16];
    let p = not_an_instance.as_mut_ptr() as *mut c_void;
    assert_eq!(fmu.call_raw("fmi2EnterInitializationMode", p), ERROR);
    assert_eq!(fmu.do_step_raw(p, 0.0, 0.01), ERROR);
    inst.enter_initialization();
    // SAFETY: NULL arrays with a count, which the FMU must refuse.
    let status = unsafe { inst.get_real_raw(std::ptr::null(), 1, std::ptr::null_mut()) };
    assert_eq!(status, ERROR);
    inst.expect_error(&["argument vr is NULL"]);
    fmu.free_raw(std::ptr::null_mut());
}

/// An FMU without FMU states (`canGetAndSetFMUstate="false"`) refuses fmi2GetFMUstate naming
/// the capability.
pub fn fmu_states_are_refused_naming_the_capability(fmu: &Fmu, name: &str) {
    let inst = fmu.instantiate(name);
    inst.enter_initialization();
    let mut state = std::ptr::null_mut();
    assert_eq!(inst.get_state(&mut state), ERROR);
    inst.expect_error(&["canGetAndSetFMUstate"]);
}

/// The four checks above as the `#[test]`s of an FMU crate's boundary test without FMU states:
/// `boundary_tests!(load, GUID, "instance name")` with `load()` giving the loaded [`Fmu`].
#[macro_export]
macro_rules! boundary_tests {
    ($load:path, $guid:expr, $name:expr) => {
        #[test]
        fn all_34_functions_are_exported() {
            $crate::boundary_checks::exports_all_34_functions(&$load());
        }

        #[test]
        fn instantiate_refuses_a_wrong_guid_type_or_name_with_a_message() {
            $crate::boundary_checks::instantiation_refuses_a_wrong_guid_type_or_name(
                &$load(),
                $guid,
            );
        }

        #[test]
        fn calls_out_of_order_and_bad_pointers_are_errors_with_a_reason() {
            $crate::boundary_checks::calls_out_of_order_and_bad_pointers_are_refused(
                &$load(),
                $name,
            );
        }

        #[test]
        fn fmu_states_are_refused_naming_the_capability() {
            $crate::boundary_checks::fmu_states_are_refused_naming_the_capability(&$load(), $name);
        }
    };
}
