//! The one variable table of the robot FMU. Everything that names a variable comes from
//! [`VARIABLES`]: value references (the position in the table), get/set dispatch in the FMI
//! layers, the model descriptions (including `derivative=` indices and `ModelStructure`) and
//! the documentation. Start values are never written here: they are read from
//! [`crate::model::RobotParams::default`], [`Robot::default_state`] and [`Inputs::default`].
use super::{contact_dual, DualPoint, FmuParams, LiftOff, RobotFmu};
use crate::fmu::{
    unit, Access, Enumeration, Unit, Variable, DEG_C, INVALID_INPUTS_TYPE, RAD, RAD_PER_S,
};
use crate::model::params_check::{POSITIVE, T_SMA_MAX, T_SMA_MIN};
use crate::model::{idx, DriveMode, Outputs, Real, Robot};

type V = Variable<RobotFmu>;

/// Items of the `DriveMode` enumeration type.
pub const DRIVE_MODES: &[(i32, &str, &str)] = &[
    (
        DriveMode::Torque as i32,
        "torque",
        "The motor torques tau_A, tau_B are inputs",
    ),
    (
        DriveMode::Speed as i32,
        "speed",
        "A speed servo applies one common torque so that v follows v_ref (time constant T_v)",
    ),
];

/// Items of the `LiftOff` enumeration type.
pub const LIFT_OFF: &[(i32, &str, &str)] = &[
    (
        LiftOff::Ignore as i32,
        "ignore",
        "No check: the event indicators are constant 1 and cost nothing",
    ),
    (
        LiftOff::Warn as i32,
        "warn",
        "A warning, once per run and wheel, the first time its normal force is negative",
    ),
    (
        LiftOff::Stop as i32,
        "stop",
        "The run ends where a normal force crosses zero (fmi2Discard in Co-Simulation, \
         terminateSimulation in Model Exchange)",
    ),
];

pub static ENUMERATIONS: &[Enumeration] = &[
    Enumeration {
        name: "DriveMode",
        description: "How the wheels are driven",
        items: DRIVE_MODES,
    },
    Enumeration {
        name: "LiftOff",
        description: "What the FMU does when the floor would have to pull a wheel down",
        items: LIFT_OFF,
    },
    INVALID_INPUTS_TYPE,
];

pub static UNITS: &[Unit] = &[
    unit("1", [0, 0, 0, 0, 0, 0]),
    unit("m", [0, 1, 0, 0, 0, 0]),
    unit("kg", [1, 0, 0, 0, 0, 0]),
    unit("s", [0, 0, 1, 0, 0, 0]),
    Unit {
        display: Some(DEG_C),
        ..unit("K", [0, 0, 0, 1, 0, 0])
    },
    RAD,
    unit("N", [1, 1, -2, 0, 0, 0]),
    unit("N.m", [1, 2, -2, 0, 0, 0]),
    unit("J", [1, 2, -2, 0, 0, 0]),
    unit("W", [1, 2, -3, 0, 0, 0]),
    unit("Pa", [1, -1, -2, 0, 0, 0]),
    unit("Pa/K", [1, -1, -2, -1, 0, 0]),
    unit("N/m", [1, 0, -2, 0, 0, 0]),
    unit("N.s/m", [1, 0, -1, 0, 0, 0]),
    unit("N.m.s/rad", [1, 2, -1, 0, 0, -1]),
    unit("m/s", [0, 1, -1, 0, 0, 0]),
    unit("m/s2", [0, 1, -2, 0, 0, 0]),
    RAD_PER_S,
    unit("rad/s2", [0, 0, -2, 0, 0, 1]),
];

const fn input(name: &'static str, i: usize, unit: &'static str, description: &'static str) -> V {
    V::new(name, unit, description, Access::Input(i))
}

const fn state(
    name: &'static str,
    i: usize,
    unit: &'static str,
    nominal: Real,
    description: &'static str,
) -> V {
    V::new(name, unit, description, Access::State(i)).nominal(nominal)
}

const fn der(name: &'static str, i: usize, unit: &'static str, description: &'static str) -> V {
    V::new(name, unit, description, Access::Derivative(i))
}

macro_rules! output {
    // One formula for GetReal and for the exact derivatives (`Robot::outputs_with`).
    ($($t:tt)*) => { $crate::table_output!(Outputs, DualPoint, $($t)*) };
}

macro_rules! costly {
    // A contact force: one formula on the f64 costly outputs and on their duals.
    ($name:literal, $unit:literal, $desc:literal, |$c:ident| $get:expr) => {
        V::new(
            $name,
            $unit,
            $desc,
            Access::Costly {
                get: |$c: &crate::model::ContactForces<Real>| $get,
                exact: |m, at, sx, su| {
                    let $c = &contact_dual(m, at, sx, su);
                    $get.eps
                },
            },
        )
    };
}

