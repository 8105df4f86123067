//! FMI 2.0 Co-Simulation for any model: `fmi2DoStep` advances the model with the embedded
//! Dormand–Prince 5(4) integrator (8(5,3) at tight tolerances) under error control (tolerance from fmi2SetupExperiment),
//! inputs held over the step or ramped with their first derivatives, time events of sampled
//! models handled inside the step. Output derivatives come from the exact directional
//! derivatives.
//!
//! The internal steps are sized by the error control alone. While nothing is set between
//! two communication steps (inputs, states, parameters: compared bit for bit), the solver
//! runs on past a communication point and the FMU's state there is its dense output; the
//! next fmi2DoStep continues from where the solver is. When the master does set something,
//! the solver restarts from the communication point. A ramped step, a time event and the
//! stopTime end internal steps exactly.
use super::instance::{FmiResult, Instance, Problem};
use super::ops::{lookup, OK};
use super::state::ModelState;
use super::types::*;
use super::watch::{self, Watch, WatchMemory};
use crate::fmu::{Access, At, FmuModel, Reaction};
use crate::integrate::{EvalError, Failure, Integrator, Options, Snapshot, System};
use crate::model::ModelError;

/// Absolute tolerance of the embedded solver relative to its relative tolerance.
pub const ATOL_PER_RTOL: f64 = 1e-2;

/// The longest internal step of the embedded solver [s] (11.6 days): longer than any transient
/// of these models, and finite, so that the step the error control proposes for a model at
/// rest (fivefold per step) stays finite however often the solver restarts.
pub const H_MAX: f64 = 1e6;

/// The embedded solver's options (the tolerances are set at each step).
fn solver_options() -> Options {
    Options {
        h_max: H_MAX,
        ..Options::default()
    }
}

/// The Co-Simulation solver and what a step needs besides the model's values.
pub struct CoSim {
    pub solver: Integrator,
    /// First derivatives of the inputs for the next step (fmi2SetRealInputDerivatives).
    pub du: Vec<f64>,
    /// Inputs at the start of the step and at a stage time (scratch, allocated once).
    u0: Vec<f64>,
    u_t: Vec<f64>,
    /// Nothing was set since the last step: the solver may continue from (t_int, x_int).
    pub fsal_valid: bool,
    /// Where the solver is: at or ahead of the FMU's time (dense output in between).
    pub t_int: f64,
    pub x_int: Vec<f64>,
    /// End of the last communication step that succeeded (the last successful time).
    pub last_successful_time: f64,
    /// The FMU cannot go on (after a discarded step): fmi2Terminated.
    pub terminated: bool,
    /// The event indicators along the solver's steps.
    pub watch: Watch,
}

impl CoSim {
    pub fn new(nx: usize, nu: usize, nz: usize) -> CoSim {
        CoSim {
            solver: Integrator::for_tolerance(nx, solver_options()),
            du: vec![0.0; nu],
            u0: vec![0.0; nu],
            u_t: vec![0.0; nu],
            fsal_valid: false,
            t_int: 0.0,
            x_int: vec![0.0; nx],
            last_successful_time: 0.0,
            terminated: false,
            watch: Watch::new(nx, nu, nz),
        }
    }

    pub fn reset(&mut self) {
        self.du.fill(0.0);
        self.solver.set_next_step(Options::default().h_init);
        *self.solver.stats_mut() = Default::default();
        self.fsal_valid = false;
        self.last_successful_time = 0.0;
        self.terminated = false;
        self.watch.restart();
    }

    pub fn snapshot(&self) -> CsSnapshot {
        CsSnapshot {
            solver: self.solver.snapshot(),
            continuation: self.fsal_valid,
            t_int: self.t_int,
            x_int: self.x_int.clone(),
            last_successful_time: self.last_successful_time,
            terminated: self.terminated,
            watch: self.watch.memory(),
        }
    }

