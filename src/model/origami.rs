//! The rigid-foldable waterbomb unit cell (Eqs. 1-6, Fig. 5): wheel radius R -> SMA length
//! L1 (Eq. 5) -> fold angle theta_c (Eq. 3) -> alpha (Eq. 6) -> beta (Eq. 2) -> bias-spring
//! half-length L2 (Eq. 1). Closed form on the principal branch; see docs/MODEL.md §2.
use super::error::ModelError;
use super::math::{c, Real, Scalar};
use super::params::OrigamiCellParams;
use num_dual::Dual3;
use std::f64::consts::{FRAC_PI_2, PI};

/// Every angle and length of the unit cell at one wheel radius.
#[derive(Debug, Clone, Copy)]
pub struct CellShape<S> {
    /// SMA length = cell opening L1 = 2 R sin(pi/8) (Eq. 5) [m].
    pub l1: S,
    /// Cell fold angle theta_c of Eq. 3 (called theta in the paper; not the roll) [rad].
    pub theta_c: S,
    /// Fold angle alpha, non-trivial root of Eq. 6 [rad].
    pub alpha: S,
    /// Fold angle beta from Eq. 2 [rad].
    pub beta: S,
    /// End-ring radius R1 (Eq. 4) [m].
    pub r1: S,
    /// Mid radius R2 (Eq. 2) [m].
    pub r2: S,
    /// Half-length of the bias spring L2 (Eq. 1) [m].
    pub l2: S,
}

/// Precomputed constants of the cell and the radius range where it exists.
#[derive(Debug, Clone, Copy)]
pub struct CellGeometry {
    p: OrigamiCellParams,
    tan_lambda: Real,
    sin_pi8: Real,
    tan_pi8: Real,
    /// b sqrt(17)/2: amplitude of 2 b sin(beta) + (b/2) cos(beta).
    b_m: Real,
    /// atan(1/4): phase of the same.
    chi: Real,
    /// sin(pi/8)/a, a/tan(pi/8), 7.5 b/sqrt(17): constants of the closed form of L2.
    sin_pi8_a: Real,
    a_tan_pi8: Real,
    b_q: Real,
    /// Fully closed: the end ring closes (R1 = 0), R = a [m].
    pub r_closed: Real,
    /// Fully open: the chain of Eqs. 2-6 stops existing [m].
    pub r_open: Real,
}

impl CellGeometry {
    pub fn new(p: OrigamiCellParams) -> Result<Self, ModelError> {
        let mut g = CellGeometry {
            p,
            tan_lambda: p.lambda.tan(),
            sin_pi8: (PI / 8.0).sin(),
            tan_pi8: (PI / 8.0).tan(),
            b_m: p.b * 17.0_f64.sqrt() / 2.0,
            chi: 0.25_f64.atan(),
            sin_pi8_a: (PI / 8.0).sin() / p.a,
            a_tan_pi8: p.a / (PI / 8.0).tan(),
            b_q: 7.5 * p.b / 17.0_f64.sqrt(),
            r_closed: p.a,
            r_open: p.a / (PI / 8.0).sin(),
        };
        // The chain exists at R = a (R1 = 0) unless the cell dimensions are inconsistent.
        if g.beta_argument(g.r_closed).abs() >= 1.0 {
            return Err(ModelError::InvalidParameter {
                name: "b",
                value: p.b,
                reason:
                    "the unit cell does not close consistently (Eq. 2 has no solution at R = a)",
            });
        }
        // Largest R in (a, a/sin(pi/8)) up to which Eq. 2 keeps a solution: scan, then bisect.
        let n = 2000;
        let (lo, hi) = (g.r_closed, g.r_open);
        let mut last_ok = lo;
        for i in 1..=n {
            let r = lo + (hi - lo) * i as Real / n as Real;
            let ok = r < hi && g.beta_argument(r).abs() < 1.0;
            if !ok {
                let (mut a, mut b) = (last_ok, r);
                for _ in 0..100 {
                    let m = 0.5 * (a + b);
                    if m < hi && g.beta_argument(m).abs() < 1.0 {
                        a = m
                    } else {
                        b = m
                    }
                }
                g.r_open = a;
                break;
            }
            last_ok = r;
        }
        Ok(g)
    }

    pub fn params(&self) -> &OrigamiCellParams {
        &self.p
    }

    /// The argument of asin in the solution of Eq. 2 for beta (|.| < 1 where the cell exists).
    fn beta_argument(&self, r: Real) -> Real {
        let l1 = 2.0 * r * self.sin_pi8;
        let x = l1 / (2.0 * self.p.a);
        if x.abs() >= 1.0 {
            return Real::INFINITY;
        }
        let th = x.asin();
        let alpha = FRAC_PI_2 - 2.0 * (th.cos() * self.tan_lambda).atan();
        let r1 = self.p.a * (th.sin() / self.tan_pi8 - th.cos());
        (r1 + self.p.b * alpha.cos() - self.p.r) / self.b_m
    }

    /// Check that R lies strictly inside the range where the cell exists.
    pub fn check(&self, name: &'static str, r: Real) -> Result<(), ModelError> {
        if !r.is_finite() {
            return Err(ModelError::NonFinite { name, value: r });
        }
        if r <= self.r_closed || r >= self.r_open {
            return Err(ModelError::OutOfDomain {
                name,
                value: r,
                min: self.r_closed,
                max: self.r_open,
            });
        }
        Ok(())
    }

