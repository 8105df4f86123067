//! The SMA heater behind the FMI layers: [`HeaterFmu`] implements [`FmuModel`] for
//! [`crate::heater`], with its one variable table. The robot supplies the SMA lengths and
//! their rates (its outputs `L1_A`, `L1_A_dot`, ...) and its forward speed; the heater returns
//! the SMA temperatures the robot takes as inputs.
use crate::fmu::{unit, Access, At, DefaultExperiment, Enumeration, FmuModel, ModelInfo};
use crate::fmu::{Policy, StructureSample, Unit, Variable, WithPolicy, DEG_C, INVALID_INPUTS_TYPE};
use crate::heater::{Heater, HeaterInputs, HeaterOutputs, HeaterParams, Wiring, NX};
use crate::model::params_check::{
    all_finite, ambient_input, POSITIVE, T_AMB_MAX, T_AMB_MIN, T_SMA_MAX, T_SMA_MIN,
};
use crate::model::ModelError;
use num_dual::Dual64;

/// The model identifier (name of the shared library and of the FMU).
pub const MODEL_IDENTIFIER: &str = "SmaHeater";

/// Inputs: I_A, I_B, T_amb, v, L1_A, L1_B, L1_A_dot, L1_B_dot.
pub const NU: usize = 8;

/// The heater as an FMU model.
#[derive(Clone, Copy)]
pub struct HeaterFmu {
    pub heater: Heater,
}

/// The heater's inputs record from the FMI layer's input vector (SMA lengths turned into the
/// extensions u = L1 - L1_0 of the robot's spring law).
fn inputs_of<S: crate::model::Scalar>(h: &Heater, u: &[S]) -> HeaterInputs<S> {
    HeaterInputs {
        i_a: u[0],
        i_b: u[1],
        t_amb: u[2],
        v: u[3],
        u_a: h.extension(u[4]),
        u_b: h.extension(u[5]),
        u_a_dot: u[6],
        u_b_dot: u[7],
    }
}

/// The heater on dual numbers: derivatives and outputs with their directional derivatives.
pub struct DualPoint {
    pub dx: [Dual64; NX],
    pub outputs: HeaterOutputs<Dual64>,
}

type V = Variable<HeaterFmu>;

macro_rules! output {
    ($($t:tt)*) => { $crate::table_output!(HeaterOutputs, DualPoint, $($t)*) };
}

/// The FMU's parameters: the heater's and the FMU's own `invalid_inputs`.
pub type FmuParams = WithPolicy<HeaterParams>;

macro_rules! param {
    ($name:literal, $unit:literal, $desc:literal, $($field:ident).+) => {
        // > 0 unless the table says `.min(0.0)` (HeaterParams::validate).
        $crate::table_param!(FmuParams, $name, $unit, $desc, model.$($field).+).min(POSITIVE)
    };
}

const fn input(name: &'static str, i: usize, unit: &'static str, description: &'static str) -> V {
    V::new(name, unit, description, Access::Input(i))
}

pub static UNITS: &[Unit] = &[
    unit("1", [0, 0, 0, 0, 0, 0]),
    unit("m", [0, 1, 0, 0, 0, 0]),
    unit("m/s", [0, 1, -1, 0, 0, 0]),
    unit("A", [0, 0, 0, 0, 1, 0]),
    Unit {
        display: Some(DEG_C),
        ..unit("K", [0, 0, 0, 1, 0, 0])
    },
    unit("K/s", [0, 0, -1, 1, 0, 0]),
    unit("W", [1, 2, -3, 0, 0, 0]),
    unit("Ohm", [1, 2, -3, 0, -2, 0]),
    unit("Ohm.m", [1, 3, -3, 0, -2, 0]),
    unit("kg/m3", [1, -3, 0, 0, 0, 0]),
    unit("J/(kg.K)", [0, 2, -2, -1, 0, 0]),
    unit("J/K", [1, 2, -2, -1, 0, 0]),
    unit("W/(m2.K)", [1, 0, -3, -1, 0, 0]),
    unit("W/(m.K)", [1, 1, -3, -1, 0, 0]),
    unit("m2/s", [0, 2, -1, 0, 0, 0]),
    unit("Pa", [1, -1, -2, 0, 0, 0]),
    unit("Pa/K", [1, -1, -2, -1, 0, 0]),
];

pub const WIRINGS: &[(i32, &str, &str)] = &[
    (
        Wiring::Series as i32,
        "series",
        "One current flows through the springs of a wheel in turn",
    ),
    (
        Wiring::Parallel as i32,
        "parallel",
        "The springs of a wheel share the current",
    ),
];

pub static ENUMERATIONS: &[Enumeration] = &[
    Enumeration {
        name: "Wiring",
        description: "Electrical connection of the SMA springs of one wheel",
        items: WIRINGS,
    },
    INVALID_INPUTS_TYPE,
];

