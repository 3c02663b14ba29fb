"""The current raster position and pixel rectangles (spec 2.13, 3.6.4, 3.6.5, 3.7).

glRasterPos*, glWindowPos*, glPixelZoom, glDrawPixels, glCopyPixels and glBitmap.  The
raster position is transformed exactly like a vertex (lighting, texgen and
the texture matrix included); glDrawPixels and glBitmap then produce
fragments that go through texturing, fog and the per-fragment operations
like any primitive's; STENCIL_INDEX images go straight to the stencil buffer;
COLOR_INDEX images are turned into colours by the I_TO_R .. I_TO_A maps.
The pixel transfer of spec 3.6.5 applies (:mod:`texgl.pipeline.pixel_transfer`).
"""

from __future__ import annotations

import math

import numpy as np

from ..pipeline import draw as pipeline_draw
from ..pipeline import pixel_transfer as PT
from ..pipeline.fragments import VaryingLayout
from ..pipeline.modes import PixelFormat, PixelType
from ..state.draw import draw_params
from . import _check as V
from . import _context as C
from . import constants as K
from ._arrays import pixel_bytes
from ._get_registry import getters
from .pixels import ABGR, array_dtype, check_format_type, pixel_stores
from .vertex import _plain, _polymorphic, _vector


def _set_raster(op, x, y, z, w):
    ctx = C.current()
    if not C.outside_begin_end(op, (x, y, z, w)):
        return
    st = ctx.state
    params = draw_params(ctx)
    valid, win, attrs = pipeline_draw.raster_position(
        np.array([x, y, z, w], np.float64), np.asarray(st.current.record(), np.float32), params)
    rp = st.raster_pos
    rp.valid = bool(valid)
    if valid:
        rp.window = tuple(float(v) for v in win)
        rp.attrs = attrs
        rp.color = tuple(float(c) for c in attrs[VaryingLayout.COLOR])
        rp.distance = float(attrs[VaryingLayout.FOG])
        rp.texcoords = (tuple(float(c) for c in attrs[VaryingLayout.texcoord(0)])
                        if params.units else st.current.texcoords[0])
    if st.selection.mode == "select":
        from .selection import raster_position
        raster_position(ctx)


def _make_raster_pos(n, suffix):
    conv = _plain(suffix)
    name = f"glRasterPos{n}{suffix}"

    def scalar(*args):
        if len(args) != n:
            raise TypeError(f"{name} takes {n} arguments ({len(args)} given)")
        v = [conv(a) for a in args] + [0.0, 1.0][n - 2:] if n < 4 else [conv(a) for a in args]
        _set_raster(name, *v)

    def vector(v):
        scalar(*_vector(name + "v", v, n))

    return scalar, vector


def _make_window_pos(n, suffix):
    conv = _plain(suffix)
    name = f"glWindowPos{n}{suffix}"

    def scalar(*args):
        if len(args) != n:
            raise TypeError(f"{name} takes {n} arguments ({len(args)} given)")
        if not C.outside_begin_end(name, args):
            return
        st = C.current().state
        x, y = conv(args[0]), conv(args[1])
        z = conv(args[2]) if n == 3 else 0.0
        # spec 2.13 (GL 1.4): window coordinates given directly; z mapped by the depth range.
        near, far = st.transform.depth_range
        rp = st.raster_pos
        rp.valid = True
        rp.window = (x, y, near + min(max(z, 0.0), 1.0) * (far - near), 1.0)
        cur = st.current
        rp.color = tuple(cur.color)
        rp.distance = 0.0
        rp.texcoords = tuple(cur.texcoords[0])
        rp.attrs = None              # built from the current values when used
        if st.selection.mode == "select":
            from .selection import raster_position
            raster_position(C.current())

    def vector(v):
        scalar(*_vector(name + "v", v, n))

    return scalar, vector


