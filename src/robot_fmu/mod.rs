//! The robot behind the FMI layers: [`RobotFmu`] implements [`FmuModel`] for the physics of
//! [`crate::model`], with the one variable table in [`variables`].
pub mod variables;

use crate::fmu::{At, DefaultExperiment, FmuModel, ModelInfo, Policy, Reaction, StructureSample};
use crate::model::params_check::temperature_input;
use crate::model::{
    idx, ContactForces, Derived, Inputs, Lagrange8, ModelError, Outputs, Real, Robot, RobotParams,
    NX,
};
use crate::terrain::SoilForcing;
use num_dual::Dual64;

pub use self::variables::{DRIVE_MODES, LIFT_OFF, VARIABLES};

/// The model identifier (name of the shared library and of the FMU).
pub const MODEL_IDENTIFIER: &str = "OrigamiRobot";

/// Number of inputs (the fields of [`Inputs`]).
pub const NU: usize = 7;

/// What the FMU does when a wheel would lift off: the model's contact is bilateral (the
/// wheels never leave the floor), so after a normal force turns negative its states are no
/// longer the real robot's (docs/MODEL.md §6b).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub enum LiftOff {
    Ignore = 1,
    #[default]
    Warn = 2,
    Stop = 3,
}

impl LiftOff {
    pub fn from_int(v: i32) -> Option<LiftOff> {
        [LiftOff::Ignore, LiftOff::Warn, LiftOff::Stop]
            .into_iter()
            .find(|l| *l as i32 == v)
    }
}

/// The FMU's parameters: the physics, how the FMU treats a loss of contact and inputs it
/// cannot use.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct FmuParams {
    pub physics: RobotParams,
    pub lift_off: LiftOff,
    /// `invalid_inputs` and `max_steps`.
    pub policy: Policy,
    /// The built-in soil force on both wheels, added to the inputs F_A, F_B (off by default).
    pub forcing: SoilForcing,
}

impl Default for FmuParams {
    fn default() -> Self {
        FmuParams {
            physics: RobotParams::default(),
            lift_off: LiftOff::default(),
            policy: Policy::default(),
            forcing: BUILT_IN_FORCING_OFF,
        }
    }
}

/// The built-in forcing's defaults: the paper's frequencies, both amplitudes 0 (off).
pub const BUILT_IN_FORCING_OFF: SoilForcing = SoilForcing {
    delta1: 0.0,
    omega1: 200.0,
    delta2: [0.0; 2],
    omega2: 300.0,
    rho: 0.0,
};

/// The names of the built-in soil force's parameters.
pub const BUILT_IN_FORCING: [&str; 6] =
    ["delta1", "omega1", "delta2_A", "delta2_B", "omega2", "rho"];

/// The built-in soil force's parameters set to `f`, by name, read through the variable
/// table's getters: what an instance needs to apply `f` itself.
pub fn built_in_forcing_values(f: &SoilForcing) -> Vec<(&'static str, f64)> {
    let p = FmuParams {
        forcing: *f,
        ..FmuParams::default()
    };
    VARIABLES
        .iter()
        .filter(|v| BUILT_IN_FORCING.contains(&v.name))
        .filter_map(|v| match v.access {
            crate::fmu::Access::Param { get, .. } => Some((v.name, get(&p))),
            _ => None,
        })
        .collect()
}

/// The robot model as an FMU model.
#[derive(Clone, Copy)]
pub struct RobotFmu {
    pub robot: Robot,
    pub lift_off: LiftOff,
    /// The built-in soil force, `None` when all its amplitudes are 0.
    pub forcing: Option<SoilForcing>,
}

impl RobotFmu {
    /// The inputs the equations see at a point: the FMU's inputs, with the built-in soil
    /// force added to F_A and F_B (Sec. 5 of the paper: F_i = delta1 sin(omega1 t + rho) +
    /// delta2_i sin(omega2 t + rho)).
    #[inline]
    pub fn inputs_at(&self, at: &At) -> Inputs<Real> {
        let mut u = inputs_of(at.u);
        if let Some(f) = &self.forcing {
            let [f_a, f_b] = f.forces(at.t);
            u.f_a += f_a;
            u.f_b += f_b;
        }
        u
    }
}

