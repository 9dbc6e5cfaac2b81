//! What an FMU's instance must provide to the shell ([`Fmu`]), what every instance has
//! whatever its model ([`Base`]), and the one place where an `fmi2Component` becomes a
//! reference ([`call`]): pointer and magic checks, `catch_unwind`, the allowed-state table,
//! and a logged message for every refusal.

use std::collections::HashMap;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use super::{Kind, Value};
use crate::logger::{Category, Logger};
use crate::states::{Function, Phase};
use crate::types::*;

/// Why a call did not succeed: the status to return and the message for the logger.
#[derive(Debug)]
pub struct Failure {
    pub status: Fmi2Status,
    pub message: String,
}

impl Failure {
    /// An fmi2Error with its reason.
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: Fmi2Status::Error,
            message: message.into(),
        }
    }

    /// An fmi2Discard with its reason (a status the FMU cannot give).
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            status: Fmi2Status::Discard,
            message: message.into(),
        }
    }
}

/// The outcome of an instance operation.
pub type Outcome<T = Fmi2Status> = Result<T, Failure>;

/// The reason the FMU-state functions give when an FMU does not provide them.
pub const NO_FMU_STATE: &str =
    "FMU states are not provided (canGetAndSetFMUstate=\"false\", canSerializeFMUstate=\"false\")";

/// What every instance has: the master's logger, the state of the FMI state machine, and the
/// `loggingOn` of fmi2Instantiate (which fmi2Reset goes back to).
pub struct Base {
    pub logger: Logger,
    pub phase: Phase,
    logging_on: bool,
}

impl Base {
    /// The base of a freshly instantiated instance.
    pub fn new(logger: Logger, logging_on: bool) -> Self {
        Self {
            logger,
            phase: Phase::Instantiated,
            logging_on,
        }
    }

    /// Logs a call (category logCalls), building the text only if someone listens.
    pub fn log_call(&self, text: impl FnOnce() -> String) {
        if self.logger.enabled(Category::Calls) {
            self.logger.log(Fmi2Status::Ok, Category::Calls, &text());
        }
    }

    /// Logs an fmi2Error / fmi2Discard / internal fault of `function`.
    pub fn report(&self, function: Function, failure: &Failure) {
        let category = if failure.status >= Fmi2Status::Error {
            Category::StatusError
        } else {
            Category::StatusWarning
        };
        self.logger.log(
            failure.status,
            category,
            &format!("{}: {}", function.name(), failure.message),
        );
    }

    /// fmi2Reset of the logger's categories and the state machine.
    pub(super) fn reset(&mut self) -> Outcome<()> {
        self.logger
            .set_debug_logging(self.logging_on, &[])
            .map_err(Failure::error)?;
        self.phase = Phase::Instantiated;
        Ok(())
    }
}

/// One FMU's instance in safe Rust: what the 34 C functions delegate to once the shell has
/// checked the pointers and the allowed-state table. The shell keeps the state machine
/// (enter and exit initialization mode, terminate, reset, the error state) and the FMU-state
/// handles; an error of a method is a refusal that must leave the instance as it was.
pub trait Fmu: Sized + 'static {
    /// The model description's modelIdentifier (also names the instance magic).
    const MODEL_IDENTIFIER: &'static str;
    /// The guid fmi2Instantiate must be given.
    const GUID: &'static str;
    /// Whether the FMU-state functions are provided (canGetAndSetFMUstate,
    /// canSerializeFMUstate); if not they answer fmi2Error with [`NO_FMU_STATE`], and the
    /// state methods below are never called.
    const FMU_STATES: bool = false;
    /// A complete copy of the instance's state (what an `fmi2FMUstate` points to).
    type State;

    /// A freshly instantiated instance; fmi2Instantiate has checked the type and the guid.
    fn new(base: Base, name: &str, resources: Option<PathBuf>) -> Self;
    /// The instance's [`Base`].
    fn base(&mut self) -> &mut Base;
    /// The FMU's time.
    fn time(&self) -> f64;
    /// fmi2SetupExperiment (the tolerance is the model's business: none uses it).
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Outcome;
    /// fmi2ExitInitializationMode before the shell enters step complete; on an error the
    /// instance stays in initialization mode, so that the master can correct a parameter.
    fn exit_initialization_mode(&mut self) -> Outcome;
    /// fmi2Reset of everything but the [`Base`], which the shell resets.
    fn reset(&mut self);
    /// fmi2Get*: calls `write(k, value)` for the k-th value reference, all of type `kind`.
    fn get(
        &mut self,
        vrs: &[Fmi2ValueReference],
        kind: Kind,
        write: impl FnMut(usize, Value),
    ) -> Outcome;
    /// fmi2Set*: all or nothing.
    fn set(&mut self, vrs: &[Fmi2ValueReference], values: impl Iterator<Item = Value>) -> Outcome;
    /// fmi2DoStep from communication point `t` by `h`, all or nothing.
    fn do_step(&mut self, t: f64, h: f64) -> Outcome;

    /// fmi2GetFMUstate: the complete state.
    fn get_fmu_state(&self) -> Outcome<Self::State> {
        Err(Failure::error(NO_FMU_STATE))
    }
    /// fmi2SetFMUstate: all or nothing.
    fn set_fmu_state(&mut self, _state: &Self::State) -> Outcome {
        Err(Failure::error(NO_FMU_STATE))
    }
    /// fmi2SerializeFMUstate's bytes of a state.
    fn serialize_fmu_state(_state: &Self::State) -> Outcome<Vec<u8>> {
        Err(Failure::error(NO_FMU_STATE))
    }
    /// fmi2DeSerializeFMUstate: a state from bytes, every field checked.
    fn deserialize_fmu_state(_bytes: &[u8]) -> Outcome<Self::State> {
        Err(Failure::error(NO_FMU_STATE))
    }
}

