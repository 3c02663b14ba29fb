"""The ``texgl`` command line.

::

    texgl --version
    texgl list [--tag TAG] [-v]             scene names (with size, tags, description)
    texgl render SCENE [--size WxH] [-o out.png] [--scale N]
    texgl gallery OUT/ [NAME ...]           the texturing atlas (--catalogue: the scene catalogue)
    texgl run [--frames N] [--fps F] [--size WxH] [--keys SPEC] [--output PATH] prog.py [args]
    texgl view [--size WxH] prog.py [args]  the same program in a Tk window
    texgl cache --info | --clear            show or empty texgl's cache directory
    texgl batch sweep FILE.py:FUNC --grid SPEC --size WxH --out DIR
    texgl batch programs PROG.py ... --frames N --out DIR

``texgl batch`` and the cluster options of ``texgl gallery``
(``--scheduler ADDR | --workers N``) need the ``batch`` extra (Dask);
everything else runs without it.

``texgl run`` and ``texgl view`` redirect ``import OpenGL``, ``OpenGL.GL``,
``OpenGL.GLU`` and ``OpenGL.GLUT`` to texgl's modules with a meta-path finder,
then run the file as ``__main__``, with ``sys.argv = [prog.py, args...]``.
Scripted input, outputs and the run settings are in :mod:`texgl.glut.input`,
:mod:`texgl.glut.recording` and :mod:`texgl.glut.runconfig`; the window in
:mod:`texgl.glut.tkview`.

Mistakes (a bad scene name, size, file, option value or program) are one line
on stderr and exit status 2 (1 when the program itself fails), never a
traceback.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import importlib.abc
import importlib.machinery
import os
import sys
import types

__all__ = ["main", "build_parser", "install_opengl_redirect", "REDIRECTS", "CLIError"]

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


class CLIError(Exception):
    """A user mistake on the command line: printed as one line, exit status 2."""

    def __init__(self, message: str, status: int = 2):
        super().__init__(message)
        self.status = status


def _cmd_list(args) -> int:
    from .scenes import REGISTRY
    tags = {t for sc in REGISTRY.values() for t in sc.tags}
    if args.tag and args.tag not in tags:
        from .scenes import suggest
        close = suggest(args.tag, sorted(tags))
        hint = f"did you mean {' or '.join(repr(c) for c in close)}?" if close else \
            f"tags: {', '.join(sorted(tags))}"
        raise CLIError(f"no scene has the tag {args.tag!r}; {hint}")
    for sc in REGISTRY.values():
        if args.tag and args.tag not in sc.tags:
            continue
        if args.verbose:
            print(f"{sc.name:34s} {sc.width:>3d}x{sc.height:<3d} {sc.module:12s} "
                  f"[{', '.join(sc.tags)}] {sc.doc}")
        else:
            print(sc.name)
    return 0


def _size_arg(text: str) -> tuple:
    """argparse type for WxH."""
    from .glut.runconfig import RunSettingsError, parse_size
    try:
        return parse_size(text, "size")
    except RunSettingsError as e:
        raise argparse.ArgumentTypeError(str(e).removeprefix("size: ")) from None


def _scale_arg(text: str) -> int:
    """argparse type for --scale: an integer 1..64."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer (expected 1..64)") from None
    if not 1 <= n <= 64:
        raise argparse.ArgumentTypeError(f"{n}: the scale factor must be 1..64 "
                                         "(1 keeps the size)")
    return n


def _image_output(path: str, what: str) -> str:
    """Check a PNG output path before any work is done."""
    if not path.lower().endswith(".png"):
        raise CLIError(f"{what} {path!r}: texgl writes PNG files; name it {os.path.splitext(path)[0]}.png")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise CLIError(f"{what} {path!r}: the directory {folder} does not exist")
    return path


def _cmd_render(args) -> int:
    import numpy as np
    from PIL import Image

    from .scenes import get, render_texgl
    sc = get(args.scene)
    out = _image_output(args.output or f"{sc.name}.png", "--output")
    img = np.asarray(render_texgl(sc, size=args.size), np.uint8)
    h, w = img.shape[:2]
    pic = Image.fromarray(img, "RGBA")
    if args.scale > 1:
        pic = pic.resize((w * args.scale, h * args.scale), Image.NEAREST)
    try:
        pic.save(out)
    except OSError as e:
        raise CLIError(f"cannot write {out}: {e.strerror or e}") from None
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
    if args.scheduler or args.workers is not None:
        if not args.catalogue:
            print("texgl gallery: --scheduler and --workers render the conformance catalogue "
                  "on a Dask cluster: add --catalogue", file=sys.stderr)
            return 2
        cli = _batch_cli("gallery")
        return 2 if cli is None else cli.cmd_gallery(args)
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


