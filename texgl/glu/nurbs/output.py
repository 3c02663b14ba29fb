"""Where a NURBS tessellation goes: GL evaluator calls, or the user's callbacks.

GLU_NURBS_RENDERER (the default) issues what libGLU's OpenGL evaluator
back end issues (interface/glsurfeval.cc, glcurveval.cc; Mesa builds them
without ``USE_INTERNAL_EVAL``): per surface ``glPushAttrib(GL_EVAL_BIT)``
and the polygon mode (GL_LINE for GLU_OUTLINE_POLYGON and
GLU_OUTLINE_PATCH, GL_FILL otherwise, restored afterwards), per Bezier
cell ``glMap2f`` + ``glEnable`` of every map, the interior grids as
``glMapGrid2d`` + ``glEvalMesh2`` (GL_LINE when outlining: backend.cc is
compiled with ``NOWIREFRAME``) and every fan and strip as
glBegin/glEvalCoord2f/glEnd -- here one recordable call per batch
(:func:`eval_primitives`) evaluated with the GL evaluator state, so the
result is the same and display lists record it.  Curves: ``glMap1f`` +
``glEnable``, ``glMapGrid1f``, ``glEvalMesh1(GL_LINE)``.  So
GL_AUTO_NORMAL, GL_MAP2_NORMAL, colour and texture maps act exactly as
they do for glEvalMesh2.

GLU_NURBS_TESSELLATOR evaluates the same primitives in NumPy and hands
them to the GLU_NURBS_BEGIN/VERTEX/NORMAL/COLOR/TEXTURE_COORD/END
callbacks (and their _DATA forms) instead of drawing (glsurfeval.cc's
``output_triangles`` mode).  Normals are reported when a normal map is
given or, as libGLU does, computed from the vertex map when a normal
callback is set.
"""

from __future__ import annotations

import numpy as np

from ...gl import _context as C
from ...gl import constants as K
from ...gl import attrib as _attrib
from ...gl import enable as _enable
from ...gl import evaluator as _ev
from ...gl import query as _query
from ...gl import raster as _raster
from ...pipeline import evaluate as E
from ...pipeline.modes import Primitive

try:
    from ...gl.lists import recordable
except ImportError:                      # pragma: no cover
    def recordable(fn):
        return fn

f32 = np.float32

GL_EVAL_BIT = 0x10000
GL_POLYGON_MODE = 0x0B40
GL_FRONT, GL_BACK, GL_FRONT_AND_BACK = 0x0404, 0x0405, 0x0408
GL_POINT, GL_LINE, GL_FILL = 0x1B00, 0x1B01, 0x1B02
GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_FAN, GL_QUAD_STRIP = 0x0003, 0x0004, 0x0006, 0x0008

_PRIM = {"fan": Primitive.TRIANGLE_FAN, "qstrip": Primitive.QUAD_STRIP,
         "line": Primitive.LINE_STRIP, "tris": Primitive.TRIANGLES}


@recordable
def eval_primitives(kinds, counts, uv):
    """Evaluate the enabled 2D maps at ``uv`` and draw the primitives (one batch).

    Exactly ``glBegin(kind); glEvalCoord2f(u, v) ...; glEnd()`` per
    primitive: ``kinds`` (list of "fan", "qstrip", "line", "tris"),
    ``counts`` their vertex counts, ``uv`` float32 (sum(counts), 2).
    """
    if not C.outside_begin_end("gluNurbsSurface", ()):
        return
    ctx = C.current()
    uv = np.asarray(uv, f32).reshape(-1, 2)
    got = _ev.evaluate(ctx.state, uv[:, 0], uv[:, 1])
    if got is None:
        return
    pos, rec = got
    from ...state.draw import draw_segments
    segs = []
    start = 0
    for kind, n in zip(kinds, counts):
        segs.append((_PRIM[kind], pos[start:start + n], rec[start:start + n]))
        start += n
    draw_segments(ctx, segs)


