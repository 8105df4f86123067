//! The one table of FMU variables. Everything that names a variable comes from [`VARIABLES`]:
//! value references (the position in the table), get/set dispatch in the FMI layer, the
//! `modelDescription.xml` (including `derivative=` indices and `ModelStructure`), and the HTML
//! documentation in the FMU. Start values are never written here: they are read from
//! [`RobotParams::default`], [`Robot::default_state`] and [`Inputs::default`].
use crate::fmi2::guid::guid_of_xml;
use crate::model::{
    idx, Derived, DriveMode, Inputs, ModelError, Outputs, Real, Robot, RobotParams, StateVec, NX,
};
use num_dual::Dual64;
use std::fmt::Write as _;

/// The model identifier (name of the shared library inside the FMU).
pub const MODEL_IDENTIFIER: &str = "OrigamiRobot";

/// Number of inputs (the fields of [`Inputs`]).
pub const NU: usize = 7;

/// The default experiment of the FMU (the lead tunes it here, and only here).
pub struct DefaultExperiment {
    pub start_time: Real,
    pub stop_time: Real,
    pub tolerance: Real,
}

pub const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 30.0,
    tolerance: 1e-6,
};

/// Log categories declared in the XML and understood by `fmi2SetDebugLogging`.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Mode changes and other events of the FMU"),
    ("logStatusWarning", "Messages returned with fmi2Warning"),
    (
        "logStatusDiscard",
        "Messages returned with fmi2Discard (state outside the model's domain)",
    ),
    (
        "logStatusError",
        "Messages returned with fmi2Error (wrong use, invalid values)",
    ),
    (
        "logStatusFatal",
        "Messages returned with fmi2Fatal (internal failure)",
    ),
];

/// Items of the `DriveMode` enumeration type.
pub const DRIVE_MODES: &[(DriveMode, &str, &str)] = &[
    (
        DriveMode::Torque,
        "torque",
        "The motor torques tau_A, tau_B are inputs",
    ),
    (
        DriveMode::Speed,
        "speed",
        "A speed servo applies one common torque so that v follows v_ref (time constant T_v)",
    ),
];

/// An output evaluated on dual numbers (exact directional derivatives and dependencies); must
/// equal the corresponding value of [`Robot::outputs`] (tested).
pub type ExactOutput = fn(&Robot, &DualPoint) -> Dual64;

/// How a variable is stored and computed. Causality, variability and initial follow from it.
#[derive(Clone, Copy)]
pub enum Access {
    /// Input `i` of [`Inputs`] (see [`input_ref`]).
    Input(usize),
    /// Continuous state `i` (an output with `initial="exact"`).
    State(usize),
    /// Derivative of continuous state `i`.
    Derivative(usize),
    /// An output of [`Robot::outputs_with`]: `get` on f64, `exact` on dual numbers (same formula).
    Output {
        get: fn(&Outputs) -> Real,
        exact: ExactOutput,
    },
    /// A real parameter, a field of [`RobotParams`].
    Param {
        get: fn(&RobotParams) -> Real,
        set: fn(&mut RobotParams, Real),
    },
    /// The `drive_mode` enumeration parameter.
    DriveMode,
    /// A parameter computed from the others.
    Calculated(fn(&Robot) -> Real),
}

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
    Continuous,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Initial {
    Exact,
    Calculated,
}

/// One scalar variable of the FMU.
pub struct Variable {
    pub name: &'static str,
    /// Unit name (one of [`UNITS`]); empty for the enumeration.
    pub unit: &'static str,
    pub description: &'static str,
    pub access: Access,
    /// Nominal value (states only; > 0).
    pub nominal: Option<Real>,
}

impl Variable {
    pub fn causality(&self) -> Causality {
        match self.access {
            Access::Input(_) => Causality::Input,
            Access::State(_) | Access::Output { .. } => Causality::Output,
            Access::Derivative(_) => Causality::Local,
            Access::Param { .. } | Access::DriveMode => Causality::Parameter,
            Access::Calculated(_) => Causality::CalculatedParameter,
        }
    }

    pub fn variability(&self) -> Variability {
        match self.access {
            Access::Param { .. } | Access::DriveMode | Access::Calculated(_) => Variability::Fixed,
            _ => Variability::Continuous,
        }
    }

