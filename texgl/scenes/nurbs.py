"""GLU NURBS (SGI libnurbs as Mesa's libGLU ships it): curves, lit surfaces, trims, display modes.

Each scene is drawn through the same GLU calls on Mesa (PyOpenGL + libGLU)
and on texgl, so the sampling (GLU_SAMPLING_METHOD and tolerances, read
from the modelview, projection and viewport at gluBegin*) and the
tessellation must agree for the images to match.
"""

from __future__ import annotations

import math

import numpy as np

from ._registry import scene
from .evaluators import _perspective

W = H = 96
_CUBIC = np.array([0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0], np.float32)


def _view(GL, GLU, w=W, h=H, dist=6.0, tilt=-55.0, spin=20.0):
    _perspective(GL, GLU, 0, 0, w, h, tilt=tilt, dist=dist, spin=spin)


def _light(GL):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_NORMALIZE)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (0.85, 0.75, 0.35, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT, (0.3, 0.3, 0.3, 1.0))
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)


def _hills(n=5):
    """An n x n control net over [-1.5, 1.5]^2 with bumps (s index first)."""
    pts = np.zeros((n, n, 3), np.float32)
    for i in range(n):
        for j in range(n):
            x = -1.5 + 3.0 * i / (n - 1)
            y = -1.5 + 3.0 * j / (n - 1)
            pts[i, j] = (x, y, 0.9 * math.sin(1.7 * x) * math.cos(1.3 * y))
    return pts


def _knots(n, order):
    inner = n - order
    return np.array([0.0] * order + [(i + 1) / (inner + 1) for i in range(inner)] + [1.0] * order,
                    np.float32)


def _surface(GL, GLU, nurb, pts, order=4):
    n = pts.shape[0]
    k = _knots(n, order)
    GLU.gluNurbsSurface(nurb, k, k, pts, GL.GL_MAP2_VERTEX_3)


@scene(W, H, tags=("glu", "nurbs", "curve"))
def nurbs_curve(GL, GLU):
    """gluNurbsCurve: a cubic B-spline and a rational circle (GL_MAP1_VERTEX_4), path-length sampled."""
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _view(GL, GLU, tilt=0.0, spin=0.0)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 4.0)
    GL.glColor3f(1.0, 1.0, 0.3)
    pts = np.array([[-1.8, -1.2, 0.0], [-1.2, 1.4, 0.0], [-0.3, -1.5, 0.0], [0.4, 1.2, 0.0],
                    [1.2, -0.9, 0.0], [1.8, 1.3, 0.0]], np.float32)
    GLU.gluBeginCurve(nurb)
    GLU.gluNurbsCurve(nurb, _knots(6, 4), pts, GL.GL_MAP1_VERTEX_3)
    GLU.gluEndCurve(nurb)
    s = math.sqrt(0.5)
    circle = np.array([[1, 0, 0, 1], [s, s, 0, s], [0, 1, 0, 1], [-s, s, 0, s], [-1, 0, 0, 1],
                       [-s, -s, 0, s], [0, -1, 0, 1], [s, -s, 0, s], [1, 0, 0, 1]], np.float32)
    circle[:, :2] *= 0.9
    knots = np.array([0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4], np.float32)
    GL.glColor3f(0.3, 0.9, 1.0)
    GLU.gluBeginCurve(nurb)
    GLU.gluNurbsCurve(nurb, knots, circle, GL.GL_MAP1_VERTEX_4)
    GLU.gluEndCurve(nurb)


@scene(W, H, tags=("glu", "nurbs", "surface", "lighting"))
def nurbs_surface_auto_normal(GL, GLU):
    """gluNurbsSurface: a bicubic 5 x 5 net (four Bezier cells) lit with GL_AUTO_NORMAL."""
    _light(GL)
    _view(GL, GLU)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 10.0)
    GLU.gluBeginSurface(nurb)
    _surface(GL, GLU, nurb, _hills(5))
    GLU.gluEndSurface(nurb)


