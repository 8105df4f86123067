//! fmi2DeSerializeFMUstate with bytes from outside (a file a user restores): refused by name
//! or restored, then stepped; never a panic across the C boundary, never a crash. The robot
//! (Co-Simulation: the solver's state is in the blob) and the controller (discrete states).
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../harness/blobs.rs"]
mod blobs;

fuzz_target!(|data: &[u8]| {
    let _ = blobs::fmi2(data);
});
