"""The offscreen framebuffer: RGBA8 colour, 24-bit depth, 8-bit stencil, and its pending frame."""

from __future__ import annotations

import numpy as np

from .kernels import layout as L

DEPTH_BITS = 24                  # the default depth buffer (Mesa's Z24_UNORM_S8_UINT)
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
    alpha_bits : {8, 0}
        Without alpha, written alpha is dropped and alpha reads back as 1.
    depth_bits : {24, 16, 32, 0}
        The depth buffer's precision, as softpipe's Z24_UNORM_S8_UINT,
        Z16_UNORM and Z32_UNORM store it; without one the depth test passes
        and nothing is written (spec 4.1.6).
    stencil_bits : {8, 0}
        Without a stencil buffer the stencil test passes (spec 4.1.5).
    accum_bits : {0, 16}
        The accumulation buffer's bits per channel (kept for glAccum).
    tile : int
        Tile size of the deferred frame (an even number of pixels).
    """

    def __init__(self, width: int, height: int, *, alpha_bits: int = 8,
                 depth_bits: int = DEPTH_BITS, stencil_bits: int = 8, accum_bits: int = 0,
                 tile: int = TILE_SIZE):
        from .scene import Scene

        self.width = int(width)
        self.height = int(height)
        tile = int(tile)
        if tile < 2 or tile % 2:
            raise ValueError(f"tile must be an even number of pixels >= 2, got {tile}")
        for name, value, allowed in (("alpha_bits", alpha_bits, (0, 8)),
                                     ("depth_bits", depth_bits, (0, 16, 24, 32)),
                                     ("stencil_bits", stencil_bits, (0, 8)),
                                     ("accum_bits", accum_bits, (0, 16))):
            if int(value) not in allowed:
                raise ValueError(f"Framebuffer: {name} must be one of {allowed}, got {value!r}")
        self.alpha_bits = int(alpha_bits)
        self.depth_bits = int(depth_bits)
        self.stencil_bits = int(stencil_bits)
        self.accum_bits = int(accum_bits)
        self.has_alpha = self.alpha_bits > 0
        self.has_depth = self.depth_bits > 0
        self.has_stencil = self.stencil_bits > 0
        #: The largest depth value: 1.0 in window coordinates.
        self.depth_max = (1 << self.depth_bits) - 1 if self.has_depth else DEPTH_MAX
        self.color = np.zeros((self.height, self.width, 4), np.uint8)
        if not self.has_alpha:
            self.color[..., 3] = 255
        self.depth = np.full((self.height, self.width), self.depth_max, np.uint32)
        self.stencil = np.zeros((self.height, self.width), np.uint8)
        # The accumulation buffer (spec 4.2.4): signed 16 bits per channel, as Mesa
        # keeps it (pipeline/accumulation.py); None without one.
        self.accum = (np.zeros((self.height, self.width, 4), np.int16) if self.accum_bits
                      else None)
        # softpipe keeps colour in float while drawing and rounds to 8 bits only
        # when it flushes: this shadow holds the float values, tile by tile.
        self.color_float = np.zeros((self.height, self.width, 4), np.float32)
        self.tile = tile
        self.tiles_x = -(-self.width // tile)
        self.tiles_y = -(-self.height // tile)
        self.shadow_valid = np.zeros(self.tiles_x * self.tiles_y, np.uint8)
        flags = (L.FB_HAS_ALPHA if self.has_alpha else 0) \
            | (L.FB_HAS_DEPTH if self.has_depth else 0) \
            | (L.FB_HAS_STENCIL if self.has_stencil else 0)
        self.config = np.array([self.width, self.height, tile, self.tiles_x, self.tiles_y, flags,
                                self.depth_bits if self.has_depth else DEPTH_BITS], np.int64)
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
        self.scene.execute(flush=True)
        self.shadow_valid[:] = 0

    def image(self) -> np.ndarray:
        """The colour buffer as an (h, w, 4) uint8 array, top row first."""
        self.flush()
        return self.color[::-1].copy()
