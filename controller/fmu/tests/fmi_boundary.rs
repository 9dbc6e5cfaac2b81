//! CraneDriveController's cdylib loaded as a master loads it (dlopen, the fmi2 names) and
//! driven through its C ABI: every function exported, every refusal an fmi2Error with a
//! logged reason, and the closed loop on a rigid mass reaching its target.
#![allow(non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::Mutex;

use crane_drive_controller::variables::VARIABLES;
use crane_drive_controller_fmu::GUID;
use libloading::Library;

const OK: c_int = 0;
const ERROR: c_int = 3;

/// The messages the logger received: (status, category, text).
#[derive(Default)]
struct Log(Mutex<Vec<(c_int, String, String)>>);

impl Log {
    fn take(&self) -> Vec<(c_int, String, String)> {
        std::mem::take(&mut *self.0.lock().unwrap())
    }
}

unsafe extern "C" fn logger(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the FMU passes back the environment we gave it (a `Log`) and NUL-terminated
    // strings valid during the call.
    let (log, category, message) = unsafe {
        (
            &*(env as *const Log),
            CStr::from_ptr(category).to_string_lossy().into_owned(),
            CStr::from_ptr(message).to_string_lossy().into_owned(),
        )
    };
    log.0.lock().unwrap().push((status, category, message));
}

#[repr(C)]
struct Callbacks {
    logger: Option<
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    >,
    allocate: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    environment: *mut c_void,
}

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const Callbacks,
    c_int,
    c_int,
) -> *mut c_void;
type Component = unsafe extern "C" fn(*mut c_void) -> c_int;
type Setup = unsafe extern "C" fn(*mut c_void, c_int, f64, f64, c_int, f64) -> c_int;
type GetReal = unsafe extern "C" fn(*mut c_void, *const c_uint, usize, *mut f64) -> c_int;
type SetReal = unsafe extern "C" fn(*mut c_void, *const c_uint, usize, *const f64) -> c_int;
type GetInt = unsafe extern "C" fn(*mut c_void, *const c_uint, usize, *mut c_int) -> c_int;
type DoStep = unsafe extern "C" fn(*mut c_void, f64, f64, c_int) -> c_int;
type GetState = unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> c_int;
type Free = unsafe extern "C" fn(*mut c_void);

/// The 34 fmi2 functions every FMU exports.
use fmi2::FUNCTIONS as ALL_FUNCTIONS;

