//! Dormand–Prince 8(5,3) with error control and 7th-order dense output (Hairer, Nørsett &
//! Wanner, "Solving ODEs I", 2nd ed., §II.5 for the pair, §II.10 for the error estimate and
//! the continuous extension; coefficients in [`super::dop853_tableau`]).
//!
//! The method advances with the 8th-order solution. Its error estimate combines the
//! embedded 5th- and 3rd-order solutions, err = err5² / sqrt(err5² + 0.01 err3²) (§II.10):
//! asymptotically of order 8 like the step, but robust when err5 happens to be small.
//!
//! Stage 12 of the step is evaluated at t + h but not at the new point, so after the error
//! test f is evaluated at the new point: it is the first stage of the next step (13
//! evaluations of which 12 are new per step). After every accepted step the system was last
//! evaluated exactly at the accepted state (an FMU's CompletedIntegratorStep and GetReal see
//! that state).
//!
//! The 7th-order dense output needs 3 more stages inside the step. They are evaluated only
//! when the step's interior is asked for ([`Dop853::prepare_dense`], before
//! [`Dop853::dense`]): a master that lands on its output points, or that looks inside a
//! step only where an event indicator changed sign, pays 12 evaluations per step, not 15.
//! Until then (and with [`Dop853::set_dense_output`] off) `dense` is the cubic Hermite
//! interpolant of the step's ends.
//!
//! A system may refuse a point (`EvalError::Discard`) at any of these evaluations: nothing
//! is committed before all of them succeeded, and the step is retried 4 times shorter.
use super::dop853_tableau::{A, ALL, B, BHH, C, D, E5, STAGES};
use super::dopri5::{EvalError, Failure, Options, Stats, System};
use super::snapshot::{Method, Snapshot};

/// Index of the stage that holds f at the new point.
const NEW_POINT: usize = STAGES;
/// Dense-output coefficient vectors.
const TERMS: usize = 8;

/// Step-size factor after a step with scaled error `err`: 0.9 err^(-1/8) (the method's
/// error is O(h^8)), limited to [0.2, 6] after an acceptance (6: the DOP853 code's growth
/// limit) and to [0.1, 0.9] after a rejection, as in [`super::Dopri5`].
fn step_factor(err: f64, accepted: bool) -> f64 {
    if accepted {
        if err == 0.0 {
            6.0
        } else {
            (0.9 * err.powf(-0.125)).clamp(0.2, 6.0)
        }
    } else if err.is_finite() {
        (0.9 * err.powf(-0.125)).clamp(0.1, 0.9)
    } else {
        0.1
    }
}

pub struct Dop853 {
    pub options: Options,
    pub stats: Stats,
    /// The step to try next.
    h: f64,
    /// Stages 0..=11, f at the new point (12), the dense-output stages (13..=15).
    k: [Vec<f64>; ALL],
    stage: Vec<f64>,
    x_new: Vec<f64>,
    /// `k[0]` holds f(t, x) at the current point.
    fsal: bool,
    /// The 7th-order dense output is wanted ([`Dop853::prepare_dense`] computes it).
    dense_output: bool,
    /// The last accepted step's 3 extra stages are still to be evaluated: `rcont` holds the
    /// Hermite terms only, `k` the step's stages with f at the new point in `k[0]` and f at
    /// its start in `k[NEW_POINT]`.
    dense_pending: bool,
    /// Dense output of the last accepted step [t_old, t_old + h_old].
    rcont: [Vec<f64>; TERMS],
    t_old: f64,
    h_old: f64,
}

impl Dop853 {
    /// An integrator with the 7th-order dense output.
    pub fn new(nx: usize, options: Options) -> Dop853 {
        Dop853 {
            options,
            stats: Stats::default(),
            h: options.h_init,
            k: std::array::from_fn(|_| vec![0.0; nx]),
            stage: vec![0.0; nx],
            x_new: vec![0.0; nx],
            fsal: false,
            dense_output: true,
            dense_pending: false,
            rcont: std::array::from_fn(|_| vec![0.0; nx]),
            t_old: 0.0,
            h_old: 0.0,
        }
    }

