//! Vehicle models as pure right-hand sides f(x, inputs, params) -> dx/dt (CommonRoad style),
//! each in its own module behind `VehicleModel`, listed once in `MODELS`.
//!
//! The state every model integrates starts with a planar body's (`BodyState`, SI, earth-fixed
//! X/Y, body-fixed velocities, ISO axes: x forward, y left, z up, yaw positive to the left,
//! pitch positive nose down); the solver sees it as the vector `[X, Y, psi, U, V, r, phi, p,
//! theta, q, z, w, omega_fl, omega_fr, omega_rl, omega_rr]`: pitch, heave and the wheels' spin
//! follow the body's eight. A model that does not move a state (the 2DOF car's speed and roll,
//! the 4DOF car's pitch) returns a derivative of exactly 0 for it, says so in its
//! `Capabilities`, and counts only the states it moves (`VehicleModel::states`), so the
//! solver's error norm is the same as if the others were not there.

pub mod bicycle_2dof;
pub mod pitch_6dof;
pub mod roll_4dof;

use crate::math as m;
use crate::tyre::G_MPS2;
use crate::vehicle::Vehicle;

const AIR_DENSITY_KGPM3: f64 = 1.2;
pub use roll_4dof::{load_transfer, LoadTransfer};

pub const NX: usize = 16;
pub type State = [f64; NX];
pub const IX: usize = 0;
pub const IY: usize = 1;
pub const IPSI: usize = 2;
pub const IU: usize = 3;
pub const IV: usize = 4;
pub const IR: usize = 5;
pub const IPHI: usize = 6;
pub const IP: usize = 7;
/// the planar body's and roll states: what the 2DOF and 4DOF models move
pub const N_BODY: usize = 8;
/// pitch angle (rad, positive nose down) and rate
pub const ITHETA: usize = 8;
pub const IQ: usize = 9;
/// heave of the sprung mass's centre of gravity from its static height (m, positive up) and
/// its rate
pub const IZ: usize = 10;
pub const IW: usize = 11;
/// the spin of wheel i (FL, FR, RL, RR) is at `IOMEGA + i`, rad/s (positive rolling forward)
pub const IOMEGA: usize = 12;

/// The state vector with the body's eight states `body` (in `BodyState` order) and the
/// others 0.
pub fn body_vector(body: [f64; N_BODY]) -> State {
    let mut x = [0.0; NX];
    x[..N_BODY].copy_from_slice(&body);
    x
}

/// Wheel order everywhere: front-left, front-right, rear-left, rear-right.
pub const FL: usize = 0;
pub const FR: usize = 1;
pub const RL: usize = 2;
pub const RR: usize = 3;

/// The body's state with named fields; `to_vector` / `from_vector` are the solver's view. The
/// models' right-hand sides also give their rates in it (each field the rate of its state).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyState {
    pub x_m: f64,
    pub y_m: f64,
    pub yaw_rad: f64,
    /// longitudinal velocity (body x)
    pub u_mps: f64,
    /// lateral velocity (body y)
    pub v_mps: f64,
    pub yaw_rate_radps: f64,
    pub roll_rad: f64,
    pub roll_rate_radps: f64,
}

impl BodyState {
    #[inline(always)]
    pub fn from_vector(x: &State) -> BodyState {
        BodyState {
            x_m: x[IX],
            y_m: x[IY],
            yaw_rad: x[IPSI],
            u_mps: x[IU],
            v_mps: x[IV],
            yaw_rate_radps: x[IR],
            roll_rad: x[IPHI],
            roll_rate_radps: x[IP],
        }
    }
    /// The state vector with these body states and the others (pitch, heave, wheels) 0.
    #[inline(always)]
    pub fn to_vector(&self) -> State {
        body_vector([
            self.x_m,
            self.y_m,
            self.yaw_rad,
            self.u_mps,
            self.v_mps,
            self.yaw_rate_radps,
            self.roll_rad,
            self.roll_rate_radps,
        ])
    }
    /// body sideslip atan(V/U), rad
    pub fn sideslip_rad(&self) -> f64 {
        m::atan2(self.v_mps, self.u_mps)
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// road-wheel steer angle, rad
    pub steer_rad: f64,
    /// drive force per wheel along the wheel, N
    pub drive_n: [f64; 4],
    /// brake force per wheel (positive, opposing motion), N
    pub brake_n: [f64; 4],
    /// set when the inputs are held over many evaluations (`held`), so that a controller
    /// sample pays for its sines and cosines once (12 % of a 2DOF path run's instructions, 5 %
    /// of a 4DOF one); None: the model computes them with `math::sin_cos`, the reference
    pub held: Option<HeldTrig>,
}

/// The sines and cosines of held inputs (`Inputs::held`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeldTrig {
    /// (sin, cos) of `steer_rad`
    pub steer: (f64, f64),
    /// the heading at the start of the interval the inputs are held over: the kinematics reach
    /// the heading of every evaluation from there
    pub heading: m::SinCosAnchor,
}

