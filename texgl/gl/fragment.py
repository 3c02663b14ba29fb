"""Per-fragment operations and framebuffer control (spec 4.1-4.2), and fog (spec 3.10)."""

from __future__ import annotations

import math

import numpy as np

from ..pipeline.modes import LogicOp
from . import _check as V
from . import _context as C
from ._arrays import pad_params
from . import _decode as D
from . import constants as K
from ._get_registry import getters


def _fragment():
    return C.current().state.fragment


def glScissor(x, y, width, height):
    args = (x, y, width, height)
    if not C.outside_begin_end("glScissor", args):
        return
    if int(width) < 0 or int(height) < 0:
        return C.invalid_value("glScissor", *args)
    _fragment().scissor_box = (int(x), int(y), int(width), int(height))


def glAlphaFunc(func, ref):
    if not C.outside_begin_end("glAlphaFunc", (func, ref)):
        return
    f = D.COMPARE.get(int(func))
    if f is None:
        return C.invalid_enum("glAlphaFunc", func, ref)
    fr = _fragment()
    fr.alpha_func, fr.alpha_ref = f, D.clamp01(ref)     # spec 4.1.4: ref clamped to [0, 1]


def glStencilFunc(func, ref, mask):
    if not C.outside_begin_end("glStencilFunc", (func, ref, mask)):
        return
    f = D.COMPARE.get(int(func))
    if f is None:
        return C.invalid_enum("glStencilFunc", func, ref, mask)
    fr = _fragment()
    fr.stencil_func = f
    fr.stencil_ref = int(ref)
    fr.stencil_value_mask = int(mask) & 0xFF


def glStencilOp(fail, zfail, zpass):
    if not C.outside_begin_end("glStencilOp", (fail, zfail, zpass)):
        return
    ops = [D.STENCIL_OP.get(int(v)) for v in (fail, zfail, zpass)]
    if None in ops:
        return C.invalid_enum("glStencilOp", fail, zfail, zpass)
    fr = _fragment()
    fr.stencil_fail, fr.stencil_zfail, fr.stencil_zpass = ops


def glStencilMask(mask):
    if C.outside_begin_end("glStencilMask", (mask,)):
        _fragment().stencil_write_mask = int(mask) & 0xFF


def glClearStencil(s):
    if C.outside_begin_end("glClearStencil", (s,)):
        _fragment().clear_stencil = int(s)


def glDepthFunc(func):
    if not C.outside_begin_end("glDepthFunc", (func,)):
        return
    f = D.COMPARE.get(int(func))
    if f is None:
        return C.invalid_enum("glDepthFunc", func)
    _fragment().depth_func = f


def glDepthMask(flag):
    if C.outside_begin_end("glDepthMask", (flag,)):
        _fragment().depth_mask = bool(flag)


def glClearDepth(depth):
    if C.outside_begin_end("glClearDepth", (depth,)):
        _fragment().clear_depth = D.clamp01(depth)


glClearDepthf = glClearDepth


def glBlendFunc(sfactor, dfactor):
    glBlendFuncSeparate(sfactor, dfactor, sfactor, dfactor, _op="glBlendFunc")


def glBlendFuncSeparate(srcRGB, dstRGB, srcAlpha, dstAlpha, _op="glBlendFuncSeparate"):
    args = (srcRGB, dstRGB, srcAlpha, dstAlpha) if _op == "glBlendFuncSeparate" else (srcRGB, dstRGB)
    if not C.outside_begin_end(_op, args):
        return
    f = [D.BLEND_FACTOR.get(int(v)) for v in (srcRGB, dstRGB, srcAlpha, dstAlpha)]
    if None in f:
        return C.invalid_enum(_op, *args)
    fr = _fragment()
    fr.blend_src_rgb, fr.blend_dst_rgb, fr.blend_src_alpha, fr.blend_dst_alpha = f


glBlendFuncSeparateEXT = glBlendFuncSeparate


def glBlendEquation(mode):
    glBlendEquationSeparate(mode, mode, _op="glBlendEquation")


def glBlendEquationSeparate(modeRGB, modeAlpha, _op="glBlendEquationSeparate"):
    args = (modeRGB,) if _op == "glBlendEquation" else (modeRGB, modeAlpha)
    if not C.outside_begin_end(_op, args):
        return
    eq = [D.BLEND_EQUATION.get(int(v)) for v in (modeRGB, modeAlpha)]
    if None in eq:
        return C.invalid_enum(_op, *args)
    fr = _fragment()
    fr.blend_eq_rgb, fr.blend_eq_alpha = eq


