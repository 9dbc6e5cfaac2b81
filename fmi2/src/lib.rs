//! FMI 2.0 Co-Simulation plumbing shared by the workspace's FMUs (GantryCrane and
//! CraneDriveController).
//!
//! - [`types`]: the C types of the FMI 2.0 headers.
//! - [`checksum`]: FNV-1a, for FMU-state bytes and guids.
//! - [`logger`]: messages to the master's logger (pre-formatted, categories switched).
//! - [`uri`]: `resourceLocation` as masters really send it.
//! - [`states`]: the state machine as data (allowed states per function).
//! - [`table`]: the variable table an FMU's build generates from its model description.
//! - [`shell`] and [`export_fmi2!`]: the 34 C functions over any instance that implements
//!   [`shell::Fmu`], and that instance for a model described by the [`shell::Model`] trait
//!   (the Reference-FMUs split: the model supplies variables, get/set, a step and, if it
//!   offers FMU states, its bytes; the plumbing is the same for every model). All three FMUs
//!   of the workspace are `Model`s.
//!
//! No `#[no_mangle]` function lives in this library: two FMUs linking it would export the
//! same symbols. An FMU crate gets its exports by invoking [`export_fmi2!`] once.

#![deny(unsafe_op_in_unsafe_fn)]

pub mod checksum;
pub mod logger;
pub mod shell;
pub mod states;
pub mod table;
pub mod types;
pub mod uri;