/// Names of the wheels, in the order of the event indicators.
const WHEELS: [&str; 2] = ["A", "B"];

/// The input `i` of `u` (order of the `Inputs` fields: T_A, T_B, tau_A, tau_B, F_A, F_B, v_ref).
pub fn input_ref<S>(u: &Inputs<S>, i: usize) -> &S {
    match i {
        0 => &u.t_a,
        1 => &u.t_b,
        2 => &u.tau_a,
        3 => &u.tau_b,
        4 => &u.f_a,
        5 => &u.f_b,
        _ => &u.v_ref,
    }
}

/// Mutable access to input `i` (see [`input_ref`]).
pub fn input_mut<S>(u: &mut Inputs<S>, i: usize) -> &mut S {
    match i {
        0 => &mut u.t_a,
        1 => &mut u.t_b,
        2 => &mut u.tau_a,
        3 => &mut u.tau_b,
        4 => &mut u.f_a,
        5 => &mut u.f_b,
        _ => &mut u.v_ref,
    }
}

/// The inputs record from the FMI layer's input vector.
#[inline]
pub fn inputs_of(u: &[f64]) -> Inputs<Real> {
    if let Some(&[t_a, t_b, tau_a, tau_b, f_a, f_b, v_ref]) = u.first_chunk::<NU>() {
        // The order of `input_ref`.
        return Inputs {
            t_a,
            t_b,
            tau_a,
            tau_b,
            f_a,
            f_b,
            v_ref,
        };
    }
    let mut r = Inputs::default();
    for (i, v) in u.iter().enumerate().take(NU) {
        *input_mut(&mut r, i) = *v;
    }
    r
}

fn state_of(x: &[f64]) -> [Real; NX] {
    let mut s = [0.0; NX];
    s.copy_from_slice(&x[..NX]);
    s
}

/// The model evaluated on dual numbers: states and inputs with their seeds, the derivatives
/// and the auxiliary quantities.
pub struct DualPoint {
    pub x: [Dual64; NX],
    pub u: Inputs<Dual64>,
    pub dx: [Dual64; NX],
    pub derived: Derived<Dual64>,
    pub outputs: Outputs<Dual64>,
}

/// Evaluate the model on dual numbers with seeds on states and inputs.
pub fn eval_dual(
    robot: &Robot,
    x: &[Real],
    u: &Inputs<Real>,
    seed_x: &[Real],
    seed_u: &[Real],
) -> DualPoint {
    let xd: [Dual64; NX] = std::array::from_fn(|i| Dual64::new(x[i], seed_x[i]));
    let zero = Dual64::from(0.0);
    let mut ud = Inputs {
        t_a: zero,
        t_b: zero,
        tau_a: zero,
        tau_b: zero,
        f_a: zero,
        f_b: zero,
        v_ref: zero,
    };
    for (i, s) in seed_u.iter().enumerate().take(NU) {
        *input_mut(&mut ud, i) = Dual64::new(*input_ref(u, i), *s);
    }
    let mut dx = [zero; NX];
    let derived = robot.derivatives_unchecked(&xd, &ud, &mut dx);
    let outputs = robot.outputs_with(&xd, &ud, &derived);
    DualPoint {
        x: xd,
        u: ud,
        dx,
        derived,
        outputs,
    }
}

/// The contact forces on dual numbers along the seeds (the exact directional derivatives of
/// the costly outputs).
pub fn contact_dual(
    f: &RobotFmu,
    at: &At,
    seed_x: &[f64],
    seed_u: &[f64],
) -> ContactForces<Dual64> {
    let p = eval_dual(&f.robot, at.x, &f.inputs_at(at), seed_x, seed_u);
    Lagrange8::new(&f.robot).contact_forces_along(
        &p.x,
        &p.dx,
        &p.u,
        [p.derived.tau_a, p.derived.tau_b],
    )
}

