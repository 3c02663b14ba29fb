"""Selection and feedback (spec 5.2, 5.3): records, PyOpenGL's return forms, errors.
The Mesa scenes selection_hit_records and feedback_tokens_redrawn compare with Mesa."""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError


def _ctx():
    ctx = texgl.Context(32, 32)
    glMatrixMode(GL_PROJECTION)
    glOrtho(-1, 1, -1, 1, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    return ctx


def _err(call):
    with pytest.raises(GLError) as e:
        call()
    return e.value.err


def test_hit_records_carry_the_name_stack_and_depth_range():
    _ctx()
    buf = glSelectBuffer(32)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(7)
    glPushName(8)
    glBegin(GL_TRIANGLES)
    glVertex3f(-1, -1, 0.5)
    glVertex3f(0, -1, 0.5)
    glVertex3f(0, 0, 0.0)
    glEnd()
    assert glGetIntegerv(GL_NAME_STACK_DEPTH) == 2
    recs = glRenderMode(GL_RENDER)
    assert len(recs) == 1
    near, far, names = recs[0]
    assert names == [7, 8] and near == pytest.approx(0.25) and far == pytest.approx(0.5)
    assert buf[0] == 2 and buf[3:5].tolist() == [7, 8]        # the raw record, in place


def test_nothing_is_drawn_outside_render_mode():
    ctx = _ctx()
    glSelectBuffer(8)
    glRenderMode(GL_SELECT)
    glRectf(-1, -1, 1, 1)
    glRenderMode(GL_RENDER)
    assert not ctx.image()[..., :3].any()


def test_feedback_records_and_pass_through():
    _ctx()
    glFeedbackBuffer(64, GL_3D)
    glRenderMode(GL_FEEDBACK)
    glBegin(GL_POINTS)
    glVertex3f(0, 0, 0)
    glEnd()
    glPassThrough(3.5)
    recs = glRenderMode(GL_RENDER)
    assert recs[0][0] == GL_POINT_TOKEN
    assert [float(v) for v in recs[0][1].vertex] == [16.0, 16.0, 0.5]
    assert recs[1] == (GL_PASS_THROUGH_TOKEN, 3.5)


def test_overflow_raises_like_pyopengl_and_errors_change_nothing():
    _ctx()
    glSelectBuffer(3)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(1)
    glRectf(-1, -1, 1, 1)
    assert _err(lambda: glRenderMode(GL_RENDER)) == GL_STACK_OVERFLOW
    assert glGetIntegerv(GL_RENDER_MODE) == GL_RENDER
    assert _err(lambda: glRenderMode(GL_TRIANGLES)) == GL_INVALID_ENUM
    assert _err(lambda: glFeedbackBuffer(8, GL_RGBA)) == GL_INVALID_ENUM
    assert _err(lambda: glSelectBuffer(-1)) == GL_INVALID_VALUE


def test_name_stack_errors_and_modes():
    _ctx()
    fresh = texgl.Context(4, 4)
    assert _err(lambda: glRenderMode(GL_SELECT)) == GL_INVALID_OPERATION   # no buffer yet
    glSelectBuffer(16)
    glPushName(5)                               # ignored outside GL_SELECT
    assert glGetIntegerv(GL_NAME_STACK_DEPTH) == 0
    glRenderMode(GL_SELECT)
    assert _err(lambda: glPopName()) == GL_STACK_UNDERFLOW
    assert _err(lambda: glLoadName(3)) == GL_INVALID_OPERATION
    for i in range(64):
        glPushName(i)
    assert _err(lambda: glPushName(99)) == GL_STACK_OVERFLOW
    assert _err(lambda: glSelectBuffer(8)) == GL_INVALID_OPERATION
    glRenderMode(GL_RENDER)
    del fresh
