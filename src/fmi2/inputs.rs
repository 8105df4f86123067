//! Setting inputs: the checks a value must pass (finite, inside its declared range, accepted by
//! the model) and what happens to one that fails them, as the `invalid_inputs` parameter says
//! (refuse the call, or hold the previous value and report it). A held value changes nothing,
//! so it keeps the cached results and the Co-Simulation solver's step; holds are counted
//! (`inputs_held`) and the same input cannot be held more than [`MAX_CONSECUTIVE_HOLDS`] times
//! in a row.
use super::instance::{FmiResult, Instance, Problem};
use super::ops::OK;
use crate::fmu::{Access, FmuModel, InvalidInputs, Variable, MAX_CONSECUTIVE_HOLDS};

/// "a .. b", ">= a", "<= b" or "any finite value": the declared range of a variable.
pub(crate) fn bounds_text<M: FmuModel>(v: &Variable<M>) -> String {
    match (v.min, v.max) {
        (Some(a), Some(b)) => format!("{a:?} .. {b:?}"),
        (Some(a), None) => format!(">= {a:?}"),
        (None, Some(b)) => format!("<= {b:?}"),
        (None, None) => "any finite value".into(),
    }
}

/// Why `value` cannot be given to `v`, judged on the value alone (finite, declared range).
pub(crate) fn value_problem<M: FmuModel>(v: &Variable<M>, value: f64) -> Option<String> {
    if !value.is_finite() {
        Some(format!("{} = {value:?} is not a finite number", v.name))
    } else if !v.in_bounds(value) {
        Some(format!(
            "{} = {value:?} is outside its physical range ({} {})",
            v.name,
            bounds_text(v),
            v.unit
        ))
    } else {
        None
    }
}

impl<M: FmuModel> Instance<M> {
    /// Whether input values that cannot be used are held rather than refused.
    pub(crate) fn holds_invalid_inputs(&self) -> bool {
        M::policy(&self.params).invalid_inputs == InvalidInputs::Hold
    }

    /// The hot path of a master's every evaluation: inputs only (no parameter or state among
    /// them); the cache stays when the values are the same bits. With `invalid_inputs =
    /// refuse` the caller has checked each value against its range.
    pub(crate) fn set_inputs(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        let same = vrs
            .iter()
            .zip(values)
            .all(|(&vr, v)| self.u[input_index::<M>(vr)].to_bits() == v.to_bits());
        if same {
            self.usable(vrs);
            return OK;
        }
        self.u_new.copy_from_slice(&self.u);
        for (&vr, &value) in vrs.iter().zip(values) {
            self.u_new[input_index::<M>(vr)] = value;
        }
        let status = self.accept_inputs(vrs, values)?;
        // Every value held: nothing changed (the cache and the solver's step stay).
        if !same_bits(&self.u_new, &self.u) {
            std::mem::swap(&mut self.u, &mut self.u_new);
            self.invalidate();
        }
        Ok(status)
    }

    /// `u_new` holds `u` with the inputs among `vrs` set to `values`: leave it as it is when
    /// the model accepts it, or refuse (`invalid_inputs = refuse`), or rebuild it from `u`
    /// value by value, holding each value that cannot be used and reporting it (`hold`; the
    /// call returns fmi2OK, and fmi2Error after [`MAX_CONSECUTIVE_HOLDS`] holds of one input
    /// in a row).
    pub(crate) fn accept_inputs(&mut self, vrs: &[u32], values: &[f64]) -> FmiResult {
        if !self.holds_invalid_inputs() {
            M::check_inputs(&self.u_new)?;
            return OK;
        }
        let values_usable = vrs.iter().zip(values).all(|(&vr, &value)| {
            let v = &M::info().variables[vr as usize];
            !matches!(v.access, Access::Input(_)) || value_problem(v, value).is_none()
        });
        if values_usable && M::check_inputs(&self.u_new).is_ok() {
            self.usable(vrs);
            return OK;
        }
        // Off the hot path: one input at a time, each checked with the ones taken before it.
        self.u_new.copy_from_slice(&self.u);
        let mut holds = std::mem::take(&mut self.holds);
        let mut reports = Vec::new();
        let mut refused = None;
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = &M::info().variables[vr as usize];
            let Access::Input(i) = v.access else { continue };
            let held = self.u_new[i];
            let reason = value_problem(v, value).or_else(|| {
                self.u_new[i] = value;
                M::check_inputs(&self.u_new).err().map(|e| {
                    self.u_new[i] = held;
                    e.to_string()
                })
            });
            let Some(reason) = reason else {
                holds[i] = 0;
                continue;
            };
            if holds[i] >= MAX_CONSECUTIVE_HOLDS {
                refused.get_or_insert(format!(
                    "{reason}; {} was already held {MAX_CONSECUTIVE_HOLDS} times in a row \
                     (invalid_inputs = hold holds an input at most {MAX_CONSECUTIVE_HOLDS} \
                     times in a row): its source is broken",
                    v.name
                ));
                continue;
            }
            holds[i] += 1;
            reports.push(format!(
                "{reason}; invalid_inputs = hold: {} keeps {held:?} {} (hold {} of at most \
                 {MAX_CONSECUTIVE_HOLDS} in a row)",
                v.name, v.unit, holds[i]
            ));
        }
        self.holds = holds;
        if let Some(why) = refused {
            return Err(Problem::error(why));
        }
        self.inputs_held += reports.len() as u64;
        for r in &reports {
            self.report(r);
        }
        OK
    }

    /// The inputs among `vrs` were given usable values: their runs of holds end.
    #[inline]
    pub(crate) fn usable(&mut self, vrs: &[u32]) {
        if self.holds.iter().any(|&n| n > 0) {
            for &vr in vrs {
                if let Access::Input(i) = M::info().variables[vr as usize].access {
                    self.holds[i] = 0;
                }
            }
        }
    }
}

/// Bitwise equality (0.0 and -0.0, which a model may treat differently, differ).
pub(crate) fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// The input index of a value reference known to be an input.
fn input_index<M: FmuModel>(vr: u32) -> usize {
    match M::info().variables[vr as usize].access {
        Access::Input(i) => i,
        _ => unreachable!("only inputs here"),
    }
}