def _program_path(path: str) -> str:
    """The program file, checked: exists, is a file, is Python source."""
    prog = os.path.abspath(path)
    if not os.path.exists(prog):
        folder = os.path.dirname(prog)
        hint = ""
        if os.path.isdir(folder):
            from .scenes import suggest
            close = suggest(os.path.basename(prog), [f for f in os.listdir(folder) if f.endswith(".py")])
            if close:
                hint = f"; did you mean {' or '.join(repr(c) for c in close)}?"
        raise CLIError(f"no such file: {path}{hint}")
    if os.path.isdir(prog):
        pys = sorted(f for f in os.listdir(prog) if f.endswith(".py"))[:3]
        hint = f" (e.g. {os.path.join(path, pys[0])})" if pys else ""
        raise CLIError(f"{path} is a directory: give the program's .py file{hint}")
    return prog


def _compile_program(prog: str, shown: str):
    try:
        with open(prog, "rb") as f:
            source = f.read()
    except OSError as e:
        raise CLIError(f"cannot read {shown}: {e.strerror or e}") from None
    if b"\0" in source[:4096]:
        raise CLIError(f"{shown} is not a Python program (it is a binary file)")
    try:
        return compile(source, prog, "exec", dont_inherit=True)
    except SyntaxError as e:
        raise CLIError(f"{shown} is not valid Python: {e.msg} (line {e.lineno})", 1) from None
    except ValueError as e:
        raise CLIError(f"{shown} is not a Python program ({e})", 1) from None


def _program_frame(tb, prog: str):
    """The innermost traceback entry in the program's own file (else the innermost outside texgl)."""
    import traceback
    entries = traceback.extract_tb(tb)
    here = os.path.dirname(os.path.abspath(__file__))
    for e in reversed(entries):
        if os.path.abspath(e.filename) == prog:
            return e
    for e in reversed(entries):
        if not os.path.abspath(e.filename).startswith(here) and "runpy" not in e.filename:
            return e
    return entries[-1] if entries else None


def _exec_program(args, prog: str, code) -> int:
    """Run the compiled program as ``__main__`` with OpenGL redirected to texgl."""
    import traceback
    with opengl_redirect():
        sys.argv = [args.program] + list(args.args)
        sys.path.insert(0, os.path.dirname(prog))
        main_mod = types.ModuleType("__main__")
        main_mod.__file__ = prog
        main_mod.__builtins__ = __builtins__
        saved_main = sys.modules.get("__main__")
        sys.modules["__main__"] = main_mod
        try:
            exec(code, main_mod.__dict__)
        except SystemExit as e:
            c = e.code
            if c is None:
                return 0
            if isinstance(c, int):
                return c
            print(c, file=sys.stderr)
            return 1
        except KeyboardInterrupt:
            raise
        except ModuleNotFoundError as e:
            if getattr(args, "traceback", False):
                traceback.print_exc()
            if (e.name or "").startswith("OpenGL"):
                raise CLIError(f"{args.program} needs {e.name}: {str(e).removeprefix('texgl run: ')}",
                               1) from None
            raise CLIError(f"{args.program} needs the module {e.name!r}, which is not installed "
                           f"(pip install {(e.name or '').split('.')[0]}?)", 1) from None
        except Exception as e:
            if getattr(args, "traceback", False):
                traceback.print_exc()
            where = _program_frame(e.__traceback__, prog)
            loc = (f" ({os.path.basename(where.filename)}, line {where.lineno}, in {where.name})"
                   if where else "")
            raise CLIError(f"{args.program} failed: {type(e).__name__}: {e}{loc}; "
                           "--traceback shows the whole traceback", 1) from None
        finally:
            if saved_main is not None:
                sys.modules["__main__"] = saved_main
    return 0


def _run_settings(args):
    from .glut import runconfig
    try:
        return runconfig.from_environment(
            frames=args.frames, fps=args.fps, size=getattr(args, "size_text", None),
            keys=args.keys, output=args.output, keep_alpha=args.keep_alpha)
    except runconfig.RunSettingsError as e:
        raise CLIError(str(e)) from None


