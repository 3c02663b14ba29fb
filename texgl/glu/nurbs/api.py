"""The GLU NURBS entry points (GLU 1.3 chapter 7), with PyOpenGL's argument forms.

The renderer object and its state machine follow SGI libnurbs as Mesa's
libGLU ships it: interface/glinterface.cc (the entry points, property
mapping), interface/glrenderer.cc (defaults: GLU_PATH_LENGTH sampling,
tolerance 50 pixels, parametric tolerance 0.5, 100 u/v steps, culling off,
GLU_AUTO_LOAD_MATRIX on, GLU_FILL), internals/nurbstess.cc and
nurbsinterfac.cc (begin/end nesting and the GLU_NURBS_ERRORn numbers),
internals/knotvector.cc (knot checks).

Errors are reported as libGLU reports them: through the GLU_NURBS_ERROR
callback with ``GLU_NURBS_ERROR1 - 1 + n`` (nothing happens without a
callback, as in libGLU), GLU_INVALID_ENUM / GLU_INVALID_VALUE for bad
properties.  Arguments that are not numbers or arrays of the right shape
raise TypeError/ValueError naming the argument; PyOpenGL's own checks of
gluNurbsCurve/gluNurbsSurface (order 1..8, at least 2 x order knots,
non-decreasing knots) raise :class:`texgl.errors.GLUError` as PyOpenGL does.

Differences from libGLU: the tessellation of cells a trim curve crosses
(texgl/glu/nurbs/trim.py); GLU_NURBS_TESSELLATOR mode reports the same
primitives libGLU's renderer draws (libGLU's bezierPatchMesh output
regroups them); the texture-coordinate callbacks get a NumPy array (PyOpenGL
passes a raw pointer there).
"""

from __future__ import annotations

import numpy as np

from ...errors import ArgumentTypeError, ArgumentValueError, GLUError
from ...gl import constants as K
from ...gl import query as _query
from . import bspline as B
from . import render as R
from . import sampling as S
from .output import CallbackBackend, GLBackend
from .trim import Region

f32 = np.float32

# --- constants (values of PyOpenGL's OpenGL.GLU / glu.h) ---------------------------------
GLU_AUTO_LOAD_MATRIX = 100200
GLU_CULLING = 100201
GLU_SAMPLING_TOLERANCE = 100203
GLU_DISPLAY_MODE = 100204
GLU_PARAMETRIC_TOLERANCE = 100202
GLU_SAMPLING_METHOD = 100205
GLU_U_STEP = 100206
GLU_V_STEP = 100207
GLU_NURBS_MODE = 100160
GLU_NURBS_MODE_EXT = 100160
GLU_NURBS_TESSELLATOR = 100161
GLU_NURBS_TESSELLATOR_EXT = 100161
GLU_NURBS_RENDERER = 100162
GLU_NURBS_RENDERER_EXT = 100162
GLU_OBJECT_PARAMETRIC_ERROR = 100208
GLU_OBJECT_PARAMETRIC_ERROR_EXT = 100208
GLU_OBJECT_PATH_LENGTH = 100209
GLU_OBJECT_PATH_LENGTH_EXT = 100209
GLU_PATH_LENGTH = 100215
GLU_PARAMETRIC_ERROR = 100216
GLU_DOMAIN_DISTANCE = 100217
GLU_MAP1_TRIM_2 = 100210
GLU_MAP1_TRIM_3 = 100211
GLU_OUTLINE_POLYGON = 100240
GLU_OUTLINE_PATCH = 100241
GLU_FILL = 100012
GLU_NURBS_ERROR = 100103
GLU_ERROR = 100103
GLU_NURBS_BEGIN = 100164
GLU_NURBS_VERTEX = 100165
GLU_NURBS_NORMAL = 100166
GLU_NURBS_COLOR = 100167
GLU_NURBS_TEXTURE_COORD = 100168
GLU_NURBS_END = 100169
GLU_NURBS_BEGIN_DATA = 100170
GLU_NURBS_VERTEX_DATA = 100171
GLU_NURBS_NORMAL_DATA = 100172
GLU_NURBS_COLOR_DATA = 100173
GLU_NURBS_TEXTURE_COORD_DATA = 100174
GLU_NURBS_END_DATA = 100175
GLU_NURBS_BEGIN_EXT = GLU_NURBS_BEGIN
GLU_NURBS_VERTEX_EXT = GLU_NURBS_VERTEX
GLU_NURBS_NORMAL_EXT = GLU_NURBS_NORMAL
GLU_NURBS_COLOR_EXT = GLU_NURBS_COLOR
GLU_NURBS_TEX_COORD_EXT = GLU_NURBS_TEXTURE_COORD
GLU_NURBS_END_EXT = GLU_NURBS_END
GLU_NURBS_BEGIN_DATA_EXT = GLU_NURBS_BEGIN_DATA
GLU_NURBS_VERTEX_DATA_EXT = GLU_NURBS_VERTEX_DATA
GLU_NURBS_NORMAL_DATA_EXT = GLU_NURBS_NORMAL_DATA
GLU_NURBS_COLOR_DATA_EXT = GLU_NURBS_COLOR_DATA
GLU_NURBS_TEX_COORD_DATA_EXT = GLU_NURBS_TEXTURE_COORD_DATA
GLU_NURBS_END_DATA_EXT = GLU_NURBS_END_DATA
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901
GLU_NURBS_ERROR1 = 100251
for _i in range(1, 38):
    globals()[f"GLU_NURBS_ERROR{_i}"] = GLU_NURBS_ERROR1 - 1 + _i
