//! One FMU instance in safe Rust: the simulation state behind an `fmi2Component`, and every
//! operation the C functions delegate to ([`Fmu`]). The shared shell ([`fmi2::shell`], exported
//! by [`super::api`]) has already checked the pointers and the allowed-state table, and keeps
//! the state machine and the FMU-state handles.

use std::path::PathBuf;

use fmi2::shell::{Base, Fmu};

use crate::model::{Crane, CraneInputs, CraneParameters, EventLevel};

mod fmu_states;

use super::bindings::{binding, parameter_value, value_type, Binding, Value};
use super::logger::{Category, Logger};
use super::snapshot::FmuState;
use super::states::Phase;
use super::table::{variable, VarType, Variable, GUID};
use super::types::{Fmi2Status, Fmi2ValueReference};

pub use fmi2::shell::{Failure, Outcome};

/// Relative and absolute tolerance on the communication point (masters' times differ in the
/// last bits: fmpy subtracts, libcosim rounds to nanoseconds, Ecos accumulates).
const TIME_REL_TOL: f64 = 1e-9;
const TIME_ABS_TOL: f64 = 1e-9;

/// An FMU instance.
pub struct Instance {
    /// The logger and the state machine.
    pub base: Base,
    pub name: String,
    pub resources: Option<PathBuf>,
    params: CraneParameters,
    inputs: CraneInputs,
    start_time: f64,
    stop_time: Option<f64>,
    /// The running model, from fmi2ExitInitializationMode on.
    crane: Option<Crane>,
    /// A model built on demand in initialization mode so that getters see consistent values;
    /// reused by fmi2ExitInitializationMode when the parameters have not changed since.
    provisional: Option<Crane>,
    /// Why the model could not be built from these parameters, so that a master reading every
    /// variable in initialization mode does not rebuild a failing model for each one.
    build_failure: Option<(CraneParameters, String)>,
}

impl Fmu for Instance {
    const MODEL_IDENTIFIER: &'static str = "GantryCrane";
    const GUID: &'static str = GUID;
    const FMU_STATES: bool = true;
    type State = FmuState;

    fn new(base: Base, name: &str, resources: Option<PathBuf>) -> Self {
        Self {
            base,
            name: name.to_string(),
            resources,
            params: CraneParameters::default(),
            inputs: CraneInputs::default(),
            start_time: 0.0,
            stop_time: None,
            crane: None,
            provisional: None,
            build_failure: None,
        }
    }

    fn base(&mut self) -> &mut Base {
        &mut self.base
    }

    /// The FMU's current time: start time plus the model's elapsed time.
    fn time(&self) -> f64 {
        self.start_time + self.crane.as_ref().map_or(0.0, Crane::time)
    }

    /// fmi2Reset: back to the freshly instantiated state, all flags and settings cleared.
    /// FMU states handed out stay valid (they belong to the master until it frees them).
    fn reset(&mut self) {
        self.params = CraneParameters::default();
        self.inputs = CraneInputs::default();
        self.start_time = 0.0;
        self.stop_time = None;
        self.crane = None;
        self.provisional = None;
        self.build_failure = None;
    }

