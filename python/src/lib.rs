//! `handsim._core`: the HandSim core for Python, a thin layer as the wasm binding is. Scenario
//! JSON text in; a run's summary as JSON and its channels as numpy arrays out (the column
//! vectors are handed to numpy without a copy). The GIL is released while the core runs, so
//! that threads run in parallel. The Python package (`python/handsim/`) turns dicts, files and
//! preset names into the text and adds sweeps on threads or Dask.

use handsim_core::fuzzy::{fis::problems_to_string, Engine, Fis};
use handsim_core::run::{run_keeping, Keep};
use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::time::Instant;

fn clock() -> impl Fn() -> f64 {
    let t0 = Instant::now();
    move || t0.elapsed().as_secs_f64() * 1e3
}

fn to_json(s: &handsim_core::results::Summary) -> PyResult<String> {
    serde_json::to_string(s).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// A run for Python: (summary JSON, channel names, channel arrays).
type RunOut<'py> = (String, Vec<&'static str>, Vec<Bound<'py, PyArray1<f64>>>);

/// Runs scenario JSON text with `--set` assignments.
#[pyfunction]
fn run_json<'py>(py: Python<'py>, scenario_json: &str, sets: Vec<String>) -> PyResult<RunOut<'py>> {
    let clk = clock();
    let out = py
        .detach(|| handsim_core::run_json(scenario_json, &sets, &clk))
        .map_err(|e| PyValueError::new_err(e.0))?;
    let summary = to_json(&out.summary)?;
    let columns = out
        .columns
        .data
        .into_iter()
        .map(|c| c.into_pyarray(py))
        .collect();
    Ok((summary, out.columns.names, columns))
}

/// The summary JSON of one sweep point: `key = value` set on the scenario, a path's time limit
/// scaled with 1/speed in a speed sweep (`handsim sweep`'s rule, in the core).
#[pyfunction]
fn sweep_point(
    py: Python<'_>,
    scenario_json: &str,
    sets: Vec<String>,
    key: &str,
    value: f64,
) -> PyResult<String> {
    let clk = clock();
    let summary = py.detach(|| {
        handsim_core::sweep::point(scenario_json, &sets, key, value)
            .map(|sc| run_keeping(&sc, &clk, Keep::Summary).summary)
    });
    to_json(&summary.map_err(|e| PyValueError::new_err(e.0))?)
}

/// The preset names of a kind ("scenarios", "vehicles", "tyres", "fis").
#[pyfunction]
fn preset_names(kind: &str) -> Vec<&'static str> {
    handsim_core::presets::names(kind)
}

/// A preset's text, or None.
#[pyfunction]
fn preset(kind: &str, name: &str) -> Option<&'static str> {
    handsim_core::presets::get(kind, name)
}

/// The scenario schema as JSON (`handsim schema`).
#[pyfunction]
fn schema_json() -> String {
    handsim_core::scenario::schema::schema().to_json()
}

/// The channel table as JSON (`handsim channels`).
#[pyfunction]
fn channels_json() -> String {
    handsim_core::channels::to_json()
}

/// The input and output names of a `.fis` system.
#[pyfunction]
fn fis_names(text: &str) -> PyResult<(Vec<String>, Vec<String>)> {
    let fis = parse_fis(text)?;
    Ok((
        fis.inputs.iter().map(|v| v.name.clone()).collect(),
        fis.outputs.iter().map(|v| v.name.clone()).collect(),
    ))
}

fn parse_fis(text: &str) -> PyResult<Fis> {
    Fis::parse(text).map_err(|p| {
        PyValueError::new_err(format!(
            "the fuzzy system has {} problem(s):\n{}",
            p.len(),
            problems_to_string(&p)
        ))
    })
}

/// Evaluates a `.fis` system on every row of `inputs` (one column per input, in the system's
/// order) with `points` output samples; one row of outputs per case (`handsim fis eval`).
#[pyfunction]
fn fis_eval<'py>(
    py: Python<'py>,
    text: &str,
    inputs: PyReadonlyArray2<'py, f64>,
    points: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let fis = parse_fis(text)?;
    let (n_in, n_out) = (fis.inputs.len(), fis.outputs.len());
    let shape = inputs.shape();
    if shape[1] != n_in {
        return Err(PyValueError::new_err(format!(
            "inputs must have one column per input of the system ({n_in}: {:?}), got {}",
            fis.inputs.iter().map(|v| &v.name).collect::<Vec<_>>(),
            shape[1]
        )));
    }
    let x = inputs.as_array().to_owned();
    let mut engine = Engine::new(fis, points).map_err(PyValueError::new_err)?;
    let y = py.detach(|| {
        let mut y = vec![0.0; x.nrows() * n_out];
        let mut row = vec![0.0; n_in];
        for (i, xs) in x.rows().into_iter().enumerate() {
            row.iter_mut().zip(xs.iter()).for_each(|(r, v)| *r = *v);
            engine.eval(&row, &mut y[i * n_out..(i + 1) * n_out]);
        }
        y
    });
    y.into_pyarray(py).reshape([x.nrows(), n_out])
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run_json, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_point, m)?)?;
    m.add_function(wrap_pyfunction!(preset_names, m)?)?;
    m.add_function(wrap_pyfunction!(preset, m)?)?;
    m.add_function(wrap_pyfunction!(schema_json, m)?)?;
    m.add_function(wrap_pyfunction!(channels_json, m)?)?;
    m.add_function(wrap_pyfunction!(fis_names, m)?)?;
    m.add_function(wrap_pyfunction!(fis_eval, m)?)?;
    Ok(())
}
