"""Depth textures and shadow comparisons (ARB_depth_texture, ARB_shadow; GL 1.4
section 3.8.14): with COMPARE_R_TO_TEXTURE the texel is 1 where
clamp(r/q, 0, 1) FUNC D, else 0, then DEPTH_TEXTURE_MODE spreads it as
LUMINANCE (v, v, v, 1), INTENSITY (v, v, v, v) or ALPHA (0, 0, 0, v)."""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403

FUNCS = {"NEVER": lambda r, d: False, "LESS": lambda r, d: r < d, "EQUAL": lambda r, d: r == d,
         "LEQUAL": lambda r, d: r <= d, "GREATER": lambda r, d: r > d,
         "NOTEQUAL": lambda r, d: r != d, "GEQUAL": lambda r, d: r >= d,
         "ALWAYS": lambda r, d: True}


def _texel(depth, r, q=1.0, func=None, mode=GL_LUMINANCE):
    ctx = texgl.Context(4, 4)
    glClearColor(0.2, 0.2, 0.2, 0.2)
    glClear(GL_COLOR_BUFFER_BIT)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 1, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                 np.array([depth], np.float32))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, mode)
    if func is not None:
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, getattr(texgl.GL, "GL_" + func))
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glColor4f(0.4, 0.4, 0.4, 0.4)
    glBegin(GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glTexCoord4f(0.5 * q, 0.5 * q, r * q, q)
        glVertex2f(x, y)
    glEnd()
    return tuple(int(c) for c in ctx.image()[1, 1])


@pytest.mark.parametrize("func", list(FUNCS))
@pytest.mark.parametrize("r", [0.25, 0.5, 0.75])
def test_each_compare_function(func, r):
    want = 255 if FUNCS[func](np.float32(r), np.float32(0.5)) else 0
    assert _texel(0.5, r, func=func)[:3] == (want,) * 3


def test_r_is_divided_by_q_and_clamped():
    assert _texel(0.5, 0.4, q=2.0, func="LEQUAL")[0] == 255      # r/q = 0.4
    assert _texel(1.0, 1.7, func="LEQUAL")[0] == 255             # clamped to 1 <= 1
    assert _texel(0.0, -0.5, func="GEQUAL")[0] == 255            # clamped to 0 >= 0


def test_depth_texture_modes_with_and_without_comparison():
    # REPLACE: LUMINANCE and INTENSITY replace the colour; LUMINANCE keeps the
    # fragment's alpha (102), INTENSITY replaces it; ALPHA keeps the colour.
    assert _texel(0.5, 0.0, mode=GL_LUMINANCE) == (128, 128, 128, 102)
    assert _texel(0.5, 0.0, mode=GL_INTENSITY) == (128, 128, 128, 128)
    assert _texel(0.5, 0.0, mode=GL_ALPHA) == (102, 102, 102, 128)
    assert _texel(0.5, 0.25, func="LEQUAL", mode=GL_INTENSITY) == (255,) * 4
    assert _texel(0.5, 0.75, func="LEQUAL", mode=GL_ALPHA) == (102, 102, 102, 0)
