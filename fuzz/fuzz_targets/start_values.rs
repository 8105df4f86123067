//! `resources/start_values.txt` of a configured FMU: any text is refused with the line or
//! applied through the setters' checks, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = origami_robot::fmi2::start_file::parse(text);
    }
});
