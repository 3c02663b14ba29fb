"""Generate :mod:`texgl.glut.stroke_data` from freeglut's stroke font sources.

``python -m texgl.glut._gen_stroke_data fg_stroke_roman.c fg_stroke_mono_roman.c``
parses freeglut's ``src/fg_stroke_*.c``: the ``SFG_StrokeVertex`` arrays of
each strip, the ``SFG_StrokeStrip`` tables, the ``SFG_StrokeChar`` records
(advance, strip count, strips), the character table and the
``SFG_StrokeFont`` record (name, quantity, height).  Not imported by texgl.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

FONTS = {"Roman": "GLUT_STROKE_ROMAN", "MonoRoman": "GLUT_STROKE_MONO_ROMAN"}
_NUM = r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?"


def _floats(text: str) -> list:
    return [float(v) for v in re.findall(_NUM + r"f?", text.replace("f", " "))]


def parse(text: str):
    """(font name, height, characters) where characters[c] is None or (advance, strips)."""
    verts = {m.group(1): _floats(m.group(2)) for m in re.finditer(
        r"SFG_StrokeVertex\s+(\w+)\[\]\s*=\s*\{(.*?)\};", text, re.S)}
    strips = {}
    for m in re.finditer(r"SFG_StrokeStrip\s+(\w+)\[\]\s*=\s*\{(.*?)\};", text, re.S):
        strips[m.group(1)] = [(int(n), name) for n, name in
                              re.findall(r"\{\s*(\d+)\s*,\s*(\w+)\s*\}", m.group(2))
                              if name != "NULL"]
    chars = {m.group(1): (float(m.group(2)), int(m.group(3)), m.group(4)) for m in re.finditer(
        r"SFG_StrokeChar\s+(\w+)\s*=\s*\{\s*(" + _NUM + r")f?\s*,\s*(\d+)\s*,\s*(\w+)\s*\}", text)}
    table = re.search(r"SFG_StrokeChar\s*\*\s*\w+_chars\[\]\s*=\s*\{(.*?)\};", text, re.S).group(1)
    entries = [e.strip().lstrip("&") for e in table.split(",") if e.strip()]
    rec = re.search(r"SFG_StrokeFont\s+fgStroke(\w+)\s*=\s*\{\s*\"([^\"]*)\"\s*,\s*(\d+)\s*,\s*("
                    + _NUM + r")f?", text)
    out = []
    for e in entries:
        if e == "0":
            out.append(None)
            continue
        advance, n, strip_name = chars[e]
        glyph = []
        for count, vname in strips.get(strip_name, [])[:n]:
            xy = verts[vname]
            assert len(xy) == 2 * count, (e, vname)
            glyph.append(tuple(xy))
        out.append((advance, tuple(glyph)))
    return rec.group(1), float(rec.group(4)), out


def main(paths) -> int:
    lines = ['"""freeglut\'s stroke fonts (made by texgl/glut/_gen_stroke_data.py; do not edit).',
             "",
             "Source: freeglut's src/fg_stroke_roman.c and fg_stroke_mono_roman.c (MIT",
             "licence; the glyphs are the Hershey Roman Simplex font).  ``FONTS[name]`` is",
             "``(height, characters)``; characters[c] is None or ``(advance, strips)``, each",
             "strip the flat (x0, y0, x1, y1, ...) of one GL_LINE_STRIP.",
             '"""', "", "FONTS = {"]
    for path in paths:
        name, height, chars = parse(Path(path).read_text())
        lines.append(f"    {FONTS[name]!r}: ({height!r}, (")
        for c in chars:
            lines.append(f"        {c!r},")
        lines.append("    )),")
    lines.append("}")
    out = Path(__file__).with_name("stroke_data.py")
    out.write_text("\n".join(lines) + "\n")
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
