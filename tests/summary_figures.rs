//! The summary's handling figures and target counts against references computed here: the
//! linear bicycle's understeer gradient and characteristic or critical speed by hand from the
//! cars' printed data, the measured gradient against the linear car's exact steady state, and
//! the targets hit against closest approaches recomputed from the run's own x, y channels.
//! Each figure is read both from the library's summary and from `handsim run --summary`.
mod common;
use common::preset_scenario as scenario;
use handsim_core::run::run;
use handsim_core::tyre::G_MPS2;
use serde_json::Value;

fn cli_summary(preset: &str, sets: &[&str]) -> Value {
    let mut args = vec!["run", preset, "--summary"];
    for s in sets {
        args.extend(["--set", s]);
    }
    serde_json::from_str(&common::handsim_stdout(&args)).unwrap()
}

/// The summary of `preset` with `sets`, from the library's run or from `handsim run --summary`
/// (two kinds of test: each figure is checked through both).
fn summary(preset: &str, sets: &[&str], cli: bool) -> Value {
    if cli {
        cli_summary(preset, sets)
    } else {
        serde_json::to_value(run(&scenario(preset, sets), &|| 0.0).summary).unwrap()
    }
}

fn close(got: f64, want: f64, rel: f64) -> bool {
    (got - want).abs() <= rel * want.abs()
}

/// K = m/L (b/Cf − a/Cr) with the axle stiffnesses, rad per m/s².
fn k_linear(m: f64, a: f64, b: f64, cf: f64, cr: f64) -> f64 {
    m / (a + b) * (b / cf - a / cr)
}

/// HANDSIM's default car (Fig 4.6: 300 kg, a 0.887, b 0.755 m, 35000 / 45000 N/rad per axle):
/// K = 300/1.642 (0.755/35000 − 0.887/45000) = 3.3989e-4 rad/(m/s²) = 0.19104 deg/g, an
/// understeering car, characteristic speed √(L/K) = 69.51 m/s = 250.2 km/h. C4's oversteering
/// case (1500 kg, a 1.4, b 1.1 m, 70000 / 50000 N/rad): K = −7.3714e-3 rad/(m/s²) = −4.1434
/// deg/g, critical speed √(−L/K) = 18.42 m/s = 66.30 km/h. Rounding of those digits: 1e-4.
#[test]
fn understeer_gradient_and_characteristic_or_critical_speed_are_the_bicycles() {
    linear_figures(false);
}

#[test]
fn handsim_run_prints_the_bicycles_understeer_gradient_and_characteristic_speed() {
    linear_figures(true);
}

fn linear_figures(cli: bool) {
    let k = k_linear(300.0, 0.887, 0.755, 35000.0, 45000.0);
    assert!(close(k.to_degrees() * G_MPS2, 0.19104, 1e-4));
    let under = ["vehicle.izz_kgm2=250"];
    let over = [
        "vehicle.mass_kg=1500",
        "vehicle.izz_kgm2=2500",
        "vehicle.a_m=1.4",
        "vehicle.b_m=1.1",
        "vehicle.tyre.cornering_stiffness_front_n_per_rad=70000",
        "vehicle.tyre.cornering_stiffness_rear_n_per_rad=50000",
        "speed_kmh=50",
        "manoeuvre.steer_deg=1",
    ];
    let ko = k_linear(1500.0, 1.4, 1.1, 70000.0, 50000.0);
    assert!(close(ko.to_degrees() * G_MPS2, -4.1434, 1e-4));
    let preset = "handsim-default-constant-steer";
    for (sets, k, l, characteristic) in [
        (&under[..], k, 1.642, "understeer"),
        (&over[..], ko, 2.5, "oversteer"),
    ] {
        let s = summary(preset, sets, cli);
        let f = |key: &str| s[key].as_f64().unwrap_or_else(|| panic!("{key}: {s}"));
        assert!(close(
            f("understeer_gradient_linear_deg_per_g"),
            k.to_degrees() * G_MPS2,
            1e-12
        ));
        assert_eq!(s["steer_characteristic"], characteristic);
        if k > 0.0 {
            assert!(close(
                f("characteristic_speed_kmh"),
                (l / k).sqrt() * 3.6,
                1e-12
            ));
            assert!(close(f("characteristic_speed_kmh"), 250.22, 1e-4));
            assert!(s.get("critical_speed_kmh").is_none());
        } else {
            assert!(close(f("critical_speed_kmh"), (-l / k).sqrt() * 3.6, 1e-12));
            assert!(close(f("critical_speed_kmh"), 66.30, 1e-4));
            assert!(s.get("characteristic_speed_kmh").is_none());
        }
    }
}

