"""Evaluators (spec 5.1): glMap1/2, glMapGrid1/2, glEvalCoord1/2, glEvalPoint1/2,
glEvalMesh1/2 and glGetMap.

Conventions taken from Mesa (``src/mesa/main/eval.c``, ``src/mesa/main/draw.c``
``_mesa_EvalMesh1/2``, ``src/mesa/vbo/vbo_exec_eval.c``, ``vbo_exec_api.c``):

* Control points and domains are stored as float32 (the d entry points
  convert first); a point is evaluated at ``(u - u1) * (1 / (u2 - u1))``.
* glMap validates in Mesa's order: u1 == u2 (and v1 == v2), the orders
  (1..GL_MAX_EVAL_ORDER), the target (INVALID_ENUM), the strides (< k is
  INVALID_VALUE), then GL_ACTIVE_TEXTURE must be unit 0 (INVALID_OPERATION,
  spec F.2.13 of GL 1.2.1) for every target.
* Evaluated colour, normal and texture coordinate (unit 0) replace the
  current values for that vertex only: the current values are not updated
  (spec 5.1; Mesa saves and restores them around the evaluation).  Without
  an enabled vertex map glEvalCoord does nothing.  Texture coordinates from
  an n-component map are padded with (0, 0, 1) like glTexCoordn.
* GL_AUTO_NORMAL (2D maps only) overrides an enabled normal map.  Deliberate
  Mesa match: the derivatives are taken with respect to the [0, 1]
  parameters, so a map with u2 < u1 does not flip the normal.
* glEvalMesh grid coordinates are accumulated in float32
  (``u = u1 + i1 * du``, then ``u += du``); GL_FILL draws one triangle strip
  per grid row with the vertices (u, v), (u, v + dv) for each u, GL_LINE the
  row line strips and then the column line strips, GL_POINT one batch of
  points, rows outer.  glEvalPoint computes ``i * du + u1`` directly.
* glGetMapiv rounds coefficients and domains to the nearest integer, halves
  away from zero (Mesa's IROUND).

PyOpenGL forms: ``glMap1f(target, u1, u2, points)`` takes points shaped
(order, stride) and ``glMap2f(target, u1, u2, v1, v2, points)`` points shaped
(uorder, vorder, stride); the C forms with explicit strides and orders are
accepted too.  ``glGetMap*v(target, query, v=None)`` returns the values and,
like PyOpenGL, also fills ``v`` when it is a NumPy array.
"""

from __future__ import annotations

import numpy as np

from ..pipeline import evaluate as E
from ..pipeline.modes import Primitive
from ..pipeline.vertex import VertexRecord
from ..state.evaluator import ATTRIBUTES, MAX_EVAL_ORDER
from ..errors import ArgumentValueError
from . import _check as V
from . import _context as C
from . import constants as K
from ._get_registry import getters

F32 = np.float32

_NAMES = ("VERTEX_3", "VERTEX_4", "INDEX", "COLOR_4", "NORMAL", "TEXTURE_COORD_1",
          "TEXTURE_COORD_2", "TEXTURE_COORD_3", "TEXTURE_COORD_4")
_KEYS = ("vertex3", "vertex4", "index", "color4", "normal", "texcoord1", "texcoord2",
         "texcoord3", "texcoord4")
TARGETS1 = {int(getattr(K, f"GL_MAP1_{n}")): key for n, key in zip(_NAMES, _KEYS)}
TARGETS2 = {int(getattr(K, f"GL_MAP2_{n}")): key for n, key in zip(_NAMES, _KEYS)}

_COEFF, _ORDER, _DOMAIN = int(K.GL_COEFF), int(K.GL_ORDER), int(K.GL_DOMAIN)


def _state():
    return C.current().state.evaluator


# --- glMap1 / glMap2 ---------------------------------------------------------------

def _flat(points) -> np.ndarray:
    try:
        arr = np.asarray(points, np.float64)
    except Exception:
        raise TypeError("control points must be a numeric array") from None
    return arr


