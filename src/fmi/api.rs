//! The 34 exported functions of FMI 2.0 (25 common, 9 Co-Simulation), unprefixed, C calling
//! convention. Each is a thin shell: check the pointers, `catch_unwind`, check the
//! allowed-state table ([`Function::allowed`]) in [`call`], delegate to safe [`Instance`]
//! methods, and turn a [`Failure`] into its status and a log message.
//!
//! Pointer contract (FMI 2.0 §2.1): `c` is a value returned by fmi2Instantiate and not yet
//! freed; array arguments hold at least the number of elements their count says. NULL
//! pointers are refused with fmi2Error; everything else the standard leaves undefined is
//! the master's responsibility.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's, stated above.

use std::ffi::{c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::bindings::Value;
use super::instance::{Failure, Instance, Outcome, INSTANCE_MAGIC};
use super::logger::{Category, Logger};
use super::states::{Function, Phase};
use super::table::{VarType, GUID};
use super::types::*;
use super::uri::resource_path;

/// The instance behind `c`, or `None` for NULL or a pointer that is not a live instance.
///
/// # Safety
/// `c` is NULL or points to readable memory (FMI: a component from fmi2Instantiate).
unsafe fn instance<'a>(c: Fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() || (c as usize) % std::mem::align_of::<Instance>() != 0 {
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

// ---------------------------------------------------------------------------------------
// Inquire version numbers and set debug logging

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> Fmi2String {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> Fmi2String {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    loggingOn: Fmi2Boolean,
    nCategories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    call(c, Function::SetDebugLogging, |inst| {
        // SAFETY: FMI contract: `categories` holds `nCategories` strings.
        let list = unsafe { slice(categories, nCategories) }.ok_or_else(|| null("categories"))?;
        let mut names = Vec::with_capacity(list.len());
        for &s in list {
            // SAFETY: each entry is NULL or a NUL-terminated string (FMI contract).
            names.push(unsafe { text(s) }.ok_or_else(|| null("categories[i]"))?);
        }
        inst.set_debug_logging(loggingOn != FMI2_FALSE, &names)
    })
}

// ---------------------------------------------------------------------------------------
// Creation and destruction of instances

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: Fmi2String,
    fmuType: c_int,
    fmuGUID: Fmi2String,
    fmuResourceLocation: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    loggingOn: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(|| {
        // SAFETY: `functions` is NULL or points to the master's callback struct, which must
        // outlive the instance (FMI 2.0 §2.1.5).
        let callbacks = unsafe { functions.as_ref() };
        let (callback, environment) = callbacks
            .map(|f| (f.logger, f.component_environment))
            .unwrap_or((None, std::ptr::null_mut()));
        // SAFETY (all three): NULL or NUL-terminated strings (FMI contract).
        let name = unsafe { text(instanceName) };
        // SAFETY: as above.
        let guid = unsafe { text(fmuGUID) };
        // SAFETY: as above.
        let location = unsafe { text(fmuResourceLocation) };
        let logging_on = loggingOn != FMI2_FALSE;
        let logger = Logger::new(
            callback,
            environment,
            name.as_deref().unwrap_or(""),
            logging_on,
        );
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
        if fmuType != FMI2_CO_SIMULATION {
            return refuse(format!(
                "fmuType = {fmuType} is not supported: GantryCrane is a Co-Simulation FMU \
                 (fmi2CoSimulation = {FMI2_CO_SIMULATION})"
            ));
        }
        match guid {
            Some(g) if g == GUID => {}
            other => {
                let other = other.map_or("NULL".to_string(), |g| format!("{g:?}"));
                return refuse(format!(
                    "fmuGUID {other} does not match this binary's guid {GUID}: the model \
                     description and the binary come from different builds"
                ));
            }
        }
        // Resources are optional for this model: a location it cannot read is a warning.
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
        let inst = Instance::new(&name, logger, logging_on, resources);
        inst.log_call(|| {
            format!(
                "fmi2Instantiate({name:?}, guid {GUID}, resources {:?})",
                inst.resources
            )
        });
        Box::into_raw(Box::new(inst)) as Fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    // SAFETY: the FMI contract on `c`; after this call the master never uses it again.
    let Some(inst) = (unsafe { instance(c) }) else {
        return;
    };
    inst.log_call(|| "fmi2FreeInstance".into());
    inst.magic = 0;
    // SAFETY: `c` came from `Box::into_raw` in fmi2Instantiate and is freed exactly once
    // (its magic is cleared above, so a second call is refused if the memory is still ours).
    let boxed = unsafe { Box::from_raw(c as *mut Instance) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

// ---------------------------------------------------------------------------------------
// Initialization, termination, reset

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _toleranceDefined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    startTime: Fmi2Real,
    stopTimeDefined: Fmi2Boolean,
    stopTime: Fmi2Real,
) -> Fmi2Status {
    call(c, Function::SetupExperiment, |inst| {
        let stop = (stopTimeDefined != FMI2_FALSE).then_some(stopTime);
        inst.log_call(|| format!("fmi2SetupExperiment(start {startTime}, stop {stop:?})"));
        inst.setup_experiment(startTime, stop)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    call(
        c,
        Function::EnterInitializationMode,
        Instance::enter_initialization_mode,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    call(
        c,
        Function::ExitInitializationMode,
        Instance::exit_initialization_mode,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    call(c, Function::Terminate, Instance::terminate)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    call(c, Function::Reset, Instance::reset)
}

// ---------------------------------------------------------------------------------------
// Getting and setting variable values

/// The common body of fmi2Get{Real,Integer,Boolean}.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements (FMI contract).
unsafe fn get_values<T>(
    c: Fmi2Component,
    function: Function,
    ty: VarType,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: fn(Value) -> T,
) -> Fmi2Status {
    call(c, function, |inst| {
        // SAFETY: FMI contract: `vr` holds `nvr` value references.
        let vrs = unsafe { slice(vr, nvr) }.ok_or_else(|| null("vr"))?;
        // SAFETY: FMI contract: `value` holds `nvr` writable values, apart from `vr`.
        let out = unsafe { slice_mut(value, nvr) }.ok_or_else(|| null("value"))?;
        inst.get(vrs, ty, |k, v| out[k] = convert(v))
    })
}

/// The common body of fmi2Set{Real,Integer,Boolean}.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements (FMI contract).
unsafe fn set_values<T: Copy>(
    c: Fmi2Component,
    function: Function,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: fn(T) -> Value,
) -> Fmi2Status {
    call(c, function, |inst| {
        // SAFETY: FMI contract: `vr` holds `nvr` value references.
        let vrs = unsafe { slice(vr, nvr) }.ok_or_else(|| null("vr"))?;
        // SAFETY: FMI contract: `value` holds `nvr` values.
        let values = unsafe { slice(value, nvr) }.ok_or_else(|| null("value"))?;
        inst.set(vrs, values.iter().map(|&v| convert(v)))
    })
}

fn real_of(v: Value) -> Fmi2Real {
    match v {
        Value::Real(x) => x,
        _ => unreachable!("type checked by Instance::get"),
    }
}

fn integer_of(v: Value) -> Fmi2Integer {
    match v {
        Value::Integer(n) => n,
        _ => unreachable!("type checked by Instance::get"),
    }
}

fn boolean_of(v: Value) -> Fmi2Boolean {
    match v {
        Value::Boolean(b) => Fmi2Boolean::from(b),
        _ => unreachable!("type checked by Instance::get"),
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe { get_values(c, Function::GetReal, VarType::Real, vr, nvr, value, real_of) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe {
        get_values(
            c,
            Function::GetInteger,
            VarType::Integer,
            vr,
            nvr,
            value,
            integer_of,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe {
        get_values(
            c,
            Function::GetBoolean,
            VarType::Boolean,
            vr,
            nvr,
            value,
            boolean_of,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    call(c, Function::GetString, |_| {
        // SAFETY: FMI contract: `nvr` value references.
        let vrs = unsafe { slice(vr, nvr) }.ok_or_else(|| null("vr"))?;
        match vrs.first() {
            None => Ok(Fmi2Status::Ok),
            Some(vr) => Err(Failure::error(format!(
                "value reference {vr} is not a String variable: this FMU has none"
            ))),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe { set_values(c, Function::SetReal, vr, nvr, value, Value::Real) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe { set_values(c, Function::SetInteger, vr, nvr, value, Value::Integer) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded FMI contract.
    unsafe {
        set_values(c, Function::SetBoolean, vr, nvr, value, |b| {
            Value::Boolean(b != FMI2_FALSE)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *const Fmi2String,
) -> Fmi2Status {
    call(c, Function::SetString, |_| {
        // SAFETY: FMI contract: `nvr` value references.
        let vrs = unsafe { slice(vr, nvr) }.ok_or_else(|| null("vr"))?;
        match vrs.first() {
            None => Ok(Fmi2Status::Ok),
            Some(vr) => Err(Failure::error(format!(
                "value reference {vr} is not a String variable: this FMU has none"
            ))),
        }
    })
}

// ---------------------------------------------------------------------------------------
// FMU state

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: Fmi2Component,
    FMUstate: *mut Fmi2FmuState,
) -> Fmi2Status {
    call(c, Function::GetFMUstate, |inst| {
        // SAFETY: `FMUstate` is NULL or points to a writable state handle (FMI contract).
        let handle = unsafe { FMUstate.as_mut() }.ok_or_else(|| null("FMUstate"))?;
        *handle = inst.get_state(*handle as usize)? as Fmi2FmuState;
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, FMUstate: Fmi2FmuState) -> Fmi2Status {
    call(c, Function::SetFMUstate, |inst| {
        inst.set_state(FMUstate as usize)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    FMUstate: *mut Fmi2FmuState,
) -> Fmi2Status {
    call(c, Function::FreeFMUstate, |inst| {
        // SAFETY: `FMUstate` is NULL or points to a state handle (FMI contract).
        let Some(handle) = (unsafe { FMUstate.as_mut() }) else {
            return Ok(Fmi2Status::Ok);
        };
        if handle.is_null() {
            return Ok(Fmi2Status::Ok);
        }
        inst.free_state(*handle as usize)?;
        *handle = std::ptr::null_mut();
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    FMUstate: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    call(c, Function::SerializedFMUstateSize, |inst| {
        // SAFETY: `size` is NULL or writable (FMI contract).
        let size = unsafe { size.as_mut() }.ok_or_else(|| null("size"))?;
        *size = inst.serialize(FMUstate as usize)?.len();
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    FMUstate: Fmi2FmuState,
    serializedState: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    call(c, Function::SerializeFMUstate, |inst| {
        let bytes = inst.serialize(FMUstate as usize)?;
        if size < bytes.len() {
            return Err(Failure::error(format!(
                "size = {size} is too small: the state needs {} bytes (fmi2SerializedFMUstateSize)",
                bytes.len()
            )));
        }
        // SAFETY: FMI contract: `serializedState` holds `size` writable bytes.
        let out = unsafe { slice_mut(serializedState.cast::<u8>(), size) }
            .ok_or_else(|| null("serializedState"))?;
        out[..bytes.len()].copy_from_slice(&bytes);
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    serializedState: *const Fmi2Byte,
    size: usize,
    FMUstate: *mut Fmi2FmuState,
) -> Fmi2Status {
    call(c, Function::DeSerializeFMUstate, |inst| {
        // SAFETY: FMI contract: `serializedState` holds `size` bytes.
        let bytes = unsafe { slice(serializedState.cast::<u8>(), size) }
            .ok_or_else(|| null("serializedState"))?;
        // SAFETY: FMI contract: `FMUstate` is NULL or a writable handle.
        let handle = unsafe { FMUstate.as_mut() }.ok_or_else(|| null("FMUstate"))?;
        *handle = inst.deserialize(bytes, *handle as usize)? as Fmi2FmuState;
        Ok(Fmi2Status::Ok)
    })
}

// ---------------------------------------------------------------------------------------
// Derivatives: not provided (the model description declares none of these capabilities)

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _vUnknown_ref: *const Fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const Fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const Fmi2Real,
    _dvUnknown: *mut Fmi2Real,
) -> Fmi2Status {
    call(c, Function::GetDirectionalDerivative, |_| {
        Err(Failure::error(
            "directional derivatives are not provided (providesDirectionalDerivative=\"false\")",
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Fmi2Status {
    call(c, Function::SetRealInputDerivatives, |_| {
        Err(Failure::error(
            "input derivatives are not supported (canInterpolateInputs=\"false\"): inputs are \
             held constant over each communication step",
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    call(c, Function::GetRealOutputDerivatives, |_| {
        Err(Failure::error(
            "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")",
        ))
    })
}

// ---------------------------------------------------------------------------------------
// Stepping and status

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    currentCommunicationPoint: Fmi2Real,
    communicationStepSize: Fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: Fmi2Boolean,
) -> Fmi2Status {
    call(c, Function::DoStep, |inst| {
        inst.log_call(|| {
            format!("fmi2DoStep({currentCommunicationPoint}, {communicationStepSize})")
        });
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    // Allowed in no state (see the table): the refusal message says why.
    call(c, Function::CancelStep, |_| Ok(Fmi2Status::Ok))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    s: c_int,
    _value: *mut c_int,
) -> Fmi2Status {
    call(c, Function::GetStatus, |_| {
        Err(Failure::discard(format!(
            "status kind {s} is not available: fmi2DoStep is synchronous and never returns fmi2Pending"
        )))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    s: c_int,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    call(c, Function::GetRealStatus, |inst| {
        if s != FMI2_LAST_SUCCESSFUL_TIME {
            return Err(Failure::discard(format!(
                "status kind {s} is not a Real status (fmi2LastSuccessfulTime = {FMI2_LAST_SUCCESSFUL_TIME})"
            )));
        }
        // SAFETY: `value` is NULL or writable (FMI contract).
        let value = unsafe { value.as_mut() }.ok_or_else(|| null("value"))?;
        *value = inst.time();
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    s: c_int,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    call(c, Function::GetIntegerStatus, |_| {
        Err(Failure::discard(format!(
            "status kind {s}: FMI 2.0 defines no Integer status"
        )))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    s: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    call(c, Function::GetBooleanStatus, |_| {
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

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    s: c_int,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    call(c, Function::GetStringStatus, |_| {
        Err(Failure::discard(format!(
            "status kind {s} is not available: fmi2DoStep is synchronous and never returns fmi2Pending"
        )))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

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
