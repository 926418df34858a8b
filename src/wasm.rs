//! The wasm binding: a thin layer over `run`. A scenario (JSON text) comes in; the result goes
//! out as one JS object `{names, columns: [Float64Array...], summary}`. Each Float64Array is a
//! JS-owned copy that the worker transfers (not copies) to the page.
#![cfg(target_arch = "wasm32")]

use crate::run::Keep;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    // the global `performance` of the window or the worker (sub-millisecond; Date.now() is
    // whole milliseconds, too coarse for the run times in the summary)
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn performance_now() -> f64;
}

fn now_ms() -> f64 {
    performance_now()
}

fn set(obj: &js_sys::Object, key: &str, v: &JsValue) -> Result<(), JsValue> {
    js_sys::Reflect::set(obj, &JsValue::from_str(key), v).map(|_| ())
}

/// Runs a scenario. Throws a JS Error with a message a person can act on for bad input.
#[wasm_bindgen]
pub fn run_scenario(scenario_json: &str) -> Result<JsValue, JsValue> {
    run_to_js(scenario_json, Keep::Channels)
}

/// `run_scenario` with the summary and only the channels that draw the path and the car
/// (`run::PATH_CHANNELS`): the page's live re-runs while a target or a slider moves.
#[wasm_bindgen]
pub fn run_scenario_path(scenario_json: &str) -> Result<JsValue, JsValue> {
    run_to_js(scenario_json, Keep::Path)
}

/// The summary of one sweep point (`sweep::point`: the scenario with `key` set to `value`,
/// and a path's time limit scaled with 1/speed in a speed sweep), as `handsim sweep` runs it.
#[wasm_bindgen]
pub fn sweep_point_summary(scenario_json: &str, key: &str, value: f64) -> Result<JsValue, JsValue> {
    let sc = crate::sweep::point(scenario_json, &[], key, value)
        .map_err(|e| JsValue::from(js_sys::Error::new(&e.0)))?;
    let out = crate::run::run_keeping(&sc, &now_ms, Keep::Summary);
    let summary =
        serde_json::to_string(&out.summary).map_err(|e| JsValue::from_str(&e.to_string()))?;
    js_sys::JSON::parse(&summary)
}

/// The scenario with `driver.kind = kind` and without the driver keys of other laws, as JSON
/// (`compare::with_driver`: what `handsim compare` runs for that driver).
#[wasm_bindgen]
pub fn scenario_for_driver(scenario_json: &str, kind: &str) -> Result<String, JsValue> {
    let js_err = |m: String| JsValue::from(js_sys::Error::new(&m));
    let root: serde_json::Value = serde_json::from_str(scenario_json)
        .map_err(|e| js_err(format!("scenario is not valid JSON: {e}")))?;
    let v = crate::compare::with_driver(root, kind).map_err(|e| js_err(e.0))?;
    Ok(v.to_string())
}

/// The standard handling tests as JSON: [{name, label}].
#[wasm_bindgen]
pub fn handling_tests() -> String {
    let list: Vec<serde_json::Value> = crate::handling::TESTS
        .iter()
        .map(|(n, l)| serde_json::json!({"name": n, "label": l}))
        .collect();
    serde_json::Value::Array(list).to_string()
}

/// Runs standard test `name` (`handsim test`) on the scenario with `params_json` ({key:
/// number}); returns {outcome: the CLI's JSON object, runs: [{label, names, columns}]} with
/// the channels the test's plots draw.
#[wasm_bindgen]
pub fn handling_test(
    name: &str,
    scenario_json: &str,
    params_json: &str,
) -> Result<JsValue, JsValue> {
    let js_err = |m: String| JsValue::from(js_sys::Error::new(&m));
    let params: serde_json::Map<String, serde_json::Value> = serde_json::from_str(params_json)
        .map_err(|e| js_err(format!("test parameters are not a JSON object: {e}")))?;
    let params: Vec<(String, f64)> = params
        .into_iter()
        .map(|(k, v)| {
            v.as_f64()
                .map(|x| (k.clone(), x))
                .ok_or_else(|| js_err(format!("test parameter {k} must be a number, got {v}")))
        })
        .collect::<Result<_, _>>()?;
    let out = crate::handling::run_test(name, scenario_json, &[], &params).map_err(js_err)?;
    let obj = js_sys::Object::new();
    set(
        &obj,
        "outcome",
        &js_sys::JSON::parse(&out.to_json().to_string())?,
    )?;
    let runs = js_sys::Array::new();
    const PLOTTED: [&str; 7] = [
        "t_s",
        "x_m",
        "y_m",
        "yaw_deg",
        "yaw_rate_degps",
        "lat_acc_mps2",
        "steer_deg",
    ];
    for (label, run) in &out.runs {
        let r = js_sys::Object::new();
        set(&r, "label", &JsValue::from_str(label))?;
        let names = js_sys::Array::new();
        let cols = js_sys::Array::new();
        for n in PLOTTED {
            if let Some(c) = run.columns.get(n) {
                names.push(&JsValue::from_str(n));
                cols.push(&js_sys::Float64Array::from(c));
            }
        }
        set(&r, "names", &names)?;
        set(&r, "columns", &cols)?;
        runs.push(&r);
    }
    set(&obj, "runs", &runs)?;
    Ok(obj.into())
}

