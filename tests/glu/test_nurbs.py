"""GLU NURBS (texgl/glu/nurbs) against SGI libnurbs' rules (Mesa's libGLU).

Table-driven checks of the knot rules and error numbers (knotvector.cc,
nurbstess.cc), the Bezier conversion against de Boor evaluation, libGLU's
curve sampling formula (curve.cc / curvesub.cc: ``1 + (int)(range / step)``
points per segment from the projected control points' path length), the
properties and their defaults (glrenderer.cc), the tessellator callbacks,
display lists, and bad arguments.  The images are compared with Mesa by the
``nurbs_*`` scenes (tests/differential) and the corpus programs.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import texgl
from texgl import GL, GLU
from texgl.errors import GLUError
from texgl.glu.nurbs import bspline, sampling


@pytest.fixture
def ctx():
    c = texgl.Context(64, 64)
    return c


def _deboor(knots, pts, order, u):
    """Cox-de Boor evaluation (the definition) for the conversion test."""
    def basis(i, p):
        if p == 0:
            return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
        a = 0.0 if knots[i + p] == knots[i] else (u - knots[i]) / (knots[i + p] - knots[i]) * basis(i, p - 1)
        b = 0.0 if knots[i + p + 1] == knots[i + 1] else \
            (knots[i + p + 1] - u) / (knots[i + p + 1] - knots[i + 1]) * basis(i + 1, p - 1)
        return a + b
    return sum(basis(i, order - 1) * pts[i] for i in range(len(pts)))


@pytest.mark.parametrize("knots, order, n", [
    ([0, 0, 0, 0, 1, 1, 1, 1], 4, 4),
    ([0, 0, 0, 0, 0.3, 0.3, 0.7, 1, 1, 1, 1], 4, 7),
    ([i / 22 for i in range(23)], 4, 19),                 # uniform, unclamped (nurbs.py's circle)
    ([0, 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5], 3, 10),   # nurbsCircle.py's knots
])
def test_bezier_segments_evaluate_like_the_b_spline(knots, order, n):
    rng = np.random.default_rng(1)
    pts = rng.random((n, 3))
    k = np.asarray(knots, np.float64)
    brk, segs = bspline.to_bezier(k, pts, order)
    assert brk[0] == k[order - 1] and brk[-1] == k[n]
    for u in np.linspace(brk[0], brk[-1], 23)[:-1]:
        i = int(np.searchsorted(brk, u, side="right")) - 1
        t = (u - brk[i]) / (brk[i + 1] - brk[i])
        bez = sum(math.comb(order - 1, j) * t ** j * (1 - t) ** (order - 1 - j) * segs[i, j]
                  for j in range(order))
        np.testing.assert_allclose(bez, _deboor(k, pts, order, u), atol=1e-9)


@pytest.mark.parametrize("knots, order, error", [
    ([0, 0, 1, 1], 2, 0),
    ([0, 0, 1, 1], 0, 1),                  # order unsupported
    ([0, 0, 1, 1], 25, 1),
    ([0, 0, 1], 2, 2),                     # too few knots
    ([0, 0, 0, 0], 2, 3),                  # empty valid range
    ([0, 1, 0.5, 2], 2, 4),                # decreasing
    ([0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1], 2, 5),   # multiplicity 3 > order 2
])
def test_knot_vector_errors_are_libglu_numbers(knots, order, error):
    assert bspline.validate(np.asarray(knots, np.float32), order) == error


def test_defaults_and_properties_round_trip():
    nurb = GLU.gluNewNurbsRenderer()
    g = lambda p: GLU.gluGetNurbsProperty(nurb, p)   # noqa: E731
    assert g(GLU.GLU_SAMPLING_METHOD) == GLU.GLU_PATH_LENGTH
    assert g(GLU.GLU_SAMPLING_TOLERANCE) == 50.0
    assert g(GLU.GLU_PARAMETRIC_TOLERANCE) == 0.5
    assert g(GLU.GLU_U_STEP) == 100.0 and g(GLU.GLU_V_STEP) == 100.0
    assert g(GLU.GLU_DISPLAY_MODE) == GLU.GLU_FILL
    assert g(GLU.GLU_AUTO_LOAD_MATRIX) == 1.0 and g(GLU.GLU_CULLING) == 0.0
    assert g(GLU.GLU_NURBS_MODE) == GLU.GLU_NURBS_RENDERER
    for prop, value in [(GLU.GLU_SAMPLING_TOLERANCE, 3.0), (GLU.GLU_U_STEP, 7.0),
                        (GLU.GLU_DISPLAY_MODE, GLU.GLU_OUTLINE_PATCH),
                        (GLU.GLU_SAMPLING_METHOD, GLU.GLU_DOMAIN_DISTANCE),
                        (GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR), (GLU.GLU_CULLING, 1.0)]:
        GLU.gluNurbsProperty(nurb, prop, value)
        assert g(prop) == value
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_METHOD, GLU.GLU_OBJECT_PATH_LENGTH)
    assert g(GLU.GLU_AUTO_LOAD_MATRIX) == 0.0           # as glinterface.cc


def test_bad_property_values_report_glu_errors_and_change_nothing():
    nurb = GLU.gluNewNurbsRenderer()
    seen = []
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_ERROR, seen.append)
    GLU.gluNurbsProperty(nurb, GLU.GLU_DISPLAY_MODE, 12345)
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_METHOD, 12345)
    GLU.gluNurbsProperty(nurb, 4242, 1.0)
    assert seen == [GLU.GLU_INVALID_VALUE, GLU.GLU_INVALID_VALUE, GLU.GLU_INVALID_ENUM]
    assert GLU.gluGetNurbsProperty(nurb, GLU.GLU_DISPLAY_MODE) == GLU.GLU_FILL


@pytest.mark.parametrize("calls, errors", [
    (lambda n: GLU.gluEndCurve(n), [7]),
    (lambda n: GLU.gluEndSurface(n), [13]),
    (lambda n: GLU.gluBeginTrim(n), [15]),
    (lambda n: GLU.gluEndTrim(n), [17]),
    (lambda n: (GLU.gluBeginCurve(n), GLU.gluBeginCurve(n), GLU.gluEndCurve(n)), [6]),
    (lambda n: (GLU.gluBeginSurface(n), GLU.gluBeginTrim(n), GLU.gluEndTrim(n),
                GLU.gluEndSurface(n)), [18]),
    (lambda n: (GLU.gluBeginSurface(n), GLU.gluBeginTrim(n), GLU.gluEndSurface(n)), [12, 18]),
    (lambda n: (GLU.gluBeginSurface(n), GLU.gluPwlCurve(n, [[0, 0], [1, 1]], GLU.GLU_MAP1_TRIM_2),
                GLU.gluEndSurface(n)), [19]),
])
def test_nesting_errors_are_reported_as_libglu_does(ctx, calls, errors):
    nurb = GLU.gluNewNurbsRenderer()
    seen = []
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_ERROR, seen.append)
    calls(nurb)
    assert seen == [GLU.GLU_NURBS_ERROR1 - 1 + e for e in errors]
    assert GLU.gluErrorString(seen[0]) == bspline_message(errors[0])


def bspline_message(n):
    from texgl.glu.nurbs.api import NURBS_ERRORS
    return NURBS_ERRORS[n].encode()


def test_a_bad_knot_vector_draws_nothing_and_reports_its_error(ctx):
    nurb = GLU.gluNewNurbsRenderer()
    seen = []
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_ERROR, seen.append)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GLU.gluBeginCurve(nurb)
    # 8 knots, 4 points: order 4, but a knot of multiplicity 5 > 4 in the middle is not
    # possible here; an empty range is: all knots equal.
    GLU.gluNurbsCurve(nurb, [1, 1, 1, 1, 1, 1, 1, 1], np.zeros((4, 3)), GL.GL_MAP1_VERTEX_3)
    GLU.gluEndCurve(nurb)
    assert seen == [GLU.GLU_NURBS_ERROR3]
    assert not ctx.image()[..., :3].any()


def test_pyopengl_argument_checks_raise_glu_error():
    nurb = GLU.gluNewNurbsRenderer()
    with pytest.raises(GLUError):
        GLU.gluNurbsCurve(nurb, [0, 1, 0.5, 2, 3, 4], np.zeros((3, 3)), GL.GL_MAP1_VERTEX_3)
    with pytest.raises(GLUError):
        GLU.gluNurbsSurface(nurb, [0, 0, 1, 1], [0, 0, 1, 1], np.zeros((2, 3)), GL.GL_MAP2_VERTEX_3)


@pytest.mark.parametrize("call", [
    lambda: GLU.gluBeginCurve(None),
    lambda: GLU.gluNurbsProperty(GLU.gluNewNurbsRenderer(), "x", 1.0),
    lambda: GLU.gluNurbsCurve(GLU.gluNewNurbsRenderer(), "abc", np.zeros((4, 3)), 0x0DB7),
    lambda: GLU.gluNurbsCallback(GLU.gluNewNurbsRenderer(), GLU.GLU_NURBS_ERROR, 5),
])
def test_bad_arguments_raise_type_errors_naming_them(call):
    with pytest.raises((TypeError, ValueError)):
        call()


def test_unknown_callback_is_a_value_error():
    with pytest.raises(ValueError, match="callback type"):
        GLU.gluNurbsCallback(GLU.gluNewNurbsRenderer(), 4242, lambda *a: None)


def _curve_setup(w=100, h=100):
    GL.glViewport(0, 0, w, h)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, w, 0, h, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def test_curve_sampling_is_path_length_over_tolerance(ctx):
    """curve.cc: step = tolerance / max|P'| in pixels; 1 + (int)(range / step) points."""
    c = texgl.Context(100, 100)
    _curve_setup()
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 7.0)
    strips = []
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_BEGIN, lambda mode: strips.append([mode]))
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_VERTEX, lambda v: strips[-1].append(tuple(v)))
    pts = np.array([[10, 10, 0], [30, 80, 0], [70, 80, 0], [90, 10, 0]], np.float32)
    GLU.gluBeginCurve(nurb)
    GLU.gluNurbsCurve(nurb, [0, 0, 0, 0, 1, 1, 1, 1], pts, GL.GL_MAP1_VERTEX_3)
    GLU.gluEndCurve(nurb)
    # x and y are scaled by half the viewport after the projection: pixels.
    vmax = 3 * max(np.hypot(*(pts[i + 1, :2] - pts[i, :2])) for i in range(3))
    n = 1 + int(np.float32(1.0) / (np.float32(7.0) / np.float32(vmax)))
    assert len(strips) == 1 and strips[0][0] == GL.GL_LINE_STRIP
    assert len(strips[0]) - 1 == n + 1
    np.testing.assert_allclose(strips[0][1], pts[0], atol=1e-5)
    np.testing.assert_allclose(strips[0][-1], pts[-1], atol=1e-4)
    del c


