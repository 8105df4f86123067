//! `origami-robot run FILE...`: scenario files (`.toml`) and SSP systems (`.ssp`) through
//! the crate's master; a CSV, an SVG and a summary per run, and with `--summary FILE` a
//! machine-readable summary of every scenario run (JSON, [`record`]).
use std::path::{Path, PathBuf};

use serde_json::{json, Map, Value};

use origami_robot::master::scenario::Where;
use origami_robot::master::ssp::Ssp;
use origami_robot::master::{
    self, lyapunov, Fmu, Interface, MeSim, Recorder, RunOptions, Scenario, Trajectory,
};
use origami_robot::plot::{self, Panel, Series, BLUE, RED};

pub struct Options {
    /// `--me` / `--cs`; unset: Model Exchange for scenarios, Co-Simulation for SSP systems.
    pub interface: Option<Interface>,
    pub out_dir: PathBuf,
    /// Override every scenario's stop time [s].
    pub stop_time: Option<f64>,
    /// Run only the first N sweep cases.
    pub cases: Option<usize>,
    /// Communication step of Co-Simulation [s].
    pub step: Option<f64>,
    /// The robot FMU for scenarios that name none.
    pub robot_fmu: PathBuf,
    /// Write no CSV and no SVG (`--summary-only`).
    pub no_files: bool,
    /// Any status other than fmi2OK from any FMU call ends the run (`--strict`: what fmusim
    /// and OMSimulator do).
    pub strict: bool,
}

/// Run one file. With `summary`, every scenario case is run even when one fails, and each
/// adds its record (a failure to read or load the scenario too); the error returned then
/// only says how many failed.
pub fn run_file(file: &Path, o: &Options, summary: Option<&mut Vec<Value>>) -> Result<(), String> {
    if !o.no_files {
        std::fs::create_dir_all(&o.out_dir).map_err(|e| format!("{}: {e}", o.out_dir.display()))?;
    }
    match file.extension().and_then(|e| e.to_str()) {
        Some("ssp") => run_ssp(file, o, summary),
        Some("toml") => match summary {
            None => run_scenario(file, o, None),
            Some(records) => {
                let before = records.len();
                let r = run_scenario(file, o, Some(records));
                if let Err(e) = &r {
                    if records.len() == before {
                        // Refused before any case ran (the file, the scenario, the FMU).
                        records.push(error_record(file, e));
                    }
                }
                r
            }
        },
        _ => Err(format!(
            "{}: expected a .toml scenario or an .ssp system",
            file.display()
        )),
    }
}

