"""Scene.view(): the figure page's 3D view, self-contained, working in headless Chromium (WebGL
on the CPU, SwiftShader, as tests/figures/figure_viewer_browser_test.cpp runs it), with the
network unreachable. The screenshots stay in build/python-view/ (TOPTRACE_BUILD_DIR) to look at."""
import html as html_module
import os
import pathlib
import re
import shutil
import subprocess

import numpy as np
import pytest

import toptrace
from toptrace import _toptrace


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def browser_args(profile):
    return [chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
            "--allow-file-access-from-files", "--user-data-dir=" + str(profile),
            # nothing from the network: every name unresolvable, every proxy refused
            "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",
            "--virtual-time-budget=20000", "--run-all-compositor-stages-before-draw"]


def run_browser(args, timeout=180):
    p = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
    return p


@pytest.fixture(scope="module")
def view():
    return toptrace.load(pathlib.Path(os.environ.get("TOPTRACE_SOURCE_DIR", ".")) /
                         "scenes" / "textbook_top.toml").view()


def keep_dir():
    build = os.environ.get("TOPTRACE_BUILD_DIR")
    if not build:
        return None
    d = pathlib.Path(build) / "python-view"
    d.mkdir(exist_ok=True)
    return d


def test_view_is_self_contained(view):
    page = view.html
    assert page.startswith("<!doctype html>")
    # no file or address to load: every script inline, no link, image or frame source
    assert not re.search(r"<(script|link|img|iframe|video|source)[^>]*\s(src|href)=", page)
    assert 'class="motion-viewer" data-model="textbook_top"' in page
    assert "window.toptraceModels[\"textbook_top\"]" in page
    assert "THREE.GLTFLoader" in page and "OrbitControls" in page
    frame = view._repr_html_()
    assert frame.startswith("<iframe srcdoc=\"") and html_module.unescape(
        frame.split('srcdoc="', 1)[1].split('"', 1)[0]) == page


@pytest.mark.skipif(chromium() is None, reason="Chromium is not installed (apt-get install "
                                               "chromium; scripts/install-deps.sh test)")
def test_view_draws_in_headless_chromium_without_the_network(view, tmp_path):
    page = view.save(tmp_path / "view.html")
    dom = run_browser(browser_args(tmp_path / "profile-dom") + ["--dump-dom", page.as_uri()])
    assert dom.returncode == 0, dom.stderr
    text = dom.stdout
    # viewer.js ran: the "Loading the 3D view" message is gone and the HUD shows t = 0's numbers
    message = re.search(r'<p class="mv-message">(.*?)</p>', text, re.S)
    assert message is not None and message.group(1) == "", text[-2000:]
    theta = re.search(r'data-hud="theta">([^<]*)<', text)
    assert theta is not None and re.fullmatch(r"30\.0+", theta.group(1)), theta
    # the notebook's form: the page in an iframe of another page
    outer = tmp_path / "notebook.html"
    outer.write_text("<!doctype html><html><body style=\"margin:0\">" + view._repr_html_() +
                     "</body></html>", encoding="utf-8")
    for page_file, name in ((page, "view.png"), (outer, "iframe.png")):
        shot = tmp_path / name
        p = run_browser(browser_args(tmp_path / ("profile-" + name)) +
                        ["--window-size=760,560", "--screenshot=" + str(shot), page_file.as_uri()])
        assert p.returncode == 0 and shot.exists(), p.stderr
        keep = keep_dir()
        if keep:
            shutil.copyfile(shot, keep / name)
        pixels = _toptrace.read_png(str(shot))[:, :, :3]
        canvas = pixels[40:380, 20:700]  # where the view draws (the page's margin above it)
        colours = np.unique(canvas.reshape(-1, 3), axis=0)
        assert len(colours) > 50, (name, len(colours))  # a shaded cone, not a blank canvas


PROBE = """<script>
// The test's probe: once the view has loaded, the slider to t = 1 s, as a user drags it.
(function wait() {
  var message = document.querySelector('.mv-message');
  if (!message || message.textContent !== '') return setTimeout(wait, 100);
  var slider = document.querySelector('.mv-time');
  slider.value = '1';
  slider.dispatchEvent(new Event('input'));
  document.body.setAttribute('data-probe', 'done');
})();
</script>
"""


@pytest.mark.skipif(chromium() is None, reason="Chromium is not installed (apt-get install "
                                               "chromium; scripts/install-deps.sh test)")
def test_view_shows_at_a_slider_time_the_numbers_simulate_gives(view, tmp_path):
    page = tmp_path / "probe.html"
    page.write_text(view.html.replace("</body>", PROBE + "</body>"), encoding="utf-8")
    dom = run_browser(browser_args(tmp_path / "profile") + ["--dump-dom", page.as_uri()])
    assert dom.returncode == 0, dom.stderr
    assert 'data-probe="done"' in dom.stdout, dom.stdout[-2000:]
    hud = dict(re.findall(r'data-hud="(\w+)">([^<]*)<', dom.stdout))
    assert hud["t"] == "1.000", hud
    top = toptrace.load(pathlib.Path(os.environ.get("TOPTRACE_SOURCE_DIR", ".")) /
                        "scenes" / "textbook_top.toml")
    s = top.simulate(columns="t,theta,phi_dot,psi_dot", dt=0.25, duration=1, quiet=True)
    assert s["t"][-1] == 1.0
    assert hud["theta"] == "%.2f" % np.degrees(s["theta"][-1])
    assert hud["phi_dot"] == "%.3f" % (s["phi_dot"][-1] / (2 * np.pi))
    assert hud["psi_dot"] == "%.3f" % (s["psi_dot"][-1] / (2 * np.pi))
