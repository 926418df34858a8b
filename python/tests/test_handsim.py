"""The Python package against the command line it shares its core with: the same summaries and
channels bit for bit, the same sweep rows (threads and a 2-worker Dask LocalCluster), the same
fuzzy outputs and the same error messages."""

import csv
import io
import json
import math
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import handsim

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.path.join(ROOT, "target", "release", "handsim")
PRESETS = ["fs-table-5-1-45kmh-2dof", "yaw-slalom-30kmh-with-yaw-control", "carsimed-constant-steer-40kmh"]


def cli(*args, stdin=None):
    return subprocess.run([BIN, *args], input=stdin, capture_output=True, text=True)


def without_run_time(s):
    s = json.loads(json.dumps(s))
    s["solver"].pop("run_time_ms")
    return s


@pytest.mark.parametrize("preset", PRESETS)
def test_run_equals_the_cli_bit_for_bit(preset, tmp_path):
    out = tmp_path / "run.csv"
    p = cli("run", preset, "--summary", "--out", str(out))
    assert p.returncode == 0, p.stderr
    r = handsim.run(preset)
    assert without_run_time(r.summary) == without_run_time(json.loads(p.stdout))
    rows = list(csv.reader(out.open()))
    assert list(r.columns) == rows[0]
    for j, name in enumerate(rows[0]):
        want = np.array([float(row[j]) for row in rows[1:]])
        got = r.columns[name]
        assert got.dtype == np.float64 and got.shape == want.shape
        # the CSV prints the shortest round-trip decimal: parsing it gives the same bits
        assert np.array_equal(got.view(np.uint64), want.view(np.uint64)), name


def test_api_shapes():
    r = handsim.run({**handsim.preset("scenarios", "fs-table-5-1-45kmh-2dof"), "name": "x"}, set={"speed_kmh": 40})
    assert r.summary["name"] == "x" and r.summary["targets_total"] == 7
    assert {"t_s", "x_m", "y_m", "yaw_rate_degps", "speed_kmh"} <= set(r.columns)
    assert np.all(r.columns["speed_kmh"] == 40.0)
    df = r.to_pandas()
    assert list(df.columns) == r.names and len(df) == len(r.columns["t_s"])
    kinds = handsim.presets()
    assert "fs-table-5-1-45kmh-2dof" in kinds["scenarios"] and "path-2dof" in kinds["fis"]
    schema = handsim.schema()
    assert schema["speed_kmh"]["unit"] == "km/h" and schema["driver.kind"]["type"] == "choice"
    assert any(c["name"] == "roll_deg" and c["models"] == ["4dof", "6dof"] for c in handsim.channels())
    # a JSON file, a preset name and its text give the same run
    path = os.path.join(ROOT, "presets", "scenarios", "fs-table-5-1-45kmh-2dof.json")
    a, b = handsim.run(path), handsim.run(open(path).read())
    assert a.summary["time_s"] == b.summary["time_s"] == handsim.run("fs-table-5-1-45kmh-2dof").summary["time_s"]


def test_errors_are_value_errors_with_the_cli_message():
    p = cli("run", "fs-table-5-1-45kmh-2dof", "--set", "vehicle.mass_kg=-3", "--set", "speed_kmh=0")
    assert p.returncode == 1
    want = p.stderr.strip().removeprefix("handsim: ")
    with pytest.raises(ValueError) as e:
        handsim.run("fs-table-5-1-45kmh-2dof", set={"vehicle.mass_kg": -3, "speed_kmh": 0})
    assert str(e.value) == want
    with pytest.raises(ValueError, match="not a file, a scenario preset"):
        handsim.run("no-such-scenario")
    with pytest.raises(ValueError, match="problem"):
        handsim.fis.eval("[System]\nName='broken'\n", np.zeros((1, 1)))
    with pytest.raises(ValueError, match="one column per input"):
        handsim.fis.eval("path-2dof", np.zeros((2, 2)))


def test_fis_eval_equals_the_cli():
    rng = np.random.default_rng(7)
    x = np.column_stack([rng.uniform(-180, 180, 200), rng.uniform(-180, 180, 200), rng.uniform(0, 15, 200)])
    text = "Error1,Error2,Distance\n" + "\n".join(",".join(repr(float(v)) for v in row) for row in x)
    p = cli("fis", "eval", "path-2dof", stdin=text)
    assert p.returncode == 0, p.stderr
    want = np.array([[float(v) for v in line.split(",")] for line in p.stdout.strip().split("\n")[1:]])
    got = handsim.fis.eval("path-2dof", x)
    assert got.shape == (200, 1)
    assert np.array_equal(got, want)
    # by name, from a mapping
    by_name = handsim.fis.eval("path-2dof", {"Distance": x[:, 2], "Error2": x[:, 1], "Error1": x[:, 0]})
    assert np.array_equal(by_name, got)


