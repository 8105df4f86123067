//! A recording FMI 2.0 logger for tests that call the FMI functions in process.
use libc::c_char;
use origami_robot::fmi2::types::*;
use std::cell::RefCell;
use std::ffi::CStr;

/// One logged message.
#[derive(Debug, Clone)]
pub struct Record {
    pub status: fmi2Status,
    pub category: String,
    pub format: String,
    pub message: String,
}

pub type Log = RefCell<Vec<Record>>;

/// A logger with the fixed arguments of the FMI logger plus the first variadic one. On x86_64
/// System V, a variadic call passes these arguments exactly like a call of this signature, so
/// the test sees the format string and the first argument the FMU passed.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let s = |p: *const c_char| {
        if p.is_null() {
            "<NULL>".to_owned()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let format = s(format);
    // Only "%s" may be used as the format; then `arg` is the message.
    let message = if format == "%s" {
        s(arg)
    } else {
        format.clone()
    };
    log.borrow_mut().push(Record {
        status,
        category: s(category),
        format,
        message,
    });
}

pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    type Recorder = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    // SAFETY: see `record` (same ABI for these arguments on x86_64 System V).
    let logger = unsafe {
        std::mem::transmute::<
            Recorder,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(record as Recorder)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut libc::c_void,
    }
}

/// The reports of a normal run in `log`: messages logged with the status fmi2Warning in the
/// category `logStatusWarning` (the calls themselves returned fmi2OK).
pub fn reports(log: &Log) -> Vec<String> {
    log.borrow()
        .iter()
        .filter(|r| r.status == fmi2Status::fmi2Warning)
        .inspect(|r| assert_eq!(r.category, "logStatusWarning", "{}", r.message))
        .map(|r| r.message.clone())
        .collect()
}
