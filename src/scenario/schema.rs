//! The scenario schema: every key of the scenario file with its type, unit, default, range or
//! options, label and one-line description. The parser takes its defaults and bounds from this
//! table, and `handsim schema`, the wasm binding, the page's forms and docs/scenario.md are made
//! from it, so none of them repeats a range, a default or an option list.

use std::collections::HashMap;
use std::sync::OnceLock;

/// What a key holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    Number,
    Integer,
    Boolean,
    Text,
    /// one of `options` (strings)
    Choice,
    /// one of `options` (numbers)
    NumberChoice,
    /// a preset name of this kind under presets/, or the thing itself inline
    Preset(&'static str),
    Object,
    List,
    /// free text for people: any JSON value, not used by the run
    Notes,
}

impl Ty {
    pub fn name(self) -> &'static str {
        match self {
            Ty::Number => "number",
            Ty::Integer => "integer",
            Ty::Boolean => "boolean",
            Ty::Text => "string",
            Ty::Choice | Ty::NumberChoice => "choice",
            Ty::Preset(_) => "preset",
            Ty::Object => "object",
            Ty::List => "list",
            Ty::Notes => "any",
        }
    }
}

/// The value a key takes when the file leaves it out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IfAbsent {
    Required,
    /// required by the 4dof model; the 2dof model, which does not read it, takes this value
    RequiredFor4dof(f64),
    Number(f64),
    Boolean(bool),
    Text(&'static str),
    /// derived from other keys, as the text says
    Derived(&'static str),
    /// absent means "not used" (or "required when", as the description says)
    Unset,
}

/// One key of the scenario file.
#[derive(Clone, Debug)]
pub struct Key {
    /// dotted path; `[]` stands for any index of a list
    pub path: &'static str,
    pub ty: Ty,
    /// unit of a number ("" for none)
    pub unit: &'static str,
    /// what the page's form calls it
    pub label: &'static str,
    /// the form group (a vehicle engineer's heading)
    pub group: &'static str,
    pub default: IfAbsent,
    pub min: Option<f64>,
    /// `min` itself is outside the range
    pub min_exclusive: bool,
    pub max: Option<f64>,
    /// (value, label) for choices; preset choices are listed by `Schema::options`
    pub options: &'static [(&'static str, &'static str)],
    /// the key is read only when every one of these keys has one of the values
    pub when: &'static [(&'static str, &'static [&'static str])],
    /// a starting value for a required key (what the page fills in), if it has one
    pub suggested: Option<f64>,
    /// a default that depends on the model: (model name, value)
    pub default_by_model: &'static [(&'static str, &'static str)],
    /// an object whose presence switches a feature on (the page shows it as a checkbox)
    pub switch: bool,
    pub description: &'static str,
}

impl Key {
    fn new(path: &'static str, ty: Ty, label: &'static str, description: &'static str) -> Key {
        Key {
            path,
            ty,
            unit: "",
            label,
            group: "",
            default: IfAbsent::Unset,
            min: None,
            min_exclusive: false,
            max: None,
            options: &[],
            when: &[],
            suggested: None,
            default_by_model: &[],
            switch: false,
            description,
        }
    }
    fn unit(mut self, u: &'static str) -> Key {
        self.unit = u;
        self
    }
    fn default(mut self, d: IfAbsent) -> Key {
        self.default = d;
        self
    }
    fn def(self, v: f64) -> Key {
        self.default(IfAbsent::Number(v))
    }
    fn required(self) -> Key {
        self.default(IfAbsent::Required)
    }
    /// >= lo
    fn at_least(mut self, lo: f64) -> Key {
        self.min = Some(lo);
        self
    }
    /// > lo
    fn above(mut self, lo: f64) -> Key {
        self.min = Some(lo);
        self.min_exclusive = true;
        self
    }
    fn at_most(mut self, hi: f64) -> Key {
        self.max = Some(hi);
        self
    }
    /// in [lo, hi]
    fn within(self, lo: f64, hi: f64) -> Key {
        self.at_least(lo).at_most(hi)
    }
    fn options(mut self, o: &'static [(&'static str, &'static str)]) -> Key {
        self.options = o;
        self
    }
    fn when(mut self, w: &'static [(&'static str, &'static [&'static str])]) -> Key {
        self.when = w;
        self
    }
    fn by_model(mut self, d: &'static [(&'static str, &'static str)]) -> Key {
        self.default_by_model = d;
        self
    }
    fn switch(mut self) -> Key {
        self.switch = true;
        self
    }
    fn suggest(mut self, v: f64) -> Key {
        self.suggested = Some(v);
        self
    }

    /// The allowed range in words ("> 0", "in [1, 400]", "> 0 and <= 3600"), or "" if none.
    pub fn range_text(&self) -> String {
        let lo = |v: f64| {
            if self.min_exclusive {
                format!("> {v}")
            } else {
                format!(">= {v}")
            }
        };
        match (self.min, self.max) {
            (Some(a), Some(b)) if !self.min_exclusive => format!("in [{a}, {b}]"),
            (Some(a), Some(b)) => format!("{} and <= {b}", lo(a)),
            (Some(a), None) => lo(a),
            (None, Some(b)) => format!("<= {b}"),
            (None, None) => String::new(),
        }
    }

    /// Whether `v` lies in the key's range (NaN never does).
    pub fn in_range(&self, v: f64) -> bool {
        let lo_ok = match self.min {
            None => true,
            Some(a) if self.min_exclusive => v > a,
            Some(a) => v >= a,
        };
        v.is_finite() && lo_ok && self.max.is_none_or(|b| v <= b)
    }
}

/// The Fuzzy Pilot's system when the scenario names none: D1 for the 2DOF car, D2 (with speed
/// and yaw control) for the 4DOF car, as in the thesis.
pub const DEFAULT_FIS: &[(&str, &str)] = &[
    ("2dof", "path-2dof"),
    ("4dof", "yaw-control"),
    ("6dof", "yaw-control"),
];

