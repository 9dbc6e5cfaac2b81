//! One drive axis (trolley along the beam, gantry along the rails, or hoist along the cable):
//! a trapezoidal move profile, shaped by an input shaper (trolley and gantry), followed by a
//! PI speed controller with acceleration feed-forward and load compensation, through a
//! first-order drive lag with a force limit. For the hoist the position is the cable length
//! r (+ lowering), the driven mass the payload and the load `-W`, the payload's pull along
//! the cable (filtered: `load_tau`), so that the command is `r'' = (W - F_rope) / m_P`.
//!
//! Equations (t from the start of the experiment, one axis):
//!
//! - Profile: move `distance` from rest at `t_start` with `|a| <= amax`, `|v| <= vmax`
//!   (trapezoid, or triangle when the move is too short to reach vmax): `v_p(t)`, `a_p(t)`,
//!   `s_p(t)`.
//! - Shaped reference: `v_r(t) = sum_i A_i v_p(t - t_i)` (same for `a_r`, `s_r`).
//! - Position loop: `v_c = v_r + kpos (s_r - s_meas)`, so that the axis ends on target also
//!   after the force limit has held it back.
//! - Speed controller: `e = v_c - v_meas`,
//!   `F_dem = m (a_r + kp e + ki z) + F_load`, `dz/dt = e` (not while the limit pushes the
//!   same way: anti-windup), with `F_load` the cable's pull on the driven mass `m` against
//!   the direction of travel (`-F e_X` for the trolley, from the crane's cable tension and
//!   swing angles).
//! - Drive: `tau dF/dt = clamp(F_dem, -F_max, F_max) - F`, exact over each internal step.
//! - Command to the crane: `a_cmd = (F - F_load) / m`, the acceleration the drive force gives
//!   the driven mass against that load (Newton for the trolley: `m s'' = F + T_X`). The crane
//!   then reports the drive force `m a_cX - T_X = F` (plus `m` times the frame's own
//!   acceleration at the trolley, which this drive model neglects, and the change of the
//!   cable force over one communication step).

use crate::shaper::Tap;

/// A move profile: trapezoid (or triangle) in speed, and optionally the same move back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Profile {
    pub distance: f64,
    pub vmax: f64,
    pub amax: f64,
    pub t_start: f64,
    /// The start of the move back by `-distance` (`tReturn`); 0 for none. A work cycle (hoist
    /// up, traverse, lower, return) is two such axes.
    pub t_return: f64,
}

impl Profile {
    /// Acceleration time, cruise time and peak speed (all for |distance|).
    fn phases(&self) -> (f64, f64, f64) {
        let d = self.distance.abs();
        if d * self.amax >= self.vmax * self.vmax {
            let ta = self.vmax / self.amax;
            (ta, d / self.vmax - ta, self.vmax)
        } else {
            let ta = (d / self.amax).sqrt();
            (ta, 0.0, self.amax * ta)
        }
    }

    /// Whether the move is followed by its return.
    pub fn returns(&self) -> bool {
        self.t_return != 0.0 && self.distance != 0.0
    }

    /// The duration of one move, out or back (0 for no move).
    pub fn move_duration(&self) -> f64 {
        if self.distance == 0.0 {
            return 0.0;
        }
        let (ta, tc, _) = self.phases();
        2.0 * ta + tc
    }

    /// From the start of the move to the end of its return, if any (0 for no move).
    pub fn duration(&self) -> f64 {
        if self.returns() {
            self.t_return - self.t_start + self.move_duration()
        } else {
            self.move_duration()
        }
    }

