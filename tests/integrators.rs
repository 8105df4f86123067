//! The 8(5,3) pair of Dormand & Prince (DOP853) against problems with known solutions:
//! measured orders of the step and of the dense output, conservation on the Kepler problem,
//! agreement with the 5(4) pair, discarded points, snapshots, the switch by tolerance, no
//! allocation in a step.
mod common;
use common::alloc::allocations;
use origami_robot::integrate::{
    method_for, Dop853, Dopri5, EvalError, Failure, Integrator, Method, Options, System,
};

/// x'' = -x as a first-order system: the solution through (t0, x0) is a rotation.
struct Oscillator;

impl System for Oscillator {
    fn derivatives(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
        dx[0] = x[1];
        dx[1] = -x[0];
        Ok(())
    }
}

fn rotate(x0: [f64; 2], tau: f64) -> [f64; 2] {
    let (s, c) = tau.sin_cos();
    [c * x0[0] + s * x0[1], -s * x0[0] + c * x0[1]]
}

/// y' = -y^3 with y(0) = 1: y = 1 / sqrt(1 + 2t).
struct Cubic;

impl System for Cubic {
    fn derivatives(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
        dx[0] = -x[0] * x[0] * x[0];
        Ok(())
    }
}

/// The Kepler problem (q, p) in the plane, GM = 1.
struct Kepler;

impl System for Kepler {
    fn derivatives(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
        let r3 = (x[0] * x[0] + x[1] * x[1]).powf(1.5);
        dx[0] = x[2];
        dx[1] = x[3];
        dx[2] = -x[0] / r3;
        dx[3] = -x[1] / r3;
        Ok(())
    }
}

/// Start at the pericentre of the orbit of eccentricity e and semi-major axis 1 (period 2π).
fn kepler_start(e: f64) -> [f64; 4] {
    [1.0 - e, 0.0, 0.0, ((1.0 + e) / (1.0 - e)).sqrt()]
}

fn energy(x: &[f64]) -> f64 {
    0.5 * (x[2] * x[2] + x[3] * x[3]) - 1.0 / (x[0] * x[0] + x[1] * x[1]).sqrt()
}

fn angular_momentum(x: &[f64]) -> f64 {
    x[0] * x[3] - x[1] * x[2]
}

/// Options for fixed steps h: a tolerance that never binds, every step h.
fn fixed(h: f64) -> Options {
    Options {
        rtol: 1e3,
        atol: 1e3,
        h_init: h,
        h_max: h,
        ..Options::default()
    }
}

fn order(e_coarse: f64, e_fine: f64) -> f64 {
    (e_coarse / e_fine).log2()
}

/// The global error of a fixed-step run of DOP853 falls as h^8.
#[test]
fn fixed_steps_converge_with_order_eight() {
    let cases: [(&str, f64, f64, Vec<f64>); 3] = [
        ("oscillator", 10.0, 1.0, vec![1.0, 0.0]),
        ("cubic", 4.0, 0.25, vec![1.0]),
        (
            "kepler e = 0.2",
            2.0 * std::f64::consts::PI,
            2.0 * std::f64::consts::PI / 16.0,
            kepler_start(0.2).to_vec(),
        ),
    ];
    for (name, t_end, h0, x0) in cases {
        let exact: Vec<f64> = match name {
            "oscillator" => rotate([1.0, 0.0], t_end).to_vec(),
            "cubic" => vec![1.0 / (1.0 + 2.0 * t_end).sqrt()],
            _ => x0.clone(), // one period
        };
        let mut errors = Vec::new();
        for m in 0..3 {
            let h = h0 / 2f64.powi(m);
            let mut ig = Dop853::new(x0.len(), fixed(h));
            let (mut t, mut x) = (0.0, x0.clone());
            match name {
                "oscillator" => ig.integrate_to(&mut Oscillator, &mut t, &mut x, t_end),
                "cubic" => ig.integrate_to(&mut Cubic, &mut t, &mut x, t_end),
                _ => ig.integrate_to(&mut Kepler, &mut t, &mut x, t_end),
            }
            .unwrap();
            assert_eq!(ig.stats.rejected, 0, "{name}: fixed steps");
            let steps = (t_end / h).ceil() as usize;
            assert!(
                ig.stats.accepted.abs_diff(steps) <= 1,
                "{name}: {:?}",
                ig.stats
            );
            let e = x
                .iter()
                .zip(&exact)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            errors.push(e);
        }
        let p1 = order(errors[0], errors[1]);
        let p2 = order(errors[1], errors[2]);
        println!("{name}: errors {errors:?}, orders {p1:.2} {p2:.2}");
        assert!(
            errors[2] > 3e-15,
            "{name}: {errors:?} (rounding would hide the order)"
        );
        // (y' = -y^3 approaches 8 from below: its error constant changes sign near h = 0.45)
        assert!(
            p1 > 6.8 && p1 < 9.0 && (7.5..9.0).contains(&p2),
            "{name}: {p1} {p2}"
        );
    }
}