const FOUR: &[(&str, &[&str])] = &[("model", &["4dof", "6dof"])];
const SIX: &[(&str, &[&str])] = &[("model", &["6dof"])];
const PATH: &[(&str, &[&str])] = &[("manoeuvre.kind", &["path"])];
const FUZZY: &[(&str, &[&str])] = &[
    ("manoeuvre.kind", &["path"]),
    ("driver.kind", &["fuzzy_pilot"]),
];
const FUZZY_4: &[(&str, &[&str])] = &[
    ("manoeuvre.kind", &["path"]),
    ("driver.kind", &["fuzzy_pilot"]),
    ("model", &["4dof", "6dof"]),
];
const LINEAR: &[(&str, &[&str])] = &[("vehicle.tyre.kind", &["linear"])];
const TABLE: &[(&str, &[&str])] = &[("vehicle.tyre.kind", &["table"])];
const MAGIC: &[(&str, &[&str])] = &[("vehicle.tyre.kind", &["magic_formula"])];
const GEOMETRIC: &[(&str, &[&str])] = &[
    ("manoeuvre.kind", &["path"]),
    ("driver.kind", &["pure_pursuit", "stanley", "preview"]),
];
const GEOMETRIC_4: &[(&str, &[&str])] = &[
    ("manoeuvre.kind", &["path"]),
    ("driver.kind", &["pure_pursuit", "stanley", "preview"]),
    ("model", &["4dof", "6dof"]),
];
const DOPRI: &[(&str, &[&str])] = &[("solver.method", &["dopri5", "ode45"])];

