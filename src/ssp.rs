//! SSP 1.0 archives (System Structure and Parameterization) of the coupled systems of issue 8:
//! the robot, the SMA heater and the steering controller, wired by name.
//!
//! A system is data ([`SystemSpec`]): components (an instance name and the model identifier of
//! an FMU in `target/fmu/`), connections written `"element.variable"` (a component's variable)
//! or `"name"` (a connector of the system itself), extra outputs to record, parameter values and
//! the default experiment. [`write_ssp`] reads each FMU's `modelDescription.xml`, checks every
//! name, causality, type and unit against it, and writes `<out>/<name>.ssp`:
//!
//! * `SystemStructure.ssd`: SSP 1.0 (`ssd`, `ssc`, `ssv`, `ssm` namespaces), one top-level
//!   `ssd:System` with the components (`source="resources/<component>/<id>.fmu"`, `implementation=
//!   "CoSimulation"`), their connectors, the system connectors, the connections, the units the
//!   connectors use, a `DefaultExperiment`, and the OMSimulator vendor annotation
//!   (`ssc:Annotation type="org.openmodelica"` holding `oms:SimulationInformation` with a
//!   `FixedStepMaster`, as OMSimulator writes it for a weakly coupled system; without it
//!   OMSimulator does not import a plain SSD);
//! * `resources/<component>/<id>.fmu`, the FMU configured with the component's values (or
//!   `resources/<id>.fmu`, shared, for components the system sets nothing of);
//! * `resources/<component>.ssv`: the parameter values of a component as an SSP 1.0 parameter
//!   set, bound to it by an `ssd:ParameterBinding`;
//! * `resources/<file>` for any extra file of the spec (e.g. the current profile of the open
//!   loop as CSV, for masters that feed system inputs themselves).
//!
//! What the masters of this project do with it (fmpy 0.3.32, fmu-manipulation-toolbox 2.0;
//! `tests/python/test_systems.py` has the details):
//!
//! * A component's connectors are the variables that appear in a connection, plus the extra
//!   outputs. An input of a component that is not connected is **not** declared: fmpy's
//!   `get_connections` pairs a declared but unconnected input with the source of the previous
//!   input (a stale loop variable), so such an input would be silently fed a wrong signal.
//!   Parameters are not declared as connectors either: fmpy would record them as a column of
//!   0.0 (it only ever updates input and output connectors). They are set by the `.ssv`.
//! * FMI Enumeration parameters are written as `ssv:Integer` (the enumeration's integer
//!   value): fmpy converts the value with `int()` and OMSimulator sets Enumerations through
//!   their integer; an `ssv:Enumeration` would need the item name and an `ssd:Enumerations`
//!   table.
//! * Neither fmpy nor fmucontainer applies the `.ssv` bindings; the configured copies make
//!   that harmless (OMSimulator and the project's runner apply them: the same values).
//! * fmpy's `simulate_ssp` starts every connector at 0.0 and reads no output before the first
//!   step, so the robot would be given T_A = 0 K: no wiring avoids that. Every component of
//!   the project's systems therefore has `invalid_inputs = hold` in its `.ssv`: the first step
//!   runs on the inputs' start values (288 K, the heater's initial temperature), with a
//!   logged warning, which is what a master that propagates the connections at
//!   initialization (fmucontainer, the project's runner) gives.
//! * The open loop's currents come from a source FMU, `CurrentProfile.fmu` (SSP 1.0 has no
//!   signal source of its own): the archive is self-contained and every master runs it.
//! * A component the system sets values of is a configured copy of its FMU,
//!   `resources/<component>/<id>.fmu` ([`configured_fmu`]): its model description and its
//!   binary start from those values, so masters that ignore the `.ssv` bindings (fmpy's
//!   `simulate_ssp`, fmucontainer) run the system as designed.
//!
//! The XML is written with plain string formatting; every attribute value is escaped.
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::io::{Read as _, Write as _};
use std::path::{Path, PathBuf};

/// SSP 1.0 namespace of the system structure description.
pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// SSP 1.0 namespace of the common definitions.
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// SSP 1.0 namespace of parameter values.
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// SSP 1.0 namespace of parameter mappings.
pub const NS_SSM: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterMapping";
/// The namespace OMSimulator uses for its annotations (as in OMSimulator's own exports).
pub const NS_OMS: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

// ---------------------------------------------------------------------------------------------
// What an FMU offers, read from its modelDescription.xml.

/// The type of an FMI 2.0 scalar variable.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum VarType {
    /// `Real`, with its unit if it has one.
    Real { unit: Option<String> },
    /// `Integer`.
    Integer,
    /// `Boolean`.
    Boolean,
    /// `String`.
    String,
    /// `Enumeration` of a declared type.
    Enumeration { declared_type: String },
}

impl VarType {
    fn kind_name(&self) -> &'static str {
        match self {
            VarType::Real { .. } => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration { .. } => "Enumeration",
        }
    }
}

/// One scalar variable of an FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct FmuVariable {
    pub name: String,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub ty: VarType,
}

/// A unit definition: its name and the attributes of its `BaseUnit` (kg, m, s, ... factor,
/// offset), the same in FMI 2.0 and SSP 1.0.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitDef {
    pub name: String,
    pub base_unit: Vec<(String, String)>,
}

/// What the SSP writer needs to know about an FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct FmuInfo {
    pub model_name: String,
    pub guid: String,
    /// `modelIdentifier` of the Co-Simulation interface, if the FMU has one.
    pub cs_identifier: Option<String>,
    pub variables: Vec<FmuVariable>,
    pub units: Vec<UnitDef>,
}

