//! The contract between a model and the FMI layers: the [`FmuModel`] trait and the types of a
//! model's one variable table. Nothing here knows an FMI version or any physics.
use crate::model::ModelError;

/// Where a model is evaluated: time, continuous states, inputs and discrete states.
#[derive(Clone, Copy)]
pub struct At<'a> {
    pub t: f64,
    pub x: &'a [f64],
    pub u: &'a [f64],
    pub disc: &'a [f64],
}

/// A model behind an FMU. The FMI layers own the storage (states, inputs, discrete states and
/// parameters) and call these functions; the model owns the equations.
pub trait FmuModel: Sized + Clone + 'static {
    /// Every `fixed` parameter, with its default.
    type Params: Copy + PartialEq + Default;
    /// What an evaluation of the derivatives returns besides them (reused by the outputs).
    type Derived: Copy;
    /// All real outputs at one point.
    type Outputs: Copy;
    /// The model evaluated on dual numbers (seeded states and inputs).
    type DualPoint;
    /// Outputs that cost more than all the others together (the robot's contact forces),
    /// computed only when one of them is requested (`()` for a model without).
    type Costly: Copy;

    /// The model's description: identifier, GUID, variable table, units, experiment.
    fn info() -> &'static ModelInfo<Self>;

    /// The model for a parameter set; refuses inconsistent parameters, naming one.
    fn build(p: &Self::Params) -> Result<Self, ModelError>;

    /// Start values of the continuous states (for the model's parameters).
    fn start_state(&self, x: &mut [f64]) -> Result<(), ModelError>;

    /// Start values of the inputs.
    fn start_inputs(u: &mut [f64]);

    /// Start values of the discrete states.
    fn start_discrete(&self, _disc: &mut [f64]) {}

    /// Refuse discrete states this model could never have reached (from a serialized FMU
    /// state made outside: a count that is not a whole number, an index past the end),
    /// naming one. Finiteness is checked by the layer.
    fn check_discrete(&self, _disc: &[f64]) -> Result<(), String> {
        Ok(())
    }

    /// Refuse physically meaningless inputs (NaN, a temperature <= 0 K, ...), naming one.
    fn check_inputs(u: &[f64]) -> Result<(), ModelError>;

    /// The FMU's own settings in the parameters: what it does with an input value that the
    /// declared range or [`FmuModel::check_inputs`] refuses (`invalid_inputs`), and the most
    /// internal steps of one communication step (`max_steps`).
    fn policy(p: &Self::Params) -> super::Policy;

    /// dx/dt at a point. `ModelError::OutOfDomain` asks the integrator for a smaller step.
    fn derivatives(&self, at: &At, dx: &mut [f64]) -> Result<Self::Derived, ModelError>;

    /// All outputs at a point, from what [`FmuModel::derivatives`] returned there.
    fn outputs(&self, at: &At, derived: &Self::Derived) -> Self::Outputs;

    /// The costly outputs at a point (see [`FmuModel::Costly`]).
    fn costly_outputs(&self, at: &At, derived: &Self::Derived) -> Result<Self::Costly, ModelError>;

    /// The model on dual numbers: derivatives and outputs with the directional seeds.
    fn eval_dual(&self, at: &At, seed_x: &[f64], seed_u: &[f64]) -> Self::DualPoint;

    /// The directional derivative of dx_i/dt in a dual point.
    fn dual_derivative(point: &Self::DualPoint, i: usize) -> f64;

    /// Parameter sets and valid (x, u) points over which the Jacobian's structure is the
    /// union of the nonzero entries (`ModelStructure` dependencies).
    fn structure_samples() -> Result<Vec<StructureSample<Self>>, ModelError>;

    /// Dependencies the sampled Jacobian cannot see, by name: (unknown, the states and
    /// inputs it depends on), e.g. an output that depends on an input only through a
    /// discontinuity (zero partial derivatives almost everywhere). Added to the sampled ones
    /// with `dependenciesKind="dependent"`.
    fn declared_dependencies() -> &'static [(&'static str, &'static [&'static str])] {
        &[]
    }

    /// Whether the equations depend on time explicitly, not only through the states and
    /// inputs (a soil force): a new time then invalidates what was computed at the old one,
    /// as it does for a sampled model.
    fn depends_on_time(&self) -> bool {
        false
    }

    /// The partial derivatives of the outputs with respect to time alone (states and inputs
    /// held), for a model whose equations depend on time explicitly: exact, where the model
    /// knows them. `None` (the default) lets the layer take a central difference in time.
    fn time_derivative_outputs(&self, _at: &At, _derived: &Self::Derived) -> Option<Self::Outputs> {
        None
    }

    /// The next time event after the discrete states `disc` (a sampled controller), if any.
    fn next_event_time(&self, _disc: &[f64]) -> Option<f64> {
        None
    }

    /// Update the discrete states at a time event; a message is something the user should
    /// hear about (logged as a warning).
    fn event_update(&self, _at: &At, _disc: &mut [f64]) -> Result<Option<String>, ModelError> {
        Ok(None)
    }

    /// The event indicators at a point (one per [`ModelInfo::event_indicators`]). `costly`
    /// gives the costly outputs there, computed at most once per point by the caller.
    fn event_indicators(
        &self,
        _at: &At,
        _costly: &mut dyn FnMut() -> Result<Self::Costly, ModelError>,
        _z: &mut [f64],
    ) -> Result<(), ModelError> {
        Ok(())
    }

    /// What the FMU does when event indicator `i` is negative at an accepted point (time `t`,
    /// value `z`): nothing, a warning (logged once per run and indicator) or the end of the
    /// run (fmi2Discard in Co-Simulation at the located crossing, terminateSimulation in
    /// Model Exchange).
    fn on_negative_indicator(&self, _i: usize, _t: f64, _z: f64) -> Reaction {
        Reaction::None
    }
}

