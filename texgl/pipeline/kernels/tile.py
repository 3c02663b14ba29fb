"""The fused tile back end: every fragment of a tile, through every stage, in one pass.

At a flush point the deferred frame (``texgl.pipeline.scene``) hands over
its primitives, binned to 64x64 tiles in submission order.  Threads take
whole tiles (:func:`execute`); within a tile, each bin entry is a clear or
a primitive, run in order, so every pixel sees its fragments in the order
GL requires (spec 4.1) and the result does not depend on the number of
threads or on how tiles are shared out.

A primitive's covered pixels in the tile (softpipe's coverage rules, see
``kernels/raster.py``) are shaded in batches of up to ``BATCH`` fragments,
stage by stage over small per-lane buffers, in the spec's order:

1. coverage (3.3-3.5) and depth (plane 1 at the pixel centre);
2. stencil and depth tests (4.1.5-4.1.6) *before* texturing when no alpha
   test can discard a fragment later (texturing cannot change depth or
   stencil, so the result is the same; the fragments that fail are never
   textured);
3. perspective-correct varyings (3.5.1) and the per-quad texture-coordinate
   derivatives (3.8.8, softpipe's 2x2 quads);
4. texture sampling per unit (3.8.6-3.8.9, ``kernels/sample.py``) and the
   combiners (3.8.13, ``kernels/combine.py``);
5. colour sum (3.9) and fog (3.10);
6. alpha test, then stencil and depth when they could not go early
   (4.1.4-4.1.6), blending, colour mask and the write (4.1.7-4.2.2,
   ``kernels/fragment.py``).

The colour buffer keeps a float32 shadow (softpipe's float tile cache): a
tile's shadow is loaded from the 8-bit colours the first time the tile is
written or read after a GL flush point, and a full-tile clear sets it
directly.  Every write updates both.

Kernels see plain arrays only; record layouts are in ``kernels/layout.py``.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from .combine import (ROW_CONSTANT, ROW_PREVIOUS, ROW_PRIMARY, ROW_TEXTURE0, ROW_ZERO,
                      SRC_CONSTANT, SRC_PREVIOUS, SRC_PRIMARY, SRC_ROWS, SRC_TEXTURE,
                      SRC_TEXTURE0, combine_unit)
from .fragment import (_alpha_factor, _clamp01, _combine, _compare, _pack4, _rgb_factor,
                       _stencil_op, _unpack, depth_to_uint, float_to_ubyte)
from .layout import (C_COLOR, C_COLOR_WORD, C_DEPTH, C_DEPTH_VALUE, C_STENCIL_MASK,
                     C_STENCIL_VALUE, C_X0, C_X1, C_Y0, C_Y1, CLEAR, F_ALPHA_REF,
                     F_BLEND_COLOR, F_FOG, F_FOG_COLOR, F_UNIT0, FB_HAS_ALPHA, FRAGMENTS,
                     FU_BIAS, FU_BORDER, FU_ENV, FU_MAX_ANISO, FU_MAX_LOD, FU_MIN_LOD,
                     FU_RGB_SCALE, FU_ALPHA_SCALE, FU_STRIDE, FU_SWITCH, I_COUNT, I_FIRST,
                     I_PLANES, LINE, MAX_UNITS, POINT, S_ALPHA_FUNC, S_ALPHA_ON, S_BLEND_ON,
                     S_COLOR_MASK, S_COLOR_SUM, S_DEPTH_FUNC, S_DEPTH_MASK, S_DEPTH_ON,
                     S_DST_ALPHA, S_DST_RGB, S_EARLY, S_EQ_ALPHA, S_EQ_RGB, S_FLAT, S_FOG_MODE,
                     S_FOG_ON, S_K, S_NUNITS, S_SRC_ALPHA, S_SRC_RGB, S_STENCIL_FAIL,
                     S_STENCIL_FUNC, S_STENCIL_ON, S_STENCIL_REF, S_STENCIL_VMASK,
                     S_STENCIL_WMASK, S_STENCIL_ZFAIL, S_STENCIL_ZPASS, S_UNIT0, S_X0, S_X1,
                     S_Y0, S_Y1, TRIANGLE, U_ALPHA_FUNC, U_ALPHA_OP, U_ALPHA_SRC, U_ANISO,
                     U_COLUMN, U_MAG, U_MIN, U_ON, U_RGB_FUNC, U_RGB_OP, U_RGB_SRC, U_SINGLE,
                     U_SLOT, U_STRIDE, U_TARGET, U_WRAP_R, U_WRAP_S, U_WRAP_T)
from .raster import line_cover, point_cover, tri_cover
from .sample import EWA_LUT, LOG2_TABLE, SF_ROWS, SI_ROWS, TEX_1D, TEX_3D, TEX_CUBE, sample_unit

BATCH = 128

# framebuffer config (fb_t[5]): width, height, tile size, tiles across, tiles down, flags,
# depth bits
CFG_W = 0
CFG_H = 1
CFG_TILE = 2
CFG_NTX = 3
CFG_NTY = 4
CFG_FLAGS = 5
CFG_DEPTH_BITS = 6
N_CFG = 7

# Fog modes (texgl.pipeline.modes.FogMode)
_FOG_LINEAR = 0
_FOG_EXP = 1

# Column layout of the varyings (fragments.VaryingLayout)
_COL_COLOR = 0
_COL_SECONDARY = 4
_COL_FOG = 8

_F0 = np.float32(0.0)
_F1 = np.float32(1.0)
_INV255 = np.float32(1.0 / 255.0)


# --------------------------------------------------------------------------
# Per-lane scratch
# --------------------------------------------------------------------------

@njit(cache=True)
def _scratch(tile):
    """Buffers one lane reuses for every tile and batch."""
    cover = np.empty((3, tile * tile), np.int32)          # a primitive's pixels in a tile
    pos = np.empty((3, BATCH), np.int32)                   # batch x, y, fragment number
    zq = np.empty(BATCH, np.uint32)                        # batch 24-bit depth
    inv = np.empty(BATCH, np.float64)                      # 1 / w at the pixel centre
    src = np.zeros((SRC_ROWS, 4, BATCH), np.float32)       # combiner sources (kernels/combine.py)
    extra = np.empty((5, BATCH), np.float32)               # secondary colour 0:4, fog coordinate 4
    tc = np.empty((MAX_UNITS, 4, BATCH), np.float32)       # (s, t, r, q) per unit
    dv = np.zeros((MAX_UNITS, 6, BATCH), np.float32)       # derivatives per unit
    sf = np.empty((SF_ROWS, BATCH), np.float32)
    si = np.empty((SI_ROWS, BATCH), np.int64)
    vals = np.empty((4, 8, BATCH), np.float32)             # texel taps
    return cover, pos, zq, inv, src, extra, tc, dv, sf, si, vals


# --------------------------------------------------------------------------
# Clears (spec 4.2.3) and the float colour shadow
# --------------------------------------------------------------------------

@njit(cache=True)
def _load_shadow(color, colorf, x0, y0, x1, y1):
    """ubyte_to_float of a tile's 8-bit colours into the float shadow."""
    for y in range(y0, y1):
        for x in range(x0, x1):
            c = color[y, x]
            for k in range(4):
                colorf[y, x, k] = _unpack(c, k)


