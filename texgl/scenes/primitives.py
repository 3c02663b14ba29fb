"""Primitive assembly and rasterization: all ten glBegin modes flat and smooth,
clipping, culling, polygon modes, wide lines and points, fog, viewports, vertex
arrays and glRect.

Vertex coordinates carry odd fractions (.1 .. .9, points at .25) so that no
edge passes exactly through a pixel centre where primitives of different
colour meet, and no point or wide-line edge sits on one (ties are broken
differently by different rasterizers).
"""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import checker, make_texture, ortho, palette_texture, tex_quad

# Vertex colours cycled through in the mode scenes (alpha varies too).
VCOLORS = ((1.0, 0.15, 0.1, 1.0), (0.1, 0.9, 0.2, 0.8), (0.15, 0.3, 1.0, 0.6),
           (1.0, 0.9, 0.1, 0.9), (0.9, 0.2, 0.9, 0.7), (0.1, 0.9, 0.9, 1.0),
           (1.0, 1.0, 1.0, 0.5))


def _mode_vertices(GL):
    """(mode, vertices in 32x32 cell coordinates), one entry per glBegin mode."""
    return (
        (GL.GL_POINTS, ((5.25, 6.25), (15.25, 4.25), (26.25, 8.25), (8.25, 20.25),
                        (18.25, 16.25), (27.25, 27.25), (4.25, 28.25))),
        (GL.GL_LINES, ((3.3, 4.1), (28.6, 9.7), (4.2, 14.8), (27.9, 27.4), (6.1, 28.3), (15.7, 12.2))),
        (GL.GL_LINE_STRIP, ((3.2, 3.7), (12.9, 28.1), (20.3, 5.2), (28.7, 27.6))),
        (GL.GL_LINE_LOOP, ((4.1, 5.3), (27.2, 8.9), (22.6, 27.4), (6.8, 21.7))),
        (GL.GL_TRIANGLES, ((2.3, 2.8), (18.1, 3.4), (6.2, 17.9),
                           (14.7, 29.1), (29.3, 13.6), (28.4, 28.8))),
        (GL.GL_TRIANGLE_STRIP, ((2.4, 3.1), (3.3, 28.7), (11.6, 4.2), (13.1, 27.2),
                                (21.4, 2.9), (22.2, 29.3), (29.6, 5.7), (28.9, 26.4))),
        (GL.GL_TRIANGLE_FAN, ((15.7, 15.3), (29.1, 16.2), (25.4, 27.6), (14.3, 29.4),
                              (3.6, 22.8), (2.7, 8.1), (12.2, 2.6), (26.8, 4.4))),
        (GL.GL_QUADS, ((2.6, 2.3), (14.2, 3.1), (13.7, 14.6), (3.1, 13.2),
                       (16.3, 15.8), (29.4, 17.2), (28.1, 29.5), (17.6, 28.3))),
        (GL.GL_QUAD_STRIP, ((2.5, 3.3), (3.4, 28.6), (12.2, 2.7), (11.8, 27.9),
                            (20.9, 4.1), (21.3, 29.2), (29.4, 2.6), (28.7, 27.1))),
        (GL.GL_POLYGON, ((16.2, 2.4), (28.3, 9.1), (27.6, 23.2), (15.4, 29.6),
                         (3.7, 22.3), (4.3, 8.6))),
    )


def _modes_scene(GL, shade):
    ortho(GL, 160, 64)
    GL.glClearColor(0.12, 0.12, 0.12, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glShadeModel(shade)
    GL.glPointSize(3.0)
    for i, (mode, verts) in enumerate(_mode_vertices(GL)):
        ox, oy = 32 * (i % 5), 32 * (1 - i // 5)
        GL.glBegin(mode)
        for k, (x, y) in enumerate(verts):
            GL.glColor4f(*VCOLORS[k % len(VCOLORS)])
            GL.glVertex2f(ox + x, oy + y)
        GL.glEnd()


@scene(160, 64, tags=("primitives", "smooth", "lines", "points"))
def prim_modes_smooth(GL, GLU):
    """All ten glBegin modes, smooth shaded (top: POINTS..TRIANGLES, bottom: strips, fans, quads, polygon)."""
    _modes_scene(GL, GL.GL_SMOOTH)


@scene(160, 64, tags=("primitives", "flat", "lines", "points"))
def prim_modes_flat(GL, GLU):
    """All ten glBegin modes, flat shaded: each primitive takes its provoking vertex's colour."""
    _modes_scene(GL, GL.GL_FLAT)


@scene(128, 32, tags=("primitives", "smooth", "quads"))
def quad_split_smooth(GL, GLU):
    """Four-colour GL_QUADS, GL_QUAD_STRIP and GL_POLYGON quads: shows the diagonal each is split along."""
    ortho(GL, 128, 32)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    cols = ((1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0), (1.0, 1.0, 1.0, 0.4))
    quad = ((2.2, 2.7), (29.6, 3.3), (28.8, 29.4), (3.1, 28.6))
    for i, mode in enumerate((GL.GL_QUADS, GL.GL_POLYGON)):
        GL.glBegin(mode)
        for c, (x, y) in zip(cols, quad):
            GL.glColor4f(*c)
            GL.glVertex2f(32 * i + x, y)
        GL.glEnd()
    # Strip order 0, 1, 3, 2 describes the same quad.
    GL.glBegin(GL.GL_QUAD_STRIP)
    for k in (0, 3, 1, 2):
        GL.glColor4f(*cols[k])
        GL.glVertex2f(64 + quad[k][0], quad[k][1])
    GL.glEnd()
    # Reference: two explicit triangles along the 0-2 diagonal.
    GL.glBegin(GL.GL_TRIANGLES)
    for k in (0, 1, 2, 0, 2, 3):
        GL.glColor4f(*cols[k])
        GL.glVertex2f(96 + quad[k][0], quad[k][1])
    GL.glEnd()


@scene(96, 64, tags=("clip", "perspective", "texture"))
def clip_near_plane(GL, GLU):
    """A textured, smooth floor running behind the eye and a triangle with w < 0 vertices, clipped at near."""
    GL.glClearColor(0.4, 0.6, 0.9, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(60.0, 1.5, 0.3, 40.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.1, 0.7, 0.0, 0.3, 0.3, -5.0, 0.0, 1.0, 0.0)
    make_texture(GL, checker(8, 8, 1, (255, 255, 255, 255), (40, 40, 40, 255)))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glBegin(GL.GL_TRIANGLES)
    # Floor: two triangles from z = +6 (behind the eye) to z = -20.
    for (s, t, x, z, c) in ((0, 0, -5, 6, (1, 0.3, 0.3)), (3, 0, 5, 6, (0.3, 1, 0.3)),
                            (3, 8, 5, -20, (0.3, 0.3, 1)), (0, 0, -5, 6, (1, 0.3, 0.3)),
                            (3, 8, 5, -20, (0.3, 0.3, 1)), (0, 8, -5, -20, (1, 1, 0.3))):
        GL.glColor3f(*c)
        GL.glTexCoord2f(s, t)
        GL.glVertex3f(x, 0.0, z)
    GL.glEnd()
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.5, 0.0); GL.glVertex3f(-1.3, 0.2, 2.0)   # behind the eye
    GL.glColor3f(0.0, 0.8, 0.8); GL.glVertex3f(1.7, 1.2, -3.1)
    GL.glColor3f(0.8, 0.0, 0.8); GL.glVertex3f(-0.6, 2.1, -4.3)
    GL.glEnd()


@scene(64, 64, tags=("clip", "smooth"))
def clip_frustum_sides(GL, GLU):
    """Smooth triangles far outside the view volume on every side, and one beyond the far plane."""
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 0, 0); GL.glVertex2f(-3.1, -0.93)
    GL.glColor3f(0, 1, 0); GL.glVertex2f(2.7, -2.6)
    GL.glColor3f(0, 0, 1); GL.glVertex2f(0.21, 3.3)
    # Crosses the far plane (z = -1 in eye space is z_ndc = 1): cut along a slanted line.
    GL.glColor3f(1, 1, 1); GL.glVertex3f(-0.83, 0.61, -3.0)
    GL.glColor3f(1, 1, 0); GL.glVertex3f(0.91, 0.42, 0.5)
    GL.glColor3f(0, 1, 1); GL.glVertex3f(-0.17, 0.97, 0.9)
    GL.glEnd()


def _winding_pair(GL, ox, oy):
    """A counter-clockwise (left) and a clockwise (right) triangle, and a line."""
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.3, 0.2)
    GL.glVertex2f(ox + 2.3, oy + 4.2); GL.glVertex2f(ox + 14.6, oy + 5.1); GL.glVertex2f(ox + 7.9, oy + 27.3)
    GL.glColor3f(0.2, 0.6, 1.0)
    GL.glVertex2f(ox + 17.2, oy + 4.6); GL.glVertex2f(ox + 24.1, oy + 27.8); GL.glVertex2f(ox + 29.7, oy + 3.9)
    GL.glEnd()
    GL.glColor3f(1.0, 1.0, 0.3)
    GL.glBegin(GL.GL_LINES)
    GL.glVertex2f(ox + 2.3, oy + 29.6); GL.glVertex2f(ox + 29.7, oy + 29.6)
    GL.glEnd()


