//! Prescribed and input-driven motions of the trolley, the gantry and the hoist (docs/specification.md §5).
//!
//! Every drive moves with piecewise-constant acceleration, so its path is a chain of
//! [`Segment`]s integrated exactly; a segment boundary is where the forcing jumps and the time
//! integrator must cut its step (docs/specification.md §7).

use crate::parameters::{DriveProfile, HoistMode, HoistParameters, MotionMode};

/// Position, speed and acceleration of a drive at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Kinematics {
    pub position: f64,
    pub velocity: f64,
    pub acceleration: f64,
}

/// Motion with constant acceleration from time `start` on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub start: f64,
    pub position: f64,
    pub velocity: f64,
    pub acceleration: f64,
}

impl Segment {
    /// Kinematics at time t (exact for constant acceleration).
    pub fn at(&self, t: f64) -> Kinematics {
        let tau = t - self.start;
        Kinematics {
            position: self.position + self.velocity * tau + 0.5 * self.acceleration * tau * tau,
            velocity: self.velocity + self.acceleration * tau,
            acceleration: self.acceleration,
        }
    }

    /// The segment continuing from time t with acceleration `acceleration`.
    pub fn continued(&self, t: f64, acceleration: f64) -> Segment {
        let k = self.at(t);
        Segment {
            start: t,
            position: k.position,
            velocity: k.velocity,
            acceleration,
        }
    }

    /// The times (ascending, possibly before `start`) at which the position equals `x`.
    fn times_at(&self, x: f64) -> impl Iterator<Item = f64> {
        let (a, v, d) = (0.5 * self.acceleration, self.velocity, self.position - x);
        let taus = if a == 0.0 {
            [(v != 0.0).then(|| -d / v), None]
        } else {
            let disc = v * v - 4.0 * a * d;
            if disc < 0.0 {
                [None, None]
            } else {
                // Numerically stable roots of a tau^2 + v tau + d = 0.
                let q = -0.5 * (v + if v >= 0.0 { 1.0 } else { -1.0 } * disc.sqrt());
                let (r1, r2) = if q == 0.0 {
                    let r = (-d / a).max(0.0).sqrt();
                    (-r, r)
                } else {
                    (q / a, d / q)
                };
                [Some(r1.min(r2)), Some(r1.max(r2))]
            }
        };
        let start = self.start;
        taus.into_iter().flatten().map(move |tau| start + tau)
    }

    /// Earliest time in (after, until) at which the position reaches `x`, if any.
    fn reaches(&self, x: f64, after: f64, until: f64) -> Option<f64> {
        self.times_at(x).find(|&t| t > after && t < until)
    }
}

/// What a drive follows.
#[derive(Debug, PartialEq)]
enum Law {
    /// A fixed chain of segments covering all time (profiles, constant rate).
    Profile(Vec<Segment>),
    /// Acceleration from the input, held over each communication step.
    Input,
    /// A profile left for an emergency stop: braked to rest and held there, step by step.
    Braked,
}

/// One drive: its law, its travel limits and, in input mode, its state.
#[derive(Debug, PartialEq)]
pub struct Drive {
    law: Law,
    /// Travel limits (end stops); a motion that would pass one stops there.
    lower: f64,
    upper: f64,
    /// Input mode: the segments of the current communication step.
    segments: Vec<Segment>,
}

// Clone by hand so that `clone_from` reuses the segment buffers: the crane backs its state up
// at every communication step, and that must not allocate.
impl Clone for Law {
    fn clone(&self) -> Self {
        match self {
            Law::Profile(s) => Law::Profile(s.clone()),
            Law::Input => Law::Input,
            Law::Braked => Law::Braked,
        }
    }

    fn clone_from(&mut self, source: &Self) {
        match (self, source) {
            (Law::Profile(s), Law::Profile(from)) => s.clone_from(from),
            (this, source) => *this = source.clone(),
        }
    }
}

impl Clone for Drive {
    fn clone(&self) -> Self {
        Self {
            law: self.law.clone(),
            lower: self.lower,
            upper: self.upper,
            segments: self.segments.clone(),
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.law.clone_from(&source.law);
        (self.lower, self.upper) = (source.lower, source.upper);
        self.segments.clone_from(&source.segments);
    }
}

/// A braking that would end within this relative time of a step's start ends there: the
/// rounding of the step before it.
const REST_WITHIN: f64 = 1e-12;

/// A drive reaching one of its limits within a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LimitHit {
    pub time: f64,
    pub position: f64,
}

