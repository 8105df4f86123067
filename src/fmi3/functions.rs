//! The bodies of the FMI 3.0 functions (common, Model Exchange, Co-Simulation) for any model
//! `M`, as plain Rust functions over the instance core shared with FMI 2.0
//! ([`crate::fmi2::instance::Instance`]). Each runs inside the shared guard
//! ([`with_instance_in`]: NULL check, state mask, `catch_unwind`, status escalation, with
//! fmi3Error leading to Terminated). [`crate::fmi3_functions!`] turns them into the exported
//! C symbols of one FMU.
//!
//! # Safety
//! All functions follow the FMI 3.0 C API contract: `c` is NULL or an instance returned by
//! [`instantiate_model_exchange`] or [`instantiate_co_simulation`] for the same model; arrays
//! have the given lengths (NULL is accepted for length 0).
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
use super::state::*;
use super::types::*;
use super::view::{lookup3, Type3, Var3};
use crate::fmi2::fmu_state::{Blob, FmuState};
use crate::fmi2::guard::{out_ref, panic_message, slice, slice_mut, with_instance_in};
use crate::fmi2::instance::{Category, FmiResult, Instance, Interface, Logger, Problem};
use crate::fmi2::ops::OK;
use crate::fmi2::start_file::START_FILE;
use crate::fmi2::types::{fmi2EventInfo, fmi2Status, fmi2True};
use crate::fmi2::Mask;
use crate::fmu::FmuModel;
use libc::size_t;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The FMI 3.0 status of a shared-core status (the same numbers; Pending does not exist).
pub fn status3(s: fmi2Status) -> fmi3Status {
    match s {
        fmi2Status::fmi2OK => fmi3Status::fmi3OK,
        fmi2Status::fmi2Warning => fmi3Status::fmi3Warning,
        fmi2Status::fmi2Discard => fmi3Status::fmi3Discard,
        fmi2Status::fmi2Error | fmi2Status::fmi2Pending => fmi3Status::fmi3Error,
        fmi2Status::fmi2Fatal => fmi3Status::fmi3Fatal,
    }
}

/// Run `body` on the instance in the FMI 3.0 frame: the shared guard, with fmi3Error moving
/// the instance to Terminated.
unsafe fn with3<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    allowed: Mask,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> fmi3Status {
    status3(unsafe { with_instance_in::<M>(c, function, allowed, ModelState::TERMINATED, body) })
}

fn require<M: FmuModel>(inst: &Instance<M>, interface: Interface) -> Result<(), Problem> {
    if inst.interface == interface {
        Ok(())
    } else {
        Err(Problem::error(format!(
            "this function belongs to {interface:?}, but the instance was created for {:?}",
            inst.interface
        )))
    }
}

fn flag(b: fmi3Boolean) -> bool {
    b != fmi3False
}

pub fn get_version() -> *const libc::c_char {
    catch_unwind(|| fmi3Version.as_ptr()).unwrap_or(std::ptr::null())
}

/// The FMI 3.0 resource path: a directory path (FMI 3.0), or a `file:` URI (accepted as well,
/// some importers still send one). `None` for NULL or an empty string.
fn resource_dir(path: &str) -> Option<std::path::PathBuf> {
    if path.is_empty() {
        None
    } else if path.starts_with("file:") {
        // A location the platform's rules cannot read is ignored, as in FMI 2.0.
        crate::fmi2::uri::resource_path(path).ok()
    } else {
        Some(std::path::PathBuf::from(path))
    }
}

