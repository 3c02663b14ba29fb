"""The GLU polygon tessellator (SGI libtess): winding rules, holes, combine, edge flags.

Every polygon is tessellated with the GL entry points themselves as the
callbacks, as the classic demos do (GLU_TESS_BEGIN glBegin, GLU_TESS_VERTEX
glVertex3dv or a colour-and-vertex function, GLU_TESS_END glEnd), so each
image depends on the tessellator producing libGLU's primitives: a wrong
winding decision leaves a hole or fills one, a combine vertex with the
wrong weights shows as a colour seam, and GL_LINE mode shows every
triangle edge, or with glEdgeFlag as the edge-flag callback only the
boundary's (tess_edge_flag_outlines).  The callback sequences themselves are
compared call by call in tests/glu/test_glu_tess_mesa.py.
"""

from __future__ import annotations

import math

from ._registry import scene


def _star(n=5, step=2, r=0.9, cx=0.0, cy=0.0):
    pts = [(cx + r * math.sin(2 * math.pi * i * step / n), cy + r * math.cos(2 * math.pi * i * step / n), 0.0)
           for i in range(n)]
    return pts


def _colour_vertex(GL):
    """The vertex callback of a tessellation whose vertex data is (x, y, z, r, g, b)."""
    def vertex(d):
        GL.glColor3d(d[3], d[4], d[5])
        GL.glVertex3d(d[0], d[1], d[2])
    return vertex


def _combine_colour(coords, data, weights):
    """A new vertex at ``coords`` with the weighted colour of the vertices it combines."""
    rgb = [0.0, 0.0, 0.0]
    for d, w in zip(data, weights):
        if d is not None:
            for k in range(3):
                rgb[k] += w * d[3 + k]
    return (coords[0], coords[1], coords[2], rgb[0], rgb[1], rgb[2])


def _tessellate(GL, GLU, contours, rule=None, boundary=False, vertex=None, combine=None,
                edge_flags=False, normal=None):
    tess = GLU.gluNewTess()
    GLU.gluTessCallback(tess, GLU.GLU_TESS_BEGIN, GL.glBegin)
    GLU.gluTessCallback(tess, GLU.GLU_TESS_VERTEX, vertex or GL.glVertex3dv)
    GLU.gluTessCallback(tess, GLU.GLU_TESS_END, GL.glEnd)
    if combine is not None:
        GLU.gluTessCallback(tess, GLU.GLU_TESS_COMBINE, combine)
    if edge_flags:
        GLU.gluTessCallback(tess, GLU.GLU_TESS_EDGE_FLAG, GL.glEdgeFlag)
    if rule is not None:
        GLU.gluTessProperty(tess, GLU.GLU_TESS_WINDING_RULE, rule)
    if boundary:
        GLU.gluTessProperty(tess, GLU.GLU_TESS_BOUNDARY_ONLY, GL.GL_TRUE)
    if normal is not None:
        GLU.gluTessNormal(tess, *normal)
    GLU.gluTessBeginPolygon(tess, None)
    for contour in contours:
        GLU.gluTessBeginContour(tess)
        for v in contour:
            GLU.gluTessVertex(tess, v[:3], v)
        GLU.gluTessEndContour(tess)
    GLU.gluTessEndPolygon(tess)
    GLU.gluDeleteTess(tess)


def _cell(GL, col, row, cols, rows, w, h):
    cw, ch = w // cols, h // rows
    GL.glViewport(col * cw, (rows - 1 - row) * ch, cw, ch)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


_W = 128

#: A concave polygon with a notch at the top, and a hole (both counter-clockwise / clockwise).
_OUTER = [(-0.9, -0.9, 0.0), (0.9, -0.9, 0.0), (0.9, 0.9, 0.0), (0.0, 0.3, 0.0),
          (-0.9, 0.9, 0.0)]
_HOLE = [(-0.4, -0.5, 0.0), (-0.4, 0.0, 0.0), (0.5, 0.0, 0.0), (0.5, -0.5, 0.0)]


def _combine_position(coords, data, weights):
    """Combine callback: the new vertex is just its position."""
    return (coords[0], coords[1], coords[2])