del _i

#: libutil/glue.c's messages, by GLU NURBS error number.
NURBS_ERRORS = (
    " ", "spline order un-supported", "too few knots", "valid knot range is empty",
    "decreasing knot sequence knot", "knot multiplicity greater than order of spline",
    "gluEndCurve() must follow gluBeginCurve()", "gluBeginCurve() must precede gluEndCurve()",
    "missing or extra geometric data", "can't draw piecewise linear trimming curves",
    "missing or extra domain data", "missing or extra domain data",
    "gluEndTrim() must precede gluEndSurface()", "gluBeginSurface() must precede gluEndSurface()",
    "curve of improper type passed as trim curve", "gluBeginSurface() must precede gluBeginTrim()",
    "gluEndTrim() must follow gluBeginTrim()", "gluBeginTrim() must precede gluEndTrim()",
    "invalid or missing trim curve", "gluBeginTrim() must precede gluPwlCurve()",
    "piecewise linear trimming curve referenced twice",
    "piecewise linear trimming curve and nurbs curve mixed", "improper usage of trim data type",
    "nurbs curve referenced twice", "nurbs curve and piecewise linear trimming curve mixed",
    "nurbs surface referenced twice", "invalid property",
    "gluEndSurface() must follow gluBeginSurface()", "intersecting or misoriented trim curves",
    "intersecting trim curves", "UNUSED", "unconnected trim curves", "unknown knot error",
    "negative vertex count encountered", "negative byte-stride encounteed",
    "unknown type descriptor", "null control point reference",
    "duplicate point on piecewise linear trimming curve",
)

# Map targets: (ncoords, rational, vertex) as glrenderer.cc's defineMap calls.
_MAPS = {}
for _dim in (1, 2):
    for _name, _spec in (("VERTEX_3", (3, False, True)), ("VERTEX_4", (4, True, True)),
                         ("INDEX", (1, False, False)), ("COLOR_4", (4, False, False)),
                         ("NORMAL", (3, False, False)), ("TEXTURE_COORD_1", (1, False, False)),
                         ("TEXTURE_COORD_2", (2, False, False)),
                         ("TEXTURE_COORD_3", (3, False, False)),
                         ("TEXTURE_COORD_4", (4, True, False))):
        _MAPS[(_dim, int(getattr(K, f"GL_MAP{_dim}_{_name}")))] = _spec
del _dim, _name, _spec

_CALLBACKS = (GLU_NURBS_ERROR, GLU_NURBS_BEGIN, GLU_NURBS_VERTEX, GLU_NURBS_NORMAL,
              GLU_NURBS_COLOR, GLU_NURBS_TEXTURE_COORD, GLU_NURBS_END, GLU_NURBS_BEGIN_DATA,
              GLU_NURBS_VERTEX_DATA, GLU_NURBS_NORMAL_DATA, GLU_NURBS_COLOR_DATA,
              GLU_NURBS_TEXTURE_COORD_DATA, GLU_NURBS_END_DATA)
