//! build.rs's checks of modelDescription.xml, run on the real file and on broken copies of it:
//! each inconsistency the build must reject is rejected, with a message naming it.

#[allow(dead_code)]
#[path = "../build.rs"]
mod build_script;

const XML: &str = include_str!("../modelDescription/modelDescription.xml");

fn verdict(text: &str) -> Result<(), String> {
    build_script::parse(text).and_then(|p| build_script::check(&p))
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
        "<Integer min=\"0\" max=\"3\" start=\"1\"/>",
        "<Enumeration declaredType=\"Mode\" start=\"1\"/>",
    );
    assert!(rejected(&broken).contains("Enumeration"));
    let broken = edit(
        "<Integer min=\"0\" max=\"3\" start=\"1\"/>",
        "<Integer min=\"0\" max=\"3\" start=\"5\"/>",
    );
    assert!(rejected(&broken).contains("start 5 > max 3"));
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
fn the_guid_changes_with_the_content_the_version_and_the_code() {
    let code = build_script::build_inputs_digest();
    let a = build_script::guid(XML, "0.1.0", &code);
    assert_eq!(a, build_script::guid(XML, "0.1.0", &code));
    assert_ne!(a, build_script::guid(XML, "0.1.1", &code));
    let edited = edit("Trolley mass", "Trolley's mass");
    assert_ne!(a, build_script::guid(&edited, "0.1.0", &code));
    let mut other_code = code.clone();
    other_code[0] ^= 1;
    assert_ne!(a, build_script::guid(XML, "0.1.0", &other_code));
    assert_eq!(a.len(), 38);
    assert_eq!(
        gantry_crane::fmi::GUID,
        build_script::guid(XML, env!("CARGO_PKG_VERSION"), &code),
        "the compiled guid is the one of these sources"
    );
}