/// A model's reaction to a negative event indicator (see [`FmuModel::on_negative_indicator`]).
#[derive(Debug, Clone, PartialEq)]
pub enum Reaction {
    None,
    Warn(String),
    Stop(String),
}

/// One parameter set and points for the structural analysis.
pub struct StructureSample<M: FmuModel> {
    pub params: M::Params,
    pub points: Vec<(Vec<f64>, Vec<f64>)>,
}

/// How a variable is stored and computed. Causality, variability and initial follow from it.
pub enum Access<M: FmuModel> {
    /// Input `i` (a continuous Real).
    Input(usize),
    /// Continuous state `i` (an output with `initial="exact"`).
    State(usize),
    /// Derivative of continuous state `i`.
    Derivative(usize),
    /// A real output: `get` on f64, `exact` on a dual point (value and directional
    /// derivative; the same formula on both, so GetReal and the Jacobian cannot disagree).
    Output {
        get: fn(&M::Outputs) -> f64,
        exact: fn(&M::DualPoint) -> num_dual::Dual64,
    },
    /// A costly output: its value from the costly outputs, and its exact directional
    /// derivative along state and input seeds, computed on its own.
    Costly {
        get: fn(&M::Costly) -> f64,
        exact: fn(&M, &At, &[f64], &[f64]) -> f64,
    },
    /// Discrete state `i`, an output that changes only at events (a sampled controller).
    Discrete(usize),
    /// A real parameter.
    Param {
        get: fn(&M::Params) -> f64,
        set: fn(&mut M::Params, f64),
    },
    /// An integer (or enumeration, with the name of its type) parameter.
    Integer {
        get: fn(&M::Params) -> i32,
        set: fn(&mut M::Params, i32) -> Result<(), String>,
        enumeration: Option<&'static str>,
    },
    /// A parameter computed from the others.
    Calculated(fn(&M) -> f64),
    /// The FMI layer's count of held input values (an Integer output; see
    /// [`crate::fmu::MAX_CONSECUTIVE_HOLDS`]).
    InputsHeld,
}

