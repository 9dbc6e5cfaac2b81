//! The 34 exported functions of FMI 2.0 (25 common, 9 Co-Simulation), unprefixed, C calling
//! convention: the shared shell's ([`fmi2::export_fmi2!`], invoked at the crate root) over this
//! FMU's [`GantryCrane`](super::gantry_crane::GantryCrane) model; the shell checks the pointers, contains panics,
//! checks the allowed-state table and logs every refusal; the model's behaviour is the
//! instance's. Re-exported here under one path for in-process callers (tests, the fuzzing
//! harness).

pub use crate::fmi2_exports::*;

#[cfg(test)]
mod tests {
    use std::ffi::CString;

    use fmi2::shell::{call_on, component};

    use super::*;
    use crate::fmi::gantry_crane::GantryCrane;
    use crate::fmi::states::{Function, Phase};
    use crate::fmi::types::*;
    use crate::fmi::GUID;
    use fmi2::shell::Instance;

    fn instance_ptr() -> Fmi2Component {
        let guid = CString::new(GUID).unwrap();
        // SAFETY: valid C strings; no callbacks (nothing is logged).
        let c = unsafe {
            fmi2Instantiate(
                c"panics".as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                FMI2_FALSE,
                FMI2_TRUE,
            )
        };
        assert!(!c.is_null());
        c
    }

    fn phase(c: Fmi2Component) -> Phase {
        // SAFETY: `c` is a live instance and no other reference to it is held.
        unsafe { component::<Instance<GantryCrane>>(c) }
            .expect("live")
            .fmu
            .base
            .phase
    }

    #[test]
    fn a_panic_inside_a_call_is_contained_and_puts_the_instance_in_the_error_state() {
        let c = instance_ptr();
        // SAFETY: `c` is the live instance made above.
        let status = unsafe {
            call_on::<Instance<GantryCrane>>(c, Function::SetupExperiment, |_| panic!("a bug"))
        };
        assert_eq!(status, Fmi2Status::Error);
        let phase_now = phase(c);
        assert_eq!(phase_now, Phase::Error);
        // In the error state only reading, restoring, reset and free remain.
        // SAFETY: `c` is live; the arguments are valid for each call.
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Error);
            let mut t = 0.0;
            assert_eq!(
                fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t),
                Fmi2Status::Error
            );
            assert_eq!(fmi2Reset(c), Fmi2Status::Ok);
            assert_eq!(phase(c), Phase::Instantiated);
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn a_pointer_that_is_not_an_instance_is_refused() {
        let not_an_instance = Box::into_raw(Box::new([0u64; 64])) as Fmi2Component;
        // SAFETY: the pointer is valid, aligned memory that is not an instance.
        unsafe {
            assert_eq!(
                fmi2EnterInitializationMode(not_an_instance),
                Fmi2Status::Error
            );
            assert_eq!(fmi2DoStep(not_an_instance, 0.0, 0.01, 0), Fmi2Status::Error);
            fmi2FreeInstance(not_an_instance);
            drop(Box::from_raw(not_an_instance as *mut [u64; 64]));
        }
    }
}
