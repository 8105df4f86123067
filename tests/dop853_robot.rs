//! DOP853 against the 5(4) pair on the robot: the Fig. 25 scenario (speed-driven, forcing
//! 10 sin 200t + δ2 sin 300t) through the Model Exchange master and the packed FMU.
use std::path::Path;
use std::sync::OnceLock;

use origami_robot::integrate::{Integrator, Method, Options, Stats};
use origami_robot::master::run::scenario_system;
use origami_robot::master::{initialize, Fmu, Interface, MeSim, Scenario};

mod common;

fn fmu() -> &'static Fmu {
    static F: OnceLock<Fmu> = OnceLock::new();
    F.get_or_init(|| {
        Fmu::load(&common::packed::pack("fmu-dop853-test")).unwrap_or_else(|e| panic!("{e}"))
    })
}

/// The states on the output grid up to `t_end`, with the integrator `make` builds.
fn run(make: fn(usize, Options) -> Integrator, rtol: f64, t_end: f64) -> (Stats, Vec<f64>) {
    let mut sc = Scenario::load(Path::new("scenarios/fig25.toml")).unwrap();
    // The integrators are compared, not the lift-off events (tests/lift_off.rs).
    sc.set_parameter("lift_off", 1.0);
    let mut sys = scenario_system(fmu(), &sc, Interface::ModelExchange).unwrap();
    initialize(&mut sys, 0.0, sc.stop_time, None).unwrap();
    let options = Options {
        rtol,
        atol: rtol * sc.atol / sc.rtol,
        h_init: 1e-5,
        h_max: 2e-3,
        ..Options::default()
    };
    let mut sim = MeSim::new(sys, 0.0, sc.stop_time, options).unwrap();
    // The master picks by tolerance; here the method is forced.
    assert_eq!(sim.ig.method(), origami_robot::integrate::method_for(rtol));
    sim.ig = make(sim.x.len(), options);
    let n = (t_end / sc.output_interval).round() as usize;
    let mut states = Vec::new();
    for k in 1..=n {
        sim.advance_to(k as f64 * sc.output_interval).unwrap();
        states.extend_from_slice(&sim.x);
    }
    (sim.stats(), states)
}