impl<M: FmuModel> Clone for Access<M> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M: FmuModel> Copy for Access<M> {}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Variability {
    Fixed,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Initial {
    Exact,
    Calculated,
}

/// One scalar variable. Its value reference is its position in the model's table.
pub struct Variable<M: FmuModel> {
    pub name: &'static str,
    /// Unit name (one of the model's units); empty for integers and enumerations.
    pub unit: &'static str,
    pub description: &'static str,
    pub access: Access<M>,
    /// Nominal value (states; > 0).
    pub nominal: Option<f64>,
    /// Physical bounds, declared in the XML and enforced when the value is set.
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl<M: FmuModel> Variable<M> {
    /// A variable with no nominal and no bounds.
    pub const fn new(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        access: Access<M>,
    ) -> Self {
        Variable {
            name,
            unit,
            description,
            access,
            nominal: None,
            min: None,
            max: None,
        }
    }

    pub const fn nominal(mut self, n: f64) -> Self {
        self.nominal = Some(n);
        self
    }

    pub const fn min(mut self, m: f64) -> Self {
        self.min = Some(m);
        self
    }

    pub const fn max(mut self, m: f64) -> Self {
        self.max = Some(m);
        self
    }

    pub fn causality(&self) -> Causality {
        match self.access {
            Access::Input(_) => Causality::Input,
            Access::State(_)
            | Access::Output { .. }
            | Access::Costly { .. }
            | Access::Discrete(_)
            | Access::InputsHeld => Causality::Output,
            Access::Derivative(_) => Causality::Local,
            Access::Param { .. } | Access::Integer { .. } => Causality::Parameter,
            Access::Calculated(_) => Causality::CalculatedParameter,
        }
    }

    pub fn variability(&self) -> Variability {
        match self.access {
            Access::Param { .. } | Access::Integer { .. } | Access::Calculated(_) => {
                Variability::Fixed
            }
            Access::Discrete(_) | Access::InputsHeld => Variability::Discrete,
            _ => Variability::Continuous,
        }
    }

    /// `None` for inputs (the attribute is not allowed there).
    pub fn initial(&self) -> Option<Initial> {
        match self.access {
            Access::Input(_) => None,
            Access::State(_) | Access::Param { .. } | Access::Integer { .. } => {
                Some(Initial::Exact)
            }
            Access::Derivative(_)
            | Access::Output { .. }
            | Access::Costly { .. }
            | Access::Discrete(_)
            | Access::Calculated(_)
            | Access::InputsHeld => Some(Initial::Calculated),
        }
    }

    /// Whether the value is an integer (or enumeration) rather than a real.
    pub fn is_integer(&self) -> bool {
        matches!(self.access, Access::Integer { .. } | Access::InputsHeld)
    }

    /// Whether `value` respects the declared bounds.
    pub fn in_bounds(&self, value: f64) -> bool {
        self.min.map_or(true, |m| value >= m) && self.max.map_or(true, |m| value <= m)
    }
}

/// A display unit (FMI `DisplayUnit`): display value = factor * value + offset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// Kelvin shown in degrees Celsius.
pub const DEG_C: DisplayUnit = DisplayUnit {
    name: "degC",
    factor: 1.0,
    offset: -273.15,
};

/// Radians shown in degrees.
pub const DEG: DisplayUnit = DisplayUnit {
    name: "deg",
    factor: 180.0 / std::f64::consts::PI,
    offset: 0.0,
};

/// Radians per second shown in degrees per second.
pub const DEG_PER_S: DisplayUnit = DisplayUnit {
    name: "deg/s",
    factor: 180.0 / std::f64::consts::PI,
    offset: 0.0,
};

impl DisplayUnit {
    /// The `<DisplayUnit .../>` element of both FMI versions' XML (factor 1 and offset 0, the
    /// defaults, left out).
    pub fn xml_element(&self) -> String {
        let mut o = format!("<DisplayUnit name=\"{}\"", self.name);
        if self.factor != 1.0 {
            o += &format!(" factor=\"{}\"", real_text(self.factor));
        }
        if self.offset != 0.0 {
            o += &format!(" offset=\"{}\"", real_text(self.offset));
        }
        o + "/>"
    }
}

/// A unit with its SI base-unit exponents (kg, m, s, K, A, rad) and an optional display unit.
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub k: i32,
    pub a: i32,
    pub rad: i32,
    pub display: Option<DisplayUnit>,
}

/// A unit with base-unit exponents (kg, m, s, K, A, rad) and no display unit.
pub const fn unit(name: &'static str, e: [i32; 6]) -> Unit {
    Unit {
        name,
        kg: e[0],
        m: e[1],
        s: e[2],
        k: e[3],
        a: e[4],
        rad: e[5],
        display: None,
    }
}

/// Radians, shown in degrees.
pub const RAD: Unit = Unit {
    display: Some(DEG),
    ..unit("rad", [0, 0, 0, 0, 0, 1])
};

/// Radians per second, shown in degrees per second.
pub const RAD_PER_S: Unit = Unit {
    display: Some(DEG_PER_S),
    ..unit("rad/s", [0, 0, -1, 0, 0, 1])
};

/// An enumeration type: name, description and items (value, name, description).
pub struct Enumeration {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [(i32, &'static str, &'static str)],
}

/// The default experiment of an FMU.
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    /// A step that explicit fixed-step solvers survive (importers take it as their step).
    pub step_size: f64,
}

