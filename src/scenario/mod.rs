//! The scenario file (../shared/interfaces.md): parse, apply `--set` overrides, resolve presets
//! by name, and validate every key against the schema (`schema.rs`), reporting every problem at
//! once with the key, the value and what was expected. Everything downstream receives checked
//! SI values and never sees user input.
//!
//! The full format (every key, unit, default and range) is documented in docs/scenario.md,
//! which `handsim docs` writes from the schema.

pub mod doc;
mod driver;
mod manoeuvre;
mod reader;
pub mod schema;
mod vehicle;

pub use driver::{
    BrakeWheels, DriverCfg, DriverKind, FuzzyPilotCfg, GeometricCfg, NoRule, OutputMode,
    SpeedErrorUnit, SpeedPlanCfg, SteeringLawCfg, TargetAdvance, YawErrorInput, YawErrorUnit,
    YawReference,
};
pub use manoeuvre::Manoeuvre;

use crate::presets;
use crate::vehicle::Vehicle;
use reader::{Obj, Reader};
use serde_json::{Map, Value};

/// Longest simulated time accepted, s.
pub const MAX_DURATION_S: f64 = 3600.0;
/// Most output samples accepted (duration / output_dt).
pub const MAX_SAMPLES: f64 = 2.0e6;

/// Every problem of a scenario, one per line.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError(pub String);
impl std::fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
type R<T> = Result<T, ScenarioError>;
fn err<T>(s: impl Into<String>) -> R<T> {
    Err(ScenarioError(s.into()))
}

#[derive(Clone, Debug)]
pub struct Limits {
    pub max_sideslip_deg: f64,
    pub max_yaw_rate_degps: f64,
    pub max_roll_deg: f64,
    pub max_path_deviation_m: f64,
}

#[derive(Clone, Debug)]
pub struct Scenario {
    pub name: String,
    pub model: &'static crate::models::ModelSpec,
    pub speed_mps: f64,
    pub duration_s: f64,
    pub output_dt_s: f64,
    pub vehicle: Vehicle,
    pub manoeuvre: Manoeuvre,
    /// (t_s, road-wheel steer rad) for `Manoeuvre::Table`
    pub steer_table: Vec<(f64, f64)>,
    /// for `Manoeuvre::Path`: start point, then the targets
    pub path_m: Vec<[f64; 2]>,
    pub driver: Option<DriverCfg>,
    /// yaw-rate control by braking under an open-loop steer
    pub esc: Option<crate::driver::esc::EscCfg>,
    pub solver: crate::solver::Method,
    pub max_step_s: f64,
    pub limits: Limits,
    pub wheel_pulses: Vec<WheelPulse>,
    /// open-loop throttle and brake schedule: (t_s, throttle 0-1, line pressure Pa) points,
    /// interpolated linearly and held beyond the ends; empty = none
    pub speed_schedule: Vec<(f64, f64, f64)>,
}

/// A brake (pressure) or drive (force) pulse on one wheel over [start_s, start_s + duration_s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelPulse {
    /// 0 FL, 1 FR, 2 RL, 3 RR
    pub wheel: usize,
    pub brake: bool,
    pub start_s: f64,
    pub duration_s: f64,
    /// brake line pressure, Pa (brake) or drive force, N (drive)
    pub amount: f64,
}

pub(crate) fn from_value<T: serde::de::DeserializeOwned>(v: Value, what: &str) -> R<T> {
    serde_path_to_error::deserialize(v).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner().to_string();
        let inner = inner
            .split(" at line ")
            .next()
            .unwrap_or(&inner)
            .to_string();
        if path.is_empty() || path == "." {
            ScenarioError(format!("{what}: {inner}"))
        } else {
            ScenarioError(format!("{what}: {path}: {inner}"))
        }
    })
}

