"""GLUT bitmap fonts: freeglut 3.x's seven fonts, drawn with glBitmap as fg_font.c does.

Each character is one ``glBitmap(width, font height, xorig, yorig, width, 0,
rows)`` (spec 3.7) with the unpack pixel store forced to freeglut's values
(no byte swap, MSB first, row length 0, no skips, alignment 1) inside
glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT) / glPopClientAttrib, so the
caller's GL_UNPACK_* settings neither matter nor change.  glutBitmapString
handles ``'\\n'`` as freeglut does: a zero-sized glBitmap moving the raster
position back by the line's advance and down by the font height.  The glyph
data is freeglut's (:mod:`texgl.glut.font_data`).

Font identifiers are :class:`BitmapFont` objects (PyOpenGL's are opaque
too); the integers freeglut's Windows headers use (2 = GLUT_BITMAP_9_BY_15,
..., 8 = GLUT_BITMAP_HELVETICA_18) are accepted as well.  Anything else gets
freeglut's warning on stderr ("bitmap font 0x... not found") and the call
does nothing (or returns 0).

Deliberate deviation (as for the shapes): these work on any current texgl
context, glutInit or not (freeglut exits when glutInit was not called).
"""

from __future__ import annotations

import ctypes
import sys

from . import font_data
from . import geometry as _geometry

__all__ = ["BitmapFont", "FONTS", "CONSTANTS", "glutBitmapCharacter", "glutBitmapString",
           "glutBitmapWidth", "glutBitmapLength", "glutBitmapHeight"]


class BitmapFont:
    """One of freeglut's bitmap fonts: its metrics and glyphs.

    Attributes
    ----------
    name : str
        The GLUT identifier, e.g. ``"GLUT_BITMAP_HELVETICA_18"``.
    xlfd : str
        The X font the glyphs were taken from.
    height, xorig, yorig
        freeglut's SFG_Font Height (every glyph's bitmap height, also the
        line step of glutBitmapString) and the glBitmap origin.
    glyphs : tuple of bytes
        256 entries: the width byte then ``height`` rows of ceil(width / 8)
        bytes, bottom row first.
    handle : int
        freeglut's Windows font value (printed in the not-found warning).
    """

    __slots__ = ("name", "xlfd", "height", "xorig", "yorig", "glyphs", "handle")

    def __init__(self, name, xlfd, height, xorig, yorig, glyphs, handle):
        self.name, self.xlfd, self.height = name, xlfd, int(height)
        self.xorig, self.yorig = float(xorig), float(yorig)
        self.glyphs, self.handle = glyphs, int(handle)

    def __repr__(self):
        return f"<texgl GLUT font {self.name}>"

    def width(self, c: int) -> int:
        """Advance (and bitmap width) of character code ``c`` (0..255)."""
        return self.glyphs[c][0]


# freeglut_std.h's values for Windows builds (X11 builds use symbol addresses).
_HANDLES = {"GLUT_BITMAP_9_BY_15": 2, "GLUT_BITMAP_8_BY_13": 3,
            "GLUT_BITMAP_TIMES_ROMAN_10": 4, "GLUT_BITMAP_TIMES_ROMAN_24": 5,
            "GLUT_BITMAP_HELVETICA_10": 6, "GLUT_BITMAP_HELVETICA_12": 7,
            "GLUT_BITMAP_HELVETICA_18": 8}


def _build():
    fonts = {}
    for name, (xlfd, height, xo, yo, index, glyphs) in font_data.FONTS.items():
        fonts[name] = BitmapFont(name, xlfd, height, xo, yo,
                                 tuple(glyphs[i] for i in index), _HANDLES[name])
    return fonts


#: The seven fonts by GLUT name.
FONTS: dict[str, BitmapFont] = _build()
_BY_HANDLE = {f.handle: f for f in FONTS.values()}

#: What texgl.GLUT exports: the seven font identifiers.
CONSTANTS = dict(FONTS)


def _warning(message: str) -> None:
    # freeglut's fgWarning: "freeglut (<program>): <message>" on stderr.
    print(f"freeglut ({_geometry.PROGRAM_NAME}): {message}", file=sys.stderr)


def _font(font, op: str) -> BitmapFont | None:
    """freeglut's fghFontByID, with its warning for anything that is not a bitmap font."""
    if isinstance(font, BitmapFont):
        return font
    try:
        key = int(font)
    except (TypeError, ValueError):
        key = None
    got = _BY_HANDLE.get(key) if key is not None and not isinstance(font, bool) else None
    if got is None:
        shown = key if key is not None else id(font)
        _warning(f"{op}: bitmap font 0x{shown & 0xFFFFFFFF:08x} not found. "
                 "Make sure you're not passing a stroke font.")
    return got


