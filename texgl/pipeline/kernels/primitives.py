"""The primitive stage of the front end (spec 2.6.1, 2.12, 2.14.1, 2.14.7, 3.5.4).

After the vertex stage (kernels/vertex.py): primitive assembly as Mesa's
draw module decomposes glBegin modes (pipeline/primitive.py documents the
decomposition), flat shading's provoking vertex, clipping (pipeline/clip.py
documents Mesa's rules; kernels/clip.py clips the triangles that straddle a
plane), the viewport transform, facing and culling, two-sided colour
selection and polygon modes.  The result is a vertex pool in window
coordinates and *runs* of primitives (filled triangles, lines, points) in
the order they are drawn, which kernels/setup.py then records.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .clip import _append_rows, _side_by_side, clip_triangle_polygons
from .link import INTERNAL, KernelSignature

# glBegin modes (texgl.pipeline.modes.Primitive)
P_POINTS = 0
P_LINES = 1
P_LINE_LOOP = 2
P_LINE_STRIP = 3
P_TRIANGLES = 4
P_TRIANGLE_STRIP = 5
P_TRIANGLE_FAN = 6
P_QUADS = 7
P_QUAD_STRIP = 8
P_POLYGON = 9

# Run kinds
RUN_FILL = 0
RUN_LINES = 1
RUN_POINTS = 2

# Raster flags (int64 (RFLAGS,))
RF_FLAT = 0           # glShadeModel(GL_FLAT)
RF_CULL = 1           # 0 off, 1 FRONT, 2 BACK, 3 FRONT_AND_BACK
RF_CW = 2             # glFrontFace(GL_CW)
RF_MODE_FRONT = 3     # PolygonMode of front and back faces (POINT 0, LINE 1, FILL 2)
RF_MODE_BACK = 4
RF_NPLANES = 5        # all clip planes: the 6 of the view volume, then the user's
RF_OFFSET = 6         # polygon offset (spec 3.5.5) per polygon mode: bit POINT 1, LINE 2, FILL 4
RF_STIPPLE_FACTOR = 7   # glLineStipple's factor under GL_LINE_STIPPLE, 0: off (spec 3.4.2)
RF_STIPPLE_PATTERN = 8  # its 16-bit pattern
RF_SMOOTH_LINES = 9     # GL_LINE_SMOOTH: the stipple counts the lines' Euclidean length
RFLAGS = 10

# The depth-range array (float64 (4,)): glDepthRange's near and far, then polygon
# offset's factor and its units already times softpipe's 2 x minimum resolvable
# difference (pipeline/draw.py).
DR_NEAR = 0
DR_FAR = 1
DR_OFFSET_FACTOR = 2
DR_OFFSET_UNITS = 3

_MODE_POINT = 0
_MODE_LINE = 1
_MODE_FILL = 2

# The six view-volume planes in Mesa's outcode/clipping order (clip.VIEW_VOLUME_PLANES).
N_VIEW_PLANES = 6


# --------------------------------------------------------------------------
# Assembly (pipeline/primitive.py)
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def triangle_count(mode, n):
    if mode == P_TRIANGLES:
        return n // 3
    if mode == P_TRIANGLE_STRIP or mode == P_TRIANGLE_FAN or mode == P_POLYGON:
        return max(n - 2, 0)
    if mode == P_QUADS:
        return 2 * (n // 4)
    if mode == P_QUAD_STRIP:
        return 2 * ((n - 2) // 2) if n >= 4 else 0
    return 0


@njit(cache=True, error_model="numpy", **INTERNAL)
def _triangles_of(mode, n, o, tris, flags, t0, edges):
    """Write the triangles of ``n`` vertices starting at vertex ``o`` from row t0.

    ``edges`` holds the vertices' edge flags (spec 2.6.2: a vertex flagged
    non-boundary starts a non-boundary edge), or nothing when every edge is a
    boundary.  Mesa applies them to every mode, strips and fans included
    (the spec leaves those open): edge e of a triangle keeps its flag only
    when its corner e's vertex is flagged (measured on softpipe)."""
    m = triangle_count(mode, n)
    for t in range(t0, t0 + m):
        flags[t, 0] = True
        flags[t, 1] = True
        flags[t, 2] = True
    if mode == P_TRIANGLES:
        for t in range(m):
            for c in range(3):
                tris[t0 + t, c] = o + 3 * t + c
    elif mode == P_TRIANGLE_STRIP:
        for k in range(m):
            if k & 1:
                tris[t0 + k, 0] = o + k + 1
                tris[t0 + k, 1] = o + k
            else:
                tris[t0 + k, 0] = o + k
                tris[t0 + k, 1] = o + k + 1
            tris[t0 + k, 2] = o + k + 2
    elif mode == P_TRIANGLE_FAN:
        for k in range(m):
            tris[t0 + k, 0] = o
            tris[t0 + k, 1] = o + k + 1
            tris[t0 + k, 2] = o + k + 2
    elif mode == P_QUADS or mode == P_QUAD_STRIP:
        for q in range(m // 2):
            b = o + (4 if mode == P_QUADS else 2) * q
            if mode == P_QUADS:
                a0, a1, a2 = b, b + 1, b + 3
                c0, c1, c2 = b + 1, b + 2, b + 3
            else:
                a0, a1, a2 = b + 2, b, b + 3
                c0, c1, c2 = b, b + 1, b + 3
            r = t0 + 2 * q
            tris[r, 0] = a0
            tris[r, 1] = a1
            tris[r, 2] = a2
            tris[r + 1, 0] = c0
            tris[r + 1, 1] = c1
            tris[r + 1, 2] = c2
            flags[r, 1] = False            # the quad's diagonal is no edge
            flags[r + 1, 2] = False
    elif mode == P_POLYGON:
        for k in range(m):
            tris[t0 + k, 0] = o + k + 1
            tris[t0 + k, 1] = o + k + 2
            tris[t0 + k, 2] = o
            flags[t0 + k, 0] = True          # edge v(k+1) -> v(k+2)
            flags[t0 + k, 1] = k == m - 1    # closing edge v(n-1) -> v0
            flags[t0 + k, 2] = k == 0        # first edge v0 -> v1
    if edges.shape[0] > 0:
        # Edge e of each triangle starts at its corner e.
        for t in range(t0, t0 + m):
            for e in range(3):
                if not edges[tris[t, e]]:
                    flags[t, e] = False
    return m


@njit(cache=True, error_model="numpy")
def assemble_triangles(modes, starts, edges):
    """Triangles (last index provokes) and their edge flags (edge e: corner e -> e + 1)
    of consecutive segments: segment i is ``modes[i]`` over vertices starts[i]..starts[i+1].
    ``edges``: the vertices' glEdgeFlag values, or empty for all boundary."""
    total = 0
    for i in range(modes.shape[0]):
        total += triangle_count(modes[i], starts[i + 1] - starts[i])
    tris = np.empty((total, 3), np.int64)
    flags = np.empty((total, 3), np.bool_)
    t = np.int64(0)                 # not a literal 0: _triangles_of compiles once
    for i in range(modes.shape[0]):
        t += _triangles_of(modes[i], starts[i + 1] - starts[i], starts[i], tris, flags, t, edges)
    return tris, flags


@njit(cache=True, error_model="numpy", **INTERNAL)
def _line_count(mode, n):
    if mode == P_LINES:
        return n // 2
    if n < 2:
        return 0
    return n - 1 + (1 if mode == P_LINE_LOOP else 0)


@njit(cache=True, error_model="numpy")
def assemble_lines(modes, starts):
    """Lines of consecutive segments (as assemble_triangles)."""
    total = 0
    for i in range(modes.shape[0]):
        total += _line_count(modes[i], starts[i + 1] - starts[i])
    lines = np.empty((total, 2), np.int64)
    r = 0
    for i in range(modes.shape[0]):
        mode = modes[i]
        o = starts[i]
        n = starts[i + 1] - o
        if mode == P_LINES:
            for j in range(n // 2):
                lines[r, 0] = o + 2 * j
                lines[r, 1] = o + 2 * j + 1
                r += 1
        elif n >= 2:
            for j in range(n - 1):
                lines[r, 0] = o + j
                lines[r, 1] = o + j + 1
                r += 1
            if mode == P_LINE_LOOP:
                lines[r, 0] = o + n - 1
                lines[r, 1] = o
                r += 1
    return lines


# --------------------------------------------------------------------------
# Flat shading, clipping, viewport
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy")
def provoke(clip, attrs, prims, ncols):
    """Flat shading (spec 2.14.7): every corner gets its own vertex carrying the
    provoking (last) vertex's colour columns ``ncols`` (so clipping cannot lose them)."""
    m, c = prims.shape
    clip2 = np.empty((m * c, 4), np.float64)
    attrs2 = np.empty((m * c, attrs.shape[1]), np.float32)
    out = np.empty((m, c), np.int64)
    for t in range(m):
        pv = prims[t, c - 1]
        for j in range(c):
            v = prims[t, j]
            r = t * c + j
            for q in range(4):
                clip2[r, q] = clip[v, q]
            for q in range(attrs.shape[1]):
                attrs2[r, q] = attrs[v, q]
            for q in range(ncols.shape[0]):
                attrs2[r, ncols[q]] = attrs[pv, ncols[q]]
            out[t, j] = r
    return clip2, attrs2, out


@njit(cache=True, error_model="numpy")
def outcodes(clip, planes):
    """Signed distances, outcodes (bit j: outside plane j) and the unusable vertices (clip._prepare)."""
    n = clip.shape[0]
    npl = planes.shape[0]
    dist = np.empty((n, npl), np.float64)
    code = np.zeros(n, np.int64)
    unusable = np.zeros(n, np.bool_)
    for v in range(n):
        c0, c1, c2, c3 = clip[v, 0], clip[v, 1], clip[v, 2], clip[v, 3]
        for j in range(npl):
            d = c0 * planes[j, 0] + c1 * planes[j, 1] + c2 * planes[j, 2] + c3 * planes[j, 3]
            dist[v, j] = d
            if not (d >= 0.0):
                code[v] |= np.int64(1) << j
        finite = np.isfinite(c0) and np.isfinite(c1) and np.isfinite(c2) and np.isfinite(c3)
        # Non-finite input, or the clip-space origin passing every test, has no window position.
        unusable[v] = (not finite) or (c3 <= 0.0 and code[v] == 0)
    return dist, code, unusable


@njit(cache=True, error_model="numpy")
def clip_triangles(clip, attrs, tris, flags, planes):
    """Triangles inside pass through, straddlers are clipped (kernels/clip.py), the
    rest dropped; output in input order (pipeline/clip.clip_triangles documents
    the rules).  Returns (clip2, attrs2, tris2, flags2, src): the input vertices
    followed by the created ones, and each output triangle's input triangle."""
    dist, code, unusable = outcodes(clip, planes)
    m = tris.shape[0]
    state = np.zeros(m, np.int8)            # 0 drop, 1 inside, 2 straddle
    ncand = 0
    for t in range(m):
        a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
        any_out = code[a] | code[b] | code[c]
        all_out = code[a] & code[b] & code[c]
        usable = not (unusable[a] or unusable[b] or unusable[c])
        if usable and any_out == 0:
            state[t] = 1
        elif usable and all_out == 0:
            state[t] = 2
            ncand += 1
    cand = np.empty(ncand, np.int64)
    masks = np.empty(ncand, np.int64)
    j = 0
    for t in range(m):
        if state[t] == 2:
            cand[j] = t
            masks[j] = code[tris[t, 0]] | code[tris[t, 1]] | code[tris[t, 2]]
            j += 1
    if ncand:
        new_clip, new_attrs, ktris, ksrc, kedges = clip_triangle_polygons(
            clip, attrs, dist, tris, cand, masks, planes, flags, N_VIEW_PLANES)
    else:
        new_clip = np.empty((0, 4), np.float64)
        new_attrs = np.empty((0, attrs.shape[1]), np.float32)
        ktris = np.empty((0, 3), np.int64)
        ksrc = np.empty(0, np.int64)
        kedges = np.empty((0, 3), np.bool_)
    n = clip.shape[0]
    nv = new_clip.shape[0]
    if nv:
        clip2 = _append_rows(clip, new_clip, nv)
        attrs2 = _append_rows(attrs, new_attrs, nv)
    else:
        clip2 = clip
        attrs2 = attrs
    nin = 0
    for t in range(m):
        if state[t] == 1:
            nin += 1
    out = np.empty((nin + ktris.shape[0], 3), np.int64)
    oflags = np.empty((nin + ktris.shape[0], 3), np.bool_)
    src = np.empty(nin + ktris.shape[0], np.int64)
    k = 0
    r = 0
    for t in range(m):
        if state[t] == 1:
            for q in range(3):
                out[r, q] = tris[t, q]
                oflags[r, q] = flags[t, q]
            src[r] = t
            r += 1
        elif state[t] == 2:
            while k < ksrc.shape[0] and ksrc[k] == t:
                for q in range(3):
                    out[r, q] = ktris[k, q]
                    oflags[r, q] = kedges[k, q]
                src[r] = t
                r += 1
                k += 1
    return clip2, attrs2, out, oflags, src


@njit(cache=True, error_model="numpy")
def clip_lines(clip, attrs, lines, planes):
    """Mesa's do_clip_line (pipeline/clip.clip_lines documents it): each outside end
    point moves by the largest t of the planes it is outside of; the segment
    survives when the moves add up to less than 1.  Returns (clip2, attrs2,
    lines2, src)."""
    dist, code, unusable = outcodes(clip, planes)
    m = lines.shape[0]
    n = clip.shape[0]
    k = attrs.shape[1]
    npl = planes.shape[0]
    new_clip = np.empty((2 * m, 4), np.float64)
    new_attrs = np.empty((2 * m, k), np.float32)
    out = np.empty((m, 2), np.int64)
    src = np.empty(m, np.int64)
    nv = 0
    r = 0
    for s in range(m):
        i0 = lines[s, 0]
        i1 = lines[s, 1]
        c0 = code[i0]
        c1 = code[i1]
        if unusable[i0] or unusable[i1]:
            continue
        if (c0 | c1) == 0:
            out[r, 0] = i0
            out[r, 1] = i1
            src[r] = s
            r += 1
            continue
        if (c0 & c1) != 0:
            continue
        t0 = 0.0
        t1 = 0.0
        for j in range(npl):
            d0 = dist[i0, j]
            d1 = dist[i1, j]
            v0 = d0 / (d0 - d1) if d0 < 0.0 else 0.0
            v1 = d1 / (d1 - d0) if d1 < 0.0 else 0.0
            if v0 > t0:
                t0 = v0
            if v1 > t1:
                t1 = v1
        move0 = c0 != 0
        move1 = c1 != 0
        if not (t0 + t1 < 1.0):
            continue
        w0 = clip[i0, 3] + t0 * (clip[i1, 3] - clip[i0, 3]) if move0 else clip[i0, 3]
        w1 = clip[i1, 3] + t1 * (clip[i0, 3] - clip[i1, 3]) if move1 else clip[i1, 3]
        if not (w0 > 0.0 and w1 > 0.0):
            continue
        e0 = i0
        e1 = i1
        if move0:
            for q in range(4):
                new_clip[nv, q] = clip[i0, q] + t0 * (clip[i1, q] - clip[i0, q])
            for q in range(k):
                a0 = np.float64(attrs[i0, q])
                a1 = np.float64(attrs[i1, q])
                new_attrs[nv, q] = np.float32(a0 + t0 * (a1 - a0))
            e0 = n + nv
            nv += 1
        if move1:
            for q in range(4):
                new_clip[nv, q] = clip[i1, q] + t1 * (clip[i0, q] - clip[i1, q])
            for q in range(k):
                a0 = np.float64(attrs[i0, q])
                a1 = np.float64(attrs[i1, q])
                new_attrs[nv, q] = np.float32(a1 + t1 * (a0 - a1))
            e1 = n + nv
            nv += 1
        out[r, 0] = e0
        out[r, 1] = e1
        src[r] = s
        r += 1
    clip2 = _append_rows(clip, new_clip, nv)
    attrs2 = _append_rows(attrs, new_attrs, nv)
    return clip2, attrs2, out[:r], src[:r]


@njit(cache=True, error_model="numpy")
def viewport(clip, vp, depth_range):
    """Perspective division and the viewport / depth-range map (spec 2.11.1):
    window vertices (xw, yw, zw, 1/wc), float64."""
    n = clip.shape[0]
    win = np.empty((n, 4), np.float64)
    hw = vp[2] * 0.5
    hh = vp[3] * 0.5
    dz = (depth_range[1] - depth_range[0]) * 0.5
    mz = (depth_range[0] + depth_range[1]) * 0.5
    for v in range(n):
        iw = 1.0 / clip[v, 3]
        win[v, 0] = (clip[v, 0] * iw + 1.0) * hw + vp[0]
        win[v, 1] = (clip[v, 1] * iw + 1.0) * hh + vp[1]
        win[v, 2] = clip[v, 2] * iw * dz + mz
        win[v, 3] = iw
    return win


# --------------------------------------------------------------------------
# The stage
# --------------------------------------------------------------------------

@njit(cache=True, error_model="numpy", **INTERNAL)
def _runs(r, kind, start, count):
    r[0] = kind
    r[1] = start
    r[2] = count


# Clipping is called through its address (kernels/link.py): it compiles once,
# not again inside each primitive stage.
CLIP_TRIANGLES = KernelSignature.parse("triangle clipping", (
    "Tuple((float64[:, ::1], float32[:, ::1], int64[:, ::1], boolean[:, ::1], int64[::1]))"
    "(float64[:, ::1], float32[:, ::1], int64[:, ::1], boolean[:, ::1], float64[:, ::1])"))
CLIP_LINES = KernelSignature.parse("line clipping", (
    "Tuple((float64[:, ::1], float32[:, ::1], int64[:, ::1], int64[::1]))"
    "(float64[:, ::1], float32[:, ::1], int64[:, ::1], float64[:, ::1])"))
_clip_triangles = CLIP_TRIANGLES.call
_clip_lines = CLIP_LINES.call
#: Flat shading's per-corner vertices (:func:`provoke`), linked when a draw
#: shades flat: a smooth-shaded program never compiles it.
PROVOKE = KernelSignature.parse("flat shading", (
    "Tuple((float64[:, ::1], float32[:, ::1], int64[:, ::1]))"
    "(float64[:, ::1], float32[:, ::1], int64[:, ::1], int64[::1])"))
_provoke = PROVOKE.call


@njit(cache=True, error_model="numpy", **INTERNAL)
def _offset_depth(win, r, factor, units):
    """Polygon offset (spec 3.5.5) of the triangle at rows r..r+2, as softpipe's
    draw stage does it (draw_pipe_offset.c, float32): the maximum depth slope
    |dz/dx|, |dz/dy| from the window-space edges v0 - v2, v1 - v2, times the
    factor, plus the scaled units, added to each vertex's depth and clamped to
    [0, 1] per vertex."""
    f32 = np.float32
    x0, y0, z0 = f32(win[r, 0]), f32(win[r, 1]), f32(win[r, 2])
    x1, y1, z1 = f32(win[r + 1, 0]), f32(win[r + 1, 1]), f32(win[r + 1, 2])
    x2, y2, z2 = f32(win[r + 2, 0]), f32(win[r + 2, 1]), f32(win[r + 2, 2])
    ex = x0 - x2
    ey = y0 - y2
    ez = z0 - z2
    fx = x1 - x2
    fy = y1 - y2
    fz = z1 - z2
    inv_det = f32(1.0) / (ex * fy - ey * fx)
    a = ey * fz - ez * fy
    b = ez * fx - ex * fz
    dzdx = abs(a * inv_det)
    dzdy = abs(b * inv_det)
    zoffset = f32(units) + max(dzdx, dzdy) * f32(factor)
    for j, z in ((0, z0), (1, z1), (2, z2)):
        v = z + zoffset
        win[r + j, 2] = min(max(v, f32(0.0)), f32(1.0)) if v == v else f32(0.0)


@njit(cache=True, error_model="numpy")
def by_face(win, attrs, tris, front, two, offset_bits, mf, mb, base, factor, units):
    """Each triangle's own corners, for what depends on its facing: two-sided
    lighting (spec 2.14.1: front or back colours) and polygon offset (spec
    3.5.5: each triangle's depth moved separately, when ``offset_bits`` has the
    bit of its face's polygon mode).  Corners are de-indexed first, then the
    back colour columns (from ``base``) are dropped.  Returns (win, attrs, tris)."""
    m = tris.shape[0]
    win2 = np.empty((3 * m, 4), np.float64)
    out_attrs = np.empty((3 * m, base), np.float32)
    idx = np.empty((m, 3), np.int64)
    for t in range(m):
        for j in range(3):
            v = tris[t, j]
            r = 3 * t + j
            for q in range(4):
                win2[r, q] = win[v, q]
            for q in range(base):
                out_attrs[r, q] = attrs[v, q]
            if two and not front[t]:
                for q in range(8):
                    out_attrs[r, q] = attrs[v, base + q]
            idx[t, j] = r
        if offset_bits != 0 and (offset_bits >> (mf if front[t] else mb)) & 1:
            _offset_depth(win2, 3 * t, factor, units)
    return win2, out_attrs, idx


@njit(cache=True, error_model="numpy")
def polygon_modes(tris2, flags2, keep, front, mf, mb):
    """The kept triangles as glPolygonMode draws them (spec 3.5.4): filled, their
    boundary edges as lines, or their boundary vertices as points, the front
    faces' mode first, then the back faces', when the modes differ.  Returns
    (tris, lines, points, runs)."""
    m = tris2.shape[0]
    ngroups = 1 if mf == mb else 2
    # Count per group, then fill.
    nfill = 0
    nlines = 0
    npts = 0
    for g in range(ngroups):
        mode_g = mf if g == 0 else mb
        for t in range(m):
            if not keep[t] or (ngroups == 2 and front[t] != (g == 0)):
                continue
            if mode_g == _MODE_FILL:
                nfill += 1
            elif mode_g == _MODE_LINE:
                nlines += flags2[t, 0] + flags2[t, 1] + flags2[t, 2]
            else:
                npts += flags2[t, 0] + flags2[t, 1] + flags2[t, 2]
    out_tris = np.empty((nfill, 3), np.int64)
    out_lines = np.empty((nlines, 2), np.int64)
    out_pts = np.empty(npts, np.int64)
    runs = np.zeros((ngroups, 3), np.int64)
    f = 0
    ln = 0
    p = 0
    for g in range(ngroups):
        mode_g = mf if g == 0 else mb
        start = f if mode_g == _MODE_FILL else (ln if mode_g == _MODE_LINE else p)
        for t in range(m):
            if not keep[t] or (ngroups == 2 and front[t] != (g == 0)):
                continue
            a, b, c = tris2[t, 0], tris2[t, 1], tris2[t, 2]
            if mode_g == _MODE_FILL:
                out_tris[f, 0] = a
                out_tris[f, 1] = b
                out_tris[f, 2] = c
                f += 1
            elif mode_g == _MODE_LINE:
                # Mesa's unfilled stage: edges v2-v0, v0-v1, v1-v2 (flags 2, 0, 1).
                if flags2[t, 2]:
                    out_lines[ln, 0] = c
                    out_lines[ln, 1] = a
                    ln += 1
                if flags2[t, 0]:
                    out_lines[ln, 0] = a
                    out_lines[ln, 1] = b
                    ln += 1
                if flags2[t, 1]:
                    out_lines[ln, 0] = b
                    out_lines[ln, 1] = c
                    ln += 1
            else:
                if flags2[t, 0]:
                    out_pts[p] = a
                    p += 1
                if flags2[t, 1]:
                    out_pts[p] = b
                    p += 1
                if flags2[t, 2]:
                    out_pts[p] = c
                    p += 1
        if mode_g == _MODE_FILL:
            _runs(runs[g], np.int64(RUN_FILL), start, f - start)
        elif mode_g == _MODE_LINE:
            _runs(runs[g], np.int64(RUN_LINES), start, ln - start)
        else:
            _runs(runs[g], np.int64(RUN_POINTS), start, p - start)
    return out_tris, out_lines, out_pts, runs


#: Corners per triangle for two-sided lighting and polygon offset
#: (:func:`by_face`), and the polygon modes other than FILL
#: (:func:`polygon_modes`): linked when a draw needs them.
BY_FACE = KernelSignature.parse("two-sided lighting and polygon offset", (
    "Tuple((float64[:, ::1], float32[:, ::1], int64[:, ::1]))(float64[:, ::1], float32[:, ::1], "
    "int64[:, ::1], boolean[::1], boolean, int64, int64, int64, int64, float64, float64)"))
_by_face = BY_FACE.call
POLYGON_MODES = KernelSignature.parse("polygon modes", (
    "Tuple((int64[:, ::1], int64[:, ::1], int64[::1], int64[:, ::1]))(int64[:, ::1], "
    "boolean[:, ::1], boolean[::1], boolean[::1], int64, int64)"))
_polygon_modes = POLYGON_MODES.call


@njit(cache=True, error_model="numpy")
def triangle_stage(modes, starts, clip, attrs, back, rflags, planes, vp, depth_range,
                   clipper, edges, provoker, by_facer, moder):
    """Triangles of a batch to window-space runs (see the module docstring).

    Returns ``(win, attrs, tris, lines, points, runs)``: the vertex pool, the
    filled triangles (m, 3), the lines (l, 2) and the points (p,) of unfilled
    polygons, and ``runs`` (r, 3) of (RUN_*, start, count) in drawing order --
    the front faces' polygon mode first, then the back faces', when they differ.
    ``clipper`` is the entry point of :func:`clip_triangles` (:data:`CLIP_TRIANGLES`);
    ``edges`` the vertices' edge flags (empty: all boundary); ``provoker`` that
    of :func:`provoke` (:data:`PROVOKE`; only called, and linked, when flat),
    ``by_facer`` of :func:`by_face`, ``moder`` of :func:`polygon_modes` (each
    linked when a draw needs it).
    """
    n = clip.shape[0]
    base = attrs.shape[1]
    tris, flags = assemble_triangles(modes, starts, edges)
    two = back.shape[0] == n and n > 0
    if two:
        # Two-sided lighting: the back colours ride along through clipping.
        full = _side_by_side(attrs, back)
    else:
        full = attrs
    if rflags[RF_FLAT]:
        cols = np.empty(16 if two else 8, np.int64)
        for q in range(8):
            cols[q] = q
            if two:
                cols[8 + q] = base + q
        clip, full, tris = _provoke(provoker)(clip, full, tris, cols)
    clip2, attrs2, tris2, flags2, _ = _clip_triangles(clipper)(clip, full, tris, flags, planes)
    win = viewport(clip2, vp, depth_range)
    m = tris2.shape[0]
    front = np.empty(m, np.bool_)
    keep = np.empty(m, np.bool_)
    cull = rflags[RF_CULL]
    for t in range(m):
        a, b, c = tris2[t, 0], tris2[t, 1], tris2[t, 2]
        # Facing from the window-space signed area (spec 2.14.1, eq. 2.6).
        area = ((win[b, 0] - win[a, 0]) * (win[c, 1] - win[a, 1])
                - (win[c, 0] - win[a, 0]) * (win[b, 1] - win[a, 1]))
        ccw = area > 0
        front[t] = (not ccw) if rflags[RF_CW] else ccw
        k = area != 0
        if cull == 1:
            k = k and not front[t]
        elif cull == 2:
            k = k and front[t]
        elif cull == 3:
            k = False
        keep[t] = k
    mf = rflags[RF_MODE_FRONT]
    mb = rflags[RF_MODE_BACK]
    offset = rflags[RF_OFFSET] != 0
    if two or offset:
        win, out_attrs, tris2 = _by_face(by_facer)(
            win, attrs2, tris2, front, two, rflags[RF_OFFSET], mf, mb, base,
            depth_range[DR_OFFSET_FACTOR], depth_range[DR_OFFSET_UNITS])
    else:
        out_attrs = attrs2
    if mf != _MODE_FILL or mb != _MODE_FILL:
        out_tris, out_lines, out_pts, runs = _polygon_modes(moder)(tris2, flags2, keep, front,
                                                                   mf, mb)
        return win, out_attrs, out_tris, out_lines, out_pts, runs
    # Both faces filled: the kept triangles, in order, as one run.
    nfill = 0
    for t in range(m):
        nfill += keep[t]
    out_tris = np.empty((nfill, 3), np.int64)
    f = 0
    for t in range(m):
        if keep[t]:
            for j in range(3):
                out_tris[f, j] = tris2[t, j]
            f += 1
    runs = np.zeros((1, 3), np.int64)
    _runs(runs[0], np.int64(RUN_FILL), np.int64(0), f)
    return (win, out_attrs, out_tris, np.empty((0, 2), np.int64), np.empty(0, np.int64), runs)


@njit(cache=True, error_model="numpy", **INTERNAL)
def _stipple_resets(modes, starts, total):
    """Per assembled line: whether the stipple counter restarts there (spec 3.4.2:
    every segment of GL_LINES, the first segment of a strip or loop)."""
    reset = np.zeros(total, np.bool_)
    r = 0
    for i in range(modes.shape[0]):
        for j in range(_line_count(modes[i], starts[i + 1] - starts[i])):
            reset[r] = modes[i] == P_LINES or j == 0
            r += 1
    return reset


@njit(cache=True, error_model="numpy", **INTERNAL)
def _stipple_walk(win, attrs, lines, src, reset, pattern, factor, smooth, out_win, out_attrs,
                  out_lines, n0):
    """One pass of :func:`stipple_lines`; with ``out_lines`` empty it only counts.
    Returns (segments, new vertices)."""
    f32 = np.float32
    fill = out_lines.shape[0] > 0
    k = attrs.shape[1]
    counter = 0
    nseg = 0
    nv = 0
    for s in range(lines.shape[0]):
        a = lines[s, 0]
        b = lines[s, 1]
        x0, y0 = f32(win[a, 0]), f32(win[a, 1])
        x1, y1 = f32(win[b, 0]), f32(win[b, 1])
        if smooth:
            length = np.sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0))
        else:
            length = max(abs(x1 - x0), abs(y1 - y0))
        steps = int(np.ceil(length)) if np.isfinite(length) else 0
        if reset[src[s]]:
            counter = 0
        state = False
        start = f32(0.0)
        for i in range(steps):
            on = ((pattern >> (((counter + i) // factor) & 0xF)) & 1) != 0
            if on != state:
                if state:
                    if start != f32(i):
                        if fill:
                            _stipple_segment(win, attrs, a, b, start / length, f32(i) / length,
                                             out_win, out_attrs, out_lines, nseg, n0 + nv, k)
                        nv += int(start > f32(0.0)) + 1
                        nseg += 1
                else:
                    start = f32(i)
                state = on
        if state and start < length:
            if fill:
                _stipple_segment(win, attrs, a, b, start / length, f32(1.0), out_win, out_attrs,
                                 out_lines, nseg, n0 + nv, k)
            nv += int(start > f32(0.0))
            nseg += 1
        counter += steps
    return nseg, nv


@njit(cache=True, inline="always")
def _stipple_segment(win, attrs, a, b, t0, t1, out_win, out_attrs, out_lines, seg, v, k):
    """Emit the part t0..t1 of line a-b: end points at t in (0, 1) are new vertices,
    interpolated linearly in window space (softpipe's screen_interp, float32)."""
    ends = (a, b)
    for e, t in ((0, t0), (1, t1)):
        if (e == 0 and t > np.float32(0.0)) or (e == 1 and t < np.float32(1.0)):
            for q in range(4):
                w0 = np.float32(win[a, q])
                out_win[v, q] = w0 + t * (np.float32(win[b, q]) - w0)
            for q in range(k):
                out_attrs[v, q] = attrs[a, q] + t * (attrs[b, q] - attrs[a, q])
            out_lines[seg, e] = v + win.shape[0]
            v += 1
        else:
            out_lines[seg, e] = ends[e]


@njit(cache=True, error_model="numpy", **INTERNAL)
def stipple_lines(win, attrs, lines, src, reset, pattern, factor, smooth=False):
    """Line stipple (spec 3.4.2) as softpipe's draw stage (draw_pipe_stipple.c) does it:
    per window-space line of length L = max(|dx|, |dy|) (sqrt(dx^2 + dy^2) for
    smooth lines) the counter runs over
    ceil(L) pixels, bit ((counter / factor) mod 16) of the pattern says on or
    off, and each run of "on" becomes a line of its own (from i / L to j / L);
    the counter carries on, by ceil(L), from line to line until a reset.  Returns the vertex pool grown by the new end
    points, its attributes and the lines."""
    empty_win = np.empty((0, 4), np.float64)
    empty_attrs = np.empty((0, attrs.shape[1]), np.float32)
    nseg, nv = _stipple_walk(win, attrs, lines, src, reset, pattern, factor, smooth, empty_win,
                             empty_attrs, np.empty((0, 2), np.int64), 0)
    out_win = np.empty((nv, 4), np.float64)
    out_attrs = np.empty((nv, attrs.shape[1]), np.float32)
    out_lines = np.empty((nseg, 2), np.int64)
    if nseg:
        _stipple_walk(win, attrs, lines, src, reset, pattern, factor, smooth, out_win,
                      out_attrs, out_lines, 0)
    win2 = np.empty((win.shape[0] + nv, 4), np.float64)
    win2[:win.shape[0]] = win
    win2[win.shape[0]:] = out_win
    attrs2 = np.empty((attrs.shape[0] + nv, attrs.shape[1]), np.float32)
    attrs2[:attrs.shape[0]] = attrs
    attrs2[attrs.shape[0]:] = out_attrs
    return win2, attrs2, out_lines


@njit(cache=True, error_model="numpy")
def line_stage(modes, starts, clip, attrs, rflags, planes, vp, depth_range, clipper, provoker):
    """Lines of a batch to a window-space run (as triangle_stage; ``clipper``:
    :func:`clip_lines`, ``provoker``: :func:`provoke`)."""
    lines = assemble_lines(modes, starts)
    if rflags[RF_FLAT]:
        cols = np.arange(8)
        clip, attrs, lines = _provoke(provoker)(clip, attrs, lines, cols)
    clip2, attrs2, lines2, src = _clip_lines(clipper)(clip, attrs, lines, planes)
    win = viewport(clip2, vp, depth_range)
    if rflags[RF_STIPPLE_FACTOR] > 0:
        reset = _stipple_resets(modes, starts, lines.shape[0])
        win, attrs2, lines2 = stipple_lines(win, attrs2, lines2, src, reset,
                                            rflags[RF_STIPPLE_PATTERN], rflags[RF_STIPPLE_FACTOR],
                                            rflags[RF_SMOOTH_LINES] != 0)
    runs = np.zeros((1, 3), np.int64)
    _runs(runs[0], np.int64(RUN_LINES), np.int64(0), lines2.shape[0])
    return (win, attrs2, np.empty((0, 3), np.int64), lines2, np.empty(0, np.int64), runs)


@njit(cache=True, error_model="numpy")
def point_stage(starts, clip, attrs, planes, vp, depth_range):
    """Points of a batch: a point survives only if its vertex is inside (spec 2.12)."""
    n = starts[-1]
    _, code, unusable = outcodes(clip, planes)
    k = 0
    for v in range(n):
        if code[v] == 0 and not unusable[v]:
            k += 1
    pts = np.empty(k, np.int64)
    k = 0
    for v in range(n):
        if code[v] == 0 and not unusable[v]:
            pts[k] = v
            k += 1
    win = viewport(clip, vp, depth_range)
    runs = np.zeros((1, 3), np.int64)
    _runs(runs[0], np.int64(RUN_POINTS), np.int64(0), k)
    return (win, attrs, np.empty((0, 3), np.int64), np.empty((0, 2), np.int64), pts, runs)
