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

from .link import INTERNAL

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


@njit(cache=True, error_model="numpy", **INTERNAL)
def _clamp01(x):
    return min(max(x, _F0), _F1)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _rgb_argument(op, src, row, m, arg, j):
    """arg[j, 0:3] = RGB operand ``op`` of source row ``row`` (spec table 3.19)."""
    alpha = op == OP_SRC_ALPHA or op == OP_ONE_MINUS_SRC_ALPHA
    invert = op == OP_ONE_MINUS_SRC_COLOR or op == OP_ONE_MINUS_SRC_ALPHA
    for c in range(3):
        sc = 3 if alpha else c
        if invert:
            for i in range(m):
                arg[j, c, i] = _F1 - src[row, sc, i]
        else:
            for i in range(m):
                arg[j, c, i] = src[row, sc, i]


@njit(cache=True, error_model="numpy", **INTERNAL)
def _alpha_argument(op, src, row, m, arg, j):
    """arg[j, 3] = alpha operand ``op`` of source row ``row`` (the colour operands
    act as their alpha counterparts)."""
    if op == OP_ONE_MINUS_SRC_ALPHA or op == OP_ONE_MINUS_SRC_COLOR:
        for i in range(m):
            arg[j, 3, i] = _F1 - src[row, 3, i]
    else:
        for i in range(m):
            arg[j, 3, i] = src[row, 3, i]


@njit(cache=True, error_model="numpy", **INTERNAL)
def _apply(f, c, m, arg, scale, out):
    """out[c] = clamp(function f of the arguments' channel c, times scale) (table 3.20)."""
    if f == REPLACE:
        for i in range(m):
            out[c, i] = _clamp01(arg[0, c, i] * scale)
    elif f == MODULATE:
        for i in range(m):
            out[c, i] = _clamp01((arg[0, c, i] * arg[1, c, i]) * scale)
    elif f == ADD:
        for i in range(m):
            out[c, i] = _clamp01((arg[0, c, i] + arg[1, c, i]) * scale)
    elif f == ADD_SIGNED:
        for i in range(m):
            out[c, i] = _clamp01((arg[0, c, i] + arg[1, c, i] - _FHALF) * scale)
    elif f == INTERPOLATE:
        for i in range(m):
            a2 = arg[2, c, i]
            out[c, i] = _clamp01((arg[0, c, i] * a2 + arg[1, c, i] * (_F1 - a2)) * scale)
    elif f == SUBTRACT:
        for i in range(m):
            out[c, i] = _clamp01((arg[0, c, i] - arg[1, c, i]) * scale)
    else:
        for i in range(m):
            out[c, i] = _clamp01(arg[0, c, i] * scale)


@njit(cache=True, error_model="numpy")
def combine_unit(m, rf, af, rop0, rop1, rop2, aop0, aop1, aop2, r0, r1, r2, s0, s1, s2,
                 rgb_scale, alpha_scale, src, arg):
    """One texture unit's combiner over fragments 0..m-1 (spec 3.8.13).

    ``rf``/``af`` are the RGB and alpha functions, ``rop*``/``aop*`` the
    operands and ``r*``/``s*`` the rows of ``src`` (float32 (SRC_ROWS, 4, B))
    that hold each argument's source.  The operands are applied first, into
    ``arg`` (float32 (3, 4, B)), so each function is one loop over the
    fragments.  The result, scaled and clamped once, replaces
    ``src[ROW_PREVIOUS]``.
    """
    dot3 = rf >= DOT3_RGB
    if rf >= DOT3_RGB_EXT:
        rgb_scale = _F1            # EXT_texture_env_dot3 ignores RGB_SCALE
    dot3_alpha = rf == DOT3_RGBA or rf == DOT3_RGBA_EXT
    if rf == DOT3_RGBA_EXT:
        alpha_scale = _F1
    n_rgb = 2 if dot3 else (1 if rf == REPLACE else (3 if rf == INTERPOLATE else 2))
    _rgb_argument(rop0, src, r0, m, arg, np.int64(0))
    if n_rgb >= 2:
        _rgb_argument(rop1, src, r1, m, arg, np.int64(1))
    if n_rgb == 3:
        _rgb_argument(rop2, src, r2, m, arg, np.int64(2))
    if not dot3_alpha:
        n_alpha = 1 if af == REPLACE else (3 if af == INTERPOLATE else 2)
        _alpha_argument(aop0, src, s0, m, arg, np.int64(0))
        if n_alpha >= 2:
            _alpha_argument(aop1, src, s1, m, arg, np.int64(1))
        if n_alpha == 3:
            _alpha_argument(aop2, src, s2, m, arg, np.int64(2))
    out = src[ROW_PREVIOUS]
    if dot3:
        # dot(2 a0 - 1, 2 a1 - 1) = 4 sum (a0 - 1/2)(a1 - 1/2), replicated to RGB.
        for i in range(m):
            d = _F0
            for c in range(3):
                d += (arg[0, c, i] - _FHALF) * (arg[1, c, i] - _FHALF)
            d = _F2 * _F2 * d
            v = _clamp01(d * rgb_scale)
            out[0, i] = v
            out[1, i] = v
            out[2, i] = v
            if dot3_alpha:
                out[3, i] = _clamp01(d * alpha_scale)
    else:
        for c in range(3):
            _apply(rf, c, m, arg, rgb_scale, out)
    if not dot3_alpha:
        _apply(af, np.int64(3), m, arg, alpha_scale, out)
