"""Per-fragment operations (spec 4.1) and clears (spec 4.2.3).

Expected values are either computed by hand from the spec's formulas or were
measured on Mesa 22.3 softpipe through OSMesa (24 depth + 8 stencil bits,
RGBA8) and are stored here as data, so these tests need no GL.
"""

from __future__ import annotations

import numpy as np
import pytest

from texgl.pipeline import fragment_ops as fo
from texgl.pipeline.fragment_ops import (
    BlendParams,
    FragmentOpsParams,
    StencilOp,
    StencilParams,
    apply_fragment_ops,
    clear_buffers,
    flush_color_cache,
    fragment_depth_to_uint24,
)
from texgl.pipeline.framebuffer import DEPTH_MAX, Framebuffer
from texgl.pipeline.kernels import fragment as kf
from texgl.pipeline.modes import BlendEquation as BE
from texgl.pipeline.modes import BlendFactor as BF
from texgl.pipeline.modes import CompareFunc as CF

BLEND_OVER = BlendParams(BF.SRC_ALPHA, BF.ONE_MINUS_SRC_ALPHA, BF.SRC_ALPHA, BF.ONE_MINUS_SRC_ALPHA)


def frag(fb, xs, ys, zs, colors, params):
    """Run apply_fragment_ops on Python lists."""
    apply_fragment_ops(
        fb,
        np.asarray(xs, np.int32),
        np.asarray(ys, np.int32),
        np.asarray(zs, np.float64),
        np.asarray(colors, np.float32).reshape(-1, 4),
        params,
    )


def one(fb, color, params, z=0.5, x=0, y=0):
    frag(fb, [x], [y], [z], [color], params)


def u8(v):
    """Hand rounding of a float in [0, 1] to unorm8 (values here avoid ties)."""
    return int(np.floor(np.clip(v, 0.0, 1.0) * 255.0 + 0.5))


# ---------------------------------------------------------------------------
# Kernel interface: the kernel's mode numbers mirror the enums.
# ---------------------------------------------------------------------------


def test_kernel_mode_numbers_match_enums():
    assert [kf._NEVER, kf._LESS, kf._EQUAL, kf._LEQUAL, kf._GREATER, kf._NOTEQUAL,
            kf._GEQUAL, kf._ALWAYS] == [int(m) for m in CF]
    assert [kf._EQ_ADD, kf._EQ_SUBTRACT, kf._EQ_REVERSE_SUBTRACT, kf._EQ_MIN,
            kf._EQ_MAX] == [int(m) for m in BE]
    assert [kf._S_KEEP, kf._S_ZERO, kf._S_REPLACE, kf._S_INCR, kf._S_DECR, kf._S_INVERT,
            kf._S_INCR_WRAP, kf._S_DECR_WRAP] == [int(m) for m in StencilOp]
    for m in BF:
        assert getattr(kf, "_" + m.name) == int(m)


# ---------------------------------------------------------------------------
# Conversions (measured on softpipe)
# ---------------------------------------------------------------------------

# glClearColor(v) / a flat fragment of colour v, read back (util float_to_ubyte).
FLOAT_TO_UNORM8 = [
    (0.3, 76), (0.5, 128), (0.7, 178), (0.2, 51), (0.5 / 255, 0), (1.5 / 255, 2),
    (2.5 / 255, 2), (126.5 / 255, 126), (1.5, 255), (-0.5, 0), (1.0, 255), (0.0, 0),
]


@pytest.mark.parametrize("value,expected", FLOAT_TO_UNORM8)
def test_float_to_unorm8_matches_softpipe(value, expected):
    # spec 2.14.9 / 4.1: colour conversion to fixed point; ties as softpipe.
    fb = Framebuffer(1, 1)
    one(fb, (value,) * 4, FragmentOpsParams())
    assert tuple(fb.color[0, 0]) == (expected,) * 4
    clear_buffers(fb, color=(value,) * 4)
    assert tuple(fb.color[0, 0]) == (expected,) * 4


def test_unorm8_round_trip_is_identity():
    # Writing u/255 stores u for every u (destination reload is exact).
    fb = Framebuffer(256, 1)
    vals = np.arange(256) / 255.0
    frag(fb, np.arange(256), np.zeros(256), np.zeros(256), np.repeat(vals, 4), FragmentOpsParams())
    assert np.array_equal(fb.color[0, :, 0], np.arange(256))


# Fragment depth -> stored 24-bit value: truncation of f32(z) * 16777215.0f
# (the softpipe values for a quad drawn at this depth).
FRAGMENT_DEPTH = [
    (0.5, 8388607), (0.25, 4194303), (0.3, 5033164), (0.1, 1677721), (0.7, 11744050),
    (1.0, 16777215), (0.0, 0), (0.999, 16760438),
]


@pytest.mark.parametrize("z,expected", FRAGMENT_DEPTH)
def test_fragment_depth_conversion_matches_softpipe(z, expected):
    # spec 2.11.1 / 4.1.6: window z to fixed point.
    fb = Framebuffer(1, 1)
    one(fb, (1, 1, 1, 1), FragmentOpsParams(depth_func=CF.ALWAYS), z=z)
    assert int(fb.depth[0, 0]) == expected
    assert int(fragment_depth_to_uint24(z)) == expected


def test_fragment_depth_is_clamped():
    assert list(fragment_depth_to_uint24([-0.5, 1.5])) == [0, DEPTH_MAX]


# glClearDepth(d): a full clear rounds (util_pack_z); a scissored clear is a
# quad in Mesa's state tracker and stores the fragment value.
CLEAR_DEPTH = [
    (0.5, 8388608, 8388607), (0.25, 4194304, 4194303), (0.1, 1677722, 1677721),
    (0.3, 5033164, None), (0.7, 11744050, None), (0.123456789, 2071261, 2071260),
]


@pytest.mark.parametrize("d,full,scissored", CLEAR_DEPTH)
def test_clear_depth_values_match_softpipe(d, full, scissored):
    # spec 4.2.3
    fb = Framebuffer(8, 8)
    clear_buffers(fb, depth=d)
    assert np.all(fb.depth == full)
    if scissored is not None:
        fb.depth[:] = DEPTH_MAX
        clear_buffers(fb, depth=d, scissor=(2, 2, 4, 4))
        assert np.all(fb.depth[2:6, 2:6] == scissored)
        assert fb.depth[0, 0] == DEPTH_MAX


def test_clear_depth_with_partial_stencil_mask_uses_quad_value():
    # Measured: depth + stencil cleared with stencil mask 0x0F -> quad path.
    fb = Framebuffer(4, 4)
    clear_buffers(fb, depth=0.5, stencil=3, stencil_mask=0x0F)
    assert np.all(fb.depth == 8388607)
    fb2 = Framebuffer(4, 4)
    clear_buffers(fb2, color=(0, 0, 0, 0), depth=0.5, color_mask=(True, False, True, True))
    assert np.all(fb2.depth == 8388608)
    fb3 = Framebuffer(4, 4)
    clear_buffers(fb3, depth=0.5, scissor=(-5, -5, 20, 20))  # covers all: no quad
    assert np.all(fb3.depth == 8388608)


# ---------------------------------------------------------------------------
# Depth test (spec 4.1.6)
# ---------------------------------------------------------------------------

# stored depth 0.5 (fragment value), fragment at z: pass?
DEPTH_FUNCS = {
    CF.NEVER: (False, False, False),
    CF.LESS: (True, False, False),
    CF.EQUAL: (False, True, False),
    CF.LEQUAL: (True, True, False),
    CF.GREATER: (False, False, True),
    CF.NOTEQUAL: (True, False, True),
    CF.GEQUAL: (False, True, True),
    CF.ALWAYS: (True, True, True),
}


@pytest.mark.parametrize("func", list(CF))
def test_depth_compare_functions(func):
    for z, expected in zip((0.25, 0.5, 0.75), DEPTH_FUNCS[func]):
        fb = Framebuffer(1, 1)
        fb.depth[0, 0] = fragment_depth_to_uint24(0.5)
        one(fb, (1, 1, 1, 1), FragmentOpsParams(depth_func=func), z=z)
        assert (fb.color[0, 0, 0] == 255) == expected, (func, z)
        stored = fragment_depth_to_uint24(z if expected else 0.5)
        assert fb.depth[0, 0] == stored


def test_depth_mask_false_tests_but_does_not_write():
    fb = Framebuffer(1, 1)
    one(fb, (1, 1, 1, 1), FragmentOpsParams(depth_func=CF.LESS, depth_mask=False), z=0.25)
    assert fb.color[0, 0, 0] == 255 and fb.depth[0, 0] == DEPTH_MAX
    one(fb, (0, 0, 0, 0), FragmentOpsParams(depth_func=CF.LESS, depth_mask=False), z=1.0)
    assert fb.color[0, 0, 0] == 255  # 1.0 is not less than the stored 1.0


def test_depth_test_disabled_writes_no_depth():
    # spec 4.1.6: with the depth test disabled the depth buffer is not updated.
    fb = Framebuffer(1, 1)
    one(fb, (1, 1, 1, 1), FragmentOpsParams(depth_func=None, depth_mask=True), z=0.25)
    assert fb.color[0, 0, 0] == 255 and fb.depth[0, 0] == DEPTH_MAX


def test_two_fragments_at_one_pixel_in_order():
    # spec 4.1: the second fragment sees the first.
    fb = Framebuffer(2, 1)
    p = FragmentOpsParams(depth_func=CF.LESS)
    frag(fb, [0, 0, 1, 1], [0, 0, 0, 0], [0.5, 0.25, 0.25, 0.5],
         [(1, 0, 0, 1), (0, 1, 0, 1), (1, 0, 0, 1), (0, 1, 0, 1)], p)
    assert tuple(fb.color[0, 0]) == (0, 255, 0, 255)  # nearer second wins
    assert tuple(fb.color[0, 1]) == (255, 0, 0, 255)  # farther second loses
    fb = Framebuffer(1, 1)
    frag(fb, [0, 0], [0, 0], [0, 0], [(0.2, 0.2, 0.2, 1), (0.6, 0.6, 0.6, 0.5)],
         FragmentOpsParams(blend=BLEND_OVER))
    assert fb.color[0, 0, 0] == u8(0.6 * 0.5 + 0.2 * 0.5)


# ---------------------------------------------------------------------------
# Alpha test (spec 4.1.4)
# ---------------------------------------------------------------------------

