//! The contact forces of the nine-coordinate KKT formulation (contact heights as
//! constraints, `Lagrange8::contact_forces`) against physics that does not use them:
//! the same motion as the production equations, Newton's law for the whole robot along the
//! vertical, the heading and the robot's left (only gravity and the floor act on it from
//! outside; the soil force and the motors are internal), and statics.
mod common;
use common::{random_inputs, random_state, Rng};
use nalgebra::SVector;
use num_dual::hessian;
use origami_robot::model::{
    idx, roll_geometry, DriveMode, Inputs, Lagrange8, Robot, RobotParams, NX,
};

fn robot(mode: DriveMode) -> Robot {
    Robot::new(RobotParams {
        drive_mode: mode,
        ..RobotParams::default()
    })
    .unwrap()
}

/// sigma (lateral offset of the centre of mass from H) or h (its height) as a function of
/// the radii, with its gradient and Hessian.
fn geometry(rb: &Robot, x: &[f64; NX], lateral: bool) -> (f64, [f64; 2], [[f64; 2]; 2]) {
    let d = rb.params().chassis.d;
    let r = SVector::<f64, 2>::new(x[idx::R_A], x[idx::R_B]);
    let (v, g, h) = hessian(
        |r| {
            let g = roll_geometry(r[0], r[1], d);
            if lateral {
                g.sigma
            } else {
                g.h
            }
        },
        r,
    );
    (
        v,
        [g[0], g[1]],
        [[h[(0, 0)], h[(0, 1)]], [h[(1, 0)], h[(1, 1)]]],
    )
}

/// First and second time derivatives of a function of the radii along the motion.
fn rates(g: &([f64; 2], [[f64; 2]; 2]), rd: [f64; 2], rdd: [f64; 2]) -> (f64, f64) {
    let (grad, hess) = g;
    let first = grad[0] * rd[0] + grad[1] * rd[1];
    let mut second = grad[0] * rdd[0] + grad[1] * rdd[1];
    for i in 0..2 {
        for j in 0..2 {
            second += hess[i][j] * rd[i] * rd[j];
        }
    }
    (first, second)
}

#[test]
fn contact_forces_obey_newtons_law_for_the_whole_robot() {
    for (mode, seed) in [(DriveMode::Torque, 5u64), (DriveMode::Speed, 9u64)] {
        let rb = robot(mode);
        let kkt = Lagrange8::new(&rb);
        let m_t = rb.m_t();
        let g0 = rb.params().g;
        let mut rng = Rng(seed);
        for _ in 0..100 {
            let x = random_state(&rb, &mut rng);
            let u = random_inputs(&mut rng);
            let mut dx = [0.0; NX];
            let d = rb.derivatives(&x, &u, &mut dx).unwrap();
            let (f, qdd) = kkt.contact_forces(&x, &u, [d.tau_a, d.tau_b]);
            // The same motion as the production equations, and the floor stays a floor.
            let prod_v = dx[idx::V];
            let (sp, cp) = x[idx::PHI].sin_cos();
            let v_dot = qdd[0] * cp + qdd[1] * sp;
            let scale = |a: f64| 1.0 + a.abs();
            assert!(
                (v_dot - prod_v).abs() < 1e-9 * scale(prod_v),
                "{v_dot} {prod_v}"
            );
            assert!((qdd[2] - dx[idx::PHI_DOT]).abs() < 1e-9 * scale(qdd[2]));
            assert!((qdd[4] - dx[idx::R_A_DOT]).abs() < 1e-9 * scale(qdd[4]));
            assert!((qdd[5] - dx[idx::R_B_DOT]).abs() < 1e-9 * scale(qdd[5]));
            assert!(qdd[8].abs() < 1e-9, "z accelerates: {}", qdd[8]);
            let rd = [x[idx::R_A_DOT], x[idx::R_B_DOT]];
            let rdd = [dx[idx::R_A_DOT], dx[idx::R_B_DOT]];
            let (h, hg, hh) = geometry(&rb, &x, false);
            let (s, sg, sh) = geometry(&rb, &x, true);
            assert!(h > 0.0);
            let (_, h_dd) = rates(&(hg, hh), rd, rdd);
            let (s_d, s_dd) = rates(&(sg, sh), rd, rdd);
            let (v, om, om_d) = (x[idx::V], x[idx::PHI_DOT], dx[idx::PHI_DOT]);
            // Vertical: N_A + N_B = m_t (g + h'').
            let vertical = m_t * (g0 + h_dd);
            assert!(
                (f.n_a + f.n_b - vertical).abs() < 1e-8 * scale(vertical),
                "vertical: {} + {} vs {vertical}",
                f.n_a,
                f.n_b
            );
            // Along the heading: traction = m_t (v' - 2 sigma' Phi' - sigma Phi'').
            let forward = m_t * (prod_v - 2.0 * s_d * om - s * om_d);
            let traction = f.traction_a + f.traction_b;
            assert!(
                (traction - forward).abs() < 1e-8 * scale(forward),
                "forward: {traction} vs {forward}"
            );
            // To the left: F_lat = m_t ((v - sigma Phi') Phi' + sigma'').
            let left = m_t * ((v - s * om) * om + s_dd);
            assert!(
                (f.f_lat - left).abs() < 1e-8 * scale(left),
                "lateral: {} vs {left}",
                f.f_lat
            );
        }
    }
}

