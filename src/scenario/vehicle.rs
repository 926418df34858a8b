//! `vehicle`, `vehicle.tyre` and `vehicle.suspension`: the car's parameters, checked and turned
//! into SI `Vehicle` values.

use super::reader::{short, Obj, Reader};
use crate::presets;
use crate::tyre::{MagicFormula, Tyre, TyreTable, TyreTableFile, G_MPS2};
use crate::vehicle::{
    axle_roll, rocker_n_phi_m, AxleRoll, DriveModel, PitchSuspension, RearRollLaw, Vehicle,
    WheelSpin,
};
use serde_json::Value;

/// The table at `v` (a preset name or an object), its forces and moments times `scale`.
fn tyre_table(r: &mut Reader, v: &Value, key: &str, odd: bool, scale: f64) -> Option<TyreTable> {
    let value = match v {
        Value::String(name) => match presets::get("tyres", name) {
            Some(text) => match serde_json::from_str::<Value>(text) {
                Ok(v) => v,
                Err(e) => {
                    r.bad(format!("tyre preset {name}: {e}"));
                    return None;
                }
            },
            None => {
                r.bad(format!(
                    "{key}: no tyre table named \"{name}\" (presets: {})",
                    presets::names("tyres").join(", ")
                ));
                return None;
            }
        },
        Value::Object(_) => v.clone(),
        _ => {
            r.bad(format!(
                "{key} must be a preset name or a table object, got {}",
                short(v)
            ));
            return None;
        }
    };
    let mut file: TyreTableFile = match super::from_value(value, key) {
        Ok(f) => f,
        Err(e) => {
            r.bad(e.0);
            return None;
        }
    };
    if scale != 1.0 {
        let times = |rows: &mut Vec<Vec<f64>>| rows.iter_mut().flatten().for_each(|x| *x *= scale);
        times(&mut file.values);
        if let Some(m) = file.aligning_moment_nm.as_mut() {
            times(m);
        }
    }
    match TyreTable::from_file(&file, odd) {
        Ok(t) => Some(t),
        Err(e) => {
            r.bad(format!("{key}: {e}"));
            None
        }
    }
}

fn build_tyre(r: &mut Reader, t: &Obj) -> Option<Tyre> {
    // keys of another tyre kind are ignored: `--set vehicle.tyre.kind=linear` on a table tyre
    // leaves its table name in the object
    r.unknown_keys(t, |_| Ok(()));
    let kind = r.choice(t, "kind")?;
    if r.flag(t, "aligning_moment") == Some(true) && kind != "table" {
        r.bad(format!(
            "vehicle.tyre.aligning_moment needs a table tyre with aligning moments, got kind \"{kind}\""
        ));
        return None;
    }
    match kind {
        "linear" => {
            let why = "for a linear tyre";
            let f = r.num_required(t, "cornering_stiffness_front_n_per_rad", why);
            let rr = r.num_required(t, "cornering_stiffness_rear_n_per_rad", why);
            Some(Tyre::Linear {
                front_n_per_rad: f?,
                rear_n_per_rad: rr?,
            })
        }
        "table" => {
            let odd = r.choice(t, "symmetry")? == "odd";
            let Some(v) = t.get("table") else {
                r.bad("vehicle.tyre.table is required for a table tyre");
                return None;
            };
            let (scale_f, scale_r) = (r.num(t, "scale_front")?, r.num(t, "scale_rear")?);
            let front = tyre_table(r, v, "vehicle.tyre.table", odd, scale_f);
            let rear = match t.get("table_rear") {
                Some(v) => tyre_table(r, v, "vehicle.tyre.table_rear", odd, scale_r),
                None if scale_r == scale_f => front.clone(),
                None => tyre_table(r, v, "vehicle.tyre.table", odd, scale_r),
            };
            let (mut front, mut rear) = (front?, rear?);
            if r.flag(t, "aligning_moment")? {
                if front.moment.is_none() || rear.moment.is_none() {
                    r.bad("vehicle.tyre.aligning_moment needs a table with aligning_moment_nm (the dunlop-d8 preset has one), got a table without");
                    return None;
                }
            } else {
                front.moment = None;
                rear.moment = None;
            }
            Some(Tyre::Table { front, rear })
        }
        "magic_formula" => {
            let Some(map) = r.object(t, "magic_formula") else {
                if !t.has("magic_formula") {
                    r.bad("vehicle.tyre.magic_formula {b, c, mu, e, fz_nominal_n} is required");
                }
                return None;
            };
            let m = Obj {
                shown: "vehicle.tyre.magic_formula",
                schema: "vehicle.tyre.magic_formula",
                map,
            };
            r.unknown_keys(&m, |_| Ok(()));
            let (b, c, mu, e) = (
                r.num(&m, "b"),
                r.num(&m, "c"),
                r.num(&m, "mu"),
                r.num(&m, "e"),
            );
            let (ls, fz) = (r.num(&m, "load_sensitivity"), r.num(&m, "fz_nominal_n"));
            Some(Tyre::Magic(MagicFormula {
                b: b?,
                c: c?,
                mu: mu?,
                e: e?,
                load_sensitivity: ls?,
                fz_nominal_n: fz?,
            }))
        }
        _ => unreachable!("options of vehicle.tyre.kind"),
    }
}

