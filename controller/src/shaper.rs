//! Input shapers for an undamped or lightly damped pendulum: a sequence of impulses (A_i, t_i)
//! whose convolution with any command leaves no residual vibration at the design frequency
//! (ZV) and, in addition, none to first order in a frequency error (ZVD). Singhose & Seering,
//! "Command Generation for Dynamic Systems"; Smith's posicast.
//!
//! While the hoist changes the cable length r(t), the pendulum's frequency sqrt(g / r(t))
//! changes with it. [`PhaseClock`] then places the impulses in the pendulum's phase instead
//! of in time: impulse i acts where the phase `Phi(t) = int omega_d(t) dt` has advanced by
//! i pi since the command it shapes, `u_i(t) = Phi^-1(Phi(t) - i pi)` (a constant delay
//! `i pi / omega_d` when r is constant). The shaped command is `sum_i A_i s_p(u_i(t))`, so it
//! still ends exactly at the profile's distance; its speed and acceleration are the exact
//! derivatives ([`Tap`]).

use std::f64::consts::PI;
use std::sync::Arc;

/// Which shaper.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShaperKind {
    /// The command as it is.
    None,
    /// Zero vibration: two impulses half a damped period apart.
    Zv,
    /// Zero vibration and derivative: three impulses over one damped period.
    Zvd,
}

impl ShaperKind {
    /// From the FMU's integer code (0 none, 1 ZV, 2 ZVD).
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(Self::None),
            1 => Some(Self::Zv),
            2 => Some(Self::Zvd),
            _ => None,
        }
    }
}

/// A shaper: at most three impulses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shaper {
    pub amplitudes: [f64; 3],
    pub times: [f64; 3],
    /// The impulses' phases in the damped pendulum's phase, `omega_d t_i`: 0, pi, 2 pi.
    pub phases: [f64; 3],
    pub count: usize,
}

/// One impulse of a shaper seen at time t: the profile is read at `time` = u_i(t) (t minus
/// the impulse's delay), and the shaped reference is `sum A s_p(u)`, `sum A v_p(u) u'`,
/// `sum A (a_p(u) u'^2 + v_p(u) u'')` with `rate` = u' and `curvature` = u''.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tap {
    pub amplitude: f64,
    pub time: f64,
    pub rate: f64,
    pub curvature: f64,
}

impl Tap {
    /// An impulse of `amplitude` with a constant `delay`, seen at `t`.
    pub fn delayed(amplitude: f64, delay: f64, t: f64) -> Self {
        Self {
            amplitude,
            time: t - delay,
            rate: 1.0,
            curvature: 0.0,
        }
    }
}

/// At most three taps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Taps {
    taps: [Tap; 3],
    count: usize,
}

impl Taps {
    /// No shaping: the command itself at `t`.
    pub fn identity(t: f64) -> Self {
        Self {
            taps: [Tap::delayed(1.0, 0.0, t); 3],
            count: 1,
        }
    }

    pub fn as_slice(&self) -> &[Tap] {
        &self.taps[..self.count]
    }
}

impl Shaper {
    /// The shaper of `kind` for natural frequency `omega` [rad/s] and damping ratio `zeta`
    /// (0 <= zeta < 1).
    pub fn new(kind: ShaperKind, omega: f64, zeta: f64) -> Self {
        let omega_d = omega * (1.0 - zeta * zeta).sqrt();
        let half = PI / omega_d;
        let k = (-zeta * PI / (1.0 - zeta * zeta).sqrt()).exp();
        match kind {
            ShaperKind::None => Self {
                amplitudes: [1.0, 0.0, 0.0],
                times: [0.0; 3],
                phases: [0.0; 3],
                count: 1,
            },
            ShaperKind::Zv => Self {
                amplitudes: [1.0 / (1.0 + k), k / (1.0 + k), 0.0],
                times: [0.0, half, 0.0],
                phases: [0.0, PI, 0.0],
                count: 2,
            },
            ShaperKind::Zvd => {
                let d = (1.0 + k) * (1.0 + k);
                Self {
                    amplitudes: [1.0 / d, 2.0 * k / d, k * k / d],
                    times: [0.0, half, 2.0 * half],
                    phases: [0.0, PI, 2.0 * PI],
                    count: 3,
                }
            }
        }
    }

