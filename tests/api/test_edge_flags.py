"""Edge flags (spec 2.6.2): in glPolygonMode GL_LINE an edge is drawn only when the
vertex that starts it is flagged boundary.  Independent triangles, quads and
polygons use the flags; strips and fans ignore them.  Mesa's image of the same
calls is the registry scene polygon_mode_edge_flags."""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403


def _frame(draw, listed=False):
    texgl.Context(32, 32)
    glMatrixMode(GL_PROJECTION)
    glOrtho(0, 32, 0, 32, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glClear(GL_COLOR_BUFFER_BIT)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    if listed:
        lst = glGenLists(1)
        glNewList(lst, GL_COMPILE)
        draw()
        glEndList()
        glCallList(lst)
    else:
        draw()
    px = np.frombuffer(glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    return px.reshape(32, 32, 4)[..., 0] > 0


def _square(flags, mode=GL_QUADS):
    def draw():
        glBegin(mode)
        for f, (x, y) in zip(flags, ((4.3, 4.2), (27.6, 4.4), (27.3, 27.1), (4.1, 27.6))):
            glEdgeFlag(f)
            glVertex2f(x, y)
        glEnd()
        glEdgeFlag(GL_TRUE)
    return draw


def test_non_boundary_vertices_drop_the_edges_they_start():
    full = _frame(_square([1, 1, 1, 1]))
    none = _frame(_square([0, 0, 0, 0]))
    half = _frame(_square([1, 0, 1, 0]))
    assert full.sum() > 80 and not none.any()
    assert 0 < half.sum() < full.sum()
    assert half[4, 10:20].all() and not half[10:20, 27].any()    # bottom kept, right dropped


def test_strips_and_fans_ignore_edge_flags_and_lists_keep_them():
    fan = _frame(_square([0, 0, 0, 0], GL_TRIANGLE_FAN))
    assert fan.sum() > 80
    assert np.array_equal(_frame(_square([1, 0, 1, 0]), listed=True), _frame(_square([1, 0, 1, 0])))


def test_edge_flag_array_and_current_flag():
    verts = np.array([[4.3, 4.2], [27.6, 4.4], [16.1, 27.1]], np.float32)

    def draw(flags=None, current=True):
        glEnableClientState(GL_VERTEX_ARRAY)
        glVertexPointer(2, GL_FLOAT, 0, verts)
        if flags is not None:
            glEnableClientState(GL_EDGE_FLAG_ARRAY)
            glEdgeFlagPointer(0, np.array(flags, np.uint8))
        glEdgeFlag(current)
        glDrawArrays(GL_TRIANGLES, 0, 3)
    assert not _frame(lambda: draw(current=False)).any()
    assert not _frame(lambda: draw([0, 0, 0])).any()
    assert _frame(lambda: draw([1, 0, 0]))[4, 10:20].all()
    assert glGetBooleanv(GL_EDGE_FLAG)
