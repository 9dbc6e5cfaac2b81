//! The drives: the axes' motion (profiles, inputs, forces, stops), how a communication step is cut into internal steps, the end buffers.

pub mod buffer;
pub mod motion;
pub mod step_plan;
