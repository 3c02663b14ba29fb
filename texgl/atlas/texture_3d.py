"""Chapter: 3D textures."""

from ._figure import Chapter, Figure

VOLUME = Figure(
    name="texture_3d",
    title="One 3D texture: a turned slice, the outside of the block, a volume rendering",
    panels=("one slice, turned by the texture matrix", "a cube with (s, t, r) = its corners",
            "96 slices blended back to front"),
    mesa_note="""
The bright lines in the difference (one pixel per row through the turned
slice, and along two edges of the cube) are pixels where softpipe samples the
3D texture far from the interpolated (s, t, r); llvmpipe agrees with texgl
there (0 pixels off in those two panels).  The same softpipe behaviour is noted
in the differential scenes of texgl/scenes/bump.py.  In the volume
rendering small differences add up over the 96 blended slices, and there
llvmpipe is further from softpipe than texgl is.
""",
    text="""
A 3D texture is a stack of images, depth x height x width texels, looked up
with (s, t, r) and filtered in three dimensions (trilinear within one level).
This one is 64^3 texels computed with NumPy and `texgl.procedural.fbm`: a
cloud: its colour runs from blue to orange with the noise, and its alpha
(opacity) is the density, high near the centre and 0 outside.

Left: a single square with r fixed at 1/2, whose coordinates are rotated
by the texture matrix: it cuts the volume at an angle, sampling between
the stored slices.  Middle: a cube whose corners carry (s, t, r) in {0, 1}^3,
so each face shows the texels on that face of the block.  Right: the classic
use of 3D textures in the fixed-function era, *volume rendering*: 96
squares stacked along the view direction, back to front, each textured
with the slice it cuts and blended with
`glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)`.  The texture matrix
turns the volume (the squares stay facing the viewer), and the slices
together look like a solid cloud.
""",
    code='''
import numpy as np
import texgl
from texgl import procedural
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, S)
glClearColor(0.05, 0.05, 0.08, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE)   # alpha stays 1: an opaque picture

# The volume: texel (i, j, k) at ((i + 1/2)/64, ...); array index [k, j, i].
c = (np.arange(64) + 0.5) / 64
z, y, x = np.meshgrid(c, c, c, indexing="ij")
r = np.sqrt((x - 0.5) ** 2 + (y - 0.5) ** 2 + (z - 0.5) ** 2)
cloud = procedural.fbm(6 * x, 6 * y, 6 * z, octaves=4, seed=1)
density = np.clip(1.6 * (0.42 - r) / 0.42 + 0.9 * cloud, 0, 1)
shade = np.clip(0.5 + cloud, 0, 1)        # colour from the noise, opacity from the density
rgba = np.stack([0.15 + 0.85 * shade, 0.25 + 0.5 * shade ** 2, 0.9 - 0.8 * shade,
                 0.2 * density ** 2], -1)
volume = (255 * rgba).round().astype(np.uint8)            # (64, 64, 64, 4)

tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_3D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 64, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, volume)
for wrap in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R):
    glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_BORDER)   # transparent outside
glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, (0, 0, 0, 0))
glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glEnable(GL_TEXTURE_3D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

def turn_volume():
    """Texture matrix: rotate (s, t, r) about the volume's centre."""
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glTranslatef(0.5, 0.5, 0.5)
    glRotatef(35, 1, 0, 0)
    glRotatef(-30, 0, 1, 0)
    glTranslatef(-0.5, -0.5, -0.5)
    glMatrixMode(GL_MODELVIEW)

def square(r, half=0.95):
    glBegin(GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        glTexCoord3f(s, t, r)
        glVertex3f(half * (2 * s - 1), half * (2 * t - 1), 0)
    glEnd()

# 1. One slice at r = 1/2, turned.
glViewport(0, 0, S, S)
turn_volume()
square(0.5)

# 2. The outside of the block: a cube, (s, t, r) about (x, y, z) / 2 + 1/2.
glViewport(S, 0, S, S)
glMatrixMode(GL_TEXTURE)
glLoadIdentity()
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
gluPerspective(30, 1, 1, 20)
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
glTranslatef(0, 0, -6.8)
glRotatef(25, 1, 0, 0)
glRotatef(-35, 0, 1, 0)
glEnable(GL_DEPTH_TEST)
glBegin(GL_QUADS)
for axis in range(3):
    for sign in (-1, 1):
        for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [0, 0, 0]
            p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = sign, a, b
            glTexCoord3f(*(0.5 + 0.49 * q for q in p))   # half a texel inside the border
            glVertex3f(*p)
glEnd()
glDisable(GL_DEPTH_TEST)

# 3. Volume rendering: 96 view-facing squares, back (r = 0) to front (r = 1).
glViewport(2 * S, 0, S, S)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
turn_volume()
glEnable(GL_BLEND)
glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
for k in range(96):
    square((k + 0.5) / 96)
glDisable(GL_BLEND)

ctx.save("texture_3d.png")
''')

CHAPTER = Chapter(
    key="texture_3d",
    title="3D textures",
    intro="""
`GL_TEXTURE_3D` (OpenGL 1.2) adds a third texture coordinate, r, and a
depth to the image.  It stores anything that varies through space: medical
volumes, fog densities, colour look-up tables, and the solid textures of
the next chapter.
""",
    figures=(VOLUME,),
)