macro_rules! param {
    ($name:literal, $unit:literal, $desc:literal, $($field:ident).+) => {
        // Every parameter of the robot is a length, mass, modulus, coefficient or count: > 0
        // unless the table says `.min(0.0)` (RobotParams::validate).
        $crate::table_param!(FmuParams, $name, $unit, $desc, physics.$($field).+).min(POSITIVE)
    };
}

macro_rules! calculated {
    ($name:literal, $unit:literal, $desc:literal, |$r:ident| $get:expr) => {
        V::new(
            $name,
            $unit,
            $desc,
            Access::Calculated(|f: &RobotFmu| {
                let $r: &Robot = &f.robot;
                $get
            }),
        )
    };
}

/// The largest motor torque an input takes [N.m]: 7000 times the 0.0141 N.m of the paper's
/// cruise (Sec. 5).
pub const TAU_MAX: Real = 100.0;
/// The largest soil force an input takes [N]: 1000 times the paper's 10 N forcing.
pub const F_MAX: Real = 1e4;
/// The fastest speed set-point [m/s]: 50 times the paper's 2 m/s.
pub const V_MAX: Real = 100.0;
/// The shortest time constant of the speed servo [s]; shorter ones make the equations stiffer
/// than an explicit solver can follow at any useful cost.
pub const T_V_MIN: Real = 1e-3;
/// The largest sector angle of the waterbomb cell [rad]: the double just below pi/2.
pub const LAMBDA_MAX: Real = 1.5707963267948963;

