//! FMI 2.0 Co-Simulation of the robot: fmi2DoStep against an independent tight integration
//! of the model at several communication steps, rollback with FMU states (bit for bit, also
//! through a serialized blob into a fresh instance with non-default parameters), Discard
//! semantics, ramped inputs, output derivatives, no allocation in fmi2DoStep, and the same
//! sequence through the `fmi` crate's Co-Simulation importer loading the packed FMU.
use origami_robot::fmi2::types::*;
use origami_robot::integrate::{dopri5, Tolerances};
use origami_robot::model::{idx, DriveMode, Inputs, Robot, RobotParams, NX};
use origami_robot::robot_fmu::{state_vr, vr_of, GUID};
use std::ffi::CString;
use std::ptr::null;

origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);

mod common;
use common::alloc::allocations;
use common::log::{callbacks, reports, Log};
use fmi2Status::*;

fn vr(name: &str) -> u32 {
    vr_of(name).unwrap_or_else(|| panic!("no variable {name}"))
}

/// A Co-Simulation instance with its logger; freed on drop.
struct Cs {
    c: fmi2Component,
    log: Box<Log>,
    _functions: Box<fmi2CallbackFunctions>,
}

impl Cs {
    /// Instantiate for Co-Simulation, set `params` (name, value) before initialization,
    /// set up with tolerance `tol`, initialize.
    fn new(tol: f64, params: &[(&str, f64)]) -> Cs {
        let log = Box::new(Log::default());
        let functions = Box::new(callbacks(&log));
        let name = CString::new("cs").unwrap();
        let guid = CString::new(GUID).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                null(),
                &*functions,
                fmi2False,
                fmi2False,
            )
        };
        assert!(!c.is_null());
        let cs = Cs {
            c,
            log,
            _functions: functions,
        };
        unsafe {
            assert_eq!(fmi2SetupExperiment(c, 1, tol, 0.0, 0, 0.0), fmi2OK);
            // The solver is under test here, not the contact: the pulses below lift a
            // wheel, so the lift-off check is off unless a test asks for it (its own test:
            // tests/lift_off.rs, and `the_lift_off_watch_leaves_the_solution_bit_for_bit`).
            let ignore = 1;
            assert_eq!(fmi2SetInteger(c, &vr("lift_off"), 1, &ignore), fmi2OK);
            for (n, v) in params {
                if ["drive_mode", "lift_off", "max_steps"].contains(n) {
                    assert_eq!(fmi2SetInteger(c, &vr(n), 1, &(*v as i32)), fmi2OK);
                } else {
                    assert_eq!(cs.set(n, *v), fmi2OK, "{n}");
                }
            }
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2OK, "{}", cs.last());
        }
        cs
    }

    fn set(&self, name: &str, v: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr(name), 1, &v) }
    }

    fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut v) }, fmi2OK);
        v
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }

    fn states(&self) -> [f64; NX] {
        let vrs: Vec<u32> = (0..NX).map(state_vr).collect();
        let mut x = [0.0; NX];
        assert_eq!(
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), NX, x.as_mut_ptr()) },
            fmi2OK,
            "{}",
            self.last()
        );
        x
    }

    /// fmi2GetRealOutputDerivatives of order 1 for `names`.
    fn output_derivatives(&self, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let orders = vec![1; vrs.len()];
        let mut dy = vec![0.0; vrs.len()];
        let status = unsafe {
            fmi2GetRealOutputDerivatives(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                dy.as_mut_ptr(),
            )
        };
        assert_eq!(status, fmi2OK, "{}", self.last());
        dy
    }

    /// The rates of `names` at the current point `t` by a second-order one-sided difference
    /// of the run itself (steps of `delta` and `2 delta` from a saved state, put back after).
    fn rates_by_difference(&self, t: f64, names: &[&str], delta: f64) -> Vec<f64> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        unsafe { assert_eq!(fmi2GetFMUstate(self.c, &mut s), fmi2OK) };
        let y_after = |h: f64| -> Vec<f64> {
            unsafe { assert_eq!(fmi2SetFMUstate(self.c, s), fmi2OK) };
            if h > 0.0 {
                assert_eq!(self.step(t, h), fmi2OK);
            }
            names.iter().map(|n| self.get(n)).collect()
        };
        let (y0, y1, y2) = (y_after(0.0), y_after(delta), y_after(2.0 * delta));
        unsafe { assert_eq!(fmi2SetFMUstate(self.c, s), fmi2OK) };
        (0..names.len())
            .map(|i| (-3.0 * y0[i] + 4.0 * y1[i] - y2[i]) / (2.0 * delta))
            .collect()
    }

    fn last(&self) -> String {
        self.log
            .borrow()
            .last()
            .map(|r| r.message.clone())
            .unwrap_or_default()
    }
}

