"""pdw.load_walker and pdw.walker: every shipped walker file opens as its model; walkers from
parameters go through the file's parser (the same model, the same messages, naming the key)."""
import json

import numpy as np
import pytest

import pdw
from conftest import WALKERS

SHIPPED = sorted(WALKERS.glob("*.json"))


@pytest.mark.parametrize("path", SHIPPED, ids=[p.name for p in SHIPPED])
def test_every_shipped_walker_opens_as_its_model(path):
    w = pdw.load_walker(path)
    assert w.model in ("rimless_wheel", "mechanism", "ode_walker", "simplest")
    assert w.path == str(path)
    assert len(w.section_coordinates) >= 1
    assert isinstance(w.parameters, dict) and w.parameters
    assert all({"value", "unit", "meaning"} <= set(p) for p in w.parameters.values())
    assert w.start is None or (w.start.dtype == np.float64 and w.start.shape == (len(w.section_coordinates),))
    assert isinstance(w.source, dict)


def test_models_of_the_files():
    assert pdw.load_walker(WALKERS / "rimless-wheel.json").model == "rimless_wheel"
    assert pdw.load_walker(WALKERS / "compass-gait.json").model == "mechanism"
    gene = WALKERS / "slope0.05-push.json"
    assert pdw.load_walker(gene).model == "ode_walker"
    assert pdw.load_walker(gene, model="kneed").model == "mechanism"
    assert pdw.load_walker(gene).start is None  # a gene walker starts from rest, off the section
    rimless = pdw.load_walker(WALKERS / "rimless-wheel.json")
    assert rimless.slope == 0.08 and rimless.has_exact_jacobian
    assert rimless.parameters["spokes"]["value"] == 8
    np.testing.assert_array_equal(rimless.start, [1.5])


def test_a_missing_file_is_file_not_found_with_the_library_message(tmp_path):
    with pytest.raises(FileNotFoundError, match="walker file '.*no-such.json'"):
        pdw.load_walker(tmp_path / "no-such.json")


def test_a_bad_file_is_a_value_error_naming_the_file(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{ not json")
    with pytest.raises(ValueError, match="walker file '.*bad.json'.*JSON"):
        pdw.load_walker(bad)
    with pytest.raises(ValueError, match="one model"):
        pdw.load_walker(WALKERS / "rimless-wheel.json", model="ode")


def rimless_parameters():
    document = json.loads((WALKERS / "rimless-wheel.json").read_text())
    del document["provenance"]
    return document


def test_a_walker_from_parameters_is_the_files_walker():
    from_file = pdw.load_walker(WALKERS / "rimless-wheel.json")
    for w in (pdw.walker(rimless_parameters()), pdw.load_walker(rimless_parameters()), pdw.walker(**rimless_parameters())):
        assert w.model == "rimless_wheel" and w.path is None
        assert w.parameters == from_file.parameters
        assert pdw.analyse(w, steps=60).gait["fixed_point"] == pdw.analyse(from_file, steps=60).gait["fixed_point"]


def test_a_bad_parameter_is_the_files_message_naming_the_keyword(tmp_path):
    p = rimless_parameters()
    p["spokes"] = 2
    with pytest.raises(ValueError, match=r"pdw\.walker\(.*\).*spokes") as from_parameters:
        pdw.walker(p)
    with pytest.raises(ValueError, match="spokes"):
        pdw.walker(**{**rimless_parameters(), "spokes": 2})
    # the file's own message, but for the walker's name
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(p))
    with pytest.raises(ValueError) as from_file:
        pdw.load_walker(bad)
    assert str(from_parameters.value).split("': ", 1)[1] == str(from_file.value).split("': ", 1)[1]
    with pytest.raises(ValueError, match="unknown key 'spoke_count'"):
        pdw.walker(**rimless_parameters(), spoke_count=8)
    with pytest.raises(ValueError, match="names no model"):
        pdw.walker(slope=0.1)


def test_model_keyword_names_the_files_model():
    p = rimless_parameters()
    del p["model"]
    assert pdw.walker(p, model="rimless_wheel").model == "rimless_wheel"
    assert pdw.walker(model="simplest", slope=0.009, gait="long", perturbation=0.0).model == "simplest"
