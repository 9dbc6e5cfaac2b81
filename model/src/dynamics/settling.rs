//! The settling window after a planned jump of the forcing (docs/model.md, "Settling after a
//! planned jump"). A profile's corner, stop or pulse starts every mode of the frame vibrating
//! about its new static position, also the ones the regular internal step does not follow:
//! generalized-α renders a mode at ω h above about 2 as a period-2 oscillation, and one at ω h
//! of 0.5 to 2 with a period error of 2 to 33 %, which within a few periods is as large as the
//! mode's amplitude. So after a jump the internal steps are divided until those modes have
//! settled under their own damping: a mode of Rayleigh damping decays at ζ ω = (α_M + β_K ω²)
//! / 2, so at a time τ after the jump the modes that still carry more than `SETTLED` (15 %) of
//! their transient are those below ω_s(τ), where ζ ω τ = ln(1 / SETTLED), and each step is
//! cut into enough parts, 5 or [`REFINEMENT`], that ω_s h_part ≤ `RESOLVED_OMEGA_H` (0.5).
//! The parts fall to one, the regular step, once ω_s h does, or after `LONGEST_WINDOW` (0.15 s).

use super::damping::Rayleigh;

/// The most parts a step of a settling window is divided into: at the default 10 ms, steps of
/// 1 ms, which follow the heavily damped modes of 100 Hz and more a stop excites while they
/// settle (fig. 9's 130 Hz mode in the first 10 ms after the trolley's stop).
pub const REFINEMENT: usize = 10;

/// The parts a step may be divided into, rounded up to: few distinct step lengths, each
/// factorised once and kept (`FACTOR_CACHE` has room for the three and cut sub-steps'). Each
/// change of the step length restarts ã; a stage of 2 parts, its change to the regular step
/// at ω_s h = 1, left the default run's swing θ_X twice as far from the converged one at
/// dt = 1.25 ms (3.0e-8 rad, against 1.2e-8 with these parts and 1.6e-8 without windows), of
/// first order between 2.5 and 1.25 ms.
const PARTS: [usize; 3] = [1, 5, REFINEMENT];

/// ω h up to which a step follows a mode closely: generalized-α's period error (ω h)² / 12 is
/// 2 % there.
const RESOLVED_OMEGA_H: f64 = 0.5;

/// The fraction of its transient a mode has kept when it counts as settled.
const SETTLED: f64 = 0.15;

/// The longest window \[s\]: what the frame's lightly damped modes keep longer is left to the
/// regular step. At the default 10 ms the window lasts this long. Measured at dt = 5 ms on
/// fig. 8's horizontal reaction after the pulse: 3.0 % off with 60 ms, 2.0 % with 0.1 s, 1.1 %
/// with 0.15 s (and 7.7 % with the window to the settling of ω h = 2 alone, 31 ms).
const LONGEST_WINDOW: f64 = 0.15;

/// The settling window for a regular internal step `h` under `damping`, counted in the
/// communication step's grid steps since the jump: whole steps, so that masters whose times
/// differ by a rounding take the same steps.
#[derive(Clone, Copy, Debug)]
pub struct Settling {
    damping: Rayleigh,
    h: f64,
    /// Grid steps in the window.
    steps: usize,
}

impl Settling {
    pub fn new(damping: Rayleigh, h: f64) -> Self {
        let omega = RESOLVED_OMEGA_H / h;
        let decay_rate = damping.ratio_at(omega) * omega;
        // (A fit that leaves the mode undamped, or worse, settles nothing: the longest window.)
        let duration = if decay_rate > 0.0 {
            (SETTLED.recip().ln() / decay_rate).min(LONGEST_WINDOW)
        } else {
            LONGEST_WINDOW
        };
        // A duration a rounding above a whole number of steps takes no step more.
        let steps = (duration / h * (1.0 - 1e-6)).ceil().max(0.0) as usize;
        Self { damping, h, steps }
    }

    /// How long the window after a jump lasts \[s\]: until the mode at ω h = 0.5 has settled, at
    /// most `LONGEST_WINDOW` (0.15 s), in whole steps. At the defaults (3 % on the planar frame's
    /// first two modes, h = 10 ms) the longest; at h = 1 ms, 21 ms.
    pub fn duration(&self) -> f64 {
        self.steps as f64 * self.h
    }

    /// The grid step `steps_since` jumps (0 for the one it starts) lies in: the count of whole
    /// steps from the jump at `corner` to `t`, a rounding short of a whole number counting
    /// as it.
    pub fn steps_since(&self, corner: f64, t: f64) -> usize {
        ((t - corner) / self.h + 1e-6).floor().max(0.0) as usize
    }

    /// The parts the grid step `steps_since` steps after the jump is divided into (1 outside
    /// the window): enough for the modes not settled at its start.
    pub fn parts(&self, steps_since: usize) -> usize {
        if steps_since >= self.steps {
            return 1;
        }
        let omega = self.unsettled_below(steps_since as f64 * self.h);
        let needed = self.h * omega / RESOLVED_OMEGA_H;
        PARTS
            .into_iter()
            .find(|&p| p as f64 >= needed)
            .unwrap_or(REFINEMENT)
    }