ALPHA_FUNCS = {  # fragment alpha 0.25, 0.5, 0.75 against ref 0.5
    CF.NEVER: (False, False, False),
    CF.LESS: (True, False, False),
    CF.EQUAL: (False, True, False),
    CF.LEQUAL: (True, True, False),
    CF.GREATER: (False, False, True),
    CF.NOTEQUAL: (True, False, True),
    CF.GEQUAL: (False, True, True),
    CF.ALWAYS: (True, True, True),
}


@pytest.mark.parametrize("func", list(CF))
def test_alpha_compare_functions(func):
    for a, expected in zip((0.25, 0.5, 0.75), ALPHA_FUNCS[func]):
        fb = Framebuffer(1, 1)
        one(fb, (1, 1, 1, a), FragmentOpsParams(alpha_test=(func, 0.5)))
        assert (fb.color[0, 0, 0] == 255) == expected, (func, a)


# Measured on softpipe: the comparison is in float, not quantised to 8 bits.
ALPHA_FLOAT = [(CF.LESS, 0.5, 0.5001, True), (CF.EQUAL, 0.5, 0.5001, False),
               (CF.GREATER, 0.5, 0.4999, True), (CF.EQUAL, 0.3, 0.3, True),
               (CF.GEQUAL, 1.0, 1.0, True), (CF.LESS, 0.999, 1.0, True)]


@pytest.mark.parametrize("func,a,ref,passes", ALPHA_FLOAT)
def test_alpha_test_compares_floats(func, a, ref, passes):
    fb = Framebuffer(1, 1)
    one(fb, (1, 1, 1, a), FragmentOpsParams(alpha_test=(func, ref)))
    assert (fb.color[0, 0, 0] == 255) == passes


def test_alpha_reference_is_clamped():
    # spec 4.1.4 clamps the reference to [0, 1] (llvmpipe does; softpipe
    # 22.3 does not -- a documented deviation).
    fb = Framebuffer(1, 1)
    one(fb, (1, 1, 1, 1.0), FragmentOpsParams(alpha_test=(CF.EQUAL, 1.5)))
    assert fb.color[0, 0, 0] == 255
    fb = Framebuffer(1, 1)
    one(fb, (1, 1, 1, 0.0), FragmentOpsParams(alpha_test=(CF.EQUAL, -0.5)))
    assert fb.color[0, 0, 0] == 255


# ---------------------------------------------------------------------------
# Blending (spec 4.1.8, table 4.2)
# ---------------------------------------------------------------------------

SRC = (0.8, 0.6, 0.4, 0.55)
DST_U8 = (51, 102, 153, 204)  # exactly 0.2, 0.4, 0.6, 0.8
CONST = (0.3, 0.7, 0.1, 0.9)
# factor -> (RGB factor, alpha factor) for SRC, DST, CONST above, by hand.
FACTORS = {
    BF.ZERO: ((0, 0, 0), 0),
    BF.ONE: ((1, 1, 1), 1),
    BF.SRC_COLOR: ((0.8, 0.6, 0.4), 0.55),
    BF.ONE_MINUS_SRC_COLOR: ((0.2, 0.4, 0.6), 0.45),
    BF.DST_COLOR: ((0.2, 0.4, 0.6), 0.8),
    BF.ONE_MINUS_DST_COLOR: ((0.8, 0.6, 0.4), 0.2),
    BF.SRC_ALPHA: ((0.55, 0.55, 0.55), 0.55),
    BF.ONE_MINUS_SRC_ALPHA: ((0.45, 0.45, 0.45), 0.45),
    BF.DST_ALPHA: ((0.8, 0.8, 0.8), 0.8),
    BF.ONE_MINUS_DST_ALPHA: ((0.2, 0.2, 0.2), 0.2),
    BF.CONSTANT_COLOR: ((0.3, 0.7, 0.1), 0.9),
    BF.ONE_MINUS_CONSTANT_COLOR: ((0.7, 0.3, 0.9), 0.1),
    BF.CONSTANT_ALPHA: ((0.9, 0.9, 0.9), 0.9),
    BF.ONE_MINUS_CONSTANT_ALPHA: ((0.1, 0.1, 0.1), 0.1),
    BF.SRC_ALPHA_SATURATE: ((0.2, 0.2, 0.2), 1),  # min(As, 1 - Ad) = 0.2; alpha 1
}


def _blend_one(params):
    fb = Framebuffer(1, 1)
    fb.color[0, 0] = DST_U8
    one(fb, SRC, FragmentOpsParams(blend=params))
    return tuple(int(v) for v in fb.color[0, 0])


@pytest.mark.parametrize("factor", list(BF))
def test_blend_source_factor(factor):
    rgb, a = FACTORS[factor]
    got = _blend_one(BlendParams(factor, BF.ZERO, factor, BF.ZERO, color=CONST))
    assert got == tuple(u8(s * f) for s, f in zip(SRC, (*rgb, a)))


@pytest.mark.parametrize("factor", list(BF)[:-1])  # SATURATE is source-only in GL 1.x
def test_blend_destination_factor(factor):
    rgb, a = FACTORS[factor]
    dst = [c / 255 for c in DST_U8]
    got = _blend_one(BlendParams(BF.ZERO, factor, BF.ZERO, factor, color=CONST))
    assert got == tuple(u8(d * f) for d, f in zip(dst, (*rgb, a)))


EQUATIONS = {  # source term S*1, destination term D*1 (MIN/MAX ignore factors)
    BE.ADD: lambda s, d: s + d,
    BE.SUBTRACT: lambda s, d: s - d,
    BE.REVERSE_SUBTRACT: lambda s, d: d - s,
    BE.MIN: min,
    BE.MAX: max,
}


@pytest.mark.parametrize("eq", list(BE))
def test_blend_equations(eq):
    dst = [c / 255 for c in DST_U8]
    # ZERO factors: MIN and MAX must ignore them; for the others use ONE.
    f = BF.ZERO if eq in (BE.MIN, BE.MAX) else BF.ONE
    got = _blend_one(BlendParams(f, f, f, f, eq, eq))
    assert got == tuple(u8(EQUATIONS[eq](s, d)) for s, d in zip(SRC, dst))


def test_blend_separate_equations_and_clamped_constant():
    # Alpha uses its own equation; glBlendColor is clamped to [0, 1].
    got = _blend_one(BlendParams(BF.CONSTANT_COLOR, BF.ZERO, BF.ONE, BF.ONE,
                                 BE.ADD, BE.REVERSE_SUBTRACT, color=(2.0, -1.0, 0.5, 1.5)))
    assert got == (u8(0.8), 0, u8(0.2), u8(0.8 - 0.55))


def test_blend_clamps_source_and_result():
    fb = Framebuffer(1, 1)
    fb.color[0, 0] = (200, 200, 200, 200)
    one(fb, (1.5, -0.5, 0.5, 2.0), FragmentOpsParams(blend=BlendParams(BF.ONE, BF.ONE, BF.ONE, BF.ONE)))
    assert tuple(fb.color[0, 0]) == (255, 200, 255, 255)


