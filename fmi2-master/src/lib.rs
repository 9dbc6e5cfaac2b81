//! The master's side of an FMU, for the workspace's tests, benches, examples and fuzzer: loads
//! a built cdylib as an FMI master does (dlopen, then dlsym of the 34 fmi2 names, once) and
//! wraps its C functions; the logger records every message it receives. Every FMU of the
//! workspace is loaded through this one crate.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]
// The contract is the FMI standard's.
// The loader hands the FMU the pointers a master would, foreign and NULL ones included: the
// FMU under test must check them, so these functions stay safe to call from a test.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::Mutex;

use fmi2::types::{
    Fmi2Boolean, Fmi2Byte, Fmi2CallbackAllocateMemory, Fmi2CallbackFreeMemory,
    Fmi2CallbackFunctions, Fmi2Component, Fmi2ComponentEnvironment, Fmi2FmuState, Fmi2Integer,
    Fmi2Real, Fmi2Status, Fmi2String, Fmi2ValueReference, FMI2_CO_SIMULATION, FMI2_FALSE,
    FMI2_TRUE,
};
use libloading::Library;

pub mod boundary_checks;
pub mod model_checks;

/// fmi2Status as the master receives it: an int, not fmi2's Rust enum, so that a value out of
/// the standard's range is seen (and failed) by the test instead of being undefined behaviour.
pub type Status = c_int;
pub const OK: Status = Fmi2Status::Ok as Status;
pub const WARNING: Status = Fmi2Status::Warning as Status;
pub const DISCARD: Status = Fmi2Status::Discard as Status;
pub const ERROR: Status = Fmi2Status::Error as Status;
pub type Component = Fmi2Component;
pub type Vr = Fmi2ValueReference;
pub type State = Fmi2FmuState;

/// What the logger received: (environment pointer, instance name, status, category, message).
#[derive(Clone, Debug)]
pub struct Message {
    pub environment: usize,
    pub instance: String,
    pub status: Status,
    pub category: String,
    pub text: String,
}

/// The master's side of the logger: collects messages. Passed as componentEnvironment.
#[derive(Default)]
pub struct Log {
    pub messages: Mutex<Vec<Message>>,
}

impl Log {
    pub fn take(&self) -> Vec<Message> {
        std::mem::take(&mut *self.messages.lock().unwrap())
    }
}

