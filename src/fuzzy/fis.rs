//! The fuzzy inference system and the MATLAB `.fis` text format (read and write).
//!
//! The reader accepts every layout MATLAB writes (quoted or unquoted names, names with brackets,
//! slashes or spaces such as `VL[SPEEDY]`, `%`/`#` comments, Windows line endings) and reports
//! every problem of a file at once, each with its 1-based line number.

pub use super::norms::{AggMethod, AndMethod, ImpMethod, OrMethod};
use super::terms::MembershipFn;
use std::fmt::Write as _;

/// The values each method key accepts.
pub const AND_METHODS: &[&str] = &["min", "prod"];
pub const OR_METHODS: &[&str] = &["max", "probor"];
pub const IMP_METHODS: &[&str] = &["min", "prod"];
pub const AGG_METHODS: &[&str] = &["max", "sum", "probor"];
/// centroid to som for Mamdani systems, wtaver and wtsum for Sugeno ones
pub const DEFUZZ_METHODS: &[&str] = &[
    "centroid", "bisector", "mom", "lom", "som", "wtaver", "wtsum",
];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FisType {
    Mamdani,
    Sugeno,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Defuzz {
    Centroid,
    Bisector,
    Mom,
    Lom,
    Som,
    WtAver,
    WtSum,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    pub name: String,
    pub mf: MembershipFn,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub range: [f64; 2],
    pub terms: Vec<Term>,
}

/// One rule: antecedent term per input (1-based; 0 = not used; negative = NOT),
/// consequent term per output (same convention), weight, and connection.
#[derive(Clone, Debug, PartialEq)]
pub struct Rule {
    pub antecedent: Vec<i32>,
    pub consequent: Vec<i32>,
    pub weight: f64,
    /// true = OR (connection 2), false = AND (connection 1).
    pub or: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Fis {
    pub name: String,
    pub kind: FisType,
    pub and_method: AndMethod,
    pub or_method: OrMethod,
    pub imp_method: ImpMethod,
    pub agg_method: AggMethod,
    pub defuzz: Defuzz,
    pub inputs: Vec<Variable>,
    pub outputs: Vec<Variable>,
    pub rules: Vec<Rule>,
}

/// A problem found in a `.fis` file; `line` is 1-based (0 = the file as a whole).
#[derive(Clone, Debug, PartialEq)]
pub struct FisProblem {
    pub line: usize,
    pub message: String,
}

impl std::fmt::Display for FisProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line > 0 {
            write!(f, "line {}: {}", self.line, self.message)
        } else {
            write!(f, "{}", self.message)
        }
    }
}

/// Joins problems into one message, one per line.
pub fn problems_to_string(p: &[FisProblem]) -> String {
    p.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join("\n")
}

#[derive(Default)]
struct RawSection {
    header: String,
    line: usize,
    keys: Vec<(String, String, usize)>,
    rule_lines: Vec<(String, usize)>,
}

fn unquote(v: &str) -> String {
    let v = v.trim();
    if v.len() >= 2
        && (v.starts_with('\'') && v.ends_with('\'') || v.starts_with('"') && v.ends_with('"'))
    {
        v[1..v.len() - 1].to_string()
    } else {
        v.to_string()
    }
}

/// A number as MATLAB writes it; `f64`'s parser also reads inf, -inf and nan in any case
/// (and "infinity"). (Lower-casing every token first allocated a string per number: two
/// thirds of the time to read D1's 105 rules, which a sweep does once per run.)
fn parse_number(s: &str) -> Option<f64> {
    s.trim().parse::<f64>().ok()
}

fn parse_vector(s: &str) -> Result<Vec<f64>, String> {
    let t = s.trim();
    let inner = t
        .strip_prefix('[')
        .and_then(|x| x.strip_suffix(']'))
        .ok_or_else(|| format!("expected a vector in brackets like [0 1], got '{t}'"))?;
    let mut out = Vec::new();
    for tok in inner
        .split(|c: char| c.is_whitespace() || c == ',' || c == ';')
        .filter(|x| !x.is_empty())
    {
        out.push(parse_number(tok).ok_or_else(|| format!("'{tok}' is not a number"))?);
    }
    Ok(out)
}

