//! What the strictest importers (fmusim, OMSimulator: any status but OK ends the run) meet:
//! the packed FMUs through the crate's master in strict mode. Normal runs return fmi2OK from
//! every call and report in the log; held inputs are counted, cannot hide a broken source and
//! do not restart a solver; a DoStep does a bounded amount of work; values outside the
//! declared ranges are refused where they are set.
use std::path::PathBuf;
use std::sync::OnceLock;

use origami_robot::master::{CallError, Fmu, Instance, Interface};
use origami_robot::packaging::build_fmu;

mod common;

/// The four FMUs of the closed loops (robot, heater, controller, terrain), packed once into `target/fmu-normal-runs/`.
fn dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = origami_robot::packaging::default_fmu_dir()
            .unwrap()
            .with_file_name("fmu-normal-runs");
        build_fmu::<origami_robot::robot_fmu::RobotFmu>(&dir).unwrap();
        build_fmu::<origami_robot::heater_fmu::HeaterFmu>(&dir).unwrap();
        build_fmu::<origami_robot::steering_fmu::SteeringFmu>(&dir).unwrap();
        build_fmu::<origami_robot::terrain_fmu::TerrainFmu>(&dir).unwrap();
        dir
    })
}

/// One FMU loaded in strict mode.
fn strict(id: &str) -> Fmu {
    let mut f = Fmu::load(&dir().join(format!("{id}.fmu"))).unwrap();
    f.strict = true;
    f
}

