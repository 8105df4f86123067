//! Convenience front ends on fixed-size states: [`dopri5`] (closures over the [`Dopri5`]
//! engine) and the classical fixed-step RK4 step the paper used (Sec. 4.3).
use super::dopri5::{Dopri5, EvalError, Failure, Options, Stats, System};

/// Why an integration stopped early.
#[derive(Debug, Clone, PartialEq)]
pub enum IntegrationError<E> {
    /// The step size fell below the minimum at time t.
    StepSizeUnderflow { t: f64 },
    /// The right-hand side failed at the initial point (nothing to retry).
    Rhs { t: f64, error: E },
    /// The observer asked to stop.
    Stopped { t: f64 },
}

/// Tolerances and limits of [`dopri5`].
#[derive(Debug, Clone, Copy)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: f64,
    /// Largest step [s].
    pub h_max: f64,
    /// Initial step [s].
    pub h0: f64,
    /// Smallest step before giving up [s].
    pub h_min: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            rtol: 1e-8,
            atol: 1e-10,
            h_max: 1e-2,
            h0: 1e-5,
            h_min: 1e-14,
        }
    }
}

/// Integrate y' = f(t, y) from t0 to t_end with the Dormand–Prince 5(4) pair of
/// [`Dopri5`]. `f` may refuse a point (returning `Err`), which rejects the step and retries it
/// shorter, as an FMU's fmi2Discard asks. After every accepted step, `observe(t, y)` is called;
/// it returns false to stop.
pub fn dopri5<const N: usize, E>(
    f: impl FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    tol: Tolerances,
    observe: impl FnMut(f64, &[f64; N]) -> bool,
) -> Result<([f64; N], Stats), IntegrationError<E>> {
    struct Closures<F, O, E> {
        f: F,
        observe: O,
        last_error: Option<E>,
        stopped: bool,
    }
    impl<const N: usize, E, F, O> System for (Closures<F, O, E>, [(); N])
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
        O: FnMut(f64, &[f64; N]) -> bool,
    {
        fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), EvalError> {
            let (x, dx): (&[f64; N], &mut [f64; N]) = match (x.try_into(), dx.try_into()) {
                (Ok(x), Ok(dx)) => (x, dx),
                _ => return Err(EvalError::Fatal("state of the wrong length".into())),
            };
            (self.0.f)(t, x, dx).map_err(|e| {
                self.0.last_error = Some(e);
                EvalError::Discard("refused by the right-hand side".into())
            })
        }
        fn accepted(&mut self, t: f64, x: &[f64]) -> Result<(), EvalError> {
            let x: &[f64; N] = x
                .try_into()
                .map_err(|_| EvalError::Fatal("length".into()))?;
            if (self.0.observe)(t, x) {
                Ok(())
            } else {
                self.0.stopped = true;
                Err(EvalError::Fatal("stopped by the observer".into()))
            }
        }
    }
    let mut sys = (
        Closures {
            f,
            observe,
            last_error: None,
            stopped: false,
        },
        [(); N],
    );
    let options = Options {
        rtol: tol.rtol,
        atol: tol.atol,
        h_init: tol.h0,
        h_min: tol.h_min,
        h_max: tol.h_max,
        method: None,
    };
    let mut ig = Dopri5::new(N, options);
    let (mut t, mut y) = (t0, y0);
    match ig.integrate_to(&mut sys, &mut t, &mut y, t_end) {
        Ok(()) => Ok((y, ig.stats)),
        Err(Failure::StepSizeUnderflow { t, .. }) => Err(IntegrationError::StepSizeUnderflow { t }),
        Err(Failure::Fatal { t, .. }) if sys.0.stopped => Err(IntegrationError::Stopped { t }),
        Err(Failure::Fatal { t, message }) => match sys.0.last_error.take() {
            Some(error) => Err(IntegrationError::Rhs { t, error }),
            None => panic!("integration failed without an error of the right-hand side: {message}"),
        },
    }
}

