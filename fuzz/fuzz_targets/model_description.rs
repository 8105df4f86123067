//! The master's reader of `modelDescription.xml` (what any FMU a user loads brings): any text
//! is refused or read, never a panic or a hang.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(md) = origami_robot::master::ModelDescription::parse(text) {
            // What the master does next with a description it read.
            for v in &md.variables {
                let _ = md.variable(&v.name);
            }
        }
    }
});
