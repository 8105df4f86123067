//! `Terrain.fmu` in systems run by the project's master (`src/master/`), through the packed
//! FMUs as an importer loads them:
//! 1. the archive `ClosedLoopPatches.ssp` (heater + robot + controller + terrain, the 16 m
//!    square with a soil patch across two of its sides) in Model Exchange (one integrator,
//!    the patch boundaries located as state events) and in Co-Simulation at 1/4096 s: every
//!    waypoint passed within 2 m, never above T_max, and F_A, F_B nonzero exactly while that
//!    wheel's contact point is on a patch;
//! 2. the Fig. 14 scenario (delta2 = 1 N) with the terrain FMU in place of the runner's
//!    terrain block: the same run in Co-Simulation (bit for bit), and in Model Exchange the
//!    same until the first patch, then within a stated distance.
use std::path::PathBuf;
use std::sync::OnceLock;

use origami_robot::integrate::Options;
use origami_robot::master::ssp::Ssp;
use origami_robot::master::{
    self, initialize, CsSim, Fmu, Interface, MeSim, RunOptions, Scenario, System,
};
use origami_robot::ssp::{closed_loop_patches, write_ssp, SQUARE_PATCHES};
use origami_robot::terrain::{on_patch, Patch};

/// The four FMUs packed into target/fmu-terrain-test/ and the archive written from them.
fn folder() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        use origami_robot::packaging::build_fmu;
        let dir = origami_robot::packaging::default_fmu_dir()
            .unwrap()
            .with_file_name("fmu-terrain-test");
        build_fmu::<origami_robot::robot_fmu::RobotFmu>(&dir).unwrap();
        build_fmu::<origami_robot::heater_fmu::HeaterFmu>(&dir).unwrap();
        build_fmu::<origami_robot::steering_fmu::SteeringFmu>(&dir).unwrap();
        build_fmu::<origami_robot::terrain_fmu::TerrainFmu>(&dir).unwrap();
        write_ssp(&closed_loop_patches(), &dir, &dir).unwrap();
        dir
    })
}

fn patches() -> Vec<Patch> {
    SQUARE_PATCHES.map(Patch::from).to_vec()
}

const SQUARE: [(f64, f64); 4] = [(16.0, 0.0), (16.0, 16.0), (0.0, 16.0), (0.0, 0.0)];
/// Every 10 ms: t, x_G, y_G, T_A, T_B, then per wheel x_contact, y_contact, F.
const PROBES: [&str; 10] = [
    "robot.x_G",
    "robot.y_G",
    "heater.T_A",
    "heater.T_B",
    "robot.x_contact_A",
    "robot.y_contact_A",
    "terrain.F_A",
    "robot.x_contact_B",
    "robot.y_contact_B",
    "terrain.F_B",
];

fn sample(sys: &mut System, t: f64) -> Vec<f64> {
    let mut row = vec![t];
    row.extend(PROBES.iter().map(|p| sys.value(t, p).unwrap()));
    row
}

