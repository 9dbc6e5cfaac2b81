//! Taking and restoring the complete state of an instance, for fmi2GetFMUstate and
//! fmi2SetFMUstate (the shared shell keeps the handles and the bytes).

use crate::model::Crane;

use super::{Failure, Instance, Outcome};
use crate::fmi::fmu_state::FmuState;
use crate::fmi::types::Fmi2Status;

impl Instance {
    /// The complete state of this instance.
    pub(super) fn capture(&self) -> FmuState {
        FmuState {
            phase: self.base.phase,
            params: self.params,
            inputs: self.inputs,
            experiment: self.experiment,
            crane: self.crane.as_ref().map(Crane::save_state),
        }
    }

    /// Restores `state`, all or nothing.
    pub(super) fn restore(&mut self, state: FmuState) -> Outcome {
        let crane = match &state.crane {
            Some(snapshot) => {
                // Reuse a model built with the state's parameters (restoring is all or nothing,
                // so a refused snapshot leaves it as it was); build one otherwise. A provisional
                // model is fresh (t = 0), so it may be restored too.
                let reusable =
                    |c: &Option<Crane>| c.as_ref().is_some_and(|c| *c.parameters() == state.params);
                let (from_running, from_provisional) = if reusable(&self.crane) {
                    (true, false)
                } else {
                    (false, reusable(&self.provisional))
                };
                let mut crane = if from_running {
                    self.crane.take().expect("checked")
                } else if from_provisional {
                    self.provisional.take().expect("checked")
                } else {
                    Crane::with_inputs(&state.params, state.inputs).map_err(|e| {
                        Failure::error(format!("the state's model cannot be built: {e}"))
                    })?
                };
                if let Err(e) = crane.restore_state(snapshot) {
                    if from_running {
                        self.crane = Some(crane);
                    } else if from_provisional {
                        self.provisional = Some(crane);
                    }
                    return Err(Failure::error(format!("the state cannot be restored: {e}")));
                }
                Some(crane)
            }
            None => None,
        };
        if self
            .provisional
            .as_ref()
            .is_some_and(|c| *c.parameters() != state.params)
        {
            self.provisional = None;
        }
        self.crane = crane;
        self.base.phase = state.phase;
        self.params = state.params;
        self.inputs = state.inputs;
        self.experiment = state.experiment;
        Ok(Fmi2Status::Ok)
    }
}