@scene(W, H, tags=("glu", "nurbs", "surface", "lighting"))
def nurbs_surface_default_tolerance(GL, GLU):
    """gluNurbsSurface at libGLU's defaults (50-pixel path length): coarse, with a GL_MAP2_NORMAL map."""
    _light(GL)
    _view(GL, GLU)
    nurb = GLU.gluNewNurbsRenderer()
    pts = _hills(4)
    GLU.gluBeginSurface(nurb)
    GLU.gluNurbsSurface(nurb, _CUBIC, _CUBIC, pts, GL.GL_MAP2_NORMAL)
    GLU.gluNurbsSurface(nurb, _CUBIC, _CUBIC, pts, GL.GL_MAP2_VERTEX_3)
    GLU.gluEndSurface(nurb)


_COLOURS = np.array([[[1.0, 0.3, 0.2, 1.0], [0.2, 1.0, 0.3, 1.0]],
                     [[0.3, 0.4, 1.0, 1.0], [1.0, 1.0, 0.3, 1.0]]], np.float32)
_LINEAR = np.array([0.0, 0.0, 1.0, 1.0], np.float32)


def _trimmed(GL, GLU, nurb, coloured=False):
    """A 7 x 7 bicubic net (4 x 4 Bezier cells of 0.25) trimmed by a border on the
    domain's edge and two holes inside interior cells."""
    GLU.gluBeginSurface(nurb)
    if coloured:
        GLU.gluNurbsSurface(nurb, _LINEAR, _LINEAR, _COLOURS, GL.GL_MAP2_COLOR_4)
    _surface(GL, GLU, nurb, _hills(7))
    GLU.gluBeginTrim(nurb)
    GLU.gluPwlCurve(nurb, np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], np.float32),
                    GLU.GLU_MAP1_TRIM_2)
    GLU.gluEndTrim(nurb)
    # a clockwise square hole (piecewise linear) inside the cell [0.25, 0.5]^2
    GLU.gluBeginTrim(nurb)
    GLU.gluPwlCurve(nurb, np.array([[0.29, 0.29], [0.29, 0.46], [0.46, 0.46], [0.46, 0.29],
                                    [0.29, 0.29]], np.float32), GLU.GLU_MAP1_TRIM_2)
    GLU.gluEndTrim(nurb)
    # a clockwise round hole: a closed periodic cubic B-spline trim curve in [0.5, 0.75]^2
    n = 8
    ring = [(0.625 + 0.11 * math.cos(-2 * math.pi * i / n),
             0.625 + 0.11 * math.sin(-2 * math.pi * i / n)) for i in range(n)]
    ring = np.array(ring + ring[:3], np.float32)
    knots = np.arange(len(ring) + 4, dtype=np.float32)
    GLU.gluBeginTrim(nurb)
    GLU.gluNurbsCurve(nurb, knots, ring, GLU.GLU_MAP1_TRIM_2)
    GLU.gluEndTrim(nurb)
    GLU.gluEndSurface(nurb)


@scene(W, H, tags=("glu", "nurbs", "surface", "trim", "lighting"))
def nurbs_surface_trimmed(GL, GLU):
    """A trimmed NURBS surface: gluPwlCurve border and square hole, a NURBS-curve round hole."""
    _light(GL)
    _view(GL, GLU)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 8.0)
    _trimmed(GL, GLU, nurb)


def _outline(GL, GLU, mode, trimmed=False):
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _view(GL, GLU)
    GL.glColor3f(0.9, 0.9, 0.5)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 12.0)
    GLU.gluNurbsProperty(nurb, GLU.GLU_DISPLAY_MODE, mode)
    if trimmed:
        _trimmed(GL, GLU, nurb, coloured=True)
        return
    GLU.gluBeginSurface(nurb)
    # a bilinear GL_MAP2_COLOR_4 map over the same domain colours the lines
    GLU.gluNurbsSurface(nurb, _LINEAR, _LINEAR, _COLOURS, GL.GL_MAP2_COLOR_4)
    _surface(GL, GLU, nurb, _hills(5))
    GLU.gluEndSurface(nurb)