/// The linear 2DOF car's exact steady state at steer δ and speed U (cos δ on the front force,
/// as the model has it), from the two equilibrium equations solved by Cramer's rule:
/// Cf cos δ (δ − (V + a r)/U) + Cr (−(V − b r)/U) = m r U and
/// a Cf cos δ (δ − (V + a r)/U) − b Cr (−(V − b r)/U) = 0. Returns (r, a_y = r U).
fn steady_state(m: f64, a: f64, b: f64, cf: f64, cr: f64, u: f64, delta: f64) -> (f64, f64) {
    let c = cf * delta.cos();
    // unknowns (V, r): rows [coefficient of V, coefficient of r | constant]
    let (a11, a12, b1) = (-(c + cr) / u, -(c * a - cr * b) / u - m * u, -c * delta);
    let (a21, a22, b2) = (
        -(a * c - b * cr) / u,
        -(a * a * c + b * b * cr) / u,
        -a * c * delta,
    );
    let det = a11 * a22 - a12 * a21;
    let r = (a11 * b2 - a21 * b1) / det;
    (r, r * u)
}

/// The measured gradient (δ − L r/U)/a_y from the run's final state is the steady state's.
/// Tolerance: the solver's relative 1e-6 on r, amplified by δ/(δ − L r/U) (about 40 here),
/// well within 1e-3 after 10 s of a mode that settles in tenths of a second.
#[test]
fn the_measured_understeer_gradient_is_the_steady_states() {
    measured_gradient(false);
}

#[test]
fn handsim_run_prints_the_steady_states_measured_understeer_gradient() {
    measured_gradient(true);
}

fn measured_gradient(cli: bool) {
    for (steer, kmh) in [(2.0, 40.0), (-3.0, 60.0)] {
        let (m, a, b, cf, cr) = (300.0, 0.887, 0.755, 35000.0, 45000.0);
        let (u, delta) = (kmh / 3.6, f64::to_radians(steer));
        let (r, ay) = steady_state(m, a, b, cf, cr, u, delta);
        let want = (delta - (a + b) * r / u) / ay;
        let sets = [
            "vehicle.izz_kgm2=250".to_string(),
            "duration_s=10".into(),
            format!("manoeuvre.steer_deg={steer}"),
            format!("speed_kmh={kmh}"),
        ];
        let sets: Vec<&str> = sets.iter().map(|s| s.as_str()).collect();
        let preset = "handsim-default-constant-steer";
        let s = summary(preset, &sets, cli);
        let f = |key: &str| s[key].as_f64().unwrap();
        let got = f("understeer_gradient_deg_per_g");
        assert!(
            close(got, want.to_degrees() * G_MPS2, 1e-3),
            "{got} vs {}",
            want.to_degrees() * G_MPS2
        );
        assert!(close(f("yaw_rate_ss_degps"), r.to_degrees(), 1e-5));
        assert!(close(f("lat_acc_ss_mps2"), ay, 1e-5));
    }
}

