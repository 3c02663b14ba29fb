"""Compiling the tile kernels in a second process while the first compiles the front end.

On a machine whose kernel cache is empty the first frame compiles two
independent sets of kernels: the front end's (at the first draw) and the
tile back end's (at the first flush).  Numba compiles one function at a
time per process, but the two sets share nothing since stages call each
other through addresses (kernels/link.py), so :func:`start` -- called when
a context is created -- starts ``python -m texgl.pipeline.prefetch``, which
compiles the back end into the shared cache while this process goes on.

The work is split in :data:`UNITS` (the front end's triangle clipping, then
the shader, the tile kernel, level filtering, sampling), each claimed by a
lock file and marked done by a marker file next to the compiled kernels.
The helper takes them in order.  The first draw waits for the helper's
triangle clipping (kernels/link.py ``COMPILE_GUARD``, :func:`_guard`); the
first flush (:func:`wait`) compiles the back-end units nobody has claimed
yet, the largest first as the helper does, so both processes work until
the back end is built, then waits for the units the helper is still
compiling and loads them from the cache.

Only one helper per cache runs: a lock file, created atomically, names the
host and process id of the helper; other processes (Dask workers, parallel
test runs) share its units instead of starting their own.  A lock whose
process is gone, or one older than :data:`WAIT_LIMIT`, is stale and taken
over.  The helper checks that it compiles into the same kernel tree before
it writes the marker.  A marker file says the back end is compiled; with it
present, :func:`start` costs one ``stat``.  ``TEXGL_PREFETCH=0`` turns all
of this off (the back end then compiles at the first flush, in the process
itself), as does a machine with one CPU.
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

#: How long a process waits for another one's compile before doing it itself (s).
WAIT_LIMIT = 900.0

_MARKER = ".tile-kernels-compiled"
_LOCK = ".tile-kernels-compiling"

#: The compile units the helper takes, in order: the front end's clipping
#: (needed last by the first draw, which waits for it), then the back end,
#: the largest first.  "tiles" is binning and the tile kernel: the helper
#: compiles it by running a cleared frame, the first flush for its own
#: frame's argument types (scene.Scene._compile_tiles).
UNITS = ("triangle clipping", "shader", "tiles", "texture filtering", "texture sampling")
_BACK_UNITS = UNITS[1:]
#: The units compiled through kernels/link.py (all but "tiles"), and those
#: this process is compiling.
_SHARED = frozenset(UNITS) - {"tiles"}
_CLAIMED = set()

_state = {"started": False, "proc": None, "waited": False}
_WAIT_LOCK = threading.Lock()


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
    from .kernels import link
    link.COMPILE_GUARD = _guard                 # a helper may share the front end's units
    try:
        marker, lock = _paths()
        if marker.exists() or not _take(lock):
            return                              # compiled, or another process compiles it
    except OSError:
        return                                  # no cache to share: compile here
    import texgl
    from .. import _cache
    pkg_root = str(Path(texgl.__file__).resolve().parents[1])
    # The helper prints nothing: Numba's colouring of the error messages it
    # builds (and discards) while typing is about 5% of its compile time.
    env = dict(os.environ, TEXGL_PREFETCH="0", TEXGL_PROGRESS="0", TEXGL_COMPILE_NOTICE="0",
               NUMBA_DISABLE_ERROR_MESSAGE_HIGHLIGHTING="1",
               TEXGL_CACHE_DIR=str(_cache.cache_dir(create=True)),
               PYTHONPATH=os.pathsep.join([pkg_root] + [p for p in os.environ.get(
                   "PYTHONPATH", "").split(os.pathsep) if p]))
    # -P: the helper's current directory must not shadow texgl or numba; the
    # parent's interpreter flags (-s, -E, ...) go along, so it imports the same ones.
    cmd = [sys.executable, "-P", *subprocess._args_from_interpreter_flags(), "-m",
           "texgl.pipeline.prefetch", str(lock), str(marker.parent)]
    try:
        proc = subprocess.Popen(cmd, env=env, stdin=subprocess.DEVNULL,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)
    except OSError:
        lock.unlink(missing_ok=True)
        return
    _write_lock(lock, proc.pid)
    _state["proc"] = proc


def _lock_text(pid: int) -> str:
    return f"{socket.gethostname()} {pid}"


def _write_lock(lock: Path, pid: int) -> None:
    tmp = lock.with_name(f"{lock.name}.{os.getpid()}.tmp")
    tmp.write_text(_lock_text(pid))
    os.replace(tmp, lock)


def _take(lock: Path) -> bool:
    """Create ``lock`` holding this process's id, atomically; False if it exists
    and is not stale (:func:`_stale`)."""
    tmp = lock.with_name(f"{lock.name}.{os.getpid()}.tmp")
    tmp.write_text(_lock_text(os.getpid()))
    try:
        for _ in range(2):
            try:
                os.link(tmp, lock)              # fails if the lock exists
                return True
            except FileExistsError:
                if not _stale(lock):
                    return False
                lock.unlink(missing_ok=True)
        return False
    finally:
        tmp.unlink(missing_ok=True)


def _stale(lock: Path) -> bool:
    """A lock whose compiler cannot still be compiling: older than WAIT_LIMIT, or
    naming a process of this host that no longer runs."""
    try:
        if time.time() - lock.stat().st_mtime > WAIT_LIMIT:
            return True
        host, pid = lock.read_text().split()
        pid = int(pid)
    except (OSError, ValueError):
        return False                            # gone, or being replaced
    if host != socket.gethostname():
        return False                            # another machine's: only its age tells
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except OSError:
        return False
    return False


def wait(texturing: bool = True, compile_tiles=None) -> None:
    """Before the first flush: compile the back-end units it needs (sampling and
    filtering only when it textures) that a helper has not started, the
    largest first, then wait for the ones the helper is compiling.
    ``compile_tiles()`` compiles the "tiles" unit for this process's frames
    (without it, the frame's run compiles them, unshared)."""
    if _state["waited"] or not _enabled():
        return
    with _WAIT_LOCK:                            # every thread waits for the same helper
        if _state["waited"]:
            return
        try:
            if _sharing():
                _share_back_end(_BACK_UNITS if texturing else _BACK_UNITS[:2], compile_tiles)
        finally:
            _state["waited"] = True


def _share_back_end(units: tuple, compile_tiles=None) -> None:
    # Both processes take the largest unit nobody has claimed (UNITS is in that
    # order): on two cores that balances the work best.
    for name in units:
        if name != "tiles":
            _compile_unit_if_free(name)
        elif compile_tiles is not None:
            _compile_unit_if_free(name, compile_tiles)
    for name in units:
        _wait_for_unit(name)


def _wait_for_unit(name: str) -> None:
    """Wait while another process compiles unit ``name`` (until it is done, or
    its compiler died: then it compiles here, at first use)."""
    done, lock = _unit_paths(name)
    said = False
    t0 = time.monotonic()
    while lock.exists() and not done.exists() and time.monotonic() - t0 < WAIT_LIMIT:
        if _stale(lock):
            break
        if not said:
            _say_waiting()
            said = True
        time.sleep(0.05)


def _guard(name: str, compile) -> None:
    """kernels/link.py's COMPILE_GUARD: a unit another process compiles is waited
    for, then loaded from the cache; one nobody has claimed is claimed and
    compiled here (a frame's sampling after an untextured first frame, the
    first draw's triangle clipping)."""
    if name in _SHARED and name not in _CLAIMED and _sharing():
        if not _compile_unit_if_free(name, compile):
            _wait_for_unit(name)
    compile()


def _sharing() -> bool:
    try:
        marker, lock = _paths()
    except OSError:
        return False
    return not marker.exists() and _helper_running(lock)


def _helper_running(lock: Path) -> bool:
    """Whether a helper is compiling the back end: this process's, or (its lock
    held) another one's; a dead helper's lock is removed."""
    proc = _state["proc"]
    if proc is not None:
        return proc.poll() is None
    if not lock.exists():
        return False
    if _stale(lock):
        lock.unlink(missing_ok=True)            # its compiler died: compile here
        return False
    return True


def _unit_paths(name: str) -> tuple[Path, Path]:
    from .. import _cache
    d = _cache.numba_cache_dir(create=True)
    stem = ".unit-" + name.replace(" ", "-")
    return d / f"{stem}.done", d / f"{stem}.lock"


def _compile_unit_if_free(name: str, compile=None) -> bool:
    """Compile unit ``name`` (``compile()``, or :func:`_compile_unit`) unless it is
    compiled or another process compiles it."""
    done, lock = _unit_paths(name)
    if done.exists() or not _take(lock):
        return False
    _CLAIMED.add(name)
    try:
        if compile is None:
            _compile_unit(name)
        else:
            compile()
        done.touch()
    finally:
        _CLAIMED.discard(name)
        lock.unlink(missing_ok=True)
    return True


def _compile_unit(name: str) -> None:
    from .kernels import primitives, sample, tile
    if name == "triangle clipping":
        primitives.CLIP_TRIANGLES.address(primitives.clip_triangles)
    elif name == "shader":
        tile.SHADE.address(tile._shade_batch)
    elif name == "texture filtering":
        sample.levels_address()
    elif name == "texture sampling":
        sample.SAMPLE_UNIT.address(sample.sample_unit)
    else:                                       # "tiles": a cleared frame runs them
        import texgl
        from texgl import GL
        texgl.Context(8, 8)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)
        GL.glFinish()


def _say_waiting() -> None:
    from .._progress import enabled
    if enabled():
        print("texgl: waiting for the kernels a second process is compiling", file=sys.stderr,
              flush=True)


def _forget_helper() -> None:
    # A forked child did not start the helper: it waits on the lock file instead.
    _state["proc"] = None


os.register_at_fork(after_in_child=_forget_helper)


def _compile_back_end() -> None:
    """What the helper compiles: every unit nobody else has claimed, in order."""
    for name in UNITS:
        _compile_unit_if_free(name)


def _main(argv: list[str]) -> int:
    import gc
    gc.disable()        # a short-lived compiler: the collector's passes cost 4% of it
    lock, expected = Path(argv[0]), Path(argv[1])
    ok = False
    try:
        from .. import _cache
        if _cache.numba_cache_dir(create=True).resolve() != expected.resolve():
            return 1                            # another texgl or numba: its kernels, not ours
        _compile_back_end()
        ok = True
    finally:
        if ok:
            (expected / _MARKER).touch()
        lock.unlink(missing_ok=True)
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
