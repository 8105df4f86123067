//! Energies (Eqs. 24-26), the terms of the power balance, and the outputs a user plots.
use super::error::ModelError;
use super::kinematics::roll_geometry;
use super::math::{Real, Scalar};
use super::robot::{Derived, Robot};
use super::state::{idx, Inputs, StateVec, NX};

/// Potential energy split by part [J].
#[derive(Debug, Clone, Copy, Default)]
pub struct PotentialParts<S = Real> {
    pub sma_a: S,
    pub sma_b: S,
    pub bias_a: S,
    pub bias_b: S,
    pub gravity: S,
}

impl<S: Scalar> PotentialParts<S> {
    pub fn total(&self) -> S {
        self.sma_a + self.sma_b + self.bias_a + self.bias_b + self.gravity
    }
}

/// The terms of the power balance dE/dt = P_motor + P_soil + P_thermal - P_diss [W].
#[derive(Debug, Clone, Copy, Default)]
pub struct PowerBalance {
    /// sum tau_i phi_i_dot.
    pub motor: Real,
    /// sum F_i R_i_dot.
    pub soil: Real,
    /// xi_w sum phi_i_dot^2 + xi sum R_i_dot^2 (>= 0).
    pub dissipated: Real,
    /// sum dE_SMA/dT_i T_i_dot (needs the temperature rates).
    pub thermal: Real,
}

/// Outputs a user plots (on any scalar type: dual numbers give their exact derivatives).
#[derive(Debug, Clone, Copy, Default)]
pub struct Outputs<S = Real> {
    pub theta: S,
    pub omega_a: S,
    pub omega_b: S,
    pub tau_a: S,
    pub tau_b: S,
    pub e_kin: S,
    pub e_pot: S,
    pub potential: PotentialParts<S>,
    /// World positions of the wheel contacts on the floor [m].
    pub contact_a: [S; 2],
    pub contact_b: [S; 2],
    /// World position of the axle midpoint G [m].
    pub g: [S; 3],
    /// Half-track w [m].
    pub half_track: S,
    /// SMA lengths L1 and bias-spring half-lengths L2 [m].
    pub l1_a: S,
    pub l1_b: S,
    /// Rates of the SMA lengths [m/s] (Eq. 5: L1 = 2 R sin(pi/8), so dL1/dt = 2 sin(pi/8)
    /// dR/dt); the heater's thermomechanical heat needs them.
    pub l1_a_dot: S,
    pub l1_b_dot: S,
    pub l2_a: S,
    pub l2_b: S,
    /// Input power of the motors and the soil, dissipated power [W].
    pub p_motor: S,
    pub p_soil: S,
    pub p_diss: S,
    /// The soil forces on the radius coordinates the equations saw [N] (F_A, F_B in Eq. 30).
    pub f_a: S,
    pub f_b: S,
}

impl Robot {
    /// Kinetic energy nu' M nu / 2 [J].
    pub fn kinetic_energy(&self, x: &StateVec<Real>) -> Real {
        self.kinetic_energy_of(x)
    }

    /// Kinetic energy for any scalar type (exact directional derivatives of `E_kin`).
    pub fn kinetic_energy_of<S: Scalar>(&self, x: &StateVec<S>) -> S {
        let (r_a, r_b) = (x[idx::R_A], x[idx::R_B]);
        // The mass matrix does not depend on temperature; any T gives the same inertia.
        let t = S::from(self.p.sma.t_m);
        let wa = self.wheel.shape(r_a, t);
        let wb = self.wheel.shape(r_b, t);
        let b = self.blocks(r_a, r_b, &wa.inertia, &wb.inertia);
        let (v, om, ra, rb) = (x[idx::V], x[idx::PHI_DOT], x[idx::R_A_DOT], x[idx::R_B_DOT]);
        (b.m[0] * v * v + b.m[1] * v * om * 2.0 + b.m[2] * om * om) * 0.5
            + (b.n[0] * ra * ra + b.n[1] * ra * rb * 2.0 + b.n[2] * rb * rb) * 0.5
    }

    /// Potential energy by part (Eq. 26) at temperatures T_A, T_B [J].
    pub fn potential_parts(&self, x: &StateVec<Real>, t_a: Real, t_b: Real) -> PotentialParts {
        let rg = roll_geometry(x[idx::R_A], x[idx::R_B], self.p.chassis.d);
        self.potential_parts_of(x, t_a, t_b, rg.h)
    }

