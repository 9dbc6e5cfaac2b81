//! The moving contact: a point on the beam line and its shape functions, the contact point as the trolley crosses the elements, the contact load of trolley and payload.

pub mod contact;
pub mod coupling;
pub mod interpolation;
pub mod point;
