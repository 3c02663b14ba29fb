"""gluBuild1DMipmaps, gluBuild2DMipmaps, the *MipmapLevels variants and gluScaleImage.

The results equal SGI GLU's (libutil/mipmap.c, which Mesa's libGLU ships)
level for level.  The points that decide every texel:

* **Size.**  ``nearestPower`` keeps the top bit of a size and rounds up when
  the next bit is set too (3 -> 4, 5 -> 4, 6 -> 8, 10 -> 8, 12 -> 16,
  100 -> 128, 37 -> 32).  ``closestFit`` then asks the GL with a proxy
  texture at level 1 whether the chain fits, halving both sizes until it
  does (so MAX_TEXTURE_SIZE caps it).
* **2D, rescaling** (``gluBuild2DMipmaps`` of a non-power-of-two image) works
  in the client type: ``scale_internal_<type>`` is an area-weighted box
  filter whose box edges are accumulated in float32 (``highx_float +=
  convx_float``), whose sum is taken in float32 in a fixed order (first row,
  last row, first/last column, body) and whose result ``totals / area`` is
  truncated to the type.  Exactly half the size uses the halving below.
* **2D, halving** (every further level): ``(a + b + c + d + 2) / 4`` in C
  integer arithmetic for the 8- and 16-bit types; once one side is 1,
  ``(a + b) / 2``.  UNSIGNED_INT halves in double, INT in float, both
  rounding with ``+ 0.5`` and truncating; FLOAT averages in float32.
* **1D** works on 16-bit unsigned values (``fill_image``: ubyte * 257,
  byte * 516, short * 2, uint >> 16, int >> 15, 65535 * float), scales every
  level with the generic ``scale_internal`` (box edges in float, sum plus
  0.5 divided by the area, truncated) and uploads GL_UNSIGNED_SHORT data.
* **gluScaleImage** goes through the same 16-bit path and writes the result
  back with ``empty_image`` (>> 8 for ubyte, >> 9 byte, >> 1 short,
  * 65537 uint, / 65535 float).

Each float32 sum is reproduced bit for bit: the terms of every output texel
are laid out in GLU's order along one axis and summed with
``np.add.accumulate``, which adds sequentially (a pairwise ``np.sum`` would
round differently).  No Python loop runs per texel; the only loops are over
the output rows/columns of one axis (the box edges) and over the filter
footprint.

Errors are GLU's (``checkMipmapArgs``): an unknown format or type is
GLU_INVALID_ENUM, a packed type with a format it does not fit is
GLU_INVALID_OPERATION, a size below 1 (or bad levels) is GLU_INVALID_VALUE,
and nothing is uploaded.  What GLU leaves to the GL (a bad target or
internal format) is reported as the GL's error for glGetError, as with
Mesa's libGLU, whose internal GL calls raise nothing in PyOpenGL.

Deliberate deviations, all outside what libGLU does reliably:

* GL_BITMAP and GL_COLOR_INDEX data return GLU_INVALID_ENUM (texgl has no
  colour-index textures).
* Packed pixel types are averaged through float components in [0, 1] like
  GLU's ``halveImagePackedPixel``; they are not verified against libGLU.
* Where libGLU reads outside the image (the last box of a row when the float
  edges overshoot) texgl reads the next row's first texel, or 0.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import replace

import numpy as np

from ..errors import ArgumentTypeError, ArgumentValueError
from ..gl import _check as V
from ..gl import constants as K
from ..gl import _context as C
from ..gl.pixels import PIXEL_FORMATS, PIXEL_TYPES
from ..pipeline import pixel_transfer as PT
from ..pipeline.modes import PixelFormat, PixelType
from .errors import GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY

__all__ = ["gluBuild1DMipmaps", "gluBuild1DMipmapLevels", "gluBuild2DMipmaps",
           "gluBuild2DMipmapLevels", "gluScaleImage", "nearest_power", "compute_log",
           "scale_image_typed", "halve_image_typed", "scale_image_ushort",
           "build_2d_levels"]

_F32 = np.float32
_PT = PixelType

#: Non-packed client types: numpy dtype of one element.
_SCALAR = {_PT.UNSIGNED_BYTE: np.uint8, _PT.BYTE: np.int8, _PT.UNSIGNED_SHORT: np.uint16,
           _PT.SHORT: np.int16, _PT.UNSIGNED_INT: np.uint32, _PT.INT: np.int32,
           _PT.FLOAT: np.float32}

_F = PixelFormat
_LEGAL_FORMATS = {_F.COLOR_INDEX, _F.STENCIL_INDEX, _F.DEPTH_COMPONENT, _F.RED, _F.GREEN,
                  _F.BLUE, _F.ALPHA, _F.RGB, _F.RGBA, _F.LUMINANCE, _F.LUMINANCE_ALPHA,
                  _F.BGR, _F.BGRA}


# --- sizes ---------------------------------------------------------------------------

def compute_log(value: int) -> int:
    """log2 of a power of two, -1 otherwise (GLU's ``computeLog``)."""
    value = int(value)
    if value <= 0 or value & (value - 1):
        return -1
    return value.bit_length() - 1


def nearest_power(value: int) -> int:
    """GLU's ``nearestPower``: the top bit, doubled when the next bit is also set.

    Parameters
    ----------
    value : int
        A size >= 1.

    Returns
    -------
    int
        3 -> 4, 5 -> 4, 6 -> 8, 7 -> 8, 10 -> 8, 12 -> 16 (-1 for 0).
    """
    value = int(value)
    if value <= 0:
        return -1
    top = value.bit_length() - 1
    p = 1 << top
    if top >= 1 and (value >> (top - 1)) == 3:
        p <<= 1
    return p


# --- 2D: scale_internal_<type> and halveImage_<type> ----------------------------------

def _axis_edges(n_in: int, n_out: int, clamp: bool):
    """The box edges of ``scale_internal_<type>`` along one axis, in float32.

    Returns int arrays lo_i, hi_i and float32 arrays lo_f, hi_f (n_out,):
    output texel k covers input [lo_i + lo_f, hi_i + hi_f).  The edges are
    accumulated exactly as GLU does (float32 ``high_float += conv_float``,
    wrapping when strictly above 1); ``clamp`` applies GLU's y-only clamp of
    ``high_int`` to ``n_in - 1`` at the start of each row.
    """
    conv = _F32(n_in) / _F32(n_out)
    conv_int = int(np.floor(conv))
    conv_float = _F32(conv - _F32(conv_int))
    lo_i = np.empty(n_out, np.int64)
    hi_i = np.empty(n_out, np.int64)
    lo_f = np.empty(n_out, np.float32)
    hi_f = np.empty(n_out, np.float32)
    li, lf, hi, hf = 0, _F32(0.0), conv_int, conv_float
    one = _F32(1.0)
    for k in range(n_out):
        if clamp and hi >= n_in:
            hi = n_in - 1
        lo_i[k], lo_f[k], hi_i[k], hi_f[k] = li, lf, hi, hf
        li, lf = hi, hf
        hi += conv_int
        hf = _F32(hf + conv_float)
        if hf > one:
            hf = _F32(hf - one)
            hi += 1
    return lo_i, lo_f, hi_i, hi_f, _F32(conv)


def _seq_sum(terms: list) -> np.ndarray:
    """Sum float32 arrays left to right, rounding after every addition (C order).

    Element-wise ``a + b`` on float32 arrays rounds each sum to float32, so a
    chain of additions is C's ``totals[k] += ...`` loop, texel by texel.
    """
    total = terms[0].copy()
    for t in terms[1:]:
        total += t
    return total


def _to_type(values: np.ndarray, dtype) -> np.ndarray:
    """C's float -> integer conversion (truncation) as x86-64 does it."""
    dtype = np.dtype(dtype)
    if dtype.kind == "f":
        return values.astype(dtype)
    t = np.trunc(values.astype(np.float64))
    if dtype == np.uint32:
        # scale_internal_uint clamps at UINT_MAX (its "need '='" test).
        return np.where(values >= _F32(4294967295.0), 4294967295, t).astype(np.uint32)
    if dtype == np.int32:
        # cvttss2si: out of range gives INT_MIN.
        bad = (t >= 2147483648.0) | (t < -2147483648.0)
        return np.where(bad, -2147483648, t).astype(np.int32)
    info = np.iinfo(dtype)
    # In-range values only arise for the 8- and 16-bit types; wrap like a cast.
    return (t.astype(np.int64) & ((1 << info.bits) - 1)).astype(
        np.dtype(f"u{info.bits // 8}")).view(dtype)


def scale_image_typed(img: np.ndarray, w_out: int, h_out: int) -> np.ndarray:
    """GLU's ``scale_internal_<type>``: area-weighted rescale in the client type.

    Parameters
    ----------
    img : ndarray, shape (h, w, n)
        One of uint8, int8, uint16, int16, uint32, int32, float32.
    w_out, h_out : int
        Output size.

    Returns
    -------
    ndarray, shape (h_out, w_out, n), same dtype
        Bit-exact with libGLU (see the module docstring); exactly half the
        size is :func:`halve_image_typed`.
    """
    h_in, w_in, n = img.shape
    if w_in == 2 * w_out and h_in == 2 * h_out:
        return halve_image_typed(img)
    ly, lyf, hy, hyf, convy = _axis_edges(h_in, h_out, clamp=True)
    lx, lxf, hx, hxf, convx = _axis_edges(w_in, w_out, clamp=False)
    area = _F32(convx * convy)
    # Input as float32 with one extra column (C reads the next row's first
    # texel there) and one extra row of zeros, so edge reads stay in bounds.
    v = img.astype(np.float32)
    pad = np.zeros((h_in + 1, w_in + 1, n), np.float32)
    pad[:h_in, :w_in] = v
    pad[:h_in - 1, w_in] = v[1:, 0]
    def px(rows, cols):
        """Input texels at rows[i] x cols[j] (1D index arrays) -> (len(rows), len(cols), n)."""
        return pad[np.clip(rows, 0, h_in)][:, np.clip(cols, 0, w_in)]

    one = _F32(1.0)
    totals = np.zeros((h_out, w_out, n), np.float32)
    span_y, span_x = hy > ly, hx > lx
    # The four cases of GLU's loop depend on the row (does the box span more
    # than one input row?) and on the column; each is summed on its own
    # sub-grid of output texels, in GLU's order.
    for cy in (True, False):
        rs = np.nonzero(span_y == cy)[0]
        if rs.size == 0:
            continue
        l_y, h_y = ly[rs], hy[rs]
        ylo = (one - lyf[rs])[:, None, None]         # weight of the first row
        yhi = hyf[rs][:, None, None]
        yp = (hyf[rs] - lyf[rs])[:, None, None]
        nmy = int(max(0, (h_y - l_y - 1).max()))
        mid_y = [((h_y - l_y - 1) > d)[:, None, None] for d in range(nmy)]
        for cx in (True, False):
            cs = np.nonzero(span_x == cx)[0]
            if cs.size == 0:
                continue
            l_x, h_x = lx[cs], hx[cs]
            xlo = (one - lxf[cs])[None, :, None]
            xhi = hxf[cs][None, :, None]
            xp = (hxf[cs] - lxf[cs])[None, :, None]
            nmx = int(max(0, (h_x - l_x - 1).max()))
            mid_x = [((h_x - l_x - 1) > d)[None, :, None] for d in range(nmx)]
            zero = _F32(0.0)

            def masked(m, a):
                return np.where(m, a, zero).astype(np.float32)

            if cy and cx:        # the box spans rows ly..hy and columns lx..hx
                t = [px(l_y, l_x) * (ylo * xlo)]
                t += [masked(mid_x[d], px(l_y, l_x + 1 + d) * ylo) for d in range(nmx)]
                t += [px(l_y, h_x) * (ylo * xhi)]
                t += [px(h_y, l_x) * (yhi * xlo)]
                t += [masked(mid_x[d], px(h_y, l_x + 1 + d) * yhi) for d in range(nmx)]
                t += [px(h_y, h_x) * (yhi * xhi)]
                t += [masked(mid_y[d], px(l_y + 1 + d, l_x) * xlo + px(l_y + 1 + d, h_x) * xhi)
                      for d in range(nmy)]
                t += [masked(mid_y[e] & mid_x[d], px(l_y + 1 + e, l_x + 1 + d))
                      for e in range(nmy) for d in range(nmx)]
            elif cy:             # one column, rows ly..hy
                t = [px(l_y, l_x) * (ylo * xp)]
                t += [masked(mid_y[d], px(l_y + 1 + d, l_x) * xp) for d in range(nmy)]
                t += [px(h_y, l_x) * (xp * yhi)]
            elif cx:             # one row, columns lx..hx
                t = [px(l_y, l_x) * (xlo * yp)]
                t += [masked(mid_x[d], px(l_y, l_x + 1 + d) * yp) for d in range(nmx)]
                t += [px(l_y, h_x) * (yp * xhi)]
            else:                # inside one input texel
                t = [px(l_y, l_x) * (yp * xp)]
            totals[np.ix_(rs, cs)] = _seq_sum(t)
    return _to_type(totals / area, img.dtype)


def _cdiv(a: np.ndarray, b: int) -> np.ndarray:
    """C integer division (truncates toward zero)."""
    q = np.abs(a) // b
    return np.where(a < 0, -q, q)


def halve_image_typed(img: np.ndarray) -> np.ndarray:
    """GLU's ``halveImage_<type>`` / ``halve1Dimage_<type>`` (one mipmap step).

    Parameters
    ----------
    img : ndarray, shape (h, w, n)
        Not 1x1.  Odd sizes drop their last row/column, as GLU does.

    Returns
    -------
    ndarray, shape (max(h // 2, 1), max(w // 2, 1), n), same dtype
    """
    h, w, n = img.shape
    dt = img.dtype
    if w == 1 or h == 1:
        flat = img.reshape(-1, n)
        m = flat.shape[0] // 2
        a, b = flat[0:2 * m:2], flat[1:2 * m:2]
        if dt == np.float32:
            out = (a + b) / _F32(2.0)
        elif dt == np.uint32:
            out = np.trunc((a.astype(np.float64) + b) / 2.0)
        elif dt == np.int32:
            # halve1Dimage_int reads the ints as GLuint and adds them in float.
            s = a.view(np.uint32).astype(np.float32) + b.view(np.uint32).astype(np.float32)
            out = _to_type(s.astype(np.float64) / 2.0, np.int32)
        else:
            out = _cdiv(a.astype(np.int64) + b, 2)
        out = out.astype(dt)
        return out.reshape((1, m, n) if h == 1 else (m, 1, n))
    hh, hw = h // 2, w // 2
    t = img[:2 * hh, :2 * hw]
    a, b, c, d = t[0::2, 0::2], t[0::2, 1::2], t[1::2, 0::2], t[1::2, 1::2]
    if dt == np.float32:
        return ((a + b) + c + d) / _F32(4.0)
    if dt == np.uint32:
        s = a.astype(np.float64) + b + c + d
        return _to_type(s / 4.0 + 0.5, np.uint32)
    if dt == np.int32:
        s = a.astype(np.float32) + b.astype(np.float32) + c.astype(np.float32) + d.astype(np.float32)
        return _to_type((s / _F32(4.0)).astype(np.float64) + 0.5, np.int32)
    s = a.astype(np.int64) + b + c + d + 2
    return _cdiv(s, 4).astype(dt)


def build_2d_levels(img: np.ndarray, w_pow2: int, h_pow2: int, levels: int):
    """The images of ``gluBuild2DMipmapLevelsCore`` from level ``userLevel`` on.

    Parameters
    ----------
    img : ndarray, shape (h, w, n)
        The client image in its type.
    w_pow2, h_pow2 : int
        Size of the first level (from :func:`nearest_power` / closestFit).
    levels : int
        How many further levels (log2 of the larger size).

    Returns
    -------
    list of ndarray
        ``levels + 1`` images, largest first.
    """
    h, w = img.shape[:2]
    if (w, h) == (w_pow2, h_pow2):
        cur = np.ascontiguousarray(img)
    else:
        cur = scale_image_typed(img, w_pow2, h_pow2)
    out = [cur]
    for _ in range(levels):
        if cur.shape[0] == 1 and cur.shape[1] == 1:
            break          # GLU asserts here; a 1x1 image has no smaller level
        cur = halve_image_typed(cur)
        out.append(cur)
    return out


# --- the 16-bit path: fill_image, scale_internal, empty_image --------------------------

def _fill_ushort(el: np.ndarray, ptype: PixelType) -> np.ndarray:
    """GLU's ``fill_image`` for colour data: client elements -> GLushort."""
    if ptype == _PT.UNSIGNED_BYTE:
        v = el.astype(np.int64) * 257
    elif ptype == _PT.BYTE:
        v = el.astype(np.int64) * 516               # GLU: "rough approx"
    elif ptype == _PT.UNSIGNED_SHORT:
        v = el.astype(np.int64)
    elif ptype == _PT.SHORT:
        v = el.astype(np.int64) * 2
    elif ptype == _PT.UNSIGNED_INT:
        v = el.astype(np.int64) >> 16
    elif ptype == _PT.INT:
        v = el.astype(np.int64) >> 15
    else:  # FLOAT: 65535 * f in float, then (GLushort) via a 32-bit conversion
        f = (_F32(65535.0) * el.astype(np.float32)).astype(np.float64)
        v = np.clip(np.trunc(f), -2 ** 31, 2 ** 31 - 1).astype(np.int64)
    return (v & 0xFFFF).astype(np.uint16)


def _empty_ushort(u: np.ndarray, ptype: PixelType) -> np.ndarray:
    """GLU's ``empty_image``: GLushort -> client elements."""
    u64 = u.astype(np.uint64)
    if ptype == _PT.UNSIGNED_BYTE:
        return (u64 >> 8).astype(np.uint8)
    if ptype == _PT.BYTE:
        return (u64 >> 9).astype(np.int8)
    if ptype == _PT.UNSIGNED_SHORT:
        return u.astype(np.uint16)
    if ptype == _PT.SHORT:
        return (u64 >> 1).astype(np.int16)
    if ptype == _PT.UNSIGNED_INT:
        return (u64 * 65537).astype(np.uint32)
    if ptype == _PT.INT:
        return ((u64 * 65537) // 2).astype(np.int32)
    return (u.astype(np.float32) / _F32(65535.0)).astype(np.float32)


def _generic_terms(n_in: int, n_out: int):
    """Per output index, the (input index, float32 weight) cells of ``scale_internal``.

    Returns index (n_out, T) int, weight (n_out, T) float32 and valid
    (n_out, T) bool, in GLU's loop order.
    """
    conv = _F32(n_in) / _F32(n_out)
    half = _F32(conv / _F32(2.0))
    rows = []
    for k in range(n_out):
        c = _F32(float(conv) * (k + 0.5))          # float * double, stored as float
        if n_in > n_out:
            hi, lo = _F32(c + half), _F32(c - half)
        else:
            hi, lo = _F32(float(c) + 0.5), _F32(float(c) - 0.5)
        cells = []
        x = lo
        xi = int(np.floor(x))
        while x < hi:
            idx = (xi + n_in) % n_in
            nxt = _F32(xi + 1)
            pct = _F32(hi - x) if hi < nxt else _F32(nxt - x)
            cells.append((idx, pct))
            xi += 1
            x = _F32(xi)
        rows.append(cells)
    t = max(len(r) for r in rows)
    index = np.zeros((n_out, t), np.int64)
    weight = np.zeros((n_out, t), np.float32)
    valid = np.zeros((n_out, t), bool)
    for k, cells in enumerate(rows):
        for j, (idx, pct) in enumerate(cells):
            index[k, j], weight[k, j], valid[k, j] = idx, pct, True
    return index, weight, valid


def scale_image_ushort(img: np.ndarray, w_out: int, h_out: int) -> np.ndarray:
    """GLU's generic ``scale_internal`` on GLushort data (gluScaleImage, 1D mipmaps).

    Parameters
    ----------
    img : ndarray of uint16, shape (h, w, n)
    w_out, h_out : int

    Returns
    -------
    ndarray of uint16, shape (h_out, w_out, n)
        ``(sum + 0.5) / area`` truncated, the sum and area accumulated in
        float32 in GLU's order (rows outer, columns inner).
    """
    h_in, w_in, n = img.shape
    if w_in == 2 * w_out and h_in == 2 * h_out:
        t = img.astype(np.int64)
        s = t[0::2, 0::2] + t[0::2, 1::2] + t[1::2, 0::2] + t[1::2, 1::2] + 2
        return (s // 4).astype(np.uint16)
    yi, yw, yv = _generic_terms(h_in, h_out)
    xi, xw, xv = _generic_terms(w_in, w_out)
    ty, tx = yi.shape[1], xi.shape[1]
    v = img.astype(np.float32)
    # (h_out, w_out, ty, tx) cells, flattened in GLU's order: y outer, x inner.
    pct = yw[:, None, :, None] * xw[None, :, None, :]
    ok = yv[:, None, :, None] & xv[None, :, None, :]
    pct = np.where(ok, pct, _F32(0.0)).astype(np.float32)
    vals = v[yi[:, None, :, None], xi[None, :, None, :]]       # (h_out, w_out, ty, tx, n)
    terms = vals * pct[..., None]
    terms = terms.reshape(h_out, w_out, ty * tx, n)
    totals = np.add.accumulate(terms, axis=2, dtype=np.float32)[:, :, -1]
    area = np.add.accumulate(pct.reshape(h_out, w_out, ty * tx), axis=2,
                             dtype=np.float32)[:, :, -1]
    out = (totals.astype(np.float64) + 0.5) / area[..., None].astype(np.float64)
    return (np.trunc(out).astype(np.int64) & 0xFFFF).astype(np.uint16)


# --- argument checks and client data --------------------------------------------------

def _decode(format, type):
    fmt = PIXEL_FORMATS.get(int(format))
    ptype = PIXEL_TYPES.get(int(type))
    if int(format) == int(K.GL_ABGR_EXT):
        fmt = None                                   # not in GLU's legalFormat
    return fmt, ptype


def _check_args(format, type) -> int:
    """``checkMipmapArgs``: 0 or a GLU error code."""
    fmt, ptype = _decode(format, type)
    if fmt is None or fmt not in _LEGAL_FORMATS or ptype is None or ptype == _PT.DOUBLE:
        return GLU_INVALID_ENUM
    if fmt == _F.STENCIL_INDEX:
        return GLU_INVALID_ENUM
    if not PT.packed_format_ok(fmt, ptype):
        return GLU_INVALID_OPERATION
    if fmt == _F.COLOR_INDEX or ptype == _PT.BITMAP:
        return GLU_INVALID_ENUM                      # texgl deviation, see module docstring
    return 0


def _components(fmt: PixelFormat, ptype: PixelType) -> int:
    """GLU's ``elements_per_group``."""
    if PT.is_packed(ptype):
        return 1
    return {_F.RGB: 3, _F.BGR: 3, _F.LUMINANCE_ALPHA: 2, _F.RGBA: 4, _F.BGRA: 4}.get(fmt, 1)


class _Op:
    """The GLU entry point running in this thread, for argument error messages."""

    def __init__(self):
        import threading
        self._tls = threading.local()

    def get(self) -> str:
        return getattr(self._tls, "name", "glu")

    @contextmanager
    def __call__(self, name):
        saved = self.get()
        self._tls.name = name
        try:
            yield
        finally:
            self._tls.name = saved


_OP = _Op()

#: Working bytes per texel of GLU's image processing (the client image, its
#: 16-bit or typed copy, the rescaled image and the mipmap chain).
_GLU_TEXEL_BYTES = 64


def _affordable(*sizes) -> bool:
    """GLU's malloc: whether images of these texel counts fit the memory budget."""
    return V.within_budget(sum(int(s) for s in sizes) * _GLU_TEXEL_BYTES)


def _client_image(data, fmt, ptype, w, h):
    """The client image as (h, w, n) elements of its type (unpack state applied)."""
    from ..gl._arrays import pixel_bytes
    from ..gl.pixels import array_dtype, pixel_stores
    store = pixel_stores(C.current().state).unpack
    buf = pixel_bytes(data, array_dtype(ptype))
    if buf is None:
        raise ArgumentTypeError(_OP.get(), "data", None, "the image's pixels (bytes or an array)")
    need = PT.required_bytes(fmt, ptype, w, h, 1, store)
    if buf.size < need:
        raise ArgumentValueError(_OP.get(), "data", None, message=(
            f"{_OP.get()}: argument 'data' has {buf.size} bytes, a {w}x{h} image needs {need}"))
    # PT._elements applies row length, skips, alignment and byte swapping.
    el = PT._elements(buf, fmt, ptype, w, h, 1, store)
    n = _components(fmt, ptype)
    return np.ascontiguousarray(el[0].reshape(h, w, n))


@contextmanager
def _gl_as_in_c():
    """Run GL calls the way libGLU's internal calls run: errors only recorded.

    Mesa's libGLU calls the GL from C, so PyOpenGL raises nothing for them;
    the first error stays for glGetError.  Unpack state is set to tight rows
    and restored afterwards, as GLU saves and restores it.
    """
    from ..gl.pixels import pixel_stores
    st = C.current().state
    ps = pixel_stores(st)
    saved_unpack = ps.unpack
    ps.unpack = replace(ps.unpack, alignment=1, row_length=0, skip_rows=0, skip_pixels=0,
                        swap_bytes=False, skip_images=0, image_height=0)
    try:
        with C.quiet():              # this thread only: other threads keep raising
            yield
    finally:
        ps.unpack = saved_unpack


def _closest_fit(target, width, height, internal_format, format, type, one_d: bool):
    """GLU's ``closestFit``: nearest powers of two, halved until a proxy says they fit."""
    from ..gl.texture import glGetTexLevelParameteriv, glTexImage1D, glTexImage2D
    wp, hp = nearest_power(width), nearest_power(height)
    t = int(target)
    cube = {int(K.GL_TEXTURE_CUBE_MAP_POSITIVE_X) + i for i in range(6)}
    while True:
        w1 = wp >> 1 if wp > 1 else wp
        h1 = hp >> 1 if hp > 1 else hp
        if not one_d and t in (int(K.GL_TEXTURE_2D), int(K.GL_PROXY_TEXTURE_2D)):
            proxy = K.GL_PROXY_TEXTURE_2D
            glTexImage2D(proxy, 1, internal_format, w1, h1, 0, format, type, None)
        elif not one_d and t in cube:
            proxy = K.GL_PROXY_TEXTURE_CUBE_MAP
            glTexImage2D(proxy, 1, internal_format, w1, h1, 0, format, type, None)
        else:
            proxy = K.GL_PROXY_TEXTURE_1D
            glTexImage1D(proxy, 1, internal_format, w1, 0, format, type, None)
        got = glGetTexLevelParameteriv(proxy, 1, K.GL_TEXTURE_WIDTH)
        if got is not None and int(got) != 0:
            return wp, hp
        if wp == 1 and hp == 1:
            # GLU's noProxyTextures fallback: clamp to MAX_TEXTURE_SIZE.
            from ..state import limits
            m = limits.MAX_TEXTURE_SIZE
            return min(nearest_power(width), m), min(nearest_power(height), m)
        wp, hp = w1, h1


def _legal_levels(user, base, top, total) -> bool:
    """GLU's ``isLegalLevels``."""
    return not (base < 0 or base < user or top < base or total < top)


# --- 2D ------------------------------------------------------------------------------

def gluBuild2DMipmapLevels(target, internalFormat, width, height, format, type, level,
                           base, max, data) -> int:
    """Upload levels ``base..max`` of the mipmap chain of a power-of-two image.

    The image is level ``level``; GLU halves it down to 1x1 without
    rescaling (SGI GLU 1.3).

    Parameters
    ----------
    target : GLenum
        GL_TEXTURE_2D or a cube-map face.
    internalFormat : GLenum or int
    width, height : int
    format, type : GLenum
    level, base, max : int
        The image's level and the range of levels to upload.
    data : bytes-like or ndarray

    Returns
    -------
    int
        0, or GLU_INVALID_ENUM / GLU_INVALID_OPERATION / GLU_INVALID_VALUE
        (nothing uploaded).
    """
    op = "gluBuild2DMipmapLevels"
    rc = _check_args(format, type)
    if rc:
        return rc
    width, height = V.integer(op, "width", width), V.integer(op, "height", height)
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    user, base, top = V.integer(op, "level", level), V.integer(op, "base", base), \
        V.integer(op, "max", max)
    levels = _pymax(compute_log(width), compute_log(height)) + user
    if not _legal_levels(user, base, top, levels):
        return GLU_INVALID_VALUE
    if not _affordable(width * height):
        return GLU_OUT_OF_MEMORY
    with _OP(op):
        return _run_2d(target, internalFormat, width, height, width, height, format, type,
                       user, base, top, data)


def _pymax(a, b):
    return a if a > b else b


def _run_2d(target, internal_format, width, height, wp, hp, format, type, user, base, top,
            data) -> int:
    fmt, ptype = _decode(format, type)
    img = _client_image(data, fmt, ptype, width, height)
    levels = _pymax(compute_log(wp), compute_log(hp))
    if PT.is_packed(ptype):
        images = [_pack(im, ptype) for im in
                  build_2d_levels(_unpack_packed(img, ptype), wp, hp, levels)]
    else:
        images = build_2d_levels(img, wp, hp, levels)
    from ..gl.texture import glTexImage2D
    with _gl_as_in_c():
        for i, im in enumerate(images):
            lev = user + i
            if base <= lev <= top:
                glTexImage2D(target, lev, internal_format, im.shape[1], im.shape[0], 0,
                             format, type, np.ascontiguousarray(im))
    return 0


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data) -> int:
    """Build and upload a complete 2D mipmap chain (SGI GLU).

    A non-power-of-two image is first rescaled to :func:`nearest_power`
    sizes (capped by what a proxy texture accepts); each further level
    halves the one above.

    Parameters
    ----------
    target : GLenum
        GL_TEXTURE_2D or a cube-map face.
    internalFormat : GLenum or int
    width, height : int
    format, type : GLenum
    data : bytes-like or ndarray
        Read with the current GL_UNPACK_* state.

    Returns
    -------
    int
        0, or GLU_INVALID_ENUM / GLU_INVALID_OPERATION / GLU_INVALID_VALUE
        (nothing uploaded).
    """
    op = "gluBuild2DMipmaps"
    rc = _check_args(format, type)
    if rc:
        return rc
    width, height = V.integer(op, "width", width), V.integer(op, "height", height)
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    if not _affordable(width * height):
        return GLU_OUT_OF_MEMORY
    with _gl_as_in_c():
        wp, hp = _closest_fit(target, width, height, internalFormat, format, type, False)
    if not _affordable(width * height, wp * hp):
        return GLU_OUT_OF_MEMORY
    levels = _pymax(compute_log(wp), compute_log(hp))
    with _OP(op):
        return _run_2d(target, internalFormat, width, height, wp, hp, format, type, 0, 0,
                       levels, data)


# --- 1D ------------------------------------------------------------------------------

def _run_1d(target, internal_format, width, wp, format, type, user, base, top, data) -> int:
    from ..gl.texture import glTexImage1D
    fmt, ptype = _decode(format, type)
    img = _client_image(data, fmt, ptype, width, 1)
    if PT.is_packed(ptype):
        u = _fill_packed(img, ptype)
    else:
        u = _fill_ushort(img, ptype)
    levels = compute_log(wp) + user
    cur, new_w = u, wp
    with _gl_as_in_c():
        for lev in range(user, levels + 1):
            if cur.shape[1] != new_w:
                cur = scale_image_ushort(cur, new_w, 1)
            if base <= lev <= top:
                glTexImage1D(target, lev, internal_format, new_w, 0, format,
                             K.GL_UNSIGNED_SHORT, np.ascontiguousarray(cur))
            if new_w > 1:
                new_w //= 2
    return 0


def gluBuild1DMipmapLevels(target, internalFormat, width, format, type, level, base, max,
                           data) -> int:
    """Upload levels ``base..max`` of the 1D mipmap chain of a power-of-two image.

    Returns
    -------
    int
        0 or a GLU error code (nothing uploaded).
    """
    op = "gluBuild1DMipmapLevels"
    rc = _check_args(format, type)
    if rc:
        return rc
    width = V.integer(op, "width", width)
    if width < 1:
        return GLU_INVALID_VALUE
    user, base, top = V.integer(op, "level", level), V.integer(op, "base", base), \
        V.integer(op, "max", max)
    if not _legal_levels(user, base, top, compute_log(width) + user):
        return GLU_INVALID_VALUE
    if not _affordable(width):
        return GLU_OUT_OF_MEMORY
    with _OP(op):
        return _run_1d(target, internalFormat, width, width, format, type, user, base, top,
                       data)


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data) -> int:
    """Build and upload a complete 1D mipmap chain (SGI GLU).

    GLU works on 16-bit values here: every level is scaled from the one
    above with the generic box filter and uploaded as GL_UNSIGNED_SHORT.

    Returns
    -------
    int
        0 or a GLU error code (nothing uploaded).
    """
    op = "gluBuild1DMipmaps"
    rc = _check_args(format, type)
    if rc:
        return rc
    width = V.integer(op, "width", width)
    if width < 1:
        return GLU_INVALID_VALUE
    if not _affordable(width):
        return GLU_OUT_OF_MEMORY
    with _gl_as_in_c():
        wp, _ = _closest_fit(target, width, 1, internalFormat, format, type, True)
    with _OP(op):
        return _run_1d(target, internalFormat, width, wp, format, type, 0, 0, compute_log(wp),
                       data)


# --- gluScaleImage -------------------------------------------------------------------

def gluScaleImage(format, widthin, heightin, typein, datain, widthout, heightout, typeout,
                  dataout=None):
    """Scale an image (SGI GLU, through 16-bit values; see the module docstring).

    Parameters
    ----------
    format : GLenum
    widthin, heightin : int
    typein : GLenum
    datain : bytes-like or ndarray
        Read with the GL_UNPACK_* state.
    widthout, heightout : int
    typeout : GLenum
    dataout : writable buffer (ndarray, bytearray), optional
        Receives the packed result (GL_PACK_* state).  PyOpenGL requires it;
        texgl also accepts None.

    Returns
    -------
    int or (int, ndarray)
        The GLU error code (0 on success); with ``dataout=None`` also the
        result as a flat uint8 array (None on error).
    """
    def ret(code, arr=None):
        return code if dataout is not None else (code, arr)

    op = "gluScaleImage"
    wi, hi = V.integer(op, "widthin", widthin), V.integer(op, "heightin", heightin)
    wo, ho = V.integer(op, "widthout", widthout), V.integer(op, "heightout", heightout)
    if wi == 0 or hi == 0 or wo == 0 or ho == 0:
        return ret(0, np.zeros(0, np.uint8))
    if wi < 0 or hi < 0 or wo < 0 or ho < 0:
        return ret(GLU_INVALID_VALUE)
    for t in (typein, typeout):
        rc = _check_args(format, t)
        if rc:
            return ret(rc)
    fmt, pin = _decode(format, typein)
    _, pout = _decode(format, typeout)
    from ..gl.pixels import pixel_stores as _ps
    if not _affordable(wi * hi, wo * ho) or not V.within_budget(
            PT.required_bytes(fmt, pout, wo, ho, 1, _ps(C.current().state).pack)):
        return ret(GLU_OUT_OF_MEMORY)
    with _OP(op):
        img = _client_image(datain, fmt, pin, wi, hi)
    u = _fill_packed(img, pin) if PT.is_packed(pin) else _fill_ushort(img, pin)
    res = scale_image_ushort(u, wo, ho)
    el = _empty_packed(res, pout) if PT.is_packed(pout) else _empty_ushort(res, pout)
    from ..gl.pixels import pixel_stores
    store = pixel_stores(C.current().state).pack
    packed = _pack_elements(el, fmt, pout, wo, ho, store)
    if dataout is None:
        return ret(0, packed)
    out = np.frombuffer(dataout, np.uint8) if not isinstance(dataout, np.ndarray) \
        else dataout.reshape(-1).view(np.uint8)
    n = min(out.size, packed.size)
    out[:n] = packed[:n]
    return ret(0)


def _pack_elements(el: np.ndarray, fmt, ptype, w, h, store) -> np.ndarray:
    """Lay (h, w, n) elements out in client memory with the pack state (bytes)."""
    need = PT.required_bytes(fmt, ptype, w, h, 1, store)
    buf = np.zeros(need, np.uint8)
    view = PT._view(buf, fmt, ptype, w, h, 1, store, writeable=True)
    raw = np.ascontiguousarray(el).reshape(h, -1)
    if store.swap_bytes and raw.dtype.itemsize > 1:
        raw = raw.byteswap()
    view[0] = raw.view(np.uint8).reshape(h, -1)
    return buf


# --- packed pixel types (float components, not verified against libGLU) ----------------

_PACKED = {
    # type: (dtype, [(shift, bits)] in component order r, g, b[, a])
    _PT.UNSIGNED_BYTE_3_3_2: (np.uint8, [(5, 3), (2, 3), (0, 2)]),
    _PT.UNSIGNED_BYTE_2_3_3_REV: (np.uint8, [(0, 3), (3, 3), (6, 2)]),
    _PT.UNSIGNED_SHORT_5_6_5: (np.uint16, [(11, 5), (5, 6), (0, 5)]),
    _PT.UNSIGNED_SHORT_5_6_5_REV: (np.uint16, [(0, 5), (5, 6), (11, 5)]),
    _PT.UNSIGNED_SHORT_4_4_4_4: (np.uint16, [(12, 4), (8, 4), (4, 4), (0, 4)]),
    _PT.UNSIGNED_SHORT_4_4_4_4_REV: (np.uint16, [(0, 4), (4, 4), (8, 4), (12, 4)]),
    _PT.UNSIGNED_SHORT_5_5_5_1: (np.uint16, [(11, 5), (6, 5), (1, 5), (0, 1)]),
    _PT.UNSIGNED_SHORT_1_5_5_5_REV: (np.uint16, [(0, 5), (5, 5), (10, 5), (15, 1)]),
    _PT.UNSIGNED_INT_8_8_8_8: (np.uint32, [(24, 8), (16, 8), (8, 8), (0, 8)]),
    _PT.UNSIGNED_INT_8_8_8_8_REV: (np.uint32, [(0, 8), (8, 8), (16, 8), (24, 8)]),
    _PT.UNSIGNED_INT_10_10_10_2: (np.uint32, [(22, 10), (12, 10), (2, 10), (0, 2)]),
    _PT.UNSIGNED_INT_2_10_10_10_REV: (np.uint32, [(0, 10), (10, 10), (20, 10), (30, 2)]),
}


def _unpack_packed(img: np.ndarray, ptype) -> np.ndarray:
    """(h, w, 1) packed groups -> (h, w, c) float32 components in [0, 1] (GLU extract*)."""
    _, fields = _PACKED[ptype]
    p = img[..., 0].astype(np.uint64)
    return np.stack([((p >> s) & ((1 << b) - 1)).astype(np.float32) / _F32((1 << b) - 1)
                     for s, b in fields], axis=-1)


def _pack(comps: np.ndarray, ptype) -> np.ndarray:
    """Float components -> packed groups, rounding with + 0.5 (GLU shove*)."""
    dtype, fields = _PACKED[ptype]
    p = np.zeros(comps.shape[:2], np.uint64)
    for i, (s, b) in enumerate(fields):
        q = np.trunc(comps[..., i].astype(np.float64) * ((1 << b) - 1) + 0.5).astype(np.uint64)
        p |= (q & ((1 << b) - 1)) << s
    return p.astype(dtype)[..., None]


def _fill_packed(img, ptype) -> np.ndarray:
    c = _unpack_packed(img, ptype)
    return np.trunc(c * _F32(65535.0)).astype(np.uint16)


def _empty_packed(u, ptype) -> np.ndarray:
    return _pack(u.astype(np.float32) / _F32(65535.0), ptype)