/// What both instantiate functions do.
unsafe fn instantiate<M: FmuModel>(
    function: &'static str,
    interface: Interface,
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    loggingOn: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    refuse: Option<String>,
    early_return_allowed: bool,
) -> fmi3Instance {
    let cstr = |p: fmi3String| {
        // SAFETY: NULL or NUL-terminated by the C contract.
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_owned())
    };
    let info = M::info();
    let token = info.token;
    let result = catch_unwind(AssertUnwindSafe(|| {
        let logger = Logger::fmi3(logMessage, environment, flag(loggingOn));
        let name = cstr(instanceName);
        let shown = name.clone().unwrap_or_else(|| c"(no name)".to_owned());
        let fail = |msg: &str| {
            logger.log(
                &shown,
                fmi2Status::fmi2Error,
                Category::Error,
                &format!("{function}: {msg}"),
            );
            std::ptr::null_mut()
        };
        let name = match name {
            Some(n) if !n.to_string_lossy().trim().is_empty() => n,
            _ => return fail("missing instance name"),
        };
        match cstr(instantiationToken) {
            None => return fail(&format!("missing instantiationToken (expected {token})")),
            Some(g) if g.as_bytes() != token.as_bytes() => {
                return fail(&format!(
                    "wrong instantiationToken {} (expected {token}): the modelDescription.xml \
                     does not belong to this binary",
                    g.to_string_lossy()
                ))
            }
            Some(_) => {}
        }
        if let Some(why) = &refuse {
            return fail(why);
        }
        let resources = cstr(resourcePath).map(|s| s.to_string_lossy().into_owned());
        let path = resources.as_deref().and_then(resource_dir);
        match Instance::<M>::new(name, logger, interface, path) {
            Ok(mut inst) => {
                inst.early_return_allowed = early_return_allowed;
                match inst.apply_start_file() {
                    Ok(0) => {}
                    Ok(n) => {
                        inst.log_event(&format!("{n} start values from resources/{START_FILE}"))
                    }
                    Err(e) => return fail(&e),
                }
                let where_ = inst
                    .resource_path
                    .as_ref()
                    .map_or("none".to_owned(), |p| p.display().to_string());
                inst.log_event(&format!(
                    "instantiated {} for FMI 3.0 {interface:?} (resources: {where_})",
                    info.identifier
                ));
                Box::into_raw(Box::new(inst)) as fmi3Instance
            }
            Err(e) => fail(&format!("the default model cannot be built: {e}")),
        }
    }));
    match result {
        Ok(c) => c,
        Err(p) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                Logger::fmi3(logMessage, environment, true).log(
                    &cstr(instanceName).unwrap_or_default(),
                    fmi2Status::fmi2Fatal,
                    Category::Fatal,
                    &format!("{function}: internal error (panic): {}", panic_message(&*p)),
                )
            }));
            std::ptr::null_mut()
        }
    }
}

pub unsafe fn instantiate_model_exchange<M: FmuModel>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateModelExchange",
            Interface::ModelExchange,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
            None,
            false,
        )
    }
}

pub unsafe fn instantiate_co_simulation<M: FmuModel>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: size_t,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let refuse = if flag(eventModeUsed) {
        Some(
            "eventModeUsed = true, but this FMU has no Event Mode in Co-Simulation \
             (hasEventMode=\"false\"): its time events are handled inside fmi3DoStep"
                .to_owned(),
        )
    } else if nRequiredIntermediateVariables > 0 {
        Some(format!(
            "{nRequiredIntermediateVariables} required intermediate variables, but this FMU \
             provides no intermediate update (providesIntermediateUpdate=\"false\")"
        ))
    } else {
        None
    };
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateCoSimulation",
            Interface::CoSimulation,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
            refuse,
            flag(earlyReturnAllowed),
        )
    }
}

/// fmi3InstantiateScheduledExecution: this FMU declares no `<ScheduledExecution>`. The
/// function exists only because importers (fmpy 0.3.32) bind every FMI 3.0 function when
/// they load the library; it logs why and returns NULL.
pub unsafe fn instantiate_scheduled_execution<M: FmuModel>(
    instanceName: fmi3String,
    environment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let name = if instanceName.is_null() {
            c"(no name)".to_owned()
        } else {
            // SAFETY: NUL-terminated by the C contract.
            unsafe { CStr::from_ptr(instanceName) }.to_owned()
        };
        Logger::fmi3(logMessage, environment, true).log(
            &name,
            fmi2Status::fmi2Error,
            Category::Error,
            &format!(
                "fmi3InstantiateScheduledExecution: {} has no Scheduled Execution interface \
                 (no <ScheduledExecution> in its modelDescription.xml); use Model Exchange or \
                 Co-Simulation",
                M::info().identifier
            ),
        );
    }));
    std::ptr::null_mut()
}

