//! The binaries that go into the FMUs: the portable linux64 build (cargo-zigbuild against
//! glibc 2.17), its stripping with the debug info split off, and the checks every binary of an
//! archive passes, whatever system built it: the right format for its platform directory, the
//! 34 fmi2 functions exported, the build's guid inside, and for linux64 no symbol version past
//! the baseline.

use std::path::{Path, PathBuf};
use std::process::Command;

use fmi2::FUNCTIONS;
use object::read::elf::{ElfFile64, FileHeader};
use object::{BinaryFormat, Endianness, Object, ObjectSymbol};

/// The Rust target the linux64 binaries are built for, and the glibc they are linked against
/// (cargo-zigbuild's `<triple>.<glibc>` form): manylinux2014's baseline.
pub const TRIPLE: &str = "x86_64-unknown-linux-gnu";
pub const GLIBC: &str = "2.17";
/// Set to 1 for a developer build linked the plain way, against this machine's glibc: the
/// archive then loads only on systems at least as new, and the tests of the package fail.
pub const PLAIN_ENV: &str = "GANTRY_CRANE_PLAIN_BUILD";

/// manylinux2014 (PEP 599): the newest version a binary may need in each version namespace.
const BASELINE: [(&str, &[u32]); 4] = [
    ("GLIBC", &[2, 17]),
    ("GCC", &[4, 8, 0]),
    ("GLIBCXX", &[3, 4, 19]),
    ("CXXABI", &[1, 3, 7]),
];

/// Whether the developer asked for the plain, non-portable build.
pub fn plain() -> bool {
    std::env::var_os(PLAIN_ENV).is_some_and(|v| v == "1")
}

/// Builds the cdylibs of the FMUs and returns the directory holding them.
pub fn build(root: &Path, target: &Path) -> Result<PathBuf, String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let packages = [
        "--release",
        "-p",
        "gantry-crane",
        "-p",
        "crane-drive-controller-fmu",
        "-p",
        "crane-drive-train-fmu",
        "--lib",
    ];
    if plain() {
        eprintln!(
            "packaging: {PLAIN_ENV}=1: building the plain way, against this machine's glibc; \
             the FMUs will NOT load on older Linux systems (not for release)"
        );
        let status = Command::new(&cargo)
            .current_dir(root)
            .arg("build")
            .args(packages)
            .status()
            .map_err(|e| format!("cannot run cargo: {e}"))?;
        if !status.success() {
            return Err(format!("cargo build failed ({status})"));
        }
        return Ok(target.join("release"));
    }
    let (zigbuild, python) = zigbuild(root)?;
    eprintln!(
        "packaging: building the cdylibs for {TRIPLE} against glibc {GLIBC} ({})",
        zigbuild.display()
    );
    let mut command = Command::new(&zigbuild);
    command
        .current_dir(root)
        .env("CARGO", &cargo)
        .args(["zigbuild", "--target", &format!("{TRIPLE}.{GLIBC}")])
        .args(packages);
    // The pinned zig of the project's venv (PyPI's ziglang), not whatever zig is on PATH.
    if let Some(python) = python {
        if std::env::var_os("CARGO_ZIGBUILD_ZIG_PATH").is_none() {
            command.env("CARGO_ZIGBUILD_ZIG_PATH", zig_of(&python)?);
        }
    }
    let status = command
        .status()
        .map_err(|e| format!("cannot run {}: {e}", zigbuild.display()))?;
    if !status.success() {
        return Err(format!("cargo zigbuild failed ({status})"));
    }
    Ok(target.join(TRIPLE).join("release"))
}

/// cargo-zigbuild, and the Python whose ziglang it uses: $CARGO_ZIGBUILD, else the project's
/// .venv (scripts/python-env installs both from requirements.txt). Missing: a loud error.
fn zigbuild(root: &Path) -> Result<(PathBuf, Option<PathBuf>), String> {
    if let Some(path) = std::env::var_os("CARGO_ZIGBUILD") {
        return Ok((PathBuf::from(path), None));
    }
    let venv = root.join(".venv").join("bin");
    let (tool, python) = (venv.join("cargo-zigbuild"), venv.join("python"));
    if tool.is_file() && python.is_file() {
        return Ok((tool, Some(python)));
    }
    Err(format!(
        "{} not found: the portable linux64 build needs cargo-zigbuild and zig, pinned in \
         requirements.txt; run ./scripts/python-env (or set CARGO_ZIGBUILD to a cargo-zigbuild \
         with zig on PATH; {PLAIN_ENV}=1 builds a non-portable developer FMU instead)",
        tool.display()
    ))
}