_DATA_OF = {GLU_NURBS_BEGIN: GLU_NURBS_BEGIN_DATA, GLU_NURBS_VERTEX: GLU_NURBS_VERTEX_DATA,
            GLU_NURBS_NORMAL: GLU_NURBS_NORMAL_DATA, GLU_NURBS_COLOR: GLU_NURBS_COLOR_DATA,
            GLU_NURBS_TEXTURE_COORD: GLU_NURBS_TEXTURE_COORD_DATA,
            GLU_NURBS_END: GLU_NURBS_END_DATA}
_METHODS = {GLU_PATH_LENGTH: S.N_PATHLENGTH, GLU_PARAMETRIC_ERROR: S.N_PARAMETRICDISTANCE,
            GLU_DOMAIN_DISTANCE: S.N_DOMAINDISTANCE,
            GLU_OBJECT_PARAMETRIC_ERROR: S.N_OBJECTSPACE_PARA,
            GLU_OBJECT_PATH_LENGTH: S.N_OBJECTSPACE_PATH}
_DISPLAY = {GLU_FILL: "fill", GLU_OUTLINE_POLYGON: "outline_polygon",
            GLU_OUTLINE_PATCH: "outline_patch"}


class GLUnurbs:
    """A NURBS renderer (gluNewNurbsRenderer): properties, callbacks, the open object.

    Attributes
    ----------
    mapdesc : texgl.glu.nurbs.sampling.MapDesc
        The sampling properties shared by the vertex maps.
    display : str
        "fill", "outline_polygon" or "outline_patch" (GLU_DISPLAY_MODE).
    autoload : bool
        GLU_AUTO_LOAD_MATRIX.
    tessellator : bool
        GLU_NURBS_MODE is GLU_NURBS_TESSELLATOR.
    callbacks : dict
        Callback functions by GLU_NURBS_* constant.
    user_data : object
        What gluNurbsCallbackData set (passed to the _DATA callbacks).
    """

    def __init__(self):
        self.mapdesc = S.MapDesc()
        self.display = "fill"
        self.autoload = True
        self.tessellator = False
        self.domain_rates = [f32(100.0), f32(100.0)]
        self.domain_distance = False
        self.callbacks = {}
        self.user_data = None
        self._reset_object()
        self.in_surface = 0
        self.in_curve = 0
        self.in_trim = False

    def _reset_object(self):
        self.quilts = []
        self.trims = []
        self.trim = None
        self.valid = True
        self.curve_kind = None

    def addCallback(self, which, function):
        """PyOpenGL's method behind gluNurbsCallback."""
        w = int(which)
        if w not in _CALLBACKS:
            raise ValueError(f"Don't have a registered callback type for {which!r}")
        if function is not None and not callable(function):
            raise ArgumentTypeError("gluNurbsCallback", "CallBackFunc", function,
                                    "a callable, or None")
        if function is None:
            self.callbacks.pop(w, None)
        else:
            self.callbacks[w] = function
        return function

    # callbacks
    def _error(self, number: int) -> None:
        """libGLU's ``errorHandler``: GLU_NURBS_ERROR1 - 1 + number to the error callback."""
        self._post(GLU_NURBS_ERROR1 - 1 + number)

    def _post(self, code: int) -> None:
        fn = self.callbacks.get(GLU_NURBS_ERROR)
        if fn is not None:
            fn(code)

    def _has_normal_callback(self) -> bool:
        return GLU_NURBS_NORMAL in self.callbacks or GLU_NURBS_NORMAL_DATA in self.callbacks

    def _callback(self, which, *args):
        data = _DATA_OF.get(which)
        fn = self.callbacks.get(which)
        args = tuple(np.array(a, f32) if isinstance(a, np.ndarray) else a for a in args)
        if fn is not None:
            fn(*args)
        if data is not None and data in self.callbacks:
            self.callbacks[data](*args, self.user_data)

    def __repr__(self):
        return (f"GLUnurbs(display={self.display}, sampling_method={self.mapdesc.method}, "
                f"tolerance={self.mapdesc.pixel_tolerance}, tessellator={self.tessellator})")


