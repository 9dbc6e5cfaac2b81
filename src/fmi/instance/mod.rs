//! One FMU instance in safe Rust: the simulation state behind an `fmi2Component`, and every
//! operation the C functions delegate to ([`Fmu`]). The shared shell ([`fmi2::shell`], exported
//! by [`super::api`]) has already checked the pointers and the allowed-state table, and keeps
//! the state machine and the FMU-state handles.

use std::path::PathBuf;

use fmi2::shell::{check_set, lookup, Base, Experiment, Fmu};

use crate::model::parameters::{HoistMode, MotionMode};
use crate::model::{names, Crane, CraneInputs, CraneParameters, EventLevel};

mod capture;

use super::bindings::{binding, model_value, parameter_value, Binding, Value};
use super::fmu_state::FmuState;
use super::logger::{Category, Logger};
use super::table::{variable, Kind, Var, Variable, INFO};
use super::types::{Fmi2Status, Fmi2ValueReference};

pub use fmi2::shell::{Failure, Outcome};

/// An FMU instance.
pub struct Instance {
    /// The logger and the state machine.
    pub base: Base,
    pub name: String,
    pub resources: Option<PathBuf>,
    params: CraneParameters,
    inputs: CraneInputs,
    experiment: Experiment,
    /// The running model, from fmi2ExitInitializationMode on.
    crane: Option<Crane>,
    /// A model built on demand in initialization mode so that getters see consistent values;
    /// reused by fmi2ExitInitializationMode when the parameters have not changed since.
    provisional: Option<Crane>,
    /// Why the model could not be built from these parameters, so that a master reading every
    /// variable in initialization mode does not rebuild a failing model for each one.
    build_failure: Option<(CraneParameters, bool, String)>,
    /// Whether the master was told that hoist.forceIn is ignored outside hoist.mode 2 (once).
    /// An ignored hoist.forceIn, trolley.forceIn, gantry.forceIn was reported (once per
    /// instance each).
    told_force_ignored: [bool; 3],
}

impl Fmu for Instance {
    const MODEL_IDENTIFIER: &'static str = INFO.model_identifier;
    const GUID: &'static str = INFO.guid;
    const FMU_STATES: bool = INFO.fmu_states;
    type State = FmuState;

    fn new(base: Base, name: &str, resources: Option<PathBuf>) -> Self {
        Self {
            base,
            name: name.to_string(),
            resources,
            params: CraneParameters::default(),
            inputs: CraneInputs::default(),
            experiment: Experiment::default(),
            crane: None,
            provisional: None,
            build_failure: None,
            told_force_ignored: [false; 3],
        }
    }

    fn base(&mut self) -> &mut Base {
        &mut self.base
    }

    /// The FMU's current time: start time plus the model's elapsed time.
    fn time(&self) -> f64 {
        self.experiment.start + self.crane.as_ref().map_or(0.0, Crane::time)
    }

    /// fmi2Reset: back to the freshly instantiated state, all flags and settings cleared.
    /// FMU states handed out stay valid (they belong to the master until it frees them).
    fn reset(&mut self) {
        self.params = CraneParameters::default();
        self.inputs = CraneInputs::default();
        self.experiment = Experiment::default();
        self.crane = None;
        self.provisional = None;
        self.build_failure = None;
        self.told_force_ignored = [false; 3];
    }

    /// fmi2SetupExperiment. The tolerance is not used: the model iterates to
    /// solver.tolerance.
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Outcome {
        self.experiment = Experiment::new(start, stop)?;
        Ok(Fmi2Status::Ok)
    }

