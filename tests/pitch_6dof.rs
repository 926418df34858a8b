//! The 6DOF model against closed forms we did not write: the steady longitudinal load transfer
//! m a_x h / L and the pitch angle a pair of axle springs gives under it, anti-dive's share, the
//! heave and pitch modes against the eigenvalues of the model's own linearisation (nalgebra), a
//! locked-wheel stop against v^2 / (2 mu g), and a driven wheel's slip ratio against the slip
//! its tyre curve needs for the force the torque leaves.
use handsim_core::models::pitch_6dof::{longitudinal_force_per_load, pitch_modes};
use handsim_core::models::*;
use handsim_core::run::run;
use handsim_core::scenario::Scenario;
use handsim_core::tyre::G_MPS2;
use nalgebra::Matrix4;
use serde_json::json;

fn clock() -> f64 {
    0.0
}

/// The CarSimEd car (Table 4.6) on the 6DOF model going straight at `kmh`, with no rolling
/// resistance or drag (so that the brakes and the drive alone decelerate it), `schedule` as
/// its throttle and brake, and `set` on top.
fn straight(kmh: f64, duration_s: f64, schedule: serde_json::Value, set: &[&str]) -> Scenario {
    let doc = json!({
        "model": "6dof", "speed_kmh": kmh, "duration_s": duration_s, "output_dt_s": 0.001,
        "vehicle": "carsimed-1700",
        "manoeuvre": {"kind": "constant_steer", "steer_deg": 0},
        "speed_schedule": schedule,
    });
    let mut args: Vec<String> = vec![
        "vehicle.rolling_resistance_coeff=0".into(),
        "vehicle.drag_area_m2=0".into(),
    ];
    args.extend(set.iter().map(|s| s.to_string()));
    Scenario::from_json(&doc.to_string(), &args).unwrap_or_else(|e| panic!("{}", e.0))
}

fn last(out: &handsim_core::run::RunOutput, name: &str) -> f64 {
    *out.columns.get(name).expect(name).last().unwrap()
}

fn at(out: &handsim_core::run::RunOutput, name: &str, row: usize) -> f64 {
    out.columns.get(name).expect(name)[row]
}

/// Braking in a straight line at a constant force: the front axle gains m a_x h / L (a_x < 0)
/// and the body pitches nose down by (1 - anti) m_s a_x h_s (1/k_f + 1/k_r) / L^2, both
/// within 0.5 %; anti-dive takes its share off the pitch and none off the load transfer; a
/// body rigid in pitch has the whole transfer at once.
#[test]
fn steady_braking_shifts_load_by_m_ax_h_over_l_and_pitches_by_the_ride_rates() {
    let (kf, kr) = (60_000.0, 80_000.0);
    let brake = json!([[0, 0, 10], [3, 0, 10]]);
    let rates = [
        format!("vehicle.suspension.ride_rate_front_n_per_m={kf}"),
        format!("vehicle.suspension.ride_rate_rear_n_per_m={kr}"),
    ];
    let with = |extra: &[&str]| {
        let mut s: Vec<&str> = rates.iter().map(String::as_str).collect();
        s.extend_from_slice(extra);
        let sc = straight(80.0, 3.0, brake.clone(), &s);
        let out = run(&sc, &clock);
        (sc, out)
    };
    let mut pitch_without_anti = 0.0;
    for anti in [0.0, 0.4] {
        let (sc, out) = with(&[&format!("vehicle.suspension.anti_dive={anti}")]);
        let v = &sc.vehicle;
        let (m, h, l) = (v.mass_kg, v.cg_height_m, v.a_m + v.b_m);
        let brakes: f64 = ["fl", "fr", "rl", "rr"]
            .iter()
            .map(|w| last(&out, &format!("brake_force_{w}_n")))
            .sum();
        let ax = -brakes / m;
        let ax_run = last(&out, "long_acc_mps2");
        assert!(
            (ax_run - ax).abs() < 1e-9 * ax.abs(),
            "a_x {ax_run} against {ax}"
        );
        let static_front = m * G_MPS2 * v.b_m / l;
        let front = last(&out, "fz_fl_n") + last(&out, "fz_fr_n");
        let shift = front - static_front;
        let expected = -m * ax * h / l;
        assert!(
            (shift / expected - 1.0).abs() < 0.005,
            "anti-dive {anti}: front axle gains {shift} N, m a_x h / L = {expected} N"
        );
        // the sprung mass's centre of gravity: m h = m_s h_s + m_u h_u
        let mu = v.unsprung_mass_front_kg + v.unsprung_mass_rear_kg;
        let ms = m - mu;
        let hs = (m * h - mu * v.unsprung_cg_height_m) / ms;
        let theta = -(1.0 - anti) * ms * ax * hs * (1.0 / kf + 1.0 / kr) / (l * l);
        let pitch = last(&out, "pitch_deg").to_radians();
        assert!(
            (pitch / theta - 1.0).abs() < 0.005,
            "anti-dive {anti}: pitch {pitch} rad, closed form {theta} rad"
        );
        if anti == 0.0 {
            pitch_without_anti = pitch;
        } else {
            let kept = pitch / pitch_without_anti;
            assert!(
                (kept - (1.0 - anti)).abs() < 0.005 * (1.0 - anti),
                "anti-dive {anti} keeps {kept} of the pitch"
            );
        }
    }
    // rigid: the transfer is there at the first sample after the brakes come on
    let (sc, out) = with(&["vehicle.suspension.rigid_pitch=true"]);
    let v = &sc.vehicle;
    let l = v.a_m + v.b_m;
    let ax = at(&out, "long_acc_mps2", 1);
    let front = at(&out, "fz_fl_n", 1) + at(&out, "fz_fr_n", 1);
    let shift = front - v.mass_kg * G_MPS2 * v.b_m / l;
    let expected = -v.mass_kg * ax * v.cg_height_m / l;
    assert!((shift - expected).abs() < 1e-9 * expected.abs());
    assert_eq!(last(&out, "pitch_deg"), 0.0);
}

