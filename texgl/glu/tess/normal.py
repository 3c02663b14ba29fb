"""The polygon normal and the projection onto the sweep plane (SGI libtess normal.c).

With no gluTessNormal (or a zero one) the normal is that of the largest
triangle spanned by the two vertices farthest apart along some axis and a
third vertex; its sign is then fixed so that the contours' total signed
area comes out non-negative.  Vertices are projected onto the two
coordinate axes other than the normal's longest one (not a true orthogonal
projection: libtess keeps it axis-aligned because that is better
numerically), with t negated when the normal points down that axis.
"""

from __future__ import annotations

__all__ = ["project_polygon"]

_MAX_COORD = 1.0e150


def _long_axis(v) -> int:
    i = 0
    if abs(v[1]) > abs(v[0]):
        i = 1
    if abs(v[2]) > abs(v[i]):
        i = 2
    return i


def _compute_normal(vertices):
    max_val = [-2 * _MAX_COORD] * 3
    min_val = [2 * _MAX_COORD] * 3
    max_vert = [None] * 3
    min_vert = [None] * 3
    for v in vertices:
        c = v.coords
        for i in range(3):
            if c[i] < min_val[i]:
                min_val[i] = c[i]
                min_vert[i] = v
            if c[i] > max_val[i]:
                max_val[i] = c[i]
                max_vert[i] = v
    i = 0
    if max_val[1] - min_val[1] > max_val[0] - min_val[0]:
        i = 1
    if max_val[2] - min_val[2] > max_val[i] - min_val[i]:
        i = 2
    if min_val[i] >= max_val[i]:
        return [0.0, 0.0, 1.0]                 # all vertices coincide
    # The third vertex making the largest triangle with the extreme pair.
    norm = [0.0, 0.0, 0.0]
    max_len2 = 0.0
    c1 = min_vert[i].coords
    c2 = max_vert[i].coords
    d1 = [c1[0] - c2[0], c1[1] - c2[1], c1[2] - c2[2]]
    for v in vertices:
        c = v.coords
        d2 = [c[0] - c2[0], c[1] - c2[1], c[2] - c2[2]]
        n0 = d1[1] * d2[2] - d1[2] * d2[1]
        n1 = d1[2] * d2[0] - d1[0] * d2[2]
        n2 = d1[0] * d2[1] - d1[1] * d2[0]
        len2 = n0 * n0 + n1 * n1 + n2 * n2
        if len2 > max_len2:
            max_len2 = len2
            norm = [n0, n1, n2]
    if max_len2 <= 0:
        # Collinear: any normal perpendicular to the line will do.
        norm = [0.0, 0.0, 0.0]
        norm[_long_axis(d1)] = 1.0
    return norm


def _check_orientation(tess, mesh):
    """Flip t when the contours' signed area (trapezoid sum) is negative."""
    area = 0.0
    f_head = mesh.f_head
    f = f_head.next
    while f is not f_head:
        e = f.an_edge
        if e.winding > 0:
            while True:
                area += (e.org.s - e.sym.org.s) * (e.org.t + e.sym.org.t)
                e = e.lnext
                if e is f.an_edge:
                    break
        f = f.next
    if area < 0:
        for v in mesh.vertices():
            v.t = -v.t
        tess.t_unit = [-x for x in tess.t_unit]


def project_polygon(tess, mesh) -> None:
    """Set (s, t) of every mesh vertex, computing the normal when the client gave none."""
    norm = list(tess.normal)
    computed = False
    vertices = mesh.vertices()
    if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
        norm = _compute_normal(vertices)
        computed = True
    i = _long_axis(norm)
    s_unit = [0.0, 0.0, 0.0]
    t_unit = [0.0, 0.0, 0.0]
    s_unit[(i + 1) % 3] = 1.0
    s_unit[(i + 2) % 3] = 0.0
    t_unit[(i + 1) % 3] = -0.0 if norm[i] > 0 else 0.0
    t_unit[(i + 2) % 3] = 1.0 if norm[i] > 0 else -1.0
    tess.s_unit, tess.t_unit = s_unit, t_unit
    for v in vertices:
        c = v.coords
        v.s = c[0] * s_unit[0] + c[1] * s_unit[1] + c[2] * s_unit[2]
        v.t = c[0] * t_unit[0] + c[1] * t_unit[1] + c[2] * t_unit[2]
    if computed:
        _check_orientation(tess, mesh)
