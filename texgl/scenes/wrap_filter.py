"""Wrap modes x filters, the border colour, magnification and minification.

The wrap scenes map a 4x4 palette texture (one colour per texel) onto the whole
window with s in [-1.25, 2.25] and t in [-0.85, 1.9]: with 64 pixels no pixel
centre lands on a texel edge (NEAREST) or texel centre line (LINEAR), so the
result has no ties, which Mesa's drivers break differently.
"""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import checker, make_texture, ortho, palette_texture, rgba_pattern, tex_quad

BORDER = (0.5, 0.5, 0.5, 0.5)


def _wrap_scene(GL, wrap, filt):
    """Whole-window quad, coordinates outside [0, 1], one wrap mode on both axes."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    make_texture(GL, palette_texture(4, 4), filt=filt, wrap=wrap)
    GL.glTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, BORDER)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    tex_quad(GL, 0, 0, 64, 64, -1.25, -0.85, 2.25, 1.9)


@scene(64, 64, tags=("texture", "wrap", "nearest"))
def wrap_repeat_nearest(GL, GLU):
    """GL_REPEAT with GL_NEAREST: the 4x4 palette tiles 3.5 x 2.75 times."""
    _wrap_scene(GL, GL.GL_REPEAT, GL.GL_NEAREST)


@scene(64, 64, tags=("texture", "wrap", "linear"))
def wrap_repeat_linear(GL, GLU):
    """GL_REPEAT with GL_LINEAR: bilinear blends wrap around the texture edges."""
    _wrap_scene(GL, GL.GL_REPEAT, GL.GL_LINEAR)


@scene(64, 64, tags=("texture", "wrap", "nearest"))
def wrap_clamp_nearest(GL, GLU):
    """GL_CLAMP with GL_NEAREST: edge texels smear outward, no border."""
    _wrap_scene(GL, GL.GL_CLAMP, GL.GL_NEAREST)


@scene(64, 64, tags=("texture", "wrap", "linear", "border"))
def wrap_clamp_linear(GL, GLU):
    """GL_CLAMP with GL_LINEAR: half border colour outside [0, 1], 3/4 at corners."""
    _wrap_scene(GL, GL.GL_CLAMP, GL.GL_LINEAR)


@scene(64, 64, tags=("texture", "wrap", "nearest"))
def wrap_clamp_to_edge_nearest(GL, GLU):
    """GL_CLAMP_TO_EDGE with GL_NEAREST: edge texels smear outward."""
    _wrap_scene(GL, GL.GL_CLAMP_TO_EDGE, GL.GL_NEAREST)


@scene(64, 64, tags=("texture", "wrap", "linear"))
def wrap_clamp_to_edge_linear(GL, GLU):
    """GL_CLAMP_TO_EDGE with GL_LINEAR: never samples the border colour."""
    _wrap_scene(GL, GL.GL_CLAMP_TO_EDGE, GL.GL_LINEAR)


@scene(64, 64, tags=("texture", "wrap", "nearest", "border"))
def wrap_clamp_to_border_nearest(GL, GLU):
    """GL_CLAMP_TO_BORDER with GL_NEAREST: grey half-alpha border outside the texture."""
    _wrap_scene(GL, GL.GL_CLAMP_TO_BORDER, GL.GL_NEAREST)


@scene(64, 64, tags=("texture", "wrap", "linear", "border"))
def wrap_clamp_to_border_linear(GL, GLU):
    """GL_CLAMP_TO_BORDER with GL_LINEAR: texels fade into the border colour."""
    _wrap_scene(GL, GL.GL_CLAMP_TO_BORDER, GL.GL_LINEAR)


@scene(64, 64, tags=("texture", "wrap", "nearest"))
def wrap_mirrored_repeat_nearest(GL, GLU):
    """GL_MIRRORED_REPEAT with GL_NEAREST: every other tile is flipped."""
    _wrap_scene(GL, GL.GL_MIRRORED_REPEAT, GL.GL_NEAREST)


@scene(64, 64, tags=("texture", "wrap", "linear"))
def wrap_mirrored_repeat_linear(GL, GLU):
    """GL_MIRRORED_REPEAT with GL_LINEAR: mirrored tiles, bilinear across the seams."""
    _wrap_scene(GL, GL.GL_MIRRORED_REPEAT, GL.GL_LINEAR)


@scene(96, 64, tags=("texture", "wrap", "border", "linear"))
def wrap_mixed_axes(GL, GLU):
    """Different wrap per axis (S/T) and three border colours, incl. out-of-range ones."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    cases = (
        (GL.GL_CLAMP_TO_BORDER, GL.GL_REPEAT, GL.GL_NEAREST, (1.0, 0.0, 1.0, 1.0)),
        (GL.GL_MIRRORED_REPEAT, GL.GL_CLAMP_TO_BORDER, GL.GL_LINEAR, (0.0, 1.0, 0.2, 0.6)),
        # Border colour components outside [0, 1] are clamped (spec 3.8.4).
        (GL.GL_CLAMP, GL.GL_CLAMP_TO_EDGE, GL.GL_LINEAR, (1.7, -0.5, 0.25, 2.0)),
    )
    for i, (ws, wt, filt, border) in enumerate(cases):
        make_texture(GL, palette_texture(4, 4), filt=filt)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, ws)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, wt)
        GL.glTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, border)
        x0 = 32 * i
        tex_quad(GL, x0 + 1, 2, x0 + 31, 62, -0.65, -0.8, 1.7, 1.85)


