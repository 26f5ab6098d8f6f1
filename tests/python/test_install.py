"""`cmake --install` puts the package in Debian's layout for Python 3 modules,
P/lib/python3/dist-packages/toptrace/, with its metadata (the pytest plugin's entry point), and it
imports from there, outside the repository; pyproject.toml's version is the program's."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

import toptrace

from conftest import SOURCE_DIR

BUILD = os.environ.get("TOPTRACE_BUILD_DIR")


def test_pyproject_version_is_the_programs():
    text = (SOURCE_DIR / "pyproject.toml").read_text()
    assert re.search(r'^version = "([^"]+)"', text, re.M).group(1) == toptrace.__version__
    cmake = (SOURCE_DIR / "CMakeLists.txt").read_text()
    assert re.search(r"project\(toptrace VERSION (\S+)", cmake).group(1) == toptrace.__version__


@pytest.mark.skipif(not BUILD, reason="TOPTRACE_BUILD_DIR is not set (ctest sets it)")
def test_cmake_install_puts_an_importable_package_in_debians_layout(tmp_path):
    prefix = tmp_path / "prefix"
    p = subprocess.run(["cmake", "--install", BUILD, "--prefix", str(prefix)],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    site = prefix / "lib" / "python3" / "dist-packages"
    package = site / "toptrace"
    assert (package / "__init__.py").is_file() and (package / "pytest_plugin.py").is_file()
    assert list(package.glob("_toptrace.cpython-*.so"))
    entry = site / ("toptrace-%s.dist-info" % toptrace.__version__) / "entry_points.txt"
    assert "toptrace = toptrace.pytest_plugin" in entry.read_text()
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = dict(os.environ, PYTHONPATH=str(site))
    out = subprocess.run(
        [sys.executable, "-c", "import toptrace, importlib.metadata as m; "
         "print(toptrace.__file__); print(toptrace.__version__); "
         "print([e.value for e in m.entry_points(group='pytest11') if e.name == 'toptrace'])"],
        cwd=elsewhere, env=env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert pathlib.Path(lines[0]) == package / "__init__.py"
    assert lines[1] == toptrace.__version__
    assert lines[2] == "['toptrace.pytest_plugin']"
