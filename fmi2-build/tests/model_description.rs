//! The build's checks of modelDescription.xml (fmi2-build, the recipe of every FMU of the
//! workspace), run on the real file and on broken copies of it: each inconsistency the build
//! must reject is rejected, with a message naming it.

/// The crane FMU's file, the fixture: real, and large enough to hold every kind of variable.
const XML: &str = include_str!("../../modelDescription/modelDescription.xml");

fn verdict(text: &str) -> Result<(), String> {
    fmi2_build::checked(text).map(|_| ())
}

/// The file with the first `from` replaced by `to` (which must be there).
fn edit(from: &str, to: &str) -> String {
    assert!(XML.contains(from), "{from} is not in the file");
    XML.replacen(from, to, 1)
}

fn rejected(text: &str) -> String {
    verdict(text).expect_err("the broken file was accepted")
}

#[test]
fn the_real_file_passes() {
    verdict(XML).unwrap();
}

#[test]
fn a_duplicate_value_reference_is_rejected() {
    let broken = edit("valueReference=\"2\"", "valueReference=\"1\"");
    assert!(rejected(&broken).contains("value reference 1 used by frame.L and frame.H"));
}

#[test]
fn a_duplicate_name_is_rejected() {
    let broken = edit("name=\"frame.H\"", "name=\"frame.L\"");
    assert!(rejected(&broken).contains("frame.L declared twice"));
}

#[test]
fn a_start_value_on_a_calculated_parameter_is_rejected() {
    let broken = edit("<Real unit=\"Hz\"/>", "<Real unit=\"Hz\" start=\"1\"/>");
    assert!(rejected(&broken).contains("frame.f1: a start value on a calculatedParameter"));
}

#[test]
fn an_output_missing_from_model_structure_is_rejected() {
    let index = XML
        .lines()
        .find(|l| l.contains("name=\"cable.tension\""))
        .and_then(|l| l.split("<!-- ").nth(1))
        .and_then(|l| l.split(' ').next())
        .unwrap();
    let unknown = format!("      <Unknown index=\"{index}\"/>\n");
    assert_eq!(
        XML.matches(&unknown).count(),
        2,
        "listed in Outputs and InitialUnknowns"
    );
    let broken = edit(&unknown, "");
    assert!(rejected(&broken).contains("cable.tension"));
    let last = XML.rfind(&unknown).unwrap();
    let broken = format!("{}{}", &XML[..last], &XML[last + unknown.len()..]);
    assert!(rejected(&broken).contains("InitialUnknowns"));
}

#[test]
fn a_parameter_without_start_an_unknown_unit_and_an_enumeration_are_rejected() {
    let broken = edit("<Real unit=\"m\" start=\"12\"/>", "<Real unit=\"m\"/>");
    assert!(rejected(&broken).contains("frame.L: a parameter needs a start value"));
    let broken = edit(
        "<Real unit=\"m\" start=\"12\"/>",
        "<Real unit=\"furlong\" start=\"12\"/>",
    );
    assert!(rejected(&broken).contains("unit furlong"));
    let broken = edit(
        "<Integer min=\"0\" max=\"4\" start=\"1\"/>",
        "<Enumeration declaredType=\"Mode\" start=\"1\"/>",
    );
    assert!(rejected(&broken).contains("Enumeration"));
    let broken = edit(
        "<Integer min=\"0\" max=\"4\" start=\"1\"/>",
        "<Integer min=\"0\" max=\"4\" start=\"5\"/>",
    );
    assert!(rejected(&broken).contains("start 5 > max 4"));
}

#[test]
fn a_missing_capability_flag_is_rejected() {
    let broken = edit(
        "canGetAndSetFMUstate=\"true\"",
        "canGetAndSetFMUstate=\"false\"",
    );
    assert!(rejected(&broken).contains("canGetAndSetFMUstate"));
}

#[test]
fn a_model_name_other_than_the_identifier_and_a_broken_default_experiment_are_rejected() {
    let broken = edit("modelName=\"GantryCrane\"", "modelName=\"Crane\"");
    assert!(rejected(&broken).contains("modelName must be \"GantryCrane\""));
    let broken = edit("stopTime=\"30\"", "stopTime=\"-1\"");
    assert!(rejected(&broken).contains("DefaultExperiment"));
    let broken = edit("stepSize=\"0.01\"", "stepSize=\"soon\"");
    assert!(rejected(&broken).contains("stepSize = soon"));
}
