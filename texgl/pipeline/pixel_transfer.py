"""Pixel transfer: client memory <-> float component arrays (spec 3.6 and 4.3.2).

Unpacking (glTexImage, glTexSubImage) turns a client buffer into float32
RGBA groups; packing (glReadPixels, glGetTexImage) does the reverse.  Both
address the client memory the same way (spec 3.6.4, "Unpacking", and 4.3.2):

* a group is one pixel; a packed type (``UNSIGNED_SHORT_5_6_5`` ...) holds a
  whole group in one element, otherwise a group is one element per
  component;
* a row is ``row_length`` (or ``width``) groups, padded to ``alignment``
  bytes when the element size is smaller than the alignment;
* an image (3D) is ``image_height`` (or ``height``) rows;
* ``skip_pixels``, ``skip_rows`` and ``skip_images`` move the start.

All the addressing is one strided numpy view of the buffer; no Python loop
visits a pixel.

Conversions (spec 2.1.2 table 2.9 and 3.6.4, Mesa format_utils.h):

* unsigned integers: ``c / (2^n - 1)``;
* signed integers: ``max(c / (2^(n-1) - 1), -1)`` -- the modern rule Mesa
  follows (``_mesa_snorm_to_float``), *not* GL 1.x's ``(2c + 1) / (2^n - 1)``;
  clamping to [0, 1] happens when the value is stored into an unsigned
  normalized texture, so negative values become 0;
* ``FLOAT`` and ``DOUBLE`` as they are.

Conversion to RGBA (spec 3.6.4, "Conversion to RGB" and "Final Expansion to
RGBA"): LUMINANCE is copied into R, G and B; missing colour components
become 0 and a missing alpha 1.

The pixel transfer operations of spec 3.6.5 are at the end: scale and bias,
the RGBA maps under MAP_COLOR, depth scale and bias, index shift and offset
and S_TO_S under MAP_STENCIL (:class:`PixelTransfer`), and colour indices
to RGBA through the I_TO_R .. I_TO_A maps (:func:`index_to_rgba`).  Not
provided: the imaging subset (colour table, convolution, colour matrix),
which Mesa lacks too; ``BITMAP`` data is not unpacked here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .modes import PixelFormat, PixelType

__all__ = [
    "PixelStore", "format_components", "type_info", "is_packed", "packed_format_ok",
    "group_layout", "required_bytes", "unpack_pixels", "unpack_rgba", "to_rgba",
    "pack_pixels", "from_rgba", "unpack_indices", "index_to_rgba",
]


@dataclass(frozen=True)
class PixelStore:
    """glPixelStore parameters for one direction, pack or unpack (spec 3.6.1 table 3.1).

    Attributes
    ----------
    alignment : int
        Row alignment in bytes: 1, 2, 4 or 8.
    row_length, skip_pixels, skip_rows, image_height, skip_images : int
        Addressing of the client image; 0 for row_length / image_height means
        "the width / height of the image".
    swap_bytes : bool
        Reverse the bytes of each multi-byte element.
    lsb_first : bool
        Bit order of BITMAP data (stored only; bitmaps are not unpacked here).
    """

    alignment: int = 4
    row_length: int = 0
    skip_pixels: int = 0
    skip_rows: int = 0
    image_height: int = 0
    skip_images: int = 0
    swap_bytes: bool = False
    lsb_first: bool = False


# Components of each client format, as indices into (R, G, B, A); 'L' is
# luminance, 'D' depth, 'S' stencil index, 'I' colour index (spec table 3.6).
_FORMAT_COMPONENTS = {
    PixelFormat.RED: (0,),
    PixelFormat.GREEN: (1,),
    PixelFormat.BLUE: (2,),
    PixelFormat.ALPHA: (3,),
    PixelFormat.RGB: (0, 1, 2),
    PixelFormat.RGBA: (0, 1, 2, 3),
    PixelFormat.BGR: (2, 1, 0),
    PixelFormat.BGRA: (2, 1, 0, 3),
    PixelFormat.LUMINANCE: ("L",),
    PixelFormat.LUMINANCE_ALPHA: ("L", 3),
    PixelFormat.DEPTH_COMPONENT: ("D",),
    PixelFormat.STENCIL_INDEX: ("S",),
    PixelFormat.COLOR_INDEX: ("I",),
}


def format_components(fmt: PixelFormat) -> tuple:
    """The components of a client format, in memory order (spec table 3.6).

    Integers index (R, G, B, A); ``'L'`` is luminance, ``'D'`` depth,
    ``'S'`` a stencil index, ``'I'`` a colour index.
    """
    return _FORMAT_COMPONENTS[PixelFormat(fmt)]


# Element types: (numpy dtype, bits, signed) (spec table 3.5).
_SCALAR_TYPES = {
    PixelType.UNSIGNED_BYTE: (np.uint8, 8, False),
    PixelType.BYTE: (np.int8, 8, True),
    PixelType.UNSIGNED_SHORT: (np.uint16, 16, False),
    PixelType.SHORT: (np.int16, 16, True),
    PixelType.UNSIGNED_INT: (np.uint32, 32, False),
    PixelType.INT: (np.int32, 32, True),
    PixelType.FLOAT: (np.float32, 32, True),
    PixelType.DOUBLE: (np.float64, 64, True),
    PixelType.BITMAP: (np.uint8, 8, False),
}

# Packed types: element dtype, then (bits, shift) of the 1st, 2nd, ...
# component in the format's order (spec tables 3.8-3.11: the first component
# sits in the most significant bits, _REV puts it in the least significant).
_PACKED_TYPES = {
    PixelType.UNSIGNED_BYTE_3_3_2: (np.uint8, ((3, 5), (3, 2), (2, 0))),
    PixelType.UNSIGNED_BYTE_2_3_3_REV: (np.uint8, ((3, 0), (3, 3), (2, 6))),
    PixelType.UNSIGNED_SHORT_5_6_5: (np.uint16, ((5, 11), (6, 5), (5, 0))),
    PixelType.UNSIGNED_SHORT_5_6_5_REV: (np.uint16, ((5, 0), (6, 5), (5, 11))),
    PixelType.UNSIGNED_SHORT_4_4_4_4: (np.uint16, ((4, 12), (4, 8), (4, 4), (4, 0))),
    PixelType.UNSIGNED_SHORT_4_4_4_4_REV: (np.uint16, ((4, 0), (4, 4), (4, 8), (4, 12))),
    PixelType.UNSIGNED_SHORT_5_5_5_1: (np.uint16, ((5, 11), (5, 6), (5, 1), (1, 0))),
    PixelType.UNSIGNED_SHORT_1_5_5_5_REV: (np.uint16, ((5, 0), (5, 5), (5, 10), (1, 15))),
    PixelType.UNSIGNED_INT_8_8_8_8: (np.uint32, ((8, 24), (8, 16), (8, 8), (8, 0))),
    PixelType.UNSIGNED_INT_8_8_8_8_REV: (np.uint32, ((8, 0), (8, 8), (8, 16), (8, 24))),
    PixelType.UNSIGNED_INT_10_10_10_2: (np.uint32, ((10, 22), (10, 12), (10, 2), (2, 0))),
    PixelType.UNSIGNED_INT_2_10_10_10_REV: (np.uint32, ((10, 0), (10, 10), (10, 20), (2, 30))),
}


def is_packed(ptype: PixelType) -> bool:
    """True for the packed types of spec table 3.8 (one element per group)."""
    return PixelType(ptype) in _PACKED_TYPES


def type_info(ptype: PixelType):
    """(numpy dtype, element size in bytes) of a pixel type."""
    ptype = PixelType(ptype)
    if ptype in _PACKED_TYPES:
        dt = np.dtype(_PACKED_TYPES[ptype][0])
    else:
        dt = np.dtype(_SCALAR_TYPES[ptype][0])
    return dt, dt.itemsize


def packed_format_ok(fmt: PixelFormat, ptype: PixelType) -> bool:
    """Whether a packed type may be used with a format (spec 3.6.4, table 3.8).

    The 3-component packed types go with RGB only; the 4-component ones with
    RGBA or BGRA (as Mesa, which rejects BGR with 5_6_5).  Non-packed types
    go with anything.
    """
    ptype = PixelType(ptype)
    if ptype not in _PACKED_TYPES:
        return True
    n = len(_PACKED_TYPES[ptype][1])
    if n == 3:
        return PixelFormat(fmt) == PixelFormat.RGB
    return PixelFormat(fmt) in (PixelFormat.RGBA, PixelFormat.BGRA)


def group_layout(fmt: PixelFormat, ptype: PixelType) -> tuple:
    """(elements per group, bytes per element) of a format/type pair."""
    _, size = type_info(ptype)
    if is_packed(ptype):
        return 1, size
    return len(format_components(fmt)), size


def _layout(fmt, ptype, width, height, depth, store: PixelStore):
    """Byte offset of the first group, and byte strides of images and rows."""
    n, s = group_layout(fmt, ptype)
    l = store.row_length if store.row_length > 0 else width
    a = store.alignment
    if s >= a:
        k = n * l                                   # elements per row
    else:
        k = (a // s) * -(-(s * n * l) // a)         # a/s * ceil(s n l / a)
    rows = store.image_height if store.image_height > 0 else height
    image_stride = k * rows
    start = store.skip_images * image_stride + store.skip_rows * k + store.skip_pixels * n
    return start * s, image_stride * s, k * s, width * n * s


def required_bytes(fmt: PixelFormat, ptype: PixelType, width: int, height: int = 1,
                   depth: int = 1, store: PixelStore = PixelStore()) -> int:
    """Bytes of client memory an image of this size touches (spec 3.6.4).

    Counts from the start of the buffer to the last byte of the last group,
    skips included, so an API can reject data that is too short (Mesa's
    PBO bounds check does the same).

    Parameters
    ----------
    fmt : PixelFormat
    ptype : PixelType
    width, height, depth : int
        Image size in pixels (height 1 for 1D, depth 1 for 1D/2D).
    store : PixelStore

    Returns
    -------
    int
        0 when the image is empty.
    """
    if width <= 0 or height <= 0 or depth <= 0:
        return 0
    start, istride, rstride, rbytes = _layout(fmt, ptype, width, height, depth, store)
    return start + (depth - 1) * istride + (height - 1) * rstride + rbytes


def _view(buf: np.ndarray, fmt, ptype, width, height, depth, store, writeable=False):
    start, istride, rstride, rbytes = _layout(fmt, ptype, width, height, depth, store)
    return np.lib.stride_tricks.as_strided(
        buf[start:], shape=(depth, height, rbytes), strides=(istride, rstride, 1),
        writeable=writeable)


def _elements(data, fmt, ptype, width, height, depth, store) -> np.ndarray:
    """The elements of an image as a (d, h, w * n) array of the type's dtype."""
    buf = np.frombuffer(data, np.uint8) if not isinstance(data, np.ndarray) else data
    buf = buf.reshape(-1).view(np.uint8)
    need = required_bytes(fmt, ptype, width, height, depth, store)
    if buf.shape[0] < need:
        raise ValueError(f"pixel data has {buf.shape[0]} bytes, the image needs {need}")
    dt, s = type_info(ptype)
    raw = np.ascontiguousarray(_view(buf, fmt, ptype, width, height, depth, store))
    el = raw.view(dt)
    if store.swap_bytes and s > 1:
        el = el.byteswap()
    return el