/// An instance with `params` set, set up (tolerance, no stop time) and initialized.
fn init<'a>(
    fmu: &'a Fmu,
    interface: Interface,
    tolerance: Option<f64>,
    params: &[(&str, f64)],
) -> Instance<'a> {
    let i = fmu.instantiate("i", interface).unwrap();
    for (k, v) in params {
        i.set_number(k, *v).unwrap();
    }
    i.setup_experiment(tolerance, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

/// The robot's continuous states.
const STATES: [&str; 9] = [
    "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
];

/// The plain case fmusim stopped on: speed-driven at 2 m/s, wheel A at 360 K from the start.
const SPEED_HOT: &[(&str, f64)] = &[
    ("drive_mode", 2.0),
    ("v", 2.0),
    ("v_ref", 2.0),
    ("T_A", 360.0),
];

#[test]
fn a_lift_off_is_reported_in_the_log_while_every_step_returns_ok() {
    let fmu = strict("OrigamiRobot");
    let cs = init(&fmu, Interface::CoSimulation, None, SPEED_HOT);
    for k in 0..400 {
        let t = k as f64 * 0.01;
        cs.do_step(t, 0.01)
            .unwrap_or_else(|e| panic!("t = {t}: {e}"));
    }
    let m = cs.messages();
    assert!(
        m.iter()
            .any(|(s, t)| *s == 1 && t.contains("wheel A would lift off")),
        "{m:?}"
    );
    assert_eq!(cs.warnings(), m.len(), "every message is a report: {m:?}");
    // Model Exchange: the event iteration after initialization reports, returns fmi2OK.
    let me = init(&fmu, Interface::ModelExchange, None, SPEED_HOT);
    me.event_iteration().unwrap();
    assert_eq!(me.warnings(), 1, "{:?}", me.messages());
    assert!(me.messages()[0].1.contains("would lift off at t = 0"));
}

#[test]
fn the_status_returning_stop_stays_for_those_who_ask() {
    // lift_off = stop: the user asked for the run to end at the crossing (a Discard).
    let fmu = strict("OrigamiRobot");
    let params: Vec<(&str, f64)> = SPEED_HOT
        .iter()
        .copied()
        .chain([("lift_off", 3.0)])
        .collect();
    let cs = init(&fmu, Interface::CoSimulation, None, &params);
    let e = cs.do_step(0.0, 0.01).unwrap_err();
    assert!(e.is_discard(), "{e}");
}

/// The robot in Co-Simulation with the heating pulse of wheel A, once as a master with a
/// working source sends it, once with an unusable value after each good one (held, then
/// replaced at the next step): the same states bit for bit, so a held value restarts nothing;
/// `inputs_held` counts the held values.
#[test]
fn a_held_input_changes_nothing_and_is_counted() {
    let fmu = strict("OrigamiRobot");
    let run = |glitch: bool| {
        let cs = init(
            &fmu,
            Interface::CoSimulation,
            Some(1e-8),
            &[
                ("drive_mode", 2.0),
                ("v", 2.0),
                ("v_ref", 2.0),
                ("invalid_inputs", 2.0),
                ("lift_off", 1.0),
            ],
        );
        let mut states = Vec::new();
        for k in 0..300 {
            let t = k as f64 * 0.01;
            let t_a = if (1.0..2.0).contains(&t) {
                360.0
            } else {
                288.0
            };
            cs.set_number("T_A", t_a).unwrap();
            if glitch {
                cs.set_number("T_A", 0.0).unwrap();
            }
            cs.do_step(t, 0.01).unwrap();
            let x = STATES.map(|n| cs.get_number(n).unwrap());
            states.push(x.map(f64::to_bits));
        }
        (states, cs.get_number("inputs_held").unwrap(), cs.warnings())
    };
    let (clean, held_clean, reports_clean) = run(false);
    let (glitched, held, reports) = run(true);
    assert_eq!((held_clean, reports_clean), (0.0, 0));
    assert_eq!((held, reports), (300.0, 300));
    assert!(clean == glitched, "a held value changed the trajectory");
}

#[test]
fn the_same_input_is_held_ten_times_in_a_row_at_most() {
    let fmu = strict("OrigamiRobot");
    let i = init(
        &fmu,
        Interface::CoSimulation,
        None,
        &[("invalid_inputs", 2.0)],
    );
    for k in 1..=10 {
        i.set_number("T_A", 0.0).unwrap();
        i.set_number("T_B", 300.0).unwrap(); // another input's good value ends no run of T_A's
        assert_eq!(i.get_number("inputs_held").unwrap(), k as f64);
    }
    let e = i.set_number("T_A", f64::NAN).unwrap_err();
    assert!(
        e.contains("fmi2Error") && e.contains("T_A was already held 10 times in a row"),
        "{e}"
    );
    // A good value starts the count again.
    let j = init(
        &fmu,
        Interface::CoSimulation,
        None,
        &[("invalid_inputs", 2.0)],
    );
    for _ in 0..3 {
        for _ in 0..10 {
            j.set_number("T_A", -1.0).unwrap();
        }
        j.set_number("T_A", 330.0).unwrap();
    }
    assert_eq!(j.get_number("T_A").unwrap(), 330.0);
    assert_eq!(j.get_number("inputs_held").unwrap(), 30.0);
}

/// The heater at rest (no current, at ambient) restarted at every step by an input that
/// changes bits but not physics (0.0 and -0.0): the step its error control proposes grew
/// fivefold per restart and overflowed to NaN at the 446th step. Also the sequence of the
/// report: a held ambient temperature, ten times, then a good one, over and over.
#[test]
fn the_heater_at_rest_survives_any_number_of_restarts() {
    let fmu = strict("SmaHeater");
    let h = init(
        &fmu,
        Interface::CoSimulation,
        None,
        &[("invalid_inputs", 2.0)],
    );
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        h.set_number("L1_A_dot", if k % 2 == 0 { -0.0 } else { 0.0 })
            .unwrap();
        h.do_step(t, 1e-3)
            .unwrap_or_else(|e| panic!("step {k}: {e}"));
    }
    assert!((h.get_number("T_A").unwrap() - 288.0).abs() < 1e-9);
    let g = init(
        &fmu,
        Interface::CoSimulation,
        None,
        &[("invalid_inputs", 2.0)],
    );
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        let t_amb = if k % 11 == 10 { 288.0 } else { 0.0 };
        g.set_number("T_amb", t_amb).unwrap();
        g.do_step(t, 1e-3)
            .unwrap_or_else(|e| panic!("step {k}: {e}"));
    }
    assert!((g.get_number("T_A").unwrap() - 288.0).abs() < 1e-9);
}

fn discard(e: CallError) -> String {
    assert!(e.is_discard(), "{e}");
    e.to_string()
}

