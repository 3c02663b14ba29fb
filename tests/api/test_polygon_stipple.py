"""glPolygonStipple (spec 3.5.2): the pattern in window coordinates, its unpacking and state."""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError


def _mask():
    y, x = np.mgrid[0:32, 0:32]
    return (((x + 3 * y) % 5) == 0).astype(np.uint8)


def test_a_filled_polygon_keeps_the_pixels_whose_pattern_bit_is_set():
    ctx = texgl.Context(64, 48)
    glEnable(GL_POLYGON_STIPPLE)
    glPolygonStipple(np.packbits(_mask(), axis=1).tobytes())
    glRectf(-1, -1, 1, 1)
    drawn = ctx.image()[::-1, :, 0] > 0                     # bottom row first
    y, x = np.mgrid[0:48, 0:64]
    assert np.array_equal(drawn, _mask()[y % 32, x % 32].astype(bool))


def test_lsb_first_unpacking_and_the_query_round_trip():
    texgl.Context(4, 4)
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE)
    glPolygonStipple(np.packbits(_mask(), axis=1, bitorder="little").tobytes())
    got = np.asarray(glGetPolygonStipple(), np.uint8).reshape(32, 4)
    assert np.array_equal(np.unpackbits(got, axis=1), _mask())     # packed MSB first


def test_short_data_is_an_error_and_the_stipple_bit_saves_the_pattern():
    texgl.Context(4, 4)
    before = bytes(np.asarray(glGetPolygonStipple(), np.uint8))
    with pytest.raises(GLError) as e:
        glPolygonStipple(bytes(10))
    assert e.value.err == GL_INVALID_OPERATION
    assert bytes(np.asarray(glGetPolygonStipple(), np.uint8)) == before
    glPushAttrib(GL_POLYGON_STIPPLE_BIT)
    glPolygonStipple(bytes(128))
    glPopAttrib()
    assert bytes(np.asarray(glGetPolygonStipple(), np.uint8)) == before
    glPushAttrib(GL_ENABLE_BIT)
    glEnable(GL_POLYGON_STIPPLE)
    glPopAttrib()
    assert not glIsEnabled(GL_POLYGON_STIPPLE)
