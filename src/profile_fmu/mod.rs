//! The heater currents as a piecewise-linear profile of time behind the FMI layers:
//! [`ProfileFmu`] implements [`FmuModel`] for [`crate::profile`]. No states and no inputs:
//! the outputs I_A, I_B are functions of time alone. It is the current source of
//! `OpenLoopFig11.ssp`: SSP 1.0 has no signal source of its own, and a source FMU is one that
//! every master runs (its defaults are the Fig. 11 manoeuvre, so it needs no configuration).
mod variables;

use crate::fmu::{At, DefaultExperiment, FmuModel, ModelInfo, Policy, StructureSample};
use crate::fmu::{WithPolicy, INVALID_INPUTS_TYPE};
use crate::model::ModelError;
use crate::profile::CurrentProfile;
use num_dual::Dual64;

pub use self::variables::VARIABLES;

/// The model identifier (name of the shared library and of the FMU).
pub const MODEL_IDENTIFIER: &str = "CurrentProfile";

/// The FMU's parameters: the profile's and the FMU's own settings.
pub type FmuParams = WithPolicy<CurrentProfile>;

/// The profile as an FMU model (the checked parameters).
#[derive(Clone, Copy)]
pub struct ProfileFmu {
    pub profile: CurrentProfile,
}

/// The outputs at one point.
#[derive(Clone, Copy)]
pub struct ProfileOutputs<S> {
    pub i_a: S,
    pub i_b: S,
}

/// The outputs on dual numbers: no state or input moves them.
pub struct DualPoint {
    pub outputs: ProfileOutputs<Dual64>,
}

include!(concat!(env!("OUT_DIR"), "/guid_CurrentProfile.rs"));

static INFO: ModelInfo<ProfileFmu> = ModelInfo {
    identifier: MODEL_IDENTIFIER,
    guid: GUID,
    token: TOKEN,
    description: "Heater currents of the origami-wheel robot as a piecewise-linear profile of \
                  time (default: the Fig. 11 manoeuvre driven through the SMA heater)",
    documentation: "<p>Connect the outputs <code>I_A</code>, <code>I_B</code> to the SMA \
         heater's inputs of the same names. The currents are linear between the points \
         (<code>t_pt[k]</code>, <code>I_A_pt[k]</code>, <code>I_B_pt[k]</code>), k = 1 .. \
         <code>n_points</code> (at most 32, times increasing), and hold the end values \
         before the first point and after the last. The default profile is the open-loop \
         Fig. 11 manoeuvre of the project: a left turn (wheel A heated with 12 A, then held \
         with 5 A), straight, a right turn, straight, both released.</p><p>No states, no \
         inputs, no events (the outputs are continuous in time).</p>",
    author: "The origami_robot developers",
    copyright: "Copyright 2026 the origami_robot developers",
    license: "MIT",
    generation_date: "2026-12-24T00:00:00Z",
    nx: 0,
    nu: 0,
    nd: 0,
    event_indicators: &[],
    variables: VARIABLES,
    units: variables::UNITS,
    enumerations: &[INVALID_INPUTS_TYPE],
    arrays: variables::ARRAYS,
    experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 30.0,
        tolerance: 1e-6,
        step_size: 0.01,
    },
};

impl ProfileFmu {
    fn outputs_at(&self, t: f64) -> ProfileOutputs<f64> {
        let (i_a, i_b) = self.profile.at(t);
        ProfileOutputs { i_a, i_b }
    }
}

impl FmuModel for ProfileFmu {
    type Params = FmuParams;
    type Derived = ();
    type Outputs = ProfileOutputs<f64>;
    type DualPoint = DualPoint;
    type Costly = ();

    fn info() -> &'static ModelInfo<Self> {
        &INFO
    }

    fn build(p: &FmuParams) -> Result<Self, ModelError> {
        p.model.validate()?;
        Ok(ProfileFmu { profile: p.model })
    }

    fn policy(p: &FmuParams) -> Policy {
        p.policy
    }

    /// The currents change with time alone.
    fn depends_on_time(&self) -> bool {
        true
    }

    fn start_state(&self, _x: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn start_inputs(_u: &mut [f64]) {}

    fn check_inputs(_u: &[f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn derivatives(&self, _at: &At, _dx: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn outputs(&self, at: &At, _derived: &()) -> ProfileOutputs<f64> {
        self.outputs_at(at.t)
    }

    fn time_derivative_outputs(&self, at: &At, _derived: &()) -> Option<ProfileOutputs<f64>> {
        let (i_a, i_b) = self.profile.slope(at.t);
        Some(ProfileOutputs { i_a, i_b })
    }

    fn costly_outputs(&self, _at: &At, _derived: &()) -> Result<(), ModelError> {
        Ok(())
    }

    fn eval_dual(&self, at: &At, _seed_x: &[f64], _seed_u: &[f64]) -> DualPoint {
        let o = self.outputs_at(at.t);
        DualPoint {
            outputs: ProfileOutputs {
                i_a: Dual64::from(o.i_a),
                i_b: Dual64::from(o.i_b),
            },
        }
    }

    fn dual_derivative(_point: &DualPoint, _i: usize) -> f64 {
        0.0
    }

    /// Each current depends on every point (the probe time of the initial dependencies sees
    /// only the first segment).
    fn declared_dependencies() -> &'static [(&'static str, &'static [&'static str])] {
        &[
            ("I_A", &["n_points", "t_pt", "I_A_pt"]),
            ("I_B", &["n_points", "t_pt", "I_B_pt"]),
        ]
    }

    /// No states or inputs: nothing to sample.
    fn structure_samples() -> Result<Vec<StructureSample<Self>>, ModelError> {
        Ok(Vec::new())
    }
}

/// The profile's FMI 2.0 model description.
pub fn model_description_xml() -> Result<String, ModelError> {
    crate::fmi2::xml::model_description_xml::<ProfileFmu>()
}
