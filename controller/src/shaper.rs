//! Input shapers for an undamped or lightly damped pendulum: a sequence of impulses (A_i, t_i)
//! whose convolution with any command leaves no residual vibration at the design frequency
//! (ZV) and, in addition, none to first order in a frequency error (ZVD). Singhose & Seering,
//! "Command Generation for Dynamic Systems"; Smith's posicast.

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
    pub count: usize,
}

impl Shaper {
    /// The shaper of `kind` for natural frequency `omega` [rad/s] and damping ratio `zeta`
    /// (0 <= zeta < 1).
    pub fn new(kind: ShaperKind, omega: f64, zeta: f64) -> Self {
        let omega_d = omega * (1.0 - zeta * zeta).sqrt();
        let half = std::f64::consts::PI / omega_d;
        let k = (-zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
        match kind {
            ShaperKind::None => Self {
                amplitudes: [1.0, 0.0, 0.0],
                times: [0.0; 3],
                count: 1,
            },
            ShaperKind::Zv => Self {
                amplitudes: [1.0 / (1.0 + k), k / (1.0 + k), 0.0],
                times: [0.0, half, 0.0],
                count: 2,
            },
            ShaperKind::Zvd => {
                let d = (1.0 + k) * (1.0 + k);
                Self {
                    amplitudes: [1.0 / d, 2.0 * k / d, k * k / d],
                    times: [0.0, half, 2.0 * half],
                    count: 3,
                }
            }
        }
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