def glLogicOp(opcode):
    """The logic operation of GL_COLOR_LOGIC_OP (spec 4.1.10): GL_CLEAR .. GL_SET."""
    if not C.outside_begin_end("glLogicOp", (opcode,)):
        return
    code = int(opcode) - int(K.GL_CLEAR)
    if not 0 <= code <= 15:
        return C.invalid_enum("glLogicOp", opcode, hint="not one of GL_CLEAR .. GL_SET")
    _fragment().logic_op = LogicOp(code)


glBlendEquationEXT = glBlendEquation


def glBlendColor(red, green, blue, alpha):
    args = (red, green, blue, alpha)
    if C.outside_begin_end("glBlendColor", args):
        # Clamped for fixed-point colour buffers (spec 4.1.8).
        _fragment().blend_color = tuple(D.clamp01(v) for v in args)


glBlendColorEXT = glBlendColor


def glColorMask(red, green, blue, alpha):
    args = (red, green, blue, alpha)
    if C.outside_begin_end("glColorMask", args):
        _fragment().color_mask = tuple(bool(v) for v in args)


def glClearColor(red, green, blue, alpha):
    args = (red, green, blue, alpha)
    if C.outside_begin_end("glClearColor", args):
        _fragment().clear_color = tuple(D.clamp01(v) for v in args)


_CLEAR_BITS = int(K.GL_COLOR_BUFFER_BIT | K.GL_DEPTH_BUFFER_BIT | K.GL_STENCIL_BUFFER_BIT
                  | K.GL_ACCUM_BUFFER_BIT)


def glClear(mask):
    if not C.outside_begin_end("glClear", (mask,)):
        return
    mask = int(mask)
    if mask & ~_CLEAR_BITS:
        return C.invalid_value("glClear", mask)
    from ..pipeline.fragment_ops import record_clear
    from ..state.draw import draw_bounds
    ctx = C.current()
    fr = ctx.state.fragment
    x0, y0, x1, y1 = draw_bounds(ctx)
    record_clear(
        ctx.framebuffer,
        # glDrawBuffer(GL_NONE): no colour buffer to clear (spec 4.2.1, 4.2.3).
        color=(fr.clear_color if mask & K.GL_COLOR_BUFFER_BIT and fr.draw_buffer != K.GL_NONE
               else None),
        depth=fr.clear_depth if mask & K.GL_DEPTH_BUFFER_BIT else None,
        stencil=fr.clear_stencil if mask & K.GL_STENCIL_BUFFER_BIT else None,
        color_mask=fr.color_mask,
        depth_mask=fr.depth_mask,
        stencil_mask=fr.stencil_write_mask,
        scissor=(x0, y0, x1 - x0, y1 - y0),
    )
    if mask & K.GL_ACCUM_BUFFER_BIT and ctx.framebuffer.accum is not None:
        # The pending draws never touch the accumulation buffer: clear it now.
        from ..pipeline import accumulation
        accumulation.clear(ctx.framebuffer.accum, fr.clear_accum, (x0, y0, x1, y1))


# --- colour buffer selection (spec 4.2.1, 4.3.2) -----------------------------------

# A texgl context has one colour buffer; every name that selects it is accepted.
_COLOR_BUFFERS = {int(b) for b in (K.GL_FRONT, K.GL_BACK, K.GL_LEFT, K.GL_FRONT_LEFT,
                                   K.GL_BACK_LEFT, K.GL_FRONT_AND_BACK)}
_OTHER_BUFFERS = {int(b) for b in (K.GL_NONE, K.GL_RIGHT, K.GL_FRONT_RIGHT, K.GL_BACK_RIGHT,
                                   K.GL_AUX0, K.GL_AUX1, K.GL_AUX2, K.GL_AUX3)}


def _select_buffer(op, mode, attr, allow_none):
    if not C.outside_begin_end(op, (mode,)):
        return
    m = int(mode)
    if m in _COLOR_BUFFERS or (allow_none and m == int(K.GL_NONE)):
        setattr(_fragment(), attr, m)
    elif m in _OTHER_BUFFERS:
        C.invalid_operation(op, mode, hint="texgl contexts have one (front/back left) colour buffer")
    else:
        C.invalid_enum(op, mode)


def glDrawBuffer(mode):
    """Select the colour buffer drawn into; texgl's single buffer answers to FRONT and BACK alike."""
    _select_buffer("glDrawBuffer", mode, "draw_buffer", True)


