"""The atlas programs on Mesa softpipe, through PyOpenGL: ``texgl gallery --compare-mesa``.

Each figure's program is run unchanged in a child process
(``python -m texgl.atlas._mesa``) in which ``texgl.GL``, ``texgl.GLU`` and
``texgl.GLUT`` are PyOpenGL's ``OpenGL.GL``, ``OpenGL.GLU`` and
``OpenGL.GLUT``, and ``texgl.Context(w, h)`` makes an OSMesa context of
that size (RGBA8, 24-bit depth, 8-bit stencil, softpipe) whose ``save``
reads it back with glReadPixels.  texgl's NumPy-only helpers
(``texgl.envmap``, ``texgl.procedural``, ``texgl.bump``, ``texgl.imagefile``)
stay texgl's, so both renderers get exactly the same texels.

PyOpenGL picks its platform when ``OpenGL`` is first imported, from
``PYOPENGL_PLATFORM``: that is why the Mesa side runs in its own process.
Programs that draw with GLUT need freeglut, which needs an X display: they
run in a second child on PyOpenGL's GLX platform under an ``Xvfb`` this
module starts (and stops), in a hidden freeglut window of the figure's
size, read from its back buffer.
"""

from __future__ import annotations

import argparse
import json
import os
import select
import shutil
import subprocess
import sys
import time
import traceback
from pathlib import Path

__all__ = ["available", "render", "MesaUnavailable"]

DRIVER = "softpipe"


class MesaUnavailable(RuntimeError):
    """PyOpenGL or Mesa's OSMesa cannot be used; the message says which and how to get it."""


def available() -> str:
    """Check that the Mesa side can run; return the renderer string.

    Raises
    ------
    MesaUnavailable
        With a one-line reason.
    """
    import importlib.util
    if importlib.util.find_spec("OpenGL") is None:
        raise MesaUnavailable("PyOpenGL is not installed (pip install PyOpenGL, or the "
                              "texgl[test] extra)")
    proc = subprocess.run([sys.executable, "-m", "texgl.atlas._mesa", "--probe"],
                          capture_output=True, text=True, env=_child_env(), timeout=120)
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or ["no output"])[-1]
        raise MesaUnavailable(f"Mesa's OSMesa could not be used through PyOpenGL ({last}); "
                              "install it with apt-get install libosmesa6")
    return proc.stdout.strip()


def _child_env(display: str | None = None) -> dict:
    env = dict(os.environ)
    # The child imports this very texgl, wherever it is installed or checked out.
    root = str(Path(__file__).resolve().parents[2])
    env["PYTHONPATH"] = os.pathsep.join([root] + [p for p in env.get("PYTHONPATH", "").split(
        os.pathsep) if p])
    env["TEXGL_PROGRESS"] = "0"
    if display is not None:
        env["DISPLAY"] = display
    return env


