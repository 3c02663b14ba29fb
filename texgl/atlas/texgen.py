"""Chapter: texture coordinate generation."""

from ._figure import Chapter, Figure

_ENVIRONMENT = '''
def environment(d):
    """Colour (0..1) seen in unit directions d (..., 3): sky, sun, checkered ground."""
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    sky = np.stack([0.35 + 0.3 * (1 - y), 0.55 + 0.25 * (1 - y), np.full_like(y, 0.95)], -1)
    sun = np.exp(-80 * np.sum((d - (-0.45, 0.6, 0.66)) ** 2, -1))[..., None]
    sky = np.clip(sky + 2 * sun, 0, 1)
    u = x / np.maximum(-y, 1e-3)              # the ground plane y = -1
    v = z / np.maximum(-y, 1e-3)
    check = ((np.floor(u) + np.floor(v)) % 2)[..., None]
    ground = np.where(check > 0, (0.85, 0.2, 0.15), (0.95, 0.9, 0.8))
    ground = ground * (0.4 + 0.6 * np.clip(-y * 3, 0, 1))[..., None]   # darker at the horizon
    return np.where((y < 0)[..., None], ground, sky)
'''

TEXGEN_LINEAR = Figure(
    name="texgen_linear",
    title="OBJECT_LINEAR and EYE_LINEAR stripes from a 1D texture",
    panels=("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_OBJECT_LINEAR, turned 40 degrees",
            "GL_EYE_LINEAR, turned 40 degrees"),
    columns=2,
    text="""
This is the classic "texgen" demonstration of the OpenGL Programming Guide.
A 1D texture of red and green stripes; s is generated per vertex as a
plane equation, s = p1 x + p2 y + p3 z + p4, here s = 1.5 y: the distance
from the plane y = 0, so the stripes run horizontally.

With `GL_OBJECT_LINEAR` the plane is in object coordinates: the stripes
are painted on the teapot and turn with it (left column).  With
`GL_EYE_LINEAR` the plane is in eye coordinates, fixed relative to the
viewer: the teapot turns *through* the stripes (right column).  The eye
plane is transformed by the inverse of the modelview matrix current when
glTexGen is called, here the identity.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *
from texgl.GLUT import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, 2 * S)
glClearColor(0.12, 0.12, 0.15, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)

# 1D texture: 32 texels, 4 red then 28 green; NEAREST, repeated along s.
stripes = np.zeros((32, 3), np.uint8)
stripes[:4] = (255, 40, 30)
stripes[4:] = (40, 190, 70)
tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_1D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes)
glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT)
glEnable(GL_TEXTURE_1D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)

glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glLightfv(GL_LIGHT0, GL_POSITION, (-0.4, 0.7, 1.0, 0.0))
glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (1, 1, 1, 1))
glEnable(GL_NORMALIZE)

plane = (0.0, 1.5, 0.0, 0.0)              # s = 1.5 y
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()                          # the eye plane is taken under this matrix
glTexGenfv(GL_S, GL_OBJECT_PLANE, plane)
glTexGenfv(GL_S, GL_EYE_PLANE, plane)
glEnable(GL_TEXTURE_GEN_S)

for row, angle in enumerate((0, 40)):
    for col, mode in enumerate((GL_OBJECT_LINEAR, GL_EYE_LINEAR)):
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode)
        glViewport(col * S, (1 - row) * S, S, S)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(30, 1, 1, 20)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glTranslatef(0, 0, -7)
        glRotatef(15, 1, 0, 0)
        glRotatef(-30 + angle, 0, 0, 1)   # turn the teapot about the view axis
        glRotatef(20, 0, 1, 0)
        glFrontFace(GL_CW)                # the teapot's patches wind clockwise
        glutSolidTeapot(1.0)
        glFrontFace(GL_CCW)

ctx.save("texgen_linear.png")
''')

SPHERE_MAP = Figure(
    name="sphere_map",
    title="GL_SPHERE_MAP: a chrome teapot from one picture",
    panels=("the sphere map image", "SPHERE_MAP on a teapot", "SPHERE_MAP on a torus"),
    text="""
A sphere map is the picture of a mirror ball seen from far away: the whole
environment squeezed into a disc, the direction straight behind the viewer
on its rim.  `GL_SPHERE_MAP` texgen reflects the eye vector off each
vertex normal, r = u - 2 (n . u) n, and turns r into the (s, t) where a
mirror ball shows that direction (spec section 2.11.4).  MODULATE with a
white lit material adds a little shading.

The sphere map image (left) is computed with `texgl.envmap` from a sky,
a sun and a checkered ground given as a function of direction.  A sphere
map belongs to one viewing direction: the reflection does not change when
the camera moves, and the rim, where many directions share few texels, is
blurred and distorted.  Cube maps (next figure) have neither limitation.
""",
    code='''
import numpy as np
import texgl
from texgl import envmap
from texgl.GL import *
from texgl.GLU import *
from texgl.GLUT import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, S)
glClearColor(0.12, 0.12, 0.15, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)
''' + _ENVIRONMENT + '''
cube = environment(envmap.directions("cube", 128))           # (6, 128, 128, 3)
sphere = envmap.cube_to_sphere(cube, 256)                     # (256, 256, 3)
sphere = (255 * sphere).round().astype(np.uint8)

tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 256, 256, GL_RGB, GL_UNSIGNED_BYTE, sphere)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glEnable(GL_TEXTURE_2D)

# Left: the image itself.
glViewport(0, 0, S, S)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
glBegin(GL_QUADS)
glTexCoord2f(0, 0); glVertex2f(-0.95, -0.95)
glTexCoord2f(1, 0); glVertex2f(0.95, -0.95)
glTexCoord2f(1, 1); glVertex2f(0.95, 0.95)
glTexCoord2f(0, 1); glVertex2f(-0.95, 0.95)
glEnd()

glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
glEnable(GL_TEXTURE_GEN_S)
glEnable(GL_TEXTURE_GEN_T)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glLightfv(GL_LIGHT0, GL_POSITION, (-0.4, 0.7, 1.0, 0.0))
glLightfv(GL_LIGHT0, GL_AMBIENT, (0.5, 0.5, 0.5, 1.0))
glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.9, 0.9, 0.9, 1))
glEnable(GL_NORMALIZE)

for i in (1, 2):
    glViewport(i * S, 0, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -6)
    glRotatef(20, 1, 0, 0)
    glRotatef(-30, 0, 1, 0)
    if i == 1:
        glFrontFace(GL_CW)                # the teapot's patches wind clockwise
        glutSolidTeapot(1.2)
        glFrontFace(GL_CCW)
    else:
        glRotatef(-60, 1, 0, 0)
        glutSolidTorus(0.45, 1.1, 32, 64)

ctx.save("sphere_map.png")
''')

CUBE_TEXGEN = Figure(
    name="normal_reflection_map",
    title="GL_NORMAL_MAP and GL_REFLECTION_MAP with a cube map",
    panels=("the cube map, unfolded", "GL_NORMAL_MAP", "GL_REFLECTION_MAP"),
    text="""
Cube maps are looked up with a direction (s, t, r), and two texgen modes
make one per vertex: `GL_NORMAL_MAP` gives the eye-space normal n and
`GL_REFLECTION_MAP` the reflected eye vector r = u - 2 (n . u) n.  The six
faces are computed with `texgl.envmap` from the same environment as the
sphere map.  The left panel unfolds the cube as seen from its centre (-X,
-Z, +X, +Z in a row, +Y above, -Y below), drawn by giving every vertex of a
grid its viewing direction as (s, t, r): the face a direction falls on is
chosen by the GL, by its largest component (spec section 3.8.6).

NORMAL_MAP shows the environment in the direction the surface faces: a
diffuse "irradiance" look, here without blurring.  REFLECTION_MAP is a
mirror.  Both are in eye coordinates; with a moving camera the texture
matrix turns them back into the world (see the dynamic cube map below).
""",
    code='''
import numpy as np
import texgl
from texgl import envmap
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, S)
glClearColor(0.12, 0.12, 0.15, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)
''' + _ENVIRONMENT + '''
faces = environment(envmap.directions("cube", 64))            # +X, -X, +Y, -Y, +Z, -Z
faces = (255 * faces).round().astype(np.uint8)
tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_CUBE_MAP, tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
for f in range(6):
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 64, 64, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, faces[f])
for wrap in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R):
    glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE)
glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glEnable(GL_TEXTURE_CUBE_MAP)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

# Left: the cube unfolded as seen from inside.  Each cell is a camera
# (forward, up); a point (a, b) of the cell looks along forward + a right + b up,
# and that direction is the texture coordinate (s, t, r): the GL picks the face.
glViewport(0, 0, S, S)
glMatrixMode(GL_PROJECTION)
glOrtho(-0.1, 4.1, -1.05, 3.05, -1, 1)
glMatrixMode(GL_MODELVIEW)
cells = {(0, 1): ((-1, 0, 0), (0, 1, 0)), (1, 1): ((0, 0, -1), (0, 1, 0)),
         (2, 1): ((1, 0, 0), (0, 1, 0)), (3, 1): ((0, 0, 1), (0, 1, 0)),
         (1, 2): ((0, 1, 0), (0, 0, 1)), (1, 0): ((0, -1, 0), (0, 0, -1))}
steps = np.linspace(-1.0, 1.0, 9)
for (cx, cy), (forward, up) in cells.items():
    forward, up = np.array(forward, float), np.array(up, float)
    right = np.cross(forward, up)
    glBegin(GL_QUADS)
    for j in range(8):
        for i in range(8):
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                a, b = steps[i + di], steps[j + dj]
                glTexCoord3fv(forward + a * right + b * up)
                glVertex2f(cx + (a + 1) / 2, cy + (b + 1) / 2)
    glEnd()

for i, mode in ((1, GL_NORMAL_MAP), (2, GL_REFLECTION_MAP)):
    for coord, cap in ((GL_S, GL_TEXTURE_GEN_S), (GL_T, GL_TEXTURE_GEN_T),
                       (GL_R, GL_TEXTURE_GEN_R)):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode)
        glEnable(cap)
    glViewport(i * S, 0, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -5)
    glRotatef(-70, 1, 0, 0)
    quadric = gluNewQuadric()
    gluSphere(quadric, 1.2, 48, 32)

ctx.save("normal_reflection_map.png")
''')

SHADOW_MAP = Figure(
    name="shadow_map",
    title="Shadow mapping: projective texturing of the light's depth",
    panels=("the light's view: its depth map", "the scene: lit where the depth test passes"),
    columns=2,
    text="""
A shadow map (Williams, 1978; GL 1.4's ARB_depth_texture and ARB_shadow) is
rendered in two passes.  First the scene is drawn from the light, and its
depth buffer is copied into a `GL_DEPTH_COMPONENT` texture with
`glCopyTexImage2D`.  A little polygon offset pushes that depth back, so that
surfaces do not shadow themselves ("acne").  Left: that depth map, shown as
a luminance texture.

Then the scene is drawn from the eye.  `GL_EYE_LINEAR` texgen on s, t, r
and q, with the eye planes given under the camera's view, generates each
vertex's world position.  The texture matrix takes it into the light's clip
space and then into [0, 1]: bias x light projection x light view.  With
`GL_TEXTURE_COMPARE_MODE` set to `GL_COMPARE_R_TO_TEXTURE`, each fragment
compares its own depth from the light, r/q, with the stored depth.  The
texel is 1 where r/q <= D (lit) and 0 where something nearer the light
covers it.  The scene is drawn twice: an ambient pass, then the light's
diffuse and specular pass added with `glBlendFunc(GL_ONE, GL_ONE)` and
`GL_EQUAL` depth, modulated by the comparison.  Right: the result.
""",
    code="""
import texgl
from texgl.GL import *
from texgl.GLU import *
from texgl.GLUT import *

S = 256                                   # panel size in pixels
M = 256                                   # the shadow map's size
LIGHT = (3.0, 6.0, 2.5)
ctx = texgl.Context(2 * S, S)

def light_view():
    gluPerspective(55.0, 1.0, 3.0, 14.0)
    gluLookAt(*LIGHT, 0, 0, 0, 0, 1, 0)

def scene():
    q = gluNewQuadric()
    glColor3f(0.85, 0.85, 0.75)
    glNormal3f(0, 1, 0)
    glBegin(GL_QUADS)                     # the ground
    for x, z in ((-4, -4), (-4, 4), (4, 4), (4, -4)):
        glVertex3f(x, 0, z)
    glEnd()
    glColor3f(0.9, 0.35, 0.2)
    glPushMatrix()
    glTranslatef(-0.6, 0.95, 0.0)
    glFrontFace(GL_CW)                    # the teapot's patches wind clockwise
    glutSolidTeapot(1.0)
    glFrontFace(GL_CCW)
    glPopMatrix()
    glColor3f(0.25, 0.5, 0.9)
    glPushMatrix()
    glTranslatef(1.8, 0.7, 1.4)
    gluSphere(q, 0.7, 32, 24)
    glPopMatrix()

glEnable(GL_DEPTH_TEST)
glEnable(GL_COLOR_MATERIAL)
glEnable(GL_NORMALIZE)

# Pass 1: depth from the light, copied into a depth texture.
glViewport(0, 0, M, M)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
gluPerspective(55.0, 1.0, 3.0, 14.0)
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
gluLookAt(*LIGHT, 0, 0, 0, 0, 1, 0)
glEnable(GL_POLYGON_OFFSET_FILL)
glPolygonOffset(2.0, 4.0)
scene()
glDisable(GL_POLYGON_OFFSET_FILL)
shadow = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, shadow)
glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, M, M, 0)
for pname in (GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER):
    glTexParameteri(GL_TEXTURE_2D, pname, GL_LINEAR)