def _normalize(el: np.ndarray, ptype: PixelType) -> np.ndarray:
    """Element values to float32 (spec table 2.9, Mesa's snorm rule)."""
    _, bits, signed = _SCALAR_TYPES[ptype]
    if ptype in (PixelType.FLOAT, PixelType.DOUBLE):
        return el.astype(np.float32)
    if bits <= 16:
        # Exact in float32, and a float32 division is correctly rounded.
        x = el.astype(np.float32)
        if signed:
            return np.maximum(x / np.float32((1 << (bits - 1)) - 1), np.float32(-1.0))
        return x / np.float32((1 << bits) - 1)
    x = el.astype(np.float64)
    if signed:
        return np.maximum(x / float((1 << (bits - 1)) - 1), -1.0).astype(np.float32)
    return (x / float((1 << bits) - 1)).astype(np.float32)


def unpack_pixels(data, fmt: PixelFormat, ptype: PixelType, width: int, height: int = 1,
                  depth: int = 1, store: PixelStore = PixelStore(),
                  normalized: bool = True) -> np.ndarray:
    """Unpack client memory into one float32 value per component (spec 3.6.4).

    Parameters
    ----------
    data : bytes-like or ndarray of uint8
        The raw client buffer, starting where the GL pointer points.
    fmt : PixelFormat
    ptype : PixelType
        Must suit ``fmt`` (see :func:`packed_format_ok`); not BITMAP.
    width, height, depth : int
    store : PixelStore
        The unpack parameters.
    normalized : bool
        False returns integer types' values unscaled (stencil indices).

    Returns
    -------
    ndarray of float32, shape (depth, height, width, n)
        n components in the format's memory order (``format_components``).

    Raises
    ------
    ValueError
        If ``data`` is shorter than :func:`required_bytes`.
    """
    fmt, ptype = PixelFormat(fmt), PixelType(ptype)
    comps = format_components(fmt)
    n = len(comps)
    if width <= 0 or height <= 0 or depth <= 0:
        return np.zeros((max(depth, 0), max(height, 0), max(width, 0), n), np.float32)
    el = _elements(data, fmt, ptype, width, height, depth, store)
    if ptype in _PACKED_TYPES:
        fields = _PACKED_TYPES[ptype][1]
        v = el.astype(np.uint32).reshape(depth, height, width)
        out = np.empty((depth, height, width, n), np.float32)
        for c, (bits, shift) in enumerate(fields):
            out[..., c] = ((v >> shift) & ((1 << bits) - 1)) / np.float32((1 << bits) - 1)
        return out
    el = el.reshape(depth, height, width, n)
    if not normalized:
        return el.astype(np.float32)
    return _normalize(el, ptype)


