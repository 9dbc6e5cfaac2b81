//! Two builds of the FMU's binary side by side: one fmi2DoStep of 0.01 s through the C ABI
//! along the default run, timed in each. `cargo bench --bench fmi_step_compare -- A.so B.so`
//! (docs/fmi.md: the default release build against the packaged, portable one). Both
//! libraries are loaded into this process; each round runs the same 1000 steps in each, one
//! library after the other, the order alternating between rounds so that neither always runs
//! on a warmer machine. Prints the median per library over all steps of all rounds and the
//! ratio B / A.

#[path = "../tests/common/mod.rs"]
mod common;

use std::path::PathBuf;
use std::time::{Duration, Instant};

const H: f64 = 0.01;
const STEPS: usize = 1000;
const ROUNDS: usize = 10;

type DoStep = unsafe extern "C" fn(*mut std::ffi::c_void, f64, f64, i32) -> i32;

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort_unstable();
    v[v.len() / 2]
}

/// The guid compiled into a binary: the first `{8-4-4-4-12 hex digits}` in it.
fn guid_in(path: &std::path::Path) -> String {
    let data = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let shape = |w: &[u8]| {
        w[0] == b'{'
            && w[37] == b'}'
            && w[1..37].iter().enumerate().all(|(i, &c)| {
                if [8, 13, 18, 23].contains(&i) {
                    c == b'-'
                } else {
                    c.is_ascii_hexdigit()
                }
            })
    };
    let w = data
        .windows(38)
        .find(|w| shape(w))
        .unwrap_or_else(|| panic!("{}: no guid in it", path.display()));
    String::from_utf8(w.to_vec()).unwrap()
}

fn main() {
    // `cargo bench` adds `--bench`: only the paths count.
    let paths: Vec<PathBuf> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .map(PathBuf::from)
        .collect();
    if paths.len() != 2 {
        eprintln!("usage: cargo bench --bench fmi_step_compare -- A.so B.so");
        std::process::exit(2);
    }
    // Each build has its own guid (it covers Cargo.toml, where the profiles are): read it from
    // the binary, where fmi2Instantiate compares it.
    let guids: Vec<String> = paths.iter().map(|p| guid_in(p)).collect();
    let fmus: Vec<common::Fmu> = paths
        .iter()
        .zip(&guids)
        .map(|(p, g)| common::Fmu::load_from(p, g))
        .collect();
    let steps: Vec<libloading::Symbol<DoStep>> = fmus
        .iter()
        .map(|f| unsafe { f.lib.get(b"fmi2DoStep\0") }.expect("fmi2DoStep"))
        .collect();
    let mut times: Vec<Vec<Duration>> =
        (0..2).map(|_| Vec::with_capacity(STEPS * ROUNDS)).collect();
    for round in 0..ROUNDS {
        for turn in 0..2 {
            let which = (round + turn) % 2;
            let inst = fmus[which]
                .instantiate_with("bench", &guids[which], None, false)
                .expect("instantiate");
            inst.initialize();
            for k in 0..STEPS {
                let t = k as f64 * H;
                let start = Instant::now();
                let status = unsafe { steps[which](inst.c, t, H, 0) };
                times[which].push(start.elapsed());
                assert_eq!(status, common::OK);
            }
        }
    }
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    println!(
        "fmi_step_compare: {ROUNDS} rounds x {STEPS} steps of {H} s along the default run in \
         each library, alternating; {cores} cores"
    );
    let medians: Vec<Duration> = times.into_iter().map(median).collect();
    for (path, m) in paths.iter().zip(&medians) {
        println!("  median fmi2DoStep {m:>10.2?}  {}", path.display());
    }
    println!(
        "  ratio B / A: {:.3}",
        medians[1].as_secs_f64() / medians[0].as_secs_f64()
    );
}
