//! What each FMI function does to an instance, in plain Rust (slices, no raw pointers).
use super::fmu_state::FmuState;
use super::instance::{FmiResult, Instance, Problem};
use super::state::*;
use super::types::*;
use crate::model::{DriveMode, Robot, NX};
use crate::variables::{
    by_vr, eval_dual, exact_output_names, input_mut, input_ref, Access, Variable, NU, VARIABLES,
};

const OK: FmiResult = Ok(fmi2Status::fmi2OK);

fn lookup(vr: u32) -> Result<&'static Variable, Problem> {
    by_vr(vr).ok_or_else(|| {
        Problem::error(format!(
            "unknown value reference {vr} (this model has 0..{})",
            VARIABLES.len() - 1
        ))
    })
}

/// Bitwise equality (so that 0.0 and -0.0, which the model may treat differently, differ).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

fn check_len(what: &str, n: usize) -> Result<(), Problem> {
    if n == NX {
        Ok(())
    } else {
        Err(Problem::error(format!(
            "{what} has length {n}, but the model has {NX} continuous states"
        )))
    }
}

impl Instance {
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        if !start.is_finite() {
            return Err(Problem::error(format!("startTime = {start} is not finite")));
        }
        if let Some(t) = stop {
            if t.is_nan() || t < start {
                return Err(Problem::error(format!(
                    "stopTime = {t} is before startTime = {start}"
                )));
            }
        }
        self.stop_time = stop;
        self.time = start;
        // The model has no internal solver: the tolerance is only recorded.
        match tolerance {
            Some(t) if !(t.is_finite() && t > 0.0) => {
                self.tolerance = None;
                self.log(
                    fmi2Status::fmi2Warning,
                    &format!("fmi2SetupExperiment: ignoring tolerance = {t} (must be > 0)"),
                );
                Ok(fmi2Status::fmi2Warning)
            }
            _ => {
                self.tolerance = tolerance;
                OK
            }
        }
    }

    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.mode = ModelState::INITIALIZATION_MODE;
        self.log_event("entered Initialization Mode");
        OK
    }

    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        if let Err(p) = self.derivatives() {
            // The initial point itself is unusable: a smaller step cannot help.
            return Err(Problem::error(format!(
                "the initial state and inputs are not valid: {}",
                p.message
            )));
        }
        self.mode = ModelState::EVENT_MODE;
        self.log_event("left Initialization Mode, now in Event Mode");
        OK
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> FmiResult {
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = lookup(vr)?;
            *out = match v.access {
                Access::Input(i) => *input_ref(&self.u, i),
                Access::State(i) => self.x[i],
                Access::Derivative(i) => self.derivatives()?[i],
                Access::Output { get, .. } => get(self.outputs()?),
                Access::Param { get, .. } => get(&self.params),
                Access::Calculated(f) => f(&self.robot),
                Access::DriveMode => {
                    return Err(Problem::error(format!(
                        "{} (value reference {vr}) is an Enumeration: use fmi2GetInteger",
                        v.name
                    )))
                }
            };
        }
        OK
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        let mut params = self.params;
        let mut x = self.x;
        let mut u = self.u;
        let mut params_changed = false;
        for (&vr, &value) in vrs.iter().zip(values.iter()) {
            let v = lookup(vr)?;
            let allowed = match v.access {
                Access::Input(_) => ALLOWED_SET_INPUTS,
                Access::State(_) | Access::Param { .. } => ALLOWED_SET_PARAMETERS,
                Access::DriveMode => {
                    return Err(Problem::error(format!(
                        "{} (value reference {vr}) is an Enumeration: use fmi2SetInteger",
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
            if !value.is_finite() {
                return Err(Problem::error(format!(
                    "{} = {value} is not a finite number",
                    v.name
                )));
            }
            match v.access {
                Access::Input(i) => *input_mut(&mut u, i) = value,
                Access::State(i) => x[i] = value,
                Access::Param { set, .. } => {
                    set(&mut params, value);
                    params_changed = true;
                }
                _ => unreachable!("filtered above"),
            }
        }
        if params_changed {
            self.robot = Robot::new(params)?;
            self.params = params;
        }
        let changed = params_changed
            || !same_bits(&x, &self.x)
            || (0..NU).any(|i| input_ref(&u, i).to_bits() != input_ref(&self.u, i).to_bits());
        self.x = x;
        self.u = u;
        if changed {
            self.invalidate();
        }
        OK
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> FmiResult {
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = lookup(vr)?;
            if !v.is_integer() {
                return Err(Problem::error(format!(
                    "{} (value reference {vr}) is not an Integer or Enumeration",
                    v.name
                )));
            }
            *out = self.params.drive_mode as i32;
        }
        OK
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> FmiResult {
        let mut params = self.params;
        for (&vr, &value) in vrs.iter().zip(values.iter()) {
            let v = lookup(vr)?;
            if !v.is_integer() {
                return Err(Problem::error(format!(
                    "{} (value reference {vr}) is not an Integer or Enumeration",
                    v.name
                )));
            }
            if !self.mode.is_in(ALLOWED_SET_PARAMETERS) {
                return Err(Problem::error(format!(
                    "{} cannot be set in state {} (only before initialization ends)",
                    v.name,
                    self.mode.name()
                )));
            }
            params.drive_mode = DriveMode::from_int(value).ok_or_else(|| {
                Problem::error(format!(
                    "{} = {value} is invalid (1 = torque, 2 = speed)",
                    v.name
                ))
            })?;
        }
        if params != self.params {
            self.robot = Robot::new(params)?;
            self.params = params;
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
            return Err(Problem::error(format!("time = {t} is not finite")));
        }
        // The model is autonomous: a new time does not change the cached results.
        self.time = t;
        OK
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> FmiResult {
        check_len("the state vector", x.len())?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            let name = VARIABLES[crate::variables::state_vr(i) as usize].name;
            return Err(Problem::error(format!(
                "state {name} = {} is not a finite number",
                x[i]
            )));
        }
        // Importers often set the same values again: keep the cache then.
        if !same_bits(x, &self.x) {
            self.x.copy_from_slice(x);
            self.invalidate();
        }
        OK
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> FmiResult {
        check_len("the derivative vector", dx.len())?;
        dx.copy_from_slice(self.derivatives()?);
        OK
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> FmiResult {
        check_len("the state vector", x.len())?;
        x.copy_from_slice(&self.x);
        OK
    }

    pub fn get_nominals(&mut self, nominal: &mut [f64]) -> FmiResult {
        check_len("the nominal vector", nominal.len())?;
        for v in VARIABLES {
            if let Access::State(i) = v.access {
                nominal[i] = v.nominal.unwrap_or(1.0);
            }
        }
        OK
    }

    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> FmiResult {
        let mut seed_x = [0.0; NX];
        let mut seed_u = [0.0; NU];
        for (&vr, &dv) in knowns.iter().zip(dv_known.iter()) {
            let v = lookup(vr)?;
            match v.access {
                Access::State(i) => seed_x[i] += dv,
                Access::Input(i) => seed_u[i] += dv,
                _ => {
                    return Err(Problem::error(format!(
                        "known {} (value reference {vr}) must be a continuous state or an input",
                        v.name
                    )))
                }
            }
        }
        let mut needs_model = false;
        for &vr in unknowns {
            let v = lookup(vr)?;
            match v.access {
                Access::State(_) => {}
                Access::Derivative(_) | Access::Output { .. } => needs_model = true,
                _ => {
                    return Err(Problem::error(format!(
                        "the directional derivative of {} (value reference {vr}) is not \
                         available; supported unknowns: states, state derivatives, {}",
                        v.name,
                        exact_output_names().join(", ")
                    )))
                }
            }
        }
        if !needs_model {
            for (&vr, out) in unknowns.iter().zip(dv_unknown.iter_mut()) {
                if let Access::State(i) = VARIABLES[vr as usize].access {
                    *out = seed_x[i];
                }
            }
            return OK;
        }
        // The real part must be valid (the same checks as fmi2GetDerivatives).
        self.derivatives()?;
        let point = eval_dual(&self.robot, &self.x, &self.u, &seed_x, &seed_u);
        for (&vr, out) in unknowns.iter().zip(dv_unknown.iter_mut()) {
            *out = match VARIABLES[vr as usize].access {
                Access::State(i) => seed_x[i],
                Access::Derivative(i) => point.dx[i].eps,
                Access::Output { exact, .. } => exact(&self.robot, &point).eps,
                _ => unreachable!("checked above"),
            };
        }
        OK
    }

    pub fn capture(&self) -> FmuState {
        FmuState {
            mode: self.mode,
            time: self.time,
            tolerance: self.tolerance,
            stop_time: self.stop_time,
            x: self.x,
            u: self.u,
            params: self.params,
            robot: self.robot,
        }
    }

    pub fn restore(&mut self, s: &FmuState) {
        self.mode = s.mode;
        self.time = s.time;
        self.tolerance = s.tolerance;
        self.stop_time = s.stop_time;
        self.x = s.x;
        self.u = s.u;
        self.params = s.params;
        self.robot = s.robot;
        self.invalidate();
    }

    /// Whether `s` is an FMU state of this instance that has not been freed.
    pub fn owns_state(&self, s: fmi2FMUstate) -> Result<usize, Problem> {
        self.fmu_states
            .iter()
            .position(|&p| p as fmi2FMUstate == s)
            .ok_or_else(|| Problem::error(format!("{s:p} is not an FMU state of this instance")))
    }
}
