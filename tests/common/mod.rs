//! Shared helpers of the model tests: a deterministic random generator and integrators.
#![allow(dead_code)]
pub mod alloc;
pub mod log;
pub mod log3;
pub mod packed;
pub mod plot;
use origami_robot::model::{idx, Inputs, Robot, StateVec, NX};

/// SplitMix64: a small deterministic generator for random test states.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// A random state inside the operating range (radii away from the range ends).
pub fn random_state(robot: &Robot, rng: &mut Rng) -> StateVec<f64> {
    let cell = robot.cell();
    let (lo, hi) = (cell.r_closed + 0.004, cell.r_open - 0.004);
    let mut x = [0.0; NX];
    x[idx::X] = rng.uniform(-5.0, 5.0);
    x[idx::Y] = rng.uniform(-5.0, 5.0);
    x[idx::PHI] = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
    x[idx::R_A] = rng.uniform(lo, hi);
    x[idx::R_B] = rng.uniform(lo, hi);
    x[idx::V] = rng.uniform(-3.0, 3.0);
    x[idx::PHI_DOT] = rng.uniform(-4.0, 4.0);
    x[idx::R_A_DOT] = rng.uniform(-0.5, 0.5);
    x[idx::R_B_DOT] = rng.uniform(-0.5, 0.5);
    x
}

/// Random inputs (temperatures around the transformation range, torques, soil forces).
pub fn random_inputs(rng: &mut Rng) -> Inputs<f64> {
    Inputs {
        t_a: rng.uniform(280.0, 370.0),
        t_b: rng.uniform(280.0, 370.0),
        tau_a: rng.uniform(-0.05, 0.05),
        tau_b: rng.uniform(-0.05, 0.05),
        f_a: rng.uniform(-10.0, 10.0),
        f_b: rng.uniform(-10.0, 10.0),
        v_ref: rng.uniform(0.0, 3.0),
    }
}
