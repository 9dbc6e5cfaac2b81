//! `cargo run --release -p packaging`: builds the release cdylibs (portable: linked by
//! cargo-zigbuild against glibc 2.17, see binary.rs), strips them (debug info split
//! off beside the FMU) and writes `target/fmu/GantryCrane.fmu` (modelDescription.xml with this
//! build's guid, binaries/linux64/GantryCrane.so, documentation/index.html) and, beside it,
//! `target/fmu/CraneDriveController.fmu` (the drive controller) and
//! `target/fmu/CraneDriveTrain.fmu` (the drive trains), same layout. Only the crane's path is
//! printed on stdout (scripts rely on it); the others go to stderr.
//! `--binary GantryCrane:win64=FILE` (or darwin64, linux64; CraneDriveController and
//! CraneDriveTrain too) adds a
//! binary built elsewhere, checked first; `--out DIR` writes the archives there instead.
//! `cargo run -p packaging -- --variable-table` prints the variable table for README.md.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fmi2_build::documentation;
use fmi2_build::Fmu;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

mod about;
mod binary;

fn main() -> ExitCode {
    // `--variable-table`: print the Markdown variable table (README.md holds a copy).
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
    let Options { extra, out } = options(std::env::args().skip(1))?;
    let root = workspace();
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let built = binary::build(&root, &target)?;
    let out_dir = out.unwrap_or_else(|| target.join("fmu"));
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;

    let crane = Archive::of(&Fmu::at(&root)?, about::gantry_crane)?;
    let fmu = out_dir.join("GantryCrane.fmu");
    package(&crane, &built.join("libgantry_crane.so"), &extra, &fmu)?;

    let controller = Archive::of(
        &Fmu::at(&root.join("controller/fmu"))?,
        about::crane_drive_controller,
    )?;
    let path = out_dir.join("CraneDriveController.fmu");
    package(
        &controller,
        &built.join("libcrane_drive_controller_fmu.so"),
        &extra,
        &path,
    )?;

    let drive_train = Archive::of(
        &Fmu::at(&root.join("drivetrain/fmu"))?,
        about::crane_drive_train,
    )?;
    let path = out_dir.join("CraneDriveTrain.fmu");
    package(
        &drive_train,
        &built.join("libcrane_drive_train_fmu.so"),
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

/// The modelIdentifiers of the FMUs this tool writes.
const IDENTIFIERS: [&str; 3] = ["GantryCrane", "CraneDriveController", "CraneDriveTrain"];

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
        if !IDENTIFIERS.contains(&identifier) {
            return Err(format!(
                "--binary {spec}: no FMU {identifier:?} ({})",
                IDENTIFIERS.join(", ")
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
    let so = binary::file_name("linux64", &archive.identifier)?;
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
        &archive.guid,
        &library.display().to_string(),
        !binary::plain(),
    )?;
    for e in extra.iter().filter(|e| e.identifier == archive.identifier) {
        let data = std::fs::read(&e.file).map_err(|err| format!("{}: {err}", e.file.display()))?;
        binary::check(
            &data,
            &e.platform,
            &archive.guid,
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
            documentation: documentation::html_page(&fmu.description, &about(fmu, &guid)),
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
