"""Shared pieces of the Python package's tests (run by ctest as Python.pytest from the project's root, with
the package on PYTHONPATH and the plugins on STYLET_PLUGIN_PATH)."""

import os
import subprocess
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STYLET = os.environ.get("STYLET_BINARY", os.path.join(ROOT, "build", "bin", "stylet"))

# log.csv columns that measure the host's own time: they differ between any two runs.
TIMING_COLUMNS = {"solve_time_us", "wall_time_s", "loop_jitter_s", "deadline_missed", "overrun"}


def scenario_path(relative):
    return os.path.join(ROOT, "scenarios", relative)


def run_command(*args, check=True):
    """`stylet ARGS`; its completed process."""
    result = subprocess.run([STYLET, *args], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"stylet {' '.join(args)} exited {result.returncode}:\n{result.stderr}")
    return result


def log_text_rows(folder):
    """log.csv's rows as texts, the timing columns left out."""
    with open(os.path.join(folder, "log.csv")) as f:
        lines = f.read().splitlines()
    header = lines[0].split(",")
    keep = [i for i, name in enumerate(header) if name not in TIMING_COLUMNS]
    return [[row.split(",")[i] for i in keep] for row in lines]


def printed(value):
    """A number as log.csv prints it (10 significant digits)."""
    return f"{value:.10g}"


@pytest.fixture
def python():
    return sys.executable


__all__ = ["ROOT", "STYLET", "TIMING_COLUMNS", "scenario_path", "run_command", "log_text_rows", "printed", "np"]
