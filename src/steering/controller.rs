//! The sampled controller: guidance (look-ahead point, anticipated heading error), a turn
//! relay with hysteresis, a wheel-phase logic for the snap-through wheels, and one
//! temperature loop per heater with a T_max guard (docs/STEERING.md §2).
use super::guidance::{carrot, wrap_angle};
use super::params::SteeringParams;
use crate::model::{ModelError, Real};

/// What the controller is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Both wheels in the same phase (straight), trimmed by the set-point difference.
    Straight = 0,
    /// Turning left: wheel A closed, B open.
    Left = 1,
    /// Turning right: wheel A open, B closed.
    Right = 2,
    /// Both wheels closed and the heading settled: both cool open together (the cooler
    /// one is heated to track the hotter one), back to open wheels with fast turn onsets.
    Release = 3,
    /// The current limit cannot close a wheel: both currents off (latched).
    Fault = 4,
    /// Every waypoint was handled: both currents off.
    Done = 5,
}

/// The controller's estimate of a wheel's shape, from its temperature history (the
/// wheel's snap-through hysteresis: closes above t_close, reopens below t_open).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Confirmed open: cooled below t_open - t_confirm, and not warmed near t_close since.
    Open,
    /// Confirmed closed: heated above t_close + t_confirm, and not cooled near t_open since.
    Closed,
    /// Within t_confirm of the threshold it may have crossed: resolved by heating it closed
    /// or cooling it open for sure.
    Uncertain,
    /// The yaw rate contradicted the estimate: a soil force may have snapped the wheel to any
    /// branch, including the one below the closed branch, which persists down to ambient
    /// (cooling does not reopen it). Resolved only by heating it closed for sure
    /// (t_close + t_confirm lies above the end of that branch, docs/STEERING.md §2).
    Knocked,
}

/// Inputs sampled every T_s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteeringInputs {
    /// Position of G on the floor [m] (the robot's `x_G`, `y_G`).
    pub x_g: Real,
    pub y_g: Real,
    /// Yaw, counter-clockwise, unwrapped [rad].
    pub phi: Real,
    /// SMA temperatures of wheels A (left) and B (right) [K].
    pub t_a: Real,
    pub t_b: Real,
}

/// Outputs of one sample; the currents are held until the next sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteeringOutputs {
    /// Heater currents of wheels A and B, 0 <= I <= i_max [A].
    pub i_a: Real,
    pub i_b: Real,
    /// Index of the waypoint being approached (n_wp when done).
    pub waypoint: usize,
    pub mode: Mode,
    /// A waypoint was skipped as unreachable: no progress towards it for t_no_progress
    /// (latched; `n_unreachable` counts them).
    pub unreachable: bool,
    /// How many waypoints were skipped as unreachable.
    pub n_unreachable: u32,
    /// The current limit is too low to close a wheel (latched; both currents are then 0).
    pub current_too_low: bool,
    /// A current demand was clipped at i_max in this sample.
    pub saturated: bool,
    /// The T_max guard cut a current in this sample.
    pub guard: bool,
    /// Heading error to the look-ahead point, and the anticipated one [rad].
    pub heading_error: Real,
    pub predicted_error: Real,
    /// Filtered yaw rate [rad/s].
    pub yaw_rate: Real,
    /// Phase estimates of wheels A and B.
    pub phase_a: Phase,
    pub phase_b: Phase,
}

/// The controller's memory between samples (Copy, so an FMU can save and restore it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteeringState {
    /// Samples taken so far.
    pub samples: u64,
    /// Current waypoint index.
    pub waypoint: usize,
    /// Start of the current segment (previous waypoint, or where the robot was) [m].
    pub segment_start: [Real; 2],
    pub mode: Mode,
    pub phase: [Phase; 2],
    /// Previous yaw and the filtered yaw rate.
    pub phi_prev: Real,
    pub yaw_rate: Real,
    /// Previous position and the filtered ground speed [m], [m/s].
    pub pos_prev: [Real; 2],
    pub speed: Real,
    /// Previous temperatures and filtered temperature rates [K], [K/s].
    pub t_prev: [Real; 2],
    pub t_rate: [Real; 2],
    /// Integral terms of the temperature loops [A^2].
    pub integral: [Real; 2],
    /// Time spent closing each wheel, and at the limit without heating up [s].
    pub closing_time: [Real; 2],
    pub stall_time: [Real; 2],
    /// Time the yaw rate has contradicted a straight estimate [s].
    pub mismatch_time: Real,
    /// Best distance to the current waypoint and time since it last improved [m], [s].
    pub best_distance: Real,
    pub since_progress: Real,
    pub unreachable: bool,
    pub n_unreachable: u32,
    pub current_too_low: bool,
}

