//! The soil patches behind the FMI layers: [`TerrainFmu`] implements [`FmuModel`] for
//! [`crate::terrain`]. No continuous or discrete states: the outputs F_A, F_B are functions
//! of time and of the wheels' contact points (the robot's outputs x_contact_A, ...), evaluated
//! at every call. They depend on the contact points only through the on-patch indicator, so
//! their partial derivatives are zero almost everywhere: the ModelStructure dependencies are
//! declared ([`FmuModel::declared_dependencies`]) rather than sampled. Two event indicators,
//! one per wheel (the signed distance to the patches' boundary, positive on a patch), let a
//! Model Exchange master locate where a force switches on or off.
mod variables;

use crate::fmu::{At, DefaultExperiment, FmuModel, ModelInfo, Policy, StructureSample};
use crate::fmu::{WithPolicy, INVALID_INPUTS_NAME, INVALID_INPUTS_TYPE, MAX_STEPS_NAME};
use crate::model::params_check::all_finite;
use crate::model::ModelError;
use crate::terrain::{forces, indicators, on_patch, TerrainParams};
use num_dual::Dual64;

pub use self::variables::VARIABLES;

/// The model identifier (name of the shared library and of the FMU).
pub const MODEL_IDENTIFIER: &str = "Terrain";

/// Inputs: x_contact_A, y_contact_A, x_contact_B, y_contact_B.
pub const NU: usize = 4;

/// The FMU's parameters: the terrain's and the FMU's own `invalid_inputs`.
pub type FmuParams = WithPolicy<TerrainParams>;

/// The terrain as an FMU model (the checked parameters).
#[derive(Clone, Copy)]
pub struct TerrainFmu {
    pub params: TerrainParams,
}

/// The outputs at one point.
#[derive(Clone, Copy)]
pub struct TerrainOutputs<S> {
    pub f_a: S,
    pub f_b: S,
    /// 1 on a patch, 0 off.
    pub on_a: S,
    pub on_b: S,
}

/// The outputs on dual numbers: their derivatives along any seed are 0 (piecewise constant
/// in the inputs, almost everywhere).
pub struct DualPoint {
    pub outputs: TerrainOutputs<Dual64>,
}

fn flag(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

include!(concat!(env!("OUT_DIR"), "/guid_Terrain.rs"));

static INFO: ModelInfo<TerrainFmu> = ModelInfo {
    identifier: MODEL_IDENTIFIER,
    guid: GUID,
    token: TOKEN,
    description: "Soil patches of the origami-wheel robot's floor: the paper's soil force on a \
                  wheel while its contact point is on a patch (Fonseca & Savi 2020, Figs. 14-18)",
    documentation: "<p>Connect the robot's outputs <code>x_contact_A</code>, \
         <code>y_contact_A</code>, <code>x_contact_B</code>, <code>y_contact_B</code> to the \
         inputs of the same names and the outputs <code>F_A</code>, <code>F_B</code> to the \
         robot's soil-force inputs. While a wheel's contact point is on one of the rectangles \
         [<code>x_min[k]</code>, <code>x_max[k]</code>] x [<code>y_min[k]</code>, \
         <code>y_max[k]</code>], k = 1 .. <code>n_patches</code> (at most 16), the force on it \
         is F = delta1 sin(omega1 t + rho) + delta2 sin(omega2 t + rho), delta2 per wheel \
         (<code>delta2_A</code>, <code>delta2_B</code>); elsewhere it is 0.</p><p>No states. \
         In Model Exchange two event indicators (one per wheel: the signed distance of its \
         contact point to the patches' boundary, positive on a patch) let the importer locate \
         where a force switches; the forces themselves are evaluated from the current inputs \
         at every call. In Co-Simulation the outputs are those at the communication point: \
         resolve the forcing (omega up to 300 rad/s) with a step of about 0.2 ms.</p>",
    author: "The origami_robot developers",
    copyright: "Copyright 2026 the origami_robot developers",
    license: "MIT",
    generation_date: "2026-12-21T00:00:00Z",
    nx: 0,
    nu: NU,
    nd: 0,
    event_indicators: &[
        (
            "patch_A",
            "Signed distance [m] of wheel A's contact point to the boundary of the patches: \
             positive on a patch",
        ),
        (
            "patch_B",
            "Signed distance [m] of wheel B's contact point to the boundary of the patches: \
             positive on a patch",
        ),
    ],
    variables: VARIABLES,
    units: variables::UNITS,
    enumerations: &[INVALID_INPUTS_TYPE],
    arrays: variables::ARRAYS,
    experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 18.0,
        tolerance: 1e-6,
        // About a hundredth of the period of the 300 rad/s harmonic.
        step_size: 2e-4,
    },
};

impl TerrainFmu {
    fn outputs_at(&self, at: &At) -> TerrainOutputs<f64> {
        let p = self.params.used();
        let [f_a, f_b] = forces(p, &self.params.forcing, at.t, at.u);
        TerrainOutputs {
            f_a,
            f_b,
            on_a: flag(on_patch(p, at.u[0], at.u[1])),
            on_b: flag(on_patch(p, at.u[2], at.u[3])),
        }
    }
}

