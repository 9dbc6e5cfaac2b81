//! The FMI call-sequence fuzzer's harness: turns a byte string into a sequence of calls to the
//! 34 exported fmi2 functions (called in-process, through the rlib), makes them, and checks the
//! invariants below. Shared, unchanged, by the libFuzzer target
//! (`fuzz/fuzz_targets/fmi_calls.rs`) and by the stable replay test (`tests/fuzz_corpus.rs`),
//! which both include this file with `#[path]`.
//!
//! Every input is valid: bytes are read as opcodes and arguments, and running out of bytes
//! reads zeros. Up to three instances live at once; each op names one.
//!
//! Invariants, each a panic (libFuzzer's crash) when broken:
//! - every call returns a defined status: Ok, Warning, Discard or Error, never Discard from
//!   fmi2DoStep, never Fatal or Pending;
//! - nothing panics inside the FMU (the shell would contain it and log "fmi2Xxx: internal
//!   error (…)": a bug all the same);
//! - every log message has valid C strings, a declared category, our componentEnvironment and
//!   no printf directive;
//! - a call that returns fmi2Error or fmi2Discard leaves every getter's answer (status and
//!   bits) as it was before the call;
//! - an instance that returned fmi2Error, once reset, reproduces a clean reference run bit for
//!   bit.
//!
//! Undefined behaviour (an invalid access, a leak) is the sanitizer's to find: the fuzzer
//! runs under AddressSanitizer and LeakSanitizer.

use std::cell::{Cell, RefCell};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::OnceLock;

use gantry_crane::fmi::api::*;
use gantry_crane::fmi::checksum::fnv1a; // the serialized state's checksum (its last 8 bytes)
use gantry_crane::fmi::types::*;
use gantry_crane::fmi::{Kind, GUID, VARIABLES};
use gantry_crane::model::crane::MAX_INTERNAL_STEPS;
use gantry_crane::model::drives::step_plan::internal_steps;

/// Most calls one input makes: each execution stays in the milliseconds.
const MAX_OPS: usize = 48;
/// Instances alive at once.
const SLOTS: usize = 3;
/// Serialized states kept for later deserialization.
const BLOBS: usize = 4;
/// Most internal steps one fmi2DoStep of the fuzzer may ask for (a longer step is shortened).
const MAX_STEPS_PER_CALL: f64 = 64.0;
/// Largest mesh (elements per member) the fuzzer builds; larger valid counts are clamped.
const MAX_MESH: i32 = 12;

// ---------------------------------------------------------------------------------------
// Reading the input

/// The fuzzer's bytes, read front to back; zeros once they run out.
struct Input<'a> {
    data: &'a [u8],
    at: usize,
}

impl Input<'_> {
    fn done(&self) -> bool {
        self.at >= self.data.len()
    }
    fn u8(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }
    fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    fn u64(&mut self) -> u64 {
        u64::from(self.u32()) | (u64::from(self.u32()) << 32)
    }
    fn below(&mut self, n: usize) -> usize {
        if n <= 256 {
            self.u8() as usize % n
        } else {
            self.u16() as usize % n
        }
    }
    fn flag(&mut self) -> bool {
        self.u8() & 1 == 1
    }
    /// Up to `max` raw bytes.
    fn bytes(&mut self, max: usize) -> Vec<u8> {
        let n = self.below(max + 1);
        (0..n).map(|_| self.u8()).collect()
    }

    /// A real from the hostile palette: NaN, infinities, signed zeros, subnormals, the
    /// extremes, any bit pattern, and ordinary small numbers.
    fn real(&mut self) -> f64 {
        match self.u8() % 16 {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => -0.0,
            4 => 0.0,
            5 => f64::from_bits(1), // the smallest subnormal
            6 => f64::MIN_POSITIVE / 3.0,
            7 => f64::MAX,
            8 => -f64::MAX,
            9 => -1e300,
            10 => f64::from_bits(self.u64()),
            11 => -f64::from(self.u8()),
            12 => f64::from(self.u16()) / 100.0,
            13 => -f64::from(self.u16()) / 1000.0,
            _ => f64::from(self.u8()) / 10.0,
        }
    }

    /// A value for a Real variable: often near its start value, otherwise the palette.
    fn real_for(&mut self, vr: u32) -> f64 {
        let start = VARIABLES.iter().find(|v| v.vr == vr).and_then(|v| v.start);
        match (self.u8() % 4, start) {
            (0 | 1, Some(x)) => x * f64::from(self.u8()) / 64.0,
            _ => self.real(),
        }
    }

    /// An integer from the palette: extremes, mode codes in and out of range, any bits.
    fn integer(&mut self) -> i32 {
        match self.u8() % 10 {
            0 => i32::MIN,
            1 => i32::MAX,
            2 => -1,
            3 => 10_000,
            4 => 10_001,
            5 => 1001,
            6 => self.u32() as i32,
            _ => i32::from(self.u8() % 8),
        }
    }

    /// A value reference: mostly a declared one (of any type), sometimes anything.
    fn vr(&mut self) -> u32 {
        match self.u8() {
            0..=219 => VARIABLES[self.below(VARIABLES.len())].vr,
            220..=239 => u32::from(self.u16()),
            240..=247 => self.u32(),
            _ => [0, u32::MAX, 60, 100, 107, 200, 204, 300, 340][self.below(9)],
        }
    }

    /// A value reference of type `ty` most of the time, any other sometimes.
    fn vr_of(&mut self, ty: Kind) -> u32 {
        if self.u8() < 200 {
            let typed: Vec<u32> = VARIABLES
                .iter()
                .filter(|v| v.kind == ty)
                .map(|v| v.vr)
                .collect();
            typed[self.below(typed.len())]
        } else {
            self.vr()
        }
    }

    /// A C string argument: usually `usual`, else NULL, empty, long, odd bytes.
    fn string(&mut self, usual: &str) -> Option<CString> {
        let text: Vec<u8> = match self.u8() {
            0..=199 => usual.as_bytes().to_vec(),
            200..=209 => return None,
            210..=214 => Vec::new(),
            215..=219 => vec![b'x'; 4096],
            220..=229 => format!("{usual}%s%n%%").into_bytes(),
            _ => self.bytes(48),
        };
        let text: Vec<u8> = text.into_iter().filter(|&b| b != 0).collect();
        Some(CString::new(text).expect("NUL bytes removed"))
    }
}

