"""The raster position, glDrawPixels and glBitmap (spec 2.13, 3.6.4, 3.7): errors and state."""

import numpy as np
import pytest

import texgl
from texgl import GL
from texgl.errors import GLError


@pytest.fixture
def ctx():
    c = texgl.Context(16, 16)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(0, 16, 0, 16, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    return c


def test_raster_position_is_transformed_and_latches_the_colour(ctx):
    GL.glColor3f(1, 0, 0)
    GL.glTranslatef(1, 2, 0)
    GL.glRasterPos2f(3, 4)
    GL.glColor3f(0, 1, 0)
    assert GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)[:2].tolist() == [4.0, 6.0]
    assert GL.glGetFloatv(GL.GL_CURRENT_RASTER_COLOR).tolist() == [1, 0, 0, 1]
    assert GL.glGetBooleanv(GL.GL_CURRENT_RASTER_POSITION_VALID)
    GL.glRasterPos2f(100, 4)                  # clipped: invalid (spec 2.13)
    assert not GL.glGetBooleanv(GL.GL_CURRENT_RASTER_POSITION_VALID)
    GL.glWindowPos2i(5, 7)
    assert GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)[:2].tolist() == [5.0, 7.0]


def test_draw_pixels_writes_the_image(ctx):
    img = np.zeros((2, 3, 4), np.uint8)
    img[0, 0] = (255, 0, 0, 255)
    GL.glRasterPos2i(4, 5)
    GL.glDrawPixels(3, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    out = ctx.image()[::-1]                   # row 0 at the bottom, as GL counts
    assert out[5, 4].tolist() == [255, 0, 0, 255]
    assert out[5, 3].tolist() == [0, 0, 0, 0]


def test_bitmap_advances_even_when_empty(ctx):
    GL.glRasterPos2i(1, 1)
    GL.glBitmap(0, 0, 0, 0, 3.5, 2.0, None)
    assert GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)[:2].tolist() == [4.5, 3.0]


@pytest.mark.parametrize("call, args, code", [
    ("glDrawPixels", (-1, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, b""), GL.GL_INVALID_VALUE),
    ("glDrawPixels", (1, 1, GL.GL_TEXTURE_2D, GL.GL_UNSIGNED_BYTE, b"\0" * 4), GL.GL_INVALID_ENUM),
    ("glDrawPixels", (1, 1, GL.GL_RGBA, GL.GL_LINEAR, b"\0" * 4), GL.GL_INVALID_ENUM),
    ("glDrawPixels", (4, 4, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, b"\0" * 4), GL.GL_INVALID_OPERATION),
    ("glDrawPixels", (2, 2, GL.GL_COLOR_INDEX, GL.GL_UNSIGNED_BYTE, b"\0"), GL.GL_INVALID_OPERATION),
    ("glBitmap", (8, -1, 0, 0, 0, 0, b""), GL.GL_INVALID_VALUE),
    ("glBitmap", (8, 8, 0, 0, 0, 0, b"\0"), GL.GL_INVALID_OPERATION),
])
def test_bad_input_changes_nothing(ctx, call, args, code):
    GL.glRasterPos2i(2, 3)
    before = ctx.image().copy()
    with pytest.raises(GLError) as e:
        getattr(GL, call)(*args)
    assert e.value.err == code
    assert np.array_equal(ctx.image(), before)
    assert GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)[:2].tolist() == [2.0, 3.0]


def test_not_between_begin_and_end(ctx):
    texgl.config.ERROR_CHECKING = False
    try:
        GL.glBegin(GL.GL_POINTS)
        GL.glRasterPos2i(1, 1)
        GL.glEnd()
        assert GL.glGetError() == GL.GL_INVALID_OPERATION
    finally:
        texgl.config.ERROR_CHECKING = True
