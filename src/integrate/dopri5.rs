//! Dormand–Prince 5(4) with error control (Dormand & Prince, J. Comput. Appl. Math. 6, 1980;
//! step-size rule of Hairer, Nørsett & Wanner, "Solving ODEs I", §II.4).
//!
//! The method advances with the 5th-order solution and estimates the error with the embedded
//! 4th-order one. The last stage is evaluated at the new point, so it is the first stage of the
//! next step (FSAL), and after every accepted step the system was last evaluated exactly at
//! the accepted state: an FMU's CompletedIntegratorStep and GetReal see that state.
//!
//! A system may refuse a point (`Eval::Discard`, e.g. fmi2Discard for a radius outside the
//! origami domain): the step is retried 4 times shorter.

/// Why an evaluation failed.
#[derive(Debug, Clone)]
pub enum EvalError {
    /// The point is not acceptable; retry with a smaller step.
    Discard(String),
    /// Stop integrating.
    Fatal(String),
}

/// An ODE x' = f(t, x), with a hook after each accepted step.
pub trait System {
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError>;
    /// Called after each accepted step, with the system last evaluated at (t, x).
    fn accepted(&mut self, _t: f64, _x: &[f64]) -> Result<(), EvalError> {
        Ok(())
    }
}

#[derive(Debug, Clone, Copy)]
pub struct Options {
    pub rtol: f64,
    pub atol: f64,
    /// First trial step [s].
    pub h_init: f64,
    pub h_min: f64,
    pub h_max: f64,
    /// The pair [`super::Integrator::for_tolerance`] uses (None: chosen by `rtol`,
    /// [`super::method_for`]).
    pub method: Option<super::Method>,
}

impl Options {
    /// `method`, or the method for `rtol` ([`super::method_for`]).
    pub fn chosen_method(&self) -> super::Method {
        self.method.unwrap_or_else(|| super::method_for(self.rtol))
    }
}

impl Default for Options {
    fn default() -> Self {
        Options {
            rtol: 1e-8,
            atol: 1e-10,
            h_init: 1e-4,
            h_min: 1e-14,
            h_max: f64::INFINITY,
            method: None,
        }
    }
}

/// Counts of the work done.
#[derive(Debug, Clone, Copy, Default)]
pub struct Stats {
    pub evaluations: usize,
    pub accepted: usize,
    pub rejected: usize,
    /// Steps refused by the system (e.g. a state outside the model's range).
    pub discarded: usize,
}

impl Stats {
    /// Every trial step: accepted, rejected by the error control, or refused by the system.
    pub fn trials(&self) -> usize {
        self.accepted + self.rejected + self.discarded
    }
}

#[derive(Debug, Clone)]
pub enum Failure {
    StepSizeUnderflow {
        t: f64,
        h: f64,
        last_discard: Option<String>,
    },
    Fatal {
        t: f64,
        message: String,
    },
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::StepSizeUnderflow { t, h, last_discard } => {
                write!(f, "step size underflow at t = {t} (h = {h:e})")?;
                if let Some(why) = last_discard {
                    write!(f, "; last discard: {why}")?;
                }
                Ok(())
            }
            Failure::Fatal { t, message } => write!(f, "at t = {t}: {message}"),
        }
    }
}

use super::snapshot::{Method, Snapshot};

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    // The 5th-order weights (the last stage is evaluated at the new point).
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// 5th-order weights minus 4th-order weights (the error estimate).
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Dense-output weights of DOPRI5 (Hairer, Nørsett & Wanner, Solving ODEs I, §II.6).
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

pub struct Dopri5 {
    pub options: Options,
    pub stats: Stats,
    /// The step to try next.
    h: f64,
    k: [Vec<f64>; 7],
    stage: Vec<f64>,
    x_new: Vec<f64>,
    /// `k[0]` holds f(t, x) at the current point.
    fsal: bool,
    /// Dense output of the last accepted step [t_old, t_old + h_old].
    rcont: [Vec<f64>; 5],
    t_old: f64,
    h_old: f64,
}

