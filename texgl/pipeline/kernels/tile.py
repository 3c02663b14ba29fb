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
from numba import njit, types

from .combine import (ROW_CONSTANT, ROW_PREVIOUS, ROW_PRIMARY, ROW_TEXTURE0, ROW_ZERO,
                      SRC_CONSTANT, SRC_PREVIOUS, SRC_PRIMARY, SRC_ROWS, SRC_TEXTURE,
                      SRC_TEXTURE0, combine_unit)
from .fragment import (_alpha_factor, _clamp01, _combine, _compare, _pack4, _rgb_factor,
                       _stencil_op, _unpack, depth_to_uint, float_to_ubyte)
from .layout import (C_COLOR, C_COLOR_WORD, C_DEPTH, C_DEPTH_VALUE, C_STENCIL_MASK,
                     C_STENCIL_VALUE, C_X0, C_X1, C_Y0, C_Y1, CLEAR, F_ALPHA_REF,
                     F_BLEND_COLOR, F_FOG, F_FOG_COLOR, F_UNIT0, FB_HAS_ALPHA, FB_SKIP_SHADOW,
                     FRAGMENTS,
                     FU_BIAS, FU_BORDER, FU_ENV, FU_MAX_ANISO, FU_MAX_LOD, FU_MIN_LOD,
                     FU_RGB_SCALE, FU_ALPHA_SCALE, FU_STRIDE, FU_SWITCH, I_COUNT, I_FIRST,
                     I_PLANES, LINE, MAX_UNITS, POINT, S_ALPHA_FUNC, S_ALPHA_ON, S_BLEND_ON,
                     S_COLOR_MASK, S_COLOR_SUM, S_DEPTH_FUNC, S_DEPTH_MASK, S_DEPTH_ON,
                     S_DST_ALPHA, S_DST_RGB, S_EARLY, S_EQ_ALPHA, S_EQ_RGB, S_FLAT, S_FOG_MODE,
                     S_FOG_ON, S_K, S_NUNITS, S_SRC_ALPHA, S_SRC_RGB, S_STENCIL_FAIL,
                     S_STENCIL_FUNC, S_STENCIL_ON, S_STENCIL_REF, S_STENCIL_VMASK,
                     S_STENCIL_WMASK, S_STENCIL_ZFAIL, S_STENCIL_ZPASS, S_UNIT0, S_X0, S_X1,
                     S_Y0, S_Y1, S_QUERY, S_SKIP_SHADOW, S_SMOOTH, SMOOTH_POINTS, TRIANGLE, U_ALPHA_FUNC, U_ALPHA_OP, U_ALPHA_SRC, U_ANISO,
                     U_COLUMN, U_MAG, U_MIN, U_ON, U_RGB_FUNC, U_RGB_OP, U_RGB_SRC, U_SINGLE,
                     U_PROCEDURAL, U_DEPTH, U_COMPARE, S_LIGHTING, S_LOGIC_ON, S_LOGIC_OP, S_POLY_STIPPLE, S_STIPPLE_ROWS, S_LIGHT_COLUMN, S_NORMAL_MAP, U_SLOT, U_STRIDE, U_TARGET, U_WRAP_R, U_WRAP_S, U_WRAP_T)
from .raster import line_cover, point_cover, tri_cover
from .link import INTERNAL, KernelSignature
from .perpixel import LIGHT_FRAGMENTS, lighting_address
from .procedural import PROCEDURAL_UNIT, procedural_address
from .sample import (SAMPLE_UNIT, SF_ROWS, SI_ROWS, TEX_1D, TEX_3D, aniso_address,
                     levels_address, sample_unit)

BATCH = 256


def _a(dtype, ndim):
    return types.Array(dtype, ndim, "C")


#: A shader: one batch of fragments of one kind and state through texturing,
#: the combiners, colour sum, fog and the per-fragment operations
#: (:func:`_shade_batch`).  Called through its address (kernels/link.py).
SHADE = KernelSignature("shader", types.none(
    types.int64, _a(types.int64, 1), types.boolean, _a(types.int64, 1), _a(types.float32, 1),
    types.int64, _a(types.int32, 2), _a(types.uint32, 1), _a(types.float64, 1),
    _a(types.float64, 1), _a(types.float32, 2), types.ListType(_a(types.uint32, 1)),
    _a(types.uint32, 2), _a(types.float32, 3), _a(types.uint32, 2), _a(types.uint8, 2),
    types.int64, types.boolean, types.int64, _a(types.float64, 1), _a(types.float32, 3),
    _a(types.float32, 2), _a(types.float32, 3), _a(types.float32, 3), _a(types.float32, 2),
    _a(types.int64, 2), _a(types.float32, 3), _a(types.float64, 2), _a(types.uint8, 1),
    _a(types.float32, 3), _a(types.uint32, 1), _a(types.int64, 1), _a(types.int64, 1)))
_shade = SHADE.call
_sample = SAMPLE_UNIT.call
_procedural = PROCEDURAL_UNIT.call
_light = LIGHT_FRAGMENTS.call

#: The entry points shaders call, in ``links``.
LINK_SAMPLE = 0
LINK_LEVELS = 1
LINK_BLEND = 2
LINK_ANISO = 3
LINK_PROCEDURAL = 4
LINK_LIGHTING = 5
LINK_LINE_COVER = 6
LINK_POINT_COVER = 7
LINK_FOG = 8
LINK_SMOOTH = 9
LINK_DEPTH_TEXELS = 10
LINK_FRAGMENT_LIGHTING = 11
N_LINKS = 12

#: Line and point coverage, called through their addresses (linked when a
#: frame has lines or points: a frame of triangles never compiles them).
COVERAGE = KernelSignature.parse("line and point coverage", (
    "int64(float64[::1], int64, int64, int64, int64, int64, int32[:, ::1], int64)"))
_coverage = COVERAGE.call

#: Blending, called through its address (linked when a frame blends).
BLEND = KernelSignature("blending", types.none(
    _a(types.int64, 1), _a(types.float32, 1), types.int64, _a(types.int32, 2),
    _a(types.float32, 2), _a(types.uint8, 1), _a(types.uint32, 2), _a(types.float32, 3),
    types.boolean))
_blend = BLEND.call


def link_blending(out: np.ndarray) -> None:
    """Fill ``out[LINK_BLEND]``, compiling blending on first use."""
    out[LINK_BLEND] = BLEND.address(blend_batch)


def link_anisotropy(out: np.ndarray) -> None:
    """Fill ``out[LINK_ANISO]``, compiling anisotropic filtering on first use."""
    out[LINK_ANISO] = aniso_address()


def link_procedural(out: np.ndarray) -> None:
    """Fill ``out[LINK_PROCEDURAL]``, compiling procedural textures on first use."""
    out[LINK_PROCEDURAL] = procedural_address()