impl Default for SteeringState {
    fn default() -> Self {
        SteeringState {
            samples: 0,
            waypoint: 0,
            segment_start: [0.0; 2],
            mode: Mode::Straight,
            phase: [Phase::Open; 2],
            phi_prev: 0.0,
            yaw_rate: 0.0,
            pos_prev: [0.0; 2],
            speed: 0.0,
            t_prev: [0.0; 2],
            t_rate: [0.0; 2],
            integral: [0.0; 2],
            closing_time: [0.0; 2],
            stall_time: [0.0; 2],
            mismatch_time: 0.0,
            best_distance: Real::INFINITY,
            since_progress: 0.0,
            unreachable: false,
            n_unreachable: 0,
            current_too_low: false,
        }
    }
}

/// The path-following controller.
#[derive(Debug, Clone, Copy)]
pub struct Steering {
    p: SteeringParams,
    s: SteeringState,
}

/// What one heater loop produced.
struct Heat {
    current: Real,
    saturated: bool,
    guard: bool,
}

impl Steering {
    /// Build the controller; fails on invalid parameters.
    pub fn new(p: SteeringParams) -> Result<Steering, ModelError> {
        p.validate()?;
        Ok(Steering {
            p,
            s: SteeringState::default(),
        })
    }

    pub fn params(&self) -> &SteeringParams {
        &self.p
    }

    pub fn state(&self) -> &SteeringState {
        &self.s
    }

    pub fn set_state(&mut self, s: SteeringState) {
        self.s = s;
    }

    /// Back to the initial state (the next sample starts a new run).
    pub fn reset(&mut self) {
        self.s = SteeringState::default();
    }

    fn check(u: &SteeringInputs) -> Result<(), ModelError> {
        let named = [
            ("x_G", u.x_g),
            ("y_G", u.y_g),
            ("Phi", u.phi),
            ("T_A", u.t_a),
            ("T_B", u.t_b),
        ];
        crate::model::params_check::all_finite(named)?;
        for (name, value) in [("T_A", u.t_a), ("T_B", u.t_b)] {
            if value <= 0.0 {
                return Err(ModelError::OutOfDomain {
                    name,
                    value,
                    min: 0.0,
                    max: Real::INFINITY,
                });
            }
        }
        Ok(())
    }

