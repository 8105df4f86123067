//! Errors of the pure model. The FMI layer maps them to `fmi2Error` / `fmi2Discard`.
use std::fmt;

/// What can go wrong when building or evaluating the model.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter is NaN, infinite or outside its physical range.
    InvalidParameter {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// An input or state value is NaN or infinite.
    NonFinite { name: &'static str, value: f64 },
    /// An input is outside its physical range (a temperature <= 0 K).
    InvalidInput {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// A state lies outside the region where the model exists (e.g. a radius the origami
    /// cell cannot reach). Integrators should retry with a smaller step.
    OutOfDomain {
        name: &'static str,
        value: f64,
        min: f64,
        max: f64,
    },
    /// The speed servo cannot act (its control effectiveness vanished).
    ServoSingular { value: f64 },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::InvalidParameter {
                name,
                value,
                reason,
            } => write!(f, "parameter {name} = {value:?} is invalid: {reason}"),
            ModelError::NonFinite { name, value } => {
                write!(f, "variable {name} = {value:?} is not a finite number")
            }
            ModelError::InvalidInput {
                name,
                value,
                reason,
            } => write!(f, "input {name} = {value:?} is invalid: {reason}"),
            ModelError::OutOfDomain {
                name,
                value,
                min,
                max,
            } => write!(
                f,
                "{name} = {value:?} is not strictly inside the open range ({min:?}, {max:?}) where the model is defined"
            ),
            ModelError::ServoSingular { value } => write!(
                f,
                "the speed servo lost control authority (effectiveness {value:?})"
            ),
        }
    }
}

impl std::error::Error for ModelError {}
