"""A shipped walker's gait is periodic and stable, asserted in pytest with pdw.testing: run it with

    PYTHONPATH=build/python python3 -m pytest examples/python/test_walker_periodicity.py

A regression in the walker (or in pdw) fails with the verdict's reasons, e.g.
"AssertionError: not periodic: not periodic: ... ; ..."."""
import pathlib

import pytest

import pdw
from pdw.testing import assert_periodic

WALKERS = pathlib.Path(__file__).resolve().parents[2] / "assets" / "walkers"


@pytest.mark.parametrize("name", ["rimless-wheel.json", "compass-gait.json", "slope0.05-push.json"])
def test_shipped_walker_walks_a_stable_period_1_gait(name):
    gait = assert_periodic(pdw.load_walker(WALKERS / name), period=1, steps=60)
    assert gait.max_floquet_modulus < 1