/// The gain channels at the end of a long constant steer are the steady state's ratios to the
/// road-wheel steer: yaw rate r/δ, sideslip atan(V/U)/δ and path curvature r/hypot(U, V)/δ,
/// from the exact steady state above (tolerance as there: the solver's 1e-6 on r and V).
#[test]
fn gain_channels_are_the_steady_states_ratios_to_the_steer() {
    let (m, a, b, cf, cr) = (300.0, 0.887, 0.755, 35000.0, 45000.0);
    for (steer, kmh) in [(2.0, 40.0), (-3.0, 60.0)] {
        let (u, delta) = (kmh / 3.6, f64::to_radians(steer));
        let (r, _) = steady_state(m, a, b, cf, cr, u, delta);
        // V from the yaw equation: a Cf cos δ α_f = b Cr α_r, both slips linear in V
        let c = cf * delta.cos();
        let v = (a * c * (delta - a * r / u) - b * cr * (b * r / u)) / (a * c / u - b * cr / u);
        let sets = [
            "vehicle.izz_kgm2=250".to_string(),
            "duration_s=10".into(),
            format!("manoeuvre.steer_deg={steer}"),
            format!("speed_kmh={kmh}"),
        ];
        let sc = scenario(
            "handsim-default-constant-steer",
            &sets.iter().map(|s| s.as_str()).collect::<Vec<_>>(),
        );
        let o = run(&sc, &|| 0.0);
        let last = |ch: &str| *o.columns.get(ch).unwrap().last().unwrap();
        assert!(
            close(last("yaw_gain_per_s"), r / delta, 1e-5),
            "{} vs {}",
            last("yaw_gain_per_s"),
            r / delta
        );
        assert!(
            close(last("sideslip_gain"), (v / u).atan() / delta, 1e-4),
            "{} vs {}",
            last("sideslip_gain"),
            (v / u).atan() / delta
        );
        assert!(close(
            last("curvature_gain_per_m"),
            r / u.hypot(v) / delta,
            1e-5
        ));
    }
}

/// The closest approach of the polyline through the samples to a point.
fn closest(xs: &[f64], ys: &[f64], p: [f64; 2]) -> f64 {
    let mut best = f64::INFINITY;
    for i in 1..xs.len() {
        let (ax, ay, bx, by) = (xs[i - 1], ys[i - 1], xs[i], ys[i]);
        let (dx, dy) = (bx - ax, by - ay);
        let len2 = dx * dx + dy * dy;
        let t = if len2 > 0.0 {
            (((p[0] - ax) * dx + (p[1] - ay) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        best = best.min((ax + t * dx - p[0]).hypot(ay + t * dy - p[1]));
    }
    best
}

/// Targets hit: closest approaches within the hit radius. The radius is 0.6 m so that a miss
/// lies between it and 1.5 times it (a count that used a wider radius would differ).
#[test]
fn targets_hit_are_the_closest_approaches_within_the_hit_radius() {
    hits(false);
}

#[test]
fn handsim_run_prints_the_targets_hit_within_the_hit_radius() {
    hits(true);
}

fn hits(cli: bool) {
    let preset = "fs-table-5-1-50kmh-2dof";
    let sets = ["driver.hit_radius_m=0.6"];
    let sc = scenario(preset, &sets);
    let out = run(&sc, &|| 0.0);
    let (xs, ys) = (
        out.columns.get("x_m").unwrap(),
        out.columns.get("y_m").unwrap(),
    );
    let misses: Vec<f64> = sc.path_m[1..].iter().map(|p| closest(xs, ys, *p)).collect();
    assert!(
        misses.iter().any(|m| *m > 0.6 && *m <= 0.9),
        "a miss between the radius and 1.5 times it: {misses:?}"
    );
    let hits = misses.iter().filter(|m| **m <= 0.6).count();
    let s = if cli {
        cli_summary(preset, &sets)
    } else {
        serde_json::to_value(&out.summary).unwrap()
    };
    assert_eq!(s["targets_reached"], hits, "{s}");
    assert_eq!(s["targets_total"], misses.len());
    for (got, want) in s["miss_m"].as_array().unwrap().iter().zip(&misses) {
        // the summary rounds to 0.1 mm
        assert!(
            (got.as_f64().unwrap() - want).abs() <= 0.5e-4 + 1e-12,
            "{got} vs {want}"
        );
    }
    // the path was driven to its end: completed if its last target is hit
    assert_eq!(s["completed"], *misses.last().unwrap() <= 0.6, "{s}");
}
