//! The crane's complete dynamic state ([`CraneState`]): everything a later step reads, so that
//! restoring a saved state and stepping reproduces the original run bit for bit. Its initial
//! value is in `initial_state`, its exact byte form in `state_bytes`.

use nalgebra::Vector3;

use super::energy::EnergyAccount;
use super::error::ModelError;
use super::outputs::{CraneInputs, CraneOutputs};
use super::parameters::CraneParameters;
use crate::drives::motion::{Drive, Kinematics};
use crate::dynamics::generalized_alpha::StructuralState;
use crate::loads::ground::LandedLoad;
use crate::loads::payload::Swing;

/// Drive kinematics and the contact element at the end of the last internal step: a new step
/// whose forcing differs from this starts with re-equilibrated accelerations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Forcing {
    /// Element of the top beam the trolley is in (`usize::MAX` before the first step).
    pub element: usize,
    pub trolley: Kinematics,
    pub gantry: Kinematics,
    pub hoist: Kinematics,
    /// The trolley's and the gantry's drive forces in force mode (0 otherwise): a new force
    /// is a jump.
    pub trolley_force: f64,
    pub gantry_force: f64,
    /// Whether the trolley and the gantry are in their end buffers: contact begins with the
    /// damper's force, a jump.
    pub buffers: [bool; 2],
    /// Whether a force-driven hoist's rope is in its limit buffers (as `buffers`).
    pub rope_buffer: bool,
    /// The wind's speed and direction where the load feels it (0 without drag): a change is
    /// a jump of the load's force.
    pub wind: [f64; 2],
    /// The load hangs on the hook: a release or a pick-up is a jump.
    pub attached: bool,
    /// The load rests on the ground, its slings slack: a landing or a lift-off changes the
    /// hanging mass, a jump.
    pub landed: bool,
}

impl Forcing {
    /// True when the forcing at the start of a step differs from the end of the previous one:
    /// an acceleration or speed jump, or another element (N' and N'' jump at a node).
    pub fn jumps_from(&self, previous: &Forcing) -> bool {
        self.setting_jumps_from(previous) || self.drives_jump_from(previous)
    }

    /// True when what jumped is at most the drives' accelerations and forces (an input's new
    /// sample): element, buffers, wind, hook, ground and speeds as before.
    pub fn only_drives_jump_from(&self, previous: &Forcing) -> bool {
        !self.setting_jumps_from(previous)
    }

    fn drives_jump_from(&self, previous: &Forcing) -> bool {
        self.trolley_force != previous.trolley_force
            || self.gantry_force != previous.gantry_force
            || self.trolley.acceleration != previous.trolley.acceleration
            || self.gantry.acceleration != previous.gantry.acceleration
            || self.hoist.acceleration != previous.hoist.acceleration
    }

    fn setting_jumps_from(&self, previous: &Forcing) -> bool {
        let speed_jump = |a: &Kinematics, b: &Kinematics| {
            (a.velocity - b.velocity).abs() > 1e-12 * (1.0 + a.velocity.abs())
        };
        self.element != previous.element
            || self.buffers != previous.buffers
            || self.rope_buffer != previous.rope_buffer
            || self.wind != previous.wind
            || self.attached != previous.attached
            || self.landed != previous.landed
            || speed_jump(&self.trolley, &previous.trolley)
            || speed_jump(&self.gantry, &previous.gantry)
            || speed_jump(&self.hoist, &previous.hoist)
    }
}

/// Alarm conditions of the last communication step, and whether each episode was reported.
///
/// An episode is a run of communication steps with the condition raised; its message is logged
/// once, at its start. A `*_reported` latch is set by the message and cleared at the end of the
/// first communication step without the condition, so the next episode is logged again.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Alarms {
    /// The cable tension was negative at some internal step of the last communication step.
    pub slack: bool,
    /// The trolley reached or stood at an end stop during the last communication step.
    pub end_stop: bool,
    /// Some internal step of the last communication step did not converge.
    pub not_converged: bool,
    /// The cable is at hoist.minLength with the hoist stopped (now).
    pub min_length: bool,
    /// The cable is at hoist.maxLength with the hoist stopped (now).
    pub max_length: bool,
    pub slack_reported: bool,
    pub not_converged_reported: bool,
    pub min_length_reported: bool,
    pub max_length_reported: bool,
    /// solver.dt above a tenth of the payload's swing period was reported.
    pub coarse_step_reported: bool,
    pub end_stop_reported: bool,
}