for pname in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T):
    glTexParameteri(GL_TEXTURE_2D, pname, GL_CLAMP_TO_EDGE)

# Left panel: the depth map itself, as a luminance texture.
glClearColor(0.1, 0.1, 0.14, 1)
glViewport(0, 0, 2 * S, S)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glViewport(0, 0, S, S)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
glEnable(GL_TEXTURE_2D)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
glBegin(GL_QUADS)
for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
    glTexCoord2f(s, t)
    glVertex2f(2 * s - 1, 2 * t - 1)
glEnd()

# Right panel: the scene from the eye.
glViewport(S, 0, S, S)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
gluPerspective(40.0, 1.0, 1.0, 30.0)
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
gluLookAt(0.5, 5.0, 9.0, 0, 0.6, 0, 0, 1, 0)
glLightfv(GL_LIGHT0, GL_POSITION, (*LIGHT, 1.0))
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
# Eye planes given under the camera's view: s, t, r, q are world coordinates.
for coord, cap, plane in ((GL_S, GL_TEXTURE_GEN_S, (1, 0, 0, 0)), (GL_T, GL_TEXTURE_GEN_T, (0, 1, 0, 0)),
                          (GL_R, GL_TEXTURE_GEN_R, (0, 0, 1, 0)), (GL_Q, GL_TEXTURE_GEN_Q, (0, 0, 0, 1))):
    glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
    glTexGenfv(coord, GL_EYE_PLANE, plane)
    glEnable(cap)
