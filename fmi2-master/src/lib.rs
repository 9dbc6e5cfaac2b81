//! The master's side of an FMU, for the workspace's tests, benches, examples and fuzzer: loads
//! a built cdylib as an FMI master does (dlopen, dlsym of the fmi2 names) and wraps its C
//! functions; the logger records every message it receives. Every FMU of the workspace is
//! loaded through this one crate.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]
// The contract is the FMI standard's.
// The loader hands the FMU the pointers a master would, foreign and NULL ones included: the
// FMU under test must check them, so these functions stay safe to call from a test.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::Mutex;

use libloading::Library;

pub mod model_checks;

pub type Status = c_int;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub type Component = *mut c_void;
pub type Vr = c_uint;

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

/// The logger as masters written in C see it, without the varargs (this FMU passes none; a
/// non-variadic callee is called correctly through a variadic pointer on x86-64 and aarch64).
unsafe extern "C" fn logger(
    env: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            "<NULL>".to_string()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings that are valid during the call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
    let log = unsafe { &*(env as *const Log) };
    log.messages.lock().unwrap().push(Message {
        environment: env as usize,
        instance: s(instance),
        status,
        category: s(category),
        text: s(message),
    });
}

/// The logger as masters written in C see it, without the varargs (the workspace's FMUs pass
/// none; a non-variadic callee is called correctly through a variadic pointer on x86-64 and
/// aarch64).
pub type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char);

/// fmi2CallbackFunctions as the master's side declares it (the layout of the FMU's
/// `fmi2::types::Fmi2CallbackFunctions`).
#[repr(C)]
pub struct Callbacks {
    pub logger: Option<Logger>,
    pub allocate: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    pub environment: *mut c_void,
}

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

/// The loaded FMU binary, with the guid of the build it must be.
pub struct Fmu {
    pub lib: Library,
    pub guid: String,
}

macro_rules! sym {
    ($self:expr, $name:literal, $ty:ty) => {{
        // SAFETY: the symbol is an fmi2 function exported with exactly this C signature.
        let f: libloading::Symbol<$ty> = unsafe { $self.lib.get(concat!($name, "\0").as_bytes()) }
            .unwrap_or_else(|e| panic!("{} missing: {e}", $name));
        *f
    }};
}

