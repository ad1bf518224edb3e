"""Study folders read as arrays, and the shipped examples run."""

import os
import subprocess
import sys

import numpy as np

import stylet
from conftest import ROOT, run_command, scenario_path


def test_a_study_folder_reads_as_arrays_with_its_report(tmp_path):
    study = tmp_path / "study.yaml"
    study.write_text("format: stylet-study/1\n"
                     f"scenarios: [{scenario_path('paper/fixed_target_1.yaml')}]\n"
                     "set: {steps: 20}\n"
                     "factors:\n  - {key: controller.horizon, values: [3, 5]}\n")
    run_command("study", "run", str(study), "--out", str(tmp_path / "out"), "-j", "2")
    read = stylet.load_study(str(tmp_path / "out"))
    assert read.report is None and read.record["runs"] == 2
    assert list(read.runs["controller.horizon"]) == [3.0, 5.0]
    assert list(read.runs["state"]) == ["finished", "finished"]
    assert read.runs["final_error_mm"].dtype == np.float64
    run_command("study", "report", str(tmp_path / "out"), "--no-plots")
    assert stylet.load_study(str(tmp_path / "out")).report is not None


def test_the_examples_run(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    for example in sorted(os.listdir(os.path.join(ROOT, "examples", "python"))):
        if not example.endswith(".py"):
            continue
        result = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "python", example),
                                 "--out", str(tmp_path / example)], capture_output=True, text=True, env=env,
                                cwd=ROOT, timeout=600)
        assert result.returncode == 0, f"{example}:\n{result.stdout}\n{result.stderr}"