def link_lighting(out: np.ndarray) -> None:
    """Fill ``out[LINK_LIGHTING]`` and ``out[LINK_FRAGMENT_LIGHTING]``, compiling
    per-fragment lighting on first use."""
    out[LINK_LIGHTING] = lighting_address()
    out[LINK_FRAGMENT_LIGHTING] = FRAGMENT_LIGHTING.address(_fragment_lighting)


#: Fog, antialiasing coverage, depth textures and per-fragment lighting's
#: varyings, called through their addresses (linked when a frame uses them).
FOG = KernelSignature("fog", types.none(
    types.int64, _a(types.float32, 1), types.int64, _a(types.float32, 1), _a(types.float32, 2)))
SMOOTH = KernelSignature("antialiasing", types.none(
    types.int64, types.int64, _a(types.float64, 1), _a(types.int64, 1), types.int64,
    _a(types.float64, 2), _a(types.float64, 1), _a(types.float32, 1), _a(types.uint8, 1)))
DEPTH_TEXELS = KernelSignature("depth textures", types.none(
    types.int64, types.int64, types.int64, _a(types.float32, 1), _a(types.float32, 1),
    _a(types.float32, 2)))
FRAGMENT_LIGHTING = KernelSignature("per-fragment lighting varyings", types.none(
    _a(types.int64, 1), _a(types.float32, 1), types.int64, _a(types.int64, 1), types.boolean,
    types.int64, _a(types.float64, 1), _a(types.int32, 2), types.int64, _a(types.float64, 2),
    _a(types.float64, 1), types.int64, _a(types.float32, 3), _a(types.float32, 2),
    _a(types.float32, 3), _a(types.float32, 3), _a(types.int64, 1)))
_fogged = FOG.call
_smooth = SMOOTH.call
_depth = DEPTH_TEXELS.call
_lit = FRAGMENT_LIGHTING.call


def link_fog(out: np.ndarray) -> None:
    """Fill ``out[LINK_FOG]``, compiling fog on first use."""
    out[LINK_FOG] = FOG.address(_fog)


def link_smooth(out: np.ndarray) -> None:
    """Fill ``out[LINK_SMOOTH]``, compiling antialiasing coverage on first use."""
    out[LINK_SMOOTH] = SMOOTH.address(_smooth_coverage)


def link_depth_textures(out: np.ndarray) -> None:
    """Fill ``out[LINK_DEPTH_TEXELS]``, compiling depth textures on first use."""
    out[LINK_DEPTH_TEXELS] = DEPTH_TEXELS.address(_depth_texels)


def link_lines(out: np.ndarray) -> None:
    """Fill ``out[LINK_LINE_COVER]``, compiling line coverage on first use."""
    out[LINK_LINE_COVER] = COVERAGE.address(line_cover)


def link_points(out: np.ndarray) -> None:
    """Fill ``out[LINK_POINT_COVER]``, compiling point coverage on first use."""
    out[LINK_POINT_COVER] = COVERAGE.address(point_cover)


def link_texturing(out: np.ndarray) -> None:
    """Fill ``out`` (int64 (N_LINKS,)) with the entry points of texture sampling,
    compiling them on first use (a frame without textures never needs them)."""
    out[LINK_SAMPLE] = SAMPLE_UNIT.address(sample_unit)
    out[LINK_LEVELS] = levels_address()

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

@njit(cache=True, error_model="numpy", **INTERNAL)
def _scratch(tile):
    """Buffers one lane reuses for every tile and batch."""
    cover = np.empty((3, tile * tile), np.int32)          # a primitive's pixels in a tile
    pos = np.empty((3, BATCH), np.int32)                   # batch x, y, fragment number
    zq = np.empty(BATCH, np.uint32)                        # batch depth, quantised
    inv = np.empty(BATCH, np.float64)                      # 1 / w at the pixel centre
    src = np.zeros((SRC_ROWS, 4, BATCH), np.float32)       # combiner sources (kernels/combine.py)
    extra = np.empty((5, BATCH), np.float32)               # secondary colour 0:4, fog coordinate 4
    tc = np.empty((MAX_UNITS, 4, BATCH), np.float32)       # (s, t, r, q) per unit
    dv = np.zeros((MAX_UNITS, 6, BATCH), np.float32)       # derivatives per unit
    sf = np.empty((SF_ROWS, BATCH), np.float32)
    si = np.empty((SI_ROWS, BATCH), np.int64)
    vals = np.empty((4, 8, BATCH), np.float32)             # texel taps
    fxy = np.empty((2, BATCH), np.float64)                 # pixel centres
    alive = np.empty(BATCH, np.uint8)                      # fragments not yet discarded
    arg = np.empty((3, 4, BATCH), np.float32)              # combiner arguments
    po = np.empty(BATCH, np.int64)                         # each fragment's plane offset
    words = np.empty(BATCH, np.uint32)                     # packed colours to write
    return cover, pos, zq, inv, src, extra, tc, dv, sf, si, vals, fxy, alive, arg, po, words


# --------------------------------------------------------------------------
# Clears (spec 4.2.3) and the float colour shadow
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy", **INTERNAL)
def _load_shadow(color, colorf, x0, y0, x1, y1):
    """ubyte_to_float of a tile's 8-bit colours into the float shadow."""
    for y in range(y0, y1):
        for x in range(x0, x1):
            c = color[y, x]
            for k in range(4):
                colorf[y, x, k] = _unpack(c, k)


@njit(cache=True, error_model="numpy")
def _clear(ci, cf, color, colorf, depth, stencil, has_alpha, skip_shadow, x0, y0, x1, y1):
    """One clear command over the part of its rectangle inside the tile
    (``skip_shadow``: the colours only, not the float shadow)."""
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
        # softpipe's tile holds the exact clear colour until flushed.
        if skip_shadow:
            for y in range(cy0, cy1):
                for x in range(cx0, cx1):
                    color[y, x] = (color[y, x] & keep) | word
        elif cmask == 15:
            for y in range(cy0, cy1):
                for x in range(cx0, cx1):
                    color[y, x] = word
                    colorf[y, x, 0] = v0
                    colorf[y, x, 1] = v1
                    colorf[y, x, 2] = v2
                    colorf[y, x, 3] = v3
        else:
            for y in range(cy0, cy1):
                for x in range(cx0, cx1):
                    color[y, x] = (color[y, x] & keep) | word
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


@njit(cache=True, error_model="numpy", **INTERNAL)
def _clear_covers_tile(ci, x0, y0, x1, y1):
    """A colour clear of all four channels over the whole tile sets its shadow outright."""
    return (ci[C_COLOR] == 15 and ci[C_X0] <= x0 and ci[C_Y0] <= y0
            and ci[C_X1] >= x1 and ci[C_Y1] >= y1)


# --------------------------------------------------------------------------
# Stencil and depth tests (spec 4.1.5, 4.1.6)
# --------------------------------------------------------------------------
# The stages below are loops over a batch's fragments with the state read
# once per batch.  They take whole arrays and index them: helpers that take
# arrays, called per fragment, would count references per fragment.