fn gap(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// 0.1 s of Fig. 25 (the trajectories separate at about 70 /s, so a short window): both
/// pairs at rtol 1e-10 agree with a DOP853 reference at 1e-13 to within 100 rtol
/// (measured: 5(4) 7.3e-9, 8(5,3) 7.0e-10 over 1 s of outputs up to 0.1 s), and DOP853
/// takes fewer evaluations (measured 2.2 times fewer over 1 s).
#[test]
fn fig25_with_both_pairs() {
    let dop853 = |n, o| Integrator::dop853(n, o).without_dense_output();
    let (_, reference) = run(dop853, 1e-13, 0.1);
    let (s5, x5) = run(Integrator::dopri5, 1e-10, 0.1);
    let (s8, x8) = run(dop853, 1e-10, 0.1);
    let (s8d, x8d) = run(Integrator::dop853, 1e-10, 0.1);
    let (g5, g8, g8d) = (
        gap(&x5, &reference),
        gap(&x8, &reference),
        gap(&x8d, &reference),
    );
    println!(
        "dopri5 {s5:?} gap {g5:.1e}\ndop853 {s8:?} gap {g8:.1e}\n+dense {s8d:?} gap {g8d:.1e}"
    );
    assert!(g5 < 1e-8 && g8 < 1e-8, "{g5:e} {g8:e}");
    assert!(gap(&x5, &x8) < 2e-8);
    // With the 7th-order dense output the master takes the output points from it instead of
    // landing on them: fewer steps (measured 95 against 119), fewer evaluations, the same
    // accuracy (measured 2.6e-10).
    assert!(g8d < 1e-8, "{g8d:e}");
    assert!(s8d.accepted < s8.accepted, "{s8d:?} {s8:?}");
    assert!(s8d.evaluations < s8.evaluations, "{s8d:?} {s8:?}");
    assert!(s8.evaluations * 3 < s5.evaluations * 2, "{s8:?} {s5:?}");
    // At the scenario's own tolerance (1e-8) the master keeps the 5(4) pair.
    assert_eq!(origami_robot::integrate::method_for(1e-8), Method::Dopri5);
}

/// `method = "dop853"` in a scenario file: the master's runs take the 8th-order pair at the
/// scenario's own 1e-8, where the tolerance alone picks the 5(4) pair: the states of a run
/// equal those of DOP853 set by hand above, bit for bit, and differ from the 5(4) pair's.
#[test]
fn a_scenario_names_its_integrator() {
    use origami_robot::master::run::{run as run_scenario, RunOptions};
    let text = std::fs::read_to_string("scenarios/fig25.toml").unwrap();
    let text = text.replacen("rtol = 1e-8", "rtol = 1e-8\nmethod = \"dop853\"", 1);
    let mut sc = Scenario::parse(&text).unwrap();
    assert_eq!(sc.method, Some(Method::Dop853));
    assert_eq!(sc.integrator(), Method::Dop853);
    sc.set_parameter("lift_off", 1.0);
    // 0.1 s recorded; the analysis (sections, twin) is not what is compared.
    sc.stop_time = 0.1;
    sc.window_end = 0.1;
    sc.lyapunov = false;
    sc.sections = false;
    let r = run_scenario(fmu(), &sc, RunOptions::default());
    assert!(r.failed.is_none(), "{:?}", r.failed);
    let names = [
        "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
    ];
    let cols: Vec<Vec<f64>> = names
        .iter()
        .map(|n| r.trajectory.column(n).unwrap())
        .collect();
    // Row 0 is t = 0; rows k = 1.. are the output points k * 2 ms.
    let states: Vec<f64> = (1..cols[0].len())
        .flat_map(|k| cols.iter().map(move |c| c[k]))
        .collect();
    // The same run by hand: the method given to the master in its options.
    let by_hand = |method: Option<Method>| {
        let mut sys = scenario_system(fmu(), &sc, Interface::ModelExchange).unwrap();
        initialize(&mut sys, 0.0, sc.stop_time, None).unwrap();
        let options = Options {
            rtol: sc.rtol,
            atol: sc.atol,
            h_init: 1e-5,
            h_max: 2e-3,
            method,
            ..Options::default()
        };
        let mut sim = MeSim::new(sys, 0.0, sc.stop_time, options).unwrap();
        assert_eq!(sim.ig.method(), method.unwrap_or(Method::Dopri5));
        let mut x = Vec::new();
        for k in 1..=50 {
            sim.advance_to(k as f64 * sc.output_interval).unwrap();
            x.extend_from_slice(&sim.x);
        }
        x
    };
    let dop853 = by_hand(Some(Method::Dop853));
    assert_eq!(states.len(), dop853.len());
    assert!(
        states
            .iter()
            .zip(&dop853)
            .all(|(a, b)| a.to_bits() == b.to_bits()),
        "the scenario's run is not DOP853's (gap {:e})",
        gap(&states, &dop853)
    );
    // The two pairs agree to the tolerance, not bit for bit.
    let g = gap(&states, &by_hand(None));
    assert!(g > 0.0 && g < 1e-6, "{g:e}");
    // Without the key: the 5(4) pair.
    sc.method = None;
    assert_eq!(sc.integrator(), Method::Dopri5);
}

/// The FMU and the master add nothing to the numbers: 0.3 s of Fig. 25 at rtol 1e-10 through
/// the packed FMU's Model Exchange interface (the forcing built in, the master's DOP853 with
/// its dense output) takes the very steps of the same DOP853 on the Rust model itself, with
/// the forcing in its inputs, and gives the same states at every output point, bit for bit.
/// (`examples/alone.rs`, the lower bound of every FMU path in the README, relies on it.)
#[test]
fn the_fmu_path_is_the_model_bit_for_bit() {
    use origami_robot::integrate::{EvalError, System};
    use origami_robot::model::{idx, DriveMode, Inputs, Robot, RobotParams, NX};
    use origami_robot::terrain::SoilForcing;
    let mut sc = Scenario::load(Path::new("scenarios/fig25.toml")).unwrap();
    sc.set_parameter("lift_off", 1.0);
    let (rtol, n_out) = (1e-10, 150);
    let options = Options {
        rtol,
        atol: rtol * 1e-2,
        h_init: 1e-5,
        h_max: 2e-3,
        method: Some(Method::Dop853),
        ..Options::default()
    };
    let mut sys = scenario_system(fmu(), &sc, Interface::ModelExchange).unwrap();
    initialize(&mut sys, 0.0, sc.stop_time, None).unwrap();
    let mut sim = MeSim::new(sys, 0.0, sc.stop_time, options).unwrap();
    let mut through_fmu = Vec::new();
    for k in 1..=n_out {
        sim.advance_to(k as f64 * sc.output_interval).unwrap();
        through_fmu.extend_from_slice(&sim.x);
    }

    struct Model {
        robot: Robot,
        forcing: SoilForcing,
        u: Inputs<f64>,
    }
    impl System for Model {
        fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
            // The forcing in the inputs F_A, F_B, as the FMU adds it to them.
            [self.u.f_a, self.u.f_b] = self.forcing.forces(t);
            let (x, dx) = (x.try_into().unwrap(), dx.try_into().unwrap());
            self.robot.derivatives(x, &self.u, dx).unwrap();
            Ok(())
        }
    }
    // Fig. 25's parameters (fig25.toml): speed-driven, xi = 1 (the default), 288 K.
    let mut model = Model {
        robot: Robot::new(RobotParams {
            drive_mode: DriveMode::Speed,
            ..RobotParams::default()
        })
        .unwrap(),
        forcing: sc.forcing.unwrap().soil(),
        u: Inputs {
            v_ref: 2.0,
            ..Inputs::default()
        },
    };
    let mut x = model.robot.default_state().unwrap();
    x[idx::V] = 2.0;
    let mut ig = Integrator::dop853(NX, options);
    let (mut t, mut k) = (0.0, 1);
    let mut alone = Vec::new();
    let mut out = [0.0; NX];
    while k <= n_out {
        ig.step(&mut model, &mut t, &mut x, sc.stop_time).unwrap();
        if k as f64 * sc.output_interval <= t {
            ig.prepare_dense(&mut model).unwrap();
        }
        while k <= n_out && k as f64 * sc.output_interval <= t {
            ig.dense(k as f64 * sc.output_interval, &mut out);
            alone.extend_from_slice(&out);
            k += 1;
        }
    }
    let (a, b) = (sim.stats(), ig.stats());
    println!("through the FMU {a:?}, the model alone {b:?}");
    assert_eq!((a.accepted, a.rejected), (b.accepted, b.rejected));
    assert!(a.accepted > 300, "{a:?}");
    assert_eq!(through_fmu.len(), alone.len());
    let differ = through_fmu
        .iter()
        .zip(&alone)
        .filter(|(p, q)| p.to_bits() != q.to_bits())
        .count();
    assert_eq!(differ, 0, "{differ} of {} values differ", alone.len());
}
