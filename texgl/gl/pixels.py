"""Pixel storage and reading pixels (spec 3.6.1, 4.3.2): glPixelStore, glReadPixels.

Also the GL enum tables for client formats and types, shared by the texture
entry points, and the PyOpenGL conventions of image results:

* PyOpenGL's image calls (glReadPixels, glGetTexImage, glTexImage1D/2D,
  glTexSubImage1D/2D) first call ``glPixelStorei`` themselves: PACK_SWAP_BYTES
  and PACK_LSB_FIRST to 0, PACK_ALIGNMENT to 1 and, by image rank,
  PACK_SKIP_IMAGES / PACK_IMAGE_HEIGHT (2D images) or PACK_ROW_LENGTH /
  PACK_SKIP_ROWS (1D).  texgl does the same, so glGet sees what PyOpenGL
  leaves behind; UNPACK_ALIGNMENT keeps its default of 4.
* Results are ``bytes`` for GL_UNSIGNED_BYTE (``outputType=bytes``, the
  default) and otherwise numpy arrays shaped ``(width, height[, depth],
  components)`` -- PyOpenGL's order: the memory is GL's (rows of width
  pixels, bottom row first) but the shape lists width first.  A single
  component or a packed type drops the last axis.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..pipeline import pixel_transfer as PT
from ..pipeline.modes import PixelFormat, PixelType
from . import _check as V
from . import _context as C
from . import constants as K
from ._get_registry import getters

__all__ = ["glPixelStorei", "glPixelStoref", "glPixelStore", "glReadPixels",
           "pixel_stores", "PIXEL_FORMATS", "PIXEL_TYPES"]

# --- enum tables ---------------------------------------------------------------------

PIXEL_FORMATS = {int(k): v for k, v in {
    K.GL_COLOR_INDEX: PixelFormat.COLOR_INDEX, K.GL_STENCIL_INDEX: PixelFormat.STENCIL_INDEX,
    K.GL_DEPTH_COMPONENT: PixelFormat.DEPTH_COMPONENT, K.GL_RED: PixelFormat.RED,
    K.GL_GREEN: PixelFormat.GREEN, K.GL_BLUE: PixelFormat.BLUE, K.GL_ALPHA: PixelFormat.ALPHA,
    K.GL_RGB: PixelFormat.RGB, K.GL_RGBA: PixelFormat.RGBA, K.GL_BGR: PixelFormat.BGR,
    K.GL_BGRA: PixelFormat.BGRA, K.GL_LUMINANCE: PixelFormat.LUMINANCE,
    K.GL_LUMINANCE_ALPHA: PixelFormat.LUMINANCE_ALPHA,
    # EXT_abgr: unpacked as RGBA, then the four components are reversed.
    K.GL_ABGR_EXT: PixelFormat.RGBA,
}.items()}
ABGR = int(K.GL_ABGR_EXT)

PIXEL_TYPES = {int(k): v for k, v in {
    K.GL_UNSIGNED_BYTE: PixelType.UNSIGNED_BYTE, K.GL_BYTE: PixelType.BYTE,
    K.GL_UNSIGNED_SHORT: PixelType.UNSIGNED_SHORT, K.GL_SHORT: PixelType.SHORT,
    K.GL_UNSIGNED_INT: PixelType.UNSIGNED_INT, K.GL_INT: PixelType.INT,
    K.GL_FLOAT: PixelType.FLOAT, K.GL_BITMAP: PixelType.BITMAP,
    K.GL_UNSIGNED_BYTE_3_3_2: PixelType.UNSIGNED_BYTE_3_3_2,
    K.GL_UNSIGNED_BYTE_2_3_3_REV: PixelType.UNSIGNED_BYTE_2_3_3_REV,
    K.GL_UNSIGNED_SHORT_5_6_5: PixelType.UNSIGNED_SHORT_5_6_5,
    K.GL_UNSIGNED_SHORT_5_6_5_REV: PixelType.UNSIGNED_SHORT_5_6_5_REV,
    K.GL_UNSIGNED_SHORT_4_4_4_4: PixelType.UNSIGNED_SHORT_4_4_4_4,
    K.GL_UNSIGNED_SHORT_4_4_4_4_REV: PixelType.UNSIGNED_SHORT_4_4_4_4_REV,
    K.GL_UNSIGNED_SHORT_5_5_5_1: PixelType.UNSIGNED_SHORT_5_5_5_1,
    K.GL_UNSIGNED_SHORT_1_5_5_5_REV: PixelType.UNSIGNED_SHORT_1_5_5_5_REV,
    K.GL_UNSIGNED_INT_8_8_8_8: PixelType.UNSIGNED_INT_8_8_8_8,
    K.GL_UNSIGNED_INT_8_8_8_8_REV: PixelType.UNSIGNED_INT_8_8_8_8_REV,
    K.GL_UNSIGNED_INT_10_10_10_2: PixelType.UNSIGNED_INT_10_10_10_2,
    K.GL_UNSIGNED_INT_2_10_10_10_REV: PixelType.UNSIGNED_INT_2_10_10_10_REV,
}.items()}
# GL_DOUBLE is not a pixel type in GL 1.5 (Mesa: INVALID_ENUM); PixelType.DOUBLE
# exists for PyOpenGL's typed helpers only.

_COLOR_FORMATS = {PixelFormat.RED, PixelFormat.GREEN, PixelFormat.BLUE, PixelFormat.ALPHA,
                  PixelFormat.RGB, PixelFormat.RGBA, PixelFormat.BGR, PixelFormat.BGRA,
                  PixelFormat.LUMINANCE, PixelFormat.LUMINANCE_ALPHA}


def is_color_format(fmt: PixelFormat) -> bool:
    return fmt in _COLOR_FORMATS


def check_format_type(op, args, fmt_enum, type_enum, allow_bitmap=False):
    """Decode a (format, type) pair or report the GL error (spec 3.6.4).

    Returns (PixelFormat, PixelType) or None after reporting INVALID_ENUM
    (unknown format or type) or INVALID_OPERATION (a packed type with a
    format it does not fit, BITMAP with a non-index format).
    """
    fmt = PIXEL_FORMATS.get(int(fmt_enum))
    ptype = PIXEL_TYPES.get(int(type_enum))
    if fmt is None or ptype is None:
        C.invalid_enum(op, *args, hint="unknown pixel format or type")
        return None
    if ptype == PixelType.BITMAP:
        if not allow_bitmap:
            C.invalid_enum(op, *args, hint="GL_BITMAP is not accepted here")
            return None
        if fmt not in (PixelFormat.COLOR_INDEX, PixelFormat.STENCIL_INDEX):
            C.invalid_enum(op, *args, hint="GL_BITMAP needs an index format")
            return None
    if not PT.packed_format_ok(fmt, ptype):
        C.invalid_operation(op, *args, hint="packed type does not match the format")
        return None
    return fmt, ptype


def array_dtype(ptype: PixelType):
    """The numpy dtype PyOpenGL uses for a GL pixel type's arrays."""
    return PT.type_info(ptype)[0]


