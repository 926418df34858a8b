//! The output channels: one table of name, unit, label, the models that have it, when a run
//! records it, and how its value is computed from one output sample. The CSV header, the rows,
//! the summary's end values, `handsim channels`, the wasm binding and the page's plot pickers
//! all come from this table.

use crate::driver::targets::PilotInputs;
use crate::driver::Controls;
use crate::math as m;
use crate::models::{
    Aux, Capabilities, Inputs, State, FL, IOMEGA, IP, IPHI, IPSI, IQ, IR, ITHETA, IU, IV, IX, IY,
    IZ, MODELS, RL, RR,
};
use crate::tyre::Axle;
use crate::vehicle::Vehicle;
use std::sync::OnceLock;

/// Everything a channel may read at one output sample.
pub struct Sample<'a> {
    pub t_s: f64,
    pub x: &'a State,
    pub dx: &'a State,
    pub aux: &'a Aux,
    /// the inputs the model sees at this sample
    pub inputs: &'a Inputs,
    pub controls: &'a Controls,
    pub vehicle: &'a Vehicle,
    /// the driver's geometry of its last sample (path runs; zeros before the first)
    pub geometry: &'a PilotInputs,
    /// index into the path of the current target
    pub target_index: usize,
    /// the yaw controller's reference car, if the driver has one
    pub x_ref: Option<&'a State>,
    /// body sideslip atan(V/U), rad (computed once: three channels and the limits read it)
    pub sideslip_rad: f64,
    /// the speed the driver holds (the speed plan's at the car, else speed_kmh), m/s
    pub target_speed_mps: f64,
    /// the length of the centre of gravity's track since the start, summed over output steps, m
    pub distance_m: f64,
}

impl Sample<'_> {
    /// `num` per radian of road-wheel steer (0 without steer)
    fn per_steer(&self, num: f64) -> f64 {
        let delta = self.inputs.steer_rad;
        if delta.abs() > 1e-9 {
            num / delta
        } else {
            0.0
        }
    }
    /// secant cornering stiffness Fy/α of wheel i (the tyre's own at zero slip)
    fn cornering_stiffness(&self, i: usize) -> f64 {
        let a = self.aux;
        if a.slip_rad[i].abs() > 1e-6 {
            a.fy_n[i] / a.slip_rad[i]
        } else {
            let axle = if i < 2 { Axle::Front } else { Axle::Rear };
            self.vehicle
                .tyre
                .wheel_cornering_stiffness_n_per_rad(axle, a.fz_n[i])
        }
    }
}

/// Which runs record a channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum When {
    Always,
    /// runs with a path driver
    Path,
    /// runs with the yaw-rate controller
    YawControl,
    /// path runs with a speed plan
    SpeedPlan,
}

/// What a model must do for a channel to exist.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Needs {
    Any,
    /// a rolling body
    Roll,
    /// the speed as a state
    Speed,
    /// per-wheel loads, forces, brakes and drive
    Wheels,
    /// one tyre value per axle (a model without wheels)
    Axles,
    /// a pitching body, with longitudinal tyre forces per wheel
    Pitch,
}

impl Needs {
    pub fn met_by(self, c: Capabilities) -> bool {
        match self {
            Needs::Any => true,
            Needs::Roll => c.roll,
            Needs::Speed => c.speed,
            Needs::Wheels => c.wheels,
            Needs::Axles => !c.wheels,
            Needs::Pitch => c.pitch,
        }
    }
}

/// One output channel.
pub struct Channel {
    /// the CSV header name (SI or the unit in the name)
    pub name: &'static str,
    pub unit: &'static str,
    pub label: &'static str,
    pub needs: Needs,
    pub when: When,
    /// the wheel (0 FL, 1 FR, 2 RL, 3 RR) of a per-wheel channel, else 0
    wheel: usize,
    value: fn(&Sample, usize) -> f64,
}

impl Channel {
    pub fn value(&self, s: &Sample) -> f64 {
        (self.value)(s, self.wheel)
    }
}

const ANY: Needs = Needs::Any;
const ROLL: Needs = Needs::Roll;
const WHEELS: Needs = Needs::Wheels;
const AXLES: Needs = Needs::Axles;

fn ch(
    name: &'static str,
    unit: &'static str,
    label: &'static str,
    needs: Needs,
    value: fn(&Sample, usize) -> f64,
) -> Channel {
    Channel {
        name,
        unit,
        label,
        needs,
        when: When::Always,
        wheel: 0,
        value,
    }
}

