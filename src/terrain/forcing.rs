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

    /// The forces on both wheels at time t [N], each harmonic's sine computed once: the
    /// same numbers as [`SoilForcing::force`] for wheels 0 and 1.
    #[inline]
    pub fn forces(&self, t: Real) -> [Real; 2] {
        let s1 = (self.omega1 * t + self.rho).sin();
        let s2 = (self.omega2 * t + self.rho).sin();
        [
            self.delta1 * s1 + self.delta2[0] * s2,
            self.delta1 * s1 + self.delta2[1] * s2,
        ]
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_wheels_at_once_are_each_wheel_bit_for_bit() {
        let f = SoilForcing {
            delta1: 10.0,
            delta2: [0.5, 1.5],
            rho: 0.7,
            ..SoilForcing::default()
        };
        for k in 0..1000 {
            let t = 0.0137 * f64::from(k);
            let both = f.forces(t);
            assert_eq!(both[0].to_bits(), f.force(0, t).to_bits(), "t = {t}");
            assert_eq!(both[1].to_bits(), f.force(1, t).to_bits(), "t = {t}");
        }
        assert_ne!(f.forces(1.0)[0], f.forces(1.0)[1]);
    }
}
