"""Numba kernels for rasterization (spec 3.3-3.5), modelled on Mesa softpipe.

Coverage is decided the way softpipe decides it (sp_setup.c), in softpipe's
own frame: gallium renders a window-system framebuffer with y running *down*,
``Y = fb_height - y``, and does its edge walking in float32.  The kernels
therefore take the framebuffer height ``hs`` and mirror each primitive into
that frame before walking it, so ties (centres exactly on an edge) and
float32 rounding fall the same way as on softpipe.

Each primitive kind has a *set-up* function, run once when the primitive is
drawn (kernels/setup.py stores its result, ``geom`` float64 (12,), in the
deferred frame), and a *cover* function, run once per (primitive, tile) by
the tile kernel: it walks only the rows and columns inside a rectangle.
Splitting the walk there changes nothing: a primitive covers the same
pixels whatever the tiles.

Attributes are evaluated afterwards, for every fragment independently, from
per-primitive barycentric planes (kernels/setup.py, kernels/tile.py).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .link import INTERNAL

_F0 = np.float32(0.0)
_F1 = np.float32(1.0)
_HALF = np.float32(0.5)

# Coordinates beyond this many pixels have no sub-pixel precision in float32;
# such primitives are skipped rather than walked (clipping keeps real ones far
# inside this range).
_COORD_LIMIT = 16777216.0


# --------------------------------------------------------------------------
# Triangles (sp_setup.c: setup_sort_vertices, setup_tri_edges, subtriangle)
# --------------------------------------------------------------------------


@njit(cache=True, inline="always", error_model="numpy")
def _trunc_clamped(v, lo, hi):
    """C's (int) truncation of float ``v``, after clamping to [lo-1, hi+1]."""
    fv = np.float64(v)
    if fv < lo - 1.0:
        fv = lo - 1.0
    elif fv > hi + 1.0:
        fv = hi + 1.0
    return np.int64(fv)  # truncates toward zero, like C


@njit(cache=True, error_model="numpy", **INTERNAL)
def _tri_edges(x0, y0, x1, y1, x2, y2, hs):
    """Softpipe's triangle edge set-up for one triangle.

    Inputs are texgl window coordinates (float64, y up).  Returns a tuple
    ``(ok, majleft, sy1, n1, sy2, n2, lsx1, ldx1, rsx1, rdx1, lsx2, ldx2,
    rsx2, rdx2)``: two sub-triangles, each ``n`` softpipe rows starting at
    softpipe row ``sy``, whose left/right span ends on row ``sy + j`` are
    ``(int)(sx + j * dxdy)`` in float32.
    """
    fhs = np.float64(hs)
    X0 = np.float32(x0)
    X1 = np.float32(x1)
    X2 = np.float32(x2)
    Y0 = np.float32(fhs - y0)
    Y1 = np.float32(fhs - y1)
    Y2 = np.float32(fhs - y2)
    # Sort bottom-to-top in softpipe's frame, with softpipe's tie order.
    if Y0 <= Y1:
        if Y1 <= Y2:
            xmin, ymin, xmid, ymid, xmax, ymax = X0, Y0, X1, Y1, X2, Y2
        elif Y2 <= Y0:
            xmin, ymin, xmid, ymid, xmax, ymax = X2, Y2, X0, Y0, X1, Y1
        else:
            xmin, ymin, xmid, ymid, xmax, ymax = X0, Y0, X2, Y2, X1, Y1
    else:
        if Y0 <= Y2:
            xmin, ymin, xmid, ymid, xmax, ymax = X1, Y1, X0, Y0, X2, Y2
        elif Y2 <= Y1:
            xmin, ymin, xmid, ymid, xmax, ymax = X2, Y2, X1, Y1, X0, Y0
        else:
            xmin, ymin, xmid, ymid, xmax, ymax = X1, Y1, X2, Y2, X0, Y0

    bot_dx = xmid - xmin
    bot_dy = ymid - ymin
    maj_dx = xmax - xmin
    maj_dy = ymax - ymin
    top_dx = xmax - xmid
    top_dy = ymax - ymid
    area = maj_dx * bot_dy - bot_dx * maj_dy
    ooa = _F1 / area
    if not np.isfinite(ooa):
        return (False, False, 0, 0, 0, 0, _F0, _F0, _F0, _F0, _F0, _F0, _F0, _F0)

    # half_pixel_center: sample points at pixel centres.
    vmin_x = xmin + _HALF
    vmid_x = xmid + _HALF
    vmin_y = ymin - _HALF
    vmid_y = ymid - _HALF
    vmax_y = ymax - _HALF

    maj_sy = np.float32(np.ceil(vmin_y))
    maj_dxdy = maj_dx / maj_dy if maj_dy != _F0 else _F0
    maj_sx = vmin_x + (maj_sy - vmin_y) * maj_dxdy

    top_sy = np.float32(np.ceil(vmid_y))
    top_lines = np.int64(np.ceil(vmax_y - top_sy))
    top_dxdy = top_dx / top_dy if top_dy != _F0 else _F0
    top_sx = vmid_x + (top_sy - vmid_y) * top_dxdy

    bot_sy = np.float32(np.ceil(vmin_y))
    bot_lines = np.int64(np.ceil(vmid_y - bot_sy))
    bot_dxdy = bot_dx / bot_dy if bot_dy != _F0 else _F0
    bot_sx = vmin_x + (bot_sy - vmin_y) * bot_dxdy

    majleft = ooa < _F0
    # After the lower half, softpipe advances emaj to restart it.
    maj_sx2 = maj_sx + np.float32(bot_lines) * maj_dxdy
    maj_sy2 = maj_sy + np.float32(bot_lines)
    sy1 = np.int64(bot_sy)
    if majleft:
        sy2 = np.int64(maj_sy2)
        return (True, majleft, sy1, bot_lines, sy2, top_lines,
                maj_sx, maj_dxdy, bot_sx, bot_dxdy,
                maj_sx2, maj_dxdy, top_sx, top_dxdy)
    sy2 = np.int64(top_sy)
    return (True, majleft, sy1, bot_lines, sy2, top_lines,
            bot_sx, bot_dxdy, maj_sx, maj_dxdy,
            top_sx, top_dxdy, maj_sx2, maj_dxdy)


