//! The bodies of the 34 exported functions, in the standard's order, over any [`Fmu`];
//! [`crate::export_fmi2!`] wraps each in its `#[no_mangle] extern "C"` shell.

#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's: see the parent module.

use std::ffi::c_int;
use std::panic::catch_unwind;

use super::fmu::{call, null, slice, slice_mut, text, Component};
use super::*;
use crate::logger::{Category, Logger};
use crate::states::{Function, Phase};
use crate::types::*;
use crate::uri::resource_path;

pub unsafe fn set_debug_logging<F: Fmu>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    call::<F>(c, Function::SetDebugLogging, |inst| {
        // SAFETY: FMI contract: `categories` holds `n` strings.
        let list = unsafe { slice(categories, n) }.ok_or_else(|| null("categories"))?;
        let mut names = Vec::with_capacity(list.len());
        for &s in list {
            // SAFETY: each entry is NULL or a NUL-terminated string (FMI contract).
            names.push(unsafe { text(s) }.ok_or_else(|| null("categories[i]"))?);
        }
        inst.fmu
            .base()
            .logger
            .set_debug_logging(logging_on != FMI2_FALSE, &names)
            .map_err(Failure::error)?;
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn instantiate<F: Fmu>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(|| {
        // SAFETY: `functions` is NULL or points to the master's callback struct, which must
        // outlive the instance (FMI 2.0 §2.1.5).
        let callbacks = unsafe { functions.as_ref() };
        let (callback, environment) = callbacks
            .map(|f| (f.logger, f.component_environment))
            .unwrap_or((None, std::ptr::null_mut()));
        // SAFETY: NULL or NUL-terminated (FMI contract).
        let name = unsafe { text(instance_name) };
        // SAFETY: as above.
        let guid = unsafe { text(guid) };
        // SAFETY: as above.
        let location = unsafe { text(resource_location) };
        let on = logging_on != FMI2_FALSE;
        let logger = Logger::new(callback, environment, name.as_deref().unwrap_or(""), on);
        let refuse = |message: String| {
            logger.log(
                Fmi2Status::Error,
                Category::StatusError,
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut()
        };
        let Some(name) = name else {
            return refuse("instanceName is NULL".into());
        };
        if fmu_type != FMI2_CO_SIMULATION {
            return refuse(format!(
                "fmuType = {fmu_type} is not supported: {} is a Co-Simulation FMU \
                 (fmi2CoSimulation = {FMI2_CO_SIMULATION})",
                F::MODEL_IDENTIFIER
            ));
        }
        if guid.as_deref() != Some(F::GUID) {
            let other = guid.map_or("NULL".to_string(), |g| format!("{g:?}"));
            return refuse(format!(
                "fmuGUID {other} does not match this binary's guid {}: the model description \
                 and the binary come from different builds",
                F::GUID
            ));
        }
        // Resources are optional: a location that cannot be read is only a warning.
        let resources = match location.as_deref() {
            None | Some("") => None,
            Some(uri) => match resource_path(uri) {
                Ok(path) => Some(path),
                Err(message) => {
                    logger.log(
                        Fmi2Status::Warning,
                        Category::StatusWarning,
                        &format!("fmi2Instantiate: {message}; resources are not used"),
                    );
                    None
                }
            },
        };
        let base = Base::new(logger, on);
        base.log_call(|| {
            format!(
                "fmi2Instantiate({name:?}, guid {}, resources {resources:?})",
                F::GUID
            )
        });
        Component::into_raw(F::new(base, &name, resources))
    });
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<F: Fmu>(c: Fmi2Component) {
    // SAFETY: the FMI contract on `c`; after this call the master never uses it again.
    unsafe { Component::<F>::free(c) }
}

pub unsafe fn setup_experiment<F: Fmu>(
    c: Fmi2Component,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    call::<F>(c, Function::SetupExperiment, |inst| {
        let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
        inst.fmu
            .base()
            .log_call(|| format!("fmi2SetupExperiment(start {start_time}, stop {stop:?})"));
        inst.fmu.setup_experiment(start_time, stop)
    })
}

/// A transition of the state machine that always succeeds.
fn enter<F: Fmu>(c: Fmi2Component, function: Function, phase: Phase) -> Fmi2Status {
    call::<F>(c, function, |inst| {
        inst.fmu.base().phase = phase;
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn enter_initialization_mode<F: Fmu>(c: Fmi2Component) -> Fmi2Status {
    enter::<F>(
        c,
        Function::EnterInitializationMode,
        Phase::InitializationMode,
    )
}

pub unsafe fn exit_initialization_mode<F: Fmu>(c: Fmi2Component) -> Fmi2Status {
    call::<F>(c, Function::ExitInitializationMode, |inst| {
        let status = inst.fmu.exit_initialization_mode()?;
        inst.fmu.base().phase = Phase::StepComplete;
        Ok(status)
    })
}

pub unsafe fn terminate<F: Fmu>(c: Fmi2Component) -> Fmi2Status {
    enter::<F>(c, Function::Terminate, Phase::Terminated)
}

pub unsafe fn reset<F: Fmu>(c: Fmi2Component) -> Fmi2Status {
    call::<F>(c, Function::Reset, |inst| {
        inst.fmu.base().reset()?;
        inst.fmu.reset();
        Ok(Fmi2Status::Ok)
    })
}

/// fmi2Get{Real,Integer,Boolean}.
///
/// # Safety
/// The FMI contract on `c`; `vr` and `value` hold `nvr` elements.
pub unsafe fn get<F: Fmu, T>(
    c: Fmi2Component,
    function: Function,
    kind: Kind,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: fn(Value) -> T,
) -> Fmi2Status {
    call::<F>(c, function, |inst| {
        // SAFETY: FMI contract: `vr` holds `nvr` value references.
        let vrs = unsafe { slice(vr, nvr) }.ok_or_else(|| null("vr"))?;
        // SAFETY: FMI contract: `value` holds `nvr` writable values, apart from `vr`.
        let out = unsafe { slice_mut(value, nvr) }.ok_or_else(|| null("value"))?;
        inst.fmu.get(vrs, kind, |k, v| out[k] = convert(v))
    })
}

/// fmi2Set{Real,Integer,Boolean}.
///
/// # Safety
/// The FMI contract on `c`; `vr` and `value` hold `nvr` elements.
pub unsafe fn set<F: Fmu, T: Copy>(
    c: Fmi2Component,
    function: Function,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: fn(T) -> Value,
) -> Fmi2Status {
    call::<F>(c, function, |inst| {
        // SAFETY: FMI contract: `vr` holds `nvr` value references.
        let vrs = unsafe { slice(vr, nvr) }.ok_or_else(|| null("vr"))?;
        // SAFETY: FMI contract: `value` holds `nvr` values.
        let values = unsafe { slice(value, nvr) }.ok_or_else(|| null("value"))?;
        inst.fmu.set(vrs, values.iter().map(|&v| convert(v)))
    })
}

/// fmi2GetString / fmi2SetString: the FMU has no String variables.
///
/// # Safety
/// The FMI contract on `c`; `vr` holds `nvr` elements.
pub unsafe fn no_strings<F: Fmu>(
    c: Fmi2Component,
    function: Function,
    vr: *const Fmi2ValueReference,
    nvr: usize,
) -> Fmi2Status {
    call::<F>(c, function, |_| {
        // SAFETY: FMI contract: `vr` holds `nvr` value references.
        let vrs = unsafe { slice(vr, nvr) }.ok_or_else(|| null("vr"))?;
        match vrs.first() {
            None => Ok(Fmi2Status::Ok),
            Some(vr) => Err(Failure::error(format!(
                "value reference {vr} is not a String variable: this FMU has none"
            ))),
        }
    })
}

/// Value conversions for the exported getters and setters (the type is checked before).
pub fn real_of(v: Value) -> Fmi2Real {
    v.number()
}

/// As [`real_of`], for Integer variables.
pub fn integer_of(v: Value) -> Fmi2Integer {
    match v {
        Value::Integer(n) => n,
        other => other.number() as Fmi2Integer,
    }
}

/// As [`real_of`], for Boolean variables.
pub fn boolean_of(v: Value) -> Fmi2Boolean {
    Fmi2Boolean::from(v.number() != 0.0)
}

/// A Boolean argument as a value.
pub fn boolean_value(b: Fmi2Boolean) -> Value {
    Value::Boolean(b != FMI2_FALSE)
}

/// An FMU-state function: refused with [`NO_FMU_STATE`] if the FMU provides none.
fn with_states<F: Fmu>(
    c: Fmi2Component,
    function: Function,
    body: impl FnOnce(&mut Component<F>) -> Outcome,
) -> Fmi2Status {
    call::<F>(c, function, |inst| {
        if !F::FMU_STATES {
            return Err(Failure::error(NO_FMU_STATE));
        }
        body(inst)
    })
}

pub unsafe fn get_fmu_state<F: Fmu>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with_states::<F>(c, Function::GetFMUstate, |inst| {
        // SAFETY: `state` is NULL or points to a writable state handle (FMI contract).
        let handle = unsafe { state.as_mut() }.ok_or_else(|| null("FMUstate"))?;
        let captured = inst.fmu.get_fmu_state()?;
        *handle = inst.states.keep(*handle as usize, captured)? as Fmi2FmuState;
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn set_fmu_state<F: Fmu>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    with_states::<F>(c, Function::SetFMUstate, |inst| {
        let state = inst.states.get(state as usize)?;
        inst.fmu.set_fmu_state(state)
    })
}

pub unsafe fn free_fmu_state<F: Fmu>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with_states::<F>(c, Function::FreeFMUstate, |inst| {
        // SAFETY: `state` is NULL or points to a state handle (FMI contract).
        let Some(handle) = (unsafe { state.as_mut() }) else {
            return Ok(Fmi2Status::Ok);
        };
        if handle.is_null() {
            return Ok(Fmi2Status::Ok);
        }
        inst.states.free(*handle as usize)?;
        *handle = std::ptr::null_mut();
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn serialized_fmu_state_size<F: Fmu>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    with_states::<F>(c, Function::SerializedFMUstateSize, |inst| {
        // SAFETY: `size` is NULL or writable (FMI contract).
        let size = unsafe { size.as_mut() }.ok_or_else(|| null("size"))?;
        *size = F::serialize_fmu_state(inst.states.get(state as usize)?)?.len();
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn serialize_fmu_state<F: Fmu>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    serialized: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    with_states::<F>(c, Function::SerializeFMUstate, |inst| {
        let bytes = F::serialize_fmu_state(inst.states.get(state as usize)?)?;
        if size < bytes.len() {
            return Err(Failure::error(format!(
                "size = {size} is too small: the state needs {} bytes \
                 (fmi2SerializedFMUstateSize)",
                bytes.len()
            )));
        }
        // SAFETY: FMI contract: `serialized` holds `size` writable bytes.
        let out = unsafe { slice_mut(serialized.cast::<u8>(), size) }
            .ok_or_else(|| null("serializedState"))?;
        out[..bytes.len()].copy_from_slice(&bytes);
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn deserialize_fmu_state<F: Fmu>(
    c: Fmi2Component,
    serialized: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_states::<F>(c, Function::DeSerializeFMUstate, |inst| {
        // SAFETY: FMI contract: `serialized` holds `size` bytes.
        let bytes = unsafe { slice(serialized.cast::<u8>(), size) }
            .ok_or_else(|| null("serializedState"))?;
        // SAFETY: FMI contract: `state` is NULL or a writable handle.
        let handle = unsafe { state.as_mut() }.ok_or_else(|| null("FMUstate"))?;
        let restored = F::deserialize_fmu_state(bytes)?;
        *handle = inst.states.keep(*handle as usize, restored)? as Fmi2FmuState;
        Ok(Fmi2Status::Ok)
    })
}

/// Any function the model description declares unsupported: fmi2Error with `why`, after the
/// state table check.
///
/// # Safety
/// The FMI contract on `c`.
pub unsafe fn unsupported<F: Fmu>(c: Fmi2Component, function: Function, why: &str) -> Fmi2Status {
    call::<F>(c, function, |_| Err(Failure::error(why)))
}

pub unsafe fn do_step<F: Fmu>(c: Fmi2Component, t: Fmi2Real, h: Fmi2Real) -> Fmi2Status {
    call::<F>(c, Function::DoStep, |inst| {
        inst.fmu.base().log_call(|| format!("fmi2DoStep({t}, {h})"));
        inst.fmu.do_step(t, h)
    })
}

pub unsafe fn cancel_step<F: Fmu>(c: Fmi2Component) -> Fmi2Status {
    // Allowed in no state (see the table): the refusal message says why.
    call::<F>(c, Function::CancelStep, |_| Ok(Fmi2Status::Ok))
}

/// fmi2GetStatus and fmi2GetStringStatus: no step is ever pending.
///
/// # Safety
/// The FMI contract on `c`.
pub unsafe fn get_status<F: Fmu>(c: Fmi2Component, function: Function, s: c_int) -> Fmi2Status {
    call::<F>(c, function, |_| {
        Err(Failure::discard(format!(
            "status kind {s} is not available: fmi2DoStep is synchronous and never returns \
             fmi2Pending"
        )))
    })
}

pub unsafe fn get_real_status<F: Fmu>(
    c: Fmi2Component,
    s: c_int,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    call::<F>(c, Function::GetRealStatus, |inst| {
        if s != FMI2_LAST_SUCCESSFUL_TIME {
            return Err(Failure::discard(format!(
                "status kind {s} is not a Real status (fmi2LastSuccessfulTime = \
                 {FMI2_LAST_SUCCESSFUL_TIME})"
            )));
        }
        // SAFETY: `value` is NULL or writable (FMI contract).
        let value = unsafe { value.as_mut() }.ok_or_else(|| null("value"))?;
        *value = inst.fmu.time();
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn get_integer_status<F: Fmu>(c: Fmi2Component, s: c_int) -> Fmi2Status {
    call::<F>(c, Function::GetIntegerStatus, |_| {
        Err(Failure::discard(format!(
            "status kind {s}: FMI 2.0 defines no Integer status"
        )))
    })
}

pub unsafe fn get_boolean_status<F: Fmu>(
    c: Fmi2Component,
    s: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    call::<F>(c, Function::GetBooleanStatus, |_| {
        if s != FMI2_TERMINATED {
            return Err(Failure::discard(format!(
                "status kind {s} is not a Boolean status (fmi2Terminated = {FMI2_TERMINATED})"
            )));
        }
        // SAFETY: `value` is NULL or writable (FMI contract).
        let value = unsafe { value.as_mut() }.ok_or_else(|| null("value"))?;
        // The model never asks the master to end the simulation.
        *value = FMI2_FALSE;
        Ok(Fmi2Status::Ok)
    })
}