/// The model's heave and pitch, linearised about straight running (central differences of
/// its right-hand side), have eigenvalues whose natural frequencies and damping ratios are the
/// closed forms of a body on two axle springs, within 0.5 %: with the springs placed so that
/// heave and pitch decouple, omega = sqrt((k_f + k_r) / m_s) and sqrt((a^2 k_f + b^2 k_r) /
/// Iyy) with their dampers' ratios; coupled, `pitch_modes`'s frequencies.
#[test]
fn pitch_and_heave_modes_are_the_eigenvalues_of_the_linearised_model() {
    let base = straight(60.0, 1.0, json!([[0, 0, 0]]), &[]);
    let (a, b) = (base.vehicle.a_m, base.vehicle.b_m);
    let (kf, cf) = (60_000.0, 4_000.0);
    let cases = [
        // decoupled: a k_f = b k_r, a c_f = b c_r
        (kf, a * kf / b, cf, a * cf / b, true),
        // coupled, undamped
        (kf, 90_000.0, 0.0, 0.0, false),
        // coupled, damped
        (kf, 90_000.0, cf, 6_000.0, false),
    ];
    for (kf, kr, cf, cr, decoupled) in cases {
        let set = [
            format!("vehicle.suspension.ride_rate_front_n_per_m={kf}"),
            format!("vehicle.suspension.ride_rate_rear_n_per_m={kr}"),
            format!("vehicle.suspension.ride_damping_front_ns_per_m={cf}"),
            format!("vehicle.suspension.ride_damping_rear_ns_per_m={cr}"),
        ];
        let set: Vec<&str> = set.iter().map(String::as_str).collect();
        let sc = straight(60.0, 1.0, json!([[0, 0, 0]]), &set);
        let model = (sc.model.build)(&sc.vehicle);
        let x0 = model.initial_state(sc.speed_mps);
        let u = Inputs::default();
        let idx = [IZ, ITHETA, IW, IQ];
        let mut jac = Matrix4::zeros();
        for (c, &j) in idx.iter().enumerate() {
            let eps = 1e-6;
            let (mut xp, mut xm) = (x0, x0);
            xp[j] += eps;
            xm[j] -= eps;
            let (fp, fm) = (
                model.derivatives(&xp, &u, None),
                model.derivatives(&xm, &u, None),
            );
            for (r, &i) in idx.iter().enumerate() {
                jac[(r, c)] = (fp[i] - fm[i]) / (2.0 * eps);
            }
        }
        let mut found: Vec<(f64, f64)> = jac
            .complex_eigenvalues()
            .iter()
            .filter(|l| l.im >= 0.0)
            .map(|l| (l.norm(), -l.re / l.norm()))
            .collect();
        found.sort_by(|p, q| p.0.total_cmp(&q.0));
        assert_eq!(found.len(), 2, "two oscillating modes: {found:?}");
        let modes = pitch_modes(&sc.vehicle);
        let v = &sc.vehicle;
        let ms = v.mass_kg - v.unsprung_mass_front_kg - v.unsprung_mass_rear_kg;
        let iyy = v.pitch.iyy_kgm2;
        let mut expected: Vec<(f64, f64)> = if decoupled {
            let heave = ((kf + kr) / ms).sqrt();
            let pitch = ((a * a * kf + b * b * kr) / iyy).sqrt();
            vec![
                (heave, (cf + cr) / (2.0 * (ms * (kf + kr)).sqrt())),
                (
                    pitch,
                    (a * a * cf + b * b * cr) / (2.0 * (iyy * (a * a * kf + b * b * kr)).sqrt()),
                ),
            ]
        } else {
            modes
                .iter()
                .map(|m| (m.frequency_hz * std::f64::consts::TAU, m.damping_ratio))
                .collect()
        };
        expected.sort_by(|p, q| p.0.total_cmp(&q.0));
        for ((w, z), (we, ze)) in found.iter().zip(&expected) {
            assert!((w / we - 1.0).abs() < 0.005, "omega {w} against {we}");
            if decoupled || cf == 0.0 {
                assert!(
                    (z - ze).abs() < 0.005 * ze.max(1e-3),
                    "zeta {z} against {ze}"
                );
            }
        }
        // pitch_modes agrees with the closed form too
        for (m, (we, _)) in modes.iter().zip(&expected) {
            let w = m.frequency_hz * std::f64::consts::TAU;
            assert!((w / we - 1.0).abs() < 1e-9, "pitch_modes {w} against {we}");
        }
    }
}

