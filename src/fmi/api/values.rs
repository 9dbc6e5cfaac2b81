//! Getting and setting variable values.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's: see the parent module.

use super::{call, null, slice, slice_mut};
use crate::fmi::bindings::Value;
use crate::fmi::instance::Failure;
use crate::fmi::states::Function;
use crate::fmi::table::VarType;
use crate::fmi::types::*;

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
