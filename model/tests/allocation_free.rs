//! The time-step hot path allocates nothing: a counting global allocator watches one
//! Newmark step with the Woodbury point inertia and the contact-point evaluation. The same
//! allocator fills new memory with garbage, so nothing may rely on fresh memory being zero
//! (faer's factorisation once did, for a matrix given with both triangles).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::Arc;

use gantry_crane_model::dynamics::damping::Rayleigh;
use gantry_crane_model::dynamics::generalized_alpha::{
    GeneralizedAlpha, GeneralizedAlphaParameters, StructuralState,
};
use gantry_crane_model::moving_contact::contact::{BeamLine, Travel};
use gantry_crane_model::structure::assembly::StructuralMatrices;
use gantry_crane_model::structure::structures::PortalParameters;
use nalgebra::{Matrix3, Vector3};

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; the counter is thread-local and never allocates.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's; the block is ours to fill before returning it.
        unsafe {
            let p = System.alloc(layout);
            if !p.is_null() {
                std::ptr::write_bytes(p, 0x7f, layout.size());
            }
            p
        }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

#[test]
fn a_newmark_step_with_point_inertia_allocates_nothing() {
    let portal = PortalParameters::default().build().unwrap();
    let line = BeamLine::new(&portal.frame, &portal.top_beam).unwrap();
    let matrices = Arc::new(StructuralMatrices::assemble(&portal.frame));
    let damping = Rayleigh {
        alpha_m: 0.1,
        beta_k: 1e-3,
    };
    let mut newmark = GeneralizedAlpha::new(
        matrices.clone(),
        damping,
        GeneralizedAlphaParameters::default(),
    )
    .unwrap();
    let n = matrices.dim();
    let mut state = StructuralState::at_rest(n);
    let load = vec![0.0; n];
    let inertia = Matrix3::identity() * 410.0;
    let force = Vector3::new(0.0, 0.0, -4000.0);
    // Warm up: the first step of each length factorises into preallocated storage.
    for dt in [0.01, 0.004] {
        let cp = line.contact_point(3.0, Travel::Forward);
        newmark.prepare(&state, dt, &load, Some(&cp.shape)).unwrap();
        let r = newmark.point_response(&inertia, &force);
        newmark.finish(&mut state, &r.force);
    }
    let before = allocations();
    for step in 0..100 {
        let s = 3.0 + 0.05 * step as f64;
        let cp = line.contact_point(s, Travel::Forward);
        let dt = if step % 2 == 0 { 0.01 } else { 0.004 };
        newmark.prepare(&state, dt, &load, Some(&cp.shape)).unwrap();
        let r = newmark.point_response(&inertia, &force);
        newmark.finish(&mut state, &r.force);
    }
    assert_eq!(allocations() - before, 0, "the step loop allocated");
}

#[test]
fn factorisations_do_not_read_uninitialised_memory() {
    use gantry_crane_model::linalg::cholesky::FactorisedMatrix;
    for planar in [false, true] {
        let portal = PortalParameters {
            planar,
            ..Default::default()
        }
        .build()
        .unwrap();
        let m = StructuralMatrices::assemble(&portal.frame);
        let n = m.dim();
        let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        for values in [&m.stiffness, &m.mass] {
            let mut f = FactorisedMatrix::new(&m.pattern, &m.dofs, values).unwrap();
            let x = f.solve(&b);
            let mut r = b.clone();
            m.pattern.mul_vec_add(values, -1.0, &x, &mut r);
            let scale = b.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let residual = r.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            assert!(residual < 1e-8 * scale, "residual {residual:e}");
        }
    }
}

#[test]
fn a_communication_step_of_the_crane_allocates_nothing() {
    use gantry_crane_model::{Crane, CraneParameters};
    // The default scenario: trolley and gantry moving, payload swinging, steps cut at node
    // crossings and drive breakpoints, the state backed up before every step.
    let mut crane = Crane::new(&CraneParameters::default()).unwrap();
    for _ in 0..50 {
        crane.do_step(0.01).unwrap();
    }
    let before = allocations();
    for _ in 0..1000 {
        crane.do_step(0.01).unwrap();
    }
    assert_eq!(allocations() - before, 0, "a communication step allocated");
}