    /// Whether [`Dop853::prepare_dense`] computes the 7th-order dense output (3 more
    /// evaluations per step it is called for). Without it, [`Dop853::dense`] is the cubic
    /// Hermite interpolant of the step's ends (3rd order).
    pub fn set_dense_output(&mut self, on: bool) {
        self.dense_output = on;
        if !on {
            self.dense_pending = false;
        }
    }

    /// Make [`Dop853::dense`] 7th order inside the last accepted step: its 3 extra stages,
    /// evaluated once (nothing to do when they were, or when the dense output is off).
    /// Afterwards the system was last evaluated inside the step, not at the accepted point.
    /// An evaluation the system refuses leaves the cubic Hermite interpolant.
    pub fn prepare_dense<S: System>(&mut self, sys: &mut S) -> Result<(), EvalError> {
        if !self.dense_pending {
            return Ok(());
        }
        self.dense_pending = false;
        let (t, h) = (self.t_old, self.h_old);
        // The stages as the step had them (f at its start in k[0], at the new point in
        // k[NEW_POINT]), the start state from the Hermite terms.
        self.k.swap(0, NEW_POINT);
        let x = std::mem::take(&mut self.rcont[0]);
        let mut r = Ok(());
        for s in NEW_POINT + 1..ALL {
            r = self.eval_stage(sys, t, &x, h, s);
            if r.is_err() {
                break;
            }
        }
        self.rcont[0] = x;
        if r.is_ok() {
            self.high_order_terms(h);
        }
        self.k.swap(0, NEW_POINT);
        r
    }

