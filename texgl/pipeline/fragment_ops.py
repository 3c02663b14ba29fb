"""Per-fragment operations (spec 4.1) and buffer clears (spec 4.2.3).

The fragment stream, in primitive order, goes through pixel ownership,
scissor, alpha test, stencil test, depth test, blending, (no) dithering and
the colour mask, and is written into a :class:`Framebuffer` in place.

Conventions are those of Mesa softpipe, measured on Mesa 22.3 through
OSMesa (see tests/pipeline/test_fragment_ops.py for the data):

* **Depth.**  OSMesa with 24 depth + 8 stencil bits gives a packed
  Z24/S8 buffer.  A fragment's depth becomes ``trunc(f32(z) * 16777215.0f)``
  (sp_quad_depth_test.c convert_quad_depth) and is compared as an integer.
  A full-buffer depth clear stores ``round(d * 16777215)`` (util_pack_z); a
  scissored clear, or a depth clear together with a partially masked stencil
  clear, is drawn as a quad by Mesa's state tracker and so stores the
  *fragment* value of the clear depth (see :func:`clear_buffers`).
* **Colour.**  The incoming colour is clamped to [0, 1]; blending is done in
  float32 as sp_quad_blend.c does it and clamped; float -> unorm8 is
  util/u_math.h ``float_to_ubyte`` (round to nearest, e.g. 0.3 -> 76,
  0.5 -> 128, 0.7 -> 178) and unorm8 -> float is ``ub * (1.0f/255.0f)``.
* **softpipe's float tile cache.**  softpipe keeps colour tiles as floats
  while drawing and quantises them only when a tile is flushed (glFlush,
  glFinish, glReadPixels; sp_tile_cache.c).  So a blend reads back the
  unquantised result of earlier fragments and the exact clear colour.  We
  mirror that with the framebuffer's float shadow ``fb.color_float``,
  valid tile by tile (``fb.shadow_valid``) from the first write after a GL
  flush point until the next one; :func:`flush_color_cache` ends it, which
  is what a softpipe flush does.
  Deliberate deviation: softpipe also flushes a tile when it is evicted
  from its 50-entry cache; we do not model evictions (at most 1/2 unit of
  the last place per blend).
* **Alpha test.**  softpipe compares the fragment alpha with the reference
  in float, not quantised.  The spec (4.1.4) clamps the reference to
  [0, 1]; we do.  Deliberate deviation: softpipe (Mesa 22.3) uses the
  *unclamped* reference, llvmpipe the clamped one.
* **Dithering** (spec 4.1.9): softpipe does not dither RGBA8 (a dithered
  and an undithered gradient are identical), so GL_DITHER has no effect.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from texgl.pipeline.framebuffer import Framebuffer
from texgl.pipeline.kernels import fragment as _k
from texgl.pipeline.kernels import layout as L
from texgl.pipeline.modes import BlendEquation, BlendFactor, CompareFunc, LogicOp

__all__ = [
    "StencilOp",
    "BlendParams",
    "StencilParams",
    "FragmentOpsParams",
    "apply_fragment_ops",
    "clear_buffers",
    "record_clear",
    "flush_color_cache",
    "fragment_depth_to_uint24",
    "fragment_depth",
    "pack_fragment_ops",
]


class StencilOp(IntEnum):
    """glStencilOp operations (spec 4.1.5); numbering is part of the kernel interface."""

    KEEP = 0
    ZERO = 1
    REPLACE = 2
    INCR = 3
    DECR = 4
    INVERT = 5
    INCR_WRAP = 6
    DECR_WRAP = 7


@dataclass(frozen=True)
class BlendParams:
    """Blend state when GL_BLEND is on (spec 4.1.8).

    Attributes
    ----------
    src_rgb, dst_rgb, src_alpha, dst_alpha : BlendFactor
        glBlendFuncSeparate factors.
    eq_rgb, eq_alpha : BlendEquation
        glBlendEquationSeparate modes; MIN and MAX ignore the factors.
    color : tuple of 4 floats
        glBlendColor; clamped to [0, 1] (fixed-point colour buffer).
    """

    src_rgb: BlendFactor
    dst_rgb: BlendFactor
    src_alpha: BlendFactor
    dst_alpha: BlendFactor
    eq_rgb: BlendEquation = BlendEquation.ADD
    eq_alpha: BlendEquation = BlendEquation.ADD
    color: tuple = (0.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class StencilParams:
    """Stencil state when GL_STENCIL_TEST is on (spec 4.1.5).

    Attributes
    ----------
    func : CompareFunc
        Compares ``ref & value_mask`` with ``stencil & value_mask``.
    ref : int
        Reference value, clamped to [0, 255].
    value_mask : int
        glStencilFunc mask.
    fail, zfail, zpass : int
        :class:`StencilOp` values for stencil fail, depth fail, depth pass
        (zpass also applies when the depth test is off).
    write_mask : int
        glStencilMask.
    """

    func: CompareFunc
    ref: int
    value_mask: int
    fail: int
    zfail: int
    zpass: int
    write_mask: int


@dataclass(frozen=True)
class FragmentOpsParams:
    """All per-fragment state of one draw; ``None`` means the test is disabled.

    Attributes
    ----------
    scissor : (x, y, w, h) or None
        GL_SCISSOR_TEST box.
    alpha_test : (CompareFunc, ref) or None
        GL_ALPHA_TEST function and reference.
    stencil : StencilParams or None
    depth_func : CompareFunc or None
        GL_DEPTH_TEST function.  With the test off the depth buffer is
        neither tested nor written (spec 4.1.6).
    depth_mask : bool
        glDepthMask.
    blend : BlendParams or None
    color_mask : 4 bools
        glColorMask.
    logic_op : LogicOp or None
        GL_COLOR_LOGIC_OP's operation (spec 4.1.10); it replaces blending.
    query_slot : int
        The scene slot counting samples for the active occlusion query
        (spec 4.1.7), or -1.
    """

    scissor: tuple | None = None
    alpha_test: tuple | None = None
    stencil: StencilParams | None = None
    depth_func: CompareFunc | None = None
    depth_mask: bool = True
    blend: BlendParams | None = None
    color_mask: tuple = (True, True, True, True)
    logic_op: LogicOp | None = None
    query_slot: int = -1


def _clamp01(v: float) -> float:
    v = float(v)
    if not v > 0.0:  # negative or NaN
        return 0.0
    return 1.0 if v > 1.0 else v


def pack_fragment_ops(params: FragmentOpsParams, ints: np.ndarray, floats: np.ndarray,
                      has_depth: bool = True, has_stencil: bool = True) -> None:
    """Write the per-fragment state into a back-end state row (kernels/layout.py).

    The scissor box is not packed: the caller folds it into the draw bounds
    (S_X0..S_Y1).  Without a depth or stencil buffer that test is off: it
    passes and writes nothing (spec 4.1.5-4.1.6).
    """
    ints[L.S_QUERY] = params.query_slot
    if params.alpha_test is not None:
        func, ref = params.alpha_test
        ints[L.S_ALPHA_ON] = 1
        ints[L.S_ALPHA_FUNC] = int(CompareFunc(func))
        floats[L.F_ALPHA_REF] = _clamp01(ref)  # spec 4.1.4 (softpipe: unclamped)
    st = params.stencil
    if st is not None and has_stencil:
        ints[L.S_STENCIL_ON] = 1
        ints[L.S_STENCIL_FUNC] = int(CompareFunc(st.func))
        ints[L.S_STENCIL_REF] = min(max(int(st.ref), 0), 255)  # spec 4.1.5
        ints[L.S_STENCIL_VMASK] = int(st.value_mask) & 0xFF
        ints[L.S_STENCIL_FAIL] = int(StencilOp(st.fail))
        ints[L.S_STENCIL_ZFAIL] = int(StencilOp(st.zfail))
        ints[L.S_STENCIL_ZPASS] = int(StencilOp(st.zpass))
        ints[L.S_STENCIL_WMASK] = int(st.write_mask) & 0xFF
    if params.depth_func is not None and has_depth:
        ints[L.S_DEPTH_ON] = 1
        ints[L.S_DEPTH_FUNC] = int(CompareFunc(params.depth_func))
    ints[L.S_DEPTH_MASK] = 1 if params.depth_mask else 0
    bl = params.blend
    if bl is not None:
        ints[L.S_BLEND_ON] = 1
        ints[L.S_SRC_RGB] = int(BlendFactor(bl.src_rgb))
        ints[L.S_DST_RGB] = int(BlendFactor(bl.dst_rgb))
        ints[L.S_SRC_ALPHA] = int(BlendFactor(bl.src_alpha))
        ints[L.S_DST_ALPHA] = int(BlendFactor(bl.dst_alpha))
        ints[L.S_EQ_RGB] = int(BlendEquation(bl.eq_rgb))
        ints[L.S_EQ_ALPHA] = int(BlendEquation(bl.eq_alpha))
        # Fixed-point buffer: softpipe blends with the clamped blend colour.
        floats[L.F_BLEND_COLOR:L.F_BLEND_COLOR + 4] = [_clamp01(c) for c in bl.color]
    ints[L.S_COLOR_MASK] = sum(1 << i for i in range(4) if params.color_mask[i])
    if params.logic_op is not None:
        # Spec 4.1.10: with a logic op enabled, blending is off.
        ints[L.S_BLEND_ON] = 0
        ints[L.S_LOGIC_ON] = 1
        ints[L.S_LOGIC_OP] = int(LogicOp(params.logic_op))
    # Stencil and depth may run before texturing unless an alpha test can
    # still discard the fragment (texturing changes neither, spec 4.1).
    ints[L.S_EARLY] = 1 if EARLY_TESTS and params.alpha_test is None else 0


#: Run stencil/depth before texturing where that cannot change the result
#: (tests switch it off to check that it does not).
EARLY_TESTS = True


def fragment_ops_state(fb: Framebuffer, params: FragmentOpsParams, k: int = 9):
    """A :class:`~texgl.pipeline.scene.BackendState` with only per-fragment
    operations (no texturing, colour sum or fog), ``k`` varying columns."""
    from .scene import BackendState

    ints = np.zeros(L.N_STATE_I, np.int64)
    floats = np.zeros(L.N_STATE_F, np.float32)
    ints[L.S_K] = k
    x0, y0, x1, y1 = 0, 0, fb.width, fb.height
    if params.scissor is not None:
        sx, sy, sw, sh = (int(v) for v in params.scissor)
        x0, y0 = max(x0, sx), max(y0, sy)
        x1, y1 = min(x1, sx + max(sw, 0)), min(y1, sy + max(sh, 0))
    ints[L.S_X0:L.S_Y1 + 1] = (x0, y0, max(x0, x1), max(y0, y1))
    pack_fragment_ops(params, ints, floats, fb.has_depth, fb.has_stencil)
    return BackendState(ints, floats, ())


def flush_color_cache(fb: Framebuffer) -> None:
    """Forget the float colour values, as a softpipe tile-cache flush does.

    Runs the pending draws first.  Afterwards blending reads the stored
    unorm8 colours again (:meth:`Framebuffer.flush` does both).

    Parameters
    ----------
    fb : Framebuffer
    """
    fb.flush()


def fragment_depth_to_uint24(z) -> np.ndarray:
    """The 24-bit depth-buffer value of fragment depths ``z`` (softpipe rule).

    Parameters
    ----------
    z : array_like of float
        Window depths; clamped to [0, 1].

    Returns
    -------
    ndarray of uint32
        ``trunc(float32(z) * 16777215.0f)``.
    """
    return fragment_depth(z, 24)


def fragment_depth(z, bits: int = 24) -> np.ndarray:
    """The depth-buffer value of fragment depths ``z`` for a ``bits``-bit buffer
    (sp_quad_depth_test.c convert_quad_depth): Z16 and Z24 multiply the float32
    depth in float32, Z32_UNORM in double; the product is truncated."""
    zf = np.clip(np.asarray(z, np.float32), np.float32(0), np.float32(1))
    if bits == 32:
        return (zf.astype(np.float64) * 4294967295.0).astype(np.uint32)
    return (zf * np.float32((1 << bits) - 1)).astype(np.uint32)


def apply_fragment_ops(fb: Framebuffer, x, y, z, rgba, params: FragmentOpsParams) -> None:
    """Run the per-fragment operations of spec 4.1 on a fragment stream and write the survivors.

    Order (spec 4.1): pixel ownership (inside the framebuffer), scissor,
    alpha test, stencil test, depth test (with the stencil fail / zfail /
    zpass operations), blending, dithering (none, like softpipe), colour
    mask, write.  Fragments are processed strictly in the given order, so
    a later fragment at the same pixel sees the earlier ones.  The stream
    goes through the renderer's tile kernel as explicit fragments and is
    executed at once (the float colour shadow stays valid).

    Parameters
    ----------
    fb : Framebuffer
        Its ``color`` (uint8 h,w,4), ``depth`` (uint32 h,w, 24-bit values)
        and ``stencil`` (uint8 h,w) arrays are updated, and its float
        colour shadow (see :func:`flush_color_cache`).
    x, y : array_like of int32, shape (n,)
        Window pixel, y up.
    z : array_like of float64, shape (n,)
        Window depth in [0, 1].
    rgba : array_like of float32, shape (n, 4)
        Final fragment colour (after texturing and fog); clamped to [0, 1].
    params : FragmentOpsParams
        The enabled tests and their state.
    """
    x = np.ascontiguousarray(x, np.int32)
    y = np.ascontiguousarray(y, np.int32)
    z = np.ascontiguousarray(z, np.float64)
    rgba = np.ascontiguousarray(rgba, np.float32)
    n = x.shape[0]
    if y.shape != (n,) or z.shape != (n,) or rgba.shape != (n, 4):
        raise ValueError(
            f"fragment arrays disagree: x {x.shape}, y {y.shape}, z {z.shape}, rgba {rgba.shape}"
        )
    if n == 0:
        return
    fb.scene.add_fragments(fragment_ops_state(fb, params), x, y, z, rgba,
                           np.zeros(9, np.float32))
    fb.execute()


def _clear_region(fb: Framebuffer, scissor):
    """(row slice, column slice, covers-everything) of a clear."""
    if scissor is None:
        return slice(0, fb.height), slice(0, fb.width), True
    sx, sy, sw, sh = (int(v) for v in scissor)
    x0, y0 = max(sx, 0), max(sy, 0)
    x1, y1 = min(sx + max(sw, 0), fb.width), min(sy + max(sh, 0), fb.height)
    x1, y1 = max(x1, x0), max(y1, y0)
    full = x0 == 0 and y0 == 0 and x1 == fb.width and y1 == fb.height
    return slice(y0, y1), slice(x0, x1), full


def _clear_depth_value(d: float, via_quad: bool, bits: int = 24) -> int:
    """The value a depth clear stores in a ``bits``-bit buffer (measured on softpipe).

    A plain clear packs ``round(d * (2^bits - 1))`` (util_pack_z).  When Mesa's
    state tracker clears with a quad instead, the clear depth goes through
    the vertex pipeline as NDC ``2d - 1`` (float32), the viewport transform
    ``z * 0.5f + 0.5f`` and the fragment conversion (truncation).
    """
    d = _clamp01(d)
    if not via_quad:
        # Round the exact double product (0.3 -> 5033164, 0.5 -> 8388608);
        # floor(x + 0.5) would round 5033164.49999... up.
        return int(round(d * ((1 << bits) - 1)))
    ndc = np.float32(d * 2.0 - 1.0)
    zw = np.float32(np.float32(ndc * np.float32(0.5)) + np.float32(0.5))
    return int(fragment_depth(zw, bits))


def clear_buffers(fb: Framebuffer, **kw) -> None:
    """:func:`record_clear`, then run the pending frame (a clear that takes effect now).

    Parameters are those of :func:`record_clear`.
    """
    record_clear(fb, **kw)
    fb.execute()


def record_clear(
    fb: Framebuffer,
    color=None,
    depth=None,
    stencil=None,
    color_mask=(True,) * 4,
    depth_mask=True,
    stencil_mask=0xFF,
    scissor=None,
) -> None:
    """Clear colour, depth and/or stencil (spec 4.2.3).

    The colour mask, depth mask, stencil write mask and the scissor box
    apply; pixel ownership, alpha, stencil and depth tests, blending and
    dithering do not.  The clear is recorded in the framebuffer's pending
    frame and runs tile by tile with it.

    Parameters
    ----------
    fb : Framebuffer
    color : 4 floats or None
        glClearColor value, clamped to [0, 1]; None leaves colour alone.
    depth : float or None
        glClearDepth value, clamped to [0, 1]; None leaves depth alone.
    stencil : int or None
        glClearStencil value, masked to 8 bits; None leaves stencil alone.
    color_mask : 4 bools
        glColorMask.
    depth_mask : bool
        glDepthMask; False means depth is not cleared.
    stencil_mask : int
        glStencilMask: only these stencil bits are cleared.
    scissor : (x, y, w, h) or None
        The scissor box when GL_SCISSOR_TEST is on.
    """
    rows, cols, full = _clear_region(fb, scissor)
    ints = np.zeros(L.N_CLEAR_I, np.int64)
    ints[L.C_X0], ints[L.C_X1] = cols.start, cols.stop
    ints[L.C_Y0], ints[L.C_Y1] = rows.start, rows.stop
    v = np.zeros(4, np.float32)
    if color is not None and any(color_mask):
        v[:] = [_clamp01(c) for c in color]
        q = [int(_k.float_to_ubyte(np.float32(c))) for c in v]
        ints[L.C_COLOR] = sum(1 << ch for ch in range(4) if color_mask[ch])
        ints[L.C_COLOR_WORD] = q[0] | (q[1] << 8) | (q[2] << 16) | (q[3] << 24)
    stencil_mask = int(stencil_mask) & 0xFF
    clear_stencil = stencil is not None and fb.has_stencil
    if depth is not None and depth_mask and fb.has_depth:
        # Mesa (st_Clear) draws a quad for a scissored clear, and for depth
        # too when the stencil is cleared with a partial mask (they share one
        # Z24S8 buffer); the quad stores the fragment depth, not util_pack_z.
        via_quad = (not full) or (clear_stencil and stencil_mask != 0xFF)
        ints[L.C_DEPTH] = 1
        ints[L.C_DEPTH_VALUE] = _clear_depth_value(depth, via_quad, fb.depth_bits)
    if clear_stencil and stencil_mask:
        ints[L.C_STENCIL_MASK] = stencil_mask
        ints[L.C_STENCIL_VALUE] = int(stencil) & 0xFF
    if ints[L.C_COLOR] or ints[L.C_DEPTH] or ints[L.C_STENCIL_MASK]:
        fb.scene.add_clear(ints, v)


