//! The FMU-state operations of an instance: fmi2GetFMUstate, fmi2SetFMUstate,
//! fmi2FreeFMUstate, fmi2SerializeFMUstate and fmi2DeSerializeFMUstate.

use crate::model::Crane;

use super::{Failure, Instance, Outcome};
use crate::fmi::snapshot::FmuState;
use crate::fmi::types::Fmi2Status;

impl Instance {
    /// The complete state of this instance.
    fn capture(&self) -> FmuState {
        FmuState {
            phase: self.phase,
            params: self.params,
            inputs: self.inputs,
            start_time: self.start_time,
            stop_time: self.stop_time,
            crane: self.crane.as_ref().map(Crane::snapshot),
        }
    }

    /// Stores `state` in the slot `existing` (one of ours, or 0 for a new one); returns its
    /// address.
    fn keep_state(&mut self, existing: usize, state: FmuState) -> Outcome<usize> {
        if existing != 0 {
            let slot = self.states.get_mut(&existing).ok_or_else(|| {
                Failure::error("*FMUstate is neither NULL nor a state of this instance")
            })?;
            **slot = state;
            return Ok(existing);
        }
        let boxed = Box::new(state);
        let address = &*boxed as *const FmuState as usize;
        self.states.insert(address, boxed);
        Ok(address)
    }

    fn state(&self, address: usize) -> Outcome<&FmuState> {
        self.states
            .get(&address)
            .map(|b| &**b)
            .ok_or_else(|| Failure::error("the FMUstate is not a live state of this instance"))
    }

    /// fmi2GetFMUstate.
    pub fn get_state(&mut self, existing: usize) -> Outcome<usize> {
        let state = self.capture();
        self.keep_state(existing, state)
    }

    /// fmi2SetFMUstate: all or nothing.
    pub fn set_state(&mut self, address: usize) -> Outcome {
        let state = self.state(address)?.clone();
        self.restore(state)
    }

    fn restore(&mut self, state: FmuState) -> Outcome {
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
                    Crane::new(&state.params).map_err(|e| {
                        Failure::error(format!("the state's model cannot be built: {e}"))
                    })?
                };
                if let Err(e) = crane.restore(snapshot) {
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
        self.phase = state.phase;
        self.params = state.params;
        self.inputs = state.inputs;
        self.start_time = state.start_time;
        self.stop_time = state.stop_time;
        Ok(Fmi2Status::Ok)
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&mut self, address: usize) -> Outcome {
        self.states
            .remove(&address)
            .ok_or_else(|| Failure::error("the FMUstate is not a live state of this instance"))?;
        Ok(Fmi2Status::Ok)
    }

    /// fmi2SerializeFMUstate's bytes for a state.
    pub fn serialize(&self, address: usize) -> Outcome<Vec<u8>> {
        Ok(self.state(address)?.to_bytes())
    }

    /// fmi2DeSerializeFMUstate: validates the bytes and keeps the state like
    /// fmi2GetFMUstate.
    pub fn deserialize(&mut self, bytes: &[u8], existing: usize) -> Outcome<usize> {
        let state = FmuState::from_bytes(bytes).map_err(Failure::error)?;
        self.keep_state(existing, state)
    }

    /// Number of FMU states currently held.
    pub fn state_count(&self) -> usize {
        self.states.len()
    }
}