/// The dense output between steps: its error against the exact solution through the step's
/// start falls as h^8 (a 7th-order continuous extension), and it is exact at both ends.
#[test]
fn dense_output_is_seventh_order_inside_every_step() {
    let mut worst = Vec::new();
    for m in 0..3 {
        let h = 0.8 / 2f64.powi(m);
        let mut ig = Dop853::new(2, fixed(h));
        let (mut t, mut x) = (0.0, [1.0, 0.0]);
        let mut y = [0.0; 2];
        let mut w = 0.0f64;
        while t < 4.0 - 1e-9 {
            let (t0, x0) = (t, x);
            ig.step(&mut Oscillator, &mut t, &mut x, 4.0).unwrap();
            assert_eq!(ig.dense_interval(), (t0, t));
            // Prepared once (3 evaluations), then any number of points.
            let before = ig.stats.evaluations;
            ig.prepare_dense(&mut Oscillator).unwrap();
            ig.prepare_dense(&mut Oscillator).unwrap();
            assert_eq!(ig.stats.evaluations, before + 3);
            ig.dense(t, &mut y);
            assert!(
                (y[0] - x[0]).abs() + (y[1] - x[1]).abs() < 1e-15,
                "at the end"
            );
            ig.dense(t0, &mut y);
            assert_eq!(y, x0, "at the start");
            for k in 1..16 {
                let tm = t0 + (t - t0) * k as f64 / 16.0;
                ig.dense(tm, &mut y);
                let want = rotate(x0, tm - t0);
                w = w.max((y[0] - want[0]).abs().max((y[1] - want[1]).abs()));
            }
        }
        worst.push(w);
    }
    let p1 = order(worst[0], worst[1]);
    let p2 = order(worst[1], worst[2]);
    println!("dense output: local errors {worst:?}, orders {p1:.2} {p2:.2}");
    // Local error O(h^8): order 8 measured, at least 7 asked (the extension is 7th order).
    assert!(p1 > 6.8 && p2 > 6.8, "{worst:?}: {p1} {p2}");
    assert!(p1 < 9.0 && p2 < 9.0, "{worst:?}: {p1} {p2}");
    // Without the 3 extra stages the interpolant is the cubic Hermite one: O(h^4) local;
    // the same before `prepare_dense`, and when the dense output is off it stays so.
    for off in [true, false] {
        let mut ig = Dop853::new(2, fixed(0.4));
        ig.set_dense_output(!off);
        let (mut t, mut x) = (0.0, [1.0, 0.0]);
        ig.step(&mut Oscillator, &mut t, &mut x, 4.0).unwrap();
        if off {
            ig.prepare_dense(&mut Oscillator).unwrap();
        }
        let mut y = [0.0; 2];
        ig.dense(0.2, &mut y);
        let e = (y[0] - 0.2f64.cos()).abs();
        assert!(e > 1e-6 && e < 1e-3, "Hermite {e:e}");
    }
    // Turned off after a step: nothing is prepared any more (no evaluation, still cubic).
    let mut ig = Dop853::new(2, fixed(0.4));
    let (mut t, mut x) = (0.0, [1.0, 0.0]);
    ig.step(&mut Oscillator, &mut t, &mut x, 4.0).unwrap();
    ig.set_dense_output(false);
    let before = ig.stats.evaluations;
    ig.prepare_dense(&mut Oscillator).unwrap();
    assert_eq!(ig.stats.evaluations, before);
    let mut y = [0.0; 2];
    ig.dense(0.2, &mut y);
    assert!(
        (y[0] - 0.2f64.cos()).abs() > 1e-6,
        "still the Hermite interpolant"
    );
}

