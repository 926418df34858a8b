//! fuzzylite's FLL text format, read and written, for the systems a MATLAB `.fis` can hold.
//! Terms, norms and defuzzifiers map one to one where fuzzylite has MATLAB's (its parameter
//! orders differ: `Gaussian mean sd` is `gaussmf [sd mean]`); what MATLAB cannot express (hedges
//! other than `not` and `any`, rules that mix `and` with `or`, fuzzylite-only terms) is refused
//! with a message naming it. Names are written as FLL identifiers (other characters become `_`).

use super::fis::{
    AggMethod, AndMethod, Defuzz, Fis, FisProblem, FisType, ImpMethod, OrMethod, Rule, Term,
    Variable,
};
use super::terms::MembershipFn;
use std::fmt::Write as _;

/// MATLAB's number of output samples, written as the centroid's resolution.
const RESOLUTION: usize = 101;

/// fuzzylite's term for a MATLAB function: its name and parameters in fuzzylite's order.
pub(crate) fn term_out(mf: &MembershipFn) -> Result<(&'static str, Vec<f64>), String> {
    let (kind, p) = mf.to_matlab();
    Ok(match kind {
        "trimf" => ("Triangle", p),
        "trapmf" => ("Trapezoid", p),
        "gaussmf" => ("Gaussian", vec![p[1], p[0]]),
        "gauss2mf" => ("GaussianProduct", vec![p[1], p[0], p[3], p[2]]),
        "gbellmf" => ("Bell", vec![p[2], p[0], p[1]]),
        "sigmf" => ("Sigmoid", vec![p[1], p[0]]),
        "dsigmf" => ("SigmoidDifference", vec![p[1], p[0], p[2], p[3]]),
        "psigmf" => ("SigmoidProduct", vec![p[1], p[0], p[2], p[3]]),
        "pimf" => ("PiShape", p),
        "smf" => ("SShape", p),
        "zmf" => ("ZShape", p),
        "linsmf" => ("Ramp", p),
        "linzmf" => ("Ramp", vec![p[1], p[0]]),
        "constant" => ("Constant", p),
        "linear" => ("Linear", p),
        _ => return Err(format!("{kind} has no fuzzylite term")),
    })
}

/// A MATLAB function from fuzzylite's term and parameters.
fn term_in(kind: &str, p: &[f64], n_inputs: usize) -> Result<MembershipFn, String> {
    let (matlab, q) = term_in_matlab(kind, p)?;
    MembershipFn::from_matlab(matlab, &q, n_inputs)
}

/// The MATLAB type and parameters of fuzzylite's term (FLL, and FCL's named terms).
pub fn term_in_matlab(kind: &str, p: &[f64]) -> Result<(&'static str, Vec<f64>), String> {
    let need = |n: usize| {
        if p.len() == n {
            Ok(())
        } else {
            Err(format!("{kind} takes {n} parameters, got {}", p.len()))
        }
    };
    let (matlab, q): (&str, Vec<f64>) = match kind {
        "Triangle" => ("trimf", p.to_vec()),
        "Trapezoid" => ("trapmf", p.to_vec()),
        "Gaussian" => {
            need(2)?;
            ("gaussmf", vec![p[1], p[0]])
        }
        "GaussianProduct" => {
            need(4)?;
            ("gauss2mf", vec![p[1], p[0], p[3], p[2]])
        }
        "Bell" => {
            need(3)?;
            ("gbellmf", vec![p[1], p[2], p[0]])
        }
        "Sigmoid" => {
            need(2)?;
            ("sigmf", vec![p[1], p[0]])
        }
        "SigmoidDifference" => {
            need(4)?;
            ("dsigmf", vec![p[1], p[0], p[2], p[3]])
        }
        "SigmoidProduct" => {
            need(4)?;
            ("psigmf", vec![p[1], p[0], p[2], p[3]])
        }
        "PiShape" => ("pimf", p.to_vec()),
        "SShape" => ("smf", p.to_vec()),
        "ZShape" => ("zmf", p.to_vec()),
        // rising when start < end (linsmf [start end]), else falling (linzmf [end start])
        "Ramp" => {
            need(2)?;
            if p[0] <= p[1] {
                ("linsmf", p.to_vec())
            } else {
                ("linzmf", vec![p[1], p[0]])
            }
        }
        "Constant" => ("constant", p.to_vec()),
        "Linear" => ("linear", p.to_vec()),
        _ => return Err(format!("fuzzylite's {kind} term has no MATLAB equivalent")),
    };
    Ok((matlab, q))
}

