"""Shared by the Python package's tests (run by ctest's Python.Pytest, tests/python/CMakeLists.txt,
with PYTHONPATH=build/python, TOPTRACE_EXE the program and TOPTRACE_SOURCE_DIR the repository)."""
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("TOPTRACE_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
EXE = os.environ.get("TOPTRACE_EXE", str(SOURCE_DIR / "build" / "toptrace"))
TEXTBOOK_TOP = SOURCE_DIR / "scenes" / "textbook_top.toml"


def run_cli(*args, cwd=None, check=True):
    """The program itself: (exit code, stdout, stderr)."""
    p = subprocess.run([EXE, *map(str, args)], cwd=cwd, capture_output=True, text=True,
                       timeout=600)
    if check and p.returncode != 0:
        raise AssertionError("toptrace %s exited %d: %s" % (" ".join(map(str, args)),
                                                           p.returncode, p.stderr))
    return p.returncode, p.stdout, p.stderr


@pytest.fixture(scope="session")
def textbook_top():
    return TEXTBOOK_TOP


pytest_plugins = ["pytester"]