_ns = globals()
for _n in (2, 3, 4):
    for _s in ("s", "i", "f", "d"):
        for _make, _prefix, _ok in ((_make_raster_pos, "glRasterPos", True),
                                    (_make_window_pos, "glWindowPos", _n < 4)):
            if not _ok:
                continue
            _a, _b = _make(_n, _s)
            _a.__name__ = _a.__qualname__ = f"{_prefix}{_n}{_s}"
            _b.__name__ = _b.__qualname__ = f"{_prefix}{_n}{_s}v"
            _ns[_a.__name__] = _a
            _ns[_b.__name__] = _b


def glRasterPos(*args):
    """PyOpenGL's polymorphic glRasterPos: 2, 3 or 4 coordinates, or one sequence of them."""
    args = _polymorphic("glRasterPos", args, (2, 3, 4))
    _ns[f"glRasterPos{len(args)}d"](*args)


def glPixelZoom(xfactor, yfactor):
    """Zoom factors of glDrawPixels (spec 3.6.5)."""
    if C.outside_begin_end("glPixelZoom", (xfactor, yfactor)):
        C.current().state.raster_pos.zoom = (float(xfactor), float(yfactor))


def _raster_attrs(ctx, rp):
    """The varyings of pixel-rectangle fragments (a glWindowPos position has none yet)."""
    if rp.attrs is not None:
        return rp.attrs
    params = draw_params(ctx)
    attrs = np.zeros(pipeline_draw.varying_width(params), np.float32)
    attrs[VaryingLayout.COLOR] = rp.color
    attrs[VaryingLayout.FOG] = rp.distance
    for i, u in enumerate(params.units):
        attrs[VaryingLayout.texcoord(i)] = ctx.state.current.texcoords[u.unit]
    return attrs


def _zoomed_pixels(xr, yr, w, h, zx, zy, fb_w, fb_h):
    """Window pixels covered by each image pixel under zoom (spec 3.6.5): the
    pixel centres between xr + zx*i and xr + zx*(i+1) (likewise in y).

    A centre exactly on a boundary goes to the pixel below it, as softpipe's
    textured-quad DrawPixels resolves those ties (its interpolated texture
    coordinate lands a hair under the texel edge).  Only pixels inside the
    ``fb_w`` x ``fb_h`` window are produced (the others would be discarded):
    a large zoom factor therefore costs at most one fragment per window
    pixel and image pixel row/column.
    """
    def span(origin, count, zoom, limit):
        with np.errstate(all="ignore"):
            edges = origin + zoom * np.arange(count + 1)
            lo = np.minimum(edges[:-1], edges[1:])
            hi = np.maximum(edges[:-1], edges[1:])
            first = np.floor(lo - 0.5) + 1                  # centres in (lo, hi]
            last = np.floor(hi - 0.5) + 1                   # exclusive
        # Clip to the window before converting (inf and NaN zooms land on nothing).
        first = np.nan_to_num(np.clip(first, 0, limit), nan=limit).astype(np.int64)
        last = np.nan_to_num(np.clip(last, 0, limit), nan=0).astype(np.int64)
        return first, np.maximum(first, last)
    fx, lx = span(xr, w, zx, fb_w)
    fy, ly = span(yr, h, zy, fb_h)
    xs = [np.arange(a, b) for a, b in zip(fx, lx)]
    ys = [np.arange(a, b) for a, b in zip(fy, ly)]
    src_x = np.concatenate([np.full(len(r), i) for i, r in enumerate(xs)]) if w else np.empty(0, int)
    src_y = np.concatenate([np.full(len(r), j) for j, r in enumerate(ys)]) if h else np.empty(0, int)
    win_x = np.concatenate(xs) if w else np.empty(0, int)
    win_y = np.concatenate(ys) if h else np.empty(0, int)
    gx, gy = np.meshgrid(np.arange(len(win_x)), np.arange(len(win_y)))
    return win_x[gx].ravel(), win_y[gy].ravel(), src_x[gx].ravel(), src_y[gy].ravel()


