//! The model's names, defaults and ranges, generated from the FMU's model description (the one
//! list of its variables, `fmu/modelDescription/modelDescription.xml`) by the workspace's
//! recipe (`fmi2-build`) into `$OUT_DIR`.

fn main() {
    fmi2_build::model_constants("fmu/modelDescription/modelDescription.xml");
}
