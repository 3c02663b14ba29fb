"""The GLU tessellator object and its entry points (SGI libtess tess.c), PyOpenGL's way.

The callback sequence -- primitives, vertex order, combine calls, errors --
is libGLU's (Mesa's libGLU is SGI's libtess): the same state machine, the
same single-contour fast path, the same sweep and renderer.

Callbacks receive what PyOpenGL's wrappers (OpenGL/GLU/tess.py) hand to
Python callbacks:

* GLU_TESS_BEGIN ``f(type)``, GLU_TESS_BEGIN_DATA ``f(type, polygon_data)``;
* GLU_TESS_VERTEX ``f(vertex_data)``; GLU_TESS_VERTEX_DATA
  ``f(vertex_data, polygon_data)`` -- but ``f(vertex_data)`` when libGLU
  passes a NULL polygon data pointer, which is when the polygon was begun
  by gluBeginPolygon or implicitly after GLU_TESS_MISSING_BEGIN_POLYGON
  (PyOpenGL's vertex wrapper drops a NULL; an explicit
  ``gluTessBeginPolygon(tess, None)`` is a non-NULL pointer to None);
* GLU_TESS_END ``f()``, GLU_TESS_END_DATA ``f(polygon_data)``;
* GLU_TESS_EDGE_FLAG ``f(flag)`` (0 or 1), GLU_TESS_EDGE_FLAG_DATA
  ``f(flag, polygon_data)``;
* GLU_TESS_ERROR ``f(errno)``, GLU_TESS_ERROR_DATA ``f(errno, polygon_data)``;
* GLU_TESS_COMBINE ``f(coords, vertex_data, weights)`` returning the new
  vertex's data, with ``coords`` a float64 array of 3, ``vertex_data`` a
  list of 4 (None where libtess passes NULL: the last two when two
  coincident vertices are merged) and ``weights`` a float32 array of 4;
  GLU_TESS_COMBINE_DATA adds ``polygon_data``.  Any returned object, None
  included, is the new vertex's data (PyOpenGL stores None as a non-NULL
  pointer); only without a combine callback does an intersection raise
  GLU_TESS_NEED_COMBINE_CALLBACK (and nothing is drawn).

The legacy GLU_BEGIN, GLU_VERTEX, GLU_END, GLU_ERROR and GLU_EDGE_FLAG are
the same numbers as their GLU_TESS_ names.  GL entry points work as
callbacks directly (``gluTessCallback(tess, GLU_TESS_VERTEX, glVertex3dv)``
with each vertex's data its coordinates; GLU_TESS_BEGIN with glBegin).

Errors, as libGLU reports them: out-of-order calls report
GLU_TESS_MISSING_BEGIN_POLYGON / _BEGIN_CONTOUR / _END_CONTOUR /
_END_POLYGON through the error callback and then do the missing call (an
unclosed polygon is discarded, not tessellated); coordinates beyond
+-GLU_TESS_MAX_COORD are clamped with GLU_TESS_COORD_TOO_LARGE; an unknown
property is GLU_INVALID_ENUM, a tolerance outside [0, 1] or a non-integral
winding rule GLU_INVALID_VALUE.  libGLU's gluTessProperty lets an integral
but unknown winding rule fall through into the GLU_TESS_BOUNDARY_ONLY case
(it sets boundary-only to ``value != 0`` and reports nothing); texgl does
the same, deliberately.  GLU_TESS_TOLERANCE is stored and returned but, as
in libGLU, never used.  Python-level misuse (not a tessellator, a location
that is not 3 numbers, a callback that is not callable, an unknown callback
type -- PyOpenGL raises ValueError for that one) raises
:class:`~texgl.errors.ArgumentTypeError` / ``ArgumentValueError`` naming the
argument, with the tessellator unchanged.

Deliberate deviation: an exception raised by a callback propagates out of
the GLU call (ctypes, under PyOpenGL, prints it and carries on); the
tessellator is then dormant with its polygon discarded.

Python runs per vertex here: this is object-creation-time work, as in
libGLU, not a per-fragment path.
"""

from __future__ import annotations

import math

import numpy as np

from ...errors import ArgumentTypeError, ArgumentValueError
from ...gl import _check as V
from . import monotone, normal, render, sweep
from .mesh import Mesh

