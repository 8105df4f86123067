//! Dormand–Prince 5(4) against 8(5,3) on the robot: the Fig. 25 scenario (speed-driven,
//! forcing 10 sin 200t + δ2 sin 300t) through the Model Exchange master and the packed FMU,
//! each method at several tolerances: steps, evaluations, wall time (best of n), and the
//! largest state difference over the first 0.1 s to a DOP853 reference at rtol 1e-13.
//! `cargo run --release --example integrators -- [seconds [repeats [rtol ...]]]`
//! (defaults: 1 s, best of 1, rtol 1e-6 1e-8 1e-9 1e-10 1e-12).
use std::path::Path;
use std::time::{Duration, Instant};

use origami_robot::integrate::{Integrator, Options, Stats};
use origami_robot::master::run::scenario_system;
use origami_robot::master::{initialize, Fmu, Interface, MeSim, Scenario};

type Make = fn(usize, Options) -> Integrator;

/// Run the scenario to `t_end` through the master with the integrator `make` builds; the
/// states on the output grid.
fn run(fmu: &Fmu, sc: &Scenario, make: Make, rtol: f64, t_end: f64) -> (Stats, Vec<f64>, Duration) {
    let wall = Instant::now();
    let mut sys = scenario_system(fmu, sc, Interface::ModelExchange).unwrap();
    initialize(&mut sys, 0.0, sc.stop_time, None).unwrap();
    // As master::run: atol scaled with rtol, the default largest step 2 ms.
    let options = Options {
        rtol,
        atol: rtol * sc.atol / sc.rtol,
        h_init: 1e-5,
        h_max: 2e-3,
        ..Options::default()
    };
    let mut sim = MeSim::new(sys, 0.0, sc.stop_time, options).unwrap();
    sim.ig = make(sim.x.len(), options);
    let n = (t_end / sc.output_interval).round() as usize;
    let mut states = Vec::with_capacity(n * sim.x.len());
    for k in 1..=n {
        sim.advance_to(k as f64 * sc.output_interval).unwrap();
        states.extend_from_slice(&sim.x);
    }
    for i in sim.sys.fmus() {
        i.terminate().unwrap();
    }
    (sim.stats(), states, wall.elapsed())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let t_end: f64 = args.first().map_or(1.0, |a| a.parse().expect("seconds"));
    let repeats: usize = args.get(1).map_or(1, |a| a.parse().expect("repeats"));
    let rtols: Vec<f64> = if args.len() > 2 {
        args[2..].iter().map(|a| a.parse().expect("rtol")).collect()
    } else {
        vec![1e-6, 1e-8, 1e-9, 1e-10, 1e-12]
    };
    let dir = origami_robot::packaging::default_fmu_dir()
        .expect("target dir")
        .with_file_name("fmu-integrators-example");
    let path = origami_robot::packaging::build_fmu::<origami_robot::robot_fmu::RobotFmu>(&dir)
        .unwrap_or_else(|e| panic!("{e}"));
    let fmu = Fmu::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let sc = Scenario::load(Path::new("scenarios/fig25.toml")).unwrap();
    let dop853_plain: Make = |n, o| Integrator::dop853(n, o).without_dense_output();
    let methods: [(&str, Make); 3] = [
        ("dopri5", Integrator::dopri5),
        ("dop853", dop853_plain),
        ("dop853+dense", Integrator::dop853),
    ];
    let (_, reference, _) = run(&fmu, &sc, dop853_plain, 1e-13, t_end.min(0.1));
    let window = reference.len();
    println!(
        "fig25, {t_end} s, outputs every {} s, best of {repeats}",
        sc.output_interval
    );
    println!("rtol     method        steps  rejected  evaluations  wall [s]  max |x - x_ref| (t <= 0.1 s)");
    for &rtol in &rtols {
        for (name, make) in methods {
            let mut best: Option<(Stats, Vec<f64>, Duration)> = None;
            for _ in 0..repeats {
                let r = run(&fmu, &sc, make, rtol, t_end);
                if best.as_ref().map_or(true, |b| r.2 < b.2) {
                    best = Some(r);
                }
            }
            let (stats, x, wall) = best.expect("at least one run");
            // The trajectories separate at about 70 /s (transient chaos): the accuracy is
            // compared over the first 0.1 s only.
            let gap = x[..window]
                .iter()
                .zip(&reference)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            println!(
                "{rtol:<8e} {name:<13} {:>6} {:>9} {:>12} {:>9.3} {gap:>12.2e}",
                stats.accepted,
                stats.rejected,
                stats.evaluations,
                wall.as_secs_f64()
            );
        }
    }
}
