//! An SSP archive a user hands the runner: unpacking (zip-slip, zip bombs, huge entries) and
//! reading the SSD and its parameter sets. Any bytes are refused with a message or read.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::io::Write;

fuzz_target!(|data: &[u8]| {
    let mut f = tempfile::NamedTempFile::new().expect("a temporary file");
    f.write_all(data).expect("written");
    let _ = origami_robot::master::ssp::Ssp::read(f.path());
});
