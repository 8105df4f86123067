//! The crate's master through the packed robot FMU (its own loader): restarts at breakpoints
//! a few ulps from output instants, thousands of breakpoints, analytic forcing inside the
//! right-hand side against the same forcing as a table, Model Exchange against Co-Simulation,
//! and the loader's reading of the model description against the `fmi` crate's.
use std::path::PathBuf;
use std::sync::OnceLock;

use fmi::traits::FmiImport;
use origami_robot::master::{self, Fmu, Interface, RunOptions, Scenario, Signal, VarType};

mod common;

/// Pack the FMU once per test process into its own folder and load it.
fn fmu_path() -> &'static PathBuf {
    static P: OnceLock<PathBuf> = OnceLock::new();
    P.get_or_init(|| common::packed::pack("fmu-master-test"))
}

fn fmu() -> &'static Fmu {
    static F: OnceLock<Fmu> = OnceLock::new();
    F.get_or_init(|| Fmu::load(fmu_path()).unwrap_or_else(|e| panic!("{e}")))
}

/// A scenario of the speed-driven robot at 2 m/s.
fn scenario(body: &str) -> Scenario {
    let mut sc =
        Scenario::parse(&format!("name = \"t\"\n{body}")).unwrap_or_else(|e| panic!("{e}"));
    sc.set_parameter("drive_mode", 2.0);
    sc.start.push(("v".into(), 2.0));
    sc
}

fn run(sc: &Scenario, interface: Interface) -> master::Run {
    common::packed::run_ok(fmu(), sc, interface)
}

