//! The dynamics against results we did not write: the linear bicycle's closed-form steady
//! state and the eigenvalues of its system matrix (nalgebra), symmetry, limits and load sums.
use handsim_core::models::*;
use handsim_core::run::run;
use handsim_core::scenario::Scenario;
use handsim_core::vehicle::RearRollLaw;
use nalgebra::{Matrix2, Vector2};
use serde_json::json;

/// The Table 4.6 car's 3 deg constant-steer preset (the embedded preset, as the CLI reads it).
fn carsimed() -> &'static str {
    handsim_core::presets::get("scenarios", "carsimed-constant-steer-40kmh").unwrap()
}

fn clock() -> f64 {
    0.0
}

/// Uniform numbers in [lo, hi) from a fixed seed (a 64-bit LCG).
fn uniform(mut seed: u64) -> impl FnMut(f64, f64) -> f64 {
    move |lo, hi| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
    }
}

#[allow(clippy::too_many_arguments)]
fn bicycle(
    m: f64,
    izz: f64,
    a: f64,
    b: f64,
    cf: f64,
    cr: f64,
    u_kmh: f64,
    steer_deg: f64,
    duration: f64,
) -> serde_json::Value {
    json!({
        "model": "2dof", "speed_kmh": u_kmh, "duration_s": duration,
        "solver": {"method": "accurate"},
        "vehicle": {"mass_kg": m, "izz_kgm2": izz, "a_m": a, "b_m": b, "steering_ratio": 16,
            "tyre": {"kind": "linear", "cornering_stiffness_front_n_per_rad": cf, "cornering_stiffness_rear_n_per_rad": cr}},
        "manoeuvre": {"kind": "constant_steer", "steer_deg": steer_deg}
    })
}

// (m, Izz, a, b, Cf, Cr, speed km/h): understeering, neutral and an oversteering car below its
// critical speed
const CARS: &[(f64, f64, f64, f64, f64, f64, f64)] = &[
    (1200.0, 1728.0, 1.1, 1.2, 74000.0, 69000.0, 60.0),
    (1700.0, 3136.0, 1.112, 1.588, 80000.0, 90000.0, 80.0),
    (300.0, 200.0, 0.821, 0.821, 40000.0, 40000.0, 45.0),
    (1500.0, 2500.0, 1.4, 1.1, 70000.0, 50000.0, 50.0), // oversteer: a Cf > b Cr
];

#[test]
fn steady_state_matches_closed_form() {
    for &(m, izz, a, b, cf, cr, v) in CARS {
        let sc = Scenario::from_value(bicycle(m, izz, a, b, cf, cr, v, 1.5, 30.0)).unwrap();
        let out = run(&sc, &clock);
        let u = v / 3.6;
        let l = a + b;
        let k = m / l * (b / cf - a / cr); // rad per m/s^2
        let delta = 1.5f64.to_radians();
        let r_ss = u * delta / (l + k * u * u);
        // sideslip at the CG: beta = (b/L - m a U^2/(L^2 Cr)) / (1 + K U^2/L) * delta
        let beta_ss = (b / l - m * a * u * u / (l * l * cr)) / (1.0 + k * u * u / l) * delta;
        let r = out
            .columns
            .get("yaw_rate_degps")
            .unwrap()
            .last()
            .unwrap()
            .to_radians();
        let vy = *out.columns.get("lat_vel_mps").unwrap().last().unwrap();
        assert!(
            (r - r_ss).abs() / r_ss.abs() < 1e-3,
            "car {m}: r {r} vs {r_ss}"
        );
        assert!(
            (vy / u - beta_ss).abs() / beta_ss.abs().max(1e-6) < 1e-3,
            "car {m}: beta {} vs {beta_ss}",
            vy / u
        );
        let k_sum = out.summary.understeer_gradient_linear_deg_per_g;
        assert!((k_sum - k.to_degrees() * 9.81).abs() < 1e-9);
    }
}

