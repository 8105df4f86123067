//! The FMI 3.0 layer in process: instantiation checks, values and arrays through the typed
//! getters and setters, FMU-state blobs (and their refusal across FMI versions), directional
//! against adjoint derivatives, and the same runs through FMI 3.0 and FMI 2.0 (bit for bit:
//! both layers drive the same instance core and solver).
use origami_robot::fmi3::types::*;
use origami_robot::fmu::FmuModel;
use origami_robot::robot_fmu::RobotFmu;
use origami_robot::steering_fmu::SteeringFmu;
use std::ffi::CString;
use std::ptr::{null, null_mut};

mod common;
use common::log::{callbacks, Log};
use common::log3::{logged, logger, Log3};
use fmi3Status::*;

mod r3 {
    origami_robot::fmi3_functions!(origami_robot::robot_fmu::RobotFmu);
}
mod r2 {
    origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);
}
mod s3 {
    origami_robot::fmi3_functions!(origami_robot::steering_fmu::SteeringFmu);
}
mod s2 {
    origami_robot::fmi2_functions!(origami_robot::steering_fmu::SteeringFmu);
}
mod h3 {
    origami_robot::fmi3_functions!(origami_robot::heater_fmu::HeaterFmu);
}
mod h2 {
    origami_robot::fmi2_functions!(origami_robot::heater_fmu::HeaterFmu);
}

