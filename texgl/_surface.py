"""The PyOpenGL-shaped namespaces of texgl.GL, texgl.GLU and texgl.GLUT.

Built from :mod:`texgl._surface_data` (PyOpenGL's own list of names, written
by ``python -m texgl._gen_surface``) and texgl's entry points:

- every constant PyOpenGL defines, with its value (texgl's own constants
  first; the extension names, ``GL_TEXTURE0_ARB`` and the like, from the
  data);
- every function: texgl's implementation; else, for an extension entry
  point, the core function of the same name without the vendor suffix when
  texgl implements it and PyOpenGL gives both the same arguments
  (``glActiveTextureARB`` is ``glActiveTexture``); else a function that
  raises NotImplementedError naming itself (:func:`missing`);
- the ctypes type names (``GLfloat``, ``GLuint``, ``GLfloat_3``, ...), as
  PyOpenGL's ``from OpenGL.GL import *`` provides them.

Every exported function also takes PyOpenGL's argument forms that plain
Python code would not: ctypes scalars (``GLuint(n)``) wherever a number goes
(:func:`accepts_ctypes`), and for glGen* / glGet* the trailing output array
PyOpenGL's wrappers accept (``glGenTextures(n, array)``,
``glGetFloatv(pname, array)``, ``glGetIntegerv(pname, ctypes.byref(x))``):
the result is written into it and the array is returned (:func:`output_form`).
"""

from __future__ import annotations

import ctypes
import functools
import inspect
import re

import numpy as np

from . import _surface_data as D

__all__ = ["as_8_bit", "build", "status", "missing", "NullFunction", "ABSENT_IN_MESA", "accepts_ctypes", "output_form", "write_output",
           "ctypes_types", "extension_names"]

_VENDOR = re.compile(r"(ARB|EXT|SGIS|SGIX|SGI|NV|ATI|IBM|MESA|APPLE|HP|INGR|SUN|KHR|OES)$")
#: Names PyOpenGL gives the output parameter of a glGet*/glGen* function.
_OUTPUT_NAMES = {"data", "params", "textures", "buffers", "equation", "v", "values", "ids"}
_REPORT = "docs/pyopengl_surface.md"



def _output_value_error(op, message):
    """A bad output argument (an array too small or read-only) as texgl's ValueError."""
    from .errors import ArgumentValueError
    return ArgumentValueError(op, "output", message=message)


def _output_type_error(op, message):
    from .errors import ArgumentTypeError
    return ArgumentTypeError(op, "output", message=message)

def as_8_bit(x, encoding: str = "utf-8") -> bytes:
    """PyOpenGL's ``as_8_bit``: str encoded, bytes as they are (its star-imports export it)."""
    if isinstance(x, bytes):
        return x
    return (x if isinstance(x, str) else str(x)).encode(encoding)


#: Extensions Mesa does not have either (it dropped the imaging subset): under
#: PyOpenGL on Mesa their entry points are null functions, so texgl makes them
#: the same -- false in a boolean test, NullFunctionError when called.
ABSENT_IN_MESA = ("GL_ARB_imaging", "GL_EXT_convolution", "GL_EXT_histogram",
                  "GL_SGI_color_table", "GL_EXT_color_subtable")


class NullFunction:
    """An entry point that neither texgl nor Mesa provides (PyOpenGL's null function).

    ``bool(f)`` is False, as PyOpenGL's own check ``if glHistogram:`` expects,
    and calling it raises :class:`texgl.errors.NullFunctionError`.
    """

    texgl_missing = True

    def __init__(self, name: str, where: str):
        self.__name__ = self.__qualname__ = name
        self.where = where
        self.__doc__ = (f"{name} ({where}) is not available: Mesa has no {where} either. "
                        "Calling it raises NullFunctionError.")

    def __bool__(self):
        return False

    def __call__(self, *args, **kwargs):
        from .errors import NullFunctionError
        raise NullFunctionError(
            f"Attempt to call an undefined function {self.__name__}: {self.where} is not "
            "available in texgl, as it is not in Mesa (check bool("
            f"{self.__name__}) before calling)")

    def __repr__(self):
        return f"<NullFunction {self.__name__}>"


def missing(name: str, where: str):
    """A stand-in for an entry point texgl does not implement: raises NotImplementedError."""
    if where in ABSENT_IN_MESA:
        return NullFunction(name, where)
    def not_implemented(*args, **kwargs):
        raise NotImplementedError(
            f"texgl does not implement {name} ({where}); the names texgl lacks are "
            f"listed in {_REPORT}")
    not_implemented.__name__ = not_implemented.__qualname__ = name
    not_implemented.__doc__ = (f"{name} ({where}) is not implemented by texgl: calling it "
                               "raises NotImplementedError.")
    not_implemented.texgl_missing = True
    return not_implemented


