"""toptrace in Python: the heavy top simulated and drawn from the same scene files, with the
program's own numbers and pixels (docs/python.md).

    import toptrace
    top = toptrace.load("scenes/textbook_top.toml")
    samples = top.simulate(columns="t,theta,phi_dot", dt=0.01)   # NumPy structured array
    picture = top.still(at=0.6, size="640x360")                   # (360, 640, 3) uint8
    top.animation("top.mp4", duration=2)                          # plays inline in Jupyter
    top.view()                                                    # the interactive 3D view

Every call runs the command's own work in this process (the extension toptrace._toptrace,
linked from the program's libraries): `simulate` is `toptrace simulate --columns --dt
--duration`, `still` is `toptrace render --png --at --size`, `animation` is `render --mp4`,
`gltf` is `render --gltf`, `figures` is `toptrace figures`. Bad input raises SceneError (a
ValueError) with the program's message, file:line:column included. A long call releases the GIL,
prints the program's progress lines on stderr (none with quiet=True), and stops on
KeyboardInterrupt (Ctrl-C, Jupyter's interrupt) with every file it wrote complete.
"""
import base64
import html
import os
import pathlib
import re
import shutil
import sys
import tempfile
import threading

import numpy as np

from . import _toptrace

__all__ = ["Picture", "Scene", "SceneError", "Video", "View", "figures", "load", "loads",
           "__version__"]

__version__ = _toptrace.__version__

SceneError = _toptrace.SceneError
SceneError.__module__ = "toptrace"
SceneError.__doc__ = ("A scene file, a scene's text or an argument toptrace refuses (a ValueError): "
                      "the program's message, file:line:column, the key, what was found and "
                      "what was expected.")


def _time_text(value):
    if value is None:
        return None
    if isinstance(value, str):
        return value
    return repr(float(value))  # the shortest text that reads back as this double


def _size_text(size):
    if size is None:
        return None
    if isinstance(size, str):
        return size
    width, height = size
    return "%dx%d" % (int(width), int(height))


# One call at a time: each runs under the program's InterruptGuard, which installs the process's
# SIGINT/SIGTERM handlers and is not for several threads at once (src/util/interrupt.hpp). A
# second thread waits here (without the GIL) until the first call is done.
_one_call = threading.Lock()


def _in_notebook():
    shell = sys.modules.get("IPython")
    shell = shell.get_ipython() if shell is not None and hasattr(shell, "get_ipython") else None
    return shell is not None and type(shell).__name__ == "ZMQInteractiveShell"


_PROGRESS_LINE = re.compile(r"^(\S+)\s+(?:\d+%|done|stopped)\s+(\d+)/(\d+)")


class _NotebookProgress:
    """In a notebook, the program's progress lines (stderr, off a terminal: one every 10 % or
    5 s, src/util/progress.hpp) drawn as a progress bar under the cell: fd 2 goes into a pipe
    for the call, a thread reads it, draws the lines of progress and passes every other line on
    to the notebook's stderr. Elsewhere (a terminal, a script) it does nothing: the program
    draws its own bar there, or its lines."""

    def __init__(self, quiet):
        self.active = not quiet and _in_notebook()

    def __enter__(self):
        if not self.active:
            return self
        from IPython.display import HTML, display
        self._html = HTML
        self._handle = display(HTML(self._bar("", 0, 0)), display_id=True)
        sys.stderr.flush()
        self._saved = os.dup(2)
        read, write = os.pipe()
        os.dup2(write, 2)
        os.close(write)
        self._thread = threading.Thread(target=self._pump, args=(read,), daemon=True)
        self._thread.start()
        return self

    @staticmethod
    def _bar(label, done, total):
        value = ' value="%d" max="%d"' % (done, total) if total else ""
        text = "%s %d/%d" % (label, done, total) if total else "starting"
        return ('<div class="toptrace-progress"><progress%s style="width: 24em"></progress> '
                '<code>%s</code></div>' % (value, html.escape(text)))

    def _pump(self, read):
        with os.fdopen(read, "r", errors="replace") as lines:
            for line in lines:
                m = _PROGRESS_LINE.match(line)
                if m:
                    self._handle.update(self._html(self._bar(m.group(1), int(m.group(2)),
                                                             int(m.group(3)))))
                else:
                    sys.stderr.write(line)

    def __exit__(self, *exc):
        if self.active:
            os.dup2(self._saved, 2)  # closes the pipe's last write end: the thread ends
            os.close(self._saved)
            self._thread.join(timeout=10)
        return False


