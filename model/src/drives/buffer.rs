//! End buffers of a drive's travel (docs/operating-events.md): over the last `stroke` before
//! each hard end stop a buffer pushes the axis back with a linear spring and a damper that acts
//! only while the buffer is being compressed,
//!
//! F = k δ + c max(δ̇, 0),  c = 2 ζ √(k m),
//!
//! δ ≥ 0 the compression, m the mass the axis moves rigidly. The law is that of a hydraulic or
//! elastomer buffer with a check valve: the stroke is damped, the return spring pushes back
//! undamped. So the buffer never pulls (F ≥ 0 while compressed), its force is continuous when
//! the axis leaves it, it keeps no state of its own, and it never gives back more than its
//! spring took: an impact loses c ∫ δ̇² dt and the rebound speed is at most the impact speed.

/// The buffers at both ends of one axis's travel `[lower, upper]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndBuffers {
    lower: f64,
    upper: f64,
    stroke: f64,
    stiffness: f64,
    damping: f64,
}

/// A buffer's compression δ, its rate δ̇ and the direction (+1 or -1 along the axis) in which
/// it pushes.
struct Compression {
    depth: f64,
    rate: f64,
    direction: f64,
}

impl EndBuffers {
    /// The buffers of travel `[lower, upper]` with `stroke`, spring `stiffness` and damping
    /// ratio `ratio` on `mass`; `None` without a spring (stiffness 0: the hard stops only).
    pub fn new(
        (lower, upper): (f64, f64),
        stroke: f64,
        stiffness: f64,
        ratio: f64,
        mass: f64,
    ) -> Option<Self> {
        (stiffness > 0.0).then(|| Self {
            lower,
            upper,
            stroke,
            stiffness,
            damping: 2.0 * ratio * (stiffness * mass).sqrt(),
        })
    }

    fn compression(&self, position: f64, speed: f64) -> Option<Compression> {
        let (low_face, high_face) = (self.lower + self.stroke, self.upper - self.stroke);
        if position < low_face {
            Some(Compression {
                depth: low_face - position,
                rate: -speed,
                direction: 1.0,
            })
        } else if position > high_face {
            Some(Compression {
                depth: position - high_face,
                rate: speed,
                direction: -1.0,
            })
        } else {
            None
        }
    }

    /// The buffer nearer to `position` in contact: its compression, 0 at the face (where a
    /// step that enters the buffer starts, to the rounding of the crossing's time).
    fn contact(&self, position: f64, speed: f64) -> Compression {
        self.compression(position, speed).unwrap_or_else(|| {
            let middle = 0.5 * (self.lower + self.upper);
            let direction = if position < middle { 1.0 } else { -1.0 };
            Compression {
                depth: 0.0,
                rate: -direction * speed,
                direction,
            }
        })
    }

    /// The buffer's compression if `engaged` (in contact: compressed, or at its face), else none.
    fn pushing(&self, position: f64, speed: f64, engaged: bool) -> Option<Compression> {
        engaged.then(|| self.contact(position, speed))
    }

    /// The force on the axis along its +direction at `position` and `speed`, in contact if
    /// `engaged` \[N\].
    pub fn force(&self, position: f64, speed: f64, engaged: bool) -> f64 {
        self.pushing(position, speed, engaged).map_or(0.0, |c| {
            c.direction * (self.stiffness * c.depth + self.damping * c.rate.max(0.0))
        })
    }

    /// ∂F/∂position and ∂F/∂speed at `position` and `speed`, in contact if `engaged` (the
    /// implicit balance's slope).
    pub fn gradient(&self, position: f64, speed: f64, engaged: bool) -> (f64, f64) {
        self.pushing(position, speed, engaged)
            .map_or((0.0, 0.0), |c| {
                let damped = if c.rate > 0.0 { self.damping } else { 0.0 };
                (-self.stiffness, -damped)
            })
    }

    /// The springs' energy ½ k δ² \[J\].
    pub fn energy(&self, position: f64) -> f64 {
        self.compression(position, 0.0)
            .map_or(0.0, |c| 0.5 * self.stiffness * c.depth * c.depth)
    }

    /// The damper's force c max(δ̇, 0) \[N\] and the compression rate δ̇ \[m/s\], in contact
    /// if `engaged` (0 and 0 off contact): the damper's power is their product.
    pub fn damper(&self, position: f64, speed: f64, engaged: bool) -> (f64, f64) {
        self.pushing(position, speed, engaged)
            .map_or((0.0, 0.0), |c| (self.damping * c.rate.max(0.0), c.rate))
    }

    /// Whether a buffer is compressed at `position` (strictly past its face).
    pub fn engaged(&self, position: f64) -> bool {
        self.compression(position, 0.0).is_some()
    }

    /// The buffer faces, where contact begins, ascending.
    pub fn faces(&self) -> [f64; 2] {
        [self.lower + self.stroke, self.upper - self.stroke]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn buffers() -> EndBuffers {
        EndBuffers::new((0.0, 12.0), 0.1, 1e5, 0.3, 200.0).unwrap()
    }

    #[test]
    fn no_spring_no_buffers() {
        assert!(EndBuffers::new((0.0, 12.0), 0.1, 0.0, 0.3, 200.0).is_none());
    }

    #[test]
    fn the_buffers_push_back_only_within_their_stroke_and_never_pull() {
        let b = buffers();
        let c = 2.0 * 0.3 * (1e5f64 * 200.0).sqrt();
        assert_eq!(b.force(6.0, 3.0, b.engaged(6.0)), 0.0);
        assert!(!b.engaged(11.9) && !b.engaged(0.1) && b.engaged(11.95) && b.engaged(0.05));
        // At the face, entering: in contact, the damper's force alone (the jump at contact).
        assert!((b.force(11.9, 1.0, true) + c).abs() < 1e-9);
        // Compressed 5 cm at the upper end, moving in at 0.5 m/s: spring and damper.
        assert!((b.force(11.95, 0.5, true) + (5e3 + c * 0.5)).abs() < 1e-9);
        // Moving out: the spring alone, so no pull however fast.
        assert!((b.force(11.95, -3.0, true) + 5e3).abs() < 1e-9);
        assert!((b.force(0.05, -0.5, true) - (5e3 + c * 0.5)).abs() < 1e-9);
        assert!((b.force(0.05, 3.0, true) - 5e3).abs() < 1e-9);
        assert_eq!(b.gradient(11.95, 0.5, true), (-1e5, -c));
        assert_eq!(b.gradient(11.95, -0.5, true), (-1e5, 0.0));
        assert!((b.energy(11.95) - 125.0).abs() < 1e-9);
        assert_eq!(b.damper(0.05, -0.5, true), (c * 0.5, 0.5));
        assert_eq!(b.damper(0.05, 0.5, true), (0.0, -0.5));
        assert_eq!(b.damper(6.0, 0.5, false), (0.0, 0.0));
        assert_eq!(b.force(11.95, 0.5, false), 0.0);
    }
}
