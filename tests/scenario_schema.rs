//! The scenario schema and the validation that reads it: every problem at once, and every
//! numeric key's bounds honoured at, just inside and just outside the boundary.

use handsim_core::presets;
use handsim_core::scenario::schema::{schema, IfAbsent, Key, Ty};
use handsim_core::scenario::{apply_set, Scenario};
use serde_json::{json, Value};

fn preset(name: &str) -> Value {
    serde_json::from_str(presets::get("scenarios", name).unwrap()).unwrap()
}

fn problems(v: Value) -> Vec<String> {
    match Scenario::from_value(v) {
        Ok(_) => vec![],
        Err(e) => e.0.lines().map(str::to_string).collect(),
    }
}

fn set(v: &mut Value, key: &str, value: Value) {
    apply_set(v, &format!("{key}={value}")).unwrap();
}

#[test]
fn a_negative_mass_and_a_zero_speed_are_both_named() {
    let mut s = preset("fs-table-5-1-45kmh-2dof");
    set(&mut s, "vehicle.mass_kg", json!(-3));
    set(&mut s, "speed_kmh", json!(0));
    let p = problems(s);
    assert!(
        p.contains(&"vehicle.mass_kg must be > 0, got -3".to_string()),
        "{p:?}"
    );
    assert!(
        p.contains(&"speed_kmh must be in [1, 400], got 0".to_string()),
        "{p:?}"
    );
    assert_eq!(p.len(), 2, "{p:?}");
}

#[test]
fn unknown_keys_wrong_types_and_bad_options_are_all_reported() {
    let mut s = preset("fs-table-5-1-45kmh-4dof");
    set(&mut s, "vehicle.mass", json!(300));
    set(&mut s, "vehicle.izz_kgm2", json!("big"));
    set(&mut s, "driver.no_rule", json!("never"));
    set(&mut s, "limits.max_roll_deg", json!(100));
    let p = problems(s);
    let want = [
        "vehicle.mass is not a known key",
        "vehicle.izz_kgm2 must be a number, got \"big\"",
        "driver.no_rule must be \"mid_range\" or \"hold\", got \"never\"",
        "limits.max_roll_deg must be in [0.1, 90], got 100",
    ];
    for w in want {
        assert!(p.iter().any(|m| m.starts_with(w)), "{w}: {p:?}");
    }
    assert_eq!(p.len(), want.len(), "{p:?}");
}

#[test]
fn a_key_of_another_manoeuvre_is_refused_by_name() {
    let mut s = preset("carsimed-constant-steer-40kmh");
    set(&mut s, "manoeuvre.period_s", json!(2));
    assert_eq!(
        problems(s),
        ["manoeuvre.period_s does not apply to manoeuvre.kind \"constant_steer\""]
    );
}

#[test]
fn a_laws_keys_and_a_speed_plans_problems_are_all_named() {
    // another law's key, and two problems inside the speed plan
    let mut s = preset("fs-table-5-1-45kmh-2dof");
    set(&mut s, "driver.cross_track_gain_per_s", json!(2));
    set(
        &mut s,
        "driver.speed_plan",
        json!({"max_kmh": -5, "top": 1}),
    );
    let p = problems(s);
    let want = [
        "driver.cross_track_gain_per_s does not apply to driver.kind \"fuzzy_pilot\"",
        "driver.speed_plan.top is not a known key",
        "driver.speed_plan.max_kmh must be > 0 and <= 400, got -5",
    ];
    for w in want {
        assert!(p.iter().any(|m| m.starts_with(w)), "{w}: {p:?}");
    }
    assert_eq!(p.len(), want.len(), "{p:?}");
    // the 4DOF Fuzzy Pilot follows a plan with its fuzzy speed control only
    let mut s = preset("fs-table-5-1-45kmh-4dof");
    set(&mut s, "driver.speed_control", json!(false));
    set(&mut s, "driver.speed_plan", json!({"max_kmh": 60}));
    let p = problems(s);
    assert!(
        p.len() == 1 && p[0].starts_with("driver.speed_plan needs driver.speed_control"),
        "{p:?}"
    );
    // the same plan with pure pursuit, whose PI holds the speed, is fine
    let mut s = preset("fs-table-5-1-45kmh-4dof");
    set(&mut s, "driver.kind", json!("pure_pursuit"));
    set(&mut s, "driver.speed_plan", json!({"max_kmh": 60}));
    assert_eq!(problems(s), Vec::<String>::new());
}