# --- pixel store state ---------------------------------------------------------------

def pixel_stores(st):
    """The pixel store state (GL_PACK_* / GL_UNPACK_*) of a GLState."""
    return st.pixel_store


_STORE_PNAMES = {}
for _dir, _prefix in (("pack", "GL_PACK_"), ("unpack", "GL_UNPACK_")):
    for _field, _suffix in (("swap_bytes", "SWAP_BYTES"), ("lsb_first", "LSB_FIRST"),
                            ("row_length", "ROW_LENGTH"), ("skip_rows", "SKIP_ROWS"),
                            ("skip_pixels", "SKIP_PIXELS"), ("alignment", "ALIGNMENT"),
                            ("image_height", "IMAGE_HEIGHT"), ("skip_images", "SKIP_IMAGES")):
        _STORE_PNAMES[int(getattr(K, _prefix + _suffix))] = (_dir, _field)


def _store_set(op, pname, value):
    if not C.outside_begin_end(op, (pname, value)):
        return
    entry = _STORE_PNAMES.get(int(pname))
    if entry is None:
        return C.invalid_enum(op, pname, value)
    direction, field = entry
    if field in ("swap_bytes", "lsb_first"):
        v = bool(value)
    else:
        # Mesa rounds float arguments to the nearest integer (IROUND).
        if isinstance(value, float):
            v = V.integer(op, "param", np.floor(value + 0.5) if np.isfinite(value) else value)
        else:
            v = V.integer(op, "param", value)
        if v < 0:
            return C.invalid_value(op, pname, value, hint="must not be negative")
        if v > V.GLINT_MAX:
            return C.invalid_value(op, pname, value, hint="beyond GLint")
        if field == "alignment" and v not in (1, 2, 4, 8):
            return C.invalid_value(op, pname, value, hint="alignment must be 1, 2, 4 or 8")
    ps = pixel_stores(C.current().state)
    setattr(ps, direction, replace(getattr(ps, direction), **{field: v}))