class Scene:
    """A scene read and validated as the program reads it (toptrace.load, toptrace.loads)."""

    def __init__(self, path=None, text=None, name="scene.toml"):
        self._path = None if path is None else os.fspath(path)
        self._text = text
        self._name = name if path is None else self._path

    @property
    def path(self):
        """The scene file (None for a scene given as text)."""
        return None if self._path is None else pathlib.Path(self._path)

    @property
    def name(self):
        """The file's path, or the name given to loads(), as messages say it."""
        return self._name

    def __repr__(self):
        return "toptrace.Scene(%r)" % self._name

    def _file(self, scratch):
        """The scene as a file the commands read: its own, or the text written into scratch."""
        if self._path is not None:
            return self._path
        target = os.path.join(scratch, os.path.basename(self._name) or "scene.toml")
        with open(target, "w", encoding="utf-8") as f:
            f.write(self._text)
        return target

    def _run(self, work, quiet=True):
        with _one_call, tempfile.TemporaryDirectory(prefix="toptrace-scene-") as scratch:
            with _NotebookProgress(quiet):
                return work(self._file(scratch))

    def simulate(self, columns=None, dt=None, duration=None, quiet=False):
        """`toptrace simulate --columns --dt --duration` as a NumPy structured array: one field
        per column (default the CLI's, t, R11 ... R33, Omega1 ... Omega3, energy, k_dot_m), the
        same doubles bit for bit. `columns`: a list of names or "t,theta,...". The invariants'
        drift goes to stderr, as the CLI says it (not with quiet=True)."""
        if columns is not None and not isinstance(columns, str):
            columns = ",".join(columns)
        names, rows = self._run(lambda f: _toptrace.simulate(
            f, columns, None if dt is None else float(dt),
            None if duration is None else float(duration), bool(quiet)))
        dtype = np.dtype([(n, np.float64) for n in names])
        return np.ascontiguousarray(rows).view(dtype).reshape(-1)

    def events(self, kinds, duration=None, quiet=False):
        """`toptrace simulate --events LIST [--duration]` as a NumPy structured array, one row
        per event in time order: fields t (s), event ("max", "min", "crossing"), observable (its
        name) and value (simulate's units: rad, rad/s), the CLI's doubles bit for bit. `kinds`:
        rules such as ["turning:theta", "crossing:Omega2"], or one string "turning:theta,..."."""
        if not isinstance(kinds, str):
            kinds = ",".join(kinds)
        rows = self._run(lambda f: _toptrace.events(
            f, kinds, None if duration is None else float(duration), bool(quiet)))
        dtype = np.dtype([("t", np.float64), ("event", "U8"), ("observable", "U16"),
                          ("value", np.float64)])
        return np.array(rows, dtype=dtype).reshape(-1)

    def still(self, at=None, size=None, quiet=False):
        """`toptrace render SCENE --png --at AT --size WxH` as an (H, W, 3) uint8 array, the
        same pixels. `at`: simulated seconds (or "600 ms"; default the scene's duration);
        `size`: "WxH" or (W, H) (default the scene's)."""
        return self._run(lambda f: _toptrace.still(f, _time_text(at), _size_text(size),
                                                   bool(quiet)))

    def animation(self, path, fps=None, speed=None, duration=None, size=None, quiet=False,
                  length=None):
        """`toptrace render SCENE --mp4 PATH [--fps] [--speed] [--duration] [--size]
        [--length]`: writes the MP4 as the CLI does and returns a Video, which a notebook plays
        inline. `length`: the video's length (seconds, or "6 s")."""
        path = os.fspath(path)
        self._run(lambda f: _toptrace.animation(
            f, path, None if fps is None else float(fps),
            None if speed is None else float(speed), _time_text(duration), _time_text(length),
            _size_text(size), bool(quiet)), quiet)
        return Video(path)

    def gltf(self, path, quiet=False):
        """`toptrace render SCENE --gltf PATH` (.glb): the motion in binary glTF 2.0."""
        path = os.fspath(path)
        self._run(lambda f: _toptrace.gltf(f, path, bool(quiet)))
        return pathlib.Path(path)

    def view(self):
        """The figure page's interactive 3D view of this scene's animation: a View, whose HTML is
        self-contained (three.js, the model and its numbers inline) and loads nothing."""
        name = pathlib.Path(self._name).stem or "scene"
        parts = self._run(lambda f: _toptrace.view(f, name))
        return View(name, parts)


