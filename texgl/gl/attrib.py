"""Attribute stacks (spec 6.1.14): glPushAttrib, glPopAttrib, glPushClientAttrib,
glPopClientAttrib.

The mask bits are decoded here into the group names of
:mod:`texgl.state.attrib`, which saves the groups' state objects.  The
capability flags of each group (the "x/enable" entries of the spec's tables)
are saved here as well, through :func:`texgl.gl.enable.is_enabled` and
restored through glEnable/glDisable, whatever object stores them; per-unit
flags (texture targets, texture coordinate generation) are saved for every
texture unit.  Like Mesa, a flag is only set again when it differs.
"""

from __future__ import annotations

from ..state import attrib as A
from ..state import limits
from . import _context as C
from . import constants as K
from . import enable as E
from ._get_registry import getters

__all__ = ["glPushAttrib", "glPopAttrib", "glPushClientAttrib", "glPopClientAttrib"]

_SERVER_BITS = [
    ("GL_CURRENT_BIT", "current"), ("GL_POINT_BIT", "point"), ("GL_LINE_BIT", "line"),
    ("GL_POLYGON_BIT", "polygon"), ("GL_POLYGON_STIPPLE_BIT", "polygon_stipple"),
    ("GL_PIXEL_MODE_BIT", "pixel_mode"), ("GL_LIGHTING_BIT", "lighting"), ("GL_FOG_BIT", "fog"),
    ("GL_DEPTH_BUFFER_BIT", "depth_buffer"), ("GL_ACCUM_BUFFER_BIT", "accum_buffer"),
    ("GL_STENCIL_BUFFER_BIT", "stencil_buffer"), ("GL_VIEWPORT_BIT", "viewport"),
    ("GL_TRANSFORM_BIT", "transform"), ("GL_ENABLE_BIT", "enable"),
    ("GL_COLOR_BUFFER_BIT", "color_buffer"), ("GL_HINT_BIT", "hint"), ("GL_EVAL_BIT", "eval"),
    ("GL_LIST_BIT", "list"), ("GL_TEXTURE_BIT", "texture"), ("GL_SCISSOR_BIT", "scissor"),
    ("GL_MULTISAMPLE_BIT", "multisample"),
]
_SERVER_BITS = [(int(getattr(K, b)), g) for b, g in _SERVER_BITS]
_CLIENT_BITS = [(int(K.GL_CLIENT_PIXEL_STORE_BIT), "pixel_store"),
                (int(K.GL_CLIENT_VERTEX_ARRAY_BIT), "vertex_array")]

_MAPS = ("VERTEX_3", "VERTEX_4", "INDEX", "COLOR_4", "NORMAL", "TEXTURE_COORD_1",
         "TEXTURE_COORD_2", "TEXTURE_COORD_3", "TEXTURE_COORD_4")

# Capabilities of each group (spec 6.2 tables, entries "group/enable").
_GROUP_CAPS = {
    "point": ["GL_POINT_SMOOTH", "GL_POINT_SPRITE"],
    "line": ["GL_LINE_SMOOTH", "GL_LINE_STIPPLE"],
    "polygon": ["GL_CULL_FACE", "GL_POLYGON_SMOOTH", "GL_POLYGON_STIPPLE",
                "GL_POLYGON_OFFSET_POINT", "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_FILL"],
    "pixel_mode": ["GL_COLOR_TABLE", "GL_POST_CONVOLUTION_COLOR_TABLE",
                   "GL_POST_COLOR_MATRIX_COLOR_TABLE", "GL_CONVOLUTION_1D", "GL_CONVOLUTION_2D",
                   "GL_SEPARABLE_2D", "GL_HISTOGRAM", "GL_MINMAX"],
    "lighting": ["GL_LIGHTING", "GL_COLOR_MATERIAL", "GL_PER_FRAGMENT_LIGHTING_TEXGL"]
                + [f"GL_LIGHT{i}" for i in range(8)],
    "fog": ["GL_FOG", "GL_COLOR_SUM"],
    "depth_buffer": ["GL_DEPTH_TEST"],
    "stencil_buffer": ["GL_STENCIL_TEST"],
    "transform": ["GL_NORMALIZE", "GL_RESCALE_NORMAL"] + [f"GL_CLIP_PLANE{i}" for i in range(6)],
    "color_buffer": ["GL_ALPHA_TEST", "GL_BLEND", "GL_DITHER", "GL_COLOR_LOGIC_OP",
                     "GL_INDEX_LOGIC_OP"],
    "eval": ["GL_AUTO_NORMAL"] + [f"GL_MAP{d}_{m}" for d in (1, 2) for m in _MAPS],
    "scissor": ["GL_SCISSOR_TEST"],
    "multisample": ["GL_MULTISAMPLE", "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE",
                    "GL_SAMPLE_COVERAGE"],
}
# Per texture unit.
_UNIT_CAPS = ["GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP",
              "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T", "GL_TEXTURE_GEN_R", "GL_TEXTURE_GEN_Q"]