/// Parses `'name':'type',[p1 p2 ...]` (quotes optional around name and type).
fn parse_mf_value(v: &str) -> Result<(String, String, Vec<f64>), String> {
    let v = v.trim();
    // name: quoted (may contain ':') or up to the first ':'
    let (name, rest) = if let Some(q) = v.chars().next().filter(|c| *c == '\'' || *c == '"') {
        let end = v[1..].find(q).ok_or("unterminated quote in MF name")? + 1;
        (v[1..end].to_string(), v[end + 1..].trim_start())
    } else {
        let i = v.find(':').ok_or("expected 'name':'type',[params]")?;
        (v[..i].trim().to_string(), &v[i..])
    };
    let rest = rest
        .strip_prefix(':')
        .ok_or("expected ':' after the MF name")?
        .trim_start();
    let comma = rest
        .find(',')
        .ok_or("expected ',' between the MF type and its parameters")?;
    let kind = unquote(&rest[..comma]).to_ascii_lowercase();
    let params = parse_vector(&rest[comma + 1..])?;
    Ok((name, kind, params))
}

/// Parses a rule line `i1 i2 ... , o1 ... (w) : c` (the comma is optional in old files).
fn parse_rule(line: &str, ni: usize, no: usize) -> Result<Rule, String> {
    let (body, conn) = line
        .rsplit_once(':')
        .ok_or("expected ': connection' at the end of the rule")?;
    let conn = conn.trim();
    let or = match conn {
        "1" => false,
        "2" => true,
        _ => {
            return Err(format!(
                "connection must be 1 (AND) or 2 (OR), got '{conn}'"
            ))
        }
    };
    let open = body.rfind('(').ok_or("expected '(weight)' in the rule")?;
    let close = body
        .rfind(')')
        .filter(|c| *c > open)
        .ok_or("expected ')' after the weight")?;
    let wtxt = body[open + 1..close].trim();
    let weight = parse_number(wtxt).ok_or_else(|| format!("weight '{wtxt}' is not a number"))?;
    if !(0.0..=1.0).contains(&weight) {
        return Err(format!("weight must be in [0, 1], got {weight}"));
    }
    let idx_txt = &body[..open];
    let mut nums = Vec::new();
    for tok in idx_txt
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|x| !x.is_empty())
    {
        // (integers, as MATLAB writes them, read as such; "2.0" and the like as numbers)
        let v = match tok.parse::<i32>() {
            Ok(i) => i as f64,
            Err(_) => parse_number(tok).ok_or_else(|| format!("index '{tok}' is not a number"))?,
        };
        if v.fract() != 0.0 || v.abs() > 1e6 {
            return Err(format!("index '{tok}' is not an integer"));
        }
        nums.push(v as i32);
    }
    if nums.len() != ni + no {
        return Err(format!(
            "expected {} indices ({ni} inputs + {no} outputs), got {}",
            ni + no,
            nums.len()
        ));
    }
    Ok(Rule {
        antecedent: nums[..ni].to_vec(),
        consequent: nums[ni..].to_vec(),
        weight,
        or,
    })
}

