"""State queries (spec 6.1): glGetError, glGet*v, glGetString, glFinish, glFlush."""

from __future__ import annotations

import numpy as np

from .. import __version__
from . import _context as C
from . import constants as K
from ._get_registry import GETTERS, getters
from .enable import is_enabled

VENDOR = "texgl"
RENDERER = "texgl software rasterizer (NumPy + Numba, CPU)"
VERSION = f"1.5 texgl {__version__}"
EXTENSIONS = " ".join(sorted({
    "GL_ARB_multitexture", "GL_ARB_transpose_matrix", "GL_ARB_texture_border_clamp",
    "GL_ARB_texture_env_add", "GL_ARB_texture_env_combine", "GL_ARB_texture_env_crossbar",
    "GL_ARB_texture_env_dot3", "GL_ARB_texture_mirrored_repeat",
    "GL_ARB_texture_non_power_of_two", "GL_EXT_abgr", "GL_EXT_bgra", "GL_EXT_blend_color",
    "GL_EXT_blend_func_separate", "GL_EXT_blend_minmax", "GL_EXT_blend_subtract",
    "GL_EXT_packed_pixels", "GL_EXT_rescale_normal", "GL_EXT_stencil_wrap",
    "GL_EXT_texture_env_add", "GL_EXT_texture_env_combine", "GL_EXT_texture_env_dot3",
    "GL_EXT_texture_lod_bias", "GL_EXT_texture_object", "GL_SGIS_texture_edge_clamp",
    "GL_EXT_texture_filter_anisotropic", "GL_SGIS_generate_mipmap", "GL_EXT_texture3D",
    "GL_ARB_texture_cube_map", "GL_EXT_texture_cube_map", "GL_ARB_texture_env_crossbar",
    "GL_EXT_separate_specular_color", "GL_EXT_secondary_color", "GL_EXT_fog_coord",
    "GL_ARB_texture_compression", "GL_EXT_texture_compression_s3tc", "GL_ARB_occlusion_query",
    # Buffer objects (spec 2.9), glMapBuffer included.
    "GL_ARB_vertex_buffer_object",
    # texgl's own (docs/procedural_and_bump.md): procedural textures and per-pixel lighting.
    "GL_TEXGL_procedural_texture", "GL_TEXGL_per_fragment_lighting",
}))
_STRINGS = {int(K.GL_VENDOR): VENDOR, int(K.GL_RENDERER): RENDERER,
            int(K.GL_VERSION): VERSION, int(K.GL_EXTENSIONS): EXTENSIONS}


def glGetError():
    """Return and clear the first recorded error (spec 2.5)."""
    ctx = C.current()
    st = ctx.state
    if st.batch is not None:
        # Not allowed between glBegin/glEnd: record INVALID_OPERATION, return 0.
        C.error(C.GL_INVALID_OPERATION, "glGetError", (), "not allowed between glBegin and glEnd")
        return 0
    err, st.error = st.error, 0
    return int(err)


def glGetString(name):
    if not C.outside_begin_end("glGetString", (name,)):
        return None
    s = _STRINGS.get(int(name))
    if s is None:
        C.invalid_enum("glGetString", name)
        return None
    return s.encode("ascii")


def glFinish():
    """Rendering is synchronous; only the float colour cache is resolved."""
    if C.outside_begin_end("glFinish"):
        C.current().framebuffer.flush()


def glFlush():
    if C.outside_begin_end("glFlush"):
        C.current().framebuffer.flush()


def _raw(op, pname):
    if not C.outside_begin_end(op, (pname,)):
        return None
    st = C.current().state
    fn = GETTERS.get(int(pname))
    if fn is not None:
        return fn(st)
    value = is_enabled(st, pname)
    if value is None:
        C.invalid_enum(op, pname)
    return value


def _shape(value, dtype):
    a = np.asarray(value)
    if a.ndim == 0:
        return dtype(a.item())
    return a.astype(dtype)


# Colour-valued state maps [-1, 1] onto the integer range for glGetIntegerv (spec 6.1.2).
_COLOR_PNAMES = {int(p) for p in (K.GL_CURRENT_COLOR, K.GL_CURRENT_SECONDARY_COLOR,
                                  K.GL_COLOR_CLEAR_VALUE, K.GL_BLEND_COLOR, K.GL_FOG_COLOR,
                                  K.GL_LIGHT_MODEL_AMBIENT)}


def glGetIntegerv(pname):
    value = _raw("glGetIntegerv", pname)
    if value is None:
        return None
    if int(pname) in _COLOR_PNAMES:
        c = np.asarray(value, np.float64)
        return _shape(np.floor((c * 4294967295.0 - 1.0) / 2.0 + 0.5), np.int32)
    a = np.asarray(value)
    if a.dtype.kind == "f":
        a = np.floor(a + 0.5)
    if a.dtype.kind in "ui" and a.size and a.max() > 2**31 - 1:
        return _shape(a.astype(np.int64).astype(np.uint32).view(np.int32), np.int32)
    return _shape(a, np.int32)


def glGetFloatv(pname):
    value = _raw("glGetFloatv", pname)
    return None if value is None else _shape(value, np.float32)


def glGetDoublev(pname):
    value = _raw("glGetDoublev", pname)
    return None if value is None else _shape(value, np.float64)


def glGetBooleanv(pname):
    value = _raw("glGetBooleanv", pname)
    if value is None:
        return None
    return _shape(np.asarray(value) != 0, np.uint8)


glGetInteger, glGetFloat, glGetDouble, glGetBoolean = glGetIntegerv, glGetFloatv, glGetDoublev, glGetBooleanv


getters({
    K.GL_CURRENT_COLOR: lambda st: tuple(st.current.color),
    K.GL_CURRENT_SECONDARY_COLOR: lambda st: tuple(st.current.secondary_color),
    K.GL_CURRENT_NORMAL: lambda st: tuple(st.current.normal),
    K.GL_CURRENT_FOG_COORD: lambda st: st.current.fog_coord,
    K.GL_CURRENT_TEXTURE_COORDS: lambda st: tuple(st.current.texcoords[st.texture.active_unit]),
    K.GL_EDGE_FLAG: lambda st: st.current.edge_flag,
})
