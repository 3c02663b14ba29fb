"""Evaluators (spec 5.1): Bernstein evaluation against closed forms, the map
and grid state and its queries (spec 6.1.3), what glEvalCoord/glEvalPoint/
glEvalMesh emit, and every error leaving the state unchanged."""

import math

import numpy as np
import pytest

import texgl
import texgl.state.draw as state_draw
from texgl import GL
from texgl.errors import GLError
from texgl.pipeline import evaluate as E
from texgl.pipeline.modes import Primitive
from texgl.pipeline.vertex import VertexRecord


@pytest.fixture
def ctx():
    return texgl.Context(8, 8)


@pytest.fixture
def prims(ctx, monkeypatch):
    out = []

    def capture(_ctx, mode, positions, records, edges=None):
        out.append((Primitive(mode), positions.copy(), records.copy()))

    def capture_segments(_ctx, segments):     # glEvalMesh2 draws its strips as segments
        for mode, positions, records in segments:
            capture(_ctx, mode, positions, records)

    monkeypatch.setattr(state_draw, "draw", capture)
    monkeypatch.setattr(state_draw, "draw_segments", capture_segments)
    return out


def bernstein(n, i, t):
    return math.comb(n, i) * t ** i * (1 - t) ** (n - i)


RNG = np.random.default_rng(5)


# --- Bernstein evaluation (texgl.pipeline.evaluate) -----------------------------------------

@pytest.mark.parametrize("order", [1, 2, 3, 4, 7, 12])
def test_curve_matches_bernstein_sum(order):
    # spec 5.1: p(u) = sum_i B_i^n(u) R_i with n = order - 1.
    pts = RNG.uniform(-2, 2, (order, 3)).astype(np.float32)
    t = np.linspace(0, 1, 11).astype(np.float32)
    want = np.array([[sum(bernstein(order - 1, i, float(x)) * pts[i, k] for i in range(order))
                      for k in range(3)] for x in t])
    np.testing.assert_allclose(E.bezier_curve(pts, t), want, atol=2e-5)


@pytest.mark.parametrize("uorder, vorder", [(1, 1), (1, 3), (3, 1), (2, 2), (4, 4), (2, 5), (5, 3)])
def test_surface_matches_tensor_product(uorder, vorder):
    pts = RNG.uniform(-1, 1, (uorder, vorder, 4)).astype(np.float32)
    u = RNG.uniform(0, 1, 9).astype(np.float32)
    v = RNG.uniform(0, 1, 9).astype(np.float32)
    want = np.zeros((9, 4))
    for n in range(9):
        for i in range(uorder):
            for j in range(vorder):
                want[n] += bernstein(uorder - 1, i, u[n]) * bernstein(vorder - 1, j, v[n]) * pts[i, j]
    np.testing.assert_allclose(E.bezier_surface(pts, u, v), want, atol=2e-5)


@pytest.mark.parametrize("uorder, vorder", [(2, 2), (3, 3), (4, 4), (2, 4), (4, 2), (3, 5), (5, 3)])
def test_de_casteljau_point_and_derivative_directions(uorder, vorder):
    pts = RNG.uniform(-1, 1, (uorder, vorder, 3)).astype(np.float32)
    u = RNG.uniform(0.05, 0.95, 7).astype(np.float32)
    v = RNG.uniform(0.05, 0.95, 7).astype(np.float32)
    p, du, dv = E.bezier_surface_derivatives(pts, u, v)
    np.testing.assert_allclose(p, E.bezier_surface(pts, u, v), atol=2e-5)
    # Central differences of the evaluated surface give the partials' directions.
    h = 1e-3
    ddu = (E.bezier_surface(pts, u + h, v) - E.bezier_surface(pts, u - h, v)) / (2 * h)
    ddv = (E.bezier_surface(pts, u, v + h) - E.bezier_surface(pts, u, v - h)) / (2 * h)
    for got, want in ((du, ddu), (dv, ddv)):
        cos = np.sum(got * want, 1) / (np.linalg.norm(got, axis=1) * np.linalg.norm(want, axis=1))
        np.testing.assert_allclose(cos, 1.0, atol=1e-3)       # same direction (Mesa: unscaled)