impl FmuInfo {
    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&FmuVariable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// What the SSP writer needs from a model description (read by the master's reader).
pub fn parse_model_description(xml: &str) -> Result<FmuInfo, String> {
    use crate::master::VarType as T;
    let md = crate::master::ModelDescription::parse(xml)?;
    Ok(FmuInfo {
        model_name: md.model_name,
        guid: md.guid,
        cs_identifier: md.co_simulation,
        variables: md
            .variables
            .into_iter()
            .map(|v| FmuVariable {
                name: v.name,
                causality: v.causality,
                variability: v.variability,
                initial: v.initial,
                ty: match v.var_type {
                    T::Real => VarType::Real { unit: v.unit },
                    T::Integer => VarType::Integer,
                    T::Boolean => VarType::Boolean,
                    T::String => VarType::String,
                    T::Enumeration => VarType::Enumeration {
                        declared_type: v.declared_type.unwrap_or_default(),
                    },
                },
            })
            .collect(),
        units: md
            .units
            .into_iter()
            .map(|u| UnitDef {
                name: u.name,
                base_unit: u.base_unit,
            })
            .collect(),
    })
}

/// Read `modelDescription.xml` from an FMU archive.
pub fn read_fmu_info(fmu: &Path) -> Result<FmuInfo, String> {
    let file =
        std::fs::File::open(fmu).map_err(|e| format!("cannot open {}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file)
        .map_err(|e| format!("{} is not a zip archive: {e}", fmu.display()))?;
    let mut entry = zip
        .by_name("modelDescription.xml")
        .map_err(|e| format!("{} has no modelDescription.xml: {e}", fmu.display()))?;
    let mut xml = String::new();
    entry
        .read_to_string(&mut xml)
        .map_err(|e| format!("cannot read modelDescription.xml of {}: {e}", fmu.display()))?;
    parse_model_description(&xml).map_err(|e| format!("{}: {e}", fmu.display()))
}

// ---------------------------------------------------------------------------------------------
// The description of a system, as data.

/// A component: an instance name in the system and the model identifier of its FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct ComponentSpec {
    pub name: String,
    pub fmu: String,
}

/// A system to write as an SSP archive. Build it with the chained methods.
#[derive(Clone, Debug, PartialEq)]
pub struct SystemSpec {
    pub name: String,
    pub description: String,
    pub components: Vec<ComponentSpec>,
    /// `(start, end)`: `"element.variable"` or a system connector `"name"`.
    pub connections: Vec<(String, String)>,
    /// Outputs of components declared as connectors without a connection (`"element.variable"`),
    /// so that fmpy records them.
    pub recorded: Vec<String>,
    /// `(component, variable, value)`: written to `resources/<component>.ssv`.
    pub parameters: Vec<(String, String, String)>,
    /// Extra files of the archive, stored under `resources/`.
    pub files: Vec<(String, Vec<u8>)>,
    pub start_time: f64,
    pub stop_time: f64,
    /// The fixed communication step proposed to masters (OMSimulator's `FixedStepMaster`).
    pub step_size: f64,
}

impl SystemSpec {
    /// An empty system from 0 to `stop_time` with communication step `step_size`.
    pub fn new(name: &str, description: &str, stop_time: f64, step_size: f64) -> Self {
        SystemSpec {
            name: name.into(),
            description: description.into(),
            components: Vec::new(),
            connections: Vec::new(),
            recorded: Vec::new(),
            parameters: Vec::new(),
            files: Vec::new(),
            start_time: 0.0,
            stop_time,
            step_size,
        }
    }

    /// Add component `name` made of the FMU with model identifier `fmu`.
    pub fn component(mut self, name: &str, fmu: &str) -> Self {
        self.components.push(ComponentSpec {
            name: name.into(),
            fmu: fmu.into(),
        });
        self
    }

    /// Connect `start` to `end` (see [`SystemSpec::connections`]).
    pub fn connect(mut self, start: &str, end: &str) -> Self {
        self.connections.push((start.into(), end.into()));
        self
    }

    /// Connect `element.variable` to `element2.variable` for each variable (same names).
    pub fn connect_same(mut self, from: &str, to: &str, variables: &[&str]) -> Self {
        for v in variables {
            self.connections
                .push((format!("{from}.{v}"), format!("{to}.{v}")));
        }
        self
    }

    /// Expose `element.variable` as system output connector `variable` for each variable.
    pub fn expose(mut self, element: &str, variables: &[&str]) -> Self {
        for v in variables {
            self.connections
                .push((format!("{element}.{v}"), (*v).to_string()));
        }
        self
    }

    /// Declare outputs of `element` as connectors (recorded by fmpy), unconnected.
    pub fn record(mut self, element: &str, variables: &[&str]) -> Self {
        for v in variables {
            self.recorded.push(format!("{element}.{v}"));
        }
        self
    }

    /// Set parameters (or start values) of `component`: `(variable, value)`.
    pub fn set(mut self, component: &str, values: &[(&str, &str)]) -> Self {
        for (k, v) in values {
            self.parameters
                .push((component.into(), (*k).into(), (*v).into()));
        }
        self
    }

    /// `invalid_inputs = hold` for every component so far: a master that hands an input a
    /// placeholder before the first step (fmpy's `simulate_ssp` sets every connector to 0.0)
    /// gets that step run on the input's start value and a logged warning, not an error.
    pub fn hold_invalid_inputs(self) -> Self {
        let names: Vec<String> = self.components.iter().map(|c| c.name.clone()).collect();
        names.iter().fold(self, |spec, c| {
            spec.set(c, &[(crate::fmu::INVALID_INPUTS_NAME, HOLD)])
        })
    }

    /// Add `resources/<name>` to the archive.
    pub fn file(mut self, name: &str, content: Vec<u8>) -> Self {
        self.files.push((name.into(), content));
        self
    }

    /// The model identifiers of the FMUs the system uses, each once, in order.
    pub fn fmus(&self) -> Vec<String> {
        let mut seen = BTreeSet::new();
        self.components
            .iter()
            .filter(|c| seen.insert(c.fmu.clone()))
            .map(|c| c.fmu.clone())
            .collect()
    }
}

// ---------------------------------------------------------------------------------------------
// Resolution: every name checked against the FMUs.

/// Kind of an SSD connector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Input,
    Output,
    Parameter,
}

impl Kind {
    fn as_str(self) -> &'static str {
        match self {
            Kind::Input => "input",
            Kind::Output => "output",
            Kind::Parameter => "parameter",
        }
    }
}

/// A connector of the SSD.
#[derive(Clone, Debug, PartialEq)]
pub struct Connector {
    pub name: String,
    pub kind: Kind,
    pub ty: VarType,
}

/// A parameter value with the FMU type it was checked against.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64, Option<String>),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// A component with its declared connectors and parameter values.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedComponent {
    pub name: String,
    pub fmu: String,
    pub connectors: Vec<Connector>,
    pub parameters: Vec<(String, Value)>,
}

/// One SSD connection; `None` is the system itself.
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub start_element: Option<String>,
    pub start_connector: String,
    pub end_element: Option<String>,
    pub end_connector: String,
}

