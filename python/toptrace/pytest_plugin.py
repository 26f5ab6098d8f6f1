"""Image-hash regression for pytest, as pytest-mpl does for matplotlib, through the same code as
`toptrace hash --record` and `toptrace hash --check` (src/regression).

    def test_top_at_0_6_s(toptrace_hash):
        top = toptrace.load("scenes/textbook_top.toml")
        toptrace_hash(top.still(at=0.6, size="320x180"))          # a still
        toptrace_hash(top.animation(tmp_path / "a.mp4", ...))     # a video's frames
        toptrace_hash(toptrace.figures(...) and "out/")           # a figure folder

    pytest --toptrace-library tests/hashes --toptrace-record   # writes the libraries
    pytest --toptrace-library tests/hashes                     # checks against them

Each check NAME (default: the test's name, then -2, -3, ... for its further checks) has its own
hash library LIB/NAME.json with thumbnails in LIB/NAME.json.thumbs/, the pictures hashed from a
folder named NAME. A check that differs fails the test with `hash --check`'s lines and its HTML
report (baseline, result, diff), kept in --toptrace-report DIR (default: under pytest's
temporary folder). Without --toptrace-library the fixture hashes nothing and returns None.
The plugin loads itself where the package is installed with its entry point (pip, the .deb);
elsewhere: `pytest -p toptrace.pytest_plugin`.
"""
import os
import pathlib
import re
import shutil

import numpy as np
import pytest


def pytest_addoption(parser):
    group = parser.getgroup("toptrace", "toptrace image-hash regression")
    group.addoption("--toptrace-library", metavar="LIB", default=None,
                    help="folder of toptrace hash libraries (LIB/NAME.json) that the "
                         "toptrace_hash fixture checks stills, videos and folders against")
    group.addoption("--toptrace-record", action="store_true", default=False,
                    help="write the hash libraries in --toptrace-library instead of checking")
    group.addoption("--toptrace-report", metavar="DIR", default=None,
                    help="where the HTML reports of failed checks go (DIR/NAME/index.html)")
    group.addoption("--toptrace-exact", action="store_true", default=False,
                    help="also require equal pixels where the environment is the recorded one "
                         "(toptrace hash --check --exact)")


class HashCheck:
    """The toptrace_hash fixture: call it with a still ((H, W, 3) uint8), a toptrace.Video or an
    .mp4 path, or a folder; `name` names its library (default: the test's name)."""

    def __init__(self, config, test_name, scratch):
        self.library = config.getoption("toptrace_library")
        self.record = config.getoption("toptrace_record")
        self.report_root = config.getoption("toptrace_report")
        self.exact = config.getoption("toptrace_exact")
        self.test_name = re.sub(r"[^A-Za-z0-9_.-]+", "_", test_name).strip("_") or "check"
        self.scratch = pathlib.Path(scratch)
        self.calls = 0

    def _folder(self, subject, name):
        """The pictures to hash, in a folder named `name` (the library's ids are relative)."""
        from . import Video
        if isinstance(subject, np.ndarray):
            folder = self.scratch / "pictures" / name
            folder.mkdir(parents=True, exist_ok=True)
            from . import _toptrace
            _toptrace.write_png(str(folder / (name + ".png")), np.ascontiguousarray(subject))
            return folder
        path = pathlib.Path(subject.path if isinstance(subject, Video) else subject)
        if path.is_dir():
            return path
        if path.suffix.lower() in (".mp4", ".png"):
            folder = self.scratch / "pictures" / name
            folder.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path, folder / (name + path.suffix.lower()))
            return folder
        raise TypeError("toptrace_hash: expected a still (an (H, W, 3) uint8 array), a "
                        "toptrace.Video, an .mp4 or .png file or a folder; found %r" % (subject,))

    def __call__(self, subject, name=None, threshold=None):
        from . import _toptrace
        self.calls += 1
        if name is None:
            name = self.test_name if self.calls == 1 else "%s-%d" % (self.test_name, self.calls)
        if not self.library:
            return None
        folder = self._folder(subject, name)
        library = pathlib.Path(self.library)
        library_file = library / (name + ".json")
        if self.record:
            library.mkdir(parents=True, exist_ok=True)
            code, out = _toptrace.hash("record", str(library_file), [str(folder)], "", False, None)
            return library_file
        if not library_file.exists():
            pytest.fail("toptrace_hash: %s has no library %s: record it with "
                        "--toptrace-record" % (name, library_file), pytrace=False)
        report_root = pathlib.Path(self.report_root) if self.report_root else \
            self.scratch / "toptrace-report"
        report = report_root / name
        if report.exists():
            shutil.rmtree(report)
        report.parent.mkdir(parents=True, exist_ok=True)
        code, out = _toptrace.hash("check", str(library_file), [str(folder)], str(report),
                                   bool(self.exact), threshold)
        if code != 0:
            pytest.fail("toptrace hash --check %s %s:\n%s\nthe report: %s" % (
                library_file, folder, out.rstrip(), report / "index.html"), pytrace=False)
        if report.exists() and not os.listdir(report):
            report.rmdir()
        return library_file


@pytest.fixture
def toptrace_hash(request, tmp_path):
    """Checks a still, a video's frames or a figure folder against --toptrace-library (see
    toptrace.pytest_plugin)."""
    return HashCheck(request.config, request.node.name, tmp_path)
