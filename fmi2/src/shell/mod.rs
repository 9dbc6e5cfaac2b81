//! A generic FMI 2.0 Co-Simulation instance for a small model, and the bodies of the 34 C
//! functions over it. The model supplies its variable table and get/set/initialize/step
//! ([`Model`]); everything an FMU owes a master is here, once: pointer checks,
//! `catch_unwind`, the allowed-state table ([`Function::allowed`]), causality, type, range
//! and finiteness checks on every set (all or nothing), communication-point checks, and a
//! logged message for every refusal. [`crate::export_fmi2!`] turns these into the exported
//! symbols of one cdylib.
//!
//! FMU states are not provided (`canGetAndSetFMUstate="false"`): those functions answer
//! fmi2Error saying so.
//!
//! Pointer contract (FMI 2.0 §2.1): `c` is NULL or a value returned by fmi2Instantiate and not
//! yet freed; array arguments hold at least the number of elements their count says. NULL
//! pointers are refused with fmi2Error.

#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's, stated above.
#![allow(clippy::too_many_arguments)] // The signatures are the standard's.

use std::ffi::{c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::logger::{Category, Logger};
use crate::states::{Function, Phase};
use crate::types::*;
use crate::uri::resource_path;

mod exports;

pub use exports::*;

/// The type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
}

impl Kind {
    /// The FMI type name.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
        }
    }
}

/// A variable's causality (the ones a small Co-Simulation model needs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

impl Causality {
    /// The FMI causality name.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// One row of a model's variable table; the model description is generated from it.
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    pub name: &'static str,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    /// Start value of parameters and inputs (Booleans as 0 / 1, Integers exactly).
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<&'static str>,
    pub description: &'static str,
}

/// A value of one variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    /// The value's type.
    pub fn kind(self) -> Kind {
        match self {
            Value::Real(_) => Kind::Real,
            Value::Integer(_) => Kind::Integer,
            Value::Boolean(_) => Kind::Boolean,
        }
    }

    /// The value as a number (Booleans as 0 / 1), for range checks and start values.
    pub fn number(self) -> f64 {
        match self {
            Value::Real(x) => x,
            Value::Integer(n) => f64::from(n),
            Value::Boolean(b) => f64::from(u8::from(b)),
        }
    }

    /// The value of a `kind` variable given as a number (the start values of the table).
    pub fn of(kind: Kind, x: f64) -> Value {
        match kind {
            Kind::Real => Value::Real(x),
            Kind::Integer => Value::Integer(x as i32),
            Kind::Boolean => Value::Boolean(x != 0.0),
        }
    }
}

/// A unit of the model description: its name and the `BaseUnit` exponents as XML
/// attributes (for example `kg="1" m="1" s="-2"`).
#[derive(Clone, Copy, Debug)]
pub struct Unit {
    pub name: &'static str,
    pub base: &'static str,
}

/// What the model description says about the model besides its variables.
#[derive(Clone, Copy, Debug)]
pub struct Info {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub guid: &'static str,
    pub generation_tool: &'static str,
    /// startTime, stopTime, stepSize.
    pub default_experiment: (f64, f64, f64),
}

/// A small Co-Simulation model: a variable table and plain Rust behaviour.
pub trait Model: Clone + 'static {
    const INFO: Info;
    const VARIABLES: &'static [Variable];
    const UNITS: &'static [Unit];

    /// The model with every variable at its start value.
    fn new() -> Self;
    /// The current value of `v` (its kind is `v.kind`); outputs must be valid in every
    /// state from initialization mode on.
    fn get(&self, v: &Variable) -> Value;
    /// Sets `v`; the shell has checked causality, state, type, finiteness and min/max.
    fn set(&mut self, v: &Variable, value: Value) -> Result<(), String>;
    /// fmi2ExitInitializationMode: checks the parameters together and starts at t = 0; an
    /// error names the variable and its allowed range.
    fn initialize(&mut self) -> Result<(), String>;
    /// Advances by `h` > 0 with the inputs held.
    fn do_step(&mut self, h: f64) -> Result<(), String>;
    /// Time since the experiment's start.
    fn time(&self) -> f64;
}

