"""Where texgl keeps its on-disk caches: a per-user cache directory, never the package.

Numba compiles texgl's kernels on first use and caches the machine code on
disk (``@njit(cache=True)``).  Numba's default puts those files into
``__pycache__`` next to each source file -- inside site-packages for an
installed texgl.  That breaks read-only installs and, worse, leaves folders
behind that a later ``pip install -e`` cannot remove and that then shadow the
editable install.  texgl therefore sends its own kernels' caches to

* ``$TEXGL_CACHE_DIR`` when that variable is set, else
* the per-user cache directory (``platformdirs.user_cache_dir("texgl")``:
  ``~/.cache/texgl`` on Linux), else, when neither can be written,
* ``<tempdir>/texgl-cache-<uid>``.

How: :func:`install_numba_locator` puts :class:`TexglCacheLocator` first in
Numba's list of cache locators.  Numba asks its locators for a cache
directory when a function is *decorated* (``FunctionCache`` is created in
``Dispatcher.enable_caching``), so the locator must be in place before
texgl's kernel modules are imported; ``texgl/__init__.py`` installs it first
thing.  It does not matter whether numba itself was imported before texgl:
unlike ``NUMBA_CACHE_DIR`` (read from the environment when numba is
imported, and again by ``numba.core.config.reload_config`` only when some
``NUMBA_*`` variable changed) the locator is consulted per function, and it
answers only for texgl's own source files, so the user's other Numba
functions keep Numba's defaults.

The cache is keyed by content, not by location: the directory of an entry
is ``numba/<numba version>/<hash of texgl/pipeline/**.py>/<package-relative
folder>`` and Numba's freshness stamp is the hash of the function's file.
Two installs of the same sources (a ``pip install .`` and a ``pip install
-e .`` of the same tree, say) therefore share compiled kernels, and two
different trees (worktrees, versions) never read each other's -- a kernel
that calls a kernel of another file is compiled together with it, so the
whole kernel tree is part of the key.  The last :data:`KEEP_TREES` trees are
kept; older ones are removed when a new one is created.

``texgl cache --info`` and ``texgl cache --clear`` (:mod:`texgl.cli`) show
and empty the directory.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
import time
from pathlib import Path

__all__ = ["cache_dir", "numba_cache_dir", "install_numba_locator", "info", "clear",
           "stray_package_caches", "KEEP_TREES"]

#: Kernel trees (distinct sources) whose compiled code is kept.
KEEP_TREES = 8

_PACKAGE = Path(__file__).resolve().parent
_state = {"dir": None, "tree": None, "pruned": False}


def _writable(path: Path) -> bool:
    try:
        path.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
        return True
    except OSError:
        return False


def _user_cache_root() -> Path:
    try:
        import platformdirs
        return Path(platformdirs.user_cache_dir("texgl", appauthor=False))
    except ImportError:                       # pragma: no cover - platformdirs is a dependency
        base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        return Path(base) / "texgl"


def cache_dir(create: bool = False) -> Path:
    """texgl's cache directory (see the module docstring for the order of choices).

    Parameters
    ----------
    create : bool
        Create it (and fall back to the temporary directory when the
        preferred one cannot be written).

    Returns
    -------
    pathlib.Path
    """
    env = os.environ.get("TEXGL_CACHE_DIR")
    preferred = Path(env).expanduser() if env else _user_cache_root()
    if not create:
        return preferred
    if _state["dir"] is not None:
        return _state["dir"]
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    for cand in (preferred, Path(tempfile.gettempdir()) / f"texgl-cache-{uid}"):
        if _writable(cand):
            _state["dir"] = cand
            return cand
    _state["dir"] = preferred
    return preferred


def _tree_key() -> str:
    """Hash of every .py file under texgl/pipeline (where the kernels live), with paths."""
    if _state["tree"] is None:
        h = hashlib.sha256()
        root = _PACKAGE / "pipeline"
        for dirpath, dirnames, filenames in os.walk(root):
            dirnames[:] = sorted(d for d in dirnames if d != "__pycache__")
            for name in sorted(filenames):
                if name.endswith(".py"):
                    p = Path(dirpath) / name
                    h.update(p.relative_to(_PACKAGE).as_posix().encode())
                    h.update(b"\0")
                    h.update(p.read_bytes())
                    h.update(b"\0")
        _state["tree"] = h.hexdigest()[:20]
    return _state["tree"]


def _numba_version() -> str:
    try:
        import numba
        return numba.__version__
    except ImportError:                       # pragma: no cover
        return "none"


def numba_cache_dir(create: bool = False) -> Path:
    """The folder holding compiled kernels of the running texgl sources."""
    base = cache_dir(create) / "numba" / _numba_version()
    path = base / _tree_key()
    if create:
        path.mkdir(parents=True, exist_ok=True)
        now = time.time()
        try:
            os.utime(path, (now, now))           # most recently used tree
        except OSError:
            pass
        if not _state["pruned"]:
            _state["pruned"] = True
            _prune(base, keep=path)
    return path


def _prune(base: Path, keep: Path) -> None:
    """Remove all but the :data:`KEEP_TREES` most recently used kernel trees."""
    try:
        trees = sorted((p for p in base.iterdir() if p.is_dir()),
                       key=lambda p: p.stat().st_mtime, reverse=True)
    except OSError:
        return
    for old in trees[KEEP_TREES:]:
        if old != keep:
            shutil.rmtree(old, ignore_errors=True)


def _file_hash(path: str) -> str:
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def _is_texgl_file(py_file) -> bool:
    try:
        Path(py_file).resolve().relative_to(_PACKAGE)
        return True
    except (ValueError, OSError):
        return False


def _make_locator_class():
    from numba.core import caching

    class TexglCacheLocator(caching._CacheLocator):
        """Numba cache locator for texgl's own kernels (see :mod:`texgl._cache`)."""

        def __init__(self, py_func, py_file):
            self._py_file = py_file
            self._lineno = py_func.__code__.co_firstlineno
            rel = Path(py_file).resolve().relative_to(_PACKAGE).parent
            self._cache_path = str(numba_cache_dir(create=True) / rel)

        def get_cache_path(self):
            return self._cache_path

        def get_source_stamp(self):
            # Content, not mtime: copies of the same file (other installs) share entries.
            return _file_hash(self._py_file)

        def get_disambiguator(self):
            return str(self._lineno)

        @classmethod
        def from_function(cls, py_func, py_file):
            if not os.path.isfile(py_file) or not _is_texgl_file(py_file):
                return None
            self = cls(py_func, py_file)
            try:
                self.ensure_cache_path()
            except OSError:
                return None
            return self

    return TexglCacheLocator


