//! The scenario file (../shared/interfaces.md): parse, apply `--set` overrides, resolve presets
//! by name, and validate every key once, with errors that name the key, the value and what was
//! expected. Everything downstream receives checked SI values and never sees user input.
//!
//! The full format (every key, unit, default and range) is documented in docs/scenario.md.

use crate::fuzzy::{fis::problems_to_string, Fis};
use crate::presets;
use crate::tyre::{MagicFormula, Tyre, TyreTable, TyreTableFile};
use crate::vehicle::{axle_roll, rocker_n_phi_m, AxleRoll, DriveModel, RearRollLaw, Vehicle};
use serde::Deserialize;
use serde_json::Value;

/// Longest simulated time accepted, s.
pub const MAX_DURATION_S: f64 = 3600.0;
/// Most output samples accepted (duration / output_dt).
pub const MAX_SAMPLES: f64 = 2.0e6;
/// Speeds accepted, km/h (the slip-angle formulas divide by U).
pub const MIN_SPEED_KMH: f64 = 1.0;
pub const MAX_SPEED_KMH: f64 = 400.0;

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

// ---------------------------------------------------------------- raw (serde) layer
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    #[serde(default)]
    name: String,
    #[serde(default)]
    #[allow(dead_code)] // free text for people; accepted, not used
    notes: Value,
    model: String,
    speed_kmh: f64,
    duration_s: f64,
    vehicle: RawVehicle,
    manoeuvre: RawManoeuvre,
    #[serde(default)]
    driver: Option<RawDriver>,
    #[serde(default)]
    solver: Option<RawSolver>,
    #[serde(default)]
    output_dt_s: Option<f64>,
    #[serde(default)]
    limits: Option<RawLimits>,
    #[serde(default)]
    wheel_pulses: Vec<RawPulse>,
    /// open-loop speed: [t_s, throttle 0-1, brake line pressure MPa] points (4DOF)
    #[serde(default)]
    speed_schedule: Vec<[f64; 3]>,
}

