//! The Model Exchange master: the continuous states of every FMU of a [`System`] in one
//! vector, integrated by the crate's Dormand–Prince 5(4) with error control (8(5,3) at tight
//! tolerances).
//!
//! Per evaluation: fmi2SetTime and fmi2SetContinuousStates on every FMU, the signals, the
//! connections in dependency order, fmi2GetDerivatives. After every accepted step
//! fmi2CompletedIntegratorStep. The integrator stops on signal breakpoints and time events
//! (an FMU's nextEventTime), where it handles the event on every FMU (fmi2EnterEventMode,
//! fmi2NewDiscreteStates until settled, fmi2EnterContinuousTimeMode) and restarts.
//! Instants a few ulps apart are the same instant (no sliver steps).
//!
//! State events: after every accepted step the event indicators of every FMU are read
//! before fmi2CompletedIntegratorStep; where one changed sign, the first crossing is
//! located by bisection on the integrator's dense output, the system is set there and the
//! event is handled as above. An FMU that asks to terminate (terminateSimulation) ends the
//! run where it asked, with its message ([`MeSim::stopped`]).
use std::ops::Range;

use super::system::{Failure, Node, System};
use crate::integrate::{self, EvalError, Integrator, Options, Stats};

/// FMU node and its slice of the state vector.
pub(super) type Slices = Vec<(usize, Range<usize>)>;

struct Eval<'x, 'a> {
    sys: &'x mut System<'a>,
    slices: &'x Slices,
    step_event: &'x mut bool,
    /// An FMU asked to terminate after the step.
    terminate: &'x mut Option<String>,
    watch: &'x mut Indicators,
}

/// The event indicators of the FMUs that have them, all in one vector.
struct Indicators {
    /// FMU node and its slice of `z`.
    slices: Slices,
    /// At the last accepted point (or event), and at the point being checked.
    prev: Vec<f64>,
    z: Vec<f64>,
    /// `z` changed sign against `prev` at the end of the last step.
    crossed: bool,
}

impl Indicators {
    fn read(&mut self, sys: &System) -> Result<(), Failure> {
        for (node, r) in &self.slices {
            if let Some(i) = sys.fmu(*node) {
                i.get_event_indicators(&mut self.z[r.clone()])?;
            }
        }
        Ok(())
    }

    /// Whether some indicator has another sign in `z` than in `prev` (FMI 2.0: z > 0
    /// against z <= 0).
    fn changed(&self) -> bool {
        self.prev
            .iter()
            .zip(&self.z)
            .any(|(a, b)| (*a > 0.0) != (*b > 0.0))
    }

    /// The current `z` becomes the memory.
    fn accept(&mut self) {
        self.prev.copy_from_slice(&self.z);
    }
}

fn eval_error(f: Failure) -> EvalError {
    match f {
        Failure::Discard(m) => EvalError::Discard(m),
        Failure::Fatal(m) => EvalError::Fatal(m),
    }
}

/// One evaluation of the whole system at (t, x).
pub(super) fn evaluate(
    sys: &mut System,
    slices: &Slices,
    t: f64,
    x: &[f64],
    dx: &mut [f64],
) -> Result<(), Failure> {
    for (node, r) in slices {
        let Node::Fmu(i) = &sys.nodes[*node] else {
            unreachable!("only FMUs have states")
        };
        i.set_time(t)?;
        if !r.is_empty() {
            i.set_continuous_states(&x[r.clone()])?;
        }
    }
    sys.apply_signals(t)?;
    sys.propagate(t)?;
    for (node, r) in slices {
        let Node::Fmu(i) = &sys.nodes[*node] else {
            unreachable!("only FMUs have states")
        };
        if !r.is_empty() {
            i.get_derivatives(&mut dx[r.clone()])?;
        }
    }
    Ok(())
}

impl integrate::System for Eval<'_, '_> {
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
        evaluate(self.sys, self.slices, t, x, dx).map_err(eval_error)
    }

    fn accepted(&mut self, _t: f64, _x: &[f64]) -> Result<(), EvalError> {
        // The FMUs were last evaluated at the accepted point.
        if !self.watch.slices.is_empty() {
            self.watch.read(self.sys).map_err(eval_error)?;
            self.watch.crossed = self.watch.changed();
            if self.watch.crossed {
                // The step is completed at the located event instead.
                return Ok(());
            }
            self.watch.accept();
        }
        for i in self.sys.fmus() {
            let (event, stop) = i
                .completed_integrator_step()
                .map_err(|e| EvalError::Fatal(e.to_string()))?;
            if stop && self.terminate.is_none() {
                *self.terminate = Some(termination(i));
            }
            *self.step_event |= event;
        }
        Ok(())
    }
}

