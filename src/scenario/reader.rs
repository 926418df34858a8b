//! Reads the keys of a scenario object against the schema and collects every problem, so that a
//! file with several mistakes gets one message for each of them in one go. A key with a problem
//! reads as absent (`None`); the scenario is built only when no problem was found.

use super::schema::{schema, IfAbsent, Key, Ty};
use serde_json::{Map, Value};

/// One JSON object of the scenario and where it sits.
#[derive(Clone, Copy)]
pub(super) struct Obj<'v> {
    /// the path shown in messages ("wheel_pulses[2]")
    pub shown: &'v str,
    /// the path in the schema ("wheel_pulses[]")
    pub schema: &'v str,
    pub map: &'v Map<String, Value>,
}

impl<'v> Obj<'v> {
    pub fn has(&self, name: &str) -> bool {
        self.map.contains_key(name)
    }
    pub fn get(&self, name: &str) -> Option<&'v Value> {
        self.map.get(name)
    }
}

pub(super) fn join(prefix: &str, name: &str) -> String {
    if prefix.is_empty() {
        name.to_string()
    } else {
        format!("{prefix}.{name}")
    }
}

/// The problems found so far, and what the checks depend on.
pub(super) struct Reader {
    pub problems: Vec<String>,
    /// the model rolls (keys a rolling model needs are required)
    pub rolls: bool,
    /// the model pitches (the pitch suspension's checks apply)
    pub pitches: bool,
    /// the model has speed as a state (throttle and brakes act on it)
    pub speed_state: bool,
    /// the scenario's model name ("" if it has none)
    pub model: &'static str,
}

impl Reader {
    pub fn bad(&mut self, msg: impl Into<String>) {
        self.problems.push(msg.into());
    }

    fn key(&self, o: &Obj, name: &str) -> (String, &'static Key) {
        let path = join(o.schema, name);
        let key = schema()
            .get(&path)
            .unwrap_or_else(|| panic!("schema has no key {path}"));
        (join(o.shown, name), key)
    }

    /// Reports the keys of `o` that the schema does not know, or that do not apply where
    /// `applies` says no.
    pub fn unknown_keys(&mut self, o: &Obj, applies: impl Fn(&Key) -> Result<(), String>) {
        for name in o.map.keys() {
            let shown = join(o.shown, name);
            match schema().get(&join(o.schema, name)) {
                None => {
                    let known: Vec<&str> = schema()
                        .children(o.schema)
                        .map(|k| k.path.rsplit('.').next().unwrap_or(k.path))
                        .collect();
                    self.bad(format!(
                        "{shown} is not a known key (known here: {})",
                        known.join(", ")
                    ))
                }
                Some(k) => {
                    if let Err(why) = applies(k) {
                        self.bad(format!("{shown} {why}"));
                    }
                }
            }
        }
    }

