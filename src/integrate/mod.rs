//! Time integrators for the model and for FMU masters (written for this project).
mod dop853;
mod dop853_tableau;
mod dopri5;
mod integrator;
mod simple;
mod snapshot;

pub use self::dop853::Dop853;
pub use self::dopri5::{eval_message, Dopri5, EvalError, Failure, Options, Stats, System};
pub use self::integrator::{method_for, Integrator, DOP853_FROM_RTOL};
pub use self::simple::{dopri5, rk4_step, IntegrationError, Tolerances};
pub use self::snapshot::{Method, Snapshot};