def test_auto_normal_of_paraboloid():
    # z = x^2 + y^2 over [-1, 1]^2 as a biquadratic patch: along each direction the
    # quadratic Bezier with x = -1, 0, 1 and z = 1, -1, 1 is exactly z = x^2.
    xs, zs = (-1.0, 0.0, 1.0), (1.0, -1.0, 1.0)
    pts = np.array([[(xs[i], xs[j], zs[i] + zs[j]) for j in range(3)] for i in range(3)], np.float32)
    u = np.array([0.25, 0.5, 0.8], np.float32)
    v = np.array([0.5, 0.1, 0.6], np.float32)
    p, du, dv = E.bezier_surface_derivatives(pts, u, v)
    n = E.auto_normals(p, du, dv)
    x, y = 2 * u - 1, 2 * v - 1
    want = np.stack([-2 * x, -2 * y, np.ones_like(x)], 1)
    want /= np.linalg.norm(want, axis=1, keepdims=True)
    np.testing.assert_allclose(n, want, atol=1e-5)


def test_rational_auto_normal_is_radial():
    # A quarter cylinder (rational quadratic in u): the normal is perpendicular to the axis (y).
    w = math.sqrt(0.5)
    pts = np.zeros((3, 2, 4), np.float32)
    for j, y in enumerate((-1.0, 1.0)):
        pts[0, j] = (1, y, 0, 1)
        pts[1, j] = (w, y * w, w, w)
        pts[2, j] = (0, y, 1, 1)
    u = np.linspace(0.05, 0.95, 5).astype(np.float32)
    v = np.full(5, 0.3, np.float32)
    p, du, dv = E.bezier_surface_derivatives(pts, u, v)
    n = E.auto_normals(p, du, dv)
    xyz = p[:, :3] / p[:, 3:]
    np.testing.assert_allclose(np.hypot(xyz[:, 0], xyz[:, 2]), 1.0, atol=1e-5)   # on the circle
    radial = np.stack([xyz[:, 0], np.zeros(5), xyz[:, 2]], 1)
    np.testing.assert_allclose(np.abs(np.sum(n * radial, 1)), 1.0, atol=1e-5)


def test_grid_accumulates_in_float32():
    # Mesa _mesa_EvalMesh1: u = u1 + i1 * du, then u += du in GLfloat.
    du = np.float32(np.float32(1.0) / np.float32(3.0))
    got = E.grid(np.float32(0.0), du, 0, 4)
    want, u = [], np.float32(0.0)
    for _ in range(4):
        want.append(u)
        u = np.float32(u + du)
    np.testing.assert_array_equal(got, np.array(want, np.float32))
    assert E.grid(0.0, 1.0, 0, 0).size == 0


# --- map state and queries ------------------------------------------------------------------

@pytest.mark.parametrize("target, coeff", [
    # spec 5.1 / table 6.x: order 1 maps with the attribute's default value.
    (GL.GL_MAP1_COLOR_4, (1, 1, 1, 1)), (GL.GL_MAP1_NORMAL, (0, 0, 1)),
    (GL.GL_MAP1_VERTEX_4, (0, 0, 0, 1)), (GL.GL_MAP1_INDEX, (1,)),
    (GL.GL_MAP2_TEXTURE_COORD_2, (0, 0)), (GL.GL_MAP2_TEXTURE_COORD_4, (0, 0, 0, 1)),
])
def test_default_maps(ctx, target, coeff):
    np.testing.assert_array_equal(GL.glGetMapfv(target, GL.GL_COEFF), coeff)
    two = target >= GL.GL_MAP2_COLOR_4
    np.testing.assert_array_equal(GL.glGetMapiv(target, GL.GL_ORDER), (1, 1) if two else (1,))
    np.testing.assert_array_equal(GL.glGetMapdv(target, GL.GL_DOMAIN), (0, 1, 0, 1) if two else (0, 1))


