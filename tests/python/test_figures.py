"""toptrace.figures: `toptrace figures --scenes DIR -o OUT` in this process, returning the files
it wrote; the same files as the program's, byte for byte where they hold no time or path."""
import shutil

import toptrace

from conftest import SOURCE_DIR, run_cli

SCENES = ("fig-angles.toml", "fig-energy.toml")


def test_figures_writes_the_clis_set_and_returns_its_files(tmp_path):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    for name in SCENES:
        shutil.copyfile(SOURCE_DIR / "scenes" / "textbook" / name, scenes / name)
    files = toptrace.figures(scenes, tmp_path / "py", quiet=True)
    run_cli("figures", "--scenes", scenes, "-o", tmp_path / "cli", "--quiet")
    written = sorted(str(p.relative_to(tmp_path / "py")) for p in files)
    # The set's record (.toptrace-figures: what a later set may replace) is no file of the set.
    on_disk = sorted(str(p.relative_to(tmp_path / "py")) for p in (tmp_path / "py").rglob("*")
                     if p.is_file() and p.name != ".toptrace-figures")
    cli = sorted(str(p.relative_to(tmp_path / "cli")) for p in (tmp_path / "cli").rglob("*")
                 if p.is_file() and p.name != ".toptrace-figures")
    assert (tmp_path / "py" / ".toptrace-figures").is_file()
    assert written == on_disk == cli
    assert {"fig-angles.png", "fig-angles.csv", "fig-energy.png", "index.html",
            "figures.json"} <= set(written)
    for f in ("fig-angles.csv", "fig-energy.csv", "fig-angles.png", "fig-energy.png"):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f


def test_figures_from_a_list_of_scenes(tmp_path):
    top = toptrace.load(SOURCE_DIR / "scenes" / "textbook" / "fig-energy.toml")
    files = toptrace.figures([top], tmp_path / "out", quiet=True)
    assert (tmp_path / "out" / "fig-energy.png") in files
    assert all(p.is_file() for p in files)