impl Dopri5 {
    pub fn new(nx: usize, options: Options) -> Dopri5 {
        Dopri5 {
            options,
            stats: Stats::default(),
            h: options.h_init,
            k: std::array::from_fn(|_| vec![0.0; nx]),
            stage: vec![0.0; nx],
            x_new: vec![0.0; nx],
            fsal: false,
            rcont: std::array::from_fn(|_| vec![0.0; nx]),
            t_old: 0.0,
            h_old: 0.0,
        }
    }

    /// Forget the derivative kept from the last step (after the system changed: new inputs,
    /// a jump in the state); the next step evaluates it again.
    pub fn restart(&mut self) {
        self.fsal = false;
    }

    /// The size of the state vector.
    pub fn nx(&self) -> usize {
        self.x_new.len()
    }

    /// The step the error control proposes next [s].
    pub fn next_step(&self) -> f64 {
        self.h
    }

    /// Set the next trial step (restoring a saved integrator); non-positive or non-finite
    /// values fall back to the initial step.
    pub fn set_next_step(&mut self, h: f64) {
        self.h = trial_step(h, self.options.h_init);
    }

    /// Integrate from (t, x) to exactly t_end, updating both.
    pub fn integrate_to<S: System>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        x: &mut [f64],
        t_end: f64,
    ) -> Result<(), Failure> {
        while *t < t_end {
            self.step(sys, t, x, t_end)?;
        }
        Ok(())
    }

    /// Whether `t_end` is so close to `t` that no step can be taken in between (a few ulps,
    /// or less than the smallest step): such an instant is the same instant.
    pub fn same_instant(&self, t: f64, t_end: f64) -> bool {
        same_instant(t, t_end, self.options.h_min)
    }

    /// One accepted step from (t, x), at most to `t_limit` (landing exactly on it when the
    /// step would reach it or leave a sliver before it), rejected and discarded trials
    /// retried shorter. Afterwards [`Dopri5::dense`] interpolates inside the step.
    pub fn step<S: System>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        x: &mut [f64],
        t_limit: f64,
    ) -> Result<(), Failure> {
        let o = self.options;
        let mut last_discard = None;
        let mut just_rejected = false;
        if !self.fsal {
            self.eval(sys, *t, x, 0)
                .map_err(|e| fatal_or_discard_at_start(*t, e))?;
            self.fsal = true;
        }
        if self.same_instant(*t, t_limit) {
            // Merge the instants: a first-order move over a gap of a few ulps.
            let gap = t_limit - *t;
            self.dense_from(*t, x, gap.max(0.0));
            for (xi, ki) in x.iter_mut().zip(&self.k[0]) {
                *xi += gap.max(0.0) * ki;
            }
            *t = t_limit;
            self.fsal = false;
            return Ok(());
        }
        loop {
            let remaining = t_limit - *t;
            let mut h = self.h.min(o.h_max);
            // Land exactly on the limit, and avoid leaving a sliver.
            let last = h >= remaining * (1.0 - 1e-12) || remaining - h < 1e-3 * h;
            if last {
                h = remaining;
            }
            if h < o.h_min {
                return Err(Failure::StepSizeUnderflow {
                    t: *t,
                    h,
                    last_discard,
                });
            }
            match self.try_step(sys, *t, x, h) {
                Ok(err) if err <= 1.0 => {
                    let t_new = if last { t_limit } else { *t + h };
                    self.dense_coefficients(*t, x, h);
                    x.copy_from_slice(&self.x_new);
                    self.k.swap(0, 6);
                    *t = t_new;
                    self.stats.accepted += 1;
                    sys.accepted(t_new, x).map_err(|e| Failure::Fatal {
                        t: t_new,
                        message: eval_message(e),
                    })?;
                    let fac = if err == 0.0 {
                        5.0
                    } else {
                        (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
                    };
                    let fac = if just_rejected { fac.min(1.0) } else { fac };
                    // Keep the controller's step, not one clipped to the output grid.
                    // A proposal never beyond h_max: at rest (no error) it grows fivefold per
                    // step and would overflow after some 440 restarts.
                    if !last || h * fac > self.h {
                        self.h = (h * fac).min(o.h_max);
                    }
                    return Ok(());
                }
                Ok(err) => {
                    self.stats.rejected += 1;
                    let fac = if err.is_finite() {
                        (0.9 * err.powf(-0.2)).clamp(0.1, 0.9)
                    } else {
                        0.1
                    };
                    self.h = h * fac;
                    just_rejected = true;
                }
                Err(EvalError::Discard(why)) => {
                    self.stats.discarded += 1;
                    self.h = h * 0.25;
                    last_discard = Some(why);
                    just_rejected = true;
                }
                Err(EvalError::Fatal(message)) => {
                    return Err(Failure::Fatal { t: *t, message });
                }
            }
        }
    }

    /// The continuous extension of the step just accepted from (t, x) with length h
    /// (Hairer, Nørsett & Wanner, Solving ODEs I, §II.6, the dense output of DOPRI5: 4th
    /// order), while `k` still holds the stages and `x_new` the new point.
    #[allow(clippy::needless_range_loop)]
    fn dense_coefficients(&mut self, t: f64, x: &[f64], h: f64) {
        for i in 0..x.len() {
            let dy = self.x_new[i] - x[i];
            let bspl = h * self.k[0][i] - dy;
            self.rcont[0][i] = x[i];
            self.rcont[1][i] = dy;
            self.rcont[2][i] = bspl;
            self.rcont[3][i] = dy - h * self.k[6][i] - bspl;
            let mut d = 0.0;
            for (j, dj) in D.iter().enumerate() {
                d += dj * self.k[j][i];
            }
            self.rcont[4][i] = h * d;
        }
        self.t_old = t;
        self.h_old = h;
    }

    /// A "step" of length `gap` that only moves along the derivative (merged instants).
    fn dense_from(&mut self, t: f64, x: &[f64], gap: f64) {
        self.rcont[0].copy_from_slice(x);
        for (r, k) in self.rcont[1].iter_mut().zip(&self.k[0]) {
            *r = gap * k;
        }
        for r in &mut self.rcont[2..] {
            r.fill(0.0);
        }
        self.t_old = t;
        self.h_old = gap;
    }

    /// The solution at time `t` inside the last accepted step (dense output).
    pub fn dense(&self, t: f64, out: &mut [f64]) {
        let theta = if self.h_old > 0.0 {
            (t - self.t_old) / self.h_old
        } else {
            1.0
        };
        let theta1 = 1.0 - theta;
        let r = &self.rcont;
        for (i, o) in out.iter_mut().enumerate() {
            *o = r[0][i]
                + theta * (r[1][i] + theta1 * (r[2][i] + theta * (r[3][i] + theta1 * r[4][i])));
        }
    }

    /// The interval [t_old, t_old + h_old] the dense output covers.
    pub fn dense_interval(&self) -> (f64, f64) {
        (self.t_old, self.t_old + self.h_old)
    }

    /// The saved form of the integrator (next step, dense output, derivative at the end of
    /// the last step), enough to continue bit for bit.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            method: Method::Dopri5,
            h: self.h,
            t_old: self.t_old,
            h_old: self.h_old,
            rcont: self.rcont.iter().flatten().copied().collect(),
            fsal: self.fsal.then(|| self.k[0].clone()),
        }
    }

    /// Restore a [`Dopri5::snapshot`] (of an integrator of the same size and method).
    pub fn restore(&mut self, s: &Snapshot) {
        assert_eq!(s.method, Method::Dopri5, "a snapshot of another method");
        self.set_next_step(s.h);
        self.t_old = s.t_old;
        self.h_old = s.h_old;
        let n = self.k[0].len();
        for (j, r) in self.rcont.iter_mut().enumerate() {
            r.copy_from_slice(&s.rcont[j * n..(j + 1) * n]);
        }
        match &s.fsal {
            Some(k0) => {
                self.k[0].copy_from_slice(k0);
                self.fsal = true;
            }
            None => self.fsal = false,
        }
    }

    fn eval<S: System>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        k: usize,
    ) -> Result<(), EvalError> {
        self.stats.evaluations += 1;
        sys.derivatives(t, x, &mut self.k[k])?;
        if self.k[k].iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(EvalError::Discard(format!(
                "non-finite derivative at t = {t}"
            )))
        }
    }

    /// One trial step of length h from (t, x); returns the scaled error norm.
    // Indices read better than zipped iterators over x, k[j], stage and x_new together.
    #[allow(clippy::needless_range_loop)]
    fn try_step<S: System>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        h: f64,
    ) -> Result<f64, EvalError> {
        for s in 1..7 {
            for i in 0..x.len() {
                let mut acc = 0.0;
                for (j, a) in A[s][..s].iter().enumerate() {
                    acc += a * self.k[j][i];
                }
                self.stage[i] = x[i] + h * acc;
            }
            if s == 6 {
                self.x_new.copy_from_slice(&self.stage);
            }
            let stage = std::mem::take(&mut self.stage);
            let r = self.eval(sys, t + C[s] * h, &stage, s);
            self.stage = stage;
            r?;
        }
        let o = &self.options;
        let mut sum = 0.0;
        for i in 0..x.len() {
            let mut e = 0.0;
            for (j, ej) in E.iter().enumerate() {
                e += ej * self.k[j][i];
            }
            let scale = o.atol + o.rtol * x[i].abs().max(self.x_new[i].abs());
            let r = h * e / scale;
            sum += r * r;
        }
        let err = (sum / x.len().max(1) as f64).sqrt();
        Ok(if err.is_finite() { err } else { f64::INFINITY })
    }
}

