//! The crane's complete dynamic state, and its exact byte form.
//!
//! Everything a later step reads is here, so restoring a snapshot and stepping reproduces the
//! original run bit for bit; the byte form stores every float by its bits.

use nalgebra::{Vector2, Vector3};

use super::crane::Structure;
use super::error::ModelError;
use super::motion::{Drive, Kinematics, Segment};
use super::newmark::StructuralState;
use super::outputs::{CraneInputs, CraneOutputs};
use super::parameters::CraneParameters;
use super::payload::{Cable, Payload, Swing};

/// Drive kinematics and the contact element at the end of the last internal step: a new step
/// whose forcing differs from this starts with re-equilibrated accelerations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Forcing {
    /// Element of the top beam the trolley is in (`usize::MAX` before the first step).
    pub element: usize,
    pub trolley: Kinematics,
    pub gantry: Kinematics,
    pub hoist: Kinematics,
}

impl Forcing {
    /// True when the forcing at the start of a step differs from the end of the previous one:
    /// an acceleration or speed jump, or another element (N' and N'' jump at a node).
    pub fn jumps_from(&self, previous: &Forcing) -> bool {
        let speed_jump = |a: &Kinematics, b: &Kinematics| {
            (a.velocity - b.velocity).abs() > 1e-12 * (1.0 + a.velocity.abs())
        };
        self.element != previous.element
            || self.trolley.acceleration != previous.trolley.acceleration
            || self.gantry.acceleration != previous.gantry.acceleration
            || self.hoist.acceleration != previous.hoist.acceleration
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
    pub slack_reported: bool,
    pub not_converged_reported: bool,
    pub min_length_reported: bool,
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
pub struct CraneSnapshot {
    /// Fingerprint of the parameters the state belongs to.
    pub(super) fingerprint: u64,
    pub(super) time: f64,
    pub(super) inputs: CraneInputs,
    pub(super) structure: StructuralState,
    pub(super) swing: Swing,
    pub(super) trolley: Drive,
    pub(super) gantry: Drive,
    pub(super) hoist: Drive,
    /// Contact acceleration a_c and contact force f at `time`.
    pub(super) contact_acceleration: Vector3<f64>,
    pub(super) contact_force: Vector3<f64>,
    pub(super) forcing: Forcing,
    pub(super) maxima: Maxima,
    pub(super) alarms: Alarms,
    /// Derived from the rest; recomputed on restore.
    pub(super) outputs: CraneOutputs,
}

// By hand so that `clone_from` reuses every buffer: `Crane::do_step` backs the state up at each
// communication step, and that must not allocate.
impl Clone for CraneSnapshot {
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
            trolley,
            gantry,
            hoist,
            contact_acceleration,
            contact_force,
            forcing,
            maxima,
            alarms,
            outputs,
        } = source;
        self.structure.clone_from(structure);
        self.trolley.clone_from(trolley);
        self.gantry.clone_from(gantry);
        self.hoist.clone_from(hoist);
        (self.fingerprint, self.time, self.inputs) = (*fingerprint, *time, *inputs);
        (self.swing, self.forcing) = (*swing, *forcing);
        (self.contact_acceleration, self.contact_force) = (*contact_acceleration, *contact_force);
        (self.maxima, self.alarms, self.outputs) = (*maxima, *alarms, *outputs);
    }
}

/// The force the structure carries at t = 0 (MODEL.md §6): the trolley and payload weight
/// f0 = (0, 0, -(m_T + m_P) g) for a payload hanging at rest; for an initial swing, the trolley's
/// weight plus the cable force that holds the payload at its initial angle and rate (so the
/// frame does not start with a sudden load it was never in equilibrium with).
fn initial_contact_force(params: &CraneParameters, swing: &Swing) -> Vector3<f64> {
    let p = &params.payload;
    let g = params.gravity;
    let hanging = p.initial_angle == [0.0; 2] && p.initial_rate == [0.0; 2];
    if hanging || p.mass == 0.0 {
        return Vector3::new(0.0, 0.0, -(params.trolley_mass + p.mass) * g);
    }
    let payload = Payload {
        mass: p.mass,
        model: p.model,
        gravity: Vector3::new(0.0, 0.0, -g),
    };
    let cable = Cable {
        length: params.hoist.length0,
        rate: 0.0,
        acceleration: 0.0,
    };
    payload.cable_force(swing, &cable, &Vector3::zeros())
        + Vector3::new(0.0, 0.0, -params.trolley_mass * g)
}

