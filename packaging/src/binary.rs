//! The binaries that go into the FMUs: the build for every platform (platforms.rs), the
//! linux64 binary's stripping with the debug info split off, the darwin64 slices joined
//! (macho.rs), and the checks every binary of an archive passes, whatever system built it: the
//! right format for its platform folder, exactly the 34 fmi2 functions exported, only the
//! system's own libraries imported, the build's guid inside, and for linux64 no symbol
//! version past the glibc baseline.

use std::path::{Path, PathBuf};
use std::process::Command;

use fmi2::FUNCTIONS;
use object::read::elf::{ElfFile64, FileHeader};
use object::read::macho::{FatArch, MachOFatFile32, MachOFile64};
use object::{macho, BinaryFormat, Endianness, FileKind, Object, ObjectSymbol};

use crate::platforms::{self, Platform, Zigbuild, GLIBC, LINUX};

/// Set to 1 for a developer build linked the plain way, against this machine's glibc, for
/// linux64 only: the archive then loads only on systems at least as new, and the tests of the
/// package fail.
pub const PLAIN_ENV: &str = "GANTRY_CRANE_PLAIN_BUILD";

/// manylinux2014 (PEP 599): the newest version a binary may need in each version namespace.
const BASELINE: [(&str, &[u32]); 4] = [
    ("GLIBC", &[2, 17]),
    ("GCC", &[4, 8, 0]),
    ("GLIBCXX", &[3, 4, 19]),
    ("CXXABI", &[1, 3, 7]),
];

/// The DLLs a win64 binary may import (docs/fmi.md says why each): Windows' own, present on
/// every Windows 10 and later. The UCRT's `api-ms-win-crt-*` API sets replace a C runtime DLL
/// to ship (MinGW's msvcrt or MSVC's vcruntime140).
const WINDOWS_DLLS: [&str; 6] = [
    "kernel32.dll",
    "ntdll.dll",
    "ws2_32.dll",
    "userenv.dll",
    "bcryptprimitives.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
];
const UCRT_API_SETS: &str = "api-ms-win-crt-";

/// The one library a darwin64 slice may load: libSystem (libc, libm, pthreads, dyld).
const LIBSYSTEM: &str = "/usr/lib/libSystem.B.dylib";

/// Whether the developer asked for the plain, non-portable build.
pub fn plain() -> bool {
    std::env::var_os(PLAIN_ENV).is_some_and(|v| v == "1")
}

/// The crates of the FMUs' cdylibs.
const PACKAGES: [&str; 3] = [
    "gantry-crane",
    "crane-drive-controller-fmu",
    "crane-drive-train-fmu",
];

/// Where cargo wrote the cdylibs of one Rust target.
pub struct Built {
    target_dir: PathBuf,
    plain: bool,
}

impl Built {
    /// The cdylib of crate `lib` (say `gantry_crane`) built for `triple`.
    pub fn file(&self, platform: &Platform, triple: &str, lib: &str) -> PathBuf {
        let dir = if self.plain {
            self.target_dir.join("release")
        } else if platform.lto {
            self.target_dir
                .join(platforms::LTO_DIR)
                .join(triple)
                .join("release")
        } else {
            self.target_dir.join(triple).join("release")
        };
        dir.join(platforms::cargo_file(triple, lib))
    }
}

/// Builds the cdylibs of the FMUs for `platforms`.
pub fn build(root: &Path, target: &Path, platforms: &[&Platform]) -> Result<Built, String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    if plain() {
        eprintln!(
            "packaging: {PLAIN_ENV}=1: building linux64 only, the plain way, against this \
             machine's glibc; the FMUs will NOT load on older Linux systems nor on Windows or \
             macOS (not for release)"
        );
        let mut command = Command::new(&cargo);
        command
            .current_dir(root)
            .args(["build", "--release", "--lib"]);
        for package in PACKAGES {
            command.args(["-p", package]);
        }
        let status = command
            .status()
            .map_err(|e| format!("cannot run cargo: {e}"))?;
        if !status.success() {
            return Err(format!("cargo build failed ({status})"));
        }
    } else {
        platforms::build(root, target, platforms, &PACKAGES, &zigbuild(root)?)?;
    }
    Ok(Built {
        target_dir: target.to_path_buf(),
        plain: plain(),
    })
}

/// The archived binary of `platform` for crate `lib`: linux64 stripped (`stripped` and `debug`
/// beside the FMU, see [`strip`]), win64 as linked, darwin64 its slices joined.
pub fn archived(
    built: &Built,
    platform: &Platform,
    lib: &str,
    stripped: &Path,
    debug: &Path,
) -> Result<Vec<u8>, String> {
    let read = |triple: &str| {
        let path = built.file(platform, triple, lib);
        std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))
    };
    match platform.folder {
        "linux64" => strip(&built.file(platform, LINUX, lib), stripped, debug),
        "darwin64" => {
            let slices: Result<Vec<_>, _> = platform.triples.iter().map(|t| read(t)).collect();
            crate::macho::universal(&slices?)
        }
        _ => read(platform.triples[0]),
    }
}