fn run_to_js(scenario_json: &str, keep: Keep) -> Result<JsValue, JsValue> {
    let out = crate::run_json_keeping(scenario_json, &[], &now_ms, keep)
        .map_err(|e| JsValue::from(js_sys::Error::new(&e.0)))?;
    let obj = js_sys::Object::new();
    let names = js_sys::Array::new();
    let cols = js_sys::Array::new();
    for (n, c) in out.columns.names.iter().zip(&out.columns.data) {
        names.push(&JsValue::from_str(n));
        cols.push(&js_sys::Float64Array::from(c.as_slice()));
    }
    set(&obj, "names", &names)?;
    set(&obj, "columns", &cols)?;
    let summary =
        serde_json::to_string(&out.summary).map_err(|e| JsValue::from_str(&e.to_string()))?;
    set(&obj, "summary", &js_sys::JSON::parse(&summary)?)?;
    Ok(obj.into())
}

/// Benchmark: ns per evaluation of the 4DOF right-hand side (`bench::rhs_4dof`, `n` times),
/// timed here in wasm as examples/bench_runs.rs times it natively.
#[wasm_bindgen]
pub fn bench_rhs_4dof(n: u32) -> f64 {
    let t0 = now_ms();
    let s = crate::bench::rhs_4dof(n as usize);
    let ns = (now_ms() - t0) * 1e6 / n.max(1) as f64;
    // the checksum keeps the loop; it is finite for these states
    if s.is_finite() {
        ns
    } else {
        f64::NAN
    }
}

/// Validates a scenario without running it: `null` when valid, else the error message.
#[wasm_bindgen]
pub fn validate_scenario(scenario_json: &str) -> Option<String> {
    crate::scenario::Scenario::from_json(scenario_json, &[])
        .err()
        .map(|e| e.0)
}

/// The scenario schema (`handsim schema`): every key with its type, unit, default, range or
/// options, label and description, as JSON text.
#[wasm_bindgen]
pub fn scenario_schema() -> String {
    crate::scenario::schema::schema().to_json()
}

/// The output channels (`handsim channels`): name, unit, label, models and when each is
/// recorded, as JSON text.
#[wasm_bindgen]
pub fn channel_table() -> String {
    crate::channels::to_json()
}

/// The Fuzzy Pilot's variables by name, as JSON `{name: {unit, meaning}}` (the .fis format
/// has neither): what the driver feeds to and reads from the system.
#[wasm_bindgen]
pub fn pilot_variables() -> String {
    let m: serde_json::Map<String, serde_json::Value> = crate::driver::fuzzy_pilot::VARIABLES
        .iter()
        .map(|(n, u, d)| (n.to_string(), serde_json::json!({"unit": u, "meaning": d})))
        .collect();
    serde_json::Value::Object(m).to_string()
}

/// The text of a preset (kind: "scenarios", "vehicles", "tyres", "fis"), or undefined.
#[wasm_bindgen]
pub fn preset(kind: &str, name: &str) -> Option<String> {
    crate::presets::get(kind, name).map(str::to_string)
}

/// Names of the presets of one kind.
#[wasm_bindgen]
pub fn preset_names(kind: &str) -> Vec<String> {
    crate::presets::names(kind)
        .into_iter()
        .map(String::from)
        .collect()
}