    /// `None` for inputs (the attribute is not allowed there).
    pub fn initial(&self) -> Option<Initial> {
        match self.access {
            Access::Input(_) => None,
            Access::State(_) | Access::Param { .. } | Access::DriveMode => Some(Initial::Exact),
            Access::Derivative(_) | Access::Output { .. } | Access::Calculated(_) => {
                Some(Initial::Calculated)
            }
        }
    }

    /// Whether the value is an `fmi2Integer` (the enumeration) rather than an `fmi2Real`.
    pub fn is_integer(&self) -> bool {
        matches!(self.access, Access::DriveMode)
    }
}

/// A unit with its SI base-unit exponents (kg, m, s, K, rad) and an optional display unit
/// (name, offset) with display = value + offset.
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub k: i32,
    pub rad: i32,
    pub display: Option<(&'static str, Real)>,
}

const fn unit(name: &'static str, kg: i32, m: i32, s: i32, k: i32, rad: i32) -> Unit {
    Unit {
        name,
        kg,
        m,
        s,
        k,
        rad,
        display: None,
    }
}

pub const UNITS: &[Unit] = &[
    unit("1", 0, 0, 0, 0, 0),
    unit("m", 0, 1, 0, 0, 0),
    unit("kg", 1, 0, 0, 0, 0),
    unit("s", 0, 0, 1, 0, 0),
    Unit {
        display: Some(("degC", -273.15)),
        ..unit("K", 0, 0, 0, 1, 0)
    },
    unit("rad", 0, 0, 0, 0, 1),
    unit("N", 1, 1, -2, 0, 0),
    unit("N.m", 1, 2, -2, 0, 0),
    unit("J", 1, 2, -2, 0, 0),
    unit("W", 1, 2, -3, 0, 0),
    unit("Pa", 1, -1, -2, 0, 0),
    unit("Pa/K", 1, -1, -2, -1, 0),
    unit("N/m", 1, 0, -2, 0, 0),
    unit("N.s/m", 1, 0, -1, 0, 0),
    unit("N.m.s/rad", 1, 2, -1, 0, -1),
    unit("m/s", 0, 1, -1, 0, 0),
    unit("m/s2", 0, 1, -2, 0, 0),
    unit("rad/s", 0, 0, -1, 0, 1),
    unit("rad/s2", 0, 0, -2, 0, 1),
];

/// The input `i` of `u` (order of the `Inputs` fields: T_A, T_B, tau_A, tau_B, F_A, F_B, v_ref).
pub fn input_ref<S>(u: &Inputs<S>, i: usize) -> &S {
    match i {
        0 => &u.t_a,
        1 => &u.t_b,
        2 => &u.tau_a,
        3 => &u.tau_b,
        4 => &u.f_a,
        5 => &u.f_b,
        _ => &u.v_ref,
    }
}

/// Mutable access to input `i` (see [`input_ref`]).
pub fn input_mut<S>(u: &mut Inputs<S>, i: usize) -> &mut S {
    match i {
        0 => &mut u.t_a,
        1 => &mut u.t_b,
        2 => &mut u.tau_a,
        3 => &mut u.tau_b,
        4 => &mut u.f_a,
        5 => &mut u.f_b,
        _ => &mut u.v_ref,
    }
}

const fn input(
    name: &'static str,
    i: usize,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        unit,
        description,
        access: Access::Input(i),
        nominal: None,
    }
}

const fn state(
    name: &'static str,
    i: usize,
    unit: &'static str,
    nominal: Real,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        unit,
        description,
        access: Access::State(i),
        nominal: Some(nominal),
    }
}

const fn der(
    name: &'static str,
    i: usize,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        unit,
        description,
        access: Access::Derivative(i),
        nominal: None,
    }
}

macro_rules! output {
    // The same expression reads the field on f64 (GetReal) and on dual numbers (exact
    // directional derivatives and dependencies): one formula, in `Robot::outputs_with`.
    ($name:literal, $unit:literal, $desc:literal, |$o:ident| $get:expr) => {
        Variable {
            name: $name,
            unit: $unit,
            description: $desc,
            access: Access::Output {
                get: |$o: &Outputs| $get,
                exact: |_: &Robot, p: &DualPoint| {
                    let $o = &p.outputs;
                    $get
                },
            },
            nominal: None,
        }
    };
}

