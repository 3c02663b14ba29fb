"""What runs on a worker: one sweep point, one program, one gallery scene.

Nothing here imports Dask, so :func:`render_point` is also the serial
reference that batch results are compared with.  Every task catches its own
errors and returns them as text: a failing point is a record, never a
worker-side exception (which Dask would have to pickle and might retry).
"""

from __future__ import annotations

import hashlib
import inspect
import io
import json
import re
import os
import signal
import subprocess
import sys
import tempfile
import time
import traceback
import types
from pathlib import Path

import numpy as np

__all__ = ["render_point", "FileFunction", "load_function", "call_spec", "warm_up",
           "image_checksum", "encode_png", "decode_png"]

_WARM = {"done": False, "seconds": None}

#: Numba threads per task, set by the local cluster (one core per worker process).
THREADS_ENV = "TEXGL_BATCH_NUMBA_THREADS"


def limit_threads() -> None:
    """Apply THREADS_ENV to the calling thread (numba.set_num_threads is per thread)."""
    n = os.environ.get(THREADS_ENV)
    if not n:
        return
    try:
        import numba
        numba.set_num_threads(max(1, min(int(n), numba.config.NUMBA_NUM_THREADS)))
    except (ImportError, ValueError):
        pass
_LOADED: dict[str, object] = {}            # FileFunction key -> the function, per process


# --- images -----------------------------------------------------------------------------------

def image_checksum(img: np.ndarray) -> str:
    """``'sha256:<hex>'`` of an image's RGBA bytes (top row first) and its shape."""
    a = np.ascontiguousarray(img, dtype=np.uint8)
    h = hashlib.sha256(f"{a.shape}".encode())
    h.update(a.tobytes())
    return "sha256:" + h.hexdigest()


def encode_png(img: np.ndarray, text: dict | None = None) -> bytes:
    """PNG bytes of an (h, w, 4) uint8 image, with ``text`` as tEXt chunks."""
    from PIL import Image, PngImagePlugin
    info = PngImagePlugin.PngInfo()
    for k, v in (text or {}).items():
        info.add_text(k, v)
    buf = io.BytesIO()
    # Level 1: most of the size win of zlib at a fraction of level 6's time (the
    # files are lossless either way; this is what bounds a worker's PNG cost).
    Image.fromarray(np.ascontiguousarray(img, np.uint8), "RGBA").save(
        buf, format="PNG", pnginfo=info, compress_level=1)
    return buf.getvalue()


def decode_png(data_or_path) -> tuple[np.ndarray, dict]:
    """(pixels as (h, w, 4) uint8, tEXt chunks) of a PNG file or bytes."""
    from PIL import Image
    src = io.BytesIO(data_or_path) if isinstance(data_or_path, (bytes, bytearray)) else data_or_path
    with Image.open(src) as im:
        im.load()
        text = dict(getattr(im, "text", {}) or {})
        return np.asarray(im.convert("RGBA")), text


# --- functions named by file ------------------------------------------------------------------

class FileFunction:
    """A function ``NAME`` of the Python file ``PATH``, shipped with the file's source.

    Workers on other machines need not see the file: the source travels in
    the task and each worker process executes it once (as a module named
    after its hash, never as ``__main__``, so the file's
    ``if __name__ == "__main__":`` block does not run).

    Parameters
    ----------
    path : str or Path
    name : str
    """

    def __init__(self, path, name: str):
        self.path = str(Path(path).resolve())
        self.name = name
        self.source = Path(path).read_text()
        self.key = hashlib.sha256(f"{self.path}\0{self.name}\0{self.source}".encode()).hexdigest()[:16]

    def __getstate__(self):
        return {"path": self.path, "name": self.name, "source": self.source, "key": self.key}

    def __setstate__(self, state):
        self.__dict__.update(state)

    def resolve(self):
        """The function itself (the file is executed once per process)."""
        fn = _LOADED.get(self.key)
        if fn is None:
            modname = f"texgl_batch_user_{self.key}"
            mod = types.ModuleType(modname)
            mod.__file__ = self.path
            sys.modules[modname] = mod        # so pickling objects made there works
            folder = os.path.dirname(self.path)
            if os.path.isdir(folder) and folder not in sys.path:
                sys.path.insert(0, folder)    # sibling imports, as when run as a script
            exec(compile(self.source, self.path, "exec"), mod.__dict__)
            fn = getattr(mod, self.name)
            _LOADED[self.key] = fn
        return fn

    def __call__(self, **kwargs):
        return self.resolve()(**kwargs)

    def __repr__(self):
        return f"<FileFunction {self.path}:{self.name}>"


