//! The reproduction's scenario files and regimes, through the packaged FMU and the crate's
//! master (the same code as `scripts/reproduce` (the `reproduce` binary)).
//!
//! * every file in `scenarios/` loads, and a 0.5 s prefix of its first case runs through the FMU;
//! * with the calibrated parameters (scenarios/calibration.toml: speed mode 2 m/s, 288 K, soil
//!   force on both wheels all the time, R_A start + 1e-6 m, Poincaré sections over 20-30 s),
//!   the regimes found in docs/REPRODUCTION.md hold in at least 3 of 5 nearby starts:
//!   m_G = 0.1 kg with delta2 = 1.5 N is chaotic, m_G = 0.1 kg with delta2 = 0.5 N is chaotic
//!   too (the paper says period-2: a documented mismatch), and m_G = 0.2 kg with delta2 = 0.5 N
//!   is periodic (in at least 4 of 5).
#![allow(dead_code)]

#[path = "../src/bin/reproduce/calibrate.rs"]
mod calibrate;
#[path = "../src/bin/reproduce/contact.rs"]
mod contact;
#[path = "../src/bin/reproduce/diag.rs"]
mod diag;
#[path = "../src/bin/reproduce/figures.rs"]
mod figures;
#[path = "../src/bin/reproduce/sim.rs"]
mod sim;

use std::path::PathBuf;
use std::sync::OnceLock;

use diag::{classify, Regime};
use origami_robot::master::{Fmu, Scenario};
use sim::{ix, run_fmu, Run, NX};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Pack the FMU once (into its own folder, so that other tests writing target/fmu do not race
/// with us) and load it.
fn fmu() -> &'static Fmu {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    FMU.get_or_init(|| {
        let dir = origami_robot::packaging::default_fmu_dir()
            .expect("target dir")
            .with_file_name("fmu-repro-test");
        let path = origami_robot::packaging::build_fmu::<origami_robot::robot_fmu::RobotFmu>(&dir)
            .unwrap_or_else(|e| {
                panic!(
                    "cannot build the FMU for the reproduction tests: {e}\n\
                 (run `cargo run --release --bin build-fmu` first; docs/FMI.md)"
                )
            });
        Fmu::load(&path).unwrap_or_else(|e| panic!("cannot load {}: {e}", path.display()))
    })
}

fn run_case(sc: &Scenario, lyapunov: bool) -> Run {
    run_fmu(fmu(), sc, lyapunov, 1.0).expect("a robot FMU")
}

fn scenario_files() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("scenarios"))
        .expect("scenarios/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_scenario_loads_and_a_prefix_runs_through_the_fmu() {
    let files = scenario_files();
    assert!(
        files.len() >= 12,
        "expected the reproduction scenarios, got {files:?}"
    );
    for path in &files {
        let sc = Scenario::load(path).unwrap_or_else(|e| panic!("{e}"));
        let cases = sc.cases();
        assert!(!cases.is_empty());
        let mut first = cases[0].1.clone();
        first.stop_time = 0.5;
        first.window_end = 0.5;
        first.transient = first.transient.min(0.25);
        first.output_interval = first.output_interval.min(0.05);
        let r = run_case(&first, false);
        assert!(r.failed.is_none(), "{}: {:?}", path.display(), r.failed);
        let last = r.rows.last().expect("rows");
        assert!(
            (last.t - 0.5).abs() < 1e-9,
            "{}: ends at {}",
            path.display(),
            last.t
        );
        assert!(last.x.iter().all(|v| v.is_finite()));
        // The speed servo holds 2 m/s where the scenario asks for it.
        if sc.parameter("drive_mode") == Some(2.0) && sc.input("v_ref", 0.0) == 2.0 {
            assert!((last.x[ix::V] - 2.0).abs() < 0.05, "{}", path.display());
        }
    }
}

