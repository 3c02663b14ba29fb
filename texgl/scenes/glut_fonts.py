"""GLUT bitmap fonts: freeglut's seven fonts drawn with glutBitmapString/glutBitmapCharacter.

Tagged ``"glut"``: on Mesa the text comes from freeglut itself (its glBitmap
calls, spec 3.7), on texgl from :mod:`texgl.glut.fonts`.  Raster positions
are set with glRasterPos2f at non-integer pixel coordinates (kept well away
from integers: the bitmap's corner is floor(x_r - x_orig), and Mesa adds a
small epsilon there).  The caller's unpack store is set to values freeglut
must override (LSB first, alignment 8) and is used afterwards by a glBitmap
of the scene's own, so a pixel store left changed by the font calls shows.
"""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import glut_for

TAGS = ("glut", "pixels")

_FONTS = ("GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10",
          "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10", "GLUT_BITMAP_HELVETICA_12",
          "GLUT_BITMAP_HELVETICA_18")

_COLORS = ((1.0, 0.9, 0.3), (0.4, 1.0, 0.5), (0.5, 0.8, 1.0), (1.0, 0.5, 0.8),
           (0.9, 0.9, 0.9), (1.0, 0.6, 0.3), (0.7, 0.6, 1.0))

# An arrow, 8 x 8, bottom row first, *least* significant bit first, rows padded to
# 8 bytes (the caller's store: UNPACK_LSB_FIRST, UNPACK_ALIGNMENT 8).
_ARROW_LSB = np.zeros((8, 8), np.uint8)
_ARROW_LSB[:, 0] = [0x01, 0x03, 0x18, 0x18, 0xFF, 0x7E, 0x3C, 0x18]


def _pixel_ortho(GL, w, h):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, w, 0, h, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


@scene(width=224, height=256, tags=TAGS)
def glut_bitmap_fonts(GL, GLU):
    """Each of the 7 GLUT bitmap fonts at a fractional raster position: a two-line
    glutBitmapString (newline handling), then characters by glutBitmapCharacter (int
    codes, Latin-1 accents) after a colour change; then a glBitmap using the caller's
    LSB-first unpack store, which the font calls must have restored."""
    G = glut_for(GL)
    GL.glClearColor(0.08, 0.08, 0.12, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _pixel_ortho(GL, 224, 256)
    GL.glPixelStorei(GL.GL_UNPACK_LSB_FIRST, GL.GL_TRUE)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 8)
    y, prev = 256.0, 0
    for i, name in enumerate(_FONTS):
        font = getattr(G, name)
        h = G.glutBitmapHeight(font)
        y -= prev + h          # two lines per font, each one font height apart
        prev = h
        x = 2.3 + 1.17 * i
        GL.glColor3f(*_COLORS[i])
        GL.glRasterPos2f(x, y + 0.27)
        G.glutBitmapString(font, b"Ag{|}~ 9!\nqW#")
        GL.glColor3f(*_COLORS[(i + 3) % 7])
        GL.glRasterPos2f(118.6 + 0.21 * i, y + 0.61)
        for c in b"Kx@$":
            G.glutBitmapCharacter(font, c)
        for c in (0xC9, 0xE7, 0xFC, 0xDF):
            G.glutBitmapCharacter(font, c)
    GL.glColor3f(1.0, 0.2, 0.2)
    GL.glRasterPos2f(210.4, 4.3)
    GL.glBitmap(8, 8, 0.0, 0.0, 0.0, 0.0, _ARROW_LSB)
    GL.glPixelStorei(GL.GL_UNPACK_LSB_FIRST, GL.GL_FALSE)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)


def _c_string(text: bytes):
    """A pointer to a NUL-terminated unsigned char string: what PyOpenGL's
    glutStrokeLength takes (its glutStrokeString takes bytes; texgl's take both)."""
    import ctypes
    buf = (ctypes.c_ubyte * (len(text) + 1))(*text, 0)
    _KEEP.append(buf)
    return ctypes.cast(buf, ctypes.POINTER(ctypes.c_ubyte))


_KEEP = []


@scene(width=192, height=128, tags=("glut", "line"))
def glut_stroke_fonts(GL, GLU):
    """freeglut's two stroke fonts: glutStrokeString with a newline (Roman, scaled and rotated), glutStrokeCharacter (Mono Roman), widths and lengths used to centre a line."""
    G = glut_for(GL)
    GL.glClearColor(0.08, 0.08, 0.12, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _pixel_ortho(GL, 192, 128)
    roman, mono = G.GLUT_STROKE_ROMAN, G.GLUT_STROKE_MONO_ROMAN
    GL.glColor3f(1.0, 0.9, 0.3)
    GL.glPushMatrix()
    GL.glTranslatef(4.3, 96.4, 0.0)
    GL.glScalef(0.16, 0.16, 1.0)
    G.glutStrokeString(roman, b"Stroke fonts\nAbg 0123")
    GL.glPopMatrix()
    GL.glColor3f(0.5, 0.9, 1.0)
    GL.glPushMatrix()
    GL.glTranslatef(6.2, 20.7, 0.0)
    GL.glRotatef(12.0, 0.0, 0.0, 1.0)
    GL.glScalef(0.14, 0.2, 1.0)
    for c in b"Mono{}":
        G.glutStrokeCharacter(mono, c)
    GL.glPopMatrix()
    # Centred with glutStrokeLength; a bar as wide as glutStrokeWidth('W') under it.
    text = b"centred"
    scale = 0.12
    width = G.glutStrokeLength(roman, _c_string(text)) * scale
    GL.glColor3f(1.0, 0.5, 0.8)
    GL.glPushMatrix()
    GL.glTranslatef(144.0 - width / 2, 40.3, 0.0)
    GL.glScalef(scale, scale, 1.0)
    G.glutStrokeString(roman, text)
    GL.glPopMatrix()
    GL.glRectf(144.0 - width / 2, 34.0, 144.0 - width / 2 + G.glutStrokeWidth(roman, ord("W")) * scale,
               36.0)
