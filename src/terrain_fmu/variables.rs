//! The one variable table of the terrain FMU.
use super::{DualPoint, FmuParams, TerrainFmu, TerrainOutputs};
use crate::fmu::{unit, Access, ArrayGroup, Unit, Variable, RAD, RAD_PER_S};
use crate::model::Real;
use crate::terrain::N_PATCH_MAX;

type V = Variable<TerrainFmu>;

pub static UNITS: &[Unit] = &[
    unit("1", [0, 0, 0, 0, 0, 0]),
    unit("m", [0, 1, 0, 0, 0, 0]),
    unit("N", [1, 1, -2, 0, 0, 0]),
    RAD,
    RAD_PER_S,
];

/// Value reference of `x_min[1]`, the first patch entry (after the other variables).
pub const FIRST_PATCH: usize = 15;

/// FMI 3.0 shows the patches as four arrays of fixed size [`N_PATCH_MAX`] (`n_patches` of
/// them are used); FMI 2.0 as the scalars `x_min[k]`, `x_max[k]`, `y_min[k]`, `y_max[k]`,
/// interleaved in the table.
pub static ARRAYS: &[ArrayGroup] = &[
    bound_array(
        "x_min",
        "Lower x bound of each patch [m]; the first n_patches are used",
        0,
    ),
    bound_array(
        "x_max",
        "Upper x bound of each patch [m]; the first n_patches are used",
        1,
    ),
    bound_array(
        "y_min",
        "Lower y bound of each patch [m]; the first n_patches are used",
        2,
    ),
    bound_array(
        "y_max",
        "Upper y bound of each patch [m]; the first n_patches are used",
        3,
    ),
];

const fn bound_array(name: &'static str, description: &'static str, k: usize) -> ArrayGroup {
    ArrayGroup {
        name,
        description,
        first: FIRST_PATCH + k,
        stride: 4,
        len: N_PATCH_MAX,
    }
}

const fn input(name: &'static str, i: usize, description: &'static str) -> V {
    V::new(name, "m", description, Access::Input(i))
}

macro_rules! output {
    ($($t:tt)*) => { $crate::table_output!(TerrainOutputs<f64>, DualPoint, $($t)*) };
}

macro_rules! param {
    ($name:literal, $unit:literal, $desc:literal, $($field:ident).+) => {
        $crate::table_param!(FmuParams, $name, $unit, $desc, model.$($field).+)
    };
}

/// The amplitude of the second harmonic on wheel `$w` (index `$i` of `delta2`).
macro_rules! delta2 {
    ($w:literal, $i:literal) => {
        V::new(
            concat!("delta2_", $w),
            "N",
            concat!("Amplitude of the second harmonic on wheel ", $w),
            Access::Param {
                get: |p: &FmuParams| p.model.forcing.delta2[$i],
                set: |p: &mut FmuParams, v: Real| p.model.forcing.delta2[$i] = v,
            },
        )
    };
}

/// The table: the given variables, then the bounds of each patch (k from 1, the structured
/// naming of arrays).
macro_rules! with_patches {
    ([$($head:expr),* $(,)?] $($i:literal => $k:literal),* ; [$($tail:expr),* $(,)?]) => {
        &[
            $($head,)*
            $(
                with_patches!(@bound "x_min", $i, $k, x_min, "Lower x bound of patch "),
                with_patches!(@bound "x_max", $i, $k, x_max, "Upper x bound of patch "),
                with_patches!(@bound "y_min", $i, $k, y_min, "Lower y bound of patch "),
                with_patches!(@bound "y_max", $i, $k, y_max, "Upper y bound of patch "),
            )*
            $($tail,)*
        ]
    };
    (@bound $name:literal, $i:literal, $k:literal, $field:ident, $desc:literal) => {
        V::new(
            concat!($name, "[", $k, "]"),
            "m",
            concat!($desc, $k, " (floor frame)"),
            Access::Param {
                get: |p: &FmuParams| p.model.patches[$i].$field,
                set: |p: &mut FmuParams, v: Real| p.model.patches[$i].$field = v,
            },
        )
    };
}

/// All variables; the value reference of a variable is its position in this table.
pub static VARIABLES: &[V] = with_patches!([
    input("x_contact_A", 0, "x position of the floor contact of wheel A (robot output)"),
    input("y_contact_A", 1, "y position of the floor contact of wheel A (robot output)"),
    input("x_contact_B", 2, "x position of the floor contact of wheel B (robot output)"),
    input("y_contact_B", 3, "y position of the floor contact of wheel B (robot output)"),
    output!(
        "F_A",
        "N",
        "Soil force on the radius coordinate of wheel A (0 off the patches)",
        |o| o.f_a
    ),
    output!(
        "F_B",
        "N",
        "Soil force on the radius coordinate of wheel B (0 off the patches)",
        |o| o.f_b
    ),
    output!(
        "on_patch_A",
        "1",
        "1 while the contact point of wheel A is on a patch, else 0",
        |o| o.on_a
    ),
    output!(
        "on_patch_B",
        "1",
        "1 while the contact point of wheel B is on a patch, else 0",
        |o| o.on_b
    ),
    crate::table_count!(
        FmuParams,
        "n_patches",
        "Number of patches in use (1 .. 16)",
        N_PATCH_MAX,
        model.n_patches
    ),
    param!("delta1", "N", "Amplitude of the first harmonic of the soil force", forcing.delta1),
    param!("omega1", "rad/s", "Angular frequency of the first harmonic", forcing.omega1),
    delta2!("A", 0),
    delta2!("B", 1),
    param!("omega2", "rad/s", "Angular frequency of the second harmonic", forcing.omega2),
    param!("rho", "rad", "Phase of both harmonics", forcing.rho),
] 0 => "1", 1 => "2", 2 => "3", 3 => "4", 4 => "5", 5 => "6", 6 => "7", 7 => "8",
    8 => "9", 9 => "10", 10 => "11", 11 => "12", 12 => "13", 13 => "14", 14 => "15",
    15 => "16";
    // Appended after the patches, so earlier value references stay.
    [
        crate::table_invalid_inputs!(FmuParams, policy.invalid_inputs),
        crate::table_max_steps!(FmuParams, policy.max_steps),
        crate::table_inputs_held!(),
    ]
);
