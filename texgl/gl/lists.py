"""Display lists (spec 5.4): glGenLists, glNewList, glEndList, glCallList,
glCallLists, glListBase, glDeleteLists, glIsList; and the recording hook.

Recording is generic (TinyGL's op-record idea).  :func:`install` wraps every
*listable* gl* function of an area module in place with :func:`recordable`;
``texgl.gl`` does that for all area modules when it is imported, so every
caller -- texgl.GL, texgl.GLU, GLUT, internal calls through module globals --
sees the wrapper.  While no list is under construction the wrapper costs one
global check.  While one is, a call is appended to the list as an
:class:`~texgl.state.lists.Op` with its arguments copied, and executed too in
GL_COMPILE_AND_EXECUTE mode.  A recorded call that itself calls wrapped entry
points (glRect -> glBegin ...) is recorded once: the inner calls run while
recording is suspended.

Commands that are *not* compiled but executed at once (spec 5.4) are never
wrapped: glGen*/glDelete*/glIs*/glGet*/glAre*, glNewList/glEndList,
glReadPixels, glPixelStore, glFinish/glFlush, glFeedbackBuffer,
glSelectBuffer, glRenderMode, gl*Pointer, glInterleavedArrays,
glEnable/DisableClientState, glClientActiveTexture, glPush/PopClientAttrib
and the buffer-object calls; glTexImage* with a proxy target runs at once too.

Client data is dereferenced at compile time (spec 5.4): arguments are copied;
glDrawArrays, glDrawElements, glDrawRangeElements and glArrayElement record
the enabled arrays' elements as they are when compiled; commands that unpack
pixels record the GL_UNPACK_* state of compile time.  Errors of recorded
commands are generated when the list is executed.
"""

from __future__ import annotations

import copy
import ctypes
import functools
import re
import threading
import types

import numpy as np

from ..errors import GLError
from ..state.gl_state import ClientArray
from ..state.lists import MAX_LIST_NESTING, Op, list_state
from . import _check as V
from . import _context as C
from . import constants as K
from ._get_registry import getters

__all__ = ["glGenLists", "glNewList", "glEndList", "glCallList", "glCallLists", "glListBase",
           "glDeleteLists", "glIsList", "recordable", "install", "is_listable"]

# Number of contexts with a list under construction: the wrappers' fast-path test.
# Changed under _ACTIVE_LOCK (contexts in several threads may compile at once).
_ACTIVE = 0
_ACTIVE_LOCK = threading.Lock()

# --- which commands are compiled (spec 5.4) -------------------------------------------

_IMMEDIATE_PREFIXES = (
    "glGet", "glIs", "glGen", "glDelete", "glAre", "glNewList", "glEndList",
    "glReadPixels", "glPixelStore", "glFinish", "glFlush", "glFeedbackBuffer",
    "glSelectBuffer", "glRenderMode", "glInterleavedArrays", "glEnableClientState",
    "glDisableClientState", "glClientActiveTexture", "glPushClientAttrib",
    "glPopClientAttrib", "glBindBuffer", "glBufferData", "glBufferSubData", "glMapBuffer",
    "glUnmapBuffer", "glEnableVertexAttribArray", "glDisableVertexAttribArray",
    # Not recorded itself: its glDrawArrays / glDrawElements calls are, each
    # dereferencing the arrays at compile time (spec 5.4).
    "glMultiDraw",
)
_EXT_SUFFIX = re.compile(r"(ARB|EXT|NV|ATI|SGIS|MESA)$")


def is_listable(name: str) -> bool:
    """Whether the GL command ``name`` is compiled into display lists (spec 5.4)."""
    if not name.startswith("gl"):
        return False
    if name.startswith(_IMMEDIATE_PREFIXES):
        return False
    # All vertex array pointer commands are client state.
    return not _EXT_SUFFIX.sub("", name).endswith("Pointer")


# --- the wrapper ----------------------------------------------------------------------