def glDrawPixels(width, height, format, type, pixels):
    """Draw an image at the current raster position (spec 3.6.4-3.6.5)."""
    args = (width, height, format, type, pixels)
    op = "glDrawPixels"
    if not C.outside_begin_end(op, args):
        return
    w, h = V.integer(op, "width", width), V.integer(op, "height", height)
    if w < 0 or h < 0 or max(w, h) > V.GLSIZEI_MAX:
        return C.invalid_value(op, *args)
    ft = check_format_type(op, args, format, type, allow_bitmap=True)
    if ft is None:
        return
    fmt, ptype = ft
    ctx = C.current()
    st = ctx.state
    store = pixel_stores(st).unpack
    if fmt == PixelFormat.STENCIL_INDEX:
        if _not_rendering(ctx, "DRAW_PIXEL"):
            return
        return _draw_stencil(op, args, ctx, w, h, ptype, pixels, store)
    if fmt == PixelFormat.COLOR_INDEX:
        return _draw_color_index(op, args, ctx, w, h, ptype, pixels, store)
    buf = pixel_bytes(pixels, array_dtype(ptype))
    need = PT.required_bytes(fmt, ptype, w, h, 1, store)
    if buf is None or buf.size < need:
        return C.invalid_operation(op, *args, hint=f"pixel data is shorter than the {need} bytes needed")
    rp = st.raster_pos
    if _not_rendering(ctx, "DRAW_PIXEL"):
        return
    if not rp.valid or w == 0 or h == 0:
        return                                   # spec 2.13: nothing is drawn
    xr, yr, zr = rp.window[:3]
    if not (math.isfinite(xr) and math.isfinite(yr)):
        return                                   # an image at infinity covers no pixel
    if not V.fits(op, args, w * h * V.PIXEL_BYTES, f"a {w}x{h} image"):
        return
    pt = st.pixel_transfer
    if fmt == PixelFormat.DEPTH_COMPONENT:
        image = PT.transfer_depth(PT.unpack_pixels(buf, fmt, ptype, w, h, 1, store)[0][..., 0], pt)
    elif int(format) == ABGR:
        image = PT.unpack_pixels(buf, PixelFormat.RGBA, ptype, w, h, 1, store)[0][..., ::-1]
        image = PT.transfer_rgba(image, pt)
    else:
        image = PT.transfer_rgba(PT.unpack_rgba(buf, fmt, ptype, w, h, 1, store)[0], pt)
    _draw_image(ctx, image, depth=fmt == PixelFormat.DEPTH_COMPONENT)


def _draw_image(ctx, image: np.ndarray, depth: bool, origin=(0, 0)) -> None:
    """Fragments of a w x h image (RGBA floats (h, w, 4), or depths (h, w) when
    ``depth``) at the raster position, zoomed (spec 3.6.4-3.6.5), through
    texturing, fog and the per-fragment operations.  ``origin`` shifts the
    image in source pixels (glCopyPixels of a clipped rectangle)."""
    rp = ctx.state.raster_pos
    h, w = image.shape[:2]
    xr, yr, zr = rp.window[:3]
    zx, zy = rp.zoom
    fb = ctx.framebuffer
    # Mesa places the image at the raster position rounded to whole pixels
    # (_mesa_DrawPixels: IROUND of RasterPos), then zooms from there.
    wx, wy, sx, sy = _zoomed_pixels(math.floor(xr + 0.5) + origin[0] * zx,
                                    math.floor(yr + 0.5) + origin[1] * zy, w, h, zx, zy,
                                    fb.width, fb.height)
    params = draw_params(ctx)
    if depth:
        z = np.clip(image[sy, sx].astype(np.float64), 0.0, 1.0)
        colors = None
    else:
        colors = np.clip(image[sy, sx], 0.0, 1.0)
        z = zr
    with np.errstate(all="ignore"):
        pipeline_draw.draw_pixel_fragments(fb, wx.astype(np.int32), wy.astype(np.int32),
                                           z, colors, _raster_attrs(ctx, rp), params)


_COPY_TYPES = {int(K.GL_COLOR): "color", int(K.GL_DEPTH): "depth", int(K.GL_STENCIL): "stencil"}


