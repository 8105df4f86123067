//! The Lyapunov spectrum from the tangent dynamics (Benettin, Galgani, Giorgilli & Strelcyn,
//! Meccanica 15, 1980): the variational equations Y' = J(x) Y integrated with the state, the
//! columns of J Y from the FMU's exact `fmi2GetDirectionalDerivative`, Y re-orthonormalised
//! by a QR decomposition every section period; the exponents are the mean growth rates
//! ln |R_ii| / T. Integrated beside them, the trace of J: by Liouville's formula the
//! exponents sum to its mean (the phase-space contraction rate), a check that can fail.
use nalgebra::DMatrix;

use super::instance::Interface;
use super::loader::Fmu;
use super::me::{evaluate, initialize, MeSim, Slices};
use super::run::{scenario_system, with_asymmetry};
use super::scenario::{Scenario, Where};
use super::system::{Failure, System};
use crate::integrate::{self, EvalError, Integrator, Options};

impl Spectrum {
    /// The Kaplan–Yorke (Lyapunov) dimension: j + (λ1 + … + λj) / |λ(j+1)| with j the
    /// largest count whose partial sum is not negative (0 when λ1 < 0; the number of
    /// exponents when every partial sum is non-negative).
    pub fn kaplan_yorke(&self) -> f64 {
        let mut sum = 0.0;
        for (j, &l) in self.exponents.iter().enumerate() {
            if sum + l < 0.0 {
                return j as f64 + sum / l.abs();
            }
            sum += l;
        }
        self.exponents.len() as f64
    }

    /// The exponents (largest first) and the mean trace from the growth between the
    /// re-orthonormalisations nearest t1 and t2: leaving out the first part of the window
    /// removes the finite-time offset of the tangent vectors' alignment.
    pub fn between(&self, t1: f64, t2: f64) -> Option<(Vec<f64>, f64)> {
        let at = |t: f64| {
            self.history
                .iter()
                .min_by(|a, b| (a.0 - t).abs().total_cmp(&(b.0 - t).abs()))
        };
        let (a, b) = (at(t1)?, at(t2)?);
        let dt = b.0 - a.0;
        if dt <= 0.0 {
            return None;
        }
        let mut e: Vec<f64> = a.1.iter().zip(&b.1).map(|(p, q)| (q - p) / dt).collect();
        e.sort_by(|x, y| y.total_cmp(x));
        Some((e, (b.2 - a.2) / dt))
    }
}

/// The result of [`spectrum`].
#[derive(Debug, Clone)]
pub struct Spectrum {
    /// The exponents [1/s], largest first.
    pub exponents: Vec<f64>,
    /// The mean trace of the Jacobian of the dynamic states over the same time [1/s].
    pub trace_mean: f64,
    /// The averaging time [s].
    pub time: f64,
    /// After each re-orthonormalisation: the time, the accumulated ln |R_ii| (in the order
    /// of the tangent vectors) and the accumulated integral of the trace.
    pub history: Vec<(f64, Vec<f64>, f64)>,
    /// Accepted steps of the augmented integration.
    pub steps: usize,
}

/// The robot's dynamic states: the radii, the speed, the yaw rate and the radial rates (the
/// position and the heading are neutral: nothing depends on them).
pub const ROBOT_DYNAMIC_STATES: [&str; 6] = ["R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot"];

/// State, variational matrix (column-major, k x k) and the integral of the trace.
struct Tangent<'s, 'a> {
    sys: &'s mut System<'a>,
    slices: Slices,
    n: usize,
    k: usize,
    known: Vec<u32>,
    unknown: Vec<u32>,
    unit: Vec<f64>,
    col: Vec<f64>,
}

fn eval_error(f: Failure) -> EvalError {
    match f {
        Failure::Discard(m) => EvalError::Discard(m),
        Failure::Fatal(m) => EvalError::Fatal(m),
    }
}

impl integrate::System for Tangent<'_, '_> {
    fn derivatives(&mut self, t: f64, z: &[f64], dz: &mut [f64]) -> Result<(), EvalError> {
        let (n, k) = (self.n, self.k);
        evaluate(self.sys, &self.slices, t, &z[..n], &mut dz[..n]).map_err(eval_error)?;
        let inst = self.sys.fmu(0).expect("the system's first node is the FMU");
        let call = |e: super::instance::CallError| eval_error(Failure::from(e));
        for c in 0..k {
            let (a, b) = (n + c * k, n + (c + 1) * k);
            inst.get_directional_derivative(&self.unknown, &self.known, &z[a..b], &mut dz[a..b])
                .map_err(call)?;
        }
        let mut trace = 0.0;
        for i in 0..k {
            self.unit.fill(0.0);
            self.unit[i] = 1.0;
            inst.get_directional_derivative(&self.unknown, &self.known, &self.unit, &mut self.col)
                .map_err(call)?;
            trace += self.col[i];
        }
        dz[n + k * k] = trace;
        Ok(())
    }

    fn accepted(&mut self, _t: f64, _x: &[f64]) -> Result<(), EvalError> {
        for i in self.sys.fmus() {
            let (event, stop) = i
                .completed_integrator_step()
                .map_err(|e| EvalError::Fatal(e.to_string()))?;
            if event || stop {
                return Err(EvalError::Fatal(format!(
                    "{} asked for an event: the spectrum needs a smooth system",
                    i.name
                )));
            }
        }
        Ok(())
    }
}

