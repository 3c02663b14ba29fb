"""Offscreen rendering contexts."""

from __future__ import annotations


import numpy as np

from .errors import GLError
from .gl import _context
from .pipeline import prefetch
from .pipeline.framebuffer import Framebuffer
from .state.gl_state import GLState

#: Framebuffer bytes per pixel, for the memory budget: RGBA8, depth (uint32),
#: stencil, softpipe's float colour cache and the read-back copies.
BYTES_PER_PIXEL = 48


def _bits(value, name: str, on: int, allowed: tuple) -> int:
    """A buffer request (bool, or a bit count) as a bit count."""
    if value is True:
        return on
    if value is False or value is None:
        return 0
    if isinstance(value, (int, np.integer)) and int(value) in allowed:
        return int(value)
    raise ValueError(f"texgl.Context: {name} must be True, False or one of "
                     f"{', '.join(map(str, allowed))} bits, got {value!r}")


class Context:
    """An offscreen framebuffer (RGB8, optional alpha, depth, stencil, accumulation).

    The context becomes current in the calling thread when created (each
    thread has its own current context, see :meth:`make_current`).  Each
    context has its own GL state and its own texture objects.

    Parameters
    ----------
    width, height : int
        Size of the framebuffer in pixels (1 to 16384).  A framebuffer larger
        than :data:`texgl.config.MAX_ALLOCATION` allows raises
        ``GLError(GL_OUT_OF_MEMORY)``.
    alpha : bool or int, keyword-only
        Destination alpha: True (8 bits, the default) or False/0.  Without
        alpha, destination alpha reads as 1 and written alpha is dropped.
    depth : bool or int, keyword-only
        Depth buffer: True (24 bits, the default), False/0 (no buffer: the
        depth test passes and writes nothing), 16, 24 or 32 bits.
    stencil : bool or int, keyword-only
        Stencil buffer: True (8 bits, the default) or False/0 (no buffer).
    accum : bool or int, keyword-only
        Accumulation buffer: False (the default), True (16 bits per
        channel, as Mesa's) or 16.

    The bits are kept as ``alpha_bits``, ``depth_bits``, ``stencil_bits`` and
    ``accum_bits`` (per channel) and reported by glGetIntegerv(GL_ALPHA_BITS,
    GL_DEPTH_BITS, GL_STENCIL_BITS, GL_ACCUM_*_BITS).  texgl.GLUT chooses
    them from glutInitDisplayMode as freeglut on Mesa does.

    Examples
    --------
    >>> import texgl
    >>> from texgl.GL import *
    >>> ctx = texgl.Context(64, 64)
    >>> glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT)
    >>> ctx.image()[0, 0].tolist()
    [0, 0, 255, 255]
    """

    def __init__(self, width: int, height: int, *, alpha=True, depth=True, stencil=True,
                 accum=False):
        width, height = _size(width, height)
        self.alpha_bits = _bits(alpha, "alpha", 8, (0, 8))
        self.depth_bits = _bits(depth, "depth", 24, (0, 16, 24, 32))
        self.stencil_bits = _bits(stencil, "stencil", 8, (0, 8))
        self.accum_bits = _bits(accum, "accum", 16, (0, 16))
        #: GL_DOUBLEBUFFER: False for a plain context; GLUT sets it for GLUT_DOUBLE
        #: windows (texgl has one colour buffer, glutSwapBuffers ends the frame).
        self.doublebuffer = False
        self.width = width
        self.height = height
        self.framebuffer = self._new_framebuffer(width, height)
        prefetch.start()       # an empty kernel cache: compile the back end alongside
        self.state = GLState(width, height)
        self.make_current()

    @property
    def buffer_bits(self) -> dict:
        """The bits asked for, as the keyword arguments Framebuffer takes."""
        return dict(alpha_bits=self.alpha_bits, depth_bits=self.depth_bits,
                    stencil_bits=self.stencil_bits, accum_bits=self.accum_bits)

    def _new_framebuffer(self, width: int, height: int):
        return Framebuffer(width, height, **self.buffer_bits)

    def resize(self, width: int, height: int) -> None:
        """Give the context a new framebuffer of ``width`` x ``height`` (contents undefined)
        with the same buffers; the GL state is kept (a GLUT window being resized)."""
        width, height = _size(width, height)
        self.framebuffer.execute()       # the pending draws count in an active query
        self.framebuffer = self._new_framebuffer(width, height)
        self.width, self.height = width, height
        from .gl.queries import reopen_active_query
        reopen_active_query(self)

    def make_current(self) -> "Context":
        """Make this context current in the calling thread; returns it."""
        _context.set_current(self)
        return self

    @property
    def is_current(self) -> bool:
        return _context.peek() is self

    def image(self) -> np.ndarray:
        """The colour buffer as an (h, w, 4) uint8 array, top row first."""
        return self.framebuffer.image()

    def save(self, path) -> None:
        """Write the colour buffer to ``path`` as a PNG."""
        from PIL import Image

        Image.fromarray(self.image(), "RGBA").save(path)

    def _repr_png_(self) -> bytes:
        """The colour buffer as PNG bytes: Jupyter and IPython show a context as its picture."""
        return _png_bytes(self.image())

    def __repr__(self):
        return f"<texgl.Context {self.width}x{self.height}{' (current)' if self.is_current else ''}>"


def _png_bytes(img) -> bytes:
    """(h, w, 4) uint8, top row first -> PNG file bytes."""
    import io

    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(img), "RGBA").save(buf, format="PNG")
    return buf.getvalue()


def _size(width, height) -> tuple:
    """Checked framebuffer size: 1..16384 per side, within the memory budget."""
    from .gl import _check as V
    width = V.integer("Context", "width", width, "an integer 1..16384")
    height = V.integer("Context", "height", height, "an integer 1..16384")
    if not (1 <= width <= 16384 and 1 <= height <= 16384):
        raise ValueError(f"context size must be 1..16384 per side, got {width}x{height}")
    nbytes = width * height * BYTES_PER_PIXEL
    if not V.within_budget(nbytes):
        err = GLError(_context.GL_OUT_OF_MEMORY, "Context", (width, height))
        err.description += (f": a {width}x{height} framebuffer needs about {V._human(nbytes)}, "
                            f"more than texgl.config.MAX_ALLOCATION ({V._human(V.budget())})")
        raise err
    return width, height