fn run_scenario(
    file: &Path,
    o: &Options,
    mut summary: Option<&mut Vec<Value>>,
) -> Result<(), String> {
    let interface = o.interface.unwrap_or(Interface::ModelExchange);
    let mut sc = Scenario::load(file)?;
    if let Some(t) = o.stop_time {
        sc.stop_time = t;
        sc.window_end = sc.window_end.min(t);
        sc.transient = sc.transient.min(0.5 * t);
        sc.output_interval = sc.output_interval.min(t);
        sc.validate()
            .map_err(|e| format!("{}: with --stop-time {t}: {e}", file.display()))?;
    }
    let fmu_path = match &sc.fmu {
        Some(f) => crate::project_root().join(f),
        None => o.robot_fmu.clone(),
    };
    let mut fmu = Fmu::load(&fmu_path)?;
    fmu.strict = o.strict;
    let mut cases = sc.cases();
    if let Some(n) = o.cases {
        cases.truncate(n.max(1));
    }
    // Before any case runs or any file is written (a typo must not cost a run or overwrite
    // earlier results): every case's names, and for a single run its values too (a sweep's
    // case with a value the FMU refuses is that case's failure, recorded with the others).
    for (value, case) in &cases {
        let checked = if cases.len() == 1 {
            master::run::check(&fmu, None, case, interface)
        } else {
            master::run::check_names(&fmu, case)
        };
        checked.map_err(|e| match &sc.sweep {
            Some(s) => format!("case {} = {value}: {e}", s.key),
            None => e,
        })?;
    }
    let n = cases.len();
    let mut failed = 0;
    for (k, (value, case)) in cases.iter().enumerate() {
        let label = if n > 1 {
            format!("{}_{}", sc.name, k + 1)
        } else {
            sc.name.clone()
        };
        if n > 1 {
            let key = sc.sweep.as_ref().map_or("", |s| s.key.as_str());
            println!("case {}/{n}: {key} = {value}", k + 1);
        }
        let r = master::run(
            &fmu,
            case,
            RunOptions {
                interface,
                lyapunov: case.lyapunov && interface == Interface::ModelExchange,
                communication_step: o.step,
                ..RunOptions::default()
            },
        );
        if !o.no_files {
            let csv = o.out_dir.join(format!("{label}.csv"));
            std::fs::write(&csv, r.trajectory.csv())
                .map_err(|e| format!("{}: {e}", csv.display()))?;
            let svg = o.out_dir.join(format!("{label}.svg"));
            plot::save(&svg, &robot_figure(&label, &r.trajectory))?;
            println!("  wrote {} and {}", csv.display(), svg.display());
        }
        summary_text(&r.trajectory)?;
        if let Some(f) = case.forcing.filter(|f| f.place == Where::Always) {
            println!(
                "  soil force (always)    = {}",
                if master::run::built_in_forcing(&fmu, &f) {
                    "the FMU's built-in force (parameters delta1 .. rho)"
                } else {
                    "the inputs F_A, F_B, set by the master"
                }
            );
        }
        match interface {
            Interface::ModelExchange => {
                let s = r.stats;
                let method = match case.integrator() {
                    origami_robot::integrate::Method::Dopri5 => "DOPRI5",
                    origami_robot::integrate::Method::Dop853 => "DOP853",
                };
                println!(
                    "  integrator ({method})    = {} steps accepted, {} rejected, {} discarded, {} evaluations",
                    s.accepted, s.rejected, s.discarded, s.evaluations
                );
            }
            Interface::CoSimulation => println!(
                "  Co-Simulation          = {} fmi2DoStep calls (the FMU's own error-controlled solver)",
                r.do_steps
            ),
        }
        if let Some(l) = r.lyapunov {
            println!("  largest Lyapunov exp.  = {l:.3} 1/s");
        }
        // The full spectrum from the tangent dynamics: a second integration, over the window.
        let spectrum =
            (case.spectrum && interface == Interface::ModelExchange && r.failed.is_none())
                .then(|| lyapunov::spectrum(&fmu, case, &lyapunov::ROBOT_DYNAMIC_STATES));
        match &spectrum {
            Some(Ok(s)) => {
                let e: Vec<String> = s.exponents.iter().map(|l| format!("{l:.3}")).collect();
                println!(
                    "  Lyapunov spectrum      = {} 1/s over {:.1} s; sum {:.4} against the mean \
                     trace {:.4} 1/s; Kaplan-Yorke dimension {:.2}",
                    e.join(", "),
                    s.time,
                    s.exponents.iter().sum::<f64>(),
                    s.trace_mean,
                    s.kaplan_yorke()
                );
            }
            Some(Err(e)) => println!("  Lyapunov spectrum      : not computed: {e}"),
            None => {}
        }
        if let Some((t, why)) = &r.stopped {
            println!("  stopped early at t = {t} s: {why}");
        }
        println!("  run time               = {:.3} s", r.wall.as_secs_f64());
        let key = sc.sweep.as_ref().map(|s| s.key.as_str());
        match summary.as_deref_mut() {
            Some(records) => {
                let mut rec = record(file, &label, k + 1, key, *value, case, &r);
                add_spectrum(&mut rec, spectrum.as_ref());
                records.push(rec);
                if let Some((t, why)) = &r.failed {
                    eprintln!("origami-robot: {label} stopped at t = {t}: {why}");
                    failed += 1;
                }
            }
            None => {
                if let Some((t, why)) = r.failed {
                    return Err(format!("{label} stopped at t = {t}: {why}"));
                }
            }
        }
    }
    if failed > 0 {
        return Err(format!("{failed} of {n} runs of {} failed", file.display()));
    }
    Ok(())
}

