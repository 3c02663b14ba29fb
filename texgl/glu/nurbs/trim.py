"""Trimmed surfaces: the trim loops in the parameter domain and the cells they cut.

Trim curves are sampled as libGLU samples them: a gluPwlCurve is used as
given; a NURBS trim curve is cut into Bezier arcs and each arc sampled at
``(int)(size / (geo_step * arc_step))`` equal parameter steps
(internals/arctess.cc ``tessellateNonlinear``, with ``NOELIMINATION``), where
``geo_step`` is the surface's smallest relative step size
(internals/quilt.cc ``findRates``: 0.4 x the range to start with) and
``arc_step`` 1 / (the arc's largest parametric speed) when that is above 1
(monotonizer.cc ``Subdivider::tessellate``); linear arcs are split at
``geo_step`` (``tessellateLinear``).

The region kept is where the loops' winding number is positive: loops run
counter-clockwise around what is kept and clockwise around holes (the GLU
convention).  Cells no loop crosses are drawn whole by libGLU's rectangle
path (texgl/glu/nurbs/slicer.py) -- those whose only contact with a loop
is a gluPwlCurve along their border keep that curve's own vertices on that
side, as libGLU does (it never resamples a piecewise-linear trim).  A cell a
loop crosses is cut as libGLU cuts it (subdivider.cc ``findIrregularS``,
``monosplitInS``, then ``findIrregularT``, ``monosplitInT`` in each strip):
at the s of every vertex that is a local extreme in t at a reflex turn,
then in each strip at the t of every local extreme in s, the cut lines
sampled at the interior step sizes where they run inside the region (the
``pwl_right``/``pwl_top`` arcs the splits create).  Each resulting piece is
filled over its own bounding box with ``Slicer::slice_new``'s line counts:
a rectangle by libGLU's rectangle path, any other piece by texgl's grid
cover -- whole grid squares as the two triangles of libGLU's glEvalMesh2
blocks, the squares the boundary crosses triangulated from their corners,
the crossing points and the boundary's vertices
(texgl/glu/nurbs/polyclip.py).  Where the pieces do not come out as simple
polygons the whole cell gets the grid cover, and trapezoids between the
loops' edges are the last fallback.

**Deliberate deviation:** inside a non-rectangular piece libGLU fills with
nurbtess/sampleMonoPoly.cc (and monoTriangulation), whose triangles texgl
does not reproduce.  The covered parameter region is the same; the
triangles differ, which shows as small shading differences next to trim
curves on lit, curved surfaces (PyOpenGL-Demo's proesch/nurbs/nurbs.py,
whose coarse tessellation is magnified on screen: 0.2 % of pixels, the bar
being 0.5 %; the nurbs_surface_trimmed scene: 0.00 %).  The difference is
largest where a loop crosses a cell that also has a gluPwlCurve along its
border: libGLU's piece has only the trim curve's vertices there (so the
surface's edge is drawn as chords), texgl's grid cover also puts grid
points on that edge (3.5 % of the pixels of a 96 x 96 test surface whose
four cells each hold a hole and border the trim loop -- a case the scenes
leave out).
"""

from __future__ import annotations

import numpy as np

from . import sampling as S
from .polyclip import clip_t, region_polygons, triangulate_square
from . import slicer as _slicer
from .render import load_cell, cell_rates, Cell

f32 = np.float32
DEF_PATCH_STEPSIZE = 0.4


