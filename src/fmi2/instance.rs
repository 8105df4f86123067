//! One FMU instance of a model `M`: all of its state lives here (no globals). Logging goes
//! through the importer's printf-like callback with a "%s" format, so a `%` in a message is
//! harmless.
use super::cosim::CoSim;
use super::fmu_state::FmuState;
use super::state::ModelState;
use super::types::*;
use crate::fmu::{At, Defaults, FmuModel, Reaction};
use crate::model::ModelError;
use std::ffi::CString;

/// Log categories declared in every model description and understood by
/// `fmi2SetDebugLogging`.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Mode changes and other events of the FMU"),
    ("logStatusWarning", "Messages returned with fmi2Warning"),
    (
        "logStatusDiscard",
        "Messages returned with fmi2Discard (state outside the model's domain)",
    ),
    (
        "logStatusError",
        "Messages returned with fmi2Error (wrong use, invalid values)",
    ),
    (
        "logStatusFatal",
        "Messages returned with fmi2Fatal (internal failure)",
    ),
];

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
            ModelError::InvalidParameter { .. }
            | ModelError::NonFinite { .. }
            | ModelError::InvalidInput { .. } => Problem::error(e.to_string()),
        }
    }
}

pub type FmiResult = Result<fmi2Status, Problem>;

/// The FMI 3.0 logger (`fmi3LogMessageCallback`: environment, status, category, message;
/// not printf-like). The status is passed as its number, the same for fmi2 and fmi3.
pub type Fmi3LogMessage = Option<
    unsafe extern "C" fn(*mut libc::c_void, libc::c_int, *const libc::c_char, *const libc::c_char),
>;

/// Where messages go: the FMI 2.0 or the FMI 3.0 callback.
#[derive(Clone, Copy)]
enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(Fmi3LogMessage),
}

/// The importer's logger.
#[derive(Clone, Copy)]
pub struct Logger {
    callback: Sink,
    environment: fmi2ComponentEnvironment,
    /// Enabled categories, bit i = LOG_CATEGORIES[i].
    enabled: u32,
    /// Categories that stay enabled whatever the importer asks.
    always: u32,
}

/// Status categories are always reported; events only with debug logging on.
const ALWAYS: u32 = (1 << Category::Warning as u32)
    | (1 << Category::Discard as u32)
    | (1 << Category::Error as u32)
    | (1 << Category::Fatal as u32);
const ALL: u32 = (1 << LOG_CATEGORIES.len()) - 1;
/// FMI 3.0: with logging off, only errors are reported (fmi3Instantiate*, `loggingOn`).
const ALWAYS_FMI3: u32 = (1 << Category::Error as u32) | (1 << Category::Fatal as u32);

impl Logger {
    pub fn new(functions: Option<&fmi2CallbackFunctions>, logging_on: bool) -> Logger {
        Logger {
            callback: Sink::Fmi2(functions.and_then(|f| f.logger)),
            environment: functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment),
            enabled: if logging_on { ALL } else { ALWAYS },
            always: ALWAYS,
        }
    }

    /// A logger for an FMI 3.0 instance (the callback and environment of fmi3Instantiate*).
    pub fn fmi3(
        callback: Fmi3LogMessage,
        environment: *mut libc::c_void,
        logging_on: bool,
    ) -> Logger {
        Logger {
            callback: Sink::Fmi3(callback),
            environment,
            enabled: if logging_on { ALL } else { ALWAYS_FMI3 },
            always: ALWAYS_FMI3,
        }
    }

    /// Send `message` to the callback through a "%s" format (never as the format itself).
    pub fn log(&self, name: &CString, status: fmi2Status, category: Category, message: &str) {
        if self.enabled & (1 << category as u32) == 0 {
            return;
        }
        // Interior NULs would cut the message short; replace them.
        let text = || CString::new(message.replace('\0', "\\0")).unwrap_or_default();
        match self.callback {
            Sink::Fmi2(Some(cb)) => {
                let text = text();
                // SAFETY: the callback was given to us by the importer for exactly this use;
                // all strings are valid NUL-terminated C strings that outlive the call.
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
            Sink::Fmi3(Some(cb)) => {
                // FMI 3.0 passes no instance name: it leads the message.
                let text = CString::new(
                    format!("{}: {message}", name.to_string_lossy()).replace('\0', "\\0"),
                )
                .unwrap_or_default();
                // SAFETY: as above; the status is passed as the fmi3Status number.
                unsafe {
                    cb(
                        self.environment,
                        status as libc::c_int,
                        category.c_name().as_ptr(),
                        text.as_ptr(),
                    )
                };
            }
            Sink::Fmi2(None) | Sink::Fmi3(None) => {}
        }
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
            self.enabled = (self.enabled & !bits) | self.always;
        }
        Ok(())
    }
}

