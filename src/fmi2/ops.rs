//! What each common and Model Exchange function does to an instance, in plain Rust (slices,
//! no raw pointers), for any model.
use super::fmu_state::{Bookkeeping, FmuState};
use super::inputs::{same_bits, value_problem};
use super::instance::{FmiResult, Instance, Interface, Problem};
use super::state::*;
use super::types::*;
use crate::fmu::{Access, At, FmuModel, Variable};

pub(crate) const OK: FmiResult = Ok(fmi2Status::fmi2OK);

/// The smallest relative tolerance the embedded solver is given: below it the error control
/// asks for steps whose rounding errors exceed the tolerance (about 450 ulps of a state), so
/// every step would be a Discard. A smaller tolerance is replaced by this one, with a report.
pub const MIN_TOLERANCE: f64 = 1e-13;

pub(crate) fn lookup<M: FmuModel>(vr: u32) -> Result<&'static Variable<M>, Problem> {
    M::info().by_vr(vr).ok_or_else(|| {
        Problem::error(format!(
            "unknown value reference {vr} (this model has 0..{})",
            M::info().variables.len() - 1
        ))
    })
}

fn check_len(what: &str, n: usize, nx: usize) -> Result<(), Problem> {
    if n == nx {
        Ok(())
    } else {
        Err(Problem::error(format!(
            "{what} has length {n}, but the model has {nx} continuous states"
        )))
    }
}

/// A value that is about to leave the FMU with fmi2OK must be finite.
fn finite_out<M: FmuModel>(v: &Variable<M>, value: f64) -> Result<f64, Problem> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Problem::discard(format!(
            "{} = {value:?} is not finite at this point",
            v.name
        )))
    }
}

