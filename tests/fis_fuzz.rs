//! Robustness of every input edge: mutated .fis files and scenario JSON must never panic (they
//! parse or are rejected with problems), and a system that parses evaluates without panicking.
//! CI runs a short pass; HANDSIM_FUZZ_CASES=1000000 cargo test --release --test fis_fuzz runs long.
use handsim_core::fuzzy::{Engine, Fis};
use handsim_core::scenario::Scenario;

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const PIECES: &[&str] = &[
    "[",
    "]",
    "'",
    ":",
    ",",
    "=",
    "-",
    "0",
    "1e309",
    "nan",
    "-inf",
    " ",
    "\n",
    "\r\n",
    "(",
    ")",
    "MF9='x':'trimf',[1 2]",
    "NumMFs=99",
    "[Rules]",
    "9 9 9, 9 (1) : 1",
    "%",
    "Range=[5 1]",
    "'gbellmf',[0 0 0]",
    "'linear',[1]",
    "Type='sugeno'",
    "é",
    "\u{0}",
    "pi/",
    "^",
    "*-",
    "2^-1e3",
    "(((",
    " - ",
    "Engine:",
    "term: t Triangle",
    "rule: if",
    " is not ",
    " with 2",
    "TERM x := (0, 1)",
    ":=",
    "(*",
    "..",
    "FUNCTION_BLOCK",
];

fn mutate(rng: &mut Lcg, base: &str) -> String {
    let mut s: Vec<char> = base.chars().collect();
    for _ in 0..1 + rng.below(6) {
        let pos = rng.below(s.len() + 1);
        match rng.below(4) {
            0 if !s.is_empty() => {
                let end = (pos + rng.below(20)).min(s.len());
                s.drain(pos.min(s.len())..end);
            }
            1 => {
                let p = PIECES[rng.below(PIECES.len())];
                for (k, c) in p.chars().enumerate() {
                    s.insert((pos + k).min(s.len()), c);
                }
            }
            2 if pos < s.len() => s[pos] = (b' ' + rng.below(95) as u8) as char,
            _ => {
                // duplicate or drop a whole line
                let text: String = s.iter().collect();
                let mut lines: Vec<&str> = text.lines().collect();
                if !lines.is_empty() {
                    let i = rng.below(lines.len());
                    if rng.below(2) == 0 {
                        lines.remove(i);
                    } else {
                        lines.insert(i, lines[i]);
                    }
                }
                s = lines.join("\n").chars().collect();
            }
        }
    }
    s.into_iter().collect()
}

fn cases() -> usize {
    std::env::var("HANDSIM_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(20_000)
}

#[test]
fn mutated_fis_files_never_panic() {
    let bases = [
        include_str!("../presets/fis/path-2dof.fis"),
        include_str!("../presets/fis/yaw-control.fis"),
    ];
    let mut rng = Lcg(7);
    let (mut ok, mut rejected) = (0, 0);
    for i in 0..cases() {
        let text = mutate(&mut rng, bases[i % 2]);
        match Fis::parse(&text) {
            Ok(f) => {
                ok += 1;
                let n_in = f.inputs.len();
                let n_out = f.outputs.len();
                if let Ok(mut e) = Engine::new(f, 11 + rng.below(200)) {
                    let x: Vec<f64> = (0..n_in).map(|_| rng.below(800) as f64 - 400.0).collect();
                    let mut y = vec![0.0; n_out];
                    e.eval(&x, &mut y);
                }
            }
            Err(p) => {
                assert!(!p.is_empty());
                rejected += 1;
            }
        }
    }
    println!("{ok} parsed, {rejected} rejected");
    assert!(rejected > 0 && ok > 0);
}

/// fuzzylite's FLL (our export of D1) and an FCL file, mutated: read by `Fis::read_any`, which
/// tells them apart by content, never panicking; a system that reads evaluates.
#[test]
fn mutated_fll_and_fcl_and_expressions_never_panic() {
    let fll = handsim_core::fuzzy::fll::to_fll(
        &Fis::parse(include_str!("../presets/fis/path-2dof.fis")).unwrap(),
    )
    .unwrap();
    let fcl = "FUNCTION_BLOCK tipper\nVAR_INPUT\n  service : REAL;\nEND_VAR\nVAR_OUTPUT\n  tip : REAL;\nEND_VAR\nFUZZIFY service\n  RANGE := (0 .. 10);\n  TERM poor := (0, 1) (4, 0);\n  TERM good := Triangle 1 5 9;\nEND_FUZZIFY\nDEFUZZIFY tip\n  RANGE := (0 .. 30);\n  TERM cheap := (0, 0) (5, 1) (10, 0);\n  TERM lots := 25;\n  METHOD : COG;\nEND_DEFUZZIFY\nRULEBLOCK No1\n  AND : MIN;\n  RULE 1 : IF service IS poor THEN tip IS cheap;\n  RULE 2 : IF service IS NOT good THEN tip IS cheap WITH 0.5;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
    // and the expressions of numeric fields, inside a .fis
    let expr = include_str!("../tests/golden/matlab_formats/expressions.fis");
    let bases = [fll.as_str(), fcl, expr];
    let mut rng = Lcg(13);
    let (mut ok, mut rejected) = (0, 0);
    for i in 0..cases() {
        let text = mutate(&mut rng, bases[i % 3]);
        match Fis::read_any(&text) {
            Ok((f, _)) => {
                ok += 1;
                let (n_in, n_out) = (f.inputs.len(), f.outputs.len());
                if let Ok(mut e) = Engine::new(f, 21) {
                    let x: Vec<f64> = (0..n_in).map(|_| rng.below(40) as f64 - 20.0).collect();
                    let mut y = vec![0.0; n_out];
                    e.eval(&x, &mut y);
                }
            }
            Err(p) => {
                assert!(!p.is_empty());
                rejected += 1;
            }
        }
    }
    println!("{ok} read, {rejected} rejected");
    assert!(rejected > 0 && ok > 0);
}

#[test]
fn mutated_scenarios_never_panic() {
    let base = include_str!("../presets/scenarios/fs-table-5-1-45kmh-4dof.json");
    let mut rng = Lcg(11);
    let mut rejected = 0;
    for _ in 0..cases() / 10 {
        let text = mutate(&mut rng, base);
        if Scenario::from_json(&text, &[]).is_err() {
            rejected += 1;
        }
    }
    assert!(rejected > 0);
    // --set with odd values
    for set in ["speed_kmh=nan", "vehicle.mass_kg=-3", "vehicle=\"nope\"", "manoeuvre.points_m=[]", "duration_s=1e400", "a.b.c=1", "vehicle.tyre.table={\"quantity\":\"lateral_force_n\",\"slip_deg\":[1,0],\"load\":[1],\"load_unit\":\"n\",\"values\":[[1,2]]}", "=", "x"] {
        let r = Scenario::from_json(base, &[set.to_string()]);
        assert!(r.is_err(), "{set} accepted");
        assert!(!r.unwrap_err().0.is_empty());
    }
}