def _report_run(args, settings) -> None:
    """Say what the run wrote, or that it wrote nothing."""
    from .glut import window
    last = dict(window.LAST_RUN)
    if not last:
        if settings.output:
            print(f"texgl run: {args.program} showed no GLUT frame (it never reached "
                  f"glutMainLoop); nothing written to {settings.output}", file=sys.stderr)
        return
    written = last.get("written") or []
    if len(written) > 4:
        print(f"{written[0]}\n... ({len(written)} files)\n{written[-1]}")
    else:
        for w in written:
            print(w)
    if not settings.output:
        n = last.get("frames", 0)
        print(f"texgl run: {n} frame{'s' * (n != 1)} shown, nothing saved: add --output "
              "out.png (last frame), frame%04d.png (every frame), out.gif or out.mp4",
              file=sys.stderr)
    if last.get("undelivered"):
        left = last["undelivered"]
        print(f"texgl run: the program ended before {len(left)} --keys "
              f"entr{'ies' if len(left) > 1 else 'y'} ({', '.join(left[:5])}"
              f"{', ...' if len(left) > 5 else ''}) could be delivered", file=sys.stderr)


def _cmd_run(args) -> int:
    from .glut import runconfig, window
    settings = _run_settings(args)
    prog = _program_path(args.program)
    code = _compile_program(prog, args.program)
    runconfig.install(settings)
    window.LAST_RUN.clear()
    try:
        status = _exec_program(args, prog, code)
    finally:
        runconfig.install(None)
    _report_run(args, settings)
    return status


def _cmd_view(args) -> int:
    from .glut import runconfig, tkview
    prog = _program_path(args.program)
    code = _compile_program(prog, args.program)
    try:
        settings = runconfig.from_environment({}, size=args.size_text)
    except runconfig.RunSettingsError as e:
        raise CLIError(str(e)) from None
    try:
        driver = tkview.TkDriver(show_fps=not args.no_fps)
    except tkview.NoDisplayError as e:
        raise CLIError(f"{e}; run the program headless instead, e.g. "
                       f"texgl run --keys l,up --output out.png {args.program}") from None
    runconfig.install(settings)
    try:
        with tkview.driving(driver):
            return _exec_program(args, prog, code)
    finally:
        runconfig.install(None)
        driver.destroy()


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


def _cmd_warmup(args) -> int:
    from .warmup import warmup
    if not 1 <= args.size <= 1024:
        raise CLIError(f"--size must be 1..1024, got {args.size}")
    r = warmup(size=args.size, quiet=args.quiet)
    for name, msg in r["failed"]:
        print(f"texgl warmup: {name}: {msg}", file=sys.stderr)
    print(f"compiled or loaded the kernels of {r['scenes'] - len(r['failed'])} of {r['scenes']} "
          f"scenes in {r['seconds']:.1f} s")
    return 1 if r["failed"] else 0


def _version() -> str:
    import platform

    import numba
    import numpy

    import texgl
    return (f"texgl {texgl.__version__} (Python {platform.python_version()}, "
            f"NumPy {numpy.__version__}, Numba {numba.__version__})")


class _Formatter(argparse.RawDescriptionHelpFormatter):
    """Keeps the numpydoc-style sections of the descriptions and epilogs as written."""

    def __init__(self, prog):
        super().__init__(prog, max_help_position=30, width=92)


def _sub(sub, name: str, summary: str, text: str, epilog: str):
    return sub.add_parser(name, help=summary, description=f"{summary}\n\n{text}".rstrip(),
                          epilog=epilog, formatter_class=_Formatter)


_RUN_TEXT = """\
The program runs unchanged: its `import OpenGL.GL`, `OpenGL.GLU` and `OpenGL.GLUT`
are served by texgl, and glutMainLoop runs freeglut's loop headless, in virtual time
(GLUT_ELAPSED_TIME and timers advance 1000/FPS ms per frame), so every run draws the
same frames."""