@scene(128, 32, tags=("cull",))
def cull_faces(GL, GLU):
    """glCullFace: no culling, BACK, FRONT, FRONT_AND_BACK (lines are never culled)."""
    ortho(GL, 128, 32)
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    for i, face in enumerate((None, GL.GL_BACK, GL.GL_FRONT, GL.GL_FRONT_AND_BACK)):
        if face is None:
            GL.glDisable(GL.GL_CULL_FACE)
        else:
            GL.glEnable(GL.GL_CULL_FACE)
            GL.glCullFace(face)
        _winding_pair(GL, 32 * i, 0)


@scene(64, 64, tags=("cull", "perspective", "depth"))
def cull_front_face_cw(GL, GLU):
    """glFrontFace(GL_CW) with back-face culling on a clockwise-wound rotated cube in perspective."""
    GL.glClearColor(0.15, 0.15, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45.0, 1.0, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.05, -0.03, -4.2)
    GL.glRotatef(31.0, 1.0, 0.0, 0.0)
    GL.glRotatef(-38.0, 0.0, 1.0, 0.0)
    GL.glFrontFace(GL.GL_CW)
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glCullFace(GL.GL_BACK)
    # Faces wound clockwise seen from outside.
    faces = (((-1, -1, 1), (-1, 1, 1), (1, 1, 1), (1, -1, 1)),
             ((-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1)),
             ((-1, 1, -1), (1, 1, -1), (1, 1, 1), (-1, 1, 1)),
             ((-1, -1, -1), (-1, -1, 1), (1, -1, 1), (1, -1, -1)),
             ((1, -1, -1), (1, -1, 1), (1, 1, 1), (1, 1, -1)),
             ((-1, -1, -1), (-1, 1, -1), (-1, 1, 1), (-1, -1, 1)))
    colors = ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1))
    GL.glBegin(GL.GL_QUADS)
    for face, c in zip(faces, colors):
        GL.glColor3f(*c)
        for v in face:
            GL.glVertex3f(*v)
    GL.glEnd()
    GL.glFrontFace(GL.GL_CCW)