GLUnurbsObj = GLUnurbs


def _nurb(op, nurb) -> GLUnurbs:
    if not isinstance(nurb, GLUnurbs):
        raise ArgumentTypeError(op, "nurb", nurb, "a GLUnurbs object from gluNewNurbsRenderer()")
    return nurb


def _number(op, name, v) -> float:
    try:
        x = float(getattr(v, "value", v))
    except (TypeError, ValueError):
        raise ArgumentTypeError(op, name, v, "a number") from None
    return x


def _array(op, name, v, ndim=None) -> np.ndarray:
    try:
        a = np.asarray(getattr(v, "value", v) if np.isscalar(getattr(v, "value", None)) else v,
                       np.float64)
    except (TypeError, ValueError):
        raise ArgumentTypeError(op, name, v, "a numeric array") from None
    if ndim is not None and a.ndim != ndim:
        raise ArgumentValueError(op, name, v, f"a {ndim}-dimensional array (got shape {a.shape})")
    if not np.all(np.isfinite(a)):
        raise ArgumentValueError(op, name, v, "finite numbers")
    return a


# --- the renderer ------------------------------------------------------------------------

def gluNewNurbsRenderer():
    """A new NURBS renderer with libGLU's defaults."""
    return GLUnurbs()


gluNewNurbsRendererEXT = gluNewNurbsRenderer


def gluDeleteNurbsRenderer(nurb):
    """Release a renderer (nothing to free in Python)."""
    _nurb("gluDeleteNurbsRenderer", nurb)


def gluNurbsCallback(nurb, which, CallBackFunc):
    """Set a callback: GLU_NURBS_ERROR, or the GLU_NURBS_TESSELLATOR callbacks."""
    return _nurb("gluNurbsCallback", nurb).addCallback(which, CallBackFunc)


def gluNurbsCallbackData(nurb, userData):
    """The user data handed to the *_DATA callbacks."""
    _nurb("gluNurbsCallbackData", nurb).user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData


def gluNurbsProperty(nurb, property, value):
    """Set a renderer property (glinterface.cc ``gluNurbsProperty``)."""
    op = "gluNurbsProperty"
    r = _nurb(op, nurb)
    p = int(_number(op, "property", property))
    x = _number(op, "value", value)
    md = r.mapdesc
    if p == GLU_AUTO_LOAD_MATRIX:
        r.autoload = x != 0.0
    elif p == GLU_CULLING:
        md.culling = x != 0.0
    elif p == GLU_SAMPLING_METHOD:
        m = _METHODS.get(int(x)) if x == int(x) else None
        if m is None:
            return r._post(GLU_INVALID_VALUE)
        md.method = m
        if m == S.N_DOMAINDISTANCE:
            r.domain_distance = True
        if m in (S.N_OBJECTSPACE_PARA, S.N_OBJECTSPACE_PATH):
            r.autoload = False
            md.smat = np.eye(4, dtype=f32)              # setSamplingMatrixIdentity
    elif p == GLU_SAMPLING_TOLERANCE:
        md.pixel_tolerance = f32(x)
    elif p == GLU_PARAMETRIC_TOLERANCE:
        md.error_tolerance = f32(x)
    elif p == GLU_DISPLAY_MODE:
        d = _DISPLAY.get(int(x)) if x == int(x) else None
        if d is None:
            return r._post(GLU_INVALID_VALUE)
        r.display = d
    elif p == GLU_U_STEP:
        md.s_steps = f32(max(x, 0.0))
        r.domain_rates[0] = f32(x)
    elif p == GLU_V_STEP:
        md.t_steps = f32(max(x, 0.0))
        r.domain_rates[1] = f32(x)
    elif p == GLU_NURBS_MODE:
        if x == GLU_NURBS_RENDERER:
            r.tessellator = False
        elif x == GLU_NURBS_TESSELLATOR:
            r.tessellator = True
        else:
            r._post(GLU_INVALID_ENUM)
    else:
        r._post(GLU_INVALID_ENUM)


