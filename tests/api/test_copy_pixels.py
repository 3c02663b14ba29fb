"""glCopyPixels (spec 4.3.3): colour and depth through fragments, stencil under its mask."""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError


def _ctx(**kw):
    ctx = texgl.Context(16, 16, **kw)
    glMatrixMode(GL_PROJECTION)
    glOrtho(0, 16, 0, 16, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    return ctx


def test_colour_copies_exactly_one_to_one():
    ctx = _ctx()
    rng = np.random.default_rng(1)
    img = rng.integers(0, 256, (8, 8, 4), dtype=np.uint8)
    glRasterPos2i(0, 0)
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img)
    glRasterPos2i(8, 8)
    glCopyPixels(0, 0, 8, 8, GL_COLOR)
    out = ctx.image()[::-1]
    assert np.array_equal(out[8:16, 8:16], out[0:8, 0:8])
    assert np.array_equal(out[0:8, 0:8], img)


def test_stencil_copies_under_the_write_mask():
    ctx = _ctx()
    glClearStencil(0x0F)
    glClear(GL_STENCIL_BUFFER_BIT)
    glFinish()                               # the clear runs before the buffer is poked
    ctx.framebuffer.stencil[0:4, 0:4] = 0xF0
    glStencilMask(0x3C)
    glRasterPos2i(8, 0)
    glCopyPixels(0, 0, 4, 4, GL_STENCIL)
    assert ctx.framebuffer.stencil[0, 8] == (0xF0 & 0x3C) | (0x0F & ~0x3C & 0xFF)
    assert ctx.framebuffer.stencil[0, 12] == 0x0F


@pytest.mark.parametrize("args,err", [
    ((0, 0, 4, 4, GL_RGBA), GL_INVALID_ENUM),
    ((0, 0, -1, 4, GL_COLOR), GL_INVALID_VALUE),
])
def test_bad_arguments_are_gl_errors(args, err):
    _ctx()
    with pytest.raises(GLError) as e:
        glCopyPixels(*args)
    assert e.value.err == err


def test_no_depth_buffer_and_an_invalid_raster_position():
    ctx = _ctx(depth=False)
    with pytest.raises(GLError) as e:
        glCopyPixels(0, 0, 4, 4, GL_DEPTH)
    assert e.value.err == GL_INVALID_OPERATION
    glClearColor(1, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glRasterPos2f(100, 100)                 # outside the view volume: invalid
    glCopyPixels(0, 0, 16, 16, GL_COLOR)
    assert (ctx.image()[..., 0] == 255).all()


def test_draw_pixels_stencil_index_and_bitmap_indices():
    ctx = _ctx()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glRasterPos2i(2, 2)
    glDrawPixels(3, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, bytes([1, 2, 3, 4, 5, 6]))
    glRasterPos2i(0, 6)
    glDrawPixels(8, 1, GL_STENCIL_INDEX, GL_BITMAP, bytes([0b10100000]))
    glFinish()
    st = ctx.framebuffer.stencil
    assert st[2:4, 2:5].tolist() == [[1, 2, 3], [4, 5, 6]]
    assert st[6, :8].tolist() == [1, 0, 1, 0, 0, 0, 0, 0]