/// The cdylib `cargo test` built beside this test binary.
fn library() -> Library {
    let exe = std::env::current_exe().unwrap();
    let path: PathBuf = exe
        .parent()
        .unwrap()
        .join("libcrane_drive_controller_fmu.so");
    // SAFETY: our own cdylib, which has no library initialisers.
    unsafe { Library::new(&path) }.unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

macro_rules! sym {
    ($lib:expr, $name:literal, $ty:ty) => {{
        // SAFETY: the symbol is an fmi2 function exported with exactly this C signature.
        let f: libloading::Symbol<$ty> = unsafe { $lib.get(concat!($name, "\0").as_bytes()) }
            .unwrap_or_else(|e| panic!("{} missing: {e}", $name));
        *f
    }};
}

fn vr(name: &str) -> c_uint {
    VARIABLES.iter().find(|v| v.name == name).unwrap().vr
}

struct Fmu {
    lib: Library,
    log: Box<Log>,
    callbacks: Box<Callbacks>,
}

impl Fmu {
    fn new() -> Self {
        let mut log = Box::new(Log::default());
        let callbacks = Box::new(Callbacks {
            logger: Some(logger),
            allocate: None,
            free: None,
            step_finished: None,
            environment: &mut *log as *mut Log as *mut c_void,
        });
        Self {
            lib: library(),
            log,
            callbacks,
        }
    }

    fn instantiate_with(&self, name: Option<&str>, kind: c_int, guid: &str) -> *mut c_void {
        let f = sym!(self.lib, "fmi2Instantiate", Instantiate);
        let name = name.map(|n| CString::new(n).unwrap());
        let guid = CString::new(guid).unwrap();
        let location = c"file:///tmp/resources";
        // SAFETY: valid strings and callbacks that outlive the instance.
        unsafe {
            f(
                name.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
                kind,
                guid.as_ptr(),
                location.as_ptr(),
                &*self.callbacks,
                0,
                1,
            )
        }
    }

    fn instantiate(&self) -> *mut c_void {
        let c = self.instantiate_with(Some("drives"), 1, GUID);
        assert!(!c.is_null(), "{:?}", self.log.take());
        c
    }

    fn call(&self, name: &str, c: *mut c_void) -> c_int {
        // SAFETY: an fmi2 function taking only the component.
        let f: libloading::Symbol<Component> =
            unsafe { self.lib.get(format!("{name}\0").as_bytes()) }.unwrap();
        // SAFETY: `c` is a live instance or a pointer the FMU must refuse.
        unsafe { f(c) }
    }

    fn setup(&self, c: *mut c_void) -> c_int {
        let f = sym!(self.lib, "fmi2SetupExperiment", Setup);
        // SAFETY: live instance.
        unsafe { f(c, 0, 0.0, 0.0, 0, 0.0) }
    }

    fn set_real(&self, c: *mut c_void, vrs: &[c_uint], values: &[f64]) -> c_int {
        let f = sym!(self.lib, "fmi2SetReal", SetReal);
        // SAFETY: arrays of vrs.len() elements.
        unsafe { f(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    fn get_real(&self, c: *mut c_void, vrs: &[c_uint]) -> (c_int, Vec<f64>) {
        let f = sym!(self.lib, "fmi2GetReal", GetReal);
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let status = unsafe { f(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (status, out)
    }

    fn do_step(&self, c: *mut c_void, t: f64, h: f64) -> c_int {
        let f = sym!(self.lib, "fmi2DoStep", DoStep);
        // SAFETY: live instance.
        unsafe { f(c, t, h, 1) }
    }

    fn free(&self, c: *mut c_void) {
        let f = sym!(self.lib, "fmi2FreeInstance", Free);
        // SAFETY: a live instance, freed once.
        unsafe { f(c) }
    }

    fn errors(&self) -> Vec<String> {
        self.log
            .take()
            .into_iter()
            .filter(|(s, _, _)| *s >= ERROR)
            .map(|(_, category, text)| {
                assert_eq!(category, "logStatusError");
                text
            })
            .collect()
    }
}

#[test]
fn all_34_functions_are_exported() {
    let lib = library();
    for name in ALL_FUNCTIONS {
        // SAFETY: only looking the symbol up.
        let found = unsafe { lib.get::<*const c_void>(format!("{name}\0").as_bytes()) };
        assert!(found.is_ok(), "{name}");
    }
}

#[test]
fn instantiate_refuses_a_wrong_guid_type_or_name_with_a_message() {
    let fmu = Fmu::new();
    assert!(fmu.instantiate_with(Some("x"), 1, "{0}").is_null());
    assert!(fmu.errors()[0].contains("does not match this binary's guid"));
    assert!(fmu.instantiate_with(Some("x"), 0, GUID).is_null());
    assert!(fmu.errors()[0].contains("Co-Simulation"));
    assert!(fmu.instantiate_with(None, 1, GUID).is_null());
    assert!(fmu.errors()[0].contains("instanceName is NULL"));
}

#[test]
fn calls_out_of_order_and_bad_pointers_are_errors_with_a_reason() {
    let fmu = Fmu::new();
    let c = fmu.instantiate();
    assert_eq!(fmu.do_step(c, 0.0, 0.01), ERROR);
    assert!(fmu.errors()[0].contains("fmi2DoStep is not allowed in state instantiated"));
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), ERROR);
    assert_eq!(fmu.errors().len(), 1);
    assert_eq!(
        fmu.call("fmi2EnterInitializationMode", std::ptr::null_mut()),
        ERROR
    );
    let mut not_an_instance = [0u64; 16];
    let p = not_an_instance.as_mut_ptr() as *mut c_void;
    assert_eq!(fmu.call("fmi2EnterInitializationMode", p), ERROR);
    assert_eq!(fmu.do_step(p, 0.0, 0.01), ERROR);
    assert_eq!(fmu.setup(c), OK);
    assert_eq!(fmu.call("fmi2EnterInitializationMode", c), OK);
    // NULL arrays with a count.
    let f = sym!(fmu.lib, "fmi2GetReal", GetReal);
    // SAFETY: NULL arrays the FMU must refuse.
    let status = unsafe { f(c, std::ptr::null(), 1, std::ptr::null_mut()) };
    assert_eq!(status, ERROR);
    let e = fmu.errors();
    assert!(e[0].contains("argument vr is NULL"), "{e:?}");
    // FMU states are not provided.
    let g = sym!(fmu.lib, "fmi2GetFMUstate", GetState);
    let mut state = std::ptr::null_mut();
    // SAFETY: a live instance and a writable handle.
    assert_eq!(unsafe { g(c, &mut state) }, ERROR);
    assert!(fmu.errors()[0].contains("canGetAndSetFMUstate"));
    fmu.free(c);
    fmu.free(std::ptr::null_mut());
}

#[test]
fn bad_values_are_refused_naming_the_variable_and_nothing_changes() {
    let fmu = Fmu::new();
    let c = fmu.instantiate();
    let (mass, vmax) = (vr("trolley.mass"), vr("trolley.vmax"));
    assert_eq!(fmu.set_real(c, &[vmax, mass], &[2.0, -5.0]), ERROR);
    let msg = &fmu.errors()[0];
    assert!(
        msg.contains("trolley.mass = -5 is outside its range [0.1, "),
        "{msg}"
    );
    fmu.setup(c);
    assert_eq!(fmu.call("fmi2EnterInitializationMode", c), OK);
    // All or nothing: vmax kept its start value.
    assert_eq!(fmu.get_real(c, &[vmax]), (OK, vec![1.0]));
    assert_eq!(
        fmu.set_real(c, &[vr("trolley.vMeasured")], &[f64::NAN]),
        ERROR
    );
    assert!(fmu.errors()[0].contains("trolley.vMeasured = NaN is not a finite number"));
    assert_eq!(fmu.set_real(c, &[vr("trolley.driveForce")], &[1.0]), ERROR);
    assert!(fmu.errors()[0].contains("trolley.driveForce has causality output: it cannot be set"));
    assert_eq!(fmu.get_real(c, &[9999]).0, ERROR);
    assert!(fmu.errors()[0].contains("unknown value reference 9999"));
    let gi = sym!(fmu.lib, "fmi2GetInteger", GetInt);
    let mut n = 0;
    // SAFETY: one value reference, one output.
    assert_eq!(unsafe { gi(c, &vr("g"), 1, &mut n) }, ERROR);
    assert!(fmu.errors()[0].contains("(g) is a Real variable, not Integer"));
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), OK);
    assert_eq!(fmu.set_real(c, &[mass], &[300.0]), ERROR);
    assert!(fmu.errors()[0].contains("trolley.mass is a fixed parameter"));
    assert_eq!(fmu.do_step(c, 0.5, 0.01), ERROR);
    assert!(fmu.errors()[0].contains("is not the FMU's time 0"));
    assert_eq!(fmu.do_step(c, 0.0, -0.01), ERROR);
    assert_eq!(fmu.errors().len(), 1);
    assert_eq!(fmu.call("fmi2Reset", c), OK);
    assert_eq!(fmu.get_real(c, &[mass]).0, ERROR); // instantiated: no getters
    fmu.free(c);
}

#[test]
fn the_closed_loop_on_a_rigid_mass_arrives_through_the_c_abi() {
    // The master's side of the loop: a rigid mass integrating the acceleration command,
    // stepped with the same 0.01 s the drive system uses.
    let fmu = Fmu::new();
    let c = fmu.instantiate();
    fmu.setup(c);
    fmu.call("fmi2EnterInitializationMode", c);
    let (s_in, v_in, cmd) = (
        vr("trolley.sMeasured"),
        vr("trolley.vMeasured"),
        vr("trolley.accelerationCmd"),
    );
    assert_eq!(fmu.set_real(c, &[s_in], &[1.0]), OK);
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), OK);
    let (mut s, mut v, h) = (1.0, 0.0, 0.01);
    for k in 0..2500 {
        let (_, a) = fmu.get_real(c, &[cmd]);
        assert_eq!(fmu.do_step(c, k as f64 * h, h), OK);
        s += v * h + 0.5 * a[0] * h * h;
        v += a[0] * h;
        assert_eq!(fmu.set_real(c, &[s_in, v_in], &[s, v]), OK);
    }
    assert!((s - 13.0).abs() < 1e-2 && v.abs() < 1e-3, "{s} {v}");
    let (_, r) = fmu.get_real(c, &[vr("trolley.sReference"), vr("shaper.period")]);
    assert!((r[0] - 13.0).abs() < 1e-12, "{r:?}");
    assert!((r[1] - 2.0 * std::f64::consts::PI * (5.0_f64 / 9.81).sqrt()).abs() < 1e-12);
    assert_eq!(fmu.call("fmi2Terminate", c), OK);
    fmu.free(c);
}