_cap_cache: dict = {}


def _caps(st, group):
    """(server caps, per-unit caps) of ``group``, those texgl knows (is_enabled not None)."""
    got = _cap_cache.get(group)
    if got is None:
        if group == "enable":
            names = [n for lst in _GROUP_CAPS.values() for n in lst]
            unit_names = _UNIT_CAPS
        else:
            names = _GROUP_CAPS.get(group, [])
            unit_names = _UNIT_CAPS if group == "texture" else []
        known = lambda ns: [int(getattr(K, n)) for n in ns
                            if hasattr(K, n) and E.is_enabled(st, getattr(K, n)) is not None]
        got = (known(names), known(unit_names))
        _cap_cache[group] = got
    return got


def _caps_snapshot(st, groups) -> dict:
    """{(unit or None, cap): bool} for the capability flags of ``groups``."""
    out = {}
    ts = st.texture
    for g in groups:
        caps, unit_caps = _caps(st, g)
        for cap in caps:
            out[(None, cap)] = bool(E.is_enabled(st, cap))
        if unit_caps:
            active = ts.active_unit
            try:
                for u in range(len(ts.units)):
                    ts.active_unit = u
                    for cap in unit_caps:
                        out[(u, cap)] = bool(E.is_enabled(st, cap))
            finally:
                ts.active_unit = active
    return out


_enable = getattr(E.glEnable, "__wrapped__", E.glEnable)
_disable = getattr(E.glDisable, "__wrapped__", E.glDisable)


def _caps_restore(st, saved: dict) -> None:
    ts = st.texture
    active = ts.active_unit
    try:
        for (unit, cap), value in saved.items():
            if unit is not None:
                ts.active_unit = unit
            elif ts.active_unit != active:
                ts.active_unit = active
            if bool(E.is_enabled(st, cap)) != value:
                (_enable if value else _disable)(cap)
    finally:
        ts.active_unit = active


def _groups(mask, bits):
    m = int(mask) & 0xFFFFFFFF
    return [g for bit, g in bits if m & bit]


def glPushAttrib(mask):
    """Save the attribute groups selected by ``mask`` (GL_*_BIT, GL_ALL_ATTRIB_BITS).

    STACK_OVERFLOW when GL_MAX_ATTRIB_STACK_DEPTH (16) entries are saved.
    A zero mask pushes an empty entry (Mesa does the same, so the matching
    glPopAttrib does not underflow).
    """
    op = "glPushAttrib"
    if not C.outside_begin_end(op, (mask,)):
        return
    st = C.current().state
    stacks = A.attrib_stacks(st)
    if len(stacks.server) >= stacks.max_depth:
        return C.error(C.GL_STACK_OVERFLOW, op, (mask,))
    groups = _groups(mask, _SERVER_BITS)
    caps = _caps_snapshot(st, groups)
    stacks.server.append((A.snapshot(st, [g for g in groups if g != "enable"]), caps))


def glPopAttrib():
    """Restore the groups saved by the matching glPushAttrib (STACK_UNDERFLOW if none)."""
    op = "glPopAttrib"
    if not C.outside_begin_end(op):
        return
    st = C.current().state
    stacks = A.attrib_stacks(st)
    if not stacks.server:
        return C.error(C.GL_STACK_UNDERFLOW, op)
    saved, caps = stacks.server.pop()
    _caps_restore(st, caps)
    A.restore(st, saved)


def glPushClientAttrib(mask):
    """Save client state: GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT.

    Not compiled into display lists (spec 5.4).  Like Mesa, INVALID_OPERATION
    between glBegin and glEnd.
    """
    op = "glPushClientAttrib"
    if not C.outside_begin_end(op, (mask,)):
        return
    st = C.current().state
    stacks = A.attrib_stacks(st)
    if len(stacks.client) >= stacks.max_client_depth:
        return C.error(C.GL_STACK_OVERFLOW, op, (mask,))
    stacks.client.append(A.client_snapshot(st, _groups(mask, _CLIENT_BITS)))


def glPopClientAttrib():
    """Restore the client state saved by the matching glPushClientAttrib."""
    op = "glPopClientAttrib"
    if not C.outside_begin_end(op):
        return
    st = C.current().state
    stacks = A.attrib_stacks(st)
    if not stacks.client:
        return C.error(C.GL_STACK_UNDERFLOW, op)
    A.client_restore(st, stacks.client.pop())


getters({
    K.GL_ATTRIB_STACK_DEPTH: lambda st: len(A.attrib_stacks(st).server),
    K.GL_CLIENT_ATTRIB_STACK_DEPTH: lambda st: len(A.attrib_stacks(st).client),
    K.GL_MAX_ATTRIB_STACK_DEPTH: lambda st: limits.MAX_ATTRIB_STACK_DEPTH,
    K.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: lambda st: limits.MAX_CLIENT_ATTRIB_STACK_DEPTH,
})