/// Parses a `.fis` text and returns a description for the page's fuzzy panel:
/// `{ok, problems:[{line,message}], warnings, system}` (`fuzzy::description::describe`).
#[wasm_bindgen]
pub fn fis_describe(text: &str) -> String {
    use crate::fuzzy::Fis;
    let lines = |p: &[crate::fuzzy::FisProblem]| {
        p.iter()
            .map(|x| serde_json::json!({"line": x.line, "message": x.message}))
            .collect::<Vec<_>>()
    };
    match Fis::read_any(text) {
        Err(p) => serde_json::json!({"ok": false, "problems": lines(&p)}).to_string(),
        Ok((f, w)) => serde_json::json!({
            "ok": true, "problems": [], "warnings": lines(&w),
            "system": crate::fuzzy::description::describe(&f),
        })
        .to_string(),
    }
}

/// Checks an edited description as `handsim fis check` checks a file
/// (`fuzzy::description::edit`): `{ok, problems:[{place,message}], text, system}`.
#[wasm_bindgen]
pub fn fis_edit(description_json: &str) -> String {
    match serde_json::from_str::<serde_json::Value>(description_json) {
        Ok(d) => crate::fuzzy::description::edit(&d).to_string(),
        Err(e) => serde_json::json!({"ok": false, "problems": [{"place": "", "message": format!("not JSON: {e}")}]}).to_string(),
    }
}

/// A system (any format `Fis::read_any` takes) as `.fis` or fuzzylite FLL text.
#[wasm_bindgen]
pub fn fis_convert(text: &str, to: &str) -> Result<String, JsValue> {
    let js_err = |m: String| JsValue::from(js_sys::Error::new(&m));
    let f = crate::fuzzy::Fis::read_any(text)
        .map(|r| r.0)
        .map_err(|p| js_err(crate::fuzzy::fis::problems_to_string(&p)))?;
    match to {
        "fis" => Ok(f.to_fis_string()),
        "fll" => crate::fuzzy::fll::to_fll(&f).map_err(js_err),
        _ => Err(js_err(format!(
            "fis_convert: to must be fis or fll, got {to}"
        ))),
    }
}

/// The editor's choices: the methods' values and the membership function types
/// (`fuzzy::description::options`).
#[wasm_bindgen]
pub fn fis_options() -> String {
    crate::fuzzy::description::options().to_string()
}

/// The scenarios of a tuning: the scenario at each of `speeds_kmh` (a path's time limit
/// scaled with 1/speed, as a speed sweep sets it), or as it is if there are none; each checked
/// to be a path driven by the Fuzzy Pilot.
fn tuning_scenarios(
    scenario_json: &str,
    speeds_kmh: &[f64],
) -> Result<Vec<crate::scenario::Scenario>, JsValue> {
    let js_err = |m: String| JsValue::from(js_sys::Error::new(&m));
    let mut out = Vec::new();
    let mut names = Vec::new();
    if speeds_kmh.is_empty() {
        out.push(
            crate::scenario::Scenario::from_json(scenario_json, &[]).map_err(|e| js_err(e.0))?,
        );
        names.push("the scenario".to_string());
    }
    for &v in speeds_kmh {
        out.push(
            crate::sweep::point(scenario_json, &[], "speed_kmh", v)
                .map_err(|e| js_err(format!("at {v} km/h: {}", e.0)))?,
        );
        names.push(format!("the scenario at {v} km/h"));
    }
    crate::tune::check_scenarios(&out, &names).map_err(js_err)?;
    Ok(out)
}

/// What the page's Tune form offers, from the core: the searches
/// (`{methods: [{value, label}]}`) and the cost's default miss penalty, s/m.
#[wasm_bindgen]
pub fn tune_options() -> String {
    let methods: Vec<serde_json::Value> = crate::tune::Method::ALL
        .iter()
        .map(|m| serde_json::json!({ "value": m.name(), "label": m.label() }))
        .collect();
    serde_json::json!({
        "methods": methods,
        "miss_penalty_s_per_m": crate::tune::MISS_PENALTY_S_PER_M,
        "unfinished_penalty_s": crate::tune::UNFINISHED_PENALTY_S,
    })
    .to_string()
}

