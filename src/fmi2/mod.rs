//! The FMI 2.0 Model Exchange interface (C ABI) around the pure model.
mod fmu_state;
mod functions;
mod guard;
pub mod guid;
mod instance;
mod ops;
mod state;
pub mod types;

pub use self::functions::*;
pub use self::state::ModelState;

include!(concat!(env!("OUT_DIR"), "/guid.rs"));