pub unsafe fn free_instance<M: FmuModel>(c: fmi3Instance) {
    unsafe { crate::fmi2::functions::free_instance::<M>(c) }
}

pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: size_t,
    categories: *const fmi3String,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3SetDebugLogging",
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
                    .set_categories(flag(loggingOn), &names)
                    .map_err(|n| Problem::error(format!("unknown log category {n:?}")))?;
                OK
            },
        )
    }
}

pub unsafe fn enter_initialization_mode<M: FmuModel>(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3EnterInitializationMode",
            ALLOWED_ENTER_INITIALIZATION_MODE,
            |inst| {
                let s = inst.setup_experiment(
                    flag(toleranceDefined).then_some(tolerance),
                    startTime,
                    flag(stopTimeDefined).then_some(stopTime),
                )?;
                let e = inst.enter_initialization_mode()?;
                Ok(s.max(e))
            },
        )
    }
}

pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3ExitInitializationMode",
            ALLOWED_EXIT_INITIALIZATION_MODE,
            |inst| inst.exit_initialization_mode(),
        )
    }
}

pub unsafe fn enter_event_mode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3EnterEventMode", ALLOWED_ENTER_EVENT_MODE, |inst| {
            if inst.interface == Interface::CoSimulation {
                return Err(Problem::error(
                    "this FMU has no Event Mode in Co-Simulation (hasEventMode=\"false\")",
                ));
            }
            inst.mode = ModelState::EVENT_MODE;
            inst.log_event("entered Event Mode");
            OK
        })
    }
}

pub unsafe fn terminate<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3Terminate", ALLOWED_TERMINATE, |inst| {
            inst.mode = ModelState::TERMINATED;
            inst.log_event("terminated");
            OK
        })
    }
}

pub unsafe fn reset<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3Reset", ALLOWED_RESET, |inst| {
            inst.reset();
            inst.log_event("reset");
            OK
        })
    }
}

/// The variables behind `vrs`, checked to be of type `ty`, and the number of values they
/// hold; `nValues` must be that number. In Instantiated only start values can be read.
fn checked_vars<M: FmuModel>(
    inst: &Instance<M>,
    vrs: &[u32],
    ty: Type3,
    n_values: usize,
    reading: bool,
) -> Result<bool, Problem> {
    let mut total = 0;
    let mut has_array = false;
    for &vr in vrs {
        let v = lookup3::<M>(vr)?;
        if v.ty() != ty {
            return Err(Problem::error(format!(
                "{} (value reference {vr}) is of type {:?}, not {ty:?}{}",
                v.name(),
                v.ty(),
                match v.ty() {
                    Type3::Enumeration => " (enumerations are read and written as Int64)",
                    _ => "",
                }
            )));
        }
        if reading && inst.mode == ModelState::INSTANTIATED && !v.has_start() {
            return Err(Problem::error(format!(
                "{} has no start value and cannot be read in state Instantiated",
                v.name()
            )));
        }
        if !reading && matches!(v, Var3::Time | Var3::Indicator(_)) {
            return Err(Problem::error(format!(
                "{} (value reference {vr}) is calculated and cannot be set",
                v.name()
            )));
        }
        has_array |= matches!(v, Var3::Array(..));
        total += v.size();
    }
    if total != n_values {
        return Err(Problem::error(format!(
            "nValues = {n_values}, but the {} value references hold {total} values",
            vrs.len()
        )));
    }
    Ok(has_array)
}

/// The table value references behind FMI 3.0 scalars and arrays (arrays element by element).
fn expand<M: FmuModel>(vrs: &[u32]) -> Result<Vec<u32>, Problem> {
    let mut out = Vec::new();
    for &vr in vrs {
        match lookup3::<M>(vr)? {
            Var3::Scalar(t, _) => out.push(t),
            Var3::Array(g, _) => out.extend((0..g.len).map(|k| g.element(k))),
            Var3::Time | Var3::Indicator(_) => {
                return Err(Problem::error(format!(
                    "value reference {vr} is calculated and cannot be set"
                )))
            }
        }
    }
    Ok(out)
}