/// Under error control: the error falls with the tolerance, energy and angular momentum of
/// the Kepler orbit are kept, and the number of steps grows as tol^(-1/8).
#[test]
fn kepler_orbits_to_tolerance() {
    let mut steps = Vec::new();
    for rtol in [1e-8, 1e-11] {
        let opts = Options {
            rtol,
            atol: rtol,
            h_init: 1e-3,
            ..Options::default()
        };
        let x0 = kepler_start(0.6);
        let (mut t, mut x) = (0.0, x0);
        let mut ig = Dop853::new(4, opts);
        let t_end = 10.0 * 2.0 * std::f64::consts::PI;
        ig.integrate_to(&mut Kepler, &mut t, &mut x, t_end).unwrap();
        let de = (energy(&x) - energy(&x0)).abs();
        let dl = (angular_momentum(&x) - angular_momentum(&x0)).abs();
        let dq = (x[0] - x0[0]).abs().max(x[1].abs());
        println!(
            "kepler rtol {rtol:e}: {:?}, |dE| {de:.1e}, |dL| {dl:.1e}, |dq| {dq:.1e}",
            ig.stats
        );
        // 10 orbits: the phase error grows linearly, so allow 1000 x rtol on the position.
        // Measured (e = 0.6): |dE| 30 rtol, |dq| 5500 rtol at 1e-8 and 3600 rtol at 1e-10,
        // like the 5(4) pair's (whose steps are 3 to 5 times more).
        assert!(de < 100.0 * rtol && dl < 100.0 * rtol, "{de:e} {dl:e}");
        assert!(dq < 2e4 * rtol, "{dq:e}");
        steps.push(ig.stats.accepted as f64);
    }
    // 1000 times tighter: (1e3)^(1/8) = 2.4 times the steps (a 5th-order method: 4.0).
    let ratio = steps[1] / steps[0];
    assert!(ratio > 1.8 && ratio < 3.2, "{steps:?}");
}

/// Both pairs solve the same problem at the same tolerance alike, and at a tight tolerance
/// the 8th-order pair takes several times fewer steps and fewer evaluations.
#[test]
fn dop853_against_dopri5() {
    let opts = Options {
        rtol: 1e-10,
        atol: 1e-10,
        h_init: 1e-3,
        ..Options::default()
    };
    let x0 = kepler_start(0.5);
    let t_end = 3.0 * 2.0 * std::f64::consts::PI;
    let (mut t5, mut x5) = (0.0, x0);
    let mut a = Dopri5::new(4, opts);
    a.integrate_to(&mut Kepler, &mut t5, &mut x5, t_end)
        .unwrap();
    let (mut t8, mut x8) = (0.0, x0);
    let mut b = Dop853::new(4, opts);
    b.integrate_to(&mut Kepler, &mut t8, &mut x8, t_end)
        .unwrap();
    let gap = (0..4).map(|i| (x5[i] - x8[i]).abs()).fold(0.0, f64::max);
    let e8 = (0..4).map(|i| (x8[i] - x0[i]).abs()).fold(0.0, f64::max);
    println!(
        "dopri5 {:?}\ndop853 {:?}\ngap {gap:.1e}, dop853 error {e8:.1e}",
        a.stats, b.stats
    );
    assert_eq!((t5, t8), (t_end, t_end));
    // Measured: gap 1.6e-7, error 4.7e-8 (3 orbits: the phase error grows).
    assert!(gap < 1e-6 && e8 < 1e-6, "{gap:e} {e8:e}");
    // Measured 107 against 509 steps, 2142 against 3055 evaluations (with dense output).
    assert!(3 * b.stats.accepted < a.stats.accepted);
    assert!(
        b.stats.evaluations < a.stats.evaluations,
        "{:?} vs {:?}",
        b.stats,
        a.stats
    );
}