/// The spectrum of the `dynamic` states of a scenario's FMU, over the scenario's
/// `[analysis]` window (transient to window_end), re-orthonormalised every section period,
/// at the scenario's tolerances. Inputs must not depend on the states (no soil patches).
pub fn spectrum(fmu: &Fmu, sc: &Scenario, dynamic: &[&str]) -> Result<Spectrum, String> {
    if sc.forcing.is_some_and(|f| f.place == Where::Patches) {
        return Err("the spectrum needs inputs that depend on time only (no soil patches)".into());
    }
    let md = &fmu.md;
    let states = md.states();
    let n = states.len();
    let index = |name: &str| -> Result<usize, String> {
        states
            .iter()
            .position(|&s| md.variables[s].name == name)
            .ok_or_else(|| format!("{name} is not a state of {}", md.model_name))
    };
    let dyn_idx: Vec<usize> = dynamic.iter().map(|n| index(n)).collect::<Result<_, _>>()?;
    let k = dyn_idx.len();
    let known: Vec<u32> = dyn_idx
        .iter()
        .map(|&i| md.variables[states[i]].vr)
        .collect();
    let unknown: Vec<u32> = dyn_idx
        .iter()
        .map(|&i| md.variables[md.derivatives[i].index].vr)
        .collect();
    let options = Options {
        rtol: sc.rtol,
        atol: sc.atol,
        h_init: 1e-5,
        h_max: 2e-3,
        method: sc.method,
        ..Options::default()
    };
    // The same start as the scenario runs (the asymmetry as a start value of R_A).
    let shifted;
    let sc = if sc.asymmetry != 0.0 {
        shifted = with_asymmetry(fmu, None, sc, Interface::ModelExchange)?;
        &shifted
    } else {
        sc
    };
    let mut sys = scenario_system(fmu, sc, Interface::ModelExchange)?;
    initialize(&mut sys, 0.0, sc.stop_time, None)?;
    let mut sim = MeSim::new(sys, 0.0, sc.stop_time, options)?;
    sim.advance_to(sc.transient)?;
    let (mut t, t_end, period) = (sim.t, sc.window_end, sc.section_period);
    let mut z = vec![0.0; n + k * k + 1];
    z[..n].copy_from_slice(&sim.x);
    for i in 0..k {
        z[n + i * k + i] = 1.0;
    }
    let mut tangent = Tangent {
        sys: &mut sim.sys,
        slices: vec![(0, 0..n)],
        n,
        k,
        known,
        unknown,
        unit: vec![0.0; k],
        col: vec![0.0; k],
    };
    let mut ig = Integrator::for_tolerance(z.len(), options).without_dense_output();
    let t0 = t;
    let mut sums = vec![0.0; k];
    let mut history = Vec::new();
    while t_end - t > 1e-9 * period {
        let t_next = (t + period).min(t_end);
        ig.integrate_to(&mut tangent, &mut t, &mut z, t_next)
            .map_err(|e| e.to_string())?;
        let y = DMatrix::from_column_slice(k, k, &z[n..n + k * k]);
        let qr = y.qr();
        let (q, r) = (qr.q(), qr.r());
        for i in 0..k {
            let d = r[(i, i)];
            if !(d.is_finite() && d != 0.0) {
                return Err(format!("the tangent vectors degenerated at t = {t}"));
            }
            sums[i] += d.abs().ln();
            let sign = d.signum();
            for row in 0..k {
                z[n + i * k + row] = q[(row, i)] * sign;
            }
        }
        ig.restart();
        history.push((t, sums.clone(), z[n + k * k]));
    }
    let time = t - t0;
    if time <= 0.0 {
        return Err("the [analysis] window is empty".into());
    }
    let mut exponents: Vec<f64> = sums.iter().map(|s| s / time).collect();
    exponents.sort_by(|a, b| b.total_cmp(a));
    for i in sim.sys.fmus() {
        i.terminate().map_err(|e| e.to_string())?;
    }
    Ok(Spectrum {
        exponents,
        trace_mean: z[n + k * k] / time,
        time,
        history,
        steps: ig.stats().accepted,
    })
}

#[cfg(test)]
mod tests {
    use super::Spectrum;

    fn of(exponents: &[f64]) -> f64 {
        Spectrum {
            exponents: exponents.to_vec(),
            trace_mean: exponents.iter().sum(),
            time: 1.0,
            history: Vec::new(),
            steps: 0,
        }
        .kaplan_yorke()
    }

    #[test]
    fn the_kaplan_yorke_dimension() {
        // The hyperchaotic calibration setting (docs/REPRODUCTION.md): 37.0 + 16.3 - 1.5 -
        // 19.8 - 27.4 = 4.6 >= 0, then -48.8: 5 + 4.6 / 48.8.
        let d = of(&[37.0, 16.3, -1.5, -19.8, -27.4, -48.8]);
        assert!((d - (5.0 + 4.6 / 48.8)).abs() < 1e-12, "{d}");
        // A stable point: 0; a limit cycle (0, negatives): 1; Lorenz-like: 2 + l1 / |l3|.
        assert_eq!(of(&[-0.9, -20.0]), 0.0);
        assert_eq!(of(&[0.0, -1.0, -2.0]), 1.0);
        assert!((of(&[0.9, 0.0, -14.5]) - (2.0 + 0.9 / 14.5)).abs() < 1e-12);
        // Every partial sum non-negative: the whole space.
        assert_eq!(of(&[1.0, 0.5]), 2.0);
    }
}
