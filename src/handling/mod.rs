//! Standard handling tests (`handsim test`): each test builds its manoeuvres from a scenario's
//! vehicle and model, runs them through the ordinary run loop and computes the standard's
//! metrics from the channels. One module per test, one entry in `TESTS`.
//!
//! A test's parameters (`--param KEY=VALUE`) have defaults from the standard; the test speed is
//! the scenario's `speed_kmh` where the test has one.

mod circle;
mod frequency;
mod lane_change;
mod signal;
mod sine_dwell;
mod step;

pub use signal::{crossing_time, sine_fit, SineFit};

use crate::run::{run_keeping, Keep, RunOutput};
use crate::scenario::{apply_set, Scenario};
use crate::vehicle::Vehicle;
use serde_json::{json, Map, Value};

/// The tests: (name, label).
pub const TESTS: &[(&str, &str)] = &[
    (
        "iso4138-constant-radius",
        "ISO 4138 steady-state circular driving, constant radius",
    ),
    ("iso7401-step", "ISO 7401 step steer"),
    (
        "iso7401-frequency",
        "ISO 7401 frequency response (sine steer)",
    ),
    ("iso3888-1", "ISO 3888-1 double lane change"),
    ("iso3888-2", "ISO 3888-2 obstacle avoidance"),
    (
        "sine-with-dwell",
        "Sine with dwell (FMVSS 126, UN R140): ESC",
    ),
];

/// One pass/fail criterion of a standard or regulation.
#[derive(Clone, Debug, PartialEq)]
pub struct Criterion {
    pub name: String,
    pub value: f64,
    /// "<=" or ">="
    pub comparison: &'static str,
    pub limit: f64,
    pub pass: bool,
}

impl Criterion {
    pub fn at_most(name: impl Into<String>, value: f64, limit: f64) -> Criterion {
        Criterion {
            name: name.into(),
            value,
            comparison: "<=",
            limit,
            pass: value <= limit,
        }
    }
    pub fn at_least(name: impl Into<String>, value: f64, limit: f64) -> Criterion {
        Criterion {
            name: name.into(),
            value,
            comparison: ">=",
            limit,
            pass: value >= limit,
        }
    }
}

/// What a test gives: its metrics, its verdict where a criterion exists, and its runs.
pub struct Outcome {
    pub test: &'static str,
    pub metrics: Map<String, Value>,
    /// None where the standard gives no criterion
    pub pass: Option<bool>,
    pub criteria: Vec<Criterion>,
    /// every run, with a label (what `--out` writes as CSV)
    pub runs: Vec<(String, RunOutput)>,
}

impl Outcome {
    /// The contract's JSON object: `{test, metrics, pass, criteria, runs}`.
    pub fn to_json(&self) -> Value {
        json!({
            "test": self.test,
            "metrics": Value::Object(self.metrics.clone()),
            "pass": self.pass,
            "criteria": self.criteria.iter().map(|c| json!({
                "name": c.name, "value": num(c.value), "comparison": c.comparison,
                "limit": num(c.limit), "pass": c.pass,
            })).collect::<Vec<_>>(),
            "runs": self.runs.len(),
        })
    }
}

/// A number for JSON (a non-finite value is null).
pub fn num(v: f64) -> Value {
    if v.is_finite() {
        json!(v)
    } else {
        Value::Null
    }
}

/// A test's parameters: `--param KEY=VALUE`, each read once with its default; what is left
/// unread is an error that names the test's parameters.
pub struct Params {
    given: Vec<(String, f64)>,
    read: Vec<&'static str>,
}

impl Params {
    pub fn new(given: &[(String, f64)]) -> Params {
        Params {
            given: given.to_vec(),
            read: Vec::new(),
        }
    }
    /// The parameter `key`, or `default`; it must lie in [lo, hi].
    pub fn get(
        &mut self,
        key: &'static str,
        default: f64,
        lo: f64,
        hi: f64,
    ) -> Result<f64, String> {
        self.read.push(key);
        match self.given.iter().rfind(|(k, _)| k == key) {
            None => Ok(default),
            Some((_, v)) if (lo..=hi).contains(v) => Ok(*v),
            Some((_, v)) => Err(format!("--param {key} must be in [{lo}, {hi}], got {v}")),
        }
    }
    fn check_unknown(&self, test: &str) -> Result<(), String> {
        for (k, _) in &self.given {
            if !self.read.contains(&k.as_str()) {
                return Err(format!(
                    "--param {k} is not a parameter of {test} (its parameters: {})",
                    self.read.join(", ")
                ));
            }
        }
        Ok(())
    }
}

