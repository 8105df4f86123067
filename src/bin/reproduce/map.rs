//! The map of the parameters the paper leaves out (issue: "the unknown parameters, mapped"):
//! a grid over the radial damping xi, the half axle length d, a scale of the chassis and
//! end-plate inertias and the bias spring's free length L2_0 (with L1_0 solved so that the
//! cold open radius stays the paper's 0.14184 m), and for each point the paper's three
//! qualitative claims, judged by rules stated in docs/REPRODUCTION.md §3b:
//!
//! 1. Figs. 17-18: delta2 = 0.5 periodic, delta2 = 1.5 chaotic (continuous forcing, m_G = 0.1 kg);
//! 2. Fig. 23: windows of periodicity in the phase spectrum, rho = 0 periodic;
//! 3. Fig. 25: synchronisation (|R_A - R_B| < 1 mm for good) after about 22 s.
//!
//! Every run goes through the FMU and the crate's master (DOPRI5 at the scenarios'
//! tolerances), with `lift_off = ignore` (the contact audit is §4b). Parallel over the
//! points with rayon, with a progress bar.
use std::fmt::Write as _;

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::diag::{classify, synchronisation_time, Regime};
use crate::sim::{ix, run_fmu, Run, NX};
use origami_robot::master::{Fmu, Scenario};
use origami_robot::model::{Robot, RobotParams};
use origami_robot::plot::{self as svg, Panel, Series, BLUE, GREEN, GREY, ORANGE, RED};

/// The cold (288 K) open radius every point keeps [m] (docs/MODEL.md §9).
const R_COLD: f64 = 0.141_844;

/// One point of the grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    pub xi: f64,
    pub d: f64,
    /// Scale of the chassis and end-plate moments of inertia (their lengths by its root).
    pub inertia: f64,
    pub l2_0: f64,
    /// Solved: the SMA free length that keeps the cold radius at [`R_COLD`].
    pub l1_0: f64,
}

/// What one point gives.
#[derive(Debug, Clone)]
pub struct Outcome {
    pub point: Point,
    /// Claim 1: regimes of the delta2 = 0.5 and 1.5 realisations, and their mean exponents.
    pub low: Vec<Regime>,
    pub high: Vec<Regime>,
    pub lambda_low: f64,
    pub lambda_high: f64,
    /// Claim 2: the regime of each phase (P periodic, C not).
    pub phases: Vec<bool>,
    /// Claim 3: synchronisation times of the Fig. 25 realisations [s] (NaN: never).
    pub sync: Vec<f64>,
    pub claims: [bool; 3],
    pub failures: usize,
}

/// Realisations per forcing case (imperfections of R_A's start) and phases of claim 2.
const STARTS: [f64; 3] = [1e-6, -1e-6, 3e-6];
const PHASES: usize = 16;
/// Claim 3: the paper's time and the window that counts as "about" it [s].
const SYNC_WINDOW: (f64, f64) = (11.0, 33.0);
const SYNC_TOL: f64 = 1e-3;

/// The grid (stated ranges: docs/REPRODUCTION.md §3b).
pub fn grid(quick: bool) -> Vec<(f64, f64, f64, f64)> {
    let xis: &[f64] = if quick {
        &[0.8, 1.3]
    } else {
        &[0.6, 0.8, 1.0, 1.3, 1.8]
    };
    let ds: &[f64] = if quick { &[0.25] } else { &[0.23, 0.25, 0.30] };
    let inertias: &[f64] = if quick { &[1.0] } else { &[0.5, 1.0, 2.0] };
    let l2s: &[f64] = if quick {
        &[0.10]
    } else {
        &[0.095, 0.10, 0.105]
    };
    let mut out = vec![];
    for &xi in xis {
        for &d in ds {
            for &s in inertias {
                for &l2 in l2s {
                    out.push((xi, d, s, l2));
                }
            }
        }
    }
    out
}

/// The model's parameters of a point (before L1_0 is solved).
fn physics(xi: f64, d: f64, s: f64, l2_0: f64, l1_0: f64) -> RobotParams {
    let mut p = RobotParams {
        xi,
        ..RobotParams::default()
    };
    p.chassis.d = d;
    let k = s.sqrt();
    p.chassis.lx *= k;
    p.chassis.ly *= k;
    p.chassis.lz *= k;
    p.wheel.r_plate *= k;
    p.bias.l2_0 = l2_0;
    p.sma.l1_0 = l1_0;
    p
}

