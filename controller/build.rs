//! The controller's guid: FNV-1a of its sources and manifest, the cdylib crate's (fmu/), the
//! shared FMI plumbing and the workspace's lock file, formatted as a UUID. Any change of the
//! variable table (src/variables.rs) or of the code gives a new guid (masters cache unpacked
//! FMUs by guid).

use std::path::{Path, PathBuf};

const INPUTS: [&str; 7] = [
    "src",
    "build.rs",
    "Cargo.toml",
    "fmu/src",
    "fmu/Cargo.toml",
    "../fmi2/src",
    "../Cargo.lock",
];

fn fnv1a(basis: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(basis, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn walk(path: &Path, files: &mut Vec<PathBuf>) {
    if path.is_dir() {
        let mut entries: Vec<_> = std::fs::read_dir(path)
            .expect("readable directory")
            .map(|e| e.expect("directory entry").path())
            .collect();
        entries.sort();
        for entry in entries {
            walk(&entry, files);
        }
    } else if path.is_file() {
        files.push(path.to_path_buf());
    }
}

fn main() {
    let mut files = Vec::new();
    for input in INPUTS {
        println!("cargo:rerun-if-changed={input}");
        walk(Path::new(input), &mut files);
    }
    let mut content = format!("{}\0", env!("CARGO_PKG_VERSION")).into_bytes();
    for file in files {
        // '/' on every system: a Windows or macOS build of the same commit has the same guid.
        content.extend_from_slice(file.to_string_lossy().replace('\\', "/").as_bytes());
        content.push(0);
        let bytes = std::fs::read(&file).expect("readable file");
        content.extend_from_slice(&fnv1a(0xcbf2_9ce4_8422_2325, &bytes).to_le_bytes());
    }
    let a = fnv1a(0xcbf2_9ce4_8422_2325, &content);
    let b = fnv1a(0x6c62_272e_07bb_0142, &content);
    let guid = format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    );
    println!("cargo:rustc-env=CONTROLLER_GUID={guid}");
}
