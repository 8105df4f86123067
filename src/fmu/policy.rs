//! The settings every FMU of the product has besides its model's parameters ([`Policy`]):
//!
//! * `invalid_inputs`: what an FMU does with an input value it cannot use (not finite,
//!   outside the declared range, or refused by the model's [`FmuModel::check_inputs`]):
//!   refuse the call, or keep the value it had and report it. `hold` exists for masters that
//!   hand an input a placeholder before they have a value for it: fmpy 0.3.32's SSP master
//!   sets every connected input to 0.0 for the first step, a 0 K temperature the robot cannot
//!   take. With `hold` the first step runs on the inputs' start values, which is what a master
//!   that propagates its connections before the first step gives. A hold cannot hide a broken
//!   input for long: after [`MAX_CONSECUTIVE_HOLDS`] holds of the same input in a row the
//!   next unusable value is refused (fmi2Error), and the output `inputs_held` counts them.
//! * `max_steps`: the most internal steps one `fmi2DoStep` may take (like CVODE's `mxstep`).
//!
//! [`FmuModel::check_inputs`]: super::FmuModel::check_inputs
use super::Enumeration;

/// The `invalid_inputs` parameter.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub enum InvalidInputs {
    /// The call returns fmi2Error (fmi3Error) and changes nothing.
    #[default]
    Refuse = 1,
    /// Every usable value is taken, every other input keeps its previous value; each held
    /// value is reported in the log (status fmi2Warning) and the call returns fmi2OK, up to
    /// [`MAX_CONSECUTIVE_HOLDS`] holds of the same input in a row.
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
     physically meaningless): refuse the call (an error) or hold the previous value (reported \
     in the log; the 11th hold of the same input in a row is an error)";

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
            "The input keeps its previous value, reported in the log (at most 10 times in a row)",
        ),
    ],
};

/// The text of a refused code, for the setter's error.
pub const INVALID_INPUTS_CODES: &str = "1 = refuse, 2 = hold";

/// Holds of one input in a row that `invalid_inputs = hold` accepts; the next unusable value
/// of that input is refused with fmi2Error. A usable value of the input starts the count again.
pub const MAX_CONSECUTIVE_HOLDS: u32 = 10;

/// Name of the parameter that bounds the work of one communication step.
pub const MAX_STEPS_NAME: &str = "max_steps";

/// The default of `max_steps`: 0.4 s of the robot's work at 4 us per step, or 90 s of
/// simulated time at the 1.1 ms steps its forced runs take at rtol 1e-10.
pub const DEFAULT_MAX_STEPS: u32 = 100_000;

/// Name of the counter output of held input values.
pub const INPUTS_HELD_NAME: &str = "inputs_held";

/// The FMU's own settings, the same in every FMU of the product.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Policy {
    pub invalid_inputs: InvalidInputs,
    /// Internal solver steps (accepted, rejected or discarded trials) and time events one
    /// `fmi2DoStep` may take before it stops with fmi2Discard at the last accepted point.
    pub max_steps: u32,
}

impl Default for Policy {
    fn default() -> Self {
        Policy {
            invalid_inputs: InvalidInputs::default(),
            max_steps: DEFAULT_MAX_STEPS,
        }
    }
}

/// A model's parameters with the FMU's own settings (for models whose parameters are plain
/// physics or control parameters).
#[derive(Clone, Copy, PartialEq, Debug, Default)]
pub struct WithPolicy<P> {
    pub model: P,
    pub policy: Policy,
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
