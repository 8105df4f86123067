//! The soil patches of Figs. 14-18 of the paper: where a wheel's contact point is on a patch,
//! the soil force of Sec. 5 acts on that wheel's radius. One place for the geometry (on which
//! patch a point is, its signed distance to the patches' boundary) and the force signal, used
//! by the master's terrain block and by `Terrain.fmu`. No FMI types here.
mod forcing;
mod params;
mod patch;

pub use self::forcing::SoilForcing;
pub use self::params::{TerrainParams, N_PATCH_MAX};
pub use self::patch::{on_patch, patch_indicator, Patch};

use crate::model::{ModelError, Real};

/// Every named parameter finite, or the error naming the first that is not.
fn finite_parameters<const N: usize>(named: [(&'static str, Real); N]) -> Result<(), ModelError> {
    match named.into_iter().find(|(_, v)| !v.is_finite()) {
        Some((name, value)) => Err(ModelError::InvalidParameter {
            name,
            value,
            reason: "not a finite number",
        }),
        None => Ok(()),
    }
}

/// The soil forces [F_A, F_B] at time t on wheels whose contact points are
/// `contacts` = [x_A, y_A, x_B, y_B] [m]: each wheel's force where its contact point is on a
/// patch, 0 elsewhere.
pub fn forces(patches: &[Patch], soil: &SoilForcing, t: f64, contacts: &[f64]) -> [f64; 2] {
    let force = |wheel: usize| {
        if on_patch(patches, contacts[2 * wheel], contacts[2 * wheel + 1]) {
            soil.force(wheel, t)
        } else {
            0.0
        }
    };
    [force(0), force(1)]
}

/// The event indicators of both wheels: the signed distance of each contact point to the
/// boundary of the patches (see [`patch_indicator`]), positive on a patch.
pub fn indicators(patches: &[Patch], contacts: &[f64]) -> [f64; 2] {
    [
        patch_indicator(patches, contacts[0], contacts[1]),
        patch_indicator(patches, contacts[2], contacts[3]),
    ]
}