def gluGetNurbsProperty(nurb, property, value=None):
    """A renderer property as a float; also written into ``value`` (an array) if given."""
    op = "gluGetNurbsProperty"
    r = _nurb(op, nurb)
    p = int(_number(op, "property", property))
    md = r.mapdesc
    inv = {v: k for k, v in _METHODS.items()}
    table = {
        GLU_AUTO_LOAD_MATRIX: 1.0 if r.autoload else 0.0,
        GLU_CULLING: 1.0 if md.culling else 0.0,
        GLU_SAMPLING_METHOD: float(inv.get(md.method, GLU_PATH_LENGTH)),
        GLU_SAMPLING_TOLERANCE: float(md.pixel_tolerance),
        GLU_PARAMETRIC_TOLERANCE: float(md.error_tolerance),
        GLU_DISPLAY_MODE: float({v: k for k, v in _DISPLAY.items()}[r.display]),
        GLU_U_STEP: float(md.s_steps),
        GLU_V_STEP: float(md.t_steps),
        GLU_NURBS_MODE: float(GLU_NURBS_TESSELLATOR if r.tessellator else GLU_NURBS_RENDERER),
    }
    if p not in table:
        r._post(GLU_INVALID_ENUM)
        return None
    out = table[p]
    if isinstance(value, np.ndarray) and value.size:
        value.reshape(-1)[0] = out
    elif value is not None and hasattr(value, "value"):
        value.value = out
    return out


def gluLoadSamplingMatrices(nurb, model, perspective, view):
    """Sampling and culling matrices from the given matrices (GLU_AUTO_LOAD_MATRIX off)."""
    op = "gluLoadSamplingMatrices"
    r = _nurb(op, nurb)
    m = _array(op, "model", model).reshape(-1)
    p = _array(op, "perspective", perspective).reshape(-1)
    v = _array(op, "view", view).reshape(-1)
    if m.size != 16 or p.size != 16 or v.size != 4:
        raise ArgumentValueError(op, "model", model,
                                 "16 + 16 floats (model, perspective) and 4 ints (view)")
    r.mapdesc.smat, r.mapdesc.cmat = S.sampling_matrices(m, p, v)


def _begin_render(r: GLUnurbs) -> None:
    """``GLUnurbs::bgnrender``: load the GL matrices when GLU_AUTO_LOAD_MATRIX is on."""
    if not r.autoload:
        return
    mv = _query.glGetFloatv(K.GL_MODELVIEW_MATRIX)
    pr = _query.glGetFloatv(K.GL_PROJECTION_MATRIX)
    vp = _query.glGetIntegerv(K.GL_VIEWPORT)
    r.mapdesc.smat, r.mapdesc.cmat = S.sampling_matrices(np.asarray(mv).reshape(-1),
                                                          np.asarray(pr).reshape(-1),
                                                          np.asarray(vp).reshape(-1))


def _backend(r):
    return CallbackBackend(r) if r.tessellator else GLBackend()


# --- curves ------------------------------------------------------------------------------

def gluBeginCurve(nurb):
    """Begin a NURBS curve (its maps follow as gluNurbsCurve calls)."""
    r = _nurb("gluBeginCurve", nurb)
    if r.in_curve:
        r._error(6)
        gluEndCurve(r)
    r.in_curve = 1
    if not r.in_trim:
        _begin_render(r)
        r._reset_object()
    r.curve_kind = None


def gluEndCurve(nurb):
    """Draw the curve: each Bezier segment sampled as libGLU samples it."""
    r = _nurb("gluEndCurve", nurb)
    if not r.in_curve:
        r._error(7)
        return
    r.in_curve = 0
    if r.in_trim:
        return
    quilts, valid = r.quilts, r.valid
    r._reset_object()
    if not valid or not quilts:
        return
    R.draw_curve(quilts, r.mapdesc, _backend(r))


def _knots(op, r, knots, order):
    k = _array(op, "knots", knots, 1).astype(f32)
    err = B.validate(k, order)
    if err:
        r._error(err)
        return None
    return k


