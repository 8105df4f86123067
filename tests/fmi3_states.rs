//! The FMI 3.0 state machine, from its masks: the masks are compared with the states the
//! FMI 3.0 standard allows each function in (written out here from §2.3, §3.2 and §4.2), and
//! every listed function is called in every state an instance can reach: "illegal call
//! sequence" must be logged exactly when the mask excludes the state, and an fmi3Error moves
//! the instance to Terminated (FMI 3.0 has no Error state).
use origami_robot::fmi2::Mask;
use origami_robot::fmi3::state::*;
use origami_robot::fmi3::types::*;
use origami_robot::fmu::FmuModel;
use origami_robot::model::NX;
use origami_robot::robot_fmu::RobotFmu;
use std::ffi::CString;
use std::ptr::{null, null_mut};

origami_robot::fmi3_functions!(origami_robot::robot_fmu::RobotFmu);

mod common;
use common::log3::{logger, Log3};
use fmi3Status::*;

struct Inst {
    c: fmi3Instance,
    log: Box<Log3>,
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) }
    }
}

fn instance(cs: bool) -> Inst {
    let log = Box::new(Log3::default());
    let (cb, env) = logger(&log);
    let name = CString::new("states").unwrap();
    let token = CString::new(RobotFmu::info().token).unwrap();
    let c = unsafe {
        if cs {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                0,
                0,
                0,
                0,
                null(),
                0,
                env,
                cb,
                None,
            )
        } else {
            fmi3InstantiateModelExchange(name.as_ptr(), token.as_ptr(), null(), 0, 0, env, cb)
        }
    };
    assert!(!c.is_null());
    Inst { c, log }
}

/// A fresh instance brought into `state` by legal calls (Co-Simulation for Step Mode).
fn reach(state: ModelState) -> Inst {
    let i = instance(state == STEP_MODE);
    let c = i.c;
    unsafe {
        if state != ModelState::INSTANTIATED {
            assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        }
        match state {
            ModelState::INSTANTIATED | ModelState::INITIALIZATION_MODE => {}
            ModelState::FATAL => {
                assert_eq!(guarded_for_tests(c, || panic!("to Fatal")), fmi3Fatal)
            }
            _ => {
                assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
                match state {
                    ModelState::EVENT_MODE | STEP_MODE => {}
                    ModelState::CONTINUOUS_TIME_MODE => {
                        assert_eq!(fmi3EnterContinuousTimeMode(c), fmi3OK)
                    }
                    ModelState::TERMINATED => assert_eq!(fmi3Terminate(c), fmi3OK),
                    _ => unreachable!(),
                }
            }
        }
    }
    assert_eq!(unsafe { mode_of(i.c) }, Some(state));
    i
}

type Call = fn(fmi3Instance) -> fmi3Status;

