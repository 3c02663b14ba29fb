"""The part of a trimmed region inside one grid square, triangulated without extra vertices.

Used by texgl/glu/nurbs/trim.py for the grid squares a trim loop crosses.
The region inside the square is bounded by the loops' pieces inside the
square (entry point, the loop's own vertices, exit point) and by the
square's edges between an exit and the next entry, walked counter-clockwise
(the loops keep the region on their left, so the square's edge after an
exit is the region's boundary).  Loops wholly inside the square are holes
(clockwise) or islands (counter-clockwise).  Each polygon is triangulated
by ear clipping, holes bridged in first.

The only vertices are the square's corners inside the region, the points
where loops cross the square's edges (shared with the neighbouring square)
and the loops' vertices, so the triangles meet their neighbours' without
T-junctions -- like libGLU, whose trimmed-region triangles also join the
trim vertices to the grid (nurbtess/sampleMonoPoly.cc), though not in the
same pattern.
"""

from __future__ import annotations

import numpy as np

EPS = 1e-12


def clip_t(a, b, u0, u1, v0, v1):
    """Liang-Barsky parameters (ta, tb) of segment a-b inside the square, or None."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    ta, tb = 0.0, 1.0
    for p, q in ((-dx, a[0] - u0), (dx, u1 - a[0]), (-dy, a[1] - v0), (dy, v1 - a[1])):
        if p == 0:
            if q < 0:
                return None
            continue
        r = q / p
        if p < 0:
            ta = max(ta, r)
        else:
            tb = min(tb, r)
        if ta > tb:
            return None
    return ta, tb


def _perimeter(p, u0, u1, v0, v1) -> float:
    """Position of a boundary point along the square's boundary, counter-clockwise in [0, 4)."""
    x, y = p
    w, h = u1 - u0, v1 - v0
    d = [abs(y - v0), abs(x - u1), abs(y - v1), abs(x - u0)]
    side = int(np.argmin(d))
    if side == 0:
        return (x - u0) / w
    if side == 1:
        return 1.0 + (y - v0) / h
    if side == 2:
        return 2.0 + (u1 - x) / w
    return 3.0 + (v1 - y) / h


def _pieces(loop, u0, u1, v0, v1):
    """The loop's parts inside the square: (chains, rings); a chain runs boundary -> boundary."""
    n = len(loop)
    segs = []
    for i in range(n):
        a, b = loop[i], loop[(i + 1) % n]
        if a[0] == b[0] and a[1] == b[1]:
            continue
        segs.append((a, b, clip_t(a, b, u0, u1, v0, v1)))
    if not segs:
        return [], []
    if all(t is not None and t[0] <= EPS and t[1] >= 1 - EPS for _, _, t in segs):
        return [], [np.array([s[0] for s in segs])]
    # start after a segment that leaves the square (or lies outside)
    k0 = next(i for i, (_, _, t) in enumerate(segs) if t is None or t[1] < 1 - EPS)
    order = segs[k0 + 1:] + segs[:k0 + 1]
    chains, cur = [], None
    for a, b, t in order:
        if t is None:
            continue
        ta, tb = t
        pa = a + (b - a) * ta
        pb = a + (b - a) * tb
        if ta > EPS or cur is None:
            if cur is not None:
                chains.append(cur)
            cur = [pa]
        cur.append(pb)
        if tb < 1 - EPS:
            chains.append(cur)
            cur = None
    if cur is not None:
        chains.append(cur)
    out = []
    for c in chains:
        c = np.array(c)
        if np.ptp(c[:, 0]) <= EPS and np.ptp(c[:, 1]) <= EPS:
            continue
        out.append(c)
    return out, []


