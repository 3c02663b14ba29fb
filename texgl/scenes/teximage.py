"""Texture images: glTexSubImage2D, glCopyTexImage2D / glCopyTexSubImage2D
render-to-texture, GL_BYTE and GL_FLOAT data, legacy component counts, pixel
store (alignment, row length, skips), the texture matrix, perspective-correct
and projective (q) texture coordinates."""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import checker, make_texture, ortho, palette_texture, rgba_pattern, tex_quad


def _textured_setup(GL, w, h, clear=(0.1, 0.1, 0.1, 1.0)):
    ortho(GL, w, h)
    GL.glClearColor(*clear)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)


@scene(64, 64, tags=("texture", "teximage", "subimage"))
def tex_subimage(GL, GLU):
    """glTexSubImage2D: an odd-width RGB patch, an RGBA bytes patch and a LUMINANCE texture updated in place."""
    _textured_setup(GL, 64, 64)
    make_texture(GL, checker(16, 16, 4, (250, 250, 250, 255), (30, 30, 120, 255)))
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    patch = np.zeros((5, 7, 3), np.uint8)  # 21-byte rows: needs UNPACK_ALIGNMENT 1
    patch[..., 0] = 255
    patch[..., 1] = np.arange(7, dtype=np.uint8)[None, :] * 36
    GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 2, 3, 7, 5, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, patch)
    blob = np.tile(np.array([20, 220, 60, 255], np.uint8), (4, 4, 1))
    GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 11, 10, 4, 4, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, blob.tobytes())
    tex_quad(GL, 0, 0, 32, 64, 0.0, 0.0, 1.0, 1.0)
    # A texture allocated with no data, then filled by two sub-images.
    lum = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, lum)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_LUMINANCE, 8, 8, 0, GL.GL_LUMINANCE, GL.GL_UNSIGNED_BYTE, None)
    ramp = (np.arange(64, dtype=np.int64).reshape(8, 8) * 4).astype(np.uint8)
    GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 0, 0, 8, 8, GL.GL_LUMINANCE, GL.GL_UNSIGNED_BYTE, ramp)
    GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 3, 2, 3, 3, GL.GL_LUMINANCE, GL.GL_UNSIGNED_BYTE,
                       np.full((3, 3), 255, np.uint8))
    tex_quad(GL, 32, 0, 64, 64, 0.0, 0.0, 1.0, 1.0)


def _draw_source_picture(GL, w, h):
    """Something to copy: a smooth triangle on a coloured clear."""
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glClearColor(0.1, 0.2, 0.5, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 0.2, 0); GL.glVertex2f(1.3, 2.2)
    GL.glColor3f(0, 1, 0.3); GL.glVertex2f(w - 2.4, 5.1)
    GL.glColor3f(0.9, 0.9, 0.9); GL.glVertex2f(w * 0.37, h - 1.6)
    GL.glEnd()
    GL.glColor3f(1, 1, 1)


@scene(64, 64, tags=("texture", "copytex", "render_to_texture"))
def copy_tex_image(GL, GLU):
    """glCopyTexImage2D: render a triangle, copy a 32x32 region into a texture, redraw it rotated and tiled."""
    ortho(GL, 64, 64)
    _draw_source_picture(GL, 32, 32)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glCopyTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 0, 0, 32, 32, 0)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glPushMatrix()
    GL.glTranslatef(32.2, 32.3, 0.0)
    GL.glRotatef(17.0, 0, 0, 1)
    tex_quad(GL, -27.0, -27.0, 27.0, 27.0, -0.25, -0.25, 1.75, 1.75)
    GL.glPopMatrix()


@scene(64, 64, tags=("texture", "copytex", "render_to_texture", "subimage"))
def copy_tex_subimage(GL, GLU):
    """glCopyTexSubImage2D: framebuffer pieces pasted into a checker texture at offsets, then drawn."""
    ortho(GL, 64, 64)
    make_texture(GL, checker(32, 32, 4, (255, 255, 255, 255), (200, 60, 60, 255)))
    _draw_source_picture(GL, 24, 24)
    # Copy (2..18, 4..16) of the framebuffer to texel (12, 14); and (10..18)^2 to (1, 1).
    GL.glCopyTexSubImage2D(GL.GL_TEXTURE_2D, 0, 12, 14, 2, 4, 16, 12)
    GL.glCopyTexSubImage2D(GL.GL_TEXTURE_2D, 0, 1, 1, 10, 10, 8, 8)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    tex_quad(GL, 0, 0, 64, 64)


