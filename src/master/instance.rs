//! One FMU instance behind safe calls: every status above fmi2Warning (in strict mode: every
//! status other than fmi2OK) becomes a [`CallError`] naming the call; the instance is freed
//! on drop.
//!
//! The logger. FMI 2.0's logger is a C variadic function, which stable Rust cannot define.
//! The master passes a six-argument function instead: on x86_64 System V and AAPCS64 Linux
//! the first six integer and pointer arguments of a variadic call travel in the same
//! registers as for a plain call, and on Windows x64 the first four in the same registers
//! and the rest in the same stack slots, so it receives the format and its first argument. FMUs of
//! this project always log with the format `"%s"` and the finished text as that argument;
//! any other format is printed as it stands and its arguments are never read. On other
//! targets only the format is printed.
use std::ffi::{c_char, c_int, c_void, CStr, CString};

use super::api::{status_name, Api, Component, Status, DISCARD, OK, WARNING};
use super::description::{ModelDescription, VarType};
use crate::fmi2::types::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2EventInfo};

/// A call that returned worse than fmi2Warning, or anything but fmi2OK in strict mode (or a
/// function the binary lacks).
#[derive(Debug, Clone, PartialEq)]
pub struct CallError {
    pub call: &'static str,
    pub status: Status,
    pub instance: String,
    /// The last message the FMU logged with fmi2Warning or worse, if any.
    pub message: Option<String>,
}

impl CallError {
    pub fn is_discard(&self) -> bool {
        self.status == DISCARD
    }
}

impl std::fmt::Display for CallError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.status < 0 {
            write!(
                f,
                "{}: the FMU does not export {}",
                self.instance, self.call
            )
        } else {
            write!(
                f,
                "{}: {} returned {}",
                self.instance,
                self.call,
                status_name(self.status)
            )?;
            if let Some(m) = &self.message {
                write!(f, " ({m})")?;
            }
            Ok(())
        }
    }
}

/// Which interface an instance uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

/// # Safety
/// `p` must be NULL or a NUL-terminated string.
unsafe fn text<'a>(p: *const c_char) -> std::borrow::Cow<'a, str> {
    if p.is_null() {
        "".into()
    } else {
        CStr::from_ptr(p).to_string_lossy()
    }
}

/// What an instance's logger keeps: whether to print messages below fmi2Warning, and the
/// messages of fmi2Warning and worse (the first [`KEPT_MESSAGES`]).
pub struct Log {
    verbose: bool,
    messages: std::cell::RefCell<Vec<(Status, String)>>,
    /// Messages of fmi2Warning and worse so far, and the latest of them.
    count: std::cell::Cell<usize>,
    /// Messages logged with the status fmi2Warning (reports of a normal run).
    warned: std::cell::Cell<usize>,
    last: std::cell::RefCell<String>,
}

/// Messages kept per instance (a run that warns at every step keeps the first ones).
pub const KEPT_MESSAGES: usize = 100;

unsafe extern "C" fn logger(
    env: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
    arg1: *const c_char,
) {
    // The environment is the instance's log (see `callbacks`).
    let Some(log) = (env as *const Log).as_ref() else {
        return;
    };
    if status < WARNING && !log.verbose {
        return;
    }
    const SAME_REGISTERS: bool = cfg!(any(
        all(
            target_os = "linux",
            any(target_arch = "x86_64", target_arch = "aarch64")
        ),
        all(windows, target_arch = "x86_64")
    ));
    let fmt = text(message);
    let msg = if fmt == "%s" && SAME_REGISTERS {
        text(arg1)
    } else {
        fmt.replace("%%", "%").into()
    };
    eprintln!(
        "[{}] {} ({}): {}",
        status_name(status),
        text(instance),
        text(category),
        msg
    );
    if status == WARNING {
        log.warned.set(log.warned.get() + 1);
    }
    if status >= WARNING {
        log.count.set(log.count.get() + 1);
        if let Ok(mut last) = log.last.try_borrow_mut() {
            last.clear();
            last.push_str(&msg);
        }
        if let Ok(mut m) = log.messages.try_borrow_mut() {
            if m.len() < KEPT_MESSAGES {
                m.push((status, msg.into_owned()));
            }
        }
    }
}

unsafe extern "C" fn allocate_memory(n: usize, size: usize) -> *mut c_void {
    libc::calloc(n, size)
}

unsafe extern "C" fn free_memory(p: *mut c_void) {
    libc::free(p)
}

type Logger6 = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    Status,
    *const c_char,
    *const c_char,
    *const c_char,
);

