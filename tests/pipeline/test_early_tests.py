"""Stencil and depth tests before texturing ("early" tests) change no pixel.

Spec 4.1: the alpha test is the only per-fragment operation before the
stencil and depth tests that depends on the shaded colour, and texturing
changes neither depth nor stencil; so with no alpha test, running stencil
and depth before texturing (and never texturing the fragments that fail)
must leave colour, depth and stencil buffers bit-for-bit the same.
"""

import numpy as np
import pytest

import texgl
from texgl import GL
from texgl.pipeline import fragment_ops


def _scene(func, n=300, seed=7, stencil=False):
    rng = np.random.default_rng(seed)
    ctx = texgl.Context(96, 80)
    GL.glClearColor(0.1, 0.2, 0.3, 1)
    GL.glClearDepth(0.8)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(func)
    if stencil:
        GL.glEnable(GL.GL_STENCIL_TEST)
        GL.glStencilFunc(GL.GL_LEQUAL, 2, 0xFF)
        GL.glStencilOp(GL.GL_INCR, GL.GL_INVERT, GL.GL_INCR_WRAP)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    tex = rng.integers(0, 256, (8, 8, 3), dtype=np.uint8)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 8, 8, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_2D)
    verts = rng.uniform(-1, 1, (3 * n, 3)).astype(np.float32)
    verts[:, 2] = np.round(verts[:, 2] * 4) / 4          # many equal depths: ties matter
    cols = rng.uniform(0, 1, (3 * n, 4)).astype(np.float32)
    tcs = rng.uniform(0, 1, (3 * n, 2)).astype(np.float32)
    for cap, setup in ((GL.GL_VERTEX_ARRAY, lambda: GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts)),
                       (GL.GL_COLOR_ARRAY, lambda: GL.glColorPointer(4, GL.GL_FLOAT, 0, cols)),
                       (GL.GL_TEXTURE_COORD_ARRAY, lambda: GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tcs))):
        setup()
        GL.glEnableClientState(cap)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3 * n)
    fb = ctx.framebuffer
    return ctx.image(), fb.depth.copy(), fb.stencil.copy()


@pytest.mark.parametrize("stencil", [False, True])
@pytest.mark.parametrize("func", [GL.GL_LESS, GL.GL_LEQUAL, GL.GL_GREATER, GL.GL_NOTEQUAL])
def test_early_tests_change_nothing(monkeypatch, func, stencil):
    early = _scene(func, stencil=stencil)
    monkeypatch.setattr(fragment_ops, "EARLY_TESTS", False)
    late = _scene(func, stencil=stencil)
    for a, b in zip(early, late):
        assert np.array_equal(a, b)


def test_alpha_test_keeps_the_tests_late():
    fb = texgl.Context(4, 4).framebuffer
    params = fragment_ops.FragmentOpsParams(depth_func=fragment_ops.CompareFunc.LESS,
                                            alpha_test=(fragment_ops.CompareFunc.GREATER, 0.5))
    ints = fragment_ops.fragment_ops_state(fb, params).ints
    assert ints[fragment_ops.L.S_EARLY] == 0
    params = fragment_ops.FragmentOpsParams(depth_func=fragment_ops.CompareFunc.LESS)
    assert fragment_ops.fragment_ops_state(fb, params).ints[fragment_ops.L.S_EARLY] == 1
