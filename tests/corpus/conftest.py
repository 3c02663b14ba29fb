"""Session fixtures of the corpus tests: PyOpenGL-Demo's GLUT programs on Mesa and on texgl.

The programs come from the installed PyPI package ``PyOpenGL-Demo`` (a pinned
test dependency; its modules live under ``OpenGL_Demo``).  The package is
copied once per session into a temporary directory, so programs that write
files write them there, and each program runs with its own directory as the
working directory (they load their textures by relative path).

- Mesa (the reference): ``tests/corpus/mesa_glut_run.py`` per program and
  driver (softpipe, llvmpipe), real freeglut on private Xvfb servers (one per
  worker, so no other window covers the one being read).  Set
  ``TEXGL_MESA_CACHE=DIR`` to keep these renders between sessions (keyed by
  a hash of the program, the harness and the run settings).
- texgl: ``tests/corpus/texgl_glut_run.py`` (``texgl run``) per program.

Both run two subprocesses at a time.  Missing Mesa, freeglut or Xvfb is
never a silent skip: the tests fail with the reason, unless
``TEXGL_ALLOW_NO_MESA=1`` asks for an explicit skip.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import os
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
DRIVERS = ("softpipe", "llvmpipe")
#: Wall-clock limit of one program run (either side).
TIMEOUT_S = 600
JOBS = 2


@dataclass
class Run:
    """One program run: its window images ({window id: (h, w, 4) uint8}), exit status, logs."""

    images: dict = field(default_factory=dict)
    returncode: int | None = None
    error: str | None = None
    log: str = ""
    frames: int | None = None
    seconds: float = 0.0

    def first_image(self):
        return self.images[min(self.images)] if self.images else None


def demo_root() -> Path:
    """The installed OpenGL_Demo package directory."""
    spec = importlib.util.find_spec("OpenGL_Demo")
    if spec is None or not spec.submodule_search_locations:
        pytest.fail("the corpus tests need the PyPI package PyOpenGL-Demo (pip install -e '.[test]')",
                    pytrace=False)
    return Path(list(spec.submodule_search_locations)[0])


def discover() -> list:
    """Every GLUT program of the package: its .py files that call glutMainLoop, as relative paths."""
    root = demo_root()
    out = []
    for path in sorted(root.rglob("*.py")):
        if "glutMainLoop" in path.read_text(errors="replace"):
            out.append(path.relative_to(root).as_posix())
    return out


def _env() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(ROOT)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    env.pop("TEXGL_GLUT_OUTPUT", None)
    return env


def _read_images(out: Path, pattern: str) -> dict:
    from PIL import Image
    images = {}
    for f in sorted(out.glob(pattern)):
        stem = f.stem
        wid = int(stem.rsplit("-", 1)[1]) if "-" in stem else 1
        images[wid] = np.asarray(Image.open(f).convert("RGBA"), np.uint8)
    return images


def _run(cmd, cwd: Path, env: dict) -> tuple:
    import time
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           stdin=subprocess.DEVNULL, timeout=TIMEOUT_S)
        rc, log = p.returncode, p.stdout.decode(errors="replace")
    except subprocess.TimeoutExpired as e:
        rc, log = None, (e.stdout or b"").decode(errors="replace") + f"\n[timed out after {TIMEOUT_S} s]"
    return rc, log, time.perf_counter() - t0


def run_mesa(prog: str, driver: str, frames: int, args: tuple, workdir: Path, out: Path,
             display: str) -> Run:
    env = dict(_env(), DISPLAY=display)
    script = HERE / "mesa_glut_run.py"
    rc, log, secs = _run([sys.executable, str(script), "--driver", driver, "--frames", str(frames),
                          "--out", str(out), Path(prog).name, *args],
                         workdir / Path(prog).parent, env)
    res = out / "result.json"
    meta = json.loads(res.read_text()) if res.exists() else {}
    err = meta.get("error") if meta else f"the Mesa run ended without a result (status {rc})"
    (out / "log.txt").write_text(log)
    return Run(_read_images(out, "window-*.png"), rc, err, log, meta.get("frames"), secs)


def run_texgl(prog: str, frames: int, args: tuple, workdir: Path, out: Path) -> Run:
    script = HERE / "texgl_glut_run.py"
    out.mkdir(parents=True, exist_ok=True)
    rc, log, secs = _run([sys.executable, "-W", "ignore::RuntimeWarning", str(script),
                          "--frames", str(frames), "--out", str(out), Path(prog).name, *args],
                         workdir / Path(prog).parent, _env())
    images = _read_images(out, "window*.png")
    err = None if rc == 0 else f"texgl run exited with status {rc}"
    return Run(images, rc, err, log, None, secs)


def _key(prog: str, driver: str, frames: int, args: tuple, root: Path) -> str:
    h = hashlib.sha256()
    for f in (HERE / "mesa_glut_run.py", HERE / "texgl_glut_run.py", root / prog):
        h.update(f.read_bytes())
    h.update(repr((prog, driver, frames, args)).encode())
    return h.hexdigest()[:16]


class Corpus:
    """Lazily runs programs; results are computed for all of them at the first request."""

    def __init__(self, table: dict, tmp: Path):
        self.table = table
        self.tmp = tmp
        self.root = demo_root()
        self.work = tmp / "OpenGL_Demo"
        shutil.copytree(self.root, self.work, ignore=shutil.ignore_patterns("__pycache__"))
        self.mesa: dict = {}      # (prog, driver) -> Run
        self.texgl: dict = {}     # prog -> Run
        self.mesa_problem: str | None = None
        self._done = False

    def _mesa_all(self):
        from tests.differential.conftest import start_xvfb, stop_xvfb
        cache = os.environ.get("TEXGL_MESA_CACHE")
        base = Path(cache) / "corpus" if cache else self.tmp / "mesa"
        jobs = []
        for prog, spec in self.table.items():
            if not spec.mesa:
                continue
            for d in DRIVERS:
                out = base / f"{prog.replace('/', '__')}-{d}-{_key(prog, d, spec.frames, spec.args, self.root)}"
                if (out / "result.json").exists():
                    self.mesa[(prog, d)] = Run(_read_images(out, "window-*.png"), 0,
                                               json.loads((out / "result.json").read_text()).get("error"),
                                               (out / "log.txt").read_text() if (out / "log.txt").exists() else "")
                else:
                    jobs.append((prog, d, spec, out))
        if not jobs:
            return
        if importlib.util.find_spec("OpenGL") is None:
            self.mesa_problem = "PyOpenGL is not installed"
            return
        # One X server per worker: windows of two programs would overlap at (0, 0),
        # and the front buffer of an obscured single-buffered window reads black.
        import queue
        servers, displays = [], queue.Queue()
        try:
            for _ in range(min(JOBS, len(jobs))):
                proc, display = start_xvfb()
                servers.append(proc)
                displays.put(display)
        except RuntimeError as e:
            for proc in servers:
                stop_xvfb(proc)
            self.mesa_problem = str(e)
            return
        try:
            def one(job):
                prog, d, spec, out = job
                if out.exists():
                    shutil.rmtree(out)
                out.mkdir(parents=True)
                display = displays.get()
                try:
                    return (prog, d), run_mesa(prog, d, spec.frames, spec.args, self.work, out,
                                               display)
                finally:
                    displays.put(display)
            with ThreadPoolExecutor(JOBS) as ex:
                for key, run in ex.map(one, jobs):
                    self.mesa[key] = run
        finally:
            for proc in servers:
                stop_xvfb(proc)

    def _texgl_all(self):
        def one(item):
            prog, spec = item
            return prog, run_texgl(prog, spec.frames, spec.args, self.work,
                                   self.tmp / "texgl" / prog.replace("/", "__"))
        with ThreadPoolExecutor(JOBS) as ex:
            for prog, run in ex.map(one, [(p, s) for p, s in self.table.items() if s.texgl]):
                self.texgl[prog] = run

    def ensure(self):
        if not self._done:
            self._done = True
            self._mesa_all()
            self._texgl_all()

    def mesa_run(self, prog: str, driver: str) -> Run:
        self.ensure()
        if self.mesa_problem:
            if os.environ.get("TEXGL_ALLOW_NO_MESA") == "1":
                pytest.skip(f"Mesa/freeglut oracle unavailable ({self.mesa_problem}); "
                            "skipped because TEXGL_ALLOW_NO_MESA=1")
            pytest.fail(f"Mesa/freeglut oracle unavailable: {self.mesa_problem}\n"
                        "The corpus tests need PyOpenGL, Mesa (libgl1-mesa-dri), freeglut "
                        "(libglut3.12) and Xvfb.", pytrace=False)
        return self.mesa[(prog, driver)]

    def texgl_run(self, prog: str) -> Run:
        self.ensure()
        return self.texgl[prog]
