"""The per-fragment operations (spec 4.1), as Numba functions.

Numerics follow Mesa softpipe (sp_quad_depth_test.c, sp_quad_blend.c,
util/u_math.h) operation for operation, in float32:

* fragment depth -> 24-bit: ``(uint)(z_f32 * 16777215.0f)`` (truncation);
* unorm8 -> float: ``ub * (1.0f / 255.0f)`` (``ubyte_to_float``);
* float -> unorm8: ``float_to_ubyte``: ``f * (255/256) + 32768`` in float32,
  the low byte of the result (round to nearest, ties as float addition
  rounds them), 0 for f <= 0 or NaN, 255 for f >= 1;
* blend terms ``src * Sfactor`` and ``dst * Dfactor`` each rounded to
  float32, then combined, then clamped to [0, 1].

softpipe keeps the colour buffer as *float* tiles between fragments and
draws (sp_tile_cache.c) and quantises only when a tile is written back.
The tile kernel (kernels/tile.py) mirrors that with a float32 shadow of the
colour buffer, valid tile by tile until a GL flush point (see
``texgl.pipeline.scene``).

These are the per-fragment functions; kernels/tile.py runs them in the
spec's order (4.1) over each tile's fragments.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .link import INTERNAL

# Mode numbers as in texgl.pipeline.modes / fragment_ops (kernels may not
# import enums; these mirror CompareFunc, BlendFactor, BlendEquation and
# StencilOp and are checked against them by the tests).
_NEVER, _LESS, _EQUAL, _LEQUAL, _GREATER, _NOTEQUAL, _GEQUAL, _ALWAYS = range(8)

_ZERO = 0
_ONE = 1
_SRC_COLOR = 2
_ONE_MINUS_SRC_COLOR = 3
_DST_COLOR = 4
_ONE_MINUS_DST_COLOR = 5
_SRC_ALPHA = 6
_ONE_MINUS_SRC_ALPHA = 7
_DST_ALPHA = 8
_ONE_MINUS_DST_ALPHA = 9
_CONSTANT_COLOR = 10
_ONE_MINUS_CONSTANT_COLOR = 11
_CONSTANT_ALPHA = 12
_ONE_MINUS_CONSTANT_ALPHA = 13
_SRC_ALPHA_SATURATE = 14

_EQ_ADD, _EQ_SUBTRACT, _EQ_REVERSE_SUBTRACT, _EQ_MIN, _EQ_MAX = range(5)

_S_KEEP, _S_ZERO, _S_REPLACE, _S_INCR, _S_DECR, _S_INVERT, _S_INCR_WRAP, _S_DECR_WRAP = range(8)

_F0 = np.float32(0.0)
_F1 = np.float32(1.0)
_INV255 = np.float32(1.0 / 255.0)      # C's (1.0f / 255.0f)
_SCALE_255_256 = np.float32(255.0 / 256.0)
_MAGIC = np.float32(32768.0)
_F256 = np.float32(256.0)
_DEPTH_SCALE = np.float32(16777215.0)  # (float)((1 << 24) - 1)


@njit(cache=True, error_model="numpy")
def float_to_ubyte(f):
    """softpipe's float -> unorm8 (util/u_math.h float_to_ubyte), in float32.

    softpipe returns 0 for f <= 0 or NaN, 255 for f >= 1, else the low byte
    of ``f * (255/256) + 32768`` (a multiple of 1/256).  Clamping first
    gives the same results without branches: 1 * (255/256) + 32768 has low
    byte 255.
    """
    v = f if f > _F0 else _F0  # NaN -> 0
    v = v if v < _F1 else _F1
    t = np.float32(np.float32(v * _SCALE_255_256) + _MAGIC)
    return np.uint32(np.int32(np.float32(t - _MAGIC) * _F256))


@njit(cache=True, error_model="numpy")
def ubyte_to_float(u):
    """softpipe's unorm8 -> float (util/u_math.h ubyte_to_float)."""
    return np.float32(np.float32(u) * _INV255)


@njit(cache=True, error_model="numpy")
def depth_to_uint24(z):
    """Fragment depth -> 24-bit value as sp_quad_depth_test.c convert_quad_depth.

    The depth is clamped to [0, 1] first (a no-op for rasterised fragments;
    guards the unsigned conversion), rounded to float32, scaled in float32
    and truncated.
    """
    zf = np.float32(z)
    if not (zf > _F0):
        zf = _F0
    elif zf > _F1:
        zf = _F1
    return np.uint32(np.float32(zf * _DEPTH_SCALE))


@njit(cache=True, error_model="numpy")
def depth_to_uint(z, bits):
    """Fragment depth -> the depth buffer's integer (convert_quad_depth): Z24 and
    Z16 scale the float32 depth in float32, Z32_UNORM in double; all truncate."""
    if bits == 24:
        return depth_to_uint24(z)
    zf = np.float32(z)
    if not (zf > _F0):
        zf = _F0
    elif zf > _F1:
        zf = _F1
    if bits == 16:
        return np.uint32(np.float32(zf * np.float32(65535.0)))
    return np.uint32(np.float64(zf) * 4294967295.0)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _compare(func, a, b):
    """``a FUNC b`` (fragment value on the left, as GL states the tests)."""
    if func == _LESS:
        return a < b
    if func == _EQUAL:
        return a == b
    if func == _LEQUAL:
        return a <= b
    if func == _GREATER:
        return a > b
    if func == _NOTEQUAL:
        return a != b
    if func == _GEQUAL:
        return a >= b
    if func == _ALWAYS:
        return True
    return False  # NEVER


