//! One point of a parameter sweep: the base scenario with one key set to a value. The CLI's
//! `handsim sweep`, the page's Sweep tab and Python run the same points through this.

use crate::scenario::{apply_set, root_with_sets, Scenario, ScenarioError, MAX_DURATION_S};
use serde_json::Value;

/// The scenario of the sweep point `key = value`, from scenario JSON text and its `--set`
/// assignments. A speed sweep of a path scales the time limit with 1/speed (never below the
/// base's), so that a slower car gets the time it needs for the same path.
pub fn point(
    text: &str,
    sets: &[String],
    key: &str,
    value: f64,
) -> Result<Scenario, ScenarioError> {
    let mut root = root_with_sets(text, sets)?;
    let base_speed = root.get("speed_kmh").and_then(Value::as_f64);
    let base_duration = root.get("duration_s").and_then(Value::as_f64);
    let is_path = root.pointer("/manoeuvre/kind").and_then(Value::as_str) == Some("path");
    apply_set(&mut root, &format!("{key}={value}"))?;
    if let (true, "speed_kmh", Some(v0), Some(d0)) = (is_path, key, base_speed, base_duration) {
        if value > 0.0 {
            let d = (d0 * v0 / value).max(d0).min(MAX_DURATION_S);
            root["duration_s"] = Value::from(d);
        }
    }
    Scenario::from_value(root)
}