#[test]
fn bad_hoist_values_are_refused_naming_the_variable() {
    let fmu = Fmu::new();
    let c = fmu.instantiate();
    let (force_max, distance) = (vr("hoist.forceMax"), vr("hoist.distance"));
    assert_eq!(fmu.set_real(c, &[force_max], &[0.0]), ERROR);
    let msg = &fmu.errors()[0];
    assert!(
        msg.contains("hoist.forceMax = 0 is outside its range [0.001, "),
        "{msg}"
    );
    assert_eq!(fmu.set_real(c, &[vr("hoist.vmax")], &[-1.0]), ERROR);
    assert!(fmu.errors()[0].contains("hoist.vmax = -1 is outside its range [0.001, 100]"));
    assert_eq!(fmu.set_real(c, &[distance], &[1001.0]), ERROR);
    assert!(fmu.errors()[0].contains("hoist.distance = 1001 is outside its range [-1000, 1000]"));
    let si = sym!(
        fmu.lib,
        "fmi2SetInteger",
        unsafe extern "C" fn(*mut c_void, *const c_uint, usize, *const c_int) -> c_int
    );
    // SAFETY: one value reference, one value.
    assert_eq!(unsafe { si(c, &vr("shaper.tracking"), 1, &2) }, ERROR);
    assert!(fmu.errors()[0].contains("shaper.tracking = 2 is outside its range [0, 1]"));
    assert_eq!(
        fmu.set_real(c, &[vr("hoist.aMeasured")], &[f64::INFINITY]),
        ERROR
    );
    assert!(fmu.errors()[0].contains("hoist.aMeasured = inf is not a finite number"));
    // A move that would take the cable below its minimum: refused when the design is made.
    assert_eq!(
        fmu.set_real(c, &[distance, vr("hoist.length")], &[-4.0, 3.0]),
        OK
    );
    fmu.setup(c);
    assert_eq!(fmu.call("fmi2EnterInitializationMode", c), OK);
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), ERROR);
    let msg = &fmu.errors()[0];
    assert!(
        msg.contains("hoist.distance = -4 would take the cable from hoist.length = 3 m to -1 m")
            && msg.contains("hoist.distance in [-2.99, 1000]"),
        "{msg}"
    );
    fmu.free(c);
}