def glPixelStorei(pname, param):
    """Set a pixel storage mode (spec 3.6.1)."""
    _store_set("glPixelStorei", pname, param)


def glPixelStoref(pname, param):
    """Set a pixel storage mode from a float (rounded to the nearest integer)."""
    _store_set("glPixelStoref", pname, float(param))


def glPixelStore(pname, param):
    _store_set("glPixelStore", pname, param)


def _store_getter(direction, field):
    def get(st):
        v = getattr(getattr(pixel_stores(st), direction), field)
        return int(v)
    return get


getters({p: _store_getter(d, f) for p, (d, f) in _STORE_PNAMES.items()})


def pyopengl_pack_setup(st, rank: int) -> None:
    """Reproduce the glPixelStorei calls PyOpenGL's image wrappers make (images.py).

    ``rank`` is the image's number of dimensions plus one (3 for 2D images).
    """
    ps = pixel_stores(st)
    changes = {"swap_bytes": False, "lsb_first": False, "alignment": 1}
    if rank == 3:
        changes.update(skip_images=0, image_height=0)
    elif rank == 2:
        changes.update(row_length=0, skip_rows=0)
    elif rank == 1:
        changes.update(skip_pixels=0)
    ps.pack = replace(ps.pack, **changes)


# --- results -------------------------------------------------------------------------

def shape_result(buf: np.ndarray, fmt: PixelFormat, ptype: PixelType, dims: tuple,
                 outputType=bytes, natural_bytes: int | None = None):
    """A packed buffer as PyOpenGL returns it (see the module docstring).

    When pack parameters make the buffer larger than the tight image (a row
    length or skips), the whole buffer is returned flat: PyOpenGL would
    have overrun its own array there (deliberate deviation).
    """
    if ptype == PixelType.UNSIGNED_BYTE and outputType is bytes:
        return buf.tobytes()
    dt = array_dtype(ptype)
    ncomp = 1 if PT.is_packed(ptype) else len(PT.format_components(fmt))
    shape = tuple(int(d) for d in dims) + ((ncomp,) if ncomp > 1 else ())
    n = int(np.prod(shape)) if shape else 0
    arr = buf.view(dt) if buf.size % dt.itemsize == 0 else buf[: buf.size - buf.size % dt.itemsize].view(dt)
    if arr.size == n:
        return arr.reshape(shape).copy()
    return arr.copy()


def _write_into(array, buf: np.ndarray):
    """Copy a packed result into a caller's array (PyOpenGL's ``array=`` argument)."""
    if isinstance(array, np.ndarray):
        flat = array.reshape(-1).view(np.uint8)
        n = min(flat.size, buf.size)
        flat[:n] = buf[:n]
        return array
    mv = memoryview(array).cast("B")
    n = min(len(mv), buf.size)
    mv[:n] = buf[:n].tobytes()
    return array


def read_region(fb, x: int, y: int, width: int, height: int, kind: str) -> np.ndarray:
    """A framebuffer rectangle (row 0 at the bottom), zeros outside the window.

    Parameters
    ----------
    fb : texgl.pipeline.framebuffer.Framebuffer
    kind : {'color', 'depth', 'stencil'}

    Returns
    -------
    ndarray of float32
        (height, width, 4) RGBA in [0, 1] for colour, (height, width, 1)
        window depth for depth, (height, width, 1) stencil indices.
    """
    fb.flush()                 # resolve softpipe-style pending float colours first
    nc = 4 if kind == "color" else 1
    out = np.zeros((height, width, nc), np.float32)
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, fb.width), min(y + height, fb.height)
    if x1 <= x0 or y1 <= y0:
        return out
    if kind == "color":
        # The pipeline may hold colours in a float cache (Mesa's tile cache);
        # resolve it before reading the uint8 buffer.
        flush = getattr(fb, "flush", None)
        if flush is not None:
            flush()
        src = fb.color[y0:y1, x0:x1].astype(np.float32) / np.float32(255.0)
    elif kind == "depth":
        src = (fb.depth[y0:y1, x0:x1].astype(np.float64) / float(fb.depth_max)).astype(np.float32)[..., None]
    else:
        src = fb.stencil[y0:y1, x0:x1].astype(np.float32)[..., None]
    out[y0 - y:y1 - y, x0 - x:x1 - x] = src
    return out


