"""Texture objects, images and parameters (spec 3.8.1-3.8.12, 6.1.3).

glGenTextures, glBindTexture, glDeleteTextures, glIsTexture,
glTexImage1D/2D/3D, glTexSubImage1D/2D/3D, glCopyTexImage1D/2D,
glCopyTexSubImage1D/2D/3D, glGetTexImage, glTexParameter*, glGetTexParameter*,
glGetTexLevelParameter*, glActiveTexture, glPrioritizeTextures,
glAreTexturesResident, glGenerateMipmap (and GL_GENERATE_MIPMAP, spec 3.8.8:
any change to the base level image regenerates the levels below it).

Every entry point validates everything before it changes anything and
reports errors as Mesa does (teximage.c, texparam.c, texobj.c), which
follows the spec except where noted:

* an internal format that is not accepted is INVALID_VALUE for glTexImage
  (spec 3.8.1) but INVALID_ENUM for glCopyTexImage (Mesa);
* pixel data shorter than the image needs is INVALID_OPERATION (as Mesa's
  check of a too-small pixel buffer object);
* a level too large for the maximum texture size at that level is
  INVALID_VALUE (Mesa: OUT_OF_MEMORY when the proxy test fails);
* COLOR_INDEX client data is turned into RGBA by INDEX_SHIFT, INDEX_OFFSET
  and the I_TO_R .. I_TO_A maps, with no RGBA scale, bias or MAP_COLOR (Mesa's
  unpacking of colour indices, measured on softpipe).

Border texels are dropped, as Mesa does (``StripTextureBorder``): an image
given with border 1 is stored without its outer texels and reports border
0; sampling uses the border colour instead.
"""

from __future__ import annotations

import numpy as np

from ..errors import ArgumentTypeError, ArgumentValueError
from ..pipeline import pixel_transfer as PT
from ..pipeline.mipmap_generate import downsample
from ..pipeline.modes import (BaseFormat, CompareFunc, Filter, PixelFormat, PixelType,
                             TextureTarget, Wrap)
from ..pipeline.texture_format import (
    FORMATS, TexFormat, choose_matching, store_texels, texels_for_readback,
)
from ..state import limits
from ..state.texture import TextureImage, TextureObject
from . import _check as V
from . import _context as C
from ._arrays import pad_params
from . import constants as K
from . import procedural
from ._arrays import as_floats, as_names, pixel_bytes
from ._get_registry import getters
from .pixels import (
    ABGR, array_dtype, check_format_type, is_color_format, pixel_stores, pyopengl_pack_setup,
    read_region, shape_result,
)

_T = TextureTarget

# --- enum tables ---------------------------------------------------------------------

#: glBindTexture / glTexParameter / glEnable targets.
BIND_TARGETS = {int(K.GL_TEXTURE_1D): _T.TEXTURE_1D, int(K.GL_TEXTURE_2D): _T.TEXTURE_2D,
                int(K.GL_TEXTURE_3D): _T.TEXTURE_3D, int(K.GL_TEXTURE_CUBE_MAP): _T.TEXTURE_CUBE_MAP}
BIND_ENUM = {v: k for k, v in BIND_TARGETS.items()}
_CUBE_FACE0 = int(K.GL_TEXTURE_CUBE_MAP_POSITIVE_X)

# Image targets: GL enum -> (TextureTarget, face, proxy).  Face None = all six.
_IMAGE_TARGETS_1D = {int(K.GL_TEXTURE_1D): (_T.TEXTURE_1D, 0, False),
                     int(K.GL_PROXY_TEXTURE_1D): (_T.TEXTURE_1D, 0, True)}
_IMAGE_TARGETS_2D = {int(K.GL_TEXTURE_2D): (_T.TEXTURE_2D, 0, False),
                     int(K.GL_PROXY_TEXTURE_2D): (_T.TEXTURE_2D, 0, True),
                     int(K.GL_PROXY_TEXTURE_CUBE_MAP): (_T.TEXTURE_CUBE_MAP, None, True)}
for _i in range(6):
    _IMAGE_TARGETS_2D[_CUBE_FACE0 + _i] = (_T.TEXTURE_CUBE_MAP, _i, False)
_IMAGE_TARGETS_3D = {int(K.GL_TEXTURE_3D): (_T.TEXTURE_3D, 0, False),
                     int(K.GL_PROXY_TEXTURE_3D): (_T.TEXTURE_3D, 0, True)}
_QUERY_TARGETS = {**_IMAGE_TARGETS_1D, **_IMAGE_TARGETS_2D, **_IMAGE_TARGETS_3D}

#: Internal formats: GL enum -> TexFormat (1-4 are the GL 1.0 component counts).
INTERNAL_FORMATS = {int(n): FORMATS[str(n)] for n in (1, 2, 3, 4)}
for _name, _fmt in FORMATS.items():
    if not _name.isdigit() and hasattr(K, "GL_" + _name):
        INTERNAL_FORMATS[int(getattr(K, "GL_" + _name))] = _fmt

_FILTERS = {int(K.GL_NEAREST): Filter.NEAREST, int(K.GL_LINEAR): Filter.LINEAR,
            int(K.GL_NEAREST_MIPMAP_NEAREST): Filter.NEAREST_MIPMAP_NEAREST,
            int(K.GL_LINEAR_MIPMAP_NEAREST): Filter.LINEAR_MIPMAP_NEAREST,
            int(K.GL_NEAREST_MIPMAP_LINEAR): Filter.NEAREST_MIPMAP_LINEAR,
            int(K.GL_LINEAR_MIPMAP_LINEAR): Filter.LINEAR_MIPMAP_LINEAR}
_FILTER_ENUM = {v: k for k, v in _FILTERS.items()}
_WRAPS = {int(K.GL_REPEAT): Wrap.REPEAT, int(K.GL_CLAMP): Wrap.CLAMP,
          int(K.GL_CLAMP_TO_EDGE): Wrap.CLAMP_TO_EDGE,
          int(K.GL_CLAMP_TO_BORDER): Wrap.CLAMP_TO_BORDER,
          int(K.GL_MIRRORED_REPEAT): Wrap.MIRRORED_REPEAT}
_WRAP_ENUM = {v: k for k, v in _WRAPS.items()}
_DEPTH_MODES = {int(K.GL_LUMINANCE): BaseFormat.LUMINANCE, int(K.GL_INTENSITY): BaseFormat.INTENSITY,
                int(K.GL_ALPHA): BaseFormat.ALPHA}
_DEPTH_MODE_ENUM = {v: k for k, v in _DEPTH_MODES.items()}
_COMPARE = {int(K.GL_NEVER) + i: CompareFunc(i) for i in range(8)}


