"""pdw.testing.assert_periodic: passes on a periodic, stable gait; AssertionError with the
verdict's reasons otherwise."""
import numpy as np
import pytest

import pdw
from pdw.testing import assert_periodic
from conftest import WALKERS


def test_a_shipped_walker_is_periodic_and_stable():
    g = assert_periodic(pdw.load_walker(WALKERS / "rimless-wheel.json"), period=1, steps=60)
    assert g.period == 1


def test_the_wrong_period_says_which():
    with pytest.raises(AssertionError, match=r"^period 1, expected 2: periodic: period 1"):
        assert_periodic(pdw.load_walker(WALKERS / "rimless-wheel.json"), period=2, steps=60)


def test_a_series_that_grows_says_why():
    with pytest.raises(AssertionError, match=r"^periodic but not stable: .*unstable: estimated multiplier"):
        assert_periodic(np.array([[1.05 ** n] for n in range(40)]))


def test_a_walk_that_does_not_settle_says_why():
    # 5 steps of the rimless wheel from omega 1.5: still converging (by 0.5 a step) onto its gait
    with pytest.raises(AssertionError, match=r"^not periodic: not periodic: no k <= 16"):
        assert_periodic(pdw.load_walker(WALKERS / "rimless-wheel.json"), steps=5)


def test_periodic_without_known_stability_fails_only_when_stability_is_asked():
    # exactly periodic from the start: no transient to fit multipliers to, so no stability is claimed
    series = np.array([[(-1.0) ** n] for n in range(40)])
    assert assert_periodic(series, period=2, stable=False).period == 2
    with pytest.raises(AssertionError, match=r"^periodic but not stable: "):
        assert_periodic(series, period=2)