def test_tessellator_mode_reports_triangles_with_data_and_normals(ctx):
    _curve_setup(64, 64)
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
    GLU.gluNurbsCallbackData(nurb, "me")
    got = {"begin": [], "vertex": 0, "normal": 0, "end": 0}
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_BEGIN_DATA, lambda m, d: got["begin"].append((m, d)))
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_VERTEX, lambda v: got.__setitem__("vertex", got["vertex"] + 1))
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_NORMAL, lambda v: got.__setitem__("normal", got["normal"] + 1))
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_END, lambda: got.__setitem__("end", got["end"] + 1))
    pts = np.zeros((4, 4, 3), np.float32)
    for i in range(4):
        for j in range(4):
            pts[i, j] = (8 + 16 * i, 8 + 16 * j, 5.0 if i in (1, 2) and j in (1, 2) else 0.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    knots = [0, 0, 0, 0, 1, 1, 1, 1]
    GLU.gluBeginSurface(nurb)
    GLU.gluNurbsSurface(nurb, knots, knots, pts, GL.GL_MAP2_VERTEX_3)
    GLU.gluEndSurface(nurb)
    assert got["begin"] and all(d == "me" for _, d in got["begin"])
    assert len(got["begin"]) == got["end"]
    assert got["vertex"] == got["normal"] > 0
    assert not ctx.image()[..., :3].any()            # nothing drawn in tessellator mode


def _molehill(nurb):
    pts = np.zeros((4, 4, 3), np.float32)
    for i in range(4):
        for j in range(4):
            pts[i, j] = (2.0 * i - 3, 2.0 * j - 3, 4.0 if i in (1, 2) and j in (1, 2) else 0.0)
    knots = [0, 0, 0, 0, 1, 1, 1, 1]
    GLU.gluBeginSurface(nurb)
    GLU.gluNurbsSurface(nurb, knots, knots, pts, GL.GL_MAP2_VERTEX_3)
    GLU.gluEndSurface(nurb)


def _scene_setup():
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50.0, 1.0, 1.0, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0, 0, -12)
    GL.glRotatef(-50, 1, 0, 0)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_AUTO_NORMAL)


