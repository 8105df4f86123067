//! Diagnostics of a forced response: distinct Poincaré points and the regime.
//!
//! Thresholds (stated once, used everywhere):
//! * two Poincaré points are the same when their weighted distance ([`crate::sim::distance`]:
//!   radii in m, radial rates / 250 rad/s) is below [`SAME_POINT`] = 1e-5 m (0.007 % of the
//!   radius);
//! * **period-n**: at most [`MAX_PERIOD`] = 8 distinct points among at least 4n samples, and
//!   (when it was computed) a largest Lyapunov exponent below [`CHAOS_LAMBDA`];
//! * **chaotic**: more than 8 distinct points and a largest Lyapunov exponent of at least
//!   [`CHAOS_LAMBDA`] = 0.5 1/s (the periodic responses have about -2 1/s; the chaotic ones
//!   several 1/s);
//! * **quasi-periodic / long transient**: more than 8 points with a Lyapunov exponent below the
//!   threshold; **aperiodic** when no exponent was computed and there are more than 8 points.
use crate::sim::distance;
use crate::sim::NX;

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

/// Number of distinct points (greedy clustering at [`SAME_POINT`]), capped at `cap`.
pub fn distinct_points(points: &[[f64; NX]], cap: usize) -> usize {
    let mut centres: Vec<&[f64; NX]> = vec![];
    for p in points {
        if !centres.iter().any(|c| distance(c, p) < SAME_POINT) {
            centres.push(p);
            if centres.len() >= cap {
                break;
            }
        }
    }
    centres.len()
}

/// Classify from the Poincaré samples and the Lyapunov exponent (if computed).
pub fn classify(points: &[[f64; NX]], lyapunov: Option<f64>) -> (Regime, usize) {
    let n = distinct_points(points, 10_000);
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

/// First time after which |R_A - R_B| stays below `tol` until the end of the series (NaN if
/// it never does).
pub fn synchronisation_time(t: &[f64], diff: &[f64], tol: f64) -> f64 {
    let mut last_bad = None;
    for (i, d) in diff.iter().enumerate() {
        if d.abs() >= tol {
            last_bad = Some(i);
        }
    }
    match last_bad {
        None => t.first().copied().unwrap_or(f64::NAN),
        Some(i) if i + 1 < t.len() => t[i + 1],
        Some(_) => f64::NAN,
    }
}
