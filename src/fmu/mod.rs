//! What an FMU needs from a model, whatever the FMI version: the [`FmuModel`] trait, the
//! types of the one variable table, the Jacobian structure and the generated documentation.
mod docs;
mod macros;
mod policy;
mod structure;
mod table;

pub use self::docs::{documentation_html, variables_markdown};
pub use self::policy::{
    InvalidInputs, Policy, WithPolicy, DEFAULT_MAX_STEPS, INPUTS_HELD_NAME, INVALID_INPUTS_CODES,
    INVALID_INPUTS_DESCRIPTION, INVALID_INPUTS_NAME, INVALID_INPUTS_TYPE, MAX_CONSECUTIVE_HOLDS,
    MAX_STEPS_NAME,
};
pub use self::structure::{dependencies, deps_of, initial_dependencies, DependencyTable};
pub use self::table::{
    real_text, unit, Access, ArrayGroup, At, Causality, DefaultExperiment, Defaults, DisplayUnit,
    Enumeration, FmuModel, Initial, ModelInfo, Reaction, StructureSample, Unit, Variability,
    Variable, DEG, DEG_C, DEG_PER_S, RAD, RAD_PER_S,
};