def _pyopengl_checks(order, nknots, knots, name):
    """PyOpenGL's checkOrder/checkKnots (OpenGL/GLU/glunurbs.py), which raise GLUError."""
    if order < 1:
        raise GLUError(f"{name} should be 1 or more, is {order}")
    if order > 8:
        raise GLUError(f"{name} should be 8 or less, is {order}")
    if nknots < 2 * order:
        raise GLUError(f"Knotcount must be at least 2x {name} is {nknots} should be at least "
                       f"{2 * order}")
    if np.any(np.diff(knots) < 0):
        raise GLUError(f"knots of {name} has decreasing knots")


def gluNurbsCurve(nurb, *args):
    """``gluNurbsCurve(nurb, knots, control, type)`` (PyOpenGL) or the C form
    ``(nurb, knotCount, knots, stride, control, order, type)``.

    ``control`` is (n, k); the order is ``len(knots) - n``.  Inside
    gluBeginTrim/gluEndTrim the type must be GLU_MAP1_TRIM_2 or _3.
    """
    op = "gluNurbsCurve"
    r = _nurb(op, nurb)
    if len(args) == 3:
        knots, control, typ = args
        kn = _array(op, "knots", knots, 1)
        ctl = _array(op, "control", control)
        if ctl.ndim != 2:
            raise GLUError("Need a 2-dimensional control array")
        order = kn.shape[0] - ctl.shape[0]
        _pyopengl_checks(order, kn.shape[0], kn, "order of NURBS curve")
    elif len(args) == 6:
        nk, knots, stride, control, order, typ = args
        nk, stride, order = (int(_number(op, "knotCount", nk)), int(_number(op, "stride", stride)),
                             int(_number(op, "order", order)))
        kn = _array(op, "knots", knots).reshape(-1)[:nk]
        flat = _array(op, "control", control).reshape(-1)
        n = nk - order
        k = _curve_dims(typ)
        if stride < 1 or n < 1 or flat.size < (n - 1) * stride + k:
            raise ArgumentValueError(op, "control", control,
                                     f"{n} points of stride {stride} ({(n - 1) * stride + k} floats)")
        ctl = flat[(np.arange(n)[:, None] * stride + np.arange(k)[None, :])]
    else:
        raise TypeError(f"{op}(nurb, knots, control, type) or "
                        f"{op}(nurb, knotCount, knots, stride, control, order, type)")
    t = int(_number(op, "type", typ))
    if r.in_trim:
        if t not in (GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3):
            return r._error(14)
        if not r.in_curve:
            gluBeginCurve(r)
            r.in_curve = 2
        if r.curve_kind == "pwl":
            return r._error(24)
        r.curve_kind = "nurbs"
        k = 2 if t == GLU_MAP1_TRIM_2 else 3
        if ctl.shape[1] < k:
            raise ArgumentValueError(op, "control", control, f"points of {k} coordinates")
        kn32 = _knots(op, r, kn, order)
        if kn32 is None:
            r.valid = False
        else:
            brk, segs = B.to_bezier(kn32, ctl[:, :k], order)
            r.trim.append(("nurbs", brk, segs))
        if r.in_curve == 2:
            r.in_curve = 0
        return
    if t in (GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3):
        return r._error(22)
    spec = _MAPS.get((1, t))
    if spec is None:
        r.valid = False
        return r._error(35)
    ncoords, rational, vertex = spec
    if ctl.shape[1] < ncoords:
        raise ArgumentValueError(op, "control", control, f"points of {ncoords} coordinates")
    implicit = not r.in_curve
    if implicit:
        gluBeginCurve(r)
    kn32 = _knots(op, r, kn, order)
    if kn32 is None:
        r.valid = False
    else:
        brk, segs = B.to_bezier(kn32, ctl[:, :ncoords], order)
        r.quilts.append(R.Quilt(t, ncoords, rational, vertex, brk.astype(f32), np.zeros(0, f32),
                                segs.astype(f32)))
    if implicit:
        gluEndCurve(r)


def _curve_dims(typ) -> int:
    t = int(typ)
    if t == GLU_MAP1_TRIM_2:
        return 2
    if t == GLU_MAP1_TRIM_3:
        return 3
    spec = _MAPS.get((1, t))
    return spec[0] if spec else 1


# --- surfaces ----------------------------------------------------------------------------