def glReadBuffer(mode):
    """Select the colour buffer glReadPixels/glCopyTex* read; see glDrawBuffer."""
    _select_buffer("glReadBuffer", mode, "read_buffer", False)


# --- fog (spec 3.10) -------------------------------------------------------------

_FOG_COORD_SRC = {int(K.GL_FOG_COORD): "fog_coord", int(K.GL_FRAGMENT_DEPTH): "fragment_depth"}
_FOG_COORD_SRC_ENUM = {v: k for k, v in _FOG_COORD_SRC.items()}


def _fog(op, pname, values):
    if not C.outside_begin_end(op, (pname, values)):
        return
    fog = C.current().state.fog
    p = int(pname)
    if not len(values):
        return C.invalid_value(op, pname, values)
    v = values[0]
    if p == K.GL_FOG_MODE:
        m = D.FOG_MODE.get(int(v)) if float(v).is_integer() else None
        if m is None:
            return C.invalid_enum(op, pname, v)
        fog.mode = m
    elif p == K.GL_FOG_DENSITY:
        if float(v) < 0 or math.isnan(float(v)):           # spec 3.10: INVALID_VALUE
            return C.invalid_value(op, pname, v)
        fog.density = float(v)
    elif p == K.GL_FOG_START:
        fog.start = float(v)
    elif p == K.GL_FOG_END:
        fog.end = float(v)
    elif p == K.GL_FOG_INDEX:
        fog.index = float(v)
    elif p == K.GL_FOG_COLOR:
        values = pad_params(values, 4)
        if len(values) < 4:
            return C.invalid_value(op, pname, values)
        fog.color = tuple(D.clamp01(c) for c in values[:4])
    elif p == K.GL_FOG_COORD_SRC:
        src = _FOG_COORD_SRC.get(int(v))
        if src is None:
            return C.invalid_enum(op, pname, v)
        fog.coord_src = src
    else:
        C.invalid_enum(op, pname, v)


def _scalar_fog(op):
    def fn(pname, param):
        if int(pname) == K.GL_FOG_COLOR:
            return C.invalid_enum(op, pname, param)
        _fog(op, pname, [param])
    fn.__name__ = op
    return fn


def _vector_fog(op, integer):
    def fn(pname, params):
        vals = np.asarray(params, dtype=np.float64).reshape(-1).tolist()
        if integer and int(pname) == K.GL_FOG_COLOR:
            # Integer colours map the full range to [-1, 1] (spec 2.15, table 2.9).
            vals = [(2.0 * c + 1.0) / 4294967295.0 for c in vals]
        _fog(op, pname, vals)
    fn.__name__ = op
    return fn


glFogf = _scalar_fog("glFogf")
glFogi = _scalar_fog("glFogi")
glFogfv = _vector_fog("glFogfv", False)
glFogiv = _vector_fog("glFogiv", True)