/// The variable with value reference `vr`.
pub fn variable<M: Model>(vr: Fmi2ValueReference) -> Option<&'static Variable> {
    M::VARIABLES.iter().find(|v| v.vr == vr)
}

/// A status and, for anything but fmi2OK, the reason.
pub type Outcome = Result<Fmi2Status, (Fmi2Status, String)>;

fn error<T>(message: impl Into<String>) -> Result<T, (Fmi2Status, String)> {
    Err((Fmi2Status::Error, message.into()))
}

fn discard<T>(message: impl Into<String>) -> Result<T, (Fmi2Status, String)> {
    Err((Fmi2Status::Discard, message.into()))
}

/// Tolerance on the communication point (masters' times differ in the last bits).
const TIME_TOL: f64 = 1e-9;

/// One instance. `repr(C)` puts `magic` first, so a pointer is checked by reading one word.
#[repr(C)]
pub struct Instance<M: Model> {
    magic: u64,
    pub logger: Logger,
    logging_on: bool,
    pub phase: Phase,
    pub model: M,
    start_time: f64,
    stop_time: Option<f64>,
}

/// The magic word of a live instance of `M` (different per model identifier, so that a
/// component of another FMU of this workspace is refused).
fn magic<M: Model>() -> u64 {
    M::INFO
        .model_identifier
        .bytes()
        .fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
        })
        | 1
}

impl<M: Model> Instance<M> {
    /// A freshly instantiated instance.
    pub fn new(logger: Logger, logging_on: bool) -> Self {
        Self {
            magic: magic::<M>(),
            logger,
            logging_on,
            phase: Phase::Instantiated,
            model: M::new(),
            start_time: 0.0,
            stop_time: None,
        }
    }

    /// The FMU's time.
    pub fn time(&self) -> f64 {
        self.start_time + self.model.time()
    }

    fn log_call(&self, text: impl FnOnce() -> String) {
        if self.logger.enabled(Category::Calls) {
            self.logger.log(Fmi2Status::Ok, Category::Calls, &text());
        }
    }

    /// Reads `vrs` of type `kind` into `out` (via `write`).
    pub fn get(
        &self,
        vrs: &[Fmi2ValueReference],
        kind: Kind,
        mut write: impl FnMut(usize, Value),
    ) -> Outcome {
        for (k, &vr) in vrs.iter().enumerate() {
            let v = variable::<M>(vr)
                .ok_or_else(|| (Fmi2Status::Error, format!("unknown value reference {vr}")))?;
            if v.kind != kind {
                return error(format!(
                    "value reference {vr} ({}) is a {} variable, not {}",
                    v.name,
                    v.kind.name(),
                    kind.name()
                ));
            }
            write(k, self.model.get(v));
        }
        Ok(Fmi2Status::Ok)
    }