#[test]
fn transient_matches_eigenvalues() {
    // the yaw-rate step response of a linear 2x2 system: x(t) = x_ss + sum c_i v_i exp(l_i t);
    // compare the simulated r(t) with the modal solution built from nalgebra's eigen-decomposition
    for &(m, izz, a, b, cf, cr, v) in CARS {
        let u = v / 3.6;
        let delta = 1.5f64.to_radians();
        // x = [V, r]: C4 with cos(delta) on the front force (constant delta)
        let cd = delta.cos();
        let am = Matrix2::new(
            -(cf * cd + cr) / (m * u),
            -(a * cf * cd - b * cr) / (m * u) - u,
            -(a * cf * cd - b * cr) / (izz * u),
            -(a * a * cf * cd + b * b * cr) / (izz * u),
        );
        let bv = Vector2::new(cf * delta * cd / m, a * cf * delta * cd / izz);
        let x_ss = -am.try_inverse().unwrap() * bv;
        let eig = am.complex_eigenvalues();
        // solve by the matrix exponential through the 2x2 Cayley-Hamilton formula (exact)
        let expm = |t: f64| -> Matrix2<f64> {
            let (l1, l2) = (eig[0], eig[1]);
            let i2 = Matrix2::identity();
            if (l1 - l2).norm() < 1e-12 {
                let l = l1.re;
                (l * t).exp() * (i2 + (am - i2 * l) * t)
            } else if l1.im.abs() > 1e-12 {
                let (s, w) = (l1.re, l1.im.abs());
                (s * t).exp() * (i2 * (w * t).cos() + (am - i2 * s) * ((w * t).sin() / w))
            } else {
                let (l1, l2) = (l1.re, l2.re);
                ((am - i2 * l2) * (l1 * t).exp() - (am - i2 * l1) * (l2 * t).exp()) / (l1 - l2)
            }
        };
        let sc = Scenario::from_value(bicycle(m, izz, a, b, cf, cr, v, 1.5, 3.0)).unwrap();
        let out = run(&sc, &clock);
        let t = out.columns.get("t_s").unwrap();
        let r = out.columns.get("yaw_rate_degps").unwrap();
        let mut worst: f64 = 0.0;
        for i in (0..t.len()).step_by(7) {
            let x = x_ss - expm(t[i]) * x_ss;
            worst = worst.max((r[i].to_radians() - x[1]).abs() / x_ss[1].abs());
        }
        assert!(worst < 1e-3, "car {m}: worst {worst}");
        // eigenvalues have negative real parts (stable) for every car here
        assert!(eig.iter().all(|l| l.re < 0.0));
    }
}

#[test]
fn left_and_right_steer_mirror_exactly() {
    for model in ["2dof", "4dof"] {
        let base = |s: f64| {
            let text = carsimed();
            Scenario::from_json(
                text,
                &[format!("model={model}"), format!("manoeuvre.steer_deg={s}")],
            )
            .unwrap()
        };
        let l = run(&base(3.0), &clock);
        let r = run(&base(-3.0), &clock);
        for ch in ["y_m", "yaw_rate_degps", "lat_acc_mps2", "sideslip_deg"] {
            let (a, b) = (l.columns.get(ch).unwrap(), r.columns.get(ch).unwrap());
            assert!(a.iter().zip(b).all(|(x, y)| *x == -*y), "{model} {ch}");
        }
        let (a, b) = (l.columns.get("x_m").unwrap(), r.columns.get("x_m").unwrap());
        assert_eq!(a, b);
    }
}

#[test]
fn zero_steer_drives_straight() {
    for model in ["2dof", "4dof"] {
        let text = carsimed();
        let sc = Scenario::from_json(
            text,
            &[format!("model={model}"), "manoeuvre.steer_deg=0".into()],
        )
        .unwrap();
        let o = run(&sc, &clock);
        assert!(o.columns.get("y_m").unwrap().iter().all(|y| *y == 0.0));
        let x = *o.columns.get("x_m").unwrap().last().unwrap();
        assert!((x - 40.0 / 3.6 * 4.0).abs() < 1e-9, "{x}");
        let d = *o
            .columns
            .get("distance_travelled_m")
            .unwrap()
            .last()
            .unwrap();
        assert!((d - 40.0 / 3.6 * 4.0).abs() < 1e-9, "{d}");
    }
}

