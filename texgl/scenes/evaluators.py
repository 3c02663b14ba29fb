"""Evaluators (spec 5.1): Bezier patches and curves through glMap1/glMap2.

Patches are drawn with glMapGrid2 + glEvalMesh2 (GL_FILL strips, GL_LINE,
GL_POINT), with GL_AUTO_NORMAL or a GL_MAP2_NORMAL map under lighting and a
GL_MAP2_TEXTURE_COORD_2/4 texture map; curves with glEvalCoord1 inside
glBegin/glEnd, glEvalPoint1 and glEvalMesh1, including a rational
(GL_MAP1_VERTEX_4) arc and maps over domains other than [0, 1].
"""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import checker, make_texture, ortho


def _hill():
    """A 4 x 4 bicubic control net over [-1.5, 1.5]^2 with a bump and a dip."""
    h = np.array([[0.0, 0.3, 0.2, -0.2],
                  [0.2, 1.4, 0.9, 0.0],
                  [-0.1, 0.6, -0.9, 0.3],
                  [0.1, 0.0, 0.2, 0.5]])
    pts = np.zeros((4, 4, 3), np.float32)
    for i in range(4):
        for j in range(4):
            pts[i, j] = (-1.5 + i, -1.5 + j, h[i, j])
    return pts


_TEX2 = np.array([[[0.0, 0.0], [0.0, 2.0]], [[2.0, 0.0], [2.0, 2.0]]], np.float32)


def _perspective(GL, GLU, x, y, w, h, tilt=-55.0, dist=6.0, spin=20.0):
    GL.glViewport(x, y, w, h)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, w / h, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (-0.4, 0.5, 1.0, 0.0))
    GL.glTranslatef(0.0, 0.0, -dist)
    GL.glRotatef(tilt, 1.0, 0.0, 0.0)
    GL.glRotatef(spin, 0.0, 0.0, 1.0)


def _light(GL):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT, (0.35, 0.35, 0.35, 1.0))


def _checker_tex(GL):
    make_texture(GL, checker(8, 8, 2, (250, 225, 120, 255), (60, 110, 210, 255)), filt=GL.GL_LINEAR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnable(GL.GL_TEXTURE_2D)


def _clear(GL):
    GL.glClearColor(0.1, 0.1, 0.13, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)


@scene(96, 72, tags=("evaluator", "texture", "lighting", "auto_normal"))
def eval_patch_autonormal_texture(GL, GLU):
    """Bicubic Bezier patch, GL_AUTO_NORMAL under lighting, MAP2_TEXTURE_COORD_2 checker, EvalMesh2 FILL."""
    _clear(GL)
    _light(GL)
    _checker_tex(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    _perspective(GL, GLU, 0, 0, 96, 72, tilt=-50.0, dist=4.6)
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _hill())
    GL.glMap2f(GL.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, _TEX2)
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glEnable(GL.GL_MAP2_TEXTURE_COORD_2)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    GL.glMapGrid2f(12, 0.0, 1.0, 12, 0.0, 1.0)
    GL.glEvalMesh2(GL.GL_FILL, 0, 12, 0, 12)


@scene(128, 64, tags=("evaluator", "lines", "points"))
def eval_patch_line_point(GL, GLU):
    """EvalMesh2 GL_LINE (left) and GL_POINT over a sub-grid (right), colours from MAP2_COLOR_4."""
    _clear(GL)
    colors = np.array([[[1.0, 0.2, 0.2, 1.0], [1.0, 1.0, 0.2, 1.0]],
                       [[0.2, 0.4, 1.0, 1.0], [0.2, 1.0, 0.4, 1.0]]], np.float32)
    # The domain [-1, 3] x [2, 4]: the grid below walks it (spec 5.1: u' = (u - u1)/(u2 - u1)).
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, -1.0, 3.0, 2.0, 4.0, _hill())
    GL.glMap2f(GL.GL_MAP2_COLOR_4, -1.0, 3.0, 2.0, 4.0, colors)
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glEnable(GL.GL_MAP2_COLOR_4)
    GL.glMapGrid2f(10, -1.0, 3.0, 8, 2.0, 4.0)
    _perspective(GL, GLU, 0, 0, 64, 64)
    GL.glEvalMesh2(GL.GL_LINE, 0, 10, 0, 8)
    _perspective(GL, GLU, 64, 0, 64, 64)
    GL.glPointSize(3.0)
    GL.glEvalMesh2(GL.GL_POINT, 1, 9, 2, 8)