impl Drop for Cs {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// The Fig. 11 conditions: speed-driven at 2 m/s.
const SPEED: &[(&str, f64)] = &[("drive_mode", 2.0), ("v", 2.0), ("v_ref", 2.0)];

/// Wheel A hot (360 K) from 0.5 s to 1.5 s: a heating pulse with its turn and the ringing
/// of the radial modes when it starts and ends.
fn t_a_pulse(t: f64) -> f64 {
    if (0.5..1.5).contains(&t) {
        360.0
    } else {
        288.0
    }
}

fn speed_robot() -> Robot {
    Robot::new(RobotParams {
        drive_mode: DriveMode::Speed,
        ..RobotParams::default()
    })
    .unwrap()
}

/// The model integrated directly (no FMI) at rtol 1e-12, restarting at the input corners.
fn reference(t_a: impl Fn(f64) -> f64, corners: &[f64], t_end: f64) -> [f64; NX] {
    let robot = speed_robot();
    let mut x = robot.default_state().unwrap();
    x[idx::V] = 2.0;
    let tol = Tolerances {
        rtol: 1e-12,
        atol: 1e-14,
        h_max: 1e-3,
        ..Tolerances::default()
    };
    let mut t0 = 0.0;
    for &t1 in corners.iter().chain([t_end].iter()) {
        let mid = 0.5 * (t0 + t1);
        let held = t_a(mid);
        let ramp = |t: f64| if t_a(t0) == held { held } else { t_a(t) };
        let f = |t: f64, x: &[f64; NX], dx: &mut [f64; NX]| {
            let u = Inputs {
                t_a: ramp(t),
                v_ref: 2.0,
                ..Inputs::default()
            };
            robot.derivatives(x, &u, dx).map(|_| ())
        };
        x = dopri5(f, t0, x, t1, tol, |_, _| true).unwrap().0;
        t0 = t1;
    }
    x
}

fn max_rel_diff(a: &[f64; NX], b: &[f64; NX]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs() / (q.abs() + 1e-3))
        .fold(0.0, f64::max)
}

/// Run the pulse through fmi2DoStep with communication step h (inputs set at every
/// communication point, as a master does) and return the final state.
fn cs_pulse(h: f64, tol: f64, t_end: f64) -> [f64; NX] {
    let cs = Cs::new(tol, SPEED);
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        let t = k as f64 * h;
        assert_eq!(cs.set("T_A", t_a_pulse(t + 0.5 * h)), fmi2OK);
        assert_eq!(cs.step(t, h), fmi2OK, "t = {t}: {}", cs.last());
    }
    cs.states()
}

#[test]
fn do_step_matches_a_tight_integration_at_every_communication_step() {
    let t_end = 3.0;
    let x_ref = reference(t_a_pulse, &[0.5, 1.5], t_end);
    for h in [1e-3, 1e-2, 0.1, 0.5] {
        let x = cs_pulse(h, 1e-8, t_end);
        let d = max_rel_diff(&x, &x_ref);
        eprintln!("h = {h}: max relative state difference {d:.2e} at rtol 1e-8");
        // Measured: 4.0e-6 at every communication step (the largest in R_A_dot, R_B_dot, of
        // order 1e-3 m/s): the inputs change only at 0.5 s and 1.5 s, so the solver runs
        // the same internal steps whatever the communication grid.
        assert!(d < 1e-5, "h = {h}: {d:e}\n{x:?}\n{x_ref:?}");
    }
    // The default tolerance (1e-6) is looser, and the difference grows with it (measured
    // 4.1e-4, again in the radius rates).
    let d = max_rel_diff(&cs_pulse(1e-2, 1e-6, t_end), &x_ref);
    assert!(d < 1.5e-3, "{d:e}");
    // It turns: the pulse changes the heading by a few degrees.
    assert!(x_ref[idx::PHI] > 0.01, "{}", x_ref[idx::PHI]);
}

