//! `cargo run --release -p packaging`: builds the release cdylibs of the three FMUs for every
//! platform (platforms.rs: linux64 linked by zig against glibc 2.17, win64 by zig against the
//! UCRT, darwin64 a universal x86_64 + arm64 file linked by rust-lld), strips the linux64 ones
//! (debug info split off beside the FMU), checks every binary (binary.rs) and writes
//! `target/fmu/GantryCrane.fmu` (modelDescription.xml with this build's guid,
//! binaries/{linux64,win64,darwin64}/GantryCrane.{so,dll,dylib}, documentation/index.html)
//! and, beside it, `target/fmu/CraneDriveController.fmu` (the drive controller) and
//! `target/fmu/CraneDriveTrain.fmu` (the drive trains), same layout. Only the crane's path is
//! printed on stdout (scripts rely on it); the others go to stderr.
//! `--platforms linux64,win64` (or `GANTRY_CRANE_PLATFORMS=...`) builds only those (a
//! developer's quicker build, the test suite's first tier);
//! `--binary GantryCrane:win64=FILE` (or darwin64, linux64; CraneDriveController and
//! CraneDriveTrain too) puts a binary built elsewhere (say by MSVC) in place of the one built
//! here, checked first; `--out DIR` writes the archives there instead.
//! `cargo run -p packaging -- --variable-table` prints the variable table of docs/interface.md.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fmi2_build::documentation;
use fmi2_build::Fmu;
use platforms::Platform;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

mod about;
mod binary;
mod macho;
mod platforms;

fn main() -> ExitCode {
    // `--variable-table`: print the Markdown variable table (docs/interface.md holds a copy).
    if std::env::args().any(|a| a == "--variable-table") {
        return match Fmu::at(&workspace()) {
            Ok(fmu) => {
                print!("{}", documentation::markdown_table(&fmu.description));
                ExitCode::SUCCESS
            }
            Err(message) => {
                eprintln!("packaging failed: {message}");
                ExitCode::FAILURE
            }
        };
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

/// The workspace's root (the GantryCrane crate).
fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("packaging/ is inside the workspace")
        .to_path_buf()
}

fn run() -> Result<PathBuf, String> {
    let Options {
        extra,
        out,
        platforms,
    } = options(std::env::args().skip(1))?;
    let root = workspace();
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let built = binary::build(&root, &target, &platforms)?;
    let out_dir = out.unwrap_or_else(|| target.join("fmu"));
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let mut crane = None;
    for (identifier, dir, lib) in FMUS {
        let archive = Archive::of(&Fmu::at(&root.join(dir))?, about::of(identifier))?;
        let fmu = out_dir.join(format!("{identifier}.fmu"));
        let binaries = archived_binaries(&archive, &built, &platforms, lib, &extra, &out_dir)?;
        package(&archive, &binaries, &fmu)?;
        crane.get_or_insert(fmu);
    }
    crane.ok_or_else(|| "no FMU".to_string())
}

/// Each FMU: its modelIdentifier, its crate's folder and the crate's library name.
const FMUS: [(&str, &str, &str); 3] = [
    ("GantryCrane", ".", "gantry_crane"),
    (
        "CraneDriveController",
        "controller/fmu",
        "crane_drive_controller_fmu",
    ),
    ("CraneDriveTrain", "drivetrain/fmu", "crane_drive_train_fmu"),
];

/// A binary built elsewhere: `--binary IDENTIFIER:PLATFORM=FILE`.
struct Extra {
    identifier: String,
    platform: String,
    file: PathBuf,
}

/// The platforms to build when neither this nor `--platforms` says: all (the test suite's
/// first tier sets linux64, scripts/test).
const PLATFORMS_ENV: &str = "GANTRY_CRANE_PLATFORMS";

fn parse_platforms(list: &str) -> Result<Vec<&'static Platform>, String> {
    list.split(',').map(platforms::platform).collect()
}

/// The command line: `--binary IDENTIFIER:PLATFORM=FILE` (repeated), `--out DIR` (instead of
/// target/fmu), `--platforms LIST` (comma-separated folders; all of them unless given).
struct Options {
    extra: Vec<Extra>,
    out: Option<PathBuf>,
    platforms: Vec<&'static Platform>,
}

