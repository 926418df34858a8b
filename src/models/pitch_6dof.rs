//! The six-degree-of-freedom model: the 4DOF model's U, V, r and roll, plus the sprung mass's
//! pitch and heave on springs and dampers per axle, so that braking and traction shift load
//! between the axles (the thesis's future work, ch. 9); with wheel spin as an option, each
//! wheel's spin is a state, brake and drive act on it as torques, and the tyre's longitudinal
//! force follows its slip ratio.
//!
//! Pitch (theta, positive nose down) and heave (z, up) are the sprung mass's, measured from the
//! static position. With the axles' vertical rates k and dampers c at x = a and x = -b, the
//! suspension forces on the body are F_f = -k_f (z - a theta) - c_f (z' - a theta') and
//! F_r = -k_r (z + b theta) - c_r (z' + b theta'), and
//!   m_s z'' = F_f + F_r,
//!   Iyy theta'' = -a F_f + b F_r - (1 - anti) m_s a_x h_s,
//! where a_x = U' - rV is the body's longitudinal acceleration and h_s the sprung mass's
//! centre-of-gravity height. `anti` (anti-dive under braking, anti-squat under traction) is the
//! share of the sprung mass's transfer that the suspension links carry at once, without
//! deflecting the springs; the unsprung masses' share (m_u a_x h_u / L) is immediate too. In the
//! steady state the springs carry the rest, so the front axle gains -m a_x h / L in all (m h =
//! m_s h_s + m_u h_u). Small angles; the anti geometry's jacking force is not modelled.
//!
//! The loads depend on a_x, which depends on the tyre forces at those loads: a fixed point,
//! solved by iterating the 4DOF right-hand side (the loop contracts by about the tyres'
//! load sensitivity times h / L times the steer angle: three or four passes).

use super::roll_4dof::{roll_4dof_with, Longitudinal};
use super::*;

pub const SPEC: ModelSpec = ModelSpec {
    name: "6dof",
    label: "6DOF with roll, pitch and heave",
    caps: Capabilities {
        roll: true,
        speed: true,
        wheels: true,
        pitch: true,
    },
    build: |v| Box::new(Pitch6dof::new(v)),
};

/// Below this speed of a wheel's centre (m/s) the slip ratio is taken over this speed: a
/// stopped wheel's ratio stays finite.
const SLIP_SPEED_FLOOR_MPS: f64 = 1.0;
/// A brake's torque is full above this wheel spin (rad/s) and falls linearly to 0 below it
/// (Coulomb friction made continuous), so a locked wheel holds still instead of reversing.
const BRAKE_LOCK_RADPS: f64 = 0.5;
/// Passes at most of the longitudinal acceleration's fixed point, and when it has converged.
const AX_PASSES: usize = 8;
const AX_TOL_MPS2: f64 = 1e-10;

/// The pitch model of one vehicle.
pub struct Pitch6dof {
    vehicle: Vehicle,
    terms: VehicleTerms,
    p: PitchTerms,
}

/// The vehicle's terms of the pitch and wheel equations.
#[derive(Clone, Copy, Debug)]
struct PitchTerms {
    a: f64,
    b: f64,
    wheelbase_m: f64,
    /// sprung mass times its centre-of-gravity height, kg m
    ms_hs: f64,
    /// the unsprung masses times their height, kg m
    mu_hu: f64,
    inv_ms: f64,
    inv_iyy: f64,
    k: [f64; 2],
    c: [f64; 2],
    anti_dive: f64,
    anti_squat: f64,
    rigid: bool,
    static_wheel_n: [f64; 4],
}

impl Pitch6dof {
    pub fn new(v: &Vehicle) -> Pitch6dof {
        let p = &v.pitch;
        let ms = v.sprung_mass_kg();
        let (wf, wr) = v.static_axle_loads_n();
        Pitch6dof {
            vehicle: v.clone(),
            terms: VehicleTerms::of(v),
            p: PitchTerms {
                a: v.a_m,
                b: v.b_m,
                wheelbase_m: v.wheelbase_m(),
                ms_hs: ms * v.sprung_cg_height_m(),
                mu_hu: (v.unsprung_mass_front_kg + v.unsprung_mass_rear_kg)
                    * v.unsprung_cg_height_m,
                inv_ms: 1.0 / ms,
                inv_iyy: 1.0 / p.iyy_kgm2,
                k: p.ride_rate_n_per_m,
                c: p.ride_damping_ns_per_m,
                anti_dive: p.anti_dive,
                anti_squat: p.anti_squat,
                rigid: p.rigid,
                static_wheel_n: [0.5 * wf, 0.5 * wf, 0.5 * wr, 0.5 * wr],
            },
        }
    }

    /// The model with no longitudinal load transfer at all: the 4DOF model's loads with the
    /// 6DOF's states, for the check that the rest of the model is the 4DOF's.
    #[cfg(test)]
    fn without_longitudinal_transfer(v: &Vehicle) -> Pitch6dof {
        let mut m = Pitch6dof::new(v);
        m.p.ms_hs = 0.0;
        m.p.mu_hu = 0.0;
        m
    }