    /// fmi2ExitInitializationMode: builds the model from the parameters; invalid parameters
    /// are an error naming the variable, and the instance stays in initialization mode so
    /// that the master can correct them.
    fn exit_initialization_mode(&mut self) -> Outcome {
        let start = self.inputs.payload_attached;
        let mut crane = match self.provisional.take() {
            Some(c) if *c.parameters() == self.params && c.inputs().payload_attached == start => c,
            _ => Crane::with_inputs(&self.params, self.inputs)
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
        ty: Kind,
        mut write: impl FnMut(usize, Value),
    ) -> Outcome {
        for (k, &vr) in vrs.iter().enumerate() {
            let var = lookup(variable(vr), vr, ty)?;
            write(k, self.value(var)?);
        }
        Ok(Fmi2Status::Ok)
    }

    /// fmi2Set*: all or nothing; a refused value leaves every variable as it was.
    fn set(&mut self, vrs: &[Fmi2ValueReference], values: impl Iterator<Item = Value>) -> Outcome {
        let mut params = self.params;
        let mut inputs = self.inputs;
        for (&vr, value) in vrs.iter().zip(values) {
            let var = lookup(variable(vr), vr, value.kind())?;
            check_set(var, value, self.base.phase)?;
            match binding(Var::of(var)) {
                Binding::Parameter(slot) => slot(&mut params)
                    .store(var.name, value)
                    .map_err(Failure::error)?,
                Binding::Input(slot) => slot(&mut inputs)
                    .store(var.name, value)
                    .map_err(Failure::error)?,
                Binding::Calculated(_) | Binding::Output(_) | Binding::Station(_) => {
                    unreachable!("check_set refuses {}", var.name)
                }
            }
        }
        if params != self.params {
            self.provisional = None;
        }
        let ignored = [
            inputs.hoist_force != self.inputs.hoist_force && params.hoist.mode != HoistMode::Force,
            inputs.trolley_force != self.inputs.trolley_force
                && params.trolley.mode != MotionMode::Force,
            inputs.gantry_force != self.inputs.gantry_force
                && params.gantry.mode != MotionMode::Force,
        ];
        self.params = params;
        self.inputs = inputs;
        let mut status = Fmi2Status::Ok;
        for input in [ForceInput::Hoist, ForceInput::Trolley, ForceInput::Gantry] {
            if ignored[input as usize] {
                status = self.force_ignored(input);
            }
        }
        Ok(status)
    }

    /// fmi2DoStep: one communication step, all or nothing. A failed step is an fmi2Error
    /// with the model's reason; the instance stays at its last good state, ready for a
    /// retry (say with a smaller step) or fmi2SetFMUstate.
    fn do_step(&mut self, point: f64, h: f64) -> Outcome {
        let now = self.time();
        self.experiment.check_step(now, point, h)?;
        let (inputs, start) = (self.inputs, self.experiment.start);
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
    /// A drive force set while its drive does not take one: kept, and an fmi2Warning (logged
    /// once per instance and input, so that a master setting it every step is not flooded).
    fn force_ignored(&mut self, input: ForceInput) -> Fmi2Status {
        let told = &mut self.told_force_ignored[input as usize];
        if !*told {
            *told = true;
            let (name, force, mode_name, mode, driving, drives) = match input {
                ForceInput::Hoist => (
                    names::HOIST_FORCE_IN,
                    self.inputs.hoist_force,
                    names::HOIST_MODE,
                    self.params.hoist.mode as i32,
                    HoistMode::Force as i32,
                    "the cable by the rope force",
                ),
                ForceInput::Trolley => (
                    names::TROLLEY_FORCE_IN,
                    self.inputs.trolley_force,
                    names::TROLLEY_MODE,
                    self.params.trolley.mode as i32,
                    MotionMode::Force as i32,
                    "the trolley by its drive force",
                ),
                ForceInput::Gantry => (
                    names::GANTRY_FORCE_IN,
                    self.inputs.gantry_force,
                    names::GANTRY_MODE,
                    self.params.gantry.mode as i32,
                    MotionMode::Force as i32,
                    "the gantry by its drive force",
                ),
            };
            self.base.logger.log(
                Fmi2Status::Warning,
                Category::StatusWarning,
                &format!(
                    "{name} = {force} is ignored while {mode_name} = {mode} (only mode \
                     {driving} drives {drives})"
                ),
            );
        }
        Fmi2Status::Warning
    }

    /// The model outputs are read from: the running model, or in initialization mode a
    /// provisional one built from the current parameters.
    fn model_for(&mut self, var: &Variable) -> Outcome<&Crane> {
        // `if let` would keep `self` borrowed below (a known limit of the borrow checker).
        #[allow(clippy::unnecessary_unwrap)]
        if self.crane.is_some() {
            return Ok(self.crane.as_ref().expect("checked"));
        }
        // The parameters and what hangs at the start (`payload.attached`) build it.
        let start = self.inputs.payload_attached;
        if self
            .provisional
            .as_ref()
            .is_none_or(|c| *c.parameters() != self.params || c.inputs().payload_attached != start)
        {
            let why = |e: &str| {
                Failure::error(format!(
                    "{} cannot be computed in {}, the model cannot be built: {e}",
                    var.name,
                    self.base.phase.name()
                ))
            };
            if let Some((params, attached, error)) = &self.build_failure {
                if *params == self.params && *attached == start {
                    return Err(why(error));
                }
            }
            let crane = match Crane::for_inspection(&self.params, self.inputs) {
                Ok(crane) => crane,
                Err(e) => {
                    let error = e.to_string();
                    let failure = why(&error);
                    self.build_failure = Some((self.params, start, error));
                    return Err(failure);
                }
            };
            self.provisional = Some(crane);
        }
        Ok(self.provisional.as_ref().expect("built above"))
    }

    /// The value of one variable.
    fn value(&mut self, var: &Variable) -> Outcome<Value> {
        Ok(match binding(Var::of(var)) {
            Binding::Parameter(_) => parameter_value(&self.params, var).expect("a parameter"),
            Binding::Input(f) => f(&mut self.inputs.clone()).value(),
            Binding::Calculated(_) | Binding::Output(_) | Binding::Station(_) => {
                model_value(self.model_for(var)?, var).expect("read from the model")
            }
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

/// The drive-force inputs that act in one mode only.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum ForceInput {
    Hoist = 0,
    Trolley = 1,
    Gantry = 2,
}