    /// One sample: read the pose and temperatures, return the currents to hold for T_s.
    pub fn sample(&mut self, u: &SteeringInputs) -> Result<SteeringOutputs, ModelError> {
        Self::check(u)?;
        let p = self.p;
        let pos = [u.x_g, u.y_g];
        let temp = [u.t_a, u.t_b];
        let s = &mut self.s;
        if s.samples == 0 {
            s.segment_start = pos;
            s.phi_prev = u.phi;
            s.pos_prev = pos;
            s.t_prev = temp;
            s.best_distance = distance(pos, p.waypoint(s.waypoint.min(p.n_wp - 1)));
        }
        s.samples = s.samples.saturating_add(1);

        // First-order filters of the measured yaw rate and temperature rates (backward
        // differences over one sample).
        let a = p.t_s / (p.t_s + p.t_filter);
        s.yaw_rate += a * ((u.phi - s.phi_prev) / p.t_s - s.yaw_rate);
        s.phi_prev = u.phi;
        s.speed += a * (distance(pos, s.pos_prev) / p.t_s - s.speed);
        s.pos_prev = pos;
        for ((rate, prev), &t) in s.t_rate.iter_mut().zip(&mut s.t_prev).zip(&temp) {
            *rate += a * ((t - *prev) / p.t_s - *rate);
            *prev = t;
        }

        // Phase estimates with the wheel's own hysteresis, confirmed t_confirm past it.
        for (phase, &t) in s.phase.iter_mut().zip(&temp) {
            *phase = if t >= p.t_close + p.t_confirm {
                Phase::Closed
            } else if *phase == Phase::Knocked {
                Phase::Knocked
            } else if t <= p.t_open - p.t_confirm {
                Phase::Open
            } else {
                match *phase {
                    Phase::Closed if t < p.t_open + p.t_confirm => Phase::Uncertain,
                    Phase::Open if t > p.t_close - p.t_confirm => Phase::Uncertain,
                    ph => ph,
                }
            };
        }
        // The yaw rate must agree with the estimate: equal definite phases drive straight,
        // A closed and B open turns left (B closed, A open: right) at about twice
        // omega_mismatch. A sustained turn, or a turn too slow or the wrong way, says a wheel
        // is not what its temperature suggests: a soil force can snap a wheel to another
        // branch mechanically (docs/STEERING.md §2).
        let definite = s
            .phase
            .iter()
            .all(|&ph| matches!(ph, Phase::Open | Phase::Closed));
        let straight_estimate = definite && s.phase[0] == s.phase[1];
        // A turn the other way than estimated, faster than omega_mismatch, is the strongest
        // contradiction: it needs only t_wrong_way (the timer runs t_mismatch / t_wrong_way
        // times as fast).
        let rate = if !definite {
            0.0
        } else if straight_estimate {
            if s.yaw_rate.abs() > p.omega_mismatch {
                1.0
            } else {
                0.0
            }
        } else {
            let left = if s.phase[0] == Phase::Closed {
                1.0
            } else {
                -1.0
            };
            if left * s.yaw_rate < -p.omega_mismatch {
                p.t_mismatch / p.t_wrong_way
            } else if left * s.yaw_rate < p.omega_mismatch {
                1.0
            } else {
                0.0
            }
        };
        if rate > 0.0 {
            s.mismatch_time += rate * p.t_s;
        } else {
            s.mismatch_time = 0.0;
        }
        if s.mismatch_time >= p.t_mismatch {
            s.phase = [Phase::Knocked; 2];
            s.mismatch_time = 0.0;
        }

        // Waypoint bookkeeping: reached, about to be passed (the turn to the next one must
        // start a turn-onset latency early), or no progress for too long (unreachable).
        if s.waypoint < p.n_wp {
            let wp = p.waypoint(s.waypoint);
            let d = distance(pos, wp);
            let bearing = wrap_angle((wp[1] - pos[1]).atan2(wp[0] - pos[0]) - u.phi);
            // The turn towards the next waypoint starts after the onset latency of a turn
            // that way (heat the inner wheel closed, or let the outer one cool open), so the
            // controller switches that much early and commands the turn at once.
            let mut corner = None;
            let lead = if s.waypoint + 1 < p.n_wp {
                let next = p.waypoint(s.waypoint + 1);
                let a = [wp[0] - s.segment_start[0], wp[1] - s.segment_start[1]];
                let b = [next[0] - wp[0], next[1] - wp[1]];
                let angle = (a[0] * b[1] - a[1] * b[0]).atan2(a[0] * b[0] + a[1] * b[1]);
                if angle.abs() > p.e_on {
                    corner = Some(if angle > 0.0 { Mode::Left } else { Mode::Right });
                }
                onset_latency(&p, angle > 0.0, s.phase, temp) + p.t_lead
            } else {
                0.0
            };
            let passing =
                d < s.speed * lead && bearing.cos() > 0.0 && d * bearing.sin().abs() < p.r_pass;
            // A waypoint left behind within r_pass counts as passed: looping back for a near
            // miss costs a full turning circle (8 s) and usually misses again.
            let passed = d < p.r_pass && bearing.cos() < 0.0;
            let mut advance = None;
            if d < p.r_accept || passing || passed {
                advance = Some(wp);
                if passing && !matches!(s.mode, Mode::Fault) {
                    if let Some(turn) = corner {
                        s.mode = turn;
                    }
                }
            } else if d < s.best_distance - p.progress_min {
                s.best_distance = d;
                s.since_progress = 0.0;
            } else {
                s.since_progress += p.t_s;
                if s.since_progress > p.t_no_progress {
                    s.unreachable = true;
                    s.n_unreachable += 1;
                    advance = Some(pos);
                }
            }
            if let Some(start) = advance {
                s.waypoint += 1;
                s.segment_start = start;
                s.since_progress = 0.0;
                if s.waypoint >= p.n_wp {
                    // A fault stays visible after the last waypoint.
                    if s.mode != Mode::Fault {
                        s.mode = Mode::Done;
                    }
                } else {
                    s.best_distance = distance(pos, p.waypoint(s.waypoint));
                }
            }
        }

        // Guidance: heading error to the look-ahead point, anticipated by the yaw rate.
        let finished = s.waypoint >= p.n_wp;
        let (e, e_pred) = if finished {
            (0.0, 0.0)
        } else {
            let c = carrot(s.segment_start, p.waypoint(s.waypoint), pos, p.lookahead);
            let psi_d = (c[1] - pos[1]).atan2(c[0] - pos[0]);
            let e = wrap_angle(psi_d - u.phi);
            // The robot keeps rotating for about t_yaw after the wheels are equal again, and
            // while one wheel is closed and the other open, for the time to close the open
            // one (t_brake) before that.
            let pending = if s.phase[0] != s.phase[1] {
                p.t_brake
            } else {
                0.0
            };
            (e, e - s.yaw_rate * (p.t_yaw + pending))
        };

        // Turn relay with hysteresis on the anticipated error. A new turn waits until the
        // yaw of the last one has settled (|omega| < omega_settle) unless it goes the same
        // way: a counter-turn started while the robot still rotates would only add an
        // overshoot the other way.
        let w = s.yaw_rate;
        let both_closed = s.phase == [Phase::Closed; 2];
        // Releasing takes about (t_close - t_open) / cooling rate ~ 6 s with little trim:
        // only worth it when the waypoint is further away than t_release_min.
        let far = !finished && distance(pos, p.waypoint(s.waypoint)) > s.speed * p.t_release_min;
        let settled = far && w.abs() < p.omega_settle && e_pred.abs() < 0.5 * p.e_on;
        s.mode = match s.mode {
            Mode::Straight | Mode::Release if e_pred > p.e_on && w > -p.omega_settle => Mode::Left,
            Mode::Straight | Mode::Release if e_pred < -p.e_on && w < p.omega_settle => Mode::Right,
            Mode::Straight if both_closed && settled => Mode::Release,
            Mode::Release if s.phase == [Phase::Open; 2] => Mode::Straight,
            Mode::Left if e_pred < p.e_off => Mode::Straight,
            Mode::Right if e_pred > -p.e_off => Mode::Straight,
            m => m,
        };

        // Desired phases. Straight keeps equal definite phases; otherwise (a turn just ended,
        // or a phase is uncertain) it closes both: heating is fast, cooling is not
        // (docs/STEERING.md §2).
        use Phase::{Closed, Knocked, Open, Uncertain};
        let desired = match s.mode {
            Mode::Left => [Closed, Open],
            Mode::Right => [Open, Closed],
            Mode::Straight if straight_estimate => s.phase,
            Mode::Straight => [Closed, Closed],
            Mode::Release | Mode::Fault | Mode::Done => [Open, Open],
        };
        let trim = if matches!(s.mode, Mode::Straight | Mode::Release) && straight_estimate {
            (p.k_trim * e_pred).clamp(-p.trim_max, p.trim_max)
        } else {
            0.0
        };
        let trims = [trim, -trim];

        let mut heat = [Heat::off(), Heat::off()];
        if !matches!(s.mode, Mode::Fault | Mode::Done) {
            for i in 0..2 {
                // A knocked wheel is closed first whatever is wanted: from there it reopens
                // by cooling, as a closed wheel does.
                let closing =
                    s.phase[i] == Knocked || (desired[i] == Closed && s.phase[i] != Closed);
                let set = match (desired[i], s.phase[i]) {
                    (Closed, Closed) => Some(p.t_hold + trims[i].max(0.0)),
                    (Closed, _) | (_, Knocked) => Some(p.t_heat),
                    // Releasing: the cooler wheel tracks the hotter one down so that both
                    // reopen at the same instant (no yaw kick).
                    // The wanted difference T_A - T_B carries the trim while the wheels are
                    // far from reopening and fades to zero as they approach it.
                    (Open, Closed | Uncertain) if s.mode == Mode::Release => {
                        let room = 0.5 * (temp[0].min(temp[1]) - p.t_open - p.t_confirm);
                        let diff = (2.0 * trim).clamp(-room.max(0.0), room.max(0.0));
                        let want = [diff, -diff]; // T_i - T_other wanted
                        let other = temp[1 - i];
                        (temp[i] - other < want[i] - p.t_sync).then_some(other + want[i] - p.t_sync)
                    }
                    // Otherwise let it cool until it has surely reopened.
                    (Open, Closed | Uncertain) => None,
                    (Open, Open) => Some(p.t_ready + trims[i]),
                    (Uncertain | Knocked, _) => None,
                };
                heat[i] = match set {
                    Some(set) => temperature_loop(&p, &mut s.integral[i], set, temp[i]),
                    None => Heat::off(),
                };
                // A wheel held at the current limit that stops heating up, or does not
                // close in time, means the limit is too low to turn (steady state below
                // the closing temperature).
                if closing {
                    s.closing_time[i] += p.t_s;
                    let at_limit = heat[i].current >= p.i_max * (1.0 - 1e-12);
                    if at_limit && s.t_rate[i] < p.rate_min {
                        s.stall_time[i] += p.t_s;
                    } else {
                        s.stall_time[i] = 0.0;
                    }
                    if s.stall_time[i] >= p.t_stall || s.closing_time[i] >= p.t_close_timeout {
                        s.current_too_low = true;
                    }
                } else {
                    s.closing_time[i] = 0.0;
                    s.stall_time[i] = 0.0;
                }
            }
            if s.current_too_low {
                s.mode = Mode::Fault;
                heat = [Heat::off(), Heat::off()];
            }
        }

        Ok(SteeringOutputs {
            i_a: heat[0].current,
            i_b: heat[1].current,
            waypoint: s.waypoint,
            mode: s.mode,
            unreachable: s.unreachable,
            n_unreachable: s.n_unreachable,
            current_too_low: s.current_too_low,
            saturated: heat[0].saturated || heat[1].saturated,
            guard: heat[0].guard || heat[1].guard,
            heading_error: e,
            predicted_error: e_pred,
            yaw_rate: s.yaw_rate,
            phase_a: s.phase[0],
            phase_b: s.phase[1],
        })
    }
}

