//! Reading an SSP 1.0 archive (`SystemStructure.ssd`, `.ssv` parameter sets, FMUs under
//! `resources/`) into a [`System`] of this master, with `roxmltree`.
//!
//! Read: the system's components (FMUs), their parameter bindings (inline or `.ssv`
//! files: Real, Integer, Boolean values), the connections between components, the
//! connections to the system's own connectors (the results a user looks at) and the
//! default experiment. Not read: nested systems, parameter mappings, signal dictionaries.
use std::io::Read;
use std::path::{Path, PathBuf};

use super::instance::Interface;
use super::loader::Fmu;
use super::system::System;

#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// The FMU inside the unpacked archive.
    pub fmu: PathBuf,
    /// (variable, value) from the parameter bindings, in document order.
    pub parameters: Vec<(String, f64)>,
}

#[derive(Debug)]
pub struct Ssp {
    pub name: String,
    pub components: Vec<Component>,
    /// (from, to) as `component.connector`.
    pub connections: Vec<(String, String)>,
    /// (component.connector, system connector name).
    pub exposed: Vec<(String, String)>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// The fixed communication step the archive proposes (OMSimulator's
    /// `oms:FixedStepMaster stepSize` annotation), if it has one [s].
    pub step: Option<f64>,
    _dir: tempfile::TempDir,
}

use super::description::children as elements;

fn number(node: roxmltree::Node, what: &str) -> Result<f64, String> {
    let v = node
        .attribute("value")
        .ok_or_else(|| format!("{what} has no value"))?;
    match node.tag_name().name() {
        "Boolean" => match v {
            "true" | "1" => Ok(1.0),
            "false" | "0" => Ok(0.0),
            _ => Err(format!("{what} = {v:?} is not a Boolean")),
        },
        "Real" | "Integer" => v
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("{what} = {v:?} is not a finite number")),
        other => Err(format!(
            "{what} is a {other}; this master sets Real, Integer and Boolean parameters"
        )),
    }
}

/// The `<ssv:Parameter>`s of a `<ssv:Parameters>` element.
fn parameter_values(
    parameters: roxmltree::Node,
    out: &mut Vec<(String, f64)>,
) -> Result<(), String> {
    for p in elements(parameters, "Parameter") {
        let name = p.attribute("name").ok_or("a Parameter without name")?;
        let value = p
            .children()
            .find(|c| c.is_element())
            .ok_or_else(|| format!("parameter {name} has no value element"))?;
        out.push((
            name.to_string(),
            number(value, &format!("parameter {name}"))?,
        ));
    }
    Ok(())
}

fn read_text(path: &Path) -> Result<String, String> {
    let mut s = String::new();
    std::fs::File::open(path)
        .and_then(|mut f| f.read_to_string(&mut s))
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(s)
}

impl Ssp {
    /// Unpack and read the archive at `path`.
    pub fn read(path: &Path) -> Result<Ssp, String> {
        let dir = super::loader::unpack(path, "origami-ssp-", |_| true)?;
        Ssp::from_folder(dir).map_err(|e| format!("{}: {e}", path.display()))
    }

