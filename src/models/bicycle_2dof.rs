//! The two-degree-of-freedom bicycle model: lateral velocity V and yaw rate r at constant
//! speed U (thesis 3.17-3.20 / appendix C4, with cos(delta) on the front force in both
//! equations). Its wheel loads never change, so its tyre tables are reduced to them once.

use super::*;
use crate::tyre::{Axle, Tyre};

pub const SPEC: ModelSpec = ModelSpec {
    name: "2dof",
    label: "2DOF bicycle",
    caps: Capabilities {
        roll: false,
        speed: false,
        wheels: false,
        pitch: false,
    },
    build: |v| Box::new(Bicycle2dof::new(v)),
};

/// The bicycle model of one vehicle.
pub struct Bicycle2dof {
    vehicle: Vehicle,
    terms: VehicleTerms,
}

impl Bicycle2dof {
    pub fn new(v: &Vehicle) -> Bicycle2dof {
        let (wf, wr) = v.static_axle_loads_n();
        let vehicle = Vehicle {
            tyre: v.tyre.at_fixed_loads(wf / 2.0, wr / 2.0),
            ..v.clone()
        };
        let terms = VehicleTerms::of(&vehicle);
        Bicycle2dof { vehicle, terms }
    }
}

impl VehicleModel for Bicycle2dof {
    fn derivatives(&self, x: &State, u: &Inputs, aux: Option<&mut Aux>) -> State {
        bicycle_2dof(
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

/// The model's right-hand side, with the vehicle's terms given. (Not inlined into
/// `derivatives`, which then grew too large to be inlined into the solver's stages: +1 %
/// instructions per 4DOF run.)
#[inline(never)]
fn bicycle_2dof(
    v: &Vehicle,
    k: &VehicleTerms,
    x: &BodyState,
    u: &Inputs,
    aux: Option<&mut Aux>,
) -> BodyState {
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
    x: &BodyState,
    u: &Inputs,
    aux: Option<&mut Aux>,
) -> BodyState {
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
    x: &BodyState,
    u: &Inputs,
    aux: Option<&mut Aux>,
    forces: impl FnOnce(&BodyState, f64) -> (f64, f64, bool, f64, (f64, f64)),
) -> BodyState {
    // the divisions by the mass and the inertia as products with their reciprocals
    let (inv_mass, inv_izz) = (k.inv_mass, k.inv_izz);
    let (ff, fr, clamped, mz_tyres, (fz_f, fz_r)) = forces(x, u.steer_rad);
    let fxf = u.drive_n[FL] + u.drive_n[FR] - u.brake_n[FL] - u.brake_n[FR];
    let (sd, cd) = u.steer_sin_cos_plus(0.0);
    let mut dx = kinematics(x, u);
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
    dx.v_mps = lat_of(ff, fr, rest_lat * inv_mass - x.yaw_rate_radps * x.u_mps);
    dx.yaw_rate_radps = ff * (v.a_m * two_cd * inv_izz)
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
            ..Aux::default()
        };
    }
    dx
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A front-wheel force F along the steered wheels adds F sin(delta) to the lateral force
    /// and a F sin(delta) to the yaw moment (3.19, and 3.28's bicycle terms); a rear force
    /// adds nothing (the 2DOF car's rear wheels point straight ahead and its speed is held).
    #[test]
    fn front_longitudinal_forces_act_through_the_steer() {
        let text = crate::presets::get("vehicles", "handsim-default").unwrap();
        let sc = crate::scenario::Scenario::from_value(serde_json::json!({
            "model": "2dof", "speed_kmh": 40, "duration_s": 1,
            "vehicle": serde_json::from_str::<serde_json::Value>(text).unwrap(),
            "manoeuvre": {"kind": "constant_steer", "steer_deg": 2}
        }))
        .unwrap();
        let v = &sc.vehicle;
        let x = body_vector([0.0, 0.0, 0.1, 11.0, 0.2, 0.15, 0.0, 0.0]);
        let delta = 0.05;
        let at = |drive: [f64; 4], brake: [f64; 4]| {
            let u = Inputs {
                steer_rad: delta,
                drive_n: drive,
                brake_n: brake,
                ..Default::default()
            };
            derivatives("2dof", v, &x, &u, None)
        };
        let none = at([0.0; 4], [0.0; 4]);
        let front = at([300.0, 300.0, 0.0, 0.0], [0.0, 100.0, 0.0, 0.0]);
        let f = 500.0 * delta.sin();
        let near = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + b.abs());
        assert!(
            near(front[IV] - none[IV], f / v.mass_kg),
            "{}",
            front[IV] - none[IV]
        );
        assert!(
            near(front[IR] - none[IR], v.a_m * f / v.izz_kgm2),
            "{}",
            front[IR] - none[IR]
        );
        // the lateral acceleration it reports is V' + r U, with the force in it
        let mut aux = Aux::default();
        let u = Inputs {
            steer_rad: delta,
            drive_n: [300.0, 300.0, 0.0, 0.0],
            brake_n: [0.0, 100.0, 0.0, 0.0],
            ..Default::default()
        };
        derivatives("2dof", v, &x, &u, Some(&mut aux));
        assert!(
            near(aux.lat_acc_mps2, front[IV] + x[IR] * x[IU]),
            "{}",
            aux.lat_acc_mps2
        );
        let rear = at([0.0, 0.0, 400.0, 400.0], [0.0, 0.0, 50.0, 0.0]);
        assert_eq!(
            (rear[IV], rear[IR], rear[IU]),
            (none[IV], none[IR], none[IU])
        );
    }
}
