"""Numba kernel for polygon clipping of triangles (spec 2.12).

The Python side (``texgl/pipeline/clip.py``) classifies triangles with
vectorised outcodes; only the triangles that straddle a plane reach this
kernel.  The kernel follows Mesa's gallium draw module
(``src/gallium/auxiliary/draw/draw_pipe_clip.c``, ``do_clip_tri`` and
``emit_poly``) so that the vertices it creates agree with softpipe's to within
float rounding:

* Sutherland-Hodgman, one plane at a time, in plane-index order, and only
  against the planes some vertex of the triangle is outside of.
* The walk starts at vertex 0 and visits edges (0,1), (1,2), (2,0), so the
  polygon is never rotated: when vertex 0 is inside it stays the polygon's
  first vertex.
* A new vertex on edge (prev, cur) is interpolated *from the vertex nearer the
  plane* (the smaller |distance|; on a tie, from the inside one), with
  t = |d_near| / (|d_near| + |d_far|) <= 1/2.
* Edge flags (polygon mode LINE/POINT): a vertex created where the boundary
  leaves the half-space starts an edge that runs along the clip plane; Mesa
  hides it for the six view-volume planes and shows it for user clip planes
  ("copying NVIDIA's behaviour").  A vertex created where the boundary comes
  back in starts the remainder of a cut edge and inherits that edge's flag.
* The polygon (p0 .. p[n-1]) is emitted as the fan (p[i-1], p[i], p0),
  i = 2 .. n-1: Mesa's order for the GL default last-vertex provoking
  convention, so p0 is the last (provoking) vertex of every sub-triangle and
  the winding is that of the input.  Fan diagonals carry no edge flag.

Everything here is float64 except the varyings, which are interpolated in
float64 and stored as float32 (the pipeline's varying dtype).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .link import INTERNAL


# The arrays grow by copying in loops: a slice assignment (``b[:n] = a``)
# makes Numba compile its shape-mismatch error path, string formatting
# included, about four seconds of an empty cache's first frame.
@njit(cache=True, error_model="numpy", **INTERNAL)
def _grow_rows(a, rows):
    b = np.empty((rows, a.shape[1]), a.dtype)
    for i in range(a.shape[0]):
        for q in range(a.shape[1]):
            b[i, q] = a[i, q]
    return b


@njit(cache=True, error_model="numpy", **INTERNAL)
def _grow(a, size):
    b = np.empty(size, a.dtype)
    for i in range(a.shape[0]):
        b[i] = a[i]
    return b


@njit(cache=True, error_model="numpy", **INTERNAL)
def _append_rows(a, b, nb):
    """The rows of ``a``, then the first ``nb`` rows of ``b`` (as wide as ``a``)."""
    out = np.empty((a.shape[0] + nb, a.shape[1]), a.dtype)
    for i in range(a.shape[0]):
        for q in range(a.shape[1]):
            out[i, q] = a[i, q]
    for i in range(nb):
        for q in range(a.shape[1]):
            out[a.shape[0] + i, q] = b[i, q]
    return out


@njit(cache=True, error_model="numpy", **INTERNAL)
def _side_by_side(a, b):
    """The columns of ``a``, then those of ``b`` (as many rows as ``a``)."""
    out = np.empty((a.shape[0], a.shape[1] + b.shape[1]), a.dtype)
    for i in range(a.shape[0]):
        for q in range(a.shape[1]):
            out[i, q] = a[i, q]
        for q in range(b.shape[1]):
            out[i, a.shape[1] + q] = b[i, q]
    return out


@njit(cache=True, error_model="numpy")
def clip_triangle_polygons(clip, attrs, dist, tris, cand, masks, planes, edges_in, n_view_planes):
    """Clip the candidate triangles polygon-wise and fan them back into triangles.

    Parameters
    ----------
    clip : float64 (n, 4)
        Clip coordinates of the input vertices.
    attrs : float32 (n, k)
        Varyings of the input vertices.
    dist : float64 (n, p)
        ``dist[v, j]`` = dot(planes[j], clip[v]); precomputed so the kernel's
        inside/outside decisions for input vertices are exactly the outcodes.
    tris : int32 (m, 3)
        Input triangles.
    cand : int64 (c,)
        Indices into ``tris`` of the triangles to clip.
    masks : int64 (c,)
        For each candidate, the OR of its vertices' outcodes (bit j = outside
        plane j): the planes it is clipped against.
    planes : float64 (p, 4)
        All planes, view volume first, user planes after.
    edges_in : bool (m, 3)
        Edge flags of the input triangles (edge i runs vertex i -> i+1).
    n_view_planes : int
        Planes ``0 .. n_view_planes - 1`` are view-volume planes (edges along
        them are hidden); the rest are user planes (edges shown).

    Returns
    -------
    new_clip : float64 (v, 4)
    new_attrs : float32 (v, k)
        The created vertices; vertex id ``n + i`` refers to row ``i``.
    out_tris : int64 (t, 3)
        Sub-triangles, vertex ids into ``vstack(clip, new_clip)``.
    out_src : int64 (t,)
        Input triangle of each sub-triangle.
    out_edges : bool (t, 3)
        Edge flags of each sub-triangle.
    """
    n = clip.shape[0]
    k = attrs.shape[1]
    n_planes = planes.shape[0]
    n_cand = cand.shape[0]
    # Mesa bounds its clipped polygon by 2 * (number of planes) + 1 vertices and
    # silently drops a primitive that would exceed it; a convex input never does.
    cap_poly = 2 * n_planes + 4

    cap_v = max(16, 4 * n_cand)
    new_clip = np.empty((cap_v, 4), np.float64)
    new_attrs = np.empty((cap_v, k), np.float32)
    cap_t = max(16, 3 * n_cand)
    out_tris = np.empty((cap_t, 3), np.int64)
    out_src = np.empty(cap_t, np.int64)
    out_edges = np.empty((cap_t, 3), np.bool_)

    poly_a = np.empty(cap_poly + 1, np.int64)
    poly_b = np.empty(cap_poly + 1, np.int64)
    flag_a = np.empty(cap_poly + 1, np.bool_)
    flag_b = np.empty(cap_poly + 1, np.bool_)
    d = np.empty(cap_poly + 1, np.float64)
    va = np.empty(4, np.float64)
    vb = np.empty(4, np.float64)

    nv = 0
    nt = 0
    for c in range(n_cand):
        j = cand[c]
        mask = masks[c]
        in_ids = poly_a
        out_ids = poly_b
        in_flags = flag_a
        out_flags = flag_b
        for i in range(3):
            in_ids[i] = tris[j, i]
            in_flags[i] = edges_in[j, i]
        count = 3
        nv_start = nv
        ok = True

        for p in range(n_planes):
            if count < 3:
                break
            if ((mask >> p) & 1) == 0:
                continue
            is_user = p >= n_view_planes
            # Signed distances of the current polygon's vertices to plane p.
            for i in range(count):
                vid = in_ids[i]
                if vid < n:
                    d[i] = dist[vid, p]
                else:
                    r = vid - n
                    d[i] = (new_clip[r, 0] * planes[p, 0] + new_clip[r, 1] * planes[p, 1]
                            + new_clip[r, 2] * planes[p, 2] + new_clip[r, 3] * planes[p, 3])
            # Closing edge (last, first) without rotating the polygon.
            in_ids[count] = in_ids[0]
            in_flags[count] = in_flags[0]
            d[count] = d[0]

            out = 0
            for i in range(1, count + 1):
                d_prev = d[i - 1]
                d_cur = d[i]
                if d_prev >= 0.0:
                    if out >= cap_poly:
                        ok = False
                        break
                    out_ids[out] = in_ids[i - 1]
                    out_flags[out] = in_flags[i - 1]
                    out += 1
                    crossing = d_cur < 0.0
                else:
                    crossing = not (d_cur < 0.0)
                if not crossing:
                    continue
                if out >= cap_poly or nv - nv_start >= cap_poly:
                    ok = False
                    break
                denom = d_cur - d_prev
                # Interpolate from the vertex nearer the plane (Mesa's rule, so
                # t <= 1/2 and the tie goes to the inside vertex).
                if d_cur < 0.0:
                    # Leaving the half-space.
                    if -d_cur < d_prev:
                        t = d_cur / denom
                        base = in_ids[i]
                        other = in_ids[i - 1]
                    else:
                        t = -d_prev / denom
                        base = in_ids[i - 1]
                        other = in_ids[i]
                    # The edge that starts here runs along the clip plane.
                    new_flag = is_user
                else:
                    # Coming back in.
                    if -d_prev < d_cur:
                        t = -d_prev / denom
                        base = in_ids[i - 1]
                        other = in_ids[i]
                    else:
                        t = d_cur / denom
                        base = in_ids[i]
                        other = in_ids[i - 1]
                    # The edge that starts here is the rest of the cut edge.
                    new_flag = in_flags[i - 1]

                if t == 0.0:
                    # Mesa makes a copy of the base vertex; referring to the
                    # base itself is the same vertex.
                    new_id = base
                else:
                    if nv >= cap_v:
                        cap_v *= 2
                        new_clip = _grow_rows(new_clip, cap_v)
                        new_attrs = _grow_rows(new_attrs, cap_v)
                    for q in range(4):
                        va[q] = clip[base, q] if base < n else new_clip[base - n, q]
                        vb[q] = clip[other, q] if other < n else new_clip[other - n, q]
                    for q in range(4):
                        new_clip[nv, q] = va[q] + t * (vb[q] - va[q])
                    for q in range(k):
                        a0 = np.float64(attrs[base, q] if base < n else new_attrs[base - n, q])
                        a1 = np.float64(attrs[other, q] if other < n else new_attrs[other - n, q])
                        new_attrs[nv, q] = np.float32(a0 + t * (a1 - a0))
                    new_id = n + nv
                    nv += 1
                out_ids[out] = new_id
                out_flags[out] = new_flag
                out += 1
            if not ok:
                break
            # The output polygon becomes the input for the next plane.
            tmp_ids = in_ids
            in_ids = out_ids
            out_ids = tmp_ids
            tmp_flags = in_flags
            in_flags = out_flags
            out_flags = tmp_flags
            count = out

        if ok and count >= 3:
            # Deliberate guard (not in Mesa): a surviving vertex with w <= 0 can
            # only come from a degenerate transform (clip-space origin); its
            # window position would be inf/NaN, so the primitive is dropped.
            for i in range(count):
                vid = in_ids[i]
                w = clip[vid, 3] if vid < n else new_clip[vid - n, 3]
                if not (w > 0.0):
                    ok = False
                    break
        if not ok or count < 3:
            nv = nv_start
            continue

        if nt + count - 2 > cap_t:
            cap_t = max(2 * cap_t, nt + count - 2)
            out_tris = _grow_rows(out_tris, cap_t)
            out_src = _grow(out_src, cap_t)
            out_edges = _grow_rows(out_edges, cap_t)
        for i in range(2, count):
            out_tris[nt, 0] = in_ids[i - 1]
            out_tris[nt, 1] = in_ids[i]
            out_tris[nt, 2] = in_ids[0]
            out_src[nt] = j
            out_edges[nt, 0] = in_flags[i - 1]
            out_edges[nt, 1] = in_flags[count - 1] if i == count - 1 else False
            out_edges[nt, 2] = in_flags[0] if i == 2 else False
            nt += 1

    return new_clip[:nv], new_attrs[:nv], out_tris[:nt], out_src[:nt], out_edges[:nt]