    /// The object at `name` inside `o`, if there is one; a value that is not an object is a
    /// problem.
    pub fn object<'v>(&mut self, o: &Obj<'v>, name: &str) -> Option<&'v Map<String, Value>> {
        match o.get(name)? {
            Value::Object(m) => Some(m),
            v => {
                self.bad(format!(
                    "{} must be an object, got {}",
                    join(o.shown, name),
                    short(v)
                ));
                None
            }
        }
    }

    /// A number: the file's value or the key's default, in the key's range. `None` for a
    /// problem, or for an absent key without a numeric default.
    pub fn num(&mut self, o: &Obj, name: &str) -> Option<f64> {
        let (shown, key) = self.key(o, name);
        match o.get(name) {
            None => self.default_num(&shown, key, ""),
            Some(v) => self.check_num(&shown, key, v),
        }
    }

    /// A number that is required here (`why`: "for a linear tyre") whatever its default.
    pub fn num_required(&mut self, o: &Obj, name: &str, why: &str) -> Option<f64> {
        let (shown, key) = self.key(o, name);
        match o.get(name) {
            None => {
                self.bad(format!("{shown} is required {why}"));
                None
            }
            Some(v) => self.check_num(&shown, key, v),
        }
    }

    fn default_num(&mut self, shown: &str, key: &Key, why: &str) -> Option<f64> {
        match key.default {
            IfAbsent::Number(d) => Some(d),
            IfAbsent::Required => {
                self.bad(format!("{shown} is required{why}"));
                None
            }
            IfAbsent::RequiredFor4dof(d) if !self.rolls => Some(d),
            IfAbsent::RequiredFor4dof(_) => {
                self.bad(format!("{shown} is required for the 4dof model"));
                None
            }
            _ => None,
        }
    }

    /// `v` as a number of `key`, in its range.
    pub fn check_num(&mut self, shown: &str, key: &Key, v: &Value) -> Option<f64> {
        let Some(x) = v.as_f64() else {
            self.bad(format!("{shown} must be a number, got {}", short(v)));
            return None;
        };
        self.check_range(shown, key, x)
    }

    /// `x` in the range of `key`.
    pub fn check_range(&mut self, shown: &str, key: &Key, x: f64) -> Option<f64> {
        if key.ty == Ty::Integer && x.fract() != 0.0 {
            self.bad(format!("{shown} must be a whole number, got {x}"));
            return None;
        }
        if let Ty::NumberChoice = key.ty {
            let ok = key.options.iter().any(|(o, _)| o.parse::<f64>() == Ok(x));
            if !ok {
                let o: Vec<&str> = key.options.iter().map(|(v, _)| *v).collect();
                self.bad(format!("{shown} must be {}, got {x}", o.join(" or ")));
                return None;
            }
            return Some(x);
        }
        if !x.is_finite() {
            self.bad(format!("{shown} must be a finite number, got {x}"));
            return None;
        }
        if !key.in_range(x) {
            self.bad(format!("{shown} must be {}, got {x}", key.range_text()));
            return None;
        }
        Some(x)
    }

    /// A number checked against the range of the schema key at `schema_path` (list items).
    pub fn item_num(&mut self, shown: &str, schema_path: &str, v: &Value) -> Option<f64> {
        let key = schema()
            .get(schema_path)
            .unwrap_or_else(|| panic!("schema has no key {schema_path}"));
        self.check_num(shown, key, v)
    }

    /// A boolean, or the key's default; `None` for a problem or a derived default.
    pub fn flag(&mut self, o: &Obj, name: &str) -> Option<bool> {
        let (shown, key) = self.key(o, name);
        match o.get(name) {
            None => match key.default {
                IfAbsent::Boolean(b) => Some(b),
                _ => None,
            },
            Some(Value::Bool(b)) => Some(*b),
            Some(v) => {
                self.bad(format!("{shown} must be true or false, got {}", short(v)));
                None
            }
        }
    }

    /// One of a choice key's options, or its default.
    pub fn choice(&mut self, o: &Obj, name: &str) -> Option<&'static str> {
        let (shown, key) = self.key(o, name);
        let v = match o.get(name) {
            None => {
                return match key.default {
                    IfAbsent::Text(t) => Some(t),
                    IfAbsent::Required => {
                        self.bad(format!("{shown} is required"));
                        None
                    }
                    _ => None,
                }
            }
            Some(v) => v,
        };
        let found = v
            .as_str()
            .and_then(|s| key.options.iter().find(|(o, _)| *o == s));
        match found {
            Some((o, _)) => Some(o),
            None => {
                let o: Vec<String> = key
                    .options
                    .iter()
                    .map(|(v, _)| format!("\"{v}\""))
                    .collect();
                let list = match o.len() {
                    0 | 1 => o.join(""),
                    n => format!("{} or {}", o[..n - 1].join(", "), o[n - 1]),
                };
                self.bad(format!("{shown} must be {list}, got {}", short(v)));
                None
            }
        }
    }

    /// A string (or the key's default text).
    pub fn text(&mut self, o: &Obj, name: &str) -> Option<String> {
        let (shown, key) = self.key(o, name);
        match o.get(name) {
            None => match key.default {
                IfAbsent::Text(t) => Some(t.to_string()),
                _ => None,
            },
            Some(Value::String(s)) => Some(s.clone()),
            Some(v) => {
                self.bad(format!("{shown} must be a string, got {}", short(v)));
                None
            }
        }
    }

    /// A list (absent: empty).
    pub fn list<'v>(&mut self, o: &Obj<'v>, name: &str) -> Option<&'v [Value]> {
        let (shown, key) = self.key(o, name);
        match o.get(name) {
            None => {
                if key.default == IfAbsent::Required {
                    self.bad(format!("{shown} is required"));
                    None
                } else {
                    Some(&[])
                }
            }
            Some(Value::Array(a)) => Some(a),
            Some(v) => {
                self.bad(format!("{shown} must be a list, got {}", short(v)));
                None
            }
        }
    }
}

/// A value as shown in a message: JSON, cut short.
pub(super) fn short(v: &Value) -> String {
    let s = v.to_string();
    if s.chars().count() > 60 {
        format!("{}…", s.chars().take(57).collect::<String>())
    } else {
        s
    }
}
