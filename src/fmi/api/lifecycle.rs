//! Version, logging, instantiation, initialization, termination and reset.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's: see the parent module.

use std::ffi::c_int;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::{call, instance, null, slice, text};
use crate::fmi::instance::Instance;
use crate::fmi::logger::{Category, Logger};
use crate::fmi::states::Function;
use crate::fmi::table::GUID;
use crate::fmi::types::*;
use crate::fmi::uri::resource_path;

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
