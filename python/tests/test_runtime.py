"""How the module behaves as a Python extension: long calls release the GIL (other Python threads
run meanwhile), Ctrl-C stops a long call, and 10^4 calls leak no memory.  The speed of two
simulations on two threads against one is a figure of python/bench/bench_pdw.py, not a test."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import pdw
from conftest import WALKERS


def test_a_simulation_lets_other_python_threads_run():
    w = pdw.load_walker(WALKERS / "slope0.05-push.json")
    inside = {}

    def simulate():
        inside["from"] = time.perf_counter()
        pdw.simulate(w, steps=15)
        inside["to"] = time.perf_counter()

    t = threading.Thread(target=simulate)
    ticks = []
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
    t.join()
    during = [x for x in ticks if inside["from"] < x < inside["to"]]
    # Held, the GIL would stop this loop for the whole call; released, it ticks throughout.
    assert inside["to"] - inside["from"] > 0.05
    assert len(during) > 1000
    assert max(np.diff([inside["from"], *during, inside["to"]])) < 0.5 * (inside["to"] - inside["from"])


def test_ctrl_c_stops_a_long_batch_of_strides():
    P = pdw.stride_map(pdw.load_walker(WALKERS / "rimless-wheel.json"))
    X = np.full((200000, 1), 1.5)  # some 10 s of strides
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        P(X)
    timer.join()
    assert time.perf_counter() - start < 3.0


def rss_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


def test_ten_thousand_calls_leak_nothing():
    w = pdw.load_walker(WALKERS / "rimless-wheel.json")
    P = pdw.stride_map(w)
    x = np.array([1.5])

    def calls(n):
        for _ in range(n):
            P(x), P.jacobian(x), P.step(x)
            pdw.analyse(w, steps=3).verdict
            pdw.load_walker(WALKERS / "rimless-wheel.json").parameters
            try:
                pdw.simulate(w, steps=-1)
            except ValueError:
                pass

    calls(1000)  # allocators and caches warmed
    before = rss_kib()
    calls(10000)
    grown = rss_kib() - before
    # A leak of even 100 bytes a call would be 1 MB here.
    assert grown < 1024, f"RSS grew by {grown} KiB over 10^4 calls"
