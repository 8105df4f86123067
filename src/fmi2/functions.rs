//! The bodies of the 44 FMI 2.0 functions (common, Model Exchange, Co-Simulation) for any
//! model `M`, as plain Rust functions. Each is one call into the guard ([`with_instance`]),
//! which checks the state machine and catches panics; the work is done by the `Instance`
//! methods (`ops.rs`, `cosim.rs`). [`crate::fmi2_functions!`] turns them into the exported C
//! symbols of one FMU.
//!
//! # Safety
//! All functions follow the FMI 2.0 C API contract: `c` is NULL or an instance returned by
//! [`instantiate`] for the same model; arrays have the given lengths (NULL is accepted for
//! length 0).
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
use super::fmu_state::FmuState;
use super::guard::{out_ref, panic_message, slice, slice_mut, with_instance};
use super::instance::{Category, Instance, Interface, Logger, Problem};
use super::ops::OK;
use super::start_file::START_FILE;
use super::state::*;
use super::types::*;
use super::uri::resource_path;
use crate::fmu::FmuModel;
use libc::size_t;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

pub fn get_types_platform() -> *const libc::c_char {
    catch_unwind(|| fmi2TypesPlatform.as_ptr()).unwrap_or(std::ptr::null())
}

pub fn get_version() -> *const libc::c_char {
    catch_unwind(|| fmi2Version.as_ptr()).unwrap_or(std::ptr::null())
}

/// # Safety
/// Strings must be NULL or NUL-terminated; `functions` NULL or a valid callback struct.
pub unsafe fn instantiate<M: FmuModel>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: NULL or a valid struct from the importer.
    let functions = unsafe { functions.as_ref() };
    let cstr = |p: fmi2String| {
        // SAFETY: NULL or NUL-terminated by the C contract.
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_owned())
    };
    let info = M::info();
    let guid = info.guid;
    let result = catch_unwind(AssertUnwindSafe(|| {
        let logger = Logger::new(functions, loggingOn != fmi2False);
        let name = cstr(instanceName);
        let shown = name.clone().unwrap_or_else(|| c"(no name)".to_owned());
        let fail = |msg: &str| {
            logger.log(
                &shown,
                fmi2Status::fmi2Error,
                Category::Error,
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        };
        let name = match name {
            Some(n) if !n.as_bytes().is_empty() => n,
            _ => return fail("missing instance name"),
        };
        let interface = if fmuType == fmi2ModelExchange {
            Interface::ModelExchange
        } else if fmuType == fmi2CoSimulation {
            Interface::CoSimulation
        } else {
            return fail(&format!(
                "fmuType {fmuType} is unknown (0 = Model Exchange, 1 = Co-Simulation)"
            ));
        };
        match cstr(fmuGUID) {
            None => return fail(&format!("missing GUID (expected {guid})")),
            Some(g) if g.as_bytes() != guid.as_bytes() => {
                return fail(&format!(
                    "wrong GUID {} (expected {guid}): the modelDescription.xml does not belong \
                     to this binary",
                    g.to_string_lossy()
                ))
            }
            Some(_) => {}
        }
        let resources = cstr(fmuResourceLocation).map(|s| s.to_string_lossy().into_owned());
        let path = match resources.as_deref().map(resource_path) {
            None => None,
            Some(Ok(p)) => Some(p),
            Some(Err(why)) => {
                logger.log(
                    &name,
                    fmi2Status::fmi2Warning,
                    Category::Warning,
                    &format!(
                        "fmi2Instantiate: ignoring resource location {:?} ({why})",
                        resources.as_deref().unwrap_or_default()
                    ),
                );
                None
            }
        };
        match Instance::<M>::new(name, logger, interface, path) {
            Ok(mut inst) => {
                match inst.apply_start_file() {
                    Ok(0) => {}
                    Ok(n) => {
                        inst.log_event(&format!("{n} start values from resources/{START_FILE}"))
                    }
                    Err(e) => return fail(&e),
                }
                let where_ = inst.resource_path.as_ref().map_or("none".to_owned(), |p| {
                    let kind = if p.is_dir() { "a folder" } else { "not found" };
                    format!("{}, {kind}", p.display())
                });
                inst.log_event(&format!(
                    "instantiated {} for {interface:?} (resources: {where_})",
                    info.identifier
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
                    Category::Fatal,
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

pub unsafe fn free_instance<M: FmuModel>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: c came from fmi2Instantiate (C contract) and is given back to us here.
        let inst = unsafe { Box::from_raw(c as *mut Instance<M>) };
        for s in &inst.fmu_states {
            // SAFETY: every pointer in the list came from Box::into_raw and is still owned.
            drop(unsafe { Box::from_raw(*s) });
        }
        drop(inst);
    }));
}

pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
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

pub unsafe fn setup_experiment<M: FmuModel>(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", ALLOWED_SETUP_EXPERIMENT, |inst| {
            inst.setup_experiment(
                (toleranceDefined != fmi2False).then_some(tolerance),
                startTime,
                (stopTimeDefined != fmi2False).then_some(stopTime),
            )
        })
    }
}

/// A function that takes only the instance.
pub unsafe fn simple<M: FmuModel>(
    c: fmi2Component,
    function: &'static str,
    allowed: Mask,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status, Problem>,
) -> fmi2Status {
    unsafe { with_instance::<M>(c, function, allowed, body) }
}

pub unsafe fn enter_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        simple::<M>(
            c,
            "fmi2EnterInitializationMode",
            ALLOWED_ENTER_INITIALIZATION_MODE,
            |inst| inst.enter_initialization_mode(),
        )
    }
}

pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        simple::<M>(
            c,
            "fmi2ExitInitializationMode",
            ALLOWED_EXIT_INITIALIZATION_MODE,
            |inst| inst.exit_initialization_mode(),
        )
    }
}

pub unsafe fn terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        simple::<M>(c, "fmi2Terminate", ALLOWED_TERMINATE, |inst| {
            inst.mode = ModelState::TERMINATED;
            inst.log_event("terminated");
            OK
        })
    }
}

pub unsafe fn reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        simple::<M>(c, "fmi2Reset", ALLOWED_RESET, |inst| {
            inst.reset();
            inst.log_event("reset");
            OK
        })
    }
}

pub unsafe fn get_real<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetReal", ALLOWED_GET_VALUES, |inst| {
            inst.get_real(slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?)
        })
    }
}

pub unsafe fn get_integer<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetInteger", ALLOWED_GET_VALUES, |inst| {
            inst.get_integer(slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?)
        })
    }
}

/// fmi2GetBoolean / fmi2GetString: no variables of these types.
pub unsafe fn get_none<M: FmuModel, T>(
    c: fmi2Component,
    function: &'static str,
    kind: &'static str,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut T,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, function, ALLOWED_GET_VALUES, |_| {
            slice_mut(value, nvr, "value")?;
            Instance::<M>::no_such_type(kind, slice(vr, nvr, "vr")?)
        })
    }
}

pub unsafe fn set_real<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetReal", ALLOWED_SET_REAL, |inst| {
            inst.set_real(slice(vr, nvr, "vr")?, slice(value, nvr, "value")?)
        })
    }
}

pub unsafe fn set_integer<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetInteger", ALLOWED_SET_DISCRETE, |inst| {
            inst.set_integer(slice(vr, nvr, "vr")?, slice(value, nvr, "value")?)
        })
    }
}

/// fmi2SetBoolean / fmi2SetString: no variables of these types.
pub unsafe fn set_none<M: FmuModel, T>(
    c: fmi2Component,
    function: &'static str,
    kind: &'static str,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const T,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, function, ALLOWED_SET_DISCRETE, |_| {
            slice(value, nvr, "value")?;
            Instance::<M>::no_such_type(kind, slice(vr, nvr, "vr")?)
        })
    }
}

pub unsafe fn get_fmu_state<M: FmuModel>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetFMUstate", ALLOWED_GET_FMU_STATE, |inst| {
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

pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetFMUstate", ALLOWED_SET_FMU_STATE, |inst| {
            let i = inst.owns_state(FMUstate)?;
            let s = (*inst.fmu_states[i]).clone();
            inst.restore(&s)
        })
    }
}

