//! Reads the reference time histories of `model/tests/reference/` (an independent
//! implementation of the model; its README says where they come from and what agreement they
//! support).

use std::collections::HashMap;
use std::path::PathBuf;

/// Columns of a reference CSV by name.
pub struct Reference {
    pub columns: HashMap<String, Vec<f64>>,
}

/// The folder of the reference histories, inside the repository.
pub fn reference_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference")
}

impl Reference {
    pub fn load(name: &str) -> Self {
        let path = reference_dir().join(name);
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
