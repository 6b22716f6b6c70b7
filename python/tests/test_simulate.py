"""pdw.simulate: the trajectory as a 2-D float64 array with its columns, the events, the sections,
the outcome; the same numbers as `pdw simulate W --out D` writes."""
import csv

import numpy as np
import pytest

import pdw
from conftest import WALKERS


@pytest.mark.parametrize("name", ["slope0.05-push.json", "rimless-wheel.json", "compass-gait.json"])
def test_trajectory_is_a_2d_float64_array_with_its_columns(name):
    w = pdw.load_walker(WALKERS / name)
    s = pdw.simulate(w, steps=20)
    assert s.trajectory.ndim == 2 and s.trajectory.dtype == np.float64
    assert s.trajectory.shape == (s.trajectory.shape[0], len(s.columns)) and s.trajectory.shape[0] > 10
    assert s.columns[0] == "t" and "energy" in s.columns
    assert np.all(np.diff(s.trajectory[:, 0]) > 0)  # time runs forward
    assert s.outcome == "walking" and s.steps == 20
    heel_strikes = [e for e in s.events if e["kind"] == "heel_strike"]
    assert len(heel_strikes) == 20 and [e["step"] for e in heel_strikes] == list(range(1, 21))
    assert s.sections.shape == (21, len(w.section_coordinates)) and s.sections.dtype == np.float64
    assert s.summary["walker_file"] == str(WALKERS / name)


def test_rimless_wheel_sections_are_its_stride_maps_walk():
    w = pdw.load_walker(WALKERS / "rimless-wheel.json")
    s = pdw.simulate(w, steps=5)
    P = pdw.stride_map(w)
    x = w.start
    for n in range(5):
        np.testing.assert_array_equal(s.sections[n], x)
        x = P(x)


def test_the_trajectory_is_the_clis_trajectory_csv(tmp_path):
    from conftest import run_pdw
    path = WALKERS / "slope0.05-push.json"
    run_pdw("simulate", path, "--steps", 10, out=tmp_path)
    with open(tmp_path / "trajectory.csv") as f:
        rows = list(csv.reader(f))
    s = pdw.simulate(pdw.load_walker(path), steps=10)
    assert rows[0] == s.columns
    cli = np.array([[float(v) for v in row] for row in rows[1:]])
    assert cli.shape == s.trajectory.shape
    # trajectory.csv prints each value to the digits that read back as the same double
    np.testing.assert_array_equal(cli, s.trajectory)


def test_a_limit_by_seconds():
    s = pdw.simulate(pdw.load_walker(WALKERS / "rimless-wheel.json"), seconds=2.0, sample_interval=0.1)
    assert s.time == pytest.approx(2.0, abs=1e-9)
    assert s.trajectory.shape[0] in (20, 21)


def test_bad_keywords_name_the_keyword():
    w = pdw.load_walker(WALKERS / "rimless-wheel.json")
    with pytest.raises(ValueError, match=r"^steps = -1: expected a whole number in \[0, 10000000\]"):
        pdw.simulate(w, steps=-1)
    with pytest.raises(ValueError, match="^steps = 2.5: expected a whole number"):
        pdw.simulate(w, steps=2.5)
    with pytest.raises(ValueError, match="^sample_interval = 0: expected a number in"):
        pdw.simulate(w, steps=2, sample_interval=0)
    with pytest.raises(ValueError, match="^seconds = 'x': expected a number"):
        pdw.simulate(w, seconds="x")
    with pytest.raises(ValueError, match="give steps or seconds a positive value"):
        pdw.simulate(w, steps=0, seconds=0)
