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

/// "> 0" as the inclusive `min` a model description can declare: the smallest positive
/// normal number (a parameter checked with [`positive`] declares it; smaller values,
/// subnormals among them, are refused where the value is set).
pub const POSITIVE: Real = f64::MIN_POSITIVE;

/// The SMA temperatures the models take [K]. The Falk law describes the transformation near
/// T_M..T_A (291..326 K); 200 K (-73 degC) and 500 K (227 degC, well below the 400-500 degC
/// at which NiTi springs lose their shape setting) bound it generously. Declared as the
/// `min`/`max` of every SMA temperature input and parameter.
pub const T_SMA_MIN: Real = 200.0;
pub const T_SMA_MAX: Real = 500.0;

/// The ambient air temperatures the models take [K]: -73 degC .. 77 degC.
pub const T_AMB_MIN: Real = 200.0;
pub const T_AMB_MAX: Real = 350.0;

/// `value` inside `[lo, hi]`, or the error naming the input and the range.
fn input_in(
    name: &'static str,
    value: Real,
    lo: Real,
    hi: Real,
    reason: &'static str,
) -> Result<(), ModelError> {
    if (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(ModelError::InvalidInput {
            name,
            value,
            reason,
        })
    }
}

/// An SMA temperature input, in [`T_SMA_MIN`, `T_SMA_MAX`].
pub fn temperature_input(name: &'static str, value: Real) -> Result<(), ModelError> {
    input_in(
        name,
        value,
        T_SMA_MIN,
        T_SMA_MAX,
        "an SMA temperature must lie in 200 .. 500 K, where the Falk law is used",
    )
}

/// An ambient temperature input, in [`T_AMB_MIN`, `T_AMB_MAX`].
pub fn ambient_input(name: &'static str, value: Real) -> Result<(), ModelError> {
    input_in(
        name,
        value,
        T_AMB_MIN,
        T_AMB_MAX,
        "an ambient air temperature must lie in 200 .. 350 K",
    )
}
