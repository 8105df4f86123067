//! A soil patch, an axis-aligned rectangle of the floor, and where a point is against a set
//! of them.
use crate::model::{ModelError, Real};

/// A soil patch [x_min, x_max] x [y_min, y_max] of the floor frame [m]; its boundary belongs
/// to it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Patch {
    pub x_min: Real,
    pub x_max: Real,
    pub y_min: Real,
    pub y_max: Real,
}

/// `[x_min, x_max, y_min, y_max]`, the scenarios' notation.
impl From<[Real; 4]> for Patch {
    fn from(b: [Real; 4]) -> Patch {
        Patch {
            x_min: b[0],
            x_max: b[1],
            y_min: b[2],
            y_max: b[3],
        }
    }
}

impl Patch {
    pub fn contains(&self, x: Real, y: Real) -> bool {
        x >= self.x_min && x <= self.x_max && y >= self.y_min && y <= self.y_max
    }

    /// The signed distance of (x, y) to the patch's boundary [m]: inside, the distance to
    /// the nearest edge (> 0, 0 on the edge); outside, minus the Euclidean distance to the
    /// rectangle. Continuous and 1-Lipschitz; `>= 0` exactly where [`Patch::contains`] holds
    /// (the sign of a - b is exact in floating point).
    pub fn signed_distance(&self, x: Real, y: Real) -> Real {
        // Per axis: > 0 outside the patch's extent, the distance to it.
        let dx = (self.x_min - x).max(x - self.x_max);
        let dy = (self.y_min - y).max(y - self.y_max);
        if dx <= 0.0 && dy <= 0.0 {
            -dx.max(dy)
        } else {
            -dx.max(0.0).hypot(dy.max(0.0))
        }
    }

    /// A finite patch with min < max on both axes, or the error naming the bad bound.
    pub fn check(&self) -> Result<(), ModelError> {
        super::finite_parameters([
            ("x_min", self.x_min),
            ("x_max", self.x_max),
            ("y_min", self.y_min),
            ("y_max", self.y_max),
        ])?;
        if self.x_min >= self.x_max {
            return Err(ModelError::InvalidParameter {
                name: "x_min",
                value: self.x_min,
                reason: "must be < x_max of the same patch",
            });
        }
        if self.y_min >= self.y_max {
            return Err(ModelError::InvalidParameter {
                name: "y_min",
                value: self.y_min,
                reason: "must be < y_max of the same patch",
            });
        }
        Ok(())
    }
}

/// Whether (x, y) is on one of the patches.
pub fn on_patch(patches: &[Patch], x: Real, y: Real) -> bool {
    patches.iter().any(|p| p.contains(x, y))
}

/// The largest signed distance of (x, y) to one of the patches [m] (-inf for none): > 0 on
/// the patches (boundary: 0), < 0 off them; continuous, so a master can locate its zero
/// crossing. Off the patches it is exactly minus the distance to their union; on them it is
/// the distance to the nearest edge of the deepest patch, a lower bound of the distance to
/// the union's boundary (exact where the patches neither overlap nor touch).
pub fn patch_indicator(patches: &[Patch], x: Real, y: Real) -> Real {
    patches
        .iter()
        .map(|p| p.signed_distance(x, y))
        .fold(Real::NEG_INFINITY, Real::max)
}
