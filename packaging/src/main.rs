//! `cargo run --release -p packaging`: builds the release cdylibs (portable: linked by
//! cargo-zigbuild against glibc 2.17, see binary.rs), strips them (debug info split
//! off beside the FMU) and writes `target/fmu/GantryCrane.fmu` (modelDescription.xml with this
//! build's guid, binaries/linux64/GantryCrane.so, documentation/index.html) and, beside it,
//! `target/fmu/CraneDriveController.fmu` (the drive controller, same layout). Only the crane's
//! path is printed on stdout (scripts rely on it); the controller's goes to stderr.
//! `--binary GantryCrane:win64=FILE` (or darwin64, linux64; CraneDriveController too) adds a
//! binary built elsewhere, checked first; `--out DIR` writes the archives there instead.
//! `cargo run -p packaging -- --variable-table` prints the variable table for README.md.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use gantry_crane::fmi::{Causality, VarType, GUID, MODEL_DESCRIPTION, VARIABLES};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

mod binary;
mod controller;

fn main() -> ExitCode {
    // `--variable-table`: print the Markdown variable table (README.md holds a copy).
    if std::env::args().any(|a| a == "--variable-table") {
        print!("{}", gantry_crane::fmi::table::markdown_table());
        return ExitCode::SUCCESS;
    }
    match run() {
        Ok(path) => {
            println!("{}", path.display());
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("packaging failed: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<PathBuf, String> {
    let Options { extra, out } = options(std::env::args().skip(1))?;
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .ok_or("packaging/ has no parent")?
        .to_path_buf();
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let built = binary::build(&root, &target)?;
    let out_dir = out.unwrap_or_else(|| target.join("fmu"));
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;

    let crane = Archive {
        identifier: "GantryCrane",
        guid: GUID,
        model_description: MODEL_DESCRIPTION.to_string(),
        documentation: documentation(),
    };
    let fmu = out_dir.join("GantryCrane.fmu");
    package(&crane, &built.join("libgantry_crane.so"), &extra, &fmu)?;

    let controller = Archive {
        identifier: "CraneDriveController",
        guid: crane_drive_controller::GUID,
        model_description: crane_drive_controller::model_description(),
        documentation: controller::documentation(),
    };
    let path = out_dir.join("CraneDriveController.fmu");
    package(
        &controller,
        &built.join("libcrane_drive_controller_fmu.so"),
        &extra,
        &path,
    )?;
    Ok(fmu)
}

/// A binary built elsewhere: `--binary IDENTIFIER:PLATFORM=FILE`.
struct Extra {
    identifier: String,
    platform: String,
    file: PathBuf,
}

/// The command line: `--binary IDENTIFIER:PLATFORM=FILE` (repeated), `--out DIR` (instead of
/// target/fmu).
struct Options {
    extra: Vec<Extra>,
    out: Option<PathBuf>,
}

fn options(args: impl Iterator<Item = String>) -> Result<Options, String> {
    let mut extra = Vec::new();
    let mut out = None;
    let mut args = args.peekable();
    while let Some(arg) = args.next() {
        if arg == "--out" {
            out = Some(PathBuf::from(args.next().ok_or("--out needs a directory")?));
            continue;
        }
        let spec = match arg.strip_prefix("--binary=") {
            Some(spec) => spec.to_string(),
            None if arg == "--binary" => args
                .next()
                .ok_or("--binary needs IDENTIFIER:PLATFORM=FILE")?,
            None => {
                return Err(format!(
                    "unknown argument {arg:?} (--binary IDENTIFIER:PLATFORM=FILE, --out DIR, \
                 --variable-table)"
                ))
            }
        };
        let (name, file) = spec
            .split_once('=')
            .ok_or_else(|| format!("--binary {spec}: expected IDENTIFIER:PLATFORM=FILE"))?;
        let (identifier, platform) = name
            .split_once(':')
            .ok_or_else(|| format!("--binary {spec}: expected IDENTIFIER:PLATFORM=FILE"))?;
        if identifier != "GantryCrane" && identifier != "CraneDriveController" {
            return Err(format!(
                "--binary {spec}: no FMU {identifier:?} (GantryCrane, CraneDriveController)"
            ));
        }
        binary::file_name(platform, identifier).map_err(|e| format!("--binary {spec}: {e}"))?;
        extra.push(Extra {
            identifier: identifier.to_string(),
            platform: platform.to_string(),
            file: PathBuf::from(file),
        });
    }
    Ok(Options { extra, out })
}

/// Strips and checks the binary built here, checks the binaries given for other platforms,
/// and writes the archive.
fn package(archive: &Archive, library: &Path, extra: &[Extra], fmu: &Path) -> Result<(), String> {
    let out_dir = fmu.parent().ok_or("the FMU has no directory")?;
    let so = binary::file_name("linux64", archive.identifier)?;
    // Beside the FMU: the archived binary as it is in the archive, and its debug info.
    let stripped = out_dir.join(&so);
    let debug = out_dir.join(format!("{so}.debug"));
    let mut binaries = vec![(
        "linux64".to_string(),
        binary::strip(library, &stripped, &debug)?,
    )];
    binary::check(
        &binaries[0].1,
        "linux64",
        archive.guid,
        &library.display().to_string(),
        !binary::plain(),
    )?;
    for e in extra.iter().filter(|e| e.identifier == archive.identifier) {
        let data = std::fs::read(&e.file).map_err(|err| format!("{}: {err}", e.file.display()))?;
        binary::check(
            &data,
            &e.platform,
            archive.guid,
            &e.file.display().to_string(),
            true,
        )?;
        eprintln!(
            "packaging: {}: binaries/{}/ from {}",
            archive.identifier,
            e.platform,
            e.file.display()
        );
        binaries.retain(|(platform, _)| *platform != e.platform);
        binaries.push((e.platform.clone(), data));
    }
    binaries.sort_by(|a, b| a.0.cmp(&b.0));
    write_fmu(archive, &binaries, fmu)?;
    eprintln!("packaging: wrote {} (guid {})", fmu.display(), archive.guid);
    Ok(())
}

/// What goes into one FMU archive besides its binary.
struct Archive {
    identifier: &'static str,
    guid: &'static str,
    model_description: String,
    documentation: String,
}

/// Writes the archive next to `fmu` and moves it into place.
fn write_fmu(archive: &Archive, binaries: &[(String, Vec<u8>)], fmu: &Path) -> Result<(), String> {
    let partial = fmu.with_extension("fmu.partial");
    write_archive(&partial, archive, binaries)
        .map_err(|e| format!("{}: {e}", partial.display()))?;
    std::fs::rename(&partial, fmu).map_err(|e| format!("{}: {e}", fmu.display()))
}

fn write_archive(
    path: &Path,
    archive: &Archive,
    binaries: &[(String, Vec<u8>)],
) -> Result<(), Box<dyn std::error::Error>> {
    let file = std::fs::File::create(path)?;
    let mut zip = ZipWriter::new(file);
    // A fixed timestamp: the same sources give the same archive.
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .compression_level(Some(9))
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(archive.model_description.as_bytes())?;
    for (platform, binary) in binaries {
        zip.start_file(
            format!(
                "binaries/{platform}/{}",
                binary::file_name(platform, archive.identifier)?
            ),
            options.unix_permissions(0o755),
        )?;
        zip.write_all(binary)?;
    }
    zip.start_file("documentation/index.html", options)?;
    zip.write_all(archive.documentation.as_bytes())?;
    zip.finish()?;
    Ok(())
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// documentation/index.html: what the model is, how it behaves as an FMU, every variable.
fn documentation() -> String {
    let mut rows = String::new();
    for v in &VARIABLES {
        let start = v
            .start
            .map_or(String::new(), gantry_crane::fmi::table::Start::text);
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.vr,
            type_name(v.ty),
            v.causality.name(),
            start,
            escape(v.unit.unwrap_or("")),
            escape(v.description)
        ));
    }
    let count = |c: Causality| VARIABLES.iter().filter(|v| v.causality == c).count();
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>GantryCrane FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}}</style></head><body>
<h1>GantryCrane</h1>
<p>FMI 2.0 Co-Simulation FMU of the nonlinear vibration of a moving gantry crane: a 3D
finite-element portal frame (top beam and two columns), a trolley travelling along the top
beam, a gantry travelling along the rails, and a hoisted payload swinging on its cable.
Outputs are in SI units, Z up, angles in rad. guid <code>{GUID}</code>.</p>
<h2>Use</h2>
<ul>
<li>{params} parameters (fixed: set them before <code>fmi2ExitInitializationMode</code>),
{calc} calculated parameters, {inputs} inputs (used when the matching mode is "input"),
{outputs} outputs.</li>
<li>Default experiment: 0 to 30 s, step 0.01 s. Any positive communication step is accepted
and split into internal steps of <code>solver.dt</code>. The model's t = 0 (the reference of
<code>trolley.tStart</code> and <code>gantry.tStart</code>) is the experiment's start time.
Communication points are checked against the FMU's time with a tolerance of
1e-9 s + 1e-9 |t|.</li>
<li>The model is built at <code>fmi2ExitInitializationMode</code>; invalid parameters are an
<code>fmi2Error</code> whose log message names the variable, and the instance stays in
initialization mode. Getters work in initialization mode.</li>
<li>A refused call (wrong state, unknown value reference, a value a variable cannot take, a
parameter set after initialization, a non-finite input, a wrong communication point, a
non-positive step) returns <code>fmi2Error</code>, logs why and changes nothing.</li>
<li>A failed <code>fmi2DoStep</code> returns <code>fmi2Error</code> and leaves the instance at
its last good state (retry, or restore an FMU state). <code>fmi2Discard</code> is never
returned by <code>fmi2DoStep</code>.</li>
<li>FMU states can be got, set, serialized and deserialized (also into another instance of the
same build); serialized states carry a magic, a format version, the guid and a checksum.</li>
<li>Errors are always logged (category <code>logStatusError</code>); <code>logStatusWarning</code>,
<code>logEvents</code> and <code>logCalls</code> follow <code>loggingOn</code> and
<code>fmi2SetDebugLogging</code>.</li>
</ul>
<h2>Variables</h2>
<table><tr><th>name</th><th>value reference</th><th>type</th><th>causality</th><th>start</th><th>unit</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        params = count(Causality::Parameter),
        calc = count(Causality::CalculatedParameter),
        inputs = count(Causality::Input),
        outputs = count(Causality::Output),
    )
}

fn type_name(t: VarType) -> &'static str {
    t.name()
}
