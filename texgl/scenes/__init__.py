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
                 "quadrics", "evaluators", "glut_shapes", "mipmaps",
                 "envmap_figures", "display_lists", "lit_objects", "pixel_rects",
                 "glut_fonts", "bump")

for _m in SCENE_MODULES:
    importlib.import_module(f"{__name__}.{_m}")
del _m

__all__ = ["REGISTRY", "Scene", "scene", "SCENE_MODULES", "get", "names",
           "texgl_modules", "render_texgl"]


def names(tag: str | None = None) -> list[str]:
    """Scene names in registration order, optionally only those with ``tag``."""
    return [n for n, s in REGISTRY.items() if tag is None or tag in s.tags]


def get(name: str) -> Scene:
    """Look a scene up by name; the KeyError lists close names."""
    try:
        return REGISTRY[name]
    except KeyError:
        import difflib
        close = difflib.get_close_matches(name, REGISTRY, n=5)
        raise KeyError(f"no scene {name!r}; did you mean one of {close}?") from None


def texgl_modules():
    """Return ``(texgl.GL, texgl.GLU)``, imported lazily.

    Scenes never import texgl themselves, so the Mesa side of the
    differential tests does not need texgl's pipeline.
    """
    gl = importlib.import_module("texgl.GL")
    glu = importlib.import_module("texgl.GLU")
    return gl, glu


def render_texgl(sc: Scene | str):
    """Render one scene on a fresh ``texgl.Context`` and return its image.

    Parameters
    ----------
    sc : Scene or str
        The scene or its registry name.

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
    ctx = texgl.Context(sc.width, sc.height)
    sc.func(GL, GLU)
    GL.glFinish()
    img = np.asarray(ctx.image())
    close = getattr(ctx, "close", None)
    if callable(close):
        close()
    return img
