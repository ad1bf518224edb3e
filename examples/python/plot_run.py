"""Runs a scenario from Python and plots its tip against the reference and its tensions with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_run.py [SCENARIO] [--out DIR]
"""

import argparse
import os

import stylet


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="scenarios/multibody/closed_loop_moving_target.yaml")
    parser.add_argument("--out", default="results/python_plot_run")
    arguments = parser.parse_args()
    os.makedirs(arguments.out, exist_ok=True)
    run = stylet.load_scenario(arguments.scenario, {"outputs.plots": False}).run()
    log = run.log
    print(f"{run.summary['scenario']}: {run.state}, final error {run.summary['final_error_mm']:.3f} mm, "
          f"max {run.summary['max_error_mm']:.3f} mm over {len(log['step']) - 1} steps")

    import matplotlib.pyplot as plt
    figure, (position, tension) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for axis_name in ("x", "y", "z"):
        line, = position.plot(log["time_s"], log[f"{axis_name}_mm"], label=f"{axis_name} tip")
        position.plot(log["time_s"], log[f"ref_{axis_name}_mm"], "--", color=line.get_color(),
                      label=f"{axis_name} reference")
    position.set_ylabel("mm")
    position.legend(ncol=3, fontsize=8)
    for tendon in (1, 2, 3):
        tension.plot(log["time_s"], log[f"tension{tendon}_N"], label=f"tendon {tendon}")
    tension.set_xlabel("time [s]")
    tension.set_ylabel("tension [N]")
    tension.legend(fontsize=8)
    file = os.path.join(arguments.out, f"{run.summary['scenario']}.png")
    figure.savefig(file, dpi=120)
    print(f"plot: {file}")


if __name__ == "__main__":
    main()
