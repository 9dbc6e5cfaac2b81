//! Reading a model description into plain strings, as the file says them: [`parse`].

use std::collections::{BTreeMap, BTreeSet};

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};

/// One `<ScalarVariable>` as read from the file.
#[derive(Debug, Default)]
pub struct ScalarVariable {
    pub index: usize,
    pub name: String,
    pub vr: u32,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub description: String,
    pub ty: String,
    pub start: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub min: Option<String>,
    pub max: Option<String>,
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

/// A model description as read, before any check.
pub struct ModelDescription {
    pub root: BTreeMap<String, String>,
    pub cosim: BTreeMap<String, String>,
    pub units: BTreeMap<String, BTreeSet<String>>,
    pub categories: Vec<String>,
    pub variables: Vec<ScalarVariable>,
    pub outputs: Vec<usize>,
    pub initial_unknowns: Vec<usize>,
    pub default_experiment: BTreeMap<String, String>,
}

/// Reads a model description; an XML error names its byte position.
pub fn parse(text: &str) -> Result<ModelDescription, String> {
    let mut reader = Reader::from_str(text);
    let mut p = ModelDescription {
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
