"""Antialiased points and lines (spec 3.3.2, 3.4.3) as Mesa's softpipe draws them.

softpipe's draw module turns a smooth line into a quad half a pixel longer at
each end and ``hw`` to each side (hw = 1 for widths up to 1, else width/2 +
0.5), and its fragment shader multiplies alpha by
``sat(hw - |s|) * min(sat(hl - |u|), 2 hl - 1)``, s and u the distances across
and along from the midpoint, hl = length/2 + 0.5 (draw_pipe_aaline.c).  A
smooth point is a square of half-size r (1 up to size 2, else size/2) whose
fragments outside the inscribed circle are killed; Mesa 22.3 leaves the
others' alpha as it is (measured on softpipe and llvmpipe alike).
"""

import warnings

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403


def _ortho(w, h):
    c = texgl.Context(w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, w, 0, h, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    return c


def _red(w, h):
    px = np.frombuffer(glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    return px.reshape(h, w, 4)[..., 0].astype(int)


def _line_coverage(a, b, width, x, y):
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = b - a
    length = np.hypot(*d)
    c = d / length
    p = np.array([-c[1], c[0]])
    m = (a + b) / 2
    q = np.array([x + 0.5, y + 0.5]) - m
    hw = 1.0 if width <= 1 else width / 2 + 0.5
    hl = length / 2 + 0.5
    if abs(q @ c) > hl or abs(q @ p) > hw:
        return 0.0                         # outside the quad: no fragment
    return np.clip(hw - abs(q @ p), 0, 1) * min(np.clip(hl - abs(q @ c), 0, 1), 2 * hl - 1)


@pytest.mark.parametrize("a, b, width", [((4.3, 5.2), (40.6, 21.7), 1.0),
                                         ((6.1, 30.4), (30.2, 3.3), 2.5),
                                         ((20.5, 4.0), (20.5, 28.0), 4.0),
                                         ((10.2, 10.7), (10.9, 11.1), 1.0)])
def test_smooth_line_coverage_is_drawaaline_formula(a, b, width):
    _ortho(48, 32)
    glEnable(GL_LINE_SMOOTH)
    glLineWidth(width)
    glColor3f(1, 1, 1)
    glBegin(GL_LINES)
    glVertex2f(*a)
    glVertex2f(*b)
    glEnd()
    red = _red(48, 32)
    want = np.array([[_line_coverage(a, b, width, x, y) for x in range(48)] for y in range(32)])
    assert np.abs(red - np.rint(want * 255)).max() <= 1
    assert red.max() > 0


@pytest.mark.parametrize("size, centre", [(1.0, (8.3, 8.6)), (2.0, (8.4, 8.45)),
                                          (5.5, (16.2, 12.7)), (10.0, (15.0, 15.0))])
def test_smooth_points_are_round_and_keep_their_alpha(size, centre):
    _ortho(32, 32)
    glEnable(GL_POINT_SMOOTH)
    glPointSize(size)
    glColor4f(1, 1, 1, 0.6)
    glBegin(GL_POINTS)
    glVertex2f(*centre)
    glEnd()
    red = _red(32, 32)
    r = 1.0 if size <= 2 else size / 2
    y, x = np.mgrid[0:32, 0:32]
    inside = (x + 0.5 - centre[0]) ** 2 + (y + 0.5 - centre[1]) ** 2 <= r * r
    assert set(np.unique(red[inside])) == {153}          # 0.6 x 255, no fading
    assert not red[~inside].any()


def test_smooth_lines_in_perspective_match_softpipe():
    # Softpipe's values for this line (probe of 2026-12-18): the AA coordinates are
    # interpolated with 1/w over Mesa's two triangles, so their diagonal shows.
    texgl.Context(96, 64)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1.5, 1.5, -1.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glEnable(GL_LINE_SMOOTH)
    glColor3f(1, 1, 1)
    glBegin(GL_LINES)
    glVertex3f(-2.0, -1.0, -2.5)
    glVertex3f(3.0, 0.5, -12.0)
    glEnd()
    red = _red(96, 64)
    assert red[20, 23:28].tolist() == [17, 87, 204, 173, 64]
    assert red[21, 25:30].tolist() == [5, 72, 176, 226, 113]


def test_sprites_are_not_smoothed_and_polygon_edges_warn():
    _ortho(16, 16)
    glEnable(GL_POINT_SMOOTH)
    glEnable(GL_POINT_SPRITE)
    glPointSize(6)
    glColor3f(1, 1, 1)
    glBegin(GL_POINTS)
    glVertex2f(8, 8)
    glEnd()
    assert (_red(16, 16) == 255).sum() == 36           # a square sprite
    glDisable(GL_POINT_SPRITE)
    glEnable(GL_LINE_SMOOTH)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    with pytest.warns(RuntimeWarning, match="glPolygonMode"):
        glRectf(2, 2, 12, 12)
        glFinish()


def test_smoothing_changes_nothing_else():
    def frame(smooth):
        _ortho(32, 32)
        if smooth:
            glEnable(GL_LINE_SMOOTH)
            glEnable(GL_POINT_SMOOTH)
        glColor3f(0.2, 0.9, 0.4)
        glRectf(3, 3, 20, 25)                          # polygons are never smoothed
        return _red(32, 32) + 0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.array_equal(frame(True), frame(False))