impl Drive {
    /// A trolley or gantry drive from its profile, with travel limits.
    pub fn from_profile(p: &DriveProfile, lower: f64, upper: f64) -> Self {
        let law = match p.mode {
            // A force-driven trolley is planned like an input one, step by step, with the
            // acceleration the force balance gives.
            MotionMode::Input | MotionMode::Force => Law::Input,
            _ => Law::Profile(profile_segments(p)),
        };
        let start = Segment {
            start: 0.0,
            position: p.start,
            velocity: 0.0,
            acceleration: 0.0,
        };
        Self {
            law,
            lower,
            upper,
            segments: vec![start],
        }
    }

    /// The hoist: constant rate stopped at the minimum length, or input with that lower limit.
    pub fn hoist(h: &HoistParameters) -> Self {
        let law = match h.mode {
            // A force-driven hoist is planned like an input one, step by step, with the
            // acceleration the rope force gives.
            HoistMode::Input | HoistMode::Force => Law::Input,
            HoistMode::ConstantRate => {
                let mut segments = vec![Segment {
                    start: 0.0,
                    position: h.length0,
                    velocity: h.rate0,
                    acceleration: 0.0,
                }];
                // The hoist stops at the minimum or maximum length: the rate drops to zero there.
                let limit = if h.rate0 < 0.0 {
                    Some(h.min_length)
                } else {
                    (h.rate0 > 0.0).then_some(h.max_length)
                };
                if let Some(limit) = limit {
                    segments.push(Segment {
                        start: (limit - h.length0) / h.rate0,
                        position: limit,
                        velocity: 0.0,
                        acceleration: 0.0,
                    });
                }
                Law::Profile(segments)
            }
        };
        let start = Segment {
            start: 0.0,
            position: h.length0,
            velocity: if h.mode == HoistMode::ConstantRate {
                h.rate0
            } else {
                0.0
            },
            acceleration: 0.0,
        };
        Self {
            law,
            lower: h.min_length,
            upper: h.max_length,
            segments: vec![start],
        }
    }

    /// The drive's parts for serialisation: the profile (None when planned step by step),
    /// whether an emergency stop took it over, limits, and the segments of the current step.
    pub fn parts(&self) -> (Option<&[Segment]>, bool, f64, f64, &[Segment]) {
        let profile = match &self.law {
            Law::Profile(p) => Some(p.as_slice()),
            Law::Input | Law::Braked => None,
        };
        let braked = self.law == Law::Braked;
        (profile, braked, self.lower, self.upper, &self.segments)
    }

    /// The drive from its parts; `None` when they are inconsistent (no segment to follow).
    pub fn from_parts(
        profile: Option<Vec<Segment>>,
        braked: bool,
        (lower, upper): (f64, f64),
        segments: Vec<Segment>,
    ) -> Option<Self> {
        let sorted = |s: &[Segment]| s.windows(2).all(|w| w[0].start <= w[1].start);
        let followed = profile.as_deref().unwrap_or(&segments);
        if followed.is_empty() || !sorted(followed) || !sorted(&segments) {
            return None;
        }
        let law = match (profile, braked) {
            (Some(p), false) => Law::Profile(p),
            (None, false) => Law::Input,
            (None, true) => Law::Braked,
            (Some(_), true) => return None,
        };
        Some(Self {
            law,
            lower,
            upper,
            segments,
        })
    }

    /// True in input mode when the drive stands at a limit for the planned step (pushed outwards).
    pub fn held_at_limit(&self) -> bool {
        self.is_input()
            && self.segments.first().is_some_and(|s| {
                s.velocity == 0.0
                    && s.acceleration == 0.0
                    && (s.position == self.lower || s.position == self.upper)
            })
    }

    /// Travel limits (lower, upper).
    pub fn limits(&self) -> (f64, f64) {
        (self.lower, self.upper)
    }

    /// True when the drive follows its input.
    pub fn is_input(&self) -> bool {
        self.law == Law::Input
    }

