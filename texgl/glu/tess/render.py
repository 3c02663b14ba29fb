"""Output of the tessellation through the client's callbacks (SGI libtess render.c).

Three paths, as libGLU chooses them:

* :func:`render_cache` -- a single contour of at most 100 vertices with no
  edge-flag callback is first tried as one fan from its first vertex: if
  every fan triangle has the same orientation about the normal (computed
  from the vertices when none was given) it is emitted as GL_TRIANGLES
  (3 vertices), GL_TRIANGLE_FAN, or GL_LINE_LOOP for boundary-only output,
  in the contour's order or reversed; otherwise the general path runs;
* :func:`render_mesh` -- the triangulated mesh, face by face in mesh order,
  each unmarked inside triangle grouped greedily into the largest fan or
  strip through it (three fans, three strips tried); triangles in no group
  of two or more are collected and emitted last as one GL_TRIANGLES.  With
  an edge-flag callback every triangle is such a "lonely" triangle, and the
  flag is reported whenever it changes (an edge is a boundary edge when the
  face across it is outside);
* :func:`render_boundary` -- boundary-only output: one GL_LINE_LOOP per
  inside face of the boundary mesh.
"""

from __future__ import annotations

__all__ = ["render_mesh", "render_boundary", "render_cache"]

GL_LINE_LOOP = 0x0002
GL_TRIANGLES = 0x0004
GL_TRIANGLE_STRIP = 0x0005
GL_TRIANGLE_FAN = 0x0006

_ODD, _NONZERO, _POSITIVE, _NEGATIVE, _ABS_GEQ_TWO = 100130, 100131, 100132, 100133, 100134
_SIGN_INCONSISTENT = 2


def _marked(f) -> bool:
    return not f.inside or f.marked


class _Trail:
    """Faces marked while measuring a candidate fan or strip, unmarked afterwards."""

    def __init__(self):
        self.faces = []

    def add(self, f):
        f.marked = True
        self.faces.append(f)

    def free(self):
        for f in self.faces:
            f.marked = False


def _maximum_fan(e_orig):
    """(size, start edge, renderer) of the largest fan around e_orig.org."""
    size = 0
    trail = _Trail()
    e = e_orig
    while not _marked(e.lface):
        trail.add(e.lface)
        size += 1
        e = e.onext
    e = e_orig
    while not _marked(e.rface):
        trail.add(e.rface)
        size += 1
        e = e.oprev
    trail.free()
    return size, e, _render_fan


def _maximum_strip(e_orig):
    """(size, start edge, renderer) of the largest CCW strip through e_orig.lface.

    A strip must have an even number of triangles on one side of e_orig to
    keep them all counter-clockwise; when both sides are odd one is shortened.
    """
    head_size = tail_size = 0
    trail = _Trail()
    e = e_orig
    while not _marked(e.lface):
        trail.add(e.lface)
        tail_size += 1
        e = e.dprev
        if _marked(e.lface):
            break
        trail.add(e.lface)
        tail_size += 1
        e = e.onext
    e_tail = e
    e = e_orig
    while not _marked(e.rface):
        trail.add(e.rface)
        head_size += 1
        e = e.oprev
        if _marked(e.rface):
            break
        trail.add(e.rface)
        head_size += 1
        e = e.dnext
    e_head = e
    size = tail_size + head_size
    if tail_size % 2 == 0:
        start = e_tail.sym
    elif head_size % 2 == 0:
        start = e_head
    else:
        size -= 1
        start = e_head.onext
    trail.free()
    return size, start, _render_strip


def _render_fan(out, e, size):
    out.begin(GL_TRIANGLE_FAN)
    out.vertex(e.org.data)
    out.vertex(e.sym.org.data)
    while not _marked(e.lface):
        e.lface.marked = True
        e = e.onext
        out.vertex(e.sym.org.data)
    out.end()


def _render_strip(out, e, size):
    out.begin(GL_TRIANGLE_STRIP)
    out.vertex(e.org.data)
    out.vertex(e.sym.org.data)
    while not _marked(e.lface):
        e.lface.marked = True
        e = e.dprev
        out.vertex(e.org.data)
        if _marked(e.lface):
            break
        e.lface.marked = True
        e = e.onext
        out.vertex(e.sym.org.data)
    out.end()