/// FNV-1a over the parameters' full debug form: equal parameters, equal fingerprint.
fn fingerprint(params: &CraneParameters) -> u64 {
    format!("{params:?}")
        .bytes()
        .fold(0xcbf2_9ce4_8422_2325, |h, b| {
            (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
        })
}

impl CraneSnapshot {
    /// The state at t = 0: static equilibrium under trolley and payload (MODEL.md §6), at rest.
    pub(super) fn initial(
        params: &CraneParameters,
        structure: &Structure,
    ) -> Result<Self, ModelError> {
        let n = structure.matrices.dim();
        let line_end = structure.line.length();
        let p = &params.payload;
        let swing = Swing::initial(p.model, p.initial_angle, p.initial_rate);
        let mut state = StructuralState::at_rest(n);
        if params.options.initial_equilibrium {
            let force = initial_contact_force(params, &swing);
            state.q = structure.static_deflection(params.trolley.start, &force)?;
        }
        let rest = Kinematics::default();
        Ok(Self {
            fingerprint: fingerprint(params),
            time: 0.0,
            inputs: CraneInputs::default(),
            structure: state,
            swing,
            trolley: Drive::from_profile(&params.trolley, 0.0, line_end),
            gantry: Drive::from_profile(&params.gantry, f64::NEG_INFINITY, f64::INFINITY),
            hoist: Drive::hoist(&params.hoist),
            contact_acceleration: Vector3::zeros(),
            contact_force: Vector3::zeros(),
            forcing: Forcing {
                element: usize::MAX,
                trolley: rest,
                gantry: rest,
                hoist: rest,
            },
            maxima: Maxima::default(),
            alarms: Alarms::default(),
            outputs: CraneOutputs::default(),
        })
    }

    /// Simulation time of the snapshot \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Checks the snapshot belongs to a crane with these parameters.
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

    /// The state as bytes (little endian, floats by their bits; the FMU adds its own header).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.u64(self.fingerprint);
        w.f64(self.time);
        let i = &self.inputs;
        w.f64s(&[
            i.trolley_acceleration,
            i.gantry_acceleration,
            i.hoist_acceleration,
        ]);
        w.u64(self.structure.q.len() as u64);
        let q = &self.structure;
        for v in [&q.q, &q.q_d, &q.q_dd, &q.pseudo_acceleration] {
            w.f64s(v);
        }
        match self.swing {
            Swing::Nonlinear { e, e_d } => {
                w.u64(0);
                w.f64s(e.as_slice());
                w.f64s(e_d.as_slice());
            }
            Swing::Linear { theta, theta_d } => {
                w.u64(1);
                w.f64s(theta.as_slice());
                w.f64s(theta_d.as_slice());
            }
        }
        for d in [&self.trolley, &self.gantry, &self.hoist] {
            w.drive(d);
        }
        w.f64s(self.contact_acceleration.as_slice());
        w.f64s(self.contact_force.as_slice());
        let f = &self.forcing;
        w.u64(f.element as u64);
        for k in [f.trolley, f.gantry, f.hoist] {
            w.f64s(&[k.position, k.velocity, k.acceleration]);
        }
        let m = &self.maxima;
        w.f64s(&[m.midspan_z, m.swing, m.tension, m.stress]);
        let a = &self.alarms;
        for b in [
            a.slack,
            a.end_stop,
            a.not_converged,
            a.min_length,
            a.slack_reported,
            a.not_converged_reported,
            a.min_length_reported,
            a.coarse_step_reported,
            a.end_stop_reported,
        ] {
            w.u64(b as u64);
        }
        w.bytes
    }

    /// Reads bytes written by [`to_bytes`](Self::to_bytes); a truncated, overlong or malformed
    /// blob is an error. Outputs are recomputed when the snapshot is restored.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, ModelError> {
        let mut r = Reader { bytes, at: 0 };
        let fingerprint = r.u64()?;
        let time = r.f64()?;
        let inputs = CraneInputs {
            trolley_acceleration: r.f64()?,
            gantry_acceleration: r.f64()?,
            hoist_acceleration: r.f64()?,
        };
        let n = r.length(4 * 8)?;
        let structure = StructuralState {
            q: r.f64s(n)?,
            q_d: r.f64s(n)?,
            q_dd: r.f64s(n)?,
            pseudo_acceleration: r.f64s(n)?,
        };
        let swing = match r.u64()? {
            0 => Swing::Nonlinear {
                e: Vector3::from_column_slice(&r.f64s(3)?),
                e_d: Vector3::from_column_slice(&r.f64s(3)?),
            },
            1 => Swing::Linear {
                theta: Vector2::from_column_slice(&r.f64s(2)?),
                theta_d: Vector2::from_column_slice(&r.f64s(2)?),
            },
            _ => return Err(r.malformed()),
        };
        let (trolley, gantry, hoist) = (r.drive()?, r.drive()?, r.drive()?);
        let contact_acceleration = Vector3::from_column_slice(&r.f64s(3)?);
        let contact_force = Vector3::from_column_slice(&r.f64s(3)?);
        let element = r.u64()? as usize;
        let mut kin = || -> Result<Kinematics, ModelError> {
            let v = r.f64s(3)?;
            Ok(Kinematics {
                position: v[0],
                velocity: v[1],
                acceleration: v[2],
            })
        };
        let forcing = Forcing {
            element,
            trolley: kin()?,
            gantry: kin()?,
            hoist: kin()?,
        };
        let m = r.f64s(4)?;
        let maxima = Maxima {
            midspan_z: m[0],
            swing: m[1],
            tension: m[2],
            stress: m[3],
        };
        let mut flag = || -> Result<bool, ModelError> {
            match r.u64()? {
                0 => Ok(false),
                1 => Ok(true),
                _ => Err(ModelError::parameter("FMU state", "a bad flag", "0 or 1")),
            }
        };
        let alarms = Alarms {
            slack: flag()?,
            end_stop: flag()?,
            not_converged: flag()?,
            min_length: flag()?,
            slack_reported: flag()?,
            not_converged_reported: flag()?,
            min_length_reported: flag()?,
            coarse_step_reported: flag()?,
            end_stop_reported: flag()?,
        };
        if r.at != bytes.len() {
            return Err(r.malformed());
        }
        Ok(Self {
            fingerprint,
            time,
            inputs,
            structure,
            swing,
            trolley,
            gantry,
            hoist,
            contact_acceleration,
            contact_force,
            forcing,
            maxima,
            alarms,
            outputs: CraneOutputs::default(),
        })
    }
}

