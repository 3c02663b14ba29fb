"""The accumulation buffer (spec 4.2.4), as Mesa implements it (main/accum.c).

The buffer is signed 16 bits per channel (MESA_FORMAT_RGBA_SNORM16): a value v
in [-1, 1] is stored as a short of about 32767 v.  Every operation works on the
draw bounds (the framebuffer intersected with the scissor box) and follows
Mesa's arithmetic, in float32 with C's conversions (float to short truncates
towards zero; short sums wrap):

* LOAD:   acc = (short)(c * (value * 32767))
* ACCUM:  acc += (short)(c * (value * 32767))
* ADD:    acc += (short)(value * 32767)
* MULT:   acc = (short)(acc * value)
* RETURN: colour = acc * (value / 32767), clamped and rounded to 8 bits
  (round half to even), under the colour mask.

c is the colour buffer's 8-bit value / 255.  The clear value is stored with
Mesa's FLOAT_TO_SHORT: ((int)(65535 x) - 1) / 2, truncating.
"""

from __future__ import annotations

import numpy as np

from .modes import AccumOp

_F32 = np.float32


def _to_short(x: np.ndarray) -> np.ndarray:
    """C's (GLshort)(float): truncate towards zero (through int32, wrapping past 16 bits)."""
    with np.errstate(invalid="ignore", over="ignore"):
        return np.trunc(x).astype(np.int64).astype(np.int32).astype(np.int16)


def _wrap_add(a: np.ndarray, b) -> np.ndarray:
    return (a.astype(np.int32) + np.asarray(b).astype(np.int32)).astype(np.int16)


def clear_value(rgba) -> np.ndarray:
    """The short stored by glClear for glClearAccum's colour (Mesa's FLOAT_TO_SHORT)."""
    out = np.empty(4, np.int16)
    for i, x in enumerate(rgba):
        v = int(_F32(65535.0) * _F32(x))     # (GLint) truncates towards zero
        out[i] = int((v - 1) / 2)            # C integer division truncates too
    return out


def clear(accum: np.ndarray, rgba, box) -> None:
    """glClear(GL_ACCUM_BUFFER_BIT) of the rows/columns in ``box`` = (x0, y0, x1, y1)."""
    x0, y0, x1, y1 = box
    accum[y0:y1, x0:x1] = clear_value(rgba)


def accumulate(accum: np.ndarray, color: np.ndarray, op: AccumOp, value: float, box,
               color_mask=(True, True, True, True), has_alpha: bool = True) -> None:
    """Apply glAccum(op, value) over ``box`` (x0, y0, x1, y1; y up).

    Parameters
    ----------
    accum : ndarray of int16, shape (h, w, 4)
    color : ndarray of uint8, shape (h, w, 4)
        The colour buffer (bottom row first), read by LOAD and ACCUM, written by RETURN.
    """
    x0, y0, x1, y1 = box
    if x1 <= x0 or y1 <= y0:
        return
    acc = accum[y0:y1, x0:x1]
    value = _F32(value)
    if op == AccumOp.ADD:
        if value != 0:
            acc[...] = _wrap_add(acc, _to_short(np.asarray(value * _F32(32767.0))))
    elif op == AccumOp.MULT:
        if value != 1:
            acc[...] = _to_short(acc.astype(_F32) * value)
    elif op in (AccumOp.LOAD, AccumOp.ACCUM):
        if op == AccumOp.ACCUM and value == 0:
            return
        c = color[y0:y1, x0:x1].astype(_F32) * _F32(1.0 / 255.0)
        term = _to_short(c * (value * _F32(32767.0)))
        acc[...] = term if op == AccumOp.LOAD else _wrap_add(acc, term)
    else:  # RETURN
        rgba = acc.astype(_F32) * (value / _F32(32767.0))
        codes = np.rint(np.clip(rgba, 0, 1) * _F32(255.0)).astype(np.uint8)
        if not has_alpha:
            codes[..., 3] = 255
        dst = color[y0:y1, x0:x1]
        for ch in range(4):
            if color_mask[ch]:
                dst[..., ch] = codes[..., ch]
