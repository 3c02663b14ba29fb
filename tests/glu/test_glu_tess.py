"""The GLU tessellator without Mesa: bad input, PyOpenGL's call forms, GL entry points
as callbacks.  (Callback sequences against libGLU: test_glu_tess_mesa.py.)"""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest

from texgl import GLU
from texgl.errors import ArgumentTypeError, ArgumentValueError

STAR = [(math.cos(4 * math.pi * i / 5), math.sin(4 * math.pi * i / 5), 0.0) for i in range(5)]
SQUARE = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0)]


class Recorder:
    """A tessellator with recording callbacks."""

    def __init__(self):
        self.tess = GLU.gluNewTess()
        self.events = []
        t = self.tess
        GLU.gluTessCallback(t, GLU.GLU_TESS_BEGIN, lambda k: self.events.append(("begin", k)))
        GLU.gluTessCallback(t, GLU.GLU_TESS_VERTEX, lambda d: self.events.append(("vertex", d)))
        GLU.gluTessCallback(t, GLU.GLU_TESS_END, lambda: self.events.append(("end",)))
        GLU.gluTessCallback(t, GLU.GLU_TESS_ERROR, lambda e: self.events.append(("error", e)))
        GLU.gluTessCallback(t, GLU.GLU_TESS_COMBINE, lambda c, d, w: tuple(c))

    def polygon(self, *contours):
        t = self.tess
        GLU.gluTessBeginPolygon(t, None)
        for c in contours:
            GLU.gluTessBeginContour(t)
            for i, p in enumerate(c):
                GLU.gluTessVertex(t, p, i)
            GLU.gluTessEndContour(t)
        GLU.gluTessEndPolygon(t)
        out, self.events = self.events, []
        return out

    def errors(self):
        out = [e[1] for e in self.events if e[0] == "error"]
        self.events = []
        return out


@pytest.fixture
def rec():
    return Recorder()


# --- properties ----------------------------------------------------------------------------

def test_defaults():
    t = GLU.gluNewTess()
    assert GLU.gluGetTessProperty(t, GLU.GLU_TESS_WINDING_RULE) == GLU.GLU_TESS_WINDING_ODD
    assert GLU.gluGetTessProperty(t, GLU.GLU_TESS_BOUNDARY_ONLY) == 0.0
    assert GLU.gluGetTessProperty(t, GLU.GLU_TESS_TOLERANCE) == 0.0


@pytest.mark.parametrize("rule", ["GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO",
                                  "GLU_TESS_WINDING_POSITIVE", "GLU_TESS_WINDING_NEGATIVE",
                                  "GLU_TESS_WINDING_ABS_GEQ_TWO"])
def test_every_winding_rule_round_trips(rec, rule):
    GLU.gluTessProperty(rec.tess, GLU.GLU_TESS_WINDING_RULE, getattr(GLU, rule))
    assert GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_WINDING_RULE) == getattr(GLU, rule)
    assert rec.errors() == []


def test_unknown_property_is_invalid_enum_and_changes_nothing(rec):
    GLU.gluTessProperty(rec.tess, 100199, 1.0)
    assert rec.errors() == [GLU.GLU_INVALID_ENUM]
    assert GLU.gluGetTessProperty(rec.tess, 100199) == 0.0
    assert rec.errors() == [GLU.GLU_INVALID_ENUM]
    assert GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_BOUNDARY_ONLY) == 0.0
    assert GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_WINDING_RULE) == GLU.GLU_TESS_WINDING_ODD


@pytest.mark.parametrize("which, value", [("GLU_TESS_TOLERANCE", 1.5), ("GLU_TESS_TOLERANCE", -0.1),
                                          ("GLU_TESS_TOLERANCE", float("nan")),
                                          ("GLU_TESS_WINDING_RULE", 100130.5),
                                          ("GLU_TESS_WINDING_RULE", float("inf"))])
def test_bad_property_value_is_invalid_value_and_changes_nothing(rec, which, value):
    GLU.gluTessProperty(rec.tess, getattr(GLU, which), value)
    assert rec.errors() == [GLU.GLU_INVALID_VALUE]
    assert GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_TOLERANCE) == 0.0
    assert GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_WINDING_RULE) == GLU.GLU_TESS_WINDING_ODD