# Measured on softpipe: glBlendFuncSeparate(rgb src, rgb dst, alpha src,
# alpha dst), glBlendEquationSeparate(rgb, alpha), glBlendColor(const); the
# destination was written as unorm8 and flushed (glReadPixels), then one
# point of colour src drawn.  Rows are (src floats, dst unorm8, result).
SOFTPIPE_BLEND_TABLE = [
    # ZERO ONE_MINUS_SRC_ALPHA / ZERO ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('ZERO ONE_MINUS_SRC_ALPHA ZERO ONE_MINUS_SRC_ALPHA ADD ADD', (0.966, 0.441, 0.007, 0.911), [
        ((0.9393, 0.5822, 0.6716, 0.0839), (9, 36, 2, 170), (8, 33, 2, 156)),
        ((0.7665, 0.2368, 0.0308, 0.7888), (73, 242, 193, 85), (15, 51, 41, 18)),
        ((0.3461, 0.6233, 0.6158, 0.1486), (27, 39, 254, 83), (23, 33, 216, 71)),
        ((0.1831, 0.1144, 0.0146, 0.4868), (38, 110, 73, 13), (20, 56, 37, 7)),
        ((0.9649, 0.0646, 0.5411, 0.4659), (177, 56, 72, 156), (95, 30, 38, 83)),
        ((0.6015, 0.0889, 0.579, 0.2696), (232, 20, 213, 141), (169, 15, 156, 103)),
        ((0.5564, 0.6446, 0.481, 0.3552), (20, 90, 139, 79), (13, 58, 90, 51)),
        ((0.2492, 0.9335, 0.4534, 0.5302), (153, 79, 237, 21), (72, 37, 111, 10)),
    ]),
    # ONE ONE_MINUS_SRC_ALPHA / ONE ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('ONE ONE_MINUS_SRC_ALPHA ONE ONE_MINUS_SRC_ALPHA ADD ADD', (0.563, 0.764, 0.496, 0.583), [
        ((0.4681, 0.0453, 0.933, 0.8702), (109, 24, 146, 19), (134, 15, 255, 224)),
        ((0.5949, 0.17, 0.7335, 0.5192), (112, 44, 162, 156), (206, 65, 255, 207)),
        ((0.4379, 0.275, 0.7777, 0.4163), (235, 33, 131, 37), (249, 89, 255, 128)),
        ((0.7691, 0.9391, 0.1031, 0.8406), (218, 103, 51, 203), (231, 255, 34, 247)),
        ((0.3768, 0.8168, 0.2555, 0.1914), (99, 235, 120, 184), (176, 255, 162, 198)),
        ((0.1082, 0.7001, 0.9634, 0.5804), (105, 215, 89, 104), (72, 255, 255, 192)),
        ((0.943, 0.9719, 0.8479, 0.9837), (154, 30, 180, 78), (243, 248, 219, 252)),
        ((0.3235, 0.787, 0.7207, 0.0785), (255, 241, 170, 71), (255, 255, 255, 85)),
    ]),
    # SRC_COLOR ONE_MINUS_SRC_ALPHA / SRC_COLOR ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('SRC_COLOR ONE_MINUS_SRC_ALPHA SRC_COLOR ONE_MINUS_SRC_ALPHA ADD ADD', (0.131, 0.625, 0.925, 0.842), [
        ((0.0697, 0.3253, 0.0017, 0.6747), (225, 119, 251, 84), (74, 66, 82, 143)),
        ((0.6383, 0.7579, 0.1483, 0.217), (194, 157, 1, 37), (255, 255, 6, 41)),
        ((0.4328, 0.7367, 0.2071, 0.8228), (245, 202, 152, 219), (91, 174, 38, 211)),
        ((0.3812, 0.8743, 0.96, 0.5375), (245, 95, 205, 244), (150, 239, 255, 187)),
        ((0.9211, 0.422, 0.6853, 0.8469), (80, 144, 189, 177), (229, 67, 149, 210)),
        ((0.8388, 0.0929, 0.2603, 0.4103), (105, 86, 234, 242), (241, 53, 155, 186)),
        ((0.8578, 0.2767, 0.1137, 0.3753), (14, 239, 53, 13), (196, 169, 36, 44)),
        ((0.2139, 0.7162, 0.5875, 0.0525), (187, 243, 33, 71), (189, 255, 119, 68)),
    ]),
    # ONE_MINUS_SRC_COLOR ONE_MINUS_SRC_ALPHA / ONE_MINUS_SRC_COLOR ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('ONE_MINUS_SRC_COLOR ONE_MINUS_SRC_ALPHA ONE_MINUS_SRC_COLOR ONE_MINUS_SRC_ALPHA ADD ADD', (0.888, 0.895, 0.332, 0.349), [
        ((0.753, 0.2897, 0.6815, 0.5831), (156, 133, 248, 112), (112, 108, 159, 109)),
        ((0.5629, 0.9516, 0.5625, 0.5092), (178, 42, 9, 169), (150, 32, 67, 147)),
        ((0.7496, 0.0725, 0.6936, 0.204), (117, 83, 244, 255), (141, 83, 248, 244)),
        ((0.5103, 0.914, 0.458, 0.085), (71, 34, 74, 124), (129, 51, 131, 133)),
        ((0.5273, 0.5825, 0.1196, 0.2453), (84, 201, 167, 66), (127, 214, 153, 97)),
        ((0.3719, 0.8706, 0.3945, 0.6646), (228, 20, 190, 35), (136, 35, 125, 69)),
        ((0.0441, 0.2087, 0.1548, 0.313), (188, 209, 22, 36), (140, 186, 48, 80)),
        ((0.3554, 0.9087, 0.9075, 0.8441), (160, 116, 101, 177), (83, 39, 37, 61)),
    ]),
    # DST_COLOR ONE_MINUS_SRC_ALPHA / DST_COLOR ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('DST_COLOR ONE_MINUS_SRC_ALPHA DST_COLOR ONE_MINUS_SRC_ALPHA ADD ADD', (0.94, 0.521, 0.769, 0.59), [
        ((0.9772, 0.0298, 0.806, 0.8283), (146, 4, 160, 136), (168, 1, 156, 136)),
        ((0.4264, 0.3403, 0.4862, 0.7551), (61, 18, 111, 189), (41, 11, 81, 189)),
        ((0.242, 0.9843, 0.0298, 0.7376), (94, 164, 149, 185), (47, 204, 44, 185)),
        ((0.5914, 0.415, 0.0747, 0.0178), (139, 90, 233, 86), (219, 126, 246, 86)),
        ((0.7753, 0.8349, 0.6052, 0.5476), (1, 209, 122, 98), (1, 255, 129, 98)),
        ((0.1415, 0.9703, 0.6743, 0.2547), (227, 139, 89, 181), (201, 238, 126, 181)),
        ((0.7432, 0.9385, 0.5999, 0.3616), (209, 248, 246, 245), (255, 255, 255, 245)),
        ((0.729, 0.2884, 0.4082, 0.3679), (227, 190, 52, 205), (255, 175, 54, 205)),
    ]),
    # ONE_MINUS_DST_COLOR ONE_MINUS_SRC_ALPHA / ONE_MINUS_DST_COLOR ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('ONE_MINUS_DST_COLOR ONE_MINUS_SRC_ALPHA ONE_MINUS_DST_COLOR ONE_MINUS_SRC_ALPHA ADD ADD', (0.834, 0.127, 0.784, 0.488), [
        ((0.5464, 0.1318, 0.7697, 0.239), (217, 165, 174, 157), (186, 137, 195, 143)),
        ((0.6985, 0.3353, 0.9566, 0.7115), (222, 85, 192, 202), (87, 82, 116, 96)),
        ((0.355, 0.548, 0.1883, 0.4729), (4, 148, 145, 162), (91, 137, 97, 129)),
        ((0.9311, 0.929, 0.3195, 0.4416), (127, 79, 99, 231), (190, 208, 105, 140)),
        ((0.5249, 0.5392, 0.9896, 0.0859), (227, 213, 172, 137), (222, 217, 239, 135)),
        ((0.1975, 0.6077, 0.3359, 0.3778), (222, 200, 132, 252), (145, 158, 123, 158)),
        ((0.6949, 0.1996, 0.0294, 0.9708), (161, 126, 146, 80), (70, 29, 7, 172)),
        ((0.316, 0.0998, 0.0557, 0.6796), (83, 210, 80, 17), (81, 72, 35, 167)),
    ]),
    # SRC_ALPHA ONE_MINUS_SRC_ALPHA / SRC_ALPHA ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('SRC_ALPHA ONE_MINUS_SRC_ALPHA SRC_ALPHA ONE_MINUS_SRC_ALPHA ADD ADD', (0.233, 0.959, 0.921, 0.354), [
        ((0.5439, 0.4301, 0.4443, 0.5499), (68, 136, 220, 241), (107, 122, 161, 186)),
        ((0.7799, 0.7182, 0.7174, 0.0708), (142, 161, 85, 33), (146, 163, 92, 32)),
        ((0.2444, 0.6465, 0.7137, 0.4855), (224, 117, 226, 127), (146, 140, 205, 125)),
        ((0.7795, 0.9567, 0.6925, 0.8324), (34, 136, 79, 140), (171, 226, 160, 200)),
        ((0.3273, 0.8175, 0.5184, 0.8056), (74, 201, 111, 102), (82, 207, 128, 185)),
        ((0.6823, 0.3027, 0.7701, 0.7997), (74, 108, 175, 211), (154, 83, 192, 205)),
        ((0.5011, 0.1428, 0.3754, 0.1771), (0, 177, 97, 114), (23, 152, 97, 102)),
        ((0.1369, 0.3014, 0.4885, 0.8012), (8, 9, 185, 225), (30, 63, 137, 208)),
    ]),
    # ONE_MINUS_SRC_ALPHA ONE_MINUS_SRC_ALPHA / ONE_MINUS_SRC_ALPHA ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('ONE_MINUS_SRC_ALPHA ONE_MINUS_SRC_ALPHA ONE_MINUS_SRC_ALPHA ONE_MINUS_SRC_ALPHA ADD ADD', (0.236, 0.763, 0.414, 0.497), [
        ((0.3317, 0.9146, 0.5829, 0.2493), (176, 30, 140, 9), (196, 198, 217, 54)),
        ((0.5869, 0.5762, 0.7199, 0.4848), (23, 210, 246, 15), (89, 184, 221, 71)),
        ((0.4689, 0.0171, 0.2921, 0.5668), (147, 93, 118, 250), (115, 42, 83, 171)),
        ((0.9237, 0.4523, 0.8563, 0.2449), (31, 150, 124, 228), (201, 200, 255, 219)),
        ((0.4192, 0.0421, 0.3916, 0.9577), (234, 89, 134, 82), (14, 4, 10, 14)),
        ((0.178, 0.1741, 0.0724, 0.7858), (213, 159, 4, 149), (55, 44, 5, 75)),
        ((0.3685, 0.1705, 0.758, 0.8037), (166, 105, 94, 16), (51, 29, 56, 43)),
        ((0.5126, 0.033, 0.2682, 0.5018), (157, 255, 9, 217), (143, 131, 39, 172)),
    ]),
    # DST_ALPHA ONE_MINUS_SRC_ALPHA / DST_ALPHA ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('DST_ALPHA ONE_MINUS_SRC_ALPHA DST_ALPHA ONE_MINUS_SRC_ALPHA ADD ADD', (0.162, 0.647, 0.62, 0.869), [
        ((0.9551, 0.08, 0.577, 0.419), (5, 180, 18, 110), (108, 113, 74, 110)),
        ((0.8965, 0.9837, 0.7081, 0.038), (55, 228, 91, 21), (72, 240, 102, 21)),
        ((0.8013, 0.9459, 0.5243, 0.4059), (136, 204, 158, 16), (94, 136, 102, 16)),
        ((0.5555, 0.5176, 0.6518, 0.5181), (172, 175, 108, 44), (107, 107, 81, 44)),
        ((0.5361, 0.6553, 0.1002, 0.0898), (124, 50, 153, 8), (117, 51, 140, 8)),
        ((0.6957, 0.1254, 0.8556, 0.0725), (34, 43, 14, 152), (137, 59, 143, 152)),
        ((0.6443, 0.9616, 0.834, 0.4819), (176, 220, 9, 200), (220, 255, 171, 200)),
        ((0.8481, 0.7702, 0.0637, 0.6027), (233, 44, 111, 40), (126, 48, 47, 40)),
    ]),
    # ONE_MINUS_DST_ALPHA ONE_MINUS_SRC_ALPHA / ONE_MINUS_DST_ALPHA ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('ONE_MINUS_DST_ALPHA ONE_MINUS_SRC_ALPHA ONE_MINUS_DST_ALPHA ONE_MINUS_SRC_ALPHA ADD ADD', (0.348, 0.335, 0.388, 0.695), [
        ((0.0312, 0.1337, 0.3583, 0.7447), (133, 159, 127, 151), (37, 54, 70, 116)),
        ((0.0964, 0.2662, 0.1585, 0.6186), (85, 79, 233, 29), (54, 90, 125, 151)),
        ((0.5602, 0.4937, 0.0822, 0.7893), (133, 214, 188, 25), (157, 159, 59, 187)),
        ((0.751, 0.6742, 0.8388, 0.4205), (178, 4, 19, 101), (219, 106, 140, 123)),
        ((0.3149, 0.5417, 0.6245, 0.5745), (156, 97, 243, 198), (84, 72, 139, 117)),
        ((0.7086, 0.1712, 0.4325, 0.4996), (144, 161, 196, 212), (103, 88, 117, 128)),
        ((0.1397, 0.5009, 0.4761, 0.5757), (139, 228, 28, 171), (71, 139, 52, 121)),
        ((0.3052, 0.2769, 0.1429, 0.1314), (131, 99, 161, 48), (177, 143, 169, 69)),
    ]),
    # CONSTANT_COLOR ONE_MINUS_SRC_ALPHA / CONSTANT_COLOR ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('CONSTANT_COLOR ONE_MINUS_SRC_ALPHA CONSTANT_COLOR ONE_MINUS_SRC_ALPHA ADD ADD', (0.403, 0.365, 0.427, 0.389), [
        ((0.9416, 0.6748, 0.2569, 0.9323), (230, 46, 84, 233), (112, 66, 34, 108)),
        ((0.6076, 0.4543, 0.359, 0.5084), (251, 24, 29, 154), (186, 54, 53, 126)),
        ((0.9365, 0.1831, 0.3771, 0.4542), (108, 194, 67, 210), (155, 123, 78, 160)),
        ((0.9184, 0.834, 0.7794, 0.1326), (36, 96, 78, 148), (126, 161, 153, 142)),
        ((0.3755, 0.9253, 0.411, 0.6091), (190, 149, 92, 223), (113, 144, 81, 148)),
        ((0.2541, 0.3265, 0.442, 0.3138), (240, 26, 123, 244), (191, 48, 133, 199)),
        ((0.6626, 0.6254, 0.8104, 0.7204), (200, 49, 81, 27), (124, 72, 111, 79)),
        ((0.5601, 0.1763, 0.4495, 0.7596), (58, 49, 75, 66), (72, 28, 67, 91)),
    ]),
    # ONE_MINUS_CONSTANT_COLOR ONE_MINUS_SRC_ALPHA / ONE_MINUS_CONSTANT_COLOR ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('ONE_MINUS_CONSTANT_COLOR ONE_MINUS_SRC_ALPHA ONE_MINUS_CONSTANT_COLOR ONE_MINUS_SRC_ALPHA ADD ADD', (0.124, 0.37, 0.105, 0.562), [
        ((0.0813, 0.993, 0.1349, 0.3787), (213, 54, 165, 69), (150, 193, 133, 85)),
        ((0.613, 0.7292, 0.686, 0.7992), (201, 137, 246, 21), (177, 145, 206, 93)),
        ((0.634, 0.4491, 0.0638, 0.048), (192, 3, 208, 14), (255, 75, 213, 19)),
        ((0.6936, 0.6307, 0.4016, 0.3749), (113, 32, 32, 190), (226, 121, 112, 161)),
        ((0.6646, 0.4938, 0.3051, 0.9455), (186, 250, 20, 30), (159, 93, 71, 107)),
        ((0.8084, 0.1663, 0.3173, 0.0209), (0, 9, 112, 61), (181, 36, 182, 62)),
        ((0.8125, 0.7779, 0.3286, 0.361), (197, 142, 118, 130), (255, 216, 150, 123)),
        ((0.7602, 0.4373, 0.7578, 0.2948), (152, 32, 38, 149), (255, 93, 200, 138)),
    ]),
    # CONSTANT_ALPHA ONE_MINUS_SRC_ALPHA / CONSTANT_ALPHA ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('CONSTANT_ALPHA ONE_MINUS_SRC_ALPHA CONSTANT_ALPHA ONE_MINUS_SRC_ALPHA ADD ADD', (0.333, 0.86, 0.424, 0.994), [
        ((0.9809, 0.4563, 0.5405, 0.3257), (73, 49, 173, 52), (255, 149, 254, 118)),
        ((0.8657, 0.2081, 0.1998, 0.2725), (41, 47, 59, 231), (249, 87, 94, 237)),
        ((0.6536, 0.4114, 0.9477, 0.0306), (16, 103, 206, 203), (181, 204, 255, 205)),
        ((0.0077, 0.4332, 0.0149, 0.8764), (102, 168, 172, 29), (15, 131, 25, 226)),
        ((0.8708, 0.5965, 0.4072, 0.1678), (31, 214, 209, 227), (247, 255, 255, 231)),
        ((0.0883, 0.8856, 0.2353, 0.5816), (114, 227, 231, 185), (70, 255, 156, 225)),
        ((0.2266, 0.0953, 0.0085, 0.6372), (167, 146, 249, 56), (118, 77, 92, 182)),
        ((0.3997, 0.3838, 0.5473, 0.1885), (137, 251, 184, 239), (212, 255, 255, 242)),
    ]),
    # ONE_MINUS_CONSTANT_ALPHA ONE_MINUS_SRC_ALPHA / ONE_MINUS_CONSTANT_ALPHA ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('ONE_MINUS_CONSTANT_ALPHA ONE_MINUS_SRC_ALPHA ONE_MINUS_CONSTANT_ALPHA ONE_MINUS_SRC_ALPHA ADD ADD', (0.325, 0.105, 0.185, 0.79), [
        ((0.1065, 0.4104, 0.2912, 0.8545), (247, 20, 238, 21), (42, 25, 50, 49)),
        ((0.9356, 0.503, 0.5889, 0.2722), (217, 13, 100, 56), (208, 36, 104, 55)),
        ((0.5582, 0.5514, 0.0466, 0.7483), (152, 92, 135, 219), (68, 53, 36, 95)),
        ((0.4443, 0.7768, 0.9475, 0.0549), (81, 149, 252, 35), (100, 182, 255, 36)),
        ((0.0313, 0.0902, 0.3987, 0.3974), (39, 100, 175, 233), (25, 65, 127, 162)),
        ((0.3663, 0.3304, 0.0953, 0.2721), (49, 236, 57, 250), (55, 189, 47, 197)),
        ((0.7135, 0.5942, 0.9258, 0.5431), (254, 200, 144, 149), (154, 123, 115, 97)),
        ((0.14, 0.8862, 0.9582, 0.3635), (37, 214, 114, 17), (31, 184, 124, 30)),
    ]),
    # SRC_ALPHA_SATURATE ONE_MINUS_SRC_ALPHA / ONE ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('SRC_ALPHA_SATURATE ONE_MINUS_SRC_ALPHA ONE ONE_MINUS_SRC_ALPHA ADD ADD', (0.519, 0.511, 0.646, 0.782), [
        ((0.4974, 0.4982, 0.9293, 0.9249), (121, 86, 74, 222), (26, 23, 36, 253)),
        ((0.9729, 0.2478, 0.9828, 0.5404), (252, 68, 162, 86), (250, 65, 210, 177)),
        ((0.1029, 0.8283, 0.0834, 0.7789), (70, 252, 231, 169), (24, 127, 58, 236)),
        ((0.9082, 0.203, 0.6577, 0.699), (176, 89, 116, 107), (187, 57, 132, 210)),
        ((0.304, 0.3976, 0.769, 0.1844), (57, 132, 184, 246), (49, 111, 157, 248)),
        ((0.7227, 0.1947, 0.2468, 0.1231), (145, 106, 200, 41), (150, 99, 183, 67)),
        ((0.8734, 0.7612, 0.2763, 0.2053), (185, 202, 203, 199), (193, 200, 176, 210)),
        ((0.0616, 0.6227, 0.3891, 0.7301), (115, 98, 183, 130), (39, 104, 98, 221)),
    ]),
    # SRC_ALPHA ZERO / SRC_ALPHA ZERO, ADD/ADD
    ('SRC_ALPHA ZERO SRC_ALPHA ZERO ADD ADD', (0.164, 0.582, 0.435, 0.251), [
        ((0.5459, 0.2731, 0.2479, 0.959), (105, 120, 12, 65), (133, 67, 61, 235)),
        ((0.0783, 0.3144, 0.722, 0.6525), (177, 182, 83, 0), (13, 52, 120, 109)),
        ((0.9608, 0.094, 0.0225, 0.4841), (120, 23, 76, 109), (119, 12, 3, 60)),
        ((0.2591, 0.2559, 0.0971, 0.6247), (41, 159, 173, 200), (41, 41, 15, 100)),
        ((0.111, 0.7546, 0.3406, 0.0306), (184, 33, 131, 140), (1, 6, 3, 0)),
        ((0.3042, 0.4659, 0.5695, 0.9586), (182, 199, 67, 42), (74, 114, 139, 234)),
        ((0.4247, 0.1107, 0.1648, 0.7387), (16, 125, 127, 18), (80, 21, 31, 139)),
        ((0.7005, 0.3501, 0.5616, 0.0229), (77, 49, 218, 239), (4, 2, 3, 0)),
    ]),
    # SRC_ALPHA ONE / SRC_ALPHA ONE, ADD/ADD
    ('SRC_ALPHA ONE SRC_ALPHA ONE ADD ADD', (0.522, 0.9, 0.579, 0.84), [
        ((0.8294, 0.5898, 0.4362, 0.3012), (232, 190, 155, 48), (255, 235, 189, 71)),
        ((0.3128, 0.6123, 0.733, 0.7246), (227, 58, 147, 183), (255, 171, 255, 255)),
        ((0.1783, 0.5596, 0.358, 0.4476), (255, 86, 96, 27), (255, 150, 137, 78)),
        ((0.95, 0.9965, 0.5238, 0.9202), (194, 181, 172, 20), (255, 255, 255, 236)),
        ((0.4475, 0.6073, 0.7644, 0.2477), (180, 140, 236, 115), (208, 178, 255, 131)),
        ((0.1176, 0.5241, 0.2141, 0.9933), (232, 10, 17, 255), (255, 143, 71, 255)),
        ((0.6005, 0.6614, 0.2639, 0.1122), (53, 163, 61, 108), (70, 182, 69, 111)),
        ((0.8202, 0.9352, 0.372, 0.0986), (132, 176, 219, 97), (153, 200, 228, 99)),
    ]),
    # SRC_ALPHA SRC_COLOR / SRC_ALPHA SRC_COLOR, ADD/ADD
    ('SRC_ALPHA SRC_COLOR SRC_ALPHA SRC_COLOR ADD ADD', (0.032, 0.542, 0.75, 0.78), [
        ((0.3694, 0.3983, 0.8502, 0.3191), (169, 244, 217, 120), (92, 130, 254, 64)),
        ((0.182, 0.4205, 0.0149, 0.4768), (31, 65, 210, 206), (28, 78, 5, 156)),
        ((0.5172, 0.5755, 0.3424, 0.9509), (212, 133, 168, 57), (235, 216, 141, 255)),
        ((0.6515, 0.5421, 0.3623, 0.7242), (217, 94, 9, 146), (255, 151, 70, 239)),
        ((0.1835, 0.7721, 0.941, 0.6895), (207, 4, 246, 39), (70, 139, 255, 148)),
        ((0.1609, 0.6993, 0.9611, 0.8835), (140, 86, 255, 142), (59, 218, 255, 255)),
        ((0.9372, 0.8237, 0.3437, 0.5921), (88, 25, 195, 201), (224, 145, 119, 208)),
        ((0.5305, 0.1049, 0.9151, 0.4926), (31, 23, 174, 163), (83, 16, 255, 142)),
    ]),
    # SRC_ALPHA ONE_MINUS_SRC_COLOR / SRC_ALPHA ONE_MINUS_SRC_COLOR, ADD/ADD
    ('SRC_ALPHA ONE_MINUS_SRC_COLOR SRC_ALPHA ONE_MINUS_SRC_COLOR ADD ADD', (0.053, 0.727, 0.219, 0.398), [
        ((0.5007, 0.1407, 0.4075, 0.1975), (131, 25, 167, 50), (91, 29, 119, 50)),
        ((0.6131, 0.2652, 0.4584, 0.822), (140, 71, 51, 15), (183, 108, 124, 175)),
        ((0.1748, 0.3983, 0.8466, 0.6893), (23, 177, 115, 70), (50, 177, 166, 143)),
        ((0.9877, 0.146, 0.6594, 0.2246), (14, 12, 209, 251), (57, 19, 109, 207)),
        ((0.3964, 0.5856, 0.2389, 0.3237), (168, 176, 79, 252), (134, 121, 80, 197)),
        ((0.978, 0.2095, 0.1302, 0.3344), (77, 237, 128, 178), (85, 205, 122, 147)),
        ((0.5312, 0.6642, 0.3471, 0.3739), (180, 254, 142, 62), (135, 149, 126, 74)),
        ((0.5599, 0.7616, 0.5178, 0.9695), (236, 136, 8, 112), (242, 221, 132, 243)),
    ]),
    # SRC_ALPHA DST_COLOR / SRC_ALPHA DST_COLOR, ADD/ADD
    ('SRC_ALPHA DST_COLOR SRC_ALPHA DST_COLOR ADD ADD', (0.464, 0.515, 0.44, 0.961), [
        ((0.9784, 0.5547, 0.7407, 0.2353), (215, 168, 71, 39), (240, 144, 64, 20)),
        ((0.9765, 0.2759, 0.3107, 0.5007), (36, 48, 230, 176), (130, 44, 247, 185)),
        ((0.5841, 0.5108, 0.1567, 0.0597), (255, 71, 103, 5), (255, 28, 44, 1)),
        ((0.0897, 0.8595, 0.8147, 0.0418), (147, 132, 118, 80), (86, 77, 63, 26)),
        ((0.3823, 0.7791, 0.347, 0.4999), (70, 69, 32, 8), (68, 118, 48, 64)),
        ((0.7154, 0.2567, 0.2054, 0.7771), (254, 221, 126, 83), (255, 242, 103, 181)),
        ((0.7869, 0.5398, 0.8303, 0.4984), (128, 216, 211, 36), (164, 252, 255, 68)),
        ((0.5407, 0.5049, 0.1207, 0.6779), (77, 181, 174, 135), (117, 216, 140, 189)),
    ]),
    # SRC_ALPHA ONE_MINUS_DST_COLOR / SRC_ALPHA ONE_MINUS_DST_COLOR, ADD/ADD
    ('SRC_ALPHA ONE_MINUS_DST_COLOR SRC_ALPHA ONE_MINUS_DST_COLOR ADD ADD', (0.769, 0.155, 0.428, 0.687), [
        ((0.2921, 0.5023, 0.9284, 0.5227), (141, 214, 136, 152), (102, 101, 187, 131)),
        ((0.6602, 0.5521, 0.1468, 0.4292), (91, 82, 148, 159), (131, 116, 78, 107)),
        ((0.3013, 0.7814, 0.6127, 0.1082), (110, 127, 175, 52), (71, 85, 72, 44)),
        ((0.6211, 0.2237, 0.1213, 0.1053), (57, 129, 236, 166), (61, 70, 21, 61)),
        ((0.5779, 0.7376, 0.9802, 0.1359), (202, 156, 217, 27), (62, 86, 66, 29)),
        ((0.6753, 0.7841, 0.7677, 0.2531), (173, 149, 134, 75), (99, 113, 113, 69)),
        ((0.6675, 0.5128, 0.3822, 0.0913), (92, 20, 26, 18), (74, 30, 32, 19)),
        ((0.04, 0.9311, 0.4648, 0.3868), (9, 136, 176, 249), (13, 155, 100, 44)),
    ]),
    # SRC_ALPHA SRC_ALPHA / SRC_ALPHA SRC_ALPHA, ADD/ADD
    ('SRC_ALPHA SRC_ALPHA SRC_ALPHA SRC_ALPHA ADD ADD', (0.186, 0.353, 0.81, 0.1), [
        ((0.847, 0.5648, 0.9612, 0.75), (57, 171, 134, 140), (205, 236, 255, 248)),
        ((0.8654, 0.4485, 0.2965, 0.5787), (235, 38, 153, 34), (255, 88, 132, 105)),
        ((0.606, 0.5854, 0.2135, 0.6096), (134, 76, 182, 13), (176, 137, 144, 103)),
        ((0.016, 0.1336, 0.5005, 0.4334), (190, 33, 22, 10), (84, 29, 65, 52)),
        ((0.0002, 0.5931, 0.9462, 0.2079), (237, 154, 6, 22), (49, 63, 51, 16)),
        ((0.6527, 0.3347, 0.6408, 0.8571), (63, 249, 190, 107), (197, 255, 255, 255)),
        ((0.8615, 0.6382, 0.4138, 0.4607), (94, 160, 76, 21), (145, 149, 84, 64)),
        ((0.7687, 0.0642, 0.6406, 0.6317), (30, 245, 48, 116), (143, 165, 134, 175)),
    ]),
    # SRC_ALPHA ONE_MINUS_SRC_ALPHA / SRC_ALPHA ONE_MINUS_SRC_ALPHA, ADD/ADD
    ('SRC_ALPHA ONE_MINUS_SRC_ALPHA SRC_ALPHA ONE_MINUS_SRC_ALPHA ADD ADD', (0.125, 0.289, 0.8, 0.809), [
        ((0.0182, 0.4568, 0.6992, 0.0706), (108, 139, 174, 189), (101, 137, 174, 177)),
        ((0.2138, 0.0708, 0.7638, 0.0247), (121, 76, 172, 140), (119, 75, 173, 137)),
        ((0.4891, 0.6548, 0.4078, 0.2009), (100, 103, 145, 34), (105, 116, 137, 37)),
        ((0.7337, 0.1703, 0.6597, 0.5834), (251, 9, 37, 126), (214, 29, 114, 139)),
        ((0.0853, 0.3014, 0.356, 0.4169), (219, 8, 162, 178), (137, 37, 132, 148)),
        ((0.299, 0.9584, 0.0795, 0.2974), (70, 215, 53, 149), (72, 224, 43, 127)),
        ((0.5687, 0.7981, 0.642, 0.9385), (43, 187, 27, 77), (139, 202, 155, 229)),
        ((0.1905, 0.8968, 0.2485, 0.9942), (159, 165, 64, 110), (49, 228, 63, 253)),
    ]),
    # SRC_ALPHA DST_ALPHA / SRC_ALPHA DST_ALPHA, ADD/ADD
    ('SRC_ALPHA DST_ALPHA SRC_ALPHA DST_ALPHA ADD ADD', (0.689, 0.373, 0.317, 0.374), [
        ((0.4024, 0.9414, 0.0497, 0.9035), (214, 56, 41, 30), (118, 223, 16, 212)),
        ((0.9622, 0.5209, 0.969, 0.8863), (52, 158, 27, 97), (237, 178, 229, 237)),
        ((0.1057, 0.6958, 0.1488, 0.5231), (236, 212, 88, 68), (77, 149, 43, 88)),
        ((0.5142, 0.1626, 0.4462, 0.5046), (53, 188, 120, 168), (101, 145, 136, 176)),
        ((0.2961, 0.0093, 0.9909, 0.3672), (79, 61, 139, 77), (52, 19, 135, 58)),
        ((0.9748, 0.1043, 0.5334, 0.9648), (118, 194, 11, 122), (255, 118, 136, 255)),
        ((0.5577, 0.3792, 0.0516, 0.444), (52, 112, 2, 240), (112, 148, 8, 255)),
        ((0.001, 0.9792, 0.2031, 0.3856), (87, 232, 157, 151), (52, 234, 113, 127)),
    ]),
    # SRC_ALPHA ONE_MINUS_DST_ALPHA / SRC_ALPHA ONE_MINUS_DST_ALPHA, ADD/ADD
    ('SRC_ALPHA ONE_MINUS_DST_ALPHA SRC_ALPHA ONE_MINUS_DST_ALPHA ADD ADD', (0.794, 0.581, 0.952, 0.839), [
        ((0.3169, 0.7718, 0.0845, 0.6347), (243, 161, 93, 234), (71, 138, 21, 122)),
        ((0.8664, 0.4323, 0.284, 0.64), (125, 207, 101, 5), (255, 255, 145, 109)),
        ((0.2602, 0.8711, 0.8677, 0.7572), (79, 179, 238, 40), (117, 255, 255, 180)),
        ((0.8305, 0.4519, 0.5199, 0.9087), (211, 69, 197, 45), (255, 162, 255, 248)),
        ((0.8262, 0.3313, 0.2907, 0.9033), (84, 100, 215, 93), (244, 140, 204, 255)),
        ((0.1433, 0.7786, 0.2042, 0.6907), (25, 163, 23, 226), (28, 156, 39, 147)),
        ((0.0576, 0.7637, 0.3825, 0.9565), (223, 157, 85, 247), (21, 191, 96, 241)),
        ((0.5954, 0.9914, 0.6194, 0.7093), (125, 46, 73, 191), (139, 191, 130, 176)),
    ]),
    # SRC_ALPHA CONSTANT_COLOR / SRC_ALPHA CONSTANT_COLOR, ADD/ADD
    ('SRC_ALPHA CONSTANT_COLOR SRC_ALPHA CONSTANT_COLOR ADD ADD', (0.227, 0.531, 0.803, 0.637), [
        ((0.6614, 0.1303, 0.3135, 0.486), (133, 208, 23, 139), (112, 127, 57, 149)),
        ((0.2074, 0.9916, 0.5435, 0.3478), (154, 65, 241, 69), (53, 122, 242, 75)),
        ((0.1738, 0.0439, 0.6072, 0.9847), (8, 50, 58, 135), (45, 38, 199, 255)),
        ((0.7811, 0.1232, 0.3677, 0.6502), (124, 212, 139, 51), (158, 133, 173, 140)),
        ((0.175, 0.7922, 0.3409, 0.5302), (107, 10, 67, 14), (48, 112, 100, 81)),
        ((0.1374, 0.3341, 0.1257, 0.5573), (222, 110, 158, 20), (70, 106, 145, 92)),
        ((0.3078, 0.4635, 0.5984, 0.9772), (104, 212, 78, 39), (100, 228, 212, 255)),
        ((0.3218, 0.8207, 0.8257, 0.8311), (47, 69, 19, 196), (79, 211, 190, 255)),
    ]),
    # SRC_ALPHA ONE_MINUS_CONSTANT_COLOR / SRC_ALPHA ONE_MINUS_CONSTANT_COLOR, ADD/ADD
    ('SRC_ALPHA ONE_MINUS_CONSTANT_COLOR SRC_ALPHA ONE_MINUS_CONSTANT_COLOR ADD ADD', (0.403, 0.428, 0.787, 0.969), [
        ((0.7407, 0.4426, 0.5644, 0.1455), (89, 101, 163, 108), (81, 74, 56, 9)),
        ((0.7991, 0.2882, 0.0947, 0.0294), (9, 53, 208, 101), (11, 32, 45, 3)),
        ((0.0418, 0.7969, 0.9362, 0.1529), (170, 20, 6, 87), (103, 43, 38, 9)),
        ((0.7024, 0.9492, 0.0641, 0.679), (64, 253, 250, 193), (160, 255, 64, 124)),
        ((0.8666, 0.2087, 0.6758, 0.7328), (27, 123, 189, 185), (178, 109, 167, 143)),
        ((0.0953, 0.2205, 0.9996, 0.0602), (130, 60, 227, 146), (79, 38, 64, 5)),
        ((0.3852, 0.6675, 0.0577, 0.042), (45, 219, 124, 218), (31, 132, 27, 7)),
        ((0.3315, 0.0755, 0.5943, 0.1191), (93, 155, 177, 242), (66, 91, 56, 11)),
    ]),
    # SRC_ALPHA CONSTANT_ALPHA / SRC_ALPHA CONSTANT_ALPHA, ADD/ADD
    ('SRC_ALPHA CONSTANT_ALPHA SRC_ALPHA CONSTANT_ALPHA ADD ADD', (0.409, 0.604, 0.247, 0.12), [
        ((0.6605, 0.3275, 0.2872, 0.069), (251, 51, 153, 134), (42, 12, 23, 17)),
        ((0.7256, 0.0406, 0.3298, 0.2778), (92, 193, 181, 141), (62, 26, 45, 37)),
        ((0.6984, 0.6233, 0.9005, 0.8027), (243, 226, 192, 68), (172, 155, 207, 172)),
        ((0.9174, 0.5629, 0.4513, 0.2378), (223, 224, 37, 3), (82, 61, 32, 15)),
        ((0.6332, 0.8589, 0.7069, 0.4465), (239, 17, 162, 79), (101, 100, 100, 60)),
        ((0.5441, 0.8951, 0.1109, 0.6637), (59, 86, 156, 214), (99, 162, 37, 138)),
        ((0.846, 0.6193, 0.783, 0.4), (238, 161, 127, 48), (115, 82, 95, 47)),
        ((0.5078, 0.2416, 0.9134, 0.1816), (214, 199, 130, 162), (49, 35, 58, 28)),
    ]),
    # SRC_ALPHA ONE_MINUS_CONSTANT_ALPHA / SRC_ALPHA ONE_MINUS_CONSTANT_ALPHA, ADD/ADD
    ('SRC_ALPHA ONE_MINUS_CONSTANT_ALPHA SRC_ALPHA ONE_MINUS_CONSTANT_ALPHA ADD ADD', (0.452, 0.061, 0.347, 0.483), [
        ((0.0528, 0.1565, 0.89, 0.1484), (55, 216, 110, 52), (30, 118, 91, 32)),
        ((0.7738, 0.8042, 0.9389, 0.8811), (110, 17, 159, 214), (231, 189, 255, 255)),
        ((0.1796, 0.059, 0.3933, 0.8868), (89, 159, 183, 91), (87, 96, 184, 248)),
        ((0.4452, 0.4714, 0.5715, 0.4487), (23, 196, 131, 108), (63, 155, 133, 107)),
        ((0.6371, 0.8754, 0.1065, 0.7347), (97, 185, 195, 191), (170, 255, 121, 236)),
        ((0.854, 0.7027, 0.9612, 0.3571), (65, 134, 32, 85), (111, 133, 104, 76)),
        ((0.9395, 0.6326, 0.8699, 0.1808), (116, 166, 233, 14), (103, 115, 161, 16)),
        ((0.1489, 0.0639, 0.4945, 0.4298), (182, 121, 227, 177), (110, 70, 172, 139)),
    ]),
    # SRC_ALPHA ONE / ONE DST_ALPHA, ADD/ADD
    ('SRC_ALPHA ONE ONE DST_ALPHA ADD ADD', (0.7, 0.78, 0.595, 0.586), [
        ((0.4753, 0.8829, 0.9463, 0.7963), (254, 246, 48, 35), (255, 255, 240, 208)),
        ((0.4136, 0.9801, 0.1334, 0.1226), (202, 166, 231, 152), (215, 197, 235, 122)),
        ((0.3163, 0.3594, 0.8223, 0.4103), (180, 254, 12, 246), (213, 255, 98, 255)),
        ((0.9611, 0.8356, 0.0188, 0.3062), (19, 41, 184, 58), (94, 106, 185, 91)),
        ((0.5384, 0.4146, 0.6155, 0.6478), (40, 193, 205, 222), (129, 255, 255, 255)),
        ((0.7172, 0.1999, 0.9777, 0.0416), (168, 183, 205, 209), (176, 185, 215, 182)),
        ((0.6938, 0.5347, 0.6208, 0.9684), (237, 194, 82, 227), (255, 255, 235, 255)),
        ((0.1516, 0.8559, 0.0108, 0.7943), (43, 50, 60, 21), (74, 223, 62, 204)),
    ]),
    # SRC_ALPHA ONE / ONE DST_ALPHA, SUBTRACT/SUBTRACT
    ('SRC_ALPHA ONE ONE DST_ALPHA SUBTRACT SUBTRACT', (0.988, 0.287, 0.195, 0.718), [
        ((0.9218, 0.8529, 0.2908, 0.2803), (175, 52, 143, 132), (0, 9, 0, 3)),
        ((0.9412, 0.373, 0.7462, 0.814), (182, 143, 162, 172), (13, 0, 0, 92)),
        ((0.079, 0.7223, 0.6357, 0.0921), (137, 233, 201, 148), (0, 0, 0, 0)),
        ((0.1559, 0.6095, 0.8314, 0.3835), (211, 68, 218, 152), (0, 0, 0, 7)),
        ((0.0885, 0.2825, 0.663, 0.5173), (241, 194, 71, 242), (0, 0, 16, 0)),
        ((0.3411, 0.4937, 0.9422, 0.3795), (100, 218, 104, 107), (0, 0, 0, 52)),
        ((0.0581, 0.0344, 0.1121, 0.6674), (160, 4, 12, 185), (0, 2, 7, 36)),
        ((0.131, 0.1131, 0.4614, 0.7726), (242, 135, 144, 189), (0, 0, 0, 57)),
    ]),
    # SRC_ALPHA ONE / ONE DST_ALPHA, REVERSE_SUBTRACT/REVERSE_SUBTRACT
    ('SRC_ALPHA ONE ONE DST_ALPHA REVERSE_SUBTRACT REVERSE_SUBTRACT', (0.46, 0.246, 0.169, 0.877), [
        ((0.8167, 0.1451, 0.9093, 0.6466), (13, 160, 49, 84), (0, 136, 0, 0)),
        ((0.4038, 0.2755, 0.7699, 0.2765), (8, 26, 227, 131), (0, 7, 173, 0)),
        ((0.5558, 0.227, 0.0295, 0.8761), (175, 38, 226, 39), (51, 0, 219, 0)),
        ((0.8896, 0.194, 0.8451, 0.0942), (138, 66, 83, 79), (117, 61, 63, 0)),
        ((0.423, 0.4146, 0.3712, 0.5927), (212, 56, 36, 76), (148, 0, 0, 0)),
        ((0.6423, 0.5825, 0.4089, 0.8365), (140, 46, 24, 254), (3, 0, 0, 40)),
        ((0.5819, 0.6502, 0.8388, 0.0017), (240, 231, 69, 172), (240, 231, 69, 116)),
        ((0.3503, 0.6215, 0.694, 0.6448), (34, 2, 153, 67), (0, 0, 39, 0)),
    ]),
    # SRC_ALPHA ONE / ONE DST_ALPHA, MIN/MIN
    ('SRC_ALPHA ONE ONE DST_ALPHA MIN MIN', (0.995, 0.94, 0.374, 0.79), [
        ((0.9271, 0.5504, 0.2489, 0.6912), (154, 227, 186, 241), (154, 140, 63, 176)),
        ((0.0739, 0.0215, 0.5814, 0.1642), (175, 130, 189, 253), (19, 5, 148, 42)),
        ((0.5358, 0.9538, 0.2336, 0.73), (179, 14, 152, 52), (137, 14, 60, 52)),
        ((0.2334, 0.6809, 0.093, 0.2016), (104, 239, 96, 242), (60, 174, 24, 51)),
        ((0.487, 0.1928, 0.9093, 0.7793), (66, 44, 182, 128), (66, 44, 182, 128)),
        ((0.0961, 0.6638, 0.3263, 0.5476), (28, 154, 97, 183), (25, 154, 83, 140)),
        ((0.8639, 0.0437, 0.7574, 0.3606), (99, 20, 252, 69), (99, 11, 193, 69)),
        ((0.9724, 0.8844, 0.2793, 0.8827), (202, 237, 148, 119), (202, 226, 71, 119)),
    ]),
    # SRC_ALPHA ONE / ONE DST_ALPHA, MAX/MAX
    ('SRC_ALPHA ONE ONE DST_ALPHA MAX MAX', (0.935, 0.646, 0.924, 0.487), [
        ((0.8185, 0.027, 0.4185, 0.5323), (97, 23, 105, 183), (209, 23, 107, 183)),
        ((0.5785, 0.7659, 0.1575, 0.0966), (235, 231, 158, 114), (235, 231, 158, 114)),
        ((0.3251, 0.5201, 0.4334, 0.9545), (220, 24, 127, 77), (220, 133, 127, 243)),
        ((0.8506, 0.6053, 0.6414, 0.5509), (194, 175, 126, 166), (217, 175, 164, 166)),
        ((0.814, 0.7812, 0.4265, 0.5701), (164, 195, 203, 92), (208, 199, 203, 145)),
        ((0.9954, 0.4079, 0.1519, 0.925), (67, 162, 43, 235), (254, 162, 43, 236)),
        ((0.2787, 0.2448, 0.4367, 0.7772), (218, 38, 132, 133), (218, 62, 132, 198)),
        ((0.2473, 0.6298, 0.0103, 0.458), (38, 229, 116, 11), (63, 229, 116, 117)),
    ]),
    # SRC_ALPHA_SATURATE ONE / SRC_ALPHA_SATURATE ZERO, ADD/ADD
    ('SRC_ALPHA_SATURATE ONE SRC_ALPHA_SATURATE ZERO ADD ADD', (0.313, 0.474, 0.511, 0.407), [
        ((0.7263, 0.8639, 0.0209, 0.5346), (44, 112, 250, 59), (143, 230, 253, 136)),
        ((0.3688, 0.9033, 0.0835, 0.7145), (32, 111, 0, 213), (47, 149, 4, 182)),
        ((0.4485, 0.9824, 0.2271, 0.0528), (22, 229, 253, 153), (28, 242, 255, 13)),
        ((0.8272, 0.9163, 0.3979, 0.7934), (146, 57, 17, 54), (255, 241, 97, 202)),
        ((0.718, 0.6848, 0.2301, 0.5602), (27, 70, 175, 99), (130, 168, 208, 143)),
        ((0.6608, 0.3209, 0.201, 0.5647), (252, 112, 79, 221), (255, 123, 86, 144)),
        ((0.9359, 0.3964, 0.4778, 0.0082), (241, 169, 92, 64), (243, 170, 93, 2)),
        ((0.0509, 0.5789, 0.3842, 0.909), (65, 13, 96, 244), (66, 19, 100, 232)),
    ]),
    # DST_COLOR SRC_COLOR / ONE_MINUS_DST_ALPHA ONE, SUBTRACT/REVERSE_SUBTRACT
    ('DST_COLOR SRC_COLOR ONE_MINUS_DST_ALPHA ONE SUBTRACT REVERSE_SUBTRACT', (0.524, 0.523, 0.008, 0.702), [
        ((0.5719, 0.0511, 0.2473, 0.3107), (84, 74, 70, 203), (0, 0, 0, 187)),
        ((0.4673, 0.3588, 0.465, 0.0633), (94, 218, 242, 86), (0, 0, 0, 75)),
        ((0.9896, 0.6822, 0.6609, 0.8721), (19, 45, 174, 147), (0, 0, 0, 53)),
        ((0.3857, 0.5348, 0.1459, 0.7726), (143, 87, 252, 38), (0, 0, 0, 0)),
        ((0.8966, 0.979, 0.4024, 0.3606), (231, 1, 109, 45), (0, 0, 0, 0)),
        ((0.7714, 0.9811, 0.4773, 0.4983), (219, 99, 46, 6), (0, 0, 0, 0)),
        ((0.9994, 0.9989, 0.748, 0.294), (89, 41, 153, 39), (0, 0, 0, 0)),
        ((0.9508, 0.3081, 0.5921, 0.2268), (22, 18, 207, 211), (0, 0, 0, 201)),
    ]),
]