    /// The impulses with their constant delays, seen at `t`.
    pub fn taps(&self, t: f64) -> Taps {
        let mut taps = Taps::identity(t);
        for (slot, (a, delay)) in taps.taps.iter_mut().zip(self.impulses()) {
            *slot = Tap::delayed(a, delay, t);
        }
        taps.count = self.count;
        taps
    }

    /// The impulses (amplitude, time).
    pub fn impulses(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.amplitudes
            .iter()
            .zip(&self.times)
            .take(self.count)
            .map(|(&a, &t)| (a, t))
    }

    /// The delay the shaper adds to a command: its last impulse's time.
    pub fn duration(&self) -> f64 {
        self.times[self.count - 1]
    }

    /// The residual vibration of an oscillator of frequency `omega` and damping `zeta` after
    /// the impulses, relative to one unit impulse (the "percentage vibration" V).
    pub fn residual_vibration(&self, omega: f64, zeta: f64) -> f64 {
        let omega_d = omega * (1.0 - zeta * zeta).sqrt();
        let t_end = self.duration();
        let (mut c, mut s) = (0.0, 0.0);
        for (a, t) in self.impulses() {
            let w = a * (zeta * omega * (t - t_end)).exp();
            c += w * (omega_d * t).cos();
            s += w * (omega_d * t).sin();
        }
        c.hypot(s)
    }
}

/// The damped pendulum's phase along a known cable-length history
/// `r(t) = r0 + s_h(t)` (`s_h` the hoist's move profile), for impulses placed in phase.
#[derive(Clone, Debug, PartialEq)]
pub struct PhaseClock {
    g: f64,
    /// sqrt(1 - zeta^2): omega_d = omega sqrt(1 - zeta^2).
    damped: f64,
    r0: f64,
    hoist: crate::axis::Profile,
    /// The hoist's move [t0, t1]; the length is constant outside.
    t0: f64,
    t1: f64,
    /// Grid step of `table` over [t0, t1].
    dt: f64,
    /// Phi(t0 + k dt) - Phi(t0), Simpson's rule per grid cell; shared between clones (the
    /// FMI shell clones the model at every set).
    table: Arc<[f64]>,
}

impl PhaseClock {
    /// The clock for a cable of `r0` at the start, moved by the `hoist` profile; `None` when
    /// the hoist does not move (the delays are constant then: [`Shaper::taps`]). `r0` and
    /// `r0 + hoist.distance` must be positive.
    pub fn new(g: f64, zeta: f64, r0: f64, hoist: crate::axis::Profile) -> Option<Self> {
        let duration = hoist.duration();
        if duration == 0.0 {
            return None;
        }
        let n = ((duration / 1e-3).ceil() as usize).clamp(16, 200_000);
        let mut clock = Self {
            g,
            damped: (1.0 - zeta * zeta).sqrt(),
            r0,
            hoist,
            t0: hoist.t_start,
            t1: hoist.t_start + duration,
            dt: duration / n as f64,
            table: Arc::from(Vec::new()),
        };
        let mut table = Vec::with_capacity(n + 1);
        let mut phi = 0.0;
        table.push(phi);
        for k in 0..n {
            let a = clock.t0 + k as f64 * clock.dt;
            let w = |t: f64| clock.omega(t).0;
            phi += clock.dt / 6.0 * (w(a) + 4.0 * w(a + 0.5 * clock.dt) + w(a + clock.dt));
            table.push(phi);
        }
        clock.table = Arc::from(table);
        Some(clock)
    }

    /// The reference cable length at `t`.
    pub fn length(&self, t: f64) -> f64 {
        self.r0 + self.hoist.at(t).0
    }

    /// omega_d at `t` and its time derivative (`-omega_d r' / (2 r)`).
    pub fn omega(&self, t: f64) -> (f64, f64) {
        let (ds, v, _) = self.hoist.at(t);
        let r = self.r0 + ds;
        let w = (self.g / r).sqrt() * self.damped;
        (w, -w * v / (2.0 * r))
    }