@njit(cache=True)
def _clear(ci, cf, color, colorf, depth, stencil, has_alpha, x0, y0, x1, y1):
    """One clear command over the part of its rectangle inside the tile."""
    cx0 = max(x0, ci[C_X0])
    cy0 = max(y0, ci[C_Y0])
    cx1 = min(x1, ci[C_X1])
    cy1 = min(y1, ci[C_Y1])
    if cx0 >= cx1 or cy0 >= cy1:
        return
    cmask = ci[C_COLOR]
    if cmask != 0:
        keep = np.uint32(0)
        for k in range(4):
            if not (cmask >> k) & 1:
                keep |= np.uint32(0xFF) << np.uint32(8 * k)
        word = np.uint32(ci[C_COLOR_WORD]) & ~keep
        v0, v1, v2, v3 = cf[0], cf[1], cf[2], cf[3]
        if not has_alpha:
            v3 = _F1
        for y in range(cy0, cy1):
            for x in range(cx0, cx1):
                color[y, x] = (color[y, x] & keep) | word
                # softpipe's tile holds the exact clear colour until flushed.
                if cmask & 1:
                    colorf[y, x, 0] = v0
                if cmask & 2:
                    colorf[y, x, 1] = v1
                if cmask & 4:
                    colorf[y, x, 2] = v2
                if cmask & 8:
                    colorf[y, x, 3] = v3
    if ci[C_DEPTH] != 0:
        dvalue = np.uint32(ci[C_DEPTH_VALUE])
        for y in range(cy0, cy1):
            for x in range(cx0, cx1):
                depth[y, x] = dvalue
    smask = ci[C_STENCIL_MASK]
    if smask != 0:
        sv = np.uint8(ci[C_STENCIL_VALUE] & smask)
        keep8 = np.uint8(~smask & 0xFF)
        for y in range(cy0, cy1):
            for x in range(cx0, cx1):
                stencil[y, x] = (stencil[y, x] & keep8) | sv


