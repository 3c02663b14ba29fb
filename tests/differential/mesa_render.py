"""Render registry scenes on Mesa (OSMesa + PyOpenGL) into one .npz per driver.

Run as a subprocess, once per driver (and platform) per test session::

    python -m tests.differential.mesa_render --driver softpipe --out DIR [scene ...]
    python -m tests.differential.mesa_render --driver softpipe --platform glx --out DIR

With ``--platform osmesa`` (the default) it renders the scenes *not* tagged
``"glut"``; with ``--platform glx`` only those tagged ``"glut"``, through
PyOpenGL's GLX platform and freeglut (libglut.so.3) on the X display in
``$DISPLAY`` (Xvfb): a fresh, never-mapped freeglut window of the scene's
size (RGBA with alpha, double-buffered, 24 depth / 8 stencil bits) per
scene, read back from GL_BACK, so GLUT's shapes come from freeglut itself.
Outputs of the glx platform are named ``<driver>-glx.npz`` / ``.json``.

It sets ``PYOPENGL_PLATFORM=osmesa`` and ``GALLIUM_DRIVER`` *before* importing
OpenGL, renders each scene on a fresh OSMesa context (RGBA, 24 depth bits,
8 stencil bits) of the scene's size, calls glFinish and glReadPixels, flips the
rows to top-row-first and writes

- ``DIR/<driver>.npz``: one (h, w, 4) uint8 array per scene name;
- ``DIR/<driver>.json``: ``{"renderer": ..., "version": ..., "errors": {name: traceback},
  "seconds": {name: s}}``.

A scene that raises (PyOpenGL raises on GL errors) or leaves a GL error behind
is recorded in ``errors``; the others still render.  Exit status: 0 when every
scene rendered, 1 when some scene failed, 2 when Mesa could not be set up.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
import traceback
from pathlib import Path

DRIVERS = ("softpipe", "llvmpipe")


PLATFORMS = ("osmesa", "glx")
GLUT_TAG = "glut"


def _setup_env(driver: str, platform: str = "osmesa") -> None:
    if "OpenGL" in sys.modules:
        raise RuntimeError("OpenGL was imported before the PyOpenGL platform was selected")
    if platform == "glx" and not os.environ.get("DISPLAY"):
        raise RuntimeError("the glx platform needs an X display (DISPLAY is not set; start Xvfb)")
    os.environ["PYOPENGL_PLATFORM"] = platform
    os.environ["GALLIUM_DRIVER"] = driver
    # LIBGL_ALWAYS_SOFTWARE keeps Mesa off any hardware driver it might find.
    os.environ["LIBGL_ALWAYS_SOFTWARE"] = "1"


class MesaRenderer:
    """Fresh OSMesa context per scene; ``render(func, w, h)`` -> (h, w, 4) uint8 top row first."""

    def __init__(self, driver: str):
        _setup_env(driver)
        import numpy as np
        from OpenGL import GL, GLU, arrays, osmesa

        self.np, self.GL, self.GLU, self.arrays, self.osmesa = np, GL, GLU, arrays, osmesa
        self.driver = driver
        self.info = self._probe()

    def _context(self, w: int, h: int):
        osmesa, GL = self.osmesa, self.GL
        # RGBA8, 24-bit depth, 8-bit stencil, 16-bit accumulation: the buffers
        # texgl.scenes.render_texgl's contexts have.
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 16, None)
        if not ctx:
            raise RuntimeError("OSMesaCreateContextExt failed")
        buf = self.arrays.GLubyteArray.zeros((h, w, 4))
        if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, w, h):
            osmesa.OSMesaDestroyContext(ctx)
            raise RuntimeError("OSMesaMakeCurrent failed")
        return ctx, buf

    def _probe(self) -> dict:
        GL = self.GL
        ctx, buf = self._context(8, 8)
        try:
            info = {"renderer": GL.glGetString(GL.GL_RENDERER).decode(),
                    "version": GL.glGetString(GL.GL_VERSION).decode()}
        finally:
            self._destroy(ctx)
        if self.driver not in info["renderer"]:
            raise RuntimeError(f"asked for {self.driver} but Mesa gave {info['renderer']!r}")
        return info

    def render(self, func, w: int, h: int, *args):
        """Run ``func(GL, GLU, *args)`` on a fresh w x h context and read the frame back."""
        GL, np = self.GL, self.np
        ctx, buf = self._context(w, h)
        try:
            func(GL, self.GLU, *args)
            GL.glFinish()
            err = GL.glGetError()
            if err != GL.GL_NO_ERROR:
                raise RuntimeError(f"scene left GL error 0x{int(err):04x} behind")
            self._before_read()
            return self.read(w, h)
        finally:
            self._destroy(ctx)

    def _destroy(self, ctx) -> None:
        self.osmesa.OSMesaDestroyContext(ctx)

    def _before_read(self) -> None:
        """Hook: select the buffer to read (OSMesa has only one)."""

    def read(self, w: int, h: int):
        """glReadPixels of the whole frame, flipped to top row first."""
        GL, np = self.GL, self.np
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        img = np.frombuffer(bytes(data), np.uint8).reshape(h, w, 4)
        return np.ascontiguousarray(img[::-1])


class GlutRenderer(MesaRenderer):
    """Fresh freeglut window (GLX) per scene; same ``render``/``read`` interface."""

    def __init__(self, driver: str):
        _setup_env(driver, "glx")
        import numpy as np
        from OpenGL import GL, GLU, GLUT

        self.np, self.GL, self.GLU, self.GLUT = np, GL, GLU, GLUT
        self.driver = driver
        GLUT.glutInit([b"mesa_render"])
        self.info = self._probe()

    def _context(self, w: int, h: int):
        G = self.GLUT
        G.glutInitWindowSize(w, h)
        G.glutInitDisplayMode(G.GLUT_RGBA | G.GLUT_ALPHA | G.GLUT_DOUBLE | G.GLUT_DEPTH
                              | G.GLUT_STENCIL)
        win = G.glutCreateWindow(b"texgl-oracle")
        if (G.glutGet(G.GLUT_WINDOW_WIDTH), G.glutGet(G.GLUT_WINDOW_HEIGHT)) != (w, h):
            G.glutDestroyWindow(win)
            raise RuntimeError(f"freeglut gave a window of another size than {w}x{h}")
        return win, None

    def _destroy(self, win) -> None:
        self.GLUT.glutDestroyWindow(win)

    def _before_read(self) -> None:
        # The window is never mapped: its front buffer is not readable, the back one is.
        self.GL.glReadBuffer(self.GL.GL_BACK)


def render_registry(driver: str, names=None, platform: str = "osmesa"):
    """Render registry scenes on ``driver``; return (images, errors, seconds, info).

    ``platform`` "osmesa" renders the scenes without the ``"glut"`` tag,
    "glx" (freeglut windows) those with it.
    """
    renderer = GlutRenderer(driver) if platform == "glx" else MesaRenderer(driver)
    from texgl.scenes import REGISTRY

    if not names:
        names = [n for n, sc in REGISTRY.items()
                 if (GLUT_TAG in sc.tags) == (platform == "glx")]
    names = list(names)
    images, errors, seconds = {}, {}, {}
    for name in names:
        if name not in REGISTRY:
            errors[name] = f"no scene named {name!r} in texgl.scenes.REGISTRY"
            continue
        sc = REGISTRY[name]
        if (GLUT_TAG in sc.tags) != (platform == "glx"):
            # freeglut's shapes exit the process without glutInit: never call them on OSMesa.
            errors[name] = (f"scene {name!r} belongs to the "
                            f"{'glx' if GLUT_TAG in sc.tags else 'osmesa'} platform")
            continue
        t0 = time.perf_counter()
        try:
            images[name] = renderer.render(sc.func, sc.width, sc.height)
        except Exception:
            errors[name] = traceback.format_exc()
        seconds[name] = time.perf_counter() - t0
    return images, errors, seconds, renderer.info


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--driver", choices=DRIVERS, required=True)
    ap.add_argument("--platform", choices=PLATFORMS, default="osmesa",
                    help="osmesa: scenes without the glut tag; glx: freeglut windows for the glut scenes")
    ap.add_argument("--out", required=True, type=Path, help="output directory")
    ap.add_argument("--png", action="store_true", help="also write DIR/<driver>/<scene>.png")
    ap.add_argument("names", nargs="*", help="scene names (default: the whole registry)")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    stem = args.driver if args.platform == "osmesa" else f"{args.driver}-{args.platform}"
    try:
        images, errors, seconds, info = render_registry(args.driver, args.names, args.platform)
    except Exception:
        msg = traceback.format_exc()
        (args.out / f"{stem}.json").write_text(json.dumps({"fatal": msg}))
        print(f"mesa_render: cannot render on Mesa {args.driver} ({args.platform}):\n{msg}",
              file=sys.stderr)
        return 2
    import numpy as np

    tmp = args.out / f"{stem}.tmp.npz"
    np.savez_compressed(tmp, **images)
    os.replace(tmp, args.out / f"{stem}.npz")
    (args.out / f"{stem}.json").write_text(json.dumps(
        {**info, "errors": errors, "seconds": seconds}, indent=1))
    if args.png:
        from PIL import Image
        d = args.out / args.driver
        d.mkdir(exist_ok=True)
        for name, img in images.items():
            Image.fromarray(img, "RGBA").save(d / f"{name}.png")
    for name, tb in errors.items():
        print(f"mesa_render[{args.driver}]: scene {name} failed:\n{tb}", file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