/// On a turn the distance travelled is the integral of the speed over ground, hypot(U, V): the
/// channel sums chords, short of the arcs by θ²/24 per step (θ = r dt, about 1e-3 rad here),
/// and the trapezoid rule below is second order, so 1e-5 of the length holds both.
#[test]
fn distance_travelled_is_the_integral_of_speed_over_ground() {
    for model in ["2dof", "4dof"] {
        let sc = Scenario::from_json(carsimed(), &[format!("model={model}")]).unwrap();
        let o = run(&sc, &clock);
        let c = |n: &str| o.columns.get(n).unwrap();
        let (t, u, v) = (c("t_s"), c("speed_kmh"), c("lat_vel_mps"));
        let speed: Vec<f64> = u.iter().zip(v).map(|(u, v)| (u / 3.6).hypot(*v)).collect();
        let integral: f64 = (1..t.len())
            .map(|i| 0.5 * (speed[i] + speed[i - 1]) * (t[i] - t[i - 1]))
            .sum();
        let d = *c("distance_travelled_m").last().unwrap();
        assert!(
            (d - integral).abs() < 1e-5 * integral,
            "{model}: {d} against {integral}"
        );
        assert_eq!(d, o.summary.distance_m, "{model}: the summary's distance");
    }
}

#[test]
fn four_dof_with_stiff_roll_and_linear_tyres_is_two_dof() {
    let text = carsimed();
    let common = [
        "vehicle.tyre={\"kind\":\"linear\",\"cornering_stiffness_front_n_per_rad\":80000,\"cornering_stiffness_rear_n_per_rad\":90000}".to_string(),
        "vehicle.suspension={\"roll_stiffness_front_nm_per_rad\":1e12,\"roll_stiffness_rear_nm_per_rad\":1e12,\"roll_damping_front_nms_per_rad\":1e5,\"roll_damping_rear_nms_per_rad\":1e5}".to_string(),
        "solver.method=accurate".to_string(),
    ];
    let mut s4 = common.to_vec();
    s4.push("model=4dof".into());
    let mut s2 = common.to_vec();
    s2.push("model=2dof".into());
    let o4 = run(&Scenario::from_json(text, &s4).unwrap(), &clock);
    let o2 = run(&Scenario::from_json(text, &s2).unwrap(), &clock);
    let (a, b) = (
        o4.columns.get("yaw_rate_degps").unwrap(),
        o2.columns.get("yaw_rate_degps").unwrap(),
    );
    let peak = b.iter().cloned().fold(0.0, f64::max);
    // U is a state in 4DOF (U' = F_x/m + r V, with the drag of -Fyf sin(delta)); the speed loss
    // over 4 s is 0.5 % and the yaw rate follows it, so the trajectories agree to that order
    let worst = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let du = 1.0
        - o4.columns.get("speed_kmh").unwrap().last().unwrap()
            / o4.columns.get("speed_kmh").unwrap()[0];
    assert!(
        worst / peak < 2.0 * du,
        "worst {worst} of {peak}, speed loss {du}"
    );
    // at the right-hand side, where U is the same for both, the reduction is exact: with
    // linear tyres and zero roll, 4DOF's V' and r' are 2DOF's
    let sc4 = Scenario::from_json(text, &s4).unwrap();
    let mut rnd = uniform(12345);
    for _ in 0..1000 {
        let x: State = body_vector([
            rnd(-50.0, 50.0),
            rnd(-50.0, 50.0),
            rnd(-3.0, 3.0),
            rnd(3.0, 40.0),
            rnd(-1.0, 1.0),
            rnd(-0.6, 0.6),
            0.0,
            0.0,
        ]);
        // the same longitudinal force at both front wheels (drive minus brake): 3.19's
        // (Fxf - Fbf) sin(delta), with no moment across the track
        let (drive, brake) = (rnd(0.0, 800.0), rnd(0.0, 800.0));
        let u = Inputs {
            steer_rad: rnd(-0.08, 0.08),
            drive_n: [drive, drive, 0.0, 0.0],
            brake_n: [brake, brake, 0.0, 0.0],
            ..Default::default()
        };
        let (mut a4, mut a2) = (Aux::default(), Aux::default());
        let d4 = derivatives("4dof", &sc4.vehicle, &x, &u, Some(&mut a4));
        let d2 = derivatives("2dof", &sc4.vehicle, &x, &u, Some(&mut a2));
        for i in [IX, IY, IPSI, IV, IR] {
            assert!(
                (d4[i] - d2[i]).abs() <= 1e-12 * (1.0 + d2[i].abs()),
                "state {x:?}: d[{i}] {} vs {}",
                d4[i],
                d2[i]
            );
        }
        // and 3.19 with 3.28's a (Fxf - Fbf) sin(delta) written out, the linear axle forces
        // Cf alpha_f and Cr alpha_r by hand
        let v = &sc4.vehicle;
        let (cf, cr) = v.axle_cornering_stiffness_n_per_rad();
        let (uu, vv, r, delta) = (x[IU], x[IV], x[IR], u.steer_rad);
        let fyf = cf * (delta - (vv + v.a_m * r) / uu);
        let fyr = cr * (-(vv - v.b_m * r) / uu);
        let fxf = 2.0 * (drive - brake);
        let lat = (fyr + fyf * delta.cos() + fxf * delta.sin()) / v.mass_kg - r * uu;
        let yaw = (v.a_m * (fyf * delta.cos() + fxf * delta.sin()) - v.b_m * fyr) / v.izz_kgm2;
        assert!(
            (d2[IV] - lat).abs() <= 1e-12 * (1.0 + lat.abs()),
            "{} vs {lat}",
            d2[IV]
        );
        assert!(
            (d2[IR] - yaw).abs() <= 1e-12 * (1.0 + yaw.abs()),
            "{} vs {yaw}",
            d2[IR]
        );
    }
}