/// The largest heater current an input takes [A]: eight times the 12 A of the project's
/// closing pulses.
pub const I_MAX: f64 = 100.0;
/// The fastest forward speed an input takes [m/s] (the robot's speed set-point bound).
pub const V_MAX: f64 = crate::robot_fmu::variables::V_MAX;
/// The longest SMA spring an input takes [m] (the robot's bound on L1_0).
pub const L1_MAX: f64 = 1.0;
/// The fastest rate of a spring length an input takes [m/s]; the paper's forced runs stay
/// below 3 m/s.
pub const L1_DOT_MAX: f64 = 100.0;

/// All variables; the value reference of a variable is its position in this table.
pub static VARIABLES: &[V] = &[
    input(
        "I_A",
        0,
        "A",
        "Heater current of the SMA springs of wheel A (left)",
    )
    .min(-I_MAX)
    .max(I_MAX),
    input(
        "I_B",
        1,
        "A",
        "Heater current of the SMA springs of wheel B (right)",
    )
    .min(-I_MAX)
    .max(I_MAX),
    input("T_amb", 2, "K", "Ambient air temperature")
        .min(T_AMB_MIN)
        .max(T_AMB_MAX),
    input(
        "v",
        3,
        "m/s",
        "Forward speed of the robot (forced convection; 0 is still air)",
    )
    .min(-V_MAX)
    .max(V_MAX),
    input(
        "L1_A",
        4,
        "m",
        "Length of the SMA springs of wheel A (the robot's output L1_A)",
    )
    .min(0.0)
    .max(L1_MAX),
    input(
        "L1_B",
        5,
        "m",
        "Length of the SMA springs of wheel B (the robot's output L1_B)",
    )
    .min(0.0)
    .max(L1_MAX),
    input(
        "L1_A_dot",
        6,
        "m/s",
        "Rate of the length of the SMA springs of wheel A (the robot's output L1_A_dot)",
    )
    .min(-L1_DOT_MAX)
    .max(L1_DOT_MAX),
    input(
        "L1_B_dot",
        7,
        "m/s",
        "Rate of the length of the SMA springs of wheel B (the robot's output L1_B_dot)",
    )
    .min(-L1_DOT_MAX)
    .max(L1_DOT_MAX),
    V::new(
        "T_A",
        "K",
        "Lumped temperature of the SMA springs of wheel A",
        Access::State(0),
    )
    .nominal(300.0),
    V::new(
        "T_B",
        "K",
        "Lumped temperature of the SMA springs of wheel B",
        Access::State(1),
    )
    .nominal(300.0),
    V::new(
        "der(T_A)",
        "K/s",
        "Heating rate of wheel A",
        Access::Derivative(0),
    ),
    V::new(
        "der(T_B)",
        "K/s",
        "Heating rate of wheel B",
        Access::Derivative(1),
    ),
    output!("P_el", "W", "Electric power of both heaters", |o| o.p_el),
    output!("P_el_A", "W", "Electric power I_A^2 R_e of wheel A", |o| o
        .wheel_a
        .p_el),
    output!("P_el_B", "W", "Electric power I_B^2 R_e of wheel B", |o| o
        .wheel_b
        .p_el),
    output!(
        "P_conv_A",
        "W",
        "Heat lost to the air by wheel A's springs",
        |o| o.wheel_a.p_conv
    ),
    output!(
        "P_conv_B",
        "W",
        "Heat lost to the air by wheel B's springs",
        |o| o.wheel_b.p_conv
    ),
    output!(
        "Q_tm_A",
        "W",
        "Thermomechanical heat released in wheel A's springs, n T dF/dT du/dt",
        |o| o.wheel_a.q_tm
    ),
    output!(
        "Q_tm_B",
        "W",
        "Thermomechanical heat released in wheel B's springs, n T dF/dT du/dt",
        |o| o.wheel_b.q_tm
    ),
    output!(
        "P_mech_A",
        "W",
        "Mechanical power into wheel A's springs, n F du/dt",
        |o| o.wheel_a.p_mech
    ),
    output!(
        "P_mech_B",
        "W",
        "Mechanical power into wheel B's springs, n F du/dt",
        |o| o.wheel_b.p_mech
    ),
    output!(
        "R_e_A",
        "Ohm",
        "Electric resistance of wheel A's springs as wired",
        |o| o.wheel_a.r_e
    ),
    output!(
        "R_e_B",
        "Ohm",
        "Electric resistance of wheel B's springs as wired",
        |o| o.wheel_b.r_e
    ),
    output!(
        "xi_austenite_A",
        "1",
        "Austenite fraction implied by the temperature of wheel A",
        |o| o.wheel_a.austenite
    ),
    output!(
        "xi_austenite_B",
        "1",
        "Austenite fraction implied by the temperature of wheel B",
        |o| o.wheel_b.austenite
    ),
    output!(
        "h_film",
        "W/(m2.K)",
        "Convective film coefficient (natural and forced)",
        |o| o.h
    ),
    V::new(
        "wiring",
        "",
        "Electrical connection of the springs of one wheel",
        Access::Integer {
            get: |p: &FmuParams| p.model.wiring as i32,
            set: |p: &mut FmuParams, v: i32| {
                p.model.wiring = Wiring::from_int(v).ok_or("1 = series, 2 = parallel")?;
                Ok(())
            },
            enumeration: Some("Wiring"),
        },
    ),
    param!(
        "rho_e_martensite",
        "Ohm.m",
        "Electrical resistivity of martensite NiTi",
        rho_e_martensite
    ),
    param!(
        "rho_e_austenite",
        "Ohm.m",
        "Electrical resistivity of austenite NiTi",
        rho_e_austenite
    ),
    param!("density", "kg/m3", "Density of NiTi", density),
    param!(
        "specific_heat",
        "J/(kg.K)",
        "Specific heat of NiTi",
        specific_heat
    ),
    param!(
        "h_natural",
        "W/(m2.K)",
        "Natural-convection film coefficient of the wire in still air",
        h_natural
    ),
    param!(
        "air_conductivity",
        "W/(m.K)",
        "Thermal conductivity of air at the film temperature",
        air_conductivity
    ),
    param!(
        "air_viscosity",
        "m2/s",
        "Kinematic viscosity of air at the film temperature",
        air_viscosity
    ),
    param!("air_prandtl", "1", "Prandtl number of air", air_prandtl),
    param!(
        "air_speed_factor",
        "1",
        "Air speed across the wires per unit forward speed of the robot",
        air_speed_factor
    )
    .min(0.0),
    param!(
        "c1",
        "Pa/K",
        "Falk coefficient c1 of the SMA springs (as the robot's)",
        spring.c1
    ),
    param!(
        "c2",
        "Pa",
        "Falk coefficient c2 of the SMA springs (as the robot's)",
        spring.c2
    ),
    param!(
        "c3",
        "Pa",
        "Falk coefficient c3 of the SMA springs (as the robot's)",
        spring.c3
    ),
    param!(
        "T_M",
        "K",
        "Martensite temperature of the SMA (as the robot's)",
        spring.t_m
    )
    .min(T_SMA_MIN)
    .max(T_SMA_MAX),
    param!("d_S", "m", "Wire diameter of an SMA spring", spring.d_s),
    param!("D_S", "m", "Coil diameter of an SMA spring", spring.big_d_s),
    param!(
        "N_S",
        "1",
        "Number of active coils of an SMA spring",
        spring.n_s
    ),
    param!(
        "n_SMA",
        "1",
        "Number of SMA springs around each wheel",
        spring.count
    ),
    param!(
        "L1_0",
        "m",
        "Stress-free length of one SMA spring (as the robot's)",
        spring.l1_0
    )
    .max(1.0),
    V::new(
        "C_wheel",
        "J/K",
        "Heat capacity of the SMA springs of one wheel",
        Access::Calculated(|f: &HeaterFmu| f.heater.heat_capacity()),
    ),
    V::new(
        "wire_length",
        "m",
        "Wire length of one SMA spring (pi D_S N_S)",
        Access::Calculated(|f: &HeaterFmu| f.heater.wire_length()),
    ),
    V::new(
        "T_A_austenite",
        "K",
        "Austenite temperature of the Falk law",
        Access::Calculated(|f: &HeaterFmu| f.heater.t_austenite()),
    ),
    // Appended last, so earlier value references stay.
    crate::table_invalid_inputs!(FmuParams, policy.invalid_inputs),
    crate::table_max_steps!(FmuParams, policy.max_steps),
    crate::table_inputs_held!(),
];