@scene(96, 64, tags=("polygon_mode", "lines", "points", "cull"))
def polygon_modes(GL, GLU):
    """glPolygonMode: FRONT as GL_LINE, BACK as GL_POINT; then FRONT_AND_BACK FILL and LINE quads."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.05, 0.05, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPointSize(3.0)
    GL.glPolygonMode(GL.GL_FRONT, GL.GL_LINE)
    GL.glPolygonMode(GL.GL_BACK, GL.GL_POINT)
    _winding_pair(GL, 0.25, 32.25)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    _winding_pair(GL, 32.25, 32.25)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    # An unfilled quad shows its outline only, not the diagonal it is split along.
    GL.glBegin(GL.GL_QUADS)
    GL.glColor3f(1, 0.5, 0); GL.glVertex2f(66.3, 34.2)
    GL.glColor3f(0, 1, 0.5); GL.glVertex2f(93.6, 36.1)
    GL.glColor3f(0.5, 0, 1); GL.glVertex2f(90.7, 61.4)
    GL.glColor3f(1, 1, 1); GL.glVertex2f(68.2, 59.3)
    GL.glEnd()
    GL.glShadeModel(GL.GL_FLAT)
    GL.glBegin(GL.GL_POLYGON)
    for k, (x, y) in enumerate(((12.3, 3.2), (40.6, 4.1), (58.7, 15.3), (44.2, 28.6), (9.1, 24.8))):
        GL.glColor3f(*VCOLORS[k][:3])
        GL.glVertex2f(x, y)
    GL.glEnd()
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    GL.glLineWidth(2.0)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1, 1, 0); GL.glVertex2f(64.3, 4.3)
    GL.glColor3f(0, 1, 1); GL.glVertex2f(92.7, 8.2)
    GL.glColor3f(1, 0, 1); GL.glVertex2f(75.6, 27.7)
    GL.glEnd()
    GL.glLineWidth(1.0)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)


def _line_width_columns(GL, segs, smooth=True):
    """Draw ``segs`` once per width 1, 2, 3, 5, in 24-pixel columns."""
    for i, width in enumerate((1.0, 2.0, 3.0, 5.0)):
        GL.glLineWidth(width)
        ox = 24 * i
        GL.glBegin(GL.GL_LINES)
        for k, (a, b) in enumerate(segs):
            GL.glColor4f(*VCOLORS[k % 7])
            GL.glVertex2f(ox + a[0], a[1])
            GL.glColor4f(*VCOLORS[(k + 3) % 7 if smooth else k % 7])
            GL.glVertex2f(ox + b[0], b[1])
        GL.glEnd()
    GL.glLineWidth(1.0)


@scene(96, 64, tags=("lines", "line_width", "smooth"))
def line_widths_axis(GL, GLU):
    """Horizontal and vertical lines at widths 1, 2, 3 and 5 (columns), one colour per line."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    # Minor-axis fractions .25/.6 and major-axis ends at .3/.7: away from the
    # positions where softpipe's wide-line rounding differs from llvmpipe's.
    _line_width_columns(GL, (((2.3, 4.25), (21.7, 4.25)), ((2.3, 12.6), (21.7, 12.6)),
                             ((4.25, 20.3), (4.25, 59.7)), ((12.6, 59.7), (12.6, 20.3)),
                             ((19.25, 22.3), (19.25, 40.7))), smooth=False)


@scene(96, 64, tags=("lines", "line_width", "smooth"))
def line_widths_diagonal(GL, GLU):
    """Shallow, steep and diagonal lines at widths 1, 2, 3 and 5 (columns), smooth colours."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _line_width_columns(GL, (((2.3, 4.6), (21.8, 9.4)), ((11.2, 12.3), (15.9, 58.6)),
                             ((3.6, 21.1), (20.3, 37.9)), ((21.4, 60.3), (3.3, 44.6)),
                             ((4.7, 58.2), (6.1, 40.3))))


@scene(64, 64, tags=("points", "point_size"))
def point_sizes(GL, GLU):
    """Points at sizes 1, 2, 3 and 5 (rows from the bottom), each a different colour."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    for i, size in enumerate((1.0, 2.0, 3.0, 5.0)):
        GL.glPointSize(size)
        GL.glBegin(GL.GL_POINTS)
        for k in range(6):
            GL.glColor4f(*VCOLORS[(k + i) % 7])
            # Centre fractions .1 and .6: no point edge on a pixel centre, and
            # away from where softpipe's and llvmpipe's wide-point rounding differ.
            GL.glVertex2f(5.1 + 10 * k + 0.5 * (k % 2), 6.6 + 15 * i - 0.5 * (k % 2))
        GL.glEnd()
    GL.glPointSize(1.0)


