"""Numba kernels for texture sampling (spec 3.8.7-3.8.9, 3.8.6 cube maps).

The conventions follow Mesa softpipe (src/gallium/drivers/softpipe/
sp_tex_sample.c), our conformance oracle:

* wrap_nearest_* / wrap_linear_*: u = s * N; NEAREST takes floor(u), LINEAR
  takes i0 = floor(u - 1/2), i1 = i0 + 1, weight frac(u - 1/2).  An index
  outside [0, N) fetches the border colour.
* bilinear interpolation along s first, then t, then r (lerp_2d / lerp_3d),
  all in float32.
* lambda per compute_lambda_{1d,2d,3d,cube}: rho is the max of the absolute
  derivatives scaled by the base level's size (cube: max over s, t, r times
  size / 2, taken from the raw direction derivatives), log2 via the 8-bit
  table of util_fast_log2.
* mip filters per mip_filter_{none,nearest,linear}; lod <= c selects the
  magnification filter at the base level.
* anisotropic filtering per mip_filter_linear_aniso / img_filter_2d_ewa
  (elliptical weighted average over NEAREST texels of one level).

Kernels only see arrays and plain ints/floats.  The integer codes are those
of ``texgl.pipeline.modes`` (Wrap, Filter, TextureTarget).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, types
from .link import INTERNAL, KernelSignature

from .layout import (STORAGE_CODES8, STORAGE_FLOAT, TB_DATA, TB_LEVELS, TB_LUT, TB_NLEVELS,
                     TB_STORAGE)

# Mode codes, mirrored from texgl.pipeline.modes (kept as plain ints so the
# kernels compile them as constants).
REPEAT = 0
CLAMP = 1
CLAMP_TO_EDGE = 2
CLAMP_TO_BORDER = 3
MIRRORED_REPEAT = 4

NEAREST = 0
LINEAR = 1
NEAREST_MIPMAP_NEAREST = 2
LINEAR_MIPMAP_NEAREST = 3
NEAREST_MIPMAP_LINEAR = 4
LINEAR_MIPMAP_LINEAR = 5

TEX_1D = 0
TEX_2D = 1
TEX_3D = 2
TEX_CUBE = 3

# Layout of the parameter arrays handed to the kernels.
IP_TARGET = 0
IP_MIN_FILTER = 1
IP_MAG_FILTER = 2
IP_WRAP_S = 3
IP_WRAP_T = 4
IP_WRAP_R = 5
IP_ANISO = 6
IP_SINGLE = 7
IP_COUNT = 8

FP_BORDER = 0  # 4 entries
FP_MIN_LOD = 4
FP_MAX_LOD = 5
FP_BIAS = 6
FP_SWITCH = 7
FP_MAX_ANISO = 8
FP_COUNT = 9

_F0 = np.float32(0.0)
_F1 = np.float32(1.0)
_FHALF = np.float32(0.5)
_F2 = np.float32(2.0)
_F4 = np.float32(4.0)
_F255 = np.float32(255.0)

# util_fast_log2 (src/util/u_math.h): exponent plus a 257-entry table of
# log2(1 + i/256) indexed by the mantissa rounded to 8 bits.
LOG2_TABLE = np.array(
    [math.log2(1.0 + i / 256.0) for i in range(257)], dtype=np.float32
)

# EWA filter weights (softpipe create_filter_table): exp(-2 r^2), 1024 steps.
EWA_LUT_SIZE = 1024
EWA_LUT = np.array(
    [math.exp(-2.0 * (i / (EWA_LUT_SIZE - 1))) for i in range(EWA_LUT_SIZE)],
    dtype=np.float32,
)


@njit(cache=True, error_model="numpy")
def fast_log2(x, table):
    """softpipe's table log2 (util_fast_log2) of a positive float32."""
    if not (x > 0.0):
        # util_fast_log2(0) reads exponent 0 -> -127.
        return np.float32(-127.0)
    if math.isinf(x):
        return np.float32(128.0)
    m, e = math.frexp(x)  # x = m * 2**e, m in [0.5, 1)
    frac_bits = (2.0 * m - 1.0) * 8388608.0  # 23-bit mantissa, exact
    idx = int(frac_bits + 16384.0) >> 15  # round to 8 bits
    return np.float32(e - 1) + table[idx]


@njit(cache=True, error_model="numpy", **INTERNAL)
def _log2(x):
    """:func:`fast_log2` on the module's LOG2_TABLE, which Numba compiles in as a
    constant: no array argument, so no reference counting in fragment loops."""
    if not (x > 0.0):
        return np.float32(-127.0)
    if math.isinf(x):
        return np.float32(128.0)
    m, e = math.frexp(x)
    frac_bits = (2.0 * m - 1.0) * 8388608.0
    idx = int(frac_bits + 16384.0) >> 15
    return np.float32(e - 1) + LOG2_TABLE[idx]


@njit(cache=True, error_model="numpy", **INTERNAL)
def _i64(c):
    """``c`` as a run-time int64.  Numba compiles a jitted callee once per
    *literal* argument value; passing constants through this compiles it once."""
    return np.int64(c)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _ifloor(x):
    # floor(x) as an integer (exact for |x| < 2**63; the loops vectorize it).
    return np.int64(np.floor(x))


@njit(cache=True, error_model="numpy", **INTERNAL)
def _frac(x):
    return x - np.float32(_ifloor(x))


@njit(cache=True, error_model="numpy", **INTERNAL)
def _repeat(i, size):
    if (size & (size - 1)) == 0:
        return i & (size - 1)  # power of two: a mask, as softpipe's POT paths
    return i % size  # Python-style modulo: non-negative for size > 0


