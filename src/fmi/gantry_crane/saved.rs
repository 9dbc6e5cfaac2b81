//! The crane's part of an FMU state, its `Model::Snapshot` ([`CraneSaved`]): every parameter
//! and input, and the model's dynamic state once it runs; taking and restoring it (a copy,
//! no bytes); its bytes for fmi2SerializeFMUstate, which the shell wraps in the FMU state's
//! header and checksum ([`fmi2::shell::saved`]).
//!
//! Layout (little-endian): every parameter and input as (value reference u32, type u8, 8
//! value bytes) behind a u32 count, then the model snapshot behind a presence byte and a u64
//! length (the model's own checked bytes, `CraneState::to_bytes`).

use fmi2::shell::saved::Reader;

use super::GantryCrane;
use crate::fmi::bindings::{binding, Binding, Value};
use crate::fmi::table::{variable, Causality, Kind, Var, VARIABLES};
use crate::model::{Crane, CraneInputs, CraneParameters, CraneState};

/// The crane's complete state.
#[derive(Clone, Debug, PartialEq)]
pub struct CraneSaved {
    pub params: CraneParameters,
    pub inputs: CraneInputs,
    /// The model's dynamic state once it exists (after fmi2ExitInitializationMode).
    pub crane: Option<CraneState>,
}

impl CraneSaved {
    /// The serialized form.
    pub fn to_bytes(&self) -> Vec<u8> {
        // The slots read one copy each (a slot is a mutable view).
        let (mut params, mut inputs) = (self.params, self.inputs);
        let values: Vec<(u32, Value)> = VARIABLES
            .iter()
            .filter_map(|v| match binding(Var::of(v)) {
                Binding::Parameter(slot) => Some((v.vr, slot(&mut params).value())),
                Binding::Input(slot) => Some((v.vr, slot(&mut inputs).value())),
                _ => None,
            })
            .collect();
        let model = self.crane.as_ref().map(CraneState::to_bytes);
        let mut b =
            Vec::with_capacity(4 + 13 * values.len() + 9 + model.as_ref().map_or(0, Vec::len));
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
        match model {
            Some(bytes) => {
                b.push(1);
                b.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
                b.extend_from_slice(&bytes);
            }
            None => b.push(0),
        }
        b
    }

    /// Reads the crane's bytes, checking every field; an error says what is wrong.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        let mut r = Reader::new(bytes, 0);
        let (params, inputs) = read_values(&mut r)?;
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
        if !r.is_at_end() {
            return Err("serialized state has trailing bytes".into());
        }
        Ok(Self {
            params,
            inputs,
            crane,
        })
    }
}

/// Every parameter and input, each once.
fn read_values(r: &mut Reader) -> Result<(CraneParameters, CraneInputs), String> {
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
    let mut seen = vec![false; VARIABLES.len()];
    for _ in 0..count {
        let vr = r.u32()?;
        let tag = r.u8()?;
        let bits = r.u64()?;
        let var = variable(vr)
            .ok_or_else(|| format!("serialized state names unknown value reference {vr}"))?;
        if std::mem::replace(&mut seen[var.index], true) {
            return Err(format!("serialized state holds {} twice", var.name));
        }
        let value = match (tag, var.kind) {
            (0, Kind::Real) => Value::Real(f64::from_bits(bits)),
            (1, Kind::Integer) => Value::Integer(
                i32::try_from(bits as i64)
                    .map_err(|_| format!("{}: integer out of range", var.name))?,
            ),
            (2, Kind::Boolean) if bits <= 1 => Value::Boolean(bits == 1),
            _ => return Err(format!("serialized state: bad value of {}", var.name)),
        };
        match binding(Var::of(var)) {
            Binding::Parameter(slot) => slot(&mut params).store(var.name, value)?,
            Binding::Input(slot) => slot(&mut inputs).store(var.name, value)?,
            _ => {
                return Err(format!(
                    "serialized state: {} is not a parameter or input",
                    var.name
                ))
            }
        }
    }
    Ok((params, inputs))
}

impl GantryCrane {
    /// The complete state of this instance's crane.
    pub(super) fn saved(&self) -> CraneSaved {
        CraneSaved {
            params: self.params,
            inputs: self.inputs,
            crane: self.crane.as_ref().map(Crane::save_state),
        }
    }

    /// Restores `saved`, all or nothing.
    pub(super) fn restore_saved(&mut self, saved: &CraneSaved) -> Result<(), String> {
        let crane = match &saved.crane {
            Some(snapshot) => Some(self.model_restored(&saved.params, saved.inputs, snapshot)?),
            None => None,
        };
        if self
            .provisional
            .as_ref()
            .is_some_and(|c| *c.parameters() != saved.params)
        {
            self.provisional = None;
        }
        self.crane = crane;
        self.params = saved.params;
        self.inputs = saved.inputs;
        Ok(())
    }

    /// A model at `snapshot`: the running or the provisional model if it was built with the
    /// state's parameters (a refused snapshot leaves it as it was; a provisional model is
    /// fresh, t = 0, so it may be restored too), a new one otherwise.
    fn model_restored(
        &mut self,
        params: &CraneParameters,
        inputs: CraneInputs,
        snapshot: &CraneState,
    ) -> Result<Crane, String> {
        let reusable = |c: &Option<Crane>| c.as_ref().is_some_and(|c| c.parameters() == params);
        let slot = if reusable(&self.crane) {
            Some(&mut self.crane)
        } else if reusable(&self.provisional) {
            Some(&mut self.provisional)
        } else {
            None
        };
        let Some(slot) = slot else {
            let mut crane = Crane::with_inputs(params, inputs)
                .map_err(|e| format!("its model cannot be built: {e}"))?;
            crane.restore_state(snapshot).map_err(|e| e.to_string())?;
            return Ok(crane);
        };
        let mut crane = slot.take().expect("checked reusable");
        match crane.restore_state(snapshot) {
            Ok(()) => Ok(crane),
            Err(e) => {
                *slot = Some(crane);
                Err(e.to_string())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> CraneSaved {
        let mut params = CraneParameters::default();
        params.payload.mass = 123.5;
        CraneSaved {
            params,
            inputs: CraneInputs {
                trolley_acceleration: 0.25,
                ..Default::default()
            },
            crane: None,
        }
    }

    #[test]
    fn a_state_survives_the_round_trip() {
        let s = sample();
        assert_eq!(CraneSaved::from_bytes(&s.to_bytes()).unwrap(), s);
    }

    #[test]
    fn every_truncation_and_every_misread_field_is_refused() {
        // The shell's checksum catches any flipped byte first; this is what a blob with a
        // rewritten checksum (or another model's bytes) meets.
        let bytes = sample().to_bytes();
        for n in 0..bytes.len() {
            assert!(
                CraneSaved::from_bytes(&bytes[..n]).is_err(),
                "truncated to {n}"
            );
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(CraneSaved::from_bytes(&longer).is_err(), "trailing byte");
        let mut bad_tag = bytes.clone();
        bad_tag[4 + 4] = 7;
        assert!(
            CraneSaved::from_bytes(&bad_tag).is_err(),
            "unknown type tag"
        );
        let mut unknown = bytes.clone();
        unknown[4..8].copy_from_slice(&u32::MAX.to_le_bytes());
        assert!(CraneSaved::from_bytes(&unknown).is_err(), "unknown vr");
    }
}
