"""Exceptions raised by texgl's GL, GLU and GLUT modules."""

from __future__ import annotations


class Error(Exception):
    """Base class of texgl errors (like ``OpenGL.error.Error``)."""


class GLError(Error):
    """A GL error, raised after the failing call while error checking is on.

    Mirrors ``OpenGL.error.GLError``: ``err`` is the GL error code,
    ``baseOperation`` the entry point's name, ``cArguments`` its arguments and
    ``description`` the GLU error string.  The call that raised changed no
    state (spec 2.5).
    """

    def __init__(self, err, baseOperation=None, cArguments=(), description=None, result=None):
        self.err = int(err)
        self.baseOperation = baseOperation
        self.cArguments = tuple(cArguments)
        self.result = result
        self.description = description or _DESCRIPTIONS.get(self.err, "unknown error")
        #: For an error raised by glEnd: the entry point that caused it inside glBegin/glEnd.
        self.origin = None
        super().__init__(self.err)

    def __str__(self):
        args = ", ".join(repr(a) for a in self.cArguments)
        return (
            f"GLError(err={self.err} ({self.description}), "
            f"baseOperation={self.baseOperation}({args}))"
        )


class ArgumentError(Error):
    """A Python argument of a texgl function that no GL error describes.

    Raised as :class:`ArgumentTypeError` (a TypeError) or
    :class:`ArgumentValueError` (a ValueError), so ``except TypeError`` and
    ``except ValueError`` catch them.  The message names the function, the
    argument and what it accepts.

    Attributes
    ----------
    function : str
        The entry point (``"glTexImage2D"``, ``"Renderer.draw"``).
    argument : str or None
        The parameter's name, when texgl could tell which one it was.
    value : object
        The offending value.
    accepts : str
        What the argument accepts.
    """

    def __init__(self, function, argument=None, value=None, accepts="", message=None):
        self.function = function
        self.argument = argument
        self.value = value
        self.accepts = accepts
        if message is None:
            where = f"argument {argument!r}" if argument else "an argument"
            message = f"{function}: {where} must be {accepts}, got {_short_repr(value)}"
        super().__init__(message)


class ArgumentTypeError(ArgumentError, TypeError):
    """An argument of the wrong Python type (see :class:`ArgumentError`)."""


class ArgumentValueError(ArgumentError, ValueError):
    """An argument with a value texgl cannot take (inf as a size, say)."""


def _short_repr(v, limit: int = 80) -> str:
    try:
        r = repr(v)
    except Exception:                        # a broken __repr__ must not hide the real error
        r = f"<{type(v).__name__}>"
    if len(r) > limit:
        r = r[: limit - 3] + "..."
    return f"{r} ({type(v).__name__})" if v is not None else "None"


class GLUError(Error):
    """A GLU error (``OpenGL.GLU.GLUError``)."""


class GLUTError(Error):
    """A GLUT error (``OpenGL.error.GLUTError``)."""


class NullFunctionError(Error, NotImplementedError):
    """A GL entry point that is not available (``OpenGL.error.NullFunctionError``).

    Also a NotImplementedError, the error texgl raises for everything it lacks.
    """


class NoContextError(Error):
    """A GL call was made while no texgl context is current."""


_DESCRIPTIONS = {
    0x0500: "invalid enumerant",
    0x0501: "invalid value",
    0x0502: "invalid operation",
    0x0503: "stack overflow",
    0x0504: "stack underflow",
    0x0505: "out of memory",
    0x0506: "invalid framebuffer operation",
}