def gluBeginSurface(nurb):
    """Begin a NURBS surface (maps as gluNurbsSurface, trims as gluBeginTrim ...)."""
    r = _nurb("gluBeginSurface", nurb)
    if r.in_surface:
        r._error(27)
        gluEndSurface(r)
    r.in_surface = 1
    _begin_render(r)
    r._reset_object()


def gluEndSurface(nurb):
    """Draw the surface (texgl/glu/nurbs/render.py)."""
    r = _nurb("gluEndSurface", nurb)
    if r.in_trim:
        r._error(12)
        gluEndTrim(r)
    if not r.in_surface:
        r._error(13)
        return
    r.in_surface = 0
    quilts, trims, valid = r.quilts, r.trims, r.valid
    r._reset_object()
    if not valid or not quilts:
        return
    if not any(q.vertex for q in quilts):
        return r._error(8)
    region = Region(trims) if trims else None
    # libGLU's untrimmed shortcut keys on a flag that GLU_DOMAIN_DISTANCE sets and no
    # other sampling method clears (glinterface.cc set_is_domain_distance_sampling):
    # reproduced as it is.
    rates = r.domain_rates if r.domain_distance else None
    err = R.draw_surface(quilts, r.mapdesc, r.display, rates, _backend(r), region)
    if err:
        r._error(err)


def gluNurbsSurface(nurb, *args):
    """``gluNurbsSurface(nurb, sKnots, tKnots, control, type)`` (PyOpenGL: control
    (ns, nt, k), control[i][j] at s index i, t index j) or the C form
    ``(nurb, sKnotCount, sKnots, tKnotCount, tKnots, sStride, tStride, control,
    sOrder, tOrder, type)``."""
    op = "gluNurbsSurface"
    r = _nurb(op, nurb)
    if len(args) == 4:
        sk, tk, control, typ = args
        skn = _array(op, "sKnots", sk, 1)
        tkn = _array(op, "tKnots", tk, 1)
        ctl = _array(op, "control", control)
        if ctl.ndim != 3:
            raise GLUError("Need a 3-dimensional control array")
        so, to = skn.shape[0] - ctl.shape[0], tkn.shape[0] - ctl.shape[1]
        _pyopengl_checks(so, skn.shape[0], skn, "sOrder of NURBS surface")
        _pyopengl_checks(to, tkn.shape[0], tkn, "tOrder of NURBS surface")
    elif len(args) == 10:
        nsk, sk, ntk, tk, ss, ts, control, so, to, typ = args
        nsk, ntk = int(_number(op, "sKnotCount", nsk)), int(_number(op, "tKnotCount", ntk))
        ss, ts = int(_number(op, "sStride", ss)), int(_number(op, "tStride", ts))
        so, to = int(_number(op, "sOrder", so)), int(_number(op, "tOrder", to))
        skn = _array(op, "sKnots", sk).reshape(-1)[:nsk]
        tkn = _array(op, "tKnots", tk).reshape(-1)[:ntk]
        flat = _array(op, "control", control).reshape(-1)
        ns, nt = nsk - so, ntk - to
        spec = _MAPS.get((2, int(_number(op, "type", typ))))
        k = spec[0] if spec else 1
        if ns < 1 or nt < 1 or ss < 1 or ts < 1 or flat.size < (ns - 1) * ss + (nt - 1) * ts + k:
            raise ArgumentValueError(op, "control", control, "enough points for the strides")
        ctl = flat[np.arange(ns)[:, None, None] * ss + np.arange(nt)[None, :, None] * ts
                   + np.arange(k)[None, None, :]]
    else:
        raise TypeError(f"{op}(nurb, sKnots, tKnots, control, type) or the C form with "
                        f"counts, strides and orders")
    t = int(_number(op, "type", typ))
    spec = _MAPS.get((2, t))
    if spec is None:
        r.valid = False
        return r._error(35)
    ncoords, rational, vertex = spec
    if ctl.shape[2] < ncoords:
        raise ArgumentValueError(op, "control", control, f"points of {ncoords} coordinates")
    implicit = not r.in_surface
    if implicit:
        gluBeginSurface(r)
    s32 = _knots(op, r, skn, so)
    t32 = _knots(op, r, tkn, to) if s32 is not None else None
    if s32 is None or t32 is None:
        r.valid = False
    else:
        sb, segs = B.to_bezier(s32, ctl[:, :, :ncoords], so)          # (ns_seg, so, nt, k)
        tb, segs2 = B.to_bezier(t32, np.moveaxis(segs, 2, 0), to)     # (nt_seg, to, ns_seg, so, k)
        pts = np.transpose(segs2, (2, 0, 3, 1, 4))                     # (s, t, so, to, k)
        r.quilts.append(R.Quilt(t, ncoords, rational, vertex, sb.astype(f32), tb.astype(f32),
                                np.ascontiguousarray(pts, f32)))
    if implicit:
        gluEndSurface(r)


