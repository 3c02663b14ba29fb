"""Chapter: environment maps."""

from ._figure import Chapter, Figure

_WORLD = '''
def box(center, half, colour):
    """An axis-aligned box in a flat colour."""
    glColor3f(*colour)
    glBegin(GL_QUADS)
    for axis in range(3):
        for sign in (-1, 1):
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0, 0, 0]
                p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = sign, a, b
                glVertex3f(*(c + h * q for c, h, q in zip(center, half, p)))
    glEnd()

def world():
    """The room around the mirror: checkered floor, shaded walls, four boxes."""
    glBindTexture(GL_TEXTURE_2D, floor_tex)
    glEnable(GL_TEXTURE_2D)
    glColor3f(1, 1, 1)
    glBegin(GL_QUADS)
    for s, t, x, z in ((0, 0, -6, 6), (6, 0, 6, 6), (6, 6, 6, -6), (0, 6, -6, -6)):
        glTexCoord2f(s, t)
        glVertex3f(x, -1.6, z)
    glEnd()
    glDisable(GL_TEXTURE_2D)
    corners = ((-6, -6), (6, -6), (6, 6), (-6, 6))
    glBegin(GL_QUADS)
    for k in range(4):                    # walls: light at the floor, dark blue above
        (x0, z0), (x1, z1) = corners[k], corners[(k + 1) % 4]
        glColor3f(0.55 + 0.12 * k, 0.7, 1.0 - 0.12 * k)
        glVertex3f(x0, -1.6, z0)
        glVertex3f(x1, -1.6, z1)
        glColor3f(0.1, 0.15 + 0.05 * k, 0.5)
        glVertex3f(x1, 6, z1)
        glVertex3f(x0, 6, z0)
    glColor3f(0.1, 0.12, 0.45)            # the ceiling
    for x, z in corners:
        glVertex3f(x, 6, z)
    glEnd()
    box((2.6, -0.6, 0.3), (0.5, 1.0, 0.6), (0.95, 0.3, 0.2))
    box((-2.4, -0.9, -0.6), (0.6, 0.7, 0.5), (0.2, 0.85, 0.3))
    box((0.4, -0.5, -2.7), (0.7, 1.1, 0.4), (0.95, 0.85, 0.2))
    box((-0.3, -1.0, 2.5), (0.5, 0.6, 0.5), (0.8, 0.3, 0.9))

# The floor's texture: an 8 x 8 checker.
checks = np.where((np.indices((8, 8)).sum(0) % 2)[..., None], [60, 60, 70], [255, 255, 255])
floor_tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, floor_tex)
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checks.astype(np.uint8))
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)

# Six 90-degree cameras at the mirror's centre, one per cube face (spec 3.8.6):
# (look direction, up) chosen so that window x and y run along the face's s and t.
FACE_CAMERAS = (((1, 0, 0), (0, -1, 0)), ((-1, 0, 0), (0, -1, 0)),
                ((0, 1, 0), (0, 0, 1)), ((0, -1, 0), (0, 0, -1)),
                ((0, 0, 1), (0, -1, 0)), ((0, 0, -1), (0, -1, 0)))
FACE = S // 2                             # cube face size in texels

cube_tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_CUBE_MAP, cube_tex)
for parameter, value in ((GL_TEXTURE_MIN_FILTER, GL_LINEAR), (GL_TEXTURE_MAG_FILTER, GL_LINEAR),
                         (GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE), (GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE),
                         (GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE)):
    glTexParameteri(GL_TEXTURE_CUBE_MAP, parameter, value)
glViewport(0, 0, FACE, FACE)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
gluPerspective(90, 1, 0.1, 40)
glMatrixMode(GL_MODELVIEW)
for f, (look, up) in enumerate(FACE_CAMERAS):
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0, 0, 0, *look, *up)
    world()
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_tex)
    glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 0, 0, FACE, FACE, 0)
'''

_CROSS = '''
def unfolded_cube(x0, y0, size):
    """The bound cube map unfolded as seen from its centre: -X, -Z, +X, +Z in a row,
    +Y above -Z, -Y below.  Each grid vertex gets its viewing direction as (s, t, r)."""
    glViewport(x0, y0, size, size)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-0.1, 4.1, -1.05, 3.05, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    cells = {(0, 1): ((-1, 0, 0), (0, 1, 0)), (1, 1): ((0, 0, -1), (0, 1, 0)),
             (2, 1): ((1, 0, 0), (0, 1, 0)), (3, 1): ((0, 0, 1), (0, 1, 0)),
             (1, 2): ((0, 1, 0), (0, 0, 1)), (1, 0): ((0, -1, 0), (0, 0, -1))}
    steps = np.linspace(-1.0, 1.0, 9)
    glEnable(GL_TEXTURE_CUBE_MAP)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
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
    glDisable(GL_TEXTURE_CUBE_MAP)
'''

_REFLECTION_TEXGEN = '''
def reflection_texgen(on):
    for coord, cap in ((GL_S, GL_TEXTURE_GEN_S), (GL_T, GL_TEXTURE_GEN_T),
                       (GL_R, GL_TEXTURE_GEN_R)):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
        (glEnable if on else glDisable)(cap)
'''