/// The recording logger: every message appended to the [`Log`] passed as componentEnvironment.
unsafe extern "C" fn logger(
    env: Fmi2ComponentEnvironment,
    instance: Fmi2String,
    status: Status,
    category: Fmi2String,
    message: Fmi2String,
) {
    let s = |p: Fmi2String| {
        if p.is_null() {
            "<NULL>".to_string()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings that are valid during the call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: `env` is the boxed Log that instantiate_raw passed, alive as long as its instance.
    let log = unsafe { &*(env as *const Log) };
    log.messages.lock().unwrap().push(Message {
        environment: env as usize,
        instance: s(instance),
        status,
        category: s(category),
        text: s(message),
    });
}

/// fmi2CallbackLogger as masters written in C see it, without the varargs (the workspace's
/// FMUs pass none; a non-variadic callee is called correctly through a variadic pointer on
/// x86-64 and aarch64, and stable Rust cannot define a variadic one).
pub type Logger =
    unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2String, Status, Fmi2String, Fmi2String);

/// fmi2CallbackFunctions as the master's side declares it: fmi2's
/// [`Fmi2CallbackFunctions`] with the non-variadic [`Logger`].
#[repr(C)]
pub struct Callbacks {
    pub logger: Option<Logger>,
    pub allocate: Option<Fmi2CallbackAllocateMemory>,
    pub free: Option<Fmi2CallbackFreeMemory>,
    pub step_finished: Option<unsafe extern "C" fn(Fmi2ComponentEnvironment, Status)>,
    pub environment: Fmi2ComponentEnvironment,
}

// The FMU reads a Callbacks as its Fmi2CallbackFunctions.
const _: () = assert!(size_of::<Callbacks>() == size_of::<Fmi2CallbackFunctions>());

impl Callbacks {
    /// A logger and its componentEnvironment, no memory callbacks.
    pub fn with_logger(logger: Logger, environment: *mut c_void) -> Self {
        Self {
            logger: Some(logger),
            allocate: None,
            free: None,
            step_finished: None,
            environment,
        }
    }
}

/// The 34 fmi2 functions every FMU exports.
pub use fmi2::FUNCTIONS as ALL_FUNCTIONS;

/// The cdylib `file` (say `libgantry_crane.so`) that cargo built for this test run. `cargo
/// test` builds a library with all its crate types, the cdylib included, into
/// `target/<profile>/deps/` beside the test binary (it copies it up to `target/<profile>/` only
/// for `cargo build`, so that copy may be stale).
pub fn beside_this_test(file: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.parent().unwrap().join(file)
}

/// The value reference of the variable `name` of a generated table.
pub fn value_reference(variables: &[fmi2::table::Variable], name: &str) -> Vr {
    variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// Declares [`Functions`] from the table of each function's field, exported name and C
/// signature (fmi2FunctionTypes.h).
macro_rules! functions {
    ($($field:ident = $name:literal: fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// The fmi2 functions of a binary, looked up once when it is loaded; `None` where it
        /// exports no such symbol. The pointers are valid while the binary stays loaded, that
        /// is as long as the [`Fmu`] that holds both.
        struct Functions {
            $($field: Option<unsafe extern "C" fn($($arg),*) $(-> $ret)?>,)*
        }

        impl Functions {
            /// The names, in the order of the standard's list.
            const NAMES: [&'static str; 34] = [$($name),*];

            fn bind(lib: &Library) -> Functions {
                Functions {
                    $(
                        // SAFETY: the fmi2 symbol is the function of the signature declared here.
                        $field: unsafe { lib.get($name.as_bytes()) }.ok().map(|f| *f),
                    )*
                }
            }

            fn missing(&self) -> Vec<&'static str> {
                let bound = [$(self.$field.is_some()),*];
                let names = Self::NAMES.into_iter().zip(bound);
                names.filter(|(_, bound)| !bound).map(|(name, _)| name).collect()
            }

            $(
                /// The bound function; a binary without it fails here, at the function's first use.
                fn $field(&self) -> unsafe extern "C" fn($($arg),*) $(-> $ret)? {
                    self.$field.unwrap_or_else(|| panic!("{} missing", $name))
                }
            )*
        }
    };
}

/// fmi2EnterInitializationMode, fmi2Terminate and the other functions of the component alone.
type Unary = unsafe extern "C" fn(Component) -> Status;

functions! {
    get_types_platform = "fmi2GetTypesPlatform": fn() -> Fmi2String;
    get_version = "fmi2GetVersion": fn() -> Fmi2String;
    set_debug_logging = "fmi2SetDebugLogging":
        fn(Component, Fmi2Boolean, usize, *const Fmi2String) -> Status;
    instantiate = "fmi2Instantiate": fn(
        Fmi2String, c_int, Fmi2String, Fmi2String, *const Callbacks, Fmi2Boolean, Fmi2Boolean
    ) -> Component;
    free_instance = "fmi2FreeInstance": fn(Component);
    setup_experiment = "fmi2SetupExperiment":
        fn(Component, Fmi2Boolean, Fmi2Real, Fmi2Real, Fmi2Boolean, Fmi2Real) -> Status;
    enter_initialization_mode = "fmi2EnterInitializationMode": fn(Component) -> Status;
    exit_initialization_mode = "fmi2ExitInitializationMode": fn(Component) -> Status;
    terminate = "fmi2Terminate": fn(Component) -> Status;
    reset = "fmi2Reset": fn(Component) -> Status;
    get_real = "fmi2GetReal": fn(Component, *const Vr, usize, *mut Fmi2Real) -> Status;
    get_integer = "fmi2GetInteger": fn(Component, *const Vr, usize, *mut Fmi2Integer) -> Status;
    get_boolean = "fmi2GetBoolean": fn(Component, *const Vr, usize, *mut Fmi2Boolean) -> Status;
    get_string = "fmi2GetString": fn(Component, *const Vr, usize, *mut Fmi2String) -> Status;
    set_real = "fmi2SetReal": fn(Component, *const Vr, usize, *const Fmi2Real) -> Status;
    set_integer = "fmi2SetInteger":
        fn(Component, *const Vr, usize, *const Fmi2Integer) -> Status;
    set_boolean = "fmi2SetBoolean":
        fn(Component, *const Vr, usize, *const Fmi2Boolean) -> Status;
    set_string = "fmi2SetString": fn(Component, *const Vr, usize, *const Fmi2String) -> Status;
    get_fmu_state = "fmi2GetFMUstate": fn(Component, *mut State) -> Status;
    set_fmu_state = "fmi2SetFMUstate": fn(Component, State) -> Status;
    free_fmu_state = "fmi2FreeFMUstate": fn(Component, *mut State) -> Status;
    serialized_fmu_state_size = "fmi2SerializedFMUstateSize":
        fn(Component, State, *mut usize) -> Status;
    serialize_fmu_state = "fmi2SerializeFMUstate":
        fn(Component, State, *mut Fmi2Byte, usize) -> Status;
    deserialize_fmu_state = "fmi2DeSerializeFMUstate":
        fn(Component, *const Fmi2Byte, usize, *mut State) -> Status;
    get_directional_derivative = "fmi2GetDirectionalDerivative": fn(
        Component, *const Vr, usize, *const Vr, usize, *const Fmi2Real, *mut Fmi2Real
    ) -> Status;
    set_real_input_derivatives = "fmi2SetRealInputDerivatives":
        fn(Component, *const Vr, usize, *const Fmi2Integer, *const Fmi2Real) -> Status;
    get_real_output_derivatives = "fmi2GetRealOutputDerivatives":
        fn(Component, *const Vr, usize, *const Fmi2Integer, *mut Fmi2Real) -> Status;
    do_step = "fmi2DoStep": fn(Component, Fmi2Real, Fmi2Real, Fmi2Boolean) -> Status;
    cancel_step = "fmi2CancelStep": fn(Component) -> Status;
    get_status = "fmi2GetStatus": fn(Component, c_int, *mut Status) -> Status;
    get_real_status = "fmi2GetRealStatus": fn(Component, c_int, *mut Fmi2Real) -> Status;
    get_integer_status = "fmi2GetIntegerStatus": fn(Component, c_int, *mut Fmi2Integer) -> Status;
    get_boolean_status = "fmi2GetBooleanStatus": fn(Component, c_int, *mut Fmi2Boolean) -> Status;
    get_string_status = "fmi2GetStringStatus": fn(Component, c_int, *mut Fmi2String) -> Status;
}

/// Calls a function of the component alone on `c`, an instance or a pointer the FMU must
/// refuse.
fn call_unary(f: Unary, c: Component) -> Status {
    // SAFETY: a bound fmi2 function, called as the standard allows (NULL and foreign pointers
    // are the FMU's to refuse).
    unsafe { f(c) }
}

/// The loaded FMU binary, with the guid of the build it must be.
pub struct Fmu {
    /// For looking symbols up; not to be replaced, as `functions` point into it.
    pub lib: Library,
    pub guid: String,
    functions: Functions,
}

impl Fmu {
    /// The binary at `path`, which must be the build with this `guid` (not a stale copy).
    pub fn load_from(path: &std::path::Path, guid: &str) -> Fmu {
        // SAFETY: loading our own cdylib, which has no library initialisers.
        let lib = unsafe { Library::new(path) }.unwrap_or_else(|e| {
            panic!("cannot load {}: {e} (cargo test builds it)", path.display())
        });
        let fmu = Fmu {
            functions: Functions::bind(&lib),
            lib,
            guid: guid.to_string(),
        };
        // The library must be the one built from these sources, not a stale copy.
        let fresh = fmu.instantiate_with("check", guid, None, true).is_some();
        assert!(
            fresh,
            "{} is stale: its guid differs from the sources'",
            path.display()
        );
        fmu
    }

    pub fn version(&self) -> String {
        let f = self.functions.get_version();
        // SAFETY: a bound fmi2 function; it returns a NUL-terminated string that stays valid.
        unsafe { CStr::from_ptr(f()) }
            .to_string_lossy()
            .into_owned()
    }

    pub fn types_platform(&self) -> String {
        let f = self.functions.get_types_platform();
        // SAFETY: a bound fmi2 function; it returns a NUL-terminated string that stays valid.
        unsafe { CStr::from_ptr(f()) }
            .to_string_lossy()
            .into_owned()
    }

    /// fmi2Instantiate with a recording logger.
    pub fn instantiate(&self, name: &str) -> Instance<'_> {
        self.instantiate_with(name, &self.guid, Some("file:///tmp/fmu/resources"), true)
            .expect("instantiate")
    }

    pub fn instantiate_with(
        &self,
        name: &str,
        guid: &str,
        resources: Option<&str>,
        logging: bool,
    ) -> Option<Instance<'_>> {
        self.instantiate_raw(
            Some(name),
            FMI2_CO_SIMULATION,
            Some(guid),
            resources,
            logging,
        )
        .0
    }

    /// fmi2Instantiate with every argument under the test's control; returns the instance (if
    /// any) and the log of the attempt.
    pub fn instantiate_raw(
        &self,
        name: Option<&str>,
        fmu_type: c_int,
        guid: Option<&str>,
        resources: Option<&str>,
        logging: bool,
    ) -> (Option<Instance<'_>>, Vec<Message>) {
        let f = self.functions.instantiate();
        let log = Box::new(Log::default());
        let callbacks = Box::new(Callbacks::with_logger(
            logger,
            &*log as *const Log as *mut c_void,
        ));
        let cs = |s: Option<&str>| s.map(|s| CString::new(s).unwrap());
        let (name, guid, resources) = (cs(name), cs(guid), cs(resources));
        let p = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        let c = unsafe {
            f(
                p(&name),
                fmu_type,
                p(&guid),
                p(&resources),
                &*callbacks,
                FMI2_FALSE,
                Fmi2Boolean::from(logging),
            )
        };
        let messages = log.take();
        if c.is_null() {
            (None, messages)
        } else {
            log.messages
                .lock()
                .unwrap()
                .extend(messages.iter().cloned());
            (
                Some(Instance {
                    fmu: self,
                    c,
                    log,
                    _callbacks: callbacks,
                }),
                messages,
            )
        }
    }

    /// fmi2Instantiate with a NULL callbacks pointer (no logger at all).
    pub fn instantiate_without_callbacks(&self) -> Component {
        let f = self.functions.instantiate();
        let guid = CString::new(self.guid.as_str()).unwrap();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe {
            f(
                c"bare".as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                FMI2_FALSE,
                FMI2_TRUE,
            )
        }
    }

    pub fn free_raw(&self, c: Component) {
        let f = self.functions.free_instance();
        // SAFETY: a bound fmi2 function; NULL and foreign pointers are the FMU's to refuse.
        unsafe { f(c) }
    }

    pub fn do_step_raw(&self, c: Component, t: f64, h: f64) -> Status {
        let f = self.functions.do_step();
        // SAFETY: a bound fmi2 function; NULL and foreign pointers are the FMU's to refuse.
        unsafe { f(c, t, h, FMI2_FALSE) }
    }

    /// The fmi2 functions of the standard's list this binary does not export.
    pub fn missing_functions(&self) -> Vec<&'static str> {
        self.functions.missing()
    }

    /// Calls the fmi2 function `name` that takes only the component (fmi2Terminate, ...) on a
    /// pointer that may be no instance at all.
    pub fn call_raw(&self, name: &str, c: Component) -> Status {
        let f = &self.functions;
        let f = match name {
            "fmi2EnterInitializationMode" => f.enter_initialization_mode(),
            "fmi2ExitInitializationMode" => f.exit_initialization_mode(),
            "fmi2Terminate" => f.terminate(),
            "fmi2Reset" => f.reset(),
            "fmi2CancelStep" => f.cancel_step(),
            _ => panic!("{name} is not an fmi2 function of the component alone"),
        };
        call_unary(f, c)
    }

    pub fn enter_raw(&self, c: Component) -> Status {
        call_unary(self.functions.enter_initialization_mode(), c)
    }
}

