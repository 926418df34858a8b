//! The engine against golden vectors from Octave's fuzzy-logic-toolkit (patched to MATLAB's
//! semantics; see tests/golden/make_fis_goldens.py): max error <= 1e-9 of the output range.
mod common;
use handsim_core::fuzzy::Fis;
use std::path::Path;

fn check(name: &str) -> (usize, f64) {
    let (mut e, ranges, n_in) = common::golden_engine(name);
    let mut worst: f64 = 0.0;
    let mut n = 0;
    let mut y = vec![0.0; ranges.len()];
    for (i, v) in common::golden_rows(&format!("fis/{name}.csv"))
        .iter()
        .enumerate()
    {
        let st = e.eval(&v[..n_in], &mut y);
        // each output alone (only the rules with a consequent there are evaluated) is the
        // same number, bit for bit
        for j in 0..ranges.len() {
            let mut alone = vec![f64::NAN; ranges.len()];
            let s1 = e.eval_outputs(&v[..n_in], &mut alone, 1 << j);
            assert_eq!(
                alone[j].to_bits(),
                y[j].to_bits(),
                "{name} row {}: output {j} alone",
                i + 1
            );
            assert_eq!(s1.no_rule_fired, st.no_rule_fired & (1 << j));
        }
        for (j, r) in ranges.iter().enumerate() {
            let err = (y[j] - v[n_in + j]).abs() / r;
            assert!(
                err <= 1e-9,
                "{name} row {}: inputs {:?} output {j}: ours {} octave {}",
                i + 1,
                &v[..n_in],
                y[j],
                v[n_in + j]
            );
            worst = worst.max(err);
        }
        n += 1;
    }
    (n, worst)
}

#[test]
fn thesis_d1_path_2dof() {
    let (n, w) = check("path_2dof");
    assert!(n > 5000, "{n} cases");
    println!("D1: {n} cases, worst error {w:e} of the range");
}

#[test]
fn thesis_d2_yaw_control() {
    let (n, w) = check("yaw_control");
    assert!(n > 5000, "{n} cases");
    println!("D2: {n} cases, worst error {w:e} of the range");
}

#[test]
fn toolkit_examples() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/fis");
    let mut done = 0;
    for name in [
        "mamdani_tip_calculator",
        "sugeno_tip_calculator",
        "linear_tip_calculator",
        "cubic_approximator",
        "investment_portfolio",
        "heart_disease_risk",
    ] {
        if !dir.join(format!("{name}.csv")).exists() {
            continue; // the generator reports the systems Octave could not evaluate
        }
        // some toolkit examples use Octave-only extensions (einstein/hamacher operators, hedges
        // written as fractional rule indices such as 1.30); MATLAB has neither, so neither do we
        let text = std::fs::read_to_string(dir.join(format!("{name}.fis"))).unwrap();
        if let Err(p) = Fis::parse(&text) {
            assert!(
                p.iter().all(|x| x.message.contains("einstein")
                    || x.message.contains("hamacher")
                    || x.message.contains("not an integer")
                    || x.message.contains("bounded")
                    || x.message.contains("drastic")),
                "{name}: unexpected problems {p:?}"
            );
            println!("{name}: skipped (Octave-only extensions: {})", p[0].message);
            continue;
        }
        let (n, w) = check(name);
        println!("{name}: {n} cases, worst {w:e}");
        done += 1;
    }
    assert!(
        done >= 3,
        "only {done} toolkit example systems have goldens"
    );
}

/// The thesis's systems with MATLAB's bracketed term names and with the names Octave's toolkit
/// accepts (tests/golden/fis/octnames/, copied from the shared fuzzy-system folder) read as the
/// same rules and membership functions.
#[test]
fn bracket_names_and_octave_names_read_the_same() {
    let shared = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/fis/octnames");
    for (a, b) in [
        ("path_2dof.fis", "path_2dof_octnames.fis"),
        ("yaw_control.fis", "yaw_control_octnames.fis"),
    ] {
        let fa = Fis::parse(&std::fs::read_to_string(shared.join(a)).unwrap()).unwrap();
        let fb = Fis::parse(&std::fs::read_to_string(shared.join(b)).unwrap()).unwrap();
        assert_eq!(fa.rules, fb.rules);
        let names = |f: &Fis| -> Vec<String> {
            f.inputs
                .iter()
                .flat_map(|v| v.terms.iter().map(|t| t.name.clone()))
                .collect()
        };
        assert_ne!(
            names(&fa),
            names(&fb),
            "{a} and {b} differ in their term names"
        );
        for (va, vb) in fa.inputs.iter().zip(&fb.inputs) {
            assert_eq!(
                va.terms.iter().map(|t| &t.mf).collect::<Vec<_>>(),
                vb.terms.iter().map(|t| &t.mf).collect::<Vec<_>>()
            );
        }
    }
}
