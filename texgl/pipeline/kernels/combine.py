"""Numba kernel for the texture environment combiners (spec 3.8.13).

Mirrors the program Mesa generates for fixed-function texturing
(src/mesa/main/ff_fragment_shader.c, emit_texenv / emit_combine):

* arguments: source (PREVIOUS, PRIMARY_COLOR, CONSTANT, TEXTURE, TEXTUREn)
  then operand (colour, 1 - colour, alpha, 1 - alpha);
* functions REPLACE, MODULATE, ADD, ADD_SIGNED, INTERPOLATE
  (a0 a2 + a1 (1 - a2)), SUBTRACT, DOT3 (dot(2 a0 - 1, 2 a1 - 1) =
  4 sum (a0 - 1/2)(a1 - 1/2), replicated);
* the result is multiplied by the scale and clamped once.  ARB DOT3_RGB
  scales RGB by RGB_SCALE; ARB DOT3_RGBA writes alpha too and scales it by
  ALPHA_SCALE; the EXT tokens ignore RGB_SCALE (DOT3_RGBA_EXT ignores
  ALPHA_SCALE as well, DOT3_RGB_EXT keeps it for the separate alpha);
* a TEXTUREn source naming a unit without a texel reads (0, 0, 0, 0), as
  Mesa's load_texture does for a disabled unit.

The caller resolves each argument's source to a row of one stacked buffer
once per unit and batch (PREVIOUS, PRIMARY_COLOR, CONSTANT, each unit's
texel, zeros), so the fragment loop only applies operands and functions.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..modes import CombineFunc as _F, CombineOperand as _O, CombineSource as _S

# Plain ints for the kernels, taken from the shared mode enums.
REPLACE = int(_F.REPLACE)
MODULATE = int(_F.MODULATE)
ADD = int(_F.ADD)
ADD_SIGNED = int(_F.ADD_SIGNED)
INTERPOLATE = int(_F.INTERPOLATE)
SUBTRACT = int(_F.SUBTRACT)
DOT3_RGB = int(_F.DOT3_RGB)
DOT3_RGBA = int(_F.DOT3_RGBA)
DOT3_RGB_EXT = int(_F.DOT3_RGB_EXT)
DOT3_RGBA_EXT = int(_F.DOT3_RGBA_EXT)

SRC_PREVIOUS = int(_S.PREVIOUS)
SRC_PRIMARY = int(_S.PRIMARY_COLOR)
SRC_CONSTANT = int(_S.CONSTANT)
SRC_TEXTURE = int(_S.TEXTURE)
SRC_TEXTURE0 = int(_S.TEXTURE0)

OP_SRC_COLOR = int(_O.SRC_COLOR)
OP_ONE_MINUS_SRC_COLOR = int(_O.ONE_MINUS_SRC_COLOR)
OP_SRC_ALPHA = int(_O.SRC_ALPHA)
OP_ONE_MINUS_SRC_ALPHA = int(_O.ONE_MINUS_SRC_ALPHA)

_F0 = np.float32(0.0)
_F1 = np.float32(1.0)
_FHALF = np.float32(0.5)
_F2 = np.float32(2.0)


# Rows of the stacked source buffer ``src`` (float32 (SRC_ROWS, 4, B)) the
# tile kernel keeps per batch: every argument names one row.
ROW_PREVIOUS = 0
ROW_PRIMARY = 1
ROW_CONSTANT = 2
ROW_TEXTURE0 = 3          # + unit
ROW_ZERO = 11             # a TEXTUREn whose unit has no texels reads (0, 0, 0, 0)
SRC_ROWS = 12


@njit(cache=True, inline="always")
def _operand(op, src, row, i, c):
    """Channel c (0-2) of an RGB operand, or the alpha operand when c == 3."""
    if c == 3:
        # Alpha operands: SRC_ALPHA / ONE_MINUS_SRC_ALPHA (colour ops act alike).
        if op == OP_ONE_MINUS_SRC_ALPHA or op == OP_ONE_MINUS_SRC_COLOR:
            return _F1 - src[row, 3, i]
        return src[row, 3, i]
    if op == OP_SRC_COLOR:
        return src[row, c, i]
    if op == OP_ONE_MINUS_SRC_COLOR:
        return _F1 - src[row, c, i]
    if op == OP_SRC_ALPHA:
        return src[row, 3, i]
    return _F1 - src[row, 3, i]


@njit(cache=True, inline="always")
def _func(f, a0, a1, a2):
    """One channel of a combiner function (spec table 3.20)."""
    if f == REPLACE:
        return a0
    if f == MODULATE:
        return a0 * a1
    if f == ADD:
        return a0 + a1
    if f == ADD_SIGNED:
        return a0 + a1 - _FHALF
    if f == INTERPOLATE:
        return a0 * a2 + a1 * (_F1 - a2)
    if f == SUBTRACT:
        return a0 - a1
    return a0  # DOT3 handled by the caller


@njit(cache=True, inline="always")
def _clamp01(x):
    return min(max(x, _F0), _F1)


@njit(cache=True, error_model="numpy")
def combine_unit(m, rf, af, rop, aop, rrow, arow, rgb_scale, alpha_scale, src):
    """One texture unit's combiner over fragments 0..m-1 (spec 3.8.13).

    ``rf``/``af`` are the RGB and alpha functions, ``rop``/``aop`` (3,) the
    operands and ``rrow``/``arow`` (3,) the rows of ``src`` (float32
    (SRC_ROWS, 4, B)) that hold each argument's source.  The result, scaled
    and clamped once, replaces ``src[ROW_PREVIOUS]``: each fragment reads
    all its arguments before its result is written.
    """
    dot3 = rf >= DOT3_RGB
    if rf >= DOT3_RGB_EXT:
        rgb_scale = _F1            # EXT_texture_env_dot3 ignores RGB_SCALE
    dot3_alpha = rf == DOT3_RGBA or rf == DOT3_RGBA_EXT
    if rf == DOT3_RGBA_EXT:
        alpha_scale = _F1
    r0, r1, r2 = rrow[0], rrow[1], rrow[2]
    s0, s1, s2 = arow[0], arow[1], arow[2]
    o0, o1, o2 = rop[0], rop[1], rop[2]
    for i in range(m):
        if dot3:
            d = _F0
            for c in range(3):
                d += (_operand(o0, src, r0, i, c) - _FHALF) * (_operand(o1, src, r1, i, c) - _FHALF)
            d = _F2 * _F2 * d
            cr = d
            cg = d
            cb = d
        else:
            cr = _func(rf, _operand(o0, src, r0, i, 0), _operand(o1, src, r1, i, 0),
                       _operand(o2, src, r2, i, 0))
            cg = _func(rf, _operand(o0, src, r0, i, 1), _operand(o1, src, r1, i, 1),
                       _operand(o2, src, r2, i, 1))
            cb = _func(rf, _operand(o0, src, r0, i, 2), _operand(o1, src, r1, i, 2),
                       _operand(o2, src, r2, i, 2))
        if dot3_alpha:
            ca = cr
        else:
            ca = _func(af, _operand(aop[0], src, s0, i, 3), _operand(aop[1], src, s1, i, 3),
                       _operand(aop[2], src, s2, i, 3))
        src[ROW_PREVIOUS, 0, i] = _clamp01(cr * rgb_scale)
        src[ROW_PREVIOUS, 1, i] = _clamp01(cg * rgb_scale)
        src[ROW_PREVIOUS, 2, i] = _clamp01(cb * rgb_scale)
        src[ROW_PREVIOUS, 3, i] = _clamp01(ca * alpha_scale)
