//! The steering controller behind the FMI layers: [`SteeringFmu`] implements [`FmuModel`] for
//! [`crate::steering`] as a sampled model. It has no continuous states; its discrete states
//! (the controller's memory and its held outputs) change only at the sample instants, every
//! `T_s`: time events in Model Exchange, inside fmi2DoStep in Co-Simulation. Between samples
//! the currents are held (piecewise constant).
mod variables;

use crate::fmu::WithPolicy;
use crate::fmu::{At, DefaultExperiment, FmuModel, ModelInfo, Policy, StructureSample};
use crate::model::params_check::{all_finite, temperature_input};
use crate::model::ModelError;
use crate::steering::{
    Mode, Phase, Steering, SteeringInputs, SteeringOutputs, SteeringParams, SteeringState,
};

pub use self::variables::VARIABLES;

/// The model identifier (name of the shared library and of the FMU).
pub const MODEL_IDENTIFIER: &str = "Steering";

/// Inputs: x_G, y_G, Phi, T_A, T_B.
pub const NU: usize = 5;

/// Layout of the discrete states.
pub mod disc {
    /// Time of the next sample [s].
    pub const T_NEXT: usize = 0;
    /// Time of the first sample [s] (samples are at T_FIRST + n T_s, n counted exactly).
    pub const T_FIRST: usize = 1;
    /// The held outputs.
    pub const I_A: usize = 2;
    pub const I_B: usize = 3;
    pub const WAYPOINT: usize = 4;
    pub const MODE: usize = 5;
    pub const UNREACHABLE: usize = 6;
    pub const N_UNREACHABLE: usize = 7;
    pub const CURRENT_TOO_LOW: usize = 8;
    pub const SATURATED: usize = 9;
    pub const GUARD: usize = 10;
    pub const HEADING_ERROR: usize = 11;
    pub const PREDICTED_ERROR: usize = 12;
    pub const YAW_RATE: usize = 13;
    /// The controller's memory ([`super::SteeringState`], 28 numbers) from here on.
    pub const STATE: usize = 14;
    /// Number of discrete states.
    pub const ND: usize = STATE + 28;
}

/// The FMU's parameters: the controller's and the FMU's own `invalid_inputs`.
pub type FmuParams = WithPolicy<SteeringParams>;

/// The controller as an FMU model.
#[derive(Clone, Copy)]
pub struct SteeringFmu {
    pub steering: Steering,
}

fn mode_from(v: f64) -> Mode {
    match v as i32 {
        1 => Mode::Left,
        2 => Mode::Right,
        3 => Mode::Release,
        4 => Mode::Fault,
        5 => Mode::Done,
        _ => Mode::Straight,
    }
}

fn phase_to(p: Phase) -> f64 {
    match p {
        Phase::Open => 0.0,
        Phase::Closed => 1.0,
        Phase::Uncertain => 2.0,
        Phase::Knocked => 3.0,
    }
}

fn phase_from(v: f64) -> Phase {
    match v as i32 {
        1 => Phase::Closed,
        2 => Phase::Uncertain,
        3 => Phase::Knocked,
        _ => Phase::Open,
    }
}