/// A name as an FLL identifier: letters, digits, `_` and `.`; others become `_`, and a clash
/// with an earlier name gets a number.
pub(crate) fn ident(name: &str, used: &mut Vec<String>) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '.' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, '_');
    }
    let base = s.clone();
    let mut k = 2;
    while used.contains(&s) {
        s = format!("{base}{k}");
        k += 1;
    }
    used.push(s.clone());
    s
}

/// A system's names as identifiers, as the FLL and FCL writers name things: the variables
/// (unique over inputs and outputs) and each variable's terms.
pub(crate) struct Idents {
    pub ins: Vec<String>,
    pub outs: Vec<String>,
    pub in_terms: Vec<Vec<String>>,
    pub out_terms: Vec<Vec<String>>,
}

impl Idents {
    pub fn of(f: &Fis) -> Idents {
        let mut used = Vec::new();
        let mut vars = |vs: &[Variable]| -> Vec<String> {
            vs.iter().map(|v| ident(&v.name, &mut used)).collect()
        };
        let (ins, outs) = (vars(&f.inputs), vars(&f.outputs));
        let terms = |vs: &[Variable]| -> Vec<Vec<String>> {
            vs.iter()
                .map(|v| {
                    let mut u = Vec::new();
                    v.terms.iter().map(|t| ident(&t.name, &mut u)).collect()
                })
                .collect()
        };
        Idents {
            ins,
            outs,
            in_terms: terms(&f.inputs),
            out_terms: terms(&f.outputs),
        }
    }

    /// Rule `k`'s clauses, `variable <is> [<not> ]term`, for its antecedents and its
    /// consequents (`format` names the language in the error: a negated consequent has none).
    pub fn clauses(
        &self,
        k: usize,
        r: &Rule,
        (is, not, format): (&str, &str, &str),
    ) -> Result<(Vec<String>, Vec<String>), String> {
        let ifs = r
            .antecedent
            .iter()
            .enumerate()
            .filter(|(_, ix)| **ix != 0)
            .map(|(j, ix)| {
                let neg = if *ix < 0 {
                    format!("{not} ")
                } else {
                    String::new()
                };
                format!(
                    "{} {is} {neg}{}",
                    self.ins[j],
                    self.in_terms[j][ix.unsigned_abs() as usize - 1]
                )
            })
            .collect();
        let mut thens = Vec::new();
        for (j, ix) in r.consequent.iter().enumerate().filter(|(_, ix)| **ix != 0) {
            if *ix < 0 {
                return Err(format!(
                    "rule {}: a negated consequent has no {format} form",
                    k + 1
                ));
            }
            thens.push(format!(
                "{} {is} {}",
                self.outs[j],
                self.out_terms[j][*ix as usize - 1]
            ));
        }
        Ok((ifs, thens))
    }
}

