//! The standard handling tests against closed forms of the linear car (HANDSIM's default car,
//! linear tyres, 2DOF), and the sine-with-dwell figures recomputed here from the runs' channels.

use handsim_core::handling::{run_test, Outcome};
use handsim_core::presets;
use handsim_core::scenario::Scenario;
use handsim_core::tyre::G_MPS2;

const LINEAR: &str = "handsim-default-constant-steer";
/// The car's yaw inertia here: the Data Entry screen prints 2500 kg m² (kept so in the preset),
/// whose slow yaw mode does not settle within the tests' runs; 250, the likely intended value,
/// does, and the closed forms below hold for any inertia once settled.
const IZZ: &str = "vehicle.izz_kgm2=250";

fn test(name: &str, sets: &[&str], params: &[(&str, f64)]) -> Outcome {
    let sets: Vec<String> = std::iter::once(IZZ)
        .chain(sets.iter().copied())
        .map(|s| s.to_string())
        .collect();
    let params: Vec<(String, f64)> = params.iter().map(|(k, v)| (k.to_string(), *v)).collect();
    run_test(
        name,
        presets::get("scenarios", LINEAR).unwrap(),
        &sets,
        &params,
    )
    .unwrap()
}

fn metric(o: &Outcome, k: &str) -> f64 {
    o.metrics[k]
        .as_f64()
        .unwrap_or_else(|| panic!("{k}: {:?}", o.metrics[k]))
}

/// The linear car: m, Izz, a, b, Cf, Cr (per axle).
struct Linear {
    m: f64,
    izz: f64,
    a: f64,
    b: f64,
    cf: f64,
    cr: f64,
}

fn linear_car() -> Linear {
    let sc =
        Scenario::from_json(presets::get("scenarios", LINEAR).unwrap(), &[IZZ.into()]).unwrap();
    let v = &sc.vehicle;
    let (cf, cr) = v.axle_cornering_stiffness_n_per_rad();
    Linear {
        m: v.mass_kg,
        izz: v.izz_kgm2,
        a: v.a_m,
        b: v.b_m,
        cf,
        cr,
    }
}

impl Linear {
    fn l(&self) -> f64 {
        self.a + self.b
    }
    /// K = m/L (b/Cf − a/Cr), rad per m/s²
    fn k(&self) -> f64 {
        self.m / self.l() * (self.b / self.cf - self.a / self.cr)
    }
    /// The lateral/yaw equations ẋ = A x + B δ in (v, r) at speed u.
    fn ab(&self, u: f64) -> ([[f64; 2]; 2], [f64; 2]) {
        let (m, i, a, b, cf, cr) = (self.m, self.izz, self.a, self.b, self.cf, self.cr);
        (
            [
                [-(cf + cr) / (m * u), -(a * cf - b * cr) / (m * u) - u],
                [
                    -(a * cf - b * cr) / (i * u),
                    -(a * a * cf + b * b * cr) / (i * u),
                ],
            ],
            [cf / m, a * cf / i],
        )
    }
}

/// On a 100 m circle: the closed form takes cos δ as 1, and on the default 40 m circle the
/// steer (about 3.6°) makes the model's K 1 % larger than it (K is a small difference of the
/// axles' b/Cf and a/Cr); at 100 m, 1.4°, the difference is under 0.2 %.
#[test]
fn iso4138_understeer_gradient_is_the_linear_cars() {
    let o = test("iso4138-constant-radius", &[], &[("radius_m", 100.0)]);
    let want = linear_car().k().to_degrees() * G_MPS2;
    let got = metric(&o, "understeer_gradient_deg_per_g");
    assert!((got / want - 1.0).abs() < 0.01, "{got} vs {want} deg/g");
    // √(L/K) in km/h: half K's tolerance
    let car = linear_car();
    let vch = (car.l() / car.k()).sqrt() * 3.6;
    let got = metric(&o, "characteristic_speed_kmh");
    assert!((got / vch - 1.0).abs() < 0.005, "{got} vs {vch} km/h");
    assert!(o.metrics.get("critical_speed_kmh").is_none());
    // and by the constant-steer-angle method
    let got = metric(&o, "understeer_gradient_constant_steer_deg_per_g");
    assert!(
        (got / want - 1.0).abs() < 0.01,
        "constant steer: {got} vs {want} deg/g"
    );
}

#[test]
fn iso7401_step_steady_yaw_gain_is_u_over_l_plus_k_u2() {
    let car = linear_car();
    for speed in [40.0, 80.0] {
        let o = test("iso7401-step", &[&format!("speed_kmh={speed}")], &[]);
        let u = speed / 3.6;
        let want = u / (car.l() + car.k() * u * u);
        let got = metric(&o, "yaw_rate_gain_ss_per_s");
        assert!(
            (got / want - 1.0).abs() < 0.005,
            "{speed} km/h: {got} vs {want}"
        );
        // the steer was sized for 4 m/s²
        assert!((metric(&o, "lat_acc_ss_mps2") - 4.0).abs() < 0.1);
    }
}

