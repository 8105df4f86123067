//! The one variable table of the steering controller FMU.
use super::{disc, FmuParams, SteeringFmu};
use crate::fmu::{
    unit, Access, ArrayGroup, Enumeration, Unit, Variable, DEG_C, INVALID_INPUTS_TYPE, RAD,
    RAD_PER_S,
};
use crate::model::params_check::{POSITIVE, T_AMB_MAX, T_AMB_MIN, T_SMA_MAX, T_SMA_MIN};
use crate::model::Real;
use crate::steering::N_WP_MAX;

type V = Variable<SteeringFmu>;

pub static UNITS: &[Unit] = &[
    unit("1", [0, 0, 0, 0, 0, 0]),
    unit("m", [0, 1, 0, 0, 0, 0]),
    unit("s", [0, 0, 1, 0, 0, 0]),
    unit("A", [0, 0, 0, 0, 1, 0]),
    unit("A2/K", [0, 0, 0, -1, 2, 0]),
    unit("A2/(K.s)", [0, 0, -1, -1, 2, 0]),
    Unit {
        display: Some(DEG_C),
        ..unit("K", [0, 0, 0, 1, 0, 0])
    },
    unit("K/rad", [0, 0, 0, 1, 0, -1]),
    unit("K/s", [0, 0, -1, 1, 0, 0]),
    RAD,
    RAD_PER_S,
];

pub static ENUMERATIONS: &[Enumeration] = &[INVALID_INPUTS_TYPE];

/// Value reference of `x_wp[1]`, the first waypoint entry (after the other variables).
pub const FIRST_WAYPOINT: usize = 54;

/// FMI 3.0 shows the waypoints as two arrays of fixed size [`N_WP_MAX`] (`n_wp` of them are
/// used); FMI 2.0 as the scalars `x_wp[k]`, `y_wp[k]`, interleaved in the table.
pub static ARRAYS: &[ArrayGroup] = &[
    ArrayGroup {
        name: "x_wp",
        description: "x of the waypoints (of G, floor frame); the first n_wp are used",
        first: FIRST_WAYPOINT,
        stride: 2,
        len: N_WP_MAX,
    },
    ArrayGroup {
        name: "y_wp",
        description: "y of the waypoints (of G, floor frame); the first n_wp are used",
        first: FIRST_WAYPOINT + 1,
        stride: 2,
        len: N_WP_MAX,
    },
];

const fn input(name: &'static str, i: usize, unit: &'static str, description: &'static str) -> V {
    V::new(name, unit, description, Access::Input(i))
}

const fn held(name: &'static str, i: usize, unit: &'static str, description: &'static str) -> V {
    V::new(name, unit, description, Access::Discrete(i))
}

macro_rules! param {
    ($name:literal, $unit:literal, $desc:literal, $($field:ident).+) => {
        // > 0 unless the table says `.min(0.0)` (SteeringParams::validate).
        $crate::table_param!(FmuParams, $name, $unit, $desc, model.$($field).+).min(POSITIVE)
    };
}

/// The table: the given variables, then the waypoint coordinates `x_wp[k]`, `y_wp[k]` (k
/// from 1, the structured naming of arrays), then the variables appended after them.
macro_rules! with_waypoints {
    ([$($head:expr),* $(,)?] $($i:literal => $k:literal),* ; [$($tail:expr),* $(,)?]) => {
        &[
            $($head,)*
            $(
                V::new(
                    concat!("x_wp[", $k, "]"),
                    "m",
                    concat!("x of waypoint ", $k, " (of G, floor frame)"),
                    Access::Param {
                        get: |p: &FmuParams| p.model.x_wp[$i],
                        set: |p: &mut FmuParams, v: Real| p.model.x_wp[$i] = v,
                    },
                ),
                V::new(
                    concat!("y_wp[", $k, "]"),
                    "m",
                    concat!("y of waypoint ", $k, " (of G, floor frame)"),
                    Access::Param {
                        get: |p: &FmuParams| p.model.y_wp[$i],
                        set: |p: &mut FmuParams, v: Real| p.model.y_wp[$i] = v,
                    },
                ),
            )*
            $($tail,)*
        ]
    };
}