/// A system whose names, causalities, types and units have been checked against its FMUs.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedSystem {
    pub spec: SystemSpec,
    pub connectors: Vec<Connector>,
    pub components: Vec<ResolvedComponent>,
    pub connections: Vec<Connection>,
    /// The units the connectors use, from the FMUs' unit definitions.
    pub units: Vec<UnitDef>,
}

fn valid_name(s: &str) -> bool {
    !s.is_empty() && !s.contains('.') && !s.chars().any(char::is_whitespace)
}

/// Split `"element.variable"` when `element` is a component; otherwise a system connector.
fn endpoint<'a>(spec: &SystemSpec, s: &'a str) -> Result<(Option<usize>, &'a str), String> {
    if let Some((head, tail)) = s.split_once('.') {
        if let Some(i) = spec.components.iter().position(|c| c.name == head) {
            return Ok((Some(i), tail));
        }
        return Err(format!(
            "{s:?}: no component {head:?} in system {} (a system connector has no dot)",
            spec.name
        ));
    }
    if valid_name(s) {
        Ok((None, s))
    } else {
        Err(format!("{s:?} is not a valid connector name"))
    }
}

fn parse_value(component: &str, v: &FmuVariable, text: &str) -> Result<Value, String> {
    let bad = |what: &str| {
        format!(
            "{component}.{} = {text:?}: not {what} (the FMU declares it {})",
            v.name,
            v.ty.kind_name()
        )
    };
    match &v.ty {
        VarType::Real { unit } => {
            let x: f64 = text.trim().parse().map_err(|_| bad("a number"))?;
            if !x.is_finite() {
                return Err(bad("a finite number"));
            }
            Ok(Value::Real(x, unit.clone()))
        }
        VarType::Integer | VarType::Enumeration { .. } => text
            .trim()
            .parse()
            .map(Value::Integer)
            .map_err(|_| bad("an integer")),
        VarType::Boolean => match text.trim() {
            "true" | "1" => Ok(Value::Boolean(true)),
            "false" | "0" => Ok(Value::Boolean(false)),
            _ => Err(bad("true or false")),
        },
        VarType::String => Ok(Value::String(text.into())),
    }
}

/// Check `spec` against the FMUs (`fmus[model identifier]`) and derive its connectors.
pub fn resolve(
    spec: &SystemSpec,
    fmus: &BTreeMap<String, FmuInfo>,
) -> Result<ResolvedSystem, String> {
    let sys = &spec.name;
    let err = |m: String| format!("system {sys}: {m}");
    if !valid_name(sys) {
        return Err(err("invalid system name".into()));
    }
    if !(spec.start_time.is_finite() && spec.stop_time > spec.start_time) {
        return Err(err("stop_time must be after start_time".into()));
    }
    if !(spec.step_size > 0.0 && spec.step_size.is_finite()) {
        return Err(err("step_size must be > 0".into()));
    }
    if spec.components.is_empty() {
        return Err(err("no components".into()));
    }
    let mut infos = Vec::new();
    for (i, c) in spec.components.iter().enumerate() {
        if !valid_name(&c.name) {
            return Err(err(format!("invalid component name {:?}", c.name)));
        }
        if spec.components[..i].iter().any(|d| d.name == c.name) {
            return Err(err(format!("two components named {}", c.name)));
        }
        let info = fmus
            .get(&c.fmu)
            .ok_or_else(|| err(format!("no FMU {} for component {}", c.fmu, c.name)))?;
        if info.cs_identifier.is_none() {
            return Err(err(format!(
                "{}.fmu has no Co-Simulation interface (fmpy's SSP master and fmucontainer \
                 need one)",
                c.fmu
            )));
        }
        infos.push(info);
    }
    let var = |i: usize, name: &str| -> Result<&FmuVariable, String> {
        infos[i].variable(name).ok_or_else(|| {
            err(format!(
                "{}.fmu (component {}) has no variable {name:?}",
                spec.components[i].fmu, spec.components[i].name
            ))
        })
    };

    // Component connectors, in the order of the FMU's variables: inputs, then outputs.
    let mut used: Vec<BTreeSet<String>> = vec![BTreeSet::new(); spec.components.len()];
    let mut system: Vec<Connector> = Vec::new();
    let mut fed: BTreeSet<(Option<usize>, String)> = BTreeSet::new();
    let mut connections = Vec::new();
    for (start, end) in &spec.connections {
        let (se, sc) = endpoint(spec, start)?;
        let (ee, ec) = endpoint(spec, end)?;
        let ty = match (se, ee) {
            (None, None) => {
                return Err(err(format!(
                    "{start} -> {end}: a connection between two system connectors"
                )))
            }
            (Some(i), _) => {
                let v = var(i, sc)?;
                if v.causality != "output" {
                    return Err(err(format!(
                        "{start} -> {end}: {start} is not an output (causality {})",
                        v.causality
                    )));
                }
                used[i].insert(sc.to_string());
                v.ty.clone()
            }
            (None, Some(j)) => var(j, ec)?.ty.clone(),
        };
        if let Some(j) = ee {
            let v = var(j, ec)?;
            if v.causality != "input" {
                return Err(err(format!(
                    "{start} -> {end}: {end} is not an input (causality {})",
                    v.causality
                )));
            }
            if v.ty != ty {
                return Err(err(format!(
                    "{start} -> {end}: types or units differ ({:?} vs {:?}; the masters do not \
                     convert units)",
                    ty, v.ty
                )));
            }
            used[j].insert(ec.to_string());
        }
        if !fed.insert((ee, ec.to_string())) {
            return Err(err(format!("{end} is fed by two connections")));
        }
        for (element, name, kind) in [(se, sc, Kind::Input), (ee, ec, Kind::Output)] {
            if element.is_some() {
                continue;
            }
            match system.iter().find(|c| c.name == name) {
                Some(c) if c.kind != kind => {
                    return Err(err(format!(
                        "system connector {name} is used as both input and output"
                    )))
                }
                Some(c) if c.ty != ty => {
                    return Err(err(format!(
                        "system connector {name} connects different types or units"
                    )))
                }
                Some(_) => {}
                None => system.push(Connector {
                    name: name.to_string(),
                    kind,
                    ty: ty.clone(),
                }),
            }
        }
        connections.push(Connection {
            start_element: se.map(|i| spec.components[i].name.clone()),
            start_connector: sc.to_string(),
            end_element: ee.map(|j| spec.components[j].name.clone()),
            end_connector: ec.to_string(),
        });
    }
    for r in &spec.recorded {
        match endpoint(spec, r)? {
            (Some(i), name) => {
                let v = var(i, name)?;
                if v.causality != "output" {
                    return Err(err(format!("recorded {r} is not an output")));
                }
                used[i].insert(name.to_string());
            }
            (None, _) => return Err(err(format!("recorded {r:?} must be element.variable"))),
        }
    }

    let mut components = Vec::new();
    for (i, c) in spec.components.iter().enumerate() {
        let mut connectors = Vec::new();
        for causality in ["input", "output"] {
            for v in &infos[i].variables {
                if v.causality == causality && used[i].contains(&v.name) {
                    connectors.push(Connector {
                        name: v.name.clone(),
                        kind: if causality == "input" {
                            Kind::Input
                        } else {
                            Kind::Output
                        },
                        ty: v.ty.clone(),
                    });
                }
            }
        }
        let mut parameters: Vec<(String, Value)> = Vec::new();
        for (comp, name, text) in spec.parameters.iter().filter(|p| p.0 == c.name) {
            let v = var(i, name)?;
            let settable = v.variability != "constant"
                && (v.causality == "parameter"
                    || v.causality == "input"
                    || matches!(v.initial.as_deref(), Some("exact" | "approx")));
            if !settable {
                return Err(err(format!(
                    "{comp}.{name} cannot be set before initialization (causality {}, \
                     variability {}, initial {:?})",
                    v.causality, v.variability, v.initial
                )));
            }
            if parameters.iter().any(|(n, _)| n == name) {
                return Err(err(format!("{comp}.{name} is set twice")));
            }
            parameters.push((name.clone(), parse_value(comp, v, text)?));
        }
        components.push(ResolvedComponent {
            name: c.name.clone(),
            fmu: c.fmu.clone(),
            connectors,
            parameters,
        });
    }
    for (comp, name, _) in &spec.parameters {
        if !spec.components.iter().any(|c| &c.name == comp) {
            return Err(err(format!("parameter {comp}.{name}: no component {comp}")));
        }
    }
    for (name, _) in &spec.files {
        if name.is_empty() || name.contains('/') || name.contains('\\') || name.ends_with(".fmu") {
            return Err(err(format!("invalid resource file name {name:?}")));
        }
    }

    // Units of the connectors, defined once, from the FMU that uses them.
    let mut units: Vec<UnitDef> = Vec::new();
    let all = components
        .iter()
        .zip(&infos)
        .flat_map(|(c, info)| c.connectors.iter().map(move |k| (k, *info)))
        .chain(system.iter().map(|k| (k, infos[0])));
    for (k, info) in all {
        if let VarType::Real { unit: Some(u) } = &k.ty {
            if units.iter().any(|d| &d.name == u) {
                continue;
            }
            let def = info
                .units
                .iter()
                .chain(infos.iter().flat_map(|i| i.units.iter()))
                .find(|d| &d.name == u)
                .ok_or_else(|| err(format!("unit {u} is not defined by any FMU")))?;
            units.push(def.clone());
        }
    }

    Ok(ResolvedSystem {
        spec: spec.clone(),
        connectors: system,
        components,
        connections,
        units,
    })
}