def unpack_indices(data, ptype: PixelType, width: int, height: int = 1, depth: int = 1,
                   store: PixelStore = PixelStore()) -> np.ndarray:
    """Colour or stencil indices of client memory, shape (depth, height, width), int64.

    Index elements are not converted to floating point (spec 3.6.4,
    "Conversion to floating-point" applies to components only): each is taken
    as a 32-bit unsigned integer, as Mesa's ``extract_uint_indexes`` casts it
    (a signed -1 becomes 0xFFFFFFFF; a float index is truncated).  Not BITMAP.
    """
    ptype = PixelType(ptype)
    if width <= 0 or height <= 0 or depth <= 0:
        return np.zeros((max(depth, 0), max(height, 0), max(width, 0)), np.int64)
    el = _elements(data, PixelFormat.COLOR_INDEX, ptype, width, height, depth, store)
    el = el.reshape(depth, height, width)
    if ptype in (PixelType.FLOAT, PixelType.DOUBLE):
        el = np.trunc(np.clip(np.nan_to_num(el.astype(np.float64)), -2.0 ** 62, 2.0 ** 62))
    return el.astype(np.int64) & 0xFFFFFFFF


def to_rgba(comps: np.ndarray, fmt: PixelFormat) -> np.ndarray:
    """Expand unpacked colour components to RGBA (spec 3.6.4).

    Luminance goes to R, G and B ("Conversion to RGB"); missing colour
    components are 0 and a missing alpha is 1 ("Final Expansion to RGBA").

    Parameters
    ----------
    comps : ndarray of float32, shape (..., n)
        From :func:`unpack_pixels`.
    fmt : PixelFormat
        A colour format (not DEPTH_COMPONENT, STENCIL_INDEX, COLOR_INDEX).

    Returns
    -------
    ndarray of float32, shape (..., 4)
    """
    fmt = PixelFormat(fmt)
    out = np.zeros(comps.shape[:-1] + (4,), np.float32)
    out[..., 3] = 1.0
    for i, c in enumerate(format_components(fmt)):
        if c == "L":
            out[..., 0:3] = comps[..., i:i + 1]
        elif isinstance(c, int):
            out[..., c] = comps[..., i]
        else:
            raise ValueError(f"{fmt.name} is not a colour format")
    return out


