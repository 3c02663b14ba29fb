"""Procedural textures evaluated per fragment (a texgl extension, GL_TEXGL_procedural_texture).

A unit whose texture is a procedural function computes its texel from the
fragment's (s/q, t/q, r/q) with the pattern kernels of :mod:`.noise`,
instead of fetching it from an image.  The value then enters the texture
environment like any texel.

Per fragment, in this order:

1. **Coordinates.** (s, t, r) / q, as the image sampler divides (1D: t = r = 0,
   2D: r = 0).  The wrap mode of each axis maps them into the function's
   unit cube as it would map them into an image: REPEAT takes the fraction,
   MIRRORED_REPEAT mirrors every other period, CLAMP and CLAMP_TO_EDGE
   clamp to [0, 1], CLAMP_TO_BORDER gives the border colour outside [0, 1].
2. **Band limit.** With a mipmap minification filter the footprint of the
   fragment's 2x2 quad is the box ``w = |d/dx| + |d/dy|`` per axis (the
   derivatives the LOD computation uses, spec 3.8.8), scaled by 2^bias (the
   texture object's plus the unit's LOD bias, as lambda + bias would scale
   the footprint).  The patterns drop noise octaves above that frequency
   and box filter their edges (docs/procedural_and_bump.md).  NEAREST or
   LINEAR minification evaluates the exact function at the point, which
   aliases as an unmipmapped image does.
3. **Value.** Signed patterns (noise, fbm) are mapped by 0.5 + 0.5 v, then
   clamped to [0, 1].
4. **Colour map.** Piecewise linear between the stops (NumPy's interp rule:
   constant beyond the first and last stop), giving 1..4 channels that
   expand like a LUMINANCE, LUMINANCE_ALPHA, RGB or RGBA image (spec table 3.15).

Everything is float64 up to the store of the float32 texel.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, types

from .layout import (PB_CHANNELS, PB_KIND, PB_NSTOPS, PB_PARAMS, PB_PERM, PB_SIGNED, PB_STOPS)
from .link import INTERNAL, KernelSignature
from .noise import N_PARAMS, evaluate

# Wrap codes (texgl.pipeline.modes.Wrap), as kernels/sample.py mirrors them.
_REPEAT = 0
_CLAMP = 1
_CLAMP_TO_EDGE = 2
_CLAMP_TO_BORDER = 3
_MIRRORED_REPEAT = 4


def _a(dtype, ndim):
    return types.Array(dtype, ndim, "C")


#: :func:`procedural_unit`'s argument types; shaders call it through its address.
PROCEDURAL_UNIT = KernelSignature("procedural textures", types.none(
    _a(types.uint32, 1), types.int64, types.int64, types.int64, types.int64, types.boolean,
    types.float32, _a(types.float32, 1), types.int64, _a(types.float32, 1),
    _a(types.float32, 1), _a(types.float32, 1), _a(types.float32, 1), _a(types.float32, 2),
    _a(types.float32, 2)))


@njit(cache=True, error_model="numpy", **INTERNAL)
def _wrap(mode, u):
    """(coordinate in the unit interval, inside) for wrap ``mode`` (see the module notes)."""
    if mode == _REPEAT:
        return u - math.floor(u), True
    if mode == _MIRRORED_REPEAT:
        f = u - 2.0 * math.floor(0.5 * u)          # [0, 2)
        return (2.0 - f if f > 1.0 else f), True
    if mode == _CLAMP_TO_BORDER:
        return u, 0.0 <= u <= 1.0
    return min(max(u, 0.0), 1.0), True


@njit(cache=True, error_model="numpy", **INTERNAL)
def _colormap(v, pos, cols, n, c):
    """Channel ``c`` of the colour map at value ``v`` (np.interp's rule)."""
    if v <= pos[0]:
        return cols[0, c]
    for j in range(n - 1):
        p1 = pos[j + 1]
        if v <= p1:
            p0 = pos[j]
            if p1 == p0:
                return cols[j + 1, c]
            a = (v - p0) / (p1 - p0)
            return cols[j, c] + a * (cols[j + 1, c] - cols[j, c])
    return cols[n - 1, c]


@njit(cache=True, error_model="numpy")
def procedural_unit(blob, dims, ws, wt, wr, filtered, fbias, border, m, s_in, t_in, r_in, q_in,
                    dv, out):
    """Evaluate a procedural texture at fragments 0..m-1 (see the module notes).

    ``blob`` is the texture's procedural blob (kernels/layout.py PB_*), ``dims``
    1, 2 or 3, ``ws``..``wr`` the wrap modes, ``filtered`` whether to band
    limit by the derivatives ``dv`` (float32 (6, B): d(s/q)/dx, d(t/q)/dx,
    d(r/q)/dx, then d/dy), ``fbias`` the LOD bias, ``border`` the border
    colour (4,).  Writes RGBA into ``out`` float32 (4, B).
    """
    kind = np.int64(blob[PB_KIND])
    signed = blob[PB_SIGNED] != 0
    nstops = np.int64(blob[PB_NSTOPS])
    channels = np.int64(blob[PB_CHANNELS])
    o = np.int64(blob[PB_PARAMS])
    params = blob[o:o + 2 * N_PARAMS].view(np.float64)
    o = np.int64(blob[PB_PERM])
    perm = blob[o:o + 512].view(np.int32)
    o = np.int64(blob[PB_STOPS])
    stops = blob[o:o + 2 * 5 * max(nstops, 1)].view(np.float64)
    pos = stops[:max(nstops, 1)]
    cols = stops[max(nstops, 1):].reshape((max(nstops, 1), 4))
    scale = 2.0 ** np.float64(fbias)
    col = np.zeros(4, np.float64)
    for i in range(m):
        iq = np.float32(1.0) / q_in[i]
        x, inx = _wrap(ws, np.float64(s_in[i] * iq))
        y, iny = (_wrap(wt, np.float64(t_in[i] * iq)) if dims >= 2 else (0.0, True))
        z, inz = (_wrap(wr, np.float64(r_in[i] * iq)) if dims == 3 else (0.0, True))
        if not (inx and iny and inz):
            for c in range(4):
                out[c, i] = border[c]
            continue
        wx = 0.0
        wy = 0.0
        wz = 0.0
        if filtered:
            wx = (abs(np.float64(dv[0, i])) + abs(np.float64(dv[3, i]))) * scale
            if dims >= 2:
                wy = (abs(np.float64(dv[1, i])) + abs(np.float64(dv[4, i]))) * scale
            if dims == 3:
                wz = (abs(np.float64(dv[2, i])) + abs(np.float64(dv[5, i]))) * scale
        v = evaluate(kind, x, y, z, wx, wy, wz, perm, params)
        if signed:
            v = 0.5 + 0.5 * v
        v = min(max(v, 0.0), 1.0)
        if nstops == 0:
            for c in range(channels):
                col[c] = v
        else:
            for c in range(channels):
                col[c] = _colormap(v, pos, cols, nstops, c)
        # Expand like an image of the colour map's base format (spec table 3.15).
        if channels == 1:
            lum = np.float32(col[0])
            out[0, i] = lum
            out[1, i] = lum
            out[2, i] = lum
            out[3, i] = np.float32(1.0)
        elif channels == 2:
            lum = np.float32(col[0])
            out[0, i] = lum
            out[1, i] = lum
            out[2, i] = lum
            out[3, i] = np.float32(col[1])
        else:
            out[0, i] = np.float32(col[0])
            out[1, i] = np.float32(col[1])
            out[2, i] = np.float32(col[2])
            out[3, i] = np.float32(col[3]) if channels == 4 else np.float32(1.0)


def procedural_address() -> int:
    """The entry point of :func:`procedural_unit` (compiled on first use)."""
    return PROCEDURAL_UNIT.address(procedural_unit)
