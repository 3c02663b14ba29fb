"""Compiling the tile kernels in a second process while the first compiles the front end.

On a machine whose kernel cache is empty the first frame compiles two
independent sets of kernels: the front end's (at the first draw) and the
tile back end's (at the first flush).  Numba compiles one function at a
time per process, but the two sets share nothing since stages call each
other through addresses (kernels/link.py), so :func:`start` -- called when
a context is created -- starts ``python -m texgl.pipeline.prefetch``, which
compiles the back end into the shared cache while this process goes on;
the first flush calls :func:`wait`, then loads the back end from the cache.

Only one process per cache compiles the back end: a lock file next to the
compiled kernels holds the helper's process id; other processes (Dask
workers, parallel test runs) wait for it instead of compiling the same
kernels.  A marker file says the back end is compiled; with it present,
:func:`start` costs one ``stat``.  ``TEXGL_PREFETCH=0`` turns all of this off
(the back end then compiles at the first flush, in the process itself), as
does a machine with one CPU.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

#: How long a process waits for another one's compile before doing it itself (s).
WAIT_LIMIT = 900.0

_MARKER = ".tile-kernels-compiled"
_LOCK = ".tile-kernels-compiling"

_state = {"started": False, "proc": None, "waited": False}


def _enabled() -> bool:
    return (os.environ.get("TEXGL_PREFETCH", "1").strip() != "0"
            and (os.cpu_count() or 1) > 1)


def _paths() -> tuple[Path, Path]:
    from .. import _cache
    d = _cache.numba_cache_dir(create=True)
    return d / _MARKER, d / _LOCK


def start() -> None:
    """Start compiling the back end in a helper process, unless it is compiled (or
    being compiled) already.  Called once per process, when a context is made."""
    if _state["started"] or not _enabled():
        return
    _state["started"] = True
    try:
        marker, lock = _paths()
        if marker.exists():
            return
        fd = os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
    except FileExistsError:
        return                                  # another process is compiling it
    except OSError:
        return                                  # no cache to share: compile here
    import texgl
    from .. import _cache
    pkg_root = str(Path(texgl.__file__).resolve().parents[1])
    env = dict(os.environ, TEXGL_PREFETCH="0", TEXGL_PROGRESS="0",
               TEXGL_CACHE_DIR=str(_cache.cache_dir(create=True)),
               PYTHONPATH=os.pathsep.join([pkg_root] + [p for p in os.environ.get(
                   "PYTHONPATH", "").split(os.pathsep) if p]))
    try:
        proc = subprocess.Popen([sys.executable, "-m", "texgl.pipeline.prefetch", str(lock)],
                                env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True)
    except OSError:
        os.close(fd)
        lock.unlink(missing_ok=True)
        return
    os.write(fd, str(proc.pid).encode())
    os.close(fd)
    _state["proc"] = proc


def wait() -> None:
    """Before the first flush: let a helper that compiles the back end finish."""
    if _state["waited"]:
        return
    _state["waited"] = True
    proc = _state["proc"]
    if proc is not None:
        try:
            proc.wait(timeout=WAIT_LIMIT)
        except subprocess.TimeoutExpired:
            proc.kill()
        return
    if not _enabled():
        return
    try:
        marker, lock = _paths()
    except OSError:
        return
    t0 = time.monotonic()
    while lock.exists() and not marker.exists() and time.monotonic() - t0 < WAIT_LIMIT:
        if not _alive(lock):
            lock.unlink(missing_ok=True)        # its compiler died: compile here
            return
        time.sleep(0.2)


def _alive(lock: Path) -> bool:
    try:
        pid = int(lock.read_text() or "0")
    except (OSError, ValueError):
        return True                             # being written: assume alive
    if pid <= 0:
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _compile_back_end() -> None:
    """What the helper compiles: the tile kernels with the shader, and texture sampling."""
    import numpy as np

    import texgl
    from texgl import GL
    from .kernels import tile

    texgl.Context(8, 8)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
    GL.glFinish()                 # binning, the tile kernel and the shader
    tile.link_texturing(np.zeros(tile.N_LINKS, np.int64))


def _main(argv: list[str]) -> int:
    lock = Path(argv[0])
    ok = False
    try:
        _compile_back_end()
        ok = True
    finally:
        if ok:
            (lock.parent / _MARKER).touch()
        lock.unlink(missing_ok=True)
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
