"""Scene gallery: render every gallery scene on texgl into PNGs and an index.html.

The page shows each figure beside its one-line description and its source
(``inspect.getsource``), grouped by scene module, followed by each module's
private helpers, so every picture can be reproduced from what is shown.
"""

from __future__ import annotations

import html
import inspect
import time
import traceback
from pathlib import Path

import numpy as np

from .scenes import REGISTRY, SCENE_MODULES, render_texgl

__all__ = ["build_gallery"]

_CSS = """
body { font-family: sans-serif; background: #f4f4f4; margin: 2em; }
h2 { border-bottom: 2px solid #999; margin-top: 2em; }
.scene { display: flex; gap: 1.5em; background: #fff; padding: 1em; margin: 1em 0;
         border-radius: 6px; align-items: flex-start; }
.scene img { image-rendering: pixelated; border: 1px solid #ccc;
             background: repeating-conic-gradient(#ddd 0 25%, #fff 0 50%) 0 0 / 16px 16px; }
.scene pre, details pre { font-size: 11px; background: #272822; color: #f8f8f2; padding: .8em;
             overflow-x: auto; max-width: 900px; border-radius: 4px; }
.tags { color: #666; font-size: 12px; }
.error { color: #b00; white-space: pre-wrap; font-family: monospace; font-size: 11px; }
"""


def _helpers_source(module) -> str:
    """Source of a scene module's private helper functions (``_name``)."""
    parts = []
    for name, obj in vars(module).items():
        if name.startswith("_") and inspect.isfunction(obj) and obj.__module__ == module.__name__:
            parts.append(inspect.getsource(obj))
    return "\n".join(parts)


def build_gallery(out_dir, names=None, scale: int = 3, client=None, workers=None,
                  progress=None) -> tuple[Path, int]:
    """Render gallery scenes on texgl and write ``<name>.png`` plus ``index.html``.

    Parameters
    ----------
    out_dir : str or Path
        Output directory (created).
    names : iterable of str, optional
        Scene names; default every scene registered with ``gallery=True``.
    scale : int
        Display magnification in the HTML (the PNGs are at native size).
    client : str or distributed.Client, optional
        Render the scenes on a Dask cluster (a scheduler address or a
        Client; needs ``texgl[batch]``), one task per scene, instead of
        one after the other in this process.  The page is the same.
    workers : int, optional
        Render on a local Dask cluster of this many worker processes.
    progress : bool or callable, optional
        With a cluster: a progress bar (True) or ``progress(done, total)``.

    Returns
    -------
    (Path, int)
        The written ``index.html`` and the number of scenes that raised on
        texgl (each is shown with its traceback instead of a picture; the
        others still render).
    """
    import importlib

    from PIL import Image

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    if names is None:
        selected = [s for s in REGISTRY.values() if s.gallery]
    else:
        unknown = [n for n in names if n not in REGISTRY]
        if unknown:
            raise ValueError(f"build_gallery: unknown scene {unknown[0]!r} (texgl list names them)")
        selected = [REGISTRY[n] for n in names]
    rendered = None
    if client is not None or workers is not None:
        from .batch.gallery import render_scenes
        rendered = render_scenes(out, [sc.name for sc in selected], client=client,
                                 workers=workers, progress=progress)
    by_module: dict[str, list] = {}
    for sc in selected:
        by_module.setdefault(sc.module, []).append(sc)
    order = [m for m in SCENE_MODULES if m in by_module] + [m for m in by_module if m not in SCENE_MODULES]

    body = [f"<h1>texgl scene gallery</h1><p>{len(selected)} scenes rendered by texgl "
            f"on {time.strftime('%Y-%m-%d %H:%M')}; each is one frame of the code beside it. "
            "The checkerboard behind a figure shows through where the framebuffer alpha is below 1.</p>"]
    body.append("<ul>" + "".join(f'<li><a href="#{m}">{m}</a> ({len(by_module[m])})</li>' for m in order) + "</ul>")
    failures = 0
    for m in order:
        module = importlib.import_module(f"{__package__}.scenes.{m}")
        doc = html.escape(inspect.getdoc(module) or "")
        body.append(f'<h2 id="{m}">{m}</h2><p>{doc}</p>')
        for sc in by_module[m]:
            t0 = time.perf_counter()
            error = None
            if rendered is not None:            # already rendered (and saved) on the cluster
                rec = rendered[sc.name]
                error = None if rec["ok"] else rec["error"]
                ms = rec["ms"]
            else:
                try:
                    img = np.asarray(render_texgl(sc), np.uint8)
                    Image.fromarray(img, "RGBA").save(out / f"{sc.name}.png")
                except Exception:
                    error = traceback.format_exc()
                ms = 1000 * (time.perf_counter() - t0)
            if error is None:
                fig = (f'<img src="{sc.name}.png" width="{sc.width * scale}" '
                       f'height="{sc.height * scale}" alt="{sc.name}">')
            else:
                failures += 1
                fig = f'<div class="error">texgl raised:\n{html.escape(error)}</div>'
            src = html.escape(inspect.getsource(sc.func))
            body.append(
                f'<div class="scene" id="{sc.name}"><div>{fig}</div><div>'
                f'<h3>{sc.name}</h3><p>{html.escape(sc.doc)}</p>'
                f'<p class="tags">{sc.width}x{sc.height} &middot; tags: {", ".join(sc.tags)} '
                f'&middot; {ms:.0f} ms</p><pre>{src}</pre></div></div>')
        helpers = _helpers_source(module)
        if helpers:
            body.append(f"<details><summary>{m} helpers</summary><pre>{html.escape(helpers)}</pre></details>")
    util = importlib.import_module(f"{__package__}.scenes._util")
    body.append("<details><summary>shared helpers (texgl/scenes/_util.py)</summary>"
                f"<pre>{html.escape(inspect.getsource(util))}</pre></details>")
    if failures:
        body.insert(1, f'<p class="error">{failures} scene(s) failed to render on texgl.</p>')
    index = out / "index.html"
    index.write_text("<!doctype html><html><head><meta charset='utf-8'><title>texgl gallery</title>"
                     f"<style>{_CSS}</style></head><body>{''.join(body)}</body></html>")
    return index, failures