#[test]
fn parser_rejects_bad_files() {
    let head = "name = \"t\"\nstop_time = 1\noutput_interval = 0.1\n";
    for bad in [
        "[forcing]\nwhere = \"patches\"\n",
        "[forcing]\nwhere = \"patches\"\n[terrain]\npatches = [[1, 0, 0, 1]]\n",
        "[sweep]\nkey = \"rho\"\n",
        "[analysis]\ntransient = 2\n",
    ] {
        assert!(Scenario::parse(&format!("{head}{bad}")).is_err(), "{bad}");
    }
    let sc = Scenario::parse(
        "name = \"p\"\nstop_time = 10\noutput_interval = 0.1\n[profile]\ntime = [0, 2, 3, 6, 10]\nT_A = [288, 288, 360, 360, 288]\n\
         [sweep]\nkey = \"plateau\"\nplateau_index = 2\nvalues = [1, 5]\n",
    )
    .unwrap();
    let c = sc.cases();
    assert_eq!(c[0].1.profile_time, vec![0.0, 2.0, 3.0, 4.0, 8.0]);
    assert_eq!(c[1].1.profile_time, vec![0.0, 2.0, 3.0, 8.0, 12.0]);
}

/// The terrain: a wheel is forced only while its contact point is inside a patch.
#[test]
fn soil_force_acts_only_on_the_patch() {
    let sc = Scenario::parse(
        "name = \"soil\"\nstop_time = 2.0\noutput_interval = 0.01\n[parameters]\ndrive_mode = 2\n[start]\nv = 2.0\n\
         [inputs]\nv_ref = 2.0\n[forcing]\nwhere = \"patches\"\ndelta2_A = 0.5\ndelta2_B = 0.5\n\
         [terrain]\npatches = [[1.0, 2.0, 0.0, 1.0]]\n",
    )
    .unwrap();
    // The patch covers only the left half-plane y > 0: wheel A (left) is on it between x = 1
    // and 2 m, wheel B never.
    let r = run_case(&sc, false);
    assert!(r.failed.is_none(), "{:?}", r.failed);
    let on_a: Vec<f64> = r.rows.iter().filter(|w| w.in_a).map(|w| w.t).collect();
    assert!(r.rows.iter().all(|w| !w.in_b));
    assert!(!on_a.is_empty());
    let (t0, t1) = (on_a[0], on_a[on_a.len() - 1]);
    assert!(
        (t0 - 0.5).abs() < 0.02 && (t1 - 1.0).abs() < 0.02,
        "{t0} {t1}"
    );
    // Wheel A oscillates on the patch, B stays (nearly) still.
    let spread = |i: usize, a: f64, b: f64| {
        let v: Vec<f64> = r
            .rows
            .iter()
            .filter(|w| w.t > a && w.t < b)
            .map(|w| w.x[i])
            .collect();
        v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
    };
    assert!(spread(ix::R_A, 0.6, 1.0) > 1e-3);
    assert!(spread(ix::R_B, 0.6, 1.0) < spread(ix::R_A, 0.6, 1.0) / 5.0);
}

