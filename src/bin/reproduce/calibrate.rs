//! The calibration scan of the radial damping xi: the regime of the continuously forced robot
//! (speed mode 2 m/s, T = 288 K, scenarios/calibration.toml) for a grid of xi and the forcing
//! cases of Sec. 5, through the FMU and the crate's master (DOPRI5 at the scenario's
//! tolerances), two threads.
use std::fmt::Write as _;

use crate::diag::classify;
use crate::sim::{run_fmu, NX};
use origami_robot::master::{Fmu, Scenario};

/// One case of the scan: label, m_G, delta2 on A and on B.
pub const CASES: [(&str, f64, f64, f64); 10] = [
    ("d2=0", 0.1, 0.0, 0.0),
    ("d2=0.5", 0.1, 0.5, 0.5),
    ("d2=1", 0.1, 1.0, 1.0),
    ("d2=1.5", 0.1, 1.5, 1.5),
    ("A0.5/B1.5", 0.1, 0.5, 1.5),
    ("A1/B1.5", 0.1, 1.0, 1.5),
    ("mG0.2 d2=0", 0.2, 0.0, 0.0),
    ("mG0.2 d2=0.5", 0.2, 0.5, 0.5),
    ("mG0.2 d2=1", 0.2, 1.0, 1.0),
    ("mG0.2 d2=1.5", 0.2, 1.5, 1.5),
];

#[derive(Debug, Clone)]
pub struct Cell {
    pub xi: f64,
    pub case: usize,
    /// One regime per realisation (P<n> period-n, C chaotic, Q quasi-periodic, F failed).
    pub label: String,
    /// Realisations whose regime is the paper's.
    pub matches: usize,
}

/// Imperfections (added to R_A's start) of the realisations of one scan cell: the regimes
/// are multistable, so each cell is run from three nearby starts.
pub const ASYMMETRIES: [f64; 5] = [1e-6, -1e-6, 3e-6, -3e-6, 1e-5];

/// The paper's regime for each case of [`CASES`]: chaotic (true) or periodic (false) in the
/// steady state (Figs. 17-18, 21-22: delta2 = 0.5 period-2, 0, 1, 1.5 chaotic at m_G = 0.1, all
/// periodic at m_G = 0.2; Fig. 25: periodic after transient chaos; Fig. 26: chaotic).
pub const PAPER_CHAOTIC: [bool; 10] = [
    true, false, true, true, false, true, false, false, false, false,
];

fn short(label: &str) -> String {
    match label {
        "chaotic" => "C".into(),
        "quasi-periodic" => "Q".into(),
        "failed" => "F".into(),
        l => l.replace("period-", "P"),
    }
}

/// One cell of the scan.
pub fn scan_cell(fmu: &Fmu, base: &Scenario, xi: f64, case: usize) -> Cell {
    let (_, m_g, da, db) = CASES[case];
    let mut labels = vec![];
    let mut matches = 0;
    for asym in ASYMMETRIES {
        let mut sc = base.clone();
        sc.set_parameter("xi", xi);
        sc.set_parameter("m_G", m_g);
        if let Some(f) = sc.forcing.as_mut() {
            f.delta2_a = da;
            f.delta2_b = db;
        }
        sc.asymmetry = asym;
        let r = run_fmu(fmu, &sc, true, 1.0).unwrap_or_else(|e| crate::sim::Run {
            failed: Some((0.0, e)),
            ..Default::default()
        });
        let pts: Vec<[f64; NX]> = r.sections.iter().map(|s| s.1).collect();
        let (regime, _) = classify(&pts, r.lyapunov);
        let chaotic = regime == crate::diag::Regime::Chaotic;
        let periodic = regime.is_periodic();
        if r.failed.is_none()
            && ((PAPER_CHAOTIC[case] && chaotic) || (!PAPER_CHAOTIC[case] && periodic))
        {
            matches += 1;
        }
        labels.push(if r.failed.is_some() {
            "F".to_string()
        } else {
            short(&regime.label())
        });
    }
    Cell {
        xi,
        case,
        label: labels.join(" "),
        matches,
    }
}

