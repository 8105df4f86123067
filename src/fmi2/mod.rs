//! FMI 2.0 (Model Exchange and Co-Simulation) over the model trait [`crate::fmu::FmuModel`]:
//! the C types, the state machine, the guard at the C boundary, the instance and its
//! operations, the embedded Co-Simulation solver, FMU-state blobs, the model description
//! writer and [`fmi2_functions!`](crate::fmi2_functions), which defines one FMU's symbols.
pub(crate) mod cosim;
mod export;
pub(crate) mod fmu_state;
pub mod functions;
pub(crate) mod guard;
pub mod guid;
mod inputs;
pub(crate) mod instance;
pub(crate) mod ops;
pub mod start_file;
mod state;
pub mod types;
pub mod uri;
mod watch;
pub mod xml;

pub use self::cosim::ATOL_PER_RTOL;
pub use self::instance::LOG_CATEGORIES;
pub use self::state::*;

/// The 44 functions FMI 2.0 defines (25 common, 10 Model Exchange, 9 Co-Simulation).
pub const FUNCTION_NAMES: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];