_RUN_EPILOG = """\
Scripted input (--keys)
-----------------------
Comma-separated entries; entry k is delivered before frame k+1, so frame 1 shows
the program's initial state.  An entry is
  a character         l  m  +  1  L (comes with Shift)
  a key name          space esc enter tab backspace delete comma
  a special key       up down left right f1..f12 page_up page_down home end insert
  a mouse action      click:left|middle|right@X,Y   drag:left@X0,Y0-X1,Y1
                      move@X,Y   wheel:up|down@X,Y  (window pixels, y down)
  a menu choice       menu:right:2  (2nd entry of the menu on the right button)
  other               resize:WxH   wait (no input for that frame)
optionally after shift+, ctrl+ or alt+ (ctrl+s, shift+up).  Keys go to
glutKeyboardFunc then glutKeyboardUpFunc, special keys to glutSpecialFunc then
glutSpecialUpFunc, clicks to glutMouseFunc, drags to glutMotionFunc, moves to
glutPassiveMotionFunc, as freeglut calls them.

Output (--output)
-----------------
  out.png           the last frame of each window (a second window: out-2.png)
  frame%04d.png     every frame, numbered from 1
  anim.gif          the animation at --fps
  anim.mp4          the animation as H.264 (needs: pip install "texgl[video]")

Environment
-----------
Each option has an alias; the command line wins, and a bad value is an error.
  TEXGL_GLUT_FRAMES      --frames
  TEXGL_GLUT_FPS         --fps   (TEXGL_GLUT_FRAME_MS: milliseconds per frame)
  TEXGL_GLUT_SIZE        --size
  TEXGL_GLUT_KEYS        --keys
  TEXGL_GLUT_OUTPUT      --output
  TEXGL_GLUT_KEEP_ALPHA  --keep-alpha (1 or 0)

Examples
--------
  texgl run --keys l,l,up,up --output frame%02d.png lesson7.py
  texgl run --frames 60 --fps 30 --output spin.gif gears.py
  texgl run --size 320x240 --keys click:left@160,120 --output click.png prog.py -- -v"""

_VIEW_TEXT = """\
A Tk window shows the program's frames as it draws them, in real time, with its
keyboard, mouse, motion, entry, reshape (the window is resizable) and visibility
callbacks; glutFullScreen, glutSetWindowTitle and menus (a Tk popup on the attached
button) work as in freeglut.  The bar at the bottom shows the frame rate.  It needs a
display (X11, or Xvfb); without one, run the program headless with `texgl run`."""

_VIEW_EPILOG = """\
Examples
--------
  texgl view lesson7.py
  texgl view --size 800x600 gears.py"""


