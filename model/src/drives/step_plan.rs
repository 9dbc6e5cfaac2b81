//! How a communication step is split into internal steps (docs/specification.md §7).
//!
//! The step [t0, t1] is divided into n = ceil((t1 - t0) / solver.dt) equal internal steps of
//! length h_int = (t1 - t0) / n (see [`internal_steps`] for the rounding), and cut further wherever the forcing jumps inside it (a drive's
//! corner, an input change, the trolley crossing a node).
//!
//! The rule that keeps every internal step sound: the points are taken in time order, and a
//! point (cut or equal-split point) closer than the *merge distance*
//! `δ = max(1e-6 h_int, 16 ε |t|)` (ε the machine epsilon) to the step end kept before it, or to
//! t1, is dropped. A cut that falls within δ after a step end thus moves back onto it, one within
//! δ before t1 moves onto t1, and an equal-split point within δ after a cut gives way to the cut.
//! So no internal step is shorter than δ, and none is longer than h_int + δ. The forcing of a
//! step is always that of the segment in force at the step's midpoint, evaluated at the step's
//! true end times; a moved cut therefore shifts its jump by at most δ, which changes the impulse
//! of the jump by at most |Δf| δ (for a drive corner, a velocity error of at most |Δa| δ, one
//! part in 1e6 of the step's own |Δa| h_int): far below the O(h_int²) integration error for any
//! h_int above 1e-6 s. The 16 ε |t| term only matters where h_int is below about 1e-8 |t|: it
//! keeps a cut that lands a
//! few rounding steps of the master's time away from a step end from making a step of a few ulps.

/// A cut this close to a step end, relative to the internal step, is moved onto it; an
/// internal step may exceed solver.dt by this fraction before the step is split once more.
pub const CUT_MERGE_FRACTION: f64 = 1e-6;

/// The number n of equal internal steps of a communication step h: ceil(h / dt), except that a
/// step longer than a multiple of dt by at most one part in 1e6 is not split once more. Masters'
/// step sizes carry their clocks' rounding (t(k+1) - t(k), accumulated sums, nanoseconds), and
/// a rounding error must not change n, which would change the result by the integration error.
/// As a float, so that an absurd h is refused before any conversion.
pub fn internal_steps(h: f64, dt: f64) -> f64 {
    (h / dt * (1.0 - CUT_MERGE_FRACTION)).ceil().max(1.0)
}

/// The merge distance δ for internal steps of length `h_int` near time `t`.
pub fn merge_distance(h_int: f64, t: f64) -> f64 {
    (CUT_MERGE_FRACTION * h_int).max(16.0 * f64::EPSILON * t.abs())
}

/// Ends of the internal steps of [t0, t1], t1 last: the equal split t0 + h k / n merged with the
/// sorted cut points under the rule of this module. Lazy: memory does not grow with the number
/// of steps.
pub struct StepEnds<'a> {
    t0: f64,
    t1: f64,
    steps: usize,
    /// Next index of the equal split (1..steps) and of the cut points.
    k: usize,
    j: usize,
    cuts: &'a [f64],
    last: f64,
    merge: f64,
    finished: bool,
}

impl<'a> StepEnds<'a> {
    /// The internal steps of [t0, t1] split into `steps` equal parts and cut at `cuts` (sorted).
    pub fn new(t0: f64, t1: f64, steps: usize, cuts: &'a [f64]) -> Self {
        let h_int = (t1 - t0) / steps as f64;
        Self {
            t0,
            t1,
            steps,
            k: 1,
            j: 0,
            cuts,
            last: t0,
            merge: merge_distance(h_int, t0.abs().max(t1.abs())),
            finished: false,
        }
    }

    /// The merge distance δ of this communication step.
    pub fn merge(&self) -> f64 {
        self.merge
    }
}