/// The callbacks of one instance, logging into `log` (which must outlive the instance).
fn callbacks(log: &Log) -> Box<fmi2CallbackFunctions> {
    // SAFETY: see the module documentation: the FMU calls it as a variadic function and the
    // arguments it reads arrive in the same registers.
    let logger: fmi2CallbackLogger = Some(unsafe {
        std::mem::transmute::<Logger6, unsafe extern "C" fn(_, _, _, _, _, ...)>(logger)
    });
    Box::new(fmi2CallbackFunctions {
        logger,
        allocateMemory: Some(allocate_memory),
        freeMemory: Some(free_memory),
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    })
}

pub struct Instance<'a> {
    api: &'a Api,
    pub md: &'a ModelDescription,
    c: Component,
    pub name: String,
    pub interface: Interface,
    /// Any status other than fmi2OK is an error.
    strict: bool,
    _callbacks: Box<fmi2CallbackFunctions>,
    log: Box<Log>,
}

macro_rules! call {
    ($self:ident, $f:ident, $name:literal $(, $arg:expr)*) => {{
        let f = $self.api.$f.ok_or_else(|| $self.error($name, -1, usize::MAX))?;
        let logged = $self.log.count.get();
        // SAFETY: the instance is live; the arguments follow the standard's contract
        // (pointers valid for the lengths passed).
        let st = unsafe { f($self.c $(, $arg)*) };
        if !(0..=WARNING).contains(&st) || ($self.strict && st != OK) {
            Err($self.error($name, st, logged))
        } else {
            Ok(())
        }
    }};
}