/// One instance, freed on drop.
pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    pub c: Component,
    pub log: Box<Log>,
    _callbacks: Box<Callbacks>,
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        self.fmu.free_raw(self.c);
    }
}

impl Instance<'_> {
    pub fn setup(&self, start: f64, stop: Option<f64>) -> Status {
        let f = self.fmu.functions.setup_experiment();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe {
            f(
                self.c,
                FMI2_FALSE,
                0.0,
                start,
                Fmi2Boolean::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter(&self) -> Status {
        call_unary(self.fmu.functions.enter_initialization_mode(), self.c)
    }
    pub fn exit(&self) -> Status {
        call_unary(self.fmu.functions.exit_initialization_mode(), self.c)
    }
    pub fn terminate(&self) -> Status {
        call_unary(self.fmu.functions.terminate(), self.c)
    }
    pub fn reset(&self) -> Status {
        call_unary(self.fmu.functions.reset(), self.c)
    }
    pub fn cancel_step(&self) -> Status {
        call_unary(self.fmu.functions.cancel_step(), self.c)
    }

    /// setupExperiment (from t = 0, no stop time) and enter initialization mode, both OK.
    pub fn enter_initialization(&self) {
        assert_eq!(self.setup(0.0, None), OK);
        assert_eq!(self.enter(), OK, "{:?}", self.log.take());
    }

    /// setupExperiment, enter and exit initialization mode, all expected OK.
    pub fn initialize(&self) {
        assert_eq!(self.setup(0.0, None), OK);
        assert_eq!(self.enter(), OK);
        assert_eq!(self.exit(), OK, "{:?}", self.log.take());
    }

    pub fn do_step(&self, t: f64, h: f64) -> Status {
        self.fmu.do_step_raw(self.c, t, h)
    }

    pub fn get_real(&self, vrs: &[Vr]) -> (Status, Vec<f64>) {
        let f = self.fmu.functions.get_real();
        let mut v = vec![f64::NAN; vrs.len()];
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    /// fmi2GetReal with arrays under the test's control (NULL with a count, say).
    ///
    /// # Safety
    /// `vrs` and `values` are NULL or valid for `n` elements.
    pub unsafe fn get_real_raw(&self, vrs: *const Vr, n: usize, values: *mut f64) -> Status {
        let f = self.fmu.functions.get_real();
        // SAFETY: the caller's contract; the FMU must refuse NULL arrays.
        unsafe { f(self.c, vrs, n, values) }
    }
    pub fn get_integer(&self, vrs: &[Vr]) -> (Status, Vec<c_int>) {
        let f = self.fmu.functions.get_integer();
        let mut v = vec![-999; vrs.len()];
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn get_boolean(&self, vrs: &[Vr]) -> (Status, Vec<c_int>) {
        let f = self.fmu.functions.get_boolean();
        let mut v = vec![-999; vrs.len()];
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn set_real(&self, vrs: &[Vr], values: &[f64]) -> Status {
        let f = self.fmu.functions.set_real();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_integer(&self, vrs: &[Vr], values: &[c_int]) -> Status {
        let f = self.fmu.functions.set_integer();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_boolean(&self, vrs: &[Vr], values: &[c_int]) -> Status {
        let f = self.fmu.functions.set_boolean();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn get_state(&self, state: &mut State) -> Status {
        let f = self.fmu.functions.get_fmu_state();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, state) }
    }
    pub fn set_state(&self, state: State) -> Status {
        let f = self.fmu.functions.set_fmu_state();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, state) }
    }
    pub fn free_state(&self, state: &mut State) -> Status {
        let f = self.fmu.functions.free_fmu_state();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, state) }
    }
    pub fn serialize(&self, state: State) -> (Status, Vec<u8>) {
        let size_of = self.fmu.functions.serialized_fmu_state_size();
        let write = self.fmu.functions.serialize_fmu_state();
        let mut n = 0usize;
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        let s = unsafe { size_of(self.c, state, &mut n) };
        if s != OK {
            return (s, Vec::new());
        }
        let mut bytes = vec![0u8; n];
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        let s = unsafe { write(self.c, state, bytes.as_mut_ptr().cast(), n) };
        (s, bytes)
    }
    pub fn deserialize(&self, bytes: &[u8], state: &mut State) -> Status {
        let f = self.fmu.functions.deserialize_fmu_state();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, bytes.as_ptr().cast(), bytes.len(), state) }
    }
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Status {
        let f = self.fmu.functions.set_debug_logging();
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap())
            .collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, Fmi2Boolean::from(on), ptrs.len(), ptrs.as_ptr()) }
    }
    pub fn real_status(&self, kind: c_int) -> (Status, f64) {
        let f = self.fmu.functions.get_real_status();
        let mut v = f64::NAN;
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        let s = unsafe { f(self.c, kind, &mut v) };
        (s, v)
    }
    pub fn boolean_status(&self, kind: c_int) -> (Status, c_int) {
        let f = self.fmu.functions.get_boolean_status();
        let mut v = -1;
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        let s = unsafe { f(self.c, kind, &mut v) };
        (s, v)
    }
    pub fn status(&self, kind: c_int) -> Status {
        let f = self.fmu.functions.get_status();
        let mut v = -1;
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, kind, &mut v) }
    }
    pub fn integer_status(&self, kind: c_int) -> Status {
        let f = self.fmu.functions.get_integer_status();
        let mut v = -1;
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, kind, &mut v) }
    }
    pub fn string_status(&self, kind: c_int) -> Status {
        let f = self.fmu.functions.get_string_status();
        let mut v = std::ptr::null();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, kind, &mut v) }
    }
    pub fn get_string(&self, vrs: &[Vr]) -> Status {
        let f = self.fmu.functions.get_string();
        let mut v = vec![std::ptr::null(); vrs.len()];
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) }
    }
    pub fn set_string(&self, vrs: &[Vr]) -> Status {
        let f = self.fmu.functions.set_string();
        let v = vec![c"x".as_ptr(); vrs.len()];
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn directional_derivative(&self) -> Status {
        let f = self.fmu.functions.get_directional_derivative();
        let (u, k) = ([301u32], [201u32]);
        let dk = [1.0];
        let mut du = [0.0];
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe {
            f(
                self.c,
                u.as_ptr(),
                1,
                k.as_ptr(),
                1,
                dk.as_ptr(),
                du.as_mut_ptr(),
            )
        }
    }
    pub fn set_input_derivatives(&self) -> Status {
        let f = self.fmu.functions.set_real_input_derivatives();
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, [201u32].as_ptr(), 1, [1].as_ptr(), [0.5].as_ptr()) }
    }
    pub fn get_output_derivatives(&self) -> Status {
        let f = self.fmu.functions.get_real_output_derivatives();
        let mut v = [0.0];
        // SAFETY: a bound fmi2 function; the buffers outlive the call, or are bad for it to refuse.
        unsafe { f(self.c, [301u32].as_ptr(), 1, [1].as_ptr(), v.as_mut_ptr()) }
    }

    /// Every error message logged since the last call, asserting it is pre-formatted.
    pub fn errors(&self) -> Vec<String> {
        self.log
            .take()
            .into_iter()
            .inspect(|m| {
                assert!(!m.text.contains('%'), "unformatted message {:?}", m.text);
                assert_ne!(m.category, "<NULL>");
                assert_eq!(
                    m.environment, &*self.log as *const Log as usize,
                    "componentEnvironment not passed back"
                );
            })
            .filter(|m| m.status >= ERROR)
            .inspect(|m| assert_eq!(m.category, "logStatusError", "{}", m.text))
            .map(|m| m.text)
            .collect()
    }

    /// Asserts exactly one error was logged and that it mentions every word in `words`.
    pub fn expect_error(&self, words: &[&str]) {
        let errors = self.errors();
        assert_eq!(
            errors.len(),
            1,
            "expected one error mentioning {words:?}, got {errors:?}"
        );
        for w in words {
            assert!(
                errors[0].contains(w),
                "error {:?} does not mention {w:?}",
                errors[0]
            );
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_functions_bound_are_the_standards_34() {
        assert_eq!(super::Functions::NAMES, fmi2::FUNCTIONS);
    }
}