fn vr<M: FmuModel>(name: &str) -> u32 {
    M::info()
        .vr_of(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// An FMI 3.0 instance of the robot with its log.
struct I3 {
    c: fmi3Instance,
    log: Box<Log3>,
    free: unsafe extern "C" fn(fmi3Instance),
}

impl Drop for I3 {
    fn drop(&mut self) {
        unsafe { (self.free)(self.c) }
    }
}

fn robot3(cs: bool) -> I3 {
    let log = Box::new(Log3::default());
    let (cb, env) = logger(&log);
    let name = CString::new("r3").unwrap();
    let token = CString::new(RobotFmu::info().token).unwrap();
    let c = unsafe {
        if cs {
            r3::fmi3InstantiateCoSimulation(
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
            r3::fmi3InstantiateModelExchange(name.as_ptr(), token.as_ptr(), null(), 0, 0, env, cb)
        }
    };
    assert!(!c.is_null(), "{:?}", log.borrow());
    I3 {
        c,
        log,
        free: r3::fmi3FreeInstance,
    }
}

fn steering3(cs: bool) -> I3 {
    let log = Box::new(Log3::default());
    let (cb, env) = logger(&log);
    let name = CString::new("s3").unwrap();
    let token = CString::new(SteeringFmu::info().token).unwrap();
    let c = unsafe {
        if cs {
            s3::fmi3InstantiateCoSimulation(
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
            s3::fmi3InstantiateModelExchange(name.as_ptr(), token.as_ptr(), null(), 0, 0, env, cb)
        }
    };
    assert!(!c.is_null(), "{:?}", log.borrow());
    I3 {
        c,
        log,
        free: s3::fmi3FreeInstance,
    }
}

fn get3(c: fmi3Instance, vrs: &[u32], n: usize) -> Vec<f64> {
    let mut v = vec![0.0; n];
    let s = unsafe { r3::fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n) };
    assert_eq!(s, fmi3OK);
    v
}

#[test]
fn instantiation_refuses_wrong_token_name_and_unsupported_flags() {
    let token = CString::new(RobotFmu::info().token).unwrap();
    let wrong = CString::new(RobotFmu::info().guid).unwrap();
    let name = CString::new("x").unwrap();
    let blank = CString::new("  ").unwrap();
    let cases: Vec<(&str, fmi3String, fmi3String, bool, &str)> = vec![
        (
            "the FMI 2.0 GUID",
            name.as_ptr(),
            wrong.as_ptr(),
            false,
            "wrong instantiationToken",
        ),
        (
            "NULL token",
            name.as_ptr(),
            null(),
            false,
            "missing instantiationToken",
        ),
        (
            "blank name",
            blank.as_ptr(),
            token.as_ptr(),
            false,
            "missing instance name",
        ),
        (
            "NULL name",
            null(),
            token.as_ptr(),
            false,
            "missing instance name",
        ),
        (
            "eventModeUsed",
            name.as_ptr(),
            token.as_ptr(),
            true,
            "hasEventMode",
        ),
    ];
    for (what, n, t, event_mode, expect) in cases {
        let log = Log3::default();
        let (cb, env) = logger(&log);
        let c = unsafe {
            r3::fmi3InstantiateCoSimulation(
                n,
                t,
                null(),
                0,
                0,
                event_mode as u8,
                0,
                null(),
                0,
                env,
                cb,
                None,
            )
        };
        assert!(c.is_null(), "{what}");
        assert!(logged(&log, expect), "{what}: {:?}", log.borrow());
        assert_eq!(log.borrow()[0].status, fmi3Error as i32, "{what}");
    }
    // Required intermediate variables: no intermediate update.
    let log = Log3::default();
    let (cb, env) = logger(&log);
    let vrs = [0u32];
    let c = unsafe {
        r3::fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            vrs.as_ptr(),
            1,
            env,
            cb,
            None,
        )
    };
    assert!(c.is_null());
    assert!(logged(&log, "providesIntermediateUpdate"));
}

#[test]
fn version_and_counts() {
    let v = unsafe { std::ffi::CStr::from_ptr(r3::fmi3GetVersion()) };
    assert_eq!(v.to_str().unwrap(), "3.0");
    let i = robot3(false);
    let (mut nx, mut nz) = (0usize, 0usize);
    unsafe {
        assert_eq!(r3::fmi3GetNumberOfContinuousStates(i.c, &mut nx), fmi3OK);
        assert_eq!(r3::fmi3GetNumberOfEventIndicators(i.c, &mut nz), fmi3OK);
    }
    assert_eq!(nx, RobotFmu::info().nx);
    assert_eq!(nz, RobotFmu::info().event_indicators.len());
    assert_eq!((nx, nz), (9, 2));
}

#[test]
fn float64_int32_int64_round_trips_and_type_checks() {
    let i = robot3(false);
    let c = i.c;
    // A parameter, an input and a state: the bits come back.
    let vrs = [
        vr::<RobotFmu>("T_A"),
        vr::<RobotFmu>("R_A"),
        vr::<RobotFmu>("v_ref"),
    ];
    let vals = [301.25, 0.13, -0.0];
    unsafe {
        assert_eq!(
            r3::fmi3SetFloat64(c, vrs.as_ptr(), 3, vals.as_ptr(), 3),
            fmi3OK
        );
    }
    let back = get3(c, &vrs, 3);
    for (a, b) in back.iter().zip(vals) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
    // Enumerations are Int64: drive_mode = speed (2) and back.
    let dm = vr::<RobotFmu>("drive_mode");
    unsafe {
        let mut v = [0i64];
        assert_eq!(r3::fmi3GetInt64(c, &dm, 1, v.as_mut_ptr(), 1), fmi3OK);
        let start = v[0];
        let other = if start == 1 { 2 } else { 1 };
        assert_eq!(r3::fmi3SetInt64(c, &dm, 1, &other, 1), fmi3OK);
        assert_eq!(r3::fmi3GetInt64(c, &dm, 1, v.as_mut_ptr(), 1), fmi3OK);
        assert_eq!(v[0], other);
        // ... and not Int32, and no value outside i32.
        let mut w = [0i32];
        assert_eq!(r3::fmi3GetInt32(c, &dm, 1, w.as_mut_ptr(), 1), fmi3Error);
    }
    assert!(logged(&i.log, "enumerations are read and written as Int64"));
    assert_eq!(
        unsafe { r3::mode_of(c) },
        Some(origami_robot::fmi3::state::ModelState::TERMINATED)
    );
}

#[test]
fn wrong_counts_nulls_and_nan_are_errors_that_terminate() {
    use origami_robot::fmi3::state::ModelState;
    let vr_t = vr::<RobotFmu>("T_A");
    type Case = (&'static str, fn(fmi3Instance) -> fmi3Status, &'static str);
    let cases: Vec<Case> = vec![
        (
            "nValues too large",
            |c| unsafe { r3::fmi3SetFloat64(c, &vr::<RobotFmu>("T_A"), 1, [1.0, 2.0].as_ptr(), 2) },
            "nValues = 2",
        ),
        (
            "NULL values",
            |c| unsafe { r3::fmi3GetFloat64(c, &vr::<RobotFmu>("T_A"), 1, null_mut(), 1) },
            "values is NULL",
        ),
        (
            "NaN",
            |c| unsafe { r3::fmi3SetFloat64(c, &vr::<RobotFmu>("T_A"), 1, &f64::NAN, 1) },
            "not a finite number",
        ),
        (
            "unknown vr",
            |c| unsafe { r3::fmi3GetFloat64(c, &100_000, 1, [0.0].as_mut_ptr(), 1) },
            "unknown value reference",
        ),
        (
            "Float32",
            |c| unsafe {
                r3::fmi3GetFloat32(c, &vr::<RobotFmu>("T_A"), 1, [0.0f32].as_mut_ptr(), 1)
            },
            "not Float32",
        ),
        (
            "a calculated output in Instantiated",
            |c| unsafe {
                r3::fmi3GetFloat64(c, &vr::<RobotFmu>("E_kin"), 1, [0.0].as_mut_ptr(), 1)
            },
            "cannot be read in state Instantiated",
        ),
        (
            "DoStep before initialization",
            |c| unsafe {
                let (mut a, mut b, mut d, mut t) = (0, 0, 0, 0.0);
                r3::fmi3DoStep(c, 0.0, 0.1, 0, &mut a, &mut b, &mut d, &mut t)
            },
            "illegal call sequence",
        ),
        (
            "clocks",
            |c| unsafe { r3::fmi3GetShiftDecimal(c, null(), 0, null_mut()) },
            "no clocks",
        ),
        (
            "configuration mode",
            |c| unsafe { r3::fmi3EnterConfigurationMode(c) },
            "no structural parameters",
        ),
        (
            "per-element dependencies",
            |c| unsafe {
                let mut n = 0;
                r3::fmi3GetNumberOfVariableDependencies(c, 0, &mut n)
            },
            "providesPerElementDependencies",
        ),
    ];
    for (what, call, expect) in cases {
        let i = robot3(true);
        assert_eq!(call(i.c), fmi3Error, "{what}");
        assert!(logged(&i.log, expect), "{what}: {:?}", i.log.borrow());
        // fmi3Error: the instance is in Terminated, where values can still be read and
        // fmi3Reset starts again.
        assert_eq!(
            unsafe { r3::mode_of(i.c) },
            Some(ModelState::TERMINATED),
            "{what}"
        );
        assert_eq!(get3(i.c, &[vr_t], 1)[0], 288.0, "{what}");
        assert_eq!(unsafe { r3::fmi3Reset(i.c) }, fmi3OK);
        assert_eq!(unsafe { r3::mode_of(i.c) }, Some(ModelState::INSTANTIATED));
    }
    // NULL instance: an error, nobody to log to.
    assert_eq!(unsafe { r3::fmi3Terminate(null_mut()) }, fmi3Error);
    unsafe { r3::fmi3FreeInstance(null_mut()) };
}

#[test]
fn a_panic_is_fatal_and_leaves_only_free_instance() {
    let i = robot3(false);
    assert_eq!(
        unsafe { r3::guarded_for_tests(i.c, || panic!("boom")) },
        fmi3Fatal
    );
    assert!(logged(&i.log, "internal error (panic): boom"));
    assert_eq!(unsafe { r3::fmi3Reset(i.c) }, fmi3Error);
}

fn init(c: fmi3Instance, stop: f64) {
    unsafe {
        assert_eq!(
            r3::fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, stop),
            fmi3OK
        );
        assert_eq!(r3::fmi3ExitInitializationMode(c), fmi3OK);
    }
}

#[test]
fn time_and_event_indicator_variables() {
    use origami_robot::fmi3::view::{indicator_vr, time_vr};
    let i = robot3(false);
    init(i.c, 1.0);
    unsafe {
        assert_eq!(r3::fmi3EnterContinuousTimeMode(i.c), fmi3OK);
        assert_eq!(r3::fmi3SetTime(i.c, 0.25), fmi3OK);
    }
    let tv = time_vr::<RobotFmu>();
    let zv = [indicator_vr::<RobotFmu>(0), indicator_vr::<RobotFmu>(1)];
    assert_eq!(get3(i.c, &[tv], 1), vec![0.25]);
    let z_vars = get3(i.c, &zv, 2);
    let mut z = [0.0; 2];
    assert_eq!(
        unsafe { r3::fmi3GetEventIndicators(i.c, z.as_mut_ptr(), 2) },
        fmi3OK
    );
    assert_eq!(z_vars, z.to_vec());
    assert!(
        z[0] > 0.0 && z[1] > 0.0,
        "the robot stands on the floor: {z:?}"
    );
    // time cannot be set.
    assert_eq!(
        unsafe { r3::fmi3SetFloat64(i.c, &tv, 1, &1.0, 1) },
        fmi3Error
    );
    assert!(logged(&i.log, "time (value reference"));
}

#[test]
fn waypoint_arrays_are_the_fmi2_scalars() {
    use origami_robot::steering::N_WP_MAX;
    let x_wp = vr::<SteeringFmu>("x_wp[1]");
    let y_wp = vr::<SteeringFmu>("y_wp[1]");
    let i = steering3(true);
    let c = i.c;
    let xs: Vec<f64> = (0..N_WP_MAX).map(|k| 0.5 * k as f64).collect();
    let ys: Vec<f64> = (0..N_WP_MAX).map(|k| -0.25 * k as f64 + 1.0).collect();
    let both = [x_wp, y_wp];
    let mut vals = xs.clone();
    vals.extend(&ys);
    unsafe {
        assert_eq!(
            s3::fmi3SetFloat64(c, both.as_ptr(), 2, vals.as_ptr(), 2 * N_WP_MAX),
            fmi3OK
        );
        let mut back = vec![0.0; 2 * N_WP_MAX];
        assert_eq!(
            s3::fmi3GetFloat64(c, both.as_ptr(), 2, back.as_mut_ptr(), 2 * N_WP_MAX),
            fmi3OK
        );
        assert_eq!(back, vals);
        let n_wp = vr::<SteeringFmu>("n_wp");
        assert_eq!(s3::fmi3SetInt32(c, &n_wp, 1, &7, 1), fmi3OK);
        let mut n = 0;
        assert_eq!(s3::fmi3GetInt32(c, &n_wp, 1, &mut n, 1), fmi3OK);
        assert_eq!(n, 7);
    }
    // The same values through FMI 2.0 scalars give the same parameters: the blob of the
    // FMI 2.0 instance holds the same parameter bytes as the FMI 3.0 one.
    let log = Box::new(Log::default());
    let f = Box::new(callbacks(&log));
    let name = CString::new("s2").unwrap();
    let guid = CString::new(SteeringFmu::info().guid).unwrap();
    let c2 = unsafe { s2::fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &*f, 0, 0) };
    assert!(!c2.is_null());
    let scalars: Vec<u32> = (0..N_WP_MAX)
        .flat_map(|k| [x_wp + 2 * k as u32, y_wp + 2 * k as u32])
        .collect();
    let inter: Vec<f64> = (0..N_WP_MAX).flat_map(|k| [xs[k], ys[k]]).collect();
    unsafe {
        assert_eq!(
            s2::fmi2SetReal(c2, scalars.as_ptr(), scalars.len(), inter.as_ptr()),
            origami_robot::fmi2::types::fmi2Status::fmi2OK
        );
        let n_wp = vr::<SteeringFmu>("n_wp");
        s2::fmi2SetInteger(c2, &n_wp, 1, &7);
    }
    let p3 = blob3(
        c,
        s3::fmi3GetFMUState,
        s3::fmi3SerializedFMUStateSize,
        s3::fmi3SerializeFMUState,
    );
    let p2 = blob2(
        c2,
        s2::fmi2GetFMUstate,
        s2::fmi2SerializedFMUstateSize,
        s2::fmi2SerializeFMUstate,
    );
    // Same parameters at the end of both blobs (the last 8 * n_real + 4 bytes, checksum aside).
    let n_params = 8 * 32 * 2;
    assert_eq!(
        &p3[p3.len() - 4 - n_params..p3.len() - 4],
        &p2[p2.len() - 4 - n_params..p2.len() - 4]
    );
    unsafe { s2::fmi2FreeInstance(c2) };
    // An element's value reference is not an FMI 3.0 variable.
    let second = x_wp + 2;
    let mut v = 0.0;
    assert_eq!(
        unsafe { s3::fmi3GetFloat64(c, &second, 1, &mut v, 1) },
        fmi3Error
    );
    assert!(logged(&i.log, "element 2 of the array x_wp"));
}