def recordable(fn):
    """Wrap ``fn`` so calls are recorded while a display list is being compiled.

    Also usable as a decorator for non-gl functions that draw without going
    through gl* entry points (a vectorised GLUT shape, say): the whole call is
    then one record and replays by calling ``fn`` again.

    Parameters
    ----------
    fn : callable

    Returns
    -------
    callable
        A wrapper with ``fn``'s name, docstring and signature (``__wrapped__``).
    """
    if getattr(fn, "_texgl_recordable", False):
        return fn

    @functools.wraps(fn)
    def entry(*args, **kwargs):
        if not _ACTIVE:
            return fn(*args, **kwargs)
        return _compile_call(fn, args, kwargs)

    entry._texgl_recordable = True
    return entry


def install(module, predicate=None) -> None:
    """Replace the listable gl* functions of ``module`` by :func:`recordable` wrappers.

    Parameters
    ----------
    module : module
    predicate : callable, optional
        ``predicate(name) -> bool`` chooses the functions instead of
        :func:`is_listable` -- e.g. ``lambda n: n.startswith(("glutSolid",
        "glutWire"))`` for GLUT shapes that draw without gl* calls.

    Aliases (``glLoadMatrix = glLoadMatrixd``) get the same wrapper.  Idempotent.
    """
    chosen = is_listable if predicate is None else predicate
    wrapped = {}
    ns = vars(module)
    for name, obj in list(ns.items()):
        if not (name.startswith("gl") and isinstance(obj, types.FunctionType)):
            continue
        if getattr(obj, "_texgl_recordable", False) or not chosen(name):
            continue
        w = wrapped.get(id(obj))
        if w is None:
            w = wrapped[id(obj)] = recordable(obj)
        setattr(module, name, w)


def _compile_call(fn, args, kwargs):
    """The slow path: a list may be under construction on the current context."""
    ctx = C.peek()
    if ctx is None:
        return fn(*args, **kwargs)
    ls = list_state(ctx.state)
    if ls.building is None or ls.suspended:
        return fn(*args, **kwargs)
    capture = _CAPTURES.get(fn.__name__, _capture_plain)
    op = capture(ctx.state, fn, args, kwargs)
    if op is None:                      # executed immediately (a proxy texture image)
        return fn(*args, **kwargs)
    ls.building.append(op)
    if not ls.execute:
        return None
    ls.suspended += 1
    try:
        return fn(*args, **kwargs)
    finally:
        ls.suspended -= 1


# --- copying arguments at compile time -------------------------------------------------

_IMMUTABLE = (int, float, complex, str, bytes, bool, type(None), np.generic)


def copy_arg(v):
    """A copy of a call argument that later changes to the caller's object cannot reach."""
    if isinstance(v, _IMMUTABLE):
        return v
    if isinstance(v, np.ndarray):
        return v.copy()
    if isinstance(v, list):
        return [copy_arg(x) for x in v]
    if isinstance(v, tuple):
        return tuple(copy_arg(x) for x in v)
    if isinstance(v, bytearray):
        return bytearray(v)
    if isinstance(v, memoryview):
        return v.tobytes()
    if isinstance(v, (ctypes.Array, ctypes._SimpleCData)):
        return type(v).from_buffer_copy(v)   # same type: raw-memory semantics kept
    try:
        return copy.deepcopy(v)
    except (TypeError, copy.Error):
        # An uncopyable object (a callback, a handle): compile-time copies are
        # only required for client data (spec 5.4), so keep the reference.
        return v


def _capture_plain(st, fn, args, kwargs):
    return Op(fn.__name__, fn, tuple(copy_arg(a) for a in args),
              {k: copy_arg(v) for k, v in kwargs.items()})


# Pixel-unpacking commands use the GL_UNPACK_* state of compile time (spec 5.4).
_UNPACKS = re.compile(r"^gl(TexImage|TexSubImage|CompressedTexImage|DrawPixels|Bitmap|PolygonStipple|ColorTable|"
                      r"ColorSubTable|ConvolutionFilter|SeparableFilter)")
