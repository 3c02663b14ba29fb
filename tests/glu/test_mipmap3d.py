"""gluBuild3DMipmaps / gluBuild3DMipmapLevels (GLU 1.3; Mesa scene glu_build_3d_mipmaps)."""

import numpy as np

import texgl
from texgl.GL import *  # noqa: F403
from texgl.GLU import *  # noqa: F403
from texgl.GLU import GLU_INVALID_ENUM, GLU_INVALID_VALUE
from texgl.glu.mipmap3d import build_3d_levels


def test_levels_halve_by_2x2x2_means_truncated():
    img = np.arange(2 * 2 * 2 * 1, dtype=np.uint8).reshape(2, 2, 2, 1) * 10 + 1
    levels = build_3d_levels(img, (2, 2, 2))
    assert len(levels) == 2
    assert levels[1].reshape(-1)[0] == int(np.mean(img))          # (1 + ... + 71) / 8 = 36


def test_every_level_is_uploaded_down_to_1x1x1():
    texgl.Context(4, 4)
    glBindTexture(GL_TEXTURE_3D, glGenTextures(1))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    img = np.full((4, 8, 16, 3), 200, np.uint8)
    assert gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGB, 16, 8, 4, GL_RGB, GL_UNSIGNED_BYTE, img) == 0
    sizes = [tuple(int(glGetTexLevelParameteriv(GL_TEXTURE_3D, lv, p))
                   for p in (GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_DEPTH))
             for lv in range(6)]
    assert sizes == [(16, 8, 4), (8, 4, 2), (4, 2, 1), (2, 1, 1), (1, 1, 1), (0, 0, 0)]
    got = glGetTexImage(GL_TEXTURE_3D, 4, GL_RGB, GL_UNSIGNED_BYTE)
    raw = got if isinstance(got, bytes) else np.asarray(got, np.uint8).tobytes()
    assert raw == bytes([200, 200, 200])


def test_levels_variant_and_errors():
    texgl.Context(4, 4)
    glBindTexture(GL_TEXTURE_3D, glGenTextures(1))
    img = np.zeros((4, 4, 4, 4), np.uint8)
    assert gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE,
                                  0, 1, 2, img) == 0
    assert int(glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_WIDTH)) == 0
    assert int(glGetTexLevelParameteriv(GL_TEXTURE_3D, 2, GL_TEXTURE_WIDTH)) == 1
    assert gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE,
                             img) == GLU_INVALID_VALUE
    assert gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_RGBA, GL_DOUBLE,
                             img) == GLU_INVALID_ENUM
    assert gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE,
                                  0, 2, 1, img) == GLU_INVALID_VALUE
