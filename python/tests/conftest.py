"""What the tests share: the source tree (its shipped walkers), the pdw command of the same build
(to compare with), and a run of it returning its JSON.  ctest sets PDW_SOURCE_DIR and PDW_CLI
(python/CMakeLists.txt); run by hand, they default to this tree and build/pdw."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("PDW_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = pathlib.Path(os.environ.get("PDW_CLI", SOURCE / "build" / "pdw"))
WALKERS = SOURCE / "assets" / "walkers"


@pytest.fixture
def walkers():
    return WALKERS


def run_pdw(*args, out=None):
    """`pdw ARGS --out OUT`; returns the completed process."""
    command = [str(CLI), *map(str, args)] + (["--out", str(out)] if out is not None else [])
    return subprocess.run(command, capture_output=True, text=True, check=True)


@pytest.fixture
def cli_json(tmp_path):
    """cli_json("analyse", W, "--steps", 150, file="gait.json"): the document pdw writes."""
    def run(*args, file):
        out = tmp_path / ("cli-" + args[0])
        run_pdw(*args, out=out)
        return json.loads((out / file).read_text())
    return run


_gaits = {}


@pytest.fixture
def done_when_gait():
    """pdw.analyse(slope0.05-push.json, steps=150), computed once (the ODE walker's 150 steps)."""
    if "g" not in _gaits:
        import pdw
        _gaits["g"] = pdw.analyse(pdw.load_walker(WALKERS / "slope0.05-push.json"), steps=150)
    return _gaits["g"]
