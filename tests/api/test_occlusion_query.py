"""Occlusion queries (spec 4.1.7, GL 1.5).

Expected counts and errors were measured with the same calls on Mesa 22.3
softpipe (OSMesa, 32x32): two overlapping 16x16 rectangles pass 448 samples
with GL_LESS (the overlap fails), a full-window quad behind them 576, a
colour- and depth-masked triangle 512; a second glBeginQuery, glEndQuery
without a query, a result asked of an active or never-begun query are
GL_INVALID_OPERATION; a wrong target or pname GL_INVALID_ENUM.
"""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError


@pytest.fixture(autouse=True)
def ctx():
    return texgl.Context(32, 32)


def _err(call):
    with pytest.raises(GLError) as e:
        call()
    return e.value.err


def _result(q):
    return int(glGetQueryObjectuiv(q, GL_QUERY_RESULT))


def test_samples_passed_counts_what_passes_every_test():
    q = int(glGenQueries(1)[0])
    glEnable(GL_DEPTH_TEST)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    assert not glIsQuery(q)
    glBeginQuery(GL_SAMPLES_PASSED, q)
    assert glIsQuery(q)
    assert glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY) == q
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glRectf(-1, -1, 0, 0)
    glEndQuery(GL_SAMPLES_PASSED)
    assert glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY) == 0
    assert glGetQueryObjectuiv(q, GL_QUERY_RESULT_AVAILABLE) == 1
    assert _result(q) == 448
    assert int(glGetQueryObjectiv(q, GL_QUERY_RESULT)) == 448
    glBeginQuery(GL_SAMPLES_PASSED, q)            # restarts at 0
    glBegin(GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glVertex3f(x, y, 0.9)
    glEnd()
    glEndQuery(GL_SAMPLES_PASSED)
    assert _result(q) == 576
    glBeginQuery(GL_SAMPLES_PASSED, q)
    glDepthMask(GL_FALSE)
    glColorMask(0, 0, 0, 0)
    glBegin(GL_TRIANGLES)
    for x, y in ((-1, -1), (1, -1), (0, 1)):
        glVertex3f(x, y, -0.5)
    glEnd()
    glEndQuery(GL_SAMPLES_PASSED)
    assert _result(q) == 512


def test_draws_outside_the_query_and_pixel_rectangles():
    a, b = (int(x) for x in glGenQueries(2))
    glRectf(-1, -1, 1, 1)                         # not counted
    glBeginQuery(GL_SAMPLES_PASSED, a)
    glWindowPos2i(0, 0)
    glDrawPixels(4, 2, GL_RGBA, GL_UNSIGNED_BYTE, bytes(32))
    glEndQuery(GL_SAMPLES_PASSED)
    glRectf(-1, -1, 1, 1)                         # not counted either
    glBeginQuery(GL_SAMPLES_PASSED, b)            # a second query in the same frame
    glRectf(-1, -1, 0, 1)
    glEndQuery(GL_SAMPLES_PASSED)
    assert _result(a) == 8 and _result(b) == 512
    assert _result(a) == 8                        # asking again gives the same


def test_many_queries_in_one_frame():
    names = [int(x) for x in glGenQueries(40)]
    for i, q in enumerate(names):
        glBeginQuery(GL_SAMPLES_PASSED, q)
        glScissor(0, 0, i + 1, 1)
        glEnable(GL_SCISSOR_TEST)
        glRectf(-1, -1, 1, 1)
        glEndQuery(GL_SAMPLES_PASSED)
    assert [_result(q) for q in names] == [min(i, 32) for i in range(1, 41)]


def test_query_errors_change_nothing():
    q = int(glGenQueries(1)[0])
    assert _err(lambda: glGetQueryObjectuiv(q, GL_QUERY_RESULT)) == GL_INVALID_OPERATION
    assert _err(lambda: glBeginQuery(GL_TEXTURE_2D, q)) == GL_INVALID_ENUM
    assert _err(lambda: glBeginQuery(GL_SAMPLES_PASSED, 0)) == GL_INVALID_OPERATION
    assert _err(lambda: glEndQuery(GL_SAMPLES_PASSED)) == GL_INVALID_OPERATION
    glBeginQuery(GL_SAMPLES_PASSED, q)
    assert _err(lambda: glBeginQuery(GL_SAMPLES_PASSED, q)) == GL_INVALID_OPERATION
    assert _err(lambda: glGetQueryObjectuiv(q, GL_QUERY_RESULT)) == GL_INVALID_OPERATION
    glRectf(-1, -1, 1, 1)
    glEndQuery(GL_SAMPLES_PASSED)
    assert _err(lambda: glGetQueryObjectuiv(q, GL_TEXTURE_2D)) == GL_INVALID_ENUM
    assert _err(lambda: glGetQueryiv(GL_SAMPLES_PASSED, GL_TEXTURE_2D)) == GL_INVALID_ENUM
    assert _err(lambda: glGetQueryObjectuiv(99, GL_QUERY_RESULT)) == GL_INVALID_OPERATION
    assert _err(lambda: glGenQueries(-1)) == GL_INVALID_VALUE
    assert _result(q) == 1024
    assert glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS) == 64
    with pytest.raises(TypeError, match="glBeginQuery"):
        glBeginQuery(GL_SAMPLES_PASSED, "one")


def test_a_name_not_generated_is_made_by_begin_and_deleted_queries_end():
    glBeginQuery(GL_SAMPLES_PASSED, 77)
    glRectf(-1, -1, 1, 1)
    glDeleteQueries(1, [77])                      # deleting the active query ends it
    assert glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY) == 0
    assert not glIsQuery(77)
    glBeginQuery(GL_SAMPLES_PASSED, 78)           # a new query can begin
    glEndQuery(GL_SAMPLES_PASSED)
    assert _result(78) == 0


def test_counting_does_not_change_the_image():
    def frame(query):
        texgl.Context(16, 16)
        glClearColor(0.2, 0.3, 0.4, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        if query:
            glBeginQuery(GL_SAMPLES_PASSED, 1)
        glColor3f(1, 0.5, 0)
        glRectf(-0.7, -0.4, 0.6, 0.9)
        if query:
            glEndQuery(GL_SAMPLES_PASSED)
        return np.frombuffer(glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    assert np.array_equal(frame(True), frame(False))


def test_counts_add_up_over_parallel_lanes():
    # 256 x 256 is above the scene's serial threshold: tiles run on every thread,
    # each lane with its own counters.
    texgl.Context(256, 256)
    glBeginQuery(GL_SAMPLES_PASSED, 5)
    glRectf(-1, -1, 1, 1)
    glRectf(-1, -1, 0, 0)
    glEndQuery(GL_SAMPLES_PASSED)
    assert _result(5) == 256 * 256 + 128 * 128
