//! Range checks of parameters and values, shared by every model (`validate`, `check`).
use super::error::ModelError;
use super::math::Real;

/// A finite parameter > 0, or the error naming it.
pub fn positive(name: &'static str, value: Real) -> Result<(), ModelError> {
    if !value.is_finite() {
        return Err(ModelError::InvalidParameter {
            name,
            value,
            reason: "not a finite number",
        });
    }
    if value <= 0.0 {
        return Err(ModelError::InvalidParameter {
            name,
            value,
            reason: "must be > 0",
        });
    }
    Ok(())
}

/// A finite parameter >= 0, or the error naming it.
pub fn non_negative(name: &'static str, value: Real) -> Result<(), ModelError> {
    if !value.is_finite() {
        return Err(ModelError::InvalidParameter {
            name,
            value,
            reason: "not a finite number",
        });
    }
    if value < 0.0 {
        return Err(ModelError::InvalidParameter {
            name,
            value,
            reason: "must be >= 0",
        });
    }
    Ok(())
}

/// Whether every value is finite, without a branch per value (the check of every evaluation):
/// 0 v is ±0 for a finite v and NaN for an infinite or NaN one, and a NaN survives the sum.
#[inline(always)]
pub fn finite(values: &[Real]) -> bool {
    values.iter().fold(0.0, |acc, v| acc + v * 0.0) == 0.0
}

/// Every named value finite, or the error naming the first that is not.
pub fn all_finite(named: impl IntoIterator<Item = (&'static str, Real)>) -> Result<(), ModelError> {
    for (name, value) in named {
        if !value.is_finite() {
            return Err(ModelError::NonFinite { name, value });
        }
    }
    Ok(())
}

/// An absolute temperature input, > 0 K (an XML can only declare the inclusive `min="0"`).
pub fn temperature_input(name: &'static str, value: Real) -> Result<(), ModelError> {
    if value > 0.0 {
        Ok(())
    } else {
        Err(ModelError::InvalidInput {
            name,
            value,
            reason: "an absolute temperature must be > 0 K",
        })
    }
}
