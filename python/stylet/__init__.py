"""stylet from Python: load and run scenarios, step the plants from your own controller, read runs and studies
as NumPy arrays.

The testbed of the OncoReach steerable stylet and its bilinear MPC (Kheradmand et al., arXiv 2604.05111). The
same scenario loader, plugins and safety layer as the ``stylet`` command:

    >>> import stylet
    >>> run = stylet.load_scenario("scenarios/paper/fixed_target_1.yaml").run()
    >>> run.summary["final_error_mm"], run.log["x_mm"][-1]

Units are in the names: mm, s, rad, N. docs/python.md maps every name to the command and its files.
"""

from __future__ import annotations

import csv
import json
import os
import re
import shutil
import stat
import tempfile
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from . import _stylet

__version__: str = _stylet.__version__
"""The stylet version this package was built from."""
git_commit: str = _stylet.git_commit
plugin_abi_version: int = _stylet.plugin_abi_version
"""The plugin ABI (plugins/include/stylet/plugin_api.h) this build loads."""

__all__ = [
    "Command",
    "Controller",
    "Observation",
    "OutputError",
    "PlantError",
    "PluginError",
    "Run",
    "SafetyStop",
    "Scenario",
    "ScenarioError",
    "Simulation",
    "StepResult",
    "Study",
    "StyletError",
    "load_run",
    "load_scenario",
    "load_study",
]


class StyletError(Exception):
    """Base class of the errors stylet raises."""


class ScenarioError(StyletError):
    """A scenario that cannot be used; nothing was run.

    ``problems`` lists every problem found, each "file:line:column: key: what was expected"; ``file``,
    ``line``, ``column`` and ``key`` are the first one's (``line`` and ``column`` are None for an override,
    whose place is its key).
    """

    def __init__(self, problems: Sequence[str]):
        self.problems: List[str] = list(problems)
        first = self.problems[0] if self.problems else ""
        self.file: Optional[str] = None
        self.line: Optional[int] = None
        self.column: Optional[int] = None
        self.key: Optional[str] = None
        placed = re.match(r"^(.*?):(\d+):(\d+): ([^:]+): ", first)
        override = re.match(r"^(.*?): --set ([^:]+): ", first)
        if placed:
            self.file, self.line, self.column, self.key = (
                placed.group(1), int(placed.group(2)), int(placed.group(3)), placed.group(4))
        elif override:
            self.file, self.key = override.group(1), override.group(2)
        super().__init__("\n".join(self.problems))


class PluginError(StyletError):
    """A plugin that could not be found, loaded or configured; the message names the file and why."""


class SafetyStop(StyletError):
    """The host's safety layer stopped the plant (the message says why); tensions are released and the
    insertion stopped, as in a run."""


class PlantError(StyletError):
    """The plant failed, or cannot do what was asked (a hardware plant never resets itself)."""


class OutputError(StyletError):
    """A run folder or file that cannot be written or read."""


_TRANSLATED = [
    (_stylet._ScenarioProblems, lambda e: ScenarioError(str(e).split("\n"))),
    (_stylet._PluginLoadError, lambda e: PluginError(str(e))),
    (_stylet._SafetyStop, lambda e: SafetyStop(str(e))),
    (_stylet._PlantError, lambda e: PlantError(str(e))),
    (_stylet._RunFolderError, lambda e: OutputError(str(e))),
    (_stylet._OutputError, lambda e: OutputError(str(e))),
    (_stylet._LogColumnsError, lambda e: OutputError(str(e))),
]


def _call(function, *args):
    """Calls into the core, raising the public exception for the host's error."""
    try:
        return function(*args)
    except tuple(kind for kind, _ in _TRANSLATED) as error:
        for kind, make in _TRANSLATED:
            if isinstance(error, kind):
                raise make(error) from None
        raise


