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
