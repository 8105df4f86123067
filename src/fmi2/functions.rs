//! The 35 exported functions of FMI 2.0 (common + Model Exchange). Each is one call into the
//! guard ([`with_instance`]), which checks the state machine and catches panics; the work is
//! done by the `Instance` methods in `ops.rs`.
//!
//! # Safety
//! All functions follow the FMI 2.0 C API contract: `c` is NULL or an instance returned by
//! [`fmi2Instantiate`]; arrays have the given lengths (NULL is accepted for length 0).
#![allow(non_snake_case, clippy::missing_safety_doc)]
use super::fmu_state::FmuState;
use super::guard::{out_ref, panic_message, slice, slice_mut, with_instance};
use super::instance::{Instance, Logger, Problem};
use super::state::*;
use super::types::*;
use super::GUID;
use crate::model::NX;
use libc::size_t;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

const OK: Result<fmi2Status, Problem> = Ok(fmi2Status::fmi2OK);

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const libc::c_char {
    catch_unwind(|| fmi2TypesPlatform.as_ptr()).unwrap_or(std::ptr::null())
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const libc::c_char {
    catch_unwind(|| fmi2Version.as_ptr()).unwrap_or(std::ptr::null())
}

fn decode_percent(s: &str) -> Option<Vec<u8>> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Some(out)
}

/// The local path of a `file:` resource URI (`file:/p`, `file:///p`, `file:////p`,
/// `file://localhost/p`, percent escapes decoded). `None` for other schemes or bad escapes.
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    use std::os::unix::ffi::OsStrExt;
    let rest = uri
        .get(..5)
        .filter(|s| s.eq_ignore_ascii_case("file:"))
        .map(|_| &uri[5..])?;
    let path = match rest.strip_prefix("//") {
        // An authority (host) follows unless the path starts right away.
        Some(r) if !r.starts_with('/') => &r[r.find('/')?..],
        Some(r) => r,
        None => rest,
    };
    let path = format!("/{}", path.trim_start_matches('/'));
    let bytes = decode_percent(&path)?;
    Some(PathBuf::from(std::ffi::OsStr::from_bytes(&bytes)))
}