macro_rules! param {
    ($name:literal, $unit:literal, $desc:literal, $($field:ident).+) => {
        Variable {
            name: $name,
            unit: $unit,
            description: $desc,
            access: Access::Param {
                get: |p: &RobotParams| p.$($field).+,
                set: |p: &mut RobotParams, v: Real| p.$($field).+ = v,
            },
            nominal: None,
        }
    };
}

macro_rules! calculated {
    ($name:literal, $unit:literal, $desc:literal, |$r:ident| $get:expr) => {
        Variable {
            name: $name,
            unit: $unit,
            description: $desc,
            access: Access::Calculated(|$r: &Robot| $get),
            nominal: None,
        }
    };
}

/// All variables; the value reference of a variable is its position in this table.
pub static VARIABLES: &[Variable] = &[
    // Inputs (start values from Inputs::default()).
    input(
        "T_A",
        0,
        "K",
        "Temperature of the SMA springs of wheel A (left)",
    ),
    input(
        "T_B",
        1,
        "K",
        "Temperature of the SMA springs of wheel B (right)",
    ),
    input(
        "tau_A",
        2,
        "N.m",
        "Motor torque on wheel A (used in torque drive mode)",
    ),
    input(
        "tau_B",
        3,
        "N.m",
        "Motor torque on wheel B (used in torque drive mode)",
    ),
    input(
        "F_A",
        4,
        "N",
        "Soil force on the radius coordinate of wheel A (positive opens the wheel)",
    ),
    input(
        "F_B",
        5,
        "N",
        "Soil force on the radius coordinate of wheel B (positive opens the wheel)",
    ),
    input(
        "v_ref",
        6,
        "m/s",
        "Forward-speed setpoint of the speed servo (used in speed drive mode)",
    ),
    // Continuous states (start values from Robot::default_state()).
    state(
        "x",
        idx::X,
        "m",
        1.0,
        "x position of H, the floor point midway between the wheel contacts",
    ),
    state(
        "y",
        idx::Y,
        "m",
        1.0,
        "y position of H, the floor point midway between the wheel contacts",
    ),
    state(
        "Phi",
        idx::PHI,
        "rad",
        1.0,
        "Yaw angle (heading) of the robot",
    ),
    state("R_A", idx::R_A, "m", 0.1, "Radius of the origami wheel A"),
    state("R_B", idx::R_B, "m", 0.1, "Radius of the origami wheel B"),
    state("v", idx::V, "m/s", 1.0, "Forward speed of H"),
    state("Phi_dot", idx::PHI_DOT, "rad/s", 1.0, "Yaw rate"),
    state(
        "R_A_dot",
        idx::R_A_DOT,
        "m/s",
        1.0,
        "Rate of change of the radius of wheel A",
    ),
    state(
        "R_B_dot",
        idx::R_B_DOT,
        "m/s",
        1.0,
        "Rate of change of the radius of wheel B",
    ),
    // State derivatives.
    der("der(x)", idx::X, "m/s", "Time derivative of x"),
    der("der(y)", idx::Y, "m/s", "Time derivative of y"),
    der("der(Phi)", idx::PHI, "rad/s", "Time derivative of Phi"),
    der("der(R_A)", idx::R_A, "m/s", "Time derivative of R_A"),
    der("der(R_B)", idx::R_B, "m/s", "Time derivative of R_B"),
    der("der(v)", idx::V, "m/s2", "Forward acceleration"),
    der("der(Phi_dot)", idx::PHI_DOT, "rad/s2", "Yaw acceleration"),
    der(
        "der(R_A_dot)",
        idx::R_A_DOT,
        "m/s2",
        "Radial acceleration of wheel A",
    ),
    der(
        "der(R_B_dot)",
        idx::R_B_DOT,
        "m/s2",
        "Radial acceleration of wheel B",
    ),
    // Outputs (Robot::outputs_with, on f64 for GetReal and on dual numbers for derivatives).
    output!(
        "theta",
        "rad",
        "Roll angle of the robot (positive when R_A < R_B)",
        |o| o.theta
    ),
    output!(
        "omega_A",
        "rad/s",
        "Spin rate of wheel A relative to the chassis",
        |o| o.omega_a
    ),
    output!(
        "omega_B",
        "rad/s",
        "Spin rate of wheel B relative to the chassis",
        |o| o.omega_b
    ),
    output!("E_kin", "J", "Kinetic energy", |o| o.e_kin),
    output!(
        "E_pot",
        "J",
        "Potential energy (SMA + bias springs + gravity)",
        |o| o.e_pot
    ),
    output!(
        "E_total",
        "J",
        "Total mechanical energy E_kin + E_pot",
        |o| o.e_kin + o.e_pot
    ),
    output!(
        "E_SMA_A",
        "J",
        "Energy of the SMA springs of wheel A",
        |o| o.potential.sma_a
    ),
    output!(
        "E_SMA_B",
        "J",
        "Energy of the SMA springs of wheel B",
        |o| o.potential.sma_b
    ),
    output!(
        "E_bias_A",
        "J",
        "Energy of the bias spring of wheel A",
        |o| o.potential.bias_a
    ),
    output!(
        "E_bias_B",
        "J",
        "Energy of the bias spring of wheel B",
        |o| o.potential.bias_b
    ),
    output!("E_grav", "J", "Gravitational potential energy", |o| o
        .potential
        .gravity),
    output!(
        "tau_A_applied",
        "N.m",
        "Torque actually applied to wheel A (input or speed servo)",
        |o| o.tau_a
    ),
    output!(
        "tau_B_applied",
        "N.m",
        "Torque actually applied to wheel B (input or speed servo)",
        |o| o.tau_b
    ),
    output!(
        "x_contact_A",
        "m",
        "x position of the floor contact of wheel A",
        |o| o.contact_a[0]
    ),
    output!(
        "y_contact_A",
        "m",
        "y position of the floor contact of wheel A",
        |o| o.contact_a[1]
    ),
    output!(
        "x_contact_B",
        "m",
        "x position of the floor contact of wheel B",
        |o| o.contact_b[0]
    ),
    output!(
        "y_contact_B",
        "m",
        "y position of the floor contact of wheel B",
        |o| o.contact_b[1]
    ),
    output!("x_G", "m", "x position of the axle midpoint G", |o| o.g[0]),
    output!("y_G", "m", "y position of the axle midpoint G", |o| o.g[1]),
    output!(
        "z_G",
        "m",
        "Height of the axle midpoint G above the floor",
        |o| o.g[2]
    ),
    output!(
        "half_track",
        "m",
        "Half-track w: lateral distance from H to each wheel contact",
        |o| o.half_track
    ),
    output!("L1_A", "m", "Length of the SMA springs of wheel A", |o| o
        .l1_a),
    output!("L1_B", "m", "Length of the SMA springs of wheel B", |o| o
        .l1_b),
    output!(
        "L2_A",
        "m",
        "Half-length of the bias spring of wheel A",
        |o| o.l2_a
    ),
    output!(
        "L2_B",
        "m",
        "Half-length of the bias spring of wheel B",
        |o| o.l2_b
    ),
    output!("P_motor", "W", "Power input of the motors", |o| o.p_motor),
    output!("P_soil", "W", "Power input of the soil forces", |o| o
        .p_soil),
    output!(
        "P_diss",
        "W",
        "Dissipated power (rolling resistance and origami damping)",
        |o| o.p_diss
    ),
    // Parameters (defaults from RobotParams::default()).
    Variable {
        name: "drive_mode",
        unit: "",
        description:
            "How the wheels are driven: torque (tau_A, tau_B are inputs) or speed (servo on v_ref)",
        access: Access::DriveMode,
        nominal: None,
    },
    param!("xi", "N.s/m", "Origami (radial) viscous damping", xi),
    param!(
        "xi_w",
        "N.m.s/rad",
        "Wheel rolling-resistance coefficient",
        xi_w
    ),
    param!("m_G", "kg", "Chassis mass", chassis.m_g),
    param!(
        "m_W",
        "kg",
        "Mass of one wheel including its two end plates",
        wheel.m_w
    ),
    param!("M", "kg", "Mass of one acrylic end plate", wheel.m_plate),
    param!(
        "r_plate",
        "m",
        "Radius of an end plate (a uniform disc)",
        wheel.r_plate
    ),
    param!(
        "d",
        "m",
        "Half-distance between the wheel centres along the axle",
        chassis.d
    ),
    param!(
        "chassis_lx",
        "m",
        "Chassis box length along the driving direction",
        chassis.lx
    ),
    param!(
        "chassis_ly",
        "m",
        "Chassis box length along the axle",
        chassis.ly
    ),
    param!("chassis_lz", "m", "Chassis box height", chassis.lz),
    param!("g", "m/s2", "Gravitational acceleration", g),
    param!(
        "T_v",
        "s",
        "Time constant of the speed servo (speed drive mode only)",
        t_v
    ),
    param!(
        "c1",
        "Pa/K",
        "Falk coefficient c1 of the SMA springs (Eq. 27)",
        sma.c1
    ),
    param!(
        "c2",
        "Pa",
        "Falk coefficient c2 of the SMA springs (Eq. 27)",
        sma.c2
    ),
    param!(
        "c3",
        "Pa",
        "Falk coefficient c3 of the SMA springs (Eq. 27)",
        sma.c3
    ),
    param!("T_M", "K", "Martensite temperature of the SMA", sma.t_m),
    param!("d_S", "m", "Wire diameter of an SMA spring", sma.d_s),
    param!("D_S", "m", "Coil diameter of an SMA spring", sma.big_d_s),
    param!(
        "N_S",
        "1",
        "Number of active coils of an SMA spring",
        sma.n_s
    ),
    param!(
        "n_SMA",
        "1",
        "Number of SMA springs around each wheel",
        sma.count
    ),
    param!(
        "L1_0",
        "m",
        "Stress-free (austenite) length of one SMA spring",
        sma.l1_0
    ),
    param!("G_E", "Pa", "Shear modulus of the bias spring", bias.g_e),
    param!("d_E", "m", "Wire diameter of the bias spring", bias.d_e),
    param!("D_E", "m", "Coil diameter of the bias spring", bias.big_d_e),
    param!(
        "N_E",
        "1",
        "Number of active coils of the bias spring",
        bias.n_e
    ),
    param!(
        "L2_0",
        "m",
        "Free half-length of the bias spring",
        bias.l2_0
    ),
    param!(
        "a",
        "m",
        "Panel length a of the waterbomb cell (Eq. 3: L1 = 2 a sin(theta_c))",
        cell.a
    ),
    param!(
        "b",
        "m",
        "Panel length b of the waterbomb cell (Eqs. 1-2)",
        cell.b
    ),
    param!(
        "r",
        "m",
        "End radius r of the waterbomb cell (Eq. 2)",
        cell.r
    ),
    param!(
        "lambda",
        "rad",
        "Sector angle lambda of the waterbomb cell (Eq. 6)",
        cell.lambda
    ),
    // Calculated parameters.
    calculated!("m_t", "kg", "Total mass m_G + 2 m_W", |r| r.m_t()),
    calculated!(
        "k_E",
        "N/m",
        "Stiffness of the bias spring G_E d_E^4 / (8 D_E^3 N_E)",
        |r| r.wheel().bias.k
    ),
    calculated!(
        "T_A_austenite",
        "K",
        "Austenite temperature T_M + c2^2/(4 c1 c3): above it only the austenite well remains",
        |r| r.params().sma.t_m + r.wheel().sma.austenite_gap()
    ),
    calculated!(
        "R_closed",
        "m",
        "Smallest wheel radius (fully closed origami cell)",
        |r| r.cell().r_closed
    ),
    calculated!(
        "R_open",
        "m",
        "Largest wheel radius (fully open origami cell)",
        |r| r.cell().r_open
    ),
];

