//! The FMI 3.0 view of a model's variable table: value references, types and array sizes.
//!
//! * A scalar keeps its table position as value reference (the same as in FMI 2.0).
//! * An array ([`ArrayGroup`]) takes the value reference of its first element; the value
//!   references of its other elements are not used in FMI 3.0.
//! * The independent variable `time` comes after the table, then one local variable per
//!   event indicator (FMI 3.0 names event indicators by variable).
use crate::fmi2::instance::Problem;
use crate::fmu::{Access, ArrayGroup, FmuModel, Variable};

/// An FMI 3.0 variable.
pub enum Var3<M: FmuModel + 'static> {
    Scalar(u32, &'static Variable<M>),
    Array(&'static ArrayGroup, &'static Variable<M>),
    Time,
    Indicator(usize),
}

/// The FMI 3.0 type of a table entry.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Type3 {
    Float64,
    Int32,
    /// Enumerations are read and written with fmi3GetInt64 / fmi3SetInt64.
    Enumeration,
}

pub fn type_of<M: FmuModel>(v: &Variable<M>) -> Type3 {
    match v.access {
        Access::Integer {
            enumeration: Some(_),
            ..
        } => Type3::Enumeration,
        Access::Integer { .. } | Access::InputsHeld => Type3::Int32,
        _ => Type3::Float64,
    }
}

/// Value reference of the independent variable `time`.
pub fn time_vr<M: FmuModel>() -> u32 {
    M::info().variables.len() as u32
}

/// Value reference of the variable of event indicator `i`.
pub fn indicator_vr<M: FmuModel>(i: usize) -> u32 {
    time_vr::<M>() + 1 + i as u32
}

/// The array that table entry `vr` belongs to, with the element's index.
pub fn array_of<M: FmuModel>(vr: u32) -> Option<(&'static ArrayGroup, usize)> {
    M::info()
        .arrays
        .iter()
        .find_map(|g| g.index_of(vr).map(|k| (g, k)))
}

pub fn lookup3<M: FmuModel>(vr: u32) -> Result<Var3<M>, Problem> {
    let info = M::info();
    let n = info.variables.len() as u32;
    if vr < n {
        let v = &info.variables[vr as usize];
        return match array_of::<M>(vr) {
            Some((g, 0)) => Ok(Var3::Array(g, v)),
            Some((g, k)) => Err(Problem::error(format!(
                "value reference {vr} is not an FMI 3.0 variable: it is element {} of the \
                 array {} (value reference {})",
                k + 1,
                g.name,
                g.first
            ))),
            None => Ok(Var3::Scalar(vr, v)),
        };
    }
    if vr == n {
        return Ok(Var3::Time);
    }
    let i = (vr - n - 1) as usize;
    if i < info.event_indicators.len() {
        return Ok(Var3::Indicator(i));
    }
    Err(Problem::error(format!(
        "unknown value reference {vr} (this model has 0..{})",
        n as usize + info.event_indicators.len()
    )))
}

impl<M: FmuModel> Var3<M> {
    pub fn name(&self) -> &'static str {
        match self {
            Var3::Scalar(_, v) => v.name,
            Var3::Array(g, _) => g.name,
            Var3::Time => "time",
            Var3::Indicator(i) => M::info().event_indicators[*i].0,
        }
    }

    pub fn ty(&self) -> Type3 {
        match self {
            Var3::Scalar(_, v) | Var3::Array(_, v) => type_of(*v),
            Var3::Time | Var3::Indicator(_) => Type3::Float64,
        }
    }

    /// Number of values (elements) of the variable.
    pub fn size(&self) -> usize {
        match self {
            Var3::Array(g, _) => g.len,
            _ => 1,
        }
    }

    /// Whether the variable has a start value (the only ones readable in Instantiated).
    pub fn has_start(&self) -> bool {
        match self {
            Var3::Scalar(_, v) | Var3::Array(_, v) => matches!(
                v.access,
                Access::Input(_) | Access::State(_) | Access::Param { .. } | Access::Integer { .. }
            ),
            Var3::Time | Var3::Indicator(_) => false,
        }
    }
}
