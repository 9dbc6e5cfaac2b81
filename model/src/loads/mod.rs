//! What the crane carries and what acts on it: the swinging payload, the hook with the load's release and pick-up, the ground under the load, the wind.

pub(crate) mod ground;
pub mod payload;
pub mod wind;
