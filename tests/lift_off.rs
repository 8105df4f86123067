//! Loss of contact through the packed robot FMU and the crate's master: the event indicators
//! are the normal forces, a lift-off is located (Model Exchange: the master's state-event
//! location; Co-Simulation: the FMU's own, on its solver's dense output), reported once per
//! run and wheel with its time, or ends the run there with `lift_off = stop`.
use std::path::PathBuf;
use std::sync::OnceLock;

use origami_robot::master::{self, Fmu, Interface, Scenario};

mod common;

fn fmu() -> &'static Fmu {
    static F: OnceLock<Fmu> = OnceLock::new();
    F.get_or_init(|| {
        Fmu::load(&common::packed::pack("fmu-lift-off-test")).unwrap_or_else(|e| panic!("{e}"))
    })
}

/// Fig. 11 (no soil forcing): closing wheel A lifts it off near 2.8 s, and reopening it
/// lifts wheel B near 6.7 s (docs/REPRODUCTION.md §4b). Cut at 8 s.
fn fig11(lift_off: Option<f64>) -> Scenario {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/fig11.toml");
    let mut sc = Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"));
    sc.stop_time = 8.0;
    if let Some(v) = lift_off {
        sc.set_parameter("lift_off", v);
    }
    sc
}

fn run(sc: &Scenario, interface: Interface) -> master::Run {
    common::packed::run_ok(fmu(), sc, interface)
}

/// The time in a message "... at t = <time> s ...".
fn time_in(message: &str) -> f64 {
    let rest = &message[message.find("at t = ").expect("a time") + 7..];
    rest[..rest.find(' ').unwrap()].parse().unwrap()
}

/// The first output interval over which `name` goes from >= 0 to < 0.
fn first_negative(r: &master::Run, name: &str) -> (f64, f64) {
    let t = r.trajectory.column("time").unwrap();
    let n = r.trajectory.column(name).unwrap();
    let k = n
        .iter()
        .position(|&v| v < 0.0)
        .expect("the force turns negative");
    assert!(k > 0 && n[k - 1] >= 0.0);
    (t[k - 1], t[k])
}

/// The two runs' poses and radii agree to `tol` at every output row.
fn same_path(a: &master::Run, b: &master::Run, tol: f64) {
    for name in ["x_G", "y_G", "Phi", "R_A", "R_B"] {
        let (p, q) = (
            a.trajectory.column(name).unwrap(),
            b.trajectory.column(name).unwrap(),
        );
        let gap = p
            .iter()
            .zip(&q)
            .map(|(u, v)| (u - v).abs())
            .fold(0.0, f64::max);
        assert!(gap < tol, "{name}: {gap}");
    }
}

const WARN: f64 = 2.0;
const STOP: f64 = 3.0;
const IGNORE: f64 = 1.0;

#[test]
fn a_lift_off_is_reported_once_per_wheel_at_the_located_crossing() {
    let r = run(&fig11(None), Interface::ModelExchange);
    for (w, window) in [("A", (2.0, 3.5)), ("B", (6.0, 7.5))] {
        let m: Vec<&String> = r
            .messages
            .iter()
            .map(|m| &m.1)
            .filter(|m| m.contains(&format!("wheel {w} would lift off")))
            .collect();
        assert_eq!(m.len(), 1, "one warning for wheel {w}: {:?}", r.messages);
        let t = time_in(m[0]);
        assert!(t > window.0 && t < window.1, "wheel {w} at {t}");
        // The recorded normal force changes sign on the output interval holding that time.
        let (t0, t1) = first_negative(&r, &format!("N_{w}"));
        assert!(
            t0 <= t && t <= t1,
            "N_{w} crosses in [{t0}, {t1}], warned at {t}"
        );
    }
    // Nothing else was reported, and the run went on to the end (the bilateral contact).
    assert_eq!(r.messages.len(), 2, "{:?}", r.messages);
    // Two state events: a wheel's indicator is retired once it warned (N_A and N_B cross
    // zero again later, and would stop the integrator at every crossing).
    assert_eq!(r.state_events, 2);
    let n_a = r.trajectory.column("N_A").unwrap();
    let sign_changes = n_a
        .windows(2)
        .filter(|w| (w[0] > 0.0) != (w[1] > 0.0))
        .count();
    assert!(sign_changes > 2, "N_A changes sign {sign_changes} times");
    assert!(r.stopped.is_none());
    assert_eq!(*r.trajectory.column("time").unwrap().last().unwrap(), 8.0);
}

#[test]
fn lift_off_stop_ends_both_interfaces_where_the_normal_force_is_zero() {
    let warned = run(&fig11(None), Interface::ModelExchange);
    let t_warn = time_in(&warned.messages[0].1);
    let sc = fig11(Some(STOP));
    let me = run(&sc, Interface::ModelExchange);
    let cs = run(&sc, Interface::CoSimulation);
    let mut stops = Vec::new();
    for (r, what) in [(&me, "ME"), (&cs, "CS")] {
        let (t, m) = r
            .stopped
            .clone()
            .unwrap_or_else(|| panic!("{what} did not stop"));
        assert!(m.contains("wheel A lifts off"), "{what}: {m}");
        let time = r.trajectory.column("time").unwrap();
        assert_eq!(
            *time.last().unwrap(),
            t,
            "{what}: the trajectory ends at the stop"
        );
        // Stopped on the crossing: the last row's normal force is zero to the location's
        // resolution (forces of order 1 N change by ~1e3 N/s there).
        let n_a = *r.trajectory.column("N_A").unwrap().last().unwrap();
        assert!(n_a.abs() < 1e-6, "{what}: N_A = {n_a} at the stop");
        stops.push(t);
    }
    // The same trajectory up to the crossing as the warning run (same integrator, same
    // steps), and Co-Simulation's own location agrees to its solver tolerance.
    assert!((stops[0] - t_warn).abs() < 1e-9, "{} vs {t_warn}", stops[0]);
    assert!(
        (stops[1] - stops[0]).abs() < 1e-5,
        "CS {} vs ME {}",
        stops[1],
        stops[0]
    );
}