__all__ = [
    "GLUtesselator", "GLUtessellator", "gluNewTess", "gluDeleteTess", "gluTessBeginPolygon",
    "gluTessBeginContour", "gluTessVertex", "gluTessEndContour", "gluTessEndPolygon",
    "gluTessCallback", "gluTessProperty", "gluGetTessProperty", "gluTessNormal",
    "gluBeginPolygon", "gluNextContour", "gluEndPolygon",
    "GLU_TESS_BEGIN", "GLU_BEGIN", "GLU_TESS_VERTEX", "GLU_VERTEX", "GLU_TESS_END", "GLU_END",
    "GLU_TESS_ERROR", "GLU_TESS_EDGE_FLAG", "GLU_EDGE_FLAG", "GLU_TESS_COMBINE",
    "GLU_TESS_BEGIN_DATA", "GLU_TESS_VERTEX_DATA", "GLU_TESS_END_DATA", "GLU_TESS_ERROR_DATA",
    "GLU_TESS_EDGE_FLAG_DATA", "GLU_TESS_COMBINE_DATA",
    "GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_POSITIVE",
    "GLU_TESS_WINDING_NEGATIVE", "GLU_TESS_WINDING_ABS_GEQ_TWO", "GLU_TESS_WINDING_RULE",
    "GLU_TESS_BOUNDARY_ONLY", "GLU_TESS_TOLERANCE", "GLU_TESS_MISSING_BEGIN_POLYGON",
    "GLU_TESS_MISSING_BEGIN_CONTOUR", "GLU_TESS_MISSING_END_POLYGON",
    "GLU_TESS_MISSING_END_CONTOUR", "GLU_TESS_COORD_TOO_LARGE", "GLU_TESS_NEED_COMBINE_CALLBACK",
    "GLU_TESS_MAX_COORD", "GLU_CW", "GLU_CCW", "GLU_INTERIOR", "GLU_EXTERIOR", "GLU_UNKNOWN",
]

# Values from PyOpenGL's OpenGL.GLU (glu.h).
GLU_TESS_BEGIN = GLU_BEGIN = 100100
GLU_TESS_VERTEX = GLU_VERTEX = 100101
GLU_TESS_END = GLU_END = 100102
GLU_TESS_ERROR = 100103
GLU_TESS_EDGE_FLAG = GLU_EDGE_FLAG = 100104
GLU_TESS_COMBINE = 100105
GLU_TESS_BEGIN_DATA = 100106
GLU_TESS_VERTEX_DATA = 100107
GLU_TESS_END_DATA = 100108
GLU_TESS_ERROR_DATA = 100109
GLU_TESS_EDGE_FLAG_DATA = 100110
GLU_TESS_COMBINE_DATA = 100111
GLU_CW, GLU_CCW, GLU_INTERIOR, GLU_EXTERIOR, GLU_UNKNOWN = 100120, 100121, 100122, 100123, 100124
GLU_TESS_WINDING_ODD = 100130
GLU_TESS_WINDING_NONZERO = 100131
GLU_TESS_WINDING_POSITIVE = 100132
GLU_TESS_WINDING_NEGATIVE = 100133
GLU_TESS_WINDING_ABS_GEQ_TWO = 100134
GLU_TESS_WINDING_RULE = 100140
GLU_TESS_BOUNDARY_ONLY = 100141
GLU_TESS_TOLERANCE = 100142
GLU_TESS_MISSING_BEGIN_POLYGON = 100151
GLU_TESS_MISSING_BEGIN_CONTOUR = 100152
GLU_TESS_MISSING_END_POLYGON = 100153
GLU_TESS_MISSING_END_CONTOUR = 100154
GLU_TESS_COORD_TOO_LARGE = 100155
GLU_TESS_NEED_COMBINE_CALLBACK = 100156
GLU_TESS_MAX_COORD = 1.0e150
GLU_INVALID_ENUM = 100900
GLU_INVALID_VALUE = 100901

_WINDING_RULES = (GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                  GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO)
_CALLBACKS = {
    GLU_TESS_BEGIN: "begin", GLU_TESS_BEGIN_DATA: "begin_data",
    GLU_TESS_VERTEX: "vertex", GLU_TESS_VERTEX_DATA: "vertex_data",
    GLU_TESS_END: "end", GLU_TESS_END_DATA: "end_data",
    GLU_TESS_EDGE_FLAG: "edge_flag", GLU_TESS_EDGE_FLAG_DATA: "edge_flag_data",
    GLU_TESS_ERROR: "error", GLU_TESS_ERROR_DATA: "error_data",
    GLU_TESS_COMBINE: "combine", GLU_TESS_COMBINE_DATA: "combine_data",
}
_RENDER_CALLBACKS = ("begin", "begin_data", "vertex", "vertex_data", "end", "end_data",
                     "edge_flag", "edge_flag_data")