/// Whether a key's `when` conditions hold in `s`.
fn applies(k: &Key, s: &Value) -> bool {
    k.when.iter().all(|(p, vs)| {
        let v = p.split('.').try_fold(s, |o, part| o.get(part));
        v.and_then(Value::as_str).is_some_and(|v| vs.contains(&v))
    })
}

/// A scenario in which `k` is read: the Formula Student 4DOF path, with `k`'s conditions set
/// and every required key they bring filled with its suggested value.
fn base_for(k: &Key) -> Value {
    let mut s = preset("fs-table-5-1-45kmh-4dof");
    // the vehicle preset replaced by its object (a --set inside it resolves it)
    apply_set(&mut s, "vehicle.name=\"Formula Student\"").unwrap();
    for (p, vs) in k.when {
        match (*p, vs[0]) {
            ("manoeuvre.kind", "path") => {}
            ("manoeuvre.kind", kind) => s["manoeuvre"] = json!({ "kind": kind }),
            ("vehicle.tyre.kind", "magic_formula") => {
                s["vehicle"]["tyre"] = json!({"kind": "magic_formula", "magic_formula": {}})
            }
            ("vehicle.tyre.kind", "table") => {
                s["vehicle"]["tyre"] = json!({"kind": "table", "table": "avon"})
            }
            ("vehicle.tyre.kind", kind) => s["vehicle"]["tyre"] = json!({ "kind": kind }),
            (p, v) => set(&mut s, p, json!(v)),
        }
    }
    if s["manoeuvre"]["kind"] != "path" {
        s.as_object_mut().unwrap().remove("driver");
    }
    for r in &schema().keys {
        let missing = r
            .path
            .split('.')
            .try_fold(&s, |o, part| o.get(part))
            .is_none();
        let needed = r.default == IfAbsent::Required || r.path == k.path;
        if let Some(v) = r.suggested.filter(|_| needed && missing && applies(r, &s)) {
            set(&mut s, r.path, json!(v));
        }
    }
    s
}

#[test]
fn every_numeric_key_is_checked_at_its_bounds() {
    let mut checked = 0;
    for k in &schema().keys {
        if !matches!(k.ty, Ty::Number | Ty::Integer) || k.path.contains('[') {
            continue;
        }
        let base = base_for(k);
        assert!(
            problems(base.clone()).is_empty(),
            "{}: base scenario has problems {:?}",
            k.path,
            problems(base.clone())
        );
        let range = k.range_text();
        let refused = |x: f64| {
            // the value as `--set` reads it back (serde_json's float parsing may move an ulp)
            let x: f64 = serde_json::from_str(&json!(x).to_string()).unwrap();
            let mut s = base.clone();
            set(&mut s, k.path, json!(x));
            let msg = format!("{} must be {range}, got {x}", k.path);
            problems(s).contains(&msg)
        };
        let step = |b: f64| {
            if k.ty == Ty::Integer {
                1.0
            } else {
                b.abs().max(1.0) * 1e-6
            }
        };
        if let Some(lo) = k.min {
            assert_eq!(
                refused(lo),
                k.min_exclusive,
                "{} at its minimum {lo}",
                k.path
            );
            assert!(!refused(lo + step(lo)), "{} just above {lo}", k.path);
            assert!(refused(lo - step(lo)), "{} just below {lo}", k.path);
            checked += 1;
        }
        if let Some(hi) = k.max {
            assert!(!refused(hi), "{} at its maximum {hi}", k.path);
            assert!(!refused(hi - step(hi)), "{} just below {hi}", k.path);
            assert!(refused(hi + step(hi)), "{} just above {hi}", k.path);
            checked += 1;
        }
    }
    assert!(checked > 80, "only {checked} bounds checked");
}

