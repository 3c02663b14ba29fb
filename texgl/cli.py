"""The ``texgl`` command line.

::

    texgl list [--tag TAG]            scene names (with size, tags, description)
    texgl render SCENE -o out.png     render one registry scene on texgl
    texgl gallery OUT/ [SCENE ...]    PNGs + index.html of the gallery scenes
              [--scheduler ADDR | --workers N]   ... rendered on a Dask cluster
    texgl run prog.py [args ...]      run a legacy PyOpenGL program on texgl
    texgl cache --info | --clear      show or empty texgl's cache directory
    texgl batch sweep FILE.py:FUNC --grid SPEC --size WxH --out DIR
    texgl batch programs PROG.py ... --frames N --out DIR

``texgl batch`` and the cluster options of ``texgl gallery`` need the
``batch`` extra (Dask); everything else runs without it.

``texgl run`` redirects ``import OpenGL``, ``OpenGL.GL``, ``OpenGL.GLU`` and
``OpenGL.GLUT`` to texgl's modules with a meta-path finder, then runs the file
as ``__main__`` (runpy), with ``sys.argv = [prog.py, args...]``.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import importlib.abc
import importlib.machinery
import os
import runpy
import sys
import types

__all__ = ["main", "install_opengl_redirect", "REDIRECTS"]

#: PyOpenGL module name -> texgl module name.
REDIRECTS = {
    "OpenGL.GL": "texgl.GL",
    "OpenGL.GLU": "texgl.GLU",
    "OpenGL.GLUT": "texgl.GLUT",
    "OpenGL.GLUT.freeglut": "texgl.GLUT",
    "OpenGL.error": "texgl.errors",
}
#: Extension vendors whose modules (OpenGL.GL.ARB.multitexture, ...) texgl.GL serves.
EXTENSION_VENDORS = ("ARB", "EXT", "SGI", "SGIS", "SGIX", "NV", "ATI", "IBM", "APPLE", "MESA",
                     "HP", "INGR", "SUN", "KHR", "OES")

# Module-level switches legacy programs set on the OpenGL package; accepted and ignored.
_OPENGL_FLAGS = dict(ERROR_CHECKING=True, ERROR_LOGGING=False, ERROR_ON_COPY=False,
                     FULL_LOGGING=False, ALLOW_NUMPY_SCALARS=True, CONTEXT_CHECKING=False,
                     STORE_POINTERS=True, UNSIGNED_BYTE_IMAGES_AS_STRING=True,
                     USE_ACCELERATE=False, FORWARD_COMPATIBLE_ONLY=False)


class _OpenGLShim(types.ModuleType):
    """The stand-in ``OpenGL`` package: ``OpenGL.ERROR_CHECKING = False`` switches
    texgl's error checking, as it does PyOpenGL's."""

    def __setattr__(self, name, value):
        if name == "ERROR_CHECKING":
            from . import config
            config.ERROR_CHECKING = bool(value)
        super().__setattr__(name, value)


def _extension_module(fullname: str) -> types.ModuleType:
    """``OpenGL.GL.<VENDOR>.<name>``: PyOpenGL's names of that extension module (all in
    texgl.GL, :mod:`texgl._surface`) plus its ``glInit<Name><VENDOR>()``.

    Only the extensions of texgl's GL 1.x surface are served; any other one
    (shaders, GL 2.0 and later) is a ModuleNotFoundError naming it.
    """
    import texgl.GL as gl_mod
    from . import _surface
    mod = types.ModuleType(fullname, f"texgl stand-in for PyOpenGL's {fullname}")
    parts = fullname.split(".")
    if len(parts) == 4:
        vendor, ext = parts[2], parts[3]
        names = _surface.extension_names(f"{vendor}.{ext}")
        if not names:
            raise ModuleNotFoundError(
                f"texgl run: {fullname} is not provided: texgl implements OpenGL 1.x and the "
                "extensions folded into it (docs/pyopengl_surface.md)", name=fullname)
        mod.__dict__.update({n: getattr(gl_mod, n) for n in names})
        mod.__dict__.update(_surface.ctypes_types(_surface.D.GL_TYPES))
        name = "GL_" + vendor + "_" + ext
        camel = "".join(w[:1].upper() + w[1:] for w in ext.split("_"))
        from .gl.query import EXTENSIONS
        supported = name in EXTENSIONS.split()
        setattr(mod, f"glInit{camel}{vendor}", lambda supported=supported: supported)
    else:
        mod.__path__ = []
    return mod


def _bytes_module() -> types.ModuleType:
    """``OpenGL._bytes``: PyOpenGL's text/bytes helpers legacy programs import."""
    mod = types.ModuleType("OpenGL._bytes", "texgl stand-in for PyOpenGL's OpenGL._bytes")

    from ._surface import as_8_bit

    def as_str(x, encoding="utf-8"):
        return x.decode(encoding) if isinstance(x, bytes) else str(x)
    mod.__dict__.update(as_8_bit=as_8_bit, as_str=as_str, bytes=bytes, unicode=str,
                        long=int, integer_types=(int,), maxsize=sys.maxsize)
    return mod