/// The zig binary of the ziglang package installed in `python`'s environment.
fn zig_of(python: &Path) -> Result<PathBuf, String> {
    let out = Command::new(python)
        .args([
            "-c",
            "import os, ziglang; print(os.path.join(os.path.dirname(ziglang.__file__), 'zig'))",
        ])
        .output()
        .map_err(|e| format!("cannot run {}: {e}", python.display()))?;
    let path = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    if !out.status.success() || !path.is_file() {
        return Err(format!(
            "{} has no ziglang (run ./scripts/python-env): {}",
            python.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(path)
}

/// Strips `library` into `stripped`, its debug info split off into `debug` (linked from the
/// stripped binary by .gnu_debuglink, so gdb finds it beside the binary). Returns the
/// stripped binary.
pub fn strip(library: &Path, stripped: &Path, debug: &Path) -> Result<Vec<u8>, String> {
    let objcopy = std::env::var_os("OBJCOPY").unwrap_or_else(|| "objcopy".into());
    let run = |args: &[&std::ffi::OsStr]| -> Result<(), String> {
        let status = Command::new(&objcopy)
            .args(args)
            .status()
            .map_err(|e| format!("cannot run objcopy (binutils) to strip the binary: {e}"))?;
        if status.success() {
            Ok(())
        } else {
            Err(format!("objcopy {args:?} failed ({status})"))
        }
    };
    run(&[
        "--only-keep-debug".as_ref(),
        library.as_ref(),
        debug.as_ref(),
    ])?;
    let link = format!("--add-gnu-debuglink={}", debug.display());
    run(&[
        "--strip-all".as_ref(),
        link.as_ref(),
        library.as_ref(),
        stripped.as_ref(),
    ])?;
    std::fs::read(stripped).map_err(|e| format!("{}: {e}", stripped.display()))
}

/// An FMI 2.0 platform directory and the file name its binaries have.
pub fn file_name(platform: &str, identifier: &str) -> Result<String, String> {
    match platform {
        "linux64" => Ok(format!("{identifier}.so")),
        "win64" => Ok(format!("{identifier}.dll")),
        "darwin64" => Ok(format!("{identifier}.dylib")),
        _ => Err(format!(
            "unknown platform {platform:?} (linux64, win64 or darwin64)"
        )),
    }
}

/// Checks that `binary` can go into binaries/`platform`/ of the FMU with `guid`. `baseline`:
/// a linux64 binary needing a newer glibc is an error (else a warning: the plain build).
pub fn check(
    binary: &[u8],
    platform: &str,
    guid: &str,
    what: &str,
    baseline: bool,
) -> Result<(), String> {
    let file = object::File::parse(binary).map_err(|e| format!("{what}: not a binary: {e}"))?;
    let (format, bits64) = (file.format(), file.is_64());
    let expected = match platform {
        "linux64" => BinaryFormat::Elf,
        "win64" => BinaryFormat::Pe,
        "darwin64" => BinaryFormat::MachO,
        _ => return Err(format!("{what}: unknown platform {platform}")),
    };
    if format != expected || !bits64 {
        return Err(format!(
            "{what}: a {}-bit {format:?} binary cannot go into binaries/{platform} \
             (a 64-bit {expected:?} shared library can)",
            if bits64 { 64 } else { 32 }
        ));
    }
    let exported: Vec<String> = match format {
        // The dynamic symbols defined here (an ELF's exports() includes only those too).
        BinaryFormat::Elf => file
            .dynamic_symbols()
            .filter(|s| s.is_definition() && s.is_global())
            .filter_map(|s| s.name().ok().map(str::to_string))
            .collect(),
        _ => file
            .exports()
            .map_err(|e| format!("{what}: cannot read its exports: {e}"))?
            .iter()
            .map(|e| String::from_utf8_lossy(e.name()).into_owned())
            .collect(),
    };
    let missing: Vec<&str> = FUNCTIONS
        .iter()
        .copied()
        .filter(|f| {
            !exported
                .iter()
                .any(|e| e == f || e.strip_prefix('_') == Some(f))
        })
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "{what}: does not export {} of the 34 fmi2 functions: {}",
            missing.len(),
            missing.join(", ")
        ));
    }
    if !binary.windows(guid.len()).any(|w| w == guid.as_bytes()) {
        return Err(format!(
            "{what}: does not contain guid {guid}: it was built from other sources than this \
             model description"
        ));
    }
    if platform == "linux64" {
        let too_new = too_new(&version_needs(binary).map_err(|e| format!("{what}: {e}"))?);
        if !too_new.is_empty() {
            let message = format!(
                "{what}: needs {}, newer than the baseline glibc {GLIBC} (manylinux2014)",
                too_new.join(", ")
            );
            if !baseline {
                eprintln!("packaging: WARNING: {message}: this FMU is NOT portable");
            } else {
                return Err(message);
            }
        }
    }
    Ok(())
}