pub unsafe fn get_float64<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *mut fmi3Float64,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3GetFloat64", ALLOWED_GET, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let out = slice_mut(values, nValues, "values")?;
            let has_array = checked_vars(inst, vrs, Type3::Float64, nValues, true)?;
            let plain = !has_array
                && vrs
                    .iter()
                    .all(|&v| matches!(lookup3::<M>(v), Ok(Var3::Scalar(..))));
            if plain {
                return inst.get_real(vrs, out);
            }
            let mut pos = 0;
            for &r in vrs {
                match lookup3::<M>(r)? {
                    Var3::Scalar(t, _) => {
                        inst.get_real(&[t], &mut out[pos..pos + 1])?;
                        pos += 1;
                    }
                    Var3::Array(g, _) => {
                        for k in 0..g.len {
                            inst.get_real(&[g.element(k)], &mut out[pos..pos + 1])?;
                            pos += 1;
                        }
                    }
                    Var3::Time => {
                        out[pos] = inst.time;
                        pos += 1;
                    }
                    Var3::Indicator(i) => {
                        let mut z = vec![0.0; M::info().event_indicators.len()];
                        inst.event_indicators(&mut z)?;
                        out[pos] = z[i];
                        pos += 1;
                    }
                }
            }
            OK
        })
    }
}

pub unsafe fn set_float64<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *const fmi3Float64,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3SetFloat64", ALLOWED_SET_FLOAT, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let vals = slice(values, nValues, "values")?;
            if checked_vars(inst, vrs, Type3::Float64, nValues, false)? {
                let table = expand::<M>(vrs)?;
                inst.set_real(&table, vals)
            } else {
                inst.set_real(vrs, vals)
            }
        })
    }
}

pub unsafe fn get_int32<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *mut fmi3Int32,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3GetInt32", ALLOWED_GET, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let out = slice_mut(values, nValues, "values")?;
            checked_vars(inst, vrs, Type3::Int32, nValues, true)?;
            inst.get_integer(vrs, out)
        })
    }
}

pub unsafe fn set_int32<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *const fmi3Int32,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3SetInt32", ALLOWED_SET_OTHER, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let vals = slice(values, nValues, "values")?;
            checked_vars(inst, vrs, Type3::Int32, nValues, false)?;
            inst.set_integer(vrs, vals)
        })
    }
}

/// fmi3GetInt64: the enumerations.
pub unsafe fn get_int64<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *mut fmi3Int64,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3GetInt64", ALLOWED_GET, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let out = slice_mut(values, nValues, "values")?;
            checked_vars(inst, vrs, Type3::Enumeration, nValues, true)?;
            for (&r, o) in vrs.iter().zip(out.iter_mut()) {
                let mut v = [0i32];
                inst.get_integer(&[r], &mut v)?;
                *o = v[0] as i64;
            }
            OK
        })
    }
}

/// fmi3SetInt64: the enumerations.
pub unsafe fn set_int64<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *const fmi3Int64,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3SetInt64", ALLOWED_SET_OTHER, |inst| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            let vals = slice(values, nValues, "values")?;
            checked_vars(inst, vrs, Type3::Enumeration, nValues, false)?;
            let mut narrow = Vec::with_capacity(vals.len());
            for (&r, &v) in vrs.iter().zip(vals) {
                narrow.push(i32::try_from(v).map_err(|_| {
                    Problem::error(format!(
                        "value {v} for value reference {r} is not an item of its enumeration"
                    ))
                })?);
            }
            inst.set_integer(vrs, &narrow)
        })
    }
}

/// Get/set of a type the model has no variables of: any value reference is an error.
pub unsafe fn no_such_type<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    kind: &'static str,
    allowed: Mask,
    vr: *const fmi3ValueReference,
    nvr: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, function, allowed, |_| {
            let vrs = slice(vr, nvr, "valueReferences")?;
            match vrs.first() {
                None => OK,
                Some(&r) => match lookup3::<M>(r) {
                    Ok(v) => Err(Problem::error(format!(
                        "{} (value reference {r}) is of type {:?}, not {kind}: this model has \
                         no {kind} variables",
                        v.name(),
                        v.ty()
                    ))),
                    Err(p) => Err(p),
                },
            }
        })
    }
}