def cli_sweep_rows(preset, spec, jobs=2):
    p = cli("sweep", preset, "--vary", spec, "--jobs", str(jobs))
    assert p.returncode == 0, p.stderr
    return list(csv.DictReader(io.StringIO(p.stdout)))


def assert_rows_equal(rows, want, key):
    assert len(rows) == len(want)
    for s, w in zip(rows, want):
        v = float(w[key])
        for k in ["time_s", "distance_m", "max_lat_acc_mps2", "max_sideslip_deg"]:
            assert s[k] == float(w[k]), f"{key}={v} {k}: {s[k]} vs {w[k]}"
        assert str(s["completed"]).lower() == w["completed"]
        assert s["targets_reached"] == int(w["targets_reached"])
        assert s["end_reason"] == w["end_reason"]


def test_sweep_on_threads_equals_handsim_sweep():
    want = cli_sweep_rows("fs-table-5-1-45kmh-2dof", "speed_kmh=20:60:5")
    rows = handsim.sweep("fs-table-5-1-45kmh-2dof", vary={"speed_kmh": [20 + 5 * i for i in range(9)]})
    assert_rows_equal(rows, want, "speed_kmh")


def test_sweep_on_a_local_dask_cluster_equals_handsim_sweep():
    distributed = pytest.importorskip("dask.distributed")
    want = cli_sweep_rows("fs-table-5-1-45kmh-2dof", "speed_kmh=20:60:2.5")
    values = [20 + 2.5 * i for i in range(17)]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        seen = []
        rows = handsim.sweep("fs-table-5-1-45kmh-2dof", vary={"speed_kmh": values}, client=client, batch_size=3, progress=lambda d, n: seen.append((d, n)))
    assert_rows_equal(rows, want, "speed_kmh")
    assert seen[-1] == (6, 6)


def test_grid_and_zip_and_frames():
    grid = handsim.sweep("fs-table-5-1-45kmh-2dof", vary={"speed_kmh": [30, 40], "vehicle.mass_kg": [250, 350]})
    assert len(grid) == 4
    one = handsim.run("fs-table-5-1-45kmh-2dof", set={"speed_kmh": 40, "vehicle.mass_kg": 250})
    # the third point is (40, 250): the first key varies slowest
    assert grid[2]["time_s"] == one.summary["time_s"] and grid[2]["distance_m"] == one.summary["distance_m"]
    frame = handsim.sweep("fs-table-5-1-45kmh-2dof", vary={"speed_kmh": [30, 40], "vehicle.mass_kg": [250, 350]}, mode="zip", as_frame=True)
    assert list(frame["vehicle.mass_kg"]) == [250, 350] and "time_s" in frame.columns
    with pytest.raises(ValueError, match="one length"):
        handsim.sweep("fs-table-5-1-45kmh-2dof", vary={"speed_kmh": [30, 40], "vehicle.mass_kg": [250]}, mode="zip")


def test_the_gil_is_released_while_a_run_runs():
    # a Python thread keeps counting while another runs the core; with the GIL held it could
    # not count at all until the run returned
    started, done = threading.Event(), threading.Event()
    count = 0

    def long_run():
        started.set()
        handsim.run("fs-table-5-1-10kmh-4dof")
        done.set()

    t = threading.Thread(target=long_run)
    t.start()
    started.wait()
    while not done.is_set():
        count += 1
    t.join()
    assert count > 1000, count


def test_monte_carlo_example_runs_small(tmp_path):
    script = os.path.join(ROOT, "examples", "monte_carlo.py")
    p = subprocess.run([sys.executable, script, "--runs", "200", "--workers", "2", "--out", str(tmp_path)], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    report = json.loads((tmp_path / "monte_carlo.json").read_text())
    assert report["runs"] == 200
    assert 0.0 <= report["p_all_hit"] <= 1.0
    assert math.isfinite(report["worst_miss_m"]["median"])
    assert (tmp_path / "monte_carlo.png").stat().st_size > 1000
