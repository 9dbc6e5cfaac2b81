//! The systems the FMUs are built for, and how this Linux machine builds for each of them.
//!
//! - `linux64`: x86_64-unknown-linux-gnu, linked by zig against glibc 2.17 (binary.rs strips
//!   it and keeps its debug info beside the FMU).
//! - `win64`: x86_64-pc-windows-gnu, linked by zig (lld) against the UCRT: no MinGW runtime
//!   DLL to ship. The export list is fmi2-build's `.def` file (`link.rs`). Rust compiles
//!   windows-gnu code (its std included) without function sections, so the linker cannot drop
//!   what no export reaches (a 2.9 MB DLL); thin LTO internalizes and drops it (1.5 MB). LTO
//!   needs a cdylib-only crate, and the FMU crates are rlibs too (for the tests): so each is
//!   built alone with `cargo rustc --crate-type cdylib`, in its own target directory, while
//!   the other platforms build.
//! - `darwin64`: x86_64-apple-darwin and aarch64-apple-darwin, each linked by the Rust
//!   toolchain's own `rust-lld` (ld64 flavour: zig's Mach-O linker ignores export lists and
//!   would export every Rust item) against libSystem's stubs from the pinned zig, then joined
//!   into one universal file (`macho::universal`).
//!
//! linux64 and darwin64 are one `cargo zigbuild` over their Rust targets (both cores share one
//! job graph). The cross builds carry no debug info (`-Cdebuginfo=0 -Cstrip=symbols`): the code
//! is the linux64 binary's, debugged there.

use std::path::{Path, PathBuf};
use std::process::Command;

/// An FMI 2.0 platform folder and the Rust targets its binary is made of.
pub struct Platform {
    pub folder: &'static str,
    /// One target, or the slices of a universal Mach-O file.
    pub triples: &'static [&'static str],
    /// Built with thin LTO, each crate alone, in [`LTO_DIR`] (win64).
    pub lto: bool,
}

/// The target directory, under cargo's, of the platforms built with LTO.
pub const LTO_DIR: &str = "lto";

pub const PLATFORMS: [Platform; 3] = [
    Platform {
        folder: "linux64",
        triples: &[LINUX],
        lto: false,
    },
    Platform {
        folder: "win64",
        triples: &["x86_64-pc-windows-gnu"],
        lto: true,
    },
    Platform {
        folder: "darwin64",
        triples: &["x86_64-apple-darwin", "aarch64-apple-darwin"],
        lto: false,
    },
];

/// The linux64 target, and the glibc it is linked against (cargo-zigbuild's
/// `<triple>.<glibc>` form): manylinux2014's baseline.
pub const LINUX: &str = "x86_64-unknown-linux-gnu";
pub const GLIBC: &str = "2.17";

/// The platform of folder `name`, or an error naming the known ones.
pub fn platform(name: &str) -> Result<&'static Platform, String> {
    PLATFORMS.iter().find(|p| p.folder == name).ok_or_else(|| {
        let known: Vec<&str> = PLATFORMS.iter().map(|p| p.folder).collect();
        format!("unknown platform {name:?} ({})", known.join(", "))
    })
}

/// The file cargo writes for the cdylib of crate `lib` (say `gantry_crane`) on `triple`.
pub fn cargo_file(triple: &str, lib: &str) -> String {
    if triple.contains("windows") {
        format!("{lib}.dll")
    } else if triple.contains("apple") {
        format!("lib{lib}.dylib")
    } else {
        format!("lib{lib}.so")
    }
}

/// How cargo-zigbuild is run: its path, and the zig it must use (None: the one on PATH).
pub struct Zigbuild {
    pub tool: PathBuf,
    pub zig: Option<PathBuf>,
}