    /// Position (from the start), speed and acceleration at time `t`.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        if self.distance == 0.0 {
            return (0.0, 0.0, 0.0);
        }
        let (s, v, a) = self.one_move(t - self.t_start);
        if !self.returns() {
            return (s, v, a);
        }
        let (sb, vb, ab) = self.one_move(t - self.t_return);
        (s - sb, v - vb, a - ab)
    }

    /// The move out at `tau` after its start.
    fn one_move(&self, tau: f64) -> (f64, f64, f64) {
        let sign = self.distance.signum();
        let (ta, tc, vp) = self.phases();
        let a = self.amax;
        let (s, v, acc) = if tau <= 0.0 {
            (0.0, 0.0, 0.0)
        } else if tau < ta {
            (0.5 * a * tau * tau, a * tau, a)
        } else if tau < ta + tc {
            (0.5 * a * ta * ta + vp * (tau - ta), vp, 0.0)
        } else if tau < 2.0 * ta + tc {
            let r = 2.0 * ta + tc - tau;
            (self.distance.abs() - 0.5 * a * r * r, a * r, -a)
        } else {
            (self.distance.abs(), 0.0, 0.0)
        };
        (sign * s, sign * v, sign * acc)
    }

    /// The return, if any, must start after the move has ended: `Err` names `t_return` (the
    /// variable's name) and the earliest start.
    pub fn check_return(&self, t_return: &str) -> Result<(), String> {
        let earliest = self.t_start + self.move_duration();
        if self.returns() && self.t_return < earliest {
            return Err(format!(
                "{t_return} = {} starts the move back before the move out ends at {earliest} s \
                 ({t_return} = 0 for none, or in [{earliest}, 1e6])",
                self.t_return
            ));
        }
        Ok(())
    }
}

/// The parameters of one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisParameters {
    pub profile: Profile,
    /// The mass the drive moves rigidly \[kg\] (the trolley's own mass for the trolley axis).
    pub mass: f64,
    /// Proportional gain of the speed controller [1/s] (acceleration per speed error).
    pub kp: f64,
    /// Integral gain [1/s^2].
    pub ki: f64,
    /// Position loop gain [1/s].
    pub kpos: f64,
    /// Drive (current loop and motor) time constant \[s\]; 0 for none.
    pub tau: f64,
    /// The drive's force limit \[N\].
    pub force_max: f64,
    /// Time constant of a first-order filter on the measured load \[s\]; 0 for none (the
    /// hoist's load carries the frame's vertical acceleration at the trolley, which answers
    /// the hoist's command within a communication step: unfiltered, that loop can diverge).
    pub load_tau: f64,
}

/// What the crane reports about this axis (inputs, held over a communication step).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measured {
    pub position: f64,
    pub speed: f64,
    /// The cable's pull on the driven mass against the direction of travel \[N\].
    pub load: f64,
}

/// The state of one axis controller.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AxisState {
    /// Integral of the speed error \[m\].
    pub integral: f64,
    /// The drive force \[N\].
    pub force: f64,
    /// The force demanded before the limit \[N\].
    pub demand: f64,
    /// The load force used over the last step \[N\] (after the filter, if any).
    pub load: f64,
    /// Where the axis started \[m\] (the reference position is relative to it).
    pub origin: f64,
    /// How long the axis has been at rest, its reference at rest and its speed below
    /// `brake.restSpeed` \[s\] (the brake command's timer).
    pub at_rest_for: f64,
}

impl AxisParameters {
    /// The reference (position, speed, acceleration) through the shaper's taps (seen at the
    /// time the reference is wanted for): `s_r = origin + sum A s_p(u)`,
    /// `v_r = sum A v_p(u) u'`, `a_r = sum A (a_p(u) u'^2 + v_p(u) u'')`.
    pub fn reference(&self, taps: &[Tap], origin: f64) -> (f64, f64, f64) {
        let (mut s, mut v, mut a) = (origin, 0.0, 0.0);
        for tap in taps {
            let (ds, dv, da) = self.profile.at(tap.time);
            s += tap.amplitude * ds;
            v += tap.amplitude * dv * tap.rate;
            a += tap.amplitude * (da * tap.rate * tap.rate + dv * tap.curvature);
        }
        (s, v, a)
    }

    /// Whether the force limit binds for this demand.
    pub fn limited(&self, demand: f64) -> bool {
        demand.abs() > self.force_max
    }

    /// Advances the controller by `dt` with the measurements held; `taps` are the shaper's
    /// taps seen at the end of the step.
    pub fn step(&self, state: &mut AxisState, taps: &[Tap], measured: &Measured, dt: f64) {
        let (s_r, v_r, a_r) = self.reference(taps, state.origin);
        let e = v_r + self.kpos * (s_r - measured.position) - measured.speed;
        self.drive(state, measured, (a_r, e), true, dt);
    }

    /// An emergency stop's step: the speed demand is zero (no move, no position loop), the
    /// load still compensated, so the drive brakes the axis to rest within its force limit.
    /// The speed error is not integrated: its integral is a position, and the stop holds none.
    pub fn step_to_rest(&self, state: &mut AxisState, measured: &Measured, dt: f64) {
        self.drive(state, measured, (0.0, -measured.speed), false, dt);
    }

