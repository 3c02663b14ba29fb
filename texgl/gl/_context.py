"""The current context and GL error reporting (spec 2.5).

Every entry point starts with ``ctx = current()``.  An entry point that finds
an error calls :func:`error` *before* changing anything and returns, so a
failing call leaves the state untouched.  :func:`error` records the first
error for glGetError, or, while error checking is on and we are outside
glBegin/glEnd (as PyOpenGL does), raises :class:`texgl.GLError` at once.

Each thread has its own current context, as in GL (GLX/WGL make a context
current *in the calling thread*): :func:`set_current` affects only the calling
thread, and a new thread starts with no current context.  Whether errors
raise is also decided per thread: :func:`quiet` turns raising off for the
calling thread only (GLU's internal GL calls use it), so one thread's GLU
call cannot silence another thread's errors.

An error recorded between glBegin and glEnd is raised by glEnd (PyOpenGL's
behaviour); texgl's message then names the call that caused it.
"""

from __future__ import annotations

import threading
from contextlib import contextmanager

from .. import config
from ..errors import GLError, NoContextError

GL_INVALID_ENUM = 0x0500
GL_INVALID_VALUE = 0x0501
GL_INVALID_OPERATION = 0x0502
GL_STACK_OVERFLOW = 0x0503
GL_STACK_UNDERFLOW = 0x0504
GL_OUT_OF_MEMORY = 0x0505


class _ThreadState(threading.local):
    """Per-thread: the current context and the quiet depth (see :func:`quiet`)."""

    ctx = None
    quiet = 0


_tls = _ThreadState()


def set_current(ctx) -> None:
    """Make ``ctx`` (a :class:`texgl.Context` or None) current in the calling thread."""
    _tls.ctx = ctx


def current():
    """The calling thread's current context; raises NoContextError when there is none."""
    ctx = _tls.ctx
    if ctx is None:
        raise NoContextError(
            "no current texgl context in this thread: create one with "
            "texgl.Context(width, height) or call ctx.make_current()"
        )
    return ctx


def peek():
    """The calling thread's current context or None."""
    return _tls.ctx


def checking() -> bool:
    """Whether a GL error raises GLError in the calling thread now."""
    return config.ERROR_CHECKING and not _tls.quiet


@contextmanager
def quiet():
    """Within the block, GL errors of the calling thread are recorded, not raised.

    This is how GLU's own GL calls behave: Mesa's libGLU calls the GL from C,
    so PyOpenGL raises nothing for them and the first error stays for
    glGetError.
    """
    _tls.quiet += 1
    try:
        yield
    finally:
        _tls.quiet -= 1


def _call_text(op: str, args) -> str:
    from ..errors import _short_repr
    parts = []
    for a in tuple(args)[:10]:
        r = _short_repr(a, 40)
        parts.append(r.rsplit(" (", 1)[0] if not r.startswith("None") else "None")
    return f"{op}({', '.join(parts)}{', ...' if len(tuple(args)) > 10 else ''})"


def error(code: int, op: str, args=(), hint: str | None = None) -> None:
    """Report GL error ``code`` from entry point ``op`` called with ``args``.

    Raises
    ------
    GLError
        While error checking is on and not between glBegin and glEnd.
    """
    st = current().state
    if st.batch is None and checking():
        exc = GLError(code, op, args)
        if hint:
            exc.description = f"{exc.description}: {hint}"
        raise exc
    if st.error == 0:
        st.error = int(code)
        # Remembered for glEnd's message (spec 2.5 keeps only the code).
        st.error_origin = (_call_text(op, args), hint) if st.batch is not None else None


def check_deferred(op: str, args=()) -> None:
    """After glEnd: raise the error recorded inside glBegin/glEnd, as PyOpenGL does.

    The message names the first call that failed between glBegin and glEnd
    (PyOpenGL only says that glEnd raised).
    """
    st = current().state
    if checking() and st.error:
        code, st.error = st.error, 0
        origin, st.error_origin = getattr(st, "error_origin", None), None
        exc = GLError(code, op, args)
        if origin is not None:
            call, hint = origin
            exc.description = (f"{exc.description}: first error between glBegin and glEnd "
                               f"from {call}" + (f" ({hint})" if hint else ""))
            exc.origin = call.split("(", 1)[0]
        raise exc


def invalid_enum(op: str, *args, hint=None):
    error(GL_INVALID_ENUM, op, args, hint)


def invalid_value(op: str, *args, hint=None):
    error(GL_INVALID_VALUE, op, args, hint)


def invalid_operation(op: str, *args, hint=None):
    error(GL_INVALID_OPERATION, op, args, hint)


def out_of_memory(op: str, *args, hint=None):
    error(GL_OUT_OF_MEMORY, op, args, hint)


def outside_begin_end(op: str, args=()) -> bool:
    """True if we are outside glBegin/glEnd; otherwise report INVALID_OPERATION."""
    if current().state.batch is not None:
        error(GL_INVALID_OPERATION, op, args, "not allowed between glBegin and glEnd")
        return False
    return True