impl Inputs {
    /// These inputs with the sine and cosine of the steer angle computed once, for inputs that
    /// stay the same over many right-hand-side evaluations, starting at heading `heading`.
    pub fn held(self, heading: m::SinCosAnchor) -> Inputs {
        Inputs {
            held: Some(HeldTrig {
                steer: m::sin_cos(self.steer_rad),
                heading,
            }),
            ..self
        }
    }

    /// (sin, cos) of the steer angle plus `extra_rad` (roll steer).
    #[inline]
    fn steer_sin_cos_plus(&self, extra_rad: f64) -> (f64, f64) {
        match self.held {
            Some(h) if extra_rad == 0.0 => {
                debug_assert_eq!(h.steer, m::sin_cos(self.steer_rad), "stale held steer");
                h.steer
            }
            _ => m::sin_cos(self.steer_rad + extra_rad),
        }
    }
}

/// Quantities computed on the way to dx (for output channels).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Aux {
    pub fz_n: [f64; 4],
    pub fy_n: [f64; 4],
    pub slip_rad: [f64; 4],
    /// lateral acceleration V' + rU, m/s^2
    pub lat_acc_mps2: f64,
    pub tyre_clamped: bool,
    /// self-aligning moment of all four tyres, N m (0 unless the tyre table has moments and the
    /// vehicle uses them)
    pub aligning_moment_nm: f64,
    /// longitudinal force of each tyre along its wheel, N (models with pitch)
    pub fx_n: [f64; 4],
    /// slip ratio of each wheel, (R omega - u) / u (0 without wheel spin)
    pub slip_ratio: [f64; 4],
}

/// What a model moves and resolves, for the run, the channels and the solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    /// the body rolls (roll angle and rate are states)
    pub roll: bool,
    /// the longitudinal speed is a state (brakes, drive and resistance change it)
    pub speed: bool,
    /// per-wheel loads, forces, brakes and drive (else one value per axle)
    pub wheels: bool,
    /// the body pitches and heaves, and braking and traction shift load between the axles
    pub pitch: bool,
}

/// The entries of the state vector a model moves: `moved` of the first `len` (the others
/// stay 0).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateSpan {
    pub len: usize,
    pub moved: usize,
}

/// One vehicle model of one vehicle, ready to run.
pub trait VehicleModel: Send {
    /// dx/dt at state `x` with inputs `u`; `aux`, if given, receives the quantities computed on
    /// the way (the output channels need them, the solver's stages do not)
    fn derivatives(&self, x: &State, u: &Inputs, aux: Option<&mut Aux>) -> State;
    /// the vehicle as the model uses it (the 2DOF car's tyres reduced to its static loads)
    fn vehicle(&self) -> &Vehicle;
    /// the entries of the state vector the model moves
    fn states(&self) -> StateSpan {
        StateSpan {
            len: N_BODY,
            moved: N_BODY,
        }
    }
    /// the state at the start of a run at speed `speed_mps`, straight ahead along +X
    fn initial_state(&self, speed_mps: f64) -> State {
        let mut x = [0.0; NX];
        x[IU] = speed_mps;
        x
    }
}

/// A model in the registry: its scenario name, what it can do, and how it is built.
pub struct ModelSpec {
    /// the scenario's `model` value
    pub name: &'static str,
    pub label: &'static str,
    pub caps: Capabilities,
    pub build: fn(&Vehicle) -> Box<dyn VehicleModel>,
}

impl std::fmt::Debug for ModelSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name)
    }
}
impl PartialEq for ModelSpec {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

/// Every vehicle model: a new model is a module and a line here.
pub static MODELS: &[ModelSpec] = &[bicycle_2dof::SPEC, roll_4dof::SPEC, pitch_6dof::SPEC];

/// (name, label) of every model, for the scenario schema's options.
pub fn options() -> &'static [(&'static str, &'static str)] {
    static O: std::sync::OnceLock<Vec<(&str, &str)>> = std::sync::OnceLock::new();
    O.get_or_init(|| MODELS.iter().map(|m| (m.name, m.label)).collect())
}

/// The model called `name` in scenarios.
pub fn by_name(name: &str) -> Option<&'static ModelSpec> {
    MODELS.iter().find(|m| m.name == name)
}

