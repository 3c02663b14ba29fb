"""glAccum and glClearAccum: the accumulation buffer (spec 4.2.4; pipeline/accumulation.py).

A context has an accumulation buffer when created with ``texgl.Context(...,
accum=True)`` or, under GLUT, ``glutInitDisplayMode(... | GLUT_ACCUM)``: signed
16 bits per channel, as Mesa keeps it.  glAccum without one is
GL_INVALID_OPERATION, as on Mesa.
"""

from __future__ import annotations

import math

from ..pipeline import accumulation
from ..pipeline.modes import AccumOp
from . import _context as C
from . import constants as K
from ._get_registry import getters

_OPS = {int(K.GL_ACCUM): AccumOp.ACCUM, int(K.GL_LOAD): AccumOp.LOAD,
        int(K.GL_RETURN): AccumOp.RETURN, int(K.GL_MULT): AccumOp.MULT,
        int(K.GL_ADD): AccumOp.ADD}


def glClearAccum(red, green, blue, alpha):
    """The value glClear(GL_ACCUM_BUFFER_BIT) stores, each component clamped to [-1, 1]."""
    args = (red, green, blue, alpha)
    if not C.outside_begin_end("glClearAccum", args):
        return
    vals = []
    for v in args:
        f = float(v)
        vals.append(0.0 if math.isnan(f) else min(max(f, -1.0), 1.0))
    C.current().state.fragment.clear_accum = tuple(vals)


def glAccum(op, value):
    """Accumulation buffer operation ``op`` (GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD)
    with ``value``, over the framebuffer within the scissor box (spec 4.2.4)."""
    args = (op, value)
    if not C.outside_begin_end("glAccum", args):
        return
    code = _OPS.get(int(op))
    if code is None:
        return C.invalid_enum("glAccum", *args, hint="op must be GL_ACCUM, GL_LOAD, GL_RETURN, "
                                                    "GL_MULT or GL_ADD")
    ctx = C.current()
    fb = ctx.framebuffer
    if fb.accum is None:
        return C.invalid_operation("glAccum", *args, hint="the context has no accumulation "
                                   "buffer (texgl.Context(..., accum=True) or GLUT_ACCUM)")
    from ..state.draw import draw_bounds
    fr = ctx.state.fragment
    if code == AccumOp.RETURN and fr.draw_buffer == int(K.GL_NONE):
        return
    if code in (AccumOp.LOAD, AccumOp.ACCUM) and fr.read_buffer == int(K.GL_NONE):
        return
    fb.flush()              # the pending draws, and softpipe's float tiles, resolved first
    accumulation.accumulate(fb.accum, fb.color, code, float(value), draw_bounds(ctx),
                            tuple(fr.color_mask), fb.has_alpha)


getters({
    K.GL_ACCUM_CLEAR_VALUE: lambda st: tuple(st.fragment.clear_accum),
})