type GetState3 = unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status;
type Size3 = unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut usize) -> fmi3Status;
type Ser3 = unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut u8, usize) -> fmi3Status;

fn blob3(c: fmi3Instance, get: GetState3, size: Size3, ser: Ser3) -> Vec<u8> {
    unsafe {
        let mut s = null_mut();
        assert_eq!(get(c, &mut s), fmi3OK);
        let mut n = 0;
        assert_eq!(size(c, s, &mut n), fmi3OK);
        let mut b = vec![0u8; n];
        assert_eq!(ser(c, s, b.as_mut_ptr(), n), fmi3OK);
        b
    }
}

use origami_robot::fmi2::types::{fmi2Component, fmi2FMUstate, fmi2Status};
type GetState2 = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
type Size2 = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
type Ser2 =
    unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut libc::c_char, usize) -> fmi2Status;

fn blob2(c: fmi2Component, get: GetState2, size: Size2, ser: Ser2) -> Vec<u8> {
    unsafe {
        let mut s = null_mut();
        assert_eq!(get(c, &mut s), fmi2Status::fmi2OK);
        let mut n = 0;
        assert_eq!(size(c, s, &mut n), fmi2Status::fmi2OK);
        let mut b = vec![0u8; n];
        assert_eq!(
            ser(c, s, b.as_mut_ptr() as *mut libc::c_char, n),
            fmi2Status::fmi2OK
        );
        b
    }
}

