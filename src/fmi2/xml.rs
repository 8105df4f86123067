//! The FMI 2.0 `modelDescription.xml` of a model, generated from its variable table: units,
//! enumeration types, log categories, the default experiment, `ModelExchange` and
//! `CoSimulation` with the same model identifier, the variables and `ModelStructure` with the
//! dependencies found from the exact Jacobian. The GUID is the hash of the rest of the text.
use super::guid::guid_of_xml;
use super::instance::LOG_CATEGORIES;
use crate::fmu::{
    dependencies, deps_of, initial_dependencies, real_text, Access, Causality, Defaults, FmuModel,
    Initial, Variability,
};
use crate::model::ModelError;
use std::fmt::Write as _;

pub(crate) fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// Write an `<Unknown>` element; `deps` are value references (index = vr + 1).
fn unknown(out: &mut String, vr: u32, deps: Option<&[(u32, bool)]>) {
    let _ = write!(out, "      <Unknown index=\"{}\"", vr + 1);
    if let Some(deps) = deps {
        let list: Vec<String> = deps.iter().map(|(k, _)| (k + 1).to_string()).collect();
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

/// The capability attributes both interface elements share.
const CAPABILITIES: &str = "needsExecutionTool=\"false\"\n    \
    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    \
    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    \
    canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"true\"";

/// The complete FMI 2.0 model description of `M`, with its GUID.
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
        "<!-- Generated from the variable table of {id}; do not edit. To regenerate, run the \
         test\n     tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->"
    );
    let _ = write!(
        o,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{id}\"\n  guid=\"\"\n  \
         description=\"{desc}\"\n  author=\"{author}\"\n  version=\"{ver}\"\n  \
         copyright=\"{copyright}\"\n  license=\"{license}\"\n  \
         generationTool=\"origami_robot {ver}\"\n  generationDateAndTime=\"{date}\"\n  \
         variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"{nz}\">\n",
        desc = xml_escape(info.description),
        author = xml_escape(info.author),
        copyright = xml_escape(info.copyright),
        license = xml_escape(info.license),
        date = info.generation_date,
        ver = env!("CARGO_PKG_VERSION"),
        nz = info.event_indicators.len(),
    );
    let _ = write!(
        o,
        "  <ModelExchange\n    modelIdentifier=\"{id}\"\n    \
         completedIntegratorStepNotNeeded=\"{}\"\n    {CAPABILITIES}/>\n",
        // Sampled models and models that check their event indicators need the call.
        info.nd == 0 && info.event_indicators.is_empty()
    );
    let _ = write!(
        o,
        "  <CoSimulation\n    modelIdentifier=\"{id}\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"true\"\n    \
         maxOutputDerivativeOrder=\"1\"\n    canRunAsynchronuously=\"false\"\n    \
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
                "    <SimpleType name=\"{}\" description=\"{}\">\n      <Enumeration>",
                e.name,
                xml_escape(e.description)
            );
            for (value, name, desc) in e.items {
                let _ = writeln!(
                    o,
                    "        <Item name=\"{name}\" value=\"{value}\" description=\"{}\"/>",
                    xml_escape(desc)
                );
            }
            o.push_str("      </Enumeration>\n    </SimpleType>\n");
        }
        o.push_str("  </TypeDefinitions>\n");
    }
    o.push_str("  <LogCategories>\n");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            o,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            xml_escape(desc)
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
    for (vr, v) in info.variables.iter().enumerate() {
        let _ = writeln!(o, "    <!-- index {} -->", vr + 1);
        let _ = write!(
            o,
            "    <ScalarVariable\n      name=\"{}\"\n      valueReference=\"{vr}\"\n      description=\"{}\"\n      causality=\"{}\"\n      variability=\"{}\"",
            xml_escape(v.name),
            xml_escape(v.description),
            match v.causality() {
                Causality::Parameter => "parameter",
                Causality::CalculatedParameter => "calculatedParameter",
                Causality::Input => "input",
                Causality::Output => "output",
                Causality::Local => "local",
            },
            match v.variability() {
                Variability::Fixed => "fixed",
                Variability::Discrete => "discrete",
                Variability::Continuous => "continuous",
            }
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
        o.push_str(">\n");
        match v.access {
            Access::Integer {
                enumeration: Some(t),
                ..
            } => {
                let _ = write!(o, "      <Enumeration declaredType=\"{t}\"");
            }
            Access::Integer { .. } | Access::InputsHeld => o.push_str("      <Integer"),
            _ => {
                let _ = write!(o, "      <Real unit=\"{}\"", xml_escape(v.unit));
                if let Some(u) = info.units.iter().find(|u| u.name == v.unit) {
                    if let Some(display) = u.display.map(|d| d.name) {
                        let _ = write!(o, " displayUnit=\"{display}\"");
                    }
                }
                if let Some(n) = v.nominal {
                    let _ = write!(o, " nominal=\"{}\"", real_text(n));
                }
                if let Access::Derivative(i) = v.access {
                    let _ = write!(o, " derivative=\"{}\"", info.state_vr(i) + 1);
                }
            }
        }
        if let Some(m) = v.min {
            let _ = write!(o, " min=\"{}\"", real_text(m));
        }
        if let Some(m) = v.max {
            let _ = write!(o, " max=\"{}\"", real_text(m));
        }
        if let Some(s) = d.start_value(v) {
            let _ = write!(o, " start=\"{s}\"");
        }
        o.push_str("/>\n    </ScalarVariable>\n");
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    for (vr, v) in info.variables.iter().enumerate() {
        let vr = vr as u32;
        match v.access {
            Access::State(_) => unknown(&mut o, vr, Some(&[(vr, true)])),
            Access::Output { .. } | Access::Costly { .. } => {
                unknown(&mut o, vr, deps_of(&deps, vr))
            }
            Access::Discrete(_) => unknown(&mut o, vr, None),
            // A count the FMI layer keeps across calls: no function of the current knowns.
            Access::InputsHeld => unknown(&mut o, vr, Some(&[])),
            _ => {}
        }
    }
    o.push_str("    </Outputs>\n");
    if info.nx > 0 {
        o.push_str("    <Derivatives>\n");
        for (vr, v) in info.variables.iter().enumerate() {
            if let Access::Derivative(_) = v.access {
                unknown(&mut o, vr as u32, deps_of(&deps, vr as u32));
            }
        }
        o.push_str("    </Derivatives>\n");
    }
    o.push_str("    <InitialUnknowns>\n");
    for (vr, v) in info.variables.iter().enumerate() {
        let initial_unknown = v.initial() == Some(Initial::Calculated)
            && matches!(
                v.causality(),
                Causality::Output | Causality::CalculatedParameter | Causality::Local
            );
        if initial_unknown {
            unknown(&mut o, vr as u32, deps_of(&initial, vr as u32));
        }
    }
    o.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    let guid = guid_of_xml(&o).expect("the generated XML has a guid attribute");
    Ok(o.replacen(" guid=\"\"", &format!(" guid=\"{guid}\""), 1))
}