def _gather(flat: np.ndarray, index: np.ndarray, op: str) -> np.ndarray:
    if flat.size and index.size and index.max() >= flat.size:
        raise ArgumentValueError(op, "points", None, message=(
            f"{op}: argument 'points' is too short for its orders and strides "
            f"({flat.size} values, {int(index.max()) + 1} needed)"))
    return flat[index] if flat.size else np.zeros(index.shape)


def _check_extent(op, flat, last_index):
    """The control points must reach index ``last_index`` (checked before indexing)."""
    if flat.size and last_index >= flat.size:
        raise ArgumentValueError(op, "points", None, message=(
            f"{op}: argument 'points' is too short for its orders and strides "
            f"({flat.size} values, {last_index + 1} needed)"))


def _map1(op, target, u1, u2, rest):
    if len(rest) == 1:
        arr = _flat(rest[0])
        if arr.ndim == 1:
            arr = arr.reshape(-1, 1)
        order = arr.shape[0]
        stride = arr.shape[1]                       # PyOpenGL: ustride = dims[1]
        data = arr.reshape(-1)
    elif len(rest) == 3:
        stride, order = V.integer(op, "stride", rest[0]), V.integer(op, "order", rest[1])
        data = _flat(rest[2]).reshape(-1)
    else:
        raise TypeError(f"{op}(target, u1, u2, points) or {op}(target, u1, u2, stride, order, points)")
    args = (target, u1, u2, *rest)
    if not C.outside_begin_end(op, args):
        return
    fu1, fu2 = F32(u1), F32(u2)
    if fu1 == fu2:
        return C.invalid_value(op, *args, hint="u1 == u2")
    if not 1 <= order <= MAX_EVAL_ORDER:
        return C.invalid_value(op, *args, hint=f"order {order} outside 1..{MAX_EVAL_ORDER}")
    key = TARGETS1.get(int(target))
    if key is None:
        return C.invalid_enum(op, *args)
    k = ATTRIBUTES[key][0]
    if stride < k or stride > V.GLINT_MAX:
        return C.invalid_value(op, *args, hint=f"stride {stride} < {k} components")
    st = C.current().state
    if st.texture.active_unit != 0:
        return C.invalid_operation(op, *args, hint="GL_ACTIVE_TEXTURE is not GL_TEXTURE0")
    _check_extent(op, data, (order - 1) * stride + k - 1)
    index = np.arange(order)[:, None] * stride + np.arange(k)[None, :]
    pts = _gather(data, index, op).astype(F32)
    m = st.evaluator.map1[key]
    m.points, m.u1, m.u2 = pts, fu1, fu2


