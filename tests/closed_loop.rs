//! The coupled system through the FMI 2.0 functions of the three FMUs (in process): robot,
//! SMA heater and steering controller, run by the crate's master (1) as Co-Simulation at a
//! fixed communication step, Jacobi (what fmpy's SSP master does) and (2) through their Model
//! Exchange interfaces in one error-controlled integrator, the controller's samples as time
//! events. Checks: the square
//! is followed (every waypoint passed within a stated distance), T_max is never exceeded, the
//! two masters converge to each other as the communication step shrinks, and mirrored
//! waypoints mirror the path.
use origami_robot::fmu::FmuModel;
use origami_robot::heater_fmu::HeaterFmu;
use origami_robot::integrate::Options;
use origami_robot::master::{
    initialize, Api, CsSim, Instance, Interface, MeSim, ModelDescription, System,
};
use origami_robot::robot_fmu::RobotFmu;
use origami_robot::steering_fmu::SteeringFmu;

mod robot {
    origami_robot::fmi2_functions!(origami_robot::robot_fmu::RobotFmu);
}
mod heater {
    origami_robot::fmi2_functions!(origami_robot::heater_fmu::HeaterFmu);
}
mod controller {
    origami_robot::fmi2_functions!(origami_robot::steering_fmu::SteeringFmu);
}

mod common;

/// The three FMUs in process: their functions and model descriptions.
struct Fmus {
    api: [Api; 3],
    md: [ModelDescription; 3],
}

fn description<M: FmuModel>() -> ModelDescription {
    ModelDescription::parse(&origami_robot::fmi2::xml::model_description_xml::<M>().unwrap())
        .unwrap()
}

fn fmus() -> Fmus {
    Fmus {
        api: [
            origami_robot::fmi2_api!(robot),
            origami_robot::fmi2_api!(heater),
            origami_robot::fmi2_api!(controller),
        ],
        md: [
            description::<RobotFmu>(),
            description::<HeaterFmu>(),
            description::<SteeringFmu>(),
        ],
    }
}

/// The wiring of `systems/ClosedLoop*.ssp` (src/ssp.rs).
const CONNECTIONS: [(&str, &str); 14] = [
    ("controller.I_A", "heater.I_A"),
    ("controller.I_B", "heater.I_B"),
    ("robot.x_G", "controller.x_G"),
    ("robot.y_G", "controller.y_G"),
    ("robot.Phi", "controller.Phi"),
    ("heater.T_A", "controller.T_A"),
    ("heater.T_B", "controller.T_B"),
    ("heater.T_A", "robot.T_A"),
    ("heater.T_B", "robot.T_B"),
    ("robot.v", "heater.v"),
    ("robot.L1_A", "heater.L1_A"),
    ("robot.L1_B", "heater.L1_B"),
    ("robot.L1_A_dot", "heater.L1_A_dot"),
    ("robot.L1_B_dot", "heater.L1_B_dot"),
];

/// Robot (speed-driven at 2 m/s), heater and controller with waypoints `wp`, wired and
/// initialized by the crate's master.
fn system<'a>(
    f: &'a Fmus,
    kind: Interface,
    wp: &[(f64, f64)],
    controller_params: &[(&str, f64)],
    t_end: f64,
) -> System<'a> {
    let names = ["robot", "heater", "controller"];
    let mut sys = System::new();
    for ((api, md), name) in f.api.iter().zip(&f.md).zip(names) {
        sys.add_fmu(Instance::new(api, md, name, kind, None, false, true).unwrap());
    }
    let (r, c) = (sys.fmu(0).unwrap(), sys.fmu(2).unwrap());
    for (n, v) in [("drive_mode", 2.0), ("v", 2.0), ("v_ref", 2.0)] {
        r.set_number(n, v).unwrap();
    }
    c.set_number("n_wp", wp.len() as f64).unwrap();
    for (k, (x, y)) in wp.iter().enumerate() {
        c.set_number(&format!("x_wp[{}]", k + 1), *x).unwrap();
        c.set_number(&format!("y_wp[{}]", k + 1), *y).unwrap();
    }
    for (n, v) in controller_params {
        c.set_number(n, *v).unwrap();
    }
    for (from, to) in &CONNECTIONS {
        sys.connect(from, to).unwrap();
    }
    sys.order().unwrap();
    initialize(&mut sys, 0.0, t_end, Some(1e-6)).unwrap();
    sys
}

