"""GLUT geometry: freeglut 3.x's solids and wireframes, its teapot (lit, textured,
wire) and the classic evaluator teapot.

Tagged ``"glut"``: the differential harness renders these on Mesa through
freeglut itself (PyOpenGL's GLX platform, a hidden freeglut window of the
scene's size under Xvfb), so texgl's shapes are compared with freeglut's own
vertex arrays.  The classic teapot has no library on Mesa: it is drawn there
with GLUT 3.7's evaluator calls (:func:`texgl.glut.teapot.classic_teapot_gl`
on PyOpenGL), on texgl with ``glutSolidTeapot(size, classic=True)``.

Shapes are turned by odd angles so no silhouette edge runs through pixel
centres, and lit by a directional light that grazes no face at exactly
n.L = 0.
"""

from __future__ import annotations


from ._registry import scene
from ._util import checker, glut_for, make_texture

TAGS = ("glut",)


_glut = glut_for


def _teapot(GL, size, wire=False, classic=False):
    G = _glut(GL)
    if not classic:
        (G.glutWireTeapot if wire else G.glutSolidTeapot)(size)
    elif GL.__name__.startswith("texgl"):
        (G.glutWireTeapot if wire else G.glutSolidTeapot)(size, classic=True)
    else:
        from texgl.glut.teapot import classic_teapot_gl
        classic_teapot_gl(GL, size, wire)


def _view(GL, GLU, w, h, fovy=30.0, dist=7.0, clear=(0.07, 0.08, 0.11, 1.0)):
    GL.glViewport(0, 0, w, h)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(fovy, w / h, 1.0, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, -dist)
    GL.glClearColor(*clear)
    GL.glClearDepth(1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)


def _light(GL, specular=True):
    """One directional light (set in eye space), colour material for the diffuse colour."""
    GL.glPushMatrix()
    GL.glLoadIdentity()
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.45, 0.62, 0.83, 0.0))
    GL.glPopMatrix()
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (0.9, 0.88, 0.82, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (0.7, 0.7, 0.7, 1.0) if specular else (0, 0, 0, 1))
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.18, 0.18, 0.22, 1.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 28.0)
    GL.glColorMaterial(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT_AND_DIFFUSE)
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_NORMALIZE)       # the scenes scale their shapes


def _place(GL, x, y, color, ax=23.0, ay=31.0, s=1.0):
    GL.glLoadIdentity()
    GL.glTranslatef(x, y, -7.0)
    GL.glRotatef(ax, 1.0, 0.0, 0.0)
    GL.glRotatef(ay, 0.0, 1.0, 0.0)
    if s != 1.0:
        GL.glScalef(s, s, s)
    GL.glColor4f(*color)


_COLORS = ((0.95, 0.35, 0.25, 1.0), (0.3, 0.85, 0.4, 1.0), (0.35, 0.5, 0.95, 1.0),
           (0.95, 0.8, 0.25, 1.0), (0.8, 0.4, 0.9, 1.0), (0.3, 0.85, 0.85, 1.0))


def _polyhedra(GL, G, kind):
    """Five polyhedra in a row (kind 'Solid' or 'Wire')."""
    shapes = (("Tetrahedron", 1.05), ("Cube", None), ("Octahedron", 1.1),
              ("Dodecahedron", 0.62), ("Icosahedron", 1.1))
    for k, (name, s) in enumerate(shapes):
        _place(GL, -4.42 + 2.21 * k, 0.03, _COLORS[k], 19.0 + 7 * k, 27.0 + 11 * k,
               s if s is not None else 1.0)
        if name == "Cube":
            getattr(G, f"glut{kind}Cube")(1.3)
        else:
            getattr(G, f"glut{kind}{name}")()


@scene(160, 48, tags=TAGS + ("lighting",))
def glut_solid_polyhedra(GL, GLU):
    """Lit glutSolid tetrahedron, cube, octahedron, dodecahedron, icosahedron (freeglut face normals)."""
    _view(GL, GLU, 160, 48)
    _light(GL)
    _polyhedra(GL, _glut(GL), "Solid")


