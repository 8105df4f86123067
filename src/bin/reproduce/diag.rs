//! Diagnostics of a forced response: distinct Poincaré points and the regime. The rule and
//! its thresholds live in the crate ([`origami_robot::master::regime`]), shared with the
//! runner's summary; this is the reproduction's view of it on fixed-size state arrays.
pub use origami_robot::master::regime::Regime;
use origami_robot::master::regime::{self, weights};

use crate::sim::{NX, STATES};

fn robot_weights() -> Vec<f64> {
    weights(&STATES)
}

/// Number of distinct points (greedy clustering at [`regime::SAME_POINT`]), capped at `cap`.
pub fn distinct_points(points: &[[f64; NX]], cap: usize) -> usize {
    regime::distinct_points(&robot_weights(), points, cap)
}

/// Classify from the Poincaré samples and the Lyapunov exponent (if computed).
pub fn classify(points: &[[f64; NX]], lyapunov: Option<f64>) -> (Regime, usize) {
    regime::classify(&robot_weights(), points, lyapunov)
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
