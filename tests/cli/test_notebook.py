"""Notebooks: ``_repr_png_`` on texgl.Context and api.Renderer, and the texgl.notebook widget.

The widget is tested in the kernel's half (jupyter_rfb's ``get_frame`` and
``handle_event``, with the events the browser sends): the frames it shows
after browser events equal ``texgl run --keys`` frames of the same input.
No browser runs here (see the module docstring of texgl.notebook).
"""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image

import texgl
from texgl import api
from texgl.cli import main

from .programs import FILTER_TOGGLE, write


def _png(data: bytes) -> np.ndarray:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return np.asarray(Image.open(io.BytesIO(data)))


def test_context_and_renderer_show_as_png():
    from texgl.GL import GL_COLOR_BUFFER_BIT, glClear, glClearColor
    ctx = texgl.Context(6, 4)
    glClearColor(1, 0.5, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    img = _png(ctx._repr_png_())
    assert img.shape == (4, 6, 4) and img[0, 0].tolist() == [255, 128, 0, 255]
    assert np.array_equal(img, ctx.image())
    r = api.Renderer(8, 8)
    r.draw("triangles", [[-1, -1], [1, -1], [-1, 1]], colors=[[0, 1, 0]] * 3)
    pic = _png(r._repr_png_())
    assert np.array_equal(pic, r.image()) and pic[7, 0, 1] == 255 and pic[0, 7, 1] == 0


@pytest.fixture
def nb():
    pytest.importorskip("jupyter_rfb", reason="the notebook extra (jupyter_rfb) is not installed")
    from texgl import notebook
    from texgl.glut import window
    yield notebook
    window.set_driver(None)
    window.reset()


def test_glut_program_in_the_widget_matches_texgl_run(nb, tmp_path, capsys):
    prog = write(tmp_path, "toggle.py", FILTER_TOGGLE)
    assert main(["run", "--keys", "l,click:left@20,30", "--output", str(tmp_path / "r%d.png"),
                 str(prog)]) == 0
    ref = [np.asarray(Image.open(tmp_path / f"r{i}.png"))[..., :3] for i in (1, 2, 3)]
    capsys.readouterr()
    w = nb.run(prog)
    assert (w.css_width, w.css_height, w.title) == ("96px", "64px", "filter nearest")
    assert np.array_equal(w.get_frame(), ref[0])
    w.handle_event({"type": "pointer_move", "x": 20, "y": 30, "buttons": (), "modifiers": ()})
    w.handle_event({"type": "key_down", "key": "l", "modifiers": ()})
    w.handle_event({"type": "key_up", "key": "l", "modifiers": ()})
    assert np.array_equal(w.get_frame(), ref[1]) and w.title == "filter linear"
    for kind in ("pointer_down", "pointer_up"):
        w.handle_event({"type": kind, "x": 20, "y": 30, "button": 1, "buttons": (1,),
                        "modifiers": ()})
    assert np.array_equal(w.get_frame(), ref[2])
    w.handle_event({"type": "resize", "width": 50, "height": 40, "pwidth": 50, "pheight": 40,
                    "ratio": 1})
    assert w.get_frame().shape == (40, 50, 3)
    log = capsys.readouterr().out.splitlines()
    assert "passive 20 30" in log and "keyboard b'l' 20 30 0" in log and "keyboard_up b'l' 20 30" in log
    assert "mouse 0 0 20 30 0" in log and "reshape 50 40" in log


def test_draw_function_widget(nb):
    from texgl.GL import GL_COLOR_BUFFER_BIT, glClear, glClearColor
    seen = []

    def draw(t):
        seen.append(t)
        glClearColor(0, 0, 1, 1)
        glClear(GL_COLOR_BUFFER_BIT)

    w = nb.show(draw, 12, 10)
    f = w.get_frame()
    assert f.shape == (10, 12, 3) and f[0, 0].tolist() == [0, 0, 255] and seen[0] >= 0
    w.handle_event({"type": "resize", "width": 20, "height": 8, "pwidth": 20, "pheight": 8,
                    "ratio": 1})
    assert w.get_frame().shape == (8, 20, 3)


def test_browser_keys():
    from texgl.notebook import browser_key
    assert browser_key("Escape") == ("key", b"\x1b", 0)
    assert browser_key("a", ("Control",)) == ("key", b"\x01", 2)
    assert browser_key("F5") == ("special", 5, 0)
    assert browser_key("PageDown", ("Shift", "Alt")) == ("special", 105, 5)
    assert browser_key("Unidentified") == (None, None, 0)


def test_a_program_without_a_main_loop_is_an_error(nb, tmp_path):
    prog = write(tmp_path, "plain.py", "x = 1\n")
    with pytest.raises(RuntimeError, match="ended without reaching glutMainLoop"):
        nb.run(prog)
