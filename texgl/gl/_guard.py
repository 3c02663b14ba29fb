"""The entry-point guard: no raw Python error ever leaves a GL, GLU or GLUT call.

Every public entry point of ``texgl.GL``, ``texgl.GLU`` and ``texgl.GLUT`` is
wrapped once, when its package is imported (:func:`install`).  Entry points
validate their arguments themselves and report GL errors; the guard is the
net under them, for the Python errors a conversion can still raise:

* ``OverflowError`` (``int(inf)``), ``ValueError`` (``int(nan)``,
  ``int("x")``), ``TypeError`` (``int(None)``), ``KeyError``, ``IndexError``,
  ``AttributeError``, ``ZeroDivisionError`` become
  :class:`~texgl.errors.ArgumentTypeError` or
  :class:`~texgl.errors.ArgumentValueError` whose message names the entry
  point, the argument (found by looking at the arguments for the value that
  explains the error: a non-finite float for an overflow, None or a string
  for a type error) and what that argument accepts;
* ``MemoryError`` becomes GL_OUT_OF_MEMORY (raised as GLError, or recorded
  with error checking off), which is what the GL reports when it cannot
  allocate (spec 2.5: the state is then undefined -- the budget checks of
  :mod:`texgl.gl._check` exist so that this path is not taken).

GLError, GLUError, texgl's own named errors, SystemExit (freeglut's fatal
errors), NotImplementedError and warnings pass through unchanged.  The cost
is one extra Python frame per call.
"""

from __future__ import annotations

import ctypes
import functools
import inspect
import math
import types

import numpy as np

from ..errors import ArgumentError, ArgumentTypeError, ArgumentValueError, Error, GLError
from . import _context as C
from . import lists

__all__ = ["guard", "install", "translate"]

_TRANSLATED = (TypeError, ValueError, OverflowError, KeyError, IndexError, AttributeError,
               ZeroDivisionError)

# What a parameter accepts, by its (PyOpenGL / C header) name.
_ENUM_PARAMS = {
    "target", "pname", "mode", "format", "type", "internalformat", "internalFormat", "cap",
    "func", "sfactor", "dfactor", "face", "light", "plane", "coord", "array", "opcode", "fail",
    "zfail", "zpass", "sfail", "dpfail", "dppass", "query", "usage", "access", "which",
    "modeRGB", "modeAlpha", "srcRGB", "dstRGB", "srcAlpha", "dstAlpha", "typein", "typeout",
    "drawStyle", "normals", "orientation", "name", "gltype", "cap", "equation", "ref_func",
}
_DATA_PARAMS = {
    "pixels", "data", "bitmap", "pointer", "indices", "points", "params", "param", "v", "m",
    "lists", "textures", "buffers", "priorities", "datain", "dataout", "array", "mask",
    "equation", "residences", "string", "values", "u", "n",
}
_INT_PARAMS = {
    "width", "height", "depth", "border", "level", "n", "count", "first", "size", "stride",
    "xoffset", "yoffset", "zoffset", "range", "list", "texture", "buffer", "i", "j", "i1", "i2",
    "j1", "j2", "un", "vn", "slices", "stacks", "loops", "rings", "sides", "start", "end",
    "base", "max", "widthin", "heightin", "widthout", "heightout", "uorder", "vorder",
    "ustride", "vstride", "order", "offset", "window", "menu", "item", "value", "milliseconds",
    "x", "y",
}
_INT_SUFFIX = ("b", "ub", "s", "us", "i", "ui", "bv", "ubv", "sv", "usv", "iv", "uiv")


def _accepts(fname: str, pname: str | None, exc: BaseException | None = None) -> str:
    text = str(exc) if exc is not None else ""
    if "float()" in text or "must be real number" in text:
        return "a number"
    if pname is None:
        return "a value of the documented type"
    if pname in _ENUM_PARAMS:
        return "a GL enum (an int such as GL_TEXTURE_2D)"
    if pname in _DATA_PARAMS and pname not in ("n", "value"):
        return "numbers: a number, a sequence, a numpy array or bytes"
    if pname in _INT_PARAMS:
        # x/y are floats in glRasterPos2f, glVertex2f, ... and ints in glReadPixels.
        if pname in ("x", "y") and not fname.endswith(_INT_SUFFIX) and not fname.startswith(
                ("glReadPixels", "glCopy", "glViewport", "glScissor", "glut")):
            return "a number"
        return "an integer"
    if fname.endswith(_INT_SUFFIX):
        return "an integer"
    return "a number"


def _nonfinite(v, depth=0) -> bool:
    if isinstance(v, (float, np.floating)):
        return not math.isfinite(v)
    if isinstance(v, np.ndarray):
        return v.dtype.kind == "f" and v.size > 0 and not np.isfinite(v).all()
    if isinstance(v, (list, tuple)) and depth < 3:
        return any(_nonfinite(x, depth + 1) for x in v[:4096])
    return False


