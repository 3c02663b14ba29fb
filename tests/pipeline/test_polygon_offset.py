"""Polygon offset (spec 3.5.5) as softpipe computes it (draw_pipe_offset.c).

o = m * factor + units * r with m = max(|dz/dx|, |dz/dy|) from the window-space
triangle, r = 2 x softpipe's minimum resolvable difference (1e-7 for a depth
buffer of more than 16 bits, 2e-5 otherwise), added per vertex and clamped.
"""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403


def _depths(offset=None, mode=GL_FILL, cap=GL_POLYGON_OFFSET_FILL, depth=24, size=32):
    texgl.Context(size, size, depth=depth)
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glMatrixMode(GL_PROJECTION)
    glOrtho(-1, 1, -1, 1, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    if offset is not None:
        glEnable(cap)
        glPolygonOffset(*offset)
    glPolygonMode(GL_FRONT_AND_BACK, mode)
    glBegin(GL_TRIANGLES)
    # Window depth (1 - z) / 2 under this glOrtho: 0.5, 0.25, 0.5 at the corners.
    glVertex3f(-1, -1, 0.0)
    glVertex3f(1, -1, 0.5)
    glVertex3f(0, 1, 0.0)
    glEnd()
    return glReadPixels(0, 0, size, size, GL_DEPTH_COMPONENT, GL_FLOAT).reshape(size, size)


def test_factor_times_the_maximum_depth_slope():
    # Window depth goes from 0.5 to 0.25 over 32 pixels in x: |dz/dx| = 1/128.
    base = _depths()
    moved = _depths((4.0, 0.0))
    inside = base < 1
    assert np.allclose((moved - base)[inside], 4 / 128, atol=2e-7)


@pytest.mark.parametrize("depth,r", [(24, 2e-7), (16, 4e-5)])
def test_units_times_the_minimum_resolvable_difference(depth, r):
    base = _depths(depth=depth)
    moved = _depths((0.0, 1000.0), depth=depth)
    inside = base < 1
    assert np.allclose((moved - base)[inside], 1000 * r, atol=2 ** -depth * 2)


def test_offset_applies_per_polygon_mode_and_clamps():
    base = _depths(mode=GL_LINE)
    assert np.array_equal(_depths((4.0, 0.0), mode=GL_LINE), base)     # FILL offset only
    moved = _depths((4.0, 0.0), mode=GL_LINE, cap=GL_POLYGON_OFFSET_LINE)
    drawn = base < 1
    assert drawn.any() and np.allclose((moved - base)[drawn], 4 / 128, atol=2e-7)
    filled = _depths() < 1
    far = _depths((-1e6, 0.0))
    assert far[filled].max() == 0.0                                     # clamped at 0


def test_state_is_queryable_and_saved_with_the_polygon_bit():
    texgl.Context(4, 4)
    glPolygonOffset(2.5, -3.0)
    assert glGetFloatv(GL_POLYGON_OFFSET_FACTOR) == pytest.approx(2.5)
    assert glGetFloatv(GL_POLYGON_OFFSET_UNITS) == pytest.approx(-3.0)
    glPushAttrib(GL_POLYGON_BIT)
    glPolygonOffset(0, 0)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPopAttrib()
    assert glGetFloatv(GL_POLYGON_OFFSET_FACTOR) == pytest.approx(2.5)
    assert not glIsEnabled(GL_POLYGON_OFFSET_FILL)