    /// The PI speed loop with acceleration feed-forward `a_r` on the speed error `e` (its
    /// integral kept if `integrate`), load compensation, force limit with anti-windup and the
    /// drive's lag, over `dt`.
    fn drive(
        &self,
        state: &mut AxisState,
        measured: &Measured,
        (a_r, e): (f64, f64),
        integrate: bool,
        dt: f64,
    ) {
        let load = if self.load_tau > 0.0 {
            state.load + (measured.load - state.load) * -(-dt / self.load_tau).exp_m1()
        } else {
            measured.load
        };
        state.load = load;
        let demand = self.mass * (a_r + self.kp * e + self.ki * state.integral) + load;
        let limited = demand.clamp(-self.force_max, self.force_max);
        // Anti-windup: do not integrate an error that pushes further into the limit.
        if integrate && (limited == demand || e * (demand - limited) < 0.0) {
            state.integral += e * dt;
        }
        state.demand = demand;
        state.force = if self.tau > 0.0 {
            limited + (state.force - limited) * (-dt / self.tau).exp()
        } else {
            limited
        };
    }

    /// The acceleration command to the crane: the drive force against the load.
    pub fn acceleration_command(&self, state: &AxisState) -> f64 {
        (state.force - state.load) / self.mass
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile() -> Profile {
        Profile {
            distance: 12.0,
            vmax: 1.0,
            amax: 0.5,
            t_start: 1.0,
            t_return: 0.0,
        }
    }

    #[test]
    fn a_move_and_its_return_end_where_they_started() {
        // Out from t = 1 s (14 s), back from t = 20 s: the same trapezoid mirrored.
        let p = Profile {
            t_return: 20.0,
            ..profile()
        };
        assert!(p.check_return("trolley.tReturn").is_ok());
        assert!((p.duration() - 33.0).abs() < 1e-12);
        assert_eq!(p.at(17.0), (12.0, 0.0, 0.0));
        for tau in [0.5, 3.0, 9.0, 13.9] {
            let (s, v, a) = profile().at(1.0 + tau);
            let (sb, vb, ab) = p.at(20.0 + tau);
            assert!((sb - (12.0 - s)).abs() < 1e-12 && (vb + v).abs() < 1e-12 && ab == -a);
        }
        assert_eq!(p.at(34.0 + 1e-9), (0.0, 0.0, 0.0));
        // A return before the move out has ended would overlap it: refused, naming it.
        let early = Profile {
            t_return: 14.0,
            ..profile()
        };
        let e = early.check_return("trolley.tReturn").unwrap_err();
        assert!(
            e.contains("trolley.tReturn = 14") && e.contains("[15, 1e6]"),
            "{e}"
        );
        // 0 is no return.
        let none = Profile {
            t_return: 0.0,
            ..profile()
        };
        assert!(none.check_return("trolley.tReturn").is_ok() && !none.returns());
        assert_eq!(none.at(100.0).0, 12.0);
    }

    #[test]
    fn the_trapezoid_covers_the_distance_within_its_limits() {
        let p = profile();
        assert!((p.duration() - 14.0).abs() < 1e-12);
        assert_eq!(p.at(15.0 + 1e-9), (12.0, 0.0, 0.0));
        // Position is the integral of the speed.
        let n = 150_000;
        let dt = 15.0 / n as f64;
        let mut s = 0.0;
        for k in 0..n {
            let (_, v, a) = p.at((k as f64 + 0.5) * dt);
            assert!(v.abs() <= 1.0 && a.abs() <= 0.5);
            s += v * dt;
        }
        assert!((s - 12.0).abs() < 1e-6, "{s}");
        let short = Profile {
            distance: -1.0,
            ..p
        };
        let (_, v, _) = short.at(1.0 + short.duration() / 2.0);
        assert!((v + (0.5_f64).sqrt()).abs() < 1e-12, "triangle peak {v}");
        assert_eq!(short.at(100.0).0, -1.0);
    }

    fn taps(impulses: &[(f64, f64)], t: f64) -> Vec<Tap> {
        impulses
            .iter()
            .map(|&(a, delay)| Tap::delayed(a, delay, t))
            .collect()
    }

    fn rigid_mass(
        p: &AxisParameters,
        impulses: &[(f64, f64)],
        t_end: f64,
    ) -> Vec<(f64, f64, f64, f64)> {
        // The axis driving a rigid mass with no load: the plant integrates the command.
        let mut state = AxisState::default();
        let mut m = Measured::default();
        let dt = 1e-3;
        let mut out = Vec::new();
        let n = (t_end / dt).round() as usize;
        for k in 0..n {
            let t = k as f64 * dt;
            p.step(&mut state, &taps(impulses, t + dt), &m, dt);
            let a = p.acceleration_command(&state);
            m.position += m.speed * dt + 0.5 * a * dt * dt;
            m.speed += a * dt;
            out.push((t + dt, m.position, m.speed, state.force));
        }
        out
    }

    fn axis(force_max: f64) -> AxisParameters {
        AxisParameters {
            profile: profile(),
            mass: 200.0,
            kp: 4.0,
            ki: 4.0,
            kpos: 0.0,
            tau: 0.05,
            force_max,
            load_tau: 0.0,
        }
    }

    #[test]
    fn pi_and_lag_follow_the_profile_and_stop_on_target() {
        let p = axis(1e6);
        let run = rigid_mass(&p, &[(1.0, 0.0)], 25.0);
        let (_, s, v, f) = *run.last().unwrap();
        assert!((s - 12.0).abs() < 1e-3, "final position {s}");
        assert!(v.abs() < 1e-4 && f.abs() < 1e-2, "{v} {f}");
        // Tracking: speed within a few percent of vmax of the reference all the way.
        for &(t, _, v, _) in &run {
            let (_, v_r, _) = p.reference(&taps(&[(1.0, 0.0)], t), 0.0);
            assert!((v - v_r).abs() < 0.03, "t = {t}: {v} vs {v_r}");
        }
    }

    #[test]
    fn the_drive_force_lags_its_demand_by_the_time_constant() {
        // A step of the reference acceleration at t_start: the force demand jumps to m amax
        // and the force follows 1 - exp(-t / tau) (the speed loop adds only a little in tau).
        let p = AxisParameters {
            kp: 0.0,
            ki: 0.0,
            kpos: 0.0,
            ..axis(1e6)
        };
        let run = rigid_mass(&p, &[(1.0, 0.0)], 1.0 + p.tau);
        let (_, _, _, f) = *run.last().unwrap();
        let want = 200.0 * 0.5 * (1.0 - (-1.0_f64).exp());
        assert!((f - want).abs() < 0.2, "{f} vs {want}");
    }

    #[test]
    fn a_binding_force_limit_caps_the_force_and_the_acceleration() {
        let p = axis(50.0); // m amax = 100 N would be needed
        let run = rigid_mass(&p, &[(1.0, 0.0)], 8.0);
        let max_force = run.iter().map(|r| r.3.abs()).fold(0.0, f64::max);
        // The limit is reached, and held to: the force peaks at it, not below.
        assert!((max_force - 50.0).abs() < 1e-9, "{max_force}");
        // After the lag has settled the mass accelerates at F_max / m = 0.25 m/s^2.
        let at = |t: f64| run[(t / 1e-3).round() as usize - 1];
        let a = (at(3.0).2 - at(2.0).2) / 1.0;
        assert!((a - 0.25).abs() < 1e-3, "{a}");
        assert!(p.limited(p.mass * 0.5 + 1.0));
        // It still arrives, later: the integral keeps the speed error it could integrate
        // (anti-windup holds it only while the limit pushes the same way). With the position
        // loop it arrives too, and overshoots catching up (decelerating at F_max / m as
        // well): a profile should be feasible, amax <= F_max / m.
        let arrived = rigid_mass(&p, &[(1.0, 0.0)], 60.0).last().unwrap().1;
        assert!((arrived - 12.0).abs() < 1e-2, "{arrived}");
        let p = AxisParameters { kpos: 0.5, ..p };
        let run = rigid_mass(&p, &[(1.0, 0.0)], 60.0);
        let s_max = run.iter().map(|r| r.1).fold(0.0, f64::max);
        assert!(
            (run.last().unwrap().1 - 12.0).abs() < 1e-2,
            "{:?}",
            run.last()
        );
        assert!(s_max < 13.5, "{s_max}");
    }
}
