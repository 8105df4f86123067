//! The scenario reader (`scenarios/*.toml`, files users write): any text is refused with a
//! message or read, never a panic; a scenario read expands into its cases.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(sc) = origami_robot::master::Scenario::parse(text) {
            // A huge sweep would only take long; the cases of a small one are built.
            let _ = sc.cases().into_iter().take(64).count();
        }
    }
});