impl Alarms {
    /// Clears the per-step conditions before a communication step.
    pub fn begin_step(&mut self) {
        self.slack = false;
        self.end_stop = false;
        self.not_converged = false;
    }

    /// After a communication step: an alarm that did not hold ends its episode, so that it is
    /// reported again when it next holds. (The swing-resolution latch is handled with its
    /// condition, which is a function of the state now.)
    pub fn end_step(&mut self) {
        self.slack_reported &= self.slack;
        self.end_stop_reported &= self.end_stop;
        self.not_converged_reported &= self.not_converged;
        self.min_length_reported &= self.min_length;
        self.max_length_reported &= self.max_length;
    }
}

/// Running maxima since t = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Maxima {
    pub midspan_z: f64,
    pub swing: f64,
    pub tension: f64,
    pub stress: f64,
}

/// The complete dynamic state of a crane.
#[derive(Debug, PartialEq)]
pub struct CraneState {
    /// Fingerprint of the parameters the state belongs to.
    pub(super) fingerprint: u64,
    pub(super) time: f64,
    pub(super) inputs: CraneInputs,
    pub(super) structure: StructuralState,
    pub(super) swing: Swing,
    /// The load while it rests on the ground (docs/operating-events.md "Ground and set-down").
    pub(super) landed: Option<LandedLoad>,
    pub(super) trolley: Drive,
    pub(super) gantry: Drive,
    pub(super) hoist: Drive,
    /// Contact acceleration a_c and contact force f at `time`.
    pub(super) contact_acceleration: Vector3<f64>,
    pub(super) contact_force: Vector3<f64>,
    pub(super) forcing: Forcing,
    pub(super) maxima: Maxima,
    pub(super) alarms: Alarms,
    pub(super) energy: EnergyAccount,
    /// The next step starts by releasing the accelerations and restarting from them (before
    /// the first step: the drives' start from rest; after a jump's short sub-step, which
    /// resolved modes the following steps cannot follow).
    pub(super) restart_pending: bool,
    /// Derived from the rest; recomputed on restore.
    pub(super) outputs: CraneOutputs,
}

// By hand so that `clone_from` reuses every buffer: `Crane::do_step` backs the state up at each
// communication step, and that must not allocate.
impl Clone for CraneState {
    fn clone(&self) -> Self {
        Self {
            structure: self.structure.clone(),
            trolley: self.trolley.clone(),
            gantry: self.gantry.clone(),
            hoist: self.hoist.clone(),
            ..*self
        }
    }

    fn clone_from(&mut self, source: &Self) {
        let Self {
            fingerprint,
            time,
            inputs,
            structure,
            swing,
            landed,
            trolley,
            gantry,
            hoist,
            contact_acceleration,
            contact_force,
            forcing,
            maxima,
            alarms,
            energy,
            restart_pending,
            outputs,
        } = source;
        self.structure.clone_from(structure);
        self.trolley.clone_from(trolley);
        self.gantry.clone_from(gantry);
        self.hoist.clone_from(hoist);
        (self.fingerprint, self.time, self.inputs) = (*fingerprint, *time, *inputs);
        (self.swing, self.landed, self.forcing) = (*swing, *landed, *forcing);
        (self.contact_acceleration, self.contact_force) = (*contact_acceleration, *contact_force);
        (self.maxima, self.alarms, self.outputs) = (*maxima, *alarms, *outputs);
        (self.energy, self.restart_pending) = (*energy, *restart_pending);
    }
}

/// FNV-1a over the parameters' full debug form: equal parameters, equal fingerprint.
pub(crate) fn fingerprint(params: &CraneParameters) -> u64 {
    format!("{params:?}")
        .bytes()
        .fold(0xcbf2_9ce4_8422_2325, |h, b| {
            (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
        })
}

impl CraneState {
    /// Simulation time of the state \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Checks the state belongs to a crane with these parameters.
    pub(super) fn check_compatible(
        &self,
        params: &CraneParameters,
        n: usize,
    ) -> Result<(), ModelError> {
        if self.fingerprint != fingerprint(params) || self.structure.q.len() != n {
            return Err(ModelError::parameter(
                "FMU state",
                "a state of another parameter set",
                "a state saved by a crane with the same parameters",
            ));
        }
        Ok(())
    }
}