impl<M: FmuModel> Instance<M> {
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        if !start.is_finite() {
            return Err(Problem::error(format!(
                "startTime = {start:?} is not finite"
            )));
        }
        if let Some(t) = stop {
            if !t.is_finite() {
                return Err(Problem::error(format!("stopTime = {t:?} is not finite")));
            }
            if t < start {
                return Err(Problem::error(format!(
                    "stopTime = {t:?} is before startTime = {start:?}"
                )));
            }
        }
        self.stop_time = stop;
        self.time = start;
        self.tolerance = match tolerance {
            Some(t) if !(t.is_finite() && t > 0.0 && t < 1.0) => {
                self.report(&format!(
                    "SetupExperiment: ignoring tolerance = {t:?} (must be in (0, 1)); the \
                     default {:?} is used",
                    M::info().experiment.tolerance
                ));
                None
            }
            Some(t) if t < MIN_TOLERANCE => {
                self.report(&format!(
                    "SetupExperiment: tolerance = {t:?} is below what the embedded solver can \
                     reach in double precision; {MIN_TOLERANCE:?} is used"
                ));
                Some(MIN_TOLERANCE)
            }
            t => t,
        };
        OK
    }

    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.mode = ModelState::INITIALIZATION_MODE;
        self.log_event("entered Initialization Mode");
        OK
    }

    /// Build the model from the parameters (refusing invalid ones, by name), check that the
    /// initial point gives finite derivatives and outputs, and leave Initialization Mode.
    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        let checked = self.outputs().map(|_| ()).and_then(|_| {
            let o = *self.cache.outputs.as_ref().expect("just computed");
            for v in M::info().variables {
                if let Access::Output { get, .. } = v.access {
                    finite_out(v, get(&o))?;
                }
            }
            Ok(())
        });
        if let Err(p) = checked {
            // The initial point itself is unusable: a smaller step cannot help.
            return Err(Problem::error(format!(
                "the parameters, initial state and inputs are not valid ({}); check the \
                 parameters set before initialization",
                p.message
            )));
        }
        self.mode = match self.interface {
            Interface::ModelExchange => ModelState::EVENT_MODE,
            Interface::CoSimulation => {
                self.cs.last_successful_time = self.time;
                ModelState::STEP_COMPLETE
            }
        };
        self.log_event(&format!(
            "left Initialization Mode, now in {}",
            self.mode.name()
        ));
        OK
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> FmiResult {
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = lookup::<M>(vr)?;
            let value = match v.access {
                Access::Input(i) => self.u[i],
                Access::State(i) => self.x[i],
                Access::Discrete(i) => self.disc[i],
                Access::Derivative(i) => self.derivatives()?[i],
                Access::Output { get, .. } => get(self.outputs()?),
                Access::Costly { get, .. } => get(self.costly()?),
                Access::Param { get, .. } => get(&self.params),
                Access::Calculated(f) => f(self.model()?),
                Access::Integer { .. } | Access::InputsHeld => {
                    return Err(Problem::error(format!(
                        "{} (value reference {vr}) is an Integer or Enumeration: use \
                         fmi2GetInteger",
                        v.name
                    )))
                }
            };
            *out = finite_out(v, value)?;
        }
        OK
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        // Check everything first, so that a refused call changes nothing.
        let hold = self.holds_invalid_inputs();
        let mut only_inputs = true;
        for (&vr, &value) in vrs.iter().zip(values.iter()) {
            let v = lookup::<M>(vr)?;
            only_inputs &= matches!(v.access, Access::Input(_));
            let allowed = match v.access {
                Access::Input(_) => ALLOWED_SET_INPUTS,
                Access::State(_) | Access::Param { .. } => ALLOWED_SET_PARAMETERS,
                Access::Integer { .. } => {
                    return Err(Problem::error(format!(
                        "{} (value reference {vr}) is an Integer or Enumeration: use \
                         fmi2SetInteger",
                        v.name
                    )))
                }
                _ => {
                    return Err(Problem::error(format!(
                        "{} (value reference {vr}) is calculated and cannot be set",
                        v.name
                    )))
                }
            };
            if !self.mode.is_in(allowed) {
                return Err(Problem::error(format!(
                    "{} cannot be set in state {} (only {})",
                    v.name,
                    self.mode.name(),
                    if allowed == ALLOWED_SET_INPUTS {
                        "before Terminate"
                    } else {
                        "before initialization ends"
                    }
                )));
            }
            // With invalid_inputs = hold, an input's value is judged when it is taken.
            if !(hold && matches!(v.access, Access::Input(_))) {
                if let Some(problem) = value_problem(v, value) {
                    return Err(Problem::error(problem));
                }
            }
        }
        if only_inputs {
            return self.set_inputs(vrs, values);
        }
        let mut params = self.params;
        self.x_new.copy_from_slice(&self.x);
        self.u_new.copy_from_slice(&self.u);
        for (&vr, &value) in vrs.iter().zip(values.iter()) {
            match M::info().variables[vr as usize].access {
                Access::Input(i) => self.u_new[i] = value,
                Access::State(i) => self.x_new[i] = value,
                Access::Param { set, .. } => set(&mut params, value),
                _ => unreachable!("filtered above"),
            }
        }
        let mut status = fmi2Status::fmi2OK;
        if !same_bits(&self.u_new, &self.u) {
            status = self.accept_inputs(vrs, values)?;
        } else {
            self.usable(vrs);
        }
        let u_changed = !same_bits(&self.u_new, &self.u);
        let x_changed = !same_bits(&self.x_new, &self.x);
        if u_changed {
            std::mem::swap(&mut self.u, &mut self.u_new);
        }
        if x_changed {
            std::mem::swap(&mut self.x, &mut self.x_new);
        }
        let params_changed = params != self.params;
        if params_changed {
            self.params = params;
            self.model = None;
        }
        if params_changed || x_changed || u_changed {
            self.invalidate();
        }
        Ok(status)
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> FmiResult {
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = lookup::<M>(vr)?;
            match v.access {
                Access::Integer { get, .. } => *out = get(&self.params),
                Access::InputsHeld => *out = i32::try_from(self.inputs_held).unwrap_or(i32::MAX),
                _ => {
                    return Err(Problem::error(format!(
                        "{} (value reference {vr}) is not an Integer or Enumeration",
                        v.name
                    )))
                }
            }
        }
        OK
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult {
        let mut params = self.params;
        for (&vr, &value) in vrs.iter().zip(values.iter()) {
            let v = lookup::<M>(vr)?;
            let Access::Integer { set, .. } = v.access else {
                let why = if v.is_integer() {
                    "is calculated by the FMU and cannot be set"
                } else {
                    "is not an Integer or Enumeration"
                };
                return Err(Problem::error(format!(
                    "{} (value reference {vr}) {why}",
                    v.name
                )));
            };
            if !self.mode.is_in(ALLOWED_SET_PARAMETERS) {
                return Err(Problem::error(format!(
                    "{} cannot be set in state {} (only before initialization ends)",
                    v.name,
                    self.mode.name()
                )));
            }
            set(&mut params, value)
                .map_err(|why| Problem::error(format!("{} = {value} is invalid: {why}", v.name)))?;
        }
        if params != self.params {
            self.params = params;
            self.model = None;
            self.invalidate();
        }
        OK
    }

    /// There are no Boolean or String variables: any value reference is an error.
    pub fn no_such_type(kind: &str, vrs: &[u32]) -> FmiResult {
        match vrs.first() {
            None => OK,
            Some(vr) => Err(Problem::error(format!(
                "this model has no {kind} variables (value reference {vr})"
            ))),
        }
    }

    pub fn set_time(&mut self, t: f64) -> FmiResult {
        if !t.is_finite() {
            return Err(Problem::error(format!("time = {t:?} is not finite")));
        }
        if let Some(stop) = self.stop_time {
            // Integrators evaluate past the stop time (fmpy's CVODE by up to a step): the
            // model is valid there, so say it once instead of refusing (FMI 2.0 would allow
            // fmi2Error, which stops those importers).
            if t > stop + 1e-9 * stop.abs().max(1.0) && !self.warned_past_stop {
                self.warned_past_stop = true;
                self.report(&format!(
                    "SetTime: time = {t:?} is past the stopTime = {stop:?} given at the start \
                     of the experiment; the model is evaluated there as well"
                ));
            }
        }
        if t.to_bits() != self.time.to_bits() {
            self.time = t;
            // Autonomous models keep their cached results; a model with time events or
            // time-dependent equations is re-evaluated.
            if M::info().nd > 0 || self.model.as_ref().is_some_and(M::depends_on_time) {
                self.invalidate();
            }
        }
        OK
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> FmiResult {
        check_len("the state vector", x.len(), M::info().nx)?;
        // One pass: are they finite, and are they the values already set (importers often
        // set the same values again: the cache is kept then)?
        let (mut finite, mut same) = (true, true);
        for (a, b) in x.iter().zip(&self.x) {
            finite &= a.is_finite();
            same &= a.to_bits() == b.to_bits();
        }
        if !finite {
            let i = x.iter().position(|v| !v.is_finite()).unwrap_or(0);
            let name = M::info().variables[M::info().state_vr(i) as usize].name;
            return Err(Problem::error(format!(
                "state {name} = {} is not a finite number",
                x[i]
            )));
        }
        if !same {
            self.x.copy_from_slice(x);
            self.invalidate();
        }
        OK
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> FmiResult {
        check_len("the derivative vector", dx.len(), M::info().nx)?;
        dx.copy_from_slice(self.derivatives()?);
        OK
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> FmiResult {
        check_len("the state vector", x.len(), M::info().nx)?;
        x.copy_from_slice(&self.x);
        OK
    }

    pub fn get_nominals(&mut self, nominal: &mut [f64]) -> FmiResult {
        check_len("the nominal vector", nominal.len(), M::info().nx)?;
        for v in M::info().variables {
            if let Access::State(i) = v.access {
                nominal[i] = v.nominal.unwrap_or(1.0);
            }
        }
        OK
    }

    /// After an accepted integrator step: (enter Event Mode, terminate the run). A sampled
    /// model asks for Event Mode when its sample time has come; a negative event indicator
    /// makes the model report (in the log) or end the run.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), Problem> {
        self.model()?;
        let model = self.model.as_ref().expect("built above");
        let enter = model
            .next_event_time(&self.disc)
            .is_some_and(|t| self.time >= t);
        let checked = self.check_indicators()?;
        Ok((enter, checked.stop))
    }

    /// Time events of a sampled model: run the discrete update when the time has come.
    pub fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> FmiResult {
        *info = fmi2EventInfo::default();
        let model = self.model()?.clone();
        if let Some(t_next) = model.next_event_time(&self.disc) {
            if self.time >= t_next {
                let before = self.disc.clone();
                let at = At {
                    t: self.time,
                    x: &self.x,
                    u: &self.u,
                    disc: &before,
                };
                if let Some(message) = model.event_update(&at, &mut self.disc)? {
                    self.report(&message);
                }
                self.invalidate();
            }
            if let Some(t) = model.next_event_time(&self.disc) {
                info.nextEventTimeDefined = fmi2True;
                info.nextEventTime = t;
            }
        }
        // A state event (or any event) where an indicator is negative: warn or stop.
        let checked = self.check_indicators()?;
        if checked.stop {
            info.terminateSimulation = fmi2True;
        }
        OK
    }

    /// Exact directional derivatives of derivatives, outputs and states with respect to
    /// states and inputs (dual numbers), at the current point.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> FmiResult {
        self.seed_x.fill(0.0);
        self.seed_u.fill(0.0);
        for (&vr, &dv) in knowns.iter().zip(dv_known.iter()) {
            let v = lookup::<M>(vr)?;
            match v.access {
                Access::State(i) => self.seed_x[i] += dv,
                Access::Input(i) => self.seed_u[i] += dv,
                _ => {
                    return Err(Problem::error(format!(
                        "known {} (value reference {vr}) must be a continuous state or an input",
                        v.name
                    )))
                }
            }
        }
        self.directional(unknowns, dv_unknown)
    }

    /// The directional derivative of `unknowns` along the seeds in `seed_x`, `seed_u`.
    pub(crate) fn directional(&mut self, unknowns: &[u32], dv_unknown: &mut [f64]) -> FmiResult {
        let mut needs_model = false;
        for &vr in unknowns {
            let v = lookup::<M>(vr)?;
            match v.access {
                // A discrete output is piecewise constant in time: its derivatives are 0.
                Access::State(_) | Access::Input(_) | Access::Discrete(_) => {}
                Access::Derivative(_) | Access::Output { .. } | Access::Costly { .. } => {
                    needs_model = true
                }
                _ => {
                    return Err(Problem::error(format!(
                        "the directional derivative of {} (value reference {vr}) is not \
                         available; supported unknowns: states, state derivatives, discrete \
                         outputs (0), {}",
                        v.name,
                        M::info().exact_output_names().join(", ")
                    )))
                }
            }
        }
        let point = if needs_model {
            // The real part must be valid (the same checks as fmi2GetDerivatives).
            self.derivatives()?;
            let model = self.model.as_ref().expect("built with the derivatives");
            Some(model.eval_dual(&self.at(), &self.seed_x, &self.seed_u))
        } else {
            None
        };
        for (&vr, out) in unknowns.iter().zip(dv_unknown.iter_mut()) {
            let v = &M::info().variables[vr as usize];
            let value = match (v.access, &point) {
                (Access::State(i), _) => self.seed_x[i],
                (Access::Input(i), _) => self.seed_u[i],
                (Access::Discrete(_), _) => 0.0,
                (Access::Derivative(i), Some(p)) => M::dual_derivative(p, i),
                (Access::Output { exact, .. }, Some(p)) => exact(p).eps,
                (Access::Costly { exact, .. }, Some(_)) => {
                    let model = self.model.as_ref().expect("built with the derivatives");
                    exact(model, &self.at(), &self.seed_x, &self.seed_u)
                }
                _ => unreachable!("checked above"),
            };
            *out = finite_out(v, value)?;
        }
        OK
    }

    pub fn capture(&self) -> FmuState<M> {
        FmuState {
            mode: self.mode,
            interface: self.interface,
            time: self.time,
            tolerance: self.tolerance,
            stop_time: self.stop_time,
            x: self.x.clone(),
            u: self.u.clone(),
            du: self.cs.du.clone(),
            disc: self.disc.clone(),
            params: self.params,
            model: self.model.clone(),
            cs: self.cs.snapshot(),
            book: Bookkeeping {
                warned: self.warned.clone(),
                warned_past_stop: self.warned_past_stop,
                holds: self.holds.clone(),
                inputs_held: self.inputs_held,
            },
        }
    }

    pub fn restore(&mut self, s: &FmuState<M>) -> FmiResult {
        if s.interface != self.interface {
            return Err(Problem::error(format!(
                "the FMU state was taken from a {:?} instance, this one is {:?}",
                s.interface, self.interface
            )));
        }
        self.mode = s.mode;
        self.time = s.time;
        self.tolerance = s.tolerance;
        self.stop_time = s.stop_time;
        self.x.copy_from_slice(&s.x);
        self.u.copy_from_slice(&s.u);
        self.cs.du.copy_from_slice(&s.du);
        self.disc.copy_from_slice(&s.disc);
        self.params = s.params;
        self.model = s.model.clone();
        self.warned.copy_from_slice(&s.book.warned);
        self.warned_past_stop = s.book.warned_past_stop;
        self.holds.copy_from_slice(&s.book.holds);
        self.inputs_held = s.book.inputs_held;
        self.invalidate();
        // After the invalidation: a restored solver may continue where it was.
        self.cs.restore(&s.cs);
        OK
    }

    /// Whether `s` is an FMU state of this instance that has not been freed.
    pub fn owns_state(&self, s: fmi2FMUstate) -> Result<usize, Problem> {
        self.fmu_states
            .iter()
            .position(|&p| p as fmi2FMUstate == s)
            .ok_or_else(|| Problem::error(format!("{s:p} is not an FMU state of this instance")))
    }
}
