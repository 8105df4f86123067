//! Static equilibria of the symmetric wheel and the default initial state.
use super::error::ModelError;
use super::math::Real;
use super::robot::Robot;
use super::state::{idx, StateVec, NX};

impl Robot {
    /// dV/dR of one wheel in the symmetric configuration R_A = R_B = R at temperature T
    /// (actuators plus half the weight) [N].
    pub fn symmetric_radial_force(&self, r: Real, t: Real) -> Real {
        self.wheel.shape(r, t).force_r + 0.5 * self.m_t * self.p.g
    }

    /// Static equilibria of the symmetric wheel at temperature T, largest radius first:
    /// (radius, stable). Found by scanning dV/dR and bisecting each sign change.
    pub fn symmetric_equilibria(&self, t: Real) -> Vec<(Real, bool)> {
        let cell = &self.wheel.cell;
        let n = 4000;
        let lo = cell.r_closed + 1e-9;
        let hi = cell.r_open - 1e-9;
        let f = |r: Real| self.symmetric_radial_force(r, t);
        let mut out = Vec::new();
        let mut r_prev = hi;
        let mut f_prev = f(hi);
        for i in 1..=n {
            let r = hi - (hi - lo) * i as Real / n as Real;
            let fr = f(r);
            if fr == 0.0 || (fr < 0.0) != (f_prev < 0.0) {
                let (mut a, mut b) = (r, r_prev);
                let fa0 = fr;
                for _ in 0..200 {
                    let mid = 0.5 * (a + b);
                    if (f(mid) < 0.0) == (fa0 < 0.0) {
                        a = mid
                    } else {
                        b = mid
                    }
                }
                // Stable where dV/dR goes from negative (left) to positive (right).
                out.push((0.5 * (a + b), fa0 < 0.0));
            }
            r_prev = r;
            f_prev = fr;
        }
        out
    }

    /// The open (largest-radius) stable static equilibrium at temperature T, at rest.
    pub fn open_equilibrium(&self, t: Real) -> Option<Real> {
        self.symmetric_equilibria(t)
            .into_iter()
            .find(|&(_, stable)| stable)
            .map(|(r, _)| r)
    }

    /// The default initial state: at rest at the origin, heading +x, both wheels at the open
    /// cold (288 K) equilibrium.
    pub fn default_state(&self) -> Result<StateVec<Real>, ModelError> {
        let r = self
            .open_equilibrium(288.0)
            .ok_or(ModelError::InvalidParameter {
                name: "L1_0",
                value: self.p.sma.l1_0,
                reason: "no stable wheel equilibrium exists at 288 K",
            })?;
        let mut x = [0.0; NX];
        x[idx::R_A] = r;
        x[idx::R_B] = r;
        Ok(x)
    }
}