/// Writes the system as FLL; fails for what fuzzylite cannot hold (a negated consequent).
pub fn to_fll(f: &Fis) -> Result<String, String> {
    let mut s = String::new();
    let _ = writeln!(s, "Engine: {}", ident(&f.name, &mut Vec::new()));
    let sugeno = f.kind == FisType::Sugeno;
    let names = Idents::of(f);
    let write_terms = |s: &mut String, v: &Variable, terms: &[String]| -> Result<(), String> {
        for (t, name) in v.terms.iter().zip(terms) {
            let (kind, p) = term_out(&t.mf)?;
            let ps: Vec<String> = p.iter().map(|x| format!("{x}")).collect();
            let _ = writeln!(s, "  term: {name} {kind} {}", ps.join(" "));
        }
        Ok(())
    };
    for ((v, n), terms) in f.inputs.iter().zip(&names.ins).zip(&names.in_terms) {
        let _ = writeln!(
            s,
            "InputVariable: {n}\n  enabled: true\n  range: {} {}\n  lock-range: false",
            v.range[0], v.range[1]
        );
        write_terms(&mut s, v, terms)?;
    }
    let [and, or, imp, agg, defuzz] = fll_methods(f);
    for ((v, n), terms) in f.outputs.iter().zip(&names.outs).zip(&names.out_terms) {
        let defuzzifier = if sugeno {
            format!("{defuzz} Automatic")
        } else {
            format!("{defuzz} {RESOLUTION}")
        };
        let _ = writeln!(s, "OutputVariable: {n}\n  enabled: true\n  range: {} {}\n  lock-range: false\n  aggregation: {}\n  defuzzifier: {defuzzifier}\n  default: nan\n  lock-previous: false", v.range[0], v.range[1], if sugeno { "none" } else { agg });
        write_terms(&mut s, v, terms)?;
    }
    let _ = writeln!(s, "RuleBlock: rules\n  enabled: true\n  conjunction: {and}\n  disjunction: {or}\n  implication: {}\n  activation: General", if sugeno { "none" } else { imp });
    for (k, r) in f.rules.iter().enumerate() {
        let (ifs, thens) = names.clauses(k, r, ("is", "not", "FLL"))?;
        let join = if r.or { " or " } else { " and " };
        let _ = writeln!(
            s,
            "  rule: if {} then {} with {}",
            ifs.join(join),
            thens.join(" and "),
            r.weight
        );
    }
    Ok(s)
}

/// The FLL names of the system's conjunction, disjunction, implication, aggregation and
/// defuzzifier.
fn fll_methods(f: &Fis) -> [&'static str; 5] {
    [
        if f.and_method == AndMethod::Prod {
            "AlgebraicProduct"
        } else {
            "Minimum"
        },
        if f.or_method == OrMethod::Probor {
            "AlgebraicSum"
        } else {
            "Maximum"
        },
        if f.imp_method == ImpMethod::Prod {
            "AlgebraicProduct"
        } else {
            "Minimum"
        },
        match f.agg_method {
            AggMethod::Max => "Maximum",
            AggMethod::Sum => "UnboundedSum",
            AggMethod::Probor => "AlgebraicSum",
        },
        match f.defuzz {
            Defuzz::Centroid => "Centroid",
            Defuzz::Bisector => "Bisector",
            Defuzz::Mom => "MeanOfMaximum",
            Defuzz::Lom => "LargestOfMaximum",
            Defuzz::Som => "SmallestOfMaximum",
            Defuzz::WtAver => "WeightedAverage",
            Defuzz::WtSum => "WeightedSum",
        },
    ]
}

/// One variable as read, with the line of each term.
struct RawVar {
    name: String,
    line: usize,
    range: Option<[f64; 2]>,
    terms: Vec<(String, String, Vec<f64>, usize)>,
    aggregation: Option<(String, usize)>,
    defuzzifier: Option<(String, usize)>,
}