@njit(cache=True)
def _clear_covers_tile(ci, x0, y0, x1, y1):
    """A colour clear of all four channels over the whole tile sets its shadow outright."""
    return (ci[C_COLOR] == 15 and ci[C_X0] <= x0 and ci[C_Y0] <= y0
            and ci[C_X1] >= x1 and ci[C_Y1] >= y1)


# --------------------------------------------------------------------------
# Stencil and depth tests (spec 4.1.5, 4.1.6)
# --------------------------------------------------------------------------

@njit(cache=True, inline="always")
def _stencil_depth(si, px, py, zi, depth, stencil):
    """Stencil then depth test of one fragment, with their buffer updates; True if it passes."""
    stencil_on = si[S_STENCIL_ON] != 0
    sref = si[S_STENCIL_REF]
    swmask = si[S_STENCIL_WMASK]
    s = np.int64(0)
    if stencil_on:
        s = np.int64(stencil[py, px])
        svmask = si[S_STENCIL_VMASK]
        if not _compare(si[S_STENCIL_FUNC], sref & svmask, s & svmask):
            stencil[py, px] = np.uint8(_stencil_op(si[S_STENCIL_FAIL], s, sref, swmask))
            return False
    if si[S_DEPTH_ON] != 0:
        if not _compare(si[S_DEPTH_FUNC], zi, depth[py, px]):
            if stencil_on:
                stencil[py, px] = np.uint8(_stencil_op(si[S_STENCIL_ZFAIL], s, sref, swmask))
            return False
        if si[S_DEPTH_MASK] != 0:
            depth[py, px] = zi
    if stencil_on:
        # Depth passed, or there is no depth test: the zpass op applies.
        stencil[py, px] = np.uint8(_stencil_op(si[S_STENCIL_ZPASS], s, sref, swmask))
    return True


# --------------------------------------------------------------------------
# Blending, colour mask, write (spec 4.1.7-4.2.2)
# --------------------------------------------------------------------------

@njit(cache=True, inline="always")
def _write_color(si, sfl, px, py, r, g, b, a, color, colorf, has_alpha):
    """Blend fragment colour (r, g, b, a) (already clamped) into pixel (px, py)."""
    cmask = si[S_COLOR_MASK]
    if cmask == 0:
        return
    wmask = np.uint32(0)
    for k in range(4):
        if (cmask >> k) & 1:
            wmask |= np.uint32(0xFF) << np.uint32(8 * k)
    blend_on = si[S_BLEND_ON] != 0
    old = color[py, px]
    # Destination colour: the float shadow (softpipe's float tile).
    d0 = colorf[py, px, 0]
    d1 = colorf[py, px, 1]
    d2 = colorf[py, px, 2]
    d3 = colorf[py, px, 3]
    if blend_on:
        cr = sfl[F_BLEND_COLOR]
        cg = sfl[F_BLEND_COLOR + 1]
        cb = sfl[F_BLEND_COLOR + 2]
        ca = sfl[F_BLEND_COLOR + 3]
        src_rgb = si[S_SRC_RGB]
        dst_rgb = si[S_DST_RGB]
        eq_rgb = si[S_EQ_RGB]
        o0 = _clamp01(_combine(eq_rgb, r, _rgb_factor(src_rgb, r, a, d0, d3, cr, ca),
                               d0, _rgb_factor(dst_rgb, r, a, d0, d3, cr, ca)))
        o1 = _clamp01(_combine(eq_rgb, g, _rgb_factor(src_rgb, g, a, d1, d3, cg, ca),
                               d1, _rgb_factor(dst_rgb, g, a, d1, d3, cg, ca)))
        o2 = _clamp01(_combine(eq_rgb, b, _rgb_factor(src_rgb, b, a, d2, d3, cb, ca),
                               d2, _rgb_factor(dst_rgb, b, a, d2, d3, cb, ca)))
        o3 = _clamp01(_combine(si[S_EQ_ALPHA], a, _alpha_factor(si[S_SRC_ALPHA], a, d3, ca),
                               d3, _alpha_factor(si[S_DST_ALPHA], a, d3, ca)))
    else:
        o0 = r
        o1 = g
        o2 = b
        o3 = a
    if not has_alpha:
        o3 = _F1                     # no alpha bits: alpha reads back as 1
    # Dithering (spec 4.1.9): softpipe does not dither; neither do we.
    # Colour mask (spec 4.2.2), per channel: masked channels keep dst.
    if not cmask & 1:
        o0 = d0
    if not cmask & 2:
        o1 = d1
    if not cmask & 4:
        o2 = d2
    if not cmask & 8:
        o3 = d3
    color[py, px] = (_pack4(o0, o1, o2, o3) & wmask) | (old & ~wmask)
    colorf[py, px, 0] = o0
    colorf[py, px, 1] = o1
    colorf[py, px, 2] = o2
    colorf[py, px, 3] = o3


