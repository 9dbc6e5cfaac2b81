//! The long run of issue 6 (see `tests/support/long_run.rs` and docs/guard-rails.md): an hour
//! of simulated time under a seeded random drive signal, then a stop at rest; prints the
//! figures and fails (exit status 1) on any mismatch.
//!
//! `cargo run --release --example long_run -- [SECONDS] [SEED]` (`scripts/long-run`)

#[path = "../tests/support/long_run.rs"]
mod long_run;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let duration: f64 = args.first().map_or(3600.0, |a| a.parse().expect("SECONDS"));
    let seed: u64 = args.get(1).map_or(1, |a| a.parse().expect("SEED"));
    println!("long run: {duration} s of random drive (seed {seed}), then the stop at rest");
    let start = std::time::Instant::now();
    let report = long_run::run(seed, duration, |_, _, _| {});
    report.print(start.elapsed());
    let ok = long_run::check(&report).map_err(|e| println!("FAILED: {e}"));
    std::process::exit(if ok.is_ok() { 0 } else { 1 });
}
