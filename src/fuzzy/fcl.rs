//! IEC 61131-7 Fuzzy Control Language (FCL), read for the systems a MATLAB `.fis` can hold.
//! Terms are the standard's point lists where they are MATLAB shapes (two points: a ramp,
//! linsmf or linzmf; three: a triangle; four: a trapezoid; one value: a singleton, a Sugeno
//! constant), or fuzzylite's named terms (`TERM a := Triangle 0 1 2;`). Methods: AND MIN/PROD,
//! OR MAX/ASUM, ACT MIN/PROD, ACCU MAX/BSUM/NSUM... as MATLAB has them; METHOD COG, COA, MM,
//! LM, RM, and COGS for singletons. What MATLAB cannot hold is refused with a message naming it.

use super::fis::{Fis, FisProblem};
use std::fmt::Write as _;

/// A statement of the text: its words (FCL is case-insensitive in keywords) and its line.
struct Stmt {
    text: String,
    line: usize,
}

/// The statements: split at `;` and at the block keywords, comments removed.
fn statements(text: &str) -> Vec<Stmt> {
    let mut out = Vec::new();
    let mut in_comment = false;
    for (i, raw) in text.lines().enumerate() {
        let mut line = String::new();
        let mut rest = raw;
        // (* ... *) comments, possibly over lines, and // to the end of a line
        loop {
            if in_comment {
                match rest.find("*)") {
                    Some(k) => {
                        rest = &rest[k + 2..];
                        in_comment = false;
                    }
                    None => break,
                }
            } else if let Some(k) = rest.find("(*") {
                line.push_str(&rest[..k]);
                rest = &rest[k + 2..];
                in_comment = true;
            } else {
                line.push_str(rest.split("//").next().unwrap_or(""));
                break;
            }
        }
        for part in line.split(';') {
            let t = part.trim();
            if !t.is_empty() {
                out.push(Stmt {
                    text: t.to_string(),
                    line: i + 1,
                });
            }
        }
    }
    out
}

