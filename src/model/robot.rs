//! The 4-DOF robot: state, inputs, equations of motion in quasi-velocities, energies.
//!
//! Generalized coordinates (x, y, Phi, R_A, R_B) with quasi-velocities
//! nu = (v, Phi_dot, R_A_dot, R_B_dot): v is the forward speed of H, so
//! x_dot = v cos(Phi), y_dot = v sin(Phi) (Eq. 21 holds by construction), and the wheel spin
//! rates follow from Eqs. 15-16: phi_A_dot = (v - w Phi_dot)/R_A, phi_B_dot = (v + w Phi_dot)/R_B.
//! The roll theta is algebraic (Eq. 19 integrated). The equations of motion are Maggi's form
//! of Lagrange's equations with the nonholonomic constraints (docs/MODEL.md §6):
//!   M(r) nu_dot + Mdot nu - dT/dr + B(nu) = Q,
//! where T = nu' M(r) nu / 2 is the constrained kinetic energy (Eqs. 24-25, corrected),
//! B collects the Lie-bracket terms of the constraint distribution (workless), and Q the
//! generalized forces (torques, rolling resistance, soil forces, damping, potential, Eq. 26).
use super::error::ModelError;
use super::kinematics::{roll_geometry, RollGeometry};
use super::math::{Real, Scalar};
use super::origami::CellGeometry;
use super::params::{DriveMode, RobotParams};
use super::sma::{BiasSpring, SmaSpring};
use super::state::{idx, Inputs, StateVec, NX};
use super::wheel::{Wheel, WheelInertia, WheelShape};
use nalgebra::{Const, SVector, U1};
use num_dual::{Derivative, DualVec};

/// A forward dual number with two directions (R_A and R_B).
type D2<S> = DualVec<S, Real, Const<2>>;

/// Quantities computed along with the derivatives.
#[derive(Debug, Clone, Copy)]
pub struct Derived<S> {
    /// Torques actually applied (inputs in torque mode, the servo's in speed mode) [N.m].
    pub tau_a: S,
    pub tau_b: S,
    /// Wheel spin rates relative to the chassis [rad/s].
    pub omega_a: S,
    pub omega_b: S,
    pub roll: RollGeometry<S>,
}

/// Reduced mass matrix (two 2x2 blocks) and the geometric terms evaluated with it.
#[derive(Debug, Clone, Copy)]
pub(super) struct Blocks<E> {
    /// (v, Phi_dot) block m11, m12, m22.
    pub(super) m: [E; 3],
    /// (R_A_dot, R_B_dot) block n11, n12, n22.
    pub(super) n: [E; 3],
    /// The roll geometry the blocks were evaluated with.
    roll: RollGeometry<E>,
    /// S_Omega components along phi_A and phi_B: -w/R_A and +w/R_B.
    g_a: E,
    g_b: E,
}

/// The robot model with everything that depends only on parameters precomputed.
#[derive(Debug, Clone, Copy)]
pub struct Robot {
    pub(super) p: RobotParams,
    pub(super) wheel: Wheel,
    pub(super) m_t: Real,
    /// Chassis principal moments about x2, y2 (axle), z2 [kg.m^2].
    pub(super) j: [Real; 3],
}

impl Robot {
    /// Build the model; fails on invalid parameters or an inconsistent cell.
    pub fn new(p: RobotParams) -> Result<Robot, ModelError> {
        p.validate()?;
        let cell = CellGeometry::new(p.cell)?;
        let wheel = Wheel::new(
            cell,
            SmaSpring::new(&p.sma),
            BiasSpring::new(&p.bias),
            p.sma.count,
            p.sma.l1_0,
            &p.wheel,
        );
        let ch = &p.chassis;
        let m12 = ch.m_g / 12.0;
        let j = [
            m12 * (ch.ly * ch.ly + ch.lz * ch.lz),
            m12 * (ch.lx * ch.lx + ch.lz * ch.lz),
            m12 * (ch.lx * ch.lx + ch.ly * ch.ly),
        ];
        Ok(Robot {
            p,
            wheel,
            m_t: p.m_t(),
            j,
        })
    }

    pub fn params(&self) -> &RobotParams {
        &self.p
    }

    pub fn wheel(&self) -> &Wheel {
        &self.wheel
    }

    pub fn cell(&self) -> &CellGeometry {
        &self.wheel.cell
    }

    /// Chassis principal moments of inertia J1, J2, J3 [kg.m^2] (uniform box).
    pub fn chassis_inertia(&self) -> [Real; 3] {
        self.j
    }

    /// Total mass [kg].
    pub fn m_t(&self) -> Real {
        self.m_t
    }