#[test]
fn every_default_lies_in_its_range_and_every_option_default_is_an_option() {
    for k in &schema().keys {
        match k.default {
            IfAbsent::Number(d) if k.ty == Ty::NumberChoice => assert!(
                k.options.iter().any(|(o, _)| o.parse::<f64>() == Ok(d)),
                "{}",
                k.path
            ),
            IfAbsent::Number(d) => assert!(k.in_range(d), "{}: {d}", k.path),
            IfAbsent::Text(t) if k.ty == Ty::Choice => {
                assert!(k.options.iter().any(|(o, _)| *o == t), "{}: {t}", k.path)
            }
            _ => {}
        }
        if let Some(s) = k.suggested {
            assert!(k.in_range(s), "{}: suggested {s}", k.path);
        }
    }
}

#[test]
fn the_schema_json_has_the_contract_fields_for_every_key() {
    let v: Value = serde_json::from_str(&schema().to_json()).unwrap();
    let o = v.as_object().unwrap();
    assert_eq!(o.len(), schema().keys.len());
    for (path, k) in o {
        for field in ["type", "unit", "default", "description"] {
            assert!(k.get(field).is_some(), "{path} lacks {field}");
        }
        let t = k["type"].as_str().unwrap();
        if t == "choice" || t == "preset" {
            assert!(
                !k["options"].as_array().unwrap().is_empty(),
                "{path} has no options"
            );
        }
    }
    assert_eq!(o["vehicle.mass_kg"]["unit"], "kg");
    assert_eq!(o["speed_kmh"]["min"], 1.0);
    assert_eq!(o["speed_kmh"]["max"], 400.0);
    let tyres: Vec<&str> = o["vehicle.tyre.table"]["options"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["value"].as_str().unwrap())
        .collect();
    assert_eq!(tyres, presets::names("tyres"));
}

/// `vehicle.tyre.scale_front` multiplies the front table's forces: at the first sample (slip =
/// steer, the car not yet turning) the front force is 0.9 times the unscaled one, to rounding
/// (the table interpolates linearly in its values); a rear scale leaves it as it is.
#[test]
fn a_tyre_scale_multiplies_the_tables_forces() {
    let first = |sets: &[&str]| {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        let text = presets::get("scenarios", "handsim-default-constant-steer").unwrap();
        let mut v: Value = serde_json::from_str(text).unwrap();
        set(
            &mut v,
            "vehicle.tyre",
            json!({"kind": "table", "table": "avon"}),
        );
        set(&mut v, "duration_s", json!(0.1));
        let o = handsim_core::run_json(&v.to_string(), &sets, &|| 0.0).unwrap();
        o.columns.get("fy_front_n").unwrap()[0]
    };
    let f = first(&[]);
    assert!(f.abs() > 100.0, "{f}");
    let scaled = first(&["vehicle.tyre.scale_front=0.9"]);
    assert!((scaled / f - 0.9).abs() < 1e-12, "{scaled} vs {f}");
    assert_eq!(first(&["vehicle.tyre.scale_rear=0.8"]), f);
}

/// `esc` brakes under an open-loop steer in 4DOF only, and never on a path.
#[test]
fn esc_is_for_open_loop_4dof_runs() {
    let mut s = preset("carsimed-constant-steer-40kmh");
    set(&mut s, "esc", json!({}));
    assert_eq!(problems(s.clone()), Vec::<String>::new());
    set(&mut s, "model", json!("2dof"));
    assert!(problems(s)
        .iter()
        .any(|p| p.starts_with("esc needs the 4dof or 6dof model")));
    let mut s = preset("fs-table-5-1-45kmh-4dof");
    set(&mut s, "esc", json!({}));
    assert!(problems(s)
        .iter()
        .any(|p| p.starts_with("esc is for open-loop manoeuvres")));
    let mut s = preset("carsimed-constant-steer-40kmh");
    set(&mut s, "esc", json!({"fis": "path-2dof"}));
    assert!(problems(s)
        .iter()
        .any(|p| p.contains("needs input YawError")));
}

