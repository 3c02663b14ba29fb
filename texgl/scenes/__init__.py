"""Registry of named one-frame scenes, drawn identically on Mesa and on texgl.

Each scene is ``def name(GL, GLU)`` using only the GL/GLU modules passed in,
so the same code runs on ``OpenGL.GL`` (the Mesa oracle, see
``tests/differential``) and on ``texgl.GL``.  Scene modules are grouped by
topic; importing this package imports them all and fills :data:`REGISTRY`.

Examples
--------
>>> from texgl.scenes import REGISTRY
>>> sc = REGISTRY["wrap_repeat_nearest"]
>>> img = render_texgl(sc)          # (h, w, 4) uint8, top row first
"""

from __future__ import annotations

import importlib

from ._registry import REGISTRY, Scene, scene

# Topic modules, in gallery order.  Importing them registers their scenes.
SCENE_MODULES = ("wrap_filter", "texenv", "blending", "depth", "primitives",
                 "teximage", "lightmap", "lighting", "texgen", "cubemaps",
                 "quadrics", "evaluators", "nurbs", "glut_shapes", "mipmaps",
                 "envmap_figures", "display_lists", "lit_objects", "pixel_rects",
                 "glut_fonts", "bump", "tessellation")

for _m in SCENE_MODULES:
    importlib.import_module(f"{__name__}.{_m}")
del _m

__all__ = ["REGISTRY", "Scene", "scene", "SCENE_MODULES", "get", "names", "suggest",
           "UnknownSceneError",
           "texgl_modules", "render_texgl"]


def names(tag: str | None = None) -> list[str]:
    """Scene names in registration order, optionally only those with ``tag``."""
    return [n for n, s in REGISTRY.items() if tag is None or tag in s.tags]


class UnknownSceneError(KeyError):
    """No scene of that name; the message suggests close names (a KeyError)."""

    def __str__(self):
        return str(self.args[0]) if self.args else ""


def suggest(name: str, choices, n: int = 3) -> list:
    """Up to ``n`` names of ``choices`` close to ``name`` (spelling, or containing it)."""
    import difflib
    choices = list(choices)
    close = difflib.get_close_matches(name, choices, n=n, cutoff=0.6)
    low = name.lower()
    for c in choices:
        if len(close) >= n:
            break
        if low and low in c.lower() and c not in close:
            close.append(c)
    return close


def get(name: str) -> Scene:
    """Look a scene up by name; the :class:`UnknownSceneError` suggests close names."""
    try:
        return REGISTRY[name]
    except (KeyError, TypeError):
        close = suggest(str(name), REGISTRY)
        hint = (f"did you mean {' or '.join(repr(c) for c in close)}?" if close
                else f"`texgl list` shows the {len(REGISTRY)} scenes")
        raise UnknownSceneError(f"no scene {name!r}; {hint}") from None


def texgl_modules():
    """Return ``(texgl.GL, texgl.GLU)``, imported lazily.

    Scenes never import texgl themselves, so the Mesa side of the
    differential tests does not need texgl's pipeline.
    """
    gl = importlib.import_module("texgl.GL")
    glu = importlib.import_module("texgl.GLU")
    return gl, glu


def render_texgl(sc: Scene | str, size: tuple | None = None):
    """Render one scene on a fresh ``texgl.Context`` and return its image.

    Parameters
    ----------
    sc : Scene or str
        The scene or its registry name.
    size : (int, int), optional
        (width, height) of the context instead of the scene's own.

    Returns
    -------
    numpy.ndarray
        (height, width, 4) uint8 RGBA, top row first.
    """
    import numpy as np
    import texgl

    if isinstance(sc, str):
        sc = get(sc)
    GL, GLU = texgl_modules()
    w, h = size if size is not None else (sc.width, sc.height)
    ctx = texgl.Context(w, h, accum=True)    # the buffers the Mesa harness asks OSMesa for
    sc.func(GL, GLU)
    GL.glFinish()
    img = np.asarray(ctx.image())
    close = getattr(ctx, "close", None)
    if callable(close):
        close()
    return img