def unpack_rgba(data, fmt: PixelFormat, ptype: PixelType, width: int, height: int = 1,
                depth: int = 1, store: PixelStore = PixelStore()) -> np.ndarray:
    """Unpack a colour image straight to float32 RGBA, shape (depth, height, width, 4).

    See :func:`unpack_pixels` and :func:`to_rgba`.
    """
    return to_rgba(unpack_pixels(data, fmt, ptype, width, height, depth, store), fmt)


def from_rgba(rgba: np.ndarray, fmt: PixelFormat, luminance: str = "sum") -> np.ndarray:
    """Select a client format's components from RGBA (spec 4.3.2).

    Parameters
    ----------
    rgba : ndarray of float32, shape (..., 4)
    fmt : PixelFormat
        A colour format.
    luminance : {'sum', 'red'}
        How L is formed: glReadPixels uses ``clamp(R + G + B)`` (spec 4.3.2,
        Mesa readpix.c); Mesa's glGetTexImage uses R (texgetimage.c, the
        GL 3 rule for luminance textures).

    Returns
    -------
    ndarray of float32, shape (..., n)
    """
    comps = format_components(PixelFormat(fmt))
    out = np.empty(rgba.shape[:-1] + (len(comps),), np.float32)
    for i, c in enumerate(comps):
        if c == "L":
            if luminance == "sum":
                out[..., i] = np.clip(rgba[..., 0] + rgba[..., 1] + rgba[..., 2], 0.0, 1.0)
            else:
                out[..., i] = rgba[..., 0]
        elif isinstance(c, int):
            out[..., i] = rgba[..., c]
        else:
            raise ValueError(f"{PixelFormat(fmt).name} is not a colour format")
    return out