@njit(cache=True, error_model="numpy", **INTERNAL)
def _depth_stencil(si, m, pos, zq, alive, depth, stencil):
    """Stencil then depth test (with their buffer updates) of the fragments still
    alive, in order; a fragment that fails is no longer alive."""
    stencil_on = si[S_STENCIL_ON] != 0
    depth_on = si[S_DEPTH_ON] != 0
    sref = si[S_STENCIL_REF]
    swmask = si[S_STENCIL_WMASK]
    svmask = si[S_STENCIL_VMASK]
    sfunc = si[S_STENCIL_FUNC]
    sfail = si[S_STENCIL_FAIL]
    szfail = si[S_STENCIL_ZFAIL]
    szpass = si[S_STENCIL_ZPASS]
    dfunc = si[S_DEPTH_FUNC]
    dmask = si[S_DEPTH_MASK] != 0
    for i in range(m):
        if alive[i] == 0:
            continue
        px = pos[0, i]
        py = pos[1, i]
        s = np.int64(0)
        if stencil_on:
            s = np.int64(stencil[py, px])
            if not _compare(sfunc, sref & svmask, s & svmask):
                stencil[py, px] = np.uint8(_stencil_op(sfail, s, sref, swmask))
                alive[i] = 0
                continue
        if depth_on:
            zi = zq[i]
            if not _compare(dfunc, zi, depth[py, px]):
                if stencil_on:
                    stencil[py, px] = np.uint8(_stencil_op(szfail, s, sref, swmask))
                alive[i] = 0
                continue
            if dmask:
                depth[py, px] = zi
        if stencil_on:
            # Depth passed, or there is no depth test: the zpass op applies.
            stencil[py, px] = np.uint8(_stencil_op(szpass, s, sref, swmask))


@njit(cache=True, error_model="numpy", **INTERNAL)
def _alpha_test(si, sfl, m, col, alive):
    """Alpha test (spec 4.1.4) on the clamped fragment alpha."""
    func = si[S_ALPHA_FUNC]
    ref = sfl[F_ALPHA_REF]
    for i in range(m):
        if alive[i] != 0 and not _compare(func, _clamp01(col[3, i]), ref):
            alive[i] = 0


# --------------------------------------------------------------------------
# Blending, colour mask, write (spec 4.1.7-4.2.2)
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy", **INTERNAL)
def _mask_words(cmask):
    """The colour mask (spec 4.2.2) as the packed word's written bits, the bits kept,
    and one flag per channel."""
    wmask = np.uint32(0)
    for k in range(4):
        if (cmask >> k) & 1:
            wmask |= np.uint32(0xFF) << np.uint32(8 * k)
    return wmask, ~wmask, (cmask & 1) != 0, (cmask & 2) != 0, (cmask & 4) != 0, (cmask & 8) != 0


@njit(cache=True, error_model="numpy", **INTERNAL)
def _store_masked(color, colorf, px, py, wmask, keep, o0, o1, o2, o3):
    """Write one pixel's colour (masked channels already hold dst) to the buffer and shadow."""
    color[py, px] = (_pack4(o0, o1, o2, o3) & wmask) | (color[py, px] & keep)
    colorf[py, px, 0] = o0
    colorf[py, px, 1] = o1
    colorf[py, px, 2] = o2
    colorf[py, px, 3] = o3


@njit(cache=True, error_model="numpy", **INTERNAL)
def _write_batch(si, sfl, m, pos, col, alive, words, color, colorf, has_alpha, links):
    """Write the alive fragments' colours (clamped) into the colour buffer and its
    float shadow, under the colour mask; blending (4.1.8) is :func:`blend_batch`,
    called through ``links[LINK_BLEND]``."""
    cmask = si[S_COLOR_MASK]
    if cmask == 0:
        return
    if si[S_BLEND_ON] != 0 or si[S_LOGIC_ON] != 0:
        _blend(links[LINK_BLEND])(si, sfl, m, pos, col, alive, color, colorf, has_alpha)
        return
    if cmask == 15:
        # The common case in two loops: clamp and pack (vectorizes), then store.
        if si[S_SKIP_SHADOW] != 0:
            # Nothing in this execution reads the float shadow and the GL flush
            # that ends it drops it (scene.py): the 8-bit colours are all there is.
            for i in range(m):
                words[i] = _pack4(col[0, i], col[1, i], col[2, i],
                                  col[3, i] if has_alpha else _F1)
            for i in range(m):
                if alive[i] != 0:
                    color[pos[1, i], pos[0, i]] = words[i]
            return
        for i in range(m):
            o0 = _clamp01(col[0, i])
            o1 = _clamp01(col[1, i])
            o2 = _clamp01(col[2, i])
            o3 = _clamp01(col[3, i]) if has_alpha else _F1
            col[0, i] = o0
            col[1, i] = o1
            col[2, i] = o2
            col[3, i] = o3
            words[i] = _pack4(o0, o1, o2, o3)
        for i in range(m):
            if alive[i] != 0:
                px = pos[0, i]
                py = pos[1, i]
                color[py, px] = words[i]
                colorf[py, px, 0] = col[0, i]
                colorf[py, px, 1] = col[1, i]
                colorf[py, px, 2] = col[2, i]
                colorf[py, px, 3] = col[3, i]
        return
    wmask, keep, m0, m1, m2, m3 = _mask_words(cmask)
    for i in range(m):
        if alive[i] == 0:
            continue
        px = pos[0, i]
        py = pos[1, i]
        o0 = _clamp01(col[0, i])
        o1 = _clamp01(col[1, i])
        o2 = _clamp01(col[2, i])
        o3 = _clamp01(col[3, i])
        if not has_alpha:
            o3 = _F1                     # no alpha bits: alpha reads back as 1
        # Colour mask (spec 4.2.2), per channel: masked channels keep dst.
        if not m0:
            o0 = colorf[py, px, 0]
        if not m1:
            o1 = colorf[py, px, 1]
        if not m2:
            o2 = colorf[py, px, 2]
        if not m3:
            o3 = colorf[py, px, 3]
        _store_masked(color, colorf, px, py, wmask, keep, o0, o1, o2, o3)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _logic(op, s, d):
    """Logic operation ``op`` (spec 4.1.10, table 4.3) on packed words."""
    if op == 0:
        return np.uint32(0)
    if op == 1:
        return s & d
    if op == 2:
        return s & ~d
    if op == 3:
        return s
    if op == 4:
        return ~s & d
    if op == 5:
        return d
    if op == 6:
        return s ^ d
    if op == 7:
        return s | d
    if op == 8:
        return ~(s | d)
    if op == 9:
        return ~(s ^ d)
    if op == 10:
        return ~d
    if op == 11:
        return s | ~d
    if op == 12:
        return ~s
    if op == 13:
        return ~s | d
    if op == 14:
        return ~(s & d)
    return np.uint32(0xFFFFFFFF)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _logic_op_batch(si, m, pos, col, alive, color, colorf, has_alpha):
    """GL_COLOR_LOGIC_OP (spec 4.1.10) as softpipe's logicop_quad: source and the
    float tile's destination to 8 bits (float_to_ubyte), the operation on the
    bits, back to float; under the colour mask."""
    op = si[S_LOGIC_OP]
    wmask, keep, _, _, _, _ = _mask_words(si[S_COLOR_MASK])
    for i in range(m):
        if alive[i] == 0:
            continue
        px = pos[0, i]
        py = pos[1, i]
        s = _pack4(col[0, i], col[1, i], col[2, i], col[3, i])
        d = _pack4(colorf[py, px, 0], colorf[py, px, 1], colorf[py, px, 2], colorf[py, px, 3])
        r = (_logic(op, s, d) & wmask) | (d & keep)
        if not has_alpha:
            r |= np.uint32(0xFF000000)   # no alpha bits: alpha reads back as 1
        color[py, px] = r
        for k in range(4):
            colorf[py, px, k] = _unpack(r, k)


