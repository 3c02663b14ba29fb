"""Compressed texture images (spec 3.8.3, GL 1.3; EXT_texture_compression_s3tc).

glCompressedTexImage2D and glCompressedTexSubImage2D take S3TC (DXT1, DXT3,
DXT5) blocks for 2D textures and cube-map faces; the blocks are decoded at
once to the 8-bit texels softpipe would sample
(texgl/pipeline/texture_compression.py) and kept for glGetCompressedTexImage.
The generic GL_COMPRESSED_* formats of glTexImage are stored uncompressed
(texgl/pipeline/texture_format.py), and so is an image given uncompressed with
an S3TC internal format, with a warning: Mesa would encode it, lossily, with
its own S3TC compressor.

As in Mesa, no compressed format is defined for 1D or 3D textures:
glCompressedTexImage1D/3D report GL_INVALID_ENUM.  glTexSubImage of
uncompressed data into an S3TC image is GL_INVALID_OPERATION here (texgl
does not encode; use glCompressedTexSubImage2D).
"""

from __future__ import annotations

import numpy as np

from ..pipeline.texture_compression import S3TC_FORMATS, compressed_size, decode_s3tc
from ..pipeline.texture_format import store_texels
from ..state.texture import TextureImage
from . import _check as V
from . import _context as C
from . import constants as K
from ._arrays import pixel_bytes
from ._get_registry import getters

__all__ = ["glCompressedTexImage1D", "glCompressedTexImage2D", "glCompressedTexImage3D",
           "glCompressedTexSubImage1D", "glCompressedTexSubImage2D", "glCompressedTexSubImage3D",
           "glGetCompressedTexImage", "S3TC_ENUMS"]

#: GL enum -> S3TCFormat.
S3TC_ENUMS = {int(getattr(K, name)): fmt for name, fmt in S3TC_FORMATS.items()}


def _texture_module():
    from . import texture as T        # the image-specification helpers live there
    return T


def _format(op, args, internalformat):
    fmt = S3TC_ENUMS.get(V.integer(op, "internalformat", internalformat))
    if fmt is None:
        C.invalid_enum(op, *args, hint="the compressed formats are GL_COMPRESSED_*_S3TC_DXT*_EXT")
    return fmt


def _blocks(op, args, data, size: int, need: int):
    """The image's bytes as uint8, or None after reporting a size mismatch."""
    if size != need:
        C.invalid_value(op, *args, hint=f"imageSize is {size}, the image needs {need} bytes")
        return None
    buf = pixel_bytes(data, np.uint8)
    if buf is None or buf.size < need:
        got = 0 if buf is None else buf.size
        C.invalid_operation(op, *args, hint=f"data has {got} bytes, the image needs {need}")
        return None
    return np.array(buf[:need], np.uint8)


def _size_and_data(op, rest):
    """PyOpenGL's ``(..., data)`` (imageSize is data's byte count) or C's ``(..., imageSize,
    data)``."""
    if len(rest) == 1:
        buf = pixel_bytes(rest[0], np.uint8)
        return (0 if buf is None else int(buf.size)), rest[0]
    if len(rest) == 2:
        return V.integer(op, "imageSize", rest[0]), rest[1]
    raise TypeError(f"{op} takes data (PyOpenGL's form) or imageSize and data as its last "
                    f"arguments, got {len(rest)} more")


def glCompressedTexImage2D(target, level, internalformat, width, height, border, *data):
    """Define a 2D or cube-face texture image from S3TC blocks (spec 3.8.3).

    PyOpenGL's form ``(target, level, internalformat, width, height, border,
    data)``; C's ``(..., border, imageSize, data)`` is accepted too.
    """
    op = "glCompressedTexImage2D"
    imageSize, data = _size_and_data(op, data)
    args = (target, level, internalformat, width, height, border, imageSize, data)
    if not C.outside_begin_end(op, args):
        return
    T = _texture_module()
    entry = T._IMAGE_TARGETS_2D.get(V.integer(op, "target", target))
    if entry is None:
        return C.invalid_enum(op, *args, hint="bad target")
    t, face, proxy = entry
    fmt = _format(op, args, internalformat)
    if fmt is None:
        return
    lev = V.integer(op, "level", level)
    w, h = V.integer(op, "width", width), V.integer(op, "height", height)
    if not T._check_level(op, args, t, lev):
        return
    if V.integer(op, "border", border) != 0:
        return C.invalid_value(op, *args, hint="compressed images have no border")
    if min(w, h) < 0 or not T._legal_size(t, lev, 0, (w, h)):
        return C.invalid_value(op, *args, hint="size out of range for this level")
    if t == T._T.TEXTURE_CUBE_MAP and w != h:
        return C.invalid_value(op, *args, hint="cube map faces must be square")
    need = compressed_size(fmt, w, h)
    size = imageSize
    st = C.current().state
    obj = T._image_object(st.texture, t, proxy)
    texfmt = T.INTERNAL_FORMATS[int(internalformat)]
    faces = range(6) if face is None else [face]
    if proxy:
        for f in faces:
            tex = np.broadcast_to(np.zeros(4, np.float32), (1, h, w, 4))
            obj.set_image(f, lev, TextureImage(tex, texfmt, int(internalformat),
                                               compressed=np.zeros(need, np.uint8)))
        return
    blocks = _blocks(op, args, data, size, need)
    if blocks is None:
        return
    if not V.fits(op, args, w * h * V.TEXEL_BYTES, f"a {w}x{h} texture image"):
        return
    if w == 0 or h == 0:
        obj.set_image(face, lev, None)
        return
    texels = store_texels(decode_s3tc(blocks, fmt, w, h), texfmt)
    obj.set_image(face, lev, TextureImage(texels, texfmt, int(internalformat), compressed=blocks))
    T._auto_generate(obj, face, lev)


