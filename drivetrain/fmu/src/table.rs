//! The variable table generated from `modelDescription/modelDescription.xml` by the
//! workspace's build recipe (`fmi2-build`): [`INFO`], [`VARIABLES`], [`variable`] and [`Var`].

pub use fmi2::table::{Causality, Kind, Variable};

include!(concat!(env!("OUT_DIR"), "/fmu_table.rs"));