// ---------------------------------------------------------------------------------------------
// XML.

/// Escape text for an XML attribute value (or text node).
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' => out.push_str("&#9;"),
            c => out.push(c),
        }
    }
    out
}

/// A finite `f64` as an `xs:double` that reads back to the same value.
fn real(x: f64) -> String {
    format!("{x:?}")
}

fn type_element(ty: &VarType) -> String {
    match ty {
        VarType::Real { unit: Some(u) } => format!("<ssc:Real unit=\"{}\"/>", escape(u)),
        VarType::Real { unit: None } => "<ssc:Real/>".into(),
        VarType::Integer => "<ssc:Integer/>".into(),
        VarType::Boolean => "<ssc:Boolean/>".into(),
        VarType::String => "<ssc:String/>".into(),
        // Declaring the enumeration would need an ssd:Enumerations table; the project's
        // systems expose none, and an untyped connector takes its type from the FMU.
        VarType::Enumeration { .. } => String::new(),
    }
}

fn connectors_xml(out: &mut String, indent: &str, connectors: &[Connector]) {
    if connectors.is_empty() {
        return;
    }
    let _ = writeln!(out, "{indent}<ssd:Connectors>");
    for c in connectors {
        let _ = writeln!(
            out,
            "{indent}  <ssd:Connector name=\"{}\" kind=\"{}\">{}</ssd:Connector>",
            escape(&c.name),
            c.kind.as_str(),
            type_element(&c.ty)
        );
    }
    let _ = writeln!(out, "{indent}</ssd:Connectors>");
}

fn units_xml(out: &mut String, indent: &str, tag: &str, units: &[UnitDef]) {
    if units.is_empty() {
        return;
    }
    let _ = writeln!(out, "{indent}<{tag}:Units>");
    for u in units {
        let attrs: String = u
            .base_unit
            .iter()
            .map(|(k, v)| format!(" {}=\"{}\"", escape(k), escape(v)))
            .collect();
        let _ = writeln!(
            out,
            "{indent}  <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>",
            escape(&u.name)
        );
    }
    let _ = writeln!(out, "{indent}</{tag}:Units>");
}

/// Path of a component's parameter set inside the archive.
pub fn ssv_path(component: &str) -> String {
    format!("resources/{component}.ssv")
}

/// Path of an FMU inside the archive.
pub fn fmu_path(identifier: &str) -> String {
    format!("resources/{identifier}.fmu")
}

/// Path of a component's FMU inside the archive: its own configured copy
/// (`resources/<component>/<id>.fmu`, see [`configured_fmu`]) when the system sets some of its
/// values, else the FMU shared by every component made of it.
pub fn component_fmu_path(c: &ResolvedComponent) -> String {
    if c.parameters.is_empty() {
        fmu_path(&c.fmu)
    } else {
        format!("resources/{}/{}.fmu", c.name, c.fmu)
    }
}