def _max_levels(target: TextureTarget) -> int:
    if target == _T.TEXTURE_3D:
        return int(np.log2(limits.MAX_3D_TEXTURE_SIZE)) + 1
    if target == _T.TEXTURE_CUBE_MAP:
        return int(np.log2(limits.MAX_CUBE_MAP_TEXTURE_SIZE)) + 1
    return limits.MAX_TEXTURE_LEVELS


def _max_size(target: TextureTarget) -> int:
    if target == _T.TEXTURE_3D:
        return limits.MAX_3D_TEXTURE_SIZE
    if target == _T.TEXTURE_CUBE_MAP:
        return limits.MAX_CUBE_MAP_TEXTURE_SIZE
    return limits.MAX_TEXTURE_SIZE


def _float_to_int(v: float) -> int:
    """Mesa's FLOAT_TO_INT for colour-like values returned by glGet*iv."""
    return int(2147483647.0 * float(v))


def _int_to_float(v: int) -> float:
    """Mesa's INT_TO_FLOAT: integers map linearly onto [-1, 1] (spec table 2.9)."""
    return (2.0 * float(v) + 1.0) / 4294967295.0


def _clamp01(v: float) -> float:
    v = float(v)
    return 0.0 if v < 0.0 else 1.0 if v > 1.0 else v


# --- texture objects -----------------------------------------------------------------

def glGenTextures(n):
    """Return ``n`` unused texture names (spec 3.8.12).

    A single name is returned as a numpy uint32 scalar, several as a uint32
    array (like PyOpenGL).
    """
    op = "glGenTextures"
    if not C.outside_begin_end(op, (n,)):
        return None
    count = V.sizei(op, (n,), n, "n")
    if count is None or not V.fits(op, (n,), count * V.NAME_BYTES, f"{count} texture names"):
        return None
    names = C.current().state.texture.gen_names(count)
    if names is None:
        return C.out_of_memory(op, n, hint=f"fewer than {count} unused texture names are left")
    arr = np.arange(names.start, names.stop, dtype=np.uint32)
    return arr[0] if count == 1 else arr


def glBindTexture(target, texture):
    """Bind a texture object to a target of the active unit (spec 3.8.12)."""
    op = "glBindTexture"
    args = (target, texture)
    if not C.outside_begin_end(op, args):
        return
    t = BIND_TARGETS.get(int(target))
    if t is None:
        return C.invalid_enum(op, *args)
    ts = C.current().state.texture
    name = int(texture)
    if name == 0:
        obj = ts.defaults[t]
    else:
        obj = ts.objects.get(name)
        if obj is not None and obj.target is not None and obj.target != t:
            return C.invalid_operation(op, *args, hint=(
                f"texture {name} is a {obj.target.name} texture"))
        if obj is None:
            obj = TextureObject(name, t)
            ts.objects[name] = obj
            ts.reserved.add(name)
    ts.unit.bindings[t] = obj


def glDeleteTextures(*args):
    """Delete textures: ``glDeleteTextures(names)`` or ``glDeleteTextures(n, names)``.

    A deleted texture that is bound on any unit of this context is replaced
    by the default texture of its target (spec 3.8.12).  Name 0 and unused
    names are ignored silently.
    """
    op = "glDeleteTextures"
    if not C.outside_begin_end(op, args):
        return
    if len(args) == 2:
        n = V.sizei(op, args, args[0], "n")
        if n is None:
            return
        names = as_names(args[1])[:n]
    elif len(args) == 1:
        names = as_names(args[0])
    else:
        raise TypeError("glDeleteTextures(textures) or glDeleteTextures(n, textures)")
    ts = C.current().state.texture
    for name in names:
        if name != 0:
            ts.delete(name)


def glIsTexture(texture):
    """1 if ``texture`` names a texture object that has been bound, else 0."""
    if not C.outside_begin_end("glIsTexture", (texture,)):
        return 0
    obj = C.current().state.texture.objects.get(int(texture))
    return 1 if obj is not None and obj.target is not None else 0


def glPrioritizeTextures(*args):
    """``glPrioritizeTextures(textures, priorities)`` or ``(n, textures, priorities)``.

    Priorities are clamped to [0, 1]; name 0 and unknown names are ignored.
    """
    op = "glPrioritizeTextures"
    if not C.outside_begin_end(op, args):
        return
    if len(args) == 3:
        n = V.sizei(op, args, args[0], "n")
        if n is None:
            return
        names, prios = as_names(args[1])[:n], as_names_f(args[2])[:n]
    else:
        names, prios = as_names(args[0]), as_names_f(args[1])
    ts = C.current().state.texture
    for name, p in zip(names, prios):
        obj = ts.objects.get(name)
        if name != 0 and obj is not None:
            obj.priority = _clamp01(p)


def as_names_f(v) -> list:
    from ._arrays import _flat
    return [float(x) for x in _flat(v)]


def glAreTexturesResident(*args):
    """Every texture is resident: returns a uint8 array of ones (spec 3.8.12).

    ``glAreTexturesResident(textures)`` or ``(n, textures[, residences])``.
    INVALID_VALUE for name 0 or a name that is not a texture.
    """
    op = "glAreTexturesResident"
    if not C.outside_begin_end(op, args):
        return None
    if len(args) >= 2 and not hasattr(args[0], "__len__"):
        n = V.sizei(op, args, args[0], "n")
        if n is None:
            return None
        names = as_names(args[1])[:n]
    else:
        names = as_names(args[0])
    ts = C.current().state.texture
    for name in names:
        obj = ts.objects.get(name)
        if name == 0 or obj is None or obj.target is None:
            return C.invalid_value(op, *args, hint=f"{name} is not a texture")
    return np.ones(len(names), np.uint8)


def glActiveTexture(texture):
    """Select the active texture unit (spec 2.7, ARB_multitexture)."""
    op = "glActiveTexture"
    if not C.outside_begin_end(op, (texture,)):
        return
    unit = int(texture) - int(K.GL_TEXTURE0)
    if not 0 <= unit < limits.MAX_TEXTURE_UNITS:
        return C.invalid_enum(op, texture)
    C.current().state.texture.active_unit = unit


glActiveTextureARB = glActiveTexture


# --- image specification -------------------------------------------------------------

def _image_object(ts, t: TextureTarget, proxy: bool) -> TextureObject:
    return ts.proxies[t] if proxy else ts.bound(t)


def _check_level(op, args, t, level) -> bool:
    if level < 0 or level >= _max_levels(t):
        C.invalid_value(op, *args, hint=f"level {level} out of range")
        return False
    return True


def _legal_size(t, level, border, sizes) -> bool:
    """Mesa's _mesa_legal_texture_dimensions (non-power-of-two allowed)."""
    max_size = _max_size(t) >> level
    for s in sizes:
        if s < 2 * border or s > 2 * border + max_size:
            return False
    return True


