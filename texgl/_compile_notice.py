"""Telling the user that texgl's kernels are being compiled, instead of hanging silently.

The first frame on a machine compiles texgl's Numba kernels (about half a
minute on two cores); later runs load them from the cache (texgl/_cache.py).  When a
compile of texgl's own kernels runs for longer than :data:`NOTICE_AFTER`
seconds, one line on stderr says what is happening and a bar counts the
kernels compiled.  The line is shown once per kernel tree on the machine
(a marker file next to the compiled kernels): once per texgl version, the
only other time everything is compiled again.  ``TEXGL_PROGRESS=0`` turns
off the bar, not the line; ``TEXGL_COMPILE_NOTICE=0`` both (the helper
process of texgl/pipeline/prefetch.py runs with it).

How: a listener on Numba's ``numba:compile`` events (numba.core.event)
follows texgl's compiles; a timer started by the first one prints the
notice if it is still compiling when the timer fires.
"""

from __future__ import annotations

import os
import sys
import threading
import time

#: Seconds of compiling before the notice appears (``TEXGL_COMPILE_NOTICE_AFTER``).
NOTICE_AFTER = float(os.environ.get("TEXGL_COMPILE_NOTICE_AFTER", "1.0"))
#: Seconds without a compile after which the bar closes.
IDLE_CLOSE = 2.0

_MARKER = ".compile-notice-shown"


class _Notice:
    """State of the notice: compiles in flight, the timer, the bar."""

    def __init__(self):
        self.lock = threading.Lock()
        self.depth = 0
        self.timer = None
        self.closer = None
        self.bar = None
        self.shown = None               # None: not decided yet
        self.silent = False             # a command shows its own progress
        self.compiled = 0
        self.started = 0.0

    # --- Numba events ----------------------------------------------------------------

    def start(self, dispatcher) -> None:
        if not _is_texgl(dispatcher):
            return
        with self.lock:
            self.depth += 1
            if self.closer is not None:
                self.closer.cancel()
                self.closer = None
            if self.depth == 1 and self.bar is None and self.timer is None:
                if self.shown is None:
                    self.shown = _marker_exists()
                _import_reporting()
                self.started = time.perf_counter()
                self.timer = threading.Timer(NOTICE_AFTER, self._fire)
                self.timer.daemon = True
                self.timer.start()

    def end(self, dispatcher) -> None:
        if not _is_texgl(dispatcher):
            return
        with self.lock:
            self.depth = max(self.depth - 1, 0)
            self.compiled += 1
            if self.bar is not None:
                self.bar.update(1)
            if self.depth == 0:
                if self.timer is not None:
                    self.timer.cancel()
                    self.timer = None
                if self.bar is not None:
                    self.closer = threading.Timer(IDLE_CLOSE, self._close)
                    self.closer.daemon = True
                    self.closer.start()

    # --- timers ----------------------------------------------------------------------

    def _fire(self) -> None:
        with self.lock:
            if self.timer is not threading.current_thread():
                return                          # cancelled, or replaced by a newer timer
            self.timer = None
            if self.depth == 0 or self.silent:
                return
            if not self.shown:
                self.shown = True
                _write_marker()
                from . import _cache
                print("texgl: compiling its rendering kernels for this machine (once; a first "
                      "frame takes 20-30 s on two cores, cached in "
                      f"{_cache.numba_cache_dir()}). `texgl warmup` does it ahead of time.",
                      file=sys.stderr, flush=True)
            from ._progress import enabled
            if enabled() and self.bar is None:
                from tqdm import tqdm
                self.bar = tqdm(desc="texgl: compiling kernels", unit=" kernels", file=sys.stderr,
                                dynamic_ncols=True, mininterval=0.5, leave=False)

    def _close(self) -> None:
        with self.lock:
            self.closer = None
            if self.bar is not None and self.depth == 0:
                self.bar.close()
                self.bar = None


_NOTICE = _Notice()


def _import_reporting() -> None:
    """Import what the timer thread prints with, on the compiling thread (not at
    ``import texgl``: a program that compiles nothing never loads tqdm)."""
    from . import _cache, _progress  # noqa: F401
    import tqdm  # noqa: F401


def _is_texgl(dispatcher) -> bool:
    mod = getattr(getattr(dispatcher, "py_func", None), "__module__", "") or ""
    return mod.startswith("texgl.")


def _marker_path():
    from . import _cache
    return _cache.numba_cache_dir(create=True) / _MARKER


def _marker_exists() -> bool:
    try:
        return _marker_path().exists()
    except OSError:
        return False


def _write_marker() -> None:
    try:
        _marker_path().touch()
    except OSError:
        pass


def mark_shown() -> None:
    """Do not show the notice (a command that shows its own progress, ``texgl warmup``)."""
    with _NOTICE.lock:
        _NOTICE.shown = True
        _NOTICE.silent = True
    _write_marker()


def install() -> None:
    """Listen to Numba's compile events (idempotent)."""
    from numba.core import event

    if getattr(install, "_done", False) or os.environ.get("TEXGL_COMPILE_NOTICE", "1") == "0":
        return

    class _Listener(event.Listener):
        def on_start(self, ev):
            _NOTICE.start(ev.data.get("dispatcher"))

        def on_end(self, ev):
            _NOTICE.end(ev.data.get("dispatcher"))

    event.register("numba:compile", _Listener())
    install._done = True