#[test]
fn a_step_does_at_most_max_steps_internal_steps() {
    let fmu = strict("OrigamiRobot");
    let cs = init(
        &fmu,
        Interface::CoSimulation,
        Some(1e-10),
        &[
            ("drive_mode", 2.0),
            ("v", 2.0),
            ("v_ref", 2.0),
            ("max_steps", 20.0),
            ("delta1", 10.0),
        ],
    );
    let m = discard(cs.do_step(0.0, 1.0).unwrap_err());
    assert!(
        m.contains("max_steps = 20") && m.contains("fastest state there: "),
        "{m}"
    );
    let t = cs.last_successful_time().unwrap();
    assert!(t > 0.0 && t < 0.1, "stopped at {t}");
    // A communication step of 1e300 s (no stopTime): the default bound, at rest.
    let rest = init(&fmu, Interface::CoSimulation, None, &[]);
    let m = discard(rest.do_step(0.0, 1e300).unwrap_err());
    assert!(m.contains("max_steps = 100000"), "{m}");
    // The sampled controller: time events count as steps.
    let fmu = strict("Steering");
    let s = init(&fmu, Interface::CoSimulation, None, &[]);
    let m = discard(s.do_step(0.0, 1e300).unwrap_err());
    assert!(m.contains("100000 time events"), "{m}");
    // The 100000th event (the first is at t = 0) is the last point reached.
    assert!((s.last_successful_time().unwrap() - 99999.0 * 0.05).abs() < 1e-6);
}

#[test]
fn values_beyond_the_declared_ranges_are_refused_where_they_are_set() {
    let cases: &[(&str, &str, f64, &str)] = &[
        ("OrigamiRobot", "tau_A", 1e6, "-100.0 .. 100.0 N.m"),
        ("OrigamiRobot", "v_ref", 1e6, "-100.0 .. 100.0 m/s"),
        ("OrigamiRobot", "T_A", 1e6, "200.0 .. 500.0 K"),
        ("OrigamiRobot", "T_A", 0.0, "200.0 .. 500.0 K"),
        ("OrigamiRobot", "T_v", 1e-9, ">= 0.001 s"),
        ("SmaHeater", "v", 1e308, "-100.0 .. 100.0 m/s"),
        ("SmaHeater", "L1_A", 1e308, "0.0 .. 1.0 m"),
        ("SmaHeater", "T_amb", 0.0, "200.0 .. 350.0 K"),
        ("Steering", "T_A", 1e308, "200.0 .. 500.0 K"),
        ("Steering", "T_s", 1e308, "0.001 .. 1.0 s"),
        ("Steering", "T_s", 1e-9, "0.001 .. 1.0 s"),
    ];
    for (id, name, value, range) in cases {
        let fmu = strict(id);
        let i = fmu.instantiate("i", Interface::CoSimulation).unwrap();
        let e = i.set_number(name, *value).unwrap_err();
        assert!(
            e.contains("fmi2Error") && e.contains(range),
            "{id}.{name} = {value}: {e}"
        );
        assert!(
            e.len() < 400 && !e.contains("0000000000"),
            "a number printed in full: {e}"
        );
    }
}

#[test]
fn a_tolerance_below_the_floor_is_replaced_and_reported() {
    let fmu = strict("OrigamiRobot");
    let cs = init(&fmu, Interface::CoSimulation, Some(1e-300), &[]);
    assert!(
        cs.messages()
            .iter()
            .any(|(_, m)| m.contains("1e-13 is used")),
        "{:?}",
        cs.messages()
    );
    for k in 0..10 {
        cs.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
}

mod r2 {
    origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);
}