# Each wrap mode's formula is a scalar function; wrap_nearest / wrap_linear
# pick one per call, and the *_axis loops pick one per batch, so their inner
# loops carry no per-texel choice of mode.

@njit(cache=True, error_model="numpy", **INTERNAL)
def _wn_repeat(s, size):
    return _repeat(_ifloor(s * np.float32(size)), size)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wn_clamp(s, size):
    fsize = np.float32(size)
    u = s * fsize
    if u <= _F0:
        return 0
    elif u >= fsize:
        return size - 1
    return _ifloor(u)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wn_clamp_to_edge(s, size):
    fsize = np.float32(size)
    u = s * fsize
    if u < _FHALF:
        return 0
    elif u > fsize - _FHALF:
        return size - 1
    return _ifloor(u)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wn_clamp_to_border(s, size):
    fsize = np.float32(size)
    u = s * fsize
    if u <= -_FHALF:
        return -1
    elif u >= fsize + _FHALF:
        return size
    return _ifloor(u)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wn_mirrored_repeat(s, size):
    fsize = np.float32(size)
    flr = _ifloor(s)
    u = _frac(s)
    if flr & 1:
        u = _F1 - u
    lo = _F1 / (_F2 * fsize)
    hi = _F1 - lo
    if u < lo:
        return 0
    elif u > hi:
        return size - 1
    return _ifloor(u * fsize)


@njit(cache=True, error_model="numpy")
def wrap_nearest(s, size, mode):
    """Texel index for NEAREST (softpipe wrap_nearest_*); -1/size = border."""
    if mode == REPEAT:
        return _wn_repeat(s, size)
    elif mode == CLAMP:
        return _wn_clamp(s, size)
    elif mode == CLAMP_TO_EDGE:
        return _wn_clamp_to_edge(s, size)
    elif mode == CLAMP_TO_BORDER:
        return _wn_clamp_to_border(s, size)
    return _wn_mirrored_repeat(s, size)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wl_repeat(s, size):
    u = s * np.float32(size) - _FHALF
    i0 = _repeat(_ifloor(u), size)
    i1 = _repeat(i0 + 1, size)
    return i0, i1, _frac(u)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wl_clamp(s, size):
    fsize = np.float32(size)
    u = min(max(s * fsize, _F0), fsize) - _FHALF
    i0 = _ifloor(u)
    return i0, i0 + 1, _frac(u)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wl_clamp_to_edge(s, size):
    fsize = np.float32(size)
    u = min(max(s * fsize, _F0), fsize) - _FHALF
    i0 = _ifloor(u)
    i1 = i0 + 1
    if i0 < 0:
        i0 = 0
    if i1 >= size:
        i1 = size - 1
    return i0, i1, _frac(u)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wl_clamp_to_border(s, size):
    fsize = np.float32(size)
    u = min(max(s * fsize, np.float32(-1.0)), fsize + _FHALF) - _FHALF
    i0 = _ifloor(u)
    return i0, i0 + 1, _frac(u)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wl_mirrored_repeat(s, size):
    fsize = np.float32(size)
    flr = _ifloor(s)
    no_mirror = (flr & 1) == 0
    u = _frac(s)
    if no_mirror:
        u = u * fsize - _FHALF
    else:
        u = _F1 - u
        u = u * fsize + _FHALF
    i0 = _ifloor(u)
    if no_mirror:
        i1 = i0 + 1
    else:
        i1 = i0 - 1
    if i0 < 0:
        i0 = 1 + i0
    if i0 >= size:
        i0 = size - 1
    if i1 >= size:
        i1 = size - 1
    if i1 < 0:
        i1 = 1 + i1
    if no_mirror:
        w = _frac(u)
    else:
        w = _frac(_F1 - u)
    return i0, i1, w


