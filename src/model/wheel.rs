//! One deformable wheel at radius R: cell lengths, actuator energies and forces, and the mass
//! model (shell + two end plates) with its R-derivatives (docs/MODEL.md §4).
use super::math::{Real, Scalar};
use super::origami::CellGeometry;
use super::params::WheelParams;
use super::sma::{BiasSpring, SmaSpring};
use std::f64::consts::PI;

/// Inertia of one wheel about its own centre, and of its internal (radial) motion.
#[derive(Debug, Clone, Copy)]
pub struct WheelInertia<S> {
    /// Transverse moment of inertia I1(R) [kg.m^2].
    pub i1: S,
    /// dI1/dR [kg.m].
    pub i1_r: S,
    /// Axial (spin) moment of inertia I2(R) [kg.m^2].
    pub i2: S,
    /// dI2/dR [kg.m].
    pub i2_r: S,
    /// Mass of the radial motion mu(R) (kinetic energy mu Rdot^2 / 2) [kg].
    pub mu: S,
    /// dmu/dR [kg/m].
    pub mu_r: S,
}

/// Everything about one wheel that depends only on its own radius and temperature.
#[derive(Debug, Clone, Copy)]
pub struct WheelShape<S> {
    /// SMA length L1 [m].
    pub l1: S,
    /// Bias-spring half-length L2 [m] and its R-derivatives.
    pub l2: S,
    pub l2_r: S,
    pub l2_rr: S,
    pub inertia: WheelInertia<S>,
    /// d(e_sma + e_bias)/dR of [`WheelEnergies`] [N].
    pub force_r: S,
}

/// The actuators' energies at one radius and temperature (not needed by the equations of
/// motion, which take the force [`WheelShape::force_r`]).
#[derive(Debug, Clone, Copy)]
pub struct WheelEnergies<S> {
    /// Actuator potential energy of the wheel (all SMA springs + bias spring) [J].
    pub e_sma: S,
    pub e_bias: S,
    /// d e_sma / dT [J/K].
    pub e_sma_t: S,
}

/// The wheel model: geometry + actuators + mass distribution, with precomputed constants.
#[derive(Debug, Clone, Copy)]
pub struct Wheel {
    pub cell: CellGeometry,
    pub sma: SmaSpring,
    pub bias: BiasSpring,
    /// Number of SMA springs.
    pub n_sma: Real,
    /// Stress-free SMA length L1_0 [m].
    pub l1_0: Real,
    /// Shell mass m_W - 2 M [kg].
    pub m_shell: Real,
    pub m_plate: Real,
    pub r_plate: Real,
    /// dL1/dR = 2 sin(pi/8) (Eq. 5).
    pub l1_r: Real,
}

impl Wheel {
    pub fn new(
        cell: CellGeometry,
        sma: SmaSpring,
        bias: BiasSpring,
        n_sma: Real,
        l1_0: Real,
        w: &WheelParams,
    ) -> Self {
        Wheel {
            cell,
            sma,
            bias,
            n_sma,
            l1_0,
            m_shell: w.m_w - 2.0 * w.m_plate,
            m_plate: w.m_plate,
            r_plate: w.r_plate,
            l1_r: 2.0 * (PI / 8.0).sin(),
        }
    }

    /// Mass model: the shell is a thin cylinder of radius R and length 2 L2 (mass m_shell),
    /// the plates are uniform discs (mass M, radius r_plate) at +-L2 on the axle.
    #[inline]
    pub fn inertia<S: Scalar>(&self, r: S, l2: S, l2_r: S, l2_rr: S) -> WheelInertia<S> {
        let ms = self.m_shell;
        let mp = self.m_plate;
        let rp2 = self.r_plate * self.r_plate;
        WheelInertia {
            i1: (r * r * 0.5 + l2 * l2 / 3.0) * ms + l2 * l2 * (2.0 * mp) + 0.5 * mp * rp2,
            i1_r: (r + l2 * l2_r * (2.0 / 3.0)) * ms + l2 * l2_r * (4.0 * mp),
            i2: r * r * ms + mp * rp2,
            i2_r: r * (2.0 * ms),
            mu: (l2_r * l2_r / 3.0 + 1.0) * ms + l2_r * l2_r * (2.0 * mp),
            mu_r: l2_r * l2_rr * (2.0 * ms / 3.0 + 4.0 * mp),
        }
    }

    /// Shape, actuator force and inertia at radius R and SMA temperature T (no range check).
    #[inline]
    pub fn shape<S: Scalar>(&self, r: S, t: S) -> WheelShape<S> {
        let [l2, l2_r, l2_rr] = self.cell.l2_derivatives(r);
        let l1 = r * self.l1_r;
        let u = l1 - self.l1_0;
        let force_r =
            self.sma.force(u, t) * (self.n_sma * self.l1_r) + self.bias.force_l2(l2) * l2_r;
        WheelShape {
            l1,
            l2,
            l2_r,
            l2_rr,
            inertia: self.inertia(r, l2, l2_r, l2_rr),
            force_r,
        }
    }

    /// The actuators' energies of a wheel of shape `w` at SMA temperature T (Eqs. 27-28).
    #[inline]
    pub fn energies<S: Scalar>(&self, w: &WheelShape<S>, t: S) -> WheelEnergies<S> {
        let u = w.l1 - self.l1_0;
        WheelEnergies {
            e_sma: self.sma.energy(u, t) * self.n_sma,
            e_bias: self.bias.energy(w.l2),
            e_sma_t: self.sma.energy_t(u) * self.n_sma,
        }
    }
}