@njit(cache=True, error_model="numpy", **INTERNAL)
def _stencil_op(op, s, ref, wmask):
    """Apply a stencil operation (spec 4.1.5) to value ``s``, honouring the write mask."""
    if op == _S_KEEP:
        return s
    if op == _S_ZERO:
        n = 0
    elif op == _S_REPLACE:
        n = ref
    elif op == _S_INCR:
        n = s + 1 if s < 255 else 255
    elif op == _S_DECR:
        n = s - 1 if s > 0 else 0
    elif op == _S_INVERT:
        n = (~s) & 0xFF
    elif op == _S_INCR_WRAP:
        n = (s + 1) & 0xFF
    elif op == _S_DECR_WRAP:
        n = (s - 1) & 0xFF
    else:
        n = s
    return (n & wmask) | (s & ~wmask & 0xFF)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _rgb_factor(f, sc, sa, dc, da, cc, ca):
    """RGB blend factor (spec 4.1.8, table 4.2) for one channel, float32."""
    if f == _ZERO:
        return _F0
    if f == _ONE:
        return _F1
    if f == _SRC_COLOR:
        return sc
    if f == _ONE_MINUS_SRC_COLOR:
        return np.float32(_F1 - sc)
    if f == _DST_COLOR:
        return dc
    if f == _ONE_MINUS_DST_COLOR:
        return np.float32(_F1 - dc)
    if f == _SRC_ALPHA:
        return sa
    if f == _ONE_MINUS_SRC_ALPHA:
        return np.float32(_F1 - sa)
    if f == _DST_ALPHA:
        return da
    if f == _ONE_MINUS_DST_ALPHA:
        return np.float32(_F1 - da)
    if f == _CONSTANT_COLOR:
        return cc
    if f == _ONE_MINUS_CONSTANT_COLOR:
        return np.float32(_F1 - cc)
    if f == _CONSTANT_ALPHA:
        return ca
    if f == _ONE_MINUS_CONSTANT_ALPHA:
        return np.float32(_F1 - ca)
    # SRC_ALPHA_SATURATE: min(As, 1 - Ad)
    t = np.float32(_F1 - da)
    return sa if sa < t else t


@njit(cache=True, error_model="numpy", **INTERNAL)
def _alpha_factor(f, sa, da, ca):
    """Alpha blend factor: the colour factors use the alpha of their source,
    and SRC_ALPHA_SATURATE is 1 (spec table 4.2; sp_quad_blend.c)."""
    if f == _ZERO:
        return _F0
    if f == _ONE or f == _SRC_ALPHA_SATURATE:
        return _F1
    if f == _SRC_COLOR or f == _SRC_ALPHA:
        return sa
    if f == _ONE_MINUS_SRC_COLOR or f == _ONE_MINUS_SRC_ALPHA:
        return np.float32(_F1 - sa)
    if f == _DST_COLOR or f == _DST_ALPHA:
        return da
    if f == _ONE_MINUS_DST_COLOR or f == _ONE_MINUS_DST_ALPHA:
        return np.float32(_F1 - da)
    if f == _CONSTANT_COLOR or f == _CONSTANT_ALPHA:
        return ca
    return np.float32(_F1 - ca)  # ONE_MINUS_CONSTANT_*


@njit(cache=True, error_model="numpy", **INTERNAL)
def _combine(eq, s, fs, d, fd):
    """Blend equation (spec 4.1.8); MIN and MAX ignore the factors."""
    if eq == _EQ_MIN:
        return s if s < d else d
    if eq == _EQ_MAX:
        return s if s > d else d
    st = np.float32(s * fs)
    dt = np.float32(d * fd)
    if eq == _EQ_SUBTRACT:
        return np.float32(st - dt)
    if eq == _EQ_REVERSE_SUBTRACT:
        return np.float32(dt - st)
    return np.float32(st + dt)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _clamp01(v):
    if v > _F1:
        return _F1
    if v >= _F0:
        return v
    return _F0  # negative or NaN


@njit(cache=True, error_model="numpy", **INTERNAL)
def _unpack(c, k):
    """Channel ``k`` of a packed little-endian RGBA8 word, as float (ubyte_to_float)."""
    return np.float32(np.float32((c >> np.uint32(8 * k)) & np.uint32(0xFF)) * _INV255)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _pack4(o0, o1, o2, o3):
    return (float_to_ubyte(o0) | (float_to_ubyte(o1) << np.uint32(8))
            | (float_to_ubyte(o2) << np.uint32(16)) | (float_to_ubyte(o3) << np.uint32(24)))


