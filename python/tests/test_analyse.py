"""pdw.analyse: the gait of a walker (what `pdw analyse W --out D` writes into gait.json, bit for
bit) or of a series of section states; the closed forms of the rimless wheel."""
import math

import numpy as np
import pytest

import pdw
from conftest import WALKERS


def test_the_done_when_walker_is_period_1_stable_with_the_clis_multiplier(cli_json, done_when_gait):
    path = WALKERS / "slope0.05-push.json"
    g = done_when_gait
    assert g.period == 1 and g.stable and g.periodic_and_stable and g.outcome == "periodic"
    cli = cli_json("analyse", path, "--steps", 150, file="gait.json")
    assert g.max_floquet_modulus == cli["max_floquet_modulus"]
    assert np.max(np.abs(g.floquet_multipliers)) == cli["max_floquet_modulus"]
    assert g.transient_steps == cli["transient_steps"]
    assert g.fixed_point.tolist() == cli["fixed_point"]
    assert [[z.real, z.imag] for z in g.floquet_multipliers] == cli["floquet_multipliers"]
    assert g.verdict == cli["verdict"]["reasons"]
    assert g.gait == cli  # the whole of gait.json


@pytest.mark.parametrize("name,steps", [("rimless-wheel.json", 60), ("compass-gait.json", 60)])
def test_every_model_gives_the_clis_gait_json(cli_json, name, steps):
    path = WALKERS / name
    g = pdw.analyse(pdw.load_walker(path), steps=steps)
    assert g.gait == cli_json("analyse", path, "--steps", steps, file="gait.json")


def test_rimless_wheel_closed_forms():
    g = pdw.analyse(pdw.load_walker(WALKERS / "rimless-wheel.json"), steps=60)
    alpha, gamma, g_over_l = math.pi / 8, 0.08, 9.81
    omega = math.cos(2 * alpha) / math.sin(2 * alpha) * math.sqrt(4 * g_over_l * math.sin(alpha) * math.sin(gamma))
    assert g.fixed_point.shape == (1,) and g.fixed_point.dtype == np.float64
    assert g.fixed_point[0] == pytest.approx(omega, abs=1e-9)
    assert g.floquet_multipliers.dtype == np.complex128 and g.floquet_multipliers.shape == (1,)
    assert g.floquet_multipliers[0] == pytest.approx(math.cos(2 * alpha) ** 2, abs=1e-9)
    assert g.fixed_point_converged and g.model == "rimless_wheel"


def linear_map_sections(n=45):
    # x(n+1) - x* = A (x(n) - x*): a linear map with multipliers 0.6 and -0.5, period 1.
    A = np.array([[0.6, 0.0], [0.0, -0.5]])
    star = np.array([1.0, 0.2])
    rows = [np.array([1.5, -0.4])]
    for _ in range(n):
        rows.append(star + A @ (rows[-1] - star))
    return np.array(rows)


def test_a_series_of_sections_is_the_clis_analyse_data(tmp_path, cli_json):
    sections = linear_map_sections()
    g = pdw.analyse(sections, coordinates=["a", "b"])
    assert g.period == 1 and g.periodic_and_stable and g.outcome == "periodic"
    assert g.fixed_point is None and g.floquet_multipliers.shape == (0,)  # no stride map: no Newton
    assert sorted(complex(z).real for z in g.estimated_multipliers) == pytest.approx([-0.5, 0.6], abs=1e-6)
    assert g.coordinates == ["a", "b"] and g.sections.shape == (46, 2)
    table = tmp_path / "sections.csv"
    np.savetxt(table, sections, delimiter=",", fmt="%.17g", header="a,b", comments="")
    cli = cli_json("analyse", "--data", table, file="gait.json")
    mine = g.gait
    assert mine["source"].pop("file") != cli["source"].pop("file")  # a temporary copy, and the user's file
    assert mine == cli


def test_too_few_sections_say_how_many_are_needed():
    with pytest.raises(ValueError, match=r"^walker \(the sections\): 3 sections; the analysis needs at least"):
        pdw.analyse(linear_map_sections(2))


def test_a_series_of_period_2_and_one_that_grows():
    two = np.array([[1.0 + (-1) ** n * 0.5] for n in range(40)])
    g = pdw.analyse(two)
    assert g.period == 2 and g.outcome == "periodic"
    # growing by 1.05 a stride: the data analyser reads the spread as noise (docs/analysis.md says
    # when it does), and the fit finds the multiplier outside the unit circle
    grows = np.array([[1.05 ** n] for n in range(40)])
    g = pdw.analyse(grows)
    assert not g.periodic_and_stable and g.verdict[1].startswith("unstable: estimated multiplier (least squares) 1.05")


def test_bad_input_names_the_keyword():
    w = pdw.load_walker(WALKERS / "rimless-wheel.json")
    with pytest.raises(ValueError, match=r"^steps = 0: expected a whole number in \[1, 10000000\]"):
        pdw.analyse(w, steps=0)
    with pytest.raises(ValueError, match="^fd_step = -1: expected a number"):
        pdw.analyse(w, fd_step=-1)
    with pytest.raises(ValueError, match="^walker: expected a pdw.Walker or the section states"):
        pdw.analyse("rimless-wheel.json")
    with pytest.raises(ValueError, match="^coordinates: 1 names for sections of dimension 2"):
        pdw.analyse(np.zeros((10, 2)), coordinates=["a"])
    with pytest.raises(ValueError, match="^fd_step: a series of sections has no stride map"):
        pdw.analyse(linear_map_sections(), fd_step=1e-6)