/// The summary record of one scenario run: what ran, its status, the final value and the
/// min / max / mean of every recorded column, the Lyapunov estimate, the regime (the
/// crate's rule, [`origami_robot::master::regime`]; "unknown" without sections or when the
/// run failed), the integrator's counts and the wall time.
fn record(
    file: &Path,
    label: &str,
    case: usize,
    key: Option<&str>,
    value: f64,
    sc: &Scenario,
    r: &master::Run,
) -> Value {
    let tr = &r.trajectory;
    let (finals, stats) = column_stats(tr);
    let (regime, points) = if r.failed.is_some() || r.sections.is_empty() {
        ("unknown".to_string(), None)
    } else {
        let (g, n) = r.regime();
        (g.label(), Some(n))
    };
    let t_end = tr.rows.last().map_or(0.0, |row| row[0]);
    json!({
        "file": file.display().to_string(),
        "scenario": sc.name,
        "label": label,
        "case": case,
        "sweep_key": key,
        "sweep_value": if key.is_some() { json!(value) } else { Value::Null },
        "status": if r.failed.is_some() { "error" } else { "ok" },
        "message": r.failed.as_ref().map(|(_, m)| m.clone()),
        "stopped_at": r.failed.as_ref().map(|(t, _)| *t),
        "stop_time": sc.stop_time,
        "t_end": t_end,
        // An FMU ended the run (e.g. a wheel lifting off with lift_off = stop).
        "terminated_at": r.stopped.as_ref().map(|(t, _)| *t),
        "terminated_by": r.stopped.as_ref().map(|(_, m)| m.clone()),
        "warnings": r.messages.iter().map(|(i, m)| format!("{i}: {m}")).collect::<Vec<_>>(),
        "state_events": r.state_events,
        "final": finals,
        "stats": stats,
        "lyapunov": r.lyapunov,
        "regime": regime,
        "section_samples": r.sections.len(),
        "section_points": points,
        "steps_accepted": r.stats.accepted,
        "steps_rejected": r.stats.rejected,
        "evaluations": r.stats.evaluations,
        "do_steps": r.do_steps,
        "wall_time": r.wall.as_secs_f64(),
    })
}

/// The last value and the min, max and mean of every column of `tr`.
fn column_stats(tr: &Trajectory) -> (Map<String, Value>, Map<String, Value>) {
    let mut finals = Map::new();
    let mut stats = Map::new();
    for (i, name) in tr.names.iter().enumerate() {
        let col = || tr.rows.iter().map(|row| row[i]);
        let n = tr.rows.len();
        let last = tr.rows.last().map_or(f64::NAN, |row| row[i]);
        finals.insert(name.clone(), json!(last));
        if n > 0 {
            let min = col().fold(f64::INFINITY, f64::min);
            let max = col().fold(f64::NEG_INFINITY, f64::max);
            let mean = col().sum::<f64>() / n as f64;
            stats.insert(name.clone(), json!({"min": min, "max": max, "mean": mean}));
        }
    }
    (finals, stats)
}

/// The spectrum's fields of a summary record (null when not asked for).
fn add_spectrum(rec: &mut Value, s: Option<&Result<lyapunov::Spectrum, String>>) {
    let (spectrum, trace, dim, err) = match s {
        Some(Ok(s)) => (
            json!(s.exponents),
            json!(s.trace_mean),
            json!(s.kaplan_yorke()),
            Value::Null,
        ),
        Some(Err(e)) => (Value::Null, Value::Null, Value::Null, json!(e)),
        None => (Value::Null, Value::Null, Value::Null, Value::Null),
    };
    if let Value::Object(m) = rec {
        m.insert("spectrum".into(), spectrum);
        m.insert("trace_mean".into(), trace);
        m.insert("kaplan_yorke".into(), dim);
        m.insert("spectrum_error".into(), err);
    }
}

