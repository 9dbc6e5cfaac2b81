//! The fuzzer's corpus and every input it ever crashed on, replayed through the same harness
//! (`fuzz/harness.rs`) on the stable toolchain: a regression test of the C API under hostile
//! call sequences. `scripts/fuzz` runs the fuzzer itself.

#[path = "../fuzz/harness.rs"]
mod harness;

use std::path::{Path, PathBuf};

fn inputs(dir: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.is_file() && p.file_name().is_some_and(|n| n != ".gitkeep"))
        .collect();
    files.sort();
    files
}

fn replay(files: &[PathBuf]) {
    for file in files {
        let data = std::fs::read(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        eprintln!("replaying {}", file.display());
        harness::run(&data);
    }
}

#[test]
fn the_seed_sequences_run_clean() {
    for (name, data) in harness::seeds() {
        eprintln!("seed {name}");
        harness::run(&data);
    }
}

#[test]
fn the_committed_corpus_replays_clean() {
    let files = inputs("fuzz/corpus/fmi_calls");
    assert!(!files.is_empty(), "fuzz/corpus/fmi_calls is empty");
    replay(&files);
}

#[test]
fn every_input_the_fuzzer_ever_crashed_on_now_runs_clean() {
    replay(&inputs("fuzz/regressions/fmi_calls"));
}

/// Writes the seeds into the corpus: `cargo test --test fuzz_corpus -- --ignored write_seeds`.
#[test]
#[ignore]
fn write_seeds() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/fmi_calls");
    for (name, data) in harness::seeds() {
        std::fs::write(dir.join(name), data).expect("write a seed");
    }
}