/// The 4DOF model's loads, tyre forces and lateral acceleration agree with each other (the
/// load-transfer loop is at its fixed point): at random states, for the three tables of
/// appendix A and a load-sensitive Magic Formula tyre, with braking and driving forces.
#[test]
fn load_transfer_loop_is_at_its_fixed_point() {
    let tyres = [
        ("fs-table-5-1", "vehicle.tyre.table=\"avon\""),
        ("fs-table-5-1", "vehicle.tyre.table=\"goodyear-fsae\""),
        ("carsimed-1700", "vehicle.tyre.table=\"dunlop-d8\""),
        ("carsimed-1700", "vehicle.friction_ellipse=true"),
        (
            "carsimed-1700",
            "vehicle.tyre={\"kind\":\"magic_formula\",\"magic_formula\":{\"b\":10,\"c\":1.9,\"mu\":1.0,\"e\":0.97,\"load_sensitivity\":-0.1,\"fz_nominal_n\":4000}}",
        ),
    ];
    let mut rnd = uniform(777);
    for (vehicle, tyre) in tyres {
        let sc = Scenario::from_json(
            &json!({"model": "4dof", "speed_kmh": 40, "duration_s": 1, "vehicle": vehicle,
                "manoeuvre": {"kind": "constant_steer", "steer_deg": 1}})
            .to_string(),
            &[tyre.to_string()],
        )
        .unwrap_or_else(|e| panic!("{vehicle} {tyre}: {e}"));
        let v = &sc.vehicle;
        let weight = v.mass_kg * 9.81;
        for _ in 0..2000 {
            let x: State = body_vector([
                0.0,
                0.0,
                rnd(-3.0, 3.0),
                rnd(3.0, 30.0),
                rnd(-1.5, 1.5),
                rnd(-0.8, 0.8),
                rnd(-0.06, 0.06),
                rnd(-0.5, 0.5),
            ]);
            let brake = rnd(0.0, 0.05 * weight);
            let u = Inputs {
                steer_rad: rnd(-0.1, 0.1),
                brake_n: [brake, 0.3 * brake, 0.0, 0.6 * brake],
                drive_n: [0.0, 0.0, rnd(0.0, 0.03 * weight), rnd(0.0, 0.03 * weight)],
                ..Default::default()
            };
            let mut aux = Aux::default();
            derivatives("4dof", v, &x, &u, Some(&mut aux));
            let ay = aux.lat_acc_mps2;
            // each wheel's load written out here (6.1-6.4, the GUIDE's reading): half its axle's
            // static load, and across the axle (m_s,axle h_rc + m_u,axle h_u) a_y + K φ + C ṗ
            // over the track; m_s,axle is the sprung mass's share by the CG's position
            let (phi, p) = (x[IPHI], x[IP]);
            let l = v.a_m + v.b_m;
            let ms = v.mass_kg - v.unsprung_mass_front_kg - v.unsprung_mass_rear_kg;
            let (k_r, c_r) = match v.rear_roll_law {
                RearRollLaw::Constant => (
                    v.roll_rear.stiffness_nm_per_rad,
                    v.roll_rear.damping_nms_per_rad,
                ),
                _ => unreachable!("these cars keep their rear roll rates"),
            };
            let across = |m_s: f64, h_rc: f64, m_u: f64, k: f64, c: f64, t: f64| {
                ((m_s * h_rc + m_u * v.unsprung_cg_height_m) * ay + k * phi + c * p) / t
            };
            let df = across(
                ms * v.b_m / l,
                v.roll_centre_front_m,
                v.unsprung_mass_front_kg,
                v.roll_front.stiffness_nm_per_rad,
                v.roll_front.damping_nms_per_rad,
                v.track_front_m,
            );
            let dr = across(
                ms * v.a_m / l,
                v.roll_centre_rear_m,
                v.unsprung_mass_rear_kg,
                k_r,
                c_r,
                v.track_rear_m,
            );
            let (hf, hr) = (weight * v.b_m / l / 2.0, weight * v.a_m / l / 2.0);
            let loads = [hf - df, hf + df, hr - dr, hr + dr];
            let (s, c) = u.steer_rad.sin_cos();
            let mut lateral = 0.0;
            for (i, load) in loads.iter().enumerate() {
                let fz = load.max(0.0);
                assert!(
                    (aux.fz_n[i] - fz).abs() <= 1e-9 * weight,
                    "{tyre} wheel {i}: load {} vs {fz} at ay {ay}",
                    aux.fz_n[i]
                );
                let axle = if i < 2 {
                    handsim_core::tyre::Axle::Front
                } else {
                    handsim_core::tyre::Axle::Rear
                };
                let fx = u.drive_n[i] - u.brake_n[i];
                let mut f = if fz > 0.0 {
                    v.tyre.wheel_force_n(axle, aux.slip_rad[i], fz).0
                } else {
                    0.0
                };
                if v.friction_ellipse {
                    // the friction ellipse: |Fy| <= sqrt((mu Fz)^2 - Fx^2)
                    let cap = ((v.road_friction * fz).powi(2) - fx * fx).max(0.0).sqrt();
                    f = f.clamp(-cap, cap);
                }
                assert!(
                    (aux.fy_n[i] - f).abs() <= 1e-9 * weight,
                    "{tyre} wheel {i}: force {} vs {f} at load {fz}",
                    aux.fy_n[i]
                );
                lateral += if i < 2 { f * c + fx * s } else { f };
            }
            assert!(
                (lateral / v.mass_kg - ay).abs() <= 1e-9 * 9.81,
                "{tyre}: ay {ay} vs forces {}",
                lateral / v.mass_kg
            );
        }
    }
}