/// The text of a value as a start attribute and as a line of the start file.
fn value_text(v: &Value) -> String {
    match v {
        Value::Real(x, _) => real(*x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => s.clone(),
    }
}

/// `xml` (a modelDescription.xml) with the `start` attribute of each named variable replaced.
pub fn with_start_values(xml: &str, values: &[(String, String)]) -> Result<String, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
    let mut edits = Vec::new();
    for (name, value) in values {
        let sv = doc
            .descendants()
            .find(|n| n.has_tag_name("ScalarVariable") && n.attribute("name") == Some(name))
            .ok_or_else(|| format!("the model description has no variable {name}"))?;
        let attr = sv
            .children()
            .filter(|n| n.is_element())
            .find_map(|t| t.attributes().find(|a| a.name() == "start"))
            .ok_or_else(|| format!("{name} has no start value to configure"))?;
        edits.push((attr.range_value(), escape(value)));
    }
    edits.sort_by_key(|(r, _)| std::cmp::Reverse(r.start));
    let mut out = xml.to_string();
    for (range, text) in edits {
        out.replace_range(range, &text);
    }
    Ok(out)
}

/// A configured copy of the FMU archive `bytes` for one component: its
/// `modelDescription.xml` starts from `values` (name, value text), and so does its binary,
/// which reads them from `resources/start_values.txt` (`crate::fmi2::start_file`). Masters
/// that apply the archive's parameter bindings set the same values again; masters that do not
/// (fmpy's `simulate_ssp`, fmucontainer) still run the system as designed.
pub fn configured_fmu(bytes: &[u8], values: &[(String, String)]) -> Result<Vec<u8>, String> {
    use crate::fmi2::start_file::{write, START_FILE};
    let err = |e: &dyn std::fmt::Display| format!("configuring an FMU: {e}");
    let mut zin = zip::ZipArchive::new(std::io::Cursor::new(bytes)).map_err(|e| err(&e))?;
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let start_entry = format!("resources/{START_FILE}");
    let mut has_resources = false;
    for k in 0..zin.len() {
        let mut f = zin.by_index(k).map_err(|e| err(&e))?;
        let name = f.name().to_string();
        if name == start_entry {
            return Err(err(&format!("the FMU is configured already ({name})")));
        }
        has_resources |= name.starts_with("resources/");
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(f.compression())
            .unix_permissions(0o644);
        if f.is_dir() {
            out.add_directory(name.as_str(), options)
                .map_err(|e| err(&e))?;
            continue;
        }
        let mut data = Vec::new();
        f.read_to_end(&mut data).map_err(|e| err(&e))?;
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(data).map_err(|e| err(&e))?;
            data = with_start_values(&xml, values)?.into_bytes();
        }
        out.start_file(name.as_str(), options)
            .map_err(|e| err(&e))?;
        out.write_all(&data).map_err(|e| err(&e))?;
    }
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    if !has_resources {
        out.add_directory("resources/", options)
            .map_err(|e| err(&e))?;
    }
    let refs: Vec<(&str, &str)> = values
        .iter()
        .map(|(k, v)| (k.as_str(), v.as_str()))
        .collect();
    out.start_file(start_entry.as_str(), options)
        .map_err(|e| err(&e))?;
    out.write_all(write(&refs).as_bytes())
        .map_err(|e| err(&e))?;
    Ok(out.finish().map_err(|e| err(&e))?.into_inner())
}

/// `SystemStructure.ssd` of a resolved system.
pub fn ssd_xml(sys: &ResolvedSystem) -> String {
    let spec = &sys.spec;
    let mut o = String::new();
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        o,
        "<ssd:SystemStructureDescription xmlns:ssc=\"{NS_SSC}\" xmlns:ssd=\"{NS_SSD}\" \
         xmlns:ssv=\"{NS_SSV}\" xmlns:ssm=\"{NS_SSM}\" xmlns:oms=\"{NS_OMS}\" version=\"1.0\" \
         name=\"{}\" generationTool=\"origami_robot build-systems\">",
        escape(&spec.name)
    );
    let _ = writeln!(
        o,
        "  <ssd:System name=\"{}\" description=\"{}\">",
        escape(&spec.name),
        escape(&spec.description)
    );
    connectors_xml(&mut o, "    ", &sys.connectors);
    let _ = writeln!(o, "    <ssd:Elements>");
    for c in &sys.components {
        let _ = writeln!(
            o,
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" \
             source=\"{}\" implementation=\"CoSimulation\">",
            escape(&c.name),
            escape(&component_fmu_path(c))
        );
        connectors_xml(&mut o, "        ", &c.connectors);
        if !c.parameters.is_empty() {
            let _ = writeln!(o, "        <ssd:ParameterBindings>");
            let _ = writeln!(
                o,
                "          <ssd:ParameterBinding source=\"{}\"/>",
                escape(&ssv_path(&c.name))
            );
            let _ = writeln!(o, "        </ssd:ParameterBindings>");
        }
        let _ = writeln!(o, "      </ssd:Component>");
    }
    let _ = writeln!(o, "    </ssd:Elements>");
    if !sys.connections.is_empty() {
        let _ = writeln!(o, "    <ssd:Connections>");
        for k in &sys.connections {
            let mut attrs = String::new();
            if let Some(e) = &k.start_element {
                let _ = write!(attrs, " startElement=\"{}\"", escape(e));
            }
            let _ = write!(attrs, " startConnector=\"{}\"", escape(&k.start_connector));
            if let Some(e) = &k.end_element {
                let _ = write!(attrs, " endElement=\"{}\"", escape(e));
            }
            let _ = write!(attrs, " endConnector=\"{}\"", escape(&k.end_connector));
            let _ = writeln!(o, "      <ssd:Connection{attrs}/>");
        }
        let _ = writeln!(o, "    </ssd:Connections>");
    }
    // OMSimulator: a weakly coupled (Co-Simulation) system with its fixed-step master.
    let _ = writeln!(o, "    <ssd:Annotations>");
    let _ = writeln!(o, "      <ssc:Annotation type=\"org.openmodelica\">");
    let _ = writeln!(o, "        <oms:Annotations>");
    let _ = writeln!(o, "          <oms:SimulationInformation>");
    let _ = writeln!(
        o,
        "            <oms:FixedStepMaster description=\"oms-ma\" stepSize=\"{}\" \
         relativeTolerance=\"1e-6\"/>",
        real(spec.step_size)
    );
    let _ = writeln!(o, "          </oms:SimulationInformation>");
    let _ = writeln!(o, "        </oms:Annotations>");
    let _ = writeln!(o, "      </ssc:Annotation>");
    let _ = writeln!(o, "    </ssd:Annotations>");
    let _ = writeln!(o, "  </ssd:System>");
    units_xml(&mut o, "  ", "ssd", &sys.units);
    let _ = writeln!(
        o,
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">",
        real(spec.start_time),
        real(spec.stop_time)
    );
    let _ = writeln!(o, "    <ssd:Annotations>");
    let _ = writeln!(o, "      <ssc:Annotation type=\"org.openmodelica\">");
    let _ = writeln!(o, "        <oms:Annotations>");
    let _ = writeln!(
        o,
        "          <oms:SimulationInformation resultFile=\"{}_res.mat\" \
         loggingInterval=\"{}\" bufferSize=\"10\"/>",
        escape(&spec.name),
        real(spec.step_size)
    );
    let _ = writeln!(o, "        </oms:Annotations>");
    let _ = writeln!(o, "      </ssc:Annotation>");
    let _ = writeln!(o, "    </ssd:Annotations>");
    let _ = writeln!(o, "  </ssd:DefaultExperiment>");
    let _ = writeln!(o, "</ssd:SystemStructureDescription>");
    o
}