impl Fis {
    /// Reads a MATLAB `.fis` text. On failure returns every problem found.
    pub fn parse(text: &str) -> Result<Fis, Vec<FisProblem>> {
        let mut problems = Vec::new();
        let sections = split_sections(text, &mut problems);
        let Some(system) = sections
            .iter()
            .find(|s| s.header.eq_ignore_ascii_case("System"))
        else {
            problems.push(FisProblem {
                line: 0,
                message: "no [System] section".into(),
            });
            return Err(problems);
        };
        let name = get(system, "Name")
            .map(|(v, _)| unquote(&v))
            .unwrap_or_default();
        let m = parse_methods(system, &mut problems);
        let (kind, type_s, defuzz) = (m.kind, m.type_s.clone(), m.defuzz);
        let sys_line = system.line;

        let declared = |key: &str, problems: &mut Vec<FisProblem>| -> Option<usize> {
            get(system, key).and_then(|(v, l)| match v.trim().parse::<usize>() {
                Ok(n) => Some(n),
                Err(_) => {
                    problems.push(FisProblem {
                        line: l,
                        message: format!("{key} '{v}' is not a whole number"),
                    });
                    None
                }
            })
        };
        let n_in_decl = declared("NumInputs", &mut problems);
        let n_out_decl = declared("NumOutputs", &mut problems);
        let n_rules_decl = declared("NumRules", &mut problems);

        let collect = |prefix: &str| -> Vec<&RawSection> {
            let mut v: Vec<(usize, &RawSection)> = sections
                .iter()
                .filter_map(|s| {
                    let h = s.header.to_ascii_lowercase();
                    h.strip_prefix(prefix)
                        .and_then(|n| n.parse::<usize>().ok())
                        .map(|n| (n, s))
                })
                .collect();
            v.sort_by_key(|x| x.0);
            v.into_iter().map(|x| x.1).collect()
        };
        let in_secs = collect("input");
        let out_secs = collect("output");
        let n_inputs = in_secs.len();
        for (decl, found, what, key) in [
            (n_in_decl, n_inputs, "[InputN]", "NumInputs"),
            (n_out_decl, out_secs.len(), "[OutputN]", "NumOutputs"),
        ] {
            if let Some(d) = decl {
                if d != found {
                    let l = get(system, key).map(|x| x.1).unwrap_or(sys_line);
                    problems.push(FisProblem {
                        line: l,
                        message: format!("{key}={d} but the file has {found} {what} sections"),
                    });
                }
            }
        }

        let inputs: Vec<Variable> = in_secs
            .iter()
            .map(|s| parse_variable(s, false, kind_is_sugeno(&type_s), n_inputs, &mut problems))
            .collect();
        let outputs: Vec<Variable> = out_secs
            .iter()
            .map(|s| parse_variable(s, true, kind_is_sugeno(&type_s), n_inputs, &mut problems))
            .collect();
        if outputs.is_empty() {
            problems.push(FisProblem {
                line: 0,
                message: "the system has no [Output1] section".into(),
            });
        }

        let rules = parse_rules(
            &sections,
            &inputs,
            &outputs,
            kind,
            (system, n_rules_decl),
            &mut problems,
        );

        if problems.is_empty() {
            Ok(Fis {
                name,
                kind,
                and_method: m.and_method,
                or_method: m.or_method,
                imp_method: m.imp_method,
                agg_method: m.agg_method,
                defuzz,
                inputs,
                outputs,
                rules,
            })
        } else {
            problems.sort_by_key(|p| p.line);
            Err(problems)
        }
    }

    /// The names of the system's and, or, implication, aggregation and defuzzification methods,
    /// as a `.fis` file writes them.
    pub fn method_names(&self) -> [&'static str; 5] {
        [
            if self.and_method == AndMethod::Prod {
                "prod"
            } else {
                "min"
            },
            if self.or_method == OrMethod::Probor {
                "probor"
            } else {
                "max"
            },
            if self.imp_method == ImpMethod::Prod {
                "prod"
            } else {
                "min"
            },
            match self.agg_method {
                AggMethod::Max => "max",
                AggMethod::Sum => "sum",
                AggMethod::Probor => "probor",
            },
            match self.defuzz {
                Defuzz::Centroid => "centroid",
                Defuzz::Bisector => "bisector",
                Defuzz::Mom => "mom",
                Defuzz::Lom => "lom",
                Defuzz::Som => "som",
                Defuzz::WtAver => "wtaver",
                Defuzz::WtSum => "wtsum",
            },
        ]
    }

