//! Closed loop in pure Rust: the robot (speed-driven at 2 m/s) + the SMA heater, one
//! Dormand-Prince integration of the combined state (robot 9 + heater 2), and the steering
//! controller sampled every T_s with its currents held in between.
use num_dual::Dual64;
use origami_robot::heater::{Heater, HeaterInputs, HeaterParams};
use origami_robot::integrate::{Dopri5, EvalError, Options, System};
use origami_robot::model::{idx, DriveMode, Inputs, Robot, RobotParams, NX};
use origami_robot::steering::{Mode, Steering, SteeringInputs, SteeringParams};

const NY: usize = NX + 2;
const T_AMB: f64 = 288.0;
const V_REF: f64 = 2.0;

/// Robot + heater with the heater currents held constant (set between samples).
struct Plant {
    robot: Robot,
    heater: Heater,
    current: [f64; 2],
    /// A soil force's knock, as the `simulate` loop applies it: at the first sample at or
    /// after this time [s], both wheels are put at rest on their smallest stable equilibrium
    /// at their temperature (the branch below the closed one, docs/STEERING.md §2).
    knock: Option<f64>,
}

impl Plant {
    fn new() -> Plant {
        Plant::with(HeaterParams::default())
    }

    fn with(hp: HeaterParams) -> Plant {
        let robot = Robot::new(RobotParams {
            drive_mode: DriveMode::Speed,
            ..RobotParams::default()
        })
        .unwrap();
        Plant {
            robot,
            heater: Heater::new(hp).unwrap(),
            current: [0.0; 2],
            knock: None,
        }
    }

    fn robot_inputs(y: &[f64]) -> Inputs<f64> {
        Inputs {
            t_a: y[NX],
            t_b: y[NX + 1],
            v_ref: V_REF,
            ..Inputs::default()
        }
    }

    /// Heater inputs from the robot state: u = L1 - L1_0 with L1 from the robot's outputs,
    /// and u_dot = (dL1/dR) R_dot through Eq. 5 (a test checks it against dual numbers).
    fn heater_inputs(&self, x: &[f64; NX], l1: [f64; 2]) -> HeaterInputs {
        let l1_r = self.robot.wheel().l1_r;
        HeaterInputs {
            i_a: self.current[0],
            i_b: self.current[1],
            t_amb: T_AMB,
            v: x[idx::V],
            u_a: self.heater.extension(l1[0]),
            u_a_dot: l1_r * x[idx::R_A_DOT],
            u_b: self.heater.extension(l1[1]),
            u_b_dot: l1_r * x[idx::R_B_DOT],
        }
    }

    /// (x_G, y_G) and the SMA lengths at a state.
    fn pose(&self, y: &[f64]) -> ([f64; 2], [f64; 2]) {
        let x: [f64; NX] = y[..NX].try_into().unwrap();
        let u = Plant::robot_inputs(y);
        let o = self.robot.outputs(&x, &u).unwrap();
        ([o.g[0], o.g[1]], [o.l1_a, o.l1_b])
    }
}

impl System for Plant {
    fn derivatives(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), EvalError> {
        let x: [f64; NX] = y[..NX].try_into().unwrap();
        let u = Plant::robot_inputs(y);
        let mut dx = [0.0; NX];
        let d = self
            .robot
            .derivatives(&x, &u, &mut dx)
            .map_err(|e| EvalError::Discard(e.to_string()))?;
        let o = self.robot.outputs_with(&x, &u, &d);
        let hu = self.heater_inputs(&x, [o.l1_a, o.l1_b]);
        let mut dth = [0.0; 2];
        self.heater
            .derivatives(&[y[NX], y[NX + 1]], &hu, &mut dth)
            .map_err(|e| EvalError::Discard(e.to_string()))?;
        dy[..NX].copy_from_slice(&dx);
        dy[NX] = dth[0];
        dy[NX + 1] = dth[1];
        Ok(())
    }
}