fn ptr(s: &Option<CString>) -> *const c_char {
    s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr())
}

fn vr_named(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name} is declared"))
        .vr
}

// ---------------------------------------------------------------------------------------
// The master's side: callbacks and the logger's checks

/// What the logger saw for one instance; passed as componentEnvironment.
struct Env {
    tag: u64,
    messages: Cell<u64>,
    /// The first broken logger contract or contained panic.
    violation: RefCell<Option<String>>,
}

const ENV_TAG: u64 = 0x4655_5a5a_454e_5631;

impl Env {
    fn new() -> Box<Env> {
        Box::new(Env {
            tag: ENV_TAG,
            messages: Cell::new(0),
            violation: RefCell::new(None),
        })
    }
    fn check(&self, what: &str) {
        if let Some(v) = self.violation.borrow_mut().take() {
            panic!("{what}: {v}");
        }
    }
}

/// fmi2CallbackFunctions as the master's side declares it (the workspace's one loader's).
use fmi2_master::Callbacks;

/// The memory callbacks: the FMU declares it never calls them.
unsafe extern "C" fn allocate(_n: usize, _size: usize) -> *mut c_void {
    panic!("the FMU called allocateMemory (canNotUseMemoryManagementFunctions=\"true\")")
}
unsafe extern "C" fn free(_p: *mut c_void) {
    panic!("the FMU called freeMemory (canNotUseMemoryManagementFunctions=\"true\")")
}

const CATEGORIES: [&str; 4] = [
    "logStatusWarning",
    "logStatusError",
    "logEvents",
    "logCalls",
];

unsafe extern "C" fn logger(
    env: *mut c_void,
    instance: Fmi2String,
    status: c_int,
    category: Fmi2String,
    message: Fmi2String,
) {
    if env.is_null() || !(env as usize).is_multiple_of(std::mem::align_of::<Env>()) {
        panic!("the logger got componentEnvironment {env:?}, not ours");
    }
    // SAFETY: non-NULL and aligned; every instance with this logger got a live `Env` as its
    // environment, and the tag check below refuses anything else the FMU might pass.
    let env = unsafe { &*(env as *const Env) };
    assert_eq!(
        env.tag, ENV_TAG,
        "the logger got a foreign componentEnvironment"
    );
    env.messages.set(env.messages.get() + 1);
    let text = |p: Fmi2String, what: &str| -> Result<String, String> {
        if p.is_null() {
            return Err(format!("{what} is NULL"));
        }
        // SAFETY: non-NULL; the FMU passes NUL-terminated strings valid during the call.
        let s = unsafe { CStr::from_ptr(p) };
        s.to_str()
            .map(str::to_owned)
            .map_err(|e| format!("{what} is not UTF-8: {e}"))
    };
    let result = (|| -> Result<(), String> {
        text(instance, "instanceName")?;
        let category = text(category, "category")?;
        let message = text(message, "message")?;
        if !CATEGORIES.contains(&category.as_str()) {
            return Err(format!("undeclared category {category:?}"));
        }
        if message.contains('%') {
            return Err(format!("message with a printf directive: {message:?}"));
        }
        if !(Fmi2Status::Ok as c_int..=Fmi2Status::Error as c_int).contains(&status) {
            return Err(format!(
                "logged status {status} (fatal, pending or no status): {message}"
            ));
        }
        // The shell's words for a contained panic, "fmi2Xxx: internal error (…)"; a message
        // that only quotes the master's strings (a guid, a name) may contain them anywhere.
        let contained_panic = message.split_once(": ").is_some_and(|(function, rest)| {
            function.starts_with("fmi2") && rest.starts_with("internal error (")
        });
        if contained_panic {
            return Err(format!("a panic inside the FMU: {message}"));
        }
        Ok(())
    })();
    if let Err(e) = result {
        env.violation.borrow_mut().get_or_insert(e);
    }
}

// ---------------------------------------------------------------------------------------
// One instance, as the master holds it

struct Slot {
    c: Fmi2Component,
    env: Box<Env>,
    _callbacks: Option<Box<Callbacks>>,
    /// FMU states this instance handed out and the master has not freed.
    states: Vec<Fmi2FmuState>,
    /// Addresses of states freed (a stale pointer the FMU must not read).
    stale: Vec<usize>,
    /// Whether the invariant "an error changes no getter's answer" is checked on this
    /// instance (reading every variable before each call builds models in the instantiated
    /// state, so half the instances are left unobserved to explore the paths without it).
    observed: bool,
    errored: bool,
}

