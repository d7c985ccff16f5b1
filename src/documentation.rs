//! documentation/index.html of an FMU, generated from the same variable table as
//! modelDescription.xml: what the model is, and every variable with its unit,
//! range, start value, meaning and source.

use crate::fmi2::log::CATEGORIES;
use crate::fmi2::model::{Access, FmuModel, Variable};
use crate::model_description::{causality_name, variability_name};

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn number(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x}"))
}

/// `(type, unit, min, max, start)` columns of one variable.
fn columns<M>(v: &Variable<M>) -> [String; 5] {
    match &v.access {
        Access::Real { unit, min, max, start, .. } => {
            ["Real".into(), unit.to_string(), number(*min), number(*max), number(*start)]
        }
        Access::Integer { min, max, start, .. } => [
            "Integer".into(),
            String::new(),
            min.map_or(String::new(), |x| x.to_string()),
            max.map_or(String::new(), |x| x.to_string()),
            start.map_or(String::new(), |x| x.to_string()),
        ],
        Access::Boolean { start, .. } => {
            ["Boolean".into(), String::new(), String::new(), String::new(), start.map_or(String::new(), |b| b.to_string())]
        }
        Access::Enumeration { declared_type, start, .. } => {
            let items: Vec<String> = declared_type.items.iter().map(|(n, name, _)| format!("{n} = {name}")).collect();
            let start = start.and_then(|s| declared_type.item_name(s)).unwrap_or_default();
            [declared_type.name.into(), String::new(), items.join(", "), String::new(), start.into()]
        }
    }
}

fn variable_rows<M>(vars: &[Variable<M>]) -> String {
    vars.iter()
        .map(|v| {
            let cells: Vec<String> = [
                format!("<code>{}</code>", escape(v.name)),
                v.value_reference.to_string(),
                causality_name(v.causality).into(),
                variability_name(v.variability).into(),
            ]
            .into_iter()
            .chain(columns(v).iter().map(|c| escape(c)))
            .chain([escape(v.description), escape(v.source)])
            .collect();
            format!("<tr><td>{}</td></tr>\n", cells.join("</td><td>"))
        })
        .collect()
}

pub fn generate<M: FmuModel>() -> String {
    let info = M::info();
    let categories: String =
        CATEGORIES.iter().map(|(n, d)| format!("<li><code>{n}</code>: {}</li>\n", escape(d))).collect();
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{id}</title>
<style>
body {{ font-family: sans-serif; max-width: 80em; margin: 2em auto; line-height: 1.4; }}
table {{ border-collapse: collapse; font-size: 90%; }}
td, th {{ border: 1px solid #bbb; padding: 0.2em 0.5em; vertical-align: top; }}
th {{ background: #eee; }}
</style>
</head>
<body>
<h1>{id}</h1>
<p>{description}</p>
<p>FMI 2.0 Co-Simulation, GUID <code>{guid}</code>, version {version}, built by seatcomfort.</p>
{body}
<h2>Variables</h2>
<p>Values are in SI units. Every set value is checked against the range shown; a value outside
it, NaN or infinity is refused with fmi2Error and a log message naming the variable.</p>
<table>
<tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>min</th><th>max</th><th>start</th><th>description</th><th>source</th></tr>
{rows}</table>
<h2>Log categories</h2>
<ul>
{categories}</ul>
<p>Discarded steps, errors and fatal errors are always reported; the other categories follow
<code>fmi2SetDebugLogging</code> (all on or off with the <code>loggingOn</code> flag of
<code>fmi2Instantiate</code>).</p>
</body>
</html>
"#,
        id = info.model_identifier,
        description = escape(info.description),
        guid = info.guid,
        version = info.version,
        body = info.documentation_html,
        rows = variable_rows(M::variables()),
    )
}