DYNAMIC = Figure(
    name="dynamic_cube_map",
    title="A cube map from six rendered views",
    panels=("the six faces as rendered, unfolded", "a mirror sphere in the room"),
    text="""
A mirror reflects its surroundings.  The program renders the room six times
from the mirror's centre, with a 90-degree square frustum looking along
+X, -X, +Y, -Y, +Z and -Z, and copies each view into one face of a cube map
with glCopyTexImage2D (left: the faces unfolded).  Each camera is turned so
that window x and y run along the face's s and t as spec section 3.8.6
defines them (the `FACE_CAMERAS` table); a wrong up vector shows as
mirrored or rotated faces.  Rendered every frame, this is a *dynamic* cube
map.

Then the room is drawn from an ordinary camera, and the sphere with
`GL_REFLECTION_MAP` texgen (right).  The reflection vectors come out in eye
coordinates while the cube map was rendered in world coordinates, so the
texture matrix holds the inverse of the camera's rotation, read back from
the modelview matrix: its transpose.  The sphere does not appear in its own
cube map (it was not drawn into it), which is the usual compromise.
""",
    code='''
import numpy as np
import texgl
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(2 * S, S)
glClearColor(0.05, 0.05, 0.08, 1)
glEnable(GL_DEPTH_TEST)
''' + _WORLD + _CROSS + _REFLECTION_TEXGEN + '''
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
unfolded_cube(0, 0, S)

# The room from a camera, then the mirror sphere at the origin.
glViewport(S, 0, S, S)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
gluPerspective(55, 1, 0.3, 40)
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
gluLookAt(2.1, 1.5, 4.3, 0, -0.2, 0, 0, 1, 0)
world()

view = np.array(glGetFloatv(GL_MODELVIEW_MATRIX), np.float32).reshape(4, 4)
view[3, :3] = 0                           # keep the rotation only
glMatrixMode(GL_TEXTURE)
glLoadMatrixf(view.T)                     # the transpose: the inverse rotation
glMatrixMode(GL_MODELVIEW)
reflection_texgen(True)
glEnable(GL_TEXTURE_CUBE_MAP)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
gluSphere(gluNewQuadric(), 1.1, 64, 48)

ctx.save("dynamic_cube_map.png")
''')

