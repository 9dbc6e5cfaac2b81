//! The rules a model description must follow before any code is generated from it:
//! [`check`]. Each failure names the variable or attribute at fault.

use std::collections::{BTreeMap, BTreeSet};

use crate::description::{ModelDescription, ScalarVariable};
use crate::identifiers::{array_element, constant, variant};
use crate::GUID_PLACEHOLDER;

/// Checks everything the FMI 2.0 standard and this workspace's rules demand of the file.
pub fn check(p: &ModelDescription) -> Result<(), String> {
    let want =
        |map: &BTreeMap<String, String>, key: &str, value: &str, what: &str| match map.get(key) {
            Some(v) if v == value => Ok(()),
            other => Err(format!("{what} {key} must be \"{value}\", found {other:?}")),
        };
    want(&p.root, "fmiVersion", "2.0", "fmiModelDescription")?;
    want(&p.root, "guid", GUID_PLACEHOLDER, "fmiModelDescription")?;
    let identifier = p
        .cosim
        .get("modelIdentifier")
        .ok_or("CoSimulation has no modelIdentifier")?;
    if !identifier
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || c == '_')
    {
        return Err(format!(
            "modelIdentifier {identifier} is not a C identifier (it names the binary)"
        ));
    }
    want(&p.root, "modelName", identifier, "fmiModelDescription")?;
    want(
        &p.cosim,
        "canHandleVariableCommunicationStepSize",
        "true",
        "CoSimulation",
    )?;
    want(
        &p.cosim,
        "canBeInstantiatedOnlyOncePerProcess",
        "false",
        "CoSimulation",
    )?;
    let flag = |key: &str| p.cosim.get(key).map_or("false", String::as_str);
    if flag("canGetAndSetFMUstate") != flag("canSerializeFMUstate") {
        return Err(
            "CoSimulation canGetAndSetFMUstate and canSerializeFMUstate must be equal \
             (an FMU's states are serializable exactly when it has them)"
                .into(),
        );
    }
    default_experiment(p)?;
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
    let mut constants = BTreeMap::new();
    let mut previous: Option<&ScalarVariable> = None;
    for v in &p.variables {
        let n = &v.name;
        if !names.insert(n.clone()) {
            return Err(format!("variable {n} declared twice"));
        }
        if let Some(other) = vrs.insert(v.vr, n.clone()) {
            return Err(format!("value reference {} used by {other} and {n}", v.vr));
        }
        match array_element(n) {
            // An array's elements follow each other from index 1, all of one kind: one
            // identifier for them all.
            Some((array, k)) if k > 1 => check_next_element(previous, v, array, k)?,
            element => {
                if let Some(other) = idents.insert(variant(n), n.clone()) {
                    return Err(format!("{other} and {n} map to the same Rust identifier"));
                }
                let name = element.map_or(n.as_str(), |(array, _)| array);
                if let Some(other) = constants.insert(constant(name), n.clone()) {
                    return Err(format!("{other} and {n} map to the same Rust constant"));
                }
            }
        }
        previous = Some(v);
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
            ("input", "discrete") if v.ty != "Real" => {}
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

/// startTime, stopTime and stepSize: present, finite, in order.
fn default_experiment(p: &ModelDescription) -> Result<(), String> {
    let mut times = [0.0; 3];
    for (time, key) in times.iter_mut().zip(["startTime", "stopTime", "stepSize"]) {
        let text = p
            .default_experiment
            .get(key)
            .ok_or(format!("DefaultExperiment has no {key}"))?;
        *time = text
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or(format!(
                "DefaultExperiment {key} = {text} is not a finite number"
            ))?;
    }
    let [start, stop, step] = times;
    if !(stop > start && step > 0.0 && step <= stop - start) {
        return Err(format!(
            "DefaultExperiment needs startTime < stopTime and 0 < stepSize <= the span, \
             found {start}, {stop}, {step}"
        ));
    }
    Ok(())
}

/// Element `k` > 1 of `array` must follow element k - 1 and match it in type, causality,
/// variability and unit.
fn check_next_element(
    previous: Option<&ScalarVariable>,
    v: &ScalarVariable,
    array: &str,
    k: usize,
) -> Result<(), String> {
    let follows = previous.is_some_and(|p| {
        array_element(&p.name) == Some((array, k - 1))
            && p.ty == v.ty
            && p.causality == v.causality
            && p.variability == v.variability
            && p.unit == v.unit
    });
    if follows {
        Ok(())
    } else {
        Err(format!(
            "{}: an array's elements follow each other from {array}[1], all of one type, \
             causality, variability and unit",
            v.name
        ))
    }
}
