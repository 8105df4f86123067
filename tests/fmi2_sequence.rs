//! The exported C functions, called directly through the rlib: call sequence, NULL and
//! zero-length arguments, GUID, logging, invalid values, domain errors, many instances,
//! FMU state and directional derivatives.
use libc::c_char;
use origami_robot::fmi2::types::*;
use std::cell::RefCell;
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};
origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);
use origami_robot::fmi2::uri::resource_path;
use origami_robot::fmu::Access;
use origami_robot::model::{idx, DriveMode, Inputs, Robot, RobotParams, NX};
use origami_robot::robot_fmu::GUID;
use origami_robot::robot_fmu::{
    derivative_vr, input_ref, sample_points, state_vr, vr_of, VARIABLES,
};

use common::alloc::{allocations, live_bytes};
use common::log::{callbacks, Log, Record};
use fmi2Status::*;

mod common;

/// An instance with its logger; freed on drop.
struct Fmu {
    c: fmi2Component,
    log: Box<Log>,
    _functions: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    fn new(name: &str) -> Fmu {
        Fmu::try_new(name, GUID, Some("file:///tmp/resources")).expect("instantiate")
    }

    fn try_new(name: &str, guid: &str, resources: Option<&str>) -> Result<Fmu, Vec<Record>> {
        let log = Box::new(RefCell::new(Vec::new()));
        let functions = Box::new(callbacks(&log));
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2ModelExchange,
                guid.as_ptr(),
                res.as_ref().map_or(null(), |r| r.as_ptr()),
                &*functions,
                fmi2False,
                fmi2True,
            )
        };
        if c.is_null() {
            Err(log.borrow().clone())
        } else {
            Ok(Fmu {
                c,
                log,
                _functions: functions,
            })
        }
    }

    fn last(&self) -> Record {
        self.log
            .borrow()
            .last()
            .cloned()
            .expect("a message was logged")
    }

    fn messages(&self) -> String {
        self.log
            .borrow()
            .iter()
            .map(|r| r.message.clone())
            .collect::<Vec<_>>()
            .join("\n")
    }

    fn setup_init(&self) {
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2OK);
        }
    }

    fn to_continuous(&self) {
        self.setup_init();
        unsafe {
            assert_eq!(fmi2ExitInitializationMode(self.c), fmi2OK);
            let mut info = fmi2EventInfo::default();
            // A report (in the log) only for a wheel the start pulls off the floor
            // (tests/lift_off.rs); the call itself returns fmi2OK.
            let n = self.log.borrow().len();
            assert_eq!(fmi2NewDiscreteStates(self.c, &mut info), fmi2OK);
            for r in &self.log.borrow()[n..] {
                assert!(
                    r.status != fmi2Warning || r.message.contains("would lift off"),
                    "{r:?}"
                );
            }
            assert_eq!(info.newDiscreteStatesNeeded, fmi2False);
            assert_eq!(fmi2EnterContinuousTimeMode(self.c), fmi2OK);
        }
    }

    fn set_real(&self, name: &str, v: f64) -> fmi2Status {
        let vr = vr_of(name).unwrap();
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }

    /// Every input of the robot from `u`.
    fn set_inputs(&self, u: &Inputs<f64>) {
        for (name, v) in [
            ("T_A", u.t_a),
            ("T_B", u.t_b),
            ("tau_A", u.tau_a),
            ("tau_B", u.tau_b),
            ("F_A", u.f_a),
            ("F_B", u.f_b),
            ("v_ref", u.v_ref),
        ] {
            assert_eq!(self.set_real(name, v), fmi2OK, "{name}");
        }
    }

    fn get_real(&self, name: &str) -> (fmi2Status, f64) {
        let vr = vr_of(name).unwrap();
        let mut v = f64::NAN;
        let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) };
        (s, v)
    }

    fn real(&self, name: &str) -> f64 {
        let (s, v) = self.get_real(name);
        assert_eq!(s, fmi2OK, "GetReal {name}: {}", self.messages());
        v
    }

    fn states(&self) -> [f64; NX] {
        let mut x = [0.0; NX];
        assert_eq!(
            unsafe { fmi2GetContinuousStates(self.c, x.as_mut_ptr(), NX) },
            fmi2OK
        );
        x
    }

    fn set_states(&self, x: &[f64; NX]) -> fmi2Status {
        unsafe { fmi2SetContinuousStates(self.c, x.as_ptr(), NX) }
    }

    fn derivatives(&self) -> (fmi2Status, [f64; NX]) {
        let mut dx = [f64::NAN; NX];
        let s = unsafe { fmi2GetDerivatives(self.c, dx.as_mut_ptr(), NX) };
        (s, dx)
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

fn default_robot() -> Robot {
    Robot::new(RobotParams::default()).unwrap()
}

#[test]
fn types_platform_and_version() {
    assert_eq!(
        unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) },
        c"default"
    );
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetVersion()) }, c"2.0");
}

#[test]
fn wrong_or_missing_guid_and_name_are_rejected() {
    let log = Fmu::try_new("a", "{00000000-1111-2222-3333-444444444444}", None)
        .err()
        .expect("wrong GUID must be refused");
    let r = log.last().expect("the refusal is logged");
    assert!(r.message.contains("wrong GUID"), "{r:?}");
    assert!(r.message.contains(GUID));
    assert_eq!(r.status, fmi2Error);
    assert_eq!(r.category, "logStatusError");
    assert!(Fmu::try_new("", GUID, None).is_err(), "empty name");
    let log = Box::new(RefCell::new(Vec::new()));
    let functions = callbacks(&log);
    unsafe {
        // NULL GUID, NULL name, Co-Simulation, and NULL callbacks: all NULL, no crash.
        let n = c"x".as_ptr();
        let g = CString::new(GUID).unwrap();
        assert!(fmi2Instantiate(n, fmi2ModelExchange, null(), null(), &functions, 0, 1).is_null());
        assert!(log
            .borrow()
            .last()
            .unwrap()
            .message
            .contains("missing GUID"));
        assert!(fmi2Instantiate(
            null(),
            fmi2ModelExchange,
            g.as_ptr(),
            null(),
            &functions,
            0,
            1
        )
        .is_null());
        // Both interfaces are served; an unknown fmuType is refused.
        let cs = fmi2Instantiate(n, fmi2CoSimulation, g.as_ptr(), null(), &functions, 0, 1);
        assert!(!cs.is_null());
        fmi2FreeInstance(cs);
        assert!(fmi2Instantiate(n, 7, g.as_ptr(), null(), &functions, 0, 1).is_null());
        assert!(log
            .borrow()
            .last()
            .unwrap()
            .message
            .contains("fmuType 7 is unknown"));
        assert!(fmi2Instantiate(
            n,
            fmi2ModelExchange,
            c"{bad}".as_ptr(),
            null(),
            null(),
            0,
            1
        )
        .is_null());
        // The right GUID with NULL callbacks and NULL resources works.
        let c = fmi2Instantiate(n, fmi2ModelExchange, g.as_ptr(), null(), null(), 0, 0);
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(
            fmi2SetTime(c, 1.0),
            fmi2Error,
            "illegal call without a logger"
        );
        fmi2FreeInstance(c);
    }
}

