//! The Model Exchange master: the continuous states of every FMU of a [`System`] in one
//! vector, integrated by the crate's Dormand–Prince 5(4) with error control (8(5,3) at tight
//! tolerances).
//!
//! Per evaluation: fmi2SetTime and fmi2SetContinuousStates on every FMU, the signals (set
//! only when a value changed), the connections in dependency order, fmi2GetDerivatives. After every accepted step
//! fmi2CompletedIntegratorStep. The integrator stops on signal breakpoints and time events
//! (an FMU's nextEventTime), where it handles the event on every FMU (fmi2EnterEventMode,
//! fmi2NewDiscreteStates until settled, fmi2EnterContinuousTimeMode) and restarts.
//! Instants a few ulps apart are the same instant (no sliver steps).
//!
//! Output points: with DOPRI5 the steps land on every output point (as the scenarios'
//! recorded results always had it); with DOP853 (tight tolerances) the steps are sized by
//! the error control alone and the state at an output point comes from the 7th-order dense
//! output, whose 3 extra stages are evaluated only for the steps that hold an output point
//! or a crossing. Whatever a step finds at its end (an event, a termination) or inside it
//! (a crossing) is handled when the run gets there, after the output points before it.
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

/// The system as a plain right-hand side (no step hooks): for the dense output's stages.
struct Rhs<'x, 'a> {
    sys: &'x mut System<'a>,
    slices: &'x Slices,
}

impl integrate::System for Rhs<'_, '_> {
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
        evaluate(self.sys, self.slices, t, x, dx).map_err(eval_error)
    }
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

/// Something the last step found at its end (or inside it) that is handled when the run
/// gets there: at once, unless an output point before it is to be reported first.
#[derive(Debug, Clone, PartialEq)]
enum Deferred {
    /// An event indicator's crossing, located at this time inside the last step.
    Crossing(f64),
    /// A time event or an FMU's step event at the end of the last step.
    Event,
    /// An FMU asked to terminate at the end of the last step.
    Terminate(String),
}

