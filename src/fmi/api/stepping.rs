//! Derivatives (not provided), stepping, cancelling and the status functions.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's: see the parent module.

use std::ffi::c_int;

use super::{call, null};
use crate::fmi::instance::Failure;
use crate::fmi::states::Function;
use crate::fmi::types::*;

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
