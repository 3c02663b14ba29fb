"""Selection and feedback (spec 5.2, 5.3): glRenderMode, glSelectBuffer, the name
stack, glFeedbackBuffer and glPassThrough; gluPickMatrix is in texgl.GLU.

In GL_SELECT mode each primitive that survives clipping and culling sets the
hit flag and widens the hit's depth range; a hit record (names on the stack,
min and max depth x (2^32 - 1), the names) is written when the name stack
changes and when the mode changes.  In GL_FEEDBACK mode primitives become
tokens (texgl/pipeline/selection.py).  Nothing is rasterized in either.

glRenderMode returns what PyOpenGL's does: leaving GL_SELECT, the list of hit
records (``GLSelectRecord``-like: ``near``, ``far`` as floats in [0, 1],
``names``); leaving GL_FEEDBACK, the parsed feedback records; leaving
GL_RENDER, 0.  A buffer that overflowed raises GLError(GL_STACK_OVERFLOW) there,
as PyOpenGL does.
"""

from __future__ import annotations

import numpy as np

from ..errors import GLError
from ..pipeline import selection as SEL
from . import _context as C
from . import constants as K
from ._get_registry import getters

_MODES = {int(K.GL_RENDER): "render", int(K.GL_SELECT): "select", int(K.GL_FEEDBACK): "feedback"}
_MODE_ENUM = {v: k for k, v in _MODES.items()}
_FEEDBACK_TYPES = {int(K.GL_2D): "2d", int(K.GL_3D): "3d", int(K.GL_3D_COLOR): "3d_color",
                   int(K.GL_3D_COLOR_TEXTURE): "3d_color_texture",
                   int(K.GL_4D_COLOR_TEXTURE): "4d_color_texture"}
_TYPE_ENUM = {v: k for k, v in _FEEDBACK_TYPES.items()}
_DEPTH_SCALE = float(2 ** 32 - 1)


class SelectRecord:
    """One hit record, as PyOpenGL's GLSelectRecord: ``near``, ``far`` (floats in
    [0, 1]) and ``names``; also unpacks as ``near, far, names``."""

    __slots__ = ("near", "far", "names")

    def __init__(self, near, far, names):
        self.near, self.far, self.names = near, far, names

    def __getitem__(self, i):
        return (self.near, self.far, self.names)[i]

    def __len__(self):
        return 3

    def __iter__(self):
        return iter((self.near, self.far, self.names))

    def __repr__(self):
        return f"SelectRecord(near={self.near!r}, far={self.far!r}, names={self.names!r})"


class FeedbackVertex:
    """A feedback vertex, as PyOpenGL's: ``vertex``, ``color``, ``texture`` (None if absent)."""

    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex, self.color, self.texture = vertex, color, texture

    def __repr__(self):
        return f"FeedbackVertex({self.vertex!r}, {self.color!r}, {self.texture!r})"


def _sel():
    return C.current().state.selection


# --- hit records ---------------------------------------------------------------------

def _write_select(sel, values) -> None:
    for v in values:
        if sel.select_used < sel.select_size:
            sel.select_buffer[sel.select_used] = np.uint32(v)
            sel.select_used += 1
        else:
            sel.select_overflow = True


def _flush_hit(sel) -> None:
    """Write the pending hit record (spec 5.2) and clear the hit flag."""
    if not sel.hit:
        return
    lo = int(round(min(max(sel.hit_min, 0.0), 1.0) * _DEPTH_SCALE))
    hi = int(round(min(max(sel.hit_max, 0.0), 1.0) * _DEPTH_SCALE))
    _write_select(sel, [len(sel.names), lo, hi, *sel.names])
    sel.hits += 1
    sel.hit = False
    sel.hit_min, sel.hit_max = 1.0, 0.0


def record_hit(zmin: float, zmax: float) -> None:
    """A primitive (or raster position) at window depths zmin..zmax was selected."""
    sel = _sel()
    sel.hit = True
    sel.hit_min = min(sel.hit_min, zmin)
    sel.hit_max = max(sel.hit_max, zmax)


def record_feedback(values) -> None:
    """Append feedback values (tokens and vertex data)."""
    sel = _sel()
    for v in values:
        if sel.feedback_used < sel.feedback_size:
            sel.feedback_buffer[sel.feedback_used] = np.float32(v)
            sel.feedback_used += 1
        else:
            sel.feedback_overflow = True


def draw_batch(ctx, kind, modes, starts, positions, records, params, edges=None) -> None:
    """A draw in GL_SELECT or GL_FEEDBACK mode (called by texgl/state/draw.py)."""
    sel = ctx.state.selection
    args = (kind, modes, starts, positions, records, params)
    win, attrs, prims = SEL.window_primitives(*args, *(() if edges is None else (edges,)))
    if sel.mode == "select":
        zr = SEL.depth_range(win, prims)
        if zr is not None:
            record_hit(*zr)
    else:
        record_feedback(SEL.feedback_tokens(win, attrs, prims, sel.feedback_type,
                                            SEL.unit0_column(params)))


