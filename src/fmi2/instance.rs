//! One FMU instance: all of its state lives here (no globals). Logging goes through the
//! importer's printf-like callback with a "%s" format, so a `%` in a message is harmless.
use super::fmu_state::FmuState;
use super::state::ModelState;
use super::types::*;
use crate::model::{Derived, Inputs, ModelError, Outputs, Real, Robot, RobotParams, StateVec, NX};
use crate::variables::{Defaults, LOG_CATEGORIES};
use std::ffi::CString;

/// Log category of a message (index into [`LOG_CATEGORIES`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

impl Category {
    pub fn for_status(s: fmi2Status) -> Category {
        match s {
            fmi2Status::fmi2OK | fmi2Status::fmi2Pending => Category::Events,
            fmi2Status::fmi2Warning => Category::Warning,
            fmi2Status::fmi2Discard => Category::Discard,
            fmi2Status::fmi2Error => Category::Error,
            fmi2Status::fmi2Fatal => Category::Fatal,
        }
    }

    fn c_name(self) -> &'static std::ffi::CStr {
        match self {
            Category::Events => c"logEvents",
            Category::Warning => c"logStatusWarning",
            Category::Discard => c"logStatusDiscard",
            Category::Error => c"logStatusError",
            Category::Fatal => c"logStatusFatal",
        }
    }
}

/// A failed call: the status to return and the message to log.
#[derive(Debug)]
pub struct Problem {
    pub status: fmi2Status,
    pub message: String,
}

impl Problem {
    pub fn error(message: impl Into<String>) -> Problem {
        Problem {
            status: fmi2Status::fmi2Error,
            message: message.into(),
        }
    }

    pub fn discard(message: impl Into<String>) -> Problem {
        Problem {
            status: fmi2Status::fmi2Discard,
            message: message.into(),
        }
    }
}

/// Map a model error to the FMI status: domain problems ask the solver for a smaller step.
impl From<ModelError> for Problem {
    fn from(e: ModelError) -> Problem {
        match e {
            ModelError::OutOfDomain { .. } | ModelError::ServoSingular { .. } => {
                Problem::discard(e.to_string())
            }
            ModelError::InvalidParameter { .. } | ModelError::NonFinite { .. } => {
                Problem::error(e.to_string())
            }
        }
    }
}

pub type FmiResult = Result<fmi2Status, Problem>;

/// The importer's logger.
#[derive(Clone, Copy)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    /// Enabled categories, bit i = LOG_CATEGORIES[i].
    enabled: u32,
}

/// Status categories are always reported; events only with debug logging on.
const ALWAYS: u32 = (1 << Category::Warning as u32)
    | (1 << Category::Discard as u32)
    | (1 << Category::Error as u32)
    | (1 << Category::Fatal as u32);
const ALL: u32 = (1 << LOG_CATEGORIES.len()) - 1;

impl Logger {
    pub fn new(functions: Option<&fmi2CallbackFunctions>, logging_on: bool) -> Logger {
        Logger {
            callback: functions.and_then(|f| f.logger),
            environment: functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment),
            enabled: if logging_on { ALL } else { ALWAYS },
        }
    }

    /// Send `message` to the callback through a "%s" format (never as the format itself).
    pub fn log(&self, name: &CString, status: fmi2Status, category: Category, message: &str) {
        if self.enabled & (1 << category as u32) == 0 {
            return;
        }
        let Some(cb) = self.callback else { return };
        // Interior NULs would cut the message short; replace them.
        let text = CString::new(message.replace('\0', "\\0")).unwrap_or_default();
        // SAFETY: the callback was given to us by the importer for exactly this use; all
        // strings are valid NUL-terminated C strings that outlive the call.
        unsafe {
            cb(
                self.environment,
                name.as_ptr(),
                status,
                category.c_name().as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            )
        };
    }

    /// Enable or disable categories; an empty list means all of them. Returns the unknown
    /// category name, if any.
    pub fn set_categories(&mut self, on: bool, names: &[&str]) -> Result<(), String> {
        let mut bits = 0;
        if names.is_empty() {
            bits = ALL;
        }
        for n in names {
            match LOG_CATEGORIES.iter().position(|(c, _)| c == n) {
                Some(i) => bits |= 1 << i,
                None => return Err((*n).to_owned()),
            }
        }
        if on {
            self.enabled |= bits;
        } else {
            self.enabled = (self.enabled & !bits) | ALWAYS;
        }
        Ok(())
    }
}

