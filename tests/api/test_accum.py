"""The accumulation buffer (spec 4.2.4) with Mesa's signed 16-bit arithmetic
(pipeline/accumulation.py); the Mesa scenes accum_* compare whole images."""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError


def _ctx(accum=True):
    ctx = texgl.Context(8, 8, accum=accum)
    glClearColor(0.5, 0.25, 1.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    return ctx


def test_load_and_return_give_the_colour_back():
    ctx = _ctx()
    before = ctx.image()
    glAccum(GL_LOAD, 1.0)
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glAccum(GL_RETURN, 1.0)
    assert np.array_equal(ctx.image(), before)


def test_mesa_arithmetic_clear_accum_mult_add_return():
    ctx = _ctx()
    glClearAccum(0.1, 0.2, 0.3, 0.4)
    glClear(GL_ACCUM_BUFFER_BIT)
    acc = ctx.framebuffer.accum
    # FLOAT_TO_SHORT: ((int)(65535 x) - 1) / 2
    assert tuple(acc[0, 0]) == (3276, 6553, 9829, 13106)
    glAccum(GL_ACCUM, 0.5)                 # += (short)(c/255 * 0.5 * 32767)
    assert acc[0, 0, 0] == 3276 + int(np.float32(128 / 255) * np.float32(0.5 * 32767))
    glAccum(GL_MULT, 0.5)
    glAccum(GL_ADD, -0.1)
    r = int(np.trunc(np.float32(11499) * np.float32(0.5))) - 3276
    assert acc[0, 0, 0] == r
    glAccum(GL_RETURN, 2.0)
    want = int(np.rint(np.float32(r) * np.float32(2.0 / 32767) * 255))
    assert ctx.image()[0, 0, 0] == want


def test_return_honours_the_colour_mask_and_scissor():
    ctx = _ctx()
    glAccum(GL_LOAD, 0.0)                  # zeros
    glColorMask(True, False, True, True)
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 4, 8)
    glAccum(GL_RETURN, 1.0)
    img = ctx.image()
    assert tuple(img[0, 0]) == (0, 64, 0, 0)          # left half: red, blue, alpha zeroed
    assert tuple(img[0, 7]) == (128, 64, 255, 255)    # right half: outside the scissor box


def test_errors_change_nothing():
    _ctx(accum=False)
    with pytest.raises(GLError) as e:
        glAccum(GL_ACCUM, 1.0)
    assert e.value.err == GL_INVALID_OPERATION
    ctx = _ctx()
    with pytest.raises(GLError) as e:
        glAccum(GL_ADD + 100, 1.0)
    assert e.value.err == GL_INVALID_ENUM
    assert not ctx.framebuffer.accum.any()
    glClearAccum(2.0, -3.0, 0.5, float("nan"))
    assert np.allclose(glGetFloatv(GL_ACCUM_CLEAR_VALUE), (1.0, -1.0, 0.5, 0.0))
    glPushAttrib(GL_ACCUM_BUFFER_BIT)
    glClearAccum(0, 0, 0, 0)
    glPopAttrib()
    assert np.allclose(glGetFloatv(GL_ACCUM_CLEAR_VALUE), (1.0, -1.0, 0.5, 0.0))
    glBegin(GL_POINTS)
    glAccum(GL_LOAD, 1.0)
    with pytest.raises(GLError):
        glEnd()
    assert not ctx.framebuffer.accum.any()
    assert glGetIntegerv(GL_ACCUM_RED_BITS) == 16
