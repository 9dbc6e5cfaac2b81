//! The variable tables of an FMU's documentation, one layout for every FMU: Markdown (the
//! copy in docs/interface.md) and HTML (the archive's documentation/index.html).

use crate::description::{ModelDescription, ScalarVariable};
use crate::identifiers::array_element;

/// A start value or bound as the documentation writes it (Reals in their shortest form).
fn number(v: &ScalarVariable, text: &Option<String>) -> String {
    match (text, v.ty.as_str()) {
        (None, _) => String::new(),
        (Some(s), "Real") => s.parse::<f64>().map_or(s.clone(), |x| format!("{x}")),
        (Some(s), _) => s.clone(),
    }
}

/// `min … max`, empty when the file gives neither.
fn range(v: &ScalarVariable) -> String {
    match (&v.min, &v.max) {
        (None, None) => String::new(),
        _ => format!("{} … {}", number(v, &v.min), number(v, &v.max)),
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The variables as a Markdown table.
pub fn markdown_table(d: &ModelDescription) -> String {
    let mut table = String::from(
        "| name | causality | type | start | unit | description |\n|---|---|---|---|---|---|\n",
    );
    for v in &d.variables {
        // An array in one row: `frame.ux[k]`, k = 1 … N.
        let name = match array_element(&v.name) {
            Some((array, 1)) => {
                let n = d
                    .variables
                    .iter()
                    .filter(|w| array_element(&w.name).is_some_and(|(a, _)| a == array))
                    .count();
                format!("`{array}[k]`, k = 1 … {n}")
            }
            Some(_) => continue,
            None => format!("`{}`", v.name),
        };
        table.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} |\n",
            name,
            v.causality,
            v.ty,
            number(v, &v.start),
            v.unit.as_deref().unwrap_or(""),
            v.description.replace('|', "\\|")
        ));
    }
    table
}

/// The variables as the rows of an HTML table, with its header.
pub fn html_table(d: &ModelDescription) -> String {
    let mut rows = String::from(
        "<table><tr><th>name</th><th>value reference</th><th>type</th><th>causality</th>\
         <th>start</th><th>range</th><th>unit</th><th>description</th></tr>\n",
    );
    for v in &d.variables {
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            v.vr,
            v.ty,
            v.causality,
            number(v, &v.start),
            range(v),
            escape(v.unit.as_deref().unwrap_or("")),
            escape(&v.description)
        ));
    }
    rows.push_str("</table>\n");
    rows
}

/// documentation/index.html: a title, what the FMU is and how it behaves (`about`, HTML), and
/// every variable.
pub fn html_page(d: &ModelDescription, about: &str) -> String {
    let name = &d.root["modelName"];
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{name} FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}}</style></head><body>
<h1>{name}</h1>
{about}<h2>Variables</h2>
{table}</body></html>
"#,
        table = html_table(d)
    )
}