@scene(96, 32, tags=("texture", "teximage", "byte"))
def tex_byte_data(GL, GLU):
    """GL_BYTE texel data (negative values clamp to 0) for RGB, RGBA and LUMINANCE textures."""
    _textured_setup(GL, 96, 32, clear=(0.3, 0.0, 0.3, 1.0))
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    yy, xx = np.mgrid[0:8, 0:8]
    r = (xx * 36 - 127).clip(-128, 127)
    g = (yy * 18 + 1).clip(-128, 127)
    b = ((xx + yy) * 17 - 60).clip(-128, 127)
    a = (127 - xx * 9 - yy * 5).clip(-128, 127)
    rgba = np.stack([r, g, b, a], axis=2).astype(np.int8)
    GL.glColor4f(1.0, 1.0, 1.0, 1.0)
    cases = ((GL.GL_RGB, GL.GL_RGB, np.ascontiguousarray(rgba[..., :3])),
             (GL.GL_RGBA, GL.GL_RGBA, rgba),
             (GL.GL_LUMINANCE, GL.GL_LUMINANCE, np.ascontiguousarray(rgba[..., 2])))
    for i, (internal, fmt, data) in enumerate(cases):
        make_texture(GL, data, fmt=fmt, internal=internal, gltype=GL.GL_BYTE)
        tex_quad(GL, 32 * i + 4, 4, 32 * i + 28, 28)


@scene(96, 32, tags=("texture", "teximage", "float", "formats"))
def tex_float_and_legacy_formats(GL, GLU):
    """GL_FLOAT data (out-of-range values clamp), internal formats 3 and 4, and GL_UNSIGNED_SHORT data."""
    _textured_setup(GL, 96, 32)
    yy, xx = np.mgrid[0:8, 0:8].astype(np.float32)
    fl = np.stack([xx / 5.0 - 0.2, yy / 7.0, (xx + yy) / 14.0, 1.0 - xx / 10.0], axis=2).astype(np.float32)
    make_texture(GL, fl, fmt=GL.GL_RGBA, internal=GL.GL_RGBA, gltype=GL.GL_FLOAT)
    tex_quad(GL, 4, 4, 28, 28)
    # Legacy internal format "3" (= three components) with RGB ubyte data.
    make_texture(GL, rgba_pattern(8, 8)[..., :3].copy(), fmt=GL.GL_RGB, internal=3)
    tex_quad(GL, 36, 4, 60, 28)
    us = (np.asarray(rgba_pattern(8, 8), np.uint16) * 257)[..., ::-1].copy()
    make_texture(GL, us, fmt=GL.GL_RGBA, internal=4, gltype=GL.GL_UNSIGNED_SHORT)
    tex_quad(GL, 68, 4, 92, 28)


@scene(64, 32, tags=("texture", "teximage", "pixel_store"))
def tex_pixel_store(GL, GLU):
    """glPixelStorei: default UNPACK_ALIGNMENT 4 with padded 3-byte rows; ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS."""
    _textured_setup(GL, 64, 32)
    # 6x4 RGB rows are 18 bytes: with alignment 4 each row is padded to 20 bytes.
    img = palette_texture(4, 4)[..., :3]
    src = np.zeros((4, 20), np.uint8)
    src[:, :12] = img.reshape(4, 12)
    src[:, 12:18] = 255  # texels 4 and 5 of each row are white
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 8, 4, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, None)
    GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 0, 0, 6, 4, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, src.tobytes())
    GL.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 6, 0, 2, 4, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                       np.full((4, 2, 4), 90, np.uint8).tobytes())
    tex_quad(GL, 0, 0, 32, 32)
    # A 4x4 window out of a 10x7 RGBA picture: ROW_LENGTH 10, SKIP_PIXELS 3, SKIP_ROWS 2.
    big = palette_texture(10, 7)
    big[..., 3] = 255
    GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 10)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_PIXELS, 3)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_ROWS, 2)
    tex2 = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex2)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, big.tobytes())
    GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 0)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_PIXELS, 0)
    GL.glPixelStorei(GL.GL_UNPACK_SKIP_ROWS, 0)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    tex_quad(GL, 32, 0, 64, 32)


@scene(64, 64, tags=("texture", "texture_matrix", "linear"))
def tex_matrix(GL, GLU):
    """The texture matrix (glMatrixMode(GL_TEXTURE)): rotate, scale and translate a repeating texture."""
    _textured_setup(GL, 64, 64)
    make_texture(GL, rgba_pattern(8, 8), filt=GL.GL_LINEAR)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadIdentity()
    GL.glTranslatef(0.53, 0.47, 0.0)
    GL.glRotatef(33.0, 0.0, 0.0, 1.0)
    GL.glScalef(1.7, 1.3, 1.0)
    GL.glTranslatef(-0.5, -0.5, 0.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    tex_quad(GL, 2, 2, 62, 62)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)