def _constants_module() -> types.ModuleType:
    """``OpenGL.constants``: the ctypes type names and GL constants (PyOpenGL's)."""
    import texgl.GL as gl_mod
    from . import _surface
    mod = types.ModuleType("OpenGL.constants", "texgl stand-in for PyOpenGL's OpenGL.constants")
    mod.__dict__.update({n: v for n, v in vars(gl_mod).items() if n.startswith("GL_")})
    mod.__dict__.update(_surface.ctypes_types(_surface.D.GL_TYPES))
    mod.GLvoid = None
    return mod


_SHIMS = {"OpenGL._bytes": _bytes_module, "OpenGL.constants": _constants_module}


class _AliasLoader(importlib.abc.Loader):
    """Hands out an already-imported texgl module under its OpenGL name."""

    def __init__(self, target: types.ModuleType):
        self.target = target
        self._saved = (target.__name__, getattr(target, "__spec__", None))

    def create_module(self, spec):
        return self.target

    def exec_module(self, module):
        # The import system stamped the alias spec and name on the shared module
        # object; give texgl's module its own identity back.
        module.__name__, module.__spec__ = self._saved


class _OpenGLRedirect(importlib.abc.MetaPathFinder):
    """Meta-path finder: ``OpenGL`` -> a shim package, ``OpenGL.X`` -> ``REDIRECTS[...]``."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname == "OpenGL":
            shim = _OpenGLShim("OpenGL", "texgl stand-in for PyOpenGL (texgl run)")
            shim.__path__ = []  # a package, so OpenGL.GL etc. come back to this finder
            shim.__dict__.update(_OPENGL_FLAGS)
            from . import config
            shim.__dict__["ERROR_CHECKING"] = config.ERROR_CHECKING
            import texgl
            shim.__version__ = f"texgl-{texgl.__version__}"
            return importlib.machinery.ModuleSpec(fullname, _AliasLoader(shim), is_package=True)
        parts = fullname.split(".")
        if len(parts) in (3, 4) and parts[1] == "GL" and parts[2] in EXTENSION_VENDORS:
            return importlib.machinery.ModuleSpec(fullname, _AliasLoader(_extension_module(fullname)),
                                                  is_package=len(parts) == 3)
        if fullname in _SHIMS:
            return importlib.machinery.ModuleSpec(fullname, _AliasLoader(_SHIMS[fullname]()))
        if fullname.startswith("OpenGL."):
            target_name = REDIRECTS.get(fullname)
            if target_name is None:
                raise ModuleNotFoundError(
                    f"texgl run: {fullname} is not provided by texgl "
                    f"(redirected modules: {', '.join(sorted(set(REDIRECTS) | set(_SHIMS)))}, "
                    "OpenGL.GL.<VENDOR>.<extension> for GL 1.x extensions)", name=fullname)
            target_mod = importlib.import_module(target_name)
            if fullname in ("OpenGL.GL", "OpenGL.GLUT"):
                # PyOpenGL's GL and GLUT are packages (OpenGL.GL.ARB..., OpenGL.GLUT.freeglut):
                # serve a package that shares texgl's functions and constants.
                pkg = types.ModuleType(fullname, target_mod.__doc__)
                pkg.__dict__.update({k: v for k, v in vars(target_mod).items()
                                     if not k.startswith("__")})
                pkg.__path__ = []
                return importlib.machinery.ModuleSpec(fullname, _AliasLoader(pkg), is_package=True)
            return importlib.machinery.ModuleSpec(fullname, _AliasLoader(target_mod))
        return None


def install_opengl_redirect() -> None:
    """Make ``import OpenGL.GL`` (and GLU, GLUT) import texgl's modules instead.

    Any already-imported real PyOpenGL modules are dropped from ``sys.modules``.
    Idempotent.
    """
    for name in [n for n in sys.modules if n == "OpenGL" or n.startswith("OpenGL.")]:
        del sys.modules[name]
    if not any(isinstance(f, _OpenGLRedirect) for f in sys.meta_path):
        sys.meta_path.insert(0, _OpenGLRedirect())


@contextlib.contextmanager
def opengl_redirect():
    """:func:`install_opengl_redirect` for the duration of a ``with`` block.

    On exit the redirect is removed and any real PyOpenGL modules that were
    imported before are put back, so ``texgl run`` leaves the interpreter as
    it found it (tests run programs in-process).
    """
    from . import config
    saved = {n: m for n, m in sys.modules.items() if n == "OpenGL" or n.startswith("OpenGL.")}
    saved_argv, saved_path = list(sys.argv), list(sys.path)
    saved_checking = config.ERROR_CHECKING
    install_opengl_redirect()
    try:
        yield
    finally:
        sys.meta_path[:] = [f for f in sys.meta_path if not isinstance(f, _OpenGLRedirect)]
        for name in [n for n in sys.modules if n == "OpenGL" or n.startswith("OpenGL.")]:
            del sys.modules[name]
        sys.modules.update(saved)
        sys.argv[:], sys.path[:] = saved_argv, saved_path
        config.ERROR_CHECKING = saved_checking


def _cmd_list(args) -> int:
    from .scenes import REGISTRY
    for sc in REGISTRY.values():
        if args.tag and args.tag not in sc.tags:
            continue
        if args.verbose:
            print(f"{sc.name:34s} {sc.width:>3d}x{sc.height:<3d} {sc.module:12s} "
                  f"[{', '.join(sc.tags)}] {sc.doc}")
        else:
            print(sc.name)
    return 0


def _cmd_render(args) -> int:
    import numpy as np
    from PIL import Image

    from .scenes import get, render_texgl
    sc = get(args.scene)
    img = np.asarray(render_texgl(sc), np.uint8)
    out = args.output or f"{sc.name}.png"
    if args.scale > 1:
        Image.fromarray(img, "RGBA").resize((sc.width * args.scale, sc.height * args.scale),
                                            Image.NEAREST).save(out)
    else:
        Image.fromarray(img, "RGBA").save(out)
    print(out)
    return 0


_NEEDS_BATCH = "needs the batch extra: pip install 'texgl[batch]'"


def _batch_cli(command: str):
    """texgl.batch.cli, or None after a one-line message when Dask is missing."""
    try:
        from .batch import cli, cluster  # noqa: F401 - cluster imports Dask
    except ImportError as e:
        print(f"texgl {command}: {_NEEDS_BATCH} ({e})", file=sys.stderr)
        return None
    return cli


def _cmd_gallery(args) -> int:
    if args.scheduler or args.workers is not None:
        cli = _batch_cli("gallery")
        return 2 if cli is None else cli.cmd_gallery(args)
    from .gallery import build_gallery
    try:
        index, failed = build_gallery(args.out_dir, names=args.scenes or None)
    except ValueError as e:
        print(f"texgl gallery: {str(e).removeprefix('build_gallery: ')}", file=sys.stderr)
        return 2
    print(index)
    if failed:
        print(f"texgl gallery: {failed} scene(s) failed to render (see {index})", file=sys.stderr)
        return 1
    return 0


def _cmd_run(args) -> int:
    prog = os.path.abspath(args.program)
    if not os.path.isfile(prog):
        print(f"texgl run: no such file: {args.program}", file=sys.stderr)
        return 2
    with opengl_redirect():
        sys.argv = [args.program] + list(args.args)
        sys.path.insert(0, os.path.dirname(prog))
        try:
            runpy.run_path(prog, run_name="__main__")
        except SystemExit as e:
            code = e.code
            if code is None:
                return 0
            if isinstance(code, int):
                return code
            print(code, file=sys.stderr)
            return 1
    return 0


def _cmd_batch_sweep(args) -> int:
    cli = _batch_cli("batch sweep")
    return 2 if cli is None else cli.cmd_sweep(args)


def _cmd_batch_programs(args) -> int:
    cli = _batch_cli("batch programs")
    return 2 if cli is None else cli.cmd_programs(args)


def _add_cluster_options(p) -> None:
    g = p.add_argument_group("cluster (default: a local cluster, one worker per core)")
    g.add_argument("--scheduler", metavar="ADDR",
                   help="address of a running Dask scheduler, e.g. tcp://host:8786")
    g.add_argument("--workers", type=int, metavar="N",
                   help="worker processes of the local cluster (default: one per core)")


def _human(n: int) -> str:
    for unit in ("B", "KiB", "MiB", "GiB"):
        if n < 1024 or unit == "GiB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.1f} {unit}"
        n /= 1024
    return str(n)


def _cmd_cache(args) -> int:
    from . import _cache
    if args.clear:
        files, size = _cache.clear()
        print(f"removed {files} file(s), {_human(size)}, from {_cache.cache_dir()}")
        return 0
    i = _cache.info()
    print(f"cache directory: {i['dir']} ({i['source']}; set TEXGL_CACHE_DIR to move it)")
    print(f"  {i['files']} file(s), {_human(i['bytes'])}")
    print(f"compiled kernels of this texgl: {i['numba_dir']} ({i['kernel_files']} file(s); "
          f"{i['trees']} kernel tree(s) kept)")
    if i["stray"]:
        print(f"{len(i['stray'])} stray Numba cache file(s) inside the package "
              f"(texgl cache --clear removes them), e.g. {i['stray'][0]}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="texgl", description="texgl: OpenGL 1.x fixed function on the CPU")
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("list", help="list registry scenes")
    p.add_argument("--tag", help="only scenes with this tag")
    p.add_argument("-v", "--verbose", action="store_true", help="size, module, tags and description")
    p.set_defaults(func=_cmd_list)
    p = sub.add_parser("render", help="render one registry scene to a PNG")
    p.add_argument("scene")
    p.add_argument("-o", "--output", help="output PNG (default SCENE.png)")
    p.add_argument("--scale", type=int, default=1, help="nearest-neighbour upscaling factor")
    p.set_defaults(func=_cmd_render)
    p = sub.add_parser("gallery", help="render the gallery (PNGs + index.html)")
    p.add_argument("out_dir")
    p.add_argument("scenes", nargs="*", help="scene names (default: all gallery scenes)")
    g = p.add_argument_group("render on a Dask cluster (needs texgl[batch]; default: in this process)")
    g.add_argument("--scheduler", metavar="ADDR",
                   help="address of a running Dask scheduler, e.g. tcp://host:8786")
    g.add_argument("--workers", type=int, metavar="N", help="start a local cluster of N workers")
    p.set_defaults(func=_cmd_gallery)
    p = sub.add_parser("run", help="run a PyOpenGL program on texgl")
    p.add_argument("program")
    p.add_argument("args", nargs=argparse.REMAINDER)
    p.set_defaults(func=_cmd_run)
    p = sub.add_parser("batch", help="render many frames or programs on a Dask cluster "
                       "(needs texgl[batch])")
    bsub = p.add_subparsers(dest="batch_command", required=True)
    p = bsub.add_parser("sweep", help="render FILE.py:FUNC at every point of a parameter grid",
                        description="Render FUNC(**point) for every point of the grid, one "
                        "Dask task per point, into DIR (PNGs + manifest.json) or a Zarr array. "
                        "A re-run with the same DIR skips the points already there.")
    p.add_argument("function", metavar="FILE.py:FUNC",
                   help="a function drawing with texgl.GL/GLU/GLUT calls into the current context")
    p.add_argument("--grid", required=True, metavar="SPEC",
                   help="'angle=0:360:15,filter=nearest,linear' (start:stop:step, stop excluded; "
                        "the Cartesian product) or @points.json (an object of lists or a list "
                        "of objects)")
    p.add_argument("--size", default="256x256", metavar="WxH", help="frame size (default 256x256)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder or .zarr path")
    p.add_argument("--format", choices=("png", "zarr"),
                   help="png (default) or zarr (default for a path ending in .zarr)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    _add_cluster_options(p)
    p.set_defaults(func=_cmd_batch_sweep)
    p = bsub.add_parser("programs", help="run GLUT programs headless, one task each",
                        description="Run each program as `texgl run` does, in its own process "
                        "with a timeout; save its windows, exit status and stderr to DIR "
                        "(programs.json lists them).")
    p.add_argument("programs", nargs="+", metavar="PROG.py")
    p.add_argument("--frames", type=int, default=1, metavar="N",
                   help="frames of glutMainLoop before the windows are saved (default 1)")
    p.add_argument("--keys", metavar="SPEC",
                   help="key presses to feed the programs (not supported by this texgl yet)")
    p.add_argument("--timeout", type=float, default=60.0, metavar="S",
                   help="seconds before a program is killed (default 60)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    _add_cluster_options(p)
    p.set_defaults(func=_cmd_batch_programs)
    p = sub.add_parser("cache", help="show (--info, the default) or empty (--clear) texgl's cache")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--info", action="store_true", help="where the cache is and what it holds")
    g.add_argument("--clear", action="store_true", help="delete the cache (kernels recompile)")
    p.set_defaults(func=_cmd_cache)
    return ap


def main(argv=None) -> int:
    """Entry point of the ``texgl`` console script; returns the exit status."""
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
