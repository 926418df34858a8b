//! `driver`: the Fuzzy Pilot of path runs, with its speed and yaw-rate control.

use super::reader::{Obj, Reader};
use crate::driver::reference_path::PathShape;
use crate::fuzzy::{fis::problems_to_string, Fis};
use crate::presets;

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
/// The yaw controller's reference car (ch. 7.2 reading, `driver.yaw_reference`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum YawReference {
    /// the thesis's: a 2DOF copy with the centre of gravity at mid-wheelbase
    Neutral,
    /// a 2DOF copy of the car as it is (its own understeer)
    AsGiven,
}
/// What the controller's YawError input is (`driver.yaw_error_input`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum YawErrorInput {
    /// the reference's yaw rate minus the car's
    Error,
    /// that error's change per second over the controller sample
    Rate,
}
/// Which wheels the pilot's brake outputs act on (`driver.yaw_brake_wheels`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BrakeWheels {
    /// all four: Pbif, Pbir, Pbof, Pbor
    All,
    /// the front pair only (Pbif, Pbof): the rear outputs are not applied
    Front,
}
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpeedErrorUnit {
    MPerS,
    KmPerH,
    Fraction,
}

/// What every path driver has: its sample, the target radii, the steering limit and the path
/// geometry it is given (Error1, Error2, Distance of ch. 5.3.2).
#[derive(Clone, Debug)]
pub struct DriverCfg {
    pub kind: DriverKind,
    pub sample_time_s: f64,
    pub reach_radius_m: f64,
    pub hit_radius_m: f64,
    pub steering_wheel_limit_deg: f64,
    pub wrap_error2: bool,
    pub error2_sign: f64,
    pub target_advance: TargetAdvance,
    /// the reference path the geometric laws follow and the speed plan reads
    pub path_shape: PathShape,
    /// absent: the speed to hold is `speed_kmh`
    pub speed_plan: Option<SpeedPlanCfg>,
}

/// `driver.speed_plan`: the speed along the path from its curvature.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedPlanCfg {
    pub max_kmh: f64,
    pub lat_acc_max_mps2: f64,
    pub accel_max_mps2: f64,
    pub decel_max_mps2: f64,
}

/// A geometric steering law with what the laws share.
#[derive(Clone, Debug, PartialEq)]
pub struct GeometricCfg {
    pub law: SteeringLawCfg,
    pub steering_rate_limit_degps: f64,
    /// the PI speed controller (models with speed as a state)
    pub speed_gain_per_s: f64,
    pub speed_integral_gain_per_s2: f64,
    /// the model has speed as a state: the PI sets throttle and brakes
    pub holds_speed: bool,
}

/// The geometric steering laws and their own parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SteeringLawCfg {
    PurePursuit {
        lookahead_m: f64,
        lookahead_gain_s: f64,
    },
    Stanley {
        gain_per_s: f64,
        softening_speed_mps: f64,
    },
    Preview {
        preview_time_s: f64,
    },
}

/// When the driver moves on to the next target (`driver.target_advance`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TargetAdvance {
    /// reached (within the reach radius) or behind the car (x' < 0): several at once (5.3.1)
    Behind,
    /// reached, or the car has crossed the line through the target square to the segment that
    /// leads to it: the current target only
    Crossing,
}

/// The steering law and its own parameters (`driver.kind`).
#[derive(Clone, Debug)]
pub enum DriverKind {
    FuzzyPilot(FuzzyPilotCfg),
    Geometric(GeometricCfg),
}

impl DriverCfg {
    /// Whether the driver brakes single wheels toward a reference yaw rate (ch. 7.3.2).
    pub fn yaw_control(&self) -> bool {
        match &self.kind {
            DriverKind::FuzzyPilot(f) => f.yaw_control,
            DriverKind::Geometric(_) => false,
        }
    }
    /// Whether the driver sets throttle and brakes at all.
    pub fn uses_brakes(&self) -> bool {
        match &self.kind {
            DriverKind::FuzzyPilot(f) => f.speed_control || f.yaw_control,
            DriverKind::Geometric(g) => g.holds_speed,
        }
    }
}