/// Reads FCL text as a `.fis` system (written out and read by the `.fis` reader, whose checks
/// then apply too).
pub fn parse_fcl(text: &str) -> Result<Fis, Vec<FisProblem>> {
    let mut problems = Vec::new();
    let mut bad = |line: usize, message: String| problems.push(FisProblem { line, message });
    let mut name = String::from("fcl");
    let (mut ins, mut outs): (Vec<String>, Vec<String>) = (Vec::new(), Vec::new());
    // per variable: range, terms (name, MATLAB type, params), defuzzification method
    struct Var {
        range: Option<(f64, f64)>,
        terms: Vec<(String, String, Vec<f64>)>,
        method: Option<String>,
    }
    let mut vars: std::collections::HashMap<String, Var> = Default::default();
    let mut rules: Vec<(String, usize)> = Vec::new();
    let mut methods: std::collections::HashMap<String, String> = Default::default();
    #[derive(PartialEq)]
    enum Block {
        None,
        VarIn,
        VarOut,
        Fuzzify(String),
        Rules,
    }
    let mut block = Block::None;
    for st in statements(text) {
        let words: Vec<&str> = st.text.split_whitespace().collect();
        let head = words[0].to_ascii_uppercase();
        match head.as_str() {
            "FUNCTION_BLOCK" => name = words.get(1).unwrap_or(&"fcl").to_string(),
            "END_FUNCTION_BLOCK" => {}
            "VAR_INPUT" => block = Block::VarIn,
            "VAR_OUTPUT" => block = Block::VarOut,
            "END_VAR" | "END_FUZZIFY" | "END_DEFUZZIFY" | "END_RULEBLOCK" => block = Block::None,
            "FUZZIFY" | "DEFUZZIFY" => {
                let v = words.get(1).unwrap_or(&"").to_string();
                if !vars.contains_key(&v) {
                    bad(st.line, format!("{head} {v}: no such variable declared"));
                }
                block = Block::Fuzzify(v);
            }
            "RULEBLOCK" => block = Block::Rules,
            _ => match &block {
                Block::VarIn | Block::VarOut => {
                    // `service : REAL` (possibly with a RANGE)
                    let decl = st.text.split(':').next().unwrap_or("").trim().to_string();
                    if decl.is_empty() {
                        bad(
                            st.line,
                            format!("expected 'name : REAL', got '{}'", st.text),
                        );
                        continue;
                    }
                    vars.insert(
                        decl.clone(),
                        Var {
                            range: None,
                            terms: Vec::new(),
                            method: None,
                        },
                    );
                    if block == Block::VarIn {
                        ins.push(decl);
                    } else {
                        outs.push(decl);
                    }
                }
                Block::Fuzzify(v) => {
                    let v = v.clone();
                    let Some(var) = vars.get_mut(&v) else {
                        continue;
                    };
                    match head.as_str() {
                        "RANGE" => match range_of(&st.text) {
                            Some(r) => var.range = Some(r),
                            None => bad(
                                st.line,
                                format!(
                                    "{v}: RANGE must read RANGE := (low .. high), got '{}'",
                                    st.text
                                ),
                            ),
                        },
                        "TERM" => match term_of(&st.text) {
                            Ok(t) => var.terms.push(t),
                            Err(e) => bad(st.line, format!("{v}: {e}")),
                        },
                        "METHOD" => var.method = Some(after(&st.text, ':').to_ascii_uppercase()),
                        "DEFAULT" | "LOCK" => {}
                        _ => bad(st.line, format!("{v}: '{}' is not read", st.text)),
                    }
                }
                Block::Rules => {
                    if head == "RULE" {
                        rules.push((after(&st.text, ':').to_string(), st.line));
                    } else if matches!(head.as_str(), "AND" | "OR" | "ACT" | "ACCU") {
                        methods.insert(head.clone(), after(&st.text, ':').to_ascii_uppercase());
                    } else {
                        bad(st.line, format!("'{}' is not read in a RULEBLOCK", st.text));
                    }
                }
                Block::None => bad(st.line, format!("'{}' outside a block", st.text)),
            },
        }
    }
    let sugeno = outs.iter().any(|o| {
        vars.get(o)
            .is_some_and(|v| v.terms.iter().any(|t| t.1 == "constant"))
    });
    let pick = |key: &str,
                table: &[(&str, &'static str)],
                default: &'static str,
                bad: &mut dyn FnMut(usize, String)|
     -> &'static str {
        match methods.get(key) {
            None => default,
            Some(v) => table
                .iter()
                .find(|t| t.0 == v)
                .map(|t| t.1)
                .unwrap_or_else(|| {
                    bad(
                        0,
                        format!(
                            "{key} : {v} has no MATLAB equivalent (one of {:?})",
                            table.iter().map(|t| t.0).collect::<Vec<_>>()
                        ),
                    );
                    default
                }),
        }
    };
    let and = pick("AND", &[("MIN", "min"), ("PROD", "prod")], "min", &mut bad);
    let or = pick("OR", &[("MAX", "max"), ("ASUM", "probor")], "max", &mut bad);
    let act = pick("ACT", &[("MIN", "min"), ("PROD", "prod")], "min", &mut bad);
    let accu = pick(
        "ACCU",
        &[
            ("MAX", "max"),
            ("BSUM", "sum"),
            ("NSUM", "sum"),
            ("ASUM", "probor"),
        ],
        "max",
        &mut bad,
    );
    let method = outs
        .first()
        .and_then(|o| vars.get(o))
        .and_then(|v| v.method.clone());
    let defuzz = match method.as_deref() {
        None if sugeno => "wtaver",
        None | Some("COG") => "centroid",
        Some("COGS") => "wtaver",
        Some("COA") => "bisector",
        Some("MM") => "mom",
        Some("LM") => "som",
        Some("RM") => "lom",
        Some(m) => {
            bad(
                0,
                format!("METHOD : {m} has no MATLAB equivalent (COG, COGS, COA, MM, LM, RM)"),
            );
            "centroid"
        }
    };
    // the .fis text, read by the .fis reader
    let mut s = String::new();
    let _ = writeln!(s, "[System]\nName='{name}'\nType='{}'\nVersion=2.0\nNumInputs={}\nNumOutputs={}\nNumRules={}\nAndMethod='{and}'\nOrMethod='{or}'\nImpMethod='{act}'\nAggMethod='{accu}'\nDefuzzMethod='{defuzz}'", if sugeno { "sugeno" } else { "mamdani" }, ins.len(), outs.len(), rules.len());
    let names = |list: &[String]| -> Vec<Vec<String>> {
        list.iter()
            .map(|n| vars[n].terms.iter().map(|t| t.0.clone()).collect())
            .collect()
    };
    let (in_terms, out_terms) = (names(&ins), names(&outs));
    for (label, list) in [("Input", &ins), ("Output", &outs)] {
        for (k, n) in list.iter().enumerate() {
            let v = &vars[n];
            let (lo, hi) = v.range.unwrap_or_else(|| {
                // the standard's range is optional: the span of the terms' points
                let p: Vec<f64> = v.terms.iter().flat_map(|t| t.2.clone()).collect();
                (
                    p.iter().cloned().fold(f64::INFINITY, f64::min),
                    p.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
                )
            });
            let _ = writeln!(
                s,
                "\n[{label}{}]\nName='{n}'\nRange=[{lo} {hi}]\nNumMFs={}",
                k + 1,
                v.terms.len()
            );
            for (j, (tn, kind, p)) in v.terms.iter().enumerate() {
                let kind = if label == "Output" && sugeno && kind == "constant" {
                    "constant"
                } else {
                    kind
                };
                let ps: Vec<String> = p.iter().map(|x| format!("{x}")).collect();
                let _ = writeln!(s, "MF{}='{tn}':'{kind}',[{}]", j + 1, ps.join(" "));
            }
        }
    }
    let _ = writeln!(s, "\n[Rules]");
    let mut line_of = Vec::new();
    for (r, l) in &rules {
        match rule_line(r, &ins, &outs, &in_terms, &out_terms) {
            Ok(t) => {
                let _ = writeln!(s, "{t}");
                line_of.push(*l);
            }
            Err(e) => bad(*l, format!("RULE '{r}': {e}")),
        }
    }
    if !problems.is_empty() {
        problems.sort_by_key(|p| p.line);
        return Err(problems);
    }
    Fis::parse(&s).map_err(|p| {
        p.into_iter()
            .map(|x| FisProblem {
                line: 0,
                message: format!("as a .fis system: {}", x.message),
            })
            .collect()
    })
}

/// Writes the system as FCL: ramps, triangles and trapezoids as the standard's point lists,
/// the other functions as fuzzylite's named terms (which fuzzylite and this reader take), Sugeno
/// constants as singletons; fails for what FCL cannot hold (linear terms, wtsum, a negated
/// consequent).
pub fn to_fcl(f: &Fis) -> Result<String, String> {
    use super::fis::{AggMethod, AndMethod, Defuzz, ImpMethod, OrMethod};
    use super::fll::{ident, term_out, Idents};
    let mut s = String::new();
    let names = Idents::of(f);
    let _ = writeln!(s, "FUNCTION_BLOCK {}\n", ident(&f.name, &mut Vec::new()));
    for (head, vars) in [("VAR_INPUT", &names.ins), ("VAR_OUTPUT", &names.outs)] {
        let _ = writeln!(s, "{head}");
        for n in vars {
            let _ = writeln!(s, "  {n} : REAL;");
        }
        let _ = writeln!(s, "END_VAR\n");
    }
    let defuzz = match f.defuzz {
        Defuzz::Centroid => "COG",
        Defuzz::Bisector => "COA",
        Defuzz::Mom => "MM",
        Defuzz::Som => "LM",
        Defuzz::Lom => "RM",
        Defuzz::WtAver => "COGS",
        Defuzz::WtSum => return Err("wtsum has no FCL method".into()),
    };
    for (block, vars, var_names, term_names) in [
        ("FUZZIFY", &f.inputs, &names.ins, &names.in_terms),
        ("DEFUZZIFY", &f.outputs, &names.outs, &names.out_terms),
    ] {
        for ((v, n), terms) in vars.iter().zip(var_names).zip(term_names) {
            let _ = writeln!(
                s,
                "{block} {n}\n  RANGE := ({} .. {});",
                v.range[0], v.range[1]
            );
            for (t, tn) in v.terms.iter().zip(terms) {
                let (kind, p) = t.mf.to_matlab();
                let body = match kind {
                    "trimf" => format!("({}, 0) ({}, 1) ({}, 0)", p[0], p[1], p[2]),
                    "trapmf" => format!("({}, 0) ({}, 1) ({}, 1) ({}, 0)", p[0], p[1], p[2], p[3]),
                    "linsmf" => format!("({}, 0) ({}, 1)", p[0], p[1]),
                    "linzmf" => format!("({}, 1) ({}, 0)", p[0], p[1]),
                    "constant" => format!("{}", p[0]),
                    "linear" => return Err(format!("{n} {tn}: linear terms have no FCL form")),
                    _ => {
                        let (fl, q) = term_out(&t.mf)?;
                        let q: Vec<String> = q.iter().map(|x| format!("{x}")).collect();
                        format!("{fl} {}", q.join(" "))
                    }
                };
                let _ = writeln!(s, "  TERM {tn} := {body};");
            }
            if block == "DEFUZZIFY" {
                let _ = writeln!(s, "  METHOD : {defuzz};");
            }
            let _ = writeln!(s, "END_{block}\n");
        }
    }
    let _ = writeln!(s, "RULEBLOCK rules");
    let _ = writeln!(
        s,
        "  AND : {};",
        if f.and_method == AndMethod::Prod {
            "PROD"
        } else {
            "MIN"
        }
    );
    let _ = writeln!(
        s,
        "  OR : {};",
        if f.or_method == OrMethod::Probor {
            "ASUM"
        } else {
            "MAX"
        }
    );
    let _ = writeln!(
        s,
        "  ACT : {};",
        if f.imp_method == ImpMethod::Prod {
            "PROD"
        } else {
            "MIN"
        }
    );
    let _ = writeln!(
        s,
        "  ACCU : {};",
        match f.agg_method {
            AggMethod::Max => "MAX",
            AggMethod::Sum => "BSUM",
            AggMethod::Probor => "ASUM",
        }
    );
    for (k, r) in f.rules.iter().enumerate() {
        let (ifs, thens) = names.clauses(k, r, ("IS", "NOT", "FCL"))?;
        let with = if r.weight == 1.0 {
            String::new()
        } else {
            format!(" WITH {}", r.weight)
        };
        let _ = writeln!(
            s,
            "  RULE {} : IF {} THEN {}{with};",
            k + 1,
            ifs.join(if r.or { " OR " } else { " AND " }),
            thens.join(" AND ")
        );
    }
    let _ = writeln!(s, "END_RULEBLOCK\n\nEND_FUNCTION_BLOCK");
    Ok(s)
}

/// The text after the first `sep` (or after `:=`), trimmed.
fn after(text: &str, sep: char) -> &str {
    text.split_once(":=")
        .or_else(|| text.split_once(sep))
        .map_or("", |x| x.1)
        .trim()
}

/// `RANGE := (0 .. 10)`.
fn range_of(text: &str) -> Option<(f64, f64)> {
    let inner = after(text, ':')
        .trim()
        .strip_prefix('(')?
        .strip_suffix(')')?;
    let (a, b) = inner.split_once("..")?;
    let (a, b) = (a.trim().parse::<f64>().ok()?, b.trim().parse::<f64>().ok()?);
    (a < b).then_some((a, b))
}

/// `TERM name := (x1, y1) (x2, y2) ...`, `TERM name := 5` (a singleton) or fuzzylite's
/// `TERM name := Triangle 0 1 2`: the name and the MATLAB type and parameters.
fn term_of(text: &str) -> Result<(String, String, Vec<f64>), String> {
    let (left, right) = text.split_once(":=").ok_or("a TERM needs ':='")?;
    let name = left
        .split_whitespace()
        .nth(1)
        .ok_or("a TERM needs a name")?
        .to_string();
    let right = right.trim();
    if let Ok(v) = right.parse::<f64>() {
        return Ok((name, "constant".into(), vec![v]));
    }
    if !right.starts_with('(') {
        // fuzzylite's named terms, as its FLL has them
        let mut w = right.split_whitespace();
        let kind = w.next().unwrap_or("");
        let p: Vec<f64> = w
            .map(|x| x.parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| format!("TERM {name}: parameters must be numbers"))?;
        let mf = super::fll::term_in_matlab(kind, &p).map_err(|e| format!("TERM {name}: {e}"))?;
        return Ok((name, mf.0.to_string(), mf.1));
    }
    let pts: Vec<(f64, f64)> = right
        .split(')')
        .map(|p| p.trim().trim_start_matches('('))
        .filter(|p| !p.is_empty())
        .map(|p| {
            let (x, y) = p
                .split_once(',')
                .ok_or(format!("TERM {name}: a point is (x, y), got '({p})'"))?;
            Ok((
                x.trim()
                    .parse::<f64>()
                    .map_err(|_| format!("TERM {name}: '{x}' is not a number"))?,
                y.trim()
                    .parse::<f64>()
                    .map_err(|_| format!("TERM {name}: '{y}' is not a number"))?,
            ))
        })
        .collect::<Result<_, String>>()?;
    let ys: Vec<f64> = pts.iter().map(|p| p.1).collect();
    let xs: Vec<f64> = pts.iter().map(|p| p.0).collect();
    let shape = match ys.as_slice() {
        [0.0, 1.0] => ("linsmf", xs.clone()),
        [1.0, 0.0] => ("linzmf", xs.clone()),
        [0.0, 1.0, 0.0] => ("trimf", xs.clone()),
        [1.0, 1.0, 0.0] => ("trapmf", vec![xs[0], xs[0], xs[1], xs[2]]),
        [0.0, 1.0, 1.0] => ("trapmf", vec![xs[0], xs[1], xs[2], xs[2]]),
        [0.0, 1.0, 1.0, 0.0] => ("trapmf", xs.clone()),
        _ => {
            return Err(format!(
                "TERM {name}: the points {pts:?} are no MATLAB shape (ramp, triangle or trapezoid)"
            ))
        }
    };
    Ok((name, shape.0.into(), shape.1))
}

/// `IF a IS x AND b IS NOT y THEN c IS z WITH 0.5` as a `.fis` rule line.
fn rule_line(
    r: &str,
    ins: &[String],
    outs: &[String],
    in_terms: &[Vec<String>],
    out_terms: &[Vec<String>],
) -> Result<String, String> {
    let words: Vec<&str> = r.split_whitespace().collect();
    let up: Vec<String> = words.iter().map(|w| w.to_ascii_uppercase()).collect();
    if up.first().map(String::as_str) != Some("IF") {
        return Err("a rule starts with IF".into());
    }
    let then = up
        .iter()
        .position(|w| w == "THEN")
        .ok_or("a rule needs THEN")?;
    let with = up.iter().position(|w| w == "WITH");
    let weight = match with {
        Some(k) => words
            .get(k + 1)
            .and_then(|w| w.parse::<f64>().ok())
            .ok_or("WITH needs a number")?,
        None => 1.0,
    };
    let (has_and, has_or) = (
        up[..then].contains(&"AND".to_string()),
        up[..then].contains(&"OR".to_string()),
    );
    if has_and && has_or {
        return Err("it mixes AND with OR; a MATLAB rule has one connective".into());
    }
    if r.contains('(') {
        return Err("parentheses have no MATLAB form".into());
    }
    // the clauses: `var IS [NOT] term`, split at the connective
    let clauses = |from: usize, to: usize, sep: &str| -> Vec<Vec<&str>> {
        let mut out = vec![Vec::new()];
        for k in from..to {
            if up[k] == sep {
                out.push(Vec::new());
            } else {
                out.last_mut().unwrap().push(words[k]);
            }
        }
        out
    };
    let index = |c: &[&str],
                 vars: &[String],
                 terms: &[Vec<String>]|
     -> Result<(usize, i32), String> {
        let (v, neg, t) = match c {
            [v, is, t] if is.eq_ignore_ascii_case("IS") => (*v, false, *t),
            [v, is, not, t] if is.eq_ignore_ascii_case("IS") && not.eq_ignore_ascii_case("NOT") => {
                (*v, true, *t)
            }
            _ => return Err(format!("'{}' is not 'variable IS [NOT] term'", c.join(" "))),
        };
        let j = vars
            .iter()
            .position(|x| x == v)
            .ok_or(format!("no variable '{v}'"))?;
        let k = terms[j]
            .iter()
            .position(|x| x == t)
            .ok_or(format!("{v} has no term '{t}'"))? as i32
            + 1;
        Ok((j, if neg { -k } else { k }))
    };
    let mut a = vec![0; ins.len()];
    for c in clauses(1, then, if has_or { "OR" } else { "AND" }) {
        let (j, k) = index(&c, ins, in_terms)?;
        a[j] = k;
    }
    let mut q = vec![0; outs.len()];
    for c in clauses(then + 1, with.unwrap_or(words.len()), "AND") {
        let (j, k) = index(&c, outs, out_terms)?;
        q[j] = k;
    }
    let join = |v: &[i32]| {
        v.iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    Ok(format!(
        "{}, {} ({weight}) : {}",
        join(&a),
        join(&q),
        if has_or { 2 } else { 1 }
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tipper of the standard's examples (and of fuzzylite's), in FCL, against the same
    /// system written as a MATLAB .fis by hand.
    #[test]
    fn the_tipper_reads_as_its_fis() {
        let fcl = "FUNCTION_BLOCK tipper\n(* the standard's example *)\nVAR_INPUT\n  service : REAL;\n  food : REAL;\nEND_VAR\nVAR_OUTPUT\n  tip : REAL;\nEND_VAR\nFUZZIFY service\n  RANGE := (0 .. 10);\n  TERM poor := (0, 1) (4, 0);\n  TERM good := (1, 0) (4, 1) (6, 1) (9, 0);\n  TERM excellent := (6, 0) (9, 1);\nEND_FUZZIFY\nFUZZIFY food\n  RANGE := (0 .. 10);\n  TERM rancid := Triangle 0 0 3;\n  TERM delicious := (7, 0) (10, 1);\nEND_FUZZIFY\nDEFUZZIFY tip\n  RANGE := (0 .. 30);\n  TERM cheap := (0, 0) (5, 1) (10, 0);\n  TERM average := (10, 0) (15, 1) (20, 0);\n  TERM generous := (20, 0) (25, 1) (30, 0);\n  METHOD : COG;\n  DEFAULT := 0;\nEND_DEFUZZIFY\nRULEBLOCK No1\n  AND : MIN;\n  OR : MAX;\n  ACT : MIN;\n  ACCU : MAX;\n  RULE 1 : IF service IS poor OR food IS rancid THEN tip IS cheap;\n  RULE 2 : IF service IS good THEN tip IS average;\n  RULE 3 : IF service IS excellent AND food IS NOT rancid THEN tip IS generous WITH 0.5;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
        let fis = "[System]\nName='tipper'\nType='mamdani'\nNumInputs=2\nNumOutputs=1\nNumRules=3\nAndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n[Input1]\nName='service'\nRange=[0 10]\nNumMFs=3\nMF1='poor':'linzmf',[0 4]\nMF2='good':'trapmf',[1 4 6 9]\nMF3='excellent':'linsmf',[6 9]\n[Input2]\nName='food'\nRange=[0 10]\nNumMFs=2\nMF1='rancid':'trimf',[0 0 3]\nMF2='delicious':'linsmf',[7 10]\n[Output1]\nName='tip'\nRange=[0 30]\nNumMFs=3\nMF1='cheap':'trimf',[0 5 10]\nMF2='average':'trimf',[10 15 20]\nMF3='generous':'trimf',[20 25 30]\n[Rules]\n1 1, 1 (1) : 2\n2 0, 2 (1) : 1\n3 -1, 3 (0.5) : 1\n";
        assert_eq!(parse_fcl(fcl).unwrap(), Fis::parse(fis).unwrap());
        assert_eq!(Fis::read_any(fcl).unwrap().0, Fis::parse(fis).unwrap());
    }

    /// Every preset and every Mamdani golden system written as FCL reads back as itself (its
    /// names as identifiers; a one-antecedent rule's connective is moot).
    #[test]
    fn fcl_round_trip() {
        let golden = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/fis");
        let mut texts: Vec<String> = crate::presets::names("fis")
            .iter()
            .map(|n| crate::presets::get("fis", n).unwrap().to_string())
            .collect();
        for n in [
            "mamdani_tip_calculator",
            "matlab_formats",
            "heart_disease_risk",
        ] {
            texts.push(std::fs::read_to_string(golden.join(format!("{n}.fis"))).unwrap());
        }
        for t in texts {
            let f = Fis::parse(&t).unwrap();
            let fcl = to_fcl(&f).unwrap_or_else(|e| panic!("{}: {e}", f.name));
            let back = parse_fcl(&fcl).unwrap_or_else(|p| panic!("{}: {p:?}", f.name));
            let norm = |rules: &[super::super::fis::Rule]| {
                rules
                    .iter()
                    .map(super::super::fis::Rule::normalised)
                    .collect::<Vec<_>>()
            };
            assert!(norm(&back.rules) == norm(&f.rules), "{}: rules", f.name);
            assert_eq!(back.method_names(), f.method_names(), "{}", f.name);
            for (a, b) in back
                .inputs
                .iter()
                .chain(&back.outputs)
                .zip(f.inputs.iter().chain(&f.outputs))
            {
                assert_eq!(a.range, b.range, "{}", f.name);
                assert!(
                    a.terms
                        .iter()
                        .map(|t| &t.mf)
                        .eq(b.terms.iter().map(|t| &t.mf)),
                    "{} {}: terms",
                    f.name,
                    b.name
                );
            }
        }
    }

    #[test]
    fn what_matlab_cannot_hold_is_named() {
        let fcl = "FUNCTION_BLOCK f\nVAR_INPUT\n x : REAL;\nEND_VAR\nVAR_OUTPUT\n y : REAL;\nEND_VAR\nFUZZIFY x\n RANGE := (0 .. 1);\n TERM a := (0, 0) (0.2, 0.5) (1, 1);\nEND_FUZZIFY\nDEFUZZIFY y\n RANGE := (0 .. 1);\n TERM b := (0, 0) (0.5, 1) (1, 0);\n METHOD : XYZ;\nEND_DEFUZZIFY\nRULEBLOCK r\n RULE 1 : IF x IS a THEN y IS b;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
        let e = parse_fcl(fcl).unwrap_err();
        let m: Vec<String> = e.iter().map(|p| p.to_string()).collect();
        assert!(m.iter().any(|x| x.contains("are no MATLAB shape")), "{m:?}");
        assert!(
            m.iter()
                .any(|x| x.contains("METHOD : XYZ has no MATLAB equivalent")),
            "{m:?}"
        );
    }
}