def accepts_ctypes(fn):
    """``fn`` taking ctypes scalars (``GLuint(3)``, ``GLfloat(0.5)``) as their values.

    PyOpenGL hands such arguments to C, which reads the number; Python's
    int() and float() do not accept them, so they are unwrapped first.
    """
    if getattr(fn, "texgl_missing", False) or getattr(fn, "texgl_ctypes", False):
        return fn
    simple = ctypes._SimpleCData

    @functools.wraps(fn)
    def call(*args, **kwargs):
        for a in args:
            if isinstance(a, simple):
                args = tuple(x.value if isinstance(x, simple) else x for x in args)
                break
        return fn(*args, **kwargs)
    call.texgl_ctypes = True
    return call


def _target_array(op: str, out):
    """A writable flat numpy view of an output argument (ctypes object, byref, ndarray)."""
    if type(out).__name__ == "CArgObject":          # ctypes.byref(x)
        out = out._obj
    if isinstance(out, np.ndarray):
        if not out.flags.writeable:
            raise _output_value_error(op, f"{op}: the output array is read-only")
        return out.reshape(-1) if out.flags.c_contiguous else None, out
    if isinstance(out, (ctypes.Array, ctypes._SimpleCData)):
        return np.ctypeslib.as_array((ctypes.c_ubyte * ctypes.sizeof(out)).from_buffer(out)), out
    if isinstance(out, ctypes._Pointer):
        return None, out
    raise _output_type_error(op, f"{op}: the output argument must be a numpy array, a ctypes array or "
                    f"scalar, or ctypes.byref(...) of one, not {type(out).__name__}")


def _check_room(op: str, out, n: int) -> None:
    """Raise the error :func:`write_output` would for ``n`` values, without writing."""
    if isinstance(out, list):
        if len(out) < n:
            raise _output_value_error(op, f"{op}: the output list has room for {len(out)} "
                                      f"values, {n} needed")
        return
    flat, obj = _target_array(op, out)
    if isinstance(obj, ctypes._Pointer):
        return
    if isinstance(obj, (ctypes.Array, ctypes._SimpleCData)):
        elem = obj._type_ if isinstance(obj, ctypes.Array) else type(obj)
        room = ctypes.sizeof(obj) // ctypes.sizeof(elem)
    else:
        room = obj.size
    if room < n:
        raise _output_value_error(op, f"{op}: the output array has room for {room} values, "
                                  f"{n} needed")


def write_output(op: str, out, value):
    """Write a glGet*/glGen* result into PyOpenGL's output argument ``out``; return ``out``.

    Numbers are converted to the output's element type; bytes results
    (glGetBufferSubData) are copied as raw memory.

    Raises
    ------
    TypeError
        For an output that is no array.
    ValueError
        When the output has room for fewer values than the result.
    """
    if value is None:                   # the call set a GL error and returned nothing
        return out
    if isinstance(out, list):
        vals = np.asarray(value).reshape(-1).tolist()
        if len(out) < len(vals):
            raise _output_value_error(op, f"{op}: the output list has room for {len(out)} values, "
                             f"{len(vals)} needed")
        out[:len(vals)] = vals
        return out
    flat, obj = _target_array(op, out)
    if isinstance(value, (bytes, bytearray)):
        src = np.frombuffer(bytes(value), np.uint8)
        dst = flat if flat is None or flat.dtype == np.uint8 else flat.view(np.uint8)
    else:
        src = np.asarray(value).reshape(-1)
        dst = flat
    if isinstance(obj, ctypes._Pointer):
        base = obj._type_
        dst = np.ctypeslib.as_array(ctypes.cast(obj, ctypes.POINTER(base)), shape=(src.size,))
    elif isinstance(obj, (ctypes.Array, ctypes._SimpleCData)) and not isinstance(value, (bytes, bytearray)):
        elem = obj._type_ if isinstance(obj, ctypes.Array) else type(obj)
        n = ctypes.sizeof(obj) // ctypes.sizeof(elem)
        dst = np.ctypeslib.as_array(ctypes.cast(ctypes.pointer(obj), ctypes.POINTER(elem)),
                                    shape=(n,))
    if dst is None:                     # a non-contiguous numpy array
        if obj.size < src.size:
            raise _output_value_error(op, f"{op}: the output array has room for {obj.size} values, "
                             f"{src.size} needed")
        obj.flat[:src.size] = src
        return out
    if dst.size < src.size:
        raise _output_value_error(op, f"{op}: the output array has room for {dst.size} values, "
                         f"{src.size} needed")
    dst[:src.size] = src.astype(dst.dtype, copy=False) if src.dtype != dst.dtype else src
    return out


def _positional_capacity(fn):
    """(required, maximum) positional arguments ``fn`` binds; maximum None if *args."""
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return 0, None
    req, most = 0, 0
    for p in sig.parameters.values():
        if p.kind == p.VAR_POSITIONAL:
            return req, None
        if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD):
            most += 1
            if p.default is p.empty:
                req += 1
    return req, most