/// Resource locations: every accepted form names the same folder (and the FMU says that it
/// is one), a URI it cannot use is logged as a warning and ignored, NULL means none.
#[test]
fn resource_locations() {
    let dir = tempfile::Builder::new()
        .prefix("res Ünï ロボ %#-")
        .tempdir()
        .unwrap();
    let folder = dir.path().join("resources");
    std::fs::create_dir(&folder).unwrap();
    let folder_text = folder.to_str().unwrap();
    let escaped = origami_robot::master::file_uri(&folder);
    // Unescaped but for `%` itself: what importers that skip escaping send.
    let raw = format!("file://{}", folder_text.replace('%', "%25"));
    let cases: Vec<(Option<String>, String)> = vec![
        (None, "(resources: none)".into()),
        (
            Some(escaped.clone()),
            format!("(resources: {folder_text}, a folder)"),
        ),
        (
            Some(escaped.replacen("file://", "file:", 1)),
            format!("(resources: {folder_text}, a folder)"),
        ),
        (
            Some(escaped.replacen("file://", "file:////", 1)),
            format!("(resources: {folder_text}, a folder)"),
        ),
        (
            Some(escaped.replacen("file://", "file://localhost", 1)),
            format!("(resources: {folder_text}, a folder)"),
        ),
        (Some(raw), format!("(resources: {folder_text}, a folder)")),
        (
            Some("file:///no/such/dir".into()),
            "(resources: /no/such/dir, not found)".into(),
        ),
    ];
    for (uri, wanted) in cases {
        let f =
            Fmu::try_new("r", GUID, uri.as_deref()).unwrap_or_else(|l| panic!("{uri:?}: {l:?}"));
        let log = f.messages();
        assert!(log.contains(&wanted), "{uri:?}: {log}");
        assert!(!log.contains("ignoring"), "{uri:?}: {log}");
        f.setup_init();
    }
    for (uri, why) in [
        ("http://example.com/res", "not a file: URI"),
        ("file://server/share/res", "it names the host \"server\""),
        ("file:///tmp/bad%zz", "a bad percent escape"),
        ("file:///tmp/%FF", "its percent escapes are not UTF-8"),
    ] {
        let f = Fmu::try_new("r", GUID, Some(uri)).unwrap_or_else(|l| panic!("{uri:?}: {l:?}"));
        let log = f.messages();
        assert!(
            log.contains(&format!("ignoring resource location {uri:?} ({why}")),
            "{uri}: {log}"
        );
        assert!(log.contains("(resources: none)"), "{uri}: {log}");
        f.setup_init();
    }
    use std::path::Path;
    assert_eq!(
        resource_path("file:///tmp/a%20b%25c").ok().as_deref(),
        Some(Path::new("/tmp/a b%c"))
    );
    assert!(resource_path("file:///tmp/bad%zz").is_err());
}

/// fmi2SetTime past the stop time: integrators overshoot it (fmpy's CVODE does), so the FMU
/// says so once (a message logged with the status fmi2Warning; the call returns fmi2OK) and
/// then accepts it quietly.
#[test]
fn set_time_past_the_stop_time_warns_once() {
    let f = Fmu::new("stop");
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, 1.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2EnterContinuousTimeMode(f.c), fmi2OK);
        assert_eq!(fmi2SetTime(f.c, 0.9), fmi2OK);
        let n = f.log.borrow().len();
        assert_eq!(fmi2SetTime(f.c, 1.01), fmi2OK);
        assert!(
            f.last().message.contains("past the stopTime"),
            "{:?}",
            f.last()
        );
        assert_eq!(
            (f.last().status, f.last().category.as_str()),
            (fmi2Warning, "logStatusWarning")
        );
        assert_eq!(f.log.borrow().len(), n + 1);
        assert_eq!(fmi2SetTime(f.c, 1.02), fmi2OK);
        assert_eq!(f.log.borrow().len(), n + 1, "warned twice");
    }
}

