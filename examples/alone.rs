//! The runs of `tools/bench_fig25.py` and of Fig. 23 on the Rust model itself: the same
//! DOP853 the runner's Model Exchange master uses, with its options and output instants, but
//! no FMI and no master in between. No FMU path can be faster: these are the lower bounds
//! the README's Performance table compares the FMU's runs with.
//!
//!     cargo run --release --example alone -- fig25 [--repeat N]
//!     cargo run --release --example alone -- fig23
use std::f64::consts::PI;
use std::time::Instant;

use origami_robot::integrate::{EvalError, Integrator, Method, Options, Stats, System};
use origami_robot::master::run::{distance, state_weight};
use origami_robot::model::{idx, DriveMode, Inputs, Robot, RobotParams, NX};
use origami_robot::terrain::SoilForcing;

/// The robot forced on both wheels (speed-driven at 2 m/s, 288 K, F_i = 10 sin(200t + rho)
/// + delta2_i sin(300t + rho)) as a right-hand side: the forcing goes into the inputs.
struct Forced {
    robot: Robot,
    forcing: SoilForcing,
}

impl System for Forced {
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
        let [f_a, f_b] = self.forcing.forces(t);
        let u = Inputs {
            f_a,
            f_b,
            v_ref: 2.0,
            ..Inputs::default()
        };
        let fatal = |e: String| EvalError::Fatal(e);
        let x: &[f64; NX] = x.try_into().map_err(|_| fatal("state length".into()))?;
        let dx: &mut [f64; NX] = dx.try_into().map_err(|_| fatal("length".into()))?;
        self.robot
            .derivatives(x, &u, dx)
            .map(|_| ())
            .map_err(|e| fatal(e.to_string()))
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let repeat = args
        .iter()
        .position(|a| a == "--repeat")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    match args.first().map(String::as_str) {
        Some("fig25") => fig25(repeat),
        Some("fig23") => fig23(),
        _ => {
            eprintln!("usage: alone fig25 [--repeat N] | alone fig23");
            std::process::exit(2);
        }
    }
}

/// One run as the runner's ME master steps it (`src/master/run.rs`, `src/master/me.rs`):
/// DOP853 (the method `fig23.toml` names and the runner picks at rtol 1e-10), first step
/// 10 us, largest step 2 ms, steps to the stop time; the 7th-order dense output prepared in
/// each step that holds an instant (an output row, or a half period 2 pi / 200 s from
/// `transient` on). With `twin`, the largest Lyapunov exponent as the master estimates it: a
/// second integration from the first full section on, d0 = 1e-7 m away in R_A, put back to
/// d0 along the separation at every full section (and restarted there).
struct Case {
    stop: f64,
    rtol: f64,
    atol: f64,
    output_interval: f64,
    transient: f64,
    delta2: [f64; 2],
    rho: f64,
    /// Added to R_A's start [m] (the scenarios' `asymmetry`).
    asymmetry: f64,
    twin: bool,
}

/// What a [`Case`] gives: the reference's and the twin's statistics, the end state, the sum
/// of R_A over the instants (to compare runs) and the exponent [1/s].
struct Outcome {
    stats: Stats,
    twin: Option<Stats>,
    x: [f64; NX],
    sum_r_a: f64,
    lyapunov: Option<f64>,
}

const STATES: [&str; NX] = [
    "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
];