/// The robot at rest on the floor, with the radii held by the soil force against the
/// actuators (so that nothing accelerates): the floor carries the weight, split by the
/// moment balance about the centre of mass, and no traction or lateral force acts.
#[test]
fn at_rest_the_floor_carries_the_weight_by_the_moment_balance() {
    let rb = robot(DriveMode::Torque);
    let kkt = Lagrange8::new(&rb);
    let m_t = rb.m_t();
    let weight = m_t * rb.params().g;
    let d = rb.params().chassis.d;
    for (r_a, r_b) in [
        (0.1418, 0.1418),
        (0.115, 0.1418),
        (0.1418, 0.09),
        (0.1, 0.13),
    ] {
        let mut x = [0.0; NX];
        x[idx::R_A] = r_a;
        x[idx::R_B] = r_b;
        let mut u = Inputs {
            t_a: 288.0,
            t_b: 288.0,
            tau_a: 0.0,
            tau_b: 0.0,
            f_a: 0.0,
            f_b: 0.0,
            v_ref: 0.0,
        };
        // The soil forces that hold these radii: F = -M_RR R''(F = 0).
        let mut dx = [0.0; NX];
        rb.derivatives(&x, &u, &mut dx).unwrap();
        let m = rb.mass_matrix(r_a, r_b);
        let rdd = [dx[idx::R_A_DOT], dx[idx::R_B_DOT]];
        u.f_a = -(m[2][2] * rdd[0] + m[2][3] * rdd[1]);
        u.f_b = -(m[3][2] * rdd[0] + m[3][3] * rdd[1]);
        let d_out = rb.derivatives(&x, &u, &mut dx).unwrap();
        assert!(dx[idx::R_A_DOT].abs() < 1e-9 && dx[idx::R_B_DOT].abs() < 1e-9);
        assert!(dx[idx::V].abs() < 1e-12 && dx[idx::PHI_DOT].abs() < 1e-12);
        let (f, _) = kkt.contact_forces(&x, &u, [d_out.tau_a, d_out.tau_b]);
        let g = roll_geometry(r_a, r_b, d);
        // Contacts at +-w across H (A to the left), the centre of mass at sigma.
        let (want_a, want_b) = (
            weight * (g.w + g.sigma) / (2.0 * g.w),
            weight * (g.w - g.sigma) / (2.0 * g.w),
        );
        assert!(
            (f.n_a - want_a).abs() < 1e-9 && (f.n_b - want_b).abs() < 1e-9,
            "R = ({r_a}, {r_b}): N = ({}, {}), moment balance ({want_a}, {want_b})",
            f.n_a,
            f.n_b
        );
        assert!(f.f_lat.abs() < 1e-12 && f.traction_a.abs() < 1e-12 && f.traction_b.abs() < 1e-12);
        if r_a == r_b {
            assert!((f.n_a - weight / 2.0).abs() < 1e-12);
        }
    }
}

/// Mirror symmetry: swapping the wheels (and the sign of the lateral motion) swaps the
/// normal forces and the tractions and flips the lateral force.
#[test]
fn mirrored_states_mirror_the_contact_forces() {
    let rb = robot(DriveMode::Torque);
    let kkt = Lagrange8::new(&rb);
    let mut rng = Rng(17);
    for _ in 0..50 {
        let x = random_state(&rb, &mut rng);
        let u = random_inputs(&mut rng);
        let mut m = x;
        m[idx::Y] = -x[idx::Y];
        m[idx::PHI] = -x[idx::PHI];
        m[idx::PHI_DOT] = -x[idx::PHI_DOT];
        m[idx::R_A] = x[idx::R_B];
        m[idx::R_B] = x[idx::R_A];
        m[idx::R_A_DOT] = x[idx::R_B_DOT];
        m[idx::R_B_DOT] = x[idx::R_A_DOT];
        let mu = Inputs {
            t_a: u.t_b,
            t_b: u.t_a,
            tau_a: u.tau_b,
            tau_b: u.tau_a,
            f_a: u.f_b,
            f_b: u.f_a,
            v_ref: u.v_ref,
        };
        let (a, _) = kkt.contact_forces(&x, &u, [u.tau_a, u.tau_b]);
        let (b, _) = kkt.contact_forces(&m, &mu, [mu.tau_a, mu.tau_b]);
        let close = |p: f64, q: f64| (p - q).abs() < 1e-9 * (1.0 + p.abs());
        assert!(close(a.n_a, b.n_b) && close(a.n_b, b.n_a), "{a:?} {b:?}");
        assert!(close(a.traction_a, b.traction_b) && close(a.traction_b, b.traction_a));
        assert!(close(a.f_lat, -b.f_lat), "{} {}", a.f_lat, b.f_lat);
    }
}

/// The contact forces from the residuals of Lagrange's equations along the production
/// motion (no KKT solve) equal the KKT multipliers.
#[test]
fn lagrange_residuals_along_the_motion_equal_the_kkt_multipliers() {
    for (mode, seed) in [(DriveMode::Torque, 3u64), (DriveMode::Speed, 4u64)] {
        let rb = robot(mode);
        let kkt = Lagrange8::new(&rb);
        let mut rng = Rng(seed);
        for _ in 0..100 {
            let x = random_state(&rb, &mut rng);
            let u = random_inputs(&mut rng);
            let mut dx = [0.0; NX];
            let d = rb.derivatives(&x, &u, &mut dx).unwrap();
            let tau = [d.tau_a, d.tau_b];
            let (a, _) = kkt.contact_forces(&x, &u, tau);
            let b = kkt.contact_forces_along(&x, &dx, &u, tau);
            for (p, q, what) in [
                (a.n_a, b.n_a, "N_A"),
                (a.n_b, b.n_b, "N_B"),
                (a.f_lat, b.f_lat, "F_lat"),
                (a.traction_a, b.traction_a, "traction A"),
                (a.traction_b, b.traction_b, "traction B"),
            ] {
                assert!(
                    (p - q).abs() < 1e-8 * (1.0 + p.abs()),
                    "{mode:?} {what}: KKT {p} vs {q}"
                );
            }
        }
    }
}