#[test]
fn vertical_loads_sum_to_weight() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/presets/scenarios/fs-table-5-1-40kmh-4dof.json"
    ))
    .unwrap();
    let sc = Scenario::from_json(&text, &[]).unwrap();
    let o = run(&sc, &clock);
    let w = sc.vehicle.mass_kg * 9.81;
    let cols: Vec<&[f64]> = ["fz_fl_n", "fz_fr_n", "fz_rl_n", "fz_rr_n"]
        .iter()
        .map(|c| o.columns.get(c).unwrap())
        .collect();
    for i in 0..cols[0].len() {
        let s: f64 = cols.iter().map(|c| c[i]).sum();
        assert!((s - w).abs() < 1e-9 * w, "sample {i}: {s} vs {w}");
    }
    // and the car rolls: load moves between sides
    assert!(cols[1]
        .iter()
        .zip(cols[0])
        .any(|(r, l)| (r - l).abs() > 100.0));
}

/// The 2DOF car's speed U and its roll (phi, p) have derivatives of exactly +0 (the solver
/// then integrates the planar states only: `solver::Moving::Planar`), on linear, table and
/// Magic Formula tyres, with the tables at the static loads as a run uses them, and with
/// braking and drive forces in the inputs.
#[test]
fn two_dof_moves_only_the_planar_states() {
    let mut cars = Vec::new();
    for tyre in [
        r#"{"kind":"table","table":"avon"}"#,
        r#"{"kind":"table","table":"goodyear-fsae"}"#,
        r#"{"kind":"table","table":"dunlop-d8"}"#,
        r#"{"kind":"linear","cornering_stiffness_front_n_per_rad":35000,"cornering_stiffness_rear_n_per_rad":45000}"#,
        r#"{"kind":"magic_formula","magic_formula":{"b":10,"c":1.3,"mu":1.0,"e":-1.0,"fz_nominal_n":3000}}"#,
    ] {
        let text = handsim_core::presets::get("scenarios", "fs-table-5-1-45kmh-2dof").unwrap();
        let v = Scenario::from_json(text, &[format!("vehicle.tyre={tyre}")])
            .unwrap()
            .vehicle;
        let mut fixed = v.clone();
        let (wf, wr) = v.static_axle_loads_n();
        fixed.tyre = v.tyre.at_fixed_loads(wf / 2.0, wr / 2.0);
        cars.extend([v, fixed]);
    }
    // (each tyre set took: five different cars)
    let kinds: std::collections::BTreeSet<String> = cars
        .iter()
        .step_by(2)
        .map(|v| format!("{:?}", v.tyre))
        .collect();
    assert_eq!(kinds.len(), 5);
    let mut r = uniform(7);
    for v in &cars {
        for _ in 0..500 {
            let x: State = body_vector([
                r(-100.0, 100.0),
                r(-100.0, 100.0),
                r(-7.0, 7.0),
                r(1.0, 40.0),
                r(-3.0, 3.0),
                r(-2.0, 2.0),
                0.0,
                0.0,
            ]);
            let u = Inputs {
                steer_rad: r(-0.3, 0.3),
                brake_n: [r(0.0, 900.0), r(0.0, 900.0), 0.0, 0.0],
                drive_n: [r(0.0, 500.0), 0.0, 0.0, 0.0],
                ..Default::default()
            };
            let dx = derivatives("2dof", v, &x, &u, None);
            for i in [IU, IPHI, IP] {
                assert_eq!(
                    dx[i].to_bits(),
                    0,
                    "d/dt of state {i} is {:e} at {x:?}",
                    dx[i]
                );
            }
        }
    }
}

