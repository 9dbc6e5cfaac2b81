//! The cost of the FMI layer: one fmi2DoStep through the C ABI of the real cdylib against one
//! in-process `Crane::do_step_from`, both along the first 10 s of the default run, at the
//! communication steps of 10 ms and of 1 ms (drive and control co-simulation); what reading
//! the deformed shape and a rollback (fmi2GetFMUstate + fmi2SetFMUstate) cost beside a step.
//! Prints medians and the conditions. `cargo bench --bench fmi_step`
//!
//! Each round runs the same steps once through the FMU and once in-process, one after the
//! other, in alternating order (interleaving single steps would make the two models evict each other's data from
//! the cache); the figure is the median over all steps of all rounds.

#[path = "../tests/common/mod.rs"]
mod common;
use common::LoadCrane as _;

use std::time::{Duration, Instant};

use gantry_crane::model::{Crane, CraneParameters};

/// Simulated time per round [s].
const SPAN: f64 = 10.0;
const ROUNDS: usize = 6;

/// An instance at the default parameters, initialized; logging off, as masters run by
/// default (errors would still be reported).
fn initialized(fmu: &common::Fmu) -> common::Instance<'_> {
    let inst = fmu
        .instantiate_with("bench", gantry_crane::fmi::GUID, None, false)
        .expect("instantiate");
    inst.initialize();
    inst
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort_unstable();
    v[v.len() / 2]
}

type DoStep = unsafe extern "C" fn(*mut std::ffi::c_void, f64, f64, i32) -> i32;

type GetReal = unsafe extern "C" fn(*mut std::ffi::c_void, *const u32, usize, *mut f64) -> i32;

fn main() {
    let fmu = common::Fmu::load();
    for h in [0.01, 0.001] {
        measure(&fmu, h);
    }
    deformed_shape(&fmu);
    rollback(&fmu);
}

/// Median of one fmi2GetFMUstate (into a kept handle) and fmi2SetFMUstate after each step of
/// 10 ms, against the step itself: what a master that can roll back each step pays.
fn rollback(fmu: &common::Fmu) {
    let (mut steps, mut states) = (Vec::new(), Vec::new());
    for _ in 0..ROUNDS {
        let inst = initialized(fmu);
        let mut kept: common::State = std::ptr::null_mut();
        for k in 0..(SPAN / 0.01).round() as usize {
            let start = Instant::now();
            assert_eq!(inst.do_step(k as f64 * 0.01, 0.01), common::OK);
            let stepped = Instant::now();
            assert_eq!(inst.get_state(&mut kept), common::OK);
            assert_eq!(inst.set_state(kept), common::OK);
            states.push(stepped.elapsed());
            steps.push(stepped - start);
        }
        assert_eq!(inst.free_state(&mut kept), common::OK);
    }
    let (s, r) = (median(steps), median(states));
    println!(
        "rollback: median fmi2GetFMUstate + fmi2SetFMUstate {r:?}, after a median fmi2DoStep \
         of {s:?} (10 ms): {:.2} x the step",
        r.as_secs_f64() / s.as_secs_f64()
    );
}

/// Median of one fmi2GetReal of the 213 station displacements (`frame.ux[k]` ...) after each
/// step of 10 ms, against the step itself: what a master that records the shape pays.
fn deformed_shape(fmu: &common::Fmu) {
    // SAFETY: both functions are exported with exactly these C signatures.
    let (do_step, get_real): (libloading::Symbol<DoStep>, libloading::Symbol<GetReal>) = unsafe {
        (
            fmu.lib.get(b"fmi2DoStep\0").expect("fmi2DoStep"),
            fmu.lib.get(b"fmi2GetReal\0").expect("fmi2GetReal"),
        )
    };
    let vrs: Vec<u32> = gantry_crane::fmi::VARIABLES
        .iter()
        .filter(|v| v.name.starts_with("frame.u"))
        .map(|v| v.vr)
        .collect();
    let mut values = vec![0.0; vrs.len()];
    let (mut steps, mut reads) = (Vec::new(), Vec::new());
    for _ in 0..ROUNDS {
        let inst = initialized(fmu);
        for k in 0..(SPAN / 0.01).round() as usize {
            let start = Instant::now();
            // SAFETY: a live instance pointer, as the C ABI expects.
            assert_eq!(
                unsafe { do_step(inst.c, k as f64 * 0.01, 0.01, 0) },
                common::OK
            );
            let stepped = Instant::now();
            // SAFETY: `vrs` and `values` have the length passed.
            let status = unsafe { get_real(inst.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
            reads.push(stepped.elapsed());
            steps.push(stepped - start);
            assert_eq!(status, common::OK);
        }
    }
    println!(
        "deformed shape: median fmi2GetReal of the {} station displacements {:?}, after a \
         median fmi2DoStep of {:?} (10 ms)",
        vrs.len(),
        median(reads),
        median(steps)
    );
}

/// Medians of fmi2DoStep and of the in-process step at communication step `h`.
fn measure(fmu: &common::Fmu, h: f64) {
    // Resolved once, as a master does: the cost measured is the call, not dlsym.
    // SAFETY: fmi2DoStep is exported with exactly this C signature.
    let do_step: libloading::Symbol<DoStep> =
        unsafe { fmu.lib.get(b"fmi2DoStep\0") }.expect("fmi2DoStep");
    let params = CraneParameters::default();
    let steps = (SPAN / h).round() as usize;
    let mut abi = Vec::with_capacity(steps * ROUNDS);
    let mut direct = Vec::with_capacity(steps * ROUNDS);
    for round in 0..ROUNDS {
        // Alternate which goes first, so that neither always runs on a warmer machine.
        for fmu_turn in [round % 2 == 0, round % 2 == 1] {
            if fmu_turn {
                let inst = initialized(fmu);
                for k in 0..steps {
                    let t = k as f64 * h;
                    let start = Instant::now();
                    // SAFETY: a live instance pointer, as the C ABI expects.
                    let status = unsafe { do_step(inst.c, t, h, 0) };
                    abi.push(start.elapsed());
                    assert_eq!(status, common::OK);
                }
            } else {
                let mut crane = Crane::new(&params).expect("default crane");
                for k in 0..steps {
                    let start = Instant::now();
                    crane
                        .do_step_from(k as f64 * h, h)
                        .expect("in-process step");
                    direct.push(start.elapsed());
                }
            }
        }
    }
    let (a, d) = (median(abi), median(direct));
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    println!(
        "fmi_step: {ROUNDS} x {steps} steps of {h} s along the default run; mesh nTop = {}, \
         nLeg = {}, solver.dt = {} s; {cores} cores",
        params.portal.top_elements, params.portal.leg_elements, params.solver.dt
    );
    println!("  median fmi2DoStep through the C ABI: {a:?}");
    println!("  median in-process Crane::do_step:     {d:?}");
    if d > Duration::ZERO {
        let overhead = 100.0 * (a.as_secs_f64() / d.as_secs_f64() - 1.0);
        println!(
            "  FMI layer overhead: {overhead:+.1} % ({:?} per step); budget 5 %: {}",
            a.saturating_sub(d),
            if overhead < 5.0 { "within" } else { "EXCEEDED" }
        );
    }
}
