//! Reads `modelDescription/modelDescription.xml` (the one list of the FMU's variables), rejects
//! an inconsistent file, and generates the Rust variable table, the guid and the model
//! description with the guid filled in, into `$OUT_DIR`. The guid covers the model description,
//! the crate version and the code.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::Path;

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};

const SOURCE: &str = "modelDescription/modelDescription.xml";
const GUID_PLACEHOLDER: &str = "@GUID@";
/// What the binary is built from, besides the model description: their content is part of
/// the guid, so that every different build has its own (masters cache unpacked FMUs by guid,
/// and the model's opaque state bytes may change with any change of the code).
const BUILD_INPUTS: [&str; 5] = ["src", "fmi2/src", "build.rs", "Cargo.toml", "Cargo.lock"];

/// One `<ScalarVariable>` as read from the file.
#[derive(Debug, Default)]
struct ScalarVariable {
    index: usize,
    name: String,
    vr: u32,
    causality: String,
    variability: String,
    initial: Option<String>,
    description: String,
    ty: String,
    start: Option<String>,
    unit: Option<String>,
    display_unit: Option<String>,
    min: Option<String>,
    max: Option<String>,
}

fn main() {
    println!("cargo:rerun-if-changed={SOURCE}");
    println!("cargo:rerun-if-changed=build.rs");
    for path in BUILD_INPUTS {
        println!("cargo:rerun-if-changed={path}");
    }
    let text = std::fs::read_to_string(SOURCE).unwrap_or_else(|e| fail(&format!("{SOURCE}: {e}")));
    if let Err(message) = generate(&text) {
        fail(&message);
    }
}

fn fail(message: &str) -> ! {
    // A build script's panic message is what cargo shows: make it the whole story.
    panic!("\n\n{SOURCE} is inconsistent: {message}\n\n");
}

fn attributes(e: &BytesStart) -> Result<BTreeMap<String, String>, String> {
    let mut map = BTreeMap::new();
    for attr in e.attributes() {
        let attr = attr.map_err(|err| format!("bad attribute: {err}"))?;
        let key = String::from_utf8_lossy(attr.key.as_ref()).into_owned();
        let value = attr
            .normalized_value(XmlVersion::Explicit1_0)
            .map_err(|err| format!("bad attribute value of {key}: {err}"))?
            .into_owned();
        if map.insert(key.clone(), value).is_some() {
            return Err(format!("attribute {key} given twice"));
        }
    }
    Ok(map)
}

pub struct Parsed {
    root: BTreeMap<String, String>,
    cosim: BTreeMap<String, String>,
    units: BTreeMap<String, BTreeSet<String>>,
    categories: Vec<String>,
    variables: Vec<ScalarVariable>,
    outputs: Vec<usize>,
    initial_unknowns: Vec<usize>,
    default_experiment: BTreeMap<String, String>,
}