def raster_position(ctx) -> None:
    """glRasterPos / glWindowPos in GL_SELECT mode: a valid position is a hit at its
    depth (Mesa's _mesa_update_hitflag)."""
    rp = ctx.state.raster_pos
    if ctx.state.selection.mode == "select" and rp.valid:
        z = float(rp.window[2])
        record_hit(z, z)


def pixel_rectangle(ctx, token: int) -> bool:
    """glBitmap / glDrawPixels / glCopyPixels outside GL_RENDER: in GL_FEEDBACK the
    token and the raster position's vertex, in GL_SELECT nothing (spec appendix B,
    corollary 6: the raster position made the hit).  Returns True when the call
    must draw nothing."""
    sel = ctx.state.selection
    if sel.mode == "render":
        return False
    rp = ctx.state.raster_pos
    if rp.valid:
        if sel.mode == "feedback":
            from ..state.draw import draw_params
            from .rasterpos import _raster_attrs
            win = np.asarray(rp.window, np.float64)
            record_feedback([token] + SEL.feedback_vertex(
                win, _raster_attrs(ctx, rp), sel.feedback_type,
                SEL.unit0_column(draw_params(ctx))))
    return True


# --- entry points --------------------------------------------------------------------

def _flat_buffer(buffer) -> np.ndarray:
    """The program's buffer (a NumPy array, or a ctypes array) as a flat view,
    which the hit records or feedback values are written into."""
    arr = buffer if isinstance(buffer, np.ndarray) else np.ctypeslib.as_array(buffer)
    return arr.reshape(-1)


def glSelectBuffer(size, buffer=None):
    """The array hit records go to (spec 5.2); returns it (a new uint32 array of
    ``size`` when none is given, as PyOpenGL does)."""
    args = (size, buffer)
    op = "glSelectBuffer"
    if not C.outside_begin_end(op, args):
        return None
    n = int(size)
    if n < 0:
        return C.invalid_value(op, *args, hint="size must be >= 0")
    sel = _sel()
    if sel.mode == "select":
        return C.invalid_operation(op, *args, hint="not while in GL_SELECT mode")
    if buffer is None:
        arr = np.zeros(n, np.uint32)
    else:
        arr = _flat_buffer(buffer)
        if arr.size < n:
            return C.invalid_value(op, *args, hint=f"the buffer holds {arr.size} values, not {n}")
    sel.select_buffer, sel.select_size = arr, n
    return buffer if buffer is not None else arr


def glFeedbackBuffer(size, type, buffer=None):
    """The array feedback values go to (spec 5.3), with vertices of ``type``
    (GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE)."""
    args = (size, type, buffer)
    op = "glFeedbackBuffer"
    if not C.outside_begin_end(op, args):
        return None
    vtype = _FEEDBACK_TYPES.get(int(type))
    if vtype is None:
        return C.invalid_enum(op, *args, hint="bad feedback type")
    n = int(size)
    if n < 0:
        return C.invalid_value(op, *args, hint="size must be >= 0")
    sel = _sel()
    if sel.mode == "feedback":
        return C.invalid_operation(op, *args, hint="not while in GL_FEEDBACK mode")
    if buffer is None:
        arr = np.zeros(n, np.float32)
    else:
        arr = _flat_buffer(buffer)
        if arr.size < n:
            return C.invalid_value(op, *args, hint=f"the buffer holds {arr.size} values, not {n}")
    sel.feedback_buffer, sel.feedback_size, sel.feedback_type = arr, n, vtype
    return buffer if buffer is not None else arr


def glRenderMode(mode):
    """Switch between GL_RENDER, GL_SELECT and GL_FEEDBACK (spec 5.2-5.3); returns the
    records of the mode being left (module notes)."""
    args = (mode,)
    op = "glRenderMode"
    if not C.outside_begin_end(op, args):
        return 0
    new = _MODES.get(int(mode))
    if new is None:
        C.invalid_enum(op, *args, hint="mode must be GL_RENDER, GL_SELECT or GL_FEEDBACK")
        return 0
    sel = _sel()
    if new == "select" and sel.select_buffer is None:
        C.invalid_operation(op, *args, hint="call glSelectBuffer before entering GL_SELECT")
        return 0
    if new == "feedback" and sel.feedback_buffer is None:
        C.invalid_operation(op, *args, hint="call glFeedbackBuffer before entering GL_FEEDBACK")
        return 0
    old = sel.mode
    result = 0
    overflow = False
    if old == "select":
        _flush_hit(sel)
        overflow = sel.select_overflow
        result = _select_records(sel)
    elif old == "feedback":
        overflow = sel.feedback_overflow
        result = _feedback_records(sel)
    sel.mode = new
    sel.hits = sel.select_used = sel.feedback_used = 0
    sel.select_overflow = sel.feedback_overflow = False
    sel.hit = False
    sel.hit_min, sel.hit_max = 1.0, 0.0
    if new == "select":
        sel.names = []
    if overflow:
        raise GLError(int(K.GL_STACK_OVERFLOW), baseOperation=op, description=(
            f"gl{'Select' if old == 'select' else 'Feedback'}Buffer too small to hold "
            "the results"))
    return result