impl Iterator for StepEnds<'_> {
    type Item = f64;

    fn next(&mut self) -> Option<f64> {
        let h = self.t1 - self.t0;
        loop {
            let equal =
                (self.k < self.steps).then(|| self.t0 + h * self.k as f64 / self.steps as f64);
            let t = match (equal, self.cuts.get(self.j).copied()) {
                (Some(e), Some(c)) if c.total_cmp(&e).is_lt() => {
                    self.j += 1;
                    c
                }
                (Some(e), _) => {
                    self.k += 1;
                    e
                }
                (None, Some(c)) => {
                    self.j += 1;
                    c
                }
                (None, None) if self.finished => return None,
                (None, None) => {
                    self.finished = true;
                    return Some(self.t1);
                }
            };
            if t - self.last > self.merge && self.t1 - t > self.merge {
                self.last = t;
                return Some(t);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The ends of [t0, t0 + h] split into `steps` and cut at `cuts` (sorted here).
    fn plan(t0: f64, h: f64, steps: usize, mut cuts: Vec<f64>) -> (Vec<f64>, f64) {
        cuts.sort_by(f64::total_cmp);
        let ends = StepEnds::new(t0, t0 + h, steps, &cuts);
        let merge = ends.merge();
        (ends.collect(), merge)
    }

    /// Communication steps as masters make them: a start time anywhere in a long run, a step
    /// from 1e-4 s to 1 s, an internal step from 1e-4 to 1e-2 s.
    fn step() -> impl Strategy<Value = (f64, f64, f64)> {
        (0.0..1000.0f64, -4.0..0.0f64, -4.0..-2.0f64)
            .prop_map(|(t0, lh, ldt)| (t0, 10f64.powf(lh), 10f64.powf(ldt)))
    }

    fn steps_of(h: f64, dt: f64) -> usize {
        internal_steps(h, dt) as usize
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        #[test]
        fn sub_steps_tile_the_step_and_none_is_degenerate(
            (t0, h, dt) in step(),
            fractions in proptest::collection::vec(0.0..1.0f64, 0..12),
            near in proptest::collection::vec((0usize..40, -1e3..1e3f64), 0..6),
        ) {
            let steps = steps_of(h, dt);
            let h_int = h / steps as f64;
            // Cuts anywhere, and cuts a few rounding errors to 1000 ulps away from grid points.
            let mut cuts: Vec<f64> = fractions.iter().map(|f| t0 + f * h).collect();
            for (k, ulps) in near {
                let grid = t0 + h * (k % (steps + 1)) as f64 / steps as f64;
                cuts.push(grid + ulps * f64::EPSILON * grid.abs().max(h));
            }
            cuts.retain(|&c| c > t0 && c < t0 + h);
            let (ends, merge) = plan(t0, h, steps, cuts.clone());
            prop_assert_eq!(*ends.last().unwrap(), t0 + h);
            let mut last = t0;
            for &e in &ends {
                let length = e - last;
                prop_assert!(length > merge, "a step of {length:e} s below the floor {merge:e}");
                prop_assert!(length <= h_int + 2.0 * merge + 4.0 * f64::EPSILON * e.abs(),
                    "a step of {length:e} s longer than h_int = {h_int:e}");
                last = e;
            }
            // Every cut is honoured: a step end within the merge distance of it.
            for &c in &cuts {
                let near = ends.iter().chain([&t0]).any(|&e| (e - c).abs() <= merge);
                prop_assert!(near, "cut at {c} not within {merge:e} of any step end");
            }
            prop_assert!(ends.len() <= steps + cuts.len());
        }

        #[test]
        fn a_cut_away_from_every_end_is_a_step_end_exactly(
            (t0, h, dt) in step(),
            fraction in 0.0..1.0f64,
        ) {
            let steps = steps_of(h, dt);
            let c = t0 + fraction * h;
            let (ends, merge) = plan(t0, h, steps, vec![c]);
            let grid = (0..=steps).map(|k| t0 + h * k as f64 / steps as f64);
            let clear = grid.into_iter().all(|g| (g - c).abs() > merge) && c > t0 && c < t0 + h;
            if clear {
                prop_assert!(ends.contains(&c));
            }
        }
    }

    #[test]
    fn a_masters_rounding_does_not_change_the_number_of_internal_steps() {
        for (h, n) in [(0.01, 1.0), (0.01 * (1.0 + 1e-9), 1.0), (0.03 + 4e-17, 3.0)] {
            assert_eq!(internal_steps(h, 0.01), n, "{h}");
        }
        assert_eq!(internal_steps(0.0100001, 0.01), 2.0);
        assert_eq!(internal_steps(1e-4, 0.01), 1.0);
    }

    #[test]
    fn without_cuts_the_split_is_equal_and_exact_at_the_end() {
        let ends: Vec<f64> = StepEnds::new(2.0, 2.1, 10, &[]).collect();
        assert_eq!(ends.len(), 10);
        assert_eq!(*ends.last().unwrap(), 2.1);
        for (k, e) in ends.iter().enumerate() {
            assert!((e - (2.0 + 0.01 * (k + 1) as f64)).abs() < 1e-15);
        }
    }

    #[test]
    fn a_cut_a_rounding_error_from_a_step_end_merges_into_it() {
        // A master accumulating t += 1e-3 reaches 8.000000000001 where a corner sits at 8.0.
        let t0 = 8.0 - 1e-12;
        let ends: Vec<f64> = StepEnds::new(t0, t0 + 1e-3, 1, &[8.0]).collect();
        assert_eq!(ends, vec![t0 + 1e-3]);
        let ends: Vec<f64> = StepEnds::new(7.999, 8.0 + 1e-12, 1, &[8.0]).collect();
        assert_eq!(ends, vec![8.0 + 1e-12]);
    }
}