/// What a closed-loop run leaves behind.
struct Run {
    /// Per sample: t, x_G, y_G, Phi, T_A, T_B, I_A, I_B, R_A, R_B.
    trace: Vec<[f64; 10]>,
    /// Smallest distance of G to each waypoint from the sample it became the target on.
    min_dist: Vec<f64>,
    /// Sample at which the controller moved past each waypoint (None if never).
    reached_at: Vec<Option<f64>>,
    t_max_seen: f64,
    i_max_seen: f64,
    last: origami_robot::steering::SteeringOutputs,
    unreachable_at: Option<f64>,
    too_low_at: Option<f64>,
    done_at: Option<f64>,
    guard_samples: usize,
}

fn simulate(plant: &mut Plant, sp: SteeringParams, t_end: f64) -> Run {
    let mut ctrl = Steering::new(sp).unwrap();
    let mut y = [0.0; NY];
    let x0 = plant.robot.default_state().unwrap();
    y[..NX].copy_from_slice(&x0);
    y[idx::V] = V_REF;
    y[NX] = T_AMB;
    y[NX + 1] = T_AMB;
    let n_wp = sp.n_wp;
    let mut run = Run {
        trace: Vec::new(),
        min_dist: vec![f64::INFINITY; n_wp],
        reached_at: vec![None; n_wp],
        t_max_seen: 0.0,
        i_max_seen: 0.0,
        last: ctrl
            .clone()
            .sample(&SteeringInputs {
                x_g: 0.0,
                y_g: 0.0,
                phi: 0.0,
                t_a: T_AMB,
                t_b: T_AMB,
            })
            .unwrap(),
        unreachable_at: None,
        too_low_at: None,
        done_at: None,
        guard_samples: 0,
    };
    let opts = Options {
        rtol: 1e-9,
        atol: 1e-11,
        h_max: sp.t_s,
        ..Options::default()
    };
    let mut h_init = 1e-4;
    let n = (t_end / sp.t_s).round() as u64;
    for k in 0..n {
        let t0 = k as f64 * sp.t_s;
        if plant.knock.is_some_and(|t| t0 >= t) {
            plant.knock = None;
            for (r, rd, t) in [
                (idx::R_A, idx::R_A_DOT, y[NX]),
                (idx::R_B, idx::R_B_DOT, y[NX + 1]),
            ] {
                let equilibria = plant.robot.symmetric_equilibria(t);
                let smallest = equilibria
                    .iter()
                    .rev()
                    .find(|e| e.1)
                    .expect("a stable equilibrium");
                y[r] = smallest.0;
                y[rd] = 0.0;
            }
        }
        let (g, _) = plant.pose(&y);
        let out = ctrl
            .sample(&SteeringInputs {
                x_g: g[0],
                y_g: g[1],
                phi: y[idx::PHI],
                t_a: y[NX],
                t_b: y[NX + 1],
            })
            .unwrap();
        plant.current = [out.i_a, out.i_b];
        run.i_max_seen = run.i_max_seen.max(out.i_a).max(out.i_b);
        run.guard_samples += out.guard as usize;
        if out.unreachable && run.unreachable_at.is_none() {
            run.unreachable_at = Some(t0);
        }
        if out.current_too_low && run.too_low_at.is_none() {
            run.too_low_at = Some(t0);
        }
        if out.mode == Mode::Done && run.done_at.is_none() {
            run.done_at = Some(t0);
        }
        for w in 0..n_wp {
            // Only once the waypoint has been the target (the square ends where it starts).
            if out.waypoint >= w {
                let d = (g[0] - sp.x_wp[w]).hypot(g[1] - sp.y_wp[w]);
                run.min_dist[w] = run.min_dist[w].min(d);
            }
            if out.waypoint > w && run.reached_at[w].is_none() {
                run.reached_at[w] = Some(t0);
            }
        }
        run.trace.push([
            t0,
            g[0],
            g[1],
            y[idx::PHI],
            y[NX],
            y[NX + 1],
            out.i_a,
            out.i_b,
            y[idx::R_A],
            y[idx::R_B],
        ]);
        if std::env::var("TRACE").is_ok()
            && (out.mode != run.last.mode
                || out.phase_a != run.last.phase_a
                || out.phase_b != run.last.phase_b
                || out.waypoint != run.last.waypoint)
        {
            eprintln!("t={t0:6.2} G=({:6.2},{:6.2}) Phi={:6.3} wp={} mode={:?} e={:6.3} ep={:6.3} w={:6.3} ph=({:?},{:?}) T=({:.1},{:.1})",
                g[0], g[1], y[idx::PHI], out.waypoint, out.mode, out.heading_error, out.predicted_error, out.yaw_rate, out.phase_a, out.phase_b, y[NX], y[NX+1]);
        }
        run.last = out;
        // A fresh integrator per sample: the held currents jump at the sample instants, so
        // the first-same-as-last stage of the previous interval is stale.
        let mut ig = Dopri5::new(NY, Options { h_init, ..opts });
        let mut t = t0;
        ig.integrate_to(plant, &mut t, &mut y, t0 + sp.t_s)
            .unwrap_or_else(|e| panic!("integration failed: {e}"));
        h_init = (sp.t_s / ig.stats.accepted.max(1) as f64).min(sp.t_s);
        run.t_max_seen = run.t_max_seen.max(y[NX]).max(y[NX + 1]);
    }
    run
}