    /// Back to a saved solver state (FMU state), so that the next steps repeat bit for bit,
    /// with the same crossings located and reported.
    pub fn restore(&mut self, s: &CsSnapshot) {
        self.solver.restore(&s.solver);
        self.fsal_valid = s.continuation;
        self.t_int = s.t_int;
        self.x_int.copy_from_slice(&s.x_int);
        self.last_successful_time = s.last_successful_time;
        self.terminated = s.terminated;
        self.watch.recall(&s.watch);
    }
}

/// What an FMU state keeps of the Co-Simulation solver.
#[derive(Clone, Debug, PartialEq)]
pub struct CsSnapshot {
    pub solver: Snapshot,
    pub continuation: bool,
    pub t_int: f64,
    pub x_int: Vec<f64>,
    pub last_successful_time: f64,
    pub terminated: bool,
    /// The event indicators' memory and a stop located ahead of the FMU's time.
    pub watch: WatchMemory,
}

/// The model as an ODE for the solver, with the inputs ramped over the step.
struct Rhs<'a, M: FmuModel> {
    model: &'a M,
    t0: f64,
    u0: &'a [f64],
    du: &'a [f64],
    ramped: bool,
    u: &'a mut [f64],
    disc: &'a [f64],
}

fn eval_error(e: ModelError) -> EvalError {
    match e {
        ModelError::OutOfDomain { .. } | ModelError::ServoSingular { .. } => {
            EvalError::Discard(e.to_string())
        }
        _ => EvalError::Fatal(e.to_string()),
    }
}

impl<M: FmuModel> System for Rhs<'_, M> {
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
        if self.ramped {
            for ((u, u0), du) in self.u.iter_mut().zip(self.u0).zip(self.du) {
                *u = u0 + du * (t - self.t0);
            }
            M::check_inputs(self.u).map_err(|e| {
                EvalError::Fatal(format!("the inputs ramped with their derivatives: {e}"))
            })?;
        }
        let at = At {
            t,
            x,
            u: self.u,
            disc: self.disc,
        };
        self.model
            .derivatives(&at, dx)
            .map(|_| ())
            .map_err(eval_error)
    }
}

/// Inputs `dt` after the start of a ramp (unchanged when no input is ramped).
fn ramp(u: &mut [f64], u0: &[f64], du: &[f64], dt: f64) {
    if du.iter().any(|&d| d != 0.0) {
        for ((u, u0), du) in u.iter_mut().zip(u0).zip(du) {
            *u = u0 + du * dt;
        }
    }
}

/// A value leaving with fmi2OK must be finite.
fn finite_value(name: &str, v: f64) -> Result<f64, Problem> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Problem::discard(format!(
            "the derivative of {name} is not finite ({v:?})"
        )))
    }
}

/// Two communication points closer than this (relative) are the same instant.
const SAME_INSTANT: f64 = 1e-10;

impl<M: FmuModel> Instance<M> {
    /// Forget cached values but keep the solver's last derivative (the state moved along
    /// the solution the solver computed).
    fn invalidate_values(&mut self) {
        let keep = self.cs.fsal_valid;
        self.invalidate();
        self.cs.fsal_valid = keep;
    }

