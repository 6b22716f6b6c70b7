"""The cost of going through Python (issue 24's performance figures; a benchmark, not a test):

  1. 1000 stride-map calls of the exact model (the rimless wheel) in a Python loop, against the same
     loop in C++ (pdw_python_bench_baseline);
  2. a 300-step ODE simulation returned as NumPy arrays, against the C++ call (commands::simulate
     keeping its trajectory);
  3. two simulations on two Python threads, against one (the GIL released: ideally 1x on 2 cores).

    cmake --build build --target pdw_python pdw_python_bench_baseline
    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_pdw.py [--build build]

Each figure is the best of several runs; the machine's other load shows in (3) most."""
import argparse
import json
import os
import pathlib
import subprocess
import threading
import time

import numpy as np

import pdw

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXACT = ROOT / "assets/walkers/rimless-wheel.json"
ODE = ROOT / "assets/walkers/slope0.05-push.json"


def best_of(repeats, f):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--rounds", type=int, default=3, help="C++ and Python measured in turn, this many times")
    args = parser.parse_args()
    baseline_command = [str(pathlib.Path(args.build) / "python/pdw_python_bench_baseline"), str(EXACT), str(ODE)]

    w = pdw.load_walker(EXACT)
    P, x = pdw.stride_map(w), w.start
    ode = pdw.load_walker(ODE)

    def strides():
        for _ in range(1000):
            P(x)

    def two_threads():
        threads = [threading.Thread(target=lambda: pdw.simulate(ode, steps=300)) for _ in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    # In turn, so that the machine's load falls on both sides alike; the best of each side counts.
    figures = {"py_strides": [], "cc_strides": [], "py_simulate": [], "cc_simulate": [], "one": [], "two": []}
    for r in range(args.rounds):
        baseline = json.loads(subprocess.run(baseline_command, capture_output=True, text=True, check=True).stdout)
        figures["cc_strides"].append(baseline["stride_map_1000"])
        figures["cc_simulate"].append(baseline["simulate_300"])
        figures["py_strides"].append(best_of(5, strides))
        figures["py_simulate"].append(best_of(1, lambda: pdw.simulate(ode, steps=300).trajectory))
        figures["one"].append(best_of(1, lambda: pdw.simulate(ode, steps=300)))
        figures["two"].append(best_of(1, two_threads))
        print(f"round {r + 1}: " + ", ".join(f"{k} {v[-1]:.4g} s" for k, v in figures.items()), flush=True)
    best = {k: min(v) for k, v in figures.items()}
    print(f"1000 exact stride-map calls (rimless wheel): Python {best['py_strides'] * 1e3:.2f} ms, C++ {best['cc_strides'] * 1e3:.2f} ms, "
          f"ratio {best['py_strides'] / best['cc_strides']:.3f}")
    print(f"300-step ODE simulation as arrays (slope0.05-push): Python {best['py_simulate']:.3f} s, C++ {best['cc_simulate']:.3f} s, "
          f"ratio {best['py_simulate'] / best['cc_simulate']:.3f}")
    print(f"two 300-step simulations on two threads: {best['two']:.3f} s against one {best['one']:.3f} s, ratio {best['two'] / best['one']:.3f}")
    shape = pdw.simulate(ode, steps=300).trajectory.shape
    print(f"(the trajectory: {shape[0]} x {shape[1]} float64, {np.prod(shape) * 8 / 1e6:.1f} MB; load average {os.getloadavg()[0]:.1f})")


if __name__ == "__main__":
    main()