/// A small deterministic generator (xorshift64*), so that the XML is reproducible.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> Real {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let r = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d);
        (r >> 11) as Real / (1u64 << 53) as Real
    }
    fn range(&mut self, lo: Real, hi: Real) -> Real {
        lo + (hi - lo) * self.next()
    }
}

/// Random valid states and inputs for the structural analysis (radii strictly inside the
/// origami range, moderate speeds, temperatures around the transformation).
pub fn sample_points(robot: &Robot, n: usize, seed: u64) -> Vec<([Real; NX], Inputs<Real>)> {
    let mut rng = Rng(seed | 1);
    let cell = robot.cell();
    let (lo, hi) = (cell.r_closed, cell.r_open);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let mut x = [0.0; NX];
        x[idx::X] = rng.range(-1.0, 1.0);
        x[idx::Y] = rng.range(-1.0, 1.0);
        x[idx::PHI] = rng.range(-3.0, 3.0);
        x[idx::R_A] = rng.range(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
        x[idx::R_B] = rng.range(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
        x[idx::V] = rng.range(-1.0, 1.0);
        x[idx::PHI_DOT] = rng.range(-1.0, 1.0);
        x[idx::R_A_DOT] = rng.range(-0.1, 0.1);
        x[idx::R_B_DOT] = rng.range(-0.1, 0.1);
        let u = Inputs {
            t_a: rng.range(280.0, 360.0),
            t_b: rng.range(280.0, 360.0),
            tau_a: rng.range(-0.1, 0.1),
            tau_b: rng.range(-0.1, 0.1),
            f_a: rng.range(-1.0, 1.0),
            f_b: rng.range(-1.0, 1.0),
            v_ref: rng.range(-2.0, 2.0),
        };
        let mut dx = [0.0; NX];
        if robot.derivatives(&x, &u, &mut dx).is_ok() && dx.iter().all(|v| v.is_finite()) {
            out.push((x, u));
        }
    }
    out
}

include!(concat!(env!("OUT_DIR"), "/guid_OrigamiRobot.rs"));

static INFO: ModelInfo<RobotFmu> = ModelInfo {
    identifier: MODEL_IDENTIFIER,
    guid: GUID,
    token: TOKEN,
    description: "Origami-wheel robot of Fonseca & Savi (2020): two deformable waterbomb wheels \
                  with SMA actuators on a rigid chassis",
    documentation: "<p>A two-wheeled robot whose wheels are rigid-foldable waterbomb origami \
         cylinders, after Fonseca &amp; Savi, <i>Int. J. Non-Linear Mech.</i> 125 (2020). \
         Shape-memory-alloy (SMA) springs around each wheel change its radius when heated \
         (inputs <code>T_A</code>, <code>T_B</code>), against an axial bias spring. The chassis \
         rolls on the floor without slipping; the 9 continuous states are the position and \
         heading of the robot, the two wheel radii and their rates. The wheels are driven \
         either by torques (<code>drive_mode = torque</code>, inputs <code>tau_A</code>, \
         <code>tau_B</code>) or by a speed servo (<code>drive_mode = speed</code>, input \
         <code>v_ref</code>).</p>\n<p>Set parameters before or during initialization; the \
         states start at the model's default state for the default parameters (setting a \
         parameter does not move them; set the states explicitly if needed). A state outside \
         the range where the origami cell exists (a radius outside (<code>R_closed</code>, \
         <code>R_open</code>)) makes <code>fmi2GetDerivatives</code> return \
         <code>fmi2Discard</code>: reduce the step size. The radial modes (about -5 &plusmn; \
         280i 1/s at rest) need a step of 1e-4 s or less with explicit fixed-step solvers; \
         Co-Simulation integrates them under error control at any communication step.</p>",
    author: "The origami_robot developers",
    copyright: "Copyright 2026 the origami_robot developers",
    license: "MIT",
    generation_date: "2026-12-16T00:00:00Z",
    nx: NX,
    nu: NU,
    nd: 0,
    event_indicators: &[
        (
            "N_A",
            "Normal force on wheel A [N]: negative when the floor would pull it down",
        ),
        (
            "N_B",
            "Normal force on wheel B [N]: negative when the floor would pull it down",
        ),
    ],
    variables: VARIABLES,
    units: variables::UNITS,
    enumerations: variables::ENUMERATIONS,
    arrays: &[],
    experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 30.0,
        tolerance: 1e-6,
        step_size: 1e-4,
    },
};