pub fn parse(text: &str) -> Result<Parsed, String> {
    let mut reader = Reader::from_str(text);
    let mut p = Parsed {
        root: BTreeMap::new(),
        cosim: BTreeMap::new(),
        units: BTreeMap::new(),
        categories: Vec::new(),
        variables: Vec::new(),
        outputs: Vec::new(),
        initial_unknowns: Vec::new(),
        default_experiment: BTreeMap::new(),
    };
    let mut stack: Vec<String> = Vec::new();
    let mut current_unit: Option<String> = None;
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("XML error at byte {}: {e}", reader.buffer_position()))?;
        let (e, empty) = match &event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                stack.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
        let attrs = attributes(e)?;
        let parent = stack.last().map(String::as_str).unwrap_or("");
        match (parent, name.as_str()) {
            ("", "fmiModelDescription") => p.root = attrs,
            ("fmiModelDescription", "CoSimulation") => p.cosim = attrs,
            ("fmiModelDescription", "ModelExchange") => {
                return Err("this FMU is Co-Simulation only".into())
            }
            ("fmiModelDescription", "DefaultExperiment") => p.default_experiment = attrs,
            ("UnitDefinitions", "Unit") => {
                let unit = attrs.get("name").cloned().ok_or("a Unit without name")?;
                if p.units.insert(unit.clone(), BTreeSet::new()).is_some() {
                    return Err(format!("unit {unit} defined twice"));
                }
                current_unit = Some(unit);
            }
            ("Unit", "DisplayUnit") => {
                let unit = current_unit.clone().ok_or("DisplayUnit outside a Unit")?;
                let display = attrs
                    .get("name")
                    .cloned()
                    .ok_or("a DisplayUnit without name")?;
                p.units
                    .get_mut(&unit)
                    .expect("unit inserted")
                    .insert(display);
            }
            ("LogCategories", "Category") => p.categories.push(
                attrs
                    .get("name")
                    .cloned()
                    .ok_or("a Category without name")?,
            ),
            ("ModelVariables", "ScalarVariable") => {
                let get = |k: &str| attrs.get(k).cloned();
                let vname = get("name").ok_or("a ScalarVariable without name")?;
                let vr = get("valueReference")
                    .ok_or(format!("{vname}: no valueReference"))?
                    .parse::<u32>()
                    .map_err(|e| format!("{vname}: valueReference: {e}"))?;
                p.variables.push(ScalarVariable {
                    index: p.variables.len() + 1,
                    name: vname,
                    vr,
                    causality: get("causality").unwrap_or_else(|| "local".into()),
                    variability: get("variability").unwrap_or_else(|| "continuous".into()),
                    initial: get("initial"),
                    description: get("description").unwrap_or_default(),
                    ..Default::default()
                });
            }
            (
                "ScalarVariable",
                ty @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration"),
            ) => {
                let v = p
                    .variables
                    .last_mut()
                    .ok_or("a type element outside a variable")?;
                if !v.ty.is_empty() {
                    return Err(format!("{}: more than one type element", v.name));
                }
                v.ty = ty.to_string();
                v.start = attrs.get("start").cloned();
                v.unit = attrs.get("unit").cloned();
                v.display_unit = attrs.get("displayUnit").cloned();
                v.min = attrs.get("min").cloned();
                v.max = attrs.get("max").cloned();
            }
            ("Outputs", "Unknown") | ("InitialUnknowns", "Unknown") => {
                let index = attrs
                    .get("index")
                    .ok_or("an Unknown without index")?
                    .parse::<usize>()
                    .map_err(|e| format!("Unknown index: {e}"))?;
                if name == "Unknown" && parent == "Outputs" {
                    p.outputs.push(index);
                } else {
                    p.initial_unknowns.push(index);
                }
            }
            _ => {}
        }
        if !empty {
            stack.push(name);
        }
    }
    Ok(p)
}