def _map2(op, target, args):
    if len(args) == 5:
        u1, u2, v1, v2, points = args
        arr = _flat(points)
        if arr.ndim == 2:
            arr = arr[:, :, None]
        if arr.ndim < 3:
            raise ValueError(f"{op}: points must be shaped (uorder, vorder, components)")
        uorder, vorder = arr.shape[0], arr.shape[1]
        vstride = arr.shape[2]                      # PyOpenGL: vstride = dims[2]
        ustride = vstride * vorder
        data = arr.reshape(-1)
    elif len(args) == 9:
        u1, u2, ustride, uorder, v1, v2, vstride, vorder, points = args
        ustride, uorder = V.integer(op, "ustride", ustride), V.integer(op, "uorder", uorder)
        vstride, vorder = V.integer(op, "vstride", vstride), V.integer(op, "vorder", vorder)
        data = _flat(points).reshape(-1)
    else:
        raise TypeError(f"{op}(target, u1, u2, v1, v2, points) or "
                        f"{op}(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)")
    all_args = (target, *args)
    if not C.outside_begin_end(op, all_args):
        return
    fu1, fu2, fv1, fv2 = F32(u1), F32(u2), F32(v1), F32(v2)
    if fu1 == fu2:
        return C.invalid_value(op, *all_args, hint="u1 == u2")
    if fv1 == fv2:
        return C.invalid_value(op, *all_args, hint="v1 == v2")
    if not 1 <= uorder <= MAX_EVAL_ORDER:
        return C.invalid_value(op, *all_args, hint=f"uorder {uorder} outside 1..{MAX_EVAL_ORDER}")
    if not 1 <= vorder <= MAX_EVAL_ORDER:
        return C.invalid_value(op, *all_args, hint=f"vorder {vorder} outside 1..{MAX_EVAL_ORDER}")
    key = TARGETS2.get(int(target))
    if key is None:
        return C.invalid_enum(op, *all_args)
    k = ATTRIBUTES[key][0]
    if ustride < k or vstride < k or max(ustride, vstride) > V.GLINT_MAX:
        return C.invalid_value(op, *all_args, hint=f"stride < {k} components")
    st = C.current().state
    if st.texture.active_unit != 0:
        return C.invalid_operation(op, *all_args, hint="GL_ACTIVE_TEXTURE is not GL_TEXTURE0")
    _check_extent(op, data, (uorder - 1) * ustride + (vorder - 1) * vstride + k - 1)
    index = (np.arange(uorder)[:, None, None] * ustride + np.arange(vorder)[None, :, None] * vstride
             + np.arange(k)[None, None, :])
    pts = _gather(data, index, op).astype(F32)
    m = st.evaluator.map2[key]
    m.points, m.u1, m.u2, m.v1, m.v2 = pts, fu1, fu2, fv1, fv2


def glMap1f(target, u1, u2, *rest):
    """Define a one-dimensional map (spec 5.1).

    ``glMap1f(target, u1, u2, points)`` with points shaped (order, stride)
    (PyOpenGL's form), or ``glMap1f(target, u1, u2, stride, order, points)``.
    """
    _map1("glMap1f", target, u1, u2, rest)


def glMap1d(target, u1, u2, *rest):
    _map1("glMap1d", target, u1, u2, rest)


def glMap2f(target, *args):
    """Define a two-dimensional map (spec 5.1).

    ``glMap2f(target, u1, u2, v1, v2, points)`` with points shaped
    (uorder, vorder, stride) (PyOpenGL's form), or the C form
    ``glMap2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)``.
    """
    _map2("glMap2f", target, args)


def glMap2d(target, *args):
    _map2("glMap2d", target, args)


# --- glMapGrid ------------------------------------------------------------------------

def glMapGrid1f(un, u1, u2):
    """Define the grid glEvalMesh1/glEvalPoint1 walk (spec 5.1)."""
    args = (un, u1, u2)
    if not C.outside_begin_end("glMapGrid1f", args):
        return
    n = V.integer("glMapGrid1f", "un", un)
    if not 1 <= n <= V.GLINT_MAX:
        return C.invalid_value("glMapGrid1f", *args)
    _state().grid1 = (n, F32(u1), F32(u2))


glMapGrid1d = glMapGrid1f


def glMapGrid2f(un, u1, u2, vn, v1, v2):
    """Define the grid glEvalMesh2/glEvalPoint2 walk (spec 5.1)."""
    args = (un, u1, u2, vn, v1, v2)
    if not C.outside_begin_end("glMapGrid2f", args):
        return
    nu, nv = V.integer("glMapGrid2f", "un", un), V.integer("glMapGrid2f", "vn", vn)
    if not (1 <= nu <= V.GLINT_MAX and 1 <= nv <= V.GLINT_MAX):
        return C.invalid_value("glMapGrid2f", *args)
    _state().grid2 = (nu, F32(u1), F32(u2), nv, F32(v1), F32(v2))


glMapGrid2d = glMapGrid2f


# --- evaluation ------------------------------------------------------------------------