/// A function of a capability this FMU does not declare: fmi3Error with the reason.
pub unsafe fn unsupported<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    why: &'static str,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, function, ALLOWED_UNSUPPORTED, |_| {
            Err(Problem::error(why))
        })
    }
}

pub unsafe fn get_fmu_state<M: FmuModel>(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3GetFMUState", ALLOWED_FMU_STATE, |inst| {
            let slot = out_ref(FMUState, "FMUState")?;
            let captured = inst.capture();
            if slot.is_null() {
                let p = Box::into_raw(Box::new(captured));
                inst.fmu_states.push(p);
                *slot = p as fmi3FMUState;
            } else {
                let i = inst.owns_state(*slot)?;
                *inst.fmu_states[i] = captured;
            }
            OK
        })
    }
}

pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3SetFMUState", ALLOWED_FMU_STATE, |inst| {
            let i = inst.owns_state(FMUState)?;
            let s = (*inst.fmu_states[i]).clone();
            inst.restore(&s)
        })
    }
}

pub unsafe fn free_fmu_state<M: FmuModel>(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3FreeFMUState", ALLOWED_FMU_STATE, |inst| {
            let Some(slot) = FMUState.as_mut() else {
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

pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3SerializedFMUStateSize", ALLOWED_FMU_STATE, |inst| {
            let i = inst.owns_state(FMUState)?;
            *out_ref(size, "size")? = (*inst.fmu_states[i]).serialized_size_as(Blob::Fmi3);
            OK
        })
    }
}

pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3SerializeFMUState", ALLOWED_FMU_STATE, |inst| {
            let i = inst.owns_state(FMUState)?;
            let bytes = (*inst.fmu_states[i]).serialize_as(Blob::Fmi3);
            if size < bytes.len() {
                return Err(Problem::error(format!(
                    "the buffer has {size} bytes, the serialized FMU state needs {}",
                    bytes.len()
                )));
            }
            let out = slice_mut(serializedState, bytes.len(), "serializedState")?;
            out.copy_from_slice(&bytes);
            OK
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    c: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: size_t,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3DeserializeFMUState", ALLOWED_FMU_STATE, |inst| {
            let bytes = slice(serializedState, size, "serializedState")?;
            let slot = out_ref(FMUState, "FMUState")?;
            let state = FmuState::<M>::deserialize_as(bytes, Blob::Fmi3).map_err(Problem::error)?;
            if !STATES.contains(&state.mode) || state.mode == ModelState::FATAL {
                return Err(Problem::error(format!(
                    "the serialized FMU state has mode {}, which an FMI 3.0 instance is never in",
                    state.mode.name()
                )));
            }
            if state.interface != inst.interface {
                return Err(Problem::error(format!(
                    "the serialized FMU state is of a {:?} instance, this one is {:?}",
                    state.interface, inst.interface
                )));
            }
            if slot.is_null() {
                let p = Box::into_raw(Box::new(state));
                inst.fmu_states.push(p);
                *slot = p as fmi3FMUState;
            } else {
                let i = inst.owns_state(*slot)?;
                *inst.fmu_states[i] = state;
            }
            OK
        })
    }
}

/// Knowns and unknowns of the derivative functions: scalar Float64 variables of the table.
fn scalar_vrs<M: FmuModel>(vrs: &[u32], what: &str) -> Result<(), Problem> {
    for &vr in vrs {
        match lookup3::<M>(vr)? {
            Var3::Scalar(..) => {}
            v => {
                return Err(Problem::error(format!(
                    "{what} {} (value reference {vr}) has no partial derivatives here; use \
                     states, inputs, state derivatives and outputs",
                    v.name()
                )))
            }
        }
    }
    Ok(())
}

fn check_count(what: &str, n: usize, expected: usize) -> Result<(), Problem> {
    if n == expected {
        Ok(())
    } else {
        Err(Problem::error(format!(
            "{what} = {n}, but it must be {expected} (one value per scalar)"
        )))
    }
}

