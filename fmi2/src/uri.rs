//! `resourceLocation` as masters really send it: `file:///abs`, `file:/abs`, `file:////abs`,
//! `file://localhost/abs`, percent-encoded, with or without a trailing slash, or nothing.

use std::path::PathBuf;

/// The resources folder named by a `file:` URI, or an error saying why it is not one.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))
        .ok_or_else(|| format!("resourceLocation {uri:?} is not a file: URI"))?;
    // Authority: `//localhost/` or `//` followed by the absolute path; any number of slashes
    // before the path collapses to one (Ecos and OMSimulator send four).
    let rest = match rest.strip_prefix("//localhost") {
        Some(r) if r.starts_with('/') => r,
        _ => rest,
    };
    let path = rest.trim_start_matches('/');
    if rest.len() == path.len() {
        return Err(format!("resourceLocation {uri:?} has no absolute path"));
    }
    let decoded = percent_decode(path)
        .ok_or_else(|| format!("resourceLocation {uri:?} has a bad percent-encoding"))?;
    let decoded = String::from_utf8(decoded)
        .map_err(|_| format!("resourceLocation {uri:?} is not UTF-8 once decoded"))?;
    Ok(PathBuf::from(format!("/{decoded}")))
}

fn percent_decode(s: &str) -> Option<Vec<u8>> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_forms_masters_send_all_name_the_same_folder() {
        let want = PathBuf::from("/tmp/fmu dir/resources");
        for uri in [
            "file:///tmp/fmu%20dir/resources",
            "file:///tmp/fmu%20dir/resources/",
            "file:/tmp/fmu%20dir/resources",
            "file:////tmp/fmu%20dir/resources",
            "file://localhost/tmp/fmu%20dir/resources",
            "file:///tmp/fmu dir/resources",
        ] {
            let got = resource_path(uri).unwrap();
            assert_eq!(
                got.components().collect::<Vec<_>>(),
                want.components().collect::<Vec<_>>(),
                "{uri}"
            );
        }
    }

    #[test]
    fn non_file_uris_and_bad_encodings_are_errors() {
        assert!(resource_path("http://example.org/r").is_err());
        assert!(resource_path("file:relative/path").is_err());
        assert!(resource_path("file:///a%zzb").is_err());
        assert!(resource_path("file:///a%f").is_err());
        assert!(resource_path("file:///%ff").is_err());
    }
}