impl Case {
    fn run(&self) -> Outcome {
        let half = PI / 100.0;
        let n_out = (self.stop / self.output_interval).round() as usize;
        let k0 = ((self.transient / half - 1e-9).ceil() as usize).max(1);
        let k1 = (self.stop / half + 1e-9).floor() as usize;
        // (t, whether a full section) in time order; the output rows are not sections.
        let mut instants: Vec<(f64, bool)> = (1..=n_out)
            .map(|k| (k as f64 * self.output_interval, false))
            .chain((k0..=k1).map(|k| (k as f64 * half, k % 2 == 0)))
            .collect();
        instants.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut rhs = Forced {
            robot: Robot::new(RobotParams {
                drive_mode: DriveMode::Speed,
                ..RobotParams::default()
            })
            .expect("the default parameters"),
            forcing: SoilForcing {
                delta1: 10.0,
                omega1: 200.0,
                delta2: self.delta2,
                omega2: 300.0,
                rho: self.rho,
            },
        };
        let mut x = rhs.robot.default_state().expect("the default state");
        x[idx::V] = 2.0;
        x[idx::R_A] += self.asymmetry;
        let options = Options {
            rtol: self.rtol,
            atol: self.atol,
            h_init: 1e-5,
            h_max: 2e-3,
            method: Some(Method::Dop853),
            ..Options::default()
        };
        let weights: [f64; NX] = std::array::from_fn(|i| state_weight(STATES[i]));
        let d0 = 1e-7;
        let mut ig = Integrator::for_tolerance(NX, options);
        // The twin: its integrator, time, state, and whether it has started.
        let mut tw = Integrator::for_tolerance(NX, options);
        let (mut t_tw, mut y, mut started) = (0.0, [0.0; NX], false);
        let (mut ln_sum, mut n_ln) = (0.0, 0);
        let (mut t, mut next, mut sum_r_a) = (0.0, 0, 0.0);
        let (mut out, mut y_s) = ([0.0; NX], [0.0; NX]);
        while t < self.stop {
            ig.step(&mut rhs, &mut t, &mut x, self.stop)
                .expect("the reference run");
            if !instants.get(next).is_some_and(|s| s.0 <= t) {
                continue;
            }
            ig.prepare_dense(&mut rhs).expect("the dense output");
            while let Some(&(s, full)) = instants.get(next).filter(|s| s.0 <= t) {
                next += 1;
                ig.dense(s, &mut out);
                sum_r_a += out[idx::R_A];
                if started {
                    while t_tw < s {
                        tw.step(&mut rhs, &mut t_tw, &mut y, self.stop)
                            .expect("the twin");
                    }
                    tw.prepare_dense(&mut rhs).expect("the twin's dense output");
                    tw.dense(s, &mut y_s);
                }
                if !(self.twin && full) {
                    continue;
                }
                if started {
                    let d = distance(&weights, &out, &y_s);
                    ln_sum += (d / d0).ln();
                    n_ln += 1;
                    for i in 0..NX {
                        y_s[i] = if weights[i] == 0.0 {
                            out[i]
                        } else {
                            out[i] + (y_s[i] - out[i]) * d0 / d.max(1e-300)
                        };
                    }
                } else {
                    y_s = out;
                    y_s[idx::R_A] += d0;
                    started = true;
                }
                (t_tw, y) = (s, y_s);
                tw.restart();
            }
        }
        Outcome {
            stats: ig.stats(),
            twin: self.twin.then(|| tw.stats()),
            x,
            sum_r_a,
            lyapunov: (n_ln > 0).then(|| ln_sum / (n_ln as f64 * 2.0 * half)),
        }
    }
}

/// `alone fig25 [--repeat N]`: 10 s of Fig. 25 (delta2 = 0.5 N on A, 1.5 N on B) at rtol
/// 1e-10, atol 1e-12, outputs every 2 ms, sections from 0 s (`tools/bench_fig25.py`'s
/// scenario). Prints the best wall time of N runs ("run time = ... s", as the runner does).
fn fig25(repeat: usize) {
    let case = Case {
        stop: 10.0,
        rtol: 1e-10,
        atol: 1e-12,
        output_interval: 2e-3,
        transient: 0.0,
        delta2: [0.5, 1.5],
        rho: 0.0,
        asymmetry: 0.0,
        twin: false,
    };
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..repeat.max(1) {
        let wall = Instant::now();
        let o = case.run();
        best = best.min(wall.elapsed().as_secs_f64());
        last = Some(o);
    }
    let o = last.expect("at least one run");
    let st = o.stats;
    println!(
        "10 s of Fig. 25 at rtol 1e-10 on the model alone (DOP853, no FMI), best of {repeat}:"
    );
    println!("  run time               = {best:.3} s");
    println!(
        "  {} accepted steps, {} rejected, {} evaluations; at 10 s R_A = {}, x = {} m \
         (sum of R_A at the instants {})",
        st.accepted,
        st.rejected,
        st.evaluations,
        o.x[idx::R_A],
        o.x[idx::X],
        o.sum_r_a
    );
}

/// `alone fig23`: the 400 phases of Fig. 23 (`scenarios/fig23.toml`: 26.3 s, rtol 1e-8, atol
/// 1e-10, DOP853, outputs every 20 ms, sections from 20 s, R_A's start 1e-6 m off the
/// symmetric one) with the twins' exponents, on the model alone, in parallel on rayon.
/// Prints the wall time, the evaluations and the first phase.
fn fig23() {
    use rayon::prelude::*;
    let wall = Instant::now();
    let outcomes: Vec<Outcome> = (0..400)
        .into_par_iter()
        .map(|k| {
            Case {
                stop: 26.3,
                rtol: 1e-8,
                atol: 1e-10,
                output_interval: 0.02,
                transient: 20.0,
                delta2: [0.5, 0.5],
                rho: 2.0 * PI * k as f64 / 399.0,
                asymmetry: 1e-6,
                twin: true,
            }
            .run()
        })
        .collect();
    let wall = wall.elapsed().as_secs_f64();
    let evaluations = |f: fn(&Outcome) -> usize| outcomes.iter().map(f).sum::<usize>();
    let main = evaluations(|o| o.stats.evaluations);
    let twins = evaluations(|o| o.twin.map_or(0, |s| s.evaluations));
    println!(
        "Fig. 23, 400 phases with the twins' exponents on the model alone (DOP853, no FMI), \
         {} threads:",
        rayon::current_num_threads()
    );
    println!("  wall time = {wall:.1} s; evaluations {main} (runs) + {twins} (twins)");
    let o = &outcomes[0];
    println!(
        "  phase 0: {:?}, twin {:?}, lambda = {:?} 1/s",
        o.stats, o.twin, o.lyapunov
    );
}
