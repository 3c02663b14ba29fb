"""glEnable / glDisable / glIsEnabled and the client-state switches (spec 2.8, 6.1.1)."""

from __future__ import annotations

import warnings

from ..pipeline.modes import TextureTarget
from . import _context as C
from . import constants as K

# Server capabilities: cap -> (group attribute of GLState, field name).
_CAPS = {
    K.GL_ALPHA_TEST: ("fragment", "alpha_test"),
    K.GL_BLEND: ("fragment", "blend"),
    K.GL_DEPTH_TEST: ("fragment", "depth_test"),
    K.GL_SCISSOR_TEST: ("fragment", "scissor_test"),
    K.GL_STENCIL_TEST: ("fragment", "stencil_test"),
    K.GL_DITHER: ("fragment", "dither"),
    K.GL_FOG: ("fog", "enabled"),
    K.GL_CULL_FACE: ("raster", "cull_face_enabled"),
    K.GL_LINE_STIPPLE: ("raster", "line_stipple"),
    K.GL_POINT_SPRITE: ("raster", "point_sprite"),
    K.GL_POLYGON_STIPPLE: ("raster", "poly_stipple"),
    K.GL_POLYGON_OFFSET_FILL: ("raster", "polygon_offset_fill"),
    K.GL_POLYGON_OFFSET_LINE: ("raster", "polygon_offset_line"),
    K.GL_POLYGON_OFFSET_POINT: ("raster", "polygon_offset_point"),
    K.GL_POINT_SMOOTH: ("raster", "point_smooth"),
    K.GL_LINE_SMOOTH: ("raster", "line_smooth"),
    K.GL_POLYGON_SMOOTH: ("raster", "polygon_smooth"),
    K.GL_NORMALIZE: ("transform", "normalize"),
    K.GL_RESCALE_NORMAL: ("transform", "rescale_normal"),
    K.GL_LIGHTING: ("lighting", "enabled"),
    K.GL_COLOR_MATERIAL: ("lighting", "color_material"),
    K.GL_COLOR_SUM: ("lighting", "color_sum"),
    K.GL_COLOR_LOGIC_OP: ("fragment", "color_logic_op"),
    # texgl's extension: the lighting equation per fragment (kernels/perpixel.py).
    K.GL_PER_FRAGMENT_LIGHTING_TEXGL: ("lighting", "per_fragment"),
}
for _i in range(6):
    _CAPS[K.GL_CLIP_PLANE0 + _i] = ("transform", ("clip_plane_enabled", _i))
# Evaluator maps and GL_AUTO_NORMAL (spec 5.1): texgl.state.evaluator.
_CAPS[K.GL_AUTO_NORMAL] = ("evaluator", "auto_normal")
for _n, _key in (("VERTEX_3", "vertex3"), ("VERTEX_4", "vertex4"), ("INDEX", "index"),
                 ("COLOR_4", "color4"), ("NORMAL", "normal"),
                 ("TEXTURE_COORD_1", "texcoord1"), ("TEXTURE_COORD_2", "texcoord2"),
                 ("TEXTURE_COORD_3", "texcoord3"), ("TEXTURE_COORD_4", "texcoord4")):
    _CAPS[getattr(K, f"GL_MAP1_{_n}")] = ("evaluator", ("enabled1", _key))
    _CAPS[getattr(K, f"GL_MAP2_{_n}")] = ("evaluator", ("enabled2", _key))
for _i in range(8):
    _CAPS[K.GL_LIGHT0 + _i] = ("lighting", ("light_enabled", _i))

_TEXTURE_CAPS = {
    K.GL_TEXTURE_1D: TextureTarget.TEXTURE_1D,
    K.GL_TEXTURE_2D: TextureTarget.TEXTURE_2D,
    K.GL_TEXTURE_3D: TextureTarget.TEXTURE_3D,
    K.GL_TEXTURE_CUBE_MAP: TextureTarget.TEXTURE_CUBE_MAP,
}

# Capabilities that have nothing to act on in texgl's contexts: the index logic
# op needs a colour-index buffer, the multisample ones a multisample buffer
# (GL_SAMPLE_BUFFERS is 0, as on Mesa's OSMesa contexts; spec 3.2.1 then skips
# them).  The flag is stored and queryable (glIsEnabled, glPushAttrib).
_STORED_CAPS = [
    K.GL_INDEX_LOGIC_OP,
    K.GL_MULTISAMPLE, K.GL_SAMPLE_ALPHA_TO_COVERAGE, K.GL_SAMPLE_ALPHA_TO_ONE,
    K.GL_SAMPLE_COVERAGE,
]
_STORED_CAPS = {int(c) for c in _STORED_CAPS}
_MULTISAMPLE = int(K.GL_MULTISAMPLE)
# GL_POINT_SMOOTH and GL_LINE_SMOOTH are drawn as softpipe draws them
# (kernels/setup.py, kernels/tile.py); GL_POLYGON_SMOOTH softpipe does not draw,
# so it is stored only, as there.

