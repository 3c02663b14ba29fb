"""Build the atlas: run every figure's program, write the PNGs and index.html."""

from __future__ import annotations

import html
import shutil
import tempfile
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import CHAPTERS, FIGURES, figure
from ._figure import DEFAULT_SIZE, Figure, program, run_program
from ._markup import inline, paragraphs
from ._page import figure_card, frame, page

__all__ = ["build_atlas", "AtlasResult"]

#: A pixel is "off" when a channel differs by more than this (as the differential tests).
OFF_THRESHOLD = 2
#: Difference images are amplified by this factor.
DIFF_GAIN = 8


@dataclass
class AtlasResult:
    """What :func:`build_atlas` did.

    Attributes
    ----------
    index : Path
        The written ``index.html``.
    figures : int
        Figures rendered.
    failures : dict
        name -> one-line reason, for figures that raised on texgl.
    mesa : str
        The Mesa renderer compared with, or why there was no comparison
        ("" when it was not asked for).
    mesa_failures : dict
        name -> reason, for figures that could not be drawn on Mesa.
    seconds : dict
        name -> warm render time in seconds.
    """

    index: Path
    figures: int = 0
    failures: dict = field(default_factory=dict)
    mesa: str = ""
    mesa_available: bool = False
    mesa_failures: dict = field(default_factory=dict)
    seconds: dict = field(default_factory=dict)


def _select(names) -> list:
    if not names:
        return [f for c in CHAPTERS for f in c.figures]
    wanted = []
    for n in names:
        chapter = next((c for c in CHAPTERS if c.key == n), None)
        if chapter is None and n not in FIGURES:
            import difflib
            known = [c.key for c in CHAPTERS] + list(FIGURES)
            close = difflib.get_close_matches(str(n), known, n=4)
            hint = (f"did you mean {', '.join(close)}?" if close else
                    f"the chapters are {', '.join(c.key for c in CHAPTERS)}")
            raise ValueError(f"texgl atlas: no figure or chapter {n!r}; {hint}")
        wanted += list(chapter.figures) if chapter else [figure(n)]
    return [f for f in FIGURES.values() if f in wanted]


def _compare(ours: np.ndarray, theirs: np.ndarray):
    """(heat-map difference image, share of off pixels, mean absolute error)."""
    if ours.shape != theirs.shape:
        return None, float("nan"), float("nan")
    d = np.abs(ours.astype(np.int16) - theirs.astype(np.int16))
    dmax = d.max(axis=2)
    off = float(np.mean(dmax > OFF_THRESHOLD))
    mae = float(d.mean())
    v = np.clip(dmax.astype(np.int32) * DIFF_GAIN, 0, 255)
    heat = np.stack([np.clip(3 * v, 0, 255), np.clip(3 * v - 255, 0, 255),
                     np.clip(3 * v - 510, 0, 255), np.full_like(v, 255)], -1).astype(np.uint8)
    return heat, off, mae