def evaluate(st, u, v=None):
    """Evaluate the enabled maps at parameters (u[, v]).

    Parameters
    ----------
    st : GLState
    u, v : numpy.ndarray
        float32 (n,) map-domain coordinates; ``v`` None for the 1D maps.

    Returns
    -------
    (positions, records) or None
        float64 (n, 4) object positions and float32 (n, VertexRecord.WIDTH)
        records (the current attributes with the evaluated ones replaced),
        or None when no vertex map is enabled (nothing is generated).
    """
    ev = st.evaluator
    dims = 1 if v is None else 2
    maps = ev.active(dims)
    vmap = maps.get("vertex")
    if vmap is None:
        return None
    u = np.asarray(u, F32).reshape(-1)
    n = u.shape[0]
    if dims == 2:
        v = np.asarray(v, F32).reshape(-1)
    records = np.empty((n, VertexRecord.WIDTH), F32)
    records[:] = np.asarray(st.current.record(), F32)

    def value(m):
        if dims == 1:
            return E.bezier_curve(m.points, E.domain_parameter(u, m.u1, m.u2))
        return E.bezier_surface(m.points, E.domain_parameter(u, m.u1, m.u2),
                                E.domain_parameter(v, m.v1, m.v2))

    if "color" in maps:
        records[:, VertexRecord.COLOR] = value(maps["color"])
    if "normal" in maps:
        records[:, VertexRecord.NORMAL] = value(maps["normal"])
    if "texcoord" in maps:
        tc = value(maps["texcoord"])
        k = tc.shape[1]
        block = np.empty((n, 4), F32)
        block[:] = (0.0, 0.0, 0.0, 1.0)
        block[:, :k] = tc
        records[:, VertexRecord.texcoord(0)] = block
    if dims == 2 and ev.auto_normal:
        uu = E.domain_parameter(u, vmap.u1, vmap.u2)
        vv = E.domain_parameter(v, vmap.v1, vmap.v2)
        p, du, dv = E.bezier_surface_derivatives(vmap.points, uu, vv)
        records[:, VertexRecord.NORMAL] = E.auto_normals(p, du, dv)
    else:
        p = value(vmap)
    positions = np.zeros((n, 4), np.float64)
    positions[:, 3] = 1.0
    positions[:, : p.shape[1]] = p
    return positions, records


def _emit(op, u, v=None):
    st = C.current().state
    got = evaluate(st, np.array([u], F32), None if v is None else np.array([v], F32))
    if got is None or st.batch is None:
        # No vertex map: no vertex.  Outside glBegin/glEnd a vertex has no effect.
        return
    positions, records = got
    st.batch.add(positions[0].tolist(), records[0].tolist())


def _scalar(op, v, n):
    vals = np.asarray(v, np.float64).reshape(-1)
    if vals.size < n:
        raise ValueError(f"{op} expects {n} values, got {vals.size}")
    return vals[:n].tolist()


def glEvalCoord1f(u):
    """Evaluate the enabled 1D maps at u (spec 5.1)."""
    _emit("glEvalCoord1f", F32(u))


def glEvalCoord1d(u):
    _emit("glEvalCoord1d", F32(u))


def glEvalCoord1fv(u):
    _emit("glEvalCoord1fv", F32(_scalar("glEvalCoord1fv", u, 1)[0]))


def glEvalCoord1dv(u):
    _emit("glEvalCoord1dv", F32(_scalar("glEvalCoord1dv", u, 1)[0]))


def glEvalCoord2f(u, v):
    """Evaluate the enabled 2D maps at (u, v) (spec 5.1)."""
    _emit("glEvalCoord2f", F32(u), F32(v))


def glEvalCoord2d(u, v):
    _emit("glEvalCoord2d", F32(u), F32(v))


def glEvalCoord2fv(u):
    a, b = _scalar("glEvalCoord2fv", u, 2)
    _emit("glEvalCoord2fv", F32(a), F32(b))


def glEvalCoord2dv(u):
    a, b = _scalar("glEvalCoord2dv", u, 2)
    _emit("glEvalCoord2dv", F32(a), F32(b))


