//! The four-degree-of-freedom model: U, V, r and roll phi, with per-wheel loads (thesis
//! 3.25-3.28, per-wheel forces summed with their position and steer angle, which is exactly
//! 3.25-3.28 written out; load transfer per wheel 6.1-6.4 plus the roll-centre term of the
//! ch. 4.3 code). The lateral acceleration in the load transfer depends on the tyre forces,
//! which depend on the loads: with table tyres (piecewise linear in the load) the loop is
//! solved exactly by Newton's method on the pieces; curved forces get `LOAD_PASSES` Newton
//! passes.

use super::*;
use crate::tyre::{Axle, ForceLine, WheelSlip};

pub const SPEC: ModelSpec = ModelSpec {
    name: "4dof",
    label: "4DOF with roll",
    caps: Capabilities {
        roll: true,
        speed: true,
        wheels: true,
        pitch: false,
    },
    build: |v| Box::new(Roll4dof::new(v)),
};

/// Newton passes at most: a table tyre's solve is exact after one pass per load piece crossed
/// (one, nearly always); the Magic Formula's quadratic peak force converges quadratically.
const LOAD_PASSES: usize = 3;

/// The roll model of one vehicle.
pub struct Roll4dof {
    vehicle: Vehicle,
    terms: VehicleTerms,
}

impl Roll4dof {
    pub fn new(v: &Vehicle) -> Roll4dof {
        Roll4dof {
            vehicle: v.clone(),
            terms: VehicleTerms::of(v),
        }
    }
}

impl VehicleModel for Roll4dof {
    fn derivatives(&self, x: &State, u: &Inputs, aux: Option<&mut Aux>) -> State {
        roll_4dof(
            &self.vehicle,
            &self.terms,
            &BodyState::from_vector(x),
            u,
            aux,
        )
        .to_vector()
    }
    fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }
}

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
    let x = &BodyState::from_vector(x);
    transfer_with_rear_roll(v, &VehicleTerms::of(v), x, v.rear_roll_at(x.roll_rad))
}

/// `load_transfer` with the rear axle's roll stiffness and damping at this roll angle given (the
/// right-hand side has them already).
#[inline]
fn transfer_with_rear_roll(
    v: &Vehicle,
    k: &VehicleTerms,
    x: &BodyState,
    (k_r, c_r): (f64, f64),
) -> LoadTransfer {
    let (phi, p) = (x.roll_rad, x.roll_rate_radps);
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

/// The model's right-hand side, with the vehicle's terms given.
#[inline]
fn roll_4dof(
    v: &Vehicle,
    k: &VehicleTerms,
    x: &BodyState,
    u: &Inputs,
    aux: Option<&mut Aux>,
) -> BodyState {
    // its own instance of `roll_4dof_on` (not `roll_4dof_with`'s): one shared by both models is
    // not inlined, +11 % instructions per 4DOF run
    roll_4dof_on(v, k, x, u, None, aux, |af, ar| {
        [
            v.tyre.at_slip(Axle::Front, af),
            v.tyre.at_slip(Axle::Rear, ar),
        ]
    })
}

/// What a model with pitch adds to the 4DOF right-hand side.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Longitudinal {
    /// added to each wheel's load, N: the pitch and heave suspension forces and the
    /// longitudinal load transfer
    pub dfz_n: [f64; 4],
    /// each tyre's longitudinal force per newton of its load (wheel spin); None: the force is
    /// the drive minus the brake force
    pub fx_per_fz: Option<[f64; 4]>,
}

/// The 4DOF right-hand side with the loads and longitudinal forces of `extra` (None: the 4DOF
/// model itself).
#[inline(always)]
pub(crate) fn roll_4dof_with(
    v: &Vehicle,
    k: &VehicleTerms,
    x: &BodyState,
    u: &Inputs,
    extra: Option<&Longitudinal>,
    aux: Option<&mut Aux>,
) -> BodyState {
    roll_4dof_on(v, k, x, u, extra, aux, |af, ar| {
        [
            v.tyre.at_slip(Axle::Front, af),
            v.tyre.at_slip(Axle::Rear, ar),
        ]
    })
}

/// `roll_4dof_with` with the tyres' slip sections made by `sections(front slip, rear slip)`
/// (rad).
#[inline(always)]
fn roll_4dof_on<'t>(
    v: &Vehicle,
    k: &VehicleTerms,
    x: &BodyState,
    u: &Inputs,
    extra: Option<&Longitudinal>,
    aux: Option<&mut Aux>,
    sections: impl FnOnce(f64, f64) -> [WheelSlip<'t>; 2],
) -> BodyState {
    let (phi, p) = (x.roll_rad, x.roll_rate_radps);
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
    let mut fx: [f64; 4] = std::array::from_fn(|i| u.drive_n[i] - u.brake_n[i]);
    let fx_per_fz = extra.and_then(|e| e.fx_per_fz);
    // The loads follow the lateral acceleration, which follows the tyre forces at those loads.
    // A table's force is piecewise linear in the load, so ay = g(ay) is a piecewise-linear
    // equation: Newton's method on the current pieces solves it exactly once no load leaves its
    // piece in the step (nearly always the first pass). Curved forces (Magic Formula, friction
    // ellipse) get LOAD_PASSES Newton passes.
    let mut transfer = transfer_with_rear_roll(v, k, x, (k_r, c_r));
    if let Some(e) = extra {
        for i in 0..4 {
            transfer.base[i] += e.dfz_n[i];
        }
    }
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
    let mut ay = x.yaw_rate_radps * x.u_mps;
    // the slip part of the tyre look-ups is the same in every load pass
    let sections = sections(af, ar);
    for pass in 0..LOAD_PASSES {
        let raw = transfer.at(ay);
        if let Some(g) = fx_per_fz {
            // a spinning wheel's force follows its load (held for this pass's Newton step)
            for i in 0..4 {
                fx[i] = g[i] * raw[i].max(0.0);
            }
        }
        let lines: [ForceLine; 4] = std::array::from_fn(|i| {
            if raw[i] <= 0.0 {
                return ForceLine::lifted(raw[i]);
            }
            let mut l = sections[i / 2].force_line(raw[i]);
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
            if let Some(g) = fx_per_fz {
                for i in 0..4 {
                    fx[i] = g[i] * fz[i];
                }
            }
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
        (sections[0].moment_nm(fz[FL]) + sections[0].moment_nm(fz[FR]))
            + (sections[1].moment_nm(fz[RL]) + sections[1].moment_nm(fz[RR]))
    } else {
        0.0
    };
    let mz = (mzs[FL] + mzs[FR]) + (mzs[RL] + mzs[RR]) + mz_tyres;
    let uu = x.u_mps;
    let resist = k.rolling_resistance_n + k.drag_n_per_mps2 * uu * uu;
    let mut dx = kinematics(x, u);
    dx.u_mps = (fxb - resist * uu.signum()) * inv_mass + x.yaw_rate_radps * x.v_mps;
    dx.v_mps = ay - x.yaw_rate_radps * uu;
    dx.yaw_rate_radps = mz * inv_izz;
    let (ms, d) = (k.sprung_mass_kg, k.roll_arm_m);
    dx.roll_rad = p;
    dx.roll_rate_radps = (ms * ay * d + k.ms_g_d * phi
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
            fx_n: fx,
            slip_ratio: [0.0; 4],
        };
    }
    dx
}