def _unpack_image(st, data, fmt_enum, fmt, ptype, w, h, d, texfmt: TexFormat):
    """Unpack client pixels to the stored texels of ``texfmt`` (spec 3.6.4, 3.8.1)."""
    store = pixel_stores(st).unpack
    if data is None:
        rgba = np.zeros((d, h, w, 4), np.float32)
    elif fmt == PixelFormat.COLOR_INDEX:
        idx = PT.unpack_indices(data, ptype, w, h, d, store)
        rgba = PT.index_to_rgba(idx, C.current().state.pixel_transfer, shift_and_offset=True)
    elif fmt == PixelFormat.DEPTH_COMPONENT:
        comps = PT.unpack_pixels(data, fmt, ptype, w, h, d, store)
        rgba = np.zeros((d, h, w, 4), np.float32)
        z = PT.transfer_depth(comps[..., 0], C.current().state.pixel_transfer)
        rgba[..., 0] = np.clip(z, 0.0, 1.0)
    else:
        if int(fmt_enum) == ABGR:
            comps = PT.unpack_pixels(data, PixelFormat.RGBA, ptype, w, h, d, store)
            rgba = np.ascontiguousarray(comps[..., ::-1])
        else:
            rgba = PT.unpack_rgba(data, fmt, ptype, w, h, d, store)
        # Pixel transfer (spec 3.6.5, 3.8.1: texture images go through it too).
        rgba = PT.transfer_rgba(rgba, C.current().state.pixel_transfer)
    return store_texels(rgba, texfmt)


def _warn_not_compressed(op: str) -> None:
    import warnings
    warnings.warn(f"{op}: texgl stores an image given uncompressed with an S3TC internal "
                  "format uncompressed (Mesa encodes it, losing detail texgl keeps); "
                  "glCompressedTexImage2D takes S3TC blocks as they are", RuntimeWarning,
                  stacklevel=4)


def _strip_border(texels: np.ndarray, border: int, dims: int) -> np.ndarray:
    """Drop border texels like Mesa's StripTextureBorder (REFERENCE.md)."""
    if not border:
        return texels
    sl = [slice(None)] * 4
    for ax in range(dims):
        sl[2 - ax] = slice(1, -1)
    return np.ascontiguousarray(texels[tuple(sl)])


def _format_compatible(op, args, fmt: PixelFormat, texfmt: TexFormat) -> bool:
    """Client format vs internal format (spec 3.8.1: depth only with depth)."""
    if fmt in (PixelFormat.STENCIL_INDEX,):
        C.invalid_operation(op, *args, hint="stencil data cannot define a texture")
        return False
    is_depth_tex = texfmt.base == BaseFormat.DEPTH_COMPONENT
    if is_depth_tex != (fmt == PixelFormat.DEPTH_COMPONENT):
        C.invalid_operation(op, *args, hint="depth formats go with depth internal formats only")
        return False
    return True


def _client_data(op, args, st, pixels, fmt, ptype, w, h, d):
    """The pixel argument as uint8, or False after reporting short data."""
    buf = pixel_bytes(pixels, array_dtype(ptype))
    if buf is None:
        return None
    need = PT.required_bytes(fmt, ptype, w, h, d, pixel_stores(st).unpack)
    if buf.size < need:
        C.invalid_operation(op, *args, hint=f"pixel data has {buf.size} bytes, the image needs {need}")
        return False
    return buf


def _tex_image(op, args, dims, targets, target, level, internalformat, w, h, d, border,
               format, type, pixels):
    if not C.outside_begin_end(op, args):
        return
    st = C.current().state
    if dims < 3:
        pyopengl_pack_setup(st, dims + 1)
    entry = targets.get(int(target))
    if entry is None:
        return C.invalid_enum(op, *args, hint="bad target")
    t, face, proxy = entry
    level, border = V.integer(op, "level", level), V.integer(op, "border", border)
    w = V.integer(op, "width", w)
    h = V.integer(op, "height", h)
    d = V.integer(op, "depth", d)
    if not _check_level(op, args, t, level):
        return
    ft = check_format_type(op, args, format, type)
    if ft is None:
        return
    fmt, ptype = ft
    if border not in (0, 1):
        return C.invalid_value(op, *args, hint="border must be 0 or 1")
    if min(w, h, d) < 0:
        return C.invalid_value(op, *args, hint="negative size")
    sizes = (w, h, d)[:dims]
    legal = _legal_size(t, level, border, sizes)
    if not legal and not proxy:
        return C.invalid_value(op, *args, hint="size out of range for this level")
    # The memory budget (texgl.config.MAX_ALLOCATION): a proxy answers "does not
    # fit" exactly when the real call would report OUT_OF_MEMORY (Mesa's
    # TestProxyTexImage / "image too large" rule).
    nbytes = w * h * d * V.TEXEL_BYTES
    if legal and not V.within_budget(nbytes) and not proxy:
        return V.fits(op, args, nbytes, f"a {'x'.join(map(str, sizes))} texture image")
    legal = legal and V.within_budget(nbytes)
    if t == _T.TEXTURE_CUBE_MAP and w != h:
        return C.invalid_value(op, *args, hint="cube map faces must be square")
    texfmt = INTERNAL_FORMATS.get(int(internalformat))
    if texfmt is None:
        return C.invalid_value(op, *args, hint="internal format not accepted")
    if not _format_compatible(op, args, fmt, texfmt):
        return
    if "S3TC" in texfmt.name and not proxy:
        _warn_not_compressed(op)
    if int(format) != ABGR:
        texfmt = choose_matching(texfmt, fmt.name, ptype.name)
    ts = st.texture
    obj = _image_object(ts, t, proxy)
    faces = range(6) if face is None else [face]
    if proxy:
        # Spec 3.8.11: a proxy image records the state or, if it cannot be
        # supported, all zeros; nothing is read.
        for f in faces:
            if legal and min(w, h, d) > 0:
                iw, ih, idd = [(s - 2 * border) if i < dims else s for i, s in enumerate((w, h, d))]
                tex = np.broadcast_to(np.zeros(4, np.float32), (idd, ih, iw, 4))
                obj.set_image(f, level, TextureImage(tex, texfmt, int(internalformat)))
            else:
                obj.set_image(f, level, None)
        return
    data = _client_data(op, args, st, pixels, fmt, ptype, w, h, d)
    if data is False:
        return
    if min(w, h, d) == 0:
        obj.set_image(face, level, None)
        return
    texels = _unpack_image(st, data, format, fmt, ptype, w, h, d, texfmt)
    texels = _strip_border(texels, border, dims)
    obj.set_image(face, level, TextureImage(texels, texfmt, int(internalformat)))
    _auto_generate(obj, face, level)


