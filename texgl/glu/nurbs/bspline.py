"""Knot vectors and the conversion of B-splines to Bezier segments.

libGLU checks a knot vector before it accepts a curve or surface
(internals/knotvector.cc, ``Knotvector::validate``) and then converts every
B-spline into its Bezier pieces by knot insertion (internals/tobezier.cc,
``Splinespec``).  The checks and their GLU_NURBS_ERRORn numbers follow
knotvector.cc; the conversion is Boehm's knot insertion (any exact method
gives the same Bezier points up to rounding).

A *breakpoint* is a distinct knot of the valid range
``[knots[order - 1], knots[n]]`` (n control points); every interval between
consecutive breakpoints is one Bezier segment of ``order`` control points.
"""

from __future__ import annotations

import numpy as np

#: libGLU's MAXORDER (internals/defines.h).
MAX_ORDER = 24
#: knotvector.cc: knots closer than this count as one (multiplicity).
KNOT_TOLERANCE = 1.0e-5


def validate(knots: np.ndarray, order: int) -> int:
    """The GLU NURBS error number of a knot vector, 0 when it is valid.

    Parameters
    ----------
    knots : numpy.ndarray
        float32 (m,) knot values.
    order : int
        The spline order (degree + 1), ``m - n`` for n control points.

    Returns
    -------
    int
        1 order unsupported, 2 too few knots, 3 empty valid range,
        4 decreasing knots, 5 a multiplicity above the order (knotvector.cc's
        order of checks), or 0.
    """
    m = knots.shape[0]
    if order < 1 or order > MAX_ORDER:
        return 1
    if m < 2 * order:
        return 2
    if knots[m - order] == knots[order - 1]:
        return 3
    if np.any(np.diff(knots) < 0):
        return 4
    # Multiplicity of the knots between the first and the last (knotvector.cc
    # counts runs from the end and ignores the first knot).
    run = 1
    for i in range(m - 1, 0, -1):
        if knots[i] - knots[i - 1] < KNOT_TOLERANCE:
            run += 1
            continue
        if run > order:
            return 5
        run = 1
    if run > order:
        return 5
    return 0


def to_bezier(knots: np.ndarray, points: np.ndarray, order: int):
    """The Bezier segments of a B-spline along the first axis of ``points``.

    Parameters
    ----------
    knots : numpy.ndarray
        (n + order,) non-decreasing knots.
    points : numpy.ndarray
        (n, ...) control points (homogeneous coordinates stay as given: a
        rational spline's Bezier points are those of its homogeneous form).
    order : int

    Returns
    -------
    breakpoints : numpy.ndarray
        float64 (s + 1,) the distinct knots of the valid range.
    segments : numpy.ndarray
        float64 (s, order, ...) Bezier control points of each segment.
    """
    k = [float(x) for x in knots]
    p = order - 1
    pts = list(np.asarray(points, np.float64))
    n = len(pts)
    lo, hi = k[p], k[n]
    breaks = sorted(set(x for x in k[p:n + 1] if lo <= x <= hi))
    # Insert every breakpoint until its multiplicity is ``order``: the control
    # polygon is then the Bezier segments back to back (Boehm's insertion).
    for b in breaks:
        for _ in range(order - k.count(b)):
            n = len(pts)
            j = max(i for i in range(p, n) if k[i] <= b and k[i] < k[i + 1])
            new = pts[:j - p + 1]
            for i in range(j - p + 1, j + 1):
                a = (b - k[i]) / (k[i + p] - k[i])
                new.append((1.0 - a) * pts[i - 1] + a * pts[i])
            new.extend(pts[j:])
            pts = new
            k.insert(j + 1, b)
    segs = []
    for a, b in zip(breaks[:-1], breaks[1:]):
        i = next(i for i in range(len(k) - 1) if k[i] == a and k[i + 1] == b)
        segs.append(np.stack(pts[i - p:i + 1]))
    shape = (0, order) + np.asarray(points).shape[1:]
    return np.asarray(breaks, np.float64), (np.stack(segs) if segs else np.zeros(shape))
