"""The pytest plugin (toptrace.pytest_plugin): --toptrace-record writes a hash library per
check, a run without it checks against them through `toptrace hash --check`'s code, and a picture
that changed fails the test with the lines and the HTML report."""
import os

from conftest import TEXTBOOK_TOP

TEST_FILE = """
import os, toptrace

def test_still(toptrace_hash):
    top = toptrace.load(%r)
    toptrace_hash(top.still(at=float(os.environ.get("AT", "0.6")), size="160x90", quiet=True))

def test_folder(toptrace_hash, tmp_path):
    top = toptrace.load(%r)
    for at in (0.2, 0.4):
        toptrace.Picture(top.still(at=at, size="160x90", quiet=True)).save(
            tmp_path / ("at-%%g.png" %% at))
    toptrace_hash(tmp_path)

def test_video_frames(toptrace_hash, tmp_path):
    top = toptrace.load(%r)
    toptrace_hash(top.animation(tmp_path / "a.mp4", fps=10, duration=0.3, size="160x90",
                                quiet=True))
""" % (str(TEXTBOOK_TOP), str(TEXTBOOK_TOP), str(TEXTBOOK_TOP))


def test_record_then_check_then_a_change_fails_with_the_report(pytester, tmp_path,
                                                              monkeypatch):
    pytester.makepyfile(test_hashes=TEST_FILE)
    lib = tmp_path / "lib"
    report = tmp_path / "report"
    r = pytester.runpytest_subprocess("--toptrace-library", str(lib), "--toptrace-record")
    r.assert_outcomes(passed=3)
    assert sorted(p.name for p in lib.iterdir() if p.suffix == ".json") == [
        "test_folder.json", "test_still.json", "test_video_frames.json"]
    assert '"at-0.2.png"' in (lib / "test_folder.json").read_text()
    assert "#frame" in (lib / "test_video_frames.json").read_text()
    r = pytester.runpytest_subprocess("--toptrace-library", str(lib),
                                      "--toptrace-report", str(report))
    r.assert_outcomes(passed=3)
    monkeypatch.setenv("AT", "1.9")
    r = pytester.runpytest_subprocess("--toptrace-library", str(lib),
                                      "--toptrace-report", str(report))
    r.assert_outcomes(passed=2, failed=1)
    out = r.stdout.str()
    assert "toptrace hash --check" in out and "test_still" in out
    assert (report / "test_still" / "index.html").is_file()


def test_without_a_library_nothing_is_checked(pytester):
    pytester.makepyfile(test_hashes=TEST_FILE)
    r = pytester.runpytest_subprocess("-k", "still")
    r.assert_outcomes(passed=1)
