"""Session fixture: render the whole scene registry on Mesa softpipe and llvmpipe.

Both drivers run in parallel subprocesses (``python -m
tests.differential.mesa_render``), once per test session; the images land in a
session tmp dir.  Set ``TEXGL_MESA_CACHE=DIR`` to keep them across sessions
(keyed by a hash of the scene sources and the renderer script).

Scenes tagged ``"glut"`` are rendered through freeglut instead (PyOpenGL's
GLX platform, ``--platform glx``): the fixture starts its own ``Xvfb``
(``-displayfd`` picks a free display number) for those two subprocesses and
stops it afterwards.  Without Xvfb or freeglut only the glut scenes fail,
each with the reason.

Missing Mesa is never a silent skip: the tests fail with the reason unless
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
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
DRIVERS = ("softpipe", "llvmpipe")
TIMEOUT_S = 600


def artifacts_root() -> Path:
    """Where failing scenes write their PNGs: $TEXGL_ARTIFACTS or <repo>/test-artifacts."""
    env = os.environ.get("TEXGL_ARTIFACTS")
    return Path(env) if env else ROOT / "test-artifacts"


@dataclass
class MesaResults:
    """Images per driver and scene, plus per-scene errors and the renderer strings."""

    images: dict = field(default_factory=dict)     # driver -> {name: (h, w, 4) uint8}
    errors: dict = field(default_factory=dict)     # driver -> {name: traceback}
    info: dict = field(default_factory=dict)       # driver -> {"renderer", "version"}

    def image(self, driver: str, name: str) -> np.ndarray:
        """The scene's image on ``driver``; fails the test if the scene raised on Mesa."""
        err = self.errors.get(driver, {}).get(name)
        if err is not None:
            pytest.fail(f"scene {name!r} is broken: it raised on Mesa {driver}:\n{err}", pytrace=False)
        if name not in self.images.get(driver, {}):
            pytest.fail(f"scene {name!r} has no Mesa {driver} image (registry changed mid-session?)",
                        pytrace=False)
        return self.images[driver][name]


def _no_mesa(reason: str):
    if os.environ.get("TEXGL_ALLOW_NO_MESA") == "1":
        pytest.skip(f"Mesa oracle unavailable ({reason}); skipped because TEXGL_ALLOW_NO_MESA=1")
    pytest.fail(f"Mesa oracle unavailable: {reason}\n"
                "The differential tests need PyOpenGL and Mesa's OSMesa (libOSMesa) "
                "with the softpipe and llvmpipe gallium drivers. Install them "
                "(e.g. `pip install PyOpenGL` and `apt-get install libosmesa6`), "
                "or set TEXGL_ALLOW_NO_MESA=1 to skip these tests explicitly.", pytrace=False)


def _cache_key() -> str:
    h = hashlib.sha256()
    files = sorted((ROOT / "texgl" / "scenes").glob("*.py"))
    # Scenes take texture data from these (texgl.procedural, texgl.bump):
    # a change there changes what Mesa is given.
    for pkg in ("procedural", "bump"):
        files += sorted((ROOT / "texgl" / pkg).glob("*.py"))
    files.append(ROOT / "texgl" / "pipeline" / "kernels" / "noise.py")
    files.append(Path(__file__).with_name("mesa_render.py"))
    for f in files:
        h.update(f.name.encode())
        h.update(f.read_bytes())
    return h.hexdigest()[:16]


GLUT_TAG = "glut"


def _glut_scenes() -> list:
    from texgl.scenes import REGISTRY
    return [n for n, sc in REGISTRY.items() if GLUT_TAG in sc.tags]


def _xvfb_alive(proc, num: str, settle: float = 0.5) -> bool:
    """Xvfb is still running a moment later and its socket exists."""
    import time
    deadline = time.monotonic() + settle
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            return False
        time.sleep(0.05)
    return proc.poll() is None and os.path.exists(f"/tmp/.X11-unix/X{num}")


