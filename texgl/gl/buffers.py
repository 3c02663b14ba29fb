"""Buffer objects (spec 2.9, GL 1.5): glGenBuffers ... glGetBufferParameteriv.

Vertex arrays and element indices may live in buffer objects: while a buffer
is bound to GL_ARRAY_BUFFER, the pointer argument of gl*Pointer is a byte
offset into it (PyOpenGL passes None, an int or a ctypes.c_void_p), and the
data is read when drawing; likewise glDrawElements' indices with
GL_ELEMENT_ARRAY_BUFFER.

glMapBuffer returns, as PyOpenGL does, the address of the data store (an
int, for ``ctypes.memmove`` or ``(ctypes.c_float * n).from_address(p)``);
texgl's int also carries ``.array``, the store as a numpy uint8 view
(read-only under GL_READ_ONLY).  While mapped, glBufferSubData and
glGetBufferSubData are GL_INVALID_OPERATION (spec 2.9); glBufferData and
glDeleteBuffers unmap first.
"""

from __future__ import annotations

import numpy as np

from ..state.gl_state import BufferObject
from . import _check as V
from . import _context as C
from . import constants as K
from ._arrays import pixel_bytes
from ._get_registry import getters

_TARGETS = {int(K.GL_ARRAY_BUFFER): "array_buffer",
            int(K.GL_ELEMENT_ARRAY_BUFFER): "element_array_buffer"}
_USAGES = {int(u) for u in (K.GL_STREAM_DRAW, K.GL_STREAM_READ, K.GL_STREAM_COPY,
                            K.GL_STATIC_DRAW, K.GL_STATIC_READ, K.GL_STATIC_COPY,
                            K.GL_DYNAMIC_DRAW, K.GL_DYNAMIC_READ, K.GL_DYNAMIC_COPY)}


def _buffers():
    return C.current().state.buffers


_ACCESS = {int(a) for a in (K.GL_READ_ONLY, K.GL_WRITE_ONLY, K.GL_READ_WRITE)}


class MappedPointer(int):
    """glMapBuffer's result: the address of the buffer's data store, as PyOpenGL
    returns it, with the store as a numpy uint8 view in ``array``."""

    def __new__(cls, address: int, array: np.ndarray):
        obj = super().__new__(cls, address)
        obj.array = array
        return obj


def _unmap(obj) -> None:
    obj.mapped = None


def glGenBuffers(n):
    """New buffer names (np.uint32 for one, an array for several, as PyOpenGL).

    Names are handed out above the largest one used (like Mesa); only that
    mark is kept, so any count costs O(1) state.  INVALID_VALUE for a
    negative count or one beyond GLsizei; OUT_OF_MEMORY when the names would
    pass 2**32 - 1 or the array of names does not fit the memory budget.
    """
    op = "glGenBuffers"
    if not C.outside_begin_end(op, (n,)):
        return None
    count = V.sizei(op, (n,), n, "n")
    if count is None or not V.fits(op, (n,), count * 8, f"{count} buffer names"):
        return None
    bs = _buffers()
    if bs.next_name + count - 1 > V.GLUINT_MAX:
        return C.out_of_memory(op, n, hint=f"fewer than {count} unused buffer names are left")
    names = np.arange(bs.next_name, bs.next_name + count, dtype=np.uint32)
    bs.next_name += count                 # reserved; the object appears at first bind
    return names[0] if count == 1 else names


def glDeleteBuffers(n, buffers=None):
    """Delete buffer objects; bindings to them revert to 0 (spec 2.9)."""
    op = "glDeleteBuffers"
    if not C.outside_begin_end(op, (n, buffers)):
        return
    if buffers is not None:
        count = V.sizei(op, (n, buffers), n, "n")
        if count is None:
            return
    names = np.atleast_1d(np.asarray(n if buffers is None else buffers))
    if names.dtype.kind not in "biu":
        names = np.array([V.integer(op, "buffers", v) for v in names.reshape(-1).tolist()],
                         np.int64)
    names = names.reshape(-1).astype(np.int64)
    if buffers is not None:
        names = names[:count]
    st = C.current().state
    bs = st.buffers
    for name in names.tolist():
        obj = bs.objects.pop(int(name), None)
        if obj is None:
            continue
        _unmap(obj)                         # spec 2.9: a deleted buffer is unmapped
        for attr in _TARGETS.values():
            if getattr(bs, attr) is obj:
                setattr(bs, attr, None)
        arrays = st.arrays
        for arr in [arrays.vertex, arrays.color, arrays.secondary_color, arrays.normal,
                    arrays.fog_coord, arrays.edge_flag, *arrays.texcoord]:
            if arr.buffer is obj:
                arr.buffer, arr.data = None, None