#[test]
fn rollback_reproduces_a_step_bit_for_bit() {
    let params: Vec<(&str, f64)> = SPEED
        .iter()
        .copied()
        .chain([("xi", 0.7), ("m_G", 0.13), ("d", 0.22), ("T_A", 345.0)])
        .collect();
    let cs = Cs::new(1e-8, &params);
    for k in 0..20 {
        assert_eq!(cs.step(k as f64 * 0.01, 0.01), fmi2OK);
    }
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(cs.c, &mut s), fmi2OK) };
    let run = |cs: &Cs| {
        let mut out = Vec::new();
        for k in 20..26 {
            assert_eq!(cs.step(k as f64 * 0.01, 0.01), fmi2OK, "{}", cs.last());
            out.push(cs.states().map(f64::to_bits));
        }
        out
    };
    let first = run(&cs);
    unsafe { assert_eq!(fmi2SetFMUstate(cs.c, s), fmi2OK) };
    assert_eq!(run(&cs), first, "the restored steps differ");
    // Serialized into a fresh instance with default parameters: the blob carries the
    // parameters, the solver step and the time, and the trajectory repeats bit for bit.
    let mut size = 0;
    let mut blob;
    unsafe {
        assert_eq!(fmi2SerializedFMUstateSize(cs.c, s, &mut size), fmi2OK);
        blob = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(cs.c, s, blob.as_mut_ptr() as *mut fmi2Byte, size),
            fmi2OK
        );
    }
    let fresh = Cs::new(1e-6, &[]);
    assert_ne!(fresh.get("xi"), 0.7);
    unsafe {
        let mut t: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(fresh.c, blob.as_ptr() as *const fmi2Byte, size, &mut t),
            fmi2OK,
            "{}",
            fresh.last()
        );
        assert_eq!(fmi2SetFMUstate(fresh.c, t), fmi2OK);
    }
    for (name, value) in [("xi", 0.7), ("m_G", 0.13), ("d", 0.22), ("T_A", 345.0)] {
        assert_eq!(fresh.get(name), value, "{name}");
    }
    assert_eq!(
        run(&fresh),
        first,
        "the deserialized instance steps differently"
    );
    // A blob whose tolerance is NaN but whose checksum is right is refused.
    let tol_at = 8 + 4 + 8 + GUID.len() + 1 + 4 + 8 + 1;
    blob[tol_at..tol_at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    let n = blob.len() - 4;
    let sum = blob[..n].iter().fold(0x811c_9dc5u32, |h, &b| {
        (h ^ b as u32).wrapping_mul(0x0100_0193)
    });
    blob[n..].copy_from_slice(&sum.to_le_bytes());
    unsafe {
        let mut t: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(fresh.c, blob.as_ptr() as *const fmi2Byte, size, &mut t),
            fmi2Error
        );
    }
    assert!(
        fresh.last().contains("invalid tolerance"),
        "{}",
        fresh.last()
    );
}