# --------------------------------------------------------------------------
# Varyings and derivatives (spec 3.5.1, 3.8.8)
# --------------------------------------------------------------------------

@njit(cache=True, inline="always")
def _ev(planes, o, j, x, y):
    """Plane j of a primitive whose planes start at ``o``: c0 + c1 x + c2 y."""
    b = o + 3 * j
    return planes[b] + planes[b + 1] * x + planes[b + 2] * y


@njit(cache=True, inline="always")
def _varying(planes, o, flat, c, x, y, inv):
    """Column c at the pixel: plane 2 + c over plane 0, or its flat value."""
    if (flat >> c) & 1:
        return np.float32(planes[o + 3 * (2 + c)])
    return np.float32(_ev(planes, o, 2 + c, x, y) * inv)


@njit(cache=True, inline="always")
def _corner(planes, o, flat, c, x, y, iw):
    if (flat >> c) & 1:
        return planes[o + 3 * (2 + c)]
    return _ev(planes, o, 2 + c, x, y) * iw


@njit(cache=True)
def _quad_derivs(planes, o, flat, c0, bx, by, dv, u, i):
    """Derivatives of (s/q, t/q, r/q) for columns c0..c0+3 from the quad whose
    bottom-left pixel centre is (bx, by): d/dx = bottom-right - bottom-left,
    d/dy = top-left - bottom-left (y up), covered or not (softpipe
    compute_gradient_*)."""
    ibl = 1.0 / _ev(planes, o, 0, bx, by)
    ibr = 1.0 / _ev(planes, o, 0, bx + 1.0, by)
    itl = 1.0 / _ev(planes, o, 0, bx, by + 1.0)
    cq = c0 + 3
    qbl = _corner(planes, o, flat, cq, bx, by, ibl)
    qbr = _corner(planes, o, flat, cq, bx + 1.0, by, ibr)
    qtl = _corner(planes, o, flat, cq, bx, by + 1.0, itl)
    for j in range(3):
        c = c0 + j
        vbl = _corner(planes, o, flat, c, bx, by, ibl)
        vbr = _corner(planes, o, flat, c, bx + 1.0, by, ibr)
        vtl = _corner(planes, o, flat, c, bx, by + 1.0, itl)
        sbl = vbl / qbl
        dv[u, j, i] = vbr / qbr - sbl
        dv[u, 3 + j, i] = vtl / qtl - sbl