/// The scenario a test starts from: its vehicle, model, solver and limits.
pub struct Base {
    root: Value,
    /// the vehicle as the scenario gives it (SI)
    pub vehicle: Vehicle,
    pub model: &'static str,
    pub speed_kmh: f64,
    /// the scenario's driver object, if it has one (the lane changes drive with it)
    pub driver: Option<Value>,
}

impl Base {
    pub fn new(text: &str, sets: &[String]) -> Result<Base, String> {
        let mut root = crate::scenario::root_with_sets(text, sets).map_err(|e| e.0)?;
        // the driver (the path tests drive with it) is checked where a test uses it: an
        // open-loop scenario may carry one for them
        let driver = root.as_object_mut().and_then(|o| o.remove("driver"));
        if root.pointer("/manoeuvre/kind").and_then(Value::as_str) == Some("path") {
            // a path scenario without its driver is still a path scenario
            root["driver"] = json!({});
        }
        let sc = Scenario::from_value(root.clone()).map_err(|e| e.0)?;
        // an assignment resolves a vehicle preset's name into its object, which the tests keep
        apply_set(&mut root, &format!("model={}", sc.model.name)).map_err(|e| e.0)?;
        Ok(Base {
            vehicle: sc.vehicle.clone(),
            model: sc.model.name,
            speed_kmh: sc.speed_mps * 3.6,
            driver,
            root,
        })
    }

    /// The base with the test's manoeuvre: no driver, speed schedule, pulses or ESC of the base.
    pub fn scenario(
        &self,
        name: &str,
        manoeuvre: Value,
        speed_kmh: f64,
        duration_s: f64,
        output_dt_s: f64,
        driver: Option<Value>,
    ) -> Result<Scenario, String> {
        self.scenario_with(
            name,
            manoeuvre,
            speed_kmh,
            duration_s,
            output_dt_s,
            driver,
            None,
        )
    }

    /// `scenario` with an `esc` object (yaw-rate control under the open-loop steer).
    #[allow(clippy::too_many_arguments)]
    pub fn scenario_with(
        &self,
        name: &str,
        manoeuvre: Value,
        speed_kmh: f64,
        duration_s: f64,
        output_dt_s: f64,
        driver: Option<Value>,
        esc: Option<Value>,
    ) -> Result<Scenario, String> {
        let mut root = self.root.clone();
        let o = root.as_object_mut().expect("an object");
        for k in ["driver", "speed_schedule", "wheel_pulses", "notes", "esc"] {
            o.remove(k);
        }
        if let Some(e) = esc {
            o.insert("esc".into(), e);
        }
        o.insert("name".into(), json!(name));
        o.insert("manoeuvre".into(), manoeuvre);
        o.insert("speed_kmh".into(), json!(speed_kmh));
        o.insert("duration_s".into(), json!(duration_s));
        o.insert("output_dt_s".into(), json!(output_dt_s));
        if let Some(d) = driver {
            o.insert("driver".into(), d);
        }
        Scenario::from_value(root).map_err(|e| format!("{name}: {}", e.0))
    }

    /// The linear car's road-wheel steer for a steady lateral acceleration at a speed, rad:
    /// δ = (L/U² + K)·ay.
    pub fn linear_steer_rad(&self, speed_mps: f64, lat_acc_mps2: f64) -> f64 {
        let v = &self.vehicle;
        (v.wheelbase_m() / (speed_mps * speed_mps) + v.understeer_gradient_rad_per_mps2())
            * lat_acc_mps2
    }
}

/// Runs a scenario with its channels.
pub fn simulate(sc: &Scenario) -> RunOutput {
    run_keeping(sc, &|| 0.0, Keep::Channels)
}

/// A channel of a run (empty if the run has none).
pub fn col<'a>(o: &'a RunOutput, name: &str) -> &'a [f64] {
    o.columns.get(name).unwrap_or(&[])
}

/// Runs test `name` on the scenario (JSON text with `--set` assignments).
pub fn run_test(
    name: &str,
    text: &str,
    sets: &[String],
    params: &[(String, f64)],
) -> Result<Outcome, String> {
    let base = Base::new(text, sets)?;
    let mut p = Params::new(params);
    let out = match name {
        "iso4138-constant-radius" => circle::run(&base, &mut p),
        "iso7401-step" => step::run(&base, &mut p),
        "iso7401-frequency" => frequency::run(&base, &mut p),
        "iso3888-1" => lane_change::run(&base, &mut p, lane_change::Variant::Iso3888_1),
        "iso3888-2" => lane_change::run(&base, &mut p, lane_change::Variant::Iso3888_2),
        "sine-with-dwell" => sine_dwell::run(&base, &mut p),
        _ => {
            return Err(format!(
                "no test named {name} (tests: {})",
                TESTS.iter().map(|t| t.0).collect::<Vec<_>>().join(", ")
            ))
        }
    }?;
    p.check_unknown(name)?;
    Ok(out)
}
