"""GLUT stroke fonts: freeglut's Roman and Mono Roman, drawn as fg_font.c draws them.

A character is one GL_LINE_STRIP per stroke (glBegin / glVertex2f / glEnd, in
the font's units: capitals about 100 high, the font height 152.381), then
``glTranslatef(advance, 0, 0)``; glutStrokeString handles ``'\\n'`` with
``glTranslatef(-line advance, -height, 0)``.  Being GL calls, they go into
display lists and through every transform like any geometry.  The glyph data
is freeglut's (:mod:`texgl.glut.stroke_data`).

Font identifiers are :class:`StrokeFont` objects; freeglut's Windows values
0 (GLUT_STROKE_ROMAN) and 1 (GLUT_STROKE_MONO_ROMAN) are accepted too.
Anything else gets freeglut's warning on stderr ("stroke font 0x... not
found") and the call does nothing (or returns 0).
"""

from __future__ import annotations

from . import stroke_data
from .fonts import _bytes, _code, _gl, _warning

__all__ = ["StrokeFont", "FONTS", "CONSTANTS", "glutStrokeCharacter", "glutStrokeString",
           "glutStrokeWidth", "glutStrokeWidthf", "glutStrokeLength", "glutStrokeLengthf",
           "glutStrokeHeight"]


class StrokeFont:
    """One of freeglut's stroke fonts.

    Attributes
    ----------
    name : str
        ``"GLUT_STROKE_ROMAN"`` or ``"GLUT_STROKE_MONO_ROMAN"``.
    height : float
        freeglut's font Height (glutStrokeHeight; glutStrokeString's line step).
    chars : tuple
        128 entries: None, or ``(advance, strips)`` with each strip the flat
        ``(x0, y0, x1, y1, ...)`` of one line strip.
    handle : int
        freeglut's Windows font value.
    """

    __slots__ = ("name", "height", "chars", "handle")

    def __init__(self, name, height, chars, handle):
        self.name, self.height, self.chars, self.handle = name, float(height), chars, handle

    def __repr__(self):
        return f"<texgl GLUT font {self.name}>"

    def glyph(self, c: int):
        return self.chars[c] if 0 <= c < len(self.chars) else None


_HANDLES = {"GLUT_STROKE_ROMAN": 0, "GLUT_STROKE_MONO_ROMAN": 1}

#: The two fonts by GLUT name.
FONTS = {name: StrokeFont(name, h, chars, _HANDLES[name])
         for name, (h, chars) in stroke_data.FONTS.items()}
_BY_HANDLE = {f.handle: f for f in FONTS.values()}

#: What texgl.GLUT exports: the two font identifiers.
CONSTANTS = dict(FONTS)


def _font(font, op: str) -> StrokeFont | None:
    if isinstance(font, StrokeFont):
        return font
    try:
        key = None if isinstance(font, bool) else int(font)
    except (TypeError, ValueError):
        key = None
    got = _BY_HANDLE.get(key) if key is not None else None
    if got is None:
        shown = key if key is not None else id(font)
        _warning(f"{op}: stroke font 0x{shown & 0xFFFFFFFF:08x} not found. "
                 "Make sure you're not passing a bitmap font.")
    return got


def _draw(GL, strips) -> None:
    for xy in strips:
        GL.glBegin(GL.GL_LINE_STRIP)
        for i in range(0, len(xy), 2):
            GL.glVertex2f(xy[i], xy[i + 1])
        GL.glEnd()


def glutStrokeCharacter(font, character) -> None:
    """Draw one character at the origin and translate by its advance (codes 0..127)."""
    op = "glutStrokeCharacter"
    f = _font(font, op)
    if f is None:
        return
    g = f.glyph(_code(character, op))
    if g is None:
        return
    GL = _gl()
    _draw(GL, g[1])
    GL.glTranslatef(g[0], 0.0, 0.0)


def glutStrokeString(font, string) -> None:
    """Draw a string; ``'\\n'`` goes back to the line's start and down one font height."""
    op = "glutStrokeString"
    f = _font(font, op)
    if f is None:
        return
    data = _bytes(string, op)
    if not data:
        return
    GL = _gl()
    length = 0.0
    for c in data:
        if c >= len(f.chars):
            continue
        if c == 0x0A:
            GL.glTranslatef(-length, -f.height, 0.0)
            length = 0.0
            continue
        g = f.chars[c]
        if g is not None:
            _draw(GL, g[1])
            length += g[0]
            GL.glTranslatef(g[0], 0.0, 0.0)


def glutStrokeWidthf(font, character) -> float:
    """The advance of ``character`` in font units (0 for a code without a glyph)."""
    op = "glutStrokeWidth"
    f = _font(font, op)
    if f is None:
        return 0.0
    g = f.glyph(_code(character, op))
    return 0.0 if g is None else float(g[0])


def glutStrokeWidth(font, character) -> int:
    """:func:`glutStrokeWidthf` rounded as freeglut does: (int)(width + 0.5)."""
    return int(glutStrokeWidthf(font, character) + 0.5)


def glutStrokeLengthf(font, string) -> float:
    """The advance of the longest line of ``string``, in font units."""
    op = "glutStrokeLength"
    f = _font(font, op)
    if f is None:
        return 0.0
    longest = line = 0.0
    for c in _bytes(string, op):
        if c >= len(f.chars):
            continue
        if c == 0x0A:
            longest = max(longest, line)
            line = 0.0
        elif f.chars[c] is not None:
            line += f.chars[c][0]
    return float(max(longest, line))


def glutStrokeLength(font, string) -> int:
    """:func:`glutStrokeLengthf` rounded as freeglut does."""
    return int(glutStrokeLengthf(font, string) + 0.5)


def glutStrokeHeight(font) -> float:
    """The font's height in font units (152.381 for both fonts)."""
    f = _font(font, "glutStrokeHeight")
    return 0.0 if f is None else f.height