@scene(96, 64, tags=("evaluator", "curve", "lines", "points"))
def eval_curves(GL, GLU):
    """Bezier curves: glEvalCoord1f strips, EvalMesh1 LINE/POINT, a rational MAP1_VERTEX_4 arc."""
    _clear(GL)
    ortho(GL, 96, 64)
    cubic = np.array([[6, 6, 0], [20, 60, 0], [50, -20, 0], [90, 40, 0]], np.float32)
    cols = np.array([[1, 0.2, 0.2, 1], [1, 1, 0.2, 1], [0.2, 1, 1, 1]], np.float32)
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, cubic)
    GL.glMap1f(GL.GL_MAP1_COLOR_4, 0.0, 1.0, cols)
    GL.glEnable(GL.GL_MAP1_VERTEX_3)
    GL.glEnable(GL.GL_MAP1_COLOR_4)
    GL.glLineWidth(2.0)
    GL.glBegin(GL.GL_LINE_STRIP)
    for k in range(41):
        GL.glEvalCoord1f(k / 40.0)
    GL.glEnd()
    GL.glLineWidth(1.0)
    # A second curve over the domain [10, 20], walked by glMapGrid1/glEvalMesh1.
    wave = np.array([[4, 50, 0], [30, 70, 0], [45, 30, 0], [70, 70, 0], [92, 56, 0]], np.float32)
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 10.0, 20.0, wave)
    GL.glMap1f(GL.GL_MAP1_COLOR_4, 10.0, 20.0, cols[::-1].copy())
    GL.glMapGrid1f(24, 10.0, 20.0)
    GL.glEvalMesh1(GL.GL_LINE, 0, 24)
    GL.glPointSize(3.0)
    GL.glTranslatef(0.0, -14.0, 0.0)
    GL.glEvalMesh1(GL.GL_POINT, 2, 22)
    GL.glLoadIdentity()
    # Rational quadratic: a quarter circle of radius 40 about (48, 0), weights (1, 1/sqrt2, 1).
    w = np.float32(np.sqrt(0.5))
    arc = np.array([[88, 0, 0, 1], [88 * w, 40 * w, 0, w], [48, 40, 0, 1]], np.float32)
    GL.glDisable(GL.GL_MAP1_VERTEX_3)
    GL.glDisable(GL.GL_MAP1_COLOR_4)
    GL.glMap1f(GL.GL_MAP1_VERTEX_4, 0.0, 1.0, arc)
    GL.glEnable(GL.GL_MAP1_VERTEX_4)
    GL.glColor3f(0.9, 0.5, 1.0)
    GL.glMapGrid1f(16, 0.0, 1.0)
    GL.glBegin(GL.GL_LINE_STRIP)
    for k in range(17):
        GL.glEvalPoint1(k)
    GL.glEnd()