def output_form(fn, name: str, argnames):
    """Add PyOpenGL's trailing output argument to a glGen*/glGet* function, if it lacks it.

    ``argnames`` are PyOpenGL's argument names for ``name``; the last one is
    the output when it has one of PyOpenGL's output names.  Called with all
    of them, the function computes its result from the others, writes it into
    the output (:func:`write_output`) and returns the output, as PyOpenGL.
    """
    if not argnames or not re.match(r"gl(Get|Gen)[A-Z]", name) \
            or argnames[-1] not in _OUTPUT_NAMES:
        return fn
    k = len(argnames)
    req, most = _positional_capacity(fn)
    if most is None or req > k - 1 or most < k - 1:
        return fn

    @functools.wraps(fn)
    def call(*args, **kwargs):
        out = kwargs.pop(argnames[-1], None)
        if len(args) == k:
            out, args = args[-1], args[:-1]
        if out is None:
            return fn(*args, **kwargs)
        if name.startswith("glGen") and args and isinstance(args[0], (int, np.integer)):
            # glGen* changes state: a bad output must fail before any name is taken.
            _check_room(name, out, int(args[0]))
        return write_output(name, out, fn(*args, **kwargs))
    params = [inspect.Parameter(a, inspect.Parameter.POSITIONAL_OR_KEYWORD) for a in argnames[:-1]]
    params.append(inspect.Parameter(argnames[-1], inspect.Parameter.POSITIONAL_OR_KEYWORD,
                                    default=None))
    call.__signature__ = inspect.Signature(params)
    return call


def ctypes_types(table: dict) -> dict:
    """The ctypes type names of a data table (``GLfloat`` -> ctypes.c_float, ...)."""
    out = {}
    for name, spec in table.items():
        if spec[0] == "simple":
            out[name] = getattr(ctypes, spec[1])
        else:
            out[name] = getattr(ctypes, spec[1]) * spec[2]
    return out


def extension_names(ext: str) -> list:
    """PyOpenGL's names in ``OpenGL.GL.<ext>`` (e.g. "ARB.multitexture"); [] if unknown."""
    return list(D.EXTENSIONS.get(ext, ()))


class Handle:
    """A PyOpenGL constant that is an object, not a number (GLUT_STROKE_ROMAN)."""

    def __init__(self, name: str):
        self.name = name

    def __repr__(self):
        return self.name


_STATUS: dict = {}


def status(module: str) -> dict:
    """{name: "implemented" | "alias" | "missing"} for the functions of ``module``
    ("GL", "GLU" or "GLUT") as last built."""
    return dict(_STATUS.get(module, {}))


def _origin(module: str, name: str) -> str:
    if module == "GL":
        where = D.GL_ORIGIN.get(name, "GL")
        return where.replace("GL_", "GL ").replace("_", ".") if where.startswith("GL_") \
            else f"GL_{where.replace('.', '_')}"
    return module


def build(module: str, implemented: dict, constants: dict) -> dict:
    """The namespace of texgl.<module>: texgl's names completed to PyOpenGL's.

    Parameters
    ----------
    module : {"GL", "GLU", "GLUT"}
    implemented : dict
        texgl's entry points by name.
    constants : dict
        texgl's constants by name (values win over the data's).
    """
    table = {"GL": (D.GL_FUNCTIONS, D.GL_CONSTANTS, D.GL_TYPES),
             "GLU": (D.GLU_FUNCTIONS, D.GLU_CONSTANTS, D.GLU_TYPES),
             "GLUT": (D.GLUT_FUNCTIONS, D.GLUT_CONSTANTS, D.GLUT_TYPES)}[module]
    functions, data_constants, types = table
    from .gl.constants import GLenum
    ns = dict(ctypes_types(types))
    for name, value in data_constants.items():
        if name not in constants:
            ns[name] = GLenum(name, value) if value is not None else Handle(name)
    ns.update(constants)
    st = {}
    funcs = {}
    for name, fn in implemented.items():
        funcs[name] = fn
        st[name] = "implemented"
    for name in functions:
        if name in funcs:
            continue
        core = _VENDOR.sub("", name)
        if core != name and core in implemented and functions.get(core) is not None \
                and functions.get(name) is not None and len(functions[core]) == len(functions[name]):
            funcs[name] = implemented[core]
            st[name] = "alias"
        else:
            funcs[name] = missing(name, _origin(module, name))
            st[name] = "missing"
    for name, fn in funcs.items():
        if isinstance(fn, NullFunction):
            ns[name] = fn
            continue
        wrapped = accepts_ctypes(output_form(fn, name, functions.get(name)))
        ns[name] = wrapped
    _STATUS[module] = st
    return ns