def glTexImage1D(target, level, internalformat, width, border, format, type, pixels=None):
    """Define a 1D texture image (spec 3.8.1).  ``pixels`` may be None."""
    _tex_image("glTexImage1D", (target, level, internalformat, width, border, format, type),
               1, _IMAGE_TARGETS_1D, target, level, internalformat, width, 1, 1, border,
               format, type, pixels)


def glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels=None):
    """Define a 2D or cube-face texture image (spec 3.8.1).  ``pixels`` may be None.

    Targets: TEXTURE_2D, PROXY_TEXTURE_2D, the six TEXTURE_CUBE_MAP_* faces
    (square sizes only) and PROXY_TEXTURE_CUBE_MAP.
    """
    _tex_image("glTexImage2D", (target, level, internalformat, width, height, border, format, type),
               2, _IMAGE_TARGETS_2D, target, level, internalformat, width, height, 1, border,
               format, type, pixels)


def glTexImage3D(target, level, internalformat, width, height, depth, border, format, type,
                 pixels=None):
    """Define a 3D texture image (spec 3.8.1).  ``pixels`` may be None."""
    _tex_image("glTexImage3D",
               (target, level, internalformat, width, height, depth, border, format, type),
               3, _IMAGE_TARGETS_3D, target, level, internalformat, width, height, depth, border,
               format, type, pixels)


def _sub_target(op, args, targets, target, level):
    entry = targets.get(int(target))
    if entry is None or entry[2]:
        C.invalid_enum(op, *args, hint="bad target")
        return None
    t, face, _ = entry
    if not _check_level(op, args, t, int(level)):
        return None
    return t, face


def _sub_region(op, args, img: TextureImage, offsets, sizes) -> bool:
    """Spec 3.8.2: the region must lie inside the image (border dropped, b = 0)."""
    full = img.size
    for o, s, n in zip(offsets, sizes, full):
        if s < 0:
            C.invalid_value(op, *args, hint="negative size")
            return False
        if o < 0 or o + s > n:
            C.invalid_value(op, *args, hint="region outside the texture image")
            return False
    return True


def _tex_sub_image(op, args, dims, targets, target, level, offsets, sizes, format, type, pixels):
    if not C.outside_begin_end(op, args):
        return
    st = C.current().state
    if dims < 3:
        pyopengl_pack_setup(st, dims + 1)
    r = _sub_target(op, args, targets, target, level)
    if r is None:
        return
    t, face = r
    level = int(level)
    ft = check_format_type(op, args, format, type)
    if ft is None:
        return
    fmt, ptype = ft
    offsets = [int(o) for o in offsets] + [0] * (3 - dims)
    sizes = [int(s) for s in sizes] + [1] * (3 - dims)
    if min(sizes) < 0:
        return C.invalid_value(op, *args, hint="negative size")
    obj = st.texture.bound(t)
    img = obj.image(face, level)
    if img is None:
        return C.invalid_operation(op, *args, hint=f"level {level} is not defined")
    if not _sub_region(op, args, img, offsets, sizes):
        return
    if not _format_compatible(op, args, fmt, img.fmt):
        return
    if img.compressed is not None:
        return C.invalid_operation(op, *args, hint="texgl does not encode S3TC: replace blocks "
                                   "of a compressed image with glCompressedTexSubImage2D")
    w, h, d = sizes
    data = _client_data(op, args, st, pixels, fmt, ptype, w, h, d)
    if data is False:
        return
    if min(sizes) == 0 or data is None:
        return
    texels = _unpack_image(st, data, format, fmt, ptype, w, h, d, img.fmt)
    x, y, z = offsets
    if not img.texels.flags.writeable:
        img.texels = np.array(img.texels)
    img.texels[z:z + d, y:y + h, x:x + w] = texels
    obj.touch()
    _auto_generate(obj, face, level)


def glTexSubImage1D(target, level, xoffset, width, format, type, pixels):
    """Replace part of a 1D texture image (spec 3.8.2)."""
    _tex_sub_image("glTexSubImage1D", (target, level, xoffset, width, format, type), 1,
                   _IMAGE_TARGETS_1D, target, level, (xoffset,), (width,), format, type, pixels)


def glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels):
    """Replace part of a 2D or cube-face texture image (spec 3.8.2)."""
    _tex_sub_image("glTexSubImage2D",
                   (target, level, xoffset, yoffset, width, height, format, type), 2,
                   _IMAGE_TARGETS_2D, target, level, (xoffset, yoffset), (width, height),
                   format, type, pixels)


def glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format,
                    type, pixels):
    """Replace part of a 3D texture image (spec 3.8.2)."""
    _tex_sub_image("glTexSubImage3D",
                   (target, level, xoffset, yoffset, zoffset, width, height, depth, format, type),
                   3, _IMAGE_TARGETS_3D, target, level, (xoffset, yoffset, zoffset),
                   (width, height, depth), format, type, pixels)


# --- copying from the framebuffer ----------------------------------------------------

def _framebuffer_texels(ctx, x, y, w, h, texfmt: TexFormat) -> np.ndarray:
    """A framebuffer rectangle as stored texels (1, h, w, 4); zeros outside the window."""
    pt = ctx.state.pixel_transfer
    if texfmt.base == BaseFormat.DEPTH_COMPONENT:
        dep = read_region(ctx.framebuffer, x, y, w, h, "depth")
        rgba = np.zeros((h, w, 4), np.float32)
        rgba[..., 0] = np.clip(PT.transfer_depth(dep[..., 0], pt), 0.0, 1.0)
    else:
        rgba = PT.transfer_rgba(read_region(ctx.framebuffer, x, y, w, h, "color"), pt)
    return store_texels(rgba[None], texfmt)


