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
        super().__init__(self.err)

    def __str__(self):
        args = ", ".join(repr(a) for a in self.cArguments)
        return (
            f"GLError(err={self.err} ({self.description}), "
            f"baseOperation={self.baseOperation}({args}))"
        )


class GLUError(Error):
    """A GLU error (``OpenGL.GLU.GLUError``)."""


class GLUTError(Error):
    """A GLUT error (``OpenGL.error.GLUTError``)."""


class NullFunctionError(Error):
    """A GL entry point that is not available (``OpenGL.error.NullFunctionError``)."""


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