/// Which interface an instance was created for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

/// Cached results of the model at the current (time, state, inputs, parameters).
pub struct Cache<M: FmuModel> {
    pub dx: Vec<f64>,
    pub dx_valid: bool,
    /// What the model returned with `dx`.
    pub derived: Option<M::Derived>,
    pub outputs: Option<M::Outputs>,
    /// The costly outputs, computed only when one is requested.
    pub costly: Option<M::Costly>,
    /// Number of derivative and output evaluations (for tests of the caching).
    pub evaluations: u64,
    pub output_evaluations: u64,
}

/// What [`Instance::check_indicators`] found: the model ends the run here, something was
/// reported in the log.
#[derive(Default, Clone, Copy)]
pub struct Checked {
    pub stop: bool,
}

/// The values an instance returns to at fmi2Reset.
pub struct Start<M: FmuModel> {
    pub params: M::Params,
    pub model: M,
    pub x: Vec<f64>,
    pub u: Vec<f64>,
    pub disc: Vec<f64>,
}

pub struct Instance<M: FmuModel> {
    pub name: CString,
    pub logger: Logger,
    pub mode: ModelState,
    pub interface: Interface,
    pub params: M::Params,
    /// The model for `params`; `None` after a parameter changed until it is rebuilt (at the
    /// end of initialization or when a value needs it).
    pub model: Option<M>,
    pub time: f64,
    pub x: Vec<f64>,
    pub u: Vec<f64>,
    pub disc: Vec<f64>,
    pub start: Start<M>,
    pub tolerance: Option<f64>,
    pub stop_time: Option<f64>,
    /// fmi2SetTime past the stop time was reported once.
    pub warned_past_stop: bool,
    pub resource_path: Option<std::path::PathBuf>,
    pub cache: Cache<M>,
    /// The Co-Simulation solver (also present in Model Exchange, unused there).
    pub cs: CoSim,
    /// Seeds of the directional derivatives (allocated once, at instantiation).
    pub seed_x: Vec<f64>,
    pub seed_u: Vec<f64>,
    /// Candidate states and inputs of fmi2SetReal, checked before they replace `x`, `u`.
    pub x_new: Vec<f64>,
    pub u_new: Vec<f64>,
    /// FMU states handed out and not yet freed (freed with the instance).
    pub fmu_states: Vec<*mut FmuState<M>>,
    /// Event indicators at the last check (scratch, allocated once).
    pub z: Vec<f64>,
    /// Which indicators were already reported with a warning in this run.
    pub warned: Vec<bool>,
    /// FMI 3.0 Co-Simulation: the importer accepts early returns from fmi3DoStep.
    pub early_return_allowed: bool,
    /// Per input: how many of its last values in a row were held (`invalid_inputs = hold`).
    pub holds: Vec<u32>,
    /// Input values held so far (the output `inputs_held`).
    pub inputs_held: u64,
}