_PROXIES = {int(K.GL_PROXY_TEXTURE_1D), int(K.GL_PROXY_TEXTURE_2D), int(K.GL_PROXY_TEXTURE_3D),
            int(K.GL_PROXY_TEXTURE_CUBE_MAP)}


def _capture_unpack(st, fn, args, kwargs):
    name = fn.__name__
    if name.startswith(("glTexImage", "glCompressedTexImage")):
        target = args[0] if args else kwargs.get("target")
        try:
            if int(target) in _PROXIES:     # spec 5.4: proxy images are not compiled
                return None
        except (TypeError, ValueError):
            pass
    unpack = st.pixel_store.unpack           # a frozen PixelStore: keeping it is enough

    def run(*a, **k):
        ps = C.current().state.pixel_store
        saved, ps.unpack = ps.unpack, unpack
        try:
            return fn(*a, **k)
        finally:
            ps.unpack = saved

    op = _capture_plain(st, fn, args, kwargs)
    op.fn = run
    return op


# --- vertex arrays dereferenced at compile time ----------------------------------------

def _client_arrays(st):
    """Every ClientArray of the context's vertex array state."""
    out = []
    for v in vars(st.arrays).values():
        if isinstance(v, ClientArray):
            out.append(v)
        elif isinstance(v, (list, tuple)):
            out.extend(a for a in v if isinstance(a, ClientArray))
    return out


def _array_capture(st, rows):
    """Snapshots of the enabled arrays holding only ``rows`` (None: all rows).

    Returns None if some enabled array is shorter than the rows need (the
    command then reports its error at execution, from full copies).
    """
    from .arrays import _array_data
    snaps = []
    for arr in _client_arrays(st):
        data = _array_data(arr) if arr.enabled else None
        if data is None:
            snaps.append((arr, (False, arr.size, arr.type_name, arr.stride, None, None, 0)))
            continue
        if rows is not None:
            if isinstance(rows, slice):
                if data.shape[0] < rows.stop:
                    return None
            elif rows.size and data.shape[0] <= int(rows.max()):
                return None
            data = data[rows]
        # Buffer-object data is copied too: the list keeps the values of compile time.
        snaps.append((arr, (True, arr.size, arr.type_name, arr.stride, np.array(data), None, 0)))
    return snaps


def _with_arrays(name, fn, snaps, args):
    """An Op that draws from the captured arrays, restoring the live ones afterwards."""
    def run(*a, **k):
        live = [(arr, arr.snapshot()) for arr, _ in snaps]
        for arr, snap in snaps:
            arr.restore(snap)
        try:
            return fn(*a, **k)
        finally:
            for arr, snap in live:
                arr.restore(snap)
    return Op(name, run, tuple(args))


def _capture_draw_arrays(st, fn, args, kwargs):
    try:
        mode, first, count = args
        first, count = int(first), int(count)
    except (TypeError, ValueError):
        return _capture_plain(st, fn, args, kwargs)
    if first < 0 or count < 0:
        return _capture_plain(st, fn, args, kwargs)       # INVALID_VALUE at execution
    snaps = _array_capture(st, slice(first, first + count))
    if snaps is None:
        return _with_arrays(fn.__name__, fn, _array_capture(st, None), args)
    return _with_arrays(fn.__name__, fn, snaps, (mode, 0, count))


_INDEX_TYPES = {int(K.GL_UNSIGNED_BYTE): np.uint8, int(K.GL_UNSIGNED_SHORT): np.uint16,
                int(K.GL_UNSIGNED_INT): np.uint32}


