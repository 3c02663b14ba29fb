"""Sampling rates: how finely libGLU tessellates a Bezier curve or patch.

Follows SGI's libnurbs (Mesa's libGLU): internals/mapdesc.cc and
mapdescv.cc (``Mapdesc::calcPartialVelocity``, ``project``,
``subdivide``, ``clipbits``), internals/curve.cc (``Curve::getstepsize``),
internals/patch.cc (``Patch::getstepsize``, ``Patchspec::getstepsize``,
``singleStep``), curvelist.cc/patchlist.cc (the minimum over the maps of one
call), and interface/glrenderer.cc (``loadSamplingMatrix``: the modelview x
projection product with x and y scaled by half the viewport and z dropped, so
that projected control-point distances are in pixels).

libnurbs computes in ``float`` (its REAL); so does this module, because step
counts are truncations (``1 + (int)(range / stepsize)``) that a double
computation would sometimes round the other way.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

f32 = np.float32

# internals/nurbsconsts.h sampling methods.
N_NOSAMPLING = 0
N_FIXEDRATE = 3
N_DOMAINDISTANCE = 2
N_PARAMETRICDISTANCE = 5
N_PATHLENGTH = 6
N_SURFACEAREA = 7
N_OBJECTSPACE_PARA = 8
N_OBJECTSPACE_PATH = 9

CULL_TRIVIAL_REJECT, CULL_TRIVIAL_ACCEPT, CULL_ACCEPT = 0, 1, 2


@dataclass
class MapDesc:
    """The sampling properties of the vertex maps (libnurbs' Mapdesc).

    Every vertex map (GL_MAP1/2_VERTEX_3/4) of a renderer shares these; the
    other maps have ``N_NOSAMPLING`` and never refine the tessellation.
    """

    method: int = N_PATHLENGTH
    pixel_tolerance: float = 50.0        # GLU_SAMPLING_TOLERANCE
    error_tolerance: float = 0.5         # GLU_PARAMETRIC_TOLERANCE
    s_steps: float = 100.0               # GLU_U_STEP (maxsrate, maxrate)
    t_steps: float = 100.0               # GLU_V_STEP (maxtrate)
    culling: bool = False
    smat: np.ndarray = field(default_factory=lambda: np.eye(4, dtype=f32))
    cmat: np.ndarray = field(default_factory=lambda: np.eye(4, dtype=f32))

    @property
    def range_sampling(self) -> bool:
        """``Mapdesc::isRangeSampling``: a method computed from the control points."""
        return self.method in (N_PARAMETRICDISTANCE, N_PATHLENGTH, N_SURFACEAREA,
                               N_OBJECTSPACE_PARA, N_OBJECTSPACE_PATH)


def sampling_matrices(modelview, projection, viewport):
    """libGLU's (sampling, culling) matrices from GL's matrices and viewport.

    Parameters
    ----------
    modelview, projection : array_like
        16 floats each, column-major as glGetFloatv returns them.
    viewport : array_like
        (x, y, width, height).

    Returns
    -------
    smat, cmat : numpy.ndarray
        float32 (4, 4) matrices for row vectors (``p @ m``), as
        glrenderer.cc's ``loadSamplingMatrix`` and ``loadCullingMatrix``.
    """
    m1 = np.asarray(modelview, f32).reshape(4, 4)      # rows = GL columns
    m2 = np.asarray(projection, f32).reshape(4, 4)
    vmat = np.empty((4, 4), f32)
    for i in range(4):                                   # multmatrix4d, in float
        for j in range(4):
            vmat[i, j] = (m1[i, 0] * m2[0, j] + m1[i, 1] * m2[1, j]
                          + m1[i, 2] * m2[2, j] + m1[i, 3] * m2[3, j])
    xsize = f32(0.5 * float(viewport[2]))
    ysize = f32(0.5 * float(viewport[3]))
    smat = vmat.copy()
    smat[:, 0] = vmat[:, 0] * xsize
    smat[:, 1] = vmat[:, 1] * ysize
    smat[:, 2] = 0.0
    return smat, vmat


def transform(points: np.ndarray, mat: np.ndarray, rational: bool) -> np.ndarray:
    """Control points (..., 3 or 4) to homogeneous sampling/culling space (..., 4).

    A non-rational point gets w = 1 (``xformNonrational``), a rational one
    is multiplied as it is (``xformRational``).
    """
    p = np.asarray(points, f32)
    if not rational:
        p = np.concatenate([p[..., :3], np.ones(p.shape[:-1] + (1,), f32)], axis=-1)
    return (p @ mat).astype(f32)


def project(h: np.ndarray):
    """``Mapdesc::project``: divide by w; None when the w's signs differ."""
    w = h[..., 3]
    s = np.sign(w.reshape(-1)[0])
    if np.any(np.sign(w) != s):
        return None
    with np.errstate(divide="ignore", invalid="ignore"):
        return (h[..., :3] / w[..., None]).astype(f32)


def subdivide(pts: np.ndarray, d, axis: int):
    """de Casteljau split at fraction ``d`` along ``axis``: (lower, upper).

    ``Mapdesc::subdivide`` (float arithmetic, ``p * (1 - d) + q * d``).
    """
    d = f32(d)
    md = f32(1.0) - d
    a = np.moveaxis(np.asarray(pts, f32), axis, 0).copy()
    n = a.shape[0]
    lower = np.empty_like(a)
    upper = np.empty_like(a)
    for r in range(n):
        lower[r] = a[0]
        upper[n - 1 - r] = a[n - 1 - r]
        a[: n - 1 - r] = (a[: n - 1 - r] * md + a[1: n - r] * d).astype(f32)
    upper[0] = a[0]
    return np.moveaxis(lower, 0, axis), np.moveaxis(upper, 0, axis)


def curve_velocity(p: np.ndarray, partial: int, rng) -> f32:
    """``calcPartialVelocity`` of a curve: the largest |partial derivative|."""
    t = np.asarray(p, f32)
    for _ in range(partial):
        t = (t[1:] - t[:-1]).astype(f32)
    mag = np.sum(t * t, axis=-1, dtype=f32)
    n = p.shape[0]
    fac = f32(1.0)
    inv = f32(1.0) / f32(rng)
    for k in range(n - 1, n - 1 - partial, -1):
        fac = f32(fac * f32(f32(k) * inv))
    return f32(fac * np.sqrt(f32(mag.max() if mag.size else 0.0)))


def patch_velocity(p: np.ndarray, sp: int, tp: int, srange, trange, side: int):
    """``calcPartialVelocity`` of a patch: (max, (edge0, edge1)).

    ``side`` 0 gives the largest magnitudes along the first and last columns
    (t = first, last), 1 along the first and last rows, -1 neither.
    """
    t = np.asarray(p, f32)
    for _ in range(sp):
        t = (t[1:] - t[:-1]).astype(f32)
    for _ in range(tp):
        t = (t[:, 1:] - t[:, :-1]).astype(f32)
    mag = np.sum(t * t, axis=-1, dtype=f32)
    nrows, ncols = p.shape[0], p.shape[1]
    fac = f32(1.0)
    invs, invt = f32(1.0) / f32(srange), f32(1.0) / f32(trange)
    for s in range(nrows - 1, nrows - 1 - sp, -1):
        fac = f32(fac * f32(f32(s) * invs))
    for s in range(ncols - 1, ncols - 1 - tp, -1):
        fac = f32(fac * f32(f32(s) * invt))
    dist = (f32(0.0), f32(0.0))
    if side == 0:
        dist = (f32(fac * np.sqrt(mag[:, 0].max())), f32(fac * np.sqrt(mag[:, -1].max())))
    elif side == 1:
        dist = (f32(fac * np.sqrt(mag[0, :].max())), f32(fac * np.sqrt(mag[-1, :].max())))
    return f32(fac * np.sqrt(f32(mag.max()))), dist


def _fixed(rng, rate):
    """``Patchspec::getstepsize`` / ``Curve::setstepsize``: range / rate samples."""
    rng = f32(rng)
    step = f32(rng / f32(rate)) if rate >= 1.0 else rng
    return abs(step)


# --- curves ---------------------------------------------------------------------------

def curve_stepsize(md: MapDesc, spts, rng):
    """(stepsize, minstepsize) of one curve segment (``Curve::getstepsize``).

    Parameters
    ----------
    md : MapDesc or None
        None for a map that is not a vertex map (no sampling).
    spts : numpy.ndarray or None
        float32 (order, 4) control points in sampling space.
    rng : float
        The segment's parameter range.
    """
    rng = f32(rng)
    if md is None:
        return rng, rng                      # setstepsize(maxrate = 0)
    if md.method == N_FIXEDRATE:
        s = _fixed(rng, md.s_steps)
        return s, s
    if md.method == N_DOMAINDISTANCE:
        s = _fixed(rng, f32(md.s_steps) * rng)
        return s, s
    tmp = project(spts)
    if tmp is None:
        s = _fixed(rng, md.s_steps)
        return s, s
    t = f32(md.pixel_tolerance)
    minstep = f32(rng / f32(md.s_steps)) if md.s_steps > 0 else f32(0.0)
    if md.method == N_PARAMETRICDISTANCE:
        d = curve_velocity(tmp, 2, rng)
        return (f32(np.sqrt(f32(f32(8.0) * t / d))) if d > 0 else rng), minstep
    if md.method == N_PATHLENGTH:
        d = curve_velocity(tmp, 1, rng)
        return (f32(t / d) if d > 0 else rng), minstep
    s = _fixed(rng, md.s_steps)              # object-space methods: maxrate
    return s, s


# --- patches --------------------------------------------------------------------------

@dataclass
class PatchRates:
    """A patch's (or patch list's) rates: ``Patchspec`` stepsize, sidesteps."""

    step: list
    side: list                      # side[param] = [sidestep0, sidestep1]
    needs: list                     # needsSubdivision per param


def _single(rng):
    """``Patchspec::singleStep``: one step over the whole range."""
    r = abs(f32(rng))
    return r, [r, r]


def patch_rates(md: MapDesc, spts, srange, trange) -> PatchRates:
    """``Patch::getstepsize`` for one patch.

    Parameters
    ----------
    md : MapDesc or None
        None for a map that is not a vertex map.
    spts : numpy.ndarray or None
        float32 (uorder, vorder, 4) control points in sampling space.
    srange, trange : float
    """
    rs, rt = f32(srange), f32(trange)
    minstep = [f32(0.0), f32(0.0)]
    if md is None or not (md.range_sampling or md.method in (N_FIXEDRATE, N_DOMAINDISTANCE)):
        (s0, ss0), (s1, ss1) = _single(rs), _single(rt)
        return PatchRates([s0, s1], [ss0, ss1], [False, False])
    if md.method == N_FIXEDRATE:
        s0, s1 = _fixed(rs, md.s_steps), _fixed(rt, md.t_steps)
        return PatchRates([s0, s1], [[s0, s0], [s1, s1]], [False, False])
    if md.method == N_DOMAINDISTANCE:
        s0 = _fixed(rs, f32(md.s_steps) * rs)
        s1 = _fixed(rt, f32(md.t_steps) * rt)
        return PatchRates([s0, s1], [[s0, s0], [s1, s1]], [False, False])
    tmp = project(spts)
    if tmp is None:
        s0, s1 = _fixed(rs, md.s_steps), _fixed(rt, md.t_steps)
        return PatchRates([s0, s1], [[s0, s0], [s1, s1]], [s0 < s0, s1 < s1])
    t1 = f32(md.pixel_tolerance)
    minstep = [f32(rs / f32(md.s_steps)) if md.s_steps > 0 else f32(0.0),
               f32(rt / f32(md.t_steps)) if md.t_steps > 0 else f32(0.0)]
    step = [None, None]
    side = [None, None]
    if md.method in (N_PARAMETRICDISTANCE, N_OBJECTSPACE_PARA):
        t2 = f32(md.error_tolerance)
        ss, ssv = patch_velocity(tmp, 2, 0, rs, rt, 0)
        st, _ = patch_velocity(tmp, 1, 1, rs, rt, -1)
        tt, ttv = patch_velocity(tmp, 0, 2, rs, rt, 1)
        ss, st, tt = abs(ss), abs(st), abs(tt)
        sq = lambda x: f32(np.sqrt(f32(x)))   # noqa: E731
        if ss != 0 and tt != 0:
            ttq, ssq = sq(ss), sq(tt)
            ds = sq(f32(4) * t2 * ttq / (ss * ttq + st * ssq))
            dt = sq(f32(4) * t2 * ssq / (tt * ssq + st * ttq))
            scut = f32(2) * t2 / (rs * rs)
            tcut = f32(2) * t2 / (rt * rt)
            step = [min(ds, rs) if ds < rs else rs, dt if dt < rt else rt]
            side = [[sq(f32(2) * t2 / ssv[0]) if ssv[0] > scut else rs,
                     sq(f32(2) * t2 / ssv[1]) if ssv[1] > scut else rs],
                    [sq(f32(2) * t2 / ttv[0]) if ttv[0] > tcut else rt,
                     sq(f32(2) * t2 / ttv[1]) if ttv[1] > tcut else rt]]
        elif ss != 0:
            x = rt * st
            ds = f32((sq(x * x + f32(8) * t2 * ss) - x) / ss)
            scut = f32(2) * t2 / (rs * rs)
            step = [ds if ds < rs else rs, None]
            side = [[sq(f32(2) * t2 / ssv[0]) if ssv[0] > scut else rs,
                     sq(f32(2) * t2 / ssv[1]) if ssv[1] > scut else rs], None]
            step[1], side[1] = _single(rt)
        elif tt != 0:
            x = rs * st
            dt = f32((sq(x * x + f32(8) * t2 * tt) - x) / tt)
            tcut = f32(2) * t2 / (rt * rt)
            step[0], side[0] = _single(rs)
            step[1] = dt if dt < rt else rt
            side[1] = [sq(f32(2) * t2 / ttv[0]) if ttv[0] > tcut else rt,
                       sq(f32(2) * t2 / ttv[1]) if ttv[1] > tcut else rt]
        else:
            if f32(4) * t2 > st * rs * rt:
                (step[0], side[0]), (step[1], side[1]) = _single(rs), _single(rt)
            else:
                area = f32(4) * t2 / st
                ds, dt = sq(area * rs / rt), sq(area * rt / rs)
                step = [ds if ds < rs else rs, dt if dt < rt else rt]
                side = [[rs, rs], [rt, rt]]
    elif md.method in (N_PATHLENGTH, N_OBJECTSPACE_PATH):
        ms, msv = patch_velocity(tmp, 1, 0, rs, rt, 0)
        mt, mtv = patch_velocity(tmp, 0, 1, rs, rt, 1)
        if ms != 0 and mt != 0:
            ds = f32(t1 / (f32(2) * ms))
            dt = f32(t1 / (f32(2) * mt))
            step = [ds if ds < rs else rs, dt if dt < rt else rt]
        elif ms != 0:
            step = [f32(t1 / ms) if t1 < ms * rs else rs, None]
        elif mt != 0:
            step = [None, f32(t1 / mt) if t1 < mt * rt else rt]
        if ms != 0:
            side[0] = [f32(t1 / msv[0]) if msv[0] * rs > t1 else rs,
                       f32(t1 / msv[1]) if msv[1] * rs > t1 else rs]
        else:
            step[0], side[0] = _single(rs)
        if mt != 0:
            side[1] = [f32(t1 / mtv[0]) if mtv[0] * rt > t1 else rt,
                       f32(t1 / mtv[1]) if mtv[1] * rt > t1 else rt]
        else:
            step[1], side[1] = _single(rt)
    else:                                   # surface area (disabled in libnurbs)
        (step[0], side[0]), (step[1], side[1]) = _single(rs), _single(rt)
    needs = [bool(step[0] < minstep[0]), bool(step[1] < minstep[1])]
    return PatchRates(step, side, needs)


def combine(rates: list, srange, trange) -> PatchRates:
    """``Patchlist::getstepsize``: the minimum over the patches of one cell.

    ``needs`` carries libnurbs' ``Patchlist::needsSamplingSubdivision``
    faithfully: both flags are taken from the patches' *s* flags (patchlist.cc
    ORs ``pspec[0].needsSubdivision`` into both), so only an s shortfall
    subdivides.
    """
    rs, rt = abs(f32(srange)), abs(f32(trange))
    step = [rs, rt]
    side = [[rs, rs], [rt, rt]]
    need_s = False
    for r in rates:
        for k in range(2):
            step[k] = min(step[k], r.step[k])
            side[k] = [min(side[k][0], r.side[k][0]), min(side[k][1], r.side[k][1])]
        need_s = need_s or r.needs[0]
    return PatchRates(step, side, [need_s, need_s])


def clipbits(h: np.ndarray, inhcoords: int = 3) -> np.ndarray:
    """``Mapdesc::clipbits`` of homogeneous points (..., 4): a bit per half-space."""
    w = h[..., 3]
    bits = np.zeros(w.shape, np.int64)
    pos = w > 0
    for k in range(inhcoords):
        x = h[..., k]
        lo = np.where(pos, x >= -w, x >= w)
        hi = np.where(pos, x <= w, x <= -w)
        bits |= lo.astype(np.int64) << (2 * k)
        bits |= hi.astype(np.int64) << (2 * k + 1)
    mask = (1 << (2 * inhcoords)) - 1
    return np.where(w == 0, mask, bits)


def cull(h: np.ndarray) -> int:
    """``Mapdesc::cullCheck`` of culling-space points: a CULL_* code."""
    bits = clipbits(h).reshape(-1)
    mask = 63
    outbits = int(np.bitwise_or.reduce(bits))
    inbits = int(np.bitwise_and.reduce(bits))
    if outbits != mask:
        return CULL_TRIVIAL_REJECT
    if inbits == mask:
        return CULL_TRIVIAL_ACCEPT
    return CULL_ACCEPT