/// The 34 functions of FMI 2.0 Co-Simulation (fmi2Functions.h) that every FMU exports, by
/// their C names: what packaging checks a binary for and the tests resolve.
pub const FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// Exports the 34 FMI 2.0 Co-Simulation functions from the invoking cdylib, in a module
/// `fmi2_exports` (invoke it once, in the FMU crate, never in a library others link):
/// `export_fmi2!(M)` over the [`shell::Instance`] of the [`shell::Model`] `M` (what every FMU of
/// the workspace is), `export_fmi2!(fmu T)` over any [`shell::Fmu`] `T`.
#[macro_export]
macro_rules! export_fmi2 {
    (fmu $fmu:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod fmi2_exports {
            use super::*;
            use std::ffi::c_int;
            use $crate::shell::{self, Kind};
            use $crate::states::Function;
            use $crate::types::*;

            type F = $fmu;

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
                // SAFETY: forwarded FMI contract.
                unsafe { shell::set_debug_logging::<F>(c, loggingOn, nCategories, categories) }
            }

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
                // SAFETY: forwarded FMI contract.
                unsafe {
                    shell::instantiate::<F>(
                        instanceName,
                        fmuType,
                        fmuGUID,
                        fmuResourceLocation,
                        functions,
                        loggingOn,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::free_instance::<F>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Fmi2Component,
                _toleranceDefined: Fmi2Boolean,
                _tolerance: Fmi2Real,
                startTime: Fmi2Real,
                stopTimeDefined: Fmi2Boolean,
                stopTime: Fmi2Real,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::setup_experiment::<F>(c, startTime, stopTimeDefined, stopTime) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::enter_initialization_mode::<F>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::exit_initialization_mode::<F>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::terminate::<F>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::reset::<F>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *mut Fmi2Real,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe {
                    shell::get::<F, _>(c, Function::GetReal, Kind::Real, vr, nvr, value, shell::real_of)
                }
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
                    shell::get::<F, _>(
                        c,
                        Function::GetInteger,
                        Kind::Integer,
                        vr,
                        nvr,
                        value,
                        shell::integer_of,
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
                    shell::get::<F, _>(
                        c,
                        Function::GetBoolean,
                        Kind::Boolean,
                        vr,
                        nvr,
                        value,
                        shell::boolean_of,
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
                // SAFETY: forwarded FMI contract.
                unsafe { shell::no_strings::<F>(c, Function::GetString, vr, nvr) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *const Fmi2Real,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe {
                    shell::set::<F, _>(c, Function::SetReal, vr, nvr, value, shell::Value::Real)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                value: *const Fmi2Integer,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe {
                    shell::set::<F, _>(c, Function::SetInteger, vr, nvr, value, shell::Value::Integer)
                }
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
                    shell::set::<F, _>(c, Function::SetBoolean, vr, nvr, value, shell::boolean_value)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: usize,
                _value: *const Fmi2String,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::no_strings::<F>(c, Function::SetString, vr, nvr) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: Fmi2Component,
                FMUstate: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::get_fmu_state::<F>(c, FMUstate) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: Fmi2Component,
                FMUstate: Fmi2FmuState,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::set_fmu_state::<F>(c, FMUstate) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: Fmi2Component,
                FMUstate: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::free_fmu_state::<F>(c, FMUstate) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                FMUstate: Fmi2FmuState,
                size: *mut usize,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::serialized_fmu_state_size::<F>(c, FMUstate, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                FMUstate: Fmi2FmuState,
                serializedState: *mut Fmi2Byte,
                size: usize,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::serialize_fmu_state::<F>(c, FMUstate, serializedState, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                serializedState: *const Fmi2Byte,
                size: usize,
                FMUstate: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::deserialize_fmu_state::<F>(c, serializedState, size, FMUstate) }
            }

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
                // SAFETY: forwarded FMI contract.
                unsafe {
                    shell::unsupported::<F>(
                        c,
                        Function::GetDirectionalDerivative,
                        "directional derivatives are not provided (providesDirectionalDerivative=\"false\")",
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _nvr: usize,
                _order: *const Fmi2Integer,
                _value: *const Fmi2Real,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe {
                    shell::unsupported::<F>(
                        c,
                        Function::SetRealInputDerivatives,
                        "input derivatives are not supported (canInterpolateInputs=\"false\"): \
                         inputs are held constant over each communication step",
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _nvr: usize,
                _order: *const Fmi2Integer,
                _value: *mut Fmi2Real,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe {
                    shell::unsupported::<F>(
                        c,
                        Function::GetRealOutputDerivatives,
                        "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")",
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Fmi2Component,
                currentCommunicationPoint: Fmi2Real,
                communicationStepSize: Fmi2Real,
                _noSetFMUStatePriorToCurrentPoint: Fmi2Boolean,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::do_step::<F>(c, currentCommunicationPoint, communicationStepSize) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::cancel_step::<F>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: Fmi2Component,
                s: c_int,
                _value: *mut c_int,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::get_status::<F>(c, Function::GetStatus, s) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: Fmi2Component,
                s: c_int,
                value: *mut Fmi2Real,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::get_real_status::<F>(c, s, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Fmi2Component,
                s: c_int,
                _value: *mut Fmi2Integer,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::get_integer_status::<F>(c, s) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Fmi2Component,
                s: c_int,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::get_boolean_status::<F>(c, s, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Fmi2Component,
                s: c_int,
                _value: *mut Fmi2String,
            ) -> Fmi2Status {
                // SAFETY: forwarded FMI contract.
                unsafe { shell::get_status::<F>(c, Function::GetStringStatus, s) }
            }
        }
    };
    ($model:ty) => {
        $crate::export_fmi2!(fmu $crate::shell::Instance<$model>);
    };
}

#[cfg(test)]
mod function_list_tests {
    use super::{states::RULES, FUNCTIONS};

    #[test]
    fn every_function_of_the_state_table_is_in_the_list_once() {
        for rule in &RULES {
            assert_eq!(
                FUNCTIONS.iter().filter(|f| **f == rule.name).count(),
                1,
                "{}",
                rule.name
            );
        }
        let mut sorted = FUNCTIONS.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), 34);
        for outside in ["fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2Instantiate"] {
            assert!(FUNCTIONS.contains(&outside));
        }
    }
}
