"""The varyings' column layout, and the fragment stream of the stage-level API.

The renderer shades fragments tile by tile in small batches
(kernels/tile.py); :class:`Fragments` is what the stage-level functions
(rasterize.py) return for a whole stream, in primitive order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


class VaryingLayout:
    """Column layout of the ``attrs`` varyings array (see docs/ARCHITECTURE.md).

    Colour 0:4, secondary colour 4:8, fog coordinate 8, then (s, t, r, q) for
    each active texture unit, in unit order, then with per-fragment lighting
    its 11 columns (:meth:`lighting`).
    """

    COLOR = slice(0, 4)
    SECONDARY = slice(4, 8)
    FOG = 8
    TEXCOORD0 = 9

    @staticmethod
    def texcoord(i: int) -> slice:
        """Columns of the i-th active texture coordinate set."""
        start = VaryingLayout.TEXCOORD0 + 4 * i
        return slice(start, start + 4)

    #: Columns of per-fragment lighting (kernels/layout.py S_LIGHT_COLUMN): eye
    #: position (x, y, z, 1), eye normal (3), current colour (4).
    LIGHTING_WIDTH = 11

    @staticmethod
    def width(n_texcoords: int, per_fragment_lighting: bool = False) -> int:
        """Number of columns for ``n_texcoords`` texture coordinate sets (and the
        lighting columns after them)."""
        return (VaryingLayout.TEXCOORD0 + 4 * n_texcoords
                + (VaryingLayout.LIGHTING_WIDTH if per_fragment_lighting else 0))

    @staticmethod
    def lighting(n_texcoords: int) -> int:
        """First lighting column after ``n_texcoords`` texture coordinate sets."""
        return VaryingLayout.TEXCOORD0 + 4 * n_texcoords


@dataclass
class Fragments:
    """Fragments produced by the rasterizer, in primitive order.

    Attributes
    ----------
    x, y : ndarray of int32, shape (n,)
        Window coordinates of the pixel (y up, row 0 at the bottom).
    z : ndarray of float64, shape (n,)
        Window depth in [0, 1].
    attrs : ndarray of float32, shape (n, k)
        Perspective-correct varyings, laid out as :class:`VaryingLayout`.
    derivs : ndarray of float32, shape (n, g, 6)
        For each texture coordinate group: d(s/q)/dx, d(t/q)/dx, d(r/q)/dx,
        d(s/q)/dy, d(t/q)/dy, d(r/q)/dy over the fragment's 2x2 quad.
    """

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    attrs: np.ndarray
    derivs: np.ndarray

    def __len__(self) -> int:
        return self.x.shape[0]

    @staticmethod
    def empty(k: int, g: int) -> "Fragments":
        """A stream with no fragments and ``k`` varyings, ``g`` derivative groups."""
        return Fragments(
            np.empty(0, np.int32),
            np.empty(0, np.int32),
            np.empty(0, np.float64),
            np.empty((0, k), np.float32),
            np.empty((0, g, 6), np.float32),
        )