/// A form group's name and the function that lists its keys.
type Group = (&'static str, fn() -> Vec<Key>);

fn keys() -> Vec<Key> {
    let groups: [Group; 10] = [
        ("Run", run_keys),
        ("Wheel pulses", wheel_pulses_keys),
        ("Manoeuvre", manoeuvre_keys),
        ("Vehicle", vehicle_keys),
        ("Vehicle", vehicle_drive_keys),
        ("Tyre", tyre_keys),
        ("Suspension", suspension_keys),
        ("Driver", driver_keys),
        ("Solver", solver_keys),
        ("Limits", limits_keys),
    ];
    groups
        .into_iter()
        .flat_map(|(group, keys)| keys().into_iter().map(move |k| Key { group, ..k }))
        .collect()
}

/// The keys of the form group "Run".
fn run_keys() -> Vec<Key> {
    use Ty::*;
    vec![
        Key::new("name", Text, "Name", "shown in the page and the summary").default(IfAbsent::Text("")),
        Key::new("notes", Notes, "Notes", "free text for people (any JSON); not used by the run"),
        Key::new("model", Choice, "Model", "the vehicle model: 2DOF bicycle (lateral velocity and yaw rate at constant speed), 4DOF (speed, lateral velocity, yaw rate and roll) or 6DOF (the 4DOF with pitch and heave, longitudinal load transfer, and wheel spin as an option)")
            .required().options(crate::models::options()),
        Key::new("speed_kmh", Number, "Speed", "initial speed; constant in the 2DOF model and without speed control")
            .unit("km/h").required().within(1.0, 400.0).suggest(45.0),
        Key::new("duration_s", Number, "Time limit", "the run ends here at the latest")
            .unit("s").required().above(0.0).at_most(3600.0).suggest(30.0),
        Key::new("output_dt_s", Number, "Output step", "the step between output rows (the solver also stops there)")
            .unit("s").def(0.01).within(1e-4, 1.0),
        Key::new("vehicle", Preset("vehicles"), "Vehicle", "a preset under presets/vehicles/, or the vehicle's keys inline").required(),
        Key::new("manoeuvre", Object, "Manoeuvre", "what the car is asked to do").required(),
        Key::new("driver", Object, "Driver", "the path driver; only with manoeuvre.kind \"path\""),
        Key::new("solver", Object, "Solver", "the integrator"),
        Key::new("limits", Object, "Limits", "loss-of-control limits: a run that crosses one ends"),
        Key::new("wheel_pulses", List, "Wheel pulses", "4dof, open loop: brake or drive pulses on single wheels (HANDSIM ch. 4.4), each an object of the wheel_pulses[] keys"),
        Key::new("speed_schedule", List, "Speed schedule", "4dof and 6dof, open-loop manoeuvres: throttle and brake as points [t_s, throttle, brake_mpa] with increasing t, interpolated linearly and held beyond the ends; the throttle goes through the drive model, the pressure to all four wheels through the brake model"),
        Key::new("speed_schedule[].t_s", Number, "Time", "time of the point; increasing from point to point").unit("s").at_least(0.0),
        Key::new("speed_schedule[].throttle", Number, "Throttle", "throttle position").within(0.0, 1.0),
        Key::new("speed_schedule[].brake_mpa", Number, "Brake pressure", "brake line pressure, at most vehicle.max_brake_pressure_mpa").unit("MPa").at_least(0.0),
    ]
}

/// The keys of the form group "Wheel pulses".
fn wheel_pulses_keys() -> Vec<Key> {
    use Ty::*;
    vec![
        Key::new("wheel_pulses[].wheel", Choice, "Wheel", "the wheel")
            .required()
            .options(&[
                ("fl", "front left"),
                ("fr", "front right"),
                ("rl", "rear left"),
                ("rr", "rear right"),
            ]),
        Key::new(
            "wheel_pulses[].kind",
            Choice,
            "Kind",
            "a brake pulse (pressure through the brake model) or a drive pulse (a force)",
        )
        .required()
        .options(&[("brake", "brake"), ("drive", "drive")]),
        Key::new(
            "wheel_pulses[].start_s",
            Number,
            "Start",
            "when the pulse starts",
        )
        .unit("s")
        .required()
        .at_least(0.0),
        Key::new(
            "wheel_pulses[].duration_s",
            Number,
            "Duration",
            "how long it lasts",
        )
        .unit("s")
        .required()
        .above(0.0),
        Key::new(
            "wheel_pulses[].pressure_mpa",
            Number,
            "Pressure",
            "brake line pressure; required for a brake pulse",
        )
        .unit("MPa")
        .within(0.0, 100.0),
        Key::new(
            "wheel_pulses[].force_n",
            Number,
            "Force",
            "drive force at the wheel; required for a drive pulse",
        )
        .unit("N")
        .within(0.0, 1e5),
    ]
}

/// The keys of the form group "Manoeuvre".
fn manoeuvre_keys() -> Vec<Key> {
    use Ty::*;
    vec![
        Key::new("manoeuvre.kind", Choice, "Kind", "the open-loop steer input, or a path of target points driven by the driver").required()
            .options(&[("path", "Drive through targets"), ("constant_steer", "Constant steer"), ("step_steer", "Step steer"), ("sine_steer", "Sine steer"), ("ramp_steer", "Ramp steer"), ("steer_table", "Steer table")]),
        Key::new("manoeuvre.steer_deg", Number, "Road-wheel steer", "road-wheel steer angle").unit("deg").required().within(-45.0, 45.0).suggest(2.0)
            .when(&[("manoeuvre.kind", &["constant_steer", "step_steer"])]),
        Key::new("manoeuvre.step_time_s", Number, "Step at", "time of the step").unit("s").def(0.0).at_least(0.0)
            .when(&[("manoeuvre.kind", &["step_steer"])]),
        Key::new("manoeuvre.amplitude_deg", Number, "Amplitude", "road-wheel steer amplitude").unit("deg").required().within(-45.0, 45.0).suggest(3.0)
            .when(&[("manoeuvre.kind", &["sine_steer"])]),
        Key::new("manoeuvre.period_s", Number, "Period", "period of the sine").unit("s").required().above(0.0).suggest(3.0)
            .when(&[("manoeuvre.kind", &["sine_steer"])]),
        Key::new("manoeuvre.cycles", Number, "Cycles", "zero steer after this many periods (absent: the sine goes on)").above(0.0)
            .when(&[("manoeuvre.kind", &["sine_steer"])]),
        Key::new("manoeuvre.rate_deg_per_s", Number, "Steer rate", "road-wheel steer rate of the ramp").unit("deg/s").required().within(-100.0, 100.0).suggest(0.5)
            .when(&[("manoeuvre.kind", &["ramp_steer"])]),
        Key::new("manoeuvre.max_deg", Number, "Max steer", "the ramp stops at this road-wheel angle").unit("deg").def(45.0).within(0.0, 45.0)
            .when(&[("manoeuvre.kind", &["ramp_steer"])]),
        Key::new("manoeuvre.points", List, "Steer points", "[[t_s, steer_deg], ...] with increasing t: road-wheel steer interpolated linearly, held after the last point").required()
            .when(&[("manoeuvre.kind", &["steer_table"])]),
        Key::new("manoeuvre.points[].t_s", Number, "Time", "time of the point; increasing").unit("s").at_least(0.0),
        Key::new("manoeuvre.points[].steer_deg", Number, "Steer", "road-wheel steer at that time").unit("deg").within(-45.0, 45.0),
        Key::new("manoeuvre.points_m", List, "Path points", "[[x, y], ...]: the first is the start (heading +x), the rest are the targets").required().when(PATH),
        Key::new("manoeuvre.points_m[]", Number, "Coordinate", "x or y of a path point; no point repeats the one before it").unit("m").within(-1e5, 1e5),
    ]
}

/// The keys of the form group "Vehicle".
fn vehicle_keys() -> Vec<Key> {
    use Ty::*;
    vec![
        Key::new("vehicle.name", Text, "Name", "shown in the page").default(IfAbsent::Text("")),
        Key::new(
            "vehicle.notes",
            Notes,
            "Notes",
            "free text for people (any JSON); not used by the run",
        ),
        Key::new("vehicle.mass_kg", Number, "Mass", "total mass")
            .unit("kg")
            .required()
            .above(0.0)
            .suggest(1200.0),
        Key::new(
            "vehicle.izz_kgm2",
            Number,
            "Yaw inertia Izz",
            "yaw moment of inertia",
        )
        .unit("kg m²")
        .required()
        .above(0.0)
        .suggest(1500.0),
        Key::new(
            "vehicle.ixx_kgm2",
            Number,
            "Roll inertia Ixx",
            "roll moment of inertia of the sprung mass",
        )
        .unit("kg m²")
        .default(IfAbsent::RequiredFor4dof(1.0))
        .above(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.iyy_kgm2",
            Number,
            "Pitch inertia Iyy",
            "pitch moment of inertia of the sprung mass",
        )
        .unit("kg m²")
        .default(IfAbsent::Derived("izz_kgm2 − ixx_kgm2 (a flat body), at least izz_kgm2 / 2"))
        .above(0.0)
        .when(SIX),
        Key::new(
            "vehicle.wheel_spin",
            Boolean,
            "Wheel spin",
            "the wheels' spin as states: brake and drive torques act on the wheels, and each tyre's longitudinal force follows its slip ratio (combined with the lateral force by the friction ellipse if that is on); off: brake and drive forces act on the tyres directly",
        )
        .default(IfAbsent::Boolean(false))
        .when(SIX),
        Key::new(
            "vehicle.wheel_inertia_kgm2",
            Number,
            "Wheel inertia",
            "rotational inertia of one wheel (with wheel spin)",
        )
        .unit("kg m²")
        .default(IfAbsent::Derived("a disc of a corner's unsprung mass (mass_kg / 40 without unsprung masses) and wheel_radius_m"))
        .above(0.0)
        .when(SIX),
        Key::new(
            "vehicle.a_m",
            Number,
            "CG to front axle a",
            "distance from the centre of gravity to the front axle; a + b > 0",
        )
        .unit("m")
        .required()
        .at_least(0.0)
        .suggest(1.2),
        Key::new(
            "vehicle.b_m",
            Number,
            "CG to rear axle b",
            "distance from the centre of gravity to the rear axle; a + b > 0",
        )
        .unit("m")
        .required()
        .at_least(0.0)
        .suggest(1.4),
        Key::new(
            "vehicle.track_front_m",
            Number,
            "Track front",
            "front track width",
        )
        .unit("m")
        .default(IfAbsent::RequiredFor4dof(1.0))
        .above(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.track_rear_m",
            Number,
            "Track rear",
            "rear track width",
        )
        .unit("m")
        .default(IfAbsent::RequiredFor4dof(1.0))
        .above(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.cg_height_m",
            Number,
            "CG height",
            "height of the centre of gravity; > 0 for the 4dof model",
        )
        .unit("m")
        .default(IfAbsent::RequiredFor4dof(0.0))
        .at_least(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.roll_centre_front_m",
            Number,
            "Roll centre front",
            "front roll-centre height (ch. 4.3 code)",
        )
        .unit("m")
        .def(0.0)
        .at_least(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.roll_centre_rear_m",
            Number,
            "Roll centre rear",
            "rear roll-centre height",
        )
        .unit("m")
        .def(0.0)
        .at_least(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.unsprung_mass_front_kg",
            Number,
            "Unsprung mass front",
            "front unsprung mass; front + rear < mass",
        )
        .unit("kg")
        .def(0.0)
        .at_least(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.unsprung_mass_rear_kg",
            Number,
            "Unsprung mass rear",
            "rear unsprung mass",
        )
        .unit("kg")
        .def(0.0)
        .at_least(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.unsprung_cg_height_m",
            Number,
            "Unsprung CG height",
            "h_u of eqs 6.1-6.4",
        )
        .unit("m")
        .def(0.0)
        .at_least(0.0)
        .when(FOUR),
    ]
}

/// The keys of the form group "Vehicle": steering, the tyre and suspension objects, brakes,
/// drive and resistance.
fn vehicle_drive_keys() -> Vec<Key> {
    use Ty::*;
    vec![
        Key::new(
            "vehicle.steering_ratio",
            Number,
            "Steering ratio",
            "road-wheel angle = steering-wheel angle / ratio",
        )
        .def(16.0)
        .above(0.0),
        Key::new("vehicle.tyre", Object, "Tyre", "the tyre model, per axle").required(),
        Key::new(
            "vehicle.suspension",
            Object,
            "Suspension",
            "roll stiffness and damping per axle (needed by the 4dof model)",
        ),
        Key::new(
            "vehicle.wheel_radius_m",
            Number,
            "Wheel radius",
            "rolling radius (thesis 1060)",
        )
        .unit("m")
        .def(0.29)
        .above(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.brake_gain_nm_per_mpa",
            Number,
            "Brake gain",
            "brake torque per line pressure, each wheel (eq. 3.4)",
        )
        .unit("N m/MPa")
        .def(20.0)
        .at_least(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.brake_balance_front",
            Number,
            "Brake balance front",
            "share of a common pressure's torque on the front axle",
        )
        .def(0.5)
        .within(0.0, 1.0)
        .when(FOUR),
        Key::new(
            "vehicle.max_brake_pressure_mpa",
            Number,
            "Max brake pressure",
            "brake pressure limit (ch. 7)",
        )
        .unit("MPa")
        .def(13.0)
        .above(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.drive",
            Choice,
            "Drive model",
            "how the rear-wheel drive force is made",
        )
        .default(IfAbsent::Text("traction_limit"))
        .when(FOUR)
        .options(&[
            ("traction_limit", "throttle × traction limit (7.1, 7.2)"),
            ("gain", "drive_gain × throttle / r (3.6, 3.7)"),
        ]),
        Key::new(
            "vehicle.drive_gain_nm",
            Number,
            "Drive gain",
            "drive torque at full throttle; required when vehicle.drive is \"gain\"",
        )
        .unit("N m")
        .above(0.0)
        .suggest(300.0)
        .when(&[("model", &["4dof", "6dof"]), ("vehicle.drive", &["gain"])]),
        Key::new(
            "vehicle.road_friction",
            Number,
            "Road friction μ",
            "μ in eq. 7.1 and the friction ellipse",
        )
        .def(1.0)
        .above(0.0),
        Key::new(
            "vehicle.rolling_resistance_coeff",
            Number,
            "Rolling resistance",
            "f_r (eq. 7.1 and the 4DOF resistance)",
        )
        .def(0.0)
        .within(0.0, 0.5)
        .when(FOUR),
        Key::new(
            "vehicle.drag_area_m2",
            Number,
            "Drag area CdA",
            "aerodynamic drag 0.6 CdA U²",
        )
        .unit("m²")
        .def(0.0)
        .at_least(0.0)
        .when(FOUR),
        Key::new(
            "vehicle.friction_ellipse",
            Boolean,
            "Friction ellipse",
            "limit |Fy| by √((μ Fz)² − Fx²)",
        )
        .default(IfAbsent::Boolean(false))
        .when(FOUR),
    ]
}

/// The keys of the form group "Tyre".
fn tyre_keys() -> Vec<Key> {
    use Ty::*;
    vec![
        Key::new("vehicle.tyre.kind", Choice, "Tyre model", "linear cornering stiffness, an interpolated table (interp2, appendix A) or the Magic Formula").required()
            .options(&[("linear", "Linear (cornering stiffness)"), ("table", "Table (interp2)"), ("magic_formula", "Magic Formula")]),
        Key::new("vehicle.tyre.cornering_stiffness_front_n_per_rad", Number, "Cornering stiffness front axle", "per axle (both tyres together)").unit("N/rad").required().above(0.0).suggest(60000.0).when(LINEAR),
        Key::new("vehicle.tyre.cornering_stiffness_rear_n_per_rad", Number, "Cornering stiffness rear axle", "per axle (both tyres together)").unit("N/rad").required().above(0.0).suggest(60000.0).when(LINEAR),
        Key::new("vehicle.tyre.table", Preset("tyres"), "Tyre table", "a preset under presets/tyres/ or a table object (docs/scenario.md, Tyre tables)").required().when(TABLE),
        Key::new("vehicle.tyre.table_rear", Preset("tyres"), "Rear tyre table", "a different table for the rear axle (absent: the same as the front)").when(TABLE),
        Key::new("vehicle.tyre.scale_front", Number, "Front tyre scale", "multiplies the front table's forces and moments: a tyre as much stiffer and grippier (tolerances, wear, another compound)").def(1.0).above(0.0).at_most(5.0).when(TABLE),
        Key::new("vehicle.tyre.scale_rear", Number, "Rear tyre scale", "multiplies the rear table's forces and moments").def(1.0).above(0.0).at_most(5.0).when(TABLE),
        Key::new("vehicle.tyre.symmetry", Choice, "Table symmetry", "\"odd\" uses (T(α) − T(−α))/2 so that Fy(0) = 0 and left and right mirror").default(IfAbsent::Text("odd")).when(TABLE)
            .options(&[("odd", "odd part"), ("as_printed", "as printed")]),
        Key::new("vehicle.tyre.aligning_moment", Boolean, "Aligning moments (yaw equation)", "add every tyre's table aligning moment to the yaw equation (C5's algnmof); needs a table with aligning_moment_nm").default(IfAbsent::Boolean(false)).when(TABLE),
        Key::new("vehicle.tyre.magic_formula", Object, "Magic Formula", "Fy = D sin(C atan(Bα − E(Bα − atan Bα))), D = μ Fz (1 + load_sensitivity (Fz − Fz0)/Fz0), α in rad").required().when(MAGIC),
        Key::new("vehicle.tyre.magic_formula.b", Number, "B", "stiffness factor").unit("1/rad").required().above(0.0).suggest(10.0).when(MAGIC),
        Key::new("vehicle.tyre.magic_formula.c", Number, "C", "shape factor").required().above(0.0).suggest(1.3).when(MAGIC),
        Key::new("vehicle.tyre.magic_formula.mu", Number, "μ", "peak friction coefficient").required().above(0.0).suggest(1.0).when(MAGIC),
        Key::new("vehicle.tyre.magic_formula.e", Number, "E", "curvature factor").required().at_most(1.0).suggest(0.0).when(MAGIC),
        Key::new("vehicle.tyre.magic_formula.load_sensitivity", Number, "Load sensitivity", "change of μ per unit relative load change").def(0.0).within(-1.0, 1.0).when(MAGIC),
        Key::new("vehicle.tyre.magic_formula.fz_nominal_n", Number, "Nominal load Fz0", "the load at which μ holds").unit("N").required().above(0.0).suggest(3000.0).when(MAGIC),
        Key::new("vehicle.tyre.longitudinal_slip_stiffness", Number, "Longitudinal slip stiffness", "with wheel spin, Fx = μ Fz tanh(this × κ / μ), μ the road friction: the slope at zero slip ratio κ per unit load (car tyres 15–30)").def(20.0).above(0.0).at_most(1000.0).when(SIX),
        Key::new("vehicle.tyre.camber_stiffness_front_n_per_rad", Number, "Camber force coef. front", "HANDSIM's Camber Force Coef., per axle: camber thrust = coefficient × camber").unit("N/rad").def(0.0).within(0.0, 1e7).when(FOUR),
        Key::new("vehicle.tyre.camber_stiffness_rear_n_per_rad", Number, "Camber force coef. rear", "the same for the rear axle").unit("N/rad").def(0.0).within(0.0, 1e7).when(FOUR),
    ]
}

/// The keys of the form group "Suspension".
fn suspension_keys() -> Vec<Key> {
    use Ty::*;
    let roll_steer = "HANDSIM's Roll Steer Coef.: road-wheel steer per radian of roll (positive = to the left; a left turn rolls the body positive), so a negative front or a positive rear value is roll understeer";
    let camber = "HANDSIM's Wheel Camber w/ roll: camber per radian of roll (positive = top of the wheel leaning left; a wheel leaning with the body has −1)";
    vec![
        Key::new("vehicle.suspension.spring_rate_front_n_per_m", Number, "Spring rate front", "roll stiffness = roll coefficient × spring rate + anti-roll bar").unit("N/m").def(0.0).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.spring_rate_rear_n_per_m", Number, "Spring rate rear", "the same for the rear axle").unit("N/m").def(0.0).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.damper_rate_front_ns_per_m", Number, "Damper rate front", "roll damping = roll coefficient × damper rate").unit("N s/m").def(0.0).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.damper_rate_rear_ns_per_m", Number, "Damper rate rear", "the same for the rear axle (plus the auxiliary damper)").unit("N s/m").def(0.0).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.anti_roll_bar_front_nm_per_rad", Number, "Anti-roll bar front", "the \"auxiliary stiffness\" of Tables 6.1 and 6.3").unit("N m/rad").def(0.0).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.anti_roll_bar_rear_nm_per_rad", Number, "Anti-roll bar rear", "the same for the rear axle").unit("N m/rad").def(0.0).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.roll_coefficient_front_m2", Number, "Roll coefficient front", "2 n_φ² of the velocity-diagram approach (Tables 6.1, 6.3)").unit("m²").default(IfAbsent::Derived("track_front_m² / 2 (eq. 6.5)")).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.roll_coefficient_rear_m2", Number, "Roll coefficient rear", "the same for the rear axle").unit("m²").default(IfAbsent::Derived("track_rear_m² / 2 (eq. 6.5)")).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.aux_damper_rate_ns_per_m", Number, "Auxiliary rear damper", "the auxiliary damper of the rear load-transfer mechanism (ch. 6.6); adds 2 n_φ² × rate to the rear roll damping").unit("N s/m").def(0.0).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.rocker", Choice, "Aux. damper rocker", "the rocker of the auxiliary damper, which sets n_φ; give this or aux_n_phi_m").default(IfAbsent::Text("original")).when(FOUR)
            .options(&[("original", "original (n_φ 0.3537 m)"), ("a", "rocker A (0.564 m)"), ("b", "rocker B (0.716 m)")]),
        Key::new("vehicle.suspension.aux_n_phi_m", Number, "Aux. damper n_φ", "n_φ of the auxiliary damper directly; give this or rocker").unit("m").default(IfAbsent::Derived("from rocker")).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.roll_stiffness_front_nm_per_rad", Number, "Roll stiffness front", "overrides the front roll stiffness derived from springs and bar").unit("N m/rad").default(IfAbsent::Derived("from the springs and the anti-roll bar")).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.roll_stiffness_rear_nm_per_rad", Number, "Roll stiffness rear", "overrides the derived rear roll stiffness").unit("N m/rad").default(IfAbsent::Derived("from the springs and the anti-roll bar")).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.roll_damping_front_nms_per_rad", Number, "Roll damping front", "overrides the derived front roll damping").unit("N m s/rad").default(IfAbsent::Derived("from the dampers")).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.roll_damping_rear_nms_per_rad", Number, "Roll damping rear", "overrides the derived rear roll damping").unit("N m s/rad").default(IfAbsent::Derived("from the dampers")).at_least(0.0).when(FOUR),
        Key::new("vehicle.suspension.roll_steer_front", Number, "Roll steer front", roll_steer).unit("rad/rad").def(0.0).within(-1.0, 1.0).when(FOUR),
        Key::new("vehicle.suspension.roll_steer_rear", Number, "Roll steer rear", roll_steer).unit("rad/rad").def(0.0).within(-1.0, 1.0).when(FOUR),
        Key::new("vehicle.suspension.camber_with_roll_front", Number, "Camber with roll front", camber).unit("rad/rad").def(0.0).within(-2.0, 2.0).when(FOUR),
        Key::new("vehicle.suspension.camber_with_roll_rear", Number, "Camber with roll rear", camber).unit("rad/rad").def(0.0).within(-2.0, 2.0).when(FOUR),
        Key::new("vehicle.suspension.ride_rate_front_n_per_m", Number, "Ride rate front", "vertical stiffness of the front axle at the wheels (both wheels): heave and pitch").unit("N/m").default(IfAbsent::Derived("4 × roll coefficient × spring rate / track² (the roll springs' vertical rate)")).above(0.0).when(SIX),
        Key::new("vehicle.suspension.ride_rate_rear_n_per_m", Number, "Ride rate rear", "the same for the rear axle").unit("N/m").default(IfAbsent::Derived("4 × roll coefficient × spring rate / track²")).above(0.0).when(SIX),
        Key::new("vehicle.suspension.ride_damping_front_ns_per_m", Number, "Ride damping front", "vertical damping of the front axle at the wheels (both wheels)").unit("N s/m").default(IfAbsent::Derived("4 × roll coefficient × damper rate / track²")).at_least(0.0).when(SIX),
        Key::new("vehicle.suspension.ride_damping_rear_ns_per_m", Number, "Ride damping rear", "the same for the rear axle").unit("N s/m").default(IfAbsent::Derived("4 × roll coefficient × damper rate / track²")).at_least(0.0).when(SIX),
        Key::new("vehicle.suspension.anti_dive", Number, "Anti-dive", "share of the sprung mass's load transfer under braking that the suspension links carry instead of the springs: 1 − anti_dive of the pitch remains").def(0.0).within(0.0, 1.0).when(SIX),
        Key::new("vehicle.suspension.anti_squat", Number, "Anti-squat", "the same under traction").def(0.0).within(0.0, 1.0).when(SIX),
        Key::new("vehicle.suspension.rigid_pitch", Boolean, "Rigid in pitch and heave", "the body neither pitches nor heaves: the longitudinal load transfer m a_x h / L is immediate").default(IfAbsent::Boolean(false)).when(SIX),
        Key::new("vehicle.suspension.rear_roll_law", Choice, "Rear roll law", "\"ch4.3\": the rear roll stiffness and damping follow the roll-angle-dependent motion ratios of the ch. 4.3 code (seed 927-931); both vanish at zero roll").default(IfAbsent::Text("constant")).when(FOUR)
            .options(&[("constant", "constant"), ("ch4.3", "ch. 4.3 code (roll-dependent ratios)")]),
    ]
}