    pub fn do_step(&mut self, t_comm: f64, h: f64) -> FmiResult {
        if !(h.is_finite() && h > 0.0) {
            return Err(Problem::error(format!(
                "communicationStepSize = {h:?} must be a positive finite number"
            )));
        }
        let scale = t_comm.abs().max(self.time.abs()).max(1.0);
        if !t_comm.is_finite() || (t_comm - self.time).abs() > SAME_INSTANT * scale {
            return Err(Problem::error(format!(
                "currentCommunicationPoint = {t_comm:?} is not the FMU's time {:?}",
                self.time
            )));
        }
        let t_end = t_comm + h;
        if let Some(stop) = self.stop_time {
            if t_end > stop + SAME_INSTANT * scale {
                return Err(Problem::error(format!(
                    "the step to t = {t_end:?} goes past the stopTime = {stop:?} given at the \
                     start of the experiment"
                )));
            }
        }
        self.model()?;
        let rtol = self.tolerance.unwrap_or(M::info().experiment.tolerance);
        // The tolerance picks the method (DOP853 at tight tolerances); a new method starts
        // afresh.
        if self.cs.solver.set_tolerances(rtol, rtol * ATOL_PER_RTOL) {
            self.cs.fsal_valid = false;
        }
        let ramped = self.cs.du.iter().any(|&d| d != 0.0);
        if !self.cs.fsal_valid || ramped || self.cs.t_int < self.time {
            // Something was set (or the inputs ramp): start again from this point.
            self.cs.solver.restart();
            self.cs.watch.restart();
            self.cs.t_int = self.time;
            self.cs.x_int.copy_from_slice(&self.x);
        }
        self.time = t_comm;
        // A stop located in an earlier step, ahead of the time then: the run ends there.
        if let Some((ts, m)) = self.cs.watch.pending_stop.take() {
            if ts <= t_end {
                return Err(self.stop_at(t_comm, h, ts, &m));
            }
            self.cs.watch.pending_stop = Some((ts, m));
        }
        self.cs.u0.copy_from_slice(&self.u);
        // How far an internal step may go: to the end of a ramped step (the ramp is only
        // defined over it), else to the stopTime.
        // Never short of the step's end, which may lie a few ulps past the stop time.
        let reach = if ramped {
            t_end
        } else {
            self.stop_time.map_or(f64::INFINITY, |stop| stop.max(t_end))
        };
        let nx = M::info().nx;
        let model = self.model.as_ref().expect("built above");
        // The work this step may take (max_steps): solver trials and time events.
        let budget = M::policy(&self.params).max_steps as usize;
        let trials_before = self.cs.solver.stats().trials();
        let mut events = 0usize;
        let mut spent = false;
        let mut failure = None;
        let mut stop: Option<(f64, String)> = None;
        // What sampled models reported (rare: allocated only then).
        let mut reports: Vec<String> = Vec::new();
        // A sample within SAME_INSTANT of the step's end belongs to the next step (taken at
        // its start with the inputs the master sets there), never to this one: the choice
        // must not depend on the last ulp of the communication points.
        let late = t_end - SAME_INSTANT * scale;
        loop {
            let event = model.next_event_time(&self.disc).filter(|&te| te < late);
            let target = event.map_or(t_end, |te| te.max(self.time).min(t_end));
            let limit = event.map_or(reach, |te| te.max(self.time).min(reach));
            if nx > 0 {
                self.cs.u_t.copy_from_slice(&self.u);
                let mut rhs = Rhs {
                    model,
                    t0: t_comm,
                    u0: &self.cs.u0,
                    du: &self.cs.du,
                    ramped,
                    u: &mut self.cs.u_t,
                    disc: &self.disc,
                };
                let inputs = watch::Inputs {
                    t0: t_comm,
                    u0: &self.cs.u0,
                    du: &self.cs.du,
                    disc: &self.disc,
                };
                let watch = &mut self.cs.watch;
                let mut crossing = None;
                if watch.is_active() && !watch.valid {
                    crossing = watch
                        .start(model, &inputs, self.cs.t_int, &self.cs.x_int, &self.warned)
                        .map_err(Problem::from)?;
                }
                loop {
                    if let Some(c) = crossing.take() {
                        match c.reaction {
                            Reaction::None => {}
                            Reaction::Warn(m) => {
                                self.warned[c.indicator] = true;
                                reports.push(m);
                            }
                            Reaction::Stop(m) if c.t <= target => stop = Some((c.t, m)),
                            Reaction::Stop(m) => watch.pending_stop = Some((c.t, m)),
                        }
                    }
                    if stop.is_some()
                        || self.cs.t_int >= target
                        || self.cs.solver.same_instant(self.cs.t_int, target)
                    {
                        break;
                    }
                    let r = self.cs.solver.step(
                        &mut rhs,
                        &mut self.cs.t_int,
                        &mut self.cs.x_int,
                        limit,
                    );
                    if let Err(f) = r {
                        failure = Some(f);
                        break;
                    }
                    if self.cs.solver.stats().trials() - trials_before + events >= budget
                        && self.cs.t_int < target
                        && !self.cs.solver.same_instant(self.cs.t_int, target)
                    {
                        spent = true;
                        break;
                    }
                    if watch.is_active() {
                        let solver = &mut self.cs.solver;
                        let interval = solver.dense_interval();
                        // Full order only where a crossing is located (3 more evaluations).
                        let mut dense = |t: f64, x: &mut [f64]| {
                            solver.prepare_dense(&mut rhs).map_err(|e| {
                                Problem::discard(format!(
                                    "locating an event: {}",
                                    crate::integrate::eval_message(e)
                                ))
                            })?;
                            solver.dense(t, x);
                            Ok(())
                        };
                        crossing = watch.step(
                            model,
                            &inputs,
                            interval,
                            &self.cs.x_int,
                            &mut dense,
                            &self.warned,
                        )?;
                    }
                }
                if failure.is_some() || stop.is_some() || spent {
                    break;
                }
                if self.cs.t_int <= target || self.cs.solver.same_instant(target, self.cs.t_int) {
                    self.x.copy_from_slice(&self.cs.x_int);
                } else {
                    if let Err(e) = self.cs.solver.prepare_dense(&mut rhs) {
                        failure = Some(Failure::Fatal {
                            t: target,
                            message: format!(
                                "the solution at the communication point: {}",
                                crate::integrate::eval_message(e)
                            ),
                        });
                        break;
                    }
                    self.cs.solver.dense(target, &mut self.x);
                }
            }
            self.time = target;
            if event.is_some_and(|te| te <= target) {
                ramp(&mut self.u, &self.cs.u0, &self.cs.du, self.time - t_comm);
                let before = self.disc.clone();
                let at = At {
                    t: self.time,
                    x: &self.x,
                    u: &self.u,
                    disc: &before,
                };
                match model.event_update(&at, &mut self.disc) {
                    Ok(Some(message)) => reports.push(message),
                    Ok(None) => {}
                    Err(e) => {
                        self.invalidate();
                        return Err(e.into());
                    }
                }
                self.cs.solver.restart();
                self.cs.t_int = self.time;
                self.cs.x_int.copy_from_slice(&self.x);
                events += 1;
                if target < t_end
                    && self.cs.solver.stats().trials() - trials_before + events >= budget
                {
                    spent = true;
                    break;
                }
            }
            if target >= t_end {
                break;
            }
        }
        if !reports.is_empty() {
            self.report(&reports.join("; "));
        }
        if let Some(f) = failure {
            return Err(self.step_failed(t_comm, h, f));
        }
        if spent {
            let trials = self.cs.solver.stats().trials() - trials_before;
            return Err(self.budget_spent(t_comm, h, budget, trials, events));
        }
        if let Some((ts, m)) = stop {
            return Err(self.stop_at(t_comm, h, ts, &m));
        }
        self.time = t_end;
        ramp(&mut self.u, &self.cs.u0, &self.cs.du, t_end - t_comm);
        // Input derivatives apply to one step; the inputs now hold their ramped values.
        self.cs.du.fill(0.0);
        self.cs.last_successful_time = t_end;
        self.cs.fsal_valid = !ramped;
        self.invalidate_values();
        OK
    }