/// dx/dt of model `name` for vehicle `v` (builds the model at every call; a run builds it
/// once).
pub fn derivatives(name: &str, v: &Vehicle, x: &State, u: &Inputs, aux: Option<&mut Aux>) -> State {
    let spec = by_name(name).expect("a model in MODELS");
    (spec.build)(v).derivatives(x, u, aux)
}

/// The terms of the models' equations that depend on the vehicle only: each is the same
/// expression, evaluated in the same order, as where the equations use it, so the results
/// are the same bits. Computed in every evaluation they cost 8 divisions and about 40
/// instructions of the 4DOF model's 1,400.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VehicleTerms {
    /// the divisions by the mass and the inertias as products, with their reciprocals
    inv_mass: f64,
    inv_izz: f64,
    inv_ixx: f64,
    /// half the static axle loads (front, rear), N: each wheel's static load
    half_axle_loads_n: (f64, f64),
    /// load transfer per m/s^2 through the roll centre and the unsprung mass of each axle
    arm_front: f64,
    arm_rear: f64,
    sprung_mass_kg: f64,
    roll_arm_m: f64,
    /// sprung mass * g * roll arm
    ms_g_d: f64,
    /// camber thrust per rad of roll of one wheel (front, rear)
    camber_fy_per_rad: [f64; 2],
    rolling_resistance_n: f64,
    /// aerodynamic drag per (m/s)^2, N
    drag_n_per_mps2: f64,
    /// the wheels' positions (x forward, y left), m
    wheel_pos_m: [(f64, f64); 4],
}

impl VehicleTerms {
    pub fn of(v: &Vehicle) -> VehicleTerms {
        let (wf, wr) = v.static_axle_loads_n();
        let (msf, msr) = v.sprung_axle_masses_kg();
        let ms = v.sprung_mass_kg();
        let d = v.roll_arm_m();
        VehicleTerms {
            inv_mass: 1.0 / v.mass_kg,
            inv_izz: 1.0 / v.izz_kgm2,
            inv_ixx: 1.0 / v.ixx_kgm2,
            half_axle_loads_n: (0.5 * wf, 0.5 * wr),
            arm_front: (msf * v.roll_centre_front_m
                + v.unsprung_mass_front_kg * v.unsprung_cg_height_m)
                / v.track_front_m,
            arm_rear: (msr * v.roll_centre_rear_m
                + v.unsprung_mass_rear_kg * v.unsprung_cg_height_m)
                / v.track_rear_m,
            sprung_mass_kg: ms,
            roll_arm_m: d,
            ms_g_d: ms * G_MPS2 * d,
            camber_fy_per_rad: [
                0.5 * v.camber_stiffness_n_per_rad[0] * v.camber_with_roll[0],
                0.5 * v.camber_stiffness_n_per_rad[1] * v.camber_with_roll[1],
            ],
            rolling_resistance_n: v.rolling_resistance_coeff * v.mass_kg * G_MPS2,
            drag_n_per_mps2: 0.5 * AIR_DENSITY_KGPM3 * v.drag_area_m2,
            wheel_pos_m: [
                (v.a_m, 0.5 * v.track_front_m),
                (v.a_m, -0.5 * v.track_front_m),
                (-v.b_m, 0.5 * v.track_rear_m),
                (-v.b_m, -0.5 * v.track_rear_m),
            ],
        }
    }
}

/// The body's motion over the ground: the rates of X, Y and psi (the other fields 0).
#[inline]
pub(crate) fn kinematics(x: &BodyState, u: &Inputs) -> BodyState {
    let (s, c) = match &u.held {
        Some(h) => m::sin_cos_near(x.yaw_rad, &h.heading),
        None => m::sin_cos(x.yaw_rad),
    };
    BodyState {
        x_m: x.u_mps * c - x.v_mps * s,
        y_m: x.u_mps * s + x.v_mps * c,
        yaw_rad: x.yaw_rate_radps,
        ..Default::default()
    }
}

/// Slip angles of the front and rear axle (small-angle form of the C4/C5 code), rad.
#[inline]
pub fn axle_slips_rad(v: &Vehicle, x: &BodyState, steer_rad: f64) -> (f64, f64) {
    axle_slips(v, x, steer_rad, 1.0)
}

/// `axle_slips_rad` in the unit of which one radian is `per_rad` (1, or `1f64.to_degrees()`
/// for degrees), the conversion folded into 1/U: off the chain from the state to the forces.
#[inline(always)]
pub(crate) fn axle_slips(v: &Vehicle, x: &BodyState, steer_rad: f64, per_rad: f64) -> (f64, f64) {
    let per_u = per_rad / x.u_mps;
    (
        steer_rad * per_rad - (x.v_mps + v.a_m * x.yaw_rate_radps) * per_u,
        (v.b_m * x.yaw_rate_radps - x.v_mps) * per_u,
    )
}