/// The keys of the form group "Driver".
fn driver_keys() -> Vec<Key> {
    use Ty::*;
    vec![
        Key::new("driver.kind", Choice, "Driver", "the steering law that drives the path").default(IfAbsent::Text("fuzzy_pilot")).when(PATH)
            .options(crate::driver::KINDS),
        Key::new("driver.fis", Preset("fis"), "Fuzzy system", "a preset under presets/fis/ or the .fis text; needs inputs Error1, Error2, Distance and output SteerAngle").default(IfAbsent::Derived("path-2dof (D1) for 2dof, yaw-control (D2) for 4dof")).by_model(DEFAULT_FIS).when(FUZZY),
        Key::new("driver.error2_sign", NumberChoice, "Error2 sign", "−1: positive Error2 = the path turns left after the target (reproduces ch. 5); +1: eq. 5.7 as printed").def(-1.0).when(PATH)
            .options(&[("-1", "−1: positive = path turns left after target"), ("1", "+1: as eq. 5.7 printed")]),
        Key::new("driver.wrap_error2", Boolean, "Wrap Error2", "wrap Error2 to (−180, 180]").default(IfAbsent::Boolean(true)).when(PATH),
        Key::new("driver.output", Choice, "Fuzzy output", "the system's output is the steering-wheel angle, or its rate (deg/s × incremental_rate_per_s)").default(IfAbsent::Text("absolute")).when(FUZZY)
            .options(&[("absolute", "absolute steering-wheel angle"), ("incremental", "increment per second")]),
        Key::new("driver.incremental_rate_per_s", Number, "Incremental rate", "scale of the incremental output").unit("1/s").def(1.0).above(0.0).when(FUZZY),
        Key::new("driver.sample_time_s", Number, "Controller sample time", "the driver's sample (zero-order hold); a whole multiple of output_dt_s").unit("s").default(IfAbsent::Derived("output_dt_s")).within(1e-4, 1.0).when(PATH),
        Key::new("driver.target_advance", Choice, "Target advance", "when the driver moves on to the next target: once the current one is reached or behind the car, which can pass several at once (thesis 5.3.1), or once the car crosses the line through the current target square to the path's segment, one target at a time (the default: closer to the thesis's Table 5.2, docs/reproduction.md)").default(IfAbsent::Text("crossing")).when(PATH)
            .options(&[("behind", "reached or behind the car (thesis 5.3.1)"), ("crossing", "crossed the line through the target, one at a time")]),
        Key::new("driver.reach_radius_m", Number, "Reach radius", "a target is reached within this distance (it is also passed once it is behind the car)").unit("m").def(0.5).above(0.0).when(PATH),
        Key::new("driver.hit_radius_m", Number, "Hit radius", "a target counts as hit in the summary within this distance").unit("m").def(1.0).above(0.0).when(PATH),
        Key::new("driver.steering_wheel_limit_deg", Number, "Steering-wheel limit", "clamp of the steering-wheel angle").unit("deg").def(90.0).within(1.0, 1080.0).when(PATH),
        Key::new("driver.no_rule", Choice, "When no rule fires", "MATLAB's middle of the output range, or hold the last angle").default(IfAbsent::Text("mid_range")).when(FUZZY)
            .options(&[("mid_range", "middle of the output range"), ("hold", "hold the last angle")]),
        Key::new("driver.points", Integer, "Output samples", "samples of the fuzzy output sets (MATLAB's default 101)").def(101.0).within(2.0, 100000.0).when(FUZZY),
        Key::new("driver.speed_control", Boolean, "Speed control (4DOF)", "fuzzy throttle and brakes hold speed_kmh (ch. 7.3.1); needs a system with input SpeedError and output Throttle").default(IfAbsent::Derived("on for 4dof with a system that has SpeedError and Throttle")).when(FUZZY_4),
        Key::new("driver.yaw_control", Boolean, "Yaw-rate control by braking (4DOF)", "fuzzy single-wheel braking toward the yaw rate of a 2DOF neutral-steer reference car (ch. 7.3.2); needs a system with input YawError").default(IfAbsent::Boolean(false)).when(FUZZY_4),
        Key::new("driver.speed_controller", Choice, "Speed controller", "what holds the speed under speed control: the system's SpeedError and Throttle rules (ch. 7.3.1), or the geometric laws' PI speed controller at its default gains, for a system without speed rules such as D1").default(IfAbsent::Text("fuzzy")).when(FUZZY_4)
            .options(&[("fuzzy", "the system's speed rules"), ("pi", "PI (the geometric laws')")]),
        Key::new("driver.yaw_reference", Choice, "Yaw reference car", "the 2DOF car whose yaw rate the yaw controller asks for: the thesis's neutral-steer copy (centre of gravity at mid-wheelbase, ch. 7.2), or a copy of the car as it is").default(IfAbsent::Text("neutral")).when(FUZZY_4)
            .options(&[("neutral", "neutral steer (ch. 7.2)"), ("as_given", "the car's own 2DOF")]),
        Key::new("driver.yaw_error_input", Choice, "YawError input", "what the system's YawError input is fed: the yaw-rate error, or its change per second over the controller sample").default(IfAbsent::Text("error")).when(FUZZY_4)
            .options(&[("error", "the yaw-rate error"), ("rate", "the error's rate")]),
        Key::new("driver.yaw_brake_wheels", Choice, "Braked wheels", "the wheels the system's brake outputs act on: all four (Pbif, Pbir, Pbof, Pbor), or the front pair only").default(IfAbsent::Text("all")).when(FUZZY_4)
            .options(&[("all", "all four"), ("front", "front pair only")]),
        Key::new("driver.yaw_error_unit", Choice, "YawError unit", "the unit of the yaw-rate error fed to the system; D2's break points (±0.02-0.1) make sense in rad/s").default(IfAbsent::Text("rad_per_s")).when(FUZZY_4)
            .options(&[("rad_per_s", "rad/s"), ("deg_per_s", "deg/s")]),
        Key::new("driver.path_shape", Choice, "Reference path", "the path through the start and the targets that the geometric laws follow and the speed plan reads its curvature from: a cubic spline through every point (leaving the start along +x), or the straight segments").default(IfAbsent::Text("spline")).when(PATH)
            .options(&[("spline", "cubic spline through the points"), ("polyline", "straight segments")]),
        Key::new("driver.steering_rate_limit_degps", Number, "Steering-rate limit", "the fastest the law turns the steering wheel; the default is the top of ISO 7401's step-input rate range (200-500 deg/s), a rate a driver reaches").unit("deg/s").def(500.0).above(0.0).when(GEOMETRIC),
        Key::new("driver.lookahead_m", Number, "Look-ahead Ld0", "pure pursuit's look-ahead at standstill: Ld = Ld0 + k·U from the rear axle").unit("m").def(2.0).above(0.0).at_most(100.0).when(&[("manoeuvre.kind", &["path"]), ("driver.kind", &["pure_pursuit"])]),
        Key::new("driver.lookahead_gain_s", Number, "Look-ahead gain k", "pure pursuit's look-ahead per speed: Ld = Ld0 + k·U").unit("s").def(0.6).within(0.0, 10.0).when(&[("manoeuvre.kind", &["path"]), ("driver.kind", &["pure_pursuit"])]),
        Key::new("driver.cross_track_gain_per_s", Number, "Cross-track gain k", "Stanley's gain on the front axle's cross-track error: δ = θe + atan(k·e / (ks + U))").unit("1/s").def(1.0).above(0.0).at_most(100.0).when(&[("manoeuvre.kind", &["path"]), ("driver.kind", &["stanley"])]),
        Key::new("driver.softening_speed_mps", Number, "Softening speed ks", "Stanley's softening speed, which keeps the law defined at low speed (Hoffmann et al. 2007)").unit("m/s").def(1.0).above(0.0).at_most(100.0).when(&[("manoeuvre.kind", &["path"]), ("driver.kind", &["stanley"])]),
        Key::new("driver.preview_time_s", Number, "Preview time Tp", "how far ahead the preview driver looks, in time; the gain comes from the car's linear bicycle model").unit("s").def(0.8).within(0.05, 5.0).when(&[("manoeuvre.kind", &["path"]), ("driver.kind", &["preview"])]),
        Key::new("driver.speed_gain_per_s", Number, "Speed gain", "the geometric laws' PI speed controller (4DOF): acceleration asked per m/s of speed error").unit("1/s").def(1.0).within(0.0, 100.0).when(GEOMETRIC_4),
        Key::new("driver.speed_integral_gain_per_s2", Number, "Speed integral gain", "the PI's integral gain: acceleration asked per m of accumulated speed error").unit("1/s²").def(0.2).within(0.0, 100.0).when(GEOMETRIC_4),
        Key::new("driver.speed_plan", Object, "Speed plan", "the driver slows for corners and speeds up after them, up to max_kmh; absent: it holds speed_kmh. In 4DOF the speed goes through the drive and brake models (the Fuzzy Pilot's fuzzy speed control, the other laws' PI); in 2DOF, which has no speed state, the planned speed is imposed on U at every driver sample").when(PATH).switch(),
        Key::new("driver.speed_plan.max_kmh", Number, "Top speed", "the planned speed is at most this").unit("km/h").required().suggest(60.0).above(0.0).at_most(400.0).when(PATH),
        Key::new("driver.speed_plan.lat_acc_max_mps2", Number, "Lateral-acceleration limit", "the planned speed is at most sqrt(this / |κ|) on the reference path's curvature κ").unit("m/s²").default(IfAbsent::Derived("0.85 × g × the tyres' peak lateral friction (the lower axle's peak force over its static load); 8 m/s² for linear tyres")).above(0.0).at_most(50.0).when(PATH),
        Key::new("driver.speed_plan.accel_max_mps2", Number, "Acceleration limit", "the planned speed rises at most this fast along the path").unit("m/s²").def(2.0).above(0.0).at_most(30.0).when(PATH),
        Key::new("driver.speed_plan.decel_max_mps2", Number, "Braking limit", "the planned speed falls at most this fast along the path (braking before a corner)").unit("m/s²").def(4.0).above(0.0).at_most(30.0).when(PATH),
        Key::new("esc", Object, "Yaw-rate control (ESC)", "4dof and 6dof, open-loop manoeuvres: the Fuzzy Pilot's yaw-rate controller (ch. 7.3.2) brakes single wheels toward a neutral-steer reference car's yaw rate under the manoeuvre's steer, as an ESC; absent: off").when(&[("model", &["4dof", "6dof"]), ("manoeuvre.kind", &["constant_steer", "step_steer", "sine_steer", "ramp_steer", "steer_table"])]).switch(),
        Key::new("esc.fis", Preset("fis"), "ESC fuzzy system", "a preset under presets/fis/ or the .fis text; needs input YawError and outputs Pbif, Pbir, Pbof, Pbor (the path inputs are fed 0, the steering output unused)").default(IfAbsent::Text("yaw-control")).when(&[("model", &["4dof", "6dof"])]),
        Key::new("driver.speed_error_unit", Choice, "SpeedError unit", "SpeedError = U − U_target in this unit").default(IfAbsent::Text("m_per_s")).when(FUZZY_4)
            .options(&[("m_per_s", "m/s"), ("km_per_h", "km/h"), ("fraction", "fraction of the target")]),
    ]
}

