"""The half-edge mesh of the GLU tessellator (SGI libtess mesh.c, Guibas-Stolfi quad-edge).

Every edge is a pair of half-edges ``e`` and ``e.sym``.  A half-edge knows
its origin vertex, its left face, the next half-edge counter-clockwise around
its origin (``onext``) and around its left face (``lnext``); everything else
(``dst``, ``rface``, ``oprev``, ...) is derived from those.  Vertices, faces
and edges also sit on circular doubly-linked lists headed by dummy nodes, and
the *order* of those lists matters: the sweep, the normal computation and the
renderer walk them, so new elements are inserted exactly where libtess
inserts them (before the given neighbour, so that a walk in progress does not
see them).

This is object-creation-time work done in Python per vertex and per edge,
as libGLU does it in C per call: it runs once per gluTessEndPolygon, never
per fragment.
"""

from __future__ import annotations

__all__ = ["Vertex", "Face", "HalfEdge", "Mesh"]

#: The "no data" pointer of C (distinct from a client's ``None``).
NULL = None


class Vertex:
    """A mesh vertex: client ``data``, 3D ``coords`` and its projection (s, t)."""

    __slots__ = ("next", "prev", "an_edge", "data", "coords", "s", "t", "pq_handle")

    def __init__(self):
        self.next = self.prev = self
        self.an_edge = None
        self.data = NULL
        self.coords = [0.0, 0.0, 0.0]
        self.s = self.t = 0.0
        self.pq_handle = 0

    def __repr__(self):
        return f"Vertex(s={self.s!r}, t={self.t!r})"


class Face:
    """A face (a loop of half-edges); ``inside`` is set by the sweep from the winding rule."""

    __slots__ = ("next", "prev", "an_edge", "trail", "marked", "inside")

    def __init__(self):
        self.next = self.prev = self
        self.an_edge = None
        self.trail = None
        self.marked = False
        self.inside = False


class HalfEdge:
    """One direction of an edge.

    ``first`` marks the first half of a pair: libtess allocates the two halves
    together and compares their addresses to find it; the flag replaces that.
    ``winding`` is the change of winding number crossing from the right face
    to the left face; ``active_region`` the sweep region whose upper edge this is.
    """

    __slots__ = ("next", "sym", "onext", "lnext", "org", "lface", "active_region", "winding",
                 "first")

    def __init__(self, first):
        self.next = None
        self.sym = None
        self.onext = None
        self.lnext = None
        self.org = None
        self.lface = None
        self.active_region = None
        self.winding = 0
        self.first = first

    # Derived links (mesh.h's macros).
    @property
    def dst(self):
        return self.sym.org

    @dst.setter
    def dst(self, v):
        self.sym.org = v

    @property
    def rface(self):
        return self.sym.lface

    @rface.setter
    def rface(self, f):
        self.sym.lface = f

    @property
    def oprev(self):
        return self.sym.lnext

    @property
    def lprev(self):
        return self.onext.sym

    @property
    def dprev(self):
        return self.lnext.sym

    @property
    def rprev(self):
        return self.sym.onext

    @property
    def dnext(self):
        return self.sym.onext.sym


def _make_edge(e_next: HalfEdge) -> HalfEdge:
    """A new edge pair forming its own loop, inserted in the edge list before ``e_next``."""
    e = HalfEdge(True)
    e_sym = HalfEdge(False)
    if not e_next.first:
        e_next = e_next.sym
    # The list's prev pointer is kept in sym.next.
    e_prev = e_next.sym.next
    e_sym.next = e_prev
    e_prev.sym.next = e
    e.next = e_next
    e_next.sym.next = e_sym
    e.sym = e_sym
    e.onext = e
    e.lnext = e_sym
    e_sym.sym = e
    e_sym.onext = e_sym
    e_sym.lnext = e
    return e


def _splice(a: HalfEdge, b: HalfEdge) -> None:
    """Exchange a.onext and b.onext (the primitive of all topology changes)."""
    a_onext = a.onext
    b_onext = b.onext
    a_onext.sym.lnext = b
    b_onext.sym.lnext = a
    a.onext = b_onext
    b.onext = a_onext


def _make_vertex(v_new: Vertex, e_orig: HalfEdge, v_next: Vertex) -> None:
    """Make ``v_new`` the origin of e_orig's vertex loop; list it before ``v_next``."""
    v_prev = v_next.prev
    v_new.prev = v_prev
    v_prev.next = v_new
    v_new.next = v_next
    v_next.prev = v_new
    v_new.an_edge = e_orig
    v_new.data = NULL
    e = e_orig
    while True:
        e.org = v_new
        e = e.onext
        if e is e_orig:
            break


def _make_face(f_new: Face, e_orig: HalfEdge, f_next: Face) -> None:
    """Make ``f_new`` the left face of e_orig's loop; list it before ``f_next``."""
    f_prev = f_next.prev
    f_new.prev = f_prev
    f_prev.next = f_new
    f_new.next = f_next
    f_next.prev = f_new
    f_new.an_edge = e_orig
    f_new.trail = None
    f_new.marked = False
    # A face split in two keeps its "inside" on both halves.
    f_new.inside = f_next.inside
    e = e_orig
    while True:
        e.lface = f_new
        e = e.lnext
        if e is e_orig:
            break


def _kill_edge(e_del: HalfEdge) -> None:
    if not e_del.first:
        e_del = e_del.sym
    e_next = e_del.next
    e_prev = e_del.sym.next
    e_next.sym.next = e_prev
    e_prev.sym.next = e_next