    /// The parts of a grid step between two corners less than the longest window apart (a
    /// pulse, as fig. 8's 10 ms braking) once the first corner's window has ended: the
    /// window's coarsest refinement, kept to the second corner. A regular step there, where
    /// the modes the window stopped following still carry their transient and the forcing
    /// jumps again, left the braked mass's z_C 5.1e-5 of its peak off a 0.05 ms run at steps of
    /// 0.5 ms against 9.9e-6 at 1.25 ms, whose window covers the pulse whole.
    pub fn pulse_parts(&self, corner: f64, next_corner: Option<f64>) -> usize {
        match next_corner {
            Some(next) if next - corner <= LONGEST_WINDOW => PARTS[1],
            _ => 1,
        }
    }

    /// ω_s(τ): the angular frequency below which the modes still carry more than `SETTLED` (15 %)
    /// of their transient a time `tau` after the jump: those with (α_M + β_K ω²) τ / 2 below
    /// ln(1 / SETTLED). Zero when the mass-proportional term alone has settled every mode,
    /// infinite when even the stiffest have not (no stiffness-proportional damping).
    fn unsettled_below(&self, tau: f64) -> f64 {
        let Rayleigh { alpha_m, beta_k } = self.damping;
        let twice_rate = 2.0 * SETTLED.recip().ln() / tau.max(f64::MIN_POSITIVE);
        if twice_rate <= alpha_m {
            return 0.0;
        }
        ((twice_rate - alpha_m) / beta_k).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn planar_frame() -> Rayleigh {
        // 3 % at 3.874 and 8.791 Hz (the planar frame's first two modes).
        let tau = std::f64::consts::TAU;
        Rayleigh::fit_equal(tau * 3.874, tau * 8.791, 0.03).unwrap()
    }

    #[test]
    fn the_window_lasts_until_the_mode_at_omega_h_one_half_has_settled() {
        let d = planar_frame();
        // At 1 ms: the mode at 500 rad/s keeps exp(-zeta omega w) = 15 % at the window's end
        // (rounded up to whole steps).
        let w = Settling::new(d, 0.001).duration();
        let kept = (-d.ratio_at(500.0) * 500.0 * w).exp();
        assert!(kept <= SETTLED && kept > 0.9 * SETTLED, "{kept}");
        assert!((w - 0.021).abs() < 1e-9, "{w}");
        // At 10 ms that mode, 50 rad/s, would take 1.3 s: the longest window instead, 15 steps
        // whatever the rounding of the step.
        for h in [0.01, 0.01 * (1.0 + 1e-12), 0.01 * (1.0 - 1e-12)] {
            let s = Settling::new(d, h);
            assert_eq!(s.steps, 15);
            assert_eq!(s.parts(14) > 1, s.parts(15) == 1);
            assert_eq!(s.steps_since(2.0, 2.0 + 15.0 * h - 1e-15), 15);
            assert_eq!(s.steps_since(2.0, 2.0 - 1e-15), 0);
        }
    }

    #[test]
    fn the_parts_follow_the_modes_that_have_not_settled() {
        let d = planar_frame();
        let s = Settling::new(d, 0.01);
        // Right after the jump the most parts; then fewer as the stiff modes settle, one past
        // the window.
        assert_eq!(s.parts(0), REFINEMENT);
        let parts: Vec<usize> = (0..15).map(|k| s.parts(k)).collect();
        assert!(parts.windows(2).all(|w| w[1] <= w[0]), "{parts:?}");
        assert!(parts[14] < REFINEMENT && parts[14] > 1, "{parts:?}");
        assert_eq!(s.parts(15), 1);
        // Each part resolves the highest mode not yet settled: omega_s h / parts <= 0.5.
        for k in 1..15 {
            let since = 0.01 * k as f64;
            let omega = s.unsettled_below(since);
            let kept = (-d.ratio_at(omega) * omega * since).exp();
            assert!((kept - SETTLED).abs() < 1e-9, "{kept}");
            let p = s.parts(k);
            assert!(p == REFINEMENT || omega * 0.01 / p as f64 <= RESOLVED_OMEGA_H + 1e-12);
            assert!(PARTS.contains(&p));
        }
        // No damping: nothing settles, the most parts over the longest window; the same for a
        // fit whose stiffness term is negative.
        let none = Settling::new(Rayleigh::NONE, 0.01);
        assert!((none.duration() - LONGEST_WINDOW).abs() < 1e-12);
        assert_eq!(none.parts(10), REFINEMENT);
        let negative = Rayleigh {
            alpha_m: 1.0,
            beta_k: -1e-4,
        };
        let s = Settling::new(negative, 0.01);
        assert!((s.duration() - LONGEST_WINDOW).abs() < 1e-12);
        assert_eq!(s.parts(10), REFINEMENT);
        // Mass-proportional damping alone, strong enough that every mode has settled 0.1 s
        // after the jump (alpha_M tau / 2 = ln(1 / 0.15) at tau = 0.095 s): one part from there.
        let mass_only = Rayleigh {
            alpha_m: 40.0,
            beta_k: 0.0,
        };
        let s = Settling::new(mass_only, 0.01);
        assert_eq!(s.parts(5), REFINEMENT);
        assert_eq!(s.parts(10), 1);
        assert_eq!(s.unsettled_below(0.1), 0.0);
    }
}