def glCopyPixels(x, y, width, height, type):
    """Copy a rectangle of the framebuffer to the raster position (spec 4.3.3).

    GL_COLOR and GL_DEPTH produce fragments as glDrawPixels would with the
    rectangle's colours or depths (zoomed, textured, fogged, per-fragment
    operations); GL_STENCIL writes the stencil indices under the stencil
    write mask and the scissor box.  Source pixels outside the framebuffer
    are not copied (the destination shifts with the clipped source, as Mesa
    clips it).
    """
    args = (x, y, width, height, type)
    op = "glCopyPixels"
    if not C.outside_begin_end(op, args):
        return
    kind = _COPY_TYPES.get(int(type))
    if kind is None:
        return C.invalid_enum(op, *args, hint="type must be GL_COLOR, GL_DEPTH or GL_STENCIL")
    w, h = V.integer(op, "width", width), V.integer(op, "height", height)
    x0, y0 = V.integer(op, "x", x), V.integer(op, "y", y)
    if w < 0 or h < 0:
        return C.invalid_value(op, *args)
    ctx = C.current()
    fb = ctx.framebuffer
    if (kind == "depth" and not fb.has_depth) or (kind == "stencil" and not fb.has_stencil):
        return C.invalid_operation(op, *args, hint=f"the context has no {kind} buffer")
    rp = ctx.state.raster_pos
    if _not_rendering(ctx, "COPY_PIXEL"):
        return
    if not rp.valid:
        return
    # Clip the source to the framebuffer.
    cx0, cy0 = max(x0, 0), max(y0, 0)
    cx1, cy1 = min(x0 + w, fb.width), min(y0 + h, fb.height)
    if cx1 <= cx0 or cy1 <= cy0:
        return
    fb.flush()                                   # a read-back: the pending draws first
    origin = (cx0 - x0, cy0 - y0)
    pt = ctx.state.pixel_transfer
    if kind == "color":
        src = fb.color[cy0:cy1, cx0:cx1].astype(np.float32) * np.float32(1.0 / 255.0)
        _draw_image(ctx, PT.transfer_rgba(src, pt), depth=False, origin=origin)
    elif kind == "depth":
        src = fb.depth[cy0:cy1, cx0:cx1].astype(np.float64) / fb.depth_max
        _draw_image(ctx, PT.transfer_depth(src, pt), depth=True, origin=origin)
    else:
        _copy_stencil(ctx, PT.transfer_stencil(fb.stencil[cy0:cy1, cx0:cx1].copy(), pt),
                      origin)


def _not_rendering(ctx, token: str) -> bool:
    """Outside GL_RENDER a pixel rectangle only reports itself (gl/selection.py)."""
    if ctx.state.selection.mode == "render":
        return False
    from . import selection
    from ..pipeline import selection as SEL
    return selection.pixel_rectangle(ctx, getattr(SEL, f"{token}_TOKEN"))


def _index_data(op, args, w, h, ptype, pixels, store):
    """The client buffer of an index image (GL_BITMAP or a typed one), or None
    after reporting data shorter than the image needs."""
    if ptype == PixelType.BITMAP:
        data = pixel_bytes(pixels, np.uint8)
        need = _bitmap_bytes(w, h, store)
    else:
        data = pixel_bytes(pixels, array_dtype(ptype))
        need = PT.required_bytes(PixelFormat.COLOR_INDEX, ptype, w, h, 1, store)
    if data is None or data.size < need:
        C.invalid_operation(op, *args, hint=f"pixel data is shorter than the {need} bytes needed")
        return None
    return data


def _indices(data, w, h, ptype, store) -> np.ndarray:
    """(h, w) int64 indices of an index image; GL_BITMAP data gives 0 and 1."""
    if ptype == PixelType.BITMAP:
        return _bitmap_bits(data, w, h, store).astype(np.int64)
    return PT.unpack_indices(data, ptype, w, h, 1, store)[0]