    /// fmi2SetupExperiment. The tolerance is not used: the model iterates to
    /// solver.tolerance.
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Outcome {
        if !start.is_finite() {
            return Err(Failure::error(format!(
                "startTime = {start} is invalid: expected a finite time"
            )));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(Failure::error(format!(
                    "stopTime = {stop} is invalid: expected a finite time >= startTime = {start}"
                )));
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        Ok(Fmi2Status::Ok)
    }

    /// fmi2ExitInitializationMode: builds the model from the parameters; invalid parameters
    /// are an error naming the variable, and the instance stays in initialization mode so
    /// that the master can correct them.
    fn exit_initialization_mode(&mut self) -> Outcome {
        let mut crane = match self.provisional.take() {
            Some(c) if *c.parameters() == self.params => c,
            _ => Crane::new(&self.params)
                .map_err(|e| Failure::error(format!("the model cannot be built: {e}")))?,
        };
        crane
            .set_inputs(self.inputs)
            .map_err(|e| Failure::error(e.to_string()))?;
        forward_events(&self.base.logger, &mut crane);
        self.crane = Some(crane);
        Ok(Fmi2Status::Ok)
    }

    /// fmi2Get*: calls `write(k, value)` for the k-th value reference.
    fn get(
        &mut self,
        vrs: &[Fmi2ValueReference],
        ty: VarType,
        mut write: impl FnMut(usize, Value),
    ) -> Outcome {
        for (k, &vr) in vrs.iter().enumerate() {
            let var = Self::lookup(vr, ty)?;
            write(k, self.value(var)?);
        }
        Ok(Fmi2Status::Ok)
    }

    /// fmi2Set*: all or nothing; a refused value leaves every variable as it was.
    fn set(&mut self, vrs: &[Fmi2ValueReference], values: impl Iterator<Item = Value>) -> Outcome {
        let mut params = self.params;
        let mut inputs = self.inputs;
        for (&vr, value) in vrs.iter().zip(values) {
            let var = Self::lookup(vr, value_type(value))?;
            match binding(var.var) {
                Binding::Parameter(slot) => {
                    let phase = self.base.phase;
                    if !matches!(phase, Phase::Instantiated | Phase::InitializationMode) {
                        return Err(Failure::error(format!(
                            "{} is a fixed parameter: it can be set only before \
                             fmi2ExitInitializationMode (the instance is in {})",
                            var.name,
                            phase.name()
                        )));
                    }
                    slot(&mut params)
                        .store(var.name, value)
                        .map_err(Failure::error)?;
                }
                Binding::Input(f) => {
                    let Value::Real(x) = value else {
                        unreachable!("inputs are Real")
                    };
                    if !x.is_finite() {
                        return Err(Failure::error(format!(
                            "{} = {x} is invalid: expected a finite number",
                            var.name
                        )));
                    }
                    *f(&mut inputs) = x;
                }
                Binding::Calculated(_) | Binding::Output(_) => {
                    return Err(Failure::error(format!(
                        "{} cannot be set: its causality is {}",
                        var.name,
                        var.causality.name()
                    )))
                }
            }
        }
        if params != self.params {
            self.provisional = None;
        }
        self.params = params;
        self.inputs = inputs;
        Ok(Fmi2Status::Ok)
    }

    /// fmi2DoStep: one communication step, all or nothing. A failed step is an fmi2Error
    /// with the model's reason; the instance stays at its last good state, ready for a
    /// retry (say with a smaller step) or fmi2SetFMUstate.
    fn do_step(&mut self, point: f64, h: f64) -> Outcome {
        let now = self.time();
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::error(format!(
                "communicationStepSize = {h} is invalid: expected a finite step > 0 s"
            )));
        }
        let tolerance = TIME_ABS_TOL + TIME_REL_TOL * now.abs();
        let offset = (point - now).abs();
        if offset.is_nan() || offset > tolerance {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {point} s does not match the FMU's time {now} s \
                 (tolerance {tolerance:e} s)"
            )));
        }
        if let Some(stop) = self.stop_time {
            if point + h > stop + TIME_ABS_TOL + TIME_REL_TOL * stop.abs() {
                return Err(Failure::error(format!(
                    "a step of {h} s from t = {now} s would pass stopTime = {stop} s"
                )));
            }
        }
        let (inputs, start) = (self.inputs, self.start_time);
        let crane = self
            .crane
            .as_mut()
            .expect("a model exists in step complete");
        // The step runs from the master's point, not the FMU's own sum of step sizes: masters
        // that name the same times up to rounding then see the same cut points.
        let result = crane
            .set_inputs(inputs)
            .and_then(|()| crane.do_step_from(point - start, h));
        let mut crane = self.crane.take().expect("present");
        forward_events(&self.base.logger, &mut crane);
        self.crane = Some(crane);
        result.map_err(|e| {
            Failure::error(format!(
                "the step from t = {now} s by {h} s failed: {e}; the instance stays at t = {now} s"
            ))
        })?;
        Ok(Fmi2Status::Ok)
    }

    fn get_fmu_state(&self) -> Outcome<FmuState> {
        Ok(self.capture())
    }

    /// fmi2SetFMUstate: all or nothing.
    fn set_fmu_state(&mut self, state: &FmuState) -> Outcome {
        self.restore(state.clone())
    }

    fn serialize_fmu_state(state: &FmuState) -> Outcome<Vec<u8>> {
        Ok(state.to_bytes())
    }

    /// fmi2DeSerializeFMUstate: validates the bytes.
    fn deserialize_fmu_state(bytes: &[u8]) -> Outcome<FmuState> {
        FmuState::from_bytes(bytes).map_err(Failure::error)
    }
}

