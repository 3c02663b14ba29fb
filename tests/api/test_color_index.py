"""Colour-index images in RGBA mode (spec 3.6.5, "Conversion to RGB"; 3.8.1).

glDrawPixels and glTexImage accept GL_COLOR_INDEX data; each index becomes
RGBA through the I_TO_R, I_TO_G, I_TO_B and I_TO_A maps, indexed by the index
masked to the map's size.  The expected values below were measured on Mesa
22.3 softpipe (OSMesa) with the same calls:

* glDrawPixels applies no other pixel transfer to index data (no INDEX_SHIFT
  or INDEX_OFFSET, no RGBA scale, bias or MAP_COLOR);
* glTexImage applies INDEX_SHIFT and INDEX_OFFSET, then the maps, and no RGBA
  scale, bias or maps;
* glGetTexImage applies no pixel transfer at all.
"""

import numpy as np
import pytest

import texgl
from texgl.GL import *  # noqa: F403
from texgl.errors import GLError

INDICES = np.array([0, 1, 2, 3, 5, 255], np.uint8)
# (R, G) Mesa gives for INDICES with the maps of the fixture.
MAPPED = [[0, 26], [64, 230], [128, 26], [255, 230], [64, 230], [255, 230]]


@pytest.fixture(autouse=True)
def ctx():
    c = texgl.Context(16, 16)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, np.array([0.0, 0.25, 0.5, 1.0], np.float32))
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, np.array([0.1, 0.9], np.float32))
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 1, np.array([0.7], np.float32))
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, np.array([1, 1, 1, 1], np.float32))
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, np.array([0.3, 0.6], np.float32))
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 4, np.array([3, 2, 1, 0], np.float32))
    return c


def _draw(data, type=GL_UNSIGNED_BYTE, transfer=()):
    glClear(GL_COLOR_BUFFER_BIT)
    glWindowPos2i(0, 0)
    for p, v in transfer:
        glPixelTransferf(p, v)
    glDrawPixels(len(data), 1, GL_COLOR_INDEX, type, data)
    for p, v in transfer:
        glPixelTransferf(p, 1.0 if p == GL_RED_SCALE else 0.0)
    px = glReadPixels(0, 0, len(data), 1, GL_RGBA, GL_UNSIGNED_BYTE)
    return np.frombuffer(px, np.uint8).reshape(-1, 4)


@pytest.mark.parametrize("transfer", [(), [(GL_INDEX_OFFSET, 1)], [(GL_INDEX_SHIFT, 1)],
                                      [(GL_RED_SCALE, 0.5)], [(GL_RED_BIAS, 0.5)],
                                      [(GL_MAP_COLOR, 1)]])
def test_draw_pixels_maps_indices_and_nothing_else(transfer):
    px = _draw(INDICES, transfer=transfer)
    assert px[:, :2].tolist() == MAPPED
    assert px[:, 2].tolist() == [178] * 6 and px[:, 3].tolist() == [255] * 6


def test_draw_pixels_index_types():
    # Float indices are truncated, -1 is 0xFFFFFFFF (masked to each map).
    px = _draw(np.array([0, 1.7, 2.2, 3.9, -1], np.float32), GL_FLOAT)
    assert px[:, :2].tolist() == [[0, 26], [64, 230], [128, 26], [255, 230], [255, 230]]
    px = _draw(np.array([-1, 2], np.int8), GL_BYTE)
    assert px[:, :2].tolist() == [[255, 230], [128, 26]]
    px = _draw(np.array([0xFFFFFFFF, 6], np.uint32), GL_UNSIGNED_INT)
    assert px[:, :2].tolist() == [[255, 230], [128, 26]]


def test_draw_pixels_bitmap_indices():
    glClear(GL_COLOR_BUFFER_BIT)
    glWindowPos2i(0, 0)
    glDrawPixels(4, 1, GL_COLOR_INDEX, GL_BITMAP, bytes([0b10100000]))
    px = np.frombuffer(glReadPixels(0, 0, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8).reshape(-1, 4)
    assert px[:, :2].tolist() == [[64, 230], [0, 26], [64, 230], [0, 26]]


def test_default_maps_give_transparent_black():
    texgl.Context(4, 4)
    glClearColor(1, 1, 1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glWindowPos2i(0, 0)
    glDrawPixels(2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, bytes([7, 200]))
    px = np.frombuffer(glReadPixels(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    assert px.tolist() == [0] * 8


def _tex(transfer=()):
    for p, v in transfer:
        glPixelTransferf(p, v)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 1, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE,
                 np.array([0, 1, 2, 3], np.uint8))
    for p, v in transfer:
        glPixelTransferf(p, 1.0 if p == GL_RED_SCALE else 0.0)
    out = glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE)
    return np.frombuffer(out, np.uint8).reshape(-1, 4)[:, :2].tolist()


@pytest.mark.parametrize("transfer, expected", [
    ((), MAPPED[:4]),
    ([(GL_INDEX_OFFSET, 1)], [[64, 230], [128, 26], [255, 230], [0, 26]]),
    ([(GL_INDEX_SHIFT, 1)], [[0, 26], [128, 26], [0, 26], [128, 26]]),
    ([(GL_RED_SCALE, 0.5)], MAPPED[:4]),
    ([(GL_RED_BIAS, 0.5)], MAPPED[:4]),
    ([(GL_MAP_COLOR, 1)], MAPPED[:4]),
])
def test_tex_image_shifts_offsets_and_maps_indices(transfer, expected):
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    assert _tex(transfer) == expected


def test_tex_sub_image_and_luminance_texture_from_indices():
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    _tex()
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE,
                    np.array([3, 3], np.uint8))
    out = np.frombuffer(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    assert out.reshape(-1, 4)[:, :2].tolist() == [[0, 26], [255, 230], [255, 230], [255, 230]]
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 1, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE,
                 np.array([0, 1, 2, 3], np.uint8))
    out = np.frombuffer(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    assert out.reshape(-1, 4).tolist() == [[0, 0, 0, 255], [64, 0, 0, 255], [128, 0, 0, 255],
                                           [255, 0, 0, 255]]


def test_get_tex_image_applies_no_pixel_transfer():
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 np.array([100] * 4 + [200] * 4, np.uint8))
    for p, v in ((GL_RED_SCALE, 0.5), (GL_RED_BIAS, 0.25), (GL_MAP_COLOR, 1)):
        glPixelTransferf(p, v)
    out = np.frombuffer(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    assert out.reshape(-1, 4)[:, 0].tolist() == [100, 200]


def test_bad_index_images_change_nothing():
    glClearColor(0, 0, 1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glWindowPos2i(0, 0)
    with pytest.raises(GLError) as e:
        glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, bytes(3))      # too short
    assert e.value.err == GL_INVALID_OPERATION
    with pytest.raises(GLError) as e:
        glDrawPixels(4, 1, GL_COLOR_INDEX, GL_UNSIGNED_SHORT_5_6_5, bytes(8))
    assert e.value.err in (GL_INVALID_OPERATION, GL_INVALID_ENUM)
    with pytest.raises(GLError) as e:
        glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE)  # no index buffer
    assert e.value.err == GL_INVALID_OPERATION
    px = np.frombuffer(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE), np.uint8)
    assert px.tolist() == [0, 0, 255, 255]