# --------------------------------------------------------------------------
# One batch of fragments of one primitive
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def _shade_batch(kind, o, si, sfl, m, pos, zq, planes, frag_z, frag_rgba, tex,
                 color, colorf, depth, stencil, hs, has_alpha, dbits, inv, src, extra, tc, dv, sf,
                 sv, vals):
    """Shade fragments 0..m-1 of one primitive (positions ``pos``) and write them.

    ``o`` is the offset of the primitive's planes.  Explicit fragments
    (FRAGMENTS: pixel rectangles) carry their depth and colour per fragment
    (fragment number in ``pos[2]``) and take every other varying from their
    flat planes.
    """
    fragments = kind == FRAGMENTS
    if fragments:
        flat = np.int64(-1)              # every column constant
    elif kind == POINT:
        flat = np.int64(0)               # softpipe evaluates a point's planes
    else:
        flat = si[S_FLAT]
    depth_on = si[S_DEPTH_ON] != 0
    tests = depth_on or si[S_STENCIL_ON] != 0
    # Depth at the pixel centre (plane 1; spec 3.5.1: screen-linear).
    if depth_on:
        for i in range(m):
            if fragments:
                zq[i] = depth_to_uint(frag_z[pos[2, i]], dbits)
            else:
                zq[i] = depth_to_uint(_ev(planes, o, 1, pos[0, i] + 0.5, pos[1, i] + 0.5), dbits)
    early = si[S_EARLY] != 0
    if early and tests:
        n = 0
        for i in range(m):
            if _stencil_depth(si, pos[0, i], pos[1, i], zq[i], depth, stencil):
                pos[0, n] = pos[0, i]
                pos[1, n] = pos[1, i]
                pos[2, n] = pos[2, i]
                zq[n] = zq[i]
                n += 1
        m = n
        if m == 0:
            return
    # Varyings (spec 3.5.1): column c is plane 2 + c over plane 0 (1/w).
    for i in range(m):
        cx = pos[0, i] + 0.5
        cy = pos[1, i] + 0.5
        if fragments:
            inv[i] = 1.0
            f = pos[2, i]
            for c in range(4):
                src[ROW_PRIMARY, c, i] = frag_rgba[f, c]
                src[ROW_PREVIOUS, c, i] = frag_rgba[f, c]
            continue
        iw = 1.0 / _ev(planes, o, 0, cx, cy)
        inv[i] = iw
        for c in range(4):
            v = _varying(planes, o, flat, _COL_COLOR + c, cx, cy, iw)
            src[ROW_PRIMARY, c, i] = v
            src[ROW_PREVIOUS, c, i] = v
    nunits = si[S_NUNITS]
    color_sum = si[S_COLOR_SUM] != 0
    fog_on = si[S_FOG_ON] != 0
    if color_sum or fog_on or nunits > 0:
        for i in range(m):
            cx = pos[0, i] + 0.5
            cy = pos[1, i] + 0.5
            iw = inv[i]
            if color_sum:
                for c in range(4):
                    extra[c, i] = _varying(planes, o, flat, _COL_SECONDARY + c, cx, cy, iw)
            if fog_on:
                extra[4, i] = _varying(planes, o, flat, _COL_FOG, cx, cy, iw)
            for u in range(nunits):
                ub = S_UNIT0 + u * U_STRIDE
                if si[ub + U_ON] != 0:
                    col0 = si[ub + U_COLUMN]
                    for c in range(4):
                        tc[u, c, i] = _varying(planes, o, flat, col0 + c, cx, cy, iw)
    # Texture-coordinate derivatives per 2x2 quad, for units that need a level of detail.
    for u in range(nunits):
        ub = S_UNIT0 + u * U_STRIDE
        if si[ub + U_ON] == 0 or si[ub + U_SINGLE] != 0:
            continue
        if fragments:
            # A pixel rectangle has constant coordinates: lambda is -inf
            # (magnification, spec 3.8.8).
            for c in range(6):
                for i in range(m):
                    dv[u, c, i] = _F0
            continue
        c0 = si[ub + U_COLUMN]
        last_bx = -1.0
        last_by = -1.0
        for i in range(m):
            px = pos[0, i]
            ysp = hs - 1 - pos[1, i]
            bx = (px - (px & 1)) + 0.5
            by = (hs - 2 - (ysp - (ysp & 1))) + 0.5
            if bx == last_bx and by == last_by:
                for c in range(6):
                    dv[u, c, i] = dv[u, c, i - 1]
                continue
            _quad_derivs(planes, o, flat, c0, bx, by, dv, u, i)
            last_bx = bx
            last_by = by
    # Texturing (spec 3.8): every unit's texel first (TEXTUREn may name any
    # unit), then the combiners in unit order.
    for u in range(nunits):
        ub = S_UNIT0 + u * U_STRIDE
        if si[ub + U_ON] == 0:
            continue
        fb = F_UNIT0 + u * FU_STRIDE
        sample_unit(tex[si[ub + U_SLOT]], si[ub + U_TARGET], si[ub + U_MIN], si[ub + U_MAG],
                    si[ub + U_WRAP_S], si[ub + U_WRAP_T], si[ub + U_WRAP_R],
                    si[ub + U_ANISO] != 0, si[ub + U_SINGLE] != 0,
                    sfl[fb + FU_BORDER:fb + FU_BORDER + 4], sfl[fb + FU_MIN_LOD],
                    sfl[fb + FU_MAX_LOD], sfl[fb + FU_BIAS], sfl[fb + FU_SWITCH],
                    sfl[fb + FU_MAX_ANISO], m, tc[u, 0], tc[u, 1], tc[u, 2], tc[u, 3], dv[u],
                    src[ROW_TEXTURE0 + u], sf, sv, vals, LOG2_TABLE, EWA_LUT)
    for u in range(nunits):
        if si[S_UNIT0 + u * U_STRIDE + U_ON] != 0:
            _combine_unit(si, sfl, u, nunits, m, src)
    col = src[ROW_PREVIOUS]
    if color_sum:
        # Colour sum (spec 3.9): primary + secondary RGB, capped at 1; alpha unchanged.
        for c in range(3):
            for i in range(m):
                v = col[c, i] + extra[c, i]
                if v > _F1:
                    v = _F1
                col[c, i] = v
    if fog_on:
        _fog(si[S_FOG_MODE], sfl, m, extra[4], col)
    # Alpha test (spec 4.1.4), the tests that could not run early, then the write.
    alpha_on = si[S_ALPHA_ON] != 0
    alpha_func = si[S_ALPHA_FUNC]
    alpha_ref = sfl[F_ALPHA_REF]
    late = tests and not early
    for i in range(m):
        a = _clamp01(col[3, i])
        if alpha_on and not _compare(alpha_func, a, alpha_ref):
            continue
        px = pos[0, i]
        py = pos[1, i]
        if late and not _stencil_depth(si, px, py, zq[i], depth, stencil):
            continue
        _write_color(si, sfl, px, py, _clamp01(col[0, i]), _clamp01(col[1, i]),
                     _clamp01(col[2, i]), a, color, colorf, has_alpha)