impl Instance {
    fn lookup(vr: u32, ty: VarType) -> Outcome<&'static Variable> {
        let var = variable(vr).ok_or_else(|| {
            Failure::error(format!("value reference {vr} does not exist in this FMU"))
        })?;
        if var.ty != ty {
            return Err(Failure::error(format!(
                "value reference {vr} is {} ({}), not a {}",
                var.name,
                var.ty.name(),
                ty.name()
            )));
        }
        Ok(var)
    }

    /// The model outputs are read from: the running model, or in initialization mode a
    /// provisional one built from the current parameters.
    fn model_for(&mut self, var: &Variable) -> Outcome<&Crane> {
        // `if let` would keep `self` borrowed below (a known limit of the borrow checker).
        #[allow(clippy::unnecessary_unwrap)]
        if self.crane.is_some() {
            return Ok(self.crane.as_ref().expect("checked"));
        }
        if self
            .provisional
            .as_ref()
            .is_none_or(|c| *c.parameters() != self.params)
        {
            let why = |e: &str| {
                Failure::error(format!(
                    "{} cannot be computed in {}, the model cannot be built: {e}",
                    var.name,
                    self.base.phase.name()
                ))
            };
            if let Some((params, error)) = &self.build_failure {
                if *params == self.params {
                    return Err(why(error));
                }
            }
            let mut crane = match Crane::new(&self.params) {
                Ok(crane) => crane,
                Err(e) => {
                    let error = e.to_string();
                    let failure = why(&error);
                    self.build_failure = Some((self.params, error));
                    return Err(failure);
                }
            };
            crane
                .set_inputs(self.inputs)
                .map_err(|e| Failure::error(e.to_string()))?;
            self.provisional = Some(crane);
        }
        Ok(self.provisional.as_ref().expect("built above"))
    }

    /// The value of one variable.
    fn value(&mut self, var: &Variable) -> Outcome<Value> {
        Ok(match binding(var.var) {
            Binding::Parameter(_) => parameter_value(&self.params, var).expect("a parameter"),
            Binding::Input(f) => Value::Real(*f(&mut self.inputs.clone())),
            Binding::Calculated(f) => f(self.model_for(var)?.calculated()),
            Binding::Output(f) => f(self.model_for(var)?.outputs()),
        })
    }

    /// The parameters in effect.
    pub fn parameters(&self) -> &CraneParameters {
        &self.params
    }
}

/// Passes the model's events to the logger: notes as logEvents, guard rails as warnings.
fn forward_events(logger: &Logger, crane: &mut Crane) {
    for event in crane.take_events() {
        let (status, category) = match event.level {
            EventLevel::Info => (Fmi2Status::Ok, Category::Events),
            EventLevel::Warning => (Fmi2Status::Warning, Category::StatusWarning),
        };
        logger.log(
            status,
            category,
            &format!("t = {} s: {}", event.time, event.message),
        );
    }
}
