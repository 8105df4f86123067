//! fmi3DeserializeFMUState with bytes from outside: refused by name or restored, then stepped;
//! never a panic across the C boundary, never a crash (robot, Co-Simulation).
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../harness/blobs.rs"]
mod blobs;

fuzz_target!(|data: &[u8]| {
    let _ = blobs::fmi3(data);
});