@njit(cache=True, error_model="numpy")
def tri_setup(x0, y0, x1, y1, x2, y2, hs, geom):
    """Store triangle (window x, y, y up) edge walks in ``geom``; False if it covers nothing."""
    for v in (x0, y0, x1, y1, x2, y2):
        if not np.isfinite(v) or abs(v) > _COORD_LIMIT:
            return False
    (ok, _, sy1, n1, sy2, n2, lsx1, ldx1, rsx1, rdx1,
     lsx2, ldx2, rsx2, rdx2) = _tri_edges(x0, y0, x1, y1, x2, y2, hs)
    if not ok:
        return False
    geom[0] = sy1
    geom[1] = n1
    geom[2] = sy2
    geom[3] = n2
    geom[4] = lsx1
    geom[5] = ldx1
    geom[6] = rsx1
    geom[7] = rdx1
    geom[8] = lsx2
    geom[9] = ldx2
    geom[10] = rsx2
    geom[11] = rdx2
    return True


@njit(cache=True, error_model="numpy")
def tri_cover(g, hs, bx0, by0, bx1, by1, cover, n):
    """Append the pixels of the triangle walked by ``g`` inside [bx0, bx1) x [by0, by1)
    to ``cover`` (x row 0, y row 1) from entry ``n``; returns the new count."""
    miny = hs - by1  # bounds in softpipe's rows
    maxy = hs - by0
    for half in range(2):
        h = 0 if half == 0 else 2
        f = 4 if half == 0 else 8
        sy = np.int64(g[h])
        lines = np.int64(g[h + 1])
        lsx = np.float32(g[f])
        ldx = np.float32(g[f + 1])
        rsx = np.float32(g[f + 2])
        rdx = np.float32(g[f + 3])
        j0 = max(np.int64(0), miny - sy)
        j1 = min(lines, maxy - sy)
        for j in range(j0, j1):
            fj = np.float32(j)
            left = _trunc_clamped(lsx + fj * ldx, bx0, bx1)
            right = _trunc_clamped(rsx + fj * rdx, bx0, bx1)
            if left < bx0:
                left = bx0
            if right > bx1:
                right = bx1
            row = hs - 1 - (sy + j)
            for x in range(left, right):
                cover[0, n] = x
                cover[1, n] = row
                n += 1
    return n


# --------------------------------------------------------------------------
# Width-1 lines (sp_setup.c: sp_setup_line), Bresenham in softpipe's frame
# --------------------------------------------------------------------------