def _copy_tex_image(op, args, dims, target, level, internalformat, x, y, w, h, border):
    if not C.outside_begin_end(op, args):
        return
    ctx = C.current()
    targets = _IMAGE_TARGETS_1D if dims == 1 else _IMAGE_TARGETS_2D
    entry = targets.get(int(target))
    if entry is None or entry[2]:
        return C.invalid_enum(op, *args, hint="bad target")
    t, face, _ = entry
    level, border, w, h, x, y = int(level), int(border), int(w), int(h), int(x), int(y)
    if not _check_level(op, args, t, level):
        return
    texfmt = INTERNAL_FORMATS.get(int(internalformat))
    if texfmt is None or int(internalformat) in (1, 2, 3, 4):
        # Spec 3.8.2: 1-4 are not accepted; Mesa reports INVALID_ENUM.
        return C.invalid_enum(op, *args, hint="internal format not accepted")
    if border not in (0, 1):
        return C.invalid_value(op, *args, hint="border must be 0 or 1")
    if w < 0 or h < 0:
        return C.invalid_value(op, *args, hint="negative size")
    if not _legal_size(t, level, border, (w, h)[:dims]):
        return C.invalid_value(op, *args, hint="size out of range for this level")
    if t == _T.TEXTURE_CUBE_MAP and w != h:
        return C.invalid_value(op, *args, hint="cube map faces must be square")
    if not V.fits(op, args, w * h * (V.PIXEL_BYTES + V.TEXEL_BYTES), f"a {w}x{h} copied image"):
        return
    obj = ctx.state.texture.bound(t)
    if w == 0 or h == 0:
        obj.set_image(face, level, None)
        return
    texels = _strip_border(_framebuffer_texels(ctx, x, y, w, h, texfmt), border, dims)
    obj.set_image(face, level, TextureImage(texels, texfmt, int(internalformat)))
    _auto_generate(obj, face, level)


def glCopyTexImage1D(target, level, internalformat, x, y, width, border):
    """Define a 1D texture image from framebuffer row ``y`` (spec 3.8.2)."""
    _copy_tex_image("glCopyTexImage1D", (target, level, internalformat, x, y, width, border),
                    1, target, level, internalformat, x, y, width, 1, border)


def glCopyTexImage2D(target, level, internalformat, x, y, width, height, border):
    """Define a 2D texture image from the framebuffer (spec 3.8.2).

    The rectangle's lower-left pixel becomes texel (0, 0); pixels outside
    the window read as 0 (undefined in the spec).
    """
    _copy_tex_image("glCopyTexImage2D", (target, level, internalformat, x, y, width, height, border),
                    2, target, level, internalformat, x, y, width, height, border)


def _copy_tex_sub_image(op, args, dims, target, level, offsets, x, y, w, h):
    if not C.outside_begin_end(op, args):
        return
    ctx = C.current()
    targets = {1: _IMAGE_TARGETS_1D, 2: _IMAGE_TARGETS_2D, 3: _IMAGE_TARGETS_3D}[dims]
    r = _sub_target(op, args, targets, target, level)
    if r is None:
        return
    t, face = r
    level, x, y, w, h = int(level), int(x), int(y), int(w), int(h)
    obj = ctx.state.texture.bound(t)
    img = obj.image(face, level)
    if img is None:
        return C.invalid_operation(op, *args, hint=f"level {level} is not defined")
    offsets = [int(o) for o in offsets] + [0] * (3 - len(offsets))
    if not _sub_region(op, args, img, offsets, (w, h, 1)):
        return
    if w == 0 or h == 0:
        return
    texels = _framebuffer_texels(ctx, x, y, w, h, img.fmt)
    ox, oy, oz = offsets
    if not img.texels.flags.writeable:
        img.texels = np.array(img.texels)
    img.texels[oz:oz + 1, oy:oy + h, ox:ox + w] = texels
    obj.touch()
    _auto_generate(obj, face, level)


def glCopyTexSubImage1D(target, level, xoffset, x, y, width):
    """Replace part of a 1D texture image from framebuffer row ``y`` (spec 3.8.2)."""
    _copy_tex_sub_image("glCopyTexSubImage1D", (target, level, xoffset, x, y, width), 1,
                        target, level, (xoffset,), x, y, width, 1)


def glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height):
    """Replace part of a 2D texture image from the framebuffer (spec 3.8.2)."""
    _copy_tex_sub_image("glCopyTexSubImage2D",
                        (target, level, xoffset, yoffset, x, y, width, height), 2,
                        target, level, (xoffset, yoffset), x, y, width, height)


def glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height):
    """Replace a rectangle of one slice of a 3D texture from the framebuffer (spec 3.8.2)."""
    _copy_tex_sub_image("glCopyTexSubImage3D",
                        (target, level, xoffset, yoffset, zoffset, x, y, width, height), 3,
                        target, level, (xoffset, yoffset, zoffset), x, y, width, height)


# --- automatic mipmap generation (spec 3.8.8, GL 1.4; glGenerateMipmap) ---------------

_DIMS = {_T.TEXTURE_1D: 1, _T.TEXTURE_2D: 2, _T.TEXTURE_CUBE_MAP: 2, _T.TEXTURE_3D: 3}


def _generate_levels(obj: TextureObject, face: int) -> None:
    """Replace levels base+1..q of ``face`` by filtered copies of the base level.

    q = min(base + floor(log2(max size)), MAX_LEVEL), the last level
    mipmap completeness asks for (Mesa's _mesa_generate_mipmap).  The filter
    is softpipe's (texgl/pipeline/mipmap_generate.py); each level is
    quantised to the base level's format and keeps its internal format.
    """
    base = obj.image(face, obj.base_level)
    if base is None or not base.texels.size:
        return
    dims = _DIMS[obj.target]
    size = base.size[:dims]
    top = min(obj.base_level + int(np.floor(np.log2(max(size)))), obj.max_level,
              _max_levels(obj.target) - 1)
    cur = base.texels
    for level in range(obj.base_level + 1, top + 1):
        cur = store_texels(downsample(cur, dims, base.fmt.rgba_bits), base.fmt)
        obj.faces[face][level] = TextureImage(cur, base.fmt, base.internal_format)
    obj.touch()


def _auto_generate(obj: TextureObject, face, level: int) -> None:
    """GL_GENERATE_MIPMAP: a change to the base level regenerates the levels below it."""
    if obj.generate_mipmap and level == obj.base_level:
        faces = range(len(obj.faces)) if face is None else [face]
        for f in faces:
            _generate_levels(obj, f)


def glGenerateMipmap(target):
    """Generate levels base+1..q from the base level (GL 3.0 / ARB_framebuffer_object).

    INVALID_ENUM for a target other than TEXTURE_1D/2D/3D/CUBE_MAP;
    INVALID_OPERATION for a cube map whose faces are not cube complete
    (spec 3.0 section 3.8.10).  Without a base level image nothing happens
    (Mesa: "not an error").
    """
    op = "glGenerateMipmap"
    if not C.outside_begin_end(op, (target,)):
        return
    t = BIND_TARGETS.get(int(target))
    if t is None:
        return C.invalid_enum(op, target, hint="bad target")
    obj = C.current().state.texture.bound(t)
    if t == _T.TEXTURE_CUBE_MAP:
        b = [obj.image(f, obj.base_level) for f in range(6)]
        b0 = b[0]
        if any(x is None for x in b) or b0.width != b0.height or any(
                x.size != b0.size or x.fmt != b0.fmt for x in b):
            return C.invalid_operation(op, target, hint="the cube map is not cube complete")
    for f in range(len(obj.faces)):
        _generate_levels(obj, f)


