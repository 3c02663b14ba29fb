"""Selection and feedback (spec 5.2, 5.3): primitives reported instead of rasterized.

In GL_SELECT and GL_FEEDBACK render modes a draw runs the front end (transform,
lighting, texgen, clipping, culling, polygon mode; kernels/frontend.process)
and stops before rasterization.  :func:`window_primitives` gives what
survives, in drawing order, with its window coordinates (x, y, z, 1/w_clip)
and varyings.  Selection takes the depth range of each surviving primitive
(:func:`depth_range`); feedback writes tokens (:func:`feedback_tokens`), as
Mesa's state tracker does it (st_cb_feedback.c): a triangle as
GL_POLYGON_TOKEN 3 and its vertices, a line as GL_LINE_TOKEN (or
GL_LINE_RESET_TOKEN for the first segment of a glBegin of GL_LINE_STRIP /
GL_LINE_LOOP and every GL_LINES segment), a point as GL_POINT_TOKEN.  A vertex
is x, y, z (w = w_clip for 4D), the colour, and unit 0's (s, t, r, q).
"""

from __future__ import annotations

import numpy as np

from . import draw as D
from .fragments import VaryingLayout
from .kernels import frontend as FE
from .kernels.primitives import P_LINES, RUN_FILL, RUN_LINES

# Feedback tokens (spec table 5.3), as GL numbers them.
POINT_TOKEN = 0x0701
LINE_TOKEN = 0x0702
LINE_RESET_TOKEN = 0x0707
POLYGON_TOKEN = 0x0703
BITMAP_TOKEN = 0x0704
DRAW_PIXEL_TOKEN = 0x0705
COPY_PIXEL_TOKEN = 0x0706
PASS_THROUGH_TOKEN = 0x0700

#: Values per vertex of each feedback type: (position components, colour, texture).
VERTEX_LAYOUT = {"2d": (2, False, False), "3d": (3, False, False),
                 "3d_color": (3, True, False), "3d_color_texture": (3, True, True),
                 "4d_color_texture": (4, True, True)}


def window_primitives(kind: int, modes, starts, positions, records, params,
                      edges=D.NO_EDGE_FLAGS):
    """The primitives of one batch that survive clipping and culling.

    Returns ``(win, attrs, prims)``: the window vertices float64 (n, 4) (x, y,
    z, 1/w_clip), their varyings, and ``prims`` a list of ``(kind, vertices,
    reset)`` in drawing order, kind 0 point, 1 line, 2 triangle, ``reset``
    whether a line starts its glBegin's stipple.
    """
    with np.errstate(all="ignore"):
        win, attrs, tris, lines, points, runs = FE.process(
            kind, modes, starts, positions, records, *D.front_end_constants(params),
            D._links(kind, params), edges)
    first = _strip_starts(modes, starts) if kind == 1 else None
    prims = []
    for r in range(runs.shape[0]):
        rk, s0, cnt = (int(v) for v in runs[r])
        for i in range(s0, s0 + cnt):
            if rk == RUN_FILL:
                prims.append((2, tuple(int(v) for v in tris[i]), False))
            elif rk == RUN_LINES:
                v0, v1 = int(lines[i, 0]), int(lines[i, 1])
                reset = kind != 1 or first is None or v0 in first
                prims.append((1, (v0, v1), reset))
            else:
                prims.append((0, (int(points[i]),), False))
    return win, attrs, prims


def _strip_starts(modes, starts) -> set:
    """Vertices that begin a stipple run: every segment start of GL_LINES, the
    first vertex of a strip or loop."""
    out = set()
    for i, mode in enumerate(modes):
        a, b = int(starts[i]), int(starts[i + 1])
        out.update(range(a, b, 2) if int(mode) == P_LINES else (a,))
    return out


def depth_range(win, prims):
    """(min z, max z) of the primitives' window vertices, or None when there are none."""
    if not prims:
        return None
    idx = np.fromiter((v for _, vs, _ in prims for v in vs), np.int64)
    z = np.clip(win[idx, 2], 0.0, 1.0)
    return float(z.min()), float(z.max())


def feedback_vertex(win_row, attr_row, vtype: str, tex0) -> list:
    """One vertex's feedback values for ``vtype`` (:data:`VERTEX_LAYOUT`); ``tex0`` is
    the active-unit index of texture unit 0's coordinates, or None (then 0, 0, 0, 1)."""
    npos, color, texture = VERTEX_LAYOUT[vtype]
    out = [float(win_row[0]), float(win_row[1])]
    if npos >= 3:
        out.append(float(win_row[2]))
    if npos == 4:
        out.append(float(1.0 / win_row[3]) if win_row[3] != 0 else 0.0)
    if color:
        out.extend(float(c) for c in attr_row[VaryingLayout.COLOR])
    if texture:
        if tex0 is not None:
            out.extend(float(c) for c in attr_row[VaryingLayout.texcoord(tex0)])
        else:
            out.extend((0.0, 0.0, 0.0, 1.0))
    return out


def unit0_column(params):
    """The active-unit index of texture unit 0 in the draw's varyings, or None."""
    for i, u in enumerate(params.units):
        if u.unit == 0:
            return i
    return None


def feedback_tokens(win, attrs, prims, vtype: str, tex0) -> list:
    """The feedback values of the primitives (module notes)."""
    out = []
    for kind, verts, reset in prims:
        if kind == 2:
            out += [POLYGON_TOKEN, 3]
        elif kind == 1:
            out.append(LINE_RESET_TOKEN if reset else LINE_TOKEN)
        else:
            out.append(POINT_TOKEN)
        for v in verts:
            out += feedback_vertex(win[v], attrs[v], vtype, tex0)
    return out
