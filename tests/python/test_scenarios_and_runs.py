"""Scenarios and whole runs from Python against the command's own outputs."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import stylet
from conftest import ROOT, STYLET, log_text_rows, run_command, scenario_path


def test_the_version_and_the_abi_are_the_commands():
    version = run_command("--version").stdout
    assert version.startswith(f"stylet {stylet.__version__} ")
    assert f"plugin ABI {stylet.plugin_abi_version})" in version


def test_a_paper_scenario_run_from_python_logs_what_stylet_run_logs(tmp_path):
    scenario = stylet.load_scenario(scenario_path("paper/fixed_target_1.yaml"), {"outputs.plots": False})
    run = scenario.run()
    assert run.dir is None  # held in memory: its folder is gone
    assert run.state == "finished"
    assert run.summary["final_error_mm"] == pytest.approx(0.1444, abs=5e-5)  # the paper figure's run
    command = tmp_path / "command"
    run_command("run", scenario_path("paper/fixed_target_1.yaml"), "--out", str(command),
                "--set", "outputs.plots=false")
    folder = command  # one scenario: --out is its run folder
    with open(folder / "summary.json") as f:
        summary = json.load(f)
    assert run.summary["final_error_mm"] == summary["final_error_mm"]
    smoothness = run.summary["tension_smoothness"]
    assert smoothness["jump_threshold_N"] == 1.0 and len(smoothness["tendons"]) == 3
    assert smoothness["total_variation_N"] == pytest.approx(sum(t["total_variation_N"] for t in smoothness["tendons"]))
    # The same log, column for column (the host's timings apart), to the printed digit.
    kept = tmp_path / "kept"
    scenario.run(out=str(kept))
    assert log_text_rows(kept) == log_text_rows(folder)
    assert len(run.log["x_mm"]) == 211
    assert run.log["x_mm"].dtype == np.float64
    assert run.log["status"].dtype.kind == "U" and run.log["status"][1] == "converged"


def test_load_run_reads_a_command_run_into_arrays(tmp_path):
    run_command("run", scenario_path("multibody/closed_loop_fixed_target_plus_y.yaml"), "--out", str(tmp_path),
                "--set", "outputs.plots=false", "--set", "duration_s=1")
    run = stylet.load_run(str(tmp_path))
    assert run.state == "finished" and run.stop_reason == ""
    with open(tmp_path / "log.csv") as f:
        header, *rows = [line.split(",") for line in f.read().splitlines()]
    for i, name in enumerate(header):
        column = run.log[name]
        assert len(column) == len(rows)
        if column.dtype.kind == "U":
            assert list(column) == [row[i] for row in rows]
        else:
            assert np.array_equal(column, [float(row[i]) if row[i] else np.nan for row in rows], equal_nan=True)
    # The plant reported its shape: centerline.csv's every 10th step and the last.
    assert run.shapes is not None and run.shapes[0][0] == 0
    step, time_s, points = run.shapes[-1]
    assert step == 20 and points.shape[1] == 3 and points.shape[0] > 20
    assert np.allclose(points[-1], [run.log["x_mm"][-1], run.log["y_mm"][-1], run.log["z_mm"][-1]], atol=1e-6)


def test_overrides_take_python_values():
    scenario = stylet.load_scenario(scenario_path("paper/fixed_target_1.yaml"),
                                    {"controller.horizon": 8, "reference.target_mm": np.array([1.0, 2.0, 140.0]),
                                     "outputs.plots": False, "name": "renamed"})
    assert scenario.name == "renamed"
    assert "horizon: 8" in scenario.resolved_yaml
    assert "target_mm: [1.0, 2.0, 140.0]" in scenario.resolved_yaml


def test_a_bad_scenario_names_file_line_column_and_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("sample_time_s: 0.05\nsteps: 10\ncontroller:\n  horizon: many\n")
    with pytest.raises(stylet.ScenarioError) as caught:
        stylet.load_scenario(str(bad))
    error = caught.value
    assert error.file == str(bad) and error.line == 4 and error.column == 12
    assert error.key == "controller.horizon"
    assert "expected an integer" in str(error)


def test_a_bad_override_names_its_key():
    with pytest.raises(stylet.ScenarioError) as caught:
        stylet.load_scenario(scenario_path("paper/fixed_target_1.yaml"), {"controller.horizon": -1})
    assert caught.value.key == "controller.horizon" and caught.value.line is None
    with pytest.raises(stylet.ScenarioError) as unknown:
        stylet.load_scenario(scenario_path("paper/fixed_target_1.yaml"), {"controller.horizn": 3})
    assert "controller.horizn" in str(unknown.value)


def test_a_plugin_that_does_not_load_names_the_file(tmp_path):
    broken = tmp_path / "libstylet_driver_broken.so"
    broken.write_bytes(b"not an ELF file")
    with pytest.raises((stylet.PluginError, stylet.ScenarioError)) as caught:
        stylet.load_scenario(scenario_path("paper/fixed_target_1.yaml"), {"plant.driver": str(broken)}).run()
    assert str(broken) in str(caught.value)


def test_ctrl_c_stops_a_run_at_a_step_boundary_and_raises_keyboardinterrupt(tmp_path):
    # A long multibody run in a child interpreter; SIGINT once it has begun.
    out = tmp_path / "run"
    program = (
        "import stylet\n"
        f"s = stylet.load_scenario({scenario_path('multibody/closed_loop_moving_target.yaml')!r},"
        " {'duration_s': 600, 'outputs.plots': False})\n"
        f"s.run(out={str(out)!r})\n")
    child = subprocess.Popen([sys.executable, "-c", program], stderr=subprocess.PIPE, text=True,
                             env=dict(os.environ))
    deadline = time.monotonic() + 60
    while not (out / "log.csv").exists() or (out / "log.csv").stat().st_size < 20000:
        assert time.monotonic() < deadline and child.poll() is None
        time.sleep(0.05)
    child.send_signal(signal.SIGINT)
    _, stderr = child.communicate(timeout=60)
    assert child.returncode != 0
    assert "KeyboardInterrupt" in stderr
    run = stylet.load_run(str(out))
    assert run.state == "interrupted"
    assert run.summary["safe_state_reached"] is True
    assert 0 < len(run.log["step"]) < 12000


def test_a_camera_scenario_finds_the_media_module_from_python():
    run = stylet.load_scenario(scenario_path("camera/closed_loop_fixed_target_plus_y.yaml"),
                               {"duration_s": 0.3, "outputs.plots": False}).run()
    assert run.state == "finished", run.stop_reason
    assert run.summary["sensor"]["type"] == "camera" and run.summary["sensor"]["readings"] > 0
