"""Reads a study's runs table as NumPy arrays and plots a metric against a factor, by the factor's level.

Without a study folder it runs a small one first (the paper's fixed target over the MPC's horizon), with
the `stylet` command.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_study.py [STUDY_DIR] [--out DIR]
"""

import argparse
import os
import subprocess

import numpy as np

import stylet

STUDY = """format: stylet-study/1
scenarios: [{scenario}]
set: {{steps: 120}}
factors:
  - {{key: controller.horizon, values: [2, 3, 5, 8]}}
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", nargs="?")
    parser.add_argument("--out", default="results/python_plot_study")
    parser.add_argument("--factor", default="controller.horizon")
    parser.add_argument("--metric", default="final_error_mm")
    arguments = parser.parse_args()
    os.makedirs(arguments.out, exist_ok=True)
    folder = arguments.study
    if folder is None:
        file = os.path.join(arguments.out, "horizon.yaml")
        with open(file, "w") as f:
            f.write(STUDY.format(scenario=os.path.abspath("scenarios/paper/fixed_target_1.yaml")))
        folder = os.path.join(arguments.out, "horizon")
        stylet_command = os.environ.get("STYLET_BINARY", "build/bin/stylet")
        subprocess.run([stylet_command, "study", "run", file, "--out", folder], check=True)
    study = stylet.load_study(folder)
    factor, metric = study.runs[arguments.factor], study.runs[arguments.metric]
    for level in np.unique(factor):
        values = metric[factor == level]
        print(f"{arguments.factor} = {level:g}: {arguments.metric} mean {np.nanmean(values):.4f} over {len(values)} run(s)")

    import matplotlib.pyplot as plt
    figure, axis = plt.subplots(figsize=(6, 4))
    axis.plot(factor, metric, "o")
    axis.set_xlabel(arguments.factor)
    axis.set_ylabel(arguments.metric)
    file = os.path.join(arguments.out, "study.png")
    figure.savefig(file, dpi=120)
    print(f"plot: {file}")


if __name__ == "__main__":
    main()