    fn from_folder(dir: tempfile::TempDir) -> Result<Ssp, String> {
        let root_dir = dir.path().to_path_buf();
        let text = read_text(&root_dir.join("SystemStructure.ssd"))?;
        let doc =
            roxmltree::Document::parse(&text).map_err(|e| format!("SystemStructure.ssd: {e}"))?;
        let root = doc.root_element();
        if root.tag_name().name() != "SystemStructureDescription" {
            return Err("SystemStructure.ssd is not an SSP system structure description".into());
        }
        let system = elements(root, "System")
            .next()
            .ok_or("the SSD has no <ssd:System>")?;
        let mut components = Vec::new();
        if let Some(els) = elements(system, "Elements").next() {
            for c in els.children().filter(|c| c.is_element()) {
                let name = c.attribute("name").ok_or("an element without name")?;
                if c.tag_name().name() != "Component" {
                    return Err(format!(
                        "element {name} is a <{}>: only FMU components are read",
                        c.tag_name().name()
                    ));
                }
                let source = c
                    .attribute("source")
                    .ok_or_else(|| format!("component {name} has no source"))?;
                if source.contains("..") || source.starts_with('/') || source.contains(':') {
                    return Err(format!(
                        "component {name}: source {source:?} must be a path inside the archive"
                    ));
                }
                let mut parameters = Vec::new();
                for bs in elements(c, "ParameterBindings") {
                    for b in elements(bs, "ParameterBinding") {
                        if let Some(src) = b.attribute("source") {
                            if src.contains("..") || src.starts_with('/') || src.contains(':') {
                                return Err(format!("component {name}: parameter file {src:?} must be inside the archive"));
                            }
                            let ssv = read_text(&root_dir.join(src))?;
                            let sdoc = roxmltree::Document::parse(&ssv)
                                .map_err(|e| format!("{src}: {e}"))?;
                            for ps in elements(sdoc.root_element(), "Parameters") {
                                parameter_values(ps, &mut parameters)
                                    .map_err(|e| format!("{src}: {e}"))?;
                            }
                        }
                        for values in elements(b, "ParameterValues") {
                            for set in elements(values, "ParameterSet") {
                                for ps in elements(set, "Parameters") {
                                    parameter_values(ps, &mut parameters)?;
                                }
                            }
                        }
                    }
                }
                components.push(Component {
                    name: name.into(),
                    fmu: root_dir.join(source),
                    parameters,
                });
            }
        }
        let mut connections = Vec::new();
        let mut exposed = Vec::new();
        if let Some(cs) = elements(system, "Connections").next() {
            for c in elements(cs, "Connection") {
                let get = |a: &str| c.attribute(a);
                let (sc, ec) = (
                    get("startConnector").ok_or("a connection without startConnector")?,
                    get("endConnector").ok_or("a connection without endConnector")?,
                );
                match (get("startElement"), get("endElement")) {
                    (Some(s), Some(e)) => connections.push((format!("{s}.{sc}"), format!("{e}.{ec}"))),
                    (Some(s), None) => exposed.push((format!("{s}.{sc}"), ec.to_string())),
                    (None, Some(e)) => {
                        return Err(format!(
                            "{e}.{ec} is fed by the system connector {sc}: a system input this master cannot drive"
                        ))
                    }
                    (None, None) => {}
                }
            }
        }
        let mut start_time = 0.0;
        let mut stop_time = None;
        if let Some(de) = elements(root, "DefaultExperiment").next() {
            let num = |a: &str| -> Result<Option<f64>, String> {
                de.attribute(a)
                    .map(|s| {
                        s.trim()
                            .parse::<f64>()
                            .map_err(|_| format!("DefaultExperiment {a}={s:?}"))
                    })
                    .transpose()
            };
            start_time = num("startTime")?.unwrap_or(0.0);
            stop_time = num("stopTime")?;
        }
        let step = match system
            .descendants()
            .find(|n| n.is_element() && n.tag_name().name() == "FixedStepMaster")
            .and_then(|n| n.attribute("stepSize"))
        {
            None => None,
            Some(s) => match s.trim().parse::<f64>() {
                Ok(h) if h.is_finite() && h > 0.0 => Some(h),
                _ => return Err(format!("FixedStepMaster stepSize={s:?} is not a step > 0")),
            },
        };
        Ok(Ssp {
            name: system.attribute("name").unwrap_or("system").into(),
            components,
            connections,
            exposed,
            start_time,
            stop_time,
            step,
            _dir: dir,
        })
    }

    /// Load the FMU of every component, in order.
    pub fn load_fmus(&self) -> Result<Vec<Fmu>, String> {
        self.components
            .iter()
            .map(|c| Fmu::load(&c.fmu).map_err(|e| format!("component {}: {e}", c.name)))
            .collect()
    }

    /// Instantiate every component (`fmus` from [`Ssp::load_fmus`]) for `interface`, set its
    /// parameters, connect and order: a system ready for [`super::initialize`].
    pub fn system<'a>(&self, fmus: &'a [Fmu], interface: Interface) -> Result<System<'a>, String> {
        let mut sys = System::new();
        for (c, fmu) in self.components.iter().zip(fmus) {
            let inst = fmu.instantiate(&c.name, interface)?;
            for (k, v) in &c.parameters {
                inst.set_number(k, *v)
                    .map_err(|e| format!("component {}: {e}", c.name))?;
            }
            sys.add_fmu(inst);
        }
        for (from, to) in &self.connections {
            sys.connect(from, to)?;
        }
        sys.order()?;
        Ok(sys)
    }
}