@njit(cache=True, error_model="numpy")
def blend_batch(si, sfl, m, pos, col, alive, color, colorf, has_alpha):
    """Blend the alive fragments' colours (clamped) with the float shadow
    (spec 4.1.8, softpipe's float tile), under the colour mask (4.2.2); or,
    with GL_COLOR_LOGIC_OP, apply the logic operation instead (4.1.10)."""
    if si[S_LOGIC_ON] != 0:
        _logic_op_batch(si, m, pos, col, alive, color, colorf, has_alpha)
        return
    cmask = si[S_COLOR_MASK]
    wmask, keep, m0, m1, m2, m3 = _mask_words(cmask)
    cr = sfl[F_BLEND_COLOR]
    cg = sfl[F_BLEND_COLOR + 1]
    cb = sfl[F_BLEND_COLOR + 2]
    ca = sfl[F_BLEND_COLOR + 3]
    src_rgb = si[S_SRC_RGB]
    dst_rgb = si[S_DST_RGB]
    eq_rgb = si[S_EQ_RGB]
    src_a = si[S_SRC_ALPHA]
    dst_a = si[S_DST_ALPHA]
    eq_a = si[S_EQ_ALPHA]
    for i in range(m):
        if alive[i] == 0:
            continue
        px = pos[0, i]
        py = pos[1, i]
        r = _clamp01(col[0, i])
        g = _clamp01(col[1, i])
        b = _clamp01(col[2, i])
        a = _clamp01(col[3, i])
        # Destination colour: the float shadow (softpipe's float tile).
        d0 = colorf[py, px, 0]
        d1 = colorf[py, px, 1]
        d2 = colorf[py, px, 2]
        d3 = colorf[py, px, 3]
        o0 = _clamp01(_combine(eq_rgb, r, _rgb_factor(src_rgb, r, a, d0, d3, cr, ca),
                               d0, _rgb_factor(dst_rgb, r, a, d0, d3, cr, ca)))
        o1 = _clamp01(_combine(eq_rgb, g, _rgb_factor(src_rgb, g, a, d1, d3, cg, ca),
                               d1, _rgb_factor(dst_rgb, g, a, d1, d3, cg, ca)))
        o2 = _clamp01(_combine(eq_rgb, b, _rgb_factor(src_rgb, b, a, d2, d3, cb, ca),
                               d2, _rgb_factor(dst_rgb, b, a, d2, d3, cb, ca)))
        o3 = _clamp01(_combine(eq_a, a, _alpha_factor(src_a, a, d3, ca),
                               d3, _alpha_factor(dst_a, a, d3, ca)))
        if not has_alpha:
            o3 = _F1
        # Dithering (spec 4.1.9): softpipe does not dither; neither do we.
        if not m0:
            o0 = d0
        if not m1:
            o1 = d1
        if not m2:
            o2 = d2
        if not m3:
            o3 = d3
        _store_masked(color, colorf, px, py, wmask, keep, o0, o1, o2, o3)


# --------------------------------------------------------------------------
# Varyings and derivatives (spec 3.5.1, 3.8.8)
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy", **INTERNAL)
def _ev(planes, o, j, x, y):
    """Plane j of a primitive whose planes start at ``o``: c0 + c1 x + c2 y."""
    b = o + 3 * j
    return planes[b] + planes[b + 1] * x + planes[b + 2] * y


@njit(cache=True, error_model="numpy", **INTERNAL)
def _varying(planes, o, flat, c, x, y, inv):
    """Column c at the pixel: plane 2 + c over plane 0, or its flat value."""
    if (flat >> c) & 1:
        return np.float32(planes[o + 3 * (2 + c)])
    return np.float32(_ev(planes, o, 2 + c, x, y) * inv)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _corner(planes, o, flat, c, x, y, iw):
    if (flat >> c) & 1:
        return planes[o + 3 * (2 + c)]
    return _ev(planes, o, 2 + c, x, y) * iw


@njit(cache=True, error_model="numpy", **INTERNAL)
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


@njit(cache=True, error_model="numpy", **INTERNAL)
def _smooth_coverage(mode, k, planes, po, m, fxy, inv, alpha, alive):
    """Antialiasing as softpipe's AA stages append it to the fragment shader
    (draw_pipe_aapoint.c, draw_pipe_aaline.c), in float32: the coverage
    multiplies the alpha after fog, before the alpha test.

    The AA planes follow the k + 2 attribute planes (kernels/setup.py).  A
    point's fragment with d = s^2 + t^2 > 1 is killed and the others keep
    their alpha: Mesa 22.3's softpipe and llvmpipe both draw smooth points so
    (round, hard-edged), though draw_pipe_aapoint.c's shader would fade them
    from d = k to 1.  A line's coverage is sat(hw - |s|) * min(sat(hl - |u|),
    2 hl - 1)."""
    for i in range(m):
        o = po[i] + 3 * (k + 2)
        x = fxy[0, i]
        y = fxy[1, i]
        s = np.float32((planes[o] + planes[o + 1] * x + planes[o + 2] * y) * inv[i])
        t = np.float32((planes[o + 3] + planes[o + 4] * x + planes[o + 5] * y) * inv[i])
        if mode == SMOOTH_POINTS:
            if s * s + t * t > _F1:
                alive[i] = 0
            continue
        else:
            hw = np.float32(planes[o + 6])
            hl = np.float32(planes[o + 7])
            across = min(max(hw - abs(s), _F0), _F1)
            along = min(max(hl - abs(t), _F0), _F1)
            cov = across * min(along, hl * np.float32(2.0) - _F1)
        alpha[i] = alpha[i] * cov


