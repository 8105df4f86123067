//! Whole-run timings of the model's hot paths, as ratios in one run (no timed tests).
//! `cargo run --release --example bench`
//! (The same runs as the FMU's on the model alone, the lower bounds of every FMU path:
//! `examples/alone.rs`.)
use num_dual::Dual64;
use origami_robot::fmi2::types::*;
use std::hint::black_box;
use std::time::Instant;

origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);
use origami_robot::integrate::{dopri5, Tolerances};
use origami_robot::model::{idx, DriveMode, Inputs, Lagrange8, Robot, RobotParams, NX};

fn time<F: FnMut()>(n: usize, mut f: F) -> f64 {
    for _ in 0..n / 10 {
        f();
    }
    let t = Instant::now();
    for _ in 0..n {
        f();
    }
    t.elapsed().as_secs_f64() / n as f64
}

fn main() {
    let p = RobotParams {
        drive_mode: DriveMode::Speed,
        ..RobotParams::default()
    };
    let robot = Robot::new(p).unwrap();
    let mut x = robot.default_state().unwrap();
    x[idx::V] = 2.0;
    x[idx::R_A] = 0.13;
    x[idx::R_A_DOT] = 0.1;
    x[idx::PHI_DOT] = 0.3;
    let u = Inputs::default();
    let mut dx = [0.0; NX];

    let t_f = time(1_000_000, || {
        black_box(
            robot
                .derivatives(black_box(&x), black_box(&u), &mut dx)
                .unwrap(),
        );
    });
    // Full Jacobian d(xdot)/dx: 9 forward-mode dual evaluations.
    let t_jac = time(100_000, || {
        for j in 0..NX {
            let xd: [Dual64; NX] =
                std::array::from_fn(|i| Dual64::new(x[i], if i == j { 1.0 } else { 0.0 }));
            let ud = u.map(Dual64::from);
            let mut dd = [Dual64::from(0.0); NX];
            black_box(robot.derivatives_unchecked(&xd, &ud, &mut dd));
        }
    });
    let kkt = Lagrange8::new(&robot);
    let t_kkt = time(2_000, || {
        black_box(kkt.reduced_accelerations(&x, &u, [0.0141, 0.0141]));
    });
    let mut xdot = [0.0; NX];
    let dv = robot.derivatives(&x, &u, &mut xdot).unwrap();
    let tau = [dv.tau_a, dv.tau_b];
    let t_contact_kkt = time(2_000, || {
        black_box(kkt.contact_forces(black_box(&x), &u, tau));
    });
    let t_contact = time(20_000, || {
        black_box(kkt.contact_forces_along(black_box(&x), &xdot, &u, tau));
    });
    // A whole run: 1 s of the Fig. 11 operating point with soil forcing, rtol 1e-8.
    let x0 = {
        let mut s = robot.default_state().unwrap();
        s[idx::V] = 2.0;
        s
    };
    let t0 = Instant::now();
    let mut evals = 0;
    let f = |t: f64, y: &[f64; NX], d: &mut [f64; NX]| {
        let ui = Inputs {
            f_a: 10.0 * (200.0 * t).sin() + 0.5 * (300.0 * t).sin(),
            ..u
        };
        robot.derivatives(y, &ui, d).map(|_| ())
    };
    let (_, st) = dopri5(f, 0.0, x0, 1.0, Tolerances::default(), |_, _| true).unwrap();
    evals += st.evaluations;
    let t_run = t0.elapsed().as_secs_f64();

    let t_fmi = fmi_per_call();
    let t_step = do_step_1ms();

    println!(
        "model derivatives (f64):              {:8.1} ns/call   (1.0x)",
        t_f * 1e9
    );
    println!(
        "Jacobian by 9 dual evaluations:       {:8.1} ns        ({:.1}x)",
        t_jac * 1e9,
        t_jac / t_f
    );
    println!(
        "KKT reference (8 coords, AD Hessian): {:8.1} ns        ({:.0}x)",
        t_kkt * 1e9,
        t_kkt / t_f
    );
    println!(
        "contact forces, KKT with contact rows (9 coords): {:8.1} ns ({:.0}x)",
        t_contact_kkt * 1e9,
        t_contact_kkt / t_f
    );
    println!(
        "contact forces, Lagrange residuals along the motion: {:8.1} ns ({:.0}x)",
        t_contact * 1e9,
        t_contact / t_f
    );
    println!(
        "fmi2SetContinuousStates + fmi2GetDerivatives (C ABI, in process): {:8.1} ns ({:.2}x)",
        t_fmi * 1e9,
        t_fmi / t_f
    );
    println!(
        "fmi2DoStep of 1 ms (Fig. 11 conditions, A at 360 K, tolerance 1e-6): {:8.2} us/step ({:.0}x one evaluation)",
        t_step * 1e6,
        t_step / t_f
    );
    println!(
        "1 s simulated with soil forcing (DOPRI5, rtol 1e-8): {:.1} ms, {} steps, {} evaluations ({:.0} ns/evaluation)",
        t_run * 1e3,
        st.accepted,
        evals,
        t_run / evals as f64 * 1e9
    );
}