    /// Each wheel's slip ratio (R omega - u) / u, u the speed of its centre along the wheel.
    fn slip_ratios(&self, x: &State, body: &BodyState, steer_rad: f64) -> [f64; 4] {
        let v = &self.vehicle;
        let steer = [
            m::sin_cos(steer_rad + v.roll_steer[0] * body.roll_rad),
            m::sin_cos(v.roll_steer[1] * body.roll_rad),
        ];
        std::array::from_fn(|i| {
            let (px, py) = self.terms.wheel_pos_m[i];
            let (s, c) = steer[i / 2];
            let along = (body.u_mps - body.yaw_rate_radps * py) * c
                + (body.v_mps + body.yaw_rate_radps * px) * s;
            (v.wheel_radius_m * x[IOMEGA + i] - along) / along.abs().max(SLIP_SPEED_FLOOR_MPS)
        })
    }
}

/// The tyre's longitudinal force per unit load at slip ratio `kappa`: mu tanh(C kappa / mu),
/// slope C at zero slip and mu at full slide (a locked wheel slides at the road's friction).
pub fn longitudinal_force_per_load(kappa: f64, slip_stiffness_per_load: f64, mu: f64) -> f64 {
    mu * (slip_stiffness_per_load * kappa / mu).tanh()
}

impl VehicleModel for Pitch6dof {
    fn derivatives(&self, x: &State, u: &Inputs, aux: Option<&mut Aux>) -> State {
        let v = &self.vehicle;
        let t = &self.p;
        let body = BodyState::from_vector(x);
        let (theta, q, z, w) = (x[ITHETA], x[IQ], x[IZ], x[IW]);
        // the suspension forces on the body, up, relative to the static ones
        let (f_f, f_r) = if t.rigid {
            (0.0, 0.0)
        } else {
            (
                -t.k[0] * (z - t.a * theta) - t.c[0] * (w - t.a * q),
                -t.k[1] * (z + t.b * theta) - t.c[1] * (w + t.b * q),
            )
        };
        let kappa = v
            .wheel_spin
            .as_ref()
            .map(|_| self.slip_ratios(x, &body, u.steer_rad));
        let fx_per_fz = match (&v.wheel_spin, kappa) {
            (Some(s), Some(k)) => Some(k.map(|k| {
                longitudinal_force_per_load(k, s.slip_stiffness_per_load, v.road_friction)
            })),
            _ => None,
        };
        // first guess of a_x: the longitudinal forces at the static loads, straight ahead
        let fx0: [f64; 4] = match fx_per_fz {
            Some(g) => std::array::from_fn(|i| g[i] * t.static_wheel_n[i]),
            None => std::array::from_fn(|i| u.drive_n[i] - u.brake_n[i]),
        };
        let mut ax = fx0.iter().sum::<f64>() * self.terms.inv_mass;
        let mut a = Aux::default();
        let mut dx = body;
        let mut anti = 0.0;
        for _ in 0..AX_PASSES {
            anti = if ax < 0.0 { t.anti_dive } else { t.anti_squat };
            // at once: the unsprung masses' transfer and the links' share of the sprung
            // mass's (all of it on a rigid body); the springs carry the rest through F_f, F_r
            let sprung_share = if t.rigid { 1.0 } else { anti };
            let to_front = -(t.mu_hu + sprung_share * t.ms_hs) * ax / t.wheelbase_m;
            let extra = Longitudinal {
                dfz_n: [
                    0.5 * (f_f + to_front),
                    0.5 * (f_f + to_front),
                    0.5 * (f_r - to_front),
                    0.5 * (f_r - to_front),
                ],
                fx_per_fz,
            };
            dx = roll_4dof_with(v, &self.terms, &body, u, Some(&extra), Some(&mut a));
            let ax_next = dx.u_mps - body.yaw_rate_radps * body.v_mps;
            let done = (ax_next - ax).abs() <= AX_TOL_MPS2;
            ax = ax_next;
            if done {
                break;
            }
        }
        let mut out = dx.to_vector();
        if !t.rigid {
            out[ITHETA] = q;
            out[IQ] = (-t.a * f_f + t.b * f_r - (1.0 - anti) * t.ms_hs * ax) * t.inv_iyy;
            out[IZ] = w;
            out[IW] = (f_f + f_r) * t.inv_ms;
        }
        if let (Some(s), Some(k)) = (&v.wheel_spin, kappa) {
            let r = v.wheel_radius_m;
            for i in 0..4 {
                let omega = x[IOMEGA + i];
                let lock = (omega / BRAKE_LOCK_RADPS).clamp(-1.0, 1.0);
                let torque = (u.drive_n[i] - u.brake_n[i] * lock) * r - a.fx_n[i] * r;
                out[IOMEGA + i] = torque / s.wheel_inertia_kgm2;
            }
            a.slip_ratio = k;
        }
        if let Some(aux) = aux {
            *aux = a;
        }
        out
    }
    fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }
    fn states(&self) -> StateSpan {
        let pitch = if self.p.rigid { 0 } else { 4 };
        match self.vehicle.wheel_spin {
            Some(_) => StateSpan {
                len: NX,
                moved: N_BODY + pitch + 4,
            },
            None => StateSpan {
                len: N_BODY + pitch,
                moved: N_BODY + pitch,
            },
        }
    }
    fn initial_state(&self, speed_mps: f64) -> State {
        let mut x = [0.0; NX];
        x[IU] = speed_mps;
        if self.vehicle.wheel_spin.is_some() {
            for i in 0..4 {
                x[IOMEGA + i] = speed_mps / self.vehicle.wheel_radius_m;
            }
        }
        x
    }
}

