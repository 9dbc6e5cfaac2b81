//! FMU states: get, set, free, serialize, deserialize.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's: see the parent module.

use super::{call, null, slice, slice_mut};
use crate::fmi::instance::Failure;
use crate::fmi::states::Function;
use crate::fmi::types::*;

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
