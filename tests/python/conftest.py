"""Shared pieces of the Python package's tests (run by ctest as Python.pytest from the project's root, with
the package on PYTHONPATH and the plugins on STYLET_PLUGIN_PATH)."""

import os
import subprocess
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STYLET = os.environ.get("STYLET_BINARY", os.path.join(ROOT, "build", "bin", "stylet"))



def scenario_path(relative):
    return os.path.join(ROOT, "scenarios", relative)


def run_command(*args, check=True):
    """`stylet ARGS`; its completed process."""
    result = subprocess.run([STYLET, *args], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"stylet {' '.join(args)} exited {result.returncode}:\n{result.stderr}")
    return result


def log_text_rows(folder):
    """log.csv's rows as texts (the host's own timings are in timing.csv: log.csv is the same every run)."""
    with open(os.path.join(folder, "log.csv")) as f:
        return [row.split(",") for row in f.read().splitlines()]


def printed(value):
    """A number as log.csv prints it (10 significant digits)."""
    return f"{value:.10g}"


@pytest.fixture
def python():
    return sys.executable


__all__ = ["ROOT", "STYLET", "scenario_path", "run_command", "log_text_rows", "printed", "np"]