/// The FMU states handed out by fmi2GetFMUstate / fmi2DeSerializeFMUstate, keyed by address:
/// looking a pointer up here means a stale or foreign pointer is refused, never read. They
/// belong to the master until it frees them, so fmi2Reset leaves them alone.
pub struct FmuStates<S> {
    states: HashMap<usize, Box<S>>,
}

impl<S> FmuStates<S> {
    fn new() -> Self {
        Self {
            states: HashMap::new(),
        }
    }

    /// Stores `state` in the slot `existing` (one of ours, or 0 for a new one); returns its
    /// address.
    pub fn keep(&mut self, existing: usize, state: S) -> Outcome<usize> {
        if existing != 0 {
            let slot = self.states.get_mut(&existing).ok_or_else(|| {
                Failure::error("*FMUstate is neither NULL nor a state of this instance")
            })?;
            **slot = state;
            return Ok(existing);
        }
        let boxed = Box::new(state);
        let address = &*boxed as *const S as usize;
        self.states.insert(address, boxed);
        Ok(address)
    }

    /// The live state at `address`.
    pub fn get(&self, address: usize) -> Outcome<&S> {
        self.states
            .get(&address)
            .map(|b| &**b)
            .ok_or_else(|| Failure::error("the FMUstate is not a live state of this instance"))
    }

    /// fmi2FreeFMUstate of the live state at `address`.
    pub fn free(&mut self, address: usize) -> Outcome {
        self.states
            .remove(&address)
            .ok_or_else(|| Failure::error("the FMUstate is not a live state of this instance"))?;
        Ok(Fmi2Status::Ok)
    }

    /// Number of FMU states currently held.
    pub fn len(&self) -> usize {
        self.states.len()
    }

    /// Whether no FMU state is held.
    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }
}

/// What an `fmi2Component` points to. `repr(C)` puts `magic` first, so a pointer is checked
/// by reading one word before it is taken for a component.
#[repr(C)]
pub struct Component<F: Fmu> {
    magic: u64,
    pub fmu: F,
    pub states: FmuStates<F::State>,
}

/// The magic word of a live component of `F` (different per model identifier, so that a
/// component of another FMU of this workspace is refused).
fn magic<F: Fmu>() -> u64 {
    F::MODEL_IDENTIFIER
        .bytes()
        .fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
        })
        | 1
}

impl<F: Fmu> Component<F> {
    /// A component around a fresh instance, leaked to the master as an `fmi2Component`.
    pub(super) fn into_raw(fmu: F) -> Fmi2Component {
        let component = Self {
            magic: magic::<F>(),
            fmu,
            states: FmuStates::new(),
        };
        Box::into_raw(Box::new(component)) as Fmi2Component
    }

    /// Frees the component behind `c`; NULL or not a live component: nothing happens.
    ///
    /// # Safety
    /// `c` is NULL or points to readable memory (FMI: a component from fmi2Instantiate),
    /// never used again after this call.
    pub(super) unsafe fn free(c: Fmi2Component) {
        // SAFETY: the caller's contract on `c`.
        let Some(component) = (unsafe { component::<F>(c) }) else {
            return;
        };
        component.fmu.base().log_call(|| "fmi2FreeInstance".into());
        component.magic = 0;
        // SAFETY: `c` came from `Box::into_raw` in `into_raw` and is freed exactly once (its
        // magic is cleared above, so a second call is refused if the memory is still ours).
        let boxed = unsafe { Box::from_raw(c as *mut Self) };
        let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
    }
}