@pytest.mark.parametrize("state,const,rows", SOFTPIPE_BLEND_TABLE, ids=[t[0] for t in SOFTPIPE_BLEND_TABLE])
def test_blend_rounding_matches_softpipe_table(state, const, rows):
    # spec 4.1.8; exact agreement with softpipe's float32 blend and rounding.
    sr, dr, sa, da, er, ea = state.split()
    params = FragmentOpsParams(blend=BlendParams(BF[sr], BF[dr], BF[sa], BF[da], BE[er], BE[ea], const))
    n = len(rows)
    fb = Framebuffer(n, 1)
    fb.color[0] = [d for _, d, _ in rows]
    frag(fb, np.arange(n), np.zeros(n), np.zeros(n), [s for s, _, _ in rows], params)
    assert [tuple(int(v) for v in c) for c in fb.color[0]] == [o for _, _, o in rows]


# ---------------------------------------------------------------------------
# softpipe's float colour tiles (sp_tile_cache.c), measured
# ---------------------------------------------------------------------------

ADD_ONE_ONE = FragmentOpsParams(blend=BlendParams(BF.ONE, BF.ONE, BF.ONE, BF.ONE))


def test_blend_reads_unquantised_clear_colour():
    # glClearColor(0.3) then ONE/ONE + 0.2/255: 76.5 + 0.2 -> 77 on softpipe
    # (a quantised destination would give 76).
    fb = Framebuffer(1, 1)
    clear_buffers(fb, color=(0.3,) * 4)
    one(fb, (0.2 / 255,) * 4, ADD_ONE_ONE)
    assert tuple(fb.color[0, 0]) == (77,) * 4


