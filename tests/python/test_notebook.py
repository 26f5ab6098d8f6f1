"""examples/heavy_top.ipynb executed headless (nbclient, an ipykernel of this Python), its
outputs checked: the samples printed, the plot (where matplotlib is installed), the still, the
video and the 3D view inline."""
import importlib.util
import os
import re
import pathlib
import shutil

import pytest

from conftest import SOURCE_DIR

NOTEBOOK = SOURCE_DIR / "examples" / "heavy_top.ipynb"

missing = [m for m in ("nbclient", "nbformat", "ipykernel") if importlib.util.find_spec(m) is None]


@pytest.mark.skipif(bool(missing), reason="the notebook test needs %s (apt-get install "
                    "python3-nbclient python3-ipykernel; scripts/install-deps.sh test)"
                    % ", ".join(missing))
def test_the_example_notebook_runs_headless_and_shows_everything_inline(tmp_path):
    import nbclient
    import nbformat
    nb = nbformat.read(NOTEBOOK, as_version=4)
    (tmp_path / "scenes").symlink_to(SOURCE_DIR / "scenes")
    env_before = os.environ.get("MPLBACKEND")
    os.environ.pop("MPLBACKEND", None)
    try:
        nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                resources={"metadata": {"path": str(tmp_path)}}).execute()
    finally:
        if env_before is not None:
            os.environ["MPLBACKEND"] = env_before
    code = [c for c in nb.cells if c.cell_type == "code"]
    for c in code:
        errors = [o for o in c.outputs if o.output_type == "error"]
        assert not errors, (c.source, errors)

    def text(c):
        return "".join(o.get("text", "") for o in c.outputs if o.output_type == "stream")

    def data(c, mime):
        return [o["data"][mime] for o in c.outputs
                if o.output_type in ("execute_result", "display_data") and mime in o["data"]]

    assert text(code[0]).startswith("toptrace 0.")
    assert "fields: ('t', 'theta', 'phi_dot', 'psi_dot')" in text(code[1])
    assert "theta between 30.000 and " in text(code[1])
    if importlib.util.find_spec("matplotlib") is not None:
        assert data(code[2], "image/png"), code[2].outputs
    else:
        assert "matplotlib is not installed" in text(code[2])
    assert "(270, 480, 3) uint8" in text(code[3]) and data(code[3], "image/png")
    video = [h for h in data(code[4], "text/html") if h.startswith("<video ")]
    assert video and "data:video/mp4;base64," in video[0]
    assert (tmp_path / "textbook_top.mp4").read_bytes()[4:8] == b"ftyp"
    # the progress bar drawn from the program's progress lines, at its end: every frame
    bars = [h for h in data(code[4], "text/html") if "toptrace-progress" in h]
    assert bars and re.search(r'<progress value="(\d+)" max="\1"', bars[0]), bars
    assert re.search(r"render (\d+)/\1<", bars[0]), bars
    view = data(code[5], "text/html")
    assert view and view[0].startswith("<iframe srcdoc=") and "motion-viewer" in view[0]
