//! The FMI 3.0 `modelDescription.xml` of a model, generated from the same variable table as
//! the FMI 2.0 one: typed variables (`Float64`, `Int32`, `Enumeration`), arrays with a fixed
//! `<Dimension>`, the independent variable `time`, one local variable per event indicator,
//! units and display units, `<ModelExchange>` and `<CoSimulation>` with truthful capability
//! flags, and `<ModelStructure>` with the dependencies found from the exact Jacobian. The
//! `instantiationToken` is the hash of the rest of the text.
use super::view::{array_of, indicator_vr, time_vr};
use crate::fmi2::guid::token_of_xml;
use crate::fmi2::instance::LOG_CATEGORIES;
use crate::fmi2::xml::xml_escape;
use crate::fmu::{
    dependencies, deps_of, initial_dependencies, real_text, Access, Causality, Defaults, FmuModel,
    Initial, Variability, Variable,
};
use crate::model::ModelError;
use std::fmt::Write as _;

/// Write an unknown of `<ModelStructure>`; `deps` are value references.
fn unknown(out: &mut String, element: &str, vr: u32, deps: Option<&[(u32, bool)]>) {
    let _ = write!(out, "    <{element} valueReference=\"{vr}\"");
    if let Some(deps) = deps {
        let list: Vec<String> = deps.iter().map(|(k, _)| k.to_string()).collect();
        let kinds: Vec<&str> = deps
            .iter()
            .map(|(_, one)| if *one { "constant" } else { "dependent" })
            .collect();
        let _ = write!(out, " dependencies=\"{}\"", list.join(" "));
        if !deps.is_empty() {
            let _ = write!(out, " dependenciesKind=\"{}\"", kinds.join(" "));
        }
    }
    out.push_str("/>\n");
}

/// Knowns by FMI 3.0 value reference: an element of an array is the array (its first
/// element's value reference), listed once.
fn fmi3_knowns<M: FmuModel>(deps: &[(u32, bool)]) -> Vec<(u32, bool)> {
    let mut out: Vec<(u32, bool)> = Vec::new();
    for &(vr, one) in deps {
        let vr = array_of::<M>(vr).map_or(vr, |(g, _)| g.first as u32);
        match out.iter_mut().find(|(k, _)| *k == vr) {
            Some(e) => e.1 &= one,
            None => out.push((vr, one)),
        }
    }
    out.sort_by_key(|(vr, _)| *vr);
    out
}

/// The capability attributes both interface elements share.
const CAPABILITIES: &str = "needsExecutionTool=\"false\"\n    \
    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    \
    canSerializeFMUState=\"true\"\n    providesDirectionalDerivatives=\"true\"\n    \
    providesAdjointDerivatives=\"true\"\n    providesPerElementDependencies=\"false\"\n    \
    providesEvaluateDiscreteStates=\"false\"";

