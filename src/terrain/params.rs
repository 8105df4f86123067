//! Parameters of the terrain as fixed-size arrays (so that they are `Copy` and map one to one
//! onto FMI Real parameters, as the controller's waypoints do).
use super::{Patch, SoilForcing};
use crate::model::{ModelError, Real};

/// Largest number of soil patches.
pub const N_PATCH_MAX: usize = 16;

/// The patches and the soil force (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TerrainParams {
    /// Number of patches in use, 1 ..= N_PATCH_MAX; entries past it are ignored. Default 2.
    pub n_patches: usize,
    /// The patches [m]. Default: the two of scenarios/fig14.toml, [2, 7] x [4, 6.5] (on the
    /// straight excerpt III of the Fig. 11 path) and [-6, 1] x [3.5, 14] (the second turn and
    /// the final straight).
    pub patches: [Patch; N_PATCH_MAX],
    /// The force on a wheel on a patch. Default: the paper's (see [`SoilForcing`]).
    pub forcing: SoilForcing,
}

impl Default for TerrainParams {
    fn default() -> Self {
        TerrainParams::from_patches(
            &[
                Patch {
                    x_min: 2.0,
                    x_max: 7.0,
                    y_min: 4.0,
                    y_max: 6.5,
                },
                Patch {
                    x_min: -6.0,
                    x_max: 1.0,
                    y_min: 3.5,
                    y_max: 14.0,
                },
            ],
            SoilForcing::default(),
        )
        .expect("two valid patches")
    }
}

impl TerrainParams {
    /// Parameters from a list of patches (at most N_PATCH_MAX) and a forcing, checked.
    pub fn from_patches(patches: &[Patch], forcing: SoilForcing) -> Result<Self, ModelError> {
        let mut p = TerrainParams {
            n_patches: patches.len(),
            patches: [Patch::default(); N_PATCH_MAX],
            forcing,
        };
        if patches.len() <= N_PATCH_MAX {
            p.patches[..patches.len()].copy_from_slice(patches);
        }
        p.validate()?;
        Ok(p)
    }

    /// The patches in use.
    pub fn used(&self) -> &[Patch] {
        &self.patches[..self.n_patches.min(N_PATCH_MAX)]
    }

    /// n_patches in range, every used patch finite with min < max, the forcing finite.
    pub fn validate(&self) -> Result<(), ModelError> {
        if self.n_patches == 0 || self.n_patches > N_PATCH_MAX {
            return Err(ModelError::InvalidParameter {
                name: "n_patches",
                value: self.n_patches as Real,
                reason: "between 1 and 16 patches",
            });
        }
        for p in self.used() {
            p.check()?;
        }
        self.forcing.check()
    }
}