fn report(name: &str, sp: &SteeringParams, run: &Run) {
    eprintln!("--- {name}");
    for w in 0..sp.n_wp {
        eprintln!(
            "  waypoint {w} ({:.1}, {:.1}): closest {:.3} m, passed at {:?} s",
            sp.x_wp[w], sp.y_wp[w], run.min_dist[w], run.reached_at[w]
        );
    }
    eprintln!(
        "  max T = {:.2} K, max I = {:.2} A, done at {:?} s, unreachable at {:?} s, \
         current too low at {:?} s, guard samples {}",
        run.t_max_seen,
        run.i_max_seen,
        run.done_at,
        run.unreachable_at,
        run.too_low_at,
        run.guard_samples
    );
}

/// The checks shared by the path tests: every waypoint passed within the stated distance
/// (r_pass), none skipped, the run finished, T below T_max, I within the limit.
fn check_path(name: &str, sp: SteeringParams, t_end: f64) -> Run {
    let mut plant = Plant::new();
    let run = simulate(&mut plant, sp, t_end);
    report(name, &sp, &run);
    for w in 0..sp.n_wp {
        assert!(
            run.min_dist[w] <= sp.r_pass,
            "{name}: waypoint {w} missed by {:.3} m",
            run.min_dist[w]
        );
    }
    assert!(run.done_at.is_some(), "{name}: not finished in {t_end} s");
    assert_eq!(run.last.n_unreachable, 0, "{name}: a waypoint was skipped");
    assert!(!run.last.current_too_low);
    assert!(
        run.t_max_seen < sp.t_max,
        "{name}: T reached {}",
        run.t_max_seen
    );
    assert!(run.i_max_seen <= sp.i_max);
    // Steering really happened: both heaters closed a wheel at some point.
    assert!(
        run.trace.iter().any(|r| r[4] > sp.t_close) || run.trace.iter().any(|r| r[5] > sp.t_close)
    );
    run
}