glMatrixMode(GL_TEXTURE)                  # world -> the light's [0, 1] depth-map space
glLoadIdentity()
glTranslatef(0.5, 0.5, 0.5)
glScalef(0.5, 0.5, 0.5)
light_view()
glMatrixMode(GL_MODELVIEW)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)

# The ambient pass, unshadowed ...
glDisable(GL_TEXTURE_2D)
glLightfv(GL_LIGHT0, GL_DIFFUSE, (0, 0, 0, 1))
glLightfv(GL_LIGHT0, GL_SPECULAR, (0, 0, 0, 1))
glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.3, 0.3, 0.35, 1))
scene()
# ... then the light's own contribution, where the comparison says lit.
glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.9, 0.9, 0.85, 1))
glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
glEnable(GL_TEXTURE_2D)
glEnable(GL_BLEND)
glBlendFunc(GL_ONE, GL_ONE)
glDepthFunc(GL_EQUAL)
scene()

ctx.save("shadow_map.png")
""")


POINT_SPRITES = Figure(
    name="point_sprites",
    title="Point sprites: texture coordinates generated across each point",
    panels=("GL_POINTS: squares, sized by distance", "GL_POINT_SPRITE + GL_COORD_REPLACE",
            "(s, t) across a sprite: origin UPPER_LEFT, LOWER_LEFT"),
    text="""