def test_map1_round_trip_and_output_array(ctx):
    pts = np.array([[0.5, -0.5, 1.5], [2.5, -2.5, 0.49]], np.float32)
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, -1.5, 2.5, pts)
    np.testing.assert_array_equal(GL.glGetMapfv(GL.GL_MAP1_VERTEX_3, GL.GL_COEFF), pts.reshape(-1))
    out = np.zeros(6, np.int32)
    GL.glGetMapiv(GL.GL_MAP1_VERTEX_3, GL.GL_COEFF, out)      # PyOpenGL's form fills ``out``
    np.testing.assert_array_equal(out, (1, -1, 2, 3, -3, 0))   # Mesa IROUND: halves away from 0
    np.testing.assert_array_equal(GL.glGetMapiv(GL.GL_MAP1_VERTEX_3, GL.GL_DOMAIN), (-2, 3))
    assert GL.glGetMapiv(GL.GL_MAP1_VERTEX_3, GL.GL_ORDER)[0] == 2


def test_map2_pyopengl_and_c_forms_agree(ctx):
    pts = np.arange(2 * 3 * 4, dtype=np.float64).reshape(2, 3, 4)
    GL.glMap2d(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 2, pts)           # stride 4 > 3 components
    a = GL.glGetMapfv(GL.GL_MAP2_VERTEX_3, GL.GL_COEFF)
    np.testing.assert_array_equal(a, pts[:, :, :3].reshape(-1))
    np.testing.assert_array_equal(GL.glGetMapiv(GL.GL_MAP2_VERTEX_3, GL.GL_ORDER), (2, 3))
    # C form: glMap2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
    # here u and v swap roles through the strides.
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 4, 3, 0, 2, 12, 2, pts.reshape(-1))
    b = GL.glGetMapfv(GL.GL_MAP2_VERTEX_3, GL.GL_COEFF).reshape(3, 2, 3)
    np.testing.assert_array_equal(b, pts[:, :, :3].transpose(1, 0, 2))


def test_enables(ctx):
    for cap in (GL.GL_MAP1_VERTEX_3, GL.GL_MAP2_TEXTURE_COORD_2, GL.GL_AUTO_NORMAL):
        assert GL.glIsEnabled(cap) == 0
        GL.glEnable(cap)
        assert GL.glIsEnabled(cap) == 1
    assert ctx.state.evaluator.enabled2["texcoord2"] and ctx.state.evaluator.auto_normal


def test_grid_queries(ctx):
    GL.glMapGrid2f(4, -1.0, 3.0, 2, 0.5, 1.5)
    GL.glMapGrid1d(7, 2.0, 5.0)
    np.testing.assert_array_equal(GL.glGetFloatv(GL.GL_MAP2_GRID_DOMAIN), (-1, 3, 0.5, 1.5))
    np.testing.assert_array_equal(GL.glGetIntegerv(GL.GL_MAP2_GRID_SEGMENTS), (4, 2))
    np.testing.assert_array_equal(GL.glGetFloatv(GL.GL_MAP1_GRID_DOMAIN), (2, 5))
    assert GL.glGetIntegerv(GL.GL_MAP1_GRID_SEGMENTS) == 7
    assert GL.glGetIntegerv(GL.GL_MAX_EVAL_ORDER) == 30


# --- errors: each leaves the state as it was --------------------------------------------------

def _snapshot(ctx):
    ev = ctx.state.evaluator
    maps = [(m.points.tobytes(), m.points.shape, float(m.u1), float(m.u2)) for m in ev.map1.values()]
    maps += [(m.points.tobytes(), m.points.shape, float(m.u1), float(m.v2)) for m in ev.map2.values()]
    return maps, ev.grid1, ev.grid2


P3 = np.zeros((2, 3), np.float32)
P33 = np.zeros((2, 2, 3), np.float32)


