//! `origami-robot`: the project's runner, a thin front end over the crate's master
//! ([`origami_robot::master`]).
//!
//! * no arguments, or `fig11 [--scenario FILE] [--no-build] [--cs]`: build the FMUs, load
//!   the robot the way an importer does (unzip, `dlopen`, `dlsym`) and run the Fig. 11
//!   scenario of Fonseca & Savi (2020) through Model Exchange (or Co-Simulation);
//! * `run FILE... [options]`: any scenario file (`scenarios/*.toml`) or SSP system
//!   (`target/systems/*.ssp`);
//! * `euler ...`: fixed-step explicit Euler directly on the Rust model (no FMU), the
//!   reference the Python tests compare fmpy's Euler run against.
#![allow(non_snake_case)]

mod euler;
mod run_cmd;

use std::path::PathBuf;
use std::process::ExitCode;

use origami_robot::master::Interface;
use origami_robot::packaging;
use origami_robot::robot_fmu::MODEL_IDENTIFIER;

/// The crate root (where `Cargo.toml`, `scenarios/` and `target/` are).
fn project_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

const VERSION: &str = concat!("origami-robot ", env!("CARGO_PKG_VERSION"));

const USAGE: &str = "\
usage:
  origami-robot --help | --version       (also after any command)
  origami-robot [fig11] [--scenario FILE] [--no-build] [--cs] [--fmu FMU] [--out DIR]
      build the FMUs (target/fmu/, FMI 3.0 in target/fmu3/), load OrigamiRobot.fmu (or FMU)
      like an importer and
      run the scenario (default scenarios/fig11.toml); writes target/scenarios/<name>.csv
      and .svg (or into DIR)
  origami-robot run FILE... [--build] [--cs | --me] [--fmu FMU] [--out DIR] [--stop-time T]
                    [--cases N] [--step H] [--summary JSON] [--summary-only] [--strict]
      run scenario files (.toml: Model Exchange unless --cs; every case of a sweep, or the
      first N) or SSP systems (.ssp: Co-Simulation at a communication step H, default the
      archive's, else 0.01 s, unless --me: every FMU's Model Exchange interface in one
      error-controlled integrator); --summary
      writes one JSON record per scenario run (status and message, final values and
      min/max/mean of every column, Lyapunov exponent, regime, wall time) and runs every
      file and case even when one fails; --summary-only writes no CSV or SVG; --strict
      ends a run at any status other than fmi2OK of any FMU call (as fmusim and
      OMSimulator do)
  origami-robot euler --step H --stop T --out CSV [--drive-mode 1|2] [--v0 V]
                      [--set NAME=VALUE]...
      fixed-step explicit Euler on the Rust model from Robot::default_state() with the
      default inputs (T_A = T_B = 288 K, tau = 0, F = 0, v_ref = 2 m/s); --set changes one
      input (T_A, T_B, tau_A, tau_B, F_A, F_B, v_ref); writes time and the 9 states";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    // `--help` and `--version` answer after any command too (`run --help`).
    if args.iter().any(|a| a == "-h" || a == "--help") {
        println!("{USAGE}");
        return ExitCode::SUCCESS;
    }
    if args.iter().any(|a| a == "-V" || a == "--version") {
        println!("{VERSION}");
        return ExitCode::SUCCESS;
    }
    let result = match args.first().map(String::as_str) {
        None => run(&[], true),
        Some("fig11") => run(&args[1..], true),
        Some("run") => run(&args[1..], false),
        Some("euler") => euler::run(&args[1..]),
        Some("help") => {
            println!("{USAGE}");
            Ok(())
        }
        Some(a) if a.starts_with("--") => run(&args, true),
        Some(other) => Err(format!("unknown command {other:?}\n{USAGE}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("origami-robot: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn number(flag: &str, v: Option<&String>) -> Result<f64, String> {
    v.and_then(|s| s.parse::<f64>().ok())
        .filter(|x| x.is_finite() && *x > 0.0)
        .ok_or_else(|| format!("{flag} needs a positive number"))
}

/// `fig11` (one scenario, default Fig. 11) and `run FILE...`.
fn run(args: &[String], fig11: bool) -> Result<(), String> {
    let fmu_dir = packaging::default_fmu_dir()?;
    let target = fmu_dir.parent().unwrap_or(&fmu_dir).to_path_buf();
    let mut files: Vec<PathBuf> = vec![];
    // `fig11` (what `cargo run --release` runs) builds the FMUs first; `run` uses the built
    // ones unless asked (`--build`).
    let mut build = fig11;
    let mut o = run_cmd::Options {
        interface: None,
        out_dir: target.join("scenarios"),
        stop_time: None,
        cases: None,
        step: None,
        robot_fmu: fmu_dir.join(format!("{MODEL_IDENTIFIER}.fmu")),
        no_files: false,
        strict: false,
    };
    let mut summary: Option<PathBuf> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--scenario" if fig11 => {
                files.push(PathBuf::from(it.next().ok_or("--scenario needs a file")?))
            }
            "--no-build" => build = false,
            "--build" => build = true,
            "--cs" => o.interface = Some(Interface::CoSimulation),
            "--me" if !fig11 => o.interface = Some(Interface::ModelExchange),
            "--out" => o.out_dir = PathBuf::from(it.next().ok_or("--out needs a folder")?),
            "--fmu" => o.robot_fmu = PathBuf::from(it.next().ok_or("--fmu needs a file")?),
            "--stop-time" if !fig11 => o.stop_time = Some(number(a, it.next())?),
            "--step" if !fig11 => o.step = Some(number(a, it.next())?),
            "--cases" if !fig11 => o.cases = Some(number(a, it.next())? as usize),
            "--summary" if !fig11 => {
                summary = Some(PathBuf::from(it.next().ok_or("--summary needs a file")?))
            }
            "--summary-only" if !fig11 => o.no_files = true,
            "--strict" => o.strict = true,
            s if s.starts_with("--") => return Err(format!("unknown option {s:?}\n{USAGE}")),
            f if !fig11 => files.push(PathBuf::from(f)),
            other => return Err(format!("unexpected argument {other:?}\n{USAGE}")),
        }
    }
    if files.is_empty() {
        if !fig11 {
            return Err(format!("run: which files?\n{USAGE}"));
        }
        files.push(project_root().join("scenarios").join("fig11.toml"));
    }
    if build {
        let platforms = packaging::cargo_build_libraries()?;
        packaging::build_fmus_for(&fmu_dir, &platforms)
            .and_then(|_| packaging::build_fmus3_for(&packaging::default_fmu3_dir()?, &platforms))
            .map_err(|e| format!("packaging the FMUs failed: {e}"))?;
    }
    if o.no_files && summary.is_none() {
        return Err("--summary-only needs --summary FILE".into());
    }
    println!("FMU: {}", o.robot_fmu.display());
    let Some(summary) = summary else {
        for f in &files {
            println!("== {}", f.display());
            run_cmd::run_file(f, &o, None)?;
        }
        return Ok(());
    };
    // With a summary every file is run; the errors are in the records (and the exit status).
    let mut records = vec![];
    let mut errors = vec![];
    for f in &files {
        println!("== {}", f.display());
        if let Err(e) = run_cmd::run_file(f, &o, Some(&mut records)) {
            eprintln!("origami-robot: {e}");
            errors.push(e);
        }
    }
    run_cmd::write_summary(&summary, &o.robot_fmu, records)?;
    println!("wrote {}", summary.display());
    match errors.len() {
        0 => Ok(()),
        n => Err(format!("{n} of {} files had failed runs", files.len())),
    }
}
