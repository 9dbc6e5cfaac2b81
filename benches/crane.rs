//! Coupled-model benchmark (issue 3): the default 3D scenario (docs/specification.md defaults, 30 s at
//! dt = 0.01) end to end in-process, setup included; medians of repeated runs.

use std::time::{Duration, Instant};

use gantry_crane::model::{Crane, CraneParameters};

fn main() {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let p = CraneParameters::default();
    let runs = 11;
    let mut setups = Vec::new();
    let mut totals = Vec::new();
    let mut stats = None;
    for _ in 0..runs {
        let t = Instant::now();
        let mut crane = Crane::new(&p).unwrap();
        let setup = t.elapsed();
        for _ in 0..3000 {
            crane.do_step(0.01).unwrap();
        }
        totals.push(t.elapsed());
        setups.push(setup);
        stats = Some(crane.statistics());
    }
    let median = |v: &mut Vec<Duration>| {
        v.sort();
        v[v.len() / 2]
    };
    let (setup, total) = (median(&mut setups), median(&mut totals));
    let s = stats.unwrap();
    println!("default 3D scenario, 30 s simulated, dt = 0.01, communication step 0.01, {cores} cores, single-threaded code, median of {runs}");
    println!(
        "  setup (assembly, eigen, factorisation, initial equilibrium): {:.2} ms",
        setup.as_secs_f64() * 1e3
    );
    println!(
        "  total, setup included:                                       {:.2} ms",
        total.as_secs_f64() * 1e3
    );
    println!(
        "  faster than real time:                                       {:.0}x",
        30.0 / total.as_secs_f64()
    );
    println!(
        "  per internal step:                                           {:.2} us",
        (total - setup).as_secs_f64() * 1e6 / s.internal_steps as f64
    );
    println!(
        "  internal steps {} (3000 + cuts), coupling iterations {} ({:.2} per step), re-equilibrations {}, K_eff factorisations {}",
        s.internal_steps,
        s.coupling_iterations,
        s.coupling_iterations as f64 / s.internal_steps as f64,
        s.equilibrations,
        s.factorisations
    );
}
