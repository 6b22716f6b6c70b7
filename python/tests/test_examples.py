"""Every script in examples/python runs and does what it says (on a short slope range for the
bifurcation diagram)."""
import os
import subprocess
import sys

from conftest import SOURCE

EXAMPLES = SOURCE / "examples" / "python"


def run(*args, cwd=None):
    return subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True, cwd=cwd, env=os.environ.copy())


def test_bifurcation_diagram(tmp_path):
    out = tmp_path / "bifurcation.png"
    r = run(EXAMPLES / "bifurcation_diagram.py", "--slopes", "0.074:0.08:n7", "--out", out)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "flip at slope 0.07663563" in r.stdout  # docs/sweep.md's first flip


def test_newton_fixed_point_agrees_with_analyse():
    r = run(EXAMPLES / "newton_fixed_point.py")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "|difference|" in r.stdout


def test_the_periodicity_test_file_passes(tmp_path):
    r = run("-m", "pytest", "-q", "-p", "no:cacheprovider", EXAMPLES / "test_walker_periodicity.py", cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "3 passed" in r.stdout
