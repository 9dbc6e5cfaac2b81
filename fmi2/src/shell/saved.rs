//! FMU states: what an `fmi2FMUstate` holds ([`Saved`]: the FMI state, the experiment, the
//! model's snapshot) and its byte format for fmi2SerializeFMUstate, written once for every
//! [`super::Model`] (the model supplies its snapshot's bytes).
//!
//! Layout (little-endian): magic `FMUSTAT\0`, format version (u32), guid (u32 length + UTF-8),
//! FMI state (u8), start time (f64), stop time defined (u8) and value (f64), the model's bytes
//! behind a u64 length, and an FNV-1a 64 checksum of everything before it.

use super::Experiment;
use crate::checksum::fnv1a;
use crate::states::Phase;

/// First bytes of every serialized state.
pub const MAGIC: &[u8; 8] = b"FMUSTAT\0";
/// Version of the byte format; bump it on any layout change of this header (a model's
/// bytes carry their own checks).
pub const FORMAT_VERSION: u32 = 7;

/// A complete copy of an instance's state, the model's part as its snapshot `S`
/// ([`super::Model::save`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Saved<S> {
    pub phase: Phase,
    pub experiment: Experiment,
    pub model: S,
}

/// The FMI states a state can be saved in (fmi2GetFMUstate is refused in the error state).
const PHASES: [Phase; 4] = [
    Phase::Instantiated,
    Phase::InitializationMode,
    Phase::StepComplete,
    Phase::Terminated,
];

impl<S> Saved<S> {
    /// Whether the state was saved after fmi2ExitInitializationMode.
    pub fn initialized(&self) -> bool {
        matches!(self.phase, Phase::StepComplete | Phase::Terminated)
    }

    /// The same FMI state and experiment with the model's part `model`.
    pub fn with<T>(self, model: T) -> Saved<T> {
        Saved {
            phase: self.phase,
            experiment: self.experiment,
            model,
        }
    }

    /// The serialized form, for the build with `guid`, with the model's part as `model`.
    pub fn to_bytes(&self, guid: &str, model: &[u8]) -> Vec<u8> {
        let mut b = Vec::with_capacity(64 + guid.len() + model.len());
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        b.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        b.extend_from_slice(guid.as_bytes());
        b.push(self.phase as u8);
        b.extend_from_slice(&self.experiment.start.to_le_bytes());
        b.push(u8::from(self.experiment.stop.is_some()));
        b.extend_from_slice(&self.experiment.stop.unwrap_or(0.0).to_le_bytes());
        b.extend_from_slice(&(model.len() as u64).to_le_bytes());
        b.extend_from_slice(model);
        let sum = fnv1a(&b);
        b.extend_from_slice(&sum.to_le_bytes());
        b
    }
}

impl Saved<()> {
    /// Reads a serialized state of the build with `guid` of FMU `identifier`, checking every
    /// field of the header; a truncated, corrupted or foreign blob is an error saying what is
    /// wrong. Returns the header and the model's bytes, which are the model's to check.
    pub fn from_bytes<'a>(
        bytes: &'a [u8],
        guid: &str,
        identifier: &str,
    ) -> Result<(Self, &'a [u8]), String> {
        if bytes.len() < MAGIC.len() + 4 + 8 || &bytes[..MAGIC.len()] != MAGIC {
            return Err(format!(
                "not a serialized {identifier} FMU state (wrong magic bytes)"
            ));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let mut r = Reader::new(body, MAGIC.len());
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "serialized state has format version {version}; this build reads version \
                 {FORMAT_VERSION}"
            ));
        }
        if fnv1a(body).to_le_bytes() != sum {
            return Err("serialized state is corrupted or truncated (checksum mismatch)".into());
        }
        let guid_len = r.u32()? as usize;
        let saved_guid = r.take(guid_len)?;
        if saved_guid != guid.as_bytes() {
            return Err(format!(
                "serialized state is from another build of the FMU (guid {}); this one is {guid}",
                String::from_utf8_lossy(saved_guid)
            ));
        }
        let code = r.u8()?;
        let phase = PHASES
            .into_iter()
            .find(|p| *p as u8 == code)
            .ok_or("serialized state has an unknown instance state")?;
        let start = r.f64()?;
        let stop_defined = r.u8()?;
        let stop = r.f64()?;
        let stop = match stop_defined {
            0 => None,
            1 => Some(stop),
            _ => return Err("serialized state has a bad stop-time flag".into()),
        };
        let experiment = Experiment::new(start, stop).map_err(|f| f.message)?;
        let len = usize::try_from(r.u64()?).map_err(|_| "model state too long")?;
        let model = r.take(len)?;
        if !r.is_at_end() {
            return Err("serialized state has trailing bytes".into());
        }
        let header = Self {
            phase,
            experiment,
            model: (),
        };
        Ok((header, model))
    }
}

/// Bounds-checked reading of a byte string (also for models' own bytes).
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    /// Reads `bytes` from offset `at`.
    pub fn new(bytes: &'a [u8], at: usize) -> Self {
        Self { bytes, at }
    }

    /// Whether every byte has been read.
    pub fn is_at_end(&self) -> bool {
        self.at == self.bytes.len()
    }

    /// The next `n` bytes.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| "serialized state is truncated".to_string())?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }

    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }

    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }

    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }

    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GUID: &str = "{0123-test}";

    fn sample() -> Saved<Vec<u8>> {
        Saved {
            phase: Phase::StepComplete,
            experiment: Experiment {
                start: 2.5,
                stop: Some(30.0),
            },
            model: vec![1, 2, 3, 250],
        }
    }

    #[test]
    fn a_state_survives_the_round_trip() {
        let s = sample();
        let bytes = s.to_bytes(GUID, &s.model);
        let (header, model) = Saved::from_bytes(&bytes, GUID, "T").unwrap();
        assert_eq!(header.with(model.to_vec()), s);
        assert!(s.initialized());
    }

    #[test]
    fn every_truncation_every_flipped_byte_and_another_build_are_refused() {
        let s = sample();
        let bytes = s.to_bytes(GUID, &s.model);
        for n in 0..bytes.len() {
            assert!(
                Saved::from_bytes(&bytes[..n], GUID, "T").is_err(),
                "truncated to {n}"
            );
        }
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x40;
            assert!(
                Saved::from_bytes(&b, GUID, "T").is_err(),
                "byte {i} flipped"
            );
        }
        let other = Saved::from_bytes(&bytes, "{other}", "T").unwrap_err();
        assert!(other.contains("another build"), "{other}");
    }
}