/// The keys of the form group "Solver".
fn solver_keys() -> Vec<Key> {
    use Ty::*;
    vec![
        Key::new("solver.method", Choice, "Method", "Dormand-Prince 5(4) with error control (ode45's method; \"fast\" and \"accurate\" set its tolerances to 1e-3/1e-6 and 1e-9/1e-12), or fixed-step RK4").default(IfAbsent::Text("dopri5"))
            .options(&[("dopri5", "Dormand-Prince 5(4)"), ("ode45", "the same as dopri5"), ("fast", "dopri5 at 1e-3 / 1e-6"), ("accurate", "dopri5 at 1e-9 / 1e-12"), ("rk4", "RK4, fixed step")]),
        Key::new("solver.rel_tol", Number, "Relative tolerance", "dopri5's relative error tolerance").def(1e-6).within(1e-13, 1e-1).when(DOPRI),
        Key::new("solver.abs_tol", Number, "Absolute tolerance", "dopri5's absolute error tolerance").def(1e-9).within(1e-15, 1e-1).when(DOPRI),
        Key::new("solver.step_s", Number, "RK4 step", "the fixed step of RK4").unit("s").def(0.001).within(1e-5, 0.1).when(&[("solver.method", &["rk4"])]),
        Key::new("solver.max_step_s", Number, "Largest step", "the largest step dopri5 may take").unit("s").def(0.1).within(1e-5, 10.0),
    ]
}

