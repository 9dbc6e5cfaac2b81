//! Runs the default scenario in-process (for profiling); `default_run plain` without the
//! period correction of the resolved modes (`solver.periodCorrection = false`), `default_run
//! element` with the element's own contact functions (`options.smoothContact = false`), to
//! measure their cost side by side.
use gantry_crane::model::{Crane, CraneParameters};
fn main() {
    let mut p = CraneParameters::default();
    let variant = std::env::args().nth(1);
    p.solver.period_correction = variant.as_deref() != Some("plain");
    p.options.smooth_contact = variant.as_deref() != Some("element");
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