def _huge(v, depth=0) -> bool:
    if isinstance(v, int) and not isinstance(v, bool):
        return not -(2 ** 63) <= v < 2 ** 64
    if isinstance(v, (list, tuple)) and depth < 3:
        return any(_huge(x, depth + 1) for x in v[:4096])
    return False


_PLAIN = (bool, int, float, np.integer, np.floating, np.ndarray, list, tuple, bytes, bytearray,
          memoryview)


def _wrong_type(v, default, depth=0) -> bool:
    if v is None:
        return default is not None
    if isinstance(v, (str, complex, dict, set, frozenset, type)) or callable(v):
        return not isinstance(v, (np.ndarray,))
    if isinstance(v, np.ndarray):
        return v.dtype.kind not in "biuf"
    if isinstance(v, (list, tuple)) and depth < 3:
        return any(_wrong_type(x, 0, depth + 1) for x in v[:4096])
    if isinstance(v, _PLAIN) or type(v).__module__.startswith("texgl"):
        return False        # texgl's own objects (a GLUquadric, a Texture) are not suspects
    try:
        import ctypes
        if isinstance(v, (ctypes.Array, ctypes._SimpleCData)):
            return False
    except ImportError:                       # pragma: no cover
        pass
    return not hasattr(v, "__array__") and not hasattr(v, "__index__") \
        and not hasattr(v, "__float__")


_SIGNATURES: dict = {}


def _bound(fn, args, kwargs):
    """[(parameter name, value, default)] in signature order (best effort)."""
    sig = _SIGNATURES.get(fn)
    if sig is None:
        try:
            sig = inspect.signature(fn)
        except (TypeError, ValueError):
            sig = False
        _SIGNATURES[fn] = sig
    if sig is False:
        return [(None, a, inspect.Parameter.empty) for a in args] + \
            [(k, v, inspect.Parameter.empty) for k, v in kwargs.items()]
    try:
        ba = sig.bind(*args, **kwargs)
    except TypeError:
        return None
    out = []
    for name, value in ba.arguments.items():
        p = sig.parameters[name]
        if p.kind == p.VAR_POSITIONAL:
            out.extend((name, v, inspect.Parameter.empty) for v in value)
        elif p.kind == p.VAR_KEYWORD:
            out.extend((k, v, inspect.Parameter.empty) for k, v in value.items())
        else:
            out.append((name, value, p.default))
    return out


def _deliberate(exc: BaseException) -> bool:
    """Whether texgl code raised ``exc`` with a ``raise`` statement (its message is
    meant for the user) rather than a conversion such as ``int(None)`` failing."""
    import linecache
    tb = exc.__traceback__
    if tb is None:
        return False
    while tb.tb_next is not None:
        tb = tb.tb_next
    line = linecache.getline(tb.tb_frame.f_code.co_filename, tb.tb_lineno).strip()
    return line.startswith("raise ")


def translate(fname: str, fn, args, kwargs, exc: BaseException) -> Exception:
    """The named TypeError/ValueError for ``exc`` raised by ``fname(*args, **kwargs)``."""
    if type(exc) in (TypeError, ValueError) and _deliberate(exc):
        msg = str(exc)
        if not msg.startswith(fname):
            msg = f"{fname}: {msg}"
        cls = ArgumentTypeError if isinstance(exc, TypeError) else ArgumentValueError
        return cls(fname, None, None, message=msg)
    bound = _bound(getattr(fn, "__wrapped__", fn), args, kwargs)
    detail = f"{type(exc).__name__}: {exc}" if not isinstance(exc, KeyError) else \
        f"KeyError {exc}"
    if bound is None:
        # The call does not match the signature: the function's own TypeError says how.
        msg = str(exc)
        if not msg.startswith(fname):
            msg = f"{fname}: {msg}"
        return ArgumentTypeError(fname, None, None, message=msg)
    checks = []
    if isinstance(exc, (OverflowError, ValueError)):
        checks += [(_nonfinite, ArgumentValueError, "a finite number"),
                   (_huge, ArgumentValueError, "within the C integer range")]
    checks.append((None, ArgumentTypeError, None))
    if not isinstance(exc, (OverflowError,)):
        checks += [(_nonfinite, ArgumentValueError, "a finite number")]
    for test, cls, extra in checks:
        for name, value, default in bound:
            hit = _wrong_type(value, default) if test is None else test(value)
            if hit:
                accepts = _accepts(fname, name, exc)
                if extra:
                    accepts = f"{accepts} ({extra})"
                e = cls(fname, name, value, accepts)
                e.args = (f"{e.args[0]} [{detail}]",)
                return e
    cls = ArgumentTypeError if isinstance(exc, (TypeError, AttributeError, KeyError)) \
        else ArgumentValueError
    msg = str(exc) if not isinstance(exc, KeyError) else detail
    if not msg.startswith(fname):
        msg = f"{fname}: {msg}" if isinstance(exc, (TypeError, ValueError)) and \
            type(exc) in (TypeError, ValueError) else f"{fname}: bad argument ({detail})"
    return cls(fname, None, None, message=msg)