impl FmuModel for TerrainFmu {
    type Params = FmuParams;
    type Derived = ();
    type Outputs = TerrainOutputs<f64>;
    type DualPoint = DualPoint;
    type Costly = ();

    fn info() -> &'static ModelInfo<Self> {
        &INFO
    }

    fn build(p: &FmuParams) -> Result<Self, ModelError> {
        p.model.validate()?;
        Ok(TerrainFmu { params: p.model })
    }

    fn policy(p: &FmuParams) -> Policy {
        p.policy
    }

    /// F = delta1 sin(omega1 t + rho) + ...: the outputs change with time alone.
    fn depends_on_time(&self) -> bool {
        true
    }

    fn start_state(&self, _x: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    /// Both contact points at the origin (off the default patches).
    fn start_inputs(u: &mut [f64]) {
        u.fill(0.0);
    }

    fn check_inputs(u: &[f64]) -> Result<(), ModelError> {
        const NAMES: [&str; NU] = ["x_contact_A", "y_contact_A", "x_contact_B", "y_contact_B"];
        all_finite(NAMES.into_iter().zip(u.iter().copied()))
    }

    fn derivatives(&self, _at: &At, _dx: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn outputs(&self, at: &At, _derived: &()) -> TerrainOutputs<f64> {
        self.outputs_at(at)
    }

    fn costly_outputs(&self, _at: &At, _derived: &()) -> Result<(), ModelError> {
        Ok(())
    }

    fn eval_dual(&self, at: &At, _seed_x: &[f64], _seed_u: &[f64]) -> DualPoint {
        let o = self.outputs_at(at);
        DualPoint {
            outputs: TerrainOutputs {
                f_a: Dual64::from(o.f_a),
                f_b: Dual64::from(o.f_b),
                on_a: Dual64::from(o.on_a),
                on_b: Dual64::from(o.on_b),
            },
        }
    }

    fn dual_derivative(_point: &DualPoint, _i: usize) -> f64 {
        0.0
    }

    /// The default patches with each wheel on one of them: the sampled Jacobian is zero (the
    /// dependencies on the contact points are declared), and the outputs then depend on every
    /// parameter of the forcing and of those patches (the initial dependencies).
    fn structure_samples() -> Result<Vec<StructureSample<Self>>, ModelError> {
        let mut params = FmuParams::default();
        // Both harmonics on, so that their parameters are seen.
        params.model.forcing.delta2 = [1.0, 0.5];
        let [p1, p2] = [params.model.patches[0], params.model.patches[1]];
        let centre =
            |p: crate::terrain::Patch| [0.5 * (p.x_min + p.x_max), 0.5 * (p.y_min + p.y_max)];
        let ([x1, y1], [x2, y2]) = (centre(p1), centre(p2));
        Ok(vec![StructureSample {
            params,
            points: vec![
                (Vec::new(), vec![x1, y1, x2, y2]),
                (Vec::new(), vec![x2, y2, x1, y1]),
            ],
        }])
    }

    /// Each wheel's outputs depend on its own contact point (through the on-patch indicator).
    fn declared_dependencies() -> &'static [(&'static str, &'static [&'static str])] {
        // The patches enter only through the on-patch test: a parameter dependency the
        // nudges of initial_dependencies cannot see either.
        const A: &[&str] = &[
            "x_contact_A",
            "y_contact_A",
            "n_patches",
            "x_min",
            "x_max",
            "y_min",
            "y_max",
        ];
        const B: &[&str] = &[
            "x_contact_B",
            "y_contact_B",
            "n_patches",
            "x_min",
            "x_max",
            "y_min",
            "y_max",
        ];
        &[("F_A", A), ("on_patch_A", A), ("F_B", B), ("on_patch_B", B)]
    }

    fn event_indicators(
        &self,
        at: &At,
        _costly: &mut dyn FnMut() -> Result<(), ModelError>,
        z: &mut [f64],
    ) -> Result<(), ModelError> {
        z.copy_from_slice(&indicators(self.params.used(), at.u));
        Ok(())
    }
}

/// Every parameter of the table with its value in `p`, by name (the patch bounds of the used
/// patches only): what an instance or a parameter set (`.ssv`) needs to be set to `p`.
pub fn parameter_values(p: &TerrainParams) -> Vec<(&'static str, f64)> {
    use crate::fmu::Access;
    let p = &FmuParams {
        model: *p,
        ..FmuParams::default()
    };
    VARIABLES
        .iter()
        .enumerate()
        .filter(|(vr, _)| {
            variables::ARRAYS
                .iter()
                .find_map(|g| g.index_of(*vr as u32))
                .map_or(true, |k| k < p.model.n_patches)
        })
        .filter(|(_, v)| v.name != INVALID_INPUTS_NAME && v.name != MAX_STEPS_NAME)
        .filter_map(|(_, v)| match v.access {
            Access::Param { get, .. } => Some((v.name, get(p))),
            Access::Integer { get, .. } => Some((v.name, f64::from(get(p)))),
            _ => None,
        })
        .collect()
}

/// The terrain's FMI 2.0 model description.
pub fn model_description_xml() -> Result<String, ModelError> {
    crate::fmi2::xml::model_description_xml::<TerrainFmu>()
}
