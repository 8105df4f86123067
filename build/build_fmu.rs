//! `cargo run --release --bin build-fmu`: writes `target/fmu/OrigamiRobot.fmu`.
//! An optional argument overrides the output directory.
use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let dir = match std::env::args_os().nth(1) {
        Some(d) => Ok(PathBuf::from(d)),
        None => OrigamiRobot::packaging::default_fmu_dir(),
    };
    match dir.and_then(|d| OrigamiRobot::packaging::build_fmu(&d)) {
        Ok(path) => {
            println!("{}", path.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("build-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