def _draw_color_index(op, args, ctx, w, h, ptype, pixels, store) -> None:
    """glDrawPixels(GL_COLOR_INDEX) in RGBA mode: each index looked up in the
    I_TO_R .. I_TO_A maps (spec 3.6.5), then drawn as a colour image.

    As Mesa's state tracker does it (measured on softpipe), no other pixel
    transfer applies: not INDEX_SHIFT / INDEX_OFFSET, and not the RGBA scale,
    bias or MAP_COLOR maps (its glDrawPixels turns off the transfer operations
    while unpacking, and its shader-side ones are for RGBA images)."""
    data = _index_data(op, args, w, h, ptype, pixels, store)
    if data is None or _not_rendering(ctx, "DRAW_PIXEL"):
        return
    rp = ctx.state.raster_pos
    if not rp.valid or w == 0 or h == 0:
        return
    if not (math.isfinite(rp.window[0]) and math.isfinite(rp.window[1])):
        return
    if not V.fits(op, args, w * h * V.PIXEL_BYTES, f"a {w}x{h} image"):
        return
    pt = ctx.state.pixel_transfer
    image = PT.index_to_rgba(_indices(data, w, h, ptype, store), pt, shift_and_offset=False)
    _draw_image(ctx, image, depth=False)


def _draw_stencil(op, args, ctx, w, h, ptype, pixels, store) -> None:
    """glDrawPixels(GL_STENCIL_INDEX): the indices written to the stencil buffer at the
    raster position, zoomed, within the scissor box and under the stencil write mask
    (spec 3.6.4, 4.3.1); no fragments are made.  GL_BITMAP data gives indices 0 and 1."""
    fb = ctx.framebuffer
    data = _index_data(op, args, w, h, ptype, pixels, store)
    if data is None:
        return
    if not fb.has_stencil:
        return C.invalid_operation(op, *args, hint="the context has no stencil buffer")
    rp = ctx.state.raster_pos
    if not rp.valid or w == 0 or h == 0:
        return
    if not V.fits(op, args, w * h * V.PIXEL_BYTES, f"a {w}x{h} image"):
        return
    idx = (_indices(data, w, h, ptype, store) & 0xFF).astype(np.uint8)
    idx = PT.transfer_stencil(idx, ctx.state.pixel_transfer)
    fb.flush()                  # earlier draws' stencil results come first
    _copy_stencil(ctx, idx, (0, 0))


def _copy_stencil(ctx, src: np.ndarray, origin) -> None:
    """glCopyPixels(GL_STENCIL): indices to the zoomed destination pixels within the
    scissor box, under the stencil write mask (spec 4.3.3, 4.3.1)."""
    from ..state.draw import draw_bounds
    rp = ctx.state.raster_pos
    xr, yr = rp.window[:2]
    if not (math.isfinite(xr) and math.isfinite(yr)):
        return
    fb = ctx.framebuffer
    h, w = src.shape
    zx, zy = rp.zoom
    wx, wy, sx, sy = _zoomed_pixels(math.floor(xr + 0.5) + origin[0] * zx,
                                    math.floor(yr + 0.5) + origin[1] * zy, w, h, zx, zy,
                                    fb.width, fb.height)
    bx0, by0, bx1, by1 = draw_bounds(ctx)
    keep = (wx >= bx0) & (wx < bx1) & (wy >= by0) & (wy < by1)
    wx, wy, sx, sy = wx[keep], wy[keep], sx[keep], sy[keep]
    mask = np.uint8(ctx.state.fragment.stencil_write_mask & 0xFF)
    old = fb.stencil[wy, wx]
    fb.stencil[wy, wx] = (src[sy, sx] & mask) | (old & ~mask)