def load_function(spec: str) -> FileFunction:
    """``'FILE.py:FUNC'`` -> a :class:`FileFunction`, checked here first.

    Raises
    ------
    texgl.batch.grid.GridError
        No such file, a syntax or import error in it, no callable FUNC.
    """
    from .grid import GridError
    path, sep, name = str(spec).rpartition(":")
    if not sep or not path or not name:
        raise GridError(f"bad function {spec!r}: expected FILE.py:FUNC")
    if not os.path.isfile(path):
        raise GridError(f"bad function {spec!r}: no such file {path}")
    if not name.isidentifier():
        raise GridError(f"bad function {spec!r}: {name!r} is not a function name")
    ff = FileFunction(path, name)
    try:
        fn = ff.resolve()
    except SyntaxError as e:
        raise GridError(f"bad function {spec!r}: syntax error in {path} line {e.lineno}: {e.msg}") from None
    except AttributeError:
        _LOADED.pop(ff.key, None)
        raise GridError(f"bad function {spec!r}: {path} defines no {name!r}") from None
    except Exception as e:   # the file raised while it was executed
        raise GridError(f"bad function {spec!r}: executing {path} raised "
                        f"{type(e).__name__}: {e}") from None
    if not callable(fn):
        raise GridError(f"bad function {spec!r}: {name} is a {type(fn).__name__}, not a function")
    return ff


def call_spec(func) -> tuple[set, bool]:
    """(named parameters, takes **kwargs) of ``func``."""
    target = func.resolve() if isinstance(func, FileFunction) else func
    try:
        sig = inspect.signature(target)
    except (TypeError, ValueError):
        return set(), True                    # builtins etc.: let the call decide
    names, var_kw = set(), False
    for p in sig.parameters.values():
        if p.kind is p.VAR_KEYWORD:
            var_kw = True
        elif p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY):
            names.add(p.name)
    return names, var_kw


# --- one sweep point --------------------------------------------------------------------------

def render_point(func, params: dict, size) -> np.ndarray:
    """Render one point: ``func(**params)`` into a fresh current context of ``size``.

    This is exactly what a batch task does, so a loop over it is the serial
    run that batch results must equal bit for bit.

    Parameters
    ----------
    func : callable
        Draws with ``texgl.GL``/``GLU``/``GLUT`` calls into the current
        context.  If it has a parameter ``renderer`` it gets a fresh
        :class:`texgl.api.Renderer` of ``size`` (whose context is current);
        a parameter ``context`` gets the :class:`texgl.Context`.
    params : dict
        Keyword arguments.
    size : (int, int)
        Width and height.

    Returns
    -------
    numpy.ndarray
        (h, w, 4) uint8, top row first (``Context.image()`` after ``func``).
    """
    import texgl
    from texgl import config

    w, h = size
    names, _ = call_spec(func)
    saved = (config.ERROR_CHECKING, config.GL1_LAMBDA_SWITCH)
    try:
        kwargs = dict(params)
        if "renderer" in names:
            from texgl import api
            renderer = api.Renderer(w, h)
            ctx = renderer.context
            kwargs["renderer"] = renderer
        else:
            ctx = texgl.Context(w, h)
        if "context" in names:
            kwargs["context"] = ctx
        func(**kwargs)
        ctx.make_current()
        return np.array(ctx.image(), dtype=np.uint8, copy=True)
    finally:
        # A point that switches texgl's global settings must not leak them
        # into the next point on this worker.
        config.ERROR_CHECKING, config.GL1_LAMBDA_SWITCH = saved