@scene(96, 64, tags=("texture", "perspective", "linear", "nearest"))
def tex_perspective(GL, GLU):
    """Perspective-correct texturing: a tilted checker plane, NEAREST (left) and LINEAR (right)."""
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    tex = checker(8, 8, 1, (240, 240, 240, 255), (40, 90, 200, 255))
    tex[0, 0] = (255, 40, 40, 255)
    for i, filt in enumerate((GL.GL_NEAREST, GL.GL_LINEAR)):
        GL.glViewport(48 * i, 0, 48, 64)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GLU.gluPerspective(50.0, 0.75, 0.5, 30.0)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glTranslatef(0.0, -0.2, -3.3)
        GL.glRotatef(-62.0, 1.0, 0.0, 0.0)
        GL.glRotatef(12.0, 0.0, 0.0, 1.0)
        make_texture(GL, tex, filt=filt)
        # Magnification everywhere (8 texels over ~40 pixels): no LOD switch.
        tex_quad(GL, -1.0, -1.6, 1.0, 1.6, 0.0, 0.0, 1.0, 1.0)


@scene(64, 64, tags=("texture", "projective", "linear"))
def tex_projective_q(GL, GLU):
    """glTexCoord4f with q != 1: a projective (keystoned) texture on a screen-aligned quad."""
    _textured_setup(GL, 64, 64)
    make_texture(GL, palette_texture(4, 4), filt=GL.GL_LINEAR, wrap=GL.GL_CLAMP_TO_EDGE)
    GL.glBegin(GL.GL_QUADS)
    # (s, t, 0, q) per corner, each an affine function of the position (so the
    # quad's split does not matter); the sampled coordinate is (s/q, t/q).
    GL.glTexCoord4f(0.0, 0.0, 0.0, 1.0); GL.glVertex2f(3.0, 3.0)
    GL.glTexCoord4f(2.6, 0.0, 0.0, 2.6); GL.glVertex2f(61.0, 3.0)
    GL.glTexCoord4f(2.6, 1.0, 0.0, 2.6); GL.glVertex2f(61.0, 61.0)
    GL.glTexCoord4f(0.0, 1.0, 0.0, 1.0); GL.glVertex2f(3.0, 61.0)
    GL.glEnd()


@scene(64, 64, tags=("texture", "texture_object"))
def tex_objects_rebind(GL, GLU):
    """Several texture objects with their own parameters, rebound between primitives; disabled texturing."""
    _textured_setup(GL, 64, 64)
    t1 = make_texture(GL, checker(4, 4, 1, (255, 200, 0, 255), (0, 0, 0, 255)), filt=GL.GL_NEAREST)
    t2 = make_texture(GL, rgba_pattern(8, 8), filt=GL.GL_LINEAR, wrap=GL.GL_CLAMP_TO_EDGE)
    t1b = GL.glGenTextures(2)  # two names at once
    GL.glBindTexture(GL.GL_TEXTURE_2D, t1b[1])
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 2, 2, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                    bytes([255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255]))
    for k, tex in enumerate((t1, t2, t1b[1], t1)):
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        x0, y0 = 32 * (k % 2) + 3, 32 * (k // 2) + 3
        if k == 3:
            GL.glDisable(GL.GL_TEXTURE_2D)
            GL.glColor3f(0.3, 0.8, 0.5)
        tex_quad(GL, x0, y0, x0 + 26, y0 + 26, -0.3, -0.2, 1.4, 1.3)


def _depth_ramp_texture(GL, filt):
    """An 8 x 8 DEPTH_COMPONENT texture: depth rises along s from 0.1 to 0.9."""
    d = np.tile(np.linspace(0.1, 0.9, 8, dtype=np.float32), (8, 1))
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_DEPTH_COMPONENT24, 8, 8, 0, GL.GL_DEPTH_COMPONENT,
                    GL.GL_FLOAT, d)
    for pname in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, pname, filt)
    for pname in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, pname, GL.GL_CLAMP_TO_EDGE)
    return tex