@njit(cache=True, error_model="numpy")
def _combine_unit(si, sfl, u, nunits, m, src):
    """Resolve unit u's six argument sources to rows of ``src``, then combine (3.8.13)."""
    ub = S_UNIT0 + u * U_STRIDE
    fb = F_UNIT0 + u * FU_STRIDE
    rows = np.empty(6, np.int64)
    constant = False
    for j in range(6):
        code = si[ub + U_RGB_SRC + j] if j < 3 else si[ub + U_ALPHA_SRC + j - 3]
        if code == SRC_PREVIOUS:
            row = ROW_PREVIOUS
        elif code == SRC_PRIMARY:
            row = ROW_PRIMARY
        elif code == SRC_CONSTANT:
            row = ROW_CONSTANT
            constant = True
        else:
            n_unit = u if code == SRC_TEXTURE else code - SRC_TEXTURE0
            row = ROW_ZERO       # a unit without texels reads (0, 0, 0, 0), as Mesa
            if n_unit < nunits and si[S_UNIT0 + n_unit * U_STRIDE + U_ON] != 0:
                row = ROW_TEXTURE0 + n_unit
        rows[j] = row
    if constant:
        for c in range(4):
            e = sfl[fb + FU_ENV + c]
            for i in range(m):
                src[ROW_CONSTANT, c, i] = e
    combine_unit(m, si[ub + U_RGB_FUNC], si[ub + U_ALPHA_FUNC],
                 si[ub + U_RGB_OP:ub + U_RGB_OP + 3], si[ub + U_ALPHA_OP:ub + U_ALPHA_OP + 3],
                 rows[0:3], rows[3:6], sfl[fb + FU_RGB_SCALE], sfl[fb + FU_ALPHA_SCALE], src)


@njit(cache=True, error_model="numpy")
def _fog(mode, sfl, m, fogc, col):
    """Fog (spec 3.10) with Mesa's optimised constants (see pipeline/fog.py)."""
    p0 = sfl[F_FOG]
    p1 = sfl[F_FOG + 1]
    p2 = sfl[F_FOG + 2]
    p3 = sfl[F_FOG + 3]
    for i in range(m):
        c = fogc[i]
        if mode == _FOG_LINEAR:
            f = c * p0 + p1
        elif mode == _FOG_EXP:
            f = np.exp2(-(c * p2))
        else:
            t = c * p3
            f = np.exp2(-(t * t))
        # Saturate; NaN becomes 0 as a GPU saturate does.
        if f >= _F0:
            if f > _F1:
                f = _F1
        else:
            f = _F0
        g = _F1 - f
        for k in range(3):
            col[k, i] = col[k, i] * f + sfl[F_FOG_COLOR + k] * g