pub unsafe fn free_fmu_state<M: FmuModel>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2FreeFMUstate", ALLOWED_FREE_FMU_STATE, |inst| {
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

pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SerializedFMUstateSize", ALLOWED_SERIALIZE, |inst| {
            let i = inst.owns_state(FMUstate)?;
            *out_ref(size, "size")? = (*inst.fmu_states[i]).serialized_size();
            OK
        })
    }
}

pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SerializeFMUstate", ALLOWED_SERIALIZE, |inst| {
            let i = inst.owns_state(FMUstate)?;
            let bytes = (*inst.fmu_states[i]).serialize();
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

pub unsafe fn de_serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: size_t,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2DeSerializeFMUstate", ALLOWED_SERIALIZE, |inst| {
            let bytes = slice(serializedState as *const u8, size, "serializedState")?;
            let slot = out_ref(FMUstate, "FMUstate")?;
            let state = FmuState::<M>::deserialize(bytes).map_err(Problem::error)?;
            if state.interface != inst.interface {
                return Err(Problem::error(format!(
                    "the serialized FMU state is of a {:?} instance, this one is {:?}",
                    state.interface, inst.interface
                )));
            }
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

pub unsafe fn get_directional_derivative<M: FmuModel>(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: size_t,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: size_t,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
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

/// The Model Exchange functions of a Co-Simulation instance, and the reverse, are refused.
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

pub unsafe fn enter_event_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        simple::<M>(c, "fmi2EnterEventMode", ALLOWED_ENTER_EVENT_MODE, |inst| {
            require(inst, Interface::ModelExchange)?;
            inst.mode = ModelState::EVENT_MODE;
            OK
        })
    }
}

pub unsafe fn new_discrete_states<M: FmuModel>(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            "fmi2NewDiscreteStates",
            ALLOWED_NEW_DISCRETE_STATES,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                inst.new_discrete_states(out_ref(eventInfo, "fmi2eventInfo")?)
            },
        )
    }
}

pub unsafe fn enter_continuous_time_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        simple::<M>(
            c,
            "fmi2EnterContinuousTimeMode",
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
    c: fmi2Component,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            "fmi2CompletedIntegratorStep",
            ALLOWED_COMPLETED_INTEGRATOR_STEP,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                let enter = out_ref(enterEventMode, "enterEventMode")?;
                let terminate = out_ref(terminateSimulation, "terminateSimulation")?;
                *enter = fmi2False;
                *terminate = fmi2False;
                let (e, t) = inst.completed_integrator_step()?;
                *enter = e as fmi2Boolean;
                *terminate = t as fmi2Boolean;
                OK
            },
        )
    }
}

pub unsafe fn set_time<M: FmuModel>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetTime", ALLOWED_SET_TIME, |inst| {
            require(inst, Interface::ModelExchange)?;
            inst.set_time(time)
        })
    }
}

pub unsafe fn set_continuous_states<M: FmuModel>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            "fmi2SetContinuousStates",
            ALLOWED_SET_CONTINUOUS_STATES,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                inst.set_continuous_states(slice(x, nx, "x")?)
            },
        )
    }
}

pub unsafe fn get_derivatives<M: FmuModel>(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetDerivatives", ALLOWED_GET_DERIVATIVES, |inst| {
            require(inst, Interface::ModelExchange)?;
            inst.get_derivatives(slice_mut(derivatives, nx, "derivatives")?)
        })
    }
}

pub unsafe fn get_event_indicators<M: FmuModel>(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetEventIndicators",
            ALLOWED_GET_EVENT_INDICATORS,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                let z = slice_mut(eventIndicators, ni, "eventIndicators")?;
                let nz = M::info().event_indicators.len();
                if ni != nz {
                    return Err(Problem::error(format!(
                        "asked for {ni} event indicators, the model has {nz} \
                         (numberOfEventIndicators)"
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
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetContinuousStates",
            ALLOWED_GET_CONTINUOUS_STATES,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                inst.get_continuous_states(slice_mut(x, nx, "x")?)
            },
        )
    }
}

pub unsafe fn get_nominals_of_continuous_states<M: FmuModel>(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetNominalsOfContinuousStates",
            ALLOWED_GET_NOMINALS,
            |inst| {
                require(inst, Interface::ModelExchange)?;
                inst.get_nominals(slice_mut(x_nominal, nx, "x_nominal")?)
            },
        )
    }
}