/// The Fuzzy Pilot's system and readings.
#[derive(Clone, Debug)]
pub struct FuzzyPilotCfg {
    /// shared: a run's pilot keeps a copy of this config and builds its engine from the
    /// system, which then is copied once per run (for the engine), not twice
    pub fis: std::sync::Arc<Fis>,
    pub fis_name: String,
    pub output: OutputMode,
    pub no_rule: NoRule,
    pub points: usize,
    pub speed_control: bool,
    pub yaw_control: bool,
    pub yaw_error_unit: YawErrorUnit,
    pub yaw_reference: YawReference,
    pub yaw_error_input: YawErrorInput,
    pub yaw_brake_wheels: BrakeWheels,
    /// with speed control: the geometric laws' PI speed controller's (gain 1/s, integral gain
    /// 1/s^2) instead of the system's speed rules (`driver.speed_controller = "pi"`)
    pub speed_pi: Option<(f64, f64)>,
    pub speed_error_unit: SpeedErrorUnit,
    pub incremental_rate_per_s: f64,
}

/// A fuzzy system by preset name, or its `.fis` text.
pub(super) fn load_fis(r: &mut Reader, spec: &str) -> Option<(Fis, String)> {
    let inline = spec.contains("[System]")
        || spec.trim_start().starts_with("Engine:")
        || spec.contains("FUNCTION_BLOCK");
    let (text, name) = if inline {
        (spec.to_string(), "inline".to_string())
    } else {
        let Some(t) = presets::get("fis", spec) else {
            r.bad(format!(
                "driver.fis: no fuzzy system named \"{spec}\" (presets: {}; or give the .fis text)",
                presets::names("fis").join(", ")
            ));
            return None;
        };
        (t.to_string(), spec.to_string())
    };
    match Fis::read_any(&text).map(|r| r.0) {
        Ok(f) => Some((f, name)),
        Err(p) => {
            r.bad(format!(
                "driver.fis ({name}) has problems:\n{}",
                problems_to_string(&p)
            ));
            None
        }
    }
}

/// The driver of a path run; `output_dt_s` is the scenario's output step (the sample time is
/// a whole multiple of it).
pub(super) fn parse(
    r: &mut Reader,
    d: &Obj,
    output_dt_s: Option<f64>,
    lat_acc_default: f64,
) -> Option<DriverCfg> {
    let kind = r.choice(d, "kind");
    r.unknown_keys(d, |k| {
        let applies = k
            .when
            .iter()
            .all(|(p, vs)| *p != "driver.kind" || kind.is_some_and(|kind| vs.contains(&kind)));
        if applies {
            Ok(())
        } else {
            Err(format!(
                "does not apply to driver.kind \"{}\"",
                kind.unwrap_or("")
            ))
        }
    });
    let sample = match (r.num(d, "sample_time_s"), d.has("sample_time_s")) {
        (Some(s), _) => Some(s),
        (None, false) => output_dt_s,
        (None, true) => None,
    };
    if let (Some(s), Some(dt)) = (sample, output_dt_s) {
        let ratio = s / dt;
        if (ratio - ratio.round()).abs() > 1e-9 || ratio.round() < 1.0 {
            r.bad(format!(
                "driver.sample_time_s must be a whole multiple of output_dt_s ({dt}), got {s}"
            ));
        }
    }
    let reach = r.num(d, "reach_radius_m");
    let hit = r.num(d, "hit_radius_m");
    let limit = r.num(d, "steering_wheel_limit_deg");
    let wrap = r.flag(d, "wrap_error2");
    let sign = r.num(d, "error2_sign");
    let advance = r.choice(d, "target_advance").map(|a| match a {
        "behind" => TargetAdvance::Behind,
        _ => TargetAdvance::Crossing,
    });
    let shape = r.choice(d, "path_shape").map(|s| match s {
        "polyline" => PathShape::Polyline,
        _ => PathShape::Spline,
    });
    let plan = speed_plan(r, d, lat_acc_default);
    let kind = match kind? {
        "fuzzy_pilot" => DriverKind::FuzzyPilot(fuzzy_pilot(r, d)?),
        k => DriverKind::Geometric(geometric(r, d, k)?),
    };
    if let (Some(Some(_)), DriverKind::FuzzyPilot(f)) = (&plan, &kind) {
        if r.speed_state && !f.speed_control {
            r.bad(format!("driver.speed_plan needs driver.speed_control with the Fuzzy Pilot in {}: its fuzzy speed control follows the plan (turn it on, with a system that has SpeedError and Throttle; {} is the system now)", r.model, f.fis_name));
        }
    }
    Some(DriverCfg {
        kind,
        sample_time_s: sample?,
        reach_radius_m: reach?,
        hit_radius_m: hit?,
        steering_wheel_limit_deg: limit?,
        wrap_error2: wrap?,
        error2_sign: sign?,
        target_advance: advance?,
        path_shape: shape?,
        speed_plan: plan?,
    })
}

