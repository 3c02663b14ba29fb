"""S3TC compressed textures (spec 3.8.3, EXT_texture_compression_s3tc).

Decoding per the extension's specification, with Mesa's integer rounding
(texcompress_s3tc_tmp.h: the 5:6:5 colours expanded by bit replication,
(2 c0 + c1) / 3 truncated, DXT5 alpha (a0 (8 - c) + a1 (c - 1)) / 7 truncated).
softpipe samples the 8-bit decoding, so texel values are code / 255; the Mesa
scene compressed_s3tc_textures checks the images.
"""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError
from texgl.pipeline.texture_compression import S3TC_FORMATS, compressed_size, decode_s3tc

DXT1_RGB, DXT1_RGBA, DXT3, DXT5 = 0x83F0, 0x83F1, 0x83F2, 0x83F3


@pytest.fixture(autouse=True)
def ctx():
    c = texgl.Context(8, 8)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    return c


def _texels(fmt_name, block):
    return np.rint(decode_s3tc(block, S3TC_FORMATS[fmt_name], 4, 4)[0] * 255).astype(int)


def test_dxt1_four_and_three_colour_blocks():
    # c0 = pure red 5:6:5 (0xF800), c1 = pure blue (0x001F); codes 0, 1, 2, 3 in the first row.
    four = bytes([0x00, 0xF8, 0x1F, 0x00, 0b11100100, 0, 0, 0])
    t = _texels("GL_COMPRESSED_RGB_S3TC_DXT1_EXT", four)
    assert t[0].tolist() == [[255, 0, 0, 255], [0, 0, 255, 255], [170, 0, 85, 255],
                             [85, 0, 170, 255]]
    three = bytes([0x1F, 0x00, 0x00, 0xF8, 0b11100100, 0, 0, 0])      # c0 <= c1
    t = _texels("GL_COMPRESSED_RGBA_S3TC_DXT1_EXT", three)
    assert t[0].tolist() == [[0, 0, 255, 255], [255, 0, 0, 255], [127, 0, 127, 255],
                             [0, 0, 0, 0]]
    t = _texels("GL_COMPRESSED_RGB_S3TC_DXT1_EXT", three)
    assert t[0, 3].tolist() == [0, 0, 0, 255]                        # RGB: opaque black


def test_dxt3_and_dxt5_alpha():
    colour = bytes([0xFF, 0xFF, 0, 0, 0, 0, 0, 0])                  # all white (code 0)
    alpha3 = bytes([0x21, 0x43, 0, 0, 0, 0, 0, 0xF0])                # 1, 2, 3, 4 ... 15
    t = _texels("GL_COMPRESSED_RGBA_S3TC_DXT3_EXT", alpha3 + colour)
    assert t[0, :, 3].tolist() == [0x11, 0x22, 0x33, 0x44] and t[3, 3, 3] == 0xFF
    # a0 = 200 > a1 = 10, codes 0..7 over the first 8 texels: 3-bit codes packed.
    codes = np.arange(8)
    bits = sum(int(c) << (3 * i) for i, c in enumerate(codes))
    alpha5 = bytes([200, 10]) + bits.to_bytes(6, "little")
    t = _texels("GL_COMPRESSED_RGBA_S3TC_DXT5_EXT", alpha5 + colour)
    want = [200, 10] + [(200 * (8 - c) + 10 * (c - 1)) // 7 for c in range(2, 8)]
    assert t.reshape(16, 4)[:8, 3].tolist() == want
    alpha5 = bytes([10, 200]) + bits.to_bytes(6, "little")            # a0 <= a1
    t = _texels("GL_COMPRESSED_RGBA_S3TC_DXT5_EXT", alpha5 + colour)
    want = [10, 200] + [(10 * (6 - c) + 200 * (c - 1)) // 5 for c in range(2, 6)] + [0, 255]
    assert t.reshape(16, 4)[:8, 3].tolist() == want


def test_upload_queries_and_readback():
    rng = np.random.default_rng(3)
    blocks = rng.integers(0, 256, (4, 16), dtype=np.uint8)           # 8 x 8 texels, DXT5
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT5, 8, 8, 0, blocks)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED) == 1
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE) == 64
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT) == DXT5
    assert np.array_equal(glGetCompressedTexImage(GL_TEXTURE_2D, 0), blocks.reshape(-1))
    texels = np.frombuffer(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    want = np.rint(decode_s3tc(blocks, S3TC_FORMATS["GL_COMPRESSED_RGBA_S3TC_DXT5_EXT"], 8, 8)
                   * 255).astype(np.uint8)
    assert np.array_equal(texels.reshape(8, 8, 4), want[0])
    one = rng.integers(0, 256, 16, dtype=np.uint8)
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 0, 4, 4, DXT5, one)
    assert np.array_equal(glGetCompressedTexImage(GL_TEXTURE_2D, 0)[16:32], one)
    assert glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS) == 4
    assert sorted(np.atleast_1d(glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS)).tolist()) == \
        [DXT1_RGB, DXT1_RGBA, DXT3, DXT5]
    assert b"GL_EXT_texture_compression_s3tc" in glGetString(GL_EXTENSIONS)


def test_odd_sizes_use_whole_blocks():
    assert compressed_size(S3TC_FORMATS["GL_COMPRESSED_RGB_S3TC_DXT1_EXT"], 5, 3) == 16
    blocks = np.zeros(16, np.uint8)
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1_RGB, 5, 3, 0, blocks)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH) == 5


def _err(call):
    with pytest.raises(GLError) as e:
        call()
    return e.value.err


def test_bad_compressed_calls_change_nothing():
    blocks = np.zeros(32, np.uint8)
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1_RGB, 8, 8, 0, blocks)
    assert _err(lambda: glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, blocks)) \
        == GL_INVALID_ENUM
    assert _err(lambda: glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1_RGB, 8, 8, 0,
                                               blocks[:24])) == GL_INVALID_VALUE
    assert _err(lambda: glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1_RGB, 8, 8, 1, blocks)) \
        == GL_INVALID_VALUE
    assert _err(lambda: glCompressedTexImage1D(GL_TEXTURE_1D, 0, DXT1_RGB, 8, 0, blocks)) \
        == GL_INVALID_ENUM
    assert _err(lambda: glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 4, 4, DXT1_RGB,
                                                  blocks[:8])) == GL_INVALID_OPERATION
    assert _err(lambda: glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, DXT5,
                                                  np.zeros(16, np.uint8))) == GL_INVALID_OPERATION
    assert _err(lambda: glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA,
                                        GL_UNSIGNED_BYTE, bytes(64))) == GL_INVALID_OPERATION
    assert np.array_equal(glGetCompressedTexImage(GL_TEXTURE_2D, 0), blocks)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes(64))
    assert _err(lambda: glGetCompressedTexImage(GL_TEXTURE_2D, 0)) == GL_INVALID_OPERATION
    assert _err(lambda: glGetTexLevelParameteriv(GL_TEXTURE_2D, 0,
                                                 GL_TEXTURE_COMPRESSED_IMAGE_SIZE)) \
        == GL_INVALID_OPERATION
    with pytest.raises(TypeError, match="glCompressedTexImage2D"):
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1_RGB, 8, 8, 0)


def test_uncompressed_data_with_an_s3tc_format_is_stored_as_given_and_warns():
    px = np.arange(64, dtype=np.uint8)
    with pytest.warns(RuntimeWarning, match="uncompressed"):
        glTexImage2D(GL_TEXTURE_2D, 0, DXT5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px)
    out = np.frombuffer(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    assert np.array_equal(out, px)
    assert glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED) == 0
