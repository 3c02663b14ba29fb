"""Chapter: light maps, multi-pass beside multitexture."""

from ._figure import Chapter, Figure

LIGHTMAP = Figure(
    name="lightmaps",
    title="A light-mapped room: two passes, or two texture units",
    panels=("pass 1 only: the base texture", "the light map alone",
            "multi-pass: glBlendFunc(GL_ZERO, GL_SRC_COLOR)", "multitexture: unit 1 MODULATE"),
    columns=2,
    text="""
Quake's walls were lit by *light maps*: a second, low-resolution texture
holding the light arriving at each point, precomputed once and multiplied
into the base texture at draw time.  Here the room has bricks (64x64,
repeated) and a soft spot light map (16x16, LINEAR, stretched over each
surface by the texture matrix).

Before multitexture (GL 1.3) it took two passes over the same geometry:
first the bricks, then the light map with blending set to framebuffer x
texture (`glBlendFunc(GL_ZERO, GL_SRC_COLOR)`) and `glDepthFunc(GL_LEQUAL)`,
so the second pass lands exactly on the pixels of the first (bottom left).
With two texture units it is one pass: unit 0 REPLACEs with the bricks,
unit 1 MODULATEs by the light map, each unit with its own coordinates and
texture matrix (bottom right).

The two pictures are the same (the program prints the difference).  On a
GPU with an 8-bit framebuffer they differ by a rounding step here and there,
as the two-pass version rounds the bricks to 8 bits between the passes;
Mesa's softpipe, and texgl after it, keep the colours as floats until the
frame is read, so here they agree exactly.  Multitexture draws the geometry
once and leaves blending free for other uses.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, 2 * S)
glClearColor(0.05, 0.05, 0.08, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)
glDepthFunc(GL_LEQUAL)

# Bricks 64 x 64 (8-texel rows, 16-texel bricks, grey mortar), and a spot light map.
yy, xx = np.mgrid[0:64, 0:64]
row = yy // 8
mortar = (yy % 8 == 0) | ((xx + 8 * (row % 2)) % 16 == 0)
shade = 0.8 + 0.2 * np.sin(row * 2.1 + (xx + 8 * (row % 2)) // 16 * 1.7)
bricks = np.where(mortar[..., None], [150, 150, 140], [175, 75, 50] * shade[..., None])
bricks = bricks.astype(np.uint8)
c = (np.arange(16) + 0.5) / 16 - 0.5
spot = 0.3 + 0.7 * np.exp(-(c[:, None] ** 2 + c[None, :] ** 2) / 0.1)
lightmap = (255 * spot[..., None] * (1.0, 0.85, 0.6)).round().astype(np.uint8)

glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
brick_tex, light_tex = glGenTextures(2)
for tex, image, wrap in ((brick_tex, bricks, GL_REPEAT), (light_tex, lightmap, GL_CLAMP_TO_EDGE)):
    glBindTexture(GL_TEXTURE_2D, tex)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, image.shape[1], image.shape[0], GL_RGB,
                      GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)

# The room: back wall, left wall, floor; each corner (x, y, z, s, t) with (s, t)
# in wall units (bricks repeat once per unit; the light map spans 0..6 x 0..3).
surfaces = [
    [(-3, 0, -3, 0, 0), (3, 0, -3, 6, 0), (3, 3, -3, 6, 3), (-3, 3, -3, 0, 3)],
    [(-3, 0, 3, 0, 0), (-3, 0, -3, 6, 0), (-3, 3, -3, 6, 3), (-3, 3, 3, 0, 3)],
    [(-3, 0, 3, 0, 0), (3, 0, 3, 6, 0), (3, 0, -3, 6, 6), (-3, 0, -3, 0, 6)],
]

def room(units):
    """Draw the room, sending each corner's (s, t) to every unit in ``units``."""
    for quad in surfaces:
        glBegin(GL_QUADS)
        for x, y, z, s, t in quad:
            for unit in units:
                glMultiTexCoord2f(unit, s, t)
            glVertex3f(x, y, z)
        glEnd()

def light_matrix(unit):
    """The light map's texture matrix: 0..6 wall units onto 0..1, spot off-centre."""
    glActiveTexture(unit)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glTranslatef(0.08, -0.05, 0)
    glScalef(1 / 5.0, 1 / 3.5, 1)
    glMatrixMode(GL_MODELVIEW)

def camera(col, row):
    glViewport(col * S, (1 - row) * S, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60, 1, 0.5, 30)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(1.8, 1.6, 3.4, -0.6, 0.9, -2.0, 0, 1, 0)

glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
glEnable(GL_TEXTURE_2D)

camera(0, 0)                              # the bricks alone
glBindTexture(GL_TEXTURE_2D, brick_tex)
room([GL_TEXTURE0])

camera(1, 0)                              # the light map alone
light_matrix(GL_TEXTURE0)
glBindTexture(GL_TEXTURE_2D, light_tex)
room([GL_TEXTURE0])

camera(0, 1)                              # multi-pass
glMatrixMode(GL_TEXTURE)
glLoadIdentity()
glMatrixMode(GL_MODELVIEW)
glBindTexture(GL_TEXTURE_2D, brick_tex)
room([GL_TEXTURE0])
light_matrix(GL_TEXTURE0)
glBindTexture(GL_TEXTURE_2D, light_tex)
glEnable(GL_BLEND)
glBlendFunc(GL_ZERO, GL_SRC_COLOR)        # framebuffer = framebuffer x light map
room([GL_TEXTURE0])
glDisable(GL_BLEND)
glMatrixMode(GL_TEXTURE)
glLoadIdentity()
glMatrixMode(GL_MODELVIEW)

camera(1, 1)                              # multitexture, one pass
glActiveTexture(GL_TEXTURE0)
glBindTexture(GL_TEXTURE_2D, brick_tex)
glActiveTexture(GL_TEXTURE1)
glBindTexture(GL_TEXTURE_2D, light_tex)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
light_matrix(GL_TEXTURE1)
room([GL_TEXTURE0, GL_TEXTURE1])

image = ctx.image().astype(int)           # (height, width, 4), top row first
multi_pass, multitexture = image[S:, :S, :3], image[S:, S:, :3]
difference = np.abs(multi_pass - multitexture)
print(f"multi-pass against multitexture: {np.mean(difference > 1) * 100:.2f} % of the "
      f"pixels differ by more than 1/255; largest difference {difference.max()}/255")

ctx.save("lightmaps.png")
''')

CHAPTER = Chapter(
    key="lightmaps",
    title="Light maps: multi-pass beside multitexture",
    intro="""
Several textures on one surface, each for a different purpose: the classic
case is a base texture times a light map.  The same picture can be made in
two passes with blending, or in one with two texture units.
""",
    figures=(LIGHTMAP,),
)
