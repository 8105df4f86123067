//! Event indicators in Co-Simulation: after every internal step of the embedded solver the
//! indicators are evaluated at the accepted point; where one goes from >= 0 to < 0 and the
//! model reacts to it (a first warning, or the end of the run), the crossing is located on
//! the solver's dense output by bisection, so the reported time is the crossing's, not the
//! step's end.
use crate::fmu::{At, FmuModel, Reaction};
use crate::model::ModelError;

use super::instance::Problem;

/// The solver's dense output at a time, prepared on its first use.
pub type Dense<'a> = dyn FnMut(f64, &mut [f64]) -> Result<(), Problem> + 'a;

/// Relative width of the bracket at which a crossing counts as located.
const LOCATE_RTOL: f64 = 1e-13;

/// Scratch and memory of the watch (allocated once per instance).
pub struct Watch {
    /// Indicators at the last accepted point, and at the point being checked.
    z_prev: Vec<f64>,
    z: Vec<f64>,
    /// `z_prev` belongs to the solver's current trajectory.
    pub valid: bool,
    x: Vec<f64>,
    dx: Vec<f64>,
    u: Vec<f64>,
    /// A stop located ahead of the FMU's time (beyond the communication point): time and
    /// message.
    pub pending_stop: Option<(f64, String)>,
}

/// A located crossing the model reacts to.
pub struct Crossing {
    pub t: f64,
    pub indicator: usize,
    pub reaction: Reaction,
}

/// Where the watch evaluates: the model, its inputs (held, or ramped from `t0`) and discrete
/// states.
pub struct Inputs<'a> {
    pub t0: f64,
    pub u0: &'a [f64],
    pub du: &'a [f64],
    pub disc: &'a [f64],
}

/// What an FMU state keeps of the watch, so that a restored run locates and reports the
/// same crossings as an uninterrupted one.
#[derive(Clone, Debug, PartialEq)]
pub struct WatchMemory {
    pub valid: bool,
    pub z_prev: Vec<f64>,
    pub pending_stop: Option<(f64, String)>,
}

impl Watch {
    pub fn memory(&self) -> WatchMemory {
        WatchMemory {
            valid: self.valid,
            z_prev: self.z_prev.clone(),
            pending_stop: self.pending_stop.clone(),
        }
    }

    /// Back to a saved memory (of a watch of the same model).
    pub fn recall(&mut self, m: &WatchMemory) {
        self.valid = m.valid;
        self.z_prev.copy_from_slice(&m.z_prev);
        self.pending_stop.clone_from(&m.pending_stop);
    }

    pub fn new(nx: usize, nu: usize, nz: usize) -> Watch {
        Watch {
            z_prev: vec![0.0; nz],
            z: vec![0.0; nz],
            valid: false,
            x: vec![0.0; nx],
            dx: vec![0.0; nx],
            u: vec![0.0; nu],
            pending_stop: None,
        }
    }

    pub fn is_active(&self) -> bool {
        !self.z.is_empty()
    }

    /// Forget the trajectory (after a restart of the solver).
    pub fn restart(&mut self) {
        self.valid = false;
        self.pending_stop = None;
    }

    /// The indicators at (t, x) into `self.z` (the costly outputs only if the model asks).
    fn eval<M: FmuModel>(
        &mut self,
        model: &M,
        inputs: &Inputs,
        t: f64,
        x: &[f64],
    ) -> Result<(), ModelError> {
        for ((u, u0), du) in self.u.iter_mut().zip(inputs.u0).zip(inputs.du) {
            *u = u0 + du * (t - inputs.t0);
        }
        let at = At {
            t,
            x,
            u: &self.u,
            disc: inputs.disc,
        };
        let dx = &mut self.dx;
        let mut costly = || {
            let derived = model.derivatives(&at, dx)?;
            model.costly_outputs(&at, &derived)
        };
        model.event_indicators(&at, &mut costly, &mut self.z)
    }

    /// Indicator `i` at time `t` on the dense output.
    fn at_time<M: FmuModel>(
        &mut self,
        model: &M,
        inputs: &Inputs,
        dense: &mut Dense<'_>,
        t: f64,
        i: usize,
    ) -> Result<f64, Problem> {
        let mut x = std::mem::take(&mut self.x);
        let r = dense(t, &mut x).and_then(|_| Ok(self.eval(model, inputs, t, &x)?));
        self.x = x;
        r.map(|_| self.z[i])
    }

    /// Start watching at the solver's point (t, x), before its first step.
    pub fn start<M: FmuModel>(
        &mut self,
        model: &M,
        inputs: &Inputs,
        t: f64,
        x: &[f64],
        warned: &[bool],
    ) -> Result<Option<Crossing>, ModelError> {
        self.valid = true;
        if warned.iter().all(|w| *w) {
            return Ok(None);
        }
        self.eval(model, inputs, t, x)?;
        std::mem::swap(&mut self.z, &mut self.z_prev);
        // Already negative where the trajectory starts: the crossing is here.
        let first = self.z_prev.iter().position(|&z| z < 0.0);
        Ok(first.and_then(|i| reacting(model, i, t, self.z_prev[i], warned)))
    }

    /// After the solver accepted a step over `interval` ending at (t1, x1): the earliest
    /// crossing the model reacts to, located on `dense`.
    pub fn step<M: FmuModel>(
        &mut self,
        model: &M,
        inputs: &Inputs,
        interval: (f64, f64),
        x1: &[f64],
        dense: &mut Dense<'_>,
        warned: &[bool],
    ) -> Result<Option<Crossing>, Problem> {
        let (t0, t1) = interval;
        if warned.iter().all(|w| *w) {
            // Every indicator is retired (see `Instance::event_indicators`).
            return Ok(None);
        }
        self.eval(model, inputs, t1, x1).map_err(Problem::from)?;
        let mut found: Option<Crossing> = None;
        for i in 0..self.z.len() {
            let (before, after) = (self.z_prev[i], self.z[i]);
            if !(before >= 0.0 && after < 0.0) {
                continue;
            }
            if reacting(model, i, t1, after, warned).is_none() {
                continue;
            }
            let (mut lo, mut hi, mut z_hi) = (t0, t1, after);
            while hi - lo > LOCATE_RTOL * hi.abs().max(1.0) {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let zm = self.at_time(model, inputs, dense, mid, i)?;
                if zm < 0.0 {
                    hi = mid;
                    z_hi = zm;
                } else {
                    lo = mid;
                }
            }
            if found.as_ref().map_or(true, |c| hi < c.t) {
                if let Some(c) = reacting(model, i, hi, z_hi, warned) {
                    found = Some(c);
                }
            }
        }
        // The located points overwrote `z`: the indicators at t1 again, as the new memory.
        if found.is_some() {
            self.eval(model, inputs, t1, x1).map_err(Problem::from)?;
        }
        std::mem::swap(&mut self.z, &mut self.z_prev);
        Ok(found)
    }
}

/// The model's reaction to indicator `i` negative at `t`, unless it is nothing or a warning
/// already given.
fn reacting<M: FmuModel>(model: &M, i: usize, t: f64, z: f64, warned: &[bool]) -> Option<Crossing> {
    match model.on_negative_indicator(i, t, z) {
        Reaction::None => None,
        Reaction::Warn(_) if warned[i] => None,
        reaction => Some(Crossing {
            t,
            indicator: i,
            reaction,
        }),
    }
}
