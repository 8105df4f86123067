//! The `euler` subcommand: fixed-step explicit Euler directly on the Rust model.
//!
//! It is the reference for the FMU's Euler run in fmpy, so it uses fmpy's time grid:
//! t_n = t_0 + n h and x_{n+1} = x_n + (t_{n+1} - t_n) dx(x_n) (fmpy `ForwardEuler.step`).
//! The model is autonomous, so only the step lengths matter; this reproduces them exactly.
use std::fmt::Write as _;

use origami_robot::model::{idx, DriveMode, Inputs, Real, Robot, RobotParams, NX};

/// The state names, in the order of [`idx`] (the FMU's variable names).
pub const STATE_NAMES: [&str; NX] = [
    "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
];

struct Options {
    step: Real,
    stop: Real,
    out: std::path::PathBuf,
    drive_mode: DriveMode,
    v0: Option<Real>,
    inputs: Inputs<Real>,
}

fn parse_real(flag: &str, s: Option<&String>) -> Result<Real, String> {
    let s = s.ok_or_else(|| format!("{flag} needs a value"))?;
    s.parse::<Real>()
        .map_err(|e| format!("{flag} {s:?}: {e}"))
        .and_then(|v| {
            if v.is_finite() {
                Ok(v)
            } else {
                Err(format!("{flag} {s:?} is not finite"))
            }
        })
}

fn set_input(u: &mut Inputs<Real>, name: &str, value: Real) -> Result<(), String> {
    let slot = match name {
        "T_A" => &mut u.t_a,
        "T_B" => &mut u.t_b,
        "tau_A" => &mut u.tau_a,
        "tau_B" => &mut u.tau_b,
        "F_A" => &mut u.f_a,
        "F_B" => &mut u.f_b,
        "v_ref" => &mut u.v_ref,
        _ => return Err(format!("--set: {name:?} is not an input")),
    };
    *slot = value;
    Ok(())
}

fn parse(args: &[String]) -> Result<Options, String> {
    let mut step = None;
    let mut stop = None;
    let mut out = None;
    let mut drive_mode = RobotParams::default().drive_mode;
    let mut v0 = None;
    let mut inputs = Inputs::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--step" => step = Some(parse_real("--step", it.next())?),
            "--stop" => stop = Some(parse_real("--stop", it.next())?),
            "--out" => out = Some(it.next().ok_or("--out needs a file")?.into()),
            "--v0" => v0 = Some(parse_real("--v0", it.next())?),
            "--drive-mode" => {
                let s = it.next().ok_or("--drive-mode needs 1 or 2")?;
                let i: i32 = s.parse().map_err(|e| format!("--drive-mode {s:?}: {e}"))?;
                drive_mode = DriveMode::from_int(i)
                    .ok_or_else(|| format!("--drive-mode {i}: must be 1 (torque) or 2 (speed)"))?;
            }
            "--set" => {
                let s = it.next().ok_or("--set needs NAME=VALUE")?;
                let (name, value) = s
                    .split_once('=')
                    .ok_or_else(|| format!("--set {s:?}: expected NAME=VALUE"))?;
                let v = parse_real("--set", Some(&value.to_string()))?;
                set_input(&mut inputs, name.trim(), v)?;
            }
            other => return Err(format!("euler: unknown option {other:?}")),
        }
    }
    let step = step.ok_or("euler: --step is required")?;
    let stop = stop.ok_or("euler: --stop is required")?;
    if step <= 0.0 || stop <= 0.0 {
        return Err("euler: --step and --stop must be > 0".into());
    }
    Ok(Options {
        step,
        stop,
        out: out.ok_or("euler: --out is required")?,
        drive_mode,
        v0,
        inputs,
    })
}

/// One CSV row: time and the states with 17 significant digits (round-trips an f64).
fn push_row(csv: &mut String, t: Real, x: &[Real; NX]) {
    let _ = write!(csv, "{t:.16e}");
    for v in x {
        let _ = write!(csv, ",{v:.16e}");
    }
    csv.push('\n');
}

pub fn run(args: &[String]) -> Result<(), String> {
    let o = parse(args)?;
    let params = RobotParams {
        drive_mode: o.drive_mode,
        ..RobotParams::default()
    };
    let robot = Robot::new(params).map_err(|e| e.to_string())?;
    let mut x = robot.default_state().map_err(|e| e.to_string())?;
    if let Some(v0) = o.v0 {
        x[idx::V] = v0;
    }
    // Number of steps on the grid t_n = n h, stopping where fmpy does (|t - stop| tiny).
    let n_steps = (o.stop / o.step).round() as u64;
    if ((n_steps as Real) * o.step - o.stop).abs() > 1e-9 * o.stop {
        return Err(format!(
            "euler: --stop {} is not a multiple of --step {}",
            o.stop, o.step
        ));
    }
    let mut csv = String::with_capacity((n_steps as usize + 2) * 260);
    csv.push_str("time");
    for name in STATE_NAMES {
        csv.push(',');
        csv.push_str(name);
    }
    csv.push('\n');
    let mut dx = [0.0; NX];
    let mut t = 0.0;
    push_row(&mut csv, t, &x);
    for n in 0..n_steps {
        robot
            .derivatives(&x, &o.inputs, &mut dx)
            .map_err(|e| format!("euler: at t = {t}: {e}"))?;
        let t_next = (n + 1) as Real * o.step;
        let dt = t_next - t;
        for (xi, dxi) in x.iter_mut().zip(dx.iter()) {
            *xi += dt * dxi;
        }
        t = t_next;
        push_row(&mut csv, t, &x);
    }
    if let Some(parent) = o.out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
    }
    std::fs::write(&o.out, csv).map_err(|e| format!("cannot write {}: {e}", o.out.display()))?;
    println!(
        "euler: {n_steps} steps of {} s to t = {t}; wrote {}",
        o.step,
        o.out.display()
    );
    Ok(())
}