def test_blend_reads_unquantised_earlier_fragments_until_flush():
    fb = Framebuffer(1, 1)
    clear_buffers(fb, color=(0, 0, 0, 0))
    one(fb, (0.4 / 255,) * 4, ADD_ONE_ONE)
    one(fb, (0.4 / 255,) * 4, ADD_ONE_ONE)
    assert tuple(fb.color[0, 0]) == (1,) * 4  # softpipe: 1 (quantised: 0)
    # Opaque 0.3 (76.5 -> 76), then a flush: the next blend starts from 76.
    clear_buffers(fb, color=(0, 0, 0, 0))
    one(fb, (0.3,) * 4, FragmentOpsParams())
    flush_color_cache(fb)
    one(fb, (0.4 / 255,) * 4, ADD_ONE_ONE)
    assert tuple(fb.color[0, 0]) == (76,) * 4
    # Without the flush: 76.5 + 0.4 -> 77.
    clear_buffers(fb, color=(0, 0, 0, 0))
    one(fb, (0.3,) * 4, FragmentOpsParams())
    one(fb, (0.4 / 255,) * 4, ADD_ONE_ONE)
    assert tuple(fb.color[0, 0]) == (77,) * 4


def test_a_frame_run_without_a_flush_keeps_the_float_shadow():
    """A frame executed before a GL flush point (size limit, occlusion query) still
    writes the float shadow, so a blend in the next execution reads 76.5 (-> 77);
    a frame that ends in a flush and never reads the shadow skips writing it
    (scene.py): the flush drops it anyway (-> 76)."""
    for execute_between, expected in ((True, 77), (False, 76)):
        fb = Framebuffer(1, 1)
        clear_buffers(fb, color=(0, 0, 0, 0))
        one(fb, (0.3,) * 4, FragmentOpsParams())
        if execute_between:
            fb.execute()
        else:
            fb.flush()
        one(fb, (0.4 / 255,) * 4, ADD_ONE_ONE)
        fb.flush()
        assert tuple(fb.color[0, 0]) == (expected,) * 4


