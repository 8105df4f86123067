//! Reproduction of the experiments of Sec. 5 of Fonseca & Savi (2020): a front end that runs
//! the packaged FMU (`target/fmu/OrigamiRobot.fmu`) through the crate's master
//! ([`origami_robot::master`]) and draws the figures with [`origami_robot::plot`].
//!
//! ```text
//! cargo run --release --features reproduce --bin reproduce -- all     # every figure
//! cargo run --release --features reproduce --bin reproduce -- quick   # shorter runs, coarser sweeps
//! cargo run --release --features reproduce --bin reproduce -- fig11 fig25 ...   # some figures
//! cargo run --release --features reproduce --bin reproduce -- calibrate  # the xi scan
//! cargo run --release --features reproduce --bin reproduce -- map [quick] # the unknown parameters
//! ```
//! Options: `--fmu PATH` (default target/fmu/OrigamiRobot.fmu), `--out DIR` (default
//! target/figures; `scripts/reproduce` writes the committed docs/figures/).
mod calibrate;
mod contact;
mod diag;
mod figures;
mod map;
mod sim;

use std::path::PathBuf;

use origami_robot::master::{Fmu, Scenario};
use std::process::ExitCode;
use std::time::Instant;

const USAGE: &str = "\
usage: reproduce [--fmu FMU] [--out DIR] TARGET...
  TARGET: all | quick | calibrate [xi ...] | map [quick] | contact | a figure (fig11, fig12, ...)
  --fmu  the robot FMU (default target/fmu/OrigamiRobot.fmu)
  --out  where the figures go (default target/figures; scripts/reproduce: docs/figures)";

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match real_main(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("reproduce: {e}");
            ExitCode::FAILURE
        }
    }
}

fn real_main(args: &[String]) -> Result<(), String> {
    let mut fmu_path = root().join("target/fmu/OrigamiRobot.fmu");
    // The committed figures are rewritten only when asked (`--out docs/figures`).
    let mut out = root().join("target/figures");
    let mut targets: Vec<String> = vec![];
    #[allow(clippy::while_let_on_iterator)]
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--fmu" => fmu_path = PathBuf::from(it.next().ok_or("--fmu needs a path")?),
            "--out" => out = PathBuf::from(it.next().ok_or("--out needs a folder")?),
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            s if s.starts_with("--") => return Err(format!("unknown option {s}\n{USAGE}")),
            s => targets.push(s.to_string()),
        }
    }
    if targets.is_empty() {
        return Err(format!(
            "what to run? all | quick | calibrate | {}",
            figures::NAMES.join(" | ")
        ));
    }
    let started = Instant::now();
    if targets[0] == "probe" {
        let v: Vec<f64> = targets[1..].iter().map(|s| s.parse().unwrap()).collect();
        let sc = Scenario::load(&root().join("scenarios/calibration.toml"))?;
        let fmu = Fmu::load(&fmu_path)?;
        calibrate::probe(&fmu, &sc, v[0], v[1], v[2], v[3], v[4]);
        return Ok(());
    }
    if targets[0] == "map" {
        let quick = targets.iter().any(|t| t == "quick");
        let fmu = Fmu::load(&fmu_path)?;
        let load = |n: &str| Scenario::load(&root().join(format!("scenarios/{n}.toml")));
        let bases = [load("calibration")?, load("fig23")?, load("fig25")?];
        let (table, figure) = map::run(&fmu, &bases, quick)?;
        println!("{table}");
        std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
        let stem = if quick {
            "parameter_map_quick"
        } else {
            "parameter_map"
        };
        std::fs::write(out.join(format!("{stem}.md")), &table).map_err(|e| e.to_string())?;
        origami_robot::plot::save(&out.join(format!("{stem}.svg")), &figure)?;
        println!("parameter map: {:.1} s", started.elapsed().as_secs_f64());
        return Ok(());
    }
    if targets.iter().any(|t| t == "calibrate") {
        // `calibrate [xi ...]`; REPRO_CALIBRATION=file picks another scan scenario.
        let file = std::env::var("REPRO_CALIBRATION")
            .map(PathBuf::from)
            .unwrap_or_else(|_| root().join("scenarios/calibration.toml"));
        let sc = Scenario::load(&file)?;
        let mut xis: Vec<f64> = targets.iter().filter_map(|t| t.parse().ok()).collect();
        targets.retain(|t| t.parse::<f64>().is_err());
        if xis.is_empty() {
            xis = vec![0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.2, 1.5, 2.0];
        }
        let fmu = Fmu::load(&fmu_path)?;
        let (_, table) = calibrate::scan(&fmu, &sc, &xis);
        println!("{table}");
        std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
        let stem = file
            .file_stem()
            .map_or("calibration".into(), |s| s.to_string_lossy());
        std::fs::write(out.join(format!("{stem}.md")), &table).map_err(|e| e.to_string())?;
        println!("calibration scan: {:.1} s", started.elapsed().as_secs_f64());
        targets.retain(|t| t != "calibrate");
        if targets.is_empty() {
            return Ok(());
        }
    }
    let quick = targets.iter().any(|t| t == "quick");
    let names: Vec<String> = if targets.iter().any(|t| t == "all" || t == "quick") {
        figures::NAMES.iter().map(|s| s.to_string()).collect()
    } else {
        targets.clone()
    };
    for n in &names {
        if !figures::NAMES.contains(&n.as_str()) {
            return Err(format!("unknown figure {n}"));
        }
    }
    let fmu = Fmu::load(&fmu_path)
        .map_err(|e| format!("{e}\n(build the FMU first: cargo run --release --bin build-fmu)"))?;
    let ctx = figures::Ctx {
        fmu: &fmu,
        scenarios: root().join("scenarios"),
        out,
        quick,
    };
    let mut summary = String::new();
    for n in &names {
        let t = Instant::now();
        let text = figures::run_figure(&ctx, n)?;
        let dt = t.elapsed().as_secs_f64();
        println!("== {n} ({dt:.1} s)\n{text}");
        summary.push_str(&format!("## {n} ({dt:.1} s)\n\n{text}\n"));
    }
    let total = started.elapsed().as_secs_f64();
    summary.push_str(&format!("\ntotal: {total:.1} s\n"));
    let file = if quick {
        "summary-quick.md"
    } else {
        "summary.md"
    };
    if names.len() == figures::NAMES.len() {
        std::fs::write(ctx.out.join(file), &summary).map_err(|e| e.to_string())?;
    }
    println!("total {total:.1} s");
    Ok(())
}