A particle system draws thousands of small glowing things, and a point is
the cheapest primitive there is: one vertex.  Plain `GL_POINTS` are
squares of one colour (left: 400 particles of a fountain at one moment,
coloured by age).  `glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION,
(a, b, c))` (GL 1.4) divides the point size by sqrt(a + b d + c d^2), d
the eye distance, so near particles are drawn larger; with (0, 0, 1) the
size falls off as 1/d, as perspective would shrink a real object.

`glEnable(GL_POINT_SPRITE)` (ARB_point_sprite, GL 2.0) with
`glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE)` on a texture unit
replaces that unit's (s, t) by coordinates running from 0 to 1 across the
square, so each point shows the whole texture.  Middle: the same particles
with a soft round glow texture, MODULATEd by their colour and added to the
frame with `glBlendFunc(GL_SRC_ALPHA, GL_ONE)`.

Right: which corner is (0, 0).  The texture is red along s and green along
t, with a white square at s, t < 1/4.  The default
`GL_POINT_SPRITE_COORD_ORIGIN` is `GL_UPPER_LEFT` (t = 0 at the top of the
point, as in Direct3D); `glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN,
GL_LOWER_LEFT)` puts t = 0 at the bottom, like the window's y (right
sprite).
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, S)
glClearColor(0.02, 0.02, 0.06, 1)
glClear(GL_COLOR_BUFFER_BIT)