/// The `.ssv` parameter set of a component.
pub fn ssv_xml(sys: &ResolvedSystem, component: &ResolvedComponent) -> String {
    let mut o = String::new();
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        o,
        "<ssv:ParameterSet xmlns:ssc=\"{NS_SSC}\" xmlns:ssv=\"{NS_SSV}\" version=\"1.0\" \
         name=\"{}\">",
        escape(&component.name)
    );
    let _ = writeln!(o, "  <ssv:Parameters>");
    let mut units = Vec::new();
    for (name, value) in &component.parameters {
        let v = match value {
            Value::Real(x, Some(u)) => {
                if let Some(d) = sys.units.iter().find(|d| &d.name == u) {
                    if !units.contains(d) {
                        units.push(d.clone());
                    }
                    format!("<ssv:Real value=\"{}\" unit=\"{}\"/>", real(*x), escape(u))
                } else {
                    // A unit no connector uses: leave it to the FMU (the value is in its unit).
                    format!("<ssv:Real value=\"{}\"/>", real(*x))
                }
            }
            Value::Real(x, None) => format!("<ssv:Real value=\"{}\"/>", real(*x)),
            Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
            Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
            Value::String(s) => format!("<ssv:String value=\"{}\"/>", escape(s)),
        };
        let _ = writeln!(
            o,
            "    <ssv:Parameter name=\"{}\">{v}</ssv:Parameter>",
            escape(name)
        );
    }
    let _ = writeln!(o, "  </ssv:Parameters>");
    units_xml(&mut o, "  ", "ssv", &units);
    let _ = writeln!(o, "</ssv:ParameterSet>");
    o
}

// ---------------------------------------------------------------------------------------------
// The archive.

fn write_zip(path: &Path, files: &[(String, &[u8], bool)]) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("cannot write {}: {e}", path.display());
    let file = std::fs::File::create(path).map_err(|e| err(&e))?;
    let mut zip = zip::ZipWriter::new(file);
    for (name, data, deflate) in files {
        let method = if *deflate {
            zip::CompressionMethod::Deflated
        } else {
            zip::CompressionMethod::Stored
        };
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(method)
            .unix_permissions(0o644);
        zip.start_file(name.as_str(), options)
            .map_err(|e| err(&e))?;
        zip.write_all(data).map_err(|e| err(&e))?;
    }
    zip.finish().map_err(|e| err(&e))?;
    Ok(())
}

/// The FMUs a system needs, read from `fmu_dir/<id>.fmu`: their bytes and descriptions.
pub fn load_fmus(
    spec: &SystemSpec,
    fmu_dir: &Path,
) -> Result<BTreeMap<String, (PathBuf, FmuInfo)>, String> {
    let mut out = BTreeMap::new();
    for id in spec.fmus() {
        let path = fmu_dir.join(format!("{id}.fmu"));
        if !path.is_file() {
            return Err(format!(
                "{} not found (system {} needs it): build the FMUs first with \
                 `cargo run --release --bin build-fmu`",
                path.display(),
                spec.name
            ));
        }
        let info = read_fmu_info(&path)?;
        out.insert(id, (path, info));
    }
    Ok(out)
}

/// Write `out_dir/<name>.ssp` for `spec` from the FMUs in `fmu_dir`; returns its path.
pub fn write_ssp(spec: &SystemSpec, fmu_dir: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let fmus = load_fmus(spec, fmu_dir)?;
    let infos: BTreeMap<String, FmuInfo> = fmus
        .iter()
        .map(|(k, (_, info))| (k.clone(), info.clone()))
        .collect();
    let sys = resolve(spec, &infos)?;
    let ssd = ssd_xml(&sys);
    let mut files: Vec<(String, Vec<u8>, bool)> =
        vec![("SystemStructure.ssd".into(), ssd.into_bytes(), true)];
    for (id, (path, _)) in &fmus {
        let bytes =
            std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        for c in sys.components.iter().filter(|c| &c.fmu == id) {
            if !c.parameters.is_empty() {
                let values: Vec<(String, String)> = c
                    .parameters
                    .iter()
                    .map(|(k, v)| (k.clone(), value_text(v)))
                    .collect();
                let copy = configured_fmu(&bytes, &values)
                    .map_err(|e| format!("component {}: {e}", c.name))?;
                files.push((component_fmu_path(c), copy, false));
            }
        }
        if sys
            .components
            .iter()
            .any(|c| &c.fmu == id && c.parameters.is_empty())
        {
            files.push((fmu_path(id), bytes, false));
        }
    }
    for c in &sys.components {
        if !c.parameters.is_empty() {
            files.push((ssv_path(&c.name), ssv_xml(&sys, c).into_bytes(), true));
        }
    }
    for (name, content) in &spec.files {
        files.push((format!("resources/{name}"), content.clone(), true));
    }
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{}.ssp", spec.name));
    let tmp = out_dir.join(format!(".{}.ssp.{}.tmp", spec.name, std::process::id()));
    let refs: Vec<(String, &[u8], bool)> = files
        .iter()
        .map(|(n, d, z)| (n.clone(), d.as_slice(), *z))
        .collect();
    let result = write_zip(&tmp, &refs).and_then(|_| {
        std::fs::rename(&tmp, &path)
            .map_err(|e| format!("cannot move the archive to {}: {e}", path.display()))
    });
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map(|_| path)
}

// ---------------------------------------------------------------------------------------------
// The project's systems.

/// `invalid_inputs = hold`, as the `.ssv` writes it.
const HOLD: &str = "2";

