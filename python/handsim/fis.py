"""Fuzzy systems (MATLAB ``.fis``) evaluated by the HandSim engine, as ``handsim fis eval``."""

from __future__ import annotations

import os
from typing import Any, List, Mapping, Tuple, Union

import numpy as np

from . import _core

System = Union[str, "os.PathLike[str]"]


def text_of(system: System) -> str:
    """The ``.fis`` text of a path, a preset name (``handsim.presets("fis")``) or the text itself."""
    if isinstance(system, os.PathLike) or (isinstance(system, str) and os.path.isfile(system)):
        with open(system, encoding="utf-8") as f:
            return f.read()
    if not isinstance(system, str):
        raise ValueError(f"system must be a path, a preset name or .fis text, got {type(system).__name__}")
    if "[System]" in system:
        return system
    text = _core.preset("fis", system.removesuffix(".fis"))
    if text is None:
        raise ValueError(
            f"cannot read {system}: not a file, a fis preset ({', '.join(_core.preset_names('fis'))}) or .fis text"
        )
    return text


def names(system: System) -> Tuple[List[str], List[str]]:
    """The system's input and output names, in its order."""
    ins, outs = _core.fis_names(text_of(system))
    return list(ins), list(outs)


def eval(system: System, inputs: Any, points: int = 101) -> np.ndarray:  # noqa: A001
    """The outputs for every case: ``inputs`` is an array of shape (cases, inputs) (or one case
    of shape (inputs,)) in the system's input order, or a mapping / DataFrame of input name ->
    values. Returns float64 of shape (cases, outputs); ``points`` output samples (MATLAB's
    default 101). A case where no rule fires gives the middle of the output range, as MATLAB."""
    text = text_of(system)
    if isinstance(inputs, Mapping) or hasattr(inputs, "columns"):
        in_names, _ = _core.fis_names(text)
        missing = [n for n in in_names if n not in inputs]
        if missing:
            raise ValueError(f"inputs lack {missing}; the system's inputs are {list(in_names)}")
        x = np.column_stack([np.asarray(inputs[n], dtype=np.float64) for n in in_names])
    else:
        x = np.asarray(inputs, dtype=np.float64)
        if x.ndim == 1:
            x = x[np.newaxis, :]
    if x.ndim != 2:
        raise ValueError(f"inputs must be 2-D (cases, inputs), got shape {x.shape}")
    return _core.fis_eval(text, np.ascontiguousarray(x), int(points))
