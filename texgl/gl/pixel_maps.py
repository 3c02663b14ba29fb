"""glPixelTransfer and glPixelMap (spec 3.6.5): the pixel transfer operations.

The state is one :class:`texgl.pipeline.pixel_transfer.PixelTransfer` of
immutable values (tuples), changed field by field (glPushAttrib(GL_PIXEL_MODE_BIT)
saves and restores the fields).
Scale and bias, the R_TO_R .. A_TO_A maps under GL_MAP_COLOR, depth scale and
bias, index shift and offset and S_TO_S under GL_MAP_STENCIL apply to
glDrawPixels, glReadPixels, glCopyPixels, glTexImage*, glTexSubImage* and
glCopyTex*Image -- not to glGetTexImage, which Mesa returns untransferred.
The I_TO_R .. I_TO_A maps colour GL_COLOR_INDEX images (glDrawPixels,
glTexImage*); I_TO_I, which only a colour-index framebuffer would use, is
stored and read back.
"""

from __future__ import annotations

import math
import numpy as np

from . import _context as C
from . import constants as K
from ._get_registry import getters

_FLOATS = {int(K.GL_RED_SCALE): ("scale", 0), int(K.GL_GREEN_SCALE): ("scale", 1),
           int(K.GL_BLUE_SCALE): ("scale", 2), int(K.GL_ALPHA_SCALE): ("scale", 3),
           int(K.GL_RED_BIAS): ("bias", 0), int(K.GL_GREEN_BIAS): ("bias", 1),
           int(K.GL_BLUE_BIAS): ("bias", 2), int(K.GL_ALPHA_BIAS): ("bias", 3),
           int(K.GL_DEPTH_SCALE): ("depth_scale", None), int(K.GL_DEPTH_BIAS): ("depth_bias", None)}
_INTS = {int(K.GL_INDEX_SHIFT): "index_shift", int(K.GL_INDEX_OFFSET): "index_offset"}
_BOOLS = {int(K.GL_MAP_COLOR): "map_color", int(K.GL_MAP_STENCIL): "map_stencil"}
MAPS = {int(K.GL_PIXEL_MAP_I_TO_I): "i_to_i", int(K.GL_PIXEL_MAP_S_TO_S): "s_to_s",
        int(K.GL_PIXEL_MAP_I_TO_R): "i_to_r", int(K.GL_PIXEL_MAP_I_TO_G): "i_to_g",
        int(K.GL_PIXEL_MAP_I_TO_B): "i_to_b", int(K.GL_PIXEL_MAP_I_TO_A): "i_to_a",
        int(K.GL_PIXEL_MAP_R_TO_R): "r_to_r", int(K.GL_PIXEL_MAP_G_TO_G): "g_to_g",
        int(K.GL_PIXEL_MAP_B_TO_B): "b_to_b", int(K.GL_PIXEL_MAP_A_TO_A): "a_to_a"}
_INDEX_MAPS = {"i_to_i", "s_to_s"}
MAX_PIXEL_MAP_TABLE = 256


def _state():
    return C.current().state


def _pixel_transfer(op, pname, value) -> None:
    args = (pname, value)
    if not C.outside_begin_end(op, args):
        return
    st = _state()
    pt = st.pixel_transfer
    p = int(pname)
    if p in _FLOATS:
        attr, i = _FLOATS[p]
        v = float(value)
        if i is None:
            setattr(pt, attr, v)
        else:
            vals = list(getattr(pt, attr))
            vals[i] = v
            setattr(pt, attr, tuple(vals))
    elif p in _INTS:
        setattr(pt, _INTS[p], int(round(float(value))))
    elif p in _BOOLS:
        setattr(pt, _BOOLS[p], bool(value))
    else:
        C.invalid_enum(op, *args, hint="bad pname")


def glPixelTransferf(pname, param):
    """Set a pixel transfer parameter (spec 3.6.5)."""
    _pixel_transfer("glPixelTransferf", pname, float(param))