include!(concat!(env!("OUT_DIR"), "/guid_SmaHeater.rs"));

static INFO: ModelInfo<HeaterFmu> = ModelInfo {
    identifier: MODEL_IDENTIFIER,
    guid: GUID,
    token: TOKEN,
    description: "Thermal plant of the SMA springs of the origami-wheel robot: Joule heating, \
                  convection and the thermomechanical heat of the Falk springs",
    documentation: "<p>One lumped temperature per wheel for the 8 SMA springs that close it \
         (docs/HEATER.md): C dT/dt = I<sup>2</sup> R<sub>e</sub>(T) - h(v) S (T - \
         T<sub>amb</sub>) + n T (dF/dT) du/dt, with the resistivity blended between \
         martensite and austenite, natural and forced convection (the robot's speed \
         <code>v</code>), and the thermomechanical heat of the robot's own Falk law (u = L1 - \
         L1_0 from the robot's outputs <code>L1_A</code>, <code>L1_A_dot</code>, ...). Its \
         outputs <code>T_A</code>, <code>T_B</code> are the robot's temperature inputs.</p>",
    author: "The origami_robot developers",
    copyright: "Copyright 2026 the origami_robot developers",
    license: "MIT",
    generation_date: "2026-12-16T00:00:00Z",
    nx: NX,
    nu: NU,
    nd: 0,
    event_indicators: &[],
    variables: VARIABLES,
    units: UNITS,
    enumerations: ENUMERATIONS,
    arrays: &[],
    experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 60.0,
        tolerance: 1e-6,
        step_size: 0.01,
    },
};

