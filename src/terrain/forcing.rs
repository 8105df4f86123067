//! The soil force of Sec. 5 of the paper on the radius coordinate of a wheel.
use crate::model::{ModelError, Real};

/// F_i(t) = delta1 sin(omega1 t + rho) + delta2_i sin(omega2 t + rho) on wheel i (A = 0,
/// B = 1) [N]; positive opens the wheel. Defaults: the paper's delta1 = 10 N,
/// omega1 = 200 rad/s, omega2 = 300 rad/s, delta2 = 0, rho = 0 (Figs. 14-18).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoilForcing {
    /// Amplitude of the first harmonic [N].
    pub delta1: Real,
    /// Angular frequency of the first harmonic [rad/s].
    pub omega1: Real,
    /// Amplitude of the second harmonic on wheels A and B [N].
    pub delta2: [Real; 2],
    /// Angular frequency of the second harmonic [rad/s].
    pub omega2: Real,
    /// Phase of both harmonics [rad].
    pub rho: Real,
}

impl Default for SoilForcing {
    fn default() -> Self {
        SoilForcing {
            delta1: 10.0,
            omega1: 200.0,
            delta2: [0.0; 2],
            omega2: 300.0,
            rho: 0.0,
        }
    }
}

impl SoilForcing {
    /// The force on wheel `wheel` (0: A, 1: B) at time t [N].
    pub fn force(&self, wheel: usize, t: Real) -> Real {
        self.delta1 * (self.omega1 * t + self.rho).sin()
            + self.delta2[wheel] * (self.omega2 * t + self.rho).sin()
    }

    /// Every number finite, or the error naming the first that is not.
    pub fn check(&self) -> Result<(), ModelError> {
        super::finite_parameters([
            ("delta1", self.delta1),
            ("omega1", self.omega1),
            ("delta2_A", self.delta2[0]),
            ("delta2_B", self.delta2[1]),
            ("omega2", self.omega2),
            ("rho", self.rho),
        ])
    }
}
