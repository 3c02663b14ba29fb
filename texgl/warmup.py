"""Compile texgl's kernels ahead of time (``texgl warmup``).

texgl's Numba kernels compile on first use and are cached per machine
(texgl/_cache.py).  :func:`warmup` renders every scene of the registry
(texgl/scenes) on a small context, which takes every kernel a program can
reach through its paths -- points, lines, polygons, every texture target
and filter, the combiners, lighting, texgen, fog, blending, pixel
rectangles, GLU and GLUT shapes -- so later programs start without
compiling.  Run it once after installing or upgrading texgl.
"""

from __future__ import annotations

import time

__all__ = ["warmup"]


def warmup(size: int = 32, quiet: bool = False) -> dict:
    """Compile (or load from the cache) every kernel the registry's scenes use.

    Parameters
    ----------
    size : int
        Width and height of the context each scene is rendered on.
    quiet : bool
        No progress bar.

    Returns
    -------
    dict
        ``scenes`` rendered, ``failed`` (list of (name, message)) and
        ``seconds`` taken.

    Examples
    --------
    >>> from texgl.warmup import warmup
    >>> warmup(quiet=True)["failed"]            # doctest: +SKIP
    []
    """
    from . import _compile_notice
    from ._progress import progress
    from .scenes import REGISTRY, render_texgl

    _compile_notice.mark_shown()            # the bar below says what is happening
    t0 = time.perf_counter()
    failed = []
    names = list(REGISTRY)
    for name in progress(names, desc="texgl warmup", unit="scene", name=str, quiet=quiet):
        try:
            render_texgl(REGISTRY[name], size=(size, size))
        except Exception as exc:             # reported, and the others still compile
            failed.append((name, f"{type(exc).__name__}: {exc}"))
    return {"scenes": len(names), "failed": failed, "seconds": time.perf_counter() - t0}