@njit(cache=True, error_model="numpy")
def wrap_linear(s, size, mode):
    """(i0, i1, weight) for LINEAR (softpipe wrap_linear_*)."""
    if mode == REPEAT:
        return _wl_repeat(s, size)
    elif mode == CLAMP:
        return _wl_clamp(s, size)
    elif mode == CLAMP_TO_EDGE:
        return _wl_clamp_to_edge(s, size)
    elif mode == CLAMP_TO_BORDER:
        return _wl_clamp_to_border(s, size)
    return _wl_mirrored_repeat(s, size)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wrap_nearest_axis(mode, coord, n, size, uniform, out):
    """``out[i] = wrap_nearest(coord[i], size[i], mode)`` for i < n; ``uniform``:
    every size[i] is size[0] (one level), which lets the loops vectorize."""
    if uniform:
        sz = size[0]
        if mode == REPEAT and (sz & (sz - 1)) == 0:
            fsize = np.float32(sz)
            mask = sz - 1
            for i in range(n):
                out[i] = _ifloor(coord[i] * fsize) & mask
        elif mode == REPEAT:
            for i in range(n):
                out[i] = _wn_repeat(coord[i], sz)
        elif mode == CLAMP:
            for i in range(n):
                out[i] = _wn_clamp(coord[i], sz)
        elif mode == CLAMP_TO_EDGE:
            for i in range(n):
                out[i] = _wn_clamp_to_edge(coord[i], sz)
        elif mode == CLAMP_TO_BORDER:
            for i in range(n):
                out[i] = _wn_clamp_to_border(coord[i], sz)
        else:
            for i in range(n):
                out[i] = _wn_mirrored_repeat(coord[i], sz)
        return
    if mode == REPEAT:
        for i in range(n):
            out[i] = _wn_repeat(coord[i], size[i])
    elif mode == CLAMP:
        for i in range(n):
            out[i] = _wn_clamp(coord[i], size[i])
    elif mode == CLAMP_TO_EDGE:
        for i in range(n):
            out[i] = _wn_clamp_to_edge(coord[i], size[i])
    elif mode == CLAMP_TO_BORDER:
        for i in range(n):
            out[i] = _wn_clamp_to_border(coord[i], size[i])
    else:
        for i in range(n):
            out[i] = _wn_mirrored_repeat(coord[i], size[i])


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wrap_linear_axis(mode, coord, n, size, uniform, i0, i1, weight):
    """``i0[i], i1[i], weight[i] = wrap_linear(coord[i], size[i], mode)`` for i < n;
    ``uniform`` as in :func:`_wrap_nearest_axis`."""
    if uniform:
        sz = size[0]
        if mode == REPEAT and (sz & (sz - 1)) == 0:
            fsize = np.float32(sz)
            mask = sz - 1
            for i in range(n):
                u = coord[i] * fsize - _FHALF
                f = np.floor(u)
                a = np.int64(f) & mask
                i0[i] = a
                i1[i] = (a + 1) & mask
                weight[i] = u - f
        elif mode == REPEAT:
            for i in range(n):
                i0[i], i1[i], weight[i] = _wl_repeat(coord[i], sz)
        elif mode == CLAMP:
            for i in range(n):
                i0[i], i1[i], weight[i] = _wl_clamp(coord[i], sz)
        elif mode == CLAMP_TO_EDGE:
            for i in range(n):
                i0[i], i1[i], weight[i] = _wl_clamp_to_edge(coord[i], sz)
        elif mode == CLAMP_TO_BORDER:
            for i in range(n):
                i0[i], i1[i], weight[i] = _wl_clamp_to_border(coord[i], sz)
        else:
            for i in range(n):
                i0[i], i1[i], weight[i] = _wl_mirrored_repeat(coord[i], sz)
        return
    if mode == REPEAT:
        for i in range(n):
            i0[i], i1[i], weight[i] = _wl_repeat(coord[i], size[i])
    elif mode == CLAMP:
        for i in range(n):
            i0[i], i1[i], weight[i] = _wl_clamp(coord[i], size[i])
    elif mode == CLAMP_TO_EDGE:
        for i in range(n):
            i0[i], i1[i], weight[i] = _wl_clamp_to_edge(coord[i], size[i])
    elif mode == CLAMP_TO_BORDER:
        for i in range(n):
            i0[i], i1[i], weight[i] = _wl_clamp_to_border(coord[i], size[i])
    else:
        for i in range(n):
            i0[i], i1[i], weight[i] = _wl_mirrored_repeat(coord[i], size[i])


@njit(cache=True, error_model="numpy")
def cube_face(rx, ry, rz):
    """(face, s, t) for a direction (softpipe convert_cube; spec 3.8.6).

    The major axis picks the face; ties go to X, then Y, then Z.  Faces are
    numbered +X, -X, +Y, -Y, +Z, -Z.
    """
    arx = abs(rx)
    ary = abs(ry)
    arz = abs(rz)
    if arx >= ary and arx >= arz:
        sign = _F1 if rx >= _F0 else np.float32(-1.0)
        face = 0 if rx >= _F0 else 1
        ima = np.float32(-0.5) / arx
        return face, sign * rz * ima + _FHALF, ry * ima + _FHALF
    elif ary >= arx and ary >= arz:
        sign = _F1 if ry >= _F0 else np.float32(-1.0)
        face = 2 if ry >= _F0 else 3
        ima = np.float32(-0.5) / ary
        return face, -rx * ima + _FHALF, sign * -rz * ima + _FHALF
    else:
        sign = _F1 if rz >= _F0 else np.float32(-1.0)
        face = 4 if rz >= _F0 else 5
        ima = np.float32(-0.5) / arz
        return face, sign * -rx * ima + _FHALF, ry * ima + _FHALF



@njit(cache=True, inline="always")
def compute_lambda(target, dsdx, dtdx, drdx, dsdy, dtdy, drdy, w0, h0, d0):
    """Unbiased lambda from the six derivatives (softpipe compute_lambda_*)."""
    dsdx = abs(dsdx)
    dtdx = abs(dtdx)
    drdx = abs(drdx)
    dsdy = abs(dsdy)
    dtdy = abs(dtdy)
    drdy = abs(drdy)
    if target == TEX_1D:
        rho = max(dsdx, dsdy) * np.float32(w0)
    elif target == TEX_2D:
        rho = max(max(dsdx, dsdy) * np.float32(w0), max(dtdx, dtdy) * np.float32(h0))
    elif target == TEX_3D:
        rho = max(max(max(dsdx, dsdy) * np.float32(w0),
                      max(dtdx, dtdy) * np.float32(h0)),
                  max(drdx, drdy) * np.float32(d0))
    else:
        rho = (max(max(max(dsdx, dsdy), max(dtdx, dtdy)), max(drdx, drdy))
               * np.float32(w0) / _F2)
    return _log2(rho)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _lerp(a, v0, v1):
    return v0 + a * (v1 - v0)


# --------------------------------------------------------------------------
# Texture blobs (layout.TB_*): one uint32 array per texture version
# --------------------------------------------------------------------------


@njit(cache=True, error_model="numpy")
def level_info(blob, lvl):
    """(texel offset, width, height, depth) of table entry ``lvl`` = face * nlevels + level."""
    k = np.int64(blob[TB_LEVELS]) + 4 * lvl
    return np.int64(blob[k]), np.int64(blob[k + 1]), np.int64(blob[k + 2]), np.int64(blob[k + 3])


@njit(cache=True, error_model="numpy", **INTERNAL)
def _code8(word, c):
    """Channel c of a packed RGBA8 code word: ``float32(code) / 255``, the value
    texgl stores for 8-bit texels (texture_format.quantize), so it is exact."""
    return np.float32((word >> np.uint32(8 * c)) & np.uint32(0xFF)) / _F255