    /// The cell at radius R (no range check: call [`CellGeometry::check`] first).
    pub fn shape<S: Scalar>(&self, r: S) -> CellShape<S> {
        let p = &self.p;
        // Eq. 5: R = L1 / (2 sin(pi/8)).
        let l1 = r * (2.0 * self.sin_pi8);
        // Eq. 3: L1 = 2 a sin(theta_c).
        let theta_c = (l1 / (2.0 * p.a)).asin();
        let (st, ct) = theta_c.sin_cos();
        // Eq. 6 with alpha > 0: A cos(alpha) + sin(alpha) = 1, A = cos(theta_c) tan(lambda);
        // roots alpha = pi/2 (trivial) and alpha = pi/2 - 2 atan(A).
        let alpha = c::<S>(FRAC_PI_2) - (ct * self.tan_lambda).atan() * 2.0;
        // Eq. 4.
        let r1 = (st / self.tan_pi8 - ct) * p.a;
        // Eq. 2: r + 2 b sin(beta) + (b/2) cos(beta) = R1 + b cos(alpha).
        let r2 = r1 + alpha.cos() * p.b;
        let beta = ((r2 - p.r) / self.b_m).asin() - self.chi;
        let (sb, cb) = beta.sin_cos();
        // Eq. 1: L2 = b sin(alpha) + 2 b cos(beta) + (b/2) sin(beta).
        let l2 = alpha.sin() * p.b + cb * (2.0 * p.b) + sb * (0.5 * p.b);
        CellShape {
            l1,
            theta_c,
            alpha,
            beta,
            r1,
            r2,
            l2,
        }
    }

    /// L2(R) alone, the chain of [`CellGeometry::shape`] in closed form without its angles:
    /// sin(theta_c) = L1/(2a) and cos(theta_c) = sqrt(1 - sin^2) (theta_c in [0, pi/2]);
    /// with A = cos(theta_c) tan(lambda), alpha = pi/2 - 2 atan(A) has cos(alpha) =
    /// 2A/(1 + A^2) and sin(alpha) = (1 - A^2)/(1 + A^2); beta + chi = asin(y) with
    /// y = (R2 - r)/b_m has cos = sqrt(1 - y^2), and with cos(chi) = 4/sqrt(17),
    /// sin(chi) = 1/sqrt(17), Eq. 1 becomes
    /// L2 = b sin(alpha) + (7.5 b/sqrt(17)) sqrt(1 - y^2) + (8/17)(R2 - r).
    /// Only square roots and one division: no trigonometry (no range check).
    #[inline]
    pub fn l2<S: Scalar>(&self, r: S) -> S {
        let p = &self.p;
        let one = S::one();
        let st = r * self.sin_pi8_a;
        let ct = (one - st * st).sqrt();
        let big_a = ct * self.tan_lambda;
        let a2 = big_a * big_a;
        let den = (one + a2).recip();
        let cos_alpha = big_a * den * 2.0;
        let sin_alpha = (one - a2) * den;
        let r1 = st * self.a_tan_pi8 - ct * p.a;
        let r2_r = r1 + cos_alpha * p.b - p.r;
        let y = r2_r / self.b_m;
        sin_alpha * p.b + (one - y * y).sqrt() * self.b_q + r2_r * (8.0 / 17.0)
    }

    /// L2(R) and its first two derivatives dL2/dR, d2L2/dR2, exact (third-order dual numbers
    /// on the closed form [`CellGeometry::l2`]), for any scalar type S (so that they can be
    /// differentiated once more).
    #[inline]
    pub fn l2_derivatives<S: Scalar>(&self, r: S) -> [S; 3] {
        let x = Dual3::new(r, S::one(), S::zero(), S::zero());
        let l2 = self.l2(x);
        [l2.re, l2.v1, l2.v2]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_range_is_the_expected_one() {
        let g = CellGeometry::new(OrigamiCellParams::default()).unwrap();
        assert!((g.r_closed - 0.0625).abs() < 1e-12);
        // Fully open when L1 = 2a (theta_c = pi/2), unless Eq. 2 fails first.
        assert!(
            g.r_open > 0.155 && g.r_open <= 0.0625 / (PI / 8.0).sin(),
            "r_open = {}",
            g.r_open
        );
    }

    #[test]
    fn closed_form_l2_equals_the_chain_with_its_angles() {
        // L2 and its first two derivatives from the closed form against third-order duals
        // through the angles of Eqs. 1-6 (CellGeometry::shape), across the whole range.
        let g = CellGeometry::new(OrigamiCellParams::default()).unwrap();
        let n = 200;
        for i in 1..n {
            let r = g.r_closed + (g.r_open - g.r_closed) * i as Real / n as Real;
            let chain = g.shape(Dual3::new(r, 1.0, 0.0, 0.0)).l2;
            let [l2, l2_r, l2_rr] = g.l2_derivatives(r);
            let close = |a: Real, b: Real| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
            assert!(close(l2, chain.re), "L2 {l2} vs {} at R = {r}", chain.re);
            assert!(
                close(l2_r, chain.v1),
                "L2' {l2_r} vs {} at R = {r}",
                chain.v1
            );
            assert!(
                close(l2_rr, chain.v2),
                "L2'' {l2_rr} vs {} at R = {r}",
                chain.v2
            );
        }
    }
}