@scene(160, 48, tags=TAGS + ("lines",))
def glut_wire_polyhedra(GL, GLU):
    """Unlit glutWire tetrahedron, cube, octahedron, dodecahedron, icosahedron: one line loop per face."""
    _view(GL, GLU, 160, 48)
    _polyhedra(GL, _glut(GL), "Wire")


@scene(160, 48, tags=TAGS + ("lighting", "lines"))
def glut_wire_polyhedra_lit(GL, GLU):
    """Lit wire polyhedra: freeglut's wire faces carry their face normals."""
    _view(GL, GLU, 160, 48)
    _light(GL, specular=False)
    _polyhedra(GL, _glut(GL), "Wire")


def _round(GL, G, kind, slices=14, stacks=9):
    _place(GL, -3.62, 0.05, _COLORS[0], 67.0, 13.0)
    getattr(G, f"glut{kind}Sphere")(1.05, slices, stacks)
    _place(GL, -1.19, -0.71, _COLORS[1], -71.0, 17.0)
    getattr(G, f"glut{kind}Cone")(0.95, 1.8, slices, 3)
    _place(GL, 1.22, 0.04, _COLORS[2], 58.0, 21.0)
    getattr(G, f"glut{kind}Torus")(0.31, 0.78, 9, slices + 2)
    _place(GL, 3.21, -0.53, _COLORS[3], -63.0, 29.0)
    getattr(G, f"glut{kind}Cylinder")(0.7, 1.6, slices - 2, 2)


@scene(160, 56, tags=TAGS + ("lighting",))
def glut_solid_round(GL, GLU):
    """Lit glutSolidSphere, glutSolidCone, glutSolidTorus, glutSolidCylinder (smooth normals)."""
    _view(GL, GLU, 160, 56)
    _light(GL)
    _round(GL, _glut(GL), "Solid")


@scene(160, 56, tags=TAGS + ("lines",))
def glut_wire_round(GL, GLU):
    """Unlit glutWireSphere, glutWireCone, glutWireTorus, glutWireCylinder (strips, lines, loops)."""
    _view(GL, GLU, 160, 56)
    _round(GL, _glut(GL), "Wire", slices=11, stacks=7)


@scene(160, 56, tags=TAGS + ("lighting", "flat"))
def glut_solid_round_flat(GL, GLU):
    """Flat-shaded lit round solids: each strip triangle takes its last vertex's lit colour."""
    _view(GL, GLU, 160, 56)
    _light(GL)
    GL.glShadeModel(GL.GL_FLAT)
    _round(GL, _glut(GL), "Solid", slices=9, stacks=6)


@scene(128, 64, tags=TAGS + ("lighting", "lines"))
def glut_rhombic_dodecahedron(GL, GLU):
    """glutSolidRhombicDodecahedron and glutWireRhombicDodecahedron, with a small and a large cube."""
    G = _glut(GL)
    _view(GL, GLU, 128, 64)
    _light(GL)
    _place(GL, -2.41, 0.12, _COLORS[4], 27.0, 38.0, 1.45)
    G.glutSolidRhombicDodecahedron()
    _place(GL, 2.37, 0.08, _COLORS[5], 33.0, -24.0, 1.45)
    G.glutWireRhombicDodecahedron()
    _place(GL, -0.02, -0.93, _COLORS[3], 41.0, 17.0)
    G.glutSolidCube(0.61)
    GL.glDisable(GL.GL_LIGHTING)
    _place(GL, 0.03, 0.71, _COLORS[0], 12.0, 53.0)
    G.glutWireCube(0.83)


@scene(128, 96, tags=TAGS + ("lighting", "cull"))
def glut_teapot_lit(GL, GLU):
    """freeglut's solid teapot, lit, back faces culled with glFrontFace(GL_CW) around it."""
    _view(GL, GLU, 128, 96)
    _light(GL)
    _place(GL, 0.02, -0.05, (0.85, 0.55, 0.3, 1.0), 21.0, -33.0)
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glFrontFace(GL.GL_CW)
    _teapot(GL, 1.1)
    GL.glFrontFace(GL.GL_CCW)


