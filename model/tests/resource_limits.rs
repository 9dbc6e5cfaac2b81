//! Absurd sizes are refused before any work, with a message naming the limit: more than 10 000
//! elements in the frame, an internal step below 1e-6 s, a communication step that would need
//! more than 10^7 internal steps. A counting allocator checks that nothing large was allocated
//! on the way to the refusal (bytes, not time: the machine is shared). Through the FMI the
//! same refusals are fmi2Error with the message logged (tests/guard_rails.rs).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use gantry_crane_model::crane::MAX_INTERNAL_STEPS;
use gantry_crane_model::parameters::MIN_DT;
use gantry_crane_model::structure::structures::{MAX_ELEMENTS, MAX_ELEMENTS_PER_MEMBER};
use gantry_crane_model::{Crane, CraneParameters, ModelError};

struct Counting;

thread_local! {
    static BYTES: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; the counter is thread-local and never allocates.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        BYTES.with(|c| c.set(c.get() + layout.size()));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Bytes allocated by `f` on this thread.
fn allocated<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = BYTES.with(|c| c.get());
    let r = f();
    (r, BYTES.with(|c| c.get()) - before)
}

/// A refusal costs at most this many bytes (messages and the parameter copy).
const SMALL: usize = 64 * 1024;

fn refused(p: CraneParameters) -> String {
    let (result, bytes) = allocated(|| Crane::new(&p).map(|_| ()));
    let e = result.expect_err("refused");
    assert!(
        bytes < SMALL,
        "{bytes} bytes allocated before refusing: {e}"
    );
    assert!(matches!(e, ModelError::InvalidParameter { .. }), "{e:?}");
    e.to_string()
}

#[test]
fn more_than_10000_elements_in_the_frame_are_refused_naming_the_limit() {
    assert_eq!((MAX_ELEMENTS, MAX_ELEMENTS_PER_MEMBER), (10_000, 10_000));
    let mut p = CraneParameters::default();
    p.portal.top_elements = 9_000;
    p.portal.leg_elements = 1_000;
    let m = refused(p);
    assert!(m.contains("frame.nTop + 2 frame.nLeg = 11000"), "{m}");
    assert!(m.contains("at most 10000 elements"), "{m}");
    p.portal.top_elements = i32::MAX as usize;
    let m = refused(p);
    assert!(m.contains("frame.nTop") && m.contains("1 to 10000"), "{m}");
    p.portal.top_elements = 30;
    p.portal.leg_elements = 5_000;
    let m = refused(p);
    assert!(m.contains("frame.nTop + 2 frame.nLeg = 10030"), "{m}");
}

#[test]
fn an_internal_step_below_1e_minus_6_s_is_refused_naming_the_limit() {
    assert_eq!(MIN_DT, 1e-6);
    let mut p = CraneParameters::default();
    p.solver.dt = 0.99e-6;
    let m = refused(p);
    assert!(m.contains("solver.dt = 0.00000099"), "{m}");
    assert!(m.contains("at least 0.000001 s"), "{m}");
    p.solver.dt = 1e-6;
    p.portal.top_elements = 4;
    p.portal.leg_elements = 2;
    Crane::new(&p).expect("the limit itself is allowed");
}

#[test]
fn a_step_needing_more_than_10_million_internal_steps_is_refused_before_stepping() {
    assert_eq!(MAX_INTERNAL_STEPS, 10_000_000);
    let mut p = CraneParameters::default();
    p.solver.dt = 1e-3;
    let mut crane = Crane::new(&p).unwrap();
    let before = crane.save_state();
    let steps_before = crane.statistics().internal_steps;
    // 1e4 s in steps of 1e-3 s is exactly the limit; a hair more is refused.
    for h in [10_000.5, 1e9, 1e300] {
        let (result, bytes) = allocated(|| crane.do_step(h));
        let m = result.expect_err("refused").to_string();
        assert!(
            bytes < SMALL,
            "{bytes} bytes allocated before refusing h = {h}"
        );
        assert!(
            m.contains("at most 10000000 internal steps of solver.dt = 0.001 s"),
            "{m}"
        );
        assert_eq!(
            crane.statistics().internal_steps,
            steps_before,
            "no step taken"
        );
        assert_eq!(crane.save_state(), before, "state untouched");
    }
}

#[test]
fn the_largest_allowed_frame_is_built_within_bounded_memory() {
    // 10 000 elements (60 000 DOFs): allowed, and its memory is that of a sparse banded model,
    // not of anything quadratic in the DOFs (60 000^2 doubles would be 29 GB).
    let mut p = CraneParameters::default();
    p.portal.top_elements = 5_000;
    p.portal.leg_elements = 2_500;
    p.damping.by_frequency = true;
    let (crane, bytes) = allocated(|| Crane::new(&p));
    let crane = crane.expect("the limit itself is allowed");
    assert_eq!(crane.calculated().n_dof, 6 * 10_000 - 6);
    assert!(bytes < 2_000_000_000, "{bytes} bytes");
    eprintln!(
        "10 000 elements: {} MB allocated while building",
        bytes / 1_000_000
    );
}

#[test]
fn a_step_of_many_internal_steps_holds_no_vector_of_them() {
    // 100 000 internal steps in one call: the step ends are generated as they are taken, so
    // the call allocates what one communication step does (state backup, outputs), not
    // 8 bytes per internal step.
    let mut p = CraneParameters::default();
    p.portal.top_elements = 4;
    p.portal.leg_elements = 2;
    p.solver.dt = 1e-6;
    let mut crane = Crane::new(&p).unwrap();
    crane.do_step(1e-3).unwrap();
    let steps_before = crane.statistics().internal_steps;
    let (result, bytes) = allocated(|| crane.do_step(0.1));
    result.unwrap();
    assert!(crane.statistics().internal_steps - steps_before >= 100_000);
    assert!(bytes < 100_000, "{bytes} bytes for 100 000 internal steps");
}
