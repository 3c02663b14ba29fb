"""Chapter: minification and the mipmap filters."""

from ._figure import Chapter, Figure

_FLOOR = '''
def floor():
    """The floor y = 0, 160 x 160 units; one texture repeat per unit."""
    glBegin(GL_QUADS)
    glTexCoord2f(-80, 0); glVertex3f(-80, 0, 2)
    glTexCoord2f(80, 0); glVertex3f(80, 0, 2)
    glTexCoord2f(80, 160); glVertex3f(80, 0, -158)
    glTexCoord2f(-80, 160); glVertex3f(-80, 0, -158)
    glEnd()
'''

MIN_FILTERS = Figure(
    name="min_filters",
    title="The same floor under all six minification filters",
    panels=("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
            "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"),
    columns=3,
    text="""
A checkered floor recedes to the horizon: towards the top of each panel a
pixel covers many texels.  Without mipmaps (top left, top middle) each pixel
still reads only one or four texels out of the many it covers, and which
ones is a matter of chance: the distance dissolves into moiré and noise, and
in an animation it would shimmer.

With mipmaps the GL reads from a smaller, pre-filtered copy of the texture
whose texels are about pixel-sized.  `*_MIPMAP_NEAREST` picks the nearest
level, so the level switches show as lines across the floor (top right,
bottom left); `*_MIPMAP_LINEAR` blends the two nearest levels, so the
switches disappear (bottom middle and right).  The first word says how texels
are read *within* a level: NEAREST or LINEAR.  LINEAR_MIPMAP_LINEAR is
"trilinear" filtering, the usual choice.  Far away it is grey: the average of
the checker's two colours, which is the right answer for a pixel covering
many checks.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, 2 * S)
glClearColor(0.55, 0.7, 0.9, 1)
glClear(GL_COLOR_BUFFER_BIT)

# 64 x 64 checker, 8-texel squares; gluBuild2DMipmaps makes the levels.
yy, xx = np.mgrid[0:64, 0:64]
checker = np.where(((xx // 8 + yy // 8) % 2)[..., None] == 0, [250, 245, 235], [30, 60, 150])
checker = checker.astype(np.uint8)
tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, checker)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
''' + _FLOOR + '''
filters = [GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
           GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR]
for i, min_filter in enumerate(filters):
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter)
    glViewport((i % 3) * S, (1 - i // 3) * S, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50, 1, 0.3, 200)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.13, 1.0, 2.0, 0.3, -0.5, -6.0, 0, 1, 0)
    floor()

ctx.save("min_filters.png")
''')

MIP_LEVELS = Figure(
    name="mipmap_levels",
    title="Which level each pixel reads",
    panels=("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
            "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR"),
    columns=3,
    text="""
The same floor, but every mipmap level is uploaded by hand as a solid colour:
level 0 white, 1 red, 2 green, 3 blue, 4 yellow, 5 magenta, 6 cyan.  Now the
picture shows the level of detail, lambda = log2(texels per pixel), that the
GL computed for each pixel (spec section 3.8.8).

NEAREST and LINEAR never look at the levels: all white.
`*_MIPMAP_NEAREST` rounds lambda to a level, so the floor falls into bands;
`*_MIPMAP_LINEAR` mixes the two levels around lambda, so the colours blend.
The band edges have small steps: like Mesa's softpipe, texgl computes one
lambda per 2x2 block of pixels, from the larger of the texture's two rates
of change there, an approximation spec section 3.8.8 allows.

The program prints what the levels cost: the chain 64 x 64, 32 x 32, ...,
1 x 1 holds 1 + 1/4 + 1/16 + ... = 4/3 of level 0's texels, a third more
memory for the whole mipmap.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, 2 * S)
glClearColor(0.55, 0.7, 0.9, 1)
glClear(GL_COLOR_BUFFER_BIT)

level_colours = [(255, 255, 255), (230, 40, 40), (40, 200, 60), (40, 80, 230),
                 (250, 220, 30), (220, 40, 220), (40, 220, 220)]
tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
size, level = 64, 0
while size >= 1:                          # levels 64x64 ... 1x1, one colour each
    image = np.empty((size, size, 3), np.uint8)
    image[...] = level_colours[level]
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    size, level = size // 2, level + 1