def _decode_indices(count, type_, indices):
    """The first ``count`` indices as int64, or None when they cannot be read."""
    dtype = _INDEX_TYPES.get(int(type_))
    if dtype is None or int(count) < 0:
        return None
    if isinstance(indices, (bytes, bytearray, memoryview)):
        idx = np.frombuffer(bytes(indices), dtype)
    else:
        idx = np.asarray(indices).reshape(-1).astype(dtype)
    idx = idx[: int(count)].astype(np.int64)
    return idx if idx.shape[0] == int(count) else None


def _capture_elements(st, fn, args, kwargs, range_form=False):
    try:
        if range_form:
            mode, start, end, count, type_, indices = args
            if int(end) < int(start):
                raise ValueError
        else:
            mode, count, type_, indices = args
        idx = _decode_indices(count, type_, indices)
    except (TypeError, ValueError):
        idx = None
    if idx is None:
        return _capture_plain(st, fn, args, kwargs)       # the error shows at execution
    uniq, remap = np.unique(idx, return_inverse=True)
    snaps = _array_capture(st, uniq)
    if snaps is None:
        return _with_arrays(fn.__name__, fn, _array_capture(st, None),
                            tuple(copy_arg(a) for a in args))
    remap = remap.reshape(-1).astype(np.uint32)
    if range_form:
        new = (mode, 0, max(len(uniq) - 1, 0), len(remap), K.GL_UNSIGNED_INT, remap)
    else:
        new = (mode, len(remap), K.GL_UNSIGNED_INT, remap)
    return _with_arrays(fn.__name__, fn, snaps, new)


def _capture_array_element(st, fn, args, kwargs):
    try:
        (i,) = args
        i = int(i)
    except (TypeError, ValueError):
        return _capture_plain(st, fn, args, kwargs)
    snaps = _array_capture(st, slice(i, i + 1)) if i >= 0 else None
    if snaps is None:
        return _with_arrays(fn.__name__, fn, _array_capture(st, None), (i,))
    return _with_arrays(fn.__name__, fn, snaps, (0,))


class _Captures(dict):
    """name -> capture function; pixel-unpacking commands are matched by name."""

    def get(self, name, default=None):
        fn = dict.get(self, name)
        if fn is not None:
            return fn
        if _UNPACKS.match(name):
            return _capture_unpack
        return default


_CAPTURES = _Captures({
    "glDrawArrays": _capture_draw_arrays,
    "glDrawArraysEXT": _capture_draw_arrays,
    "glDrawElements": _capture_elements,
    "glDrawRangeElements": lambda st, fn, a, k: _capture_elements(st, fn, a, k, range_form=True),
    "glDrawRangeElementsEXT": lambda st, fn, a, k: _capture_elements(st, fn, a, k, range_form=True),
    "glArrayElement": _capture_array_element,
    "glArrayElementEXT": _capture_array_element,
})


# --- execution -----------------------------------------------------------------------

def _execute(ls, name: int) -> None:
    """Run list ``name`` (nothing for 0, unknown names, or past the nesting limit)."""
    ops = ls.lists.get(name)
    if not ops:
        return
    if ls.depth >= MAX_LIST_NESTING:
        return   # spec 5.4 / Mesa execute_list: deeper calls are ignored, no error
    ls.depth += 1
    ls.suspended += 1
    try:
        for op in ops:
            try:
                op.fn(*op.args, **op.kwargs)
            except GLError as exc:
                # GL keeps executing after an error; the first one is raised at the end.
                if ls.pending_error is None:
                    ls.pending_error = exc
    finally:
        ls.depth -= 1
        ls.suspended -= 1


def _finish(ls) -> None:
    if ls.depth == 0 and ls.pending_error is not None:
        exc, ls.pending_error = ls.pending_error, None
        raise exc


def glGenLists(range):
    """Reserve ``range`` consecutive list names; return the first (spec 5.4).

    Returns 0 (and INVALID_VALUE) for a negative range or one beyond
    GLsizei, 0 for range 0, and 0 without an error when ``range`` consecutive
    names are not available below 2**32 (spec 5.4).  Reserving costs O(1)
    whatever the range.
    """
    op = "glGenLists"
    if not C.outside_begin_end(op, (range,)):
        return 0
    n = V.sizei(op, (range,), range, "range")
    if n is None:
        return 0
    return list_state(C.current().state).gen_names(n)