def _fog_scene(GL, GLU, mode):
    GL.glClearColor(0.6, 0.65, 0.7, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(55.0, 1.0, 0.5, 40.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.2, 1.3, 3.0, 0.0, 0.4, -10.0, 0.0, 1.0, 0.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_FOG)
    GL.glFogi(GL.GL_FOG_MODE, mode)
    GL.glFogfv(GL.GL_FOG_COLOR, (0.6, 0.65, 0.7, 1.0))
    GL.glFogf(GL.GL_FOG_START, 2.0)
    GL.glFogf(GL.GL_FOG_END, 18.0)
    GL.glFogf(GL.GL_FOG_DENSITY, 0.12 if mode == GL.GL_EXP2 else 0.18)
    make_texture(GL, checker(16, 16, 2, (230, 230, 230, 255), (60, 120, 60, 255)))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glColor3f(1.0, 1.0, 1.0)
    GL.glBegin(GL.GL_QUADS)
    GL.glTexCoord2f(0, 0); GL.glVertex3f(-4.0, 0.0, 2.0)
    GL.glTexCoord2f(2, 0); GL.glVertex3f(4.0, 0.0, 2.0)
    GL.glTexCoord2f(2, 6); GL.glVertex3f(4.0, 0.0, -30.0)
    GL.glTexCoord2f(0, 6); GL.glVertex3f(-4.0, 0.0, -30.0)
    GL.glEnd()
    GL.glDisable(GL.GL_TEXTURE_2D)
    # A row of red posts receding into the fog.
    for k in range(6):
        z = -1.0 - 4.3 * k
        GL.glColor3f(0.9, 0.15, 0.1)
        GL.glBegin(GL.GL_QUADS)
        GL.glVertex3f(0.9, 0.0, z); GL.glVertex3f(1.4, 0.0, z)
        GL.glVertex3f(1.4, 1.6, z); GL.glVertex3f(0.9, 1.6, z)
        GL.glEnd()


@scene(64, 64, tags=("fog", "perspective", "texture"))
def fog_linear(GL, GLU):
    """GL_LINEAR fog from 2 to 18 eye units over a textured floor and receding posts."""
    _fog_scene(GL, GLU, GL.GL_LINEAR)


@scene(64, 64, tags=("fog", "perspective", "texture"))
def fog_exp(GL, GLU):
    """GL_EXP fog, density 0.18."""
    _fog_scene(GL, GLU, GL.GL_EXP)


@scene(64, 64, tags=("fog", "perspective", "texture"))
def fog_exp2(GL, GLU):
    """GL_EXP2 fog, density 0.12."""
    _fog_scene(GL, GLU, GL.GL_EXP2)


@scene(96, 64, tags=("viewport",))
def viewports(GL, GLU):
    """One smooth triangle drawn in four viewports, one of them partly outside the window."""
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    for (x, y, w, h) in ((0, 0, 48, 32), (48, 0, 48, 64), (0, 32, 24, 32), (70, 40, 40, 40)):
        GL.glViewport(x, y, w, h)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glColor3f(1, 0.2, 0.2); GL.glVertex2f(-0.83, -0.77)
        GL.glColor3f(0.2, 1, 0.2); GL.glVertex2f(0.89, -0.61)
        GL.glColor3f(0.2, 0.2, 1); GL.glVertex2f(0.07, 0.91)
        GL.glEnd()


@scene(96, 64, tags=("vertex_array", "texture"))
def vertex_arrays(GL, GLU):
    """glDrawArrays (TRIANGLE_STRIP, float colours) and glDrawElements (ubyte colours, ushort/uint indices)."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    make_texture(GL, palette_texture(4, 4))
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    # A wavy strip: 2D positions, RGB float colours, 2D texture coordinates.
    n = 10
    xs = np.linspace(3.3, 44.7, n // 2)
    pos = np.empty((n, 2), np.float32)
    pos[0::2, 0] = xs
    pos[1::2, 0] = xs + 1.1
    pos[0::2, 1] = 34.2 + 3.1 * np.sin(xs / 7.0)
    pos[1::2, 1] = 60.6 - 2.2 * np.cos(xs / 5.0)
    col = np.linspace(0.2, 1.0, n * 3).reshape(n, 3).astype(np.float32)[:, ::-1].copy()
    tc = np.stack([pos[:, 0] / 19.7, (pos[:, 1] - 30.3) / 24.1], axis=1).astype(np.float32)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, pos)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, col)
    GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, tc)
    GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, 0, n)
    # A 3x3 vertex grid drawn as indexed triangles, 3D positions, RGBA ubyte colours.
    g = np.array([[x, y, 0.0] for y in (4.1, 17.6, 29.1) for x in (50.1, 70.6, 92.1)], np.float32)
    g[4, :2] += (2.0, 1.5)
    gc = (np.arange(9 * 4, dtype=np.int64).reshape(9, 4) * 37 % 256).astype(np.uint8)
    gc[:, 3] = 255
    gt = np.array([[x / 61.3, y / 30.9] for x, y, _ in g], np.float32)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, g)
    GL.glColorPointer(4, GL.GL_UNSIGNED_BYTE, 0, gc)
    GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, gt)
    idx16 = np.array([0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4], np.uint16)
    GL.glDrawElements(GL.GL_TRIANGLES, len(idx16), GL.GL_UNSIGNED_SHORT, idx16)
    idx32 = np.array([3, 4, 7, 3, 7, 6, 4, 5, 8, 4, 8, 7], np.uint32)
    GL.glDrawElements(GL.GL_TRIANGLES, len(idx32), GL.GL_UNSIGNED_INT, idx32)
    # Points from the same arrays, untextured.
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glDisableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glPointSize(3.0)
    GL.glDrawArrays(GL.GL_POINTS, 0, 9)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)


@scene(64, 64, tags=("rect",))
def rects(GL, GLU):
    """glRectf, glRecti and glRectd, one with reversed corners, under a rotated modelview."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glColor3f(0.9, 0.3, 0.1)
    GL.glRecti(4, 4, 30, 20)
    GL.glColor4f(0.2, 0.7, 0.9, 0.5)
    GL.glRectf(58.3, 26.6, 34.7, 6.2)  # reversed corners: clockwise, still drawn
    GL.glPushMatrix()
    GL.glTranslatef(32.3, 44.1, 0.0)
    GL.glRotatef(20.0, 0.0, 0.0, 1.0)
    GL.glColor3f(0.4, 1.0, 0.3)
    GL.glRectd(-20.5, -8.5, 20.5, 8.5)
    GL.glPopMatrix()


@scene(width=64, height=64, tags=("vertex_array", "buffer_object", "texture"))
def buffer_objects(GL, GLU):
    """GL 1.5 buffer objects: interleaved position/colour/texcoord VBO, an index buffer, and glBufferSubData between draws."""
    import ctypes

    GL.glClearColor(0.05, 0.05, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1.1, 1.1, -1.1, 1.1, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    tex = np.kron(np.indices((4, 4)).sum(0) % 2, np.ones((4, 4), np.int64))
    tex = (96 + 159 * tex).astype(np.uint8)
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_LUMINANCE, 16, 16, 0, GL.GL_LUMINANCE,
                    GL.GL_UNSIGNED_BYTE, tex)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    # x, y, z, r, g, b, a, s, t: 9 floats = 36 bytes per vertex.
    verts = np.array([[-1.0, -1.0, 0, 1, 0.2, 0.2, 1, 0.0, 0.0],
                      [0.05, -1.0, 0, 0.2, 1, 0.2, 1, 1.1, 0.0],
                      [-1.0, 0.05, 0, 0.2, 0.2, 1, 1, 0.0, 1.1],
                      [0.05, 0.05, 0, 1, 1, 0.2, 1, 1.1, 1.1]], np.float32)
    idx = np.array([0, 1, 2, 2, 1, 3], np.uint16)
    vbo, ibo = GL.glGenBuffers(2)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vbo)
    GL.glBufferData(GL.GL_ARRAY_BUFFER, verts.nbytes, verts, GL.GL_DYNAMIC_DRAW)
    GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, ibo)
    GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, GL.GL_STATIC_DRAW)
    for cap in (GL.GL_VERTEX_ARRAY, GL.GL_COLOR_ARRAY, GL.GL_TEXTURE_COORD_ARRAY):
        GL.glEnableClientState(cap)
    GL.glVertexPointer(3, GL.GL_FLOAT, 36, None)
    GL.glColorPointer(4, GL.GL_FLOAT, 36, ctypes.c_void_p(12))
    GL.glTexCoordPointer(2, GL.GL_FLOAT, 36, ctypes.c_void_p(28))
    for dx, dy in ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)):
        GL.glPushMatrix()
        GL.glTranslatef(dx, dy, 0.0)
        GL.glDrawElements(GL.GL_TRIANGLES, 6, GL.GL_UNSIGNED_SHORT, None)
        GL.glPopMatrix()
        # Recolour vertex 0 for the next copy: the data is read at draw time.
        GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 12, 16,
                           np.array([dy, 0.4 + dx * 0.5, 1.0 - dx, 1.0], np.float32))
    for cap in (GL.GL_VERTEX_ARRAY, GL.GL_COLOR_ARRAY, GL.GL_TEXTURE_COORD_ARRAY):
        GL.glDisableClientState(cap)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, 0)