/// Heating A (left) closes it and turns the robot left (counter-clockwise), heating B turns
/// it right; measured turning radius with one wheel closed. Also: the heater's u_dot from the
/// chain rule through Eq. 5 equals the dual-number time derivative of the robot's L1 output.
#[test]
fn heating_a_wheel_turns_towards_it() {
    let mut plant = Plant::new();
    let mut results = Vec::new();
    for wheel in 0..2 {
        plant.current = [0.0; 2];
        plant.current[wheel] = 10.0;
        let mut y = [0.0; NY];
        y[..NX].copy_from_slice(&plant.robot.default_state().unwrap());
        y[idx::V] = V_REF;
        y[NX] = T_AMB;
        y[NX + 1] = T_AMB;
        let mut ig = Dopri5::new(NY, Options::default());
        let mut t = 0.0;
        // Heat until the wheel has closed, then hold it hot with a smaller current.
        ig.integrate_to(&mut plant, &mut t, &mut y, 2.5).unwrap();
        plant.current[wheel] = 4.5;
        let mut ig = Dopri5::new(NY, Options::default());
        ig.integrate_to(&mut plant, &mut t, &mut y, 8.0).unwrap();
        let x: [f64; NX] = y[..NX].try_into().unwrap();
        let radius = x[idx::V] / x[idx::PHI_DOT];
        eprintln!(
            "wheel {} hot: T = {:.1} K, R_A = {:.4}, R_B = {:.4} m, Phi_dot = {:.3} rad/s, \
             turning radius {:.2} m, Phi(8 s) = {:.2} rad",
            ["A", "B"][wheel],
            y[NX + wheel],
            x[idx::R_A],
            x[idx::R_B],
            x[idx::PHI_DOT],
            radius,
            x[idx::PHI]
        );
        results.push((x[idx::PHI], x[idx::PHI_DOT], radius, x[idx::Y]));
        // The chain rule u_dot = (dL1/dR) R_dot against the dual number R + eps R_dot.
        let u = Plant::robot_inputs(&y);
        let mut dx = [0.0; NX];
        plant.robot.derivatives(&x, &u, &mut dx).unwrap();
        let xd: [Dual64; NX] = std::array::from_fn(|i| Dual64::new(x[i], dx[i]));
        let ud = u.map(Dual64::from);
        let mut dxd = [Dual64::from(0.0); NX];
        let d = plant.robot.derivatives_unchecked(&xd, &ud, &mut dxd);
        let o = plant.robot.outputs_with(&xd, &ud, &d);
        let hu = plant.heater_inputs(&x, [o.l1_a.re, o.l1_b.re]);
        assert!((hu.u_a_dot - o.l1_a.eps).abs() < 1e-14 * (1.0 + o.l1_a.eps.abs()));
        assert!((hu.u_b_dot - o.l1_b.eps).abs() < 1e-14 * (1.0 + o.l1_b.eps.abs()));
        assert_eq!(hu.u_a, o.l1_a.re - HeaterParams::default().spring.l1_0);
    }
    let (a, b) = (results[0], results[1]);
    assert!(
        a.0 > 1.0 && a.1 > 0.5 && a.3 > 0.0,
        "heating A must turn left: {a:?}"
    );
    assert!(
        b.0 < -1.0 && b.1 < -0.5 && b.3 < 0.0,
        "heating B must turn right: {b:?}"
    );
    assert!(
        (a.2 + b.2).abs() < 1e-6 * a.2.abs(),
        "mirror: {} vs {}",
        a.2,
        b.2
    );
    assert!(a.2 > 2.0 && a.2 < 3.5, "turning radius {}", a.2);
}

/// One lap of the default 16 m square at 2 m/s.
#[test]
fn square_lap_reaches_every_waypoint() {
    let sp = SteeringParams::default();
    let run = check_path("square 16 m", sp, 45.0);
    eprintln!("  lap time {:.2} s", run.done_at.unwrap());
}