fn calls() -> Vec<(&'static str, Mask, Call)> {
    vec![
        (
            "fmi3EnterInitializationMode",
            ALLOWED_ENTER_INITIALIZATION_MODE,
            |c| unsafe { fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) },
        ),
        (
            "fmi3ExitInitializationMode",
            ALLOWED_EXIT_INITIALIZATION_MODE,
            |c| unsafe { fmi3ExitInitializationMode(c) },
        ),
        ("fmi3EnterEventMode", ALLOWED_ENTER_EVENT_MODE, |c| unsafe {
            fmi3EnterEventMode(c)
        }),
        ("fmi3Terminate", ALLOWED_TERMINATE, |c| unsafe {
            fmi3Terminate(c)
        }),
        ("fmi3Reset", ALLOWED_RESET, |c| unsafe { fmi3Reset(c) }),
        ("fmi3GetFloat64", ALLOWED_GET, |c| unsafe {
            fmi3GetFloat64(c, null(), 0, null_mut(), 0)
        }),
        ("fmi3SetFloat64", ALLOWED_SET_FLOAT, |c| unsafe {
            fmi3SetFloat64(c, null(), 0, null(), 0)
        }),
        ("fmi3SetInt32", ALLOWED_SET_OTHER, |c| unsafe {
            fmi3SetInt32(c, null(), 0, null(), 0)
        }),
        ("fmi3SetBoolean", ALLOWED_SET_OTHER, |c| unsafe {
            fmi3SetBoolean(c, null(), 0, null(), 0)
        }),
        ("fmi3GetFMUState", ALLOWED_FMU_STATE, |c| unsafe {
            let mut s = null_mut();
            fmi3GetFMUState(c, &mut s)
        }),
        (
            "fmi3GetDirectionalDerivative",
            ALLOWED_DERIVATIVES,
            |c| unsafe {
                fmi3GetDirectionalDerivative(c, null(), 0, null(), 0, null(), 0, null_mut(), 0)
            },
        ),
        (
            "fmi3GetAdjointDerivative",
            ALLOWED_DERIVATIVES,
            |c| unsafe {
                fmi3GetAdjointDerivative(c, null(), 0, null(), 0, null(), 0, null_mut(), 0)
            },
        ),
        (
            "fmi3UpdateDiscreteStates",
            ALLOWED_UPDATE_DISCRETE_STATES,
            |c| unsafe {
                let (mut a, mut b, mut d, mut e, mut f, mut t) = (0, 0, 0, 0, 0, 0.0);
                fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut t)
            },
        ),
        (
            "fmi3EnterContinuousTimeMode",
            ALLOWED_ENTER_CONTINUOUS_TIME_MODE,
            |c| unsafe { fmi3EnterContinuousTimeMode(c) },
        ),
        (
            "fmi3CompletedIntegratorStep",
            ALLOWED_COMPLETED_INTEGRATOR_STEP,
            |c| unsafe {
                let (mut a, mut b) = (0, 0);
                fmi3CompletedIntegratorStep(c, 1, &mut a, &mut b)
            },
        ),
        ("fmi3SetTime", ALLOWED_SET_TIME, |c| unsafe {
            fmi3SetTime(c, 0.0)
        }),
        (
            "fmi3SetContinuousStates",
            ALLOWED_SET_CONTINUOUS_STATES,
            |c| unsafe {
                let mut x = [0.0; NX];
                fmi3GetContinuousStates(c, x.as_mut_ptr(), NX);
                fmi3SetContinuousStates(c, x.as_ptr(), NX)
            },
        ),
        (
            "fmi3GetContinuousStateDerivatives",
            ALLOWED_GET_CONTINUOUS,
            |c| unsafe {
                let mut dx = [0.0; NX];
                fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), NX)
            },
        ),
        (
            "fmi3GetNominalsOfContinuousStates",
            ALLOWED_GET_CONTINUOUS,
            |c| unsafe {
                let mut x = [0.0; NX];
                fmi3GetNominalsOfContinuousStates(c, x.as_mut_ptr(), NX)
            },
        ),
        (
            "fmi3GetEventIndicators",
            ALLOWED_GET_CONTINUOUS,
            |c| unsafe {
                let mut z = [0.0; 2];
                fmi3GetEventIndicators(c, z.as_mut_ptr(), 2)
            },
        ),
        ("fmi3EnterStepMode", ALLOWED_ENTER_STEP_MODE, |c| unsafe {
            fmi3EnterStepMode(c)
        }),
        (
            "fmi3GetOutputDerivatives",
            ALLOWED_GET_OUTPUT_DERIVATIVES,
            |c| unsafe { fmi3GetOutputDerivatives(c, null(), 0, null(), null_mut(), 0) },
        ),
        ("fmi3DoStep", ALLOWED_DO_STEP, |c| unsafe {
            let (mut a, mut b, mut d, mut t) = (0, 0, 0, 0.0);
            fmi3DoStep(c, 0.0, 1e-3, 1, &mut a, &mut b, &mut d, &mut t)
        }),
    ]
}