@scene(W, H, tags=("glu", "nurbs", "surface", "outline"))
def nurbs_outline_polygon(GL, GLU):
    """GLU_OUTLINE_POLYGON: the tessellation's triangles and grid as lines, coloured by a GL_MAP2_COLOR_4 map."""
    _outline(GL, GLU, GLU.GLU_OUTLINE_POLYGON)


@scene(W, H, tags=("glu", "nurbs", "surface", "outline"))
def nurbs_outline_patch(GL, GLU):
    """GLU_OUTLINE_PATCH: the sampled edges of every Bezier cell, coloured by a GL_MAP2_COLOR_4 map."""
    _outline(GL, GLU, GLU.GLU_OUTLINE_PATCH)


def _sampled(GL, GLU, method, prop, value):
    _light(GL)
    _view(GL, GLU)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_METHOD, method)
    GLU.gluNurbsProperty(nurb, prop, value)
    if method == GLU.GLU_DOMAIN_DISTANCE:
        GLU.gluNurbsProperty(nurb, GLU.GLU_V_STEP, value * 0.5)
    GLU.gluBeginSurface(nurb)
    _surface(GL, GLU, nurb, _hills(5))
    GLU.gluEndSurface(nurb)


@scene(W, H, tags=("glu", "nurbs", "surface", "sampling"))
def nurbs_sampling_parametric_error(GL, GLU):
    """GLU_PARAMETRIC_ERROR sampling with GLU_PARAMETRIC_TOLERANCE 0.25 pixels."""
    _sampled(GL, GLU, GLU.GLU_PARAMETRIC_ERROR, GLU.GLU_PARAMETRIC_TOLERANCE, 0.25)


@scene(W, H, tags=("glu", "nurbs", "surface", "sampling"))
def nurbs_sampling_domain_distance(GL, GLU):
    """GLU_DOMAIN_DISTANCE sampling: GLU_U_STEP 12, GLU_V_STEP 6 samples per unit."""
    _sampled(GL, GLU, GLU.GLU_DOMAIN_DISTANCE, GLU.GLU_U_STEP, 12.0)


@scene(W, H, tags=("glu", "nurbs", "surface", "sampling"))
def nurbs_sampling_object_path_length(GL, GLU):
    """GLU_OBJECT_PATH_LENGTH sampling: a 0.2-unit object-space tolerance."""
    _sampled(GL, GLU, GLU.GLU_OBJECT_PATH_LENGTH, GLU.GLU_SAMPLING_TOLERANCE, 0.2)


@scene(W, H, tags=("glu", "nurbs", "surface", "sampling"))
def nurbs_sampling_subdivision(GL, GLU):
    """A 1-pixel tolerance with GLU_U_STEP/GLU_V_STEP 20: libGLU halves cells until the steps fit."""
    _light(GL)
    _view(GL, GLU)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 1.5)
    GLU.gluNurbsProperty(nurb, GLU.GLU_U_STEP, 20.0)
    GLU.gluNurbsProperty(nurb, GLU.GLU_V_STEP, 20.0)
    GLU.gluBeginSurface(nurb)
    _surface(GL, GLU, nurb, _hills(4))
    GLU.gluEndSurface(nurb)


@scene(W, H, tags=("glu", "nurbs", "surface", "texture"))
def nurbs_surface_rational_textured(GL, GLU):
    """A rational (GL_MAP2_VERTEX_4) half cylinder with a GL_MAP2_TEXTURE_COORD_2 checker map."""
    from ._util import checker, make_texture
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    _view(GL, GLU, tilt=-60.0, spin=30.0)
    make_texture(GL, checker(8, 8, 2, (250, 225, 120, 255), (60, 110, 210, 255)),
                 filt=GL.GL_NEAREST)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    s = math.sqrt(0.5)
    arc = [(1, 0, 1), (s, s, s), (0, 1, 1), (-s, s, s), (-1, 0, 1)]     # (x, z, w) half circle
    pts = np.zeros((5, 2, 4), np.float32)
    for i, (x, z, w) in enumerate(arc):
        for j, y in enumerate((-1.4, 1.4)):
            pts[i, j] = (1.3 * x * (1 if w == 1 else 1), y * w, 1.3 * z, w)
    pts[:, :, 0] *= 1.0
    sk = np.array([0, 0, 0, 1, 1, 2, 2, 2], np.float32)
    tk = np.array([0, 0, 1, 1], np.float32)
    tex = np.array([[[0.0, 0.0], [0.0, 3.0]], [[4.0, 0.0], [4.0, 3.0]]], np.float32)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 6.0)
    GLU.gluBeginSurface(nurb)
    GLU.gluNurbsSurface(nurb, np.array([0, 0, 2, 2], np.float32), tk, tex,
                        GL.GL_MAP2_TEXTURE_COORD_2)
    GLU.gluNurbsSurface(nurb, sk, tk, pts, GL.GL_MAP2_VERTEX_4)
    GLU.gluEndSurface(nurb)


