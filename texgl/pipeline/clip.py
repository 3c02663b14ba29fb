"""Homogeneous clipping against the view volume and user clip planes (spec 2.12).

The view volume is -w <= x, y, z <= w (spec 2.12).  A vertex is inside a plane
(a, b, c, d) when a x + b y + c z + d w >= 0; user clip planes (glClipPlane)
arrive here already expressed in clip space.  Varyings are interpolated
linearly in clip space (spec 2.12, "the value of t is used in computing ...
all associated data"); perspective-correct interpolation later happens in the
rasterizer (spec 3.5.1 / 2.14.8).

Conformance target is softpipe, i.e. Mesa's gallium draw module:

* ``draw_cliptest_tmp.h`` computes one outcode bit per plane with
  ``!(dist >= 0)`` (so NaN counts as outside).  Bit order, which is also the
  clipping order: 0: x <= w, 1: x >= -w, 2: y <= w, 3: y >= -w, 4: z >= -w
  (near), 5: z <= w (far), 6..: user planes in plane-number order.
* **No guard band for softpipe.**  ``draw_set_driver_clipping`` (the only way
  to enable ``guard_band_xy``, which would test x/y against 2w instead of w)
  is called by llvmpipe and some hardware drivers, never by softpipe
  (``sp_context.c``); so softpipe clips x and y exactly at +-w and so do we.
* ``draw_pipe_clip.c``: a primitive whose vertices are all inside is passed
  through untouched; one whose vertices are all outside one same plane is
  dropped (trivial reject); the rest are clipped, triangles polygon-wise
  against the planes in the OR of their outcodes (``do_clip_tri``), lines by
  moving the endpoints (``do_clip_line``, a Liang-Barsky scheme); points
  survive only if their outcode is zero.  The per-edge interpolation rule
  and the edge-flag rules are described in ``texgl/pipeline/kernels/clip.py``.

The front end runs these rules in kernels/primitives.py (and, for the
triangles that straddle a plane, kernels/clip.py); the functions here run
the same kernels on their own.

Mesa does all of this in float32; we use float64 clip coordinates (the
pipeline's convention), so created vertices agree with Mesa's to within
float32 rounding and a vertex within float32 rounding of a plane may fall on
the other side of it.

w <= 0 (points behind the eye) needs no special case: such a vertex fails
x <= w or x >= -w (both together force w >= 0), so it is clipped like any
outside vertex.  Two deliberate deviations, both for input Mesa can only turn
into inf/NaN window coordinates: primitives with a non-finite clip coordinate
are dropped (Mesa drops them too, except a w = +inf vertex that passes every
test), and so are primitives keeping a vertex with w <= 0 after clipping
(only possible at the clip-space origin, from a singular transform).
"""

from __future__ import annotations

import numpy as np

from .kernels import primitives as K

#: The six view-volume planes in Mesa's outcode/clipping order (spec 2.12).
VIEW_VOLUME_PLANES = np.array(
    [
        [-1.0, 0.0, 0.0, 1.0],  # x <= w
        [1.0, 0.0, 0.0, 1.0],  # x >= -w
        [0.0, -1.0, 0.0, 1.0],  # y <= w
        [0.0, 1.0, 0.0, 1.0],  # y >= -w
        [0.0, 0.0, 1.0, 1.0],  # z >= -w (near)
        [0.0, 0.0, -1.0, 1.0],  # z <= w (far)
    ],
    np.float64,
)

MAX_USER_PLANES = 6


def _prepare(clip, planes):
    """Contiguous clip coordinates and all planes (the view volume's, then the user's)."""
    clip = np.ascontiguousarray(clip, np.float64)
    if clip.ndim != 2 or clip.shape[1] != 4:
        raise ValueError(f"clip must have shape (n, 4), got {clip.shape}")
    if planes is None or len(planes) == 0:
        return clip, VIEW_VOLUME_PLANES
    planes = np.asarray(planes, np.float64).reshape(-1, 4)
    if planes.shape[0] > MAX_USER_PLANES:
        raise ValueError(f"at most {MAX_USER_PLANES} user clip planes, got {planes.shape[0]}")
    return clip, np.ascontiguousarray(np.vstack([VIEW_VOLUME_PLANES, planes]))


def _used_vertices(n, clip2, attrs2, prims):
    """Keep only the created vertices the primitives refer to (a vertex made by one
    plane may be cut away by a later one); input vertices keep their indices."""
    if clip2.shape[0] == n:
        return clip2, attrs2, prims
    created = prims >= n
    used = np.zeros(clip2.shape[0] - n, np.bool_)
    used[prims[created] - n] = True
    remap = np.cumsum(used) - 1
    prims = prims.copy()
    prims[created] = n + remap[prims[created] - n]
    keep = np.concatenate([np.ones(n, np.bool_), used])
    return clip2[keep], attrs2[keep], prims


def _as_attrs(attrs, n):
    attrs = np.ascontiguousarray(attrs, np.float32)
    if attrs.ndim == 1:
        attrs = attrs.reshape(n, -1)
    if attrs.shape[0] != n:
        raise ValueError(f"attrs has {attrs.shape[0]} rows for {n} vertices")
    return attrs