glGenerateMipmapEXT = glGenerateMipmap


# --- reading images back -------------------------------------------------------------

_GET_IMAGE_TARGETS = {k: v for k, v in _QUERY_TARGETS.items() if not v[2]}


def glGetTexImage(target, level, format, type, array=None, outputType=bytes):
    """Return a texture image (spec 6.1.4), shaped as PyOpenGL shapes it.

    ``bytes`` for GL_UNSIGNED_BYTE, else a numpy array ``(width[, height[,
    depth]][, components])``.  Luminance and intensity textures read back
    with L / I in R and G = B = 0 (Mesa texgetimage.c); LUMINANCE reads R.
    """
    op = "glGetTexImage"
    args = (target, level, format, type)
    if not C.outside_begin_end(op, args):
        return None
    st = C.current().state
    entry = _GET_IMAGE_TARGETS.get(int(target))
    if entry is None:
        return C.invalid_enum(op, *args, hint="bad target")
    t, face, _ = entry
    level = int(level)
    if not _check_level(op, args, t, level):
        return None
    ft = check_format_type(op, args, format, type)
    if ft is None:
        return None
    fmt, ptype = ft
    if fmt in (PixelFormat.STENCIL_INDEX, PixelFormat.COLOR_INDEX):
        return C.invalid_enum(op, *args, hint="format cannot be read from a texture")
    obj = st.texture.bound(t)
    img = obj.image(face, level)
    dims_rank = {_T.TEXTURE_1D: 1, _T.TEXTURE_3D: 3}.get(t, 2)
    pyopengl_pack_setup(st, dims_rank + 1)
    if img is not None:
        is_depth = img.base == BaseFormat.DEPTH_COMPONENT
        if is_depth != (fmt == PixelFormat.DEPTH_COMPONENT):
            return C.invalid_operation(op, *args, hint="format does not match the texture")
    if img is None:
        dims = (0,) * dims_rank
        buf = np.zeros(0, np.uint8)
        return shape_result(buf, fmt, ptype, dims, outputType)
    store = pixel_stores(st).pack
    nbytes = PT.required_bytes(fmt, ptype, img.width, img.height, img.depth, store) + \
        img.width * img.height * img.depth * V.PIXEL_BYTES
    if not V.fits(op, args, nbytes, "the packed image (GL_PACK_* state)"):
        return None
    if fmt == PixelFormat.DEPTH_COMPONENT:
        comps = np.ascontiguousarray(img.texels[..., 0:1])
    else:
        # No pixel transfer: Mesa's glGetTexImage applies neither scale/bias nor
        # MAP_COLOR (measured on softpipe), though spec 6.1.4 routes it through
        # glReadPixels' transfer.
        rgba = texels_for_readback(img.texels, img.base)
        if int(format) == ABGR:
            rgba = rgba[..., ::-1]
        comps = PT.from_rgba(rgba, fmt, luminance="red")
    buf = PT.pack_pixels(comps, fmt, ptype, store)
    dims = (img.width, img.height, img.depth)[:dims_rank]
    if array is not None:
        from .pixels import _write_into
        return _write_into(array, buf)
    return shape_result(buf, fmt, ptype, dims, outputType)


# --- parameters ----------------------------------------------------------------------

def _enum_param(table):
    def conv(v):
        r = table.get(int(v))
        if r is None:
            raise _BadEnum
        return r
    return conv


class _BadEnum(Exception):
    pass


class _BadValue(Exception):
    pass


def _level_param(v):
    v = int(round(float(v))) if isinstance(v, float) else int(v)
    if v < 0:
        raise _BadValue
    return v


def _aniso(v):
    v = float(v)
    if v < 1.0:
        raise _BadValue
    return min(v, limits.MAX_TEXTURE_MAX_ANISOTROPY)


def _compare_mode(v):
    v = int(v)
    if v == int(K.GL_NONE):
        return False
    if v == int(K.GL_COMPARE_R_TO_TEXTURE):
        return True
    raise _BadEnum


def _mag(v):
    f = _FILTERS.get(int(v))
    if f not in (Filter.NEAREST, Filter.LINEAR):
        raise _BadEnum
    return f


# pname -> (attribute, converter, kind) ; kind 'enum' | 'float' | 'int' | 'bool'
_TEX_PARAMS = {
    int(K.GL_TEXTURE_MIN_FILTER): ("min_filter", _enum_param(_FILTERS), "enum"),
    int(K.GL_TEXTURE_MAG_FILTER): ("mag_filter", _mag, "enum"),
    int(K.GL_TEXTURE_WRAP_S): ("wrap_s", _enum_param(_WRAPS), "enum"),
    int(K.GL_TEXTURE_WRAP_T): ("wrap_t", _enum_param(_WRAPS), "enum"),
    int(K.GL_TEXTURE_WRAP_R): ("wrap_r", _enum_param(_WRAPS), "enum"),
    int(K.GL_TEXTURE_MIN_LOD): ("min_lod", float, "float"),
    int(K.GL_TEXTURE_MAX_LOD): ("max_lod", float, "float"),
    int(K.GL_TEXTURE_BASE_LEVEL): ("base_level", _level_param, "int"),
    int(K.GL_TEXTURE_MAX_LEVEL): ("max_level", _level_param, "int"),
    int(K.GL_TEXTURE_LOD_BIAS): ("lod_bias", float, "float"),
    int(K.GL_TEXTURE_MAX_ANISOTROPY_EXT): ("max_anisotropy", _aniso, "float"),
    int(K.GL_TEXTURE_PRIORITY): ("priority", _clamp01, "float"),
    int(K.GL_GENERATE_MIPMAP): ("generate_mipmap", lambda v: bool(v), "bool"),
    int(K.GL_DEPTH_TEXTURE_MODE): ("depth_texture_mode", _enum_param(_DEPTH_MODES), "enum"),
    int(K.GL_TEXTURE_COMPARE_MODE): ("compare_mode", _compare_mode, "enum"),
    int(K.GL_TEXTURE_COMPARE_FUNC): ("compare_func", _enum_param(_COMPARE), "enum"),
}
_BORDER = int(K.GL_TEXTURE_BORDER_COLOR)


