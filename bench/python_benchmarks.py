"""What the Python package costs over the C++ host, measured in one process (docs/python.md quotes it):

- the step API: a Python loop of Simulation.step on the geometric plant against the same loop in C++
  (SafePlant::step and the checked measurement, through the same object), per step;
- a run's log into NumPy: load_run of a 10^5-step run (log.csv written by `stylet run`), and the parse of its
  log.csv alone (apps/run/log_columns.cpp with the arrays made of it: the machine's own speed shows in it), and
  a user's first load: load_run in new interpreters that have only imported stylet.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_benchmarks.py [--steps 20000] [--repeats 5]
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy

import stylet

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(ROOT, "scenarios", "paper", "fixed_target_1.yaml")
STYLET = os.environ.get("STYLET_BINARY", os.path.join(ROOT, "build", "bin", "stylet"))


def step_overhead(steps, repeats):
    scenario = stylet.load_scenario(SCENARIO)
    inputs = (0.001, 0.0, 0.0)  # a crawl: the tip stays inside every limit for the whole loop
    python_s, cpp_s = [], []
    with stylet.Simulation(scenario) as sim:
        command = stylet.Command(virtual_inputs=inputs)
        for _ in range(repeats):
            cpp_s.append(sim._core._time_loop(command._core, steps) / steps)
            sim.reset()
            start = time.perf_counter()
            for _ in range(steps):
                sim.step(command)
            python_s.append((time.perf_counter() - start) / steps)
            keyword_start = time.perf_counter()
            sim.reset()
            for _ in range(steps):
                sim.step(virtual_inputs=inputs)
            python_s.append((time.perf_counter() - keyword_start) / steps)
    best_cpp, best_python = min(cpp_s), min(python_s[0::2])
    best_keywords = min(python_s[1::2])
    print(f"geometric plant, {steps} steps, best of {repeats}: C++ loop {best_cpp * 1e6:.2f} us/step, "
          f"Python loop of sim.step(command) {best_python * 1e6:.2f} us/step (+{(best_python - best_cpp) * 1e6:.2f} us), "
          f"of sim.step(virtual_inputs=...) {best_keywords * 1e6:.2f} us/step (+{(best_keywords - best_cpp) * 1e6:.2f} us)")


def fresh_memory_ms(megabytes):
    """What this machine charges for new memory written once (its page faults), measured first thing in the
    process: the floor under a first load, whatever the parse."""
    start = time.perf_counter()
    numpy.ones(megabytes * 1024 * 1024 // 8)
    return (time.perf_counter() - start) * 1e3


def first_load_in_a_new_interpreter_ms(folder):
    """A user's first load: a new interpreter that has imported stylet (the import not timed) loads the run."""
    code = ("import time, stylet; start = time.perf_counter(); stylet.load_run(%r); "
            "print((time.perf_counter() - start) * 1e3)" % folder)
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(stylet.__file__))))
    return float(out.stdout)


def log_load(rows, repeats):
    with tempfile.TemporaryDirectory(prefix="stylet_bench_") as folder:
        subprocess.run([STYLET, "run", SCENARIO, "--out", folder, "--set", f"steps={rows - 1}", "--set",
                        "outputs.plots=false", "--set", "outputs.shape_every_steps=0"],
                       check=True, capture_output=True)
        size_mb = os.path.getsize(os.path.join(folder, "log.csv")) / 1e6
        os.sync()  # the file written back first: its write-back would otherwise share the cores with the load
        fresh = sorted(first_load_in_a_new_interpreter_ms(folder) for _ in range(repeats))
        times, parse = [], []
        for _ in range(repeats):
            start = time.perf_counter()
            run = stylet.load_run(folder)
            times.append(time.perf_counter() - start)
        for _ in range(repeats):  # the C++ parse of log.csv and its NumPy arrays alone, without the summary
            start = time.perf_counter()
            stylet._stylet._read_columns(os.path.join(folder, "log.csv"))
            parse.append(time.perf_counter() - start)
        columns = len(run.log)
        print(f"load_run of a {len(run.log['step'])}-row log.csv ({columns} columns, {size_mb:.1f} MB) into NumPy: "
              f"first {times[0] * 1e3:.1f} ms, median {sorted(times)[len(times) // 2] * 1e3:.1f}, best "
              f"{min(times) * 1e3:.1f} ms of {repeats} (each into new memory); the log.csv parse "
              f"alone best {min(parse) * 1e3:.1f} ms; the first load_run of a new interpreter, {repeats} of them: "
              f"median {fresh[len(fresh) // 2]:.1f} ms, {fresh[0]:.1f}-{fresh[-1]:.1f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--rows", type=int, default=100001)
    parser.add_argument("--repeats", type=int, default=5)
    arguments = parser.parse_args()
    fresh = fresh_memory_ms(32)
    step_overhead(arguments.steps, arguments.repeats)
    log_load(arguments.rows, arguments.repeats)
    print(f"32 MB of new memory written once (the process's first): {fresh:.1f} ms")


if __name__ == "__main__":
    main()
