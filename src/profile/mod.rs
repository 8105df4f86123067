//! A piecewise-linear profile of the two heater currents over time: the source of the
//! currents of an open-loop manoeuvre (the Fig. 11 sequence of the paper driven through the
//! heater, `OpenLoopFig11.ssp`). Before the first point and after the last the currents hold
//! their end values.
use crate::model::{ModelError, Real};

/// Largest number of points of a profile.
pub const N_POINTS_MAX: usize = 32;

/// The largest current a point takes [A] (the heater's input bound).
pub const I_MAX: Real = 100.0;

/// Time [s] and currents I_A, I_B [A] of the open-loop Fig. 11 manoeuvre: a left turn (A
/// closed), a straight part (both closed), a right turn (A released, B held closed), straight
/// (both closed), both released. 0.1 s ramps.
pub const FIG11_CURRENTS: [(Real, Real, Real); 18] = [
    (0.0, 0.0, 0.0),
    (2.0, 0.0, 0.0),
    (2.1, 12.0, 0.0),
    (3.6, 12.0, 0.0),
    (3.7, 5.0, 0.0),
    (6.2, 5.0, 0.0),
    (6.3, 5.0, 12.0),
    (7.8, 5.0, 12.0),
    (7.9, 5.0, 5.0),
    (9.8, 5.0, 5.0),
    (9.9, 0.0, 5.0),
    (19.5, 0.0, 5.0),
    (19.6, 12.0, 5.0),
    (20.8, 12.0, 5.0),
    (20.9, 5.0, 5.0),
    (23.6, 5.0, 5.0),
    (23.7, 0.0, 0.0),
    (30.0, 0.0, 0.0),
];

/// The profile: `n` points `(t[k], i_a[k], i_b[k])`, times strictly increasing; entries past
/// `n` are ignored.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurrentProfile {
    pub n: usize,
    pub t: [Real; N_POINTS_MAX],
    pub i_a: [Real; N_POINTS_MAX],
    pub i_b: [Real; N_POINTS_MAX],
}

impl Default for CurrentProfile {
    /// The Fig. 11 manoeuvre ([`FIG11_CURRENTS`]).
    fn default() -> Self {
        CurrentProfile::from_points(&FIG11_CURRENTS).expect("the Fig. 11 profile is valid")
    }
}

impl CurrentProfile {
    /// A profile from its points, checked.
    pub fn from_points(points: &[(Real, Real, Real)]) -> Result<Self, ModelError> {
        let mut p = CurrentProfile {
            n: points.len(),
            t: [0.0; N_POINTS_MAX],
            i_a: [0.0; N_POINTS_MAX],
            i_b: [0.0; N_POINTS_MAX],
        };
        for (k, (t, a, b)) in points.iter().take(N_POINTS_MAX).enumerate() {
            (p.t[k], p.i_a[k], p.i_b[k]) = (*t, *a, *b);
        }
        p.validate()?;
        Ok(p)
    }

    /// 1 ..= N_POINTS_MAX points, finite, times strictly increasing, currents within
    /// [`I_MAX`].
    pub fn validate(&self) -> Result<(), ModelError> {
        let invalid = |name, value, reason| {
            Err(ModelError::InvalidParameter {
                name,
                value,
                reason,
            })
        };
        if self.n == 0 || self.n > N_POINTS_MAX {
            return invalid("n_points", self.n as Real, "between 1 and 32 points");
        }
        for k in 0..self.n {
            if !self.t[k].is_finite() {
                return invalid("t_pt", self.t[k], "not a finite number");
            }
            if k > 0 && self.t[k] <= self.t[k - 1] {
                return invalid("t_pt", self.t[k], "the times of the points must increase");
            }
            for (name, i) in [("I_A_pt", self.i_a[k]), ("I_B_pt", self.i_b[k])] {
                if !i.is_finite() || i.abs() > I_MAX {
                    return invalid(name, i, "a current must be finite and within 100 A");
                }
            }
        }
        Ok(())
    }

    /// The currents `(I_A, I_B)` at time `t`: linear between the points, held outside them.
    pub fn at(&self, t: Real) -> (Real, Real) {
        let n = self.n;
        let (ts, a, b) = (&self.t[..n], &self.i_a[..n], &self.i_b[..n]);
        if t <= ts[0] {
            return (a[0], b[0]);
        }
        if t >= ts[n - 1] {
            return (a[n - 1], b[n - 1]);
        }
        // The segment [ts[k-1], ts[k]) holding t.
        let k = ts.partition_point(|&tk| tk <= t);
        let w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
        (
            a[k - 1] + w * (a[k] - a[k - 1]),
            b[k - 1] + w * (b[k] - b[k - 1]),
        )
    }

    /// The slopes `(dI_A/dt, dI_B/dt)` [A/s] at time `t` (of the segment starting at or
    /// before `t`; 0 outside the points).
    pub fn slope(&self, t: Real) -> (Real, Real) {
        let n = self.n;
        let ts = &self.t[..n];
        if n < 2 || t < ts[0] || t >= ts[n - 1] {
            return (0.0, 0.0);
        }
        let k = ts.partition_point(|&tk| tk <= t);
        let dt = ts[k] - ts[k - 1];
        (
            (self.i_a[k] - self.i_a[k - 1]) / dt,
            (self.i_b[k] - self.i_b[k - 1]) / dt,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_between_points_and_holds_outside() {
        let p = CurrentProfile::default();
        assert_eq!(p.at(-1.0), (0.0, 0.0));
        assert_eq!(p.at(2.0), (0.0, 0.0));
        let (a, b) = p.at(2.05);
        assert!((a - 6.0).abs() < 1e-12 && b == 0.0, "{a}");
        assert_eq!(p.at(3.0), (12.0, 0.0));
        assert_eq!(p.at(7.0), (5.0, 12.0));
        assert_eq!(p.at(40.0), (0.0, 0.0));
        let (sa, sb) = p.slope(2.05);
        assert!((sa - 120.0).abs() < 1e-9 && sb == 0.0, "{sa}");
        assert_eq!(p.slope(3.0), (0.0, 0.0));
        // A point's own time starts its segment: 12 A down to 5 A over 0.1 s.
        let (sa, _) = p.slope(3.6);
        assert!((sa + 70.0).abs() < 1e-9, "{sa}");
    }

    #[test]
    fn bad_profiles_are_refused_by_name() {
        let e = CurrentProfile::from_points(&[(0.0, 0.0, 0.0), (0.0, 1.0, 1.0)]).unwrap_err();
        assert!(e.to_string().contains("t_pt"), "{e}");
        let e = CurrentProfile::from_points(&[(0.0, 200.0, 0.0)]).unwrap_err();
        assert!(e.to_string().contains("I_A_pt"), "{e}");
        assert!(CurrentProfile::from_points(&[]).is_err());
        let one = CurrentProfile::from_points(&[(1.0, 3.0, 4.0)]).unwrap();
        assert_eq!(
            (one.at(0.0), one.at(5.0), one.slope(1.0)),
            ((3.0, 4.0), (3.0, 4.0), (0.0, 0.0))
        );
    }
}