def glReadPixels(x, y, width, height, format, type, array=None, outputType=bytes):
    """Read a rectangle of the framebuffer (spec 4.3.2).

    Returns ``bytes`` for GL_UNSIGNED_BYTE, else a numpy array shaped
    ``(width, height[, components])`` like PyOpenGL.  Pixels outside the
    window read as 0 (Mesa leaves them unwritten).  LUMINANCE reads
    ``clamp(R + G + B)`` (spec 4.3.2, Mesa readpix.c).
    """
    op = "glReadPixels"
    args = (x, y, width, height, format, type)
    if not C.outside_begin_end(op, args):
        return None
    ctx = C.current()
    st = ctx.state
    x, y = V.integer(op, "x", x), V.integer(op, "y", y)
    width, height = V.integer(op, "width", width), V.integer(op, "height", height)
    pyopengl_pack_setup(st, 3)
    if width < 0 or height < 0:
        return C.invalid_value(op, *args, hint="negative width or height")
    if max(width, height) > V.GLSIZEI_MAX or not V.GLINT_MIN <= min(x, y) <= max(x, y) <= V.GLINT_MAX:
        return C.invalid_value(op, *args, hint="beyond the GLint/GLsizei range")
    ft = check_format_type(op, args, format, type, allow_bitmap=True)
    if ft is None:
        return None
    fmt, ptype = ft
    if fmt == PixelFormat.COLOR_INDEX:
        return C.invalid_operation(op, *args, hint="no colour index buffer in RGBA mode")
    if ptype == PixelType.BITMAP:
        return C.invalid_enum(op, *args, hint="GL_BITMAP cannot be read")
    store = pixel_stores(st).pack
    nbytes = width * height * V.PIXEL_BYTES + PT.required_bytes(fmt, ptype, width, height, 1, store)
    if not V.fits(op, args, nbytes, f"reading {width}x{height} pixels"):
        return None
    fb = ctx.framebuffer
    pt = C.current().state.pixel_transfer
    clamp = ptype not in (PixelType.FLOAT, PixelType.DOUBLE)
    if fmt == PixelFormat.DEPTH_COMPONENT:
        comps = read_region(fb, x, y, width, height, "depth")
        if not pt.identity_depth:
            comps = np.clip(PT.transfer_depth(comps, pt), 0.0, 1.0).astype(np.float32)
        normalized = True
    elif fmt == PixelFormat.STENCIL_INDEX:
        comps = read_region(fb, x, y, width, height, "stencil")
        if not pt.identity_stencil:
            comps = PT.transfer_stencil(comps.astype(np.int64), pt).astype(comps.dtype)
        normalized = False
    else:
        rgba = read_region(fb, x, y, width, height, "color")
        if not pt.identity_color:
            rgba = PT.transfer_rgba(rgba, pt)
            if clamp:
                rgba = np.clip(rgba, 0.0, 1.0)
        if int(format) == ABGR:
            rgba = rgba[..., ::-1]
        comps = PT.from_rgba(rgba, fmt, luminance="sum")
        normalized = True
    buf = PT.pack_pixels(comps[None], fmt, ptype, store, normalized=normalized)
    if array is not None:
        return _write_into(array, buf)
    return shape_result(buf, fmt, ptype, (width, height), outputType)


def _typed_read(type_enum):
    def fn(x, y, width, height, format, array=None, outputType=bytes):
        return glReadPixels(x, y, width, height, format, type_enum, array, outputType)
    return fn


glReadPixelsub = _typed_read(K.GL_UNSIGNED_BYTE)
glReadPixelsb = _typed_read(K.GL_BYTE)
glReadPixelsus = _typed_read(K.GL_UNSIGNED_SHORT)
glReadPixelss = _typed_read(K.GL_SHORT)
glReadPixelsui = _typed_read(K.GL_UNSIGNED_INT)
glReadPixelsi = _typed_read(K.GL_INT)
glReadPixelsf = _typed_read(K.GL_FLOAT)