    /// Writes the system in MATLAB's `.fis` layout (MATLAB and Octave read it back).
    pub fn to_fis_string(&self) -> String {
        let mut s = String::new();
        let kind = if self.kind == FisType::Sugeno {
            "sugeno"
        } else {
            "mamdani"
        };
        let [and, or, imp, agg, def] = self.method_names();
        let _ = writeln!(
            s,
            "[System]\nName='{}'\nType='{kind}'\nVersion=2.0",
            self.name
        );
        let _ = writeln!(
            s,
            "NumInputs={}\nNumOutputs={}\nNumRules={}",
            self.inputs.len(),
            self.outputs.len(),
            self.rules.len()
        );
        let _ = writeln!(s, "AndMethod='{and}'\nOrMethod='{or}'\nImpMethod='{imp}'\nAggMethod='{agg}'\nDefuzzMethod='{def}'");
        let fmt_vec = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        for (label, vars) in [("Input", &self.inputs), ("Output", &self.outputs)] {
            for (i, v) in vars.iter().enumerate() {
                let _ = writeln!(
                    s,
                    "\n[{label}{}]\nName='{}'\nRange=[{}]\nNumMFs={}",
                    i + 1,
                    v.name,
                    fmt_vec(&v.range),
                    v.terms.len()
                );
                for (j, t) in v.terms.iter().enumerate() {
                    let (k, p) = t.mf.to_matlab();
                    let _ = writeln!(s, "MF{}='{}':'{k}',[{}]", j + 1, t.name, fmt_vec(&p));
                }
            }
        }
        let _ = writeln!(s, "\n[Rules]");
        for r in &self.rules {
            let a = r
                .antecedent
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(" ");
            let c = r
                .consequent
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(" ");
            let _ = writeln!(s, "{a}, {c} ({}) : {}", r.weight, if r.or { 2 } else { 1 });
        }
        s
    }

    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.inputs.iter().position(|v| v.name == name)
    }
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|v| v.name == name)
    }
}

fn kind_is_sugeno(t: &str) -> bool {
    t == "sugeno"
}

/// The [System] section's methods, each checked against what MATLAB allows.
struct Methods {
    kind: FisType,
    type_s: String,
    and_method: AndMethod,
    or_method: OrMethod,
    imp_method: ImpMethod,
    agg_method: AggMethod,
    defuzz: Defuzz,
}

fn parse_methods(system: &RawSection, problems: &mut Vec<FisProblem>) -> Methods {
    let sys_line = system.line;
    let mut method = |key: &str, default: &str, allowed: &[&str]| -> String {
        match get(system, key) {
            Some((v, l)) => {
                let v = unquote(&v).to_ascii_lowercase();
                if !allowed.contains(&v.as_str()) {
                    problems.push(FisProblem {
                        line: l,
                        message: format!("{key} '{v}' is not one of {allowed:?}"),
                    });
                    default.to_string()
                } else {
                    v
                }
            }
            None => default.to_string(),
        }
    };
    let type_s = method("Type", "mamdani", &["mamdani", "sugeno"]);
    let kind = if type_s == "sugeno" {
        FisType::Sugeno
    } else {
        FisType::Mamdani
    };
    let and_s = method("AndMethod", "min", AND_METHODS);
    let or_s = method("OrMethod", "max", OR_METHODS);
    let imp_s = method("ImpMethod", "min", IMP_METHODS);
    let agg_s = method("AggMethod", "max", AGG_METHODS);
    let def_s = method(
        "DefuzzMethod",
        if kind == FisType::Sugeno {
            "wtaver"
        } else {
            "centroid"
        },
        DEFUZZ_METHODS,
    );
    let defuzz = match def_s.as_str() {
        "centroid" => Defuzz::Centroid,
        "bisector" => Defuzz::Bisector,
        "mom" => Defuzz::Mom,
        "lom" => Defuzz::Lom,
        "som" => Defuzz::Som,
        "wtaver" => Defuzz::WtAver,
        _ => Defuzz::WtSum,
    };
    let is_sugeno_defuzz = matches!(defuzz, Defuzz::WtAver | Defuzz::WtSum);
    if (kind == FisType::Sugeno) != is_sugeno_defuzz {
        problems.push(FisProblem {
            line: get(system, "DefuzzMethod").map(|x| x.1).unwrap_or(sys_line),
            message: format!("DefuzzMethod '{def_s}' does not fit Type '{type_s}'"),
        });
    }

    Methods {
        kind,
        type_s,
        and_method: if and_s == "prod" {
            AndMethod::Prod
        } else {
            AndMethod::Min
        },
        or_method: if or_s == "probor" {
            OrMethod::Probor
        } else {
            OrMethod::Max
        },
        imp_method: if imp_s == "prod" {
            ImpMethod::Prod
        } else {
            ImpMethod::Min
        },
        agg_method: match agg_s.as_str() {
            "sum" => AggMethod::Sum,
            "probor" => AggMethod::Probor,
            _ => AggMethod::Max,
        },
        defuzz,
    }
}