def load(path):
    """Reads and validates a scene file as every command does; SceneError when it is refused."""
    path = os.fspath(path)
    _toptrace.check_file(path)
    return Scene(path=path)


def loads(text, name="scene.toml"):
    """A scene from its TOML text; `name` stands for the file in messages."""
    _toptrace.check_text(text, name)
    return Scene(text=text, name=name)


class Picture:
    """A still (an (H, W, 3) uint8 array) shown inline in a notebook, as the PNG the program
    writes: toptrace.Picture(scene.still(...)). save(path) writes that PNG."""

    def __init__(self, pixels):
        self.pixels = np.ascontiguousarray(pixels, dtype=np.uint8)

    def __repr__(self):
        return "toptrace.Picture(%dx%d)" % (self.pixels.shape[1], self.pixels.shape[0])

    def save(self, path):
        _toptrace.write_png(os.fspath(path), self.pixels)
        return pathlib.Path(path)

    def _repr_png_(self):
        with tempfile.TemporaryDirectory(prefix="toptrace-picture-") as scratch:
            return self.save(os.path.join(scratch, "still.png")).read_bytes()


class Video:
    """An MP4 written by Scene.animation; in a notebook it plays inline (a data: URI, so the
    saved notebook keeps it)."""

    def __init__(self, path):
        self.path = pathlib.Path(path)

    def __repr__(self):
        return "toptrace.Video(%r)" % os.fspath(self.path)

    def data_uri(self):
        return "data:video/mp4;base64," + base64.b64encode(self.path.read_bytes()).decode("ascii")

    def _repr_html_(self):
        return ('<video controls loop muted playsinline style="max-width: 100%%" src="%s">'
                '</video>' % self.data_uri())


# The page's order of the view's scripts (figures/page.cpp): three.js, its loader and controls,
# the model, then viewer.js.
_SCRIPT_ORDER = ("three/three.min.js", "three/GLTFLoader.js", "three/OrbitControls.js")


def _inline_script(text):
    return "<script>\n" + text.replace("</script", "<\\/script") + "\n</script>\n"


class View:
    """The figure page's 3D view of one scene (Scene.view()): `html` is a whole page of it,
    self-contained; a notebook shows it in an iframe (srcdoc), so its scripts run as on the
    page. save(path) writes the page."""

    def __init__(self, name, parts):
        self.name = name
        scripts = dict(parts["scripts"])
        ordered = [scripts.pop(k) for k in _SCRIPT_ORDER]
        viewer = scripts.pop("viewer.js")
        ordered += [scripts[k] for k in sorted(scripts)] + [viewer]
        self.html = ("<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<title>%s — toptrace</title>\n<style>%s</style>\n</head>\n<body>\n%s%s"
                     "</body>\n</html>\n" % (html.escape(name), parts["style"], parts["markup"],
                                            "".join(_inline_script(s) for s in ordered)))

    def __repr__(self):
        return "toptrace.View(%r)" % self.name

    def save(self, path):
        path = pathlib.Path(path)
        tmp = path.with_name(path.name + ".tmp-%d" % os.getpid())
        tmp.write_text(self.html, encoding="utf-8")
        os.replace(tmp, path)
        return path

    def _repr_html_(self):
        return ('<iframe srcdoc="%s" style="width: 100%%; max-width: 720px; height: 600px; '
                'border: 0"></iframe>' % html.escape(self.html, quote=True))


def figures(scenes, out, quiet=False):
    """`toptrace figures --scenes DIR -o OUT`: a figure set from a folder of scene files (or
    from a list of Scenes and paths, copied into a folder first) into `out`; returns the files
    written (pathlib.Path, inside `out`)."""
    out = os.fspath(out)
    if isinstance(scenes, (str, os.PathLike)):
        with _one_call, _NotebookProgress(quiet):
            files = _toptrace.figure_set(os.fspath(scenes), out, bool(quiet))
    else:
        with tempfile.TemporaryDirectory(prefix="toptrace-figures-") as folder:
            for s in scenes:
                s = s if isinstance(s, Scene) else load(s)
                if s.path is not None:
                    shutil.copyfile(s.path, os.path.join(folder, s.path.name))
                else:
                    s._file(folder)
            with _one_call, _NotebookProgress(quiet):
                files = _toptrace.figure_set(folder, out, bool(quiet))
    return [pathlib.Path(out) / f for f in files]