/// (library, version) for each symbol version an ELF binary needs (.gnu.version_r).
pub fn version_needs(binary: &[u8]) -> Result<Vec<(String, String)>, String> {
    let elf = ElfFile64::<Endianness>::parse(binary).map_err(|e| e.to_string())?;
    let endian = elf.endian();
    let sections = elf
        .elf_header()
        .sections(endian, binary)
        .map_err(|e| e.to_string())?;
    let mut needs = Vec::new();
    if let Some((mut verneeds, link)) = sections
        .gnu_verneed(endian, binary)
        .map_err(|e| e.to_string())?
    {
        let strings = sections
            .strings(endian, binary, link)
            .map_err(|e| e.to_string())?;
        while let Some((verneed, mut aux)) = verneeds.next().map_err(|e| e.to_string())? {
            let file = verneed.file(endian, strings).map_err(|e| e.to_string())?;
            while let Some(vernaux) = aux.next().map_err(|e| e.to_string())? {
                let name = vernaux.name(endian, strings).map_err(|e| e.to_string())?;
                needs.push((
                    String::from_utf8_lossy(file).into_owned(),
                    String::from_utf8_lossy(name).into_owned(),
                ));
            }
        }
    }
    Ok(needs)
}

/// The needed versions past BASELINE, or in a namespace it does not allow (GLIBC_PRIVATE).
pub fn too_new(needs: &[(String, String)]) -> Vec<String> {
    needs
        .iter()
        .filter(|(_, version)| {
            let allowed = version.split_once('_').and_then(|(space, number)| {
                let max = BASELINE.iter().find(|(s, _)| *s == space)?.1;
                let number: Option<Vec<u32>> = number.split('.').map(|x| x.parse().ok()).collect();
                Some(number? <= max.to_vec())
            });
            allowed != Some(true)
        })
        .map(|(library, version)| format!("{version} ({library})"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn needs(list: &[(&str, &str)]) -> Vec<(String, String)> {
        list.iter()
            .map(|(l, v)| (l.to_string(), v.to_string()))
            .collect()
    }

    #[test]
    fn versions_up_to_the_baseline_pass_and_newer_ones_do_not() {
        let ok = needs(&[
            ("libc.so.6", "GLIBC_2.2.5"),
            ("libc.so.6", "GLIBC_2.17"),
            ("libgcc_s.so.1", "GCC_4.2.0"),
        ]);
        assert!(too_new(&ok).is_empty());
        let bad = needs(&[
            ("libc.so.6", "GLIBC_2.34"),
            ("libc.so.6", "GLIBC_2.18"),
            ("libgcc_s.so.1", "GCC_7.0.0"),
            ("libc.so.6", "GLIBC_PRIVATE"),
        ]);
        assert_eq!(too_new(&bad).len(), 4);
    }

    #[test]
    fn a_binary_of_the_wrong_format_is_refused() {
        let this = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        let err = check(&this, "win64", "x", "this test", true).unwrap_err();
        assert!(err.contains("cannot go into binaries/win64"), "{err}");
        // An ELF executable in linux64 is refused too. Which check refuses it first depends on
        // the build: a plain one exports no fmi2 function, but an AddressSanitizer build
        // (scripts/asan) exports every symbol of the executable, the fmi2 functions linked in
        // from the crane's library included, and is then refused for its glibc versions.
        // (The exports check itself is tested on stand-in libraries in test_portable.py.)
        let err = check(&this, "linux64", "x", "this test", true).unwrap_err();
        assert!(
            err.contains("does not export 34 of the 34 fmi2")
                || err.contains("newer than the baseline glibc 2.17"),
            "{err}"
        );
    }
}