pub unsafe fn get_directional_derivative<M: FmuModel>(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: size_t,
    knowns: *const fmi3ValueReference,
    nKnowns: size_t,
    seed: *const fmi3Float64,
    nSeed: size_t,
    sensitivity: *mut fmi3Float64,
    nSensitivity: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3GetDirectionalDerivative",
            ALLOWED_DERIVATIVES,
            |inst| {
                check_count("nSeed", nSeed, nKnowns)?;
                check_count("nSensitivity", nSensitivity, nUnknowns)?;
                let u = slice(unknowns, nUnknowns, "unknowns")?;
                let k = slice(knowns, nKnowns, "knowns")?;
                scalar_vrs::<M>(u, "unknown")?;
                scalar_vrs::<M>(k, "known")?;
                inst.get_directional_derivative(
                    u,
                    k,
                    slice(seed, nSeed, "seed")?,
                    slice_mut(sensitivity, nSensitivity, "sensitivity")?,
                )
            },
        )
    }
}

/// The adjoint derivative: `sensitivity[k] = sum_j seed[j] * d unknown_j / d known_k`, the
/// transposed Jacobian times the seed, column by column from the same exact (dual-number)
/// directional derivatives as fmi3GetDirectionalDerivative.
pub unsafe fn get_adjoint_derivative<M: FmuModel>(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: size_t,
    knowns: *const fmi3ValueReference,
    nKnowns: size_t,
    seed: *const fmi3Float64,
    nSeed: size_t,
    sensitivity: *mut fmi3Float64,
    nSensitivity: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3GetAdjointDerivative", ALLOWED_DERIVATIVES, |inst| {
            check_count("nSeed", nSeed, nUnknowns)?;
            check_count("nSensitivity", nSensitivity, nKnowns)?;
            let u = slice(unknowns, nUnknowns, "unknowns")?;
            let k = slice(knowns, nKnowns, "knowns")?;
            scalar_vrs::<M>(u, "unknown")?;
            scalar_vrs::<M>(k, "known")?;
            let w = slice(seed, nSeed, "seed")?;
            if let Some(i) = w.iter().position(|v| !v.is_finite()) {
                return Err(Problem::error(format!(
                    "seed[{i}] = {} is not finite",
                    w[i]
                )));
            }
            let out = slice_mut(sensitivity, nSensitivity, "sensitivity")?;
            let mut column = vec![0.0; u.len()];
            for (kk, o) in k.iter().zip(out.iter_mut()) {
                inst.get_directional_derivative(u, &[*kk], &[1.0], &mut column)?;
                let s: f64 = w.iter().zip(&column).map(|(a, b)| a * b).sum();
                if !s.is_finite() {
                    return Err(Problem::discard(format!(
                        "the adjoint derivative for known {kk} is not finite ({s})"
                    )));
                }
                *o = s;
            }
            OK
        })
    }
}

pub unsafe fn update_discrete_states<M: FmuModel>(
    c: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3UpdateDiscreteStates",
            ALLOWED_UPDATE_DISCRETE_STATES,
            |inst| {
                let need = out_ref(discreteStatesNeedUpdate, "discreteStatesNeedUpdate")?;
                let term = out_ref(terminateSimulation, "terminateSimulation")?;
                let nominals = out_ref(
                    nominalsOfContinuousStatesChanged,
                    "nominalsOfContinuousStatesChanged",
                )?;
                let values = out_ref(
                    valuesOfContinuousStatesChanged,
                    "valuesOfContinuousStatesChanged",
                )?;
                let defined = out_ref(nextEventTimeDefined, "nextEventTimeDefined")?;
                let next = out_ref(nextEventTime, "nextEventTime")?;
                let mut info = fmi2EventInfo::default();
                let status = inst.new_discrete_states(&mut info)?;
                let b = |v: i32| if v == fmi2True { fmi3True } else { fmi3False };
                *need = b(info.newDiscreteStatesNeeded);
                *term = b(info.terminateSimulation);
                *nominals = b(info.nominalsOfContinuousStatesChanged);
                *values = b(info.valuesOfContinuousStatesChanged);
                *defined = b(info.nextEventTimeDefined);
                *next = info.nextEventTime;
                Ok(status)
            },
        )
    }
}

