"""Offscreen rendering contexts."""

from __future__ import annotations

import numpy as np

from .errors import GLError
from .gl import _context
from .pipeline.framebuffer import Framebuffer
from .state.gl_state import GLState


#: Framebuffer bytes per pixel, for the memory budget: RGBA8, depth (uint32),
#: stencil, softpipe's float colour cache and the read-back copies.
BYTES_PER_PIXEL = 48


class Context:
    """An offscreen RGBA8 colour buffer with 24-bit depth and 8-bit stencil.

    The context becomes current in the calling thread when created (each
    thread has its own current context, see :meth:`make_current`).  Each
    context has its own GL state and its own texture objects.

    Parameters
    ----------
    width, height : int
        Size of the framebuffer in pixels (1 to 16384).  A framebuffer larger
        than :data:`texgl.config.MAX_ALLOCATION` allows raises
        ``GLError(GL_OUT_OF_MEMORY)``.

    Examples
    --------
    >>> import texgl
    >>> from texgl.GL import *
    >>> ctx = texgl.Context(64, 64)
    >>> glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT)
    >>> ctx.image()[0, 0].tolist()
    [0, 0, 255, 255]
    """

    def __init__(self, width: int, height: int):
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
        self.width = width
        self.height = height
        self.framebuffer = Framebuffer(width, height)
        self.state = GLState(width, height)
        self.make_current()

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

    def __repr__(self):
        return f"<texgl.Context {self.width}x{self.height}{' (current)' if self.is_current else ''}>"
