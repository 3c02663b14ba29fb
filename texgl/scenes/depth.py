"""Depth buffer: every depth function, glDepthRange, glDepthMask, glClearDepth
and interpenetrating geometry in perspective (spec 4.1.6)."""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import checker, make_texture, ortho


def _slanted_quad(GL, x0, y0, x1, y1, z00, z10, z11, z01, color):
    """Quad as two triangles with per-corner depth (ortho: z_ndc = -z)."""
    corners = ((x0, y0, z00), (x1, y0, z10), (x1, y1, z11), (x0, y1, z01))
    GL.glColor4f(*color)
    GL.glBegin(GL.GL_TRIANGLES)
    for k in (0, 1, 2, 0, 2, 3):
        GL.glVertex3f(*corners[k])
    GL.glEnd()


@scene(128, 64, tags=("depth", "depth_func"))
def depth_funcs(GL, GLU):
    """All eight glDepthFunc values: per cell a ramp A, then A again and a crossing ramp B under the function."""
    ortho(GL, 128, 64)
    GL.glClearColor(0.05, 0.05, 0.05, 1.0)
    GL.glClearDepth(1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    funcs = (GL.GL_NEVER, GL.GL_LESS, GL.GL_EQUAL, GL.GL_LEQUAL,
             GL.GL_GREATER, GL.GL_NOTEQUAL, GL.GL_GEQUAL, GL.GL_ALWAYS)
    for i, func in enumerate(funcs):
        x0, y0 = 32 * (i % 4) + 2, 32 * (i // 4) + 2
        x1, y1 = x0 + 28, y0 + 28
        GL.glDepthFunc(GL.GL_LESS)
        _slanted_quad(GL, x0, y0, x1, y1, 0.7, -0.6, -0.6, 0.7, (0.8, 0.2, 0.2, 1.0))
        GL.glDepthFunc(func)
        # The same vertices again: identical depths, so EQUAL/LEQUAL/GEQUAL pass.
        _slanted_quad(GL, x0, y0, x1, y1, 0.7, -0.6, -0.6, 0.7, (0.2, 0.8, 0.2, 1.0))
        # A ramp in y crossing A: the function picks one side of the crossing line.
        _slanted_quad(GL, x0 + 3.3, y0 + 3.6, x1 - 3.2, y1 - 3.7, -0.7, -0.7, 0.8, 0.8,
                      (0.2, 0.3, 0.95, 1.0))


@scene(64, 64, tags=("depth", "depth_range"))
def depth_range_layers(GL, GLU):
    """glDepthRange squeezes depths: far-range quad in front is hidden behind near-range quads."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glDepthRange(0.0, 0.5)
    _slanted_quad(GL, 4, 4, 40, 40, 0.9, 0.9, 0.9, 0.9, (1.0, 0.5, 0.0, 1.0))  # window z 0.025
    GL.glDepthRange(0.5, 1.0)
    _slanted_quad(GL, 20, 20, 60, 60, -0.9, -0.9, -0.9, -0.9, (0.0, 0.6, 1.0, 1.0))  # window z 0.975
    # Reversed range: z_ndc -1 maps to window depth 1.
    GL.glDepthRange(1.0, 0.0)
    _slanted_quad(GL, 10.3, 30.7, 50.6, 50.2, -0.8, 0.8, 0.8, -0.8, (0.9, 0.9, 0.9, 1.0))
    GL.glDepthRange(0.0, 1.0)


@scene(64, 64, tags=("depth", "depth_mask", "clear"))
def depth_mask_clear_depth(GL, GLU):
    """glClearDepth(0.6) and glDepthMask(False): a masked quad draws but leaves no depth behind."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.2, 0.2, 0.25, 1.0)
    GL.glClearDepth(0.6)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    # Window depth 0.5 - 0.5 z: this ramp crosses the cleared 0.6 at z = -0.2.
    _slanted_quad(GL, 2, 2, 62, 30, 0.6, -0.9, -0.9, 0.6, (0.9, 0.7, 0.1, 1.0))
    GL.glDepthMask(False)
    _slanted_quad(GL, 6.3, 20.6, 30.7, 60.2, 0.5, 0.5, 0.5, 0.5, (0.1, 0.8, 0.4, 1.0))
    GL.glDepthMask(True)
    # Drawn where the masked quad was: it must pass where depth still holds 0.6.
    _slanted_quad(GL, 16.2, 10.7, 56.4, 50.3, 0.0, 0.0, 0.0, 0.0, (0.8, 0.2, 0.8, 1.0))


@scene(96, 96, tags=("depth", "perspective", "texture"))
def depth_intersecting_perspective(GL, GLU):
    """Three textured quads interpenetrating in perspective, resolved by GL_LESS."""
    GL.glClearColor(0.0, 0.0, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.55, 0.55, -0.5, 0.6, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.05, -0.1, -4.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    make_texture(GL, checker(8, 8, 1, (255, 255, 255, 255), (90, 90, 90, 255)))
    colors = ((1.0, 0.3, 0.3), (0.3, 1.0, 0.3), (0.4, 0.5, 1.0))
    for k, angle in enumerate((0.0, 61.0, 122.0)):
        GL.glPushMatrix()
        GL.glRotatef(angle, 0.1, 1.0, 0.2)
        GL.glRotatef(33.0, 1.0, 0.0, 0.0)
        GL.glColor3f(*colors[k])
        GL.glBegin(GL.GL_QUADS)
        GL.glTexCoord2f(0, 0); GL.glVertex3f(-1.3, -0.9, 0.0)
        GL.glTexCoord2f(2, 0); GL.glVertex3f(1.3, -0.9, 0.0)
        GL.glTexCoord2f(2, 1); GL.glVertex3f(1.3, 0.9, 0.0)
        GL.glTexCoord2f(0, 1); GL.glVertex3f(-1.3, 0.9, 0.0)
        GL.glEnd()
        GL.glPopMatrix()


def _offset_sphere_setup(GL, GLU):
    GL.glClearColor(0.05, 0.05, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, 1.0, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -4.0)
    GL.glRotatef(25.0, 1.0, 0.0, 0.0)


@scene(96, 96, tags=("depth", "polygon_offset", "polygon_mode"))
def polygon_offset_hidden_line(GL, GLU):
    """Hidden-line sphere: filled with glPolygonOffset(1, 1) behind, then its wireframe in front (spec 3.5.5)."""
    _offset_sphere_setup(GL, GLU)
    q = GLU.gluNewQuadric()
    GL.glEnable(GL.GL_POLYGON_OFFSET_FILL)
    GL.glPolygonOffset(1.0, 1.0)
    GL.glColor3f(0.2, 0.3, 0.6)
    GLU.gluSphere(q, 1.2, 16, 10)
    GL.glDisable(GL.GL_POLYGON_OFFSET_FILL)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    GL.glColor3f(1.0, 0.9, 0.3)
    GLU.gluSphere(q, 1.2, 16, 10)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)


@scene(96, 64, tags=("depth", "polygon_offset"))
def polygon_offset_factor_and_units(GL, GLU):
    """Coplanar tilted quads decided by offset: factor -2, units -20 pull in front; +2 pushes behind; LINE mode offset."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)

    def tilted(x0, color):
        # Depth runs 0.2 -> 0.8 across the quad: a steep slope in x.
        GL.glColor3f(*color)
        GL.glBegin(GL.GL_QUADS)
        GL.glVertex3f(x0, 4, -0.2)
        GL.glVertex3f(x0 + 28, 4, -0.8)
        GL.glVertex3f(x0 + 28, 60, -0.8)
        GL.glVertex3f(x0, 60, -0.2)
        GL.glEnd()

    for i, (factor, units) in enumerate(((-2.0, 0.0), (0.0, -20.0), (2.0, 0.0))):
        x0 = 4 + 31 * i
        tilted(x0, (0.8, 0.2, 0.2))
        GL.glEnable(GL.GL_POLYGON_OFFSET_FILL)
        GL.glPolygonOffset(factor, units)
        tilted(x0, (0.2, 0.8, 0.3))
        GL.glDisable(GL.GL_POLYGON_OFFSET_FILL)
    # Lines of a polygon in LINE mode, offset towards the eye, over the filled quad.
    GL.glEnable(GL.GL_POLYGON_OFFSET_LINE)
    GL.glPolygonOffset(-1.0, -4.0)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    tilted(4, (1.0, 1.0, 0.0))
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    GL.glDisable(GL.GL_POLYGON_OFFSET_LINE)


@scene(96, 64, tags=("depth", "occlusion_query", "stencil", "alpha_test"))
def occlusion_query_counts(GL, GLU):
    """Occlusion queries (GL_SAMPLES_PASSED) around occluded, stencilled, alpha-tested and colour-masked draws; each count is drawn as a bar so the image shows it."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.1, 0.1, 0.12, 1.0)
    GL.glClearStencil(0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    queries = [int(q) for q in GL.glGenQueries(5)]
    # An occluder in front (z = -0.5 in eye space is nearer than -0.9).
    GL.glColor3f(0.4, 0.4, 0.45)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((10, 20), (40, 20), (40, 60), (10, 60)):
        GL.glVertex3f(x, y, 0.5)
    GL.glEnd()

    def counted(q, draw):
        GL.glBeginQuery(GL.GL_SAMPLES_PASSED, q)
        draw()
        GL.glEndQuery(GL.GL_SAMPLES_PASSED)

    def disc(cx, cy, r, z, rgb):
        GL.glColor3f(*rgb)
        GL.glBegin(GL.GL_TRIANGLE_FAN)
        GL.glVertex3f(cx, cy, z)
        for i in range(33):
            a = 2 * np.pi * i / 32
            GL.glVertex3f(cx + r * np.cos(a), cy + r * np.sin(a), z)
        GL.glEnd()

    counted(queries[0], lambda: disc(20, 40, 12, -0.5, (0.9, 0.3, 0.2)))      # behind: partly hidden
    counted(queries[1], lambda: disc(44, 40, 9, 0.9, (0.2, 0.8, 0.3)))        # in front
    # Stencil: only where a previous mask was written.
    GL.glEnable(GL.GL_STENCIL_TEST)
    GL.glStencilFunc(GL.GL_ALWAYS, 1, 0xFF)
    GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_REPLACE)
    GL.glColorMask(False, False, False, False)
    GL.glDepthMask(False)
    counted(queries[2], lambda: disc(70, 44, 8, 0.0, (1, 1, 1)))              # colour-masked: counts
    GL.glColorMask(True, True, True, True)
    GL.glDepthMask(True)
    GL.glStencilFunc(GL.GL_EQUAL, 1, 0xFF)
    GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_KEEP)
    counted(queries[3], lambda: GL.glRectf(60, 30, 88, 50))                   # only the disc
    GL.glDisable(GL.GL_STENCIL_TEST)
    # Alpha test: half of a ramp passes.
    GL.glEnable(GL.GL_ALPHA_TEST)
    GL.glAlphaFunc(GL.GL_GREATER, 0.5)

    def ramp():
        GL.glBegin(GL.GL_QUADS)
        GL.glColor4f(0.3, 0.5, 0.9, 0.0)
        GL.glVertex3f(50, 54, 0)
        GL.glColor4f(0.3, 0.5, 0.9, 1.0)
        GL.glVertex3f(90, 54, 0)
        GL.glVertex3f(90, 62, 0)
        GL.glColor4f(0.3, 0.5, 0.9, 0.0)
        GL.glVertex3f(50, 62, 0)
        GL.glEnd()
    counted(queries[4], ramp)
    GL.glDisable(GL.GL_ALPHA_TEST)
    GL.glDisable(GL.GL_DEPTH_TEST)
    # The counts as bars: 4 samples per pixel of length, one row each.
    for i, q in enumerate(queries):
        n = int(GL.glGetQueryObjectuiv(q, GL.GL_QUERY_RESULT))
        assert GL.glGetQueryObjectuiv(q, GL.GL_QUERY_RESULT_AVAILABLE)
        GL.glColor3f(1.0, 0.85, 0.2)
        GL.glRectf(2, 2 + 3 * i, 2 + n / 4.0, 4 + 3 * i)
    GL.glDeleteQueries(5, queries)
