//! The origami-wheel robot of Fonseca & Savi (Int. J. Non-Linear Mech. 125, 2020) as a pure
//! Rust model ([`model`]) and as FMUs: the model trait and variable-table types
//! ([`fmu`]), the FMI 2.0 layer over them ([`fmi2`]) and the FMI 3.0 layer ([`fmi3`]), the robot's table and trait
//! implementation ([`robot_fmu`]), packaging and the integrators and scenario files used by
//! the masters. The SMA heater ([`heater`]), the steering controller ([`steering`]) and the
//! soil patches ([`terrain`]) are the other models of the coupled system. The shared libraries themselves are the crates
//! under `fmus/`.
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod heater;
pub mod heater_fmu;
pub mod integrate;
pub mod master;
pub mod model;
pub mod packaging;
pub mod platform;
pub mod plot;
pub mod profile;
pub mod profile_fmu;
pub mod robot_fmu;
pub mod ssp;
pub mod steering;
pub mod steering_fmu;
pub mod terrain;
pub mod terrain_fmu;

/// The C types crate, for the code [`fmi2_functions!`] generates in the FMU crates.
pub use libc;
