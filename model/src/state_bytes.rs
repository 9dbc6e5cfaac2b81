//! The exact byte form of a [`CraneState`]: little endian, every float by its bits, so that a
//! restored state reproduces the run bit for bit; a truncated or malformed blob is an error.

use nalgebra::{Vector2, Vector3};

use super::energy::{EnergyAccount, EnergyRates, FrameForms};
use super::error::ModelError;
use super::outputs::{CraneInputs, CraneOutputs};
use super::state::{Alarms, CraneState, Forcing, Maxima};
use crate::drives::motion::{Drive, Kinematics, Segment};
use crate::dynamics::generalized_alpha::StructuralState;
use crate::loads::ground::LandedLoad;
use crate::loads::payload::Swing;

impl CraneState {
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
            i.hoist_force,
            i.trolley_force,
            i.gantry_force,
        ]);
        w.u64(u64::from(i.emergency_stop));
        w.f64s(&[i.wind_speed, i.wind_direction]);
        w.u64(u64::from(i.payload_attached));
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
        match self.landed {
            None => w.u64(0),
            Some(load) => {
                w.u64(1);
                w.f64s(load.position.as_slice());
                w.f64(load.velocity);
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
        w.f64s(&[f.trolley_force, f.gantry_force]);
        w.u64(u64::from(f.buffers[0]));
        w.u64(u64::from(f.buffers[1]));
        w.u64(u64::from(f.rope_buffer));
        w.f64s(&f.wind);
        w.u64(u64::from(f.attached));
        w.u64(u64::from(f.landed));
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
            self.restart_pending,
            a.max_length,
            a.max_length_reported,
        ] {
            w.u64(b as u64);
        }
        let e = &self.energy;
        let r = &e.rates;
        w.f64s(&[
            e.trolley_work,
            e.gantry_work,
            e.hoist_work,
            e.dissipated,
            r.trolley,
            r.gantry,
            r.hoist,
            r.dissipation,
            e.wind_work,
            e.released,
            e.forms.velocity_mass,
            e.forms.velocity_stiffness,
            e.forms.displacement_stiffness,
            e.potential_origin,
        ]);
        w.bytes
    }

    /// Reads bytes written by [`to_bytes`](Self::to_bytes); a truncated, overlong or malformed
    /// blob is an error. Outputs are recomputed when the state is restored.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, ModelError> {
        let mut r = Reader { bytes, at: 0 };
        let fingerprint = r.u64()?;
        let time = r.f64()?;
        let inputs = r.inputs()?;
        let structure = r.structural_state()?;
        let swing = r.swing()?;
        let landed = r.landed()?;
        let (trolley, gantry, hoist) = (r.drive()?, r.drive()?, r.drive()?);
        let contact_acceleration = Vector3::from_column_slice(&r.f64s(3)?);
        let contact_force = Vector3::from_column_slice(&r.f64s(3)?);
        let forcing = r.forcing()?;
        let maxima = r.maxima()?;
        let (alarms, restart_pending) = r.alarms()?;
        let energy = r.energy()?;
        if r.at != bytes.len() {
            return Err(r.malformed());
        }
        Ok(Self {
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
        self.bytes.reserve(8 * v.len());
        v.iter().for_each(|&x| self.f64(x));
    }
    fn segment(&mut self, s: &Segment) {
        self.f64s(&[s.start, s.position, s.velocity, s.acceleration]);
    }
    /// Profile (count, or u64::MAX in input mode, then segments), limits, current segments.
    fn drive(&mut self, d: &Drive) {
        let (profile, braked, lower, upper, segments) = d.parts();
        self.u64(profile.map_or(u64::MAX, |p| p.len() as u64));
        profile.into_iter().flatten().for_each(|s| self.segment(s));
        self.u64(u64::from(braked));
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
    /// `n` floats, bounds-checked once (a state is mostly four vectors of the frame's size).
    fn f64s(&mut self, n: usize) -> Result<Vec<f64>, ModelError> {
        let end = n
            .checked_mul(8)
            .and_then(|len| self.at.checked_add(len))
            .filter(|&end| end <= self.bytes.len())
            .ok_or_else(|| self.malformed())?;
        let floats = self.bytes[self.at..end]
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect();
        self.at = end;
        Ok(floats)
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
        let braked = match self.u64()? {
            0 => false,
            1 => true,
            _ => return Err(self.malformed()),
        };
        let limits = (self.f64()?, self.f64()?);
        let n = self.length(32)?;
        let segments = self.segments(n)?;
        Drive::from_parts(profile, braked, limits, segments).ok_or_else(|| self.malformed())
    }
}

/// The parts of a [`CraneState`], in the order [`CraneState::to_bytes`] writes them.
impl Reader<'_> {
    /// The inputs held over the step.
    fn inputs(&mut self) -> Result<CraneInputs, ModelError> {
        Ok(CraneInputs {
            trolley_acceleration: self.f64()?,
            gantry_acceleration: self.f64()?,
            hoist_acceleration: self.f64()?,
            hoist_force: self.f64()?,
            trolley_force: self.f64()?,
            gantry_force: self.f64()?,
            emergency_stop: match self.u64()? {
                0 => false,
                1 => true,
                _ => return Err(self.malformed()),
            },
            wind_speed: self.f64()?,
            wind_direction: self.f64()?,
            payload_attached: self.u64()? != 0,
        })
    }

    /// The frame's displacements, velocities, accelerations and pseudo-accelerations.
    fn structural_state(&mut self) -> Result<StructuralState, ModelError> {
        let n = self.length(4 * 8)?;
        Ok(StructuralState {
            q: self.f64s(n)?,
            q_d: self.f64s(n)?,
            q_dd: self.f64s(n)?,
            pseudo_acceleration: self.f64s(n)?,
        })
    }

    /// The payload's swing, nonlinear or linear.
    fn swing(&mut self) -> Result<Swing, ModelError> {
        Ok(match self.u64()? {
            0 => Swing::Nonlinear {
                e: Vector3::from_column_slice(&self.f64s(3)?),
                e_d: Vector3::from_column_slice(&self.f64s(3)?),
            },
            1 => Swing::Linear {
                theta: Vector2::from_column_slice(&self.f64s(2)?),
                theta_d: Vector2::from_column_slice(&self.f64s(2)?),
            },
            _ => return Err(self.malformed()),
        })
    }

    /// The load resting on the ground, if it does.
    fn landed(&mut self) -> Result<Option<LandedLoad>, ModelError> {
        Ok(match self.u64()? {
            0 => None,
            1 => {
                let v = self.f64s(4)?;
                Some(LandedLoad {
                    position: Vector3::new(v[0], v[1], v[2]),
                    velocity: v[3],
                })
            }
            _ => return Err(self.malformed()),
        })
    }

    /// The forcing at the state's time.
    fn forcing(&mut self) -> Result<Forcing, ModelError> {
        let element = self.u64()? as usize;
        let mut kin = || -> Result<Kinematics, ModelError> {
            let v = self.f64s(3)?;
            Ok(Kinematics {
                position: v[0],
                velocity: v[1],
                acceleration: v[2],
            })
        };
        Ok(Forcing {
            element,
            trolley: kin()?,
            gantry: kin()?,
            hoist: kin()?,
            trolley_force: self.f64()?,
            gantry_force: self.f64()?,
            buffers: [self.u64()? != 0, self.u64()? != 0],
            rope_buffer: self.u64()? != 0,
            wind: [self.f64()?, self.f64()?],
            attached: self.u64()? != 0,
            landed: self.u64()? != 0,
        })
    }

    /// The running maxima of the outputs.
    fn maxima(&mut self) -> Result<Maxima, ModelError> {
        let m = self.f64s(4)?;
        Ok(Maxima {
            midspan_z: m[0],
            swing: m[1],
            tension: m[2],
            stress: m[3],
        })
    }

    /// The alarms with the restart pending after a short sub-step (stored among them).
    fn alarms(&mut self) -> Result<(Alarms, bool), ModelError> {
        let mut flag = || -> Result<bool, ModelError> {
            match self.u64()? {
                0 => Ok(false),
                1 => Ok(true),
                _ => Err(ModelError::parameter("FMU state", "a bad flag", "0 or 1")),
            }
        };
        let mut alarms = Alarms {
            slack: flag()?,
            end_stop: flag()?,
            not_converged: flag()?,
            min_length: flag()?,
            slack_reported: flag()?,
            not_converged_reported: flag()?,
            min_length_reported: flag()?,
            coarse_step_reported: flag()?,
            end_stop_reported: flag()?,
            ..Alarms::default()
        };
        let restart_pending = flag()?;
        alarms.max_length = flag()?;
        alarms.max_length_reported = flag()?;
        Ok((alarms, restart_pending))
    }

    /// The energy account.
    fn energy(&mut self) -> Result<EnergyAccount, ModelError> {
        let e = self.f64s(14)?;
        Ok(EnergyAccount {
            trolley_work: e[0],
            gantry_work: e[1],
            hoist_work: e[2],
            dissipated: e[3],
            wind_work: e[8],
            released: e[9],
            rates: EnergyRates {
                trolley: e[4],
                gantry: e[5],
                hoist: e[6],
                dissipation: e[7],
            },
            forms: FrameForms {
                velocity_mass: e[10],
                velocity_stiffness: e[11],
                displacement_stiffness: e[12],
            },
            potential_origin: e[13],
        })
    }
}