# Texture coordinate generation switches of the active unit (spec 2.11.4): index s, t, r, q.
_TEXGEN_CAPS = {int(K.GL_TEXTURE_GEN_S): 0, int(K.GL_TEXTURE_GEN_T): 1,
                int(K.GL_TEXTURE_GEN_R): 2, int(K.GL_TEXTURE_GEN_Q): 3}

_CLIENT_ARRAYS = {
    K.GL_VERTEX_ARRAY: "vertex",
    K.GL_COLOR_ARRAY: "color",
    K.GL_NORMAL_ARRAY: "normal",
    K.GL_SECONDARY_COLOR_ARRAY: "secondary_color",
    K.GL_FOG_COORD_ARRAY: "fog_coord",
    K.GL_EDGE_FLAG_ARRAY: "edge_flag",
    K.GL_TEXTURE_COORD_ARRAY: "texcoord",
    K.GL_INDEX_ARRAY: "index",
}

_CAPS = {int(k): v for k, v in _CAPS.items()}
_TEXTURE_CAPS = {int(k): v for k, v in _TEXTURE_CAPS.items()}
_CLIENT_ARRAYS = {int(k): v for k, v in _CLIENT_ARRAYS.items()}


def _set_cap(op, cap, value):
    if not C.outside_begin_end(op, (cap,)):
        return
    st = C.current().state
    key = int(cap)
    if key in _CAPS:
        group, name = _CAPS[key]
        obj = getattr(st, group)
        if isinstance(name, tuple):
            getattr(obj, name[0])[name[1]] = value
        else:
            setattr(obj, name, value)
    elif key in _TEXTURE_CAPS:
        st.texture.unit.enabled[_TEXTURE_CAPS[key]] = value
    elif key in _TEXGEN_CAPS:
        st.texture.unit.texgen_enabled[_TEXGEN_CAPS[key]] = bool(value)
    elif key in _STORED_CAPS:
        st.stored_enables[key] = value
        if value:
            # Accepted (programs enable them freely) but not rendered: say so
            # rather than draw a silently different image.
            _warn_undrawn(key)
    else:
        C.invalid_enum(op, cap)


def _warn_undrawn(key: int) -> None:
    from .constants import CONSTANTS
    name = next((n for n, v in CONSTANTS.items() if v == key), hex(key))
    why = ("texgl's contexts have no colour-index buffer" if key == int(K.GL_INDEX_LOGIC_OP)
           else "texgl's contexts have no multisample buffer (GL_SAMPLE_BUFFERS is 0, as on "
           "Mesa's OSMesa contexts)")
    warnings.warn(f"{name} is stored but has no effect: {why}", RuntimeWarning, stacklevel=4)


def glEnable(cap):
    _set_cap("glEnable", cap, True)


def glDisable(cap):
    _set_cap("glDisable", cap, False)


def is_enabled(st, cap):
    """The value of capability ``cap`` or None if ``cap`` is not one."""
    key = int(cap)
    if key in _CAPS:
        group, name = _CAPS[key]
        obj = getattr(st, group)
        return getattr(obj, name[0])[name[1]] if isinstance(name, tuple) else getattr(obj, name)
    if key in _TEXTURE_CAPS:
        return st.texture.unit.enabled[_TEXTURE_CAPS[key]]
    if key in _TEXGEN_CAPS:
        return st.texture.unit.texgen_enabled[_TEXGEN_CAPS[key]]
    if key in _STORED_CAPS:
        return st.stored_enables.get(key, key == _MULTISAMPLE)   # MULTISAMPLE starts on
    if key in _CLIENT_ARRAYS:
        return _client_array(st, key).enabled
    return None


def glIsEnabled(cap):
    if not C.outside_begin_end("glIsEnabled", (cap,)):
        return 0
    value = is_enabled(C.current().state, cap)
    if value is None:
        C.invalid_enum("glIsEnabled", cap)
        return 0
    return 1 if value else 0


def _client_array(st, key):
    name = _CLIENT_ARRAYS[key]
    if name == "texcoord":
        return st.arrays.texcoord[st.arrays.client_active_texture]
    if name == "index":
        return st.arrays.index
    return getattr(st.arrays, name)


def _set_client(op, array, value):
    key = int(array)
    if key not in _CLIENT_ARRAYS:
        return C.invalid_enum(op, array)
    _client_array(C.current().state, key).enabled = value


def glEnableClientState(array):
    _set_client("glEnableClientState", array, True)


def glDisableClientState(array):
    _set_client("glDisableClientState", array, False)
