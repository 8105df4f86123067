//! The FMI 3.0 state machine (FMI 3.0 §2.3 common states, §3.2 Model Exchange, §4.2
//! Co-Simulation) as masks over the shared state flags [`ModelState`].
//!
//! The states this FMU can be in: Instantiated, Initialization Mode, Event Mode (Model
//! Exchange only: `hasEventMode="false"` in Co-Simulation), Continuous-Time Mode, Step Mode,
//! Terminated, and Fatal (only fmi3FreeInstance). FMI 3.0 has no Error state: a function that
//! returns fmi3Error moves the instance to Terminated. Step Mode is stored as the flag FMI 2.0
//! calls StepComplete (the same state: between two steps). Configuration, Reconfiguration,
//! Intermediate Update and Clock Activation Mode are never entered (no structural parameters,
//! no intermediate update, no clocks): the functions that would enter them return fmi3Error.
use crate::fmi2::Mask;
pub use crate::fmi2::ModelState;

/// The names FMI 3.0 gives the states.
pub fn name(s: ModelState) -> &'static str {
    match s {
        ModelState::STEP_COMPLETE => "StepMode",
        other => other.name(),
    }
}

/// Step Mode (Co-Simulation, between steps).
pub const STEP_MODE: ModelState = ModelState::STEP_COMPLETE;

/// Every state an FMI 3.0 instance can be in, for tests that visit them all.
pub const STATES: [ModelState; 7] = [
    ModelState::INSTANTIATED,
    ModelState::INITIALIZATION_MODE,
    ModelState::EVENT_MODE,
    ModelState::CONTINUOUS_TIME_MODE,
    STEP_MODE,
    ModelState::TERMINATED,
    ModelState::FATAL,
];

const INST: u32 = ModelState::INSTANTIATED.0;
const INIT: u32 = ModelState::INITIALIZATION_MODE.0;
const EVENT: u32 = ModelState::EVENT_MODE.0;
const CONT: u32 = ModelState::CONTINUOUS_TIME_MODE.0;
const STEP: u32 = ModelState::STEP_COMPLETE.0;
const TERM: u32 = ModelState::TERMINATED.0;

/// The super state "FMU State Settable": every state but Fatal.
const SETTABLE: u32 = INST | INIT | EVENT | CONT | STEP | TERM;
/// The super state "Initialized": after initialization, before termination.
const INITIALIZED: u32 = EVENT | CONT | STEP;

pub const ALLOWED_SET_DEBUG_LOGGING: Mask = Mask(SETTABLE);
pub const ALLOWED_ENTER_INITIALIZATION_MODE: Mask = Mask(INST);
pub const ALLOWED_EXIT_INITIALIZATION_MODE: Mask = Mask(INIT);
/// Model Exchange from Continuous-Time Mode; Co-Simulation from Step Mode (refused there:
/// no event mode).
pub const ALLOWED_ENTER_EVENT_MODE: Mask = Mask(CONT | STEP);
pub const ALLOWED_TERMINATE: Mask = Mask(INITIALIZED);
pub const ALLOWED_RESET: Mask = Mask(SETTABLE);
/// fmi3Get{VariableType}; in Instantiated only variables with a start value.
pub const ALLOWED_GET: Mask = Mask(SETTABLE);
/// fmi3SetFloat64 (which variable in which state is checked per variable as well).
pub const ALLOWED_SET_FLOAT: Mask = Mask(INST | INIT | EVENT | CONT | STEP);
/// fmi3Set of the other types: not in Continuous-Time Mode (only continuous inputs there).
pub const ALLOWED_SET_OTHER: Mask = Mask(INST | INIT | EVENT | STEP);
pub const ALLOWED_FMU_STATE: Mask = Mask(SETTABLE);
pub const ALLOWED_DERIVATIVES: Mask = Mask(INIT | EVENT | CONT | STEP | TERM);
/// Functions of capabilities this FMU does not have (clocks, configuration, per-element
/// dependencies, evaluateDiscreteStates): accepted in every state only to say why they fail.
pub const ALLOWED_UNSUPPORTED: Mask = Mask(SETTABLE);
pub const ALLOWED_GET_NUMBER_OF: Mask = Mask(SETTABLE);
// Model Exchange (and Event Mode of Co-Simulation).
pub const ALLOWED_UPDATE_DISCRETE_STATES: Mask = Mask(EVENT);
pub const ALLOWED_ENTER_CONTINUOUS_TIME_MODE: Mask = Mask(EVENT);
pub const ALLOWED_COMPLETED_INTEGRATOR_STEP: Mask = Mask(CONT);
pub const ALLOWED_SET_TIME: Mask = Mask(EVENT | CONT);
pub const ALLOWED_SET_CONTINUOUS_STATES: Mask = Mask(CONT);
/// fmi3GetContinuousStateDerivatives, fmi3GetEventIndicators, fmi3GetContinuousStates,
/// fmi3GetNominalsOfContinuousStates.
pub const ALLOWED_GET_CONTINUOUS: Mask = Mask(INIT | EVENT | CONT | TERM);
// Co-Simulation.
pub const ALLOWED_ENTER_STEP_MODE: Mask = Mask(EVENT);
pub const ALLOWED_GET_OUTPUT_DERIVATIVES: Mask = Mask(STEP | TERM);
pub const ALLOWED_DO_STEP: Mask = Mask(STEP);