/// Look a variable up by value reference.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    VARIABLES.get(vr as usize)
}

/// Names of the outputs with exact directional derivatives (besides the states).
pub fn exact_output_names() -> Vec<&'static str> {
    VARIABLES
        .iter()
        .filter(|v| matches!(v.access, Access::Output { .. }))
        .map(|v| v.name)
        .collect()
}

/// Value reference of a variable by name.
pub fn vr_of(name: &str) -> Option<u32> {
    VARIABLES
        .iter()
        .position(|v| v.name == name)
        .map(|i| i as u32)
}

/// Value reference of state `i` and of its derivative.
pub fn state_vr(i: usize) -> u32 {
    VARIABLES
        .iter()
        .position(|v| matches!(v.access, Access::State(j) if j == i))
        .expect("every state is in VARIABLES") as u32
}

pub fn derivative_vr(i: usize) -> u32 {
    VARIABLES
        .iter()
        .position(|v| matches!(v.access, Access::Derivative(j) if j == i))
        .expect("every derivative is in VARIABLES") as u32
}

/// The model evaluated on dual numbers: states and inputs with their seeds, the derivatives
/// and the auxiliary quantities.
pub struct DualPoint {
    pub x: StateVec<Dual64>,
    pub u: Inputs<Dual64>,
    pub dx: StateVec<Dual64>,
    pub derived: Derived<Dual64>,
    pub outputs: Outputs<Dual64>,
}

