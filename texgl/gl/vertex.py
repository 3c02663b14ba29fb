"""Immediate-mode vertices (spec 2.6-2.7): glBegin/glEnd, glVertex, glColor,
glTexCoord, glMultiTexCoord, glNormal, glSecondaryColor, glFogCoord,
glEdgeFlag, glRect.

The typed variants (glVertex3f, glColor4ubv, ...) are generated from one
table, as PyOpenGL's are.  glVertex appends a position and a reference to the
current attribute record; the arrays are built once, at glEnd, and the whole
batch goes down the pipeline (no per-vertex pipeline work in Python).
"""

from __future__ import annotations

import functools

import numpy as np

from ..errors import ArgumentTypeError
from ..pipeline.modes import Primitive
from ..state import draw as state_draw
from ..state.gl_state import ImmediateBatch
from ..state import limits
from . import _context as C
from . import lists
from .constants import GL_TEXTURE0

# Integer -> float conversion of colours and normals (spec 2.7, table 2.9, the
# GL <= 4.1 rule that Mesa applies in compatibility contexts of version < 4.2).
_NORMALIZE = {
    "b": lambda c: (2.0 * c + 1.0) / 255.0,
    "ub": lambda c: c / 255.0,
    "s": lambda c: (2.0 * c + 1.0) / 65535.0,
    "us": lambda c: c / 65535.0,
    "i": lambda c: (2.0 * c + 1.0) / 4294967295.0,
    "ui": lambda c: c / 4294967295.0,
    "f": float,
    "d": float,
}
_INT_RANGES = {"b": (-128, 127), "ub": (0, 255), "s": (-32768, 32767), "us": (0, 65535),
               "i": (-2**31, 2**31 - 1), "ui": (0, 2**32 - 1)}


def _wrap_int(suffix, v):
    """Convert a Python number as C would store it in the suffix's type."""
    lo, hi = _INT_RANGES[suffix]
    v = int(v)
    return (v - lo) % (hi - lo + 1) + lo


def _plain(suffix):
    if suffix in ("f", "d"):
        return float
    return lambda v: float(_wrap_int(suffix, v))


def _normalized(suffix):
    if suffix in ("f", "d"):
        return float
    conv = _NORMALIZE[suffix]
    return lambda v: conv(_wrap_int(suffix, v))


def _vector(op, v, n):
    try:
        vals = np.asarray(v).reshape(-1)
    except Exception:
        raise TypeError(f"{op} expects a sequence of {n} numbers") from None
    if vals.size < n:
        raise ValueError(f"{op} expects {n} values, got {vals.size}")
    return vals[:n].tolist()


# --- glBegin / glEnd ---------------------------------------------------------

def glBegin(mode):
    ctx = C.current()
    st = ctx.state
    if st.batch is not None:
        return C.invalid_operation("glBegin", mode, hint="glBegin inside glBegin/glEnd")
    try:
        prim = Primitive(int(mode))
    except ValueError:
        return C.invalid_enum("glBegin", mode)
    st.batch = ImmediateBatch(prim, st.current.edge_flag)


def glEnd():
    ctx = C.current()
    st = ctx.state
    batch = st.batch
    if batch is None:
        return C.invalid_operation("glEnd", hint="glEnd without glBegin")
    st.batch = None
    if len(batch):
        positions, records = batch.arrays()
        state_draw.draw(ctx, batch.mode, positions, records, batch.edge_flags())
    C.check_deferred("glEnd")


def _emit_vertex(x, y, z, w):
    st = C.current().state
    batch = st.batch
    if batch is None:
        return  # spec 2.6: a vertex outside glBegin/glEnd has undefined effect; ignore it
    batch.add((x, y, z, w), st.current.short_record())


def _setter(attr_name, n, fill):
    """A function storing an n-vector (padded by ``fill``) in CurrentState."""
    def store(values):
        cur = C.current().state.current
        setattr(cur, attr_name, tuple(values) + fill[len(values):])
        cur._record = None
    return store


