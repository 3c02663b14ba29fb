"""Rasterization state (spec 3.3-3.5, 2.14.7): points, lines, polygons, shading, hints."""

from __future__ import annotations

import math

import numpy as np

from ..pipeline.modes import Face
from . import _context as C
from . import _decode as D
from . import constants as K
from ._get_registry import getters
from ..state import limits


def glPointSize(size):
    if not C.outside_begin_end("glPointSize", (size,)):
        return
    s = float(size)
    if not s > 0 or math.isnan(s):           # spec 3.4: INVALID_VALUE if size <= 0
        return C.invalid_value("glPointSize", size)
    C.current().state.raster.point_size = s


def glLineWidth(width):
    if not C.outside_begin_end("glLineWidth", (width,)):
        return
    w = float(width)
    if not w > 0 or math.isnan(w):           # spec 3.4.2: INVALID_VALUE if width <= 0
        return C.invalid_value("glLineWidth", width)
    C.current().state.raster.line_width = w


def glLineStipple(factor, pattern):
    """The line stipple (spec 3.4.2): ``factor`` clamped to 1..256, the low 16 bits of
    ``pattern``; used while GL_LINE_STIPPLE is enabled."""
    if not C.outside_begin_end("glLineStipple", (factor, pattern)):
        return
    r = C.current().state.raster
    r.line_stipple_factor = min(max(int(factor), 1), 256)
    r.line_stipple_pattern = int(pattern) & 0xFFFF


def glPolygonStipple(mask):
    """The 32 x 32 polygon stipple (spec 3.5.2): a GL_BITMAP image read with the
    unpack state, row 0 the bottom row; a fragment of a filled polygon at window
    (x, y) is kept where bit (x mod 32, y mod 32) is set (GL_POLYGON_STIPPLE)."""
    op = "glPolygonStipple"
    if not C.outside_begin_end(op, (mask,)):
        return
    from ._arrays import pixel_bytes
    from .pixels import pixel_stores
    from .rasterpos import _bitmap_bits, _bitmap_bytes
    st = C.current().state
    store = pixel_stores(st).unpack
    data = pixel_bytes(mask, np.uint8) if mask is not None else None
    need = _bitmap_bytes(32, 32, store)
    if data is None or data.size < need:
        have = 0 if data is None else data.size
        return C.invalid_operation(op, mask, hint=f"the mask has {have} bytes, it needs {need}")
    bits = _bitmap_bits(data, 32, 32, store)
    weights = np.left_shift(np.uint64(1), np.arange(32, dtype=np.uint64))
    rows = (bits.astype(np.uint64) * weights).sum(axis=1)
    st.raster.polygon_stipple_pattern = tuple(int(r) for r in rows)


def glGetPolygonStipple(mask=None):
    """The polygon stipple as 128 bytes (32 rows of 4, bottom row first, most
    significant bit first unless GL_PACK_LSB_FIRST); written into ``mask`` if given."""
    op = "glGetPolygonStipple"
    if not C.outside_begin_end(op, ()):
        return None
    from .pixels import pixel_stores
    st = C.current().state
    rows = np.array(st.raster.polygon_stipple_pattern, np.uint64)
    bits = ((rows[:, None] >> np.arange(32, dtype=np.uint64)) & np.uint64(1)).astype(np.uint8)
    lsb = pixel_stores(st).pack.lsb_first
    out = np.packbits(bits, axis=1, bitorder="little" if lsb else "big").reshape(-1)
    if mask is not None:
        from .._surface import write_output
        return write_output(op, mask, out.tobytes())
    return out


_POINT_SCALARS = {int(K.GL_POINT_SIZE_MIN): "point_size_min",
                  int(K.GL_POINT_SIZE_MAX): "point_size_max",
                  int(K.GL_POINT_FADE_THRESHOLD_SIZE): "point_fade_threshold_size"}
_ORIGINS = {int(K.GL_UPPER_LEFT): "upper_left", int(K.GL_LOWER_LEFT): "lower_left"}


def _point_parameter(op, pname, values) -> None:
    """glPointParameter* (GL 1.4 spec 3.3, 2.0's POINT_SPRITE_COORD_ORIGIN)."""
    args = (pname, values if len(values) != 1 else values[0])
    if not C.outside_begin_end(op, args):
        return
    r = C.current().state.raster
    p = int(pname)
    if p in _POINT_SCALARS:
        v = float(values[0])
        if not v >= 0.0:
            return C.invalid_value(op, *args, hint="point sizes and the fade threshold are >= 0")
        if p == int(K.GL_POINT_FADE_THRESHOLD_SIZE) and v != 1.0:
            import warnings
            warnings.warn("texgl does not fade points below GL_POINT_FADE_THRESHOLD_SIZE "
                          "(nor does Mesa softpipe): smaller attenuated points keep their "
                          "size and alpha", RuntimeWarning, stacklevel=4)
        setattr(r, _POINT_SCALARS[p], v)
    elif p == int(K.GL_POINT_DISTANCE_ATTENUATION):
        if len(values) < 3:
            return C.invalid_value(op, *args, hint="GL_POINT_DISTANCE_ATTENUATION needs 3 values")
        r.point_distance_attenuation = tuple(float(v) for v in values[:3])
    elif p == int(K.GL_POINT_SPRITE_COORD_ORIGIN):
        origin = _ORIGINS.get(int(values[0]))
        if origin is None:
            return C.invalid_value(op, *args, hint="GL_UPPER_LEFT or GL_LOWER_LEFT")
        r.point_sprite_coord_origin = origin
    else:
        return C.invalid_enum(op, *args, hint="bad pname")


def glPointParameterf(pname, param):
    _point_parameter("glPointParameterf", pname, [float(param)])