/// Evaluate the model on dual numbers with seeds on states and inputs.
pub fn eval_dual(
    robot: &Robot,
    x: &StateVec<Real>,
    u: &Inputs<Real>,
    seed_x: &[Real; NX],
    seed_u: &[Real; NU],
) -> DualPoint {
    let xd: StateVec<Dual64> = std::array::from_fn(|i| Dual64::new(x[i], seed_x[i]));
    let mut ud = Inputs {
        t_a: Dual64::from(0.0),
        t_b: Dual64::from(0.0),
        tau_a: Dual64::from(0.0),
        tau_b: Dual64::from(0.0),
        f_a: Dual64::from(0.0),
        f_b: Dual64::from(0.0),
        v_ref: Dual64::from(0.0),
    };
    for (i, s) in seed_u.iter().enumerate() {
        *input_mut(&mut ud, i) = Dual64::new(*input_ref(u, i), *s);
    }
    let mut dx = [Dual64::from(0.0); NX];
    let derived = robot.derivatives_unchecked(&xd, &ud, &mut dx);
    let outputs = robot.outputs_with(&xd, &ud, &derived);
    DualPoint {
        x: xd,
        u: ud,
        dx,
        derived,
        outputs,
    }
}

/// The default values of everything that has a start value.
pub struct Defaults {
    pub params: RobotParams,
    pub robot: Robot,
    pub x: StateVec<Real>,
    pub u: Inputs<Real>,
}

