"""glPixelTransfer and glPixelMap (spec 3.6.5); the Mesa scene
pixel_transfer_scale_bias_maps compares the colour paths with softpipe."""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError


def _ctx():
    ctx = texgl.Context(8, 8)
    glMatrixMode(GL_PROJECTION)
    glOrtho(0, 8, 0, 8, -1, 1)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    return ctx


def test_scale_and_bias_apply_to_draws_reads_and_textures():
    ctx = _ctx()
    glPixelTransferf(GL_RED_SCALE, 0.5)
    glPixelTransferf(GL_GREEN_BIAS, 0.25)
    glRasterPos2i(0, 0)
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes([200, 100, 50, 255]))
    glPixelTransferf(GL_RED_SCALE, 1.0)
    glPixelTransferf(GL_GREEN_BIAS, 0.0)
    assert tuple(ctx.image()[::-1][0, 0]) == (100, 164, 50, 255)
    glPixelTransferf(GL_BLUE_SCALE, 2.0)
    got = np.frombuffer(bytes(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE)), np.uint8)
    assert got.tolist() == [100, 164, 100, 255]
    glPixelTransferf(GL_BLUE_SCALE, 1.0)


def test_depth_and_stencil_transfer():
    ctx = _ctx()
    glPixelTransferf(GL_DEPTH_SCALE, 0.5)
    glPixelTransferf(GL_DEPTH_BIAS, 0.25)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glRasterPos2i(0, 0)
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, np.array([1.0], np.float32))
    glPixelTransferf(GL_DEPTH_SCALE, 1.0)
    glPixelTransferf(GL_DEPTH_BIAS, 0.0)
    z = glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT)
    assert float(np.asarray(z).reshape(-1)[0]) == pytest.approx(0.75, abs=1e-6)
    glPixelTransferi(GL_INDEX_SHIFT, 1)
    glPixelTransferi(GL_INDEX_OFFSET, 3)
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, bytes([5]))
    glFinish()
    assert ctx.framebuffer.stencil[0, 0] == 13                    # (5 << 1) + 3


def test_colour_maps_and_queries():
    ctx = _ctx()
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, (0.25, 0.75))
    assert glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE) == 2
    assert np.allclose(glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R), (0.25, 0.75))
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE)
    assert glGetBooleanv(GL_MAP_COLOR)
    glRasterPos2i(0, 0)
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes([255, 0, 0, 255]))
    assert ctx.image()[::-1][0, 0, 0] == 191                       # red 1.0 -> entry 1
    glPushAttrib(GL_PIXEL_MODE_BIT)
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE)
    glPopAttrib()
    assert glGetBooleanv(GL_MAP_COLOR)


def test_bad_calls_are_gl_errors():
    _ctx()
    for call, err in ((lambda: glPixelTransferf(GL_LINE_WIDTH, 1.0), GL_INVALID_ENUM),
                      (lambda: glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, (1, 2, 3)), GL_INVALID_VALUE),
                      (lambda: glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, ()), GL_INVALID_VALUE),
                      (lambda: glPixelMapfv(GL_RGBA, 1, (1,)), GL_INVALID_ENUM)):
        with pytest.raises(GLError) as e:
            call()
        assert e.value.err == err
    assert glGetIntegerv(GL_PIXEL_MAP_I_TO_I_SIZE) == 1