    /// The model ended the run at `ts` (a located crossing): the FMU stays there, on the
    /// solver's dense output, and the step is discarded.
    fn stop_at(&mut self, t_comm: f64, h: f64, ts: f64, message: &str) -> Problem {
        let ts = ts.max(t_comm);
        if ts >= self.cs.t_int {
            self.x.copy_from_slice(&self.cs.x_int);
        } else {
            self.cs.solver.dense(ts, &mut self.x);
        }
        self.end_step_at(t_comm, ts);
        self.mode = ModelState::STEP_FAILED;
        Problem::discard(format!(
            "{message}; the step from t = {t_comm:?} over {h:?} s stopped at t = {ts:?} \
             (the last successful time)"
        ))
    }

    /// A step that ends early: the FMU (whose states are already those of `reached`) stays at
    /// `reached`, the last successful time, and cannot step on.
    fn end_step_at(&mut self, t_comm: f64, reached: f64) {
        self.time = reached;
        ramp(&mut self.u, &self.cs.u0, &self.cs.du, reached - t_comm);
        self.cs.last_successful_time = reached;
        self.cs.terminated = true;
        self.invalidate();
    }

    /// The instance stays at the last point the solver accepted; the step is discarded.
    fn step_failed(&mut self, t_comm: f64, h: f64, failure: Failure) -> Problem {
        let reached = self.cs.t_int;
        self.x.copy_from_slice(&self.cs.x_int);
        self.end_step_at(t_comm, reached);
        let message = format!(
            "the step from t = {t_comm:?} over {h:?} s stopped at t = {reached:?}: {failure}; the \
             FMU stays at t = {reached:?} (the last successful time)"
        );
        match failure {
            Failure::StepSizeUnderflow { .. } => {
                self.mode = ModelState::STEP_FAILED;
                Problem::discard(message)
            }
            Failure::Fatal { .. } => Problem::error(message),
        }
    }