/// The closed-loop cost of `tune::drive_cost` for one system (`.fis` text) on the scenario at
/// each speed, with `miss_penalty_s_per_m`: what each of the page's workers computes for its
/// share of a generation.
#[wasm_bindgen]
pub fn tune_cost(
    scenario_json: &str,
    speeds_kmh: &[f64],
    fis_text: &str,
    miss_penalty_s_per_m: f64,
) -> Result<f64, JsValue> {
    let scenarios = tuning_scenarios(scenario_json, speeds_kmh)?;
    let fis = crate::fuzzy::Fis::read_any(fis_text)
        .map(|r| r.0)
        .map_err(|p| {
            JsValue::from(js_sys::Error::new(&crate::fuzzy::fis::problems_to_string(
                &p,
            )))
        })?;
    if !(miss_penalty_s_per_m >= 0.0 && miss_penalty_s_per_m.is_finite()) {
        return Err(JsValue::from(js_sys::Error::new(&format!(
            "the miss penalty must be a number of seconds per metre >= 0, got {miss_penalty_s_per_m}"
        ))));
    }
    Ok(crate::tune::drive_cost(
        &fis,
        &scenarios,
        miss_penalty_s_per_m,
    ))
}

/// A tuning in progress (a `tune::Search` over `tune::Encoding`): the page asks it for a
/// generation of systems, costs them on its workers and tells it the costs, as `handsim tune`
/// does on its cores; the same seed and budget give the same result.
#[wasm_bindgen]
pub struct Tuner {
    enc: crate::tune::Encoding,
    search: Box<dyn crate::tune::Search + Send>,
    name: String,
}

#[wasm_bindgen]
impl Tuner {
    /// `options_json`: `{budget, seed, membership_functions, rule_weights, output_scale,
    /// method, population}` (method "de" or "cmaes"; population 0 for the method's default).
    #[wasm_bindgen(constructor)]
    pub fn new(
        fis_text: &str,
        scenario_json: &str,
        speeds_kmh: &[f64],
        options_json: &str,
    ) -> Result<Tuner, JsValue> {
        let js_err = |m: String| JsValue::from(js_sys::Error::new(&m));
        tuning_scenarios(scenario_json, speeds_kmh)?;
        let fis = crate::fuzzy::Fis::read_any(fis_text)
            .map(|r| r.0)
            .map_err(|p| js_err(crate::fuzzy::fis::problems_to_string(&p)))?;
        let o: serde_json::Value = serde_json::from_str(options_json)
            .map_err(|e| js_err(format!("tuning options are not JSON: {e}")))?;
        let flag = |k: &str, d: bool| o.get(k).and_then(|v| v.as_bool()).unwrap_or(d);
        let whole = |k: &str, d: u64| o.get(k).and_then(|v| v.as_u64()).unwrap_or(d);
        let method = match o.get("method").and_then(|v| v.as_str()) {
            None => crate::tune::Method::default(),
            Some(m) => crate::tune::Method::from_name(m)
                .ok_or_else(|| js_err(format!("unknown tuning method '{m}'")))?,
        };
        let opts = crate::tune::TuneOptions {
            budget: whole("budget", 600).max(1) as usize,
            seed: whole("seed", 1),
            membership_functions: flag("membership_functions", true),
            rule_weights: flag("rule_weights", false),
            output_scale: flag("output_scale", false),
            population: whole("population", 0) as usize,
            method,
        };
        let enc = crate::tune::Encoding::new(&fis, &opts);
        if enc.dim() == 0 {
            return Err(js_err("nothing to tune: switch on the membership functions, the rule weights or the output scale".into()));
        }
        let search =
            crate::tune::new_search(&enc.start(), &enc.lower, &enc.upper, &enc.spread, &opts);
        Ok(Tuner {
            enc,
            search,
            name: format!("{}-tuned", fis.name),
        })
    }

    /// The next generation to cost, as `.fis` texts (empty when the budget is spent).
    pub fn ask(&mut self) -> Vec<String> {
        let enc = &self.enc;
        self.search
            .ask()
            .iter()
            .map(|x| enc.decode(x).to_fis_string())
            .collect()
    }

    /// The costs of the generation asked for, in its order.
    pub fn tell(&mut self, costs: &[f64]) -> Result<(), JsValue> {
        if costs.len() != self.search.ask().len() {
            return Err(JsValue::from(js_sys::Error::new(
                "one cost per system asked for",
            )));
        }
        self.search.tell(costs);
        Ok(())
    }

    pub fn evaluations(&self) -> usize {
        self.search.evaluations()
    }
    pub fn dim(&self) -> usize {
        self.enc.dim()
    }
    pub fn cost_start(&self) -> f64 {
        self.search.cost_start()
    }
    /// The best cost so far (NaN before the first generation is told).
    pub fn best_cost(&self) -> f64 {
        self.search.best().map_or(f64::NAN, |b| b.1)
    }
    /// The best system so far as `.fis` text, named `<name>-tuned`.
    pub fn best_text(&self) -> Option<String> {
        self.search.best().map(|(x, _)| {
            let mut f = self.enc.decode(x);
            f.name = self.name.clone();
            f.to_fis_string()
        })
    }
}