impl FmuModel for RobotFmu {
    type Params = FmuParams;
    type Derived = Derived<Real>;
    type Outputs = Outputs<Real>;
    type DualPoint = DualPoint;
    type Costly = ContactForces<Real>;

    fn info() -> &'static ModelInfo<Self> {
        &INFO
    }

    fn build(p: &FmuParams) -> Result<Self, ModelError> {
        p.forcing.check()?;
        let f = &p.forcing;
        let on = f.delta1 != 0.0 || f.delta2 != [0.0; 2];
        Ok(RobotFmu {
            robot: Robot::new(p.physics)?,
            lift_off: p.lift_off,
            forcing: on.then_some(p.forcing),
        })
    }

    fn start_state(&self, x: &mut [f64]) -> Result<(), ModelError> {
        x.copy_from_slice(&self.robot.default_state()?);
        Ok(())
    }

    fn start_inputs(u: &mut [f64]) {
        let d = Inputs::default();
        for (i, v) in u.iter_mut().enumerate() {
            *v = *input_ref(&d, i);
        }
    }

    fn policy(p: &FmuParams) -> Policy {
        p.policy
    }

    /// With the built-in soil force the equations depend on time.
    fn depends_on_time(&self) -> bool {
        self.forcing.is_some()
    }
    fn check_inputs(u: &[f64]) -> Result<(), ModelError> {
        let inputs = inputs_of(u);
        inputs.check()?;
        temperature_input("T_A", inputs.t_a)?;
        temperature_input("T_B", inputs.t_b)
    }

    #[inline]
    fn derivatives(&self, at: &At, dx: &mut [f64]) -> Result<Derived<Real>, ModelError> {
        // The instance's vectors are NX long: the model reads and writes them in place.
        let (Some(x), Some(dx)) = (at.x.first_chunk::<NX>(), dx.first_chunk_mut::<NX>()) else {
            panic!("the state and derivative vectors must hold NX = {NX} values");
        };
        self.robot.derivatives(x, &self.inputs_at(at), dx)
    }

    fn outputs(&self, at: &At, derived: &Derived<Real>) -> Outputs<Real> {
        self.robot
            .outputs_with(&state_of(at.x), &self.inputs_at(at), derived)
    }

    /// The floor's reactions (docs/MODEL.md §6b): about 80 evaluations of the derivatives (11 µs).
    fn costly_outputs(
        &self,
        at: &At,
        derived: &Derived<Real>,
    ) -> Result<ContactForces<Real>, ModelError> {
        let (x, u) = (state_of(at.x), self.inputs_at(at));
        let mut dx = [0.0; NX];
        self.robot.derivatives(&x, &u, &mut dx)?;
        Ok(Lagrange8::new(&self.robot).contact_forces_along(
            &x,
            &dx,
            &u,
            [derived.tau_a, derived.tau_b],
        ))
    }

    fn eval_dual(&self, at: &At, seed_x: &[f64], seed_u: &[f64]) -> DualPoint {
        eval_dual(&self.robot, at.x, &self.inputs_at(at), seed_x, seed_u)
    }

    fn dual_derivative(point: &DualPoint, i: usize) -> f64 {
        point.dx[i].eps
    }

    /// N_A and N_B (constant 1 with `lift_off = ignore`, so that nothing is computed).
    fn event_indicators(
        &self,
        _at: &At,
        costly: &mut dyn FnMut() -> Result<ContactForces<Real>, ModelError>,
        z: &mut [f64],
    ) -> Result<(), ModelError> {
        if self.lift_off == LiftOff::Ignore {
            z.fill(1.0);
        } else {
            let c = costly()?;
            z.copy_from_slice(&[c.n_a, c.n_b]);
        }
        Ok(())
    }

    fn on_negative_indicator(&self, i: usize, t: f64, z: f64) -> Reaction {
        let w = WHEELS[i];
        match self.lift_off {
            LiftOff::Ignore => Reaction::None,
            LiftOff::Warn => Reaction::Warn(format!(
                "wheel {w} would lift off at t = {t} s (N_{w} = {z:.3e} N < 0): the model keeps \
                 the wheels on the floor (bilateral contact), so from here on its states are \
                 not the real robot's; set lift_off = stop to end runs there"
            )),
            LiftOff::Stop => Reaction::Stop(format!(
                "wheel {w} lifts off at t = {t} s (N_{w} crosses 0): the run ends here \
                 (lift_off = stop)"
            )),
        }
    }

    /// `contact_ok` is 0 or 1: it depends on what the normal forces depend on, through a
    /// discontinuity the sampled Jacobian cannot see.
    fn declared_dependencies() -> &'static [(&'static str, &'static [&'static str])] {
        &[(
            "contact_ok",
            &[
                "T_A", "T_B", "tau_A", "tau_B", "F_A", "F_B", "v_ref", "R_A", "R_B", "v",
                "Phi_dot", "R_A_dot", "R_B_dot",
            ],
        )]
    }

    fn structure_samples() -> Result<Vec<StructureSample<Self>>, ModelError> {
        use crate::model::DriveMode;
        let mut out = Vec::new();
        // Both drive modes, and the speed mode with the built-in soil force on (the
        // parameters of a forcing that is off change nothing; initial_dependencies probes
        // them here).
        let forced = SoilForcing {
            delta1: 10.0,
            delta2: [1.0, 0.5],
            rho: 0.3,
            ..BUILT_IN_FORCING_OFF
        };
        for (mode, seed, forcing) in [
            (DriveMode::Torque, 11u64, BUILT_IN_FORCING_OFF),
            (DriveMode::Speed, 23u64, BUILT_IN_FORCING_OFF),
            (DriveMode::Speed, 37u64, forced),
        ] {
            let physics = RobotParams {
                drive_mode: mode,
                ..RobotParams::default()
            };
            let params = FmuParams {
                physics,
                forcing,
                ..FmuParams::default()
            };
            let robot = Robot::new(physics)?;
            let points = sample_points(&robot, 12, seed)
                .into_iter()
                .map(|(x, u)| {
                    let uv: Vec<f64> = (0..NU).map(|i| *input_ref(&u, i)).collect();
                    (x.to_vec(), uv)
                })
                .collect();
            out.push(StructureSample { params, points });
        }
        Ok(out)
    }
}

