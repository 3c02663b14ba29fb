"""Colour-index state of an RGBA context (spec 2.7, 4.2.2, 4.2.3).

glIndex* sets the current colour index, glClearIndex the index the colour
buffers clear to, glIndexMask the index write mask.  texgl's contexts are
RGBA (GL_RGBA_MODE true, GL_INDEX_MODE false, GL_INDEX_BITS 0, as Mesa's
OSMesa contexts), and in RGBA mode these values take no part in rendering:
the spec uses them only with colour-index buffers.  They are kept, saved by
glPushAttrib (CURRENT_BIT, COLOR_BUFFER_BIT) and queried, as Mesa does.
Colour-index *images* are drawn: see glDrawPixels(GL_COLOR_INDEX).
"""

from __future__ import annotations

from . import _check as V
from . import _context as C
from . import constants as K
from ._get_registry import getters
from .vertex import _vector

__all__ = ["glClearIndex", "glIndexMask"]


def _set_index(op, value):
    C.current().state.current.index = V.number(op, "c", value)


def _make_index(suffix):
    op = f"glIndex{suffix}"

    def scalar(c):
        _set_index(op, c)

    def vector(c):
        _set_index(op + "v", _vector(op + "v", c, 1)[0])

    scalar.__name__ = scalar.__qualname__ = op
    vector.__name__ = vector.__qualname__ = op + "v"
    return scalar, vector


glIndexs, glIndexsv = _make_index("s")
glIndexi, glIndexiv = _make_index("i")
glIndexf, glIndexfv = _make_index("f")
glIndexd, glIndexdv = _make_index("d")
glIndexub, glIndexubv = _make_index("ub")


def glClearIndex(c):
    """The colour index the colour buffers clear to (spec 4.2.3); unused in RGBA mode."""
    value = V.number("glClearIndex", "c", c)
    if C.outside_begin_end("glClearIndex", (c,)):
        C.current().state.fragment.clear_index = value


def glIndexMask(mask):
    """The colour-index write mask (spec 4.2.2); unused in RGBA mode."""
    value = V.integer("glIndexMask", "mask", mask) & 0xFFFFFFFF
    if C.outside_begin_end("glIndexMask", (mask,)):
        C.current().state.fragment.index_mask = value


getters({
    K.GL_CURRENT_INDEX: lambda st: st.current.index,
    K.GL_INDEX_CLEAR_VALUE: lambda st: st.fragment.clear_index,
    K.GL_INDEX_WRITEMASK: lambda st: st.fragment.index_mask,
    K.GL_INDEX_MODE: lambda st: False,
    K.GL_INDEX_BITS: lambda st: 0,
})