/// One classical RK4 step of size h.
pub fn rk4_step<const N: usize, E>(
    f: &mut impl FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
    t: f64,
    y: &[f64; N],
    h: f64,
) -> Result<[f64; N], E> {
    let mut k1 = [0.0; N];
    let mut k2 = [0.0; N];
    let mut k3 = [0.0; N];
    let mut k4 = [0.0; N];
    let mut yt = [0.0; N];
    f(t, y, &mut k1)?;
    for i in 0..N {
        yt[i] = y[i] + 0.5 * h * k1[i];
    }
    f(t + 0.5 * h, &yt, &mut k2)?;
    for i in 0..N {
        yt[i] = y[i] + 0.5 * h * k2[i];
    }
    f(t + 0.5 * h, &yt, &mut k3)?;
    for i in 0..N {
        yt[i] = y[i] + h * k3[i];
    }
    f(t + h, &yt, &mut k4)?;
    let mut out = [0.0; N];
    for i in 0..N {
        out[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator: closed form cos/sin; the error must follow the tolerance.
    #[test]
    fn dopri5_matches_closed_form_and_tightens_with_tolerance() {
        let w = 7.0;
        let f = |_t: f64, y: &[f64; 2], d: &mut [f64; 2]| -> Result<(), ()> {
            d[0] = y[1];
            d[1] = -w * w * y[0];
            Ok(())
        };
        let mut errs = vec![];
        for rtol in [1e-6, 1e-9] {
            let tol = Tolerances {
                rtol,
                atol: rtol * 1e-2,
                h_max: 1.0,
                ..Default::default()
            };
            let (y, st) = dopri5(f, 0.0, [1.0, 0.0], 3.0, tol, |_, _| true).unwrap();
            let e = (y[0] - (w * 3.0).cos()).abs() + (y[1] + w * (w * 3.0).sin()).abs() / w;
            assert!(st.accepted > 10);
            errs.push(e);
        }
        assert!(errs[0] < 1e-4, "{errs:?}");
        assert!(errs[1] < 1e-7 && errs[1] < errs[0] / 100.0, "{errs:?}");
    }

    type Rhs1<'a> = dyn FnMut(f64, &[f64; 1], &mut [f64; 1]) -> Result<(), ()> + 'a;

    #[test]
    fn rk4_is_fourth_order() {
        let mut f = |_t: f64, y: &[f64; 1], d: &mut [f64; 1]| -> Result<(), ()> {
            d[0] = -y[0];
            Ok(())
        };
        let run = |f: &mut Rhs1, n: usize| {
            let h = 1.0 / n as f64;
            let mut y = [1.0];
            let mut g = |t: f64, y: &[f64; 1], d: &mut [f64; 1]| f(t, y, d);
            for i in 0..n {
                y = rk4_step(&mut g, i as f64 * h, &y, h).unwrap();
            }
            (y[0] - (-1.0f64).exp()).abs()
        };
        let e1 = run(&mut f, 10);
        let e2 = run(&mut f, 20);
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.2, "order {order}");
    }

    #[test]
    fn refused_points_shrink_the_step() {
        // y' = -y from 1; the right-hand side refuses y < 0, which the stages of a first
        // step of 10 s reach. Those steps must be refused and retried smaller.
        let f = |_t: f64, y: &[f64; 1], d: &mut [f64; 1]| -> Result<(), &'static str> {
            if y[0] < 0.0 {
                return Err("out of range");
            }
            d[0] = -y[0];
            Ok(())
        };
        let tol = Tolerances {
            h0: 10.0,
            h_max: 10.0,
            ..Default::default()
        };
        let (y, st) = dopri5(f, 0.0, [1.0], 20.0, tol, |_, _| true).unwrap();
        assert!(st.discarded > 0, "{st:?}");
        assert!((y[0] - (-20.0f64).exp()).abs() < 1e-9, "{}", y[0]);
    }
}