/// L1_0 such that the stable cold equilibrium is [`R_COLD`] (bisection; the radius grows
/// with L1_0: a longer stress-free SMA spring pulls less).
fn solve_l1_0(xi: f64, d: f64, s: f64, l2_0: f64) -> Result<f64, String> {
    let radius = |l1: f64| {
        Robot::new(physics(xi, d, s, l2_0, l1))
            .ok()
            .and_then(|r| r.open_equilibrium(288.0))
    };
    let (mut lo, mut hi) = (0.06, 0.11);
    let (r_lo, r_hi) = (radius(lo), radius(hi));
    match (r_lo, r_hi) {
        (Some(a), Some(b)) if a < R_COLD && b > R_COLD => {}
        _ => {
            return Err(format!(
                "no L1_0 in [{lo}, {hi}] m gives the cold radius (radii {r_lo:?}, {r_hi:?})"
            ))
        }
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        match radius(mid) {
            Some(r) if r < R_COLD => lo = mid,
            Some(_) => hi = mid,
            None => return Err(format!("no open equilibrium at L1_0 = {mid}")),
        }
    }
    Ok(0.5 * (lo + hi))
}

/// The scenario of a point: the base with the point's parameters by their FMU names.
fn with_point(base: &Scenario, p: &Point) -> Scenario {
    let mut sc = base.clone();
    let q = physics(p.xi, p.d, p.inertia, p.l2_0, p.l1_0);
    for (name, v) in [
        ("xi", q.xi),
        ("d", q.chassis.d),
        ("chassis_lx", q.chassis.lx),
        ("chassis_ly", q.chassis.ly),
        ("chassis_lz", q.chassis.lz),
        ("r_plate", q.wheel.r_plate),
        ("L2_0", q.bias.l2_0),
        ("L1_0", q.sma.l1_0),
        ("lift_off", 1.0),
    ] {
        sc.set_parameter(name, v);
    }
    sc
}

fn regime(r: &Run) -> Regime {
    let pts: Vec<[f64; NX]> = r.sections.iter().map(|s| s.1).collect();
    classify(&pts, r.lyapunov).0
}

/// The three claims at one point. `bases`: calibration, fig23 and fig25 scenarios.
pub fn evaluate(fmu: &Fmu, bases: &[Scenario; 3], point: Point) -> Outcome {
    let mut failures = 0;
    let mut run = |sc: &Scenario, lyapunov: bool| -> Option<Run> {
        match run_fmu(fmu, sc, lyapunov, 1.0) {
            Ok(r) if r.failed.is_none() => Some(r),
            _ => {
                failures += 1;
                None
            }
        }
    };
    // Claim 1.
    let mut cases = [(0.5, vec![], 0.0), (1.5, vec![], 0.0)];
    for (d2, regimes, lambda) in cases.iter_mut() {
        let mut n = 0.0_f64;
        for a in STARTS {
            let mut sc = with_point(&bases[0], &point);
            sc.set_parameter("m_G", 0.1);
            if let Some(f) = sc.forcing.as_mut() {
                f.delta2_a = *d2;
                f.delta2_b = *d2;
            }
            sc.asymmetry = a;
            if let Some(r) = run(&sc, true) {
                regimes.push(regime(&r));
                if let Some(l) = r.lyapunov {
                    *lambda += l;
                    n += 1.0;
                }
            }
        }
        *lambda /= n.max(1.0);
    }
    let [(_, low, lambda_low), (_, high, lambda_high)] = cases;
    let claim1 = low.iter().filter(|r| r.is_periodic()).count() >= 2
        && high.iter().filter(|r| **r == Regime::Chaotic).count() >= 2;
    // Claim 2 (no twin: the sections decide periodic or not).
    let mut phases = vec![];
    for k in 0..PHASES {
        let mut sc = with_point(&bases[1], &point);
        if let Some(f) = sc.forcing.as_mut() {
            f.rho = 2.0 * std::f64::consts::PI * k as f64 / PHASES as f64;
        }
        phases.push(run(&sc, false).is_some_and(|r| regime(&r).is_periodic()));
    }
    let claim2 = windows(&phases);
    // Claim 3.
    let mut sync = vec![];
    for a in [0.0, STARTS[0], STARTS[1]] {
        let mut sc = with_point(&bases[2], &point);
        // Long enough to see a synchronisation near 22 s end; coarse rows suffice.
        sc.stop_time = 45.0;
        sc.output_interval = 0.01;
        sc.asymmetry = a;
        if let Some(r) = run(&sc, false) {
            let t: Vec<f64> = r.rows.iter().map(|w| w.t).collect();
            let diff: Vec<f64> = r.rows.iter().map(|w| w.x[ix::R_A] - w.x[ix::R_B]).collect();
            sync.push(synchronisation_time(&t, &diff, SYNC_TOL));
        }
    }
    let claim3 = sync
        .iter()
        .filter(|t| **t >= SYNC_WINDOW.0 && **t <= SYNC_WINDOW.1)
        .count()
        >= 2;
    Outcome {
        point,
        low,
        high,
        lambda_low,
        lambda_high,
        phases,
        sync,
        claims: [claim1, claim2, claim3],
        failures,
    }
}

