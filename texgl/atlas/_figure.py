"""Atlas figures: a complete program per figure, the text that explains it, and how it runs.

A figure's ``code`` is a whole Python program -- imports, ``texgl.Context``,
the GL calls and ``ctx.save("<name>.png")`` -- written for a panel edge of
``S`` pixels.  :func:`program` sets that one line (``S = 256``) to the size
the atlas is built at, and the result is both what runs and what the page
shows, character for character: a reader who copies it and runs it gets the
same PNG.
"""

from __future__ import annotations

import contextlib
import io
import re
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["Figure", "Chapter", "program", "run_program", "SIZE_RANGE", "DEFAULT_SIZE"]

#: Panel edges the atlas accepts (pixels) and the default.
SIZE_RANGE = (32, 512)
DEFAULT_SIZE = 256

_SIZE_LINE = re.compile(r"^S = \d+(?P<comment>[ \t]*#[^\n]*)?$", re.M)


@dataclass(frozen=True)
class Figure:
    """One atlas figure.

    Attributes
    ----------
    name : str
        File stem: the program saves ``<name>.png``.
    title : str
        Heading on the page.
    text : str
        What the figure shows and why; paragraphs separated by blank lines,
        ```backticks``` for code words (the only markup).
    code : str
        The complete program, with one ``S = <int>`` line (the panel edge).
    panels : tuple of str
        Panel labels, row by row from the top left, drawn over the image.
    columns : int
        Panels per row (default: all panels in one row).
    mesa : str
        Empty when the program also runs on PyOpenGL + Mesa (``--compare-mesa``);
        otherwise why it does not (shown on the page).
    pixelated : bool
        Show the image without smoothing when the browser scales it.
    mesa_note : str
        Shown under the Mesa comparison: what a known difference is.
    """

    name: str
    title: str
    text: str
    code: str
    panels: tuple = ()
    columns: int = 0
    mesa: str = ""
    pixelated: bool = False
    mesa_note: str = ""

    def __post_init__(self):
        code = self.code.strip("\n") + "\n"
        object.__setattr__(self, "code", code)
        if len(_SIZE_LINE.findall(code)) != 1:
            raise ValueError(f"atlas figure {self.name!r}: the program needs exactly one "
                             "'S = <int>' line (the panel edge in pixels)")
        if f'.save("{self.name}.png")' not in code:
            raise ValueError(f"atlas figure {self.name!r}: the program must save its "
                             f'picture with ctx.save("{self.name}.png")')
        cols = self.columns or max(1, len(self.panels))
        object.__setattr__(self, "columns", cols)

    @property
    def rows(self) -> int:
        """Panel rows (for the label overlay)."""
        return max(1, -(-len(self.panels) // self.columns))

    @property
    def uses_glut(self) -> bool:
        """Whether the program draws with GLUT (on Mesa: freeglut, which needs a display)."""
        return "texgl.GLUT" in self.code


@dataclass(frozen=True)
class Chapter:
    """A chapter: a title, an introduction and its figures, in reading order."""

    key: str
    title: str
    intro: str
    figures: tuple = field(default_factory=tuple)


def program(fig: Figure, size: int = DEFAULT_SIZE) -> str:
    """The program of ``fig`` for panels of ``size`` pixels: exactly what runs and is shown.

    Parameters
    ----------
    fig : Figure
    size : int
        Panel edge, within :data:`SIZE_RANGE`.

    Raises
    ------
    ValueError
        If ``size`` is out of range.
    """
    lo, hi = SIZE_RANGE
    if isinstance(size, bool) or not isinstance(size, int) or not lo <= size <= hi:
        raise ValueError(f"atlas: size must be an integer {lo}..{hi} (pixels per panel), "
                         f"got {size!r}")
    return _SIZE_LINE.sub(lambda m: f"S = {size}{m.group('comment') or ''}", fig.code, count=1)


@dataclass
class Run:
    """What running a figure's program gave."""

    seconds: float
    stdout: str
    warnings: list


def run_program(source: str, workdir: Path, filename: str = "<atlas figure>") -> Run:
    """Execute ``source`` as ``__main__`` in a fresh namespace, inside ``workdir``.

    The program's relative paths (``ctx.save("x.png")``, files it writes
    and reads) land in ``workdir``; its standard output is captured.

    Returns
    -------
    Run
        Wall time of the execution, the captured output and the warnings.
    """
    code = compile(source, filename, "exec")
    out = io.StringIO()
    with contextlib.chdir(workdir), contextlib.redirect_stdout(out), \
            warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        t0 = time.perf_counter()
        exec(code, {"__name__": "__main__", "__file__": filename})
        seconds = time.perf_counter() - t0
    return Run(seconds, out.getvalue(), [f"{w.category.__name__}: {w.message}" for w in caught])