@scene(_W, _W, tags=("glu", "tessellator", "winding", "combine"))
def tess_star_winding_rules(GL, GLU):
    """A self-intersecting star under ODD, NONZERO, ABS_GEQ_TWO and NEGATIVE (normal +z), with
    a combine callback interpolating the vertex colours."""
    GL.glClearColor(0.1, 0.1, 0.14, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glShadeModel(GL.GL_SMOOTH)
    colours = [(1.0, 0.2, 0.2), (1.0, 0.9, 0.2), (0.2, 1.0, 0.3), (0.2, 0.6, 1.0), (0.9, 0.3, 1.0)]
    # The star winds clockwise seen from +z.  With the normal computed the tessellator
    # flips it to wind positively; given as +z its windings stay -1 and -2.
    cells = [(GLU.GLU_TESS_WINDING_ODD, None), (GLU.GLU_TESS_WINDING_NONZERO, None),
             (GLU.GLU_TESS_WINDING_ABS_GEQ_TWO, None),
             (GLU.GLU_TESS_WINDING_NEGATIVE, (0.0, 0.0, 1.0))]
    contour = [p + c for p, c in zip(_star(), colours)]
    for k, (rule, normal) in enumerate(cells):
        _cell(GL, k % 2, k // 2, 2, 2, _W, _W)
        _tessellate(GL, GLU, [contour], rule=rule, vertex=_colour_vertex(GL),
                    combine=_combine_colour, normal=normal)


@scene(_W, _W, tags=("glu", "tessellator", "hole", "boundary", "edge-flag"))
def tess_polygon_with_hole(GL, GLU):
    """A concave polygon with a hole (filled, boundary, GL_LINE triangles), a {7/3} star and
    two crossing squares under NONZERO and ABS_GEQ_TWO."""
    GL.glClearColor(0.08, 0.08, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    outer, hole, combine = _OUTER, _HOLE, _combine_position
    # Top left: filled, with the boundary drawn on top.
    _cell(GL, 0, 0, 2, 2, _W, _W)
    GL.glColor3f(0.3, 0.7, 1.0)
    _tessellate(GL, GLU, [outer, hole], combine=combine)
    GL.glColor3f(1.0, 1.0, 0.3)
    _tessellate(GL, GLU, [outer, hole], boundary=True, combine=combine)
    # Top right: GL_LINE polygons without edge flags show every triangle edge ...
    _cell(GL, 1, 0, 2, 2, _W, _W)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    GL.glColor3f(0.9, 0.9, 0.9)
    _tessellate(GL, GLU, [outer, hole], combine=combine)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    # Bottom left: a {7/3} star, NONZERO, filled, and its ODD boundary as line loops.
    _cell(GL, 0, 1, 2, 2, _W, _W)
    star7 = _star(7, 3, 0.95)
    GL.glColor3f(0.6, 0.3, 0.9)
    _tessellate(GL, GLU, [star7], rule=GLU.GLU_TESS_WINDING_NONZERO, combine=combine)
    GL.glColor3f(1.0, 0.6, 0.3)
    _tessellate(GL, GLU, [star7], boundary=True, combine=combine)
    # Bottom right: two crossing squares: NONZERO (the union, tessellated with the
    # normal given as -z, so both contours wind negatively) and ABS_GEQ_TWO (the overlap).
    _cell(GL, 1, 1, 2, 2, _W, _W)
    a = [(-0.8, -0.8, 0.0), (0.3, -0.8, 0.0), (0.3, 0.3, 0.0), (-0.8, 0.3, 0.0)]
    b = [(-0.3, -0.3, 0.0), (0.8, -0.3, 0.0), (0.8, 0.8, 0.0), (-0.3, 0.8, 0.0)]
    GL.glColor3f(0.4, 1.0, 0.5)
    _tessellate(GL, GLU, [a, b], rule=GLU.GLU_TESS_WINDING_NONZERO, combine=combine,
                normal=(0.0, 0.0, -1.0))
    GL.glColor3f(1.0, 0.3, 0.6)
    _tessellate(GL, GLU, [a, b], rule=GLU.GLU_TESS_WINDING_ABS_GEQ_TWO, combine=combine)


@scene(_W, _W // 2, tags=("glu", "tessellator", "edge-flag", "polygon_mode"))
def tess_edge_flag_outlines(GL, GLU):
    """glEdgeFlag as the tessellator's edge-flag callback: in GL_LINE mode only the boundary
    edges of the independent triangles it then emits are drawn (left: a polygon with a
    hole; right: a {7/3} star under ODD), filled underneath."""
    GL.glClearColor(0.08, 0.08, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    outer, hole, combine = _OUTER, _HOLE, _combine_position
    for col, (contours, rule) in enumerate((([outer, hole], None),
                                             ([_star(7, 3, 0.95)], GLU.GLU_TESS_WINDING_ODD))):
        _cell(GL, col, 0, 2, 1, _W, _W // 2)
        GL.glColor3f(0.25, 0.35, 0.6)
        _tessellate(GL, GLU, contours, rule=rule, combine=combine, edge_flags=True)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
        GL.glColor3f(1.0, 0.9, 0.4)
        _tessellate(GL, GLU, contours, rule=rule, combine=combine, edge_flags=True)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
        GL.glEdgeFlag(GL.GL_TRUE)
