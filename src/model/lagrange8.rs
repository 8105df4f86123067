//! An independent second formulation, for verification: the paper's 8 coordinates
//! q = (x, y, Phi, theta, R_A, R_B, phi_A, phi_B) with the four constraints of Table 1
//! (Eqs. 15, 16, 19, 21) enforced by Lagrange multipliers (Eq. 22), solved as a KKT system.
//!
//! The same bodies with a ninth coordinate, the height z of H above the floor, and the two
//! contact heights as constraints instead of Eq. 19 (their difference is Eq. 19, their sum
//! fixes z) give the contact forces as multipliers: the normal force at each wheel, the
//! traction along the heading at each contact and the lateral force at H ([`ContactForces`]).
//!
//! Nothing here reuses the reduced equations of `robot.rs`: the kinetic energy is built from
//! world-frame body positions and rotation matrices (yaw, then roll, then spin, Eq. 7), the
//! velocities and all Lagrangian derivatives come from automatic differentiation, and the
//! constraint rows are Table 1 as printed (with its sign conventions).
use super::kinematics::roll_geometry;
use super::math::{Real, Scalar};
use super::robot::Robot;
use super::state::{idx, Inputs, StateVec};
use nalgebra::{DMatrix, DVector, SVector};
use num_dual::{gradient, hessian, Dual};

type M3<S> = [[S; 3]; 3];