    /// Phi(t) - Phi(t0).
    pub fn phase(&self, t: f64) -> f64 {
        let n = self.table.len() - 1;
        if t <= self.t0 {
            return self.omega(self.t0).0 * (t - self.t0);
        }
        if t >= self.t1 {
            return self.table[n] + self.omega(self.t1).0 * (t - self.t1);
        }
        let x = (t - self.t0) / self.dt;
        let k = (x.floor() as usize).min(n - 1);
        let f = x - k as f64;
        self.table[k] + f * (self.table[k + 1] - self.table[k])
    }

    /// The time at which the phase is `phi` (the inverse of [`phase`](Self::phase)).
    pub fn time_at(&self, phi: f64) -> f64 {
        let n = self.table.len() - 1;
        if phi <= 0.0 {
            return self.t0 + phi / self.omega(self.t0).0;
        }
        if phi >= self.table[n] {
            return self.t1 + (phi - self.table[n]) / self.omega(self.t1).0;
        }
        // The first grid point past phi (the table increases strictly: omega > 0).
        let j = self.table.partition_point(|&p| p <= phi).clamp(1, n);
        let (lo, hi) = (self.table[j - 1], self.table[j]);
        self.t0 + (j as f64 - 1.0 + (phi - lo) / (hi - lo)) * self.dt
    }