#[test]
fn illegal_call_sequences_are_errors() {
    let f = Fmu::new("seq");
    unsafe {
        // Instantiated: no time, no states, no values, no terminate.
        assert_eq!(fmi2SetTime(f.c, 0.5), fmi2Error);
        let r = f.last();
        assert!(r.message.contains("illegal call sequence"), "{r:?}");
        assert!(r.message.contains("fmi2SetTime"));
        assert_eq!(r.category, "logStatusError");
        // An error leaves the instance in the Error state: only Reset/Free/getters remain.
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        let (s, _) = f.get_real("x");
        assert_eq!(s, fmi2Error, "GetReal is not allowed in Instantiated");
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        assert_eq!(fmi2Terminate(f.c), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        // Initialization Mode: derivatives through GetReal only; no states can be pushed.
        f.setup_init();
        assert!(f.real("der(v)").is_finite());
        let (s, _) = f.derivatives();
        assert_eq!(
            s, fmi2Error,
            "fmi2GetDerivatives is not allowed in Initialization Mode"
        );
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.setup_init();
        assert_eq!(f.set_states(&[0.1; NX]), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        // Event Mode: states are not set there either.
        f.setup_init();
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
        assert_eq!(f.set_states(&[0.1; NX]), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        // A meaningless tolerance is reported (it is not used), a stop before the start is an
        // error.
        assert_eq!(fmi2SetupExperiment(f.c, 1, -1.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(f.last().category, "logStatusWarning");
        assert!(
            f.last().message.contains("ignoring tolerance = -1.0"),
            "{:?}",
            f.last()
        );
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 1.0, 1, 0.5), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        // A regular run works after the reset.
        f.to_continuous();
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        let (mut enter, mut term) = (7, 7);
        assert_eq!(
            fmi2CompletedIntegratorStep(f.c, fmi2True, &mut enter, &mut term),
            fmi2OK
        );
        assert_eq!((enter, term), (fmi2False, fmi2False));
        assert_eq!(
            fmi2NewDiscreteStates(f.c, &mut fmi2EventInfo::default()),
            fmi2Error
        );
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        assert_eq!(fmi2EnterEventMode(f.c), fmi2OK);
        assert_eq!(fmi2EnterContinuousTimeMode(f.c), fmi2OK);
        assert_eq!(fmi2Terminate(f.c), fmi2OK);
        // Terminated: values can be read, nothing else.
        assert!(f.real("R_A") > 0.0);
        assert_eq!(fmi2SetTime(f.c, 1.0), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        // The NULL instance.
        assert_eq!(fmi2SetTime(null_mut(), 1.0), fmi2Error);
        assert_eq!(fmi2Reset(null_mut()), fmi2Error);
        fmi2FreeInstance(null_mut());
    }
}

#[test]
fn null_pointers_and_zero_lengths() {
    let f = Fmu::new("null");
    f.to_continuous();
    unsafe {
        assert_eq!(fmi2GetReal(f.c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(fmi2GetInteger(f.c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(fmi2GetBoolean(f.c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(fmi2GetString(f.c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(fmi2SetReal(f.c, null(), 0, null()), fmi2OK);
        // The robot has two indicators: NULL for them is an error, a wrong count too.
        assert_eq!(fmi2GetEventIndicators(f.c, null_mut(), 2), fmi2Error);
        assert_eq!(fmi2GetEventIndicators(f.c, null_mut(), 0), fmi2Error);
        assert_eq!(
            fmi2GetDirectionalDerivative(f.c, null(), 0, null(), 0, null(), null_mut()),
            fmi2OK
        );
        assert_eq!(fmi2SetDebugLogging(f.c, fmi2True, 0, null()), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(f.c, null_mut()), fmi2OK);
        // Integer, Boolean and String setters are not allowed in Continuous-Time Mode (FMI
        // 2.0 §3.2.3), even with nothing to set; in Event Mode they are.
        type Setter = unsafe extern "C" fn(
            fmi2Component,
            *const fmi2ValueReference,
            usize,
            *const libc::c_void,
        ) -> fmi2Status;
        let setters: [(&str, Setter); 3] = [
            (
                "fmi2SetInteger",
                std::mem::transmute::<*const (), Setter>(fmi2SetInteger as *const ()),
            ),
            (
                "fmi2SetBoolean",
                std::mem::transmute::<*const (), Setter>(fmi2SetBoolean as *const ()),
            ),
            (
                "fmi2SetString",
                std::mem::transmute::<*const (), Setter>(fmi2SetString as *const ()),
            ),
        ];
        for (name, set) in setters {
            assert_eq!(set(f.c, null(), 0, null()), fmi2Error, "{name}");
            assert!(f.last().message.contains("illegal call sequence"), "{name}");
            assert_eq!(fmi2Reset(f.c), fmi2OK);
            f.setup_init();
            assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
            assert_eq!(set(f.c, null(), 0, null()), fmi2OK, "{name} in Event Mode");
            assert_eq!(fmi2EnterContinuousTimeMode(f.c), fmi2OK);
        }
        // Non-zero lengths with NULL pointers are errors, not crashes.
        let vr = 0u32;
        let mut v = 0.0;
        assert_eq!(fmi2GetReal(f.c, null(), 1, &mut v), fmi2Error);
        assert!(f.last().message.contains("vr is NULL"));
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        assert_eq!(fmi2GetReal(f.c, &vr, 1, null_mut()), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        assert_eq!(fmi2GetDerivatives(f.c, null_mut(), NX), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        assert_eq!(fmi2NewDiscreteStates(f.c, null_mut()), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        let mut flag = 0;
        assert_eq!(
            fmi2CompletedIntegratorStep(f.c, 0, null_mut(), &mut flag),
            fmi2Error
        );
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        // Wrong lengths.
        let mut x = [0.0; NX + 1];
        assert_eq!(
            fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX + 1),
            fmi2Error
        );
        assert!(f.last().message.contains("9 continuous states"));
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        assert_eq!(fmi2GetEventIndicators(f.c, x.as_mut_ptr(), 1), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        // Unknown value references and wrong types.
        let bad = VARIABLES.len() as u32;
        assert_eq!(fmi2GetReal(f.c, &bad, 1, &mut v), fmi2Error);
        assert!(f.last().message.contains("unknown value reference"));
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        let b = 0u32;
        let mut i = 0;
        assert_eq!(fmi2GetBoolean(f.c, &b, 1, &mut i), fmi2Error);
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        f.to_continuous();
        let dm = vr_of("drive_mode").unwrap();
        assert_eq!(fmi2GetInteger(f.c, &dm, 1, &mut i), fmi2OK);
        assert_eq!(i, DriveMode::Torque as i32);
        assert_eq!(fmi2GetReal(f.c, &dm, 1, &mut v), fmi2Error);
    }
}

#[test]
fn percent_signs_reach_the_logger_as_an_argument() {
    let f = Fmu::new("robot%s%n%d");
    unsafe {
        let cat = c"log%s%n%x";
        let cats = [cat.as_ptr()];
        assert_eq!(
            fmi2SetDebugLogging(f.c, fmi2True, 1, cats.as_ptr()),
            fmi2Error
        );
    }
    let r = f.last();
    assert_eq!(r.format, "%s");
    assert!(r.message.contains("\"log%s%n%x\""), "{r:?}");
    assert_eq!(r.category, "logStatusError");
    // Every message so far used "%s" and a real category.
    for r in f.log.borrow().iter() {
        assert_eq!(r.format, "%s");
        assert!(r.category.starts_with("log"), "{r:?}");
    }
    // A NULL category entry is refused.
    let g = Fmu::new("g");
    unsafe {
        let cats = [null::<c_char>()];
        assert_eq!(
            fmi2SetDebugLogging(g.c, fmi2True, 1, cats.as_ptr()),
            fmi2Error
        );
        let ok = [c"logEvents".as_ptr()];
        assert_eq!(fmi2Reset(g.c), fmi2OK);
        assert_eq!(fmi2SetDebugLogging(g.c, fmi2False, 1, ok.as_ptr()), fmi2OK);
    }
    // With logEvents off, mode changes are not logged; errors still are.
    let n = g.log.borrow().len();
    g.setup_init();
    assert_eq!(g.log.borrow().len(), n);
}

#[test]
fn nan_and_invalid_values_are_rejected_by_name() {
    let f = Fmu::new("nan");
    assert_eq!(f.set_real("T_A", f64::NAN), fmi2Error);
    assert!(f.last().message.contains("T_A"), "{:?}", f.last());
    assert!(f.last().message.contains("NaN"));
    assert_eq!(f.real("T_A"), 288.0, "the rejected value is not stored");
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    assert_eq!(f.set_real("xi", f64::INFINITY), fmi2Error);
    assert!(f.last().message.contains("xi"));
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    // Physically invalid parameters are refused by Robot::new, with the parameter's name.
    assert_eq!(f.set_real("m_W", -1.0), fmi2Error);
    assert!(f.last().message.contains("m_W"), "{:?}", f.last());
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    assert_eq!(f.set_real("lambda", 2.0), fmi2Error);
    assert!(f.last().message.contains("lambda"));
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    // Enumeration out of range.
    let dm = vr_of("drive_mode").unwrap();
    unsafe { assert_eq!(fmi2SetInteger(f.c, &dm, 1, &3), fmi2Error) };
    assert!(f.last().message.contains("drive_mode"));
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    // States and inputs in Continuous-Time Mode.
    f.to_continuous();
    let mut x = f.states();
    x[idx::V] = f64::NAN;
    assert_eq!(f.set_states(&x), fmi2Error);
    assert!(f.last().message.contains("state v"), "{:?}", f.last());
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    f.to_continuous();
    assert_eq!(f.set_real("tau_B", f64::NEG_INFINITY), fmi2Error);
    assert!(f.last().message.contains("tau_B"));
    // Calculated variables cannot be set.
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    assert_eq!(f.set_real("E_kin", 1.0), fmi2Error);
    assert_eq!(f.set_real("R_open", 1.0), fmi2Error);
}

#[test]
fn invalid_inputs_hold_keeps_the_previous_value_and_reports_it() {
    let policy = vr_of("invalid_inputs").unwrap();
    let f = Fmu::new("hold");
    // The default refuses a 0 K temperature: an error that changes nothing.
    f.setup_init();
    assert_eq!(f.set_real("T_A", 0.0), fmi2Error);
    assert!(f.last().message.contains("T_A = 0"), "{:?}", f.last());
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    unsafe { assert_eq!(fmi2SetInteger(f.c, &policy, 1, &3), fmi2Error) };
    assert!(
        f.last().message.contains("1 = refuse, 2 = hold"),
        "{:?}",
        f.last()
    );
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    unsafe { assert_eq!(fmi2SetInteger(f.c, &policy, 1, &2), fmi2OK) };
    f.setup_init();
    let warnings = |f: &Fmu| {
        f.log
            .borrow()
            .iter()
            .filter(|r| r.status == fmi2Warning)
            .count()
    };
    // Outside the declared range (200 .. 500 K) and not a number: held, reported, fmi2OK.
    for bad in [0.0, -1.0, f64::NAN] {
        let before = warnings(&f);
        assert_eq!(f.set_real("T_A", bad), fmi2OK, "T_A = {bad}");
        assert_eq!(
            f.real("T_A"),
            288.0,
            "T_A = {bad} is held at the start value"
        );
        assert_eq!(warnings(&f), before + 1, "one warning per held value");
        let m = f.last().message;
        assert!(m.contains("T_A") && m.contains("keeps 288.0 K"), "{m}");
    }
    // A usable value is taken; a later unusable one keeps it.
    assert_eq!(f.set_real("T_A", 330.0), fmi2OK);
    assert_eq!(f.set_real("T_A", 0.0), fmi2OK);
    assert!(f.last().message.contains("keeps 330.0 K"), "{:?}", f.last());
    assert_eq!(f.real("T_A"), 330.0);
    // In one call: the usable values are taken, only the unusable one is held; parameters
    // and states in the same call are set, and an unusable parameter is still an error.
    let vrs = [
        vr_of("T_A").unwrap(),
        vr_of("T_B").unwrap(),
        vr_of("xi").unwrap(),
    ];
    let vals = [f64::INFINITY, 301.0, 2.5];
    assert_eq!(
        unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 3, vals.as_ptr()) },
        fmi2OK
    );
    assert_eq!(
        (f.real("T_A"), f.real("T_B"), f.real("xi")),
        (330.0, 301.0, 2.5)
    );
    assert_eq!(f.set_real("xi", f64::NAN), fmi2Error);
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    unsafe { assert_eq!(fmi2SetInteger(f.c, &policy, 1, &2), fmi2OK) };
    // In Continuous-Time Mode the derivatives after a held value are those of the held inputs.
    let reference = Fmu::new("reference");
    for g in [&f, &reference] {
        assert_eq!(g.set_real("T_B", 340.0), fmi2OK);
        g.to_continuous();
    }
    let (_, dx_before) = f.derivatives();
    assert_eq!(f.set_real("T_B", -3.0), fmi2OK);
    assert_eq!(f.set_real("tau_A", 0.25), fmi2OK);
    assert_eq!(reference.set_real("tau_A", 0.25), fmi2OK);
    let (s, dx) = f.derivatives();
    let (s_ref, dx_ref) = reference.derivatives();
    assert_eq!((s, s_ref), (fmi2OK, fmi2OK));
    assert_eq!(dx, dx_ref, "held T_B = 340 K, then tau_A taken");
    assert_ne!(dx, dx_before, "tau_A was taken");
    assert_eq!(f.real("T_B"), 340.0);
}

#[test]
fn parameters_only_before_initialization_ends_and_states_keep_their_start() {
    let f = Fmu::new("par");
    let x0 = default_robot().default_state().unwrap();
    let l1_0 = RobotParams::default().sma.l1_0;
    assert_eq!(f.set_real("L1_0", l1_0 * 1.01), fmi2OK);
    assert_eq!(f.set_real("m_G", 0.2), fmi2OK);
    f.setup_init();
    assert_eq!(
        f.set_real("d", 0.3),
        fmi2OK,
        "allowed in Initialization Mode"
    );
    assert_eq!(
        f.states(),
        x0,
        "setting parameters does not move the start state"
    );
    assert_eq!(f.real("m_t"), 0.2 + 2.0 * RobotParams::default().wheel.m_w);
    assert_eq!(f.real("L1_0"), l1_0 * 1.01);
    unsafe { assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK) };
    assert_eq!(f.set_real("m_G", 0.3), fmi2Error);
    assert!(
        f.last().message.contains("m_G cannot be set"),
        "{:?}",
        f.last()
    );
    assert_eq!(f.real("m_G"), 0.2);
    // Inputs can be set in Event and Continuous-Time Mode.
    unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
    f.to_continuous();
    assert_eq!(f.set_real("T_A", 330.0), fmi2OK);
    assert_eq!(f.real("T_A"), 330.0);
    // Calculated parameters follow the model.
    let r = default_robot();
    assert_eq!(f.real("R_closed"), r.cell().r_closed);
    assert_eq!(f.real("R_open"), r.cell().r_open);
    assert_eq!(f.real("k_E"), r.wheel().bias.k);
    let p = RobotParams::default();
    let ta = p.sma.t_m + p.sma.c2 * p.sma.c2 / (4.0 * p.sma.c1 * p.sma.c3);
    assert!((f.real("T_A_austenite") - ta).abs() < 1e-9 * ta);
}

/// With the built-in soil force on, the derivatives at a new time are the model's with
/// F_i(t) = delta1 sin(omega1 t + rho) + delta2_i sin(omega2 t + rho) added to the inputs,
/// bit for bit, and fmi2SetTime alone makes the FMU evaluate again.
#[test]
fn the_built_in_soil_force_follows_fmi2_set_time() {
    let robot = default_robot();
    let pts = sample_points(&robot, 1, 7);
    let (x, u) = pts[0];
    // Either harmonic alone turns the force on.
    for (d1, d2a, d2b, rho) in [
        (10.0, 0.0, 0.0, 0.3),
        (0.0, 0.5, 1.5, 0.0),
        (10.0, 0.5, 1.5, 0.3),
    ] {
        let f = Fmu::new("forced");
        for (name, v) in [
            ("delta1", d1),
            ("delta2_A", d2a),
            ("delta2_B", d2b),
            ("rho", rho),
        ] {
            assert_eq!(f.set_real(name, v), fmi2OK);
        }
        f.to_continuous();
        assert_eq!(f.set_states(&x), fmi2OK);
        f.set_inputs(&u);
        let mut last = None;
        for t in [0.0, 0.25, 0.2500001] {
            unsafe { assert_eq!(fmi2SetTime(f.c, t), fmi2OK) };
            let (e0, _) = unsafe { evaluation_counts(f.c) }.unwrap();
            let (s, dx) = f.derivatives();
            assert_eq!(s, fmi2OK);
            assert_eq!(
                unsafe { evaluation_counts(f.c) }.unwrap().0,
                e0 + 1,
                "t = {t}"
            );
            let (s1, s2) = ((200.0 * t + rho).sin(), (300.0 * t + rho).sin());
            let mut forced = u;
            forced.f_a += d1 * s1 + d2a * s2;
            forced.f_b += d1 * s1 + d2b * s2;
            let mut expected = [0.0; NX];
            robot.derivatives(&x, &forced, &mut expected).unwrap();
            assert_eq!(
                dx, expected,
                "t = {t}, delta1 = {d1}, delta2 = {d2a}, {d2b}"
            );
            assert_ne!(Some(dx), last, "the force changed between the times");
            last = Some(dx);
        }
    }
}

#[test]
fn derivatives_and_outputs_match_the_model_and_are_cached() {
    let f = Fmu::new("cache");
    let robot = default_robot();
    f.to_continuous();
    let (_, _) = unsafe { evaluation_counts(f.c) }.unwrap();
    let pts = sample_points(&robot, 1, 5);
    let (x, u) = pts[0];
    assert_eq!(f.set_states(&x), fmi2OK);
    f.set_inputs(&u);
    let (e0, o0) = unsafe { evaluation_counts(f.c) }.unwrap();
    let (s, dx) = f.derivatives();
    assert_eq!(s, fmi2OK);
    let mut expected = [0.0; NX];
    robot.derivatives(&x, &u, &mut expected).unwrap();
    assert_eq!(dx, expected, "bit-identical to Robot::derivatives");
    // Again, and through GetReal: no new evaluation.
    let (_, dx2) = f.derivatives();
    assert_eq!(dx2, dx);
    assert_eq!(f.real("der(v)"), dx[idx::V]);
    unsafe { assert_eq!(fmi2SetTime(f.c, 0.25), fmi2OK) };
    f.derivatives();
    assert_eq!(unsafe { evaluation_counts(f.c) }.unwrap().0, e0 + 1);
    // Outputs: computed once for many reads.
    let out = robot.outputs(&x, &u).unwrap();
    assert_eq!(f.real("theta"), out.theta);
    assert_eq!(f.real("E_total"), out.e_kin + out.e_pot);
    assert_eq!(f.real("y_contact_B"), out.contact_b[1]);
    assert_eq!(f.real("P_diss"), out.p_diss);
    assert_eq!(f.real("tau_A_applied"), out.tau_a);
    assert_eq!(unsafe { evaluation_counts(f.c) }.unwrap().1, o0 + 1);
    // Setting the same values again keeps the cache.
    assert_eq!(f.set_states(&x), fmi2OK);
    assert_eq!(f.set_real("T_A", u.t_a), fmi2OK);
    assert_eq!(f.derivatives().1, dx);
    assert_eq!(f.real("theta"), out.theta);
    assert_eq!(unsafe { evaluation_counts(f.c) }.unwrap(), (e0 + 1, o0 + 1));
    // A changed input invalidates.
    assert_eq!(f.set_real("F_A", u.f_a + 0.5), fmi2OK);
    assert_ne!(f.derivatives().1, dx);
    assert_eq!(f.set_real("F_A", u.f_a), fmi2OK);
    assert_eq!(f.derivatives().1, dx);
    assert_eq!(unsafe { evaluation_counts(f.c) }.unwrap().0, e0 + 3);
    // A new state invalidates.
    let mut x2 = x;
    x2[idx::V] += 0.1;
    assert_eq!(f.set_states(&x2), fmi2OK);
    let (_, dx3) = f.derivatives();
    assert_ne!(dx3, dx);
    assert_eq!(unsafe { evaluation_counts(f.c) }.unwrap().0, e0 + 4);
    // Every output variable in the table is served.
    for (vr, v) in VARIABLES.iter().enumerate() {
        if !v.is_integer() {
            let mut val = f64::NAN;
            let vr = vr as u32;
            assert_eq!(
                unsafe { fmi2GetReal(f.c, &vr, 1, &mut val) },
                fmi2OK,
                "{}",
                v.name
            );
            assert!(val.is_finite(), "{}", v.name);
        }
    }
}

#[test]
fn out_of_domain_state_is_a_discard() {
    let f = Fmu::new("domain");
    f.to_continuous();
    let r_open = f.real("R_open");
    let good = f.states();
    let mut x = good;
    x[idx::R_A] = r_open + 0.01;
    assert_eq!(f.set_states(&x), fmi2OK);
    let (s, _) = f.derivatives();
    assert_eq!(s, fmi2Discard);
    let r = f.last();
    assert_eq!(r.status, fmi2Discard);
    assert_eq!(r.category, "logStatusDiscard");
    assert!(r.message.contains("R_A"), "{r:?}");
    assert_eq!(f.get_real("der(v)").0, fmi2Discard);
    assert_eq!(f.get_real("E_kin").0, fmi2Discard);
    assert_eq!(f.get_real("x").0, fmi2OK, "states stay readable");
    // Discard does not end the run: a valid state works again.
    assert_eq!(f.set_states(&good), fmi2OK);
    assert_eq!(f.derivatives().0, fmi2OK);
    x[idx::R_B] = f.real("R_closed");
    x[idx::R_A] = good[idx::R_A];
    assert_eq!(f.set_states(&x), fmi2OK);
    assert_eq!(f.derivatives().0, fmi2Discard);
    assert!(f.last().message.contains("R_B"));
}

/// Finite states and inputs whose derivatives overflow (a speed of 1e200 m/s squares to
/// infinity in the accelerations) give fmi2Discard naming the first derivative that is not
/// finite, never fmi2OK with an infinity or a NaN.
#[test]
fn derivatives_that_overflow_are_a_discard_naming_the_first() {
    let f = Fmu::new("overflow");
    f.to_continuous();
    let mut x = f.states();
    x[idx::V] = 1e200;
    assert_eq!(f.set_states(&x), fmi2OK);
    // Which derivatives the model makes non-finite there (the FMU's default inputs).
    let mut dx = [0.0; NX];
    let _ = default_robot().derivatives_unchecked(&x, &Inputs::default(), &mut dx);
    let first = dx.iter().position(|v| !v.is_finite());
    let first = first.expect("a speed of 1e200 m/s overflows some derivative");
    let states = [
        "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
    ];
    let name = format!("der({})", states[first]);
    let (s, _) = f.derivatives();
    assert_eq!(s, fmi2Discard);
    let r = f.last();
    assert_eq!(r.status, fmi2Discard);
    assert!(
        r.message.contains(&format!("{name} is not finite")),
        "{r:?}"
    );
    assert_eq!(f.get_real(&name).0, fmi2Discard);
}

#[test]
fn many_instantiate_free_cycles_do_not_leak() {
    // Bytes this thread holds, from the counting allocator: exact, and blind to what tests
    // running in parallel allocate (the process's RSS is not).
    let guid = CString::new(GUID).unwrap();
    let cycle = |i: usize| unsafe {
        let name = CString::new(format!("cycle{i}")).unwrap();
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2ModelExchange,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        let mut s = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2OK);
        if i % 2 == 0 {
            assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2OK);
        } // else: freed with the instance
        fmi2FreeInstance(c);
    };
    cycle(0);
    let before = live_bytes();
    for i in 0..3000 {
        cycle(i);
    }
    let after = live_bytes();
    assert_eq!(
        after,
        before,
        "3000 instantiate/free cycles kept {} bytes",
        after - before
    );
}

#[test]
fn two_instances_are_independent() {
    let a = Fmu::new("A");
    let b = Fmu::new("B");
    let dm = vr_of("drive_mode").unwrap();
    unsafe {
        assert_eq!(
            fmi2SetInteger(b.c, &dm, 1, &(DriveMode::Speed as i32)),
            fmi2OK
        )
    };
    assert_eq!(a.set_real("tau_A", 0.01), fmi2OK);
    a.to_continuous();
    b.to_continuous();
    let robot_b = Robot::new(RobotParams {
        drive_mode: DriveMode::Speed,
        ..RobotParams::default()
    })
    .unwrap();
    let x0 = robot_b.default_state().unwrap();
    let (_, da) = a.derivatives();
    let (_, db) = b.derivatives();
    let mut eb = [0.0; NX];
    robot_b
        .derivatives(&x0, &Inputs::default(), &mut eb)
        .unwrap();
    assert_eq!(db, eb);
    assert_ne!(da, db);
    unsafe { fmi2Terminate(a.c) };
    assert_eq!(b.derivatives().1, eb, "B unaffected by A's termination");
}

/// Explicit Euler through the C API; returns the state after every step.
fn euler(f: &Fmu, t0: f64, h: f64, n: usize) -> Vec<[f64; NX]> {
    let mut out = Vec::new();
    let mut t = t0;
    for _ in 0..n {
        let x = f.states();
        let (s, dx) = f.derivatives();
        assert_eq!(s, fmi2OK, "{}", f.messages());
        let next: [f64; NX] = std::array::from_fn(|i| x[i] + h * dx[i]);
        t += h;
        unsafe { assert_eq!(fmi2SetTime(f.c, t), fmi2OK) };
        assert_eq!(f.set_states(&next), fmi2OK);
        out.push(next);
    }
    out
}

#[test]
fn fmu_state_round_trip_is_bit_exact_and_blobs_are_validated() {
    let f = Fmu::new("state");
    let dm = vr_of("drive_mode").unwrap();
    unsafe {
        assert_eq!(
            fmi2SetInteger(f.c, &dm, 1, &(DriveMode::Speed as i32)),
            fmi2OK
        )
    };
    assert_eq!(f.set_real("T_A", 300.0), fmi2OK);
    f.to_continuous();
    euler(&f, 0.0, 1e-4, 500);
    let mut saved = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(f.c, &mut saved), fmi2OK) };
    assert!(!saved.is_null());
    let t_saved = 0.05;
    let h = 1e-4;
    let first = euler(&f, t_saved, h, 2000);
    assert_eq!(f.set_real("v_ref", -1.0), fmi2OK);
    euler(&f, 0.25, h, 10);
    // Restore: same trajectory, bit for bit, including the input values.
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, saved), fmi2OK) };
    assert_eq!(f.real("v_ref"), 2.0);
    let again = euler(&f, t_saved, h, 2000);
    assert_ne!(first[0], first[1999], "the robot moves");
    assert_eq!(first, again);
    // Serialize, then restore into a fresh instance.
    let mut size = 0;
    unsafe { assert_eq!(fmi2SerializedFMUstateSize(f.c, saved, &mut size), fmi2OK) };
    let mut blob = vec![0 as c_char; size];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(f.c, saved, blob.as_mut_ptr(), size),
            fmi2OK
        );
        assert_eq!(
            fmi2SerializeFMUstate(f.c, saved, blob.as_mut_ptr(), size - 1),
            fmi2Error
        );
        assert_eq!(fmi2Reset(f.c), fmi2OK);
    }
    let g = Fmu::new("restored");
    let mut s2 = null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(g.c, blob.as_ptr(), size, &mut s2),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(g.c, s2), fmi2OK);
    }
    assert_eq!(g.real("T_A"), 300.0);
    let mut i = 0;
    unsafe { assert_eq!(fmi2GetInteger(g.c, &dm, 1, &mut i), fmi2OK) };
    assert_eq!(i, DriveMode::Speed as i32);
    assert_eq!(
        euler(&g, t_saved, h, 2000),
        first,
        "restored in another instance"
    );
    // An FMU state is the way back from an error (a NaN input puts g into Error).
    assert_eq!(g.set_real("T_B", f64::NAN), fmi2Error);
    unsafe {
        // The standard allows taking a state in Error; restoring it restores the Error.
        let mut s3 = null_mut();
        assert_eq!(fmi2GetFMUstate(g.c, &mut s3), fmi2OK, "in Error");
        assert_eq!(fmi2SetFMUstate(g.c, s2), fmi2OK);
        assert_eq!(fmi2SetFMUstate(g.c, s3), fmi2OK);
        assert_eq!(mode_of(g.c), Some(origami_robot::fmi2::ModelState::ERROR));
        assert_eq!(fmi2SetFMUstate(g.c, s2), fmi2OK);
    }
    assert_eq!(euler(&g, t_saved, h, 2000), first, "recovered from Error");
    // Corrupted, truncated and foreign blobs are refused.
    let try_blob = |b: &[c_char]| {
        let h = Fmu::new("foreign");
        let mut s = null_mut();
        let st = unsafe { fmi2DeSerializeFMUstate(h.c, b.as_ptr(), b.len(), &mut s) };
        (st, s.is_null(), h.last().message)
    };
    for pos in [0, 9, 13, 30, 60, size / 2, size - 1] {
        let mut bad = blob.clone();
        bad[pos] ^= 0x10;
        let (st, null_state, msg) = try_blob(&bad);
        assert_eq!(st, fmi2Error, "flipped byte {pos} accepted");
        assert!(null_state);
        assert!(!msg.is_empty());
    }
    let (st, _, msg) = try_blob(&blob[..size - 5]);
    assert_eq!(st, fmi2Error);
    assert!(msg.contains("bytes") || msg.contains("truncated"), "{msg}");
    let garbage: Vec<c_char> = (0..size).map(|i| (i * 7 + 3) as c_char).collect();
    let (st, _, msg) = try_blob(&garbage);
    assert_eq!(st, fmi2Error);
    assert!(msg.contains("magic"), "{msg}");
    let (st, _, _) = try_blob(&[]);
    assert_eq!(st, fmi2Error);
    // GetFMUstate on an existing state updates it in place.
    unsafe {
        let mut st = null_mut();
        assert_eq!(fmi2GetFMUstate(g.c, &mut st), fmi2OK);
        let first_ptr = st;
        let before = g.states();
        euler(&g, 0.5, h, 10);
        let later = g.states();
        assert_eq!(fmi2GetFMUstate(g.c, &mut st), fmi2OK);
        assert_eq!(st, first_ptr, "updated in place");
        euler(&g, 0.6, h, 10);
        assert_eq!(fmi2SetFMUstate(g.c, st), fmi2OK);
        assert_eq!(g.states(), later);
        assert_ne!(later, before);
        assert_eq!(fmi2FreeFMUstate(g.c, &mut st), fmi2OK);
    }
    // Freeing: the pointer is cleared, and a freed or foreign state is refused.
    unsafe {
        let stale = saved;
        assert_eq!(fmi2FreeFMUstate(f.c, &mut saved), fmi2OK);
        assert!(saved.is_null());
        f.to_continuous();
        assert_eq!(fmi2SetFMUstate(f.c, stale), fmi2Error);
        assert!(f.last().message.contains("not an FMU state"));
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        assert_eq!(
            fmi2SetFMUstate(f.c, s2),
            fmi2Error,
            "state of another instance"
        );
    }
}

/// All knowns (states, inputs) and all unknowns with exact derivatives.
fn knowns_and_unknowns() -> (Vec<u32>, Vec<u32>) {
    let mut knowns = Vec::new();
    let mut unknowns = Vec::new();
    for (vr, v) in VARIABLES.iter().enumerate() {
        match v.access {
            Access::State(_) => {
                knowns.push(vr as u32);
                unknowns.push(vr as u32);
            }
            Access::Input(_) => knowns.push(vr as u32),
            Access::Derivative(_) | Access::Output { .. } => unknowns.push(vr as u32),
            _ => {}
        }
    }
    (knowns, unknowns)
}

fn values(f: &Fmu, vrs: &[u32]) -> Vec<f64> {
    let mut out = vec![0.0; vrs.len()];
    assert_eq!(
        unsafe { fmi2GetReal(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
        fmi2OK,
        "{}",
        f.messages()
    );
    out
}

fn set_values(f: &Fmu, vrs: &[u32], v: &[f64]) {
    for (&vr, &x) in vrs.iter().zip(v) {
        match VARIABLES[vr as usize].access {
            Access::State(i) => {
                let mut s = f.states();
                s[i] = x;
                assert_eq!(f.set_states(&s), fmi2OK);
            }
            _ => assert_eq!(unsafe { fmi2SetReal(f.c, &vr, 1, &x) }, fmi2OK),
        }
    }
}

#[test]
fn directional_derivatives_match_central_differences() {
    let (knowns, unknowns) = knowns_and_unknowns();
    let mut checked = 0;
    for mode in [DriveMode::Torque, DriveMode::Speed] {
        let robot = Robot::new(RobotParams {
            drive_mode: mode,
            ..RobotParams::default()
        })
        .unwrap();
        for (x, u) in sample_points(&robot, 3, 99 + mode as u64) {
            let f = Fmu::new("jac");
            let dm = vr_of("drive_mode").unwrap();
            unsafe { assert_eq!(fmi2SetInteger(f.c, &dm, 1, &(mode as i32)), fmi2OK) };
            f.to_continuous();
            let mut base: Vec<f64> = x.to_vec();
            base.extend((0..7).map(|i| *input_ref(&u, i)));
            // knowns are the 7 inputs (vr 0..7) and 9 states; order them as in `knowns`.
            let known_value = |vr: u32| match VARIABLES[vr as usize].access {
                Access::State(i) => base[i],
                Access::Input(i) => base[NX + i],
                _ => unreachable!(),
            };
            let at: Vec<f64> = knowns.iter().map(|&k| known_value(k)).collect();
            set_values(&f, &knowns, &at);
            for (k, &kvr) in knowns.iter().enumerate() {
                let mut seed = vec![0.0; knowns.len()];
                seed[k] = 1.0;
                let mut dd = vec![f64::NAN; unknowns.len()];
                let st = unsafe {
                    fmi2GetDirectionalDerivative(
                        f.c,
                        unknowns.as_ptr(),
                        unknowns.len(),
                        knowns.as_ptr(),
                        knowns.len(),
                        seed.as_ptr(),
                        dd.as_mut_ptr(),
                    )
                };
                assert_eq!(st, fmi2OK, "{}", f.messages());
                let h = 1e-6 * at[k].abs().max(1.0);
                let mut plus = at.clone();
                plus[k] += h;
                set_values(&f, &knowns, &plus);
                let fp = values(&f, &unknowns);
                let mut minus = at.clone();
                minus[k] -= h;
                set_values(&f, &knowns, &minus);
                let fm = values(&f, &unknowns);
                set_values(&f, &knowns, &at);
                for (j, &uvr) in unknowns.iter().enumerate() {
                    let fd = (fp[j] - fm[j]) / (2.0 * h);
                    // Truncation error O(h^2) plus rounding of the values over 2 h.
                    let noise = 1e-13 * fp[j].abs().max(fm[j].abs()) / h;
                    let tol = 2e-5 * fd.abs().max(dd[j].abs()) + noise + 1e-12;
                    assert!(
                        (fd - dd[j]).abs() <= tol,
                        "{mode:?}: d {} / d {}: exact {} vs central difference {}",
                        VARIABLES[uvr as usize].name,
                        VARIABLES[kvr as usize].name,
                        dd[j],
                        fd
                    );
                    checked += 1;
                }
            }
            // Unsupported unknowns and knowns are errors with a message.
            let m_t = vr_of("m_t").unwrap();
            let mut out = 0.0;
            let st = unsafe {
                fmi2GetDirectionalDerivative(f.c, &m_t, 1, &knowns[0], 1, &1.0, &mut out)
            };
            assert_eq!(st, fmi2Error);
            assert!(f.last().message.contains("m_t"));
            unsafe { assert_eq!(fmi2Reset(f.c), fmi2OK) };
            f.to_continuous();
            let xi = vr_of("xi").unwrap();
            let dv = derivative_vr(idx::V);
            let st = unsafe { fmi2GetDirectionalDerivative(f.c, &dv, 1, &xi, 1, &1.0, &mut out) };
            assert_eq!(st, fmi2Error);
            assert!(f.last().message.contains("xi"));
        }
    }
    assert!(checked > 1000);
    // States as unknowns map trivially (and non-square calls work here).
    let f = Fmu::new("trivial");
    f.to_continuous();
    let (xs, xr) = (state_vr(idx::R_A), state_vr(idx::PHI));
    let mut out = [f64::NAN; 2];
    let ks = [xs, vr_of("T_A").unwrap()];
    let st = unsafe {
        fmi2GetDirectionalDerivative(
            f.c,
            [xs, xr].as_ptr(),
            2,
            ks.as_ptr(),
            2,
            [2.5, 1.0].as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(st, fmi2OK);
    assert_eq!(out, [2.5, 0.0]);
}

#[test]
fn a_panic_becomes_a_logged_fatal_and_only_free_remains() {
    let f = Fmu::new("panic");
    f.to_continuous();
    let st = unsafe { guarded_for_tests(f.c, || panic!("boom %s%n")) };
    assert_eq!(st, fmi2Fatal);
    let r = f.last();
    assert_eq!(r.status, fmi2Fatal);
    assert_eq!(r.category, "logStatusFatal");
    assert_eq!(r.format, "%s");
    assert!(r.message.contains("boom %s%n"), "{r:?}");
    // Fatal: everything but fmi2FreeInstance is refused.
    unsafe {
        assert_eq!(fmi2Reset(f.c), fmi2Error);
        assert_eq!(
            fmi2GetContinuousStates(f.c, [0.0; NX].as_mut_ptr(), NX),
            fmi2Error
        );
        assert_eq!(fmi2SetDebugLogging(f.c, fmi2True, 0, null()), fmi2Error);
    }
    assert!(f.last().message.contains("illegal call sequence"));
    assert!(f.last().message.contains("Fatal"));
    // Dropping `f` calls fmi2FreeInstance, which is allowed.
}

#[test]
fn the_integration_hot_path_does_not_allocate() {
    let f = Fmu::new("alloc");
    f.to_continuous();
    let mut x = f.states();
    let vr_tau = vr_of("tau_A").unwrap();
    let vr_der = derivative_vr(idx::V);
    let unknowns: Vec<u32> = (0..NX).map(derivative_vr).collect();
    let knowns: Vec<u32> = (0..NX).map(state_vr).collect();
    let seed = [1.0; NX];
    let mut dd = [0.0; NX];
    let mut dx = [0.0; NX];
    let mut v = 0.0;
    let mut z = [0.0; 2];
    let before = allocations();
    for i in 0..100 {
        x[idx::V] = 1e-3 * i as f64;
        let tau = 1e-4 * i as f64;
        unsafe {
            assert_eq!(fmi2SetTime(f.c, i as f64 * 1e-3), fmi2OK);
            assert_eq!(fmi2SetReal(f.c, &vr_tau, 1, &tau), fmi2OK);
            assert_eq!(fmi2SetContinuousStates(f.c, x.as_ptr(), NX), fmi2OK);
            assert_eq!(fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX), fmi2OK);
            assert_eq!(fmi2GetReal(f.c, &vr_der, 1, &mut v), fmi2OK);
            // The normal forces (computed once per point: CompletedIntegratorStep reuses
            // them for its lift-off check).
            assert_eq!(fmi2GetEventIndicators(f.c, z.as_mut_ptr(), 2), fmi2OK);
            assert!(z[0] > 0.0 && z[1] > 0.0, "{z:?}");
            let (mut a, mut b) = (0, 0);
            assert_eq!(fmi2CompletedIntegratorStep(f.c, 1, &mut a, &mut b), fmi2OK);
            assert_eq!(
                fmi2GetDirectionalDerivative(
                    f.c,
                    unknowns.as_ptr(),
                    NX,
                    knowns.as_ptr(),
                    NX,
                    seed.as_ptr(),
                    dd.as_mut_ptr()
                ),
                fmi2OK
            );
        }
        assert_eq!(v, dx[idx::V]);
    }
    assert_eq!(
        allocations() - before,
        0,
        "heap allocations on the hot path"
    );
}

#[test]
fn instances_on_several_threads_do_not_interfere() {
    // Reference: one instance, alone.
    let reference = {
        let f = Fmu::new("ref");
        assert_eq!(f.set_real("T_A", 305.0), fmi2OK);
        f.to_continuous();
        euler(&f, 0.0, 1e-4, 500)
    };
    let handles: Vec<_> = (0..4)
        .map(|k| {
            std::thread::spawn(move || {
                let f = Fmu::new(&format!("thread{k}"));
                // Different inputs on the other threads, the same on thread 0.
                let t_a = if k == 0 { 305.0 } else { 290.0 + k as f64 };
                assert_eq!(f.set_real("T_A", t_a), fmi2OK);
                f.to_continuous();
                (k, euler(&f, 0.0, 1e-4, 500))
            })
        })
        .collect();
    for h in handles {
        let (k, traj) = h.join().unwrap();
        if k == 0 {
            assert_eq!(traj, reference);
        } else {
            assert_ne!(traj, reference);
        }
    }
}