def test_a_display_list_replays_the_surface(ctx):
    _scene_setup()
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_SAMPLING_TOLERANCE, 5.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _molehill(nurb)
    direct = ctx.image().copy()
    lst = GL.glGenLists(1)
    GL.glNewList(lst, GL.GL_COMPILE)
    _molehill(nurb)
    GL.glEndList()
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    assert not ctx.image()[..., :3].any()
    GL.glCallList(lst)
    assert direct[..., :3].any()
    np.testing.assert_array_equal(ctx.image(), direct)


def test_rendering_leaves_eval_state_and_polygon_mode_as_they_were(ctx):
    _scene_setup()
    nurb = GLU.gluNewNurbsRenderer()
    GLU.gluNurbsProperty(nurb, GLU.GLU_DISPLAY_MODE, GLU.GLU_OUTLINE_POLYGON)
    GL.glPolygonMode(GL.GL_FRONT, GL.GL_POINT)
    _molehill(nurb)
    assert not GL.glIsEnabled(GL.GL_MAP2_VERTEX_3)
    assert list(GL.glGetIntegerv(GL.GL_POLYGON_MODE)) == [GL.GL_POINT, GL.GL_FILL]
    assert GL.glGetError() == GL.GL_NO_ERROR


def test_sampling_matrix_scales_clip_xy_by_half_the_viewport():
    smat, cmat = sampling.sampling_matrices(np.eye(4).reshape(-1), np.eye(4).reshape(-1),
                                            (0, 0, 200, 100))
    p = sampling.transform(np.array([[0.5, 0.5, 0.3]]), smat, False)
    np.testing.assert_allclose(p[0], [50.0, 25.0, 0.0, 1.0])