def _to_type(vals: np.ndarray, ptype: PixelType, normalized: bool) -> np.ndarray:
    """Float components to the element values of a scalar type (spec 4.3.2 table 4.7)."""
    dt, bits, signed = _SCALAR_TYPES[ptype]
    if ptype in (PixelType.FLOAT, PixelType.DOUBLE):
        return vals.astype(dt)
    x = vals.astype(np.float64)
    if not normalized:
        info = np.iinfo(dt)
        return np.clip(np.floor(x), info.min, info.max).astype(dt)
    if signed:
        m = float((1 << (bits - 1)) - 1)
        return np.rint(np.clip(x, -1.0, 1.0) * m).astype(dt)
    m = float((1 << bits) - 1)
    # Round to nearest, like Mesa's _mesa_float_to_unorm.
    return np.rint(np.clip(x, 0.0, 1.0) * m).astype(dt)


def pack_pixels(comps: np.ndarray, fmt: PixelFormat, ptype: PixelType,
                store: PixelStore = PixelStore(), normalized: bool = True,
                out: np.ndarray | None = None) -> np.ndarray:
    """Pack float components into client memory (spec 4.3.2).

    Parameters
    ----------
    comps : ndarray of float32, shape (depth, height, width, n)
        Values in the format's component order (see :func:`from_rgba`).
    fmt : PixelFormat
    ptype : PixelType
    store : PixelStore
        The pack parameters.
    normalized : bool
        False writes values unscaled to integer types (stencil indices).
    out : ndarray of uint8, optional
        Buffer to write into; bytes outside the image are left alone.  By
        default a zeroed buffer of :func:`required_bytes` bytes.

    Returns
    -------
    ndarray of uint8
        ``out``, or the new buffer.
    """
    fmt, ptype = PixelFormat(fmt), PixelType(ptype)
    d, h, w, n = comps.shape
    need = required_bytes(fmt, ptype, w, h, d, store)
    if out is None:
        out = np.zeros(need, np.uint8)
    if need == 0:
        return out
    if out.shape[0] < need:
        raise ValueError(f"output buffer has {out.shape[0]} bytes, the image needs {need}")
    dt, s = type_info(ptype)
    if ptype in _PACKED_TYPES:
        fields = _PACKED_TYPES[ptype][1]
        v = np.zeros((d, h, w), np.uint32)
        for c, (bits, shift) in enumerate(fields):
            m = (1 << bits) - 1
            q = np.rint(np.clip(comps[..., c].astype(np.float64), 0.0, 1.0) * m)
            v |= q.astype(np.uint32) << np.uint32(shift)
        el = v.astype(dt)
    else:
        el = _to_type(comps, ptype, normalized)
    if store.swap_bytes and s > 1:
        el = el.byteswap()
    raw = np.ascontiguousarray(el).view(np.uint8).reshape(d, h, -1)
    view = _view(out, fmt, ptype, w, h, d, store, writeable=True)
    view[...] = raw
    return out