#[test]
fn a_discarded_step_stays_at_the_last_good_time() {
    let cs = Cs::new(1e-6, &[]);
    assert_eq!(cs.step(0.0, 0.1), fmi2OK);
    let mut before: fmi2FMUstate = std::ptr::null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(cs.c, &mut before), fmi2OK) };
    // A soil force far beyond the bias spring opens wheel A past the origami range.
    assert_eq!(cs.set("F_A", -1e3), fmi2OK);
    let st = cs.step(0.1, 0.1);
    assert_eq!(st, fmi2Discard);
    assert!(cs.last().contains("R_A"), "{}", cs.last());
    let mut reached = f64::NAN;
    let mut terminated = fmi2False;
    unsafe {
        assert_eq!(
            fmi2GetRealStatus(cs.c, fmi2LastSuccessfulTime, &mut reached),
            fmi2OK
        );
        assert_eq!(
            fmi2GetBooleanStatus(cs.c, fmi2Terminated, &mut terminated),
            fmi2OK
        );
    }
    assert!(reached > 0.1 && reached < 0.2, "{reached}");
    assert_eq!(terminated, fmi2True);
    // The values at the last good time are there, inside the domain.
    let r = cs.get("R_A");
    assert!(r < cs.get("R_open") && r > cs.get("R_closed"), "{r}");
    // No further step after a discard...
    assert_eq!(cs.step(reached, 0.01), fmi2Error);
    assert!(cs.last().contains("illegal call sequence"), "{}", cs.last());
    // ... but a rollback recovers the instance.
    unsafe { assert_eq!(fmi2SetFMUstate(cs.c, before), fmi2OK) };
    assert_eq!(cs.set("F_A", 0.0), fmi2OK);
    assert_eq!(cs.step(0.1, 0.1), fmi2OK, "{}", cs.last());
}

#[test]
fn ramped_inputs_follow_the_ramp_not_a_staircase() {
    // T_A rises linearly from 288 K to 360 K between 0.5 s and 1.5 s.
    let ramp = |t: f64| 288.0 + 72.0 * ((t - 0.5) / 1.0).clamp(0.0, 1.0);
    let t_end = 2.0;
    let x_ref = reference(ramp, &[0.5, 1.5], t_end);
    let run = |with_derivatives: bool| {
        let cs = Cs::new(1e-9, SPEED);
        let h = 0.1;
        for k in 0..20 {
            let t = k as f64 * h;
            assert_eq!(cs.set("T_A", ramp(t)), fmi2OK);
            let slope = if (0.5..1.5).contains(&(t + 1e-9)) {
                72.0
            } else {
                0.0
            };
            if with_derivatives {
                unsafe {
                    assert_eq!(
                        fmi2SetRealInputDerivatives(cs.c, &vr("T_A"), 1, &1, &slope),
                        fmi2OK
                    );
                }
            }
            assert_eq!(cs.step(t, h), fmi2OK, "{}", cs.last());
        }
        cs.states()
    };
    let ramped = max_rel_diff(&run(true), &x_ref);
    let held = max_rel_diff(&run(false), &x_ref);
    eprintln!("ramped inputs: {ramped:.2e}; held inputs: {held:.2e}");
    assert!(ramped < 1e-6, "{ramped:e}");
    assert!(held > 100.0 * ramped, "{held:e} vs {ramped:e}");
    // Orders other than 1 are refused.
    let cs = Cs::new(1e-6, &[]);
    unsafe {
        assert_eq!(
            fmi2SetRealInputDerivatives(cs.c, &vr("T_A"), 1, &2, &1.0),
            fmi2Error
        );
    }
}

/// A ramped input ends the step at its ramped value, and holds it when the master sets
/// nothing more: the next step continues from there (with new derivatives) without a jump.
#[test]
fn a_ramp_ends_at_its_value_and_the_next_step_continues_from_it() {
    let cs = Cs::new(1e-8, SPEED);
    let set_slope = |slope: f64| unsafe {
        assert_eq!(
            fmi2SetRealInputDerivatives(cs.c, &vr("T_A"), 1, &1, &slope),
            fmi2OK
        );
    };
    // 288 K + 40 K/s over 0.25 s, then 20 K/s over 0.25 s, the value never set again.
    set_slope(40.0);
    assert_eq!(cs.step(0.0, 0.25), fmi2OK);
    assert_eq!(cs.get("T_A"), 288.0 + 40.0 * 0.25);
    set_slope(20.0);
    assert_eq!(cs.step(0.25, 0.25), fmi2OK);
    assert_eq!(cs.get("T_A"), 298.0 + 20.0 * 0.25);
    // No derivative given: the input holds.
    assert_eq!(cs.step(0.5, 0.25), fmi2OK);
    assert_eq!(cs.get("T_A"), 303.0);
}