@scene(128, 96, tags=("texture", "depth_texture", "shadow"))
def depth_texture_compare_funcs(GL, GLU):
    """ARB_shadow: the eight TEXTURE_COMPARE_FUNCs against r rising along t (LINEAR), then the three DEPTH_TEXTURE_MODEs."""
    ortho(GL, 128, 96)
    GL.glClearColor(0.2, 0.15, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _depth_ramp_texture(GL, GL.GL_LINEAR)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_COMPARE_MODE, GL.GL_COMPARE_R_TO_TEXTURE)
    funcs = (GL.GL_NEVER, GL.GL_LESS, GL.GL_EQUAL, GL.GL_LEQUAL, GL.GL_GREATER, GL.GL_NOTEQUAL,
             GL.GL_GEQUAL, GL.GL_ALWAYS)
    GL.glColor3f(1.0, 0.8, 0.4)
    for i, func in enumerate(funcs):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_COMPARE_FUNC, func)
        x0, y0 = 32 * (i % 4) + 2, 34 + 32 * (i // 4)
        GL.glBegin(GL.GL_QUADS)
        for s, t, x, y in ((0, 0, x0, y0), (1, 0, x0 + 28, y0), (1, 1, x0 + 28, y0 + 28),
                           (0, 1, x0, y0 + 28)):
            GL.glTexCoord3f(s, t, 0.05 + 0.9 * t)     # r: the value compared
            GL.glVertex2f(x, y)
        GL.glEnd()
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_COMPARE_MODE, GL.GL_NONE)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    for i, mode in enumerate((GL.GL_LUMINANCE, GL.GL_INTENSITY, GL.GL_ALPHA)):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_DEPTH_TEXTURE_MODE, mode)
        x0 = 2 + 42 * i
        GL.glBegin(GL.GL_QUADS)
        for s, t, x, y in ((0, 0, x0, 2), (1, 0, x0 + 38, 2), (1, 1, x0 + 38, 30), (0, 1, x0, 30)):
            GL.glTexCoord2f(s, t)
            GL.glVertex2f(x, y)
        GL.glEnd()
    GL.glDisable(GL.GL_BLEND)
    GL.glDisable(GL.GL_TEXTURE_2D)


def _shadow_scene_geometry(GL, GLU):
    q = GLU.gluNewQuadric()
    GL.glColor3f(0.8, 0.8, 0.7)
    GL.glBegin(GL.GL_QUADS)                    # the ground
    GL.glNormal3f(0, 1, 0)
    for x, z in ((-3, -3), (-3, 3), (3, 3), (3, -3)):
        GL.glVertex3f(x, 0, z)
    GL.glEnd()
    GL.glColor3f(0.9, 0.3, 0.2)
    GL.glPushMatrix()
    GL.glTranslatef(0.0, 1.0, 0.0)
    GLU.gluSphere(q, 0.8, 24, 16)
    GL.glPopMatrix()
    GL.glColor3f(0.2, 0.5, 0.9)
    GL.glPushMatrix()
    GL.glTranslatef(1.6, 0.5, 1.0)
    GL.glScalef(0.5, 1.0, 0.5)
    GLU.gluCylinder(q, 0.8, 0.8, 1.0, 16, 2)
    GL.glPopMatrix()


@scene(96, 96, tags=("texture", "depth_texture", "shadow", "texgen", "polygon_offset"))
def shadow_map_two_pass(GL, GLU):
    """The classic two-pass shadow map: depth from the light (polygon offset), glCopyTexImage2D(DEPTH_COMPONENT), EYE_LINEAR texgen with bias x light projection x light view, LEQUAL compare."""
    GL.glEnable(GL.GL_DEPTH_TEST)
    # Pass 1: depth from the light into a 64 x 64 corner, copied to a depth texture.
    GL.glViewport(0, 0, 64, 64)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(60.0, 1.0, 2.0, 12.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(2.5, 6.0, 1.5, 0, 0, 0, 0, 1, 0)
    GL.glEnable(GL.GL_POLYGON_OFFSET_FILL)
    GL.glPolygonOffset(2.0, 4.0)
    _shadow_scene_geometry(GL, GLU)
    GL.glDisable(GL.GL_POLYGON_OFFSET_FILL)
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glCopyTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_DEPTH_COMPONENT, 0, 0, 64, 64, 0)
    for pname in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, pname, GL.GL_NEAREST)
    for pname in (GL.GL_TEXTURE_WRAP_S, GL.GL_TEXTURE_WRAP_T):
        GL.glTexParameteri(GL.GL_TEXTURE_2D, pname, GL.GL_CLAMP_TO_EDGE)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_COMPARE_MODE, GL.GL_COMPARE_R_TO_TEXTURE)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_COMPARE_FUNC, GL.GL_LEQUAL)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_DEPTH_TEXTURE_MODE, GL.GL_LUMINANCE)
    # Pass 2: the scene from the eye, the shadow test modulating the colour.
    GL.glViewport(0, 0, 96, 96)
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45.0, 1.0, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.0, 4.0, 7.0, 0, 0.5, 0, 0, 1, 0)
    # Eye planes given under the camera's view: the coordinates are world positions.
    for coord, cap, plane in ((GL.GL_S, GL.GL_TEXTURE_GEN_S, (1, 0, 0, 0)),
                              (GL.GL_T, GL.GL_TEXTURE_GEN_T, (0, 1, 0, 0)),
                              (GL.GL_R, GL.GL_TEXTURE_GEN_R, (0, 0, 1, 0)),
                              (GL.GL_Q, GL.GL_TEXTURE_GEN_Q, (0, 0, 0, 1))):
        GL.glTexGeni(coord, GL.GL_TEXTURE_GEN_MODE, GL.GL_EYE_LINEAR)
        GL.glTexGenfv(coord, GL.GL_EYE_PLANE, plane)
        GL.glEnable(cap)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadIdentity()
    GL.glTranslatef(0.5, 0.5, 0.5)
    GL.glScalef(0.5, 0.5, 0.5)
    GLU.gluPerspective(60.0, 1.0, 2.0, 12.0)
    GLU.gluLookAt(2.5, 6.0, 1.5, 0, 0, 0, 0, 1, 0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    _shadow_scene_geometry(GL, GLU)
    GL.glDisable(GL.GL_TEXTURE_2D)
    for cap in (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R, GL.GL_TEXTURE_GEN_Q):
        GL.glDisable(cap)
    GL.glMatrixMode(GL.GL_TEXTURE)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)


