"""HandSim from Python: the same Rust core as the ``handsim`` command and the web page.

Units are SI inside the core; the names carry the unit where it is not SI (``speed_kmh``,
``yaw_rate_degps``, ``steer_deg``). A scenario is a dict, a path to a JSON file, a preset name
(``handsim.presets("scenarios")``) or JSON text, in the format of docs/scenario.md.

    >>> import handsim
    >>> r = handsim.run("fs-table-5-1-45kmh-2dof", set={"speed_kmh": 40})
    >>> r.summary["time_s"], r.columns["yaw_rate_degps"].max()

Sweeps run on threads here, or on a ``dask.distributed.Client`` (a LocalCluster on a laptop,
dask-jobqueue or a scheduler address on a cluster): ``handsim.sweep(scenario, vary={...},
client=client)``. Bad input raises ``ValueError`` with the message the command line prints.
"""

from __future__ import annotations

import json
import os
from concurrent.futures import ThreadPoolExecutor
from itertools import product
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core
from . import fis

__all__ = [
    "Run",
    "run",
    "sweep",
    "sweep_points",
    "presets",
    "preset",
    "schema",
    "channels",
    "scenario_text",
    "fis",
]

Scenario = Union[Mapping[str, Any], str, "os.PathLike[str]"]


def scenario_text(scenario: Scenario) -> str:
    """The scenario as JSON text: a dict, a JSON file's path, a preset name or JSON text."""
    if isinstance(scenario, Mapping):
        return json.dumps(scenario)
    if isinstance(scenario, os.PathLike):
        with open(scenario, encoding="utf-8") as f:
            return f.read()
    if not isinstance(scenario, str):
        raise ValueError(
            f"scenario must be a dict, a path, a preset name or JSON text, got {type(scenario).__name__}"
        )
    if scenario.lstrip().startswith("{"):
        return scenario
    if os.path.isfile(scenario):
        with open(scenario, encoding="utf-8") as f:
            return f.read()
    text = _core.preset("scenarios", scenario.removesuffix(".json"))
    if text is None:
        raise ValueError(
            f"cannot read {scenario}: not a file, a scenario preset ({', '.join(_core.preset_names('scenarios'))}) or JSON text"
        )
    return text


def _set_args(set: Optional[Mapping[str, Any]]) -> List[str]:
    """`--set KEY=VALUE` assignments from a dict of dotted keys (values as JSON)."""
    return [f"{k}={json.dumps(v)}" for k, v in (set or {}).items()]


class Run:
    """One run: ``summary`` (dict, as ``handsim run --summary``) and ``columns`` (channel name
    -> numpy float64 array, one value per output step, in the unit its name gives)."""

    __slots__ = ("summary", "columns")

    def __init__(self, summary: Dict[str, Any], columns: Dict[str, np.ndarray]):
        self.summary = summary
        self.columns = columns

    @property
    def names(self) -> List[str]:
        """The channel names in CSV order."""
        return list(self.columns)

    def to_pandas(self):
        """The channels as a pandas DataFrame indexed by time ``t_s`` (needs pandas)."""
        import pandas as pd

        return pd.DataFrame(self.columns).set_index("t_s", drop=False)

    def __repr__(self) -> str:
        s = self.summary
        rows = len(next(iter(self.columns.values()), []))
        return f"<handsim.Run {s.get('name', '')!r}: {s.get('time_s', 0):.2f} s, {rows} rows, end {s.get('end_reason')}>"


def run(scenario: Scenario, set: Optional[Mapping[str, Any]] = None) -> Run:
    """Runs a scenario (dict, JSON path, preset name or JSON text); ``set`` overrides keys by
    their dotted path, as ``--set`` does (``{"speed_kmh": 45, "vehicle.mass_kg": 1200}``).
    The GIL is released while the core runs."""
    summary, names, cols = _core.run_json(scenario_text(scenario), _set_args(set))
    return Run(json.loads(summary), dict(zip(names, cols)))


def presets(kind: Optional[str] = None) -> Union[Dict[str, List[str]], List[str]]:
    """Preset names: of one kind ("scenarios", "vehicles", "tyres", "fis"), or all by kind."""
    kinds = ["scenarios", "vehicles", "tyres", "fis"]
    if kind is not None:
        if kind not in kinds:
            raise ValueError(f"preset kind must be one of {', '.join(kinds)}, got {kind!r}")
        return list(_core.preset_names(kind))
    return {k: list(_core.preset_names(k)) for k in kinds}


def preset(kind: str, name: str) -> Any:
    """A preset: JSON presets as dicts, fuzzy systems as their .fis text."""
    text = _core.preset(kind, name)
    if text is None:
        raise ValueError(f"no {kind} preset named {name!r}")
    return text if kind == "fis" else json.loads(text)