impl Heat {
    fn off() -> Heat {
        Heat {
            current: 0.0,
            saturated: false,
            guard: false,
        }
    }
}

/// PI loop on the Joule power: q = I^2 = k_p (T_set - T) + integral, 0 <= q <= I_max^2
/// (the plant is linear in I^2), with conditional integration as anti-windup; the current
/// is cut at T >= T_max - T_guard whatever the loop asks.
fn temperature_loop(p: &SteeringParams, integral: &mut Real, set: Real, t: Real) -> Heat {
    let q_max = p.i_max * p.i_max;
    let err = set - t;
    let q = p.k_p * err + *integral;
    let saturated = q > q_max;
    if (q < q_max || err < 0.0) && (q > 0.0 || err > 0.0) {
        *integral = (*integral + p.k_i * err * p.t_s).clamp(0.0, q_max);
    }
    let guard = t >= p.t_max - p.t_guard;
    let current = if guard {
        0.0
    } else {
        q.clamp(0.0, q_max).sqrt()
    };
    Heat {
        current,
        saturated,
        guard,
    }
}

/// Time from now until a turn (left if `left`) would start rotating the robot: the inner
/// wheel must close (heated at the limit, `heat_rate`) and the outer one reopen (passive
/// cooling, T - T_amb decaying with `tau_cool`), then the yaw builds up in about t_yaw.
fn onset_latency(p: &SteeringParams, left: bool, phase: [Phase; 2], temp: [Real; 2]) -> Real {
    let (inner, outer) = if left { (0, 1) } else { (1, 0) };
    let t_in = if phase[inner] != Phase::Closed {
        (p.t_close + p.t_confirm - temp[inner]).max(0.0) / p.heat_rate
    } else {
        0.0
    };
    let t_out = if phase[outer] != Phase::Open && temp[outer] > p.t_open - p.t_confirm {
        p.tau_cool * ((temp[outer] - p.t_amb) / (p.t_open - p.t_confirm - p.t_amb)).ln()
    } else {
        0.0
    };
    t_in.max(t_out) + p.t_yaw
}

