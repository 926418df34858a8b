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

impl Rule {
    /// The rule with OR kept only where it joins two or more antecedents: with one, AND and OR
    /// mean the same (formats that write no connective there read it back as AND).
    pub fn normalised(&self) -> Rule {
        Rule {
            or: self.or && self.antecedent.iter().filter(|&&i| i != 0).count() > 1,
            ..self.clone()
        }
    }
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
    // plain numbers, as files mostly hold (the fast path: no allocation per number)
    let mut out = Vec::new();
    let plain = inner
        .split(|c: char| c.is_whitespace() || c == ',' || c == ';')
        .filter(|x| !x.is_empty())
        .all(|tok| parse_number(tok).map(|v| out.push(v)).is_some());
    if plain {
        return Ok(out);
    }
    // MATLAB numeric expressions: `[-pi/4 pi/4]`, `[2^3 -1]`
    vector_elements(inner)?
        .iter()
        .map(|e| eval_expr(e).map_err(|m| format!("'{}': {m}", e.trim())))
        .collect()
}

/// The elements of a MATLAB vector's text: split at commas and semicolons, and at a space
/// between two operands, where `[1 -2]` is two elements and `[1 - 2]` one (MATLAB's rule: a
/// sign after a space and before a non-space starts a new element).
fn vector_elements(inner: &str) -> Result<Vec<String>, String> {
    let c: Vec<char> = inner.chars().collect();
    let ends_operand = |ch: char| ch.is_ascii_alphanumeric() || ch == ')' || ch == '.';
    let starts_operand = |ch: char| ch.is_ascii_alphanumeric() || ch == '(' || ch == '.';
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut depth = 0i32;
    let mut i = 0;
    while i < c.len() {
        let ch = c[i];
        match ch {
            '(' => depth += 1,
            ')' => depth -= 1,
            _ => {}
        }
        if depth == 0 && (ch == ',' || ch == ';') {
            out.push(std::mem::take(&mut cur));
        } else if depth == 0 && ch.is_whitespace() {
            let mut j = i;
            while j < c.len() && c[j].is_whitespace() {
                j += 1;
            }
            let prev = cur.trim_end().chars().last();
            let next = c.get(j).copied();
            let after_sign = c.get(j + 1).copied();
            let split = match (prev, next) {
                (Some(p), Some(n)) if ends_operand(p) => {
                    starts_operand(n)
                        || ((n == '-' || n == '+')
                            && after_sign.is_some_and(|a| !a.is_whitespace()))
                }
                _ => false,
            };
            if split {
                out.push(std::mem::take(&mut cur));
            } else {
                cur.push(' ');
            }
            i = j;
            continue;
        } else {
            cur.push(ch);
        }
        if depth < 0 {
            return Err("a ')' without its '('".into());
        }
        i += 1;
    }
    out.push(cur);
    Ok(out.into_iter().filter(|e| !e.trim().is_empty()).collect())
}