def build_atlas(out_dir, size: int = DEFAULT_SIZE, names=None, compare_mesa: bool = False,
                quiet: bool = False) -> AtlasResult:
    """Render the atlas into ``out_dir``: ``index.html`` and ``<figure>.png``.

    Parameters
    ----------
    out_dir : str or Path
        Output directory (created).
    size : int
        Panel edge in pixels (32..512, default 256): each program's ``S``.
    names : iterable of str, optional
        Figure names or chapter keys; default every figure.
    compare_mesa : bool
        Also run the programs on Mesa softpipe (needs PyOpenGL and OSMesa)
        and show its image and the difference beside texgl's.
    quiet : bool
        No progress bar.

    Returns
    -------
    AtlasResult
        A figure that raises is shown with its error on the page and listed in
        ``failures``; the others still render.

    Raises
    ------
    ValueError
        For a bad size or an unknown figure name.
    """
    from PIL import Image

    from .._progress import progress

    figures = _select(names)
    sources = {f.name: program(f, size) for f in figures}      # validates size
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    result = AtlasResult(index=out / "index.html", figures=len(figures))
    outputs, errors = {}, {}
    with tempfile.TemporaryDirectory(prefix="texgl-atlas-") as tmp:
        for fig in progress(figures, desc="atlas", unit="figure", name=lambda f: f.name,
                            quiet=quiet):
            work = Path(tmp) / fig.name
            work.mkdir()
            try:
                # The first run loads (or compiles) the kernels it needs; the second is timed.
                run_program(sources[fig.name], work, fig.name)
                run = run_program(sources[fig.name], work, fig.name)
                shutil.move(str(work / f"{fig.name}.png"), str(out / f"{fig.name}.png"))
                result.seconds[fig.name] = run.seconds
                outputs[fig.name] = run
            except Exception as e:
                errors[fig.name] = traceback.format_exc()
                result.failures[fig.name] = f"{type(e).__name__}: {e}".splitlines()[0]

    mesa_images = {}
    if compare_mesa:
        from . import _mesa
        try:
            result.mesa = _mesa.available()
            result.mesa_available = True
        except _mesa.MesaUnavailable as e:
            result.mesa = str(e)
        if result.mesa_available:
            jobs = {f.name: (sources[f.name], f.uses_glut) for f in figures
                    if not f.mesa and f.name not in result.failures}
            reasons = {}
            for driver, folder in (("softpipe", "mesa"), ("llvmpipe", "mesa-llvmpipe")):
                bar = iter(progress(range(len(jobs)), desc=driver, unit="figure", quiet=quiet))
                reasons[driver] = _mesa.render(jobs, out / folder, driver=driver,
                                               on_done=lambda name: next(bar, None))
                for _ in bar:
                    pass
            for name, why in reasons["softpipe"].items():
                if why:
                    result.mesa_failures[name] = why
                    continue
                ours = np.asarray(Image.open(out / f"{name}.png").convert("RGBA"))
                soft = np.asarray(Image.open(out / "mesa" / f"{name}.png").convert("RGBA"))
                heat, off, mae = _compare(ours, soft)
                if heat is not None:
                    (out / "diff").mkdir(exist_ok=True)
                    Image.fromarray(heat, "RGBA").save(out / "diff" / f"{name}.png")
                second = None
                if not reasons["llvmpipe"].get(name):
                    llvm = np.asarray(Image.open(out / "mesa-llvmpipe" / f"{name}.png")
                                      .convert("RGBA"))
                    second = _compare(llvm, soft)[1:]
                mesa_images[name] = (off, mae, second)

    body = []
    toc = []
    for ci, chapter in enumerate(CHAPTERS, 1):
        figs = [f for f in chapter.figures if f in figures]
        if not figs:
            continue
        toc.append(f'<li><a href="#{chapter.key}">{html.escape(chapter.title)}</a></li>')
        body.append(f'<section id="{chapter.key}"><h2>{ci}. {html.escape(chapter.title)}</h2>'
                    f"{paragraphs(chapter.intro)}")
        for fi, fig in enumerate(chapter.figures, 1):
            if fig in figs:
                body.append(_card(fig, f"{ci}.{fi}", out, sources[fig.name], outputs.get(fig.name),
                                  errors.get(fig.name), result, mesa_images))
        body.append("</section>")
    result.index.write_text(page("texgl texturing atlas", _header(result, size, toc, compare_mesa),
                                 "".join(body), _footer()))
    return result