/// The message of a refused evaluation, whichever kind.
pub fn eval_message(e: EvalError) -> String {
    match e {
        EvalError::Discard(m) | EvalError::Fatal(m) => m,
    }
}

/// A refused first evaluation: the integration cannot start (both pairs).
pub(super) fn fatal_or_discard_at_start(t: f64, e: EvalError) -> Failure {
    Failure::Fatal {
        t,
        message: format!("the initial point is not acceptable: {}", eval_message(e)),
    }
}

/// Whether `t_end` is so close to `t` that no step can be taken in between (a few ulps, or
/// less than the smallest step `h_min`): such an instant is the same instant (both pairs).
pub(super) fn same_instant(t: f64, t_end: f64, h_min: f64) -> bool {
    let gap = t_end - t;
    gap.is_finite()
        && (gap <= 8.0 * f64::EPSILON * t.abs().max(t_end.abs()).max(1.0) || gap < h_min)
}

/// A trial step to restore: non-positive or non-finite values fall back to `h_init`.
pub(super) fn trial_step(h: f64, h_init: f64) -> f64 {
    if h.is_finite() && h > 0.0 {
        h
    } else {
        h_init
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x'' = -x as a first-order system; exact solution (cos t, -sin t).
    struct Oscillator {
        /// Discard every stage further than this from the last accepted time.
        max_reach: f64,
        t_accepted: f64,
    }

    impl System for Oscillator {
        fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
            if t - self.t_accepted > self.max_reach {
                return Err(EvalError::Discard("too far".into()));
            }
            dx[0] = x[1];
            dx[1] = -x[0];
            Ok(())
        }
        fn accepted(&mut self, t: f64, _x: &[f64]) -> Result<(), EvalError> {
            self.t_accepted = t;
            Ok(())
        }
    }

    #[test]
    fn oscillator_to_tolerance_on_an_output_grid() {
        let mut sys = Oscillator {
            max_reach: f64::INFINITY,
            t_accepted: 0.0,
        };
        let mut ig = Dopri5::new(2, Options::default());
        let (mut t, mut x) = (0.0, [1.0, 0.0]);
        for n in 1..=100 {
            ig.integrate_to(&mut sys, &mut t, &mut x, 0.1 * n as f64)
                .unwrap();
            assert_eq!(t, 0.1 * n as f64);
            assert!((x[0] - t.cos()).abs() < 1e-7, "t = {t}: {}", x[0] - t.cos());
            assert!((x[1] + t.sin()).abs() < 1e-7);
        }
        assert_eq!(ig.stats.discarded, 0);
        assert!(ig.stats.accepted < 2000, "{:?}", ig.stats);
    }

    #[test]
    fn dense_output_is_fourth_order_inside_every_step() {
        let mut sys = Oscillator {
            max_reach: f64::INFINITY,
            t_accepted: 0.0,
        };
        let mut worst = [0.0f64; 2];
        for (k, h) in [0.1, 0.05].into_iter().enumerate() {
            // Fixed steps (tolerance never binds): the interpolation error alone.
            let mut ig = Dopri5::new(
                2,
                Options {
                    rtol: 1.0,
                    atol: 1.0,
                    h_init: h,
                    h_max: h,
                    ..Options::default()
                },
            );
            let (mut t, mut x) = (0.0, [1.0, 0.0]);
            let mut y = [0.0; 2];
            for _ in 0..20 {
                let t0 = t;
                ig.step(&mut sys, &mut t, &mut x, 10.0).unwrap();
                assert_eq!(ig.dense_interval(), (t0, t));
                // The interpolant is exact at both ends and close in between.
                ig.dense(t, &mut y);
                assert!((y[0] - x[0]).abs() + (y[1] - x[1]).abs() < 1e-15);
                ig.dense(t0, &mut y);
                assert!((y[0] - (t0).cos()).abs() < 1e-6);
                for m in 1..10 {
                    let tm = t0 + (t - t0) * m as f64 / 10.0;
                    ig.dense(tm, &mut y);
                    // Error relative to the step's own error: compare with the exact
                    // solution through the step's start.
                    worst[k] = worst[k].max((y[0] - tm.cos()).abs());
                }
            }
        }
        // Global error O(h^5) of the step plus O(h^5) of the interpolant: halving h
        // divides it by about 2^4..2^5.
        let ratio = worst[0] / worst[1];
        assert!(ratio > 12.0 && ratio < 40.0, "{worst:?} ratio {ratio}");
        assert!(worst[0] < 1e-5, "{worst:?}");
    }

    #[test]
    fn instants_a_few_ulps_apart_are_merged() {
        let mut sys = Oscillator {
            max_reach: f64::INFINITY,
            t_accepted: 0.0,
        };
        let mut ig = Dopri5::new(2, Options::default());
        let (mut t, mut x) = (0.0, [1.0, 0.0]);
        // 9 x 0.002 = 0.018000000000000002, a breakpoint at 0.018: both instants are one.
        ig.integrate_to(&mut sys, &mut t, &mut x, 9.0 * 0.002)
            .unwrap();
        ig.integrate_to(&mut sys, &mut t, &mut x, 0.018).unwrap();
        ig.integrate_to(&mut sys, &mut t, &mut x, 0.018 + 1e-17)
            .unwrap();
        // Thousands of breakpoints on an irregular grid.
        let mut tb = t;
        for n in 0..5000 {
            tb += 1e-4 * (1.0 + 0.5 * ((n * 7919) % 13) as f64 / 13.0);
            ig.integrate_to(&mut sys, &mut t, &mut x, tb).unwrap();
            ig.integrate_to(&mut sys, &mut t, &mut x, tb * (1.0 + f64::EPSILON))
                .unwrap();
        }
        assert!((x[0] - t.cos()).abs() < 1e-7, "{}", x[0] - t.cos());
    }

    #[test]
    fn a_snapshot_continues_bit_for_bit() {
        let mut sys = Oscillator {
            max_reach: f64::INFINITY,
            t_accepted: 0.0,
        };
        let mut ig = Dopri5::new(2, Options::default());
        let (mut t, mut x) = (0.0, [1.0, 0.0]);
        ig.integrate_to(&mut sys, &mut t, &mut x, 0.7).unwrap();
        let snap = ig.snapshot();
        let (t0, x0) = (t, x);
        ig.integrate_to(&mut sys, &mut t, &mut x, 2.0).unwrap();
        let mut other = Dopri5::new(2, Options::default());
        other.restore(&snap);
        let (mut t2, mut x2) = (t0, x0);
        other.integrate_to(&mut sys, &mut t2, &mut x2, 2.0).unwrap();
        assert_eq!((t2, x2.map(f64::to_bits)), (t, x.map(f64::to_bits)));
    }

    /// The error norm is a root mean square: four copies of a system take exactly the steps
    /// of one, and a far too large first step is cut down in a few rejections (the factor
    /// 0.9 err^(-1/5), clamped).
    #[test]
    fn error_norm_and_step_control() {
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
            let mut ig = Dopri5::new(
                2 * n,
                Options {
                    h_init: 10.0,
                    ..Options::default()
                },
            );
            let mut x: Vec<f64> = (0..n).flat_map(|_| [1.0, 0.0]).collect();
            let mut t = 0.0;
            ig.integrate_to(&mut Copies(n), &mut t, &mut x, 5.0)
                .unwrap();
            (ig.stats, x)
        };
        let (one, x1) = run(1);
        let (four, x4) = run(4);
        assert_eq!((one.accepted, one.rejected), (four.accepted, four.rejected));
        // (the same to rounding: the sum of the squares is taken in another order)
        assert!((x1[0] - x4[6]).abs() < 1e-14 && (x1[1] - x4[7]).abs() < 1e-14);
        // Measured: 7 (from h = 10 s to the 0.1 s the tolerance allows); with a fixed factor
        // 0.9 it would take about 45.
        assert!(one.rejected <= 10, "{one:?}");
    }

    /// A non-autonomous problem (the stage times c_i matter): y' = y cos t, y = exp(sin t).
    #[test]
    fn non_autonomous_problem_to_tolerance() {
        struct Forced;
        impl System for Forced {
            fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
                dx[0] = x[0] * t.cos();
                Ok(())
            }
        }
        // Fixed steps of 0.05 s (a tolerance that never binds): the global error of a 5th
        // order method, which wrong stage times would spoil (the error control would hide
        // them by taking more steps).
        let mut ig = Dopri5::new(
            1,
            Options {
                rtol: 1.0,
                atol: 1.0,
                h_init: 0.05,
                h_max: 0.05,
                ..Options::default()
            },
        );
        let (mut t, mut x) = (0.0, [1.0]);
        ig.integrate_to(&mut Forced, &mut t, &mut x, 10.0).unwrap();
        let exact = 10.0f64.sin().exp();
        // Measured 9.1e-11; with the stage time c2 = 1 instead of 1/5, 7.0e-9.
        assert!((x[0] - exact).abs() < 1e-9, "{}", x[0] - exact);
    }

    #[test]
    fn discards_shrink_the_step() {
        let mut sys = Oscillator {
            max_reach: 0.01,
            t_accepted: 0.0,
        };
        let mut ig = Dopri5::new(
            2,
            Options {
                h_init: 0.5,
                ..Options::default()
            },
        );
        let (mut t, mut x) = (0.0, [1.0, 0.0]);
        ig.integrate_to(&mut sys, &mut t, &mut x, 1.0).unwrap();
        assert!(ig.stats.discarded > 0);
        assert!((x[0] - 1.0f64.cos()).abs() < 1e-7);
    }

    #[test]
    fn a_system_that_always_discards_underflows() {
        struct Never;
        impl System for Never {
            fn derivatives(&mut self, t: f64, _x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
                dx[0] = 1.0;
                if t > 0.0 {
                    Err(EvalError::Discard("never".into()))
                } else {
                    Ok(())
                }
            }
        }
        let mut ig = Dopri5::new(1, Options::default());
        let (mut t, mut x) = (0.0, [0.0]);
        let e = ig
            .integrate_to(&mut Never, &mut t, &mut x, 1.0)
            .unwrap_err();
        assert!(matches!(e, Failure::StepSizeUnderflow { .. }), "{e}");
    }
}
