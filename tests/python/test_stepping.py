"""The plant and the controller stepped from Python, against `stylet run` and the safety layer."""

import os
import threading

import numpy as np
import pytest

import stylet
from conftest import log_text_rows, printed, run_command, scenario_path


def stepped_closed_loop(scenario):
    """The host's loop, by hand: measure, solve on the reference preview, step; the true tips."""
    controller = stylet.Controller(scenario)
    with stylet.Simulation(scenario) as sim:
        observation = sim.reset()
        controller.reset()
        tips = [observation.tip_mm]
        for _ in range(scenario.steps):
            command, report = controller.solve(observation, sim.reference_preview(controller))
            assert not report["solver_failed"]
            observation = sim.step(command).observation
            tips.append(observation.tip_mm)
    return np.array(tips)


@pytest.mark.parametrize("relative", ["paper/fixed_target_1.yaml", "multibody/closed_loop_fixed_target_plus_y.yaml"])
def test_the_mpc_stepped_from_python_reproduces_stylet_run_to_the_printed_digit(tmp_path, relative):
    scenario = stylet.load_scenario(scenario_path(relative), {"outputs.plots": False})
    tips = stepped_closed_loop(scenario)
    run_command("run", scenario_path(relative), "--out", str(tmp_path), "--set", "outputs.plots=false")
    rows = log_text_rows(tmp_path)
    header, rows = rows[0], rows[1:]
    x, y, z = header.index("x_mm"), header.index("y_mm"), header.index("z_mm")
    assert len(rows) == len(tips) == scenario.steps + 1
    for row, tip in zip(rows, tips):
        assert [row[x], row[y], row[z]] == [printed(v) for v in tip]


def test_a_python_controller_steers_the_multibody_plant():
    scenario = stylet.load_scenario(scenario_path("multibody/closed_loop_fixed_target_plus_y.yaml"))
    with stylet.Simulation(scenario) as sim:
        assert sim.applies == {"known": True, "virtual_inputs": False, "tensions": True}
        sim.reset()
        for _ in range(40):
            result = sim.step(tensions_N=(3.0, 0.0, 0.0), insertion_speed_mm_per_s=20.0)
        assert result.tip_mm[1] > 1.0  # tendon 1 bends toward +y
        assert result.time_s == pytest.approx(2.0)
        shape = sim.shape()
        assert shape.shape[1] == 3 and np.allclose(shape[-1], result.tip_mm, atol=1e-6)
        with pytest.raises(ValueError, match="does not apply virtual_inputs"):
            sim.step(virtual_inputs=(20.0, 0.1, 0.0))


def test_the_safety_layer_clamps_and_stops_as_in_a_run():
    scenario = stylet.load_scenario(scenario_path("multibody/closed_loop_fixed_target_plus_y.yaml"))
    with stylet.Simulation(scenario) as sim:
        sim.reset()
        result = sim.step(tensions_N=(50.0, 0.0, 0.0), insertion_speed_mm_per_s=20.0)
        assert result.clamped  # safety.max_tension_N and the tension rate
        assert result.sent.tensions_N[0] <= 7.0 and result.sent.sequence == 1
        with pytest.raises(stylet.SafetyStop, match="tensions released, insertion stopped"):
            sim.step(tensions_N=(float("nan"), 0.0, 0.0))
        with pytest.raises(stylet.PlantError, match="not running"):
            sim.step(tensions_N=(1.0, 0.0, 0.0))
        sim.reset()  # a simulated plant starts again
        assert sim.step(tensions_N=(1.0, 0.0, 0.0), insertion_speed_mm_per_s=10.0).time_s == pytest.approx(0.05)


def test_the_geometric_plant_takes_virtual_inputs_and_gives_the_reference():
    scenario = stylet.load_scenario(scenario_path("paper/tracking_helix.yaml"))
    controller = stylet.Controller(scenario)
    assert controller.preview_length == 6 and controller.preview_step_s == pytest.approx(0.05)  # N = 5, t_k too
    with stylet.Simulation(scenario) as sim:
        first = sim.reset()
        assert np.allclose(first.tip_mm, 0.0) and np.allclose(first.direction, [0, 0, 1])
        assert first.tip_age_s == 0.0  # a simulator's tip is current
        preview = sim.reference_preview(controller)
        assert preview.shape == (3, 6)
        assert np.allclose(preview[:, 1], sim.reference(0.05))
        result = sim.step(virtual_inputs=(20.0, 0.0, 0.0))
        assert result.tip_mm[2] == pytest.approx(1.0)
        with pytest.raises(ValueError, match="does not apply tensions"):
            sim.step(tensions_N=(1.0, 0.0, 0.0))
    # States of one's own: the MPC answers each (behind the reference it inserts, ahead of it it backs off).
    behind, report = controller.solve(stylet.Observation(tip_mm=(0, 0, -5)), preview)
    assert report["status"] == "converged" and behind.insertion_speed_mm_per_s > 0
    ahead, _ = controller.solve(stylet.Observation(tip_mm=(0, 0, 10)), preview)
    assert ahead.insertion_speed_mm_per_s < 0
    with pytest.raises(ValueError, match="expected 3 x 6 points"):
        controller.solve(first, np.zeros((3, 2)))