fn get(sys: &mut System, t: f64, path: &str) -> f64 {
    sys.value(t, path).unwrap()
}

/// A sample of the run at t: (t, x_G, y_G, T_A, T_B, I_A, I_B).
fn sample(sys: &mut System, t: f64) -> [f64; 7] {
    let mut r = [t, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    for (k, p) in [
        "robot.x_G",
        "robot.y_G",
        "heater.T_A",
        "heater.T_B",
        "controller.I_A",
        "controller.I_B",
    ]
    .iter()
    .enumerate()
    {
        r[k + 1] = get(sys, t, p);
    }
    r
}

/// One run: the path of G with temperatures and currents (t, x_G, y_G, T_A, T_B, I_A, I_B at
/// the controller's samples), the highest SMA temperature and the closest approach to each
/// waypoint.
struct Run {
    path: Vec<(f64, f64, f64)>,
    trace: Vec<[f64; 7]>,
    t_peak: f64,
    closest: Vec<f64>,
    /// Messages the FMUs logged with the status fmi2Warning (the controller reports a fault;
    /// every call returned fmi2OK).
    warnings: usize,
}

/// Closest approach of G to each waypoint after the first 5 s (the last waypoint of the
/// square is the start).
fn closest(path: &[(f64, f64, f64)], wp: &[(f64, f64)]) -> Vec<f64> {
    // (the trace holds the same points)
    wp.iter()
        .map(|(x, y)| {
            path.iter()
                .filter(|(t, _, _)| *t > 5.0)
                .map(|(_, px, py)| (px - x).hypot(py - y))
                .fold(f64::INFINITY, f64::min)
        })
        .collect()
}

fn co_simulation(f: &Fmus, wp: &[(f64, f64)], h_comm: f64, t_end: f64) -> Run {
    co_simulation_with(f, wp, &[], h_comm, t_end, |_| {})
}

fn finish(trace: Vec<[f64; 7]>, wp: &[(f64, f64)], warnings: usize) -> Run {
    let path: Vec<(f64, f64, f64)> = trace.iter().map(|r| (r[0], r[1], r[2])).collect();
    let t_peak = trace.iter().fold(0.0_f64, |m, r| m.max(r[3]).max(r[4]));
    let closest = closest(&path, wp);
    Run {
        path,
        trace,
        t_peak,
        closest,
        warnings,
    }
}

/// The master's Co-Simulation (Jacobi, fixed step), sampled at every communication point.
fn co_simulation_with(
    f: &Fmus,
    wp: &[(f64, f64)],
    controller_params: &[(&str, f64)],
    h_comm: f64,
    t_end: f64,
    check: impl Fn(&mut System),
) -> Run {
    let sys = system(f, Interface::CoSimulation, wp, controller_params, t_end);
    let mut sim = CsSim::new(sys, 0.0);
    let n = (t_end / h_comm).round() as usize;
    let mut trace = Vec::new();
    for k in 0..n {
        let t = k as f64 * h_comm;
        // The values every FMU holds at t, as the step from t starts from them.
        sim.sys.propagate(t).unwrap();
        trace.push(sample(&mut sim.sys, t));
        sim.step(h_comm).unwrap_or_else(|e| panic!("t = {t}: {e}"));
    }
    check(&mut sim.sys);
    let warnings = sim.sys.fmus().map(|i| i.warnings()).sum();
    finish(trace, wp, warnings)
}

/// The master's Model Exchange: robot and heater states in one Dormand-Prince
/// integration, the controller's samples as time events; sampled at k T_s.
fn model_exchange(f: &Fmus, wp: &[(f64, f64)], t_end: f64) -> Run {
    let sys = system(f, Interface::ModelExchange, wp, &[], t_end);
    let options = Options {
        rtol: 1e-8,
        atol: 1e-10,
        ..Options::default()
    };
    let mut sim = MeSim::new(sys, 0.0, t_end, options).unwrap();
    let t_s = get(&mut sim.sys, 0.0, "controller.T_s");
    let mut trace = vec![sample(&mut sim.sys, 0.0)];
    let n = (t_end / t_s).round() as usize;
    for k in 1..n {
        let t = k as f64 * t_s;
        sim.advance_to(t).unwrap();
        // The sample at t was handled at t (a time event), and the next one is announced.
        let next = sim
            .next_time_event()
            .expect("the controller announces its next sample");
        assert!(
            (next - (t + t_s)).abs() < 1e-9 * t.max(1.0),
            "at {t}: next event {next}"
        );
        trace.push(sample(&mut sim.sys, t));
    }
    assert!(
        sim.events >= n - 1,
        "{} samples handled, {} expected",
        sim.events,
        n - 1
    );
    finish(trace, wp, 0)
}

const SQUARE: [(f64, f64); 4] = [(16.0, 0.0), (16.0, 16.0), (0.0, 16.0), (0.0, 0.0)];
const LAP: f64 = 40.0;

#[test]
fn the_closed_loop_follows_the_square_in_both_interfaces() {
    let apis = fmus();
    let me = model_exchange(&apis, &SQUARE, LAP);
    eprintln!(
        "ME: closest approaches {:?} m, peak {:.2} K",
        me.closest, me.t_peak
    );
    for (k, d) in me.closest.iter().enumerate() {
        assert!(*d < 2.0, "ME: waypoint {k} missed by {d} m");
    }
    assert!(me.t_peak < 363.0, "T_max exceeded: {}", me.t_peak);
    // The reference the third-party masters are compared with (tests/python/test_systems.py).
    let runs = concat!(env!("CARGO_MANIFEST_DIR"), "/target/systems/runs");
    std::fs::create_dir_all(runs).unwrap();
    let mut csv = String::from("time,x_G,y_G,T_A,T_B,I_A,I_B\n");
    for r in &me.trace {
        let row: Vec<String> = r.iter().map(|v| format!("{v:?}")).collect();
        csv.push_str(&row.join(","));
        csv.push('\n');
    }
    std::fs::write(format!("{runs}/ClosedLoopSquare-rust-me.csv"), csv).unwrap();
    // Co-Simulation at shrinking communication steps converges to the ME run.
    let mut gaps = Vec::new();
    for h in [0.01, 0.002, 0.05] {
        let cs = co_simulation(&apis, &SQUARE, h, LAP);
        // At h = T_s the heater gets each sample's currents a whole sample period late.
        let limit = if h < 0.05 { 2.0 } else { 3.0 };
        for (k, d) in cs.closest.iter().enumerate() {
            assert!(*d < limit, "CS h = {h}: waypoint {k} missed by {d} m");
        }
        assert!(
            cs.t_peak < 363.0,
            "CS h = {h}: T_max exceeded: {}",
            cs.t_peak
        );
        // Positions at the controller's sample instants shared by both runs.
        let gap = me
            .path
            .iter()
            .filter_map(|(t, x, y)| {
                let j = (t / h).round() as usize;
                cs.path
                    .get(j)
                    .filter(|p| (p.0 - t).abs() < 1e-9)
                    .map(|p| (p.1 - x).hypot(p.2 - y))
            })
            .fold(0.0, f64::max);
        eprintln!(
            "CS h = {h}: closest {:?} m, peak {:.2} K, largest gap to ME {gap:.3} m",
            cs.closest, cs.t_peak
        );
        gaps.push(gap);
    }
    if std::env::var_os("UPDATE_FIGURES").is_some() {
        let cs = co_simulation(&apis, &SQUARE, 0.01, LAP);
        common::plot::closed_loop(
            concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/docs/figures/closed_loop_square.svg"
            ),
            &SQUARE,
            &[
                ("Model Exchange, one integrator", &me.trace),
                ("Co-Simulation, 10 ms", &cs.trace),
            ],
        )
        .expect("the figure is written");
    }
    // Measured (h = 10 ms, 2 ms, 50 ms): 0.15 m, 0.22 m, several metres over an 80 m lap.
    // The heater gets the controller's current one communication step late (Jacobi); the
    // relay that starts and ends turns can turn that delay into a shift of a whole sample,
    // so below 10 ms the gap stops shrinking and stays a few decimetres.
    assert!(
        gaps[0] < 0.5 && gaps[1] < 0.5 && gaps[2] > gaps[0].max(gaps[1]),
        "the gap does not shrink with the communication step: {gaps:?}"
    );
}

