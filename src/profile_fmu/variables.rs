//! The one variable table of the current-profile FMU.
use super::{DualPoint, FmuParams, ProfileFmu, ProfileOutputs};
use crate::fmu::{unit, Access, ArrayGroup, Unit, Variable};
use crate::model::Real;
use crate::profile::{I_MAX, N_POINTS_MAX};

type V = Variable<ProfileFmu>;

pub static UNITS: &[Unit] = &[
    unit("1", [0, 0, 0, 0, 0, 0]),
    unit("s", [0, 0, 1, 0, 0, 0]),
    unit("A", [0, 0, 0, 0, 1, 0]),
];

/// Value reference of `t_pt[1]`, the first point entry (after the other variables).
pub const FIRST_POINT: usize = 3;

/// FMI 3.0 shows the points as three arrays of fixed size [`N_POINTS_MAX`] (`n_points` of
/// them are used); FMI 2.0 as the scalars `t_pt[k]`, `I_A_pt[k]`, `I_B_pt[k]`, interleaved.
pub static ARRAYS: &[ArrayGroup] = &[
    point_array(
        "t_pt",
        "Times of the points [s], increasing; the first n_points are used",
        0,
    ),
    point_array(
        "I_A_pt",
        "Current I_A at each point [A]; the first n_points are used",
        1,
    ),
    point_array(
        "I_B_pt",
        "Current I_B at each point [A]; the first n_points are used",
        2,
    ),
];

const fn point_array(name: &'static str, description: &'static str, k: usize) -> ArrayGroup {
    ArrayGroup {
        name,
        description,
        first: FIRST_POINT + k,
        stride: 3,
        len: N_POINTS_MAX,
    }
}

macro_rules! output {
    ($($t:tt)*) => { $crate::table_output!(ProfileOutputs<f64>, DualPoint, $($t)*) };
}

/// The table: the outputs and the count, the points, then the FMU's own settings.
macro_rules! with_points {
    ([$($head:expr),* $(,)?] $($i:literal => $k:literal),* ; [$($tail:expr),* $(,)?]) => {
        &[
            $($head,)*
            $(
                V::new(
                    concat!("t_pt[", $k, "]"),
                    "s",
                    concat!("Time of point ", $k),
                    Access::Param {
                        get: |p: &FmuParams| p.model.t[$i],
                        set: |p: &mut FmuParams, v: Real| p.model.t[$i] = v,
                    },
                ),
                V::new(
                    concat!("I_A_pt[", $k, "]"),
                    "A",
                    concat!("Current I_A at point ", $k),
                    Access::Param {
                        get: |p: &FmuParams| p.model.i_a[$i],
                        set: |p: &mut FmuParams, v: Real| p.model.i_a[$i] = v,
                    },
                )
                .min(-I_MAX)
                .max(I_MAX),
                V::new(
                    concat!("I_B_pt[", $k, "]"),
                    "A",
                    concat!("Current I_B at point ", $k),
                    Access::Param {
                        get: |p: &FmuParams| p.model.i_b[$i],
                        set: |p: &mut FmuParams, v: Real| p.model.i_b[$i] = v,
                    },
                )
                .min(-I_MAX)
                .max(I_MAX),
            )*
            $($tail,)*
        ]
    };
}

/// All variables; the value reference of a variable is its position in this table.
pub static VARIABLES: &[V] = with_points!([
    output!("I_A", "A", "Heater current of wheel A (left)", |o| o.i_a),
    output!("I_B", "A", "Heater current of wheel B (right)", |o| o.i_b),
    crate::table_count!(
        FmuParams,
        "n_points",
        "Number of points of the profile used (at most 32)",
        N_POINTS_MAX,
        model.n
    ),
] 0 => "1", 1 => "2", 2 => "3", 3 => "4", 4 => "5", 5 => "6", 6 => "7", 7 => "8", 8 => "9", 9 => "10", 10 => "11", 11 => "12", 12 => "13", 13 => "14", 14 => "15", 15 => "16", 16 => "17", 17 => "18", 18 => "19", 19 => "20", 20 => "21", 21 => "22", 22 => "23", 23 => "24", 24 => "25", 25 => "26", 26 => "27", 27 => "28", 28 => "29", 29 => "30", 30 => "31", 31 => "32";
    [
        crate::table_invalid_inputs!(FmuParams, policy.invalid_inputs),
        crate::table_max_steps!(FmuParams, policy.max_steps),
        crate::table_inputs_held!(),
    ]
);