def _task_budget() -> int | None:
    """This task's share of the worker's memory limit, for texgl.config.MAX_ALLOCATION.

    Half of (memory limit / threads): a point whose allocation would exceed
    it gets GL_OUT_OF_MEMORY (a failed point) instead of pushing the worker
    over its limit (where Dask's nanny would kill it).
    """
    try:
        from distributed import get_worker
        w = get_worker()
    except (ImportError, ValueError):
        return None
    limit = getattr(getattr(w, "memory_manager", None), "memory_limit", None) or getattr(
        w, "memory_limit", None)
    if not limit:
        return None
    return int(limit) // max(1, int(getattr(w, "state", w).nthreads)) // 2


def sweep_task(func, params: dict, size, index: int, encode: str, params_json: str | None) -> dict:
    """Worker side of render_sweep: one point -> a result record.

    ``encode`` is 'png' (PNG bytes with the parameters and checksum as tEXt)
    or 'array' (the raw image).
    """
    from texgl import config
    t0 = time.perf_counter()
    limit_threads()
    saved = config.MAX_ALLOCATION
    budget = _task_budget()
    if budget is not None:
        config.MAX_ALLOCATION = min(saved, budget)
    try:
        img = render_point(func, params, size)
        checksum = image_checksum(img)
        if encode == "png":
            data = encode_png(img, {"texgl:params": params_json or "{}", "texgl:checksum": checksum})
        else:
            data = img
        return {"index": index, "ok": True, "data": data, "checksum": checksum,
                "seconds": time.perf_counter() - t0, "pid": os.getpid()}
    except Exception as e:
        return {"index": index, "ok": False, "error": f"{type(e).__name__}: {e}",
                "traceback": traceback.format_exc(), "seconds": time.perf_counter() - t0,
                "pid": os.getpid()}
    finally:
        config.MAX_ALLOCATION = saved


# --- warm-up ----------------------------------------------------------------------------------

def warm_up() -> float:
    """Load texgl and its common kernels in this process, once; returns the seconds it took.

    Draws a small lit, depth-tested, mipmapped-textured sphere and a
    teapot, which loads (or, on a cold cache, compiles) the kernels most
    frames use, from the shared Numba cache directory.
    """
    if _WARM["done"]:
        return 0.0
    t0 = time.perf_counter()
    limit_threads()
    import texgl
    from texgl.GL import (GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_DEPTH_TEST, GL_LIGHT0,
                          GL_LIGHTING, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR, GL_MODELVIEW,
                          GL_PROJECTION, GL_RGBA, GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                          GL_TEXTURE_MIN_FILTER, GL_UNSIGNED_BYTE, glBindTexture, glClear,
                          glEnable, glFinish, glGenTextures, glLoadIdentity, glMatrixMode,
                          glTexParameteri, glTranslatef)
    from texgl.GLU import (gluBuild2DMipmaps, gluDeleteQuadric, gluNewQuadric, gluPerspective,
                           gluQuadricTexture, gluSphere)
    from texgl.GLUT import glutSolidTeapot

    ctx = texgl.Context(32, 32)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(45, 1, 0.5, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -4)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    checker = ((np.indices((8, 8)).sum(0) % 2) * 255).astype(np.uint8)
    rgba = np.dstack([checker, checker, checker, np.full_like(checker, 255)])
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, rgba)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glEnable(GL_TEXTURE_2D)
    q = gluNewQuadric()
    gluQuadricTexture(q, True)
    gluSphere(q, 1.0, 8, 6)
    gluDeleteQuadric(q)
    glutSolidTeapot(0.5)
    glFinish()
    ctx.image()
    _WARM["done"] = True
    _WARM["seconds"] = time.perf_counter() - t0
    return _WARM["seconds"]


# --- one GLUT program -------------------------------------------------------------------------

def _texgl_root() -> str:
    import texgl
    return str(Path(texgl.__file__).resolve().parent.parent)


def _kill_group(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError, AttributeError):
        proc.kill()


#: Bytes of a program's stdout and stderr kept (the end), so a chatty program's
#: result stays small.
MAX_OUTPUT = 256 << 10


def _tail(data: bytes) -> str:
    if len(data) > MAX_OUTPUT:
        data = b"[... %d bytes cut ...]\n" % (len(data) - MAX_OUTPUT) + data[-MAX_OUTPUT:]
    return data.decode(errors="replace")


