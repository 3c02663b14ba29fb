"""PyOpenGL-Demo's interactive programs driven by ``texgl run --keys``, unchanged.

The programs say what their keys do; the frames must change that way:

- NeHe lesson 18 ("Press T to change texture filtering, Press O to change
  objects"; it draws from its idle callback, rotating a little each frame):
  after each 'o' the object is another one, and after seven the cube is back,
  so frame 8 equals the frame 8 of a run without keys (same rotation);
  three 't' cycle the texture filter (from mipmapped to nearest, linear and back);
- redbook movelight (a left click turns the light 30 degrees): one click
  changes the picture, twelve bring it back.

Each entry is delivered before the next frame, so frame k+1 shows entry k.
"""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from texgl.cli import main

from .conftest import demo_root


@pytest.fixture(autouse=True)
def _clean(monkeypatch):
    from texgl.glut import runconfig, window
    for var in ("TEXGL_GLUT_FRAMES", "TEXGL_GLUT_OUTPUT", "TEXGL_GLUT_KEYS", "TEXGL_GLUT_SIZE",
                "TEXGL_GLUT_FPS", "TEXGL_GLUT_FRAME_MS"):
        monkeypatch.delenv(var, raising=False)
    window.reset()
    yield
    window.reset()
    runconfig.install(None)


def _frames(prog: str, keys: str, out, capsys, monkeypatch, name: str) -> tuple:
    path = demo_root() / prog
    monkeypatch.chdir(path.parent)              # the programs load textures by relative path
    pattern = out / f"{name}%02d.png"
    status = main(["run", "--keys", keys, "--output", str(pattern), str(path)])
    printed = capsys.readouterr().out
    assert status == 0
    n = len(keys.split(",")) if "@" not in keys else keys.count("@")
    frames = [np.asarray(Image.open(out / f"{name}{i:02d}.png"), np.int16) for i in range(1, n + 2)]
    return frames, printed


def _differs(a, b) -> float:
    return float(np.abs(a - b).max(axis=-1).astype(bool).mean())


def test_nehe_lesson18_objects_and_filters_follow_the_keys(tmp_path, capsys, monkeypatch):
    plain, _ = _frames("NeHe/lesson18.py", ",".join(["wait"] * 7), tmp_path, capsys, monkeypatch,
                       "w")
    objects, printed = _frames("NeHe/lesson18.py", ",".join(["o"] * 7), tmp_path, capsys,
                               monkeypatch, "o")
    assert printed.count("Pressed: 'O'") == 7
    assert np.array_equal(objects[0], plain[0])               # frame 1: the initial state
    for k in range(1, 7):                                      # objects 1..6: not the cube
        assert _differs(objects[k], plain[k]) > 0.05, f"frame {k + 1} after {k} 'o'"
    assert np.array_equal(objects[7], plain[7])                # seven 'o': the cube again
    # Texture filters: it starts on texture 2 (mipmapped, GL_LINEAR magnification), 't' goes
    # to 0 (GL_NEAREST), then 1 (GL_LINEAR), then 2.  The 64x64 wall is magnified on the
    # screen, so textures 1 and 2 both filter with GL_LINEAR: the same picture.
    filters, printed = _frames("NeHe/lesson18.py", "t,t,t", tmp_path, capsys, monkeypatch, "t")
    assert printed.count("Pressed: 'T'") == 3
    d = _differs(filters[1], plain[1])
    assert 0.005 < d < 0.5, f"frame 2: nearest instead of linear, only the filtering ({d:.3f})"
    assert np.array_equal(filters[2], plain[2])                # GL_LINEAR either way
    assert np.array_equal(filters[3], plain[3])


def test_redbook_movelight_turns_the_light_on_each_click(tmp_path, capsys, monkeypatch):
    clicks = ",".join(["click:left@50,50"] * 12)
    frames, _ = _frames("redbook/movelight.py", clicks, tmp_path, capsys, monkeypatch, "m")
    assert len(frames) == 13
    assert _differs(frames[1], frames[0]) > 0.01                # 30 degrees
    assert not np.array_equal(frames[1], frames[2])             # 60 degrees
    assert np.array_equal(frames[12], frames[0])                # 360 degrees