/// The file's sections with their `Key=Value` lines (the rules' lines kept whole).
fn split_sections(text: &str, problems: &mut Vec<FisProblem>) -> Vec<RawSection> {
    let mut sections: Vec<RawSection> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let ln = i + 1;
        let line = raw.trim_end_matches('\r').trim();
        if line.is_empty() || line.starts_with('%') || line.starts_with('#') {
            continue;
        }
        if line.starts_with('[') && line.ends_with(']') && !line.contains('=') {
            sections.push(RawSection {
                header: line[1..line.len() - 1].trim().to_string(),
                line: ln,
                ..Default::default()
            });
            continue;
        }
        let Some(sec) = sections.last_mut() else {
            problems.push(FisProblem {
                line: ln,
                message: "text before the first [Section]".into(),
            });
            continue;
        };
        if sec.header.eq_ignore_ascii_case("Rules") {
            sec.rule_lines.push((line.to_string(), ln));
        } else if let Some((k, v)) = line.split_once('=') {
            sec.keys
                .push((k.trim().to_string(), v.trim().to_string(), ln));
        } else {
            problems.push(FisProblem {
                line: ln,
                message: format!("expected Key=Value, got '{line}'"),
            });
        }
    }

    sections
}

/// The value of `key` in section `s` (MATLAB's keys are case-insensitive) and its line.
fn get(s: &RawSection, key: &str) -> Option<(String, usize)> {
    s.keys
        .iter()
        .find(|(k, _, _)| k.eq_ignore_ascii_case(key))
        .map(|(_, v, l)| (v.clone(), *l))
}