def test_integral_unknown_winding_rule_falls_through_to_boundary_only_as_in_libglu(rec):
    """tess.c's switch has no break there; Mesa does the same (see the Mesa case "properties")."""
    GLU.gluTessProperty(rec.tess, GLU.GLU_TESS_WINDING_RULE, 5)
    assert rec.errors() == []
    assert GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_WINDING_RULE) == GLU.GLU_TESS_WINDING_ODD
    assert GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_BOUNDARY_ONLY) == 1.0


def test_get_tess_property_into_a_ctypes_double_or_array(rec):
    GLU.gluTessProperty(rec.tess, GLU.GLU_TESS_TOLERANCE, 0.5)
    d = ctypes.c_double()
    assert GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_TOLERANCE, ctypes.byref(d)) is None
    assert d.value == 0.5
    arr = (ctypes.c_double * 1)()
    GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_TOLERANCE, arr)
    assert arr[0] == 0.5
    a = np.zeros(1)
    GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_TOLERANCE, a)
    assert a[0] == 0.5
    with pytest.raises(TypeError, match="data"):
        GLU.gluGetTessProperty(rec.tess, GLU.GLU_TESS_TOLERANCE, "x")


def test_property_arguments_of_the_wrong_type(rec):
    with pytest.raises(TypeError, match="which"):
        GLU.gluTessProperty(rec.tess, "GLU_TESS_TOLERANCE", 0.5)
    with pytest.raises(TypeError, match="data"):
        GLU.gluTessProperty(rec.tess, GLU.GLU_TESS_TOLERANCE, "half")
    with pytest.raises(TypeError, match="valueY"):
        GLU.gluTessNormal(rec.tess, 0, None, 1)
    assert rec.tess.normal == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("fn, args", [("gluTessBeginPolygon", (None,)), ("gluTessBeginContour", ()),
                                      ("gluTessVertex", ((0, 0, 0), 1)), ("gluTessEndContour", ()),
                                      ("gluTessEndPolygon", ()), ("gluDeleteTess", ()),
                                      ("gluTessCallback", (GLU.GLU_TESS_BEGIN, None)),
                                      ("gluTessProperty", (GLU.GLU_TESS_TOLERANCE, 0.0)),
                                      ("gluGetTessProperty", (GLU.GLU_TESS_TOLERANCE,)),
                                      ("gluTessNormal", (0, 0, 1)), ("gluBeginPolygon", ()),
                                      ("gluNextContour", (GLU.GLU_EXTERIOR,)), ("gluEndPolygon", ())])
def test_not_a_tessellator(fn, args):
    with pytest.raises(ArgumentTypeError, match="tess"):
        getattr(GLU, fn)(GLU.gluNewQuadric(), *args)


# --- callbacks -----------------------------------------------------------------------------

def test_unknown_callback_type_is_a_value_error_and_changes_nothing(rec):
    """PyOpenGL refuses it with ValueError before libGLU sees it."""
    before = dict(rec.tess.callbacks)
    with pytest.raises(ArgumentValueError, match="which"):
        GLU.gluTessCallback(rec.tess, 100199, lambda *a: None)
    with pytest.raises(ValueError, match="which"):
        GLU.gluTessCallback(rec.tess, GLU.GLU_TESS_WINDING_RULE, lambda *a: None)
    assert rec.tess.callbacks == before


def test_non_callable_callback_is_a_type_error_and_changes_nothing(rec):
    with pytest.raises(ArgumentTypeError, match="function"):
        GLU.gluTessCallback(rec.tess, GLU.GLU_TESS_VERTEX, 42)
    assert rec.polygon(SQUARE)[1] == ("vertex", 0)


def test_none_clears_a_callback(rec):
    GLU.gluTessCallback(rec.tess, GLU.GLU_TESS_VERTEX, None)
    assert [e[0] for e in rec.polygon(SQUARE)] == ["begin", "end"]


