"""Rasterization of triangles, lines and points (spec 3.3-3.5).

texgl matches Mesa softpipe, its conformance oracle, rather than an idealised
reading of the spec; every convention below was read in Mesa's sources and
confirmed by rendering on softpipe (tests/pipeline/test_rasterize.py holds
coverage tables captured from it).

Coverage (softpipe ``sp_setup.c``; y-up window coordinates as texgl uses):

* **Triangles** cover the pixels whose centre (x+0.5, y+0.5) lies inside.
  A centre exactly on an edge belongs to the triangle when the edge is a
  *top* or *right* edge (softpipe walks spans in a y-down frame, taking rows
  with centre in [Ymin, Ymax) and columns with centre in (xl, xr]).  So a
  mesh has no cracks and no double hits.  Edge walking is float32, as in
  softpipe.
* **Width-1 lines** are not diamond-exit lines: softpipe truncates both
  endpoints to integer pixels (in its y-down frame) and runs Bresenham from
  the first, plotting ``max(|dx|, |dy|)`` pixels and never the last one, so
  a strip's final pixel is not drawn.  A line whose endpoints truncate to
  the same pixel draws nothing.
* **Wide lines** (width > 1) are drawn the way Mesa's draw module does
  (``draw_pipe_wide_line.c``): a rectangle of the (unrounded) width,
  stretched across the minor axis, moved half a pixel back along the major
  axis and nudged by 1/8 pixel, rasterized as two triangles.
* **Points** (non-smooth): size <= 1 covers the pixel holding the vertex
  (truncated, y-down); larger points cover ``int(size)`` x ``int(size)``
  pixels starting at ``int(x + 0.75 - size/2)`` and, in the y-down frame,
  ``int(Y + 0.25 - size/2)``.  Softpipe truncates the size rather than
  rounding it as spec 3.3 asks (deliberate deviation, matching Mesa).

Attributes: perspective-correct (spec 3.5.1, interpolating a/w and 1/w),
depth screen-linear.  Lines interpolate along their direction
(t = ((p - p0) . d) / |d|^2, as softpipe's line coefficients); points are
constant.  Texture-coordinate derivatives are differences of s/q, t/q, r/q
over the fragment's 2x2 quad (see ``kernels.raster.shade``); for points they
are zero.

Softpipe's y-down frame is relative to the framebuffer top, which fixes the
quad alignment in y and the float32 rounding.  The functions take it as
``fb_height``; when omitted, the top of ``bounds`` stands in for it (exact
unless a scissor box ends below the framebuffer top).

The renderer does this tile by tile (kernels/setup.py records each
primitive, kernels/tile.py covers and interpolates it per tile); the
functions here run the same kernels over a whole stream, for tests and
other stage-level use.
"""

from __future__ import annotations

import numpy as np

import numpy as np

from texgl.pipeline.fragments import Fragments
from texgl.pipeline.kernels import layout as L
from texgl.pipeline.kernels import setup as S
from texgl.pipeline.kernels.tile import N_LINKS, link_lines, link_points, stream_fragments


def _prep(win, attrs, flat_cols, deriv_groups, bounds, fb_height):
    win = np.ascontiguousarray(win, dtype=np.float64)
    attrs = np.ascontiguousarray(attrs, dtype=np.float32)
    if attrs.ndim != 2:
        attrs = attrs.reshape(win.shape[0], -1)
    flat = np.ascontiguousarray(flat_cols, dtype=np.bool_).reshape(-1)
    if flat.shape[0] != attrs.shape[1]:
        raise ValueError("flat_cols must have one entry per attrs column")
    groups = np.ascontiguousarray(deriv_groups, dtype=np.int64).reshape(-1)
    if groups.size and (groups.min() < 0 or groups.max() + 4 > attrs.shape[1]):
        raise ValueError("deriv_groups start columns out of range")
    x0, y0, x1, y1 = (int(b) for b in bounds)
    hs = int(fb_height) if fb_height is not None else y1
    return win, attrs, flat, groups, (x0, y0, x1, y1), hs


