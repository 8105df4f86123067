//! Parameters of the steering controller. The defaults are the values measured on the robot
//! and heater models at 2 m/s (docs/STEERING.md §1, §4), each field says where it comes from.
use crate::model::{ModelError, Real};

/// Largest number of waypoints (the arrays are fixed-size so that the parameters are `Copy`
/// and map one-to-one onto FMI Real parameters).
pub const N_WP_MAX: usize = 32;

/// Everything the controller needs to know (SI units, temperatures in K).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteeringParams {
    /// Sample period T_s [s]. Default 0.05.
    pub t_s: Real,
    /// Number of waypoints in use, 1..=N_WP_MAX. Default 4 (the square below).
    pub n_wp: usize,
    /// Waypoint x coordinates (floor frame, of G) [m]; entries past `n_wp` are ignored.
    /// Default: a counter-clockwise square of side 16 m, (16, 0), (16, 16), (0, 16), (0, 0)
    /// (two left turns need about 6 s between them for the braked wheel to cool open).
    pub x_wp: [Real; N_WP_MAX],
    /// Waypoint y coordinates [m].
    pub y_wp: [Real; N_WP_MAX],
    /// A waypoint counts as reached within this distance of G [m]. Default 1.0 (a third of
    /// the turning radius).
    pub r_accept: Real,
    /// A waypoint that falls behind the robot (bearing beyond +-90 deg) within this distance
    /// counts as passed [m]. Default 2.0.
    pub r_pass: Real,
    /// Extra lead of the waypoint switch [s]. The controller turns to the next waypoint once
    /// the robot, going straight, would pass the current one within `r_pass` in less than
    /// the onset latency of that turn (computed from the temperatures with `heat_rate`,
    /// `tau_cool`, `t_amb`, `t_yaw`) plus t_lead. Default 0.
    pub t_lead: Real,
    /// Look-ahead distance along the segment to the current waypoint [m]; the controller
    /// steers towards that point (clamped to the waypoint). Default 6.0 (twice the turning
    /// radius with one wheel closed, 2.5-3.0 m).
    pub lookahead: Real,
    /// Current limit of each heater [A]. Default 10 (closes a wheel in about 1 s at 2 m/s).
    pub i_max: Real,
    /// Highest SMA temperature ever allowed [K]. Default 363 (20 K above the closing
    /// temperature; overheating degrades NiTi, docs/STEERING.md §3).
    pub t_max: Real,
    /// The current is cut when T >= t_max - t_guard [K]: margin for one sample of heating
    /// (at most 2 K at 10 A) and the thermal lag. Default 5.
    pub t_guard: Real,
    /// Temperature above which an open wheel snaps closed [K]. Default 343.5: measured on
    /// the robot model rolling at 2 m/s with 0.5 K/s ramps (at rest: 342.76 K, docs/MODEL.md).
    pub t_close: Real,
    /// Temperature below which a closed wheel reopens [K]. Default 317.5: measured on the
    /// robot model rolling at 2 m/s with -0.5 K/s ramps (at rest: 314.61 K, docs/MODEL.md).
    pub t_open: Real,
    /// The phase estimate switches t_confirm past t_close / t_open; a closed wheel below
    /// t_open + t_confirm may have reopened and is closed again before it is held [K].
    /// Default 3.
    pub t_confirm: Real,
    /// Set point while closing a wheel [K]. Default 349 (6 K past t_close).
    pub t_heat: Real,
    /// Set point holding a closed wheel [K]. Default 322.5 (5 K above t_open: the wheel
    /// stays closed while held and reopens about 1.4 s after its current is cut).
    pub t_hold: Real,
    /// Set point holding an open wheel ready to close [K]. Default 325 (closes in about
    /// 0.9 s at 10 A and 2 m/s).
    pub t_ready: Real,
    /// Trim: while driving straight the two set points are moved apart by
    /// k_trim * (predicted heading error) [K/rad], limited to +-trim_max. Default 40.
    pub k_trim: Real,
    /// Largest trim of one wheel's set point [K] (a closed wheel is trimmed upwards only).
    /// Default 12 (about +-0.1 rad/s of yaw rate on the open branch, 0.05 closed).
    pub trim_max: Real,
    /// A turn starts when the predicted heading error exceeds e_on [rad]. Default 0.7 (a
    /// turn changes the heading by 1 rad at least; smaller errors are left to the trim).
    pub e_on: Real,
    /// A turn ends when the predicted heading error falls below e_off [rad]. Default 0.05.
    pub e_off: Real,
    /// A turn against the present rotation waits until |yaw rate| < omega_settle [rad/s].
    /// Default 0.15 (a fifth of the turning rate with one wheel closed, 0.8 rad/s).
    pub omega_settle: Real,
    /// Anticipation: the predicted heading error is e - omega (t_yaw + t_brake), omega the
    /// measured yaw rate, t_brake counted only while the wheels are in different phases.
    /// t_yaw is the yaw decay time once both wheels are equal [s]. Default 0.8 (measured:
    /// a 0.81 rad/s turn braked instantly turns 0.67 rad further).
    pub t_yaw: Real,
    /// Time to close the open wheel from its ready temperature and for it to snap [s].
    /// Default 1.0 (325 -> 346.5 K at 10 A and 2 m/s: 0.85 s, plus the snap).
    pub t_brake: Real,
    /// Both closed wheels are released (cooled open together) only when the current
    /// waypoint is more than t_release_min away at the present speed [s]. Default 10 (the
    /// release takes about 6 s and trims little).
    pub t_release_min: Real,
    /// While both wheels are released, the cooler one is held t_sync below the hotter one
    /// [K] (so that they never swap roles and keep each other warm). Default 0.3.
    pub t_sync: Real,
    /// Heating rate of a wheel at the current limit, for the onset latency [K/s]. Default 25
    /// (heater model: 10 A near 330 K at 2 m/s).
    pub heat_rate: Real,
    /// Cooling time constant of a wheel, C / (h S), for the onset latency [s]. Default 8.9
    /// (heater model at 2 m/s).
    pub tau_cool: Real,
    /// Ambient temperature assumed for the onset latency [K]. Default 288.
    pub t_amb: Real,
    /// A straight phase estimate is contradicted by |yaw rate| > omega_mismatch, a turn
    /// estimate (one wheel closed, the other open) by a yaw rate below omega_mismatch the
    /// way it should turn [rad/s] ... Default 0.4 (half the turning rate).
    pub omega_mismatch: Real,
    /// ... lasting t_mismatch [s]; both wheels are then taken as knocked to an unknown
    /// branch and heated closed. Default 1.5.
    pub t_mismatch: Real,
    /// A turn estimate contradicted by a turn the other way, faster than omega_mismatch,
    /// needs only t_wrong_way [s] (a wheel below the closed branch turns the robot the wrong
    /// way at once, docs/STEERING.md §2). Default 0.5.
    pub t_wrong_way: Real,
    /// Time constant of the yaw-rate filter [s]. Default 0.1.
    pub t_filter: Real,
    /// Proportional gain of the temperature loops, on I^2 [A^2/K]. Default 20.
    pub k_p: Real,
    /// Integral gain of the temperature loops [A^2/(K.s)]. Default 4.
    pub k_i: Real,
    /// A waypoint is flagged unreachable (and skipped) when the distance to it has not
    /// improved by `progress_min` for this long [s]. Default 12.
    pub t_no_progress: Real,
    /// Distance improvement that counts as progress [m]. Default 0.2.
    pub progress_min: Real,
    /// While a wheel is heated at the current limit to close it, a temperature rate below
    /// this [K/s] ... Default 0.5.
    pub rate_min: Real,
    /// ... for `t_stall` [s] flags the current limit as too low. Default 1.0.
    pub t_stall: Real,
    /// ... and so does failing to close within this time [s]. Default 8.
    pub t_close_timeout: Real,
}