def test_a_partial_colour_clear_without_the_shadow_keeps_the_other_channels():
    """A clear of red only, in a frame that skips the float shadow, keeps the
    other channels' 8-bit values: the same bytes as with the shadow kept."""
    images = []
    for keep_shadow in (True, False):
        fb = Framebuffer(2, 2)
        clear_buffers(fb, color=(0.3, 0.6, 0.2, 0.7))
        fo.record_clear(fb, color=(0.9, 0.9, 0.9, 0.9), color_mask=(True, False, False, False))
        if keep_shadow:
            fb.execute()
        fb.flush()
        images.append(fb.color.copy())
    assert np.array_equal(*images)
    assert images[0][0, 0, 0] == kf.float_to_ubyte(np.float32(0.9))


@pytest.mark.parametrize("flush,expected", [(False, (163, 67, 156, 54)), (True, (163, 66, 157, 55))])
def test_twelve_blended_layers_match_softpipe(flush, expected):
    # Clear (0.3, 0.6, 0.9, 0.5), 12 layers of (0.77, 0.13, 0.5, 0.1) with
    # SRC_ALPHA / ONE_MINUS_SRC_ALPHA, with and without glReadPixels between.
    fb = Framebuffer(1, 1)
    clear_buffers(fb, color=(0.3, 0.6, 0.9, 0.5))
    if flush:
        flush_color_cache(fb)
    for _ in range(12):
        one(fb, (0.77, 0.13, 0.5, 0.1), FragmentOpsParams(blend=BLEND_OVER))
        if flush:
            flush_color_cache(fb)
    assert tuple(fb.color[0, 0]) == expected