/// Evaluates a MATLAB numeric expression: numbers, `pi`, `e`, `eps`, `Inf`, `NaN`, `+ - * / ^`,
/// unary signs and parentheses, with MATLAB's precedence (`^` binds tighter than a unary
/// minus: -2^2 = -4; `^` is left-associative: 2^3^2 = 64). Hand-written: a few dozen lines,
/// where a parser crate would bring far more than this grammar.
fn eval_expr(text: &str) -> Result<f64, String> {
    struct P<'a> {
        s: &'a [u8],
        i: usize,
    }
    impl P<'_> {
        fn ws(&mut self) {
            while self.i < self.s.len() && self.s[self.i].is_ascii_whitespace() {
                self.i += 1;
            }
        }
        fn eat(&mut self, ch: u8) -> bool {
            self.ws();
            if self.s.get(self.i) == Some(&ch) {
                self.i += 1;
                true
            } else {
                false
            }
        }
        // sum := term (('+' | '-') term)*
        fn sum(&mut self) -> Result<f64, String> {
            let mut v = self.term()?;
            loop {
                if self.eat(b'+') {
                    v += self.term()?;
                } else if self.eat(b'-') {
                    v -= self.term()?;
                } else {
                    return Ok(v);
                }
            }
        }
        // term := unary (('*' | '/') unary)*
        fn term(&mut self) -> Result<f64, String> {
            let mut v = self.unary()?;
            loop {
                if self.eat(b'*') {
                    v *= self.unary()?;
                } else if self.eat(b'/') {
                    v /= self.unary()?;
                } else {
                    return Ok(v);
                }
            }
        }
        // unary := ('-' | '+') unary | power
        fn unary(&mut self) -> Result<f64, String> {
            if self.eat(b'-') {
                Ok(-self.unary()?)
            } else if self.eat(b'+') {
                self.unary()
            } else {
                self.power()
            }
        }
        // power := atom ('^' ('-' | '+')? atom)*
        fn power(&mut self) -> Result<f64, String> {
            let mut v = self.atom()?;
            while self.eat(b'^') {
                let sign = if self.eat(b'-') {
                    -1.0
                } else {
                    self.eat(b'+');
                    1.0
                };
                v = v.powf(sign * self.atom()?);
            }
            Ok(v)
        }
        fn atom(&mut self) -> Result<f64, String> {
            self.ws();
            if self.eat(b'(') {
                let v = self.sum()?;
                return if self.eat(b')') {
                    Ok(v)
                } else {
                    Err("a '(' without its ')'".into())
                };
            }
            let start = self.i;
            let s = self.s;
            let mut j = start;
            if j < s.len() && s[j].is_ascii_alphabetic() {
                while j < s.len() && s[j].is_ascii_alphanumeric() {
                    j += 1;
                }
                self.i = j;
                let word = std::str::from_utf8(&s[start..j]).unwrap_or("");
                return match word.to_ascii_lowercase().as_str() {
                    "pi" => Ok(std::f64::consts::PI),
                    "e" => Ok(std::f64::consts::E),
                    "eps" => Ok(f64::EPSILON),
                    "inf" => Ok(f64::INFINITY),
                    "nan" => Ok(f64::NAN),
                    _ => Err(format!(
                        "'{word}' is not a number or one of pi, e, eps, Inf, NaN"
                    )),
                };
            }
            while j < s.len() && (s[j].is_ascii_digit() || s[j] == b'.') {
                j += 1;
            }
            // an exponent: 1e-3, 2.5E+4
            if j > start && j < s.len() && (s[j] == b'e' || s[j] == b'E') {
                let mut k = j + 1;
                if k < s.len() && (s[k] == b'+' || s[k] == b'-') {
                    k += 1;
                }
                if k < s.len() && s[k].is_ascii_digit() {
                    while k < s.len() && s[k].is_ascii_digit() {
                        k += 1;
                    }
                    j = k;
                }
            }
            let tok = std::str::from_utf8(&s[start..j]).unwrap_or("");
            self.i = j;
            tok.parse::<f64>().map_err(|_| {
                if tok.is_empty() {
                    "a number is missing".to_string()
                } else {
                    format!("'{tok}' is not a number")
                }
            })
        }
    }
    let mut p = P {
        s: text.as_bytes(),
        i: 0,
    };
    let v = p.sum()?;
    p.ws();
    if p.i < p.s.len() {
        return Err(format!("unexpected '{}'", &text[p.i..]));
    }
    Ok(v)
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
        Fis::parse_with_warnings(text).map(|(f, _)| f)
    }

    /// Reads a system in any format the program takes, told apart by content: fuzzylite's FLL
    /// (an `Engine:` line first), IEC 61131-7 FCL (`FUNCTION_BLOCK`), else MATLAB's `.fis`;
    /// with the warnings of the `.fis` reader.
    pub fn read_any(text: &str) -> Result<(Fis, Vec<FisProblem>), Vec<FisProblem>> {
        let first = text
            .lines()
            .map(str::trim)
            .find(|l| {
                !l.is_empty() && !l.starts_with('#') && !l.starts_with("//") && !l.starts_with("(*")
            })
            .unwrap_or("");
        if first.starts_with("Engine:") {
            super::fll::parse_fll(text).map(|f| (f, Vec::new()))
        } else if first.to_ascii_uppercase().starts_with("FUNCTION_BLOCK") {
            super::fcl::parse_fcl(text).map(|f| (f, Vec::new()))
        } else {
            Fis::parse_with_warnings(text)
        }
    }

    /// `parse`, and the warnings about what MATLAB's readfis accepts silently but is doubtful
    /// (MF lines whose numbers disagree with their order).
    pub fn parse_with_warnings(text: &str) -> Result<(Fis, Vec<FisProblem>), Vec<FisProblem>> {
        let mut problems = Vec::new();
        let mut warnings = Vec::new();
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

        let sugeno = kind_is_sugeno(&type_s);
        let mut notes = (&mut problems, &mut warnings);
        let inputs: Vec<Variable> = in_secs
            .iter()
            .map(|s| parse_variable(s, false, sugeno, n_inputs, &mut notes))
            .collect();
        let outputs: Vec<Variable> = out_secs
            .iter()
            .map(|s| parse_variable(s, true, sugeno, n_inputs, &mut notes))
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
        // an empty AndMethod or OrMethod is an error only where a rule needs it
        for (line, or, key) in [
            (m.empty_and, false, "AndMethod"),
            (m.empty_or, true, "OrMethod"),
        ] {
            let Some(line) = line else { continue };
            if let Some(k) = rules
                .iter()
                .position(|r| r.or == or && r.antecedent.iter().filter(|&&i| i != 0).count() > 1)
            {
                problems.push(FisProblem {
                    line,
                    message: format!(
                        "{key} is empty, but rule {} joins its inputs with {}",
                        k + 1,
                        if or { "OR" } else { "AND" }
                    ),
                });
            }
        }

        if problems.is_empty() {
            Ok((
                Fis {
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
                },
                warnings,
            ))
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
    /// the lines of an empty AndMethod or OrMethod (accepted where no rule needs the method)
    empty_and: Option<usize>,
    empty_or: Option<usize>,
    and_method: AndMethod,
    or_method: OrMethod,
    imp_method: ImpMethod,
    agg_method: AggMethod,
    defuzz: Defuzz,
}

fn parse_methods(system: &RawSection, problems: &mut Vec<FisProblem>) -> Methods {
    let sys_line = system.line;
    let (mut empty_and, mut empty_or) = (None, None);
    let mut method = |key: &str, default: &str, allowed: &[&str]| -> String {
        match get(system, key) {
            Some((v, l)) => {
                let v = unquote(&v).to_ascii_lowercase();
                if v.is_empty() && (key == "AndMethod" || key == "OrMethod") {
                    // other tools write '' where no rule uses the method
                    if key == "AndMethod" {
                        empty_and = Some(l);
                    } else {
                        empty_or = Some(l);
                    }
                    default.to_string()
                } else if !allowed.contains(&v.as_str()) {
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
        empty_and,
        empty_or,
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
    (problems, warnings): &mut (&mut Vec<FisProblem>, &mut Vec<FisProblem>),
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
    // the MF lines in file order, as MATLAB's readfis takes them
    let mf_keys: Vec<(usize, &(String, String, usize))> = s
        .keys
        .iter()
        .filter_map(|kv| {
            let k = kv.0.to_ascii_lowercase();
            k.strip_prefix("mf")
                .and_then(|n| n.parse::<usize>().ok())
                .map(|n| (n, kv))
        })
        .collect();
    let mut terms = Vec::new();
    for (n, (_, v, l)) in &mf_keys {
        let k = terms.len() + 1;
        if *n != k {
            warnings.push(FisProblem {
                line: *l,
                message: format!("MF{n} is the {} MF line of [{}]: it is read as term {k}, in file order (as MATLAB reads it)", ordinal(k), s.header),
            });
        }
        // a line that cannot be read still holds its place, so that the rules' indices after
        // it do not each report a problem of their own
        let placeholder = |name: String| Term {
            name,
            mf: MembershipFn::Constant { value: 0.0 },
        };
        match parse_mf_value(v) {
            Ok((tname, kind, params)) => {
                let check = || -> Result<MembershipFn, String> {
                    if params.iter().any(|p| !p.is_finite()) {
                        return Err(format!("MF '{tname}' has a non-finite parameter"));
                    }
                    let sugeno_term = kind == "constant" || kind == "linear";
                    if sugeno_term && !(is_output && sugeno) {
                        return Err(format!("'{kind}' terms belong to Sugeno outputs only"));
                    }
                    if !sugeno_term && is_output && sugeno {
                        return Err(format!(
                            "Sugeno outputs need 'constant' or 'linear' terms, got '{kind}'"
                        ));
                    }
                    let params = unpadded(&kind, &params, n_inputs)
                        .map_err(|e| format!("MF '{tname}': {e}"))?;
                    MembershipFn::from_matlab(&kind, params, n_inputs)
                        .map_err(|e| format!("MF '{tname}': {e}"))
                };
                match check() {
                    Ok(mf) => terms.push(Term { name: tname, mf }),
                    Err(e) => {
                        problems.push(FisProblem {
                            line: *l,
                            message: e,
                        });
                        terms.push(placeholder(tname));
                    }
                }
            }
            Err(e) => {
                problems.push(FisProblem {
                    line: *l,
                    message: e,
                });
                terms.push(placeholder(String::new()));
            }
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

/// A parameter list without the zeros older MATLAB releases padded it with to a common
/// length (`'trimf',[-10 0 10 0]`): the type's own count is kept, and a non-zero value beyond
/// it is an error that names it.
fn unpadded<'a>(kind: &str, p: &'a [f64], n_inputs: usize) -> Result<&'a [f64], String> {
    let own = match kind {
        "linear" => n_inputs + 1,
        _ => match super::terms::MF_TYPES.iter().find(|t| t.0 == kind) {
            Some((_, roles, _)) => roles.len(),
            None => return Ok(p),
        },
    };
    if p.len() <= own {
        return Ok(p);
    }
    match p[own..].iter().position(|x| *x != 0.0) {
        None => Ok(&p[..own]),
        Some(i) => Err(format!(
            "{kind} takes {own} parameters; the {} value, {}, is extra and not the 0 of a padded list",
            ordinal(own + i + 1),
            p[own + i]
        )),
    }
}

/// 1st, 2nd, 3rd, 4th, ...
fn ordinal(n: usize) -> String {
    let suffix = match (n % 10, n % 100) {
        (1, 11) | (2, 12) | (3, 13) => "th",
        (1, _) => "st",
        (2, _) => "nd",
        (3, _) => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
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

    /// A small Mamdani system written cleanly, and the same as older MATLAB releases and other
    /// tools wrote it: each variant must read as the clean one.
    const CLEAN: &str = "[System]\nName='old'\nType='mamdani'\nVersion=2.0\nNumInputs=2\nNumOutputs=1\nNumRules=3\nAndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n\n[Input1]\nName='x'\nRange=[-10 10]\nNumMFs=3\nMF1='bad':'zmf',[-10 0]\nMF2='good':'trimf',[-10 0 10]\nMF3='far':'gbellmf',[1.5 2 -1.5]\n\n[Input2]\nName='a'\nRange=[-0.785398163397448 0.785398163397448]\nNumMFs=2\nMF1='small':'gaussmf',[0.2 0.5]\nMF2='big':'smf',[0 0.7]\n\n[Output1]\nName='y'\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[0 0 0.5]\nMF2='hi':'trimf',[0.5 1 1]\n\n[Rules]\n1 0, 1 (1) : 1\n2 1, 2 (1) : 1\n3 2, 1 (1) : 1\n";

    #[test]
    fn padded_parameter_lists_read_as_their_own_count() {
        let padded = CLEAN
            .replace("'zmf',[-10 0]", "'zmf',[-10 0 0 0]")
            .replace("'trimf',[-10 0 10]", "'trimf',[-10 0 10 0]")
            .replace("'gbellmf',[1.5 2 -1.5]", "'gbellmf',[1.5 2 -1.5 0]")
            .replace("'gaussmf',[0.2 0.5]", "'gaussmf',[0.2 0.5 0 0]");
        assert_ne!(padded, CLEAN);
        assert_eq!(Fis::parse(&padded).unwrap(), Fis::parse(CLEAN).unwrap());
        // a non-zero extra value is an error that names it
        let bad = CLEAN.replace("'trimf',[-10 0 10]", "'trimf',[-10 0 10 5]");
        let e = Fis::parse(&bad).unwrap_err();
        assert_eq!(e.len(), 1, "{e:?}");
        assert!(
            e[0].message
                .contains("trimf takes 3 parameters; the 4th value, 5, is extra"),
            "{}",
            e[0]
        );
    }

    #[test]
    fn numeric_fields_take_matlab_expressions() {
        let expr = CLEAN.replace(
            "Range=[-0.785398163397448 0.785398163397448]",
            "Range=[-pi/4 pi/4]",
        );
        let (a, b) = (Fis::parse(&expr).unwrap(), Fis::parse(CLEAN).unwrap());
        assert_eq!(
            a.inputs[1].range,
            [-std::f64::consts::PI / 4.0, std::f64::consts::PI / 4.0]
        );
        assert!((a.inputs[1].range[1] - b.inputs[1].range[1]).abs() < 1e-15);
        let v = |t: &str| parse_vector(t).unwrap();
        assert_eq!(v("[2^3 -1]"), [8.0, -1.0]);
        assert_eq!(v("[1 - 2]"), [-1.0]);
        assert_eq!(v("[1 -2]"), [1.0, -2.0]);
        assert_eq!(v("[-2^2 2^3^2]"), [-4.0, 64.0]);
        assert_eq!(v("[(1+2)*3, 10/4 e]"), [9.0, 2.5, std::f64::consts::E]);
        assert_eq!(
            v("[-Inf eps 1e-3*2 2^-1]"),
            [f64::NEG_INFINITY, f64::EPSILON, 2e-3, 0.5]
        );
        for bad in ["[1 +]", "[2 x]", "[(1 2]", "[1)]"] {
            assert!(parse_vector(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn mf_lines_in_file_order_with_a_warning_for_a_repeated_number() {
        let repeated = CLEAN.replace("MF3='far'", "MF2='far'");
        let (f, w) = Fis::parse_with_warnings(&repeated).unwrap();
        assert_eq!(f, Fis::parse(CLEAN).unwrap());
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(
            w[0].message.contains("MF2 is the 3rd MF line of [Input1]"),
            "{}",
            w[0]
        );
        assert_eq!(w[0].line, 20);
    }

    #[test]
    fn comments_anywhere_and_empty_methods_where_no_rule_needs_them() {
        let commented = format!(
            "% written by another tool\n% on another day\n{}",
            CLEAN.replace("[Rules]\n", "[Rules]\n% the rules\n")
        );
        assert_eq!(Fis::parse(&commented).unwrap(), Fis::parse(CLEAN).unwrap());
        // no rule joins with OR: an empty OrMethod reads as the default
        let empty_or = CLEAN.replace("OrMethod='max'", "OrMethod=''");
        assert_eq!(Fis::parse(&empty_or).unwrap(), Fis::parse(CLEAN).unwrap());
        // rules 2 and 3 join two inputs with AND: an empty AndMethod is an error naming rule 2
        let empty_and = CLEAN.replace("AndMethod='min'", "AndMethod=''");
        let e = Fis::parse(&empty_and).unwrap_err();
        assert_eq!(e.len(), 1, "{e:?}");
        assert!(
            e[0].message
                .contains("AndMethod is empty, but rule 2 joins its inputs with AND"),
            "{}",
            e[0]
        );
    }

    #[test]
    fn one_message_per_root_cause() {
        // a term that cannot be read, used by a rule: one problem, not one per use
        let bad = CLEAN.replace("'trimf',[-10 0 10]", "'trimf',[10 0 -10]");
        let e = Fis::parse(&bad).unwrap_err();
        assert_eq!(e.len(), 1, "{e:?}");
        assert_eq!(e[0].line, 19);
        // a padded D1, as older releases wrote every function, reads as D1
        let d1_padded: String = D1
            .lines()
            .map(|l| {
                if l.starts_with("MF") && l.contains("'trimf'") {
                    let end = l.rfind(']').unwrap();
                    format!("{} 0]", &l[..end])
                } else {
                    l.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join("\n");
        assert_eq!(Fis::parse(&d1_padded).unwrap(), Fis::parse(D1).unwrap());
    }
}