def glNewList(list, mode):
    """Start compiling list ``list`` in GL_COMPILE or GL_COMPILE_AND_EXECUTE mode.

    The list replaces any old one of that name at glEndList.
    """
    global _ACTIVE
    op = "glNewList"
    args = (list, mode)
    if not C.outside_begin_end(op, args):
        return
    name = V.integer(op, "list", list)
    if name == 0 or not 0 <= name <= V.GLUINT_MAX:   # Mesa's order of checks
        return C.invalid_value(op, *args)
    m = int(mode)
    if m not in (int(K.GL_COMPILE), int(K.GL_COMPILE_AND_EXECUTE)):
        return C.invalid_enum(op, *args)
    ls = list_state(C.current().state)
    if ls.building is not None:
        return C.invalid_operation(op, *args, hint="glNewList inside glNewList/glEndList")
    ls.building = []
    ls.building_name = name
    ls.execute = m == int(K.GL_COMPILE_AND_EXECUTE)
    with _ACTIVE_LOCK:
        _ACTIVE += 1


def glEndList():
    """Finish the list under construction and store it."""
    global _ACTIVE
    op = "glEndList"
    if not C.outside_begin_end(op):
        return
    ls = list_state(C.current().state)
    if ls.building is None:
        return C.invalid_operation(op, hint="glEndList without glNewList")
    ops, ls.building = ls.building, None
    ls.store(ls.building_name, ops)
    ls.building_name = 0
    ls.execute = False
    with _ACTIVE_LOCK:
        _ACTIVE = max(0, _ACTIVE - 1)


def glCallList(list):
    """Execute display list ``list`` (allowed between glBegin and glEnd)."""
    ls = list_state(C.current().state)
    _execute(ls, int(list) & 0xFFFFFFFF)
    _finish(ls)


# glCallLists types: numpy dtype and bytes per list offset (spec 5.4, table 5.7).
_CALL_TYPES = {
    int(K.GL_BYTE): (np.int8, 1), int(K.GL_UNSIGNED_BYTE): (np.uint8, 1),
    int(K.GL_SHORT): (np.int16, 1), int(K.GL_UNSIGNED_SHORT): (np.uint16, 1),
    int(K.GL_INT): (np.int32, 1), int(K.GL_UNSIGNED_INT): (np.uint32, 1),
    int(K.GL_FLOAT): (np.float32, 1),
    int(K.GL_2_BYTES): (np.uint8, 2), int(K.GL_3_BYTES): (np.uint8, 3),
    int(K.GL_4_BYTES): (np.uint8, 4),
}


