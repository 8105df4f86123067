//! Parameters of the robot. Every default is either Table 2 of the paper or a value chosen
//! in `docs/MODEL.md` (parameter table, with the reason for each choice).
use super::error::ModelError;
use super::math::Real;
use super::params_check::{non_negative, positive};

/// How the wheels are driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DriveMode {
    /// The motor torques `tau_A`, `tau_B` are inputs.
    Torque = 1,
    /// A speed servo computes one common torque for both wheels so that the forward speed
    /// follows `v_ref` with first-order dynamics (time constant `T_v`); see docs/MODEL.md §6.
    Speed = 2,
}

impl DriveMode {
    pub fn from_int(i: i32) -> Option<DriveMode> {
        match i {
            1 => Some(DriveMode::Torque),
            2 => Some(DriveMode::Speed),
            _ => None,
        }
    }
}

/// Dimensions of the waterbomb unit cell (Eqs. 1-6, Fig. 5). Not given by the paper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrigamiCellParams {
    /// Panel length `a` of Eq. 3 (L1 = 2 a sin(theta_c)) [m]. Default 0.0625.
    pub a: Real,
    /// Panel length `b` of Eqs. 1-2 [m]. Default 0.070.
    pub b: Real,
    /// End radius `r` of Eq. 2 [m]. Default 0.015.
    pub r: Real,
    /// Sector angle `lambda` of Eq. 6 [rad]. Default 40 deg.
    pub lambda: Real,
}

impl Default for OrigamiCellParams {
    fn default() -> Self {
        OrigamiCellParams {
            a: 0.0625,
            b: 0.070,
            r: 0.015,
            lambda: 40.0_f64.to_radians(),
        }
    }
}

/// One SMA helical spring (Falk polynomial, Eq. 27) and the way it is mounted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmaSpringParams {
    /// Falk coefficient c1 [Pa/K]. Table 2: 5 MPa/K.
    pub c1: Real,
    /// Falk coefficient c2 [Pa]. Table 2: 7.0e4 MPa.
    pub c2: Real,
    /// Falk coefficient c3 [Pa]. Table 2: 7.0e6 MPa.
    pub c3: Real,
    /// Martensite temperature T_M [K]. Table 2: 291.4 K.
    pub t_m: Real,
    /// Wire diameter d_S [m]. Table 2: 1.0 mm.
    pub d_s: Real,
    /// Coil diameter D_S [m]. Table 2: 2.5 mm.
    pub big_d_s: Real,
    /// Number of active coils N_S [-]. Table 2: 10.
    pub n_s: Real,
    /// Number of SMA springs around the wheel [-]. Paper: 8.
    pub count: Real,
    /// Stress-free (austenite) length of one SMA spring L1_0 [m] (chosen, docs/MODEL.md).
    pub l1_0: Real,
}

impl Default for SmaSpringParams {
    fn default() -> Self {
        SmaSpringParams {
            c1: 5.0e6,
            c2: 7.0e10,
            c3: 7.0e12,
            t_m: 291.4,
            d_s: 1.0e-3,
            big_d_s: 2.5e-3,
            n_s: 10.0,
            count: 8.0,
            l1_0: 0.087_655,
        }
    }
}

/// The axial linear bias spring (Eq. 28, with the helical stiffness G d^4 / (8 D^3 N)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BiasSpringParams {
    /// Shear modulus G_E [Pa]. Table 2: 30 GPa.
    pub g_e: Real,
    /// Wire diameter d_E [m]. Table 2: 2 mm.
    pub d_e: Real,
    /// Coil diameter D_E [m]. Table 2: 30 mm.
    pub big_d_e: Real,
    /// Number of active coils N_E [-]. Table 2: 40.
    pub n_e: Real,
    /// Free half-length L2_0 of the bias spring [m] (chosen, docs/MODEL.md).
    pub l2_0: Real,
}

impl Default for BiasSpringParams {
    fn default() -> Self {
        BiasSpringParams {
            g_e: 30.0e9,
            d_e: 2.0e-3,
            big_d_e: 30.0e-3,
            n_e: 40.0,
            l2_0: 0.100,
        }
    }
}

/// Mass and inertia model of one origami wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelParams {
    /// Mass of one wheel including its two end plates m_W [kg]. (m_t - m_G)/2 of Table 2.
    pub m_w: Real,
    /// Mass of one acrylic end plate M [kg]. Table 2: 0.012.
    pub m_plate: Real,
    /// Radius of an end plate (a uniform disc) [m] (chosen).
    pub r_plate: Real,
}