/// A Co-Simulation robot with the wheels driven, `n` steps of `h`.
fn drive3(c: fmi3Instance, from: f64, n: usize, h: f64) -> f64 {
    let mut t = from;
    for _ in 0..n {
        let (mut e, mut term, mut early, mut last) = (9, 9, 9, 0.0);
        let s = unsafe { r3::fmi3DoStep(c, t, h, 0, &mut e, &mut term, &mut early, &mut last) };
        assert_eq!(s, fmi3OK);
        assert_eq!((e, term, early), (0, 0, 0));
        assert_eq!(last, t + h);
        t = last;
    }
    t
}

fn robot2(
    cs: bool,
) -> (
    fmi2Component,
    Box<Log>,
    Box<origami_robot::fmi2::types::fmi2CallbackFunctions>,
) {
    let log = Box::new(Log::default());
    let f = Box::new(callbacks(&log));
    let name = CString::new("r2").unwrap();
    let guid = CString::new(RobotFmu::info().guid).unwrap();
    let c =
        unsafe { r2::fmi2Instantiate(name.as_ptr(), cs as i32, guid.as_ptr(), null(), &*f, 0, 0) };
    assert!(!c.is_null());
    (c, log, f)
}

#[test]
fn fmu_state_blobs_round_trip_and_are_refused_across_versions() {
    let torque = [vr::<RobotFmu>("tau_A"), vr::<RobotFmu>("tau_B")];
    let i = robot3(true);
    let c = i.c;
    init(c, 10.0);
    unsafe { r3::fmi3SetFloat64(c, torque.as_ptr(), 2, [0.02, 0.01].as_ptr(), 2) };
    let t = drive3(c, 0.0, 10, 0.01);
    let blob = blob3(
        c,
        r3::fmi3GetFMUState,
        r3::fmi3SerializedFMUStateSize,
        r3::fmi3SerializeFMUState,
    );
    assert_eq!(&blob[..8], b"RSFMI3ST");
    let outs: Vec<u32> = ["x", "y", "Phi", "R_A", "v"]
        .iter()
        .map(|n| vr::<RobotFmu>(n))
        .collect();
    drive3(c, t, 10, 0.01);
    let after = get3(c, &outs, outs.len());
    // Back through the deserialized blob: the same 10 steps give the same bits.
    unsafe {
        let mut s = null_mut();
        assert_eq!(
            r3::fmi3DeserializeFMUState(c, blob.as_ptr(), blob.len(), &mut s),
            fmi3OK
        );
        assert_eq!(r3::fmi3SetFMUState(c, s), fmi3OK);
        assert_eq!(r3::fmi3FreeFMUState(c, &mut s), fmi3OK);
        assert!(s.is_null());
    }
    drive3(c, t, 10, 0.01);
    let again = get3(c, &outs, outs.len());
    assert_eq!(
        again.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        after.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    // A corrupted blob is refused by its checksum.
    let mut bad = blob.clone();
    let mid = bad.len() / 2;
    bad[mid] ^= 0x40;
    let mut s = null_mut();
    assert_eq!(
        unsafe { r3::fmi3DeserializeFMUState(c, bad.as_ptr(), bad.len(), &mut s) },
        fmi3Error
    );
    assert!(logged(&i.log, "checksum mismatch"));
    // The FMI 2.0 FMU refuses the FMI 3.0 blob, and the other way round, naming the version.
    let (c2, log2, _f) = robot2(true);
    let mut s2 = null_mut();
    let st = unsafe {
        r2::fmi2DeSerializeFMUstate(
            c2,
            blob.as_ptr() as *const libc::c_char,
            blob.len(),
            &mut s2,
        )
    };
    assert_eq!(st, fmi2Status::fmi2Error);
    assert!(log2.borrow().iter().any(|r| r
        .message
        .contains("this is a serialized FMI 3.0 FMU state; an FMI 2.0 FMU cannot restore it")));
    let blob_2 = blob2(
        c2,
        r2::fmi2GetFMUstate,
        r2::fmi2SerializedFMUstateSize,
        r2::fmi2SerializeFMUstate,
    );
    assert_eq!(&blob_2[..8], b"RSFMI2ST");
    let j = robot3(true);
    let mut s = null_mut();
    assert_eq!(
        unsafe { r3::fmi3DeserializeFMUState(j.c, blob_2.as_ptr(), blob_2.len(), &mut s) },
        fmi3Error
    );
    assert!(logged(
        &j.log,
        "this is a serialized FMI 2.0 FMU state; an FMI 3.0 FMU cannot restore it"
    ));
    unsafe { r2::fmi2FreeInstance(c2) };
}

/// The Jacobian d(unknowns)/d(knowns) by columns (directional) and by rows (adjoint).
#[test]
fn adjoint_is_the_transposed_directional_derivative() {
    let i = robot3(false);
    let c = i.c;
    init(c, 1.0);
    let info = RobotFmu::info();
    unsafe {
        r3::fmi3EnterContinuousTimeMode(c);
        r3::fmi3SetFloat64(c, &vr::<RobotFmu>("tau_A"), 1, &0.03, 1);
    }
    let knowns: Vec<u32> = (0..info.nx)
        .map(|k| info.state_vr(k))
        .chain((0..info.nu).map(|k| info.input_vr(k)))
        .collect();
    let unknowns: Vec<u32> = (0..info.nx)
        .map(|k| info.derivative_vr(k))
        .chain(
            ["v", "E_kin", "omega_A", "theta"]
                .iter()
                .map(|n| vr::<RobotFmu>(n)),
        )
        .collect();
    let (nk, nu) = (knowns.len(), unknowns.len());
    // Column k: directional with unit seed on known k; row j: adjoint with unit seed on j.
    let mut by_col = vec![vec![0.0; nk]; nu];
    for k in 0..nk {
        let mut seed = vec![0.0; nk];
        seed[k] = 1.0;
        let mut col = vec![0.0; nu];
        let s = unsafe {
            r3::fmi3GetDirectionalDerivative(
                c,
                unknowns.as_ptr(),
                nu,
                knowns.as_ptr(),
                nk,
                seed.as_ptr(),
                nk,
                col.as_mut_ptr(),
                nu,
            )
        };
        assert_eq!(s, fmi3OK);
        for j in 0..nu {
            by_col[j][k] = col[j];
        }
    }
    let mut nonzero = 0;
    for j in 0..nu {
        let mut seed = vec![0.0; nu];
        seed[j] = 1.0;
        let mut row = vec![0.0; nk];
        let s = unsafe {
            r3::fmi3GetAdjointDerivative(
                c,
                unknowns.as_ptr(),
                nu,
                knowns.as_ptr(),
                nk,
                seed.as_ptr(),
                nu,
                row.as_mut_ptr(),
                nk,
            )
        };
        assert_eq!(s, fmi3OK);
        for k in 0..nk {
            // Equal as numbers (an exact zero may come back as -0.0 from one and 0.0 from the
            // other: 1 * (-0.0) + 0 * ... = +0.0).
            assert_eq!(row[k], by_col[j][k], "J[{j}][{k}]");
            if row[k] != 0.0 {
                assert_eq!(row[k].to_bits(), by_col[j][k].to_bits(), "J[{j}][{k}]");
            }
            nonzero += (row[k] != 0.0) as usize;
        }
    }
    assert!(
        nonzero > 20,
        "a Jacobian with {nonzero} nonzero entries is suspicious"
    );
    // Random directions: v . (J w) = (J^T v) . w to rounding.
    let mut rng = common::Rng(12);
    for _ in 0..5 {
        let w: Vec<f64> = (0..nk).map(|_| rng.uniform(-1.0, 1.0)).collect();
        let v: Vec<f64> = (0..nu).map(|_| rng.uniform(-1.0, 1.0)).collect();
        let mut jw = vec![0.0; nu];
        let mut jtv = vec![0.0; nk];
        unsafe {
            r3::fmi3GetDirectionalDerivative(
                c,
                unknowns.as_ptr(),
                nu,
                knowns.as_ptr(),
                nk,
                w.as_ptr(),
                nk,
                jw.as_mut_ptr(),
                nu,
            );
            r3::fmi3GetAdjointDerivative(
                c,
                unknowns.as_ptr(),
                nu,
                knowns.as_ptr(),
                nk,
                v.as_ptr(),
                nu,
                jtv.as_mut_ptr(),
                nk,
            );
        }
        let a: f64 = v.iter().zip(&jw).map(|(x, y)| x * y).sum();
        let b: f64 = jtv.iter().zip(&w).map(|(x, y)| x * y).sum();
        let scale: f64 = by_col
            .iter()
            .flatten()
            .map(|x| x.abs())
            .sum::<f64>()
            .max(1.0);
        assert!((a - b).abs() <= 1e-12 * scale, "{a} vs {b}");
    }
    // The FMI 2.0 layer gives the same columns.
    let (c2, _l, _f) = robot2(false);
    unsafe {
        r2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 1, 1.0);
        r2::fmi2EnterInitializationMode(c2);
        r2::fmi2ExitInitializationMode(c2);
        r2::fmi2EnterContinuousTimeMode(c2);
        r2::fmi2SetReal(c2, &vr::<RobotFmu>("tau_A"), 1, &0.03);
        for k in 0..nk {
            let mut col = vec![0.0; nu];
            r2::fmi2GetDirectionalDerivative(
                c2,
                unknowns.as_ptr(),
                nu,
                &knowns[k],
                1,
                &1.0,
                col.as_mut_ptr(),
            );
            for j in 0..nu {
                assert_eq!(col[j].to_bits(), by_col[j][k].to_bits());
            }
        }
        r2::fmi2FreeInstance(c2);
    }
    // Wrong seed length: refused.
    let s = unsafe {
        r3::fmi3GetAdjointDerivative(
            c,
            unknowns.as_ptr(),
            nu,
            knowns.as_ptr(),
            nk,
            [1.0].as_ptr(),
            1,
            [0.0; 64].as_mut_ptr(),
            nk,
        )
    };
    assert_eq!(s, fmi3Error);
    assert!(logged(&i.log, "nSeed = 1"));
}