/// Every getter's answer: status and bits for each variable, then the time.
fn observe(c: Fmi2Component) -> Vec<u64> {
    let mut seen = Vec::with_capacity(2 * VARIABLES.len() + 2);
    for v in VARIABLES.iter() {
        let vr = [v.vr];
        let (status, bits) = match v.kind {
            Kind::Real => {
                let mut x = [f64::from_bits(0x7ff8_dead_beef_0001)];
                // SAFETY: `c` is a live instance; one value reference and one writable value.
                let s = unsafe { fmi2GetReal(c, vr.as_ptr(), 1, x.as_mut_ptr()) };
                (s, x[0].to_bits())
            }
            Kind::Integer => {
                let mut n = [-0x5eed];
                // SAFETY: as above.
                let s = unsafe { fmi2GetInteger(c, vr.as_ptr(), 1, n.as_mut_ptr()) };
                (s, n[0] as u32 as u64)
            }
            Kind::Boolean => {
                let mut b = [-0x5eed];
                // SAFETY: as above.
                let s = unsafe { fmi2GetBoolean(c, vr.as_ptr(), 1, b.as_mut_ptr()) };
                (s, b[0] as u32 as u64)
            }
        };
        seen.push(status as u64);
        seen.push(bits);
    }
    let mut t = f64::from_bits(0x7ff8_dead_beef_0002);
    // SAFETY: `c` is live; `t` is writable.
    let s = unsafe { fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
    seen.push(s as u64);
    seen.push(t.to_bits());
    seen
}

fn time_of(c: Fmi2Component) -> Option<f64> {
    let mut t = 0.0;
    // SAFETY: `c` is live; `t` is writable.
    let s = unsafe { fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
    (s == Fmi2Status::Ok).then_some(t)
}

fn real_of(c: Fmi2Component, vr: u32) -> Option<f64> {
    let mut x = 0.0;
    // SAFETY: `c` is live; one value reference and one writable value.
    let s = unsafe { fmi2GetReal(c, &vr, 1, &mut x) };
    (s == Fmi2Status::Ok).then_some(x)
}

/// Whether to print every call and its status (FMI_FUZZ_TRACE set): for reading an input.
fn trace() -> bool {
    static TRACE: OnceLock<bool> = OnceLock::new();
    *TRACE.get_or_init(|| std::env::var_os("FMI_FUZZ_TRACE").is_some())
}

fn defined(status: Fmi2Status, what: &str) -> Fmi2Status {
    assert!(
        matches!(
            status,
            Fmi2Status::Ok | Fmi2Status::Warning | Fmi2Status::Discard | Fmi2Status::Error
        ),
        "{what} returned {status:?}"
    );
    status
}

fn instantiate_ok(name: &CStr, callbacks: &Callbacks) -> Fmi2Component {
    let guid = CString::new(GUID).expect("no NUL");
    // SAFETY: valid C strings, a callback table that outlives the instance (its owner keeps
    // it), laid out as fmi2CallbackFunctions.
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            c"file:///tmp/GantryCrane/resources".as_ptr(),
            (callbacks as *const Callbacks).cast(),
            FMI2_FALSE,
            FMI2_TRUE,
        )
    }
}

/// Sets a small mesh (4 elements on the top beam, 2 per column): most instances use it, so
/// that building the model costs little; the others keep the default mesh.
fn small_mesh(c: Fmi2Component) {
    let vrs = [vr_named("frame.nTop"), vr_named("frame.nLeg")];
    // SAFETY: `c` is a live, freshly instantiated or reset instance; two elements each.
    let s = unsafe { fmi2SetInteger(c, vrs.as_ptr(), 2, [4, 2].as_ptr()) };
    assert_eq!(s, Fmi2Status::Ok, "setting the mesh of a fresh instance");
}

/// A clean run from a freshly reset instance: a small mesh, a few steps, every variable read
/// after each. Err names the call that failed.
fn clean_run(c: Fmi2Component) -> Result<Vec<u64>, String> {
    let ok = |s: Fmi2Status, what: &str| {
        if s == Fmi2Status::Ok {
            Ok(())
        } else {
            Err(format!("{what} returned {s:?}"))
        }
    };
    // SAFETY (every call below): `c` is live; arrays hold as many elements as their counts.
    unsafe {
        ok(fmi2Reset(c), "fmi2Reset")?;
        small_mesh(c);
        ok(
            fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 0.04),
            "fmi2SetupExperiment",
        )?;
        ok(
            fmi2EnterInitializationMode(c),
            "fmi2EnterInitializationMode",
        )?;
        ok(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode")?;
        let mut seen = observe(c);
        let mut t = 0.0;
        for _ in 0..4 {
            ok(fmi2DoStep(c, t, 0.01, FMI2_TRUE), "fmi2DoStep")?;
            t += 0.01;
            seen.extend(observe(c));
        }
        Ok(seen)
    }
}

/// The clean run of a fresh instance, computed once per process.
fn reference_run() -> &'static [u64] {
    static REFERENCE: OnceLock<Vec<u64>> = OnceLock::new();
    REFERENCE.get_or_init(|| {
        let env = Env::new();
        let callbacks = callbacks_for(&env);
        let c = instantiate_ok(c"reference", &callbacks);
        assert!(!c.is_null(), "the reference instance");
        let run = clean_run(c).expect("the reference run");
        env.check("the reference run");
        // SAFETY: `c` is live and not used again.
        unsafe { fmi2FreeInstance(c) };
        run
    })
}

fn callbacks_for(env: &Env) -> Box<Callbacks> {
    Box::new(Callbacks {
        logger: Some(logger),
        allocate: Some(allocate),
        free: Some(free),
        step_finished: None,
        environment: env as *const Env as *mut c_void,
    })
}

/// Rewrites the trailing checksum, so that a corrupted body reaches the parser behind it.
fn fix_checksum(blob: &mut [u8]) {
    if blob.len() >= 8 {
        let n = blob.len() - 8;
        let sum = fnv1a(&blob[..n]);
        blob[n..].copy_from_slice(&sum.to_le_bytes());
    }
}

/// Offset of the first (value reference, type, value) entry in a serialized state.
fn first_entry() -> usize {
    8 + 4 + 4 + GUID.len() + 1 + 8 + 1 + 8 + 8 + 4
}

// ---------------------------------------------------------------------------------------
// The run

struct Run<'a> {
    input: Input<'a>,
    slots: [Option<Slot>; SLOTS],
    blobs: Vec<Vec<u8>>,
    mesh: [u32; 2],
    dt: u32,
}