pub unsafe fn enter_continuous_time_mode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3EnterContinuousTimeMode",
            ALLOWED_ENTER_CONTINUOUS_TIME_MODE,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                inst.mode = ModelState::CONTINUOUS_TIME_MODE;
                inst.log_event("entered Continuous-Time Mode");
                OK
            },
        )
    }
}

pub unsafe fn completed_integrator_step<M: FmuModel>(
    c: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3CompletedIntegratorStep",
            ALLOWED_COMPLETED_INTEGRATOR_STEP,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                let enter = out_ref(enterEventMode, "enterEventMode")?;
                let terminate = out_ref(terminateSimulation, "terminateSimulation")?;
                *enter = fmi3False;
                *terminate = fmi3False;
                let (e, t) = inst.completed_integrator_step()?;
                *enter = e as fmi3Boolean;
                *terminate = t as fmi3Boolean;
                OK
            },
        )
    }
}

pub unsafe fn set_time<M: FmuModel>(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3SetTime", ALLOWED_SET_TIME, |inst| {
            require(inst, Interface::ModelExchange)?;
            inst.set_time(time)
        })
    }
}

pub unsafe fn set_continuous_states<M: FmuModel>(
    c: fmi3Instance,
    x: *const fmi3Float64,
    nx: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3SetContinuousStates",
            ALLOWED_SET_CONTINUOUS_STATES,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                inst.set_continuous_states(slice(x, nx, "continuousStates")?)
            },
        )
    }
}

pub unsafe fn get_continuous_state_derivatives<M: FmuModel>(
    c: fmi3Instance,
    dx: *mut fmi3Float64,
    nx: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3GetContinuousStateDerivatives",
            ALLOWED_GET_CONTINUOUS,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                inst.get_derivatives(slice_mut(dx, nx, "derivatives")?)
            },
        )
    }
}

pub unsafe fn get_event_indicators<M: FmuModel>(
    c: fmi3Instance,
    z: *mut fmi3Float64,
    ni: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3GetEventIndicators",
            ALLOWED_GET_CONTINUOUS,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                let z = slice_mut(z, ni, "eventIndicators")?;
                let nz = M::info().event_indicators.len();
                if ni != nz {
                    return Err(Problem::error(format!(
                        "asked for {ni} event indicators, the model has {nz}"
                    )));
                }
                if nz > 0 {
                    inst.event_indicators(z)?;
                }
                OK
            },
        )
    }
}

pub unsafe fn get_continuous_states<M: FmuModel>(
    c: fmi3Instance,
    x: *mut fmi3Float64,
    nx: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3GetContinuousStates",
            ALLOWED_GET_CONTINUOUS,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                inst.get_continuous_states(slice_mut(x, nx, "continuousStates")?)
            },
        )
    }
}

pub unsafe fn get_nominals_of_continuous_states<M: FmuModel>(
    c: fmi3Instance,
    x: *mut fmi3Float64,
    nx: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3GetNominalsOfContinuousStates",
            ALLOWED_GET_CONTINUOUS,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                inst.get_nominals(slice_mut(x, nx, "nominals")?)
            },
        )
    }
}

pub unsafe fn get_number_of_event_indicators<M: FmuModel>(
    c: fmi3Instance,
    n: *mut size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3GetNumberOfEventIndicators",
            ALLOWED_GET_NUMBER_OF,
            |_| {
                *out_ref(n, "nEventIndicators")? = M::info().event_indicators.len();
                OK
            },
        )
    }
}

pub unsafe fn get_number_of_continuous_states<M: FmuModel>(
    c: fmi3Instance,
    n: *mut size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3GetNumberOfContinuousStates",
            ALLOWED_GET_NUMBER_OF,
            |_| {
                *out_ref(n, "nContinuousStates")? = M::info().nx;
                OK
            },
        )
    }
}