impl<M: FmuModel> Instance<M> {
    pub fn new(
        name: CString,
        logger: Logger,
        interface: Interface,
        resource_path: Option<std::path::PathBuf>,
    ) -> Result<Self, ModelError> {
        let d = Defaults::<M>::new()?;
        let info = M::info();
        Ok(Instance {
            name,
            logger,
            mode: ModelState::INSTANTIATED,
            interface,
            params: d.params,
            model: Some(d.model.clone()),
            time: 0.0,
            x: d.x.clone(),
            u: d.u.clone(),
            disc: d.disc.clone(),
            start: Start {
                params: d.params,
                model: d.model,
                x: d.x,
                u: d.u,
                disc: d.disc,
            },
            tolerance: None,
            stop_time: None,
            warned_past_stop: false,
            resource_path,
            cache: Cache {
                dx: vec![0.0; info.nx],
                dx_valid: false,
                derived: None,
                outputs: None,
                costly: None,
                evaluations: 0,
                output_evaluations: 0,
            },
            cs: CoSim::new(info.nx, info.nu, info.event_indicators.len()),
            seed_x: vec![0.0; info.nx],
            seed_u: vec![0.0; info.nu],
            x_new: vec![0.0; info.nx],
            u_new: vec![0.0; info.nu],
            fmu_states: Vec::new(),
            z: vec![0.0; info.event_indicators.len()],
            warned: vec![false; info.event_indicators.len()],
            early_return_allowed: false,
            holds: vec![0; info.nu],
            inputs_held: 0,
        })
    }

    pub fn log(&self, status: fmi2Status, message: &str) {
        self.logger
            .log(&self.name, status, Category::for_status(status), message);
    }

    /// Something the user should hear about on a normal run (a lift-off under `lift_off =
    /// warn`, a held input, a tolerance replaced): logged with the logger's status
    /// fmi2Warning in the category `logStatusWarning`, while the call itself returns fmi2OK.
    /// fmusim and OMSimulator end a run on any status other than OK, so a report never
    /// travels as a status.
    pub fn report(&self, message: &str) {
        self.logger.log(
            &self.name,
            fmi2Status::fmi2Warning,
            Category::Warning,
            message,
        );
    }

    pub fn log_event(&self, message: &str) {
        self.logger
            .log(&self.name, fmi2Status::fmi2OK, Category::Events, message);
    }

    /// Back to the state right after instantiation (FMU states stay valid).
    pub fn reset(&mut self) {
        self.mode = ModelState::INSTANTIATED;
        self.params = self.start.params;
        self.model = Some(self.start.model.clone());
        self.time = 0.0;
        self.x.copy_from_slice(&self.start.x);
        self.u.copy_from_slice(&self.start.u);
        self.disc.copy_from_slice(&self.start.disc);
        self.tolerance = None;
        self.stop_time = None;
        self.warned_past_stop = false;
        self.warned.fill(false);
        self.holds.fill(0);
        self.inputs_held = 0;
        self.cs.reset();
        self.invalidate();
    }

    /// Forget cached results (after any change of state, inputs or parameters).
    #[inline]
    pub fn invalidate(&mut self) {
        self.cache.dx_valid = false;
        self.cache.outputs = None;
        self.cache.costly = None;
        self.cs.fsal_valid = false;
    }

    /// The model for the current parameters, built (and validated) if a parameter changed.
    pub fn model(&mut self) -> Result<&M, Problem> {
        if self.model.is_none() {
            self.model = Some(M::build(&self.params)?);
        }
        Ok(self.model.as_ref().expect("just built"))
    }

    /// The derivatives at the current point, computed at most once per change.
    #[inline]
    pub fn derivatives(&mut self) -> Result<&[f64], Problem> {
        if !self.cache.dx_valid {
            self.model()?;
            let model = self.model.as_ref().expect("built above");
            self.cache.evaluations += 1;
            let at = At {
                t: self.time,
                x: &self.x,
                u: &self.u,
                disc: &self.disc,
            };
            let derived = model.derivatives(&at, &mut self.cache.dx)?;
            // One branch-free pass; the index only on the way out.
            if !self.cache.dx.iter().fold(true, |ok, v| ok & v.is_finite()) {
                let i = self
                    .cache
                    .dx
                    .iter()
                    .position(|v| !v.is_finite())
                    .unwrap_or(0);
                let vr = M::info().derivative_vr(i);
                return Err(Problem::discard(format!(
                    "{} is not finite ({}) at this state",
                    M::info().variables[vr as usize].name,
                    self.cache.dx[i]
                )));
            }
            self.cache.derived = Some(derived);
            self.cache.dx_valid = true;
        }
        Ok(&self.cache.dx)
    }