/// Parses a dotted `KEY=VALUE`; VALUE is JSON if it parses as JSON, else a string.
pub fn apply_set(root: &mut Value, assignment: &str) -> R<()> {
    let (key, val) = assignment
        .split_once('=')
        .ok_or_else(|| ScenarioError(format!("--set expects KEY=VALUE, got '{assignment}'")))?;
    let key = key.trim();
    if key.is_empty() {
        return err(format!("--set expects KEY=VALUE, got '{assignment}'"));
    }
    let value: Value = serde_json::from_str(val).unwrap_or_else(|_| Value::String(val.to_string()));
    resolve_named(root)?;
    let mut cur = root;
    let parts: Vec<&str> = key.split('.').collect();
    for (i, p) in parts.iter().enumerate() {
        let last = i + 1 == parts.len();
        if let Ok(ix) = p.parse::<usize>() {
            let arr = cur.as_array_mut().ok_or_else(|| {
                ScenarioError(format!(
                    "--set {key}: '{p}' indexes something that is not an array"
                ))
            })?;
            let n = arr.len();
            let slot = arr.get_mut(ix).ok_or_else(|| {
                ScenarioError(format!("--set {key}: index {ix} out of range (length {n})"))
            })?;
            if last {
                *slot = value;
                return Ok(());
            }
            cur = slot;
        } else {
            let obj = cur.as_object_mut().ok_or_else(|| {
                ScenarioError(format!(
                    "--set {key}: '{p}' is inside something that is not an object"
                ))
            })?;
            if last {
                obj.insert(p.to_string(), value);
                return Ok(());
            }
            cur = obj
                .entry(p.to_string())
                .or_insert_with(|| Value::Object(Default::default()));
        }
        resolve_named(cur)?;
    }
    Ok(())
}

/// Replaces a preset name by its object where a scenario allows either (vehicle, tyre table).
fn resolve_named(v: &mut Value) -> R<()> {
    if let Some(obj) = v.as_object_mut() {
        if let Some(Value::String(name)) = obj.get("vehicle") {
            let text = presets::get("vehicles", name).ok_or_else(|| {
                ScenarioError(format!(
                    "vehicle: no preset named \"{name}\" (presets: {})",
                    presets::names("vehicles").join(", ")
                ))
            })?;
            let parsed: Value = serde_json::from_str(text)
                .map_err(|e| ScenarioError(format!("preset vehicle {name}: {e}")))?;
            obj.insert("vehicle".into(), parsed);
        }
    }
    Ok(())
}

/// Scenario JSON text as an object with `--set` assignments applied (not yet validated).
pub fn root_with_sets(text: &str, sets: &[String]) -> R<Value> {
    let mut root: Value = serde_json::from_str(text)
        .map_err(|e| ScenarioError(format!("scenario is not valid JSON: {e}")))?;
    if !root.is_object() {
        return err("scenario must be a JSON object");
    }
    for s in sets {
        apply_set(&mut root, s)?;
    }
    Ok(root)
}

impl Scenario {
    /// Parses scenario JSON text, applies `--set` assignments, resolves presets and validates.
    pub fn from_json(text: &str, sets: &[String]) -> R<Scenario> {
        Self::from_value(root_with_sets(text, sets)?)
    }

    /// Validates a scenario object: every problem at once, or the checked scenario.
    pub fn from_value(mut root: Value) -> R<Scenario> {
        resolve_named(&mut root)?;
        let Value::Object(map) = &root else {
            return err("scenario must be a JSON object");
        };
        let top = Obj {
            shown: "",
            schema: "",
            map,
        };
        // the keys a rolling model needs are required when the model is one
        let spec = map
            .get("model")
            .and_then(Value::as_str)
            .and_then(crate::models::by_name);
        let mut r = Reader {
            problems: Vec::new(),
            rolls: spec.is_some_and(|m| m.caps.roll),
            pitches: spec.is_some_and(|m| m.caps.pitch),
            speed_state: spec.is_some_and(|m| m.caps.speed),
            model: spec.map_or("", |m| m.name),
        };
        let built = build(&mut r, &top);
        match built {
            Some(s) if r.problems.is_empty() => Ok(s),
            _ => {
                if r.problems.is_empty() {
                    r.bad("scenario: invalid");
                }
                Err(ScenarioError(r.problems.join("\n")))
            }
        }
    }
}

/// The object at `name` of `o` as an `Obj` (an empty one when absent or not an object, which
/// `Reader::object` reports).
fn child<'v>(r: &mut Reader, o: &Obj<'v>, name: &'v str, empty: &'v Map<String, Value>) -> Obj<'v> {
    Obj {
        shown: name,
        schema: name,
        map: r.object(o, name).unwrap_or(empty),
    }
}

/// The object at `name`, which the scenario must have (a problem if it has not).
fn required_child<'v>(
    r: &mut Reader,
    o: &Obj<'v>,
    name: &'v str,
    empty: &'v Map<String, Value>,
) -> Option<Obj<'v>> {
    if !o.has(name) {
        r.bad(format!("{name} is required"));
        return None;
    }
    Some(child(r, o, name, empty))
}

