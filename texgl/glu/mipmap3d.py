"""gluBuild3DMipmaps and gluBuild3DMipmapLevels (GLU 1.3), as SGI's libGLU builds them.

The client image (read with the GL_UNPACK_* state, image height and skipped
images included) is rescaled to powers of two when needed (gluScaleImage3D's
box filter), then each level halves the one above by averaging its 2 x 2 x 2
texels (fewer where a dimension is already 1).  libGLU does this in float on
the client type's values and stores back with C's truncating cast
(halveImage3D's extract / shove functions); packed types go through their
components.  Every level is uploaded with glTexImage3D in the client's
format and type.
"""

from __future__ import annotations

import numpy as np

from ..gl import _check as V
from ..gl import constants as K
from ..pipeline import pixel_transfer as PT
from .errors import GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY
from .mipmap import (_OP, _affordable, _check_args, _decode, _empty_packed, _empty_ushort,
                     _fill_packed, _fill_ushort, _generic_terms, _gl_as_in_c, _legal_levels,
                     _pack, _to_type, _unpack_packed, compute_log, nearest_power)

__all__ = ["gluBuild3DMipmaps", "gluBuild3DMipmapLevels"]


def _client_volume(data, fmt, ptype, w, h, d):
    """The client image as (d, h, w, n) elements of its type (unpack state applied)."""
    from ..errors import ArgumentTypeError, ArgumentValueError
    from ..gl import _context as C
    from ..gl._arrays import pixel_bytes
    from ..gl.pixels import array_dtype, pixel_stores
    from .mipmap import _components
    store = pixel_stores(C.current().state).unpack
    buf = pixel_bytes(data, array_dtype(ptype))
    op = _OP.get()
    if buf is None:
        raise ArgumentTypeError(op, "data", None, "the image's pixels (bytes or an array)")
    need = PT.required_bytes(fmt, ptype, w, h, d, store)
    if buf.size < need:
        raise ArgumentValueError(op, "data", None, message=(
            f"{op}: argument 'data' has {buf.size} bytes, a {w}x{h}x{d} image needs {need}"))
    el = PT._elements(buf, fmt, ptype, w, h, d, store)
    return np.ascontiguousarray(el.reshape(d, h, w, _components(fmt, ptype)))


def scale_volume_ushort(u: np.ndarray, w_out: int, h_out: int, d_out: int) -> np.ndarray:
    """gluScaleImage3D's ``scaleInternal3D`` on GLushort data (h, w, d) -> (d_out, h_out, w_out).

    Each output texel is the box average of the input over its footprint
    (of width 1 where the axis is enlarged), indices wrapping around, the
    products of the axes' float percents summed in float in GLU's loop order
    (z outer, x inner), then (total + 0.5) / volume truncated to GLushort.
    """
    d, h, w, n = u.shape
    zi, zw, zv = _generic_terms(d, d_out)
    yi, yw, yv = _generic_terms(h, h_out)
    xi, xw, xv = _generic_terms(w, w_out)
    tz, ty, tx = zi.shape[1], yi.shape[1], xi.shape[1]
    pct = (xw[None, None, :, None, None, :] * yw[None, :, None, None, :, None]
           * zw[:, None, None, :, None, None]).astype(np.float32)
    ok = zv[:, None, None, :, None, None] & yv[None, :, None, None, :, None] \
        & xv[None, None, :, None, None, :]
    pct = np.where(ok, pct, np.float32(0.0)).astype(np.float32)      # (d, h, w, tz, ty, tx)
    vals = u.astype(np.float32)[zi[:, None, None, :, None, None], yi[None, :, None, None, :, None],
                                xi[None, None, :, None, None, :]]   # (d, h, w, tz, ty, tx, n)
    terms = (vals * pct[..., None]).reshape(d_out, h_out, w_out, tz * ty * tx, n)
    totals = np.add.accumulate(terms, axis=3, dtype=np.float32)[:, :, :, -1]
    volume = np.add.accumulate(pct.reshape(d_out, h_out, w_out, -1), axis=3,
                               dtype=np.float32)[:, :, :, -1]
    out = (totals + np.float32(0.5)) / volume[..., None]
    return (np.trunc(out.astype(np.float64)).astype(np.int64) & 0xFFFF).astype(np.uint16)


def _halve(v: np.ndarray) -> np.ndarray:
    """One level: the mean of 2 x 2 x 2 texels (2 only along axes longer than 1)."""
    d, h, w = v.shape[:3]
    sd, sh, sw = (2 if d > 1 else 1), (2 if h > 1 else 1), (2 if w > 1 else 1)
    d2, h2, w2 = d // sd, h // sh, w // sw
    t = v[:d2 * sd, :h2 * sh, :w2 * sw]
    return t.reshape(d2, sd, h2, sh, w2, sw, -1).mean(axis=(1, 3, 5))


def _ptype_of(dtype):
    """The client PixelType of an unpacked element array (its numpy dtype)."""
    from ..pipeline.modes import PixelType as P
    return {np.dtype(np.uint8): P.UNSIGNED_BYTE, np.dtype(np.int8): P.BYTE,
            np.dtype(np.uint16): P.UNSIGNED_SHORT, np.dtype(np.int16): P.SHORT,
            np.dtype(np.uint32): P.UNSIGNED_INT, np.dtype(np.int32): P.INT,
            np.dtype(np.float32): P.FLOAT}[np.dtype(dtype)]