def install_numba_locator() -> bool:
    """Put texgl's locator first in Numba's cache locator list (idempotent).

    Returns
    -------
    bool
        False when numba's caching module does not have the expected shape
        (then Numba's defaults apply).
    """
    try:
        from numba.core import caching
        # ``_CacheImpl`` until numba 0.60, ``CacheImpl`` since.
        impl = getattr(caching, "CacheImpl", None) or getattr(caching, "_CacheImpl")
        classes = impl._locator_classes
        caching._CacheLocator                  # noqa: B018 - the base class must exist
    except (ImportError, AttributeError):      # pragma: no cover - other numba layouts
        return False
    if any(getattr(c, "__name__", "") == "TexglCacheLocator" for c in classes):
        return True
    classes.insert(0, _make_locator_class())
    return True


def stray_package_caches() -> list[Path]:
    """Numba cache files inside the texgl package itself (left by older texgl versions)."""
    out = []
    for dirpath, dirnames, filenames in os.walk(_PACKAGE):
        if os.path.basename(dirpath) == "__pycache__":
            out.extend(Path(dirpath) / f for f in filenames if f.endswith((".nbi", ".nbc")))
    return sorted(out)


def _tree_size(path: Path) -> tuple[int, int]:
    files, size = 0, 0
    for dirpath, _, filenames in os.walk(path):
        for f in filenames:
            try:
                size += os.path.getsize(os.path.join(dirpath, f))
                files += 1
            except OSError:
                pass
    return files, size


def info() -> dict:
    """What is cached: directories, file counts and sizes.

    Returns
    -------
    dict
        ``dir`` (the cache directory), ``numba_dir`` (this source tree's
        kernels), ``files``/``bytes`` (everything under ``dir``),
        ``kernel_files`` (this tree's), ``trees`` (kernel trees kept),
        ``stray`` (Numba files found inside the package).
    """
    d = cache_dir()
    files, size = _tree_size(d) if d.exists() else (0, 0)
    nd = numba_cache_dir()
    kfiles, _ = _tree_size(nd) if nd.exists() else (0, 0)
    base = nd.parent
    trees = len([p for p in base.iterdir() if p.is_dir()]) if base.exists() else 0
    return {"dir": str(d), "numba_dir": str(nd), "files": files, "bytes": size,
            "kernel_files": kfiles, "trees": trees,
            "stray": [str(p) for p in stray_package_caches()],
            "source": "TEXGL_CACHE_DIR" if os.environ.get("TEXGL_CACHE_DIR") else "user cache"}


def clear() -> tuple[int, int]:
    """Delete texgl's cache directory and any stray Numba files in the package.

    Returns
    -------
    (files, bytes) removed.
    """
    d = cache_dir()
    files, size = _tree_size(d) if d.exists() else (0, 0)
    if d.exists():
        shutil.rmtree(d, ignore_errors=True)
    for p in stray_package_caches():
        try:
            size += p.stat().st_size
            p.unlink()
            files += 1
        except OSError:
            pass
    _state["pruned"] = False
    return files, size