impl FmuModel for HeaterFmu {
    type Params = FmuParams;
    type Derived = HeaterOutputs;
    type Outputs = HeaterOutputs;
    type DualPoint = DualPoint;
    type Costly = ();

    fn info() -> &'static ModelInfo<Self> {
        &INFO
    }

    fn build(p: &FmuParams) -> Result<Self, ModelError> {
        Ok(HeaterFmu {
            heater: Heater::new(p.model)?,
        })
    }

    fn policy(p: &FmuParams) -> Policy {
        p.policy
    }

    fn start_state(&self, x: &mut [f64]) -> Result<(), ModelError> {
        let mut u = [0.0; NU];
        Self::start_inputs(&mut u);
        x.copy_from_slice(&self.heater.default_state(u[2]));
        Ok(())
    }

    fn start_inputs(u: &mut [f64]) {
        let d = HeaterInputs::default();
        let l1_0 = HeaterParams::default().spring.l1_0;
        u.copy_from_slice(&[d.i_a, d.i_b, d.t_amb, d.v, l1_0, l1_0, 0.0, 0.0]);
    }

    fn check_inputs(u: &[f64]) -> Result<(), ModelError> {
        const NAMES: [&str; NU] = [
            "I_A", "I_B", "T_amb", "v", "L1_A", "L1_B", "L1_A_dot", "L1_B_dot",
        ];
        all_finite(NAMES.into_iter().zip(u.iter().copied()))?;
        ambient_input("T_amb", u[2])
    }

    fn derivatives(&self, at: &At, dx: &mut [f64]) -> Result<HeaterOutputs, ModelError> {
        let x = [at.x[0], at.x[1]];
        let mut d = [0.0; NX];
        let out = self
            .heater
            .derivatives(&x, &inputs_of(&self.heater, at.u), &mut d)?;
        dx.copy_from_slice(&d);
        Ok(out)
    }

    fn outputs(&self, _at: &At, derived: &HeaterOutputs) -> HeaterOutputs {
        *derived
    }

    fn costly_outputs(&self, _at: &At, _derived: &Self::Derived) -> Result<(), ModelError> {
        Ok(())
    }

    fn eval_dual(&self, at: &At, seed_x: &[f64], seed_u: &[f64]) -> DualPoint {
        let x = [
            Dual64::new(at.x[0], seed_x[0]),
            Dual64::new(at.x[1], seed_x[1]),
        ];
        let u: [Dual64; NU] = std::array::from_fn(|i| Dual64::new(at.u[i], seed_u[i]));
        let mut dx = [Dual64::from(0.0); NX];
        let outputs = self
            .heater
            .derivatives_unchecked(&x, &inputs_of(&self.heater, &u), &mut dx);
        DualPoint { dx, outputs }
    }

    fn dual_derivative(point: &DualPoint, i: usize) -> f64 {
        point.dx[i].eps
    }

    fn structure_samples() -> Result<Vec<StructureSample<Self>>, ModelError> {
        // Temperatures across the transformation, currents, speeds and spring motion.
        let l1_0 = HeaterParams::default().spring.l1_0;
        let mut points = Vec::new();
        for k in 0..12 {
            let f = k as f64 / 11.0;
            let x = vec![285.0 + 80.0 * f, 350.0 - 60.0 * f];
            let u = vec![
                1.0 + 9.0 * f,
                8.0 - 7.0 * f,
                280.0 + 20.0 * f,
                0.3 + 2.0 * f,
                l1_0 + 0.002 + 0.01 * f,
                l1_0 + 0.012 - 0.009 * f,
                -0.05 + 0.1 * f,
                0.04 - 0.07 * f,
            ];
            points.push((x, u));
        }
        Ok(vec![
            StructureSample {
                params: FmuParams::default(),
                points: points.clone(),
            },
            StructureSample {
                params: FmuParams {
                    model: HeaterParams {
                        wiring: Wiring::Parallel,
                        ..HeaterParams::default()
                    },
                    ..FmuParams::default()
                },
                points,
            },
        ])
    }
}

/// The heater's FMI 2.0 model description.
pub fn model_description_xml() -> Result<String, ModelError> {
    crate::fmi2::xml::model_description_xml::<HeaterFmu>()
}
