"""Line stipple (spec 3.4.2): fragment i of a line is drawn when bit
floor(s / r) mod 16 of the pattern is set, s counting pixels from the start of
the primitive (every segment of GL_LINES, the whole of a strip or loop)."""

import warnings

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403


def _row(factor, pattern, segments, mode=GL_LINES, width=64):
    ctx = texgl.Context(width, 8)
    glMatrixMode(GL_PROJECTION)
    glOrtho(0, width, 0, 8, -1, 1)
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(factor, pattern)
    glBegin(mode)
    for x in segments:
        glVertex2f(x, 4.5)
    glEnd()
    return ctx.image()[3, :, 0] > 0


def _expected(factor, pattern, n, start=0):
    return np.array([(pattern >> (((start + i) // factor) % 16)) & 1 for i in range(n)], bool)


@pytest.mark.parametrize("factor,pattern", [(1, 0x0F0F), (2, 0x1C47), (3, 0xAAAA), (1, 0x8001)])
def test_pixel_i_takes_bit_i_over_factor_of_the_pattern(factor, pattern):
    got = _row(factor, pattern, (0.5, 60.5))
    assert np.array_equal(got[:60], _expected(factor, pattern, 60))
    assert not got[60:].any()


def test_lines_restart_the_pattern_a_strip_carries_it_on():
    lines = _row(1, 0x00FF, (0.5, 20.5, 20.5, 40.5))
    assert np.array_equal(lines[20:40], _expected(1, 0x00FF, 20))       # restarted
    strip = _row(1, 0x00FF, (0.5, 20.5, 40.5), mode=GL_LINE_STRIP)
    assert np.array_equal(strip[:40], _expected(1, 0x00FF, 40))         # carried on


def test_stipple_state_clamps_queries_and_attribute_stack():
    texgl.Context(4, 4)
    assert glGetIntegerv(GL_LINE_STIPPLE_PATTERN) == 0xFFFF
    assert glGetIntegerv(GL_LINE_STIPPLE_REPEAT) == 1
    glLineStipple(1000, 0x12345)
    assert glGetIntegerv(GL_LINE_STIPPLE_REPEAT) == 256
    assert glGetIntegerv(GL_LINE_STIPPLE_PATTERN) == 0x2345
    glPushAttrib(GL_LINE_BIT)
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(3, 0x00FF)
    glPopAttrib()
    assert not glIsEnabled(GL_LINE_STIPPLE)
    assert glGetIntegerv(GL_LINE_STIPPLE_REPEAT) == 256


def test_disabled_stipple_draws_solid_and_polygon_edges_warn():
    ctx = texgl.Context(16, 16)
    glLineStipple(1, 0x0101)
    glBegin(GL_LINES)
    glVertex2f(-1, 0.1)
    glVertex2f(1, 0.1)
    glEnd()
    assert (ctx.image()[..., 0] > 0).sum() == 16
    glEnable(GL_LINE_STIPPLE)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    with pytest.warns(RuntimeWarning, match="GL_LINE mode"):
        glRectf(-0.5, -0.5, 0.5, 0.5)
