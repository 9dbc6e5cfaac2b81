//! Shared helpers of the model's integration tests: the paper's scenarios and the reference
//! histories of an independent implementation.
#![allow(dead_code)]
pub mod forces;
pub mod reference;
pub mod scenarios;
