"""Progress bars for long work (the gallery, the Numba warm-up, batch renders).

One place decides how progress is shown, so every command looks the same: a
tqdm bar on stderr with the item's name, the count, the elapsed time and the
ETA.  ``TEXGL_PROGRESS=0`` (or ``quiet=True``) turns it off; stdout is left for
the command's own output (paths, tables), so ``texgl gallery out/ | cat`` stays
clean.
"""

from __future__ import annotations

import os
import sys
from typing import Iterable, Iterator, TypeVar

from tqdm import tqdm

T = TypeVar("T")

__all__ = ["progress", "enabled"]


def enabled(quiet: bool = False) -> bool:
    """Whether progress bars are shown: not when ``quiet`` or ``TEXGL_PROGRESS=0``."""
    return not quiet and os.environ.get("TEXGL_PROGRESS", "1").strip().lower() not in (
        "0", "false", "no", "off")


def progress(items: Iterable[T], *, desc: str, total: int | None = None,
             unit: str = "item", name=None, quiet: bool = False) -> Iterator[T]:
    """Iterate over ``items`` with a progress bar on stderr.

    Parameters
    ----------
    items : iterable
        What to iterate over.
    desc : str
        What is being done, e.g. ``"gallery"``.
    total : int, optional
        The number of items, when ``len(items)`` does not give it.
    unit : str
        What one item is called (``"scene"``, ``"kernel"``).
    name : callable, optional
        ``name(item)`` is shown beside the bar while the item is worked on.
    quiet : bool
        Show nothing.

    Yields
    ------
    The items of ``items``, in order.

    Examples
    --------
    >>> for n in progress(range(3), desc="demo", quiet=True):
    ...     pass
    """
    if total is None and hasattr(items, "__len__"):
        total = len(items)
    bar = tqdm(items, desc=desc, total=total, unit=unit, file=sys.stderr,
               disable=not enabled(quiet), dynamic_ncols=True, mininterval=0.25,
               bar_format="{desc}: {n_fmt}/{total_fmt} |{bar}| {elapsed}<{remaining}{postfix}")
    with bar:
        for item in bar:
            if name is not None:
                bar.set_postfix_str(str(name(item)), refresh=False)
            yield item