#[test]
fn the_hoist_loop_lowers_the_payload_through_the_c_abi_and_holds_its_weight() {
    // The crane's hoist with the payload hanging still: tension m_P (g - r''), r'' the
    // command held over the step.
    let fmu = Fmu::new();
    let c = fmu.instantiate();
    fmu.setup(c);
    fmu.call("fmi2EnterInitializationMode", c);
    let [r_in, v_in, a_in, f_in, cmd, force] = [
        "hoist.length",
        "hoist.vMeasured",
        "hoist.aMeasured",
        "cable.tension",
        "hoist.accelerationCmd",
        "hoist.driveForce",
    ]
    .map(vr);
    let (m_p, g) = (400.0, 9.81);
    assert_eq!(fmu.set_real(c, &[vr("hoist.distance")], &[2.0]), OK);
    assert_eq!(fmu.set_real(c, &[f_in], &[m_p * g]), OK);
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), OK);
    let (mut r, mut v, h) = (5.0, 0.0, 0.01);
    for k in 0..2000 {
        let (_, a) = fmu.get_real(c, &[cmd]);
        assert_eq!(fmu.do_step(c, k as f64 * h, h), OK);
        r += v * h + 0.5 * a[0] * h * h;
        v += a[0] * h;
        let tension = m_p * (g - a[0]);
        assert_eq!(
            fmu.set_real(c, &[r_in, v_in, a_in, f_in], &[r, v, a[0], tension]),
            OK
        );
    }
    assert!((r - 7.0).abs() < 1e-3 && v.abs() < 1e-3, "{r} {v}");
    let (_, f) = fmu.get_real(c, &[force, vr("hoist.sReference")]);
    assert!((f[0] - m_p * g).abs() < 0.1, "{f:?}");
    assert!((f[1] - 7.0).abs() < 1e-12, "{f:?}");
    assert_eq!(fmu.call("fmi2Terminate", c), OK);
    fmu.free(c);
}
