"""GL 1.4 point parameters and ARB_point_sprite (spec 3.3); the Mesa scenes
point_sprites and point_size_attenuation compare images."""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError


def test_attenuated_size_formula():
    # size / sqrt(a + b d + c d^2), d = |z_eye|, clamped to [min, max].
    ctx = texgl.Context(64, 64)
    glMatrixMode(GL_PROJECTION)
    glOrtho(-32, 32, -32, 32, 0, 100)
    glPointSize(20.0)
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.0, 1.0 / 16.0))
    glBegin(GL_POINTS)
    glVertex3f(0.5, 0.5, -8.0)                 # 20 / sqrt(64 / 16) = 10 pixels
    glEnd()
    covered = (ctx.image()[..., 0] > 0).sum()
    assert covered == 100
    glClear(GL_COLOR_BUFFER_BIT)
    glPointParameterf(GL_POINT_SIZE_MAX, 4.0)
    glBegin(GL_POINTS)
    glVertex3f(0.5, 0.5, -8.0)
    glEnd()
    assert (ctx.image()[..., 0] > 0).sum() == 16


def test_sprite_coordinates_run_across_the_square():
    ctx = texgl.Context(32, 32)
    glMatrixMode(GL_PROJECTION)
    glOrtho(0, 32, 0, 32, -1, 1)
    img = np.zeros((2, 2, 3), np.uint8)
    img[1, :, 0] = 255                         # the t >= 1/2 row red
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_POINT_SPRITE)
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE)
    glPointSize(8.0)
    for origin, red_on_top in ((GL_UPPER_LEFT, False), (GL_LOWER_LEFT, True)):
        glClear(GL_COLOR_BUFFER_BIT)
        glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, origin)
        glBegin(GL_POINTS)
        glVertex2f(16, 16)
        glEnd()
        red = ctx.image()[::-1][..., 0] > 0       # bottom row first
        rows = np.nonzero(red.any(axis=1))[0]
        assert len(rows) == 4
        assert (rows.min() >= 16) == red_on_top


def test_state_errors_and_queries():
    texgl.Context(4, 4)
    with pytest.raises(GLError) as e:
        glPointParameterf(GL_POINT_SIZE_MIN, -1.0)
    assert e.value.err == GL_INVALID_VALUE
    with pytest.raises(GLError) as e:
        glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_RGBA)
    assert e.value.err == GL_INVALID_VALUE
    with pytest.raises(GLError) as e:
        glPointParameterf(GL_LINE_WIDTH, 1.0)
    assert e.value.err == GL_INVALID_ENUM
    with pytest.raises(GLError) as e:
        glTexEnvi(GL_POINT_SPRITE, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    assert e.value.err == GL_INVALID_ENUM
    assert glGetFloatv(GL_POINT_SIZE_MIN) == 0.0
    assert np.allclose(glGetFloatv(GL_POINT_DISTANCE_ATTENUATION), (1, 0, 0))
    assert glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN) == GL_UPPER_LEFT
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE)
    assert glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE) == GL_TRUE
    glPushAttrib(GL_POINT_BIT)
    glEnable(GL_POINT_SPRITE)
    glPointParameterf(GL_POINT_SIZE_MAX, 9.0)
    glPopAttrib()
    assert not glIsEnabled(GL_POINT_SPRITE) and glGetFloatv(GL_POINT_SIZE_MAX) == 255.0
    with pytest.warns(RuntimeWarning, match="fade"):
        glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 4.0)
