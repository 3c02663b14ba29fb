"""S3TC (DXT1, DXT3, DXT5) compressed texture images (EXT_texture_compression_s3tc).

A compressed image is a grid of 4x4 texel blocks, row by row, each 8 bytes
(DXT1) or 16 (DXT3, DXT5: 8 bytes of alpha first).  texgl decodes the blocks
when the image is specified and stores the 8-bit result, which is exactly
what softpipe samples: its texel fetch (Mesa's texcompress_s3tc_tmp.h, via
util_format) decodes to 8 bits and converts ``code / 255``.  The blocks are
kept too, for glGetCompressedTexImage.

The colour block (little endian): two RGB 5:6:5 colours c0, c1, then a 2-bit
code per texel (texel i, j at bits 2 (4 j + i)).  Codes 0 and 1 are c0 and c1
expanded to 8 bits by bit replication; codes 2 and 3 are (2 c0 + c1) / 3 and
(c0 + 2 c1) / 3 (integer division per channel), except in DXT1 when
c0 <= c1: code 2 is (c0 + c1) / 2 and code 3 black, transparent for the RGBA
variant.  DXT3 alpha: a 4-bit value per texel, a | a << 4.  DXT5 alpha: a0,
a1 and a 3-bit code per texel; codes 2..7 interpolate (a0 (8 - c) + a1 (c - 1))
/ 7 when a0 > a1, else (a0 (6 - c) + a1 (c - 1)) / 5 for codes 2..5, with 0
and 255 for 6 and 7.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["S3TCFormat", "S3TC_FORMATS", "compressed_size", "decode_s3tc"]


@dataclass(frozen=True)
class S3TCFormat:
    """One S3TC internal format: its name, block bytes and what it decodes to."""

    name: str
    block_bytes: int
    alpha: str           # "none" (RGB), "punch" (DXT1 RGBA), "explicit" (DXT3), "interpolated"


#: By the GL enum name of the internal format.
S3TC_FORMATS = {
    "GL_COMPRESSED_RGB_S3TC_DXT1_EXT": S3TCFormat("COMPRESSED_RGB_S3TC_DXT1_EXT", 8, "none"),
    "GL_COMPRESSED_RGBA_S3TC_DXT1_EXT": S3TCFormat("COMPRESSED_RGBA_S3TC_DXT1_EXT", 8, "punch"),
    "GL_COMPRESSED_RGBA_S3TC_DXT3_EXT": S3TCFormat("COMPRESSED_RGBA_S3TC_DXT3_EXT", 16,
                                                   "explicit"),
    "GL_COMPRESSED_RGBA_S3TC_DXT5_EXT": S3TCFormat("COMPRESSED_RGBA_S3TC_DXT5_EXT", 16,
                                                   "interpolated"),
}


def compressed_size(fmt: S3TCFormat, width: int, height: int, depth: int = 1) -> int:
    """Bytes of a width x height (x depth) image: whole 4x4 blocks (the ARB's imageSize)."""
    return ((width + 3) // 4) * ((height + 3) // 4) * depth * fmt.block_bytes


def _expand565(c: np.ndarray) -> np.ndarray:
    """RGB 5:6:5 words (...,) -> 8-bit channels (..., 3) by bit replication."""
    c = c.astype(np.int32)
    r = ((c >> 8) & 0xF8) | ((c >> 13) & 0x7)
    g = ((c >> 3) & 0xFC) | ((c >> 9) & 0x3)
    b = ((c << 3) & 0xF8) | ((c >> 2) & 0x7)
    return np.stack([r, g, b], -1)


def _color_blocks(blocks: np.ndarray, four_colour_always: bool, punch: bool):
    """(n, 8) colour blocks -> (n, 16, 4) int RGBA (alpha 255 or the punch-through 0)."""
    c0 = blocks[:, 0].astype(np.int32) | (blocks[:, 1].astype(np.int32) << 8)
    c1 = blocks[:, 2].astype(np.int32) | (blocks[:, 3].astype(np.int32) << 8)
    bits = (blocks[:, 4].astype(np.int64) | (blocks[:, 5].astype(np.int64) << 8)
            | (blocks[:, 6].astype(np.int64) << 16) | (blocks[:, 7].astype(np.int64) << 24))
    e0, e1 = _expand565(c0), _expand565(c1)                 # (n, 3)
    four = (c0 > c1) | four_colour_always
    palette = np.empty((blocks.shape[0], 4, 4), np.int32)
    palette[:, 0, :3] = e0
    palette[:, 1, :3] = e1
    palette[:, 2, :3] = np.where(four[:, None], (2 * e0 + e1) // 3, (e0 + e1) // 2)
    palette[:, 3, :3] = np.where(four[:, None], (e0 + 2 * e1) // 3, 0)
    palette[:, :, 3] = 255
    if punch:
        palette[:, 3, 3] = np.where(four, 255, 0)
    codes = (bits[:, None] >> (2 * np.arange(16))[None, :]) & 3          # (n, 16)
    return np.take_along_axis(palette, codes[..., None].astype(np.intp), axis=1)


def _explicit_alpha(blocks: np.ndarray) -> np.ndarray:
    t = np.arange(16)
    nib = (blocks[:, t // 2].astype(np.int32) >> (4 * (t % 2))) & 0xF
    return nib | (nib << 4)


def _interpolated_alpha(blocks: np.ndarray) -> np.ndarray:
    a0 = blocks[:, 0].astype(np.int32)[:, None]
    a1 = blocks[:, 1].astype(np.int32)[:, None]
    bits = np.zeros(blocks.shape[0], np.int64)
    for i in range(6):
        bits |= blocks[:, 2 + i].astype(np.int64) << (8 * i)
    code = ((bits[:, None] >> (3 * np.arange(16))[None, :]) & 7).astype(np.int32)
    eight = (a0 * (8 - code) + a1 * (code - 1)) // 7
    six = np.where(code < 6, (a0 * (6 - code) + a1 * (code - 1)) // 5,
                   np.where(code == 6, 0, 255))
    out = np.where(a0 > a1, eight, six)
    return np.where(code == 0, a0, np.where(code == 1, a1, out))


def decode_s3tc(data, fmt: S3TCFormat, width: int, height: int) -> np.ndarray:
    """Decode a width x height S3TC image to float32 RGBA, shape (1, height, width, 4).

    ``data`` holds at least :func:`compressed_size` bytes; the rows and columns
    of the last blocks beyond the image are dropped.  Values are code / 255.
    """
    bw, bh = (width + 3) // 4, (height + 3) // 4
    raw = np.frombuffer(bytes(data), np.uint8)[:bw * bh * fmt.block_bytes]
    blocks = raw.reshape(bw * bh, fmt.block_bytes)
    colour = blocks[:, fmt.block_bytes - 8:]
    rgba = _color_blocks(colour, fmt.alpha in ("explicit", "interpolated"), fmt.alpha == "punch")
    if fmt.alpha == "explicit":
        rgba[..., 3] = _explicit_alpha(blocks[:, :8])
    elif fmt.alpha == "interpolated":
        rgba[..., 3] = _interpolated_alpha(blocks[:, :8])
    # (block row, block column, texel row j, texel column i) -> image rows and columns.
    img = rgba.reshape(bh, bw, 4, 4, 4).transpose(0, 2, 1, 3, 4).reshape(bh * 4, bw * 4, 4)
    return (img[:height, :width].astype(np.float32) / np.float32(255.0))[None]
