//! Presets by name: `presets/{vehicles,tyres,fis,scenarios}/NAME.{json,fis}`, embedded at build time.
include!(concat!(env!("OUT_DIR"), "/presets.rs"));

/// The text of preset `name` of `kind` ("vehicles", "tyres", "fis", "scenarios").
pub fn get(kind: &str, name: &str) -> Option<&'static str> {
    PRESETS
        .iter()
        .find(|(k, n, _)| *k == kind && *n == name)
        .map(|(_, _, t)| *t)
}

/// Names of all presets of `kind`.
pub fn names(kind: &str) -> Vec<&'static str> {
    PRESETS
        .iter()
        .filter(|(k, _, _)| *k == kind)
        .map(|(_, n, _)| *n)
        .collect()
}

/// What a preset calls itself: the `name` of a JSON preset or the `Name=` of a `.fis`, else its
/// file name.
pub fn title(kind: &str, name: &str) -> String {
    let Some(text) = get(kind, name) else {
        return name.to_string();
    };
    let own = if kind == "fis" {
        text.lines()
            .find_map(|l| l.trim().strip_prefix("Name="))
            .map(|n| n.trim().trim_matches('\'').to_string())
    } else {
        serde_json::from_str::<serde_json::Value>(text)
            .ok()
            .and_then(|v| v.get("name")?.as_str().map(str::to_string))
    };
    own.filter(|n| !n.is_empty())
        .unwrap_or_else(|| name.to_string())
}