def _out_of_memory(fname, args, exc):
    hint = f"Python could not allocate ({exc})" if str(exc) else "Python could not allocate"
    if C.peek() is None:
        err = GLError(C.GL_OUT_OF_MEMORY, fname, args)
        err.description = f"{err.description}: {hint}"
        return err
    try:
        C.out_of_memory(fname, *args, hint=hint)
    except GLError as err:
        return err
    return None


def _library_dirs():
    import os
    import sysconfig
    dirs = {os.path.dirname(os.path.dirname(os.path.abspath(__file__))),      # texgl
            os.path.dirname(os.path.abspath(np.__file__)),
            os.path.abspath(sysconfig.get_paths()["stdlib"])}
    try:
        import PIL
        dirs.add(os.path.dirname(os.path.abspath(PIL.__file__)))
    except ImportError:                       # pragma: no cover
        pass
    return tuple(d + os.sep for d in dirs)


_LIBRARY_DIRS = None


def _from_user_code(exc: BaseException) -> bool:
    """Whether the traceback runs through code outside texgl/numpy/stdlib: a user
    callback (GLUT display function, GLU error callback) raised it; leave it alone."""
    global _LIBRARY_DIRS
    if _LIBRARY_DIRS is None:
        _LIBRARY_DIRS = _library_dirs()
    tb = exc.__traceback__
    tb = tb.tb_next if tb is not None else None           # skip the guard's own frame
    while tb is not None:
        fname = tb.tb_frame.f_code.co_filename
        if not fname.startswith(_LIBRARY_DIRS) and not fname.startswith("<"):
            return True
        tb = tb.tb_next
    return False


def guard(fn, name: str | None = None):
    """Wrap entry point ``fn`` (see the module docstring).  Idempotent.

    The guard is the one wrapper around an entry point, so a call pays for
    one extra Python frame: it also unwraps ctypes scalars (``GLuint(3)``:
    PyOpenGL passes their value to C, texgl._surface.accepts_ctypes) and,
    when ``fn`` is a display-list recorder (texgl.gl.lists.recordable), does
    the recorder's check itself around the function it records.
    """
    if getattr(fn, "_texgl_guarded", False):
        return fn
    fname = name or fn.__name__
    target = fn.__wrapped__ if getattr(fn, "_texgl_recordable", False) else None
    simple = ctypes._SimpleCData

    def failed(exc, args, kwargs):
        if isinstance(exc, (Error, NotImplementedError)):
            return None
        if isinstance(exc, MemoryError):
            return _out_of_memory(fname, args, exc), True
        if isinstance(exc, ArgumentError) or _from_user_code(exc):
            return None
        return translate(fname, fn, args, kwargs, exc), False

    if target is None:
        def entry(*args, **kwargs):
            for a in args:
                if isinstance(a, simple):
                    args = tuple(x.value if isinstance(x, simple) else x for x in args)
                    break
            try:
                return fn(*args, **kwargs)
            except _CAUGHT as exc:
                return _reraise(failed(exc, args, kwargs), exc)
    else:
        def entry(*args, **kwargs):
            for a in args:
                if isinstance(a, simple):
                    args = tuple(x.value if isinstance(x, simple) else x for x in args)
                    break
            try:
                if lists._ACTIVE:
                    return lists._compile_call(target, args, kwargs)
                return target(*args, **kwargs)
            except _CAUGHT as exc:
                return _reraise(failed(exc, args, kwargs), exc)

    functools.update_wrapper(entry, fn)
    entry._texgl_guarded = True
    entry.texgl_ctypes = True
    return entry


_CAUGHT = (MemoryError,) + _TRANSLATED


def _reraise(outcome, exc):
    """Raise what ``guard``'s ``failed`` decided: the original error, a translated one,
    or for GL_OUT_OF_MEMORY with error checking off nothing (the error is recorded)."""
    if outcome is None:
        raise exc
    err, oom = outcome
    if err is None and oom:
        return None
    raise err from exc


def install(module, prefixes=("gl",), names=None) -> None:
    """Replace the entry points of ``module`` (functions named ``prefix*``) by guards.

    Aliases (``glLoadMatrix = glLoadMatrixd``) get the same guard.
    """
    wrapped = {}
    ns = vars(module)
    for attr, obj in list(ns.items()):
        if not attr.startswith(prefixes) or (names is not None and attr not in names):
            continue
        if not callable(obj) or isinstance(obj, type):
            continue
        if not isinstance(obj, (types.FunctionType, functools.partial)) and not hasattr(obj, "__wrapped__"):
            continue
        if getattr(obj, "_texgl_guarded", False):
            continue
        w = wrapped.get(id(obj))
        if w is None:
            w = wrapped[id(obj)] = guard(obj)
        setattr(module, attr, w)