def test_legacy_callback_names_are_the_tess_ones():
    assert (GLU.GLU_BEGIN, GLU.GLU_VERTEX, GLU.GLU_END, GLU.GLU_ERROR, GLU.GLU_EDGE_FLAG) == (
        GLU.GLU_TESS_BEGIN, GLU.GLU_TESS_VERTEX, GLU.GLU_TESS_END, GLU.GLU_TESS_ERROR,
        GLU.GLU_TESS_EDGE_FLAG)


def test_combine_receives_pyopengls_arguments(rec):
    seen = []

    def combine(coords, data, weights):
        seen.append((coords, data, weights))
        return "new"

    GLU.gluTessCallback(rec.tess, GLU.GLU_TESS_COMBINE, combine)
    rec.polygon([(0, 0, 0), (2, 2, 0), (2, 0, 0), (0, 2, 0)])      # a bow-tie
    coords, data, weights = seen[0]
    assert coords.dtype == np.float64 and coords.shape == (3,)
    np.testing.assert_allclose(coords, [1, 1, 0])
    assert weights.dtype == np.float32 and weights.shape == (4,)
    assert isinstance(data, list) and len(data) == 4


def test_edge_flag_forces_separate_triangles(rec):
    GLU.gluTessCallback(rec.tess, GLU.GLU_TESS_EDGE_FLAG, lambda f: rec.events.append(("edge", f)))
    out = rec.polygon(SQUARE)
    assert out[0] == ("begin", 4) and ("edge", 1) in out
    GLU.gluTessCallback(rec.tess, GLU.GLU_TESS_EDGE_FLAG, None)
    assert rec.polygon(SQUARE)[0] == ("begin", 6)


def test_callback_exception_propagates_and_leaves_the_tessellator_dormant(rec):
    def boom(d):
        raise RuntimeError("from the callback")

    GLU.gluTessCallback(rec.tess, GLU.GLU_TESS_VERTEX, boom)
    GLU.gluTessBeginPolygon(rec.tess, None)
    GLU.gluTessBeginContour(rec.tess)
    for p in SQUARE:
        GLU.gluTessVertex(rec.tess, p, p)
    GLU.gluTessEndContour(rec.tess)
    with pytest.raises(RuntimeError, match="from the callback"):
        GLU.gluTessEndPolygon(rec.tess)
    rec.events = []
    GLU.gluTessCallback(rec.tess, GLU.GLU_TESS_VERTEX, lambda d: rec.events.append(("vertex", d)))
    assert [e for e in rec.polygon(SQUARE) if e[0] == "error"] == []


def test_pyopengl_method_forms(rec):
    rec.tess.addCallback(GLU.GLU_TESS_VERTEX, lambda d: rec.events.append(("v", d)))
    rec.tess.gluTessBeginPolygon(None)
    GLU.gluTessBeginContour(rec.tess)
    for p in SQUARE:
        rec.tess.gluTessVertex(p, p)
    GLU.gluTessEndContour(rec.tess)
    GLU.gluTessEndPolygon(rec.tess)
    assert [e[1] for e in rec.events if e[0] == "v"] == SQUARE


# --- vertices and call order -------------------------------------------------------------------

@pytest.mark.parametrize("location", [(0, 0), (0, 0, 0, 1), [], np.zeros((2, 2))])
def test_vertex_of_the_wrong_length_is_a_value_error_and_adds_nothing(rec, location):
    GLU.gluTessBeginPolygon(rec.tess, None)
    GLU.gluTessBeginContour(rec.tess)
    GLU.gluTessVertex(rec.tess, SQUARE[0], 0)
    with pytest.raises(ArgumentValueError, match="location"):
        GLU.gluTessVertex(rec.tess, location, "bad")
    for i, p in enumerate(SQUARE[1:]):
        GLU.gluTessVertex(rec.tess, p, i + 1)
    GLU.gluTessEndContour(rec.tess)
    GLU.gluTessEndPolygon(rec.tess)
    assert [e[1] for e in rec.events if e[0] == "vertex"] == [0, 1, 2, 3]


@pytest.mark.parametrize("location", ["abc", None, (1, "x", 2), object()])
def test_vertex_that_is_not_numbers_is_a_type_error(rec, location):
    with pytest.raises(ArgumentTypeError, match="location"):
        GLU.gluTessVertex(rec.tess, location, 0)
    assert rec.errors() == []          # nothing reached the state machine