pub struct MeSim<'a> {
    pub sys: System<'a>,
    slices: Slices,
    pub ig: Integrator,
    /// The point the FMUs were last evaluated at by [`MeSim::advance_to`] (an output point).
    pub t: f64,
    pub x: Vec<f64>,
    /// The integrator's point: at `t`, or one step ahead of it when the output at `t` came
    /// from the dense output.
    t_int: f64,
    x_int: Vec<f64>,
    deferred: Option<Deferred>,
    stop: f64,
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
            // State events are located on the dense output (prepared only for the steps
            // where an indicator changed sign).
            ig: Integrator::for_tolerance(n, options),
            t: t0,
            x: vec![0.0; n],
            t_int: t0,
            x_int: vec![0.0; n],
            deferred: None,
            stop,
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

    /// The FMUs' states at the current point; the integrator continues from there.
    fn read_states(&mut self) -> Result<(), String> {
        for (node, r) in &self.slices {
            if let Some(i) = self.sys.fmu(*node) {
                i.get_continuous_states(&mut self.x[r.clone()])
                    .map_err(|e| e.to_string())?;
            }
        }
        self.x_int.copy_from_slice(&self.x);
        Ok(())
    }

    /// The current point becomes the integrator's (after an event or a jump).
    fn sync(&mut self) {
        self.t_int = self.t;
        self.x_int.copy_from_slice(&self.x);
    }

    /// The current point is the integrator's.
    fn catch_up(&mut self) {
        self.t = self.t_int;
        self.x.copy_from_slice(&self.x_int);
    }

    /// Whether outputs come from the dense output instead of steps that land on them: when
    /// it is as accurate as the steps (DOP853's 7th-order extension, at tight tolerances).
    /// With DOPRI5 the steps land on every output point, as the recorded results of the
    /// scenarios always had it.
    fn interpolates(&self) -> bool {
        self.ig.full_order_dense_output()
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

    /// A sign change of an event indicator within the last step: the first crossing, located
    /// by bisection on the dense output (to the resolution of time); returns the time just
    /// past it (where the indicator has its new sign).
    fn locate_crossing(&mut self) -> Result<f64, String> {
        let (mut lo, mut hi) = self.ig.dense_interval();
        let mut x = self.x_int.clone();
        let at = |t: f64| format!("locating a state event at t = {t}");
        let mut rhs = Rhs {
            sys: &mut self.sys,
            slices: &self.slices,
        };
        self.ig
            .prepare_dense(&mut rhs)
            .map_err(|e| format!("{}: {}", at(hi), integrate::eval_message(e)))?;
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
        Ok(hi)
    }

    /// Handle what the last step found, where it belongs (the integrator continues there).
    fn handle(&mut self, d: Deferred) -> Result<(), String> {
        match d {
            Deferred::Crossing(hi) => {
                if hi < self.t_int {
                    self.ig.dense(hi, &mut self.x_int);
                    self.t_int = hi;
                }
                self.catch_up();
                let at = |t: f64| format!("at the state event at t = {t}");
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
            }
            Deferred::Event => {
                self.catch_up();
                self.refresh()
                    .map_err(|e| format!("at t = {}: {e}", self.t))?;
                self.settle_events(true)?;
                self.events += 1;
            }
            Deferred::Terminate(m) => {
                self.catch_up();
                self.stopped = Some((self.t, m));
            }
        }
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

    /// Replace the continuous states at the current time (e.g. the renormalised twin of a
    /// Lyapunov estimate): the integrator starts again from there.
    pub fn set_states(&mut self, x: &[f64]) {
        self.x.copy_from_slice(x);
        self.sync();
        self.deferred = None;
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
    /// FMUs are evaluated at `t_end` (from the dense output when the integrator is ahead,
    /// see [`MeSim::interpolates`]).
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), String> {
        let interpolates = self.interpolates();
        loop {
            if let Some(d) = &self.deferred {
                let at = match d {
                    Deferred::Crossing(hi) => *hi,
                    Deferred::Event | Deferred::Terminate(_) => self.t_int,
                };
                if at > t_end && !self.ig.same_instant(t_end, at) {
                    break;
                }
                let d = self.deferred.take().expect("checked above");
                self.handle(d)?;
                continue;
            }
            if self.stopped.is_some() {
                // The FMU that asked to terminate stays where it asked (in Event Mode).
                return Ok(());
            }
            if self.t_int >= t_end {
                break;
            }
            while self
                .breakpoints
                .get(self.next_breakpoint)
                .is_some_and(|&b| b <= self.t_int)
            {
                self.next_breakpoint += 1;
            }
            let bp = self.breakpoints.get(self.next_breakpoint).copied();
            let te = self.time_event;
            let mut target = if interpolates {
                self.stop.max(t_end)
            } else {
                t_end
            };
            if let Some(b) = bp.filter(|&b| b < target) {
                target = b;
            }
            if let Some(e) = te.filter(|&e| e < target) {
                target = e.max(self.t_int);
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
                .step(&mut ev, &mut self.t_int, &mut self.x_int, target)
                .map_err(|e| e.to_string())?;
            // At a signal's corner the step ends; the derivative kept for the next step was
            // evaluated there with the signal's value from the corner on, so no restart.
            let timed = self.t_int >= target && te.is_some_and(|e| e <= target);
            self.deferred = if self.watch.crossed {
                self.watch.crossed = false;
                Some(Deferred::Crossing(self.locate_crossing()?))
            } else if let Some(m) = terminate {
                Some(Deferred::Terminate(m))
            } else if timed || step_event {
                Some(Deferred::Event)
            } else {
                None
            };
        }
        if interpolates && self.t_int > t_end && !self.ig.same_instant(t_end, self.t_int) {
            let mut rhs = Rhs {
                sys: &mut self.sys,
                slices: &self.slices,
            };
            self.ig.prepare_dense(&mut rhs).map_err(|e| {
                format!(
                    "the solution at t = {t_end}: {}",
                    integrate::eval_message(e)
                )
            })?;
            self.ig.dense(t_end, &mut self.x);
            self.t = t_end;
        } else {
            self.catch_up();
        }
        self.refresh()
            .map_err(|e| format!("at t = {}: {e}", self.t))
    }
}
