//! Documentation generated from a model's variable table: the FMU's `documentation/index.html`
//! and the Markdown variable table of docs/VARIABLES.md.
use super::table::{Access, Causality, Defaults, FmuModel, Variable};
use crate::model::ModelError;
use std::fmt::Write as _;

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The groups in which variables are listed: title and membership test.
type Pick<M> = fn(&Variable<M>) -> bool;

fn groups<M: FmuModel>() -> [(&'static str, Pick<M>, bool); 7] {
    [
        ("Inputs", |v| v.causality() == Causality::Input, true),
        (
            "Continuous states (also outputs; `initial=\"exact\"`)",
            |v| matches!(v.access, Access::State(_)),
            true,
        ),
        (
            "Outputs",
            |v| matches!(v.access, Access::Output { .. } | Access::Costly { .. }),
            false,
        ),
        (
            "Discrete outputs (change only at sample instants or calls)",
            |v| matches!(v.access, Access::Discrete(_) | Access::InputsHeld),
            false,
        ),
        (
            "Parameters (fixed: set them before the end of initialization)",
            |v| v.causality() == Causality::Parameter,
            true,
        ),
        (
            "Calculated parameters",
            |v| matches!(v.access, Access::Calculated(_)),
            true,
        ),
        (
            "State derivatives",
            |v| matches!(v.access, Access::Derivative(_)),
            false,
        ),
    ]
}

fn start_text<M: FmuModel>(v: &Variable<M>, d: &Defaults<M>, digits: Option<usize>) -> String {
    match (v.access, digits) {
        (Access::Calculated(f), Some(n)) => format!("{:.*}", n, f(&d.model)),
        (Access::Calculated(f), None) => format!("{:?}", f(&d.model)),
        _ => d.start_value(v).unwrap_or_default(),
    }
}

fn bounds<M: FmuModel>(v: &Variable<M>) -> String {
    match (v.min, v.max) {
        (None, None) => String::new(),
        (Some(a), None) => format!("≥ {a:?}"),
        (None, Some(b)) => format!("≤ {b:?}"),
        (Some(a), Some(b)) => format!("{a:?} … {b:?}"),
    }
}

/// "`name`: 1 = `a` (..); 2 = `b` (..)" for each enumeration variable.
fn enumeration_lines<M: FmuModel>(code: fn(&str) -> String) -> Vec<String> {
    let info = M::info();
    info.variables
        .iter()
        .filter_map(|v| match v.access {
            Access::Integer {
                enumeration: Some(t),
                ..
            } => Some((v.name, t)),
            _ => None,
        })
        .filter_map(|(name, t)| {
            let e = info.enumerations.iter().find(|e| e.name == t)?;
            let items: Vec<String> = e
                .items
                .iter()
                .map(|(value, item, desc)| format!("{value} = {} ({desc})", code(item)))
                .collect();
            Some(format!("{}: {}", code(name), items.join("; ")))
        })
        .collect()
}

/// The variable table of docs/VARIABLES.md (Markdown); a test keeps that copy current.
pub fn variables_markdown<M: FmuModel>() -> Result<String, ModelError> {
    let d = Defaults::<M>::new()?;
    let mut o = String::new();
    for (title, pick, with_start) in groups::<M>() {
        let vars: Vec<&Variable<M>> = M::info().variables.iter().filter(|v| pick(v)).collect();
        if vars.is_empty() || title == "State derivatives" {
            continue;
        }
        let _ = writeln!(
            o,
            "**{title}**\n\n| name | unit | start / value | range | description |\n|---|---|---|---|---|"
        );
        for v in vars {
            let start = if with_start {
                start_text(v, &d, Some(6))
            } else {
                String::new()
            };
            let _ = writeln!(
                o,
                "| `{}` | {} | {} | {} | {} |",
                v.name,
                v.unit,
                start,
                bounds(v),
                v.description.replace('|', "\\|")
            );
        }
        o.push('\n');
    }
    for line in enumeration_lines::<M>(|s| format!("`{s}`")) {
        o.push_str(&line);
        o.push('\n');
    }
    Ok(o)
}

/// `documentation/index.html` of the FMU. `interfaces` says which FMI interfaces and
/// platforms the FMU carries (written by the FMI layer that packs it).
pub fn documentation_html<M: FmuModel>(
    title: &str,
    interfaces: &str,
) -> Result<String, ModelError> {
    let info = M::info();
    let d = Defaults::<M>::new()?;
    let e = &info.experiment;
    let mut o = String::new();
    let _ = write!(
        o,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{id}</title>\n\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #aaa;padding:2px 6px;text-align:left}}</style></head>\n<body>\n\
         <h1>{id}: {title}</h1>\n{doc}\n<h2>Use</h2>\n<ul>\n<li>{interfaces}; GUID \
         <code>{guid}</code>.</li>\n\
         <li>Default experiment: {t0} s to {t1} s, relative tolerance {tol}, step size {h} s \
         for fixed-step solvers.</li>\n",
        id = info.identifier,
        title = html_escape(title),
        doc = info.documentation,
        interfaces = interfaces,
        guid = info.guid,
        t0 = e.start_time,
        t1 = e.stop_time,
        tol = e.tolerance,
        h = e.step_size,
    );
    let exact = info.exact_output_names();
    if !exact.is_empty() {
        let _ = writeln!(
            o,
            "<li>Exact directional derivatives (dual numbers) of the state derivatives and of \
             the outputs {} with respect to states and inputs.</li>",
            exact
                .iter()
                .map(|n| format!("<code>{n}</code>"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    o.push_str("</ul>\n");
    for (title, pick, with_start) in groups::<M>() {
        let vars: Vec<(usize, &Variable<M>)> = info
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| pick(v))
            .collect();
        if vars.is_empty() {
            continue;
        }
        let _ = writeln!(
            o,
            "<h2>{}</h2>\n<table>\n<tr><th>name</th><th>value reference</th><th>unit</th>{}\
             <th>range</th><th>description</th></tr>",
            html_escape(&title.replace('`', "")),
            if with_start {
                "<th>start / default</th>"
            } else {
                ""
            }
        );
        for (vr, v) in vars {
            let _ = write!(
                o,
                "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td>",
                html_escape(v.name),
                html_escape(v.unit)
            );
            if with_start {
                let _ = write!(o, "<td>{}</td>", html_escape(&start_text(v, &d, None)));
            }
            let _ = writeln!(
                o,
                "<td>{}</td><td>{}</td></tr>",
                html_escape(&bounds(v)),
                html_escape(v.description)
            );
        }
        o.push_str("</table>\n");
    }
    for line in enumeration_lines::<M>(|s| format!("<code>{}</code>", html_escape(s))) {
        let _ = writeln!(o, "<p>{line}</p>");
    }
    o.push_str("</body>\n</html>\n");
    Ok(o)
}
