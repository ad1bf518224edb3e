"""bench/run_log_analysis.py: the model's one-step prediction it reports is the model's."""

import importlib.util
import os

import numpy as np

import stylet
from conftest import ROOT, scenario_path


def analysis():
    spec = importlib.util.spec_from_file_location("run_log_analysis", os.path.join(ROOT, "bench",
                                                                                     "run_log_analysis.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_exact_step_is_the_geometric_plants_own(tmp_path):
    # The geometric plant integrated exactly: its log is the model, so the prediction is exact to the printing.
    run = stylet.load_scenario(scenario_path("paper/tracking_helix.yaml"),
                               overrides={"plant.discretization": "exact", "steps": 40}).run(out=str(tmp_path))
    errors = analysis().prediction_errors_mm(run.log)
    assert len(errors) == len(run.log["step"]) - 1
    assert np.max(errors) < 1e-6


def test_the_model_predicts_the_multibody_plant_to_micrometres(tmp_path):
    run = stylet.load_scenario(scenario_path("multibody/closed_loop_moving_target.yaml"),
                               overrides={"duration_s": 2, "outputs.plots": False}).run(out=str(tmp_path))
    errors = analysis().prediction_errors_mm(run.log)
    assert np.median(errors) < 0.002 and np.max(errors) < 0.01