@scene(96, 96, tags=("line", "line_stipple"))
def line_stipple_patterns(GL, GLU):
    """glLineStipple (spec 3.4.2): patterns and factors on GL_LINES (reset per segment), a strip and a loop (counter carried on), smooth colours."""
    ortho(GL, 96, 96)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_LINE_STIPPLE)
    GL.glShadeModel(GL.GL_SMOOTH)
    for i, (factor, pattern) in enumerate(((1, 0x0101), (1, 0x00FF), (1, 0x1C47), (3, 0x1C47),
                                           (2, 0xAAAA), (5, 0x0F0F))):
        GL.glLineStipple(factor, pattern)
        y = 90.5 - 6 * i
        GL.glBegin(GL.GL_LINES)
        GL.glColor3f(1.0, 0.3, 0.2)
        GL.glVertex2f(2.5, y)
        GL.glColor3f(0.2, 0.6, 1.0)
        GL.glVertex2f(45.2, y)
        GL.glColor3f(1.0, 1.0, 0.3)       # a second segment: the counter restarts
        GL.glVertex2f(50.5, y)
        GL.glVertex2f(93.8, y - 3)
        GL.glEnd()
    GL.glLineStipple(1, 0x3F07)
    GL.glBegin(GL.GL_LINE_STRIP)          # the counter runs on across the strip's segments
    # (No segment of a whole number of pixels: ceil(length) advances the counter,
    # and float32 and float64 window coordinates round such a length apart.)
    for j, (x, y) in enumerate(((4, 4), (30.3, 50), (50, 8.4), (70.2, 52), (92, 30.3))):
        GL.glColor3f(0.3 + 0.15 * j, 1.0 - 0.15 * j, 0.5)
        GL.glVertex2f(x + 0.5, y + 0.5)
    GL.glEnd()
    GL.glLineStipple(2, 0x33FF)
    GL.glColor3f(0.9, 0.9, 0.9)
    GL.glBegin(GL.GL_LINE_LOOP)
    for x, y in ((10, 20), (40.3, 14), (35, 40.4), (12.2, 34)):
        GL.glVertex2f(x + 0.5, y + 0.5)
    GL.glEnd()
    GL.glDisable(GL.GL_LINE_STIPPLE)


@scene(96, 64, tags=("line", "line_stipple", "line_width", "clip"))
def line_stipple_wide_and_clipped(GL, GLU):
    """Stippled wide lines (glLineWidth 3, 5) and stippled lines clipped by the view volume in perspective."""
    GL.glClearColor(0.05, 0.05, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    ortho(GL, 96, 64)
    GL.glEnable(GL.GL_LINE_STIPPLE)
    GL.glLineStipple(1, 0x0F0F)
    GL.glLineWidth(3.0)
    GL.glColor3f(1.0, 0.5, 0.2)
    GL.glBegin(GL.GL_LINES)
    GL.glVertex2f(4.5, 56.5)
    GL.glVertex2f(60.8, 44.5)
    GL.glEnd()
    GL.glLineWidth(5.0)
    GL.glLineStipple(2, 0x1C47)
    GL.glColor3f(0.3, 0.9, 0.4)
    GL.glBegin(GL.GL_LINE_STRIP)
    GL.glVertex2f(8.2, 36.5)
    GL.glVertex2f(48.5, 30.5)
    GL.glVertex2f(90.8, 40.5)
    GL.glEnd()
    GL.glLineWidth(1.0)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50.0, 1.5, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, -1.0, -3.0)
    GL.glLineStipple(1, 0x00FF)
    GL.glColor3f(0.6, 0.7, 1.0)
    GL.glBegin(GL.GL_LINES)
    for x in (-3.0, -1.0, 1.0, 3.0):      # running far behind the eye's side planes
        GL.glVertex3f(x, 0.0, 2.5)
        GL.glVertex3f(x * 0.2, 0.0, -12.0)
    GL.glEnd()
    GL.glDisable(GL.GL_LINE_STIPPLE)