#[test]
fn mirrored_waypoints_mirror_the_path() {
    let apis = fmus();
    let mirrored: Vec<(f64, f64)> = SQUARE.iter().map(|(x, y)| (*x, -y)).collect();
    let a = co_simulation(&apis, &SQUARE, 0.05, 20.0);
    let b = co_simulation(&apis, &mirrored, 0.05, 20.0);
    let worst = a
        .path
        .iter()
        .zip(&b.path)
        .map(|(p, q)| (p.1 - q.1).abs() + (p.2 + q.2).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "mirror asymmetry {worst} m");
    assert!(
        a.path.last().unwrap().2 > 1.0,
        "the robot turned left onto the square"
    );
}

#[test]
fn faults_are_flagged_and_nothing_runs_away() {
    let apis = fmus();
    // A waypoint inside the turning circle (1 m ahead, 2.6 m to the left: the circle of a
    // left turn has its centre about 2.7 m to the left), then one straight ahead.
    let unreachable = [(1.0, 2.6), (25.0, 0.0)];
    let run = co_simulation_with(&apis, &unreachable, &[], 0.05, 60.0, |s| {
        assert!(
            get(s, 60.0, "controller.n_unreachable") >= 1.0,
            "not flagged"
        );
    });
    assert!(run.warnings >= 1, "no warning logged");
    assert!(run.t_peak < 363.0);
    assert!(
        run.closest[1] < 2.0,
        "the next waypoint is still reached: {:?}",
        run.closest
    );
    // A current limit too low to close a wheel: flagged, both currents off, straight on.
    let weak = co_simulation_with(&apis, &SQUARE, &[("I_max", 2.0)], 0.05, 15.0, |s| {
        assert_eq!(get(s, 15.0, "controller.current_too_low"), 1.0);
        assert_eq!(
            get(s, 15.0, "controller.I_A") + get(s, 15.0, "controller.I_B"),
            0.0
        );
    });
    assert!(weak.warnings >= 1, "no warning logged");
    assert!(weak.t_peak < 300.0, "{}", weak.t_peak);
    // Straight on: the robot keeps its heading and speed (x grows by about 2 m/s).
    let (t, x, y) = *weak.path.last().unwrap();
    assert!(x > 1.8 * t && y.abs() < 1.0, "({x}, {y}) at t = {t}");
}