@njit(cache=True, error_model="numpy")
def fetch_texel(blob, fblob, k, c, border):
    """Channel ``c`` of texel ``k`` (from the data start), or of the border when k < 0."""
    if k < 0:
        return border[c]
    storage = blob[TB_STORAGE]
    data = np.int64(blob[TB_DATA])
    if storage == STORAGE_FLOAT:
        return fblob[data + 4 * k + c]
    word = blob[data + k]
    if storage == STORAGE_CODES8:
        return _code8(word, c)
    return fblob[np.int64(blob[TB_LUT]) + 256 * c + np.int64((word >> np.uint32(8 * c)) & np.uint32(0xFF))]


@njit(cache=True, error_model="numpy", **INTERNAL)
def _index(off, w, h, d, x, y, z):
    """Texel index of (x, y, z) in a level, or -1 (the border colour) outside it."""
    if x < 0 or x >= w or y < 0 or y >= h or z < 0 or z >= d:
        return np.int64(-1)
    return off + (z * h + y) * w + x


@njit(cache=True, error_model="numpy", **INTERNAL)
def _gather_words(blob, ntaps, n, taps):
    """Each tap's packed code word replaces its index in ``taps`` (-1, the
    border, stays).  In ``taps`` rather than a view of ``vals``: with the two
    apart the decode loops after it vectorize (twice as fast)."""
    data = np.int64(blob[TB_DATA])
    for j in range(ntaps):
        for i in range(n):
            k = taps[j, i]
            taps[j, i] = np.int64(blob[data + k]) if k >= 0 else np.int64(-1)


@njit(cache=True, error_model="numpy")
def _gather(blob, fblob, ntaps, n, taps, vals, border):
    """Decode the taps of fragments 0..n-1: ``vals[c, j, i]`` is channel c of
    tap j, the border colour where the tap is -1.  One loop per storage kind
    (kernels/layout.py STORAGE_*), so the loops carry no per-texel choice."""
    storage = blob[TB_STORAGE]
    data = np.int64(blob[TB_DATA])
    lut = np.int64(blob[TB_LUT])
    b0 = border[0]
    b1 = border[1]
    b2 = border[2]
    b3 = border[3]
    if storage == STORAGE_FLOAT:
        for j in range(ntaps):
            for i in range(n):
                k = taps[j, i]
                if k < 0:
                    vals[0, j, i] = b0
                    vals[1, j, i] = b1
                    vals[2, j, i] = b2
                    vals[3, j, i] = b3
                else:
                    e = data + 4 * k
                    vals[0, j, i] = fblob[e]
                    vals[1, j, i] = fblob[e + 1]
                    vals[2, j, i] = fblob[e + 2]
                    vals[3, j, i] = fblob[e + 3]
        return
    _gather_words(blob, ntaps, n, taps)
    if storage == STORAGE_CODES8:
        for j in range(ntaps):
            for i in range(n):
                word = taps[j, i]
                border_tap = word < 0
                w = np.uint32(word)
                vals[0, j, i] = b0 if border_tap else _code8(w, 0)
                vals[1, j, i] = b1 if border_tap else _code8(w, 1)
                vals[2, j, i] = b2 if border_tap else _code8(w, 2)
                vals[3, j, i] = b3 if border_tap else _code8(w, 3)
        return
    for j in range(ntaps):
        for i in range(n):
            word = taps[j, i]
            border_tap = word < 0
            w = np.uint32(word)
            for c in range(4):
                code = np.int64((w >> np.uint32(8 * c)) & np.uint32(0xFF))
                vals[c, j, i] = border[c] if border_tap else fblob[lut + 256 * c + code]


# Rows of sample_levels' int64 scratch ``taps`` (TAP_ROWS, B).
TAP_OFF = 8        # the level's texel offset, width, height, depth per fragment
TAP_W = 9
TAP_H = 10
TAP_D = 11
TAP_X0 = 12        # wrapped texel coordinates, two per axis
TAP_X1 = 13
TAP_Y0 = 14
TAP_Y1 = 15
TAP_Z0 = 16
TAP_Z1 = 17
TAP_ROWS = 18


@njit(cache=True, error_model="numpy", **INTERNAL)
def _level_rows(blob, n, lvl, taps):
    """Each fragment's level (offset, width, height, depth) into taps[TAP_OFF:TAP_D+1];
    returns whether they are all one level."""
    base = np.int64(blob[TB_LEVELS])
    uniform = True
    l0 = lvl[0]
    for i in range(n):
        if lvl[i] != l0:
            uniform = False
        k = base + 4 * lvl[i]
        taps[TAP_OFF, i] = np.int64(blob[k])
        taps[TAP_W, i] = np.int64(blob[k + 1])
        taps[TAP_H, i] = np.int64(blob[k + 2])
        taps[TAP_D, i] = np.int64(blob[k + 3])
    return uniform


@njit(cache=True, error_model="numpy", **INTERNAL)
def _tap_rows(dims, n, x_row, y_row, z_row, taps, j):
    """taps[j] = the texel index of (taps[x_row], taps[y_row], taps[z_row]) in
    each fragment's level, or -1 (the border colour) outside it (y, z are 0
    for 1D / 2D, as their rows are not read)."""
    for i in range(n):
        off = taps[TAP_OFF, i]
        w = taps[TAP_W, i]
        h = taps[TAP_H, i]
        x = taps[x_row, i]
        y = taps[y_row, i] if dims >= 2 else np.int64(0)
        z = taps[z_row, i] if dims == 3 else np.int64(0)
        inside = x >= 0 and x < w and y >= 0 and y < h and z >= 0 and z < taps[TAP_D, i]
        taps[j, i] = off + (z * h + y) * w + x if inside else np.int64(-1)