/// Reads FLL text. Every problem is returned, each with its line.
pub fn parse_fll(text: &str) -> Result<Fis, Vec<FisProblem>> {
    let mut problems = Vec::new();
    let mut bad = |line: usize, message: String| problems.push(FisProblem { line, message });
    let mut name = String::new();
    let (mut inputs, mut outputs): (Vec<RawVar>, Vec<RawVar>) = (Vec::new(), Vec::new());
    let mut block: std::collections::HashMap<String, (String, usize)> = Default::default();
    let mut rules: Vec<(String, usize)> = Vec::new();
    #[derive(PartialEq)]
    enum In {
        None,
        Input,
        Output,
        Rules,
    }
    let mut at = In::None;
    for (i, raw) in text.lines().enumerate() {
        let ln = i + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let Some((key, value)) = line.split_once(':') else {
            bad(ln, format!("expected 'key: value', got '{line}'"));
            continue;
        };
        let value = value.trim();
        let var = |value: &str| RawVar {
            name: value.to_string(),
            line: ln,
            range: None,
            terms: Vec::new(),
            aggregation: None,
            defuzzifier: None,
        };
        match key.trim() {
            "Engine" => name = value.to_string(),
            "InputVariable" => {
                inputs.push(var(value));
                at = In::Input;
            }
            "OutputVariable" => {
                outputs.push(var(value));
                at = In::Output;
            }
            "RuleBlock" => {
                if at == In::Rules {
                    bad(
                        ln,
                        "a second RuleBlock: MATLAB's systems have one rule list".into(),
                    );
                }
                at = In::Rules;
            }
            "description" | "enabled" | "lock-range" | "lock-previous" | "default"
            | "activation" => {}
            "rule" if at == In::Rules => rules.push((value.to_string(), ln)),
            k @ ("conjunction" | "disjunction" | "implication") if at == In::Rules => {
                block.insert(k.to_string(), (value.to_string(), ln));
            }
            k => {
                let v = match at {
                    In::Input => inputs.last_mut(),
                    In::Output => outputs.last_mut(),
                    _ => None,
                };
                let Some(v) = v else {
                    bad(ln, format!("'{k}' outside a variable or rule block"));
                    continue;
                };
                match k {
                    "range" => {
                        let n: Vec<Option<f64>> =
                            value.split_whitespace().map(|x| x.parse().ok()).collect();
                        match n.as_slice() {
                            [Some(a), Some(b)] if a < b => v.range = Some([*a, *b]),
                            _ => bad(
                                ln,
                                format!("range must be two numbers, low then high, got '{value}'"),
                            ),
                        }
                    }
                    "term" => {
                        let mut w = value.split_whitespace();
                        let (Some(tname), Some(kind)) = (w.next(), w.next()) else {
                            bad(ln, format!("a term needs a name and a type, got '{value}'"));
                            continue;
                        };
                        let p: Result<Vec<f64>, _> = w.map(|x| x.parse::<f64>()).collect();
                        match p {
                            Ok(p) => v.terms.push((tname.to_string(), kind.to_string(), p, ln)),
                            Err(_) => bad(
                                ln,
                                format!("term {tname}: parameters must be numbers, got '{value}'"),
                            ),
                        }
                    }
                    "aggregation" => v.aggregation = Some((value.to_string(), ln)),
                    "defuzzifier" => v.defuzzifier = Some((value.to_string(), ln)),
                    _ => bad(ln, format!("unknown key '{k}'")),
                }
            }
        }
    }
    let n_in = inputs.len();
    let sugeno = outputs
        .iter()
        .any(|v| v.terms.iter().any(|t| t.1 == "Constant" || t.1 == "Linear"));
    let build = |raw: &[RawVar], bad: &mut dyn FnMut(usize, String)| -> Vec<Variable> {
        raw.iter()
            .map(|v| {
                let terms = v
                    .terms
                    .iter()
                    .map(|(tn, kind, p, l)| Term {
                        name: tn.clone(),
                        mf: term_in(kind, p, n_in).unwrap_or_else(|e| {
                            bad(*l, format!("term {tn}: {e}"));
                            MembershipFn::Constant { value: 0.0 }
                        }),
                    })
                    .collect();
                let range = v.range.unwrap_or_else(|| {
                    bad(v.line, format!("variable {} has no range", v.name));
                    [0.0, 1.0]
                });
                Variable {
                    name: v.name.clone(),
                    range,
                    terms,
                }
            })
            .collect()
    };
    let fis_inputs = build(&inputs, &mut bad);
    let fis_outputs = build(&outputs, &mut bad);
    if fis_outputs.is_empty() {
        bad(0, "no OutputVariable".into());
    }
    // the norms and the first output's aggregation and defuzzifier (MATLAB has one of each)
    let pick =
        |key: &str, table: &[(&str, u8)], default: u8, bad: &mut dyn FnMut(usize, String)| -> u8 {
            match block.get(key) {
                Some((v, l)) if v != "none" => table
                    .iter()
                    .find(|(n, _)| n == v)
                    .map(|x| x.1)
                    .unwrap_or_else(|| {
                        bad(
                            *l,
                            format!(
                                "{key} '{v}' has no MATLAB equivalent (one of {:?})",
                                table.iter().map(|x| x.0).collect::<Vec<_>>()
                            ),
                        );
                        default
                    }),
                _ => default,
            }
        };
    let and = pick(
        "conjunction",
        &[("Minimum", 0), ("AlgebraicProduct", 1)],
        0,
        &mut bad,
    );
    let or = pick(
        "disjunction",
        &[("Maximum", 0), ("AlgebraicSum", 1)],
        0,
        &mut bad,
    );
    let imp = pick(
        "implication",
        &[("Minimum", 0), ("AlgebraicProduct", 1)],
        0,
        &mut bad,
    );
    let first = outputs.first();
    let agg = match first.and_then(|v| v.aggregation.as_ref()) {
        Some((v, _)) if v == "none" || v == "Maximum" => AggMethod::Max,
        Some((v, _)) if v == "AlgebraicSum" => AggMethod::Probor,
        Some((v, _)) if v == "UnboundedSum" => AggMethod::Sum,
        Some((v, l)) => {
            bad(*l, format!("aggregation '{v}' has no MATLAB equivalent (Maximum, AlgebraicSum, UnboundedSum)"));
            AggMethod::Max
        }
        None => AggMethod::Max,
    };
    let defuzz = match first.and_then(|v| v.defuzzifier.as_ref()) {
        Some((v, l)) => match v.split_whitespace().next().unwrap_or("") {
            "Centroid" => Defuzz::Centroid,
            "Bisector" => Defuzz::Bisector,
            "MeanOfMaximum" => Defuzz::Mom,
            "LargestOfMaximum" => Defuzz::Lom,
            "SmallestOfMaximum" => Defuzz::Som,
            "WeightedAverage" => Defuzz::WtAver,
            "WeightedSum" => Defuzz::WtSum,
            d => {
                bad(*l, format!("defuzzifier '{d}' has no MATLAB equivalent"));
                Defuzz::Centroid
            }
        },
        None if sugeno => Defuzz::WtAver,
        None => Defuzz::Centroid,
    };
    let mut fis_rules = Vec::new();
    for (text, l) in &rules {
        match parse_rule(text, &fis_inputs, &fis_outputs) {
            Ok(r) => fis_rules.push(r),
            Err(e) => bad(*l, format!("rule '{text}': {e}")),
        }
    }
    if !problems.is_empty() {
        problems.sort_by_key(|p| p.line);
        return Err(problems);
    }
    let f = Fis {
        name,
        kind: if sugeno {
            FisType::Sugeno
        } else {
            FisType::Mamdani
        },
        and_method: if and == 1 {
            AndMethod::Prod
        } else {
            AndMethod::Min
        },
        or_method: if or == 1 {
            OrMethod::Probor
        } else {
            OrMethod::Max
        },
        imp_method: if imp == 1 {
            ImpMethod::Prod
        } else {
            ImpMethod::Min
        },
        agg_method: agg,
        defuzz,
        inputs: fis_inputs,
        outputs: fis_outputs,
        rules: fis_rules,
    };
    // the checks of a .fis file (order of break points, Sugeno terms, ...) apply as well
    Fis::parse(&f.to_fis_string())
}

