"""The module against the program: the same numbers, pixels, messages and version."""
import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import toptrace
from toptrace import _toptrace

from conftest import EXE, run_cli


def read_cli_csv(path):
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
        rows = [[float(x) for x in line.rstrip("\n").split(",")] for line in f]
    return header, np.array(rows, dtype=np.float64)


def test_version_is_the_programs():
    _, out, _ = run_cli("--version")
    first = out.splitlines()[0]
    assert first == "toptrace " + toptrace.__version__


@pytest.mark.parametrize("args", [
    dict(),
    dict(columns="t,theta,phi,psi,theta_dot,phi_dot,psi_dot,energy_error", dt=0.01,
         duration=1.5),
    dict(columns=["t", "R33", "Omega3", "k_dot_m"], dt=0.003),
])
def test_simulate_equals_the_cli_csv_bit_for_bit(tmp_path, textbook_top, args):
    cli = ["simulate", textbook_top, "-o", tmp_path / "cli.csv"]
    if "columns" in args:
        c = args["columns"]
        cli += ["--columns", c if isinstance(c, str) else ",".join(c)]
    if "dt" in args:
        cli += ["--dt", repr(args["dt"])]
    if "duration" in args:
        cli += ["--duration", repr(args["duration"])]
    run_cli(*cli)
    header, expected = read_cli_csv(tmp_path / "cli.csv")
    got = toptrace.load(textbook_top).simulate(quiet=True, **args)
    assert got.dtype.names == tuple(header)
    assert got.shape == (expected.shape[0],)
    assert expected.shape[0] > 100
    for i, name in enumerate(header):
        column = np.ascontiguousarray(got[name])
        # bit for bit: the doubles' 64 bits, not a tolerance
        assert np.array_equal(column.view(np.uint64), expected[:, i].copy().view(np.uint64)), name


def test_simulate_default_columns_are_the_clis_header(textbook_top):
    got = toptrace.load(textbook_top).simulate(duration=0.1, quiet=True)
    assert ",".join(got.dtype.names) == (
        "t,R11,R12,R13,R21,R22,R23,R31,R32,R33,Omega1,Omega2,Omega3,energy,k_dot_m")
    assert got["t"][0] == 0.0 and abs(got["t"][-1] - 0.1) < 1e-12


def test_loads_gives_the_same_numbers_as_load(textbook_top):
    a = toptrace.load(textbook_top).simulate(duration=0.5, quiet=True)
    b = toptrace.loads(textbook_top.read_text(), name="top.toml").simulate(duration=0.5,
                                                                          quiet=True)
    assert np.array_equal(a.view(np.uint8), b.view(np.uint8))


BAD_SCENE = textwrap.dedent("""\
    [body]
    cone = { mass = 0.1, height = 0.12, radius = 0.06 }

    [initial]
    motion = "sleeping"
    omega3 = "30 rev/s"

    [simulation]
    duration = -3.0
    """)