impl Defaults {
    pub fn new() -> Result<Defaults, ModelError> {
        let params = RobotParams::default();
        let robot = Robot::new(params)?;
        let x = robot.default_state()?;
        Ok(Defaults {
            params,
            robot,
            x,
            u: Inputs::default(),
        })
    }
}

/// Format a real so that it parses back to the same bits.
fn real(v: Real) -> String {
    format!("{v:?}")
}

fn xml_escape(s: &str) -> String {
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

/// Start value of variable `v` (as text), if it has one.
pub fn start_value(v: &Variable, d: &Defaults) -> Option<String> {
    match v.access {
        Access::Input(i) => Some(real(*input_ref(&d.u, i))),
        Access::State(i) => Some(real(d.x[i])),
        Access::Param { get, .. } => Some(real(get(&d.params))),
        Access::DriveMode => Some((d.params.drive_mode as i32).to_string()),
        Access::Derivative(_) | Access::Output { .. } | Access::Calculated(_) => None,
    }
}

/// A small deterministic generator (xorshift64*), so that the XML is reproducible.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> Real {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let r = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d);
        (r >> 11) as Real / (1u64 << 53) as Real
    }
    fn range(&mut self, lo: Real, hi: Real) -> Real {
        lo + (hi - lo) * self.next()
    }
}

