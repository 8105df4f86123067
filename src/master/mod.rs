//! The one master of the project: the FMU loader ([`Fmu`], [`ModelDescription`]), systems
//! of FMUs and Rust blocks ([`System`]), the Model Exchange master ([`MeSim`], all states
//! in one error-controlled integrator) and the Co-Simulation master ([`CsSim`], fixed
//! communication step), input signals ([`Signal`]), the scenario format ([`Scenario`]),
//! scenario runs with Poincaré sections and Lyapunov exponents ([`run()`]), SSP archives
//! ([`ssp`]) and recorded results ([`Trajectory`]). The runner, the reproduction and the
//! system tests are front ends over it.
mod api;
mod cs;
mod description;
mod instance;
mod loader;
pub mod lyapunov;
mod me;
mod record;
pub mod regime;
pub mod run;
pub mod scenario;
mod signal;
pub mod ssp;
mod system;

pub use api::{status_name, Api, Status, DISCARD, ERROR, FATAL, OK, WARNING};
pub use cs::CsSim;
pub use description::{DefaultExperiment, ModelDescription, ScalarVariable, Unknown, VarType};
pub use instance::{CallError, Instance, Interface};
pub use loader::{file_uri, Fmu, PLATFORM};
pub use me::{initialize, MeSim};
pub use record::{Recorder, Trajectory};
pub use regime::Regime;
pub use run::{run, run_with, Run, RunOptions};
pub use scenario::Scenario;
pub use signal::{Analytic, Signal};
pub use system::{Block, Failure, Node, Port, System};
