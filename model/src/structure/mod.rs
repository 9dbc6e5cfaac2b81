//! The portal frame as finite elements: cross-sections, the 3D beam element, the frame's mesh, the assembled matrices, the structures the crane solves, the deformed shape for viewers.

pub mod assembly;
pub mod deformed_shape;
pub mod element;
pub mod frame;
pub mod section;
pub mod structures;
