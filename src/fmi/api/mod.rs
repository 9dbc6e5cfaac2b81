//! The 34 exported functions of FMI 2.0 (25 common, 9 Co-Simulation), unprefixed, C calling
//! convention. Each is a thin shell: check the pointers, `catch_unwind`, check the
//! allowed-state table ([`Function::allowed`]) in `call`, delegate to safe [`Instance`]
//! methods, and turn a [`Failure`] into its status and a log message. One file per part of
//! the standard: [`lifecycle`], [`values`], [`state`], [`stepping`].
//!
//! Pointer contract (FMI 2.0 §2.1): `c` is a value returned by fmi2Instantiate and not yet
//! freed; array arguments hold at least the number of elements their count says. NULL
//! pointers are refused with fmi2Error; everything else the standard leaves undefined is
//! the master's responsibility.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's, stated above.

use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::instance::{Failure, Instance, Outcome, INSTANCE_MAGIC};
use super::states::{Function, Phase};
use super::types::*;

pub mod lifecycle;
pub mod state;
pub mod stepping;
pub mod values;

// All 34 functions under one path, for in-process callers (tests, a fuzzing harness).
pub use lifecycle::*;
pub use state::*;
pub use stepping::*;
pub use values::*;

/// The instance behind `c`, or `None` for NULL or a pointer that is not a live instance.
///
/// # Safety
/// `c` is NULL or points to readable memory (FMI: a component from fmi2Instantiate).
unsafe fn instance<'a>(c: Fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Instance>()) {
        return None;
    }
    // SAFETY: non-NULL and aligned, and by the caller's contract readable; `Instance` is
    // `repr(C)` with `magic: u64` first, so this reads only that word.
    let magic = unsafe { c.cast::<u64>().read() };
    if magic != INSTANCE_MAGIC {
        return None;
    }
    // SAFETY: the magic says `c` came from fmi2Instantiate (a `Box<Instance>` leaked to the
    // master) and is not freed; the master does not call into one instance from two threads
    // at once, so this is the only live reference.
    Some(unsafe { &mut *(c as *mut Instance) })
}

/// Runs `body` on the instance if `function` is allowed in its state; every refusal, error
/// and panic is logged and mapped to a status here, in one place.
fn call(
    c: Fmi2Component,
    function: Function,
    body: impl FnOnce(&mut Instance) -> Outcome,
) -> Fmi2Status {
    // SAFETY: see `instance`; the FMI contract on `c`.
    let Some(inst) = (unsafe { instance(c) }) else {
        return Fmi2Status::Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        if !function.allowed(inst.phase) {
            return Err(Failure::error(function.refusal(inst.phase)));
        }
        body(&mut *inst)
    }));
    match result {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => {
            inst.report(function, &failure);
            failure.status
        }
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            inst.phase = Phase::Error;
            inst.report(
                function,
                &Failure::error(format!(
                    "internal error ({what}); the instance is in the error state: \
                     call fmi2SetFMUstate, fmi2Reset or fmi2FreeInstance"
                )),
            );
            Fmi2Status::Error
        }
    }
}

fn null(name: &str) -> Failure {
    Failure::error(format!("argument {name} is NULL"))
}

/// `n` elements at `p` as a slice; `None` for a NULL pointer with `n` > 0.
///
/// # Safety
/// `p` is NULL or points to `n` initialised elements that stay valid and unaliased by
/// writes for `'a`.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and the caller guarantees `n` valid elements.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable elements at `p`; `None` for a NULL pointer with `n` > 0.
///
/// # Safety
/// `p` is NULL or points to `n` writable elements not otherwise accessed during `'a`.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and the caller guarantees `n` writable, unaliased elements.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A C string argument as Rust text (lossy), or `None` for NULL.
///
/// # Safety
/// `s` is NULL or a NUL-terminated string.
unsafe fn text(s: Fmi2String) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::logger::Logger;

    fn instance_ptr() -> Fmi2Component {
        let logger = Logger::new(None, std::ptr::null_mut(), "panics", true);
        Box::into_raw(Box::new(Instance::new("panics", logger, true, None))) as Fmi2Component
    }

    #[test]
    fn a_panic_inside_a_call_is_contained_and_puts_the_instance_in_the_error_state() {
        let c = instance_ptr();
        let status = call(c, Function::SetupExperiment, |_| panic!("a bug"));
        assert_eq!(status, Fmi2Status::Error);
        // SAFETY: `c` is the live instance made above.
        let phase = unsafe { instance(c) }.expect("live").phase;
        assert_eq!(phase, Phase::Error);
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
            assert_eq!(instance(c).expect("live").phase, Phase::Instantiated);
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