/// Runs the call sequence `data` encodes and checks every invariant (panics on a violation).
pub fn run(data: &[u8]) {
    let reference = reference_run();
    let mut run = Run {
        input: Input { data, at: 0 },
        slots: [None, None, None],
        blobs: Vec::new(),
        mesh: [vr_named("frame.nTop"), vr_named("frame.nLeg")],
        dt: vr_named("solver.dt"),
    };
    let mut ops = 0;
    while !run.input.done() && ops < MAX_OPS {
        run.step();
        ops += 1;
    }
    // Every instance that returned fmi2Error is reset and must run like a fresh one.
    for k in 0..SLOTS {
        if run.slots[k].as_ref().is_some_and(|s| s.errored) {
            run.check_clean_run(k, reference);
        }
    }
    // Free what is left, in an order the input chooses, states and all.
    let order = run.input.u8();
    for k in 0..SLOTS {
        run.free_instance((k + order as usize) % SLOTS);
    }
}

impl Run<'_> {
    fn step(&mut self) {
        let op = self.input.u8() % 24;
        let k = self.input.below(SLOTS);
        match op {
            0 => self.instantiate(k),
            1 if self.input.u8() < 64 => self.free_instance(k),
            22 => self.null_component(),
            23 => {
                if self.slots[k].is_some() {
                    self.check_clean_run(k, reference_run());
                }
            }
            _ => {
                if self.slots[k].is_none() {
                    self.instantiate(k);
                }
                if self.slots[k].is_some() {
                    self.call(k, op);
                }
            }
        }
    }

    fn instantiate(&mut self, k: usize) {
        self.free_instance(k);
        let i = &mut self.input;
        let name = i.string(&format!("fuzzed {k}"));
        let guid = match i.u8() {
            0..=229 => Some(CString::new(GUID).expect("no NUL")),
            230..=235 => None,
            236..=241 => Some(CString::new(GUID.replace('-', "")).expect("no NUL")),
            _ => i.string(GUID),
        };
        let usual_uri = [
            "file:///tmp/GantryCrane/resources",
            "file:////tmp/GantryCrane/resources/",
            "file:/tmp/a%20b",
            "file://localhost/tmp/",
            "http://example.invalid/x",
            "file:///%zz%2",
            "file:///tmp/%00/x",
            "relative/path",
        ][i.below(8)];
        let uri = i.string(usual_uri);
        let fmu_type = match i.u8() {
            0..=239 => FMI2_CO_SIMULATION,
            240..=247 => FMI2_MODEL_EXCHANGE,
            _ => i.u32() as c_int,
        };
        let env = Env::new();
        let callbacks = match i.u8() {
            0..=219 => Some(callbacks_for(&env)),
            220..=237 => None,
            _ => {
                let mut cb = callbacks_for(&env);
                cb.logger = None;
                Some(cb)
            }
        };
        let visible = i.u8() as c_int - 128;
        let logging = i.u8() as c_int % 3;
        let observed = i.flag();
        let small = i.u8() < 224;
        let table = callbacks
            .as_deref()
            .map_or(std::ptr::null(), |cb| (cb as *const Callbacks).cast());
        // SAFETY: strings are NULL or NUL-terminated; `table` is NULL or a callback table laid
        // out as fmi2CallbackFunctions that lives as long as the instance (the slot owns it).
        let c = unsafe {
            fmi2Instantiate(
                ptr(&name),
                fmu_type,
                ptr(&guid),
                ptr(&uri),
                table,
                visible,
                logging,
            )
        };
        env.check("fmi2Instantiate");
        let valid = name.is_some()
            && fmu_type == FMI2_CO_SIMULATION
            && guid
                .as_ref()
                .is_some_and(|g| g.as_bytes() == GUID.as_bytes());
        assert_eq!(
            !c.is_null(),
            valid,
            "fmi2Instantiate(name {name:?}, type {fmu_type}, guid {guid:?}) gave {c:?}"
        );
        if !c.is_null() {
            if small {
                small_mesh(c);
            }
            self.slots[k] = Some(Slot {
                c,
                env,
                _callbacks: callbacks,
                states: Vec::new(),
                stale: Vec::new(),
                observed,
                errored: false,
            });
        }
    }

    fn free_instance(&mut self, k: usize) {
        if let Some(slot) = self.slots[k].take() {
            // States not freed are the instance's to release.
            // SAFETY: `slot.c` is live and never used again.
            unsafe { fmi2FreeInstance(slot.c) };
            slot.env.check("fmi2FreeInstance");
        }
    }

    fn check_clean_run(&mut self, k: usize, reference: &[u64]) {
        let slot = self.slots[k].as_mut().expect("a live instance");
        let run = clean_run(slot.c)
            .unwrap_or_else(|e| panic!("after fmi2Reset, the clean run failed: {e}"));
        slot.env.check("the clean run");
        assert!(
            run == reference,
            "after fmi2Reset the clean run differs from a fresh instance's"
        );
        slot.errored = false;
    }

    /// A call on a NULL component: refused, never dereferenced.
    fn null_component(&mut self) {
        let c = std::ptr::null_mut();
        let mut t = 0.0;
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        // SAFETY: a NULL component, which every function must refuse before reading anything.
        let status = unsafe {
            match self.input.u8() % 8 {
                0 => fmi2DoStep(c, 0.0, 0.01, FMI2_FALSE),
                1 => fmi2GetReal(c, [1].as_ptr(), 1, &mut t),
                2 => fmi2GetFMUstate(c, &mut s),
                3 => fmi2Reset(c),
                4 => fmi2SetDebugLogging(c, FMI2_TRUE, 0, std::ptr::null()),
                5 => fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t),
                6 => fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
                _ => {
                    fmi2FreeInstance(c);
                    Fmi2Status::Error
                }
            }
        };
        assert_eq!(status, Fmi2Status::Error, "a call on a NULL component");
    }

    /// One call on the live instance `k`, with the error invariant around it.
    fn call(&mut self, k: usize, op: u8) {
        let (c, observed) = {
            let slot = self.slots[k].as_ref().expect("live");
            (slot.c, slot.observed)
        };
        let before = observed.then(|| observe(c));
        let (status, what) = self.make_call(k, c, op);
        if trace() {
            eprintln!("[{k}] {what} -> {status:?}");
        }
        defined(status, what);
        let slot = self.slots[k].as_mut().expect("live");
        slot.env.check(what);
        if matches!(status, Fmi2Status::Error | Fmi2Status::Discard) {
            if status == Fmi2Status::Error {
                slot.errored = true;
            }
            if let Some(before) = before {
                let after = observe(c);
                slot.env.check("the getters after an error");
                if let Some(i) = (0..before.len()).find(|&i| before[i] != after[i]) {
                    let var = VARIABLES.get(i / 2).map_or("the time", |v| v.name);
                    panic!(
                        "{what} returned {status:?} but changed what the getters answer for {var}: \
                         {:#x} before, {:#x} after",
                        before[i], after[i]
                    );
                }
            }
        }
    }

    /// Makes the call `op` on `c` with arguments from the input.
    fn make_call(&mut self, k: usize, c: Fmi2Component, op: u8) -> (Fmi2Status, &'static str) {
        match op {
            1 | 2 => {
                let i = &mut self.input;
                let (tol_defined, tol, start) = (
                    i.u8() as c_int % 2,
                    i.real(),
                    match i.u8() {
                        0..=199 => 0.0,
                        _ => i.real(),
                    },
                );
                let stop_defined = i.u8() as c_int % 3;
                let stop = match i.u8() {
                    0..=127 => 0.1,
                    128..=199 => f64::from(i.u8()) / 100.0,
                    _ => i.real(),
                };
                // SAFETY: `c` is live; scalar arguments only.
                let s =
                    unsafe { fmi2SetupExperiment(c, tol_defined, tol, start, stop_defined, stop) };
                (s, "fmi2SetupExperiment")
            }
            // SAFETY: `c` is live.
            3 => (
                unsafe { fmi2EnterInitializationMode(c) },
                "fmi2EnterInitializationMode",
            ),
            // SAFETY: `c` is live.
            4 => (
                unsafe { fmi2ExitInitializationMode(c) },
                "fmi2ExitInitializationMode",
            ),
            // SAFETY: `c` is live.
            5 => (unsafe { fmi2Terminate(c) }, "fmi2Terminate"),
            6 => {
                // SAFETY: `c` is live.
                let s = unsafe { fmi2Reset(c) };
                assert_eq!(s, Fmi2Status::Ok, "fmi2Reset");
                if self.input.u8() < 224 {
                    small_mesh(c);
                }
                (s, "fmi2Reset")
            }
            7 => self.debug_logging(c),
            8 | 9 => self.set_values(c),
            10 => self.get_values(c),
            11..=13 => self.do_step(c),
            14 => self.get_state(k, c),
            15 => self.set_state(k, c),
            16 => self.free_state(k, c),
            17 => self.serialize(k, c),
            18 => self.deserialize(k, c),
            19 => self.status_call(c),
            20 => self.unsupported(c),
            _ => {
                // SAFETY: the two functions without arguments return static C strings.
                let (platform, version) = unsafe {
                    (
                        CStr::from_ptr(fmi2GetTypesPlatform()),
                        CStr::from_ptr(fmi2GetVersion()),
                    )
                };
                assert_eq!(platform.to_bytes(), b"default");
                assert_eq!(version.to_bytes(), b"2.0");
                (Fmi2Status::Ok, "fmi2GetVersion")
            }
        }
    }

    fn debug_logging(&mut self, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let i = &mut self.input;
        let on = i.u8() as c_int % 3;
        let n = i.below(4);
        let names: Vec<Option<CString>> = (0..n)
            .map(|_| match i.u8() % 8 {
                0..=3 => Some(CString::new(CATEGORIES[i.below(4)]).expect("no NUL")),
                4 => Some(c"logAll".into()),
                5 => None,
                _ => i.string("logCalls"),
            })
            .collect();
        let pointers: Vec<Fmi2String> = names.iter().map(ptr).collect();
        let list = if n > 0 && i.u8() < 16 {
            std::ptr::null()
        } else {
            pointers.as_ptr()
        };
        // SAFETY: `c` is live; `list` is NULL or holds `n` entries, each NULL or a C string.
        let s = unsafe { fmi2SetDebugLogging(c, on, n, list) };
        (s, "fmi2SetDebugLogging")
    }

    fn set_values(&mut self, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let i = &mut self.input;
        let ty = [Kind::Real, Kind::Integer, Kind::Boolean][i.below(3)];
        let n = i.below(4);
        let vrs: Vec<u32> = (0..n).map(|_| i.vr_of(ty)).collect();
        let null = n > 0 && i.u8() < 12;
        let vr_ptr = if null && i.flag() {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        // SAFETY (the three calls): `c` is live; `vr_ptr` and the value pointer are NULL or
        // hold `n` elements.
        match ty {
            Kind::Real => {
                let values: Vec<f64> = vrs.iter().map(|&vr| i.real_for(vr)).collect();
                let v = if null {
                    std::ptr::null()
                } else {
                    values.as_ptr()
                };
                (unsafe { fmi2SetReal(c, vr_ptr, n, v) }, "fmi2SetReal")
            }
            Kind::Integer => {
                let values: Vec<i32> = vrs
                    .iter()
                    .map(|&vr| {
                        let v = i.integer();
                        // A valid but large mesh would make this execution slow, not wrong.
                        if self.mesh.contains(&vr) && (MAX_MESH..=10_000).contains(&v) {
                            MAX_MESH
                        } else {
                            v
                        }
                    })
                    .collect();
                let v = if null {
                    std::ptr::null()
                } else {
                    values.as_ptr()
                };
                (unsafe { fmi2SetInteger(c, vr_ptr, n, v) }, "fmi2SetInteger")
            }
            Kind::Boolean => {
                let values: Vec<i32> = (0..n)
                    .map(|_| {
                        if i.u8() < 200 {
                            i.u8() as i32 % 2
                        } else {
                            i.integer()
                        }
                    })
                    .collect();
                let v = if null {
                    std::ptr::null()
                } else {
                    values.as_ptr()
                };
                (unsafe { fmi2SetBoolean(c, vr_ptr, n, v) }, "fmi2SetBoolean")
            }
        }
    }

    fn get_values(&mut self, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let i = &mut self.input;
        let which = i.below(4);
        let n = i.below(6);
        let vrs: Vec<u32> = (0..n).map(|_| i.vr()).collect();
        let null = n > 0 && i.u8() < 12;
        let vr_ptr = if null && i.flag() {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let mut reals = vec![0.0; n];
        let mut ints = vec![0; n];
        let mut strings: Vec<Fmi2String> = vec![std::ptr::null(); n];
        let out = |p: *mut u8| if null { std::ptr::null_mut() } else { p };
        // SAFETY (all four): `c` is live; the pointers are NULL or hold `n` elements.
        unsafe {
            match which {
                0 => (
                    fmi2GetReal(c, vr_ptr, n, out(reals.as_mut_ptr().cast()).cast()),
                    "fmi2GetReal",
                ),
                1 => (
                    fmi2GetInteger(c, vr_ptr, n, out(ints.as_mut_ptr().cast()).cast()),
                    "fmi2GetInteger",
                ),
                2 => (
                    fmi2GetBoolean(c, vr_ptr, n, out(ints.as_mut_ptr().cast()).cast()),
                    "fmi2GetBoolean",
                ),
                _ => {
                    if i.flag() {
                        (
                            fmi2GetString(c, vr_ptr, n, out(strings.as_mut_ptr().cast()).cast()),
                            "fmi2GetString",
                        )
                    } else {
                        (
                            fmi2SetString(c, vr_ptr, n, out(strings.as_mut_ptr().cast()).cast()),
                            "fmi2SetString",
                        )
                    }
                }
            }
        }
    }

    fn do_step(&mut self, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let now = time_of(c).unwrap_or(0.0);
        let i = &mut self.input;
        let point = match i.u8() {
            0..=199 => now,
            200..=209 => now + 5e-10 + 1e-10 * now.abs(),
            210..=219 => now - 5e-10,
            220..=229 => now + 1e-6,
            _ => i.real(),
        };
        let mut h = match i.u8() {
            0..=159 => 0.01,
            160..=199 => f64::from(i.u8() as u32 + 1) * 0.001,
            200..=214 => 0.01 * (1.0 + f64::EPSILON * f64::from(i.u8() as i8)),
            _ => i.real(),
        };
        // Bound the work, not the arguments' variety: a step the model would take with more
        // than MAX_STEPS_PER_CALL internal steps is shortened to that many; one it refuses
        // (more than MAX_INTERNAL_STEPS) goes through, so the refusal's boundary is probed.
        if let Some(dt) = real_of(c, self.dt) {
            if dt > 0.0 && h.is_finite() && h > 0.0 {
                let steps = internal_steps(h, dt);
                if steps > MAX_STEPS_PER_CALL && steps <= MAX_INTERNAL_STEPS as f64 {
                    h = MAX_STEPS_PER_CALL * dt;
                }
            }
        }
        let no_set_prior = i.u8() as c_int % 2;
        // SAFETY: `c` is live; scalar arguments only.
        let s = unsafe { fmi2DoStep(c, point, h, no_set_prior) };
        assert_ne!(
            s,
            Fmi2Status::Discard,
            "fmi2DoStep never returns fmi2Discard"
        );
        (s, "fmi2DoStep")
    }

    /// A state handle from the input: one of ours, another instance's, a freed one, junk.
    fn handle(&mut self, k: usize) -> Fmi2FmuState {
        let choice = self.input.u8();
        let pick = self.input.u8() as usize;
        let own = &self.slots[k].as_ref().expect("live").states;
        match choice {
            0..=199 if !own.is_empty() => own[pick % own.len()],
            200..=219 => {
                let other = &self.slots[(k + 1 + pick % 2) % SLOTS];
                match other.as_ref().map(|s| &s.states) {
                    Some(states) if !states.is_empty() => states[pick % states.len()],
                    _ => std::ptr::null_mut(),
                }
            }
            220..=234 => {
                let stale = &self.slots[k].as_ref().expect("live").stale;
                stale.get(pick % stale.len().max(1)).copied().unwrap_or(8) as Fmi2FmuState
            }
            235..=244 => std::ptr::null_mut(),
            _ => (self.input.u64() as usize) as Fmi2FmuState,
        }
    }

    fn keep_state(&mut self, k: usize, before: Fmi2FmuState, after: Fmi2FmuState) {
        let slot = self.slots[k].as_mut().expect("live");
        if before.is_null() {
            assert!(!after.is_null(), "a new state handle is NULL");
            assert!(
                !slot.states.contains(&after),
                "a new state handle repeats a live one"
            );
            slot.states.push(after);
            slot.stale.retain(|&a| a != after as usize);
        } else {
            assert_eq!(before, after, "a state written into its own handle moved");
        }
    }

    fn get_state(&mut self, k: usize, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let into = if self.input.u8() < 170 {
            std::ptr::null_mut()
        } else {
            self.handle(k)
        };
        let mut handle = into;
        let target = if self.input.u8() < 8 {
            std::ptr::null_mut()
        } else {
            &mut handle as *mut Fmi2FmuState
        };
        // SAFETY: `c` is live; `target` is NULL or a writable handle.
        let s = unsafe { fmi2GetFMUstate(c, target) };
        if s == Fmi2Status::Ok {
            self.keep_state(k, into, handle);
        }
        (s, "fmi2GetFMUstate")
    }

    fn set_state(&mut self, k: usize, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let h = self.handle(k);
        // SAFETY: `c` is live; the FMU looks the handle up among its own, never reads it.
        let s = unsafe { fmi2SetFMUstate(c, h) };
        (s, "fmi2SetFMUstate")
    }

    fn free_state(&mut self, k: usize, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let h = self.handle(k);
        let mut handle = h;
        let target = if self.input.u8() < 8 {
            std::ptr::null_mut()
        } else {
            &mut handle as *mut Fmi2FmuState
        };
        // SAFETY: `c` is live; `target` is NULL or a handle the FMU looks up, never reads.
        let s = unsafe { fmi2FreeFMUstate(c, target) };
        let slot = self.slots[k].as_mut().expect("live");
        if s == Fmi2Status::Ok && !target.is_null() && !h.is_null() {
            assert!(handle.is_null(), "fmi2FreeFMUstate leaves the handle set");
            slot.states.retain(|&x| x != h);
            slot.stale.push(h as usize);
        }
        (s, "fmi2FreeFMUstate")
    }

    fn serialize(&mut self, k: usize, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let h = self.handle(k);
        let mut size = 0usize;
        let size_ptr = if self.input.u8() < 8 {
            std::ptr::null_mut()
        } else {
            &mut size as *mut usize
        };
        // SAFETY: `c` is live; `size_ptr` is NULL or writable.
        let s = unsafe { fmi2SerializedFMUstateSize(c, h, size_ptr) };
        if s != Fmi2Status::Ok {
            return (s, "fmi2SerializedFMUstateSize");
        }
        let room = match self.input.u8() {
            0..=199 => size,
            200..=219 => size.saturating_sub(1 + self.input.below(16)),
            220..=229 => 0,
            _ => size + self.input.below(64),
        };
        let mut buffer = vec![0u8; room];
        let out = if room == 0 && self.input.flag() {
            std::ptr::null_mut()
        } else {
            buffer.as_mut_ptr().cast::<Fmi2Byte>()
        };
        // SAFETY: `c` is live; `out` is NULL or holds `room` writable bytes.
        let s = unsafe { fmi2SerializeFMUstate(c, h, out, room) };
        if s == Fmi2Status::Ok {
            assert!(room >= size, "serialized into {room} bytes, needing {size}");
            buffer.truncate(size);
            if self.blobs.len() == BLOBS {
                self.blobs.remove(0);
            }
            self.blobs.push(buffer);
        }
        (s, "fmi2SerializeFMUstate")
    }

    /// A blob to deserialize: a kept one, intact or corrupted (truncated, a flipped bit,
    /// overwritten fields behind a rewritten checksum), or raw bytes.
    fn blob(&mut self) -> Vec<u8> {
        let i = &mut self.input;
        let mut b = if self.blobs.is_empty() || i.u8() >= 240 {
            let mut raw = b"FMUSTAT\0\x07\0\0\0".to_vec();
            raw.extend(i.bytes(64));
            raw
        } else {
            self.blobs[i.below(self.blobs.len())].clone()
        };
        if b.is_empty() {
            return b;
        }
        let entries = (b.len().saturating_sub(first_entry() + 8)) / 13;
        match i.u8() % 8 {
            0 => {}
            1 => b.truncate(i.below(b.len())),
            2 => {
                let at = i.below(b.len());
                b[at] ^= 1 << (i.u8() % 8);
            }
            3 => {
                let at = i.below(b.len());
                for (j, x) in i.bytes(8).into_iter().enumerate() {
                    if let Some(y) = b.get_mut(at + j) {
                        *y = x;
                    }
                }
                fix_checksum(&mut b);
            }
            4 | 5 => {
                // A field's value: an entry's 8 value bytes, or any 8 bytes of the model's.
                let at = if i.u8().is_multiple_of(2) && entries > 0 {
                    first_entry() + 13 * i.below(entries.min(255)) + 5
                } else {
                    i.below(b.len())
                };
                let value = if i.flag() {
                    i.real().to_bits()
                } else {
                    i64::from(i.integer()) as u64
                };
                for (j, x) in value.to_le_bytes().into_iter().enumerate() {
                    if let Some(y) = b.get_mut(at + j) {
                        *y = x;
                    }
                }
                fix_checksum(&mut b);
            }
            6 => {
                let at = i.below(b.len());
                let n = i.below(16);
                if i.flag() {
                    let end = (at + n).min(b.len());
                    b.drain(at..end);
                } else {
                    let extra = i.bytes(16);
                    b.splice(at..at, extra);
                }
                fix_checksum(&mut b);
            }
            _ => fix_checksum(&mut b),
        }
        b
    }

    fn deserialize(&mut self, k: usize, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let bytes = self.blob();
        let into = if self.input.u8() < 200 {
            std::ptr::null_mut()
        } else {
            self.handle(k)
        };
        let mut handle = into;
        let (data, target) = match self.input.u8() {
            0..=5 => (std::ptr::null(), &mut handle as *mut Fmi2FmuState),
            6..=11 => (bytes.as_ptr().cast::<Fmi2Byte>(), std::ptr::null_mut()),
            _ => (
                bytes.as_ptr().cast::<Fmi2Byte>(),
                &mut handle as *mut Fmi2FmuState,
            ),
        };
        let len = if data.is_null() { 8 } else { bytes.len() };
        // SAFETY: `c` is live; `data` is NULL or holds `len` bytes; `target` is NULL or a
        // writable handle.
        let s = unsafe { fmi2DeSerializeFMUstate(c, data, len, target) };
        if s == Fmi2Status::Ok {
            self.keep_state(k, into, handle);
        }
        (s, "fmi2DeSerializeFMUstate")
    }

    fn status_call(&mut self, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let i = &mut self.input;
        let kind = match i.u8() {
            0..=199 => i.below(5) as c_int - 1,
            _ => i.u32() as c_int,
        };
        let null = i.u8() < 24;
        let mut r = 0.0;
        let mut n: c_int = 0;
        let mut s: Fmi2String = std::ptr::null();
        let real = if null {
            std::ptr::null_mut()
        } else {
            &mut r as *mut f64
        };
        let int = if null {
            std::ptr::null_mut()
        } else {
            &mut n as *mut c_int
        };
        let string = if null {
            std::ptr::null_mut()
        } else {
            &mut s as *mut Fmi2String
        };
        // SAFETY (all five): `c` is live; the value pointers are NULL or writable.
        unsafe {
            match i.below(5) {
                0 => (fmi2GetStatus(c, kind, int), "fmi2GetStatus"),
                1 => (fmi2GetRealStatus(c, kind, real), "fmi2GetRealStatus"),
                2 => (fmi2GetIntegerStatus(c, kind, int), "fmi2GetIntegerStatus"),
                3 => (fmi2GetBooleanStatus(c, kind, int), "fmi2GetBooleanStatus"),
                _ => (fmi2GetStringStatus(c, kind, string), "fmi2GetStringStatus"),
            }
        }
    }

    fn unsupported(&mut self, c: Fmi2Component) -> (Fmi2Status, &'static str) {
        let vr = [1u32];
        let order = [1];
        let mut x = [0.0];
        let null = self.input.flag();
        let p = |q: *const u32| if null { std::ptr::null() } else { q };
        // SAFETY (all four): `c` is live; each array is NULL or holds the one element its count
        // says; the FMU refuses these calls without reading them.
        let s = unsafe {
            match self.input.below(4) {
                0 => fmi2GetDirectionalDerivative(
                    c,
                    p(vr.as_ptr()),
                    1,
                    p(vr.as_ptr()),
                    1,
                    x.as_ptr(),
                    x.as_mut_ptr(),
                ),
                1 => fmi2SetRealInputDerivatives(c, p(vr.as_ptr()), 1, order.as_ptr(), x.as_ptr()),
                2 => fmi2GetRealOutputDerivatives(
                    c,
                    p(vr.as_ptr()),
                    1,
                    order.as_ptr(),
                    x.as_mut_ptr(),
                ),
                _ => fmi2CancelStep(c),
            }
        };
        assert_eq!(s, Fmi2Status::Error, "an unsupported call");
        (s, "an unsupported call")
    }
}

// ---------------------------------------------------------------------------------------
// Seeds: hand-written call sequences that reach every part quickly

/// A few seed inputs: the normal life of an instance, FMU states and their bytes, errors and
/// recoveries. The committed corpus starts from these (`fuzz/corpus/fmi_calls/seed-*`).
pub fn seeds() -> Vec<(&'static str, Vec<u8>)> {
    // Opcode bytes: op = byte % 24, then the slot byte, then the op's arguments; a zero
    // argument byte is the usual choice.
    let op = |code: u8, slot: u8, args: &[u8]| {
        let mut v = vec![code, slot];
        v.extend_from_slice(args);
        v
    };
    let life = [
        op(0, 0, &[0, 0, 0, 0, 0, 0, 128, 1, 1]), // instantiate slot 0, logging on, observed
        op(1, 0, &[200]),                         // (free refused by the gate byte) -> setup
        op(3, 0, &[]),
        op(4, 0, &[]),
        op(11, 0, &[0, 0, 0]),
        op(11, 0, &[0, 0, 0]),
        op(10, 0, &[0, 5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 200]),
        op(5, 0, &[]),
    ]
    .concat();
    let states = [
        op(0, 1, &[0, 0, 0, 0, 0, 0, 128, 1, 1]),
        op(3, 1, &[]),
        op(4, 1, &[]),
        op(11, 1, &[0, 0, 0]),
        op(14, 1, &[0, 200]),
        op(11, 1, &[0, 0, 0]),
        op(17, 1, &[0, 0, 200, 0]),
        op(18, 1, &[0, 0, 0, 0, 200]),
        op(15, 1, &[0, 0]),
        op(11, 1, &[0, 0, 0]),
        op(16, 1, &[0, 1, 200]),
    ]
    .concat();
    let errors = [
        op(0, 2, &[0, 0, 0, 0, 0, 0, 128, 1, 1]),
        op(8, 2, &[0, 1, 0, 0, 0, 0, 0]), // a Real set with a NaN-ish value
        op(11, 2, &[0, 0, 0]),            // a step before initialization: refused
        op(8, 2, &[1, 1, 0, 2, 0, 2]),    // an Integer set: -1
        op(3, 2, &[]),
        op(4, 2, &[]),
        op(6, 2, &[]),
        op(23, 2, &[]),
    ]
    .concat();
    let corrupt = [
        op(0, 0, &[0, 0, 0, 0, 0, 0, 128, 1, 1]),
        op(3, 0, &[]),
        op(4, 0, &[]),
        op(14, 0, &[0, 200]),
        op(17, 0, &[0, 0, 200, 0]),
        op(18, 0, &[0, 0, 5, 0, 0, 1, 7, 0, 200]),
        op(18, 0, &[0, 0, 1, 100, 0, 200]),
        op(18, 0, &[0, 0, 7, 0, 200]),
        op(15, 0, &[0, 1]),
        op(11, 0, &[0, 0, 0]),
    ]
    .concat();
    vec![
        ("seed-life", life),
        ("seed-states", states),
        ("seed-errors", errors),
        ("seed-corrupt", corrupt),
    ]
}
