//! Criterion benches of the model's hot paths: one evaluation of the equations of motion
//! (speed and torque drive), the same through the C ABI (fmi2SetContinuousStates +
//! fmi2GetDerivatives on an in-process instance), the full 9x9 Jacobian by dual numbers
//! through fmi2GetDirectionalDerivative, and the contact forces along the motion.
//! `cargo bench --bench derivatives` (about a minute).
use criterion::{criterion_group, criterion_main, Criterion};
use origami_robot::fmi2::types::*;
use origami_robot::model::{idx, DriveMode, Inputs, Lagrange8, Robot, RobotParams, NX};
use origami_robot::robot_fmu::{derivative_vr, state_vr};
use std::hint::black_box;
use std::time::Duration;
origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);

/// A representative moving state: driving at 2 m/s, turning, wheel A opening.
fn moving_state(robot: &Robot) -> [f64; NX] {
    let mut x = robot.default_state().unwrap();
    x[idx::V] = 2.0;
    x[idx::R_A] = 0.13;
    x[idx::R_A_DOT] = 0.1;
    x[idx::PHI_DOT] = 0.3;
    x
}

fn robot(mode: DriveMode) -> Robot {
    Robot::new(RobotParams {
        drive_mode: mode,
        ..RobotParams::default()
    })
    .unwrap()
}

fn derivatives(c: &mut Criterion) {
    for (name, mode) in [("speed", DriveMode::Speed), ("torque", DriveMode::Torque)] {
        let robot = robot(mode);
        let x = moving_state(&robot);
        let u = Inputs {
            tau_a: 0.05,
            tau_b: 0.04,
            f_a: 1.5,
            ..Inputs::default()
        };
        let mut dx = [0.0; NX];
        c.bench_function(&format!("derivatives/{name}"), |b| {
            b.iter(|| {
                black_box(
                    robot
                        .derivatives(black_box(&x), black_box(&u), &mut dx)
                        .unwrap(),
                );
                black_box(&dx);
            })
        });
    }
}

/// An instance of the robot FMU (no logger) through the exported fmi2Instantiate, in
/// continuous-time mode (speed drive, the default parameters).
unsafe fn me_instance() -> fmi2Component {
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let name = std::ffi::CString::new("bench").unwrap();
    let guid = std::ffi::CString::new(origami_robot::robot_fmu::GUID).unwrap();
    // SAFETY: valid strings and callbacks for the calls (the FMU copies what it keeps).
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2ModelExchange,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            0,
        );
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
        c
    }
}

/// The moving state of the FMU (speed drive).
unsafe fn fmu_state(c: fmi2Component) -> [f64; NX] {
    let mut x = [0.0; NX];
    // SAFETY: c is a live instance, x holds NX reals.
    unsafe {
        assert_eq!(
            fmi2GetContinuousStates(c, x.as_mut_ptr(), NX),
            fmi2Status::fmi2OK
        );
    }
    x[idx::V] = 2.0;
    x[idx::R_A] = 0.13;
    x[idx::R_A_DOT] = 0.1;
    x[idx::PHI_DOT] = 0.3;
    x
}

fn c_abi(c: &mut Criterion) {
    // SAFETY: one live instance, freed at the end; every pointer is valid for its call.
    unsafe {
        let inst = me_instance();
        let mut x = fmu_state(inst);
        let mut dx = [0.0; NX];
        let mut k = 0u64;
        // The state changes at every call, so that the FMU's cache cannot answer.
        c.bench_function("c_abi/set_states+get_derivatives", |b| {
            b.iter(|| {
                k += 1;
                x[idx::V] = 2.0 + 1e-9 * (k % 1000) as f64;
                fmi2SetContinuousStates(inst, x.as_ptr(), NX);
                black_box(fmi2GetDerivatives(inst, dx.as_mut_ptr(), NX));
            })
        });

        // Full 9x9 Jacobian d(xdot)/dx: one directional derivative per state.
        let unknowns: [u32; NX] = std::array::from_fn(derivative_vr);
        let knowns: [u32; NX] = std::array::from_fn(state_vr);
        let mut jac = [[0.0; NX]; NX];
        c.bench_function("jacobian/9_directional_derivatives", |b| {
            b.iter(|| {
                k += 1;
                x[idx::V] = 2.0 + 1e-9 * (k % 1000) as f64;
                fmi2SetContinuousStates(inst, x.as_ptr(), NX);
                for (j, col) in jac.iter_mut().enumerate() {
                    let st = fmi2GetDirectionalDerivative(
                        inst,
                        unknowns.as_ptr(),
                        NX,
                        &knowns[j],
                        1,
                        &1.0,
                        col.as_mut_ptr(),
                    );
                    debug_assert_eq!(st, fmi2Status::fmi2OK);
                }
                black_box(&jac);
            })
        });
        fmi2Terminate(inst);
        fmi2FreeInstance(inst);
    }
}

fn contact(c: &mut Criterion) {
    let robot = robot(DriveMode::Speed);
    let x = moving_state(&robot);
    let u = Inputs::default();
    let mut xdot = [0.0; NX];
    let d = robot.derivatives(&x, &u, &mut xdot).unwrap();
    let kkt = Lagrange8::new(&robot);
    c.bench_function("contact_forces_along", |b| {
        b.iter(|| {
            black_box(kkt.contact_forces_along(
                black_box(&x),
                black_box(&xdot),
                &u,
                [d.tau_a, d.tau_b],
            ))
        })
    });
}

fn config() -> Criterion {
    Criterion::default()
        .sample_size(30)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3))
}

criterion_group! {
    name = benches;
    config = config();
    targets = derivatives, c_abi, contact
}
criterion_main!(benches);