/// `driver.speed_plan`, if the driver has one; `lat_acc_default` is the limit derived from the
/// tyres.
fn speed_plan(r: &mut Reader, d: &Obj, lat_acc_default: f64) -> Option<Option<SpeedPlanCfg>> {
    if !d.has("speed_plan") {
        return Some(None);
    }
    let map = r.object(d, "speed_plan")?;
    let p = Obj {
        shown: "driver.speed_plan",
        schema: "driver.speed_plan",
        map,
    };
    r.unknown_keys(&p, |_| Ok(()));
    let max = r.num(&p, "max_kmh");
    let lat = if p.has("lat_acc_max_mps2") {
        r.num(&p, "lat_acc_max_mps2")
    } else {
        Some(lat_acc_default)
    };
    let accel = r.num(&p, "accel_max_mps2");
    let decel = r.num(&p, "decel_max_mps2");
    Some(Some(SpeedPlanCfg {
        max_kmh: max?,
        lat_acc_max_mps2: lat?,
        accel_max_mps2: accel?,
        decel_max_mps2: decel?,
    }))
}

/// A geometric law's keys (`kind` is its `driver.kind`).
fn geometric(r: &mut Reader, d: &Obj, kind: &str) -> Option<GeometricCfg> {
    let law = match kind {
        "pure_pursuit" => {
            let (l, k) = (r.num(d, "lookahead_m"), r.num(d, "lookahead_gain_s"));
            SteeringLawCfg::PurePursuit {
                lookahead_m: l?,
                lookahead_gain_s: k?,
            }
        }
        "stanley" => {
            let (k, ks) = (
                r.num(d, "cross_track_gain_per_s"),
                r.num(d, "softening_speed_mps"),
            );
            SteeringLawCfg::Stanley {
                gain_per_s: k?,
                softening_speed_mps: ks?,
            }
        }
        "preview" => SteeringLawCfg::Preview {
            preview_time_s: r.num(d, "preview_time_s")?,
        },
        k => unreachable!("driver.kind {k} is in the schema but not parsed"),
    };
    let rate = r.num(d, "steering_rate_limit_degps");
    let holds_speed = r.speed_state;
    let (kp, ki) = if holds_speed {
        (
            r.num(d, "speed_gain_per_s"),
            r.num(d, "speed_integral_gain_per_s2"),
        )
    } else {
        (Some(0.0), Some(0.0))
    };
    Some(GeometricCfg {
        law,
        steering_rate_limit_degps: rate?,
        speed_gain_per_s: kp?,
        speed_integral_gain_per_s2: ki?,
        holds_speed,
    })
}