/// The whole scan on two threads; returns the cells and a Markdown table.
pub fn scan(fmu: &Fmu, base: &Scenario, xis: &[f64]) -> (Vec<Cell>, String) {
    let jobs: Vec<(f64, usize)> = xis
        .iter()
        .flat_map(|&xi| (0..CASES.len()).map(move |c| (xi, c)))
        .collect();
    let mut cells: Vec<Cell> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..2)
            .map(|k| {
                let jobs = &jobs;
                s.spawn(move || {
                    jobs.iter()
                        .skip(k)
                        .step_by(2)
                        .map(|&(xi, c)| scan_cell(fmu, base, xi, c))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("scan thread"))
            .collect()
    });
    cells.sort_by(|a, b| a.xi.total_cmp(&b.xi).then(a.case.cmp(&b.case)));
    let mut t = format!(
        "{} s, sections over {}-{} s, realisations with R_A start + {:?} m; P<n> period-n, \
         C chaotic, Q quasi-periodic, F failed\n\n| case (paper) |",
        base.stop_time, base.transient, base.window_end, ASYMMETRIES
    );
    for xi in xis {
        let _ = write!(t, " xi = {xi} |");
    }
    t.push_str("\n|---|");
    for _ in xis {
        t.push_str("---|");
    }
    t.push('\n');
    for (c, case) in CASES.iter().enumerate() {
        let _ = write!(
            t,
            "| {} ({}) |",
            case.0,
            if PAPER_CHAOTIC[c] { "C" } else { "P" }
        );
        for xi in xis {
            let cell = cells
                .iter()
                .find(|x| x.case == c && x.xi == *xi)
                .expect("cell");
            let _ = write!(t, " {} |", cell.label);
        }
        t.push('\n');
    }
    t.push_str("| **match with the paper** |");
    for xi in xis {
        let m: usize = cells
            .iter()
            .filter(|c| c.xi == *xi)
            .map(|c| c.matches)
            .sum();
        let _ = write!(t, " **{m}/{}** |", CASES.len() * ASYMMETRIES.len());
    }
    t.push('\n');
    (cells, t)
}

/// Debug probe: one case with a small initial asymmetry; R_A, R_B min/max per second.
pub fn probe(fmu: &Fmu, base: &Scenario, xi: f64, m_g: f64, da: f64, db: f64, asym: f64) {
    let mut sc = base.clone();
    sc.set_parameter("xi", xi);
    sc.set_parameter("m_G", m_g);
    if let Some(f) = sc.forcing.as_mut() {
        f.delta2_a = da;
        f.delta2_b = db;
    }
    sc.output_interval = 0.01;
    sc.asymmetry = asym;
    let r = match run_fmu(fmu, &sc, true, 1.0) {
        Ok(r) => r,
        Err(e) => return println!("failed: {e}"),
    };
    for (t, x) in r.sections.iter().step_by(20) {
        println!(
            "sec t={t:.3} RA={:.7} RB={:.7} RAd={:.5} RBd={:.5} v={:.6} Phd={:.6}",
            x[3], x[4], x[7], x[8], x[5], x[6]
        );
    }
    let pts: Vec<[f64; NX]> = r.sections.iter().map(|s| s.1).collect();
    println!(
        "classify {:?} lyap {:?}",
        classify(&pts, r.lyapunov),
        r.lyapunov
    );
    for s in 0..(sc.stop_time as usize) {
        let w: Vec<_> = r
            .rows
            .iter()
            .filter(|w| w.t >= s as f64 && w.t < s as f64 + 1.0)
            .collect();
        let mm = |i: usize| {
            w.iter().fold((f64::INFINITY, -f64::INFINITY), |m, w| {
                (m.0.min(w.x[i]), m.1.max(w.x[i]))
            })
        };
        let (a0, a1) = mm(3);
        let (b0, b1) = mm(4);
        println!(
            "t={s:2} R_A [{a0:.4},{a1:.4}] R_B [{b0:.4},{b1:.4}] Phi {:.3}",
            w[0].x[2]
        );
    }
    println!("failed: {:?}", r.failed);
}