/// The states in which FMI 3.0 allows each function (the states this FMU can be in),
/// written from the standard's state descriptions.
fn standard(name: &str) -> &'static [&'static str] {
    const SETTABLE: &[&str] = &[
        "Instantiated",
        "InitializationMode",
        "EventMode",
        "ContinuousTimeMode",
        "StepMode",
        "Terminated",
    ];
    match name {
        "fmi3EnterInitializationMode" => &["Instantiated"],
        "fmi3ExitInitializationMode" => &["InitializationMode"],
        "fmi3EnterEventMode" => &["ContinuousTimeMode", "StepMode"],
        "fmi3Terminate" => &["EventMode", "ContinuousTimeMode", "StepMode"],
        "fmi3Reset" | "fmi3GetFloat64" | "fmi3GetFMUState" => SETTABLE,
        "fmi3SetFloat64" => &[
            "Instantiated",
            "InitializationMode",
            "EventMode",
            "ContinuousTimeMode",
            "StepMode",
        ],
        "fmi3SetInt32" | "fmi3SetBoolean" => &[
            "Instantiated",
            "InitializationMode",
            "EventMode",
            "StepMode",
        ],
        "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => &[
            "InitializationMode",
            "EventMode",
            "ContinuousTimeMode",
            "StepMode",
            "Terminated",
        ],
        "fmi3UpdateDiscreteStates" | "fmi3EnterContinuousTimeMode" | "fmi3EnterStepMode" => {
            &["EventMode"]
        }
        "fmi3CompletedIntegratorStep" | "fmi3SetContinuousStates" => &["ContinuousTimeMode"],
        "fmi3SetTime" => &["EventMode", "ContinuousTimeMode"],
        "fmi3GetContinuousStateDerivatives"
        | "fmi3GetNominalsOfContinuousStates"
        | "fmi3GetEventIndicators" => &[
            "InitializationMode",
            "EventMode",
            "ContinuousTimeMode",
            "Terminated",
        ],
        "fmi3GetOutputDerivatives" => &["StepMode", "Terminated"],
        "fmi3DoStep" => &["StepMode"],
        other => panic!("{other} is not in the table"),
    }
}

#[test]
fn every_mask_is_the_standards() {
    for (name, mask, _) in calls() {
        let mut got: Vec<&str> = STATES
            .iter()
            .filter(|s| s.is_in(mask))
            .map(|s| origami_robot::fmi3::state::name(*s))
            .collect();
        let mut expected = standard(name).to_vec();
        expected.sort();
        got.sort();
        assert_eq!(got, expected, "{name}");
    }
}

#[test]
fn every_function_is_refused_exactly_outside_its_mask() {
    let mut checked = 0;
    for (name, mask, call) in calls() {
        for state in STATES {
            let i = reach(state);
            let n_before = i.log.borrow().len();
            let status = call(i.c);
            let illegal = i.log.borrow()[n_before..]
                .iter()
                .any(|r| r.message.contains("illegal call sequence"));
            let allowed = state.is_in(mask);
            assert_eq!(
                illegal,
                !allowed,
                "{name} in {}: status {status:?}, log {:?}",
                state.name(),
                i.log.borrow()
            );
            if !allowed {
                assert!(
                    status >= fmi3Error,
                    "{name} in {}: {status:?}",
                    state.name()
                );
                if state != ModelState::FATAL {
                    // fmi3Error: to Terminated.
                    assert_eq!(
                        unsafe { mode_of(i.c) },
                        Some(ModelState::TERMINATED),
                        "{name}"
                    );
                } else {
                    assert_eq!(unsafe { mode_of(i.c) }, Some(ModelState::FATAL), "{name}");
                }
            }
            checked += 1;
        }
    }
    assert_eq!(checked, calls().len() * STATES.len());
}

