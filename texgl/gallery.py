"""The conformance catalogue: every gallery scene of the registry, rendered on texgl.

``texgl gallery --catalogue OUT/`` writes ``OUT/index.html`` and one PNG per
scene, grouped by scene module.  These are the small test scenes the
differential tests compare with Mesa (the texturing atlas, ``texgl gallery
OUT/``, is the readable tour).  Each card shows the scene, its description
and a complete program that draws it: the scene function together with
every helper function and constant it uses (found by following the names
it refers to through the scene modules), the imports, and the few lines
that create the context and save the PNG.  :func:`scene_program` builds
that program; it runs as it is and writes the same image.
"""

from __future__ import annotations

import ast
import html
import importlib
import inspect
import textwrap
import time
import traceback
from functools import lru_cache
from pathlib import Path

import numpy as np

from .scenes import REGISTRY, SCENE_MODULES, render_texgl

__all__ = ["build_gallery", "scene_program"]

_PACKAGE = "texgl.scenes"


@lru_cache(maxsize=None)
def _module_table(modname: str):
    """Top-level definitions of a scene module: name -> (kind, node, source), and its imports."""
    module = importlib.import_module(modname)
    source = inspect.getsource(module)
    tree = ast.parse(source)
    defs, imports = {}, {}          # name -> the top-level statements that define it
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            defs[node.name] = [node]
        elif isinstance(node, (ast.Assign, ast.AnnAssign, ast.AugAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            for t in targets:
                for n in ast.walk(t):
                    if isinstance(n, ast.Name):
                        # x = ...; x[:, 0] = ...: every statement that builds x.
                        defs.setdefault(n.id, []).append(node)
        elif isinstance(node, ast.Import):
            for a in node.names:
                imports[(a.asname or a.name).split(".")[0]] = ("import", a.name, a.asname)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                pkg = modname.rsplit(".", node.level)[0]
                base = f"{pkg}.{base}" if base else pkg
            for a in node.names:
                imports[a.asname or a.name] = ("from", base, a.name, a.asname)
    return source, defs, imports


def _names_in(node) -> set:
    return {n.id for n in ast.walk(node) if isinstance(n, ast.Name)}


def _segment(source: str, node) -> str:
    """The node's source, decorators included, except the registry's ``@scene``."""
    lines = source.splitlines()
    start = node.lineno
    decorators = []
    for d in getattr(node, "decorator_list", []):
        call = d.func if isinstance(d, ast.Call) else d
        if not (isinstance(call, ast.Name) and call.id == "scene"):
            decorators.append(ast.get_source_segment(source, d))
        start = min(start, d.lineno)
    body = "\n".join(lines[node.lineno - 1:node.end_lineno])
    return "\n".join([f"@{d}" for d in decorators] + [body])


def scene_program(sc) -> str:
    """A complete, runnable program that draws scene ``sc`` and saves ``<name>.png``.

    Parameters
    ----------
    sc : Scene or str

    Returns
    -------
    str
        Python source: imports, the helpers and constants the scene uses (in
        dependency order), the scene function, then ``texgl.Context``, the
        call and ``ctx.save``.
    """
    if isinstance(sc, str):
        sc = REGISTRY[sc]
    modname = sc.func.__module__
    ordered, seen, import_lines = [], set(), []

    def want(mod: str, name: str):
        key = (mod, name)
        if key in seen:
            return
        seen.add(key)
        source, defs, imports = _module_table(mod)
        if name in defs:
            for node in defs[name]:
                for dep in sorted(_names_in(node) - {name}):
                    if dep in defs or dep in imports:
                        want(mod, dep)
                text = _segment(source, node)
                if text not in (t for _, t in ordered):
                    ordered.append((key, text))
        elif name in imports:
            imp = imports[name]
            if imp[0] == "import":
                _, full, asname = imp
                line = f"import {full}" + (f" as {asname}" if asname else "")
            else:
                _, base, orig, asname = imp
                if base.startswith(_PACKAGE + ".") or base == _PACKAGE:
                    if orig == "scene":
                        return
                    want(base if base != _PACKAGE else f"{_PACKAGE}.{orig}", orig)
                    return
                line = f"from {base} import {orig}" + (f" as {asname}" if asname else "")
            if line not in import_lines:
                import_lines.append(line)

    _, defs, _ = _module_table(modname)
    if sc.func.__name__ in defs:
        want(modname, sc.func.__name__)
    else:
        # A scene made by a function at import time (a closure): its own source,
        # renamed, with the values it closes over assigned at its top.
        src = textwrap.dedent(inspect.getsource(sc.func))
        tree = ast.parse(src)
        fn = tree.body[0]
        fn.decorator_list = []
        fn.name = sc.func.__name__
        bound = inspect.getclosurevars(sc.func).nonlocals
        fn.body[:0] = [ast.parse(f"{k} = {v!r}").body[0] for k, v in sorted(bound.items())]
        for dep in sorted(_names_in(fn) - set(bound) - {fn.name}):
            if dep in defs or dep in _module_table(modname)[2]:
                want(modname, dep)
        ordered.append(((modname, fn.name), ast.unparse(fn)))
    imports = sorted(l for l in import_lines if l != "from __future__ import annotations")
    header = (f'"""{sc.name}: {sc.doc}\n\nThe conformance scene {sc.name} of '
              f"texgl/scenes/{sc.module}.py as one program;\nrun it and it writes "
              f'{sc.name}.png.\n"""\n')
    footer = (f"\n\n\nimport texgl\nfrom texgl import GL, GLU\n\n"
              f"ctx = texgl.Context({sc.width}, {sc.height})\n"
              f"{sc.func.__name__}(GL, GLU)\n"
              f'ctx.save("{sc.name}.png")\n')
    return header + "\n".join(imports) + "\n\n\n" + "\n\n\n".join(t for _, t in ordered) + footer


_CSS_EXTRA = """
main { max-width: 76em; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(17em, 1fr)); gap: 0.9em; }
.grid .card { margin: 0; }
.grid .card:has(details[open]) { grid-column: 1 / -1; }
.scene .pic img { max-width: 100%; height: auto; image-rendering: pixelated;
                  background: repeating-conic-gradient(#ddd 0 25%, #fff 0 50%) 0 0 / 16px 16px; }
.scene h3 { margin: 0.4em 0 0.2em; font-size: 1em; overflow-wrap: anywhere; }
.scene p { margin: 0.3em 0; font-size: 0.92em; }
.tags { color: #5b5b66; font-size: 0.8em; }
summary { overflow-wrap: anywhere; }
"""


def _render_timed(sc):
    """Render twice; return (image, seconds of the second render)."""
    render_texgl(sc)                        # loads (or compiles) the kernels it needs
    t0 = time.perf_counter()
    img = np.asarray(render_texgl(sc), np.uint8)
    return img, time.perf_counter() - t0


def build_gallery(out_dir, names=None, scale: int = 3, quiet: bool = False, client=None,
                  workers=None, progress=None) -> tuple[Path, int]:
    """Render the catalogue: ``<name>.png`` per scene plus ``index.html``.

    Parameters
    ----------
    out_dir : str or Path
        Output directory (created).
    names : iterable of str, optional
        Scene names; default every scene registered with ``gallery=True``.
    scale : int
        Display magnification in the HTML (the PNGs are at native size).
    quiet : bool
        No progress bar.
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
    from PIL import Image

    from ._progress import progress as progress_bar
    from .atlas._markup import inline, paragraphs
    from .atlas._page import CSS, page

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    if names is None:
        selected = [s for s in REGISTRY.values() if s.gallery]
    else:
        from .scenes import get
        selected = [get(n) for n in names]
    by_module: dict[str, list] = {}
    for sc in selected:
        by_module.setdefault(sc.module, []).append(sc)
    order = [m for m in SCENE_MODULES if m in by_module] + [m for m in by_module
                                                           if m not in SCENE_MODULES]
    cards: dict[str, str] = {}
    failures = 0
    rendered = None
    if client is not None or workers is not None:
        # Rendered (and saved) on the cluster, one task per scene.
        from .batch.gallery import render_scenes
        rendered = render_scenes(out, [sc.name for sc in selected], client=client,
                                 workers=workers, progress=progress)
    for sc in progress_bar([sc for m in order for sc in by_module[m]], desc="catalogue",
                           unit="scene", name=lambda s: s.name,
                           quiet=quiet or rendered is not None):
        error = None
        try:
            if rendered is not None:
                rec = rendered[sc.name]
                error = None if rec["ok"] else rec["error"]
                seconds = rec["ms"] / 1000.0
            else:
                img, seconds = _render_timed(sc)
                Image.fromarray(img, "RGBA").save(out / f"{sc.name}.png")
        except Exception:
            error = traceback.format_exc()
        if error is None:
            pic = (f'<img src="{sc.name}.png" width="{sc.width * scale}" '
                   f'height="{sc.height * scale}" alt="{html.escape(sc.name)}" loading="lazy">')
            timing = f"{1000 * seconds:.1f} ms"
        else:
            failures += 1
            pic = f'<div class="error">texgl raised:\n{html.escape(error)}</div>'
            timing = "failed"
        prog = scene_program(sc)
        cards[sc.name] = (
            f'<article class="card" id="{sc.name}"><div class="scene"><div class="pic">{pic}</div>'
            f'<div class="about"><h3>{html.escape(sc.name)}</h3><p>{inline(sc.doc)}</p>'
            f'<p class="tags">{sc.width} x {sc.height} &middot; {timing} &middot; tags: '
            f'{html.escape(", ".join(sc.tags))}</p></div></div>'
            f'<details><summary>The program ({len(prog.splitlines())} lines)</summary>'
            f'<pre class="code"><code>{html.escape(prog)}</code></pre>'
            "</details></article>")
    body = []
    for m in order:
        module = importlib.import_module(f"{_PACKAGE}.{m}")
        body.append(f'<section id="{m}"><h2>{html.escape(m)}</h2>'
                    f"{paragraphs(inspect.getdoc(module) or '')}")
        body.append('<div class="grid">')
        body.extend(cards[sc.name] for sc in by_module[m])
        body.append("</div></section>")
    toc = "".join(f'<li><a href="#{m}">{html.escape(m)}</a> ({len(by_module[m])})</li>'
                  for m in order)
    header = (
        "<h1>texgl conformance catalogue</h1>"
        f"<p>{len(selected)} scenes of texgl's scene registry, rendered by texgl.  The test "
        "suite renders each of them on Mesa softpipe and llvmpipe too and compares the "
        "pictures (tests/differential).  The readable tour is the texturing atlas, "
        "<code>texgl gallery OUT/</code>.</p>"
        f"<p class='note'>Rendered {time.strftime('%Y-%m-%d %H:%M')}; pictures enlarged "
        f"{scale} times without smoothing; a checkerboard shows where the framebuffer's alpha "
        "is below 1.  Times are a second render of the scene on a fresh context, so they "
        "exclude loading or compiling texgl's Numba kernels.</p>"
        + (f'<p class="error">{failures} scene(s) failed to render on texgl.</p>' if failures
           else "")
        + f"<nav><ol>{toc}</ol></nav>")
    index = out / "index.html"
    index.write_text(page("texgl conformance catalogue", header, "".join(body))
                     .replace("</style>", _CSS_EXTRA + "</style>", 1))
    return index, failures