/// Both wheels knocked from the open branch at t_ready to the branch below the closed one
/// (as a soil patch did in `tests/terrain_system.rs`'s lap at some steps), on the first,
/// second or third side of the square. Straight driving cannot show it; the next turn goes
/// the wrong way, the yaw check takes both wheels as knocked within t_wrong_way, and they
/// are heated closed (cooling alone would leave a wheel on that branch, which persists down
/// to ambient). A knock costs at most one waypoint: the lap finishes, every other waypoint
/// within r_pass. Measured (and without the knocked phase and t_wrong_way: 2 of 4 waypoints
/// and 2 skipped for the knocks on the first side and at 12 s).
#[test]
fn a_knock_below_the_closed_branch_costs_at_most_one_waypoint() {
    let sp = SteeringParams::default();
    for tk in [4.0, 6.0, 12.0, 14.0, 22.0, 26.0] {
        let mut plant = Plant::new();
        plant.knock = Some(tk);
        let run = simulate(&mut plant, sp, 90.0);
        let within = run.min_dist.iter().filter(|d| **d <= sp.r_pass).count();
        eprintln!(
            "knock at {tk} s: {within} of 4 waypoints within r_pass, {} skipped, done at {:?} s, \
             closest {:.2?} m",
            run.last.n_unreachable, run.done_at, run.min_dist
        );
        // The knock happened: some wheel was below the closed branch's saddle (0.10 m).
        assert!(
            run.trace.iter().any(|r| r[8].min(r[9]) < 0.1),
            "knock at {tk} s: no wheel below the closed branch"
        );
        assert!(run.done_at.is_some(), "knock at {tk} s: not finished");
        assert!(
            run.last.n_unreachable <= 1,
            "knock at {tk} s: {} skipped",
            run.last.n_unreachable
        );
        assert!(
            within >= 3,
            "knock at {tk} s: {within} of 4 waypoints within r_pass"
        );
        // Afterwards both wheels reopened: some sample 10 s or more after the knock has both
        // on the open branch.
        assert!(
            run.trace
                .iter()
                .any(|r| r[0] > tk + 10.0 && r[8].min(r[9]) > 0.13),
            "knock at {tk} s: the wheels never reopened"
        );
        assert!(run.t_max_seen < sp.t_max && run.i_max_seen <= sp.i_max);
    }
}

fn slalom() -> Vec<(f64, f64)> {
    (1..=6)
        .map(|k| (24.0 * k as f64, if k % 2 == 1 { 5.0 } else { -5.0 }))
        .collect()
}

/// A slalom through six gates 24 m apart, 5 m either side of the x axis.
#[test]
fn slalom_reaches_every_gate() {
    let sp = SteeringParams::default().with_waypoints(&slalom()).unwrap();
    let run = check_path("slalom", sp, 100.0);
    eprintln!("  run time {:.2} s", run.done_at.unwrap());
}

/// Mirrored waypoints (y -> -y) give the mirrored path: y -> -y, Phi -> -Phi, and the two
/// wheels' temperatures and currents swapped.
#[test]
fn mirrored_waypoints_mirror_the_path() {
    let sp = SteeringParams::default();
    let mirrored: Vec<(f64, f64)> = (0..sp.n_wp).map(|k| (sp.x_wp[k], -sp.y_wp[k])).collect();
    let spm = sp.with_waypoints(&mirrored).unwrap();
    let a = simulate(&mut Plant::new(), sp, 40.0);
    let b = simulate(&mut Plant::new(), spm, 40.0);
    let mut worst = [0.0f64; 4];
    for (ra, rb) in a.trace.iter().zip(&b.trace) {
        worst[0] = worst[0]
            .max((ra[1] - rb[1]).abs())
            .max((ra[2] + rb[2]).abs());
        worst[1] = worst[1].max((ra[3] + rb[3]).abs());
        worst[2] = worst[2]
            .max((ra[4] - rb[5]).abs())
            .max((ra[5] - rb[4]).abs());
        worst[3] = worst[3]
            .max((ra[6] - rb[7]).abs())
            .max((ra[7] - rb[6]).abs());
    }
    eprintln!(
        "mirror: max |position| {:e} m, |Phi| {:e} rad, |T| {:e} K, |I| {:e} A over {} samples",
        worst[0],
        worst[1],
        worst[2],
        worst[3],
        a.trace.len()
    );
    assert_eq!(a.trace.len(), b.trace.len());
    assert!(worst[0] < 1e-6 && worst[1] < 1e-7 && worst[2] < 1e-6 && worst[3] < 1e-5);
    // The path did turn (the test is not about a straight line).
    assert!(a.trace.iter().any(|r| r[3] > 3.0));
}