def glIsBuffer(buffer):
    if not C.outside_begin_end("glIsBuffer", (buffer,)):
        return 0
    return 1 if _buffers().objects.get(int(buffer)) is not None else 0


def glBindBuffer(target, buffer):
    if not C.outside_begin_end("glBindBuffer", (target, buffer)):
        return
    attr = _TARGETS.get(int(target))
    if attr is None:
        return C.invalid_enum("glBindBuffer", target, buffer)
    bs = _buffers()
    name = V.integer("glBindBuffer", "buffer", buffer)
    if not 0 <= name <= V.GLUINT_MAX:
        return C.invalid_value("glBindBuffer", target, buffer, hint="buffer names are GLuint")
    if name == 0:
        setattr(bs, attr, None)
        return
    obj = bs.objects.get(name)
    if obj is None:
        obj = bs.objects[name] = BufferObject(name)
        bs.next_name = max(bs.next_name, name + 1)
    setattr(bs, attr, obj)


def _bound(op, target, args):
    attr = _TARGETS.get(int(target))
    if attr is None:
        C.invalid_enum(op, *args)
        return None
    obj = getattr(_buffers(), attr)
    if obj is None:
        C.invalid_operation(op, *args, hint="no buffer object is bound to the target")
    return obj


def glBufferData(target, size, data=None, usage=None):
    """Create the data store of the bound buffer (spec 2.9): ``size`` bytes from ``data``
    (bytes, array, list, or None for uninitialised contents).

    PyOpenGL's 3-argument form ``glBufferData(target, data, usage)`` takes
    the size from the data (its byte count; lists as GLfloat).
    """
    if usage is None:
        size, data, usage = None, size, data
        if usage is None:
            raise TypeError("glBufferData expects (target, size, data, usage) or "
                            "(target, data, usage)")
        raw = pixel_bytes(data, _element_dtype(data)) if data is not None else None
        size = 0 if raw is None else raw.size
    args = (target, size, data, usage)
    if not C.outside_begin_end("glBufferData", args):
        return
    if int(target) in _TARGETS and int(usage) not in _USAGES:
        return C.invalid_enum("glBufferData", *args)
    n = V.integer("glBufferData", "size", size, "an integer (GLsizeiptr)")
    if n < 0 or n > V.GLSIZEIPTR_MAX:
        return C.invalid_value("glBufferData", *args, hint="size outside 0 .. 2**63 - 1")
    obj = _bound("glBufferData", target, args)
    if obj is None:
        return
    if not V.fits("glBufferData", args, n, f"a {n}-byte buffer"):
        return
    if data is None:
        store = np.zeros(n, np.uint8)
    else:
        raw = pixel_bytes(data, _element_dtype(data))
        if raw is None or raw.size < n:
            return C.invalid_operation("glBufferData", *args, hint=f"data has fewer than {n} bytes")
        store = raw[:n].copy()
    _unmap(obj)                             # spec 2.9: new data unmaps the buffer
    obj.data, obj.usage = store, int(usage)


def _element_dtype(data):
    """Lists become GLfloat (PyOpenGL's default for untyped sequences); arrays keep theirs."""
    if isinstance(data, np.ndarray):
        return data.dtype
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.uint8
    return np.float32


def glBufferSubData(target, offset, size=None, data=None):
    """Replace bytes of the bound buffer's store (spec 2.9); PyOpenGL's
    ``glBufferSubData(target, offset, data)`` takes the size from the data."""
    if data is None and size is not None and not isinstance(size, (int, np.integer)):
        data, size = size, None
    if size is None:
        raw = pixel_bytes(data, _element_dtype(data)) if data is not None else None
        size = 0 if raw is None else raw.size
    args = (target, offset, size, data)
    if not C.outside_begin_end("glBufferSubData", args):
        return
    obj = _bound("glBufferSubData", target, args)
    if obj is None:
        return
    if obj.mapped is not None:
        return C.invalid_operation("glBufferSubData", *args, hint="the buffer is mapped")
    off, n = int(offset), int(size)
    if off < 0 or n < 0 or off + n > obj.data.size:
        return C.invalid_value("glBufferSubData", *args)
    raw = pixel_bytes(data, _element_dtype(data))
    if raw is None or raw.size < n:
        return C.invalid_operation("glBufferSubData", *args, hint=f"data has fewer than {n} bytes")
    obj.data[off:off + n] = raw[:n]