/// Locked wheels from 72 km/h (brakes far above what the tyres can take, the friction ellipse
/// on): the car slides to a stop in v^2 / (2 mu g), within 1 %.
#[test]
fn a_locked_wheel_stop_takes_v_squared_over_two_mu_g() {
    let sc = straight(
        72.0,
        10.0,
        json!([[0, 0, 13], [10, 0, 13]]),
        &[
            "vehicle.wheel_spin=true",
            "vehicle.friction_ellipse=true",
            "vehicle.brake_gain_nm_per_mpa=200",
        ],
    );
    let out = run(&sc, &clock);
    assert!(at(&out, "slip_ratio_fl", 200) < -0.99, "the wheels lock");
    let v0 = sc.speed_mps;
    let v1 = last(&out, "speed_kmh") / 3.6;
    let mu = sc.vehicle.road_friction;
    let expected = (v0 * v0 - v1 * v1) / (2.0 * mu * G_MPS2);
    let distance = last(&out, "x_m");
    assert!(
        (distance / expected - 1.0).abs() < 0.01,
        "stopped in {distance} m, v^2 / (2 mu g) = {expected} m"
    );
}

/// Full throttle on a drive torque T per rear wheel: once the slip ratio has settled, the car
/// accelerates at u' = 2 T / R / (m + I_w (2 (1 + kappa) + 2) / R^2) (the rear wheels' and the
/// rolling front wheels' spin-up taken from it), the rear tyre carries F = (T - I_w (1 + kappa)
/// u' / R) / R at its load W_r / 2 + m u' h / (2 L), and its slip ratio is the one at which the
/// tyre curve gives F: within 1 %.
#[test]
fn a_driven_wheel_settles_at_the_slip_its_tyre_curve_needs() {
    let torque_total = 1600.0;
    let sc = straight(
        30.0,
        3.0,
        json!([[0, 1, 0], [3, 1, 0]]),
        &[
            "vehicle.wheel_spin=true",
            "vehicle.drive=gain",
            &format!("vehicle.drive_gain_nm={torque_total}"),
        ],
    );
    let out = run(&sc, &clock);
    let v = &sc.vehicle;
    let spin = v.wheel_spin.as_ref().unwrap();
    let (m, r, iw) = (v.mass_kg, v.wheel_radius_m, spin.wheel_inertia_kgm2);
    let (mu, c) = (v.road_friction, spin.slip_stiffness_per_load);
    let l = v.a_m + v.b_m;
    let t = torque_total / 2.0;
    let mut kappa = 0.0;
    for _ in 0..50 {
        let acc = 2.0 * t / r / (m + iw * (2.0 * (1.0 + kappa) + 2.0) / (r * r));
        let force = (t - iw * (1.0 + kappa) * acc / r) / r;
        let load = 0.5 * m * G_MPS2 * v.a_m / l + m * acc * v.cg_height_m / (2.0 * l);
        kappa = mu / c * (force / (mu * load)).atanh();
        // the closed form's own consistency: the tyre curve at kappa gives the force
        assert!((longitudinal_force_per_load(kappa, c, mu) * load - force).abs() < 1e-6 * force);
    }
    let got = last(&out, "slip_ratio_rl");
    assert!(
        (got / kappa - 1.0).abs() < 0.01,
        "slip ratio {got}, closed form {kappa}"
    );
    assert_eq!(got, last(&out, "slip_ratio_rr"));
}