/// Why an FMU asked to terminate: its latest warning or error message, if it logged one.
fn termination(i: &super::instance::Instance) -> String {
    let why = i.messages().last().map(|m| m.1.clone());
    format!(
        "{} asked to terminate{}",
        i.name,
        why.map_or(String::new(), |m| format!(": {m}"))
    )
}

/// Initialize every FMU of `sys` together: setup, signals at t0, initialization mode with
/// the connections propagated in it (so that no FMU ever sees an unset input), exit.
pub fn initialize(
    sys: &mut System,
    t0: f64,
    stop: f64,
    tolerance: Option<f64>,
) -> Result<(), String> {
    for i in sys.fmus() {
        i.setup_experiment(tolerance, t0, Some(stop))
            .map_err(|e| e.to_string())?;
    }
    sys.apply_signals(t0).map_err(|e| e.to_string())?;
    for i in sys.fmus() {
        i.enter_initialization_mode().map_err(|e| e.to_string())?;
    }
    sys.propagate(t0).map_err(|e| e.to_string())?;
    for i in sys.fmus() {
        i.exit_initialization_mode().map_err(|e| e.to_string())?;
    }
    sys.propagate(t0).map_err(|e| e.to_string())
}

pub struct MeSim<'a> {
    pub sys: System<'a>,
    slices: Slices,
    pub ig: Integrator,
    pub t: f64,
    pub x: Vec<f64>,
    dx: Vec<f64>,
    breakpoints: Vec<f64>,
    next_breakpoint: usize,
    time_event: Option<f64>,
    /// Events handled (time, state and step events).
    pub events: usize,
    /// State events located.
    pub state_events: usize,
    watch: Indicators,
    /// The run ended early because an FMU asked to terminate: time and message.
    pub stopped: Option<(f64, String)>,
}