impl Default for SteeringParams {
    fn default() -> Self {
        let mut x_wp = [0.0; N_WP_MAX];
        let mut y_wp = [0.0; N_WP_MAX];
        let square = [(16.0, 0.0), (16.0, 16.0), (0.0, 16.0), (0.0, 0.0)];
        for (k, &(x, y)) in square.iter().enumerate() {
            x_wp[k] = x;
            y_wp[k] = y;
        }
        SteeringParams {
            t_s: 0.05,
            n_wp: square.len(),
            x_wp,
            y_wp,
            r_accept: 1.0,
            r_pass: 2.0,
            t_lead: 0.0,
            lookahead: 6.0,
            i_max: 10.0,
            t_max: 363.0,
            t_guard: 5.0,
            t_close: 343.5,
            t_open: 317.5,
            t_confirm: 3.0,
            t_heat: 349.0,
            t_hold: 322.5,
            t_ready: 325.0,
            k_trim: 40.0,
            trim_max: 12.0,
            e_on: 0.7,
            e_off: 0.05,
            omega_settle: 0.15,
            t_yaw: 0.8,
            t_brake: 1.0,
            t_release_min: 10.0,
            t_sync: 0.3,
            heat_rate: 25.0,
            tau_cool: 8.9,
            t_amb: 288.0,
            omega_mismatch: 0.4,
            t_mismatch: 1.5,
            t_wrong_way: 0.5,
            t_filter: 0.1,
            k_p: 20.0,
            k_i: 4.0,
            t_no_progress: 12.0,
            progress_min: 0.2,
            rate_min: 0.5,
            t_stall: 1.0,
            t_close_timeout: 8.0,
        }
    }
}