    /// The first time in (t0, until) at which `segment` reaches a (finite) limit.
    fn first_limit_hit(&self, segment: &Segment, t0: f64, until: f64) -> Option<LimitHit> {
        [self.lower, self.upper]
            .into_iter()
            .filter(|x| x.is_finite())
            .filter_map(|x| {
                segment.reaches(x, t0, until).map(|t| LimitHit {
                    time: t,
                    position: x,
                })
            })
            .min_by(|a, b| a.time.total_cmp(&b.time))
    }

    /// True when an emergency stop took the drive off its profile: it holds at rest for good.
    pub fn is_braked(&self) -> bool {
        self.law == Law::Braked
    }

    /// An emergency stop over [t0, t1]: from its kinematics at t0 the drive brakes at
    /// `deceleration` to rest and holds there, or stops at a limit it reaches first. A drive
    /// on a profile leaves it for good (a profile cannot resume from where the stop left the
    /// axis); one on its input follows the input again when [`plan`](Self::plan)ned again.
    /// Returns the limit hit, if any.
    pub fn brake(&mut self, t0: f64, t1: f64, deceleration: f64) -> Option<LimitHit> {
        let now = self.kinematics(t0, t0);
        if let Law::Profile(_) = self.law {
            self.law = Law::Braked;
        }
        // A rest the last step ended a rounding error short of is rest.
        let braking_time = now.velocity.abs() / deceleration;
        let moving = braking_time > REST_WITHIN * (1.0 + t0.abs());
        let braking = Segment {
            start: t0,
            position: now.position,
            velocity: if moving { now.velocity } else { 0.0 },
            acceleration: if moving {
                -now.velocity.signum() * deceleration
            } else {
                0.0
            },
        };
        let t_rest = t0 + if moving { braking_time } else { 0.0 };
        self.segments.clear();
        self.segments.push(braking);
        let hit = self.first_limit_hit(&braking, t0, t_rest.min(t1));
        let rest = match hit {
            Some(h) => Some((h.time, h.position)),
            None => (t_rest > t0 && t_rest < t1).then(|| (t_rest, braking.at(t_rest).position)),
        };
        if let Some((start, position)) = rest {
            self.segments.push(Segment {
                start,
                position,
                velocity: 0.0,
                acceleration: 0.0,
            });
        }
        hit
    }

    /// Plans the communication step [t0, t1]: in input mode from the current state with
    /// acceleration `input`, stopping at a limit. Returns the limit hit, if any.
    /// A profile, or a drive an emergency stop took off its profile, takes no input.
    pub fn plan(&mut self, t0: f64, t1: f64, input: f64) -> Option<LimitHit> {
        if self.law != Law::Input {
            return None;
        }
        let now = self.kinematics(t0, t0);
        let mut segment = Segment {
            start: t0,
            position: now.position,
            velocity: now.velocity,
            acceleration: input,
        };
        // At a limit and pushed outwards: held there.
        let at_lower = now.position <= self.lower && now.velocity <= 0.0 && input <= 0.0;
        let at_upper = now.position >= self.upper && now.velocity >= 0.0 && input >= 0.0;
        if at_lower || at_upper {
            segment.velocity = 0.0;
            segment.acceleration = 0.0;
            segment.position = if at_lower { self.lower } else { self.upper };
        }
        self.segments.clear();
        self.segments.push(segment);
        let hit = self.first_limit_hit(&segment, t0, t1);
        if let Some(h) = hit {
            self.segments.push(Segment {
                start: h.time,
                position: h.position,
                velocity: 0.0,
                acceleration: 0.0,
            });
        }
        hit.filter(|_| !(at_lower || at_upper))
    }

    /// Force mode: plans [t0, t1] with the mean of the accelerations at its ends, `start` and
    /// `end` (the average-acceleration rule for the drive's own DOF); the kinematics at t1
    /// carry `end`, or rest at a limit reached in the step.
    pub fn plan_average(
        &mut self,
        t0: f64,
        t1: f64,
        start: f64,
        end: f64,
    ) -> (Kinematics, Option<LimitHit>) {
        let hit = self.plan(t0, t1, 0.5 * (start + end));
        let k = self.kinematics(t1, t1);
        let acceleration = if hit.is_some() { 0.0 } else { end };
        (Kinematics { acceleration, ..k }, hit)
    }