@pytest.mark.parametrize("location", [(1.0, 2.0, 3.0), [1, 2, 3], np.array([1.0, 2.0, 3.0]),
                                      (ctypes.c_double * 3)(1, 2, 3), np.array([[1, 2, 3]], np.float32)])
def test_vertex_location_forms(rec, location):
    GLU.gluTessBeginPolygon(rec.tess, None)
    GLU.gluTessBeginContour(rec.tess)
    GLU.gluTessVertex(rec.tess, location, "v")
    assert rec.tess.cache[0][0] == [1.0, 2.0, 3.0]


def test_out_of_order_calls_report_the_missing_ones(rec):
    GLU.gluTessVertex(rec.tess, (0, 0, 0), 0)
    assert rec.errors() == [GLU.GLU_TESS_MISSING_BEGIN_POLYGON, GLU.GLU_TESS_MISSING_BEGIN_CONTOUR]
    GLU.gluTessBeginPolygon(rec.tess, None)
    assert rec.errors() == [GLU.GLU_TESS_MISSING_END_CONTOUR, GLU.GLU_TESS_MISSING_END_POLYGON]
    GLU.gluTessEndContour(rec.tess)
    assert rec.errors() == [GLU.GLU_TESS_MISSING_BEGIN_CONTOUR]
    GLU.gluDeleteTess(rec.tess)
    assert rec.errors() == [GLU.GLU_TESS_MISSING_END_POLYGON]


def test_intersection_without_combine_is_need_combine_and_draws_nothing(rec):
    GLU.gluTessCallback(rec.tess, GLU.GLU_TESS_COMBINE, None)
    out = rec.polygon(STAR)
    assert out == [("error", GLU.GLU_TESS_NEED_COMBINE_CALLBACK)]


def test_huge_coordinates_are_clamped_with_coord_too_large(rec):
    out = rec.polygon([(0, 0, 0), (1e200, 0, 0), (0, 1, 0)])
    assert out[0] == ("error", GLU.GLU_TESS_COORD_TOO_LARGE)


def test_error_strings():
    assert GLU.gluErrorString(GLU.GLU_TESS_NEED_COMBINE_CALLBACK) == b"need combine callback"
    assert GLU.gluErrorString(GLU.GLU_TESS_MISSING_BEGIN_POLYGON).startswith(b"gluTessBeginPolygon")


# --- GL entry points as callbacks ---------------------------------------------------------------

@pytest.mark.parametrize("rule, centre_filled", [("GLU_TESS_WINDING_ODD", False),
                                                  ("GLU_TESS_WINDING_NONZERO", True)])
def test_gl_entry_points_as_callbacks_draw_the_star(rule, centre_filled):
    """gluTessCallback(tess, GLU_TESS_VERTEX, glVertex3dv) as in the demos."""
    import texgl
    from texgl import GL
    ctx = texgl.Context(32, 32)
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glColor3f(1, 1, 1)
    tess = GLU.gluNewTess()
    GLU.gluTessCallback(tess, GLU.GLU_TESS_BEGIN, GL.glBegin)
    GLU.gluTessCallback(tess, GLU.GLU_TESS_VERTEX, GL.glVertex3dv)
    GLU.gluTessCallback(tess, GLU.GLU_TESS_END, GL.glEnd)
    GLU.gluTessCallback(tess, GLU.GLU_TESS_EDGE_FLAG, GL.glEdgeFlag)
    GLU.gluTessCallback(tess, GLU.GLU_TESS_COMBINE, lambda c, d, w: c)
    GLU.gluTessProperty(tess, GLU.GLU_TESS_WINDING_RULE, getattr(GLU, rule))
    GLU.gluTessBeginPolygon(tess, None)
    GLU.gluTessBeginContour(tess)
    for p in STAR:
        GLU.gluTessVertex(tess, p, p)
    GLU.gluTessEndContour(tess)
    GLU.gluTessEndPolygon(tess)
    GLU.gluDeleteTess(tess)
    img = ctx.image()
    assert GL.glGetError() == GL.GL_NO_ERROR
    assert bool(img[16, 16, 0] > 0) == centre_filled
    assert img[16, 16 + 12, 0] > 0          # a point of the star is drawn either way
