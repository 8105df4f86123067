//! A recording FMI 3.0 logger (`fmi3LogMessageCallback`) for tests that call the FMI 3.0
//! functions in process.
use libc::{c_char, c_int, c_void};
use std::cell::RefCell;
use std::ffi::CStr;

/// One logged message.
#[derive(Debug, Clone)]
pub struct Record3 {
    pub status: c_int,
    pub category: String,
    pub message: String,
}

pub type Log3 = RefCell<Vec<Record3>>;

unsafe extern "C" fn record(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &*(env as *const Log3) };
    let s = |p: *const c_char| {
        if p.is_null() {
            "<NULL>".to_owned()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    log.borrow_mut().push(Record3 {
        status,
        category: s(category),
        message: s(message),
    });
}

/// The callback and the environment pointer to pass to fmi3Instantiate*.
pub fn logger(
    log: &Log3,
) -> (
    Option<unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>,
    *mut c_void,
) {
    (Some(record), log as *const Log3 as *mut c_void)
}

/// Whether some message contains `text`.
pub fn logged(log: &Log3, text: &str) -> bool {
    log.borrow().iter().any(|r| r.message.contains(text))
}