/// One [InputN] or [OutputN] section: its name, range and terms (`sugeno`: the system is a
/// Sugeno system, whose outputs have constant or linear terms of `n_inputs` inputs).
fn parse_variable(
    s: &RawSection,
    is_output: bool,
    sugeno: bool,
    n_inputs: usize,
    problems: &mut Vec<FisProblem>,
) -> Variable {
    let name = get(s, "Name").map(|(v, _)| unquote(&v)).unwrap_or_else(|| {
        problems.push(FisProblem {
            line: s.line,
            message: format!("[{}] has no Name", s.header),
        });
        String::new()
    });
    let mut range = [0.0, 1.0];
    match get(s, "Range") {
        Some((v, l)) => match parse_vector(&v) {
            Ok(r) if r.len() == 2 && r[0].is_finite() && r[1].is_finite() && r[0] < r[1] => {
                range = [r[0], r[1]]
            }
            Ok(r) => problems.push(FisProblem {
                line: l,
                message: format!("Range must be [min max] with min < max, got {r:?}"),
            }),
            Err(e) => problems.push(FisProblem {
                line: l,
                message: format!("Range: {e}"),
            }),
        },
        None => problems.push(FisProblem {
            line: s.line,
            message: format!("[{}] has no Range", s.header),
        }),
    }
    let mut mf_keys: Vec<(usize, &(String, String, usize))> = s
        .keys
        .iter()
        .filter_map(|kv| {
            let k = kv.0.to_ascii_lowercase();
            k.strip_prefix("mf")
                .and_then(|n| n.parse::<usize>().ok())
                .map(|n| (n, kv))
        })
        .collect();
    mf_keys.sort_by_key(|x| x.0);
    let mut terms = Vec::new();
    for (n, (_, v, l)) in &mf_keys {
        if *n != terms.len() + 1 {
            problems.push(FisProblem {
                line: *l,
                message: format!("MF{n} out of sequence (expected MF{})", terms.len() + 1),
            });
        }
        match parse_mf_value(v) {
            Ok((tname, kind, params)) => {
                if params.iter().any(|p| !p.is_finite()) {
                    problems.push(FisProblem {
                        line: *l,
                        message: format!("MF '{tname}' has a non-finite parameter"),
                    });
                    continue;
                }
                let sugeno_term = kind == "constant" || kind == "linear";
                if sugeno_term && !(is_output && sugeno) {
                    problems.push(FisProblem {
                        line: *l,
                        message: format!("'{kind}' terms belong to Sugeno outputs only"),
                    });
                    continue;
                }
                if !sugeno_term && is_output && sugeno {
                    problems.push(FisProblem {
                        line: *l,
                        message: format!(
                            "Sugeno outputs need 'constant' or 'linear' terms, got '{kind}'"
                        ),
                    });
                    continue;
                }
                match MembershipFn::from_matlab(&kind, &params, n_inputs) {
                    Ok(mf) => terms.push(Term { name: tname, mf }),
                    Err(e) => problems.push(FisProblem {
                        line: *l,
                        message: format!("MF '{tname}': {e}"),
                    }),
                }
            }
            Err(e) => problems.push(FisProblem {
                line: *l,
                message: e,
            }),
        }
    }
    if let Some((v, l)) = get(s, "NumMFs") {
        match v.trim().parse::<usize>() {
            Ok(n) if n == mf_keys.len() => {}
            Ok(n) => problems.push(FisProblem {
                line: l,
                message: format!("NumMFs={n} but {} MF lines follow", mf_keys.len()),
            }),
            Err(_) => problems.push(FisProblem {
                line: l,
                message: format!("NumMFs '{v}' is not a whole number"),
            }),
        }
    }
    Variable { name, range, terms }
}

/// The [Rules] section, each rule checked against the inputs' and outputs' terms; `declared`:
/// the [System] section and its NumRules.
fn parse_rules(
    sections: &[RawSection],
    inputs: &[Variable],
    outputs: &[Variable],
    kind: FisType,
    (system, n_rules_decl): (&RawSection, Option<usize>),
    problems: &mut Vec<FisProblem>,
) -> Vec<Rule> {
    let mut rules = Vec::new();
    let sys_line = system.line;
    if let Some(rs) = sections
        .iter()
        .find(|s| s.header.eq_ignore_ascii_case("Rules"))
    {
        for (txt, l) in &rs.rule_lines {
            match parse_rule(txt, inputs.len(), outputs.len()) {
                Ok(r) => {
                    let mut ok = true;
                    let sides = [
                        ("input", &r.antecedent, inputs),
                        ("output", &r.consequent, outputs),
                    ];
                    for (what, indices, vars) in sides {
                        for (j, &ix) in indices.iter().enumerate() {
                            let n = vars[j].terms.len() as i32;
                            if ix.abs() > n {
                                problems.push(FisProblem {
                                    line: *l,
                                    message: format!(
                                        "{what} {} ('{}') has {n} MFs, rule uses {ix}",
                                        j + 1,
                                        vars[j].name
                                    ),
                                });
                                ok = false;
                            }
                        }
                    }
                    let negated = r.consequent.iter().filter(|&&ix| ix < 0).count();
                    if kind == FisType::Sugeno {
                        for _ in 0..negated {
                            problems.push(FisProblem {
                                line: *l,
                                message: "Sugeno consequents cannot be negated".into(),
                            });
                            ok = false;
                        }
                    }
                    if ok {
                        rules.push(r);
                    }
                }
                Err(e) => problems.push(FisProblem {
                    line: *l,
                    message: e,
                }),
            }
        }
        if let Some(n) = n_rules_decl {
            if n != rs.rule_lines.len() {
                let l = get(system, "NumRules").map(|x| x.1).unwrap_or(sys_line);
                problems.push(FisProblem {
                    line: l,
                    message: format!("NumRules={n} but [Rules] has {} lines", rs.rule_lines.len()),
                });
            }
        }
    } else if n_rules_decl.unwrap_or(0) > 0 {
        problems.push(FisProblem {
            line: 0,
            message: "no [Rules] section".into(),
        });
    }

    rules
}