@pytest.mark.parametrize("call, code", [
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 1.0, 1.0, P3), GL.GL_INVALID_VALUE),       # u1 == u2
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0, 1, np.zeros((0, 3))), GL.GL_INVALID_VALUE),  # order 0
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0, 1, np.zeros((31, 3))), GL.GL_INVALID_VALUE),  # > 30
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0, 1, np.zeros((2, 2))), GL.GL_INVALID_VALUE),  # stride 2 < 3
    (lambda: GL.glMap1f(GL.GL_MAP1_COLOR_4, 0, 1, 3, 2, np.zeros(8)), GL.GL_INVALID_VALUE),  # C stride
    (lambda: GL.glMap1f(GL.GL_MAP2_VERTEX_3, 0, 1, P3), GL.GL_INVALID_ENUM),
    (lambda: GL.glMap1f(GL.GL_TEXTURE_2D, 0, 1, P3), GL.GL_INVALID_ENUM),
    (lambda: GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 2, 2, P33), GL.GL_INVALID_VALUE),    # v1 == v2
    (lambda: GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 0, 0, 1, P33), GL.GL_INVALID_VALUE),
    (lambda: GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 1, np.zeros((2, 31, 3))), GL.GL_INVALID_VALUE),
    (lambda: GL.glMap2f(GL.GL_MAP2_NORMAL, 0, 1, 0, 1, np.zeros((2, 2, 2))), GL.GL_INVALID_VALUE),
    (lambda: GL.glMap2f(GL.GL_MAP1_VERTEX_3, 0, 1, 0, 1, P33), GL.GL_INVALID_ENUM),
    (lambda: GL.glMapGrid1f(0, 0.0, 1.0), GL.GL_INVALID_VALUE),
    (lambda: GL.glMapGrid2f(2, 0.0, 1.0, -1, 0.0, 1.0), GL.GL_INVALID_VALUE),
    (lambda: GL.glEvalMesh1(GL.GL_FILL, 0, 1), GL.GL_INVALID_ENUM),
    (lambda: GL.glEvalMesh2(GL.GL_TRIANGLES, 0, 1, 0, 1), GL.GL_INVALID_ENUM),
    (lambda: GL.glGetMapfv(GL.GL_MAP2_VERTEX_3, GL.GL_TEXTURE_2D), GL.GL_INVALID_ENUM),
    (lambda: GL.glGetMapiv(GL.GL_TEXTURE_2D, GL.GL_COEFF), GL.GL_INVALID_ENUM),
])
def test_errors_leave_state_unchanged(ctx, prims, call, code):
    before = _snapshot(ctx)
    with pytest.raises(GLError) as info:
        call()
    assert info.value.err == code
    assert _snapshot(ctx) == before and prims == []


def test_errors_recorded_without_error_checking(ctx, monkeypatch):
    monkeypatch.setattr(texgl.config, "ERROR_CHECKING", False)
    before = _snapshot(ctx)
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 1.0, 1.0, P3)
    assert GL.glGetError() == GL.GL_INVALID_VALUE and _snapshot(ctx) == before


def test_map_with_active_texture_not_zero_is_invalid_operation(ctx):
    # Mesa eval.c (GL 1.2.1 spec F.2.13): glMap needs ACTIVE_TEXTURE == TEXTURE0, any target.
    GL.glActiveTexture(GL.GL_TEXTURE1)
    before = _snapshot(ctx)
    for call in (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0, 1, P3),
                 lambda: GL.glMap2f(GL.GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, np.zeros((2, 2, 2)))):
        with pytest.raises(GLError) as info:
            call()
        assert info.value.err == GL.GL_INVALID_OPERATION
    assert _snapshot(ctx) == before


@pytest.mark.parametrize("call", [
    lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0, 1, P3),
    lambda: GL.glMapGrid1f(2, 0.0, 1.0),
    lambda: GL.glEvalMesh1(GL.GL_POINT, 0, 1),
    lambda: GL.glGetMapfv(GL.GL_MAP1_VERTEX_3, GL.GL_ORDER),
])
def test_inside_begin_end_is_invalid_operation(ctx, call):
    before = _snapshot(ctx)
    GL.glBegin(GL.GL_POINTS)
    call()
    with pytest.raises(GLError) as info:        # deferred to glEnd, as PyOpenGL reports it
        GL.glEnd()
    assert info.value.err == GL.GL_INVALID_OPERATION and _snapshot(ctx) == before


# --- evaluation through the GL ------------------------------------------------------------------

def _line_map():
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 2.0, 4.0, np.array([[0, 0, 0], [4, 8, 0]], np.float32))
    GL.glEnable(GL.GL_MAP1_VERTEX_3)


