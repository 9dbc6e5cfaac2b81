//! libFuzzer target: call sequences on the exported fmi2 functions (see `fuzz/harness.rs`).

#![no_main]

#[path = "../harness.rs"]
#[allow(dead_code)] // `seeds` is for the replay test
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::run(data));