@njit(cache=True, error_model="numpy")
def line_setup(xa, ya, za, wa, xb, yb, zb, wb, hs, geom):
    """Store a width-1 line's integer end points (softpipe's frame) in ``geom``."""
    for v in (xa, ya, za, wa, xb, yb, zb, wb):
        if not np.isfinite(v):
            return False
    if abs(xa) > _COORD_LIMIT or abs(ya) > _COORD_LIMIT or abs(xb) > _COORD_LIMIT \
            or abs(yb) > _COORD_LIMIT:
        return False
    fhs = np.float64(hs)
    X0 = np.float32(xa)
    X1 = np.float32(xb)
    Y0 = np.float32(fhs - ya)
    Y1 = np.float32(fhs - yb)
    # softpipe truncates the float window position toward zero.
    ix0 = np.int64(X0)
    ix1 = np.int64(X1)
    iy0 = np.int64(Y0)
    iy1 = np.int64(Y1)
    if ix0 == ix1 and iy0 == iy1:
        return False
    fdx = X1 - X0
    fdy = Y1 - Y0
    if fdx * fdx + fdy * fdy == _F0:
        return False
    geom[0] = ix0
    geom[1] = iy0
    geom[2] = ix1
    geom[3] = iy1
    return True


@njit(cache=True, error_model="numpy")
def line_cover(g, hs, bx0, by0, bx1, by1, cover, n):
    """Append the Bresenham pixels of line ``g`` inside the bounds.

    softpipe plots ``max(|dx|, |dy|)`` pixels from the first end point and
    never the last.  Pixel k of such a walk of length ``major`` steps the
    minor axis floor((2 minor k + major) / (2 major)) times; the closed form
    lets the walk start at the first step inside the bounds.
    """
    x0 = np.int64(g[0])
    y0 = np.int64(g[1])
    x1 = np.int64(g[2])
    y1 = np.int64(g[3])
    dx = x1 - x0
    dy = y1 - y0
    xstep = 1
    ystep = 1
    if dx < 0:
        dx = -dx
        xstep = -1
    if dy < 0:
        dy = -dy
        ystep = -1
    miny = hs - by1
    maxy = hs - by0
    if dx > dy:
        major, minor = dx, dy
        lo, hi, p0, pstep = bx0, bx1, x0, xstep
    else:
        major, minor = dy, dx
        lo, hi, p0, pstep = miny, maxy, y0, ystep
    if pstep > 0:
        k0 = lo - p0
        k1 = hi - p0
    else:
        k0 = p0 - hi + 1
        k1 = p0 - lo + 1
    k0 = max(k0, np.int64(0))
    k1 = min(k1, major)
    for k in range(k0, k1):
        q = (2 * minor * k + major) // (2 * major)
        if dx > dy:
            px = x0 + xstep * k
            py = y0 + ystep * q
        else:
            py = y0 + ystep * k
            px = x0 + xstep * q
        if px < bx0 or px >= bx1 or py < miny or py >= maxy:
            continue
        cover[0, n] = px
        cover[1, n] = hs - 1 - py
        n += 1
    return n


# --------------------------------------------------------------------------
# Points (sp_setup.c: sp_setup_point, non-smooth)
# --------------------------------------------------------------------------


@njit(cache=True, error_model="numpy")
def point_setup(x, y, z, w, size, hs, geom):
    """Store a point's covered rectangle (softpipe's frame) in ``geom``."""
    for v in (x, y, z, w):
        if not np.isfinite(v):
            return False
    if abs(x) > _COORD_LIMIT or abs(y) > _COORD_LIMIT or not np.isfinite(size):
        return False
    X = np.float32(x)
    Y = np.float32(np.float64(hs) - y)
    fsize = np.float32(size)
    half = _HALF * fsize
    if half <= _HALF:
        xa = np.int64(X)
        ya = np.int64(Y)
        xb = xa + 1
        yb = ya + 1
    else:
        # softpipe's square point: offsets 0.75 / 0.25 (in double), sizes
        # truncated to an integer.
        xa = np.int64(np.float64(X) + 0.75 - np.float64(half))
        ya = np.int64(np.float64(Y) + 0.25 - np.float64(half))
        isz = np.int64(fsize)
        xb = xa + isz
        yb = ya + isz
    geom[0] = xa
    geom[1] = ya
    geom[2] = xb
    geom[3] = yb
    return True


@njit(cache=True, error_model="numpy")
def point_cover(g, hs, bx0, by0, bx1, by1, cover, n):
    """Append the pixels of point rectangle ``g`` inside the bounds."""
    xa = max(np.int64(g[0]), np.int64(bx0))
    xb = min(np.int64(g[2]), np.int64(bx1))
    ya = max(np.int64(g[1]), hs - by1)
    yb = min(np.int64(g[3]), hs - by0)
    for Y in range(ya, yb):
        for x in range(xa, xb):
            cover[0, n] = x
            cover[1, n] = hs - 1 - Y
            n += 1
    return n