/// Every key of the scenario, checked; `None` when there was a problem.
fn build(r: &mut Reader, top: &Obj) -> Option<Scenario> {
    let empty = Map::new();
    r.unknown_keys(top, |_| Ok(()));
    let name = r.text(top, "name");
    let model = r.choice(top, "model").and_then(crate::models::by_name);
    let four = r.rolls;
    let speed_kmh = r.num(top, "speed_kmh");
    let duration_s = r.num(top, "duration_s");
    let output_dt_s = r.num(top, "output_dt_s");
    if let (Some(d), Some(dt)) = (duration_s, output_dt_s) {
        if d / dt > MAX_SAMPLES {
            r.bad(format!(
                "duration_s / output_dt_s must be <= {MAX_SAMPLES} samples, got {:.0}",
                d / dt
            ));
        }
    }
    let vehicle =
        required_child(r, top, "vehicle", &empty).and_then(|v| vehicle::build_vehicle(r, &v));
    let parsed = required_child(r, top, "manoeuvre", &empty).and_then(|m| manoeuvre::parse(r, &m));
    let is_path = parsed
        .as_ref()
        .is_some_and(|p| p.manoeuvre == Manoeuvre::Path);
    let driver = match (is_path, top.has("driver")) {
        (true, _) => {
            let d = child(r, top, "driver", &empty);
            let lat_acc = vehicle.as_ref().map_or(8.0, |v| v.lateral_acc_limit_mps2());
            driver::parse(r, &d, output_dt_s, lat_acc)
        }
        (false, true) if parsed.is_some() => {
            r.bad("driver is only used with manoeuvre.kind \"path\"");
            None
        }
        (false, _) => None,
    };
    let esc = match (top.has("esc"), is_path, four) {
        (false, _, _) => None,
        (true, true, _) => {
            r.bad(
                "esc is for open-loop manoeuvres; on a path it is the driver's driver.yaw_control",
            );
            None
        }
        (true, false, false) => {
            r.bad("esc needs the 4dof or 6dof model (it brakes single wheels)");
            None
        }
        (true, false, true) => {
            let e = child(r, top, "esc", &empty);
            driver::esc(r, &e)
        }
    };
    let s = child(r, top, "solver", &empty);
    let (solver, max_step_s) = solver(r, &s);
    let l = child(r, top, "limits", &empty);
    let limits = limits(r, &l);
    let wheel_pulses = wheel_pulses(r, top, four);
    let max_mpa = vehicle.as_ref().map(|v| v.max_brake_pressure_pa / 1e6);
    let speed_schedule = speed_schedule(r, top, four, is_path, max_mpa);
    let parsed = parsed?;
    if is_path && driver.is_none() {
        return None;
    }
    Some(Scenario {
        name: name?,
        model: model?,
        speed_mps: speed_kmh? / 3.6,
        duration_s: duration_s?,
        output_dt_s: output_dt_s?,
        vehicle: vehicle?,
        manoeuvre: parsed.manoeuvre,
        steer_table: parsed.steer_table,
        path_m: parsed.path_m,
        driver,
        esc,
        solver: solver?,
        max_step_s: max_step_s?,
        limits: limits?,
        wheel_pulses: wheel_pulses?,
        speed_schedule: speed_schedule?,
    })
}

fn solver(r: &mut Reader, s: &Obj) -> (Option<crate::solver::Method>, Option<f64>) {
    use crate::solver::Method;
    r.unknown_keys(s, |_| Ok(()));
    let method = match r.choice(s, "method") {
        Some("dopri5" | "ode45") => {
            let (rel, abs) = (r.num(s, "rel_tol"), r.num(s, "abs_tol"));
            rel.zip(abs)
                .map(|(rel_tol, abs_tol)| Method::Dopri5 { rel_tol, abs_tol })
        }
        Some("fast") => Some(Method::Dopri5 {
            rel_tol: 1e-3,
            abs_tol: 1e-6,
        }),
        Some("accurate") => Some(Method::Dopri5 {
            rel_tol: 1e-9,
            abs_tol: 1e-12,
        }),
        Some(_) => r.num(s, "step_s").map(|step_s| Method::Rk4 { step_s }),
        None => None,
    };
    (method, r.num(s, "max_step_s"))
}

fn limits(r: &mut Reader, l: &Obj) -> Option<Limits> {
    r.unknown_keys(l, |_| Ok(()));
    let sideslip = r.num(l, "max_sideslip_deg");
    let yaw = r.num(l, "max_yaw_rate_degps");
    let roll = r.num(l, "max_roll_deg");
    let path = r.num(l, "max_path_deviation_m");
    Some(Limits {
        max_sideslip_deg: sideslip?,
        max_yaw_rate_degps: yaw?,
        max_roll_deg: roll?,
        max_path_deviation_m: path?,
    })
}

