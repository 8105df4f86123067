//! The frame around every exported function: NULL check of the instance, panic boundary,
//! state-machine check, logging of problems and escalation of the instance's mode.
use super::instance::{FmiResult, Instance, Problem};
use super::state::{Mask, ModelState};
use super::types::*;
use crate::fmu::FmuModel;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Text of a panic payload.
pub fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_owned()
    }
}

/// Run `body` on the instance behind `c` if its mode is in `allowed`.
///
/// * NULL instance: `fmi2Error` (nobody to log to).
/// * Wrong mode: "illegal call sequence" logged, `fmi2Error`.
/// * A problem: logged with its status; `fmi2Error` moves the instance to Error (only Reset,
///   FreeInstance, getters and SetFMUstate remain), `fmi2Fatal` to Fatal (only FreeInstance).
/// * A panic: logged, `fmi2Fatal`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` of the same model and not
/// yet freed.
pub unsafe fn with_instance<M: FmuModel>(
    c: fmi2Component,
    function: &'static str,
    allowed: Mask,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> fmi2Status {
    unsafe { with_instance_in(c, function, allowed, ModelState::ERROR, body) }
}

/// [`with_instance`] with the state an error leads to: `Error` in FMI 2.0, `Terminated` in
/// FMI 3.0 (whose FMU State Settable super state goes there on fmi3Error).
///
/// # Safety
/// As [`with_instance`].
pub unsafe fn with_instance_in<M: FmuModel>(
    c: fmi2Component,
    function: &'static str,
    allowed: Mask,
    error_state: ModelState,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: by the contract above, c points to a live Instance that nobody else uses now.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    let result = catch_unwind(AssertUnwindSafe(|| {
        if !inst.mode.is_in(allowed) {
            return Err(Problem::error(format!(
                "illegal call sequence: {function} is not allowed in state {}",
                inst.mode.name()
            )));
        }
        body(inst)
    }));
    let outcome = match result {
        Ok(r) => r,
        Err(p) => Err(Problem {
            status: fmi2Status::fmi2Fatal,
            message: format!("internal error (panic): {}", panic_message(&*p)),
        }),
    };
    match outcome {
        Ok(status) => status,
        Err(problem) => {
            // Logging itself must not unwind into the host.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.log(problem.status, &format!("{function}: {}", problem.message))
            }));
            match problem.status {
                fmi2Status::fmi2Fatal => inst.mode = ModelState::FATAL,
                fmi2Status::fmi2Error if inst.mode != ModelState::FATAL => inst.mode = error_state,
                _ => {}
            }
            problem.status
        }
    }
}

/// A slice from a C array; NULL is fine when the length is 0.
///
/// # Safety
/// If `n > 0` and `p` is not NULL, `p` must point to `n` valid elements.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Problem> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(Problem::error(format!(
            "{what} is NULL but its length is {n}"
        )))
    } else {
        // SAFETY: see the function's contract.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// A mutable slice from a C array; NULL is fine when the length is 0.
///
/// # Safety
/// If `n > 0` and `p` is not NULL, `p` must point to `n` valid, writable elements.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Problem> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(Problem::error(format!(
            "{what} is NULL but its length is {n}"
        )))
    } else {
        // SAFETY: see the function's contract.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A required output pointer.
///
/// # Safety
/// `p` must be NULL or valid for writes.
pub unsafe fn out_ref<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, Problem> {
    // SAFETY: see the function's contract.
    unsafe { p.as_mut() }.ok_or_else(|| Problem::error(format!("{what} is NULL")))
}