# --------------------------------------------------------------------------
# One tile, and the lanes that share the tiles out
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def _cover(kind, g, hs, bx0, by0, bx1, by1, cover):
    """The primitive's pixels inside the bounds, in ``cover``; returns their count."""
    if kind == TRIANGLE:
        return tri_cover(g, hs, bx0, by0, bx1, by1, cover, 0)
    if kind == LINE:
        return line_cover(g, hs, bx0, by0, bx1, by1, cover, 0)
    return point_cover(g, hs, bx0, by0, bx1, by1, cover, 0)


@njit(cache=True, error_model="numpy")
def _next_fragments(frag_xy, f, end, bx0, by0, bx1, by1, pos):
    """Explicit fragments f.. inside the bounds into ``pos`` (at most BATCH);
    returns (count, where the next call starts)."""
    m = 0
    while f < end and m < BATCH:
        x = frag_xy[f, 0]
        y = frag_xy[f, 1]
        if x >= bx0 and x < bx1 and y >= by0 and y < by1:
            pos[0, m] = x
            pos[1, m] = y
            pos[2, m] = f
            m += 1
        f += 1
    return m, f


@njit(cache=True, error_model="numpy")
def run_tile(t, scene_t, state_t, fb_t, tex, scratch):
    """Run tile ``t``'s bin in order: clears and primitives."""
    (bin_start, bin_items, prim_kind, prim_state, prim_geom, prim_info, planes,
     frag_xy, frag_z, frag_rgba, clear_i, clear_f) = scene_t
    state_i, state_f = state_t
    color, colorf, depth, stencil, shadow_ok, cfg = fb_t
    cover, pos, zq, inv, src, extra, tc, dv, sf, sv, vals = scratch
    width = cfg[CFG_W]
    hs = cfg[CFG_H]
    tsize = cfg[CFG_TILE]
    has_alpha = (cfg[CFG_FLAGS] & FB_HAS_ALPHA) != 0
    dbits = cfg[CFG_DEPTH_BITS]
    tx = t % cfg[CFG_NTX]
    ty = t // cfg[CFG_NTX]
    # The tile in texgl's y-up frame; tiles are counted from the top row down
    # (softpipe's frame), so quads never straddle a tile edge.
    x0 = tx * tsize
    x1 = min(x0 + tsize, width)
    y1 = hs - ty * tsize
    y0 = max(y1 - tsize, 0)
    for item in range(bin_start[t], bin_start[t + 1]):
        p = bin_items[item]
        kind = prim_kind[p]
        if kind == CLEAR:
            ci = clear_i[prim_info[p, I_PLANES]]
            if shadow_ok[t] == 0 and ci[C_COLOR] != 0:
                if _clear_covers_tile(ci, x0, y0, x1, y1):
                    shadow_ok[t] = 1
                else:
                    _load_shadow(color, colorf, x0, y0, x1, y1)
                    shadow_ok[t] = 1
            _clear(ci, clear_f[prim_info[p, I_PLANES]], color, colorf, depth, stencil,
                   has_alpha, x0, y0, x1, y1)
            continue
        si = state_i[prim_state[p]]
        bx0 = max(x0, si[S_X0])
        by0 = max(y0, si[S_Y0])
        bx1 = min(x1, si[S_X1])
        by1 = min(y1, si[S_Y1])
        if bx0 >= bx1 or by0 >= by1:
            continue
        if shadow_ok[t] == 0:
            _load_shadow(color, colorf, x0, y0, x1, y1)
            shadow_ok[t] = 1
        sfl = state_f[prim_state[p]]
        o = prim_info[p, I_PLANES]
        if kind == FRAGMENTS:
            # Explicit fragments may repeat a pixel: batches keep their order.
            f = prim_info[p, I_FIRST]
            end = f + prim_info[p, I_COUNT]
            while f < end:
                m, f = _next_fragments(frag_xy, f, end, bx0, by0, bx1, by1, pos)
                if m:
                    _shade_batch(kind, o, si, sfl, m, pos, zq, planes, frag_z, frag_rgba, tex,
                                 color, colorf, depth, stencil, hs, has_alpha, dbits, inv, src, extra,
                                 tc, dv, sf, sv, vals)
            continue
        n = _cover(kind, prim_geom[p], hs, bx0, by0, bx1, by1, cover)
        for b0 in range(0, n, BATCH):
            m = min(BATCH, n - b0)
            for i in range(m):
                pos[0, i] = cover[0, b0 + i]
                pos[1, i] = cover[1, b0 + i]
                pos[2, i] = cover[2, b0 + i]
            _shade_batch(kind, o, si, sfl, m, pos, zq, planes, frag_z, frag_rgba, tex,
                         color, colorf, depth, stencil, hs, has_alpha, dbits, inv, src, extra, tc,
                         dv, sf, sv, vals)


