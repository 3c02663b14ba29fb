"""texgl's GL entry points, grouped by GL area (one module per state group).

``texgl.GL`` re-exports everything here under PyOpenGL's names.
"""

from __future__ import annotations

import importlib

from .constants import CONSTANTS, GLenum

_AREAS = ["matrix", "vertex", "arrays", "enable", "raster", "fragment", "clip_plane",
          "query", "texture", "texenv", "texgen", "pixels", "light",
          "evaluator", "rasterpos", "buffers", "lists", "attrib", "procedural", "accum", "selection", "pixel_maps",
          "index_mode", "queries", "compressed"]


def entry_points() -> dict:
    """All gl* functions of the area modules, by name."""
    names = {}
    for area in _AREAS:
        mod = importlib.import_module(f"{__name__}.{area}")
        for name, obj in vars(mod).items():
            if name.startswith("gl") and callable(obj):
                names[name] = obj
    return names


def _install_display_lists() -> None:
    """Wrap the listable entry points of every area in place (texgl.gl.lists.install).

    Done when ``texgl.gl`` is imported, before any other module can bind an
    entry point (``from texgl.gl.matrix import glMultMatrixd`` in GLU), so
    every caller records into display lists.
    """
    from .lists import install
    for area in _AREAS:
        install(importlib.import_module(f"{__name__}.{area}"))


def _install_guards() -> None:
    """Wrap every entry point in the guard (texgl.gl._guard): no raw Python error escapes.

    Done after the display-list wrappers, so the guard is the outermost layer
    and also covers recording.
    """
    from ._guard import install
    for area in _AREAS:
        install(importlib.import_module(f"{__name__}.{area}"))


_install_display_lists()
_install_guards()
importlib.import_module(f"{__name__}.vertex").install_fast_paths()