#: States of the begin/end machine (tess.h's TessState), in nesting order.
_DORMANT, _IN_POLYGON, _IN_CONTOUR = 0, 1, 2
#: libGLU's NULL polygon data (distinct from the client's None; see vertex()).
_NULL = object()
#: Single contours up to this many vertices are cached for the fan fast path.
_MAX_CACHE = 100


class GLUtesselator:
    """A tessellator object (gluNewTess): properties, callbacks and the polygon being
    built.

    Attributes
    ----------
    winding_rule : int
        GLU_TESS_WINDING_ODD (default), _NONZERO, _POSITIVE, _NEGATIVE or _ABS_GEQ_TWO.
    boundary_only : bool
        GLU_TESS_BOUNDARY_ONLY: output the boundary as GL_LINE_LOOPs.
    tolerance : float
        GLU_TESS_TOLERANCE (stored, unused, as in libGLU).
    normal : tuple of float
        gluTessNormal; (0, 0, 0) (the default) means "compute it".
    callbacks : dict
        The callbacks set, by GLU enum.
    """

    def __init__(self):
        self.state = _DORMANT
        self.normal = (0.0, 0.0, 0.0)
        self.tolerance = 0.0
        self.winding_rule = GLU_TESS_WINDING_ODD
        self.boundary_only = False
        self.flag_boundary = False
        self.callbacks = {}
        self._cb = dict.fromkeys(_CALLBACKS.values())
        self.polygon_data = _NULL
        self.mesh = None
        self.last_edge = None
        self.cache = []
        self.empty_cache = False
        self.s_unit = self.t_unit = None
        self._fatal = False

    def __repr__(self):
        names = {GLU_TESS_WINDING_ODD: "ODD", GLU_TESS_WINDING_NONZERO: "NONZERO",
                 GLU_TESS_WINDING_POSITIVE: "POSITIVE", GLU_TESS_WINDING_NEGATIVE: "NEGATIVE",
                 GLU_TESS_WINDING_ABS_GEQ_TWO: "ABS_GEQ_TWO"}
        state = ("dormant", "in polygon", "in contour")[self.state]
        return (f"GLUtesselator(winding_rule={names[self.winding_rule]}, "
                f"boundary_only={self.boundary_only}, {state})")

    # --- PyOpenGL's methods ------------------------------------------------------------

    def addCallback(self, which, function):
        """PyOpenGL's method behind gluTessCallback."""
        return gluTessCallback(self, which, function)

    def gluTessVertex(self, location, data=None):
        return gluTessVertex(self, location, data)

    def gluTessBeginPolygon(self, data):
        return gluTessBeginPolygon(self, data)

    # --- callback dispatch (tess.h's CALL_*_OR_*_DATA) ------------------------------------

    @property
    def _pd(self):
        """The polygon data as a *_DATA callback sees it (NULL arrives as None)."""
        pd = self.polygon_data
        return None if pd is _NULL else pd

    def _error(self, code):
        cb = self._cb
        if cb["error_data"] is not None:
            cb["error_data"](code, self._pd)
        elif cb["error"] is not None:
            cb["error"](code)

    def begin(self, kind):
        cb = self._cb
        if cb["begin_data"] is not None:
            cb["begin_data"](kind, self._pd)
        elif cb["begin"] is not None:
            cb["begin"](kind)

    def vertex(self, data):
        cb = self._cb
        if cb["vertex_data"] is not None:
            if self.polygon_data is _NULL:
                cb["vertex_data"](data)
            else:
                cb["vertex_data"](data, self.polygon_data)
        elif cb["vertex"] is not None:
            cb["vertex"](data)

    def end(self):
        cb = self._cb
        if cb["end_data"] is not None:
            cb["end_data"](self._pd)
        elif cb["end"] is not None:
            cb["end"]()

    def edge_flag(self, flag):
        cb = self._cb
        if cb["edge_flag_data"] is not None:
            cb["edge_flag_data"](flag, self._pd)
        elif cb["edge_flag"] is not None:
            cb["edge_flag"](flag)

    def _combine(self, coords, data, weights):
        """(True, new data) from the combine callback, or (False, None) without one."""
        cb = self._cb
        c = np.array(coords, dtype=np.float64)
        w = np.array(weights, dtype=np.float32)
        if cb["combine_data"] is not None:
            return True, cb["combine_data"](c, list(data), w, self._pd)
        if cb["combine"] is not None:
            return True, cb["combine"](c, list(data), w)
        return False, None

    # --- the state machine -------------------------------------------------------------

    def _goto_state(self, new_state):
        """Reach ``new_state`` one level at a time, reporting each missing call."""
        while self.state != new_state:
            if self.state < new_state:
                if self.state == _DORMANT:
                    self._error(GLU_TESS_MISSING_BEGIN_POLYGON)
                    _begin_polygon(self, _NULL)
                elif self.state == _IN_POLYGON:
                    self._error(GLU_TESS_MISSING_BEGIN_CONTOUR)
                    _begin_contour(self)
            else:
                if self.state == _IN_CONTOUR:
                    self._error(GLU_TESS_MISSING_END_CONTOUR)
                    _end_contour(self)
                elif self.state == _IN_POLYGON:
                    self._error(GLU_TESS_MISSING_END_POLYGON)
                    self._make_dormant()      # the polygon is dropped, not tessellated

    def _require(self, state):
        if self.state != state:
            self._goto_state(state)

    def _make_dormant(self):
        self.mesh = None
        self.state = _DORMANT
        self.last_edge = None

    def _add_vertex(self, coords, data):
        e = self.last_edge
        if e is None:
            # A self-loop: one vertex, one edge.
            e = self.mesh.make_edge()
            Mesh.splice(e, e.sym)
        else:
            # The new vertex follows e around the contour's face.
            Mesh.split_edge(e)
            e = e.lnext
        e.org.data = data
        e.org.coords = [coords[0], coords[1], coords[2]]
        # A CCW contour adds +1 to the winding number of its inside.
        e.winding = 1
        e.sym.winding = -1
        self.last_edge = e

    def _empty_cache(self):
        self.mesh = Mesh()
        for coords, data in self.cache:
            self._add_vertex(coords, data)
        self.cache = []
        self.empty_cache = False