/// The robot speed-driven at 2 m/s from its cold open equilibrium, as in Fig. 11.
fn robot_speed_driven(spec: SystemSpec) -> SystemSpec {
    spec.set(
        "robot",
        &[("drive_mode", "2"), ("v", "2.0"), ("v_ref", "2.0")],
    )
}

/// Heater ← robot: forward speed (film coefficient) and SMA spring lengths and rates
/// (thermomechanical heat); heater → robot: the SMA temperatures.
fn heater_robot(spec: SystemSpec) -> SystemSpec {
    spec.connect_same("heater", "robot", &["T_A", "T_B"])
        .connect_same(
            "robot",
            "heater",
            &["v", "L1_A", "L1_B", "L1_A_dot", "L1_B_dot"],
        )
}

/// Open loop: current profile → heater → robot. The currents come from `CurrentProfile.fmu`,
/// whose default profile is the Fig. 11 manoeuvre ([`crate::profile::FIG11_CURRENTS`]): a
/// source every master runs (SSP 1.0 has no signal source of its own).
pub fn open_loop_fig11() -> SystemSpec {
    let stop = crate::profile::FIG11_CURRENTS.last().map_or(30.0, |r| r.0);
    let spec = SystemSpec::new(
        "OpenLoopFig11",
        "Fig. 11 of Fonseca & Savi (2020) driven by heater currents: the current profile \
         (piecewise linear, 0.1 s ramps) feeds the heater, the heater turns the currents into \
         SMA temperatures, the robot (speed-driven, 2 m/s) turns left, goes straight, turns \
         right, goes straight",
        stop,
        0.01,
    )
    .component("currents", "CurrentProfile")
    .component("heater", "SmaHeater")
    .component("robot", "OrigamiRobot")
    .connect_same("currents", "heater", &["I_A", "I_B"]);
    let spec = heater_robot(spec)
        .expose("robot", &["Phi", "x_G", "y_G"])
        .expose("heater", &["T_A", "T_B", "P_el"])
        .expose("currents", &["I_A", "I_B"])
        .record("robot", &["R_A", "R_B"]);
    robot_speed_driven(spec)
}

/// Closed loop: controller → heater → robot → controller, following `waypoints`.
pub fn closed_loop(
    name: &str,
    description: &str,
    waypoints: &[(f64, f64)],
    stop: f64,
) -> SystemSpec {
    let spec = SystemSpec::new(name, description, stop, 0.01)
        .component("heater", "SmaHeater")
        .component("robot", "OrigamiRobot")
        .component("controller", "Steering")
        .connect_same("controller", "heater", &["I_A", "I_B"])
        .connect_same("robot", "controller", &["x_G", "y_G", "Phi"])
        .connect_same("heater", "controller", &["T_A", "T_B"]);
    let mut spec = heater_robot(spec)
        .expose("robot", &["Phi", "x_G", "y_G"])
        .expose("heater", &["T_A", "T_B", "P_el"])
        .expose(
            "controller",
            &[
                "I_A",
                "I_B",
                "waypoint",
                "mode",
                "unreachable",
                "current_too_low",
            ],
        )
        .record("robot", &["R_A", "R_B"]);
    spec = robot_speed_driven(spec);
    let n = waypoints.len().to_string();
    let mut values: Vec<(String, String)> = vec![("n_wp".into(), n)];
    for (k, (x, y)) in waypoints.iter().enumerate() {
        values.push((format!("x_wp[{}]", k + 1), real(*x)));
        values.push((format!("y_wp[{}]", k + 1), real(*y)));
    }
    let refs: Vec<(&str, &str)> = values
        .iter()
        .map(|(k, v)| (k.as_str(), v.as_str()))
        .collect();
    spec.set("controller", &refs)
}

/// The counter-clockwise square of side 16 m, one lap (about 35 s).
pub fn closed_loop_square() -> SystemSpec {
    closed_loop(
        "ClosedLoopSquare",
        "Heater + robot + steering controller: one lap of the counter-clockwise 16 m square \
         (16,0), (16,16), (0,16), (0,0), speed-driven at 2 m/s",
        &[(16.0, 0.0), (16.0, 16.0), (0.0, 16.0), (0.0, 0.0)],
        40.0,
    )
}

/// A slalom through six gates 24 m apart, 5 m either side of the x axis (about 80 s in the
/// Rust closed loop of tests/steering_closed_loop.rs, up to 85 s in co-simulation).
pub fn closed_loop_slalom() -> SystemSpec {
    let gates: Vec<(f64, f64)> = (1..=6)
        .map(|k| (24.0 * f64::from(k), if k % 2 == 1 { 5.0 } else { -5.0 }))
        .collect();
    closed_loop(
        "ClosedLoopSlalom",
        "Heater + robot + steering controller: a slalom through six gates (24 k, ±5 m), \
         speed-driven at 2 m/s",
        &gates,
        100.0,
    )
}

/// The soil patches of `ClosedLoopPatches` [x_min, x_max, y_min, y_max] [m], 3 m by 3 m, each
/// crossed by both wheels' contact points (0.25 m either side of the path): one across the
/// first side of the 16 m square (y = 0, x from 3 to 6 m; both wheels open, held near 325 K),
/// one across the second side just after the first corner (the controller's path runs there
/// at x = 18.7 m, y from 2 to 5 m, at t = 9.6-11.1 s, while both wheels are closed above
/// 327 K, the austenite temperature: one well only, which the forcing cannot leave). Where
/// they lie matters: the forcing knocks an open wheel held near 325 K into its closed well in
/// about one crossing in three, and the controller, which tracks the wheels' phases from their
/// temperatures, does not recover from that (docs/COUPLING.md); on the first patch
/// the phase rho = 0 is one where it does not happen (measured: rho = 1.5 and 4.5 rad there
/// close both wheels and the lap fails).
pub const SQUARE_PATCHES: [[f64; 4]; 2] = [[3.0, 6.0, -1.5, 1.5], [17.0, 20.0, 2.0, 5.0]];

