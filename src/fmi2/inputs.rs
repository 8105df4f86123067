//! Setting inputs: the checks a value must pass (finite, inside its declared range, accepted by
//! the model) and what happens to one that fails them, as the `invalid_inputs` parameter says
//! (refuse the call, or hold the previous value with a warning).
use super::instance::{FmiResult, Instance};
use super::ops::OK;
use super::types::fmi2Status;
use crate::fmu::{Access, FmuModel, InvalidInputs, Variable};

/// "a .. b", ">= a", "<= b" or "any finite value": the declared range of a variable.
pub(crate) fn bounds_text<M: FmuModel>(v: &Variable<M>) -> String {
    match (v.min, v.max) {
        (Some(a), Some(b)) => format!("{a} .. {b}"),
        (Some(a), None) => format!(">= {a}"),
        (None, Some(b)) => format!("<= {b}"),
        (None, None) => "any finite value".into(),
    }
}

/// Why `value` cannot be given to `v`, judged on the value alone (finite, declared range).
pub(crate) fn value_problem<M: FmuModel>(v: &Variable<M>, value: f64) -> Option<String> {
    if !value.is_finite() {
        Some(format!("{} = {value} is not a finite number", v.name))
    } else if !v.in_bounds(value) {
        Some(format!(
            "{} = {value} is outside its physical range ({} {})",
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
        M::invalid_inputs(&self.params) == InvalidInputs::Hold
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
            return OK;
        }
        self.u_new.copy_from_slice(&self.u);
        for (&vr, &value) in vrs.iter().zip(values) {
            self.u_new[input_index::<M>(vr)] = value;
        }
        let status = self.accept_inputs(vrs, values)?;
        std::mem::swap(&mut self.u, &mut self.u_new);
        self.invalidate();
        Ok(status)
    }

    /// `u_new` holds `u` with the inputs among `vrs` set to `values`: leave it as it is when
    /// the model accepts it, or refuse (`invalid_inputs = refuse`), or rebuild it from `u`
    /// value by value, holding each value that cannot be used and logging it (`hold`: the call
    /// then returns fmi2Warning).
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
            return OK;
        }
        // Off the hot path: one input at a time, each checked with the ones taken before it.
        self.u_new.copy_from_slice(&self.u);
        let mut status = fmi2Status::fmi2OK;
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
            if let Some(reason) = reason {
                status = fmi2Status::fmi2Warning;
                self.log(
                    fmi2Status::fmi2Warning,
                    &format!(
                        "{reason}; invalid_inputs = hold: {} keeps {held} {}",
                        v.name, v.unit
                    ),
                );
            }
        }
        Ok(status)
    }
}

/// The input index of a value reference known to be an input.
fn input_index<M: FmuModel>(vr: u32) -> usize {
    match M::info().variables[vr as usize].access {
        Access::Input(i) => i,
        _ => unreachable!("only inputs here"),
    }
}
