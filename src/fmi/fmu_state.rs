//! FMU states: a complete copy of an instance's simulation state, and its versioned,
//! self-describing, checksummed byte format for fmi2SerializeFMUstate.
//!
//! Layout (little-endian): magic `GCFMUST\0`, format version (u32), guid (u32 length + UTF-8),
//! state (u8), start time (f64), stop time defined (u8) and value (f64), every parameter and
//! input as (value reference u32, type u8, 8 value bytes) behind a u32 count, the model
//! snapshot behind a presence byte and a u64 length (the model's own opaque bytes), and an
//! FNV-1a 64 checksum of everything before it.

use crate::model::{CraneInputs, CraneParameters, CraneState};
use fmi2::checksum::fnv1a;

use super::bindings::{binding, parameter_value, Binding, Value};
use super::states::Phase;
use fmi2::shell::Experiment;

use super::table::{variable, Causality, Kind, Var, GUID, VARIABLES};

/// First bytes of every serialized state.
pub const MAGIC: &[u8; 8] = b"GCFMUST\0";
/// Version of the byte format; bump it on any layout change.
pub const FORMAT_VERSION: u32 = 6;

/// A complete copy of an instance's simulation state.
#[derive(Clone, Debug, PartialEq)]
pub struct FmuState {
    pub phase: Phase,
    pub params: CraneParameters,
    pub inputs: CraneInputs,
    pub experiment: Experiment,
    /// The model's dynamic state once it exists (after fmi2ExitInitializationMode).
    pub crane: Option<CraneState>,
}

fn phase_code(p: Phase) -> u8 {
    p as u8
}

fn phase_from(code: u8) -> Option<Phase> {
    [
        Phase::Instantiated,
        Phase::InitializationMode,
        Phase::StepComplete,
        Phase::Terminated,
    ]
    .into_iter()
    .find(|p| *p as u8 == code)
}

impl FmuState {
    /// The serialized form.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = Vec::new();
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        b.extend_from_slice(&(GUID.len() as u32).to_le_bytes());
        b.extend_from_slice(GUID.as_bytes());
        b.push(phase_code(self.phase));
        b.extend_from_slice(&self.experiment.start.to_le_bytes());
        b.push(u8::from(self.experiment.stop.is_some()));
        b.extend_from_slice(&self.experiment.stop.unwrap_or(0.0).to_le_bytes());
        let values: Vec<(u32, Value)> = VARIABLES
            .iter()
            .filter_map(|v| match binding(Var::of(v)) {
                Binding::Parameter(_) => Some((v.vr, parameter_value(&self.params, v)?)),
                Binding::Input(f) => Some((v.vr, f(&mut self.inputs.clone()).value())),
                _ => None,
            })
            .collect();
        b.extend_from_slice(&(values.len() as u32).to_le_bytes());
        for (vr, value) in values {
            b.extend_from_slice(&vr.to_le_bytes());
            let (tag, bits) = match value {
                Value::Real(x) => (0u8, x.to_bits()),
                Value::Integer(n) => (1u8, n as i64 as u64),
                Value::Boolean(v) => (2u8, u64::from(v)),
            };
            b.push(tag);
            b.extend_from_slice(&bits.to_le_bytes());
        }
        match &self.crane {
            Some(s) => {
                let bytes = s.to_bytes();
                b.push(1);
                b.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
                b.extend_from_slice(&bytes);
            }
            None => b.push(0),
        }
        let sum = fnv1a(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        b
    }

