//! .fis files as older MATLAB releases and other tools wrote them (tests/golden/matlab_formats:
//! padded parameter lists, numeric expressions, a repeated MF number, comment lines, an empty
//! OrMethod no rule uses), each evaluated against Octave's fuzzy-logic-toolkit on the same
//! system written cleanly (tests/golden/fis/matlab_formats.csv, made by
//! tests/golden/make_fis_goldens.py): max error <= 1e-9 of the output range.
mod common;
use handsim_core::fuzzy::{Engine, Fis};
use std::path::Path;

const VARIANTS: [&str; 7] = [
    "padded",
    "expressions",
    "repeated_mf_number",
    "comments",
    "empty_or_method",
    "mixed_padded_expressions_comments",
    "mixed_repeated_empty_padded",
];

fn variant(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("tests/golden/matlab_formats/{name}.fis"));
    std::fs::read_to_string(p).unwrap()
}

#[test]
fn every_older_layout_evaluates_as_octave_evaluates_the_clean_file() {
    let rows = common::golden_rows("fis/matlab_formats.csv");
    assert_eq!(rows.len(), 300);
    for name in VARIANTS {
        let text = variant(name);
        let (fis, warnings) =
            Fis::parse_with_warnings(&text).unwrap_or_else(|p| panic!("{name}: {p:?}"));
        // only the repeated MF number is doubtful enough to warn about
        assert_eq!(
            warnings.len(),
            usize::from(name.contains("repeated")),
            "{name}: {warnings:?}"
        );
        let range = fis.outputs[0].range[1] - fis.outputs[0].range[0];
        let mut e = Engine::new(fis, 101).unwrap();
        let mut y = [0.0];
        let mut worst = 0.0f64;
        for v in &rows {
            e.eval(&v[..2], &mut y);
            worst = worst.max((y[0] - v[2]).abs() / range);
        }
        assert!(worst <= 1e-9, "{name}: worst error {worst} of the range");
    }
}

#[test]
fn fis_check_reads_them_and_names_what_it_refuses() {
    let bin = env!("CARGO_BIN_EXE_handsim");
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/matlab_formats");
    for name in VARIANTS {
        let out = std::process::Command::new(bin)
            .args(["fis", "check"])
            .arg(dir.join(format!("{name}.fis")))
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{name}: {text}");
        assert!(
            text.contains("ok (Mamdani, 2 inputs, 1 outputs, 3 rules)"),
            "{name}: {text}"
        );
        assert_eq!(
            text.contains("warning: line 20: MF2 is the 3rd MF line of [Input1]"),
            name.contains("repeated"),
            "{name}: {text}"
        );
    }
    // a padded list with a non-zero extra value: one message, naming the value
    let tmp = std::env::temp_dir().join("handsim-padded-bad.fis");
    std::fs::write(
        &tmp,
        variant("padded").replace("'trimf',[-10 0 10 0]", "'trimf',[-10 0 10 7]"),
    )
    .unwrap();
    let out = std::process::Command::new(bin)
        .args(["fis", "check"])
        .arg(&tmp)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!out.status.success());
    assert_eq!(text.lines().count(), 1, "{text}");
    assert!(
        text.contains("line 19: MF 'good': trimf takes 3 parameters; the 4th value, 7, is extra"),
        "{text}"
    );
}
