"""Pixel rectangles at the raster position: glDrawPixels with zoom, glBitmap glyphs
(spec 2.13, 3.6.4-3.6.5, 3.7).

Zoom factors that put pixel centres exactly on an image pixel's edge are
included on purpose: softpipe gives such a centre to the pixel below it.
"""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import ortho

_GLYPH = np.array([0x18, 0x3C, 0x66, 0xC3, 0xFF, 0xC3, 0xC3, 0x00], np.uint8)   # an 'A', bottom row first


def _image():
    img = np.zeros((6, 8, 4), np.uint8)
    img[..., 0] = np.arange(8)[None, :] * 32
    img[..., 1] = np.arange(6)[:, None] * 40
    img[..., 2] = 200
    img[..., 3] = 255
    return img


def _pixel_ortho(GL, w, h):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, w, 0, h, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


@scene(width=64, height=48, tags=("drawpixels", "pixels"))
def draw_pixels_zoom(GL, GLU):
    """glDrawPixels of an RGBA and a float LUMINANCE image, unzoomed, zoomed (2, 1.5) and mirrored (-1, -2)."""
    GL.glClearColor(0.1, 0.1, 0.2, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _pixel_ortho(GL, 64, 48)
    img = _image()
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glRasterPos2i(3, 4)
    GL.glDrawPixels(8, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glPixelZoom(2.0, 1.5)
    GL.glRasterPos2f(20.3, 3.6)
    GL.glDrawPixels(8, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glPixelZoom(-1.0, -2.0)
    GL.glRasterPos2f(60.2, 40.7)
    GL.glDrawPixels(8, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glPixelZoom(1.0, 1.0)
    lum = np.arange(5 * 7, dtype=np.float32).reshape(5, 7) / 34.0
    GL.glRasterPos2i(40, 4)
    GL.glDrawPixels(7, 5, GL.GL_LUMINANCE, GL.GL_FLOAT, lum)
    GL.glRasterPos2f(-5.0, 10.0)          # outside the view volume: invalid, nothing drawn
    GL.glDrawPixels(8, 6, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)


@scene(width=64, height=32, tags=("bitmap", "pixels", "blend"))
def bitmap_glyphs(GL, GLU):
    """glBitmap glyphs in the raster colour, advancing the raster position; then over a blended, depth-tested quad."""
    GL.glClearColor(0.1, 0.1, 0.2, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    _pixel_ortho(GL, 64, 32)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glColor3f(1.0, 0.8, 0.1)
    GL.glRasterPos2f(4.5, 18.2)            # the colour is latched here (spec 2.13)
    GL.glColor3f(0.0, 0.0, 1.0)
    for _ in range(5):
        GL.glBitmap(8, 8, 0.0, 0.0, 10.0, 1.0, _GLYPH)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glColor4f(0.2, 0.9, 0.4, 0.5)
    GL.glRasterPos2f(6.0, 3.0)
    for _ in range(5):
        GL.glBitmap(8, 8, 1.0, 1.0, 11.0, 0.0, _GLYPH)
    GL.glDisable(GL.GL_BLEND)


@scene(96, 96, tags=("pixels", "copy_pixels", "zoom"))
def copy_pixels_color_zoom(GL, GLU):
    """glCopyPixels(GL_COLOR) of a smooth triangle: 1:1, zoomed 2 x 1.5, mirrored (-1, -1), and blended over."""
    ortho(GL, 96, 96)
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor4f(1.0, 0.2, 0.1, 1.0)
    GL.glVertex2f(2, 2)
    GL.glColor4f(0.2, 1.0, 0.3, 0.5)
    GL.glVertex2f(30, 4)
    GL.glColor4f(0.2, 0.4, 1.0, 0.2)
    GL.glVertex2f(12, 30)
    GL.glEnd()
    GL.glRasterPos2i(40, 2)
    GL.glCopyPixels(0, 0, 32, 32, GL.GL_COLOR)
    GL.glPixelZoom(2.0, 1.5)
    GL.glRasterPos2i(2, 40)
    GL.glCopyPixels(2, 2, 24, 24, GL.GL_COLOR)
    GL.glPixelZoom(-1.0, -1.0)
    GL.glRasterPos2i(94, 94)
    GL.glCopyPixels(0, 0, 32, 32, GL.GL_COLOR)
    GL.glPixelZoom(1.0, 1.0)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glRasterPos2i(60, 36)
    GL.glCopyPixels(0, 0, 32, 32, GL.GL_COLOR)
    GL.glDisable(GL.GL_BLEND)


@scene(64, 64, tags=("pixels", "copy_pixels", "depth", "stencil"))
def copy_pixels_depth_stencil(GL, GLU):
    """glCopyPixels of GL_DEPTH (through the depth test) and GL_STENCIL (under the write mask), shown by a stencil-tested quad."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClearStencil(0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_STENCIL_TEST)
    GL.glStencilFunc(GL.GL_ALWAYS, 5, 0xFF)
    GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_REPLACE)
    GL.glBegin(GL.GL_QUADS)                  # a depth ramp, stencil 5 where drawn
    GL.glColor3f(0.3, 0.3, 0.8)
    GL.glVertex3f(2, 2, 0.9)
    GL.glVertex3f(30, 2, -0.9)
    GL.glVertex3f(30, 30, -0.9)
    GL.glVertex3f(2, 30, 0.9)
    GL.glEnd()
    GL.glDisable(GL.GL_STENCIL_TEST)
    GL.glColor3f(1.0, 0.8, 0.2)              # the raster colour of the depth copy
    GL.glRasterPos2i(32, 2)
    GL.glCopyPixels(0, 0, 32, 32, GL.GL_DEPTH)
    GL.glBegin(GL.GL_QUADS)                  # a flat quad at depth 0.5 through both halves
    GL.glColor3f(0.2, 1.0, 0.4)
    GL.glVertex3f(0, 12, 0.0)
    GL.glVertex3f(64, 12, 0.0)
    GL.glVertex3f(64, 20, 0.0)
    GL.glVertex3f(0, 20, 0.0)
    GL.glEnd()
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glStencilMask(0x06)                   # 5 & 6 = 4 lands above, under the mask
    GL.glRasterPos2i(8, 34)
    GL.glPixelZoom(1.5, 1.0)
    GL.glCopyPixels(0, 0, 32, 28, GL.GL_STENCIL)
    GL.glPixelZoom(1.0, 1.0)
    GL.glStencilMask(0xFF)
    GL.glEnable(GL.GL_STENCIL_TEST)
    GL.glStencilFunc(GL.GL_EQUAL, 4, 0xFF)
    GL.glColor3f(1.0, 0.3, 0.9)
    GL.glRectf(0, 32, 64, 64)
    GL.glStencilFunc(GL.GL_EQUAL, 5, 0xFF)
    GL.glColor3f(0.9, 0.9, 0.9)
    GL.glRectf(0, 0, 64, 6)
    GL.glDisable(GL.GL_STENCIL_TEST)


@scene(64, 64, tags=("pixels", "drawpixels", "stencil"))
def draw_pixels_stencil_index(GL, GLU):
    """glDrawPixels(GL_STENCIL_INDEX) of a ring (zoomed 2x, under a write mask and the scissor), shown by stencil-tested quads."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.05, 0.05, 0.1, 1.0)
    GL.glClearStencil(0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    y, x = np.mgrid[0:24, 0:24]
    r = np.hypot(x - 11.5, y - 11.5)
    ring = np.where(r < 6, 3, np.where(r < 11, 6, 0)).astype(np.uint8)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glRasterPos2i(2, 2)
    GL.glDrawPixels(24, 24, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE, ring)
    GL.glStencilMask(0x05)                         # 3 & 5 = 1, 6 & 5 = 4
    GL.glEnable(GL.GL_SCISSOR_TEST)
    GL.glScissor(30, 0, 30, 64)
    GL.glPixelZoom(2.0, 1.25)
    GL.glRasterPos2i(30, 30)
    GL.glDrawPixels(24, 24, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE, ring)
    GL.glPixelZoom(1.0, 1.0)
    GL.glDisable(GL.GL_SCISSOR_TEST)
    GL.glStencilMask(0xFF)
    GL.glEnable(GL.GL_STENCIL_TEST)
    for ref, color in ((3, (1.0, 0.5, 0.2)), (6, (0.2, 0.8, 1.0)), (1, (1.0, 1.0, 0.3)),
                       (4, (0.8, 0.3, 1.0))):
        GL.glStencilFunc(GL.GL_EQUAL, ref, 0xFF)
        GL.glColor3f(*color)
        GL.glRectf(0, 0, 64, 64)
    GL.glDisable(GL.GL_STENCIL_TEST)


@scene(96, 48, tags=("pixels", "pixel_transfer", "drawpixels", "texture"))
def pixel_transfer_scale_bias_maps(GL, GLU):
    """glPixelTransfer scale and bias and GL_MAP_COLOR's R_TO_R .. A_TO_A maps on glDrawPixels, glTexImage2D and glCopyPixels."""
    ortho(GL, 96, 48)
    GL.glClearColor(0.1, 0.1, 0.12, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    y, x = np.mgrid[0:16, 0:16]
    img = np.stack([x * 16, y * 16, (x + y) * 8, np.full_like(x, 200)], -1).astype(np.uint8)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glRasterPos2i(2, 2)
    GL.glDrawPixels(16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glPixelTransferf(GL.GL_RED_SCALE, 0.5)
    GL.glPixelTransferf(GL.GL_GREEN_BIAS, 0.3)
    GL.glPixelTransferf(GL.GL_BLUE_SCALE, -1.0)
    GL.glPixelTransferf(GL.GL_BLUE_BIAS, 1.0)
    GL.glRasterPos2i(20, 2)
    GL.glDrawPixels(16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    # A texture specified under the same transfer.
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 16, 16, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    for pname, v in ((GL.GL_RED_SCALE, 1.0), (GL.GL_GREEN_BIAS, 0.0), (GL.GL_BLUE_SCALE, 1.0),
                     (GL.GL_BLUE_BIAS, 0.0)):
        GL.glPixelTransferf(pname, v)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glBegin(GL.GL_QUADS)
    for s, t, px, py in ((0, 0, 38, 2), (1, 0, 54, 2), (1, 1, 54, 18), (0, 1, 38, 18)):
        GL.glTexCoord2f(s, t)
        GL.glVertex2f(px, py)
    GL.glEnd()
    GL.glDisable(GL.GL_TEXTURE_2D)
    # Colour maps: a 4-entry posterising map for red and blue, an inverting one for
    # green and alpha.  (Mesa's state tracker packs the maps into one texture and
    # softpipe looks blue and alpha up in the red and green maps; the same maps
    # for both keep the scene to what the spec and softpipe agree on.)
    for m in (GL.GL_PIXEL_MAP_R_TO_R, GL.GL_PIXEL_MAP_B_TO_B):
        GL.glPixelMapfv(m, 4, (0.0, 0.3, 0.7, 1.0))
    for m in (GL.GL_PIXEL_MAP_G_TO_G, GL.GL_PIXEL_MAP_A_TO_A):
        GL.glPixelMapfv(m, 2, (1.0, 0.0))
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_TRUE)
    GL.glRasterPos2i(58, 2)
    GL.glDrawPixels(16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glRasterPos2i(76, 2)
    GL.glCopyPixels(2, 2, 16, 16, GL.GL_COLOR)       # the maps apply to copies too
    GL.glPixelTransferi(GL.GL_MAP_COLOR, GL.GL_FALSE)
    GL.glPixelTransferf(GL.GL_ALPHA_SCALE, 0.25)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glRasterPos2i(20, 24)
    GL.glDrawPixels(16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, img)
    GL.glDisable(GL.GL_BLEND)
    GL.glPixelTransferf(GL.GL_ALPHA_SCALE, 1.0)


@scene(96, 48, tags=("pixels", "pixel_transfer", "drawpixels", "texture", "color_index"))
def color_index_images(GL, GLU):
    """GL_COLOR_INDEX images in RGBA mode: glDrawPixels (zoomed, 8-bit, float and GL_BITMAP indices) and a texture, coloured by the I_TO_R .. I_TO_A maps, with INDEX_OFFSET on the texture."""
    ortho(GL, 96, 48)
    GL.glClearColor(0.1, 0.1, 0.12, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    ramp = np.linspace(0.0, 1.0, 16)
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_I_TO_R, 16, ramp)
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_I_TO_G, 8, ramp[::-2].copy())
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_I_TO_B, 4, (0.2, 0.9, 0.5, 0.0))
    GL.glPixelMapfv(GL.GL_PIXEL_MAP_I_TO_A, 2, (1.0, 0.5))
    y, x = np.mgrid[0:16, 0:16]
    idx = ((x + 2 * y) % 37).astype(np.uint8)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glRasterPos2i(2, 2)
    GL.glDrawPixels(16, 16, GL.GL_COLOR_INDEX, GL.GL_UNSIGNED_BYTE, idx)
    # Zooms 1.4 and 1.2 put no pixel centre on an image pixel's edge: softpipe
    # draws a zoomed image as a textured quad, and its rounding settles those ties.
    GL.glPixelZoom(1.4, 1.2)
    GL.glRasterPos2i(20, 2)
    GL.glDrawPixels(16, 16, GL.GL_COLOR_INDEX, GL.GL_FLOAT, (idx.astype(np.float32) * 1.3))
    GL.glPixelZoom(1.0, 1.0)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glRasterPos2i(46, 2)
    GL.glDrawPixels(16, 16, GL.GL_COLOR_INDEX, GL.GL_UNSIGNED_SHORT, (idx.astype(np.uint16) * 3))
    GL.glDisable(GL.GL_BLEND)
    checker = np.packbits(((x // 2 + y // 4) % 2).astype(np.uint8), axis=1)
    GL.glRasterPos2i(66, 2)
    GL.glDrawPixels(16, 16, GL.GL_COLOR_INDEX, GL.GL_BITMAP, checker)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glPixelTransferi(GL.GL_INDEX_OFFSET, 5)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 16, 16, 0, GL.GL_COLOR_INDEX,
                    GL.GL_UNSIGNED_BYTE, idx)
    GL.glPixelTransferi(GL.GL_INDEX_OFFSET, 0)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glBegin(GL.GL_QUADS)
    for s, t, px, py in ((0, 0, 2, 24.3), (1, 0, 34, 24.3), (1, 1, 34, 46.3), (0, 1, 2, 46.3)):
        GL.glTexCoord2f(s, t)
        GL.glVertex2f(px, py)
    GL.glEnd()
    GL.glDisable(GL.GL_TEXTURE_2D)