def test_other_writers_of_the_colour_buffer_flush_the_float_cache():
    """A direct writer of fb.color ends the float shadow first (a flush point)."""
    fb = Framebuffer(1, 1)
    clear_buffers(fb, color=(0.3,) * 4)
    flush_color_cache(fb)
    fb.color[0, 0] = (10, 20, 30, 40)  # e.g. a direct write
    one(fb, (0, 0, 0, 0), ADD_ONE_ONE)
    assert tuple(fb.color[0, 0]) == (10, 20, 30, 40)


# ---------------------------------------------------------------------------
# Colour mask (spec 4.2.2), scissor (4.1.2), pixel ownership (4.1.1)
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("mask", [(True, False, True, False), (False, True, False, True),
                                  (False, False, False, False), (True, True, True, True)])
@pytest.mark.parametrize("blend", [None, BlendParams(BF.ONE, BF.ONE, BF.ONE, BF.ONE)])
def test_color_mask_per_channel(mask, blend):
    fb = Framebuffer(1, 1)
    fb.color[0, 0] = (10, 20, 30, 40)
    one(fb, (0.2, 0.4, 0.6, 0.8), FragmentOpsParams(blend=blend, color_mask=mask))
    src = (51, 102, 153, 204)
    new = [s + (d if blend else 0) for s, d in zip(src, (10, 20, 30, 40))]
    assert tuple(fb.color[0, 0]) == tuple(n if m else d for n, m, d in zip(new, mask, (10, 20, 30, 40)))


def test_color_mask_off_still_updates_depth():
    fb = Framebuffer(1, 1)
    one(fb, (1, 1, 1, 1), FragmentOpsParams(depth_func=CF.LESS, color_mask=(False,) * 4), z=0.25)
    assert fb.color[0, 0, 0] == 0 and fb.depth[0, 0] == fragment_depth_to_uint24(0.25)