def _run(kernel, count, win, attrs, flat, groups, b, hs, *lead):
    """Set up ``count`` primitives with a kernels/setup.py kernel, then list their fragments."""
    k = attrs.shape[1]
    if count == 0 or b[2] <= b[0] or b[3] <= b[1]:
        return Fragments.empty(k, groups.shape[0])
    kinds = np.empty(count, np.int8)
    states = np.empty(count, np.int32)
    geoms = np.empty((count, 12), np.float64)
    infos = np.empty((count, L.N_INFO), np.int64)
    boxes = np.empty((count, 4), np.int32)
    planes = np.empty(count * 3 * (k + 2), np.float64)
    kind = lead[-1]
    n, _ = kernel(*lead[:-1], hs, 1 << 30, kind, 0, 0, 0, kinds, states, geoms, infos, boxes, planes)
    flat_mask = np.int64(sum(1 << c for c in np.flatnonzero(flat)))
    links = np.zeros(N_LINKS, np.int64)
    if kind == L.LINE:
        link_lines(links)
    elif kind == L.POINT:
        link_points(links)
    xs, ys, z, out, derivs = stream_fragments(kinds, geoms, infos, n, planes, k, flat_mask,
                                              groups, b[0], b[1], b[2], b[3], hs, links)
    return Fragments(xs, ys, z, out, derivs)


def rasterize_triangles(win, attrs, tris, flat_cols, deriv_groups, bounds,
                        *, fb_height=None) -> Fragments:
    """Rasterize filled triangles (spec 3.5.1) as Mesa softpipe does.

    Parameters
    ----------
    win : ndarray of float64, shape (n, 4)
        Window vertices (xw, yw, zw, 1/wc), y up, pixel centres at +0.5.
    attrs : ndarray of float32, shape (n, k)
        Per-vertex varyings (columns treated generically).
    tris : ndarray of int32, shape (m, 3)
        Vertex indices of each triangle, already culled and clipped.
    flat_cols : ndarray of bool, shape (k,)
        Columns taken from vertex 0 of each triangle instead of interpolated.
    deriv_groups : ndarray of int32, shape (g,)
        Start columns of (s, t, r, q) groups whose projected derivatives are
        wanted.
    bounds : tuple of int
        (x0, y0, x1, y1): emit only fragments with x0 <= x < x1, y0 <= y < y1.
    fb_height : int, optional
        Framebuffer height (softpipe's y-down origin); defaults to bounds[3].

    Returns
    -------
    Fragments
        In triangle order.  A centre on an edge belongs to the triangle when
        the edge is a top or right edge; triangles with a non-finite vertex
        coordinate are skipped.
    """
    win, attrs, flat, groups, b, hs = _prep(win, attrs, flat_cols, deriv_groups,
                                            bounds, fb_height)
    tris = np.ascontiguousarray(np.asarray(tris, dtype=np.int32).reshape(-1, 3))
    P = np.ascontiguousarray(win[tris][:, :, :2])
    return _run(S.setup_triangles, tris.shape[0], win, attrs, flat, groups, b, hs,
                P, tris, win, attrs, flat, L.TRIANGLE)