#[test]
fn rhs_is_pure() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/presets/scenarios/fs-table-5-1-40kmh-4dof.json"
    ))
    .unwrap();
    let sc = Scenario::from_json(&text, &[]).unwrap();
    let x: State = body_vector([1.0, 2.0, 0.3, 11.0, 0.2, 0.3, 0.02, 0.01]);
    let u = Inputs {
        steer_rad: 0.05,
        ..Default::default()
    };
    let mut a1 = Aux::default();
    let mut a2 = Aux::default();
    assert_eq!(
        derivatives("4dof", &sc.vehicle, &x, &u, Some(&mut a1)),
        derivatives("4dof", &sc.vehicle, &x, &u, Some(&mut a2))
    );
}

#[test]
fn brake_pulse_on_one_wheel_yaws_toward_it_and_mirrors() {
    let text = carsimed();
    let pulse = |w: &str| {
        Scenario::from_json(
            text,
            &["manoeuvre.steer_deg=0".into(), format!("wheel_pulses=[{{\"wheel\":\"{w}\",\"kind\":\"brake\",\"start_s\":0.5,\"duration_s\":1.0,\"pressure_mpa\":5}}]")],
        )
        .unwrap()
    };
    let l = run(&pulse("fl"), &clock);
    let r = run(&pulse("fr"), &clock);
    let yaw_l = *l.columns.get("yaw_deg").unwrap().last().unwrap();
    let yaw_r = *r.columns.get("yaw_deg").unwrap().last().unwrap();
    assert!(yaw_l > 0.1, "braking the left front yaws left: {yaw_l}");
    assert_eq!(yaw_l, -yaw_r);
    // impulse: F dt / m with F = 5 MPa * 20 N m/MPa / 0.29 m = 344.8 N, 1 s, 1700 kg -> 0.731 km/h
    let v = l.columns.get("speed_kmh").unwrap();
    let dv = v[0] - v.last().unwrap();
    let expect = 5.0 * 20.0 / 0.29 * 1.0 / 1700.0 * 3.6;
    assert!(
        (dv - expect).abs() < 0.02 * expect,
        "speed loss {dv} vs impulse {expect}"
    );
    // before the pulse nothing happens
    assert!(l.columns.get("yaw_deg").unwrap()[..50]
        .iter()
        .all(|y| *y == 0.0));
    // bad pulses are rejected with the key
    let e = Scenario::from_json(text, &["wheel_pulses=[{\"wheel\":\"xx\",\"kind\":\"brake\",\"start_s\":0,\"duration_s\":1,\"pressure_mpa\":1}]".into()]).unwrap_err();
    assert!(e.0.contains("wheel_pulses[0].wheel"), "{}", e.0);
}

