"""Vertex arrays (spec 2.8): gl*Pointer, glDrawArrays, glDrawElements, glArrayElement.

PyOpenGL accepts numpy arrays, lists and bytes as the pointer; texgl converts
the data once, when the pointer is set (PyOpenGL keeps a reference to the
array in the same way), into a (count, size) array of the given type.
Drawing gathers all enabled arrays with one fancy-indexing step into the
same per-vertex records immediate mode produces.
"""

from __future__ import annotations

import ctypes

import numpy as np

from ..pipeline.modes import Primitive
from ..pipeline.vertex import VertexRecord
from ..state import draw as state_draw
from . import _check as V
from . import _context as C
from . import constants as K
from ._get_registry import getters

_DTYPES = {
    int(K.GL_BYTE): np.int8, int(K.GL_UNSIGNED_BYTE): np.uint8, int(K.GL_SHORT): np.int16,
    int(K.GL_UNSIGNED_SHORT): np.uint16, int(K.GL_INT): np.int32, int(K.GL_UNSIGNED_INT): np.uint32,
    int(K.GL_FLOAT): np.float32, int(K.GL_DOUBLE): np.float64,
}
_INDEX_DTYPES = {int(K.GL_UNSIGNED_BYTE): np.uint8, int(K.GL_UNSIGNED_SHORT): np.uint16,
                 int(K.GL_UNSIGNED_INT): np.uint32}

# name -> (allowed sizes, allowed types, normalised integer colours?)
_SPECS = {
    "vertex": ((2, 3, 4), (K.GL_SHORT, K.GL_INT, K.GL_FLOAT, K.GL_DOUBLE), False),
    "color": ((3, 4), (K.GL_BYTE, K.GL_UNSIGNED_BYTE, K.GL_SHORT, K.GL_UNSIGNED_SHORT, K.GL_INT,
                       K.GL_UNSIGNED_INT, K.GL_FLOAT, K.GL_DOUBLE), True),
    "secondary_color": ((3,), (K.GL_BYTE, K.GL_UNSIGNED_BYTE, K.GL_SHORT, K.GL_UNSIGNED_SHORT,
                                K.GL_INT, K.GL_UNSIGNED_INT, K.GL_FLOAT, K.GL_DOUBLE), True),
    "normal": ((3,), (K.GL_BYTE, K.GL_SHORT, K.GL_INT, K.GL_FLOAT, K.GL_DOUBLE), True),
    "texcoord": ((1, 2, 3, 4), (K.GL_SHORT, K.GL_INT, K.GL_FLOAT, K.GL_DOUBLE), False),
    "fog_coord": ((1,), (K.GL_FLOAT, K.GL_DOUBLE), False),
    "edge_flag": ((1,), (K.GL_UNSIGNED_BYTE,), False),
    # Colour indices: kept for glGet / glGetPointerv; RGBA mode draws without them.
    "index": ((1,), (K.GL_UNSIGNED_BYTE, K.GL_SHORT, K.GL_INT, K.GL_FLOAT, K.GL_DOUBLE), False),
}
_SPECS = {k: (s, tuple(int(t) for t in ts), n) for k, (s, ts, n) in _SPECS.items()}


