//! The engine against a second, independent implementation: fuzzylite 6.0 (C++), set up by
//! tests/golden/make_fuzzylite_goldens.py where its semantics agree with MATLAB's (output
//! ranges widened by half a step so that its centroid midpoints are MATLAB's 101 points).
//! Max error <= 1e-9 of the output range; where fuzzylite fires no rule (nan) ours must say so.
//! fuzzylite compares with a tolerance of 1e-6 (its `macheps`): a rule whose activation is
//! <= 1e-6 is not activated at all, where MATLAB uses it. Rows where one of our rules fires
//! with a strength in (0, 1e-6] are outside the shared semantics and are counted, not compared.
mod common;

/// (cases compared, worst error as a fraction of the range, no-rule outputs, rows skipped)
fn check(name: &str) -> (usize, f64, usize, usize) {
    let (mut e, ranges, n_in) = common::golden_engine(name);
    let (mut n, mut worst, mut empty, mut skipped) = (0, 0.0f64, 0, 0);
    let mut y = vec![0.0; ranges.len()];
    for (i, v) in common::golden_rows(&format!("fuzzylite/{name}.csv"))
        .iter()
        .enumerate()
    {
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
                    "{name} row {}: fuzzylite fires no rule for output {j}, ours gives {}",
                    i + 1,
                    y[j]
                );
                empty += 1;
                continue;
            }
            let err = (y[j] - theirs).abs() / r;
            assert!(
                err <= 1e-9,
                "{name} row {}: inputs {:?} output {j}: ours {} fuzzylite {theirs}",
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
