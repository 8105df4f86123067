//! What a master needs from an FMI 2.0 `modelDescription.xml`, read with `roxmltree`.
//!
//! Any FMI 2.0 model description is read, not only this project's: variables with their
//! type, causality, variability and start value, the interfaces with their model
//! identifiers, the default experiment, the continuous states (from `<Derivatives>`) and the
//! output dependencies of `<ModelStructure>` that order the connections of a system.
use std::collections::HashMap;

/// The type element of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub vr: u32,
    /// `parameter`, `calculatedParameter`, `input`, `output`, `local`, `independent`.
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub var_type: VarType,
    /// `declaredType` of the type element.
    pub declared_type: Option<String>,
    /// The `start` attribute as written.
    pub start: Option<String>,
    pub unit: Option<String>,
    /// 1-based index of the variable this one is the derivative of.
    pub derivative_of: Option<usize>,
}

/// A unit of `<UnitDefinitions>`: its name and the attributes of its `<BaseUnit>`.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitDefinition {
    pub name: String,
    pub base_unit: Vec<(String, String)>,
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// One `<Unknown>` of `<ModelStructure>`: the variable (0-based) and, when the attribute is
/// given, the variables (0-based) it depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct Unknown {
    pub index: usize,
    pub dependencies: Option<Vec<usize>>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub n_event_indicators: usize,
    /// modelIdentifier of `<ModelExchange>` / `<CoSimulation>`, when declared.
    pub model_exchange: Option<String>,
    pub co_simulation: Option<String>,
    /// `canHandleVariableCommunicationStepSize` of `<CoSimulation>`.
    pub variable_step: bool,
    pub default_experiment: DefaultExperiment,
    pub units: Vec<UnitDefinition>,
    pub variables: Vec<ScalarVariable>,
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    by_name: HashMap<String, usize>,
}

/// The child elements of `parent` called `tag` (any namespace).
pub(super) fn children<'a, 'i>(
    parent: roxmltree::Node<'a, 'i>,
    tag: &'static str,
) -> impl Iterator<Item = roxmltree::Node<'a, 'i>> {
    parent
        .children()
        .filter(move |c| c.is_element() && c.tag_name().name() == tag)
}

fn attr_f64(node: roxmltree::Node, name: &str) -> Result<Option<f64>, String> {
    node.attribute(name)
        .map(|s| {
            s.trim().parse::<f64>().map_err(|_| {
                format!(
                    "<{}> {name}=\"{s}\" is not a number",
                    node.tag_name().name()
                )
            })
        })
        .transpose()
}

/// `index` and `dependencies` of an `<Unknown>`, converted to 0-based indices.
fn unknown(node: roxmltree::Node, n_vars: usize) -> Result<Unknown, String> {
    let one_based = |s: &str| -> Result<usize, String> {
        match s.parse::<usize>() {
            Ok(i) if (1..=n_vars).contains(&i) => Ok(i - 1),
            _ => Err(format!(
                "<Unknown> refers to variable {s:?}; there are {n_vars} variables"
            )),
        }
    };
    let index = one_based(node.attribute("index").ok_or("<Unknown> without index")?)?;
    let dependencies = node
        .attribute("dependencies")
        .map(|d| d.split_whitespace().map(one_based).collect())
        .transpose()?;
    Ok(Unknown {
        index,
        dependencies,
    })
}

