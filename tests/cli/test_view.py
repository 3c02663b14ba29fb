"""``texgl view``: a real Tk window under Xvfb, driven with xdotool, against ``texgl run --keys``.

The same program runs twice: headless with ``texgl run --keys l,click:left@20,30``
(frames 1-3), and in a window where xdotool moves the pointer, types ``l``
and clicks.  Each screenshot of the window's GL area must equal the
headless frame of the same state, pixel for pixel; the program's log must
show the calls freeglut makes (entry, passive motion, keyboard with the
pointer position, mouse, reshape after a resize, the menu on the right
button, a full-screen reshape after glutFullScreen) and glutSetWindowTitle
must rename the window.

Needs Xvfb and xdotool (the README's test command installs them); without
them the test fails with the reason, unless TEXGL_ALLOW_NO_MESA=1 asks for
an explicit skip.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from texgl.cli import main

from .programs import FILTER_TOGGLE, write

ROOT = Path(__file__).resolve().parents[2]
#: Seconds to wait for the window, then for each change to show.
WINDOW_TIMEOUT, CHANGE_TIMEOUT = 120, 30


@pytest.fixture(scope="module")
def display():
    missing = [t for t in ("Xvfb", "xdotool") if shutil.which(t) is None]
    if missing:
        msg = f"texgl view's test needs {' and '.join(missing)} (apt-get install xvfb xdotool)"
        if os.environ.get("TEXGL_ALLOW_NO_MESA") == "1":
            pytest.skip(msg + "; skipped because TEXGL_ALLOW_NO_MESA=1")
        pytest.fail(msg, pytrace=False)
    from tests.differential.conftest import start_xvfb, stop_xvfb
    proc, disp = start_xvfb()
    yield disp
    stop_xvfb(proc)


def _xdotool(disp, *args) -> str:
    p = subprocess.run(["xdotool", *map(str, args)], env=dict(os.environ, DISPLAY=disp),
                       capture_output=True, text=True, timeout=WINDOW_TIMEOUT)
    assert p.returncode == 0, f"xdotool {args}: {p.stderr}"
    return p.stdout.strip()


def _grab(disp, box) -> np.ndarray:
    from PIL import ImageGrab
    return np.asarray(ImageGrab.grab(bbox=box, xdisplay=disp).convert("RGB"))


def _wait_for(cond, what, timeout=CHANGE_TIMEOUT):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if cond():
            return
        time.sleep(0.1)
    pytest.fail(f"texgl view: {what} did not happen within {timeout} s", pytrace=True)


def test_view_window_matches_run_frames(display, tmp_path, capsys):
    prog = write(tmp_path, "toggle.py", FILTER_TOGGLE)
    assert main(["run", "--keys", "l,click:left@20,30", "--output", str(tmp_path / "ref%d.png"),
                 str(prog)]) == 0
    capsys.readouterr()
    ref = [np.asarray(Image.open(tmp_path / f"ref{i}.png").convert("RGB")) for i in (1, 2, 3)]
    assert not np.array_equal(ref[0], ref[1]) and not np.array_equal(ref[1], ref[2])

    env = dict(os.environ, DISPLAY=display, PYTHONPATH=str(ROOT))
    view = subprocess.Popen([sys.executable, "-m", "texgl.cli", "view", str(prog)], cwd=tmp_path,
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    log: list = []
    reader = threading.Thread(target=lambda: log.extend(iter(view.stdout.readline, "")), daemon=True)
    reader.start()
    lines = lambda: [line.strip() for line in log]          # noqa: E731
    try:
        wid = _xdotool(display, "search", "--sync", "--onlyvisible", "--name", "filter nearest")
        wid = wid.split()[0]
        geo = dict(kv.split("=") for kv in _xdotool(display, "getwindowgeometry", "--shell",
                                                    wid).split())
        x, y = int(geo["X"]), int(geo["Y"])
        box = (x, y, x + 96, y + 64)
        # The frame-rate bar sits under the GL area; the window is not wider than it.
        assert int(geo["WIDTH"]) == 96 and int(geo["HEIGHT"]) > 64
        _wait_for(lambda: np.array_equal(_grab(display, box), ref[0]), "the first frame")

        _xdotool(display, "mousemove", "--window", wid, 20, 30)
        _wait_for(lambda: "passive 20 30" in lines(), "the passive motion callback")
        _xdotool(display, "key", "l")
        _wait_for(lambda: np.array_equal(_grab(display, box), ref[1]), "the frame after 'l'")
        _wait_for(lambda: "keyboard_up b'l' 20 30" in lines(), f"the key release {lines()}")
        assert "keyboard b'l' 20 30 0" in lines(), lines()
        assert "entry 1" in lines() and "visibility 1" in lines()
        _wait_for(lambda: _xdotool(display, "getwindowname", wid) == "filter linear",
                  "glutSetWindowTitle")

        _xdotool(display, "click", 1)
        _wait_for(lambda: np.array_equal(_grab(display, box), ref[2]), "the frame after the click")
        _wait_for(lambda: "mouse 0 1 20 30 0" in lines(), "the button release")
        assert "mouse 0 0 20 30 0" in lines()

        # The right button opens the menu (a Tk popup): the mouse callback does not see it.
        _xdotool(display, "click", 3)
        time.sleep(0.5)
        _xdotool(display, "key", "Down", "Return")
        _wait_for(lambda: "menu 1 1" in lines(), "the menu choice")
        assert not any(line.startswith("mouse 2") for line in lines())

        _xdotool(display, "windowsize", wid, 120, 100)
        _wait_for(lambda: any(line.startswith("reshape 120 ") for line in lines()), "the reshape")

        _xdotool(display, "mousemove", "--window", wid, 30, 30)
        _xdotool(display, "key", "f")                          # glutFullScreen: the whole screen
        _wait_for(lambda: "reshape 1024 768" in lines(), "the full-screen reshape")
        _xdotool(display, "key", "Escape")                     # the program calls sys.exit(0)
        assert view.wait(timeout=CHANGE_TIMEOUT) == 0
    finally:
        if view.poll() is None:
            view.kill()
            view.wait()
        reader.join(timeout=5)
    err = view.stderr.read()
    assert "Traceback" not in err, err
    assert lines()[:2] == ["reshape 96 64", "visibility 1"], lines()
    # The popup menu covers part of the window and uncovers it again: X's VisibilityNotify
    # (PartiallyObscured, Unobscured), which freeglut's visibility callback reports as
    # GLUT_VISIBLE each time; never GLUT_NOT_VISIBLE here.
    assert "visibility 0" not in lines()