getters({
    K.GL_SCISSOR_BOX: lambda st: tuple(st.fragment.scissor_box),
    K.GL_ALPHA_TEST_FUNC: lambda st: D.COMPARE_ENUM[st.fragment.alpha_func],
    K.GL_ALPHA_TEST_REF: lambda st: st.fragment.alpha_ref,
    K.GL_STENCIL_FUNC: lambda st: D.COMPARE_ENUM[st.fragment.stencil_func],
    K.GL_STENCIL_REF: lambda st: st.fragment.stencil_ref,
    K.GL_STENCIL_VALUE_MASK: lambda st: st.fragment.stencil_value_mask,
    K.GL_STENCIL_FAIL: lambda st: D.STENCIL_OP_ENUM[st.fragment.stencil_fail],
    K.GL_STENCIL_PASS_DEPTH_FAIL: lambda st: D.STENCIL_OP_ENUM[st.fragment.stencil_zfail],
    K.GL_STENCIL_PASS_DEPTH_PASS: lambda st: D.STENCIL_OP_ENUM[st.fragment.stencil_zpass],
    K.GL_STENCIL_WRITEMASK: lambda st: st.fragment.stencil_write_mask,
    K.GL_STENCIL_CLEAR_VALUE: lambda st: st.fragment.clear_stencil,
    K.GL_DEPTH_FUNC: lambda st: D.COMPARE_ENUM[st.fragment.depth_func],
    K.GL_DEPTH_WRITEMASK: lambda st: st.fragment.depth_mask,
    K.GL_DEPTH_CLEAR_VALUE: lambda st: st.fragment.clear_depth,
    K.GL_BLEND_SRC: lambda st: D.BLEND_FACTOR_ENUM[st.fragment.blend_src_rgb],
    K.GL_BLEND_DST: lambda st: D.BLEND_FACTOR_ENUM[st.fragment.blend_dst_rgb],
    K.GL_BLEND_SRC_RGB: lambda st: D.BLEND_FACTOR_ENUM[st.fragment.blend_src_rgb],
    K.GL_BLEND_DST_RGB: lambda st: D.BLEND_FACTOR_ENUM[st.fragment.blend_dst_rgb],
    K.GL_BLEND_SRC_ALPHA: lambda st: D.BLEND_FACTOR_ENUM[st.fragment.blend_src_alpha],
    K.GL_BLEND_DST_ALPHA: lambda st: D.BLEND_FACTOR_ENUM[st.fragment.blend_dst_alpha],
    K.GL_BLEND_EQUATION: lambda st: D.BLEND_EQUATION_ENUM[st.fragment.blend_eq_rgb],
    K.GL_BLEND_EQUATION_ALPHA: lambda st: D.BLEND_EQUATION_ENUM[st.fragment.blend_eq_alpha],
    K.GL_BLEND_COLOR: lambda st: tuple(st.fragment.blend_color),
    K.GL_LOGIC_OP_MODE: lambda st: int(K.GL_CLEAR) + int(st.fragment.logic_op),
    K.GL_COLOR_WRITEMASK: lambda st: tuple(st.fragment.color_mask),
    K.GL_COLOR_CLEAR_VALUE: lambda st: tuple(st.fragment.clear_color),
    K.GL_FOG_MODE: lambda st: D.FOG_MODE_ENUM[st.fog.mode],
    K.GL_FOG_DENSITY: lambda st: st.fog.density,
    K.GL_FOG_START: lambda st: st.fog.start,
    K.GL_FOG_END: lambda st: st.fog.end,
    K.GL_FOG_INDEX: lambda st: st.fog.index,
    K.GL_FOG_COLOR: lambda st: tuple(st.fog.color),
    K.GL_FOG_COORD_SRC: lambda st: _FOG_COORD_SRC_ENUM[st.fog.coord_src],
    K.GL_RED_BITS: lambda st: 8, K.GL_GREEN_BITS: lambda st: 8,
    K.GL_BLUE_BITS: lambda st: 8,
    # The buffers the context was created with (texgl.Context's keywords).
    K.GL_ALPHA_BITS: lambda st: C.current().alpha_bits,
    K.GL_DEPTH_BITS: lambda st: C.current().depth_bits,
    K.GL_STENCIL_BITS: lambda st: C.current().stencil_bits,
    K.GL_ACCUM_RED_BITS: lambda st: C.current().accum_bits,
    K.GL_ACCUM_GREEN_BITS: lambda st: C.current().accum_bits,
    K.GL_ACCUM_BLUE_BITS: lambda st: C.current().accum_bits,
    K.GL_ACCUM_ALPHA_BITS: lambda st: C.current().accum_bits,
    K.GL_DOUBLEBUFFER: lambda st: C.current().doublebuffer, K.GL_RGBA_MODE: lambda st: True,
    K.GL_DRAW_BUFFER: lambda st: st.fragment.draw_buffer,
    K.GL_READ_BUFFER: lambda st: st.fragment.read_buffer,
})


def glSampleCoverage(value, invert):
    """The sample coverage value and inversion (spec 4.1.3).

    texgl's contexts have no multisample buffer (GL_SAMPLE_BUFFERS 0, like
    Mesa's OSMesa contexts), so coverage is never applied (spec 3.2.1); the
    values are kept and queried.  ``value`` is clamped to [0, 1].
    """
    v = V.number("glSampleCoverage", "value", value)
    inv = bool(V.integer("glSampleCoverage", "invert", invert))
    if C.outside_begin_end("glSampleCoverage", (value, invert)):
        ms = C.current().state.multisample
        ms.coverage_value = min(max(v, 0.0), 1.0) if v == v else 0.0
        ms.coverage_invert = inv


glSampleCoverageARB = glSampleCoverage

getters({
    K.GL_SAMPLE_COVERAGE_VALUE: lambda st: st.multisample.coverage_value,
    K.GL_SAMPLE_COVERAGE_INVERT: lambda st: st.multisample.coverage_invert,
    K.GL_SAMPLE_BUFFERS: lambda st: 0,
    K.GL_SAMPLES: lambda st: 0,
})