#[test]
fn model_exchange_equals_fmi2_bit_for_bit() {
    // The same explicit-Euler run through both layers' Model Exchange functions.
    let nx = RobotFmu::info().nx;
    let tau = vr::<RobotFmu>("tau_A");
    let i = robot3(false);
    let c = i.c;
    init(c, 1.0);
    let (c2, _l, _f) = robot2(false);
    let outs: Vec<u32> = ["x", "Phi", "R_A", "E_total"]
        .iter()
        .map(|n| vr::<RobotFmu>(n))
        .collect();
    unsafe {
        r2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 1, 1.0);
        r2::fmi2EnterInitializationMode(c2);
        r2::fmi2ExitInitializationMode(c2);
        let (mut need, mut term, mut nom, mut val, mut def, mut next) = (0, 0, 0, 0, 0, 0.0);
        assert_eq!(
            r3::fmi3UpdateDiscreteStates(
                c, &mut need, &mut term, &mut nom, &mut val, &mut def, &mut next
            ),
            fmi3OK
        );
        assert_eq!((need, term, def), (0, 0, 0));
        r3::fmi3EnterContinuousTimeMode(c);
        r2::fmi2EnterContinuousTimeMode(c2);
        r3::fmi3SetFloat64(c, &tau, 1, &0.02, 1);
        r2::fmi2SetReal(c2, &tau, 1, &0.02);
        let mut x = vec![0.0; nx];
        let mut dx = vec![0.0; nx];
        let mut x2 = vec![0.0; nx];
        let mut dx2 = vec![0.0; nx];
        r3::fmi3GetContinuousStates(c, x.as_mut_ptr(), nx);
        r2::fmi2GetContinuousStates(c2, x2.as_mut_ptr(), nx);
        let h = 1e-4;
        for k in 1..=2000 {
            let t = k as f64 * h;
            assert_eq!(
                r3::fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), nx),
                fmi3OK
            );
            r2::fmi2GetDerivatives(c2, dx2.as_mut_ptr(), nx);
            for j in 0..nx {
                x[j] += h * dx[j];
                x2[j] += h * dx2[j];
            }
            r3::fmi3SetTime(c, t);
            r2::fmi2SetTime(c2, t);
            assert_eq!(r3::fmi3SetContinuousStates(c, x.as_ptr(), nx), fmi3OK);
            r2::fmi2SetContinuousStates(c2, x2.as_ptr(), nx);
            let (mut enter, mut stop) = (9, 9);
            assert_eq!(
                r3::fmi3CompletedIntegratorStep(c, 1, &mut enter, &mut stop),
                fmi3OK
            );
            assert_eq!((enter, stop), (0, 0));
        }
        let a = get3(c, &outs, outs.len());
        let mut b = vec![0.0; outs.len()];
        r2::fmi2GetReal(c2, outs.as_ptr(), outs.len(), b.as_mut_ptr());
        assert_eq!(
            a.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            b.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
        assert!(a[0] != 0.0, "the robot moved: {a:?}");
        let mut nominals = vec![0.0; nx];
        assert_eq!(
            r3::fmi3GetNominalsOfContinuousStates(c, nominals.as_mut_ptr(), nx),
            fmi3OK
        );
        assert!(nominals.iter().all(|v| *v > 0.0));
        assert_eq!(r3::fmi3EnterEventMode(c), fmi3OK);
        assert_eq!(r3::fmi3Terminate(c), fmi3OK);
        r2::fmi2FreeInstance(c2);
    }
}

