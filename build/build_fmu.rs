//! `cargo run --release --bin build-fmu`: builds the FMU libraries (the crates under `fmus/`)
//! with cargo, for the host and for every other platform whose cross toolchain is installed
//! (`src/platform.rs`; one line names those left out and how to add them), then packs
//! `target/fmu/<id>.fmu` for each with one binary per platform. An optional argument
//! overrides the output directory; `--no-cargo` packs libraries built before (the host's,
//! and those of the other platforms that are all present).
use std::path::PathBuf;
use std::process::ExitCode;

use origami_robot::packaging;

fn main() -> ExitCode {
    let mut dir = None;
    let mut cargo = true;
    for a in std::env::args_os().skip(1) {
        if a == "--no-cargo" {
            cargo = false;
        } else {
            dir = Some(PathBuf::from(a));
        }
    }
    let run = || -> Result<Vec<PathBuf>, String> {
        let platforms = if cargo {
            packaging::cargo_build_libraries()?
        } else {
            packaging::built_platforms()
        };
        let dir = match dir {
            Some(d) => d,
            None => packaging::default_fmu_dir()?,
        };
        println!("platforms: {}", packaging::platform_list(&platforms));
        packaging::build_fmus_for(&dir, &platforms)
    };
    match run() {
        Ok(paths) => {
            for p in paths {
                println!("{}", p.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("build-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