/// The record of a scenario file that could not be run at all.
fn error_record(file: &Path, message: &str) -> Value {
    json!({
        "file": file.display().to_string(),
        "scenario": Value::Null,
        "status": "error",
        "message": message,
        "regime": "unknown",
        "final": {},
        "stats": {},
        "lyapunov": Value::Null,
        "spectrum": Value::Null,
        "wall_time": 0.0,
    })
}

/// Write the summary of all runs: `{"fmu": ..., "runs": [...]}`, NaN as null.
pub fn write_summary(path: &Path, robot_fmu: &Path, runs: Vec<Value>) -> Result<(), String> {
    let v = json!({"fmu": robot_fmu.display().to_string(), "runs": runs});
    let text = serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?;
    std::fs::write(path, text + "\n").map_err(|e| format!("{}: {e}", path.display()))
}

/// The path of G, the radii and the temperatures (the columns that exist).
fn robot_figure(title: &str, tr: &Trajectory) -> String {
    let col = |n: &str| tr.column(n).unwrap_or_default();
    let t = col("time");
    let mut path = Panel::new("path of the axle midpoint G", "x_G [m]", "y_G [m]")
        .with(Series::line("G", BLUE, col("x_G"), col("y_G")));
    path.equal = true;
    let radii = Panel::new("wheel radii", "t [s]", "R [m]")
        .with(Series::line("R_A", BLUE, t.clone(), col("R_A")))
        .with(Series::line("R_B", RED, t.clone(), col("R_B")));
    let temps = Panel::new("SMA temperatures", "t [s]", "T [K]")
        .with(Series::line("T_A", BLUE, t.clone(), col("T_A")))
        .with(Series::line("T_B", RED, t, col("T_B")));
    plot::render(title, &[path, radii, temps], 3, 420.0, 360.0)
}

fn summary_text(tr: &Trajectory) -> Result<(), String> {
    let c = |n: &str| tr.column(n);
    let last = |v: &[f64]| *v.last().unwrap_or(&f64::NAN);
    if tr.rows.is_empty() {
        println!("scenario recorded nothing (it failed before the first output)");
        return Ok(());
    }
    let t = c("time")?;
    println!("scenario finished at t = {} s", last(&t));
    if let (Ok(phi), Ok(x), Ok(y), Ok(ra), Ok(rb)) =
        (c("Phi"), c("x_G"), c("y_G"), c("R_A"), c("R_B"))
    {
        let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
        println!(
            "  final heading Phi      = {:.3} deg",
            last(&phi).to_degrees()
        );
        println!(
            "  final position of G    = ({:.4}, {:.4}) m; lateral offset (y_G - y_G(0)) = {:.4} m",
            last(&x),
            last(&y),
            last(&y) - y.first().unwrap_or(&f64::NAN)
        );
        println!(
            "  smallest radii         = R_A {:.4} m, R_B {:.4} m",
            min(&ra),
            min(&rb)
        );
    }
    Ok(())
}