def _a(dtype, ndim):
    return types.Array(dtype, ndim, "C")


#: :func:`sample_unit`'s argument types; shaders call it through its address.
SAMPLE_UNIT = KernelSignature("texture sampling", types.none(
    _a(types.uint32, 1), types.int64, types.int64, types.int64, types.int64, types.int64,
    types.int64, types.boolean, types.boolean, _a(types.float32, 1), types.float32,
    types.float32, types.float32, types.float32, types.float32, types.int64,
    _a(types.float32, 1), _a(types.float32, 1), _a(types.float32, 1), _a(types.float32, 1),
    _a(types.float32, 2), _a(types.float32, 2), _a(types.float32, 2), _a(types.int64, 2),
    _a(types.float32, 3), types.int64, types.int64))


#: :func:`sample_levels`'s argument types; called through its address.
SAMPLE_LEVELS = KernelSignature("texture filtering", types.none(
    _a(types.uint32, 1), _a(types.float32, 1), types.int64, types.int64, types.int64,
    types.int64, types.int64, _a(types.float32, 1), types.int64, _a(types.float32, 1),
    _a(types.float32, 1), _a(types.float32, 1), _a(types.int64, 1), _a(types.int64, 2),
    _a(types.float32, 2), _a(types.float32, 3), _a(types.float32, 2), types.int64))
_levels = SAMPLE_LEVELS.call


@njit(cache=True, error_model="numpy")
def sample_levels(blob, fblob, dims, filt, ws, wt, wr, border,
                  n, s, t, r, lvl, taps, wgt, vals, out, o):
    """Filter fragments 0..n-1 each at its own level (NEAREST or LINEAR).

    ``s``, ``t``, ``r`` are projected coordinates, ``lvl`` the level-table
    entry of each fragment.  Writes RGBA into ``out[:, o + i]``.  Stages, each
    a loop over the fragments: the levels' sizes, texel coordinates and
    weights per axis (softpipe wrap_nearest_* / wrap_linear_*, the mode chosen
    once per axis), tap indices, the taps' values (:func:`_gather`), then the
    filter (softpipe lerp_2d order: along s, then t, then r).  ``taps`` int64
    (TAP_ROWS, B), ``wgt`` float32 (3, B) and ``vals`` float32 (4, 8, B) are
    scratch.
    """
    uniform = _level_rows(blob, n, lvl, taps)
    linear = filt != NEAREST
    # One call site per stage, in loops over the axes and taps: LLVM inlines
    # each call site, so unrolled calls would multiply the code it optimises.
    for axis in range(dims):
        mode = ws if axis == 0 else (wt if axis == 1 else wr)
        coord = s if axis == 0 else (t if axis == 1 else r)
        lo = TAP_X0 + 2 * axis
        if linear:
            _wrap_linear_axis(mode, coord, n, taps[TAP_W + axis], uniform, taps[lo],
                              taps[lo + 1], wgt[axis])
        else:
            _wrap_nearest_axis(mode, coord, n, taps[TAP_W + axis], uniform, taps[lo])
    # Tap j takes the upper texel along s, t, r where bit 0, 1, 2 of j is set
    # (softpipe's order of the 2, 4 or 8 taps).
    ntaps = (1 << dims) if linear else 1
    for j in range(ntaps):
        _tap_rows(dims, n, TAP_X0 + (j & 1), TAP_Y0 + ((j >> 1) & 1), TAP_Z0 + ((j >> 2) & 1),
                  taps, j)
    _gather(blob, fblob, ntaps, n, taps, vals, border)
    if linear:
        _filter(dims, n, wgt, vals, out, o)
        return
    for c in range(4):
        for i in range(n):
            out[c, o + i] = vals[c, 0, i]