fn options(args: impl Iterator<Item = String>) -> Result<Options, String> {
    let mut extra = Vec::new();
    let mut out = None;
    // $GANTRY_CRANE_PLATFORMS, else all; --platforms overrides both.
    let mut platforms: Vec<&Platform> = match std::env::var(PLATFORMS_ENV) {
        Ok(list) if !list.is_empty() => {
            parse_platforms(&list).map_err(|e| format!("{PLATFORMS_ENV}={list}: {e}"))?
        }
        _ => platforms::PLATFORMS.iter().collect(),
    };
    let mut args = args.peekable();
    while let Some(arg) = args.next() {
        if arg == "--out" {
            out = Some(PathBuf::from(args.next().ok_or("--out needs a directory")?));
            continue;
        }
        if arg == "--platforms" {
            let list = args
                .next()
                .ok_or("--platforms needs a list (linux64,win64,darwin64)")?;
            platforms = list
                .split(',')
                .map(platforms::platform)
                .collect::<Result<_, _>>()
                .map_err(|e| format!("--platforms {list}: {e}"))?;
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
                     --platforms LIST, --variable-table)"
                ))
            }
        };
        let (name, file) = spec
            .split_once('=')
            .ok_or_else(|| format!("--binary {spec}: expected IDENTIFIER:PLATFORM=FILE"))?;
        let (identifier, platform) = name
            .split_once(':')
            .ok_or_else(|| format!("--binary {spec}: expected IDENTIFIER:PLATFORM=FILE"))?;
        if !FMUS.iter().any(|(id, _, _)| *id == identifier) {
            let known: Vec<&str> = FMUS.iter().map(|(id, _, _)| *id).collect();
            return Err(format!(
                "--binary {spec}: no FMU {identifier:?} ({})",
                known.join(", ")
            ));
        }
        binary::file_name(platform, identifier).map_err(|e| format!("--binary {spec}: {e}"))?;
        extra.push(Extra {
            identifier: identifier.to_string(),
            platform: platform.to_string(),
            file: PathBuf::from(file),
        });
    }
    if binary::plain() {
        // The plain build is this machine's linux64 only.
        platforms.retain(|p| p.folder == "linux64");
    }
    Ok(Options {
        extra,
        out,
        platforms,
    })
}

/// The binaries of one archive, by platform folder: those built here (linux64 stripped, its
/// stripped copy and debug info left beside the FMU), replaced by any given with `--binary`,
/// every one checked.
fn archived_binaries(
    archive: &Archive,
    built: &binary::Built,
    platforms: &[&Platform],
    lib: &str,
    extra: &[Extra],
    out_dir: &Path,
) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut binaries = Vec::new();
    for platform in platforms {
        let name = binary::file_name(platform.folder, &archive.identifier)?;
        let (stripped, debug) = (out_dir.join(&name), out_dir.join(format!("{name}.debug")));
        let data = binary::archived(built, platform, lib, &stripped, &debug)?;
        let what = format!("{} ({}, built here)", name, platform.folder);
        let baseline = !(binary::plain() && platform.folder == "linux64");
        binary::check(&data, platform.folder, &archive.guid, &what, baseline)?;
        binaries.push((platform.folder.to_string(), data));
    }
    for e in extra.iter().filter(|e| e.identifier == archive.identifier) {
        let data = std::fs::read(&e.file).map_err(|err| format!("{}: {err}", e.file.display()))?;
        let what = e.file.display().to_string();
        binary::check(&data, &e.platform, &archive.guid, &what, true)?;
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
    Ok(binaries)
}

/// Writes the archive `fmu` with `binaries`, and libcosim's copy of its OSP description.
fn package(archive: &Archive, binaries: &[(String, Vec<u8>)], fmu: &Path) -> Result<(), String> {
    let out_dir = fmu.parent().ok_or("the FMU has no directory")?;
    write_fmu(archive, binaries, fmu)?;
    if let Some((name, text)) = &archive.osp {
        // libcosim reads <modelName>_OspModelDescription.xml beside the FMU.
        let path = out_dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    eprintln!("packaging: wrote {} (guid {})", fmu.display(), archive.guid);
    Ok(())
}

/// What goes into one FMU archive besides its binary.
struct Archive {
    identifier: String,
    guid: String,
    model_description: String,
    documentation: String,
    /// The OSP interface description (file name, text), written beside the FMU and into it.
    osp: Option<(String, String)>,
}

impl Archive {
    /// The archive of the FMU crate `fmu`, its documentation's prose from `about(guid)`.
    fn of(fmu: &Fmu, about: fn(&Fmu, &str) -> String) -> Result<Self, String> {
        let guid = fmu.guid()?;
        Ok(Self {
            identifier: fmu.model_identifier().to_string(),
            documentation: documentation::html_page(
                &fmu.description,
                &(about(fmu, &guid) + about::SYSTEMS),
            ),
            model_description: fmu.model_description()?,
            osp: fmu.osp_description()?,
            guid,
        })
    }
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
                binary::file_name(platform, &archive.identifier)?
            ),
            options.unix_permissions(0o755),
        )?;
        zip.write_all(binary)?;
    }
    zip.start_file("documentation/index.html", options)?;
    zip.write_all(archive.documentation.as_bytes())?;
    if let Some((_, text)) = &archive.osp {
        // FMI 2.0's extra/ folder, under the reverse domain of the specification's owner.
        zip.start_file(
            "extra/com.open-simulation-platform/OspModelDescription.xml",
            options,
        )?;
        zip.write_all(text.as_bytes())?;
    }
    zip.finish()?;
    Ok(())
}
