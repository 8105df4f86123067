//! The FMI 2.0 functions a master calls, as one table of C function pointers: resolved from
//! a loaded binary with `libloading` ([`crate::master::Fmu`]), or taken from FMI functions
//! compiled into the same program ([`crate::fmi2_api!`], for tests of the FMI layer in
//! process). Statuses travel as plain `c_int` (an out-of-range value from a foreign binary
//! must not become an invalid Rust enum).
use std::ffi::{c_char, c_int, c_uint, c_void};

use crate::fmi2::types::{fmi2CallbackFunctions, fmi2EventInfo};

pub type Component = *mut c_void;
pub type Status = c_int;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

/// The name of a status, for messages.
pub fn status_name(s: Status) -> &'static str {
    match s {
        OK => "fmi2OK",
        WARNING => "fmi2Warning",
        DISCARD => "fmi2Discard",
        ERROR => "fmi2Error",
        FATAL => "fmi2Fatal",
        5 => "fmi2Pending",
        _ => "an unknown status",
    }
}

macro_rules! api_table {
    ($($field:ident = $sym:literal : fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// One FMU binary's FMI 2.0 functions; a function the binary does not export is None.
        #[derive(Clone, Copy)]
        pub struct Api {
            $(pub $field: Option<unsafe extern "C" fn($($arg),*) $(-> $ret)?>,)*
        }

        impl Api {
            /// Resolve every function of a loaded binary.
            ///
            /// # Safety
            /// `lib` must be an FMI 2.0 binary whose exported `fmi2*` symbols have the
            /// standard's signatures, and it must outlive every use of the table.
            pub unsafe fn resolve(lib: &libloading::Library) -> Api {
                Api {
                    $($field: lib
                        .get::<unsafe extern "C" fn($($arg),*) $(-> $ret)?>(concat!($sym, "\0").as_bytes())
                        .ok()
                        .map(|f| *f),)*
                }
            }

            /// The symbol names, in table order.
            pub const SYMBOLS: &'static [&'static str] = &[$($sym),*];
        }
    };
}

api_table! {
    get_version = "fmi2GetVersion": fn() -> *const c_char;
    instantiate = "fmi2Instantiate": fn(*const c_char, c_int, *const c_char, *const c_char,
        *const fmi2CallbackFunctions, c_int, c_int) -> Component;
    free_instance = "fmi2FreeInstance": fn(Component);
    setup_experiment = "fmi2SetupExperiment": fn(Component, c_int, f64, f64, c_int, f64) -> Status;
    enter_initialization_mode = "fmi2EnterInitializationMode": fn(Component) -> Status;
    exit_initialization_mode = "fmi2ExitInitializationMode": fn(Component) -> Status;
    terminate = "fmi2Terminate": fn(Component) -> Status;
    get_real = "fmi2GetReal": fn(Component, *const c_uint, usize, *mut f64) -> Status;
    set_real = "fmi2SetReal": fn(Component, *const c_uint, usize, *const f64) -> Status;
    get_integer = "fmi2GetInteger": fn(Component, *const c_uint, usize, *mut c_int) -> Status;
    set_integer = "fmi2SetInteger": fn(Component, *const c_uint, usize, *const c_int) -> Status;
    get_boolean = "fmi2GetBoolean": fn(Component, *const c_uint, usize, *mut c_int) -> Status;
    set_boolean = "fmi2SetBoolean": fn(Component, *const c_uint, usize, *const c_int) -> Status;
    enter_event_mode = "fmi2EnterEventMode": fn(Component) -> Status;
    new_discrete_states = "fmi2NewDiscreteStates": fn(Component, *mut fmi2EventInfo) -> Status;
    enter_continuous_time_mode = "fmi2EnterContinuousTimeMode": fn(Component) -> Status;
    completed_integrator_step = "fmi2CompletedIntegratorStep":
        fn(Component, c_int, *mut c_int, *mut c_int) -> Status;
    set_time = "fmi2SetTime": fn(Component, f64) -> Status;
    set_continuous_states = "fmi2SetContinuousStates": fn(Component, *const f64, usize) -> Status;
    get_continuous_states = "fmi2GetContinuousStates": fn(Component, *mut f64, usize) -> Status;
    get_derivatives = "fmi2GetDerivatives": fn(Component, *mut f64, usize) -> Status;
    get_event_indicators = "fmi2GetEventIndicators": fn(Component, *mut f64, usize) -> Status;
    set_real_input_derivatives = "fmi2SetRealInputDerivatives":
        fn(Component, *const c_uint, usize, *const c_int, *const f64) -> Status;
    do_step = "fmi2DoStep": fn(Component, f64, f64, c_int) -> Status;
    get_real_status = "fmi2GetRealStatus": fn(Component, c_int, *mut f64) -> Status;
    get_directional_derivative = "fmi2GetDirectionalDerivative":
        fn(Component, *const c_uint, usize, *const c_uint, usize, *const f64, *mut f64) -> Status;
}

/// The [`Api`] of FMI functions compiled into this program: `$m` is a module where
/// [`crate::fmi2_functions!`] was expanded. The pointers are cast to the table's C types
/// (same ABI: `fmi2Status` is a `repr(C)` enum, `fmi2Boolean` a `c_int`).
#[macro_export]
macro_rules! fmi2_api {
    ($m:path) => {{
        use $m as m;
        macro_rules! f {
            ($name:ident) => {
                // SAFETY: the same C signature up to repr(C) enums of int size.
                Some(unsafe { std::mem::transmute::<*const (), _>(m::$name as *const ()) })
            };
        }
        $crate::master::Api {
            get_version: f!(fmi2GetVersion),
            instantiate: f!(fmi2Instantiate),
            free_instance: f!(fmi2FreeInstance),
            setup_experiment: f!(fmi2SetupExperiment),
            enter_initialization_mode: f!(fmi2EnterInitializationMode),
            exit_initialization_mode: f!(fmi2ExitInitializationMode),
            terminate: f!(fmi2Terminate),
            get_real: f!(fmi2GetReal),
            set_real: f!(fmi2SetReal),
            get_integer: f!(fmi2GetInteger),
            set_integer: f!(fmi2SetInteger),
            get_boolean: f!(fmi2GetBoolean),
            set_boolean: f!(fmi2SetBoolean),
            enter_event_mode: f!(fmi2EnterEventMode),
            new_discrete_states: f!(fmi2NewDiscreteStates),
            enter_continuous_time_mode: f!(fmi2EnterContinuousTimeMode),
            completed_integrator_step: f!(fmi2CompletedIntegratorStep),
            set_time: f!(fmi2SetTime),
            set_continuous_states: f!(fmi2SetContinuousStates),
            get_continuous_states: f!(fmi2GetContinuousStates),
            get_derivatives: f!(fmi2GetDerivatives),
            get_event_indicators: f!(fmi2GetEventIndicators),
            set_real_input_derivatives: f!(fmi2SetRealInputDerivatives),
            do_step: f!(fmi2DoStep),
            get_real_status: f!(fmi2GetRealStatus),
            get_directional_derivative: f!(fmi2GetDirectionalDerivative),
        }
    }};
}