/// Outputs read after a step are those of the new state, not a cached value of the old one.
#[test]
fn outputs_after_a_step_belong_to_the_new_state() {
    let cs = Cs::new(1e-8, SPEED);
    let mut last = cs.get("x_G");
    for k in 0..5 {
        assert_eq!(cs.step(k as f64 * 0.1, 0.1), fmi2OK);
        let now = cs.get("x_G");
        // About 0.2 m per step at 2 m/s.
        assert!((now - last - 0.2).abs() < 0.01, "step {k}: {last} -> {now}");
        last = now;
    }
}

#[test]
fn output_derivatives_match_finite_differences() {
    let cs = Cs::new(1e-12, SPEED);
    assert_eq!(cs.set("T_A", 350.0), fmi2OK);
    for k in 0..10 {
        assert_eq!(cs.step(k as f64 * 0.1, 0.1), fmi2OK);
    }
    let names = [
        "x_G", "y_G", "Phi", "R_A", "R_A_dot", "E_kin", "theta", "omega_A",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let mut dy = cs.output_derivatives(&names);
    let fds = cs.rates_by_difference(1.0, &names, 1e-5);
    for (i, n) in names.iter().enumerate() {
        let fd = fds[i];
        let err = (fd - dy[i]).abs();
        assert!(
            err <= 1e-4 * dy[i].abs().max(1e-3),
            "{n}: exact {} vs finite difference {fd}",
            dy[i]
        );
    }
    unsafe {
        assert_eq!(
            fmi2GetRealOutputDerivatives(cs.c, vrs.as_ptr(), 1, &2, dy.as_mut_ptr()),
            fmi2Error
        );
    }
}

#[test]
fn do_step_does_not_allocate() {
    let cs = Cs::new(1e-6, SPEED);
    let vrs = [vr("x_G"), vr("y_G"), vr("Phi"), vr("R_A")];
    let mut y = [0.0; 4];
    assert_eq!(cs.step(0.0, 1e-3), fmi2OK);
    let before = allocations();
    for k in 1..500 {
        let t = k as f64 * 1e-3;
        assert_eq!(cs.set("T_A", t_a_pulse(t + 0.5)), fmi2OK);
        assert_eq!(cs.step(t, 1e-3), fmi2OK);
        unsafe { assert_eq!(fmi2GetReal(cs.c, vrs.as_ptr(), 4, y.as_mut_ptr()), fmi2OK) };
    }
    assert_eq!(allocations() - before, 0, "heap allocations in fmi2DoStep");
}

/// A master that accumulates its time (t += h) ends a few ulps past the stop time: the last
/// step is accepted and ends (it once looped forever against the stop time).
#[test]
fn a_last_step_a_few_ulps_past_the_stop_time_ends() {
    let log = Box::new(Log::default());
    let functions = Box::new(callbacks(&log));
    let (name, guid) = (CString::new("stop").unwrap(), CString::new(GUID).unwrap());
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &*functions,
            0,
            0,
        );
        assert_eq!(fmi2SetupExperiment(c, 1, 1e-6, 0.0, 1, 0.3), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        let mut t = 0.0;
        for _ in 0..3 {
            assert_eq!(fmi2DoStep(c, t, 0.1, 1), fmi2OK);
            t += 0.1;
        }
        assert!(t > 0.3, "the accumulated time {t} is past the stop time");
        let mut reached = 0.0;
        assert_eq!(
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut reached),
            fmi2OK
        );
        assert_eq!(reached, t);
        fmi2FreeInstance(c);
    }
}