/// D1 has no speed rules: speed control with it needs `driver.speed_controller = "pi"`, and the
/// message says so; with the PI the pilot holds the speed on the 4DOF car (a smoke test of the
/// wiring: the PI itself is the geometric laws', checked in tests/drivers.rs).
#[test]
fn speed_control_with_a_system_without_speed_rules_takes_the_pi() {
    let mut s = preset("fs-table-5-1-45kmh-4dof");
    set(&mut s, "driver.fis", json!("path-2dof"));
    set(&mut s, "driver.speed_control", json!(true));
    let p = problems(s.clone());
    assert!(
        p.iter()
            .any(|p| p.contains("needs a fuzzy system with input SpeedError")
                && p.contains("driver.speed_controller \"pi\"")),
        "{p:?}"
    );
    set(&mut s, "driver.speed_controller", json!("pi"));
    assert_eq!(problems(s.clone()), Vec::<String>::new());
    let sc = handsim_core::scenario::Scenario::from_value(s).unwrap();
    let out = handsim_core::run::run(&sc, &|| 0.0);
    let speed = out.columns.get("speed_kmh").unwrap();
    let slowest = speed.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(slowest > 44.0, "the speed held: slowest {slowest} km/h");
    assert!(out
        .columns
        .get("throttle")
        .unwrap()
        .iter()
        .any(|&t| t > 0.0));
}

/// Physics, not the schema, says these quantities must be positive: a mass, an inertia, a
/// track, a radius, a stiffness, a friction coefficient, a duration or a radius to hit can't be
/// 0 or negative. The list is written here by hand, so a bound dropped from the schema (or
/// one that let 0 through) fails it: 0 and a negative value are each refused with a message
/// naming the key, the range and the value, and a small positive value is accepted.
#[test]
fn quantities_physics_needs_positive_refuse_zero_and_negative_values() {
    const POSITIVE: &[&str] = &[
        "vehicle.mass_kg",
        "vehicle.izz_kgm2",
        "vehicle.ixx_kgm2",
        "vehicle.iyy_kgm2",
        "vehicle.track_front_m",
        "vehicle.track_rear_m",
        "vehicle.wheel_radius_m",
        "vehicle.steering_ratio",
        "vehicle.road_friction",
        "vehicle.wheel_inertia_kgm2",
        "vehicle.tyre.cornering_stiffness_front_n_per_rad",
        "vehicle.tyre.cornering_stiffness_rear_n_per_rad",
        "vehicle.tyre.magic_formula.mu",
        "vehicle.tyre.magic_formula.fz_nominal_n",
        "vehicle.suspension.ride_rate_front_n_per_m",
        "vehicle.suspension.ride_rate_rear_n_per_m",
        "duration_s",
        "driver.hit_radius_m",
        "driver.reach_radius_m",
        "driver.speed_plan.lat_acc_max_mps2",
    ];
    let sc = schema();
    for path in POSITIVE {
        let k = sc
            .keys
            .iter()
            .find(|k| k.path == *path)
            .unwrap_or_else(|| panic!("{path} is not a key"));
        let base = base_for(k);
        for bad in [0.0, -1.0] {
            let mut s = base.clone();
            set(&mut s, path, json!(bad));
            let p = problems(s);
            let head = format!("{path} must be > 0");
            let tail = format!(", got {bad}");
            assert!(
                p.iter().any(|m| m.starts_with(&head) && m.ends_with(&tail)),
                "{path} = {bad}: {p:?}"
            );
        }
        let mut s = base.clone();
        set(&mut s, path, json!(0.01));
        assert!(
            !problems(s.clone()).iter().any(|m| m.starts_with(path)),
            "{path} = 0.01: {:?}",
            problems(s)
        );
    }
}