/// Claim 2's rule: rho = 0 periodic, some phases chaotic, and the periodic phases in at most
/// two windows (runs around the circle), one of at least two phases.
pub fn windows(periodic: &[bool]) -> bool {
    let n = periodic.len();
    if n == 0 || !periodic[0] || periodic.iter().all(|p| *p) {
        return false;
    }
    // Runs of periodic phases on the circle: count the starts (a periodic phase after a
    // non-periodic one) and the longest run.
    let starts = (0..n)
        .filter(|&k| periodic[k] && !periodic[(k + n - 1) % n])
        .count();
    let mut longest = 0;
    for k in 0..n {
        let len = (0..n).take_while(|j| periodic[(k + j) % n]).count();
        longest = longest.max(len);
    }
    starts <= 2 && longest >= 2
}

/// Run the map; returns the Markdown report and the SVG.
pub fn run(fmu: &Fmu, bases: &[Scenario; 3], quick: bool) -> Result<(String, String), String> {
    let mut points = vec![];
    let mut invalid = vec![];
    for (xi, d, s, l2) in grid(quick) {
        match solve_l1_0(xi, d, s, l2) {
            Ok(l1_0) => points.push(Point {
                xi,
                d,
                inertia: s,
                l2_0: l2,
                l1_0,
            }),
            Err(e) => invalid.push(format!("xi {xi}, d {d}, inertia x{s}, L2_0 {l2}: {e}")),
        }
    }
    let bar = ProgressBar::new(points.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("map {bar:40} {pos}/{len} points, {elapsed} (eta {eta})")
            .map_err(|e| e.to_string())?,
    );
    let outcomes: Vec<Outcome> = points
        .par_iter()
        .map(|p| {
            let o = evaluate(fmu, bases, *p);
            bar.inc(1);
            o
        })
        .collect();
    bar.finish();
    Ok((report(&outcomes, &invalid), figure(&outcomes)))
}

fn labels(r: &[Regime]) -> String {
    r.iter()
        .map(|x| match x {
            Regime::Period(n) => format!("P{n}"),
            Regime::Chaotic => "C".into(),
            Regime::QuasiPeriodic => "Q".into(),
            Regime::Aperiodic => "A".into(),
            Regime::Unknown => "?".into(),
        })
        .collect::<Vec<_>>()
        .join(" ")
}

