"""The offscreen framebuffer: RGBA8 colour, 24-bit depth, 8-bit stencil, and its pending frame."""

from __future__ import annotations

import numpy as np

from .kernels import layout as L

DEPTH_BITS = 24
DEPTH_MAX = (1 << DEPTH_BITS) - 1

#: Tile edge in pixels (llvmpipe's); a multiple of 2, so 2x2 quads never straddle tiles.
TILE_SIZE = 64


class Framebuffer:
    """Colour, depth and stencil arrays of one context, and the draws not yet run.

    Row 0 of each array is the *bottom* row of the window (GL window
    coordinates); :meth:`image` flips it for display.  Drawing is deferred
    (``texgl.pipeline.scene``): the arrays are up to date only after
    :meth:`flush` (or :meth:`execute`), which every read of them calls.

    Parameters
    ----------
    width, height : int
        Size in pixels.
    alpha, depth, stencil : bool
        Whether the framebuffer has alpha, depth and stencil bits.  Without
        alpha, written alpha is dropped and alpha reads back as 1; without a
        depth or stencil buffer, that test passes and nothing is written
        (spec 4.1.5-4.1.6).
    tile : int
        Tile size of the deferred frame (an even number of pixels).
    """

    def __init__(self, width: int, height: int, *, alpha: bool = True, depth: bool = True,
                 stencil: bool = True, tile: int = TILE_SIZE):
        from .scene import Scene

        self.width = int(width)
        self.height = int(height)
        tile = int(tile)
        if tile < 2 or tile % 2:
            raise ValueError(f"tile must be an even number of pixels >= 2, got {tile}")
        self.has_alpha = bool(alpha)
        self.has_depth = bool(depth)
        self.has_stencil = bool(stencil)
        self.alpha_bits = 8 if alpha else 0
        self.depth_bits = DEPTH_BITS if depth else 0
        self.stencil_bits = 8 if stencil else 0
        self.color = np.zeros((self.height, self.width, 4), np.uint8)
        if not alpha:
            self.color[..., 3] = 255
        self.depth = np.full((self.height, self.width), DEPTH_MAX, np.uint32)
        self.stencil = np.zeros((self.height, self.width), np.uint8)
        # softpipe keeps colour in float while drawing and rounds to 8 bits only
        # when it flushes: this shadow holds the float values, tile by tile.
        self.color_float = np.zeros((self.height, self.width, 4), np.float32)
        self.tile = tile
        self.tiles_x = -(-self.width // tile)
        self.tiles_y = -(-self.height // tile)
        self.shadow_valid = np.zeros(self.tiles_x * self.tiles_y, np.uint8)
        flags = (L.FB_HAS_ALPHA if alpha else 0) | (L.FB_HAS_DEPTH if depth else 0) \
            | (L.FB_HAS_STENCIL if stencil else 0)
        self.config = np.array([self.width, self.height, tile, self.tiles_x, self.tiles_y, flags],
                               np.int64)
        self.scene = Scene(self)

    @property
    def color32(self) -> np.ndarray:
        """``color`` viewed as (h, w) little-endian packed RGBA8 words."""
        return self.color.view(np.uint32).reshape(self.height, self.width)

    def execute(self) -> None:
        """Run the pending draws; the float colour shadow stays valid (not a GL flush)."""
        self.scene.execute()

    def flush(self) -> None:
        """A GL flush point (glFlush, glFinish, reads, copies, ``image()``).

        Runs the pending draws, then forgets the float colours, as a softpipe
        tile-cache flush does: later blending reads the stored 8-bit values.
        """
        self.scene.execute()
        self.shadow_valid[:] = 0

    def image(self) -> np.ndarray:
        """The colour buffer as an (h, w, 4) uint8 array, top row first."""
        self.flush()
        return self.color[::-1].copy()
