"""pdw.evolve: the GA of `pdw evolve` into a folder, the same run as the CLI's for the same config and
seed; its progress callback is told each generation, and an exception from it (KeyboardInterrupt,
as Ctrl-C gives) stops the run."""
import json
import warnings

import pytest

import pdw
from conftest import run_pdw

TINY = """[walker]
slope = 0.1
gravity = 0.5099
evolve_push = true
theta_max = 0.6
[sim]
dt = 0.005
[ga]
population = 4
generations = 3
seed = 1
[[stage]]
name = "walk"
max_time = 50.0
max_steps = 5
alpha = 1.0
beta = 1.0
gamma = 1.0
mu = 1.0
[goal]
steps = 5
[robustness]
required_steps = 5
candidates = 1
"""


@pytest.fixture
def config(tmp_path):
    path = tmp_path / "tiny.toml"
    path.write_text(TINY)
    return path


def test_evolve_is_the_clis_run(config, tmp_path):
    lines = []
    r = pdw.evolve(str(config), out=str(tmp_path / "py"), fields={"ga.seed": "3"}, progress=lines.append)
    assert r["config"]["ga"]["seed"] == 3 and r["config"]["ga"]["population"] == 4
    assert [line.split()[1] for line in lines] == ["1/3", "2/3", "3/3"]
    assert r["best"] == str(tmp_path / "py" / "best.json") and r["verdict"].startswith("best walker ")
    run_pdw("evolve", "--config", config, "--seed", 3, out=tmp_path / "cli")
    mine, cli = (json.loads((tmp_path / d / "best.json").read_text()) for d in ("py", "cli"))
    assert mine["genes"] == cli["genes"]
    assert (tmp_path / "py" / "evolution.csv").read_text() == (tmp_path / "cli" / "evolution.csv").read_text()
    assert pdw.load_walker(r["best"]).model == "ode_walker"


def test_an_exception_in_the_progress_callback_stops_the_run(config, tmp_path):
    told = []

    def interrupt(line):
        told.append(line)
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        pdw.evolve(str(config), out=str(tmp_path / "run"), progress=interrupt)
    assert len(told) == 1


def test_a_bad_field_names_its_key(config, tmp_path):
    with pytest.raises(ValueError, match="ga.population"):
        pdw.evolve(str(config), out=str(tmp_path / "run"), fields={"ga.population": "0"})


def test_a_folder_holding_a_run_is_refused_unless_resumed_or_replaced(config, tmp_path):
    out = str(tmp_path / "run")
    first = pdw.evolve(str(config), out=out)
    with pytest.raises(ValueError, match=r"holds an evolution run .*\(resume=True continues it, force=True replaces it\)"):
        pdw.evolve(str(config), out=out, fields={"ga.seed": "2"})
    again = pdw.evolve(str(config), out=out, fields={"ga.seed": "2"}, force=True)
    assert again["config"]["ga"]["seed"] == 2 and json.loads((tmp_path / "run" / "config.json").read_text())["ga"]["seed"] == 2
    assert first["config"]["ga"]["seed"] == 1
    with pytest.raises(ValueError, match="resume and force"):
        pdw.evolve(str(config), out=out, resume=True, force=True)


def test_a_resume_with_the_legacy_settings_of_a_key_the_run_predates_warns(config, tmp_path):
    stability = config.read_text().replace("[walker]\n", '[walker]\nfitness = "stability"\n')
    config.write_text(stability)
    with pytest.raises(ValueError, match='walker.fitness. = "stability" needs certify.required = true'):
        pdw.evolve(str(config), out=str(tmp_path / "refused"))  # a bad config is bad input, as on the CLI
    config.write_text(stability + "[certify]\nrequired = true\n")
    out = tmp_path / "run"
    pdw.evolve(str(config), out=str(out), fields={"ga.generations": "1"})
    echo = json.loads((out / "config.json").read_text())
    del echo["stability"]["max_period"], echo["stability"]["period_rule"]  # as a run made before the key
    (out / "config.json").write_text(json.dumps(echo, indent=2) + "\n")
    legacy = (out / "config.json").read_text()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the note raised: the resume stops before it saves anything
        with pytest.raises(UserWarning, match="checkpoint predates stability.max_period"):
            pdw.evolve(str(config), out=str(out), fields={"ga.generations": "1"}, resume=True)
    assert (out / "config.json").read_text() == legacy
    with pytest.warns(UserWarning, match="checkpoint predates stability.max_period: resuming with stability.max_period = 2"):
        pdw.evolve(str(config), out=str(out), fields={"ga.generations": "1"}, resume=True)