    pub fn dense_output(&self) -> bool {
        self.dense_output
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

    /// Set the next trial step; non-positive or non-finite values fall back to the initial
    /// step.
    pub fn set_next_step(&mut self, h: f64) {
        self.h = super::dopri5::trial_step(h, self.options.h_init);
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
    /// or less than the smallest step).
    pub fn same_instant(&self, t: f64, t_end: f64) -> bool {
        super::dopri5::same_instant(t, t_end, self.options.h_min)
    }

    /// One accepted step from (t, x), at most to `t_limit` (landing exactly on it when the
    /// step would reach it or leave a sliver before it), rejected and discarded trials
    /// retried shorter. Afterwards [`Dop853::dense`] interpolates inside the step.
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
        // The stages are overwritten from here: the last step's dense output stays cubic.
        self.dense_pending = false;
        if !self.fsal {
            self.eval(sys, *t, x, 0)
                .map_err(|e| super::dopri5::fatal_or_discard_at_start(*t, e))?;
            self.fsal = true;
        }
        if self.same_instant(*t, t_limit) {
            // Merge the instants: a first-order move over a gap of a few ulps.
            let gap = (t_limit - *t).max(0.0);
            self.dense_from(*t, x, gap);
            for (xi, ki) in x.iter_mut().zip(&self.k[0]) {
                *xi += gap * ki;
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
            let t_new = if last { t_limit } else { *t + h };
            let trial = self.try_step(sys, *t, x, h).and_then(|err| {
                if err <= 1.0 {
                    self.complete(sys, *t, x, h, t_new)?;
                }
                Ok(err)
            });
            match trial {
                Ok(err) if err <= 1.0 => {
                    x.copy_from_slice(&self.x_new);
                    self.k.swap(0, NEW_POINT);
                    *t = t_new;
                    self.stats.accepted += 1;
                    sys.accepted(t_new, x).map_err(|e| Failure::Fatal {
                        t: t_new,
                        message: super::dopri5::eval_message(e),
                    })?;
                    let fac = step_factor(err, true);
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
                    self.h = h * step_factor(err, false);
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

    /// After a trial step passed the error test: f at the new point, and the Hermite terms
    /// of the dense output (its 7th-order terms wait for [`Dop853::prepare_dense`]).
    fn complete<S: System>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        h: f64,
        t_new: f64,
    ) -> Result<(), EvalError> {
        self.eval_new_point(sys, t_new)?;
        self.dense_coefficients(t, x, h);
        self.dense_pending = self.dense_output;
        Ok(())
    }

    fn eval_new_point<S: System>(&mut self, sys: &mut S, t_new: f64) -> Result<(), EvalError> {
        let x_new = std::mem::take(&mut self.x_new);
        let r = self.eval(sys, t_new, &x_new, NEW_POINT);
        self.x_new = x_new;
        r
    }

    /// Stage s from (t, x) with step h: f(t + c_s h, x + h sum_j a_sj k_j).
    fn eval_stage<S: System>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        h: f64,
        s: usize,
    ) -> Result<(), EvalError> {
        stage_point(s, &self.k, x, h, &mut self.stage);
        let stage = std::mem::take(&mut self.stage);
        let r = self.eval(sys, t + C[s] * h, &stage, s);
        self.stage = stage;
        r
    }

    /// The continuous extension of the step just accepted from (t, x) with length h, while
    /// `k` holds the stages and `x_new` the new point (§II.6): the Hermite terms, exact at
    /// both ends; the 4 terms of the 7th-order extension are zero until
    /// [`Dop853::prepare_dense`].
    #[allow(clippy::needless_range_loop)]
    fn dense_coefficients(&mut self, t: f64, x: &[f64], h: f64) {
        for i in 0..x.len() {
            let dy = self.x_new[i] - x[i];
            let bspl = h * self.k[0][i] - dy;
            self.rcont[0][i] = x[i];
            self.rcont[1][i] = dy;
            self.rcont[2][i] = bspl;
            self.rcont[3][i] = dy - h * self.k[NEW_POINT][i] - bspl;
        }
        for r in &mut self.rcont[4..] {
            r.fill(0.0);
        }
        self.t_old = t;
        self.h_old = h;
    }

    /// The 4 terms of the 7th-order extension from all 16 stages (in the step's order).
    fn high_order_terms(&mut self, h: f64) {
        let (lo, hi) = self.rcont.split_at_mut(4);
        let n = lo[0].len();
        let k: [&[f64]; ALL] = std::array::from_fn(|j| &self.k[j][..n]);
        for (d, r) in D.iter().zip(hi.iter_mut()) {
            for (i, ri) in r[..n].iter_mut().enumerate() {
                *ri = weighted_sum::<ALL>(d, &k, i) * h;
            }
        }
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
        let s = if self.h_old > 0.0 {
            (t - self.t_old) / self.h_old
        } else {
            1.0
        };
        let s1 = 1.0 - s;
        let r = &self.rcont;
        for (i, o) in out.iter_mut().enumerate() {
            let high = r[4][i] + s * (r[5][i] + s1 * (r[6][i] + s * r[7][i]));
            *o = r[0][i] + s * (r[1][i] + s1 * (r[2][i] + s * (r[3][i] + s1 * high)));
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
            method: Method::Dop853,
            h: self.h,
            t_old: self.t_old,
            h_old: self.h_old,
            rcont: self.rcont.iter().flatten().copied().collect(),
            fsal: self.fsal.then(|| self.k[0].clone()),
        }
    }

    /// Restore a [`Dop853::snapshot`] (of an integrator of the same size and method).
    pub fn restore(&mut self, s: &Snapshot) {
        assert_eq!(s.method, Method::Dop853, "a snapshot of another method");
        // A snapshot taken before `prepare_dense` holds the cubic Hermite terms: the stages
        // that would make them 7th order are not saved (no caller asks for the interior of
        // a step that ended where the snapshot was taken).
        self.dense_pending = false;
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

    /// One trial step of length h from (t, x): stages 1..=11, the new point in `x_new`;
    /// returns the scaled error norm.
    #[allow(clippy::needless_range_loop)]
    fn try_step<S: System>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        h: f64,
    ) -> Result<f64, EvalError> {
        for s in 1..STAGES {
            self.eval_stage(sys, t, x, h, s)?;
        }
        let o = &self.options;
        // State by state: the slope (b) into `x_new`, err5 (e) and err3 (b - bhh), each sum
        // in stage order with the zero weights left out at compile time.
        let n = x.len();
        let k: [&[f64]; STAGES] = std::array::from_fn(|j| &self.k[j][..n]);
        let x_new = &mut self.x_new[..n];
        let (mut sum5, mut sum3) = (0.0, 0.0);
        for i in 0..n {
            let slope = weighted_sum::<STAGES>(&B, &k, i);
            let e5 = weighted_sum::<STAGES>(&E5, &k, i);
            let mut e3 = slope;
            for &(j, b) in &BHH {
                e3 -= b * k[j][i];
            }
            x_new[i] = x[i] + h * slope;
            let scale = o.atol + o.rtol * x[i].abs().max(x_new[i].abs());
            sum5 += (e5 / scale) * (e5 / scale);
            sum3 += (e3 / scale) * (e3 / scale);
        }
        // err = h err5² / sqrt(err5² + 0.01 err3²), both as root mean squares (§II.10).
        let deno = sum5 + 0.01 * sum3;
        let deno = if deno > 0.0 { deno } else { 1.0 };
        let err = h * sum5 / (x.len().max(1) as f64 * deno).sqrt();
        Ok(if err.is_finite() { err } else { f64::INFINITY })
    }
}

/// sum_{j<S} w_j k_j[i] in stage order, the zero weights left out at compile time (`w` is
/// one of the tableau's constant rows).
#[inline(always)]
fn weighted_sum<const S: usize>(w: &[f64], k: &[&[f64]; S], i: usize) -> f64 {
    let mut acc = 0.0;
    for j in 0..S {
        if w[j] != 0.0 {
            acc += w[j] * k[j][i];
        }
    }
    acc
}

/// x + h sum_{j<S} A[S][j] k_j into `out`, state by state.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn stage_point_of<const S: usize>(k: &[Vec<f64>; ALL], x: &[f64], h: f64, out: &mut [f64]) {
    let n = out.len();
    let k: [&[f64]; S] = std::array::from_fn(|j| &k[j][..n]);
    for i in 0..n {
        out[i] = x[i] + h * weighted_sum::<S>(&A[S], &k, i);
    }
}

/// The point of stage `s` (1 ..= 11 in the step, 13 ..= 15 for the dense output; 12 is f at
/// the new point): [`stage_point_of`] for that stage.
fn stage_point(s: usize, k: &[Vec<f64>; ALL], x: &[f64], h: f64, out: &mut [f64]) {
    match s {
        1 => stage_point_of::<1>(k, x, h, out),
        2 => stage_point_of::<2>(k, x, h, out),
        3 => stage_point_of::<3>(k, x, h, out),
        4 => stage_point_of::<4>(k, x, h, out),
        5 => stage_point_of::<5>(k, x, h, out),
        6 => stage_point_of::<6>(k, x, h, out),
        7 => stage_point_of::<7>(k, x, h, out),
        8 => stage_point_of::<8>(k, x, h, out),
        9 => stage_point_of::<9>(k, x, h, out),
        10 => stage_point_of::<10>(k, x, h, out),
        11 => stage_point_of::<11>(k, x, h, out),
        13 => stage_point_of::<13>(k, x, h, out),
        14 => stage_point_of::<14>(k, x, h, out),
        15 => stage_point_of::<15>(k, x, h, out),
        _ => unreachable!("DOP853 has no stage point {s}"),
    }
}