def _start_xvfb(timeout: float = 20.0):
    """Start Xvfb on a free display; return (process, ":N").

    ``-displayfd`` lets Xvfb pick the number.  When another session starts an
    X server at the same moment, one of the two dies on the shared number:
    then explicit high numbers are tried.
    """
    exe = shutil.which("Xvfb")
    if exe is None:
        raise MesaUnavailable("GLUT figures need Xvfb for freeglut (apt-get install xvfb)")
    screen = ["-screen", "0", "4096x2304x24", "-nolisten", "tcp"]

    def alive(proc, num, settle=0.7):
        deadline = time.monotonic() + settle
        while time.monotonic() < deadline:
            if proc.poll() is not None:
                return False
            time.sleep(0.05)
        return proc.poll() is None and os.path.exists(f"/tmp/.X11-unix/X{num}")

    r, w = os.pipe()
    proc = subprocess.Popen([exe, "-displayfd", str(w)] + screen, pass_fds=(w,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    ready, _, _ = select.select([r], [], [], timeout)
    num = os.read(r, 64).decode().strip() if ready else ""
    os.close(r)
    if num.isdigit() and alive(proc, num):
        return proc, f":{num}"
    _stop(proc)
    for n in range(300 + os.getpid() % 200, 600):
        if os.path.exists(f"/tmp/.X11-unix/X{n}") or os.path.exists(f"/tmp/.X{n}-lock"):
            continue
        proc = subprocess.Popen([exe, f":{n}"] + screen, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        if alive(proc, str(n), settle=2.0):
            return proc, f":{n}"
        _stop(proc)
    raise MesaUnavailable("Xvfb did not start on any display")


def _stop(proc) -> None:
    if proc is not None and proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def render(jobs: dict, out_dir: Path, on_done=None, driver: str = DRIVER,
           timeout: float = 1800.0) -> dict:
    """Run programs on Mesa (softpipe by default); return {name: error or None}.

    Parameters
    ----------
    jobs : dict
        name -> (program source, uses GLUT).  Each program saves ``<name>.png``.
    out_dir : Path
        Where the Mesa PNGs go (``<name>.png``).
    on_done : callable, optional
        Called with each name as soon as its program has run.
    driver : {'softpipe', 'llvmpipe'}
        Mesa's gallium driver.

    Returns
    -------
    dict
        name -> None when ``out_dir/<name>.png`` was written, else the reason.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    results = {}
    groups = {"osmesa": {n: src for n, (src, glut) in jobs.items() if not glut},
              "glx": {n: src for n, (src, glut) in jobs.items() if glut}}
    for platform, programs in groups.items():
        if not programs:
            continue
        job_file = out_dir / f"_jobs-{platform}.json"
        report = out_dir / f"_report-{platform}.json"
        job_file.write_text(json.dumps(programs))
        xvfb = display = None
        try:
            if platform == "glx":
                try:
                    xvfb, display = _start_xvfb()
                except MesaUnavailable as e:
                    results.update({n: str(e) for n in programs})
                    for n in programs:
                        if on_done:
                            on_done(n)
                    continue
            with subprocess.Popen([sys.executable, "-m", "texgl.atlas._mesa", "--platform",
                                   platform, "--driver", driver, "--jobs", str(job_file),
                                   "--out", str(out_dir)],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                  env=_child_env(display)) as proc:
                for line in proc.stdout:          # one "done NAME" line per program
                    if line.startswith("done ") and on_done:
                        on_done(line[5:].strip())
                stderr = proc.stderr.read()
                proc.wait(timeout=timeout)
            if report.exists():
                errors = json.loads(report.read_text())
                results.update({n: errors.get(n, "not run on Mesa") for n in programs})
                report.unlink()
            else:
                why = (stderr.strip().splitlines() or ["no output"])[-1]
                results.update({n: f"the Mesa process failed: {why}" for n in programs})
        finally:
            _stop(xvfb)
            job_file.unlink(missing_ok=True)
    return results


# --- the child process -------------------------------------------------------------------

def _install(platform: str, driver: str = DRIVER):
    """Import PyOpenGL on ``platform`` and make texgl's GL names and Context Mesa's."""
    if "OpenGL" in sys.modules:
        raise RuntimeError("OpenGL was imported before the platform was chosen")
    os.environ["PYOPENGL_PLATFORM"] = platform
    os.environ["GALLIUM_DRIVER"] = driver
    os.environ["LIBGL_ALWAYS_SOFTWARE"] = "1"
    import numpy as np
    from OpenGL import GL, GLU

    import texgl
    glut = None
    if platform == "glx":
        from OpenGL import GLUT as glut
        glut.glutInit([b"texgl-atlas"])
    else:
        from OpenGL import arrays, osmesa

    class MesaContext:
        """``texgl.Context`` on Mesa: an OSMesa context, or a hidden freeglut window."""

        current = None

        def __init__(self, width, height, **_buffers):
            self.width, self.height = int(width), int(height)
            if MesaContext.current is not None:
                MesaContext.current.close()
            if glut is not None:
                glut.glutInitWindowSize(self.width, self.height)
                glut.glutInitDisplayMode(glut.GLUT_RGBA | glut.GLUT_ALPHA | glut.GLUT_DOUBLE
                                         | glut.GLUT_DEPTH | glut.GLUT_STENCIL)
                self.handle = glut.glutCreateWindow(b"texgl-atlas")
                got = (glut.glutGet(glut.GLUT_WINDOW_WIDTH), glut.glutGet(glut.GLUT_WINDOW_HEIGHT))
                if got != (self.width, self.height):
                    raise RuntimeError(f"freeglut made a {got} window, not {width}x{height}")
            else:
                self.handle = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
                self.buffer = arrays.GLubyteArray.zeros((self.height, self.width, 4))
                if not osmesa.OSMesaMakeCurrent(self.handle, self.buffer, GL.GL_UNSIGNED_BYTE,
                                                self.width, self.height):
                    raise RuntimeError("OSMesaMakeCurrent failed")
                renderer = GL.glGetString(GL.GL_RENDERER).decode()
                if driver not in renderer:
                    raise RuntimeError(f"asked Mesa for {driver}, got {renderer}")
            MesaContext.current = self

        def image(self):
            GL.glFinish()
            if glut is not None:
                GL.glReadBuffer(GL.GL_BACK)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            data = GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
            img = np.frombuffer(bytes(data), np.uint8).reshape(self.height, self.width, 4)
            return np.ascontiguousarray(img[::-1])

        def save(self, path):
            from PIL import Image
            Image.fromarray(self.image(), "RGBA").save(path)

        def make_current(self):
            pass

        def close(self):
            if self.handle is None:
                return
            if glut is not None:
                glut.glutDestroyWindow(self.handle)
            else:
                osmesa.OSMesaDestroyContext(self.handle)
            self.handle = None
            if MesaContext.current is self:
                MesaContext.current = None

    texgl.Context = MesaContext
    for name, module in (("GL", GL), ("GLU", GLU), ("GLUT", glut)):
        if module is not None:
            sys.modules[f"texgl.{name}"] = module
            setattr(texgl, name, module)
    return GL, MesaContext


def _child(argv=None) -> int:
    ap = argparse.ArgumentParser(description="run atlas programs on Mesa (internal)")
    ap.add_argument("--probe", action="store_true")
    ap.add_argument("--platform", choices=("osmesa", "glx"), default="osmesa")
    ap.add_argument("--driver", choices=("softpipe", "llvmpipe"), default=DRIVER)
    ap.add_argument("--jobs", type=Path)
    ap.add_argument("--out", type=Path)
    args = ap.parse_args(argv)
    GL, MesaContext = _install(args.platform, args.driver)
    if args.probe:
        ctx = MesaContext(8, 8)
        print(GL.glGetString(GL.GL_RENDERER).decode(), GL.glGetString(GL.GL_VERSION).decode())
        ctx.close()
        return 0
    import contextlib
    import io
    import tempfile

    programs = json.loads(args.jobs.read_text())
    errors = {}
    for name, source in programs.items():
        with tempfile.TemporaryDirectory() as work:
            try:
                with contextlib.chdir(work), contextlib.redirect_stdout(io.StringIO()):
                    exec(compile(source, name, "exec"), {"__name__": "__main__"})
                err = GL.glGetError()
                if err != GL.GL_NO_ERROR:
                    raise RuntimeError(f"the program left GL error 0x{int(err):04x} behind")
                shutil.move(os.path.join(work, f"{name}.png"), args.out / f"{name}.png")
                errors[name] = None
            except Exception as e:
                tb = traceback.extract_tb(e.__traceback__)
                where = next((f"line {f.lineno}" for f in reversed(tb) if f.filename == name), "")
                errors[name] = f"{type(e).__name__} on Mesa{' at ' + where if where else ''}: " \
                               f"{str(e).splitlines()[0] if str(e) else ''}"
            finally:
                if MesaContext.current is not None:
                    MesaContext.current.close()
        print("done", name, flush=True)
    (args.out / f"_report-{args.platform}.json").write_text(json.dumps(errors))
    return 0


if __name__ == "__main__":
    sys.exit(_child())