    fn segments(&self) -> &[Segment] {
        match &self.law {
            Law::Profile(s) => s,
            Law::Input | Law::Braked => &self.segments,
        }
    }

    /// The segment in force during the open interval around `inside`.
    pub fn segment_at(&self, inside: f64) -> &Segment {
        let s = self.segments();
        let i = s.partition_point(|seg| seg.start <= inside);
        &s[i.saturating_sub(1)]
    }

    /// Kinematics at time t on the segment in force at time `inside` (pass the middle of an
    /// internal step to get the left or right limit at its ends).
    pub fn kinematics(&self, t: f64, inside: f64) -> Kinematics {
        self.segment_at(inside).at(t)
    }

    /// The latest corner of the drive's profile at or before `t`: a segment start where the
    /// prescribed acceleration or speed jumps (a start with an acceleration included). `None`
    /// for a drive off a profile (its input's jumps are the communication points').
    pub fn last_corner(&self, t: f64) -> Option<f64> {
        let Law::Profile(segments) = &self.law else {
            return None;
        };
        let i = segments.partition_point(|s| s.start <= t);
        (0..i)
            .rev()
            .find(|&k| corner_at(segments, k))
            .map(|k| segments[k].start)
    }

    /// The first corner of the drive's profile after `t` (`None` off a profile or past its
    /// last corner).
    pub fn next_corner(&self, t: f64) -> Option<f64> {
        let Law::Profile(segments) = &self.law else {
            return None;
        };
        let i = segments.partition_point(|s| s.start <= t);
        (i..segments.len())
            .find(|&k| corner_at(segments, k))
            .map(|k| segments[k].start)
    }

    /// Segment boundaries strictly inside (t0, t1): where the acceleration or speed jumps.
    pub fn breakpoints(&self, t0: f64, t1: f64) -> impl Iterator<Item = f64> + '_ {
        self.segments()
            .iter()
            .map(|s| s.start)
            .filter(move |&t| t > t0 && t < t1)
    }

    /// Times in (t0, t1) at which the position passes any of `marks` (sorted ascending).
    pub fn crossings(&self, t0: f64, t1: f64, marks: &[f64], out: &mut Vec<f64>) {
        let segs = self.segments();
        for (i, seg) in segs.iter().enumerate() {
            let begin = seg.start.max(t0);
            let end = segs.get(i + 1).map_or(f64::INFINITY, |n| n.start).min(t1);
            if end <= begin {
                continue;
            }
            // Range of positions over the interval (a quadratic may turn inside it).
            let (from, to) = (seg.at(begin).position, seg.at(end).position);
            let (mut lo, mut hi) = (from.min(to), from.max(to));
            if seg.acceleration != 0.0 {
                let turn = seg.start - seg.velocity / seg.acceleration;
                if turn > begin && turn < end {
                    let p = seg.at(turn).position;
                    (lo, hi) = (lo.min(p), hi.max(p));
                }
            }
            let first = marks.partition_point(|&m| m < lo);
            for &m in marks[first..].iter().take_while(|&&m| m <= hi) {
                out.extend(seg.times_at(m).filter(|&t| t > begin && t < end));
            }
        }
    }
}

