"""P = pdw.stride_map(walker): P(x), P.jacobian(x) (exact where the model has one), P.step(x), on one
state or a batch; the rimless wheel's closed forms."""
import math

import numpy as np
import pytest

import pdw
from conftest import WALKERS

ALPHA, GAMMA = math.pi / 8, 0.08
OMEGA_STAR = math.cos(2 * ALPHA) / math.sin(2 * ALPHA) * math.sqrt(4 * 9.81 * math.sin(ALPHA) * math.sin(GAMMA))


@pytest.fixture
def rimless():
    return pdw.stride_map(pdw.load_walker(WALKERS / "rimless-wheel.json"))


def test_the_fixed_point_maps_to_itself_with_the_exact_multiplier(rimless):
    assert rimless.exact and rimless.dimension == 1 and rimless.coordinates == ["omega"]
    x = np.array([OMEGA_STAR])
    np.testing.assert_allclose(rimless(x), x, atol=1e-10)
    J = rimless.jacobian(x)
    assert J.shape == (1, 1) and J.dtype == np.float64
    assert J[0, 0] == pytest.approx(math.cos(2 * ALPHA) ** 2, abs=1e-9)


def test_the_energy_recursion_of_the_rimless_wheel(rimless):
    # omega+^2 = cos^2(2a) (omega^2 + 4 (g/l) sin(a) sin(g)) after each stride, in closed form
    for omega in (1.2, 1.5, 3.0):
        expected = math.cos(2 * ALPHA) * math.sqrt(omega ** 2 + 4 * 9.81 * math.sin(ALPHA) * math.sin(GAMMA))
        assert rimless(np.array([omega]))[0] == pytest.approx(expected, abs=1e-10)


def test_a_batch_is_the_states_one_by_one(rimless):
    X = np.linspace(1.2, 3.0, 7).reshape(7, 1)
    Y, J = rimless(X), rimless.jacobian(X)
    assert Y.shape == (7, 1) and J.shape == (7, 1, 1)
    for i in range(7):
        np.testing.assert_array_equal(Y[i], rimless(X[i]))
        np.testing.assert_array_equal(J[i], rimless.jacobian(X[i]))


def test_a_failed_stride_is_nan_and_says_why(rimless):
    # too slow to vault over the stance spoke (it needs omega > 0.97): the wheel rolls back
    assert np.isnan(rimless(np.array([0.01]))).all()
    step = rimless.step(np.array([0.01]))
    assert not step["ok"] and step["next"] is None and step["failure"]
    step = rimless.step(np.array([1.5]))
    assert step["ok"] and step["period"] > 0 and step["next"].shape == (1,)


def test_a_finite_difference_jacobian_where_the_model_has_none(done_when_gait):
    P = pdw.stride_map(pdw.load_walker(WALKERS / "slope0.05-push.json"))
    assert not P.exact and P.dimension == 6
    x = done_when_gait.fixed_point
    np.testing.assert_allclose(P(x), x, atol=1e-8)
    # the analyser's Jacobian: the same differences (step 1e-5, central) at the same point
    eigenvalues = np.linalg.eigvals(P.jacobian(x))
    assert np.max(np.abs(eigenvalues)) == pytest.approx(done_when_gait.max_floquet_modulus, abs=1e-9)


def test_the_exact_model_has_an_exact_jacobian():
    w = pdw.load_walker(WALKERS / "compass-gait.json")
    P = pdw.stride_map(w)
    assert P.exact and w.has_exact_jacobian
    g = pdw.analyse(w, steps=60)
    multipliers = np.linalg.eigvals(P.jacobian(g.fixed_point))
    np.testing.assert_allclose(sorted(np.abs(multipliers))[::-1], np.abs(g.floquet_multipliers), atol=1e-9)


def test_a_state_of_the_wrong_shape_names_x(rimless):
    with pytest.raises(ValueError, match=r"^x: expected 1 section coordinates \(\['omega'\]\)"):
        rimless(np.zeros(3))
    with pytest.raises(ValueError, match="^x: expected 1"):
        rimless.jacobian(np.zeros((2, 2, 1)))
    with pytest.raises(ValueError, match="^x: expected 1"):
        rimless.step(np.zeros(2))