class GLBackend:
    """GLU_NURBS_RENDERER: GL evaluator calls (see the module docstring).

    The backend interface (libnurbs' Backend, internals/backend.cc) that
    texgl/glu/nurbs/render.py drives, here and in :class:`CallbackBackend`:

    * ``begin_surface(wiretris, wirequads)`` / ``end_surface()``: around one
      surface (``bgnsurf``/``endsurf``);
    * ``maps2([(target, s0, s1, t0, t1, points (uorder, vorder, k)), ...])``:
      one Bezier cell's maps (``surfpts`` per map);
    * ``ops([...])``: ``("grid", u0, u1, nu, v0, v1, nv)``, ``("mesh", umin,
      umax, vmin, vmax)``, ``("fan" | "qstrip" | "line" | "tris", uv)``;
    * ``begin_curve()``, ``map1(target, u0, u1, points (order, k))``,
      ``grid1(nu, u0, u1)``, ``mesh1(from, to)``, ``end_curve()``.
    """

    def __init__(self):
        self._pending = []
        self._mode = None

    # surfaces
    def begin_surface(self, wiretris, wirequads):
        _attrib.glPushAttrib(GL_EVAL_BIT)
        self._mode = [int(x) for x in np.asarray(_query.glGetIntegerv(GL_POLYGON_MODE)).reshape(-1)[:2]]
        self._wirequads = wirequads
        _raster.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE if wiretris else GL_FILL)

    def end_surface(self):
        self._flush()
        _attrib.glPopAttrib()
        _raster.glPolygonMode(GL_FRONT, self._mode[0])
        _raster.glPolygonMode(GL_BACK, self._mode[1])

    def maps2(self, maps):
        self._flush()
        for target, slo, shi, tlo, thi, pts in maps:
            uo, vo, k = pts.shape
            _ev.glMap2f(target, float(slo), float(shi), vo * k, uo, float(tlo), float(thi), k, vo,
                        np.ascontiguousarray(pts, f32))
            _enable.glEnable(target)

    def ops(self, ops):
        for op in ops:
            if op[0] == "grid":
                self._flush()
                _, u0, u1, nu, v0, v1, nv = op
                _ev.glMapGrid2d(int(nu), float(u0), float(u1), int(nv), float(v0), float(v1))
            elif op[0] == "mesh":
                self._flush()
                _, a, b, c, d = op
                _ev.glEvalMesh2(GL_LINE if self._wirequads else GL_FILL, a, b, c, d)
            else:
                self._pending.append(op)

    def _flush(self):
        """Draw the fans and strips collected so far as one evaluated batch."""
        if not self._pending:
            return
        kinds = [k for k, _ in self._pending]
        counts = [len(uv) for _, uv in self._pending]
        uv = np.vstack([uv for _, uv in self._pending]).astype(f32)
        self._pending = []
        eval_primitives(kinds, counts, uv)

    # curves
    def begin_curve(self):
        _attrib.glPushAttrib(GL_EVAL_BIT)

    def map1(self, target, lo, hi, pts):
        order, k = pts.shape
        _ev.glMap1f(target, float(lo), float(hi), k, order, np.ascontiguousarray(pts, f32))
        _enable.glEnable(target)

    def grid1(self, nu, u0, u1):
        _ev.glMapGrid1f(int(nu), float(u0), float(u1))

    def mesh1(self, a, b):
        _ev.glEvalMesh1(GL_LINE, a, b)

    def end_curve(self):
        _attrib.glPopAttrib()


# --- GLU_NURBS_TESSELLATOR --------------------------------------------------------------

def _target_kind(target: int):
    """"vertex", "normal", "color", "index" or "texcoord" for a GL_MAP1/2_* target."""
    t = int(target)
    for kind, names in (("vertex", ("VERTEX_3", "VERTEX_4")), ("normal", ("NORMAL",)),
                        ("color", ("COLOR_4",)), ("index", ("INDEX",))):
        if any(t == int(getattr(K, f"GL_MAP{d}_{n}")) for d in (1, 2) for n in names):
            return kind
    return "texcoord"


