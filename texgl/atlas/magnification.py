"""Chapter: magnification, NEAREST against LINEAR."""

from ._figure import Chapter, Figure

MAGNIFY = Figure(
    name="magnify",
    title="A 16x16 texture on 256 pixels",
    panels=("GL_NEAREST", "GL_LINEAR"),
    pixelated=True,
    text="""
When a texel covers more than one pixel the texture is *magnified*, and
`GL_TEXTURE_MAG_FILTER` decides what a pixel between texel centres gets.
NEAREST takes the texel the sample point falls in: hard-edged squares, the
texture's true values.  LINEAR takes the four texels around the point,
weighted by distance (bilinear interpolation): smooth, but a 16x16 image
cannot become sharper than it is, so edges blur over a texel.

Magnification never uses mipmaps: only level 0 (the base level) is read.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, S)
glClearColor(0.1, 0.1, 0.1, 1)
glClear(GL_COLOR_BUFFER_BIT)

# A 16 x 16 pixel-art face (row 0 is the bottom row of the texture).
art = [
    "................",
    ".....######.....",
    "...##oooooo##...",
    "..#oooooooooo#..",
    ".#oooooooooooo#.",
    ".#ooo##oo##ooo#.",
    "#oooo##oo##oooo#",
    "#oooooooooooooo#",
    "#oooooooooooooo#",
    "#oo#oooooooo#oo#",
    ".#oo#oooooo#oo#.",
    ".#ooo######ooo#.",
    "..#oooooooooo#..",
    "...##oooooo##...",
    ".....######.....",
    "................",
]
colours = {".": (40, 60, 120), "#": (20, 20, 20), "o": (250, 210, 60)}
face = np.array([[colours[c] for c in row] for row in art[::-1]], np.uint8)

tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, face)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

for i, mag in enumerate((GL_NEAREST, GL_LINEAR)):
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag)
    glViewport(i * S, 0, S, S)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-1, -1)
    glTexCoord2f(1, 0); glVertex2f(1, -1)
    glTexCoord2f(1, 1); glVertex2f(1, 1)
    glTexCoord2f(0, 1); glVertex2f(-1, 1)
    glEnd()

ctx.save("magnify.png")
''')

TEXEL_CENTRES = Figure(
    name="texel_centres",
    title="Where the texel centres are",
    panels=("GL_NEAREST", "GL_LINEAR, GL_CLAMP_TO_EDGE", "GL_LINEAR, GL_REPEAT"),
    columns=1,
    text="""
A 1D texture of four texels (red, green, blue, white) stretched over the
width of each strip.  The white ticks mark s = (i + 1/2)/4, the centres of
the texels: there LINEAR returns a texel's own colour, and halfway between
two centres it returns their average.  NEAREST switches colour at the texel
*edges*, s = i/4.

Between the first centre and the left edge LINEAR needs a texel to the left
of texel 0.  CLAMP_TO_EDGE repeats texel 0 there, so the strip ends in pure
red; REPEAT takes the last texel, so the red blends into white towards the
edge, and the white into red at the other end.  This is why texture atlases
and tiles need CLAMP_TO_EDGE, or a border of repeated texels.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, S)
glClearColor(0.1, 0.1, 0.1, 1)
glClear(GL_COLOR_BUFFER_BIT)
glMatrixMode(GL_PROJECTION)
glOrtho(0, 1, 0, 3, -1, 1)                # x: s from 0 to 1; y: three strips
glMatrixMode(GL_MODELVIEW)

texels = np.array([[230, 40, 40], [40, 200, 60], [40, 80, 230], [255, 255, 255]], np.uint8)
tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_1D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, texels)
glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

strips = [(GL_NEAREST, GL_CLAMP_TO_EDGE), (GL_LINEAR, GL_CLAMP_TO_EDGE),
          (GL_LINEAR, GL_REPEAT)]
for i, (mag, wrap) in enumerate(strips):
    y = 2 - i                             # first strip at the top
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, mag)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, wrap)
    glEnable(GL_TEXTURE_1D)
    glBegin(GL_QUADS)
    glTexCoord1f(0); glVertex2f(0, y + 0.08)
    glTexCoord1f(1); glVertex2f(1, y + 0.08)
    glTexCoord1f(1); glVertex2f(1, y + 0.72)
    glTexCoord1f(0); glVertex2f(0, y + 0.72)
    glEnd()
    glDisable(GL_TEXTURE_1D)
    glColor3f(1, 1, 1)
    glBegin(GL_TRIANGLES)                 # a tick under each texel centre
    for k in range(4):
        x = (k + 0.5) / 4
        glVertex2f(x - 0.012, y + 0.0); glVertex2f(x + 0.012, y + 0.0); glVertex2f(x, y + 0.07)
    glEnd()

ctx.save("texel_centres.png")
''')

CHAPTER = Chapter(
    key="magnification",
    title="Magnification: NEAREST against LINEAR",
    intro="""
A texture coordinate (s, t) in [0, 1] lands at u = s W, v = t H in texels.
Texel i covers u from i to i + 1, and its centre is at i + 1/2.  Which texels
a pixel reads, and how it weighs them, is the filter.  When the texture is
enlarged on screen, only two filters exist.
""",
    figures=(MAGNIFY, TEXEL_CENTRES),
)
