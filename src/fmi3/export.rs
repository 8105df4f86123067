//! [`fmi3_functions!`](crate::fmi3_functions): the FMI 3.0 C functions of Model Exchange and
//! Co-Simulation for one model, each a one-line call of the generic body in
//! [`super::functions`]. Scheduled Execution is not declared, but its two functions
//! (`fmi3InstantiateScheduledExecution`, `fmi3ActivateModelPartition`) are exported as well,
//! refusing with a message: fmpy 0.3.32 binds all 75 FMI 3.0 functions when it loads a
//! library and cannot load one without them.

/// Define the 75 FMI 3.0 functions (common, Model Exchange, Co-Simulation, and the two of
/// Scheduled Execution, which refuse) for model
/// `$m`. Put `#[no_mangle]` before the type to export them from a cdylib:
/// `origami_robot::fmi3_functions!(#[no_mangle] MyModel);`. Without it, the same functions
/// are ordinary Rust items, for tests that call them in process.
#[macro_export]
macro_rules! fmi3_functions {
    ($(#[$attr:meta])* $m:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments, dead_code)]
        mod __fmi3_functions {
            use super::*;
            use $crate::fmi3::functions as f;
            use $crate::fmi3::state::*;
            use $crate::fmi3::types::*;
            use $crate::libc::size_t;
            type M = $m;

            $(#[$attr])* pub extern "C" fn fmi3GetVersion() -> *const $crate::libc::c_char { f::get_version() }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetDebugLogging(c: fmi3Instance, on: fmi3Boolean, n: size_t, cats: *const fmi3String) -> fmi3Status { unsafe { f::set_debug_logging::<M>(c, on, n, cats) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3InstantiateModelExchange(name: fmi3String, token: fmi3String, resources: fmi3String, visible: fmi3Boolean, logging_on: fmi3Boolean, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback) -> fmi3Instance { unsafe { f::instantiate_model_exchange::<M>(name, token, resources, visible, logging_on, env, log) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3InstantiateCoSimulation(name: fmi3String, token: fmi3String, resources: fmi3String, visible: fmi3Boolean, logging_on: fmi3Boolean, event_mode_used: fmi3Boolean, early_return_allowed: fmi3Boolean, required: *const fmi3ValueReference, n_required: size_t, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback, intermediate: fmi3IntermediateUpdateCallback) -> fmi3Instance { unsafe { f::instantiate_co_simulation::<M>(name, token, resources, visible, logging_on, event_mode_used, early_return_allowed, required, n_required, env, log, intermediate) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(name: fmi3String, _token: fmi3String, _resources: fmi3String, _visible: fmi3Boolean, _logging_on: fmi3Boolean, env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback, _clock_update: Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>, _lock: Option<unsafe extern "C" fn()>, _unlock: Option<unsafe extern "C" fn()>) -> fmi3Instance { unsafe { f::instantiate_scheduled_execution::<M>(name, env, log) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) { unsafe { f::free_instance::<M>(c) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EnterInitializationMode(c: fmi3Instance, tol_defined: fmi3Boolean, tol: fmi3Float64, start: fmi3Float64, stop_defined: fmi3Boolean, stop: fmi3Float64) -> fmi3Status { unsafe { f::enter_initialization_mode::<M>(c, tol_defined, tol, start, stop_defined, stop) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status { unsafe { f::exit_initialization_mode::<M>(c) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status { unsafe { f::enter_event_mode::<M>(c) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status { unsafe { f::terminate::<M>(c) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status { unsafe { f::reset::<M>(c) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetFloat32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut fmi3Float32, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetFloat32", "Float32", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *mut fmi3Float64, nv: size_t) -> fmi3Status { unsafe { f::get_float64::<M>(c, vr, nvr, v, nv) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut fmi3Int8, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetInt8", "Int8", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetUInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut fmi3UInt8, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetUInt8", "UInt8", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut fmi3Int16, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetInt16", "Int16", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetUInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut fmi3UInt16, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetUInt16", "UInt16", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *mut fmi3Int32, nv: size_t) -> fmi3Status { unsafe { f::get_int32::<M>(c, vr, nvr, v, nv) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetUInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut fmi3UInt32, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetUInt32", "UInt32", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *mut fmi3Int64, nv: size_t) -> fmi3Status { unsafe { f::get_int64::<M>(c, vr, nvr, v, nv) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetUInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut fmi3UInt64, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetUInt64", "UInt64", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut fmi3Boolean, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetBoolean", "Boolean", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetString(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut fmi3String, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetString", "String", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _sizes: *mut size_t, _v: *mut fmi3Binary, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetBinary", "Binary", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetClock(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *mut fmi3Clock) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3GetClock", "Clock", ALLOWED_GET, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetFloat32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const fmi3Float32, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetFloat32", "Float32", ALLOWED_SET_FLOAT, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *const fmi3Float64, nv: size_t) -> fmi3Status { unsafe { f::set_float64::<M>(c, vr, nvr, v, nv) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const fmi3Int8, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetInt8", "Int8", ALLOWED_SET_OTHER, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetUInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const fmi3UInt8, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetUInt8", "UInt8", ALLOWED_SET_OTHER, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const fmi3Int16, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetInt16", "Int16", ALLOWED_SET_OTHER, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetUInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const fmi3UInt16, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetUInt16", "UInt16", ALLOWED_SET_OTHER, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *const fmi3Int32, nv: size_t) -> fmi3Status { unsafe { f::set_int32::<M>(c, vr, nvr, v, nv) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetUInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const fmi3UInt32, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetUInt32", "UInt32", ALLOWED_SET_OTHER, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, v: *const fmi3Int64, nv: size_t) -> fmi3Status { unsafe { f::set_int64::<M>(c, vr, nvr, v, nv) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetUInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const fmi3UInt64, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetUInt64", "UInt64", ALLOWED_SET_OTHER, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const fmi3Boolean, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetBoolean", "Boolean", ALLOWED_SET_OTHER, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetString(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const fmi3String, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetString", "String", ALLOWED_SET_OTHER, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _sizes: *const size_t, _v: *const fmi3Binary, _nv: size_t) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetBinary", "Binary", ALLOWED_SET_OTHER, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetClock(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, _v: *const fmi3Clock) -> fmi3Status { unsafe { f::no_such_type::<M>(c, "fmi3SetClock", "Clock", ALLOWED_SET_OTHER, vr, nvr) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(c: fmi3Instance, _vr: fmi3ValueReference, _n: *mut size_t) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3GetNumberOfVariableDependencies", "per-element dependencies are not provided (providesPerElementDependencies=\"false\"); the dependencies are in ModelStructure") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetVariableDependencies(c: fmi3Instance, _dependent: fmi3ValueReference, _element: *mut size_t, _independents: *mut fmi3ValueReference, _element_ind: *mut size_t, _kinds: *mut fmi3DependencyKind, _n: size_t) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3GetVariableDependencies", "per-element dependencies are not provided (providesPerElementDependencies=\"false\"); the dependencies are in ModelStructure") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status { unsafe { f::get_fmu_state::<M>(c, s) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status { unsafe { f::set_fmu_state::<M>(c, s) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status { unsafe { f::free_fmu_state::<M>(c, s) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SerializedFMUStateSize(c: fmi3Instance, s: fmi3FMUState, size: *mut size_t) -> fmi3Status { unsafe { f::serialized_fmu_state_size::<M>(c, s, size) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SerializeFMUState(c: fmi3Instance, s: fmi3FMUState, bytes: *mut fmi3Byte, size: size_t) -> fmi3Status { unsafe { f::serialize_fmu_state::<M>(c, s, bytes, size) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3DeserializeFMUState(c: fmi3Instance, bytes: *const fmi3Byte, size: size_t, s: *mut fmi3FMUState) -> fmi3Status { unsafe { f::deserialize_fmu_state::<M>(c, bytes, size, s) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetDirectionalDerivative(c: fmi3Instance, unknowns: *const fmi3ValueReference, nu: size_t, knowns: *const fmi3ValueReference, nk: size_t, seed: *const fmi3Float64, ns: size_t, sens: *mut fmi3Float64, nsens: size_t) -> fmi3Status { unsafe { f::get_directional_derivative::<M>(c, unknowns, nu, knowns, nk, seed, ns, sens, nsens) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetAdjointDerivative(c: fmi3Instance, unknowns: *const fmi3ValueReference, nu: size_t, knowns: *const fmi3ValueReference, nk: size_t, seed: *const fmi3Float64, ns: size_t, sens: *mut fmi3Float64, nsens: size_t) -> fmi3Status { unsafe { f::get_adjoint_derivative::<M>(c, unknowns, nu, knowns, nk, seed, ns, sens, nsens) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3EnterConfigurationMode", "this FMU has no structural parameters: there is no Configuration Mode") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3ExitConfigurationMode", "this FMU has no structural parameters: there is no Configuration Mode") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetIntervalDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: size_t, _i: *mut fmi3Float64, _q: *mut fmi3IntervalQualifier) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3GetIntervalDecimal", "this FMU has no clocks") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetIntervalFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: size_t, _counters: *mut fmi3UInt64, _res: *mut fmi3UInt64, _q: *mut fmi3IntervalQualifier) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3GetIntervalFraction", "this FMU has no clocks") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetShiftDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: size_t, _s: *mut fmi3Float64) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3GetShiftDecimal", "this FMU has no clocks") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetShiftFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: size_t, _counters: *mut fmi3UInt64, _res: *mut fmi3UInt64) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3GetShiftFraction", "this FMU has no clocks") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetIntervalDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: size_t, _i: *const fmi3Float64) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3SetIntervalDecimal", "this FMU has no clocks") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetIntervalFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: size_t, _counters: *const fmi3UInt64, _res: *const fmi3UInt64) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3SetIntervalFraction", "this FMU has no clocks") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetShiftDecimal(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: size_t, _s: *const fmi3Float64) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3SetShiftDecimal", "this FMU has no clocks") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetShiftFraction(c: fmi3Instance, _vr: *const fmi3ValueReference, _nvr: size_t, _counters: *const fmi3UInt64, _res: *const fmi3UInt64) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3SetShiftFraction", "this FMU has no clocks") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3EvaluateDiscreteStates", "fmi3EvaluateDiscreteStates is not provided (providesEvaluateDiscreteStates=\"false\"): fmi3UpdateDiscreteStates evaluates them") } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3UpdateDiscreteStates(c: fmi3Instance, need: *mut fmi3Boolean, term: *mut fmi3Boolean, nominals: *mut fmi3Boolean, values: *mut fmi3Boolean, defined: *mut fmi3Boolean, next: *mut fmi3Float64) -> fmi3Status { unsafe { f::update_discrete_states::<M>(c, need, term, nominals, values, defined, next) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status { unsafe { f::enter_continuous_time_mode::<M>(c) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3CompletedIntegratorStep(c: fmi3Instance, no_prior: fmi3Boolean, enter: *mut fmi3Boolean, term: *mut fmi3Boolean) -> fmi3Status { unsafe { f::completed_integrator_step::<M>(c, no_prior, enter, term) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, t: fmi3Float64) -> fmi3Status { unsafe { f::set_time::<M>(c, t) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3SetContinuousStates(c: fmi3Instance, x: *const fmi3Float64, n: size_t) -> fmi3Status { unsafe { f::set_continuous_states::<M>(c, x, n) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(c: fmi3Instance, dx: *mut fmi3Float64, n: size_t) -> fmi3Status { unsafe { f::get_continuous_state_derivatives::<M>(c, dx, n) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetEventIndicators(c: fmi3Instance, z: *mut fmi3Float64, n: size_t) -> fmi3Status { unsafe { f::get_event_indicators::<M>(c, z, n) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetContinuousStates(c: fmi3Instance, x: *mut fmi3Float64, n: size_t) -> fmi3Status { unsafe { f::get_continuous_states::<M>(c, x, n) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(c: fmi3Instance, x: *mut fmi3Float64, n: size_t) -> fmi3Status { unsafe { f::get_nominals_of_continuous_states::<M>(c, x, n) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: fmi3Instance, n: *mut size_t) -> fmi3Status { unsafe { f::get_number_of_event_indicators::<M>(c, n) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: fmi3Instance, n: *mut size_t) -> fmi3Status { unsafe { f::get_number_of_continuous_states::<M>(c, n) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status { unsafe { f::enter_step_mode::<M>(c) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3GetOutputDerivatives(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: size_t, orders: *const fmi3Int32, v: *mut fmi3Float64, nv: size_t) -> fmi3Status { unsafe { f::get_output_derivatives::<M>(c, vr, nvr, orders, v, nv) } }
            $(#[$attr])* pub unsafe extern "C" fn fmi3DoStep(c: fmi3Instance, t: fmi3Float64, h: fmi3Float64, no_prior: fmi3Boolean, event: *mut fmi3Boolean, term: *mut fmi3Boolean, early: *mut fmi3Boolean, last: *mut fmi3Float64) -> fmi3Status { unsafe { f::do_step::<M>(c, t, h, no_prior, event, term, early, last) } }

            $(#[$attr])* pub unsafe extern "C" fn fmi3ActivateModelPartition(c: fmi3Instance, _clock: fmi3ValueReference, _t: fmi3Float64) -> fmi3Status { unsafe { f::unsupported::<M>(c, "fmi3ActivateModelPartition", "this FMU has no Scheduled Execution interface (no <ScheduledExecution> in its modelDescription.xml)") } }
            /// Not part of FMI: the guard around a closure (tests of the panic boundary).
            pub unsafe fn guarded_for_tests(c: fmi3Instance, body: impl FnOnce()) -> fmi3Status { unsafe { f::guarded_for_tests::<M>(c, body) } }
            /// Not part of FMI: the state of the instance's state machine.
            pub unsafe fn mode_of(c: fmi3Instance) -> Option<$crate::fmi3::state::ModelState> { unsafe { f::mode_of::<M>(c) } }
            /// Not part of FMI: put the instance into a state (tests of the masks).
            pub unsafe fn force_mode_for_tests(c: fmi3Instance, s: $crate::fmi3::state::ModelState) { unsafe { f::force_mode_for_tests::<M>(c, s) } }
        }
        pub use self::__fmi3_functions::*;
    };
}