fn wheel_pulses(r: &mut Reader, top: &Obj, four: bool) -> Option<Vec<WheelPulse>> {
    let list = r.list(top, "wheel_pulses")?;
    let mut out = Vec::with_capacity(list.len());
    let mut ok = true;
    for (i, item) in list.iter().enumerate() {
        let shown = format!("wheel_pulses[{i}]");
        let Value::Object(map) = item else {
            r.bad(format!(
                "{shown} must be an object, got {}",
                reader::short(item)
            ));
            ok = false;
            continue;
        };
        let p = Obj {
            shown: &shown,
            schema: "wheel_pulses[]",
            map,
        };
        if !four {
            r.bad(format!("{shown}.wheel: wheel pulses need the 4dof model"));
            ok = false;
            continue;
        }
        r.unknown_keys(&p, |_| Ok(()));
        let wheel = r.choice(&p, "wheel").map(|w| match w {
            "fl" => 0,
            "fr" => 1,
            "rl" => 2,
            _ => 3,
        });
        let kind = r.choice(&p, "kind");
        let amount = match (kind, p.has("pressure_mpa"), p.has("force_n")) {
            (Some("brake"), true, false) => r.num(&p, "pressure_mpa").map(|mpa| mpa * 1e6),
            (Some("drive"), false, true) => r.num(&p, "force_n"),
            (Some("brake"), _, _) => {
                r.bad(format!("{shown}.kind needs pressure_mpa (and no force_n)"));
                None
            }
            (Some(_), _, _) => {
                r.bad(format!("{shown}.kind needs force_n (and no pressure_mpa)"));
                None
            }
            (None, _, _) => None,
        };
        let start = r.num(&p, "start_s");
        let duration = r.num(&p, "duration_s");
        match (wheel, kind, amount, start, duration) {
            (Some(wheel), Some(kind), Some(amount), Some(start_s), Some(duration_s)) => {
                out.push(WheelPulse {
                    wheel,
                    brake: kind == "brake",
                    start_s,
                    duration_s,
                    amount,
                })
            }
            _ => ok = false,
        }
    }
    ok.then_some(out)
}

fn speed_schedule(
    r: &mut Reader,
    top: &Obj,
    four: bool,
    is_path: bool,
    max_mpa: Option<f64>,
) -> Option<Vec<(f64, f64, f64)>> {
    let list = r.list(top, "speed_schedule")?;
    if list.is_empty() {
        return Some(Vec::new());
    }
    if !four {
        r.bad(format!(
            "speed_schedule needs the 4dof or 6dof model (the 2dof model has constant speed), got model {}",
            top.get("model").map_or("none".into(), reader::short)
        ));
        return None;
    }
    if is_path {
        r.bad("speed_schedule is for open-loop manoeuvres; on a path the driver's speed control sets throttle and brakes");
        return None;
    }
    let mut out: Vec<(f64, f64, f64)> = Vec::with_capacity(list.len());
    let mut ok = true;
    for (i, p) in list.iter().enumerate() {
        let key = |k: &str| format!("speed_schedule[{i}].{k}");
        let Some([t, th, mpa]) = p.as_array().map(Vec::as_slice) else {
            r.bad(format!(
                "speed_schedule[{i}] must be [t_s, throttle, brake_mpa], got {}",
                reader::short(p)
            ));
            ok = false;
            continue;
        };
        let t = r.item_num(&key("t_s"), "speed_schedule[].t_s", t);
        let th = r.item_num(&key("throttle"), "speed_schedule[].throttle", th);
        let mpa = r.item_num(&key("brake_mpa"), "speed_schedule[].brake_mpa", mpa);
        if let (Some(m), Some(max)) = (mpa, max_mpa) {
            if m > max {
                r.bad(format!(
                    "{} must be in [0, {max}] (vehicle.max_brake_pressure_mpa), got {m}",
                    key("brake_mpa")
                ));
                ok = false;
                continue;
            }
        }
        match (t, th, mpa) {
            (Some(t), Some(th), Some(mpa)) => {
                if let Some(&(t0, _, _)) = out.last() {
                    if !(t > t0) {
                        r.bad(format!(
                            "{} must increase from point to point, got {t} after {t0}",
                            key("t_s")
                        ));
                        ok = false;
                        continue;
                    }
                }
                out.push((t, th, mpa * 1e6));
            }
            _ => ok = false,
        }
    }
    ok.then_some(out)
}