#[test]
fn co_simulation_warns_at_the_same_time_as_model_exchange() {
    let me = run(&fig11(None), Interface::ModelExchange);
    let cs = run(&fig11(None), Interface::CoSimulation);
    assert_eq!(cs.messages.len(), 2, "{:?}", cs.messages);
    for (a, b) in me.messages.iter().zip(&cs.messages) {
        let (ta, tb) = (time_in(&a.1), time_in(&b.1));
        assert!((ta - tb).abs() < 1e-5, "ME {ta} vs CS {tb}");
    }
}

#[test]
fn lift_off_ignore_is_silent_and_follows_the_same_path() {
    let warn = run(&fig11(Some(WARN)), Interface::ModelExchange);
    let quiet = run(&fig11(Some(IGNORE)), Interface::ModelExchange);
    assert!(quiet.messages.is_empty(), "{:?}", quiet.messages);
    // The located events only restart the integrator: the same solution to its tolerance.
    same_path(&warn, &quiet, 1e-5);
}

#[test]
fn the_event_indicators_are_the_normal_forces() {
    let f = fmu();
    let md = &f.md;
    assert_eq!(md.n_event_indicators, 2);
    for (lift_off, constant) in [(WARN as i32, false), (IGNORE as i32, true)] {
        let i = f.instantiate("z", Interface::ModelExchange).unwrap();
        i.set_number("lift_off", f64::from(lift_off)).unwrap();
        i.set_number("R_A_dot", 0.05).unwrap();
        i.set_number("F_A", 0.3).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let mut z = [0.0; 2];
        i.get_event_indicators(&mut z).unwrap();
        let n = [i.get_number("N_A").unwrap(), i.get_number("N_B").unwrap()];
        if constant {
            assert_eq!(z, [1.0, 1.0]);
        } else {
            assert_eq!(z, n);
            assert!((n[0] - n[1]).abs() > 1e-3, "an asymmetric point: {n:?}");
        }
        // A wrong count is refused, not read past.
        let mut short = [0.0; 1];
        assert!(i.get_event_indicators(&mut short).is_err());
    }
}

/// At rtol 1e-10 the master runs DOP853 and takes the states at the output points from its
/// dense output (its steps never land on them); what a step finds beyond an output point
/// waits until that point is reported. The warnings and the stop fall where the landing
/// DOPRI5 run at the scenario's 1e-8 puts them, and the rows stay on the output grid.
#[test]
fn interpolated_outputs_keep_the_events_where_they_are_and_in_order() {
    let tight = |lift_off: Option<f64>| {
        let mut sc = fig11(lift_off);
        sc.rtol = 1e-10;
        sc.atol = 1e-12;
        sc
    };
    let (coarse, fine) = (
        run(&fig11(None), Interface::ModelExchange),
        run(&tight(None), Interface::ModelExchange),
    );
    assert_eq!(fine.messages.len(), 2, "{:?}", fine.messages);
    for (a, b) in coarse.messages.iter().zip(&fine.messages) {
        let (ta, tb) = (time_in(&a.1), time_in(&b.1));
        assert!((ta - tb).abs() < 1e-6, "DOPRI5 {ta} vs DOP853 {tb}");
    }
    let grid = |r: &master::Run| {
        let t = r.trajectory.column("time").unwrap();
        let dt = fig11(None).output_interval;
        t.iter()
            .enumerate()
            .all(|(k, &tk)| (tk - k as f64 * dt).abs() < 1e-9 * (1.0 + tk))
    };
    assert!(grid(&fine), "every row on the output grid");
    assert_eq!(coarse.trajectory.rows.len(), fine.trajectory.rows.len());
    same_path(&coarse, &fine, 1e-5);
    // The stop: the rows before it on the grid, the last one at the crossing.
    let (coarse, fine) = (
        run(&fig11(Some(STOP)), Interface::ModelExchange),
        run(&tight(Some(STOP)), Interface::ModelExchange),
    );
    let (ta, tb) = (coarse.stopped.unwrap().0, fine.stopped.clone().unwrap().0);
    assert!((ta - tb).abs() < 1e-6, "DOPRI5 {ta} vs DOP853 {tb}");
    let t = fine.trajectory.column("time").unwrap();
    assert_eq!(*t.last().unwrap(), tb);
    let before = &t[..t.len() - 1];
    let dt = fig11(None).output_interval;
    assert_eq!(before.len(), (tb / dt).floor() as usize + 1, "{before:?}");
    assert!(before.windows(2).all(|w| w[0] < w[1]) && before[before.len() - 1] < tb);
    let n_a = *fine.trajectory.column("N_A").unwrap().last().unwrap();
    assert!(n_a.abs() < 1e-6, "N_A = {n_a} at the stop");
}