/// FMU states carry the bookkeeping: which wheel has reported its lift-off, where a pending
/// crossing is, how many inputs were held. A run rolled back to a state, or restored from its
/// blob into a fresh instance, reports what the uninterrupted run reported from there on:
/// the same wheels at the same times, nothing twice, nothing missing.
#[test]
fn a_restored_run_reports_what_the_uninterrupted_run_reported() {
    use common::log::{callbacks, reports, Log};
    use origami_robot::fmi2::types::*;
    use origami_robot::fmu::FmuModel;
    use origami_robot::robot_fmu::RobotFmu;
    use std::ffi::CString;
    use std::ptr::{null, null_mut};

    let vr = |n: &str| RobotFmu::info().vr_of(n).unwrap();
    let guid = CString::new(RobotFmu::info().guid).unwrap();
    let new = |log: &Log, functions: &fmi2CallbackFunctions| unsafe {
        let name = CString::new("r").unwrap();
        let c = r2::fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            functions,
            0,
            0,
        );
        assert!(!c.is_null(), "{:?}", log.borrow());
        assert_eq!(
            r2::fmi2SetInteger(c, &vr("drive_mode"), 1, &2),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            r2::fmi2SetInteger(c, &vr("invalid_inputs"), 1, &2),
            fmi2Status::fmi2OK
        );
        for (n, v) in [("v", 2.0), ("v_ref", 2.0)] {
            assert_eq!(r2::fmi2SetReal(c, &vr(n), 1, &v), fmi2Status::fmi2OK);
        }
        assert_eq!(
            r2::fmi2SetupExperiment(c, 1, 1e-8, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(r2::fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(r2::fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        c
    };
    // Wheel A hot from the start: both wheels lift off in the first step; a broken T_B
    // source at steps 20..25 is held.
    let step = |c: fmi2Component, k: usize| unsafe {
        let t = k as f64 * 0.01;
        let t_b = if (20..25).contains(&k) { 0.0 } else { 288.0 };
        let u = [360.0, t_b];
        let vrs = [vr("T_A"), vr("T_B")];
        assert_eq!(
            r2::fmi2SetReal(c, vrs.as_ptr(), 2, u.as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(r2::fmi2DoStep(c, t, 0.01, 0), fmi2Status::fmi2OK);
    };
    let held = |c: fmi2Component| unsafe {
        let mut n = -1;
        assert_eq!(
            r2::fmi2GetInteger(c, &vr("inputs_held"), 1, &mut n),
            fmi2Status::fmi2OK
        );
        n
    };
    let log = Log::default();
    let functions = callbacks(&log);
    let c = new(&log, &functions);
    let save = |c: fmi2Component| unsafe {
        let mut s = null_mut();
        assert_eq!(r2::fmi2GetFMUstate(c, &mut s), fmi2Status::fmi2OK);
        let mut size = 0;
        assert_eq!(
            r2::fmi2SerializedFMUstateSize(c, s, &mut size),
            fmi2Status::fmi2OK
        );
        let mut blob = vec![0 as fmi2Byte; size];
        assert_eq!(
            r2::fmi2SerializeFMUstate(c, s, blob.as_mut_ptr(), size),
            fmi2Status::fmi2OK
        );
        (s, blob)
    };
    // Saved before anything was reported, and mid-hold after both lift-offs were.
    let (mut s0, _) = save(c);
    let mut s22 = null_mut();
    let (mut blob22, mut n22, mut held22) = (Vec::new(), 0, 0);
    for k in 0..100 {
        if k == 22 {
            (s22, blob22) = save(c);
            (n22, held22) = (reports(&log).len(), held(c));
        }
        step(c, k);
    }
    let all = reports(&log);
    let after22 = all[n22..].to_vec();
    assert!(
        all[..n22]
            .iter()
            .any(|m| m.contains("wheel A would lift off")),
        "{all:?}"
    );
    assert!(
        all[..n22]
            .iter()
            .any(|m| m.contains("wheel B would lift off")),
        "{all:?}"
    );
    assert!(
        after22.iter().all(|m| m.contains("T_B keeps 288.0 K")),
        "{after22:?}"
    );
    assert_eq!((held22, held(c)), (2, 5));
    let rerun = |c: fmi2Component, log: &Log, s: fmi2FMUstate, from: usize| {
        unsafe { assert_eq!(r2::fmi2SetFMUstate(c, s), fmi2Status::fmi2OK) };
        let n = reports(log).len();
        for k in from..100 {
            step(c, k);
        }
        (reports(log)[n..].to_vec(), held(c))
    };
    // Rolled back on the same instance, to each state.
    assert_eq!(
        rerun(c, &log, s22, 22),
        (after22.clone(), 5),
        "rolled back to step 22"
    );
    assert_eq!(
        rerun(c, &log, s0, 0),
        (all.clone(), 5),
        "rolled back to the start"
    );
    // From the blob, in a fresh instance (which reported nothing itself).
    let log2 = Log::default();
    let functions2 = callbacks(&log2);
    let d = new(&log2, &functions2);
    let mut s = null_mut();
    unsafe {
        assert_eq!(
            r2::fmi2DeSerializeFMUstate(d, blob22.as_ptr(), blob22.len(), &mut s),
            fmi2Status::fmi2OK
        );
    }
    assert_eq!(
        rerun(d, &log2, s, 22),
        (after22, 5),
        "restored from the blob"
    );
    unsafe {
        for st in [&mut s0, &mut s22] {
            assert_eq!(r2::fmi2FreeFMUstate(c, st), fmi2Status::fmi2OK);
        }
        assert_eq!(r2::fmi2FreeFMUstate(d, &mut s), fmi2Status::fmi2OK);
        r2::fmi2FreeInstance(c);
        r2::fmi2FreeInstance(d);
    }
}

mod s2 {
    origami_robot::fmi2_functions!(origami_robot::steering_fmu::SteeringFmu);
}

/// The controller's outputs are held between samples: what its model description declares
/// (maxOutputDerivativeOrder = 1, directional derivatives) it answers, with 0.
#[test]
fn the_controller_outputs_have_zero_derivatives() {
    use origami_robot::fmi2::types::*;
    use origami_robot::fmu::FmuModel;
    use origami_robot::steering_fmu::SteeringFmu;
    use std::ffi::CString;
    use std::ptr::null;
    let vr = |n: &str| SteeringFmu::info().vr_of(n).unwrap();
    let log = common::log::Log::default();
    let functions = common::log::callbacks(&log);
    let (name, guid) = (
        CString::new("s").unwrap(),
        CString::new(SteeringFmu::info().guid).unwrap(),
    );
    unsafe {
        let c = s2::fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &functions,
            0,
            0,
        );
        assert_eq!(
            s2::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(s2::fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(s2::fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(s2::fmi2DoStep(c, 0.0, 0.1, 0), fmi2Status::fmi2OK);
        let outs = [vr("I_A"), vr("I_B"), vr("mode"), vr("yaw_rate")];
        let mut d = [f64::NAN; 4];
        let orders = [1; 4];
        let st =
            s2::fmi2GetRealOutputDerivatives(c, outs.as_ptr(), 4, orders.as_ptr(), d.as_mut_ptr());
        assert_eq!(st, fmi2Status::fmi2OK, "{:?}", log.borrow());
        assert_eq!(d, [0.0; 4]);
        let knowns = [vr("T_A"), vr("x_G")];
        let mut dd = [f64::NAN; 4];
        let st = s2::fmi2GetDirectionalDerivative(
            c,
            outs.as_ptr(),
            4,
            knowns.as_ptr(),
            2,
            [1.0, 1.0].as_ptr(),
            dd.as_mut_ptr(),
        );
        assert_eq!(st, fmi2Status::fmi2OK, "{:?}", log.borrow());
        assert_eq!(dd, [0.0; 4]);
        // An Integer output has no Real derivative.
        let held = [vr("inputs_held")];
        let st =
            s2::fmi2GetRealOutputDerivatives(c, held.as_ptr(), 1, orders.as_ptr(), d.as_mut_ptr());
        assert_eq!(st, fmi2Status::fmi2Error);
        s2::fmi2FreeInstance(c);
    }
}

/// At the declared extremes of every input the robot's communication step ends: fmi2OK, or
/// fmi2Discard within max_steps (never a step that runs for minutes, as 1e6 N.m did).
#[test]
fn a_step_at_the_extremes_of_the_inputs_ends() {
    let fmu = strict("OrigamiRobot");
    for (name, value) in [
        ("tau_A", 100.0),
        ("tau_A", -100.0),
        ("F_A", 1e4),
        ("F_A", -1e4),
        ("T_A", 500.0),
        ("T_A", 200.0),
        ("v_ref", 100.0),
    ] {
        let drive = if name == "v_ref" { 2.0 } else { 1.0 };
        let cs = init(
            &fmu,
            Interface::CoSimulation,
            None,
            &[("drive_mode", drive), ("lift_off", 1.0)],
        );
        cs.set_number(name, value).unwrap();
        // The step returns (a runaway step would never), OK or with a Discard.
        match cs.do_step(0.0, 0.1) {
            Ok(()) => {}
            Err(e) => assert!(e.is_discard(), "{name} = {value}: {e}"),
        }
    }
}