def _step(n, a, b):
    return F32(F32(b - a) / F32(n))


def glEvalPoint1(i):
    """glEvalCoord1 at grid point i: u = i * du + u1 (spec 5.1)."""
    un, u1, u2 = _state().grid1
    i = V.integer("glEvalPoint1", "i", i)
    _emit("glEvalPoint1", F32(F32(i) * _step(un, u1, u2) + u1))


def glEvalPoint2(i, j):
    """glEvalCoord2 at grid point (i, j) (spec 5.1)."""
    un, u1, u2, vn, v1, v2 = _state().grid2
    i, j = V.integer("glEvalPoint2", "i", i), V.integer("glEvalPoint2", "j", j)
    u = F32(F32(i) * _step(un, u1, u2) + u1)
    v = F32(F32(j) * _step(vn, v1, v2) + v1)
    _emit("glEvalPoint2", u, v)


def _draw(ctx, prim, positions, records):
    from ..state.draw import draw
    draw(ctx, prim, positions, records)


def _grid_range(op, args, a, b, name_a, name_b):
    """Grid points a..b as (first, count), or None after INVALID_VALUE (outside GLint)."""
    a, b = V.integer(op, name_a, a), V.integer(op, name_b, b)
    if not (V.GLINT_MIN <= a <= V.GLINT_MAX and V.GLINT_MIN <= b <= V.GLINT_MAX):
        C.invalid_value(op, *args, hint="grid indices outside GLint")
        return None
    return a, max(b - a + 1, 0)


def glEvalMesh1(mode, i1, i2):
    """Evaluate the 1D maps over grid points i1..i2 as points or a line strip (spec 5.1)."""
    args = (mode, i1, i2)
    if not C.outside_begin_end("glEvalMesh1", args):
        return
    prim = {int(K.GL_POINT): Primitive.POINTS, int(K.GL_LINE): Primitive.LINE_STRIP}.get(int(mode))
    if prim is None:
        return C.invalid_enum("glEvalMesh1", *args)
    r = _grid_range("glEvalMesh1", args, i1, i2, "i1", "i2")
    if r is None or not V.fits("glEvalMesh1", args, r[1] * V.VERTEX_BYTES,
                               f"a mesh of {r[1]} points"):
        return
    ctx = C.current()
    st = ctx.state
    un, u1, u2 = st.evaluator.grid1
    u = E.grid(u1, _step(un, u1, u2), r[0], r[1])
    got = evaluate(st, u) if u.size else None
    if got is not None:
        _draw(ctx, prim, *got)


def glEvalMesh2(mode, i1, i2, j1, j2):
    """Evaluate the 2D maps over the grid rectangle [i1, i2] x [j1, j2] (spec 5.1)."""
    args = (mode, i1, i2, j1, j2)
    if not C.outside_begin_end("glEvalMesh2", args):
        return
    m = int(mode)
    if m not in (int(K.GL_POINT), int(K.GL_LINE), int(K.GL_FILL)):
        return C.invalid_enum("glEvalMesh2", *args)
    ri = _grid_range("glEvalMesh2", args, i1, i2, "i1", "i2")
    rj = _grid_range("glEvalMesh2", args, j1, j2, "j1", "j2")
    if ri is None or rj is None:
        return
    # Points, plus one strip per row (and per column for GL_LINE).
    nbytes = ri[1] * rj[1] * V.VERTEX_BYTES + (ri[1] + rj[1]) * V.SEGMENT_BYTES
    if not V.fits("glEvalMesh2", args, nbytes, f"a {ri[1]}x{rj[1]} mesh"):
        return
    ctx = C.current()
    st = ctx.state
    un, u1, u2, vn, v1, v2 = st.evaluator.grid2
    u = E.grid(u1, _step(un, u1, u2), ri[0], ri[1])
    v = E.grid(v1, _step(vn, v1, v2), rj[0], rj[1])
    nu, nv = u.size, v.size
    if nu == 0 or nv == 0:
        return
    uu = np.broadcast_to(u[None, :], (nv, nu)).reshape(-1)
    vv = np.broadcast_to(v[:, None], (nv, nu)).reshape(-1)
    got = evaluate(st, uu, vv)
    if got is None:
        return
    pos, rec = got
    idx = np.arange(nv * nu).reshape(nv, nu)          # idx[j, i]: row j (v), column i (u)
    if m == int(K.GL_POINT):
        _draw(ctx, Primitive.POINTS, pos, rec)
        return
    # One strip per row (and per column), in Mesa's order; drawn as consecutive
    # segments (state.draw.draw_segments: the same as one draw per strip, in
    # fewer pipeline passes).
    if m == int(K.GL_LINE):
        strips = [(Primitive.LINE_STRIP, idx[j]) for j in range(nv)]
        strips += [(Primitive.LINE_STRIP, idx[:, i]) for i in range(nu)]
    else:
        strips = [(Primitive.TRIANGLE_STRIP, np.stack([idx[j], idx[j + 1]], axis=1).reshape(-1))
                  for j in range(nv - 1)]                 # (u,v), (u,v+dv), ...
    from ..state.draw import draw_segments
    draw_segments(ctx, [(prim, pos[s], rec[s]) for prim, s in strips])