/// The Fuzzy Pilot's keys.
fn fuzzy_pilot(r: &mut Reader, d: &Obj) -> Option<FuzzyPilotCfg> {
    let four = r.rolls;
    let default_fis = super::schema::DEFAULT_FIS
        .iter()
        .find(|(m, _)| *m == r.model)
        .map_or("path-2dof", |(_, f)| *f);
    let spec = r.text(d, "fis").unwrap_or_else(|| default_fis.to_string());
    let loaded = load_fis(r, &spec);
    let mut caps = None;
    if let Some((fis, name)) = &loaded {
        for need_in in ["Error1", "Error2", "Distance"] {
            if fis.input_index(need_in).is_none() {
                r.bad(format!(
                    "driver.fis ({name}) must have an input named {need_in}; its inputs are {:?}",
                    fis.inputs.iter().map(|v| &v.name).collect::<Vec<_>>()
                ));
            }
        }
        if fis.output_index("SteerAngle").is_none() {
            r.bad(format!(
                "driver.fis ({name}) must have an output named SteerAngle"
            ));
        }
        let has_yaw = fis.input_index("YawError").is_some();
        let has_speed =
            fis.input_index("SpeedError").is_some() && fis.output_index("Throttle").is_some();
        caps = Some((has_speed, has_yaw, name.clone()));
    }
    let speed_control = r.flag(d, "speed_control");
    let yaw_control = r.flag(d, "yaw_control");
    let pi = r.choice(d, "speed_controller") == Some("pi");
    let (speed_control, yaw_control) = match caps {
        Some((has_speed, has_yaw, name)) => {
            let has_speed = has_speed || pi;
            let speed = speed_control.unwrap_or(four && has_speed);
            let yaw = yaw_control.unwrap_or(false);
            if speed && !four {
                r.bad(
                    "driver.speed_control needs the 4dof or 6dof model (the 2dof model has constant speed)",
                );
            } else if speed && !has_speed {
                r.bad(format!("driver.speed_control needs a fuzzy system with input SpeedError and output Throttle ({name} has neither), or driver.speed_controller \"pi\""));
            }
            if yaw && !four {
                r.bad("driver.yaw_control needs the 4dof or 6dof model");
            } else if yaw && !has_yaw {
                r.bad(format!("driver.yaw_control needs a fuzzy system with input YawError and outputs Pbif, Pbir, Pbof, Pbor ({name} has none)"));
            }
            (speed, yaw)
        }
        None => (false, false),
    };
    let output = r.choice(d, "output").map(|o| match o {
        "incremental" => OutputMode::Incremental,
        _ => OutputMode::Absolute,
    });
    let no_rule = r.choice(d, "no_rule").map(|o| match o {
        "hold" => NoRule::Hold,
        _ => NoRule::MidRange,
    });
    let yaw_error_unit = r.choice(d, "yaw_error_unit").map(|o| match o {
        "deg_per_s" => YawErrorUnit::DegPerS,
        _ => YawErrorUnit::RadPerS,
    });
    let yaw_reference = r.choice(d, "yaw_reference").map(|o| match o {
        "as_given" => YawReference::AsGiven,
        _ => YawReference::Neutral,
    });
    let yaw_error_input = r.choice(d, "yaw_error_input").map(|o| match o {
        "rate" => YawErrorInput::Rate,
        _ => YawErrorInput::Error,
    });
    let yaw_brake_wheels = r.choice(d, "yaw_brake_wheels").map(|o| match o {
        "front" => BrakeWheels::Front,
        _ => BrakeWheels::All,
    });
    let speed_error_unit = r.choice(d, "speed_error_unit").map(|o| match o {
        "km_per_h" => SpeedErrorUnit::KmPerH,
        "fraction" => SpeedErrorUnit::Fraction,
        _ => SpeedErrorUnit::MPerS,
    });
    let points = r.num(d, "points");
    let rate = r.num(d, "incremental_rate_per_s");
    // the PI's gains are the geometric laws' defaults (their keys are those laws')
    let pi_gains = |key: &str| match crate::scenario::schema::schema()
        .get(key)
        .map(|k| &k.default)
    {
        Some(crate::scenario::schema::IfAbsent::Number(g)) => *g,
        _ => unreachable!("{key} has a numeric default"),
    };
    let speed_pi = pi.then(|| {
        (
            pi_gains("driver.speed_gain_per_s"),
            pi_gains("driver.speed_integral_gain_per_s2"),
        )
    });
    let (fis, fis_name) = loaded?;
    Some(FuzzyPilotCfg {
        fis: std::sync::Arc::new(fis),
        fis_name,
        output: output?,
        no_rule: no_rule?,
        points: points? as usize,
        speed_control,
        yaw_control,
        yaw_error_unit: yaw_error_unit?,
        yaw_reference: yaw_reference?,
        yaw_error_input: yaw_error_input?,
        yaw_brake_wheels: yaw_brake_wheels?,
        speed_pi,
        speed_error_unit: speed_error_unit?,
        incremental_rate_per_s: rate?,
    })
}

/// `esc`: yaw-rate control by braking under an open-loop steer (4DOF).
pub(super) fn esc(r: &mut Reader, e: &Obj) -> Option<crate::driver::esc::EscCfg> {
    r.unknown_keys(e, |_| Ok(()));
    let spec = r.text(e, "fis")?;
    let (fis, name) = load_fis(r, &spec)?;
    let has = |n: &str| fis.input_index(n).is_some() || fis.output_index(n).is_some();
    if !["YawError", "Pbif", "Pbir", "Pbof", "Pbor"]
        .iter()
        .all(|n| has(n))
    {
        r.bad(format!(
            "esc.fis ({name}) needs input YawError and outputs Pbif, Pbir, Pbof, Pbor"
        ));
        return None;
    }
    Some(crate::driver::esc::EscCfg {
        fis: std::sync::Arc::new(fis),
        fis_name: name,
    })
}
