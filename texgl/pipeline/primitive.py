"""Primitive assembly (spec 2.6.1): glBegin modes -> triangles, lines, points.

The decomposition follows Mesa's draw module (draw_decompose_tmp.h, GL's
last-vertex convention), because the choice of diagonal changes how colours
interpolate across a quad.  In every triangle and line emitted here the
*last* index is the primitive's provoking vertex (spec table 2.2: the last
vertex, except the first vertex for polygons, which Mesa emits last).

Edge flags (for polygon mode LINE) mark which triangle edges are edges of the
original polygon; edge e runs from corner e to corner (e + 1) % 3.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .kernels import primitives as K
from .modes import Primitive


@dataclass
class Assembly:
    """Index arrays of one batch; exactly one of the three is non-empty."""

    triangles: np.ndarray    # int32 (m, 3)
    edge_flags: np.ndarray   # bool (m, 3)
    lines: np.ndarray        # int32 (m, 2)
    points: np.ndarray       # int32 (m,)


def assemble(mode: Primitive, n: int) -> Assembly:
    """Decompose ``n`` vertices drawn with ``mode`` (incomplete primitives dropped).

    The front end's own assembly (kernels/primitives.py), run on its own.
    """
    mode = Primitive(mode)
    modes = np.array([int(mode)], np.int64)
    starts = np.array([0, int(n)], np.int64)
    tris = np.empty((0, 3), np.int32)
    flags = np.empty((0, 3), bool)
    lines = np.empty((0, 2), np.int32)
    points = np.empty(0, np.int32)
    if mode == Primitive.POINTS:
        points = np.arange(n, dtype=np.int32)
    elif mode in (Primitive.LINES, Primitive.LINE_LOOP, Primitive.LINE_STRIP):
        lines = K.assemble_lines(modes, starts).astype(np.int32)
    else:
        t, flags = K.assemble_triangles(modes, starts, np.zeros(0, np.bool_))
        tris = t.astype(np.int32)
    return Assembly(tris, flags, lines, points)