/// The keys of the form group "Limits".
fn limits_keys() -> Vec<Key> {
    use Ty::*;
    vec![
        Key::new(
            "limits.max_sideslip_deg",
            Number,
            "Sideslip limit",
            "loss of control beyond this body sideslip",
        )
        .unit("deg")
        .def(30.0)
        .within(1.0, 180.0),
        Key::new(
            "limits.max_yaw_rate_degps",
            Number,
            "Yaw-rate limit",
            "loss of control beyond this yaw rate",
        )
        .unit("deg/s")
        .def(180.0)
        .above(0.0),
        Key::new(
            "limits.max_roll_deg",
            Number,
            "Roll limit",
            "loss of control beyond this roll angle",
        )
        .unit("deg")
        .def(15.0)
        .within(0.1, 90.0),
        Key::new(
            "limits.max_path_deviation_m",
            Number,
            "Path deviation limit",
            "loss of control beyond this distance from every segment of the target polyline",
        )
        .unit("m")
        .def(50.0)
        .above(0.0),
    ]
}

/// The schema, built once.
pub struct Schema {
    pub keys: Vec<Key>,
    index: HashMap<&'static str, usize>,
}

pub fn schema() -> &'static Schema {
    static S: OnceLock<Schema> = OnceLock::new();
    S.get_or_init(|| {
        let keys = keys();
        let index = keys.iter().enumerate().map(|(i, k)| (k.path, i)).collect();
        Schema { keys, index }
    })
}