# EXT_texture_compression_s3tc's formats (in PyOpenGL's OpenGL.GL.EXT namespace only).
DXT1_RGB, DXT1_RGBA, DXT3, DXT5 = 0x83F0, 0x83F1, 0x83F2, 0x83F3


def _s3tc_blocks(rng, n, block_bytes, ordered=None):
    """n random S3TC blocks; ``ordered`` forces c0 > c1 (True) or c0 <= c1 (False)."""
    blocks = rng.integers(0, 256, size=(n, block_bytes), dtype=np.uint8)
    if ordered is not None:
        c = blocks[:, block_bytes - 8:]
        c0 = c[:, 0].astype(int) | (c[:, 1].astype(int) << 8)
        c1 = c[:, 2].astype(int) | (c[:, 3].astype(int) << 8)
        swap = (c0 <= c1) if ordered else (c0 > c1)
        c[swap, 0:2], c[swap, 2:4] = c[swap, 2:4].copy(), c[swap, 0:2].copy()
    return blocks


@scene(96, 64, tags=("texture", "compressed", "s3tc", "subimage", "blend"))
def compressed_s3tc_textures(GL, GLU):
    """S3TC textures through glCompressedTexImage2D: DXT1 (both colour modes, RGB and punch-through RGBA), DXT3 and DXT5 blocks, a mipmap level, a block replaced by glCompressedTexSubImage2D, sampled NEAREST and LINEAR and blended."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.2, 0.25, 0.3, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    rng = np.random.default_rng(7)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    cases = [
        (DXT1_RGB, 8, True), (DXT1_RGB, 8, False), (DXT1_RGBA, 8, False), (DXT3, 16, None),
        (DXT5, 16, None), (DXT5, 16, True),
    ]
    for i, (fmt, nbytes, ordered) in enumerate(cases):
        GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
        blocks = _s3tc_blocks(rng, 16, nbytes, ordered)           # 16 x 16 texels
        GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, 0, fmt, 16, 16, 0, blocks)
        nearest = i % 2 == 0
        filt = GL.GL_NEAREST if nearest else GL.GL_LINEAR
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, filt)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, filt)
        x0, y0 = 2 + 31 * (i % 3), 34 - 32 * (i // 3)
        tex_quad(GL, x0 + 0.3, y0 + 0.2, x0 + 28.3, y0 + 28.2)
    # A mipmapped DXT5 texture (levels 16, 8, 4, 2, 1) with one block replaced, minified.
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    size = 16
    for level in range(5):
        nb = max(size // 4, 1) ** 2
        blocks = _s3tc_blocks(rng, nb, 16)
        GL.glCompressedTexImage2D(GL.GL_TEXTURE_2D, level, DXT5,
                                  size, size, 0, blocks)
        size //= 2
    one = _s3tc_blocks(rng, 1, 16)
    GL.glCompressedTexSubImage2D(GL.GL_TEXTURE_2D, 0, 4, 8, 4, 4,
                                 DXT5, one)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST_MIPMAP_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    tex_quad(GL, 88.3, 2.2, 94.3, 8.2)
    tex_quad(GL, 88.3, 12.2, 94.3 + 1.5, 30.2)
    GL.glDisable(GL.GL_TEXTURE_2D)
