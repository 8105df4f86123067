//! `resources/start_values.txt` through the exported C functions in process (the FMU's own
//! code, so mutation testing sees it): the values are the instance's from fmi2Instantiate on,
//! and stay where fmi2Reset returns; a file the FMU cannot use makes fmi2Instantiate return
//! NULL with the reason in the log; no file, no change.
use std::cell::RefCell;
use std::ffi::CString;
use std::path::Path;

use origami_robot::fmi2::types::*;
use origami_robot::robot_fmu::{vr_of, GUID};

use common::log::{callbacks, Log, Record};
use fmi2Status::*;

mod common;

origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);

/// An initializing instance whose resources folder holds `text` as its start file (or no
/// file), or the log of a refused instantiation.
fn instance(dir: &Path, text: Option<&str>) -> Result<(fmi2Component, Box<Log>), Vec<Record>> {
    let res = dir.join("resources");
    std::fs::create_dir_all(&res).unwrap();
    let file = res.join("start_values.txt");
    match text {
        Some(t) => std::fs::write(&file, t).unwrap(),
        None => {
            let _ = std::fs::remove_file(&file);
        }
    }
    let log: Box<Log> = Box::new(RefCell::new(Vec::new()));
    let functions = Box::leak(Box::new(callbacks(&log)));
    let uri = CString::new(origami_robot::master::file_uri(&res)).unwrap();
    let name = CString::new("start").unwrap();
    let guid = CString::new(GUID).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            uri.as_ptr(),
            functions,
            0,
            1,
        )
    };
    if c.is_null() {
        return Err(log.borrow().clone());
    }
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    }
    Ok((c, log))
}

fn real(c: fmi2Component, name: &str) -> f64 {
    let mut v = [f64::NAN];
    assert_eq!(
        unsafe { fmi2GetReal(c, &vr_of(name).unwrap(), 1, v.as_mut_ptr()) },
        fmi2OK
    );
    v[0]
}

fn integer(c: fmi2Component, name: &str) -> i32 {
    let mut v = [i32::MIN];
    assert_eq!(
        unsafe { fmi2GetInteger(c, &vr_of(name).unwrap(), 1, v.as_mut_ptr()) },
        fmi2OK
    );
    v[0]
}

#[test]
fn the_values_of_the_file_are_the_instances_and_where_reset_returns() {
    let dir = tempfile::tempdir().unwrap();
    let text = "# configured by a test\nm_G = 0.2\n\ninvalid_inputs = 2\nT_A = 330.5\n";
    let (c, _log) = instance(dir.path(), Some(text)).unwrap();
    assert_eq!(real(c, "m_G"), 0.2);
    assert_eq!(integer(c, "invalid_inputs"), 2);
    assert_eq!(real(c, "T_A"), 330.5);
    assert_eq!(real(c, "T_B"), 288.0);
    unsafe {
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        assert_eq!(fmi2Reset(c), fmi2OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
    }
    assert_eq!(
        real(c, "m_G"),
        0.2,
        "fmi2Reset returns to the configured values"
    );
    assert_eq!(integer(c, "invalid_inputs"), 2);
    unsafe { fmi2FreeInstance(c) };
    // Without a file: the model's defaults.
    let (c, _log) = instance(dir.path(), None).unwrap();
    assert_eq!(real(c, "m_G"), 0.1);
    assert_eq!(integer(c, "invalid_inputs"), 1);
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn a_file_the_fmu_cannot_use_refuses_instantiation_and_says_why() {
    let dir = tempfile::tempdir().unwrap();
    for (text, why) in [
        (
            "no_such_variable = 1\n",
            "no_such_variable is not a variable of this FMU",
        ),
        ("drive_mode = 1.5\n", "drive_mode = 1.5 is not an integer"),
        ("drive_mode = 3e9\n", "is not an integer"),
        ("m_G = -1\n", "m_G"),
        ("T_A = 0\n", "T_A"),
        ("m_G 0.2\n", "start_values.txt"),
        ("m_G = zero\n", "start_values.txt"),
    ] {
        let log = instance(dir.path(), Some(text)).map(|_| ()).unwrap_err();
        assert!(
            log.iter()
                .any(|r| r.status == fmi2Error && r.message.contains(why)),
            "{text:?}: {log:?}"
        );
    }
    // The size limit, 1 MiB, to the byte.
    let sized = |n: usize| {
        let tail = "\nm_G = 0.2\n";
        format!("#{}{tail}", "x".repeat(n - 1 - tail.len()))
    };
    let log = instance(dir.path(), Some(&sized((1 << 20) + 1)))
        .map(|_| ())
        .unwrap_err();
    assert!(
        log.iter()
            .any(|r| r.message.contains("more than a start file may be")),
        "{log:?}"
    );
    let (c, _log) = instance(dir.path(), Some(&sized(1 << 20))).unwrap();
    assert_eq!(real(c, "m_G"), 0.2);
    unsafe { fmi2FreeInstance(c) };
    // Integers to i32::MAX.
    let (c, _log) = instance(dir.path(), Some("max_steps = 2147483647\n")).unwrap();
    assert_eq!(integer(c, "max_steps"), i32::MAX);
    unsafe { fmi2FreeInstance(c) };
    let log = instance(dir.path(), Some("max_steps = 2147483648\n"))
        .map(|_| ())
        .unwrap_err();
    assert!(
        log.iter().any(|r| r.message.contains("is not an integer")),
        "{log:?}"
    );
}
