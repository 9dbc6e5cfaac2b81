//! The crane as the shared shell's [`Model`] (as the drive controller and the drive train
//! are): the parameters and inputs a master sets, the model built from them at
//! fmi2ExitInitializationMode, and, in initialization mode, a provisional model that getters
//! read so that calculated parameters and outputs are consistent. The shell
//! ([`fmi2::shell::Instance`]) checks every call, keeps the state machine and the FMU-state
//! handles and logs what [`Model::take_events`] returns; `saved` is the crane's part of an
//! FMU state.

use fmi2::shell::{Event, Info, Model};

use crate::model::parameters::{HoistMode, MotionMode};
use crate::model::{names, Crane, CraneInputs, CraneParameters, EventLevel};

mod saved;

use saved::CraneSaved;

use super::bindings::{binding, model_value, parameter_value, Binding, Value};
use super::table::{self, Var, Variable};
use super::types::{Fmi2Status, Fmi2ValueReference};

/// The crane behind one FMU instance.
pub struct GantryCrane {
    params: CraneParameters,
    inputs: CraneInputs,
    /// The running model, from fmi2ExitInitializationMode on.
    crane: Option<Crane>,
    /// A model built on demand in initialization mode so that getters see consistent values;
    /// reused by fmi2ExitInitializationMode when the parameters have not changed since.
    provisional: Option<Crane>,
    /// Why the model could not be built from these parameters, so that a master reading every
    /// variable in initialization mode does not rebuild a failing model for each one.
    build_failure: Option<(CraneParameters, bool, String)>,
    /// An ignored hoist.forceIn, trolley.forceIn, gantry.forceIn was reported (once per
    /// instance each).
    told_force_ignored: [bool; 3],
    /// What the instance itself has to tell the master (the model's events come after).
    events: Vec<Event>,
}

impl Model for GantryCrane {
    const INFO: Info = table::INFO;
    type Snapshot = CraneSaved;

    fn new() -> Self {
        Self {
            params: CraneParameters::default(),
            inputs: CraneInputs::default(),
            crane: None,
            provisional: None,
            build_failure: None,
            told_force_ignored: [false; 3],
            events: Vec::new(),
        }
    }

    fn variable(vr: Fmi2ValueReference) -> Option<&'static Variable> {
        table::variable(vr)
    }

    fn get(&mut self, v: &Variable) -> Result<Value, String> {
        Ok(match binding(Var::of(v)) {
            Binding::Parameter(_) => parameter_value(&self.params, v).expect("a parameter"),
            Binding::Input(f) => f(&mut self.inputs.clone()).value(),
            Binding::Calculated(_) | Binding::Output(_) | Binding::Station(_) => {
                model_value(self.model_for(v)?, v).expect("read from the model")
            }
        })
    }

    fn set(&mut self, v: &Variable, value: Value) -> Result<(), String> {
        match binding(Var::of(v)) {
            Binding::Parameter(slot) => slot(&mut self.params).store(v.name, value),
            Binding::Input(slot) => slot(&mut self.inputs).store(v.name, value),
            Binding::Calculated(_) | Binding::Output(_) | Binding::Station(_) => {
                Err(fmi2::shell::not_settable(v))
            }
        }
    }

    /// All or nothing on the parameters and inputs (the models are kept: a parameter change
    /// only drops the provisional one). A drive force set while its drive does not take one
    /// is kept, with an fmi2Warning.
    fn set_all(&mut self, values: &[(&'static Variable, Value)]) -> Result<Fmi2Status, String> {
        let (params, inputs) = (self.params, self.inputs);
        for &(v, value) in values {
            if let Err(e) = self.set(v, value) {
                (self.params, self.inputs) = (params, inputs);
                return Err(e);
            }
        }
        if self.params != params {
            self.provisional = None;
        }
        let mut status = Fmi2Status::Ok;
        for input in ForceInput::ALL {
            if input.force(&self.inputs) != input.force(&inputs) && !input.acts(&self.params) {
                status = Fmi2Status::Warning;
                self.tell_force_ignored(input);
            }
        }
        Ok(status)
    }

    /// Builds the model from the parameters (or takes the provisional one built from them);
    /// invalid parameters are an error naming the variable, and the instance stays in
    /// initialization mode so that the master can correct them.
    fn initialize(&mut self) -> Result<(), String> {
        let start = self.inputs.payload_attached;
        let mut crane = match self.provisional.take() {
            Some(c) if *c.parameters() == self.params && c.inputs().payload_attached == start => c,
            _ => Crane::with_inputs(&self.params, self.inputs)
                .map_err(|e| format!("the model cannot be built: {e}"))?,
        };
        crane.set_inputs(self.inputs).map_err(|e| e.to_string())?;
        self.crane = Some(crane);
        Ok(())
    }

    /// One communication step; the model's step is all or nothing itself.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let crane = self
            .crane
            .as_mut()
            .ok_or("no model is running before fmi2ExitInitializationMode")?;
        crane
            .set_inputs(self.inputs)
            .and_then(|()| crane.do_step_from(t, h))
            .map_err(|e| e.to_string())
    }

    fn time(&self) -> f64 {
        self.crane.as_ref().map_or(0.0, Crane::time)
    }

    /// The instance's warnings, then the model's notes (logEvents) and guard rails
    /// (warnings).
    fn take_events(&mut self) -> Vec<Event> {
        let mut events = std::mem::take(&mut self.events);
        if let Some(crane) = &mut self.crane {
            events.extend(crane.take_events().into_iter().map(|event| {
                let text = format!("t = {} s: {}", event.time, event.message);
                match event.level {
                    EventLevel::Info => Event::Note(text),
                    EventLevel::Warning => Event::Warning(text),
                }
            }));
        }
        events
    }

    fn save(&self) -> Result<CraneSaved, String> {
        Ok(self.saved())
    }

    fn restore(&mut self, snapshot: &CraneSaved) -> Result<(), String> {
        self.restore_saved(snapshot)
    }

    fn snapshot_bytes(snapshot: &CraneSaved) -> Vec<u8> {
        snapshot.to_bytes()
    }

    fn snapshot_from_bytes(bytes: &[u8], initialized: bool) -> Result<CraneSaved, String> {
        let saved = CraneSaved::from_bytes(bytes)?;
        if saved.crane.is_some() != initialized {
            return Err("serialized state: model state and instance state disagree".into());
        }
        Ok(saved)
    }
}