def _code(character, op: str) -> int:
    """A character as freeglut's int: an int, or a 1-character str/bytes (its code)."""
    if isinstance(character, (bytes, bytearray)):
        if len(character) != 1:
            raise TypeError(f"{op} expects one character, got {character!r}")
        return character[0]
    if isinstance(character, str):
        if len(character) != 1:
            raise TypeError(f"{op} expects one character, got {character!r}")
        return ord(character)
    try:
        return int(character)
    except (TypeError, ValueError):
        raise TypeError(f"{op} expects a character code, got {character!r}") from None


def _bytes(string, op: str) -> bytes:
    """The C string freeglut would see: bytes up to the first NUL (str as Latin-1)."""
    if string is None:
        return b""
    if isinstance(string, str):
        try:
            data = string.encode("latin-1")
        except UnicodeEncodeError:
            raise ValueError(f"{op}: GLUT bitmap fonts cover Latin-1 only, got {string!r}") \
                from None
    elif isinstance(string, (bytes, bytearray, memoryview)):
        data = bytes(string)
    elif isinstance(string, (ctypes._Pointer, ctypes.c_char_p, ctypes.c_void_p)):
        # PyOpenGL's form: a pointer to a NUL-terminated unsigned char string.
        data = ctypes.string_at(string) if string else b""
    else:
        try:
            data = bytes(int(c) & 0xFF for c in string)
        except (TypeError, ValueError):
            raise TypeError(f"{op} expects a string, got {string!r}") from None
    return data.split(b"\0", 1)[0]


def _gl():
    from .. import GL
    return GL


class _FreeglutUnpack:
    """freeglut's pixel-store bracket around its glBitmap calls (fg_font.c)."""

    def __init__(self, GL):
        self.GL = GL

    def __enter__(self):
        GL = self.GL
        GL.glPushClientAttrib(GL.GL_CLIENT_PIXEL_STORE_BIT)
        GL.glPixelStorei(GL.GL_UNPACK_SWAP_BYTES, GL.GL_FALSE)
        GL.glPixelStorei(GL.GL_UNPACK_LSB_FIRST, GL.GL_FALSE)
        GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 0)
        GL.glPixelStorei(GL.GL_UNPACK_SKIP_ROWS, 0)
        GL.glPixelStorei(GL.GL_UNPACK_SKIP_PIXELS, 0)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        return GL

    def __exit__(self, *exc):
        self.GL.glPopClientAttrib()
        return False


def _draw_glyph(GL, f: BitmapFont, c: int) -> None:
    g = f.glyphs[c]
    GL.glBitmap(g[0], f.height, f.xorig, f.yorig, float(g[0]), 0.0, g[1:])


def glutBitmapCharacter(font, character) -> None:
    """Draw one character at the raster position and advance it by the character's width.

    Parameters
    ----------
    font : BitmapFont
        One of the seven GLUT_BITMAP_* identifiers.
    character : int or str
        Character code 1..255 (Latin-1), or a 1-character string; other codes
        are ignored, as freeglut does.
    """
    op = "glutBitmapCharacter"
    f = _font(font, op)
    if f is None:
        return
    c = _code(character, op)
    if not 1 <= c < 256:
        return
    with _FreeglutUnpack(_gl()) as GL:
        _draw_glyph(GL, f, c)


def glutBitmapString(font, string) -> None:
    """Draw a string; ``'\\n'`` returns to the line's start and moves down one font height.

    Parameters
    ----------
    font : BitmapFont
    string : bytes or str
        Drawn up to its first NUL; str is taken as Latin-1.
    """
    op = "glutBitmapString"
    f = _font(font, op)
    if f is None:
        return
    data = _bytes(string, op)
    if not data:
        return
    with _FreeglutUnpack(_gl()) as GL:
        x = 0.0
        for c in data:
            if c == 0x0A:
                # fg_font.c: glBitmap(0, 0, 0, 0, -x, -Height, NULL).
                GL.glBitmap(0, 0, 0.0, 0.0, -x, -float(f.height), None)
                x = 0.0
            else:
                _draw_glyph(GL, f, c)
                x += float(f.glyphs[c][0])


def glutBitmapWidth(font, character) -> int:
    """Advance in pixels of ``character`` (0 for codes outside 1..255 or an unknown font)."""
    op = "glutBitmapWidth"
    c = _code(character, op)
    if not 0 < c < 256:
        return 0
    f = _font(font, op)
    return 0 if f is None else f.width(c)


def glutBitmapLength(font, string) -> int:
    """Width in pixels of the longest line of ``string`` (lines split at ``'\\n'``)."""
    op = "glutBitmapLength"
    f = _font(font, op)
    if f is None:
        return 0
    return max((sum(f.width(c) for c in line) for line in _bytes(string, op).split(b"\n")),
               default=0)


def glutBitmapHeight(font) -> int:
    """freeglut's font Height: the glyphs' bitmap height and glutBitmapString's line step."""
    f = _font(font, "glutBitmapHeight")
    return 0 if f is None else f.height