def program_task(path: str, source: bytes, frames: int, timeout: float, index: int,
                 keys_env: dict | None = None, every_frame: bool = False) -> dict:
    """Worker side of run_programs: ``texgl run PROG`` in a child process, with a timeout.

    The child is what makes a crash (even a segfault or ``os._exit``) or a
    hang cost one program and not the worker.  It runs the program in its
    own folder (so relative texture paths resolve) if the worker can see
    the file, else from a copy of ``source`` in a temporary folder; the
    windows are saved by TEXGL_GLUT_OUTPUT after TEXGL_GLUT_FRAMES frames
    (``every_frame``: every frame, numbered, and each window's last one as
    without it).
    """
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="texgl-run-") as tmp:
        prog = path
        if not os.path.isfile(prog) or Path(prog).read_bytes() != source:
            prog = os.path.join(tmp, os.path.basename(path) or "program.py")
            Path(prog).write_bytes(source)
        outdir = os.path.join(tmp, "frames")
        os.mkdir(outdir)
        env = dict(os.environ)
        env["TEXGL_GLUT_FRAMES"] = str(int(frames))
        env["TEXGL_GLUT_OUTPUT"] = os.path.join(outdir, "window%04d.png" if every_frame
                                                else "window.png")
        env.update(keys_env or {})
        # The child must run the same texgl as this worker (a source tree on
        # sys.path, not necessarily the installed one).
        root = _texgl_root()
        env["PYTHONPATH"] = os.pathsep.join([root] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
        cmd = [sys.executable, "-m", "texgl.cli", "run", prog]
        proc = subprocess.Popen(cmd, cwd=os.path.dirname(os.path.abspath(prog)), env=env,
                                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, start_new_session=True)
        status = "ok"
        try:
            out, err = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            _kill_group(proc)
            out, err = proc.communicate()
            status = "timeout"
        code = proc.returncode
        if status == "ok" and code != 0:
            status = "failed"
        files = []
        for name in sorted(os.listdir(outdir)):
            if name.endswith(".png"):
                data = Path(outdir, name).read_bytes()
                try:
                    img, _ = decode_png(data)
                    checksum = image_checksum(img)
                except Exception:              # a half-written file of a killed child
                    continue
                # window.png / window0007.png is the first window, window-<id>.png /
                # window0007-<id>.png the others.
                m = _WINDOW_FILE.fullmatch(name)
                if m is None:
                    continue
                files.append({"window": m.group(2), "frame": int(m.group(1)) if m.group(1) else None,
                              "data": data, "checksum": checksum})
        if every_frame:
            files += _last_frames(files)
    if status == "ok" and not files:
        status = "failed"
        err = (err or b"") + b"\ntexgl batch: the program saved no window (did it reach glutMainLoop?)\n"
    return {"index": index, "path": path, "status": status, "exit_code": code,
            "stdout": _tail(out), "stderr": _tail(err),
            "files": files, "seconds": time.perf_counter() - t0, "timeout": timeout}


_WINDOW_FILE = re.compile(r"window(\d+)?(?:-(\d+))?\.png")


def _last_frames(files: list) -> list:
    """Each window's highest-numbered frame again, as the un-numbered file."""
    last = {}
    for f in files:
        if f["frame"] is not None and (f["window"] not in last
                                       or f["frame"] > last[f["window"]]["frame"]):
            last[f["window"]] = f
    return [dict(f, frame=None) for f in last.values()]


# --- one gallery scene ------------------------------------------------------------------------

def gallery_task(name: str) -> dict:
    """Render one registry scene for the gallery: PNG bytes (or the traceback) and the time."""
    t0 = time.perf_counter()
    limit_threads()
    try:
        from texgl.scenes import get, render_texgl
        img = np.asarray(render_texgl(get(name)), np.uint8)
        return {"name": name, "ok": True, "data": encode_png(img), "checksum": image_checksum(img),
                "ms": 1000 * (time.perf_counter() - t0)}
    except Exception:
        return {"name": name, "ok": False, "error": traceback.format_exc(),
                "ms": 1000 * (time.perf_counter() - t0)}


def dumps(obj) -> str:
    """Compact JSON for manifests (NaN allowed, as Python's json writes it)."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"))