/// Checks everything the FMI 2.0 standard and this project's rules demand of the file.
pub fn check(p: &Parsed) -> Result<(), String> {
    let want =
        |map: &BTreeMap<String, String>, key: &str, value: &str, what: &str| match map.get(key) {
            Some(v) if v == value => Ok(()),
            other => Err(format!("{what} {key} must be \"{value}\", found {other:?}")),
        };
    want(&p.root, "fmiVersion", "2.0", "fmiModelDescription")?;
    want(&p.root, "modelName", "GantryCrane", "fmiModelDescription")?;
    want(&p.root, "guid", GUID_PLACEHOLDER, "fmiModelDescription")?;
    want(&p.cosim, "modelIdentifier", "GantryCrane", "CoSimulation")?;
    for flag in [
        "canHandleVariableCommunicationStepSize",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
    ] {
        want(&p.cosim, flag, "true", "CoSimulation")?;
    }
    want(
        &p.cosim,
        "canBeInstantiatedOnlyOncePerProcess",
        "false",
        "CoSimulation",
    )?;
    for (key, value) in [("startTime", "0"), ("stopTime", "30"), ("stepSize", "0.01")] {
        want(&p.default_experiment, key, value, "DefaultExperiment")?;
    }
    for c in [
        "logStatusWarning",
        "logStatusError",
        "logEvents",
        "logCalls",
        "logAll",
    ] {
        if !p.categories.iter().any(|x| x == c) {
            return Err(format!("log category {c} missing"));
        }
    }

    let mut names = BTreeSet::new();
    let mut vrs = BTreeMap::new();
    let mut idents = BTreeMap::new();
    for v in &p.variables {
        let n = &v.name;
        if !names.insert(n.clone()) {
            return Err(format!("variable {n} declared twice"));
        }
        if let Some(other) = vrs.insert(v.vr, n.clone()) {
            return Err(format!("value reference {} used by {other} and {n}", v.vr));
        }
        if let Some(other) = idents.insert(identifier(n), n.clone()) {
            return Err(format!("{other} and {n} map to the same Rust identifier"));
        }
        match v.ty.as_str() {
            "Real" | "Integer" | "Boolean" => {}
            "" => return Err(format!("{n}: no type element")),
            t => {
                return Err(format!(
                    "{n}: type {t} is not supported (libcosim and Ecos ignore Enumerations)"
                ))
            }
        }
        match (v.causality.as_str(), v.variability.as_str()) {
            ("parameter", "fixed") | ("calculatedParameter", "fixed") => {}
            ("input", "continuous") if v.ty == "Real" => {}
            ("output", "continuous") if v.ty == "Real" => {}
            ("output", "discrete") if v.ty != "Real" => {}
            (c, var) => return Err(format!("{n}: causality {c} with variability {var}")),
        }
        match v.causality.as_str() {
            "parameter" | "input" => {
                let start = v
                    .start
                    .as_ref()
                    .ok_or(format!("{n}: a {} needs a start value", v.causality))?;
                if !matches!(v.initial.as_deref(), None | Some("exact")) {
                    return Err(format!("{n}: initial must be exact"));
                }
                check_start(v, start)?;
            }
            _ => {
                if v.start.is_some() {
                    return Err(format!(
                        "{n}: a start value on a {} (its value is computed)",
                        v.causality
                    ));
                }
                if !matches!(v.initial.as_deref(), None | Some("calculated")) {
                    return Err(format!("{n}: initial must be calculated"));
                }
            }
        }
        if let Some(unit) = &v.unit {
            let displays = p
                .units
                .get(unit)
                .ok_or(format!("{n}: unit {unit} is not in UnitDefinitions"))?;
            if let Some(d) = &v.display_unit {
                if !displays.contains(d) {
                    return Err(format!(
                        "{n}: displayUnit {d} is not defined for unit {unit}"
                    ));
                }
            }
        } else if v.display_unit.is_some() {
            return Err(format!("{n}: a displayUnit without a unit"));
        }
    }

    let by_causality = |c: &str| -> Vec<usize> {
        p.variables
            .iter()
            .filter(|v| v.causality == c)
            .map(|v| v.index)
            .collect()
    };
    let outputs = by_causality("output");
    if p.outputs != outputs {
        let missing: Vec<_> = outputs
            .iter()
            .filter(|i| !p.outputs.contains(i))
            .map(|&i| p.variables[i - 1].name.clone())
            .collect();
        return Err(format!(
            "ModelStructure/Outputs must list every output once, in index order; missing: {missing:?}"
        ));
    }
    let mut initial = outputs;
    initial.extend(by_causality("calculatedParameter"));
    initial.sort_unstable();
    if p.initial_unknowns != initial {
        return Err(
            "ModelStructure/InitialUnknowns must list every output and calculatedParameter, \
             in index order"
                .into(),
        );
    }
    Ok(())
}