fn flag(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// An infinite distance ("no waypoint approached yet") kept finite in the discrete states.
fn finite(v: f64) -> f64 {
    if v.is_infinite() {
        v.signum() * f64::MAX
    } else {
        v
    }
}

fn infinite(v: f64) -> f64 {
    if v.abs() == f64::MAX {
        v.signum() * f64::INFINITY
    } else {
        v
    }
}

/// The controller's memory as numbers (the inverse of [`decode`]).
fn encode(s: &SteeringState, out: &mut [f64]) {
    let v = [
        s.samples as f64,
        s.waypoint as f64,
        s.segment_start[0],
        s.segment_start[1],
        s.mode as i32 as f64,
        phase_to(s.phase[0]),
        phase_to(s.phase[1]),
        s.phi_prev,
        s.yaw_rate,
        s.pos_prev[0],
        s.pos_prev[1],
        s.speed,
        s.t_prev[0],
        s.t_prev[1],
        s.t_rate[0],
        s.t_rate[1],
        s.integral[0],
        s.integral[1],
        s.closing_time[0],
        s.closing_time[1],
        s.stall_time[0],
        s.stall_time[1],
        s.mismatch_time,
        finite(s.best_distance),
        s.since_progress,
        flag(s.unreachable),
        s.n_unreachable as f64,
        flag(s.current_too_low),
    ];
    out[..v.len()].copy_from_slice(&v);
}

fn decode(v: &[f64]) -> SteeringState {
    SteeringState {
        samples: v[0] as u64,
        waypoint: v[1] as usize,
        segment_start: [v[2], v[3]],
        mode: mode_from(v[4]),
        phase: [phase_from(v[5]), phase_from(v[6])],
        phi_prev: v[7],
        yaw_rate: v[8],
        pos_prev: [v[9], v[10]],
        speed: v[11],
        t_prev: [v[12], v[13]],
        t_rate: [v[14], v[15]],
        integral: [v[16], v[17]],
        closing_time: [v[18], v[19]],
        stall_time: [v[20], v[21]],
        mismatch_time: v[22],
        best_distance: infinite(v[23]),
        since_progress: v[24],
        unreachable: v[25] != 0.0,
        n_unreachable: v[26] as u32,
        current_too_low: v[27] != 0.0,
    }
}

/// Why `d` (the discrete states) is no state of a controller with `n_wp` waypoints.
fn disc_problem(d: &[f64], n_wp: usize) -> Option<String> {
    let whole = |v: f64, hi: f64| v.fract() == 0.0 && (0.0..=hi).contains(&v);
    let s = &d[disc::STATE..];
    let n = n_wp as f64;
    let checks: [(&str, f64, f64); 12] = [
        ("the sample count", s[0], 2f64.powi(53)),
        ("the waypoint index", s[1], n),
        ("the mode", s[4], 5.0),
        ("the phase of wheel A", s[5], 3.0),
        ("the phase of wheel B", s[6], 3.0),
        ("the unreachable flag", s[25], 1.0),
        (
            "the count of unreachable waypoints",
            s[26],
            f64::from(u32::MAX),
        ),
        ("the current-too-low flag", s[27], 1.0),
        ("the held waypoint output", d[disc::WAYPOINT], n),
        ("the held mode output", d[disc::MODE], 5.0),
        ("the held unreachable flag", d[disc::UNREACHABLE], 1.0),
        (
            "the held current-too-low flag",
            d[disc::CURRENT_TOO_LOW],
            1.0,
        ),
    ];
    checks
        .iter()
        .find(|(_, v, hi)| !whole(*v, *hi))
        .map(|(what, v, hi)| format!("{what} is {v:?}, not a whole number in 0 ..= {hi:?}"))
}

fn hold(o: &SteeringOutputs, d: &mut [f64]) {
    d[disc::I_A] = o.i_a;
    d[disc::I_B] = o.i_b;
    d[disc::WAYPOINT] = o.waypoint as f64;
    d[disc::MODE] = o.mode as i32 as f64;
    d[disc::UNREACHABLE] = flag(o.unreachable);
    d[disc::N_UNREACHABLE] = o.n_unreachable as f64;
    d[disc::CURRENT_TOO_LOW] = flag(o.current_too_low);
    d[disc::SATURATED] = flag(o.saturated);
    d[disc::GUARD] = flag(o.guard);
    d[disc::HEADING_ERROR] = o.heading_error;
    d[disc::PREDICTED_ERROR] = o.predicted_error;
    d[disc::YAW_RATE] = o.yaw_rate;
}

include!(concat!(env!("OUT_DIR"), "/guid_Steering.rs"));

static INFO: ModelInfo<SteeringFmu> = ModelInfo {
    identifier: MODEL_IDENTIFIER,
    guid: GUID,
    token: TOKEN,
    description: "Path-following controller of the origami-wheel robot: steers by heating one \
                  wheel's SMA springs, sampled every T_s, never above T_max",
    documentation: "<p>A sampled controller (docs/STEERING.md): every <code>T_s</code> it \
         reads the robot's pose (<code>x_G</code>, <code>y_G</code>, <code>Phi</code>) and the \
         SMA temperatures, and sets the heater currents <code>I_A</code>, <code>I_B</code>, \
         held until the next sample. Heating wheel A closes it and turns the robot left; B \
         turns it right. The waypoints are the parameters <code>x_wp[k]</code>, \
         <code>y_wp[k]</code>, k = 1 .. <code>n_wp</code> (at most 32). A waypoint that cannot \
         be reached, or a current limit too low to close a wheel, raises the output flags \
         <code>unreachable</code> and <code>current_too_low</code> and is logged.</p><p>In \
         Model Exchange the samples are time events (no continuous states); in \
         Co-Simulation they are taken inside fmi2DoStep, so any communication step works.</p>",
    author: "The origami_robot developers",
    copyright: "Copyright 2026 the origami_robot developers",
    license: "MIT",
    generation_date: "2026-12-16T00:00:00Z",
    nx: 0,
    nu: NU,
    nd: disc::ND,
    event_indicators: &[],
    variables: VARIABLES,
    units: variables::UNITS,
    enumerations: variables::ENUMERATIONS,
    arrays: variables::ARRAYS,
    experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 40.0,
        tolerance: 1e-6,
        step_size: 0.05,
    },
};