/// A fuzzy system held in the worker for interactive evaluation (sliders, surfaces).
#[wasm_bindgen]
pub struct FuzzySystem {
    engine: crate::fuzzy::Engine,
    n_out: usize,
}

#[wasm_bindgen]
impl FuzzySystem {
    #[wasm_bindgen(constructor)]
    pub fn new(text: &str, points: usize) -> Result<FuzzySystem, JsValue> {
        let f = crate::fuzzy::Fis::read_any(text)
            .map(|r| r.0)
            .map_err(|p| {
                JsValue::from(js_sys::Error::new(&crate::fuzzy::fis::problems_to_string(
                    &p,
                )))
            })?;
        let n_out = f.outputs.len();
        let engine = crate::fuzzy::Engine::new(f, points)
            .map_err(|e| JsValue::from(js_sys::Error::new(&e)))?;
        Ok(FuzzySystem { engine, n_out })
    }
    /// Outputs for one input vector.
    pub fn eval(&mut self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.n_out];
        if x.len() >= self.engine.fis().inputs.len() {
            self.engine.eval(x, &mut y);
        }
        y
    }
    /// Outputs for many input vectors in one call: `x` holds rows of one value per input,
    /// the result rows of one value per output (a trailing partial row is ignored).
    pub fn eval_batch(&mut self, x: &[f64]) -> Vec<f64> {
        let n_in = self.engine.fis().inputs.len().max(1);
        let rows = x.len() / n_in;
        let mut y = vec![0.0; rows * self.n_out];
        for (xr, yr) in x
            .chunks_exact(n_in)
            .zip(y.chunks_exact_mut(self.n_out.max(1)))
        {
            self.engine.eval(xr, yr);
        }
        y
    }
    /// Firing strength of every rule in the last evaluation.
    pub fn firing(&self) -> Vec<f64> {
        self.engine.last_firing().to_vec()
    }
    /// Aggregated output set of output j in the last evaluation (membership at the sample points).
    pub fn aggregated(&mut self, j: usize) -> Vec<f64> {
        if j < self.n_out {
            self.engine.last_aggregated(j).1.to_vec()
        } else {
            Vec::new()
        }
    }
    /// Membership curves of every term of input (`output` false) or output `var`, `n` samples
    /// each over [lo, hi] (a span of the variable's range, the page's zoom), concatenated term
    /// after term.
    pub fn term_curves(&self, output: bool, var: usize, n: usize, lo: f64, hi: f64) -> Vec<f64> {
        let f = self.engine.fis();
        let vars = if output { &f.outputs } else { &f.inputs };
        let Some(v) = vars.get(var) else {
            return Vec::new();
        };
        if !(2..=2000).contains(&n) || !(lo < hi) {
            return Vec::new();
        }
        let mut out = Vec::with_capacity(n * v.terms.len());
        for t in &v.terms {
            for i in 0..n {
                out.push(t.mf.eval(lo + (hi - lo) * i as f64 / (n - 1) as f64));
            }
        }
        out
    }
    /// Control surface of output `out` over inputs ix, iy (grid x grid, row-major in y) on the
    /// spans `span` = [x_lo, x_hi, y_lo, y_hi], the other inputs fixed at `base`.
    pub fn surface(
        &mut self,
        ix: usize,
        iy: usize,
        out: usize,
        grid: usize,
        base: &[f64],
        span: &[f64],
    ) -> Vec<f64> {
        let n_in = self.engine.fis().inputs.len();
        if ix >= n_in
            || iy >= n_in
            || out >= self.n_out
            || base.len() < n_in
            || span.len() < 4
            || !(2..=400).contains(&grid)
        {
            return Vec::new();
        }
        let (rx, ry) = ([span[0], span[1]], [span[2], span[3]]);
        let mut x = base[..n_in].to_vec();
        let mut y = vec![0.0; self.n_out];
        let mut z = Vec::with_capacity(grid * grid);
        for j in 0..grid {
            for i in 0..grid {
                x[ix] = rx[0] + (rx[1] - rx[0]) * i as f64 / (grid - 1) as f64;
                x[iy] = ry[0] + (ry[1] - ry[0]) * j as f64 / (grid - 1) as f64;
                self.engine.eval(&x, &mut y);
                z.push(y[out]);
            }
        }
        z
    }
}