def test_eval_coord_uses_domain_and_keeps_current_values(ctx, prims):
    _line_map()
    GL.glMap1f(GL.GL_MAP1_COLOR_4, 2.0, 4.0, np.array([[1, 0, 0, 1], [0, 0, 1, 1]], np.float32))
    GL.glMap1f(GL.GL_MAP1_TEXTURE_COORD_2, 0.0, 1.0, np.array([[0, 0], [1, 2]], np.float32))
    GL.glEnable(GL.GL_MAP1_COLOR_4)
    GL.glEnable(GL.GL_MAP1_TEXTURE_COORD_2)
    GL.glColor4f(0.1, 0.2, 0.3, 0.4)
    GL.glBegin(GL.GL_POINTS)
    GL.glEvalCoord1f(3.0)                     # (3 - 2) / (4 - 2) = 1/2
    GL.glEvalCoord1d(2.0)
    GL.glEnd()
    (mode, pos, rec), = prims
    np.testing.assert_allclose(pos, [(2, 4, 0, 1), (0, 0, 0, 1)])
    np.testing.assert_allclose(rec[0, VertexRecord.COLOR], (0.5, 0, 0.5, 1))
    # Texture map domain [0, 1]: u = 3 maps to parameter 3 (extrapolated), padded (s, t, 0, 1).
    np.testing.assert_allclose(rec[0, VertexRecord.texcoord(0)], (3, 6, 0, 1))
    # spec 5.1: the current values are not changed by evaluation.
    np.testing.assert_allclose(GL.glGetFloatv(GL.GL_CURRENT_COLOR), (0.1, 0.2, 0.3, 0.4), atol=1e-7)
    np.testing.assert_allclose(GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS), (0, 0, 0, 1))


def test_eval_coord_without_vertex_map_emits_nothing(ctx, prims):
    GL.glMap1f(GL.GL_MAP1_COLOR_4, 0.0, 1.0, np.array([[1, 0, 0, 1], [0, 0, 1, 1]], np.float32))
    GL.glEnable(GL.GL_MAP1_COLOR_4)
    GL.glBegin(GL.GL_POINTS)
    GL.glEvalCoord1f(0.5)
    GL.glEnd()
    assert prims == []


def test_vertex4_and_texcoord4_take_precedence(ctx, prims):
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 1, np.zeros((1, 1, 3), np.float32))
    GL.glMap2f(GL.GL_MAP2_VERTEX_4, 0, 1, 0, 1, np.array([[[1, 2, 3, 2]]], np.float32))
    GL.glMap2f(GL.GL_MAP2_TEXTURE_COORD_1, 0, 1, 0, 1, np.array([[[9]]], np.float32))
    GL.glMap2f(GL.GL_MAP2_TEXTURE_COORD_4, 0, 1, 0, 1, np.array([[[5, 6, 7, 8]]], np.float32))
    for cap in (GL.GL_MAP2_VERTEX_3, GL.GL_MAP2_VERTEX_4, GL.GL_MAP2_TEXTURE_COORD_1,
                GL.GL_MAP2_TEXTURE_COORD_4):
        GL.glEnable(cap)
    GL.glBegin(GL.GL_POINTS)
    GL.glEvalCoord2f(0.3, 0.7)
    GL.glEnd()
    (mode, pos, rec), = prims
    np.testing.assert_allclose(pos[0], (1, 2, 3, 2))
    np.testing.assert_allclose(rec[0, VertexRecord.texcoord(0)], (5, 6, 7, 8))


def test_auto_normal_overrides_normal_map(ctx, prims):
    plane = np.array([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]], np.float32)   # z = 0
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 1, plane)
    GL.glMap2f(GL.GL_MAP2_NORMAL, 0, 1, 0, 1, np.array([[[1, 0, 0]]], np.float32))
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glEnable(GL.GL_MAP2_NORMAL)
    GL.glBegin(GL.GL_POINTS)
    GL.glEvalCoord2f(0.5, 0.5)
    GL.glEnd()
    np.testing.assert_allclose(prims[0][2][0, VertexRecord.NORMAL], (1, 0, 0))
    GL.glEnable(GL.GL_AUTO_NORMAL)
    GL.glBegin(GL.GL_POINTS)
    GL.glEvalCoord2f(0.5, 0.5)
    GL.glEnd()
    # dP/du = +x, dP/dv = +y: the normal is +z.
    np.testing.assert_allclose(prims[1][2][0, VertexRecord.NORMAL], (0, 0, 1))


