//! The generic FMI 2.0 Co-Simulation shell: the bodies of the 34 C functions (`exports`)
//! over any instance that implements [`Fmu`], and an [`Fmu`] for a small model described by
//! the [`Model`] trait (the Reference-FMUs split: the model supplies its variable table and
//! get/set/initialize/step). Everything an FMU owes a master is in the shell, once: pointer
//! checks, `catch_unwind`, the allowed-state table ([`Function::allowed`]), the state
//! machine, FMU-state handles, and a logged message for every refusal.
//! [`crate::export_fmi2!`] turns the bodies into the exported symbols of one cdylib.
//!
//! A [`Model`] gets causality, type, range and finiteness checks on every set (all or
//! nothing) and communication-point checks; it provides no FMU states
//! (`canGetAndSetFMUstate="false"`): those functions answer fmi2Error saying so. An FMU that
//! needs more (GantryCrane: provisional models in initialization mode, FMU states) implements
//! [`Fmu`] itself.
//!
//! Pointer contract (FMI 2.0 §2.1): `c` is NULL or a value returned by fmi2Instantiate and not
//! yet freed; array arguments hold at least the number of elements their count says. NULL
//! pointers are refused with fmi2Error.

#![allow(clippy::missing_safety_doc)] // The contract is the FMI standard's, stated above.
#![allow(clippy::too_many_arguments)] // The signatures are the standard's.

use std::path::PathBuf;

use crate::states::{Function, Phase};
use crate::types::*;

mod exports;
mod fmu;

pub use exports::*;
pub use fmu::{
    call_on, component, Base, Component, Failure, Fmu, FmuStates, Outcome, NO_FMU_STATE,
};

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

fn error<T>(message: impl Into<String>) -> Outcome<T> {
    Err(Failure::error(message))
}

/// Tolerance on the communication point (masters' times differ in the last bits).
const TIME_TOL: f64 = 1e-9;

/// The instance of a small [`Model`].
pub struct Instance<M: Model> {
    pub base: Base,
    pub model: M,
    start_time: f64,
    stop_time: Option<f64>,
}

impl<M: Model> Fmu for Instance<M> {
    const MODEL_IDENTIFIER: &'static str = M::INFO.model_identifier;
    const GUID: &'static str = M::INFO.guid;
    type State = std::convert::Infallible;

    fn new(base: Base, _name: &str, _resources: Option<PathBuf>) -> Self {
        Self {
            base,
            model: M::new(),
            start_time: 0.0,
            stop_time: None,
        }
    }

    fn base(&mut self) -> &mut Base {
        &mut self.base
    }

    fn time(&self) -> f64 {
        self.start_time + self.model.time()
    }

    fn setup_experiment(&mut self, start_time: f64, stop: Option<f64>) -> Outcome {
        if !start_time.is_finite() {
            return error(format!("startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop {
            if stop.is_nan() || stop < start_time {
                return error(format!(
                    "stopTime = {stop} is not at or after startTime = {start_time}"
                ));
            }
        }
        self.start_time = start_time;
        self.stop_time = stop;
        Ok(Fmi2Status::Ok)
    }

    fn exit_initialization_mode(&mut self) -> Outcome {
        let mut trial = self.model.clone();
        trial.initialize().map_err(Failure::error)?;
        self.model = trial;
        Ok(Fmi2Status::Ok)
    }

    fn reset(&mut self) {
        self.model = M::new();
        self.start_time = 0.0;
        self.stop_time = None;
    }

    fn get(
        &mut self,
        vrs: &[Fmi2ValueReference],
        kind: Kind,
        mut write: impl FnMut(usize, Value),
    ) -> Outcome {
        for (k, &vr) in vrs.iter().enumerate() {
            let v = variable::<M>(vr)
                .ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))?;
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

    fn set(&mut self, vrs: &[Fmi2ValueReference], values: impl Iterator<Item = Value>) -> Outcome {
        let mut trial = self.model.clone();
        for (&vr, value) in vrs.iter().zip(values) {
            let v = variable::<M>(vr)
                .ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))?;
            if v.kind != value.kind() {
                return error(format!(
                    "value reference {vr} ({}) is a {} variable, not {}",
                    v.name,
                    v.kind.name(),
                    value.kind().name()
                ));
            }
            match (v.causality, self.base.phase) {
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
            trial.set(v, value).map_err(Failure::error)?;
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
}