_store_color = _setter("color", 4, (0.0, 0.0, 0.0, 1.0))
_store_secondary = _setter("secondary_color", 4, (0.0, 0.0, 0.0, 1.0))
_store_normal = _setter("normal", 3, (0.0, 0.0, 0.0))


def _store_texcoord(unit, values):
    cur = C.current().state.current
    cur.texcoords[unit] = tuple(values) + (0.0, 0.0, 0.0, 1.0)[len(values):]
    cur._record = None


def _store_fog(values):
    cur = C.current().state.current
    cur.fog_coord = values[0]
    cur._record = None


_SUFFIXES = ("b", "ub", "s", "us", "i", "ui", "f", "d")
_POSITION_SUFFIXES = ("s", "i", "f", "d")
_ns = globals()


def _define(name, fn):
    fn.__name__ = fn.__qualname__ = name
    _ns[name] = fn


def _make_vertex(n, suffix):
    conv = _plain(suffix)
    pad = (0.0, 0.0, 1.0)

    def scalar(*args):
        vals = [conv(a) for a in args]
        if len(vals) != n:
            raise TypeError(f"glVertex{n}{suffix} takes {n} arguments ({len(vals)} given)")
        vals = vals + [0.0, 1.0][n - 2:] if n < 4 else vals
        _emit_vertex(*vals)

    def vector(v):
        scalar(*_vector(f"glVertex{n}{suffix}v", v, n))

    return scalar, vector


for _n in (2, 3, 4):
    for _s in _POSITION_SUFFIXES:
        _a, _b = _make_vertex(_n, _s)
        _define(f"glVertex{_n}{_s}", _a)
        _define(f"glVertex{_n}{_s}v", _b)


def _make_attr(prefix, n, suffix, conv_factory, store, min_n=None):
    conv = conv_factory(suffix)

    def scalar(*args):
        if len(args) != n:
            raise TypeError(f"{prefix}{n}{suffix} takes {n} arguments ({len(args)} given)")
        store([conv(a) for a in args])

    def vector(v):
        scalar(*_vector(f"{prefix}{n}{suffix}v", v, n))

    return scalar, vector


for _n in (3, 4):
    for _s in _SUFFIXES:
        _a, _b = _make_attr("glColor", _n, _s, _normalized, _store_color)
        _define(f"glColor{_n}{_s}", _a)
        _define(f"glColor{_n}{_s}v", _b)
for _s in _SUFFIXES:
    _a, _b = _make_attr("glSecondaryColor", 3, _s, _normalized, _store_secondary)
    _define(f"glSecondaryColor3{_s}", _a)
    _define(f"glSecondaryColor3{_s}v", _b)
    _define(f"glSecondaryColor3{_s}EXT", _a)
    _define(f"glSecondaryColor3{_s}vEXT", _b)
for _s in ("b", "s", "i", "f", "d"):
    _a, _b = _make_attr("glNormal", 3, _s, _normalized, _store_normal)
    _define(f"glNormal3{_s}", _a)
    _define(f"glNormal3{_s}v", _b)
for _n in (1, 2, 3, 4):
    for _s in _POSITION_SUFFIXES:
        _a, _b = _make_attr("glTexCoord", _n, _s, _plain, lambda v: _store_texcoord(0, v))
        _define(f"glTexCoord{_n}{_s}", _a)
        _define(f"glTexCoord{_n}{_s}v", _b)
for _s in ("f", "d"):
    _a, _b = _make_attr("glFogCoord", 1, _s, _plain, _store_fog)
    _define(f"glFogCoord{_s}", _a)
    _define(f"glFogCoord{_s}v", _b)
    _define(f"glFogCoord{_s}EXT", _a)
    _define(f"glFogCoord{_s}vEXT", _b)


# The float and double forms programs call per vertex, written out: the same
# results as the generated ones above, with less Python work per call.  They
# are installed over the finished entry points (install_fast_paths, after the
# display-list and guard wrappers) and hand every call they are not sure of --
# a display list being compiled, no context in this thread, an argument float()
# does not take (a ctypes scalar) -- to that entry point.

