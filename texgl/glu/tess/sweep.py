"""The plane sweep of the tessellator (SGI libtess sweep.c and dict.c).

A vertical line sweeps the projected contours left to right (in the order of
:func:`~texgl.glu.tess.geometry.vert_leq`), stopping at every vertex (the
event queue is :class:`~texgl.glu.tess.priority_queue.PriorityQueue`).  The
edges crossing the line are kept sorted bottom to top in the *edge
dictionary*, a sorted doubly-linked list; the space between two neighbouring
edges is an *active region* carrying its winding number.  At each event the
sweep finishes the regions that close there, inserts the edges that start
there, computes edge intersections (asking the client's combine callback for
the data of each new vertex) and adds edges so that every region left behind
is monotone.  Faces are marked inside or outside from their winding numbers
and the winding rule.

Vertices at exactly the same position are merged (combine callback with two
vertices, weights 0.5/0.5); zero-length edges and contours of fewer than
three vertices are removed first.  The order of every mesh operation follows
libtess, because it decides which of several valid tessellations comes out.

Python runs per vertex and per edge here; it is object-creation-time work,
once per polygon.
"""

from __future__ import annotations

import numpy as np

from . import geometry as G
from .geometry import edge_sign, vert_eq, vert_leq
from .mesh import Mesh, Vertex
from .priority_queue import PriorityQueue

__all__ = ["compute_interior", "MAX_COORD"]

#: GLU_TESS_MAX_COORD: input coordinates are clamped to +-1e150.
MAX_COORD = 1.0e150
#: The sentinel edges lie beyond any input (and any merge tolerance).
_SENTINEL = 4 * MAX_COORD

# Winding rules (GLU constants).
_ODD, _NONZERO, _POSITIVE, _NEGATIVE, _ABS_GEQ_TWO = 100130, 100131, 100132, 100133, 100134
GLU_TESS_NEED_COMBINE_CALLBACK = 100156


class _Node:
    __slots__ = ("key", "next", "prev")

    def __init__(self, key):
        self.key = key
        self.next = self.prev = self


class _Region:
    """The space between the edge e_up and the edge below it in the dictionary."""

    __slots__ = ("e_up", "node_up", "winding_number", "inside", "sentinel", "dirty",
                 "fix_upper_edge")

    def __init__(self, e_up):
        self.e_up = e_up
        self.node_up = None
        self.winding_number = 0
        self.inside = False
        self.sentinel = False
        self.dirty = False
        self.fix_upper_edge = False


def _below(r):
    return r.node_up.prev.key


def _above(r):
    return r.node_up.next.key


def _add_winding(e_dst, e_src):
    e_dst.winding += e_src.winding
    e_dst.sym.winding += e_src.sym.winding


def _f32(x):
    return float(np.float32(x))


