//! The engine against a second, independent implementation: fuzzylite 6.0 (C++), set up by
//! tests/golden/make_fuzzylite_goldens.py where its semantics agree with MATLAB's (output
//! ranges widened by half a step so that its centroid midpoints are MATLAB's 101 points).
//! Max error <= 1e-9 of the output range; where fuzzylite fires no rule (nan) ours must say so.
//! fuzzylite compares with a tolerance of 1e-6 (its `macheps`): a rule whose activation is
//! <= 1e-6 is not activated at all, where MATLAB uses it. Rows where one of our rules fires
//! with a strength in (0, 1e-6] are outside the shared semantics and are counted, not compared.
use handsim_core::fuzzy::{Engine, Fis};
use std::path::Path;

/// (cases compared, worst error as a fraction of the range, no-rule outputs, rows skipped)
fn check(name: &str) -> (usize, f64, usize, usize) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    let text = std::fs::read_to_string(root.join(format!("fis/{name}.fis"))).unwrap();
    let fis = Fis::parse(&text).unwrap_or_else(|p| panic!("{name}: {p:?}"));
    let ranges: Vec<f64> = fis
        .outputs
        .iter()
        .map(|o| o.range[1] - o.range[0])
        .collect();
    let n_in = fis.inputs.len();
    let mut e = Engine::new(fis, 101).unwrap();
    let csv = std::fs::read_to_string(root.join(format!("fuzzylite/{name}.csv"))).unwrap();
    let (mut n, mut worst, mut empty, mut skipped) = (0, 0.0f64, 0, 0);
    let mut y = vec![0.0; ranges.len()];
    for (i, line) in csv.lines().enumerate().skip(1) {
        let v: Vec<f64> = line
            .split(',')
            .map(|s| {
                if s == "nan" {
                    f64::NAN
                } else {
                    s.parse().unwrap()
                }
            })
            .collect();
        let st = e.eval(&v[..n_in], &mut y);
        if e.last_firing().iter().any(|&w| w > 0.0 && w <= 1e-6) {
            skipped += 1;
            continue;
        }
        for (j, r) in ranges.iter().enumerate() {
            let theirs = v[n_in + j];
            if theirs.is_nan() {
                assert!(
                    st.no_rule_fired & (1 << j) != 0,
                    "{name} line {}: fuzzylite fires no rule for output {j}, ours gives {}",
                    i + 1,
                    y[j]
                );
                empty += 1;
                continue;
            }
            let err = (y[j] - theirs).abs() / r;
            assert!(
                err <= 1e-9,
                "{name} line {}: inputs {:?} output {j}: ours {} fuzzylite {theirs}",
                i + 1,
                &v[..n_in],
                y[j]
            );
            worst = worst.max(err);
        }
        n += 1;
    }
    (n, worst, empty, skipped)
}

#[test]
fn d1_d2_and_toolkit_examples_agree_with_fuzzylite() {
    for (name, min_cases) in [
        ("path_2dof", 6000),
        ("yaw_control", 5000),
        ("mamdani_tip_calculator", 400),
        ("linear_tip_calculator", 400),
        ("cubic_approximator", 400),
    ] {
        let (n, w, empty, skipped) = check(name);
        assert!(n >= min_cases, "{name}: {n} cases");
        println!("{name}: {n} cases compared ({empty} outputs with no rule), {skipped} rows with a rule below fuzzylite's 1e-6 skipped, worst error {w:e} of the range");
    }
}