# --- helpers -----------------------------------------------------------------------------

def _tess(op: str, tess) -> GLUtesselator:
    if not isinstance(tess, GLUtesselator):
        raise ArgumentTypeError(op, "tess", tess, "a GLUtesselator object from gluNewTess()")
    return tess


def _location(op: str, location):
    """The three float64 coordinates of a vertex (list, tuple, array, ctypes array)."""
    try:
        arr = np.asarray(location)
        if arr.dtype.kind not in "biuf":
            raise TypeError
        arr = arr.astype(np.float64)
    except (TypeError, ValueError):
        raise ArgumentTypeError(op, "location", location,
                                "3 numbers (a list, tuple or array of GLdouble)") from None
    if arr.size != 3:
        raise ArgumentValueError(op, "location", location,
                                 f"3 doubles (got {arr.size} values)")
    return [float(x) for x in arr.reshape(-1)]


def _begin_polygon(tess, data):
    tess._require(_DORMANT)
    tess.state = _IN_POLYGON
    tess.cache = []
    tess.empty_cache = False
    tess.mesh = None
    tess.polygon_data = data


def _begin_contour(tess):
    tess._require(_IN_POLYGON)
    tess.state = _IN_CONTOUR
    tess.last_edge = None
    if tess.cache:
        # Flag rather than flush, so an empty contour (gluNextContour twice) is harmless.
        tess.empty_cache = True


def _end_contour(tess):
    tess._require(_IN_CONTOUR)
    tess.state = _IN_POLYGON


def _end_polygon(tess):
    tess._require(_IN_POLYGON)
    tess.state = _DORMANT
    try:
        if tess.mesh is None:
            if not tess.flag_boundary:
                # The fast path: one contour drawn as a single fan if it can be.
                if render.render_cache(tess, tess.cache, tess.normal, tess.winding_rule,
                                       tess.boundary_only):
                    return
            tess._empty_cache()
        mesh = tess.mesh
        normal.project_polygon(tess, mesh)
        sweep.compute_interior(tess, mesh)
        if not tess._fatal:
            if tess.boundary_only:
                monotone.set_winding_number(mesh, 1, True)
            else:
                monotone.tessellate_interior(mesh)
            if any(tess._cb[k] is not None for k in _RENDER_CALLBACKS):
                if tess.boundary_only:
                    render.render_boundary(tess, mesh)
                else:
                    render.render_mesh(tess, mesh, tess.flag_boundary)
    finally:
        tess.mesh = None
        tess.cache = []
        tess.polygon_data = _NULL