/// Four channels, one per wheel: `names` and `labels` in the order FL, FR, RL, RR.
fn per_wheel(
    names: [&'static str; 4],
    unit: &'static str,
    labels: [&'static str; 4],
    value: fn(&Sample, usize) -> f64,
) -> impl Iterator<Item = Channel> {
    per_wheel_of(WHEELS, names, unit, labels, value)
}

/// `per_wheel` for the models that meet `needs`.
fn per_wheel_of(
    needs: Needs,
    names: [&'static str; 4],
    unit: &'static str,
    labels: [&'static str; 4],
    value: fn(&Sample, usize) -> f64,
) -> impl Iterator<Item = Channel> {
    (0..4).map(move |i| Channel {
        wheel: i,
        ..ch(names[i], unit, labels[i], needs, value)
    })
}

macro_rules! wheels {
    ($pre:literal, $post:literal) => {
        [
            concat!($pre, "fl", $post),
            concat!($pre, "fr", $post),
            concat!($pre, "rl", $post),
            concat!($pre, "rr", $post),
        ]
    };
}
macro_rules! wheel_labels {
    ($pre:literal) => {
        [
            concat!($pre, " FL"),
            concat!($pre, " FR"),
            concat!($pre, " RL"),
            concat!($pre, " RR"),
        ]
    };
}

/// Every model's channels: time, the body's motion and the steer.
fn body_channels() -> Vec<Channel> {
    vec![
        ch("t_s", "s", "Time", ANY, |s, _| s.t_s),
        ch("x_m", "m", "X", ANY, |s, _| s.x[IX]),
        ch("y_m", "m", "Y", ANY, |s, _| s.x[IY]),
        ch("yaw_deg", "deg", "Yaw angle", ANY, |s, _| {
            s.x[IPSI].to_degrees()
        }),
        ch("yaw_rate_degps", "deg/s", "Yaw rate", ANY, |s, _| {
            s.x[IR].to_degrees()
        }),
        ch(
            "yaw_acc_degps2",
            "deg/s²",
            "Yaw acceleration",
            ANY,
            |s, _| s.dx[IR].to_degrees(),
        ),
        ch("lat_vel_mps", "m/s", "Lateral velocity", ANY, |s, _| {
            s.x[IV]
        }),
        ch(
            "lat_acc_mps2",
            "m/s²",
            "Lateral acceleration",
            ANY,
            |s, _| s.aux.lat_acc_mps2,
        ),
        ch("speed_kmh", "km/h", "Speed", ANY, |s, _| s.x[IU] * 3.6),
        ch("steer_deg", "deg", "Road-wheel steer", ANY, |s, _| {
            s.inputs.steer_rad.to_degrees()
        }),
        ch("swa_deg", "deg", "Steering-wheel angle", ANY, |s, _| {
            s.inputs.steer_rad.to_degrees() * s.vehicle.steering_ratio
        }),
        ch("sideslip_deg", "deg", "Sideslip", ANY, |s, _| {
            s.sideslip_rad.to_degrees()
        }),
        ch("yaw_gain_per_s", "1/s", "Yaw gain r/δ", ANY, |s, _| {
            s.per_steer(s.x[IR])
        }),
        ch("sideslip_gain", "-", "Sideslip gain β/δ", ANY, |s, _| {
            s.per_steer(s.sideslip_rad)
        }),
        ch(
            "curvature_gain_per_m",
            "1/m per rad",
            "Curvature gain",
            ANY,
            |s, _| {
                let speed = m::hypot(s.x[IU], s.x[IV]);
                s.per_steer(if speed > 0.0 { s.x[IR] / speed } else { 0.0 })
            },
        ),
        ch(
            "aligning_moment_nm",
            "N m",
            "Aligning moment, all tyres",
            ANY,
            |s, _| s.aux.aligning_moment_nm,
        ),
        ch(
            "distance_travelled_m",
            "m",
            "Distance travelled",
            ANY,
            |s, _| s.distance_m,
        ),
    ]
}

/// A rolling body's channels, and the longitudinal acceleration of a model with speed.
fn roll_channels() -> Vec<Channel> {
    vec![
        ch("roll_deg", "deg", "Roll angle", ROLL, |s, _| {
            s.x[IPHI].to_degrees()
        }),
        ch("roll_rate_degps", "deg/s", "Roll rate", ROLL, |s, _| {
            s.x[IP].to_degrees()
        }),
        ch(
            "roll_acc_degps2",
            "deg/s²",
            "Roll acceleration",
            ROLL,
            |s, _| s.dx[IP].to_degrees(),
        ),
        ch(
            "roll_gain_deg_per_mps2",
            "deg per m/s²",
            "Roll gain",
            ROLL,
            |s, _| {
                let ay = s.aux.lat_acc_mps2;
                if ay.abs() > 1e-6 {
                    s.x[IPHI].to_degrees() / ay
                } else {
                    0.0
                }
            },
        ),
        ch(
            "long_acc_mps2",
            "m/s²",
            "Longitudinal acceleration",
            Needs::Speed,
            |s, _| s.dx[IU] - s.x[IR] * s.x[IV],
        ),
    ]
}

/// Per-wheel channels: loads, slips, forces, stiffnesses, brakes and drive.
fn wheel_channels() -> Vec<Channel> {
    let mut t = Vec::new();
    t.extend(per_wheel(
        wheels!("fz_", "_n"),
        "N",
        wheel_labels!("Vertical load"),
        |s, i| s.aux.fz_n[i],
    ));
    t.extend(per_wheel(
        wheels!("slip_", "_deg"),
        "deg",
        wheel_labels!("Slip angle"),
        |s, i| s.aux.slip_rad[i].to_degrees(),
    ));
    t.extend(per_wheel(
        wheels!("fy_", "_n"),
        "N",
        wheel_labels!("Lateral force"),
        |s, i| s.aux.fy_n[i],
    ));
    t.extend(per_wheel(
        wheels!("cs_", "_n_per_rad"),
        "N/rad",
        wheel_labels!("Cornering stiffness"),
        |s, i| s.cornering_stiffness(i),
    ));
    t.extend(per_wheel(
        wheels!("brake_", "_mpa"),
        "MPa",
        wheel_labels!("Brake pressure"),
        |s, i| s.controls.brake_mpa[i].clamp(0.0, s.vehicle.max_brake_pressure_pa / 1e6),
    ));
    t.extend(per_wheel(
        wheels!("brake_force_", "_n"),
        "N",
        wheel_labels!("Brake force"),
        |s, i| s.inputs.brake_n[i],
    ));
    t.extend([
        ch("throttle", "0-1", "Throttle", WHEELS, |s, _| {
            s.controls.throttle
        }),
        ch("drive_force_n", "N", "Drive force", WHEELS, |s, _| {
            s.inputs.drive_n[RL] + s.inputs.drive_n[RR]
        }),
    ]);
    t
}

/// A pitching body's channels: pitch, heave, and each wheel's longitudinal force, slip ratio
/// and spin.
fn pitch_channels() -> Vec<Channel> {
    const PITCH: Needs = Needs::Pitch;
    let mut t = vec![
        ch(
            "pitch_deg",
            "deg",
            "Pitch angle (nose down +)",
            PITCH,
            |s, _| s.x[ITHETA].to_degrees(),
        ),
        ch("pitch_rate_degps", "deg/s", "Pitch rate", PITCH, |s, _| {
            s.x[IQ].to_degrees()
        }),
        ch("heave_m", "m", "Heave (up +)", PITCH, |s, _| s.x[IZ]),
    ];
    t.extend(per_wheel_of(
        PITCH,
        wheels!("fx_", "_n"),
        "N",
        wheel_labels!("Longitudinal force"),
        |s, i| s.aux.fx_n[i],
    ));
    t.extend(per_wheel_of(
        PITCH,
        wheels!("slip_ratio_", ""),
        "-",
        wheel_labels!("Slip ratio"),
        |s, i| s.aux.slip_ratio[i],
    ));
    t.extend(per_wheel_of(
        PITCH,
        wheels!("wheel_speed_", "_radps"),
        "rad/s",
        wheel_labels!("Wheel spin"),
        // without wheel spin the wheels roll: U / R
        |s, i| match s.vehicle.wheel_spin {
            Some(_) => s.x[IOMEGA + i],
            None => s.x[IU] / s.vehicle.wheel_radius_m,
        },
    ));
    t
}

/// A model without wheels: one value per axle (both tyres).
fn axle_channels() -> Vec<Channel> {
    vec![
        ch(
            "slip_front_deg",
            "deg",
            "Slip angle front",
            AXLES,
            |s, _| s.aux.slip_rad[FL].to_degrees(),
        ),
        ch("slip_rear_deg", "deg", "Slip angle rear", AXLES, |s, _| {
            s.aux.slip_rad[RL].to_degrees()
        }),
        ch(
            "fy_front_n",
            "N",
            "Lateral force front axle",
            AXLES,
            |s, _| 2.0 * s.aux.fy_n[FL],
        ),
        ch(
            "fy_rear_n",
            "N",
            "Lateral force rear axle",
            AXLES,
            |s, _| 2.0 * s.aux.fy_n[RL],
        ),
        ch(
            "cs_front_n_per_rad",
            "N/rad",
            "Cornering stiffness front axle",
            AXLES,
            |s, _| 2.0 * s.cornering_stiffness(FL),
        ),
        ch(
            "cs_rear_n_per_rad",
            "N/rad",
            "Cornering stiffness rear axle",
            AXLES,
            |s, _| 2.0 * s.cornering_stiffness(RL),
        ),
    ]
}

/// The driver's channels on a path, and the yaw controller's reference.
fn driver_channels() -> Vec<Channel> {
    let mut t = Vec::new();
    let path = [
        ch("error1_deg", "deg", "Error1", ANY, |s, _| {
            s.geometry.error1_deg
        }),
        ch("error2_deg", "deg", "Error2", ANY, |s, _| {
            s.geometry.error2_deg
        }),
        ch(
            "distance_to_target_m",
            "m",
            "Distance to target",
            ANY,
            |s, _| s.geometry.distance_m,
        ),
        ch("target_index", "-", "Current target", ANY, |s, _| {
            s.target_index as f64
        }),
        ch("no_rule_fired", "0/1", "No rule fired", ANY, |s, _| {
            if s.controls.no_rule_fired {
                1.0
            } else {
                0.0
            }
        }),
    ];
    t.extend(path.into_iter().map(|c| Channel {
        when: When::Path,
        ..c
    }));
    t.push(Channel {
        when: When::YawControl,
        ..ch(
            "yaw_rate_ref_degps",
            "deg/s",
            "Reference yaw rate",
            ANY,
            |s, _| s.x_ref.map_or(0.0, |r| r[IR].to_degrees()),
        )
    });
    t.push(Channel {
        when: When::SpeedPlan,
        ..ch("speed_plan_kmh", "km/h", "Planned speed", ANY, |s, _| {
            s.target_speed_mps * 3.6
        })
    });
    t
}

fn table() -> Vec<Channel> {
    [
        body_channels(),
        roll_channels(),
        wheel_channels(),
        pitch_channels(),
        axle_channels(),
        driver_channels(),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// Every channel, in CSV order.
pub fn all() -> &'static [Channel] {
    static T: OnceLock<Vec<Channel>> = OnceLock::new();
    T.get_or_init(table)
}

/// The channel called `name`.
pub fn by_name(name: &str) -> Option<&'static Channel> {
    all().iter().find(|c| c.name == name)
}

/// The channels a run records, in CSV order: those its model can give, the driver's on a
/// path, the reference car's with yaw control.
pub fn for_run(caps: Capabilities, run: RunKind) -> Vec<&'static Channel> {
    all()
        .iter()
        .filter(|c| c.needs.met_by(caps))
        .filter(|c| match c.when {
            When::Always => true,
            When::Path => run.path,
            When::YawControl => run.yaw_control,
            When::SpeedPlan => run.speed_plan,
        })
        .collect()
}

/// What a run has that decides which channels it records.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RunKind {
    /// a path driver
    pub path: bool,
    /// a yaw-rate controller with its reference car
    pub yaw_control: bool,
    pub speed_plan: bool,
}

/// The names of the models that have channel `c`.
pub fn models_of(c: &Channel) -> Vec<&'static str> {
    MODELS
        .iter()
        .filter(|m| c.needs.met_by(m.caps))
        .map(|m| m.name)
        .collect()
}

/// The table as JSON (`handsim channels`): a list of `{name, unit, label, models, when}`.
pub fn to_json() -> String {
    let list: Vec<serde_json::Value> = all()
        .iter()
        .map(|c| {
            serde_json::json!({
                "name": c.name,
                "unit": c.unit,
                "label": c.label,
                "models": models_of(c),
                "when": match c.when {
                    When::Always => "always",
                    When::Path => "path",
                    When::YawControl => "yaw_control",
                    When::SpeedPlan => "speed_plan",
                },
            })
        })
        .collect();
    serde_json::Value::Array(list).to_string()
}