impl Default for WheelParams {
    fn default() -> Self {
        WheelParams {
            m_w: 0.032,
            m_plate: 0.012,
            r_plate: 0.030,
        }
    }
}

/// The chassis: a uniform box of mass m_G centred on the axle midpoint G.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChassisParams {
    /// Chassis mass m_G [kg]. Table 2: 0.1.
    pub m_g: Real,
    /// Half-distance between the wheel centres along the axle d [m] (chosen).
    pub d: Real,
    /// Box length along the driving direction [m] (chosen).
    pub lx: Real,
    /// Box length along the axle [m] (chosen).
    pub ly: Real,
    /// Box height [m] (chosen).
    pub lz: Real,
}

impl Default for ChassisParams {
    fn default() -> Self {
        ChassisParams {
            m_g: 0.1,
            d: 0.25,
            lx: 0.10,
            ly: 0.16,
            lz: 0.05,
        }
    }
}

/// All parameters of the robot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotParams {
    pub cell: OrigamiCellParams,
    pub sma: SmaSpringParams,
    pub bias: BiasSpringParams,
    pub wheel: WheelParams,
    pub chassis: ChassisParams,
    /// Origami (radial) viscous damping xi [N.s/m] (chosen).
    pub xi: Real,
    /// Wheel rolling-resistance coefficient xi_w [N.m.s/rad]. Sec. 5: 0.001.
    pub xi_w: Real,
    /// Gravity g [m/s^2].
    pub g: Real,
    /// Drive mode (torque- or speed-driven).
    pub drive_mode: DriveMode,
    /// Time constant of the speed servo T_v [s] (speed mode only).
    pub t_v: Real,
}

impl Default for RobotParams {
    fn default() -> Self {
        RobotParams {
            cell: OrigamiCellParams::default(),
            sma: SmaSpringParams::default(),
            bias: BiasSpringParams::default(),
            wheel: WheelParams::default(),
            chassis: ChassisParams::default(),
            xi: 1.0,
            xi_w: 0.001,
            g: 9.81,
            drive_mode: DriveMode::Torque,
            t_v: 0.05,
        }
    }
}

impl RobotParams {
    /// Check every parameter for finiteness and physical sign.
    pub fn validate(&self) -> Result<(), ModelError> {
        let c = &self.cell;
        positive("a", c.a)?;
        positive("b", c.b)?;
        non_negative("r", c.r)?;
        positive("lambda", c.lambda)?;
        if c.lambda >= std::f64::consts::FRAC_PI_2 {
            // The table declares max = the double just below pi/2.
            return Err(ModelError::InvalidParameter {
                name: "lambda",
                value: c.lambda,
                reason: "must be < pi/2",
            });
        }
        let s = &self.sma;
        positive("c1", s.c1)?;
        positive("c2", s.c2)?;
        positive("c3", s.c3)?;
        positive("T_M", s.t_m)?;
        positive("d_S", s.d_s)?;
        positive("D_S", s.big_d_s)?;
        positive("N_S", s.n_s)?;
        non_negative("n_SMA", s.count)?;
        positive("L1_0", s.l1_0)?;
        let b = &self.bias;
        positive("G_E", b.g_e)?;
        positive("d_E", b.d_e)?;
        positive("D_E", b.big_d_e)?;
        positive("N_E", b.n_e)?;
        positive("L2_0", b.l2_0)?;
        let w = &self.wheel;
        positive("m_W", w.m_w)?;
        non_negative("M", w.m_plate)?;
        non_negative("r_plate", w.r_plate)?;
        if 2.0 * w.m_plate >= w.m_w {
            return Err(ModelError::InvalidParameter {
                name: "M",
                value: w.m_plate,
                reason: "two end plates must weigh less than the wheel (2 M < m_W)",
            });
        }
        let ch = &self.chassis;
        positive("m_G", ch.m_g)?;
        positive("d", ch.d)?;
        non_negative("chassis_lx", ch.lx)?;
        non_negative("chassis_ly", ch.ly)?;
        non_negative("chassis_lz", ch.lz)?;
        non_negative("xi", self.xi)?;
        non_negative("xi_w", self.xi_w)?;
        non_negative("g", self.g)?;
        positive("T_v", self.t_v)?;
        Ok(())
    }

    /// Total mass m_t = m_G + 2 m_W [kg] (Table 2: 0.164).
    pub fn m_t(&self) -> Real {
        self.chassis.m_g + 2.0 * self.wheel.m_w
    }
}
