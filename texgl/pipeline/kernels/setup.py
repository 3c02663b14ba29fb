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

from .layout import AA_WORDS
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
                    kinds, states, geoms, infos, boxes, planes, extra=0):
    """Append the triangles with window corners ``P`` (m, 3, 2) and attribute
    vertices ``pv`` (m, 3) to the scene arrays from primitive ``start`` and
    plane word ``pstart``.  Returns (primitives, plane words) written.
    ``extra`` words are left after each triangle's planes (the antialiasing
    planes of :func:`setup_smooth_points` and :func:`setup_smooth_lines`).

    The barycentric planes (l1, l2) follow texgl's float64 set-up (the
    order of operations below is part of the results); a triangle whose
    planes are not finite takes vertex 0's values (softpipe may still draw
    a triangle this set-up finds degenerate).
    """
    k = attrs.shape[1]
    stride = 3 * (k + 2) + extra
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
# Antialiasing of this draw's points or lines (GL_POINT_SMOOTH / GL_LINE_SMOOTH):
# layout.SMOOTH_POINTS or SMOOTH_LINES, else 0; then the line width the way
# softpipe clamps it for smooth lines.
PP_SMOOTH = PP_COLUMNS + 8
N_PP = PP_SMOOTH + 1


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


@njit(cache=True, inline="always")
def _square(P, pv, v, x0, y0, x1, y1):
    """The square [x0, x1] x [y0, y1] of vertex v as two triangles, as Mesa splits
    a point's quad: v0 top-left, v2 top-right, v3 bottom-right; then v0, v3, v1
    bottom-left."""
    P[0, 0, 0], P[0, 0, 1] = x0, y1
    P[0, 1, 0], P[0, 1, 1] = x1, y1
    P[0, 2, 0], P[0, 2, 1] = x1, y0
    P[1, 0, 0], P[1, 0, 1] = x0, y1
    P[1, 1, 0], P[1, 1, 1] = x1, y0
    P[1, 2, 0], P[1, 2, 1] = x0, y0
    for t in range(2):
        for j in range(3):
            pv[t, j] = v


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
        _square(P, pv, v, x0, y0, x1, y1)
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


# --- antialiased points and lines (softpipe: draw_pipe_aapoint.c, draw_pipe_aaline.c) ----
#
# Each becomes a quad of two triangles followed by AA_WORDS words: two planes
# of value x 1/w, like the attribute planes (Mesa 22's NIR lowering adds the
# coordinates as a perspective-interpolated varying), and three constants.  The
# tile kernel turns them into a coverage that multiplies the fragment's alpha
# (kernels/tile.py _smooth_coverage).

@njit(cache=True, inline="always")
def _aa_words(planes, o, s0, s1, s2, t0, t1, t2, k0, k1, k2):
    planes[o] = s0
    planes[o + 1] = s1
    planes[o + 2] = s2
    planes[o + 3] = t0
    planes[o + 4] = t1
    planes[o + 5] = t2
    planes[o + 6] = k0
    planes[o + 7] = k1
    planes[o + 8] = k2


@njit(cache=True, inline="always")
def _aa_plane(T, q0, q1, q2, f0, f1, f2, planes, o):
    """The plane of (value x 1/w) over triangle T (3, 2) with corner values
    f0..f2 and corner 1/w q0..q2, as _planes makes an attribute's."""
    x0 = T[0, 0]
    y0 = T[0, 1]
    e1x = T[1, 0] - x0
    e1y = T[1, 1] - y0
    e2x = T[2, 0] - x0
    e2y = T[2, 1] - y0
    inv = 1.0 / (e1x * e2y - e2x * e1y)
    c01 = e2y * inv
    c02 = -e2x * inv
    c11 = -e1y * inv
    c12 = e1x * inv
    c00 = -(c01 * x0 + c02 * y0)
    c10 = -(c11 * x0 + c12 * y0)
    g0 = q0 * f0
    d1 = q1 * f1 - g0
    d2 = q2 * f2 - g0
    planes[o] = d1 * c00 + d2 * c10 + g0
    planes[o + 1] = d1 * c01 + d2 * c11
    planes[o + 2] = d1 * c02 + d2 * c12


@njit(cache=True, error_model="numpy")
def setup_smooth_points(points, win, attrs, flat, pp, hs, width, kind_code, state, start,
                        pstart, kinds, states, geoms, infos, boxes, planes):
    """Append GL_POINT_SMOOTH points as draw's aapoint stage makes them: a square
    of half-size r about the point (r = 1 for a size of at most 2, else half the
    size; half the attenuated size when the size is per vertex) as two
    triangles, with (s, t) = (x - x0, y - y0) / r and k = (1 - 1/r)^2 (float32)
    in the AA planes.  Returns (primitives, plane words) written."""
    k = attrs.shape[1]
    stride = 3 * (k + 2) + AA_WORDS
    n = 0
    w = 0
    P = np.empty((2, 3, 2), np.float64)
    pv = np.empty((2, 3), np.int32)
    per_vertex = pp[PP_DIST_COL] >= 0
    for i in range(points.shape[0]):
        v = points[i]
        if per_vertex:
            r = np.float32(0.5) * point_size(pp, attrs, v)
        elif pp[PP_SIZE] <= 2.0:
            r = np.float32(1.0)
        else:
            r = np.float32(0.5) * np.float32(pp[PP_SIZE])
        kk = np.float32(1.0) / r
        kk = np.float32(1.0) - np.float32(2.0) * kk + kk * kk
        xc = win[v, 0]
        yc = win[v, 1]
        rr = np.float64(r)
        x0, x1, y0, y1 = xc - rr, xc + rr, yc - rr, yc + rr
        _square(P, pv, v, x0, y0, x1, y1)
        a, b = setup_triangles(P, pv, win, attrs, flat, hs, width, kind_code, state,
                               start + n, pstart + w, kinds, states, geoms, infos, boxes,
                               planes, AA_WORDS)
        q = win[v, 3] / rr
        for t in range(a):
            o = infos[start + n + t, 0] + 3 * (k + 2)
            _aa_words(planes, o, -xc * q, q, 0.0, -yc * q, 0.0, q, np.float64(kk), 0.0, 0.0)
        n += a
        w += b
    return n, w


