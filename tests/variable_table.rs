//! The variable table of docs/interface.md is the model description's (generated, never edited
//! by hand: `scripts/variable-table`).

#[test]
fn the_documented_variable_table_matches_the_model_description() {
    let document =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/interface.md")).unwrap();
    let begin = "<!-- variable table: begin -->\n";
    let end = "<!-- variable table: end -->";
    let start = document
        .find(begin)
        .expect("docs/interface.md has the table's begin marker")
        + begin.len();
    let stop = document
        .find(end)
        .expect("docs/interface.md has the table's end marker");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let fmu = fmi2_build::Fmu::at(root).unwrap();
    let expected = fmi2_build::documentation::markdown_table(&fmu.description);
    assert!(
        document[start..stop] == expected,
        "docs/interface.md's variable table is out of date: run scripts/variable-table \
         (it writes the output of `cargo run -q -p packaging -- --variable-table`):\n{expected}"
    );
}