def _fast_vertex(slow, n):
    tls = C._tls
    if n == 2:
        def vertex(*args, **kw):
            ctx = tls.ctx
            if ctx is None or lists._ACTIVE or kw or len(args) != 2:
                return slow(*args, **kw)
            try:
                position = (float(args[0]), float(args[1]), 0.0, 1.0)
            except Exception:
                return slow(*args)
            st = ctx.state
            if st.batch is not None:
                st.batch.add(position, st.current.short_record())
    else:
        def vertex(*args, **kw):
            ctx = tls.ctx
            if ctx is None or lists._ACTIVE or kw or len(args) != 3:
                return slow(*args, **kw)
            try:
                position = (float(args[0]), float(args[1]), float(args[2]), 1.0)
            except Exception:
                return slow(*args)
            st = ctx.state
            if st.batch is not None:
                st.batch.add(position, st.current.short_record())
    return vertex


def _fast_texcoord2(slow):
    tls = C._tls

    def texcoord(*args, **kw):
        ctx = tls.ctx
        if ctx is None or lists._ACTIVE or kw or len(args) != 2:
            return slow(*args, **kw)
        try:
            value = (float(args[0]), float(args[1]), 0.0, 1.0)
        except Exception:
            return slow(*args)
        cur = ctx.state.current
        cur.texcoords[0] = value
        cur._record = None
    return texcoord


def _fast_attribute(slow, n, attr, pad):
    """glColor3/4 (pad to alpha 1) and glNormal3: float and double forms store
    their values unchanged (spec 2.7: only integer forms are normalised)."""
    tls = C._tls
    if n == 3:
        def attribute(*args, **kw):
            ctx = tls.ctx
            if ctx is None or lists._ACTIVE or kw or len(args) != 3:
                return slow(*args, **kw)
            try:
                value = (float(args[0]), float(args[1]), float(args[2])) + pad
            except Exception:
                return slow(*args)
            cur = ctx.state.current
            setattr(cur, attr, value)
            cur._record = None
    else:
        def attribute(*args, **kw):
            ctx = tls.ctx
            if ctx is None or lists._ACTIVE or kw or len(args) != 4:
                return slow(*args, **kw)
            try:
                value = (float(args[0]), float(args[1]), float(args[2]), float(args[3]))
            except Exception:
                return slow(*args)
            cur = ctx.state.current
            cur.color = value
            cur._record = None
    return attribute


def _fast_paths() -> dict:
    paths = {}
    for s in ("f", "d"):
        paths[f"glVertex2{s}"] = lambda slow: _fast_vertex(slow, 2)
        paths[f"glVertex3{s}"] = lambda slow: _fast_vertex(slow, 3)
        paths[f"glTexCoord2{s}"] = _fast_texcoord2
        paths[f"glColor3{s}"] = lambda slow: _fast_attribute(slow, 3, "color", (1.0,))
        paths[f"glColor4{s}"] = lambda slow: _fast_attribute(slow, 4, "color", ())
        paths[f"glNormal3{s}"] = lambda slow: _fast_attribute(slow, 3, "normal", ())
    return paths


def install_fast_paths() -> None:
    """Put the per-vertex fast paths in front of the wrapped entry points (idempotent;
    texgl.gl's import does it once every wrapper is in place)."""
    for name, make in _fast_paths().items():
        slow = _ns[name]
        if getattr(slow, "_texgl_fast", False):
            continue
        fast = make(slow)
        functools.update_wrapper(fast, slow)
        fast._texgl_fast = fast._texgl_guarded = fast._texgl_recordable = True
        fast.texgl_ctypes = True
        _ns[name] = fast


def _make_multitex(n, suffix):
    conv = _plain(suffix)
    name = f"glMultiTexCoord{n}{suffix}"

    def scalar(target, *args):
        unit = int(target) - int(GL_TEXTURE0)
        if not 0 <= unit < limits.MAX_TEXTURE_UNITS:
            return C.invalid_enum(name, target, *args)
        if len(args) != n:
            raise TypeError(f"{name} takes {n + 1} arguments ({len(args) + 1} given)")
        _store_texcoord(unit, [conv(a) for a in args])

    def vector(target, v):
        scalar(target, *_vector(name + "v", v, n))

    return scalar, vector


