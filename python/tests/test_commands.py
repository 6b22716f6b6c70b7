"""pdw.sweep, pdw.certify, pdw.basin, pdw.render: the documents `pdw sweep/certify/basin --out D`
write (sweep.json, certificate.json, basin.json), errors naming the keyword."""
import numpy as np
import pytest

import pdw
from conftest import WALKERS

RIMLESS = WALKERS / "rimless-wheel.json"
GENE = WALKERS / "slope0.05-push.json"


def without(document, *keys):
    return {k: v for k, v in document.items() if k not in keys}


def test_sweep_is_the_clis_sweep_json(cli_json):
    mine = pdw.sweep(pdw.load_walker(RIMLESS), slopes="0.07:0.09:n3")
    cli = cli_json("sweep", RIMLESS, "--slopes", "0.07:0.09:n3", "--no-plot", file="sweep.json")
    assert mine["report"]  # the text pdw sweep prints
    assert without(mine, "report") == cli


def test_sweep_of_the_simplest_model_and_slopes_as_a_list():
    by_list = pdw.sweep(model="simplest", slopes=[0.009, 0.01], brute_force=False)
    by_text = pdw.sweep(model="simplest", slopes="0.009,0.01", brute_force=False)
    assert by_list == by_text and by_list["source"]["model"] == "simplest"


def test_sweep_errors_name_the_keyword():
    w = pdw.load_walker(RIMLESS)
    with pytest.raises(ValueError, match=r"^pdw sweep: slopes ") as e:
        pdw.sweep(w, slopes="0.1:0.05:0.01")
    assert "--slopes" not in str(e.value)
    with pytest.raises(ValueError, match=r"^max_period = 0: expected a whole number in \[1, 64\]"):
        pdw.sweep(w, slopes="0.08", max_period=0)


def test_certify_is_the_clis_certificate_json(cli_json):
    # 30 steps keep it quick; the verdict is whatever it is, the same as the CLI's
    mine = pdw.certify(pdw.load_walker(GENE), steps=30)
    assert mine == cli_json("certify", GENE, "--steps", 30, file="certificate.json")
    assert isinstance(mine["certified"], bool) and mine["verdict"]


def test_basin_is_the_clis_basin_json(cli_json):
    keys = dict(theta="0.55:0.6:0.05", push="0.3:0.32:0.02", steps=40)
    mine = pdw.basin(pdw.load_walker(GENE), **keys)
    cli = cli_json("basin", GENE, "--theta", keys["theta"], "--push", keys["push"], "--steps", 40, file="basin.json")
    assert without(mine, "summary") == cli


def test_basin_refuses_a_walker_without_genes_and_bad_grids():
    with pytest.raises(ValueError, match="takes gene walkers"):
        pdw.basin(pdw.load_walker(RIMLESS), theta="0.5", push="0.3")
    with pytest.raises(ValueError, match=r"^pdw basin: theta ") as e:
        pdw.basin(pdw.load_walker(GENE), theta="x", push="0.3")
    assert "--theta" not in str(e.value)


@pytest.mark.skipif(not pdw.has_render, reason="this pdw is built without video")
def test_render_writes_frames_and_reports_progress(tmp_path):
    seen = []
    pdw.render(pdw.load_walker(GENE), frames=str(tmp_path / "frames"), seconds=0.2, size="64x48",
               progress=lambda what, done, total: seen.append((what, done, total)))
    pngs = sorted((tmp_path / "frames").glob("*.png"))
    assert pngs and seen and seen[-1][1] == seen[-1][2] == len(pngs)
    with pytest.raises(ValueError, match=r"^size 12: expected WIDTHxHEIGHT"):
        pdw.render(pdw.load_walker(GENE), frames=str(tmp_path / "f2"), size="12")


@pytest.mark.skipif(not pdw.has_render, reason="this pdw is built without video")
def test_render_errors_name_the_keywords_of_the_request_fields(tmp_path):
    # The library names the field (frames_dir, mp4); the module names its keyword (frames=, mp4=).
    (tmp_path / "file").write_text("not a folder")
    with pytest.raises(ValueError, match=r"^frames: folder .*file/f does not exist$"):
        pdw.render(pdw.load_walker(GENE), frames=str(tmp_path / "file" / "f"), seconds=0.1, size="64x48")
    with pytest.raises(ValueError, match=r"^nothing to write: give mp4 FILE.mp4, frames DIR and/or filmstrip FILE.png$"):
        pdw.render(pdw.load_walker(GENE))


@pytest.mark.skipif(not pdw.has_render, reason="this pdw is built without video")
def test_a_progress_callback_that_raises_stops_the_render(tmp_path):
    def stop(what, done, total):
        if done >= 2:
            raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        pdw.render(pdw.load_walker(GENE), frames=str(tmp_path / "frames"), seconds=2.0, size="64x48", progress=stop)
    assert len(list((tmp_path / "frames").glob("*.png"))) < 60


@pytest.mark.skipif(not pdw.has_render, reason="this pdw is built without video")
@pytest.mark.parametrize("name", ["rimless-wheel.json", "compass-gait.json", "slope0.05-push.json"])
def test_frames_are_an_rgb_uint8_array_of_the_walk(name):
    f = pdw.frames(pdw.load_walker(WALKERS / name), seconds=1.0, fps=25, size="64x48")
    assert f.dtype == np.uint8 and f.shape == (26, 48, 64, 3)
    if pdw.renderer_draws:
        assert f.std() > 10  # a picture, not a blank
        assert np.any(f[0] != f[-1])  # the walker moved


@pytest.mark.skipif(not pdw.has_render, reason="this pdw is built without video")
def test_frames_of_a_model_without_them_and_bad_keywords():
    with pytest.raises(ValueError, match="simplest walker's trajectory has no frames"):
        pdw.frames(pdw.walker(model="simplest", slope=0.009, gait="long", perturbation=0.0), seconds=1.0)
    with pytest.raises(ValueError, match="^fps = 0: expected a number in"):
        pdw.frames(pdw.load_walker(RIMLESS), fps=0)
    with pytest.raises(ValueError, match="^size 64: expected WIDTHxHEIGHT"):
        pdw.frames(pdw.load_walker(RIMLESS), size="64")