def _stipple_mask(kind):
    """A 32 x 32 polygon stipple as glPolygonStipple takes it (128 bytes, MSB first)."""
    y, x = np.mgrid[0:32, 0:32]
    if kind == "checker":
        bits = ((x // 4 + y // 4) % 2).astype(np.uint8)
    else:                                  # a diagonal hatch, asymmetric in x and y
        bits = (((x + 2 * y) % 8) < 3).astype(np.uint8)
    return np.packbits(bits, axis=1).tobytes()


@scene(96, 64, tags=("polygon", "polygon_stipple"))
def polygon_stipple_patterns(GL, GLU):
    """glPolygonStipple (spec 3.5.2): a checker and a hatch in window coordinates, on a triangle and a smooth quad; lines and points stay solid."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.1, 0.1, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_POLYGON_STIPPLE)
    GL.glPolygonStipple(_stipple_mask("checker"))
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.4, 0.2)
    GL.glVertex2f(4, 4)
    GL.glColor3f(0.2, 1.0, 0.4)
    GL.glVertex2f(44, 8)
    GL.glColor3f(0.3, 0.4, 1.0)
    GL.glVertex2f(20, 58)
    GL.glEnd()
    GL.glPolygonStipple(_stipple_mask("hatch"))
    GL.glBegin(GL.GL_QUADS)
    GL.glColor3f(1.0, 1.0, 0.3)
    GL.glVertex2f(50, 6)
    GL.glColor3f(0.3, 1.0, 1.0)
    GL.glVertex2f(92, 6)
    GL.glColor3f(1.0, 0.3, 1.0)
    GL.glVertex2f(92, 40)
    GL.glColor3f(1.0, 1.0, 1.0)
    GL.glVertex2f(50, 40)
    GL.glEnd()
    GL.glColor3f(1.0, 1.0, 1.0)
    GL.glLineWidth(3.0)
    GL.glBegin(GL.GL_LINES)                # lines are not polygon-stippled, wide or not
    GL.glVertex2f(50.5, 50.5)
    GL.glVertex2f(92.5, 56.5)
    GL.glEnd()
    GL.glLineWidth(1.0)
    GL.glPointSize(4.0)
    GL.glBegin(GL.GL_POINTS)
    GL.glVertex2f(60.5, 46.5)
    GL.glEnd()
    GL.glPointSize(1.0)
    GL.glDisable(GL.GL_POLYGON_STIPPLE)


def _pick_objects(GL, GLU):
    """Named objects for the selection scene: a quad, a triangle fan, lines, points,
    a culled back face and one outside the view."""
    GL.glInitNames()
    GL.glPushName(0)
    GL.glLoadName(10)
    GL.glBegin(GL.GL_QUADS)
    for x, y, z in ((-0.9, -0.9, 0.2), (-0.2, -0.9, 0.6), (-0.2, -0.2, 0.6), (-0.9, -0.2, 0.2)):
        GL.glVertex3f(x, y, z)
    GL.glEnd()
    GL.glLoadName(20)
    GL.glPushName(21)                        # two names on the stack
    GL.glBegin(GL.GL_TRIANGLE_FAN)
    for x, y, z in ((0.5, 0.5, -0.3), (0.9, 0.5, -0.1), (0.8, 0.9, 0.0), (0.4, 0.95, -0.6)):
        GL.glVertex3f(x, y, z)
    GL.glEnd()
    GL.glPopName()
    GL.glLoadName(30)
    GL.glBegin(GL.GL_LINES)                  # crosses the right clip plane: clipped
    GL.glVertex3f(0.3, -0.5, 0.4)
    GL.glVertex3f(1.8, -0.8, -0.4)
    GL.glEnd()
    GL.glLoadName(40)
    GL.glBegin(GL.GL_POINTS)
    GL.glVertex3f(-0.5, 0.5, 0.9)
    GL.glVertex3f(-0.6, 0.6, -0.7)
    GL.glEnd()
    GL.glLoadName(50)
    GL.glEnable(GL.GL_CULL_FACE)             # a back face: culled, no hit
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glVertex3f(0.0, 0.0, 0.0)
    GL.glVertex3f(0.0, 0.3, 0.0)
    GL.glVertex3f(0.3, 0.0, 0.0)
    GL.glEnd()
    GL.glDisable(GL.GL_CULL_FACE)
    GL.glLoadName(60)
    GL.glBegin(GL.GL_TRIANGLES)              # outside the view volume: no hit
    GL.glVertex3f(2.0, 2.0, 0.0)
    GL.glVertex3f(3.0, 2.0, 0.0)
    GL.glVertex3f(2.0, 3.0, 0.0)
    GL.glEnd()
    GL.glLoadName(70)
    GL.glRasterPos3f(-0.1, 0.1, 0.5)         # a valid raster position is a hit too


@scene(96, 64, tags=("selection",))
def selection_hit_records(GL, GLU):
    """glRenderMode(GL_SELECT) over named primitives (clipped, culled, outside, raster position); each hit record is then drawn: a bar per record, its length the min depth, its colour the names."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1, 1, -1, 1, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glSelectBuffer(128)
    GL.glRenderMode(GL.GL_SELECT)
    _pick_objects(GL, GLU)
    records = list(GL.glRenderMode(GL.GL_RENDER))
    GL.glClearColor(0.05, 0.05, 0.08, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    ortho(GL, 96, 64)
    for i, rec in enumerate(records):
        near, far, names = rec[0], rec[1], list(rec[2])
        GL.glColor3f((names[0] % 7) / 6.0, len(names) / 2.0, (names[-1] % 5) / 4.0)
        GL.glRectf(2, 2 + 7 * i, 2 + 90 * near, 5 + 7 * i)
        GL.glColor3f(0.9, 0.9, 0.9)
        GL.glRectf(2 + 90 * far, 5 + 7 * i, 3 + 90 * far, 8 + 7 * i)


@scene(96, 96, tags=("feedback",))
def feedback_tokens_redrawn(GL, GLU):
    """glRenderMode(GL_FEEDBACK) with GL_3D_COLOR of clipped, lit-colour primitives and glPassThrough; the records are then redrawn from their window coordinates and colours."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50.0, 1.0, 0.5, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -3.0)
    GL.glRotatef(25.0, 1.0, 0.3, 0.0)
    GL.glFeedbackBuffer(1024, GL.GL_3D_COLOR)
    GL.glRenderMode(GL.GL_FEEDBACK)
    GL.glBegin(GL.GL_TRIANGLES)
    for c, v in (((1, 0, 0), (-1.5, -1, 0)), ((0, 1, 0), (1, -1, 0.5)), ((0, 0, 1), (0, 1.2, -0.5))):
        GL.glColor3f(*c)
        GL.glVertex3f(*v)
    GL.glEnd()
    GL.glPassThrough(42.0)
    GL.glColor3f(1.0, 1.0, 0.2)
    GL.glBegin(GL.GL_LINE_STRIP)
    for v in ((-1.2, 1.0, 0.3), (0.0, 1.5, 0.0), (2.5, 0.8, -0.2)):
        GL.glVertex3f(*v)
    GL.glEnd()
    GL.glBegin(GL.GL_POINTS)
    GL.glColor3f(0.2, 1.0, 1.0)
    GL.glVertex3f(0.3, -0.2, 0.8)
    GL.glEnd()
    records = list(GL.glRenderMode(GL.GL_RENDER))
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    ortho(GL, 96, 96)
    GL.glPointSize(3.0)
    for rec in records:
        token = int(rec[0])
        if token == GL.GL_PASS_THROUGH_TOKEN:
            GL.glColor3f(1.0, 1.0, 1.0)
            GL.glRectf(0, 0, float(rec[1]) / 4.0, 3)
            continue
        verts = rec[1:]
        if token == GL.GL_POLYGON_TOKEN:
            verts = rec[1:]
            prim = GL.GL_POLYGON
        elif token in (GL.GL_LINE_TOKEN, GL.GL_LINE_RESET_TOKEN):
            prim = GL.GL_LINES
        else:
            prim = GL.GL_POINTS
        GL.glBegin(prim)
        for v in verts:
            GL.glColor4f(*[float(c) for c in v.color])
            x, y = float(v.vertex[0]), float(v.vertex[1])
            GL.glVertex3f(x, y, 0.0)
        GL.glEnd()
    GL.glPointSize(1.0)


def _quadrant_texture(GL, n=8, mipmaps=False):
    """n x n RGB: red in the top half (high t), green in the right half (high s)."""
    img = np.zeros((n, n, 3), np.uint8)
    img[n // 2:, :, 0] = 255
    img[:, n // 2:, 1] = 255
    img[..., 2] = np.linspace(0, 255, n, dtype=np.uint8)[None, :]
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, n, n, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, img)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    return tex


@scene(96, 64, tags=("points", "point_sprite", "texture"))
def point_sprites(GL, GLU):
    """ARB_point_sprite: GL_COORD_REPLACE squares of sizes 5..24 (UPPER_LEFT and LOWER_LEFT origins), coloured points without COORD_REPLACE, and the sprite off again."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _quadrant_texture(GL)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnable(GL.GL_POINT_SPRITE)
    GL.glTexEnvi(GL.GL_POINT_SPRITE, GL.GL_COORD_REPLACE, GL.GL_TRUE)
    for i, (size, x) in enumerate(((5.0, 6.3), (8.0, 18.6), (13.0, 36.2), (24.0, 66.5))):
        GL.glPointSize(size)
        GL.glColor3f(1.0, 1.0 - 0.15 * i, 1.0)
        GL.glBegin(GL.GL_POINTS)
        GL.glVertex2f(x, 46.4)
        GL.glEnd()
    GL.glPointParameteri(GL.GL_POINT_SPRITE_COORD_ORIGIN, GL.GL_LOWER_LEFT)
    GL.glPointSize(16.0)
    GL.glBegin(GL.GL_POINTS)
    GL.glVertex2f(14.2, 16.7)
    GL.glEnd()
    GL.glPointParameteri(GL.GL_POINT_SPRITE_COORD_ORIGIN, GL.GL_UPPER_LEFT)
    GL.glTexEnvi(GL.GL_POINT_SPRITE, GL.GL_COORD_REPLACE, GL.GL_FALSE)
    GL.glPointSize(10.0)
    GL.glTexCoord2f(0.8, 0.2)               # without COORD_REPLACE: one texel all over
    GL.glBegin(GL.GL_POINTS)
    GL.glVertex2f(40.5, 16.5)
    GL.glEnd()
    GL.glDisable(GL.GL_POINT_SPRITE)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glColor3f(0.3, 0.9, 1.0)
    GL.glBegin(GL.GL_POINTS)                # a plain square point again
    GL.glVertex2f(66.5, 16.5)
    GL.glEnd()
    GL.glPointSize(1.0)


@scene(96, 64, tags=("points", "point_parameters", "perspective"))
def point_size_attenuation(GL, GLU):
    """glPointParameter: GL_POINT_DISTANCE_ATTENUATION (0, 0.3, 0.02) over a receding row of points, clamped by GL_POINT_SIZE_MIN 2 and GL_POINT_SIZE_MAX 14."""
    GL.glClearColor(0.0, 0.0, 0.05, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45.0, 1.5, 0.5, 40.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glPointSize(24.0)
    GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.3, 0.02))
    GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 2.0)
    GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, 14.0)
    GL.glBegin(GL.GL_POINTS)
    for i in range(12):
        z = -1.5 - 2.2 * i
        GL.glColor3f(1.0 - 0.07 * i, 0.4 + 0.05 * i, 0.3)
        # Spread evenly across the window whatever the depth (x_eye scales with -z).
        GL.glVertex3f((-0.85 + 0.155 * i) * (-z) * 0.62, (0.2 - 0.03 * i) * (-z) * 0.41, z)
    GL.glEnd()
    GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.0))
    GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 0.0)
    GL.glPointParameterf(GL.GL_POINT_SIZE_MAX, 255.0)
    GL.glPointSize(1.0)