impl Fmu {
    /// The binary at `path`, which must be the build with this `guid` (not a stale copy).
    pub fn load_from(path: &std::path::Path, guid: &str) -> Fmu {
        // SAFETY: loading our own cdylib, which has no library initialisers.
        let lib = unsafe { Library::new(path) }.unwrap_or_else(|e| {
            panic!("cannot load {}: {e} (cargo test builds it)", path.display())
        });
        let fmu = Fmu {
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
        let f = sym!(
            self,
            "fmi2GetVersion",
            unsafe extern "C" fn() -> *const c_char
        );
        // SAFETY: the FMU passes NUL-terminated strings that are valid during the call.
        unsafe { CStr::from_ptr(f()) }
            .to_string_lossy()
            .into_owned()
    }

    pub fn types_platform(&self) -> String {
        let f = sym!(
            self,
            "fmi2GetTypesPlatform",
            unsafe extern "C" fn() -> *const c_char
        );
        // SAFETY: the FMU passes NUL-terminated strings that are valid during the call.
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
        self.instantiate_raw(Some(name), 1, Some(guid), resources, logging)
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
        let f = sym!(
            self,
            "fmi2Instantiate",
            unsafe extern "C" fn(
                *const c_char,
                c_int,
                *const c_char,
                *const c_char,
                *const Callbacks,
                c_int,
                c_int,
            ) -> Component
        );
        let log = Box::new(Log::default());
        let callbacks = Box::new(Callbacks::with_logger(
            logger,
            &*log as *const Log as *mut c_void,
        ));
        let cs = |s: Option<&str>| s.map(|s| CString::new(s).unwrap());
        let (name, guid, resources) = (cs(name), cs(guid), cs(resources));
        let p = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        let c = unsafe {
            f(
                p(&name),
                fmu_type,
                p(&guid),
                p(&resources),
                &*callbacks,
                0,
                c_int::from(logging),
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
        let f = sym!(
            self,
            "fmi2Instantiate",
            unsafe extern "C" fn(
                *const c_char,
                c_int,
                *const c_char,
                *const c_char,
                *const Callbacks,
                c_int,
                c_int,
            ) -> Component
        );
        let guid = CString::new(self.guid.as_str()).unwrap();
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe {
            f(
                c"bare".as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                1,
            )
        }
    }

    pub fn free_raw(&self, c: Component) {
        let f = sym!(self, "fmi2FreeInstance", unsafe extern "C" fn(Component));
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(c) }
    }

    pub fn do_step_raw(&self, c: Component, t: f64, h: f64) -> Status {
        let f = sym!(
            self,
            "fmi2DoStep",
            unsafe extern "C" fn(Component, f64, f64, c_int) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(c, t, h, 0) }
    }

    /// The fmi2 functions of the standard's list this binary does not export.
    pub fn missing_functions(&self) -> Vec<&'static str> {
        ALL_FUNCTIONS
            .into_iter()
            .filter(|name| {
                // SAFETY: only looking the symbol up.
                unsafe {
                    self.lib
                        .get::<*const c_void>(format!("{name}\0").as_bytes())
                }
                .is_err()
            })
            .collect()
    }

    /// Calls the fmi2 function `name` that takes only the component (fmi2Terminate, ...) on a
    /// pointer that may be no instance at all.
    pub fn call_raw(&self, name: &str, c: Component) -> Status {
        // SAFETY: the symbol is an fmi2 function of exactly this C signature.
        let f: libloading::Symbol<unsafe extern "C" fn(Component) -> Status> =
            unsafe { self.lib.get(format!("{name}\0").as_bytes()) }
                .unwrap_or_else(|e| panic!("{name} missing: {e}"));
        // SAFETY: the FMU must refuse a NULL or foreign pointer.
        unsafe { f(c) }
    }

    pub fn enter_raw(&self, c: Component) -> Status {
        let f = sym!(
            self,
            "fmi2EnterInitializationMode",
            unsafe extern "C" fn(Component) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(c) }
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

pub type State = *mut c_void;

impl Instance<'_> {
    fn unary(&self, name: &[u8]) -> Status {
        let f: libloading::Symbol<unsafe extern "C" fn(Component) -> Status> =
            // SAFETY: the symbol is an fmi2 function exported with exactly this C signature.
            unsafe { self.fmu.lib.get(name) }.unwrap();
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c) }
    }
    pub fn setup(&self, start: f64, stop: Option<f64>) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2SetupExperiment",
            unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe {
            f(
                self.c,
                0,
                0.0,
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter(&self) -> Status {
        self.unary(b"fmi2EnterInitializationMode\0")
    }
    pub fn exit(&self) -> Status {
        self.unary(b"fmi2ExitInitializationMode\0")
    }
    pub fn terminate(&self) -> Status {
        self.unary(b"fmi2Terminate\0")
    }
    pub fn reset(&self) -> Status {
        self.unary(b"fmi2Reset\0")
    }
    pub fn cancel_step(&self) -> Status {
        self.unary(b"fmi2CancelStep\0")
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
        let f = sym!(
            self.fmu,
            "fmi2GetReal",
            unsafe extern "C" fn(Component, *const Vr, usize, *mut f64) -> Status
        );
        let mut v = vec![f64::NAN; vrs.len()];
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    /// fmi2GetReal with arrays under the test's control (NULL with a count, say).
    ///
    /// # Safety
    /// `vrs` and `values` are NULL or valid for `n` elements.
    pub unsafe fn get_real_raw(&self, vrs: *const Vr, n: usize, values: *mut f64) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2GetReal",
            unsafe extern "C" fn(Component, *const Vr, usize, *mut f64) -> Status
        );
        // SAFETY: the caller's contract; the FMU must refuse NULL arrays.
        unsafe { f(self.c, vrs, n, values) }
    }
    pub fn get_integer(&self, vrs: &[Vr]) -> (Status, Vec<c_int>) {
        let f = sym!(
            self.fmu,
            "fmi2GetInteger",
            unsafe extern "C" fn(Component, *const Vr, usize, *mut c_int) -> Status
        );
        let mut v = vec![-999; vrs.len()];
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn get_boolean(&self, vrs: &[Vr]) -> (Status, Vec<c_int>) {
        let f = sym!(
            self.fmu,
            "fmi2GetBoolean",
            unsafe extern "C" fn(Component, *const Vr, usize, *mut c_int) -> Status
        );
        let mut v = vec![-999; vrs.len()];
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn set_real(&self, vrs: &[Vr], values: &[f64]) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2SetReal",
            unsafe extern "C" fn(Component, *const Vr, usize, *const f64) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_integer(&self, vrs: &[Vr], values: &[c_int]) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2SetInteger",
            unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_boolean(&self, vrs: &[Vr], values: &[c_int]) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2SetBoolean",
            unsafe extern "C" fn(Component, *const Vr, usize, *const c_int) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn get_state(&self, state: &mut State) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2GetFMUstate",
            unsafe extern "C" fn(Component, *mut State) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, state) }
    }
    pub fn set_state(&self, state: State) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2SetFMUstate",
            unsafe extern "C" fn(Component, State) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, state) }
    }
    pub fn free_state(&self, state: &mut State) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2FreeFMUstate",
            unsafe extern "C" fn(Component, *mut State) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, state) }
    }
    pub fn serialize(&self, state: State) -> (Status, Vec<u8>) {
        let size_of = sym!(
            self.fmu,
            "fmi2SerializedFMUstateSize",
            unsafe extern "C" fn(Component, State, *mut usize) -> Status
        );
        let write = sym!(
            self.fmu,
            "fmi2SerializeFMUstate",
            unsafe extern "C" fn(Component, State, *mut c_char, usize) -> Status
        );
        let mut n = 0usize;
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        let s = unsafe { size_of(self.c, state, &mut n) };
        if s != OK {
            return (s, Vec::new());
        }
        let mut bytes = vec![0u8; n];
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        let s = unsafe { write(self.c, state, bytes.as_mut_ptr().cast(), n) };
        (s, bytes)
    }
    pub fn deserialize(&self, bytes: &[u8], state: &mut State) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2DeSerializeFMUstate",
            unsafe extern "C" fn(Component, *const c_char, usize, *mut State) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, bytes.as_ptr().cast(), bytes.len(), state) }
    }
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2SetDebugLogging",
            unsafe extern "C" fn(Component, c_int, usize, *const *const c_char) -> Status
        );
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap())
            .collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, c_int::from(on), ptrs.len(), ptrs.as_ptr()) }
    }
    pub fn real_status(&self, kind: c_int) -> (Status, f64) {
        let f = sym!(
            self.fmu,
            "fmi2GetRealStatus",
            unsafe extern "C" fn(Component, c_int, *mut f64) -> Status
        );
        let mut v = f64::NAN;
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        let s = unsafe { f(self.c, kind, &mut v) };
        (s, v)
    }
    pub fn boolean_status(&self, kind: c_int) -> (Status, c_int) {
        let f = sym!(
            self.fmu,
            "fmi2GetBooleanStatus",
            unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status
        );
        let mut v = -1;
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        let s = unsafe { f(self.c, kind, &mut v) };
        (s, v)
    }
    pub fn status(&self, kind: c_int) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2GetStatus",
            unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status
        );
        let mut v = -1;
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, kind, &mut v) }
    }
    pub fn integer_status(&self, kind: c_int) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2GetIntegerStatus",
            unsafe extern "C" fn(Component, c_int, *mut c_int) -> Status
        );
        let mut v = -1;
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, kind, &mut v) }
    }
    pub fn string_status(&self, kind: c_int) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2GetStringStatus",
            unsafe extern "C" fn(Component, c_int, *mut *const c_char) -> Status
        );
        let mut v = std::ptr::null();
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, kind, &mut v) }
    }
    pub fn get_string(&self, vrs: &[Vr]) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2GetString",
            unsafe extern "C" fn(Component, *const Vr, usize, *mut *const c_char) -> Status
        );
        let mut v = vec![std::ptr::null(); vrs.len()];
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) }
    }
    pub fn set_string(&self, vrs: &[Vr]) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2SetString",
            unsafe extern "C" fn(Component, *const Vr, usize, *const *const c_char) -> Status
        );
        let v = vec![c"x".as_ptr(); vrs.len()];
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn directional_derivative(&self) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2GetDirectionalDerivative",
            unsafe extern "C" fn(
                Component,
                *const Vr,
                usize,
                *const Vr,
                usize,
                *const f64,
                *mut f64,
            ) -> Status
        );
        let (u, k) = ([301u32], [201u32]);
        let dk = [1.0];
        let mut du = [0.0];
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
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
        let f = sym!(
            self.fmu,
            "fmi2SetRealInputDerivatives",
            unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *const f64) -> Status
        );
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
        unsafe { f(self.c, [201u32].as_ptr(), 1, [1].as_ptr(), [0.5].as_ptr()) }
    }
    pub fn get_output_derivatives(&self) -> Status {
        let f = sym!(
            self.fmu,
            "fmi2GetRealOutputDerivatives",
            unsafe extern "C" fn(Component, *const Vr, usize, *const c_int, *mut f64) -> Status
        );
        let mut v = [0.0];
        // SAFETY: an fmi2 function of this signature, called with an instance pointer and buffers that outlive the call (or deliberately bad ones the FMU must refuse).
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