/// The Model Exchange functions on a Co-Simulation instance and the reverse are refused
/// (not as an illegal call sequence: they are not part of that instance's state machine).
#[test]
fn functions_of_the_other_interface_are_refused() {
    let me = reach(ModelState::EVENT_MODE);
    assert_eq!(unsafe { fmi3EnterStepMode(me.c) }, fmi3Error);
    assert!(common::log3::logged(&me.log, "belongs to CoSimulation"));
    // Terminated is in the mask of fmi3GetContinuousStates; a terminated Co-Simulation
    // instance still has no continuous states to give.
    let cs = reach(STEP_MODE);
    assert_eq!(unsafe { fmi3Terminate(cs.c) }, fmi3OK);
    let mut x = [0.0; NX];
    assert_eq!(
        unsafe { fmi3GetContinuousStates(cs.c, x.as_mut_ptr(), NX) },
        fmi3Error
    );
    assert!(common::log3::logged(&cs.log, "belongs to ModelExchange"));
    let cs = reach(STEP_MODE);
    assert_eq!(unsafe { fmi3EnterEventMode(cs.c) }, fmi3Error);
    assert!(common::log3::logged(&cs.log, "hasEventMode"));
}

/// A whole Model Exchange life cycle with the state after each call.
#[test]
fn model_exchange_life_cycle() {
    let i = instance(false);
    let c = i.c;
    let step = |s: fmi3Status, want: ModelState| {
        assert_eq!(s, fmi3OK);
        assert_eq!(unsafe { mode_of(c) }, Some(want));
    };
    unsafe {
        step(
            fmi3EnterInitializationMode(c, 1, 1e-6, 0.0, 1, 1.0),
            ModelState::INITIALIZATION_MODE,
        );
        step(fmi3ExitInitializationMode(c), ModelState::EVENT_MODE);
        step(
            fmi3EnterContinuousTimeMode(c),
            ModelState::CONTINUOUS_TIME_MODE,
        );
        step(fmi3EnterEventMode(c), ModelState::EVENT_MODE);
        step(
            fmi3EnterContinuousTimeMode(c),
            ModelState::CONTINUOUS_TIME_MODE,
        );
        step(fmi3Terminate(c), ModelState::TERMINATED);
        step(fmi3Reset(c), ModelState::INSTANTIATED);
        step(
            fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            ModelState::INITIALIZATION_MODE,
        );
    }
    let cs = instance(true);
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(cs.c, 0, 0.0, 0.0, 0, 0.0),
            fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(cs.c), fmi3OK);
        // Without event mode, Co-Simulation goes straight to Step Mode.
        assert_eq!(mode_of(cs.c), Some(STEP_MODE));
    }
}

#[test]
fn every_fmi3_function_is_in_the_list() {
    let names = origami_robot::fmi3::FUNCTION_NAMES;
    assert_eq!(names.len(), 75);
    let mut sorted = names.to_vec();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), 75, "duplicates");
    for present in [
        "fmi3InstantiateScheduledExecution",
        "fmi3ActivateModelPartition",
        "fmi3GetAdjointDerivative",
        "fmi3GetClock",
        "fmi3EvaluateDiscreteStates",
        "fmi3GetNumberOfContinuousStates",
        "fmi3DoStep",
        "fmi3GetBinary",
        "fmi3SetShiftFraction",
    ] {
        assert!(names.contains(&present), "{present}");
    }
}

/// Scheduled Execution is not declared: its two functions exist (fmpy binds them) and refuse.
#[test]
fn scheduled_execution_refuses() {
    let log = Log3::default();
    let (cb, env) = logger(&log);
    let name = CString::new("se").unwrap();
    let token = CString::new(RobotFmu::info().token).unwrap();
    let c = unsafe {
        fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            env,
            cb,
            None,
            None,
            None,
        )
    };
    assert!(c.is_null());
    assert!(common::log3::logged(
        &log,
        "has no Scheduled Execution interface"
    ));
    let i = reach(STEP_MODE);
    assert_eq!(
        unsafe { fmi3ActivateModelPartition(i.c, 0, 0.0) },
        fmi3Error
    );
    assert!(common::log3::logged(
        &i.log,
        "no Scheduled Execution interface"
    ));
}
