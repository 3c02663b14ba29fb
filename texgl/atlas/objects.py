"""Chapter: texture coordinates of the GLU and GLUT objects."""

from ._figure import Chapter, Figure

_UV_TEXTURE = '''
# A test texture: red grows with s, green with t, black lines every 1/8,
# and a white dot at (s, t) = (1/4, 1/4) to show which way is which.
yy, xx = np.mgrid[0:64, 0:64] + 0.5
uv = np.stack([255 * xx / 64, 255 * yy / 64, np.full_like(xx, 90)], -1)
uv[(xx % 8 < 1) | (yy % 8 < 1)] = 0
uv[np.hypot(xx - 16, yy - 16) < 3] = 255
uv = uv.astype(np.uint8)
tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, uv)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)

# White material, one directional light: MODULATE multiplies in the shading.
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glLightfv(GL_LIGHT0, GL_POSITION, (-0.4, 0.6, 1.0, 0.0))
glLightfv(GL_LIGHT0, GL_AMBIENT, (0.35, 0.35, 0.35, 1.0))
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, (1, 1, 1, 1))
glEnable(GL_DEPTH_TEST)
'''

_VIEW = '''
def view(i, columns):
    """Viewport i of a row of panels and a camera 6 units away."""
    glViewport(i * S, 0, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 0, 6, 0, 0, 0, 0, 1, 0)
'''

GLU_QUADRICS = Figure(
    name="glu_quadrics",
    title="gluSphere, gluCylinder, gluDisk and gluPartialDisk with gluQuadricTexture",
    panels=("gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk"),
    text="""
With `gluQuadricTexture(q, GL_TRUE)` the GLU quadrics send texture
coordinates with their vertices.  The test texture makes them readable: red
grows with s, green with t, lines every 1/8, the white dot at (1/4, 1/4).

* gluSphere: s goes once around the z axis, from 0 at +y, counter-clockwise
  seen from +z (SGI's GLU starts the angle at +y and sets s = 1 - i/slices);
  t runs from 0 at the -z pole to 1 at the +z pole.  The sphere here is
  turned so that +z points up.
* gluCylinder: s around as for the sphere, t from 0 at the base (z = 0) to 1
  at the top (z = height).
* gluDisk and gluPartialDisk: the texture is laid flat over the disk,
  (s, t) = (x/(2r) + 1/2, y/(2r) + 1/2) for outer radius r.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(4 * S, S)
glClearColor(0.12, 0.12, 0.15, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
''' + _UV_TEXTURE + _VIEW + '''
q = gluNewQuadric()
gluQuadricTexture(q, GL_TRUE)
gluQuadricNormals(q, GLU_SMOOTH)

view(0, 4)
glRotatef(-70, 1, 0, 0)                   # +z up, tilted towards us
glRotatef(-30, 0, 0, 1)
gluSphere(q, 1.2, 32, 24)

view(1, 4)
glRotatef(-70, 1, 0, 0)
glRotatef(-30, 0, 0, 1)
glTranslatef(0, 0, -1.1)
gluCylinder(q, 0.9, 0.9, 2.2, 32, 8)

view(2, 4)
glRotatef(-20, 1, 0, 0)
gluDisk(q, 0.3, 1.4, 32, 4)

view(3, 4)
glRotatef(-20, 1, 0, 0)
gluPartialDisk(q, 0.3, 1.4, 32, 4, 30, 250)
gluDeleteQuadric(q)

ctx.save("glu_quadrics.png")
''')

GLUT_OBJECTS = Figure(
    name="glut_objects",
    title="glutSolidTeapot has texture coordinates, the other GLUT solids do not",
    panels=("glutSolidTeapot", "glutSolidCube", "glutSolidCube + OBJECT_LINEAR texgen",
            "glutSolidTorus + OBJECT_LINEAR texgen"),
    text="""
freeglut's teapot is the one GLUT solid with texture coordinates: each of
its 32 Bézier patches is covered by the whole texture once (s and t from 0
to 1 over a patch), so the test texture shows the patch structure.

The other solids (cube, sphere, torus, cone, the Platonic solids) send no
texture coordinates: every vertex keeps the current texture coordinate, so
the whole cube shows the texture's colour at (0, 0) (second panel; LINEAR
averages the four corner texels there).  To texture
them, generate coordinates: `GL_OBJECT_LINEAR` texgen computes s and t
from the object-space position with two planes (third and fourth panels;
the next chapters do more with texgen).
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *
from texgl.GLUT import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(4 * S, S)
glClearColor(0.12, 0.12, 0.15, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
''' + _UV_TEXTURE + _VIEW + '''
glEnable(GL_NORMALIZE)

view(0, 4)
glRotatef(25, 1, 0, 0)
glRotatef(-35, 0, 1, 0)
glFrontFace(GL_CW)                        # the teapot's patches wind clockwise
glutSolidTeapot(1.25)
glFrontFace(GL_CCW)

view(1, 4)
glRotatef(25, 1, 0, 0)
glRotatef(-35, 0, 1, 0)
glTexCoord2f(0, 0)                        # every vertex of the cube gets this
glutSolidCube(1.6)

# s = x/2 + 1/2 and t = y/2 + 1/2 in object space.
glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
glTexGenfv(GL_S, GL_OBJECT_PLANE, (0.5, 0, 0, 0.5))
glTexGenfv(GL_T, GL_OBJECT_PLANE, (0, 0.5, 0, 0.5))
glEnable(GL_TEXTURE_GEN_S)
glEnable(GL_TEXTURE_GEN_T)

view(2, 4)
glRotatef(25, 1, 0, 0)
glRotatef(-35, 0, 1, 0)
glutSolidCube(1.6)

view(3, 4)
glRotatef(-50, 1, 0, 0)
glutSolidTorus(0.4, 1.0, 24, 48)

ctx.save("glut_objects.png")
''')

CHAPTER = Chapter(
    key="objects",
    title="Texture coordinates of the GLU and GLUT objects",
    intro="""
The ready-made objects of GLU and GLUT come with normals, and some with
texture coordinates.  Where the coordinates run decides where a texture
lands; a texture that shows s and t makes it visible.
""",
    figures=(GLU_QUADRICS, GLUT_OBJECTS),
)