class _Sweep:
    """The state of one sweep (libtess keeps it in the tessellator object)."""

    def __init__(self, tess, mesh: Mesh):
        self.tess = tess
        self.mesh = mesh
        self.rule = tess.winding_rule
        self.event = None
        self.head = _Node(None)        # the edge dictionary
        self.pq = None

    # --- edge dictionary -------------------------------------------------------------

    def edge_leq(self, reg1, reg2) -> bool:
        """Whether reg1's upper edge is at or below reg2's at the sweep event.

        Both edges point right to left.  Edges ending at the event are
        ordered by slope, others by their t at the event's s.
        """
        event = self.event
        e1 = reg1.e_up
        e2 = reg2.e_up
        if e1.sym.org is event:
            if e2.sym.org is event:
                if vert_leq(e1.org, e2.org):
                    return edge_sign(e2.sym.org, e1.org, e2.org) <= 0
                return edge_sign(e1.sym.org, e2.org, e1.org) >= 0
            return edge_sign(e2.sym.org, event, e2.org) <= 0
        if e2.sym.org is event:
            return edge_sign(e1.sym.org, event, e1.org) >= 0
        t1 = G.edge_eval(e1.sym.org, event, e1.org)
        t2 = G.edge_eval(e2.sym.org, event, e2.org)
        return t1 >= t2

    def dict_insert_before(self, node, key):
        while True:
            node = node.prev
            if node.key is None or self.edge_leq(node.key, key):
                break
        new = _Node(key)
        new.next = node.next
        node.next.prev = new
        new.prev = node
        node.next = new
        return new

    def dict_search(self, key):
        node = self.head
        while True:
            node = node.next
            if node.key is None or self.edge_leq(key, node.key):
                return node

    @staticmethod
    def dict_delete(node):
        node.next.prev = node.prev
        node.prev.next = node.next

    # --- regions ---------------------------------------------------------------------

    def delete_region(self, reg):
        reg.e_up.active_region = None
        self.dict_delete(reg.node_up)

    def fix_upper_edge(self, reg, new_edge):
        """Replace a temporary upper edge (see connect_right_vertex) by ``new_edge``."""
        Mesh.delete(reg.e_up)
        reg.fix_upper_edge = False
        reg.e_up = new_edge
        new_edge.active_region = reg

    def top_left_region(self, reg):
        org = reg.e_up.org
        while True:
            reg = _above(reg)
            if reg.e_up.org is not org:
                break
        if reg.fix_upper_edge:
            e = Mesh.connect(_below(reg).e_up.sym, reg.e_up.lnext)
            self.fix_upper_edge(reg, e)
            reg = _above(reg)
        return reg

    @staticmethod
    def top_right_region(reg):
        dst = reg.e_up.sym.org
        while True:
            reg = _above(reg)
            if reg.e_up.sym.org is not dst:
                return reg

    def add_region_below(self, reg_above, e_new_up):
        reg = _Region(e_new_up)
        reg.node_up = self.dict_insert_before(reg_above.node_up, reg)
        e_new_up.active_region = reg
        return reg

    def is_winding_inside(self, n: int) -> bool:
        rule = self.rule
        if rule == _ODD:
            return bool(n & 1)
        if rule == _NONZERO:
            return n != 0
        if rule == _POSITIVE:
            return n > 0
        if rule == _NEGATIVE:
            return n < 0
        return n >= 2 or n <= -2

    def compute_winding(self, reg):
        reg.winding_number = _above(reg).winding_number + reg.e_up.winding
        reg.inside = self.is_winding_inside(reg.winding_number)

    def finish_region(self, reg):
        """Copy the region's inside flag to its face and drop the region."""
        e = reg.e_up
        f = e.lface
        f.inside = reg.inside
        f.an_edge = e            # where tessellate_mono_region starts looking
        self.delete_region(reg)

    def finish_left_regions(self, reg_first, reg_last):
        """Finish the regions between left-going edges of the event, from reg_first down
        to (not including) reg_last (None: as far as they go); relink the mesh so the
        edge order around the vertex is the dictionary's.  Returns the lowest edge."""
        reg_prev = reg_first
        e_prev = reg_first.e_up
        while reg_prev is not reg_last:
            reg_prev.fix_upper_edge = False
            reg = _below(reg_prev)
            e = reg.e_up
            if e.org is not e_prev.org:
                if not reg.fix_upper_edge:
                    self.finish_region(reg_prev)
                    break
                e = Mesh.connect(e_prev.lprev, e.sym)
                self.fix_upper_edge(reg, e)
            if e_prev.onext is not e:
                Mesh.splice(e.oprev, e)
                Mesh.splice(e_prev, e)
            self.finish_region(reg_prev)
            e_prev = reg.e_up
            reg_prev = reg
        return e_prev

    def add_right_edges(self, reg_up, e_first, e_last, e_top_left, clean_up):
        """Insert the right-going edges e_first .. (e_last excluded, CCW) of one vertex
        below reg_up, set their regions' winding numbers, and with ``clean_up`` walk
        the dirty regions."""
        e = e_first
        while True:
            self.add_region_below(reg_up, e.sym)
            e = e.onext
            if e is e_last:
                break
        if e_top_left is None:
            e_top_left = _below(reg_up).e_up.rprev
        reg_prev = reg_up
        e_prev = e_top_left
        first_time = True
        while True:
            reg = _below(reg_prev)
            e = reg.e_up.sym
            if e.org is not e_prev.org:
                break
            if e.onext is not e_prev:
                Mesh.splice(e.oprev, e)
                Mesh.splice(e_prev.oprev, e)
            reg.winding_number = reg_prev.winding_number - e.winding
            reg.inside = self.is_winding_inside(reg.winding_number)
            # Two edges with the same slope are merged before any intersection test.
            reg_prev.dirty = True
            if not first_time and self.check_for_right_splice(reg_prev):
                _add_winding(e, e_prev)
                self.delete_region(reg_prev)
                Mesh.delete(e_prev)
            first_time = False
            reg_prev = reg
            e_prev = e
        reg_prev.dirty = True
        if clean_up:
            self.walk_dirty_regions(reg_prev)

    # --- combine ---------------------------------------------------------------------

    def call_combine(self, isect, data, weights, needed):
        coords = list(isect.coords)
        isect.data = None
        found, out = self.tess._combine(coords, data, weights)
        if found:
            isect.data = out
        else:
            if not needed:
                isect.data = data[0]
            elif not self.tess._fatal:
                # Intersecting edges and nobody to name the new vertex.
                self.tess._error(GLU_TESS_NEED_COMBINE_CALLBACK)
                self.tess._fatal = True

    def splice_merge_vertices(self, e1, e2):
        """Merge e2.org into e1.org (equal positions)."""
        data = [e1.org.data, e2.org.data, None, None]
        self.call_combine(e1.org, data, [0.5, 0.5, 0.0, 0.0], False)
        Mesh.splice(e1, e2)

    @staticmethod
    def _vertex_weights(isect, org, dst, weights, k):
        t1 = G.vert_l1_dist(org, isect)
        t2 = G.vert_l1_dist(dst, isect)
        # The weights are GLfloat in libtess, and rounded before they are used.
        w0 = _f32(0.5 * t2 / (t1 + t2))
        w1 = _f32(0.5 * t1 / (t1 + t2))
        weights[k] = w0
        weights[k + 1] = w1
        c = isect.coords
        oc, dc = org.coords, dst.coords
        c[0] += w0 * oc[0] + w1 * dc[0]
        c[1] += w0 * oc[1] + w1 * dc[1]
        c[2] += w0 * oc[2] + w1 * dc[2]

    def get_intersect_data(self, isect, org_up, dst_up, org_lo, dst_lo):
        data = [org_up.data, dst_up.data, org_lo.data, dst_lo.data]
        weights = [0.0] * 4
        isect.coords = [0.0, 0.0, 0.0]
        self._vertex_weights(isect, org_up, dst_up, weights, 0)
        self._vertex_weights(isect, org_lo, dst_lo, weights, 2)
        self.call_combine(isect, data, weights, True)

    # --- dictionary invariants -------------------------------------------------------

    def check_for_right_splice(self, reg_up) -> bool:
        """Make eUp.org lie above eLo or eLo.org below eUp (whichever origin is left-most),
        splicing a vertex into the other edge when numerics say otherwise."""
        reg_lo = _below(reg_up)
        e_up = reg_up.e_up
        e_lo = reg_lo.e_up
        if vert_leq(e_up.org, e_lo.org):
            if edge_sign(e_lo.sym.org, e_up.org, e_lo.org) > 0:
                return False
            if not vert_eq(e_up.org, e_lo.org):
                Mesh.split_edge(e_lo.sym)
                Mesh.splice(e_up, e_lo.oprev)
                reg_up.dirty = reg_lo.dirty = True
            elif e_up.org is not e_lo.org:
                self.pq.delete(e_up.org.pq_handle)
                self.splice_merge_vertices(e_lo.oprev, e_up)
        else:
            if edge_sign(e_up.sym.org, e_lo.org, e_up.org) < 0:
                return False
            _above(reg_up).dirty = reg_up.dirty = True
            Mesh.split_edge(e_up.sym)
            Mesh.splice(e_lo.oprev, e_up)
        return True

    def check_for_left_splice(self, reg_up) -> bool:
        """The same at the destinations (which should hold, but splits move things)."""
        reg_lo = _below(reg_up)
        e_up = reg_up.e_up
        e_lo = reg_lo.e_up
        if vert_leq(e_up.sym.org, e_lo.sym.org):
            if edge_sign(e_up.sym.org, e_lo.sym.org, e_up.org) < 0:
                return False
            _above(reg_up).dirty = reg_up.dirty = True
            e = Mesh.split_edge(e_up)
            Mesh.splice(e_lo.sym, e)
            e.lface.inside = reg_up.inside
        else:
            if edge_sign(e_lo.sym.org, e_up.sym.org, e_lo.org) > 0:
                return False
            reg_up.dirty = reg_lo.dirty = True
            e = Mesh.split_edge(e_lo)
            Mesh.splice(e_up.lnext, e_lo.sym)
            e.rface.inside = reg_up.inside
        return True

    def check_for_intersect(self, reg_up) -> bool:
        """Intersect reg_up's upper and lower edges if they cross.  True when this
        recursed into add_right_edges (the dirty regions are then all clean)."""
        reg_lo = _below(reg_up)
        e_up = reg_up.e_up
        e_lo = reg_lo.e_up
        org_up = e_up.org
        org_lo = e_lo.org
        dst_up = e_up.sym.org
        dst_lo = e_lo.sym.org
        event = self.event
        if org_up is org_lo:
            return False
        t_min_up = org_up.t if org_up.t <= dst_up.t else dst_up.t
        t_max_lo = org_lo.t if org_lo.t >= dst_lo.t else dst_lo.t
        if t_min_up > t_max_lo:
            return False
        if vert_leq(org_up, org_lo):
            if edge_sign(dst_lo, org_up, org_lo) > 0:
                return False
        else:
            if edge_sign(dst_up, org_lo, org_up) < 0:
                return False

        isect = Vertex()
        G.edge_intersect(dst_up, org_up, dst_lo, org_lo, isect)
        # A point left of the sweep line (rounding) is moved onto the event ...
        if vert_leq(isect, event):
            isect.s = event.s
            isect.t = event.t
        # ... and one right of the right-most origin onto that origin.
        org_min = org_up if vert_leq(org_up, org_lo) else org_lo
        if vert_leq(org_min, isect):
            isect.s = org_min.s
            isect.t = org_min.t

        if vert_eq(isect, org_up) or vert_eq(isect, org_lo):
            self.check_for_right_splice(reg_up)
            return False

        if ((not vert_eq(dst_up, event) and edge_sign(dst_up, event, isect) >= 0)
                or (not vert_eq(dst_lo, event) and edge_sign(dst_lo, event, isect) <= 0)):
            # The new edges would pass on the wrong side of the event (rounding).
            if dst_lo is event:
                Mesh.split_edge(e_up.sym)
                Mesh.splice(e_lo.sym, e_up)
                reg_up = self.top_left_region(reg_up)
                e_up = _below(reg_up).e_up
                self.finish_left_regions(_below(reg_up), reg_lo)
                self.add_right_edges(reg_up, e_up.oprev, e_up, e_up, True)
                return True
            if dst_up is event:
                Mesh.split_edge(e_lo.sym)
                Mesh.splice(e_up.lnext, e_lo.oprev)
                reg_lo = reg_up
                reg_up = self.top_right_region(reg_up)
                e = _below(reg_up).e_up.rprev
                reg_lo.e_up = e_lo.oprev
                e_lo = self.finish_left_regions(reg_lo, None)
                self.add_right_edges(reg_up, e_lo.onext, e_up.rprev, e, True)
                return True
            # From connect_right_vertex: split an edge passing on the wrong side and
            # leave the splicing to it.
            if edge_sign(dst_up, event, isect) >= 0:
                _above(reg_up).dirty = reg_up.dirty = True
                Mesh.split_edge(e_up.sym)
                e_up.org.s = event.s
                e_up.org.t = event.t
            if edge_sign(dst_lo, event, isect) <= 0:
                reg_up.dirty = reg_lo.dirty = True
                Mesh.split_edge(e_lo.sym)
                e_lo.org.s = event.s
                e_lo.org.t = event.t
            return False

        # General case: split both edges and join them at the new vertex.
        Mesh.split_edge(e_up.sym)
        Mesh.split_edge(e_lo.sym)
        Mesh.splice(e_lo.oprev, e_up)
        e_up.org.s = isect.s
        e_up.org.t = isect.t
        e_up.org.pq_handle = self.pq.insert(e_up.org)
        self.get_intersect_data(e_up.org, org_up, dst_up, org_lo, dst_lo)
        _above(reg_up).dirty = reg_up.dirty = reg_lo.dirty = True
        return False

    def walk_dirty_regions(self, reg_up):
        """Restore the dictionary invariants in every dirty region, bottom up."""
        reg_lo = _below(reg_up)
        while True:
            while reg_lo.dirty:
                reg_up = reg_lo
                reg_lo = _below(reg_lo)
            if not reg_up.dirty:
                reg_lo = reg_up
                reg_up = _above(reg_up)
                if reg_up is None or not reg_up.dirty:
                    return
            reg_up.dirty = False
            e_up = reg_up.e_up
            e_lo = reg_lo.e_up
            if e_up.sym.org is not e_lo.sym.org:
                if self.check_for_left_splice(reg_up):
                    # A temporary edge is no longer needed once spliced.
                    if reg_lo.fix_upper_edge:
                        self.delete_region(reg_lo)
                        Mesh.delete(e_lo)
                        reg_lo = _below(reg_up)
                        e_lo = reg_lo.e_up
                    elif reg_up.fix_upper_edge:
                        self.delete_region(reg_up)
                        Mesh.delete(e_up)
                        reg_up = _above(reg_lo)
                        e_up = reg_up.e_up
            if e_up.org is not e_lo.org:
                if (e_up.sym.org is not e_lo.sym.org
                        and not reg_up.fix_upper_edge and not reg_lo.fix_upper_edge
                        and (e_up.sym.org is self.event or e_lo.sym.org is self.event)):
                    # check_for_intersect may fall back on the event as the crossing.
                    if self.check_for_intersect(reg_up):
                        return
                else:
                    self.check_for_right_splice(reg_up)
            if e_up.org is e_lo.org and e_up.sym.org is e_lo.sym.org:
                # A two-edge loop: merge the edges.
                _add_winding(e_lo, e_up)
                self.delete_region(reg_up)
                Mesh.delete(e_up)
                reg_up = _above(reg_lo)

    # --- events ----------------------------------------------------------------------

    def connect_right_vertex(self, reg_up, e_bottom_left):
        """Connect an event with only left-going edges to the unprocessed part, with a
        temporary ("fixable") edge to the nearer chain when nothing degenerate happens."""
        e_top_left = e_bottom_left.onext
        reg_lo = _below(reg_up)
        e_up = reg_up.e_up
        e_lo = reg_lo.e_up
        degenerate = False
        if e_up.sym.org is not e_lo.sym.org:
            self.check_for_intersect(reg_up)
        # The upper or lower edge may now pass through the event.
        if vert_eq(e_up.org, self.event):
            Mesh.splice(e_top_left.oprev, e_up)
            reg_up = self.top_left_region(reg_up)
            e_top_left = _below(reg_up).e_up
            self.finish_left_regions(_below(reg_up), reg_lo)
            degenerate = True
        if vert_eq(e_lo.org, self.event):
            Mesh.splice(e_bottom_left, e_lo.oprev)
            e_bottom_left = self.finish_left_regions(reg_lo, None)
            degenerate = True
        if degenerate:
            self.add_right_edges(reg_up, e_bottom_left.onext, e_top_left, e_top_left, True)
            return
        e_new = e_lo.oprev if vert_leq(e_lo.org, e_up.org) else e_up
        e_new = Mesh.connect(e_bottom_left.lprev, e_new)
        # No clean-up yet: e_new must be marked temporary before anything can remove it.
        self.add_right_edges(reg_up, e_new, e_new.onext, e_new.onext, False)
        e_new.sym.active_region.fix_upper_edge = True
        self.walk_dirty_regions(reg_up)

    def connect_left_degenerate(self, reg_up, v_event):
        """The event lies on an already-processed edge or vertex."""
        e = reg_up.e_up
        if vert_eq(e.org, v_event):
            # Unreachable with zero tolerance (equal vertices are merged first).
            self.splice_merge_vertices(e, v_event.an_edge)
            return
        if not vert_eq(e.sym.org, v_event):
            # The event lies on edge e: split e there.
            Mesh.split_edge(e.sym)
            if reg_up.fix_upper_edge:
                Mesh.delete(e.onext)
                reg_up.fix_upper_edge = False
            Mesh.splice(v_event.an_edge, e)
            self.sweep_event(v_event)
            return
        # Unreachable with zero tolerance: the event is e.dst, already processed.
        reg_up = self.top_right_region(reg_up)
        reg = _below(reg_up)
        e_top_right = reg.e_up.sym
        e_top_left = e_last = e_top_right.onext
        if reg.fix_upper_edge:
            self.delete_region(reg)
            Mesh.delete(e_top_right)
            e_top_right = e_top_left.oprev
        Mesh.splice(v_event.an_edge, e_top_right)
        if not G.edge_goes_left(e_top_left):
            e_top_left = None
        self.add_right_edges(reg_up, e_top_right.onext, e_last, e_top_left, True)

    def connect_left_vertex(self, v_event):
        """Connect an event with only right-going edges to the processed part."""
        tmp = _Region(v_event.an_edge.sym)
        reg_up = self.dict_search(tmp).key
        reg_lo = _below(reg_up)
        e_up = reg_up.e_up
        e_lo = reg_lo.e_up
        if edge_sign(e_up.sym.org, v_event, e_up.org) == 0:
            self.connect_left_degenerate(reg_up, v_event)
            return
        # Connect to the right-most processed vertex of either chain.
        reg = reg_up if vert_leq(e_lo.sym.org, e_up.sym.org) else reg_lo
        if reg_up.inside or reg.fix_upper_edge:
            if reg is reg_up:
                e_new = Mesh.connect(v_event.an_edge.sym, e_up.lnext)
            else:
                e_new = Mesh.connect(e_lo.dnext, v_event.an_edge).sym
            if reg.fix_upper_edge:
                self.fix_upper_edge(reg, e_new)
            else:
                self.compute_winding(self.add_region_below(reg_up, e_new))
            self.sweep_event(v_event)
        else:
            # Outside the polygon: no need to connect it to anything.
            self.add_right_edges(reg_up, v_event.an_edge, v_event.an_edge, None, True)

    def sweep_event(self, v_event):
        self.event = v_event
        # Is the event the right end of an edge already in the dictionary?
        e = v_event.an_edge
        while e.active_region is None:
            e = e.onext
            if e is v_event.an_edge:
                self.connect_left_vertex(v_event)
                return
        reg_up = self.top_left_region(e.active_region)
        reg = _below(reg_up)
        e_top_left = reg.e_up
        e_bottom_left = self.finish_left_regions(reg, None)
        if e_bottom_left.onext is e_top_left:
            self.connect_right_vertex(reg_up, e_bottom_left)
        else:
            self.add_right_edges(reg_up, e_bottom_left.onext, e_top_left, e_top_left, True)

    # --- set-up and tear-down --------------------------------------------------------

    def add_sentinel(self, t):
        e = self.mesh.make_edge()
        e.org.s = _SENTINEL
        e.org.t = t
        e.sym.org.s = -_SENTINEL
        e.sym.org.t = t
        self.event = e.sym.org
        reg = _Region(e)
        reg.sentinel = True
        reg.node_up = self.dict_insert_before(self.head, reg)

    def remove_degenerate_edges(self):
        """Drop zero-length edges and contours of one or two edges."""
        e_head = self.mesh.e_head
        e = e_head.next
        while e is not e_head:
            e_next = e.next
            e_lnext = e.lnext
            if vert_eq(e.org, e.sym.org) and e.lnext.lnext is not e:
                self.splice_merge_vertices(e_lnext, e)
                Mesh.delete(e)
                e = e_lnext
                e_lnext = e.lnext
            if e_lnext.lnext is e:
                if e_lnext is not e:
                    if e_lnext is e_next or e_lnext is e_next.sym:
                        e_next = e_next.next
                    Mesh.delete(e_lnext)
                if e is e_next or e is e_next.sym:
                    e_next = e_next.next
                Mesh.delete(e)
            e = e_next

    def init_priority_queue(self):
        pq = self.pq = PriorityQueue()
        v_head = self.mesh.v_head
        v = v_head.next
        while v is not v_head:
            v.pq_handle = pq.insert(v)
            v = v.next
        pq.init()

    def remove_degenerate_faces(self):
        """Delete two-edge faces that splices on processed edges left behind."""
        f_head = self.mesh.f_head
        f = f_head.next
        while f is not f_head:
            f_next = f.next
            e = f.an_edge
            if e.lnext.lnext is e:
                _add_winding(e.onext, e)
                Mesh.delete(e)
            f = f_next

    def run(self):
        self.remove_degenerate_edges()
        self.init_priority_queue()
        self.add_sentinel(-_SENTINEL)
        self.add_sentinel(_SENTINEL)
        pq = self.pq
        while True:
            v = pq.extract_min()
            if v is None:
                break
            while True:
                v_next = pq.minimum()
                if v_next is None or not vert_eq(v_next, v):
                    break
                # Merge all vertices at one position before the event.
                v_next = pq.extract_min()
                self.splice_merge_vertices(v.an_edge, v_next.an_edge)
            self.sweep_event(v)
        # Only the sentinels (and at most one temporary edge) remain.
        while self.head.next.key is not None:
            self.delete_region(self.head.next.key)
        self.remove_degenerate_faces()


def compute_interior(tess, mesh: Mesh) -> None:
    """Sweep ``mesh`` (projected) and mark each face inside/outside by ``tess``'s winding
    rule; every inside face comes out monotone.  Sets ``tess._fatal`` when edges
    intersect and no combine callback supplied the new vertex's data."""
    tess._fatal = False
    _Sweep(tess, mesh).run()
