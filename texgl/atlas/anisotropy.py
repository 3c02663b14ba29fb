"""Chapter: anisotropic filtering."""

from ._figure import Chapter, Figure

ANISOTROPY = Figure(
    name="anisotropy",
    title="Trilinear against anisotropic filtering, and a 4x zoom of the distance",
    panels=("trilinear (max anisotropy 1)", "max anisotropy 4", "max anisotropy 16",
            "4x zoom of the box above", "4x zoom", "4x zoom"),
    columns=3,
    text="""
Far away on a floor, a pixel's footprint on the texture is a long thin
ellipse: a few texels across, many texels deep.  Trilinear filtering picks
the mipmap level from the *long* axis, so it averages over the short axis as
well: the distance turns grey and blurred (left).  Anisotropic filtering
(`GL_EXT_texture_filter_anisotropic`) picks the level from the short axis
and takes several samples along the long one; texgl does it as softpipe
does, with an elliptical weighted average (EWA).  `GL_TEXTURE_MAX_ANISOTROPY_EXT`
caps the ratio of the ellipse's axes that is honoured: 4 already keeps the
checks visible much further (middle), 16 further still (right).

The bottom row enlarges the boxed part of each floor four times with
glReadPixels and glPixelZoom + glDrawPixels, so the difference does not
depend on your screen.  Anisotropic filtering costs more texel reads per
pixel where the footprint is long, and nothing where it is round.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
GL_TEXTURE_MAX_ANISOTROPY_EXT = 0x84FE    # EXT_texture_filter_anisotropic
GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT = 0x84FF
ctx = texgl.Context(3 * S, 2 * S)
glClearColor(0.55, 0.7, 0.9, 1)
glClear(GL_COLOR_BUFFER_BIT)
print("largest max anisotropy:", glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT))

# 64 x 64 checker with 8-texel squares and a thin red line every 32 texels.
yy, xx = np.mgrid[0:64, 0:64]
image = np.where(((xx // 8 + yy // 8) % 2)[..., None] == 0, [250, 245, 235], [30, 60, 150])
image[(xx % 32 == 0) | (yy % 32 == 0)] = (220, 40, 30)
image = image.astype(np.uint8)
tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, image)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

box = (S * 3 // 8, S * 7 // 16, S // 4, S // 4)  # zoomed region: x, y, w, h in a panel
for i, anisotropy in enumerate((1.0, 4.0, 16.0)):
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy)
    x0, y0 = i * S, S                     # the top row
    glViewport(x0, y0, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50, 1, 0.3, 200)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.13, 1.0, 2.0, 0.3, -0.5, -6.0, 0, 1, 0)
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)                     # the floor, one texture repeat per unit
    glTexCoord2f(-80, 0); glVertex3f(-80, 0, 2)
    glTexCoord2f(80, 0); glVertex3f(80, 0, 2)
    glTexCoord2f(80, 160); glVertex3f(80, 0, -158)
    glTexCoord2f(-80, 160); glVertex3f(-80, 0, -158)
    glEnd()
    glDisable(GL_TEXTURE_2D)

    # Read the box back and draw it 4x enlarged into the panel below.
    bx, by, bw, bh = box
    glPixelStorei(GL_PACK_ALIGNMENT, 1)
    pixels = glReadPixels(x0 + bx, y0 + by, bw, bh, GL_RGB, GL_UNSIGNED_BYTE)
    glViewport(0, 0, 3 * S, 2 * S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 3 * S, 0, 2 * S, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRasterPos2f(x0, 0)
    glPixelZoom(4, 4)
    glDrawPixels(bw, bh, GL_RGB, GL_UNSIGNED_BYTE, pixels)
    glColor3f(1, 1, 0)                    # outline the box in the top panel
    glBegin(GL_LINE_LOOP)
    for x, y in ((bx, by), (bx + bw, by), (bx + bw, by + bh), (bx, by + bh)):
        glVertex2f(x0 + x + 0.5, y0 + y + 0.5)
    glEnd()

ctx.save("anisotropy.png")
''')

CHAPTER = Chapter(
    key="anisotropy",
    title="Anisotropic filtering",
    intro="""
Mipmapping assumes a pixel covers a square patch of texture.  At grazing
angles it covers a long, thin one, and the square assumption blurs the
distance.  Anisotropic filtering samples along the long side instead.
""",
    figures=(ANISOTROPY,),
)
