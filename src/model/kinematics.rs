//! Roll and track geometry of the rigid robot (Eqs. 8-21, docs/MODEL.md §5).
//!
//! Frames: C is yawed by Phi (x1 forward, y1 to the left, z1 up); P is C rolled by theta with
//! the paper's sign, so that the axle is e_y2 = (0, cos theta, -sin theta)_C and
//! e_z2 = (0, sin theta, cos theta)_C. H = (x, y, 0) is the floor point below the axle midpoint
//! G along e_z2: G = H + R e_z2, G_A,B = G +- d e_y2, R = (R_A + R_B)/2, D = (R_A - R_B)/2.
//! Both wheels touch the floor when d sin(theta) + D cos(theta) = 0 (Eq. 19 integrated);
//! the contacts then lie at +-w across H, w = d cos(theta) - D sin(theta) = sqrt(d^2 + D^2).
use super::math::Scalar;

/// Roll angle and track as functions of the two radii.
#[derive(Debug, Clone, Copy)]
pub struct RollGeometry<S> {
    /// tan(theta) = -D/d; the roll angle itself is [`RollGeometry::theta`] (an arctangent
    /// that the equations of motion do not need, so it is computed only when read).
    pub tan_theta: S,
    pub sin_theta: S,
    pub cos_theta: S,
    /// Half-track: lateral distance from H to each wheel contact [m].
    pub w: S,
    /// Lateral offset of G from H, sigma = R sin(theta) (positive to the left) [m].
    pub sigma: S,
    /// Height of G (and of the whole robot's centre of mass) above the floor, R cos(theta) [m].
    pub h: S,
    /// Partial derivatives of theta with respect to R_A and R_B [rad/m].
    pub theta_a: S,
    pub theta_b: S,
}

/// Roll geometry for radii R_A, R_B and half axle length d.
#[inline]
pub fn roll_geometry<S: Scalar>(r_a: S, r_b: S, d: f64) -> RollGeometry<S> {
    let big_d = (r_a - r_b) * 0.5;
    let rho2 = big_d * big_d + d * d;
    let rho = rho2.sqrt();
    let sin_theta = -big_d / rho;
    let cos_theta = rho.recip() * d;
    let rbar = (r_a + r_b) * 0.5;
    let theta_a = -(rho2.recip() * (0.5 * d));
    RollGeometry {
        tan_theta: -(big_d / d),
        sin_theta,
        cos_theta,
        w: rho,
        sigma: rbar * sin_theta,
        h: rbar * cos_theta,
        theta_a,
        theta_b: -theta_a,
    }
}

impl<S: Scalar> RollGeometry<S> {
    /// Roll angle theta = -atan(D/d) (paper's sign: theta > 0 when R_A < R_B) [rad].
    #[inline]
    pub fn theta(&self) -> S {
        self.tan_theta.atan()
    }
}