fn check_start(v: &ScalarVariable, start: &str) -> Result<(), String> {
    let n = &v.name;
    match v.ty.as_str() {
        "Real" => {
            let x: f64 = start
                .parse()
                .map_err(|e| format!("{n}: start {start}: {e}"))?;
            if !x.is_finite() {
                return Err(format!("{n}: start {start} is not finite"));
            }
            let bound = |b: &Option<String>| b.as_ref().map(|s| s.parse::<f64>());
            if let Some(Ok(min)) = bound(&v.min) {
                if x < min {
                    return Err(format!("{n}: start {start} < min {min}"));
                }
            }
            if let Some(Ok(max)) = bound(&v.max) {
                if x > max {
                    return Err(format!("{n}: start {start} > max {max}"));
                }
            }
        }
        "Integer" => {
            let x: i32 = start
                .parse()
                .map_err(|e| format!("{n}: start {start}: {e}"))?;
            let bound = |b: &Option<String>| b.as_ref().map(|s| s.parse::<i32>());
            if let Some(min) = bound(&v.min) {
                let min = min.map_err(|e| format!("{n}: min: {e}"))?;
                if x < min {
                    return Err(format!("{n}: start {start} < min {min}"));
                }
            }
            if let Some(max) = bound(&v.max) {
                let max = max.map_err(|e| format!("{n}: max: {e}"))?;
                if x > max {
                    return Err(format!("{n}: start {start} > max {max}"));
                }
            }
        }
        _ => {
            if start != "true" && start != "false" {
                return Err(format!(
                    "{n}: Boolean start must be true or false, not {start}"
                ));
            }
        }
    }
    Ok(())
}

/// `topBeam.Ivertical` → `TopBeamIvertical`: the generated enum variant of a variable.
fn identifier(name: &str) -> String {
    name.split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|s| !s.is_empty())
        .map(|s| {
            let mut c = s.chars();
            let first = c.next().expect("non-empty").to_ascii_uppercase();
            std::iter::once(first).chain(c).collect::<String>()
        })
        .collect()
}

/// 64-bit FNV-1a from a given offset basis.
fn fnv1a(basis: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(basis, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The paths and contents of every file of [`BUILD_INPUTS`] (directories walked), in path
/// order: what the guid covers besides the model description and the version.
pub fn build_inputs_digest() -> Vec<u8> {
    fn walk(path: &Path, files: &mut Vec<std::path::PathBuf>) {
        if path.is_dir() {
            let mut entries: Vec<_> = std::fs::read_dir(path)
                .unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())))
                .map(|e| e.expect("directory entry").path())
                .collect();
            entries.sort();
            for entry in entries {
                walk(&entry, files);
            }
        } else if path.is_file() {
            files.push(path.to_path_buf());
        }
    }
    let mut files = Vec::new();
    for input in BUILD_INPUTS {
        walk(Path::new(input), &mut files);
    }
    let mut digest = Vec::new();
    for file in files {
        let content =
            std::fs::read(&file).unwrap_or_else(|e| fail(&format!("{}: {e}", file.display())));
        // '/' on every system: a Windows or macOS build of the same commit has the same guid.
        digest.extend_from_slice(file.to_string_lossy().replace('\\', "/").as_bytes());
        digest.push(0);
        digest.extend_from_slice(&fnv1a(0xcbf2_9ce4_8422_2325, &content).to_le_bytes());
    }
    digest
}