def test_an_open_loop_scenario_has_no_controller_and_hardware_needs_a_person():
    with pytest.raises(stylet.PluginError, match="no controller plugin"):
        stylet.Controller(stylet.load_scenario(scenario_path("multibody/default_insertion.yaml")))
    bench = stylet.load_scenario(scenario_path("bench/fixed_target_plus_y.yaml"))
    with pytest.raises(stylet.PlantError, match="allow_hardware=True"):
        stylet.Simulation(bench)


def test_every_public_name_is_documented():
    for name in stylet.__all__:
        item = getattr(stylet, name)
        assert item.__doc__ and len(item.__doc__.strip()) > 20, name
    for cls in (stylet.Simulation, stylet.Controller, stylet.Scenario, stylet.Run):
        for member, value in vars(cls).items():
            if not member.startswith("_") and (callable(value) or isinstance(value, property)):
                assert value.__doc__, f"{cls.__name__}.{member}"


def test_stepping_an_anatomy_scenario_straight_at_an_organ_stops_before_its_margin_as_a_run_does():
    scenario = stylet.load_scenario(scenario_path("anatomy/cervix_geometric.yaml"))
    with stylet.Simulation(scenario) as sim:
        sim.reset()
        with pytest.raises(stylet.SafetyStop, match="before crossing") as stop:
            for _ in range(scenario.steps):
                last = sim.step(tensions_N=(0.0, 0.0, 0.0), insertion_speed_mm_per_s=20.0)
        assert "tensions released, insertion stopped" in str(stop.value)
    assert last.tip_mm[2] < 120.0  # stopped at the first organ in the way, far from the depth limit


def test_reset_restarts_a_simulated_plant_that_stopped_itself(tmp_path):
    driver = os.path.join(os.environ["STYLET_TEST_PLUGIN_DIR"], "libstylet_driver_test_faults_past_5_mm.so")
    (tmp_path / "stalls.yaml").write_text(
        f"steps: 40\nplant: {{driver: '{driver}'}}\nreference: {{type: fixed, target_mm: [0, 0, 100]}}\n")
    scenario = stylet.load_scenario(str(tmp_path / "stalls.yaml"))
    with stylet.Simulation(scenario) as sim:
        for attempt in range(3):  # not once: every time
            first = sim.reset()
            assert first.tip_mm[2] == pytest.approx(0.0)
            with pytest.raises(stylet.PlantError, match="stalled past 5 mm"):
                for _ in range(20):
                    sim.step(virtual_inputs=(20.0, 0.0, 0.0))


def test_two_threads_solving_on_one_controller_take_turns_and_get_what_one_thread_gets():
    scenario = stylet.load_scenario(scenario_path("paper/fixed_target_1.yaml"))
    controller = stylet.Controller(scenario)
    with stylet.Simulation(scenario) as sim:
        observation = sim.reset()
        preview = sim.reference_preview(controller)
    states = [stylet.Observation(tip_mm=(0.0, 0.0, float(z))) for z in range(0, 40, 2)]
    alone = stylet.Controller(scenario)
    expected = []
    for state in states:
        alone.reset()  # each solve from a cold start, so the order of the threads does not matter
        expected.append(alone.solve(state, preview)[0].virtual_inputs)
    results, errors = {}, []

    def work(offset):
        try:
            for i in range(offset, len(states), 2):
                for _ in range(50):
                    controller.reset()
                    command, _ = controller.solve(states[i], preview)
                results[i] = command.virtual_inputs
        except Exception as error:  # noqa: BLE001 - reported below
            errors.append(error)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    # A thread's reset and solve may interleave with the other's: each solve then warm-starts from the
    # other's state, so the answers agree to the solver's tolerance, not bit for bit.
    for i, want in enumerate(expected):
        assert np.all(np.isfinite(results[i])) and np.allclose(results[i], want, atol=1e-2), i
    assert observation is not None


def test_load_run_on_a_fifo_is_an_output_error_not_a_wait(tmp_path):
    run_command("run", scenario_path("paper/fixed_target_1.yaml"), "--out", str(tmp_path / "run"),
                "--set", "steps=5", "--set", "outputs.plots=false")
    os.remove(tmp_path / "run" / "log.csv")
    os.mkfifo(tmp_path / "run" / "log.csv")
    with pytest.raises(stylet.OutputError, match="not a regular file"):
        stylet.load_run(str(tmp_path / "run"))
    os.rename(tmp_path / "run" / "summary.json", tmp_path / "run" / "kept.json")
    os.mkfifo(tmp_path / "run" / "summary.json")
    with pytest.raises(stylet.OutputError, match="not a regular file"):
        stylet.load_run(str(tmp_path / "run"))