/// One mode of the body's heave and pitch on its springs, linearised.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    /// undamped natural frequency, Hz
    pub frequency_hz: f64,
    /// damping ratio (exact when the damping is proportional to the stiffness, else the
    /// modal projection's)
    pub damping_ratio: f64,
    /// the mode's pitch over heave at the centre of gravity, rad per m (0: pure heave)
    pub pitch_per_heave_rad_per_m: f64,
}

/// The heave and pitch modes of the sprung mass: K x = omega^2 M x with M = diag(m_s, Iyy),
/// K = [[k_f + k_r, b k_r - a k_f], [b k_r - a k_f, a^2 k_f + b^2 k_r]], slower first.
pub fn pitch_modes(v: &Vehicle) -> [Mode; 2] {
    let p = &v.pitch;
    let (a, b) = (v.a_m, v.b_m);
    let (ms, iyy) = (v.sprung_mass_kg(), p.iyy_kgm2);
    let matrix = |[f, r]: [f64; 2]| [f + r, b * r - a * f, a * a * f + b * b * r];
    let [kzz, kzt, ktt] = matrix(p.ride_rate_n_per_m);
    let [czz, czt, ctt] = matrix(p.ride_damping_ns_per_m);
    // det(K - l M) = 0: ms iyy l^2 - (kzz iyy + ktt ms) l + kzz ktt - kzt^2 = 0
    let (qa, qb, qc) = (ms * iyy, -(kzz * iyy + ktt * ms), kzz * ktt - kzt * kzt);
    let root = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
    let lambdas = [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)];
    lambdas.map(|l| {
        // the mode shape (1, s): (kzz - l ms) + kzt s = 0, or pure pitch if that has no heave
        let (hz, th) = if kzt.abs() > 0.0 {
            (1.0, -(kzz - l * ms) / kzt)
        } else if (kzz - l * ms).abs() <= (ktt - l * iyy).abs() {
            (1.0, 0.0)
        } else {
            (0.0, 1.0)
        };
        let modal_m = ms * hz * hz + iyy * th * th;
        let modal_c = czz * hz * hz + 2.0 * czt * hz * th + ctt * th * th;
        let omega = l.max(0.0).sqrt();
        Mode {
            frequency_hz: omega / std::f64::consts::TAU,
            damping_ratio: modal_c / (2.0 * omega * modal_m),
            pitch_per_heave_rad_per_m: if hz == 0.0 { f64::INFINITY } else { th / hz },
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    /// With no longitudinal load transfer, rigid in pitch and heave and without wheel spin, the
    /// 6DOF model is the 4DOF model: the same channels, bit for bit, on the Formula Student path
    /// and the Table 4.6 constant steer. (With the transfer, which a rigid body still has, the
    /// runs differ by what m a_x h / L does: tests/pitch_6dof.rs.)
    #[test]
    fn without_longitudinal_transfer_the_6dof_model_is_the_4dof_model() {
        static NO_TRANSFER: ModelSpec = ModelSpec {
            build: |v| Box::new(Pitch6dof::without_longitudinal_transfer(v)),
            ..SPEC
        };
        for preset in ["fs-table-5-1-45kmh-4dof", "carsimed-constant-steer-40kmh"] {
            let text = crate::presets::get("scenarios", preset).expect("preset");
            let four = Scenario::from_json(text, &[]).expect("scenario");
            let six_args = [
                "model=6dof".to_string(),
                "vehicle.suspension.rigid_pitch=true".into(),
            ];
            let mut six = Scenario::from_json(text, &six_args).expect("6dof scenario");
            six.model = &NO_TRANSFER;
            let clock = || 0.0;
            let a = crate::run::run(&four, &clock);
            let b = crate::run::run(&six, &clock);
            for name in &a.columns.names {
                let (ca, cb) = (a.columns.get(name).unwrap(), b.columns.get(name).unwrap());
                assert_eq!(ca, cb, "{preset}: channel {name}");
            }
        }
    }
}