@scene(64, 64, tags=("fog", "perspective"))
def fog_homogeneous_w(GL, GLU):
    """Linear fog on quads given with w = 2 and w = 0.5 (glVertex4f): Mesa fogs by |z_eye| undivided by w, as planar shadows show."""
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50.0, 1.0, 0.5, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_FOG)
    GL.glFogi(GL.GL_FOG_MODE, GL.GL_LINEAR)
    GL.glFogf(GL.GL_FOG_START, 1.0)
    GL.glFogf(GL.GL_FOG_END, 8.0)
    GL.glFogfv(GL.GL_FOG_COLOR, (0.3, 0.4, 0.8, 1.0))
    for w, x0, color in ((2.0, -1.6, (1.0, 0.6, 0.2)), (0.5, 0.1, (0.3, 1.0, 0.4))):
        GL.glColor3f(*color)
        GL.glBegin(GL.GL_QUADS)
        for x, y, z in ((x0, -1.0, -2.0), (x0 + 1.5, -1.0, -2.0), (x0 + 1.5, 1.0, -7.0),
                        (x0, 1.0, -7.0)):
            GL.glVertex4f(x * w, y * w, z * w, w)
        GL.glEnd()
    GL.glDisable(GL.GL_FOG)


@scene(96, 48, tags=("points", "point_parameters", "perspective", "blend"))
def point_fade_threshold(GL, GLU):
    """GL_POINT_FADE_THRESHOLD_SIZE 8 on attenuated points shrinking below it, blended: softpipe neither holds the size nor fades the alpha, nor does texgl."""
    GL.glClearColor(0.0, 0.0, 0.05, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45.0, 2.0, 0.5, 40.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glPointSize(30.0)
    GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.5, 0.05))
    GL.glPointParameterf(GL.GL_POINT_FADE_THRESHOLD_SIZE, 8.0)
    GL.glBegin(GL.GL_POINTS)
    for i in range(8):
        GL.glColor4f(1.0, 0.8 - 0.08 * i, 0.3 + 0.08 * i, 1.0)
        z = -2.0 - 3.0 * i
        GL.glVertex3f((-0.85 + 0.24 * i) * (-z) * 0.8, 0.0, z)
    GL.glEnd()
    GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.0))
    GL.glPointParameterf(GL.GL_POINT_FADE_THRESHOLD_SIZE, 1.0)
    GL.glDisable(GL.GL_BLEND)
    GL.glPointSize(1.0)