    /// Reads a serialized state, checking every field; a truncated, corrupted or foreign blob
    /// is an error saying what is wrong.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        if bytes.len() < MAGIC.len() + 4 + 8 || &bytes[..MAGIC.len()] != MAGIC {
            return Err("not a serialized GantryCrane FMU state (wrong magic bytes)".into());
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let mut r = Reader {
            bytes: body,
            at: MAGIC.len(),
        };
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "serialized state has format version {version}; this build reads version {FORMAT_VERSION}"
            ));
        }
        if fnv1a(body).to_le_bytes() != sum {
            return Err("serialized state is corrupted or truncated (checksum mismatch)".into());
        }
        let guid_len = r.u32()? as usize;
        let guid = r.take(guid_len)?;
        if guid != GUID.as_bytes() {
            return Err(format!(
                "serialized state is from another build of the FMU (guid {}); this one is {GUID}",
                String::from_utf8_lossy(guid)
            ));
        }
        let phase = phase_from(r.u8()?).ok_or("serialized state has an unknown instance state")?;
        let start_time = r.f64()?;
        let stop_defined = r.u8()?;
        let stop = r.f64()?;
        let stop_time = match stop_defined {
            0 => None,
            1 => Some(stop),
            _ => return Err("serialized state has a bad stop-time flag".into()),
        };
        let mut params = CraneParameters::default();
        let mut inputs = CraneInputs::default();
        let count = r.u32()? as usize;
        let expected = VARIABLES
            .iter()
            .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
            .count();
        if count != expected {
            return Err(format!(
                "serialized state holds {count} values, expected {expected}"
            ));
        }
        let mut seen = Vec::with_capacity(count);
        for _ in 0..count {
            let vr = r.u32()?;
            let tag = r.u8()?;
            let bits = r.u64()?;
            let var = variable(vr)
                .ok_or_else(|| format!("serialized state names unknown value reference {vr}"))?;
            if seen.contains(&vr) {
                return Err(format!("serialized state holds {} twice", var.name));
            }
            seen.push(vr);
            let value = match (tag, var.kind) {
                (0, Kind::Real) => Value::Real(f64::from_bits(bits)),
                (1, Kind::Integer) => Value::Integer(
                    i32::try_from(bits as i64)
                        .map_err(|_| format!("{}: integer out of range", var.name))?,
                ),
                (2, Kind::Boolean) if bits <= 1 => Value::Boolean(bits == 1),
                _ => return Err(format!("serialized state: bad value of {}", var.name)),
            };
            match (binding(Var::of(var)), value) {
                (Binding::Parameter(slot), value) => slot(&mut params).store(var.name, value)?,
                (Binding::Input(slot), value) => slot(&mut inputs).store(var.name, value)?,
                _ => {
                    return Err(format!(
                        "serialized state: {} is not a parameter or input",
                        var.name
                    ))
                }
            }
        }
        let crane = match r.u8()? {
            0 => None,
            1 => {
                let len = usize::try_from(r.u64()?).map_err(|_| "model state too long")?;
                let model = r.take(len)?;
                Some(
                    CraneState::from_bytes(model)
                        .map_err(|e| format!("serialized model state: {e}"))?,
                )
            }
            _ => return Err("serialized state has a bad model-state flag".into()),
        };
        if r.at != body.len() {
            return Err("serialized state has trailing bytes".into());
        }
        if crane.is_some() != matches!(phase, Phase::StepComplete | Phase::Terminated) {
            return Err("serialized state: model state and instance state disagree".into());
        }
        Ok(FmuState {
            phase,
            params,
            inputs,
            experiment: Experiment::new(start_time, stop_time).map_err(|f| f.message)?,
            crane,
        })
    }
}

/// Bounds-checked reading of a byte string.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| "serialized state is truncated".to_string())?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> FmuState {
        let mut params = CraneParameters::default();
        params.payload.mass = 123.5;
        FmuState {
            phase: Phase::InitializationMode,
            params,
            inputs: CraneInputs {
                trolley_acceleration: 0.25,
                ..Default::default()
            },
            experiment: Experiment {
                start: 0.0,
                stop: Some(30.0),
            },
            crane: None,
        }
    }

    #[test]
    fn a_state_survives_the_round_trip() {
        let s = sample();
        assert_eq!(FmuState::from_bytes(&s.to_bytes()).unwrap(), s);
    }

    #[test]
    fn every_truncation_and_every_flipped_byte_is_refused() {
        let bytes = sample().to_bytes();
        for n in 0..bytes.len() {
            assert!(
                FmuState::from_bytes(&bytes[..n]).is_err(),
                "truncated to {n}"
            );
        }
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x40;
            assert!(FmuState::from_bytes(&b).is_err(), "byte {i} flipped");
        }
    }
}
