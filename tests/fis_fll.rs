//! Our FLL export against fuzzylite reading it (tests/golden/make_fll_goldens.py): the committed
//! .fll is what `fll::to_fll` writes now, and fuzzylite's own .fis of it (its reading, written
//! back as MATLAB .fis with 15 decimals) is the original system: the same ranges, membership
//! functions (to the 15 decimals), rules, weights and methods. Names are FLL identifiers there
//! (High+ is High_), so they are not compared.
use handsim_core::fuzzy::fis::Rule;
use handsim_core::fuzzy::{fll, Fis};
use std::path::Path;

const SYSTEMS: [(&str, &str); 5] = [
    ("path_2dof", "presets/fis/path-2dof.fis"),
    ("yaw_control", "presets/fis/yaw-control.fis"),
    (
        "mamdani_tip_calculator",
        "tests/golden/fis/mamdani_tip_calculator.fis",
    ),
    (
        "linear_tip_calculator",
        "tests/golden/fis/linear_tip_calculator.fis",
    ),
    (
        "cubic_approximator",
        "tests/golden/fis/cubic_approximator.fis",
    ),
];

fn read(rel: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)).unwrap()
}

/// The rules with OR kept only where it joins antecedents (`Rule::normalised`).
fn moot(rules: &[Rule]) -> Vec<Rule> {
    rules.iter().map(Rule::normalised).collect()
}

#[test]
fn fuzzylite_reads_our_fll_as_the_original_system() {
    for (name, src) in SYSTEMS {
        let ours = Fis::parse(&read(src)).unwrap();
        let fll = fll::to_fll(&ours).unwrap();
        assert!(
            fll == read(&format!("tests/golden/fll/{name}.fll")),
            "{name}: the FLL we write changed; rerun tests/golden/make_fll_goldens.py"
        );
        let theirs = Fis::parse(&read(&format!("tests/golden/fll/{name}.fuzzylite.fis")))
            .unwrap_or_else(|p| panic!("{name}: {p:?}"));
        assert_eq!(theirs.kind, ours.kind, "{name}");
        assert_eq!(theirs.method_names(), ours.method_names(), "{name}");
        assert!(
            moot(&theirs.rules) == moot(&ours.rules),
            "{name}: rules differ"
        );
        for (a, b) in theirs
            .inputs
            .iter()
            .chain(&theirs.outputs)
            .zip(ours.inputs.iter().chain(&ours.outputs))
        {
            let close = |x: f64, y: f64| (x - y).abs() <= 1e-13 * y.abs().max(1.0);
            assert!(
                close(a.range[0], b.range[0]) && close(a.range[1], b.range[1]),
                "{name} {}: range",
                b.name
            );
            assert_eq!(a.terms.len(), b.terms.len(), "{name} {}", b.name);
            for (ta, tb) in a.terms.iter().zip(&b.terms) {
                let ((ka, pa), (kb, pb)) = (ta.mf.to_matlab(), tb.mf.to_matlab());
                assert_eq!(ka, kb, "{name} {} {}", b.name, tb.name);
                assert!(
                    pa.len() == pb.len() && pa.iter().zip(&pb).all(|(x, y)| close(*x, *y)),
                    "{name} {} {}: {pa:?} against {pb:?}",
                    b.name,
                    tb.name
                );
            }
        }
    }
}

#[test]
fn the_cli_converts_between_the_formats() {
    let bin = env!("CARGO_BIN_EXE_handsim");
    let dir = std::env::temp_dir().join("handsim-convert");
    std::fs::create_dir_all(&dir).unwrap();
    let fll = dir.join("d1.fll");
    let out = std::process::Command::new(bin)
        .args(["fis", "convert", "path-2dof", "--to", "fll", "--out"])
        .arg(&fll)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // every fis command takes it, told apart by its content
    let out = std::process::Command::new(bin)
        .args(["fis", "check"])
        .arg(&fll)
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&out.stdout)
        .contains("ok (Mamdani, 3 inputs, 1 outputs, 105 rules)"));
    let back = std::process::Command::new(bin)
        .args(["fis", "convert"])
        .arg(&fll)
        .args(["--to", "fis"])
        .output()
        .unwrap();
    let d1 = Fis::parse(&read("presets/fis/path-2dof.fis")).unwrap();
    let f = Fis::parse(&String::from_utf8_lossy(&back.stdout)).unwrap();
    assert!(moot(&f.rules) == moot(&d1.rules));
    // and a scenario drives with it as driver.fis
    let sc = format!("{{\"model\":\"2dof\",\"speed_kmh\":30,\"duration_s\":40,\"vehicle\":\"fs-table-5-1\",\"manoeuvre\":{{\"kind\":\"path\",\"points_m\":[[0,0],[30,10],[60,0]]}},\"driver\":{{\"fis\":{}}}}}", serde_json::Value::from(std::fs::read_to_string(&fll).unwrap()));
    let a = handsim_core::run_json(&sc, &[], &|| 0.0).unwrap().summary;
    let b = handsim_core::run_json(
        &sc.replace(
            &serde_json::Value::from(std::fs::read_to_string(&fll).unwrap()).to_string(),
            "\"path-2dof\"",
        ),
        &[],
        &|| 0.0,
    )
    .unwrap()
    .summary;
    assert_eq!(a.distance_m, b.distance_m);
}