impl FmuModel for SteeringFmu {
    type Params = FmuParams;
    type Derived = ();
    type Outputs = ();
    type DualPoint = ();
    type Costly = ();

    fn info() -> &'static ModelInfo<Self> {
        &INFO
    }

    fn build(p: &FmuParams) -> Result<Self, ModelError> {
        Ok(SteeringFmu {
            steering: Steering::new(p.model)?,
        })
    }

    fn policy(p: &FmuParams) -> Policy {
        p.policy
    }

    fn start_state(&self, _x: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn start_inputs(u: &mut [f64]) {
        u.copy_from_slice(&[0.0, 0.0, 0.0, 288.0, 288.0]);
    }

    fn check_discrete(&self, d: &[f64]) -> Result<(), String> {
        disc_problem(d, self.steering.params().n_wp).map_or(Ok(()), Err)
    }

    fn start_discrete(&self, d: &mut [f64]) {
        d.fill(0.0);
        // The first sample is taken at the start time, whatever it is.
        d[disc::T_NEXT] = f64::MIN;
        encode(&SteeringState::default(), &mut d[disc::STATE..]);
    }

    fn check_inputs(u: &[f64]) -> Result<(), ModelError> {
        const NAMES: [&str; NU] = ["x_G", "y_G", "Phi", "T_A", "T_B"];
        all_finite(NAMES.into_iter().zip(u.iter().copied()))?;
        temperature_input("T_A", u[3])?;
        temperature_input("T_B", u[4])
    }

    fn derivatives(&self, _at: &At, _dx: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn outputs(&self, _at: &At, _derived: &()) {}

    fn costly_outputs(&self, _at: &At, _derived: &Self::Derived) -> Result<(), ModelError> {
        Ok(())
    }

    fn eval_dual(&self, _at: &At, _seed_x: &[f64], _seed_u: &[f64]) {}

    fn dual_derivative(_point: &(), _i: usize) -> f64 {
        0.0
    }

    fn structure_samples() -> Result<Vec<StructureSample<Self>>, ModelError> {
        Ok(Vec::new())
    }

    fn next_event_time(&self, d: &[f64]) -> Option<f64> {
        Some(d[disc::T_NEXT])
    }

    fn event_update(&self, at: &At, d: &mut [f64]) -> Result<Option<String>, ModelError> {
        let mut controller = self.steering;
        let before = decode(&d[disc::STATE..]);
        controller.set_state(before);
        let u = at.u;
        let out = controller.sample(&SteeringInputs {
            x_g: u[0],
            y_g: u[1],
            phi: u[2],
            t_a: u[3],
            t_b: u[4],
        })?;
        let after = *controller.state();
        if before.samples == 0 {
            d[disc::T_FIRST] = at.t;
        }
        encode(&after, &mut d[disc::STATE..]);
        hold(&out, d);
        // Sample n + 1 at T_FIRST + n T_s (n exact), never at or before now.
        let t_s = controller.params().t_s;
        let mut n = after.samples as f64;
        let mut next = d[disc::T_FIRST] + n * t_s;
        while next <= at.t {
            n += 1.0;
            next = d[disc::T_FIRST] + n * t_s;
        }
        d[disc::T_NEXT] = next;
        let mut report = Vec::new();
        if after.n_unreachable > before.n_unreachable {
            report.push(format!(
                "t = {}: waypoint {} is unreachable (no progress for t_no_progress); going on \
                 to the next one",
                at.t,
                before.waypoint + 1
            ));
        }
        if after.current_too_low && !before.current_too_low {
            report.push(format!(
                "t = {}: the current limit I_max = {} A cannot close a wheel; both currents \
                 are off",
                at.t,
                controller.params().i_max
            ));
        }
        Ok((!report.is_empty()).then(|| report.join("; ")))
    }
}

/// The controller's FMI 2.0 model description.
pub fn model_description_xml() -> Result<String, ModelError> {
    crate::fmi2::xml::model_description_xml::<SteeringFmu>()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The controller's memory survives the FMU's discrete states (fmi2GetFMUstate and
    /// fmi2SetFMUstate go through them) with every phase estimate and mode.
    #[test]
    fn the_controller_memory_round_trips_through_the_discrete_states() {
        let phases = [Phase::Open, Phase::Closed, Phase::Uncertain, Phase::Knocked];
        let modes = [
            Mode::Straight,
            Mode::Left,
            Mode::Right,
            Mode::Release,
            Mode::Fault,
            Mode::Done,
        ];
        for (k, &a) in phases.iter().enumerate() {
            for &b in &phases {
                let s = SteeringState {
                    samples: 17,
                    waypoint: 2,
                    mode: modes[k % modes.len()],
                    phase: [a, b],
                    mismatch_time: 0.35,
                    best_distance: f64::INFINITY,
                    n_unreachable: 1,
                    ..SteeringState::default()
                };
                let mut v = [0.0; 28];
                encode(&s, &mut v);
                assert_eq!(decode(&v), s, "{a:?} {b:?}");
            }
        }
    }

    #[test]
    fn a_valid_memory_passes_the_restore_check_and_each_broken_field_is_named() {
        let s = SteeringState {
            samples: 17,
            waypoint: 2,
            mode: Mode::Left,
            phase: [Phase::Open, Phase::Closed],
            n_unreachable: 1,
            ..SteeringState::default()
        };
        let mut d = [0.0; disc::ND];
        encode(&s, &mut d[disc::STATE..]);
        d[disc::WAYPOINT] = 2.0;
        d[disc::MODE] = 1.0;
        assert_eq!(disc_problem(&d, 4), None);
        for (k, bad, what) in [
            (disc::STATE, 2f64.powi(53) + 2.0, "the sample count"),
            (disc::STATE, 1.5, "the sample count"),
            (disc::STATE + 1, 5.0, "the waypoint index"),
            (disc::STATE + 4, 6.0, "the mode"),
            (disc::STATE + 5, -1.0, "the phase of wheel A"),
            (disc::STATE + 27, f64::NAN, "the current-too-low flag"),
            (disc::MODE, 0.5, "the held mode output"),
            (disc::CURRENT_TOO_LOW, 2.0, "the held current-too-low flag"),
        ] {
            let mut e = d;
            e[k] = bad;
            let m = disc_problem(&e, 4).unwrap_or_else(|| panic!("{what} = {bad} passed"));
            assert!(m.starts_with(what), "{m}");
        }
        // The waypoint bound is the controller's own n_wp.
        assert!(disc_problem(&d, 1).is_some_and(|m| m.starts_with("the waypoint index")));
    }

    #[test]
    fn the_policy_is_the_fmus_own_parameters() {
        use crate::fmu::{FmuModel, InvalidInputs, Policy};
        let p = FmuParams {
            policy: Policy {
                invalid_inputs: InvalidInputs::Hold,
                max_steps: 7,
            },
            ..FmuParams::default()
        };
        let got = <SteeringFmu as FmuModel>::policy(&p);
        assert_eq!(
            (got.invalid_inputs, got.max_steps),
            (InvalidInputs::Hold, 7)
        );
    }
}