/// The largest difference of one recorded column between two runs on the same output grid.
fn gap(a: &master::Run, b: &master::Run, name: &str) -> f64 {
    let (p, q) = (
        a.trajectory.column(name).unwrap(),
        b.trajectory.column(name).unwrap(),
    );
    assert_eq!(p.len(), q.len(), "{name}: different output grids");
    p.iter()
        .zip(&q)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The case of the one-master issue: a profile corner at 0.018 s and outputs every 0.002 s
/// (9 x 0.002 = 0.018000000000000002): the two instants are one, no sliver step is taken.
#[test]
fn a_breakpoint_a_few_ulps_from_an_output_is_the_same_instant() {
    assert_ne!(9.0 * 0.002, 0.018);
    let sc = scenario(
        "stop_time = 0.05\noutput_interval = 0.002\n[inputs]\nv_ref = 2.0\n\
         [profile]\ntime = [0.0, 0.018, 0.05]\nT_A = [288.0, 288.0, 300.0]\nT_B = [288.0, 288.0, 288.0]\n",
    );
    let r = run(&sc, Interface::ModelExchange);
    let t = r.trajectory.column("time").unwrap();
    assert_eq!(t.len(), 26);
    assert!((t[25] - 0.05).abs() < 1e-15);
    // T_A follows the profile exactly at every output.
    let ta = r.trajectory.column("T_A").unwrap();
    for (ti, v) in t.iter().zip(&ta) {
        let want = if *ti <= 0.018 {
            288.0
        } else {
            288.0 + 12.0 * (ti - 0.018) / 0.032
        };
        assert!((v - want).abs() < 1e-9, "T_A({ti}) = {v}, want {want}");
    }
    // The same in Co-Simulation, where the corner splits a communication step.
    let c = run(&sc, Interface::CoSimulation);
    assert_eq!(c.trajectory.rows.len(), 26);
}

/// A wheel temperature 288 + 20 sin(2 pi t) K given (a) as the analytic term, evaluated
/// inside the right-hand side, and (b) as a table of 4001 points (4000 breakpoints): the
/// radii agree to the table's interpolation error, and the analytic run needs far fewer
/// steps (no restart at every corner).
#[test]
fn analytic_inputs_need_no_restarts_and_agree_with_a_fine_table() {
    let w = 2.0 * std::f64::consts::PI;
    let common = "stop_time = 4.0\noutput_interval = 0.05\n";
    let analytic = scenario(&format!(
        "{common}[inputs]\nv_ref = 2.0\nT_B = 288.0\nT_A = {{ offset = 308.0, sines = [[20.0, {w}, 0.0]] }}\n"
    ));
    let n = 4000;
    let times: Vec<f64> = (0..=n).map(|k| 4.0 * k as f64 / n as f64).collect();
    let mut table = analytic.clone();
    table.set_input(
        "T_A",
        Signal::table(
            times.clone(),
            times.iter().map(|t| 308.0 + 20.0 * (w * t).sin()).collect(),
        )
        .unwrap(),
    );
    assert_eq!(table.breakpoints().len(), n);
    let a = run(&analytic, Interface::ModelExchange);
    let b = run(&table, Interface::ModelExchange);
    // Chord error of the table: 20 K (w h)^2 / 8 with h = 1 ms, 1e-4 K.
    let dt = gap(&a, &b, "T_A");
    assert!(dt < 1e-4, "T_A differs by {dt} K");
    let ra = a.trajectory.column("R_A").unwrap();
    let dr = gap(&a, &b, "R_A");
    let swing =
        ra.iter().fold(f64::MIN, |m, v| m.max(*v)) - ra.iter().fold(f64::MAX, |m, v| m.min(*v));
    assert!(swing > 1e-3, "the temperature moves the wheel: {swing} m");
    assert!(dr < 1e-6, "R_A differs by {dr} m");
    // The table run stops at every corner; the analytic one only where its error control says.
    eprintln!("analytic: {:?}\ntable: {:?}", a.stats, b.stats);
    assert!(b.stats.accepted >= n && a.stats.accepted < b.stats.accepted);
}

/// The paper's forcing (Fig. 25) for 0.1 s, through the inputs F_A, F_B: Model Exchange
/// through the master's DOPRI5 and Co-Simulation through the FMU's own solver (forcing ramped
/// with its slope over 0.1 ms communication steps) agree. Not longer: the forced robot is chaotic, and a difference of
/// 1e-9 m at 0.05 s grows to centimetres by 0.4 s (measured).
#[test]
fn model_exchange_and_co_simulation_agree_on_the_forced_robot() {
    let sc = scenario(
        "stop_time = 0.1\noutput_interval = 0.01\nrtol = 1e-9\natol = 1e-11\n[inputs]\nv_ref = 2.0\n\
         [forcing]\nwhere = \"always\"\ndelta2_A = 0.5\ndelta2_B = 1.5\nvia = \"inputs\"\n",
    );
    let me = run(&sc, Interface::ModelExchange);
    let fa = me.trajectory.column("F_A").unwrap();
    assert!(fa.iter().any(|f| f.abs() > 5.0), "the forcing is applied");
    let me_cs = |h: f64| -> f64 {
        let cs = master::run(
            fmu(),
            &sc,
            RunOptions {
                interface: Interface::CoSimulation,
                communication_step: Some(h),
                ..RunOptions::default()
            },
        );
        assert!(cs.failed.is_none(), "{:?}", cs.failed);
        ["R_A", "R_B", "x", "y"]
            .iter()
            .map(|n| gap(&me, &cs, n))
            .fold(0.0, f64::max)
    };
    // Within a communication step the FMU ramps the forcing linearly: an error of order
    // (omega h)^2, so the gap shrinks 100 times for 10 times shorter steps.
    let (coarse, fine) = (me_cs(1e-4), me_cs(1e-5));
    eprintln!("ME - CS: {coarse:e} m at h = 0.1 ms, {fine:e} m at h = 0.01 ms");
    assert!(fine < 1e-6, "ME and CS differ by {fine} m");
    assert!(coarse / fine > 30.0, "{coarse} -> {fine}: not second order");
}

/// A forcing that acts all the time goes to the robot's built-in soil force (parameters
/// delta1 .. rho), set by the master as a user would set them by hand. In Model Exchange it is
/// the forcing through the inputs F_A, F_B (`via = "inputs"`) bit for bit: the same numbers at
/// the same times, seen in F_A_applied. In Co-Simulation it is exact within every step, where
/// the inputs can only be ramped, so at a 1 ms communication step (a fifth of a period of the
/// 300 rad/s harmonic) it agrees with Model Exchange to the solver's tolerance, the ramped
/// inputs not at all.
#[test]
fn the_built_in_soil_force_is_the_forcing_through_the_inputs() {
    let common = "stop_time = 0.2\noutput_interval = 0.01\nrtol = 1e-9\natol = 1e-11\n\
                  [inputs]\nv_ref = 2.0\n";
    let forcing = "[forcing]\nwhere = \"always\"\ndelta2_A = 0.5\ndelta2_B = 1.5\nrho = 0.3\n";
    let inputs = scenario(&format!("{common}{forcing}via = \"inputs\"\n"));
    let auto = scenario(&format!("{common}{forcing}"));
    assert!(master::run::built_in_forcing(fmu(), &auto.forcing.unwrap()));
    assert!(!master::run::built_in_forcing(
        fmu(),
        &inputs.forcing.unwrap()
    ));
    let mut by_hand = scenario(common);
    for (k, v) in [
        ("delta1", 10.0),
        ("delta2_A", 0.5),
        ("delta2_B", 1.5),
        ("rho", 0.3),
    ] {
        by_hand.set_parameter(k, v);
    }
    let (me_inputs, me_auto, me_by_hand) = (
        run(&inputs, Interface::ModelExchange),
        run(&auto, Interface::ModelExchange),
        run(&by_hand, Interface::ModelExchange),
    );
    let col = |r: &master::Run, n: &str| r.trajectory.column(n).unwrap();
    assert!(
        col(&me_auto, "F_A").iter().all(|f| *f == 0.0),
        "the input F_A stays 0"
    );
    for w in ["A", "B"] {
        let (input, applied) = (format!("F_{w}"), format!("F_{w}_applied"));
        assert_eq!(
            col(&me_inputs, &input),
            col(&me_auto, &applied),
            "{applied}"
        );
        assert_eq!(
            col(&me_inputs, &input),
            col(&me_inputs, &applied),
            "{applied}"
        );
        assert!(
            col(&me_auto, &applied).iter().any(|f| f.abs() > 5.0),
            "{applied}"
        );
    }
    let states = ["R_A", "R_B", "R_A_dot", "R_B_dot", "x", "y", "Phi", "v"];
    for n in states {
        assert_eq!(gap(&me_inputs, &me_auto, n), 0.0, "{n}");
        assert_eq!(gap(&me_by_hand, &me_auto, n), 0.0, "{n}");
    }
    assert_eq!(
        me_inputs.stats.evaluations, me_auto.stats.evaluations,
        "the same steps"
    );
    let forced = gap(
        &me_auto,
        &run(&scenario(common), Interface::ModelExchange),
        "R_A",
    );
    assert!(forced > 1e-5, "the forcing moves the wheel ({forced} m)");
    let cs = |sc: &Scenario, h: f64| {
        let r = master::run(
            fmu(),
            sc,
            RunOptions {
                interface: Interface::CoSimulation,
                communication_step: Some(h),
                ..RunOptions::default()
            },
        );
        assert!(r.failed.is_none(), "{:?}", r.failed);
        states
            .iter()
            .map(|n| gap(&me_auto, &r, n))
            .fold(0.0, f64::max)
    };
    let (ramped, exact) = (cs(&inputs, 1e-3), cs(&auto, 1e-3));
    eprintln!("CS at h = 1 ms against ME: inputs ramped {ramped:e}, built-in {exact:e}");
    // The largest gap is in the rates R_dot (m/s), at the CS solver's tolerance.
    assert!(exact < 1e-4, "built-in forcing in CS: {exact}");
    assert!(ramped > 1e4 * exact, "{ramped} vs {exact}");
    // The forcing and a built-in force set by hand would add up: refused, naming both.
    let mut both = auto.clone();
    both.set_parameter("rho", 0.3);
    let (_, e) = master::run(fmu(), &both, RunOptions::default())
        .failed
        .expect("refused");
    assert!(e.contains("rho") && e.contains("via = \"inputs\""), "{e}");
}

/// The sections of a run sample the state at multiples of the section period.
#[test]
fn poincare_sections_sample_the_trajectory_at_the_period() {
    let sc = scenario(
        "stop_time = 1.0\noutput_interval = 0.01\n[inputs]\nv_ref = 2.0\n\
         [forcing]\nwhere = \"always\"\n[analysis]\ntransient = 0.5\nsection_period = 0.1\n",
    );
    let r = run(&sc, Interface::ModelExchange);
    let t: Vec<f64> = r.sections.iter().map(|s| s.0).collect();
    assert_eq!(t.len(), 6, "{t:?}");
    for (k, ts) in t.iter().enumerate() {
        assert!((ts - (0.5 + 0.1 * k as f64)).abs() < 1e-12, "{t:?}");
    }
    assert_eq!(r.half_sections.len(), 11);
    // A section at an output instant holds the same state as the output row.
    let ra = r.trajectory.column("R_A").unwrap();
    let i_ra = r.state_names.iter().position(|n| n == "R_A").unwrap();
    assert_eq!(r.sections[0].1[i_ra], ra[50]);
}

/// Bad scenarios fail with a message that names the problem, and nothing runs.
#[test]
fn a_scenario_naming_what_the_fmu_lacks_is_refused_by_name() {
    for (body, why) in [
        (
            "stop_time = 1.0\noutput_interval = 0.1\n[inputs]\nT_C = 300.0\n",
            "T_C",
        ),
        (
            "stop_time = 1.0\noutput_interval = 0.1\n[parameters]\nxi = -1.0\n",
            "xi",
        ),
        (
            "stop_time = 1.0\noutput_interval = 0.1\n[inputs]\nT_A = 0.0\n",
            "T_A",
        ),
    ] {
        let r = master::run(fmu(), &scenario(body), RunOptions::default());
        let (_, e) = r.failed.unwrap_or_else(|| panic!("{body}: not refused"));
        assert!(e.contains(why), "{body}: {e}");
    }
}

/// The loader reads the model description as the `fmi` crate (an independent importer)
/// does: the same variables, value references, causalities and state order.
#[test]
fn the_loader_reads_what_the_fmi_crate_reads() {
    let imp: fmi::fmi2::import::Fmi2Import = fmi::import::from_path(fmu_path()).unwrap();
    let theirs = imp.model_description();
    let ours = &fmu().md;
    assert_eq!(ours.guid, theirs.guid);
    let vars = theirs.get_model_variables().collect::<Vec<_>>();
    assert_eq!(ours.variables.len(), vars.len());
    for (a, b) in ours.variables.iter().zip(&vars) {
        assert_eq!(a.name, b.name);
        assert_eq!(a.vr, b.value_reference, "{}", a.name);
        assert_eq!(
            a.causality,
            format!("{:?}", b.causality)
                .to_lowercase()
                .replace("calculatedparameter", "calculatedParameter"),
            "{}",
            a.name
        );
        let real = matches!(b.elem, fmi::fmi2::schema::ScalarVariableElement::Real(_));
        assert_eq!(a.var_type == VarType::Real, real, "{}", a.name);
    }
    assert_eq!(ours.states().len(), theirs.num_states());
    assert_eq!(ours.n_event_indicators, theirs.num_event_indicators());
}

/// The SSP writer's archive read back by the master's SSP reader: components, parameter
/// sets (the waypoints), connections, exposed connectors and stop time as written; then the
/// system run from the archive in Co-Simulation follows the square's first edge and turns.
#[test]
fn an_ssp_archive_reads_back_and_runs() {
    let dir = origami_robot::packaging::default_fmu_dir()
        .expect("target dir")
        .with_file_name("ssp-master-test");
    origami_robot::packaging::build_fmus(&dir).unwrap_or_else(|e| panic!("{e}"));
    let spec = origami_robot::ssp::closed_loop_square();
    let path = origami_robot::ssp::write_ssp(&spec, &dir, &dir).unwrap_or_else(|e| panic!("{e}"));
    let ssp = master::ssp::Ssp::read(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(ssp.name, "ClosedLoopSquare");
    assert_eq!(ssp.stop_time, Some(40.0));
    assert_eq!(ssp.step, Some(spec.step_size));
    let names: Vec<&str> = ssp.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names.len(), 3);
    for n in ["robot", "heater", "controller"] {
        assert!(names.contains(&n), "{names:?}");
    }
    let controller = ssp
        .components
        .iter()
        .find(|c| c.name == "controller")
        .unwrap();
    let p = |k: &str| {
        controller
            .parameters
            .iter()
            .find(|(n, _)| n == k)
            .map(|(_, v)| *v)
    };
    assert_eq!(p("n_wp"), Some(4.0));
    assert_eq!((p("x_wp[2]"), p("y_wp[2]")), (Some(16.0), Some(16.0)));
    let robot = ssp.components.iter().find(|c| c.name == "robot").unwrap();
    assert!(robot.parameters.contains(&("drive_mode".to_string(), 2.0)));
    assert!(ssp
        .connections
        .contains(&("heater.T_A".to_string(), "robot.T_A".to_string())));
    assert!(ssp
        .exposed
        .iter()
        .any(|(from, name)| from == "robot.Phi" && name == "Phi"));
    let fmus = ssp.load_fmus().unwrap();
    let mut sys = ssp.system(&fmus, Interface::CoSimulation).unwrap();
    master::initialize(&mut sys, 0.0, 40.0, Some(1e-6)).unwrap();
    assert_eq!(
        sys.value(0.0, "robot.T_A").unwrap(),
        sys.value(0.0, "heater.T_A").unwrap()
    );
    let mut sim = master::CsSim::new(sys, 0.0);
    sim.advance_to(12.0, 0.01).unwrap();
    let (x, y) = (
        sim.sys.value(12.0, "robot.x_G").unwrap(),
        sim.sys.value(12.0, "robot.y_G").unwrap(),
    );
    assert!(x > 12.0 && y > 2.0, "({x}, {y}) after 12 s");
}

/// A block that outputs 0.01 t N.m (no inputs), and one that echoes its input.
struct Ramp;
impl master::Block for Ramp {
    fn inputs(&self) -> &[&'static str] {
        &[]
    }
    fn outputs(&self) -> &[&'static str] {
        &["y"]
    }
    fn eval(&mut self, t: f64, _u: &[f64], y: &mut [f64]) {
        y[0] = 0.01 * t;
    }
}
struct Echo;
impl master::Block for Echo {
    fn inputs(&self) -> &[&'static str] {
        &["u"]
    }
    fn outputs(&self) -> &[&'static str] {
        &["y"]
    }
    fn eval(&mut self, _t: f64, u: &[f64], y: &mut [f64]) {
        y[0] = u[0];
    }
}

/// Connections are propagated in dependency order, whatever order they were made in: in
/// torque mode the robot's `tau_A_applied` depends on its input `tau_A` (the model
/// description says so), so the echo must see the torque set at this instant, not the last.
#[test]
fn connections_follow_the_output_dependencies() {
    let inst = fmu()
        .instantiate("robot", Interface::ModelExchange)
        .unwrap();
    inst.set_number("drive_mode", 1.0).unwrap();
    let mut sys = master::System::new();
    sys.add_fmu(inst);
    sys.add_block("ramp", Box::new(Ramp));
    sys.add_block("echo", Box::new(Echo));
    // Deliberately listed consumer first.
    sys.connect("robot.tau_A_applied", "echo.u").unwrap();
    sys.connect("echo.y", "robot.F_B").unwrap();
    sys.connect("ramp.y", "robot.tau_A").unwrap();
    sys.order().unwrap();
    master::initialize(&mut sys, 0.0, 1.0, None).unwrap();
    for t in [0.3, 0.7] {
        sys.propagate(t).unwrap();
        assert_eq!(sys.value(t, "robot.tau_A_applied").unwrap(), 0.01 * t);
        assert_eq!(sys.value(t, "echo.y").unwrap(), 0.01 * t, "at {t}");
        assert_eq!(sys.value(t, "robot.F_B").unwrap(), 0.01 * t, "at {t}");
    }
    // A loop through a feedthrough is refused by name.
    let inst = fmu()
        .instantiate("robot", Interface::ModelExchange)
        .unwrap();
    inst.set_number("drive_mode", 1.0).unwrap();
    let mut sys = master::System::new();
    sys.add_fmu(inst);
    sys.add_block("echo", Box::new(Echo));
    sys.connect("robot.tau_A_applied", "echo.u").unwrap();
    sys.connect("echo.y", "robot.tau_A").unwrap();
    let e = sys.order().unwrap_err();
    assert!(
        e.contains("algebraic loop") && e.contains("tau_A_applied"),
        "{e}"
    );
}

/// The instants a signal asks the integrator to stop at: its corners after t0, up to t1.
#[test]
fn signal_breakpoints_are_the_corners_ahead() {
    let sc = scenario(
        "stop_time = 1.0\noutput_interval = 0.1\n[inputs]\nv_ref = 2.0\n\
         tau_A = { steps = [[0.25, 0.001]] }\n\
         [profile]\ntime = [0.0, 0.5, 1.0]\nT_A = [288.0, 300.0, 300.0]\n",
    );
    let sys = master::run::scenario_system(fmu(), &sc, Interface::ModelExchange).unwrap();
    assert_eq!(sys.breakpoints(0.0, 1.0), vec![0.25, 0.5, 1.0]);
    assert_eq!(sys.breakpoints(0.25, 0.9), vec![0.5]);
    assert!(sys.breakpoints(1.0, 2.0).is_empty());
}

/// The spectrum of a stable steady state is the real parts of the Jacobian's eigenvalues:
/// the robot cruising straight at 2 m/s, 288 K, no soil force. And the exponents sum to the
/// mean trace of the Jacobian (Liouville).
#[test]
fn the_spectrum_of_steady_cruising_is_the_real_parts_of_the_eigenvalues() {
    use master::lyapunov::{spectrum, ROBOT_DYNAMIC_STATES};
    let sc = scenario(
        "stop_time = 13.0\noutput_interval = 0.5\nrtol = 1e-10\natol = 1e-12\n[inputs]\nv_ref = 2.0\n\
         [analysis]\ntransient = 5.0\nsection_period = 0.1\n",
    );
    let s = spectrum(fmu(), &sc, &ROBOT_DYNAMIC_STATES).unwrap();
    // The steady state, and the model's exact Jacobian of the dynamic states there.
    let r = run(&sc, Interface::ModelExchange);
    let last = r.trajectory.rows.last().unwrap();
    let col = |n: &str| last[r.trajectory.index(n).unwrap()];
    let states = [
        "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
    ];
    let x: Vec<f64> = states.iter().map(|n| col(n)).collect();
    let robot = origami_robot::model::Robot::new(origami_robot::model::RobotParams {
        drive_mode: origami_robot::model::DriveMode::Speed,
        ..Default::default()
    })
    .unwrap();
    let u = origami_robot::model::Inputs {
        v_ref: 2.0,
        ..Default::default()
    };
    let dynamic = [3usize, 4, 5, 6, 7, 8];
    let j = nalgebra::DMatrix::from_fn(6, 6, |i, k| {
        let mut seed = [0.0; 9];
        seed[dynamic[k]] = 1.0;
        let p = origami_robot::robot_fmu::eval_dual(&robot, &x, &u, &seed, &[0.0; 7]);
        p.dx[dynamic[i]].eps
    });
    let mut re: Vec<f64> = j.complex_eigenvalues().iter().map(|c| c.re).collect();
    re.sort_by(|a, b| b.total_cmp(a));
    // The growth over the second half of the window (the first half aligns the vectors).
    let (e, trace) = s.between(9.0, 13.0).unwrap();
    eprintln!(
        "spectrum {e:?} (whole window {:?})\neigenvalues' real parts {re:?}\ntrace {trace}",
        s.exponents
    );
    // Real eigenvalues one by one; each complex pair by its sum (within a finite window the
    // two exponents of a rotating pair trade growth).
    assert!(
        (e[0] - re[0]).abs() < 1e-3 && (e[5] - re[5]).abs() < 1e-3,
        "{e:?} vs {re:?}"
    );
    for p in [1, 3] {
        assert!((re[p] - re[p + 1]).abs() < 1e-9, "a complex pair: {re:?}");
        let (a, b) = (e[p] + e[p + 1], re[p] + re[p + 1]);
        assert!((a - b).abs() < 1e-3, "pair {p}: {a} vs {b}");
    }
    let sum: f64 = s.exponents.iter().sum();
    assert!(
        (sum - s.trace_mean).abs() < 1e-6 * (1.0 + sum.abs()),
        "sum {sum} vs mean trace {}",
        s.trace_mean
    );
    assert!(
        (trace - j.trace()).abs() < 1e-3 * j.trace().abs(),
        "{trace} {}",
        j.trace()
    );
}

/// Under the paper's forcing on the chaotic calibrated setting (m_G = 0.1 kg, delta2 = 0.5 N,
/// the realisation of scenarios/calibration.toml): the largest exponent of the spectrum
/// agrees with the two-trajectory estimate of the scenario runs within its scatter (a few
/// 1/s), and the spectrum sums to the mean trace.
#[test]
fn the_largest_exponent_agrees_with_the_twin_estimate() {
    use master::lyapunov::{spectrum, ROBOT_DYNAMIC_STATES};
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let sc = Scenario::load(&root.join("scenarios/calibration.toml")).unwrap();
    let s = spectrum(fmu(), &sc, &ROBOT_DYNAMIC_STATES).unwrap();
    let twin = master::run(
        fmu(),
        &sc,
        RunOptions {
            lyapunov: true,
            ..RunOptions::default()
        },
    );
    let l = twin.lyapunov.expect("a twin estimate");
    // The scatter of the twin estimate: the spread of its per-period growth rates over the
    // window's two halves.
    let half = twin.lyap_log.len() / 2;
    let rate = |v: &[(f64, f64)]| {
        v.iter().map(|p| p.1).sum::<f64>() / (v.len() as f64 * sc.section_period)
    };
    let (l1, l2) = (rate(&twin.lyap_log[..half]), rate(&twin.lyap_log[half..]));
    eprintln!(
        "spectrum {:?} (trace {}), twin {l} (halves {l1}, {l2})",
        s.exponents, s.trace_mean
    );
    assert!(l > 10.0, "the realisation is chaotic: {l}");
    let scatter = (l1 - l2).abs().max(2.0);
    assert!(
        (s.exponents[0] - l).abs() < 2.0 * scatter,
        "spectrum {} vs twin {l} +- {scatter}",
        s.exponents[0]
    );
    let sum: f64 = s.exponents.iter().sum();
    assert!(
        (sum - s.trace_mean).abs() < 1e-6 * (1.0 + sum.abs()),
        "sum {sum} vs mean trace {}",
        s.trace_mean
    );
    assert!(s.exponents.windows(2).all(|w| w[0] >= w[1]));
    assert!(sum < 0.0, "the forced robot is dissipative: {sum}");
}

/// The FMU's contact outputs (computed only when requested): N_A, N_B and F_lat equal the
/// model's KKT multipliers at the FMU's own state; their directional derivatives are exact
/// (against central differences of the outputs); contact_ok follows the sign of the normal
/// forces; and under the paper's forcing a wheel pulls within the first 0.2 s.
#[test]
fn the_fmu_reports_the_contact_forces() {
    let sc = scenario(
        "stop_time = 0.2\noutput_interval = 0.002\n[inputs]\nv_ref = 2.0\n\
         [forcing]\nwhere = \"always\"\ndelta2_A = 0.5\ndelta2_B = 1.5\n",
    );
    let r = run(&sc, Interface::ModelExchange);
    let col = |n: &str| r.trajectory.column(n).unwrap();
    let (na, nb, ok) = (col("N_A"), col("N_B"), col("contact_ok"));
    for k in 0..na.len() {
        assert_eq!(
            ok[k],
            f64::from(u8::from(na[k] >= 0.0 && nb[k] >= 0.0)),
            "row {k}"
        );
    }
    assert!(
        ok.contains(&0.0) && ok[0] == 1.0,
        "the forcing lifts a wheel"
    );
    // The values against the KKT reference at one recorded state.
    let robot = origami_robot::model::Robot::new(origami_robot::model::RobotParams {
        drive_mode: origami_robot::model::DriveMode::Speed,
        ..Default::default()
    })
    .unwrap();
    let k = 37;
    let row = &r.trajectory.rows[k];
    let get = |n: &str| row[r.trajectory.index(n).unwrap()];
    let states = [
        "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
    ];
    let x: [f64; 9] = std::array::from_fn(|i| get(states[i]));
    let u = origami_robot::model::Inputs {
        t_a: get("T_A"),
        t_b: get("T_B"),
        tau_a: 0.0,
        tau_b: 0.0,
        f_a: get("F_A_applied"),
        f_b: get("F_B_applied"),
        v_ref: get("v_ref"),
    };
    let mut dx = [0.0; 9];
    let d = robot.derivatives(&x, &u, &mut dx).unwrap();
    let (f, _) =
        origami_robot::model::Lagrange8::new(&robot).contact_forces(&x, &u, [d.tau_a, d.tau_b]);
    for (a, b, n) in [
        (f.n_a, get("N_A"), "N_A"),
        (f.n_b, get("N_B"), "N_B"),
        (f.f_lat, get("F_lat"), "F_lat"),
    ] {
        assert!(
            (a - b).abs() < 1e-8 * (1.0 + a.abs()),
            "{n}: KKT {a} vs FMU {b}"
        );
    }
    // Directional derivatives along R_A_dot and F_A against central differences.
    let inst = fmu()
        .instantiate("probe", Interface::ModelExchange)
        .unwrap();
    inst.set_number("drive_mode", 2.0).unwrap();
    for (n, v) in [("v_ref", u.v_ref), ("F_A", u.f_a), ("F_B", u.f_b)] {
        inst.set_number(n, v).unwrap();
    }
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.event_iteration().unwrap();
    inst.enter_continuous_time_mode().unwrap();
    let md = &fmu().md;
    let vr = |n: &str| md.real_vr(n).unwrap();
    let outs = [vr("N_A"), vr("N_B"), vr("F_lat")];
    let value = |x: &[f64; 9], f_a: f64| -> [f64; 3] {
        inst.set_continuous_states(x).unwrap();
        inst.set_real(&[vr("F_A")], &[f_a]).unwrap();
        let mut o = [0.0; 3];
        inst.get_real(&outs, &mut o).unwrap();
        o
    };
    for (known, step) in [("R_A_dot", 1e-4), ("F_A", 1e-3)] {
        let mut dd = [0.0; 3];
        value(&x, u.f_a);
        inst.get_directional_derivative(&outs, &[vr(known)], &[1.0], &mut dd)
            .unwrap();
        let (mut xp, mut xm) = (x, x);
        let (mut fp, mut fm) = (u.f_a, u.f_a);
        if known == "F_A" {
            fp += step;
            fm -= step;
        } else {
            xp[7] += step;
            xm[7] -= step;
        }
        let (p, m) = (value(&xp, fp), value(&xm, fm));
        for i in 0..3 {
            let fd = (p[i] - m[i]) / (2.0 * step);
            assert!(
                (dd[i] - fd).abs() < 1e-5 * (1.0 + fd.abs()),
                "d{}/d{known}: exact {} vs {fd}",
                ["N_A", "N_B", "F_lat"][i],
                dd[i]
            );
        }
    }
}

/// An SSP archive whose component or parameter file points outside the archive is refused.
#[test]
fn an_ssp_pointing_outside_its_archive_is_refused() {
    use std::io::Write;
    let dir = tempfile::tempdir().unwrap();
    for (source, ssv, why) in [
        ("../x.fmu", "", "inside the archive"),
        ("/abs/x.fmu", "", "inside the archive"),
        ("C:x.fmu", "", "inside the archive"),
        ("resources/x.fmu", "../p.ssv", "parameter file"),
    ] {
        let binding = if ssv.is_empty() {
            String::new()
        } else {
            format!("<ssd:ParameterBindings><ssd:ParameterBinding source=\"{ssv}\"/></ssd:ParameterBindings>")
        };
        let ssd = format!(
            "<?xml version=\"1.0\"?>\n<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" version=\"1.0\" name=\"s\">\
             <ssd:System name=\"s\"><ssd:Elements><ssd:Component name=\"c\" source=\"{source}\">{binding}</ssd:Component></ssd:Elements></ssd:System>\
             </ssd:SystemStructureDescription>"
        );
        let path = dir.path().join("t.ssp");
        let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
        z.start_file(
            "SystemStructure.ssd",
            zip::write::SimpleFileOptions::default(),
        )
        .unwrap();
        z.write_all(ssd.as_bytes()).unwrap();
        z.finish().unwrap();
        let e = master::ssp::Ssp::read(&path).unwrap_err();
        assert!(e.contains(why), "{source} {ssv}: {e}");
    }
}

/// The master sets a driven input only when its value changed (a constant one once, at the
/// start): every value the signals give still reaches the FMU, after a change, after a
/// return to an earlier value and at a repeated instant; a refused value is still an error.
#[test]
fn driven_inputs_reach_the_fmu_whenever_their_value_changes() {
    use origami_robot::master::run::{scenario_system, COMPONENT};
    let sc = scenario(
        "stop_time = 1.0\noutput_interval = 0.5\n[inputs]\nv_ref = 2.0\n\
         T_A = { offset = 288.0, steps = [[0.5, 72.0], [0.8, -72.0]] }\n\
         T_B = { offset = 288.0, steps = [[0.3, -400.0], [0.4, 400.0]] }\n",
    );
    let mut sys = scenario_system(fmu(), &sc, Interface::ModelExchange).unwrap();
    master::initialize(&mut sys, 0.0, 1.0, None).unwrap();
    let value = |sys: &mut master::System, t: f64, v: &str| {
        sys.value(t, &format!("{COMPONENT}.{v}")).unwrap()
    };
    for (t, t_a) in [
        (0.1, 288.0),
        (0.6, 360.0),
        (0.9, 288.0),
        (0.7, 360.0),
        (0.7, 360.0),
    ] {
        sys.apply_signals(t).unwrap();
        assert_eq!(value(&mut sys, t, "T_A"), t_a, "T_A at t = {t}");
        assert_eq!(value(&mut sys, t, "T_B"), 288.0, "T_B at t = {t}");
        assert_eq!(value(&mut sys, t, "v_ref"), 2.0);
    }
    // T_B = -112 K is refused (the FMU is then in its Error state, and keeps 288 K).
    let e = sys.apply_signals(0.35).unwrap_err();
    assert!(format!("{e:?}").contains("T_B = -112"), "{e:?}");
    assert_eq!(value(&mut sys, 0.35, "T_B"), 288.0);
    // The only driven input changes: every value it takes is set.
    let sc = scenario(
        "stop_time = 1.0\noutput_interval = 0.5\n[inputs]\n\
         T_A = { offset = 288.0, steps = [[0.5, 72.0], [0.8, -72.0]] }\n",
    );
    let mut sys = scenario_system(fmu(), &sc, Interface::ModelExchange).unwrap();
    master::initialize(&mut sys, 0.0, 1.0, None).unwrap();
    for (t, t_a) in [(0.1, 288.0), (0.6, 360.0), (0.9, 288.0), (0.7, 360.0)] {
        sys.apply_signals(t).unwrap();
        assert_eq!(value(&mut sys, t, "T_A"), t_a, "T_A alone at t = {t}");
    }
}
