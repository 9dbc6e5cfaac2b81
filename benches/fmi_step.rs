//! The cost of the FMI layer: one fmi2DoStep of 0.01 s through the C ABI of the real cdylib
//! against one in-process `Crane::do_step(0.01)`, both along the default run. Prints medians
//! and the conditions. `cargo bench --bench fmi_step`
//!
//! Each round runs the same 1000 steps once through the FMU and once in-process, one after the
//! other, in alternating order (interleaving single steps would make the two models evict each other's data from
//! the cache); the figure is the median over all steps of all rounds.

#[path = "../tests/common/mod.rs"]
mod common;

use std::time::{Duration, Instant};

use gantry_crane::model::{Crane, CraneParameters};

const H: f64 = 0.01;
const STEPS: usize = 1000;
const ROUNDS: usize = 6;

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort_unstable();
    v[v.len() / 2]
}

type DoStep = unsafe extern "C" fn(*mut std::ffi::c_void, f64, f64, i32) -> i32;

fn main() {
    let fmu = common::Fmu::load();
    // Resolved once, as a master does: the cost measured is the call, not dlsym.
    let do_step: libloading::Symbol<DoStep> =
        unsafe { fmu.lib.get(b"fmi2DoStep\0") }.expect("fmi2DoStep");
    let params = CraneParameters::default();
    let mut abi = Vec::with_capacity(STEPS * ROUNDS);
    let mut direct = Vec::with_capacity(STEPS * ROUNDS);
    for round in 0..ROUNDS {
        // Alternate which goes first, so that neither always runs on a warmer machine.
        for fmu_turn in [round % 2 == 0, round % 2 == 1] {
            if fmu_turn {
                // Logging off, as masters run by default: errors would still be reported.
                let inst = fmu
                    .instantiate_with("bench", gantry_crane::fmi::GUID, None, false)
                    .expect("instantiate");
                inst.initialize();
                for k in 0..STEPS {
                    let t = k as f64 * H;
                    let start = Instant::now();
                    let status = unsafe { do_step(inst.c, t, H, 0) };
                    abi.push(start.elapsed());
                    assert_eq!(status, common::OK);
                }
            } else {
                let mut crane = Crane::new(&params).expect("default crane");
                for _ in 0..STEPS {
                    let start = Instant::now();
                    crane.do_step(H).expect("in-process step");
                    direct.push(start.elapsed());
                }
            }
        }
    }
    let (a, d) = (median(abi), median(direct));
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    println!(
        "fmi_step: {ROUNDS} x {STEPS} steps of {H} s along the default run; mesh nTop = {}, \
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