/// The slalom of `ClosedLoopSlalom.ssp` (six gates 24 m apart, 5 m either side of the x
/// axis) through the FMUs: every gate passed within 2 m in Co-Simulation (10 ms) and in
/// Model Exchange, T_max never exceeded, and the path crosses the axis between the gates.
#[test]
fn the_slalom_passes_every_gate_in_both_interfaces() {
    let f = fmus();
    let gates: Vec<(f64, f64)> = (1..=6)
        .map(|k| (24.0 * f64::from(k), if k % 2 == 1 { 5.0 } else { -5.0 }))
        .collect();
    for (name, run) in [
        ("CS 10 ms", co_simulation(&f, &gates, 0.01, 100.0)),
        ("ME", model_exchange(&f, &gates, 100.0)),
    ] {
        eprintln!(
            "{name}: closest {:?} m, peak {:.2} K",
            run.closest, run.t_peak
        );
        for (k, d) in run.closest.iter().enumerate() {
            assert!(*d < 2.0, "{name}: gate {k} missed by {d} m");
        }
        assert!(run.t_peak < 363.0, "{name}: T_max exceeded: {}", run.t_peak);
        let crossings = run
            .path
            .windows(2)
            .filter(|w| w[0].2.signum() != w[1].2.signum())
            .count();
        assert!(crossings >= 5, "{name}: {crossings} crossings of the axis");
    }
}