def build_parser() -> argparse.ArgumentParser:
    """The ``texgl`` argument parser, one sub-parser per command."""
    ap = argparse.ArgumentParser(
        prog="texgl", formatter_class=_Formatter,
        description="texgl: the OpenGL 1.x fixed-function pipeline on the CPU, headless.",
        epilog="Examples\n--------\n  texgl gallery gallery/\n  texgl render wrap_repeat_nearest "
               "--size 256x256 -o wrap.png\n  texgl run --keys l,up --output out.png prog.py\n\n"
               "`texgl COMMAND --help` describes each command.")
    ap.add_argument("--version", action="version", version=_version(),
                    help="print texgl's version (and Python's, NumPy's, Numba's) and exit")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = _sub(sub, "list", "List the registry's scenes (the conformance catalogue).",
             "One name per line; with -v also size, module, tags and description.",
             "Examples\n--------\n  texgl list --tag mipmap\n  texgl list -v | head")
    p.add_argument("--tag", help="only scenes with this tag (e.g. mipmap, texenv)")
    p.add_argument("-v", "--verbose", action="store_true", help="size, module, tags and description")
    p.set_defaults(func=_cmd_list)

    p = _sub(sub, "render", "Render one registry scene to a PNG.",
             "The scene is drawn on a fresh texgl context of its own size (or --size) and\n"
             "saved as a PNG; the path is printed.",
             "Examples\n--------\n  texgl render wrap_repeat_nearest\n"
             "  texgl render mipmap_floor_trilinear --size 512x512 -o floor.png\n"
             "  texgl render wrap_repeat_nearest --scale 4")
    p.add_argument("scene", help="a scene name (`texgl list` shows them)")
    p.add_argument("-o", "--output", help="output PNG (default SCENE.png)")
    p.add_argument("--size", type=_size_arg, metavar="WxH",
                   help="render at this size instead of the scene's own (e.g. 256x256)")
    p.add_argument("--scale", type=_scale_arg, default=1, metavar="N",
                   help="enlarge the image N times, nearest neighbour (1..64; default 1)")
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
    g = p.add_argument_group("the catalogue on a Dask cluster (with --catalogue; needs texgl[batch])")
    g.add_argument("--scheduler", metavar="ADDR",
                   help="address of a running Dask scheduler, e.g. tcp://host:8786")
    g.add_argument("--workers", type=int, metavar="N", help="start a local cluster of N workers")
    p.set_defaults(func=_cmd_gallery)

    p = _sub(sub, "run", "Run a PyOpenGL/GLUT program on texgl, headless, and save its frames.",
             _RUN_TEXT, _RUN_EPILOG)
    p.add_argument("--frames", metavar="N",
                   help="frames to run (default: one more than the --keys entries, else 1)")
    p.add_argument("--fps", metavar="F", help="virtual frames per second (default 62.5: 16 ms)")
    p.add_argument("--size", dest="size_text", metavar="WxH",
                   help="window size, overriding glutInitWindowSize (e.g. 640x480)")
    p.add_argument("--keys", metavar="SPEC", help="scripted input, see below (e.g. l,up,click:left@10,20)")
    p.add_argument("--output", "-o", metavar="PATH", help="where frames go, see below")
    p.add_argument("--keep-alpha", action="store_true",
                   help="keep the framebuffer's alpha in saved images (default: opaque)")
    p.add_argument("--traceback", action="store_true",
                   help="show the whole traceback when the program fails")
    p.add_argument("program", help="the program's .py file")
    p.add_argument("args", nargs=argparse.REMAINDER, help="the program's own arguments")
    p.set_defaults(func=_cmd_run)

    p = _sub(sub, "view", "Run a PyOpenGL/GLUT program on texgl in a real window.", _VIEW_TEXT,
             _VIEW_EPILOG)
    p.add_argument("--size", dest="size_text", metavar="WxH",
                   help="window size, overriding glutInitWindowSize")
    p.add_argument("--no-fps", action="store_true", help="hide the frame-rate bar")
    p.add_argument("--traceback", action="store_true",
                   help="show the whole traceback when the program fails")
    p.add_argument("program", help="the program's .py file")
    p.add_argument("args", nargs=argparse.REMAINDER, help="the program's own arguments")
    p.set_defaults(func=_cmd_view)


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
                   help="scripted input for every program, as `texgl run --keys` takes it")
    p.add_argument("--every-frame", action="store_true",
                   help="save every frame (DIR/NAME-frames/0001.png, ...), not only the last")
    p.add_argument("--timeout", type=float, default=60.0, metavar="S",
                   help="seconds before a program is killed (default 60)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    _add_cluster_options(p)
    p.set_defaults(func=_cmd_batch_programs)

    p = _sub(sub, "cache", "Show (--info, the default) or empty (--clear) texgl's cache.",
             "Numba's compiled kernels live in the per-user cache directory\n"
             "(~/.cache/texgl, or $TEXGL_CACHE_DIR), never inside the installed package.",
             "Examples\n--------\n  texgl cache\n  texgl cache --clear")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--info", action="store_true", help="where the cache is and what it holds")
    g.add_argument("--clear", action="store_true", help="delete the cache (kernels recompile)")
    p.set_defaults(func=_cmd_cache)

    p = _sub(sub, "warmup", "Compile texgl's kernels for this machine ahead of time.",
             "Renders every registry scene on a small context, which compiles (or loads\n"
             "from the cache) every kernel programs reach; later programs start at once.\n"
             "The first run takes a few minutes; a run with a warm cache, seconds.",
             "Examples\n--------\n  texgl warmup\n  texgl warmup --quiet")
    p.add_argument("--size", type=int, default=32, metavar="N",
                   help="render each scene at N x N (default 32)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_warmup)
    return ap


def _stdout_gone() -> None:
    """The reader of stdout went away (``texgl list | head``): stop quietly.

    Python's recipe: point stdout at devnull so the interpreter's final flush
    does not raise BrokenPipeError again.
    """
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def main(argv=None) -> int:
    """Entry point of the ``texgl`` console script; returns the exit status.

    A mistake (a bad scene name, size, file or program) is one line on
    stderr, ``texgl COMMAND: error: ...``, and status 2 (1 when the program
    itself failed); no traceback.
    """
    from .scenes import UnknownSceneError
    parser = build_parser()
    args = parser.parse_args(argv)
    where = f"texgl {args.command}"
    try:
        return args.func(args)
    except CLIError as e:
        print(f"{where}: error: {e}", file=sys.stderr)
        return e.status
    except UnknownSceneError as e:
        print(f"{where}: error: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        _stdout_gone()
        return 0


if __name__ == "__main__":
    sys.exit(main())