/// `if A is [not] x and B is y then C is z [and D is w] [with W]`.
fn parse_rule(text: &str, ins: &[Variable], outs: &[Variable]) -> Result<Rule, String> {
    let t = text.trim();
    let body = t.strip_prefix("if ").ok_or("a rule starts with 'if'")?;
    let (body, weight) = match body.rsplit_once(" with ") {
        Some((b, w)) => (
            b,
            w.trim()
                .parse::<f64>()
                .map_err(|_| format!("weight '{w}' is not a number"))?,
        ),
        None => (body, 1.0),
    };
    if !(0.0..=1.0).contains(&weight) {
        return Err(format!("weight must be in [0, 1], got {weight}"));
    }
    let (ante, cons) = body.split_once(" then ").ok_or("a rule needs 'then'")?;
    if ante.contains('(') {
        return Err("parentheses have no MATLAB form (one connective per rule)".into());
    }
    let words: Vec<&str> = ante.split_whitespace().collect();
    let (has_and, has_or) = (words.contains(&"and"), words.contains(&"or"));
    if has_and && has_or {
        return Err("it mixes 'and' with 'or'; a MATLAB rule has one connective".into());
    }
    let index =
        |vars: &[Variable], clause: &str, negatable: bool| -> Result<(usize, i32), String> {
            let w: Vec<&str> = clause.split_whitespace().collect();
            let (var, rest) = match w.as_slice() {
                [v, "is", rest @ ..] if !rest.is_empty() => (*v, rest),
                _ => return Err(format!("'{clause}' is not 'variable is term'")),
            };
            let j = vars
                .iter()
                .position(|x| x.name == var)
                .ok_or(format!("no variable '{var}'"))?;
            let (neg, term) = match rest {
                ["not", t] if negatable => (true, *t),
                ["any"] => return Ok((j, 0)),
                [t] => (false, *t),
                _ => {
                    return Err(format!(
                        "'{}': hedges other than 'not' and 'any' have no MATLAB form",
                        rest.join(" ")
                    ))
                }
            };
            let k = vars[j]
                .terms
                .iter()
                .position(|x| x.name == term)
                .ok_or(format!("{var} has no term '{term}'"))? as i32
                + 1;
            Ok((j, if neg { -k } else { k }))
        };
    let sep = if has_or { " or " } else { " and " };
    let mut antecedent = vec![0; ins.len()];
    for clause in ante.split(sep) {
        let (j, k) = index(ins, clause, true)?;
        antecedent[j] = k;
    }
    let mut consequent = vec![0; outs.len()];
    for clause in cons.split(" and ") {
        let (j, k) = index(outs, clause, false)?;
        consequent[j] = k;
    }
    Ok(Rule {
        antecedent,
        consequent,
        weight,
        or: has_or,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every preset and every golden system with FLL names (no renaming needed) reads back
    /// from its FLL as itself; D1's names (High+, VL[SPEEDY]) come back as identifiers, the
    /// rest identical.
    #[test]
    fn fll_round_trip() {
        for name in crate::presets::names("fis") {
            let f = Fis::parse(crate::presets::get("fis", name).unwrap()).unwrap();
            let back = parse_fll(&to_fll(&f).unwrap()).unwrap_or_else(|p| panic!("{name}: {p:?}"));
            // a rule with one antecedent has no connective to write
            let norm = |rules: &[Rule]| rules.iter().map(Rule::normalised).collect::<Vec<_>>();
            assert!(
                norm(&back.rules) == norm(&f.rules),
                "{name}: the rules differ"
            );
            assert_eq!(back.method_names(), f.method_names(), "{name}");
            for (a, b) in back
                .inputs
                .iter()
                .chain(&back.outputs)
                .zip(f.inputs.iter().chain(&f.outputs))
            {
                assert_eq!(a.range, b.range, "{name}");
                let (ma, mb): (Vec<_>, Vec<_>) = (
                    a.terms.iter().map(|t| &t.mf).collect(),
                    b.terms.iter().map(|t| &t.mf).collect(),
                );
                assert_eq!(ma, mb, "{name}");
            }
        }
    }

    #[test]
    fn what_matlab_cannot_hold_is_named() {
        let base = "Engine: e\nInputVariable: x\n  range: 0 1\n  term: a Triangle 0 0.5 1\n  term: b Rectangle 0 1\nOutputVariable: y\n  range: 0 1\n  aggregation: Maximum\n  defuzzifier: Centroid 100\n  term: c Triangle 0 0.5 1\nRuleBlock: r\n  conjunction: Minimum\n  disjunction: Maximum\n  implication: Minimum\n  rule: if x is very a then y is c\n  rule: if x is a and x is a or x is a then y is c\n";
        let e = parse_fll(base).unwrap_err();
        let msgs: Vec<String> = e.iter().map(|p| p.to_string()).collect();
        assert_eq!(msgs.len(), 3, "{msgs:?}");
        assert!(
            msgs[0].contains("line 5: term b: fuzzylite's Rectangle term has no MATLAB equivalent"),
            "{msgs:?}"
        );
        assert!(
            msgs[1].contains("hedges other than 'not' and 'any'"),
            "{msgs:?}"
        );
        assert!(msgs[2].contains("mixes 'and' with 'or'"), "{msgs:?}");
    }
}
