//! The GantryCrane FMU's compiled description: the guid, the model description and the default
//! experiment and capabilities built into the binary are those of these sources' file.

use std::path::Path;

const XML: &str = include_str!("../modelDescription/modelDescription.xml");

/// The file with the first `from` replaced by `to` (which must be there).
fn edit(from: &str, to: &str) -> String {
    assert!(XML.contains(from), "{from} is not in the file");
    XML.replacen(from, to, 1)
}

#[test]
fn the_compiled_guid_and_model_description_are_those_of_these_sources() {
    let fmu = fmi2_build::Fmu::at(Path::new(env!("CARGO_MANIFEST_DIR"))).unwrap();
    assert_eq!(gantry_crane::fmi::GUID, fmu.guid().unwrap());
    assert_eq!(
        gantry_crane::fmi::MODEL_DESCRIPTION,
        fmu.model_description().unwrap()
    );
    assert!(!gantry_crane::fmi::MODEL_DESCRIPTION.contains(fmi2_build::GUID_PLACEHOLDER));
    // Another text gives another guid.
    let edited = edit("Trolley mass", "Trolley's mass");
    let inputs = fmi2_build::guid::inputs_digest(&fmu.dir, &fmu.guid_inputs).unwrap();
    assert_ne!(
        fmi2_build::guid::guid(&edited, &fmu.version, &inputs),
        gantry_crane::fmi::GUID
    );
}

#[test]
fn the_default_experiment_and_capabilities_come_from_the_file() {
    let info = gantry_crane::fmi::INFO;
    assert_eq!(info.model_identifier, "GantryCrane");
    let e = info.default_experiment;
    assert!(XML.contains(&format!(
        "<DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"",
        e.start, e.stop, e.step
    )));
    assert!(info.fmu_states && XML.contains("canGetAndSetFMUstate=\"true\""));
}