@njit(cache=True, error_model="numpy")
def _run_lane(lane, lane_start, lane_tiles, scene_t, state_t, fb_t, tex):
    scratch = _scratch(fb_t[5][CFG_TILE])
    for j in range(lane_start[lane], lane_start[lane + 1]):
        run_tile(lane_tiles[j], scene_t, state_t, fb_t, tex, scratch)


@njit(cache=True, parallel=True)
def execute_parallel(lane_start, lane_tiles, scene_t, state_t, fb_t, tex):
    """Run the scene's tiles, lane ``l`` taking ``lane_tiles[lane_start[l]:lane_start[l+1]]``."""
    for lane in prange(lane_start.shape[0] - 1):
        _run_lane(lane, lane_start, lane_tiles, scene_t, state_t, fb_t, tex)


@njit(cache=True)
def execute_serial(lane_start, lane_tiles, scene_t, state_t, fb_t, tex):
    """execute_parallel on the calling thread (small scenes: no thread wake-up)."""
    for lane in range(lane_start.shape[0] - 1):
        _run_lane(lane, lane_start, lane_tiles, scene_t, state_t, fb_t, tex)


# --------------------------------------------------------------------------
# The same coverage and varyings over a stream (rasterize.py's stage API)
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def stream_fragments(kinds, geoms, infos, n, planes, k, flat_mask, groups, bx0, by0, bx1, by1,
                     hs):
    """Every fragment of primitives 0..n-1 inside the bounds, in primitive order.

    Returns x, y (int32), z (float64), varyings (float32 (m, k)) and the
    derivatives of the texture-coordinate groups starting at ``groups``
    (float32 (m, g, 6)), computed exactly as the tile kernel computes them.
    """
    cover = np.empty((3, max((bx1 - bx0) * (by1 - by0), 1)), np.int32)
    total = 0
    for p in range(n):
        total += _cover(kinds[p], geoms[p], hs, bx0, by0, bx1, by1, cover)
    g = groups.shape[0]
    xs = np.empty(total, np.int32)
    ys = np.empty(total, np.int32)
    z = np.empty(total, np.float64)
    out = np.empty((total, k), np.float32)
    derivs = np.zeros((total, g, 6), np.float32)
    dv = np.zeros((max(g, 1), 6, 1), np.float32)
    f = 0
    for p in range(n):
        c = _cover(kinds[p], geoms[p], hs, bx0, by0, bx1, by1, cover)
        o = infos[p, I_PLANES]
        flat = np.int64(0) if kinds[p] == POINT else flat_mask
        for j in range(c):
            px = cover[0, j]
            py = cover[1, j]
            cx = px + 0.5
            cy = py + 0.5
            iw = 1.0 / _ev(planes, o, 0, cx, cy)
            xs[f] = px
            ys[f] = py
            z[f] = _ev(planes, o, 1, cx, cy)
            for col in range(k):
                out[f, col] = _varying(planes, o, flat, col, cx, cy, iw)
            ysp = hs - 1 - py
            bx = (px - (px & 1)) + 0.5
            by = (hs - 2 - (ysp - (ysp & 1))) + 0.5
            for gi in range(g):
                _quad_derivs(planes, o, flat, groups[gi], bx, by, dv, gi, 0)
                for e in range(6):
                    derivs[f, gi, e] = dv[gi, e, 0]
            f += 1
    return xs, ys, z, out, derivs