def test_scene_error_is_a_value_error_with_the_clis_message_and_location(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(BAD_SCENE)
    code, _, err = run_cli("check", "bad.toml", cwd=tmp_path, check=False)
    assert code == 2
    prefix = "toptrace: error: "
    cli_message = err.strip().splitlines()[0]
    assert cli_message.startswith(prefix)
    cli_message = cli_message[len(prefix):]
    assert cli_message.startswith("bad.toml:9:")  # file:line:column of duration
    with pytest.raises(toptrace.SceneError) as e:
        toptrace.loads(BAD_SCENE, name="bad.toml")
    assert isinstance(e.value, ValueError)
    assert str(e.value) == cli_message
    with pytest.raises(toptrace.SceneError) as e:
        toptrace.load(bad)
    assert str(e.value) == cli_message.replace("bad.toml", str(bad), 1)


def test_a_bad_argument_is_a_scene_error_with_the_flags_words(textbook_top):
    top = toptrace.load(textbook_top)
    with pytest.raises(toptrace.SceneError, match=r"^--size: "):
        top.still(size="641x360")
    with pytest.raises(toptrace.SceneError, match=r"^--columns: found 'thetta' \(did you mean"):
        top.simulate(columns="t,thetta")
    with pytest.raises(ValueError, match=r"^--fps: found 300, expected 0 < fps <= 240"):
        top.animation("never.mp4", fps=300)
    assert not os.path.exists("never.mp4")


def test_still_equals_the_cli_png_pixel_for_pixel(tmp_path, textbook_top):
    run_cli("render", textbook_top, "--png", tmp_path / "cli.png", "--at", "0.6", "--size",
            "320x180")
    rgba = _toptrace.read_png(str(tmp_path / "cli.png"))
    assert (rgba[:, :, 3] == 255).all()  # opaque: (H, W, 3) loses nothing
    got = toptrace.load(textbook_top).still(at=0.6, size=(320, 180), quiet=True)
    assert got.shape == (180, 320, 3) and got.dtype == np.uint8
    assert np.array_equal(got, rgba[:, :, :3])
    assert len(np.unique(got.reshape(-1, 3), axis=0)) > 20  # a picture, not a blank
    try:  # a second decoder where there is one
        from PIL import Image
    except ImportError:
        return
    assert np.array_equal(got, np.asarray(Image.open(tmp_path / "cli.png").convert("RGB")))


def test_still_default_time_and_size_are_the_scenes(tmp_path, textbook_top):
    run_cli("render", textbook_top, "--png", tmp_path / "cli.png", "--size", "160x90")
    got = toptrace.load(textbook_top).still(size="160x90", quiet=True)
    assert np.array_equal(got, _toptrace.read_png(str(tmp_path / "cli.png"))[:, :, :3])


def test_animation_writes_the_clis_mp4_and_plays_inline(tmp_path, textbook_top):
    video = toptrace.load(textbook_top).animation(tmp_path / "py.mp4", fps=10, duration=0.5,
                                                  size="160x90", quiet=True)
    assert isinstance(video, toptrace.Video)
    run_cli("render", textbook_top, "--mp4", tmp_path / "cli.mp4", "--fps", "10", "--duration",
            "0.5", "--size", "160x90", "--quiet")
    data = (tmp_path / "py.mp4").read_bytes()
    assert data[4:8] == b"ftyp"
    assert data == (tmp_path / "cli.mp4").read_bytes()
    html = video._repr_html_()
    assert html.startswith("<video ") and "src=\"data:video/mp4;base64," in html
    assert len(html) > len(data)


def test_animation_length_is_the_clis(tmp_path, textbook_top):
    toptrace.load(textbook_top).animation(tmp_path / "py.mp4", fps=10, duration=0.5, length="1.1 s",
                                          size="160x90", quiet=True)
    run_cli("render", textbook_top, "--mp4", tmp_path / "cli.mp4", "--fps", "10", "--duration",
            "0.5", "--length", "1.1 s", "--size", "160x90", "--quiet")
    assert (tmp_path / "py.mp4").read_bytes() == (tmp_path / "cli.mp4").read_bytes()


def test_gltf_is_the_clis(tmp_path, textbook_top):
    path = toptrace.load(textbook_top).gltf(tmp_path / "py.glb", quiet=True)
    run_cli("render", textbook_top, "--gltf", tmp_path / "cli.glb", "--quiet")
    assert path.read_bytes()[:4] == b"glTF"
    assert path.read_bytes() == (tmp_path / "cli.glb").read_bytes()


def test_keyboard_interrupt_stops_a_long_call_and_leaves_no_partial_file(tmp_path, textbook_top):
    script = textwrap.dedent("""\
        import sys, toptrace
        top = toptrace.load(sys.argv[1])
        print("started", flush=True)
        try:
            top.simulate(columns="t", dt=1e-3, duration=3600, quiet=True)
        except KeyboardInterrupt as e:
            print("KeyboardInterrupt:", e, flush=True)
            sys.exit(3)
        print("not interrupted", flush=True)
        """)
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    work = tmp_path / "work"
    work.mkdir()
    env = dict(os.environ, TMPDIR=str(scratch))  # where the call's temporary files go
    p = subprocess.Popen([sys.executable, "-c", script, str(textbook_top)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         cwd=work, env=env)
    assert p.stdout.readline().strip() == "started"
    import time
    time.sleep(1.5)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)  # stops within a generous bound
    assert p.returncode == 3, (out, err)
    assert out.startswith("KeyboardInterrupt: ") and "interrupted by SIGINT" in out
    assert os.listdir(work) == [] and os.listdir(scratch) == []  # nothing left anywhere


def test_calls_from_two_threads_give_the_same_pixels(textbook_top):
    import threading
    top = toptrace.load(textbook_top)
    results = {}

    def work(key):
        results[key] = top.still(at=0.3, size="160x90", quiet=True)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert set(results) == {0, 1} and np.array_equal(results[0], results[1])


def test_keyboard_interrupt_of_an_animation_keeps_a_whole_mp4(tmp_path, textbook_top):
    script = textwrap.dedent("""\
        import sys, toptrace
        top = toptrace.load(sys.argv[1])
        print("started", flush=True)
        try:
            top.animation("long.mp4", duration=3, fps=240, speed=0.05, size="320x180",
                          quiet=True)
        except KeyboardInterrupt as e:
            print("KeyboardInterrupt:", e, flush=True)
            sys.exit(3)
        print("not interrupted", flush=True)
        """)
    p = subprocess.Popen([sys.executable, "-c", script, str(textbook_top)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         cwd=tmp_path)
    assert p.stdout.readline().strip() == "started"
    import time
    deadline = time.monotonic() + 60
    while not list(tmp_path.glob("long.mp4*")) and time.monotonic() < deadline:
        time.sleep(0.1)  # the render has begun writing
    time.sleep(1)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 3, (out, err)
    assert "interrupted by SIGINT" in out
    # the program's promise: a plain animation keeps its MP4, whole, with the frames so far
    assert sorted(os.listdir(tmp_path)) == ["long.mp4"]
    frames = tmp_path / "frames"
    frames.mkdir()
    (frames / "long.mp4").write_bytes((tmp_path / "long.mp4").read_bytes())
    code, out = _toptrace.hash("record", str(tmp_path / "lib.json"), [str(frames)], "", False,
                               None)
    assert code == 0 and "long.mp4#frame0" in (tmp_path / "lib.json").read_text()