@njit(cache=True, error_model="numpy", **INTERNAL)
def _centres(m, pos, fxy):
    """Pixel centres (x + 1/2, y + 1/2) as float64, where the planes are evaluated."""
    for i in range(m):
        fxy[0, i] = pos[0, i] + 0.5
        fxy[1, i] = pos[1, i] + 0.5


@njit(cache=True, error_model="numpy", **INTERNAL)
def _inv_w_row(planes, po, single, m, fxy, iw):
    """1 / plane 0 (1/w) at the pixel centres, into ``iw``.  Fragment i's planes
    start at ``po[i]``; ``single``: all at ``po[0]`` (one primitive)."""
    if single:
        o = po[0]
        w0 = planes[o]
        wx = planes[o + 1]
        wy = planes[o + 2]
        for i in range(m):
            iw[i] = 1.0 / (w0 + wx * fxy[0, i] + wy * fxy[1, i])
        return
    for i in range(m):
        o = po[i]
        iw[i] = 1.0 / (planes[o] + planes[o + 1] * fxy[0, i] + planes[o + 2] * fxy[1, i])


@njit(cache=True, error_model="numpy", **INTERNAL)
def _depth_row(planes, po, single, m, fxy, dbits, zq):
    """Depth (plane 1 at the pixel centre, spec 3.5.1) quantised to the buffer's bits."""
    if single:
        o = po[0]
        z0 = planes[o + 3]
        zx = planes[o + 4]
        zy = planes[o + 5]
        for i in range(m):
            zq[i] = depth_to_uint(z0 + zx * fxy[0, i] + zy * fxy[1, i], dbits)
        return
    for i in range(m):
        o = po[i]
        zq[i] = depth_to_uint(planes[o + 3] + planes[o + 4] * fxy[0, i]
                              + planes[o + 5] * fxy[1, i], dbits)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _varying_row(planes, po, single, flat, c, m, fxy, iw, out):
    """Varying column c at the pixel centres (spec 3.5.1: plane 2 + c over plane 0,
    times 1/w), or its flat value, into ``out``."""
    k = 3 * (2 + c)
    if (flat >> c) & 1:
        for i in range(m):
            out[i] = np.float32(planes[po[i] + k])
        return
    if single:
        b = po[0] + k
        a0 = planes[b]
        a1 = planes[b + 1]
        a2 = planes[b + 2]
        for i in range(m):
            out[i] = np.float32((a0 + a1 * fxy[0, i] + a2 * fxy[1, i]) * iw[i])
        return
    for i in range(m):
        b = po[i] + k
        out[i] = np.float32((planes[b] + planes[b + 1] * fxy[0, i] + planes[b + 2] * fxy[1, i])
                            * iw[i])


@njit(cache=True, error_model="numpy", **INTERNAL)
def _derivative_rows(planes, po, flat, c0, m, pos, hs, dvu):
    """Per 2x2 quad (softpipe's, aligned in its y-down frame), the derivatives of
    (s/q, t/q, r/q) of columns c0..c0+3: d/dx = bottom-right - bottom-left,
    d/dy = top-left - bottom-left (y up), covered or not (softpipe
    compute_gradient_*).  Fragments of one quad of one primitive share one
    computation."""
    cq = c0 + 3
    last_bx = -1.0
    last_by = -1.0
    last_o = np.int64(-1)
    for i in range(m):
        px = pos[0, i]
        ysp = hs - 1 - pos[1, i]
        bx = (px - (px & 1)) + 0.5
        by = (hs - 2 - (ysp - (ysp & 1))) + 0.5
        o = po[i]
        if bx == last_bx and by == last_by and o == last_o:
            for c in range(6):
                dvu[c, i] = dvu[c, i - 1]
            continue
        last_bx = bx
        last_by = by
        last_o = o
        ibl = 1.0 / (planes[o] + planes[o + 1] * bx + planes[o + 2] * by)
        ibr = 1.0 / (planes[o] + planes[o + 1] * (bx + 1.0) + planes[o + 2] * by)
        itl = 1.0 / (planes[o] + planes[o + 1] * bx + planes[o + 2] * (by + 1.0))
        bq = o + 3 * (2 + cq)
        if (flat >> cq) & 1:
            qbl = planes[bq]
            qbr = qbl
            qtl = qbl
        else:
            qbl = (planes[bq] + planes[bq + 1] * bx + planes[bq + 2] * by) * ibl
            qbr = (planes[bq] + planes[bq + 1] * (bx + 1.0) + planes[bq + 2] * by) * ibr
            qtl = (planes[bq] + planes[bq + 1] * bx + planes[bq + 2] * (by + 1.0)) * itl
        for j in range(3):
            c = c0 + j
            bc = o + 3 * (2 + c)
            if (flat >> c) & 1:
                vbl = planes[bc]
                vbr = vbl
                vtl = vbl
            else:
                vbl = (planes[bc] + planes[bc + 1] * bx + planes[bc + 2] * by) * ibl
                vbr = (planes[bc] + planes[bc + 1] * (bx + 1.0) + planes[bc + 2] * by) * ibr
                vtl = (planes[bc] + planes[bc + 1] * bx + planes[bc + 2] * (by + 1.0)) * itl
            sbl = vbl / qbl
            dvu[j, i] = vbr / qbr - sbl
            dvu[3 + j, i] = vtl / qtl - sbl


@njit(cache=True, error_model="numpy", **INTERNAL)
def _compact(m, alive, pos, po, zq, fxy):
    """Drop the fragments that are no longer alive, keeping their order; returns the count."""
    n = 0
    for i in range(m):
        if alive[i] != 0:
            pos[0, n] = pos[0, i]
            pos[1, n] = pos[1, i]
            pos[2, n] = pos[2, i]
            po[n] = po[i]
            zq[n] = zq[i]
            fxy[0, n] = fxy[0, i]
            fxy[1, n] = fxy[1, i]
            alive[n] = 1
            n += 1
    return n