    /// The step took `max_steps` internal steps without reaching its end: the instance stays
    /// at the last point reached (the last accepted step, or the last time event), the step is
    /// discarded, and the message names the state that changes fastest there.
    fn budget_spent(
        &mut self,
        t_comm: f64,
        h: f64,
        budget: usize,
        trials: usize,
        events: usize,
    ) -> Problem {
        let reached = if M::info().nx > 0 {
            self.cs.t_int.max(self.time)
        } else {
            self.time
        };
        if M::info().nx > 0 {
            self.x.copy_from_slice(&self.cs.x_int);
        }
        self.end_step_at(t_comm, reached);
        self.mode = ModelState::STEP_FAILED;
        let fastest = self.fastest_state().unwrap_or_default();
        let stats = self.cs.solver.stats();
        Problem::discard(format!(
            "the step from t = {t_comm:?} over {h:?} s took max_steps = {budget} internal steps \
             ({trials} solver trials, {events} time events; {} rejected and {} discarded trials \
             in this run; next trial step {:?} s) and stopped at t = {reached:?} \
             (the last successful time){fastest}; raise max_steps, or take shorter \
             communication steps",
            stats.rejected,
            stats.discarded,
            self.cs.solver.next_step(),
        ))
    }

    /// "; fastest state: NAME (dNAME/dt = ... UNIT/s)": the state whose rate is largest
    /// against its error scale (atol + rtol |x|) at the current point.
    fn fastest_state(&mut self) -> Option<String> {
        let info = M::info();
        if info.nx == 0 {
            return None;
        }
        let rtol = self.tolerance.unwrap_or(info.experiment.tolerance);
        let dx = self.derivatives().ok()?.to_vec();
        let (i, _) = dx
            .iter()
            .zip(&self.x)
            .map(|(d, x)| d.abs() / (rtol * ATOL_PER_RTOL + rtol * x.abs()))
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))?;
        let v = &info.variables[info.state_vr(i) as usize];
        Some(format!(
            "; fastest state there: {} (d{}/dt = {:?} {}/s)",
            v.name, v.name, dx[i], v.unit
        ))
    }

    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> FmiResult {
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let v = lookup::<M>(vr)?;
            let Access::Input(i) = v.access else {
                return Err(Problem::error(format!(
                    "{} (value reference {vr}) is not a real input",
                    v.name
                )));
            };
            if order != 1 {
                return Err(Problem::error(format!(
                    "derivative order {order} of {} is not supported (only 1: the inputs are \
                     ramped linearly over a step)",
                    v.name
                )));
            }
            if !value.is_finite() {
                return Err(Problem::error(format!(
                    "the derivative of {} = {value:?} is not finite",
                    v.name
                )));
            }
            self.cs.du[i] = value;
        }
        OK
    }

    /// First derivatives of outputs: the directional derivative along (dx/dt, du/dt).
    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> FmiResult {
        for (&vr, &order) in vrs.iter().zip(orders) {
            let v = lookup::<M>(vr)?;
            if v.causality() != crate::fmu::Causality::Output || v.is_integer() {
                return Err(Problem::error(format!(
                    "{} (value reference {vr}) is not a Real output",
                    v.name
                )));
            }
            if order != 1 {
                return Err(Problem::error(format!(
                    "derivative order {order} of {} is not available (maxOutputDerivativeOrder \
                     is 1)",
                    v.name
                )));
            }
        }
        self.derivatives()?;
        self.seed_x.copy_from_slice(&self.cache.dx);
        self.seed_u.copy_from_slice(&self.cs.du);
        self.directional(vrs, values)?;
        if self.model.as_ref().is_some_and(M::depends_on_time) {
            self.add_time_derivatives(vrs, values)?;
        }
        OK
    }

    /// Add to `values` the outputs' partial derivatives with respect to time alone (a model
    /// with a forcing or a profile of time): the model's exact ones, else a central
    /// difference over 1e-7 s (relative to the time).
    fn add_time_derivatives(&mut self, vrs: &[u32], values: &mut [f64]) -> FmiResult {
        let model = self.model.as_ref().expect("built with the derivatives");
        let derived = self.cache.derived.expect("set with the derivatives");
        let at = self.at();
        if let Some(dt) = model.time_derivative_outputs(&at, &derived) {
            for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
                if let Access::Output { get, .. } = M::info().variables[vr as usize].access {
                    *out += get(&dt);
                }
            }
            return OK;
        }
        let h = 1e-7 * self.time.abs().max(1.0);
        let mut dx = vec![0.0; M::info().nx];
        let mut side = |t: f64| -> Result<(M::Outputs, Option<M::Costly>), Problem> {
            let at = At { t, ..at };
            let d = model.derivatives(&at, &mut dx)?;
            let costly = vrs
                .iter()
                .any(|&vr| {
                    matches!(
                        M::info().variables[vr as usize].access,
                        Access::Costly { .. }
                    )
                })
                .then(|| model.costly_outputs(&at, &d))
                .transpose()?;
            Ok((model.outputs(&at, &d), costly))
        };
        let (hi, lo) = (side(self.time + h)?, side(self.time - h)?);
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = &M::info().variables[vr as usize];
            let d = match v.access {
                Access::Output { get, .. } => (get(&hi.0) - get(&lo.0)) / (2.0 * h),
                Access::Costly { get, .. } => match (&hi.1, &lo.1) {
                    (Some(a), Some(b)) => (get(a) - get(b)) / (2.0 * h),
                    _ => 0.0,
                },
                _ => 0.0,
            };
            *out = finite_value(v.name, *out + d)?;
        }
        OK
    }

    pub fn get_status(&self, kind: fmi2StatusKind) -> Result<fmi2Status, Problem> {
        Err(Problem::discard(format!(
            "status kind {kind} is not available from fmi2GetStatus: this FMU never returns \
             fmi2Pending (no asynchronous steps)"
        )))
    }

    pub fn get_real_status(&self, kind: fmi2StatusKind, value: &mut f64) -> FmiResult {
        if kind == fmi2LastSuccessfulTime {
            *value = self.cs.last_successful_time;
            OK
        } else {
            Err(Problem::discard(format!(
                "status kind {kind} is not a Real status (only fmi2LastSuccessfulTime = \
                 {fmi2LastSuccessfulTime})"
            )))
        }
    }

    pub fn get_boolean_status(&self, kind: fmi2StatusKind, value: &mut fmi2Boolean) -> FmiResult {
        if kind == fmi2Terminated {
            *value = if self.cs.terminated {
                fmi2True
            } else {
                fmi2False
            };
            OK
        } else {
            Err(Problem::discard(format!(
                "status kind {kind} is not a Boolean status (only fmi2Terminated = \
                 {fmi2Terminated})"
            )))
        }
    }
}