/// An SSP system: Co-Simulation at a fixed communication step (`--step`, default the step the
/// archive proposes, else 0.01 s), or every FMU's Model Exchange interface in one integrator
/// (`--me`).
fn run_ssp(file: &Path, o: &Options, summary: Option<&mut Vec<Value>>) -> Result<(), String> {
    let ssp = match Ssp::read(file) {
        Ok(s) => s,
        Err(e) => {
            if let Some(records) = summary {
                records.push(error_record(file, &e));
            }
            return Err(e);
        }
    };
    let mut fmus = ssp.load_fmus()?;
    for f in &mut fmus {
        f.strict = o.strict;
    }
    let stop = o
        .stop_time
        .or(ssp.stop_time)
        .ok_or("the SSD has no stop time: give --stop-time")?;
    let t0 = ssp.start_time;
    let dt = 0.01_f64.min(stop - t0);
    let interface = o.interface.unwrap_or(Interface::CoSimulation);
    let mut sys = ssp.system(&fmus, interface)?;
    let cs = interface == Interface::CoSimulation;
    master::initialize(&mut sys, t0, stop, cs.then_some(1e-6))?;
    let mut columns: Vec<(String, String)> = ssp
        .exposed
        .iter()
        .map(|(path, name)| (name.clone(), path.clone()))
        .collect();
    // The wheel radii of a component that has them (the robot's), for the plot and the
    // summary, when the system does not expose them.
    if !columns.is_empty() {
        for name in ["R_A", "R_B"] {
            let owner = ssp
                .components
                .iter()
                .zip(&fmus)
                .find(|(_, f)| f.md.variable(name).is_ok_and(|v| v.causality == "output"));
            if let Some((c, _)) = owner.filter(|_| columns.iter().all(|(n, _)| n != name)) {
                columns.push((name.to_string(), format!("{}.{name}", c.name)));
            }
        }
    }
    let mut rec = if columns.is_empty() {
        Recorder::all(&sys)
    } else {
        Recorder::with(columns)
    };
    let wall = std::time::Instant::now();
    let n = ((stop - t0) / dt).round().max(1.0) as usize;
    let result = if cs {
        let h = o.step.or(ssp.step).unwrap_or(dt);
        // Rows at communication points: every m-th, m h the multiple of h nearest 0.01 s.
        let m = ((dt / h).round() as usize).max(1);
        let rows = (((stop - t0) / (m as f64 * h)).round() as usize).max(1);
        let mut sim = master::CsSim::new(sys, t0);
        rec.sample(&mut sim.sys, t0)?;
        let r = (1..=rows).try_for_each(|k| {
            let t = if k == rows {
                stop
            } else {
                t0 + (k * m) as f64 * h
            };
            sim.advance_to(t, h)?;
            rec.sample(&mut sim.sys, t)
        });
        println!(
            "  Co-Simulation          = {} communication steps of {h} s",
            sim.steps
        );
        r
    } else {
        let options = origami_robot::integrate::Options {
            rtol: 1e-8,
            atol: 1e-10,
            ..Default::default()
        };
        let mut sim = MeSim::new(sys, t0, stop, options)?;
        rec.sample(&mut sim.sys, t0)?;
        let r = (1..=n).try_for_each(|k| {
            let t = if k == n { stop } else { t0 + k as f64 * dt };
            sim.advance_to(t)?;
            rec.sample(&mut sim.sys, t)
        });
        let s = sim.stats();
        println!(
            "  Model Exchange (DOPRI5) = {} steps accepted, {} rejected, {} events",
            s.accepted, s.rejected, sim.events
        );
        r
    };
    let tr = rec.trajectory;
    let wall = wall.elapsed().as_secs_f64();
    if let Some(records) = summary {
        let (finals, stats) = column_stats(&tr);
        let message = result.as_ref().err().cloned();
        records.push(json!({
            "file": file.display().to_string(),
            "scenario": ssp.name,
            "label": ssp.name,
            "case": 1,
            "sweep_key": Value::Null,
            "sweep_value": Value::Null,
            "interface": if cs { "CoSimulation" } else { "ModelExchange" },
            "status": if message.is_some() { "error" } else { "ok" },
            "message": message,
            "stop_time": stop,
            "t_end": tr.rows.last().map_or(t0, |row| row[0]),
            "final": finals,
            "stats": stats,
            "lyapunov": Value::Null,
            "spectrum": Value::Null,
            "regime": "unknown",
            "wall_time": wall,
        }));
    }
    println!("system {} to t = {stop} s in {wall:.3} s", ssp.name);
    summary_text(&tr)?;
    if !o.no_files {
        let csv = o.out_dir.join(format!("{}.csv", ssp.name));
        std::fs::write(&csv, tr.csv()).map_err(|e| format!("{}: {e}", csv.display()))?;
        let svg = o.out_dir.join(format!("{}.svg", ssp.name));
        plot::save(&svg, &robot_figure(&ssp.name, &tr))?;
        println!("  wrote {} and {}", csv.display(), svg.display());
    }
    result
}