impl<'a> Instance<'a> {
    /// fmi2Instantiate. `resources` is the file URI of the unpacked `resources/` folder.
    /// The FMU logs (loggingOn); warnings and errors are printed, other messages only when
    /// `verbose`; `strict` makes every status other than fmi2OK an error.
    pub fn new(
        api: &'a Api,
        md: &'a ModelDescription,
        name: &str,
        interface: Interface,
        resources: Option<&CStr>,
        verbose: bool,
        strict: bool,
    ) -> Result<Instance<'a>, String> {
        match interface {
            Interface::ModelExchange if md.model_exchange.is_none() => {
                return Err(format!("{} has no Model Exchange interface", md.model_name))
            }
            Interface::CoSimulation if md.co_simulation.is_none() => {
                return Err(format!("{} has no Co-Simulation interface", md.model_name))
            }
            _ => {}
        }
        let instantiate = api
            .instantiate
            .ok_or("the FMU binary does not export fmi2Instantiate")?;
        let name_c = CString::new(name).map_err(|_| "an instance name has no NUL byte")?;
        let guid = CString::new(md.guid.as_str()).map_err(|_| "the GUID holds a NUL byte")?;
        let log = Box::new(Log {
            verbose,
            messages: Default::default(),
            count: Default::default(),
            warned: Default::default(),
            last: Default::default(),
        });
        let cb = callbacks(&log);
        // SAFETY: every pointer is valid for the call; the callbacks live as long as the
        // instance (FMI 2.0 lets the FMU keep the pointer).
        let c = unsafe {
            instantiate(
                name_c.as_ptr(),
                (interface == Interface::CoSimulation) as c_int,
                guid.as_ptr(),
                resources.map_or(std::ptr::null(), |r| r.as_ptr()),
                &*cb,
                0,
                1,
            )
        };
        if c.is_null() {
            // What the FMU logged on the way is the reason: hand it on with the error.
            let last = log.last.borrow();
            let why = if last.is_empty() {
                " (it logged no reason)".to_string()
            } else {
                format!(": {last}")
            };
            return Err(format!(
                "fmi2Instantiate of {} returned NULL{why}",
                md.model_name
            ));
        }
        Ok(Instance {
            api,
            md,
            c,
            name: name.into(),
            interface,
            strict,
            _callbacks: cb,
            log,
        })
    }

    /// How many messages the FMU logged with the status fmi2Warning so far (its reports:
    /// a lift-off, a held input, a controller fault).
    pub fn warnings(&self) -> usize {
        self.log.warned.get()
    }

    /// The error of `call`, with the FMU's latest message if it logged one during the call
    /// (after `logged` messages).
    fn error(&self, call: &'static str, status: Status, logged: usize) -> CallError {
        CallError {
            call,
            status,
            instance: self.name.clone(),
            message: (self.log.count.get() > logged).then(|| self.log.last.borrow().clone()),
        }
    }

    /// The messages the FMU logged with fmi2Warning or worse so far (the first
    /// [`KEPT_MESSAGES`]).
    pub fn messages(&self) -> Vec<(Status, String)> {
        self.log.messages.borrow().clone()
    }

    pub fn setup_experiment(
        &self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), CallError> {
        call!(
            self,
            setup_experiment,
            "fmi2SetupExperiment",
            tolerance.is_some() as c_int,
            tolerance.unwrap_or(0.0),
            start,
            stop.is_some() as c_int,
            stop.unwrap_or(0.0)
        )
    }

    pub fn enter_initialization_mode(&self) -> Result<(), CallError> {
        call!(
            self,
            enter_initialization_mode,
            "fmi2EnterInitializationMode"
        )
    }

    pub fn exit_initialization_mode(&self) -> Result<(), CallError> {
        call!(self, exit_initialization_mode, "fmi2ExitInitializationMode")
    }

    pub fn terminate(&self) -> Result<(), CallError> {
        call!(self, terminate, "fmi2Terminate")
    }

    pub fn get_real(&self, vrs: &[u32], out: &mut [f64]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), out.len());
        call!(
            self,
            get_real,
            "fmi2GetReal",
            vrs.as_ptr(),
            vrs.len(),
            out.as_mut_ptr()
        )
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), values.len());
        call!(
            self,
            set_real,
            "fmi2SetReal",
            vrs.as_ptr(),
            vrs.len(),
            values.as_ptr()
        )
    }

    pub fn get_integer(&self, vrs: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), out.len());
        call!(
            self,
            get_integer,
            "fmi2GetInteger",
            vrs.as_ptr(),
            vrs.len(),
            out.as_mut_ptr()
        )
    }

    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), values.len());
        call!(
            self,
            set_integer,
            "fmi2SetInteger",
            vrs.as_ptr(),
            vrs.len(),
            values.as_ptr()
        )
    }

    pub fn get_boolean(&self, vrs: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), out.len());
        call!(
            self,
            get_boolean,
            "fmi2GetBoolean",
            vrs.as_ptr(),
            vrs.len(),
            out.as_mut_ptr()
        )
    }

    pub fn set_boolean(&self, vrs: &[u32], values: &[i32]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), values.len());
        call!(
            self,
            set_boolean,
            "fmi2SetBoolean",
            vrs.as_ptr(),
            vrs.len(),
            values.as_ptr()
        )
    }

    /// Set a variable by name from a number: Real as is, Integer and Enumeration when the
    /// number is a whole number in range, Boolean from 0 or 1.
    pub fn set_number(&self, name: &str, value: f64) -> Result<(), String> {
        let v = self.md.variable(name)?;
        let whole = || -> Result<i32, String> {
            if value.fract() == 0.0 && value.abs() <= i32::MAX as f64 {
                Ok(value as i32)
            } else {
                Err(format!("{name} = {value:?}: {name} takes a whole number"))
            }
        };
        let r = match v.var_type {
            VarType::Real => self.set_real(&[v.vr], &[value]),
            VarType::Integer | VarType::Enumeration => self.set_integer(&[v.vr], &[whole()?]),
            VarType::Boolean if value == 0.0 || value == 1.0 => {
                self.set_boolean(&[v.vr], &[value as i32])
            }
            _ => return Err(format!("{name} = {value:?}: {name} is {:?}", v.var_type)),
        };
        r.map_err(|e| format!("{name} = {value:?}: {e}"))
    }

    /// Read a Real, Integer, Enumeration or Boolean variable by name as a number.
    pub fn get_number(&self, name: &str) -> Result<f64, String> {
        let v = self.md.variable(name)?;
        if v.var_type == VarType::String {
            return Err(format!("{name} is a String"));
        }
        self.get_number_of(v.vr, v.var_type)
            .map_err(|e| e.to_string())
    }

    /// Read variable `vr` of type `ty` as a number (callers refuse String variables).
    pub fn get_number_of(&self, vr: u32, ty: VarType) -> Result<f64, CallError> {
        let mut i = [0];
        match ty {
            VarType::Real => {
                let mut x = [0.0];
                self.get_real(&[vr], &mut x).map(|_| x[0])
            }
            VarType::Integer | VarType::Enumeration => {
                self.get_integer(&[vr], &mut i).map(|_| i[0] as f64)
            }
            VarType::Boolean => self.get_boolean(&[vr], &mut i).map(|_| i[0] as f64),
            VarType::String => unreachable!("String variables are refused before"),
        }
    }

    pub fn set_time(&self, t: f64) -> Result<(), CallError> {
        call!(self, set_time, "fmi2SetTime", t)
    }

    pub fn set_continuous_states(&self, x: &[f64]) -> Result<(), CallError> {
        call!(
            self,
            set_continuous_states,
            "fmi2SetContinuousStates",
            x.as_ptr(),
            x.len()
        )
    }

    pub fn get_continuous_states(&self, x: &mut [f64]) -> Result<(), CallError> {
        call!(
            self,
            get_continuous_states,
            "fmi2GetContinuousStates",
            x.as_mut_ptr(),
            x.len()
        )
    }

    pub fn get_derivatives(&self, dx: &mut [f64]) -> Result<(), CallError> {
        call!(
            self,
            get_derivatives,
            "fmi2GetDerivatives",
            dx.as_mut_ptr(),
            dx.len()
        )
    }

    pub fn get_event_indicators(&self, z: &mut [f64]) -> Result<(), CallError> {
        call!(
            self,
            get_event_indicators,
            "fmi2GetEventIndicators",
            z.as_mut_ptr(),
            z.len()
        )
    }

    /// fmi2CompletedIntegratorStep: (enter event mode, terminate simulation).
    pub fn completed_integrator_step(&self) -> Result<(bool, bool), CallError> {
        let (mut event, mut stop) = (0, 0);
        call!(
            self,
            completed_integrator_step,
            "fmi2CompletedIntegratorStep",
            1,
            &mut event,
            &mut stop
        )?;
        Ok((event != 0, stop != 0))
    }

    pub fn enter_event_mode(&self) -> Result<(), CallError> {
        call!(self, enter_event_mode, "fmi2EnterEventMode")
    }

    pub fn enter_continuous_time_mode(&self) -> Result<(), CallError> {
        call!(
            self,
            enter_continuous_time_mode,
            "fmi2EnterContinuousTimeMode"
        )
    }

    /// fmi2NewDiscreteStates until no further iteration is needed (at most 100 rounds).
    pub fn event_iteration(&self) -> Result<fmi2EventInfo, String> {
        let mut all = fmi2EventInfo::default();
        for _ in 0..100 {
            let mut info = fmi2EventInfo::default();
            let r: Result<(), CallError> = (|| {
                call!(
                    self,
                    new_discrete_states,
                    "fmi2NewDiscreteStates",
                    &mut info
                )
            })();
            r.map_err(|e| e.to_string())?;
            all.valuesOfContinuousStatesChanged |= info.valuesOfContinuousStatesChanged;
            all.nominalsOfContinuousStatesChanged |= info.nominalsOfContinuousStatesChanged;
            all.terminateSimulation |= info.terminateSimulation;
            all.nextEventTimeDefined = info.nextEventTimeDefined;
            all.nextEventTime = info.nextEventTime;
            if info.newDiscreteStatesNeeded == 0 || info.terminateSimulation != 0 {
                return Ok(all);
            }
        }
        Err(format!(
            "{}: the event iteration did not settle in 100 rounds",
            self.name
        ))
    }

    pub fn do_step(&self, t: f64, h: f64) -> Result<(), CallError> {
        call!(self, do_step, "fmi2DoStep", t, h, 1)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): where a discarded fmi2DoStep stopped.
    pub fn last_successful_time(&self) -> Result<f64, CallError> {
        let mut t = f64::NAN;
        call!(
            self,
            get_real_status,
            "fmi2GetRealStatus",
            crate::fmi2::types::fmi2LastSuccessfulTime as c_int,
            &mut t
        )?;
        Ok(t)
    }

    /// fmi2SetRealInputDerivatives of order 1.
    pub fn set_input_slopes(&self, vrs: &[u32], slopes: &[f64]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), slopes.len());
        const ORDERS: [c_int; 64] = [1; 64];
        for (v, s) in vrs.chunks(64).zip(slopes.chunks(64)) {
            call!(
                self,
                set_real_input_derivatives,
                "fmi2SetRealInputDerivatives",
                v.as_ptr(),
                v.len(),
                ORDERS.as_ptr(),
                s.as_ptr()
            )?;
        }
        Ok(())
    }

    /// fmi2GetDirectionalDerivative: the change of `unknown` for a change `dv_known` of `known`.
    pub fn get_directional_derivative(
        &self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), CallError> {
        assert_eq!(known.len(), dv_known.len());
        assert_eq!(unknown.len(), dv_unknown.len());
        call!(
            self,
            get_directional_derivative,
            "fmi2GetDirectionalDerivative",
            unknown.as_ptr(),
            unknown.len(),
            known.as_ptr(),
            known.len(),
            dv_known.as_ptr(),
            dv_unknown.as_mut_ptr()
        )
    }

    /// Whether the binary takes input derivatives (fmi2SetRealInputDerivatives).
    pub fn can_interpolate_inputs(&self) -> bool {
        self.api.set_real_input_derivatives.is_some()
    }

    /// fmi2GetVersion of the binary.
    pub fn version(&self) -> String {
        match self.api.get_version {
            // SAFETY: fmi2GetVersion takes nothing and returns a static string.
            Some(f) => unsafe { text(f()) }.into_owned(),
            None => String::new(),
        }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        if let Some(free) = self.api.free_instance {
            // SAFETY: the instance is live and is not used again.
            unsafe { free(self.c) }
        }
    }
}