for _n in (1, 2, 3, 4):
    for _s in _POSITION_SUFFIXES:
        _a, _b = _make_multitex(_n, _s)
        for _suffix in ("", "ARB"):
            _define(f"glMultiTexCoord{_n}{_s}{_suffix}", _a)
            _define(f"glMultiTexCoord{_n}{_s}v{_suffix}", _b)


def glEdgeFlag(flag):
    """The current edge flag (spec 2.6.2): whether the edges that the next vertices
    start are boundary edges, drawn in glPolygonMode GL_LINE / GL_POINT."""
    st = C.current().state
    st.current.edge_flag = bool(flag)
    if st.batch is not None:
        st.batch.set_edge_flag(bool(flag))


def glEdgeFlagv(flag):
    glEdgeFlag(_vector("glEdgeFlagv", flag, 1)[0])


# PyOpenGL's polymorphic forms: the argument count picks the variant.
def _polymorphic(op, args, counts):
    """The coordinates of a polymorphic call: n numbers or one sequence of n."""
    if len(args) == 1 and not isinstance(args[0], (int, float, np.number)):
        try:
            vals = np.asarray(args[0], dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            raise ArgumentTypeError(op, "args", args[0],
                                    f"{_counts_text(counts)} numbers or one sequence of them") from None
        args = tuple(vals.tolist())
    if len(args) not in counts:
        raise ArgumentTypeError(op, None, None, message=(
            f"{op} takes {_counts_text(counts)} coordinates (or one sequence of them), "
            f"got {len(args)}"))
    return args


def _counts_text(counts):
    counts = [str(c) for c in counts]
    return counts[0] if len(counts) == 1 else ", ".join(counts[:-1]) + " or " + counts[-1]


def glVertex(*args):
    """PyOpenGL's polymorphic glVertex: 2, 3 or 4 coordinates, or one sequence of them."""
    args = _polymorphic("glVertex", args, (2, 3, 4))
    _ns[f"glVertex{len(args)}d"](*args)


def glColor(*args):
    """PyOpenGL's polymorphic glColor: 3 or 4 components, or one sequence of them."""
    args = _polymorphic("glColor", args, (3, 4))
    _ns[f"glColor{len(args)}d"](*args)


def glTexCoord(*args):
    """PyOpenGL's polymorphic glTexCoord: 1 to 4 coordinates, or one sequence of them."""
    args = _polymorphic("glTexCoord", args, (1, 2, 3, 4))
    _ns[f"glTexCoord{len(args)}d"](*args)


def glNormal(*args):
    """PyOpenGL's polymorphic glNormal: 3 components, or one sequence of them."""
    args = _polymorphic("glNormal", args, (3,))
    glNormal3d(*args)


# --- glRect (spec 2.10) --------------------------------------------------------

def _make_rect(suffix):
    conv = _plain(suffix)
    name = f"glRect{suffix}"

    def rect(x1, y1, x2, y2):
        if not C.outside_begin_end(name, (x1, y1, x2, y2)):
            return
        a, b, c, d = conv(x1), conv(y1), conv(x2), conv(y2)
        # Exactly the polygon (x1,y1), (x2,y1), (x2,y2), (x1,y2) at z = 0.
        glBegin(Primitive.POLYGON)
        _emit_vertex(a, b, 0.0, 1.0)
        _emit_vertex(c, b, 0.0, 1.0)
        _emit_vertex(c, d, 0.0, 1.0)
        _emit_vertex(a, d, 0.0, 1.0)
        glEnd()

    def rectv(v1, v2):
        p = _vector(name + "v", v1, 2)
        q = _vector(name + "v", v2, 2)
        rect(p[0], p[1], q[0], q[1])

    return rect, rectv


for _s in _POSITION_SUFFIXES:
    _a, _b = _make_rect(_s)
    _define(f"glRect{_s}", _a)
    _define(f"glRect{_s}v", _b)

__all__ = [n for n in _ns if n.startswith("gl")]
