//! What an FMU does with an input value it cannot use (not finite, outside the declared range,
//! or refused by the model's [`FmuModel::check_inputs`]): refuse the call, or keep the value it
//! had and warn. The same parameter, `invalid_inputs`, in every FMU of the product.
//!
//! `hold` exists for masters that hand an input a placeholder before they have a value for
//! it: fmpy 0.3.32's SSP master sets every connected input to 0.0 for the first step, a 0 K
//! temperature the robot cannot take. With `hold` the first step runs on the inputs' start
//! values, which is what a master that propagates its connections before the first step gives.
//!
//! [`FmuModel::check_inputs`]: super::FmuModel::check_inputs
use super::Enumeration;

/// The `invalid_inputs` parameter.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub enum InvalidInputs {
    /// The call returns fmi2Error (fmi3Error) and changes nothing.
    #[default]
    Refuse = 1,
    /// The call returns fmi2Warning (fmi3Warning): every usable value is taken, every other
    /// input keeps its previous value, and each held value is logged.
    Hold = 2,
}

impl InvalidInputs {
    pub fn from_int(v: i32) -> Option<InvalidInputs> {
        [InvalidInputs::Refuse, InvalidInputs::Hold]
            .into_iter()
            .find(|p| *p as i32 == v)
    }
}

/// Name of the parameter in every FMU's table.
pub const INVALID_INPUTS_NAME: &str = "invalid_inputs";

/// The parameter's description (the same in every FMU).
pub const INVALID_INPUTS_DESCRIPTION: &str =
    "What the FMU does with an input value it cannot use (not finite, outside its range, \
     physically meaningless): refuse the call (an error) or hold the previous value (a warning)";

/// The enumeration type of the parameter, for each FMU's list of types.
pub const INVALID_INPUTS_TYPE: Enumeration = Enumeration {
    name: "InvalidInputs",
    description: "What the FMU does with an input value it cannot use",
    items: &[
        (
            InvalidInputs::Refuse as i32,
            "refuse",
            "The call is an error and changes nothing",
        ),
        (
            InvalidInputs::Hold as i32,
            "hold",
            "The input keeps its previous value; the call returns a warning and logs it",
        ),
    ],
};

/// The text of a refused code, for the setter's error.
pub const INVALID_INPUTS_CODES: &str = "1 = refuse, 2 = hold";

/// A model's parameters with the FMU's own setting (for models whose parameters are plain
/// physics or control parameters).
#[derive(Clone, Copy, PartialEq, Debug, Default)]
pub struct WithPolicy<P> {
    pub model: P,
    pub invalid_inputs: InvalidInputs,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip_and_match_the_type() {
        for &(code, name, _) in INVALID_INPUTS_TYPE.items {
            let p = InvalidInputs::from_int(code).expect(name);
            assert_eq!(p as i32, code);
        }
        assert_eq!(InvalidInputs::from_int(0), None);
        assert_eq!(InvalidInputs::from_int(3), None);
        assert_eq!(InvalidInputs::default(), InvalidInputs::Refuse);
    }
}