def test_scissor_and_pixel_ownership():
    fb = Framebuffer(4, 3)
    xs, ys = np.meshgrid(np.arange(-2, 6), np.arange(-2, 5))
    xs, ys = xs.ravel(), ys.ravel()
    n = xs.size
    frag(fb, xs, ys, np.zeros(n), np.ones((n, 4)), FragmentOpsParams())
    assert np.all(fb.color == 255)  # outside fragments were dropped, no error
    fb = Framebuffer(4, 3)
    frag(fb, xs, ys, np.zeros(n), np.ones((n, 4)),
         FragmentOpsParams(scissor=(1, 1, 2, 5), depth_func=CF.ALWAYS))
    inside = np.zeros((3, 4), bool)
    inside[1:3, 1:3] = True
    assert np.array_equal(fb.color[..., 0] == 255, inside)
    assert np.array_equal(fb.depth == 0, inside)  # scissored fragments write no depth


# ---------------------------------------------------------------------------
# Stencil (spec 4.1.5)
# ---------------------------------------------------------------------------

REF = 0x33
STENCIL_OPS = {  # start value -> result, write mask 0xFF
    StencilOp.KEEP: {0: 0, 1: 1, 254: 254, 255: 255, 0x5A: 0x5A},
    StencilOp.ZERO: {0: 0, 1: 0, 254: 0, 255: 0, 0x5A: 0},
    StencilOp.REPLACE: {0: REF, 1: REF, 254: REF, 255: REF, 0x5A: REF},
    StencilOp.INCR: {0: 1, 1: 2, 254: 255, 255: 255, 0x5A: 0x5B},
    StencilOp.DECR: {0: 0, 1: 0, 254: 253, 255: 254, 0x5A: 0x59},
    StencilOp.INVERT: {0: 255, 1: 254, 254: 1, 255: 0, 0x5A: 0xA5},
    StencilOp.INCR_WRAP: {0: 1, 1: 2, 254: 255, 255: 0, 0x5A: 0x5B},
    StencilOp.DECR_WRAP: {0: 255, 1: 0, 254: 253, 255: 254, 0x5A: 0x59},
}


def _stencil(func=CF.ALWAYS, ref=REF, vmask=0xFF, fail=StencilOp.KEEP, zfail=StencilOp.KEEP,
             zpass=StencilOp.KEEP, wmask=0xFF):
    return StencilParams(func, ref, vmask, int(fail), int(zfail), int(zpass), wmask)


@pytest.mark.parametrize("op", list(StencilOp))
def test_stencil_operations(op):
    starts = list(STENCIL_OPS[op])
    n = len(starts)
    for wmask in (0xFF, 0x0F):
        fb = Framebuffer(n, 1)
        fb.stencil[0] = starts
        frag(fb, np.arange(n), np.zeros(n), np.zeros(n), np.ones((n, 4)),
             FragmentOpsParams(stencil=_stencil(zpass=op, wmask=wmask)))
        want = [(STENCIL_OPS[op][s] & wmask) | (s & ~wmask & 0xFF) for s in starts]
        assert list(fb.stencil[0]) == want


@pytest.mark.parametrize("func", list(CF))
def test_stencil_compare_with_value_mask(func):
    # ref & mask FUNC stencil & mask; ref 0x35, mask 0x0F: ref' = 5.
    stored = [0x14, 0x25, 0xF6]  # masked: 4, 5, 6
    n = len(stored)
    fb = Framebuffer(n, 1)
    fb.stencil[0] = stored
    frag(fb, np.arange(n), np.zeros(n), np.zeros(n), np.ones((n, 4)),
         FragmentOpsParams(stencil=_stencil(func, ref=0x35, vmask=0x0F)))
    # ref' against 4, 5, 6 reads like the depth table with ref' on the left:
    # 5 < 4 False, 5 < 5 False, 5 < 6 True ...
    expected = [bool(v) for v in {
        CF.NEVER: (0, 0, 0), CF.LESS: (0, 0, 1), CF.EQUAL: (0, 1, 0), CF.LEQUAL: (0, 1, 1),
        CF.GREATER: (1, 0, 0), CF.NOTEQUAL: (1, 0, 1), CF.GEQUAL: (1, 1, 0), CF.ALWAYS: (1, 1, 1),
    }[func]]
    assert list(fb.color[0, :, 0] == 255) == expected


def test_stencil_fail_zfail_zpass_routing():
    fb = Framebuffer(3, 1)
    fb.stencil[0] = [7, 7, 7]
    fb.depth[0] = fragment_depth_to_uint24([0.5, 0.5, 0.5])
    st = _stencil(CF.EQUAL, ref=7, fail=StencilOp.ZERO, zfail=StencilOp.INCR,
                  zpass=StencilOp.INVERT)
    fb.stencil[0, 0] = 6  # stencil fails here
    frag(fb, [0, 1, 2], [0, 0, 0], [0.25, 0.75, 0.25], np.ones((3, 4)),
         FragmentOpsParams(stencil=st, depth_func=CF.LESS))
    assert list(fb.stencil[0]) == [0, 8, 0xF8]
    assert list(fb.color[0, :, 0]) == [0, 0, 255]
    # No depth test: zpass applies, depth untouched.
    fb.stencil[0] = 7
    frag(fb, [0, 1, 2], [0, 0, 0], [0.9, 0.9, 0.9], np.ones((3, 4)),
         FragmentOpsParams(stencil=st))
    assert list(fb.stencil[0]) == [0xF8] * 3
    assert list(fb.depth[0]) == [fragment_depth_to_uint24(0.5), fragment_depth_to_uint24(0.5),
                                 fragment_depth_to_uint24(0.25)]


def test_stencil_reference_is_clamped():
    fb = Framebuffer(1, 1)
    frag(fb, [0], [0], [0], [(1, 1, 1, 1)],
         FragmentOpsParams(stencil=_stencil(ref=300, zpass=StencilOp.REPLACE)))
    assert fb.stencil[0, 0] == 255


# ---------------------------------------------------------------------------
# Clears (spec 4.2.3)
# ---------------------------------------------------------------------------

def test_clear_with_masks_and_scissor():
    fb = Framebuffer(6, 4)
    fb.color[:] = (1, 2, 3, 4)
    fb.stencil[:] = 0xF0
    clear_buffers(fb, color=(0.3, 0.3, 0.7, 0.7), depth=0.25, stencil=0x0F,
                  color_mask=(True, False, True, False), stencil_mask=0x3C, scissor=(1, 1, 3, 10))
    box = (slice(1, 4), slice(1, 4))
    assert np.all(fb.color[box] == (76, 2, 178, 4))  # measured: (76, -, 178, -)
    assert np.all(fb.stencil[box] == ((0x0F & 0x3C) | (0xF0 & ~0x3C & 0xFF)))
    assert np.all(fb.depth[box] == fragment_depth_to_uint24(0.25))
    outside = np.ones((4, 6), bool)
    outside[box] = False
    assert np.all(fb.color[outside] == (1, 2, 3, 4))
    assert np.all(fb.stencil[outside] == 0xF0) and np.all(fb.depth[outside] == DEPTH_MAX)


def test_clear_depth_mask_and_none_leave_buffers_alone():
    fb = Framebuffer(2, 2)
    clear_buffers(fb, depth=0.25, depth_mask=False)
    assert np.all(fb.depth == DEPTH_MAX)
    clear_buffers(fb, color=None, depth=None, stencil=None)
    assert np.all(fb.color == 0) and np.all(fb.stencil == 0)


def test_clear_values_are_clamped_and_masked():
    # Measured: glClearColor(1.5, -0.5, 0.5, 2) -> (255, 0, 128, 255);
    # glClearStencil(0x1FF) -> 255.
    fb = Framebuffer(2, 2)
    clear_buffers(fb, color=(1.5, -0.5, 0.5, 2.0), stencil=0x1FF, depth=2.0)
    assert np.all(fb.color == (255, 0, 128, 255))
    assert np.all(fb.stencil == 255) and np.all(fb.depth == DEPTH_MAX)


def test_masked_clear_keeps_masked_channels_exact():
    # A masked clear keeps the unmasked channels' float value for blending.
    fb = Framebuffer(1, 1)
    clear_buffers(fb, color=(0.3, 0.3, 0.3, 0.3))
    clear_buffers(fb, color=(0, 0, 0, 0), color_mask=(False, True, True, True))
    one(fb, (0.2 / 255,) * 4, ADD_ONE_ONE)
    assert tuple(fb.color[0, 0]) == (77, 0, 0, 0)


# ---------------------------------------------------------------------------
# Parallel lanes keep the per-pixel order
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("tile", [2, 4, 64])
def test_tiles_and_threads_keep_the_stream_order(tile):
    """Heavy overlap on an 8x6 buffer: the result is the stream's order whatever
    the tile size and the number of threads (each tile runs its fragments in order)."""
    import numba
    rng = np.random.default_rng(7)
    n = 20000
    xs = rng.integers(-1, 9, n)
    ys = rng.integers(-1, 7, n)
    zs = rng.random(n)
    cs = rng.random((n, 4), dtype=np.float32)
    params = FragmentOpsParams(depth_func=CF.LEQUAL, blend=BLEND_OVER,
                               stencil=_stencil(zpass=StencilOp.INCR_WRAP, zfail=StencilOp.INVERT))
    results = []
    for threads in (1, 2):
        old = numba.get_num_threads()
        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
        try:
            fb = Framebuffer(8, 6, tile=tile)
            frag(fb, xs, ys, zs, cs, params)
        finally:
            numba.set_num_threads(old)
        results.append(fb)
    fb_ser = Framebuffer(8, 6)
    for i in range(0, n, 997):
        frag(fb_ser, xs[i:i + 997], ys[i:i + 997], zs[i:i + 997], cs[i:i + 997], params)
    for fb in results:
        assert np.array_equal(fb.color, fb_ser.color)
        assert np.array_equal(fb.depth, fb_ser.depth)
        assert np.array_equal(fb.stencil, fb_ser.stencil)


def test_empty_stream_and_shape_errors():
    fb = Framebuffer(2, 2)
    frag(fb, [], [], [], np.zeros((0, 4)), FragmentOpsParams())
    with pytest.raises(ValueError):
        apply_fragment_ops(fb, np.zeros(2, np.int32), np.zeros(3, np.int32), np.zeros(2),
                           np.zeros((2, 4), np.float32), FragmentOpsParams())