@scene(128, 96, tags=TAGS + ("texture", "lighting", "cull"))
def glut_teapot_textured(GL, GLU):
    """Textured freeglut teapot: its texture coordinates are (r/7, c/7) per 8x8 patch; GL_MODULATE with lighting."""
    _view(GL, GLU, 128, 96)
    _light(GL, specular=False)
    tex = checker(16, 16, cell=2, c0=(250, 235, 120, 255), c1=(60, 110, 200, 255))
    make_texture(GL, tex, filt=GL.GL_LINEAR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    _place(GL, -0.03, -0.02, (1.0, 1.0, 1.0, 1.0), 27.0, 41.0)
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glFrontFace(GL.GL_CW)
    _teapot(GL, 1.1)
    GL.glFrontFace(GL.GL_CCW)


@scene(128, 96, tags=TAGS + ("texture", "replace"))
def glut_teapot_texcoords(GL, GLU):
    """Unlit teapot with GL_REPLACE and a NEAREST palette-like checker: shows the texture coordinates alone."""
    _view(GL, GLU, 128, 96)
    tex = checker(8, 8, cell=1, c0=(240, 90, 60, 255), c1=(40, 200, 160, 255))
    make_texture(GL, tex)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    _place(GL, 0.04, 0.03, (1.0, 1.0, 1.0, 1.0), 29.0, 151.0)
    GL.glFrontFace(GL.GL_CW)
    _teapot(GL, 1.05)
    GL.glFrontFace(GL.GL_CCW)


@scene(192, 144, tags=TAGS + ("lines", "lighting"))
def glut_teapot_wire(GL, GLU):
    """freeglut's wire teapot (10x10 line strips per patch), lit by its patch normals."""
    _view(GL, GLU, 192, 144)
    _light(GL, specular=False)
    _place(GL, 0.01, -0.04, (0.5, 0.9, 0.6, 1.0), 24.0, 29.0)
    _teapot(GL, 1.1, wire=True)


@scene(128, 96, tags=TAGS + ("lighting", "evaluator", "texture", "cull"))
def glut_teapot_classic(GL, GLU):
    """The classic GLUT teapot: glMap2f/glEvalMesh2 (grid 7), GL_AUTO_NORMAL, GL_NORMALIZE, textured, culled CW."""
    _view(GL, GLU, 128, 96)
    _light(GL)
    tex = checker(16, 16, cell=4, c0=(255, 255, 255, 255), c1=(150, 60, 40, 255))
    make_texture(GL, tex, filt=GL.GL_LINEAR)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    _place(GL, 0.03, -0.06, (0.9, 0.85, 0.8, 1.0), 19.0, -37.0)
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glFrontFace(GL.GL_CW)
    _teapot(GL, 1.1, classic=True)
    GL.glFrontFace(GL.GL_CCW)


@scene(192, 144, tags=TAGS + ("lines", "evaluator", "lighting"))
def glut_teapot_classic_wire(GL, GLU):
    """The classic wire teapot: glEvalMesh2(GL_LINE) on a 10x10 grid per patch, lit by GL_AUTO_NORMAL."""
    _view(GL, GLU, 192, 144)
    _light(GL, specular=False)
    _place(GL, -0.02, -0.03, (0.95, 0.75, 0.35, 1.0), 23.0, -31.0)
    _teapot(GL, 1.1, wire=True, classic=True)


@scene(128, 64, tags=TAGS + ("lighting", "cull", "polygon_mode"))
def glut_inside_and_edges(GL, GLU):
    """Front faces culled (the inside of sphere and torus shows), and a cone in glPolygonMode GL_LINE."""
    G = _glut(GL)
    _view(GL, GLU, 128, 64)
    _light(GL)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, GL.GL_TRUE)
    GL.glEnable(GL.GL_CULL_FACE)
    GL.glCullFace(GL.GL_FRONT)
    _place(GL, -2.42, 0.04, _COLORS[2], 61.0, 23.0)
    G.glutSolidSphere(1.2, 12, 8)
    _place(GL, 0.05, 0.02, _COLORS[0], 52.0, 17.0)
    G.glutSolidTorus(0.38, 0.86, 8, 13)
    GL.glDisable(GL.GL_CULL_FACE)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE)
    _place(GL, 2.51, -0.77, _COLORS[3], -66.0, 19.0)
    G.glutSolidCone(0.95, 1.7, 9, 2)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)