/// cargo-zigbuild, and the zig it uses: $CARGO_ZIGBUILD (zig from PATH), else the project's
/// .venv (scripts/python-env installs both from requirements.txt). Missing: a loud error.
fn zigbuild(root: &Path) -> Result<Zigbuild, String> {
    if let Some(path) = std::env::var_os("CARGO_ZIGBUILD") {
        return Ok(Zigbuild {
            tool: PathBuf::from(path),
            zig: None,
        });
    }
    let venv = root.join(".venv").join("bin");
    let (tool, python) = (venv.join("cargo-zigbuild"), venv.join("python"));
    if tool.is_file() && python.is_file() {
        let zig = Some(zig_of(&python)?);
        return Ok(Zigbuild { tool, zig });
    }
    Err(format!(
        "{} not found: the portable build needs cargo-zigbuild and zig, pinned in \
         requirements.txt; run ./scripts/python-env (or set CARGO_ZIGBUILD to a cargo-zigbuild \
         with zig on PATH; {PLAIN_ENV}=1 builds a non-portable linux64 developer FMU instead)",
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

/// An FMI 2.0 platform folder and the file name its binaries have.
pub fn file_name(platform: &str, identifier: &str) -> Result<String, String> {
    let extension = match platforms::platform(platform)?.folder {
        "linux64" => "so",
        "win64" => "dll",
        _ => "dylib",
    };
    Ok(format!("{identifier}.{extension}"))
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
    platforms::platform(platform).map_err(|e| format!("{what}: {e}"))?;
    let kind = FileKind::parse(binary).map_err(|e| format!("{what}: not a binary: {e}"))?;
    let expected = match platform {
        "linux64" => FileKind::Elf64,
        "win64" => FileKind::Pe64,
        _ => FileKind::MachOFat32,
    };
    if kind != expected {
        return Err(format!(
            "{what}: a {kind:?} file cannot go into binaries/{platform} (a {} can)",
            match platform {
                "linux64" => "64-bit ELF shared object",
                "win64" => "64-bit PE DLL",
                _ => "universal Mach-O dylib with an x86_64 and an arm64 slice (lipo -create)",
            }
        ));
    }
    match platform {
        "darwin64" => check_universal(binary, guid, what),
        _ => check_thin(binary, guid, what, baseline),
    }
}

/// One linux64 or win64 binary, or one darwin64 slice.
fn check_thin(binary: &[u8], guid: &str, what: &str, baseline: bool) -> Result<(), String> {
    let file = object::File::parse(binary).map_err(|e| format!("{what}: not a binary: {e}"))?;
    if file.architecture() != object::Architecture::X86_64
        && file.architecture() != object::Architecture::Aarch64
    {
        return Err(format!("{what}: built for {:?}", file.architecture()));
    }
    exports_exactly_fmi2(&file, what)?;
    if !binary.windows(guid.len()).any(|w| w == guid.as_bytes()) {
        return Err(format!(
            "{what}: does not contain guid {guid}: it was built from other sources than this \
             model description"
        ));
    }
    match file.format() {
        BinaryFormat::Elf => check_glibc(binary, what, baseline),
        BinaryFormat::Pe => check_dlls(&file, what),
        _ => check_dylibs(binary, what),
    }
}

/// The defined, global function names a binary exports, without Mach-O's leading `_`.
fn exports(file: &object::File, what: &str) -> Result<Vec<String>, String> {
    Ok(match file.format() {
        // The dynamic symbols defined here (an ELF's exports() includes only those too).
        BinaryFormat::Elf => file
            .dynamic_symbols()
            .filter(|s| s.is_definition() && s.is_global())
            .filter_map(|s| s.name().ok().map(str::to_string))
            .collect(),
        format => file
            .exports()
            .map_err(|e| format!("{what}: cannot read its exports: {e}"))?
            .iter()
            .map(|e| String::from_utf8_lossy(e.name()).into_owned())
            .map(|name| match (format, name.strip_prefix('_')) {
                (BinaryFormat::MachO, Some(bare)) => bare.to_string(),
                _ => name,
            })
            .collect(),
    })
}

/// The 34 fmi2 functions, each once, and nothing else (no Rust internals).
fn exports_exactly_fmi2(file: &object::File, what: &str) -> Result<(), String> {
    let exported = exports(file, what)?;
    let missing: Vec<&str> = FUNCTIONS
        .iter()
        .copied()
        .filter(|f| !exported.iter().any(|e| e == f))
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "{what}: does not export {} of the 34 fmi2 functions: {}",
            missing.len(),
            missing.join(", ")
        ));
    }
    let extra: Vec<&str> = exported
        .iter()
        .map(String::as_str)
        .filter(|e| !FUNCTIONS.contains(e))
        .collect();
    if !extra.is_empty() {
        return Err(format!(
            "{what}: exports {} symbols besides the 34 fmi2 functions, such as {} (an export \
             list that did not reach the linker)",
            extra.len(),
            extra[..extra.len().min(3)].join(", ")
        ));
    }
    Ok(())
}