/// The regimes of the five realisations (R_A start + calibrate::ASYMMETRIES) of one case of
/// the calibration setting, through the FMU, on two threads.
fn regimes(m_g: f64, d2: f64) -> Vec<(Regime, usize, f64)> {
    let base = Scenario::load(&root().join("scenarios/calibration.toml")).expect("load");
    let cases: Vec<Scenario> = calibrate::ASYMMETRIES
        .iter()
        .map(|&a| {
            let mut sc = base.clone();
            sc.set_parameter("m_G", m_g);
            let f = sc.forcing.as_mut().expect("calibration.toml has [forcing]");
            f.delta2_a = d2;
            f.delta2_b = d2;
            sc.asymmetry = a;
            sc
        })
        .collect();
    let runs: Vec<Run> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..2)
            .map(|k| {
                let cases = &cases;
                s.spawn(move || {
                    cases
                        .iter()
                        .skip(k)
                        .step_by(2)
                        .map(|c| run_case(c, true))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        hs.into_iter()
            .flat_map(|h| h.join().expect("thread"))
            .collect()
    });
    runs.iter()
        .map(|r| {
            assert!(r.failed.is_none(), "{:?}", r.failed);
            let pts: Vec<[f64; NX]> = r.sections.iter().map(|s| s.1).collect();
            assert!(pts.len() > 150, "{} Poincaré samples", pts.len());
            let (g, n) = classify(&pts, r.lyapunov);
            (g, n, r.lyapunov.unwrap())
        })
        .collect()
}

/// The calibrated regimes, as statements about five nearby starts (single chaotic runs are
/// realisations: any rounding change in the FMU can move one of them across the basin boundary).
#[test]
fn calibrated_regimes() {
    let sc = Scenario::load(&root().join("scenarios/calibration.toml")).expect("load");
    assert_eq!(
        sc.parameter("xi"),
        Some(1.0),
        "the calibrated xi changed: update the docs"
    );
    let count = |v: &[(Regime, usize, f64)], f: &dyn Fn(&Regime) -> bool| {
        v.iter().filter(|r| f(&r.0)).count()
    };
    // m_G = 0.1 kg, delta2 = 1.5 N: chaotic (paper: chaotic).
    let r = regimes(0.1, 1.5);
    assert!(
        count(&r, &|g| *g == Regime::Chaotic) >= 3,
        "delta2 = 1.5: {r:?}"
    );
    for (g, n, l) in &r {
        if *g == Regime::Chaotic {
            assert!(*l > 5.0 && *n > 50, "delta2 = 1.5: {n} points, lambda {l}");
        }
    }
    // m_G = 0.1 kg, delta2 = 0.5 N: mostly chaotic too (paper: period-2; documented mismatch).
    let r = regimes(0.1, 0.5);
    assert!(
        count(&r, &|g| *g == Regime::Chaotic) >= 3,
        "delta2 = 0.5: {r:?}"
    );
    // m_G = 0.2 kg, delta2 = 0.5 N: periodic (paper: period-2) in at least 4 of 5 (a start
    // 1e-5 m off may still be on the chaotic transient at 20-30 s), with lambda ~ -1.5 1/s.
    let r = regimes(0.2, 0.5);
    assert!(
        count(&r, &|g| g.is_periodic()) >= 4,
        "m_G = 0.2, delta2 = 0.5: {r:?}"
    );
    for (g, _, l) in &r {
        if g.is_periodic() {
            assert!(
                (-2.0..-1.0).contains(l),
                "m_G = 0.2, delta2 = 0.5: lambda {l}"
            );
        }
    }
}

#[test]
fn thresholds_tell_periodic_from_chaotic() {
    // A synthetic period-2 sequence and a scattered one.
    let p = |r: f64| {
        let mut x = [0.0; NX];
        x[ix::R_A] = r;
        x
    };
    let two: Vec<[f64; NX]> = (0..40).map(|k| p(0.13 + 0.001 * (k % 2) as f64)).collect();
    assert_eq!(classify(&two, Some(-2.0)).0, Regime::Period(2));
    let many: Vec<[f64; NX]> = (0..40).map(|k| p(0.10 + 0.0007 * k as f64)).collect();
    assert_eq!(classify(&many, Some(10.0)).0, Regime::Chaotic);
    assert_eq!(classify(&many, Some(-1.0)).0, Regime::QuasiPeriodic);
}

/// The contact audit (docs/REPRODUCTION.md): cruising straight at 288 K the floor carries
/// half the weight under each wheel; under the paper's soil forcing (Fig. 25) a wheel pulls
/// on the floor with more than the robot's weight within the first 0.2 s (the bilateral
/// contact of the model holds it down; a real robot would hop).
#[test]
fn the_floor_carries_the_cruising_robot_and_the_papers_forcing_lifts_it() {
    let mut cruise = Scenario::load(&root().join("scenarios/fig11_calibrated.toml")).expect("load");
    cruise.stop_time = 2.0;
    cruise.window_end = 2.0;
    let r = run_case(&cruise, false);
    let robot = contact::robot_for(&cruise).unwrap();
    let half = robot.m_t() * robot.params().g / 2.0;
    for (t, f) in contact::forces(&robot, &r) {
        // Symmetric all along; the radii settle from the static equilibrium to the one of
        // the spinning wheels in about a second (the vertical ringing is m_t h'').
        assert!(
            (f.n_a - f.n_b).abs() < 1e-12 && f.f_lat.abs() < 1e-9,
            "{t}: {f:?}"
        );
        if t > 1.5 {
            assert!(
                (f.n_a - half).abs() < 5e-4,
                "{t}: {f:?}, half the weight {half}"
            );
        }
    }
    let mut forced = Scenario::load(&root().join("scenarios/fig25.toml")).expect("load");
    forced.stop_time = 0.2;
    forced.window_end = 0.2;
    forced.transient = 0.0;
    let r = run_case(&forced, false);
    let robot = contact::robot_for(&forced).unwrap();
    let a = contact::audit("fig25", &contact::forces(&robot, &r));
    assert!(a.min_n < -2.0 * half, "smallest normal force {} N", a.min_n);
    assert!(
        a.first_lift.is_some_and(|t| t < 0.05) && a.lifted > 0.1,
        "{:?} {}",
        a.first_lift,
        a.lifted
    );
}
