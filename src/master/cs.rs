//! The Co-Simulation master: a fixed communication step, Jacobi style (what fmpy's SSP
//! master does): at each communication point the connections are propagated from the
//! outputs every FMU holds, the signals are set with their slopes (first-order input
//! derivatives, where the FMU takes them), then every FMU does its fmi2DoStep.
//!
//! An fmi2DoStep that returns fmi2Discard ends the run where that FMU stopped
//! (fmi2LastSuccessfulTime), with its message ([`CsSim::stopped`]); the other FMUs are then at
//! the end of the communication step.
use super::system::System;

pub struct CsSim<'a> {
    pub sys: System<'a>,
    pub t: f64,
    /// fmi2DoStep calls made (per FMU).
    pub steps: usize,
    /// The run ended early (an FMU discarded a step): time and message.
    pub stopped: Option<(f64, String)>,
}

impl<'a> CsSim<'a> {
    /// Take an initialized system (see [`super::me::initialize`]) at t0.
    pub fn new(sys: System<'a>, t0: f64) -> CsSim<'a> {
        CsSim {
            sys,
            t: t0,
            steps: 0,
            stopped: None,
        }
    }

    /// One communication step of length h.
    pub fn step(&mut self, h: f64) -> Result<(), String> {
        let t = self.t;
        let at = |e: super::system::Failure| format!("at t = {t}: {e}");
        self.sys.apply_signals(t).map_err(at)?;
        self.sys.apply_signal_slopes(t).map_err(at)?;
        self.sys.propagate(t).map_err(at)?;
        let mut stopped = None;
        for i in self.sys.fmus() {
            match i.do_step(t, h) {
                Ok(()) => {}
                Err(e) if e.is_discard() && stopped.is_none() => {
                    let ts = i
                        .last_successful_time()
                        .map_err(|e| format!("at t = {t}: {e}"))?;
                    let why = e.message.clone().unwrap_or_else(|| e.to_string());
                    stopped = Some((ts, format!("{}: {why}", i.name)));
                }
                Err(e) => return Err(format!("at t = {t}: {e}")),
            }
        }
        self.steps += 1;
        if let Some((ts, m)) = stopped {
            self.t = ts;
            self.stopped = Some((ts, m));
            return Ok(());
        }
        self.t = t + h;
        Ok(())
    }

    /// Communication steps of at most `h` to `t_end` (the last one shortened to land on
    /// it; a remainder of a few ulps is merged into the step before it), then the
    /// connections propagated so that every value belongs to `t_end`.
    pub fn advance_to(&mut self, t_end: f64, h: f64) -> Result<(), String> {
        while self.stopped.is_none() {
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
        if self.stopped.is_some() {
            return Ok(());
        }
        self.sys
            .apply_signals(self.t)
            .and_then(|_| self.sys.propagate(self.t))
            .map_err(|e| format!("at t = {}: {e}", self.t))
    }
}
