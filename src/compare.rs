//! Driver comparison: the same scenario driven by each steering law (`handsim compare`, the
//! page's Compare drivers). Switching the law keeps every key that still applies and drops the
//! driver keys the schema reads only for other laws (a Fuzzy Pilot's `fis` means nothing to
//! pure pursuit), so that any path scenario can be compared as it is.

use crate::results::{format_float, Summary};
use crate::scenario::schema::{schema, IfAbsent};
use crate::scenario::{apply_set, root_with_sets, Scenario, ScenarioError};
use serde_json::Value;

/// The scenario object `root` with `driver.kind = kind`, without the driver keys that do not
/// apply to that kind.
pub fn with_driver(mut root: Value, kind: &str) -> Result<Value, ScenarioError> {
    if !root.is_object() {
        return Err(ScenarioError("scenario must be a JSON object".into()));
    }
    apply_set(&mut root, &format!("driver.kind={kind}"))?;
    prune_driver(&mut root);
    Ok(root)
}

/// Drops the driver keys whose schema conditions (`when`: the law, the model, the manoeuvre)
/// do not hold in `root`, a condition key left out taking its default: what a switch of the
/// law or the model leaves behind.
pub fn prune_driver(root: &mut Value) {
    let value_of = |path: &str| -> Option<String> {
        match root.pointer(&format!("/{}", path.replace('.', "/"))) {
            Some(Value::String(s)) => Some(s.clone()),
            Some(v) => Some(v.to_string()),
            None => match schema().get(path)?.default {
                IfAbsent::Text(t) => Some(t.to_string()),
                _ => None,
            },
        }
    };
    let applies = |name: &str| {
        schema().get(&format!("driver.{name}")).is_none_or(|k| {
            k.when
                .iter()
                .all(|(p, vs)| value_of(p).is_some_and(|v| vs.contains(&v.as_str())))
        })
    };
    let dropped: Vec<String> = match root.get("driver").and_then(Value::as_object) {
        Some(d) => d.keys().filter(|n| !applies(n)).cloned().collect(),
        None => return,
    };
    if let Some(d) = root.get_mut("driver").and_then(Value::as_object_mut) {
        for name in dropped {
            d.remove(&name);
        }
    }
}

/// The scenario of one driver of a comparison, from scenario JSON text and its `--set`
/// assignments.
pub fn scenario_for(text: &str, sets: &[String], kind: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_value(with_driver(root_with_sets(text, sets)?, kind)?)
}

/// The comparison table as CSV: column `driver` first, then every scalar key of the summaries
/// (numbers, booleans, strings) by name; a key a run lacks is empty.
pub fn csv(rows: &[(&str, &Summary)]) -> String {
    let objs: Vec<(&str, serde_json::Map<String, Value>)> = rows
        .iter()
        .map(|(k, s)| match serde_json::to_value(s) {
            Ok(Value::Object(m)) => (*k, m),
            _ => (*k, serde_json::Map::new()),
        })
        .collect();
    let mut keys: Vec<&str> = Vec::new();
    for (_, m) in &objs {
        for (k, v) in m {
            let scalar = matches!(v, Value::Number(_) | Value::Bool(_) | Value::String(_));
            if scalar && !keys.contains(&k.as_str()) {
                keys.push(k);
            }
        }
    }
    let mut out = String::from("driver");
    for k in &keys {
        out.push(',');
        out.push_str(k);
    }
    out.push('\n');
    for (kind, m) in &objs {
        out.push_str(kind);
        for k in &keys {
            out.push(',');
            match m.get(*k) {
                Some(Value::Number(n)) => {
                    out.push_str(&format_float(n.as_f64().unwrap_or(f64::NAN)))
                }
                Some(Value::Bool(b)) => out.push_str(if *b { "true" } else { "false" }),
                Some(Value::String(s)) => out.push_str(&quote(s)),
                _ => {}
            }
        }
        out.push('\n');
    }
    out
}

/// A CSV field: quoted where it holds a comma, a quote or a line break (RFC 4180).
fn quote(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn switching_the_law_drops_the_keys_of_other_laws_only() {
        let root = json!({"model": "4dof", "manoeuvre": {"kind": "path"},
                          "driver": {"fis": "yaw-control", "yaw_control": true, "hit_radius_m": 2,
                                     "lookahead_m": 3}});
        let v = with_driver(root.clone(), "pure_pursuit").unwrap();
        assert_eq!(
            v["driver"],
            json!({"kind": "pure_pursuit", "hit_radius_m": 2, "lookahead_m": 3})
        );
        let mut v = with_driver(root, "fuzzy_pilot").unwrap();
        assert_eq!(
            v["driver"],
            json!({"kind": "fuzzy_pilot", "fis": "yaw-control", "yaw_control": true, "hit_radius_m": 2})
        );
        // the 2dof model has no yaw control
        v["model"] = json!("2dof");
        prune_driver(&mut v);
        assert_eq!(
            v["driver"],
            json!({"kind": "fuzzy_pilot", "fis": "yaw-control", "hit_radius_m": 2})
        );
    }

    /// Splits one CSV line, honouring quotes.
    fn fields(line: &str) -> Vec<String> {
        let (mut out, mut cur, mut quoted) = (Vec::new(), String::new(), false);
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match (c, quoted) {
                ('"', true) if chars.peek() == Some(&'"') => {
                    cur.push('"');
                    chars.next();
                }
                ('"', _) => quoted = !quoted,
                (',', false) => out.push(std::mem::take(&mut cur)),
                _ => cur.push(c),
            }
        }
        out.push(cur);
        out
    }

    #[test]
    fn csv_quotes_and_leaves_missing_keys_empty() {
        let a = Summary {
            name: "a, \"b\"".into(),
            cross_track_rms_m: Some(0.5),
            ..Default::default()
        };
        let b = Summary::default();
        let t = csv(&[("stanley", &a), ("preview", &b)]);
        let lines: Vec<Vec<String>> = t.lines().map(fields).collect();
        let col = |k: &str| lines[0].iter().position(|h| h == k).unwrap();
        assert_eq!(lines[0][0], "driver");
        assert_eq!(lines[1][0], "stanley");
        assert_eq!(lines[1][col("name")], "a, \"b\"");
        assert_eq!(lines[1][col("cross_track_rms_m")], "0.5");
        assert_eq!(lines[2][col("cross_track_rms_m")], "");
        assert!(lines.iter().all(|l| l.len() == lines[0].len()));
        // arrays and objects (miss_m, warnings, solver) are not columns
        assert!(!lines[0].iter().any(|h| h == "miss_m" || h == "solver"));
    }
}