/// The release cdylibs of `packages` for every target of `platforms`: the LTO platforms' in a
/// second process beside the others' one `cargo zigbuild`.
pub fn build(
    root: &Path,
    target_dir: &Path,
    platforms: &[&Platform],
    packages: &[&str],
    zigbuild: &Zigbuild,
) -> Result<(), String> {
    let sysroot = rustc_sysroot()?;
    let triples = |lto: bool| -> Vec<&str> {
        let chosen = platforms.iter().filter(|p| p.lto == lto);
        chosen.flat_map(|p| p.triples).copied().collect()
    };
    install_targets(&sysroot, &[triples(false), triples(true)].concat())?;
    let together = triples(false);
    let mut running = None;
    if !together.is_empty() {
        let mut command = zigbuild_command(root, target_dir, zigbuild, "zigbuild", &together)?;
        command.args(["--release", "--lib"]);
        for package in packages {
            command.args(["-p", package]);
        }
        describe(&together, zigbuild);
        let child = command.spawn();
        running = Some(child.map_err(|e| format!("cannot run {}: {e}", zigbuild.tool.display()))?);
    }
    let alone = triples(true);
    let lto = lto_builds(root, target_dir, zigbuild, &alone, packages);
    if let Some(mut child) = running {
        let status = child.wait().map_err(|e| e.to_string())?;
        if !status.success() {
            return Err(format!("cargo zigbuild failed ({status})"));
        }
    }
    lto
}

/// Each of `packages` alone for each of `triples`, as a cdylib with thin LTO.
fn lto_builds(
    root: &Path,
    target_dir: &Path,
    zigbuild: &Zigbuild,
    triples: &[&str],
    packages: &[&str],
) -> Result<(), String> {
    let dir = target_dir.join(LTO_DIR);
    for triple in triples {
        describe(&[triple], zigbuild);
        for package in packages {
            let mut command = zigbuild_command(root, &dir, zigbuild, "rustc", &[triple])?;
            command.env("CARGO_TARGET_DIR", &dir);
            command.args([
                "--release",
                "--lib",
                "--crate-type",
                "cdylib",
                "-p",
                package,
            ]);
            command.args(["--config", "profile.release.lto=\"thin\""]);
            let status = command
                .status()
                .map_err(|e| format!("cannot run {}: {e}", zigbuild.tool.display()))?;
            if !status.success() {
                return Err(format!(
                    "cargo zigbuild rustc -p {package} failed ({status})"
                ));
            }
        }
    }
    Ok(())
}

fn describe(triples: &[&str], zigbuild: &Zigbuild) {
    eprintln!(
        "packaging: building the cdylibs for {} ({})",
        triples.join(", "),
        zigbuild.tool.display()
    );
}

/// `cargo-zigbuild SUBCOMMAND --target ...` for `triples`, with their `--config` values, the
/// macOS SDK stubs (writing them under `target_dir`) and the pinned zig.
fn zigbuild_command(
    root: &Path,
    target_dir: &Path,
    zigbuild: &Zigbuild,
    subcommand: &str,
    triples: &[&str],
) -> Result<Command, String> {
    let sysroot = rustc_sysroot()?;
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut command = Command::new(&zigbuild.tool);
    command
        .current_dir(root)
        .env("CARGO", &cargo)
        .arg(subcommand);
    for triple in triples {
        let spec = if *triple == LINUX {
            format!("{LINUX}.{GLIBC}")
        } else {
            triple.to_string()
        };
        command.args(["--target", &spec]);
        for config in cross_config(triple, &sysroot)? {
            command.args(["--config", &config]);
        }
    }
    if triples.iter().any(|t| t.contains("apple")) {
        command.env("SDKROOT", macos_sdk(target_dir, zigbuild)?);
    }
    // The pinned zig of the project's venv (PyPI's ziglang), not whatever zig is on PATH.
    if let Some(zig) = &zigbuild.zig {
        if std::env::var_os("CARGO_ZIGBUILD_ZIG_PATH").is_none() {
            command.env("CARGO_ZIGBUILD_ZIG_PATH", zig);
        }
    }
    Ok(command)
}

