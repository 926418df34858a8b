//! A fuzzy system as JSON, for the page's editor, and back. An edited description becomes
//! `.fis` text that the reader of `handsim fis check` reads, so an edit is checked exactly as a
//! file is, and every problem is named by the variable, term or rule it is in.

use super::fis::{
    Fis, FisProblem, FisType, AGG_METHODS, AND_METHODS, DEFUZZ_METHODS, IMP_METHODS, OR_METHODS,
};
use super::terms::MF_TYPES;
use serde_json::{json, Value};

/// `{name, type, methods: {and, or, imp, agg, defuzz}, inputs, outputs, rules}`; a variable is
/// `{name, range, terms: [{name, type, params}]}`, a rule `{antecedent, consequent, weight, or}`
/// (term indices 1-based, 0 = not used, negative = NOT).
pub fn describe(f: &Fis) -> Value {
    let var = |v: &super::fis::Variable| {
        json!({
            "name": v.name, "range": v.range,
            "terms": v.terms.iter().map(|t| {
                let (k, p) = t.mf.to_matlab();
                json!({"name": t.name, "type": k, "params": p})
            }).collect::<Vec<_>>()
        })
    };
    let [and, or, imp, agg, defuzz] = f.method_names();
    json!({
        "name": f.name,
        "type": if f.kind == FisType::Sugeno { "sugeno" } else { "mamdani" },
        "methods": {"and": and, "or": or, "imp": imp, "agg": agg, "defuzz": defuzz},
        "inputs": f.inputs.iter().map(var).collect::<Vec<_>>(),
        "outputs": f.outputs.iter().map(var).collect::<Vec<_>>(),
        "rules": f.rules.iter().map(|r| json!({
            "antecedent": r.antecedent, "consequent": r.consequent, "weight": r.weight, "or": r.or
        })).collect::<Vec<_>>(),
    })
}

/// What an editor offers: each method's values, and every membership function type with its
/// parameters' roles (`position` points are the ones to drag) and whether its break points are
/// kept in order.
pub fn options() -> Value {
    json!({
        "methods": {
            "and": AND_METHODS, "or": OR_METHODS, "imp": IMP_METHODS, "agg": AGG_METHODS,
            "defuzz_mamdani": &DEFUZZ_METHODS[..5], "defuzz_sugeno": &DEFUZZ_METHODS[5..],
        },
        "types": MF_TYPES.iter().map(|(name, roles, ordered)| json!({
            "name": name,
            "roles": roles.iter().map(|r| r.name()).collect::<Vec<_>>(),
            "ordered": ordered,
            "sugeno_only": matches!(*name, "constant" | "linear"),
            "unit_params": unit_shape(name),
        })).collect::<Vec<_>>(),
    })
}

/// A type's shape over the interval [0, 1], for a new or retyped term: the editor maps each
/// parameter onto the term's place by its role (positions and values a + x (b - a), widths
/// x (b - a), slopes x / (b - a), shapes x). `linear` has none: zero slopes and the middle.
fn unit_shape(kind: &str) -> &'static [f64] {
    match kind {
        "trimf" => &[0.0, 0.5, 1.0],
        "trapmf" | "pimf" => &[0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0],
        "gaussmf" => &[0.25, 0.5],
        "gauss2mf" => &[0.125, 0.375, 0.125, 0.625],
        "gbellmf" => &[0.25, 2.0, 0.5],
        "sigmf" => &[8.0, 0.5],
        "dsigmf" => &[16.0, 0.25, 16.0, 0.75],
        "psigmf" => &[16.0, 0.25, -16.0, 0.75],
        "smf" | "zmf" | "linsmf" | "linzmf" => &[0.0, 1.0],
        "constant" => &[0.5],
        _ => &[],
    }
}