#[test]
fn co_simulation_equals_fmi2_bit_for_bit() {
    let torque = [vr::<RobotFmu>("tau_A"), vr::<RobotFmu>("tau_B")];
    let outs: Vec<u32> = ["x", "y", "Phi", "R_A", "R_B", "v", "E_total"]
        .iter()
        .map(|n| vr::<RobotFmu>(n))
        .collect();
    let i = robot3(true);
    let c = i.c;
    init(c, 5.0);
    let (c2, _l, _f) = robot2(true);
    unsafe {
        r2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 1, 5.0);
        r2::fmi2EnterInitializationMode(c2);
        r2::fmi2ExitInitializationMode(c2);
    }
    let mut t = 0.0;
    for k in 0..200 {
        // Inputs change every 20 steps (the solver restarts there in both layers).
        if k % 20 == 0 {
            let u = [0.02 * (k as f64 / 200.0), 0.01];
            unsafe {
                r3::fmi3SetFloat64(c, torque.as_ptr(), 2, u.as_ptr(), 2);
                r2::fmi2SetReal(c2, torque.as_ptr(), 2, u.as_ptr());
            }
        }
        t = drive3(c, t, 1, 0.01);
        unsafe { assert_eq!(r2::fmi2DoStep(c2, t - 0.01, 0.01, 0), fmi2Status::fmi2OK) };
        let a = get3(c, &outs, outs.len());
        let mut b = vec![0.0; outs.len()];
        unsafe { r2::fmi2GetReal(c2, outs.as_ptr(), outs.len(), b.as_mut_ptr()) };
        assert_eq!(
            a.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            b.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            "step {k}"
        );
    }
    // Output derivatives: the same as FMI 2.0's.
    let order = [1i32; 7];
    let mut d3 = [0.0; 7];
    let mut d2 = [0.0; 7];
    unsafe {
        assert_eq!(
            r3::fmi3GetOutputDerivatives(c, outs.as_ptr(), 7, order.as_ptr(), d3.as_mut_ptr(), 7),
            fmi3OK
        );
        r2::fmi2GetRealOutputDerivatives(c2, outs.as_ptr(), 7, order.as_ptr(), d2.as_mut_ptr());
        r2::fmi2FreeInstance(c2);
    }
    assert_eq!(d3, d2);
    assert!(d3[0] != 0.0);
}