texels = [glGetTexLevelParameteriv(GL_TEXTURE_2D, i, GL_TEXTURE_WIDTH)
          * glGetTexLevelParameteriv(GL_TEXTURE_2D, i, GL_TEXTURE_HEIGHT) for i in range(level)]
print(f"level 0: {texels[0]} texels; all {level} levels: {sum(texels)} texels "
      f"(+{100 * (sum(texels) / texels[0] - 1):.1f} %)")

glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
''' + _FLOOR + '''
filters = [GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
           GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR]
for i, min_filter in enumerate(filters):
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter)
    glViewport((i % 3) * S, (1 - i // 3) * S, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50, 1, 0.3, 200)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.13, 1.0, 2.0, 0.3, -0.5, -6.0, 0, 1, 0)
    floor()

ctx.save("mipmap_levels.png")
''')

MIP_CHAIN = Figure(
    name="mipmap_chain",
    title="The mipmap chain gluBuild2DMipmaps makes",
    panels=("levels 0-8 of a 256 x 256 texture, each drawn at its own size",),
    pixelated=True,
    text="""
gluBuild2DMipmaps halves the image again and again, averaging 2x2 blocks of
texels, down to 1x1, and uploads every level.  Here each level is drawn on
its own by restricting the texture to it (`GL_TEXTURE_BASE_LEVEL` =
`GL_TEXTURE_MAX_LEVEL` = i), at one texel per pixel when the panel is 256
pixels high.  The last levels are single coloured texels: the image's
average colour.  A 2x2 average is not a perfect low-pass filter: from level 3
on the rings are finer than two texels, and some of them survive as false,
wider rings (aliasing) instead of fading to their average.

The program sums the bytes of every level as the GL reports them: 4/3 of
level 0.  That third more memory buys the filtering of the previous figures;
on GPUs, whose texture caches like nearby texels, mipmapped textures are also
faster to sample when minified.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, S)
glClearColor(0.1, 0.1, 0.1, 1)
glClear(GL_COLOR_BUFFER_BIT)
glMatrixMode(GL_PROJECTION)
glOrtho(0, 512, 0, 256, -1, 1)            # units: pixels of a 256-high panel
glMatrixMode(GL_MODELVIEW)

# A 256 x 256 picture: rings around an off-centre point, coloured by angle.
yy, xx = np.mgrid[0:256, 0:256] + 0.5
r = np.hypot(xx - 100, yy - 140)
a = np.arctan2(yy - 140, xx - 100)
rings = 0.5 + 0.5 * np.cos(r / 3.0)
image = np.stack([rings * (0.6 + 0.4 * np.cos(a)), rings * (0.6 + 0.4 * np.sin(a)),
                  0.3 + 0.5 * (1 - rings)], -1)
image = (255 * image).round().astype(np.uint8)

tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 256, 256, GL_RGB, GL_UNSIGNED_BYTE, image)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

total, x = 0, 0
for level in range(9):
    w = glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH)
    h = glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT)
    nbytes = w * h * 4                    # RGBA, 8 bits per component
    total += nbytes
    print(f"level {level}: {w:3d} x {h:3d}, {nbytes:6d} bytes")
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, level)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, level)
    side = max(w, 4)                      # draw the smallest levels 4 pixels wide
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(x, 0)
    glTexCoord2f(1, 0); glVertex2f(x + side, 0)
    glTexCoord2f(1, 1); glVertex2f(x + side, side)
    glTexCoord2f(0, 1); glVertex2f(x, side)
    glEnd()
    x += side + 4
print(f"all levels: {total} bytes = {total / (256 * 256 * 4):.4f} x level 0")

ctx.save("mipmap_chain.png")
''')

CHAPTER = Chapter(
    key="minification",
    title="Minification and the mipmap filters",
    intro="""
When the texture is shrunk on screen, a pixel covers many texels, and a
good answer is their average.  Reading them all per pixel is too slow, so
GL precomputes the averages: a *mipmap* is the texture plus copies at half,
quarter, ... size, and `GL_TEXTURE_MIN_FILTER` says whether and how to use
them.
""",
    figures=(MIN_FILTERS, MIP_LEVELS, MIP_CHAIN),
)
