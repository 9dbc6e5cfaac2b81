//! What an FMU's linker must be told on the platforms where rustc's own export list does not
//! reach it. A cdylib exports its `#[no_mangle]` functions through a list rustc hands the
//! linker (a version script on Linux, a `.def` file on Windows, `-exported_symbols_list` on
//! macOS). zig, which links the win64 binaries, refuses rustc's `-Wl,list.def` (cargo-zigbuild
//! drops it), so the DLL would export every Rust item (~3 900 symbols); given as an input file,
//! zig reads a `.def` file. Apple's install name would be the build directory's path: an FMU's
//! is relative (`@rpath/<modelIdentifier>.dylib`), as the archive names the file.

use std::fmt::Write;
use std::path::Path;

/// The module-definition file of `identifier`'s DLL: exactly the 34 fmi2 functions.
pub fn windows_def(identifier: &str) -> String {
    let mut def = format!("LIBRARY {identifier}.dll\nEXPORTS\n");
    for function in fmi2::FUNCTIONS {
        writeln!(def, "    {function}").unwrap();
    }
    def
}

/// Cargo instructions for the cdylib of `identifier` built for the target cargo names in the
/// build script's environment; `out` is `$OUT_DIR` (the `.def` file is written there).
pub fn cdylib_link_args(identifier: &str, out: &Path) -> Vec<String> {
    let var = |name: &str| std::env::var(name).unwrap_or_default();
    let (os, env) = (var("CARGO_CFG_TARGET_OS"), var("CARGO_CFG_TARGET_ENV"));
    let mut args = Vec::new();
    if os == "windows" && env == "gnu" {
        let def = out.join("exports.def");
        std::fs::write(&def, windows_def(identifier))
            .unwrap_or_else(|e| panic!("{}: {e}", def.display()));
        // An input file to the linker driver (zig cc, MinGW gcc), as a `.def` is on their
        // command lines; MSVC's link.exe gets rustc's own `/DEF:` and needs nothing.
        args.push(def.display().to_string());
    }
    if var("CARGO_CFG_TARGET_VENDOR") == "apple" {
        // Two words, as both ld64 (rust-lld's darwin flavour) and clang's driver take them.
        args.push("-install_name".to_string());
        args.push(format!("@rpath/{identifier}.dylib"));
    }
    args
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_def_file_exports_the_34_functions_and_nothing_else() {
        let def = windows_def("GantryCrane");
        let lines: Vec<&str> = def.lines().collect();
        assert_eq!(lines[..2], ["LIBRARY GantryCrane.dll", "EXPORTS"]);
        let names: Vec<&str> = lines[2..].iter().map(|l| l.trim()).collect();
        assert_eq!(names, fmi2::FUNCTIONS);
    }
}