fn distance(a: [Real; 2], b: [Real; 2]) -> Real {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples for `seconds` of a robot at 2 m/s whose yaw changes at `omega` [rad/s], with
    /// wheel temperatures `temp`, after 1 s with both wheels cold (open for sure).
    /// Returns the phase estimates of the last sample.
    fn phases_after(temp: [Real; 2], omega: Real, seconds: Real) -> [Phase; 2] {
        let p = SteeringParams::default();
        let mut c = Steering::new(p).unwrap();
        let (mut x, mut y, mut phi) = (0.0, 0.0, 0.0);
        let mut out = None;
        let n_cold = (1.0 / p.t_s) as usize;
        let n = n_cold + (seconds / p.t_s) as usize;
        for k in 0..n {
            let (t, w) = if k < n_cold {
                ([288.0; 2], 0.0)
            } else {
                (temp, omega)
            };
            let u = SteeringInputs {
                x_g: x,
                y_g: y,
                phi,
                t_a: t[0],
                t_b: t[1],
            };
            out = Some(c.sample(&u).unwrap());
            x += 2.0 * phi.cos() * p.t_s;
            y += 2.0 * phi.sin() * p.t_s;
            phi += w * p.t_s;
        }
        let o = out.unwrap();
        [o.phase_a, o.phase_b]
    }

    #[test]
    fn the_yaw_rate_confirms_or_contradicts_the_phase_estimate() {
        use Phase::{Closed, Knocked, Open};
        // A heated closed (350 K), B warm but open by its history (325 K, inside the
        // hysteresis band): a left turn.
        let turn = [350.0, 325.0];
        assert_eq!(phases_after(turn, 0.8, 4.0), [Closed, Open]);
        // The same estimate without the turn, or with a right turn: a wheel was snapped by
        // something other than its temperature. Both are taken as knocked to an unknown
        // branch; A is closed again at once by its temperature, B stays knocked (cooling
        // does not resolve it: the branch below the closed one persists down to ambient).
        assert_eq!(phases_after(turn, 0.0, 4.0), [Closed, Knocked]);
        assert_eq!(phases_after(turn, -0.8, 4.0), [Closed, Knocked]);
        assert_eq!(phases_after([350.0, 290.0], -0.8, 4.0), [Closed, Knocked]);
        // Not before t_mismatch (1.5 s) of a turn too slow; a turn the wrong way needs only
        // t_wrong_way (0.5 s).
        assert_eq!(phases_after(turn, 0.0, 1.0), [Closed, Open]);
        assert_eq!(phases_after(turn, -0.8, 0.3), [Closed, Open]);
        assert_eq!(phases_after(turn, -0.8, 1.0), [Closed, Knocked]);
        assert_eq!(phases_after(turn, 0.2, 1.0), [Closed, Open]);
        // A wrong-way turn slower than omega_mismatch counts only at the slow rate.
        assert_eq!(phases_after(turn, -0.2, 1.0), [Closed, Open]);
        assert_eq!(phases_after(turn, -0.2, 4.0), [Closed, Knocked]);
        // Mirrored: B closed and A open turns right.
        assert_eq!(phases_after([325.0, 350.0], -0.8, 4.0), [Open, Closed]);
        assert_eq!(phases_after([325.0, 350.0], 0.8, 4.0), [Knocked, Closed]);
        assert_eq!(phases_after([325.0, 350.0], 0.8, 1.0), [Knocked, Closed]);
        // Both open inside the band: straight agrees, a sustained turn contradicts it (at
        // the slow rate: a straight estimate has no wrong way).
        assert_eq!(phases_after([325.0; 2], 0.0, 4.0), [Open; 2]);
        assert_eq!(phases_after([325.0; 2], 0.8, 1.0), [Open; 2]);
        assert_eq!(phases_after([325.0; 2], 0.8, 4.0), [Knocked; 2]);
    }

    /// A knocked wheel is heated closed whatever the mode wants, and only its temperature
    /// past t_close + t_confirm ends the estimate (cooling does not).
    #[test]
    fn a_knocked_wheel_is_heated_closed() {
        let p = SteeringParams::default();
        let mut c = Steering::new(p).unwrap();
        let u = |t_a: Real, t_b: Real| SteeringInputs {
            x_g: 0.0,
            y_g: 0.0,
            phi: 0.0,
            t_a,
            t_b,
        };
        c.sample(&u(288.0, 288.0)).unwrap();
        let mut st = *c.state();
        st.phase = [Phase::Knocked, Phase::Open];
        c.set_state(st);
        let o = c.sample(&u(290.0, 290.0)).unwrap();
        assert_eq!((o.phase_a, o.phase_b), (Phase::Knocked, Phase::Open));
        assert!(o.i_a > 0.0, "a knocked wheel is heated: {o:?}");
        let o = c.sample(&u(p.t_close + p.t_confirm - 0.1, 290.0)).unwrap();
        assert_eq!(o.phase_a, Phase::Knocked);
        let o = c.sample(&u(p.t_close + p.t_confirm, 290.0)).unwrap();
        assert_eq!(o.phase_a, Phase::Closed);
    }
}