def _card(fig: Figure, number: str, out: Path, source: str, run, error, result, mesa) -> str:
    from PIL import Image

    if error is not None:
        picture = f'<div class="error">texgl raised:\n{html.escape(error)}</div>'
        meta = "not rendered"
    else:
        w, h = Image.open(out / f"{fig.name}.png").size
        picture = frame(f"{fig.name}.png", w, h, fig.title, fig.panels, fig.columns, fig.pixelated)
        meta = f"{w} x {h} pixels &middot; {1000 * run.seconds:.0f} ms on texgl"
        if run.warnings:
            meta += " &middot; warnings: " + html.escape("; ".join(run.warnings))
    compare = ""
    if fig.name in mesa:
        off, mae, second = mesa[fig.name]
        w, h = Image.open(out / f"{fig.name}.png").size
        llvm = ("" if second is None else f"; llvmpipe, a second opinion, against softpipe: "
                f"{100 * second[0]:.2f} % and {second[1]:.2f}/255")
        note = f'<p class="note">{inline(fig.mesa_note)}</p>' if fig.mesa_note else ""
        compare = (
            '<div class="compare">'
            f'<figure><img src="mesa/{fig.name}.png" width="{w}" height="{h}" loading="lazy" '
            f'alt="Mesa softpipe"><figcaption>Mesa softpipe, the same program</figcaption></figure>'
            f'<figure><img src="diff/{fig.name}.png" width="{w}" height="{h}" loading="lazy" '
            f'alt="difference"><figcaption>difference x{DIFF_GAIN} (black: equal): '
            f'{100 * off:.2f} % of the pixels more than {OFF_THRESHOLD}/255 off, '
            f'mean error {mae:.2f}/255{llvm}</figcaption></figure></div>{note}')
    elif result.mesa_available:
        why = fig.mesa or result.mesa_failures.get(fig.name) or "texgl did not render it"
        compare = f'<p class="note">Not compared with Mesa: {html.escape(why)}.</p>'
    return figure_card(anchor=fig.name, number=number, title=fig.title, picture_html=picture,
                       meta=meta, text=fig.text, output=run.stdout if run else "", code=source,
                       code_note=f"The program ({len(source.splitlines())} lines; run it with "
                                 f"python and it writes {fig.name}.png)",
                       compare_html=compare)


def _header(result: AtlasResult, size: int, toc: list, compare_mesa: bool) -> str:
    import texgl
    mesa = ""
    if compare_mesa:
        if result.mesa_available:
            mesa = (f"<p>Each program was also run, unchanged, on Mesa "
                    f"({html.escape(result.mesa)}) through PyOpenGL, with "
                    "<code>texgl.GL</code> standing for <code>OpenGL.GL</code>; its picture and "
                    "the difference are shown under texgl's.</p>")
        else:
            mesa = f'<p class="note">No Mesa comparison: {html.escape(result.mesa)}.</p>'
    failed = ""
    if result.failures:
        failed = (f'<p class="error">{len(result.failures)} figure(s) failed on texgl: '
                  f'{html.escape(", ".join(result.failures))}.</p>')
    return (
        "<h1>texgl texturing atlas</h1>"
        "<p>A tour of texture mapping in the OpenGL 1.x fixed-function pipeline, as texgl "
        "implements it on the CPU: from texture images and filters to environment maps, bump "
        "mapping, 3D and procedural textures.  Each figure was drawn by the complete program "
        "shown with it; copy a program into a file and run it with <code>python</code> to get "
        "the same PNG.  The programs use texgl's PyOpenGL-compatible modules, so they run on "
        "PyOpenGL too after replacing <code>texgl.GL</code> by <code>OpenGL.GL</code> (and "
        "<code>texgl.Context</code> by a window or OSMesa context).</p>"
        f"<p class='note'>Rendered {time.strftime('%Y-%m-%d %H:%M')} by texgl "
        f"{html.escape(texgl.__version__)}, panels of {size} x {size} pixels "
        "(<code>texgl gallery --size N</code>).  The time under each figure is the wall time "
        "of a second run of its program in the same process: the data preparation, the GL "
        "calls and writing the PNG.  The first run, which also loads or compiles texgl's Numba "
        "kernels, is not counted.</p>"
        f"{mesa}{failed}<nav><ol>{''.join(toc)}</ol></nav>")


def _footer() -> str:
    return ("<p class='note'>The conformance catalogue, every scene of the registry that the "
            "test suite compares with Mesa, is <code>texgl gallery --catalogue OUT/</code>.</p>")