/// A guid from the model description's text (which carries the placeholder, never a guid),
/// the crate version and the digest of the other build inputs: any change of the variable
/// list, the version or the code gives another guid; the same sources give the same one.
pub fn guid(text: &str, version: &str, inputs: &[u8]) -> String {
    let mut content = format!("{text}\0{version}\0").into_bytes();
    content.extend_from_slice(inputs);
    let a = fnv1a(0xcbf2_9ce4_8422_2325, &content);
    let b = fnv1a(0x6c62_272e_07bb_0142, &content);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

fn rust_start(v: &ScalarVariable) -> String {
    match (&v.start, v.ty.as_str()) {
        (None, _) => "None".into(),
        (Some(s), "Real") => format!(
            "Some(Start::Real({:?}))",
            s.parse::<f64>().expect("checked")
        ),
        (Some(s), "Integer") => format!("Some(Start::Integer({s}))"),
        (Some(s), _) => format!("Some(Start::Boolean({s}))"),
    }
}

fn generate(text: &str) -> Result<(), String> {
    let parsed = parse(text)?;
    check(&parsed)?;
    let version = std::env::var("CARGO_PKG_VERSION").expect("cargo sets CARGO_PKG_VERSION");
    let guid = guid(text, &version, &build_inputs_digest());
    let out_dir = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    let described = text.replacen(
        &format!("guid=\"{GUID_PLACEHOLDER}\""),
        &format!("guid=\"{guid}\""),
        1,
    );
    let xml_path = Path::new(&out_dir).join("modelDescription.xml");
    std::fs::write(&xml_path, described).map_err(|e| e.to_string())?;

    let mut code = String::new();
    let w = &mut code;
    writeln!(w, "// Generated by build.rs from {SOURCE}. Do not edit.").unwrap();
    writeln!(
        w,
        "/// The guid of this build (model description content and crate version)."
    )
    .unwrap();
    writeln!(w, "pub const GUID: &str = {guid:?};").unwrap();
    writeln!(
        w,
        "/// The model description with this build's guid, as the FMU archive carries it."
    )
    .unwrap();
    writeln!(
        w,
        "pub const MODEL_DESCRIPTION: &str = include_str!({:?});",
        xml_path.display()
    )
    .unwrap();
    writeln!(
        w,
        "/// Log categories declared in the model description, in order."
    )
    .unwrap();
    writeln!(
        w,
        "pub const LOG_CATEGORIES: [&str; {}] = {:?};",
        parsed.categories.len(),
        parsed.categories
    )
    .unwrap();
    writeln!(
        w,
        "/// One variant per model variable, in the model description's order."
    )
    .unwrap();
    writeln!(w, "#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]").unwrap();
    writeln!(w, "pub enum Var {{").unwrap();
    for v in &parsed.variables {
        writeln!(
            w,
            "    /// `{}`: {}",
            v.name,
            v.description.replace('`', "'")
        )
        .unwrap();
        writeln!(w, "    {},", identifier(&v.name)).unwrap();
    }
    writeln!(w, "}}").unwrap();
    writeln!(
        w,
        "/// Every model variable, in the model description's order (index - 1)."
    )
    .unwrap();
    writeln!(
        w,
        "pub static VARIABLES: [Variable; {}] = [",
        parsed.variables.len()
    )
    .unwrap();
    for v in &parsed.variables {
        writeln!(
            w,
            "    Variable {{ var: Var::{}, name: {:?}, vr: {}, ty: VarType::{}, causality: Causality::{}, \
             start: {}, unit: {:?}, description: {:?} }},",
            identifier(&v.name),
            v.name,
            v.vr,
            v.ty,
            capitalised(&v.causality),
            rust_start(v),
            v.unit,
            v.description
        )
        .unwrap();
    }
    writeln!(w, "];").unwrap();
    writeln!(
        w,
        "/// Position in [`VARIABLES`] of the variable with value reference `vr`."
    )
    .unwrap();
    writeln!(w, "pub fn variable_index(vr: u32) -> Option<usize> {{").unwrap();
    writeln!(w, "    match vr {{").unwrap();
    for (i, v) in parsed.variables.iter().enumerate() {
        writeln!(w, "        {} => Some({i}),", v.vr).unwrap();
    }
    writeln!(w, "        _ => None,\n    }}\n}}").unwrap();
    std::fs::write(Path::new(&out_dir).join("variables.rs"), code).map_err(|e| e.to_string())
}

fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
        .unwrap_or_default()
}
