//! The regime of a forced response from its Poincaré samples and its largest Lyapunov
//! exponent: the one rule the reproduction (`src/bin/reproduce`) and the runner's summary
//! (`origami-robot run --summary`) both use.
//!
//! Thresholds (stated once, used everywhere):
//! * two Poincaré points are the same when their weighted distance ([`super::run::distance`]
//!   with [`super::run::state_weight`]: radii in m, radial rates / 250 rad/s) is below
//!   [`SAME_POINT`] = 1e-5 m (0.007 % of the radius);
//! * **period-n**: at most [`MAX_PERIOD`] = 8 distinct points among at least 4n samples, and
//!   (when it was computed) a largest Lyapunov exponent below [`CHAOS_LAMBDA`];
//! * **chaotic**: more than 8 distinct points and a largest Lyapunov exponent of at least
//!   [`CHAOS_LAMBDA`] = 0.5 1/s (the periodic responses have about -2 1/s; the chaotic ones
//!   several 1/s);
//! * **quasi-periodic / long transient**: more than 8 points with a Lyapunov exponent below the
//!   threshold (or at most 8 points with an exponent above it); **aperiodic** when no exponent
//!   was computed and there are more than 8 points; **unknown** with fewer than 8 samples.
use super::run::{distance, state_weight, Run};

pub const SAME_POINT: f64 = 1e-5;
pub const MAX_PERIOD: usize = 8;
pub const CHAOS_LAMBDA: f64 = 0.5;

/// The regime of one response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Regime {
    Period(usize),
    Chaotic,
    QuasiPeriodic,
    Aperiodic,
    /// Too few samples to say.
    Unknown,
}

impl Regime {
    pub fn label(&self) -> String {
        match self {
            Regime::Period(n) => format!("period-{n}"),
            Regime::Chaotic => "chaotic".into(),
            Regime::QuasiPeriodic => "quasi-periodic".into(),
            Regime::Aperiodic => "aperiodic".into(),
            Regime::Unknown => "unknown".into(),
        }
    }

    pub fn is_periodic(&self) -> bool {
        matches!(self, Regime::Period(_))
    }
}

/// Number of distinct points (greedy clustering at [`SAME_POINT`] in the metric `weights`),
/// capped at `cap`.
pub fn distinct_points<P: AsRef<[f64]>>(weights: &[f64], points: &[P], cap: usize) -> usize {
    let mut centres: Vec<&[f64]> = vec![];
    for p in points {
        let p = p.as_ref();
        if !centres.iter().any(|c| distance(weights, c, p) < SAME_POINT) {
            centres.push(p);
            if centres.len() >= cap {
                break;
            }
        }
    }
    centres.len()
}

/// Classify from the Poincaré samples and the Lyapunov exponent (if computed): the regime
/// and the number of distinct points.
pub fn classify<P: AsRef<[f64]>>(
    weights: &[f64],
    points: &[P],
    lyapunov: Option<f64>,
) -> (Regime, usize) {
    let n = distinct_points(weights, points, 10_000);
    if points.len() < 8 {
        return (Regime::Unknown, n);
    }
    let regime = if n <= MAX_PERIOD && points.len() >= 4 * n {
        match lyapunov {
            Some(l) if l >= CHAOS_LAMBDA => Regime::QuasiPeriodic,
            _ => Regime::Period(n),
        }
    } else {
        match lyapunov {
            Some(l) if l >= CHAOS_LAMBDA => Regime::Chaotic,
            Some(_) => Regime::QuasiPeriodic,
            None => Regime::Aperiodic,
        }
    };
    (regime, n)
}

/// The weights of the robot's metric for states named `names` ([`state_weight`]).
pub fn weights<S: AsRef<str>>(names: &[S]) -> Vec<f64> {
    names.iter().map(|n| state_weight(n.as_ref())).collect()
}

impl Run {
    /// The regime of this run from its full Poincaré sections and its Lyapunov estimate,
    /// with the number of distinct section points.
    pub fn regime(&self) -> (Regime, usize) {
        let points: Vec<&[f64]> = self.sections.iter().map(|s| s.1.as_slice()).collect();
        classify(&weights(&self.state_names), &points, self.lyapunov)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const W: [f64; 2] = [1.0, 1.0];

    #[test]
    fn the_rule_on_made_up_sections() {
        let period2: Vec<[f64; 2]> = (0..16).map(|k| [(k % 2) as f64 * 1e-3, 0.0]).collect();
        assert_eq!(classify(&W, &period2, None), (Regime::Period(2), 2));
        assert_eq!(classify(&W, &period2, Some(-2.0)).0, Regime::Period(2));
        assert_eq!(classify(&W, &period2, Some(1.0)).0, Regime::QuasiPeriodic);
        let spread: Vec<[f64; 2]> = (0..40).map(|k| [k as f64 * 1e-3, 0.0]).collect();
        assert_eq!(classify(&W, &spread, Some(3.0)), (Regime::Chaotic, 40));
        assert_eq!(classify(&W, &spread, Some(0.1)).0, Regime::QuasiPeriodic);
        assert_eq!(classify(&W, &spread, None).0, Regime::Aperiodic);
        assert_eq!(classify(&W, &spread[..7], None).0, Regime::Unknown);
        // Points closer than SAME_POINT are one.
        let near: Vec<[f64; 2]> = (0..10).map(|k| [k as f64 * 1e-7, 0.0]).collect();
        assert_eq!(distinct_points(&W, &near, 100), 1);
        assert_eq!(distinct_points(&W, &spread, 5), 5);
    }
}