# --- glGetMap ---------------------------------------------------------------------------

def _get_map(op, target, query):
    if not C.outside_begin_end(op, (target, query)):
        return None
    ev = _state()
    key1, key2 = TARGETS1.get(int(target)), TARGETS2.get(int(target))
    q = int(query)
    if (key1 is None and key2 is None) or q not in (_COEFF, _ORDER, _DOMAIN):
        C.invalid_enum(op, target, query)
        return None
    if key1 is not None:
        m = ev.map1[key1]
        if q == _COEFF:
            return m.points.reshape(-1).astype(np.float64)
        if q == _ORDER:
            return np.array([m.order], np.float64)
        return np.array([m.u1, m.u2], np.float64)
    m = ev.map2[key2]
    if q == _COEFF:
        return m.points.reshape(-1).astype(np.float64)
    if q == _ORDER:
        return np.array([m.uorder, m.vorder], np.float64)
    return np.array([m.u1, m.u2, m.v1, m.v2], np.float64)


def _fill(v, values):
    if isinstance(v, np.ndarray) and v.flags.writeable:
        flat = v.reshape(-1)
        n = min(flat.size, values.size)
        flat[:n] = values[:n]
        if not np.shares_memory(flat, v):
            v.flat[:n] = values[:n]
    return values


def glGetMapfv(target, query, v=None):
    """Map coefficients, order or domain (spec 6.1.3) as float32."""
    vals = _get_map("glGetMapfv", target, query)
    return None if vals is None else _fill(v, vals.astype(F32))


def glGetMapdv(target, query, v=None):
    vals = _get_map("glGetMapdv", target, query)
    return None if vals is None else _fill(v, vals)


def glGetMapiv(target, query, v=None):
    """As glGetMapfv, rounded to the nearest integer (halves away from zero, like Mesa)."""
    vals = _get_map("glGetMapiv", target, query)
    if vals is None:
        return None
    ints = np.trunc(vals + np.copysign(0.5, vals)).astype(np.int32)
    return _fill(v, ints)


getters({
    K.GL_MAX_EVAL_ORDER: lambda st: MAX_EVAL_ORDER,
    K.GL_MAP1_GRID_DOMAIN: lambda st: (float(st.evaluator.grid1[1]), float(st.evaluator.grid1[2])),
    K.GL_MAP1_GRID_SEGMENTS: lambda st: st.evaluator.grid1[0],
    K.GL_MAP2_GRID_DOMAIN: lambda st: tuple(float(st.evaluator.grid2[i]) for i in (1, 2, 4, 5)),
    K.GL_MAP2_GRID_SEGMENTS: lambda st: (st.evaluator.grid2[0], st.evaluator.grid2[3]),
})
