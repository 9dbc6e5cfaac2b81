//! Runs the default scenario in-process (for profiling); `default_run plain` without the
//! period correction of the resolved modes (`solver.periodCorrection = false`), to measure
//! its cost side by side.
use gantry_crane::model::{Crane, CraneParameters};
fn main() {
    let mut p = CraneParameters::default();
    p.solver.period_correction = std::env::args().nth(1).as_deref() != Some("plain");
    let t = std::time::Instant::now();
    let mut c = Crane::new(&p).unwrap();
    let setup = t.elapsed();
    for _ in 0..3000 {
        c.do_step(0.01).unwrap();
    }
    println!(
        "setup {:.2} ms, total {:.2} ms, z {}",
        setup.as_secs_f64() * 1e3,
        t.elapsed().as_secs_f64() * 1e3,
        c.outputs().midspan_z
    );
}
