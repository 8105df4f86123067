//! Energies (Eqs. 24-26), the terms of the power balance, and the outputs a user plots.
use super::error::ModelError;
use super::kinematics::roll_geometry;
use super::math::{Real, Scalar};
use super::robot::{Derived, Robot};
use super::state::{idx, Inputs, StateVec, NX};

/// Potential energy split by part [J].
#[derive(Debug, Clone, Copy, Default)]
pub struct PotentialParts {
    pub sma_a: Real,
    pub sma_b: Real,
    pub bias_a: Real,
    pub bias_b: Real,
    pub gravity: Real,
}

impl PotentialParts {
    pub fn total(&self) -> Real {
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

/// Outputs a user plots.
#[derive(Debug, Clone, Copy, Default)]
pub struct Outputs {
    pub theta: Real,
    pub omega_a: Real,
    pub omega_b: Real,
    pub tau_a: Real,
    pub tau_b: Real,
    pub e_kin: Real,
    pub e_pot: Real,
    pub potential: PotentialParts,
    /// World positions of the wheel contacts on the floor [m].
    pub contact_a: [Real; 2],
    pub contact_b: [Real; 2],
    /// World position of the axle midpoint G [m].
    pub g: [Real; 3],
    /// Half-track w [m].
    pub half_track: Real,
    /// SMA lengths L1 and bias-spring half-lengths L2 [m].
    pub l1_a: Real,
    pub l1_b: Real,
    pub l2_a: Real,
    pub l2_b: Real,
    /// Input power of the motors and the soil, dissipated power [W].
    pub p_motor: Real,
    pub p_soil: Real,
    pub p_diss: Real,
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
        let (r_a, r_b) = (x[idx::R_A], x[idx::R_B]);
        let wa = self.wheel.shape(r_a, t_a);
        let wb = self.wheel.shape(r_b, t_b);
        let rg = roll_geometry(r_a, r_b, self.p.chassis.d);
        PotentialParts {
            sma_a: wa.e_sma,
            sma_b: wb.e_sma,
            bias_a: wa.e_bias,
            bias_b: wb.e_bias,
            gravity: self.m_t * self.p.g * rg.h,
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
        let wa = self.wheel.shape(r_a, u.t_a);
        let wb = self.wheel.shape(r_b, u.t_b);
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

    /// The outputs from what [`Robot::derivatives`] returned at the same state and inputs (no
    /// second evaluation of the equations of motion).
    pub fn outputs_with(&self, x: &StateVec<Real>, u: &Inputs<Real>, d: &Derived<Real>) -> Outputs {
        let pot = self.potential_parts(x, u.t_a, u.t_b);
        let pb = self.power_balance(x, u, [d.tau_a, d.tau_b], [0.0, 0.0]);
        let (sphi, cphi) = x[idx::PHI].sin_cos();
        let (px, py) = (x[idx::X], x[idx::Y]);
        let w = d.roll.w;
        let wa = self.wheel.shape(x[idx::R_A], u.t_a);
        let wb = self.wheel.shape(x[idx::R_B], u.t_b);
        Outputs {
            theta: d.roll.theta,
            omega_a: d.omega_a,
            omega_b: d.omega_b,
            tau_a: d.tau_a,
            tau_b: d.tau_b,
            e_kin: self.kinetic_energy(x),
            e_pot: pot.total(),
            potential: pot,
            contact_a: [px - w * sphi, py + w * cphi],
            contact_b: [px + w * sphi, py - w * cphi],
            g: [px - d.roll.sigma * sphi, py + d.roll.sigma * cphi, d.roll.h],
            half_track: w,
            l1_a: wa.l1,
            l1_b: wb.l1,
            l2_a: wa.l2,
            l2_b: wb.l2,
            p_motor: pb.motor,
            p_soil: pb.soil,
            p_diss: pb.dissipated,
        }
    }
}