#[cfg(test)]
mod tests {
    use super::*;

    const D1: &str = include_str!("../../presets/fis/path-2dof.fis");
    const D2: &str = include_str!("../../presets/fis/yaw-control.fis");

    #[test]
    fn numbers_and_rule_indices_as_matlab_writes_them() {
        let v = parse_vector("[-Inf inf 1e3,-2.5; +0.25 NaN]").unwrap();
        assert_eq!(v[..5], [f64::NEG_INFINITY, f64::INFINITY, 1e3, -2.5, 0.25]);
        assert!(v[5].is_nan());
        assert!(parse_vector("[1 x]").is_err());
        // integer indices, negated ones, and indices written as reals
        let r = parse_rule("1 -2 0, 3.0 (0.5) : 2", 3, 1).unwrap();
        assert_eq!((r.antecedent, r.consequent), (vec![1, -2, 0], vec![3]));
        assert_eq!((r.weight, r.or), (0.5, true));
        assert!(parse_rule("1 2.5 0, 3 (1) : 1", 3, 1).is_err());
        assert!(parse_rule("1 two 0, 3 (1) : 1", 3, 1).is_err());
    }

    #[test]
    fn reads_thesis_systems() {
        let d1 = Fis::parse(D1).unwrap();
        assert_eq!(
            (d1.inputs.len(), d1.outputs.len(), d1.rules.len()),
            (3, 1, 105)
        );
        assert_eq!(d1.inputs[2].terms[1].name, "VL[SPEEDY]");
        let d2 = Fis::parse(D2).unwrap();
        assert_eq!(
            (d2.inputs.len(), d2.outputs.len(), d2.rules.len()),
            (6, 6, 126)
        );
    }

    #[test]
    fn write_read_round_trip() {
        for t in [D1, D2] {
            let a = Fis::parse(t).unwrap();
            let b = Fis::parse(&a.to_fis_string()).unwrap();
            assert_eq!(a, b);
        }
    }

    #[test]
    fn crlf_and_unquoted_names() {
        let t = D1
            .replace("Name='Error1'", "Name=Error1")
            .replace('\n', "\r\n");
        let f = Fis::parse(&t).unwrap();
        assert_eq!(f.inputs[0].name, "Error1");
    }

    #[test]
    fn all_problems_with_lines() {
        let bad = D1
            .replacen("NumMFs=7", "NumMFs=6", 1)
            .replacen("'trimf',[-2 0 2]", "'trimf',[2 0 -2]", 1)
            .replacen("5 5 -3, 4 (1) : 1", "5 9 -3, 4 (1) : 1", 1)
            .replacen("AndMethod='prod'", "AndMethod='avg'", 1);
        let e = Fis::parse(&bad).unwrap_err();
        assert!(e.len() >= 4, "{e:?}");
        assert!(e.iter().all(|p| p.line > 0));
    }
}