/// The segments of a prescribed profile (docs/specification.md §5).
fn profile_segments(p: &DriveProfile) -> Vec<Segment> {
    let distance = (p.end - p.start).abs();
    let direction = if p.end >= p.start { 1.0 } else { -1.0 };
    let rest = |start: f64, position: f64| Segment {
        start,
        position,
        velocity: 0.0,
        acceleration: 0.0,
    };
    match p.mode {
        MotionMode::None | MotionMode::Input | MotionMode::Force => vec![rest(0.0, p.start)],
        MotionMode::Trapezoid => {
            if distance == 0.0 {
                return vec![rest(0.0, p.start)];
            }
            let (a, b) = (p.acceleration, p.deceleration);
            // Cruise speed, or the peak of a triangular profile when the move is too short.
            let v = p.max_speed.min((2.0 * distance * a * b / (a + b)).sqrt());
            let t1 = p.start_time + v / a;
            let cruise = (distance - v * v / (2.0 * a) - v * v / (2.0 * b)).max(0.0) / v;
            let t2 = t1 + cruise;
            let t3 = t2 + v / b;
            let accelerate = Segment {
                start: p.start_time,
                position: p.start,
                velocity: 0.0,
                acceleration: direction * a,
            };
            let coast = accelerate.continued(t1, 0.0);
            let brake = coast.continued(t2, -direction * b);
            let mut segments = vec![
                rest(0.0, p.start),
                accelerate,
                coast,
                brake,
                rest(t3, p.end),
            ];
            if p.start_time == 0.0 {
                segments.remove(0);
            }
            if cruise == 0.0 {
                segments.retain(|s| !(s.acceleration == 0.0 && s.velocity != 0.0));
            }
            segments
        }
        MotionMode::ConstantSpeedThenStop => {
            let (v, b) = (p.max_speed, p.deceleration);
            let braking = v * v / (2.0 * b);
            let t_brake = (distance - braking) / v;
            let coast = Segment {
                start: 0.0,
                position: p.start,
                velocity: direction * v,
                acceleration: 0.0,
            };
            let brake = coast.continued(t_brake, -direction * b);
            let mut segments = vec![coast, brake, rest(t_brake + v / b, p.end)];
            if t_brake == 0.0 {
                segments.remove(0);
                segments[0].velocity = direction * v;
            }
            segments
        }
    }
}