class CallbackBackend:
    """GLU_NURBS_TESSELLATOR: evaluate in NumPy, report through the callbacks.

    The same interface as :class:`GLBackend`; the maps of the current cell are
    kept by kind (vertex, normal, color, texcoord) and every primitive is
    reported as begin(mode), per vertex normal/color/texture coordinate then
    vertex, end.
    """

    def __init__(self, nurb):
        self.nurb = nurb
        self.maps = {}
        self.grid = None

    def _call(self, which, *args):
        self.nurb._callback(which, *args)

    def _emit(self, mode, values):
        from . import api as A
        self._call(A.GLU_NURBS_BEGIN, mode)
        n = values["vertex"].shape[0]
        for i in range(n):
            if "normal" in values:
                self._call(A.GLU_NURBS_NORMAL, values["normal"][i])
            if "color" in values:
                self._call(A.GLU_NURBS_COLOR, values["color"][i])
            if "texcoord" in values:
                self._call(A.GLU_NURBS_TEXTURE_COORD, values["texcoord"][i])
            self._call(A.GLU_NURBS_VERTEX, values["vertex"][i])
        self._call(A.GLU_NURBS_END)

    def _evaluate(self, u, v=None):
        """The current maps at (u[, v]): {kind: float32 (n, k)}, or None without a vertex map."""
        vals = {}
        for kind, (lo, hi, pts, rational) in self.maps.items():
            if kind == "index":
                import warnings
                warnings.warn("texgl does not implement GL_MAP*_INDEX maps in GLU_NURBS_TESSELLATOR "
                              "mode (colour index); the map is not reported", RuntimeWarning,
                              stacklevel=2)
                continue
            if v is None:
                x = E.bezier_curve(pts, (np.asarray(u, f32) - lo[0]) / (hi[0] - lo[0]))
            else:
                x = E.bezier_surface(pts, (np.asarray(u, f32) - lo[0]) / (hi[0] - lo[0]),
                                     (np.asarray(v, f32) - lo[1]) / (hi[1] - lo[1]))
            if kind == "vertex" and rational:
                x = x[:, :3] / x[:, 3:4]
            vals[kind] = np.asarray(x, f32)
        if "vertex" not in vals:
            return None
        if v is not None and "normal" not in vals and self.nurb._has_normal_callback():
            lo, hi, pts, rational = self.maps["vertex"]
            uu = (np.asarray(u, f32) - lo[0]) / (hi[0] - lo[0])
            vv = (np.asarray(v, f32) - lo[1]) / (hi[1] - lo[1])
            p, du, dv = E.bezier_surface_derivatives(pts, uu, vv)
            vals["normal"] = np.asarray(E.auto_normals(p, du, dv), f32)
        return vals

    def begin_surface(self, wiretris, wirequads):
        self.maps = {}

    def end_surface(self):
        self.maps = {}

    def maps2(self, maps):
        self.maps = {}
        for target, slo, shi, tlo, thi, pts in maps:
            kind = _target_kind(target)
            rational = int(target) == int(K.GL_MAP2_VERTEX_4)
            self.maps[kind] = ((f32(slo), f32(tlo)), (f32(shi), f32(thi)), np.asarray(pts, f32),
                               rational)

    def ops(self, ops):
        for op in ops:
            if op[0] == "grid":
                self.grid = op[1:]
            elif op[0] == "mesh":
                u0, u1, nu, v0, v1, nv = self.grid
                _, a, b, c, d = op
                du = (f32(u1) - f32(u0)) / f32(nu)
                dv = (f32(v1) - f32(v0)) / f32(nv)
                gu = lambda i: f32(u1) if i == nu else f32(f32(u0) + f32(i) * du)  # noqa: E731
                gv = lambda j: f32(v1) if j == nv else f32(f32(v0) + f32(j) * dv)  # noqa: E731
                # glsurfeval.cc mapmesh2f in output_triangles mode: quad strips
                if nu >= nv:
                    for i in range(a, b):
                        uv = [(x, gv(j)) for j in range(d, c - 1, -1) for x in (gu(i), gu(i + 1))]
                        self._strip(GL_QUAD_STRIP, np.asarray(uv, f32))
                else:
                    for j in range(c, d):
                        uv = [(gu(i), y) for i in range(b, a - 1, -1) for y in (gv(j + 1), gv(j))]
                        self._strip(GL_QUAD_STRIP, np.asarray(uv, f32))
            else:
                mode = {"fan": GL_TRIANGLE_FAN, "qstrip": GL_QUAD_STRIP, "line": GL_LINE_STRIP,
                        "tris": GL_TRIANGLES}[op[0]]
                self._strip(mode, op[1])

    def _strip(self, mode, uv):
        vals = self._evaluate(uv[:, 0], uv[:, 1])
        if vals is not None:
            self._emit(mode, vals)

    def begin_curve(self):
        self.maps = {}

    def map1(self, target, lo, hi, pts):
        kind = _target_kind(target)
        self.maps[kind] = ((f32(lo),), (f32(hi),), np.asarray(pts, f32),
                           int(target) == int(K.GL_MAP1_VERTEX_4))

    def grid1(self, nu, u0, u1):
        self.grid = (nu, f32(u0), f32(u1))

    def mesh1(self, a, b):
        nu, u0, u1 = self.grid
        du = (u1 - u0) / f32(nu)
        u = np.asarray([u1 if i == nu else f32(u0 + f32(i) * du) for i in range(a, b + 1)], f32)
        vals = self._evaluate(u)
        if vals is not None:
            self._emit(GL_LINE_STRIP, vals)

    def end_curve(self):
        self.maps = {}
