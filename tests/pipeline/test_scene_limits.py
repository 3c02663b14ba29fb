"""A frame that reaches the deferred scene's size limit runs early and goes on (pipeline/scene.py).

Running early must not change the image: clears and pixel rectangles recorded
right after the implicit run belong to the new frame.
"""

from __future__ import annotations

import numpy as np

import texgl
from texgl import GL
from texgl.pipeline import scene as S


def _program():
    ctx = texgl.Context(32, 32)
    GL.glClearColor(0.8, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    for i in range(6):                          # many small primitives
        GL.glColor3f(0.1 * i, 0.5, 0.2)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glVertex3f(-0.9 + 0.3 * i, -0.9, 0.0)
        GL.glVertex3f(-0.7 + 0.3 * i, -0.9, 0.0)
        GL.glVertex3f(-0.8 + 0.3 * i, 0.2, 0.0)
        GL.glEnd()
    GL.glClear(GL.GL_DEPTH_BUFFER_BIT)          # depth only: the colours stay
    GL.glWindowPos2i(2, 20)
    GL.glDrawPixels(4, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, np.full((2, 4, 4), 200, np.uint8))
    GL.glWindowPos2i(8, 24)
    GL.glDrawPixels(3, 3, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    np.tile(np.array([10, 220, 30, 255], np.uint8), (3, 3, 1)))
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(0.2, 0.2, 0.9)
    GL.glVertex3f(0.1, 0.1, 0.5)
    GL.glVertex3f(0.9, 0.1, 0.5)
    GL.glVertex3f(0.5, 0.9, 0.5)
    GL.glEnd()
    return np.asarray(ctx.image())


def test_a_frame_cut_by_the_size_limit_draws_the_same_image(monkeypatch):
    whole = _program()
    for limit in (1, 2, 3, 5):
        monkeypatch.setattr(S, "MAX_PRIMITIVES", limit)
        assert np.array_equal(_program(), whole), f"differs with MAX_PRIMITIVES={limit}"