#[test]
fn speed_schedule_brakes_and_drives_by_newtons_law() {
    let text = carsimed();
    let with = |sched: &str| {
        let sc = Scenario::from_json(
            text,
            &[
                "manoeuvre.steer_deg=0".into(),
                "duration_s=2".into(),
                format!("speed_schedule={sched}"),
            ],
        )
        .unwrap();
        run(&sc, &clock)
    };
    // constant 4 MPa on all wheels: the speed falls by (sum of the brake forces) / m * t
    let b = with("[[0,0,4]]");
    let force: f64 = ["fl", "fr", "rl", "rr"]
        .iter()
        .map(|w| b.columns.get(&format!("brake_force_{w}_n")).unwrap()[0])
        .sum();
    assert!(force > 100.0, "brake force {force}");
    let v = b.columns.get("speed_kmh").unwrap();
    let dv = (v[0] - v.last().unwrap()) / 3.6;
    let expect = force / 1700.0 * 2.0;
    assert!((dv - expect).abs() < 1e-6 * expect, "{dv} vs {expect}");
    // throttle ramp 0 -> 1 over 2 s: the throttle channel interpolates, the speed rises by
    // the mean drive force / m * t
    let d = b.columns.get("throttle").unwrap();
    assert!(d.iter().all(|t| *t == 0.0));
    let a = with("[[0,0,0],[2,1,0]]");
    let th = a.columns.get("throttle").unwrap();
    assert!(
        (th[100] - 0.5).abs() < 1e-12,
        "throttle at 1 s: {}",
        th[100]
    );
    let f_end = *a.columns.get("drive_force_n").unwrap().last().unwrap();
    let v = a.columns.get("speed_kmh").unwrap();
    let gain = (v.last().unwrap() - v[0]) / 3.6;
    let expect = 0.5 * f_end / 1700.0 * 2.0;
    assert!((gain - expect).abs() < 1e-6 * expect, "{gain} vs {expect}");
    // validated at the edge, with the key
    let e = Scenario::from_json(text, &["speed_schedule=[[0,0,-1]]".into()]).unwrap_err();
    assert!(e.0.contains("speed_schedule[0].brake_mpa"), "{}", e.0);
}

#[test]
fn aligning_moments_restore_and_mirror() {
    let text = carsimed();
    for model in ["2dof", "4dof"] {
        let go = |steer: f64, on: bool| {
            let sc = Scenario::from_json(
                text,
                &[
                    format!("model=\"{model}\""),
                    format!("manoeuvre.steer_deg={steer}"),
                    format!("vehicle.tyre.aligning_moment={on}"),
                ],
            )
            .unwrap();
            run(&sc, &clock)
        };
        let last = |o: &handsim_core::run::RunOutput, ch: &str| {
            *o.columns.get(ch).unwrap().last().unwrap()
        };
        let (off, on, right) = (go(3.0, false), go(3.0, true), go(-3.0, true));
        // the Dunlop moments oppose the slip (appendix A1, mirrored to ISO): in a left turn
        // they are negative and take yaw rate away
        let mz = last(&on, "aligning_moment_nm");
        assert!(mz < -10.0, "{model}: aligning moment {mz}");
        assert_eq!(last(&off, "aligning_moment_nm"), 0.0);
        let (r_off, r_on) = (last(&off, "yaw_rate_degps"), last(&on, "yaw_rate_degps"));
        assert!(
            r_on < r_off && r_on > 0.9 * r_off,
            "{model}: yaw rate {r_on} with, {r_off} without"
        );
        // left and right mirror exactly with the moments on
        assert_eq!(last(&right, "yaw_rate_degps"), -r_on, "{model}");
        assert_eq!(last(&right, "aligning_moment_nm"), -mz, "{model}");
    }
    // a table without moments is refused with the key
    let e = Scenario::from_json(
        text,
        &[
            "vehicle.tyre.table=\"avon\"".into(),
            "vehicle.tyre.aligning_moment=true".into(),
        ],
    )
    .unwrap_err();
    assert!(e.0.contains("vehicle.tyre.aligning_moment"), "{}", e.0);
}