/// `--config` values for `triple` beyond cargo-zigbuild's own: no debug info in the cross
/// builds, and the Apple targets linked by rust-lld as ld64 (dropping the unused libiconv
/// that the `libc` crate names for every Apple target).
fn cross_config(triple: &str, sysroot: &Path) -> Result<Vec<String>, String> {
    let mut flags = vec!["-Cdebuginfo=0", "-Cstrip=symbols"];
    let mut config = Vec::new();
    if triple == LINUX {
        return Ok(config);
    }
    if triple.contains("apple") {
        let lld = sysroot
            .join("lib/rustlib")
            .join(host_triple()?)
            .join("bin/rust-lld");
        if !lld.is_file() {
            return Err(format!(
                "{} not found: the macOS binaries are linked by the Rust toolchain's rust-lld \
                 (rustup's default profile ships it)",
                lld.display()
            ));
        }
        config.push(format!(
            "target.{triple}.linker={:?}",
            lld.display().to_string()
        ));
        flags.extend(["-Clinker-flavor=ld64.lld", "-Clink-arg=-dead_strip_dylibs"]);
    }
    config.push(format!("target.{triple}.rustflags={flags:?}"));
    Ok(config)
}

/// A minimal macOS SDK for rust-lld's `-syslibroot`: libSystem's text stubs from the pinned
/// zig (libc and libm are libSystem, as in Apple's SDKs), and libiconv's, which nothing calls.
fn macos_sdk(target_dir: &Path, zigbuild: &Zigbuild) -> Result<PathBuf, String> {
    let zig = zigbuild.zig.as_ref().ok_or(
        "the macOS binaries need the pinned zig's libSystem stubs: run ./scripts/python-env",
    )?;
    let stubs = zig
        .parent()
        .unwrap_or(Path::new("."))
        .join("lib/libc/darwin/libSystem.tbd");
    let system = std::fs::read(&stubs).map_err(|e| format!("{}: {e}", stubs.display()))?;
    let sdk = target_dir.join("macos-sdk");
    let lib = sdk.join("usr/lib");
    std::fs::create_dir_all(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    for name in ["libSystem.tbd", "libc.tbd", "libm.tbd"] {
        std::fs::write(lib.join(name), &system).map_err(|e| format!("{name}: {e}"))?;
    }
    std::fs::write(lib.join("libiconv.tbd"), ICONV_STUB).map_err(|e| e.to_string())?;
    Ok(sdk)
}

const ICONV_STUB: &str = "--- !tapi-tbd
tbd-version:     4
targets:         [ x86_64-macos, arm64-macos ]
install-name:    '/usr/lib/libiconv.2.dylib'
current-version: 7
compatibility-version: 7
exports:
  - targets:         [ x86_64-macos, arm64-macos ]
    symbols:         [ _iconv, _iconv_close, _iconv_open ]
...
";

fn rustc_sysroot() -> Result<PathBuf, String> {
    Ok(PathBuf::from(rustc(&["--print", "sysroot"])?.trim()))
}

fn host_triple() -> Result<String, String> {
    let info = rustc(&["-vV"])?;
    info.lines()
        .find_map(|l| l.strip_prefix("host: "))
        .map(str::to_string)
        .ok_or_else(|| "rustc -vV names no host".to_string())
}

fn rustc(args: &[&str]) -> Result<String, String> {
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    let out = Command::new(&rustc)
        .args(args)
        .output()
        .map_err(|e| format!("cannot run rustc: {e}"))?;
    if !out.status.success() {
        return Err(format!("rustc {args:?} failed ({})", out.status));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Adds the Rust standard libraries of the targets the sysroot lacks (`rustup target add`,
/// idempotent); without rustup, an error naming the command.
fn install_targets(sysroot: &Path, triples: &[&str]) -> Result<(), String> {
    let missing: Vec<&str> = triples
        .iter()
        .copied()
        .filter(|t| !sysroot.join("lib/rustlib").join(t).join("lib").is_dir())
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    let command = format!("rustup target add {}", missing.join(" "));
    eprintln!("packaging: {command}");
    let status = Command::new("rustup")
        .args(["target", "add"])
        .args(&missing)
        .status();
    match status {
        Ok(s) if s.success() => Ok(()),
        Ok(s) => Err(format!(
            "`{command}` failed ({s}); run it, then packaging again"
        )),
        Err(e) => Err(format!(
            "the Rust standard library for {} is not installed and rustup cannot be run ({e}): \
             run `{command}`",
            missing.join(", ")
        )),
    }
}
