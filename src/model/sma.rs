//! Constitutive laws of the actuators: the SMA springs (Falk polynomial, Eq. 27, scaled to an
//! energy in J) and the linear bias spring (Eq. 28 with the helical stiffness G d^4/(8 D^3 N)).
use super::math::{Real, Scalar};
use super::params::{BiasSpringParams, SmaSpringParams};
use std::f64::consts::PI;

/// One SMA helical spring. With gamma = s u the wire shear strain at extension u and
/// s = d_S / (pi D_S^2 N_S) (the paper's scaling factor), its energy is
/// E = V_eff (c1 (T - T_M) gamma^2 / 2 - c2 gamma^4 / 4 + c3 gamma^6 / 6),
/// V_eff = pi^2 d_S^2 D_S N_S / 8, so that the quadratic term is the helical-spring energy
/// (G d^4 / (8 D^3 N)) u^2 / 2 with G = c1 (T - T_M)  (docs/MODEL.md §3).
#[derive(Debug, Clone, Copy)]
pub struct SmaSpring {
    /// K1 = V_eff c1 s^2 [N/(m.K)].
    pub k1: Real,
    /// K2 = V_eff c2 s^4 [N/m^3].
    pub k2: Real,
    /// K3 = V_eff c3 s^6 [N/m^5].
    pub k3: Real,
    /// Martensite temperature [K].
    pub t_m: Real,
}

impl SmaSpring {
    pub fn new(p: &SmaSpringParams) -> Self {
        let s = p.d_s / (PI * p.big_d_s * p.big_d_s * p.n_s);
        let v_eff = PI * PI * p.d_s * p.d_s * p.big_d_s * p.n_s / 8.0;
        SmaSpring {
            k1: v_eff * p.c1 * s * s,
            k2: v_eff * p.c2 * s.powi(4),
            k3: v_eff * p.c3 * s.powi(6),
            t_m: p.t_m,
        }
    }

    /// Energy of one spring at extension u [m] and temperature T [K] (Eq. 27) [J].
    #[inline]
    pub fn energy<S: Scalar>(&self, u: S, t: S) -> S {
        let u2 = u * u;
        u2 * ((t - self.t_m) * (0.5 * self.k1) + u2 * (u2 * (self.k3 / 6.0) - self.k2 / 4.0))
    }

    /// Force dE/du of one spring [N].
    #[inline]
    pub fn force<S: Scalar>(&self, u: S, t: S) -> S {
        let u2 = u * u;
        u * ((t - self.t_m) * self.k1 + u2 * (u2 * self.k3 - self.k2))
    }

    /// dE/dT of one spring [J/K] (the thermal power term is this times dT/dt).
    #[inline]
    pub fn energy_t<S: Scalar>(&self, u: S) -> S {
        u * u * (0.5 * self.k1)
    }

    /// T_A - T_M = c2^2/(4 c1 c3): above T_M plus this only the austenite well remains [K].
    pub fn austenite_gap(&self) -> Real {
        self.k2 * self.k2 / (4.0 * self.k1 * self.k3)
    }
}

/// The axial bias spring: E = k u_E^2 / 2 with u_E = 2 (L2 - L2_0) (Eq. 28).
#[derive(Debug, Clone, Copy)]
pub struct BiasSpring {
    /// Helical stiffness k = G_E d_E^4 / (8 D_E^3 N_E) [N/m] (55.6 N/m for Table 2).
    pub k: Real,
    /// Free half-length L2_0 [m].
    pub l2_0: Real,
}

impl BiasSpring {
    pub fn new(p: &BiasSpringParams) -> Self {
        BiasSpring {
            k: p.g_e * p.d_e.powi(4) / (8.0 * p.big_d_e.powi(3) * p.n_e),
            l2_0: p.l2_0,
        }
    }

    /// Energy at half-length L2 [J].
    #[inline]
    pub fn energy<S: Scalar>(&self, l2: S) -> S {
        let u = (l2 - self.l2_0) * 2.0;
        u * u * (0.5 * self.k)
    }

    /// dE/dL2 [N].
    #[inline]
    pub fn force_l2<S: Scalar>(&self, l2: S) -> S {
        (l2 - self.l2_0) * (4.0 * self.k)
    }
}