/// The robot's FMI 2.0 model description.
pub fn model_description_xml() -> Result<String, ModelError> {
    crate::fmi2::xml::model_description_xml::<RobotFmu>()
}

/// Value reference of a robot variable by name.
pub fn vr_of(name: &str) -> Option<u32> {
    INFO.vr_of(name)
}

/// Value reference of continuous state `i`.
pub fn state_vr(i: usize) -> u32 {
    INFO.state_vr(i)
}

/// Value reference of the derivative of state `i`.
pub fn derivative_vr(i: usize) -> u32 {
    INFO.derivative_vr(i)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_built_in_forcing_values_set_the_forcing_through_the_table() {
        let f = SoilForcing {
            delta1: 3.0,
            omega1: 150.0,
            delta2: [0.25, 1.75],
            omega2: 320.0,
            rho: 0.4,
        };
        let values = built_in_forcing_values(&f);
        let names: Vec<&str> = values.iter().map(|(n, _)| *n).collect();
        assert_eq!(names.len(), BUILT_IN_FORCING.len(), "{names:?}");
        let mut p = FmuParams::default();
        for (name, value) in values {
            let v = VARIABLES.iter().find(|v| v.name == name).unwrap();
            let crate::fmu::Access::Param { set, .. } = v.access else {
                panic!("{name} is not a parameter");
            };
            set(&mut p, value);
        }
        assert_eq!(p.forcing, f);
    }
}
