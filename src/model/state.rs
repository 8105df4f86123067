//! State vector and inputs of the robot model.
use super::error::ModelError;
use super::math::Real;

/// Number of continuous states.
pub const NX: usize = 9;

/// Indices into the state vector.
pub mod idx {
    /// Position of H (midpoint of the two wheel contacts) [m].
    pub const X: usize = 0;
    pub const Y: usize = 1;
    /// Yaw Phi [rad].
    pub const PHI: usize = 2;
    /// Wheel radii [m].
    pub const R_A: usize = 3;
    pub const R_B: usize = 4;
    /// Forward speed of H [m/s].
    pub const V: usize = 5;
    /// Yaw rate [rad/s].
    pub const PHI_DOT: usize = 6;
    /// Radius rates [m/s].
    pub const R_A_DOT: usize = 7;
    pub const R_B_DOT: usize = 8;
}

/// The continuous state (x, y, Phi, R_A, R_B, v, Phi_dot, R_A_dot, R_B_dot).
pub type StateVec<S> = [S; NX];

/// Inputs of the model (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs<S> {
    /// SMA temperatures of wheels A (left) and B (right) [K].
    pub t_a: S,
    pub t_b: S,
    /// Motor torques on the wheels (torque mode) [N.m].
    pub tau_a: S,
    pub tau_b: S,
    /// Soil forces on the radius coordinates [N] (positive opens the wheel).
    pub f_a: S,
    pub f_b: S,
    /// Forward-speed setpoint (speed mode) [m/s].
    pub v_ref: S,
}

impl<S: Copy> Inputs<S> {
    /// Every input through `f` (e.g. `Dual64::from`, to lift them to dual numbers).
    pub fn map<T>(&self, f: impl Fn(S) -> T) -> Inputs<T> {
        Inputs {
            t_a: f(self.t_a),
            t_b: f(self.t_b),
            tau_a: f(self.tau_a),
            tau_b: f(self.tau_b),
            f_a: f(self.f_a),
            f_b: f(self.f_b),
            v_ref: f(self.v_ref),
        }
    }
}

impl Default for Inputs<Real> {
    fn default() -> Self {
        Inputs {
            t_a: 288.0,
            t_b: 288.0,
            tau_a: 0.0,
            tau_b: 0.0,
            f_a: 0.0,
            f_b: 0.0,
            v_ref: 2.0,
        }
    }
}

impl Inputs<Real> {
    /// Reject NaN and infinities, naming the variable.
    #[inline]
    pub fn check(&self) -> Result<(), ModelError> {
        let values = [
            self.t_a, self.t_b, self.tau_a, self.tau_b, self.f_a, self.f_b, self.v_ref,
        ];
        // The names are only gathered for an error (this runs at every evaluation).
        if super::params_check::finite(&values) {
            return Ok(());
        }
        let named = [
            ("T_A", self.t_a),
            ("T_B", self.t_b),
            ("tau_A", self.tau_a),
            ("tau_B", self.tau_b),
            ("F_A", self.f_a),
            ("F_B", self.f_b),
            ("v_ref", self.v_ref),
        ];
        super::params_check::all_finite(named)
    }
}