    /// Sets `vrs` to `values`, all or nothing.
    pub fn set(&mut self, vrs: &[Fmi2ValueReference], values: &[Value]) -> Outcome {
        let mut trial = self.model.clone();
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = variable::<M>(vr)
                .ok_or_else(|| (Fmi2Status::Error, format!("unknown value reference {vr}")))?;
            if v.kind != value.kind() {
                return error(format!(
                    "value reference {vr} ({}) is a {} variable, not {}",
                    v.name,
                    v.kind.name(),
                    value.kind().name()
                ));
            }
            match (v.causality, self.phase) {
                (Causality::Parameter, Phase::Instantiated | Phase::InitializationMode) => {}
                (Causality::Parameter, phase) => {
                    return error(format!(
                        "{} is a fixed parameter: it can be set only before \
                         fmi2ExitInitializationMode (the instance is in {})",
                        v.name,
                        phase.name()
                    ))
                }
                (Causality::Input, _) => {}
                (c, _) => {
                    return error(format!(
                        "{} has causality {}: it cannot be set",
                        v.name,
                        c.name()
                    ))
                }
            }
            let x = value.number();
            if !x.is_finite() {
                return error(format!("{} = {x} is not a finite number", v.name));
            }
            let below = v.min.is_some_and(|m| x < m);
            let above = v.max.is_some_and(|m| x > m);
            if below || above {
                let bound = |b: Option<f64>| b.map_or("unbounded".to_string(), |b| b.to_string());
                return error(format!(
                    "{} = {x} is outside its range [{}, {}]",
                    v.name,
                    bound(v.min),
                    bound(v.max)
                ));
            }
            trial.set(v, value).map_err(|m| (Fmi2Status::Error, m))?;
        }
        self.model = trial;
        Ok(Fmi2Status::Ok)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        let now = self.time();
        if (t - now).abs().is_nan() || (t - now).abs() > TIME_TOL + TIME_TOL * now.abs() {
            return error(format!(
                "currentCommunicationPoint = {t} is not the FMU's time {now}"
            ));
        }
        if !(h.is_finite() && h > 0.0) {
            return error(format!(
                "communicationStepSize = {h} is not a finite positive number"
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + TIME_TOL + TIME_TOL * stop.abs() {
                return error(format!(
                    "a step to {} passes the stop time {stop} given to fmi2SetupExperiment",
                    t + h
                ));
            }
        }
        let before = self.model.clone();
        if let Err(message) = self.model.do_step(h) {
            self.model = before;
            return error(message);
        }
        Ok(Fmi2Status::Ok)
    }

    fn report(&self, function: Function, status: Fmi2Status, message: &str) {
        let category = if status >= Fmi2Status::Error {
            Category::StatusError
        } else {
            Category::StatusWarning
        };
        self.logger
            .log(status, category, &format!("{}: {message}", function.name()));
    }
}

/// The instance behind `c`, or `None` for NULL or a pointer that is not a live instance.
///
/// # Safety
/// `c` is NULL or points to readable memory (FMI: a component from fmi2Instantiate).
unsafe fn instance<'a, M: Model>(c: Fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() || (c as usize) % std::mem::align_of::<Instance<M>>() != 0 {
        return None;
    }
    // SAFETY: non-NULL and aligned, and by the caller's contract readable; `Instance` is
    // `repr(C)` with `magic: u64` first, so this reads only that word.
    let word = unsafe { c.cast::<u64>().read() };
    if word != magic::<M>() {
        return None;
    }
    // SAFETY: the magic says `c` came from fmi2Instantiate of this model (a leaked
    // `Box<Instance<M>>`) and is not freed; the master does not call into one instance from
    // two threads at once, so this is the only live reference.
    Some(unsafe { &mut *(c as *mut Instance<M>) })
}

/// Runs `body` on the instance if `function` is allowed in its state; refusals, errors and
/// panics are logged and mapped to a status here, in one place.
fn call<M: Model>(
    c: Fmi2Component,
    function: Function,
    body: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> Fmi2Status {
    // SAFETY: see `instance`; the FMI contract on `c`.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return Fmi2Status::Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        if !function.allowed(inst.phase) {
            return error(function.refusal(inst.phase));
        }
        body(&mut *inst)
    }));
    match result {
        Ok(Ok(status)) => status,
        Ok(Err((status, message))) => {
            inst.report(function, status, &message);
            status
        }
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            inst.phase = Phase::Error;
            inst.report(
                function,
                Fmi2Status::Error,
                &format!(
                    "internal error ({what}); the instance is in the error state: call \
                     fmi2Reset or fmi2FreeInstance"
                ),
            );
            Fmi2Status::Error
        }
    }
}

fn null<T>(name: &str) -> Result<T, (Fmi2Status, String)> {
    error(format!("argument {name} is NULL"))
}

/// `n` elements at `p`; `None` for NULL with `n` > 0.
///
/// # Safety
/// `p` is NULL or points to `n` initialised elements valid for `'a`.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and the caller guarantees `n` valid elements.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable elements at `p`; `None` for NULL with `n` > 0.
///
/// # Safety
/// `p` is NULL or points to `n` writable elements not otherwise accessed during `'a`.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and the caller guarantees `n` writable, unaliased elements.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A C string as Rust text (lossy), or `None` for NULL.
///
/// # Safety
/// `s` is NULL or NUL-terminated.
unsafe fn text(s: Fmi2String) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}