/// A system that refuses points: stages beyond `reach` after the last accepted time, or
/// pseudo-random evaluations, about one in 256 (wherever they fall: stages, the new point,
/// the dense-output stages; `seed` 0: none). It records the last point evaluated, to check that every accepted step was last
/// evaluated exactly at the accepted state.
struct Refusing {
    reach: f64,
    seed: u64,
    calls: usize,
    t_accepted: f64,
    last: (f64, Vec<f64>),
    accepted_steps: usize,
}

impl System for Refusing {
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
        self.calls += 1;
        let hash = (self.calls as u64 ^ self.seed).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        if t - self.t_accepted > self.reach || (self.seed != 0 && self.calls > 1 && hash >> 56 == 0)
        {
            return Err(EvalError::Discard("refused".into()));
        }
        self.last = (t, x.to_vec());
        Oscillator.derivatives(t, x, dx)
    }
    fn accepted(&mut self, t: f64, x: &[f64]) -> Result<(), EvalError> {
        assert_eq!(
            self.last.0.to_bits(),
            t.to_bits(),
            "last evaluated at another time"
        );
        assert_eq!(self.last.1, x, "last evaluated at another state");
        self.t_accepted = t;
        self.accepted_steps += 1;
        Ok(())
    }
}

#[test]
fn discarded_points_are_retried_shorter() {
    for (reach, seed) in [
        (0.01, 0),
        (f64::INFINITY, 1),
        (f64::INFINITY, 2),
        (f64::INFINITY, 3),
    ] {
        for dense in [true, false] {
            let mut sys = Refusing {
                reach,
                seed,
                calls: 0,
                t_accepted: 0.0,
                last: (f64::NAN, vec![]),
                accepted_steps: 0,
            };
            let mut ig = Dop853::new(
                2,
                Options {
                    h_init: 0.5,
                    ..Options::default()
                },
            );
            ig.set_dense_output(dense);
            let (mut t, mut x) = (0.0, [1.0, 0.0]);
            ig.integrate_to(&mut sys, &mut t, &mut x, 20.0)
                .unwrap_or_else(|e| panic!("{reach} {seed}: {e}"));
            assert!(ig.stats.discarded > 0, "{:?}", ig.stats);
            assert_eq!(sys.accepted_steps, ig.stats.accepted);
            assert!((x[0] - 20.0f64.cos()).abs() < 1e-7, "{x:?}");
            assert_eq!(sys.calls, ig.stats.evaluations);
            if reach < 1.0 {
                // Every step is within reach: at most 0.01 s, after the retries at 1/4.
                assert!(ig.stats.accepted >= 2000, "{:?}", ig.stats);
            }
        }
    }
    // A system that refuses everything after the start underflows with the reason.
    let mut never = Refusing {
        reach: 0.0,
        seed: 0,
        calls: 0,
        t_accepted: 0.0,
        last: (f64::NAN, vec![]),
        accepted_steps: 0,
    };
    let mut ig = Dop853::new(2, Options::default());
    let (mut t, mut x) = (0.0, [1.0, 0.0]);
    match ig.integrate_to(&mut never, &mut t, &mut x, 1.0) {
        Err(Failure::StepSizeUnderflow { last_discard, .. }) => {
            assert_eq!(last_discard.as_deref(), Some("refused"));
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(t, 0.0);
}

/// A fatal error stops at once, where the integrator was.
#[test]
fn a_fatal_error_stops() {
    struct Fatal;
    impl System for Fatal {
        fn derivatives(&mut self, t: f64, _x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
            dx[0] = 1.0;
            if t > 0.3 {
                Err(EvalError::Fatal("broken".into()))
            } else {
                Ok(())
            }
        }
    }
    let mut ig = Dop853::new(1, Options::default());
    let (mut t, mut x) = (0.0, [0.0]);
    let e = ig
        .integrate_to(&mut Fatal, &mut t, &mut x, 1.0)
        .unwrap_err();
    assert!(
        matches!(&e, Failure::Fatal { message, .. } if message == "broken"),
        "{e}"
    );
    assert!(t <= 0.3 && (x[0] - t).abs() < 1e-12, "{t} {x:?}");
}

/// Counts per step: 12 new evaluations, 15 for a step whose dense output is asked for (the
/// 3 extra stages, only then); a rejected trial costs 11.
#[test]
fn evaluations_per_step() {
    for (dense, per_step) in [(true, 15), (false, 12)] {
        let mut ig = Dop853::new(2, fixed(0.1));
        let (mut t, mut x) = (0.0, [1.0, 0.0]);
        for _ in 0..10 {
            ig.step(&mut Oscillator, &mut t, &mut x, 1.0).unwrap();
            if dense {
                ig.prepare_dense(&mut Oscillator).unwrap();
            }
        }
        assert_eq!(ig.stats.accepted, 10);
        assert_eq!(ig.stats.evaluations, 1 + per_step * 10, "{:?}", ig.stats);
        // Not asked for: a step costs 12 whether the dense output is on or not.
        let mut lazy = Dop853::new(2, fixed(0.1));
        lazy.set_dense_output(dense);
        let (mut t, mut x) = (0.0, [1.0, 0.0]);
        lazy.integrate_to(&mut Oscillator, &mut t, &mut x, 1.0)
            .unwrap();
        assert_eq!(lazy.stats.evaluations, 1 + 12 * 10, "{:?}", lazy.stats);
    }
    // A far too large first step is cut down in a few rejections (0.9 err^(-1/8) at least
    // 0.1), then the steps settle: about 0.35 s for rtol 1e-8 on the oscillator.
    let mut ig = Dop853::new(
        2,
        Options {
            h_init: 100.0,
            ..Options::default()
        },
    );
    let (mut t, mut x) = (0.0, [1.0, 0.0]);
    ig.integrate_to(&mut Oscillator, &mut t, &mut x, 20.0)
        .unwrap();
    println!("{:?}, next step {}", ig.stats, ig.next_step());
    assert!(
        ig.stats.rejected >= 2 && ig.stats.rejected <= 6,
        "{:?}",
        ig.stats
    );
    assert_eq!(
        ig.stats.evaluations,
        1 + 12 * ig.stats.accepted + 11 * ig.stats.rejected
    );
    assert!(
        ig.stats.accepted < 80 && ig.stats.accepted > 30,
        "{:?}",
        ig.stats
    );
    assert!((x[0] - 20f64.cos()).abs() < 1e-7);
}

/// The error norm is a root mean square, so copies of a system take the same steps, and
/// the step size follows the tolerance as tol^(1/8).
#[test]
fn error_norm_is_a_root_mean_square() {
    struct Copies(usize);
    impl System for Copies {
        fn derivatives(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
            for c in 0..self.0 {
                dx[2 * c] = x[2 * c + 1];
                dx[2 * c + 1] = -x[2 * c];
            }
            Ok(())
        }
    }
    let run = |n: usize| {
        let mut ig = Dop853::new(2 * n, Options::default());
        let mut x: Vec<f64> = (0..n).flat_map(|_| [1.0, 0.0]).collect();
        let mut t = 0.0;
        ig.integrate_to(&mut Copies(n), &mut t, &mut x, 5.0)
            .unwrap();
        (ig.stats, ig.next_step())
    };
    let (one, h1) = run(1);
    let (four, h4) = run(4);
    assert_eq!((one.accepted, one.rejected), (four.accepted, four.rejected));
    assert!((h1 - h4).abs() < 1e-12 * h1);
}

/// The error control is relative to the solution: the oscillator's solution scaled by 2^20
/// (a linear field, so the scaled start gives the scaled solution; and atol with it; exact
/// in binary floating point) takes the same steps, and ends at the unscaled end times 2^20
/// bit for bit, for both pairs.
#[test]
fn the_error_control_is_relative_to_the_solution() {
    let scale = (1u64 << 20) as f64;
    let run = |method: Method, c: f64| {
        let opts = Options {
            rtol: 1e-9,
            atol: 1e-12 * c,
            h_init: 1e-3,
            ..Options::default()
        };
        let mut x = [c, 0.5 * c];
        let mut t = 0.0;
        let stats = match method {
            Method::Dop853 => {
                let mut ig = Dop853::new(2, opts);
                ig.integrate_to(&mut Oscillator, &mut t, &mut x, 20.0)
                    .unwrap();
                ig.stats
            }
            _ => {
                let mut ig = Dopri5::new(2, opts);
                ig.integrate_to(&mut Oscillator, &mut t, &mut x, 20.0)
                    .unwrap();
                ig.stats
            }
        };
        (stats, x)
    };
    for method in [Method::Dop853, Method::Dopri5] {
        let (s1, x1) = run(method, 1.0);
        let (s2, x2) = run(method, scale);
        assert_eq!(
            (s1.accepted, s1.rejected, s1.evaluations),
            (s2.accepted, s2.rejected, s2.evaluations),
            "{method:?}"
        );
        // The tolerance binds (20 s is about 3 periods).
        assert!(s1.accepted > 30, "{method:?}: {s1:?}");
        assert_eq!(x2, [x1[0] * scale, x1[1] * scale], "{method:?}");
    }
}

/// A non-autonomous problem (the nodes c_i matter): y' = y cos t, y = exp(sin t).
#[test]
fn non_autonomous_problem_with_fixed_steps() {
    struct Forced;
    impl System for Forced {
        fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
            dx[0] = x[0] * t.cos();
            Ok(())
        }
    }
    let mut errors = Vec::new();
    for h in [0.4, 0.2] {
        let mut ig = Dop853::new(1, fixed(h));
        let (mut t, mut x) = (0.0, [1.0]);
        ig.integrate_to(&mut Forced, &mut t, &mut x, 10.0).unwrap();
        errors.push((x[0] - 10f64.sin().exp()).abs());
    }
    let p = order(errors[0], errors[1]);
    println!("forced: {errors:?}, order {p:.2}");
    assert!(p > 7.0 && errors[1] < 1e-9, "{errors:?}");
}

#[test]
fn snapshots_continue_bit_for_bit() {
    let opts = Options::default();
    for method in [Method::Dopri5, Method::Dop853] {
        let mut ig = Integrator::with_method(method, 4, opts);
        let x0 = kepler_start(0.3);
        let (mut t, mut x) = (0.0, x0);
        ig.integrate_to(&mut Kepler, &mut t, &mut x, 0.7).unwrap();
        let snap = ig.snapshot();
        assert_eq!(snap.method, method);
        assert_eq!(snap.rcont.len(), 4 * method.dense_terms());
        let (t0, x1) = (t, x);
        ig.integrate_to(&mut Kepler, &mut t, &mut x, 2.0).unwrap();
        // Into an integrator of the other method: the snapshot brings its own.
        let other = match method {
            Method::Dopri5 => Method::Dop853,
            Method::Dop853 => Method::Dopri5,
        };
        let mut restored = Integrator::with_method(other, 4, opts);
        restored.restore(&snap);
        assert_eq!(restored.method(), method);
        assert_eq!(restored.snapshot(), snap);
        let mut y = [0.0; 4];
        let mut z = [0.0; 4];
        let (mut t2, mut x2) = (t0, x1);
        let mut first = true;
        while t2 < 2.0 {
            restored.step(&mut Kepler, &mut t2, &mut x2, 2.0).unwrap();
            if first {
                first = false;
                // The dense output of the first step after the restore is the same too.
                let (a, b) = restored.dense_interval();
                restored.dense(0.5 * (a + b), &mut y);
                let mut again = Integrator::with_method(method, 4, opts);
                again.restore(&snap);
                let (mut t3, mut x3) = (t0, x1);
                again.step(&mut Kepler, &mut t3, &mut x3, 2.0).unwrap();
                again.dense(0.5 * (a + b), &mut z);
                assert_eq!(y.map(f64::to_bits), z.map(f64::to_bits));
            }
        }
        assert_eq!((t2, x2.map(f64::to_bits)), (t, x.map(f64::to_bits)));
    }
}

#[test]
fn the_tolerance_picks_the_method() {
    assert_eq!(method_for(1e-6), Method::Dopri5);
    assert_eq!(method_for(1e-8), Method::Dopri5);
    assert_eq!(method_for(1e-9), Method::Dop853);
    assert_eq!(method_for(1e-12), Method::Dop853);
    let loose = Options::default();
    let tight = Options {
        rtol: 1e-10,
        ..loose
    };
    assert_eq!(Integrator::for_tolerance(2, loose).method(), Method::Dopri5);
    assert_eq!(Integrator::for_tolerance(2, tight).method(), Method::Dop853);
    // Changing the tolerances switches, keeping statistics and the proposed step.
    let mut ig = Integrator::for_tolerance(2, loose).without_dense_output();
    let (mut t, mut x) = (0.0, [1.0, 0.0]);
    ig.integrate_to(&mut Oscillator, &mut t, &mut x, 1.0)
        .unwrap();
    let (stats, h) = (ig.stats(), ig.next_step());
    assert!(!ig.set_tolerances(1e-7, 1e-9));
    assert_eq!(ig.options().rtol, 1e-7);
    assert!(ig.set_tolerances(1e-11, 1e-13));
    assert_eq!(ig.method(), Method::Dop853);
    assert_eq!((ig.options().rtol, ig.options().atol), (1e-11, 1e-13));
    assert_eq!((ig.stats().accepted, ig.next_step()), (stats.accepted, h));
    // ... and the setting of the dense output: 12 new evaluations per step.
    let before = ig.stats().evaluations;
    ig.integrate_to(&mut Oscillator, &mut t, &mut x, 2.0)
        .unwrap();
    let steps = ig.stats().accepted - stats.accepted;
    assert_eq!(ig.stats().rejected, stats.rejected);
    assert_eq!(ig.stats().evaluations - before, 1 + 12 * steps);
    assert!((x[0] - 2f64.cos()).abs() < 1e-8);
    // A method named in the options is kept whatever the tolerance.
    for m in [Method::Dopri5, Method::Dop853] {
        let named = |rtol| Options {
            rtol,
            method: Some(m),
            ..loose
        };
        let mut ig =
            Integrator::for_tolerance(2, named(if m == Method::Dopri5 { 1e-12 } else { 1e-6 }));
        assert_eq!(ig.method(), m);
        assert!(!ig.set_tolerances(1e-4, 1e-6));
        assert!(!ig.set_tolerances(1e-12, 1e-14));
        assert_eq!(ig.method(), m);
    }
}

/// Breakpoints a few ulps apart are one instant, as with the 5(4) pair.
#[test]
fn instants_a_few_ulps_apart_are_merged() {
    let mut ig = Dop853::new(2, Options::default());
    let (mut t, mut x) = (0.0, [1.0, 0.0]);
    ig.integrate_to(&mut Oscillator, &mut t, &mut x, 9.0 * 0.002)
        .unwrap();
    let accepted = ig.stats.accepted;
    ig.integrate_to(&mut Oscillator, &mut t, &mut x, 0.018)
        .unwrap();
    ig.integrate_to(&mut Oscillator, &mut t, &mut x, 0.018 + 1e-17)
        .unwrap();
    assert_eq!(ig.stats.accepted, accepted, "no sliver step");
    let mut tb = t;
    for n in 0..3000 {
        tb += 1e-4 * (1.0 + 0.5 * ((n * 7919) % 13) as f64 / 13.0);
        ig.integrate_to(&mut Oscillator, &mut t, &mut x, tb)
            .unwrap();
        ig.integrate_to(&mut Oscillator, &mut t, &mut x, tb * (1.0 + f64::EPSILON))
            .unwrap();
    }
    assert!((x[0] - t.cos()).abs() < 1e-9, "{}", x[0] - t.cos());
}

/// All stage buffers are allocated in `new`: a step allocates nothing.
#[test]
fn a_step_allocates_nothing() {
    let mut ig = Integrator::for_tolerance(
        4,
        Options {
            rtol: 1e-11,
            ..Options::default()
        },
    );
    assert_eq!(ig.method(), Method::Dop853);
    let (mut t, mut x) = (0.0, kepler_start(0.5));
    ig.step(&mut Kepler, &mut t, &mut x, 10.0).unwrap();
    let before = allocations();
    let mut y = [0.0; 4];
    for _ in 0..200 {
        ig.step(&mut Kepler, &mut t, &mut x, 10.0).unwrap();
        ig.dense(t, &mut y);
    }
    assert_eq!(allocations() - before, 0);
}