fn invalid(name: &'static str, value: Real, reason: &'static str) -> ModelError {
    ModelError::InvalidParameter {
        name,
        value,
        reason,
    }
}

fn positive(name: &'static str, value: Real) -> Result<(), ModelError> {
    if !value.is_finite() {
        return Err(invalid(name, value, "not a finite number"));
    }
    if value <= 0.0 {
        return Err(invalid(name, value, "must be > 0"));
    }
    Ok(())
}

fn non_negative(name: &'static str, value: Real) -> Result<(), ModelError> {
    if !value.is_finite() {
        return Err(invalid(name, value, "not a finite number"));
    }
    if value < 0.0 {
        return Err(invalid(name, value, "must be >= 0"));
    }
    Ok(())
}

impl SteeringParams {
    /// Waypoints from a list (at most N_WP_MAX), the rest of the parameters unchanged.
    pub fn with_waypoints(mut self, waypoints: &[(Real, Real)]) -> Result<Self, ModelError> {
        if waypoints.is_empty() || waypoints.len() > N_WP_MAX {
            return Err(invalid(
                "n_wp",
                waypoints.len() as Real,
                "between 1 and 32 waypoints",
            ));
        }
        self.x_wp = [0.0; N_WP_MAX];
        self.y_wp = [0.0; N_WP_MAX];
        for (k, &(x, y)) in waypoints.iter().enumerate() {
            self.x_wp[k] = x;
            self.y_wp[k] = y;
        }
        self.n_wp = waypoints.len();
        self.validate()?;
        Ok(self)
    }