/// The component behind `c`, or `None` for NULL or a pointer that is not a live component
/// of `F`.
///
/// # Safety
/// `c` is NULL or points to readable memory (FMI: a component from fmi2Instantiate), and no
/// other reference to the component is live while the result is.
pub unsafe fn component<'a, F: Fmu>(c: Fmi2Component) -> Option<&'a mut Component<F>> {
    if c.is_null() || (c as usize) % std::mem::align_of::<Component<F>>() != 0 {
        return None;
    }
    // SAFETY: non-NULL and aligned, and by the caller's contract readable; `Component` is
    // `repr(C)` with `magic: u64` first, so this reads only that word.
    let word = unsafe { c.cast::<u64>().read() };
    if word != magic::<F>() {
        return None;
    }
    // SAFETY: the magic says `c` came from fmi2Instantiate of this FMU (a leaked
    // `Box<Component<F>>`) and is not freed; the master does not call into one instance from
    // two threads at once, so this is the only live reference.
    Some(unsafe { &mut *(c as *mut Component<F>) })
}

/// `call` for in-process callers (tests): `body` runs as the body of `function` would.
///
/// # Safety
/// As [`component`].
pub unsafe fn call_on<F: Fmu>(
    c: Fmi2Component,
    function: Function,
    body: impl FnOnce(&mut Component<F>) -> Outcome,
) -> Fmi2Status {
    call(c, function, body)
}

/// Runs `body` on the component if `function` is allowed in its state; every refusal, error
/// and panic is logged and mapped to a status here, in one place. A panic puts the instance
/// in the error state. `c` is under the FMI contract of the exported function that calls
/// this (NULL or a component from fmi2Instantiate): only the exported functions call it.
pub(super) fn call<F: Fmu>(
    c: Fmi2Component,
    function: Function,
    body: impl FnOnce(&mut Component<F>) -> Outcome,
) -> Fmi2Status {
    // SAFETY: see `component`; the FMI contract on `c`.
    let Some(component) = (unsafe { component::<F>(c) }) else {
        return Fmi2Status::Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let phase = component.fmu.base().phase;
        if !function.allowed(phase) {
            return Err(Failure::error(function.refusal(phase)));
        }
        body(&mut *component)
    }));
    let base = component.fmu.base();
    match result {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => {
            base.report(function, &failure);
            failure.status
        }
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            base.phase = Phase::Error;
            let recovery = if F::FMU_STATES {
                "call fmi2SetFMUstate, fmi2Reset or fmi2FreeInstance"
            } else {
                "call fmi2Reset or fmi2FreeInstance"
            };
            base.report(
                function,
                &Failure::error(format!(
                    "internal error ({what}); the instance is in the error state: {recovery}"
                )),
            );
            Fmi2Status::Error
        }
    }
}

/// The refusal of a NULL argument.
pub(super) fn null(name: &str) -> Failure {
    Failure::error(format!("argument {name} is NULL"))
}

/// `n` elements at `p` as a slice; `None` for a NULL pointer with `n` > 0.
///
/// # Safety
/// `p` is NULL or points to `n` initialised elements that stay valid and unaliased by
/// writes for `'a`.
pub(super) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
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
pub(super) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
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
pub(super) unsafe fn text(s: Fmi2String) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmu_states_are_found_by_their_address_only_while_they_live() {
        let mut states = FmuStates::new();
        let a = states.keep(0, 1.5_f64).unwrap();
        let b = states.keep(0, 2.5_f64).unwrap();
        assert_ne!(a, b);
        assert_eq!(*states.get(a).unwrap(), 1.5);
        // Reusing a handle overwrites that state in place.
        assert_eq!(states.keep(a, 3.5).unwrap(), a);
        assert_eq!(*states.get(a).unwrap(), 3.5);
        assert_eq!(states.len(), 2);
        // A pointer that is not one of ours is refused, never read.
        assert!(states.keep(a + 1, 0.0).is_err());
        assert!(states.get(a + 1).is_err());
        states.free(a).unwrap();
        assert!(states.get(a).is_err(), "freed");
        assert!(states.free(a).is_err(), "freed twice");
        states.free(b).unwrap();
        assert!(states.is_empty());
    }
}