@pytest.mark.parametrize("loops, error", [
    ([[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]], 0),
    ([[[0, 0], [0, 1], [1, 1], [1, 0], [0, 0]]], 28),          # outer loop clockwise
    ([[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]],
      [[0.2, 0.2], [0.4, 0.2], [0.4, 0.4], [0.2, 0.4], [0.2, 0.2]]], 28),   # hole ccw
    ([[[0, 0], [1, 0], [1, 1], [0, 1]]], 31),                  # not closed: unconnected
])
def test_trim_loops_are_checked_as_libglu_does(ctx, loops, error):
    _scene_setup()
    nurb = GLU.gluNewNurbsRenderer()
    seen = []
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_ERROR, seen.append)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    pts = np.zeros((4, 4, 3), np.float32)
    for i in range(4):
        for j in range(4):
            pts[i, j] = (2.0 * i - 3, 2.0 * j - 3, 0.0)
    knots = [0, 0, 0, 0, 1, 1, 1, 1]
    GLU.gluBeginSurface(nurb)
    GLU.gluNurbsSurface(nurb, knots, knots, pts, GL.GL_MAP2_VERTEX_3)
    for loop in loops:
        GLU.gluBeginTrim(nurb)
        GLU.gluPwlCurve(nurb, np.asarray(loop, np.float32), GLU.GLU_MAP1_TRIM_2)
        GLU.gluEndTrim(nurb)
    GLU.gluEndSurface(nurb)
    assert seen == ([] if not error else [GLU.GLU_NURBS_ERROR1 - 1 + error])
    assert bool(ctx.image()[..., :3].any()) == (not error)