    /// Check finiteness, signs and the ordering of the temperatures:
    /// t_open - t_confirm > 0, t_open + t_confirm < t_hold, t_hold + trim_max < t_close,
    /// t_ready + trim_max < t_close, t_close + t_confirm < t_heat <= t_max - t_guard.
    pub fn validate(&self) -> Result<(), ModelError> {
        positive("T_s", self.t_s)?;
        if self.n_wp == 0 || self.n_wp > N_WP_MAX {
            return Err(invalid(
                "n_wp",
                self.n_wp as Real,
                "between 1 and 32 waypoints",
            ));
        }
        for k in 0..self.n_wp {
            if !self.x_wp[k].is_finite() {
                return Err(invalid("x_wp", self.x_wp[k], "not a finite number"));
            }
            if !self.y_wp[k].is_finite() {
                return Err(invalid("y_wp", self.y_wp[k], "not a finite number"));
            }
        }
        positive("r_accept", self.r_accept)?;
        non_negative("t_lead", self.t_lead)?;
        if self.r_pass.is_nan() || self.r_pass < self.r_accept {
            return Err(invalid("r_pass", self.r_pass, "must be >= r_accept"));
        }
        non_negative("lookahead", self.lookahead)?;
        non_negative("I_max", self.i_max)?;
        positive("T_max", self.t_max)?;
        non_negative("T_guard", self.t_guard)?;
        positive("T_close", self.t_close)?;
        positive("T_open", self.t_open)?;
        non_negative("T_confirm", self.t_confirm)?;
        positive("T_heat", self.t_heat)?;
        positive("T_hold", self.t_hold)?;
        positive("T_ready", self.t_ready)?;
        non_negative("k_trim", self.k_trim)?;
        non_negative("trim_max", self.trim_max)?;
        positive("e_on", self.e_on)?;
        non_negative("e_off", self.e_off)?;
        non_negative("omega_settle", self.omega_settle)?;
        non_negative("t_yaw", self.t_yaw)?;
        non_negative("t_brake", self.t_brake)?;
        non_negative("t_release_min", self.t_release_min)?;
        non_negative("T_sync", self.t_sync)?;
        positive("heat_rate", self.heat_rate)?;
        positive("tau_cool", self.tau_cool)?;
        positive("T_amb", self.t_amb)?;
        if self.t_amb >= self.t_open {
            return Err(invalid(
                "T_amb",
                self.t_amb,
                "must be below T_open (the wheels must cool open)",
            ));
        }
        positive("omega_mismatch", self.omega_mismatch)?;
        positive("t_mismatch", self.t_mismatch)?;
        positive("t_wrong_way", self.t_wrong_way)?;
        non_negative("t_filter", self.t_filter)?;
        non_negative("k_p", self.k_p)?;
        non_negative("k_i", self.k_i)?;
        positive("t_no_progress", self.t_no_progress)?;
        non_negative("progress_min", self.progress_min)?;
        non_negative("rate_min", self.rate_min)?;
        positive("t_stall", self.t_stall)?;
        positive("t_close_timeout", self.t_close_timeout)?;
        if self.e_off >= self.e_on {
            return Err(invalid("e_off", self.e_off, "must be < e_on (hysteresis)"));
        }
        if self.t_open - self.t_confirm <= 0.0 || self.t_open >= self.t_close {
            return Err(invalid(
                "T_open",
                self.t_open,
                "must lie in (T_confirm, T_close)",
            ));
        }
        if self.t_hold <= self.t_open + self.t_confirm
            || self.t_hold + self.trim_max >= self.t_close
        {
            return Err(invalid(
                "T_hold",
                self.t_hold,
                "must lie in (T_open + T_confirm, T_close - T_confirm - trim_max)",
            ));
        }
        if self.t_ready + self.trim_max >= self.t_close - self.t_confirm
            || self.t_ready - self.trim_max <= self.t_amb
        {
            return Err(invalid(
                "T_ready",
                self.t_ready,
                "must lie in (T_amb + trim_max, T_close - T_confirm - trim_max)",
            ));
        }
        if self.t_heat <= self.t_close + self.t_confirm {
            return Err(invalid(
                "T_heat",
                self.t_heat,
                "must exceed T_close + T_confirm (the closing must be confirmed)",
            ));
        }
        if self.t_heat > self.t_max - self.t_guard {
            return Err(invalid(
                "T_heat",
                self.t_heat,
                "must not exceed T_max - T_guard",
            ));
        }
        Ok(())
    }

    /// Waypoint k as a point [m].
    pub fn waypoint(&self, k: usize) -> [Real; 2] {
        [self.x_wp[k], self.y_wp[k]]
    }
}
