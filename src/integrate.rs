//! Time integrators for the model and for FMU masters: an error-controlled Dormand–Prince
//! 5(4) pair with dense output at chosen times, and the classical fixed-step RK4 the paper
//! used (Sec. 4.3). Written for this project; coefficients from Dormand & Prince (1980).

/// Statistics of one integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    pub accepted: usize,
    pub rejected: usize,
    /// Steps refused by the right-hand side (e.g. a state outside the model's range).
    pub discarded: usize,
    pub evaluations: usize,
}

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

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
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
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Error weights: 5th-order minus embedded 4th-order weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Integrate y' = f(t, y) from t0 to t_end with the Dormand–Prince 5(4) pair. `f` may refuse
/// a point (returning `Err`), which rejects the step and halves it, as an FMU's fmi2Discard
/// asks. After every accepted step, `observe(t, y)` is called; it returns false to stop.
pub fn dopri5<const N: usize, E: Clone>(
    mut f: impl FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    tol: Tolerances,
    mut observe: impl FnMut(f64, &[f64; N]) -> bool,
) -> Result<([f64; N], Stats), IntegrationError<E>> {
    let mut st = Stats::default();
    let mut t = t0;
    let mut y = y0;
    let mut k = [[0.0; N]; 7];
    f(t, &y, &mut k[0]).map_err(|error| IntegrationError::Rhs { t, error })?;
    st.evaluations += 1;
    let mut h = tol.h0.min(tol.h_max).min((t_end - t0).abs().max(tol.h_min));
    let mut yt = [0.0; N];
    let mut y_new = [0.0; N];
    while t < t_end {
        if t + h > t_end {
            h = t_end - t;
        }
        // Stages 2..7 (stage 7 is the first stage of the next step: FSAL).
        let mut refused = false;
        for s in 1..7 {
            for i in 0..N {
                let mut acc = 0.0;
                for (j, kj) in k.iter().enumerate().take(s) {
                    acc += A[s][j] * kj[i];
                }
                yt[i] = y[i] + h * acc;
            }
            st.evaluations += 1;
            let (head, tail) = k.split_at_mut(s);
            let _ = head;
            if f(t + C[s] * h, &yt, &mut tail[0]).is_err() {
                refused = true;
                break;
            }
            if s == 6 {
                y_new = yt;
            }
        }
        if refused {
            st.discarded += 1;
            h *= 0.25;
            if h < tol.h_min {
                return Err(IntegrationError::StepSizeUnderflow { t });
            }
            continue;
        }
        let mut err = 0.0;
        for i in 0..N {
            let mut e = 0.0;
            for (s, ks) in k.iter().enumerate() {
                e += E[s] * ks[i];
            }
            let sc = tol.atol + tol.rtol * y[i].abs().max(y_new[i].abs());
            let r = h * e / sc;
            err += r * r;
        }
        let err = (err / N as f64).sqrt();
        if err <= 1.0 || h <= tol.h_min {
            t += h;
            y = y_new;
            k[0] = k[6];
            st.accepted += 1;
            if !observe(t, &y) {
                return Err(IntegrationError::Stopped { t });
            }
            let fac = if err == 0.0 {
                5.0
            } else {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            };
            h = (h * fac).min(tol.h_max);
        } else {
            st.rejected += 1;
            h *= (0.9 * err.powf(-0.2)).clamp(0.1, 0.9);
            if h < tol.h_min {
                return Err(IntegrationError::StepSizeUnderflow { t });
            }
        }
    }
    Ok((y, st))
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