def _bitmap_bytes(w, h, store) -> int:
    """Bytes of GL_BITMAP data a w x h bitmap reads (spec 3.6.4), without allocating."""
    row_px = store.row_length or w
    row_bytes = -(-row_px // 8)
    a = store.alignment
    stride = -(-row_bytes // a) * a
    skip = store.skip_rows * stride + store.skip_pixels // 8
    return skip + (h - 1) * stride + row_bytes if h else 0


def _bitmap_bits(data, w, h, store) -> np.ndarray | None:
    """(h, w) bool from GL_BITMAP data: rows of ceil(w/8) bytes, most significant
    bit first unless UNPACK_LSB_FIRST, padded to UNPACK_ALIGNMENT (spec 3.6.4)."""
    row_px = store.row_length or w
    row_bytes = -(-row_px // 8)
    a = store.alignment
    stride = -(-row_bytes // a) * a
    skip = store.skip_rows * stride + store.skip_pixels // 8
    if data.size < _bitmap_bytes(w, h, store):
        return None
    rows = np.lib.stride_tricks.as_strided(data[skip:], (h, row_bytes), (stride, 1)).copy() \
        if h else np.zeros((0, row_bytes), np.uint8)
    bits = np.unpackbits(rows, axis=1, bitorder="little" if store.lsb_first else "big")
    start = store.skip_pixels % 8
    return bits[:, start:start + w].astype(bool)


def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap):
    """Draw a bitmap in the raster colour and advance the raster position (spec 3.7)."""
    args = (width, height, xorig, yorig, xmove, ymove, bitmap)
    op = "glBitmap"
    if not C.outside_begin_end(op, args):
        return
    w, h = V.integer(op, "width", width), V.integer(op, "height", height)
    xo, yo = V.number(op, "xorig", xorig), V.number(op, "yorig", yorig)
    xm, ym = V.number(op, "xmove", xmove), V.number(op, "ymove", ymove)
    if w < 0 or h < 0 or max(w, h) > V.GLSIZEI_MAX:
        return C.invalid_value(op, *args)
    ctx = C.current()
    st = ctx.state
    rp = st.raster_pos
    bits = None
    if w and h and bitmap is not None:
        # Check the data's length before anything is sized from width and height.
        store = pixel_stores(st).unpack
        data = pixel_bytes(bitmap, np.uint8)
        need = _bitmap_bytes(w, h, store)
        if data is None or data.size < need:
            have = 0 if data is None else data.size
            return C.invalid_operation(op, *args, hint=(
                f"bitmap data has {have} bytes, a {w}x{h} bitmap needs {need}"))
        if not V.fits(op, args, w * h * 2, f"a {w}x{h} bitmap"):
            return
        bits = _bitmap_bits(data, w, h, store)
    if not rp.valid:
        return
    xr, yr, zr = rp.window[:3]
    jj, ii = np.nonzero(bits) if bits is not None else (np.empty(0, int), np.empty(0, int))
    fx, fy = xr - xo, yr - yo
    if _not_rendering(ctx, "BITMAP"):
        ii = ii[:0]                  # reported, not drawn; the position still advances
    if len(ii) and math.isfinite(fx) and math.isfinite(fy):
        x0, y0 = math.floor(fx), math.floor(fy)
        with np.errstate(all="ignore"):
            pipeline_draw.draw_pixel_fragments(ctx.framebuffer, (x0 + ii).astype(np.int32),
                                               (y0 + jj).astype(np.int32), zr, None,
                                               _raster_attrs(ctx, rp), draw_params(ctx))
    rp.window = (xr + xm, yr + ym, zr, rp.window[3])


getters({
    K.GL_CURRENT_RASTER_POSITION: lambda st: tuple(st.raster_pos.window),
    K.GL_CURRENT_RASTER_POSITION_VALID: lambda st: st.raster_pos.valid,
    K.GL_CURRENT_RASTER_COLOR: lambda st: tuple(st.raster_pos.color),
    K.GL_CURRENT_RASTER_DISTANCE: lambda st: st.raster_pos.distance,
    K.GL_CURRENT_RASTER_TEXTURE_COORDS: lambda st: tuple(st.raster_pos.texcoords),
    K.GL_ZOOM_X: lambda st: st.raster_pos.zoom[0],
    K.GL_ZOOM_Y: lambda st: st.raster_pos.zoom[1],
})
