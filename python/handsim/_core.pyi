"""Type hints of the extension module (python/src/lib.rs)."""

from typing import List, Optional, Tuple

import numpy as np
import numpy.typing as npt

def run_json(scenario_json: str, sets: List[str]) -> Tuple[str, List[str], List[npt.NDArray[np.float64]]]:
    """Runs scenario JSON with ``KEY=VALUE`` assignments: (summary JSON, channel names, channels)."""

def sweep_point(scenario_json: str, sets: List[str], key: str, value: float) -> str:
    """The summary JSON of the scenario with ``key = value`` (a path's time limit scaled with 1/speed)."""

def preset_names(kind: str) -> List[str]: ...
def preset(kind: str, name: str) -> Optional[str]: ...
def schema_json() -> str: ...
def channels_json() -> str: ...
def fis_names(text: str) -> Tuple[List[str], List[str]]: ...
def fis_eval(text: str, inputs: npt.NDArray[np.float64], points: int) -> npt.NDArray[np.float64]:
    """Outputs of shape (cases, outputs) for inputs of shape (cases, inputs)."""
