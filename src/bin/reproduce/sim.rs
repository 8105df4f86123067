//! The reproduction's view of a run of the crate's master ([`origami_robot::master::run`]):
//! the robot's states and recorded outputs as fixed arrays per row, the soil patches under
//! each wheel, the Poincaré samples and the Lyapunov exponent.
use origami_robot::master::run::{self as master_run, state_weight, RunOptions};
use origami_robot::master::scenario::{Scenario, Where};
use origami_robot::master::Fmu;
pub use origami_robot::model::{idx as ix, NX};

/// Outputs recorded besides the states.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Recorded {
    pub x_g: f64,
    pub y_g: f64,
    pub omega_a: f64,
    pub omega_b: f64,
    pub tau_a: f64,
    pub tau_b: f64,
    pub theta: f64,
}

/// One output row.
#[derive(Debug, Clone, Copy)]
pub struct Row {
    pub t: f64,
    pub x: [f64; NX],
    pub rec: Recorded,
    /// Wheel A / B contact inside a soil patch.
    pub in_a: bool,
    pub in_b: bool,
    pub t_a: f64,
    pub t_b: f64,
    /// The soil forces the equations saw (input and built-in) [N].
    pub f_a: f64,
    pub f_b: f64,
}

#[derive(Debug, Clone, Default)]
pub struct Run {
    pub rows: Vec<Row>,
    pub sections: Vec<(f64, [f64; NX])>,
    pub half_sections: Vec<(f64, [f64; NX])>,
    pub lyapunov: Option<f64>,
    pub lyap_log: Vec<(f64, f64)>,
    pub evaluations: usize,
    pub steps: usize,
    pub failed: Option<(f64, String)>,
}

/// The state names in the model's order ([`ix`]).
pub const STATES: [&str; NX] = [
    "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
];

fn array(v: &[f64]) -> [f64; NX] {
    let mut a = [0.0; NX];
    a.copy_from_slice(v);
    a
}

/// Weighted distance of two states [m] (the master's metric for Lyapunov estimates).
pub fn distance(a: &[f64; NX], b: &[f64; NX]) -> f64 {
    let w: [f64; NX] = std::array::from_fn(|i| state_weight(STATES[i]));
    master_run::distance(&w, a, b)
}

/// The outputs a run records besides the states, in the order [`Row`] takes them.
const RECORDED: [&str; 15] = [
    "x_G",
    "y_G",
    "omega_A",
    "omega_B",
    "tau_A_applied",
    "tau_B_applied",
    "theta",
    "x_contact_A",
    "y_contact_A",
    "x_contact_B",
    "y_contact_B",
    "T_A",
    "T_B",
    "F_A_applied",
    "F_B_applied",
];

/// Run one case through the FMU's Model Exchange interface (a twin when `lyapunov`), the
/// scenario's tolerances scaled by `tol_factor`.
pub fn run_fmu(fmu: &Fmu, sc: &Scenario, lyapunov: bool, tol_factor: f64) -> Result<Run, String> {
    if fmu
        .md
        .states()
        .iter()
        .map(|&k| fmu.md.variables[k].name.as_str())
        .ne(STATES)
    {
        return Err("the FMU's states are not the robot's (x, y, Phi, R_A, ...)".into());
    }
    // The paper's runs lift the wheels almost at once: the reproduction reports that in its
    // contact audit (`-- contact`), not as a warning per run, unless a scenario says. Only
    // the columns read below are recorded (the contact forces N_A, N_B, F_lat are costly
    // outputs, evaluated per recorded row).
    let mut sc = sc.clone();
    if sc.parameter("lift_off").is_none() {
        sc.set_parameter("lift_off", 1.0);
    }
    if sc.outputs.is_none() {
        sc.outputs = Some(
            STATES
                .iter()
                .chain(&RECORDED)
                .map(|n| n.to_string())
                .collect(),
        );
    }
    let sc = &sc;
    let r = master_run::run(
        fmu,
        sc,
        RunOptions {
            lyapunov,
            tol_factor,
            ..RunOptions::default()
        },
    );
    let tr = &r.trajectory;
    let col = |n: &str| tr.column(n);
    let states: Vec<Vec<f64>> = STATES.iter().map(|n| col(n)).collect::<Result<_, _>>()?;
    let names = RECORDED;
    let out: Vec<Vec<f64>> = names.iter().map(|n| col(n)).collect::<Result<_, _>>()?;
    let patches = sc
        .forcing
        .filter(|f| f.place == Where::Patches)
        .map(|_| sc.patches.clone())
        .unwrap_or_default();
    let always = sc.forcing.is_some_and(|f| f.place == Where::Always);
    let on = |x: f64, y: f64| always || origami_robot::terrain::on_patch(&patches, x, y);
    let rows = (0..tr.rows.len())
        .map(|k| Row {
            t: tr.rows[k][0],
            x: std::array::from_fn(|i| states[i][k]),
            rec: Recorded {
                x_g: out[0][k],
                y_g: out[1][k],
                omega_a: out[2][k],
                omega_b: out[3][k],
                tau_a: out[4][k],
                tau_b: out[5][k],
                theta: out[6][k],
            },
            in_a: on(out[7][k], out[8][k]),
            in_b: on(out[9][k], out[10][k]),
            t_a: out[11][k],
            t_b: out[12][k],
            f_a: out[13][k],
            f_b: out[14][k],
        })
        .collect();
    Ok(Run {
        rows,
        sections: r.sections.iter().map(|(t, x)| (*t, array(x))).collect(),
        half_sections: r
            .half_sections
            .iter()
            .map(|(t, x)| (*t, array(x)))
            .collect(),
        lyapunov: r.lyapunov,
        lyap_log: r.lyap_log,
        evaluations: r.stats.evaluations,
        steps: r.stats.accepted,
        failed: r.failed,
    })
}

/// Run many cases on all cores (rayon), in order, with a progress bar on the terminal.
pub fn par_runs(
    fmu: &Fmu,
    cases: &[Scenario],
    lyapunov: bool,
    tol_factor: f64,
) -> Result<Vec<Run>, String> {
    use indicatif::{ProgressBar, ProgressStyle};
    use rayon::prelude::*;
    let bar = ProgressBar::new(cases.len() as u64);
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} (eta {eta})")
    {
        bar.set_style(style);
    }
    let out: Vec<Result<Run, String>> = cases
        .par_iter()
        .map(|c| {
            let r = run_fmu(fmu, c, lyapunov, tol_factor);
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();
    out.into_iter().collect()
}