/// No symbol version past the glibc baseline.
fn check_glibc(binary: &[u8], what: &str, baseline: bool) -> Result<(), String> {
    let too_new = too_new(&version_needs(binary).map_err(|e| format!("{what}: {e}"))?);
    if too_new.is_empty() {
        return Ok(());
    }
    let message = format!(
        "{what}: needs {}, newer than the baseline glibc {GLIBC} (manylinux2014)",
        too_new.join(", ")
    );
    if baseline {
        return Err(message);
    }
    eprintln!("packaging: WARNING: {message}: this FMU is NOT portable");
    Ok(())
}

/// The DLLs a win64 binary imports: Windows' own only.
fn check_dlls(file: &object::File, what: &str) -> Result<(), String> {
    let imports = file
        .imports()
        .map_err(|e| format!("{what}: cannot read its imports: {e}"))?;
    let mut foreign: Vec<String> = imports
        .iter()
        .map(|i| String::from_utf8_lossy(i.library()).to_ascii_lowercase())
        .filter(|dll| !WINDOWS_DLLS.contains(&dll.as_str()) && !dll.starts_with(UCRT_API_SETS))
        .collect();
    foreign.dedup();
    if foreign.is_empty() {
        return Ok(());
    }
    Err(format!(
        "{what}: imports {}, which Windows does not ship (link the C runtime statically: \
         -C target-feature=+crt-static)",
        foreign.join(", ")
    ))
}

/// The libraries a darwin64 slice loads (libSystem only), and on arm64 the ad-hoc code
/// signature without which Apple Silicon refuses to map the code.
fn check_dylibs(binary: &[u8], what: &str) -> Result<(), String> {
    let file = MachOFile64::<Endianness>::parse(binary).map_err(|e| format!("{what}: {e}"))?;
    let endian = file.endian();
    let (mut loaded, mut signed) = (Vec::new(), false);
    let mut commands = file.macho_load_commands().map_err(|e| e.to_string())?;
    while let Some(command) = commands.next().map_err(|e| e.to_string())? {
        signed |= command.cmd() == macho::LC_CODE_SIGNATURE;
        if let Some(dylib) = command.dylib().map_err(|e| e.to_string())? {
            let name = command
                .string(endian, dylib.dylib.name)
                .map_err(|e| e.to_string())?;
            loaded.push(String::from_utf8_lossy(name).into_owned());
        }
    }
    loaded.retain(|l| l != LIBSYSTEM);
    if !loaded.is_empty() {
        return Err(format!(
            "{what}: loads {} besides {LIBSYSTEM}",
            loaded.join(", ")
        ));
    }
    if file.architecture() == object::Architecture::Aarch64 && !signed {
        return Err(format!(
            "{what}: its arm64 slice has no code signature (macOS on Apple Silicon refuses \
             unsigned code; ld64 signs ad hoc)"
        ));
    }
    Ok(())
}

/// A darwin64 binary: universal, an x86_64 and an arm64 slice, each checked.
fn check_universal(binary: &[u8], guid: &str, what: &str) -> Result<(), String> {
    let fat = MachOFatFile32::parse(binary).map_err(|e| format!("{what}: {e}"))?;
    let mut cpus = Vec::new();
    for arch in fat.arches() {
        let slice = arch.data(binary).map_err(|e| format!("{what}: {e}"))?;
        let name = match arch.cputype() {
            macho::CPU_TYPE_X86_64 => "x86_64",
            macho::CPU_TYPE_ARM64 => "arm64",
            other => return Err(format!("{what}: a slice for CPU type {other:#x}")),
        };
        check_thin(slice, guid, &format!("{what} ({name})"), true)?;
        cpus.push(name);
    }
    cpus.sort_unstable();
    if cpus != ["arm64", "x86_64"] {
        return Err(format!(
            "{what}: holds {cpus:?}; binaries/darwin64 needs one x86_64 and one arm64 slice, so \
             that Intel and Apple Silicon Macs load it"
        ));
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
        // An ELF executable in linux64 is refused too. Which check refuses it depends on the
        // build: a plain one exports no fmi2 function, but an AddressSanitizer build
        // (scripts/asan) exports every symbol of the executable, the fmi2 functions linked in
        // from the crane's library included, and is then refused for the rest. (The checks
        // on real archives and their refusals are tested in test_portable.py.)
        let err = check(&this, "linux64", "x", "this test", true).unwrap_err();
        assert!(
            err.contains("does not export 34 of the 34 fmi2")
                || err.contains("besides the 34 fmi2 functions"),
            "{err}"
        );
    }
}