#[test]
fn sampled_controller_and_heater_co_simulation_equal_fmi2() {
    use origami_robot::heater_fmu::HeaterFmu;
    // Steering: time events inside the steps; the held outputs agree bit for bit.
    let s3i = steering3(true);
    let c = s3i.c;
    let log = Box::new(Log::default());
    let f = Box::new(callbacks(&log));
    let name = CString::new("s2").unwrap();
    let guid = CString::new(SteeringFmu::info().guid).unwrap();
    let c2 = unsafe { s2::fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &*f, 0, 0) };
    let outs: Vec<u32> = ["I_A", "I_B", "mode", "waypoint", "heading_error"]
        .iter()
        .map(|n| vr::<SteeringFmu>(n))
        .collect();
    let phi = vr::<SteeringFmu>("Phi");
    unsafe {
        assert_eq!(
            s3::fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 20.0),
            fmi3OK
        );
        assert_eq!(s3::fmi3ExitInitializationMode(c), fmi3OK);
        s2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 1, 20.0);
        s2::fmi2EnterInitializationMode(c2);
        s2::fmi2ExitInitializationMode(c2);
        let mut t = 0.0;
        let mut changed = 0;
        let mut last_mode = f64::NAN;
        for k in 0..400 {
            let p = 0.01 * k as f64;
            s3::fmi3SetFloat64(c, &phi, 1, &p, 1);
            s2::fmi2SetReal(c2, &phi, 1, &p);
            let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
            let st3 = s3::fmi3DoStep(c, t, 0.05, 0, &mut e, &mut term, &mut early, &mut last);
            let st2 = s2::fmi2DoStep(c2, t, 0.05, 0);
            // The controller's reports (a waypoint given up, ...) are logged; the steps are OK.
            assert_eq!(st3 as i32, st2 as i32, "t = {t}: {:?}", s3i.log.borrow());
            assert_eq!(st3, fmi3OK);
            assert_eq!((e, term, early), (0, 0, 0));
            t = last;
            let mut a = vec![0.0; outs.len()];
            let mut b = vec![0.0; outs.len()];
            s3::fmi3GetFloat64(c, outs.as_ptr(), outs.len(), a.as_mut_ptr(), outs.len());
            s2::fmi2GetReal(c2, outs.as_ptr(), outs.len(), b.as_mut_ptr());
            assert_eq!(a, b, "t = {t}");
            if a[2] != last_mode {
                changed += 1;
                last_mode = a[2];
            }
        }
        assert!(changed >= 2, "the controller never changed mode");
        s2::fmi2FreeInstance(c2);
    }
    // Heater: a short CS run with currents on.
    let log3 = Box::new(Log3::default());
    let (cb, env) = logger(&log3);
    let token = CString::new(HeaterFmu::info().token).unwrap();
    let name = CString::new("h3").unwrap();
    let c = unsafe {
        h3::fmi3InstantiateCoSimulation(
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
    };
    let f = Box::new(callbacks(&log));
    let guid = CString::new(HeaterFmu::info().guid).unwrap();
    let c2 = unsafe { h2::fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &*f, 0, 0) };
    let i_a = vr::<HeaterFmu>("I_A");
    let outs: Vec<u32> = ["T_A", "T_B", "P_el"]
        .iter()
        .map(|n| vr::<HeaterFmu>(n))
        .collect();
    unsafe {
        h3::fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0);
        h3::fmi3ExitInitializationMode(c);
        h2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0);
        h2::fmi2EnterInitializationMode(c2);
        h2::fmi2ExitInitializationMode(c2);
        h3::fmi3SetFloat64(c, &i_a, 1, &1.5, 1);
        h2::fmi2SetReal(c2, &i_a, 1, &1.5);
        let mut t = 0.0;
        for _ in 0..50 {
            let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
            let s3 = h3::fmi3DoStep(c, t, 0.1, 0, &mut e, &mut term, &mut early, &mut last);
            let s2 = h2::fmi2DoStep(c2, t, 0.1, 0);
            assert_eq!(s3 as i32, s2 as i32, "{:?}", log3.borrow());
            assert_eq!(s3, fmi3OK);
            t = last;
        }
        let mut a = vec![0.0; 3];
        let mut b = vec![0.0; 3];
        h3::fmi3GetFloat64(c, outs.as_ptr(), 3, a.as_mut_ptr(), 3);
        h2::fmi2GetReal(c2, outs.as_ptr(), 3, b.as_mut_ptr());
        assert_eq!(a, b);
        assert!(a[0] > 290.0, "the heated wheel warmed up: {a:?}");
        h3::fmi3FreeInstance(c);
        h2::fmi2FreeInstance(c2);
    }
}