@scene(128, 64, tags=("texture", "magnify", "nearest", "linear"))
def mag_rotated(GL, GLU):
    """Rotated magnification of an 8x8 texture: GL_NEAREST left, GL_LINEAR right."""
    ortho(GL, 128, 64)
    GL.glClearColor(0.15, 0.15, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    pattern = rgba_pattern(8, 8)
    pattern[..., 3] = 255
    for i, filt in enumerate((GL.GL_NEAREST, GL.GL_LINEAR)):
        make_texture(GL, pattern, filt=filt, wrap=GL.GL_CLAMP_TO_EDGE)
        GL.glPushMatrix()
        GL.glTranslatef(32.0 + 64 * i + 0.3, 32.2, 0.0)
        GL.glRotatef(27.0, 0.0, 0.0, 1.0)
        tex_quad(GL, -21.5, -21.5, 21.5, 21.5)
        GL.glPopMatrix()


@scene(96, 48, tags=("texture", "minify", "nearest", "linear"))
def minify_nearest_linear(GL, GLU):
    """Minification without mipmaps: a 64x64 checker on 41-pixel quads, NEAREST then LINEAR."""
    ortho(GL, 96, 48)
    GL.glClearColor(0.2, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    tex = checker(64, 64, 3, (250, 240, 40, 255), (20, 60, 200, 255))
    for i, filt in enumerate((GL.GL_NEAREST, GL.GL_LINEAR)):
        make_texture(GL, tex, filt=filt)
        x0 = 3.3 + 48 * i
        tex_quad(GL, x0, 3.7, x0 + 41.0, 44.7, 0.0, 0.0, 1.0, 1.0)


@scene(64, 64, tags=("texture", "perspective", "minify", "magnify", "lod"))
def filter_min_mag_switch(GL, GLU):
    """Perspective floor with MAG_FILTER LINEAR and MIN_FILTER NEAREST: the switch at lambda 0."""
    GL.glClearColor(0.3, 0.5, 0.8, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50.0, 1.0, 0.5, 50.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.3, 1.1, 2.2, 0.1, 0.0, -3.0, 0.0, 1.0, 0.0)
    tex = checker(16, 16, 2, (255, 255, 255, 255), (200, 30, 30, 255))
    tex[0:2, :] = (30, 200, 30, 255)  # a green stripe, to see the t direction
    make_texture(GL, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glBegin(GL.GL_QUADS)
    GL.glTexCoord2f(0.0, 0.0); GL.glVertex3f(-2.0, 0.0, 1.5)
    GL.glTexCoord2f(2.0, 0.0); GL.glVertex3f(2.0, 0.0, 1.5)
    GL.glTexCoord2f(2.0, 5.0); GL.glVertex3f(2.0, 0.0, -12.0)
    GL.glTexCoord2f(0.0, 5.0); GL.glVertex3f(-2.0, 0.0, -12.0)
    GL.glEnd()