@scene(160, 48, tags=TAGS + ("lighting",))
def glut_degenerate_arguments(GL, GLU):
    """freeglut's odd inputs: sphere of radius -0.6 (mirrored), 1-slice sphere, 3-sided torus, 1-stack cone, cube -0.7."""
    G = _glut(GL)
    _view(GL, GLU, 160, 48)
    _light(GL)
    _place(GL, -4.41, 0.02, _COLORS[0], 37.0, 21.0)
    G.glutSolidSphere(-1.05, 10, 7)
    _place(GL, -2.19, 0.03, _COLORS[1], 63.0, 12.0)
    G.glutSolidSphere(1.0, 1, 5)           # one slice: degenerate strips, nothing much visible
    G.glutSolidSphere(0.8, 3, 2)           # the coarsest real sphere: a double triangle fan
    G.glutSolidSphere(1.1, 5, 1)           # stacks < 2: nothing
    _place(GL, 0.02, 0.02, _COLORS[2], 57.0, 19.0)
    G.glutSolidTorus(0.36, 0.8, 3, 5)
    G.glutSolidTorus(0.36, 0.8, 1, 5)      # sides < 2: nothing
    _place(GL, 2.23, -0.63, _COLORS[3], -58.0, 24.0)
    G.glutSolidCone(0.9, 1.6, 7, 1)
    _place(GL, 4.39, 0.04, _COLORS[4], 29.0, 34.0)
    G.glutSolidCube(-1.25)


@scene(96, 96, tags=TAGS + ("lighting", "blend"))
def glut_translucent_shapes(GL, GLU):
    """Blended lit sphere over an opaque wire icosahedron and a solid octahedron (alpha from colour material)."""
    G = _glut(GL)
    _view(GL, GLU, 96, 96)
    _light(GL)
    _place(GL, -0.52, -0.46, _COLORS[1], 18.0, 29.0, 0.9)
    G.glutSolidOctahedron()
    GL.glDisable(GL.GL_LIGHTING)
    _place(GL, 0.55, 0.49, _COLORS[5], 22.0, 41.0, 0.9)
    G.glutWireIcosahedron()
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_BLEND)
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
    GL.glDepthMask(GL.GL_FALSE)
    _place(GL, 0.03, 0.02, (0.95, 0.45, 0.3, 0.55), 71.0, 13.0)
    G.glutSolidSphere(0.8, 16, 11)
    GL.glDepthMask(GL.GL_TRUE)


@scene(128, 64, tags=TAGS + ("lighting", "lines"))
def glut_sierpinski_sponge(GL, GLU):
    """glutSolidSierpinskiSponge (3 levels, lit) and glutWireSierpinskiSponge (2 levels) with offsets and scales."""
    _view(GL, GLU, 128, 64)
    G = _glut(GL)
    _light(GL)
    _place(GL, -1.6, 0.0, _COLORS[0], 25.0, 30.0)
    G.glutSolidSierpinskiSponge(3, (0.1, -0.05, 0.0), 1.3)
    GL.glDisable(GL.GL_LIGHTING)
    _place(GL, 1.6, 0.0, _COLORS[2], -35.0, 20.0)
    G.glutWireSierpinskiSponge(2, (0.0, 0.0, 0.0), 1.2)