def _render_lonely_triangles(out, faces, flag_boundary):
    out.begin(GL_TRIANGLES)
    edge_state = -1            # forces the flag out before the first vertex
    for f in faces:
        e = f.an_edge
        while True:
            if flag_boundary:
                # The flag goes TRUE before the first vertex of a boundary edge.
                new_state = 0 if e.rface.inside else 1
                if edge_state != new_state:
                    edge_state = new_state
                    out.edge_flag(edge_state)
            out.vertex(e.org.data)
            e = e.lnext
            if e is f.an_edge:
                break
    out.end()


def render_mesh(out, mesh, flag_boundary: bool) -> None:
    """Emit the inside triangles of ``mesh`` as fans, strips and lonely triangles."""
    f_head = mesh.f_head
    f = f_head.next
    while f is not f_head:
        f.marked = False
        f = f.next
    lonely = []                # libtess pushes these on a stack: emitted newest first
    f = f_head.next
    while f is not f_head:
        if f.inside and not f.marked:
            e = f.an_edge
            best = (1, e, None)
            if not flag_boundary:
                for cand in (_maximum_fan(e), _maximum_fan(e.lnext), _maximum_fan(e.lprev),
                             _maximum_strip(e), _maximum_strip(e.lnext),
                             _maximum_strip(e.lprev)):
                    if cand[0] > best[0]:
                        best = cand
            size, start, render = best
            if render is None:
                start.lface.marked = True
                lonely.append(start.lface)
            else:
                render(out, start, size)
        f = f.next
    if lonely:
        _render_lonely_triangles(out, reversed(lonely), flag_boundary)


def render_boundary(out, mesh) -> None:
    f_head = mesh.f_head
    f = f_head.next
    while f is not f_head:
        if f.inside:
            out.begin(GL_LINE_LOOP)
            e = f.an_edge
            while True:
                out.vertex(e.org.data)
                e = e.lnext
                if e is f.an_edge:
                    break
            out.end()
        f = f.next


def _fan_normal(cache, norm, check):
    """Sum-of-fan-triangles normal of the cached contour (check False), or the
    orientation of every fan triangle against ``norm``: 1 all CCW, -1 all CW, 0 all
    degenerate, _SIGN_INCONSISTENT otherwise (check True)."""
    v0 = cache[0][0]
    sign = 0
    c = cache[1][0]
    xc, yc, zc = c[0] - v0[0], c[1] - v0[1], c[2] - v0[2]
    for k in range(2, len(cache)):
        xp, yp, zp = xc, yc, zc
        c = cache[k][0]
        xc, yc, zc = c[0] - v0[0], c[1] - v0[1], c[2] - v0[2]
        n0 = yp * zc - zp * yc
        n1 = zp * xc - xp * zc
        n2 = xp * yc - yp * xc
        dot = n0 * norm[0] + n1 * norm[1] + n2 * norm[2]
        if not check:
            # Back-facing triangles count reversed, so a bow-tie still gets a
            # sensible normal rather than numerical noise.
            if dot >= 0:
                norm[0] += n0
                norm[1] += n1
                norm[2] += n2
            else:
                norm[0] -= n0
                norm[1] -= n1
                norm[2] -= n2
        elif dot != 0:
            if dot > 0:
                if sign < 0:
                    return _SIGN_INCONSISTENT
                sign = 1
            else:
                if sign > 0:
                    return _SIGN_INCONSISTENT
                sign = -1
    return sign


def render_cache(out, cache, normal, winding_rule, boundary_only) -> bool:
    """Try the single cached contour as one fan; False when the general path must run.

    ``cache`` is a list of (coords, data).
    """
    if len(cache) < 3:
        return True                        # degenerate: no output
    norm = list(normal)
    if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
        norm = [0.0, 0.0, 0.0]
        _fan_normal(cache, norm, False)
    sign = _fan_normal(cache, norm, True)
    if sign == _SIGN_INCONSISTENT:
        return False
    if sign == 0:
        return True                        # all triangles degenerate
    if winding_rule == _POSITIVE and sign < 0:
        return True
    if winding_rule == _NEGATIVE and sign > 0:
        return True
    if winding_rule == _ABS_GEQ_TWO:
        return True
    out.begin(GL_LINE_LOOP if boundary_only else
              GL_TRIANGLE_FAN if len(cache) > 3 else GL_TRIANGLES)
    out.vertex(cache[0][1])
    if sign > 0:
        for k in range(1, len(cache)):
            out.vertex(cache[k][1])
    else:
        for k in range(len(cache) - 1, 0, -1):
            out.vertex(cache[k][1])
    out.end()
    return True
