"""Primitive set-up (spec 3.3-3.5): what the tile kernel needs of each primitive.

For every primitive the front end draws, these kernels append to the
deferred frame's arrays (texgl/pipeline/scene.py):

* its walk parameters (``geom``: softpipe's edge set-up for a triangle, the
  integer end points of a width-1 line, the rectangle of a point; see
  kernels/raster.py);
* its attribute planes c0 + c1 x + c2 y (float64, ``k + 2`` of them: 1/w,
  window depth, then each varying times 1/w; spec 3.5.1 eq. 3.7, softpipe's
  tri_persp_coeff).  A *flat* column (constant over the primitive: flat
  shading, spec 2.14.7) stores its value in c0 instead, taken from the
  primitive's first vertex;
* a pixel bounding box for binning (x0, y0, x1, y1, y up, exclusive).

Primitives with a non-finite window coordinate, or that cover nothing,
are dropped here.  The barycentric planes are the float64 computation texgl
has always used (softpipe uses float32 coefficients; the difference is far
below 8-bit colour precision).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .link import INTERNAL

from .raster import line_setup, point_setup, tri_setup


@njit(cache=True, inline="always")
def _finite_rows(win, a, b, c):
    for v in (a, b, c):
        for j in range(4):
            if not np.isfinite(win[v, j]):
                return False
    return True


@njit(cache=True, error_model="numpy", **INTERNAL)
def _planes(win, attrs, v0, v1, v2, c00, c01, c02, c10, c11, c12, flat, planes, o):
    """Write the k + 2 planes of a primitive with vertices v0, v1, v2 at ``planes[o:]``."""
    k = attrs.shape[1]
    q0 = win[v0, 3]
    q1 = win[v1, 3]
    q2 = win[v2, 3]
    for j in range(k + 2):
        if j == 0:
            f0, f1, f2 = q0, q1, q2
        elif j == 1:
            f0, f1, f2 = win[v0, 2], win[v1, 2], win[v2, 2]
        else:
            c = j - 2
            if flat[c]:
                planes[o + 3 * j] = attrs[v0, c]
                planes[o + 3 * j + 1] = 0.0
                planes[o + 3 * j + 2] = 0.0
                continue
            f0 = q0 * attrs[v0, c]
            f1 = q1 * attrs[v1, c]
            f2 = q2 * attrs[v2, c]
        d1 = f1 - f0
        d2 = f2 - f0
        planes[o + 3 * j] = d1 * c00 + d2 * c10 + f0
        planes[o + 3 * j + 1] = d1 * c01 + d2 * c11
        planes[o + 3 * j + 2] = d1 * c02 + d2 * c12


@njit(cache=True, error_model="numpy", **INTERNAL)
def _clip_box(x0, y0, x1, y1, width, height, box, n):
    """Pixel bounding box, widened by one pixel (coverage rounds) and clipped."""
    bx0 = max(np.floor(x0) - 1.0, 0.0)
    by0 = max(np.floor(y0) - 1.0, 0.0)
    bx1 = min(np.ceil(x1) + 2.0, np.float64(width))
    by1 = min(np.ceil(y1) + 2.0, np.float64(height))
    box[n, 0] = np.int32(bx0)
    box[n, 1] = np.int32(by0)
    box[n, 2] = np.int32(max(bx1, bx0))
    box[n, 3] = np.int32(max(by1, by0))
    return box[n, 2] > box[n, 0] and box[n, 3] > box[n, 1]


@njit(cache=True, error_model="numpy")
def setup_triangles(P, pv, win, attrs, flat, hs, width, kind_code, state, start, pstart,
                    kinds, states, geoms, infos, boxes, planes):
    """Append the triangles with window corners ``P`` (m, 3, 2) and attribute
    vertices ``pv`` (m, 3) to the scene arrays from primitive ``start`` and
    plane word ``pstart``.  Returns (primitives, plane words) written.

    The barycentric planes (l1, l2) follow texgl's float64 set-up (the
    order of operations below is part of the results); a triangle whose
    planes are not finite takes vertex 0's values (softpipe may still draw
    a triangle this set-up finds degenerate).
    """
    k = attrs.shape[1]
    stride = 3 * (k + 2)
    n = start
    o = pstart
    for i in range(P.shape[0]):
        a = pv[i, 0]
        b = pv[i, 1]
        c = pv[i, 2]
        if not _finite_rows(win, a, b, c):
            continue
        if not tri_setup(P[i, 0, 0], P[i, 0, 1], P[i, 1, 0], P[i, 1, 1], P[i, 2, 0],
                         P[i, 2, 1], hs, geoms[n]):
            continue
        x0 = P[i, 0, 0]
        y0 = P[i, 0, 1]
        if not _clip_box(min(x0, min(P[i, 1, 0], P[i, 2, 0])), min(y0, min(P[i, 1, 1], P[i, 2, 1])),
                         max(x0, max(P[i, 1, 0], P[i, 2, 0])), max(y0, max(P[i, 1, 1], P[i, 2, 1])),
                         width, hs, boxes, n):
            continue
        e1x = P[i, 1, 0] - x0
        e1y = P[i, 1, 1] - y0
        e2x = P[i, 2, 0] - x0
        e2y = P[i, 2, 1] - y0
        inv = 1.0 / (e1x * e2y - e2x * e1y)
        c01 = e2y * inv
        c02 = -e2x * inv
        c11 = -e1y * inv
        c12 = e1x * inv
        c00 = -(c01 * x0 + c02 * y0)
        c10 = -(c11 * x0 + c12 * y0)
        if not (np.isfinite(c00) and np.isfinite(c01) and np.isfinite(c02)
                and np.isfinite(c10) and np.isfinite(c11) and np.isfinite(c12)):
            c00 = c01 = c02 = c10 = c11 = c12 = 0.0
        _planes(win, attrs, a, b, c, c00, c01, c02, c10, c11, c12, flat, planes, o)
        kinds[n] = kind_code
        states[n] = state
        infos[n, 0] = o
        infos[n, 1] = 0
        infos[n, 2] = 0
        n += 1
        o += stride
    return n - start, o - pstart


@njit(cache=True, error_model="numpy")
def setup_lines(lines, win, attrs, flat, hs, width, kind_code, state, start, pstart,
                kinds, states, geoms, infos, boxes, planes):
    """Append width-1 lines (vertex pairs ``lines`` (m, 2)); attributes are
    interpolated along the line, t = ((p - p0) . d) / |d|^2 (softpipe's line
    coefficients).  Returns (primitives, plane words) written."""
    k = attrs.shape[1]
    stride = 3 * (k + 2)
    n = start
    o = pstart
    for i in range(lines.shape[0]):
        a = lines[i, 0]
        e = lines[i, 1]
        if not line_setup(win[a, 0], win[a, 1], win[a, 2], win[a, 3], win[e, 0], win[e, 1],
                          win[e, 2], win[e, 3], hs, geoms[n]):
            continue
        xa = win[a, 0]
        ya = win[a, 1]
        if not _clip_box(min(xa, win[e, 0]), min(ya, win[e, 1]), max(xa, win[e, 0]),
                         max(ya, win[e, 1]), width, hs, boxes, n):
            continue
        dx = win[e, 0] - xa
        dy = win[e, 1] - ya
        inv = 1.0 / (dx * dx + dy * dy)
        c01 = dx * inv
        c02 = dy * inv
        c00 = -(c01 * xa + c02 * ya)
        if not (np.isfinite(c00) and np.isfinite(c01) and np.isfinite(c02)):
            c00 = c01 = c02 = 0.0
        _planes(win, attrs, a, e, e, c00, c01, c02, 0.0, 0.0, 0.0, flat, planes, o)
        kinds[n] = kind_code
        states[n] = state
        infos[n, 0] = o
        infos[n, 1] = 0
        infos[n, 2] = 0
        n += 1
        o += stride
    return n - start, o - pstart


# Point parameters (float64 array, pipeline/draw.py point_params): the size, then
# GL 1.4's attenuation, clamp and fade, then the sprite (ARB_point_sprite).
PP_SIZE = 0
PP_ATTEN = 1          # a, b, c: size / sqrt(a + b d + c d^2), d = |z_eye|
PP_MIN = 4
PP_MAX = 5
PP_FADE = 6           # GL_POINT_FADE_THRESHOLD_SIZE
PP_DIST_COL = 7       # varying column of d, or -1 (no attenuation)
PP_SPRITE = 8         # 1: points are GL_POINT_SPRITE quads
PP_LOWER_LEFT = 9     # 1: GL_POINT_SPRITE_COORD_ORIGIN is GL_LOWER_LEFT
PP_NREPLACE = 10      # how many texture units have COORD_REPLACE, then their columns
PP_COLUMNS = 11
N_PP = PP_COLUMNS + 8


@njit(cache=True, inline="always")
def point_size(pp, attrs, v):
    """The point's size (spec 3.3, GL 1.4): attenuated by the eye distance and
    clamped as Mesa's fixed-function vertex program does (float32: a + d (b + d c),
    its reciprocal square root times the size, then max(min), min(max))."""
    size = np.float32(pp[PP_SIZE])
    col = np.int64(pp[PP_DIST_COL])
    if col < 0:
        return size
    d = attrs[v, col]
    f = np.float32(pp[PP_ATTEN]) + d * (np.float32(pp[PP_ATTEN + 1]) + d * np.float32(pp[PP_ATTEN + 2]))
    s = size * (np.float32(1.0) / np.sqrt(f))
    s = max(s, np.float32(pp[PP_MIN]))
    return min(s, np.float32(pp[PP_MAX]))


@njit(cache=True, error_model="numpy")
def setup_sprites(points, win, attrs, flat, pp, hs, width, kind_code, state, start, pstart,
                  kinds, states, geoms, infos, boxes, planes):
    """Append GL_POINT_SPRITE points as softpipe draws them: draw's wide-point stage
    makes each a square of the point's size about (x + 1/8, y + 1/8) (its
    half-pixel-centre bias, in texgl's y-up frame) as two triangles, and gives
    the COORD_REPLACE units (s, t, 0, 1) running 0 to 1 across it, t from the
    top (GL_UPPER_LEFT) or the bottom (GL_LOWER_LEFT).  Returns (primitives,
    plane words) written."""
    n = 0
    w = 0
    P = np.empty((2, 3, 2), np.float64)
    pv = np.empty((2, 3), np.int32)
    nrep = np.int64(pp[PP_NREPLACE])
    lower = pp[PP_LOWER_LEFT] != 0
    for i in range(points.shape[0]):
        v = points[i]
        size = np.float64(point_size(pp, attrs, v))
        h = 0.5 * size
        x0 = win[v, 0] - h + 0.125
        x1 = win[v, 0] + h + 0.125
        y0 = win[v, 1] - h + 0.125
        y1 = win[v, 1] + h + 0.125
        # v0 top-left, v2 top-right, v3 bottom-right; then v0, v3, v1 bottom-left.
        P[0, 0, 0], P[0, 0, 1] = x0, y1
        P[0, 1, 0], P[0, 1, 1] = x1, y1
        P[0, 2, 0], P[0, 2, 1] = x1, y0
        P[1, 0, 0], P[1, 0, 1] = x0, y1
        P[1, 1, 0], P[1, 1, 1] = x1, y0
        P[1, 2, 0], P[1, 2, 1] = x0, y0
        for t in range(2):
            for j in range(3):
                pv[t, j] = v
        a, b = setup_triangles(P, pv, win, attrs, flat, hs, width, kind_code, state,
                               start + n, pstart + w, kinds, states, geoms, infos, boxes, planes)
        iw = win[v, 3]
        inv = iw / size
        for t in range(a):
            o = infos[start + n + t, 0]
            for r in range(nrep):
                c0 = np.int64(pp[PP_COLUMNS + r])
                # s = (x - x0) / size; t = (y1 - y) / size, or (y - y0) / size.
                _sprite_plane(planes, o, flat, c0, -x0 * inv, inv, 0.0, iw)
                if lower:
                    _sprite_plane(planes, o, flat, c0 + 1, -y0 * inv, 0.0, inv, iw)
                else:
                    _sprite_plane(planes, o, flat, c0 + 1, y1 * inv, 0.0, -inv, iw)
                _sprite_plane(planes, o, flat, c0 + 2, 0.0, 0.0, 0.0, iw)
                _sprite_plane(planes, o, flat, c0 + 3, iw, 0.0, 0.0, iw)
        n += a
        w += b
    return n, w


@njit(cache=True, inline="always")
def _sprite_plane(planes, o, flat, c, c0, c1, c2, iw):
    """Column c's plane value x 1/w = c0 + c1 x + c2 y (a flat column keeps its value)."""
    j = o + 3 * (2 + c)
    if flat[c]:
        planes[j] = c0 / iw
        planes[j + 1] = 0.0
        planes[j + 2] = 0.0
    else:
        planes[j] = c0
        planes[j + 1] = c1
        planes[j + 2] = c2