/// What a lap on the patches must show, and what it measured.
fn check_lap(name: &str, rows: &[Vec<f64>]) -> Vec<(f64, f64, f64)> {
    let p = patches();
    let closest: Vec<f64> = SQUARE
        .iter()
        .map(|(x, y)| {
            rows.iter()
                .filter(|r| r[0] > 5.0)
                .map(|r| (r[1] - x).hypot(r[2] - y))
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    let t_peak = rows.iter().fold(0.0_f64, |m, r| m.max(r[3]).max(r[4]));
    // Per wheel: time on a patch, and the largest force there.
    let mut on_time = [0.0; 2];
    let mut f_max = [0.0_f64; 2];
    for r in rows.iter().filter(|r| r[0] > 0.0) {
        for w in 0..2 {
            let (x, y, f) = (r[5 + 3 * w], r[6 + 3 * w], r[7 + 3 * w]);
            let here = on_patch(&p, x, y);
            assert_eq!(
                f != 0.0,
                here,
                "{name}, t = {}: wheel {w} at ({x}, {y}), F = {f}",
                r[0]
            );
            if here {
                on_time[w] += 0.01;
                f_max[w] = f_max[w].max(f.abs());
            }
        }
    }
    eprintln!(
        "{name}: closest approaches {closest:.3?} m, peak {t_peak:.2} K, time on a patch \
         {on_time:.2?} s, largest |F| {f_max:.2?} N"
    );
    for (k, d) in closest.iter().enumerate() {
        assert!(*d < 2.0, "{name}: waypoint {k} missed by {d} m");
    }
    assert!(t_peak < 363.0, "{name}: T_max exceeded: {t_peak}");
    for w in 0..2 {
        // Two crossings of 3 m at 2 m/s: about 3 s on the patches.
        assert!(
            on_time[w] > 2.5,
            "{name}: wheel {w} on a patch for {} s",
            on_time[w]
        );
        assert!(
            f_max[w] > 10.0,
            "{name}: wheel {w}: largest force {} N",
            f_max[w]
        );
    }
    rows.iter().map(|r| (r[0], r[1], r[2])).collect()
}

const LAP: f64 = 40.0;

#[test]
fn the_closed_loop_on_the_patches_follows_the_square_in_both_interfaces() {
    let ssp = Ssp::read(&folder().join("ClosedLoopPatches.ssp")).unwrap();
    assert_eq!(ssp.stop_time, Some(LAP));
    // The archive's fixed step, which the runner takes for `--cs` without `--step`.
    assert_eq!(ssp.step, Some(1.0 / 4096.0));
    assert!(ssp.components.iter().any(|c| c.name == "terrain"));
    let fmus = ssp.load_fmus().unwrap();
    // Model Exchange: every state in one integrator, the crossings located.
    let mut sys = ssp.system(&fmus, Interface::ModelExchange).unwrap();
    initialize(&mut sys, 0.0, LAP, None).unwrap();
    let options = Options {
        rtol: 1e-8,
        atol: 1e-10,
        ..Options::default()
    };
    let mut sim = MeSim::new(sys, 0.0, LAP, options).unwrap();
    let n = (LAP / 0.01).round() as usize;
    let mut rows = vec![sample(&mut sim.sys, 0.0)];
    for k in 1..=n {
        let t = k as f64 * 0.01;
        sim.advance_to(t).unwrap();
        rows.push(sample(&mut sim.sys, t));
    }
    eprintln!("ME: {} state events", sim.state_events);
    let me = check_lap("ME", &rows);
    // Each patch entered and left, located (both wheels at one instant on a straight
    // crossing at right angles).
    assert!(
        sim.state_events >= 2 * SQUARE_PATCHES.len(),
        "{} state events",
        sim.state_events
    );
    // Co-Simulation (Jacobi) at the archive's step.
    let h = 1.0 / 4096.0;
    let mut sys = ssp.system(&fmus, Interface::CoSimulation).unwrap();
    initialize(&mut sys, 0.0, LAP, Some(1e-6)).unwrap();
    let mut sim = CsSim::new(sys, 0.0);
    let mut rows = vec![sample(&mut sim.sys, 0.0)];
    for k in 1..=n {
        let t = k as f64 * 0.01;
        sim.advance_to(t, h).unwrap();
        assert!(sim.stopped.is_none(), "{:?}", sim.stopped);
        rows.push(sample(&mut sim.sys, t));
    }
    let cs = check_lap("CS 1/4096 s", &rows);
    let gap = me
        .iter()
        .zip(&cs)
        .map(|(a, b)| (a.1 - b.1).hypot(a.2 - b.2))
        .fold(0.0, f64::max);
    eprintln!("largest gap between the ME and CS paths: {gap:.3} m");
    // Measured 0.047 m: Jacobi at 0.24 ms is close to the one integrator.
    assert!(gap < 0.5, "ME and CS paths {gap} m apart");
}

/// fig14.toml's case delta2 = 1 N, its physics unchanged.
fn fig14(stop: f64) -> Scenario {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/fig14.toml");
    let mut sc = Scenario::load(std::path::Path::new(path))
        .unwrap()
        .case(1.0);
    sc.stop_time = stop;
    sc.window_end = stop;
    sc.transient = 0.0;
    sc.lyapunov = false;
    sc.sections = false;
    sc.outputs = Some(
        ["x_G", "y_G", "Phi", "R_A", "R_B", "F_A", "F_B"]
            .iter()
            .map(|s| s.to_string())
            .collect(),
    );
    sc
}

/// Where the first soil force acts (either run), the largest difference of position and
/// radii before it, and of position from then on (rows: t, x_G, y_G, Phi, R_A, R_B, F_A,
/// F_B).
fn compare(a: &[Vec<f64>], b: &[Vec<f64>]) -> (f64, f64, f64) {
    let (mut before, mut after, mut first) = (0.0_f64, 0.0_f64, f64::NAN);
    for (a, b) in a.iter().zip(b) {
        assert_eq!(a[0], b[0]);
        let d = (a[1] - b[1]).hypot(a[2] - b[2]);
        if first.is_nan() && (a[6] != 0.0 || a[7] != 0.0 || b[6] != 0.0 || b[7] != 0.0) {
            first = a[0];
        }
        if first.is_nan() {
            before = before
                .max(d)
                .max((a[4] - b[4]).abs())
                .max((a[5] - b[5]).abs());
        } else {
            after = after.max(d);
        }
    }
    (first, before, after)
}

/// The scenario with the runner's terrain block and with the terrain FMU, both succeeded.
fn both(robot: &Fmu, terrain: &Fmu, sc: &Scenario, opts: RunOptions) -> (master::Run, master::Run) {
    let block = master::run(robot, sc, opts);
    let fmu = master::run_with(robot, Some(terrain), sc, opts);
    assert!(block.failed.is_none(), "{:?}", block.failed);
    assert!(fmu.failed.is_none(), "{:?}", fmu.failed);
    (block, fmu)
}

fn loaded(id: &str) -> Fmu {
    Fmu::load(&folder().join(format!("{id}.fmu"))).unwrap()
}

#[test]
fn a_scenario_with_the_terrain_fmu_is_the_run_with_the_terrain_block() {
    let robot = loaded("OrigamiRobot");
    let terrain = loaded("Terrain");
    // Co-Simulation: both terrains are evaluated at the communication points with the same
    // contact points: the same run bit for bit (10 s: both patches, 86 000 steps).
    let sc = fig14(10.0);
    let opts = RunOptions {
        interface: Interface::CoSimulation,
        ..RunOptions::default()
    };
    let (block, fmu) = both(&robot, &terrain, &sc, opts);
    assert_eq!(block.trajectory.names, fmu.trajectory.names);
    assert_eq!(block.trajectory.rows, fmu.trajectory.rows);
    let forced = fmu.trajectory.rows.iter().filter(|r| r[6] != 0.0).count();
    assert!(forced > 100, "{forced} rows with a soil force on wheel A");
    // Model Exchange: the FMU's event indicators make the master stop at each patch
    // boundary (the block's forces switch inside a step, which the error control absorbs).
    // The runs agree to the integration error until the robot enters patch 1 (t ~ 8 s),
    // then the forced wheels (a chaotic regime) amplify that difference.
    let opts = RunOptions::default();
    let (block, fmu) = both(&robot, &terrain, &sc, opts);
    // The robot's own (its lift-off indicators) in both; the terrain's crossings besides.
    assert!(
        fmu.state_events >= block.state_events + 2,
        "{} state events against {}",
        fmu.state_events,
        block.state_events
    );
    let (first, before, after) = compare(&block.trajectory.rows, &fmu.trajectory.rows);
    // The run's own numerical uncertainty there: the block at a ten times tighter tolerance.
    let tight = master::run(
        &robot,
        &sc,
        RunOptions {
            tol_factor: 0.1,
            ..opts
        },
    );
    assert!(tight.failed.is_none(), "{:?}", tight.failed);
    let (_, _, own) = compare(&block.trajectory.rows, &tight.trajectory.rows);
    eprintln!(
        "ME: first force at t = {first} s; terrain FMU against block: largest difference \
         before it {before:.3e} (position, radii), after it {after:.3} m (position); the \
         block against itself at rtol / 10: {own:.3} m; {} state events ({} with the block)",
        fmu.state_events, block.state_events
    );
    assert!(first > 7.0 && first < 9.0, "first force at {first}");
    assert!(before < 1e-9, "before the patches: {before}");
    assert!(after < 1.0, "on and after the patches: {after} m");
    assert!(
        own > 0.1 * after,
        "the block's own uncertainty {own} m, against {after} m"
    );
}

/// A forcing that acts all the time goes to an FMU's built-in soil force only when the FMU
/// declares its parameters and the inputs F_A, F_B: the robot does, the terrain (whose F_A,
/// F_B are outputs) does not, although it has parameters of the same names.
#[test]
fn only_an_fmu_with_the_soil_force_inputs_takes_the_built_in_forcing() {
    let always = Scenario::parse(
        "name = \"t\"\nstop_time = 1.0\noutput_interval = 0.1\n[forcing]\nwhere = \"always\"\n",
    )
    .unwrap()
    .forcing
    .unwrap();
    let (robot, terrain) = (loaded("OrigamiRobot"), loaded("Terrain"));
    assert!(terrain
        .md
        .variable("delta1")
        .is_ok_and(|v| v.causality == "parameter"));
    assert!(origami_robot::master::run::built_in_forcing(
        &robot, &always
    ));
    assert!(!origami_robot::master::run::built_in_forcing(
        &terrain, &always
    ));
}