def glGetBufferSubData(target, offset, size, data=None):
    """The bytes [offset, offset + size) of the bound buffer (as bytes, or into ``data``)."""
    args = (target, offset, size)
    if not C.outside_begin_end("glGetBufferSubData", args):
        return None
    obj = _bound("glGetBufferSubData", target, args)
    if obj is None:
        return None
    if obj.mapped is not None:
        C.invalid_operation("glGetBufferSubData", *args, hint="the buffer is mapped")
        return None
    off, n = int(offset), int(size)
    if off < 0 or n < 0 or off + n > obj.data.size:
        C.invalid_value("glGetBufferSubData", *args)
        return None
    chunk = obj.data[off:off + n]
    if isinstance(data, np.ndarray):
        data.reshape(-1).view(np.uint8)[:n] = chunk
        return data
    return chunk.tobytes()


def glGetBufferParameteriv(target, pname):
    args = (target, pname)
    if not C.outside_begin_end("glGetBufferParameteriv", args):
        return None
    obj = _bound("glGetBufferParameteriv", target, args)
    if obj is None:
        return None
    values = {int(K.GL_BUFFER_SIZE): obj.data.size, int(K.GL_BUFFER_USAGE): obj.usage,
              int(K.GL_BUFFER_ACCESS): obj.access,
              int(K.GL_BUFFER_MAPPED): int(obj.mapped is not None)}
    if int(pname) not in values:
        C.invalid_enum("glGetBufferParameteriv", *args)
        return None
    return np.int32(values[int(pname)])


def glMapBuffer(target, access):
    """Map the bound buffer's data store (spec 2.9): returns its address (see the module
    notes; ``.array`` is the numpy view), or None after a GL error."""
    args = (target, access)
    if not C.outside_begin_end("glMapBuffer", args):
        return None
    if int(target) in _TARGETS and int(access) not in _ACCESS:
        C.invalid_enum("glMapBuffer", *args, hint="access must be GL_READ_ONLY, GL_WRITE_ONLY "
                                                  "or GL_READ_WRITE")
        return None
    obj = _bound("glMapBuffer", target, args)
    if obj is None:
        return None
    if obj.mapped is not None:
        C.invalid_operation("glMapBuffer", *args, hint="the buffer is already mapped")
        return None
    view = obj.data.view()
    if int(access) == int(K.GL_READ_ONLY):
        view.flags.writeable = False
    obj.mapped, obj.access = view, int(access)
    return MappedPointer(obj.data.ctypes.data, view)


def glUnmapBuffer(target):
    """Unmap the bound buffer (spec 2.9): GL_TRUE, or GL_FALSE with GL_INVALID_OPERATION
    when it is not mapped."""
    args = (target,)
    if not C.outside_begin_end("glUnmapBuffer", args):
        return False
    obj = _bound("glUnmapBuffer", target, args)
    if obj is None:
        return False
    if obj.mapped is None:
        C.invalid_operation("glUnmapBuffer", *args, hint="the buffer is not mapped")
        return False
    _unmap(obj)
    return True


def glGetBufferPointerv(target, pname, params=None):
    """GL_BUFFER_MAP_POINTER of the bound buffer: its mapped address, or None."""
    args = (target, pname)
    if not C.outside_begin_end("glGetBufferPointerv", args):
        return None
    obj = _bound("glGetBufferPointerv", target, args)
    if obj is None:
        return None
    if int(pname) != int(K.GL_BUFFER_MAP_POINTER):
        C.invalid_enum("glGetBufferPointerv", *args, hint="pname must be GL_BUFFER_MAP_POINTER")
        return None
    if obj.mapped is None:
        return None
    return MappedPointer(obj.data.ctypes.data, obj.mapped)


for _n in ("glGenBuffers", "glDeleteBuffers", "glIsBuffer", "glBindBuffer", "glBufferData",
           "glBufferSubData", "glGetBufferSubData", "glGetBufferParameteriv", "glMapBuffer",
           "glUnmapBuffer", "glGetBufferPointerv"):
    globals()[_n + "ARB"] = globals()[_n]


def _name(obj):
    return 0 if obj is None else obj.name


getters({
    K.GL_ARRAY_BUFFER_BINDING: lambda st: _name(st.buffers.array_buffer),
    K.GL_ELEMENT_ARRAY_BUFFER_BINDING: lambda st: _name(st.buffers.element_array_buffer),
    K.GL_VERTEX_ARRAY_BUFFER_BINDING: lambda st: _name(st.arrays.vertex.buffer),
    K.GL_COLOR_ARRAY_BUFFER_BINDING: lambda st: _name(st.arrays.color.buffer),
    K.GL_NORMAL_ARRAY_BUFFER_BINDING: lambda st: _name(st.arrays.normal.buffer),
    K.GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING:
        lambda st: _name(st.arrays.texcoord[st.arrays.client_active_texture].buffer),
})