@scene(128, 64, tags=("evaluator", "lighting", "rational", "texture"))
def eval_rational_patches(GL, GLU):
    """MAP2_VERTEX_4 rational patch with auto normals (left); MAP2_NORMAL map, no auto normal (right)."""
    _clear(GL)
    _light(GL)
    _checker_tex(GL)
    GL.glEnable(GL.GL_DEPTH_TEST)
    # Quarter cylinder: rational quadratic in u (weights 1, 1/sqrt2, 1), linear in v.
    w = np.float32(np.sqrt(0.5))
    pts = np.zeros((3, 2, 4), np.float32)
    for jv, y in enumerate((-1.2, 1.2)):
        pts[0, jv] = (1.2, y, 0.0, 1.0)
        pts[1, jv] = (1.2 * w, y * w, 1.2 * w, w)
        pts[2, jv] = (0.0, y, 1.2, 1.0)
    GL.glMap2f(GL.GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, pts)
    GL.glMap2f(GL.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, _TEX2)
    GL.glEnable(GL.GL_MAP2_VERTEX_4)
    GL.glEnable(GL.GL_MAP2_TEXTURE_COORD_2)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    GL.glMapGrid2f(10, 0.0, 1.0, 4, 0.0, 1.0)
    # Look into the concave side, where the auto normals (dP/du x dP/dv) point.
    _perspective(GL, GLU, 0, 0, 64, 64, tilt=25.0, dist=4.0)
    GL.glRotatef(-20.0, 0.0, 0.0, 1.0)
    GL.glRotatef(135.0, 0.0, 1.0, 0.0)
    GL.glEvalMesh2(GL.GL_FILL, 0, 10, 0, 4)
    # Right: the hill with normals interpolated from a 2 x 2 MAP2_NORMAL map.
    GL.glDisable(GL.GL_AUTO_NORMAL)
    GL.glDisable(GL.GL_MAP2_VERTEX_4)
    normals = np.array([[[-0.6, -0.3, 0.75], [-0.3, 0.6, 0.75]],
                        [[0.6, -0.3, 0.75], [0.3, 0.6, 0.75]]], np.float32)
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _hill())
    GL.glMap2f(GL.GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0, normals)
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glEnable(GL.GL_MAP2_NORMAL)
    GL.glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 1.0)
    _perspective(GL, GLU, 64, 0, 64, 64)
    GL.glEvalMesh2(GL.GL_FILL, 0, 8, 0, 8)


@scene(96, 64, tags=("evaluator", "texture", "projective"))
def eval_coord2_projective_texture(GL, GLU):
    """glEvalCoord2f/glEvalPoint2 quads; MAP2_TEXTURE_COORD_4 (varying q) wins over TEXTURE_COORD_2."""
    _clear(GL)
    ortho(GL, 96, 64)
    _checker_tex(GL)
    GL.glColor3f(1.0, 1.0, 1.0)
    plane = np.array([[[4, 4, 0], [4, 60, 0]], [[92, 4, 0], [92, 60, 0]]], np.float32)
    # Homogeneous texture coordinates: q grows along u, so the checker foreshortens.
    tex4 = np.array([[[0, 0, 0, 1], [0, 2, 0, 1]], [[6, 0, 0, 3], [6, 6, 0, 3]]], np.float32)
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, plane)
    GL.glMap2f(GL.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, _TEX2)
    GL.glMap2f(GL.GL_MAP2_TEXTURE_COORD_4, 0.0, 1.0, 0.0, 1.0, tex4)
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glEnable(GL.GL_MAP2_TEXTURE_COORD_2)
    GL.glEnable(GL.GL_MAP2_TEXTURE_COORD_4)
    GL.glBegin(GL.GL_QUADS)
    n = 4
    for a in range(n):
        for b in range(n):
            if (a + b) % 3 == 2:
                continue            # leave a few holes
            u0, u1, v0, v1 = a / n, (a + 1) / n, b / n, (b + 1) / n
            GL.glEvalCoord2f(u0, v0)
            GL.glEvalCoord2f(u1, v0)
            GL.glEvalCoord2f(u1, v1)
            GL.glEvalCoord2f(u0, v1)
    GL.glEnd()
    # The holes refilled with glEvalPoint2 triangles on a 4 x 4 grid, tinted.
    GL.glColor3f(1.0, 0.6, 0.6)
    GL.glMapGrid2f(n, 0.0, 1.0, n, 0.0, 1.0)
    GL.glBegin(GL.GL_TRIANGLES)
    for a in range(n):
        for b in range(n):
            if (a + b) % 3 == 2:
                GL.glEvalPoint2(a, b)
                GL.glEvalPoint2(a + 1, b)
                GL.glEvalPoint2(a + 1, b + 1)
    GL.glEnd()


@scene(96, 80, tags=("evaluator", "lighting", "polygon_mode"))
def eval_patch_wire_lit(GL, GLU):
    """Auto-normal patch under glPolygonMode(GL_LINE), lit, no texture (EvalMesh2 FILL strips as edges)."""
    _clear(GL)
    _light(GL)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    GL.glMap2d(GL.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _hill().astype(np.float64))
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    GL.glMapGrid2d(5, 0.0, 1.0, 5, 0.0, 1.0)
    _perspective(GL, GLU, 0, 0, 96, 80)
    GL.glEvalMesh2(GL.GL_FILL, 0, 5, 0, 5)