/// The linear model's response to the test's steer (a ramp at the steering-wheel rate to δ,
/// then held), integrated here with RK4 at 10 µs, and its yaw-rate response times.
#[test]
fn iso7401_step_response_times_are_the_linear_models() {
    let car = linear_car();
    let speed = 80.0;
    let o = test("iso7401-step", &[&format!("speed_kmh={speed}")], &[]);
    let u: f64 = speed / 3.6;
    let delta = metric(&o, "steer_deg").to_radians();
    let ramp = metric(&o, "swa_deg").abs() / 400.0;
    let t50 = metric(&o, "t50_s");
    let t_start = t50 - ramp / 2.0;
    let (a, b) = car.ab(u);
    let steer = |t: f64| delta * ((t - t_start) / ramp).clamp(0.0, 1.0);
    let f = |t: f64, x: [f64; 2]| {
        let d = steer(t);
        [
            a[0][0] * x[0] + a[0][1] * x[1] + b[0] * d,
            a[1][0] * x[0] + a[1][1] * x[1] + b[1] * d,
        ]
    };
    let h = 1e-5;
    let (mut t, mut x) = (0.0, [0.0, 0.0]);
    let (mut ts, mut rs) = (vec![0.0], vec![0.0]);
    while t < t_start + ramp + 5.0 {
        let k1 = f(t, x);
        let k2 = f(
            t + h / 2.0,
            [x[0] + h / 2.0 * k1[0], x[1] + h / 2.0 * k1[1]],
        );
        let k3 = f(
            t + h / 2.0,
            [x[0] + h / 2.0 * k2[0], x[1] + h / 2.0 * k2[1]],
        );
        let k4 = f(t + h, [x[0] + h * k3[0], x[1] + h * k3[1]]);
        for i in 0..2 {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        t += h;
        ts.push(t);
        rs.push(x[1]);
    }
    let r_ss = rs[rs.len() - 1];
    // the first time the yaw rate reaches 90 % of its steady value, and its peak
    let i90 = rs.iter().position(|&r| r >= 0.9 * r_ss).unwrap();
    let w = (0.9 * r_ss - rs[i90 - 1]) / (rs[i90] - rs[i90 - 1]);
    let t90 = ts[i90 - 1] + w * h;
    let want_response = t90 - t50;
    let got = metric(&o, "yaw_rate_response_time_s");
    assert!(
        (got / want_response - 1.0).abs() < 0.02,
        "{got} vs {want_response} s"
    );
    let (ip, rp) = rs.iter().enumerate().fold(
        (0, f64::MIN),
        |acc, (i, &r)| if r > acc.1 { (i, r) } else { acc },
    );
    if rp > r_ss * 1.001 {
        let want_peak = ts[ip] - t50;
        let got = metric(&o, "yaw_rate_peak_response_time_s");
        assert!(
            (got / want_peak - 1.0).abs() < 0.02,
            "{got} vs {want_peak} s"
        );
        let want_over = (rp / r_ss - 1.0) * 100.0;
        assert!(
            (metric(&o, "yaw_rate_overshoot_pct") - want_over).abs() < 0.02 * want_over.max(1.0)
        );
    }
}

/// H(jω) = C (jωI − A)⁻¹ B of the linear model: yaw rate over steer.
#[test]
fn iso7401_frequency_response_is_the_linear_transfer_function() {
    let car = linear_car();
    let speed = 80.0;
    let o = test("iso7401-frequency", &[&format!("speed_kmh={speed}")], &[]);
    let (a, b) = car.ab(speed / 3.6);
    for p in o.metrics["bode"].as_array().unwrap() {
        let hz = p["hz"].as_f64().unwrap();
        let w = 2.0 * std::f64::consts::PI * hz;
        // (jω I − A) = [[p, q], [r, s]] with complex p and s
        let (p11, q, r, p22) = ((-a[0][0], w), -a[0][1], -a[1][0], (-a[1][1], w));
        let mul = |x: (f64, f64), y: (f64, f64)| (x.0 * y.0 - x.1 * y.1, x.0 * y.1 + x.1 * y.0);
        let det = {
            let d = mul(p11, p22);
            (d.0 - q * r, d.1)
        };
        // yaw rate = (p11 b1 − r b0) / det
        let num = (p11.0 * b[1] - r * b[0], p11.1 * b[1]);
        let den2 = det.0 * det.0 + det.1 * det.1;
        let h = (
            (num.0 * det.0 + num.1 * det.1) / den2,
            (num.1 * det.0 - num.0 * det.1) / den2,
        );
        let gain = (h.0 * h.0 + h.1 * h.1).sqrt();
        let phase = h.1.atan2(h.0).to_degrees();
        let got_gain = p["yaw_rate_gain_per_s"].as_f64().unwrap();
        let got_phase = p["yaw_rate_phase_deg"].as_f64().unwrap();
        assert!(
            (got_gain / gain - 1.0).abs() < 0.01,
            "{hz} Hz: gain {got_gain} vs {gain}"
        );
        assert!(
            (got_phase - phase).abs() < 1.0,
            "{hz} Hz: phase {got_phase} vs {phase}"
        );
    }
}

/// The regulation's figures recomputed from each run's channels by a helper of this test: the
/// yaw-rate peak as the extreme of the yaw rate between the steer's reversal and the end of the
/// dwell, the ratios at COS + 1.00 s and + 1.75 s, the displacement at BOS + 1.07 s.
#[test]
fn sine_with_dwell_figures_recomputed_from_the_channels() {
    let o = test("sine-with-dwell", &["speed_kmh=80"], &[]);
    let series = o.metrics["series"].as_array().unwrap();
    assert_eq!(series.len(), o.runs.len() - 1);
    let (bos, f) = (0.5, 0.7);
    let cos = bos + 1.0 / f + 0.5;
    let lerp = |t: &[f64], y: &[f64], at: f64| {
        let i = t.iter().position(|&x| x >= at).unwrap();
        if t[i] == at {
            return y[i];
        }
        y[i - 1] + (y[i] - y[i - 1]) * (at - t[i - 1]) / (t[i] - t[i - 1])
    };
    for (row, (_, run)) in series.iter().zip(&o.runs[1..]) {
        let t = run.columns.get("t_s").unwrap();
        let r = run.columns.get("yaw_rate_degps").unwrap();
        let y = run.columns.get("y_m").unwrap();
        let window = t
            .iter()
            .zip(r)
            .filter(|(ti, _)| **ti >= bos + 0.5 / f && **ti <= bos + 0.75 / f + 0.5);
        let peak = window.map(|(_, v)| *v).fold(f64::INFINITY, f64::min);
        let r1 = lerp(t, r, cos + 1.0) / peak * 100.0;
        let r175 = lerp(t, r, cos + 1.75) / peak * 100.0;
        let lat = lerp(t, y, bos + 1.07) - lerp(t, y, bos);
        let got = |k: &str| row[k].as_f64().unwrap();
        assert!(
            (got("yaw_rate_peak_degps") - peak).abs() <= 1e-9 * peak.abs(),
            "{row}"
        );
        assert!(
            (got("yaw_rate_ratio_1s_pct") - r1).abs() <= 1e-9 * r1.abs().max(1.0),
            "{row}"
        );
        assert!(
            (got("yaw_rate_ratio_175s_pct") - r175).abs() <= 1e-9 * r175.abs().max(1.0),
            "{row}"
        );
        assert!(
            (got("lateral_displacement_107s_m") - lat).abs() <= 1e-9 * lat.abs().max(1.0),
            "{row}"
        );
    }
    // A: 0.3 g in the slowly increasing steer
    let slow = &o.runs[0].1;
    let ay = slow.columns.get("lat_acc_mps2").unwrap();
    let swa = slow.columns.get("swa_deg").unwrap();
    let i = ay.iter().position(|&a| a >= 0.3 * G_MPS2).unwrap();
    let w = (0.3 * G_MPS2 - ay[i - 1]) / (ay[i] - ay[i - 1]);
    let a = swa[i - 1] + w * (swa[i] - swa[i - 1]);
    assert!((metric(&o, "amplitude_a_deg") - a).abs() < 1e-9 * a);
}

#[test]
fn every_test_runs_on_the_thesis_cars_and_says_what_it_needs() {
    for preset in [
        "fs-table-5-1-45kmh-4dof",
        "carsimed-constant-steer-40kmh",
        "b1-passenger-path-50kmh-4dof",
    ] {
        for (name, _) in handsim_core::handling::TESTS {
            let o = run_test(name, presets::get("scenarios", preset).unwrap(), &[], &[]);
            let o = o.unwrap_or_else(|e| panic!("{name} on {preset}: {e}"));
            assert!(
                !o.runs.is_empty() && !o.metrics.is_empty(),
                "{name} {preset}"
            );
        }
    }
    // an unknown test and an unknown parameter are named
    let text = presets::get("scenarios", LINEAR).unwrap();
    let e = run_test("iso9999", text, &[], &[]).err().unwrap();
    assert!(e.contains("iso7401-step"), "{e}");
    let e = run_test("iso7401-step", text, &[], &[("radius_m".into(), 3.0)])
        .err()
        .unwrap();
    assert!(
        e.contains("radius_m") && e.contains("swa_rate_degps"),
        "{e}"
    );
}
