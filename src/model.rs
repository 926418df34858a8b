//! Vehicle models as pure right-hand sides f(x, inputs, params) -> dx/dt (CommonRoad style).
//!
//! State (both models, SI, earth-fixed X/Y, body-fixed velocities, ISO axes: x forward, y left,
//! yaw positive to the left): `[X, Y, psi, U, V, r, phi, p]`. The 2DOF model keeps U constant
//! and has no roll (dU = dphi = dp = 0).
//!
//! 2DOF: thesis 3.17-3.20 / appendix C4, with cos(delta) on the front force in both equations.
//! 4DOF: 3.25-3.28, per-wheel forces summed with their position and steer angle (which is exactly
//! 3.25-3.28 written out), load transfer per wheel 6.1-6.4 plus the roll-centre term of the
//! ch. 4.3 code. The lateral acceleration in the load transfer depends on the tyre forces, which
//! depend on the loads: with table tyres (piecewise linear in the load) the loop is solved
//! exactly by Newton's method on the pieces; curved forces get `LOAD_PASSES` Newton passes.

use crate::math as m;
use crate::tyre::{Axle, ForceLine, TableSlip, Tyre, TyreTable, WheelSlip, G_MPS2};
use crate::vehicle::Vehicle;

pub const NX: usize = 8;
pub type State = [f64; NX];
pub const IX: usize = 0;
pub const IY: usize = 1;
pub const IPSI: usize = 2;
pub const IU: usize = 3;
pub const IV: usize = 4;
pub const IR: usize = 5;
pub const IPHI: usize = 6;
pub const IP: usize = 7;

/// Wheel order everywhere: front-left, front-right, rear-left, rear-right.
pub const FL: usize = 0;
pub const FR: usize = 1;
pub const RL: usize = 2;
pub const RR: usize = 3;

/// Newton passes at most: a table tyre's solve is exact after one pass per load piece crossed
/// (one, nearly always); the Magic Formula's quadratic peak force converges quadratically.
const LOAD_PASSES: usize = 3;
const AIR_DENSITY_KGPM3: f64 = 1.2;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// road-wheel steer angle, rad
    pub steer_rad: f64,
    /// drive force per wheel along the wheel, N
    pub drive_n: [f64; 4],
    /// brake force per wheel (positive, opposing motion), N
    pub brake_n: [f64; 4],
    /// set when the inputs are held over many evaluations (`held`), so that a controller
    /// sample pays for its sines and cosines once; None: the model computes them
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

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelKind {
    TwoDof,
    FourDof,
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
}

/// dx/dt of the chosen model; `aux`, if given, receives the quantities computed on the way (the
/// output channels need them, the solver's stages do not). Computes the vehicle's constant
/// terms at every call: a run uses a `Model`, which computes them once.
#[inline]
pub fn derivatives(
    kind: ModelKind,
    v: &Vehicle,
    x: &State,
    u: &Inputs,
    aux: Option<&mut Aux>,
) -> State {
    Model::new(kind, v).derivatives(x, u, aux)
}

/// A model of one vehicle, with the terms of its equations that depend on the vehicle only
/// computed once (`VehicleTerms`). It borrows the vehicle, so the terms cannot go stale.
#[derive(Clone, Copy, Debug)]
pub struct Model<'a> {
    pub kind: ModelKind,
    pub vehicle: &'a Vehicle,
    terms: VehicleTerms,
}

