//! One function per figure of Sec. 5: load the scenario file(s), run the cases through the
//! FMU, write the SVG into the output folder and return a short Markdown summary.
use std::fmt::Write as _;
use std::path::PathBuf;

use crate::diag::{classify, synchronisation_time, Regime};
use crate::sim::{ix, par_runs, run_fmu, Run, NX};
use origami_robot::master::{Fmu, Scenario};
use origami_robot::plot::{
    self as svg, Panel, Series, BLACK, BLUE, GREEN, GREY, ORANGE, PURPLE, RED,
};

/// Figure groups: fig14 writes Figs. 14-18, fig19 Figs. 19-22, fig23 Figs. 23-24, regimes the
/// FMU regime table at two tolerances.
pub const NAMES: [&str; 10] = [
    "fig11", "fig12", "fig13", "fig14", "fig19", "fig23", "fig25", "fig26", "regimes", "contact",
];

pub struct Ctx<'a> {
    pub fmu: &'a Fmu,
    pub scenarios: PathBuf,
    pub out: PathBuf,
    pub quick: bool,
}

impl Ctx<'_> {
    pub fn load(&self, name: &str) -> Result<Scenario, String> {
        Scenario::load(&self.scenarios.join(format!("{name}.toml")))
    }
    pub fn save(&self, name: &str, svg: &str) -> Result<String, String> {
        let p = self.out.join(format!("{name}.svg"));
        svg::save(&p, svg)?;
        Ok(format!("figure: {}\n", p.display()))
    }
}

fn col(r: &Run, f: impl Fn(&crate::sim::Row) -> f64) -> Vec<f64> {
    r.rows.iter().map(f).collect()
}

fn times(r: &Run) -> Vec<f64> {
    col(r, |w| w.t)
}

fn failed_note(r: &Run) -> String {
    match &r.failed {
        Some((t, e)) => format!(" (stopped at t = {t:.3} s: {e})"),
        None => String::new(),
    }
}

fn section_points(r: &Run) -> Vec<[f64; NX]> {
    r.sections.iter().map(|s| s.1).collect()
}

/// Heading [deg] at the last row.
fn final_heading(r: &Run) -> f64 {
    r.rows
        .last()
        .map_or(f64::NAN, |w| w.x[ix::PHI].to_degrees())
}

pub fn run_figure(ctx: &Ctx, name: &str) -> Result<String, String> {
    match name {
        "fig11" => fig11(ctx),
        "fig12" => fig12(ctx),
        "fig13" => fig13(ctx),
        "fig14" => patches(ctx, "fig14", [14, 15, 16, 17, 18]),
        "fig19" => patches(ctx, "fig19", [19, 0, 20, 21, 22]),
        "fig23" => fig23(ctx),
        "fig25" => sync_fig(ctx, "fig25"),
        "fig26" => sync_fig(ctx, "fig26"),
        "regimes" => regimes(ctx),
        "contact" => crate::contact::run(ctx),
        _ => Err(format!("unknown figure {name}")),
    }
}

