"""Monte Carlo of build tolerances on the Formula Student path at 45 km/h (2DOF, Fuzzy Pilot D1).

Each run draws, independently (stated distributions, per car):
  vehicle.mass_kg          Normal(300, 15) kg            (the driver's weight and ballast)
  vehicle.a_m              Normal(0.821, 0.025) m        (CG position; b = 1.642 m - a, the wheelbase kept)
  vehicle.tyre.scale_front Normal(1, 0.05)               (front tyre stiffness and grip, ±5 % at 1 sigma)
  vehicle.tyre.scale_rear  Normal(1, 0.05)               (rear tyre, independent of the front)
and reports the distribution of the worst miss and the probability of completing the path with
every target within 1 m, with a histogram.

    .venv/bin/python examples/monte_carlo.py                       # 10,000 runs on a LocalCluster(2)
    .venv/bin/python examples/monte_carlo.py --runs 200            # the test suite's size
    .venv/bin/python examples/monte_carlo.py --scheduler tcp://HOST:8786   # an existing cluster
    .venv/bin/python examples/monte_carlo.py --slurm-jobs 10       # SLURM, through dask-jobqueue

The runs go through handsim.sweep on a dask.distributed Client; only where the Client comes from
differs between a laptop and a cluster (docs/python.md).
"""

import argparse
import json
import os
import time

import numpy as np

import handsim

PRESET = "fs-table-5-1-45kmh-2dof"
WHEELBASE_M = 1.642


def draws(n, seed):
    rng = np.random.default_rng(seed)
    a = rng.normal(0.821, 0.025, n)
    return {
        "vehicle.mass_kg": rng.normal(300.0, 15.0, n).tolist(),
        "vehicle.a_m": a.tolist(),
        "vehicle.b_m": (WHEELBASE_M - a).tolist(),
        "vehicle.tyre.scale_front": rng.normal(1.0, 0.05, n).tolist(),
        "vehicle.tyre.scale_rear": rng.normal(1.0, 0.05, n).tolist(),
    }


def client_for(args):
    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        return Client(args.scheduler), None
    if args.slurm_jobs:
        # every setting (queue, cores, memory, walltime, the python of the workers) comes from
        # Dask's configuration, ~/.config/dask/jobqueue.yaml (docs/python.md)
        from dask_jobqueue import SLURMCluster

        cluster = SLURMCluster()
        cluster.scale(jobs=args.slurm_jobs)
        return Client(cluster), cluster
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
    return Client(cluster), cluster


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--runs", type=int, default=10_000)
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (without --scheduler)")
    p.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:8786)")
    p.add_argument("--slurm-jobs", type=int, help="run on N SLURM jobs through dask-jobqueue (configured in jobqueue.yaml)")
    p.add_argument("--seed", type=int, default=2026)
    p.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "docs", "python"))
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)

    vary = draws(args.runs, args.seed)
    client, cluster = client_for(args)
    try:
        t0 = time.perf_counter()
        rows = handsim.sweep(PRESET, vary=vary, mode="zip", client=client)
        seconds = time.perf_counter() - t0
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

    worst = np.array([max(s["miss_m"]) for s in rows])
    all_hit = np.array([s["completed"] and s["targets_reached"] == s["targets_total"] for s in rows])
    lost = np.array([s["lost_control"] for s in rows])
    q = lambda x: float(np.quantile(worst, x))  # noqa: E731
    report = {
        "scenario": PRESET,
        "runs": len(rows),
        "seed": args.seed,
        "seconds": round(seconds, 2),
        "runs_per_s": round(len(rows) / seconds, 1),
        "p_all_hit": float(all_hit.mean()),
        "p_lost_control": float(lost.mean()),
        "worst_miss_m": {"mean": float(worst.mean()), "p05": q(0.05), "median": q(0.5), "p95": q(0.95), "max": float(worst.max())},
    }
    with open(os.path.join(args.out, "monte_carlo.json"), "w") as f:
        json.dump(report, f, indent=2)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4), dpi=110)
    # the few runs that lose control miss by tens of metres: they are gathered in the last bar
    top = 3.0
    beyond = int((worst >= top).sum())
    ax.hist(np.minimum(worst, top), bins=60, range=(0, top), color="#0072B2")
    ax.axvline(1.0, color="#D55E00", linestyle="--", label="hit radius 1 m")
    ax.plot([], [], " ", label=f"{beyond} runs at {top:g} m or more (last bar)")
    ax.set_xlabel("worst miss of the run (m)")
    ax.set_ylabel("runs")
    ax.set_title(f"{len(rows)} cars, FS path at 45 km/h: P(all 7 hit) = {all_hit.mean():.3f}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "monte_carlo.png"))
    print(json.dumps(report))


if __name__ == "__main__":
    main()
