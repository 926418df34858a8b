"""A 2,000-run speed sweep of the Formula Student path (2DOF) on a Dask LocalCluster of 2
workers beside `handsim sweep --jobs 2` on the same machine: the rows must be equal, and the
figure is the runs per second of each (cluster start-up not counted; the CLI's process start
is).

    cargo build --release && .venv/bin/python examples/bench_sweep.py
"""

import csv
import io
import os
import subprocess
import time

import handsim

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
BIN = os.path.join(ROOT, "target", "release", "handsim")
PRESET = "fs-table-5-1-45kmh-2dof"
N, START, STEP = 2000, 10.0, 0.025


def main():
    from dask.distributed import Client, LocalCluster

    values = [START + i * STEP for i in range(N)]
    spec = f"speed_kmh={START}:{START + (N - 1) * STEP}:{STEP}"
    t0 = time.perf_counter()
    out = subprocess.run([BIN, "sweep", PRESET, "--vary", spec, "--jobs", "2"], capture_output=True, text=True, check=True).stdout
    cli_s = time.perf_counter() - t0
    want = list(csv.DictReader(io.StringIO(out)))
    assert len(want) == N, len(want)

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        handsim.sweep(PRESET, vary={"speed_kmh": values[:8]}, client=client)  # workers warm
        t0 = time.perf_counter()
        rows = handsim.sweep(PRESET, vary={"speed_kmh": values}, client=client)
        dask_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    threads = handsim.sweep(PRESET, vary={"speed_kmh": values}, threads=2)
    thread_s = time.perf_counter() - t0

    for got in (rows, threads):
        for s, w in zip(got, want):
            for k in ("time_s", "distance_m", "max_lat_acc_mps2"):
                assert s[k] == float(w[k]), (w["speed_kmh"], k, s[k], w[k])
            assert s["end_reason"] == w["end_reason"] and s["targets_reached"] == int(w["targets_reached"])
    print(f"{N} runs, rows equal to handsim sweep")
    print(f"handsim sweep --jobs 2     {cli_s:6.2f} s  {N / cli_s:7.1f} runs/s")
    print(f"LocalCluster(2 workers)    {dask_s:6.2f} s  {N / dask_s:7.1f} runs/s  ({dask_s / cli_s - 1:+.0%} time against the CLI)")
    print(f"handsim.sweep, 2 threads   {thread_s:6.2f} s  {N / thread_s:7.1f} runs/s  ({thread_s / cli_s - 1:+.0%})")


if __name__ == "__main__":
    main()