/// What `vehicle.suspension` gives: roll stiffness and damping per axle, the rear roll law,
/// and the vertical rates of the same springs and dampers (the 6DOF model's default ride rates).
struct Suspension {
    front: AxleRoll,
    rear: AxleRoll,
    law: RearRollLaw,
    /// the springs' and dampers' vertical rates per axle (N/m, N s/m): a roll coefficient c
    /// turns a spring rate k into the roll stiffness c k, which a vertical axle rate K gives
    /// as K t^2 / 4 (eq. 6.5 with both springs at the wheels), so K = 4 c k / t^2
    ride_rate_n_per_m: [f64; 2],
    ride_damping_ns_per_m: [f64; 2],
}

/// `Suspension` from `vehicle.suspension`.
fn build_suspension(r: &mut Reader, s: &Obj, track_m: (f64, f64)) -> Option<Suspension> {
    r.unknown_keys(s, |_| Ok(()));
    let n = |r: &mut Reader, name: &str| r.num(s, name);
    let (kf, kr) = (
        n(r, "spring_rate_front_n_per_m"),
        n(r, "spring_rate_rear_n_per_m"),
    );
    let (cf, cr) = (
        n(r, "damper_rate_front_ns_per_m"),
        n(r, "damper_rate_rear_ns_per_m"),
    );
    let (arbf, arbr) = (
        n(r, "anti_roll_bar_front_nm_per_rad"),
        n(r, "anti_roll_bar_rear_nm_per_rad"),
    );
    let coef_f = if s.has("roll_coefficient_front_m2") {
        n(r, "roll_coefficient_front_m2")
    } else {
        Some(track_m.0 * track_m.0 / 2.0)
    };
    let coef_r = if s.has("roll_coefficient_rear_m2") {
        n(r, "roll_coefficient_rear_m2")
    } else {
        Some(track_m.1 * track_m.1 / 2.0)
    };
    let aux = n(r, "aux_damper_rate_ns_per_m");
    let n_phi = match (s.has("aux_n_phi_m"), s.has("rocker")) {
        (true, true) => {
            r.bad("vehicle.suspension: give aux_n_phi_m or rocker, not both");
            None
        }
        (true, false) => n(r, "aux_n_phi_m"),
        (false, _) => r.choice(s, "rocker").and_then(rocker_n_phi_m),
    };
    let overrides = [
        "roll_stiffness_front_nm_per_rad",
        "roll_stiffness_rear_nm_per_rad",
        "roll_damping_front_nms_per_rad",
        "roll_damping_rear_nms_per_rad",
    ]
    .map(|k| if s.has(k) { Some(n(r, k)) } else { None });
    let law = r.choice(s, "rear_roll_law");
    let (kf, kr, cf, cr, arbf, arbr) = (kf?, kr?, cf?, cr?, arbf?, arbr?);
    let (coef_f, coef_r, aux, n_phi, law) = (coef_f?, coef_r?, aux?, n_phi?, law?);
    let mut front = axle_roll(kf, cf, coef_f, arbf, 0.0, 0.0);
    // the auxiliary damper of the rear load-transfer mechanism: C = 2 n_phi^2 * C_aux (Table 6.1)
    let mut rear = axle_roll(kr, cr, coef_r, arbr, aux, 2.0 * n_phi * n_phi);
    let [ksf, ksr, cdf, cdr] = overrides;
    if let Some(v) = ksf {
        front.stiffness_nm_per_rad = v?;
    }
    if let Some(v) = ksr {
        rear.stiffness_nm_per_rad = v?;
    }
    if let Some(v) = cdf {
        front.damping_nms_per_rad = v?;
    }
    if let Some(v) = cdr {
        rear.damping_nms_per_rad = v?;
    }
    let law = match law {
        "ch4.3" => {
            if ksr.is_some() || cdr.is_some() {
                r.bad("vehicle.suspension.rear_roll_law \"ch4.3\" derives the rear roll stiffness and damping from the roll angle; drop roll_stiffness_rear_nm_per_rad / roll_damping_rear_nms_per_rad");
                return None;
            }
            // zero at zero roll: the static checks see the front axle alone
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
        _ => RearRollLaw::Constant,
    };
    // the springs' share of the roll stiffness (the bar's is roll only; the ch. 4.3 rear and
    // the auxiliary damper act only as the body rolls)
    let (springs_r, dampers_r) = match law {
        RearRollLaw::Ch43 { .. } => (coef_r * kr, coef_r * cr),
        RearRollLaw::Constant => (
            rear.stiffness_nm_per_rad - arbr,
            rear.damping_nms_per_rad - 2.0 * n_phi * n_phi * aux,
        ),
    };
    let vertical = |roll: f64, t: f64| (4.0 * roll / (t * t)).max(0.0);
    Some(Suspension {
        ride_rate_n_per_m: [
            vertical(front.stiffness_nm_per_rad - arbf, track_m.0),
            vertical(springs_r, track_m.1),
        ],
        ride_damping_ns_per_m: [
            vertical(front.damping_nms_per_rad, track_m.0),
            vertical(dampers_r, track_m.1),
        ],
        front,
        rear,
        law,
    })
}

/// The vehicle object (a preset name already replaced by its object).
pub(super) fn build_vehicle(r: &mut Reader, v: &Obj) -> Option<Vehicle> {
    r.unknown_keys(v, |_| Ok(()));
    let four = r.rolls;
    let num = |r: &mut Reader, name: &str| r.num(v, name);
    let mass_kg = num(r, "mass_kg");
    let izz = num(r, "izz_kgm2");
    let ixx = num(r, "ixx_kgm2");
    let (a_m, b_m) = (num(r, "a_m"), num(r, "b_m"));
    if let (Some(a), Some(b)) = (a_m, b_m) {
        if !(a + b > 0.0) {
            r.bad(format!(
                "vehicle.a_m + vehicle.b_m (wheelbase) must be > 0, got {}",
                a + b
            ));
        }
    }
    let (tf, tr) = (num(r, "track_front_m"), num(r, "track_rear_m"));
    let hcg = num(r, "cg_height_m");
    if four && hcg == Some(0.0) {
        r.bad("vehicle.cg_height_m must be > 0 for the 4dof model, got 0");
    }
    let (rcf, rcr) = (num(r, "roll_centre_front_m"), num(r, "roll_centre_rear_m"));
    let (muf, mur) = (
        num(r, "unsprung_mass_front_kg"),
        num(r, "unsprung_mass_rear_kg"),
    );
    if let (Some(f), Some(rr), Some(m)) = (muf, mur, mass_kg) {
        if f + rr >= m {
            r.bad(format!("vehicle.unsprung_mass_front_kg + unsprung_mass_rear_kg must be < mass_kg ({m}), got {}", f + rr));
        }
    }
    let hu = num(r, "unsprung_cg_height_m");
    let ratio = num(r, "steering_ratio");
    let tyre = match r.object(v, "tyre") {
        Some(map) => build_tyre(
            r,
            &Obj {
                shown: "vehicle.tyre",
                schema: "vehicle.tyre",
                map,
            },
        ),
        None => {
            if !v.has("tyre") {
                r.bad("vehicle.tyre is required");
            }
            None
        }
    };
    let empty = serde_json::Map::new();
    let sus_map = r.object(v, "suspension").unwrap_or(&empty);
    let sus = Obj {
        shown: "vehicle.suspension",
        schema: "vehicle.suspension",
        map: sus_map,
    };
    let roll = build_suspension(r, &sus, (tf.unwrap_or(1.0), tr.unwrap_or(1.0)));
    let drive = match r.choice(v, "drive") {
        Some("gain") => r
            .num_required(v, "drive_gain_nm", "when vehicle.drive is \"gain\"")
            .map(|g| DriveModel::Gain { drive_gain_nm: g }),
        Some(_) => Some(DriveModel::TractionLimit),
        None => None,
    };
    let pair = |r: &mut Reader, o: &Obj, front: &str, rear: &str| {
        let f = r.num(o, front);
        let b = r.num(o, rear);
        Some([f?, b?])
    };
    let roll_steer = pair(r, &sus, "roll_steer_front", "roll_steer_rear");
    let camber_with_roll = pair(r, &sus, "camber_with_roll_front", "camber_with_roll_rear");
    let tyre_obj = Obj {
        shown: "vehicle.tyre",
        schema: "vehicle.tyre",
        map: v.get("tyre").and_then(Value::as_object).unwrap_or(&empty),
    };
    let camber_stiffness = pair(
        r,
        &tyre_obj,
        "camber_stiffness_front_n_per_rad",
        "camber_stiffness_rear_n_per_rad",
    );
    let wheel_radius_m = num(r, "wheel_radius_m");
    let brake_gain = num(r, "brake_gain_nm_per_mpa");
    let balance = num(r, "brake_balance_front");
    let max_p = num(r, "max_brake_pressure_mpa");
    let mu = num(r, "road_friction");
    let fr = num(r, "rolling_resistance_coeff");
    let cda = num(r, "drag_area_m2");
    let ellipse = r.flag(v, "friction_ellipse");
    let pitch = build_pitch(r, v, &sus, izz, ixx, roll.as_ref());
    let wheel_spin = build_wheel_spin(r, v, &tyre_obj, mass_kg, (muf, mur), wheel_radius_m);
    let Suspension {
        front: roll_front,
        rear: roll_rear,
        law: rear_roll_law,
        ..
    } = roll?;
    let v = Vehicle {
        mass_kg: mass_kg?,
        izz_kgm2: izz?,
        ixx_kgm2: ixx?,
        a_m: a_m?,
        b_m: b_m?,
        track_front_m: tf?,
        track_rear_m: tr?,
        cg_height_m: hcg?,
        roll_centre_front_m: rcf?,
        roll_centre_rear_m: rcr?,
        unsprung_mass_front_kg: muf?,
        unsprung_mass_rear_kg: mur?,
        unsprung_cg_height_m: hu?,
        steering_ratio: ratio?,
        tyre: tyre?,
        roll_front,
        roll_rear,
        rear_roll_law,
        wheel_radius_m: wheel_radius_m?,
        brake_gain_nm_per_pa: brake_gain? * 1e-6,
        brake_balance_front: balance?,
        max_brake_pressure_pa: max_p? * 1e6,
        drive: drive?,
        road_friction: mu?,
        rolling_resistance_coeff: fr?,
        drag_area_m2: cda?,
        friction_ellipse: ellipse?,
        roll_steer: roll_steer?,
        camber_with_roll: camber_with_roll?,
        camber_stiffness_n_per_rad: camber_stiffness?,
        pitch: pitch?,
        wheel_spin: wheel_spin?,
    };
    if four {
        let d = v.roll_arm_m();
        let ms = v.sprung_mass_kg();
        let k = v.roll_stiffness_total_nm_per_rad();
        if k <= ms * G_MPS2 * d {
            r.bad(format!(
                "vehicle roll stiffness ({k:.0} N m/rad, from vehicle.suspension) must exceed m_s g d = {:.0} N m/rad or the body rolls over; give spring rates or roll_stiffness_*_nm_per_rad",
                ms * G_MPS2 * d
            ));
        }
        if v.roll_damping_total_nms_per_rad() <= 0.0 {
            r.bad("vehicle roll damping must be > 0 for the 4dof model: give vehicle.suspension.damper_rate_*_ns_per_m or roll_damping_*_nms_per_rad");
        }
    }
    Some(v)
}

/// The 6DOF model's pitch and heave suspension: the keys given, else the springs' and
/// dampers' vertical rates and a pitch inertia of Izz - Ixx.
fn build_pitch(
    r: &mut Reader,
    v: &Obj,
    sus: &Obj,
    izz: Option<f64>,
    ixx: Option<f64>,
    derived: Option<&Suspension>,
) -> Option<PitchSuspension> {
    let given = |r: &mut Reader, o: &Obj, name: &str, derived: Option<f64>| {
        if o.has(name) {
            r.num(o, name)
        } else {
            derived
        }
    };
    // a flat body's perpendicular-axis relation Izz = Ixx + Iyy; at least Izz / 2, as Ixx is
    // the sprung mass's alone and the 2DOF presets leave it at 1
    let iyy = given(
        r,
        v,
        "iyy_kgm2",
        izz.zip(ixx).map(|(z, x)| (z - x).max(0.5 * z)),
    );
    let rate = |i: usize| derived.map(|d| d.ride_rate_n_per_m[i]);
    let damping = |i: usize| derived.map(|d| d.ride_damping_ns_per_m[i]);
    let kf = given(r, sus, "ride_rate_front_n_per_m", rate(0));
    let kr = given(r, sus, "ride_rate_rear_n_per_m", rate(1));
    let cf = given(r, sus, "ride_damping_front_ns_per_m", damping(0));
    let cr = given(r, sus, "ride_damping_rear_ns_per_m", damping(1));
    let anti_dive = r.num(sus, "anti_dive");
    let anti_squat = r.num(sus, "anti_squat");
    let rigid = r.flag(sus, "rigid_pitch");
    let p = PitchSuspension {
        iyy_kgm2: iyy?,
        ride_rate_n_per_m: [kf?, kr?],
        ride_damping_ns_per_m: [cf?, cr?],
        anti_dive: anti_dive?,
        anti_squat: anti_squat?,
        rigid: rigid?,
    };
    if r.pitches && !p.rigid {
        for (i, axle) in ["front", "rear"].iter().enumerate() {
            if !(p.ride_rate_n_per_m[i] > 0.0) {
                r.bad(format!("the 6dof model needs a {axle} ride rate > 0, got {} N/m from the {axle} springs: give vehicle.suspension.spring_rate_{axle}_n_per_m or ride_rate_{axle}_n_per_m, or set rigid_pitch", p.ride_rate_n_per_m[i]));
            }
        }
    }
    Some(p)
}

/// Wheel spin, if `vehicle.wheel_spin` is on: each wheel a disc of its corner's unsprung mass
/// unless `wheel_inertia_kgm2` is given.
fn build_wheel_spin(
    r: &mut Reader,
    v: &Obj,
    tyre: &Obj,
    mass_kg: Option<f64>,
    (muf, mur): (Option<f64>, Option<f64>),
    radius_m: Option<f64>,
) -> Option<Option<WheelSpin>> {
    let on = r.flag(v, "wheel_spin")?;
    let stiffness = r.num(tyre, "longitudinal_slip_stiffness");
    let inertia = if v.has("wheel_inertia_kgm2") {
        r.num(v, "wheel_inertia_kgm2")
    } else {
        // a corner's unsprung mass (a tenth of a quarter of the car if none is given) as a
        // disc of the wheel's radius
        let corner = match (muf, mur, mass_kg) {
            (Some(f), Some(b), _) if f + b > 0.0 => Some((f + b) / 4.0),
            (_, _, Some(m)) => Some(m / 40.0),
            _ => None,
        };
        corner.zip(radius_m).map(|(c, rw)| 0.5 * c * rw * rw)
    };
    if !on {
        return Some(None);
    }
    Some(Some(WheelSpin {
        wheel_inertia_kgm2: inertia?,
        slip_stiffness_per_load: stiffness?,
    }))
}