/// Random valid states and inputs for the structural analysis (radii strictly inside the
/// origami range, moderate speeds, temperatures around the transformation).
pub fn sample_points(robot: &Robot, n: usize, seed: u64) -> Vec<(StateVec<Real>, Inputs<Real>)> {
    let mut rng = Rng(seed | 1);
    let cell = robot.cell();
    let (lo, hi) = (cell.r_closed, cell.r_open);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let mut x = [0.0; NX];
        x[idx::X] = rng.range(-1.0, 1.0);
        x[idx::Y] = rng.range(-1.0, 1.0);
        x[idx::PHI] = rng.range(-3.0, 3.0);
        x[idx::R_A] = rng.range(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
        x[idx::R_B] = rng.range(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
        x[idx::V] = rng.range(-1.0, 1.0);
        x[idx::PHI_DOT] = rng.range(-1.0, 1.0);
        x[idx::R_A_DOT] = rng.range(-0.1, 0.1);
        x[idx::R_B_DOT] = rng.range(-0.1, 0.1);
        let u = Inputs {
            t_a: rng.range(280.0, 360.0),
            t_b: rng.range(280.0, 360.0),
            tau_a: rng.range(-0.1, 0.1),
            tau_b: rng.range(-0.1, 0.1),
            f_a: rng.range(-1.0, 1.0),
            f_b: rng.range(-1.0, 1.0),
            v_ref: rng.range(-2.0, 2.0),
        };
        let mut dx = [0.0; NX];
        if robot.derivatives(&x, &u, &mut dx).is_ok() && dx.iter().all(|v| v.is_finite()) {
            out.push((x, u));
        }
    }
    out
}

/// Per unknown value reference: the known value references it depends on, each with a flag
/// "the partial derivative is exactly 1 at every sample point" (dependenciesKind constant).
pub type DependencyTable = Vec<(u32, Vec<(u32, bool)>)>;

/// Jacobian structure of the derivatives (index 0..NX) and of the exact outputs (by value
/// reference) with respect to the knowns (states and inputs, by value reference), as the union
/// over random valid points in both drive modes. Returns, per unknown value reference, the
/// known value references with a flag "partial derivative exactly 1 at every point".
pub fn dependencies() -> Result<DependencyTable, ModelError> {
    let knowns: Vec<(u32, Access)> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.access, Access::State(_) | Access::Input(_)))
        .map(|(i, v)| (i as u32, v.access))
        .collect();
    let unknowns: Vec<u32> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.access, Access::Derivative(_) | Access::Output { .. }))
        .map(|(i, _)| i as u32)
        .collect();
    // nonzero[u][k], unit[u][k]
    let mut nonzero = vec![vec![false; knowns.len()]; unknowns.len()];
    let mut unit = vec![vec![true; knowns.len()]; unknowns.len()];
    for (mode, seed) in [(DriveMode::Torque, 11u64), (DriveMode::Speed, 23u64)] {
        let params = RobotParams {
            drive_mode: mode,
            ..RobotParams::default()
        };
        let robot = Robot::new(params)?;
        for (x, u) in sample_points(&robot, 12, seed) {
            for (k, (_, acc)) in knowns.iter().enumerate() {
                let mut sx = [0.0; NX];
                let mut su = [0.0; NU];
                match *acc {
                    Access::State(i) => sx[i] = 1.0,
                    Access::Input(i) => su[i] = 1.0,
                    _ => unreachable!("knowns are states and inputs"),
                }
                let point = eval_dual(&robot, &x, &u, &sx, &su);
                for (j, &uvr) in unknowns.iter().enumerate() {
                    let e = match VARIABLES[uvr as usize].access {
                        Access::Derivative(i) => point.dx[i].eps,
                        Access::Output { exact, .. } => exact(&robot, &point).eps,
                        _ => unreachable!("unknowns are derivatives and exact outputs"),
                    };
                    if e != 0.0 {
                        nonzero[j][k] = true;
                    }
                    if e != 1.0 {
                        unit[j][k] = false;
                    }
                }
            }
        }
    }
    Ok(unknowns
        .iter()
        .enumerate()
        .map(|(j, &uvr)| {
            let deps = knowns
                .iter()
                .enumerate()
                .filter(|(k, _)| nonzero[j][*k])
                .map(|(k, (kvr, _))| (*kvr, unit[j][k]))
                .collect();
            (uvr, deps)
        })
        .collect())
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