/// An instance of the robot FMU (no logger) through the exported fmi2Instantiate.
unsafe fn instantiate(kind: fmi2Type) -> fmi2Component {
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let name = std::ffi::CString::new("bench").unwrap();
    let guid = std::ffi::CString::new(origami_robot::robot_fmu::GUID).unwrap();
    // SAFETY: valid strings and callbacks for the call (the FMU copies what it keeps).
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            kind,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            0,
        )
    }
}

/// fmi2DoStep of 1 ms in the Fig. 11 conditions (speed-driven at 2 m/s, wheel A heated to
/// 360 K, default tolerance 1e-6, lift-off ignored), over 2 s of simulated time: seconds per
/// step.
fn do_step_1ms() -> f64 {
    let vr = |n: &str| origami_robot::robot_fmu::vr_of(n).unwrap();
    unsafe {
        let c = instantiate(fmi2CoSimulation);
        assert!(!c.is_null());
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2SetInteger(c, &vr("drive_mode"), 1, &2);
        // Heated, wheel A lifts off the floor (fmi2Warning, once); the timing is of the steps.
        fmi2SetInteger(c, &vr("lift_off"), 1, &1);
        fmi2SetReal(c, &vr("v"), 1, &2.0);
        fmi2EnterInitializationMode(c);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        fmi2SetReal(c, &vr("T_A"), 1, &360.0);
        let n = 2000;
        let t0 = Instant::now();
        for k in 0..n {
            assert_eq!(fmi2DoStep(c, k as f64 * 1e-3, 1e-3, 1), fmi2Status::fmi2OK);
        }
        let t = t0.elapsed().as_secs_f64() / n as f64;
        fmi2Terminate(c);
        fmi2FreeInstance(c);
        t
    }
}

/// One SetContinuousStates + GetDerivatives pair through the exported C functions, with a
/// state that changes at every call (so the FMU's cache cannot answer).
fn fmi_per_call() -> f64 {
    unsafe {
        let c = instantiate(fmi2ModelExchange);
        assert!(!c.is_null());
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        let mut info = std::mem::zeroed::<fmi2EventInfo>();
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), fmi2Status::fmi2OK);
        let mut x = [0.0; NX];
        assert_eq!(
            fmi2GetContinuousStates(c, x.as_mut_ptr(), NX),
            fmi2Status::fmi2OK
        );
        let mut dx = [0.0; NX];
        let mut k = 0u64;
        let t = time(1_000_000, || {
            k += 1;
            x[idx::V] = 2.0 + 1e-9 * (k % 1000) as f64;
            fmi2SetContinuousStates(c, x.as_ptr(), NX);
            black_box(fmi2GetDerivatives(c, dx.as_mut_ptr(), NX));
        });
        fmi2Terminate(c);
        fmi2FreeInstance(c);
        t
    }
}