@njit(cache=True, error_model="numpy")
def setup_points(points, win, attrs, pp, hs, width, kind_code, state, start, pstart,
                 kinds, states, geoms, infos, boxes, planes):
    """Append points (vertex numbers ``points`` (m,)) with the point parameters
    ``pp`` (PP_*); their planes are constant (c1 = c2 = 0).  Returns
    (primitives, plane words) written."""
    k = attrs.shape[1]
    stride = 3 * (k + 2)
    noflat = np.zeros(k, np.bool_)
    n = start
    o = pstart
    for i in range(points.shape[0]):
        v = points[i]
        size = point_size(pp, attrs, v)
        if not point_setup(win[v, 0], win[v, 1], win[v, 2], win[v, 3], size, hs, geoms[n]):
            continue
        g = geoms[n]
        # geom holds softpipe's rows (y down): turn them into a y-up box.
        boxes[n, 0] = np.int32(max(g[0], 0.0))
        boxes[n, 2] = np.int32(min(max(g[2], 0.0), np.float64(width)))
        boxes[n, 1] = np.int32(min(max(hs - g[3], 0.0), np.float64(hs)))
        boxes[n, 3] = np.int32(min(max(hs - g[1], 0.0), np.float64(hs)))
        if boxes[n, 2] <= boxes[n, 0] or boxes[n, 3] <= boxes[n, 1]:
            continue
        _planes(win, attrs, v, v, v, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, noflat, planes, o)
        kinds[n] = kind_code
        states[n] = state
        infos[n, 0] = o
        infos[n, 1] = 0
        infos[n, 2] = 0
        n += 1
        o += stride
    return n - start, o - pstart
