"""The ``texgl`` command line.

::

    texgl list [--tag TAG]            scene names (with size, tags, description)
    texgl render SCENE -o out.png     render one registry scene on texgl
    texgl gallery OUT/ [NAME ...]     the texturing atlas (--catalogue: the scene catalogue)
    texgl run prog.py [args ...]      run a legacy PyOpenGL program on texgl
    texgl cache --info | --clear      show or empty texgl's cache directory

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


def _gallery_size(text: str) -> int:
    """argparse type of ``texgl gallery --size``: the atlas's panel edge in pixels."""
    from .atlas import SIZE_RANGE
    lo, hi = SIZE_RANGE
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number of pixels {lo}..{hi}, "
                                         f"not {text!r}") from None
    if not lo <= value <= hi:
        raise argparse.ArgumentTypeError(f"must be {lo}..{hi} pixels, not {value}")
    return value


def _cmd_gallery(args) -> int:
    if args.catalogue:
        if args.compare_mesa:
            print("texgl gallery: --compare-mesa is for the atlas; the catalogue's scenes are "
                  "compared with Mesa by the test suite (tests/differential)", file=sys.stderr)
            return 2
        from .gallery import build_gallery
        try:
            index, failed = build_gallery(args.out_dir, names=args.names or None)
        except KeyError as e:
            print(f"texgl gallery --catalogue: {e.args[0]}", file=sys.stderr)
            return 2
        print(index)
        if failed:
            print(f"texgl gallery: {failed} scene(s) failed to render (see {index})",
                  file=sys.stderr)
            return 1
        return 0
    from .atlas import build_atlas
    if args.compare_mesa:
        from .atlas import _mesa
        try:
            _mesa.available()
        except _mesa.MesaUnavailable as e:
            print(f"texgl gallery: no Mesa comparison: {e}; rendering the atlas without it",
                  file=sys.stderr)
            args.compare_mesa = False
    try:
        result = build_atlas(args.out_dir, size=args.size, names=args.names or None,
                             compare_mesa=args.compare_mesa)
    except ValueError as e:
        print(str(e), file=sys.stderr)
        return 2
    print(result.index)
    if result.mesa_failures:
        print(f"texgl gallery: {len(result.mesa_failures)} figure(s) could not be drawn on "
              f"Mesa: {', '.join(result.mesa_failures)} (see {result.index})", file=sys.stderr)
    if result.failures:
        print(f"texgl gallery: {len(result.failures)} figure(s) failed to render: "
              f"{', '.join(result.failures)} (see {result.index})", file=sys.stderr)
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
    p = sub.add_parser(
        "gallery", help="render the texturing atlas (or the conformance catalogue)",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Render the texturing atlas into OUT/: index.html and one PNG per figure, "
                    "each figure with the complete program that drew it.",
        epilog="examples:\n"
               "  texgl gallery gallery/                       the atlas, 256-pixel panels\n"
               "  texgl gallery --size 128 out/ minification   one chapter, small panels\n"
               "  texgl gallery --compare-mesa out/            beside Mesa (PyOpenGL + OSMesa)\n"
               "  texgl gallery --catalogue cat/                every conformance scene\n"
               "environment: TEXGL_PROGRESS=0 hides the progress bar.")
    p.add_argument("out_dir", metavar="OUT", help="output directory (created)")
    p.add_argument("names", nargs="*", metavar="NAME",
                   help="atlas figures or chapters (default: all); with --catalogue, scene names")
    p.add_argument("--catalogue", action="store_true",
                   help="the conformance catalogue: every gallery scene of the registry")
    p.add_argument("--compare-mesa", action="store_true",
                   help="also run each atlas program on Mesa softpipe (and llvmpipe) through "
                        "PyOpenGL and show the difference")
    p.add_argument("--size", type=_gallery_size, default=256, metavar="N",
                   help="atlas panel size in pixels, 32..512 (default 256)")
    p.set_defaults(func=_cmd_gallery)
    p = sub.add_parser("run", help="run a PyOpenGL program on texgl")
    p.add_argument("program")
    p.add_argument("args", nargs=argparse.REMAINDER)
    p.set_defaults(func=_cmd_run)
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
