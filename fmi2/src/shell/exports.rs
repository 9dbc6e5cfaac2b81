//! The bodies of the 34 exported functions, in the standard's order, over [`Instance`];
//! [`crate::export_fmi2!`] wraps each in its `#[no_mangle] extern "C"` shell.

#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's: see the parent module.

use super::*;

pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    call::<M>(c, Function::SetDebugLogging, |inst| {
        // SAFETY: FMI contract: `categories` holds `n` strings.
        let Some(list) = (unsafe { slice(categories, n) }) else {
            return null("categories");
        };
        let mut names = Vec::with_capacity(list.len());
        for &s in list {
            // SAFETY: each entry is NULL or NUL-terminated (FMI contract).
            match unsafe { text(s) } {
                Some(name) => names.push(name),
                None => return null("categories[i]"),
            }
        }
        inst.logger
            .set_debug_logging(logging_on != FMI2_FALSE, &names)
            .map_err(|m| (Fmi2Status::Error, m))?;
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn instantiate<M: Model>(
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
        if name.is_none() {
            return refuse("instanceName is NULL".into());
        }
        if fmu_type != FMI2_CO_SIMULATION {
            return refuse(format!(
                "fmuType = {fmu_type} is not supported: {} is a Co-Simulation FMU \
                 (fmi2CoSimulation = {FMI2_CO_SIMULATION})",
                M::INFO.model_identifier
            ));
        }
        if guid.as_deref() != Some(M::INFO.guid) {
            let other = guid.map_or("NULL".to_string(), |g| format!("{g:?}"));
            return refuse(format!(
                "fmuGUID {other} does not match this binary's guid {}: the model description \
                 and the binary come from different builds",
                M::INFO.guid
            ));
        }
        // The model reads no resources: a location that is not a file URI is only a warning.
        if let Some(uri) = location.as_deref().filter(|u| !u.is_empty()) {
            if let Err(message) = resource_path(uri) {
                logger.log(
                    Fmi2Status::Warning,
                    Category::StatusWarning,
                    &format!("fmi2Instantiate: {message}; resources are not used"),
                );
            }
        }
        let inst = Instance::<M>::new(logger, on);
        inst.log_call(|| format!("fmi2Instantiate(guid {})", M::INFO.guid));
        Box::into_raw(Box::new(inst)) as Fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    // SAFETY: the FMI contract on `c`; after this call the master never uses it again.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return;
    };
    inst.log_call(|| "fmi2FreeInstance".into());
    inst.magic = 0;
    // SAFETY: `c` came from `Box::into_raw` in fmi2Instantiate and is freed once (its magic
    // is cleared above, so a second call is refused while the memory is still ours).
    let boxed = unsafe { Box::from_raw(c as *mut Instance<M>) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    call::<M>(c, Function::SetupExperiment, |inst| {
        let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
        if !start_time.is_finite() {
            return error(format!("startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop {
            if stop.is_nan() || stop < start_time {
                return error(format!(
                    "stopTime = {stop} is not at or after startTime = {start_time}"
                ));
            }
        }
        inst.start_time = start_time;
        inst.stop_time = stop;
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    call::<M>(c, Function::EnterInitializationMode, |inst| {
        inst.phase = Phase::InitializationMode;
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    call::<M>(c, Function::ExitInitializationMode, |inst| {
        // On an error the instance stays in initialization mode: the master can correct the
        // parameter and try again.
        let mut trial = inst.model.clone();
        trial.initialize().map_err(|m| (Fmi2Status::Error, m))?;
        inst.model = trial;
        inst.phase = Phase::StepComplete;
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> Fmi2Status {
    call::<M>(c, Function::Terminate, |inst| {
        inst.phase = Phase::Terminated;
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn reset<M: Model>(c: Fmi2Component) -> Fmi2Status {
    call::<M>(c, Function::Reset, |inst| {
        inst.logger
            .set_debug_logging(inst.logging_on, &[])
            .map_err(|m| (Fmi2Status::Error, m))?;
        inst.model = M::new();
        inst.phase = Phase::Instantiated;
        inst.start_time = 0.0;
        inst.stop_time = None;
        Ok(Fmi2Status::Ok)
    })
}

/// fmi2Get{Real,Integer,Boolean}.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements (FMI contract).
pub unsafe fn get<M: Model, T>(
    c: Fmi2Component,
    function: Function,
    kind: Kind,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: fn(Value) -> T,
) -> Fmi2Status {
    call::<M>(c, function, |inst| {
        // SAFETY: FMI contract: `vr` holds `nvr` value references.
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return null("vr");
        };
        // SAFETY: FMI contract: `value` holds `nvr` writable values, apart from `vr`.
        let Some(out) = (unsafe { slice_mut(value, nvr) }) else {
            return null("value");
        };
        inst.get(vrs, kind, |k, v| out[k] = convert(v))
    })
}

/// fmi2Set{Real,Integer,Boolean}.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements (FMI contract).
pub unsafe fn set<M: Model, T: Copy>(
    c: Fmi2Component,
    function: Function,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: fn(T) -> Value,
) -> Fmi2Status {
    call::<M>(c, function, |inst| {
        // SAFETY: FMI contract: `vr` holds `nvr` value references.
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return null("vr");
        };
        // SAFETY: FMI contract: `value` holds `nvr` values.
        let Some(values) = (unsafe { slice(value, nvr) }) else {
            return null("value");
        };
        let values: Vec<Value> = values.iter().map(|&v| convert(v)).collect();
        inst.set(vrs, &values)
    })
}

/// fmi2GetString / fmi2SetString: the model has no String variables.
///
/// # Safety
/// `vr` holds `nvr` elements (FMI contract).
pub unsafe fn no_strings<M: Model>(
    c: Fmi2Component,
    function: Function,
    vr: *const Fmi2ValueReference,
    nvr: usize,
) -> Fmi2Status {
    call::<M>(c, function, |_| {
        // SAFETY: FMI contract: `vr` holds `nvr` value references.
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return null("vr");
        };
        match vrs.first() {
            None => Ok(Fmi2Status::Ok),
            Some(vr) => error(format!(
                "value reference {vr} is not a String variable: this FMU has none"
            )),
        }
    })
}

/// Value conversions for the exported getters and setters.
pub fn real_of(v: Value) -> Fmi2Real {
    v.number()
}

/// As [`real_of`], for Integer variables (the type is checked before).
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

/// Any function the model description declares unsupported: fmi2Error with `why`, after the
/// state table check.
pub fn unsupported<M: Model>(c: Fmi2Component, function: Function, why: &str) -> Fmi2Status {
    call::<M>(c, function, |_| error(why.to_string()))
}

pub unsafe fn do_step<M: Model>(c: Fmi2Component, t: Fmi2Real, h: Fmi2Real) -> Fmi2Status {
    call::<M>(c, Function::DoStep, |inst| {
        inst.log_call(|| format!("fmi2DoStep({t}, {h})"));
        inst.do_step(t, h)
    })
}

pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // Allowed in no state (see the table): the refusal message says why.
    call::<M>(c, Function::CancelStep, |_| Ok(Fmi2Status::Ok))
}

pub unsafe fn get_status<M: Model>(c: Fmi2Component, function: Function, s: c_int) -> Fmi2Status {
    call::<M>(c, function, |_| {
        discard(format!(
            "status kind {s} is not available: fmi2DoStep is synchronous and never returns \
             fmi2Pending"
        ))
    })
}

pub unsafe fn get_real_status<M: Model>(
    c: Fmi2Component,
    s: c_int,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    call::<M>(c, Function::GetRealStatus, |inst| {
        if s != FMI2_LAST_SUCCESSFUL_TIME {
            return discard(format!(
                "status kind {s} is not a Real status (fmi2LastSuccessfulTime = \
                 {FMI2_LAST_SUCCESSFUL_TIME})"
            ));
        }
        // SAFETY: `value` is NULL or writable (FMI contract).
        let Some(value) = (unsafe { value.as_mut() }) else {
            return null("value");
        };
        *value = inst.time();
        Ok(Fmi2Status::Ok)
    })
}

pub unsafe fn get_boolean_status<M: Model>(
    c: Fmi2Component,
    s: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    call::<M>(c, Function::GetBooleanStatus, |_| {
        if s != FMI2_TERMINATED {
            return discard(format!(
                "status kind {s} is not a Boolean status (fmi2Terminated = {FMI2_TERMINATED})"
            ));
        }
        // SAFETY: `value` is NULL or writable (FMI contract).
        let Some(value) = (unsafe { value.as_mut() }) else {
            return null("value");
        };
        *value = FMI2_FALSE;
        Ok(Fmi2Status::Ok)
    })
}

/// The reason the FMU-state functions give.
pub const NO_FMU_STATE: &str =
    "FMU states are not provided (canGetAndSetFMUstate=\"false\", canSerializeFMUstate=\"false\")";