# The fountain at one moment: 400 particles launched from the origin, each
# `age` seconds ago, falling under gravity; colour from white-hot to red.
rng = np.random.default_rng(3)
n = 400
age = rng.uniform(0.0, 1.7, n)
velocity = np.stack([rng.normal(0, 0.6, n), rng.uniform(3.0, 3.6, n),
                     rng.normal(0, 0.6, n)], -1)
position = velocity * age[:, None] - [0.0, 2.45, 0.0] * (age ** 2)[:, None]
heat = 1 - age / 1.7
colour = np.stack([np.ones(n), 0.25 + 0.7 * heat, 0.1 + 0.8 * heat ** 2,
                   np.full(n, 0.8)], -1)

# A soft round glow (white, alpha a Gaussian of the distance from the centre).
c = (np.arange(32) + 0.5) / 32 - 0.5
glow = np.exp(-(c[:, None] ** 2 + c[None, :] ** 2) / 0.05)
glow_rgba = np.dstack([np.ones((32, 32, 3)), glow])
glow_rgba = (255 * glow_rgba).round().astype(np.uint8)
# An (s, t) texture: red along s, green along t, white where s, t < 1/4.
st = (np.arange(16) + 0.5) / 16
st_rgb = np.dstack([np.tile(st, (16, 1)), np.tile(st[:, None], (1, 16)), np.zeros((16, 16))])
st_rgb[:4, :4] = 1.0
st_rgb = (255 * st_rgb).round().astype(np.uint8)

glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glow_tex, st_tex = glGenTextures(2)
for tex, image, fmt in ((glow_tex, glow_rgba, GL_RGBA), (st_tex, st_rgb, GL_RGB)):
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2D(GL_TEXTURE_2D, 0, fmt, image.shape[1], image.shape[0], 0, fmt,
                 GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)

def fountain(panel):
    glViewport(panel * S, 0, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 1.0, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.5, 6.0, 0.0, 0.3, 0.0, 0.0, 1.0, 0.0)
    glPointSize(0.4 * S)                  # the size at eye distance 1
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.0, 1.0))
    glBegin(GL_POINTS)
    for p, rgba in zip(position, colour):
        glColor4f(*rgba)
        glVertex3f(*p)
    glEnd()
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.0))

fountain(0)                               # left: plain square points

glEnable(GL_BLEND)                        # middle: glowing sprites, added up
glBlendFunc(GL_SRC_ALPHA, GL_ONE)
glEnable(GL_TEXTURE_2D)
glBindTexture(GL_TEXTURE_2D, glow_tex)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
glEnable(GL_POINT_SPRITE)
glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE)
fountain(1)
glDisable(GL_BLEND)

# Right: two large sprites showing their (s, t), the origin at the top, then the bottom.
glViewport(2 * S, 0, S, S)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
gluOrtho2D(0, 1, 0, 1)
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
glBindTexture(GL_TEXTURE_2D, st_tex)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
glPointSize(0.42 * S)
for x, origin in ((0.27, GL_UPPER_LEFT), (0.73, GL_LOWER_LEFT)):
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, origin)
    glBegin(GL_POINTS)
    glVertex2f(x, 0.5)
    glEnd()

ctx.save("point_sprites.png")
''')

CHAPTER = Chapter(
    key="texgen",
    title="Texture coordinate generation",
    intro="""
Instead of giving texture coordinates with every vertex, the GL can compute
them from the vertex position or normal (glTexGen, spec section 2.11.4).
Planes give stripes and projections; the sphere, normal and reflection maps
give environment mapping; projected from a light, planes give shadow maps.
""",
    figures=(TEXGEN_LINEAR, SPHERE_MAP, CUBE_TEXGEN, SHADOW_MAP, POINT_SPRITES),
)
