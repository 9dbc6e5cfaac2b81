//! The one build recipe of the workspace's FMUs. Each FMU crate keeps its variables in its own
//! `modelDescription/modelDescription.xml` (the one source of names, value references, types,
//! start values, ranges and units) and declares in its manifest what its guid covers:
//!
//! ```toml
//! [package.metadata.fmi2]
//! guid-inputs = ["src", "build.rs", "Cargo.toml", "../fmi2/src", "../Cargo.lock"]
//! ```
//!
//! - An FMU crate's `build.rs` calls [`fmu_table`]: the file is read and checked
//!   ([`rules::check`]), and the variable table, the model's facts (name, identifier, default
//!   experiment, capability flags), the guid and the model description with the guid filled in
//!   are written to `$OUT_DIR` ([`table`]).
//! - A model crate's `build.rs` calls [`model_constants`]: a constant per variable for its
//!   name, start value, min and max ([`constants`]), so that the model never spells a name or a
//!   range of its own.
//! - The packaging tool reads the same [`Fmu`] for the archive's model description and
//!   documentation, without linking the FMU crates (each exports the same C symbols).

use std::path::{Path, PathBuf};

pub mod constants;
pub mod description;
pub mod documentation;
pub mod guid;
mod identifiers;
pub mod link;
pub mod osp;
pub mod rules;
pub mod table;

pub use description::{ModelDescription, ScalarVariable};
pub use identifiers::{constant, variant};

/// The model description's guid before the build fills it in.
pub const GUID_PLACEHOLDER: &str = "@GUID@";

/// Where an FMU crate keeps its model description, relative to its manifest.
pub const SOURCE: &str = "modelDescription/modelDescription.xml";

/// One FMU crate: its model description and what its guid covers.
pub struct Fmu {
    pub dir: PathBuf,
    pub version: String,
    pub guid_inputs: Vec<String>,
    /// The file as written, with [`GUID_PLACEHOLDER`].
    pub text: String,
    pub description: ModelDescription,
}

impl Fmu {
    /// The FMU crate whose `Cargo.toml` is in `dir`; its model description must pass
    /// [`rules::check`].
    pub fn at(dir: &Path) -> Result<Self, String> {
        let manifest_path = dir.join("Cargo.toml");
        let manifest: toml::Table = std::fs::read_to_string(&manifest_path)
            .map_err(|e| format!("{}: {e}", manifest_path.display()))?
            .parse()
            .map_err(|e| format!("{}: {e}", manifest_path.display()))?;
        let package = manifest.get("package").and_then(toml::Value::as_table);
        let version = package
            .and_then(|p| p.get("version"))
            .and_then(toml::Value::as_str)
            .ok_or(format!("{}: no package.version", manifest_path.display()))?
            .to_string();
        let guid_inputs = package
            .and_then(|p| p.get("metadata"))
            .and_then(|m| m.get("fmi2"))
            .and_then(|f| f.get("guid-inputs"))
            .and_then(toml::Value::as_array)
            .ok_or(format!(
                "{}: no package.metadata.fmi2.guid-inputs (the files the guid covers)",
                manifest_path.display()
            ))?
            .iter()
            .map(|v| v.as_str().map(str::to_string))
            .collect::<Option<Vec<_>>>()
            .ok_or("guid-inputs must be paths")?;
        let source = dir.join(SOURCE);
        let text =
            std::fs::read_to_string(&source).map_err(|e| format!("{}: {e}", source.display()))?;
        let description =
            checked(&text).map_err(|e| format!("{} is inconsistent: {e}", source.display()))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            version,
            guid_inputs,
            text,
            description,
        })
    }

    /// The guid of a build from these sources.
    pub fn guid(&self) -> Result<String, String> {
        let inputs = guid::inputs_digest(&self.dir, &self.guid_inputs)?;
        Ok(guid::guid(&self.text, &self.version, &inputs))
    }

    /// The model description as the archive carries it: with this build's guid.
    pub fn model_description(&self) -> Result<String, String> {
        Ok(self.text.replacen(
            &format!("guid=\"{GUID_PLACEHOLDER}\""),
            &format!("guid=\"{}\"", self.guid()?),
            1,
        ))
    }

    /// The modelIdentifier (the binary's name).
    pub fn model_identifier(&self) -> &str {
        &self.description.cosim["modelIdentifier"]
    }

    /// The OSP interface description beside the model description, if the crate has one:
    /// its file name (`<modelName>_OspModelDescription.xml`, where libcosim looks for it
    /// beside the FMU) and text, checked against the model description.
    pub fn osp_description(&self) -> Result<Option<(String, String)>, String> {
        let name = format!(
            "{}_OspModelDescription.xml",
            self.description.root["modelName"]
        );
        let path = self.dir.join("modelDescription").join(&name);
        if !path.exists() {
            return Ok(None);
        }
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let groups = osp::parse(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        osp::check(&groups, &self.description).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(Some((name, text)))
    }
}

/// Reads and checks a model description's text.
pub fn checked(text: &str) -> Result<ModelDescription, String> {
    let description = description::parse(text)?;
    rules::check(&description)?;
    Ok(description)
}

/// For an FMU crate's `build.rs`: writes `$OUT_DIR/fmu_table.rs` (to `include!` in the
/// crate) and `$OUT_DIR/modelDescription.xml` (with the guid). A broken file stops the build
/// with the reason.
pub fn fmu_table() {
    let dir = manifest_dir();
    let fmu = Fmu::at(&dir).unwrap_or_else(|e| fail(&e));
    println!("cargo:rerun-if-changed={SOURCE}");
    for input in &fmu.guid_inputs {
        println!("cargo:rerun-if-changed={input}");
    }
    let out = out_dir();
    let xml = out.join("modelDescription.xml");
    let described = fmu.model_description().unwrap_or_else(|e| fail(&e));
    write(&xml, &described);
    let guid = fmu.guid().unwrap_or_else(|e| fail(&e));
    write(
        &out.join("fmu_table.rs"),
        &table::generate(&fmu.description, &guid, &xml),
    );
    for arg in link::cdylib_link_args(fmu.model_identifier(), &out) {
        println!("cargo:rustc-cdylib-link-arg={arg}");
    }
}

/// For a model crate's `build.rs`: writes `$OUT_DIR/constants.rs` from the model description
/// at `source` (relative to the crate), to `include!` in the crate.
pub fn model_constants(source: &str) {
    let path = manifest_dir().join(source);
    println!("cargo:rerun-if-changed={source}");
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
    let description = checked(&text)
        .unwrap_or_else(|e| fail(&format!("{} is inconsistent: {e}", path.display())));
    write(
        &out_dir().join("constants.rs"),
        &constants::generate(&description, source),
    );
}

fn manifest_dir() -> PathBuf {
    PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"))
}

fn out_dir() -> PathBuf {
    PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"))
}

fn write(path: &Path, text: &str) {
    std::fs::write(path, text).unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
}

fn fail(message: &str) -> ! {
    // A build script's panic message is what cargo shows: make it the whole story.
    panic!("\n\n{message}\n\n");
}