/// HANDSIM's open-loop brake or traction pulse on one wheel (ch. 4.4), 4DOF only.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPulse {
    wheel: String,
    kind: String,
    start_s: f64,
    duration_s: f64,
    #[serde(default)]
    pressure_mpa: Option<f64>,
    #[serde(default)]
    force_n: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawVehicle {
    #[serde(default)]
    #[allow(dead_code)] // free text for people; accepted, not used
    name: String,
    #[serde(default)]
    #[allow(dead_code)]
    notes: Value,
    mass_kg: f64,
    izz_kgm2: f64,
    #[serde(default)]
    ixx_kgm2: Option<f64>,
    a_m: f64,
    b_m: f64,
    #[serde(default)]
    track_front_m: Option<f64>,
    #[serde(default)]
    track_rear_m: Option<f64>,
    #[serde(default)]
    cg_height_m: Option<f64>,
    #[serde(default)]
    roll_centre_front_m: Option<f64>,
    #[serde(default)]
    roll_centre_rear_m: Option<f64>,
    #[serde(default)]
    unsprung_mass_front_kg: Option<f64>,
    #[serde(default)]
    unsprung_mass_rear_kg: Option<f64>,
    #[serde(default)]
    unsprung_cg_height_m: Option<f64>,
    #[serde(default)]
    steering_ratio: Option<f64>,
    tyre: RawTyre,
    #[serde(default)]
    suspension: Option<RawSuspension>,
    #[serde(default)]
    wheel_radius_m: Option<f64>,
    #[serde(default)]
    brake_gain_nm_per_mpa: Option<f64>,
    #[serde(default)]
    brake_balance_front: Option<f64>,
    #[serde(default)]
    max_brake_pressure_mpa: Option<f64>,
    #[serde(default)]
    drive: Option<String>,
    #[serde(default)]
    drive_gain_nm: Option<f64>,
    #[serde(default)]
    road_friction: Option<f64>,
    #[serde(default)]
    rolling_resistance_coeff: Option<f64>,
    #[serde(default)]
    drag_area_m2: Option<f64>,
    #[serde(default)]
    friction_ellipse: Option<bool>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTyre {
    kind: String,
    #[serde(default)]
    cornering_stiffness_front_n_per_rad: Option<f64>,
    #[serde(default)]
    cornering_stiffness_rear_n_per_rad: Option<f64>,
    #[serde(default)]
    table: Option<Value>,
    #[serde(default)]
    table_rear: Option<Value>,
    /// "odd" (default) or "as_printed"
    #[serde(default)]
    symmetry: Option<String>,
    #[serde(default)]
    magic_formula: Option<MagicFormula>,
    /// use the table's aligning moments in the yaw equation (C5's algnmof); default false
    #[serde(default)]
    aligning_moment: Option<bool>,
    /// HANDSIM's Camber Force Coef. per axle (both tyres), N/rad; default 0
    #[serde(default)]
    camber_stiffness_front_n_per_rad: Option<f64>,
    #[serde(default)]
    camber_stiffness_rear_n_per_rad: Option<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawSuspension {
    spring_rate_front_n_per_m: Option<f64>,
    spring_rate_rear_n_per_m: Option<f64>,
    damper_rate_front_ns_per_m: Option<f64>,
    damper_rate_rear_ns_per_m: Option<f64>,
    anti_roll_bar_front_nm_per_rad: Option<f64>,
    anti_roll_bar_rear_nm_per_rad: Option<f64>,
    roll_coefficient_front_m2: Option<f64>,
    roll_coefficient_rear_m2: Option<f64>,
    aux_damper_rate_ns_per_m: Option<f64>,
    aux_n_phi_m: Option<f64>,
    rocker: Option<String>,
    roll_stiffness_front_nm_per_rad: Option<f64>,
    roll_stiffness_rear_nm_per_rad: Option<f64>,
    roll_damping_front_nms_per_rad: Option<f64>,
    roll_damping_rear_nms_per_rad: Option<f64>,
    /// HANDSIM's Roll Steer Coef.: road-wheel steer per roll angle (rad/rad), 4DOF
    roll_steer_front: Option<f64>,
    roll_steer_rear: Option<f64>,
    /// HANDSIM's Wheel Camber w/ roll: camber per roll angle (rad/rad), 4DOF
    camber_with_roll_front: Option<f64>,
    camber_with_roll_rear: Option<f64>,
    /// "constant" (default) or "ch4.3": the rear roll stiffness and damping as functions of the
    /// roll angle, as in the ch. 4.3 code
    rear_roll_law: Option<String>,
}

#[derive(Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
enum RawManoeuvre {
    ConstantSteer {
        steer_deg: f64,
    },
    StepSteer {
        steer_deg: f64,
        #[serde(default)]
        step_time_s: f64,
    },
    SineSteer {
        amplitude_deg: f64,
        period_s: f64,
        #[serde(default)]
        cycles: Option<f64>,
    },
    RampSteer {
        rate_deg_per_s: f64,
        #[serde(default)]
        max_deg: Option<f64>,
    },
    SteerTable {
        points: Vec<[f64; 2]>,
    },
    Path {
        points_m: Vec<[f64; 2]>,
    },
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawDriver {
    fis: Option<String>,
    output: Option<String>,
    sample_time_s: Option<f64>,
    reach_radius_m: Option<f64>,
    hit_radius_m: Option<f64>,
    steering_wheel_limit_deg: Option<f64>,
    wrap_error2: Option<bool>,
    error2_sign: Option<f64>,
    no_rule: Option<String>,
    points: Option<usize>,
    speed_control: Option<bool>,
    yaw_control: Option<bool>,
    yaw_error_unit: Option<String>,
    speed_error_unit: Option<String>,
    incremental_rate_per_s: Option<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawSolver {
    method: Option<String>,
    rel_tol: Option<f64>,
    abs_tol: Option<f64>,
    step_s: Option<f64>,
    max_step_s: Option<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawLimits {
    max_sideslip_deg: Option<f64>,
    max_yaw_rate_degps: Option<f64>,
    max_roll_deg: Option<f64>,
    max_path_deviation_m: Option<f64>,
}

// ---------------------------------------------------------------- checked layer
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Manoeuvre {
    ConstantSteer {
        steer_rad: f64,
    },
    StepSteer {
        steer_rad: f64,
        step_time_s: f64,
    },
    SineSteer {
        amplitude_rad: f64,
        period_s: f64,
        cycles: Option<f64>,
    },
    RampSteer {
        rate_radps: f64,
        max_rad: f64,
    },
    Table,
    Path,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputMode {
    Absolute,
    Incremental,
}
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoRule {
    MidRange,
    Hold,
}
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum YawErrorUnit {
    RadPerS,
    DegPerS,
}
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpeedErrorUnit {
    MPerS,
    KmPerH,
    Fraction,
}

#[derive(Clone, Debug)]
pub struct DriverCfg {
    /// shared: a run's pilot keeps a copy of this config and builds its engine from the
    /// system, which then is copied once per run (for the engine), not twice
    pub fis: std::sync::Arc<Fis>,
    pub fis_name: String,
    pub output: OutputMode,
    pub sample_time_s: f64,
    pub reach_radius_m: f64,
    pub hit_radius_m: f64,
    pub steering_wheel_limit_deg: f64,
    pub wrap_error2: bool,
    pub error2_sign: f64,
    pub no_rule: NoRule,
    pub points: usize,
    pub speed_control: bool,
    pub yaw_control: bool,
    pub yaw_error_unit: YawErrorUnit,
    pub speed_error_unit: SpeedErrorUnit,
    pub incremental_rate_per_s: f64,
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
    pub model: crate::model::ModelKind,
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

fn check(key: &str, v: f64, ok: bool, expect: &str) -> R<f64> {
    if !v.is_finite() {
        return err(format!("{key} must be a finite number, got {v}"));
    }
    if !ok {
        return err(format!("{key} must be {expect}, got {v}"));
    }
    Ok(v)
}
fn positive(key: &str, v: f64) -> R<f64> {
    check(key, v, v > 0.0, "> 0")
}
fn non_negative(key: &str, v: f64) -> R<f64> {
    check(key, v, v >= 0.0, ">= 0")
}
fn within(key: &str, v: f64, lo: f64, hi: f64) -> R<f64> {
    check(key, v, v >= lo && v <= hi, &format!("in [{lo}, {hi}]"))
}
fn need(key: &str, v: Option<f64>, why: &str) -> R<f64> {
    v.ok_or_else(|| ScenarioError(format!("{key} is required {why}")))
}

fn from_value<T: serde::de::DeserializeOwned>(v: Value, what: &str) -> R<T> {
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

fn tyre_table(v: &Value, key: &str, odd: bool) -> R<TyreTable> {
    let file: TyreTableFile = match v {
        Value::String(name) => {
            let text = presets::get("tyres", name).ok_or_else(|| {
                ScenarioError(format!(
                    "{key}: no tyre table named \"{name}\" (presets: {})",
                    presets::names("tyres").join(", ")
                ))
            })?;
            from_value(
                serde_json::from_str(text)
                    .map_err(|e| ScenarioError(format!("tyre preset {name}: {e}")))?,
                key,
            )?
        }
        Value::Object(_) => from_value(v.clone(), key)?,
        _ => return err(format!("{key} must be a preset name or a table object")),
    };
    TyreTable::from_file(&file, odd).map_err(|e| ScenarioError(format!("{key}: {e}")))
}

fn build_tyre(t: &RawTyre) -> R<Tyre> {
    match t.kind.as_str() {
        _ if t.aligning_moment == Some(true) && t.kind != "table" => err(format!(
            "vehicle.tyre.aligning_moment needs a table tyre with aligning moments, got kind \"{}\"",
            t.kind
        )),
        "linear" => Ok(Tyre::Linear {
            front_n_per_rad: positive(
                "vehicle.tyre.cornering_stiffness_front_n_per_rad",
                need(
                    "vehicle.tyre.cornering_stiffness_front_n_per_rad",
                    t.cornering_stiffness_front_n_per_rad,
                    "for a linear tyre",
                )?,
            )?,
            rear_n_per_rad: positive(
                "vehicle.tyre.cornering_stiffness_rear_n_per_rad",
                need(
                    "vehicle.tyre.cornering_stiffness_rear_n_per_rad",
                    t.cornering_stiffness_rear_n_per_rad,
                    "for a linear tyre",
                )?,
            )?,
        }),
        "table" => {
            let odd = match t.symmetry.as_deref().unwrap_or("odd") {
                "odd" => true,
                "as_printed" => false,
                s => {
                    return err(format!(
                        "vehicle.tyre.symmetry must be \"odd\" or \"as_printed\", got \"{s}\""
                    ))
                }
            };
            let v = t.table.as_ref().ok_or_else(|| {
                ScenarioError("vehicle.tyre.table is required for a table tyre".into())
            })?;
            let mut front = tyre_table(v, "vehicle.tyre.table", odd)?;
            let mut rear = match &t.table_rear {
                Some(v) => tyre_table(v, "vehicle.tyre.table_rear", odd)?,
                None => front.clone(),
            };
            if t.aligning_moment == Some(true) {
                if front.moment.is_none() || rear.moment.is_none() {
                    return err("vehicle.tyre.aligning_moment needs a table with aligning_moment_nm (the dunlop-d8 preset has one), got a table without".to_string());
                }
            } else {
                front.moment = None;
                rear.moment = None;
            }
            Ok(Tyre::Table { front, rear })
        }
        "magic_formula" => {
            let m = t.magic_formula.clone().ok_or_else(|| {
                ScenarioError(
                    "vehicle.tyre.magic_formula {b, c, mu, e, fz_nominal_n} is required".into(),
                )
            })?;
            positive("vehicle.tyre.magic_formula.b", m.b)?;
            positive("vehicle.tyre.magic_formula.c", m.c)?;
            positive("vehicle.tyre.magic_formula.mu", m.mu)?;
            check("vehicle.tyre.magic_formula.e", m.e, m.e <= 1.0, "<= 1")?;
            positive("vehicle.tyre.magic_formula.fz_nominal_n", m.fz_nominal_n)?;
            within(
                "vehicle.tyre.magic_formula.load_sensitivity",
                m.load_sensitivity,
                -1.0,
                1.0,
            )?;
            Ok(Tyre::Magic(m))
        }
        k => err(format!(
            "vehicle.tyre.kind must be \"linear\", \"table\" or \"magic_formula\", got \"{k}\""
        )),
    }
}

fn build_vehicle(r: &RawVehicle, four_dof: bool) -> R<Vehicle> {
    let why4 = "for the 4dof model";
    let mass_kg = positive("vehicle.mass_kg", r.mass_kg)?;
    let izz = positive("vehicle.izz_kgm2", r.izz_kgm2)?;
    let a_m = non_negative("vehicle.a_m", r.a_m)?;
    let b_m = non_negative("vehicle.b_m", r.b_m)?;
    if !(a_m + b_m > 0.0) {
        return err(format!(
            "vehicle.a_m + vehicle.b_m (wheelbase) must be > 0, got {}",
            a_m + b_m
        ));
    }
    let opt = |key: &str, v: Option<f64>, default: f64| -> R<f64> {
        non_negative(key, v.unwrap_or(default))
    };
    let get4 = |key: &str, v: Option<f64>| -> R<f64> {
        if four_dof {
            positive(key, need(key, v, why4)?)
        } else {
            positive(key, v.unwrap_or(1.0))
        }
    };
    let ixx = get4("vehicle.ixx_kgm2", r.ixx_kgm2)?;
    let tf = get4("vehicle.track_front_m", r.track_front_m)?;
    let tr = get4("vehicle.track_rear_m", r.track_rear_m)?;
    let hcg = if four_dof {
        positive(
            "vehicle.cg_height_m",
            need("vehicle.cg_height_m", r.cg_height_m, why4)?,
        )?
    } else {
        opt("vehicle.cg_height_m", r.cg_height_m, 0.0)?
    };
    let rcf = opt("vehicle.roll_centre_front_m", r.roll_centre_front_m, 0.0)?;
    let rcr = opt("vehicle.roll_centre_rear_m", r.roll_centre_rear_m, 0.0)?;
    let muf = opt(
        "vehicle.unsprung_mass_front_kg",
        r.unsprung_mass_front_kg,
        0.0,
    )?;
    let mur = opt(
        "vehicle.unsprung_mass_rear_kg",
        r.unsprung_mass_rear_kg,
        0.0,
    )?;
    if muf + mur >= mass_kg {
        return err(format!("vehicle.unsprung_mass_front_kg + unsprung_mass_rear_kg must be < mass_kg ({mass_kg}), got {}", muf + mur));
    }
    let hu = opt("vehicle.unsprung_cg_height_m", r.unsprung_cg_height_m, 0.0)?;
    let ratio = positive("vehicle.steering_ratio", r.steering_ratio.unwrap_or(16.0))?;
    let tyre = build_tyre(&r.tyre)?;
    let s = r.suspension.as_ref();
    let sus = |f: fn(&RawSuspension) -> Option<f64>| s.and_then(f);
    let (roll_front, roll_rear, rear_roll_law) = {
        let kf = opt(
            "vehicle.suspension.spring_rate_front_n_per_m",
            sus(|s| s.spring_rate_front_n_per_m),
            0.0,
        )?;
        let kr = opt(
            "vehicle.suspension.spring_rate_rear_n_per_m",
            sus(|s| s.spring_rate_rear_n_per_m),
            0.0,
        )?;
        let cf = opt(
            "vehicle.suspension.damper_rate_front_ns_per_m",
            sus(|s| s.damper_rate_front_ns_per_m),
            0.0,
        )?;
        let cr = opt(
            "vehicle.suspension.damper_rate_rear_ns_per_m",
            sus(|s| s.damper_rate_rear_ns_per_m),
            0.0,
        )?;
        let arbf = opt(
            "vehicle.suspension.anti_roll_bar_front_nm_per_rad",
            sus(|s| s.anti_roll_bar_front_nm_per_rad),
            0.0,
        )?;
        let arbr = opt(
            "vehicle.suspension.anti_roll_bar_rear_nm_per_rad",
            sus(|s| s.anti_roll_bar_rear_nm_per_rad),
            0.0,
        )?;
        let coef_f = opt(
            "vehicle.suspension.roll_coefficient_front_m2",
            sus(|s| s.roll_coefficient_front_m2),
            tf * tf / 2.0,
        )?;
        let coef_r = opt(
            "vehicle.suspension.roll_coefficient_rear_m2",
            sus(|s| s.roll_coefficient_rear_m2),
            tr * tr / 2.0,
        )?;
        let aux = opt(
            "vehicle.suspension.aux_damper_rate_ns_per_m",
            sus(|s| s.aux_damper_rate_ns_per_m),
            0.0,
        )?;
        let rocker = s.and_then(|s| s.rocker.clone());
        let n_phi = match (sus(|s| s.aux_n_phi_m), rocker) {
            (Some(n), None) => non_negative("vehicle.suspension.aux_n_phi_m", n)?,
            (None, Some(name)) => rocker_n_phi_m(&name).ok_or_else(|| {
                ScenarioError(format!("vehicle.suspension.rocker must be \"original\", \"a\" or \"b\", got \"{name}\""))
            })?,
            (Some(_), Some(_)) => return err("vehicle.suspension: give aux_n_phi_m or rocker, not both"),
            (None, None) => rocker_n_phi_m("original").unwrap(),
        };
        let mut front = axle_roll(kf, cf, coef_f, arbf, 0.0, 0.0);
        // the auxiliary damper of the rear load-transfer mechanism: C = 2 n_phi^2 * C_aux (Table 6.1)
        let mut rear = axle_roll(kr, cr, coef_r, arbr, aux, 2.0 * n_phi * n_phi);
        if let Some(v) = sus(|s| s.roll_stiffness_front_nm_per_rad) {
            front.stiffness_nm_per_rad =
                non_negative("vehicle.suspension.roll_stiffness_front_nm_per_rad", v)?;
        }
        if let Some(v) = sus(|s| s.roll_stiffness_rear_nm_per_rad) {
            rear.stiffness_nm_per_rad =
                non_negative("vehicle.suspension.roll_stiffness_rear_nm_per_rad", v)?;
        }
        if let Some(v) = sus(|s| s.roll_damping_front_nms_per_rad) {
            front.damping_nms_per_rad =
                non_negative("vehicle.suspension.roll_damping_front_nms_per_rad", v)?;
        }
        if let Some(v) = sus(|s| s.roll_damping_rear_nms_per_rad) {
            rear.damping_nms_per_rad =
                non_negative("vehicle.suspension.roll_damping_rear_nms_per_rad", v)?;
        }
        let law = match s
            .and_then(|s| s.rear_roll_law.as_deref())
            .unwrap_or("constant")
        {
            "constant" => RearRollLaw::Constant,
            "ch4.3" => {
                if sus(|s| s.roll_stiffness_rear_nm_per_rad).is_some()
                    || sus(|s| s.roll_damping_rear_nms_per_rad).is_some()
                {
                    return err("vehicle.suspension.rear_roll_law \"ch4.3\" derives the rear roll stiffness and damping from the roll angle; drop roll_stiffness_rear_nm_per_rad / roll_damping_rear_nms_per_rad");
                }
                // zero at zero roll: the static checks below see the front axle alone
                rear = AxleRoll {
                    stiffness_nm_per_rad: 0.0,
                    damping_nms_per_rad: 0.0,
                };
                RearRollLaw::Ch43 {
                    spring_n_per_m: kr,
                    damper_ns_per_m: cr,
                    aux_damper_ns_per_m: aux,
                }
            }
            l => {
                return err(format!(
                "vehicle.suspension.rear_roll_law must be \"constant\" or \"ch4.3\", got \"{l}\""
            ))
            }
        };
        (front, rear, law)
    };
    let drive = match r.drive.as_deref().unwrap_or("traction_limit") {
        "traction_limit" => DriveModel::TractionLimit,
        "gain" => DriveModel::Gain {
            drive_gain_nm: positive(
                "vehicle.drive_gain_nm",
                need(
                    "vehicle.drive_gain_nm",
                    r.drive_gain_nm,
                    "when vehicle.drive is \"gain\"",
                )?,
            )?,
        },
        d => {
            return err(format!(
                "vehicle.drive must be \"traction_limit\" or \"gain\", got \"{d}\""
            ))
        }
    };
    // roll steer and camber with roll: rad per rad of roll, 0 by default, |value| <= limit
    let coefficients =
        |key: &str, (front, rear): (Option<f64>, Option<f64>), limit: f64| -> R<[f64; 2]> {
            let one = |end: &str, v: Option<f64>| {
                within(
                    &format!("vehicle.suspension.{key}_{end}"),
                    v.unwrap_or(0.0),
                    -limit,
                    limit,
                )
            };
            Ok([one("front", front)?, one("rear", rear)?])
        };
    let v = Vehicle {
        mass_kg,
        izz_kgm2: izz,
        ixx_kgm2: ixx,
        a_m,
        b_m,
        track_front_m: tf,
        track_rear_m: tr,
        cg_height_m: hcg,
        roll_centre_front_m: rcf,
        roll_centre_rear_m: rcr,
        unsprung_mass_front_kg: muf,
        unsprung_mass_rear_kg: mur,
        unsprung_cg_height_m: hu,
        steering_ratio: ratio,
        tyre,
        roll_front,
        roll_rear,
        rear_roll_law,
        wheel_radius_m: positive("vehicle.wheel_radius_m", r.wheel_radius_m.unwrap_or(0.29))?,
        brake_gain_nm_per_pa: non_negative(
            "vehicle.brake_gain_nm_per_mpa",
            r.brake_gain_nm_per_mpa.unwrap_or(20.0),
        )? * 1e-6,
        brake_balance_front: within(
            "vehicle.brake_balance_front",
            r.brake_balance_front.unwrap_or(0.5),
            0.0,
            1.0,
        )?,
        max_brake_pressure_pa: positive(
            "vehicle.max_brake_pressure_mpa",
            r.max_brake_pressure_mpa.unwrap_or(13.0),
        )? * 1e6,
        drive,
        road_friction: positive("vehicle.road_friction", r.road_friction.unwrap_or(1.0))?,
        rolling_resistance_coeff: within(
            "vehicle.rolling_resistance_coeff",
            r.rolling_resistance_coeff.unwrap_or(0.0),
            0.0,
            0.5,
        )?,
        drag_area_m2: opt("vehicle.drag_area_m2", r.drag_area_m2, 0.0)?,
        friction_ellipse: r.friction_ellipse.unwrap_or(false),
        roll_steer: coefficients(
            "roll_steer",
            (sus(|s| s.roll_steer_front), sus(|s| s.roll_steer_rear)),
            1.0,
        )?,
        camber_with_roll: coefficients(
            "camber_with_roll",
            (
                sus(|s| s.camber_with_roll_front),
                sus(|s| s.camber_with_roll_rear),
            ),
            2.0,
        )?,
        camber_stiffness_n_per_rad: [
            within(
                "vehicle.tyre.camber_stiffness_front_n_per_rad",
                r.tyre.camber_stiffness_front_n_per_rad.unwrap_or(0.0),
                0.0,
                1e7,
            )?,
            within(
                "vehicle.tyre.camber_stiffness_rear_n_per_rad",
                r.tyre.camber_stiffness_rear_n_per_rad.unwrap_or(0.0),
                0.0,
                1e7,
            )?,
        ],
    };
    if four_dof {
        let d = v.roll_arm_m();
        let ms = v.sprung_mass_kg();
        let k = v.roll_stiffness_total_nm_per_rad();
        if k <= ms * crate::tyre::G_MPS2 * d {
            return err(format!(
                "vehicle roll stiffness ({k:.0} N m/rad, from vehicle.suspension) must exceed m_s g d = {:.0} N m/rad or the body rolls over; give spring rates or roll_stiffness_*_nm_per_rad",
                ms * crate::tyre::G_MPS2 * d
            ));
        }
        if v.roll_damping_total_nms_per_rad() <= 0.0 {
            return err("vehicle roll damping must be > 0 for the 4dof model: give vehicle.suspension.damper_rate_*_ns_per_m or roll_damping_*_nms_per_rad");
        }
    }
    Ok(v)
}

fn load_fis(spec: &str) -> R<(Fis, String)> {
    let (text, name) = if spec.contains("[System]") {
        (spec.to_string(), "inline".to_string())
    } else {
        let t = presets::get("fis", spec).ok_or_else(|| {
            ScenarioError(format!(
                "driver.fis: no fuzzy system named \"{spec}\" (presets: {}; or give the .fis text)",
                presets::names("fis").join(", ")
            ))
        })?;
        (t.to_string(), spec.to_string())
    };
    let fis = Fis::parse(&text).map_err(|p| {
        ScenarioError(format!(
            "driver.fis ({name}) has problems:\n{}",
            problems_to_string(&p)
        ))
    })?;
    Ok((fis, name))
}

impl Scenario {
    /// Parses scenario JSON text, applies `--set` assignments, resolves presets and validates.
    pub fn from_json(text: &str, sets: &[String]) -> R<Scenario> {
        let mut root: Value = serde_json::from_str(text)
            .map_err(|e| ScenarioError(format!("scenario is not valid JSON: {e}")))?;
        if !root.is_object() {
            return err("scenario must be a JSON object");
        }
        for s in sets {
            apply_set(&mut root, s)?;
        }
        Self::from_value(root)
    }

    pub fn from_value(mut root: Value) -> R<Scenario> {
        resolve_named(&mut root)?;
        let raw: RawScenario = from_value(root, "scenario")?;
        let model = match raw.model.as_str() {
            "2dof" => crate::model::ModelKind::TwoDof,
            "4dof" => crate::model::ModelKind::FourDof,
            m => return err(format!("model must be \"2dof\" or \"4dof\", got \"{m}\"")),
        };
        let four = model == crate::model::ModelKind::FourDof;
        let speed_kmh = within("speed_kmh", raw.speed_kmh, MIN_SPEED_KMH, MAX_SPEED_KMH)?;
        let duration_s = check(
            "duration_s",
            raw.duration_s,
            raw.duration_s > 0.0 && raw.duration_s <= MAX_DURATION_S,
            &format!("> 0 and <= {MAX_DURATION_S}"),
        )?;
        let output_dt_s = within("output_dt_s", raw.output_dt_s.unwrap_or(0.01), 1e-4, 1.0)?;
        if duration_s / output_dt_s > MAX_SAMPLES {
            return err(format!(
                "duration_s / output_dt_s must be <= {MAX_SAMPLES} samples, got {:.0}",
                duration_s / output_dt_s
            ));
        }
        let vehicle = build_vehicle(&raw.vehicle, four)?;
        let mut steer_table = Vec::new();
        let mut path_m = Vec::new();
        let manoeuvre = match raw.manoeuvre {
            RawManoeuvre::ConstantSteer { steer_deg } => Manoeuvre::ConstantSteer {
                steer_rad: within("manoeuvre.steer_deg", steer_deg, -45.0, 45.0)?.to_radians(),
            },
            RawManoeuvre::StepSteer {
                steer_deg,
                step_time_s,
            } => Manoeuvre::StepSteer {
                steer_rad: within("manoeuvre.steer_deg", steer_deg, -45.0, 45.0)?.to_radians(),
                step_time_s: non_negative("manoeuvre.step_time_s", step_time_s)?,
            },
            RawManoeuvre::SineSteer {
                amplitude_deg,
                period_s,
                cycles,
            } => Manoeuvre::SineSteer {
                amplitude_rad: within("manoeuvre.amplitude_deg", amplitude_deg, -45.0, 45.0)?
                    .to_radians(),
                period_s: positive("manoeuvre.period_s", period_s)?,
                cycles: match cycles {
                    Some(c) => Some(positive("manoeuvre.cycles", c)?),
                    None => None,
                },
            },
            RawManoeuvre::RampSteer {
                rate_deg_per_s,
                max_deg,
            } => Manoeuvre::RampSteer {
                rate_radps: within("manoeuvre.rate_deg_per_s", rate_deg_per_s, -100.0, 100.0)?
                    .to_radians(),
                max_rad: within("manoeuvre.max_deg", max_deg.unwrap_or(45.0), 0.0, 45.0)?
                    .to_radians(),
            },
            RawManoeuvre::SteerTable { points } => {
                if points.is_empty() {
                    return err("manoeuvre.points must hold at least one [t_s, steer_deg] pair");
                }
                for (i, p) in points.iter().enumerate() {
                    non_negative(&format!("manoeuvre.points[{i}][0] (t_s)"), p[0])?;
                    within(
                        &format!("manoeuvre.points[{i}][1] (steer_deg)"),
                        p[1],
                        -45.0,
                        45.0,
                    )?;
                    if i > 0 && p[0] <= points[i - 1][0] {
                        return err(format!(
                            "manoeuvre.points times must increase, got {} after {}",
                            p[0],
                            points[i - 1][0]
                        ));
                    }
                }
                steer_table = points.iter().map(|p| (p[0], p[1].to_radians())).collect();
                Manoeuvre::Table
            }
            RawManoeuvre::Path { points_m } => {
                if points_m.len() < 2 {
                    return err(format!("manoeuvre.points_m needs the start point and at least one target, got {} points", points_m.len()));
                }
                for (i, p) in points_m.iter().enumerate() {
                    for (k, c) in p.iter().enumerate() {
                        within(&format!("manoeuvre.points_m[{i}][{k}]"), *c, -1e5, 1e5)?;
                    }
                    if i > 0
                        && crate::math::hypot(p[0] - points_m[i - 1][0], p[1] - points_m[i - 1][1])
                            < 1e-6
                    {
                        return err(format!(
                            "manoeuvre.points_m[{i}] repeats the point before it ({:?})",
                            p
                        ));
                    }
                }
                path_m = points_m.clone();
                Manoeuvre::Path
            }
        };
        let driver = if manoeuvre == Manoeuvre::Path {
            let d = raw.driver.unwrap_or_default();
            let default_fis = if four { "yaw-control" } else { "path-2dof" };
            let (fis, fis_name) = load_fis(d.fis.as_deref().unwrap_or(default_fis))?;
            for need_in in ["Error1", "Error2", "Distance"] {
                if fis.input_index(need_in).is_none() {
                    return err(format!("driver.fis ({fis_name}) must have an input named {need_in}; its inputs are {:?}", fis.inputs.iter().map(|v| &v.name).collect::<Vec<_>>()));
                }
            }
            if fis.output_index("SteerAngle").is_none() {
                return err(format!(
                    "driver.fis ({fis_name}) must have an output named SteerAngle"
                ));
            }
            let has_yaw = fis.input_index("YawError").is_some();
            let has_speed =
                fis.input_index("SpeedError").is_some() && fis.output_index("Throttle").is_some();
            let speed_control = d.speed_control.unwrap_or(four && has_speed);
            let yaw_control = d.yaw_control.unwrap_or(false);
            if speed_control && !four {
                return err(
                    "driver.speed_control needs the 4dof model (the 2dof model has constant speed)",
                );
            }
            if yaw_control && !four {
                return err("driver.yaw_control needs the 4dof model");
            }
            if speed_control && !has_speed {
                return err(format!("driver.speed_control needs a fuzzy system with input SpeedError and output Throttle ({fis_name} has neither)"));
            }
            if yaw_control && !has_yaw {
                return err(format!("driver.yaw_control needs a fuzzy system with input YawError and outputs Pbif, Pbir, Pbof, Pbor ({fis_name} has none)"));
            }
            let sample = within(
                "driver.sample_time_s",
                d.sample_time_s.unwrap_or(output_dt_s),
                1e-4,
                1.0,
            )?;
            let ratio = sample / output_dt_s;
            if (ratio - ratio.round()).abs() > 1e-9 || ratio.round() < 1.0 {
                return err(format!("driver.sample_time_s must be a whole multiple of output_dt_s ({output_dt_s}), got {sample}"));
            }
            Some(DriverCfg {
                fis: std::sync::Arc::new(fis),
                fis_name,
                output: match d.output.as_deref().unwrap_or("absolute") {
                    "absolute" => OutputMode::Absolute,
                    "incremental" => OutputMode::Incremental,
                    o => return err(format!("driver.output must be \"absolute\" or \"incremental\", got \"{o}\"")),
                },
                sample_time_s: sample,
                reach_radius_m: positive("driver.reach_radius_m", d.reach_radius_m.unwrap_or(0.5))?,
                hit_radius_m: positive("driver.hit_radius_m", d.hit_radius_m.unwrap_or(1.0))?,
                steering_wheel_limit_deg: within("driver.steering_wheel_limit_deg", d.steering_wheel_limit_deg.unwrap_or(90.0), 1.0, 1080.0)?,
                wrap_error2: d.wrap_error2.unwrap_or(true),
                error2_sign: match d.error2_sign.unwrap_or(-1.0) {
                    s if s == 1.0 || s == -1.0 => s,
                    s => return err(format!("driver.error2_sign must be 1 or -1, got {s}")),
                },
                no_rule: match d.no_rule.as_deref().unwrap_or("mid_range") {
                    "mid_range" => NoRule::MidRange,
                    "hold" => NoRule::Hold,
                    o => return err(format!("driver.no_rule must be \"mid_range\" or \"hold\", got \"{o}\"")),
                },
                points: {
                    let p = d.points.unwrap_or(101);
                    if !(2..=100_000).contains(&p) {
                        return err(format!("driver.points must be in [2, 100000], got {p}"));
                    }
                    p
                },
                speed_control,
                yaw_control,
                yaw_error_unit: match d.yaw_error_unit.as_deref().unwrap_or("rad_per_s") {
                    "rad_per_s" => YawErrorUnit::RadPerS,
                    "deg_per_s" => YawErrorUnit::DegPerS,
                    o => return err(format!("driver.yaw_error_unit must be \"rad_per_s\" or \"deg_per_s\", got \"{o}\"")),
                },
                speed_error_unit: match d.speed_error_unit.as_deref().unwrap_or("m_per_s") {
                    "m_per_s" => SpeedErrorUnit::MPerS,
                    "km_per_h" => SpeedErrorUnit::KmPerH,
                    "fraction" => SpeedErrorUnit::Fraction,
                    o => return err(format!("driver.speed_error_unit must be \"m_per_s\", \"km_per_h\" or \"fraction\", got \"{o}\"")),
                },
                incremental_rate_per_s: positive("driver.incremental_rate_per_s", d.incremental_rate_per_s.unwrap_or(1.0))?,
            })
        } else {
            if raw.driver.is_some() {
                return err("driver is only used with manoeuvre.kind \"path\"");
            }
            None
        };
        let s = raw.solver.unwrap_or_default();
        let solver = match s.method.as_deref().unwrap_or("dopri5") {
            "dopri5" | "ode45" => crate::solver::Method::Dopri5 {
                rel_tol: within("solver.rel_tol", s.rel_tol.unwrap_or(1e-6), 1e-13, 1e-1)?,
                abs_tol: within("solver.abs_tol", s.abs_tol.unwrap_or(1e-9), 1e-15, 1e-1)?,
            },
            "fast" => crate::solver::Method::Dopri5 {
                rel_tol: 1e-3,
                abs_tol: 1e-6,
            },
            "accurate" => crate::solver::Method::Dopri5 {
                rel_tol: 1e-9,
                abs_tol: 1e-12,
            },
            "rk4" => crate::solver::Method::Rk4 {
                step_s: within("solver.step_s", s.step_s.unwrap_or(0.001), 1e-5, 0.1)?,
            },
            m => {
                return err(format!(
                "solver.method must be \"dopri5\", \"fast\", \"accurate\" or \"rk4\", got \"{m}\""
            ))
            }
        };
        let max_step_s = within("solver.max_step_s", s.max_step_s.unwrap_or(0.1), 1e-5, 10.0)?;
        let l = raw.limits.unwrap_or_default();
        let limits = Limits {
            max_sideslip_deg: within(
                "limits.max_sideslip_deg",
                l.max_sideslip_deg.unwrap_or(30.0),
                1.0,
                180.0,
            )?,
            max_yaw_rate_degps: positive(
                "limits.max_yaw_rate_degps",
                l.max_yaw_rate_degps.unwrap_or(180.0),
            )?,
            max_roll_deg: within(
                "limits.max_roll_deg",
                l.max_roll_deg.unwrap_or(15.0),
                0.1,
                90.0,
            )?,
            max_path_deviation_m: positive(
                "limits.max_path_deviation_m",
                l.max_path_deviation_m.unwrap_or(50.0),
            )?,
        };
        let mut wheel_pulses = Vec::new();
        for (i, p) in raw.wheel_pulses.iter().enumerate() {
            let key = |k: &str| format!("wheel_pulses[{i}].{k}");
            if !four {
                return err(format!(
                    "{}: wheel pulses need the 4dof model",
                    key("wheel")
                ));
            }
            let wheel = match p.wheel.as_str() {
                "fl" => 0,
                "fr" => 1,
                "rl" => 2,
                "rr" => 3,
                w => {
                    return err(format!(
                        "{} must be \"fl\", \"fr\", \"rl\" or \"rr\", got \"{w}\"",
                        key("wheel")
                    ))
                }
            };
            let (brake, amount) = match (p.kind.as_str(), p.pressure_mpa, p.force_n) {
                ("brake", Some(mpa), None) => {
                    (true, within(&key("pressure_mpa"), mpa, 0.0, 100.0)? * 1e6)
                }
                ("drive", None, Some(f)) => (false, within(&key("force_n"), f, 0.0, 1e5)?),
                ("brake", _, _) => {
                    return err(format!(
                        "{} needs pressure_mpa (and no force_n)",
                        key("kind")
                    ))
                }
                ("drive", _, _) => {
                    return err(format!(
                        "{} needs force_n (and no pressure_mpa)",
                        key("kind")
                    ))
                }
                (k, _, _) => {
                    return err(format!(
                        "{} must be \"brake\" or \"drive\", got \"{k}\"",
                        key("kind")
                    ))
                }
            };
            wheel_pulses.push(WheelPulse {
                wheel,
                brake,
                start_s: non_negative(&key("start_s"), p.start_s)?,
                duration_s: positive(&key("duration_s"), p.duration_s)?,
                amount,
            });
        }
        let mut speed_schedule = Vec::new();
        for (i, p) in raw.speed_schedule.iter().enumerate() {
            let key = |k: &str| format!("speed_schedule[{i}].{k}");
            if !four {
                return err(format!(
                    "speed_schedule needs the 4dof model (the 2dof model has constant speed), got model \"{}\"",
                    raw.model
                ));
            }
            if manoeuvre == Manoeuvre::Path {
                return err("speed_schedule is for open-loop manoeuvres; on a path the driver's speed control sets throttle and brakes".to_string());
            }
            let t = non_negative(&key("t_s"), p[0])?;
            if let Some(&(t0, _, _)) = speed_schedule.last() {
                if !(t > t0) {
                    return err(format!(
                        "{} must increase from point to point, got {t} after {t0}",
                        key("t_s")
                    ));
                }
            }
            let throttle = within(&key("throttle"), p[1], 0.0, 1.0)?;
            let mpa = within(
                &key("brake_mpa"),
                p[2],
                0.0,
                vehicle.max_brake_pressure_pa / 1e6,
            )?;
            speed_schedule.push((t, throttle, mpa * 1e6));
        }
        Ok(Scenario {
            speed_schedule,
            wheel_pulses,
            name: raw.name,
            model,
            speed_mps: speed_kmh / 3.6,
            duration_s,
            output_dt_s,
            vehicle,
            manoeuvre,
            steer_table,
            path_m,
            driver,
            solver,
            max_step_s,
            limits,
        })
    }

    /// Open-loop road-wheel steer angle at time t, rad.
    pub fn open_loop_steer_rad(&self, t: f64) -> f64 {
        match self.manoeuvre {
            Manoeuvre::ConstantSteer { steer_rad } => steer_rad,
            Manoeuvre::StepSteer {
                steer_rad,
                step_time_s,
            } => {
                if t >= step_time_s {
                    steer_rad
                } else {
                    0.0
                }
            }
            Manoeuvre::SineSteer {
                amplitude_rad,
                period_s,
                cycles,
            } => {
                if cycles.is_some_and(|c| t > c * period_s) {
                    0.0
                } else {
                    amplitude_rad * crate::math::sin(2.0 * std::f64::consts::PI * t / period_s)
                }
            }
            Manoeuvre::RampSteer {
                rate_radps,
                max_rad,
            } => (rate_radps * t).clamp(-max_rad, max_rad),
            Manoeuvre::Table => {
                let tab = &self.steer_table;
                if t <= tab[0].0 {
                    return tab[0].1;
                }
                for w in tab.windows(2) {
                    if t <= w[1].0 {
                        return w[0].1 + (w[1].1 - w[0].1) * (t - w[0].0) / (w[1].0 - w[0].0);
                    }
                }
                tab[tab.len() - 1].1
            }
            Manoeuvre::Path => 0.0,
        }
    }

    /// Times at which the open-loop input has a corner (the loop puts a step boundary there).
    pub fn input_breaks_s(&self) -> Vec<f64> {
        match self.manoeuvre {
            Manoeuvre::StepSteer { step_time_s, .. } => vec![step_time_s],
            Manoeuvre::SineSteer {
                period_s,
                cycles: Some(c),
                ..
            } => vec![c * period_s],
            Manoeuvre::RampSteer {
                rate_radps,
                max_rad,
            } if rate_radps != 0.0 => vec![(max_rad / rate_radps).abs()],
            Manoeuvre::Table => self.steer_table.iter().map(|p| p.0).collect(),
            _ => vec![],
        }
        .into_iter()
        .chain(
            self.wheel_pulses
                .iter()
                .flat_map(|p| [p.start_s, p.start_s + p.duration_s]),
        )
        .chain(self.speed_schedule.iter().map(|p| p.0))
        .collect()
    }

    /// Throttle (0-1) and brake line pressure (Pa) of the speed schedule at time t.
    pub fn scheduled_throttle_brake(&self, t: f64) -> (f64, f64) {
        let s = &self.speed_schedule;
        match s.iter().position(|p| p.0 > t) {
            None => s.last().map_or((0.0, 0.0), |p| (p.1, p.2)),
            Some(0) => (s[0].1, s[0].2),
            Some(k) => {
                let (a, b) = (s[k - 1], s[k]);
                let w = (t - a.0) / (b.0 - a.0);
                (a.1 + w * (b.1 - a.1), a.2 + w * (b.2 - a.2))
            }
        }
    }
}