/// All variables; the value reference of a variable is its position in this table.
pub static VARIABLES: &[V] = &[
    // Inputs (start values from Inputs::default()).
    input(
        "T_A",
        0,
        "K",
        "Temperature of the SMA springs of wheel A (left)",
    )
    .min(T_SMA_MIN)
    .max(T_SMA_MAX),
    input(
        "T_B",
        1,
        "K",
        "Temperature of the SMA springs of wheel B (right)",
    )
    .min(T_SMA_MIN)
    .max(T_SMA_MAX),
    input(
        "tau_A",
        2,
        "N.m",
        "Motor torque on wheel A (used in torque drive mode)",
    ).min(-TAU_MAX).max(TAU_MAX),
    input(
        "tau_B",
        3,
        "N.m",
        "Motor torque on wheel B (used in torque drive mode)",
    ).min(-TAU_MAX).max(TAU_MAX),
    input(
        "F_A",
        4,
        "N",
        "Soil force on the radius coordinate of wheel A (positive opens the wheel)",
    ).min(-F_MAX).max(F_MAX),
    input(
        "F_B",
        5,
        "N",
        "Soil force on the radius coordinate of wheel B (positive opens the wheel)",
    ).min(-F_MAX).max(F_MAX),
    input(
        "v_ref",
        6,
        "m/s",
        "Forward-speed setpoint of the speed servo (used in speed drive mode)",
    ).min(-V_MAX).max(V_MAX),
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
        "L1_A_dot",
        "m/s",
        "Rate of change of the length of the SMA springs of wheel A",
        |o| o.l1_a_dot
    ),
    output!(
        "L1_B_dot",
        "m/s",
        "Rate of change of the length of the SMA springs of wheel B",
        |o| o.l1_b_dot
    ),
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
    V::new(
        "drive_mode",
        "",
        "How the wheels are driven: torque (tau_A, tau_B are inputs) or speed (servo on v_ref)",
        Access::Integer {
            get: |p: &FmuParams| p.physics.drive_mode as i32,
            set: |p: &mut FmuParams, v: i32| {
                p.physics.drive_mode = DriveMode::from_int(v).ok_or("1 = torque, 2 = speed")?;
                Ok(())
            },
            enumeration: Some("DriveMode"),
        },
    ),
    param!("xi", "N.s/m", "Origami (radial) viscous damping", xi).min(0.0),
    param!(
        "xi_w",
        "N.m.s/rad",
        "Wheel rolling-resistance coefficient",
        xi_w
    ).min(0.0),
    param!("m_G", "kg", "Chassis mass", chassis.m_g),
    param!(
        "m_W",
        "kg",
        "Mass of one wheel including its two end plates",
        wheel.m_w
    ),
    param!("M", "kg", "Mass of one acrylic end plate", wheel.m_plate).min(0.0),
    param!(
        "r_plate",
        "m",
        "Radius of an end plate (a uniform disc)",
        wheel.r_plate
    ).min(0.0),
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
    ).min(0.0),
    param!(
        "chassis_ly",
        "m",
        "Chassis box length along the axle",
        chassis.ly
    ).min(0.0),
    param!("chassis_lz", "m", "Chassis box height", chassis.lz).min(0.0),
    param!("g", "m/s2", "Gravitational acceleration", g).min(0.0),
    param!(
        "T_v",
        "s",
        "Time constant of the speed servo (speed drive mode only)",
        t_v
    ).min(T_V_MIN),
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
    param!("T_M", "K", "Martensite temperature of the SMA", sma.t_m).min(T_SMA_MIN).max(T_SMA_MAX),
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
    ).min(0.0),
    param!(
        "L1_0",
        "m",
        "Stress-free (austenite) length of one SMA spring",
        sma.l1_0
    )
    // A spring longer than 1 m on a wheel of 0.16 m radius is a typing error.
    .max(1.0),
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
    )
    // A spring longer than 1 m on a wheel of 0.16 m radius is a typing error.
    .max(1.0),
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
    ).min(0.0),
    param!(
        "lambda",
        "rad",
        "Sector angle lambda of the waterbomb cell (Eq. 6)",
        cell.lambda
    )
    // lambda < pi/2: the largest double below it.
    .max(LAMBDA_MAX),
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
    // The floor's reactions (computed only when requested: about 80 evaluations).
    costly!(
        "N_A",
        "N",
        "Normal force of the floor on wheel A, upward (negative: the bilateral contact pulls; a real wheel would lift off)",
        |c| c.n_a
    ),
    costly!(
        "N_B",
        "N",
        "Normal force of the floor on wheel B, upward (negative: the bilateral contact pulls; a real wheel would lift off)",
        |c| c.n_b
    ),
    costly!(
        "F_lat",
        "N",
        "Lateral force of the floor at H, towards the robot's left (the no-side-slip constraint)",
        |c| c.f_lat
    ),
    V::new(
        "contact_ok",
        "1",
        "1 while the floor pushes on both wheels (N_A, N_B >= 0), 0 while the bilateral contact \
         holds a wheel down (the real robot would hop)",
        Access::Costly {
            get: |c| f64::from(u8::from(c.n_a >= 0.0 && c.n_b >= 0.0)),
            exact: |_, _, _, _| 0.0,
        },
    ),
    // Appended after the contact outputs, so earlier value references stay.
    V::new(
        "lift_off",
        "",
        "What the FMU does when the floor would have to pull a wheel down (a negative N_A or \
         N_B): ignore, warn (once per run and wheel) or stop the run at the crossing",
        Access::Integer {
            get: |p: &FmuParams| p.lift_off as i32,
            set: |p: &mut FmuParams, v: i32| {
                p.lift_off = LiftOff::from_int(v).ok_or("1 = ignore, 2 = warn, 3 = stop")?;
                Ok(())
            },
            enumeration: Some("LiftOff"),
        },
    ),
    crate::table_invalid_inputs!(FmuParams, policy.invalid_inputs),
    // The built-in soil force (Sec. 5 of the paper), appended last.
    crate::table_param!(
        FmuParams,
        "delta1",
        "N",
        "Built-in soil force on both wheels, added to F_A and F_B: F_i = delta1 sin(omega1 t + \
         rho) + delta2_i sin(omega2 t + rho); amplitude of the first harmonic (0 with delta2_A \
         = delta2_B = 0: off)",
        forcing.delta1
    ),
    crate::table_param!(
        FmuParams,
        "omega1",
        "rad/s",
        "Built-in soil force: angular frequency of the first harmonic",
        forcing.omega1
    ),
    V::new(
        "delta2_A",
        "N",
        "Built-in soil force: amplitude of the second harmonic on wheel A",
        Access::Param {
            get: |p: &FmuParams| p.forcing.delta2[0],
            set: |p: &mut FmuParams, v: f64| p.forcing.delta2[0] = v,
        },
    ),
    V::new(
        "delta2_B",
        "N",
        "Built-in soil force: amplitude of the second harmonic on wheel B",
        Access::Param {
            get: |p: &FmuParams| p.forcing.delta2[1],
            set: |p: &mut FmuParams, v: f64| p.forcing.delta2[1] = v,
        },
    ),
    crate::table_param!(
        FmuParams,
        "omega2",
        "rad/s",
        "Built-in soil force: angular frequency of the second harmonic",
        forcing.omega2
    ),
    crate::table_param!(
        FmuParams,
        "rho",
        "rad",
        "Built-in soil force: phase of both harmonics",
        forcing.rho
    ),
    // The soil forces the equations see, appended after the built-in force's parameters.
    output!(
        "F_A_applied",
        "N",
        "Soil force on the radius of wheel A that the equations see: the input F_A plus the \
         built-in soil force",
        |o| o.f_a
    ),
    output!(
        "F_B_applied",
        "N",
        "Soil force on the radius of wheel B that the equations see: the input F_B plus the \
         built-in soil force",
        |o| o.f_b
    ),
    // The FMU's bound on the work of a step and its count of held inputs, appended last.
    crate::table_max_steps!(FmuParams, policy.max_steps),
    crate::table_inputs_held!(),
];
