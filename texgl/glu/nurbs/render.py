"""Drawing NURBS curves and surfaces: libGLU's subdivider, step by step.

The order of work is SGI libnurbs' (internals/subdivider.cc, curvesub.cc):

* curves (``Subdivider::drawCurves``): each Bezier segment's maps are
  loaded (glMap1f + glEnable), the segment is split in half while its
  step size is below range / GLU_U_STEP (at most 6 times,
  ``renderhints.maxsubdivisions``), and each piece is drawn as
  ``glMapGrid1f(1 + (int)(range / step), ...)`` + ``glEvalMesh1(GL_LINE)``;
* surfaces (``Subdivider::drawSurfaces``): the domain is cut at every
  breakpoint into Bezier cells; each cell's maps are loaded (glMap2f +
  glEnable) and the cell is split in half (``samplingSplit``) while needed,
  then its edges are sampled at the side step sizes and the rectangle
  triangulated (texgl/glu/nurbs/slicer.py); GLU_OUTLINE_PATCH draws the
  sampled cell edges as line strips instead; GLU_DOMAIN_DISTANCE on an
  untrimmed surface takes libGLU's shortcut (``OPTIMIZE_UNTRIMED_CASE``):
  one glEvalMesh2 per cell of (int)(rate * width) steps.

Trimmed surfaces (texgl/glu/nurbs/trim.py) use libGLU's rectangle path
for every cell the trimming loops leave whole, and texgl's own
triangulation for the cells a loop crosses (libGLU's monotone-polygon
sampler, nurbtess/sampleMonoPoly.cc, is not reproduced: the covered
parameter region is the same, the triangles inside it differ).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import sampling as S
from . import slicer

f32 = np.float32

MAX_SUBDIVISIONS = 6          # renderhints.cc: subdivisions = 6.0


@dataclass
class Quilt:
    """One gluNurbsCurve/gluNurbsSurface map converted to Bezier pieces.

    Attributes
    ----------
    target : int
        GL_MAP1_* / GL_MAP2_* enum.
    ncoords : int
        Components per control point.
    rational : bool
        GL_MAP*_VERTEX_4 and GL_MAP*_TEXTURE_COORD_4 (libGLU's defineMap).
    vertex : bool
        A vertex map (the only maps that are sampled).
    sbreaks, tbreaks : numpy.ndarray
        float32 breakpoints (tbreaks empty for a curve).
    pts : numpy.ndarray
        float32 Bezier points: (ns, order, k) for a curve,
        (ns, nt, uorder, vorder, k) for a surface.
    """

    target: int
    ncoords: int
    rational: bool
    vertex: bool
    sbreaks: np.ndarray
    tbreaks: np.ndarray
    pts: np.ndarray

    def segment(self, breaks, x):
        """Index of the segment of ``breaks`` that contains [x, ...)."""
        i = int(np.searchsorted(breaks, x, side="right")) - 1
        return min(max(i, 0), len(breaks) - 2)


def merged_breaks(quilts, axis):
    """``Quilt::getRange``: the common range and every quilt's breakpoints in it."""
    brk = [q.sbreaks if axis == 0 else q.tbreaks for q in quilts]
    lo = max(b[0] for b in brk)
    hi = min(b[-1] for b in brk)
    pts = sorted(set(float(x) for b in brk for x in b if lo <= x <= hi))
    return np.asarray(pts, f32)


# --- curves ---------------------------------------------------------------------------

def draw_curve(quilts, md: S.MapDesc, backend) -> None:
    """``Subdivider::drawCurves`` for the maps of one gluBeginCurve/gluEndCurve."""
    breaks = merged_breaks(quilts, 0)
    if len(breaks) < 2:
        return
    backend.begin_curve()
    for a, b in zip(breaks[:-1], breaks[1:]):
        pieces = []
        for q in quilts:
            i = q.segment(q.sbreaks, a)
            pts = q.pts[i]
            lo, hi = q.sbreaks[i], q.sbreaks[i + 1]
            backend.map1(q.target, lo, hi, pts)
            sp = S.transform(pts, md.smat, q.rational) if (q.vertex and md.range_sampling) else None
            cp = S.transform(pts, md.cmat, q.rational) if (q.vertex and md.culling) else None
            # Cut the quilt's segment to [a, b] (Curve::Curve's subdivision).
            for cut, keep in ((a, "upper"), (b, "lower")):
                if cut != lo and cut != hi and lo < cut < hi:
                    d = f32(f32(cut - lo) / f32(hi - lo))
                    if sp is not None:
                        low, up = S.subdivide(sp, d, 0)
                        sp = up if keep == "upper" else low
                    if cp is not None:
                        low, up = S.subdivide(cp, d, 0)
                        cp = up if keep == "upper" else low
                    lo, hi = (cut, hi) if keep == "upper" else (lo, cut)
            pieces.append([q, sp, cp])
        _curve_split(pieces, md, f32(a), f32(b), MAX_SUBDIVISIONS, backend)
    backend.end_curve()


def _curve_split(pieces, md, lo, hi, subdivisions, backend):
    """``Subdivider::samplingSplit`` for curves."""
    if md.culling:
        for q, sp, cp in pieces:
            if cp is not None and S.cull(cp) == S.CULL_TRIVIAL_REJECT:
                return
    rng = f32(hi - lo)
    step = rng
    needs = False
    for q, sp, cp in pieces:
        s, smin = S.curve_stepsize(md if q.vertex else None, sp, rng)
        step = min(step, s)
        if s < smin:
            needs = True
            break
    if needs and subdivisions > 0:
        mid = f32(f32(lo + hi) * f32(0.5))
        d = f32(f32(mid - lo) / rng)
        lower, upper = [], []
        for q, sp, cp in pieces:
            lsp = usp = lcp = ucp = None
            if sp is not None:
                lsp, usp = S.subdivide(sp, d, 0)
            if cp is not None:
                lcp, ucp = S.subdivide(cp, d, 0)
            lower.append([q, lsp, lcp])
            upper.append([q, usp, ucp])
        _curve_split(lower, md, lo, mid, subdivisions - 1, backend)
        _curve_split(upper, md, mid, hi, subdivisions - 1, backend)
        return
    nu = 1 + int(f32(rng / step))
    backend.grid1(nu, lo, hi)
    backend.mesh1(0, nu)


# --- surfaces -------------------------------------------------------------------------

@dataclass
class Cell:
    """A rectangle of the domain being subdivided, and its maps' sampling points."""

    s0: f32
    s1: f32
    t0: f32
    t1: f32
    sides: dict                 # bottom/right/top/left -> (n, 2) samples or None
    patches: list               # [quilt, spts or None, cpts or None]


def _cut_patch(pts, lo, hi, a, b, axis):
    """The part [a, b] of Bezier points spanning [lo, hi] along ``axis``."""
    if pts is None:
        return None
    if a != lo:
        d = f32(f32(a - lo) / f32(hi - lo))
        _, pts = S.subdivide(pts, d, axis)
        lo = a
    if b != hi:
        d = f32(f32(b - lo) / f32(hi - lo))
        pts, _ = S.subdivide(pts, d, axis)
    return pts


def load_cell(quilts, md, a0, b0, a1, b1, backend):
    """``Quilt::downloadAll`` plus the ``Patchlist`` of the cell [a0, b0] x [a1, b1]."""
    patches = []
    maps = []
    for q in quilts:
        i = q.segment(q.sbreaks, a0)
        j = q.segment(q.tbreaks, a1)
        pts = q.pts[i, j]
        slo, shi = q.sbreaks[i], q.sbreaks[i + 1]
        tlo, thi = q.tbreaks[j], q.tbreaks[j + 1]
        maps.append((q.target, slo, shi, tlo, thi, pts))
        sp = S.transform(pts, md.smat, q.rational) if (q.vertex and md.range_sampling) else None
        cp = S.transform(pts, md.cmat, q.rational) if (q.vertex and md.culling) else None
        sp = _cut_patch(_cut_patch(sp, slo, shi, a0, b0, 0), tlo, thi, a1, b1, 1)
        cp = _cut_patch(_cut_patch(cp, slo, shi, a0, b0, 0), tlo, thi, a1, b1, 1)
        patches.append([q, sp, cp])
    backend.maps2(maps)
    return patches


def cell_rates(cell: Cell, md) -> S.PatchRates:
    """``Patchlist::getstepsize`` of a cell: the step sizes of all its maps combined."""
    rs, rt = f32(cell.s1 - cell.s0), f32(cell.t1 - cell.t0)
    rates = [S.patch_rates(md if q.vertex else None, sp, rs, rt) for q, sp, cp in cell.patches]
    return S.combine(rates, rs, rt)


def tessellate_sides(cell: Cell, r: S.PatchRates) -> None:
    """``Subdivider::tessellation``: sample the edges not sampled yet."""
    sd = cell.sides
    if sd["bottom"] is None:
        sd["bottom"] = slicer.edge("bottom", cell.t0, cell.s0, cell.s1, r.side[0][0])
    if sd["right"] is None:
        sd["right"] = slicer.edge("right", cell.s1, cell.t0, cell.t1, r.side[1][1])
    if sd["top"] is None:
        sd["top"] = slicer.edge("top", cell.t1, cell.s1, cell.s0, r.side[0][1])
    if sd["left"] is None:
        sd["left"] = slicer.edge("left", cell.s0, cell.t1, cell.t0, r.side[1][0])


def _cut_edge(pts, axis, value):
    """Split sampled edge points at ``value`` of coordinate ``axis`` (a vertex there)."""
    c = pts[:, axis]
    inc = c[-1] >= c[0]
    below = (c < value) if inc else (c > value)
    k = int(np.argmin(below)) if not below.all() else len(c)
    if k < len(c) and c[k] == value:
        first, second = pts[:k + 1], pts[k:]
    else:
        p, q = pts[k - 1], pts[k]
        w = f32(f32(value - p[axis]) / f32(q[axis] - p[axis]))
        m = (p + (q - p) * w).astype(f32)
        m[axis] = value
        first = np.vstack([pts[:k], m[None]])
        second = np.vstack([m[None], pts[k:]])
    return first, second


def split_cell(cell: Cell, param: int, mid):
    """``Subdivider::split`` + ``Patchlist(upper, param, mid)``: (lower, upper)."""
    lo = cell.s0 if param == 0 else cell.t0
    hi = cell.s1 if param == 0 else cell.t1
    d = f32(f32(mid - lo) / f32(hi - lo))
    lp, up = [], []
    for q, sp, cp in cell.patches:
        ls = us = lc = uc = None
        if sp is not None:
            ls, us = S.subdivide(sp, d, param)
        if cp is not None:
            lc, uc = S.subdivide(cp, d, param)
        lp.append([q, ls, lc])
        up.append([q, us, uc])
    sd = cell.sides
    if param == 0:
        b1, b2 = _cut_edge(sd["bottom"], 0, mid) if sd["bottom"] is not None else (None, None)
        t1, t2 = _cut_edge(sd["top"], 0, mid) if sd["top"] is not None else (None, None)
        # top runs s1 -> s0: its first part belongs to the upper cell
        lower = Cell(cell.s0, mid, cell.t0, cell.t1,
                     {"bottom": b1, "right": None, "top": t2, "left": sd["left"]}, lp)
        upper = Cell(mid, cell.s1, cell.t0, cell.t1,
                     {"bottom": b2, "right": sd["right"], "top": t1, "left": None}, up)
    else:
        r1, r2 = _cut_edge(sd["right"], 1, mid) if sd["right"] is not None else (None, None)
        l1, l2 = _cut_edge(sd["left"], 1, mid) if sd["left"] is not None else (None, None)
        lower = Cell(cell.s0, cell.s1, cell.t0, mid,
                     {"bottom": sd["bottom"], "right": r1, "top": None, "left": l2}, lp)
        upper = Cell(cell.s0, cell.s1, mid, cell.t1,
                     {"bottom": None, "right": r2, "top": sd["top"], "left": l1}, up)
    return lower, upper


def sampling_split(cell: Cell, md, display, subdivisions, param, backend, region=None):
    """``Subdivider::samplingSplit`` for one rectangle (``region`` for trimmed cells)."""
    if md.culling:
        for q, sp, cp in cell.patches:
            if cp is not None and S.cull(cp) == S.CULL_TRIVIAL_REJECT:
                return
    r = cell_rates(cell, md)
    tessellate_sides(cell, r)
    if display == "outline_patch":
        if region is None:
            # Subdivider::outline: each arc as a line strip, in reverse order.
            ops = [("line", cell.sides[k][::-1]) for k in ("bottom", "left", "top", "right")]
            backend.ops(ops)
        else:
            region.outline(cell, backend)
        return
    if r.needs[0] and subdivisions > 0:
        param = 1 - param
        lo = cell.s0 if param == 0 else cell.t0
        hi = cell.s1 if param == 0 else cell.t1
        mid = f32(f32(lo + hi) * f32(0.5))
        lower, upper = split_cell(cell, param, mid)
        sampling_split(lower, md, display, subdivisions - 1, param, backend, region)
        sampling_split(upper, md, display, subdivisions - 1, param, backend, region)
        return
    q0 = cell.patches[0][0]
    uorder, vorder = q0.pts.shape[2], q0.pts.shape[3]
    ops = []
    if region is None:
        slicer.slice_rect(cell.sides, r.step[0], r.step[1], uorder == 2, vorder == 2, ops)
    else:
        region.slice(cell, r.step[0], r.step[1], uorder == 2, vorder == 2, ops)
    backend.ops(ops)


def draw_surface(quilts, md, display, domain_rates, backend, trims=None) -> None:
    """``Subdivider::drawSurfaces`` for the maps of one gluBeginSurface/gluEndSurface.

    Parameters
    ----------
    quilts : list of Quilt
    md : sampling.MapDesc
    display : {"fill", "outline_polygon", "outline_patch"}
    domain_rates : (float, float) or None
        (GLU_U_STEP, GLU_V_STEP) when GLU_DOMAIN_DISTANCE is the sampling method.
    backend : output backend
    trims : trim.Region or None

    Returns
    -------
    int
        0, or the GLU NURBS error number of bad trim loops (nothing is drawn).
    """
    sb = merged_breaks(quilts, 0)
    tb = merged_breaks(quilts, 1)
    if len(sb) < 2 or len(tb) < 2:
        return 0
    if md.culling:
        for q in quilts:
            if q.vertex and S.cull(S.transform(q.pts, md.cmat, q.rational)) == S.CULL_TRIVIAL_REJECT:
                return 0
    if trims is not None:
        err = trims.prepare(quilts, md, sb, tb)
        if err:
            return err
    wire = display != "fill"
    backend.begin_surface(wire, wire)
    if trims is None and domain_rates is not None and display != "outline_patch":
        for i in range(len(sb) - 1):
            for j in range(len(tb) - 1):
                load_cell(quilts, md, sb[i], sb[i + 1], tb[j], tb[j + 1], backend)
                nu = max(int(f32(f32(domain_rates[0]) * f32(sb[i + 1] - sb[i]))), 1)
                nv = max(int(f32(f32(domain_rates[1]) * f32(tb[j + 1] - tb[j]))), 1)
                backend.ops([("grid", sb[i], sb[i + 1], nu, tb[j + 1], tb[j], nv),
                             ("mesh", 0, nu, 0, nv)])
        backend.end_surface()
        return 0
    for i in range(len(sb) - 1):
        for j in range(len(tb) - 1):
            a0, b0, a1, b1 = sb[i], sb[i + 1], tb[j], tb[j + 1]
            status, fixed = ("full", {}) if trims is None else trims.classify(a0, b0, a1, b1)
            if status == "empty":
                continue
            patches = load_cell(quilts, md, a0, b0, a1, b1, backend)
            sides = {"bottom": None, "right": None, "top": None, "left": None}
            sides.update(fixed)
            cell = Cell(a0, b0, a1, b1, sides, patches)
            sampling_split(cell, md, display, MAX_SUBDIVISIONS, 0, backend,
                           None if status == "full" else trims)
    backend.end_surface()
    return 0
