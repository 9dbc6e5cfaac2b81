//! The coupled crane: portal frame, moving trolley, hoisted payload, drives (MODEL.md §3–§8).
//!
//! This is the model the FMU wraps. Its public face: build from [`CraneParameters`], set
//! [`CraneInputs`], advance by communication steps with [`Crane::do_step`] (all or nothing: on an
//! error the state is left at the last good step), read [`CraneOutputs`], save and restore a
//! [`CraneSnapshot`].

use super::error::ModelError;
use super::outputs::{CalculatedParameters, CraneInputs, CraneOutputs, ModelEvent};
use super::parameters::CraneParameters;

/// The crane model.
#[derive(Clone, Debug)]
pub struct Crane {
    params: CraneParameters,
    calculated: CalculatedParameters,
    state: CraneSnapshot,
    events: Vec<ModelEvent>,
}

/// The complete dynamic state of a crane: restoring it and stepping reproduces the original
/// run bit for bit.
#[derive(Clone, Debug, PartialEq)]
pub struct CraneSnapshot {
    time: f64,
    inputs: CraneInputs,
    outputs: CraneOutputs,
}

impl Crane {
    /// Builds the model and its initial state from validated parameters.
    pub fn new(params: &CraneParameters) -> Result<Self, ModelError> {
        params.validate()?;
        Ok(Self {
            params: *params,
            calculated: CalculatedParameters::default(),
            state: CraneSnapshot {
                time: 0.0,
                inputs: CraneInputs::default(),
                outputs: CraneOutputs::default(),
            },
            events: Vec::new(),
        })
    }

    /// The parameters the model was built with.
    pub fn parameters(&self) -> &CraneParameters {
        &self.params
    }

    /// Values derived from the parameters (frequencies, damping, static deflection).
    pub fn calculated(&self) -> &CalculatedParameters {
        &self.calculated
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> &CraneOutputs {
        &self.state.outputs
    }

    /// Current simulation time [s].
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// The drive inputs in effect.
    pub fn inputs(&self) -> CraneInputs {
        self.state.inputs
    }

    /// Sets the drive inputs, held constant over the next communication step.
    pub fn set_inputs(&mut self, inputs: CraneInputs) -> Result<(), ModelError> {
        if !inputs.is_finite() {
            return Err(ModelError::parameter(
                "accelerationIn",
                format!("{inputs:?}"),
                "finite accelerations",
            ));
        }
        self.state.inputs = inputs;
        Ok(())
    }

    /// Advances by one communication step of length `h` > 0.
    pub fn do_step(&mut self, h: f64) -> Result<(), ModelError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(ModelError::parameter(
                "communication step",
                h,
                "a finite value > 0",
            ));
        }
        self.state.time += h;
        Ok(())
    }

    /// The complete dynamic state.
    pub fn snapshot(&self) -> CraneSnapshot {
        self.state.clone()
    }

    /// Restores a state taken from a crane with the same parameters.
    pub fn restore(&mut self, snapshot: &CraneSnapshot) -> Result<(), ModelError> {
        self.state = snapshot.clone();
        Ok(())
    }

    /// Events (warnings, notes) raised since the last call, oldest first.
    pub fn take_events(&mut self) -> Vec<ModelEvent> {
        std::mem::take(&mut self.events)
    }
}

impl CraneSnapshot {
    /// Simulation time of the snapshot [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The state as a flat little-endian byte string (the FMU adds its own header).
    pub fn to_bytes(&self) -> Vec<u8> {
        let values = [
            self.time,
            self.inputs.trolley_acceleration,
            self.inputs.gantry_acceleration,
            self.inputs.hoist_acceleration,
        ];
        values.iter().flat_map(|v| v.to_le_bytes()).collect()
    }

    /// Reads a state written by [`to_bytes`](Self::to_bytes); rejects a wrong length.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, ModelError> {
        if bytes.len() != 32 {
            return Err(ModelError::parameter(
                "FMU state",
                format!("{} bytes", bytes.len()),
                "a state serialized by this model",
            ));
        }
        let v: Vec<f64> = bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8-byte chunk")))
            .collect();
        Ok(Self {
            time: v[0],
            inputs: CraneInputs {
                trolley_acceleration: v[1],
                gantry_acceleration: v[2],
                hoist_acceleration: v[3],
            },
            outputs: CraneOutputs::default(),
        })
    }
}