impl Schema {
    /// The key at a dotted path (list indices written `[]`).
    pub fn get(&self, path: &str) -> Option<&Key> {
        self.index.get(path).map(|&i| &self.keys[i])
    }

    /// The keys directly inside the object at `prefix` ("" for the top level).
    pub fn children<'a>(&'a self, prefix: &'a str) -> impl Iterator<Item = &'a Key> + 'a {
        self.keys.iter().filter(move |k| {
            let rest = if prefix.is_empty() {
                Some(k.path)
            } else {
                k.path
                    .strip_prefix(prefix)
                    .and_then(|r| r.strip_prefix('.'))
            };
            rest.is_some_and(|r| !r.contains('.') && !r.contains('['))
        })
    }

    /// The options of a choice or preset key as (value, label); preset names come from presets/.
    pub fn options(&self, k: &Key) -> Vec<(String, String)> {
        match k.ty {
            Ty::Preset(kind) => crate::presets::names(kind)
                .into_iter()
                .map(|n| (n.to_string(), crate::presets::title(kind, n)))
                .collect(),
            _ => k
                .options
                .iter()
                .map(|(v, l)| (v.to_string(), l.to_string()))
                .collect(),
        }
    }

    /// One key as the JSON object of `handsim schema`.
    fn key_json(&self, k: &Key) -> serde_json::Value {
        use serde_json::{json, Value};
        let option_value = |v: &str| match k.ty {
            Ty::NumberChoice => v.parse::<f64>().map_or(Value::Null, |x| json!(x)),
            _ => json!(v),
        };
        let mut o = json!({
            "type": k.ty.name(),
            "unit": k.unit,
            "label": k.label,
            "group": k.group,
            "description": k.description,
        });
        let m = o.as_object_mut().expect("an object");
        let (default, required) = match k.default {
            IfAbsent::Required => (Value::Null, json!(true)),
            IfAbsent::RequiredFor4dof(_) => (Value::Null, json!("4dof")),
            IfAbsent::Number(v) if k.ty == Ty::Integer => (json!(v as i64), json!(false)),
            IfAbsent::Number(v) => (json!(v), json!(false)),
            IfAbsent::Boolean(b) => (json!(b), json!(false)),
            IfAbsent::Text(t) => (json!(t), json!(false)),
            IfAbsent::Derived(how) => {
                m.insert("default_from".into(), json!(how));
                (Value::Null, json!(false))
            }
            IfAbsent::Unset => (Value::Null, json!(false)),
        };
        m.insert("default".into(), default);
        m.insert("required".into(), required);
        if let Some(v) = k.min {
            m.insert("min".into(), json!(v));
            m.insert("min_exclusive".into(), json!(k.min_exclusive));
        }
        if let Some(v) = k.max {
            m.insert("max".into(), json!(v));
        }
        if k.switch {
            m.insert("switch".into(), json!(true));
        }
        if let Ty::Preset(kind) = k.ty {
            m.insert("preset_kind".into(), json!(kind));
        }
        if matches!(k.ty, Ty::Choice | Ty::NumberChoice | Ty::Preset(_)) {
            let opts: Vec<Value> = self
                .options(k)
                .iter()
                .map(|(v, l)| json!({"value": option_value(v), "label": l}))
                .collect();
            m.insert("options".into(), Value::Array(opts));
        }
        if !k.when.is_empty() {
            let w: serde_json::Map<String, Value> = k
                .when
                .iter()
                .map(|(p, vs)| (p.to_string(), json!(vs)))
                .collect();
            m.insert("when".into(), Value::Object(w));
        }
        if let Some(s) = k.suggested {
            m.insert("suggested".into(), json!(s));
        }
        if !k.default_by_model.is_empty() {
            let d: serde_json::Map<String, Value> = k
                .default_by_model
                .iter()
                .map(|(m, v)| (m.to_string(), json!(v)))
                .collect();
            m.insert("default_by_model".into(), Value::Object(d));
        }
        o
    }

    /// The whole schema as one JSON object, keyed by dotted path in the schema's order.
    pub fn to_json(&self) -> String {
        let body: Vec<String> = self
            .keys
            .iter()
            .map(|k| format!("{}:{}", serde_json::Value::from(k.path), self.key_json(k)))
            .collect();
        format!("{{{}}}", body.join(","))
    }
}