# --- entry points ------------------------------------------------------------------------

def gluNewTess():
    """A new tessellator: winding rule ODD, no callbacks, normal computed."""
    return GLUtesselator()


def gluDeleteTess(tess):
    """Release a tessellator (reporting an unfinished polygon first, as libGLU does)."""
    _tess("gluDeleteTess", tess)._require(_DORMANT)


def gluTessBeginPolygon(tess, data=None):
    """Start a polygon (libGLU: GLU_TESS_MISSING_END_* first if one is open).

    Parameters
    ----------
    tess : GLUtesselator
    data : object, optional
        Handed to the *_DATA callbacks until gluTessEndPolygon.
    """
    _begin_polygon(_tess("gluTessBeginPolygon", tess), data)


def gluTessBeginContour(tess):
    _begin_contour(_tess("gluTessBeginContour", tess))


def gluTessVertex(tess, location, data=None):
    """Add a vertex to the current contour.

    Parameters
    ----------
    tess : GLUtesselator
    location : sequence of 3 numbers
        A list, tuple, NumPy or ctypes array of x, y, z (clamped to
        +-GLU_TESS_MAX_COORD with GLU_TESS_COORD_TOO_LARGE).
    data : object, optional
        What the vertex callback receives for this vertex (the combine
        callback sees it too).  Demos pass the coordinates themselves and use
        glVertex3dv as the callback.

    Raises
    ------
    ArgumentTypeError
        ``location`` is not numbers.
    ArgumentValueError
        ``location`` does not hold exactly 3 values (PyOpenGL's ValueError).
    """
    _tess("gluTessVertex", tess)
    coords = _location("gluTessVertex", location)
    tess._require(_IN_CONTOUR)
    if tess.empty_cache:
        tess._empty_cache()
        tess.last_edge = None
    too_large = False
    for i in range(3):
        x = coords[i]
        if x < -GLU_TESS_MAX_COORD:
            coords[i] = -GLU_TESS_MAX_COORD
            too_large = True
        if x > GLU_TESS_MAX_COORD:
            coords[i] = GLU_TESS_MAX_COORD
            too_large = True
    if too_large:
        tess._error(GLU_TESS_COORD_TOO_LARGE)
    if tess.mesh is None:
        if len(tess.cache) < _MAX_CACHE:
            tess.cache.append((coords, data))
            return
        tess._empty_cache()
    tess._add_vertex(coords, data)


def gluTessEndContour(tess):
    _end_contour(_tess("gluTessEndContour", tess))


def gluTessEndPolygon(tess):
    """Tessellate the polygon and emit it through the callbacks."""
    _end_polygon(_tess("gluTessEndPolygon", tess))


def gluTessCallback(tess, which, function):
    """Set, or with None clear, a tessellator callback.

    Parameters
    ----------
    tess : GLUtesselator
    which : int
        GLU_TESS_BEGIN, _VERTEX, _END, _EDGE_FLAG, _COMBINE, _ERROR, their
        _DATA forms, or the legacy GLU_BEGIN, GLU_VERTEX, GLU_END,
        GLU_EDGE_FLAG, GLU_ERROR (the same numbers).
    function : callable or None
        Called with the arguments listed in the module docstring.  Setting
        an edge-flag callback makes every triangle a separate GL_TRIANGLES one.

    Returns
    -------
    callable or None
        ``function`` (PyOpenGL returns its ctypes wrapper).

    Raises
    ------
    ArgumentValueError
        ``which`` is not a callback type (PyOpenGL raises ValueError).
    ArgumentTypeError
        ``function`` is not callable.
    """
    _tess("gluTessCallback", tess)
    w = V.integer("gluTessCallback", "which", which, "a GLU_TESS_* callback enum")
    if w not in _CALLBACKS:
        # PyOpenGL refuses an unknown type itself, before libGLU could report it.
        raise ArgumentValueError("gluTessCallback", "which", which,
                                 "a GLU_TESS_* callback enum (GLU_TESS_BEGIN .. "
                                 "GLU_TESS_COMBINE_DATA)")
    if function is not None and not callable(function):
        raise ArgumentTypeError("gluTessCallback", "function", function, "a callable or None")
    name = _CALLBACKS[w]
    tess._cb[name] = function
    if function is None:
        tess.callbacks.pop(w, None)
    else:
        tess.callbacks[w] = function
    if name in ("edge_flag", "edge_flag_data"):
        # Edge flags force separate triangles (no fans, strips or the fast path).
        tess.flag_boundary = function is not None
    return function