def _raw_offsets(data, dtype, per, n):
    """The list offsets from client memory (``bytes``, arrays, ctypes) or values (lists)."""
    if isinstance(data, str):
        data = data.encode("latin-1")      # deviation: PyOpenGL 3 ignores str; GL 1.x code meant bytes
    if isinstance(data, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(bytes(data), np.uint8)
    elif isinstance(data, np.ndarray):
        raw = np.ascontiguousarray(data).reshape(-1).view(np.uint8)   # a void* in PyOpenGL: raw memory
    elif isinstance(data, (ctypes.Array, ctypes._SimpleCData)):
        raw = np.frombuffer(bytes(memoryview(data).cast("B")), np.uint8)
    else:
        # Values (a Python list or scalar), converted to the type -- PyOpenGL raises
        # NotImplementedError here; texgl accepts them.
        vals = np.asarray(data).reshape(-1)
        if np.dtype(dtype).kind in "iu":
            vals = np.asarray(data, dtype=np.float64).reshape(-1)
            vals = np.trunc(vals).astype(np.int64)
            info = np.iinfo(dtype)
            vals = (vals - info.min) % (int(info.max) - int(info.min) + 1) + info.min
        raw = np.ascontiguousarray(vals.astype(dtype)).view(np.uint8)
    item = np.dtype(dtype).itemsize * per
    n = min(n, raw.size // item)
    raw = raw[: n * item]
    if per == 1:
        vals = raw.view(dtype)
        if vals.dtype.kind == "f":
            return np.trunc(vals.astype(np.float64)).astype(np.int64)   # Mesa: (GLint) float
        return vals.astype(np.int64)
    b = raw.reshape(n, per).astype(np.int64)
    weights = 256 ** np.arange(per - 1, -1, -1, dtype=np.int64)     # first byte most significant
    return b @ weights


def glCallLists(lists, *args):
    """Execute the lists GL_LIST_BASE + offset for each offset (spec 5.4).

    PyOpenGL's forms: ``glCallLists(bytes)`` (GL_UNSIGNED_BYTE offsets),
    ``glCallLists(sequence or array)`` (values as GL_UNSIGNED_INT) and
    ``glCallLists(n, type, lists)`` with any of the spec's types including
    GL_2_BYTES, GL_3_BYTES and GL_4_BYTES (big-endian byte groups); in the
    three-argument form arrays and bytes are raw memory, as in C.
    """
    op = "glCallLists"
    if not args:
        if isinstance(lists, (bytes, str)):
            data = lists.encode("latin-1") if isinstance(lists, str) else lists
            n, type_ = len(data), int(K.GL_UNSIGNED_BYTE)
        else:
            vals = np.asarray(lists, dtype=np.float64).reshape(-1)
            data = (np.trunc(vals).astype(np.int64) & 0xFFFFFFFF).astype(np.uint32)
            n, type_ = data.size, int(K.GL_UNSIGNED_INT)
    elif len(args) == 2:
        n = V.sizei(op, (lists, *args), lists, "n")
        if n is None:
            return
        type_, data = V.integer(op, "type", args[0]), args[1]
    else:
        raise TypeError("glCallLists(lists) or glCallLists(n, type, lists)")
    spec = _CALL_TYPES.get(type_)
    if spec is None:
        return C.invalid_enum(op, lists, *args)
    offsets = _raw_offsets(data, spec[0], spec[1], n) if n else ()
    ls = list_state(C.current().state)
    base = ls.base
    for off in np.asarray(offsets, np.int64).tolist():
        _execute(ls, (base + off) & 0xFFFFFFFF)
    _finish(ls)


def glListBase(base):
    """Set GL_LIST_BASE, the offset glCallLists adds (spec 5.4)."""
    if C.outside_begin_end("glListBase", (base,)):
        list_state(C.current().state).base = int(base) & 0xFFFFFFFF


def glDeleteLists(list, range):
    """Delete lists list .. list + range - 1; unused names are ignored."""
    op = "glDeleteLists"
    if not C.outside_begin_end(op, (list, range)):
        return
    n = V.sizei(op, (list, range), range, "range")
    if n is None:
        return
    list_state(C.current().state).delete(V.integer(op, "list", list), n)


def glIsList(list):
    """1 if ``list`` names a display list (including names reserved by glGenLists)."""
    if not C.outside_begin_end("glIsList", (list,)):
        return 0
    return 1 if list_state(C.current().state).is_name(V.integer("glIsList", "list", list)) else 0


def _list_mode(st):
    ls = list_state(st)
    if ls.building is None:
        return 0
    return int(K.GL_COMPILE_AND_EXECUTE if ls.execute else K.GL_COMPILE)


getters({
    K.GL_LIST_INDEX: lambda st: list_state(st).building_name if list_state(st).compiling else 0,
    K.GL_LIST_MODE: _list_mode,
    K.GL_LIST_BASE: lambda st: list_state(st).base,
    K.GL_MAX_LIST_NESTING: lambda st: MAX_LIST_NESTING,
})