pub unsafe fn set_real_input_derivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            "fmi2SetRealInputDerivatives",
            ALLOWED_SET_INPUT_DERIVATIVES,
            |inst| {
                require(inst, Interface::CoSimulation)?;
                inst.set_real_input_derivatives(
                    slice(vr, nvr, "vr")?,
                    slice(order, nvr, "order")?,
                    slice(value, nvr, "value")?,
                )
            },
        )
    }
}

pub unsafe fn get_real_output_derivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetRealOutputDerivatives",
            ALLOWED_GET_OUTPUT_DERIVATIVES,
            |inst| {
                require(inst, Interface::CoSimulation)?;
                inst.get_real_output_derivatives(
                    slice(vr, nvr, "vr")?,
                    slice(order, nvr, "order")?,
                    slice_mut(value, nvr, "value")?,
                )
            },
        )
    }
}

pub unsafe fn do_step<M: FmuModel>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2DoStep", ALLOWED_DO_STEP, |inst| {
            require(inst, Interface::CoSimulation)?;
            inst.do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}

pub unsafe fn cancel_step<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2CancelStep", ALLOWED_CANCEL_STEP, |inst| {
            require(inst, Interface::CoSimulation)?;
            Err(Problem::error(
                "there is no step to cancel: fmi2DoStep always completes before it returns \
                 (canRunAsynchronuously=\"false\")",
            ))
        })
    }
}

pub unsafe fn get_status<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetStatus", ALLOWED_GET_STATUS, |inst| {
            require(inst, Interface::CoSimulation)?;
            out_ref(value, "value")?;
            inst.get_status(s)
        })
    }
}

pub unsafe fn get_real_status<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetRealStatus", ALLOWED_GET_STATUS, |inst| {
            require(inst, Interface::CoSimulation)?;
            inst.get_real_status(s, out_ref(value, "value")?)
        })
    }
}

pub unsafe fn get_integer_status<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetIntegerStatus", ALLOWED_GET_STATUS, |inst| {
            require(inst, Interface::CoSimulation)?;
            out_ref(value, "value")?;
            Err(Problem::discard(format!(
                "status kind {s} is not an Integer status (FMI 2.0 defines none)"
            )))
        })
    }
}

pub unsafe fn get_boolean_status<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetBooleanStatus", ALLOWED_GET_STATUS, |inst| {
            require(inst, Interface::CoSimulation)?;
            inst.get_boolean_status(s, out_ref(value, "value")?)
        })
    }
}

pub unsafe fn get_string_status<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetStringStatus", ALLOWED_GET_STATUS, |inst| {
            require(inst, Interface::CoSimulation)?;
            out_ref(value, "value")?;
            Err(Problem::discard(format!(
                "status kind {s} is not available: there is never a pending step"
            )))
        })
    }
}

/// Run `f` inside the guard of instance `c` as if it were the body of an FMI function (not
/// part of FMI: lets tests prove that a panic becomes a logged `fmi2Fatal`).
#[doc(hidden)]
pub unsafe fn guarded_for_tests<M: FmuModel>(c: fmi2Component, f: impl FnOnce()) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "guarded_for_tests", ALLOWED_RESET, |_| {
            f();
            OK
        })
    }
}

/// How often an instance evaluated the derivatives and the outputs (not part of FMI; for
/// tests of the caching). `None` for NULL.
pub unsafe fn evaluation_counts<M: FmuModel>(c: fmi2Component) -> Option<(u64, u64)> {
    // SAFETY: see the module's contract.
    let inst = unsafe { (c as *const Instance<M>).as_ref() }?;
    Some((inst.cache.evaluations, inst.cache.output_evaluations))
}

/// The state (mode) of an instance (not part of FMI; for tests of the state machine).
pub unsafe fn mode_of<M: FmuModel>(c: fmi2Component) -> Option<ModelState> {
    // SAFETY: see the module's contract.
    unsafe { (c as *const Instance<M>).as_ref() }.map(|i| i.mode)
}