def start_xvfb(timeout: float = 20.0):
    """Start ``Xvfb`` on a free display; return (process, ":N").  Raises RuntimeError.

    ``-displayfd`` lets Xvfb pick the display; if that server dies at once
    (seen when another session's server held the same number a moment
    earlier), explicit high display numbers are tried.
    """
    import select
    exe = shutil.which("Xvfb")
    if exe is None:
        raise RuntimeError("Xvfb is not installed (apt-get install xvfb)")
    args = ["-screen", "0", "1024x768x24", "-nolisten", "tcp"]
    r, w = os.pipe()
    proc = subprocess.Popen([exe, "-displayfd", str(w)] + args, pass_fds=(w,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    ready, _, _ = select.select([r], [], [], timeout)
    num = os.read(r, 64).decode().strip() if ready else ""
    os.close(r)
    if num.isdigit() and _xvfb_alive(proc, num):
        return proc, f":{num}"
    stop_xvfb(proc)
    for n in range(90 + os.getpid() % 50, 200):
        if os.path.exists(f"/tmp/.X11-unix/X{n}") or os.path.exists(f"/tmp/.X{n}-lock"):
            continue
        proc = subprocess.Popen([exe, f":{n}"] + args, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        if _xvfb_alive(proc, str(n), settle=2.0):
            return proc, f":{n}"
        stop_xvfb(proc)
    raise RuntimeError("Xvfb did not start on any display")


def stop_xvfb(proc) -> None:
    if proc is not None and proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def _render_all(out: Path) -> None:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    jobs = [(d, "osmesa", d, env) for d in DRIVERS]
    xvfb = None
    if _glut_scenes():
        try:
            xvfb, display = start_xvfb()
            genv = dict(env, DISPLAY=display)
            jobs += [(d, "glx", f"{d}-glx", genv) for d in DRIVERS]
        except RuntimeError as e:
            for d in DRIVERS:
                (out / f"{d}-glx.json").write_text(json.dumps({"fatal": str(e)}))
    procs = {}
    try:
        for d, platform, stem, jenv in jobs:
            log = open(out / f"{stem}.log", "w")
            procs[stem] = (subprocess.Popen([sys.executable, "-m", "tests.differential.mesa_render",
                                             "--driver", d, "--platform", platform, "--out", str(out)],
                                            cwd=ROOT, env=jenv, stdout=log,
                                            stderr=subprocess.STDOUT), log)
        for stem, (p, log) in procs.items():
            try:
                p.wait(timeout=TIMEOUT_S)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
            log.close()
    finally:
        stop_xvfb(xvfb)


def load_results(out: Path) -> MesaResults:
    res = MesaResults()
    for d in DRIVERS:
        meta_path, npz_path = out / f"{d}.json", out / f"{d}.npz"
        log = (out / f"{d}.log").read_text() if (out / f"{d}.log").exists() else ""
        meta = json.loads(meta_path.read_text()) if meta_path.exists() else {}
        if "fatal" in meta or not npz_path.exists():
            _no_mesa(f"rendering on {d} failed:\n{meta.get('fatal') or log[-4000:]}")
        with np.load(npz_path) as z:
            res.images[d] = {k: z[k] for k in z.files}
        res.errors[d] = meta.get("errors", {})
        res.info[d] = {k: meta.get(k) for k in ("renderer", "version")}
        _merge_glx(res, out, d)
    return res


def _merge_glx(res: MesaResults, out: Path, d: str) -> None:
    """Add the freeglut (GLX) images of the glut scenes; a failed run fails only those scenes."""
    glut = _glut_scenes()
    if not glut:
        return
    meta_path, npz_path = out / f"{d}-glx.json", out / f"{d}-glx.npz"
    log = (out / f"{d}-glx.log").read_text() if (out / f"{d}-glx.log").exists() else ""
    meta = json.loads(meta_path.read_text()) if meta_path.exists() else {}
    if "fatal" in meta or not npz_path.exists():
        reason = (f"the freeglut/GLX oracle (Xvfb + libglut.so.3, PYOPENGL_PLATFORM=glx) "
                  f"failed on {d}:\n{meta.get('fatal') or log[-4000:]}")
        for name in glut:
            res.errors[d][name] = reason
        return
    with np.load(npz_path) as z:
        res.images[d].update({k: z[k] for k in z.files})
    res.errors[d].update(meta.get("errors", {}))


@pytest.fixture(scope="session")
def mesa_images(tmp_path_factory) -> MesaResults:
    """Every registry scene rendered on softpipe and llvmpipe (see module docstring)."""
    if importlib.util.find_spec("OpenGL") is None:
        _no_mesa("PyOpenGL is not installed")
    cache = os.environ.get("TEXGL_MESA_CACHE")
    if cache:
        out = Path(cache) / _cache_key()
        out.mkdir(parents=True, exist_ok=True)
        stems = list(DRIVERS) + ([f"{d}-glx" for d in DRIVERS] if _glut_scenes() else [])
        if not all((out / f"{s}.npz").exists() and (out / f"{s}.json").exists() for s in stems):
            _render_all(out)
    else:
        out = tmp_path_factory.mktemp("mesa")
        _render_all(out)
    return load_results(out)