# --------------------------------------------------------------------------
# One batch of fragments of one primitive
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def _shade_batch(kind, po, single, si, sfl, m, pos, zq, planes, frag_z, frag_rgba, tex,
                 color, colorf, depth, stencil, hs, has_alpha, dbits, inv, src, extra, tc, dv, sf,
                 sv, vals, fxy, alive, arg, words, links, samples):
    """Shade fragments 0..m-1 (positions ``pos``) of primitives of one kind and
    state, in order, and write them.  The fragments that pass every test are
    counted in ``samples[si[S_QUERY]]`` while an occlusion query is active.

    Fragment i's planes start at ``po[i]`` (``single``: one primitive, all at
    ``po[0]``).  Explicit fragments (FRAGMENTS: pixel rectangles) carry their
    depth and colour per fragment (fragment number in ``pos[2]``) and take
    every other varying from their flat planes.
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
    _centres(m, pos, fxy)
    for i in range(m):
        alive[i] = 1
    if kind == TRIANGLE and si[S_POLY_STIPPLE] != 0:
        # Polygon stipple (spec 3.5.2): window (x, y) keeps bit x mod 32 of row y mod 32.
        for i in range(m):
            row = si[S_STIPPLE_ROWS + (pos[1, i] & 31)]
            alive[i] = (row >> (pos[0, i] & 31)) & 1
        m = _compact(m, alive, pos, po, zq, fxy)
        if m == 0:
            return
    # Depth at the pixel centre (plane 1; spec 3.5.1: screen-linear).
    if depth_on:
        if fragments:
            for i in range(m):
                zq[i] = depth_to_uint(frag_z[pos[2, i]], dbits)
        else:
            _depth_row(planes, po, single, m, fxy, dbits, zq)
    early = si[S_EARLY] != 0
    if early and tests:
        _depth_stencil(si, m, pos, zq, alive, depth, stencil)
        m = _compact(m, alive, pos, po, zq, fxy)
        if m == 0:
            return
    # Varyings (spec 3.5.1): column c is plane 2 + c over plane 0 (1/w).
    if fragments:
        for i in range(m):
            inv[i] = 1.0
            f = pos[2, i]
            for c in range(4):
                src[ROW_PRIMARY, c, i] = frag_rgba[f, c]
    else:
        _inv_w_row(planes, po, single, m, fxy, inv)
        for c in range(4):
            _varying_row(planes, po, single, flat, _COL_COLOR + c, m, fxy, inv,
                         src[ROW_PRIMARY, c])
    for c in range(4):
        for i in range(m):
            src[ROW_PREVIOUS, c, i] = src[ROW_PRIMARY, c, i]
    nunits = si[S_NUNITS]
    color_sum = si[S_COLOR_SUM] != 0
    fog_on = si[S_FOG_ON] != 0
    if color_sum:
        for c in range(4):
            _varying_row(planes, po, single, flat, _COL_SECONDARY + c, m, fxy, inv, extra[c])
    if fog_on:
        _varying_row(planes, po, single, flat, _COL_FOG, m, fxy, inv, extra[4])
    for u in range(nunits):
        ub = S_UNIT0 + u * U_STRIDE
        if si[ub + U_ON] == 0:
            continue
        col0 = si[ub + U_COLUMN]
        for c in range(4):
            _varying_row(planes, po, single, flat, col0 + c, m, fxy, inv, tc[u, c])
        # Texture-coordinate derivatives per 2x2 quad, when a level of detail (or a
        # normal map's tangent frame, kernels/perpixel.py) needs them.
        if si[ub + U_SINGLE] == 0 or u == si[S_NORMAL_MAP]:
            if fragments:
                # A pixel rectangle has constant coordinates: lambda is -inf
                # (magnification, spec 3.8.8).
                for c in range(6):
                    for i in range(m):
                        dv[u, c, i] = _F0
            else:
                _derivative_rows(planes, po, flat, col0, m, pos, hs, dv[u])
    # Texturing (spec 3.8): every unit's texel first (TEXTUREn may name any
    # unit), then the combiners in unit order.
    for u in range(nunits):
        ub = S_UNIT0 + u * U_STRIDE
        if si[ub + U_ON] == 0:
            continue
        fb = F_UNIT0 + u * FU_STRIDE
        if si[ub + U_PROCEDURAL] != 0:
            target = si[ub + U_TARGET]
            dims = np.int64(3 if target == TEX_3D else (1 if target == TEX_1D else 2))
            _procedural(links[LINK_PROCEDURAL])(
                tex[si[ub + U_SLOT]], dims,
                si[ub + U_WRAP_S], si[ub + U_WRAP_T], si[ub + U_WRAP_R], si[ub + U_SINGLE] == 0,
                sfl[fb + FU_BIAS], sfl[fb + FU_BORDER:fb + FU_BORDER + 4], m, tc[u, 0], tc[u, 1],
                tc[u, 2], tc[u, 3], dv[u], src[ROW_TEXTURE0 + u])
            continue
        _sample(links[LINK_SAMPLE])(tex[si[ub + U_SLOT]], si[ub + U_TARGET], si[ub + U_MIN], si[ub + U_MAG],
                    si[ub + U_WRAP_S], si[ub + U_WRAP_T], si[ub + U_WRAP_R],
                    si[ub + U_ANISO] != 0, si[ub + U_SINGLE] != 0,
                    sfl[fb + FU_BORDER:fb + FU_BORDER + 4], sfl[fb + FU_MIN_LOD],
                    sfl[fb + FU_MAX_LOD], sfl[fb + FU_BIAS], sfl[fb + FU_SWITCH],
                    sfl[fb + FU_MAX_ANISO], m, tc[u, 0], tc[u, 1], tc[u, 2], tc[u, 3], dv[u],
                    src[ROW_TEXTURE0 + u], sf, sv, vals, links[LINK_LEVELS],
                    links[LINK_ANISO])
        if si[ub + U_DEPTH] != 0:
            _depth(links[LINK_DEPTH_TEXELS])(si[ub + U_DEPTH], si[ub + U_COMPARE], m, tc[u, 2],
                                             tc[u, 3], src[ROW_TEXTURE0 + u])
    if si[S_LIGHTING] != 0 and not fragments:
        _lit(links[LINK_FRAGMENT_LIGHTING])(si, sfl, m, po, single, flat, planes, pos, hs, fxy,
                                            inv, nunits, src, extra, dv, vals, links)
    for u in range(nunits):
        if si[S_UNIT0 + u * U_STRIDE + U_ON] != 0:
            _combine_unit(si, sfl, u, nunits, m, src, arg)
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
        _fogged(links[LINK_FOG])(si[S_FOG_MODE], sfl, m, extra[4], col)
    if si[S_SMOOTH] != 0:
        _smooth(links[LINK_SMOOTH])(si[S_SMOOTH], si[S_K], planes, po, m, fxy, inv, col[3],
                                    alive)
    # Alpha test (spec 4.1.4), the tests that could not run early, then the write.
    if si[S_ALPHA_ON] != 0:
        _alpha_test(si, sfl, m, col, alive)
    if tests and not early:
        _depth_stencil(si, m, pos, zq, alive, depth, stencil)
    q = si[S_QUERY]
    if q >= 0:
        # GL_SAMPLES_PASSED (spec 4.1.7): the fragments that pass the depth test,
        # i.e. every test; one sample per fragment without multisampling.
        passed = np.int64(0)
        for i in range(m):
            passed += alive[i]
        samples[q] += passed
    _write_batch(si, sfl, m, pos, col, alive, words, color, colorf, has_alpha, links)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _fragment_lighting(si, sfl, m, po, single, flat, planes, pos, hs, fxy, inv, nunits, src,
                       extra, dv, vals, links):
    """Per-fragment lighting (kernels/perpixel.py): interpolate the lighting
    varyings into the sampler's scratch (free once every unit has sampled),
    light, and start the combiners from the lit colour."""
    lc = si[S_LIGHT_COLUMN]
    geo = vals[0]
    col = vals[1]
    dpos = vals[2]
    for c in range(3):
        _varying_row(planes, po, single, flat, lc + c, m, fxy, inv, geo[c])
        _varying_row(planes, po, single, flat, lc + 4 + c, m, fxy, inv, geo[3 + c])
    _varying_row(planes, po, single, flat, _COL_SECONDARY + 3, m, fxy, inv, geo[6])
    for c in range(4):
        _varying_row(planes, po, single, flat, lc + 7 + c, m, fxy, inv, col[c])
    nmu = si[S_NORMAL_MAP]
    has_nmap = 0 <= nmu < nunits and si[S_UNIT0 + nmu * U_STRIDE + U_ON] != 0
    if not has_nmap:
        nmu = 0
    else:
        _derivative_rows(planes, po, flat, lc, m, pos, hs, dpos)
    _light(links[LINK_LIGHTING])(si, sfl, m, geo, col, dpos, src[ROW_TEXTURE0 + nmu], dv[nmu],
                                 has_nmap, src[ROW_PRIMARY], extra)
    for c in range(4):
        for i in range(m):
            src[ROW_PREVIOUS, c, i] = src[ROW_PRIMARY, c, i]


@njit(cache=True, error_model="numpy", **INTERNAL)
def _depth_texels(mode, compare, m, r_in, q_in, out):
    """A depth texture's texels (ARB_depth_texture, ARB_shadow; GL 1.4 3.8.14), as
    softpipe's sample_compare and the state tracker's swizzle give them: with
    COMPARE_R_TO_TEXTURE the filtered depth D becomes 1.0 where clamp(r/q, 0, 1)
    FUNC D, else 0.0 (the comparison follows the filtering); then LUMINANCE is
    (v, v, v, 1), INTENSITY (v, v, v, v), ALPHA (0, 0, 0, v)."""
    for i in range(m):
        v = out[0, i]
        if compare != 0:
            r = r_in[i] * (_F1 / q_in[i])
            r = min(max(r, _F0), _F1)
            v = _F1 if _compare(compare - 1, r, v) else _F0
        if mode == 3:
            out[0, i] = _F0
            out[1, i] = _F0
            out[2, i] = _F0
            out[3, i] = v
        else:
            out[0, i] = v
            out[1, i] = v
            out[2, i] = v
            out[3, i] = v if mode == 2 else _F1


@njit(cache=True, error_model="numpy", **INTERNAL)
def _source_row(si, u, nunits, code):
    """The row of the combiner's source buffer that argument source ``code`` names."""
    if code == SRC_PREVIOUS:
        return ROW_PREVIOUS
    if code == SRC_PRIMARY:
        return ROW_PRIMARY
    if code == SRC_CONSTANT:
        return ROW_CONSTANT
    n_unit = u if code == SRC_TEXTURE else code - SRC_TEXTURE0
    if n_unit < nunits and si[S_UNIT0 + n_unit * U_STRIDE + U_ON] != 0:
        return ROW_TEXTURE0 + n_unit
    return ROW_ZERO       # a unit without texels reads (0, 0, 0, 0), as Mesa