    /// The current point (time, states, inputs, discrete states).
    pub(crate) fn at(&self) -> At<'_> {
        At {
            t: self.time,
            x: &self.x,
            u: &self.u,
            disc: &self.disc,
        }
    }

    /// The outputs at the current point, computed at most once per change.
    pub fn outputs(&mut self) -> Result<&M::Outputs, Problem> {
        if self.cache.outputs.is_none() {
            self.cache.output_evaluations += 1;
            self.derivatives()?;
            let d = self.cache.derived.expect("set with the derivatives");
            let o = self.model.as_ref().expect("built").outputs(&self.at(), &d);
            self.cache.outputs = Some(o);
        }
        Ok(self.cache.outputs.as_ref().expect("just computed"))
    }

    /// The event indicators at the current point (the costly outputs computed at most once).
    /// An indicator whose warning was given is retired: constant 1 for the rest of the run
    /// (it changed at the event where it warned), so a run is not stopped at every later
    /// crossing for nothing.
    pub fn event_indicators(&mut self, z: &mut [f64]) -> Result<(), Problem> {
        if self.warned.iter().all(|w| *w) {
            z.fill(1.0);
            return Ok(());
        }
        self.derivatives()?;
        let d = self.cache.derived.expect("set with the derivatives");
        let model = self.model.as_ref().expect("built");
        let at = At {
            t: self.time,
            x: &self.x,
            u: &self.u,
            disc: &self.disc,
        };
        let mut cached = self.cache.costly;
        let mut costly = || match cached {
            Some(c) => Ok(c),
            None => {
                let c = model.costly_outputs(&at, &d)?;
                cached = Some(c);
                Ok(c)
            }
        };
        model.event_indicators(&at, &mut costly, z)?;
        self.cache.costly = cached;
        for (zi, _) in z.iter_mut().zip(&self.warned).filter(|(_, w)| **w) {
            *zi = 1.0;
        }
        if let Some(i) = z.iter().position(|v| !v.is_finite()) {
            return Err(Problem::discard(format!(
                "event indicator {} is not finite ({}) at this state",
                M::info().event_indicators[i].0,
                z[i]
            )));
        }
        Ok(())
    }

    /// After an accepted point: the model's reaction to negative event indicators. A warning
    /// is logged once per run and indicator, a stop is logged and returned for the caller to
    /// end the run.
    pub fn check_indicators(&mut self) -> Result<Checked, Problem> {
        let mut checked = Checked::default();
        if self.z.is_empty() {
            return Ok(checked);
        }
        let mut z = std::mem::take(&mut self.z);
        let r = self.event_indicators(&mut z);
        self.z = z;
        r?;
        let model = self.model.as_ref().expect("built");
        let mut stop = None;
        let mut warnings = Vec::new();
        for (i, &zi) in self.z.iter().enumerate() {
            if zi >= 0.0 {
                continue;
            }
            match model.on_negative_indicator(i, self.time, zi) {
                Reaction::None => {}
                Reaction::Warn(m) => {
                    if !self.warned[i] {
                        self.warned[i] = true;
                        warnings.push(m);
                    }
                }
                Reaction::Stop(m) => {
                    stop.get_or_insert(m);
                }
            }
        }
        for m in warnings.iter().chain(&stop) {
            self.report(m);
        }
        checked.stop = stop.is_some();
        Ok(checked)
    }

    /// The costly outputs at the current point, computed at most once per change and only
    /// when one of them is requested.
    pub fn costly(&mut self) -> Result<&M::Costly, Problem> {
        if self.cache.costly.is_none() {
            self.derivatives()?;
            let d = self.cache.derived.expect("set with the derivatives");
            let c = self
                .model
                .as_ref()
                .expect("built")
                .costly_outputs(&self.at(), &d)
                .map_err(Problem::from)?;
            self.cache.costly = Some(c);
        }
        Ok(self.cache.costly.as_ref().expect("just computed"))
    }
}
