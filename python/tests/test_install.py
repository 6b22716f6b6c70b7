"""`cmake --install` puts the package where Debian's python3 looks for that prefix, and the installed
module works from anywhere, without the build tree (it links pdw's libraries statically)."""
import os
import pathlib
import subprocess
import sys
import sysconfig

import pytest

from conftest import WALKERS

BUILD = os.environ.get("PDW_BUILD_DIR")


@pytest.mark.skipif(not BUILD, reason="PDW_BUILD_DIR not set (ctest sets it)")
def test_the_installed_module_imports_and_works_outside_the_tree(tmp_path):
    prefix = tmp_path / "prefix"
    # the python folder's install rules only, so this test shares nothing with package.Install's
    subprocess.run(["cmake", "--install", str(pathlib.Path(BUILD) / "python"), "--prefix", str(prefix)],
                   check=True, capture_output=True)
    site = prefix / "lib" / f"python{sysconfig.get_python_version()}" / "dist-packages"
    assert sorted(p.name for p in (site / "pdw").iterdir())[:2] == ["__init__.py", "_pdw" + sysconfig.get_config_var("EXT_SUFFIX")]
    code = ("import pdw; w = pdw.load_walker(%r); print(pdw.__file__); print(pdw.analyse(w, steps=60).period)"
            % str(WALKERS / "rimless-wheel.json"))
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path,
                       env={"PATH": os.environ["PATH"], "PYTHONPATH": str(site)})
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines() == [str(site / "pdw" / "__init__.py"), "1"]


def test_debian_python_searches_the_prefixes_usr_local_and_usr():
    # what an install into the default prefix /usr/local (or /usr) relies on
    import site
    if sys.executable != "/usr/bin/python3":
        pytest.skip("not Debian's python3")
    version = sysconfig.get_python_version()
    assert f"/usr/local/lib/python{version}/dist-packages" in site.getsitepackages()
    assert f"/usr/lib/python{version}/dist-packages" in site.getsitepackages()