def _wide_line_quads(win, lines, width):
    """Mesa draw_pipe_wide_line.c: each line as two triangles.

    Mirrored into texgl's y-up frame (Mesa works y-down: its "-bias" on y is
    "+bias" here and its top-to-bottom test is y0 > y1 here).
    """
    half = 0.5 * np.float32(width)
    bias = 0.125  # half_pixel_center
    p0 = win[lines[:, 0], :2]
    p1 = win[lines[:, 1], :2]
    dx = np.abs(p0[:, 0] - p1[:, 0])
    dy = np.abs(p0[:, 1] - p1[:, 1])
    xmajor = dx > dy
    m = lines.shape[0]
    # corners: c0, c1 at the start, c2, c3 at the end
    c = np.empty((m, 4, 2), np.float64)
    c[:, 0] = p0
    c[:, 1] = p0
    c[:, 2] = p1
    c[:, 3] = p1
    # x-major: stretch in y; Mesa's y - hw - bias becomes y + hw + bias here.
    xm = xmajor
    c[xm, 0, 1] += half + bias
    c[xm, 1, 1] += -half + bias
    c[xm, 2, 1] += half + bias
    c[xm, 3, 1] += -half + bias
    shift = np.where(p0[:, 0] < p1[:, 0], -0.5, 0.5)
    c[xm, :, 0] += shift[xm, None]
    # y-major: stretch in x, shift half a pixel back along y.
    ym = ~xmajor
    c[ym, 0, 0] += -half + bias
    c[ym, 1, 0] += half + bias
    c[ym, 2, 0] += -half + bias
    c[ym, 3, 0] += half + bias
    yshift = np.where(p0[:, 1] > p1[:, 1], 0.5, -0.5)
    c[ym, :, 1] += yshift[ym, None]
    # triangles (c0, c2, c3) and (c0, c3, c1), interleaved to keep line order
    P = np.empty((2 * m, 3, 2), np.float64)
    P[0::2, 0] = c[:, 0]
    P[0::2, 1] = c[:, 2]
    P[0::2, 2] = c[:, 3]
    P[1::2, 0] = c[:, 0]
    P[1::2, 1] = c[:, 3]
    P[1::2, 2] = c[:, 1]
    a, e = lines[:, 0], lines[:, 1]
    pv = np.empty((2 * m, 3), np.int32)
    pv[0::2, 0] = a
    pv[0::2, 1] = e
    pv[0::2, 2] = e
    pv[1::2, 0] = a
    pv[1::2, 1] = e
    pv[1::2, 2] = a
    return P, pv


def rasterize_lines(win, attrs, lines, flat_cols, deriv_groups, width, bounds,
                    *, fb_height=None) -> Fragments:
    """Rasterize line segments (spec 3.4) as Mesa softpipe does.

    Parameters
    ----------
    win, attrs, flat_cols, deriv_groups, bounds, fb_height
        As for :func:`rasterize_triangles`.
    lines : ndarray of int32, shape (m, 2)
        Vertex indices of each segment (strips and loops already split).
    width : float
        Line width.  Width <= 1 uses softpipe's Bresenham walk (last pixel
        excluded); wider lines are Mesa draw-module rectangles.

    Returns
    -------
    Fragments
        In line order; attributes interpolated along the line.
    """
    win, attrs, flat, groups, b, hs = _prep(win, attrs, flat_cols, deriv_groups,
                                            bounds, fb_height)
    lines = np.ascontiguousarray(np.asarray(lines, dtype=np.int32).reshape(-1, 2))
    if float(width) > 1.0:
        P, pv = _wide_line_quads(win, lines, width)
        return _run(S.setup_triangles, P.shape[0], win, attrs, flat, groups, b, hs,
                    np.ascontiguousarray(P), pv, win, attrs, flat, L.TRIANGLE)
    return _run(S.setup_lines, lines.shape[0], win, attrs, flat, groups, b, hs,
                lines, win, attrs, flat, L.LINE)


def rasterize_points(win, attrs, points, deriv_groups, size, bounds,
                     *, fb_height=None) -> Fragments:
    """Rasterize non-smooth points (spec 3.3) as Mesa softpipe does.

    Parameters
    ----------
    win, attrs, deriv_groups, bounds, fb_height
        As for :func:`rasterize_triangles`.
    points : ndarray of int32, shape (m,)
        Vertex index of each point.
    size : float
        Point size (already clamped by the caller).  Softpipe truncates it
        to an integer number of pixels.

    Returns
    -------
    Fragments
        In point order; attributes are the vertex's, derivatives zero.
    """
    k = np.asarray(attrs).reshape(np.asarray(win).shape[0], -1).shape[1]
    win, attrs, flat, groups, b, hs = _prep(win, attrs, np.zeros(k, np.bool_),
                                            deriv_groups, bounds, fb_height)
    points = np.ascontiguousarray(np.asarray(points, dtype=np.int32).reshape(-1))
    pp = np.zeros(S.N_PP, np.float64)           # plain points of ``size`` (kernels/setup.py)
    pp[S.PP_SIZE] = float(size)
    pp[S.PP_DIST_COL] = -1
    return _run(S.setup_points, points.shape[0], win, attrs, flat, groups, b, hs,
                points, win, attrs, pp, L.POINT)