def test_eval_mesh1(ctx, prims):
    _line_map()
    GL.glMapGrid1f(4, 2.0, 4.0)
    GL.glEvalMesh1(GL.GL_LINE, 1, 3)
    GL.glEvalMesh1(GL.GL_POINT, 0, 4)
    assert [p[0] for p in prims] == [Primitive.LINE_STRIP, Primitive.POINTS]
    np.testing.assert_allclose(prims[0][1][:, 0], (1, 2, 3))
    assert prims[1][1].shape[0] == 5


def test_eval_point_matches_grid(ctx, prims):
    _line_map()
    GL.glMapGrid1f(4, 2.0, 4.0)
    GL.glBegin(GL.GL_POINTS)
    GL.glEvalPoint1(3)             # u = 3 * 0.5 + 2
    GL.glEnd()
    np.testing.assert_allclose(prims[0][1][0], (3, 6, 0, 1))


def _plane2():
    plane = np.array([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]], np.float32)
    GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0, 1, 0, 1, plane)
    GL.glEnable(GL.GL_MAP2_VERTEX_3)
    GL.glMapGrid2f(4, 0.0, 1.0, 2, 0.0, 1.0)


def test_eval_mesh2_fill_strips(ctx, prims):
    # One TRIANGLE_STRIP per grid row: (u, v), (u, v + dv) for u = i1 .. i2 (Mesa _mesa_EvalMesh2).
    _plane2()
    GL.glEvalMesh2(GL.GL_FILL, 1, 3, 0, 2)
    assert [p[0] for p in prims] == [Primitive.TRIANGLE_STRIP] * 2
    pos = prims[0][1]
    np.testing.assert_allclose(pos[:4, :2], [(0.25, 0), (0.25, 0.5), (0.5, 0), (0.5, 0.5)])
    assert pos.shape[0] == 2 * 3
    np.testing.assert_allclose(prims[1][1][0, :2], (0.25, 0.5))


def test_eval_mesh2_line_and_point(ctx, prims):
    _plane2()
    GL.glEvalMesh2(GL.GL_LINE, 0, 4, 0, 2)
    # Rows (v constant) first, then columns (u constant).
    assert len(prims) == 3 + 5 and all(p[0] == Primitive.LINE_STRIP for p in prims)
    np.testing.assert_allclose(prims[0][1][:, 1], 0.0)
    np.testing.assert_allclose(prims[3][1][:, 0], 0.0)
    prims.clear()
    GL.glEvalMesh2(GL.GL_POINT, 0, 4, 1, 2)
    (mode, pos, rec), = prims
    assert mode == Primitive.POINTS and pos.shape[0] == 5 * 2
    np.testing.assert_allclose(pos[:5, 1], 0.5)             # rows outer, v from j1


def test_eval_mesh_without_vertex_map_draws_nothing(ctx, prims):
    GL.glMapGrid2f(4, 0.0, 1.0, 2, 0.0, 1.0)
    GL.glEvalMesh2(GL.GL_FILL, 0, 4, 0, 2)
    GL.glEvalMesh1(GL.GL_LINE, 0, 4)
    assert prims == []


def test_eval_bit_saves_enables_and_grids_not_maps(ctx):
    # spec table 6.x / Mesa: GL_EVAL_BIT holds the map enables, GL_AUTO_NORMAL and
    # the grids; the maps (order, coefficients, domain) are in no attribute group.
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0, 1, np.ones((2, 3), np.float32))
    GL.glMapGrid1f(3, 0.0, 1.0)
    GL.glPushAttrib(GL.GL_EVAL_BIT)
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0, 2, np.full((3, 3), 5.0, np.float32))
    GL.glMapGrid1f(5, 0.0, 2.0)
    GL.glEnable(GL.GL_MAP1_VERTEX_3)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    GL.glPopAttrib()
    np.testing.assert_array_equal(GL.glGetMapfv(GL.GL_MAP1_VERTEX_3, GL.GL_COEFF), np.full(9, 5.0))
    assert GL.glGetIntegerv(GL.GL_MAP1_GRID_SEGMENTS) == 3
    assert GL.glIsEnabled(GL.GL_MAP1_VERTEX_3) == 0 and GL.glIsEnabled(GL.GL_AUTO_NORMAL) == 0