# --- trimming ----------------------------------------------------------------------------

def gluBeginTrim(nurb):
    """Begin a trimming loop (inside gluBeginSurface/gluEndSurface)."""
    r = _nurb("gluBeginTrim", nurb)
    if not r.in_surface:
        return r._error(15)
    if r.in_trim:
        r._error(16)
        gluEndTrim(r)
    r.in_trim = True
    r.trim = []


def gluEndTrim(nurb):
    """End a trimming loop."""
    r = _nurb("gluEndTrim", nurb)
    if not r.in_trim:
        return r._error(17)
    r.in_trim = False
    if not r.trim:
        r._error(18)
        r.valid = False
    else:
        r.trims.append(r.trim)
    r.trim = None


def gluPwlCurve(nurb, *args):
    """``gluPwlCurve(nurb, data, type)`` (PyOpenGL) or ``(nurb, count, data, stride, type)``:
    a piecewise-linear trim curve, type GLU_MAP1_TRIM_2 (u, v) or _3 (u, v, w)."""
    op = "gluPwlCurve"
    r = _nurb(op, nurb)
    if len(args) == 2:
        data, typ = args
        t = int(_number(op, "type", typ))
        if t not in (GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3):
            raise ValueError(f"Unrecognised type constant: {typ}")
        k = 2 if t == GLU_MAP1_TRIM_2 else 3
        flat = _array(op, "data", data).reshape(-1)
        pts = flat[: (flat.size // k) * k].reshape(-1, k)
    elif len(args) == 4:
        count, data, stride, typ = args
        count, stride = int(_number(op, "count", count)), int(_number(op, "stride", stride))
        t = int(_number(op, "type", typ))
        k = 3 if t == GLU_MAP1_TRIM_3 else 2
        if count < 0:
            return r._error(33)
        if stride < 0:
            return r._error(34)
        flat = _array(op, "data", data).reshape(-1)
        if count and flat.size < (count - 1) * stride + k:
            raise ArgumentValueError(op, "data", data, f"{count} points of stride {stride}")
        pts = flat[np.arange(count)[:, None] * stride + np.arange(k)[None, :]] if count else \
            np.zeros((0, k))
    else:
        raise TypeError(f"{op}(nurb, data, type) or {op}(nurb, count, data, stride, type)")
    if not r.in_trim:
        return r._error(19)
    if t not in (GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3):
        return r._error(14)
    if r.curve_kind == "nurbs" and r.in_curve:
        return r._error(21)
    if pts.shape[0] >= 1:
        r.trim.append(("pwl", pts.astype(f32)))


__all__ = ["GLUnurbs", "GLUnurbsObj", "gluNewNurbsRenderer", "gluNewNurbsRendererEXT",
           "gluDeleteNurbsRenderer", "gluNurbsCallback", "gluNurbsCallbackData",
           "gluNurbsCallbackDataEXT", "gluNurbsProperty", "gluGetNurbsProperty",
           "gluLoadSamplingMatrices", "gluBeginCurve", "gluEndCurve", "gluNurbsCurve",
           "gluBeginSurface", "gluEndSurface", "gluNurbsSurface", "gluBeginTrim", "gluEndTrim",
           "gluPwlCurve", "NURBS_ERRORS"]
__all__ += sorted(n for n in list(globals()) if n.startswith("GLU_") and n not in (
    "GLU_FILL", "GLU_ERROR", "GLU_INVALID_ENUM", "GLU_INVALID_VALUE"))
