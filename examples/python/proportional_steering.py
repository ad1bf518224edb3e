"""A proportional steering law in Python against the bilinear MPC, both on the multibody plant.

The law turns the tip toward the target: the heading error (the direction to the target less the tip's
direction), in the plane across the tip, is the bend wanted; each tendon pulls with the part of it along its
own bending direction (tendon 1 bends toward +y, tendons 2 and 3 at 120 degrees from it). The MPC is the
scenario's own controller plugin, stepped the same way. Both go through the host's safety layer.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/proportional_steering.py [--out DIR]
"""

import argparse
import math
import os

import numpy as np

import stylet

SCENARIO = "scenarios/multibody/closed_loop_fixed_target_plus_y.yaml"
TENDON_DIRECTIONS = np.array([[math.cos(math.pi / 2 + 2 * math.pi * j / 3),
                               math.sin(math.pi / 2 + 2 * math.pi * j / 3)] for j in range(3)])


def proportional(observation, target_mm, gain_N=40.0, max_tension_N=7.0):
    to_target = target_mm - observation.tip_mm
    wanted = to_target / np.linalg.norm(to_target) - observation.direction
    tensions = np.clip(gain_N * TENDON_DIRECTIONS @ wanted[:2], 0.0, max_tension_N)
    return stylet.Command(virtual_inputs=(20.0, 0.0, 0.0), tensions_N=tensions)


def steer(scenario, law, target_mm):
    """Steps the law until the tip reaches the target's depth (or the scenario's steps end)."""
    with stylet.Simulation(scenario) as sim:
        observation = sim.reset()
        path = [observation.tip_mm]
        for _ in range(scenario.steps):
            if observation.tip_mm[2] >= target_mm[2]:
                break
            observation = sim.step(law(sim, observation)).observation
            path.append(observation.tip_mm)
        return np.array(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="results/python_steering")
    out = parser.parse_args().out
    os.makedirs(out, exist_ok=True)
    scenario = stylet.load_scenario(SCENARIO)
    target = stylet.Simulation(scenario).reference(0.0)

    mpc = stylet.Controller(scenario)
    mpc.reset()
    paths = {
        "proportional": steer(scenario, lambda sim, obs: proportional(obs, target), target),
        "bilinear MPC": steer(scenario, lambda sim, obs: mpc.solve(obs, sim.reference_preview(mpc))[0], target),
    }
    for name, path in paths.items():
        print(f"{name:>14}: {np.linalg.norm(path[-1] - target):.3f} mm from the target after {len(path) - 1} "
              f"steps, tip at {np.round(path[-1], 2)}")

    import matplotlib.pyplot as plt
    figure, axis = plt.subplots(figsize=(6, 4))
    for name, path in paths.items():
        axis.plot(path[:, 2], path[:, 1], label=name)
    axis.plot(target[2], target[1], "kx", label="target")
    axis.set_xlabel("z [mm]")
    axis.set_ylabel("y [mm]")
    axis.legend()
    figure.savefig(os.path.join(out, "steering.png"), dpi=120)
    print(f"plot: {os.path.join(out, 'steering.png')}")


if __name__ == "__main__":
    main()
