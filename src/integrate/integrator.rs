//! The error-controlled integrator the masters and the Co-Simulation FMU use: Dormand–Prince
//! 5(4) or 8(5,3), chosen by the relative tolerance.
use super::dop853::Dop853;
use super::dopri5::{Dopri5, EvalError, Failure, Options, Stats, System};
use super::snapshot::{Method, Snapshot};

/// From this relative tolerance down the 8th-order pair is used. On the robot (Fig. 25,
/// 1 s, `examples/integrators.rs`) it takes fewer evaluations at every tolerance measured,
/// 1e-6 to 1e-12 (0.67 to 0.28 times those of the 5(4) pair, 0.61 at 1e-8), with a
/// smaller error; the threshold stays below the scenarios' own 1e-8 so that their runs, and
/// the results recorded from them, are unchanged.
pub const DOP853_FROM_RTOL: f64 = 1e-9;

/// The method [`Integrator::for_tolerance`] picks for a relative tolerance.
pub fn method_for(rtol: f64) -> Method {
    if rtol <= DOP853_FROM_RTOL {
        Method::Dop853
    } else {
        Method::Dopri5
    }
}

/// One of the two pairs behind the same interface.
pub struct Integrator {
    pair: Pair,
    /// Whether [`Integrator::dense`] is wanted (DOP853 skips its extra stages otherwise).
    dense_output: bool,
}

// One integrator per simulation, never moved in a hot path: no box needed.
#[allow(clippy::large_enum_variant)]
enum Pair {
    Dopri5(Dopri5),
    Dop853(Dop853),
}

/// The same call on whichever pair it is.
macro_rules! each {
    ($self:expr, $ig:ident => $e:expr) => {
        match $self {
            Pair::Dopri5($ig) => $e,
            Pair::Dop853($ig) => $e,
        }
    };
}

impl Integrator {
    /// `options.method`, or the method for `options.rtol` ([`method_for`]).
    pub fn for_tolerance(nx: usize, options: Options) -> Integrator {
        Integrator::with_method(options.chosen_method(), nx, options)
    }

    pub fn dopri5(nx: usize, options: Options) -> Integrator {
        Integrator {
            pair: Pair::Dopri5(Dopri5::new(nx, options)),
            dense_output: true,
        }
    }

    /// DOP853 with its 7th-order dense output.
    pub fn dop853(nx: usize, options: Options) -> Integrator {
        Integrator {
            pair: Pair::Dop853(Dop853::new(nx, options)),
            dense_output: true,
        }
    }

    pub fn with_method(method: Method, nx: usize, options: Options) -> Integrator {
        match method {
            Method::Dopri5 => Integrator::dopri5(nx, options),
            Method::Dop853 => Integrator::dop853(nx, options),
        }
    }

    /// For callers that never look inside a step: [`Integrator::prepare_dense`] then does
    /// nothing and [`Integrator::dense`] is cubic for DOP853 (Dopri5's costs nothing). Kept
    /// when the method changes.
    pub fn without_dense_output(mut self) -> Integrator {
        self.dense_output = false;
        if let Pair::Dop853(ig) = &mut self.pair {
            ig.set_dense_output(false);
        }
        self
    }

    /// Whether [`Integrator::dense`] (after [`Integrator::prepare_dense`]) is of the
    /// method's full order where that is above the interpolant every pair has: DOP853 with
    /// its 7th-order extension.
    pub fn full_order_dense_output(&self) -> bool {
        self.dense_output && self.method() == Method::Dop853
    }

    pub fn method(&self) -> Method {
        match self.pair {
            Pair::Dopri5(_) => Method::Dopri5,
            Pair::Dop853(_) => Method::Dop853,
        }
    }

    pub fn options(&self) -> Options {
        each!(&self.pair, ig => ig.options)
    }

    pub fn stats(&self) -> Stats {
        each!(&self.pair, ig => ig.stats)
    }

    pub fn stats_mut(&mut self) -> &mut Stats {
        each!(&mut self.pair, ig => &mut ig.stats)
    }

    pub fn nx(&self) -> usize {
        each!(&self.pair, ig => ig.nx())
    }

    /// New tolerances, and the method they call for ([`method_for`], unless the options
    /// name one). Returns whether the method changed: then the dense output and the kept
    /// derivative are gone (the next step starts afresh), the statistics and the proposed
    /// step are kept.
    pub fn set_tolerances(&mut self, rtol: f64, atol: f64) -> bool {
        let options = Options {
            rtol,
            atol,
            ..self.options()
        };
        let switched = self.switch_to(options.chosen_method(), options);
        each!(&mut self.pair, ig => ig.options = options);
        switched
    }

    /// Replace the integrator by one of `method` (if it is another), keeping statistics,
    /// proposed step and dense-output setting.
    fn switch_to(&mut self, method: Method, options: Options) -> bool {
        if method == self.method() {
            return false;
        }
        let (stats, h, dense) = (self.stats(), self.next_step(), self.dense_output);
        *self = Integrator::with_method(method, self.nx(), options);
        if !dense {
            self.dense_output = false;
            if let Pair::Dop853(ig) = &mut self.pair {
                ig.set_dense_output(false);
            }
        }
        *self.stats_mut() = stats;
        self.set_next_step(h);
        true
    }

    pub fn restart(&mut self) {
        each!(&mut self.pair, ig => ig.restart())
    }

    pub fn next_step(&self) -> f64 {
        each!(&self.pair, ig => ig.next_step())
    }

    pub fn set_next_step(&mut self, h: f64) {
        each!(&mut self.pair, ig => ig.set_next_step(h))
    }

    pub fn integrate_to<S: System>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        x: &mut [f64],
        t_end: f64,
    ) -> Result<(), Failure> {
        each!(&mut self.pair, ig => ig.integrate_to(sys, t, x, t_end))
    }

    pub fn same_instant(&self, t: f64, t_end: f64) -> bool {
        each!(&self.pair, ig => ig.same_instant(t, t_end))
    }

    pub fn step<S: System>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        x: &mut [f64],
        t_limit: f64,
    ) -> Result<(), Failure> {
        each!(&mut self.pair, ig => ig.step(sys, t, x, t_limit))
    }

    /// Make [`Integrator::dense`] full order inside the last accepted step (DOP853 evaluates
    /// its 3 extra stages once; nothing to do for Dopri5). The system is then no longer at
    /// the accepted point.
    pub fn prepare_dense<S: System>(&mut self, sys: &mut S) -> Result<(), EvalError> {
        match &mut self.pair {
            Pair::Dopri5(_) => Ok(()),
            Pair::Dop853(ig) => ig.prepare_dense(sys),
        }
    }

    /// The solution at `t` inside the last accepted step; full order after
    /// [`Integrator::prepare_dense`].
    pub fn dense(&self, t: f64, out: &mut [f64]) {
        each!(&self.pair, ig => ig.dense(t, out))
    }

    pub fn dense_interval(&self) -> (f64, f64) {
        each!(&self.pair, ig => ig.dense_interval())
    }

    pub fn snapshot(&self) -> Snapshot {
        each!(&self.pair, ig => ig.snapshot())
    }

    /// Restore a snapshot, switching to its method if needed (same state size).
    pub fn restore(&mut self, s: &Snapshot) {
        self.switch_to(s.method, self.options());
        each!(&mut self.pair, ig => ig.restore(s))
    }
}
