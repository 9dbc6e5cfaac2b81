//! README.md's variable table is the model description's (generated, never edited by hand).

#[test]
fn readme_variable_table_matches_the_model_description() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let begin = "<!-- variable table: begin -->\n";
    let end = "<!-- variable table: end -->";
    let start = readme
        .find(begin)
        .expect("README has the table's begin marker")
        + begin.len();
    let stop = readme.find(end).expect("README has the table's end marker");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let fmu = fmi2_build::Fmu::at(root).unwrap();
    let expected = fmi2_build::documentation::markdown_table(&fmu.description);
    assert!(
        readme[start..stop] == expected,
        "README.md's variable table is out of date; replace it with the output of \
         `cargo run -q -p packaging -- --variable-table`:\n{expected}"
    );
}
