"""What a run's log.csv says about the model, the sensor and the solver (docs/sensing.md and
docs/tension_aware_mpc.md quote it):

- the geometric model's one-step prediction: each row's true tip state carried one period under the row's
  commanded virtual inputs (the paper's model, integrated exactly), against the next row's true tip;
- the sensor's reading against the true tip when it was acquired, per axis (rows with sensed_true_*);
- the median solve time by the solver's iteration count (for box_ilqr: rollouts).

    PYTHONPATH=build/python /usr/bin/python3 bench/run_log_analysis.py RUN_DIR...
"""

import argparse
import sys

import numpy as np

import stylet


def _rotation_coefficients(x_squared):
    """sin x / x, (1 - cos x) / x^2, (x - sin x) / x^3 from x^2, by series near 0."""
    small = x_squared < 1e-6
    x = np.sqrt(np.where(small, 1.0, x_squared))
    series = (1 - x_squared / 6 + x_squared**2 / 120, 0.5 - x_squared / 24 + x_squared**2 / 720,
              1 / 6 - x_squared / 120 + x_squared**2 / 5040)
    closed = (np.sin(x) / x, (1 - np.cos(x)) / x**2, (x - np.sin(x)) / x**3)
    return [np.where(small, s, c) for s, c in zip(series, closed)]


def exact_step(position, direction, inputs, period_s):
    """The model's zero-order-hold step (controller/geometric_model.cpp), rows at once."""
    w = np.column_stack([inputs[:, 1], inputs[:, 2], np.zeros(len(inputs))])
    wd = np.cross(w, direction)
    wwd = np.cross(w, wd)
    sinc, cosc, sinc3 = _rotation_coefficients(np.sum(w * w, axis=1) * period_s**2)
    t = period_s
    moved = position + inputs[:, :1] * (t * direction - t**2 * cosc[:, None] * wd + t**3 * sinc3[:, None] * wwd)
    turned = direction - t * sinc[:, None] * wd + t**2 * cosc[:, None] * wwd
    return moved, turned


def prediction_errors_mm(log):
    """The one-step prediction error of every row but the last [mm]."""
    position = np.column_stack([log["x_mm"], log["y_mm"], log["z_mm"]])
    direction = np.column_stack([log["dx"], log["dy"], log["dz"]])
    inputs = np.column_stack([log["u_s_mm_per_s"], log["u_x_rad_per_s"], log["u_y_rad_per_s"]])
    periods = np.diff(log["time_s"])
    predicted = np.empty((len(periods), 3))
    for period in np.unique(np.round(periods, 12)):  # a run has one period; a bench run's clock jitters
        rows = np.flatnonzero(np.isclose(periods, period, rtol=0, atol=1e-12))
        predicted[rows], _ = exact_step(position[rows], direction[rows], inputs[rows], period)
    return np.linalg.norm(predicted - position[1:], axis=1)


def report(folder):
    run = stylet.load_run(folder)
    log = run.log
    print(f"{folder}: {len(log['step'])} rows")
    errors = prediction_errors_mm(log)
    moved = np.linalg.norm(np.diff(np.column_stack([log["x_mm"], log["y_mm"], log["z_mm"]]), axis=0), axis=1)
    print(f"  model's one-step prediction of the true tip: median {np.median(errors) * 1e3:.2f} um, "
          f"max {errors.max() * 1e3:.2f} um (the tip moved {np.median(moved):.3f} mm median a step)")
    if "sensed_true_x_mm" in log:
        error = np.column_stack([log[f"meas_{a}_mm"] - log[f"sensed_true_{a}_mm"] for a in "xyz"])
        error = error[np.all(np.isfinite(error), axis=1)]
        print("  reading - true tip when acquired, per axis x, y, z: mean "
              f"{np.round(error.mean(axis=0), 4).tolist()} mm, standard deviation "
              f"{np.round(error.std(axis=0), 4).tolist()} mm")
    iterations, times = log["solver_iterations"][:-1], run.timing["solve_time_us"][:-1]
    counts = sorted(np.unique(iterations[np.isfinite(iterations)]), key=lambda n: -np.sum(iterations == n))
    shown = ", ".join(f"{int(n)}: {np.sum(iterations == n)} solves, median {np.median(times[iterations == n]):.1f} us"
                      for n in counts[:4])
    print(f"  solve time by solver iterations (the four most frequent counts): {shown}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="run folders written by `stylet run`")
    for folder in parser.parse_args().runs:
        try:
            report(folder)
        except (stylet.OutputError, KeyError) as error:
            sys.exit(f"{folder}: {error}")


if __name__ == "__main__":
    main()