@njit(cache=True, error_model="numpy", **INTERNAL)
def _filter(dims, n, wgt, vals, out, o):
    """Linear filter of the gathered taps (softpipe lerp / lerp_2d / lerp_3d)."""
    for c in range(4):
        if dims == 1:
            for i in range(n):
                out[c, o + i] = _lerp(wgt[0, i], vals[c, 0, i], vals[c, 1, i])
        elif dims == 2:
            for i in range(n):
                a = wgt[0, i]
                out[c, o + i] = _lerp(wgt[1, i], _lerp(a, vals[c, 0, i], vals[c, 1, i]),
                                      _lerp(a, vals[c, 2, i], vals[c, 3, i]))
        else:
            for i in range(n):
                a = wgt[0, i]
                b = wgt[1, i]
                v0 = _lerp(b, _lerp(a, vals[c, 0, i], vals[c, 1, i]),
                           _lerp(a, vals[c, 2, i], vals[c, 3, i]))
                v1 = _lerp(b, _lerp(a, vals[c, 4, i], vals[c, 5, i]),
                           _lerp(a, vals[c, 6, i], vals[c, 7, i]))
                out[c, o + i] = _lerp(wgt[2, i], v0, v1)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _ewa(blob, fblob, nlevels, face, level, s, t, dudx, dvdx, dudy, dvdy,
         ws, wt, border):
    """softpipe img_filter_2d_ewa: Gaussian-weighted NEAREST texels of one level."""
    off, w, h, d = level_info(blob, face * nlevels + level)
    _, w0, h0, _ = level_info(blob, face * nlevels)
    scaling = _F1 / np.float32(1 << level)
    ux = dudx * scaling
    vx = dvdx * scaling
    uy = dudy * scaling
    vy = dvdy * scaling
    A = vx * vx + vy * vy + _F1
    B = np.float32(-2.0) * (ux * vx + uy * vy)
    C = ux * ux + uy * uy + _F1
    F = A * C - B * B / _F4
    dd = -B * B + _F4 * C * A
    box_u = _F2 / dd * np.float32(math.sqrt(dd * C * F))
    box_v = _F2 / dd * np.float32(math.sqrt(A * dd * F))
    form_scale = (EWA_LUT_SIZE - 1) / np.float64(F)
    A = np.float32(A * form_scale)
    B = np.float32(B * form_scale)
    C = np.float32(C * form_scale)
    ddq = _F2 * A
    tex_u = np.float32(-0.5) + s * np.float32(w0) * scaling
    tex_v = np.float32(-0.5) + t * np.float32(h0) * scaling
    u0 = int(np.floor(tex_u - box_u))
    u1 = int(np.ceil(tex_u + box_u))
    v0 = int(np.floor(tex_v - box_v))
    v1 = int(np.ceil(tex_v + box_v))
    U = np.float32(u0) - tex_u
    n0 = _F0
    n1 = _F0
    n2 = _F0
    n3 = _F0
    den = _F0
    fw = np.float32(w)
    fh = np.float32(h)
    for v in range(v0, v1 + 1):
        V = np.float32(v) - tex_v
        dq = A * (_F2 * U + _F1) + B * V
        q = (C * V + B * U) * V + A * U * U
        for u in range(u0, u1 + 1):
            if q < np.float32(EWA_LUT_SIZE):
                qi = int(q) if q >= _F0 else 0
                weight = EWA_LUT[qi]
                ss = (np.float32(u) + _FHALF) / fw
                tt = (np.float32(v) + _FHALF) / fh
                k = _index(off, w, h, d, wrap_nearest(ss, w, ws), wrap_nearest(tt, h, wt), 0)
                n0 += weight * fetch_texel(blob, fblob, k, _i64(0), border)
                n1 += weight * fetch_texel(blob, fblob, k, _i64(1), border)
                n2 += weight * fetch_texel(blob, fblob, k, _i64(2), border)
                n3 += weight * fetch_texel(blob, fblob, k, _i64(3), border)
                den += weight
            q += dq
            dq += ddq
    if den <= _F0:
        k = _index(off, w, h, d, wrap_nearest(s, w, ws), wrap_nearest(t, h, wt), 0)
        return (fetch_texel(blob, fblob, k, _i64(0), border), fetch_texel(blob, fblob, k, _i64(1), border),
                fetch_texel(blob, fblob, k, _i64(2), border), fetch_texel(blob, fblob, k, _i64(3), border))
    return n0 / den, n1 / den, n2 / den, n3 / den


@njit(cache=True, error_model="numpy", **INTERNAL)
def _aniso_one(blob, fblob, nlevels, ws, wt, border, fmin_lod, fmax_lod, fbias,
               fmax_aniso, s, t, dv, i, out):
    """softpipe mip_filter_linear_aniso for fragment ``i``: lambda from the minor
    axis, the eccentricity limited to max_anisotropy^2, no mag/min switch."""
    _, w0i, h0i, _ = level_info(blob, 0)
    w0 = np.float32(w0i)
    h0 = np.float32(h0i)
    dudx = dv[0, i] * w0
    dvdx = dv[1, i] * h0
    dudy = dv[3, i] * w0
    dvdy = dv[4, i] * h0
    px2 = dudx * dudx + dvdx * dvdx
    py2 = dudy * dudy + dvdy * dvdy
    pmax2 = max(px2, py2)
    pmin2 = min(px2, py2)
    max_ecc = fmax_aniso * fmax_aniso
    if pmax2 / pmin2 > max_ecc:
        pmin2 = pmax2 / max_ecc
    lod = _FHALF * _log2(pmin2) + fbias
    lod = min(max(lod, fmin_lod), fmax_lod)
    level0 = int(lod)
    last = nlevels - 1
    if level0 >= last:
        off, w, h, d = level_info(blob, last)
        k = _index(off, w, h, d, wrap_nearest(s, w, ws), wrap_nearest(t, h, wt), 0)
        for c in range(4):
            out[c, i] = fetch_texel(blob, fblob, k, c, border)
        return
    p = _ewa(blob, fblob, nlevels, 0, level0, s, t, dudx, dvdx, dudy, dvdy,
             ws, wt, border)
    out[0, i] = p[0]
    out[1, i] = p[1]
    out[2, i] = p[2]
    out[3, i] = p[3]


# Scratch rows of sample_unit's float32 (SF_ROWS, B) and int64 (SI_ROWS, B) buffers.
SF_S = 0
SF_T = 1
SF_R = 2
SF_BLEND = 3
SF_S2 = 4          # compacted copies for a subset pass
SF_T2 = 5
SF_R2 = 6
SF_WGT = 7         # 3 rows of filter weights
SF_P1 = 10         # 4 rows: the second level's colour
SF_ROWS = 14
SI_LVL0 = 0
SI_LVL1 = 1
SI_FILT = 2
SI_FACE = 3
SI_SUB = 4         # subset: fragment numbers
SI_LVL2 = 5        # subset: levels
SI_TAPS = 6        # sample_levels' TAP_ROWS rows: tap indices and texel coordinates
SI_ROWS = SI_TAPS + TAP_ROWS


@njit(cache=True, error_model="numpy")
def aniso_pass(blob, nlevels, ws, wt, border, fmin_lod, fmax_lod, fbias, fmax_aniso, m, s, t,
               dv, out):
    """:func:`_aniso_one` for fragments 0..m-1 (called through its address: a
    program without anisotropy never compiles softpipe's EWA filter)."""
    fblob = blob.view(np.float32)
    for i in range(m):
        _aniso_one(blob, fblob, nlevels, ws, wt, border, fmin_lod, fmax_lod, fbias,
                   fmax_aniso, s[i], t[i], dv, i, out)