fn causality_text(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability_text(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// An integer bound as FMI 3.0 writes it for integer types.
fn int_text(v: f64) -> String {
    format!("{}", v as i64)
}

/// One variable element: `name`, `vr`, `description` given (arrays override the element's),
/// the rest from the table entry `v`; `start` is the (space-separated) start text.
fn variable<M: FmuModel>(
    o: &mut String,
    v: &Variable<M>,
    name: &str,
    vr: u32,
    description: &str,
    start: Option<String>,
    dimension: Option<usize>,
) {
    let info = M::info();
    let element = match v.access {
        Access::Integer {
            enumeration: Some(_),
            ..
        } => "Enumeration",
        Access::Integer { .. } | Access::InputsHeld => "Int32",
        _ => "Float64",
    };
    let _ = write!(
        o,
        "    <{element}\n      name=\"{}\"\n      valueReference=\"{vr}\"\n      \
         description=\"{}\"\n      causality=\"{}\"\n      variability=\"{}\"",
        xml_escape(name),
        xml_escape(description),
        causality_text(v.causality()),
        variability_text(v.variability()),
    );
    if let Some(i) = v.initial() {
        let _ = write!(
            o,
            "\n      initial=\"{}\"",
            match i {
                Initial::Exact => "exact",
                Initial::Calculated => "calculated",
            }
        );
    }
    match v.access {
        Access::Integer {
            enumeration: Some(t),
            ..
        } => {
            let _ = write!(o, "\n      declaredType=\"{t}\"");
        }
        Access::Integer { .. } | Access::InputsHeld => {}
        _ => {
            if !v.unit.is_empty() {
                let _ = write!(o, "\n      unit=\"{}\"", xml_escape(v.unit));
                if let Some(u) = info.units.iter().find(|u| u.name == v.unit) {
                    if let Some(display) = u.display.map(|d| d.name) {
                        let _ = write!(o, "\n      displayUnit=\"{display}\"");
                    }
                }
            }
            if let Some(n) = v.nominal {
                let _ = write!(o, "\n      nominal=\"{}\"", real_text(n));
            }
            if let Access::Derivative(i) = v.access {
                let _ = write!(o, "\n      derivative=\"{}\"", info.state_vr(i));
            }
        }
    }
    let bound = |x: f64| {
        if v.is_integer() {
            int_text(x)
        } else {
            real_text(x)
        }
    };
    if let Some(m) = v.min {
        let _ = write!(o, "\n      min=\"{}\"", bound(m));
    }
    if let Some(m) = v.max {
        let _ = write!(o, "\n      max=\"{}\"", bound(m));
    }
    if let Some(s) = start {
        let _ = write!(o, "\n      start=\"{s}\"");
    }
    match dimension {
        Some(n) => {
            let _ = write!(o, ">\n      <Dimension start=\"{n}\"/>\n    </{element}>\n");
        }
        None => o.push_str("/>\n"),
    }
}

/// The complete FMI 3.0 model description of `M`, with its instantiationToken.
pub fn model_description_xml<M: FmuModel>() -> Result<String, ModelError> {
    let info = M::info();
    let d = Defaults::<M>::new()?;
    let deps = dependencies::<M>()?;
    let initial = initial_dependencies::<M>()?;
    let id = info.identifier;
    let mut o = String::with_capacity(64 * 1024);
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        o,
        "<!-- FMI 3.0, generated from the variable table of {id}; do not edit. To regenerate, \
         run the\n     test tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->"
    );
    let _ = write!(
        o,
        "<fmiModelDescription\n  fmiVersion=\"3.0\"\n  modelName=\"{id}\"\n  \
         instantiationToken=\"\"\n  description=\"{desc}\"\n  author=\"{author}\"\n  \
         version=\"{ver}\"\n  copyright=\"{copyright}\"\n  license=\"{license}\"\n  \
         generationTool=\"origami_robot {ver}\"\n  generationDateAndTime=\"{date}\"\n  \
         variableNamingConvention=\"structured\">\n",
        desc = xml_escape(info.description),
        author = xml_escape(info.author),
        copyright = xml_escape(info.copyright),
        license = xml_escape(info.license),
        date = info.generation_date,
        ver = env!("CARGO_PKG_VERSION"),
    );
    let _ = write!(
        o,
        "  <ModelExchange\n    modelIdentifier=\"{id}\"\n    \
         needsCompletedIntegratorStep=\"{}\"\n    {CAPABILITIES}/>\n",
        // Sampled models and models that check their event indicators need the call.
        !(info.nd == 0 && info.event_indicators.is_empty())
    );
    let _ = write!(
        o,
        "  <CoSimulation\n    modelIdentifier=\"{id}\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    maxOutputDerivativeOrder=\"1\"\n    \
         providesIntermediateUpdate=\"false\"\n    mightReturnEarlyFromDoStep=\"true\"\n    \
         canReturnEarlyAfterIntermediateUpdate=\"false\"\n    hasEventMode=\"false\"\n    \
         {CAPABILITIES}/>\n"
    );
    o.push_str("  <UnitDefinitions>\n");
    for u in info.units {
        let _ = write!(
            o,
            "    <Unit name=\"{}\">\n      <BaseUnit",
            xml_escape(u.name)
        );
        for (key, e) in [
            ("kg", u.kg),
            ("m", u.m),
            ("s", u.s),
            ("A", u.a),
            ("K", u.k),
            ("rad", u.rad),
        ] {
            if e != 0 {
                let _ = write!(o, " {key}=\"{e}\"");
            }
        }
        o.push_str("/>\n");
        if let Some(d) = u.display {
            let _ = writeln!(o, "      {}", d.xml_element());
        }
        o.push_str("    </Unit>\n");
    }
    o.push_str("  </UnitDefinitions>\n");
    if !info.enumerations.is_empty() {
        o.push_str("  <TypeDefinitions>\n");
        for e in info.enumerations {
            let _ = writeln!(
                o,
                "    <EnumerationType name=\"{}\" description=\"{}\">",
                e.name,
                xml_escape(e.description)
            );
            for (value, name, desc) in e.items {
                let _ = writeln!(
                    o,
                    "      <Item name=\"{name}\" value=\"{value}\" description=\"{}\"/>",
                    xml_escape(desc)
                );
            }
            o.push_str("    </EnumerationType>\n");
        }
        o.push_str("  </TypeDefinitions>\n");
    }
    o.push_str("  <LogCategories>\n");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            o,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            xml_escape(&desc.replace("fmi2", "fmi3"))
        );
    }
    o.push_str("  </LogCategories>\n");
    let e = &info.experiment;
    let _ = writeln!(
        o,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" tolerance=\"{}\" stepSize=\"{}\"/>",
        real_text(e.start_time),
        real_text(e.stop_time),
        real_text(e.tolerance),
        real_text(e.step_size)
    );
    o.push_str("  <ModelVariables>\n");
    let has_s = info.units.iter().any(|u| u.name == "s");
    let _ = writeln!(
        o,
        "    <Float64\n      name=\"time\"\n      valueReference=\"{}\"\n      \
         description=\"Simulation time (the independent variable)\"\n      \
         causality=\"independent\"\n      variability=\"continuous\"{}/>",
        time_vr::<M>(),
        if has_s { "\n      unit=\"s\"" } else { "" }
    );
    for (vr, v) in info.variables.iter().enumerate() {
        let vr = vr as u32;
        match array_of::<M>(vr) {
            Some((g, 0)) => {
                let starts: Vec<String> = (0..g.len)
                    .map(|k| {
                        d.start_value(&info.variables[g.element(k) as usize])
                            .unwrap_or_default()
                    })
                    .collect();
                let start = v.initial().is_some_and(|i| i == Initial::Exact);
                variable(
                    &mut o,
                    v,
                    g.name,
                    vr,
                    g.description,
                    start.then(|| starts.join(" ")),
                    Some(g.len),
                );
            }
            Some(_) => {}
            None => variable(&mut o, v, v.name, vr, v.description, d.start_value(v), None),
        }
    }
    for (i, (name, desc)) in info.event_indicators.iter().enumerate() {
        let _ = writeln!(
            o,
            "    <Float64\n      name=\"eventIndicator.{name}\"\n      valueReference=\"{}\"\n      \
             description=\"Event indicator: {}\"\n      causality=\"local\"\n      \
             variability=\"continuous\"\n      initial=\"calculated\"/>",
            indicator_vr::<M>(i),
            xml_escape(desc)
        );
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    for (vr, v) in info.variables.iter().enumerate() {
        let vr = vr as u32;
        match v.access {
            Access::State(_) => unknown(&mut o, "Output", vr, Some(&[(vr, true)])),
            Access::Output { .. } | Access::Costly { .. } => {
                unknown(&mut o, "Output", vr, deps_of(&deps, vr))
            }
            Access::Discrete(_) => unknown(&mut o, "Output", vr, None),
            // A count the FMI layer keeps across calls: no function of the current knowns.
            Access::InputsHeld => unknown(&mut o, "Output", vr, Some(&[])),
            _ => {}
        }
    }
    for (vr, v) in info.variables.iter().enumerate() {
        if let Access::Derivative(_) = v.access {
            unknown(
                &mut o,
                "ContinuousStateDerivative",
                vr as u32,
                deps_of(&deps, vr as u32),
            );
        }
    }
    for (vr, v) in info.variables.iter().enumerate() {
        let initial_unknown = v.initial() == Some(Initial::Calculated)
            && matches!(
                v.causality(),
                Causality::Output | Causality::CalculatedParameter | Causality::Local
            );
        if initial_unknown {
            let deps = deps_of(&initial, vr as u32).map(fmi3_knowns::<M>);
            unknown(&mut o, "InitialUnknown", vr as u32, deps.as_deref());
        }
    }
    for i in 0..info.event_indicators.len() {
        unknown(&mut o, "EventIndicator", indicator_vr::<M>(i), None);
    }
    o.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    let token = token_of_xml(&o).expect("the generated XML has an instantiationToken");
    Ok(o.replacen(
        " instantiationToken=\"\"",
        &format!(" instantiationToken=\"{token}\""),
        1,
    ))
}