/// True when segment `k` starts at a corner: its prescribed acceleration or speed jumps there
/// (a start with an acceleration included).
fn corner_at(segments: &[Segment], k: usize) -> bool {
    let seg = &segments[k];
    match k.checked_sub(1) {
        None => seg.acceleration != 0.0,
        Some(before) => {
            let end = segments[before].at(seg.start);
            seg.acceleration != end.acceleration
                || (seg.velocity - end.velocity).abs() > 1e-12 * (1.0 + seg.velocity.abs())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parameters::CraneParameters;

    #[test]
    fn table_1_v2_trapezoid_has_corners_at_2_6_8_s_and_ends_at_rest_at_12_m() {
        let p = CraneParameters::default().trolley; // V2: 1 m/s^2 to 2 m/s over 12 m
        let d = Drive::from_profile(&p, 0.0, 12.0);
        let corners: Vec<f64> = d.breakpoints(0.0, 100.0).collect();
        assert_eq!(corners, vec![2.0, 6.0, 8.0]);
        let end = d.kinematics(8.0, 8.5);
        assert!((end.position - 12.0).abs() < 1e-12 && end.velocity.abs() < 1e-12);
        let mid = d.kinematics(4.0, 4.0);
        assert_eq!(
            (mid.position, mid.velocity, mid.acceleration),
            (6.0, 2.0, 0.0)
        );
        // The corners on both sides of a time: the start (with an acceleration) and the three.
        let last: Vec<_> = [0.0, 1.0, 2.0, 7.0, 9.0].map(|t| d.last_corner(t)).into();
        assert_eq!(
            last,
            [Some(0.0), Some(0.0), Some(2.0), Some(6.0), Some(8.0)]
        );
        let next: Vec<_> = [0.0, 1.0, 2.0, 7.0, 9.0].map(|t| d.next_corner(t)).into();
        assert_eq!(next, [Some(2.0), Some(2.0), Some(6.0), Some(8.0), None]);
        // Left and right limits at a corner.
        assert_eq!(d.kinematics(2.0, 1.99).acceleration, 1.0);
        assert_eq!(d.kinematics(2.0, 2.01).acceleration, 0.0);
    }

    #[test]
    fn a_drive_that_turns_inside_a_step_crosses_a_mark_twice() {
        // Input mode, 1 m/s braked at 1 m/s^2 over [0, 2] s: s = t - t^2/2 rises to 0.5 m at
        // t = 1 s and is back at 0 at t = 2 s. Both ends lie below the mark at 0.3 m, so only
        // the turning point shows that the trolley passes it, at 1 -+ sqrt(0.4) s.
        let turning = Segment {
            start: 0.0,
            position: 0.0,
            velocity: 1.0,
            acceleration: -1.0,
        };
        let d = Drive::from_parts(
            None,
            false,
            (f64::NEG_INFINITY, f64::INFINITY),
            vec![turning],
        )
        .unwrap();
        let mut times = Vec::new();
        d.crossings(0.0, 2.0, &[0.3, 0.6], &mut times);
        let root = 0.4_f64.sqrt();
        assert_eq!(times.len(), 2, "{times:?}");
        assert!((times[0] - (1.0 - root)).abs() < 1e-12 && (times[1] - (1.0 + root)).abs() < 1e-12);
    }

    #[test]
    fn table_2_gantry_trapezoid_takes_12_s() {
        let p = CraneParameters::default().gantry;
        let d = Drive::from_profile(&p, f64::NEG_INFINITY, f64::INFINITY);
        let corners: Vec<f64> = d.breakpoints(0.0, 100.0).collect();
        assert!(
            corners
                .iter()
                .zip([4.0, 8.0, 12.0])
                .all(|(a, b)| (a - b).abs() < 1e-12),
            "{corners:?}"
        );
        assert!((d.kinematics(12.0, 13.0).position - 9.6).abs() < 1e-12);
    }

    #[test]
    fn braking_profile_stops_at_the_end_position() {
        let mut p = CraneParameters::default().trolley;
        p.mode = MotionMode::ConstantSpeedThenStop;
        p.max_speed = 9.0;
        p.end = 6.0;
        p.deceleration = 900.0;
        let d = Drive::from_profile(&p, 0.0, 12.0);
        let c: Vec<f64> = d.breakpoints(0.0, 10.0).collect();
        assert_eq!(c.len(), 2);
        assert!((c[1] - c[0] - 0.01).abs() < 1e-15);
        let stop = d.kinematics(c[1], c[1] + 1.0);
        assert!((stop.position - 6.0).abs() < 1e-12);
        assert_eq!(d.kinematics(0.5, 0.5).velocity, 9.0);
    }

    #[test]
    fn input_mode_stops_at_an_end_stop() {
        let mut p = CraneParameters::default().trolley;
        p.mode = MotionMode::Input;
        p.start = 11.0;
        let mut d = Drive::from_profile(&p, 0.0, 12.0);
        // 2 m/s^2 for 1.5 s would reach 13.25 m: stops at 12 m at t = 1 s.
        let hit = d.plan(0.0, 1.5, 2.0).expect("end stop");
        assert!((hit.time - 1.0).abs() < 1e-12 && hit.position == 12.0);
        let k = d.kinematics(1.5, 1.4);
        assert_eq!((k.position, k.velocity), (12.0, 0.0));
        // Pushed further out it stays; pulled back it moves.
        assert!(d.plan(1.5, 2.0, 1.0).is_none());
        assert_eq!(d.kinematics(2.0, 1.9).position, 12.0);
        d.plan(2.0, 3.0, -1.0);
        assert!((d.kinematics(3.0, 2.9).position - 11.5).abs() < 1e-12);
    }

    #[test]
    fn hoist_stops_at_the_minimum_length() {
        let mut h = CraneParameters::default().hoist;
        h.length0 = 1.0;
        let d = Drive::hoist(&h);
        let stops: Vec<f64> = d.breakpoints(0.0, 100.0).collect();
        assert!((stops[0] - 10.0).abs() < 1e-12);
        assert_eq!(d.kinematics(20.0, 20.0).position, 0.5);
        assert_eq!(d.kinematics(20.0, 20.0).velocity, 0.0);
    }

    #[test]
    fn node_crossings_are_found_on_every_segment() {
        let p = CraneParameters::default().trolley;
        let d = Drive::from_profile(&p, 0.0, 12.0);
        let marks: Vec<f64> = (0..=30).map(|i| i as f64 * 0.4).collect();
        let mut out = Vec::new();
        d.crossings(0.0, 10.0, &marks, &mut out);
        // 29 interior nodes are passed once each; the nodes at 2 m and 10 m are passed exactly at
        // the corners t = 2 and 6 s, which are segment boundaries already, so 27 crossings.
        assert_eq!(out.len(), 27, "{out:?}");
        out.extend(d.breakpoints(0.0, 7.0));
        out.sort_by(f64::total_cmp);
        for (t, m) in out.iter().zip(&marks[1..30]) {
            assert!((d.kinematics(*t, *t).position - m).abs() < 1e-12, "{t} {m}");
        }
    }
}