def _select_records(sel) -> list:
    buf = sel.select_buffer
    out, i = [], 0
    for _ in range(sel.hits):
        if i + 2 >= sel.select_used:
            break
        count = int(buf[i])
        names = [int(v) for v in buf[i + 3:i + 3 + count]]
        out.append(SelectRecord(int(buf[i + 1]) / _DEPTH_SCALE, int(buf[i + 2]) / _DEPTH_SCALE,
                                names))
        i += 3 + count
    return out


def _feedback_records(sel) -> list:
    npos, color, texture = SEL.VERTEX_LAYOUT[sel.feedback_type]
    per = npos + (4 if color else 0) + (4 if texture else 0)
    buf, n = sel.feedback_buffer, sel.feedback_used
    out, i = [], 0

    def vertex(j):
        v = buf[j:j + per]
        return FeedbackVertex(list(v[:npos]), list(v[npos:npos + 4]) if color else None,
                              list(v[npos + 4:npos + 8]) if texture else None)
    while i < n:
        token = int(buf[i])
        i += 1
        if token == SEL.POLYGON_TOKEN:
            count = int(buf[i])
            i += 1
            rec = [token]
            for _ in range(count):
                rec.append(vertex(i))
                i += per
            out.append(tuple(rec))
        elif token in (SEL.LINE_TOKEN, SEL.LINE_RESET_TOKEN):
            out.append((token, vertex(i), vertex(i + per)))
            i += 2 * per
        elif token == SEL.PASS_THROUGH_TOKEN:
            out.append((token, float(buf[i])))
            i += 1
        else:
            out.append((token, vertex(i)))
            i += per
    return out


def _name_op(op, args, change) -> None:
    if not C.outside_begin_end(op, args):
        return
    sel = _sel()
    if sel.mode != "select":
        return                           # ignored outside GL_SELECT (spec 5.2)
    change(sel)


def glInitNames():
    """Empty the name stack (GL_SELECT only)."""
    def change(sel):
        _flush_hit(sel)
        sel.names = []
    _name_op("glInitNames", (), change)


def glPushName(name):
    """Push ``name`` (GL_STACK_OVERFLOW past 64 names)."""
    def change(sel):
        if len(sel.names) >= sel.MAX_NAME_STACK_DEPTH:
            return C.error(int(K.GL_STACK_OVERFLOW), "glPushName", (name,), "the name stack is full")
        _flush_hit(sel)
        sel.names.append(int(name) & 0xFFFFFFFF)
    _name_op("glPushName", (name,), change)


def glPopName():
    """Pop the top name (GL_STACK_UNDERFLOW when empty)."""
    def change(sel):
        if not sel.names:
            return C.error(int(K.GL_STACK_UNDERFLOW), "glPopName", (), "the name stack is empty")
        _flush_hit(sel)
        sel.names.pop()
    _name_op("glPopName", (), change)


def glLoadName(name):
    """Replace the top name (GL_INVALID_OPERATION when the stack is empty)."""
    def change(sel):
        if not sel.names:
            return C.invalid_operation("glLoadName", name, hint="the name stack is empty")
        _flush_hit(sel)
        sel.names[-1] = int(name) & 0xFFFFFFFF
    _name_op("glLoadName", (name,), change)


def glPassThrough(token):
    """Write GL_PASS_THROUGH_TOKEN and ``token`` into the feedback buffer (GL_FEEDBACK only)."""
    if not C.outside_begin_end("glPassThrough", (token,)):
        return
    if _sel().mode == "feedback":
        record_feedback([SEL.PASS_THROUGH_TOKEN, float(token)])


getters({
    K.GL_RENDER_MODE: lambda st: _MODE_ENUM[st.selection.mode],
    K.GL_NAME_STACK_DEPTH: lambda st: len(st.selection.names),
    K.GL_MAX_NAME_STACK_DEPTH: lambda st: st.selection.MAX_NAME_STACK_DEPTH,
    K.GL_SELECTION_BUFFER_SIZE: lambda st: st.selection.select_size,
    K.GL_FEEDBACK_BUFFER_SIZE: lambda st: st.selection.feedback_size,
    K.GL_FEEDBACK_BUFFER_TYPE: lambda st: (_TYPE_ENUM[st.selection.feedback_type]
                                           if st.selection.feedback_type else int(K.GL_2D)),
})
