//! The saved form of an error-controlled integrator (for FMU states), tagged with its method.

/// The Runge–Kutta pair of an integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Dormand–Prince 5(4), 4th-order dense output ([`super::Dopri5`]).
    Dopri5,
    /// Dormand–Prince 8(5,3), 7th-order dense output ([`super::Dop853`]).
    Dop853,
}

impl Method {
    /// The number of dense-output coefficient vectors the method keeps.
    pub fn dense_terms(self) -> usize {
        match self {
            Method::Dopri5 => 5,
            Method::Dop853 => 8,
        }
    }
}

/// What `snapshot` saves: enough to continue bit for bit.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub method: Method,
    pub h: f64,
    pub t_old: f64,
    pub h_old: f64,
    /// The dense-output coefficient vectors ([`Method::dense_terms`] of them), one after
    /// the other.
    pub rcont: Vec<f64>,
    /// f(t, x) at the end of the last step, if still valid.
    pub fsal: Option<Vec<f64>>,
}
