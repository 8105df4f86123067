//! The pure physics of the origami-wheel robot (Fonseca & Savi 2020): no FMI types here.
mod energy;
mod equilibrium;
mod error;
mod kinematics;
mod lagrange8;
mod math;
mod origami;
mod params;
pub mod params_check;
mod robot;
mod sma;
mod state;
mod wheel;

pub use self::error::ModelError;
pub use self::kinematics::{roll_geometry, RollGeometry};
pub use self::lagrange8::{ContactForces, Lagrange8, Lagrange8Solution};

pub use self::energy::{Outputs, PotentialParts, PowerBalance};
pub use self::math::{Real, Scalar};
pub use self::origami::{CellGeometry, CellShape};
pub use self::params::{
    BiasSpringParams, ChassisParams, DriveMode, OrigamiCellParams, RobotParams, SmaSpringParams,
    WheelParams,
};
pub use self::robot::{Derived, Robot};
pub use self::sma::{BiasSpring, SmaSpring};
pub use self::state::{idx, Inputs, StateVec, NX};
pub use self::wheel::{WheelInertia, WheelShape};