impl<'a> MeSim<'a> {
    /// Take an initialized system (see [`initialize`]) into continuous-time mode at t0.
    pub fn new(sys: System<'a>, t0: f64, stop: f64, options: Options) -> Result<MeSim<'a>, String> {
        let mut slices = Vec::new();
        let mut n = 0;
        for (k, node) in sys.nodes.iter().enumerate() {
            if let Node::Fmu(i) = node {
                let nx = i.md.derivatives.len();
                slices.push((k, n..n + nx));
                n += nx;
            }
        }
        let mut z_slices = Vec::new();
        let mut nz = 0;
        for (k, node) in sys.nodes.iter().enumerate() {
            if let Node::Fmu(i) = node {
                if i.md.n_event_indicators > 0 {
                    z_slices.push((k, nz..nz + i.md.n_event_indicators));
                    nz += i.md.n_event_indicators;
                }
            }
        }
        let breakpoints = sys.breakpoints(t0, stop);
        let mut sim = MeSim {
            sys,
            slices,
            ig: if nz > 0 {
                // State events are located on the dense output.
                Integrator::for_tolerance(n, options)
            } else {
                Integrator::for_tolerance(n, options).without_dense_output()
            },
            t: t0,
            x: vec![0.0; n],
            dx: vec![0.0; n],
            breakpoints,
            next_breakpoint: 0,
            time_event: None,
            events: 0,
            state_events: 0,
            watch: Indicators {
                slices: z_slices,
                prev: vec![0.0; nz],
                z: vec![0.0; nz],
                crossed: false,
            },
            stopped: None,
        };
        sim.settle_events(false)?;
        sim.read_states()?;
        sim.refresh().map_err(|e| format!("at t = {t0}: {e}"))?;
        sim.watch
            .read(&sim.sys)
            .map_err(|e| format!("at t = {t0}: {e}"))?;
        sim.watch.accept();
        Ok(sim)
    }

    fn read_states(&mut self) -> Result<(), String> {
        for (node, r) in &self.slices {
            if let Some(i) = self.sys.fmu(*node) {
                i.get_continuous_states(&mut self.x[r.clone()])
                    .map_err(|e| e.to_string())?;
            }
        }
        Ok(())
    }

    /// The event iteration on every FMU; from continuous-time mode when `enter`.
    fn settle_events(&mut self, enter: bool) -> Result<(), String> {
        self.time_event = None;
        let mut states_changed = false;
        for i in self.sys.fmus() {
            if enter {
                i.enter_event_mode().map_err(|e| e.to_string())?;
            }
            let info = i.event_iteration()?;
            if info.terminateSimulation != 0 {
                self.stopped = Some((self.t, termination(i)));
                return Ok(());
            }
            states_changed |= info.valuesOfContinuousStatesChanged != 0;
            if info.nextEventTimeDefined != 0 {
                let te = info.nextEventTime;
                self.time_event = Some(self.time_event.map_or(te, |t: f64| t.min(te)));
            }
            i.enter_continuous_time_mode().map_err(|e| e.to_string())?;
        }
        if states_changed {
            self.read_states()?;
        }
        self.ig.restart();
        Ok(())
    }

    /// A sign change of an event indicator within the last step: the first crossing located
    /// by bisection on the dense output (to the resolution of time), the system set just
    /// past it (where the indicator has its new sign) and the event handled there.
    fn state_event(&mut self) -> Result<(), String> {
        let (mut lo, mut hi) = self.ig.dense_interval();
        let mut x = self.x.clone();
        let at = |t: f64| format!("locating a state event at t = {t}");
        while hi - lo > 1e-13 * hi.abs().max(1.0) {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            self.ig.dense(mid, &mut x);
            evaluate(&mut self.sys, &self.slices, mid, &x, &mut self.dx)
                .and_then(|_| self.watch.read(&self.sys))
                .map_err(|e| format!("{}: {e}", at(mid)))?;
            if self.watch.changed() {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        if hi < self.t {
            self.ig.dense(hi, &mut self.x);
            self.t = hi;
        }
        self.refresh().map_err(|e| format!("{}: {e}", at(hi)))?;
        self.state_events += 1;
        self.events += 1;
        self.settle_events(true)?;
        if self.stopped.is_some() {
            return Ok(());
        }
        self.refresh()
            .map_err(|e| format!("at t = {}: {e}", self.t))?;
        self.watch
            .read(&self.sys)
            .map_err(|e| format!("at t = {}: {e}", self.t))?;
        self.watch.accept();
        Ok(())
    }

    /// Evaluate the system at the current (t, x): every output belongs to this point.
    pub fn refresh(&mut self) -> Result<(), Failure> {
        evaluate(&mut self.sys, &self.slices, self.t, &self.x, &mut self.dx)
    }

    /// The derivatives at the current point (after [`MeSim::refresh`]).
    pub fn derivatives(&self) -> &[f64] {
        &self.dx
    }

    /// Replace the continuous states (e.g. the renormalised twin of a Lyapunov estimate).
    pub fn set_states(&mut self, x: &[f64]) {
        self.x.copy_from_slice(x);
        self.ig.restart();
    }

    /// The next time event some FMU announced (its nextEventTime), if any.
    pub fn next_time_event(&self) -> Option<f64> {
        self.time_event
    }

    pub fn stats(&self) -> Stats {
        self.ig.stats()
    }

    /// Integrate to `t_end`, stopping at breakpoints and events on the way; afterwards the
    /// FMUs are evaluated at the final point.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), String> {
        while self.t < t_end && self.stopped.is_none() {
            while self
                .breakpoints
                .get(self.next_breakpoint)
                .is_some_and(|&b| b <= self.t)
            {
                self.next_breakpoint += 1;
            }
            let bp = self.breakpoints.get(self.next_breakpoint).copied();
            let te = self.time_event;
            let mut target = t_end;
            if let Some(b) = bp.filter(|&b| b < target) {
                target = b;
            }
            if let Some(e) = te.filter(|&e| e < target) {
                target = e.max(self.t);
            }
            let mut step_event = false;
            let mut terminate = None;
            let mut ev = Eval {
                sys: &mut self.sys,
                slices: &self.slices,
                step_event: &mut step_event,
                terminate: &mut terminate,
                watch: &mut self.watch,
            };
            self.ig
                .step(&mut ev, &mut self.t, &mut self.x, target)
                .map_err(|e| e.to_string())?;
            if self.watch.crossed {
                self.watch.crossed = false;
                self.state_event()?;
                continue;
            }
            if let Some(m) = terminate {
                self.stopped = Some((self.t, m));
                break;
            }
            // At a signal's corner the step ends; the derivative kept for the next step was
            // evaluated there with the signal's value from the corner on, so no restart.
            let timed = self.t >= target && te.is_some_and(|e| e <= target);
            if timed || step_event {
                self.refresh()
                    .map_err(|e| format!("at t = {}: {e}", self.t))?;
                self.settle_events(true)?;
                self.events += 1;
            }
        }
        if self.stopped.is_some() {
            // The FMU that asked to terminate stays where it asked (in Event Mode).
            return Ok(());
        }
        self.refresh()
            .map_err(|e| format!("at t = {}: {e}", self.t))
    }
}
