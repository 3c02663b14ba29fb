"""Chapter: 1D textures."""

from ._figure import Chapter, Figure

_TERRAIN = '''
# A height field: a few smooth hills on a 96 x 96 grid over [-1, 1]^2.
n = 96
g = np.linspace(-1.0, 1.0, n)
x, y = np.meshgrid(g, g)
height = (0.55 * np.exp(-((x - 0.3) ** 2 + (y - 0.2) ** 2) * 6)
          + 0.35 * np.exp(-((x + 0.45) ** 2 + (y + 0.3) ** 2) * 9)
          + 0.08 * np.sin(5 * x) * np.cos(4 * y))
positions = np.stack([x, y, height], -1).reshape(-1, 3).astype(np.float32)
# Normals from the height gradient, for the lighting.
hy, hx = np.gradient(height, g, g)
normals = np.stack([-hx, -hy, np.ones_like(hx)], -1)
normals = (normals / np.linalg.norm(normals, axis=-1, keepdims=True)).reshape(-1, 3)
normals = normals.astype(np.float32)
cells = np.arange(n * n).reshape(n, n)[:-1, :-1].reshape(-1)
indices = np.stack([cells, cells + 1, cells + n + 1, cells, cells + n + 1, cells + n], -1)
indices = indices.reshape(-1).astype(np.uint32)

def draw_terrain(i):
    glViewport(i * S, 0, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(35, 1, 0.5, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.2, -2.5, 2.3, 0, 0.05, -0.15, 0, 0, 1)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_NORMAL_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, positions)
    glNormalPointer(GL_FLOAT, 0, normals)
    glDrawElements(GL_TRIANGLES, len(indices), GL_UNSIGNED_INT, indices)
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_NORMAL_ARRAY)
'''

TERRAIN = Figure(
    name="texture_1d_terrain",
    title="1D textures as colour maps and contour lines",
    panels=("a colour ramp by height (LINEAR)", "contour lines every 0.05 (LINEAR, REPEAT)",
            "contour lines, NEAREST"),
    text="""
A 1D texture is a row of texels looked up with s alone: a function of one
variable, with filtering for free.  Here s is the height of the terrain,
generated per vertex by `GL_OBJECT_LINEAR` texgen with the plane
s = a z + b, so the texture maps heights to colours.

Left: a hypsometric ramp (water, grass, rock, snow) in 8 texels, clamped
to the edge: LINEAR interpolation smooths the colour bands.  Middle: a
texture of 16 texels, one dark and the rest light, repeated every 0.05 in
height, draws contour lines that follow the shape exactly, whatever the mesh
resolution: the texgen runs per vertex, the lookup per pixel.  Right: the
same with NEAREST, the lines are one texel thick and stair-stepped.
Lighting is MODULATEd in.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, S)
glClearColor(0.12, 0.12, 0.15, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glLightfv(GL_LIGHT0, GL_POSITION, (-0.5, -0.3, 1.0, 0.0))
glLightfv(GL_LIGHT0, GL_AMBIENT, (0.3, 0.3, 0.3, 1.0))
glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, (1, 1, 1, 1))
''' + _TERRAIN + '''
ramp = np.array([[30, 70, 170], [60, 140, 200], [70, 160, 70], [50, 120, 50],
                 [140, 120, 80], [120, 100, 90], [230, 230, 235], [255, 255, 255]], np.uint8)
lines = np.full((16, 3), 235, np.uint8)
lines[0] = (30, 30, 40)

glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
textures = glGenTextures(2)
for tex, image, wrap in ((textures[0], ramp, GL_CLAMP_TO_EDGE), (textures[1], lines, GL_REPEAT)):
    glBindTexture(GL_TEXTURE_1D, tex)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, len(image), 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, wrap)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glEnable(GL_TEXTURE_1D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
glEnable(GL_TEXTURE_GEN_S)

# Heights -0.1 .. 0.65 onto the ramp: s = (z + 0.1) / 0.75.
glBindTexture(GL_TEXTURE_1D, textures[0])
glTexGenfv(GL_S, GL_OBJECT_PLANE, (0, 0, 1 / 0.75, 0.1 / 0.75))
draw_terrain(0)

# One repeat of the line texture per 0.05 of height: s = z / 0.05.
glBindTexture(GL_TEXTURE_1D, textures[1])
glTexGenfv(GL_S, GL_OBJECT_PLANE, (0, 0, 20, 0))
draw_terrain(1)
glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
draw_terrain(2)

ctx.save("texture_1d_terrain.png")
''')

CHAPTER = Chapter(
    key="texture_1d",
    title="1D textures",
    intro="""
`GL_TEXTURE_1D` is a texture one texel high, with its own target, wrap
mode for s and filters.  It is the natural way to apply a function of one
value, height, distance, an angle, across a surface.
""",
    figures=(TERRAIN,),
)