def _yaml_value(value: Any) -> str:
    """A Python value as the YAML text of an override: numbers, booleans, texts and lists of them."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    return json.dumps(value)  # JSON's scalars read back as the same YAML scalars


class Scenario:
    """A validated scenario with every default filled in (``stylet validate``'s view of it).

    Made by :func:`load_scenario`. ``resolved_yaml`` is the text ``stylet run`` saves as
    scenario.resolved.yaml.
    """

    def __init__(self, path: str, overrides: Mapping[str, Any], core):
        self.path = path
        self.overrides: Dict[str, Any] = dict(overrides)
        self._core = core

    name = property(lambda self: self._core.name, doc="The scenario's name (its run folder's).")
    mode = property(lambda self: self._core.mode, doc="closed_loop, open_loop or calibration.")
    sample_time_s = property(lambda self: self._core.sample_time_s, doc="The loop period Ts [s].")
    steps = property(lambda self: self._core.steps, doc="Loop periods the run lasts.")
    plant_driver = property(lambda self: self._core.plant_driver, doc="The driver plugin's name or file.")
    controller_plugin = property(lambda self: self._core.controller_plugin, doc="The controller plugin.")
    input_space = property(lambda self: self._core.input_space, doc="virtual or tensions.")
    sensor_type = property(lambda self: self._core.sensor_type, doc="The tip sensor (ideal, gaussian, camera).")
    resolved_yaml = property(lambda self: self._core.resolved_yaml, doc="Every key with its value, as YAML.")

    def run(self, out: Optional[str] = None) -> "Run":
        """Runs the scenario as ``stylet run`` does and returns the :class:`Run`.

        With ``out``, the run folder is written there as the run goes (log.csv, summary.json,
        scenario.resolved.yaml, plots unless ``outputs.plots`` is false) and kept; without it the run is
        held in memory (a temporary folder, removed once read). The GIL is released while the run computes.
        Ctrl-C stops it at the next step boundary, tensions released and insertion stopped, and raises
        KeyboardInterrupt. Raises PluginError for a plugin that does not load, OutputError for a folder that
        cannot be written. A run that stops safely is no exception: see ``Run.state``.
        """
        if out is not None:
            _call(_stylet._run, self._core, os.path.abspath(out))
            return load_run(out)
        folder = tempfile.mkdtemp(prefix="stylet_run_")
        try:
            _call(_stylet._run, self._core, os.path.join(folder, "run"))
            run = load_run(os.path.join(folder, "run"))
            run.dir = None
            return run
        finally:
            shutil.rmtree(folder, ignore_errors=True)

    def __repr__(self) -> str:
        return f"stylet.Scenario({self.path!r}, name={self.name!r}, mode={self.mode!r})"


def load_scenario(path: str, overrides: Optional[Mapping[str, Any]] = None) -> Scenario:
    """Reads, validates and resolves a scenario file, as ``stylet validate`` does.

    ``overrides`` maps key paths to values, as ``--set key.path=value``: ``{"controller.horizon": 8,
    "reference.target_mm": [0, 10, 120]}``. Plugins are found as the command finds them
    ($STYLET_PLUGIN_PATH, then the build tree or the installed tree), and their keys checked. Raises
    ScenarioError naming file, line, column and key.
    """
    overrides = dict(overrides or {})
    texts = [f"{key}={_yaml_value(value)}" for key, value in overrides.items()]
    return Scenario(path, overrides, _call(_stylet._load_scenario, str(path), texts))


def _read_columns(file: str) -> Dict[str, np.ndarray]:
    return _call(_stylet._read_columns, str(file))


class Run:
    """A run: its outcome, its summary.json as a dict and its log.csv as NumPy arrays.

    ``log`` maps each log.csv column to an array (numbers as float64, empty cells NaN; text columns such as
    ``status`` as fixed-width str arrays). ``timing`` maps timing.csv's columns the same way: what the
    host's clock measured per step (``solve_time_us``, ``wall_time_s``, ``loop_jitter_s``,
    ``deadline_missed``, ``overrun``), kept out of log.csv so that a simulated run's log depends on the
    scenario alone. ``shapes``, where the plant reported its shape
    (centerline.csv), is a list of (step, time_s, points) with points an N x 3 array [mm], base first; it is
    read on first use, so a run whose shapes are not needed loads at the speed of its log.
    ``dir`` is the run folder (None for a run held in memory).
    """

    def __init__(self, folder: str, summary: Dict[str, Any], log: Dict[str, np.ndarray],
                 shapes_file: Optional[str] = None, timing: Optional[Dict[str, np.ndarray]] = None):
        self.dir: Optional[str] = folder
        self.summary = summary
        self.log = log
        self.timing: Dict[str, np.ndarray] = timing if timing is not None else {}
        self._shapes_file = shapes_file
        self._shapes: Optional[List[Tuple[int, float, np.ndarray]]] = None

    @property
    def shapes(self) -> Optional[List[Tuple[int, float, np.ndarray]]]:
        """centerline.csv as (step, time_s, N x 3 points [mm]) per recorded step, or None without one."""
        if self._shapes is None and self._shapes_file is not None:
            self._shapes = _shapes(self._shapes_file)
            if self._shapes is None:
                self._shapes_file = None  # no such file: stays None without looking again
        return self._shapes

    state = property(lambda self: self.summary.get("state"),
                     doc="finished, stopped (a safe stop), failed or interrupted.")
    stop_reason = property(lambda self: self.summary.get("stop_reason", ""), doc="Why, unless finished.")

    def __repr__(self) -> str:
        steps = len(next(iter(self.log.values()))) if self.log else 0
        return f"stylet.Run(state={self.state!r}, rows={steps}, dir={self.dir!r})"


def _shapes(file: str) -> Optional[List[Tuple[int, float, np.ndarray]]]:
    if not os.path.exists(file):
        return None
    columns = _read_columns(file)
    steps = columns["step"]
    if len(steps) == 0:
        return []
    points = np.stack([columns["x_mm"], columns["y_mm"], columns["z_mm"]], axis=1)
    starts = np.flatnonzero(np.r_[True, np.diff(steps) != 0])
    ends = np.r_[starts[1:], len(steps)]
    return [(int(steps[a]), float(columns["time_s"][a]), points[a:b]) for a, b in zip(starts, ends)]


def load_run(folder: str) -> Run:
    """Reads a run folder written by ``stylet run`` (or by :meth:`Scenario.run`) into a :class:`Run`."""
    summary_file = os.path.join(folder, "summary.json")
    try:
        # Opened without waiting (a FIFO would block open() until someone writes), then refused if not a file.
        descriptor = os.open(summary_file, os.O_RDONLY | os.O_NONBLOCK)
        try:
            if not stat.S_ISREG(os.fstat(descriptor).st_mode):
                raise OutputError(f"{summary_file}: not a regular file (a folder, a FIFO or a device)")
            os.set_blocking(descriptor, True)
            with open(descriptor, encoding="utf-8", closefd=False) as f:
                summary = json.load(f)
        finally:
            os.close(descriptor)
    except (OSError, ValueError) as error:
        raise OutputError(f"{summary_file}: not a run's summary: {error}") from None
    if not isinstance(summary, dict):
        raise OutputError(f"{summary_file}: not a run's summary (expected a JSON object)")
    log_file, timing_file = os.path.join(folder, "log.csv"), os.path.join(folder, "timing.csv")
    log = _read_columns(log_file) if os.path.exists(log_file) else {}
    timing = _read_columns(timing_file) if os.path.exists(timing_file) else {}
    return Run(folder, summary, log, os.path.join(folder, "centerline.csv"), timing)


class Observation:
    """What the plant reports after a step (the host's Measurement): ``tip_mm`` and ``direction`` (unit),
    ``time_s`` (the plant's clock), ``tip_age_s`` (how long before ``time_s`` the tip was acquired: a bench
    tracker's latency; 0 for a simulator), ``stage_mm``, ``tensions_N`` (measured, or None),
    ``insertion_force_N`` (or None). Make one yourself to call a controller on a state of your own."""

    def __init__(self, tip_mm=(0.0, 0.0, 0.0), direction=(0.0, 0.0, 1.0), time_s: float = 0.0,
                 stage_mm: float = 0.0, tensions_N=None, _core=None):
        self._core = _core if _core is not None else _stylet._Measurement(
            np.asarray(tip_mm, float), np.asarray(direction, float), float(time_s), float(stage_mm),
            None if tensions_N is None else np.asarray(tensions_N, float))

    tip_mm = property(lambda self: self._core.tip_mm, doc="Tip position [mm].")
    direction = property(lambda self: self._core.direction, doc="Tip direction (unit vector).")
    time_s = property(lambda self: self._core.time_s, doc="The plant's clock [s].")
    tip_age_s = property(lambda self: self._core.tip_age_s,
                         doc="How long before time_s the tip was acquired [s] (a tracker's latency; 0: at time_s).")
    stage_mm = property(lambda self: self._core.stage_mm, doc="Insertion stage position [mm].")
    tensions_N = property(lambda self: self._core.tensions_N, doc="Measured tendon tensions [N], or None.")
    insertion_force_N = property(lambda self: self._core.insertion_force_N,
                                 doc="Axial force of the stage [N], or None.")

    def __repr__(self) -> str:
        return f"stylet.Observation(time_s={self.time_s:g}, tip_mm={np.round(self.tip_mm, 4).tolist()})"


class Command:
    """A command in both representations: ``virtual_inputs`` (u_s [mm/s], u_x, u_y [rad/s]) and
    ``tensions_N`` (three tendon tensions; with the insertion speed u_s = virtual_inputs[0])."""

    def __init__(self, virtual_inputs=(0.0, 0.0, 0.0), tensions_N=(0.0, 0.0, 0.0), _core=None):
        self._core = _core if _core is not None else _stylet._Command(
            np.asarray(virtual_inputs, float), np.asarray(tensions_N, float))

    virtual_inputs = property(lambda self: self._core.virtual_inputs, doc="(u_s mm/s, u_x, u_y rad/s).")
    tensions_N = property(lambda self: self._core.tensions_N, doc="Tendon tensions [N].")
    insertion_speed_mm_per_s = property(lambda self: float(self._core.virtual_inputs[0]), doc="u_s [mm/s].")
    sequence = property(lambda self: self._core.sequence, doc="The host's sequence number once sent (else 0).")

    def __repr__(self) -> str:
        return (f"stylet.Command(virtual_inputs={np.round(self.virtual_inputs, 6).tolist()}, "
                f"tensions_N={np.round(self.tensions_N, 6).tolist()})")


class StepResult:
    """One step of a :class:`Simulation`: the ``observation`` after it, the command ``sent`` (after the
    safety layer) and whether the safety layer ``clamped`` it."""

    __slots__ = ("_core",)

    def __init__(self, core):
        self._core = core  # the wrappers are made when asked for: a loop that reads one field pays for one

    observation = property(lambda self: Observation(_core=self._core.measurement), doc="The measurement after it.")
    sent = property(lambda self: Command(_core=self._core.sent), doc="The command as sent (limited, stamped).")
    clamped = property(lambda self: self._core.clamped, doc="Whether the safety layer clamped the command.")
    tip_mm = property(lambda self: self._core.measurement.tip_mm, doc="The observation's tip [mm].")
    direction = property(lambda self: self._core.measurement.direction, doc="The observation's direction.")
    time_s = property(lambda self: self._core.measurement.time_s, doc="The observation's time [s].")


class Simulation:
    """A scenario's plant behind the host's safety layer, stepped from Python.

    Each :meth:`step` is one loop period (the scenario's ``sample_time_s``): the command checked (a
    non-finite one stops the plant and raises SafetyStop), limited (speed, tension and tension rate; the
    result says ``clamped``), stamped and sent, the plant advanced, and its measurement checked (workspace,
    depth, stale data) as in ``stylet run``. A stop releases the tensions and stops the insertion before it
    raises. A hardware plant (the bench) needs ``allow_hardware=True``, and is never reset: a person asked
    for every motion this object makes. Use it as a context manager, or call :meth:`close`.

        with stylet.Simulation(scenario) as sim:
            obs = sim.reset()
            for k in range(scenario.steps):
                obs = sim.step(virtual_inputs=(20, 0, 0.1)).observation
    """

    def __init__(self, scenario: Scenario, allow_hardware: bool = False):
        self.scenario = scenario
        self._core = _call(_stylet._Simulation, scenario._core)
        if self._core.hardware and not allow_hardware:
            self._core.close()
            raise PlantError(f"{self._core.plugin_file} drives hardware: Simulation(..., allow_hardware=True) "
                             "when a person is at the bench")
        self._applied = self._core.applied_inputs()
        self.step_index = 0
        """Steps since the last reset."""

    def reset(self) -> Observation:
        """Starts the plant (configure, reset, activate: a run's start) or, when it runs, returns it to its
        initial state (simulated plants only); returns the first observation."""
        self.step_index = 0
        return Observation(_core=_call(self._core.reset))

    def step(self, command: Optional[Command] = None, *, virtual_inputs=None, tensions_N=None,
             insertion_speed_mm_per_s: float = 0.0) -> StepResult:
        """One loop period of ``command`` (e.g. a :class:`Controller`'s), or of ``virtual_inputs`` (u_s
        mm/s, u_x, u_y rad/s) or of ``tensions_N`` (three tensions) with ``insertion_speed_mm_per_s``.
        Inputs the plant does not apply are refused (ValueError): the geometric plant takes virtual inputs,
        the multibody plant and the bench tensions."""
        given = sum(x is not None for x in (command, virtual_inputs, tensions_N))
        if given != 1:
            raise ValueError("give one of command, virtual_inputs and tensions_N")
        if command is not None:
            result = _call(self._core.step, command._core)
        elif virtual_inputs is not None:
            self._refuse_unapplied("virtual_inputs", "tensions")
            u_s, u_x, u_y = virtual_inputs
            result = _call(self._core.step_virtual, float(u_s), float(u_x), float(u_y))
        else:
            self._refuse_unapplied("tensions", "virtual_inputs")
            t1, t2, t3 = tensions_N
            result = _call(self._core.step_tensions, float(insertion_speed_mm_per_s), float(t1), float(t2), float(t3))
        self.step_index += 1
        return StepResult(result)

    def _refuse_unapplied(self, given: str, other: str) -> None:
        applied = self._applied
        if applied["known"] and not applied[given]:
            raise ValueError(f"{self.scenario.plant_driver}: this plant does not apply {given}; give {other}"
                             f"{'_N' if other == 'tensions' else ''}")

    def shape(self) -> Optional[np.ndarray]:
        """The plant's centerline now, N x 3 [mm] base first, or None for a plant that does not report one."""
        return self._core.shape()

    def reference(self, time_s: float) -> np.ndarray:
        """The scenario's reference position at time_s [mm]."""
        return self._core.reference(float(time_s))

    def reference_preview(self, controller: "Controller", time_s: Optional[float] = None) -> np.ndarray:
        """The reference as ``controller`` reads it at time_s (default: the current step's): 3 x
        preview_length points, preview_step_s apart, as the host samples it."""
        if time_s is None:
            time_s = self.step_index * self.scenario.sample_time_s
        return self._core.preview(float(time_s), controller.preview_length, controller.preview_step_s)

    @property
    def applies(self) -> Dict[str, bool]:
        """What the plant applies of a command besides the insertion speed: virtual_inputs, tensions
        (``known`` False for a plugin that does not say)."""
        return dict(self._applied)

    def close(self) -> str:
        """Tensions released, insertion stopped, the plant's lifecycle ended. Returns the problems ("")."""
        return self._core.close()

    def __enter__(self) -> "Simulation":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class Controller:
    """A scenario's controller plugin (the bilinear MPC, or any other), called from Python.

    :meth:`solve` is the host's call: the measurement and the reference preview (3 x preview_length points,
    preview_step_s apart: :meth:`Simulation.reference_preview`) in, a :class:`Command` and a report out
    (status, iterations, cost, solve_time_us, solver_failed, ...). The GIL is released while it solves.
    """

    def __init__(self, scenario: Scenario):
        self.scenario = scenario
        self._core = _call(_stylet._Controller, scenario._core)

    preview_length = property(lambda self: self._core.preview_length, doc="Reference points solve() reads.")
    preview_step_s = property(lambda self: self._core.preview_step_s, doc="Their spacing [s].")
    plugin_file = property(lambda self: self._core.plugin_file, doc="The plugin's file.")

    def reset(self) -> None:
        """Forgets the warm start and any state, as at a run's start."""
        self._core.reset()

    def solve(self, state, reference_preview) -> Tuple[Command, Dict[str, Any]]:
        """The command for ``state`` (an :class:`Observation` or a :class:`StepResult`) toward
        ``reference_preview`` [mm], with the solver's report."""
        if isinstance(state, StepResult):
            state = state.observation
        preview = np.asarray(reference_preview, float)
        command, report = self._core.solve(state._core, preview)
        return Command(_core=command), report


class Study:
    """A study folder (``stylet study run``): ``runs`` maps each runs.csv column to an array (numbers as
    float64, other columns as str arrays), ``report`` is study_summary.json (after ``stylet study report``;
    else None), ``record`` is study.json."""

    def __init__(self, folder: str, runs: Dict[str, np.ndarray], report, record):
        self.dir = folder
        self.runs = runs
        self.report = report
        self.record = record

    def __repr__(self) -> str:
        rows = len(next(iter(self.runs.values()))) if self.runs else 0
        return f"stylet.Study({self.dir!r}, runs={rows})"


def _table_columns(rows: List[List[str]], header: List[str]) -> Dict[str, np.ndarray]:
    columns: Dict[str, np.ndarray] = {}
    for i, name in enumerate(header):
        cells = [row[i] if i < len(row) else "" for row in rows]
        try:
            columns[name] = np.array([float(c) if c != "" else np.nan for c in cells], dtype=float)
        except ValueError:
            columns[name] = np.array(cells, dtype=str)
    return columns


def load_study(folder: str) -> Study:
    """Reads a study folder's runs.csv into arrays (and its report, when there is one). A folder of
    ``stylet sweep`` is read the same way from its sweep.csv."""
    table = os.path.join(folder, "runs.csv")
    if not os.path.exists(table):
        table = os.path.join(folder, "sweep.csv")
    try:
        with open(table, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except OSError as error:
        raise OutputError(f"{folder}: not a study or sweep folder: {error}") from None
    if not rows:
        raise OutputError(f"{table}: empty")

    def json_file(name):
        path = os.path.join(folder, name)
        if not os.path.exists(path):
            return None
        with open(path, encoding="utf-8") as f:
            return json.load(f)

    return Study(folder, _table_columns(rows[1:], rows[0]), json_file("study_summary.json"),
                 json_file("study.json"))
