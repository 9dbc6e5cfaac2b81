//! The guid of a build: FNV-1a over the model description, the crate version and every file
//! the binary is built from, formatted as a UUID. Masters cache unpacked FMUs by guid, and the
//! FMU-state bytes may change with any change of the code, so every different build has its
//! own guid and the same sources always give the same one.

use std::path::{Path, PathBuf};

use fmi2::checksum::{fnv1a_from as fnv1a, FNV_BASIS as BASIS};

/// The files below `path` (or `path` itself), in path order.
fn walk(path: &Path, files: &mut Vec<PathBuf>) -> Result<(), String> {
    if path.is_dir() {
        let mut entries = std::fs::read_dir(path)
            .map_err(|e| format!("{}: {e}", path.display()))?
            .map(|e| e.map(|e| e.path()).map_err(|e| e.to_string()))
            .collect::<Result<Vec<_>, _>>()?;
        entries.sort();
        for entry in entries {
            walk(&entry, files)?;
        }
    } else if path.is_file() {
        files.push(path.to_path_buf());
    } else {
        return Err(format!("{}: no such file or directory", path.display()));
    }
    Ok(())
}

/// The relative path and content hash of every file of `inputs` (directories walked, relative
/// to `dir`), in order: what the guid covers besides the model description and the version.
pub fn inputs_digest(dir: &Path, inputs: &[String]) -> Result<Vec<u8>, String> {
    let mut digest = Vec::new();
    for input in inputs {
        let mut files = Vec::new();
        walk(&dir.join(input), &mut files)?;
        for file in files {
            let content = std::fs::read(&file).map_err(|e| format!("{}: {e}", file.display()))?;
            let relative = file.strip_prefix(dir).unwrap_or(&file);
            // '/' on every system: a Windows or macOS build of one commit has the same guid.
            digest.extend_from_slice(relative.to_string_lossy().replace('\\', "/").as_bytes());
            digest.push(0);
            digest.extend_from_slice(&fnv1a(BASIS, &content).to_le_bytes());
        }
    }
    Ok(digest)
}

/// A guid from the model description's text (which carries the placeholder, never a guid),
/// the crate version and the digest of the other build inputs.
pub fn guid(text: &str, version: &str, inputs: &[u8]) -> String {
    let mut content = format!("{text}\0{version}\0").into_bytes();
    content.extend_from_slice(inputs);
    let a = fnv1a(BASIS, &content);
    let b = fnv1a(0x6c62_272e_07bb_0142, &content);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    use super::guid;

    #[test]
    fn the_guid_changes_with_the_content_the_version_and_the_code() {
        let code = vec![7u8; 16];
        let a = guid("<xml/>", "0.1.0", &code);
        assert_eq!(a, guid("<xml/>", "0.1.0", &code));
        assert_ne!(a, guid("<xml/>", "0.1.1", &code));
        assert_ne!(a, guid("<xml />", "0.1.0", &code));
        let mut other_code = code.clone();
        other_code[0] ^= 1;
        assert_ne!(a, guid("<xml/>", "0.1.0", &other_code));
        assert_eq!(a.len(), 38);
        assert!(a.starts_with('{') && a.ends_with('}'));
    }
}