/// The largest temperature difference a margin or trim takes [K]: the span of the SMA
/// temperatures the models take.
pub const T_SPAN: Real = T_SMA_MAX - T_SMA_MIN;
/// The shortest sample period [s]: a thousand samples per simulated second, 50 times the
/// default rate; shorter periods make every communication step a long run of time events.
pub const T_S_MIN: Real = 1e-3;
/// The longest sample period [s]: the SMA temperatures change by several kelvin per second
/// while a wheel is heated, so a slower controller cannot hold a set point.
pub const T_S_MAX: Real = 1.0;

/// All variables; the value reference of a variable is its position in this table.
pub static VARIABLES: &[V] = with_waypoints!([

    input("x_G", 0, "m", "x position of the robot's axle midpoint G"),
    input("y_G", 1, "m", "y position of the robot's axle midpoint G"),
    input("Phi", 2, "rad", "Heading of the robot (counter-clockwise, unwrapped)"),
    input("T_A", 3, "K", "SMA temperature of wheel A (left)")
        .min(T_SMA_MIN)
        .max(T_SMA_MAX),
    input("T_B", 4, "K", "SMA temperature of wheel B (right)")
        .min(T_SMA_MIN)
        .max(T_SMA_MAX),
    held("I_A", disc::I_A, "A", "Heater current of wheel A (held between samples)"),
    held("I_B", disc::I_B, "A", "Heater current of wheel B (held between samples)"),
    held(
        "waypoint",
        disc::WAYPOINT,
        "1",
        "Index of the waypoint steered to (0-based; n_wp when all are passed)",
    ),
    held(
        "mode",
        disc::MODE,
        "1",
        "0 straight, 1 turning left, 2 turning right, 3 releasing both wheels, 4 fault \
         (current too low), 5 done",
    ),
    held(
        "unreachable",
        disc::UNREACHABLE,
        "1",
        "1 while the last waypoint given up as unreachable is flagged, else 0",
    ),
    held(
        "n_unreachable",
        disc::N_UNREACHABLE,
        "1",
        "Number of waypoints given up as unreachable",
    ),
    held(
        "current_too_low",
        disc::CURRENT_TOO_LOW,
        "1",
        "1 if the current limit cannot close a wheel (both currents are then off), else 0",
    ),
    held(
        "saturated",
        disc::SATURATED,
        "1",
        "1 if a heater current is at its limit I_max, else 0",
    ),
    held(
        "guard",
        disc::GUARD,
        "1",
        "1 if a current was cut by the T_max guard, else 0",
    ),
    held(
        "heading_error",
        disc::HEADING_ERROR,
        "rad",
        "Heading error to the look-ahead point",
    ),
    held(
        "predicted_error",
        disc::PREDICTED_ERROR,
        "rad",
        "Heading error predicted from the yaw rate (what the turn decision uses)",
    ),
    held("yaw_rate", disc::YAW_RATE, "rad/s", "Filtered yaw rate"),
    param!("T_s", "s", "Sample period", t_s).max(T_S_MAX).min(T_S_MIN),
    crate::table_count!(
        FmuParams,
        "n_wp",
        "Number of waypoints in use (1 .. 32)",
        N_WP_MAX,
        model.n_wp
    ),
    param!("r_accept", "m", "A waypoint counts as reached within this distance", r_accept),
    param!(
        "r_pass",
        "m",
        "A waypoint behind the robot within this distance counts as passed",
        r_pass
    ),
    param!("t_lead", "s", "Extra lead of the switch to the next waypoint", t_lead).min(0.0),
    param!("lookahead", "m", "Look-ahead distance along the segment", lookahead).min(0.0),
    param!("I_max", "A", "Current limit of each heater", i_max).min(0.0),
    param!(
        "T_max",
        "K",
        "Highest SMA temperature ever allowed (overheating degrades NiTi)",
        t_max
    ).min(T_SMA_MIN).max(T_SMA_MAX),
    param!(
        "T_guard",
        "K",
        "The current is cut when T >= T_max - T_guard",
        t_guard
    ).max(T_SPAN).min(0.0),
    param!("T_close", "K", "Temperature above which an open wheel snaps closed", t_close).min(T_SMA_MIN).max(T_SMA_MAX),
    param!("T_open", "K", "Temperature below which a closed wheel reopens", t_open).min(T_SMA_MIN).max(T_SMA_MAX),
    param!(
        "T_confirm",
        "K",
        "Margin past T_close / T_open that confirms a phase change",
        t_confirm
    ).max(T_SPAN).min(0.0),
    param!("T_heat", "K", "Set point while closing a wheel", t_heat).min(T_SMA_MIN).max(T_SMA_MAX),
    param!("T_hold", "K", "Set point holding a closed wheel", t_hold).min(T_SMA_MIN).max(T_SMA_MAX),
    param!("T_ready", "K", "Set point holding an open wheel ready to close", t_ready).min(T_SMA_MIN).max(T_SMA_MAX),
    param!(
        "k_trim",
        "K/rad",
        "Set-point trim per radian of predicted heading error while driving straight",
        k_trim
    ).min(0.0),
    param!("trim_max", "K", "Largest trim of one wheel's set point", trim_max).max(T_SPAN).min(0.0),
    param!("e_on", "rad", "Predicted heading error that starts a turn", e_on),
    param!("e_off", "rad", "Predicted heading error that ends a turn", e_off).min(0.0),
    param!(
        "omega_settle",
        "rad/s",
        "A counter-turn waits until the yaw rate is below this",
        omega_settle
    ).min(0.0),
    param!("t_yaw", "s", "Yaw decay time once both wheels are equal", t_yaw).min(0.0),
    param!("t_brake", "s", "Time to close the open wheel and for it to snap", t_brake).min(0.0),
    param!(
        "t_release_min",
        "s",
        "Both closed wheels are released only this far (in time) from the waypoint",
        t_release_min
    ).min(0.0),
    param!(
        "T_sync",
        "K",
        "While releasing, the cooler wheel is held this far below the hotter",
        t_sync
    ).min(0.0).max(T_SPAN),
    param!(
        "heat_rate",
        "K/s",
        "Heating rate at the current limit (for the turn-onset latency)",
        heat_rate
    ),
    param!(
        "tau_cool",
        "s",
        "Cooling time constant of a wheel (for the turn-onset latency)",
        tau_cool
    ),
    param!(
        "T_amb",
        "K",
        "Ambient temperature assumed for the turn-onset latency",
        t_amb
    ).min(T_AMB_MIN).max(T_AMB_MAX),
    param!(
        "omega_mismatch",
        "rad/s",
        "Yaw rate that contradicts a straight phase estimate; a turn estimate needs at least this, the estimated way",
        omega_mismatch
    ),
    param!(
        "t_mismatch",
        "s",
        "How long the contradiction must last to heat both wheels closed (knocked to an unknown branch)",
        t_mismatch
    ),

    param!("t_filter", "s", "Time constant of the yaw-rate filter", t_filter).min(0.0),
    param!("k_p", "A2/K", "Proportional gain of the temperature loops, on I^2", k_p).min(0.0),
    param!("k_i", "A2/(K.s)", "Integral gain of the temperature loops", k_i).min(0.0),
    param!(
        "t_no_progress",
        "s",
        "A waypoint without progress for this long is unreachable",
        t_no_progress
    ),
    param!("progress_min", "m", "Distance improvement that counts as progress", progress_min).min(0.0),
    param!(
        "rate_min",
        "K/s",
        "Heating rate below which the current limit is too low (with t_stall)",
        rate_min
    ).min(0.0),
    param!(
        "t_stall",
        "s",
        "How long a heating rate below rate_min flags the current as too low",
        t_stall
    ),
    param!(
        "t_close_timeout",
        "s",
        "Failing to close a wheel within this time flags the current as too low",
        t_close_timeout
    ),
] 0 => "1", 1 => "2", 2 => "3", 3 => "4", 4 => "5", 5 => "6", 6 => "7", 7 => "8",
    8 => "9", 9 => "10", 10 => "11", 11 => "12", 12 => "13", 13 => "14", 14 => "15",
    15 => "16", 16 => "17", 17 => "18", 18 => "19", 19 => "20", 20 => "21", 21 => "22",
    22 => "23", 23 => "24", 24 => "25", 25 => "26", 26 => "27", 27 => "28", 28 => "29",
    29 => "30", 30 => "31", 31 => "32";
    // Appended after the waypoints, so earlier value references stay.
    [
        crate::table_invalid_inputs!(FmuParams, policy.invalid_inputs),
        param!(
            "t_wrong_way",
            "s",
            "How long a turn the other way than estimated, faster than omega_mismatch, must last",
            t_wrong_way
        ),
        crate::table_max_steps!(FmuParams, policy.max_steps),
        crate::table_inputs_held!(),
    ]
);