THREE_MAPS = Figure(
    name="sphere_and_paraboloid_maps",
    title="A sphere map and a dual paraboloid map made from the cube map",
    panels=("cube map (unfolded)", "sphere map, made by GL from the cube map",
            "dual paraboloid (front, back), made by texgl.envmap", "mirror with the cube map",
            "mirror with the sphere map", "mirror with the dual paraboloid map"),
    columns=3,
    text="""
The same rendered room, stored three ways, each reflected in the same
sphere (the camera looks down -z, so eye and world coordinates agree and
no texture matrix is needed for the rotation).

*Sphere map* (middle).  GL itself makes it: the program draws a disc whose
every vertex carries, as a cube map coordinate, the direction a mirror ball
shows there -- for the point (x, y) of the disc the normal is n = (x, y,
sqrt(1 - x^2 - y^2)) and the reflected view ray is r = (2 nz x, 2 nz y,
2 nz^2 - 1) -- and copies the result into a 2D texture with
glCopyTexImage2D.  It is then used with `GL_SPHERE_MAP` texgen.  It is only
right for this one view direction, and the rim (everything behind the
sphere) is squeezed into a thin ring.

*Dual paraboloid* (right).  The cube faces are read back with
glGetTexImage and converted by `texgl.envmap.cube_to_dual_paraboloid` into
two images, the hemisphere in front (z > 0) and the one behind.  Fixed
function GL can look them up: `GL_REFLECTION_MAP` texgen gives r, and a
texture matrix computes (rx + rz + 1, ry + rz + 1, 0, 2 + 2 rz), which the
per-pixel division by q turns into s = (rx/(1 + rz) + 1)/2, t = (ry/(1 +
rz) + 1)/2, the front paraboloid's coordinates (Heidrich and Seidel, 1998).
The back is drawn first with 1 - rz, then the front over it where its alpha
(1 inside the paraboloid's disc, 0 outside) passes the alpha test.  The
division happens per pixel but the coordinates are interpolated linearly,
so the seam between the halves wobbles where the mesh is coarse.
""",
    code='''
import numpy as np
import texgl
from texgl import envmap
from texgl.GL import *
from texgl.GLU import *

S = 256                                   # panel size in pixels
ctx = texgl.Context(3 * S, 2 * S)
glClearColor(0.05, 0.05, 0.08, 1)
glEnable(GL_DEPTH_TEST)
glClear(GL_COLOR_BUFFER_BIT)
glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE)   # alpha stays 1: an opaque picture
''' + _WORLD + _CROSS + _REFLECTION_TEXGEN + '''
# The sphere map: a disc of directions, looked up in the cube map, then copied.
glViewport(0, 0, FACE, FACE)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
glOrtho(-1, 1, -1, 1, -1, 1)
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
glEnable(GL_TEXTURE_CUBE_MAP)
glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
radii = np.linspace(0.0, 1.0, 25)
angles = np.linspace(0.0, 2 * np.pi, 65)
glBegin(GL_QUADS)
for i in range(24):
    for j in range(64):
        for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
            x = radii[i + di] * np.cos(angles[j + dj])
            y = radii[i + di] * np.sin(angles[j + dj])
            nz = np.sqrt(max(0.0, 1 - x * x - y * y))
            glTexCoord3f(2 * nz * x, 2 * nz * y, 2 * nz * nz - 1)
            glVertex2f(x, y)
glEnd()
glDisable(GL_TEXTURE_CUBE_MAP)
sphere_tex = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, sphere_tex)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, FACE, FACE, 0)

# The dual paraboloid maps: read the faces back, convert with texgl.envmap.
glPixelStorei(GL_PACK_ALIGNMENT, 1)
glBindTexture(GL_TEXTURE_CUBE_MAP, cube_tex)
faces = np.stack([np.frombuffer(bytes(glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0,
                                                    GL_RGB, GL_UNSIGNED_BYTE)), np.uint8)
                  for f in range(6)]).reshape(6, FACE, FACE, 3)
paraboloids = envmap.cube_to_dual_paraboloid(faces, FACE)            # (2, FACE, FACE, 3)
inside = envmap.coverage("dual_paraboloid", FACE)                    # (2, FACE, FACE) discs
alpha = np.where(inside, 255, 0).astype(np.uint8)[..., None]
paraboloid_tex = glGenTextures(2)
for tex, image, a in zip(paraboloid_tex, paraboloids, alpha):
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER)
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (0, 0, 0, 0))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, FACE, FACE, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 np.ascontiguousarray(np.concatenate([image, a], -1)))

def show(tex, x0, y0, w, h):
    """Draw a 2D texture flat into a rectangle of the window."""
    glViewport(x0, y0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glBindTexture(GL_TEXTURE_2D, tex)
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        glTexCoord2f(s, t)
        glVertex2f(1.9 * s - 0.95, 1.9 * t - 0.95)
    glEnd()
    glDisable(GL_TEXTURE_2D)

def mirror_view(col):
    """The room and a mirror sphere at the origin, seen from +z, in bottom panel ``col``."""
    glViewport(col * S, 0, S, S)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(55, 1, 0.3, 40)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -1.95)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    world()
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)

glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glBindTexture(GL_TEXTURE_CUBE_MAP, cube_tex)
unfolded_cube(0, S, S)
show(sphere_tex, S, S, S, S)
show(paraboloid_tex[0], 2 * S, S + S // 4, S // 2, S // 2)
show(paraboloid_tex[1], 2 * S + S // 2, S + S // 4, S // 2, S // 2)

sphere = gluNewQuadric()
mirror_view(0)                            # the cube map
reflection_texgen(True)
glEnable(GL_TEXTURE_CUBE_MAP)
gluSphere(sphere, 0.75, 64, 48)
glDisable(GL_TEXTURE_CUBE_MAP)
reflection_texgen(False)

mirror_view(1)                            # the sphere map
glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
glEnable(GL_TEXTURE_GEN_S)
glEnable(GL_TEXTURE_GEN_T)
glBindTexture(GL_TEXTURE_2D, sphere_tex)
glEnable(GL_TEXTURE_2D)
gluSphere(sphere, 0.75, 64, 48)
glDisable(GL_TEXTURE_GEN_S)
glDisable(GL_TEXTURE_GEN_T)

mirror_view(2)                            # the dual paraboloid, back then front
reflection_texgen(True)
glAlphaFunc(GL_GREATER, 0.5)
glDepthFunc(GL_LEQUAL)
for tex, sign in ((paraboloid_tex[1], -1), (paraboloid_tex[0], 1)):
    # Columns of the texture matrix: s' = s + sign r + q, t' = t + sign r + q,
    # q' = 2 sign r + 2 q  (s, t, r, q = rx, ry, rz, 1 from texgen).
    glMatrixMode(GL_TEXTURE)
    glLoadMatrixf(np.array([[1, 0, 0, 0], [0, 1, 0, 0], [sign, sign, 0, 2 * sign],
                            [1, 1, 0, 2]], np.float32))
    glMatrixMode(GL_MODELVIEW)
    glBindTexture(GL_TEXTURE_2D, tex)
    glEnable(GL_TEXTURE_2D)
    if sign > 0:
        glEnable(GL_ALPHA_TEST)
    gluSphere(sphere, 0.75, 64, 48)
glDisable(GL_ALPHA_TEST)

ctx.save("sphere_and_paraboloid_maps.png")
''')

CHAPTER = Chapter(
    key="envmaps",
    title="Environment maps",
    intro="""
An environment map stores the light arriving from every direction around a
point; a mirror looks it up with the reflected view direction.  Cube maps
store it on six square faces, which GL can render directly; sphere maps and
dual paraboloid maps store it in one or two ordinary 2D textures.
""",
    figures=(DYNAMIC, THREE_MAPS),
)
