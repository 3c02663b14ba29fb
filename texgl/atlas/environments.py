"""Chapter: texture environments with lighting."""

from ._figure import Chapter, Figure

_LIT_SPHERE = '''
def lit_sphere(i, row, columns, rows):
    """Panel (i, row) and a lit, textured gluSphere in it."""
    glViewport(i * S, (rows - 1 - row) * S, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 0, 5.5, 0, 0, 0, 0, 1, 0)
    glRotatef(-75, 1, 0, 0)
    glRotatef(-20, 0, 0, 1)
    gluSphere(quadric, 1.2, 48, 32)
'''

ENV_MODES = Figure(
    name="env_modes",
    title="REPLACE, MODULATE, DECAL, BLEND, ADD and COMBINE on a lit sphere",
    panels=("GL_REPLACE", "GL_MODULATE", "GL_DECAL", "GL_BLEND (env colour blue)", "GL_ADD",
            "GL_COMBINE: MODULATE, RGB_SCALE 2"),
    columns=3,
    text="""
Lighting computes a colour per vertex (here: an orange material, a white
light from the upper left, a white highlight), and it is interpolated over
each triangle: the fragment's colour Cf.  The texture environment then
combines Cf with the texture colour Ct (spec section 3.8.13).  The texture
is RGBA: coloured dots with alpha 1 on a pale background with alpha 0.  (The
alpha the modes compute is not shown: glColorMask keeps the framebuffer's
alpha at 1, so that the saved picture is opaque.)

* REPLACE: Ct.  The lighting is gone; the sphere looks flat.
* MODULATE: Cf Ct, the usual choice for lit textures: light and texture
  multiply.  Note that the highlight is tinted by the texture, too.
* DECAL: Cf (1 - At) + Ct At: the dots pasted over the lit material where
  alpha is 1, the bare lit material where it is 0.
* BLEND: Cf (1 - Ct) + Cc Ct, with the environment colour Cc: the texture
  chooses between the lit colour and Cc per component, a mode made for
  luminance textures.
* ADD: Cf + Ct, clamped to 1: everything brightens.
* COMBINE lets you write the formula yourself, from sources (TEXTURE,
  PRIMARY_COLOR, CONSTANT, PREVIOUS), operands and functions; here MODULATE
  scaled by 2, which lets a texture brighten as well as darken.  All the
  other modes are special cases of COMBINE, and texgl implements them so.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, 2 * S)
glClearColor(0.12, 0.12, 0.15, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)
glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE)   # keep the picture opaque

# RGBA texture, 16 x 8 cells of 8 x 8 texels: dots in four colours (alpha 1)
# on a pale background (alpha 0).
yy, xx = np.mgrid[0:64, 0:128] + 0.5
cell = (xx // 8 + yy // 8).astype(int) % 4
inside = np.hypot(xx % 8 - 4, yy % 8 - 4) < 2.8
dots = np.array([[40, 90, 230], [30, 170, 60], [240, 220, 40], [160, 40, 190]])
image = np.zeros((64, 128, 4), np.uint8)
image[..., :3] = 215
image[inside, :3] = dots[cell[inside]]
image[inside, 3] = 255

tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 128, 64, GL_RGBA, GL_UNSIGNED_BYTE, image)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glEnable(GL_TEXTURE_2D)

glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glLightfv(GL_LIGHT0, GL_POSITION, (-0.5, 0.6, 1.0, 0.0))
glLightfv(GL_LIGHT0, GL_AMBIENT, (0.25, 0.25, 0.25, 1.0))
glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.95, 0.55, 0.25, 1.0))
glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
glMaterialf(GL_FRONT, GL_SHININESS, 30)

quadric = gluNewQuadric()
gluQuadricTexture(quadric, GL_TRUE)
''' + _LIT_SPHERE + '''
glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.2, 0.4, 1.0, 1.0))
for i, mode in enumerate((GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD)):
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
    lit_sphere(i % 3, i // 3, 3, 2)

# COMBINE: RGB = texture * primary colour * 2, alpha = the texture's.
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE)
glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE)
glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE)
glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR)
glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR)
glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR)
glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0)
glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE)
glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE)
lit_sphere(2, 1, 3, 2)

ctx.save("env_modes.png")
''')

SEPARATE_SPECULAR = Figure(
    name="separate_specular",
    title="Highlights under a dark texture: GL_SEPARATE_SPECULAR_COLOR",
    panels=("GL_SINGLE_COLOR (default)", "GL_SEPARATE_SPECULAR_COLOR"),
    text="""
With MODULATE, the texture multiplies the *whole* lit colour, specular
highlight included, so a dark texture dims the highlight: shiny black
stripes look matt (left).  `glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
GL_SEPARATE_SPECULAR_COLOR)` (OpenGL 1.2) makes lighting deliver the specular
term as a second colour, which is added after texturing (the "colour sum",
spec section 3.9): the highlight is white on every stripe (right).
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, S)
glClearColor(0.12, 0.12, 0.15, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)

# Dark and light stripes along s.
stripes = np.zeros((1, 16, 3), np.uint8)
stripes[0, :] = (230, 200, 120)
stripes[0, ::4] = (25, 25, 30)
stripes[0, 1::4] = (25, 25, 30)
tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)

glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glLightfv(GL_LIGHT0, GL_POSITION, (-0.5, 0.6, 1.0, 0.0))
glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
glMaterialf(GL_FRONT, GL_SHININESS, 25)

quadric = gluNewQuadric()
gluQuadricTexture(quadric, GL_TRUE)
''' + _LIT_SPHERE + '''
for i, control in enumerate((GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR)):
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, control)
    lit_sphere(i, 0, 2, 1)

ctx.save("separate_specular.png")
''')

CHAPTER = Chapter(
    key="environments",
    title="Texture environments with lighting",
    intro="""
A texture does not simply paint a surface: the *texture environment* says
how its colour is combined with the colour the fragment already has, which
with lighting on is the lit colour.  The same lit, textured sphere under
each mode shows what each one is for.
""",
    figures=(ENV_MODES, SEPARATE_SPECULAR),
)