/// Cached results of the model at the current (state, inputs, parameters).
#[derive(Default)]
pub struct Cache {
    pub dx: Option<StateVec<Real>>,
    /// What the model returned with `dx` (applied torques, spin rates, roll geometry).
    pub derived: Option<Derived<Real>>,
    pub outputs: Option<Outputs>,
    /// Number of derivative and output evaluations (for tests of the caching).
    pub evaluations: u64,
    pub output_evaluations: u64,
}

pub struct Instance {
    pub name: CString,
    pub logger: Logger,
    pub mode: ModelState,
    pub params: RobotParams,
    pub robot: Robot,
    pub time: Real,
    pub x: StateVec<Real>,
    pub u: Inputs<Real>,
    /// Start values (computed once at instantiation from the default parameters).
    pub x_start: StateVec<Real>,
    pub default_params: RobotParams,
    pub default_robot: Robot,
    pub u_start: Inputs<Real>,
    pub tolerance: Option<Real>,
    pub stop_time: Option<Real>,
    pub resource_path: Option<std::path::PathBuf>,
    pub cache: Cache,
    /// FMU states handed out and not yet freed (freed with the instance).
    pub fmu_states: Vec<*mut FmuState>,
}

impl Instance {
    pub fn new(
        name: CString,
        logger: Logger,
        resource_path: Option<std::path::PathBuf>,
    ) -> Result<Instance, ModelError> {
        let d = Defaults::new()?;
        Ok(Instance {
            name,
            logger,
            mode: ModelState::INSTANTIATED,
            params: d.params,
            robot: d.robot,
            time: 0.0,
            x: d.x,
            u: d.u,
            x_start: d.x,
            default_params: d.params,
            default_robot: d.robot,
            u_start: d.u,
            tolerance: None,
            stop_time: None,
            resource_path,
            cache: Cache::default(),
            fmu_states: Vec::new(),
        })
    }

    pub fn log(&self, status: fmi2Status, message: &str) {
        self.logger
            .log(&self.name, status, Category::for_status(status), message);
    }

    pub fn log_event(&self, message: &str) {
        self.logger
            .log(&self.name, fmi2Status::fmi2OK, Category::Events, message);
    }

    /// Back to the state right after instantiation (FMU states stay valid).
    pub fn reset(&mut self) {
        self.mode = ModelState::INSTANTIATED;
        self.params = self.default_params;
        self.robot = self.default_robot;
        self.time = 0.0;
        self.x = self.x_start;
        self.u = self.u_start;
        self.tolerance = None;
        self.stop_time = None;
        self.invalidate();
    }

    /// Forget cached results (after any change of state, inputs or parameters).
    #[inline]
    pub fn invalidate(&mut self) {
        self.cache.dx = None;
        self.cache.outputs = None;
    }

    /// The derivatives at the current point, computed at most once per change.
    #[inline]
    pub fn derivatives(&mut self) -> Result<&StateVec<Real>, Problem> {
        if self.cache.dx.is_none() {
            let mut dx = [0.0; NX];
            self.cache.evaluations += 1;
            let derived = self.robot.derivatives(&self.x, &self.u, &mut dx)?;
            if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
                return Err(Problem::discard(format!(
                    "the derivative of state {} is not finite ({}) at this state",
                    i, dx[i]
                )));
            }
            self.cache.dx = Some(dx);
            self.cache.derived = Some(derived);
        }
        Ok(self.cache.dx.as_ref().expect("just computed"))
    }

    /// The outputs at the current point, computed at most once per change.
    pub fn outputs(&mut self) -> Result<&Outputs, Problem> {
        if self.cache.outputs.is_none() {
            self.cache.output_evaluations += 1;
            self.derivatives()?;
            let d = self.cache.derived.expect("set with the derivatives");
            let o = self.robot.outputs_with(&self.x, &self.u, &d);
            self.cache.outputs = Some(o);
        }
        Ok(self.cache.outputs.as_ref().expect("just computed"))
    }
}