@njit(cache=True, error_model="numpy", **INTERNAL)
def _combine_unit(si, sfl, u, nunits, m, src, arg):
    """Resolve unit u's six argument sources to rows of ``src``, then combine (3.8.13)."""
    ub = S_UNIT0 + u * U_STRIDE
    fb = F_UNIT0 + u * FU_STRIDE
    r0 = _source_row(si, u, nunits, si[ub + U_RGB_SRC])
    r1 = _source_row(si, u, nunits, si[ub + U_RGB_SRC + 1])
    r2 = _source_row(si, u, nunits, si[ub + U_RGB_SRC + 2])
    s0 = _source_row(si, u, nunits, si[ub + U_ALPHA_SRC])
    s1 = _source_row(si, u, nunits, si[ub + U_ALPHA_SRC + 1])
    s2 = _source_row(si, u, nunits, si[ub + U_ALPHA_SRC + 2])
    if (r0 == ROW_CONSTANT or r1 == ROW_CONSTANT or r2 == ROW_CONSTANT or s0 == ROW_CONSTANT
            or s1 == ROW_CONSTANT or s2 == ROW_CONSTANT):
        for c in range(4):
            e = sfl[fb + FU_ENV + c]
            for i in range(m):
                src[ROW_CONSTANT, c, i] = e
    combine_unit(m, si[ub + U_RGB_FUNC], si[ub + U_ALPHA_FUNC],
                 si[ub + U_RGB_OP], si[ub + U_RGB_OP + 1], si[ub + U_RGB_OP + 2],
                 si[ub + U_ALPHA_OP], si[ub + U_ALPHA_OP + 1], si[ub + U_ALPHA_OP + 2],
                 r0, r1, r2, s0, s1, s2, sfl[fb + FU_RGB_SCALE], sfl[fb + FU_ALPHA_SCALE], src, arg)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _fog(mode, sfl, m, fogc, col):
    """Fog (spec 3.10) with Mesa's optimised constants (see pipeline/fog.py)."""
    p0 = sfl[F_FOG]
    p1 = sfl[F_FOG + 1]
    p2 = sfl[F_FOG + 2]
    p3 = sfl[F_FOG + 3]
    f0 = sfl[F_FOG_COLOR]
    f1 = sfl[F_FOG_COLOR + 1]
    f2 = sfl[F_FOG_COLOR + 2]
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
        col[0, i] = col[0, i] * f + f0 * g
        col[1, i] = col[1, i] * f + f1 * g
        col[2, i] = col[2, i] * f + f2 * g


# --------------------------------------------------------------------------
# One tile, and the lanes that share the tiles out
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy", **INTERNAL)
def _cover(kind, g, hs, bx0, by0, bx1, by1, cover, links):
    """The primitive's pixels inside the bounds, in ``cover``; returns their count.
    Lines and points are covered through ``links`` (:func:`link_lines`,
    :func:`link_points`)."""
    if kind == TRIANGLE:
        return tri_cover(g, hs, bx0, by0, bx1, by1, cover, 0)
    return _coverage(links[LINK_LINE_COVER if kind == LINE else LINK_POINT_COVER])(
        g, hs, bx0, by0, bx1, by1, cover, np.int64(0))


