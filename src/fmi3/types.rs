//! C types of the FMI 3.0 interface (fmi3PlatformTypes.h, fmi3FunctionTypes.h), written from
//! the standard.
//!
//! `fmi3Boolean` is C `bool`. It is taken here as a byte (`u8`, the same size and passing
//! convention on the platforms we build for) so that a byte other than 0 or 1 from a hostile
//! importer is read as "true" instead of being undefined behaviour in Rust.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]
use libc::{c_char, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = u8;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

/// Value of `fmi3GetVersion`.
pub const fmi3Version: &std::ffi::CStr = c"3.0";

/// Return status of every function (the same numbers as `fmi2Status` without Pending).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi3Status {
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

/// `fmi3DependencyKind` and `fmi3IntervalQualifier` arrive as plain ints.
pub type fmi3DependencyKind = libc::c_int;
pub type fmi3IntervalQualifier = libc::c_int;

/// `fmi3LogMessageCallback(instanceEnvironment, status, category, message)`.
pub type fmi3LogMessageCallback = crate::fmi2::instance::Fmi3LogMessage;

/// `fmi3IntermediateUpdateCallback` (never called: `providesIntermediateUpdate="false"`).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