/// fmi2Reset forgets everything of the run, the solver too: the same run again is the same
/// bit for bit, and the status of a discarded step is gone.
#[test]
fn reset_repeats_the_run_bit_for_bit() {
    let cs = Cs::new(1e-8, SPEED);
    let run = |cs: &Cs| {
        assert_eq!(cs.set("T_A", 350.0), fmi2OK);
        let mut out = Vec::new();
        for k in 0..10 {
            assert_eq!(cs.step(k as f64 * 0.05, 0.05), fmi2OK);
            out.push(cs.states().map(f64::to_bits));
        }
        out
    };
    let first = run(&cs);
    // A discarded step, then Reset.
    assert_eq!(cs.set("F_A", -1e3), fmi2OK);
    assert_eq!(cs.step(0.5, 0.1), fmi2Discard);
    let reinit = |cs: &Cs| unsafe {
        assert_eq!(fmi2Reset(cs.c), fmi2OK);
        assert_eq!(fmi2SetupExperiment(cs.c, 1, 1e-8, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2SetInteger(cs.c, &vr("drive_mode"), 1, &2), fmi2OK);
        // Reset brought back the default (warn), as for every parameter.
        assert_eq!(fmi2SetInteger(cs.c, &vr("lift_off"), 1, &1), fmi2OK);
        assert_eq!(cs.set("v", 2.0), fmi2OK);
        assert_eq!(cs.set("v_ref", 2.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(cs.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(cs.c), fmi2OK);
    };
    reinit(&cs);
    let (mut reached, mut terminated) = (f64::NAN, fmi2True);
    unsafe {
        assert_eq!(
            fmi2GetRealStatus(cs.c, fmi2LastSuccessfulTime, &mut reached),
            fmi2OK
        );
        assert_eq!(
            fmi2GetBooleanStatus(cs.c, fmi2Terminated, &mut terminated),
            fmi2OK
        );
    }
    assert_eq!((reached, terminated), (0.0, fmi2False));
    assert_eq!(run(&cs), first, "the run after fmi2Reset differs");
}

/// The communication point is compared relative to the time: at t = 100 s a master's point
/// 5e-9 s off (5e-11 relative, accumulated rounding) is the same instant; 1e-6 s is not.
#[test]
fn communication_points_are_compared_relative_to_the_time() {
    let cs = Cs::new(1e-6, SPEED);
    for k in 0..10 {
        assert_eq!(cs.step(k as f64 * 10.0, 10.0), fmi2OK, "{}", cs.last());
    }
    assert_eq!(cs.step(100.0 + 5e-9, 1.0), fmi2OK, "{}", cs.last());
    assert_eq!(cs.step(101.0 + 1e-6, 1.0), fmi2Error);
}

#[test]
fn call_sequence_and_bad_steps_are_errors() {
    let cases: [(&str, f64, f64); 5] = [
        ("negative step", 0.0, -1e-3),
        ("zero step", 0.0, 0.0),
        ("NaN step", 0.0, f64::NAN),
        ("infinite step", 0.0, f64::INFINITY),
        ("wrong communication point", 0.5, 1e-3),
    ];
    for (what, t, h) in cases {
        let cs = Cs::new(1e-6, &[]);
        assert_eq!(cs.step(t, h), fmi2Error, "{what}");
        assert!(!cs.last().is_empty(), "{what}: nothing logged");
    }
    let cs = Cs::new(1e-6, &[]);
    unsafe {
        assert_eq!(fmi2CancelStep(cs.c), fmi2Error);
        assert!(cs.last().contains("no step to cancel"), "{}", cs.last());
    }
    // Model Exchange functions are refused in Co-Simulation.
    let cs = Cs::new(1e-6, &[]);
    unsafe {
        assert_eq!(fmi2SetTime(cs.c, 0.1), fmi2Error);
        assert!(cs.last().contains("illegal call sequence"));
    }
}

/// The lift-off watch only reads the solver's accepted points and dense output: with
/// `lift_off = warn` the states are the same bits as with `ignore`, every step returns fmi2OK
/// (fmusim and OMSimulator stop on anything else), and the steps where a wheel first lifts
/// off report it in the log (status fmi2Warning, once per wheel, with the located time
/// inside that step).
#[test]
fn the_lift_off_watch_leaves_the_solution_bit_for_bit() {
    let run = |lift_off: f64| {
        let params: Vec<(&str, f64)> = SPEED
            .iter()
            .copied()
            .chain([("lift_off", lift_off)])
            .collect();
        let cs = Cs::new(1e-8, &params);
        let h = 0.01;
        let mut warned_at = Vec::new();
        let mut states = Vec::new();
        for k in 0..200 {
            let t = k as f64 * h;
            assert_eq!(cs.set("T_A", t_a_pulse(t + 0.5 * h)), fmi2OK);
            let before = reports(&cs.log).len();
            assert_eq!(cs.step(t, h), fmi2OK, "t = {t}: {}", cs.last());
            let logged = reports(&cs.log);
            assert!(logged.len() <= before + 1, "{logged:?}");
            warned_at.extend(logged[before..].iter().map(|m| (t, m.clone())));
            states.push(cs.states().map(f64::to_bits));
        }
        (states, warned_at)
    };
    let (quiet, none) = run(1.0);
    let (watched, warnings) = run(2.0);
    assert!(none.is_empty(), "{none:?}");
    assert_eq!(quiet, watched, "the watch changed the solution");
    assert!(!warnings.is_empty() && warnings.len() <= 2, "{warnings:?}");
    for (t, m) in &warnings {
        let rest = &m[m.find("at t = ").expect("a time") + 7..];
        let located: f64 = rest[..rest.find(' ').unwrap()].parse().unwrap();
        assert!(
            *t <= located && located <= t + 0.01,
            "step at {t}, located {located}: {m}"
        );
    }
}

/// At a tight tolerance the FMU's solver is DOP853: its FMU state (8 dense-output terms
/// instead of 5) goes through a serialized blob into an instance set up with another
/// tolerance and continues bit for bit; a blob of the previous version is refused.
#[test]
fn a_dop853_state_survives_serialization() {
    let serialize = |cs: &Cs, s: fmi2FMUstate| unsafe {
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(cs.c, s, &mut size), fmi2OK);
        let mut blob = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(cs.c, s, blob.as_mut_ptr() as *mut fmi2Byte, size),
            fmi2OK
        );
        blob
    };
    let run = |cs: &Cs| {
        (20..26)
            .map(|k| {
                assert_eq!(cs.step(k as f64 * 0.01, 0.01), fmi2OK, "{}", cs.last());
                cs.states().map(f64::to_bits)
            })
            .collect::<Vec<_>>()
    };
    let mut blobs = Vec::new();
    let mut firsts = Vec::new();
    for tol in [1e-8, 1e-10] {
        let cs = Cs::new(tol, SPEED);
        for k in 0..20 {
            assert_eq!(cs.step(k as f64 * 0.01, 0.01), fmi2OK);
        }
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        unsafe { assert_eq!(fmi2GetFMUstate(cs.c, &mut s), fmi2OK) };
        blobs.push(serialize(&cs, s));
        firsts.push(run(&cs));
    }
    // 3 more dense-output vectors of NX values.
    assert_eq!(blobs[1].len() - blobs[0].len(), 3 * NX * 8);
    // The two methods agree to within the looser tolerance.
    let (a, b) = (firsts[0].last().unwrap(), firsts[1].last().unwrap());
    let gap = max_rel_diff(&a.map(f64::from_bits), &b.map(f64::from_bits));
    assert!(gap < 1e-5, "{gap:e}");
    let blob = &blobs[1];
    let fresh = Cs::new(1e-6, &[]);
    unsafe {
        let mut t: fmi2FMUstate = std::ptr::null_mut();
        let st = fmi2DeSerializeFMUstate(
            fresh.c,
            blob.as_ptr() as *const fmi2Byte,
            blob.len(),
            &mut t,
        );
        assert_eq!(st, fmi2OK, "{}", fresh.last());
        assert_eq!(fmi2SetFMUstate(fresh.c, t), fmi2OK);
    }
    assert_eq!(
        run(&fresh),
        firsts[1],
        "the deserialized DOP853 steps differently"
    );
    // A blob of version 3 (no solver method) is refused, with the reason.
    let mut old = blob.clone();
    old[8..12].copy_from_slice(&3u32.to_le_bytes());
    let n = old.len() - 4;
    let sum = old[..n].iter().fold(0x811c_9dc5u32, |h, &b| {
        (h ^ b as u32).wrapping_mul(0x0100_0193)
    });
    old[n..].copy_from_slice(&sum.to_le_bytes());
    unsafe {
        let mut t: fmi2FMUstate = std::ptr::null_mut();
        let st =
            fmi2DeSerializeFMUstate(fresh.c, old.as_ptr() as *const fmi2Byte, old.len(), &mut t);
        assert_eq!(st, fmi2Error);
    }
    assert!(fresh.last().contains("version 3"), "{}", fresh.last());
}

/// `max_steps` bounds the work of one DoStep: a step that needs more internal steps ends with
/// fmi2Discard at the last accepted point (fmi2LastSuccessfulTime), the message names the
/// budget and the state that changes fastest; the state there is the solver's (a run with the
/// default budget to that time agrees to the tolerance), and the default budget runs the
/// whole step.
#[test]
fn a_step_past_max_steps_is_discarded_at_the_last_accepted_point() {
    let heated = [
        ("drive_mode", 2.0),
        ("v", 2.0),
        ("v_ref", 2.0),
        ("T_A", 360.0),
    ];
    let budget = [heated.as_slice(), &[("max_steps", 5.0)]].concat();
    let cs = Cs::new(1e-8, &budget);
    assert_eq!(cs.step(0.0, 1.0), fmi2Discard);
    let msg = cs.last();
    assert!(
        msg.contains("max_steps = 5") && msg.contains("fastest state"),
        "{msg}"
    );
    let mut reached = f64::NAN;
    assert_eq!(
        unsafe { fmi2GetRealStatus(cs.c, fmi2LastSuccessfulTime, &mut reached) },
        fmi2OK
    );
    assert!(reached > 0.0 && reached < 1.0, "{reached}");
    let x = cs.states();
    let full = Cs::new(1e-8, &heated);
    assert_eq!(full.step(0.0, reached), fmi2OK, "{}", full.last());
    let y = full.states();
    for i in 0..NX {
        assert!(
            (x[i] - y[i]).abs() <= 1e-6 * (1.0 + y[i].abs()),
            "state {i}: {} vs {}",
            x[i],
            y[i]
        );
    }
    let whole = Cs::new(1e-8, &heated);
    assert_eq!(whole.step(0.0, 1.0), fmi2OK, "{}", whole.last());
}

/// With the built-in soil forcing the outputs depend on time itself: their derivatives add the
/// explicit time part. The force the equations saw has a closed-form rate,
/// d/dt [delta1 sin(omega1 t + rho) + delta2_i sin(omega2 t + rho)]; the normal force (a
/// costly output, through the accelerations) is checked against a difference quotient of the
/// run itself.
#[test]
fn output_derivatives_include_the_forcings_explicit_time_part() {
    let (d1, w1, d2a, d2b, w2, rho) = (10.0, 200.0, 0.5, 1.5, 300.0, 0.3);
    let params = [
        ("drive_mode", 2.0),
        ("v", 2.0),
        ("v_ref", 2.0),
        ("delta1", d1),
        ("omega1", w1),
        ("delta2_A", d2a),
        ("delta2_B", d2b),
        ("omega2", w2),
        ("rho", rho),
    ];
    let cs = Cs::new(1e-12, &params);
    let t = 0.05;
    for k in 0..5 {
        assert_eq!(cs.step(k as f64 * 0.01, 0.01), fmi2OK, "{}", cs.last());
    }
    let names = ["F_A_applied", "F_B_applied", "N_A", "R_A_dot"];
    let dy = cs.output_derivatives(&names);
    let rate = |d2: f64| d1 * w1 * (w1 * t + rho).cos() + d2 * w2 * (w2 * t + rho).cos();
    for (i, d2) in [(0, d2a), (1, d2b)] {
        let want = rate(d2);
        assert!(
            (dy[i] - want).abs() <= 1e-6 * want.abs().max(1.0),
            "{}: {} vs {want}",
            names[i],
            dy[i]
        );
    }
    let fds = cs.rates_by_difference(t, &names, 1e-6);
    for i in 2..names.len() {
        let fd = fds[i];
        assert!(
            (fd - dy[i]).abs() <= 1e-3 * dy[i].abs().max(1e-2),
            "{}: {} vs finite difference {fd}",
            names[i],
            dy[i]
        );
    }
}