    /// Potential energy by part for any scalar type, with G's height h = R cos(theta).
    fn potential_parts_of<S: Scalar>(
        &self,
        x: &StateVec<S>,
        t_a: S,
        t_b: S,
        h: S,
    ) -> PotentialParts<S> {
        let wa = self
            .wheel
            .energies(&self.wheel.shape(x[idx::R_A], t_a), t_a);
        let wb = self
            .wheel
            .energies(&self.wheel.shape(x[idx::R_B], t_b), t_b);
        PotentialParts {
            sma_a: wa.e_sma,
            sma_b: wb.e_sma,
            bias_a: wa.e_bias,
            bias_b: wb.e_bias,
            gravity: h * (self.m_t * self.p.g),
        }
    }

    /// Total mechanical energy E = T + V [J].
    pub fn energy(&self, x: &StateVec<Real>, t_a: Real, t_b: Real) -> Real {
        self.kinetic_energy(x) + self.potential_parts(x, t_a, t_b).total()
    }

    /// Terms of the power balance for given torques and temperature rates.
    pub fn power_balance(
        &self,
        x: &StateVec<Real>,
        u: &Inputs<Real>,
        tau: [Real; 2],
        t_rate: [Real; 2],
    ) -> PowerBalance {
        let (r_a, r_b) = (x[idx::R_A], x[idx::R_B]);
        let (v, om, ra, rb) = (x[idx::V], x[idx::PHI_DOT], x[idx::R_A_DOT], x[idx::R_B_DOT]);
        let w = roll_geometry(r_a, r_b, self.p.chassis.d).w;
        let oa = (v - w * om) / r_a;
        let ob = (v + w * om) / r_b;
        let wa = self.wheel.energies(&self.wheel.shape(r_a, u.t_a), u.t_a);
        let wb = self.wheel.energies(&self.wheel.shape(r_b, u.t_b), u.t_b);
        PowerBalance {
            motor: tau[0] * oa + tau[1] * ob,
            soil: u.f_a * ra + u.f_b * rb,
            dissipated: self.p.xi_w * (oa * oa + ob * ob) + self.p.xi * (ra * ra + rb * rb),
            thermal: wa.e_sma_t * t_rate[0] + wb.e_sma_t * t_rate[1],
        }
    }

    /// Everything a user plots, at one state (runs the derivatives for the applied torques).
    pub fn outputs(&self, x: &StateVec<Real>, u: &Inputs<Real>) -> Result<Outputs, ModelError> {
        let mut dx = [0.0; NX];
        let d = self.derivatives(x, u, &mut dx)?;
        Ok(self.outputs_with(x, u, &d))
    }

    /// The outputs from what [`Robot::derivatives`] (or `derivatives_unchecked` on dual
    /// numbers) returned at the same state and inputs: no second evaluation of the equations
    /// of motion.
    pub fn outputs_with<S: Scalar>(
        &self,
        x: &StateVec<S>,
        u: &Inputs<S>,
        d: &Derived<S>,
    ) -> Outputs<S> {
        let pot = self.potential_parts_of(x, u.t_a, u.t_b, d.roll.h);
        let wa = self.wheel.shape(x[idx::R_A], u.t_a);
        let wb = self.wheel.shape(x[idx::R_B], u.t_b);
        let (sphi, cphi) = x[idx::PHI].sin_cos();
        let (px, py) = (x[idx::X], x[idx::Y]);
        let (v, om) = (x[idx::V], x[idx::PHI_DOT]);
        let (ra, rb) = (x[idx::R_A_DOT], x[idx::R_B_DOT]);
        let w = d.roll.w;
        // Spin rates as in `power_balance` (Eqs. 15-16).
        let oa = (v - w * om) / x[idx::R_A];
        let ob = (v + w * om) / x[idx::R_B];
        Outputs {
            theta: d.roll.theta(),
            omega_a: d.omega_a,
            omega_b: d.omega_b,
            tau_a: d.tau_a,
            tau_b: d.tau_b,
            e_kin: self.kinetic_energy_of(x),
            e_pot: pot.total(),
            potential: pot,
            contact_a: [px - w * sphi, py + w * cphi],
            contact_b: [px + w * sphi, py - w * cphi],
            g: [px - d.roll.sigma * sphi, py + d.roll.sigma * cphi, d.roll.h],
            half_track: w,
            l1_a: wa.l1,
            l1_b: wb.l1,
            l1_a_dot: ra * (2.0 * (std::f64::consts::PI / 8.0).sin()),
            l1_b_dot: rb * (2.0 * (std::f64::consts::PI / 8.0).sin()),
            l2_a: wa.l2,
            l2_b: wb.l2,
            p_motor: d.tau_a * oa + d.tau_b * ob,
            p_soil: u.f_a * ra + u.f_b * rb,
            p_diss: (oa * oa + ob * ob) * self.p.xi_w + (ra * ra + rb * rb) * self.p.xi,
            f_a: u.f_a,
            f_b: u.f_b,
        }
    }
}