def test_unconnected_trim_curves_are_error_31(ctx):
    nurb = GLU.gluNewNurbsRenderer()
    seen = []
    GLU.gluNurbsCallback(nurb, GLU.GLU_NURBS_ERROR, seen.append)
    knots = [0, 0, 1, 1]
    GLU.gluBeginSurface(nurb)
    GLU.gluNurbsSurface(nurb, knots, knots, np.zeros((2, 2, 3)), GL.GL_MAP2_VERTEX_3)
    GLU.gluBeginTrim(nurb)
    GLU.gluPwlCurve(nurb, np.array([[0, 0], [1, 0], [1, 1]], np.float32), GLU.GLU_MAP1_TRIM_2)
    GLU.gluPwlCurve(nurb, np.array([[0.5, 1], [0, 0]], np.float32), GLU.GLU_MAP1_TRIM_2)
    GLU.gluEndTrim(nurb)
    GLU.gluEndSurface(nurb)
    assert seen == [GLU.GLU_NURBS_ERROR31]


def _region(loops):
    from texgl.glu.nurbs.trim import Region
    r = Region([[("pwl", np.asarray(p, np.float32))] for p in loops])
    assert r.prepare([], None, [0, 1], [0, 1]) == 0
    return r


@pytest.mark.parametrize("seed", range(6))
def test_crossed_squares_are_covered_exactly_by_their_triangles(seed):
    """polyclip: the triangles of a square cover the region inside it (area, centroids)."""
    from texgl.glu.nurbs.polyclip import triangulate_square
    rng = np.random.default_rng(seed)
    n = 9
    ang = -np.sort(rng.uniform(0, 2 * np.pi, n))                 # clockwise hole
    rad = rng.uniform(0.15, 0.3, n)
    hole = np.stack([0.5 + rad * np.cos(ang), 0.5 + rad * np.sin(ang)], -1)
    outer = [[0.05, 0.05], [0.95, 0.05], [0.95, 0.95], [0.05, 0.95], [0.05, 0.05]]
    r = _region([outer, np.vstack([hole, hole[:1]])])
    for u0 in np.linspace(0, 0.9, 4):
        for v0 in np.linspace(0, 0.9, 4):
            u1, v1 = u0 + 0.3, v0 + 0.3
            t = triangulate_square(r.loops, r.winding, u0, u1, v0, v1)
            e1, e2 = t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]
            area = np.sum(np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])) / 2
            assert area == pytest.approx(r._region_area(u0, u1, v0, v1), rel=1e-6, abs=1e-9)
            if len(t):
                assert (r.winding(t.mean(axis=1)) > 0).all()


def test_a_rejected_call_leaves_the_renderer_as_it_was(ctx):
    nurb = GLU.gluNewNurbsRenderer()
    with pytest.raises(ValueError):
        GLU.gluNurbsSurface(nurb, [0, 0, 1, 1], [0, 0, 1, 1], np.zeros((2, 2, 2)), GL.GL_MAP2_VERTEX_3)
    assert nurb.in_surface == 0 and not nurb.quilts
    with pytest.raises(ValueError):
        GLU.gluNurbsCurve(nurb, [0, 0, 1, 1], np.zeros((2, 2)), GL.GL_MAP1_VERTEX_3)
    assert nurb.in_curve == 0 and not nurb.quilts
