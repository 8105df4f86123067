//! The contact audit (docs/REPRODUCTION.md, "Does the paper's forcing lift a wheel?"): the
//! normal force under each wheel along the runs of Figs. 11-26, from the contact
//! formulation of the model (`Lagrange8::contact_forces`: the contact heights as
//! constraints, their multipliers the normal forces), evaluated at every output row of a
//! run through the FMU. The FMU's contact is bilateral; a negative normal force is a moment
//! where the real robot would lift that wheel off the floor.
use std::fmt::Write as _;

use crate::sim::{ix, par_runs, Row, Run};
use origami_robot::fmu::{Access, FmuModel};
use origami_robot::master::Scenario;
use origami_robot::model::{ContactForces, Inputs, Lagrange8, Robot};
use origami_robot::plot::{self as svg, Panel, Series, BLUE, GREY, RED};
use origami_robot::robot_fmu::{FmuParams, RobotFmu};

/// The model with a scenario's parameters (by their FMU names).
pub fn robot_for(sc: &Scenario) -> Result<Robot, String> {
    let mut p = FmuParams::default();
    for (name, value) in &sc.parameters {
        let v = RobotFmu::info()
            .variables
            .iter()
            .find(|v| v.name == name)
            .ok_or_else(|| format!("no parameter {name}"))?;
        match &v.access {
            Access::Param { set, .. } => set(&mut p, *value),
            Access::Integer { set, .. } => set(&mut p, *value as i32)?,
            _ => return Err(format!("{name} is not a parameter")),
        }
    }
    Robot::new(p.physics).map_err(|e| format!("{e:?}"))
}

/// The contact forces at every row of a run.
pub fn forces(robot: &Robot, run: &Run) -> Vec<(f64, ContactForces)> {
    let kkt = Lagrange8::new(robot);
    run.rows
        .iter()
        .map(|w: &Row| {
            let u = Inputs {
                t_a: w.t_a,
                t_b: w.t_b,
                tau_a: w.rec.tau_a,
                tau_b: w.rec.tau_b,
                f_a: w.f_a,
                f_b: w.f_b,
                v_ref: 0.0,
            };
            (
                w.t,
                kkt.contact_forces(&w.x, &u, [w.rec.tau_a, w.rec.tau_b]).0,
            )
        })
        .collect()
}

/// One line of the audit table.
pub struct Audit {
    pub label: String,
    pub min_n: f64,
    /// Fraction of the output rows where a wheel pulls on the floor (N < 0).
    pub lifted: f64,
    pub first_lift: Option<f64>,
    pub max_lat: f64,
}

pub fn audit(label: &str, f: &[(f64, ContactForces)]) -> Audit {
    let n = |c: &ContactForces| c.n_a.min(c.n_b);
    let lifted = f.iter().filter(|(_, c)| n(c) < 0.0).count();
    Audit {
        label: label.into(),
        min_n: f.iter().map(|(_, c)| n(c)).fold(f64::INFINITY, f64::min),
        lifted: lifted as f64 / f.len().max(1) as f64,
        first_lift: f.iter().find(|(_, c)| n(c) < 0.0).map(|(t, _)| *t),
        max_lat: f.iter().map(|(_, c)| c.f_lat.abs()).fold(0.0, f64::max),
    }
}

/// The cases audited: (scenario file, label); every sweep case (eight phases of Fig. 23).
const CASES: [(&str, &str); 7] = [
    ("fig11_calibrated", "Fig. 11 (no soil force)"),
    ("fig14", "Figs. 14-18, soil patches, m_G = 0.1 kg"),
    ("fig19", "Figs. 19-22, soil patches, m_G = 0.2 kg"),
    ("fig23", "Figs. 23-24, forced all the time, 8 phases"),
    (
        "fig25",
        "Fig. 25, forced all the time, delta2 = 0.5 / 1.5 N",
    ),
    ("fig26", "Fig. 26, forced all the time"),
    ("calibration", "calibration setting (30 s)"),
];

