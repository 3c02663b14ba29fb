"""Derived draw state is rebuilt only when the GL state changed (texgl.state.versioned).

The draw path caches its parameters (texgl/state/draw.py) behind version
counters; the suite runs with ``texgl.config.CHECK_DERIVED_STATE`` on, so
every reuse is also checked against a fresh build.  These tests check that
the cache is really reused, that a missed change is caught, and that state
changes of every kind invalidate it.
"""

import numpy as np
import pytest

import texgl
from texgl import GL
import texgl.state.draw as SD
from texgl.state.versioned import Versioned


def _quad():
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)):
        GL.glTexCoord2f(x, y)
        GL.glVertex2f(x, y)
    GL.glEnd()


@pytest.fixture
def builds(monkeypatch):
    """Counts the builds of fresh parameters (with the reuse check off: it builds too)."""
    monkeypatch.setattr(texgl.config, "CHECK_DERIVED_STATE", False)
    calls = []
    real = SD._build_params

    def counting(ctx):
        calls.append(1)
        return real(ctx)

    monkeypatch.setattr(SD, "_build_params", counting)
    return calls


def test_unchanged_state_reuses_the_parameters(builds):
    texgl.Context(16, 16)
    _quad()
    _quad()
    GL.glTranslatef(0.1, 0.0, 0.0)          # matrices are per draw: no rebuild
    GL.glRotatef(10, 0, 0, 1)
    _quad()
    GL.glColor3f(0.5, 0.5, 0.5)             # a vertex attribute: no rebuild
    _quad()
    assert len(builds) == 1


@pytest.mark.parametrize("change", [
    lambda: GL.glEnable(GL.GL_BLEND),
    lambda: GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE),
    lambda: GL.glDisable(GL.GL_TEXTURE_2D),
    lambda: GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE),
    lambda: GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST),
    lambda: GL.glTexGeni(GL.GL_S, GL.GL_TEXTURE_GEN_MODE, GL.GL_OBJECT_LINEAR),
    lambda: GL.glTexGenfv(GL.GL_S, GL.GL_OBJECT_PLANE, (1, 2, 3, 4)),
    lambda: GL.glEnable(GL.GL_LIGHTING),
    lambda: GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.2, 0.3, 0.4, 1)),
    lambda: GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, (0.2, 0.3, 0.4, 1)),
    lambda: GL.glPolygonMode(GL.GL_FRONT, GL.GL_LINE),
    lambda: GL.glClipPlane(GL.GL_CLIP_PLANE0, (1, 0, 0, 0)),
    lambda: GL.glEnable(GL.GL_FOG),
    lambda: GL.glViewport(0, 0, 8, 8),
    lambda: GL.glScissor(1, 1, 4, 4),
    lambda: GL.glPointSize(3.0),
])
def test_a_state_change_rebuilds(builds, change):
    texgl.Context(16, 16)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 2, 2, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                    np.zeros((2, 2, 3), np.uint8))
    GL.glEnable(GL.GL_TEXTURE_2D)
    _quad()
    before = len(builds)
    change()
    _quad()
    assert len(builds) == before + 1


def test_a_texture_image_change_rebuilds(builds):
    texgl.Context(16, 16)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    img = np.zeros((2, 2, 3), np.uint8)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 2, 2, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
    _quad()
    before = len(builds)
    GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img[:1, :1])
    _quad()
    assert len(builds) == before + 1


def test_an_uncounted_change_is_caught():
    texgl.Context(16, 16)
    _quad()
    fr = texgl.gl._context.current().state.fragment
    fr.__dict__["blend"] = True            # bypasses the version counter
    assert texgl.config.CHECK_DERIVED_STATE
    with pytest.raises(AssertionError, match="not counted"):
        _quad()


def test_versioned_containers_count_in_place_changes():
    class S(Versioned):
        def __init__(self):
            self.flags = [False, False]
            self.table = {"a": 1}
            self.value = 1.0

    s = S()
    v = s.version
    s.flags[1] = True
    s.table["b"] = 2
    s.value = 1.0                           # the same value: no change
    assert s.version == v + 2
    s.value = 2.0
    assert s.version == v + 3
    import copy
    c = copy.deepcopy(s)                     # copies are plain containers, same values
    assert c.flags == [False, True] and c.table == {"a": 1, "b": 2}
