"""The texturing atlas: ``texgl gallery OUT/``.

A tour of the texturing system texgl implements, one chapter per topic in
the order a course would take them, from texture images to procedural
textures.  Every figure is a complete program (imports, ``texgl.Context``,
the GL calls, ``ctx.save``) that is run to draw the figure and shown
verbatim beside it, with a paragraph saying what it shows and why.
Figures whose point is a difference show the cases side by side.

With ``compare_mesa=True`` every program is also run, unchanged, on Mesa
softpipe through PyOpenGL, and the page shows Mesa's image and the
difference next to texgl's (see :mod:`texgl.atlas._mesa`).

Examples
--------
>>> from texgl import atlas
>>> [c.key for c in atlas.CHAPTERS][:3]
['images', 'magnification', 'texture_matrix']
>>> fig = atlas.figure("magnify")
>>> print(atlas.program(fig, 64).splitlines()[5])
S = 64                                   # panel size in pixels
"""

from __future__ import annotations

from . import (anisotropy, bump_mapping, environments, envmaps, images, lightmaps, magnification,
               minification, objects, procedural_textures, texgen, texture_1d, texture_3d,
               texture_files, texture_matrix)
from ._figure import DEFAULT_SIZE, SIZE_RANGE, Chapter, Figure, program, run_program

__all__ = ["CHAPTERS", "FIGURES", "Chapter", "Figure", "figure", "program", "run_program",
           "build_atlas", "AtlasResult", "DEFAULT_SIZE", "SIZE_RANGE"]

#: The chapters, in reading order.
CHAPTERS = tuple(m.CHAPTER for m in (
    images, magnification, texture_matrix, minification, anisotropy, objects, environments,
    texgen, texture_1d, texture_files, lightmaps, envmaps, bump_mapping, texture_3d,
    procedural_textures))

#: name -> Figure, in reading order.
FIGURES = {f.name: f for c in CHAPTERS for f in c.figures}
if len(FIGURES) != sum(len(c.figures) for c in CHAPTERS):
    raise RuntimeError("texgl.atlas: two figures share a name")


def figure(name: str) -> Figure:
    """The figure called ``name``; a ValueError lists close names."""
    try:
        return FIGURES[name]
    except KeyError:
        import difflib
        close = difflib.get_close_matches(name, FIGURES, n=4) or list(FIGURES)[:6]
        raise ValueError(f"texgl atlas: no figure {name!r}; did you mean "
                         f"{', '.join(close)}?") from None


from ._build import AtlasResult, build_atlas  # noqa: E402