@njit(cache=True, error_model="numpy")
def setup_smooth_lines(lines, win, attrs, flat, line_width, hs, width, kind_code, state, start,
                       pstart, kinds, states, geoms, infos, boxes, planes):
    """Append GL_LINE_SMOOTH lines as draw's aaline stage makes them: a rectangle
    half a pixel longer at each end and ``half_width`` to each side (1 for a
    width of at most 1, else half the width plus 0.5), as two triangles whose
    attributes run between the end points.  The AA planes hold the signed
    distances across (s) and along (u) from the midpoint, then half_width and
    half_length = |d| / 2 + 0.5 (float32, as Mesa).  A line of length 0 draws
    nothing (Mesa's direction is then NaN).  Returns (primitives, plane words)
    written."""
    k = attrs.shape[1]
    n = 0
    w = 0
    P = np.empty((2, 3, 2), np.float64)
    pv = np.empty((2, 3), np.int32)
    if line_width <= 1.0:
        hw = np.float32(1.0)
    else:
        hw = np.float32(0.5) * np.float32(line_width) + np.float32(0.5)
    for i in range(lines.shape[0]):
        a = lines[i, 0]
        e = lines[i, 1]
        ax = np.float32(win[a, 0])
        ay = np.float32(win[a, 1])
        dx = np.float32(win[e, 0]) - ax
        dy = np.float32(win[e, 1]) - ay
        length = np.sqrt(dx * dx + dy * dy)
        if not (length > 0.0 and np.isfinite(length)):
            continue
        ca = dx / length
        sa = dy / length
        hl = np.float32(0.5) * length + np.float32(0.5)
        # Corners: end point -/+ 0.5 along d, +/- half_width across (-sa, ca).
        lx = np.float64(np.float32(0.5) * ca)
        ly = np.float64(np.float32(0.5) * sa)
        wx = np.float64(-hw * sa)
        wy = np.float64(hw * ca)
        x0, y0 = win[a, 0], win[a, 1]
        x1, y1 = win[e, 0], win[e, 1]
        # v0, v1 at the first end, v2, v3 at the second (v0, v2 on the +(-sa, ca)
        # side).  The diagonal is v0-v3: it matters, the AA coordinates being
        # interpolated with 1/w (Mesa's y-down v1-v2 diagonal, seen y-up; measured
        # on softpipe in perspective).  Listed from a first-end corner so flat
        # columns take the first vertex, as setup_lines does.
        v0x, v0y = x0 - lx + wx, y0 - ly + wy
        v1x, v1y = x0 - lx - wx, y0 - ly - wy
        v2x, v2y = x1 + lx + wx, y1 + ly + wy
        v3x, v3y = x1 + lx - wx, y1 + ly - wy
        P[0, 0, 0], P[0, 0, 1] = v0x, v0y
        P[0, 1, 0], P[0, 1, 1] = v3x, v3y
        P[0, 2, 0], P[0, 2, 1] = v1x, v1y
        P[1, 0, 0], P[1, 0, 1] = v0x, v0y
        P[1, 1, 0], P[1, 1, 1] = v3x, v3y
        P[1, 2, 0], P[1, 2, 1] = v2x, v2y
        pv[0, 0], pv[0, 1], pv[0, 2] = a, e, a
        pv[1, 0], pv[1, 1], pv[1, 2] = a, e, e
        # The corners' (s, u): (-hw, -hl) at v0, (hw, -hl) at v1, (-hw, hl) at v2,
        # (hw, hl) at v3, interpolated with the end points' 1/w.  One triangle at a
        # time: either may be dropped (off the window, degenerate).
        fhw = np.float64(hw)
        fhl = np.float64(hl)
        for t in range(2):
            got, words = setup_triangles(P[t:t + 1], pv[t:t + 1], win, attrs, flat, hs, width,
                                         kind_code, state, start + n, pstart + w, kinds,
                                         states, geoms, infos, boxes, planes, AA_WORDS)
            if got == 0:
                continue
            o = infos[start + n, 0] + 3 * (k + 2)
            if t == 0:        # (v0, v3, v1)
                _aa_plane(P[0], win[a, 3], win[e, 3], win[a, 3], -fhw, fhw, fhw, planes, o)
                _aa_plane(P[0], win[a, 3], win[e, 3], win[a, 3], -fhl, fhl, -fhl, planes, o + 3)
            else:             # (v0, v3, v2)
                _aa_plane(P[1], win[a, 3], win[e, 3], win[e, 3], -fhw, fhw, -fhw, planes, o)
                _aa_plane(P[1], win[a, 3], win[e, 3], win[e, 3], -fhl, fhl, fhl, planes, o + 3)
            planes[o + 6] = fhw
            planes[o + 7] = fhl
            planes[o + 8] = 0.0
            n += got
            w += words
    return n, w