def _area(p) -> float:
    """Signed area of a closed polygon (counter-clockwise positive)."""
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def _inside(pt, poly) -> bool:
    """Even-odd point-in-polygon test."""
    x, y = pt
    a, b = poly, np.roll(poly, -1, axis=0)
    cond = (a[:, 1] > y) != (b[:, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return bool(np.count_nonzero(cond & (xs > x)) % 2)


def _dedupe(p):
    """Drop repeated consecutive points (and a closing copy of the first)."""
    keep = [0]
    for i in range(1, len(p)):
        if np.abs(p[i] - p[keep[-1]]).max() > EPS:
            keep.append(i)
    p = p[keep]
    if len(p) > 1 and np.abs(p[0] - p[-1]).max() <= EPS:
        p = p[:-1]
    return p


def _cross(o, a, b) -> float:
    """z of (a - o) x (b - o): positive for a counter-clockwise turn."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _seg_cross(p, q, r, s) -> bool:
    """Segments p-q and r-s cross properly (shared end points do not count)."""
    d1, d2 = _cross(r, s, p), _cross(r, s, q)
    d3, d4 = _cross(p, q, r), _cross(p, q, s)
    return ((d1 > EPS and d2 < -EPS) or (d1 < -EPS and d2 > EPS)) and \
           ((d3 > EPS and d4 < -EPS) or (d3 < -EPS and d4 > EPS))


def _bridge(outer, hole):
    """Join a (clockwise) hole into the (counter-clockwise) outer boundary."""
    edges = [(outer[i], outer[(i + 1) % len(outer)]) for i in range(len(outer))]
    edges += [(hole[i], hole[(i + 1) % len(hole)]) for i in range(len(hole))]
    best = None
    for hi in range(len(hole)):
        for oi in range(len(outer)):
            p, q = hole[hi], outer[oi]
            d = float(np.hypot(*(p - q)))
            if best is not None and d >= best[0]:
                continue
            if any(_seg_cross(p, q, a, b) for a, b in edges):
                continue
            best = (d, hi, oi)
    if best is None:
        raise ValueError("no bridge")
    _, hi, oi = best
    h = np.roll(hole, -hi, axis=0)
    return np.vstack([outer[:oi + 1], h, h[:1], outer[oi:oi + 1], outer[oi + 1:]])


def _ear_clip(poly):
    """Triangles of a simple counter-clockwise polygon (possibly with bridge edges)."""
    idx = list(range(len(poly)))
    tris = []
    guard = 0
    while len(idx) > 3 and guard < 10 * len(poly) ** 2:
        guard += 1
        n = len(idx)
        for k in range(n):
            i0, i1, i2 = idx[k - 1], idx[k], idx[(k + 1) % n]
            a, b, c = poly[i0], poly[i1], poly[i2]
            if _cross(a, b, c) <= EPS:
                continue
            ok = True
            for j in idx:
                if j in (i0, i1, i2):
                    continue
                p = poly[j]
                if np.abs(p - a).max() <= EPS or np.abs(p - b).max() <= EPS or \
                        np.abs(p - c).max() <= EPS:
                    continue
                if _cross(a, b, p) >= -EPS and _cross(b, c, p) >= -EPS and _cross(c, a, p) >= -EPS:
                    ok = False
                    break
            if ok:
                tris.append((a, b, c))
                del idx[k]
                break
        else:
            # only degenerate (collinear) corners left: drop one
            for k in range(len(idx)):
                a, b, c = poly[idx[k - 1]], poly[idx[k]], poly[idx[(k + 1) % len(idx)]]
                if abs(_cross(a, b, c)) <= EPS:
                    del idx[k]
                    break
            else:
                raise ValueError("ear clipping failed")
    if len(idx) == 3:
        a, b, c = (poly[i] for i in idx)
        if _cross(a, b, c) > EPS:
            tris.append((a, b, c))
    return tris


def triangulate_square(loops, winding, u0, u1, v0, v1, extra=()):
    """Triangles (k, 3, 2) covering the square [u0, u1] x [v0, v1] inside the loops.

    See :func:`region_polygons` for the parameters.
    """
    polys, holes = region_polygons(loops, winding, u0, u1, v0, v1, extra)
    tris = []
    for poly in polys:
        if len(poly) < 3 or _area(poly) <= 0:
            continue
        for h in [h for h in holes if _inside(h[0], poly)]:
            poly = _bridge(poly, h)
        tris += _ear_clip(poly)
    return np.array(tris, float).reshape(-1, 3, 2)


def region_polygons(loops, winding, u0, u1, v0, v1, extra=()):
    """The region inside the rectangle [u0, u1] x [v0, v1] as polygons.

    Parameters
    ----------
    loops : list of numpy.ndarray
        The trim loops (closed implicitly), float64 (n, 2).
    winding : callable
        Winding numbers of points (m, 2) around all loops.
    extra : sequence of (u, v)
        More vertices on the square's edges (a cell's sampled sides), kept
        where the region's boundary runs along those edges.

    Returns
    -------
    polys, holes : list of numpy.ndarray
        Counter-clockwise outer boundaries and clockwise holes wholly inside.

    Raises
    ------
    ValueError
        When the pieces do not form polygons (the caller falls back).
    """
    chains, rings = [], []
    for loop in loops:
        c, r = _pieces(loop, u0, u1, v0, v1)
        chains += c
        rings += r
    corners = [((u0, v0), 0.0), ((u1, v0), 1.0), ((u1, v1), 2.0), ((u0, v1), 3.0)]
    corners += [((float(p[0]), float(p[1])), _perimeter(p, u0, u1, v0, v1)) for p in extra]
    polys = []
    if chains:
        ent = [_perimeter(c[0], u0, u1, v0, v1) for c in chains]
        ext = [_perimeter(c[-1], u0, u1, v0, v1) for c in chains]
        unused = set(range(len(chains)))
        while unused:
            start = min(unused)
            k = start
            pts = []
            for _ in range(len(chains) + 1):
                unused.discard(k)
                pts.extend(chains[k])
                x = ext[k]
                # the next entry counter-clockwise from this exit
                nxt = min(range(len(chains)), key=lambda j: ((ent[j] - x) % 4.0) or 4.0
                          if j != k or (ent[j] - x) % 4.0 > EPS else 4.0)
                gap = (ent[nxt] - x) % 4.0
                for pt, t in sorted(corners, key=lambda ct: (ct[1] - x) % 4.0):
                    if EPS < (t - x) % 4.0 < gap - EPS:
                        pts.append(np.array(pt))
                k = nxt
                if k == start:
                    break
            else:
                raise ValueError("open boundary")
            polys.append(_dedupe(np.array(pts)))
    else:
        probe = np.array([[u0 + 1e-9 * (u1 - u0), v0 + 1e-9 * (v1 - v0)]])
        if winding(probe)[0] > 0:
            polys.append(np.array([c for c, _ in sorted(corners, key=lambda ct: ct[1])], float))
    holes = []
    for r in rings:
        r = _dedupe(r)
        if len(r) < 3:
            continue
        (polys if _area(r) > 0 else holes).append(r)
    return polys, holes