ANISO_PASS = KernelSignature("anisotropic filtering", types.none(
    _a(types.uint32, 1), types.int64, types.int64, types.int64, _a(types.float32, 1),
    types.float32, types.float32, types.float32, types.float32, types.int64,
    _a(types.float32, 1), _a(types.float32, 1), _a(types.float32, 2), _a(types.float32, 2)))
_aniso = ANISO_PASS.call


@njit(cache=True, error_model="numpy", **INTERNAL)
def _subset_pass(blob, fblob, dims, filt, ws, wt, wr, border, m, sel_lvl, cls, want, second,
                 s, t, r, out, sf, si, vals, levels):
    """Sample the fragments i with ``cls[i] == want`` at level ``sel_lvl[i]``
    (compacted, sampled, scattered back) into ``out[:, i]``.  ``second``: the
    second level of *_MIPMAP_LINEAR instead, for the fragments with
    ``cls[i] != want``, lerped into ``out`` by frac(lod) (``sf[SF_BLEND]``)."""
    k = 0
    for i in range(m):
        if (cls[i] == want) != second:
            si[SI_SUB, k] = i
            sf[SF_S2, k] = s[i]
            sf[SF_T2, k] = t[i]
            sf[SF_R2, k] = r[i]
            si[SI_LVL2, k] = sel_lvl[i]
            k += 1
    if k == 0:
        return
    p = sf[SF_P1:SF_P1 + 4]
    _levels(levels)(blob, fblob, dims, filt, ws, wt, wr, border, k,
                  sf[SF_S2], sf[SF_T2], sf[SF_R2], si[SI_LVL2], si[SI_TAPS:SI_TAPS + TAP_ROWS],
                  sf[SF_WGT:SF_WGT + 3], vals, p, 0)
    blend = sf[SF_BLEND]
    for j in range(k):
        i = si[SI_SUB, j]
        if second:
            b = blend[i]
            for c in range(4):
                out[c, i] = _lerp(b, out[c, i], p[c, j])
        else:
            for c in range(4):
                out[c, i] = p[c, j]


@njit(cache=True, error_model="numpy")
def sample_unit(blob, target, minf, magf, ws, wt, wr, aniso, single, border,
                fmin_lod, fmax_lod, fbias, fswitch, fmax_aniso,
                m, s_in, t_in, r_in, q_in, dv, out, sf, si, vals, levels, anisotropic):
    """Filter a texture at fragments 0..m-1 (spec 3.8.6-3.8.9, softpipe's rules).

    ``s_in``..``q_in`` are the interpolated (s, t, r, q) (float32 (B,)), ``dv``
    float32 (6, B) the derivatives d(s/q)/dx, d(t/q)/dx, d(r/q)/dx, d(s/q)/dy,
    d(t/q)/dy, d(r/q)/dy (only read when a level of detail is needed).
    Writes RGBA into ``out`` float32 (4, B).  ``sf``, ``si`` and ``vals``
    (float32 (4, 8, B)) are scratch; ``levels`` is the entry point of
    :func:`sample_levels` (:data:`SAMPLE_LEVELS`), ``anisotropic`` that of
    :func:`aniso_pass` (:data:`ANISO_PASS`; only needed with anisotropy).

    Steps: divide by q (as Mesa's lowered TXP: multiply by 1/q); pick the cube
    face; choose per fragment the level(s) and the image filter from lambda
    (mip_filter_none / _nearest / _linear; lod <= c magnifies); filter each
    level; blend two levels by frac(lod).  Anisotropic filtering takes
    softpipe's EWA path fragment by fragment.
    """
    fblob = blob.view(np.float32)
    nlevels = np.int64(blob[TB_NLEVELS])
    dims = 3 if target == TEX_3D else (1 if target == TEX_1D else 2)
    s = sf[SF_S]
    t = sf[SF_T]
    r = sf[SF_R]
    for i in range(m):
        iq = _F1 / q_in[i]
        s[i] = s_in[i] * iq
        t[i] = t_in[i] * iq
        r[i] = r_in[i] * iq
    lvl0 = si[SI_LVL0]
    if target == TEX_CUBE:
        for i in range(m):
            f, cs, ct = cube_face(s[i], t[i], r[i])
            s[i] = cs
            t[i] = ct
            lvl0[i] = f * nlevels
    else:
        for i in range(m):
            lvl0[i] = 0
    if aniso and target == TEX_2D and not single:
        _aniso(anisotropic)(blob, nlevels, ws, wt, border, fmin_lod, fmax_lod, fbias,
                            fmax_aniso, m, s, t, dv, out)
        return
    lvl1 = si[SI_LVL1]
    filt = si[SI_FILT]
    imgf = NEAREST
    if minf == LINEAR or minf == LINEAR_MIPMAP_NEAREST or minf == LINEAR_MIPMAP_LINEAR:
        imgf = LINEAR
    n_two = 0
    if single:
        n_nearest = m if magf == NEAREST else 0
    else:
        n_nearest, n_two = _select_levels(blob, target, minf, magf, imgf, nlevels, fmin_lod,
                                          fmax_lod, fbias, fswitch, m, dv, lvl0, lvl1, filt,
                                          sf[SF_BLEND])
    # Filter each level: all fragments at once when they share the image filter,
    # else per filter; then the second level of *_MIPMAP_LINEAR, lerped in by
    # frac(lod).  One call site each (LLVM inlines every call site).
    if n_nearest == 0 or n_nearest == m:
        f = NEAREST if n_nearest == m else LINEAR
        _levels(levels)(blob, fblob, dims, f, ws, wt, wr, border, m, s, t, r,
                      lvl0, si[SI_TAPS:SI_TAPS + TAP_ROWS], sf[SF_WGT:SF_WGT + 3], vals, out, 0)
        first_pass = 2
    else:
        first_pass = 0
    for pas in range(first_pass, 3 if n_two else 2):
        second = pas == 2
        _subset_pass(blob, fblob, dims, imgf if second else pas, ws, wt, wr, border, m,
                     lvl1 if second else lvl0, lvl1 if second else filt,
                     np.int64(-1) if second else np.int64(pas), second, s, t, r, out, sf, si,
                     vals, levels)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _select_levels(blob, target, minf, magf, imgf, nlevels, fmin_lod, fmax_lod, fbias, fswitch,
                   m, dv, lvl0, lvl1, filt, blend):
    """Per fragment, the level(s) and the image filter from lambda (spec 3.8.8-3.8.9,
    softpipe's mip_filter_none / _nearest / _linear; lod <= c magnifies): adds
    the level to ``lvl0`` (the face's first level), sets ``lvl1`` (the second
    level of *_MIPMAP_LINEAR, or -1), ``filt`` and ``blend`` (frac(lod)).
    Returns (fragments filtered NEAREST, fragments with two levels)."""
    _, w0, h0, d0 = level_info(blob, 0)
    last = nlevels - 1
    lam = _F0
    n_nearest = 0
    n_two = 0
    # Equal derivatives (a 2x2 quad) reuse lambda.
    for i in range(m):
        if (i == 0 or dv[0, i] != dv[0, i - 1] or dv[1, i] != dv[1, i - 1]
                or dv[2, i] != dv[2, i - 1] or dv[3, i] != dv[3, i - 1]
                or dv[4, i] != dv[4, i - 1] or dv[5, i] != dv[5, i - 1]):
            lam = compute_lambda(target, dv[0, i], dv[1, i], dv[2, i], dv[3, i], dv[4, i],
                                 dv[5, i], w0, h0, d0)
        lod = min(max(lam + fbias, fmin_lod), fmax_lod)
        lvl1[i] = -1
        if lod <= fswitch:
            filt[i] = magf                       # magnification: base level, MAG filter
        elif minf == NEAREST or minf == LINEAR:
            filt[i] = minf
        elif minf == NEAREST_MIPMAP_NEAREST or minf == LINEAR_MIPMAP_NEAREST:
            # Mesa rounds ties up: (int)(lod + 0.5), capped at the last level.
            lvl0[i] += min(int(lod + _FHALF), last)
            filt[i] = imgf
        else:
            level0 = int(lod)
            filt[i] = imgf
            if level0 >= last:
                lvl0[i] += last
            else:
                lvl0[i] += level0
                lvl1[i] = lvl0[i] + 1
                blend[i] = _frac(lod)
                n_two += 1
        if filt[i] == NEAREST:
            n_nearest += 1
    return n_nearest, n_two