#[test]
fn roll_steer_and_camber_with_roll_act_as_understeer_or_oversteer_and_mirror() {
    let text = carsimed();
    let yaw = |sets: &[&str], steer: f64| {
        let mut all: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        all.push(format!("manoeuvre.steer_deg={steer}"));
        let o = run(&Scenario::from_json(text, &all).unwrap(), &clock);
        let r = *o.columns.get("yaw_rate_degps").unwrap().last().unwrap();
        let roll = *o.columns.get("roll_deg").unwrap().last().unwrap();
        (r, roll)
    };
    let (base, roll) = yaw(&[], 3.0);
    assert!(roll > 0.5, "a left turn rolls the body positive: {roll}");
    // front wheels steered out of the turn by roll, rear wheels into it: understeer
    let (front_us, _) = yaw(&["vehicle.suspension.roll_steer_front=-0.1"], 3.0);
    let (rear_us, _) = yaw(&["vehicle.suspension.roll_steer_rear=0.1"], 3.0);
    let (front_os, _) = yaw(&["vehicle.suspension.roll_steer_front=0.1"], 3.0);
    assert!(
        front_us < base && rear_us < base && front_os > base,
        "{front_us} {rear_us} {front_os} vs {base}"
    );
    // the front wheels lean out with the body (-1 per rad of roll): camber thrust out of the turn
    let cam = [
        "vehicle.suspension.camber_with_roll_front=-1",
        "vehicle.tyre.camber_stiffness_front_n_per_rad=40000",
    ];
    let (camber_us, _) = yaw(&cam, 3.0);
    assert!(camber_us < base, "{camber_us} vs {base}");
    // all of it together mirrors exactly
    let mut every = vec![
        "vehicle.suspension.roll_steer_front=-0.1",
        "vehicle.suspension.roll_steer_rear=0.05",
    ];
    every.extend(cam);
    assert_eq!(yaw(&every, 3.0).0, -yaw(&every, -3.0).0);
    // zero coefficients change nothing, bit for bit
    assert_eq!(
        yaw(
            &[
                "vehicle.suspension.roll_steer_front=0",
                "vehicle.tyre.camber_stiffness_front_n_per_rad=0"
            ],
            3.0
        )
        .0,
        base
    );
    let e =
        Scenario::from_json(text, &["vehicle.suspension.roll_steer_rear=3".into()]).unwrap_err();
    assert!(
        e.0.contains("vehicle.suspension.roll_steer_rear"),
        "{}",
        e.0
    );
}

#[test]
fn rear_roll_law_of_the_ch43_code() {
    use handsim_core::vehicle::RearRollLaw;
    let text = carsimed();
    let sc = |law: &str, steer: f64| {
        Scenario::from_json(
            text,
            &[
                format!("vehicle.suspension.rear_roll_law=\"{law}\""),
                "vehicle.suspension.aux_damper_rate_ns_per_m=1000".into(),
                format!("manoeuvre.steer_deg={steer}"),
            ],
        )
        .unwrap()
    };
    let s = sc("ch4.3", 3.0);
    assert!(matches!(s.vehicle.rear_roll_law, RearRollLaw::Ch43 { .. }));
    // the printed expressions at phi = 0.05 rad, by hand: Ks = 45000, c = 3500, c_aux = 1000
    let (k, c) = s.vehicle.rear_roll_at(0.05);
    let d1 = 1.6158 * 0.0025 + 0.387;
    let d2 = 3.8788 * 0.0025 + 0.2574;
    let k_hand = 2.0 * 45000.0 * (0.0025 / d1) * (0.0025 / d1);
    let c_hand =
        2.0 * 3500.0 * (0.05 / d1) * (0.05 / d1) + 2.0 * 1000.0 * (0.05 / d2) * (0.05 / d2);
    assert!((k - k_hand).abs() < 1e-9 * k_hand && (c - c_hand).abs() < 1e-9 * c_hand);
    assert_eq!(s.vehicle.rear_roll_at(0.0), (0.0, 0.0));
    // with the rear stiffness nearly gone at small roll, the body rolls more; mirrors exactly
    let roll = |s: &Scenario| {
        *run(s, &clock)
            .columns
            .get("roll_deg")
            .unwrap()
            .last()
            .unwrap()
    };
    let (r43, r_const) = (roll(&s), roll(&sc("constant", 3.0)));
    assert!(r43 > r_const, "{r43} vs {r_const}");
    assert_eq!(roll(&sc("ch4.3", -3.0)), -r43);
    let e =
        Scenario::from_json(text, &["vehicle.suspension.rear_roll_law=\"x\"".into()]).unwrap_err();
    assert!(e.0.contains("rear_roll_law"), "{}", e.0);
}