/// # Safety
/// Strings must be NULL or NUL-terminated; `functions` NULL or a valid callback struct.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: NULL or a valid struct from the importer.
    let functions = unsafe { functions.as_ref() };
    let cstr = |p: fmi2String| {
        // SAFETY: NULL or NUL-terminated by the C contract.
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_owned())
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let logger = Logger::new(functions, loggingOn != fmi2False);
        let name = cstr(instanceName);
        let shown = name.clone().unwrap_or_else(|| c"(no name)".to_owned());
        let fail = |msg: &str| {
            logger.log(
                &shown,
                fmi2Status::fmi2Error,
                super::instance::Category::Error,
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        };
        let name = match name {
            Some(n) if !n.as_bytes().is_empty() => n,
            _ => return fail("missing instance name"),
        };
        if fmuType != fmi2ModelExchange {
            return fail(&format!(
                "fmuType {fmuType} is not supported: this FMU is Model Exchange only (0)"
            ));
        }
        match cstr(fmuGUID) {
            None => return fail(&format!("missing GUID (expected {GUID})")),
            Some(g) if g.as_bytes() != GUID.as_bytes() => {
                return fail(&format!(
                    "wrong GUID {} (expected {GUID}): the modelDescription.xml does not belong \
                     to this binary",
                    g.to_string_lossy()
                ))
            }
            Some(_) => {}
        }
        let resources = cstr(fmuResourceLocation).map(|s| s.to_string_lossy().into_owned());
        let path = resources.as_deref().and_then(resource_path);
        if let (Some(uri), None) = (&resources, &path) {
            logger.log(
                &name,
                fmi2Status::fmi2Warning,
                super::instance::Category::Warning,
                &format!("fmi2Instantiate: ignoring resource location {uri:?} (not a file: URI)"),
            );
        }
        match Instance::new(name, logger, path) {
            Ok(inst) => {
                inst.log_event(&format!(
                    "instantiated (resources: {:?})",
                    inst.resource_path
                ));
                Box::into_raw(Box::new(inst)) as fmi2Component
            }
            Err(e) => fail(&format!("the default model cannot be built: {e}")),
        }
    }));
    match result {
        Ok(c) => c,
        Err(p) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                Logger::new(functions, true).log(
                    &cstr(instanceName).unwrap_or_default(),
                    fmi2Status::fmi2Fatal,
                    super::instance::Category::Fatal,
                    &format!(
                        "fmi2Instantiate: internal error (panic): {}",
                        panic_message(&*p)
                    ),
                )
            }));
            std::ptr::null_mut()
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: c came from fmi2Instantiate (C contract) and is given back to us here.
        let inst = unsafe { Box::from_raw(c as *mut Instance) };
        for s in &inst.fmu_states {
            // SAFETY: every pointer in the list came from Box::into_raw and is still owned.
            drop(unsafe { Box::from_raw(*s) });
        }
        drop(inst);
    }));
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2SetDebugLogging",
            ALLOWED_SET_DEBUG_LOGGING,
            |inst| {
                let cats = slice(categories, nCategories, "categories")?;
                let mut names = Vec::with_capacity(cats.len());
                for &p in cats {
                    if p.is_null() {
                        return Err(Problem::error("a log category is NULL"));
                    }
                    names.push(CStr::from_ptr(p).to_str().unwrap_or("(not UTF-8)"));
                }
                inst.logger
                    .set_categories(loggingOn != fmi2False, &names)
                    .map_err(|n| Problem::error(format!("unknown log category {n:?}")))?;
                OK
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2SetupExperiment", ALLOWED_SETUP_EXPERIMENT, |inst| {
            inst.setup_experiment(
                (toleranceDefined != fmi2False).then_some(tolerance),
                startTime,
                (stopTimeDefined != fmi2False).then_some(stopTime),
            )
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2EnterInitializationMode",
            ALLOWED_ENTER_INITIALIZATION_MODE,
            |inst| inst.enter_initialization_mode(),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2ExitInitializationMode",
            ALLOWED_EXIT_INITIALIZATION_MODE,
            |inst| inst.exit_initialization_mode(),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2Terminate", ALLOWED_TERMINATE, |inst| {
            inst.mode = ModelState::TERMINATED;
            inst.log_event("terminated");
            OK
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2Reset", ALLOWED_RESET, |inst| {
            inst.reset();
            inst.log_event("reset");
            OK
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2GetReal", ALLOWED_GET_VALUES, |inst| {
            inst.get_real(slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2GetInteger", ALLOWED_GET_VALUES, |inst| {
            inst.get_integer(slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2GetBoolean", ALLOWED_GET_VALUES, |_| {
            slice_mut(value, nvr, "value")?;
            Instance::no_such_type("Boolean", slice(vr, nvr, "vr")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2GetString", ALLOWED_GET_VALUES, |_| {
            slice_mut(value, nvr, "value")?;
            Instance::no_such_type("String", slice(vr, nvr, "vr")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2SetReal", ALLOWED_SET_VALUES, |inst| {
            inst.set_real(slice(vr, nvr, "vr")?, slice(value, nvr, "value")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2SetInteger", ALLOWED_SET_VALUES, |inst| {
            inst.set_integer(slice(vr, nvr, "vr")?, slice(value, nvr, "value")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2SetBoolean", ALLOWED_SET_VALUES, |_| {
            slice(value, nvr, "value")?;
            Instance::no_such_type("Boolean", slice(vr, nvr, "vr")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2SetString", ALLOWED_SET_VALUES, |_| {
            slice(value, nvr, "value")?;
            Instance::no_such_type("String", slice(vr, nvr, "vr")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2GetFMUstate", ALLOWED_GET_FMU_STATE, |inst| {
            let slot = out_ref(FMUstate, "FMUstate")?;
            let captured = inst.capture();
            if slot.is_null() {
                let p = Box::into_raw(Box::new(captured));
                inst.fmu_states.push(p);
                *slot = p as fmi2FMUstate;
            } else {
                let i = inst.owns_state(*slot)?;
                *inst.fmu_states[i] = captured;
            }
            OK
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2SetFMUstate", ALLOWED_SET_FMU_STATE, |inst| {
            let i = inst.owns_state(FMUstate)?;
            let s = *inst.fmu_states[i];
            inst.restore(&s);
            OK
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2FreeFMUstate", ALLOWED_FREE_FMU_STATE, |inst| {
            let Some(slot) = FMUstate.as_mut() else {
                return OK;
            };
            if slot.is_null() {
                return OK;
            }
            let i = inst.owns_state(*slot)?;
            let p = inst.fmu_states.swap_remove(i);
            drop(Box::from_raw(p));
            *slot = std::ptr::null_mut();
            OK
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2SerializedFMUstateSize", ALLOWED_SERIALIZE, |inst| {
            let i = inst.owns_state(FMUstate)?;
            *out_ref(size, "size")? = (*inst.fmu_states[i]).serialized_size(GUID);
            OK
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2SerializeFMUstate", ALLOWED_SERIALIZE, |inst| {
            let i = inst.owns_state(FMUstate)?;
            let bytes = (*inst.fmu_states[i]).serialize(GUID);
            if size < bytes.len() {
                return Err(Problem::error(format!(
                    "the buffer has {size} bytes, the serialized FMU state needs {}",
                    bytes.len()
                )));
            }
            let out = slice_mut(serializedState as *mut u8, bytes.len(), "serializedState")?;
            out.copy_from_slice(&bytes);
            OK
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: size_t,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2DeSerializeFMUstate", ALLOWED_SERIALIZE, |inst| {
            let bytes = slice(serializedState as *const u8, size, "serializedState")?;
            let slot = out_ref(FMUstate, "FMUstate")?;
            let state = FmuState::deserialize(bytes, GUID).map_err(Problem::error)?;
            if slot.is_null() {
                let p = Box::into_raw(Box::new(state));
                inst.fmu_states.push(p);
                *slot = p as fmi2FMUstate;
            } else {
                let i = inst.owns_state(*slot)?;
                *inst.fmu_states[i] = state;
            }
            OK
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: size_t,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: size_t,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2GetDirectionalDerivative",
            ALLOWED_GET_DIRECTIONAL_DERIVATIVE,
            |inst| {
                inst.get_directional_derivative(
                    slice(vUnknown_ref, nUnknown, "vUnknown_ref")?,
                    slice(vKnown_ref, nKnown, "vKnown_ref")?,
                    slice(dvKnown, nKnown, "dvKnown")?,
                    slice_mut(dvUnknown, nUnknown, "dvUnknown")?,
                )
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2EnterEventMode", ALLOWED_ENTER_EVENT_MODE, |inst| {
            inst.mode = ModelState::EVENT_MODE;
            OK
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    fmi2eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2NewDiscreteStates",
            ALLOWED_NEW_DISCRETE_STATES,
            |_| {
                // No discrete states, no time events: nothing happens at events.
                *out_ref(fmi2eventInfo, "fmi2eventInfo")? = fmi2EventInfo::default();
                OK
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2EnterContinuousTimeMode",
            ALLOWED_ENTER_CONTINUOUS_TIME_MODE,
            |inst| {
                inst.mode = ModelState::CONTINUOUS_TIME_MODE;
                inst.log_event("entered Continuous-Time Mode");
                OK
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2CompletedIntegratorStep",
            ALLOWED_COMPLETED_INTEGRATOR_STEP,
            |_| {
                let enter = out_ref(enterEventMode, "enterEventMode")?;
                let terminate = out_ref(terminateSimulation, "terminateSimulation")?;
                *enter = fmi2False;
                *terminate = fmi2False;
                OK
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2SetTime", ALLOWED_SET_TIME, |inst| {
            inst.set_time(time)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: size_t,
) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2SetContinuousStates",
            ALLOWED_SET_CONTINUOUS_STATES,
            |inst| inst.set_continuous_states(slice(x, nx, "x")?),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    unsafe {
        with_instance(c, "fmi2GetDerivatives", ALLOWED_GET_DERIVATIVES, |inst| {
            inst.get_derivatives(slice_mut(derivatives, nx, "derivatives")?)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: size_t,
) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2GetEventIndicators",
            ALLOWED_GET_EVENT_INDICATORS,
            |_| {
                slice_mut(eventIndicators, ni, "eventIndicators")?;
                if ni == 0 {
                    OK
                } else {
                    Err(Problem::error(format!(
                        "asked for {ni} event indicators, the model has none"
                    )))
                }
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2GetContinuousStates",
            ALLOWED_GET_CONTINUOUS_STATES,
            |inst| inst.get_continuous_states(slice_mut(x, nx, "x")?),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2GetNominalsOfContinuousStates",
            ALLOWED_GET_NOMINALS,
            |inst| inst.get_nominals(slice_mut(x_nominal, nx, "x_nominal")?),
        )
    }
}

/// Number of continuous states (for importers written against this crate).
pub const NUMBER_OF_STATES: usize = NX;

/// Run `f` inside the guard of instance `c` as if it were the body of an FMI function (not
/// part of FMI: lets tests prove that a panic becomes a logged `fmi2Fatal`).
///
/// # Safety
/// `c` must be NULL or a live instance from [`fmi2Instantiate`].
#[doc(hidden)]
pub unsafe fn guarded_for_tests(c: fmi2Component, f: impl FnOnce()) -> fmi2Status {
    unsafe {
        with_instance(c, "guarded_for_tests", ALLOWED_RESET, |_| {
            f();
            OK
        })
    }
}

/// How often an instance evaluated the derivatives and the outputs (not part of FMI; for
/// tests of the caching). `None` for NULL.
///
/// # Safety
/// `c` must be NULL or a live instance from [`fmi2Instantiate`].
pub unsafe fn evaluation_counts(c: fmi2Component) -> Option<(u64, u64)> {
    // SAFETY: see the function's contract.
    let inst = unsafe { (c as *const Instance).as_ref() }?;
    Some((inst.cache.evaluations, inst.cache.output_evaluations))
}