def glPixelTransferi(pname, param):
    """Set a pixel transfer parameter (spec 3.6.5)."""
    _pixel_transfer("glPixelTransferi", pname, int(param))


def _pixel_map(op, map_enum, mapsize, values, kind) -> None:
    args = (map_enum, mapsize, values)
    if not C.outside_begin_end(op, args):
        return
    name = MAPS.get(int(map_enum))
    if name is None:
        return C.invalid_enum(op, *args, hint="bad map")
    n = int(mapsize)
    if n < 1 or n > MAX_PIXEL_MAP_TABLE:
        return C.invalid_value(op, *args, hint=f"mapsize must be 1..{MAX_PIXEL_MAP_TABLE}")
    if name in _INDEX_MAPS or name.startswith("i_to"):
        if n & (n - 1):
            return C.invalid_value(op, *args, hint="an index map's size is a power of two")
    from ._arrays import _flat
    vals = [float(v) for v in _flat(values)][:n]
    if len(vals) < n:
        return C.invalid_value(op, *args, hint=f"{n} values needed, {len(vals)} given")
    if kind == "uint":
        vals = [v / 4294967295.0 for v in vals] if name not in _INDEX_MAPS else vals
    elif kind == "ushort":
        vals = [v / 65535.0 for v in vals] if name not in _INDEX_MAPS else vals
    if name not in _INDEX_MAPS:
        vals = [min(max(v, 0.0), 1.0) if not math.isnan(v) else 0.0 for v in vals]
    pt = _state().pixel_transfer
    maps = dict(pt.maps)
    maps[name] = tuple(vals)
    pt.maps = tuple(sorted(maps.items()))


def glPixelMapfv(map, mapsize, values):
    """Set a pixel map (spec 3.6.5): colour maps hold 0..1, index maps indices."""
    _pixel_map("glPixelMapfv", map, mapsize, values, "float")


def glPixelMapuiv(map, mapsize, values):
    """glPixelMapfv with unsigned ints (colour values scaled from 0..2^32 - 1)."""
    _pixel_map("glPixelMapuiv", map, mapsize, values, "uint")


def glPixelMapusv(map, mapsize, values):
    """glPixelMapfv with unsigned shorts (colour values scaled from 0..65535)."""
    _pixel_map("glPixelMapusv", map, mapsize, values, "ushort")


def _get_map(op, map_enum, kind):
    if not C.outside_begin_end(op, (map_enum,)):
        return None
    name = MAPS.get(int(map_enum))
    if name is None:
        C.invalid_enum(op, map_enum, hint="bad map")
        return None
    table = _state().pixel_transfer.map(name).astype(np.float64)
    if kind == "float" or name in _INDEX_MAPS:
        return table.astype(np.float32 if kind == "float" else
                            (np.uint32 if kind == "uint" else np.uint16))
    scale = 4294967295.0 if kind == "uint" else 65535.0
    return np.rint(table * scale).astype(np.uint32 if kind == "uint" else np.uint16)


def glGetPixelMapfv(map, values=None):
    """The values of a pixel map (float32)."""
    return _get_map("glGetPixelMapfv", map, "float")


def glGetPixelMapuiv(map, values=None):
    return _get_map("glGetPixelMapuiv", map, "uint")


def glGetPixelMapusv(map, values=None):
    return _get_map("glGetPixelMapusv", map, "ushort")


def _getter(attr, i=None):
    def get(st):
        v = getattr(st.pixel_transfer, attr)
        return v[i] if i is not None else v
    return get


getters({**{k: _getter(a, i) for k, (a, i) in _FLOATS.items()},
         **{k: _getter(a) for k, a in _INTS.items()},
         **{k: _getter(a) for k, a in _BOOLS.items()},
         **{int(getattr(K, f"GL_PIXEL_MAP_{n.upper()}_SIZE")):
            (lambda st, n=n: int(st.pixel_transfer.map(n).size)) for n in MAPS.values()},
         K.GL_MAX_PIXEL_MAP_TABLE: lambda st: MAX_PIXEL_MAP_TABLE})