def build_3d_levels(img: np.ndarray, dims_pow2: tuple, packed_type=None) -> list:
    """The levels of a 3D mipmap chain, largest first, in the client's element type.

    ``img`` is (d, h, w, n) elements; ``dims_pow2`` the (w, h, d) of the first
    level; ``packed_type`` a packed PixelType (values then go through their
    float components and back with GLU's rounding).
    """
    wp, hp, dp = dims_pow2
    if img.shape[:3] != (dp, hp, wp):
        # gluScaleImage3D: to GLushort (fillImage3D), rescale, back to the type.
        flat = img.reshape(-1, 1, img.shape[-1])
        if packed_type is not None:
            u = _fill_packed(flat, packed_type)
        else:
            u = _fill_ushort(flat, _ptype_of(img.dtype))
        u = scale_volume_ushort(u.reshape(img.shape[:3] + (-1,)), wp, hp, dp)
        flat = u.reshape(-1, 1, u.shape[-1])
        back = (_empty_packed(flat, packed_type) if packed_type is not None
                else _empty_ushort(flat, _ptype_of(img.dtype)))
        img = back.reshape(u.shape[:3] + (-1,))
    if packed_type is not None:
        v = _unpack_packed(img.reshape(-1, 1, 1), packed_type).reshape(
            img.shape[:3] + (-1,)).astype(np.float64)
    else:
        v = img.astype(np.float64)

    def store(x):
        if packed_type is not None:
            flat = _pack(x.reshape(-1, 1, x.shape[-1]).astype(np.float32), packed_type)
            return flat.reshape(x.shape[:3] + (1,))
        return _to_type(x, img.dtype)
    cur = store(v)
    out = [cur]
    while cur.shape[:3] != (1, 1, 1):
        v = _halve(v if packed_type is not None else cur.astype(np.float64))
        cur = store(v)
        out.append(cur)
    return out


def _closest_fit_3d(target, width, height, depth, internal_format, format, type):
    """GLU's closestFit3D: the nearest powers of two, halved until a proxy accepts them."""
    from ..gl.texture import glGetTexLevelParameteriv, glTexImage3D
    wp, hp, dp = nearest_power(width), nearest_power(height), nearest_power(depth)
    while True:
        w1, h1, d1 = (max(wp >> 1, 1), max(hp >> 1, 1), max(dp >> 1, 1))
        glTexImage3D(K.GL_PROXY_TEXTURE_3D, 1, internal_format, w1, h1, d1, 0, format, type,
                     None)
        got = glGetTexLevelParameteriv(K.GL_PROXY_TEXTURE_3D, 1, K.GL_TEXTURE_WIDTH)
        if got is not None and int(got) != 0:
            return wp, hp, dp
        if wp == 1 and hp == 1 and dp == 1:
            return 1, 1, 1
        wp, hp, dp = w1, h1, d1


def _run(target, internal_format, dims, dims_pow2, format, type, user, base, top, data) -> int:
    from ..gl.texture import glTexImage3D
    fmt, ptype = _decode(format, type)
    img = _client_volume(data, fmt, ptype, *dims)
    images = build_3d_levels(img, dims_pow2, ptype if PT.is_packed(ptype) else None)
    with _gl_as_in_c():
        for i, im in enumerate(images):
            lev = user + i
            if base <= lev <= top:
                d, h, w = im.shape[:3]
                glTexImage3D(target, lev, internal_format, w, h, d, 0, format, type,
                             np.ascontiguousarray(im))
    return 0


def _sizes(op, width, height, depth):
    dims = tuple(V.integer(op, a, v) for a, v in (("width", width), ("height", height),
                                                   ("depth", depth)))
    return dims if min(dims) >= 1 else None


def gluBuild3DMipmapLevels(target, internalFormat, width, height, depth, format, type, level,
                           base, max, data) -> int:
    """Upload levels ``base..max`` of the 3D mipmap chain of a power-of-two image
    (image level ``level``); returns 0 or a GLU error code (nothing uploaded)."""
    op = "gluBuild3DMipmapLevels"
    rc = _check_args(format, type)
    if rc:
        return rc
    dims = _sizes(op, width, height, depth)
    if dims is None:
        return GLU_INVALID_VALUE
    user, base_, top = (V.integer(op, "level", level), V.integer(op, "base", base),
                        V.integer(op, "max", max))
    levels = int(np.max([compute_log(v) for v in dims])) + user
    if not _legal_levels(user, base_, top, levels):
        return GLU_INVALID_VALUE
    if not _affordable(dims[0] * dims[1] * dims[2]):
        return GLU_OUT_OF_MEMORY
    with _OP(op):
        return _run(target, internalFormat, dims, dims, format, type, user, base_, top, data)


def gluBuild3DMipmaps(target, internalFormat, width, height, depth, format, type, data) -> int:
    """Build and upload a complete 3D mipmap chain (GLU 1.3): a non-power-of-two image
    is first rescaled to the nearest powers of two a proxy texture accepts.

    Returns
    -------
    int
        0, or GLU_INVALID_ENUM / GLU_INVALID_OPERATION / GLU_INVALID_VALUE /
        GLU_OUT_OF_MEMORY (nothing uploaded).
    """
    op = "gluBuild3DMipmaps"
    rc = _check_args(format, type)
    if rc:
        return rc
    dims = _sizes(op, width, height, depth)
    if dims is None:
        return GLU_INVALID_VALUE
    if not _affordable(dims[0] * dims[1] * dims[2]):
        return GLU_OUT_OF_MEMORY
    with _gl_as_in_c():
        pow2 = _closest_fit_3d(target, *dims, internalFormat, format, type)
    if not _affordable(dims[0] * dims[1] * dims[2], pow2[0] * pow2[1] * pow2[2]):
        return GLU_OUT_OF_MEMORY
    levels = int(np.max([compute_log(v) for v in pow2]))
    with _OP(op):
        return _run(target, internalFormat, dims, pow2, format, type, 0, 0, levels, data)