pub unsafe fn enter_step_mode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3EnterStepMode", ALLOWED_ENTER_STEP_MODE, |inst| {
            require(inst, Interface::CoSimulation)?;
            inst.mode = STEP_MODE;
            OK
        })
    }
}

pub unsafe fn get_output_derivatives<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: size_t,
) -> fmi3Status {
    unsafe {
        with3::<M>(
            c,
            "fmi3GetOutputDerivatives",
            ALLOWED_GET_OUTPUT_DERIVATIVES,
            |inst| {
                require(inst, Interface::CoSimulation)?;
                check_count("nValues", nValues, nvr)?;
                let vrs = slice(vr, nvr, "valueReferences")?;
                scalar_vrs::<M>(vrs, "output")?;
                inst.get_real_output_derivatives(
                    vrs,
                    slice(orders, nvr, "orders")?,
                    slice_mut(values, nValues, "values")?,
                )
            },
        )
    }
}

/// fmi3DoStep on the shared Co-Simulation solver. Where the FMI 2.0 layer discards a step
/// that the model ended early (a negative event indicator whose reaction is to stop) or that
/// the solver could not finish, FMI 3.0 has a way to say it: the step returns fmi3Warning
/// (the reason is logged) with `terminateSimulation = true` at `lastSuccessfulTime`, and
/// `earlyReturn = true` if the importer allowed early returns. Further steps are refused.
pub unsafe fn do_step<M: FmuModel>(
    c: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    unsafe {
        with3::<M>(c, "fmi3DoStep", ALLOWED_DO_STEP, |inst| {
            require(inst, Interface::CoSimulation)?;
            let event = out_ref(eventHandlingNeeded, "eventHandlingNeeded")?;
            let term = out_ref(terminateSimulation, "terminateSimulation")?;
            let early = out_ref(earlyReturn, "earlyReturn")?;
            let last = out_ref(lastSuccessfulTime, "lastSuccessfulTime")?;
            *event = fmi3False;
            *term = fmi3False;
            *early = fmi3False;
            *last = inst.time;
            if inst.cs.terminated {
                return Err(Problem::error(format!(
                    "the FMU asked to terminate at t = {} (terminateSimulation); it cannot step \
                     on",
                    inst.cs.last_successful_time
                )));
            }
            let t_end = currentCommunicationPoint + communicationStepSize;
            match inst.do_step(currentCommunicationPoint, communicationStepSize) {
                Ok(status) => {
                    *last = inst.time;
                    Ok(status)
                }
                Err(p)
                    if p.status == fmi2Status::fmi2Discard
                        && inst.mode == ModelState::STEP_FAILED =>
                {
                    inst.mode = STEP_MODE;
                    inst.log(fmi2Status::fmi2Warning, &p.message);
                    *term = fmi3True;
                    *last = inst.cs.last_successful_time;
                    if inst.early_return_allowed && *last < t_end {
                        *early = fmi3True;
                    }
                    Ok(fmi2Status::fmi2Warning)
                }
                Err(p) => Err(p),
            }
        })
    }
}

/// Run `f` inside the FMI 3.0 guard of instance `c` (not part of FMI: lets tests prove that
/// a panic becomes a logged `fmi3Fatal`).
#[doc(hidden)]
pub unsafe fn guarded_for_tests<M: FmuModel>(c: fmi3Instance, f: impl FnOnce()) -> fmi3Status {
    unsafe {
        with3::<M>(c, "guarded_for_tests", ALLOWED_RESET, |_| {
            f();
            OK
        })
    }
}

/// The state of an instance (not part of FMI; for tests of the state machine).
pub unsafe fn mode_of<M: FmuModel>(c: fmi3Instance) -> Option<ModelState> {
    // SAFETY: see the module's contract.
    unsafe { (c as *const Instance<M>).as_ref() }.map(|i| i.mode)
}

/// Put an instance into a state directly (not part of FMI; for the tests of the masks).
#[doc(hidden)]
pub unsafe fn force_mode_for_tests<M: FmuModel>(c: fmi3Instance, mode: ModelState) {
    // SAFETY: see the module's contract.
    if let Some(i) = unsafe { (c as *mut Instance<M>).as_mut() } {
        i.mode = mode;
    }
}