fn path_panel(title: &str, runs: &[(&str, &'static str, &Run)]) -> Panel {
    let mut p = Panel::new(title, "X_G [m]", "Y_G [m]");
    p.equal = true;
    for (label, color, r) in runs {
        p = p.with(Series::line(
            label,
            color,
            col(r, |w| w.rec.x_g),
            col(r, |w| w.rec.y_g),
        ));
    }
    p
}

fn fig11(ctx: &Ctx) -> Result<String, String> {
    let sc = ctx.load("fig11_calibrated")?;
    let r = run_fmu(ctx.fmu, &sc, false, 1.0)?;
    let t = times(&r);
    let temps = Panel::new("(a) thermal load", "t [s]", "T [K]")
        .with(Series::line("T_A", BLUE, t.clone(), col(&r, |w| w.t_a)))
        .with(Series::dashed("T_B", RED, t.clone(), col(&r, |w| w.t_b)));
    let path = path_panel("(b) path of G", &[("speed-driven, 2 m/s", BLACK, &r)]);
    let radii = Panel::new("(c) wheel radii", "t [s]", "R [m]")
        .with(Series::line(
            "R_A",
            BLUE,
            t.clone(),
            col(&r, |w| w.x[ix::R_A]),
        ))
        .with(Series::dashed(
            "R_B",
            RED,
            t.clone(),
            col(&r, |w| w.x[ix::R_B]),
        ));
    let heading = Panel::new("(d) heading", "t [s]", "Phi [deg]").with(Series::line(
        "Phi",
        BLACK,
        t.clone(),
        col(&r, |w| w.x[ix::PHI].to_degrees()),
    ));
    let svg = svg::render(
        "Fig. 11: speed-driven robot, heating/cooling cycle on A then on B",
        &[temps, path, radii, heading],
        2,
        560.0,
        380.0,
    );
    let mut s = ctx.save("fig11", &svg)?;
    // Heading at the middle of each excerpt.
    let at = |tt: f64| {
        r.rows
            .iter()
            .min_by(|a, b| (a.t - tt).abs().total_cmp(&(b.t - tt).abs()))
            .map_or(f64::NAN, |w| w.x[ix::PHI].to_degrees())
    };
    let rmin_a = col(&r, |w| w.x[ix::R_A])
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    let _ = writeln!(
        s,
        "heading [deg] at t = 1, 8.5, 17.5 s: {:.2}, {:.2}, {:.2}; final heading {:.3} deg; \
         smallest R_A {:.4} m (cold {:.4} m); {} steps, {} FMU evaluations{}",
        at(1.0),
        at(8.5),
        at(17.5),
        final_heading(&r),
        rmin_a,
        r.rows[0].x[ix::R_A],
        r.steps,
        r.evaluations,
        failed_note(&r)
    );
    for w in r
        .rows
        .iter()
        .filter(|w| (w.t * 100.0).round() % 100.0 == 0.0)
    {
        let _ = write!(s, "t={:.0}: ({:.2}, {:.2}) ", w.t, w.rec.x_g, w.rec.y_g);
    }
    s.push('\n');
    Ok(s)
}

fn fig12(ctx: &Ctx) -> Result<String, String> {
    let sc = ctx.load("fig12")?;
    let cases: Vec<Scenario> = sc.cases().into_iter().map(|c| c.1).collect();
    let runs = par_runs(ctx.fmu, &cases, false, 1.0)?;
    let (sp, tq) = (&runs[0], &runs[1]);
    let path = path_panel(
        "(a) paths of G",
        &[
            ("speed-driven", BLACK, sp),
            ("torque-driven, 0.0141 N.m", ORANGE, tq),
        ],
    );
    let mut panels = vec![path];
    for (letters, title, r) in [
        (["(b)", "(c)"], "speed-driven", sp),
        (["(d)", "(e)"], "torque-driven", tq),
    ] {
        let t = times(r);
        panels.push(
            Panel::new(
                &format!("{} {title}: wheel torques", letters[0]),
                "t [s]",
                "tau [N.m]",
            )
            .with(Series::line(
                "tau_A",
                BLUE,
                t.clone(),
                col(r, |w| w.rec.tau_a),
            ))
            .with(Series::dashed(
                "tau_B",
                RED,
                t.clone(),
                col(r, |w| w.rec.tau_b),
            )),
        );
        panels.push(
            Panel::new(
                &format!("{} {title}: wheel spin rates", letters[1]),
                "t [s]",
                "omega [rad/s]",
            )
            .with(Series::line(
                "omega_A",
                BLUE,
                t.clone(),
                col(r, |w| w.rec.omega_a),
            ))
            .with(Series::dashed(
                "omega_B",
                RED,
                t.clone(),
                col(r, |w| w.rec.omega_b),
            )),
        );
    }
    let t = times(tq);
    panels.push(
        Panel::new("(f) forward speed v", "t [s]", "v [m/s]")
            .with(Series::line(
                "speed-driven",
                BLACK,
                times(sp),
                col(sp, |w| w.x[ix::V]),
            ))
            .with(Series::line(
                "torque-driven",
                ORANGE,
                t,
                col(tq, |w| w.x[ix::V]),
            )),
    );
    let svg = svg::render(
        "Fig. 12: speed-driven vs torque-driven (tau_A = tau_B = 0.0141 N.m), same thermal load",
        &panels,
        2,
        560.0,
        360.0,
    );
    let mut s = ctx.save("fig12", &svg)?;
    let mut s0 = String::new();
    let tau0 = sp.rows[1].rec.tau_a;
    let at = |r: &Run, tt: f64| {
        r.rows
            .iter()
            .min_by(|a, b| (a.t - tt).abs().total_cmp(&(b.t - tt).abs()))
            .map_or((f64::NAN, f64::NAN, f64::NAN), |w| {
                (w.rec.tau_a, w.rec.tau_b, w.x[ix::V])
            })
    };
    let (ta5, tb5, _) = at(sp, 5.5);
    let (_, _, v5) = at(tq, 5.5);
    let (ta13, tb13, _) = at(sp, 13.5);
    let len = |r: &Run| {
        r.rows
            .windows(2)
            .map(|w| (w[1].rec.x_g - w[0].rec.x_g).hypot(w[1].rec.y_g - w[0].rec.y_g))
            .sum::<f64>()
    };
    let _ = writeln!(
        s0,
        "speed-driven torques at 5.5 s (A hot) {ta5:.5} / {tb5:.5} N.m, at 13.5 s (B hot) \
         {ta13:.5} / {tb13:.5} N.m; torque-driven speed at 5.5 s {v5:.3} m/s; path lengths \
         {:.2} m (speed) and {:.2} m (torque)",
        len(sp),
        len(tq)
    );
    let tau_max = col(sp, |w| w.rec.tau_a).into_iter().fold(0.0, f64::max);
    let v_min = col(tq, |w| w.x[ix::V])
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    let v_end = tq.rows.last().map_or(f64::NAN, |w| w.x[ix::V]);
    let _ = writeln!(
        s,
        "speed-driven: straight-line torque {tau0:.5} N.m, largest {tau_max:.5} N.m, final heading \
         {:.2} deg{}; torque-driven: speed {:.3} m/s at the end, smallest {v_min:.3} m/s, final \
         heading {:.2} deg{}",
        final_heading(sp),
        failed_note(sp),
        v_end,
        final_heading(tq),
        failed_note(tq)
    );
    s.push_str(&s0);
    Ok(s)
}

fn heading_change(r: &Run) -> f64 {
    final_heading(r) - r.rows[0].x[ix::PHI].to_degrees()
}

fn fig13(ctx: &Ctx) -> Result<String, String> {
    let names = ["fig13_I", "fig13_II", "fig13_III", "fig13_IV"];
    let cases: Vec<Scenario> = names
        .iter()
        .map(|n| ctx.load(n))
        .collect::<Result<_, _>>()?;
    let runs = par_runs(ctx.fmu, &cases, false, 1.0)?;
    let titles = [
        "(a) Case I: reference (Fig. 11 cycle)",
        "(b) Case II: both partial (335 K)",
        "(c) Case III: A partial, B complete",
        "(d) Case IV: A complete, B partial",
    ];
    let mut panels = vec![];
    let mut s = String::new();
    for ((title, r), name) in titles.iter().zip(&runs).zip(names) {
        panels.push(path_panel(title, &[("path of G", BLACK, r)]));
        let rmin = |i: usize| col(r, |w| w.x[i]).into_iter().fold(f64::INFINITY, f64::min);
        let _ = writeln!(
            s,
            "{name}: final heading {:.2} deg, smallest R_A {:.4} m, R_B {:.4} m{}",
            heading_change(r),
            rmin(ix::R_A),
            rmin(ix::R_B),
            failed_note(r)
        );
    }
    // The plateau study.
    let sc = ctx.load("fig13_plateau")?;
    let cs = sc.cases();
    let plateau_cases: Vec<Scenario> = cs.iter().map(|c| c.1.clone()).collect();
    let pruns = par_runs(ctx.fmu, &plateau_cases, false, 1.0)?;
    let lens: Vec<f64> = cs.iter().map(|c| c.0).collect();
    let dphi: Vec<f64> = pruns.iter().map(heading_change).collect();
    // Mean curvature during the plateau: yaw rate over speed, averaged over the plateau
    // (starting 0.5 s after the ramp, when the radius has settled).
    let kappa: Vec<f64> = pruns
        .iter()
        .zip(&plateau_cases)
        .map(|(r, c)| {
            let (t0, t1) = (c.profile_time[2] + 0.5, c.profile_time[3]);
            let v: Vec<f64> = r
                .rows
                .iter()
                .filter(|w| w.t >= t0 && w.t <= t1)
                .map(|w| w.x[ix::PHI_DOT] / w.x[ix::V])
                .collect();
            if v.is_empty() {
                f64::NAN
            } else {
                v.iter().sum::<f64>() / v.len() as f64
            }
        })
        .collect();
    let (slope, icpt, r2) = linear_fit(&lens, &dphi);
    let fit: Vec<f64> = lens.iter().map(|l| icpt + slope * l).collect();
    panels.push(
        Panel::new(
            "(e) heading change vs plateau length (A heated)",
            "plateau [s]",
            "Delta Phi [deg]",
        )
        .with(Series::points("simulated", BLACK, lens.clone(), dphi.clone()).width(3.5))
        .with(Series::dashed(
            &format!("fit {slope:.1} deg/s, R2 = {r2:.4}"),
            RED,
            lens.clone(),
            fit,
        )),
    );
    panels.push(
        Panel::new(
            "(f) curvature on the plateau",
            "plateau [s]",
            "Phi_dot / v [1/m]",
        )
        .with(
            Series::points("mean over the plateau", BLACK, lens.clone(), kappa.clone()).width(3.5),
        ),
    );
    let svg = svg::render(
        "Fig. 13: partial and complete transformations; heading change vs hot-plateau length",
        &panels,
        2,
        560.0,
        380.0,
    );
    let mut out = ctx.save("fig13", &svg)?;
    out.push_str(&s);
    let _ = writeln!(
        out,
        "plateau lengths {lens:?} s -> heading changes {:?} deg; linear fit slope {slope:.2} deg/s, \
         intercept {icpt:.2} deg, R^2 = {r2:.5}; plateau curvature {:?} 1/m",
        dphi.iter().map(|v| (v * 100.0).round() / 100.0).collect::<Vec<_>>(),
        kappa.iter().map(|v| (v * 1e4).round() / 1e4).collect::<Vec<_>>()
    );
    Ok(out)
}

fn linear_fit(x: &[f64], y: &[f64]) -> (f64, f64, f64) {
    let n = x.len() as f64;
    let mx = x.iter().sum::<f64>() / n;
    let my = y.iter().sum::<f64>() / n;
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    let syy: f64 = y.iter().map(|b| (b - my).powi(2)).sum();
    let slope = sxy / sxx;
    (slope, my - slope * mx, sxy * sxy / (sxx * syy))
}

const CASE_COLORS: [&str; 4] = [BLACK, BLUE, GREEN, RED];

fn regime_of(r: &Run) -> (Regime, usize) {
    classify(&section_points(r), r.lyapunov)
}

/// Figs. 14-18 (or 19-22): patches, binary series, radii, phase portraits of A and B.
fn patches(ctx: &Ctx, name: &str, numbers: [u32; 5]) -> Result<String, String> {
    let sc = ctx.load(name)?;
    let cs = sc.cases();
    let cases: Vec<Scenario> = cs.iter().map(|c| c.1.clone()).collect();
    let runs = par_runs(ctx.fmu, &cases, sc.lyapunov, 1.0)?;
    let m_g = sc.parameter("m_G").unwrap_or(0.1);
    let rects: Vec<[f64; 4]> = sc
        .patches
        .iter()
        .map(|p| [p.x_min, p.x_max, p.y_min, p.y_max])
        .collect();
    let letters = ["(a)", "(b)", "(c)", "(d)"];
    let mut out = String::new();
    let mut paths = vec![];
    let mut binary = vec![];
    let mut radii = vec![];
    let mut phase = [vec![], vec![]];
    for (k, ((d2, _), r)) in cs.iter().zip(&runs).enumerate() {
        let tag = format!("{} delta2 = {d2} N", letters[k]);
        let mut p = path_panel(&tag, &[("path of G", CASE_COLORS[k], r)]);
        p.rects = rects.clone();
        paths.push(p);
        let t = times(r);
        binary.push(
            Panel::new(&tag, "t [s]", "outside (1) / inside (0)")
                .with(Series::line(
                    "wheel A",
                    BLUE,
                    t.clone(),
                    col(r, |w| if w.in_a { 0.0 } else { 1.0 }),
                ))
                .with(Series::dashed(
                    "wheel B",
                    RED,
                    t.clone(),
                    col(r, |w| if w.in_b { 0.0 } else { 1.0 } + 0.02),
                ))
                .with(Series::line("", GREY, vec![], vec![])),
        );
        if let Some(b) = binary.last_mut() {
            b.yrange = Some((-0.15, 1.25));
        }
        radii.push(
            Panel::new(&tag, "t [s]", "R [m]")
                .with(Series::line("R_A", BLUE, t.clone(), col(r, |w| w.x[ix::R_A])).width(0.8))
                .with(Series::line("R_B", RED, t.clone(), col(r, |w| w.x[ix::R_B])).width(0.8)),
        );
        let (regime, npts) = regime_of(r);
        for (wi, (ri, rdi, color)) in [(ix::R_A, ix::R_A_DOT, BLUE), (ix::R_B, ix::R_B_DOT, RED)]
            .into_iter()
            .enumerate()
        {
            let win: Vec<&crate::sim::Row> = r
                .rows
                .iter()
                .filter(|w| w.t >= sc.transient && w.t <= sc.window_end)
                .collect();
            let secs = &r.sections;
            phase[wi].push(
                Panel::new(&tag, &format!("R_{} [m]", ["A", "B"][wi]), "R_dot [m/s]")
                    .with(
                        Series::line(
                            &format!("orbit {:.0}-{:.0} s", sc.transient, sc.window_end),
                            GREY,
                            win.iter().map(|w| w.x[ri]).collect(),
                            win.iter().map(|w| w.x[rdi]).collect(),
                        )
                        .width(0.5),
                    )
                    .with(
                        Series::points(
                            "Poincare section",
                            color,
                            secs.iter().map(|s| s.1[ri]).collect(),
                            secs.iter().map(|s| s.1[rdi]).collect(),
                        )
                        .width(2.5),
                    )
                    .note(&format!(
                        "{} ({npts} distinct points, lambda = {:.2} 1/s)",
                        regime.label(),
                        r.lyapunov.unwrap_or(f64::NAN)
                    )),
            );
        }
        let enter = |f: &dyn Fn(&crate::sim::Row) -> bool| {
            let mut spans = vec![];
            let mut start = None;
            for w in &r.rows {
                match (f(w), start) {
                    (true, None) => start = Some(w.t),
                    (false, Some(t0)) => {
                        spans.push(format!("{t0:.2}-{:.2}", w.t));
                        start = None;
                    }
                    _ => {}
                }
            }
            if let Some(t0) = start {
                spans.push(format!("{t0:.2}-end"));
            }
            spans.join(", ")
        };
        let _ = writeln!(
            out,
            "delta2 = {d2}: A on soil {} s; B on soil {} s; final heading {:.1} deg; final radii \
             {:.4} / {:.4} m; 12-18 s: {} ({} distinct Poincare points, {} at 2 pi/200 s, lambda = \
             {:.2} 1/s){}",
            enter(&|w| w.in_a),
            enter(&|w| w.in_b),
            heading_change(r),
            r.rows.last().map_or(f64::NAN, |w| w.x[ix::R_A]),
            r.rows.last().map_or(f64::NAN, |w| w.x[ix::R_B]),
            regime.label(),
            npts,
            crate::diag::distinct_points(
                &r.half_sections.iter().map(|s| s.1).collect::<Vec<_>>(),
                10_000
            ),
            r.lyapunov.unwrap_or(f64::NAN),
            failed_note(r)
        );
    }
    let mut files = String::new();
    let mg = format!("m_G = {m_g} kg");
    let sets: [(u32, &str, Vec<Panel>); 5] = [
        (
            numbers[0],
            "paths through the soil patches (hatched)",
            paths,
        ),
        (
            numbers[1],
            "on-soil binary series (1 outside, 0 inside a patch)",
            binary,
        ),
        (numbers[2], "wheel radii", radii),
        (
            numbers[3],
            "phase portrait and Poincare section of wheel A",
            phase[0].clone(),
        ),
        (
            numbers[4],
            "phase portrait and Poincare section of wheel B",
            phase[1].clone(),
        ),
    ];
    for (num, what, panels) in sets.iter() {
        if *num == 0 {
            // Figs. 19-22 have no binary-series figure; keep it under a suffixed name.
            let svg = svg::render(
                &format!("Figs. 19-22 companion: {what}, {mg}"),
                panels,
                2,
                560.0,
                340.0,
            );
            files.push_str(&ctx.save("fig19_binary", &svg)?);
            continue;
        }
        let svg = svg::render(
            &format!("Fig. {num}: {what}, {mg}"),
            panels,
            2,
            560.0,
            360.0,
        );
        files.push_str(&ctx.save(&format!("fig{num}"), &svg)?);
    }
    Ok(files + &out)
}

/// Classify the Poincaré samples of a spectrum run: (R_A samples, regime, points, lambda).
fn fig23(ctx: &Ctx) -> Result<String, String> {
    let mut sc = ctx.load("fig23")?;
    if ctx.quick {
        if let Some(s) = sc.sweep.as_mut() {
            let n = 60;
            s.values = (0..n)
                .map(|i| 2.0 * std::f64::consts::PI * i as f64 / (n - 1) as f64)
                .collect();
        }
    }
    let cs = sc.cases();
    let cases: Vec<Scenario> = cs.iter().map(|c| c.1.clone()).collect();
    let t0 = std::time::Instant::now();
    let runs = par_runs(ctx.fmu, &cases, sc.lyapunov, 1.0)?;
    let wall = t0.elapsed().as_secs_f64();
    let (mut bx, mut by, mut cx, mut cy) = (vec![], vec![], vec![], vec![]);
    let mut lx = vec![];
    let mut ly = vec![];
    let mut nx = vec![];
    let mut ny = vec![];
    let mut periodic = vec![];
    let mut chaotic = vec![];
    let mut counts: std::collections::BTreeMap<String, usize> = Default::default();
    for ((rho, _), r) in cs.iter().zip(&runs) {
        let (regime, n) = regime_of(r);
        *counts.entry(regime.label()).or_default() += 1;
        for s in &r.sections {
            if regime == Regime::Chaotic {
                cx.push(*rho);
                cy.push(s.1[ix::R_A]);
            } else {
                bx.push(*rho);
                by.push(s.1[ix::R_A]);
            }
        }
        lx.push(*rho);
        ly.push(r.lyapunov.unwrap_or(f64::NAN));
        nx.push(*rho);
        ny.push(n as f64);
        if regime.is_periodic() {
            periodic.push(*rho);
        }
        if regime == Regime::Chaotic {
            chaotic.push(*rho);
        }
    }
    let spec = Panel::new(
        "(b) spectrum diagram: R_A at the Poincare section (t = k 2pi/100 s, 20-26.3 s)",
        "rho [rad]",
        "R_A [m]",
    )
    .with(Series::points("periodic / other", BLACK, bx, by).width(0.9))
    .with(Series::points("chaotic", RED, cx, cy).width(0.9));
    let lyap = Panel::new("(c) largest Lyapunov exponent", "rho [rad]", "lambda [1/s]")
        .with(Series::points("lambda", PURPLE, lx, ly).width(1.5));
    let npts = Panel::new(
        "(d) distinct Poincare points (of 100)",
        "rho [rad]",
        "count",
    )
    .with(Series::points("count", GREEN, nx, ny).width(1.5));
    // (a) the force over one period with the section instants.
    let tt: Vec<f64> = (0..=400)
        .map(|i| i as f64 * sc.section_period / 400.0)
        .collect();
    let fa = sc
        .forcing
        .ok_or("the scenario has no [forcing]")?
        .signal(true);
    let force = Panel::new(
        "(a) F(t) over one period 2pi/100 s (rho = 0)",
        "t [s]",
        "F [N]",
    )
    .with(Series::line(
        "F",
        BLACK,
        tt.clone(),
        tt.iter().map(|&t| fa.value(t)).collect(),
    ));
    let svg = svg::render(
        &format!(
            "Fig. 23: F = 10 sin(200t + rho) + 0.5 sin(300t + rho) on both wheels, {} values of rho",
            cs.len()
        ),
        &[force, spec, lyap, npts],
        2,
        620.0,
        380.0,
    );
    let mut out = ctx.save("fig23", &svg)?;
    let _ = writeln!(
        out,
        "{} values of rho in {wall:.1} s wall time (2 threads, Lyapunov with a second instance); \
         regimes: {counts:?}",
        cs.len()
    );
    // Fig. 24: paths at the paper's two phases and at one periodic and one chaotic phase of ours.
    let pick = |v: &[f64], target: f64| {
        v.iter()
            .copied()
            .min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
    };
    let mut picks = vec![
        (0.765, "paper periodic rho = 0.765"),
        (0.558, "paper chaotic rho = 0.558"),
    ];
    let ours_p = pick(&periodic, 0.765);
    let ours_c = pick(&chaotic, 0.558);
    let lp;
    let lc;
    if let Some(p) = ours_p {
        lp = format!("our periodic rho = {p:.3}");
        picks.push((p, &lp));
    }
    if let Some(c) = ours_c {
        lc = format!("our chaotic rho = {c:.3}");
        picks.push((c, &lc));
    }
    let c24: Vec<Scenario> = picks.iter().map(|(rho, _)| sc.case(*rho)).collect();
    let r24 = par_runs(ctx.fmu, &c24, true, 1.0)?;
    let colors = [BLACK, ORANGE, BLUE, RED];
    let mut p24 = Panel::new("paths of G (26.3 s at 2 m/s)", "X_G [m]", "Y_G [m]");
    let mut rr = Panel::new("heading", "t [s]", "Phi [deg]");
    for (k, ((rho, label), r)) in picks.iter().zip(&r24).enumerate() {
        let (regime, n) = regime_of(r);
        let lab = format!("{label}: {}", regime.label());
        p24 = p24.with(Series::line(
            &lab,
            colors[k],
            col(r, |w| w.rec.x_g),
            col(r, |w| w.rec.y_g),
        ));
        rr = rr.with(
            Series::line(
                &lab,
                colors[k],
                times(r),
                col(r, |w| w.x[ix::R_A] - w.x[ix::R_B]),
            )
            .width(0.8),
        );
        let _ = writeln!(
            out,
            "Fig. 24, rho = {rho:.3}: {} ({n} points, lambda = {:.2} 1/s), final heading {:.1} deg, \
             lateral offset {:.2} m{}",
            regime.label(),
            r.lyapunov.unwrap_or(f64::NAN),
            heading_change(r),
            r.rows.last().map_or(f64::NAN, |w| w.rec.y_g),
            failed_note(r)
        );
    }
    p24.equal = true;
    let svg = svg::render(
        "Fig. 24: paths for a periodic and a chaotic phase rho",
        &[p24, rr],
        2,
        620.0,
        420.0,
    );
    out.push_str(&ctx.save("fig24", &svg)?);
    Ok(out)
}

/// The regime of the last 20 Poincaré samples and, when it is periodic, the end of the
/// transient: the last sample farther than 1e-4 m (weighted) from all of the final samples.
fn transient(r: &Run) -> (Regime, usize, f64) {
    let pts = section_points(r);
    let tail = &pts[pts.len().saturating_sub(20)..];
    let (tail_regime, tail_n) = classify(tail, None);
    let mut transient_end = f64::NAN;
    if tail_regime.is_periodic() {
        transient_end = 0.0;
        for (k, p) in pts.iter().enumerate() {
            if !tail.iter().any(|q| crate::sim::distance(p, q) < 1e-4) {
                transient_end = r.sections[k].0;
            }
        }
    }
    (tail_regime, tail_n, transient_end)
}

/// Figs. 25, 26: asymmetric forcing; radii, phase portraits, path, radius manifold.
fn sync_fig(ctx: &Ctx, name: &str) -> Result<String, String> {
    let mut sc = ctx.load(name)?;
    if ctx.quick {
        sc.stop_time = 30.0;
        sc.window_end = 30.0;
    }
    let r = run_fmu(ctx.fmu, &sc, sc.lyapunov, 1.0)?;
    let tend = sc.stop_time;
    let last = tend - 5.0;
    // Every 4th row (8 ms) for the long views: 60 s do not fit 30 000 points per line.
    let thin = |f: &dyn Fn(&crate::sim::Row) -> f64| -> Vec<f64> {
        r.rows.iter().step_by(4).map(f).collect()
    };
    let radii = Panel::new("(a) wheel radii (every 8 ms)", "t [s]", "R [m]")
        .with(Series::line("R_A", BLUE, thin(&|w| w.t), thin(&|w| w.x[ix::R_A])).width(0.6))
        .with(Series::line("R_B", RED, thin(&|w| w.t), thin(&|w| w.x[ix::R_B])).width(0.6));
    let fin: Vec<&crate::sim::Row> = r.rows.iter().filter(|w| w.t >= last).collect();
    let phase = Panel::new(
        &format!("(b) phase portraits, {last:.0}-{tend:.0} s"),
        "R [m]",
        "R_dot [m/s]",
    )
    .with(
        Series::line(
            "wheel A",
            BLUE,
            fin.iter().map(|w| w.x[ix::R_A]).collect(),
            fin.iter().map(|w| w.x[ix::R_A_DOT]).collect(),
        )
        .width(0.7),
    )
    .with(
        Series::line(
            "wheel B",
            RED,
            fin.iter().map(|w| w.x[ix::R_B]).collect(),
            fin.iter().map(|w| w.x[ix::R_B_DOT]).collect(),
        )
        .width(0.7),
    );
    let mut path = path_panel("(c) path of G", &[("path", BLACK, &r)]);
    let fx: Vec<f64> = fin.iter().map(|w| w.rec.x_g).collect();
    let fy: Vec<f64> = fin.iter().map(|w| w.rec.y_g).collect();
    path = path.with(Series::dashed(&format!("{last:.0}-{tend:.0} s"), RED, fx, fy).width(2.5));
    // Transient: the last Poincaré sample farther than 1e-4 m (weighted) from every one of the
    // final 20 samples' distinct points.
    let (tail_regime, tail_n, transient_end) = transient(&r);
    let split = if transient_end.is_finite() {
        transient_end
    } else {
        last
    };
    let tr: Vec<&crate::sim::Row> = r.rows.iter().step_by(4).filter(|w| w.t < split).collect();
    let st: Vec<&crate::sim::Row> = r.rows.iter().filter(|w| w.t >= split).collect();
    let (lo, hi) = (0.075, 0.16);
    let manifold = Panel::new("(d) radius space", "R_A [m]", "R_B [m]")
        .with(
            Series::line(
                "transient",
                BLACK,
                tr.iter().map(|w| w.x[ix::R_A]).collect(),
                tr.iter().map(|w| w.x[ix::R_B]).collect(),
            )
            .width(0.3),
        )
        .with(
            Series::line(
                if transient_end.is_finite() {
                    "after the transient"
                } else {
                    "last 5 s (the transient did not end)"
                },
                RED,
                st.iter().map(|w| w.x[ix::R_A]).collect(),
                st.iter().map(|w| w.x[ix::R_B]).collect(),
            )
            .width(1.2),
        )
        .with(Series::dashed(
            "R_A = R_B",
            GREY,
            vec![lo, hi],
            vec![lo, hi],
        ));
    // Lyapunov exponent over the last 10 s and over the first 10 s.
    let lam = |a: f64, b: f64| {
        let v: Vec<f64> = r
            .lyap_log
            .iter()
            .filter(|p| p.0 > a && p.0 <= b)
            .map(|p| p.1)
            .collect();
        v.iter().sum::<f64>() / (v.len() as f64 * sc.section_period)
    };
    let l_first = lam(0.0, 10.0);
    let l_last = lam(tend - 10.0, tend);
    let max_diff_end = fin
        .iter()
        .map(|w| (w.x[ix::R_A] - w.x[ix::R_B]).abs())
        .fold(0.0, f64::max);
    let sync_t = synchronisation_time(&times(&r), &col(&r, |w| w.x[ix::R_A] - w.x[ix::R_B]), 0.005);
    // The same run sampled at the period of the 200 rad/s component, 2 pi / 200 s, over the
    // last 10 s: a period-1 orbit of the 2 pi / 100 map shows as period-2 there.
    let half: Vec<[f64; NX]> = r
        .half_sections
        .iter()
        .filter(|s| s.0 > tend - 10.0)
        .map(|s| s.1)
        .collect();
    let (half_regime, half_n) = classify(&half, None);
    // Realisations: 120 s runs from slightly different starts and at a tenfold tighter
    // tolerance; the transient length is a random variable of the fractal basin boundary.
    let mut reals = vec![];
    let mut labels = vec![];
    for (asym, tol) in [
        (0.0, 1.0),
        (1e-6, 1.0),
        (-1e-6, 1.0),
        (1e-5, 1.0),
        (0.0, 0.1),
        (1e-6, 0.1),
    ] {
        let mut c = sc.clone();
        c.stop_time = if ctx.quick { 40.0 } else { 120.0 };
        c.window_end = c.stop_time;
        c.output_interval = 0.5;
        c.lyapunov = false;
        c.asymmetry = asym;
        reals.push(c);
        labels.push(format!("R_A + {asym:e} m, tol x {tol}"));
    }
    let tols: Vec<f64> = vec![1.0, 1.0, 1.0, 1.0, 0.1, 0.1];
    let rr: Vec<Result<Run, String>> = std::thread::scope(|sc2| {
        let hs: Vec<_> = reals
            .iter()
            .zip(&tols)
            .map(|(c, &tol)| sc2.spawn(move || run_fmu(ctx.fmu, c, false, tol)))
            .collect();
        hs.into_iter().map(|h| h.join().expect("thread")).collect()
    });
    let mut real_text = format!("realisations ({} s each):\n", reals[0].stop_time);
    let mut real_panel = Panel::new(
        "(e) |R_A - R_B| of six realisations (every 0.5 s)",
        "t [s]",
        "|R_A - R_B| [m]",
    );
    let real_colors = [BLACK, BLUE, GREEN, ORANGE, PURPLE, RED];
    for (k, (l, r)) in labels.iter().zip(rr).enumerate() {
        let r = r?;
        let (g, n, te) = transient(&r);
        real_panel = real_panel.with(
            Series::line(
                &format!("{l}: {}", g.label()),
                real_colors[k],
                times(&r),
                col(&r, |w| (w.x[ix::R_A] - w.x[ix::R_B]).abs()),
            )
            .width(0.8),
        );
        let _ = writeln!(
            real_text,
            "  {l}: final {} ({n} distinct of the last 20 samples), transient ends at {te:.2} s{}",
            g.label(),
            failed_note(&r)
        );
    }
    let f = sc.forcing.ok_or("the scenario has no [forcing]")?;
    let svg = svg::render(
        &format!(
            "Fig. {}: F_A with delta2 = {} N, F_B with delta2 = {} N, T = 288 K",
            &name[3..],
            f.delta2_a,
            f.delta2_b
        ),
        &[radii, phase, path, manifold, real_panel],
        2,
        580.0,
        400.0,
    );
    let mut out = ctx.save(name, &svg)?;
    let _ = writeln!(
        out,
        "last 20 Poincare samples: {} ({tail_n} distinct); transient ends at {transient_end:.2} s \
         (last sample off the final cycle); |R_A - R_B| < 5 mm from {sync_t:.2} s; max |R_A - R_B| \
         over the last 5 s {max_diff_end:.5} m; lambda over 0-10 s {l_first:.2} 1/s, over the last \
         10 s {l_last:.2} 1/s; whole run {:.2} 1/s; final heading {:.1} deg{}; sampled every \
         2 pi/200 s over the last 10 s: {} ({half_n} distinct points)",
        tail_regime.label(),
        r.lyapunov.unwrap_or(f64::NAN),
        heading_change(&r),
        failed_note(&r),
        half_regime.label()
    );
    out.push_str(&real_text);
    Ok(out)
}

/// The regime table of the calibration setting through the FMU, at the scenario tolerance and
/// ten times tighter (the classification must not change for the chaotic cases).
fn regimes(ctx: &Ctx) -> Result<String, String> {
    let base = ctx.load("calibration")?;
    let mut rows = vec![];
    let mut cases = vec![];
    for (label, m_g, da, db) in crate::calibrate::CASES {
        let mut c = base.clone();
        c.set_parameter("m_G", m_g);
        if let Some(f) = c.forcing.as_mut() {
            f.delta2_a = da;
            f.delta2_b = db;
        }
        c.asymmetry = crate::calibrate::ASYMMETRIES[0];
        rows.push(label);
        cases.push(c);
    }
    if ctx.quick {
        cases.truncate(4);
        rows.truncate(4);
    }
    let t0 = std::time::Instant::now();
    let a = par_runs(ctx.fmu, &cases, true, 1.0)?;
    let b = par_runs(ctx.fmu, &cases, true, 0.1)?;
    let wall = t0.elapsed().as_secs_f64();
    let xi = base.parameter("xi").unwrap_or(f64::NAN);
    let mut out = format!(
        "FMU, Dormand-Prince, xi = {xi} N.s/m, 30 s, sections over 20-30 s, R_A start + 1e-6 m \
         ({wall:.1} s); last column: distinct points when sampled every 2 pi/200 s (rtol 1e-8):\n\n\
         | case | rtol 1e-8 | rtol 1e-9 | same class | 2 pi/200 points |\n|---|---|---|---|---|\n"
    );
    for ((label, ra), rb) in rows.iter().zip(&a).zip(&b) {
        let (ga, na) = regime_of(ra);
        let (gb, nb) = regime_of(rb);
        let same = std::mem::discriminant(&ga) == std::mem::discriminant(&gb);
        let _ = writeln!(
            out,
            "| {label} | {} ({na} pts, λ = {:.2}){} | {} ({nb} pts, λ = {:.2}){} | {} | {} |",
            ga.label(),
            ra.lyapunov.unwrap_or(f64::NAN),
            failed_note(ra),
            gb.label(),
            rb.lyapunov.unwrap_or(f64::NAN),
            failed_note(rb),
            if same { "yes" } else { "no" },
            crate::diag::distinct_points(
                &ra.half_sections.iter().map(|s| s.1).collect::<Vec<_>>(),
                10_000
            )
        );
    }
    // The exponent must not depend on the separation d0 (linear regime): the chaotic
    // delta2 = 1.5 case and the periodic m_G = 0.2, delta2 = 0.5 case at three d0.
    let mut dcases = vec![];
    for k in [3usize, 7] {
        let (_, m_g, da, db) = crate::calibrate::CASES[k];
        for d0 in [1e-6, 1e-7, 1e-8] {
            let mut c = base.clone();
            c.set_parameter("m_G", m_g);
            if let Some(f) = c.forcing.as_mut() {
                f.delta2_a = da;
                f.delta2_b = db;
            }
            c.asymmetry = crate::calibrate::ASYMMETRIES[0];
            c.lyapunov_d0 = d0;
            dcases.push(c);
        }
    }
    let dr = par_runs(ctx.fmu, &dcases, true, 1.0)?;
    let _ = writeln!(
        out,
        "\nLyapunov exponent [1/s] against the separation d0 = 1e-6, 1e-7, 1e-8 m:\n"
    );
    for (k, chunk) in dr.chunks(3).enumerate() {
        let label = crate::calibrate::CASES[[3usize, 7][k]].0;
        let v: Vec<String> = chunk
            .iter()
            .map(|r| format!("{:.2}", r.lyapunov.unwrap_or(f64::NAN)))
            .collect();
        let _ = writeln!(out, "* {label}: {}", v.join(", "));
    }
    std::fs::create_dir_all(&ctx.out).map_err(|e| e.to_string())?;
    std::fs::write(
        ctx.out.join(if ctx.quick {
            "regimes-quick.md"
        } else {
            "regimes.md"
        }),
        &out,
    )
    .map_err(|e| e.to_string())?;
    Ok(out)
}
