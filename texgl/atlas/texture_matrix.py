"""Chapter: texture coordinates beyond [0, 1] and the texture matrix."""

from ._figure import Chapter, Figure

WRAP_MODES = Figure(
    name="wrap_modes",
    title="Wrap modes: texture coordinates from -1 to 2",
    panels=("GL_REPEAT", "GL_MIRRORED_REPEAT", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER",
            "GL_CLAMP", "s CLAMP_TO_EDGE, t REPEAT"),
    columns=3,
    pixelated=True,
    text="""
Each quad has texture coordinates from -1 to 2 in s and t, so the 4x4
texture (outlined square: the [0, 1] range) would fit three times across.
The wrap mode decides what lies outside [0, 1]; the filter is LINEAR, which
makes the edge behaviour visible.

* REPEAT uses the fractional part: tiles.  MIRRORED_REPEAT flips every other
  tile, so there are no seams.
* CLAMP_TO_EDGE stretches the edge texels outwards.
* CLAMP_TO_BORDER returns the border colour (orange here) outside.
* CLAMP (the GL 1.0 mode) clamps the coordinate to [0, 1] but still lets
  LINEAR mix in the border colour, so the edge texels are half orange at the
  very edge of the texture.  This is rarely what you want: prefer
  CLAMP_TO_EDGE.
* s and t wrap independently.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, 2 * S)
glClearColor(0.1, 0.1, 0.1, 1)
glClear(GL_COLOR_BUFFER_BIT)

palette = np.array([[230, 25, 75], [60, 180, 75], [255, 225, 25], [0, 130, 200],
                    [245, 130, 48], [145, 30, 180], [70, 240, 240], [240, 50, 230],
                    [210, 245, 60], [250, 190, 190], [0, 128, 128], [230, 190, 255],
                    [170, 110, 40], [255, 250, 200], [128, 0, 0], [250, 250, 250]], np.uint8)
image = palette.reshape(4, 4, 3)          # 16 different texels

tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (1.0, 0.55, 0.1, 1.0))
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

modes = [(GL_REPEAT, GL_REPEAT), (GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT),
         (GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE), (GL_CLAMP_TO_BORDER, GL_CLAMP_TO_BORDER),
         (GL_CLAMP, GL_CLAMP), (GL_CLAMP_TO_EDGE, GL_REPEAT)]
glMatrixMode(GL_PROJECTION)
glOrtho(-1.08, 2.12, -1.08, 2.12, -1, 1)  # one unit of x, y = one unit of s, t
glMatrixMode(GL_MODELVIEW)
for i, (wrap_s, wrap_t) in enumerate(modes):
    glViewport((i % 3) * S, (1 - i // 3) * S, S, S)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap_s)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap_t)
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)
    for s, t in ((-1, -1), (2, -1), (2, 2), (-1, 2)):
        glTexCoord2f(s, t)
        glVertex2f(s, t)
    glEnd()
    glDisable(GL_TEXTURE_2D)
    glColor3f(0, 0, 0)                    # outline of the [0, 1] square
    glBegin(GL_LINE_LOOP)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        glVertex2f(x, y)
    glEnd()

ctx.save("wrap_modes.png")
''')

TEXTURE_MATRIX = Figure(
    name="texture_matrix",
    title="The texture matrix",
    panels=("identity", "glScalef(3, 3, 1)", "glRotatef(30) about (1/2, 1/2)",
            "projective: q = 1 + 2t"),
    columns=4,
    text="""
Texture coordinates go through their own matrix, `GL_TEXTURE`, before the
lookup (after texture coordinate generation, if that is on).  All four
quads are drawn with the same glTexCoord calls, (0, 0) to (1, 1); only the
texture matrix differs.

Scaling the coordinates by 3 shows the texture three times across (it
repeats).  To rotate about the texture's centre, translate the centre to the
origin, rotate, translate back: the matrix calls read right to left, as for
the modelview.  The transformed coordinates *rotate the other way* from the
picture, because the matrix moves the coordinates, not the texture.  The
last matrix writes a fourth coordinate q = 1 + 2t (and s' = s + t, t' = 3t);
the GL divides by q per pixel, so the top of the quad shows the middle third
of the texture's top row, three times enlarged, and the texture looks tilted
in perspective although the quad is flat: this division is the trick behind
projective texturing (slide projectors, shadow maps).
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(4 * S, S)
glClearColor(0.1, 0.1, 0.1, 1)
glClear(GL_COLOR_BUFFER_BIT)

# A 32 x 32 checkerboard with a red letter F, so that orientation shows.
yy, xx = np.mgrid[0:32, 0:32]
image = np.where(((xx // 4 + yy // 4) % 2)[..., None] == 0, [235, 235, 225], [70, 90, 140])
letter_f = ((xx >= 10) & (xx < 14) & (yy >= 6) & (yy < 26)) | \\
           ((xx >= 10) & (xx < 24) & (yy >= 22) & (yy < 26)) | \\
           ((xx >= 10) & (xx < 20) & (yy >= 14) & (yy < 18))
image[letter_f] = (210, 30, 30)
image = image.astype(np.uint8)

tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

def identity():
    pass

def scale():
    glScalef(3, 3, 1)

def rotate_about_centre():
    glTranslatef(0.5, 0.5, 0)
    glRotatef(30, 0, 0, 1)
    glTranslatef(-0.5, -0.5, 0)

def projective():
    # s' = s + t, t' = 3 t, q' = 1 + 2 t; each row below is a *column* of
    # the GL matrix (glLoadMatrixf reads column-major).
    glLoadMatrixf(np.array([[1, 0, 0, 0],
                            [1, 3, 0, 2],
                            [0, 0, 1, 0],
                            [0, 0, 0, 1]], np.float32))

for i, matrix in enumerate((identity, scale, rotate_about_centre, projective)):
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    matrix()
    glMatrixMode(GL_MODELVIEW)
    glViewport(i * S, 0, S, S)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-0.9, -0.9)
    glTexCoord2f(1, 0); glVertex2f(0.9, -0.9)
    glTexCoord2f(1, 1); glVertex2f(0.9, 0.9)
    glTexCoord2f(0, 1); glVertex2f(-0.9, 0.9)
    glEnd()

ctx.save("texture_matrix.png")
''')

CHAPTER = Chapter(
    key="texture_matrix",
    title="Texture coordinates and the texture matrix",
    intro="""
Texture coordinates are not limited to [0, 1]: the wrap modes say what lies
beyond, and the texture matrix transforms the coordinates before they are
used, as the modelview matrix transforms vertices.
""",
    figures=(WRAP_MODES, TEXTURE_MATRIX),
)
