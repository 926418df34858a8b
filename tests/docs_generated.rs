//! docs/scenario.md is the schema's and the channel table's own words: it must equal what
//! `handsim docs` writes from them.

#[test]
fn docs_scenario_md_equals_what_the_schema_writes() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/scenario.md");
    let file = std::fs::read_to_string(path).unwrap();
    let want = handsim_core::scenario::doc::scenario_markdown();
    assert!(
        file == want,
        "docs/scenario.md differs from the schema: run `handsim docs` (cargo run --release -- docs)"
    );
}

#[path = "../src/driver_report.rs"]
mod driver_report;

/// docs/driver-comparison.md is computed from runs: it must equal what `handsim report drivers`
/// writes now (a change of a law or its defaults shows here until the table is regenerated).
#[test]
fn driver_comparison_md_equals_what_the_runs_give() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/driver-comparison.md");
    let file = std::fs::read_to_string(path).unwrap();
    let want = driver_report::drivers_markdown().unwrap();
    assert!(
        file == want,
        "docs/driver-comparison.md differs from the runs: run `handsim report drivers`"
    );
}

#[path = "../src/test_report.rs"]
mod test_report;

/// docs/tests.md is computed from the tests' runs: it must equal what `handsim report tests`
/// writes now.
#[test]
fn tests_md_equals_what_the_runs_give() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/tests.md");
    let file = std::fs::read_to_string(path).unwrap();
    let want = test_report::tests_markdown().unwrap();
    assert!(
        file == want,
        "docs/tests.md differs from the runs: run `handsim report tests`"
    );
}

#[path = "../src/model_report.rs"]
mod model_report;

/// docs/models.md is computed from runs: it must equal what `handsim report models` writes now.
#[test]
fn models_md_equals_what_the_runs_give() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/models.md");
    let file = std::fs::read_to_string(path).unwrap();
    let want = model_report::models_markdown().unwrap();
    assert!(
        file == want,
        "docs/models.md differs from the runs: run `handsim report models`"
    );
}