/// Everything the FMI layers and the generators need to know about a model.
pub struct ModelInfo<M: FmuModel> {
    /// Model identifier: the name of the shared library and of the FMU.
    pub identifier: &'static str,
    /// GUID of the committed model description (compiled in by build/build.rs).
    pub guid: &'static str,
    /// `instantiationToken` of the committed FMI 3.0 model description (build/build.rs).
    pub token: &'static str,
    /// One sentence for the XML's `description`.
    pub description: &'static str,
    /// HTML paragraphs for the FMU's documentation (what it models and how to use it).
    pub documentation: &'static str,
    pub author: &'static str,
    pub copyright: &'static str,
    pub license: &'static str,
    /// Reproducible `generationDateAndTime` (the date of the model's last change, from the
    /// source, never from the clock).
    pub generation_date: &'static str,
    /// Numbers of continuous states, inputs and discrete states.
    pub nx: usize,
    pub nu: usize,
    pub nd: usize,
    /// Event indicators (name, meaning): state events the importer should locate.
    pub event_indicators: &'static [(&'static str, &'static str)],
    pub variables: &'static [Variable<M>],
    pub units: &'static [Unit],
    pub enumerations: &'static [Enumeration],
    /// Table entries that FMI 3.0 shows as one array variable each (FMI 2.0 keeps them as
    /// scalars); empty for a model without arrays.
    pub arrays: &'static [ArrayGroup],
    pub experiment: DefaultExperiment,
}

/// Scalars of the table that form one array variable in FMI 3.0: element `k` (from 0) is the
/// table entry `first + k * stride`. The array takes the name given here, the value
/// reference of its first element, and the unit, causality and variability of its elements
/// (which must agree); the scalars keep their FMI 2.0 names (`x_wp[1]`, ...).
pub struct ArrayGroup {
    pub name: &'static str,
    pub description: &'static str,
    pub first: usize,
    pub stride: usize,
    pub len: usize,
}

impl ArrayGroup {
    /// Table position (value reference) of element `k`.
    pub fn element(&self, k: usize) -> u32 {
        (self.first + k * self.stride) as u32
    }

    /// Whether table entry `vr` is one of the elements, and which.
    pub fn index_of(&self, vr: u32) -> Option<usize> {
        let vr = vr as usize;
        (vr >= self.first && (vr - self.first) % self.stride == 0)
            .then(|| (vr - self.first) / self.stride)
            .filter(|&k| k < self.len)
    }
}

impl<M: FmuModel> ModelInfo<M> {
    pub fn by_vr(&self, vr: u32) -> Option<&'static Variable<M>> {
        self.variables.get(vr as usize)
    }

    pub fn vr_of(&self, name: &str) -> Option<u32> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i as u32)
    }

    /// Value reference of continuous state `i`.
    pub fn state_vr(&self, i: usize) -> u32 {
        self.position(|a| matches!(a, Access::State(j) if *j == i))
    }

    /// Value reference of the derivative of state `i`.
    pub fn derivative_vr(&self, i: usize) -> u32 {
        self.position(|a| matches!(a, Access::Derivative(j) if *j == i))
    }

    /// Value reference of input `i`.
    pub fn input_vr(&self, i: usize) -> u32 {
        self.position(|a| matches!(a, Access::Input(j) if *j == i))
    }

    fn position(&self, f: impl Fn(&Access<M>) -> bool) -> u32 {
        self.variables
            .iter()
            .position(|v| f(&v.access))
            .expect("the variable table covers every index") as u32
    }

    /// Names of the real outputs with exact directional derivatives.
    pub fn exact_output_names(&self) -> Vec<&'static str> {
        self.variables
            .iter()
            .filter(|v| matches!(v.access, Access::Output { .. } | Access::Costly { .. }))
            .map(|v| v.name)
            .collect()
    }
}

/// The values everything with a start value starts from.
pub struct Defaults<M: FmuModel> {
    pub params: M::Params,
    pub model: M,
    pub x: Vec<f64>,
    pub u: Vec<f64>,
    pub disc: Vec<f64>,
}

impl<M: FmuModel> Defaults<M> {
    pub fn new() -> Result<Self, ModelError> {
        let info = M::info();
        let params = M::Params::default();
        let model = M::build(&params)?;
        let mut x = vec![0.0; info.nx];
        model.start_state(&mut x)?;
        let mut u = vec![0.0; info.nu];
        M::start_inputs(&mut u);
        let mut disc = vec![0.0; info.nd];
        model.start_discrete(&mut disc);
        Ok(Defaults {
            params,
            model,
            x,
            u,
            disc,
        })
    }

    /// Start value of variable `v` as text (bit-exact), if it has one.
    pub fn start_value(&self, v: &Variable<M>) -> Option<String> {
        match v.access {
            Access::Input(i) => Some(real_text(self.u[i])),
            Access::State(i) => Some(real_text(self.x[i])),
            Access::Param { get, .. } => Some(real_text(get(&self.params))),
            Access::Integer { get, .. } => Some(get(&self.params).to_string()),
            Access::Derivative(_)
            | Access::Output { .. }
            | Access::Costly { .. }
            | Access::Discrete(_)
            | Access::Calculated(_)
            | Access::InputsHeld => None,
        }
    }
}

/// A real as text that parses back to the same bits.
pub fn real_text(v: f64) -> String {
    format!("{v:?}")
}