/// The `.fis` text of a description and, per line of it, the place a person would name
/// ("input 1 Error1, term 2 Z"). Shape errors (a missing or mistyped field) are problems.
fn to_text(d: &Value) -> Result<(String, Vec<String>), Vec<FisProblem>> {
    let mut problems = Vec::new();
    let mut bad = |place: &str, what: &str| {
        problems.push(FisProblem {
            line: 0,
            message: format!("{place}: {what}"),
        })
    };
    let text_of = |v: &Value, key: &str| v.get(key).and_then(Value::as_str).map(str::to_string);
    let mut out = String::new();
    let mut places = Vec::new();
    let line = |out: &mut String, places: &mut Vec<String>, place: &str, text: String| {
        out.push_str(&text);
        out.push('\n');
        places.push(place.to_string());
    };
    // a quote in a name would end the name early in the file
    let name_ok = |n: &str| !n.contains('\'') && !n.trim().is_empty();
    let name = text_of(d, "name").unwrap_or_default();
    let kind = text_of(d, "type").unwrap_or_else(|| "mamdani".into());
    let methods = d.get("methods").cloned().unwrap_or(json!({}));
    let method = |k: &str| text_of(&methods, k).unwrap_or_default();
    let list = |key: &str| d.get(key).and_then(Value::as_array).cloned();
    let (Some(inputs), Some(outputs), Some(rules)) =
        (list("inputs"), list("outputs"), list("rules"))
    else {
        bad("system", "needs inputs, outputs and rules lists");
        return Err(problems);
    };
    if name.contains('\'') {
        bad("system name", "must not contain a quote (')");
    }
    for (text, place) in [
        ("[System]".to_string(), "system"),
        (format!("Name='{name}'"), "system name"),
        (format!("Type='{kind}'"), "system type"),
        ("Version=2.0".into(), "system"),
        (format!("NumInputs={}", inputs.len()), "system"),
        (format!("NumOutputs={}", outputs.len()), "system"),
        (format!("NumRules={}", rules.len()), "system"),
        (format!("AndMethod='{}'", method("and")), "and method"),
        (format!("OrMethod='{}'", method("or")), "or method"),
        (
            format!("ImpMethod='{}'", method("imp")),
            "implication method",
        ),
        (
            format!("AggMethod='{}'", method("agg")),
            "aggregation method",
        ),
        (
            format!("DefuzzMethod='{}'", method("defuzz")),
            "defuzzification method",
        ),
    ] {
        line(&mut out, &mut places, place, text);
    }
    let numbers = |v: &Value| -> Option<Vec<f64>> {
        v.as_array()?
            .iter()
            .map(Value::as_f64)
            .collect::<Option<Vec<f64>>>()
    };
    let join = |p: &[f64]| {
        p.iter()
            .map(|x| format!("{x}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    for (label, section, vars) in [("input", "Input", &inputs), ("output", "Output", &outputs)] {
        for (i, v) in vars.iter().enumerate() {
            let vname = text_of(v, "name").unwrap_or_default();
            let place = format!("{label} {} {vname}", i + 1);
            if !name_ok(&vname) {
                bad(&place, "needs a name without quotes (')");
            }
            let range = v.get("range").and_then(numbers).unwrap_or_default();
            let terms = v
                .get("terms")
                .and_then(Value::as_array)
                .cloned()
                .unwrap_or_default();
            line(&mut out, &mut places, &place, String::new());
            line(
                &mut out,
                &mut places,
                &place,
                format!("[{section}{}]", i + 1),
            );
            line(&mut out, &mut places, &place, format!("Name='{vname}'"));
            line(
                &mut out,
                &mut places,
                &format!("{place}, range"),
                format!("Range=[{}]", join(&range)),
            );
            line(
                &mut out,
                &mut places,
                &place,
                format!("NumMFs={}", terms.len()),
            );
            for (j, t) in terms.iter().enumerate() {
                let tname = text_of(t, "name").unwrap_or_default();
                let tplace = format!("{place}, term {} {tname}", j + 1);
                if !name_ok(&tname) {
                    bad(&tplace, "needs a name without quotes (')");
                }
                let Some(p) = t.get("params").and_then(numbers) else {
                    bad(&tplace, "params must be a list of numbers");
                    continue;
                };
                let k = text_of(t, "type").unwrap_or_default();
                line(
                    &mut out,
                    &mut places,
                    &tplace,
                    format!("MF{}='{tname}':'{k}',[{}]", j + 1, join(&p)),
                );
            }
        }
    }
    line(&mut out, &mut places, "rules", String::new());
    line(&mut out, &mut places, "rules", "[Rules]".into());
    let indices = |v: Option<&Value>| -> Option<Vec<i64>> {
        v?.as_array()?.iter().map(Value::as_i64).collect()
    };
    for (i, r) in rules.iter().enumerate() {
        let place = format!("rule {}", i + 1);
        let (Some(a), Some(c)) = (indices(r.get("antecedent")), indices(r.get("consequent")))
        else {
            bad(
                &place,
                "antecedent and consequent must be lists of whole numbers",
            );
            continue;
        };
        let w = r.get("weight").and_then(Value::as_f64).unwrap_or(1.0);
        let or = r.get("or").and_then(Value::as_bool).unwrap_or(false);
        let ints = |x: &[i64]| {
            x.iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        };
        line(
            &mut out,
            &mut places,
            &place,
            format!(
                "{}, {} ({w}) : {}",
                ints(&a),
                ints(&c),
                if or { 2 } else { 1 }
            ),
        );
    }
    if problems.is_empty() {
        Ok((out, places))
    } else {
        Err(problems)
    }
}

/// Checks an edited description as `handsim fis check` checks a file: `{ok, problems: [{place,
/// message}], text, system}`; when it is valid, `text` is the system as `.fis` (MATLAB's
/// layout, reading back identical) and `system` its description.
pub fn edit(d: &Value) -> Value {
    let shape = |p: Vec<FisProblem>| json!({"ok": false, "problems": p.iter().map(|x| json!({"place": "", "message": x.message})).collect::<Vec<_>>()});
    let (text, places) = match to_text(d) {
        Ok(t) => t,
        Err(p) => return shape(p),
    };
    match Fis::parse(&text) {
        Ok(f) => {
            json!({"ok": true, "problems": [], "text": f.to_fis_string(), "system": describe(&f)})
        }
        Err(p) => json!({
            "ok": false,
            "problems": p.iter().map(|x| {
                let place = x.line.checked_sub(1).and_then(|l| places.get(l)).cloned().unwrap_or_default();
                json!({"place": place, "message": x.message})
            }).collect::<Vec<_>>(),
            "text": text,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every preset system described and edited unchanged is the same system, and its text
    /// the writer's own.
    #[test]
    fn an_unchanged_description_is_the_same_system() {
        for name in crate::presets::names("fis") {
            let f = Fis::parse(crate::presets::get("fis", name).unwrap()).unwrap();
            let r = edit(&describe(&f));
            assert_eq!(r["ok"], true, "{name}: {}", r["problems"]);
            let back = Fis::parse(r["text"].as_str().unwrap()).unwrap();
            assert_eq!(back, f, "{name}");
            assert_eq!(r["text"].as_str().unwrap(), f.to_fis_string(), "{name}");
        }
    }

    /// An edit's problems are the reader's messages for the same text, each with its place.
    #[test]
    fn problems_are_the_readers_and_name_their_place() {
        let f = Fis::parse(crate::presets::get("fis", "path-2dof").unwrap()).unwrap();
        let mut d = describe(&f);
        d["inputs"][0]["terms"][1]["params"] = json!([3.0, 1.0, 2.0]);
        d["inputs"][1]["range"] = json!([5.0, -5.0]);
        d["rules"][0]["antecedent"][0] = json!(99);
        let r = edit(&d);
        assert_eq!(r["ok"], false);
        let text = r["text"].as_str().unwrap();
        let reader = Fis::parse(text).unwrap_err();
        let got = r["problems"].as_array().unwrap();
        assert_eq!(got.len(), reader.len());
        for (g, p) in got.iter().zip(&reader) {
            assert_eq!(g["message"], p.message.as_str());
        }
        let e1 = &f.inputs[0];
        let places: Vec<&str> = got.iter().map(|g| g["place"].as_str().unwrap()).collect();
        assert!(
            places.contains(&format!("input 1 {}, term 2 {}", e1.name, e1.terms[1].name).as_str()),
            "{places:?}"
        );
        assert!(
            places.contains(&format!("input 2 {}, range", f.inputs[1].name).as_str()),
            "{places:?}"
        );
        assert!(places.contains(&"rule 1"), "{places:?}");
    }

    /// Every type's unit shape is a valid function of that type.
    #[test]
    fn every_unit_shape_reads() {
        for (name, roles, _) in MF_TYPES {
            let p = unit_shape(name);
            if *name == "linear" {
                continue;
            }
            assert_eq!(p.len(), roles.len(), "{name}");
            super::super::terms::MembershipFn::from_matlab(name, p, 1)
                .unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }

    #[test]
    fn a_malformed_description_says_what_is_missing() {
        let r = edit(&json!({"name": "x"}));
        assert_eq!(r["ok"], false);
        assert!(r["problems"][0]["message"]
            .as_str()
            .unwrap()
            .contains("inputs, outputs and rules"));
        let f = Fis::parse(crate::presets::get("fis", "path-2dof").unwrap()).unwrap();
        let mut d = describe(&f);
        d["inputs"][0]["terms"][0]["name"] = json!("it's");
        let r = edit(&d);
        assert!(
            r["problems"][0]["message"]
                .as_str()
                .unwrap()
                .contains("quote"),
            "{r}"
        );
    }
}