@njit(cache=True, error_model="numpy", **INTERNAL)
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
def run_tile(t, scene_t, state_t, fb_t, tex, scratch, shaders, links, samples):
    """Run tile ``t``'s bin in order: clears and primitives.

    The covered pixels of consecutive primitives of one kind and state are
    shaded together, in batches of up to BATCH fragments in submission
    order, so small primitives share a batch's fixed costs (the stages keep
    fragment order, which is all GL's ordering needs: spec 4.1).
    """
    (bin_start, bin_items, prim_kind, prim_state, prim_geom, prim_info, planes,
     frag_xy, frag_z, frag_rgba, clear_i, clear_f) = scene_t
    state_i, state_f = state_t
    color, colorf, depth, stencil, shadow_ok, cfg = fb_t
    cover, pos, zq, inv, src, extra, tc, dv, sf, sv, vals, fxy, alive, arg, po, words = scratch
    width = cfg[CFG_W]
    hs = cfg[CFG_H]
    tsize = cfg[CFG_TILE]
    has_alpha = (cfg[CFG_FLAGS] & FB_HAS_ALPHA) != 0
    skip_shadow = (cfg[CFG_FLAGS] & FB_SKIP_SHADOW) != 0
    dbits = cfg[CFG_DEPTH_BITS]
    tx = t % cfg[CFG_NTX]
    ty = t // cfg[CFG_NTX]
    # The tile in texgl's y-up frame; tiles are counted from the top row down
    # (softpipe's frame), so quads never straddle a tile edge.
    x0 = tx * tsize
    x1 = min(x0 + tsize, width)
    y1 = hs - ty * tsize
    y0 = max(y1 - tsize, 0)
    m = 0                          # fragments waiting in the batch
    batch_kind = np.int64(-1)
    batch_state = np.int64(-1)
    for item in range(bin_start[t], bin_start[t + 1] + 1):
        last = item == bin_start[t + 1]
        p = bin_items[item] if not last else np.int64(0)
        kind = prim_kind[p] if not last else np.int64(CLEAR)
        sidx = prim_state[p] if not last else np.int64(-1)
        if m and (last or kind != batch_kind or sidx != batch_state):
            _shade(shaders[batch_state])(
                batch_kind, po, _single(po, m), state_i[batch_state], state_f[batch_state], m,
                pos, zq, planes, frag_z, frag_rgba, tex, color, colorf, depth, stencil, hs,
                has_alpha, dbits, inv, src, extra, tc, dv, sf, sv, vals, fxy, alive, arg, words,
                links, samples)
            m = 0
        if last:
            break
        if kind == CLEAR:
            ci = clear_i[prim_info[p, I_PLANES]]
            if shadow_ok[t] == 0 and ci[C_COLOR] != 0 and not skip_shadow:
                if _clear_covers_tile(ci, x0, y0, x1, y1):
                    shadow_ok[t] = 1
                else:
                    _load_shadow(color, colorf, x0, y0, x1, y1)
                    shadow_ok[t] = 1
            _clear(ci, clear_f[prim_info[p, I_PLANES]], color, colorf, depth, stencil,
                   has_alpha, skip_shadow, x0, y0, x1, y1)
            continue
        si = state_i[sidx]
        bx0 = max(x0, si[S_X0])
        by0 = max(y0, si[S_Y0])
        bx1 = min(x1, si[S_X1])
        by1 = min(y1, si[S_Y1])
        if bx0 >= bx1 or by0 >= by1:
            continue
        if shadow_ok[t] == 0 and not skip_shadow:
            _load_shadow(color, colorf, x0, y0, x1, y1)
            shadow_ok[t] = 1
        o = prim_info[p, I_PLANES]
        if kind == FRAGMENTS:
            # Explicit fragments may repeat a pixel: batches keep their order.
            f = prim_info[p, I_FIRST]
            end = f + prim_info[p, I_COUNT]
            while f < end:
                n, f = _next_fragments(frag_xy, f, end, bx0, by0, bx1, by1, pos)
                if n:
                    for i in range(n):
                        po[i] = o
                    _shade(shaders[sidx])(
                        np.int64(kind), po, True, si, state_f[sidx], n, pos, zq, planes,
                        frag_z, frag_rgba, tex, color, colorf, depth, stencil, hs, has_alpha,
                        dbits, inv, src, extra, tc, dv, sf, sv, vals, fxy, alive, arg, words,
                        links, samples)
            continue
        n = _cover(kind, prim_geom[p], hs, bx0, by0, bx1, by1, cover, links)
        batch_kind = kind
        batch_state = sidx
        b0 = 0
        while b0 < n:
            take = min(BATCH - m, n - b0)
            for i in range(take):
                pos[0, m + i] = cover[0, b0 + i]
                pos[1, m + i] = cover[1, b0 + i]
                pos[2, m + i] = 0
                po[m + i] = o
            m += take
            b0 += take
            if m == BATCH:
                _shade(shaders[sidx])(
                    np.int64(kind), po, _single(po, m), si, state_f[sidx], m, pos, zq, planes,
                    frag_z, frag_rgba, tex, color, colorf, depth, stencil, hs, has_alpha, dbits,
                    inv, src, extra, tc, dv, sf, sv, vals, fxy, alive, arg, words, links,
                    samples)
                m = 0


@njit(cache=True, error_model="numpy", **INTERNAL)
def _single(po, m):
    """Whether the batch's fragments all come from one primitive."""
    return po[0] == po[m - 1]


@njit(cache=True, nogil=True, error_model="numpy")
def execute_lane(tiles, scene_t, state_t, fb_t, tex, shaders, links, samples):
    """Run ``tiles`` in order on the calling thread (the scene gives each thread a lane).

    ``shaders`` holds, per state row, the entry point of the shader that
    row uses (:data:`SHADE`); ``links`` the entry points the shaders call
    (``LINK_*``); ``samples`` the lane's own occlusion-query counters.
    Releases the GIL, so lanes run on Python threads.
    """
    scratch = _scratch(fb_t[5][CFG_TILE])
    for j in range(tiles.shape[0]):
        run_tile(tiles[j], scene_t, state_t, fb_t, tex, scratch, shaders, links, samples)


# --------------------------------------------------------------------------
# The same coverage and varyings over a stream (rasterize.py's stage API)
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def stream_fragments(kinds, geoms, infos, n, planes, k, flat_mask, groups, bx0, by0, bx1, by1,
                     hs, links):
    """Every fragment of primitives 0..n-1 inside the bounds, in primitive order.

    Returns x, y (int32), z (float64), varyings (float32 (m, k)) and the
    derivatives of the texture-coordinate groups starting at ``groups``
    (float32 (m, g, 6)), computed exactly as the tile kernel computes them.
    ``links`` holds the coverage entry points the primitives need
    (:func:`link_lines`, :func:`link_points`).
    """
    cover = np.empty((3, max((bx1 - bx0) * (by1 - by0), 1)), np.int32)
    total = 0
    for p in range(n):
        total += _cover(kinds[p], geoms[p], hs, bx0, by0, bx1, by1, cover, links)
    g = groups.shape[0]
    xs = np.empty(total, np.int32)
    ys = np.empty(total, np.int32)
    z = np.empty(total, np.float64)
    out = np.empty((total, k), np.float32)
    derivs = np.zeros((total, g, 6), np.float32)
    dv = np.zeros((max(g, 1), 6, 1), np.float32)
    f = 0
    for p in range(n):
        c = _cover(kinds[p], geoms[p], hs, bx0, by0, bx1, by1, cover, links)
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