/// A waypoint inside the turning circle (1 m ahead, 2.6 m to the left: the left circle has
/// its centre about 2.7 m to the left) cannot be reached: the controller flags it, skips it
/// and reaches the next one; temperatures and currents stay within their limits.
#[test]
fn unreachable_waypoint_is_flagged_and_skipped() {
    let sp = SteeringParams::default()
        .with_waypoints(&[(1.0, 2.6), (25.0, 0.0)])
        .unwrap();
    let mut plant = Plant::new();
    let run = simulate(&mut plant, sp, 70.0);
    report("unreachable", &sp, &run);
    dump("unreachable", &run);
    let t_flag = run
        .unreachable_at
        .expect("the unreachable waypoint must be flagged");
    assert!(t_flag < 30.0, "flagged only at {t_flag} s");
    let closest = run
        .trace
        .iter()
        .filter(|r| r[0] < t_flag)
        .map(|r| (r[1] - 1.0).hypot(r[2] - 2.6))
        .fold(f64::INFINITY, f64::min);
    eprintln!("  closest approach before the flag {closest:.3} m");
    assert!(closest > sp.r_accept, "it was reachable after all");
    assert_eq!(run.last.n_unreachable, 1);
    assert!(run.last.unreachable);
    assert!(
        run.min_dist[1] <= sp.r_pass,
        "next waypoint missed by {}",
        run.min_dist[1]
    );
    assert!(run.done_at.is_some());
    assert!(run.t_max_seen < sp.t_max && run.i_max_seen <= sp.i_max);
    for r in &run.trace {
        assert!(r.iter().all(|v| v.is_finite()));
    }
}

/// With I_max = 2 A the hot steady state at 2 m/s is about 297 K, far below the 343.5 K that
/// closes a wheel: the controller says so, switches both currents off and stays there.
#[test]
fn too_low_current_limit_is_flagged() {
    let sp = SteeringParams {
        i_max: 2.0,
        ..SteeringParams::default()
    }
    .with_waypoints(&[(0.0, 10.0), (10.0, 10.0)])
    .unwrap();
    let mut plant = Plant::new();
    let g = plant.heater.film_coefficient(V_REF) * plant.heater.surface();
    let t_ss = T_AMB + 4.0 * plant.heater.resistance(300.0) / g;
    let run = simulate(&mut plant, sp, 30.0);
    report("I_max = 2 A", &sp, &run);
    eprintln!("  hot steady state at I_max: {t_ss:.1} K");
    assert!(t_ss < sp.t_close);
    let t_flag = run
        .too_low_at
        .expect("the low current limit must be flagged");
    assert!(t_flag < 15.0, "flagged only at {t_flag} s");
    assert!(run.last.current_too_low && run.last.mode == Mode::Fault);
    // After the flag: no current, temperatures fall back towards ambient, nothing diverges.
    for r in run.trace.iter().filter(|r| r[0] > t_flag) {
        assert_eq!((r[6], r[7]), (0.0, 0.0));
    }
    let last = run.trace.last().unwrap();
    assert!(last[4] < t_ss && last[5] < t_ss && run.t_max_seen < t_ss + 1.0);
    assert!(run.trace.iter().all(|r| r.iter().all(|v| v.is_finite())));
}

/// With STEERING_CSV_DIR set, write a run's trace (t, x_G, y_G, Phi, T_A, T_B, I_A, I_B,
/// R_A, R_B per sample) there as NAME.csv, for plots.
fn dump(name: &str, run: &Run) {
    let Ok(dir) = std::env::var("STEERING_CSV_DIR") else {
        return;
    };
    let mut out = String::from("t,x_G,y_G,Phi,T_A,T_B,I_A,I_B,R_A,R_B\n");
    for r in &run.trace {
        let line: Vec<String> = r.iter().map(|v| format!("{v}")).collect();
        out.push_str(&line.join(","));
        out.push('\n');
    }
    std::fs::write(format!("{dir}/{name}.csv"), out).unwrap();
}

