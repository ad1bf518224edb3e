"""Type stubs of the stylet package (python/stylet/__init__.py documents each name)."""

from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str
git_commit: str
plugin_abi_version: int

class StyletError(Exception): ...

class ScenarioError(StyletError):
    problems: List[str]
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    key: Optional[str]
    def __init__(self, problems: Sequence[str]) -> None: ...

class PluginError(StyletError): ...
class SafetyStop(StyletError): ...
class PlantError(StyletError): ...
class OutputError(StyletError): ...

class Scenario:
    path: str
    overrides: Dict[str, Any]
    name: str  # read-only
    mode: str  # read-only
    sample_time_s: float  # read-only
    steps: int  # read-only
    plant_driver: str  # read-only
    controller_plugin: str  # read-only
    input_space: str  # read-only
    sensor_type: str  # read-only
    resolved_yaml: str  # read-only
    def run(self, out: Optional[str] = ...) -> Run: ...

def load_scenario(path: str, overrides: Optional[Mapping[str, Any]] = ...) -> Scenario: ...

class Run:
    dir: Optional[str]
    summary: Dict[str, Any]
    log: Dict[str, np.ndarray]
    timing: Dict[str, np.ndarray]
    @property
    def shapes(self) -> Optional[List[Tuple[int, float, np.ndarray]]]: ...
    state: str  # read-only
    stop_reason: str  # read-only

def load_run(folder: str) -> Run: ...

class Observation:
    def __init__(self, tip_mm: npt.ArrayLike = ..., direction: npt.ArrayLike = ..., time_s: float = ...,
                 stage_mm: float = ..., tensions_N: Optional[npt.ArrayLike] = ...) -> None: ...
    tip_mm: np.ndarray  # read-only
    direction: np.ndarray  # read-only
    time_s: float  # read-only
    tip_age_s: float  # read-only
    stage_mm: float  # read-only
    tensions_N: Optional[np.ndarray]  # read-only
    insertion_force_N: Optional[float]  # read-only

class Command:
    def __init__(self, virtual_inputs: npt.ArrayLike = ..., tensions_N: npt.ArrayLike = ...) -> None: ...
    virtual_inputs: np.ndarray  # read-only
    tensions_N: np.ndarray  # read-only
    insertion_speed_mm_per_s: float  # read-only
    sequence: int  # read-only

class StepResult:
    observation: Observation
    sent: Command
    clamped: bool
    tip_mm: np.ndarray  # read-only
    direction: np.ndarray  # read-only
    time_s: float  # read-only

class Simulation:
    scenario: Scenario
    step_index: int
    def __init__(self, scenario: Scenario, allow_hardware: bool = ...) -> None: ...
    def reset(self) -> Observation: ...
    def step(self, command: Optional[Command] = ..., *, virtual_inputs: Optional[npt.ArrayLike] = ...,
             tensions_N: Optional[npt.ArrayLike] = ..., insertion_speed_mm_per_s: float = ...) -> StepResult: ...
    def shape(self) -> Optional[np.ndarray]: ...
    def reference(self, time_s: float) -> np.ndarray: ...
    def reference_preview(self, controller: Controller, time_s: Optional[float] = ...) -> np.ndarray: ...
    applies: Dict[str, bool]  # read-only
    def close(self) -> str: ...
    def __enter__(self) -> Simulation: ...
    def __exit__(self, *exc: Any) -> None: ...

class Controller:
    scenario: Scenario
    def __init__(self, scenario: Scenario) -> None: ...
    preview_length: int  # read-only
    preview_step_s: float  # read-only
    plugin_file: str  # read-only
    def reset(self) -> None: ...
    def solve(self, state: Observation | StepResult,
              reference_preview: npt.ArrayLike) -> Tuple[Command, Dict[str, Any]]: ...

class Study:
    dir: str
    runs: Dict[str, np.ndarray]
    report: Optional[Dict[str, Any]]
    record: Optional[Dict[str, Any]]

def load_study(folder: str) -> Study: ...