/// The closed loop of `ClosedLoopSquare` on the soil patches [`SQUARE_PATCHES`] (the terrain
/// of Figs. 14-16 of the paper with the controller in the loop): the terrain reads the
/// robot's contact points and drives its soil forces with the forcing of
/// scenarios/fig14.toml (delta1 = 10 N, omega1 = 200 rad/s, omega2 = 300 rad/s) and
/// delta2 = 1 N on both wheels. Communication step 1/4096 s (0.24 ms, about a hundredth of
/// the period of the 300 rad/s harmonic, as the runner's rule; a binary fraction, so that
/// masters that add steps and masters that multiply them meet the same instants).
pub fn closed_loop_patches() -> SystemSpec {
    let mut spec = closed_loop(
        "ClosedLoopPatches",
        "Heater + robot + steering controller + soil patches: one lap of the counter-clockwise \
         16 m square with a patch across its first and second sides, where the paper's soil \
         force (delta1 = 10 N at 200 rad/s, delta2 = 1 N at 300 rad/s) acts on a wheel whose \
         contact point is on it; speed-driven at 2 m/s",
        &[(16.0, 0.0), (16.0, 16.0), (0.0, 16.0), (0.0, 0.0)],
        40.0,
    );
    spec.step_size = 1.0 / 4096.0;
    let contacts = ["x_contact_A", "y_contact_A", "x_contact_B", "y_contact_B"];
    let spec = spec
        .component("terrain", "Terrain")
        .connect_same("robot", "terrain", &contacts)
        .connect_same("terrain", "robot", &["F_A", "F_B"])
        .expose("terrain", &["F_A", "F_B", "on_patch_A", "on_patch_B"])
        .expose("robot", &contacts);
    let patches: Vec<crate::terrain::Patch> = SQUARE_PATCHES.map(Into::into).to_vec();
    let forcing = crate::terrain::SoilForcing {
        delta2: [1.0; 2],
        ..crate::terrain::SoilForcing::default()
    };
    let params = crate::terrain::TerrainParams::from_patches(&patches, forcing)
        .expect("the patches of the square are valid");
    let values: Vec<(&str, String)> = crate::terrain_fmu::parameter_values(&params)
        .into_iter()
        .map(|(k, v)| {
            let text = if k == "n_patches" {
                format!("{v}")
            } else {
                real(v)
            };
            (k, text)
        })
        .collect();
    let refs: Vec<(&str, &str)> = values.iter().map(|(k, v)| (*k, v.as_str())).collect();
    spec.set("terrain", &refs)
}

/// Every system `cargo run --release --bin build-systems` writes, each component with
/// `invalid_inputs = hold` (see [`SystemSpec::hold_invalid_inputs`]).
pub fn project_systems() -> Vec<SystemSpec> {
    [
        open_loop_fig11(),
        closed_loop_square(),
        closed_loop_slalom(),
        closed_loop_patches(),
    ]
    .into_iter()
    .map(SystemSpec::hold_invalid_inputs)
    .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const MD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<!-- a comment with <tags> -->
<fmiModelDescription fmiVersion="2.0" modelName="A &amp; B" guid="{g}">
  <CoSimulation modelIdentifier="Src"/>
  <UnitDefinitions><Unit name="K"><BaseUnit K="1"/></Unit><Unit name="A"><BaseUnit A="1"/></Unit></UnitDefinitions>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="0" causality="output" description="a &gt; b"><Real unit="K"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input"><Real unit="K" start="1"/></ScalarVariable>
    <ScalarVariable name="i" valueReference="2" causality="input"><Real unit="A" start="1"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="3" causality="parameter" variability="fixed" initial="exact"><Enumeration declaredType="M" start="1"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="4" causality="local" variability="constant"><Real start="1"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    fn fmus() -> BTreeMap<String, FmuInfo> {
        let info = parse_model_description(MD).unwrap();
        BTreeMap::from([("Src".to_string(), info)])
    }

    #[test]
    fn parses_the_model_description() {
        let info = parse_model_description(MD).unwrap();
        assert_eq!(info.model_name, "A & B");
        assert_eq!(info.cs_identifier.as_deref(), Some("Src"));
        assert_eq!(info.variables.len(), 5);
        assert_eq!(info.units[0].base_unit, vec![("K".into(), "1".into())]);
        assert_eq!(
            info.variable("mode").unwrap().ty,
            VarType::Enumeration {
                declared_type: "M".into()
            }
        );
    }

    #[test]
    fn resolves_and_writes() {
        let spec = SystemSpec::new("S", "a \"b\" <c>", 1.0, 0.1)
            .component("a", "Src")
            .component("b", "Src")
            .connect("a.y", "b.u")
            .connect("a.y", "Y")
            .connect("I", "b.i")
            .set("b", &[("mode", "2"), ("u", "300")]);
        let sys = resolve(&spec, &fmus()).unwrap();
        assert_eq!(sys.connectors.len(), 2);
        assert_eq!(sys.connectors[0].kind, Kind::Output);
        assert_eq!(sys.connectors[1].kind, Kind::Input);
        let b = &sys.components[1];
        assert_eq!(
            b.connectors
                .iter()
                .map(|c| c.name.as_str())
                .collect::<Vec<_>>(),
            ["u", "i"]
        );
        let ssd = ssd_xml(&sys);
        assert!(ssd.contains("description=\"a &quot;b&quot; &lt;c&gt;\""));
        assert!(ssd.contains(
            "<ssd:Connection startConnector=\"I\" endElement=\"b\" endConnector=\"i\"/>"
        ));
        assert!(ssd.contains("oms:FixedStepMaster"));
        assert!(roxmltree::Document::parse(&ssd).is_ok());
        let ssv = ssv_xml(&sys, b);
        assert!(ssv.contains("<ssv:Integer value=\"2\"/>"));
        assert!(ssv.contains("<ssv:Real value=\"300.0\" unit=\"K\"/>"));
    }

    #[test]
    fn refuses_wrong_wiring() {
        let base = SystemSpec::new("S", "", 1.0, 0.1)
            .component("a", "Src")
            .component("b", "Src");
        let bad = [
            base.clone().connect("a.u", "b.u"),    // from an input
            base.clone().connect("a.y", "b.i"),    // units differ
            base.clone().connect("a.y", "b.nope"), // no such variable
            base.clone().connect("c.y", "b.u"),    // no such component
            base.clone().connect("a.y", "b.u").connect("a.y", "b.u"), // fed twice
            base.clone().connect("X", "Y"),        // system to system
            base.clone().set("a", &[("c", "1")]),  // a constant
            base.clone().set("a", &[("mode", "1.5")]), // not an integer
            base.clone().set("z", &[("mode", "1")]), // no component z
        ];
        for spec in bad {
            assert!(resolve(&spec, &fmus()).is_err(), "{spec:?}");
        }
    }
}