impl<'a> Model<'a> {
    pub fn new(kind: ModelKind, vehicle: &'a Vehicle) -> Model<'a> {
        Model {
            kind,
            vehicle,
            terms: VehicleTerms::of(vehicle),
        }
    }

    /// dx/dt at state `x` with inputs `u` (see `derivatives`).
    #[inline]
    pub fn derivatives(&self, x: &State, u: &Inputs, aux: Option<&mut Aux>) -> State {
        match self.kind {
            ModelKind::TwoDof => bicycle_2dof(self.vehicle, &self.terms, x, u, aux),
            ModelKind::FourDof => roll_4dof(self.vehicle, &self.terms, x, u, aux),
        }
    }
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

/// A copy of the state `x`, read one element at a time. The state a right-hand side receives
/// (and the derivative it returns) was just written by the caller (the solver's stage sums,
/// the model's result) with stores of one or two elements; the compiler reads pairs such as
/// (U, V) with one 16-byte load, which straddles two of those stores and so cannot be
/// forwarded from them: the load waits until both stores reach the cache (~15 cycles, at the
/// head of the evaluation's chain). Volatile reads keep each element a separate 8-byte load,
/// which is forwarded. Measured (fastest of 10 x 60 runs, the same minute): FS 45 km/h 2DOF
/// 2.54 -> 2.18 ms, 4DOF 5.82 -> 5.58 ms; the values are the same bits.
#[inline(always)]
pub fn state_by_element(x: &State) -> State {
    // SAFETY: `&x[i]` is a valid, aligned reference to an initialised f64
    std::array::from_fn(|i| unsafe { std::ptr::read_volatile(&x[i]) })
}

#[inline]
fn kinematics(x: &State, u: &Inputs, dx: &mut State) {
    let (s, c) = match &u.held {
        Some(h) => m::sin_cos_near(x[IPSI], &h.heading),
        None => m::sin_cos(x[IPSI]),
    };
    dx[IX] = x[IU] * c - x[IV] * s;
    dx[IY] = x[IU] * s + x[IV] * c;
    dx[IPSI] = x[IR];
}

/// Slip angles of the front and rear axle (small-angle form of the C4/C5 code), rad.
#[inline]
pub fn axle_slips_rad(v: &Vehicle, x: &State, steer_rad: f64) -> (f64, f64) {
    axle_slips(v, x, steer_rad, 1.0)
}

/// `axle_slips_rad` in the unit of which one radian is `per_rad` (1, or `1f64.to_degrees()`
/// for degrees), the conversion folded into 1/U: off the chain from the state to the forces.
#[inline(always)]
fn axle_slips(v: &Vehicle, x: &State, steer_rad: f64, per_rad: f64) -> (f64, f64) {
    let per_u = per_rad / x[IU];
    (
        steer_rad * per_rad - (x[IV] + v.a_m * x[IR]) * per_u,
        (v.b_m * x[IR] - x[IV]) * per_u,
    )
}

/// Two-degree-of-freedom bicycle model (lateral velocity V and yaw rate r at constant U), with
/// the vehicle's terms given (`Model` holds them). (Not inlined into `Model::derivatives`,
/// which then grew too large to be inlined into the solver's stages: +1 % instructions per
/// 4DOF run.)
#[inline(never)]
fn bicycle_2dof(
    v: &Vehicle,
    k: &VehicleTerms,
    x: &State,
    u: &Inputs,
    aux: Option<&mut Aux>,
) -> State {
    match &v.tyre {
        Tyre::FixedLoad { front, rear } => bicycle_2dof_on(v, k, x, u, aux, |x, steer_rad| {
            // the tables reduced to these loads once (a run's 2DOF car): the same values as
            // the general path, without its dispatch (and the loads' two divisions)
            debug_assert_eq!((front.load_n(), rear.load_n()), {
                let (wf, wr) = v.static_axle_loads_n();
                (wf / 2.0, wr / 2.0)
            });
            // the slips in degrees straight from the state
            let (af_deg, ar_deg) = axle_slips(v, x, steer_rad, 1f64.to_degrees());
            let (p, q) = (front.at(af_deg), rear.at(ar_deg));
            let mz = 2.0 * (p.moment_nm + q.moment_nm);
            let loads = (front.load_n(), rear.load_n());
            (p.force_n, q.force_n, p.clamped || q.clamped, mz, loads)
        }),
        _ => bicycle_2dof_any_tyre(v, k, x, u, aux),
    }
}

/// `bicycle_2dof` on any tyre model, at the static loads. A separate function: in the same
/// one as the `Tyre::FixedLoad` path (a run's 2DOF car), its calls made that path keep its
/// values on the stack (spills at every evaluation).
#[inline(never)]
fn bicycle_2dof_any_tyre(
    v: &Vehicle,
    k: &VehicleTerms,
    x: &State,
    u: &Inputs,
    aux: Option<&mut Aux>,
) -> State {
    bicycle_2dof_on(v, k, x, u, aux, |x, steer_rad| {
        let (af, ar) = axle_slips_rad(v, x, steer_rad);
        let (wf, wr) = v.static_axle_loads_n();
        let (sf, sr) = (
            v.tyre.at_slip(Axle::Front, af),
            v.tyre.at_slip(Axle::Rear, ar),
        );
        let (ff, c1) = sf.force_n(wf / 2.0);
        let (fr, c2) = sr.force_n(wr / 2.0);
        let mz = if v.tyre.has_aligning_moment() {
            2.0 * (sf.moment_nm(wf / 2.0) + sr.moment_nm(wr / 2.0))
        } else {
            0.0
        };
        (ff, fr, c1 || c2, mz, (wf / 2.0, wr / 2.0))
    })
}

/// The 2DOF model with the tyres given as `forces(state, road-wheel steer in rad)`, which takes
/// the axles' slip angles from them (`axle_slips_rad`, in whatever unit its tyres want): the
/// force of one front and one rear tyre, N, whether a look-up was clamped, the aligning moment of all
/// four tyres, N m, and the (front, rear) wheel loads, N (an axle carries two tyres, each at
/// half the axle load).
#[inline(always)]
fn bicycle_2dof_on(
    v: &Vehicle,
    k: &VehicleTerms,
    x: &State,
    u: &Inputs,
    aux: Option<&mut Aux>,
    forces: impl FnOnce(&State, f64) -> (f64, f64, bool, f64, (f64, f64)),
) -> State {
    let x = &state_by_element(x);
    // the divisions by the mass and the inertia as products with their reciprocals
    let (inv_mass, inv_izz) = (k.inv_mass, k.inv_izz);
    let (ff, fr, clamped, mz_tyres, (fz_f, fz_r)) = forces(x, u.steer_rad);
    let fxf = u.drive_n[FL] + u.drive_n[FR] - u.brake_n[FL] - u.brake_n[FR];
    let (sd, cd) = u.steer_sin_cos_plus(0.0);
    let mut dx = [0.0; NX];
    kinematics(x, u, &mut dx);
    // The tyre forces come last on the chain from one solver stage to the next (state ->
    // slip -> force -> derivative -> next stage), so each enters with one product and one sum:
    // the two tyres of an axle, the steer cosine, the lever arm and the division by the mass or
    // inertia are folded into its factor, and the terms without a tyre force are summed first
    // (a mirrored state still gives the mirrored derivative exactly: every term changes sign).
    // lat = (2 ff cos(delta) + 2 fr + fxf sin(delta)) / m
    // r' = (a (2 ff cos(delta) + fxf sin(delta)) - b 2 fr + mz) / Izz
    let (two_cd, rest_lat) = (2.0 * cd, fxf * sd);
    let lat_of =
        |ff: f64, fr: f64, rest: f64| ff * (two_cd * inv_mass) + (fr * (2.0 * inv_mass) + rest);
    dx[IV] = lat_of(ff, fr, rest_lat * inv_mass - x[IR] * x[IU]);
    dx[IR] = ff * (v.a_m * two_cd * inv_izz)
        + (fr * (-2.0 * v.b_m * inv_izz) + (v.a_m * rest_lat + mz_tyres) * inv_izz);
    if let Some(aux) = aux {
        let lat = lat_of(ff, fr, rest_lat * inv_mass);
        let (af, ar) = axle_slips_rad(v, x, u.steer_rad);
        *aux = Aux {
            fz_n: [fz_f, fz_f, fz_r, fz_r],
            fy_n: [ff, ff, fr, fr],
            slip_rad: [af, af, ar, ar],
            lat_acc_mps2: lat,
            tyre_clamped: clamped,
            aligning_moment_nm: mz_tyres,
        };
    }
    dx
}

/// Vertical wheel loads (FL, FR, RL, RR) as a function of the lateral acceleration ay:
/// `base + per_ay * ay`, N (6.1-6.4 with the roll-centre term; below 0 a wheel has lifted).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadTransfer {
    /// static load plus the transfer by roll stiffness and damping
    pub base: [f64; 4],
    /// transfer per m/s^2 through the roll centres and unsprung masses (positive ay, a left
    /// turn, loads the right wheels)
    pub per_ay: [f64; 4],
}

impl LoadTransfer {
    #[inline]
    pub fn at(&self, ay: f64) -> [f64; 4] {
        std::array::from_fn(|i| self.base[i] + self.per_ay[i] * ay)
    }
}

/// The 4DOF model's load transfer at state `x`.
pub fn load_transfer(v: &Vehicle, x: &State) -> LoadTransfer {
    transfer_with_rear_roll(v, &VehicleTerms::of(v), x, v.rear_roll_at(x[IPHI]))
}

/// `load_transfer` with the rear axle's roll stiffness and damping at this roll angle given (the
/// right-hand side has them already).
#[inline]
fn transfer_with_rear_roll(
    v: &Vehicle,
    k: &VehicleTerms,
    x: &State,
    (k_r, c_r): (f64, f64),
) -> LoadTransfer {
    let (phi, p) = (x[IPHI], x[IP]);
    let (half_wf, half_wr) = k.half_axle_loads_n;
    let elastic_f = (v.roll_front.stiffness_nm_per_rad * phi
        + v.roll_front.damping_nms_per_rad * p)
        / v.track_front_m;
    let elastic_r = (k_r * phi + c_r * p) / v.track_rear_m;
    let (arm_f, arm_r) = (k.arm_front, k.arm_rear);
    LoadTransfer {
        base: [
            half_wf - elastic_f,
            half_wf + elastic_f,
            half_wr - elastic_r,
            half_wr + elastic_r,
        ],
        per_ay: [-arm_f, arm_f, -arm_r, arm_r],
    }
}

/// The slip part of each axle's tyre look-up, taken once per evaluation; the load passes ask it
/// for each wheel's force line and moment.
trait AxleSections {
    fn line(&self, axle: usize, fz_n: f64) -> ForceLine;
    fn moment(&self, axle: usize, fz_n: f64) -> f64;
}

/// Any tyre, through `Tyre::at_slip`.
impl AxleSections for [WheelSlip<'_>; 2] {
    #[inline(always)]
    fn line(&self, axle: usize, fz_n: f64) -> ForceLine {
        self[axle].force_line(fz_n)
    }
    #[inline(always)]
    fn moment(&self, axle: usize, fz_n: f64) -> f64 {
        self[axle].moment_nm(fz_n)
    }
}

/// Table tyres directly: the same calls `WheelSlip` makes for them, without its dispatch in
/// the loop.
impl AxleSections for ([&TyreTable; 2], [TableSlip; 2]) {
    #[inline(always)]
    fn line(&self, axle: usize, fz_n: f64) -> ForceLine {
        self.1[axle].force_line(self.0[axle], fz_n)
    }
    #[inline(always)]
    fn moment(&self, axle: usize, fz_n: f64) -> f64 {
        self.1[axle].moment_nm(self.0[axle], fz_n)
    }
}

/// Four-degree-of-freedom model: U, V, r and roll phi, with per-wheel loads, with the vehicle's
/// terms given (`Model` holds them).
#[inline]
fn roll_4dof(v: &Vehicle, k: &VehicleTerms, x: &State, u: &Inputs, aux: Option<&mut Aux>) -> State {
    let x = &state_by_element(x);
    match &v.tyre {
        Tyre::Table { front, rear } => roll_4dof_on(v, k, x, u, aux, |af, ar| {
            (
                [front, rear],
                [
                    front.at_slip(af.to_degrees()),
                    rear.at_slip(ar.to_degrees()),
                ],
            )
        }),
        tyre => roll_4dof_on(v, k, x, u, aux, |af, ar| {
            [tyre.at_slip(Axle::Front, af), tyre.at_slip(Axle::Rear, ar)]
        }),
    }
}

/// `roll_4dof` with the tyres' slip sections made by `sections(front slip, rear slip)` (rad).
#[inline(always)]
fn roll_4dof_on<S: AxleSections>(
    v: &Vehicle,
    k: &VehicleTerms,
    x: &State,
    u: &Inputs,
    aux: Option<&mut Aux>,
    sections: impl FnOnce(f64, f64) -> S,
) -> State {
    let (phi, p) = (x[IPHI], x[IP]);
    // divisions by the mass and inertias as products (as in the 2DOF model)
    let (inv_mass, inv_izz, inv_ixx) = (k.inv_mass, k.inv_izz, k.inv_ixx);
    // roll steer (HANDSIM's Data Entry): the front wheels steer by roll_steer[0] * phi on top of
    // the steering, the rear wheels by roll_steer[1] * phi
    let steer_f = u.steer_rad + v.roll_steer[0] * phi;
    let steer_r = v.roll_steer[1] * phi;
    let (af, ar) = axle_slips_rad(v, x, steer_f);
    let ar = ar + steer_r;
    // camber thrust per wheel from camber with roll (half the axle's coefficient each)
    let camber_fy = [k.camber_fy_per_rad[0] * phi, k.camber_fy_per_rad[1] * phi];
    // (held inputs carry the steer angle's sine and cosine: used when there is no front roll
    // steer, which leaves steer_f the steer angle itself)
    let (sd, cd) = u.steer_sin_cos_plus(v.roll_steer[0] * phi);
    // (most cars have no rear roll steer: skip the sine and cosine of 0)
    let (sr, cr) = if v.roll_steer[1] == 0.0 {
        (0.0, 1.0)
    } else {
        m::sin_cos(steer_r)
    };
    let slip = [af, af, ar, ar];
    let (k_r, c_r) = v.rear_roll_at(phi);
    let fx: [f64; 4] = std::array::from_fn(|i| u.drive_n[i] - u.brake_n[i]);
    // The loads follow the lateral acceleration, which follows the tyre forces at those loads.
    // A table's force is piecewise linear in the load, so ay = g(ay) is a piecewise-linear
    // equation: Newton's method on the current pieces solves it exactly once no load leaves its
    // piece in the step (nearly always the first pass). Curved forces (Magic Formula, friction
    // ellipse) get LOAD_PASSES Newton passes.
    let transfer = transfer_with_rear_roll(v, k, x, (k_r, c_r));
    // body-y force over the mass; sums are taken per axle (left + right) first, so a mirrored
    // manoeuvre mirrors exactly
    let lateral = |f: [f64; 4], fx: [f64; 4]| {
        (((f[FL] + f[FR]) * cd + (fx[FL] + fx[FR]) * sd)
            + ((f[RL] + f[RR]) * cr + (fx[RL] + fx[RR]) * sr))
            * inv_mass
    };
    let no_fx = [0.0; 4];
    let mut fy = [0.0; 4];
    let mut fz = [0.0; 4];
    let mut clamped = false;
    // first guess of the lateral acceleration: the steady turn r*U
    let mut ay = x[IR] * x[IU];
    // the slip part of the tyre look-ups is the same in every load pass
    let sections = sections(af, ar);
    for pass in 0..LOAD_PASSES {
        let raw = transfer.at(ay);
        let lines: [ForceLine; 4] = std::array::from_fn(|i| {
            if raw[i] <= 0.0 {
                return ForceLine::lifted(raw[i]);
            }
            let mut l = sections.line(i / 2, raw[i]);
            l.force_n += camber_fy[i / 2];
            if v.friction_ellipse {
                // |Fy| <= sqrt((mu Fz)^2 - Fx^2): the tangent of the capped force
                let mu2 = m::sq(v.road_friction);
                let cap = (mu2 * m::sq(raw[i]) - m::sq(fx[i])).max(0.0).sqrt();
                if l.force_n.abs() > cap {
                    let dcap = if cap > 0.0 { mu2 * raw[i] / cap } else { 0.0 };
                    l.force_n = l.force_n.signum() * cap;
                    l.slope = l.force_n.signum() * dcap;
                }
                (l.lo_n, l.hi_n) = (raw[i], raw[i]);
            }
            l
        });
        let g = lateral(lines.map(|l| l.force_n), fx);
        let dg_day = lateral(
            std::array::from_fn(|i| lines[i].slope * transfer.per_ay[i]),
            no_fx,
        );
        let ay_next = if (1.0 - dg_day).abs() > 1e-6 {
            ay + (g - ay) / (1.0 - dg_day)
        } else {
            g
        };
        let raw_next = transfer.at(ay_next);
        let exact = (0..4).all(|i| lines[i].covers(raw_next[i]));
        if exact || pass == LOAD_PASSES - 1 {
            // on the pieces: the forces at the solved loads; otherwise (curved forces) the
            // forces of the last pass with their loads
            let at = if exact { raw_next } else { raw };
            fz = at.map(|f| f.max(0.0));
            fy = std::array::from_fn(|i| {
                if exact {
                    lines[i].at(at[i])
                } else {
                    lines[i].force_n
                }
            });
            clamped = lines.iter().any(|l| l.clamped);
            ay = lateral(fy, fx);
            break;
        }
        ay = ay_next;
    }
    // body-frame forces and yaw moment of each wheel at (x_i, y_i) steered by delta_i
    let pos = k.wheel_pos_m;
    let mut bxs = [0.0; 4];
    let mut mzs = [0.0; 4];
    for i in 0..4 {
        let (s, c) = if i < 2 { (sd, cd) } else { (sr, cr) };
        let bx = fx[i] * c - fy[i] * s;
        let by = fx[i] * s + fy[i] * c;
        bxs[i] = bx;
        mzs[i] = pos[i].0 * by - pos[i].1 * bx;
    }
    let fxb = (bxs[FL] + bxs[FR]) + (bxs[RL] + bxs[RR]);
    // the tyres' self-aligning moments (C5's algnmof), summed per axle like the forces
    let mz_tyres = if v.tyre.has_aligning_moment() {
        (sections.moment(0, fz[FL]) + sections.moment(0, fz[FR]))
            + (sections.moment(1, fz[RL]) + sections.moment(1, fz[RR]))
    } else {
        0.0
    };
    let mz = (mzs[FL] + mzs[FR]) + (mzs[RL] + mzs[RR]) + mz_tyres;
    let uu = x[IU];
    let resist = k.rolling_resistance_n + k.drag_n_per_mps2 * uu * uu;
    let mut dx = [0.0; NX];
    kinematics(x, u, &mut dx);
    dx[IU] = (fxb - resist * uu.signum()) * inv_mass + x[IR] * x[IV];
    dx[IV] = ay - x[IR] * uu;
    dx[IR] = mz * inv_izz;
    let (ms, d) = (k.sprung_mass_kg, k.roll_arm_m);
    dx[IPHI] = p;
    dx[IP] = (ms * ay * d + k.ms_g_d * phi
        - (v.roll_front.damping_nms_per_rad + c_r) * p
        - (v.roll_front.stiffness_nm_per_rad + k_r) * phi)
        * inv_ixx;
    if let Some(aux) = aux {
        *aux = Aux {
            fz_n: fz,
            fy_n: fy,
            slip_rad: slip,
            lat_acc_mps2: ay,
            tyre_clamped: clamped,
            aligning_moment_nm: mz_tyres,
        };
    }
    dx
}
