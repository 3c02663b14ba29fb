"""Argument conversion with named errors, GL integer ranges, and the memory budget.

Conversions (:func:`integer`, :func:`number`) turn a Python argument into an
int or float, or raise :class:`texgl.errors.ArgumentTypeError` /
:class:`~texgl.errors.ArgumentValueError` naming the function, the argument
and what it accepts (``inf`` as a size is a ValueError, ``None`` a
TypeError) -- never a bare OverflowError or TypeError from ``int()``.

GL ranges: a C caller cannot pass a GLsizei above 2**31 - 1 at all (ctypes
would wrap it to a negative number, which GL rejects with INVALID_VALUE), so
:func:`sizei` reports INVALID_VALUE for a negative count *or* one beyond
GLsizei, at once, before anything is sized from it.

The budget (:func:`fits`): an entry point estimates the bytes a call will
allocate from its arguments and asks first; over
:data:`texgl.config.MAX_ALLOCATION` it reports GL_OUT_OF_MEMORY (state
unchanged) instead of letting NumPy raise MemoryError halfway.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from .. import config
from ..errors import ArgumentTypeError, ArgumentValueError
from . import _context as C

GLINT_MIN, GLINT_MAX = -(2 ** 31), 2 ** 31 - 1
GLSIZEI_MAX = GLINT_MAX
GLUINT_MAX = 2 ** 32 - 1
GLSIZEIPTR_MAX = 2 ** 63 - 1

#: Working memory per vertex of a draw, in bytes: the float64 position, the
#: 44-float attribute record, clip and window coordinates, varyings and the
#: primitive assembly (measured: about 0.7 KiB per vertex of a textured,
#: lit quad-strip draw, rounded up).
VERTEX_BYTES = 1024
#: Working memory per texel of an uploaded texture image: client bytes, the
#: unpacked float32 RGBA, the stored texels and a GENERATE_MIPMAP chain.
TEXEL_BYTES = 48
#: Working memory per pixel of glReadPixels / glCopyTexImage: float32 RGBA
#: read-back plus the packed result.
PIXEL_BYTES = 40
#: Per primitive segment drawn as its own batch (a quadric stack, an
#: evaluator row): the Python objects and the assembly of one segment.
SEGMENT_BYTES = 16 << 10
#: Per reserved object name (a texture or buffer name: a dict entry).
NAME_BYTES = 128


def _accepts_int(accepts):
    return accepts or "an integer"


def integer(op: str, name: str, v, accepts: str | None = None) -> int:
    """``v`` as a Python int (floats truncate, as texgl's entry points always did).

    Raises
    ------
    ArgumentTypeError
        For None, strings and other non-numbers.
    ArgumentValueError
        For inf and NaN.
    """
    if isinstance(v, (bool, int, np.integer)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        if not math.isfinite(v):
            raise ArgumentValueError(op, name, v, _accepts_int(accepts) + ", not inf or NaN")
        return int(v)
    if isinstance(v, np.ndarray) and v.ndim == 0 and v.dtype.kind in "biuf":
        return integer(op, name, v.item(), accepts)
    if v is None or isinstance(v, (str, bytes, bytearray, complex)) or not isinstance(
            v, numbers.Number) and not hasattr(v, "__index__") and not hasattr(v, "__int__"):
        raise ArgumentTypeError(op, name, v, _accepts_int(accepts))
    try:
        return int(v)
    except (TypeError, ValueError, OverflowError):
        raise ArgumentTypeError(op, name, v, _accepts_int(accepts)) from None


def number(op: str, name: str, v, accepts: str = "a number") -> float:
    """``v`` as a Python float (inf and NaN pass: GL takes them as floats)."""
    if isinstance(v, (bool, int, float, np.integer, np.floating)):
        try:
            return float(v)
        except OverflowError:                   # an int beyond double range
            raise ArgumentValueError(op, name, v, accepts + " within double range") from None
    if isinstance(v, np.ndarray) and v.ndim == 0 and v.dtype.kind in "biuf":
        return float(v.item())
    if v is None or isinstance(v, (str, bytes, bytearray, complex)):
        raise ArgumentTypeError(op, name, v, accepts)
    try:
        return float(v)
    except (TypeError, ValueError, OverflowError):
        raise ArgumentTypeError(op, name, v, accepts) from None


def sizei(op: str, args, v, name: str, what: str = "count"):
    """A GLsizei argument as int, or None after reporting INVALID_VALUE.

    Negative values and values beyond GLsizei (2**31 - 1) are INVALID_VALUE
    (spec 2.5: a negative count; a C caller cannot pass the others at all).
    """
    n = integer(op, name, v, "an integer (GLsizei)")
    if n < 0:
        C.invalid_value(op, *args, hint=f"negative {what} {n}")
        return None
    if n > GLSIZEI_MAX:
        C.invalid_value(op, *args, hint=f"{what} {n} is beyond GLsizei (2**31 - 1)")
        return None
    return n


def glint(op: str, args, v, name: str):
    """A GLint argument as int, or None after INVALID_VALUE when outside GLint."""
    n = integer(op, name, v, "an integer (GLint)")
    if not GLINT_MIN <= n <= GLINT_MAX:
        C.invalid_value(op, *args, hint=f"{name} {n} is outside GLint")
        return None
    return n


def budget() -> int:
    """The current memory budget of one call, in bytes (texgl.config.MAX_ALLOCATION)."""
    return int(config.MAX_ALLOCATION)


def within_budget(nbytes) -> bool:
    """Whether ``nbytes`` (any size: Python ints do not overflow) fits the budget."""
    return int(nbytes) <= budget()


def fits(op: str, args, nbytes, what: str) -> bool:
    """True if ``nbytes`` fits the budget; otherwise report GL_OUT_OF_MEMORY and False.

    Parameters
    ----------
    op : str
        Entry point name.
    args : tuple
        Its arguments (for the GLError).
    nbytes : int
        Estimated bytes the call would allocate.
    what : str
        What needs the memory ("a 16384 x 16384 RGBA image"), for the message.
    """
    nbytes = int(nbytes)
    if nbytes <= budget():
        return True
    C.out_of_memory(op, *args, hint=(
        f"{what} needs about {_human(nbytes)}, more than texgl.config.MAX_ALLOCATION "
        f"({_human(budget())})"))
    return False


def _human(n: int) -> str:
    for unit in ("bytes", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if n < 1024 or unit == "PiB":
            return f"{n} {unit}" if unit == "bytes" else f"{n:.1f} {unit}"
        n /= 1024
    return str(n)
