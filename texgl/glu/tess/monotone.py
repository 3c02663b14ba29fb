"""Triangulation of the monotone regions the sweep leaves (SGI libtess tessmono.c).

Each inside face is a single counter-clockwise loop, monotone along s.  From
its right-most vertex the upper and lower chains are walked right to left,
fanning triangles off whichever chain end is further right as long as they
are convex (Preparata and Shamos); the last part is a fan from the left-most
vertex.  Plus the boundary-only pass that keeps just the edges between
inside and outside.
"""

from __future__ import annotations

from .geometry import edge_goes_left, edge_goes_right, edge_sign, vert_leq
from .mesh import Mesh

__all__ = ["tessellate_interior", "set_winding_number"]


def _tessellate_mono_region(face) -> None:
    up = face.an_edge
    # The edge whose origin is right-most (the sweep left face.an_edge near it).
    while vert_leq(up.sym.org, up.org):
        up = up.lprev
    while vert_leq(up.org, up.sym.org):
        up = up.lnext
    lo = up.lprev
    while up.lnext is not lo:
        if vert_leq(up.sym.org, lo.org):
            # up.dst is further left: triangles from lo.org are safe.
            while lo.lnext is not up and (edge_goes_left(lo.lnext)
                                          or edge_sign(lo.org, lo.sym.org, lo.lnext.sym.org) <= 0):
                lo = Mesh.connect(lo.lnext, lo).sym
            lo = lo.lprev
        else:
            # lo.org is further left: CCW triangles from up.dst.
            while lo.lnext is not up and (edge_goes_right(up.lprev)
                                          or edge_sign(up.sym.org, up.org, up.lprev.org) >= 0):
                up = Mesh.connect(up, up.lprev).sym
            up = up.lnext
    # A fan from the left-most vertex closes the region.
    while lo.lnext.lnext is not up:
        lo = Mesh.connect(lo.lnext, lo).sym


def tessellate_interior(mesh) -> None:
    """Triangulate every face marked inside (the new triangles are listed before the
    face being split, so the walk does not revisit them)."""
    f_head = mesh.f_head
    f = f_head.next
    while f is not f_head:
        f_next = f.next
        if f.inside:
            _tessellate_mono_region(f)
        f = f_next


def set_winding_number(mesh, value: int, keep_only_boundary: bool) -> None:
    """Winding ``value`` on edges with inside on the left, ``-value`` the other way, 0
    elsewhere; with ``keep_only_boundary`` the edges not on the boundary are deleted."""
    e_head = mesh.e_head
    e = e_head.next
    while e is not e_head:
        e_next = e.next
        if e.rface.inside != e.lface.inside:
            e.winding = value if e.lface.inside else -value
        elif not keep_only_boundary:
            e.winding = 0
        else:
            Mesh.delete(e)
        e = e_next