/// The complete `modelDescription.xml`, with its GUID.
pub fn model_description_xml() -> Result<String, ModelError> {
    let d = Defaults::new()?;
    let deps = dependencies()?;
    let deps_of = |vr: u32| {
        deps.iter()
            .find(|(u, _)| *u == vr)
            .map(|(_, l)| l.as_slice())
    };
    let mut o = String::with_capacity(64 * 1024);
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    o.push_str("<!-- Generated from src/variables.rs; do not edit. To regenerate, run the test\n");
    o.push_str("     tests/model_description.rs with UPDATE_MODEL_DESCRIPTION=1 set. -->\n");
    let _ = write!(
        o,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{id}\"\n  guid=\"\"\n  \
         description=\"Origami-wheel robot of Fonseca &amp; Savi (2020): two deformable waterbomb \
         wheels with SMA actuators on a rigid chassis\"\n  \
         generationTool=\"origami_robot {ver}\"\n  \
         variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"0\">\n",
        id = MODEL_IDENTIFIER,
        ver = env!("CARGO_PKG_VERSION"),
    );
    let _ = write!(
        o,
        "  <ModelExchange\n    modelIdentifier=\"{MODEL_IDENTIFIER}\"\n    needsExecutionTool=\"false\"\n    \
         completedIntegratorStepNotNeeded=\"true\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    \
         canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    \
         canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"true\"/>\n"
    );
    o.push_str("  <UnitDefinitions>\n");
    for u in UNITS {
        let _ = write!(
            o,
            "    <Unit name=\"{}\">\n      <BaseUnit",
            xml_escape(u.name)
        );
        for (key, e) in [
            ("kg", u.kg),
            ("m", u.m),
            ("s", u.s),
            ("K", u.k),
            ("rad", u.rad),
        ] {
            if e != 0 {
                let _ = write!(o, " {key}=\"{e}\"");
            }
        }
        o.push_str("/>\n");
        if let Some((name, offset)) = u.display {
            let _ = writeln!(
                o,
                "      <DisplayUnit name=\"{name}\" offset=\"{}\"/>",
                real(offset)
            );
        }
        o.push_str("    </Unit>\n");
    }
    o.push_str("  </UnitDefinitions>\n");
    o.push_str("  <TypeDefinitions>\n    <SimpleType name=\"DriveMode\" description=\"How the wheels are driven\">\n      <Enumeration>\n");
    for (mode, name, desc) in DRIVE_MODES {
        let _ = writeln!(
            o,
            "        <Item name=\"{name}\" value=\"{}\" description=\"{}\"/>",
            *mode as i32,
            xml_escape(desc)
        );
    }
    o.push_str("      </Enumeration>\n    </SimpleType>\n  </TypeDefinitions>\n");
    o.push_str("  <LogCategories>\n");
    for (name, desc) in LOG_CATEGORIES {
        let _ = writeln!(
            o,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            xml_escape(desc)
        );
    }
    o.push_str("  </LogCategories>\n");
    let e = &DEFAULT_EXPERIMENT;
    let _ = writeln!(
        o,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" tolerance=\"{}\"/>",
        real(e.start_time),
        real(e.stop_time),
        real(e.tolerance)
    );
    o.push_str("  <ModelVariables>\n");
    for (vr, v) in VARIABLES.iter().enumerate() {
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
        let start = start_value(v, &d);
        if v.is_integer() {
            let _ = write!(o, "      <Enumeration declaredType=\"DriveMode\"");
        } else {
            let _ = write!(o, "      <Real unit=\"{}\"", xml_escape(v.unit));
            if v.unit == "K" {
                o.push_str(" displayUnit=\"degC\"");
            }
            if let Some(n) = v.nominal {
                let _ = write!(o, " nominal=\"{}\"", real(n));
            }
            if let Access::Derivative(i) = v.access {
                let _ = write!(o, " derivative=\"{}\"", state_vr(i) + 1);
            }
        }
        if let Some(s) = start {
            let _ = write!(o, " start=\"{s}\"");
        }
        o.push_str("/>\n    </ScalarVariable>\n");
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    for (vr, v) in VARIABLES.iter().enumerate() {
        let vr = vr as u32;
        match v.access {
            Access::State(_) => unknown(&mut o, vr, Some(&[(vr, true)])),
            Access::Output { .. } => unknown(&mut o, vr, deps_of(vr)),
            _ => {}
        }
    }
    o.push_str("    </Outputs>\n    <Derivatives>\n");
    for (vr, v) in VARIABLES.iter().enumerate() {
        if let Access::Derivative(_) = v.access {
            unknown(&mut o, vr as u32, deps_of(vr as u32));
        }
    }
    o.push_str("    </Derivatives>\n    <InitialUnknowns>\n");
    for (vr, v) in VARIABLES.iter().enumerate() {
        let initial_unknown = v.initial() == Some(Initial::Calculated)
            && matches!(
                v.causality(),
                Causality::Output | Causality::CalculatedParameter | Causality::Local
            );
        if initial_unknown {
            unknown(&mut o, vr as u32, None);
        }
    }
    o.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    let guid = guid_of_xml(&o).expect("the generated XML has a guid attribute");
    Ok(o.replacen(" guid=\"\"", &format!(" guid=\"{guid}\""), 1))
}