impl GantryCrane {
    /// Logs a drive force that its drive's mode ignores, once per instance and input, so that
    /// a master setting it every step is not flooded (the status says it every time).
    fn tell_force_ignored(&mut self, input: ForceInput) {
        let told = &mut self.told_force_ignored[input as usize];
        if *told {
            return;
        }
        *told = true;
        let (name, mode_name, mode, driving, drives) = match input {
            ForceInput::Hoist => (
                names::HOIST_FORCE_IN,
                names::HOIST_MODE,
                self.params.hoist.mode as i32,
                HoistMode::Force as i32,
                "the cable by the rope force",
            ),
            ForceInput::Trolley => (
                names::TROLLEY_FORCE_IN,
                names::TROLLEY_MODE,
                self.params.trolley.mode as i32,
                MotionMode::Force as i32,
                "the trolley by its drive force",
            ),
            ForceInput::Gantry => (
                names::GANTRY_FORCE_IN,
                names::GANTRY_MODE,
                self.params.gantry.mode as i32,
                MotionMode::Force as i32,
                "the gantry by its drive force",
            ),
        };
        let force = input.force(&self.inputs);
        self.events.push(Event::Warning(format!(
            "{name} = {force} is ignored while {mode_name} = {mode} (only mode {driving} drives \
             {drives})"
        )));
    }

    /// The model outputs are read from: the running model, or in initialization mode a
    /// provisional one built from the current parameters.
    fn model_for(&mut self, var: &Variable) -> Result<&Crane, String> {
        if self.crane.is_none() {
            self.build_provisional(var)?;
        }
        Ok(self
            .crane
            .as_ref()
            .or(self.provisional.as_ref())
            .expect("running or built above"))
    }

    /// Builds the provisional model if the parameters or what hangs at the start
    /// (`payload.attached`) changed since it was built; a failure is remembered.
    fn build_provisional(&mut self, var: &Variable) -> Result<(), String> {
        let start = self.inputs.payload_attached;
        let current =
            |c: &Crane| *c.parameters() == self.params && c.inputs().payload_attached == start;
        if self.provisional.as_ref().is_some_and(current) {
            return Ok(());
        }
        let why = |e: &str| {
            format!(
                "{} cannot be computed before fmi2ExitInitializationMode: the model cannot be \
                 built: {e}",
                var.name
            )
        };
        if let Some((params, attached, error)) = &self.build_failure {
            if *params == self.params && *attached == start {
                return Err(why(error));
            }
        }
        match Crane::for_inspection(&self.params, self.inputs) {
            Ok(crane) => {
                self.provisional = Some(crane);
                Ok(())
            }
            Err(e) => {
                let error = e.to_string();
                let failure = why(&error);
                self.build_failure = Some((self.params, start, error));
                Err(failure)
            }
        }
    }
}

/// The drive-force inputs that act in one mode only.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum ForceInput {
    Hoist = 0,
    Trolley = 1,
    Gantry = 2,
}

impl ForceInput {
    const ALL: [ForceInput; 3] = [ForceInput::Hoist, ForceInput::Trolley, ForceInput::Gantry];

    /// The input's value.
    fn force(self, inputs: &CraneInputs) -> f64 {
        match self {
            ForceInput::Hoist => inputs.hoist_force,
            ForceInput::Trolley => inputs.trolley_force,
            ForceInput::Gantry => inputs.gantry_force,
        }
    }

    /// Whether the drive's mode takes the force.
    fn acts(self, params: &CraneParameters) -> bool {
        match self {
            ForceInput::Hoist => params.hoist.mode == HoistMode::Force,
            ForceInput::Trolley => params.trolley.mode == MotionMode::Force,
            ForceInput::Gantry => params.gantry.mode == MotionMode::Force,
        }
    }
}

#[cfg(test)]
mod tests {
    use fmi2_master::model_checks;

    use super::GantryCrane;
    use crate::fmi::table::VARIABLES;

    #[test]
    fn every_variable_is_bound_at_its_start() {
        let started = model_checks::every_variable_is_bound_at_its_start::<GantryCrane>(&VARIABLES);
        assert_eq!(started, 97, "every parameter and input");
    }

    #[test]
    fn every_settable_variable_reads_back_what_was_set_and_only_it() {
        model_checks::every_settable_variable_reads_back_what_was_set::<GantryCrane>(&VARIABLES);
    }
}