fn mat_mul<S: Scalar>(a: &M3<S>, b: &M3<S>) -> M3<S> {
    let mut r = [[S::zero(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    r
}

fn rot_z<S: Scalar>(t: S) -> M3<S> {
    let (s, c) = t.sin_cos();
    let (o, l) = (S::zero(), S::one());
    [[c, -s, o], [s, c, o], [o, o, l]]
}

/// The paper's C->P matrix (Eq. 7): its columns are the axes of P in C.
fn roll_paper<S: Scalar>(t: S) -> M3<S> {
    let (s, c) = t.sin_cos();
    let (o, l) = (S::zero(), S::one());
    [[l, o, o], [o, c, s], [o, -s, c]]
}

fn rot_y<S: Scalar>(t: S) -> M3<S> {
    let (s, c) = t.sin_cos();
    let (o, l) = (S::zero(), S::one());
    [[c, o, s], [o, l, o], [-s, o, c]]
}

/// The KKT solution at one state.
#[derive(Debug, Clone)]
pub struct Lagrange8Solution {
    /// Accelerations of the 8 coordinates.
    pub qdd: [Real; 8],
    /// Lagrange multipliers of Eqs. 15, 16, 19, 21.
    pub lambda: [Real; 4],
    /// Constraint residuals A(q) qdot of the given velocities.
    pub velocity_residual: [Real; 4],
}

/// The forces the floor exerts on the robot (world frame) [N].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactForces<S = Real> {
    /// Upward normal force at the contact of wheel A / B.
    pub n_a: S,
    pub n_b: S,
    /// Force at H along the robot's left (the no-side-slip constraint, Eq. 21).
    pub f_lat: S,
    /// Force along the heading at the contact of wheel A / B (rolling, Eqs. 15, 16).
    pub traction_a: S,
    pub traction_b: S,
}

/// The 8-coordinate, 4-multiplier reference model.
pub struct Lagrange8<'a> {
    pub robot: &'a Robot,
}

impl<'a> Lagrange8<'a> {
    pub fn new(robot: &'a Robot) -> Self {
        Lagrange8 { robot }
    }

    /// Kinetic energy from the bodies: chassis (mass m_G, principal moments J1..J3 in P),
    /// wheels (mass m_W at G_A, G_B, moments I1, I2, I1 in the wheel frames) and the wheels'
    /// internal radial motion mu(R) Rdot^2 / 2.
    pub fn kinetic<S: Scalar>(&self, q: &[S; 9], qd: &[S; 9]) -> S {
        let rb = self.robot;
        let p = rb.params();
        let d = p.chassis.d;
        let e: [Dual<S, Real>; 9] = std::array::from_fn(|i| Dual::new(q[i], qd[i]));
        let qp = mat_mul(&rot_z(e[2]), &roll_paper(e[3]));
        let qa = mat_mul(&qp, &rot_y(e[6]));
        let qb = mat_mul(&qp, &rot_y(e[7]));
        let rbar = (e[4] + e[5]) * 0.5;
        let h = [e[0], e[1], e[8]];
        let col = |m: &M3<Dual<S, Real>>, j: usize| [m[0][j], m[1][j], m[2][j]];
        let (ey, ez) = (col(&qp, 1), col(&qp, 2));
        let g: [Dual<S, Real>; 3] = std::array::from_fn(|k| h[k] + rbar * ez[k]);
        let ga: [Dual<S, Real>; 3] = std::array::from_fn(|k| g[k] + ey[k] * d);
        let gb: [Dual<S, Real>; 3] = std::array::from_fn(|k| g[k] - ey[k] * d);
        let speed2 = |v: &[Dual<S, Real>]| v.iter().fold(S::zero(), |acc, c| acc + c.eps * c.eps);
        // Body angular velocity: vee(Q^T Qdot).
        let omega = |m: &M3<Dual<S, Real>>| {
            let w = |i: usize, j: usize| {
                (0..3).fold(S::zero(), |acc, k| acc + m[k][i].re * m[k][j].eps)
            };
            [w(2, 1), w(0, 2), w(1, 0)]
        };
        let [j1, j2, j3] = rb.chassis_inertia();
        let wp = omega(&qp);
        let mut t = speed2(&g) * (0.5 * p.chassis.m_g)
            + (wp[0] * wp[0] * j1 + wp[1] * wp[1] * j2 + wp[2] * wp[2] * j3) * 0.5;
        for (k, (gi, qi)) in [(&ga, &qa), (&gb, &qb)].into_iter().enumerate() {
            let r = q[4 + k];
            let [l2, l2_r, l2_rr] = rb.cell().l2_derivatives(r);
            let inertia = rb.wheel().inertia(r, l2, l2_r, l2_rr);
            let wi = omega(qi);
            t += speed2(gi) * (0.5 * p.wheel.m_w)
                + ((wi[0] * wi[0] + wi[2] * wi[2]) * inertia.i1 + wi[1] * wi[1] * inertia.i2) * 0.5
                + inertia.mu * qd[4 + k] * qd[4 + k] * 0.5;
        }
        t
    }

    /// Potential energy: gravity of the three bodies from their world heights, plus the
    /// actuators of both wheels (Eq. 26).
    pub fn potential<S: Scalar>(&self, q: &[S; 9], t_a: S, t_b: S) -> S {
        let rb = self.robot;
        let p = rb.params();
        let (s, c) = q[3].sin_cos();
        let rbar = (q[4] + q[5]) * 0.5;
        // Heights: G = H + R e_z2 (e_z2 has vertical component cos(theta), H is at z); the
        // axle e_y2 has vertical component -sin(theta).
        let zg = q[8] + rbar * c;
        let za = zg - s * p.chassis.d;
        let zb = zg + s * p.chassis.d;
        let wheel = rb.wheel();
        let wa = wheel.energies(&wheel.shape(q[4], t_a), t_a);
        let wb = wheel.energies(&wheel.shape(q[5], t_b), t_b);
        (zg * p.chassis.m_g + (za + zb) * p.wheel.m_w) * p.g
            + wa.e_sma
            + wa.e_bias
            + wb.e_sma
            + wb.e_bias
    }

    /// Constraint rows (A(q) qdot = 0) on the nine coordinates: Table 1's Eqs. 15, 16, 19, 21
    /// and z fixed (`contact == false`), or Eqs. 15, 16, the heights of contacts A and B, and
    /// Eq. 21 (`contact == true`). The contact heights are z - D cos(theta) - d sin(theta) and
    /// z + D cos(theta) + d sin(theta); half their difference is Eq. 19.
    pub fn constraints<S: Scalar>(&self, q: &[S; 9], contact: bool) -> [[S; 9]; 5] {
        let d = self.robot.params().chassis.d;
        let (sp, cp) = q[2].sin_cos();
        let (st, ct) = q[3].sin_cos();
        let big_d = (q[4] - q[5]) * 0.5;
        let lever = ct * d - big_d * st;
        let (o, l) = (S::zero(), S::one());
        let half = ct * 0.5;
        let rolling_a = [cp, sp, -lever, o, o, o, -q[4], o, o];
        let rolling_b = [cp, sp, lever, o, o, o, o, -q[5], o];
        let lateral = [sp, -cp, o, o, o, o, o, o, o];
        if contact {
            [
                rolling_a,
                rolling_b,
                [o, o, o, -lever, -half, half, o, o, l],
                [o, o, o, lever, half, -half, o, o, l],
                lateral,
            ]
        } else {
            [
                rolling_a,
                rolling_b,
                [o, o, o, lever, half, -half, o, o, o],
                lateral,
                [o, o, o, o, o, o, o, o, l],
            ]
        }
    }

    /// Map a production state to (q, qdot), with the wheel angles phi_A, phi_B given.
    pub fn coordinates<S: Scalar>(&self, x: &StateVec<S>, phi: [Real; 2]) -> ([S; 9], [S; 9]) {
        let d = self.robot.params().chassis.d;
        let (r_a, r_b) = (x[idx::R_A], x[idx::R_B]);
        let rg = roll_geometry(r_a, r_b, d);
        let (v, om) = (x[idx::V], x[idx::PHI_DOT]);
        let (ra, rbd) = (x[idx::R_A_DOT], x[idx::R_B_DOT]);
        let (sp, cp) = x[idx::PHI].sin_cos();
        let o = S::zero();
        let q = [
            x[idx::X],
            x[idx::Y],
            x[idx::PHI],
            rg.theta(),
            r_a,
            r_b,
            S::from(phi[0]),
            S::from(phi[1]),
            o,
        ];
        let qd = [
            v * cp,
            v * sp,
            om,
            rg.theta_a * ra + rg.theta_b * rbd,
            ra,
            rbd,
            (v - rg.w * om) / r_a,
            (v + rg.w * om) / r_b,
            o,
        ];
        (q, qd)
    }

    /// The contact forces along the production motion without a KKT solve: the constraint
    /// forces are the residuals of Lagrange's equations of the nine coordinates,
    /// E_j = d/dt dT/dqdot_j - dT/dq_j + dV/dq_j - Q_j = (A' lambda)_j, evaluated on the
    /// motion the reduced equations give (`xdot`, the production derivatives) with nested
    /// dual numbers: time derivatives from a dual along xdot, the partials from a second.
    /// z gives N_A + N_B, theta gives lever (N_B - N_A), x and y the traction sum and the
    /// lateral force, phi_A and phi_B each wheel's traction.
    pub fn contact_forces_along<S: Scalar>(
        &self,
        x: &StateVec<S>,
        xdot: &StateVec<S>,
        u: &Inputs<S>,
        tau: [S; 2],
    ) -> ContactForces<S> {
        let p = self.robot.params();
        let xt: StateVec<Dual<S, Real>> = std::array::from_fn(|i| Dual::new(x[i], xdot[i]));
        // q(t) and qdot(t): their dual parts are qdot and qddot.
        let (qt, qdt) = self.coordinates(&xt, [0.3, -1.1]);
        let zero = || Dual::<S, Real>::from_re(S::zero());
        // d/dt dT/dqdot_j along the motion.
        let momentum_rate = |j: usize| -> S {
            let q2: [Dual<Dual<S, Real>, Real>; 9] = std::array::from_fn(|i| Dual::from_re(qt[i]));
            let qd2: [Dual<Dual<S, Real>, Real>; 9] = std::array::from_fn(|i| {
                Dual::new(
                    qdt[i],
                    if i == j {
                        Dual::from_re(S::one())
                    } else {
                        zero()
                    },
                )
            });
            self.kinetic(&q2, &qd2).eps.eps
        };
        let q: [S; 9] = std::array::from_fn(|i| qt[i].re);
        let qd: [S; 9] = std::array::from_fn(|i| qdt[i].re);
        // dV/dq_j - dT/dq_j by one dual seed each.
        let partial = |j: usize| -> S {
            let qs: [Dual<S, Real>; 9] =
                std::array::from_fn(|i| Dual::new(q[i], if i == j { S::one() } else { S::zero() }));
            let qds: [Dual<S, Real>; 9] = std::array::from_fn(|i| Dual::from_re(qd[i]));
            let dt = self.kinetic(&qs, &qds).eps;
            let dv = self
                .potential(&qs, Dual::from_re(u.t_a), Dual::from_re(u.t_b))
                .eps;
            dv - dt
        };
        let e = |j: usize| momentum_rate(j) + partial(j);
        let (sp, cp) = q[2].sin_cos();
        let rg = roll_geometry(q[4], q[5], p.chassis.d);
        let lever = rg.cos_theta * p.chassis.d - (q[4] - q[5]) * 0.5 * rg.sin_theta;
        let (ex, ey, ez, eth) = (e(0), e(1), e(8), e(3));
        let diff = eth / lever;
        ContactForces {
            n_a: (ez - diff) * 0.5,
            n_b: (ez + diff) * 0.5,
            f_lat: cp * ey - sp * ex,
            // (A' lambda)_phi_i = -R_i traction_i = E_phi_i, with Q_phi_i = tau_i - xi_w phidot_i.
            traction_a: -(e(6) - (tau[0] - qd[6] * p.xi_w)) / q[4],
            traction_b: -(e(7) - (tau[1] - qd[7] * p.xi_w)) / q[5],
        }
    }

    /// Solve the KKT system M qdd - A' lambda = Q - c - dV/dq, A qdd = -Adot qdot on the
    /// nine coordinates with the constraints of [`Lagrange8::constraints`], the torques given
    /// (in speed mode pass the servo's torques). Returns (qdd, lambda, A qdot).
    fn kkt(
        &self,
        q: &[Real; 9],
        qd: &[Real; 9],
        u: &Inputs<Real>,
        tau: [Real; 2],
        contact: bool,
    ) -> ([Real; 9], [Real; 5], [Real; 5]) {
        let p = self.robot.params();
        let z: SVector<Real, 18> = SVector::from_fn(|i, _| if i < 9 { q[i] } else { qd[i - 9] });
        let (_, grad, hess) = hessian(
            |z| {
                let qq: [_; 9] = std::array::from_fn(|i| z[i]);
                let qqd: [_; 9] = std::array::from_fn(|i| z[i + 9]);
                self.kinetic(&qq, &qqd)
            },
            z,
        );
        let qv: SVector<Real, 9> = SVector::from_fn(|i, _| q[i]);
        let (_, dv) = gradient(
            |qq| {
                let a: [_; 9] = std::array::from_fn(|i| qq[i]);
                self.potential(&a, u.t_a.into(), u.t_b.into())
            },
            qv,
        );
        // Adot qdot by a directional derivative of A along qdot.
        let qe: [Dual<Real, Real>; 9] = std::array::from_fn(|i| Dual::new(q[i], qd[i]));
        let ae = self.constraints(&qe, contact);
        let forces = [
            0.0,
            0.0,
            0.0,
            0.0,
            u.f_a - p.xi * qd[4],
            u.f_b - p.xi * qd[5],
            tau[0] - p.xi_w * qd[6],
            tau[1] - p.xi_w * qd[7],
            0.0,
        ];
        let mut k = DMatrix::<Real>::zeros(14, 14);
        let mut rhs = DVector::<Real>::zeros(14);
        for i in 0..9 {
            let mut ci = -grad[i];
            for j in 0..9 {
                k[(i, j)] = hess[(9 + i, 9 + j)];
                ci += hess[(9 + i, j)] * qd[j];
            }
            rhs[i] = forces[i] - ci - dv[i];
        }
        let mut residual = [0.0; 5];
        for r in 0..5 {
            let mut adot_qd = 0.0;
            for j in 0..9 {
                k[(9 + r, j)] = ae[r][j].re;
                k[(j, 9 + r)] = -ae[r][j].re;
                adot_qd += ae[r][j].eps * qd[j];
                residual[r] += ae[r][j].re * qd[j];
            }
            rhs[9 + r] = -adot_qd;
        }
        let sol = k.lu().solve(&rhs).expect("KKT matrix is singular");
        (
            std::array::from_fn(|i| sol[i]),
            std::array::from_fn(|i| sol[9 + i]),
            residual,
        )
    }

    /// The 8-coordinate KKT solution of Table 1 (z = 0 held by a fifth row).
    pub fn solve(
        &self,
        q: &[Real; 9],
        qd: &[Real; 9],
        u: &Inputs<Real>,
        tau: [Real; 2],
    ) -> Lagrange8Solution {
        let (qdd, lambda, residual) = self.kkt(q, qd, u, tau, false);
        Lagrange8Solution {
            qdd: std::array::from_fn(|i| qdd[i]),
            lambda: std::array::from_fn(|i| lambda[i]),
            velocity_residual: std::array::from_fn(|i| residual[i]),
        }
    }

    /// The contact forces at a production state (torques as in [`Lagrange8::solve`]), with
    /// the nine accelerations of the contact formulation.
    pub fn contact_forces(
        &self,
        x: &StateVec<Real>,
        u: &Inputs<Real>,
        tau: [Real; 2],
    ) -> (ContactForces, [Real; 9]) {
        let (q, qd) = self.coordinates(x, [0.3, -1.1]);
        let (qdd, l, _) = self.kkt(&q, &qd, u, tau, true);
        // The multiplier of a row is the force along the row's direction: the contact heights'
        // rows have unit z, so theirs are the upward normal forces; the rolling rows are the
        // contact points' velocities along the heading (cos Phi, sin Phi); Eq. 21's row is
        // the velocity along (sin Phi, -cos Phi), minus the robot's left.
        (
            ContactForces {
                n_a: l[2],
                n_b: l[3],
                f_lat: -l[4],
                traction_a: l[0],
                traction_b: l[1],
            },
            qdd,
        )
    }

    /// Production-state accelerations (v_dot, Phi_dot_dot, R_A_dd, R_B_dd) from the KKT solve.
    pub fn reduced_accelerations(
        &self,
        x: &StateVec<Real>,
        u: &Inputs<Real>,
        tau: [Real; 2],
    ) -> [Real; 4] {
        let (q, qd) = self.coordinates(x, [0.3, -1.1]);
        let s = self.solve(&q, &qd, u, tau);
        let (sp, cp) = q[2].sin_cos();
        // v = xdot cos(Phi) + ydot sin(Phi); its rate adds Phi_dot times the lateral velocity,
        // which the constraint (Eq. 21) makes zero.
        let lateral = -qd[0] * sp + qd[1] * cp;
        [
            s.qdd[0] * cp + s.qdd[1] * sp + qd[2] * lateral,
            s.qdd[2],
            s.qdd[4],
            s.qdd[5],
        ]
    }
}