@scene(W, H, tags=("glu", "nurbs", "surface", "culling"))
def nurbs_culling_loaded_matrices(GL, GLU):
    """GLU_CULLING (a surface outside the frustum is skipped) and gluLoadSamplingMatrices."""
    _light(GL)
    _view(GL, GLU)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_CULLING, GL.GL_TRUE)
    GLU.gluNurbsProperty(nurb, GLU.GLU_AUTO_LOAD_MATRIX, GL.GL_FALSE)
    # sample as if the viewport were 4 times smaller: a coarse tessellation
    GLU.gluLoadSamplingMatrices(nurb, GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX),
                                GL.glGetFloatv(GL.GL_PROJECTION_MATRIX), (0, 0, W // 4, H // 4))
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 2.0)
    GLU.gluBeginSurface(nurb)
    _surface(GL, GLU, nurb, _hills(5))
    GLU.gluEndSurface(nurb)
    GL.glTranslatef(30.0, 0.0, 0.0)          # far outside the view: culled
    GLU.gluLoadSamplingMatrices(nurb, GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX),
                                GL.glGetFloatv(GL.GL_PROJECTION_MATRIX), (0, 0, W, H))
    GLU.gluBeginSurface(nurb)
    _surface(GL, GLU, nurb, _hills(5))
    GLU.gluEndSurface(nurb)


@scene(W, H, tags=("glu", "nurbs", "surface", "tessellator"))
def nurbs_tessellator_callbacks(GL, GLU):
    """GLU_NURBS_TESSELLATOR: the callbacks draw the reported primitives with glBegin/glNormal/glVertex."""
    _light(GL)
    _view(GL, GLU)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 10.0)
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_BEGIN, lambda mode: GL.glBegin(mode))
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_NORMAL, lambda n: GL.glNormal3f(n[0], n[1], n[2]))
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_VERTEX, lambda v: GL.glVertex3f(v[0], v[1], v[2]))
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_END, lambda: GL.glEnd())
    GLU.gluBeginSurface(nurb)
    _surface(GL, GLU, nurb, _hills(5))
    GLU.gluEndSurface(nurb)


@scene(W, H, tags=("glu", "nurbs", "surface", "trim", "outline"))
def nurbs_trimmed_outline_patch(GL, GLU):
    """GLU_OUTLINE_PATCH of the trimmed surface: cell edges and trim curves as coloured lines."""
    _outline(GL, GLU, GLU.GLU_OUTLINE_PATCH, trimmed=True)


@scene(W, H, tags=("glu", "nurbs", "surface", "sampling"))
def nurbs_sampling_method_switch(GL, GLU):
    """GLU_DOMAIN_DISTANCE then GLU_PATH_LENGTH: libGLU keeps its untrimmed domain-distance grid."""
    _light(GL)
    _view(GL, GLU)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_METHOD, GLU.GLU_DOMAIN_DISTANCE)
    GLU.gluNurbsProperty(nurb, GLU.GLU_U_STEP, 5.0)
    GLU.gluNurbsProperty(nurb, GLU.GLU_V_STEP, 9.0)
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_METHOD, GLU.GLU_PATH_LENGTH)
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 4.0)
    GLU.gluBeginSurface(nurb)
    _surface(GL, GLU, nurb, _hills(5))
    GLU.gluEndSurface(nurb)
