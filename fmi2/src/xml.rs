//! The model description of a [`Model`], generated from its variable table: the one source of
//! names, value references, causalities, start values and units is the Rust table, so the
//! XML and the binary cannot disagree.

use crate::logger::LOG_CATEGORIES;
use crate::shell::{Causality, Kind, Model, Variable};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A number as the model description writes it (shortest text that reads back exactly).
fn number(kind: Kind, x: f64) -> String {
    match kind {
        Kind::Real => format!("{x:?}"),
        Kind::Integer => format!("{}", x as i64),
        Kind::Boolean => (if x != 0.0 { "true" } else { "false" }).to_string(),
    }
}

fn variability(v: &Variable) -> &'static str {
    match (v.causality, v.kind) {
        (Causality::Parameter | Causality::CalculatedParameter, _) => "fixed",
        (_, Kind::Real) => "continuous",
        _ => "discrete",
    }
}

const CATEGORY_DESCRIPTIONS: [&str; 5] = [
    "Warnings",
    "Errors: refused calls and failed steps, with the reason (always logged)",
    "Model events",
    "Every FMI call (only when named, or with logAll)",
    "All of the above",
];

/// The modelDescription.xml of `M`.
pub fn model_description<M: Model>() -> String {
    let info = M::INFO;
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{}\"\n  guid=\"{}\"\n  \
         description=\"{}\"\n  generationTool=\"{}\"\n  variableNamingConvention=\"structured\"\n  \
         numberOfEventIndicators=\"0\">\n",
        escape(info.model_name),
        escape(info.guid),
        escape(info.description),
        escape(info.generation_tool)
    ));
    x.push_str(&format!(
        "  <CoSimulation\n    modelIdentifier=\"{}\"\n    needsExecutionTool=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"false\"\n    \
         maxOutputDerivativeOrder=\"0\"\n    canRunAsynchronuously=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    \
         canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"false\"\n    \
         canSerializeFMUstate=\"false\"\n    providesDirectionalDerivative=\"false\"/>\n",
        escape(info.model_identifier)
    ));
    x.push_str("  <UnitDefinitions>\n");
    for u in M::UNITS {
        x.push_str(&format!(
            "    <Unit name=\"{}\">\n      <BaseUnit {}/>\n    </Unit>\n",
            escape(u.name),
            u.base
        ));
    }
    x.push_str("  </UnitDefinitions>\n  <LogCategories>\n");
    for (name, description) in LOG_CATEGORIES.iter().zip(CATEGORY_DESCRIPTIONS) {
        x.push_str(&format!(
            "    <Category name=\"{name}\" description=\"{}\"/>\n",
            escape(description)
        ));
    }
    let (start, stop, step) = info.default_experiment;
    x.push_str(&format!(
        "  </LogCategories>\n  <DefaultExperiment startTime=\"{start:?}\" stopTime=\"{stop:?}\" \
         stepSize=\"{step:?}\"/>\n  <ModelVariables>\n"
    ));
    for (k, v) in M::VARIABLES.iter().enumerate() {
        x.push_str(&format!(
            "    <!-- {} --><ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"{}\" \
             variability=\"{}\" description=\"{}\">\n      <{}",
            k + 1,
            escape(v.name),
            v.vr,
            v.causality.name(),
            variability(v),
            escape(v.description),
            v.kind.name()
        ));
        if let Some(unit) = v.unit {
            x.push_str(&format!(" unit=\"{}\"", escape(unit)));
        }
        if let Some(min) = v.min {
            x.push_str(&format!(" min=\"{}\"", number(v.kind, min)));
        }
        if let Some(max) = v.max {
            x.push_str(&format!(" max=\"{}\"", number(v.kind, max)));
        }
        if let Some(s) = v.start {
            x.push_str(&format!(" start=\"{}\"", number(v.kind, s)));
        }
        x.push_str("/>\n    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    let index = |c: Causality| {
        M::VARIABLES
            .iter()
            .enumerate()
            .filter(move |(_, v)| v.causality == c)
            .map(|(k, _)| k + 1)
    };
    for k in index(Causality::Output) {
        x.push_str(&format!("      <Unknown index=\"{k}\"/>\n"));
    }
    x.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    let mut initial: Vec<usize> = index(Causality::Output)
        .chain(index(Causality::CalculatedParameter))
        .collect();
    initial.sort_unstable();
    for k in initial {
        x.push_str(&format!("      <Unknown index=\"{k}\"/>\n"));
    }
    x.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