def _aligned(off: int, size: int, full: int) -> bool:
    """EXT_texture_compression_s3tc: a region starts on a block and ends on one or at the edge."""
    return off % 4 == 0 and (size % 4 == 0 or off + size == full)


def glCompressedTexSubImage2D(target, level, xoffset, yoffset, width, height, format, *data):
    """Replace whole blocks of an S3TC image (spec 3.8.3, EXT_texture_compression_s3tc).

    PyOpenGL's form ``(..., format, data)``; C's ``(..., format, imageSize, data)`` too.
    """
    op = "glCompressedTexSubImage2D"
    imageSize, data = _size_and_data(op, data)
    args = (target, level, xoffset, yoffset, width, height, format, imageSize, data)
    if not C.outside_begin_end(op, args):
        return
    T = _texture_module()
    r = T._sub_target(op, args, T._IMAGE_TARGETS_2D, V.integer(op, "target", target),
                      V.integer(op, "level", level))
    if r is None:
        return
    t, face = r
    fmt = _format(op, args, format)
    if fmt is None:
        return
    x, y = V.integer(op, "xoffset", xoffset), V.integer(op, "yoffset", yoffset)
    w, h = V.integer(op, "width", width), V.integer(op, "height", height)
    st = C.current().state
    obj = st.texture.bound(t)
    img = obj.image(face, int(level))
    if img is None:
        return C.invalid_operation(op, *args, hint=f"level {int(level)} is not defined")
    if img.compressed is None or img.internal_format != int(format):
        return C.invalid_operation(op, *args, hint="format is not the image's compressed format")
    if not T._sub_region(op, args, img, (x, y, 0), (w, h, 1)):
        return
    if not (_aligned(x, w, img.width) and _aligned(y, h, img.height)):
        return C.invalid_operation(op, *args, hint="the region must cover whole 4x4 blocks")
    blocks = _blocks(op, args, data, imageSize, compressed_size(fmt, w, h))
    if blocks is None or w == 0 or h == 0:
        return
    texels = store_texels(decode_s3tc(blocks, fmt, w, h), img.fmt)
    if not img.texels.flags.writeable:
        img.texels = np.array(img.texels)
    img.texels[0:1, y:y + h, x:x + w] = texels
    # The stored blocks: block rows y/4.., columns x/4...
    bw = (img.width + 3) // 4
    grid = img.compressed.reshape(-1, bw, fmt.block_bytes)
    sub = blocks.reshape((h + 3) // 4, (w + 3) // 4, fmt.block_bytes)
    grid[y // 4:y // 4 + sub.shape[0], x // 4:x // 4 + sub.shape[1]] = sub
    obj.touch()
    T._auto_generate(obj, face, int(level))


def glGetCompressedTexImage(target, level, img=None):
    """The S3TC blocks of a compressed image, as a uint8 array (PyOpenGL's form);
    written into ``img`` when one is given."""
    op = "glGetCompressedTexImage"
    args = (target, level)
    if not C.outside_begin_end(op, args):
        return None
    T = _texture_module()
    r = T._sub_target(op, args, T._IMAGE_TARGETS_2D, V.integer(op, "target", target),
                      V.integer(op, "level", level))
    if r is None:
        return None
    t, face = r
    image = C.current().state.texture.bound(t).image(face, int(level))
    if image is None or image.compressed is None:
        return C.invalid_operation(op, *args, hint="the image is not compressed")
    out = np.array(image.compressed)
    if img is not None:
        dst = np.asarray(img)
        flat = dst.reshape(-1).view(np.uint8)
        if flat.size < out.size:
            raise ValueError(f"{op}: img has {flat.size} bytes, the image has {out.size}")
        flat[:out.size] = out
        return img
    return out


def _no_compressed_formats(op):
    def entry(*args):
        """No compressed format exists for this target (Mesa neither): GL_INVALID_ENUM."""
        if C.outside_begin_end(op, args):
            C.invalid_enum(op, *args, hint="no compressed internal format exists for this target")
    entry.__name__ = entry.__qualname__ = op
    return entry


glCompressedTexImage1D = _no_compressed_formats("glCompressedTexImage1D")
glCompressedTexImage3D = _no_compressed_formats("glCompressedTexImage3D")
glCompressedTexSubImage1D = _no_compressed_formats("glCompressedTexSubImage1D")
glCompressedTexSubImage3D = _no_compressed_formats("glCompressedTexSubImage3D")

getters({
    K.GL_NUM_COMPRESSED_TEXTURE_FORMATS: lambda st: len(S3TC_ENUMS),
    K.GL_COMPRESSED_TEXTURE_FORMATS: lambda st: tuple(sorted(S3TC_ENUMS)),
})