def schema() -> Dict[str, Dict[str, Any]]:
    """The scenario format: every dotted key with type, unit, default, range or options and
    description (``handsim schema``)."""
    return json.loads(_core.schema_json())


def channels() -> List[Dict[str, Any]]:
    """The output channels with name, unit, label and the models that have them."""
    return json.loads(_core.channels_json())


# ---------------------------------------------------------------------------- sweeps

Point = Dict[str, float]


def _points(vary: Mapping[str, Sequence[float]], mode: str) -> List[Point]:
    keys = list(vary)
    if not keys:
        raise ValueError("vary must name at least one key")
    values = [list(vary[k]) for k in keys]
    if mode == "grid":
        return [dict(zip(keys, combo)) for combo in product(*values)]
    if mode == "zip":
        lengths = {len(v) for v in values}
        if len(lengths) != 1:
            raise ValueError(f"vary with mode='zip' needs lists of one length, got {[len(v) for v in values]}")
        return [dict(zip(keys, combo)) for combo in zip(*values)]
    raise ValueError(f"mode must be 'grid' or 'zip', got {mode!r}")


def _run_point(text: str, sets: List[str], point: Point) -> Dict[str, Any]:
    # the speed (if it varies) goes through the core's sweep rule, which scales a path's time
    # limit with 1/speed as `handsim sweep` does; the other keys are plain assignments
    key = "speed_kmh" if "speed_kmh" in point else next(iter(point))
    extra = [f"{k}={json.dumps(v)}" for k, v in point.items() if k != key]
    return json.loads(_core.sweep_point(text, sets + extra, key, float(point[key])))


def sweep_points(text: str, sets: List[str], points: List[Point]) -> List[Dict[str, Any]]:
    """The summaries of a batch of sweep points, in order (what a Dask task runs)."""
    return [_run_point(text, sets, p) for p in points]


def sweep(
    scenario: Scenario,
    vary: Mapping[str, Sequence[float]],
    client: Any = None,
    *,
    set: Optional[Mapping[str, Any]] = None,
    mode: str = "grid",
    as_frame: bool = False,
    batch_size: Optional[int] = None,
    threads: Optional[int] = None,
    progress: Union[bool, Callable[[int, int], None]] = False,
):
    """Runs the scenario at every point of ``vary`` ({dotted key: values}) and returns the
    summaries in the order of the points (a list of dicts), or with ``as_frame=True`` a pandas
    DataFrame with the varied keys and the summaries' scalar values as columns.

    ``mode="grid"`` runs every combination (the first key varies slowest), ``mode="zip"`` the
    n-th values together. Without ``client`` the points run on ``threads`` threads (default:
    the machine's cores). With a ``dask.distributed.Client`` they are mapped on its workers in
    batches of ``batch_size`` points (default: about four batches per worker thread). A speed
    sweep of a path scales the time limit with 1/speed, as ``handsim sweep`` does.
    ``progress=True`` prints the batches done; a callable gets ``(done, total)``.
    """
    text = scenario_text(scenario)
    sets = _set_args(set)
    points = _points(vary, mode)
    n = len(points)
    report = progress if callable(progress) else (_print_progress if progress else None)
    if client is None:
        workers = threads or os.cpu_count() or 1
        rows: List[Dict[str, Any]] = [None] * n  # type: ignore[list-item]
        with ThreadPoolExecutor(max_workers=workers) as pool:
            for i, row in enumerate(pool.map(lambda p: _run_point(text, sets, p), points)):
                rows[i] = row
                if report and ((i + 1) % max(1, n // 20) == 0 or i + 1 == n):
                    report(i + 1, n)
    else:
        rows = _sweep_on_dask(client, text, sets, points, batch_size, report)
    if not as_frame:
        return rows
    import pandas as pd

    scalar = lambda s: {k: v for k, v in s.items() if isinstance(v, (int, float, str, bool))}  # noqa: E731
    return pd.DataFrame([{**p, **scalar(s)} for p, s in zip(points, rows)])


def _sweep_on_dask(client, text, sets, points, batch_size, report):
    from dask.distributed import as_completed

    threads = sum(client.nthreads().values()) or 1
    size = batch_size or max(1, -(-len(points) // (4 * threads)))
    batches = [points[i : i + size] for i in range(0, len(points), size)]
    # the scenario text goes to the workers once, not once per batch
    [text_f] = client.scatter([text], broadcast=True)
    futures = client.map(sweep_points, [text_f] * len(batches), [sets] * len(batches), batches, pure=False)
    if report:
        for done, _ in enumerate(as_completed(futures), start=1):
            report(done, len(batches))
    out: List[Dict[str, Any]] = []
    for rows in client.gather(futures):
        out.extend(rows)
    return out


def _print_progress(done: int, total: int) -> None:
    print(f"\rhandsim.sweep: {done}/{total}", end="\n" if done == total else "", flush=True)
