"""Display lists (spec 5.4): replays that nest glCallList and contain state
changes -- matrices, colours, texture binds and parameters, enables, attribute
pushes -- glCallLists with glListBase, GL_COMPILE_AND_EXECUTE, and vertex
array and pixel data dereferenced when the list is compiled.

Coordinates carry odd fractions so that no edge passes exactly through a
pixel centre (a tie, which implementations break differently); rotations are wrapped in glPushMatrix /
glPopMatrix so no rounding accumulates over a replay.
"""

from __future__ import annotations

import numpy as np

from ._registry import scene
from ._util import checker, make_texture, ortho, palette_texture, tex_quad


def _lists(GL, n):
    base = GL.glGenLists(n)
    return [base + i for i in range(n)]


@scene(96, 96, tags=("display_list", "texture", "matrix"))
def dlist_nested_transforms(GL, GLU):
    """Three levels of glCallList: textured petal -> six-petal flower -> a garden of scaled flowers, replayed twice."""
    ortho(GL, 96, 96)
    GL.glClearColor(0.08, 0.1, 0.14, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    tex = make_texture(GL, checker(8, 8, 2, (255, 255, 255, 255), (90, 60, 160, 255)))
    GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
    petal, flower, garden = _lists(GL, 3)

    GL.glNewList(petal, GL.GL_COMPILE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    tex_quad(GL, 1.3, -2.7, 13.6, 2.9, 0.0, 0.0, 2.0, 0.5)
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glEndList()

    colors = ((1.0, 0.5, 0.4), (1.0, 0.9, 0.3), (0.5, 1.0, 0.4),
              (0.4, 0.9, 1.0), (0.6, 0.5, 1.0), (1.0, 0.5, 0.9))
    GL.glNewList(flower, GL.GL_COMPILE)
    for i, c in enumerate(colors):
        GL.glPushMatrix()
        GL.glRotatef(60.0 * i + 15.0, 0.0, 0.0, 1.0)
        GL.glColor3f(*c)
        GL.glCallList(petal)
        GL.glPopMatrix()
    GL.glColor3f(1.0, 0.95, 0.6)
    GL.glRectf(-1.7, -1.6, 1.8, 1.9)               # untextured centre: texture off again
    GL.glEndList()

    GL.glNewList(garden, GL.GL_COMPILE)
    for (x, y, s) in ((14.3, 15.2, 0.8), (33.6, 13.7, 0.6), (22.1, 34.4, 1.1)):
        GL.glPushMatrix()
        GL.glTranslatef(x, y, 0.0)
        GL.glScalef(s, s, 1.0)
        GL.glCallList(flower)
        GL.glPopMatrix()
    GL.glEndList()

    GL.glCallList(garden)
    GL.glTranslatef(46.2, 44.7, 0.0)
    GL.glCallList(garden)                          # same list, another modelview


@scene(96, 64, tags=("display_list", "call_lists"))
def dlist_call_lists_glyphs(GL, GLU):
    """A 'font' of glyph lists that advance the modelview, drawn with glListBase + glCallLists in three forms."""
    ortho(GL, 96, 64)
    GL.glClearColor(0.95, 0.93, 0.85, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    # Each glyph: a few blocks on a 3x5 grid of 2.5-pixel cells, then advance 10.5 px.
    shapes = [
        ("010101111101101"), ("110101110101110"), ("111100100100111"), ("110101101101110"),
        ("111100110100111"), ("111100110100100"), ("011100101101011"), ("101101111101101"),
    ]
    glyphs = _lists(GL, len(shapes))
    for lst, bits in zip(glyphs, shapes):
        GL.glNewList(lst, GL.GL_COMPILE)
        for k, b in enumerate(bits):
            if b == "1":
                cx, cy = k % 3, 4 - k // 3
                GL.glRectf(2.5 * cx + 0.3, 2.5 * cy + 0.3, 2.5 * cx + 2.7, 2.5 * cy + 2.7)
        GL.glTranslatef(10.5, 0.0, 0.0)
        GL.glEndList()
    GL.glListBase(glyphs[0])
    lines = (
        ((0.1, 0.1, 0.6), (b"\x00\x01\x02\x03\x04\x05\x06\x07",)),
        ((0.7, 0.1, 0.1), (8, GL.GL_UNSIGNED_SHORT, np.array([7, 6, 5, 4, 3, 2, 1, 0], np.uint16))),
        ((0.1, 0.5, 0.1), (4, GL.GL_2_BYTES, bytes([0, 2, 0, 4, 0, 6, 0, 1]))),
        ((0.4, 0.2, 0.5), ([3, 3, 0, 7],)),
    )
    for row, (color, args) in enumerate(lines):
        GL.glColor3f(*color)
        GL.glPushMatrix()
        GL.glTranslatef(4.2 + 3.1 * row, 49.3 - 15.2 * row, 0.0)
        GL.glCallLists(*args)
        GL.glPopMatrix()


@scene(96, 96, tags=("display_list", "texture", "blend", "attrib"))
def dlist_state_changes(GL, GLU):
    """Tiles whose lists bind two textures, switch env modes, blend and depth test inside glPushAttrib/glPopAttrib."""
    ortho(GL, 96, 96, -10.0, 10.0)
    GL.glClearColor(0.2, 0.2, 0.22, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    tex_a = make_texture(GL, checker(8, 8, 1, (240, 240, 240, 255), (30, 120, 200, 255)))
    tex_b = make_texture(GL, palette_texture(4, 4))
    GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
    setup_a, setup_b, tile = _lists(GL, 3)

    GL.glNewList(setup_a, GL.GL_COMPILE)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex_a)
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glColor4f(1.0, 0.7, 0.3, 1.0)
    GL.glEndList()

    GL.glNewList(setup_b, GL.GL_COMPILE)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex_b)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_DECAL)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glEndList()

    GL.glNewList(tile, GL.GL_COMPILE)
    GL.glPushAttrib(GL.GL_ENABLE_BIT | GL.GL_TEXTURE_BIT | GL.GL_COLOR_BUFFER_BIT | GL.GL_CURRENT_BIT)
    GL.glCallList(setup_a)
    tex_quad(GL, 0.3, 0.6, 26.7, 26.4, 0.0, 0.0, 1.9, 1.9, z=0.5)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glCallList(setup_b)
    GL.glColor4f(1.0, 1.0, 1.0, 0.55)                # DECAL: texture colour, this alpha
    tex_quad(GL, 12.4, 11.3, 38.6, 37.7, z=-0.5)     # blended over, writes depth
    GL.glDisable(GL.GL_TEXTURE_2D)
    GL.glColor4f(0.2, 1.0, 0.3, 0.6)
    tex_quad(GL, 6.2, 18.3, 20.4, 32.6, z=-0.9)      # behind the palette quad: partly hidden
    GL.glPopAttrib()
    GL.glEndList()

    # Offsets chosen so no texel boundary or edge is within 0.005 px of a pixel centre.
    for x, y in ((3.37, 4.33), (52.23, 6.13), (8.61, 53.71), (55.29, 51.17)):
        GL.glPushMatrix()
        GL.glTranslatef(x, y, 0.0)
        GL.glCallList(tile)
        GL.glPopMatrix()
        # After every replay the pushed state is back: untextured, opaque, no depth test.
        GL.glColor3f(0.9, 0.9, 0.9)
        GL.glRectf(x + 1.4, y - 2.6, x + 9.6, y - 1.3)


@scene(64, 64, tags=("display_list", "vertex_array"))
def dlist_compile_and_execute_arrays(GL, GLU):
    """GL_COMPILE_AND_EXECUTE with glDrawArrays/glDrawElements/glArrayElement: replays keep the arrays of compile time."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.05, 0.05, 0.05, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    verts = np.array([[2.3, 2.6], [17.4, 3.1], [16.8, 17.7], [3.2, 16.3]], np.float32)
    cols = np.array([[1.0, 0.2, 0.2], [0.2, 1.0, 0.2], [0.2, 0.3, 1.0], [1.0, 1.0, 0.2]], np.float32)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, verts)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, cols)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    quad, tris, strip = _lists(GL, 3)
    GL.glNewList(quad, GL.GL_COMPILE_AND_EXECUTE)     # drawn now, at the origin
    GL.glDrawArrays(GL.GL_QUADS, 0, 4)
    GL.glEndList()
    GL.glNewList(tris, GL.GL_COMPILE)
    GL.glDrawElements(GL.GL_TRIANGLES, 6, GL.GL_UNSIGNED_BYTE, bytes([0, 1, 2, 2, 3, 0]))
    GL.glEndList()
    GL.glNewList(strip, GL.GL_COMPILE)
    GL.glBegin(GL.GL_LINE_LOOP)
    for i in (0, 2, 1, 3):
        GL.glArrayElement(i)
    GL.glEnd()
    GL.glEndList()

    # New array contents: a smaller, grey quad.  Direct draws see them, replays do not.
    verts2 = verts * 0.5 + 2.1
    cols2 = np.full((4, 3), 0.55, np.float32)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, verts2)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, cols2)
    GL.glTranslatef(22.1, 0.0, 0.0)
    GL.glDrawArrays(GL.GL_QUADS, 0, 4)
    GL.glTranslatef(20.3, 0.0, 0.0)
    GL.glCallList(quad)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 22.4, 0.0)
    GL.glCallList(tris)
    GL.glTranslatef(22.1, 0.0, 0.0)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)       # the replay still has its colours
    GL.glColor3f(0.3, 0.3, 0.3)
    GL.glCallList(tris)
    GL.glTranslatef(20.3, 0.0, 0.0)
    GL.glCallList(strip)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 43.2, 0.0)
    GL.glColor3f(0.9, 0.6, 0.1)                      # vertex array only: current colour at replay
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glNewList(quad + 100, GL.GL_COMPILE)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)       # not compiled: happens now
    GL.glDrawArrays(GL.GL_TRIANGLE_FAN, 0, 4)
    GL.glEndList()
    GL.glCallList(quad + 100)
    GL.glTranslatef(22.1, 0.0, 0.0)
    GL.glColor3f(0.2, 0.8, 0.9)
    GL.glCallList(quad + 100)


@scene(64, 64, tags=("display_list", "texture", "teximage"))
def dlist_texture_definitions(GL, GLU):
    """Lists that define textures (unpack state of compile time), set parameters and are called inside glBegin/glEnd."""
    ortho(GL, 64, 64)
    GL.glClearColor(0.3, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    tex = GL.glGenTextures(2)
    define, params_nearest, params_wrap, corner = _lists(GL, 4)
    # 3x2 RGB image with 4-byte aligned rows (padding bytes 0xEE).
    rows = bytes([255, 40, 40, 40, 255, 40, 40, 40, 255, 0xEE, 0xEE, 0xEE,
                  250, 250, 60, 60, 250, 250, 250, 60, 250, 0xEE, 0xEE, 0xEE])
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
    GL.glNewList(define, GL.GL_COMPILE)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex[0])
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 3, 2, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, rows)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex[1])
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE,
                    palette_texture(4, 4))
    GL.glEndList()
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)       # not compiled; the list keeps 4
    GL.glCallList(define)

    GL.glNewList(params_nearest, GL.GL_COMPILE)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glEndList()
    GL.glNewList(params_wrap, GL.GL_COMPILE)
    GL.glCallList(params_nearest)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_MIRRORED_REPEAT)
    GL.glEndList()
    for t in tex:
        GL.glBindTexture(GL.GL_TEXTURE_2D, t)
        GL.glCallList(params_wrap)

    # Vertex-only list called between glBegin and glEnd (spec 5.4 allows it).
    GL.glNewList(corner, GL.GL_COMPILE)
    GL.glTexCoord2f(-0.5, -0.5)
    GL.glVertex2f(0.0, 0.0)
    GL.glTexCoord2f(1.5, -0.5)
    GL.glVertex2f(27.0, 0.0)
    GL.glEndList()
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    for i, t in enumerate(tex):
        GL.glBindTexture(GL.GL_TEXTURE_2D, t)
        GL.glPushMatrix()
        GL.glTranslatef(3.3 + 31.1 * i, 3.4, 0.0)
        GL.glBegin(GL.GL_QUADS)
        GL.glCallList(corner)
        GL.glTexCoord2f(1.5, 1.5)
        GL.glVertex2f(27.0, 56.6)
        GL.glTexCoord2f(-0.5, 1.5)
        GL.glVertex2f(0.0, 56.6)
        GL.glEnd()
        GL.glPopMatrix()