def _kill_vertex(v_del: Vertex, new_org) -> None:
    e_start = v_del.an_edge
    e = e_start
    while True:
        e.org = new_org
        e = e.onext
        if e is e_start:
            break
    v_prev = v_del.prev
    v_next = v_del.next
    v_next.prev = v_prev
    v_prev.next = v_next


def _kill_face(f_del: Face, new_lface) -> None:
    e_start = f_del.an_edge
    e = e_start
    while True:
        e.lface = new_lface
        e = e.lnext
        if e is e_start:
            break
    f_prev = f_del.prev
    f_next = f_del.next
    f_next.prev = f_prev
    f_prev.next = f_next


class Mesh:
    """Dummy heads of the vertex, face and edge lists, and the mesh operations."""

    def __init__(self):
        self.v_head = Vertex()
        self.f_head = Face()
        self.e_head = HalfEdge(True)
        self.e_head_sym = HalfEdge(False)
        self.e_head.next = self.e_head
        self.e_head.sym = self.e_head_sym
        self.e_head_sym.next = self.e_head_sym
        self.e_head_sym.sym = self.e_head

    def vertices(self):
        """The vertices in list order (a snapshot)."""
        out = []
        v = self.v_head.next
        while v is not self.v_head:
            out.append(v)
            v = v.next
        return out

    def make_edge(self) -> HalfEdge:
        """A new edge with two new vertices and one new face (a two-edge loop)."""
        e = _make_edge(self.e_head)
        _make_vertex(Vertex(), e, self.v_head)
        _make_vertex(Vertex(), e.sym, self.v_head)
        _make_face(Face(), e, self.f_head)
        return e

    @staticmethod
    def splice(e_org: HalfEdge, e_dst: HalfEdge) -> None:
        """Exchange e_org.onext and e_dst.onext, merging or splitting vertices and faces.

        e_dst.org and e_dst.lface are the ones changed (destroyed on a merge,
        new on a split); e_org's stay.
        """
        if e_org is e_dst:
            return
        joining_vertices = joining_loops = False
        if e_dst.org is not e_org.org:
            joining_vertices = True
            _kill_vertex(e_dst.org, e_org.org)
        if e_dst.lface is not e_org.lface:
            joining_loops = True
            _kill_face(e_dst.lface, e_org.lface)
        _splice(e_dst, e_org)
        if not joining_vertices:
            _make_vertex(Vertex(), e_dst, e_org.org)
            e_org.org.an_edge = e_org
        if not joining_loops:
            _make_face(Face(), e_dst, e_org.lface)
            e_org.lface.an_edge = e_org

    @staticmethod
    def delete(e_del: HalfEdge) -> None:
        """Remove edge ``e_del``, joining or splitting faces; isolated vertices go too."""
        e_del_sym = e_del.sym
        joining_loops = False
        if e_del.lface is not e_del.rface:
            joining_loops = True
            _kill_face(e_del.lface, e_del.rface)
        if e_del.onext is e_del:
            _kill_vertex(e_del.org, None)
        else:
            e_del.rface.an_edge = e_del.oprev
            e_del.org.an_edge = e_del.onext
            _splice(e_del, e_del.oprev)
            if not joining_loops:
                _make_face(Face(), e_del, e_del.lface)
        if e_del_sym.onext is e_del_sym:
            _kill_vertex(e_del_sym.org, None)
            _kill_face(e_del_sym.lface, None)
        else:
            e_del.lface.an_edge = e_del_sym.oprev
            e_del_sym.org.an_edge = e_del_sym.onext
            _splice(e_del_sym, e_del_sym.oprev)
        _kill_edge(e_del)

    @staticmethod
    def add_edge_vertex(e_org: HalfEdge) -> HalfEdge:
        """A new edge e_new == e_org.lnext whose dst is a new vertex; same left face."""
        e_new = _make_edge(e_org)
        e_new_sym = e_new.sym
        _splice(e_new, e_org.lnext)
        e_new.org = e_org.dst
        _make_vertex(Vertex(), e_new_sym, e_new.org)
        e_new.lface = e_new_sym.lface = e_org.lface
        return e_new

    @classmethod
    def split_edge(cls, e_org: HalfEdge) -> HalfEdge:
        """Split e_org in two at a new vertex; returns the second half (e_org.lnext)."""
        e_new = cls.add_edge_vertex(e_org).sym
        _splice(e_org.sym, e_org.sym.oprev)
        _splice(e_org.sym, e_new)
        e_org.dst = e_new.org
        e_new.dst.an_edge = e_new.sym
        e_new.rface = e_org.rface
        e_new.winding = e_org.winding
        e_new.sym.winding = e_org.sym.winding
        return e_new

    @staticmethod
    def connect(e_org: HalfEdge, e_dst: HalfEdge) -> HalfEdge:
        """A new edge from e_org.dst to e_dst.org; splits a face (the new one is the
        new edge's left face) or joins two (e_dst's is destroyed)."""
        e_new = _make_edge(e_org)
        e_new_sym = e_new.sym
        joining_loops = False
        if e_dst.lface is not e_org.lface:
            joining_loops = True
            _kill_face(e_dst.lface, e_org.lface)
        _splice(e_new, e_org.lnext)
        _splice(e_new_sym, e_dst)
        e_new.org = e_org.dst
        e_new_sym.org = e_dst.org
        e_new.lface = e_new_sym.lface = e_org.lface
        e_org.lface.an_edge = e_new_sym
        if not joining_loops:
            _make_face(Face(), e_new, e_org.lface)
        return e_new