fn inputs(t_a: f64, t_b: f64) -> SteeringInputs {
    SteeringInputs {
        x_g: 0.0,
        y_g: 0.0,
        phi: 0.0,
        t_a,
        t_b,
    }
}

/// The T_max guard cuts the current whatever the loop asks. With a weak proportional and a
/// strong integral term the loop still asks for current at a reading above T_max - T_guard
/// (its integral was wound up while closing a wheel): the guard must give none.
#[test]
fn guard_cuts_the_current_near_t_max() {
    let sp = SteeringParams {
        k_p: 1.0,
        k_i: 50.0,
        ..SteeringParams::default()
    }
    .with_waypoints(&[(0.0, 10.0)])
    .unwrap();
    let mut c = Steering::new(sp).unwrap();
    let out = c.sample(&inputs(300.0, 300.0)).unwrap();
    assert_eq!(out.mode, Mode::Left);
    assert!(out.i_a > 0.0 && !out.guard, "closing A");
    let hot = sp.t_max - sp.t_guard + 0.5;
    // The same controller state without the guard would ask for current here.
    let mut probe = c;
    let q = sp.k_p * (sp.t_hold - hot) + probe.state().integral[0];
    assert!(q > 0.0, "the loop would ask for {q} A^2");
    let out = probe.sample(&inputs(hot, 300.0)).unwrap();
    assert_eq!(out.i_a, 0.0);
    assert!(out.guard);
    // An over-temperature reading never produces current, in any mode.
    let mut c = Steering::new(SteeringParams::default()).unwrap();
    for k in 0..100 {
        let t = 360.0 + 0.01 * k as f64;
        let out = c.sample(&inputs(t, t)).unwrap();
        assert_eq!((out.i_a, out.i_b), (0.0, 0.0));
    }
}

#[test]
fn invalid_parameters_and_inputs_are_refused() {
    let sp = SteeringParams::default();
    assert!(sp.validate().is_ok());
    let bad = [
        SteeringParams { t_s: 0.0, ..sp },
        SteeringParams { n_wp: 0, ..sp },
        SteeringParams { n_wp: 33, ..sp },
        SteeringParams { i_max: -1.0, ..sp },
        SteeringParams {
            t_max: f64::NAN,
            ..sp
        },
        SteeringParams { e_off: 0.8, ..sp },
        SteeringParams {
            t_heat: 360.0,
            ..sp
        },
        SteeringParams {
            t_hold: 319.0,
            ..sp
        },
        SteeringParams {
            t_ready: 335.0,
            ..sp
        },
        SteeringParams { r_pass: 0.5, ..sp },
        SteeringParams { t_amb: 320.0, ..sp },
        SteeringParams {
            tau_cool: 0.0,
            ..sp
        },
    ];
    for p in bad {
        assert!(Steering::new(p).is_err(), "{p:?}");
    }
    let mut x_wp = sp.x_wp;
    x_wp[2] = f64::INFINITY;
    assert!(SteeringParams { x_wp, ..sp }.validate().is_err());
    assert!(sp.with_waypoints(&[]).is_err());
    assert!(sp.with_waypoints(&[(0.0, 0.0); 33]).is_err());
    let mut c = Steering::new(sp).unwrap();
    for u in [
        inputs(f64::NAN, 300.0),
        inputs(300.0, 0.0),
        inputs(300.0, -1.0),
        SteeringInputs {
            phi: f64::INFINITY,
            ..inputs(300.0, 300.0)
        },
    ] {
        assert!(c.sample(&u).is_err(), "{u:?}");
    }
    // A refused sample leaves the state untouched.
    assert_eq!(c.state().samples, 0);
}