def _tex_parameter(op, target, pname, values, from_ints: bool):
    args = (target, pname, values if len(values) != 1 else values[0])
    if not C.outside_begin_end(op, args):
        return
    if not values:
        return C.invalid_value(op, *args, hint="no value given")
    t = BIND_TARGETS.get(int(target))
    if t is None:
        return C.invalid_enum(op, *args, hint="bad target")
    obj = C.current().state.texture.bound(t)
    p = int(pname)
    if p == _BORDER:
        values = pad_params(values, 4)
        if len(values) < 4:
            return C.invalid_value(op, *args, hint="border colour needs 4 values")
        vals = [(_int_to_float(v) if from_ints else float(v)) for v in values[:4]]
        # Stored clamped: Mesa returns the clamped colour for normalized textures.
        obj.set_param("border_color", tuple(_clamp01(v) for v in vals))
        return
    if p in procedural.PNAMES:
        return procedural.tex_parameter(op, args, obj, t, p, values[0])
    entry = _TEX_PARAMS.get(p)
    if entry is None:
        return C.invalid_enum(op, *args, hint="bad pname")
    attr, conv, kind = entry
    v = values[0]
    if kind == "enum" and not from_ints:
        v = int(v)
    try:
        value = conv(v)
    except _BadEnum:
        return C.invalid_enum(op, *args, hint="bad parameter value")
    except _BadValue:
        return C.invalid_value(op, *args, hint="bad parameter value")
    obj.set_param(attr, value)


def glTexParameteri(target, pname, param):
    """Set a texture parameter (spec 3.8.4)."""
    _tex_parameter("glTexParameteri", target, pname, [int(param)], True)


def glTexParameterf(target, pname, param):
    """Set a texture parameter (spec 3.8.4)."""
    _tex_parameter("glTexParameterf", target, pname, [float(param)], False)


def glTexParameteriv(target, pname, params):
    """Set a texture parameter from a vector (border colour: integers map to [-1, 1])."""
    from ._arrays import _flat
    _tex_parameter("glTexParameteriv", target, pname, [int(v) for v in _flat(params)], True)


def glTexParameterfv(target, pname, params):
    """Set a texture parameter from a vector of floats (spec 3.8.4)."""
    from ._arrays import _flat
    _tex_parameter("glTexParameterfv", target, pname, [float(v) for v in _flat(params)], False)


def glTexParameter(target, pname, param):
    """PyOpenGL's glTexParameter: a scalar or a sequence of floats."""
    if isinstance(param, (list, tuple, np.ndarray)):
        return glTexParameterfv(target, pname, param)
    if isinstance(param, float):
        return glTexParameterf(target, pname, param)
    return glTexParameteri(target, pname, param)


def _param_value(obj: TextureObject, p: int):
    """(value, kind) of a parameter; kind 'enum' (GL int), 'float', 'int', 'color'."""
    if p == _BORDER:
        return obj.border_color, "color"
    if p == int(K.GL_TEXTURE_RESIDENT):
        return 1, "int"
    if p in procedural.PNAMES:
        return procedural.param_value(obj, p)
    entry = _TEX_PARAMS.get(p)
    if entry is None:
        return None, None
    attr, _, kind = entry
    v = getattr(obj, attr)
    if attr == "min_filter" or attr == "mag_filter":
        return _FILTER_ENUM[v], "enum"
    if attr.startswith("wrap_"):
        return _WRAP_ENUM[v], "enum"
    if attr == "depth_texture_mode":
        return _DEPTH_MODE_ENUM[v], "enum"
    if attr == "compare_mode":
        return (int(K.GL_COMPARE_R_TO_TEXTURE) if v else int(K.GL_NONE)), "enum"
    if attr == "compare_func":
        return int(K.GL_NEVER) + int(v), "enum"
    if attr == "priority":
        return v, "color"
    if kind == "bool":
        return int(v), "int"
    return v, kind


def _get_tex_parameter(op, target, pname, as_int: bool):
    args = (target, pname)
    if not C.outside_begin_end(op, args):
        return None
    t = BIND_TARGETS.get(int(target))
    if t is None:
        return C.invalid_enum(op, *args, hint="bad target")
    obj = C.current().state.texture.bound(t)
    v, kind = _param_value(obj, int(pname))
    if kind is None:
        return C.invalid_enum(op, *args, hint="bad pname")
    if as_int:
        if kind == "color":
            if isinstance(v, tuple):
                return np.array([_float_to_int(c) for c in v], np.int32)
            return np.int32(_float_to_int(v))
        if kind == "float":
            return np.int32(int(np.floor(float(v) + 0.5)))
        return np.int32(int(v))
    if isinstance(v, tuple):
        return np.array(v, np.float32)
    return np.float32(v)


def glGetTexParameteriv(target, pname):
    """A texture parameter as int32 (enums as their GL values; colours scaled to int)."""
    return _get_tex_parameter("glGetTexParameteriv", target, pname, True)


def glGetTexParameterfv(target, pname):
    """A texture parameter as float32."""
    return _get_tex_parameter("glGetTexParameterfv", target, pname, False)


glGetTexParameteri = glGetTexParameteriv
glGetTexParameterf = glGetTexParameterfv


_LEVEL_PNAMES = {int(K.GL_TEXTURE_WIDTH), int(K.GL_TEXTURE_HEIGHT), int(K.GL_TEXTURE_DEPTH),
                 int(K.GL_TEXTURE_BORDER), int(K.GL_TEXTURE_INTERNAL_FORMAT),
                 int(K.GL_TEXTURE_RED_SIZE), int(K.GL_TEXTURE_GREEN_SIZE),
                 int(K.GL_TEXTURE_BLUE_SIZE), int(K.GL_TEXTURE_ALPHA_SIZE),
                 int(K.GL_TEXTURE_LUMINANCE_SIZE), int(K.GL_TEXTURE_INTENSITY_SIZE),
                 int(K.GL_TEXTURE_DEPTH_SIZE), int(K.GL_TEXTURE_COMPRESSED),
                 int(K.GL_TEXTURE_COMPRESSED_IMAGE_SIZE)}


def _level_value(img: TextureImage | None, p: int):
    if p == int(K.GL_TEXTURE_COMPRESSED_IMAGE_SIZE):
        # INVALID_OPERATION (None) for an image that is not compressed (spec 6.1.3).
        return None if img is None or img.compressed is None else int(img.compressed.size)
    if img is None:
        # Mesa: an undefined image reports zeros and internal format GL_RGBA.
        return int(K.GL_RGBA) if p == int(K.GL_TEXTURE_INTERNAL_FORMAT) else 0
    f = img.fmt
    return {
        int(K.GL_TEXTURE_WIDTH): img.width, int(K.GL_TEXTURE_HEIGHT): img.height,
        int(K.GL_TEXTURE_DEPTH): img.depth, int(K.GL_TEXTURE_BORDER): img.border,
        int(K.GL_TEXTURE_INTERNAL_FORMAT): img.internal_format,
        int(K.GL_TEXTURE_RED_SIZE): f.red, int(K.GL_TEXTURE_GREEN_SIZE): f.green,
        int(K.GL_TEXTURE_BLUE_SIZE): f.blue, int(K.GL_TEXTURE_ALPHA_SIZE): f.alpha,
        int(K.GL_TEXTURE_LUMINANCE_SIZE): f.luminance,
        int(K.GL_TEXTURE_INTENSITY_SIZE): f.intensity, int(K.GL_TEXTURE_DEPTH_SIZE): f.depth,
        int(K.GL_TEXTURE_COMPRESSED): int(img.compressed is not None),
    }[p]