def _double(op, name, v):
    if isinstance(v, (bool, np.bool_)):
        return float(v)
    try:
        return float(v)
    except (TypeError, ValueError):
        raise ArgumentTypeError(op, name, v, "a number (GLdouble)") from None


def gluTessProperty(tess, which, data):
    """Set a tessellator property, reporting bad ones as libGLU does.

    Parameters
    ----------
    tess : GLUtesselator
    which : int
        GLU_TESS_WINDING_RULE (GLU_TESS_WINDING_ODD, _NONZERO, _POSITIVE,
        _NEGATIVE or _ABS_GEQ_TWO), GLU_TESS_BOUNDARY_ONLY (non-zero: output
        GL_LINE_LOOPs of the boundary) or GLU_TESS_TOLERANCE (0..1, unused).
        Anything else: GLU_INVALID_ENUM through the error callback.
    data : float
        The value.  A tolerance outside [0, 1] or a non-integral winding
        rule: GLU_INVALID_VALUE, nothing changed.
    """
    _tess("gluTessProperty", tess)
    w = V.integer("gluTessProperty", "which", which, "a GLU_TESS_* property enum")
    value = _double("gluTessProperty", "data", data)
    if w == GLU_TESS_TOLERANCE:
        if value < 0.0 or value > 1.0 or math.isnan(value):
            return tess._error(GLU_INVALID_VALUE)
        tess.tolerance = value
        return None
    if w == GLU_TESS_WINDING_RULE:
        if not math.isfinite(value) or value != int(value):
            return tess._error(GLU_INVALID_VALUE)
        if int(value) in _WINDING_RULES:
            tess.winding_rule = int(value)
            return None
        # libGLU falls through into the boundary-only case here (see the module docstring).
        tess.boundary_only = value != 0
        return None
    if w == GLU_TESS_BOUNDARY_ONLY:
        tess.boundary_only = value != 0
        return None
    return tess._error(GLU_INVALID_ENUM)


def gluGetTessProperty(tess, which, data=None):
    """The value of a property as a float (0.0 and GLU_INVALID_ENUM for an unknown one).

    With ``data`` (an array or list of at least one element, a ctypes array, or
    ``ctypes.byref(GLdouble())``) the value is also written there and None is
    returned, as PyOpenGL does.  (A bare ctypes scalar arrives as its value,
    texgl unwrapping ctypes scalars at the API boundary, and is refused.)
    """
    _tess("gluGetTessProperty", tess)
    w = V.integer("gluGetTessProperty", "which", which, "a GLU_TESS_* property enum")
    if w == GLU_TESS_TOLERANCE:
        value = float(tess.tolerance)
    elif w == GLU_TESS_WINDING_RULE:
        value = float(tess.winding_rule)
    elif w == GLU_TESS_BOUNDARY_ONLY:
        value = float(bool(tess.boundary_only))
    else:
        value = 0.0
        tess._error(GLU_INVALID_ENUM)
    if data is None:
        return value
    from ..._surface import write_output
    try:
        write_output("gluGetTessProperty", data, [value])
    except (TypeError, ValueError):
        raise ArgumentTypeError("gluGetTessProperty", "data", data,
                                "None, an array or list of 1 double, a ctypes array or "
                                "ctypes.byref(GLdouble())") from None
    return None


def gluTessNormal(tess, valueX, valueY, valueZ):
    """The polygon normal; (0, 0, 0) lets the tessellator compute it."""
    _tess("gluTessNormal", tess)
    tess.normal = (_double("gluTessNormal", "valueX", valueX),
                   _double("gluTessNormal", "valueY", valueY),
                   _double("gluTessNormal", "valueZ", valueZ))


# Obsolete GLU 1.1 interface.

def gluBeginPolygon(tess):
    _tess("gluBeginPolygon", tess)
    _begin_polygon(tess, _NULL)
    _begin_contour(tess)


def gluNextContour(tess, type):
    """Start the next contour (``type``, GLU_EXTERIOR and so on, is ignored, as in libGLU)."""
    _tess("gluNextContour", tess)
    _end_contour(tess)
    _begin_contour(tess)


def gluEndPolygon(tess):
    _tess("gluEndPolygon", tess)
    _end_contour(tess)
    _end_polygon(tess)


GLUtessellator = GLUtesselator
