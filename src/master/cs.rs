//! The Co-Simulation master: a fixed communication step, Jacobi style (what fmpy's SSP
//! master does): at each communication point the connections are propagated from the
//! outputs every FMU holds, the signals are set with their slopes (first-order input
//! derivatives, where the FMU takes them), then every FMU does its fmi2DoStep.
use super::system::System;

pub struct CsSim<'a> {
    pub sys: System<'a>,
    pub t: f64,
    /// fmi2DoStep calls made (per FMU).
    pub steps: usize,
}

impl<'a> CsSim<'a> {
    /// Take an initialized system (see [`super::me::initialize`]) at t0.
    pub fn new(sys: System<'a>, t0: f64) -> CsSim<'a> {
        CsSim {
            sys,
            t: t0,
            steps: 0,
        }
    }

    /// One communication step of length h.
    pub fn step(&mut self, h: f64) -> Result<(), String> {
        let t = self.t;
        let at = |e: super::system::Failure| format!("at t = {t}: {e}");
        self.sys.apply_signals(t).map_err(at)?;
        self.sys.apply_signal_slopes(t).map_err(at)?;
        self.sys.propagate(t).map_err(at)?;
        for i in self.sys.fmus() {
            i.do_step(t, h).map_err(|e| format!("at t = {t}: {e}"))?;
        }
        self.steps += 1;
        self.t = t + h;
        Ok(())
    }

    /// Communication steps of at most `h` to `t_end` (the last one shortened to land on
    /// it; a remainder of a few ulps is merged into the step before it), then the
    /// connections propagated so that every value belongs to `t_end`.
    pub fn advance_to(&mut self, t_end: f64, h: f64) -> Result<(), String> {
        loop {
            let remaining = t_end - self.t;
            if remaining <= 1e-9 * h {
                break;
            }
            let hk = if remaining <= h * (1.0 + 1e-9) {
                remaining
            } else {
                h
            };
            self.step(hk)?;
        }
        self.sys
            .apply_signals(self.t)
            .and_then(|_| self.sys.propagate(self.t))
            .map_err(|e| format!("at t = {}: {e}", self.t))
    }
}