impl ModelDescription {
    /// Parse the text of a `modelDescription.xml`.
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        let doc =
            roxmltree::Document::parse(xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
        let root = doc.root_element();
        if root.tag_name().name() != "fmiModelDescription" {
            return Err(format!(
                "the root element is <{}>, not <fmiModelDescription>",
                root.tag_name().name()
            ));
        }
        let fmi_version = root.attribute("fmiVersion").unwrap_or_default().to_string();
        if fmi_version != "2.0" {
            return Err(format!(
                "fmiVersion=\"{fmi_version}\": this master imports FMI 2.0"
            ));
        }
        let mut md = ModelDescription {
            fmi_version,
            model_name: root.attribute("modelName").unwrap_or_default().into(),
            guid: root
                .attribute("guid")
                .ok_or("<fmiModelDescription> has no guid")?
                .into(),
            n_event_indicators: root
                .attribute("numberOfEventIndicators")
                .map(|s| {
                    s.parse()
                        .map_err(|_| format!("numberOfEventIndicators=\"{s}\""))
                })
                .transpose()?
                .unwrap_or(0),
            model_exchange: None,
            co_simulation: None,
            variable_step: false,
            default_experiment: DefaultExperiment::default(),
            units: Vec::new(),
            variables: Vec::new(),
            outputs: Vec::new(),
            derivatives: Vec::new(),
            by_name: HashMap::new(),
        };
        if let Some(me) = children(root, "ModelExchange").next() {
            md.model_exchange = Some(
                me.attribute("modelIdentifier")
                    .ok_or("<ModelExchange> has no modelIdentifier")?
                    .into(),
            );
        }
        if let Some(cs) = children(root, "CoSimulation").next() {
            md.co_simulation = Some(
                cs.attribute("modelIdentifier")
                    .ok_or("<CoSimulation> has no modelIdentifier")?
                    .into(),
            );
            md.variable_step =
                cs.attribute("canHandleVariableCommunicationStepSize") == Some("true");
        }
        if md.model_exchange.is_none() && md.co_simulation.is_none() {
            return Err(
                "the model description declares neither ModelExchange nor CoSimulation".into(),
            );
        }
        if let Some(de) = children(root, "DefaultExperiment").next() {
            md.default_experiment = DefaultExperiment {
                start_time: attr_f64(de, "startTime")?,
                stop_time: attr_f64(de, "stopTime")?,
                tolerance: attr_f64(de, "tolerance")?,
                step_size: attr_f64(de, "stepSize")?,
            };
        }
        if let Some(defs) = children(root, "UnitDefinitions").next() {
            for u in children(defs, "Unit") {
                md.units.push(UnitDefinition {
                    name: u.attribute("name").ok_or("a <Unit> without name")?.into(),
                    base_unit: children(u, "BaseUnit")
                        .next()
                        .map(|b| {
                            b.attributes()
                                .map(|a| (a.name().to_string(), a.value().to_string()))
                                .collect()
                        })
                        .unwrap_or_default(),
                });
            }
        }
        let vars = children(root, "ModelVariables")
            .next()
            .ok_or("the model description has no <ModelVariables>")?;
        for sv in children(vars, "ScalarVariable") {
            let name = sv
                .attribute("name")
                .ok_or("<ScalarVariable> without name")?;
            let vr_text = sv
                .attribute("valueReference")
                .ok_or_else(|| format!("{name} has no valueReference"))?;
            let vr = vr_text
                .parse()
                .map_err(|_| format!("{name}: valueReference=\"{vr_text}\""))?;
            let ty = sv
                .children()
                .find(|c| c.is_element())
                .ok_or_else(|| format!("{name} has no type element"))?;
            let var_type = match ty.tag_name().name() {
                "Real" => VarType::Real,
                "Integer" => VarType::Integer,
                "Boolean" => VarType::Boolean,
                "String" => VarType::String,
                "Enumeration" => VarType::Enumeration,
                other => return Err(format!("{name} has the unknown type <{other}>")),
            };
            let derivative_of = ty
                .attribute("derivative")
                .map(|s| s.parse().map_err(|_| format!("{name}: derivative=\"{s}\"")))
                .transpose()?;
            if md
                .by_name
                .insert(name.to_string(), md.variables.len())
                .is_some()
            {
                return Err(format!("two variables are named {name}"));
            }
            md.variables.push(ScalarVariable {
                name: name.into(),
                vr,
                causality: sv.attribute("causality").unwrap_or("local").into(),
                variability: sv.attribute("variability").unwrap_or("continuous").into(),
                initial: sv.attribute("initial").map(String::from),
                var_type,
                declared_type: ty.attribute("declaredType").map(String::from),
                start: ty.attribute("start").map(String::from),
                unit: ty.attribute("unit").map(String::from),
                derivative_of,
            });
        }
        let n = md.variables.len();
        if let Some(ms) = children(root, "ModelStructure").next() {
            for (tag, list) in [
                ("Outputs", &mut md.outputs),
                ("Derivatives", &mut md.derivatives),
            ] {
                if let Some(sec) = children(ms, tag).next() {
                    for u in children(sec, "Unknown") {
                        list.push(unknown(u, n)?);
                    }
                }
            }
        }
        for d in &md.derivatives {
            let der = &md.variables[d.index];
            match der.derivative_of {
                Some(s) if (1..=n).contains(&s) => {}
                _ => {
                    return Err(format!(
                        "{} is listed under <Derivatives> but names no state (derivative=)",
                        der.name
                    ))
                }
            }
        }
        Ok(md)
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, String> {
        self.by_name
            .get(name)
            .map(|&i| &self.variables[i])
            .ok_or_else(|| {
                format!(
                    "{} has no variable {name:?}{}",
                    self.model_name,
                    self.did_you_mean(name)
                )
            })
    }

    /// `" (did you mean \"m_G\"?)"` for the variable whose name is closest to `name`
    /// (Jaro-Winkler similarity at least 0.8), else nothing.
    pub fn did_you_mean(&self, name: &str) -> String {
        self.variables
            .iter()
            .map(|v| (strsim::jaro_winkler(name, &v.name), v.name.as_str()))
            .filter(|(s, _)| *s >= 0.8)
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map_or_else(String::new, |(_, n)| format!(" (did you mean {n:?}?)"))
    }

    /// The 0-based index of the variable called `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// The value reference of the Real variable called `name`.
    pub fn real_vr(&self, name: &str) -> Result<u32, String> {
        let v = self.variable(name)?;
        if v.var_type != VarType::Real {
            return Err(format!("{name} is {:?}, not Real", v.var_type));
        }
        Ok(v.vr)
    }

    /// The continuous states (0-based variable indices), in the FMU's state order.
    pub fn states(&self) -> Vec<usize> {
        self.derivatives
            .iter()
            .map(|d| self.variables[d.index].derivative_of.unwrap_or(1) - 1)
            .collect()
    }

    /// The inputs (0-based indices) that output variable `index` depends on: the declared
    /// dependencies restricted to inputs, or every input when none are declared.
    pub fn input_dependencies(&self, index: usize) -> Vec<usize> {
        let is_input = |i: &usize| self.variables[*i].causality == "input";
        match self.outputs.iter().find(|u| u.index == index) {
            Some(Unknown {
                dependencies: Some(d),
                ..
            }) => d.iter().copied().filter(is_input).collect(),
            _ => (0..self.variables.len()).filter(is_input).collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="mi"/>
  <CoSimulation modelIdentifier="mi" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit></UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="3.5" tolerance="1e-6"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output"><Real start="1" unit="m"/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="1"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="2" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="w" valueReference="3" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="4" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed"><Integer start="2"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1" dependencies=""/><Unknown index="5"/></Outputs>
    <Derivatives><Unknown index="2" dependencies="1 3"/></Derivatives>
  </ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn reads_interfaces_states_and_dependencies() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.guid, "{g}");
        assert_eq!(md.n_event_indicators, 1);
        assert_eq!(md.model_exchange.as_deref(), Some("mi"));
        assert!(md.variable_step);
        assert_eq!(md.default_experiment.stop_time, Some(3.5));
        assert_eq!(md.default_experiment.tolerance, Some(1e-6));
        assert_eq!(md.states(), vec![0]);
        assert_eq!(md.real_vr("u").unwrap(), 2);
        assert!(md.real_vr("n").is_err());
        assert_eq!(md.variable("x").unwrap().unit.as_deref(), Some("m"));
        assert_eq!(md.variable("n").unwrap().variability, "fixed");
        assert_eq!(md.units[0].name, "m/s");
        assert_eq!(
            md.units[0].base_unit,
            vec![
                ("m".to_string(), "1".to_string()),
                ("s".into(), "-1".into())
            ]
        );
        // x depends on nothing; y declares nothing, so it depends on every input.
        assert!(md.input_dependencies(0).is_empty());
        assert_eq!(md.input_dependencies(4), vec![2, 3]);
        assert_eq!(md.derivatives[0].dependencies, Some(vec![0, 2]));
    }

    #[test]
    fn refuses_what_it_cannot_use() {
        for (from, to, why) in [
            ("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"", "FMI 2.0"),
            ("guid=\"{g}\"", "", "guid"),
            ("index=\"5\"", "index=\"9\"", "there are 6"),
            ("<Real derivative=\"1\"/>", "<Real/>", "names no state"),
            ("name=\"w\"", "name=\"u\"", "two variables"),
            (
                "valueReference=\"4\"",
                "valueReference=\"four\"",
                "valueReference",
            ),
        ] {
            let e = ModelDescription::parse(&XML.replace(from, to)).unwrap_err();
            assert!(e.contains(why), "{from} -> {to}: {e}");
        }
    }

    #[test]
    fn an_unknown_name_suggests_the_closest_one_when_there_is_one() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.variable("der(x)").unwrap().vr, 1);
        let e = md.variable("der(xx)").unwrap_err();
        assert!(
            e.ends_with("has no variable \"der(xx)\" (did you mean \"der(x)\"?)"),
            "{e}"
        );
        let e = md.variable("temperature").unwrap_err();
        assert!(!e.contains("did you mean"), "{e}");
    }
}