@scene(96, 64, tags=("lines", "points", "antialiasing", "blend"))
def smooth_points_and_lines(GL, GLU):
    """GL_POINT_SMOOTH and GL_LINE_SMOOTH with blending, as softpipe draws them: round points of several sizes, smooth lines of widths 1 to 5 in every direction, short lines, colour gradients."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.08, 0.08, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glEnable(GL.GL_POINT_SMOOTH)
    GL.glEnable(GL.GL_LINE_SMOOTH)
    for i, size in enumerate((1.0, 2.0, 3.0, 4.5, 7.0, 10.0)):
        GL.glPointSize(size)
        GL.glBegin(GL.GL_POINTS)
        GL.glColor3f(1.0, 0.8 - 0.1 * i, 0.2)
        GL.glVertex2f(6 + 14 * i + 0.3 * i, 56.2 + 0.15 * i)
        GL.glEnd()
    # A fan of smooth lines of each width.
    for j, width in enumerate((1.0, 2.0, 3.5, 5.0)):
        GL.glLineWidth(width)
        cx, cy = 14 + 22 * j, 26
        GL.glBegin(GL.GL_LINES)
        for a in range(0, 180, 30):
            t = np.radians(a + 7 * j)
            GL.glColor3f(0.3, 1.0, 0.4)
            GL.glVertex2f(cx - 9 * np.cos(t), cy - 9 * np.sin(t))
            GL.glColor3f(0.2, 0.4, 1.0)
            GL.glVertex2f(cx + 9 * np.cos(t), cy + 9 * np.sin(t))
        GL.glEnd()
    # Short lines (under a pixel and a few pixels) and a strip.
    GL.glLineWidth(1.0)
    GL.glColor3f(1.0, 1.0, 1.0)
    GL.glBegin(GL.GL_LINES)
    for i in range(6):
        GL.glVertex2f(6 + 6 * i, 6.3)
        GL.glVertex2f(6 + 6 * i + 0.4 * i, 6.3 + 0.5 * i)
    GL.glEnd()
    GL.glLineWidth(2.5)
    GL.glBegin(GL.GL_LINE_STRIP)
    for i in range(8):
        GL.glColor3f(1.0, 0.3 + 0.08 * i, 0.5)
        GL.glVertex2f(48 + 6 * i, 6 + (5 if i % 2 else 0))
    GL.glEnd()


@scene(96, 64, tags=("lines", "points", "antialiasing", "depth", "perspective", "stipple",
                     "alpha_test"))
def smooth_lines_depth_stipple(GL, GLU):
    """Smooth lines in perspective against a depth-tested quad, stippled smooth lines, alpha-tested smooth lines and attenuated smooth points."""
    GL.glClearColor(0.1, 0.1, 0.12, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-1.5, 1.5, -1.0, 1.0, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glColor3f(0.35, 0.35, 0.4)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-3, -2), (0, -2), (0, 2), (-3, 2)):
        GL.glVertex3f(x, y, -4.0)
    GL.glEnd()
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glEnable(GL.GL_LINE_SMOOTH)
    GL.glLineWidth(2.0)
    GL.glBegin(GL.GL_LINES)
    for i in range(7):
        GL.glColor3f(1.0, 0.5 + 0.07 * i, 0.2)
        GL.glVertex3f(-4.0, -1.6 + 0.5 * i, -2.5 - 0.6 * i)
        GL.glColor3f(0.2, 0.6, 1.0)
        GL.glVertex3f(3.0, -1.2 + 0.4 * i, -12.0)
    GL.glEnd()
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, 96, 0, 64, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_LINE_STIPPLE)
    GL.glLineStipple(2, 0x0F0F)
    GL.glLineWidth(1.5)
    GL.glColor3f(0.9, 0.9, 0.3)
    GL.glBegin(GL.GL_LINE_STRIP)
    GL.glVertex2f(50, 58)
    GL.glVertex2f(92, 52)
    GL.glVertex2f(70, 40)
    GL.glEnd()
    GL.glDisable(GL.GL_LINE_STIPPLE)
    GL.glEnable(GL.GL_ALPHA_TEST)
    GL.glAlphaFunc(GL.GL_GREATER, 0.4)
    GL.glLineWidth(3.0)
    GL.glColor3f(0.4, 1.0, 0.6)
    GL.glBegin(GL.GL_LINES)
    GL.glVertex2f(52, 30)
    GL.glVertex2f(92, 36)
    GL.glEnd()
    GL.glDisable(GL.GL_ALPHA_TEST)
    GL.glEnable(GL.GL_POINT_SMOOTH)
    GL.glPointParameterfv(GL.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.02))
    GL.glPointSize(9.0)
    GL.glBegin(GL.GL_POINTS)
    for i in range(5):
        GL.glColor3f(1.0, 0.4, 0.8)
        GL.glVertex3f(56 + 8 * i, 12.0, -0.2 * i)
    GL.glEnd()


@scene(64, 48, tags=("polygon_mode", "edge_flags", "vertex_array", "lines", "points"))
def polygon_mode_edge_flags(GL, GLU):
    """glEdgeFlag and GL_EDGE_FLAG_ARRAY (spec 2.6.2): polygons, quads and triangles drawn in GL_LINE and GL_POINT mode skip the edges their non-boundary vertices start."""
    ortho(GL, 64, 48)
    GL.glClearColor(0.1, 0.1, 0.12, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    GL.glColor3f(1.0, 0.8, 0.3)
    GL.glBegin(GL.GL_POLYGON)
    for i, (x, y) in enumerate(((4.3, 4.2), (28.6, 5.1), (30.2, 20.3), (16.1, 26.4), (3.2, 18.7))):
        GL.glEdgeFlag(i % 2 == 0)
        GL.glVertex2f(x, y)
    GL.glEnd()
    GL.glEdgeFlag(GL.GL_TRUE)
    GL.glColor3f(0.3, 0.9, 1.0)
    GL.glBegin(GL.GL_QUADS)
    GL.glEdgeFlag(GL.GL_FALSE)
    GL.glVertex2f(36.3, 4.2)
    GL.glEdgeFlag(GL.GL_TRUE)
    GL.glVertex2f(60.2, 4.4)
    GL.glVertex2f(59.7, 20.1)
    GL.glEdgeFlag(GL.GL_FALSE)
    GL.glVertex2f(37.1, 19.6)
    GL.glEnd()
    GL.glEdgeFlag(GL.GL_TRUE)
    verts = np.array([[4.3, 30.2], [28.2, 31.1], [16.4, 44.6],
                      [36.2, 30.3], [60.1, 30.8], [48.3, 45.2]], np.float32)
    flags = np.array([1, 0, 1, 0, 1, 1], np.uint8)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, verts)
    GL.glEnableClientState(GL.GL_EDGE_FLAG_ARRAY)
    GL.glEdgeFlagPointer(0, flags)
    GL.glColor3f(0.9, 0.4, 1.0)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 6)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_POINT)
    GL.glPointSize(3.0)
    GL.glColor3f(1.0, 1.0, 1.0)
    GL.glTranslatef(0.4, 0.3, 0.0)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
    GL.glDisableClientState(GL.GL_EDGE_FLAG_ARRAY)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