# --- pixel transfer operations (spec 3.6.5, 4.3.2) ----------------------------------

@dataclass
class PixelTransfer:
    """glPixelTransfer state and the pixel maps it uses (spec 3.6.5, tables 3.2-3.3).

    Attributes
    ----------
    scale, bias : 4 floats
        GL_RED/GREEN/BLUE/ALPHA_SCALE and _BIAS.
    depth_scale, depth_bias : float
    map_color, map_stencil : bool
    index_shift, index_offset : int
    maps : dict str -> tuple of float
        ``"r_to_r"``, ``"g_to_g"``, ``"b_to_b"``, ``"a_to_a"`` (colour, 0..1) and
        ``"s_to_s"`` (stencil indices), as glPixelMap set them (default: one 0).
    """

    scale: tuple = (1.0, 1.0, 1.0, 1.0)
    bias: tuple = (0.0, 0.0, 0.0, 0.0)
    depth_scale: float = 1.0
    depth_bias: float = 0.0
    map_color: bool = False
    map_stencil: bool = False
    index_shift: int = 0
    index_offset: int = 0
    maps: tuple = ()              # ((name, values), ...) for hashing; see :meth:`map`

    def map(self, name: str) -> np.ndarray:
        for n, values in self.maps:
            if n == name:
                return np.asarray(values, np.float32)
        return np.zeros(1, np.float32)

    @property
    def identity_color(self) -> bool:
        return (self.scale == (1.0, 1.0, 1.0, 1.0) and self.bias == (0.0, 0.0, 0.0, 0.0)
                and not self.map_color)

    @property
    def identity_depth(self) -> bool:
        return self.depth_scale == 1.0 and self.depth_bias == 0.0

    @property
    def identity_stencil(self) -> bool:
        return self.index_shift == 0 and self.index_offset == 0 and not self.map_stencil


_COLOR_MAPS = ("r_to_r", "g_to_g", "b_to_b", "a_to_a")