def clip_triangles(clip, attrs, tris, planes=None, edge_flags=None) -> tuple:
    """Clip triangles against the view volume and user clip planes (spec 2.12).

    Parameters
    ----------
    clip : ndarray of float64, shape (n, 4)
        Clip coordinates (xc, yc, zc, wc).
    attrs : ndarray of float32, shape (n, k)
        Varyings (``fragments.VaryingLayout``), interpolated linearly in clip
        space at new vertices.
    tris : ndarray of int32, shape (m, 3)
        Vertex indices of each triangle, in the order given by primitive
        assembly (the winding is kept).
    planes : ndarray of float64, shape (p, 4), optional
        Up to 6 enabled user clip planes, in clip space, in plane-number order;
        a point is inside when dot(plane, clip) >= 0.
    edge_flags : ndarray of bool, shape (m, 3), optional
        Flag of edge i (vertex i -> vertex i+1 mod 3) for polygon modes LINE
        and POINT (in POINT mode flag i shows vertex i).  Defaults to all True.

    Returns
    -------
    clip2 : ndarray of float64, shape (n + v, 4)
        ``vstack(clip, new vertices)``; input vertices keep their indices.
        When no vertex is created this is ``clip`` itself (not a copy).
    attrs2 : ndarray of float32, shape (n + v, k)
        Likewise for the varyings.
    tris2 : ndarray of int32, shape (m2, 3)
        Output triangles, in input primitive order.  A triangle entirely
        inside is passed through with its vertex indices unchanged.  A clipped
        triangle's polygon p0 .. p(q-1) (p0 is input vertex 0 when that vertex
        is inside, otherwise the first vertex created after it along the
        boundary) becomes the fan (p[i-1], p[i], p0), i = 2 .. q-1: Mesa's order
        for the last-vertex provoking convention, so p0 is the *last* vertex
        of every sub-triangle.  The winding is that of the input.
    src : ndarray of int32, shape (m2,)
        Input triangle of each output triangle (non-decreasing).
    edge_flags2 : ndarray of bool, shape (m2, 3)
        Output edge flags.  Kept parts of input edges keep their flag; edges
        along a view-volume plane are hidden and edges along a user plane are
        shown (Mesa, following NVIDIA); fan diagonals are hidden.
    """
    clip, all_planes = _prepare(clip, planes)
    n = clip.shape[0]
    attrs = _as_attrs(attrs, n)
    tris = np.ascontiguousarray(tris, np.int64).reshape(-1, 3)
    m = tris.shape[0]
    if edge_flags is None:
        edge_flags = np.ones((m, 3), np.bool_)
    else:
        edge_flags = np.ascontiguousarray(edge_flags, np.bool_).reshape(m, 3)
    with np.errstate(all="ignore"):
        clip2, attrs2, tris2, flags2, src = K.clip_triangles(clip, attrs, tris, edge_flags,
                                                              all_planes)
    if clip2.shape[0] == n:
        clip2, attrs2 = clip, attrs
    clip2, attrs2, tris2 = _used_vertices(n, clip2, attrs2, tris2)
    return clip2, attrs2, tris2.astype(np.int32), src.astype(np.int32), flags2


def clip_lines(clip, attrs, lines, planes=None) -> tuple:
    """Clip line segments against the view volume and user clip planes (spec 2.12).

    Mesa's ``do_clip_line``: for every plane an endpoint is outside of, the
    parameter t = d_out / (d_out - d_in) is measured from that endpoint; each
    endpoint moves by the largest such t, and the segment is dropped when the
    two moves add up to 1 or more.  An endpoint that was outside is replaced
    by a new vertex, even if only one plane moved it.

    Parameters
    ----------
    clip : ndarray of float64, shape (n, 4)
        Clip coordinates.
    attrs : ndarray of float32, shape (n, k)
        Varyings, interpolated linearly in clip space.
    lines : ndarray of int32, shape (m, 2)
        Vertex indices of each segment (direction is kept).
    planes : ndarray of float64, shape (p, 4), optional
        Up to 6 user clip planes in clip space (see :func:`clip_triangles`).

    Returns
    -------
    clip2, attrs2 : ndarray
        Input vertices followed by the new endpoints (``clip``/``attrs``
        themselves when none is created).
    lines2 : ndarray of int32, shape (m2, 2)
        Surviving segments in input order.
    src : ndarray of int32, shape (m2,)
        Input segment of each output segment.
    """
    clip, all_planes = _prepare(clip, planes)
    n = clip.shape[0]
    attrs = _as_attrs(attrs, n)
    lines = np.ascontiguousarray(lines, np.int64).reshape(-1, 2)
    with np.errstate(all="ignore"):
        clip2, attrs2, lines2, src = K.clip_lines(clip, attrs, lines, all_planes)
    if clip2.shape[0] == n:
        clip2, attrs2 = clip, attrs
    return clip2, attrs2, lines2.astype(np.int32), src.astype(np.int32)


def clip_points(clip, points, planes=None) -> np.ndarray:
    """Point clipping (spec 2.12): a point survives only if its vertex is inside.

    Parameters
    ----------
    clip : ndarray of float64, shape (n, 4)
        Clip coordinates.
    points : ndarray of int32, shape (m,)
        Vertex index of each point.
    planes : ndarray of float64, shape (p, 4), optional
        Up to 6 user clip planes in clip space (see :func:`clip_triangles`).

    Returns
    -------
    ndarray of int32
        The vertex indices of the points kept, i.e. ``points[keep]`` in input
        order (equal to the positions kept when ``points`` is ``arange(n)``).
        Wide points are clipped by their centre, as in softpipe (no guard band
        for points: ``clip_point`` in draw_pipe_clip.c).
    """
    clip, all_planes = _prepare(clip, planes)
    points = np.ascontiguousarray(points, np.int32).reshape(-1)
    with np.errstate(all="ignore"):
        _, outcode, unusable = K.outcodes(clip, all_planes)
    keep = (outcode[points] == 0) & ~unusable[points]
    return points[keep]
