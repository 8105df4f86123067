//! `cargo run --release --bin build-fmu`: builds the FMU libraries (the crates under `fmus/`
//! and `fmus3/`) with cargo, for the host and for every other platform whose cross toolchain
//! is installed (`src/platform.rs`; one line names those left out and how to add them), then
//! packs `target/fmu/<id>.fmu` (FMI 2.0) and `target/fmu3/<id>.fmu` (FMI 3.0) for each model
//! with one binary per platform. An optional argument overrides the FMI 2.0 output
//! directory (the FMI 3.0 FMUs go to its sibling `fmu3`); `--no-cargo` packs libraries built
//! before (the host's, and those of the other platforms that are all present).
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
        let (dir, dir3) = match dir {
            Some(d) => {
                let d3 = d.with_file_name("fmu3");
                (d, d3)
            }
            None => (
                packaging::default_fmu_dir()?,
                packaging::default_fmu3_dir()?,
            ),
        };
        println!("platforms: {}", packaging::platform_list(&platforms));
        let mut paths = packaging::build_fmus_for(&dir, &platforms)?;
        paths.extend(packaging::build_fmus3_for(&dir3, &platforms)?);
        Ok(paths)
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
