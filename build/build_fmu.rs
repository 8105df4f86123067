//! `cargo run --release --bin build-fmu`: builds the FMU libraries (the crates under `fmus/`
//! and `fmus3/`) with cargo, then packs `target/fmu/<id>.fmu` (FMI 2.0) and
//! `target/fmu3/<id>.fmu` (FMI 3.0) for each model. An optional argument overrides the FMI 2.0
//! output directory (the FMI 3.0 FMUs go to its sibling `fmu3`); `--no-cargo` packs libraries
//! built before.
use std::path::PathBuf;
use std::process::ExitCode;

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
        if cargo {
            origami_robot::packaging::cargo_build_libraries()?;
        }
        let (dir, dir3) = match dir {
            Some(d) => {
                let d3 = d.with_file_name("fmu3");
                (d, d3)
            }
            None => (
                origami_robot::packaging::default_fmu_dir()?,
                origami_robot::packaging::default_fmu3_dir()?,
            ),
        };
        let mut paths = origami_robot::packaging::build_fmus(&dir)?;
        paths.extend(origami_robot::packaging::build_fmus3(&dir3)?);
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