fn report(outcomes: &[Outcome], invalid: &[String]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| ξ | d | inertia | L2_0 | L1_0 | δ2 = 0.5 | δ2 = 1.5 | λ(0.5), λ(1.5) 1/s | phases (P/·) | \
         sync [s] | claims | failed runs |\n|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for o in outcomes {
        let p = o.point;
        let phases: String = o
            .phases
            .iter()
            .map(|&b| if b { 'P' } else { '·' })
            .collect();
        let sync = o
            .sync
            .iter()
            .map(|t| {
                if t.is_nan() {
                    "–".into()
                } else {
                    format!("{t:.1}")
                }
            })
            .collect::<Vec<_>>()
            .join(" ");
        let claims: String = o
            .claims
            .iter()
            .map(|&c| if c { '✓' } else { '✗' })
            .collect();
        let _ = writeln!(
            s,
            "| {} | {} | ×{} | {} | {:.6} | {} | {} | {:.1}, {:.1} | `{phases}` | {sync} | {claims} | {} |",
            p.xi,
            p.d,
            p.inertia,
            p.l2_0,
            p.l1_0,
            labels(&o.low),
            labels(&o.high),
            o.lambda_low,
            o.lambda_high,
            o.failures
        );
    }
    let count = |k: usize| outcomes.iter().filter(|o| o.claims[k]).count();
    let _ = writeln!(
        s,
        "\n{} points; claim 1 (δ2 = 0.5 periodic, 1.5 chaotic) holds at {}, claim 2 (phase \
         windows) at {}, claim 3 (synchronisation near 22 s) at {}; all three at {}.",
        outcomes.len(),
        count(0),
        count(1),
        count(2),
        outcomes
            .iter()
            .filter(|o| o.claims.iter().all(|c| *c))
            .count()
    );
    if let Some(best) = outcomes.iter().max_by(|a, b| {
        let score = |o: &Outcome| o.claims.iter().filter(|c| **c).count();
        score(a)
            .cmp(&score(b))
            .then(b.lambda_low.total_cmp(&a.lambda_low))
    }) {
        let p = best.point;
        let _ = writeln!(
            s,
            "Best point (most claims, then the smallest exponent at δ2 = 0.5): ξ = {}, d = {}, \
             inertia ×{}, L2_0 = {}, L1_0 = {:.6}: claims {:?}.",
            p.xi, p.d, p.inertia, p.l2_0, p.l1_0, best.claims
        );
    }
    for e in invalid {
        let _ = writeln!(s, "\nLeft out (no valid parameter set): {e}");
    }
    s
}

/// The map: claims held against ξ for every (d, inertia, L2_0), and the exponents.
fn figure(outcomes: &[Outcome]) -> String {
    let mut claims = Panel::new(
        "claims of the paper held (of 3) per point",
        "xi [N.s/m]",
        "claims held (jittered by d, inertia, L2_0)",
    );
    let mut lam = Panel::new(
        "largest Lyapunov exponent (twin), mean of 3 starts",
        "xi [N.s/m]",
        "lambda [1/s]",
    );
    let colours = [BLUE, GREEN, ORANGE];
    for (k, &s) in [0.5, 1.0, 2.0].iter().enumerate() {
        let sel: Vec<&Outcome> = outcomes.iter().filter(|o| o.point.inertia == s).collect();
        if sel.is_empty() {
            continue;
        }
        let jitter = |o: &Outcome| {
            let dk = [0.23, 0.25, 0.30]
                .iter()
                .position(|d| *d == o.point.d)
                .unwrap_or(1);
            let lk = [0.095, 0.10, 0.105]
                .iter()
                .position(|l| *l == o.point.l2_0)
                .unwrap_or(1);
            (dk * 3 + lk) as f64 * 0.03 - 0.12
        };
        claims = claims.with(Series::points(
            &format!("inertia x{s}"),
            colours[k],
            sel.iter().map(|o| o.point.xi).collect(),
            sel.iter()
                .map(|o| o.claims.iter().filter(|c| **c).count() as f64 + jitter(o))
                .collect(),
        ));
        lam = lam
            .with(Series::points(
                &format!("delta2 = 0.5, inertia x{s}"),
                colours[k],
                sel.iter().map(|o| o.point.xi).collect(),
                sel.iter().map(|o| o.lambda_low).collect(),
            ))
            .with(Series::points(
                &format!("delta2 = 1.5, inertia x{s}"),
                if k == 0 { RED } else { GREY },
                sel.iter().map(|o| o.point.xi + 0.02).collect(),
                sel.iter().map(|o| o.lambda_high).collect(),
            ));
    }
    svg::render(
        "The parameters the paper leaves out, mapped against its three claims",
        &[claims, lam],
        2,
        1200.0,
        480.0,
    )
}

#[cfg(test)]
mod tests {
    use super::windows;

    #[test]
    fn windows_need_a_periodic_start_and_at_most_two_runs() {
        let p = |s: &str| s.chars().map(|c| c == 'P').collect::<Vec<bool>>();
        assert!(windows(&p("PP....PP....")));
        assert!(windows(&p("PPP.........")));
        assert!(!windows(&p(".PP.........")));
        assert!(!windows(&p("P.P.P.P.....")));
        assert!(!windows(&p("PPPPPPPPPPPP")));
        assert!(!windows(&p("P...........")));
    }
}