    /// The shaper's impulses placed in phase, seen at `t`: `u_i = Phi^-1(Phi(t) - phi_i)`,
    /// `u_i' = omega(t) / omega(u_i)`,
    /// `u_i'' = omega'(t) / omega(u_i) - omega'(u_i) u_i'^2 / omega(u_i)`.
    pub fn taps(&self, shaper: &Shaper, t: f64) -> Taps {
        let mut taps = shaper.taps(t);
        let (w, dw) = self.omega(t);
        let phi = self.phase(t);
        for (tap, &phase) in taps.taps[..shaper.count].iter_mut().zip(&shaper.phases) {
            if phase == 0.0 {
                continue;
            }
            let u = self.time_at(phi - phase);
            let (wu, dwu) = self.omega(u);
            let rate = w / wu;
            *tap = Tap {
                amplitude: tap.amplitude,
                time: u,
                rate,
                curvature: dw / wu - dwu * rate * rate / wu,
            };
        }
        taps
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn impulses_sum_to_one_so_the_shaped_move_has_the_same_length() {
        for kind in [ShaperKind::None, ShaperKind::Zv, ShaperKind::Zvd] {
            for zeta in [0.0, 0.02, 0.1] {
                let s = Shaper::new(kind, 1.4, zeta);
                let sum: f64 = s.impulses().map(|(a, _)| a).sum();
                assert!((sum - 1.0).abs() < 1e-15, "{kind:?} {zeta}: {sum}");
            }
        }
    }

    #[test]
    fn zv_and_zvd_leave_no_residual_at_the_design_frequency() {
        for zeta in [0.0, 0.05] {
            for kind in [ShaperKind::Zv, ShaperKind::Zvd] {
                let v = Shaper::new(kind, 1.4, zeta).residual_vibration(1.4, zeta);
                assert!(v < 1e-12, "{kind:?}: {v}");
            }
            let v = Shaper::new(ShaperKind::None, 1.4, zeta).residual_vibration(1.4, zeta);
            assert!((v - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn zvd_is_more_robust_than_zv_to_a_ten_percent_frequency_error() {
        let zv = Shaper::new(ShaperKind::Zv, 1.4, 0.0).residual_vibration(1.54, 0.0);
        let zvd = Shaper::new(ShaperKind::Zvd, 1.4, 0.0).residual_vibration(1.54, 0.0);
        // ZV: |cos(pi/2 * 1.1)| = 0.156; ZVD: its square.
        assert!((zv - 0.1564).abs() < 1e-3, "{zv}");
        assert!((zvd - zv * zv).abs() < 1e-9, "{zvd}");
    }
}

#[cfg(test)]
mod phase_tests {
    use super::*;
    use crate::axis::{AxisParameters, Profile};

    const G: f64 = 9.81;

    fn lowering() -> Profile {
        // 5 m -> 7 m from t = 1 s at 0.2 m/s, 0.2 m/s^2 (11 s).
        Profile {
            distance: 2.0,
            vmax: 0.2,
            amax: 0.2,
            t_start: 1.0,
            t_return: 0.0,
        }
    }

    fn trolley() -> AxisParameters {
        AxisParameters {
            profile: Profile {
                distance: 12.0,
                vmax: 1.0,
                amax: 0.5,
                t_start: 1.0,
                t_return: 0.0,
            },
            mass: 200.0,
            kp: 4.0,
            ki: 4.0,
            kpos: 0.0,
            tau: 0.05,
            force_max: 1e6,
            load_tau: 0.0,
        }
    }

    #[test]
    fn no_hoist_move_no_clock_and_the_phase_inverts() {
        let still = Profile {
            distance: 0.0,
            ..lowering()
        };
        assert!(PhaseClock::new(G, 0.0, 5.0, still).is_none());
        let clock = PhaseClock::new(G, 0.0, 5.0, lowering()).unwrap();
        for t in [-3.0, 0.0, 1.0, 1.5, 6.0, 11.9999, 12.0, 20.0] {
            let back = clock.time_at(clock.phase(t));
            assert!((back - t).abs() < 1e-9, "{t}: {back}");
        }
        // Phase rate is omega_d: 1.4007 rad/s at 5 m, 1.1838 at 7 m.
        let w = |t: f64| (clock.phase(t + 1e-4) - clock.phase(t - 1e-4)) / 2e-4;
        assert!((w(0.5) - (G / 5.0).sqrt()).abs() < 1e-9);
        assert!((w(6.0) - (G / clock.length(6.0)).sqrt()).abs() < 1e-6);
        assert!((w(15.0) - (G / 7.0).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn the_clock_follows_a_hoist_move_and_its_return() {
        // 5 m -> 7 m over [1, 12] s, back to 5 m over [20, 31] s.
        let cycle = Profile {
            t_return: 20.0,
            ..lowering()
        };
        let clock = PhaseClock::new(G, 0.0, 5.0, cycle).unwrap();
        let w = |t: f64| (clock.phase(t + 1e-4) - clock.phase(t - 1e-4)) / 2e-4;
        assert!((clock.length(16.0) - 7.0).abs() < 1e-12);
        assert!((w(16.0) - (G / 7.0).sqrt()).abs() < 1e-9);
        assert!((w(40.0) - (G / 5.0).sqrt()).abs() < 1e-9);
        // Both moves take the same phase (the return is the move mirrored in time).
        let out = clock.phase(12.0) - clock.phase(1.0);
        let back = clock.phase(31.0) - clock.phase(20.0);
        assert!((out - back).abs() < 1e-9, "{out} {back}");
        let back_in_time = clock.time_at(clock.phase(25.0));
        assert!((back_in_time - 25.0).abs() < 1e-9);
    }

    #[test]
    fn taps_in_phase_are_a_half_period_back_and_their_derivatives_are_exact() {
        let clock = PhaseClock::new(G, 0.0, 5.0, lowering()).unwrap();
        let zvd = Shaper::new(ShaperKind::Zvd, (G / 5.0).sqrt(), 0.0);
        // (Away from the profile's corners, where u'' jumps.)
        for t in [2.5, 5.0, 8.0, 12.5, 14.0] {
            let taps = clock.taps(&zvd, t);
            let taps = taps.as_slice();
            assert_eq!(taps[0].time, t);
            for (i, tap) in taps.iter().enumerate() {
                // i pi of phase between u_i and t.
                let dphi = clock.phase(t) - clock.phase(tap.time);
                assert!((dphi - i as f64 * PI).abs() < 1e-9, "{t} {i}: {dphi}");
                // rate and curvature against finite differences of u_i(t) (over 50 ms: the
                // tabulated phase is piecewise linear on its 1 ms grid).
                let u = |t: f64| clock.taps(&zvd, t).as_slice()[i].time;
                let e = 5e-2;
                let rate = (u(t + e) - u(t - e)) / (2.0 * e);
                let curvature = (u(t + e) - 2.0 * u(t) + u(t - e)) / (e * e);
                assert!(
                    (rate - tap.rate).abs() < 1e-5,
                    "{t} {i}: {rate} {}",
                    tap.rate
                );
                let c = tap.curvature;
                assert!((curvature - c).abs() < 2e-6, "{t} {i}: {curvature} {c}");
            }
        }
        // Before and after the hoist's move the delays are those of the constant lengths.
        let before = clock.taps(&zvd, 0.9);
        assert!((0.9 - before.as_slice()[1].time - PI * (5.0 / G).sqrt()).abs() < 1e-9);
        let after = clock.taps(&zvd, 40.0);
        assert!((40.0 - after.as_slice()[2].time - 2.0 * PI * (7.0 / G).sqrt()).abs() < 1e-9);
    }

    /// The linearised pendulum of varying length, `r th'' + 2 r' th' + g th = -a`, driven by
    /// the trolley following its shaped reference exactly; the largest |theta| after the
    /// move (RK4, 1 ms).
    fn residual(taps: impl Fn(f64) -> Taps) -> f64 {
        let axis = trolley();
        let hoist = lowering();
        let r = |t: f64| 5.0 + hoist.at(t).0;
        let rd = |t: f64| hoist.at(t).1;
        let a = |t: f64| axis.reference(taps(t).as_slice(), 0.0).2;
        let f = |t: f64, y: [f64; 2]| [y[1], (-a(t) - 2.0 * rd(t) * y[1] - G * y[0]) / r(t)];
        let (mut y, dt) = ([0.0, 0.0], 1e-3);
        let mut worst: f64 = 0.0;
        for k in 0..40_000 {
            let t = k as f64 * dt;
            let k1 = f(t, y);
            let k2 = f(
                t + dt / 2.0,
                [y[0] + dt / 2.0 * k1[0], y[1] + dt / 2.0 * k1[1]],
            );
            let k3 = f(
                t + dt / 2.0,
                [y[0] + dt / 2.0 * k2[0], y[1] + dt / 2.0 * k2[1]],
            );
            let k4 = f(t + dt, [y[0] + dt * k3[0], y[1] + dt * k3[1]]);
            for j in 0..2 {
                y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
            if t > 22.0 {
                worst = worst.max(y[0].abs());
            }
        }
        // The reference still ends on the distance.
        assert!((axis.reference(taps(40.0).as_slice(), 0.0).0 - 12.0).abs() < 1e-12);
        worst
    }

    #[test]
    fn placing_the_impulses_in_phase_cancels_the_swing_of_a_lowering_move() {
        let w0 = (G / 5.0).sqrt();
        let clock = PhaseClock::new(G, 0.0, 5.0, lowering()).unwrap();
        let unshaped = residual(Taps::identity);
        let mut fixed = [0.0; 2];
        let mut tracking = [0.0; 2];
        for (i, kind) in [ShaperKind::Zv, ShaperKind::Zvd].into_iter().enumerate() {
            let s = Shaper::new(kind, w0, 0.0);
            fixed[i] = residual(|t| s.taps(t));
            tracking[i] = residual(|t| clock.taps(&s, t));
        }
        eprintln!("unshaped {unshaped}, fixed ZV/ZVD {fixed:?}, tracking ZV/ZVD {tracking:?}");
        // Designed at 5 m, the shaper is 15 % off in frequency at 7 m (ZV leaves 15 % of the
        // unshaped swing, ZVD 2.4 %); in phase it leaves about 1 % (the swing's amplitude
        // changes with the length between the impulses, as r^-3/4, which the equal-phase
        // impulses do not correct).
        assert!(unshaped > 0.05);
        assert!(fixed[0] > 0.1 * unshaped, "{fixed:?}");
        assert!(tracking[0] < 0.05 * unshaped, "{tracking:?}");
        assert!(tracking[1] < 0.02 * unshaped, "{tracking:?}");
        assert!(tracking[0] < 0.1 * fixed[0] && tracking[1] < 0.5 * fixed[1]);
    }
}