pub fn run(ctx: &crate::figures::Ctx) -> Result<String, String> {
    let mut table = String::from(
        "| case | smallest normal force [N] | time with a wheel pulling on the floor | first at [s] | largest lateral force [N] |\n|---|---|---|---|---|\n",
    );
    let mut fig25 = None;
    let mut weight = 0.0;
    for (file, label) in CASES {
        let sc = ctx.load(file)?;
        let mut cases: Vec<(f64, Scenario)> = sc.cases();
        if file == "fig23" {
            // Eight phases spread over the sweep.
            let n = cases.len();
            cases = (0..8).map(|k| cases[k * n / 8].clone()).collect();
        }
        if ctx.quick {
            for c in &mut cases {
                c.1.stop_time = c.1.stop_time.min(5.0);
                c.1.window_end = c.1.window_end.min(5.0);
                c.1.transient = c.1.transient.min(2.0);
            }
        }
        let scs: Vec<Scenario> = cases.iter().map(|c| c.1.clone()).collect();
        let runs = par_runs(ctx.fmu, &scs, false, 1.0)?;
        for ((value, c), r) in cases.iter().zip(&runs) {
            let robot = robot_for(c)?;
            weight = robot.m_t() * robot.params().g;
            let f = forces(&robot, r);
            let key = sc
                .sweep
                .as_ref()
                .map(|s| format!(", {} = {value:.3}", s.key))
                .unwrap_or_default();
            let a = audit(&format!("{label}{key}"), &f);
            let _ = writeln!(
                table,
                "| {} | {:.2} | {:.1} % | {} | {:.2} |",
                a.label,
                a.min_n,
                100.0 * a.lifted,
                a.first_lift.map_or("never".into(), |t| format!("{t:.3}")),
                a.max_lat
            );
            if file == "fig25" {
                fig25 = Some((r.clone(), f));
            }
        }
    }
    let _ = writeln!(table, "\nWeight of the robot m_t g = {weight:.3} N.");
    if let Some((r, f)) = fig25 {
        let window = |t: f64| t <= 0.2;
        let tt: Vec<f64> = f.iter().filter(|p| window(p.0)).map(|p| p.0).collect();
        let na: Vec<f64> = f.iter().filter(|p| window(p.0)).map(|p| p.1.n_a).collect();
        let nb: Vec<f64> = f.iter().filter(|p| window(p.0)).map(|p| p.1.n_b).collect();
        let fa: Vec<f64> = r
            .rows
            .iter()
            .filter(|w| window(w.t))
            .map(|w| w.f_a)
            .collect();
        let ra: Vec<f64> = r
            .rows
            .iter()
            .filter(|w| window(w.t))
            .map(|w| w.x[ix::R_A])
            .collect();
        let forces = Panel::new("(a) normal forces, first 0.2 s", "t [s]", "N [N]")
            .with(Series::line("N_A", BLUE, tt.clone(), na))
            .with(Series::line("N_B", RED, tt.clone(), nb))
            .with(Series::dashed(
                "m_t g / 2",
                GREY,
                vec![0.0, 0.2],
                vec![weight / 2.0; 2],
            ))
            .with(Series::dashed("0", GREY, vec![0.0, 0.2], vec![0.0; 2]));
        let soil = Panel::new(
            "(b) soil force on A and radius of A",
            "t [s]",
            "F_A [N], 100 R_A [m]",
        )
        .with(Series::line("F_A", BLUE, tt.clone(), fa))
        .with(Series::line(
            "100 R_A",
            RED,
            tt,
            ra.iter().map(|r| 100.0 * r).collect(),
        ));
        let s = svg::render(
            "Contact: the normal forces of the bilateral contact under the Fig. 25 forcing",
            &[forces, soil],
            2,
            560.0,
            380.0,
        );
        table.push_str(&ctx.save("contact_fig25", &s)?);
    }
    std::fs::write(ctx.out.join("contact.md"), &table).map_err(|e| e.to_string())?;
    Ok(table)
}