BATCH = 128


def levels_address() -> int:
    """The entry point of :func:`sample_levels` (compiled on first use)."""
    return SAMPLE_LEVELS.address(sample_levels)


def aniso_address() -> int:
    """The entry point of :func:`aniso_pass` (compiled on first use)."""
    return ANISO_PASS.address(aniso_pass)


@njit(cache=True, error_model="numpy")
def sample_stream(blob, ip, fp, coords, derivs, out, levels, anisotropic):
    """Sample a fragment stream in batches (texture_sample.sample_texture's kernel).

    ``ip`` int64 (IP_COUNT,) and ``fp`` float32 (FP_COUNT,) describe the
    sampler, ``coords`` float32 (n, 4), ``derivs`` float32 (n, 6), ``out``
    float32 (n, 4); ``levels`` is :func:`levels_address`, ``anisotropic``
    :func:`aniso_address` (or 0 without anisotropy).
    """
    n = coords.shape[0]
    q = np.empty((4, BATCH), np.float32)
    dv = np.zeros((6, BATCH), np.float32)
    res = np.empty((4, BATCH), np.float32)
    sf = np.empty((SF_ROWS, BATCH), np.float32)
    si = np.empty((SI_ROWS, BATCH), np.int64)
    vals = np.empty((4, 8, BATCH), np.float32)
    border = fp[FP_BORDER:FP_BORDER + 4]
    for b0 in range(0, n, BATCH):
        m = min(BATCH, n - b0)
        for i in range(m):
            for c in range(4):
                q[c, i] = coords[b0 + i, c]
            if derivs.shape[0] == n:
                for c in range(6):
                    dv[c, i] = derivs[b0 + i, c]
        sample_unit(blob, ip[IP_TARGET], ip[IP_MIN_FILTER], ip[IP_MAG_FILTER], ip[IP_WRAP_S],
                    ip[IP_WRAP_T], ip[IP_WRAP_R], ip[IP_ANISO] != 0, ip[IP_SINGLE] != 0, border,
                    fp[FP_MIN_LOD], fp[FP_MAX_LOD], fp[FP_BIAS], fp[FP_SWITCH], fp[FP_MAX_ANISO],
                    m, q[0], q[1], q[2], q[3], dv, res, sf, si, vals, levels, anisotropic)
        for i in range(m):
            for c in range(4):
                out[b0 + i, c] = res[c, i]


@njit(cache=True, error_model="numpy")
def lambda_kernel(target, derivs, w0, h0, d0, out):
    """Unbiased lambda for each fragment (exposed for tests and debugging)."""
    for i in range(derivs.shape[0]):
        out[i] = compute_lambda(target, derivs[i, 0], derivs[i, 1], derivs[i, 2], derivs[i, 3],
                                derivs[i, 4], derivs[i, 5], w0, h0, d0)
