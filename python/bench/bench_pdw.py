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
    args = parser.parse_args()
    baseline = json.loads(subprocess.run([str(pathlib.Path(args.build) / "python/pdw_python_bench_baseline"), str(EXACT), str(ODE)],
                                         capture_output=True, text=True, check=True).stdout)

    w = pdw.load_walker(EXACT)
    P, x = pdw.stride_map(w), w.start

    def strides():
        for _ in range(1000):
            P(x)

    python_strides = best_of(5, strides)
    ode = pdw.load_walker(ODE)
    python_simulate = best_of(3, lambda: pdw.simulate(ode, steps=300).trajectory)
    print(f"1000 exact stride-map calls: Python {python_strides * 1e3:.2f} ms, C++ {baseline['stride_map_1000'] * 1e3:.2f} ms, "
          f"ratio {python_strides / baseline['stride_map_1000']:.3f}")
    print(f"300-step ODE simulation as arrays: Python {python_simulate * 1e3:.1f} ms, C++ {baseline['simulate_300'] * 1e3:.1f} ms, "
          f"ratio {python_simulate / baseline['simulate_300']:.3f}")

    def two_threads():
        threads = [threading.Thread(target=lambda: pdw.simulate(ode, steps=300)) for _ in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    one = best_of(3, lambda: pdw.simulate(ode, steps=300))
    two = best_of(3, two_threads)
    print(f"two 300-step simulations on two threads: {two * 1e3:.1f} ms against one {one * 1e3:.1f} ms, ratio {two / one:.3f}")
    shape = pdw.simulate(ode, steps=300).trajectory.shape
    print(f"(the trajectory: {shape[0]} x {shape[1]} float64, {np.prod(shape) * 8 / 1e6:.1f} MB)")


if __name__ == "__main__":
    main()