    /// Reduced mass matrix and geometry, generic so that it can be differentiated in R.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn blocks<E: Scalar>(
        &self,
        r_a: E,
        r_b: E,
        ia: &WheelInertia<E>,
        ib: &WheelInertia<E>,
    ) -> Blocks<E> {
        let d = self.p.chassis.d;
        let m_t = self.m_t;
        let m_w = self.p.wheel.m_w;
        let [j1, j2, j3] = self.j;
        let rg = roll_geometry(r_a, r_b, d);
        let (s, co) = (rg.sin_theta, rg.cos_theta);
        let (s2, c2) = (s * s, co * co);
        let inv_a = r_a.recip();
        let inv_b = r_b.recip();
        let g_a = -rg.w * inv_a;
        let g_b = rg.w * inv_b;
        // phi_i_dot - Phi_dot sin(theta) = a_i v + b_i Phi_dot (axial spin of wheel i, Eq. 11).
        let b_a = g_a - s;
        let b_b = g_b - s;
        let m11 = ia.i2 * inv_a * inv_a + ib.i2 * inv_b * inv_b + m_t;
        let m12 = ia.i2 * inv_a * b_a + ib.i2 * inv_b * b_b - rg.sigma * m_t;
        let m22 = rg.sigma * rg.sigma * m_t
            + c2 * (ia.i1 + ib.i1 + (2.0 * m_w * d * d + j3))
            + s2 * j2
            + ia.i2 * b_a * b_a
            + ib.i2 * b_b * b_b;
        let rbar = (r_a + r_b) * 0.5;
        let k_roll = rbar * rbar * m_t + ia.i1 + ib.i1 + (2.0 * m_w * d * d + j1);
        let n11 = k_roll * rg.theta_a * rg.theta_a + ia.mu + 0.25 * m_t;
        let n12 = k_roll * rg.theta_a * rg.theta_b + 0.25 * m_t;
        let n22 = k_roll * rg.theta_b * rg.theta_b + ib.mu + 0.25 * m_t;
        Blocks {
            m: [m11, m12, m22],
            n: [n11, n12, n22],
            roll: rg,
            g_a,
            g_b,
        }
    }

    /// Check states and inputs; returns the radii's domain errors as `OutOfDomain`.
    pub fn check(&self, x: &StateVec<Real>, u: &Inputs<Real>) -> Result<(), ModelError> {
        const NAMES: [&str; NX] = [
            "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
        ];
        // The names are only gathered for an error (this runs at every evaluation).
        if !super::params_check::finite(x) {
            super::params_check::all_finite(NAMES.into_iter().zip(x.iter().copied()))?;
        }
        u.check()?;
        self.wheel.cell.check("R_A", x[idx::R_A])?;
        self.wheel.cell.check("R_B", x[idx::R_B])?;
        Ok(())
    }

    /// Time derivatives of the state. Generic over the scalar type so that dual numbers give
    /// exact directional derivatives. The caller must have run [`Robot::check`] on the real
    /// parts (the FMI layer does; [`Robot::derivatives`] does it for f64).
    pub fn derivatives_unchecked<S: Scalar>(
        &self,
        x: &StateVec<S>,
        u: &Inputs<S>,
        dx: &mut StateVec<S>,
    ) -> Derived<S> {
        let p = &self.p;
        let (r_a, r_b) = (x[idx::R_A], x[idx::R_B]);
        let nu = [x[idx::V], x[idx::PHI_DOT], x[idx::R_A_DOT], x[idx::R_B_DOT]];
        let wa = self.wheel.shape(r_a, u.t_a);
        let wb = self.wheel.shape(r_b, u.t_b);

        // Reduced mass matrix and its partial derivatives in R_A and R_B: one evaluation on a
        // two-direction forward dual (eps[0] along R_A, eps[1] along R_B).
        let seed = |v: S, dv: S, k: usize| -> D2<S> {
            let mut e = [S::zero(), S::zero()];
            e[k] = dv;
            DualVec::new(v, Derivative::some(SVector::from(e)))
        };
        let lift = |w: &WheelShape<S>, k: usize| -> WheelInertia<D2<S>> {
            let i = &w.inertia;
            WheelInertia {
                i1: seed(i.i1, i.i1_r, k),
                i1_r: DualVec::from_re(i.i1_r),
                i2: seed(i.i2, i.i2_r, k),
                i2_r: DualVec::from_re(i.i2_r),
                mu: seed(i.mu, i.mu_r, k),
                mu_r: DualVec::from_re(i.mu_r),
            }
        };
        let bl = self.blocks(
            seed(r_a, S::one(), 0),
            seed(r_b, S::one(), 1),
            &lift(&wa, 0),
            &lift(&wb, 1),
        );
        let eps = |e: &D2<S>| -> [S; 2] {
            let d = e.eps.unwrap_generic(Const::<2>, U1);
            [d[0], d[1]]
        };
        let re3 = |a: &[D2<S>; 3]| [a[0].re, a[1].re, a[2].re];
        let da3 = |a: &[D2<S>; 3]| {
            let [e0, e1, e2] = [eps(&a[0]), eps(&a[1]), eps(&a[2])];
            ([e0[0], e1[0], e2[0]], [e0[1], e1[1], e2[1]])
        };
        let (m, n) = (re3(&bl.m), re3(&bl.n));
        let ((m_a, m_b), (n_a, n_b)) = (da3(&bl.m), da3(&bl.n));
        let (g_a, g_b) = (bl.g_a.re, bl.g_b.re);
        let ([sigma_a, sigma_b], [h_a, h_b]) = (eps(&bl.roll.sigma), eps(&bl.roll.h));
        let ([g_a_a, g_a_b], [g_b_a, g_b_b]) = (eps(&bl.g_a), eps(&bl.g_b));
        let (v, om, rad, rbd) = (nu[0], nu[1], nu[2], nu[3]);
        // The real parts of the dual roll geometry are the f64 roll geometry, bit for bit.
        let rg = &bl.roll;
        let roll = RollGeometry {
            tan_theta: rg.tan_theta.re,
            sin_theta: rg.sin_theta.re,
            cos_theta: rg.cos_theta.re,
            w: rg.w.re,
            sigma: rg.sigma.re,
            h: rg.h.re,
            theta_a: rg.theta_a.re,
            theta_b: rg.theta_b.re,
        };
        let s = roll.sin_theta;

        // Spin rates (Eqs. 15-16) and the momenta conjugate to the constrained directions.
        let inv_a = r_a.recip();
        let inv_b = r_b.recip();
        let omega_a = v * inv_a + g_a * om;
        let omega_b = v * inv_b + g_b * om;
        let p_phi_a = wa.inertia.i2 * (omega_a - om * s);
        let p_phi_b = wb.inertia.i2 * (omega_b - om * s);
        let p_lat = (sigma_a * rad + sigma_b * rbd) * self.m_t;
        let big_g_a = p_phi_a * g_a_a + p_phi_b * g_b_a;
        let big_g_b = p_phi_a * g_a_b + p_phi_b * g_b_b;

        // Mdot nu - dT/dr (block by block).
        let mv = |mm: [S; 3], a: S, b: S| [mm[0] * a + mm[1] * b, mm[1] * a + mm[2] * b];
        // The diagonal terms are summed first so that the A <-> B mirror is exact in floating
        // point: symmetric inputs then keep R_A == R_B bit for bit.
        let quad =
            |mm: [S; 3], a: S, b: S| (mm[0] * a * a + mm[2] * b * b + mm[1] * a * b * 2.0) * 0.5;
        let mdot = [
            m_a[0] * rad + m_b[0] * rbd,
            m_a[1] * rad + m_b[1] * rbd,
            m_a[2] * rad + m_b[2] * rbd,
        ];
        let ndot = [
            n_a[0] * rad + n_b[0] * rbd,
            n_a[1] * rad + n_b[1] * rbd,
            n_a[2] * rad + n_b[2] * rbd,
        ];
        let cv = mv(mdot, v, om);
        let cr = mv(ndot, rad, rbd);
        let dt_dra = quad(m_a, v, om) + quad(n_a, rad, rbd);
        let dt_drb = quad(m_b, v, om) + quad(n_b, rad, rbd);

        // Lie-bracket (nonholonomic) terms; sum_k nu_k B_k = 0.
        let br_v = -(p_lat * om) + p_phi_a * inv_a * inv_a * rad + p_phi_b * inv_b * inv_b * rbd;
        let br_om = p_lat * v - big_g_a * rad - big_g_b * rbd;
        let br_a = -(p_phi_a * inv_a * inv_a * v) + big_g_a * om;
        let br_b = -(p_phi_b * inv_b * inv_b * v) + big_g_b * om;

        // Generalized forces without the motor torques.
        let xi_w = p.xi_w;
        let q_v0 = -(omega_a * inv_a + omega_b * inv_b) * xi_w;
        let q_om0 = -(omega_a * g_a + omega_b * g_b) * xi_w;
        let m_t_g = self.m_t * p.g;
        let q_a = u.f_a - rad * p.xi - wa.force_r - h_a * m_t_g;
        let q_b = u.f_b - rbd * p.xi - wb.force_r - h_b * m_t_g;

        let rhs_v0 = q_v0 - cv[0] - br_v;
        let rhs_om0 = q_om0 - cv[1] - br_om;
        let rhs_a = q_a - cr[0] + dt_dra - br_a;
        let rhs_b = q_b - cr[1] + dt_drb - br_b;

        let solve = |mm: [S; 3], a: S, b: S| {
            let det = mm[0] * mm[2] - mm[1] * mm[1];
            [(mm[2] * a - mm[1] * b) / det, (mm[0] * b - mm[1] * a) / det]
        };
        // Motor torques: inputs, or the speed servo's common torque (docs/MODEL.md §7).
        let (tau_a, tau_b, acc) = match p.drive_mode {
            DriveMode::Torque => {
                let acc = solve(
                    m,
                    rhs_v0 + u.tau_a * inv_a + u.tau_b * inv_b,
                    rhs_om0 + u.tau_a * g_a + u.tau_b * g_b,
                );
                (u.tau_a, u.tau_b, acc)
            }
            DriveMode::Speed => {
                let y0 = solve(m, rhs_v0, rhs_om0);
                let y1 = solve(m, inv_a + inv_b, g_a + g_b);
                let target = (u.v_ref - v) * (1.0 / p.t_v);
                let tau = (target - y0[0]) / y1[0];
                (tau, tau, [y0[0] + y1[0] * tau, y0[1] + y1[1] * tau])
            }
        };
        let rdd = solve(n, rhs_a, rhs_b);

        let (sphi, cphi) = x[idx::PHI].sin_cos();
        dx[idx::X] = v * cphi;
        dx[idx::Y] = v * sphi;
        dx[idx::PHI] = om;
        dx[idx::R_A] = rad;
        dx[idx::R_B] = rbd;
        dx[idx::V] = acc[0];
        dx[idx::PHI_DOT] = acc[1];
        dx[idx::R_A_DOT] = rdd[0];
        dx[idx::R_B_DOT] = rdd[1];
        Derived {
            tau_a,
            tau_b,
            omega_a,
            omega_b,
            roll,
        }
    }

    /// Checked derivatives for f64 states.
    pub fn derivatives(
        &self,
        x: &StateVec<Real>,
        u: &Inputs<Real>,
        dx: &mut StateVec<Real>,
    ) -> Result<Derived<Real>, ModelError> {
        self.check(x, u)?;
        let d = self.derivatives_unchecked(x, u, dx);
        if !d.tau_a.is_finite() {
            return Err(ModelError::ServoSingular { value: d.tau_a });
        }
        Ok(d)
    }

    /// The constrained (reduced) mass matrix in the quasi-velocities (v, Phi_dot, R_A_dot,
    /// R_B_dot); block-diagonal, as Eq. 32 says.
    pub fn mass_matrix(&self, r_a: Real, r_b: Real) -> [[Real; 4]; 4] {
        let wa = self.wheel.shape(r_a, self.p.sma.t_m);
        let wb = self.wheel.shape(r_b, self.p.sma.t_m);
        let b = self.blocks(r_a, r_b, &wa.inertia, &wb.inertia);
        [
            [b.m[0], b.m[1], 0.0, 0.0],
            [b.m[1], b.m[2], 0.0, 0.0],
            [0.0, 0.0, b.n[0], b.n[1]],
            [0.0, 0.0, b.n[1], b.n[2]],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::super::state::Inputs;
    use super::*;

    /// Every state and every input that is not finite is refused by name; finite ones pass.
    #[test]
    fn a_non_finite_state_or_input_is_refused_by_name() {
        let robot = Robot::new(RobotParams::default()).unwrap();
        let mut x = [0.0; NX];
        x[idx::R_A] = 0.1418;
        x[idx::R_B] = 0.1418;
        x[idx::V] = 2.0;
        let u = Inputs::default();
        let mut dx = [0.0; NX];
        assert!(robot.derivatives(&x, &u, &mut dx).is_ok());
        let states = [
            "x", "y", "Phi", "R_A", "R_B", "v", "Phi_dot", "R_A_dot", "R_B_dot",
        ];
        for (i, want) in states.into_iter().enumerate() {
            for bad in [Real::NAN, Real::INFINITY, Real::NEG_INFINITY] {
                let mut y = x;
                y[i] = bad;
                match robot.derivatives(&y, &u, &mut dx) {
                    Err(ModelError::NonFinite { name, .. }) => assert_eq!(name, want),
                    r => panic!("state {want} = {bad}: {r:?}"),
                }
            }
        }
        let inputs = ["T_A", "T_B", "tau_A", "tau_B", "F_A", "F_B", "v_ref"];
        for (i, want) in inputs.into_iter().enumerate() {
            for bad in [Real::NAN, Real::INFINITY, Real::NEG_INFINITY] {
                let mut v = u;
                *[
                    &mut v.t_a,
                    &mut v.t_b,
                    &mut v.tau_a,
                    &mut v.tau_b,
                    &mut v.f_a,
                    &mut v.f_b,
                    &mut v.v_ref,
                ][i] = bad;
                match robot.derivatives(&x, &v, &mut dx) {
                    Err(ModelError::NonFinite { name, .. }) => assert_eq!(name, want),
                    r => panic!("input {want} = {bad}: {r:?}"),
                }
            }
        }
    }
}