def _get_level_parameter(op, target, level, pname, as_int):
    args = (target, level, pname)
    if not C.outside_begin_end(op, args):
        return None
    entry = _QUERY_TARGETS.get(int(target))
    if entry is None:
        return C.invalid_enum(op, *args, hint="bad target")
    t, face, proxy = entry
    level = int(level)
    if not _check_level(op, args, t, level):
        return None
    p = int(pname)
    if p not in _LEVEL_PNAMES:
        return C.invalid_enum(op, *args, hint="bad pname")
    ts = C.current().state.texture
    obj = _image_object(ts, t, proxy)
    img = obj.image(0 if face is None else face, level)
    v = _level_value(img, p)
    if v is None:
        return C.invalid_operation(op, *args, hint="the image is not compressed")
    return np.int32(v) if as_int else np.float32(v)


def glGetTexLevelParameteriv(target, level, pname):
    """A texture image parameter (spec 6.1.3, table 6.19) as int32."""
    return _get_level_parameter("glGetTexLevelParameteriv", target, level, pname, True)


def glGetTexLevelParameterfv(target, level, pname):
    """A texture image parameter (spec 6.1.3, table 6.19) as float32."""
    return _get_level_parameter("glGetTexLevelParameterfv", target, level, pname, False)


glGetTexLevelParameteri = glGetTexLevelParameteriv
glGetTexLevelParameterf = glGetTexLevelParameterfv


# --- glGet ---------------------------------------------------------------------------

def _binding(t):
    return lambda st: st.texture.unit.bindings[t].name


getters({
    K.GL_TEXTURE_BINDING_1D: _binding(_T.TEXTURE_1D),
    K.GL_TEXTURE_BINDING_2D: _binding(_T.TEXTURE_2D),
    K.GL_TEXTURE_BINDING_3D: _binding(_T.TEXTURE_3D),
    K.GL_TEXTURE_BINDING_CUBE_MAP: _binding(_T.TEXTURE_CUBE_MAP),
    K.GL_ACTIVE_TEXTURE: lambda st: int(K.GL_TEXTURE0) + st.texture.active_unit,
    K.GL_MAX_TEXTURE_SIZE: lambda st: limits.MAX_TEXTURE_SIZE,
    K.GL_MAX_TEXTURE_UNITS: lambda st: limits.MAX_TEXTURE_UNITS,
    K.GL_MAX_3D_TEXTURE_SIZE: lambda st: limits.MAX_3D_TEXTURE_SIZE,
    K.GL_MAX_CUBE_MAP_TEXTURE_SIZE: lambda st: limits.MAX_CUBE_MAP_TEXTURE_SIZE,
    K.GL_MAX_TEXTURE_LOD_BIAS: lambda st: float(limits.MAX_TEXTURE_LOD_BIAS),
    K.GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT: lambda st: float(limits.MAX_TEXTURE_MAX_ANISOTROPY),
})


# --- PyOpenGL's typed image forms (OpenGL/GL/images.py) ------------------------------
# glTexImage2Dub(target, level, internalformat, border, format, pixels): the type
# comes from the suffix and, as PyOpenGL does, width = pixels.shape[0] and
# height = pixels.shape[1] (PyOpenGL reads arrays as (width, height, ...)).

_TYPED_IMAGE = {"b": (K.GL_BYTE, np.int8), "ub": (K.GL_UNSIGNED_BYTE, np.uint8),
                "s": (K.GL_SHORT, np.int16), "us": (K.GL_UNSIGNED_SHORT, np.uint16),
                "i": (K.GL_INT, np.int32), "ui": (K.GL_UNSIGNED_INT, np.uint32),
                "f": (K.GL_FLOAT, np.float32)}


def _typed_pixels(op, pixels, dtype, rank):
    """The pixels of a typed image call as an array with at least ``rank`` axes."""
    try:
        a = np.asarray(pixels, dtype)
    except (TypeError, ValueError, OverflowError):
        raise ArgumentTypeError(op, "pixels", pixels, f"an array of {np.dtype(dtype).name} "
                                "values (or numbers convertible to them)") from None
    if a.ndim < rank:
        shape = "(width, height[, components])" if rank == 2 else "(width[, components])"
        raise ArgumentValueError(op, "pixels", pixels, message=(
            f"{op}: argument 'pixels' must be an array shaped {shape} -- PyOpenGL takes the "
            f"size from its shape -- got shape {a.shape}"))
    return a


def _typed_image_functions(sfx, gltype, dtype):
    def tex1d(target, level, internalformat, border, format, pixels):
        a = _typed_pixels(f"glTexImage1D{sfx}", pixels, dtype, 1)
        return glTexImage1D(target, level, internalformat, a.shape[0], border, format, gltype, a)

    def tex2d(target, level, internalformat, border, format, pixels):
        a = _typed_pixels(f"glTexImage2D{sfx}", pixels, dtype, 2)
        return glTexImage2D(target, level, internalformat, a.shape[0], a.shape[1], border,
                            format, gltype, a)

    def sub1d(target, level, xoffset, format, pixels):
        a = _typed_pixels(f"glTexSubImage1D{sfx}", pixels, dtype, 1)
        return glTexSubImage1D(target, level, xoffset, a.shape[0], format, gltype, a)

    def sub2d(target, level, xoffset, yoffset, format, pixels):
        a = _typed_pixels(f"glTexSubImage2D{sfx}", pixels, dtype, 2)
        return glTexSubImage2D(target, level, xoffset, yoffset, a.shape[0], a.shape[1],
                               format, gltype, a)

    def get(target, level, format, type=gltype, array=None, outputType=bytes):
        return glGetTexImage(target, level, format, type, array, outputType)

    return {f"glTexImage1D{sfx}": tex1d, f"glTexImage2D{sfx}": tex2d,
            f"glTexSubImage1D{sfx}": sub1d, f"glTexSubImage2D{sfx}": sub2d,
            f"glGetTexImage{sfx}": get}


for _sfx, (_gltype, _dtype) in _TYPED_IMAGE.items():
    for _name, _fn in _typed_image_functions(_sfx, _gltype, _dtype).items():
        _fn.__name__ = _fn.__qualname__ = _name
        globals()[_name] = _fn
