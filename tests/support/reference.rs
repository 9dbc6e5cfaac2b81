//! Reads the reference time histories of ../shared/reference (an independent implementation).

use std::collections::HashMap;
use std::path::PathBuf;

/// Columns of a reference CSV by name.
pub struct Reference {
    pub columns: HashMap<String, Vec<f64>>,
}

/// The shared folder: beside the repository (CI lays a copy there too).
pub fn shared_dir() -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    for candidate in [here.join("../shared"), here.join("../../shared")] {
        if candidate.join("reference").is_dir() {
            return candidate;
        }
    }
    panic!("../shared/reference not found beside {}", here.display());
}

impl Reference {
    pub fn load(name: &str) -> Self {
        let path = shared_dir().join("reference").join(name);
        let text =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut lines = text.lines();
        let names: Vec<String> = lines
            .next()
            .unwrap()
            .split(',')
            .map(str::to_owned)
            .collect();
        let mut columns: HashMap<String, Vec<f64>> =
            names.iter().map(|n| (n.clone(), vec![])).collect();
        for line in lines.filter(|l| !l.trim().is_empty()) {
            for (name, value) in names.iter().zip(line.split(',')) {
                columns
                    .get_mut(name)
                    .unwrap()
                    .push(value.trim().parse().unwrap());
            }
        }
        Self { columns }
    }

    pub fn column(&self, name: &str) -> &[f64] {
        &self.columns[name]
    }
}