#[test]
fn a_model_stop_is_terminate_simulation_not_discard() {
    // A pulling floor force makes the FMI 2.0 step discard (lift-off = stop); FMI 3.0 returns
    // the step with terminateSimulation at lastSuccessfulTime, early if allowed.
    let lift = vr::<RobotFmu>("lift_off");
    for early_allowed in [0u8, 1] {
        let log = Box::new(Log3::default());
        let (cb, env) = logger(&log);
        let name = CString::new("r3").unwrap();
        let token = CString::new(RobotFmu::info().token).unwrap();
        let c = unsafe {
            r3::fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                0,
                0,
                0,
                early_allowed,
                null(),
                0,
                env,
                cb,
                None,
            )
        };
        unsafe {
            // lift_off = stop (3).
            assert_eq!(r3::fmi3SetInt64(c, &lift, 1, &3, 1), fmi3OK);
            init(c, 10.0);
            assert_eq!(
                r3::fmi3SetFloat64(c, &vr::<RobotFmu>("F_A"), 1, &-1e3, 1),
                fmi3OK
            );
            let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
            let s = r3::fmi3DoStep(c, 0.0, 0.1, 0, &mut e, &mut term, &mut early, &mut last);
            assert_eq!(s, fmi3Warning, "{:?}", log.borrow());
            assert_eq!(term, 1);
            assert_eq!(early, early_allowed);
            assert!((0.0..0.1).contains(&last), "{last}");
            assert_eq!(
                get3(c, &[origami_robot::fmi3::view::time_vr::<RobotFmu>()], 1),
                vec![last]
            );
            // No further step; Terminate is allowed.
            let s = r3::fmi3DoStep(c, last, 0.1, 0, &mut e, &mut term, &mut early, &mut last);
            assert_eq!(s, fmi3Error);
            assert!(logged(&log, "cannot step on"));
            r3::fmi3FreeInstance(c);
        }
    }
}

#[test]
fn invalid_inputs_hold_keeps_the_value_reports_it_and_returns_ok() {
    let s = steering3(true);
    let c = s.c;
    let (policy, t_a, x_g) = (
        vr::<SteeringFmu>("invalid_inputs"),
        vr::<SteeringFmu>("T_A"),
        vr::<SteeringFmu>("x_G"),
    );
    let get = |vr: u32| {
        let mut v = f64::NAN;
        assert_eq!(unsafe { s3::fmi3GetFloat64(c, &vr, 1, &mut v, 1) }, fmi3OK);
        v
    };
    unsafe {
        assert_eq!(s3::fmi3SetDebugLogging(c, 1, 0, null()), fmi3OK);
        assert_eq!(s3::fmi3SetInt64(c, &policy, 1, &2, 1), fmi3OK);
        assert_eq!(
            s3::fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 10.0),
            fmi3OK
        );
        let before = get(t_a);
        assert!(before > 0.0);
        // A placeholder 0 K beside a usable position: the position is taken, T_A held.
        let vrs = [t_a, x_g];
        assert_eq!(
            s3::fmi3SetFloat64(c, vrs.as_ptr(), 2, [0.0, 3.5].as_ptr(), 2),
            fmi3OK
        );
        assert_eq!((get(t_a), get(x_g)), (before, 3.5));
        assert!(
            logged(&s.log, &format!("T_A keeps {before:?} K")),
            "{:?}",
            s.log.borrow()
        );
        assert_eq!(s3::fmi3SetFloat64(c, &t_a, 1, &300.0, 1), fmi3OK);
        assert_eq!(get(t_a), 300.0);
        assert_eq!(s3::fmi3ExitInitializationMode(c), fmi3OK);
    }
}

#[test]
fn the_heater_holds_a_value_outside_the_declared_range_that_its_model_would_take() {
    use origami_robot::fmi2::types::fmi2Status;
    use origami_robot::heater_fmu::HeaterFmu;
    let ok = fmi2Status::fmi2OK;
    // L1_A has min = 0 in the table; the heater's own check only asks for a finite number.
    let log: Log = Default::default();
    let f = Box::new(callbacks(&log));
    let name = CString::new("h2").unwrap();
    let guid = CString::new(HeaterFmu::info().guid).unwrap();
    let (policy, l1) = (vr::<HeaterFmu>("invalid_inputs"), vr::<HeaterFmu>("L1_A"));
    unsafe {
        let c = h2::fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &*f, 0, 1);
        assert!(!c.is_null());
        assert_eq!(h2::fmi2SetInteger(c, &policy, 1, &2), ok);
        assert_eq!(h2::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), ok);
        assert_eq!(h2::fmi2EnterInitializationMode(c), ok);
        let get = || {
            let mut v = f64::NAN;
            assert_eq!(h2::fmi2GetReal(c, &l1, 1, &mut v), ok);
            v
        };
        let start = get();
        assert_eq!(h2::fmi2SetReal(c, &l1, 1, &-0.01), ok);
        assert_eq!(get(), start);
        assert!(log.borrow().iter().any(|r| r
            .message
            .contains("L1_A = -0.01 is outside its physical range")));
        assert_eq!(h2::fmi2SetReal(c, &l1, 1, &0.02), ok);
        assert_eq!(get(), 0.02);
        h2::fmi2FreeInstance(c);
    }
}