#[derive(Default)]
struct Writer {
    bytes: Vec<u8>,
}

impl Writer {
    fn u64(&mut self, v: u64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    fn f64s(&mut self, v: &[f64]) {
        v.iter().for_each(|&x| self.f64(x));
    }
    fn segment(&mut self, s: &Segment) {
        self.f64s(&[s.start, s.position, s.velocity, s.acceleration]);
    }
    /// Profile (count, or u64::MAX in input mode, then segments), limits, current segments.
    fn drive(&mut self, d: &Drive) {
        let (profile, lower, upper, segments) = d.parts();
        self.u64(profile.map_or(u64::MAX, |p| p.len() as u64));
        profile.into_iter().flatten().for_each(|s| self.segment(s));
        self.f64s(&[lower, upper]);
        self.u64(segments.len() as u64);
        segments.iter().for_each(|s| self.segment(s));
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn malformed(&self) -> ModelError {
        ModelError::parameter(
            "FMU state",
            format!(
                "a malformed blob (at byte {} of {})",
                self.at,
                self.bytes.len()
            ),
            "a state serialized by this model",
        )
    }
    fn u64(&mut self) -> Result<u64, ModelError> {
        let chunk = self
            .bytes
            .get(self.at..self.at + 8)
            .ok_or_else(|| self.malformed())?;
        self.at += 8;
        Ok(u64::from_le_bytes(chunk.try_into().expect("8 bytes")))
    }
    fn f64(&mut self) -> Result<f64, ModelError> {
        self.u64().map(f64::from_bits)
    }
    fn f64s(&mut self, n: usize) -> Result<Vec<f64>, ModelError> {
        (0..n).map(|_| self.f64()).collect()
    }
    /// A count whose items of `item_bytes` each must fit in what is left.
    fn length(&mut self, item_bytes: usize) -> Result<usize, ModelError> {
        let n = self.u64()?;
        let left = (self.bytes.len() - self.at) as u64;
        if n.checked_mul(item_bytes as u64).is_none_or(|b| b > left) {
            return Err(self.malformed());
        }
        Ok(n as usize)
    }
    fn segment(&mut self) -> Result<Segment, ModelError> {
        let v = self.f64s(4)?;
        Ok(Segment {
            start: v[0],
            position: v[1],
            velocity: v[2],
            acceleration: v[3],
        })
    }
    fn segments(&mut self, n: usize) -> Result<Vec<Segment>, ModelError> {
        (0..n).map(|_| self.segment()).collect()
    }
    fn drive(&mut self) -> Result<Drive, ModelError> {
        let profile = match self.u64()? {
            u64::MAX => None,
            _ => {
                self.at -= 8;
                let n = self.length(32)?;
                Some(self.segments(n)?)
            }
        };
        let (lower, upper) = (self.f64()?, self.f64()?);
        let n = self.length(32)?;
        let segments = self.segments(n)?;
        Drive::from_parts(profile, lower, upper, segments).ok_or_else(|| self.malformed())
    }
}
