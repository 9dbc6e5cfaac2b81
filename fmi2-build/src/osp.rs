//! The OSP interface description beside an FMU's model description
//! (`modelDescription/<modelName>_OspModelDescription.xml`, OSP Interface Specification 1.0):
//! its variable groups read with [`parse`], and checked against the model description with
//! [`check`]: every reference a variable of the FMU with the unit it declares, every linear
//! mechanical port a force and a velocity of one variable each, one taken and one given.

use quick_xml::events::Event;
use quick_xml::Reader;

use crate::description::ModelDescription;

/// One variable group: its element (`LinearMechanicalPort`, `Force`, `Generic`...), name,
/// variables (with their units) and nested groups, in the file's order.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct VariableGroup {
    pub kind: String,
    pub name: String,
    pub variables: Vec<(String, Option<String>)>,
    pub groups: Vec<VariableGroup>,
}

impl VariableGroup {
    /// The variable names of the group and of its nested groups, in order.
    pub fn all_variables(&self) -> Vec<&str> {
        let mut names: Vec<&str> = self.variables.iter().map(|(n, _)| n.as_str()).collect();
        for g in &self.groups {
            names.extend(g.all_variables());
        }
        names
    }
}

/// Reads the top-level variable groups of an OSP interface description.
pub fn parse(text: &str) -> Result<Vec<VariableGroup>, String> {
    let mut reader = Reader::from_str(text);
    let mut stack: Vec<VariableGroup> = Vec::new();
    let mut groups = Vec::new();
    let mut inside = false;
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("XML error at byte {}: {e}", reader.buffer_position()))?;
        let (start, empty) = match &event {
            Event::Start(e) => (Some(e.clone()), false),
            Event::Empty(e) => (Some(e.clone()), true),
            Event::End(e) => {
                let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
                if name == "VariableGroups" {
                    inside = false;
                } else if inside && name != "Variable" {
                    let done = stack.pop().ok_or("unbalanced variable groups")?;
                    match stack.last_mut() {
                        Some(parent) => parent.groups.push(done),
                        None => groups.push(done),
                    }
                }
                (None, false)
            }
            Event::Eof => break,
            _ => (None, false),
        };
        let Some(e) = start else { continue };
        let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
        let attribute = |key: &str| -> Option<String> {
            e.try_get_attribute(key)
                .ok()
                .flatten()
                .map(|a| String::from_utf8_lossy(&a.value).into_owned())
        };
        if name == "VariableGroups" {
            inside = !empty;
        } else if inside && name == "Variable" {
            let reference = attribute("ref").ok_or("a Variable without ref")?;
            stack
                .last_mut()
                .ok_or(format!("variable {reference} outside a group"))?
                .variables
                .push((reference, attribute("unit")));
        } else if inside {
            let group = VariableGroup {
                kind: name,
                name: attribute("name").ok_or("a variable group without name")?,
                ..VariableGroup::default()
            };
            if empty {
                match stack.last_mut() {
                    Some(parent) => parent.groups.push(group),
                    None => groups.push(group),
                }
            } else {
                stack.push(group);
            }
        }
    }
    Ok(groups)
}

/// Checks the groups against the FMU's model description.
pub fn check(groups: &[VariableGroup], d: &ModelDescription) -> Result<(), String> {
    for g in groups {
        check_group(g, d)?;
    }
    let mut names: Vec<&str> = Vec::new();
    collect_names(groups, &mut names);
    let mut sorted = names.clone();
    sorted.sort_unstable();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(format!("variable group {} declared twice", w[0]));
    }
    Ok(())
}

fn collect_names<'a>(groups: &'a [VariableGroup], out: &mut Vec<&'a str>) {
    for g in groups {
        out.push(&g.name);
        collect_names(&g.groups, out);
    }
}

fn check_group(g: &VariableGroup, d: &ModelDescription) -> Result<(), String> {
    for (reference, unit) in &g.variables {
        let v = d
            .variables
            .iter()
            .find(|v| &v.name == reference)
            .ok_or(format!(
                "{}: {reference} is not a variable of the FMU",
                g.name
            ))?;
        if unit.is_some() && *unit != v.unit {
            return Err(format!(
                "{}: {reference} has unit {:?} in the model description, {:?} here",
                g.name, v.unit, unit
            ));
        }
    }
    for child in &g.groups {
        check_group(child, d)?;
    }
    if g.kind == "LinearMechanicalPort" {
        let part = |kind: &str| -> Result<&str, String> {
            let found: Vec<&VariableGroup> = g.groups.iter().filter(|c| c.kind == kind).collect();
            match found.as_slice() {
                [one] if one.variables.len() == 1 => Ok(one.variables[0].0.as_str()),
                _ => Err(format!(
                    "{}: a port needs one {kind} of one variable",
                    g.name
                )),
            }
        };
        let (force, velocity) = (part("Force")?, part("LinearVelocity")?);
        let causality = |n: &str| {
            d.variables
                .iter()
                .find(|v| v.name == n)
                .map_or("", |v| v.causality.as_str())
        };
        let mut pair = [causality(force), causality(velocity)];
        pair.sort_unstable();
        if pair != ["input", "output"] {
            return Err(format!(
                "{}: a port takes one of force and velocity and gives the other; {force} is \
                 {}, {velocity} is {}",
                g.name,
                causality(force),
                causality(velocity)
            ));
        }
    }
    Ok(())
}