def _bezier(pts: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Points of a Bezier arc (order, k) at parameters t (de Casteljau, float64)."""
    a = np.broadcast_to(pts.astype(np.float64), (t.shape[0],) + pts.shape).copy()
    tt = t[:, None]
    for r in range(pts.shape[0] - 1, 0, -1):
        a[:, :r] = a[:, :r] * (1 - tt[:, None]) + a[:, 1:r + 1] * tt[:, None]
    return a[:, 0]


def _linear(p, q, rate):
    """``ArcTessellator::tessellateLinear`` of one segment (pwl_* / pwl)."""
    s1, t1 = f32(p[0]), f32(p[1])
    s2, t2 = f32(q[0]), f32(q[1])
    rate = f32(rate)
    if s1 == s2 or t1 == t2:
        big = abs(f32(t2 - t1)) if s1 == s2 else abs(f32(s2 - s1))
        n = max(1, 1 + int(f32(big / rate)))
    else:
        n = max(1, 1 + int(f32(abs(f32(s2 - s1)) / rate)), 1 + int(f32(abs(f32(t2 - t1)) / rate)))
    w = np.arange(n + 1, dtype=np.float64) / n
    out = (np.asarray(p, np.float64)[None] * (1 - w[:, None])
           + np.asarray(q, np.float64)[None] * w[:, None]).astype(f32)
    out[0], out[-1] = (s1, t1), (s2, t2)
    return out


class Region:
    """The trimmed region of one surface.

    Parameters
    ----------
    loops : list
        One entry per gluBeginTrim/gluEndTrim: a list of curves, each
        ``("pwl", points (n, 2 or 3))`` or ``("nurbs", breakpoints, bezier
        points (segments, order, 2 or 3))``.
    """

    def __init__(self, loops):
        self.source = loops
        self.loops = []
        self.seg = np.zeros((0, 2, 2))

    # --- sampling the loops --------------------------------------------------------

    def prepare(self, quilts, md, sb, tb) -> int:
        """Sample every loop (needs the surface's rates) and index its segments.

        Returns 0, or the GLU NURBS error number libGLU reports for the loops
        (nothing is drawn then): 31 when a loop's curves do not join up or the
        loop is not closed, 28 when a loop runs the wrong way for its nesting
        (counter-clockwise around what is kept, clockwise around holes).
        """
        geo = None
        for q in quilts:
            if not q.vertex:
                continue
            rate = [f32(DEF_PATCH_STEPSIZE * float(q.sbreaks[-1] - q.sbreaks[0])),
                    f32(DEF_PATCH_STEPSIZE * float(q.tbreaks[-1] - q.tbreaks[0]))]
            for i in range(len(sb) - 1):
                for j in range(len(tb) - 1):
                    patches = load_cell([q], md, sb[i], sb[i + 1], tb[j], tb[j + 1], _NoBackend)
                    r = cell_rates(Cell(sb[i], sb[i + 1], tb[j], tb[j + 1], {}, patches), md)
                    es = f32(min(abs(float(sb[i + 1] - sb[i])), 1.0))
                    et = f32(min(abs(float(tb[j + 1] - tb[j])), 1.0))
                    rate[0] = min(rate[0], f32(r.step[0] / es))
                    rate[1] = min(rate[1], f32(r.step[1] / et))
            g = min(rate)
            geo = g if geo is None else min(geo, g)
        if geo is None:
            geo = f32(DEF_PATCH_STEPSIZE)
        self.loops = []
        for loop in self.source:
            pts = []
            for curve in loop:
                if curve[0] == "pwl":
                    p = np.asarray(curve[1], np.float64)
                    if p.shape[1] == 3:
                        p = p[:, :2] / p[:, 2:3]
                    pts.append(p)
                    continue
                _, breaks, bez = curve
                rational = bez.shape[2] == 3
                for arc in bez:
                    uv = arc[:, :2] / arc[:, 2:3] if rational else arc[:, :2]
                    vmax = S.curve_velocity(uv.astype(f32), 1, 1.0)
                    arc_step = f32(1.0) / vmax if vmax > 1.0 else f32(1.0)
                    if arc.shape[0] == 2:
                        pts.append(_linear(uv[0], uv[1], geo).astype(np.float64))
                        continue
                    size = max(float(uv[:, 0].max() - uv[:, 0].min()),
                               float(uv[:, 1].max() - uv[:, 1].min()))
                    n = max(int(f32(f32(size) / f32(geo * arc_step))), 1)
                    t = np.arange(n + 1, dtype=np.float64) / n
                    h = _bezier(arc, t)
                    p = h[:, :2] / h[:, 2:3] if rational else h[:, :2]
                    p[0], p[-1] = uv[0], uv[-1]
                    pts.append(p)
            if pts:
                for a, b in zip(pts[:-1], pts[1:]):
                    if not _joins(a[-1], b[0]):
                        return 31
                if not _joins(pts[-1][-1], pts[0][0]):
                    return 31
                self.loops.append(np.vstack(pts).astype(np.float64))
        segs = []
        for p in self.loops:
            closed = np.vstack([p, p[:1]]) if np.any(p[0] != p[-1]) else p
            segs.append(np.stack([closed[:-1], closed[1:]], axis=1))
        self.seg = np.concatenate(segs) if segs else np.zeros((0, 2, 2))
        keep = np.any(self.seg[:, 0] != self.seg[:, 1], axis=1)
        self.seg = self.seg[keep]
        self.lo = self.seg.min(axis=1)
        self.hi = self.seg.max(axis=1)
        # Orientation against nesting depth (libGLU: "intersecting or misoriented").
        for i, p in enumerate(self.loops):
            area = 0.5 * np.sum(p[:-1, 0] * p[1:, 1] - p[1:, 0] * p[:-1, 1]
                                + (p[-1, 0] * p[0, 1] - p[0, 0] * p[-1, 1]))
            others = [q for j, q in enumerate(self.loops) if j != i]
            depth = sum(_inside(p[0], q) for q in others)
            if area == 0 or (area > 0) != (depth % 2 == 0):
                return 28
        return 0

    # --- point and cell classification ------------------------------------------------

    def winding(self, pts: np.ndarray) -> np.ndarray:
        """Winding numbers of points (m, 2) around the loops."""
        pts = np.asarray(pts, np.float64).reshape(-1, 2)
        a = self.seg[None, :, 0]
        b = self.seg[None, :, 1]
        x = pts[:, None, 0]
        y = pts[:, None, 1]
        cross = (b[..., 0] - a[..., 0]) * (y - a[..., 1]) - (x - a[..., 0]) * (b[..., 1] - a[..., 1])
        up = (a[..., 1] <= y) & (b[..., 1] > y) & (cross > 0)
        down = (b[..., 1] <= y) & (a[..., 1] > y) & (cross < 0)
        return up.sum(axis=1) - down.sum(axis=1)

    def _touching(self, u0, u1, v0, v1) -> np.ndarray:
        """Indices of segments that meet the closed rectangle (bbox, then exact)."""
        cand = np.nonzero((self.hi[:, 0] >= u0) & (self.lo[:, 0] <= u1)
                          & (self.hi[:, 1] >= v0) & (self.lo[:, 1] <= v1))[0]
        out = [k for k in cand if _clip(self.seg[k], u0, u1, v0, v1) is not None]
        return np.asarray(out, int)

    def classify(self, u0, u1, v0, v1):
        """"full", "empty" or "trimmed" for the cell [u0, u1] x [v0, v1], and its fixed sides.

        A cell whose loops only run along its border (a gluPwlCurve on the
        domain's edge, say) is whole, but those sides keep the trim curve's
        own vertices: libGLU never resamples a piecewise-linear trim curve
        (only the arcs its cell splits create), so such a side is drawn as
        the chord between the cell's corners.  Returns (status, sides).
        """
        u0, u1, v0, v1 = float(u0), float(u1), float(v0), float(v1)
        if self.seg.shape[0] == 0:
            return "empty", {}
        touching = self._touching(u0, u1, v0, v1)
        sides = {}
        for k in touching:
            c = _clip(self.seg[k], u0, u1, v0, v1)
            (x0, y0), (x1, y1) = c
            for name, axis, val in (("left", 0, u0), ("right", 0, u1), ("bottom", 1, v0),
                                    ("top", 1, v1)):
                if c[0][axis] == val and c[1][axis] == val:
                    sides.setdefault(name, []).extend([c[0], c[1]])
                    break
            else:
                if (x0, y0) != (x1, y1):
                    return "trimmed", {}
        w = self.winding(np.array([[(u0 + u1) / 2, (v0 + v1) / 2]]))[0]
        if w <= 0:
            return "empty", {}
        fixed = {}
        for name, pts in sides.items():
            axis = 1 if name in ("left", "right") else 0
            vals = sorted(set([p[axis] for p in pts]
                              + ([v0, v1] if axis == 1 else [u0, u1])))
            if name in ("top", "left"):
                vals = vals[::-1]
            other = {"left": u0, "right": u1, "bottom": v0, "top": v1}[name]
            arr = np.empty((len(vals), 2), np.float32)
            arr[:, axis] = vals
            arr[:, 1 - axis] = other
            fixed[name] = arr
        return "full", fixed

    # --- triangulation -------------------------------------------------------------

    def slice(self, cell, du, dv, ulinear, vlinear, ops) -> None:
        """Fill the trimmed part of ``cell`` (see the module docstring)."""
        try:
            sub = []
            self._slice_monotone(cell, du, dv, ulinear, vlinear, sub)
            ops.extend(sub)
            return
        except ValueError:
            pass
        side_pts = np.vstack([np.asarray(cell.sides[k], np.float64)
                              for k in ("bottom", "right", "top", "left")])
        self._cover(float(cell.s0), float(cell.s1), float(cell.t0), float(cell.t1), du, dv,
                    side_pts, ops)

    def _slice_monotone(self, cell, du, dv, ulinear, vlinear, ops) -> None:
        """libGLU's order: cut at the irregular vertices (``findIrregularS``, then
        ``findIrregularT`` per strip), then fill each piece over its own bounding box
        (``Slicer::slice_new``); raises ValueError where that does not apply."""
        s0, s1, t0, t1 = (float(cell.s0), float(cell.s1), float(cell.t0), float(cell.t1))
        du, dv = abs(float(du)), abs(float(dv))
        side_pts = np.vstack([np.asarray(cell.sides[k], np.float64)
                              for k in ("bottom", "right", "top", "left")])
        polys, holes = region_polygons(self.loops, self.winding, s0, s1, t0, t1,
                                       _strictly_on(side_pts, s0, s1, t0, t1))
        cuts = [x for x in _irregular(polys + holes, 1) if s0 < x < s1]
        xs = [s0] + cuts + [s1]
        for sa, sb in zip(xs[:-1], xs[1:]):
            bpts = [p for p in side_pts if sa <= p[0] <= sb and p[1] in (t0, t1)]
            bpts += [p for p in side_pts if p[0] in (sa, sb) and p[0] in (s0, s1)]
            for x in (sa, sb):
                if x not in (s0, s1):
                    bpts += self._split_samples(0, x, t0, t1, dv)
            spolys, sholes = region_polygons(self.loops, self.winding, sa, sb, t0, t1,
                                             _strictly_on(bpts, sa, sb, t0, t1))
            # (a hole whose sides lie on the strip's edges is still a ring here;
            # its irregular vertices cut the strip as libGLU's would)
            cuts_t = [y for y in _irregular(spolys + sholes, 0) if t0 < y < t1]
            ys = [t0] + cuts_t + [t1]
            for ta, tb in zip(ys[:-1], ys[1:]):
                ppts = [p for p in bpts if ta <= p[1] <= tb]
                for y in (ta, tb):
                    if y not in (t0, t1):
                        ppts += self._split_samples(1, y, sa, sb, du)
                ppolys, pholes = region_polygons(self.loops, self.winding, sa, sb, ta, tb,
                                                 _strictly_on(ppts, sa, sb, ta, tb))
                if pholes and ppolys:
                    raise ValueError("hole left in a piece")
                for poly in ppolys:
                    _piece(poly, du, dv, ulinear, vlinear, ops)

    def _split_samples(self, axis, value, lo, hi, rate):
        """The samples of a split line (``pwl_right``/``pwl_top`` at the step size)
        where it runs inside the region: between consecutive loop crossings."""
        a, b = self.seg[:, 0], self.seg[:, 1]
        other = 1 - axis
        den = b[:, axis] - a[:, axis]
        with np.errstate(divide="ignore", invalid="ignore"):
            w = (value - a[:, axis]) / den
        hit = (den != 0) & (w >= 0) & (w <= 1)
        cross = a[hit, other] + w[hit] * (b[hit, other] - a[hit, other])
        stops = sorted(set([lo, hi] + [float(c) for c in cross if lo < c < hi]))
        out = []
        for c0, c1 in zip(stops[:-1], stops[1:]):
            mid = np.zeros((1, 2))
            mid[0, axis], mid[0, other] = value, 0.5 * (c0 + c1)
            if self.winding(mid)[0] <= 0:
                continue
            n = max(1, 1 + int(f32(f32(c1 - c0) / f32(rate))))
            for k in range(1, n):
                p = np.zeros(2)
                p[axis], p[other] = value, c0 + (c1 - c0) * k / n
                out.append(p)
            for c in (c0, c1):
                p = np.zeros(2)
                p[axis], p[other] = value, c
                out.append(p)
        return out

    def _cover(self, s0, s1, t0, t1, du, dv, side_pts, ops) -> None:
        """Grid cover of the region in a rectangle (texgl's fallback triangulation)."""
        w, h = s1 - s0, t1 - t0
        du, dv = abs(float(du)), abs(float(dv))
        nu = 2 if du > w else 3 + int(f32(w / du))        # slice_new's line counts
        nv = 2 if dv >= h else 2 + int(f32(h / dv))
        us = s0 + (s1 - s0) * np.arange(nu) / (nu - 1)
        vs = t0 + (t1 - t0) * np.arange(nv) / (nv - 1)
        us[-1], vs[-1] = s1, t1
        crossed = np.zeros((nv - 1, nu - 1), bool)
        idx = self._touching(s0, s1, t0, t1)
        for k in idx:
            (a, b) = self.seg[k]
            i0 = max(int(np.searchsorted(us, min(a[0], b[0]), side="right")) - 1, 0)
            i1 = min(int(np.searchsorted(us, max(a[0], b[0]), side="left")), nu - 1)
            j0 = max(int(np.searchsorted(vs, min(a[1], b[1]), side="right")) - 1, 0)
            j1 = min(int(np.searchsorted(vs, max(a[1], b[1]), side="left")), nv - 1)
            crossed[j0:max(j1, j0 + 1), i0:max(i1, i0 + 1)] = True
        cu = (us[:-1] + us[1:]) / 2
        cv = (vs[:-1] + vs[1:]) / 2
        centre = np.stack(np.broadcast_arrays(cu[None, :], cv[:, None]), axis=-1).reshape(-1, 2)
        inside = (self.winding(centre) > 0).reshape(nv - 1, nu - 1)
        # The cell's sampled sides (its neighbours' edges too): vertices on the
        # outer squares' edges.
        extras = {}
        for p in side_pts:
            on_u = p[1] in (t0, t1)
            if on_u and not np.any(us == p[0]):
                i = min(max(int(np.searchsorted(us, p[0])) - 1, 0), nu - 2)
                extras.setdefault((0 if p[1] == t0 else nv - 2, i), []).append(p)
            elif not on_u and p[0] in (s0, s1) and not np.any(vs == p[1]):
                j = min(max(int(np.searchsorted(vs, p[1])) - 1, 0), nv - 2)
                extras.setdefault((j, 0 if p[0] == s0 else nu - 2), []).append(p)
        special = crossed.copy()
        for (j, i) in extras:
            special[j, i] = True
        tris = []
        jj, ii = np.nonzero(inside & ~special)
        if jj.size:
            a = np.stack([us[ii], vs[jj]], -1)
            b = np.stack([us[ii], vs[jj + 1]], -1)
            c = np.stack([us[ii + 1], vs[jj]], -1)
            d = np.stack([us[ii + 1], vs[jj + 1]], -1)
            # the two triangles of libGLU's interior grids (glMapGrid2 runs v from
            # high to low): (b, a, d), (d, a, c), counter-clockwise in (u, v)
            tris.append(np.stack([b, a, d, d, a, c], axis=1).reshape(-1, 2))
        for j, i in zip(*np.nonzero(special)):
            if not crossed[j, i] and not inside[j, i]:
                continue
            try:
                t = triangulate_square(self.loops, self.winding, us[i], us[i + 1], vs[j], vs[j + 1],
                                       extras.get((j, i), ()))
                area = _tri_area(t)
                if not np.isclose(area, self._region_area(us[i], us[i + 1], vs[j], vs[j + 1]),
                                  rtol=1e-6, atol=1e-12 * (us[1] - us[0]) * (vs[1] - vs[0])):
                    raise ValueError("area mismatch")
                tris.append(t.reshape(-1, 2))
            except ValueError:
                # polygons the pieces do not form (degenerate trims): trapezoids
                tris.append(self._square(us[i], us[i + 1], vs[j], vs[j + 1], idx))
        tris = [t for t in tris if t.size]
        if tris:
            ops.append(("tris", np.vstack(tris).astype(f32)))

    def _region_area(self, u0, u1, v0, v1) -> float:
        """Area of the region inside a square (the trapezoids' area), to check a triangulation."""
        t = self._square(u0, u1, v0, v1, self._touching(u0, u1, v0, v1)).reshape(-1, 3, 2)
        return _tri_area(t)

    def _square(self, u0, u1, v0, v1, idx) -> np.ndarray:
        """Trapezoids (as triangles, (3k, 2)) covering the region inside a square.

        Vertical slabs at every vertex and crossing, the loops' edges sorted in
        each and the intervals with a positive winding number filled; exact
        but with extra vertices (the fallback, and the reference area).
        """
        pieces, xs = [], {u0, u1}
        for k in idx:
            c = _clip(self.seg[k], u0, u1, v0, v1)
            if c is None:
                continue
            xs.update(p[0] for p in c if u0 < p[0] < u1)     # vertical edges bound slabs
            if c[0][0] != c[1][0]:
                pieces.append(c)
        xs = sorted(xs)
        out = []
        for xa, xb in zip(xs[:-1], xs[1:]):
            if xb - xa <= 1e-12:
                continue
            xm = 0.5 * (xa + xb)
            edges = []
            for (p, q) in pieces:
                lo_, hi_ = min(p[0], q[0]), max(p[0], q[0])
                if lo_ <= xa + 1e-12 and hi_ >= xb - 1e-12:
                    f = lambda x, p=p, q=q: p[1] + (q[1] - p[1]) * (x - p[0]) / (q[0] - p[0])  # noqa: E731
                    edges.append((f(xm), f(xa), f(xb)))
            edges.sort()
            bounds = [(v0, v0, v0)] + edges + [(v1, v1, v1)]
            mids = np.array([[xm, 0.5 * (bounds[k][0] + bounds[k + 1][0])]
                             for k in range(len(bounds) - 1)])
            keep = self.winding(mids) > 0
            for k in np.nonzero(keep)[0]:
                lo_, hi_ = bounds[k], bounds[k + 1]
                if hi_[0] - lo_[0] <= 0:
                    continue
                a, b = (xa, lo_[1]), (xb, lo_[2])
                c, d = (xb, hi_[2]), (xa, hi_[1])
                out += [a, b, c, a, c, d]
        return np.asarray(out, np.float64).reshape(-1, 2)

    def outline(self, cell, backend) -> None:
        """GLU_OUTLINE_PATCH of a trimmed cell: its kept edges and the loops in it."""
        ops = []
        for key in ("bottom", "left", "top", "right"):
            p = cell.sides[key].astype(np.float64)
            mid = 0.5 * (p[:-1] + p[1:])
            keep = self.winding(mid) > 0
            for k in np.nonzero(keep)[0]:
                ops.append(("line", p[k:k + 2].astype(f32)))
        for k in self._touching(cell.s0, cell.s1, cell.t0, cell.t1):
            c = _clip(self.seg[k], float(cell.s0), float(cell.s1), float(cell.t0), float(cell.t1))
            if c is not None:
                ops.append(("line", np.asarray(c, f32)))
        backend.ops(ops)


def _strictly_on(pts, u0, u1, v0, v1):
    """Points on the rectangle's edges other than its corners."""
    out = []
    for p in pts:
        on = (p[0] in (u0, u1) and v0 <= p[1] <= v1) or (p[1] in (v0, v1) and u0 <= p[0] <= u1)
        corner = p[0] in (u0, u1) and p[1] in (v0, v1)
        if on and not corner:
            out.append((float(p[0]), float(p[1])))
    return sorted(set(out))


def _irregular(polys, axis):
    """``findIrregularS`` (axis 1) / ``findIrregularT`` (axis 0): the other coordinate
    of vertices that are local extremes in ``axis`` at a reflex turn."""
    out = set()
    for p in polys:
        n = len(p)
        for i in range(n):
            a, b, c = p[i - 1], p[i], p[(i + 1) % n]
            if a[axis] == b[axis] == c[axis]:
                continue
            if (b[axis] <= a[axis] and b[axis] <= c[axis]) or (b[axis] >= a[axis] and b[axis] >= c[axis]):
                if (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0:
                    out.add(float(b[1 - axis]))
    return sorted(out)


def _piece(poly, du, dv, ulinear, vlinear, ops) -> None:
    """``Slicer::slice_new`` for one monotone piece: a rectangle by libGLU's rectangle
    path, anything else by texgl's grid cover over the piece's bounding box."""
    lo, hi = poly.min(axis=0), poly.max(axis=0)
    u0, v0 = float(lo[0]), float(lo[1])
    u1, v1 = float(hi[0]), float(hi[1])
    if u1 <= u0 or v1 <= v0:
        return
    on_box = all((p[0] in (u0, u1)) or (p[1] in (v0, v1)) for p in poly)
    e1 = np.roll(poly, -1, axis=0)
    area = 0.5 * float(np.sum(poly[:, 0] * e1[:, 1] - e1[:, 0] * poly[:, 1]))
    if on_box and np.isclose(area, (u1 - u0) * (v1 - v0), rtol=1e-9):
        def side(mask, key, reverse):
            pts = sorted({(float(p[0]), float(p[1])) for p in poly if mask(p)}, key=key,
                         reverse=reverse)
            return np.asarray(pts, np.float32)
        sides = {"bottom": side(lambda p: p[1] == v0, lambda q: q[0], False),
                 "right": side(lambda p: p[0] == u1, lambda q: q[1], False),
                 "top": side(lambda p: p[1] == v1, lambda q: q[0], True),
                 "left": side(lambda p: p[0] == u0, lambda q: q[1], True)}
        if all(len(v) >= 2 for v in sides.values()):
            _slicer.slice_rect(sides, du, dv, ulinear, vlinear, ops)
            return
    sub = Region([])
    sub.loops = [poly]
    closed = np.vstack([poly, poly[:1]])
    sub.seg = np.stack([closed[:-1], closed[1:]], axis=1)
    sub.lo, sub.hi = sub.seg.min(axis=1), sub.seg.max(axis=1)
    sub._cover(u0, u1, v0, v1, du, dv, np.zeros((0, 2)), ops)


def _tri_area(t: np.ndarray) -> float:
    """Total area of triangles (k, 3, 2)."""
    e1 = t[:, 1] - t[:, 0]
    e2 = t[:, 2] - t[:, 0]
    return float(np.sum(np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]))) / 2


def _joins(p, q) -> bool:
    """Two trim curve ends meet (libGLU joins them; else "unconnected trim curves")."""
    p = np.asarray(p, np.float64)[:2]
    q = np.asarray(q, np.float64)[:2]
    return bool(np.all(np.abs(p - q) <= 1e-5 * max(1.0, float(np.abs(p).max()))))


def _inside(pt, loop) -> bool:
    """Even-odd test of a point against one closed loop."""
    x, y = pt
    a = loop
    b = np.roll(loop, -1, axis=0)
    cond = (a[:, 1] > y) != (b[:, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return bool(np.count_nonzero(cond & (xs > x)) % 2)


def _clip(seg, u0, u1, v0, v1):
    """Liang-Barsky: the part of segment (2, 2) inside the rectangle, or None."""
    (x0, y0), (x1, y1) = seg
    t = clip_t((x0, y0), (x1, y1), u0, u1, v0, v1)
    if t is None:
        return None
    ta, tb = t
    dx, dy = x1 - x0, y1 - y0
    return ((x0 + ta * dx, y0 + ta * dy), (x0 + tb * dx, y0 + tb * dy))


class _NoBackendType:
    """A backend that ignores map downloads (rates only)."""

    def maps2(self, maps):
        return None


_NoBackend = _NoBackendType()