def _decode_pointer(data, dtype, size, stride):
    """Turn a client pointer argument into a (count, size) array of ``dtype``."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(bytes(data), np.uint8)
    else:
        try:
            arr = np.asarray(data)
        except Exception:
            raise TypeError("expected a numpy array, a sequence of numbers or bytes") from None
        if arr.dtype == object:
            raise TypeError("vertex array data must be numeric")
        if stride == 0:
            # Like PyOpenGL: the values are converted to the GL type (NaN and inf into
            # an integer type as a C cast would, without NumPy's warning).
            with np.errstate(invalid="ignore"):
                arr = np.ascontiguousarray(arr, dtype=dtype)
            return arr.reshape(-1, size) if arr.size % size == 0 else arr.reshape(-1)[: arr.size // size * size].reshape(-1, size)
        with np.errstate(invalid="ignore"):
            raw = np.ascontiguousarray(arr, dtype=dtype).view(np.uint8).reshape(-1)
    item = np.dtype(dtype).itemsize
    step = stride if stride else size * item
    if raw.size < size * item:
        return np.empty((0, size), dtype)
    count = (raw.size - size * item) // step + 1
    out = np.lib.stride_tricks.as_strided(raw, (count, size * item), (step, 1))
    return np.ascontiguousarray(out).view(dtype).reshape(count, size)


def _pointer(op, name, size, type_, stride, pointer):
    args = (size, type_, stride, pointer)
    if not C.outside_begin_end(op, args):
        return
    sizes, types, _ = _SPECS[name]
    if V.integer(op, "type", type_) not in types:
        return C.invalid_enum(op, *args)
    size, stride = V.integer(op, "size", size), V.integer(op, "stride", stride)
    if size not in sizes or not 0 <= stride <= V.GLSIZEI_MAX:     # spec 2.8: INVALID_VALUE
        return C.invalid_value(op, *args)
    st = C.current().state
    arr = st.arrays.texcoord[st.arrays.client_active_texture] if name == "texcoord" else getattr(st.arrays, name)
    buffer = st.buffers.array_buffer
    if buffer is not None:
        # spec 2.9: with an ARRAY_BUFFER bound the pointer is a byte offset into it.
        data, offset = None, _offset(pointer)
        if offset is None:
            return C.invalid_value(op, *args, hint="with a buffer bound the pointer is a byte offset")
    else:
        data, offset = _decode_pointer(pointer, _DTYPES[int(type_)], int(size), int(stride)), 0
    arr.size, arr.type_name, arr.stride, arr.data = int(size), int(type_), int(stride), data
    arr.buffer, arr.offset = buffer, offset
    arr.pointer = None if buffer is not None else pointer      # for glGetPointerv


def _offset(pointer):
    """A buffer offset given as None, an int or a ctypes pointer (PyOpenGL's forms)."""
    if pointer is None:
        return 0
    value = getattr(pointer, "value", pointer)       # ctypes.c_void_p(offset)
    if value is None:
        return 0
    try:
        off = int(value)
    except (TypeError, ValueError):
        return None
    return off if off >= 0 else None


def _array_data(arr):
    """An enabled array's (count, size) values, from client memory or its buffer object."""
    if arr.buffer is None:
        return arr.data
    # The store is raw bytes: hand it over as a buffer, not as uint8 values.
    return _decode_pointer(memoryview(arr.buffer.data[arr.offset:]), _DTYPES[int(arr.type_name)],
                           arr.size, arr.stride)


def glVertexPointer(size, type, stride, pointer):
    _pointer("glVertexPointer", "vertex", size, type, stride, pointer)


def glColorPointer(size, type, stride, pointer):
    _pointer("glColorPointer", "color", size, type, stride, pointer)


def glSecondaryColorPointer(size, type, stride, pointer):
    _pointer("glSecondaryColorPointer", "secondary_color", size, type, stride, pointer)


def glTexCoordPointer(size, type, stride, pointer):
    _pointer("glTexCoordPointer", "texcoord", size, type, stride, pointer)


def glNormalPointer(type, stride, pointer):
    _pointer("glNormalPointer", "normal", 3, type, stride, pointer)


def glFogCoordPointer(type, stride, pointer):
    _pointer("glFogCoordPointer", "fog_coord", 1, type, stride, pointer)


def glEdgeFlagPointer(stride, pointer):
    _pointer("glEdgeFlagPointer", "edge_flag", 1, K.GL_UNSIGNED_BYTE, stride, pointer)


def glIndexPointer(type, stride, pointer):
    """The colour-index array (spec 2.8); an RGBA context draws without it."""
    _pointer("glIndexPointer", "index", 1, type, stride, pointer)


def glIndexPointerEXT(type, stride, count, pointer):
    """EXT_vertex_array's form of glIndexPointer (``count`` is not used, as in Mesa)."""
    _pointer("glIndexPointerEXT", "index", 1, type, stride, pointer)


def _address(pointer) -> int | None:
    """The address of a client pointer argument, as PyOpenGL's glGetPointerv gives it."""
    if pointer is None:
        return None
    if isinstance(pointer, np.ndarray):
        return pointer.ctypes.data
    if isinstance(pointer, ctypes.Array):
        return ctypes.addressof(pointer)
    if isinstance(pointer, ctypes.c_void_p):
        return pointer.value
    if isinstance(pointer, int):
        return pointer or None
    return None


def glGetPointerv(pname):
    """A vertex array's pointer, or the selection / feedback buffer (spec 6.1.11).

    Returns the address (an int) of the array the pointer was set from when
    it was a numpy or ctypes array; with a buffer object bound when the
    pointer was set, the byte offset; None for a pointer never set.  For
    other argument forms (lists, bytes), which texgl copies, the address of
    texgl's copy.
    """
    op = "glGetPointerv"
    if not C.outside_begin_end(op, (pname,)):
        return None
    st = C.current().state
    key = int(pname)
    if key == int(K.GL_SELECTION_BUFFER_POINTER):
        return _address(st.selection.select_buffer)
    if key == int(K.GL_FEEDBACK_BUFFER_POINTER):
        return _address(st.selection.feedback_buffer)
    get = _POINTER_PNAMES.get(key)
    if get is None:
        return C.invalid_enum(op, pname)
    arr = get(st.arrays)
    if arr.buffer is not None:
        return arr.offset
    got = _address(getattr(arr, "pointer", None))
    if got is None and arr.data is not None:
        got = arr.data.ctypes.data
    return got


_POINTER_PNAMES = {
    int(K.GL_VERTEX_ARRAY_POINTER): lambda a: a.vertex,
    int(K.GL_NORMAL_ARRAY_POINTER): lambda a: a.normal,
    int(K.GL_COLOR_ARRAY_POINTER): lambda a: a.color,
    int(K.GL_SECONDARY_COLOR_ARRAY_POINTER): lambda a: a.secondary_color,
    int(K.GL_INDEX_ARRAY_POINTER): lambda a: a.index,
    int(K.GL_TEXTURE_COORD_ARRAY_POINTER): lambda a: a.texcoord[a.client_active_texture],
    int(K.GL_FOG_COORD_ARRAY_POINTER): lambda a: a.fog_coord,
    int(K.GL_EDGE_FLAG_ARRAY_POINTER): lambda a: a.edge_flag,
}

glSecondaryColorPointerEXT = glSecondaryColorPointer
glFogCoordPointerEXT = glFogCoordPointer


def glClientActiveTexture(texture):
    unit = int(texture) - int(K.GL_TEXTURE0)
    if not 0 <= unit < VertexRecord.MAX_UNITS:
        return C.invalid_enum("glClientActiveTexture", texture)
    C.current().state.arrays.client_active_texture = unit


glClientActiveTextureARB = glClientActiveTexture


def _normalize(values, type_):
    """Integer colours/normals to float (spec 2.7, table 2.9, GL <= 4.1 rule)."""
    if type_ in (int(K.GL_FLOAT), int(K.GL_DOUBLE)):
        return values.astype(np.float32)
    bits = np.dtype(_DTYPES[type_]).itemsize * 8
    v = values.astype(np.float64)
    if np.dtype(_DTYPES[type_]).kind == "u":
        return (v / (2.0 ** bits - 1)).astype(np.float32)
    return ((2.0 * v + 1.0) / (2.0 ** bits - 1)).astype(np.float32)


def gather(st, rows):
    """Positions (float64 (n, 4)) and records for the array elements ``rows``.

    ``rows`` is a slice (glDrawArrays: first .. first + count - 1) or an int64
    index array.  The records reach the last texture unit with an enabled
    array or current coordinates (draws pad the others, state.gl_state.pad_records).
    Returns None when an element lies past the end of an enabled array.
    """
    arrays = st.arrays
    if isinstance(rows, slice):
        n, last = rows.stop - rows.start, rows.stop - 1
    else:
        n = rows.shape[0]
        lo, last = _index_range(rows)
        if lo < 0:
            return None
    sources = _attribute_sources(arrays)
    base = st.current.short_record()
    width = max(len(base), max((cols.stop for _, cols, _ in sources if cols.start
                                >= VertexRecord.TEX0), default=0))
    records = np.empty((n, width), np.float32)
    records[:] = _padded_record(base, width)
    positions = np.empty((n, 4), np.float64)
    vtx = _array_data(arrays.vertex) if arrays.vertex.enabled else None
    if vtx is None:
        positions[:] = (0.0, 0.0, 0.0, 1.0)
    else:
        if last >= vtx.shape[0]:
            return None
        size = arrays.vertex.size
        positions[:, :size] = vtx[rows]
        positions[:, size:] = (0.0, 0.0, 0.0, 1.0)[size:]
    for arr, cols, normalized in sources:
        data = _array_data(arr)
        if data is None:
            continue
        if last >= data.shape[0]:
            return None
        vals = data[rows]
        if normalized:
            vals = _normalize(vals, arr.type_name)
        width = cols.stop - cols.start
        block = records[:, cols]
        block[:, : arr.size] = vals[:, :width]
        if cols == VertexRecord.COLOR and arr.size == 3:
            block[:, 3] = 1.0
        if cols.start >= VertexRecord.TEX0 and arr.size < 4:
            block[:, arr.size:] = (0.0, 0.0, 0.0, 1.0)[arr.size:]
    return positions, records


def _index_range(rows: np.ndarray) -> tuple:
    """(smallest, largest) of the indices, (0, -1) for none.  A few indices are
    compared in Python: a NumPy reduction costs more than the draw's other checks."""
    if rows.shape[0] <= 32:
        values = rows.tolist()
        return (min(values), max(values)) if values else (0, -1)
    return int(rows.min()), int(rows.max())


def _attribute_sources(arrays) -> list:
    """The enabled attribute arrays other than the vertex array, as
    (array, record columns, integer values normalised?) (spec 2.8)."""
    out = []
    for arr, cols, normalized in ((arrays.color, VertexRecord.COLOR, True),
                                  (arrays.secondary_color, VertexRecord.SECONDARY, True),
                                  (arrays.normal, VertexRecord.NORMAL, True),
                                  (arrays.fog_coord, _FOG_COLUMNS, False)):
        if arr.enabled:
            out.append((arr, cols, normalized))
    for u, tc in enumerate(arrays.texcoord):
        if tc.enabled:
            out.append((tc, VertexRecord.texcoord(u), False))
    return out


_FOG_COLUMNS = slice(VertexRecord.FOG, VertexRecord.FOG + 1)
_PADDED: dict = {}


def _padded_record(record: tuple, width: int) -> np.ndarray:
    """``record`` (CurrentState.short_record) as float32, widened to ``width`` columns
    with default texture coordinates; the last few are kept (a program's current
    attributes rarely change between its array draws)."""
    key = (record, width)
    got = _PADDED.get(key)
    if got is None:
        if len(_PADDED) > 64:
            _PADDED.clear()
        got = np.asarray(record + (0.0, 0.0, 0.0, 1.0) * ((width - len(record)) // 4),
                         np.float32)
        _PADDED[key] = got
    return got


def _primitive(op, args, mode):
    try:
        return Primitive(V.integer(op, "mode", mode))
    except ValueError:
        C.invalid_enum(op, *args)
        return None


def _enabled_rows(st):
    """Rows of the shortest enabled array, or None when no vertex array is enabled."""
    if not st.arrays.vertex.enabled or _array_data(st.arrays.vertex) is None:
        return None
    arrays = st.arrays
    rows = None
    for arr in [arrays.vertex, arrays.color, arrays.secondary_color, arrays.normal,
                arrays.fog_coord, *arrays.texcoord]:
        data = _array_data(arr) if arr.enabled else None
        if data is not None:
            rows = data.shape[0] if rows is None else min(rows, data.shape[0])
    return rows


def _draw(op, args, mode, indices):
    ctx = C.current()
    st = ctx.state
    prim = _primitive(op, args, mode)
    if prim is None:
        return
    if not st.arrays.vertex.enabled or _array_data(st.arrays.vertex) is None:
        return  # spec 2.8: nothing is drawn without the vertex array
    got = gather(st, indices)
    edges = _edge_flags(st, indices)
    if got is None or edges is False:
        return C.invalid_operation(op, *args, hint="index beyond the end of an enabled array")
    state_draw.draw(ctx, prim, *got, edges)


def _edge_flags(st, indices):
    """The drawn vertices' edge flags (spec 2.6.2, 2.8): from GL_EDGE_FLAG_ARRAY when it
    is enabled, else the current flag; None when all are boundary, False when an
    index is past the array's end."""
    arr = st.arrays.edge_flag
    if isinstance(indices, slice):
        indices = np.arange(indices.start or 0, indices.stop, dtype=np.int64)
    if arr.enabled:
        data = _array_data(arr)
        if data is not None:
            idx = np.asarray(indices, np.int64)
            if idx.size and int(idx.max()) >= data.shape[0]:
                return False
            flags = data.reshape(data.shape[0], -1)[idx, 0] != 0
            return None if flags.all() else flags
    if st.current.edge_flag:
        return None
    return np.zeros(len(indices), np.bool_)


def glDrawArrays(mode, first, count):
    """Draw elements first .. first + count - 1 of the enabled arrays (spec 2.8).

    Checked before anything is allocated: INVALID_VALUE for a negative first
    or count (or one beyond GLint/GLsizei), INVALID_ENUM for the mode;
    without an enabled vertex array nothing is drawn; elements past the end
    of an enabled array are INVALID_OPERATION; OUT_OF_MEMORY when count
    vertices do not fit texgl.config.MAX_ALLOCATION.
    """
    op = "glDrawArrays"
    args = (mode, first, count)
    if not C.outside_begin_end(op, args):
        return
    f = V.integer(op, "first", first)
    n = V.sizei(op, args, count, "count")
    if n is None:
        return
    if not 0 <= f <= V.GLINT_MAX:
        return C.invalid_value(op, *args, hint="first must be in 0 .. 2**31 - 1")
    if _primitive(op, args, mode) is None:
        return
    st = C.current().state
    rows = _enabled_rows(st)
    if rows is None or n == 0:
        return                    # spec 2.8: nothing is drawn without the vertex array
    if f + n > rows:
        return C.invalid_operation(op, *args, hint=(
            f"elements {f} .. {f + n - 1} go beyond the {rows} of the enabled arrays"))
    if not V.fits(op, args, n * V.VERTEX_BYTES, f"drawing {n} vertices"):
        return
    _draw(op, args, mode, slice(f, f + n))


def _indices(data, dtype, count):
    if isinstance(data, (bytes, bytearray, memoryview)):
        idx = np.frombuffer(bytes(data), dtype)
    else:
        idx = np.asarray(data).reshape(-1).astype(dtype, copy=False)
    return idx[:count].astype(np.int64)


def glDrawElements(mode, count, type, indices):
    """Draw the enabled arrays' elements listed in ``indices`` (spec 2.8).

    The count is checked (GLsizei range, memory budget) before any index is read.
    """
    op = "glDrawElements"
    args = (mode, count, type, indices)
    if not C.outside_begin_end(op, args):
        return
    if V.integer(op, "type", type) not in _INDEX_DTYPES:
        return C.invalid_enum(op, *args)
    n = V.sizei(op, args, count, "count")
    if n is None:
        return
    if _primitive(op, args, mode) is None:
        return
    if _enabled_rows(C.current().state) is not None and not V.fits(
            op, args, n * V.VERTEX_BYTES, f"drawing {n} vertices"):
        return
    count = n
    buffer = C.current().state.buffers.element_array_buffer
    if buffer is not None:
        # spec 2.9: indices is a byte offset into the ELEMENT_ARRAY_BUFFER.
        off = _offset(indices)
        if off is None:
            return C.invalid_value("glDrawElements", *args)
        idx = _indices(buffer.data[off:].tobytes(), _INDEX_DTYPES[int(type)], int(count))
    else:
        idx = _indices(indices, _INDEX_DTYPES[int(type)], int(count))
    if idx.shape[0] < int(count):
        return C.invalid_operation("glDrawElements", *args, hint="fewer indices than count")
    _draw("glDrawElements", args, mode, idx)


def glDrawRangeElements(mode, start, end, count, type, indices):
    op = "glDrawRangeElements"
    if V.integer(op, "end", end) < V.integer(op, "start", start):
        return C.invalid_value("glDrawRangeElements", mode, start, end, count, type, indices)
    glDrawElements(mode, count, type, indices)


def glArrayElement(i):
    """Inside glBegin/glEnd: one vertex taken from the enabled arrays (spec 2.8)."""
    st = C.current().state
    k = V.integer("glArrayElement", "i", i)
    if not 0 <= k <= V.GLINT_MAX:
        return C.invalid_operation("glArrayElement", i, hint="no such array element")
    got = gather(st, np.array([k]))
    if got is None:
        return C.invalid_operation("glArrayElement", i)
    positions, records = got
    if st.batch is None:
        return
    # Attributes set by glArrayElement become current, as with glColor etc. (spec 2.8).
    st.batch.add(positions[0].tolist(), records[0].tolist())


def _array_getters(prefix, get, sized=True, typed=True):
    """glGet entries of one client array: SIZE, TYPE, STRIDE (spec table 6.6)."""
    out = {getattr(K, f"GL_{prefix}_ARRAY_STRIDE"): lambda st: get(st.arrays).stride}
    if sized:
        out[getattr(K, f"GL_{prefix}_ARRAY_SIZE")] = lambda st: get(st.arrays).size
    if typed:
        # ClientArray.type_name is the GL type enum once a pointer was set.
        out[getattr(K, f"GL_{prefix}_ARRAY_TYPE")] = lambda st: (
            int(K.GL_FLOAT) if get(st.arrays).type_name == "float" else int(get(st.arrays).type_name))
    return out


for _args in (("VERTEX", lambda a: a.vertex), ("COLOR", lambda a: a.color),
              ("NORMAL", lambda a: a.normal, False),
              ("TEXTURE_COORD", lambda a: a.texcoord[a.client_active_texture]),
              ("SECONDARY_COLOR", lambda a: a.secondary_color),
              ("FOG_COORD", lambda a: a.fog_coord, False),
              ("EDGE_FLAG", lambda a: a.edge_flag, False, False),
              ("INDEX", lambda a: a.index, False)):
    getters(_array_getters(*_args))

getters({K.GL_CLIENT_ACTIVE_TEXTURE: lambda st: int(K.GL_TEXTURE0) + st.arrays.client_active_texture})


# glInterleavedArrays formats (spec 2.8, table 2.5): (texcoord size, colour
# (size, type), normal?, vertex size).  Components are laid out t, c, n, v.
_F, _UB = int(K.GL_FLOAT), int(K.GL_UNSIGNED_BYTE)
_INTERLEAVED = {
    int(K.GL_V2F): (0, None, False, 2), int(K.GL_V3F): (0, None, False, 3),
    int(K.GL_C4UB_V2F): (0, (4, _UB), False, 2), int(K.GL_C4UB_V3F): (0, (4, _UB), False, 3),
    int(K.GL_C3F_V3F): (0, (3, _F), False, 3), int(K.GL_N3F_V3F): (0, None, True, 3),
    int(K.GL_C4F_N3F_V3F): (0, (4, _F), True, 3), int(K.GL_T2F_V3F): (2, None, False, 3),
    int(K.GL_T4F_V4F): (4, None, False, 4), int(K.GL_T2F_C4UB_V3F): (2, (4, _UB), False, 3),
    int(K.GL_T2F_C3F_V3F): (2, (3, _F), False, 3), int(K.GL_T2F_N3F_V3F): (2, None, True, 3),
    int(K.GL_T2F_C4F_N3F_V3F): (2, (4, _F), True, 3), int(K.GL_T4F_C4F_N3F_V4F): (4, (4, _F), True, 4),
}


def _raw_bytes(pointer) -> bytes:
    """The client memory behind an interleaved-array pointer (floats for lists)."""
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        return bytes(pointer)
    arr = np.asarray(pointer)
    if arr.dtype == object:
        raise TypeError("interleaved array data must be numeric or bytes")
    if arr.dtype.kind in "iu" and not isinstance(pointer, np.ndarray):
        arr = arr.astype(np.float32)          # a Python list of numbers: GLfloat values
    if arr.dtype == np.float64:
        arr = arr.astype(np.float32)
    return np.ascontiguousarray(arr).tobytes()


def glInterleavedArrays(format, stride, pointer):
    """Set up and enable the arrays of an interleaved layout (spec 2.8, table 2.5)."""
    args = (format, stride, pointer)
    if not C.outside_begin_end("glInterleavedArrays", args):
        return
    layout = _INTERLEAVED.get(V.integer("glInterleavedArrays", "format", format))
    if layout is None:
        return C.invalid_enum("glInterleavedArrays", *args)
    if not 0 <= V.integer("glInterleavedArrays", "stride", stride) <= V.GLSIZEI_MAX:
        return C.invalid_value("glInterleavedArrays", *args)
    tsize, color, normal, vsize = layout
    csize = 0 if color is None else (4 if color[1] == _UB else 4 * color[0])
    offsets = {"t": 0, "c": 4 * tsize}
    offsets["n"] = offsets["c"] + csize
    offsets["v"] = offsets["n"] + (12 if normal else 0)
    step = int(stride) or offsets["v"] + 4 * vsize
    raw = _raw_bytes(pointer)
    st = C.current().state
    arrays = st.arrays
    tex = arrays.texcoord[arrays.client_active_texture]

    def put(arr, size, gltype, offset):
        data = _decode_pointer(raw[offset:], _DTYPES[gltype], size, step)
        arr.size, arr.type_name, arr.stride, arr.data, arr.enabled = size, gltype, int(stride), data, True

    for arr in (tex, arrays.color, arrays.normal, arrays.edge_flag, arrays.index,
                arrays.secondary_color, arrays.fog_coord):
        arr.enabled = False
    if tsize:
        put(tex, tsize, _F, offsets["t"])
    if color is not None:
        put(arrays.color, color[0], color[1], offsets["c"])
    if normal:
        put(arrays.normal, 3, _F, offsets["n"])
    put(arrays.vertex, vsize, _F, offsets["v"])


# PyOpenGL's typed pointer forms, e.g. glVertexPointerf(array): the type comes
# from the suffix, the size from the array's last axis, the stride is 0.
_SUFFIX_TYPES = {"b": K.GL_BYTE, "ub": K.GL_UNSIGNED_BYTE, "s": K.GL_SHORT, "us": K.GL_UNSIGNED_SHORT,
                 "i": K.GL_INT, "ui": K.GL_UNSIGNED_INT, "f": K.GL_FLOAT, "d": K.GL_DOUBLE}


def _typed_pointer(base, gltype, sized):
    def fn(pointer):
        arr = np.asarray(pointer, dtype=_DTYPES[int(gltype)])
        if sized:
            size = arr.shape[-1] if arr.ndim > 1 else 1
            return base(size, gltype, 0, arr)
        return base(gltype, 0, arr)
    return fn


for _base, _sized, _suffixes in ((glVertexPointer, True, "b d f i s"),
                                 (glColorPointer, True, "b d f i s ub ui us"),
                                 (glNormalPointer, False, "b d f i s"),
                                 (glTexCoordPointer, True, "b d f i s")):
    for _sfx in _suffixes.split():
        _fn = _typed_pointer(_base, _SUFFIX_TYPES[_sfx], _sized)
        _fn.__name__ = _fn.__qualname__ = f"{_base.__name__}{_sfx}"
        globals()[_fn.__name__] = _fn


def _typed_elements(gltype, dtype):
    def fn(mode, indices):
        idx = np.asarray(indices, dtype=dtype).reshape(-1)
        return glDrawElements(mode, idx.size, gltype, idx)
    return fn


glDrawElementsub = _typed_elements(K.GL_UNSIGNED_BYTE, np.uint8)
glDrawElementsus = _typed_elements(K.GL_UNSIGNED_SHORT, np.uint16)
glDrawElementsui = _typed_elements(K.GL_UNSIGNED_INT, np.uint32)


# --- GL 1.4 multi-draw (spec 2.8) -------------------------------------------------------

def _counts(op, args, values, drawcount):
    n = int(drawcount)
    if n < 0:
        C.invalid_value(op, *args)
        return None
    vals = np.asarray(values if not isinstance(values, (int, np.integer)) else [values])
    vals = vals.reshape(-1)
    if vals.size < n:
        raise ValueError(f"{op}: drawcount is {n} but only {vals.size} values were given")
    return [int(v) for v in vals[:n]]


def glMultiDrawArrays(mode, first, count, drawcount):
    """``drawcount`` glDrawArrays(mode, first[i], count[i]) calls (spec 2.8, GL 1.4)."""
    args = (mode, first, count, drawcount)
    if not C.outside_begin_end("glMultiDrawArrays", args):
        return
    firsts = _counts("glMultiDrawArrays", args, first, drawcount)
    counts = _counts("glMultiDrawArrays", args, count, drawcount)
    if firsts is None or counts is None:
        return
    if any(c < 0 for c in counts):
        return C.invalid_value("glMultiDrawArrays", *args)
    for f, c in zip(firsts, counts):
        glDrawArrays(mode, f, c)


def glMultiDrawElements(mode, count, type, indices, drawcount):
    """``drawcount`` glDrawElements(mode, count[i], type, indices[i]) calls (spec 2.8, GL 1.4).

    ``indices`` is a sequence of index arrays (or, with an element array
    buffer bound, of byte offsets into it).
    """
    args = (mode, count, type, indices, drawcount)
    if not C.outside_begin_end("glMultiDrawElements", args):
        return
    counts = _counts("glMultiDrawElements", args, count, drawcount)
    if counts is None:
        return
    if any(c < 0 for c in counts):
        return C.invalid_value("glMultiDrawElements", *args)
    lists = list(indices)
    if len(lists) < len(counts):
        raise ValueError(f"glMultiDrawElements: drawcount is {len(counts)} but only "
                         f"{len(lists)} index arrays were given")
    for c, idx in zip(counts, lists):
        glDrawElements(mode, c, type, idx)


glMultiDrawArraysEXT, glMultiDrawElementsEXT = glMultiDrawArrays, glMultiDrawElements


# --- EXT_vertex_array: the GL 1.0 extension's pointer calls carry a count ----------------

def glVertexPointerEXT(size, type, stride, count, pointer):
    """EXT_vertex_array: glVertexPointer with the array's vertex count (unused, as in GL 1.1)."""
    glVertexPointer(size, type, stride, pointer)


def glColorPointerEXT(size, type, stride, count, pointer):
    glColorPointer(size, type, stride, pointer)


def glTexCoordPointerEXT(size, type, stride, count, pointer):
    glTexCoordPointer(size, type, stride, pointer)


def glNormalPointerEXT(type, stride, count, pointer):
    glNormalPointer(type, stride, pointer)


def glEdgeFlagPointerEXT(stride, count, pointer):
    glEdgeFlagPointer(stride, pointer)