def transfer_rgba(rgba: np.ndarray, pt: PixelTransfer | None) -> np.ndarray:
    """Scale and bias, then the colour maps under MAP_COLOR, of float RGBA
    (c * scale + bias; with MAP_COLOR each component clamped and looked up as
    Mesa's state tracker does, below).  Returns a new array (the same one when
    ``pt`` is the identity)."""
    if pt is None or pt.identity_color:
        return rgba
    out = np.asarray(rgba, np.float32) * np.asarray(pt.scale, np.float32) \
        + np.asarray(pt.bias, np.float32)
    if pt.map_color:
        # Mesa's state tracker resamples each map to 256 entries (entry i is
        # map[i * size / 256]) and looks a component up with NEAREST at c, i.e.
        # entry min(floor(256 c), 255) (st_atom_pixeltransfer.c); the spec's
        # round(c (size - 1)) differs from it near steps.
        for c, name in enumerate(_COLOR_MAPS):
            table = pt.map(name)
            i256 = np.minimum(np.floor(np.clip(out[..., c], 0.0, 1.0) * 256.0), 255.0)
            idx = (i256.astype(np.int64) * table.size) // 256
            out[..., c] = table[idx]
    return out.astype(np.float32)


def transfer_depth(z: np.ndarray, pt: PixelTransfer | None) -> np.ndarray:
    """DEPTH_SCALE and DEPTH_BIAS (spec 3.6.5), before the depth's clamp to [0, 1]."""
    if pt is None or pt.identity_depth:
        return z
    return np.asarray(z, np.float64) * pt.depth_scale + pt.depth_bias


def _shift_and_offset(idx: np.ndarray, pt: PixelTransfer) -> np.ndarray:
    """INDEX_SHIFT (left for positive, right for negative) then INDEX_OFFSET (spec 3.6.5)."""
    v = np.asarray(idx, np.int64)
    s = pt.index_shift
    v = (v << s) if s >= 0 else (v >> -s)
    return v + pt.index_offset


def transfer_stencil(idx: np.ndarray, pt: PixelTransfer | None) -> np.ndarray:
    """INDEX_SHIFT / INDEX_OFFSET, then S_TO_S under MAP_STENCIL, of stencil indices."""
    if pt is None or pt.identity_stencil:
        return idx
    v = _shift_and_offset(idx, pt)
    if pt.map_stencil:
        table = pt.map("s_to_s")
        v = table[v & (table.size - 1)].astype(np.int64)
    return (v & 0xFF).astype(np.uint8)


_INDEX_MAPS = ("i_to_r", "i_to_g", "i_to_b", "i_to_a")


def index_to_rgba(idx: np.ndarray, pt: PixelTransfer | None,
                  shift_and_offset: bool = True) -> np.ndarray:
    """Colour indices to float RGBA through the I_TO_R .. I_TO_A maps (spec 3.6.5,
    "Conversion to RGB" of an index in RGBA mode).

    Each map is indexed by the index masked to the map's size (a power of
    two), as Mesa's ``_mesa_map_ci_to_rgba`` does; the default maps (one 0)
    give transparent black.

    Parameters
    ----------
    idx : ndarray of int64
        From :func:`unpack_indices`.
    pt : PixelTransfer
    shift_and_offset : bool
        Apply INDEX_SHIFT and INDEX_OFFSET first.  Mesa does for texture
        images and not for glDrawPixels (measured on softpipe); neither path
        applies I_TO_I or the RGBA scale, bias and maps to index data.

    Returns
    -------
    ndarray of float32, shape idx.shape + (4,)
    """
    pt = pt if pt is not None else PixelTransfer()
    v = _shift_and_offset(idx, pt) if shift_and_offset else np.asarray(idx, np.int64)
    out = np.empty(v.shape + (4,), np.float32)
    for c, name in enumerate(_INDEX_MAPS):
        table = pt.map(name)
        out[..., c] = table[v & (table.size - 1)]
    return out