def glPointParameteri(pname, param):
    _point_parameter("glPointParameteri", pname, [int(param)])


def glPointParameterfv(pname, params):
    from ._arrays import _flat
    _point_parameter("glPointParameterfv", pname, [float(v) for v in _flat(params)])


def glPointParameteriv(pname, params):
    from ._arrays import _flat
    _point_parameter("glPointParameteriv", pname, [int(v) for v in _flat(params)])


def glCullFace(mode):
    if not C.outside_begin_end("glCullFace", (mode,)):
        return
    face = D.FACE.get(int(mode))
    if face is None:
        return C.invalid_enum("glCullFace", mode)
    C.current().state.raster.cull_face = face


def glFrontFace(mode):
    if not C.outside_begin_end("glFrontFace", (mode,)):
        return
    w = D.WINDING.get(int(mode))
    if w is None:
        return C.invalid_enum("glFrontFace", mode)
    C.current().state.raster.front_face = w


def glPolygonMode(face, mode):
    if not C.outside_begin_end("glPolygonMode", (face, mode)):
        return
    f = D.FACE.get(int(face))
    m = D.POLYGON_MODE.get(int(mode))
    if f is None or m is None:
        return C.invalid_enum("glPolygonMode", face, mode)
    pm = C.current().state.raster.polygon_mode
    if f in (Face.FRONT, Face.FRONT_AND_BACK):
        pm[Face.FRONT] = m
    if f in (Face.BACK, Face.FRONT_AND_BACK):
        pm[Face.BACK] = m


def glShadeModel(mode):
    if not C.outside_begin_end("glShadeModel", (mode,)):
        return
    m = D.SHADE_MODEL.get(int(mode))
    if m is None:
        return C.invalid_enum("glShadeModel", mode)
    C.current().state.raster.shade_model = m


def glPolygonOffset(factor, units):
    if not C.outside_begin_end("glPolygonOffset", (factor, units)):
        return
    r = C.current().state.raster
    r.polygon_offset_factor, r.polygon_offset_units = float(factor), float(units)


_HINT_TARGETS = {int(t) for t in (K.GL_PERSPECTIVE_CORRECTION_HINT, K.GL_POINT_SMOOTH_HINT,
                                  K.GL_LINE_SMOOTH_HINT, K.GL_POLYGON_SMOOTH_HINT, K.GL_FOG_HINT,
                                  K.GL_GENERATE_MIPMAP_HINT, K.GL_TEXTURE_COMPRESSION_HINT)}
_HINT_MODES = {int(K.GL_FASTEST), int(K.GL_NICEST), int(K.GL_DONT_CARE)}


def glHint(target, mode):
    """Hints are accepted and stored; texgl always renders the same (exact) way."""
    if not C.outside_begin_end("glHint", (target, mode)):
        return
    if int(target) not in _HINT_TARGETS or int(mode) not in _HINT_MODES:
        return C.invalid_enum("glHint", target, mode)
    C.current().state.hints[int(target)] = int(mode)


_hint_getters = {t: (lambda st, t=t: st.hints.get(t, int(K.GL_DONT_CARE))) for t in _HINT_TARGETS}
getters(_hint_getters)
getters({
    K.GL_POINT_SIZE: lambda st: st.raster.point_size,
    K.GL_LINE_WIDTH: lambda st: st.raster.line_width,
    K.GL_POINT_SIZE_MIN: lambda st: st.raster.point_size_min,
    K.GL_POINT_SIZE_MAX: lambda st: st.raster.point_size_max,
    K.GL_POINT_FADE_THRESHOLD_SIZE: lambda st: st.raster.point_fade_threshold_size,
    K.GL_POINT_DISTANCE_ATTENUATION: lambda st: tuple(st.raster.point_distance_attenuation),
    K.GL_POINT_SPRITE_COORD_ORIGIN: lambda st: {v: k for k, v in _ORIGINS.items()}[
        st.raster.point_sprite_coord_origin],
    K.GL_LINE_STIPPLE_PATTERN: lambda st: st.raster.line_stipple_pattern,
    K.GL_LINE_STIPPLE_REPEAT: lambda st: st.raster.line_stipple_factor,
    K.GL_CULL_FACE_MODE: lambda st: D.FACE_ENUM[st.raster.cull_face],
    K.GL_FRONT_FACE: lambda st: D.WINDING_ENUM[st.raster.front_face],
    K.GL_POLYGON_MODE: lambda st: (D.POLYGON_MODE_ENUM[st.raster.polygon_mode[Face.FRONT]],
                                   D.POLYGON_MODE_ENUM[st.raster.polygon_mode[Face.BACK]]),
    K.GL_SHADE_MODEL: lambda st: D.SHADE_MODEL_ENUM[st.raster.shade_model],
    K.GL_POLYGON_OFFSET_FACTOR: lambda st: st.raster.polygon_offset_factor,
    K.GL_POLYGON_OFFSET_UNITS: lambda st: st.raster.polygon_offset_units,
    K.GL_POINT_SIZE_RANGE: lambda st: limits.SMOOTH_POINT_SIZE_RANGE,
    K.GL_POINT_SIZE_GRANULARITY: lambda st: 0.125,
    K.GL_LINE_WIDTH_RANGE: lambda st: limits.SMOOTH_LINE_WIDTH_RANGE,
    K.GL_LINE_WIDTH_GRANULARITY: lambda st: 0.125,
    K.GL_ALIASED_POINT_SIZE_RANGE: lambda st: limits.ALIASED_POINT_SIZE_RANGE,
    K.GL_ALIASED_LINE_WIDTH_RANGE: lambda st: limits.ALIASED_LINE_WIDTH_RANGE,
    K.GL_SUBPIXEL_BITS: lambda st: limits.SUBPIXEL_BITS,
})
